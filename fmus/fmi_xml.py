"""Generic parts of an FMU: its model description (FMI 2.0 or 3.0), the C configuration header,
and which generic C files go with a model's physics.

Each model (fmus/model_description.py for SLFMPlant, fmus/quanser.py for QuanserRFL) lists its
variables, with the knowns each output and derivative depends on; this module turns the list
into modelDescription.xml and model_config.h.
"""

from __future__ import annotations

import hashlib
import re
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

SOURCE_DIR = Path(__file__).with_name("src")
FMI_VERSIONS = (2, 3)
# The instance logic shared by both standards, and each standard's entry points.
GENERIC_HEADERS = ("model_api.h", "fmu_instance.h", "expm.h")
WRAPPER_SOURCES = {2: ("fmu_instance.c", "expm.c", "fmi2_wrapper.c"), 3: ("fmu_instance.c", "expm.c", "fmi3_wrapper.c")}
FMI_HEADERS = {
    2: ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"),
    3: ("fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"),
}
# FMI 3.0 wants the independent variable declared; no model uses value reference 0.
TIME_VR = 0


def sources(model_sources: Sequence[str], fmi_version: int) -> tuple[str, ...]:
    """The C files compiled into an FMU: the model's physics, then the generic wrapper."""
    return (*model_sources, *WRAPPER_SOURCES[fmi_version])


UNITS = {
    # unit: SI base-unit exponents
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "N.m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
    "kg.m2": {"kg": 1, "m": 2},
    "m": {"m": 1},
    "1/s": {"s": -1},
    "V": {"kg": 1, "m": 2, "s": -3, "A": -1},
    "Ohm": {"kg": 1, "m": 2, "s": -3, "A": -2},
    "N.m/A": {"kg": 1, "m": 2, "s": -2, "A": -1},
    "V.s/rad": {"kg": 1, "m": 2, "s": -2, "A": -1, "rad": -1},
    "s": {"s": 1},
}


def value_references(header: Path) -> dict[str, int]:
    """The ``#define VR_*`` constants of a model's C header (the XML is built from them)."""
    return {m[1]: int(m[2]) for m in re.finditer(r"#define\s+(VR_\w+)\s+(\d+)", header.read_text())}


@dataclass(frozen=True)
class Variable:
    """One scalar Real variable of an FMU.

    ``depends``: for outputs and derivatives, the variables (inputs, states) they depend on directly;
    ``derivative_of``: for a derivative, the state it belongs to.
    """

    name: str
    vr: int
    causality: str
    variability: str
    initial: str | None
    start: float | None
    unit: str | None
    description: str
    derivative_of: str | None = None
    depends: tuple[str, ...] = ()


@dataclass(frozen=True)
class SampleClock:
    """A periodic input clock (FMI 3.0, ``fixed`` interval) that clocks every output: a sampled law."""

    vr: int
    interval: float
    name: str = "sample"


def _variable_attrs(v: Variable) -> list[str]:
    """The attributes FMI 2.0's ScalarVariable and FMI 3.0's Float64 share."""
    attrs = [
        f"name={quoteattr(v.name)}",
        f'valueReference="{v.vr}"',
        f"description={quoteattr(v.description)}",
        f'causality="{v.causality}"',
        f'variability="{v.variability}"',
    ]
    if v.initial and v.causality != "input":
        attrs.append(f'initial="{v.initial}"')
    return attrs


def _value_attrs(v: Variable, ref: Mapping[str, int]) -> list[str]:
    """Unit, start and derivative: on FMI 2.0's Real child, on FMI 3.0's Float64 itself.

    ``ref`` maps a state's name to how the standard refers to it: its index (2.0) or value
    reference (3.0).
    """
    attrs = []
    if v.unit:
        attrs.append(f'unit="{v.unit}"')
    if v.start is not None:
        attrs.append(f'start="{v.start!r}"')
    if v.derivative_of:
        attrs.append(f'derivative="{ref[v.derivative_of]}"')
    return attrs


def _scalar_variable(v: Variable, index: Mapping[str, int]) -> str:
    attrs, real = _variable_attrs(v), _value_attrs(v, index)
    return f"    <ScalarVariable {' '.join(attrs)}>\n      <Real {' '.join(real)}/>\n    </ScalarVariable>"


def _model_structure(variables: Sequence[Variable]) -> list[str]:
    idx = {v.name: i for i, v in enumerate(variables, start=1)}

    def unknown(v: Variable) -> str:
        deps = " ".join(str(idx[n]) for n in v.depends)
        return f'      <Unknown index="{idx[v.name]}" dependencies="{deps}"/>'

    sections = {
        "Outputs": [unknown(v) for v in variables if v.causality == "output"],
        "Derivatives": [unknown(v) for v in variables if v.derivative_of],
        "InitialUnknowns": [f'      <Unknown index="{idx[v.name]}"/>' for v in variables if v.initial == "calculated"],
    }
    lines = ["  <ModelStructure>"]
    for tag, unknowns in sections.items():  # an empty section is not allowed: left out
        if unknowns:
            lines += [f"    <{tag}>", *unknowns, f"    </{tag}>"]
    lines.append("  </ModelStructure>")
    return lines


def _units() -> list[str]:
    units = []
    for name, exps in UNITS.items():
        base = " ".join(f'{k}="{e}"' for k, e in exps.items())
        units.append(f'    <Unit name="{name}">\n      <BaseUnit {base}/>\n    </Unit>')
    return ["  <UnitDefinitions>", *units, "  </UnitDefinitions>"]


_EXPERIMENT = '  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>'


def render(
    identifier: str,
    description: str,
    variables: Sequence[Variable],
    model_sources: Sequence[str],
    guid: str,
    fmi_version: int = 2,
    model_exchange: bool = True,
    clock: SampleClock | None = None,
) -> str:
    """modelDescription.xml for Co-Simulation (and Model Exchange) from one shared library.

    Parameters
    ----------
    identifier : str
        Model identifier (the shared library's name).
    description : str
    variables : sequence of Variable
        In modelDescription order.
    model_sources : sequence of str
        The model's own C files (the generic wrapper's are added).
    guid : str
        FMI 2.0 guid, FMI 3.0 instantiationToken.
    fmi_version : {2, 3}
    model_exchange : bool
        Declare Model Exchange too (models with continuous states; a discrete-time law has none).
    clock : SampleClock, optional
        FMI 3.0: an input clock clocking every output (``hasEventMode``).

    Returns
    -------
    str
    """
    if fmi_version not in FMI_VERSIONS:
        raise ValueError(f"FMI version must be one of {FMI_VERSIONS}, got {fmi_version!r}")
    if any(v.vr == TIME_VR for v in variables):
        raise ValueError(f"value reference {TIME_VR} is reserved for the time variable")
    if fmi_version == 3:
        return _render3(identifier, description, variables, guid, model_exchange, clock)
    if clock is not None:
        raise ValueError(f"clock {clock.name}: FMI 2.0 has no clocks (build for FMI 3.0)")
    return _render2(identifier, description, variables, sources(model_sources, 2), guid, model_exchange)


def _render2(
    identifier: str,
    description: str,
    variables: Sequence[Variable],
    source_files: Sequence[str],
    guid: str,
    model_exchange: bool,
) -> str:
    index = {v.name: i for i, v in enumerate(variables, start=1)}
    files = "\n".join(f'      <File name="{f}"/>' for f in source_files)
    me = [
        f'  <ModelExchange modelIdentifier="{identifier}" canGetAndSetFMUstate="true" '
        'canSerializeFMUstate="true" completedIntegratorStepNotNeeded="true">',
        f"    <SourceFiles>\n{files}\n    </SourceFiles>",
        "  </ModelExchange>",
    ]
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<fmiModelDescription",
        '  fmiVersion="2.0"',
        f'  modelName="{identifier}"',
        f'  guid="{guid}"',
        f"  description={quoteattr(description)}",
        '  generationTool="slfm-cosim"',
        '  variableNamingConvention="structured"',
        '  numberOfEventIndicators="0">',
        *(me if model_exchange else []),
        f'  <CoSimulation modelIdentifier="{identifier}" canHandleVariableCommunicationStepSize="true" '
        'canGetAndSetFMUstate="true" canSerializeFMUstate="true">',
        f"    <SourceFiles>\n{files}\n    </SourceFiles>",
        "  </CoSimulation>",
        *_units(),
        _EXPERIMENT,
        "  <ModelVariables>",
        *(_scalar_variable(v, index) for v in variables),
        "  </ModelVariables>",
        *_model_structure(variables),
        "</fmiModelDescription>",
        "",
    ]
    return "\n".join(lines)


def _float64(v: Variable, vr: Mapping[str, int], clock: SampleClock | None = None) -> str:
    attrs = _variable_attrs(v) + _value_attrs(v, vr)
    if clock is not None and v.causality == "output":  # a clocked variable: discrete-time, of the clock
        attrs = [a.replace('variability="continuous"', 'variability="discrete"') for a in attrs]
        attrs.append(f'clocks="{clock.vr}"')
    return f"    <Float64 {' '.join(attrs)}/>"


def _clock(clock: SampleClock) -> str:
    return (
        f'    <Clock name="{clock.name}" valueReference="{clock.vr}" causality="input" intervalVariability="fixed" '
        f'intervalDecimal="{clock.interval!r}" description="the law runs at its ticks; its outputs are held between"/>'
    )


def _render3(
    identifier: str,
    description: str,
    variables: Sequence[Variable],
    token: str,
    model_exchange: bool,
    clock: SampleClock | None = None,
) -> str:
    # FMI 3.0 refers to variables by value reference, not by index, and lists sources only in
    # buildDescription.xml.
    vr = {v.name: v.vr for v in variables}

    def unknown(tag: str, v: Variable) -> str:
        refs = [str(vr[n]) for n in v.depends] + ([str(clock.vr)] if clock is not None and tag == "Output" else [])
        return f'    <{tag} valueReference="{v.vr}" dependencies="{" ".join(refs)}"/>'

    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<fmiModelDescription",
        '  fmiVersion="3.0"',
        f'  modelName="{identifier}"',
        f'  instantiationToken="{token}"',
        f"  description={quoteattr(description)}",
        '  generationTool="slfm-cosim"',
        '  variableNamingConvention="structured">',
        *(
            [
                f'  <ModelExchange modelIdentifier="{identifier}" canGetAndSetFMUState="true" '
                'canSerializeFMUState="true" needsCompletedIntegratorStep="false"/>'
            ]
            if model_exchange
            else []
        ),
        f'  <CoSimulation modelIdentifier="{identifier}" canHandleVariableCommunicationStepSize="true" '
        'canGetAndSetFMUState="true" canSerializeFMUState="true" providesIntermediateUpdate="false" '
        f'hasEventMode="{"true" if clock is not None else "false"}"/>',
        *_units(),
        _EXPERIMENT,
        "  <ModelVariables>",
        f'    <Float64 name="time" valueReference="{TIME_VR}" causality="independent" variability="continuous" '
        'unit="s" description="simulation time"/>',
        *(_float64(v, vr, clock) for v in variables),
        *([_clock(clock)] if clock is not None else []),
        "  </ModelVariables>",
        "  <ModelStructure>",
        *(unknown("Output", v) for v in variables if v.causality == "output"),
        *(unknown("ContinuousStateDerivative", v) for v in variables if v.derivative_of),
        *(  # clocked outputs get their values at the clock's first tick, not in initialization
            f'    <InitialUnknown valueReference="{v.vr}"/>'
            for v in variables
            if v.initial == "calculated" and not (clock is not None and v.causality == "output")
        ),
        "  </ModelStructure>",
        "</fmiModelDescription>",
        "",
    ]
    return "\n".join(lines)


def guid_for(description_xml: str, sources: bytes) -> str:
    """Deterministic GUID: a rebuild of the same description and sources gives the same GUID."""
    digest = hashlib.sha256(description_xml.encode() + sources).digest()
    return "{" + str(uuid.UUID(bytes=digest[:16])) + "}"


def c_array(values: Sequence[float]) -> str:
    """A C initializer of doubles at full precision."""
    return "{" + ", ".join(repr(float(x)) for x in values) + "}"


def config_header(guid: str, defines: Mapping[str, object]) -> str:
    """model_config.h: the GUID (MODEL_GUID, checked by the wrapper) and the model's own defines."""
    lines = ["/* Generated by fmus/build.py; do not edit. */", "#ifndef MODEL_CONFIG_H", "#define MODEL_CONFIG_H"]
    lines.append(f'#define MODEL_GUID "{guid}"')
    lines.append(f"#define MODEL_VR_TIME {TIME_VR}")
    lines += [f"#define {k} {v}" for k, v in defines.items()]
    lines += ["#endif", ""]
    return "\n".join(lines)
