"""What the state-feedback sliding-mode controllers share: inputs, parameters, coordinates, limit."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from controllers.design_model import DesignModel, design_model
from controllers.switching import SWITCHING
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import REQUIRED, Param, PythonSlave

STATE_INPUTS = (
    Variable("theta", "input", unit="rad", description="rigid-body angle (estimate)"),
    Variable("dtheta", "input", unit="rad/s", description="rigid-body rate (estimate)"),
    Variable("p1", "input", description="first modal coordinate (estimate)"),
    Variable("dp1", "input", description="first modal rate (estimate)"),
    Variable("theta_d", "input", unit="rad", description="tip set-point"),
)


class DesignedController(PythonSlave):
    """A state-feedback controller with its design model's scaled transformation (see :func:`prepare_model`)."""

    dm: DesignModel
    _T_rows: list[tuple[float, ...]]  # rows of T_bar
    _zd_col: tuple[float, ...]  # T_bar's first column: zbar_d = theta_d times it
    _f: tuple[float, ...]
    _scale: float


def canonical_error(ctrl: DesignedController, u: Sequence[float]) -> tuple[float, float, float, float]:
    """e = zbar - zbar_d (rad, rad/s, rad/s^2, rad/s^3) from the state inputs of a controller."""
    r0, r1, r2, r3 = ctrl._T_rows
    c0, c1, c2, c3 = ctrl._zd_col
    x0, x1, x2, x3, theta_d = u[0], u[1], u[2], u[3], u[4]
    return (
        r0[0] * x0 + r0[1] * x1 + r0[2] * x2 + r0[3] * x3 - c0 * theta_d,
        r1[0] * x0 + r1[1] * x1 + r1[2] * x2 + r1[3] * x3 - c1 * theta_d,
        r2[0] * x0 + r2[1] * x1 + r2[2] * x2 + r2[3] * x3 - c2 * theta_d,
        r3[0] * x0 + r3[1] * x1 + r3[2] * x2 + r3[3] * x3 - c3 * theta_d,
    )


def prepare_model(ctrl: DesignedController, params: Mapping[str, Any]) -> None:
    """Cache the design model's scaled transformation on a controller (shared by NNTSM and SMC)."""
    dm = design_model(params["model"])
    ctrl.dm = dm
    ctrl._T_rows = [tuple(map(float, row)) for row in dm.T_bar]
    ctrl._zd_col = tuple(map(float, dm.T_bar[:, 0]))
    ctrl._f = tuple(map(float, dm.f))
    ctrl._scale = dm.scale


def limit(tau: float, tau_max: float) -> float:
    """Actuator limit; 0 means none."""
    if tau_max > 0.0:
        return max(-tau_max, min(tau_max, tau))
    return tau


def shared_parameters(switching: str) -> dict[str, Param]:
    """Parameters every sliding-mode controller here takes (``switching`` is its default sgn replacement)."""
    return {
        "model": Param(REQUIRED, "plant parameters of the design model (from the scenario's model section)", "any"),
        "switching": Param(switching, "replacement of sgn of the sliding variable", "str", choices=SWITCHING),
        "width": Param(0.05, "boundary layer of sat and tanh (units of the sliding variable)", gt=0.0),
        "sample_time": Param(1e-3, "sampling period used by implicit switching before the first step (s)", gt=0.0),
        "tau_max": Param(0.0, "torque limit (N m); 0: none", ge=0.0),
    }
