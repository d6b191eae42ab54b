"""Test FMUs this project writes itself in C (tests/fmus/*.c): every variable type, arrays, a stop
request, a Fatal status, a Model-Exchange-only bouncing ball, clocks and event mode (Clocked3), an FMU
without declared dependencies (Lag2).
Built with the FMI headers FMPy ships and the project's compiler flags (warnings are errors; the
test models leave parameters unused)."""

from __future__ import annotations

import zipfile
from pathlib import Path

import fmpy

from orchestrator import native

HERE = Path(__file__).parent / "fmus"
FLAGS = ("-Wno-unused-parameter", "-fvisibility=hidden")

_TYPED2_VARIABLES = [
    # name, vr, xml type, causality, variability, start, dependencies (names)
    ("r_in", 1, "Real", "input", "continuous", "0", None),
    ("r_out", 2, "Real", "output", "continuous", None, ["r_in"]),
    ("r_par", 3, "Real", "parameter", "tunable", "0.5", None),
    ("r_fixed", 4, "Real", "parameter", "fixed", "1", None),
    ("stop_time", 5, "Real", "parameter", "fixed", "1e300", None),
    ("fatal_time", 6, "Real", "parameter", "fixed", "1e300", None),
    ("hang_time", 7, "Real", "parameter", "fixed", "1e300", None),
    ("i_in", 1, "Integer", "input", "discrete", "0", None),
    ("i_out", 2, "Integer", "output", "discrete", None, ["i_in"]),
    ("count", 3, "Integer", "output", "discrete", None, []),
    ("e_in", 4, "Enumeration", "input", "discrete", "1", None),
    ("e_out", 5, "Enumeration", "output", "discrete", None, ["e_in"]),
    ("b_in", 1, "Boolean", "input", "discrete", "false", None),
    ("b_out", 2, "Boolean", "output", "discrete", None, ["b_in"]),
    ("s_in", 1, "String", "input", "discrete", "hello", None),
    ("s_out", 2, "String", "output", "discrete", None, ["s_in"]),
    ("call_log", 3, "String", "parameter", "fixed", "", None),
]


def _typed2_xml() -> str:
    index = {v[0]: i for i, v in enumerate(_TYPED2_VARIABLES, start=1)}
    rows = []
    for name, vr, kind, causality, variability, start, _ in _TYPED2_VARIABLES:
        attrs = f' start="{start}"' if start is not None else ""
        declared = ' declaredType="Mode"' if kind == "Enumeration" else ""
        rows.append(
            f'    <ScalarVariable name="{name}" valueReference="{vr}" causality="{causality}" '
            f'variability="{variability}"><{kind}{declared}{attrs}/></ScalarVariable>'
        )
    outputs = [v for v in _TYPED2_VARIABLES if v[3] == "output"]
    unknowns = "\n".join(
        f'      <Unknown index="{index[v[0]]}" dependencies="{" ".join(str(index[d]) for d in v[6])}"/>'
        for v in outputs
    )
    initial = "\n".join(f'      <Unknown index="{index[v[0]]}"/>' for v in outputs)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Typed2" guid="{{typed2-slfm-test-0001}}" generationTool="slfm tests"
  variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Typed2" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="1"/><Item name="on" value="2"/>
      <Item name="auto" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
{chr(10).join(rows)}
  </ModelVariables>
  <ModelStructure>
    <Outputs>
{unknowns}
    </Outputs>
    <InitialUnknowns>
{initial}
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""


_TYPED3_SCALARS = [
    ("Float32", "f32", 1, "continuous"),
    ("Float64", "f64", 3, "continuous"),
    ("Int8", "i8", 5, "discrete"),
    ("UInt8", "u8", 7, "discrete"),
    ("Int16", "i16", 9, "discrete"),
    ("UInt16", "u16", 11, "discrete"),
    ("Int32", "i32", 13, "discrete"),
    ("UInt32", "u32", 15, "discrete"),
    ("Int64", "i64", 17, "discrete"),
    ("UInt64", "u64", 19, "discrete"),
    ("Boolean", "b", 21, "discrete"),
    ("String", "s", 23, "discrete"),
    ("Binary", "bin", 25, "discrete"),
    ("Enumeration", "e", 27, "discrete"),
]
TYPED3_TYPES = {f"{prefix}_in": kind for kind, prefix, _, _ in _TYPED3_SCALARS}


def _typed3_xml() -> str:
    rows = ['    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>']
    outputs = []
    for kind, prefix, vr, variability in _TYPED3_SCALARS:
        declared = ' declaredType="Mode"' if kind == "Enumeration" else ""
        starts = {"Boolean": "false", "Binary": "666f6f", "Enumeration": "1"}
        if kind in ("String", "Binary"):  # their start values are child elements in FMI 3.0
            start = "hello" if kind == "String" else "666f6f"
            rows.append(
                f'    <{kind} name="{prefix}_in" valueReference="{vr}" causality="input" variability="{variability}">'
                f'<Start value="{start}"/></{kind}>'
            )
        else:
            start = starts.get(kind, "0")
            rows.append(
                f'    <{kind} name="{prefix}_in" valueReference="{vr}" causality="input" '
                f'variability="{variability}"{declared} start="{start}"/>'
            )
        rows.append(
            f'    <{kind} name="{prefix}_out" valueReference="{vr + 1}" causality="output" '
            f'variability="{variability}"{declared}/>'
        )
        outputs.append((vr + 1, str(vr)))
    rows += [
        '    <Float64 name="par" valueReference="29" causality="parameter" variability="tunable" start="0.5"/>',
        '    <Float64 name="fixed" valueReference="30" causality="parameter" variability="fixed" start="1"/>',
        '    <Float64 name="u" valueReference="31" causality="input" variability="continuous" start="1 2 3">'
        '<Dimension start="3"/></Float64>',
        '    <Float64 name="y" valueReference="32" causality="output" variability="continuous">'
        '<Dimension start="3"/></Float64>',
        '    <Float64 name="M" valueReference="33" causality="output" variability="continuous">'
        '<Dimension start="2"/><Dimension start="3"/></Float64>',
        '    <Float64 name="stop_time" valueReference="34" causality="parameter" variability="fixed" start="1e300"/>',
        '    <Float64 name="fatal_time" valueReference="35" causality="parameter" variability="fixed" start="1e300"/>',
        '    <String name="call_log" valueReference="36" causality="parameter" variability="fixed"><Start value=""/>'
        "</String>",
        '    <Int32 name="count" valueReference="37" causality="output" variability="discrete"/>',
    ]
    outputs += [(32, "31"), (33, "31"), (37, "")]
    structure = "\n".join(f'    <Output valueReference="{vr}" dependencies="{deps}"/>' for vr, deps in outputs)
    structure += "\n" + "\n".join(f'    <InitialUnknown valueReference="{vr}"/>' for vr, _ in outputs)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Typed3" instantiationToken="{{typed3-slfm-test-0001}}"
  generationTool="slfm tests" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Typed3" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <EnumerationType name="Mode"><Item name="off" value="1"/><Item name="on" value="2"/><Item name="auto" value="3"/>
    </EnumerationType>
  </TypeDefinitions>
  <ModelVariables>
{chr(10).join(rows)}
  </ModelVariables>
  <ModelStructure>
{structure}
  </ModelStructure>
</fmiModelDescription>
"""


def _ball2_xml() -> str:
    return """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Ball2" guid="{ball2-slfm-test-0001}" generationTool="slfm tests"
  variableNamingConvention="structured" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Ball2"/>
  <ModelVariables>
    <ScalarVariable name="h" valueReference="1" causality="output" variability="continuous" initial="exact">
      <Real start="1"/></ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2" causality="local" variability="continuous">
      <Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="3" causality="output" variability="continuous" initial="exact">
      <Real start="0" reinit="true"/></ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="4" causality="local" variability="continuous">
      <Real derivative="3"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="5" causality="parameter" variability="fixed">
      <Real start="9.81"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="6" causality="parameter" variability="tunable">
      <Real start="0.7"/></ScalarVariable>
    <ScalarVariable name="v_min" valueReference="7" causality="parameter" variability="fixed">
      <Real start="0.1"/></ScalarVariable>
    <ScalarVariable name="bounces" valueReference="1" causality="output" variability="discrete">
      <Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies="1"/><Unknown index="3" dependencies="3"/>
      <Unknown index="8" dependencies=""/></Outputs>
    <Derivatives><Unknown index="2" dependencies="3"/><Unknown index="4" dependencies=""/></Derivatives>
    <InitialUnknowns><Unknown index="8"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""


def _clocked3_xml() -> str:
    return """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Clocked3" instantiationToken="{clocked3-slfm-test-0001}"
  generationTool="slfm tests" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Clocked3" canHandleVariableCommunicationStepSize="false" hasEventMode="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Clock name="sample" valueReference="1" causality="input" intervalVariability="constant"
      intervalDecimal="0.03" priority="1" description="periodic: samples u"/>
    <Clock name="trigger" valueReference="2" causality="input" intervalVariability="triggered" priority="2"/>
    <Clock name="alarm" valueReference="3" causality="output" intervalVariability="triggered" clocks="1"
      description="every alarm_every-th sample tick"/>
    <Float64 name="u" valueReference="4" causality="input" variability="continuous" start="0"/>
    <Float64 name="held" valueReference="5" causality="output" variability="discrete" clocks="1"/>
    <Int32 name="sample_count" valueReference="6" causality="output" variability="discrete" clocks="1"/>
    <Int32 name="trigger_count" valueReference="7" causality="output" variability="discrete" clocks="2"/>
    <Int32 name="mode" valueReference="8" causality="input" variability="discrete" start="0"/>
    <Int32 name="mode_changes" valueReference="9" causality="output" variability="discrete"/>
    <Int32 name="alarm_every" valueReference="10" causality="parameter" variability="fixed" start="4"/>
    <Boolean name="loop_forever" valueReference="11" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="event_time" valueReference="12" causality="parameter" variability="fixed" start="1e300"/>
    <Int32 name="events" valueReference="13" causality="output" variability="discrete"/>
    <Float64 name="trigger_time" valueReference="14" causality="output" variability="discrete" clocks="2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="1"/>
    <Output valueReference="5" dependencies="1 4"/>
    <Output valueReference="6" dependencies="1"/>
    <Output valueReference="7" dependencies="2"/>
    <Output valueReference="9" dependencies="8"/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies="2"/>
  </ModelStructure>
</fmiModelDescription>
"""


_EARLY3_CAPABILITIES = {
    "Early3": 'canHandleVariableCommunicationStepSize="false" providesIntermediateUpdate="true" '
    'canReturnEarlyAfterIntermediateUpdate="true"',
    "Split3": 'canHandleVariableCommunicationStepSize="true"',
    "Rigid3": 'canHandleVariableCommunicationStepSize="false"',
}


def _early3_xml(name: str = "Early3") -> str:
    """Early3 returns early on request; Split3 (the same source) takes a variable communication step;
    Rigid3 can do neither."""
    capability = _EARLY3_CAPABILITIES[name]
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="{name}" instantiationToken="{{early3-slfm-test-0001}}"
  generationTool="slfm tests" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="{name}" hasEventMode="true" {capability}/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Clock name="sample" valueReference="1" causality="input" intervalVariability="fixed" priority="1"
      description="the FMU gives interval and shift"/>
    <Clock name="burst" valueReference="2" causality="input" intervalVariability="countdown" priority="2"
      description="a new interval after every tick"/>
    <Float64 name="u" valueReference="3" causality="input" variability="continuous" start="0"/>
    <Float64 name="held" valueReference="4" causality="output" variability="discrete" clocks="1"/>
    <Int32 name="sample_count" valueReference="5" causality="output" variability="discrete" clocks="1"/>
    <Float64 name="sample_time" valueReference="6" causality="output" variability="discrete" clocks="1"/>
    <Int32 name="burst_count" valueReference="7" causality="output" variability="discrete" clocks="2"/>
    <Float64 name="burst_time" valueReference="8" causality="output" variability="discrete" clocks="2"/>
    <Float64 name="sample_interval" valueReference="9" causality="parameter" variability="fixed" start="0.025"/>
    <Float64 name="sample_shift" valueReference="10" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="burst_first" valueReference="11" causality="parameter" variability="fixed" start="0.013"/>
    <Int32 name="early_returns" valueReference="12" causality="output" variability="discrete"/>
    <Int32 name="steps" valueReference="13" causality="output" variability="discrete"/>
    <Clock name="pulse" valueReference="14" causality="input" intervalVariability="changing" priority="3"
      description="the next interval known at each tick"/>
    <Clock name="beat" valueReference="15" causality="input" intervalVariability="tunable" priority="4"
      description="interval: the tunable beat_interval"/>
    <Int32 name="pulse_count" valueReference="16" causality="output" variability="discrete" clocks="14"/>
    <Float64 name="pulse_time" valueReference="17" causality="output" variability="discrete" clocks="14"/>
    <Int32 name="beat_count" valueReference="18" causality="output" variability="discrete" clocks="15"/>
    <Float64 name="beat_time" valueReference="19" causality="output" variability="discrete" clocks="15"/>
    <Float64 name="pulse_first" valueReference="20" causality="parameter" variability="fixed" start="1e300"/>
    <Float64 name="beat_interval" valueReference="21" causality="parameter" variability="tunable" start="1e300"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="1 3"/>
    <Output valueReference="5" dependencies="1"/>
    <Output valueReference="6" dependencies="1"/>
    <Output valueReference="7" dependencies="2"/>
    <Output valueReference="8" dependencies="2"/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="16" dependencies="14"/>
    <Output valueReference="17" dependencies="14"/>
    <Output valueReference="18" dependencies="15"/>
    <Output valueReference="19" dependencies="15"/>
  </ModelStructure>
</fmiModelDescription>
"""


def _lag2_xml() -> str:
    """Lag2 as exporters that declare no dependencies write it: every output then depends on every
    input (FMI 2.0, 3.3.3); Modelica-style names with dots."""
    rows = [
        ("u", 1, "input", "continuous", ' start="0"'),
        ("aux.u", 2, "input", "continuous", ' start="0"'),
        ("y", 3, "output", "continuous", ""),
        ("aux.y", 4, "output", "continuous", ""),
        ("Spring_Joint.k", 5, "parameter", "tunable", ' start="1"'),
        ("x0", 6, "parameter", "fixed", ' start="0"'),
        ("discard_time", 7, "parameter", "fixed", ' start="1e300"'),
    ]
    variables = "\n".join(
        f'    <ScalarVariable name="{name}" valueReference="{vr}" causality="{causality}" '
        f'variability="{variability}"><Real{start}/></ScalarVariable>'
        for name, vr, causality, variability, start in rows
    )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Lag2" guid="{{lag2-slfm-test-0001}}" generationTool="slfm tests"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Lag2" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
{variables}
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="3"/><Unknown index="4"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"""


MODELS = {
    "Typed2": (2, _typed2_xml),
    "Typed3": (3, _typed3_xml),
    "Ball2": (2, _ball2_xml),
    "Clocked3": (3, _clocked3_xml),
    "Lag2": (2, _lag2_xml),
    "Early3": (3, _early3_xml),
    "Split3": (3, lambda: _early3_xml("Split3")),
    "Rigid3": (3, lambda: _early3_xml("Rigid3")),
}
SOURCES = {"Split3": "early3", "Rigid3": "early3"}  # models built from another model's source


def build(model: str, folder: Path) -> Path:
    """Compile tests/fmus/<model lowercase>.c (or the source SOURCES names) and package it as <folder>/<model>.fmu."""
    version, xml = MODELS[model]
    folder.mkdir(parents=True, exist_ok=True)
    platform = fmpy.platform_tuple if version == 3 else fmpy.platform
    library = folder / f"{model}{fmpy.sharedLibraryExtension}"
    source = HERE / f"{SOURCES.get(model, model.lower())}.c"
    native.compile_c([source], library, include=[Path(fmpy.__file__).parent / "c-code"], flags=FLAGS, libraries=())
    fmu = folder / f"{model}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("modelDescription.xml", xml())
        zf.write(library, f"binaries/{platform}/{model}{fmpy.sharedLibraryExtension}")
        zf.write(source, f"sources/{source.name}")
    return fmu
