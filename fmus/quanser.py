"""QuanserRFL: the Quanser Rotary Flexible Link on the SRV02 servo, voltage input (paper section 6).

Lumped one-mode model (notes section 4, literature values): link L = 0.419 m, m = 0.065 kg,
J_l = m L^2 / 3, K_s = 1.30 N m/rad; SRV02 high gear R_m = 2.6 Ohm, k_t = k_m = 0.00768, K_g = 70,
eta_g = 0.90, eta_m = 0.69, J_eq = 2.08e-3 kg m^2, B_eq = 0.015 N m s/rad; +-10 V clamp;
4096-count encoder. :func:`design_parameters` maps it to the paper's modal form so the same
controllers can be designed on it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from fmus import fmi_xml
from fmus.beam import ModalData, PlantParameters
from fmus.fmi_xml import SOURCE_DIR, Variable

MODEL_IDENTIFIER = "QuanserRFL"
SOURCE_FILES = ("quanser_rfl.c",)  # the physics; fmi_xml adds the generic wrapper
HEADER_FILES = ("quanser_vr.h",)


@dataclass(frozen=True)
class QuanserParameters:
    """Parameters of the rig (SI units)."""

    J_eq: float = 2.08e-3
    J_l: float = 0.065 * 0.419**2 / 3.0
    K_s: float = 1.30
    B_eq: float = 0.015
    R_m: float = 2.6
    k_t: float = 0.00768
    k_m: float = 0.00768
    K_g: float = 70.0
    eta_g: float = 0.90
    eta_m: float = 0.69
    V_max: float = 10.0
    encoder_counts: float = 4096.0

    @property
    def k_tau(self) -> float:
        """Torque per volt at standstill, eta_g K_g eta_m k_t / R_m (N m/V)."""
        return self.eta_g * self.K_g * self.eta_m * self.k_t / self.R_m

    @property
    def damping(self) -> float:
        """Viscous friction plus back-EMF on the servo rate, B_eq + k_tau K_g k_m (N m s/rad)."""
        return self.B_eq + self.k_tau * self.K_g * self.k_m


_UNITS = {
    "J_eq": "kg.m2",
    "J_l": "kg.m2",
    "K_s": "N.m/rad",
    "B_eq": "N.m.s/rad",
    "R_m": "Ohm",
    "k_t": "N.m/A",
    "k_m": "V.s/rad",
    "V_max": "V",
}


def variables(params: QuanserParameters) -> list[Variable]:
    """Every variable of QuanserRFL in modelDescription order."""
    vr = fmi_xml.value_references(SOURCE_DIR / "quanser_vr.h")
    states = ("theta", "alpha")
    out = [
        Variable("V", vr["VR_V"], "input", "continuous", None, 0.0, "V", "motor voltage command"),
        Variable("tau_d", vr["VR_TAU_D"], "input", "continuous", None, 0.0, "N.m", "disturbance torque at the hub"),
        Variable(
            "theta_t",
            vr["VR_THETA_T"],
            "output",
            "continuous",
            "calculated",
            None,
            "rad",
            "tip angle as measured: encoder + strain-gauge deflection",
            depends=states,
        ),
        Variable(
            "theta_c",
            vr["VR_THETA_C"],
            "output",
            "continuous",
            "calculated",
            None,
            "rad",
            "servo angle as the encoder reads it",
            depends=("theta",),
        ),
        Variable(
            "V_applied",
            vr["VR_V_APPLIED"],
            "output",
            "continuous",
            "calculated",
            None,
            "V",
            "voltage after the amplifier clamp",
            depends=("V",),
        ),
        Variable(
            "tau_motor",
            vr["VR_TAU_MOTOR"],
            "output",
            "continuous",
            "calculated",
            None,
            "N.m",
            "motor torque at the load, with back-EMF",
            depends=("V", "dtheta"),
        ),
        Variable(
            "tau_cmd",
            vr["VR_TAU_CMD"],
            "output",
            "continuous",
            "calculated",
            None,
            "N.m",
            "torque the clamped voltage commands, k_tau sat(V, V_max), without back-EMF, friction or tau_d",
            depends=("V",),
        ),
    ]
    for name, key, unit, text in (
        ("theta", "VR_THETA", "rad", "servo angle"),
        ("alpha", "VR_ALPHA", "rad", "link deflection"),
        ("dtheta", "VR_DTHETA", "rad/s", "servo rate"),
        ("dalpha", "VR_DALPHA", "rad/s", "deflection rate"),
    ):
        out.append(Variable(name, vr[key], "output", "continuous", "exact", 0.0, unit, text, depends=(name,)))
    for state, key, unit, deps in (
        ("theta", "VR_DER_THETA", "rad/s", ("dtheta",)),
        ("alpha", "VR_DER_ALPHA", "rad/s", ("dalpha",)),
        ("dtheta", "VR_DER_DTHETA", "rad/s2", ("alpha", "dtheta", "V", "tau_d")),
        ("dalpha", "VR_DER_DALPHA", "rad/s2", ("alpha", "dtheta", "V", "tau_d")),
    ):
        out.append(
            Variable(
                f"der({state})",
                vr[key],
                "local",
                "continuous",
                "calculated",
                None,
                unit,
                f"derivative of {state}",
                derivative_of=state,
                depends=deps,
            )
        )
    for name, value in asdict(params).items():
        key = "VR_" + name.upper()
        out.append(Variable(name, vr[key], "parameter", "tunable", "exact", value, _UNITS.get(name), name))
    return out


def render(params: QuanserParameters, guid: str = "{GUID}", fmi_version: int = 2) -> str:
    """modelDescription.xml (FMI 2.0 or 3.0) of QuanserRFL."""
    text = "Quanser Rotary Flexible Link on the SRV02 servo, voltage input, exact zero-order-hold stepping"
    return fmi_xml.render(MODEL_IDENTIFIER, text, variables(params), SOURCE_FILES, guid, fmi_version)


def config_header(params: QuanserParameters, guid: str) -> str:
    """model_config.h with the default parameters in struct order."""
    return fmi_xml.config_header(guid, {"QUANSER_DEFAULTS": fmi_xml.c_array(list(asdict(params).values()))})


def design_parameters(p: QuanserParameters | None = None, zeta: float = 0.01) -> PlantParameters:
    """The rig in the paper's modal form, for designing the controllers on it.

    With friction and back-EMF left out (the torque-to-voltage mapping compensates them), the rig
    is a rigid mode of inertia J_t = J_eq + J_l and one flexible mode of frequency
    w = sqrt(K_s J_t / (J_eq J_l)). Scaling the modal coordinate so that the hub sensor row and the
    input gain agree (the unit-modal-mass structure of the paper) gives dphi(0) = sqrt(J_l / (J_eq J_t))
    for the servo angle and phi(l)/l = -sqrt(J_eq / (J_t J_l)) for the tip (l = 1).
    """
    p = p or QuanserParameters()
    J_t = p.J_eq + p.J_l
    mode = ModalData(
        omega=math.sqrt(p.K_s * J_t / (p.J_eq * p.J_l)),
        dphi0=math.sqrt(p.J_l / (p.J_eq * J_t)),
        phil=-math.sqrt(p.J_eq / (J_t * p.J_l)),
    )
    return PlantParameters(
        J_t=J_t,
        l=1.0,
        modes=(mode,),
        zeta=(zeta,),
        source="quanser: the Quanser Rotary Flexible Link mapped to modal form (one mode)",
    )
