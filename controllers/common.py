"""What the state-feedback sliding-mode controllers share: inputs, parameters, coordinates, limit."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from controllers.design_model import design_model
from controllers.switching import SWITCHING
from orchestrator.python_slave import REQUIRED, Param, PythonSlave
from orchestrator.slave import Variable

STATE_INPUTS = (
    Variable("theta", "input", unit="rad", description="rigid-body angle (estimate)"),
    Variable("dtheta", "input", unit="rad/s", description="rigid-body rate (estimate)"),
    Variable("p1", "input", description="first modal coordinate (estimate)"),
    Variable("dp1", "input", description="first modal rate (estimate)"),
    Variable("theta_d", "input", unit="rad", description="tip set-point"),
)


def canonical_error(ctrl: PythonSlave, u: Sequence[float]) -> tuple[float, float, float, float]:
    """e = zbar - zbar_d (rad, rad/s, rad/s^2, rad/s^3) from the state inputs of a controller."""
    rows, col0 = ctrl._T_rows, ctrl._zd_col
    psi = u[0], u[1], u[2], u[3]
    theta_d = u[4]
    return tuple(  # type: ignore[return-value]
        r[0] * psi[0] + r[1] * psi[1] + r[2] * psi[2] + r[3] * psi[3] - c * theta_d for r, c in zip(rows, col0)
    )


def prepare_model(ctrl: PythonSlave, params: Mapping[str, Any]) -> None:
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
