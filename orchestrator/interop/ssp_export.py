"""``slfm export-ssp``: a scenario's FMUs, their parameter values and their connections as SSP 1.0.

Other co-simulation tools (Ecos, OMSimulator, FMPy's SSP reader) load the package with the plant
exactly as the scenario configures it: the FMU files go to ``resources/``, each component's values
(the model preset's parameters, the scenario's overrides and initial values) to a parameter set
``resources/<component>.ssv`` bound to it, and connections between two FMUs (gain and offset as a
linear transformation) to the system. Python slaves and signals have no SSP form; they are named
in the system's description, and their connections to the FMUs are left for the importing tool.
"""

from __future__ import annotations

import zipfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

from orchestrator import files
from orchestrator.errors import Problem, ScenarioError
from orchestrator.scenario.model import Scenario, SlaveConfig
from orchestrator.scenario.ssp_import import STEP_ANNOTATION

NS = (
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
)
_KINDS = ("input", "output", "parameter")


def ssp_type(fmi_type: str) -> str | None:
    """The SSP type of an FMI variable type (None: none that SSP 1.0 and this exporter share)."""
    if fmi_type in ("Float64", "Float32"):
        return "Real"
    if fmi_type.startswith(("Int", "UInt")):
        return "Integer"
    return fmi_type if fmi_type in ("Boolean", "String") else None


def _connector(name: str, kind: str, unit: str | None, kind_of_value: str = "Real", indent: str = "          ") -> str:
    attrs = f" unit={quoteattr(unit)}" if unit and kind_of_value == "Real" else ""
    typed = f"<ssc:{kind_of_value}{attrs}/>"
    return f"{indent}<ssd:Connector name={quoteattr(name)} kind={quoteattr(kind)}>{typed}</ssd:Connector>"


def _text(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def parameter_set(name: str, values: Mapping[str, Any], types: dict[str, str] | None = None) -> str:
    """An SSV document, one parameter per value in its own SSV type, written so that it reads back exactly.

    Parameters
    ----------
    name : str
        The parameter set's name (importers select sets by it).
    values : dict of str to object
    types : dict of str to str, optional
        SSV type by name (Real, Integer, Boolean, String); default Real.

    Returns
    -------
    str
    """
    types = types or {}
    rows = "\n".join(
        f"    <ssv:Parameter name={quoteattr(k)}><ssv:{types.get(k, 'Real')} "
        f"value={quoteattr(_text(float(v) if types.get(k, 'Real') == 'Real' else v))}/></ssv:Parameter>"
        for k, v in values.items()
    )
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<ssv:ParameterSet {NS} version="1.0" name={quoteattr(name)}>\n'
        f"  <ssv:Parameters>\n{rows}\n  </ssv:Parameters>\n</ssv:ParameterSet>\n"
    )


_EXPONENTS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def _fmu_slaves(scn: Scenario) -> dict[str, SlaveConfig]:
    return {n: c for n, c in scn.slaves.items() if c.is_fmu}


def unit_definitions(fmu: Path) -> dict[str, str]:
    """The SI base-unit attributes of every unit an FMU defines, as SSP writes them (``kg="1" m="2"``)."""
    from fmpy import read_model_description

    out = {}
    for unit in read_model_description(str(fmu), validate=False).unitDefinitions:
        b = unit.baseUnit
        if b is None:
            continue
        attrs = [f'{k}="{getattr(b, k)}"' for k in _EXPONENTS if getattr(b, k)]
        attrs += [
            f'{k}="{getattr(b, k)!r}"' for k, neutral in (("factor", 1.0), ("offset", 0.0)) if getattr(b, k) != neutral
        ]
        out[unit.name] = " ".join(attrs)
    return out


def _units(used: dict[str, str]) -> list[str]:
    lines = [f"    <ssc:Unit name={quoteattr(n)}><ssc:BaseUnit {used[n]}/></ssc:Unit>" for n in sorted(used)]
    return ["  <ssd:Units>", *lines, "  </ssd:Units>"] if lines else []


def system_structure(scn: Scenario, bound: Iterable[str] = (), ports: bool = True) -> str:
    """SystemStructure.ssd for the FMU slaves of ``scn``.

    Parameters
    ----------
    scn : Scenario
    bound : iterable of str
        The components that get a parameter binding to ``resources/<component>.ssv``.
    ports : bool
        Give the root system a connector for each FMU port a Python slave or signal drives or reads.

    Returns
    -------
    str
    """
    fmus, bound = _fmu_slaves(scn), set(bound)
    others = [n for n in scn.slaves if n not in fmus]
    description = scn.description or scn.name
    if others:
        description += f" (exported by slfm-cosim without its Python slaves: {', '.join(others)})"
    components, units = [], {}
    for name, cfg in fmus.items():
        defined = unit_definitions(cfg.fmu_file())
        connectors = []
        for var, v in cfg.variables.items():
            kind_of_value = ssp_type(v.type)
            if v.causality in _KINDS and kind_of_value and not v.shape:
                connectors.append(_connector(var, v.causality, v.unit if v.unit in defined else None, kind_of_value))
                if v.unit in defined and kind_of_value == "Real":
                    units[v.unit] = defined[v.unit]
        binding = (
            f'        <ssd:ParameterBindings><ssd:ParameterBinding source="resources/{name}.ssv"/>'
            "</ssd:ParameterBindings>"
        )
        components += [
            f'      <ssd:Component name={quoteattr(name)} type="application/x-fmu-sharedlibrary" '
            f'source="resources/{name}.fmu">',
            "        <ssd:Connectors>",
            *connectors,
            "        </ssd:Connectors>",
            *([binding] if name in bound else []),
            "      </ssd:Component>",
        ]
    connections, outer = [], {}
    for c in scn.connections:  # the FMU ports that Python slaves and signals drive or read
        for slave, var, kind, other in ((c.dst, c.dst_var, "input", c.src), (c.src, c.src_var, "output", c.dst)):
            port = fmus[slave].variables.get(var) if slave in fmus and other not in fmus else None
            if ports and port is not None and ssp_type(port.type) and not port.shape:
                outer[(slave, var)] = (kind, port)
    root_connectors = []
    for (slave, var), (kind, v) in outer.items():
        unit = v.unit if v.unit in units else None
        root_connectors.append(_connector(f"{slave}_{var}", kind, unit, ssp_type(v.type) or "Real", "      "))
        ends = (
            (
                f"endElement={quoteattr(slave)} endConnector={quoteattr(var)}",
                f"startConnector={quoteattr(slave + '_' + var)}",
            )
            if kind == "input"
            else (
                f"startElement={quoteattr(slave)} startConnector={quoteattr(var)}",
                f"endConnector={quoteattr(slave + '_' + var)}",
            )
        )
        connections.append(f"      <ssd:Connection {ends[1]} {ends[0]}/>")
    for c in scn.connections:
        if c.src in fmus and c.dst in fmus:
            attrs = (
                f"startElement={quoteattr(c.src)} startConnector={quoteattr(c.src_var)} "
                f"endElement={quoteattr(c.dst)} endConnector={quoteattr(c.dst_var)}"
            )
            if c.gain != 1.0 or c.offset != 0.0:
                transform = f'<ssc:LinearTransformation factor="{c.gain!r}" offset="{c.offset!r}"/>'
                connections.append(f"      <ssd:Connection {attrs}>{transform}</ssd:Connection>")
            else:
                connections.append(f"      <ssd:Connection {attrs}/>")
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssd:SystemStructureDescription {NS} version="1.0" name={quoteattr(scn.name)} '
        f'generationTool="slfm-cosim" description={quoteattr(description)}>',
        f"  <ssd:System name={quoteattr(scn.name)}>",
        *(["    <ssd:Connectors>", *root_connectors, "    </ssd:Connectors>"] if root_connectors else []),
        "    <ssd:Elements>",
        *components,
        "    </ssd:Elements>",
        *(["    <ssd:Connections>", *connections, "    </ssd:Connections>"] if connections else []),
        "  </ssd:System>",
        *_units(units),
        f'  <ssd:DefaultExperiment startTime="{scn.t0!r}" stopTime="{scn.stop!r}">',
        f'    <ssd:Annotations><ssc:Annotation type="{STEP_ANNOTATION}">'
        f'<slfm:Experiment xmlns:slfm="urn:slfm-cosim" stepSize="{scn.h!r}" algorithm="{scn.algorithm}"/>'
        "</ssc:Annotation></ssd:Annotations>",
        "  </ssd:DefaultExperiment>",
        "</ssd:SystemStructureDescription>",
        "",
    ]
    return "\n".join(lines)


def _values(cfg: SlaveConfig) -> tuple[dict[str, object], dict[str, str]]:
    """The values the scenario gives an FMU (parameters and initial values) and their SSV types.

    Raises
    ------
    ScenarioError
        A value of a type SSP 1.0 cannot hold (an enumeration, binary or array value).
    """
    values, types = {}, {}
    for k, value in cfg.values.items():
        v = cfg.variables.get(k)
        kind = ssp_type(v.type) if v is not None and not v.shape else ("Real" if isinstance(value, float) else None)
        if kind is None:
            why = (
                f"{k} = {value!r}: an SSP 1.0 parameter set cannot hold a {v.type if v else type(value).__name__} value"
            )
            raise ScenarioError([Problem(str(cfg.fmu_file()), None, k, why)])
        values[k], types[k] = value, kind
    return values, types


def export_ssp(scn: Scenario, out: Path, ports: bool = True) -> Path:
    """Write ``out`` (an .ssp archive) for one scenario variant.

    Parameters
    ----------
    scn : Scenario
    out : Path
    ports : bool
        Root-system connectors for the ports Python slaves drive (see :func:`system_structure`).

    Returns
    -------
    Path

    Raises
    ------
    ScenarioError
        The scenario has no FMU slave, so there is nothing to export; or it connects clocks.
    """
    fmus = _fmu_slaves(scn)
    if not fmus:
        why = "no FMU slave to export (an SSP package holds FMUs; Python slaves have no SSP form)"
        raise ScenarioError([Problem(str(scn.file), None, "slaves", why)])
    clocked = [str(c) for c in scn.connections if c.dst in fmus and fmus[c.dst].variables[c.dst_var].type == "Clock"]
    if clocked:
        why = f"SSP 1.0 defines no clock connectors, so {', '.join(clocked)} cannot be exported"
        raise ScenarioError([Problem(str(scn.file), None, "connections", why)])
    set_name = f"{scn.name}.{scn.variant}"
    typed = {name: _values(cfg) for name, cfg in fmus.items()}
    values = {name: v for name, (v, _) in typed.items() if v}
    files.make_folder(out.parent)
    with files.replacing(out) as partial:  # atomic: a reader never sees half a package
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
            zf.writestr("SystemStructure.ssd", system_structure(scn, values, ports))
            for name, cfg in fmus.items():
                zf.write(cfg.fmu_file(), f"resources/{name}.fmu")
                if name in values:
                    zf.writestr(f"resources/{name}.ssv", parameter_set(set_name, values[name], typed[name][1]))
    return out
