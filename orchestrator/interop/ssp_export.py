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
from collections.abc import Iterable
from pathlib import Path
from xml.sax.saxutils import quoteattr

from orchestrator import files
from orchestrator.errors import Problem, ScenarioError
from orchestrator.scenario.model import Scenario, SlaveConfig

NS = (
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
)
_KINDS = ("input", "output", "parameter")


def _connector(name: str, kind: str, unit: str | None) -> str:
    real = f"<ssc:Real unit={quoteattr(unit)}/>" if unit else "<ssc:Real/>"
    return f"          <ssd:Connector name={quoteattr(name)} kind={quoteattr(kind)}>{real}</ssd:Connector>"


def parameter_set(name: str, values: dict[str, float]) -> str:
    """An SSV document: one Real parameter per value, written so that it reads back exactly.

    Parameters
    ----------
    name : str
        The parameter set's name (importers select sets by it).
    values : dict of str to float

    Returns
    -------
    str
    """
    rows = "\n".join(
        f"    <ssv:Parameter name={quoteattr(k)}><ssv:Real value={quoteattr(repr(float(v)))}/></ssv:Parameter>"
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


def system_structure(scn: Scenario, bound: Iterable[str] = ()) -> str:
    """SystemStructure.ssd for the FMU slaves of ``scn``.

    Parameters
    ----------
    scn : Scenario
    bound : iterable of str
        The components that get a parameter binding to ``resources/<component>.ssv``.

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
            if v.causality in _KINDS and v.type == "Float64" and not v.shape:
                connectors.append(_connector(var, v.causality, v.unit if v.unit in defined else None))
                if v.unit in defined:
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
    connections = []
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
        "    <ssd:Elements>",
        *components,
        "    </ssd:Elements>",
        *(["    <ssd:Connections>", *connections, "    </ssd:Connections>"] if connections else []),
        "  </ssd:System>",
        *_units(units),
        f'  <ssd:DefaultExperiment startTime="{scn.t0!r}" stopTime="{scn.stop!r}"/>',
        "</ssd:SystemStructureDescription>",
        "",
    ]
    return "\n".join(lines)


def _values(cfg: SlaveConfig) -> dict[str, float]:
    """The values the scenario gives an FMU: parameters and initial values, numbers only."""
    return {k: float(v) for k, v in cfg.values.items() if isinstance(v, int | float) and not isinstance(v, bool)}


def export_ssp(scn: Scenario, out: Path) -> Path:
    """Write ``out`` (an .ssp archive) for one scenario variant.

    Parameters
    ----------
    scn : Scenario
    out : Path

    Returns
    -------
    Path

    Raises
    ------
    ScenarioError
        The scenario has no FMU slave, so there is nothing to export.
    """
    fmus = _fmu_slaves(scn)
    if not fmus:
        why = "no FMU slave to export (an SSP package holds FMUs; Python slaves have no SSP form)"
        raise ScenarioError([Problem(str(scn.file), None, "slaves", why)])
    set_name = f"{scn.name}.{scn.variant}"
    values = {name: v for name, cfg in fmus.items() if (v := _values(cfg))}
    files.make_folder(out.parent)
    with files.replacing(out) as partial:  # atomic: a reader never sees half a package
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
            zf.writestr("SystemStructure.ssd", system_structure(scn, values))
            for name, cfg in fmus.items():
                zf.write(cfg.fmu_file(), f"resources/{name}.fmu")
                if name in values:
                    zf.writestr(f"resources/{name}.ssv", parameter_set(set_name, values[name]))
    return out
