"""Torque-to-voltage mapping for the Quanser Rotary Flexible Link (voltage-driven SRV02 servo).

The controllers compute a hub torque on the modal design model. The servo takes a voltage:

    tau_motor = k_tau (V - K_g k_m theta_servo'),  and viscous friction B_eq theta_servo' acts on it,

so the mapping inverts the motor model and compensates friction and back-EMF with the estimated
servo rate theta_servo' = dtheta + dphi1(0) dp1 (the servo angle is theta + dphi1(0) p1 in the modal
form of fmus.quanser.design_parameters):

    V = sat((tau + d theta_servo') / k_tau, V_max),   d = B_eq + k_tau K_g k_m

``tau_eff`` is the torque this voltage is expected to produce; the observer should be fed it
(it differs from the command when the amplifier clamps).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from fmus.quanser import QuanserParameters
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import REQUIRED, Param, PythonSlave

_RIG = QuanserParameters()


class TorqueToVoltage(PythonSlave):
    """Motor-model inversion with friction and back-EMF compensation, and the +-V_max clamp."""

    INPUTS = (
        Variable("tau", "input", unit="N.m", description="torque demanded by the controller"),
        Variable("dtheta", "input", unit="rad/s", description="estimated rigid-body rate"),
        Variable("dp1", "input", description="estimated modal rate"),
    )
    OUTPUTS = (
        Variable("V", "output", unit="V", feedthrough=True, description="voltage command to the amplifier"),
        Variable("tau_eff", "output", unit="N.m", feedthrough=True, description="torque expected from V"),
    )
    PARAMETERS = {
        "model": Param(REQUIRED, "modal design model (for dphi1(0))", "any"),
        **{
            name: Param(getattr(_RIG, name), f"rig parameter {name}", gt=0.0)
            for name in ("R_m", "k_t", "k_m", "K_g", "eta_g", "eta_m")
        },
        "B_eq": Param(_RIG.B_eq, "viscous friction (N m s/rad)", ge=0.0),
        "V_max": Param(_RIG.V_max, "amplifier limit (V); 0: none", ge=0.0),
    }

    def configure(self, params: Mapping[str, Any]) -> None:
        rig = QuanserParameters(**{k: params[k] for k in ("R_m", "k_t", "k_m", "K_g", "eta_g", "eta_m", "B_eq")})
        self._k_tau = rig.k_tau
        self._d = rig.damping
        self._dphi0 = params["model"].design_model.modes[0].dphi0
        self._v_max = params["V_max"]

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        rate = u[1] + self._dphi0 * u[2]
        v = (u[0] + self._d * rate) / self._k_tau
        v_max = self._v_max
        if v_max > 0.0:
            v = max(-v_max, min(v_max, v))
        return (v, self._k_tau * v - self._d * rate)
