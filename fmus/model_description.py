"""modelDescription.xml of SLFMPlant for any number of flexible modes.

The value references are read from ``src/slfm_vr.h`` so that the C code and the XML cannot drift
apart; the default (start) values come from a :class:`fmus.beam.PlantParameters`.
"""

from __future__ import annotations

from dataclasses import replace

from fmus import fmi_xml
from fmus.beam import PlantParameters
from fmus.fmi_xml import SOURCE_DIR, Variable

MODEL_IDENTIFIER = "SLFMPlant"
SOURCE_FILES = ("slfm_plant.c",)  # the physics; fmi_xml adds the generic wrapper
HEADER_FILES = ("slfm_vr.h",)


def plant_variables(params: PlantParameters) -> list[Variable]:
    """All variables of the FMU in modelDescription order, start values from ``params``, each output
    and derivative with what it depends on."""
    vr = fmi_xml.value_references(SOURCE_DIR / "slfm_vr.h")
    out = _rigid_variables(vr, params)
    for j in range(1, params.n_modes + 1):
        out += _mode_variables(vr, params, j)
    deps = _dependencies(params.n_modes)
    # A state output depends on that state only: no direct feedthrough from the inputs.
    return [
        replace(v, depends=deps.get(v.name, (v.name,))) if v.causality == "output" or v.derivative_of else v
        for v in out
    ]


def _rigid_variables(vr: dict[str, int], params: PlantParameters) -> list[Variable]:
    """The inputs, the outputs, the rigid body's parameters and states."""
    return [
        Variable("tau", vr["VR_TAU"], "input", "continuous", None, 0.0, "N.m", "hub torque command"),
        Variable(
            "tau_d",
            vr["VR_TAU_D"],
            "input",
            "continuous",
            None,
            0.0,
            "N.m",
            "matched disturbance torque, added after the actuator limit",
        ),
        Variable(
            "theta_t",
            vr["VR_THETA_T"],
            "output",
            "continuous",
            "calculated",
            None,
            "rad",
            "tip angle theta + sum phi_j(l)/l p_j",
        ),
        Variable(
            "theta_c",
            vr["VR_THETA_C"],
            "output",
            "continuous",
            "calculated",
            None,
            "rad",
            "clamped-joint angle theta + sum dphi_j(0) p_j",
        ),
        Variable(
            "tau_applied",
            vr["VR_TAU_APPLIED"],
            "output",
            "continuous",
            "calculated",
            None,
            "N.m",
            "torque acting on the link: sat(tau, tau_max) + tau_d",
        ),
        Variable(
            "tau_cmd",
            vr["VR_TAU_CMD"],
            "output",
            "continuous",
            "calculated",
            None,
            "N.m",
            "limited torque command sat(tau, tau_max), without the unmeasured disturbance (an observer's input)",
        ),
        Variable(
            "J_t",
            vr["VR_J_T"],
            "parameter",
            "tunable",
            "exact",
            params.J_t,
            "kg.m2",
            "total rigid-body inertia about the hub",
        ),
        Variable("l", vr["VR_L"], "parameter", "tunable", "exact", params.l, "m", "link length"),
        Variable(
            "tau_max",
            vr["VR_TAU_MAX"],
            "parameter",
            "tunable",
            "exact",
            0.0,
            "N.m",
            "actuator torque limit; 0 or inf: no limit",
        ),
        Variable("theta", vr["VR_THETA"], "output", "continuous", "exact", 0.0, "rad", "rigid-body hub angle"),
        Variable("dtheta", vr["VR_DTHETA"], "output", "continuous", "exact", 0.0, "rad/s", "hub angular velocity"),
        Variable(
            "der(theta)",
            vr["VR_DER_THETA"],
            "local",
            "continuous",
            "calculated",
            None,
            "rad/s",
            "derivative of theta",
            derivative_of="theta",
        ),
        Variable(
            "der(dtheta)",
            vr["VR_DER_DTHETA"],
            "local",
            "continuous",
            "calculated",
            None,
            "rad/s2",
            "derivative of dtheta",
            derivative_of="dtheta",
        ),
    ]


def _mode_variables(vr: dict[str, int], params: PlantParameters, j: int) -> list[Variable]:
    """The states, derivatives and parameters of flexible mode ``j`` (from 1), at its block of value
    references."""
    b = vr["VR_MODE_BASE"] + (j - 1) * vr["VR_MODE_STRIDE"]
    mode, zeta = params.modes[j - 1], params.zeta[j - 1]
    return [
        Variable(
            f"p{j}",
            b + vr["VR_MODE_P"],
            "output",
            "continuous",
            "exact",
            0.0,
            None,
            f"modal coordinate of flexible mode {j}",
        ),
        Variable(
            f"dp{j}",
            b + vr["VR_MODE_DP"],
            "output",
            "continuous",
            "exact",
            0.0,
            None,
            f"rate of the modal coordinate of mode {j}",
        ),
        Variable(
            f"der(p{j})",
            b + vr["VR_MODE_DER_P"],
            "local",
            "continuous",
            "calculated",
            None,
            None,
            f"derivative of p{j}",
            derivative_of=f"p{j}",
        ),
        Variable(
            f"der(dp{j})",
            b + vr["VR_MODE_DER_DP"],
            "local",
            "continuous",
            "calculated",
            None,
            None,
            f"derivative of dp{j}",
            derivative_of=f"dp{j}",
        ),
        Variable(
            f"omega{j}",
            b + vr["VR_MODE_OMEGA"],
            "parameter",
            "tunable",
            "exact",
            mode.omega,
            "1/s",
            f"natural frequency of mode {j} (rad/s)",
        ),
        Variable(
            f"zeta{j}",
            b + vr["VR_MODE_ZETA"],
            "parameter",
            "tunable",
            "exact",
            zeta,
            None,
            f"damping ratio of mode {j}",
        ),
        Variable(
            f"dphi{j}_0",
            b + vr["VR_MODE_DPHI0"],
            "parameter",
            "tunable",
            "exact",
            mode.dphi0,
            None,
            f"hub slope phi_{j}'(0) of the unit-mass mode shape",
        ),
        Variable(
            f"phi{j}_l",
            b + vr["VR_MODE_PHIL"],
            "parameter",
            "tunable",
            "exact",
            mode.phil,
            None,
            f"tip deflection phi_{j}(l) of the unit-mass mode shape",
        ),
    ]


def _dependencies(n: int) -> dict[str, tuple[str, ...]]:
    """What each calculated output and derivative depends on, for ``n`` flexible modes."""
    states = ("theta", *(f"p{j}" for j in range(1, n + 1)))
    deps: dict[str, tuple[str, ...]] = {
        "theta_t": states,
        "theta_c": states,
        "tau_applied": ("tau", "tau_d"),
        "tau_cmd": ("tau",),
        "der(theta)": ("dtheta",),
        "der(dtheta)": ("tau", "tau_d"),
    }
    for j in range(1, n + 1):
        deps[f"der(p{j})"] = (f"dp{j}",)
        deps[f"der(dp{j})"] = (f"p{j}", f"dp{j}", "tau", "tau_d")
    return deps


def _description(params: PlantParameters) -> str:
    return (
        f"Single-link flexible manipulator, rigid mode plus {params.n_modes} flexible modes "
        f"(exact zero-order-hold stepping). Defaults: {params.source}"
    )


def render(params: PlantParameters, guid: str = "{GUID}", fmi_version: int = 2) -> str:
    """modelDescription.xml (FMI 2.0 or 3.0) for ``params`` (number of modes and default values)."""
    variables = plant_variables(params)
    return fmi_xml.render(MODEL_IDENTIFIER, _description(params), variables, SOURCE_FILES, guid, fmi_version)


def config_header(params: PlantParameters, guid: str) -> str:
    """model_config.h: number of modes, default parameters and GUID compiled into the binary."""
    arr = fmi_xml.c_array
    return fmi_xml.config_header(
        guid,
        {
            "SLFM_N_MODES": params.n_modes,
            "SLFM_DEFAULT_J_T": repr(params.J_t),
            "SLFM_DEFAULT_L": repr(params.l),
            "SLFM_DEFAULT_OMEGA": arr([m.omega for m in params.modes]),
            "SLFM_DEFAULT_ZETA": arr(list(params.zeta)),
            "SLFM_DEFAULT_DPHI0": arr([m.dphi0 for m in params.modes]),
            "SLFM_DEFAULT_PHIL": arr([m.phil for m in params.modes]),
        },
    )
