"""Generic parts of an FMI 2.0 model description and of the generated C configuration header.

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


def _scalar_variable(v: Variable, index: Mapping[str, int]) -> str:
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


def _model_structure(variables: Sequence[Variable]) -> list[str]:
    idx = {v.name: i for i, v in enumerate(variables, start=1)}

    def unknown(v: Variable) -> str:
        deps = " ".join(str(idx[n]) for n in v.depends)
        return f'      <Unknown index="{idx[v.name]}" dependencies="{deps}"/>'

    lines = ["  <ModelStructure>", "    <Outputs>"]
    lines += [unknown(v) for v in variables if v.causality == "output"]
    lines += ["    </Outputs>", "    <Derivatives>"]
    lines += [unknown(v) for v in variables if v.derivative_of]
    lines += ["    </Derivatives>", "    <InitialUnknowns>"]
    lines += [f'      <Unknown index="{idx[v.name]}"/>' for v in variables if v.initial == "calculated"]
    lines += ["    </InitialUnknowns>", "  </ModelStructure>"]
    return lines


def render(
    identifier: str, description: str, variables: Sequence[Variable], source_files: Sequence[str], guid: str
) -> str:
    """modelDescription.xml: Model Exchange and Co-Simulation, one shared library, sources listed."""
    index = {v.name: i for i, v in enumerate(variables, start=1)}
    files = "\n".join(f'      <File name="{f}"/>' for f in source_files)
    units = []
    for name, exps in UNITS.items():
        base = " ".join(f'{k}="{e}"' for k, e in exps.items())
        units.append(f'    <Unit name="{name}">\n      <BaseUnit {base}/>\n    </Unit>')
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
        f'  <ModelExchange modelIdentifier="{identifier}" canGetAndSetFMUstate="true" '
        'canSerializeFMUstate="true" completedIntegratorStepNotNeeded="true">',
        f"    <SourceFiles>\n{files}\n    </SourceFiles>",
        "  </ModelExchange>",
        f'  <CoSimulation modelIdentifier="{identifier}" canHandleVariableCommunicationStepSize="true" '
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
        *_model_structure(variables),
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
    lines += [f"#define {k} {v}" for k, v in defines.items()]
    lines += ["#endif", ""]
    return "\n".join(lines)
