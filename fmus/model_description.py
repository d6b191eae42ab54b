"""modelDescription.xml of SLFMPlant for any number of flexible modes.

The value references are read from ``src/slfm_vr.h`` so that the C code and the XML cannot drift
apart; the default (start) values come from a :class:`fmus.beam.PlantParameters`.
"""

from __future__ import annotations

import hashlib
import re
import uuid
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from fmus.beam import PlantParameters

MODEL_IDENTIFIER = "SLFMPlant"
SOURCE_DIR = Path(__file__).with_name("src")
SOURCE_FILES = ("slfm_plant.c", "fmi2_wrapper.c")
HEADER_FILES = ("model_api.h", "slfm_vr.h")

UNITS = {
    # unit: SI base-unit exponents
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "kg.m2": {"kg": 1, "m": 2},
    "m": {"m": 1},
    "1/s": {"s": -1},
}


def value_references(header: Path = SOURCE_DIR / "slfm_vr.h") -> dict[str, int]:
    """The ``#define VR_*`` constants of the C header."""
    return {m[1]: int(m[2]) for m in re.finditer(r"#define\s+(VR_\w+)\s+(\d+)", header.read_text())}


@dataclass(frozen=True)
class Variable:
    """One scalar variable of the plant."""

    name: str
    vr: int
    causality: str
    variability: str
    initial: str | None
    start: float | None
    unit: str | None
    description: str
    derivative_of: str | None = None


def plant_variables(params: PlantParameters) -> list[Variable]:
    """All variables of the FMU in modelDescription order, start values from ``params``."""
    vr = value_references()
    n = params.n_modes
    out: list[Variable] = [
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
    base, stride = vr["VR_MODE_BASE"], vr["VR_MODE_STRIDE"]
    for j in range(1, n + 1):
        b = base + (j - 1) * stride
        mode, zeta = params.modes[j - 1], params.zeta[j - 1]
        out += [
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
    return out


def _dependencies(variables: list[Variable], names: list[str]) -> str:
    index = {v.name: i for i, v in enumerate(variables, start=1)}
    return " ".join(str(index[n]) for n in names)


def _model_structure(variables: list[Variable], n: int) -> list[str]:
    states = ["theta"] + [f"p{j}" for j in range(1, n + 1)]
    idx = {v.name: i for i, v in enumerate(variables, start=1)}
    dep = {
        "theta_t": states,
        "theta_c": states,
        "tau_applied": ["tau", "tau_d"],
        "der(theta)": ["dtheta"],
        "der(dtheta)": ["tau", "tau_d"],
    }
    for j in range(1, n + 1):
        dep[f"der(p{j})"] = [f"dp{j}"]
        dep[f"der(dp{j})"] = [f"p{j}", f"dp{j}", "tau", "tau_d"]
    lines = ["  <ModelStructure>", "    <Outputs>"]
    for v in variables:
        if v.causality == "output":
            # A state output depends on that state only: no direct feedthrough from the inputs.
            names = dep.get(v.name, [v.name])
            lines.append(f'      <Unknown index="{idx[v.name]}" dependencies="{_dependencies(variables, names)}"/>')
    lines += ["    </Outputs>", "    <Derivatives>"]
    for v in variables:
        if v.derivative_of:
            lines.append(
                f'      <Unknown index="{idx[v.name]}" dependencies="{_dependencies(variables, dep[v.name])}"/>'
            )
    lines += ["    </Derivatives>", "    <InitialUnknowns>"]
    for v in variables:
        if v.initial == "calculated":
            lines.append(f'      <Unknown index="{idx[v.name]}"/>')
    lines += ["    </InitialUnknowns>", "  </ModelStructure>"]
    return lines


def _scalar_variable(v: Variable, index: dict[str, int]) -> str:
    attrs = [
        f"name={quoteattr(v.name)}",
        f'valueReference="{v.vr}"',
        f"description={quoteattr(v.description)}",
        f'causality="{v.causality}"',
        f'variability="{v.variability}"',
    ]
    if v.initial and v.causality != "input":
        attrs.append(f'initial="{v.initial}"')
    real = []
    if v.unit:
        real.append(f'unit="{v.unit}"')
    if v.start is not None:
        real.append(f'start="{v.start!r}"')
    if v.derivative_of:
        real.append(f'derivative="{index[v.derivative_of]}"')
    return f"    <ScalarVariable {' '.join(attrs)}>\n      <Real {' '.join(real)}/>\n    </ScalarVariable>"


def _description(params: PlantParameters) -> str:
    return (
        f"Single-link flexible manipulator, rigid mode plus {params.n_modes} flexible modes "
        f"(exact zero-order-hold stepping). Defaults: {params.source}"
    )


def render(params: PlantParameters, guid: str = "{GUID}") -> str:
    """modelDescription.xml for ``params`` (number of modes and default values)."""
    variables = plant_variables(params)
    index = {v.name: i for i, v in enumerate(variables, start=1)}
    files = "\n".join(f'      <File name="{f}"/>' for f in SOURCE_FILES)
    units = []
    for name, exps in UNITS.items():
        base = " ".join(f'{k}="{e}"' for k, e in exps.items())
        units.append(f'    <Unit name="{name}">\n      <BaseUnit {base}/>\n    </Unit>')
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<fmiModelDescription",
        '  fmiVersion="2.0"',
        f'  modelName="{MODEL_IDENTIFIER}"',
        f'  guid="{guid}"',
        f"  description={quoteattr(_description(params))}",
        '  generationTool="slfm-cosim"',
        '  variableNamingConvention="structured"',
        '  numberOfEventIndicators="0">',
        f'  <ModelExchange modelIdentifier="{MODEL_IDENTIFIER}" canGetAndSetFMUstate="true" '
        'canSerializeFMUstate="true" completedIntegratorStepNotNeeded="true">',
        f"    <SourceFiles>\n{files}\n    </SourceFiles>",
        "  </ModelExchange>",
        f'  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" canHandleVariableCommunicationStepSize="true" '
        'canGetAndSetFMUstate="true" canSerializeFMUstate="true">',
        f"    <SourceFiles>\n{files}\n    </SourceFiles>",
        "  </CoSimulation>",
        "  <UnitDefinitions>",
        *units,
        "  </UnitDefinitions>",
        '  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>',
        "  <ModelVariables>",
        *(_scalar_variable(v, index) for v in variables),
        "  </ModelVariables>",
        *_model_structure(variables, params.n_modes),
        "</fmiModelDescription>",
        "",
    ]
    return "\n".join(lines)


def guid_for(params: PlantParameters, sources: bytes) -> str:
    """Deterministic GUID from the description and the C sources: a rebuild of the same input gives the same GUID."""
    digest = hashlib.sha256(render(params).encode() + sources).digest()
    return "{" + str(uuid.UUID(bytes=digest[:16])) + "}"


def config_header(params: PlantParameters, guid: str) -> str:
    """slfm_config.h: number of modes, default parameters and GUID compiled into the binary."""

    def arr(values: list[float]) -> str:
        return "{" + ", ".join(repr(float(x)) for x in values) + "}"

    return "\n".join(
        [
            "/* Generated by fmus/build.py; do not edit. */",
            "#ifndef SLFM_CONFIG_H",
            "#define SLFM_CONFIG_H",
            f"#define SLFM_N_MODES {params.n_modes}",
            f'#define SLFM_GUID "{guid}"',
            f"#define SLFM_DEFAULT_J_T {params.J_t!r}",
            f"#define SLFM_DEFAULT_L {params.l!r}",
            f"#define SLFM_DEFAULT_OMEGA {arr([m.omega for m in params.modes])}",
            f"#define SLFM_DEFAULT_ZETA {arr(list(params.zeta))}",
            f"#define SLFM_DEFAULT_DPHI0 {arr([m.dphi0 for m in params.modes])}",
            f"#define SLFM_DEFAULT_PHIL {arr([m.phil for m in params.modes])}",
            "#endif",
            "",
        ]
    )
