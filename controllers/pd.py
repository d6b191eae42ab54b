"""Collocated joint PD controller (Zollo et al. 2007), the paper's PD baseline.

    tau = K_P (theta_d - theta_c) - K_D d/dt theta_c

acting on the clamped-joint angle theta_c, the angle measured at the hub. The rate is a filtered
("dirty") derivative of theta_c with time constant tau_f, discretised exactly for the step taken.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from controllers.common import limit
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param, PythonSlave


class JointPD(PythonSlave):
    """PD on the measured joint angle with a first-order derivative filter."""

    INPUTS = (
        Variable("theta_c", "input", unit="rad", description="measured clamped-joint angle"),
        Variable("theta_d", "input", unit="rad", description="set-point"),
    )
    OUTPUTS = (
        Variable("tau", "output", unit="N.m", feedthrough=True, description="hub torque command"),
        Variable("rate", "output", unit="rad/s", feedthrough=True, description="filtered joint rate"),
    )
    PARAMETERS = {
        "kp": Param(0.5, "proportional gain (N m/rad)", gt=0.0),
        "kd": Param(0.1, "derivative gain (N m s/rad)", ge=0.0),
        "tau_f": Param(0.01, "derivative filter time constant (s)", gt=0.0),
        "tau_max": Param(0.0, "torque limit (N m); 0: none", ge=0.0),
    }

    def configure(self, params: Mapping[str, Any]) -> None:
        self._law = tuple(params[k] for k in ("kp", "kd", "tau_f", "tau_max"))  # no lookups per step

    def initialize(self, t0: float) -> None:
        self._x: float | None = None  # filter state, set from the first measurement so the rate starts at zero

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        kp, kd, tau_f, tau_max = self._law
        theta_c, theta_d = u[0], u[1]
        x = theta_c if self._x is None else self._x
        rate = (theta_c - x) / tau_f
        return (limit(kp * (theta_d - theta_c) - kd * rate, tau_max), rate)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        x = u[0] if self._x is None else self._x
        self._x = x + (1.0 - math.exp(-h / self._law[2])) * (u[0] - x)
