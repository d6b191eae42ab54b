"""SSP import: a system built in another tool, as the FMU slaves and connections of a scenario.

A scenario's ``system: {ssp: FILE}`` (an .ssp package or a SystemStructure.ssd) brings in the
system's FMU components (FMI 2.0 or 3.0, from the package), its connections (linear
transformations, and unit conversions between connectors whose units differ), its parameter
bindings (parameter sets inline or in .ssv files, parameter mappings inline or in .ssm files) and
its default experiment. Nested systems are flattened: a component ``C`` of a sub-system ``B`` becomes
the slave ``B_C``, and connections through system connectors become direct ones with their
transformations composed. The root system's own connectors are what a scenario connects to by
``ROOT.connector``.

What SSP 1.0 allows and this importer does not (signal dictionaries, components that are not FMUs,
mapping transformations of Boolean, Integer or Enumeration values, inout connectors) is refused
with the element and its line, never skipped. Stricter than the standard: a parameter name that
matches no variable is an error, not ignored.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any

from orchestrator.errors import FMUDescriptionError, SSPError, clip
from orchestrator.scenario.yaml_lines import LDict, LList
from orchestrator.slaves.fmu.clocks import read_clocks

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "ssm": "http://ssp-standard.org/SSP1/SystemStructureParameterMapping",
}
FMU_TYPE = "application/x-fmu-sharedlibrary"
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration", "Binary")

STEP_ANNOTATION = "org.slfm-cosim"
"""The annotation type under which the communication step and the algorithm are written (SSP 1.0 has
no field for either)."""
STEP_ATTRIBUTES = {
    STEP_ANNOTATION: "stepSize",
    "org.openmodelica": "stepSize",  # OMSimulator's oms:SimulationInformation
    "com.opensimulationplatform": "baseStepSize",  # OSP's osp:FixedStepAlgorithm
}
"""Annotation types of the default experiment that give the step, and the attribute that holds it."""
MAX_ELEMENTS = 10_000
MAX_XML_BYTES = 64 << 20  # an .ssd, .ssv or .ssm file
MAX_DEPTH = 32
MAX_REF = 4096  # characters of a file reference
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_EXPONENTS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


class SSPFileError(SSPError):
    """A problem at a line of a file of an SSP package."""

    def __init__(self, file: str, line: int | None, message: str) -> None:
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")
        self.file, self.line, self.message = file, line, message


@dataclass
class Connector:
    name: str
    kind: str
    type: str
    unit: str | None
    line: int | None


@dataclass
class Element:
    """A component (an FMU) or a system, with its connectors and parameter bindings."""

    name: str
    path: tuple[str, ...]  # names from the root system down to this element
    line: int | None
    is_system: bool
    source: Path | None = None
    implementation: str = "any"
    connectors: dict[str, Connector] = field(default_factory=dict)
    bindings: list[Any] = field(default_factory=list)  # the ssd:ParameterBinding nodes
    elements: dict[str, Element] = field(default_factory=dict)
    connections: list[Any] = field(default_factory=list)  # the ssd:Connection nodes


@dataclass
class Imported:
    """What a scenario gets from an SSP file."""

    root: str
    slaves: LDict
    connections: LList
    time: LDict
    inputs: dict[str, list[tuple[str, str, float, float]]]  # root connector -> (slave, var, gain, offset)
    outputs: dict[str, tuple[str, str, float, float]]  # root connector -> (slave, var, gain, offset)
    components: dict[str, Element]  # by slave name
    algorithm: str | None = None  # from slfm's own annotation


def _q(prefix: str, tag: str) -> str:
    return f"{{{NS[prefix]}}}{tag}"


class _Reader:
    def __init__(self, root: Path, display: str, loose: bool = False) -> None:
        self.root = root.resolve()
        self.display = display  # how this package is named in messages
        self.loose = loose  # a .ssd on its own: sources relative to its folder, which they may leave
        self.units: dict[str, tuple[tuple[float, ...], float, float]] = {}
        self.count = 0
        self.replacements: dict[str, str] = {}  # slave name -> the FMU used instead of the package's

    # ------------------------------------------------------------ files
    def where(self, member: str) -> str:
        return f"{self.display}:{member}" if self.display.endswith(".ssp") else os.path.join(self.display, member)

    def name_of(self, path: Path) -> str:
        """A file of the system as messages name it: relative to the package (or the .ssd's folder)."""
        return os.path.relpath(path, self.root)

    def member(self, ref: str | None, file: str, line: int | None, what: str) -> Path:
        """A file the system names: inside the package for an .ssp; relative to its own folder for a
        .ssd on its own (SSP 1.0 resolves a relative URI against the file that holds it)."""
        if not ref:
            raise SSPFileError(file, line, f"{what}: no source given")
        if len(ref) > MAX_REF:
            raise SSPFileError(
                file, line, f"{what} {clip(repr(ref), 60)} ({len(ref)} characters): longer than {MAX_REF}"
            )
        inside = "inside the package" if not self.loose else "relative to the .ssd's folder"
        if re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", ref) and not ref.startswith("file:"):
            raise SSPFileError(file, line, f"{what} {clip(repr(ref))}: only paths {inside} are supported")
        ref = ref.removeprefix("file:")
        if ref.startswith("/") or "\\" in ref:
            raise SSPFileError(file, line, f"{what} {clip(repr(ref))}: expected a relative path {inside}")
        path = (self.root / PurePosixPath(ref)).resolve()
        if not self.loose and not path.is_relative_to(self.root):
            raise SSPFileError(file, line, f"{what} {clip(repr(ref))} leaves the package; refusing to read it")
        if not path.is_file():
            where = "in the package" if not self.loose else f"at {path}"
            raise SSPFileError(file, line, f"{what} {clip(repr(ref))}: no such file {where}")
        return path

    def parse(self, path: Path, schema: str) -> Any:
        from lxml import etree

        file = self.where(self.name_of(path))
        if path.stat().st_size > MAX_XML_BYTES:
            raise SSPFileError(file, None, f"is larger than {MAX_XML_BYTES >> 20} MiB; refusing to parse it")
        parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False)
        try:
            doc = etree.parse(str(path), parser)
        except etree.XMLSyntaxError as exc:
            raise SSPFileError(file, exc.lineno, f"not well-formed XML: {clip(exc.msg)}") from None
        version = doc.getroot().get("version") or ""
        if version.startswith("2"):
            raise SSPFileError(
                file, doc.getroot().sourceline, f"SSP {version} is not supported: this importer reads SSP 1.0"
            )
        xsd = _schema(schema)
        if not xsd.validate(doc):
            first = xsd.error_log[0]
            message = first.message
            for prefix, uri in NS.items():  # the schema names elements by namespace URI
                message = message.replace(f"{{{uri}}}", f"{prefix}:")
            raise SSPFileError(file, first.line, f"does not follow the SSP schema: {clip(message)}")
        return doc.getroot()

    # ------------------------------------------------------------ the structure
    def system(self, node: Any, path: tuple[str, ...], file: str) -> Element:
        if len(path) > MAX_DEPTH:
            raise SSPFileError(file, node.sourceline, f"systems nested deeper than {MAX_DEPTH}")
        element = Element(node.get("name"), path, node.sourceline, True)
        element.connectors = self.connectors(node, file)
        element.bindings = list(node.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS))
        for dictionaries in node.iterfind("ssd:SignalDictionaries", NS):
            raise SSPFileError(
                file, dictionaries.sourceline, "signal dictionaries (ssd:SignalDictionaries) are not supported"
            )
        for child in node.iterfind("ssd:Elements/*", NS):
            self.count += 1
            if self.count > MAX_ELEMENTS:
                raise SSPFileError(file, child.sourceline, f"more than {MAX_ELEMENTS} elements")
            tag = child.tag.rsplit("}", 1)[-1]
            name = child.get("name")
            if name in element.elements:
                raise SSPFileError(
                    file, child.sourceline, f"element {name!r} is defined twice in system {element.name!r}"
                )
            if tag == "System":
                element.elements[name] = self.system(child, (*path, name), file)
            elif tag == "Component":
                element.elements[name] = self.component(child, (*path, name), file)
            else:
                raise SSPFileError(file, child.sourceline, f"ssd:{tag} elements are not supported")
        element.connections = list(node.iterfind("ssd:Connections/ssd:Connection", NS))
        return element

    def component(self, node: Any, path: tuple[str, ...], file: str) -> Element:
        kind = node.get("type", FMU_TYPE)
        replaced = self.replacements.get("_".join(path[1:]))
        if kind != FMU_TYPE:
            raise SSPFileError(
                file,
                node.sourceline,
                f"component {node.get('name')!r} of type {kind!r}: only FMUs ({FMU_TYPE}) are supported",
            )
        element = Element(node.get("name"), path, node.sourceline, False)
        if replaced is None:
            element.source = self.member(node.get("source"), file, node.sourceline, "component source")
        element.implementation = node.get("implementation", "any")
        element.connectors = self.connectors(node, file)
        element.bindings = list(node.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS))
        return element

    def connectors(self, node: Any, file: str) -> dict[str, Connector]:
        out = {}
        for c in node.iterfind("ssd:Connectors/ssd:Connector", NS):
            kind = c.get("kind")
            if kind == "inout":
                raise SSPFileError(
                    file, c.sourceline, f"connector {c.get('name')!r}: inout connectors are not supported"
                )
            typed = next((t for t in c if isinstance(t.tag, str) and t.tag.startswith(f"{{{NS['ssc']}}}")), None)
            type_name = typed.tag.rsplit("}", 1)[-1] if typed is not None else "Real"
            if type_name not in TYPES:
                raise SSPFileError(
                    file, c.sourceline, f"connector {c.get('name')!r}: type ssc:{type_name} is not supported"
                )
            unit = typed.get("unit") if typed is not None else None
            out[c.get("name")] = Connector(c.get("name"), kind, type_name, unit, c.sourceline)
        return out

    def read_units(self, doc: Any) -> None:
        for unit in doc.iterfind("ssd:Units/ssc:Unit", NS):
            base = unit.find("ssc:BaseUnit", NS)
            exponents = tuple(float(base.get(k, "0")) for k in _EXPONENTS) if base is not None else (0.0,) * 8
            factor = float(base.get("factor", "1")) if base is not None else 1.0
            offset = float(base.get("offset", "0")) if base is not None else 0.0
            self.units[unit.get("name")] = (exponents, factor, offset)

    def conversion(self, a: Connector, b: Connector, file: str, line: int | None) -> tuple[float, float]:
        """value_b = g value_a + o between the units of two connectors ((1, 0) when either has none)."""
        if not a.unit or not b.unit or a.unit == b.unit:
            return 1.0, 0.0
        for unit, c in ((a.unit, a), (b.unit, b)):
            if unit not in self.units:
                raise SSPFileError(file, c.line, f"connector {c.name!r}: unit {unit!r} is not defined in ssd:Units")
        (ea, fa, oa), (eb, fb, ob) = self.units[a.unit], self.units[b.unit]
        if ea != eb:
            raise SSPFileError(
                file,
                line,
                f"unit mismatch without a conversion: {a.name} is in {a.unit}, {b.name} in {b.unit}, which are not "
                "the same quantity (set suppressUnitConversion and give a LinearTransformation)",
            )
        return fa / fb, (oa - ob) / fb


_SCHEMAS: dict[str, Any] = {}


def _schema(name: str) -> Any:
    """FMPy's copy of the SSP 1.0 schema ``name``, parsed once."""
    from lxml import etree

    if name not in _SCHEMAS:
        import fmpy

        folder = Path(fmpy.__file__).parent / "ssp" / "schema"
        _SCHEMAS[name] = etree.XMLSchema(etree.parse(str(folder / name)))
    return _SCHEMAS[name]


def _linear(node: Any, file: str, what: str) -> tuple[float, float]:
    """The LinearTransformation of a connection or mapping entry ((1, 0) without one)."""
    for child in node:
        if not isinstance(child.tag, str):
            continue
        tag = child.tag.rsplit("}", 1)[-1]
        if tag == "LinearTransformation":
            return float(child.get("factor", "1")), float(child.get("offset", "0"))
        if tag.endswith("Transformation"):
            raise SSPFileError(
                file, child.sourceline, f"{what}: ssc:{tag} is not supported (only LinearTransformation)"
            )
    return 1.0, 0.0


def _compose(first: tuple[float, float], then: tuple[float, float]) -> tuple[float, float]:
    """then(first(v)) for v -> g v + o."""
    return then[0] * first[0], then[0] * first[1] + then[1]


def _slave_name(path: tuple[str, ...], file: str, line: int | None) -> str:
    name = "_".join(path[1:])
    if not _NAME.match(name):
        raise SSPFileError(
            file, line, f"component {'.'.join(path[1:])!r} cannot name a slave: rename it with letters, digits and '_'"
        )
    return name


def _origin(file: str, line: int | None) -> tuple[str, int | None]:
    return (file, line)


def read_system(
    ssp: Path, parameter_sets: dict[str, str] | None = None, fmus: dict[str, str] | None = None
) -> Imported:
    """Read an .ssp package or a .ssd file into slaves, connections and time defaults.

    Parameters
    ----------
    ssp : Path
        The package (.ssp, extracted safely into a temporary folder, whose files must stay inside
        it) or a .ssd file on its own, whose references are relative to its folder.
    parameter_sets : dict of str to str, optional
        Slave name to an .ssv file of the package, applied after every binding of the package.
    fmus : dict of str to str, optional
        Slave name to the FMU to use instead of the component's source (a path as a scenario's
        ``fmu:`` takes it, or ``builtin:NAME``); the package need not hold that component's file.

    Returns
    -------
    Imported

    Raises
    ------
    SSPFileError
        With the file inside the package and the line.
    """
    from orchestrator.slaves.fmu.archive import extract_archive

    if ssp.suffix.lower() == ".ssp":
        root = extract_archive(ssp, "SSP package")
        reader = _Reader(root, str(ssp))
        ssd = root / "SystemStructure.ssd"
        if not ssd.is_file():
            raise SSPFileError(str(ssp), None, "has no SystemStructure.ssd at its top (SSP 1.0, section 7)")
    else:
        reader = _Reader(ssp.parent, str(ssp.parent), loose=True)
        ssd = ssp
    reader.replacements = dict(fmus or {})
    file = reader.where(ssd.name)
    doc = reader.parse(ssd, "SystemStructureDescription.xsd")
    reader.read_units(doc)
    top = doc.find("ssd:System", NS)
    system = reader.system(top, (top.get("name"),), file)
    imported = _flatten(reader, doc, system, file)
    for name in reader.replacements:
        if name not in imported.slaves:
            raise SSPFileError(file, None, f"system.fmus names {name!r}, which is no component of the package")
    for name, ref in (parameter_sets or {}).items():
        if name not in imported.slaves:
            raise SSPFileError(
                file, None, f"system.parameter_sets names {name!r}, which is no component of the package"
            )
        path = reader.member(ref, file, None, "parameter set")
        where = reader.where(reader.name_of(path))
        node = reader.parse(path, "SystemStructureParameterValues.xsd")
        comp = imported.components[name]
        for var, value, _, line in _parameters(node, where):
            _assign(imported.slaves[name], comp, var, value, (where, line))
    return imported


Edge = tuple[tuple, tuple[float, float], int | None]
"""A connection from or to a connector node (element path, connector name): the other end, its
transformation (gain, offset) and the line."""


def _connection_graph(
    reader: _Reader, systems: dict[tuple[str, ...], Element], file: str
) -> tuple[dict[tuple, list[Edge]], dict[tuple, list[Edge]]]:
    """Every connection of every system as edges between connector nodes, out of and into each node,
    with its unit conversion and linear transformation composed."""
    edges: dict[tuple, list[Edge]] = {}
    into: dict[tuple, list[Edge]] = {}
    for system in systems.values():
        for c in system.connections:
            line = c.sourceline
            ends = []
            for side in ("start", "end"):
                elem_name, conn_name = c.get(f"{side}Element"), c.get(f"{side}Connector")
                owner = system if elem_name is None else system.elements.get(elem_name)
                if owner is None:
                    raise SSPFileError(
                        file, line, f"connection {side}Element {elem_name!r}: no such element in system {system.name!r}"
                    )
                connector = owner.connectors.get(conn_name)
                if connector is None:
                    raise SSPFileError(
                        file,
                        line,
                        f"connection {side}Connector {conn_name!r}: element {owner.name!r} has no such connector",
                    )
                ends.append((owner.path, connector))
            (a_path, a), (b_path, b) = ends
            suppress = c.get("suppressUnitConversion", "false") in ("true", "1")
            units = (1.0, 0.0) if suppress else reader.conversion(a, b, file, line)
            transform = _compose(units, _linear(c, file, "connection"))
            if transform != (1.0, 0.0) and a.type != "Real":
                raise SSPFileError(file, line, f"a linear transformation or unit conversion of a {a.type} connection")
            key_a, key_b = (a_path, a.name), (b_path, b.name)
            edges.setdefault(key_a, []).append((key_b, transform, line))
            into.setdefault(key_b, []).append((key_a, transform, line))
    return edges, into


def _flatten(reader: _Reader, doc: Any, root: Element, file: str) -> Imported:
    components: dict[tuple[str, ...], Element] = {}
    systems: dict[tuple[str, ...], Element] = {}

    def walk(e: Element) -> None:
        (systems if e.is_system else components)[e.path] = e
        for child in e.elements.values():
            walk(child)

    walk(root)
    edges, into = _connection_graph(reader, systems, file)

    def source_of(node: tuple) -> tuple[tuple, tuple[float, float]] | None:
        """The component output (or root input) feeding ``node``, with the composed transformation."""
        transform, seen = (1.0, 0.0), set()
        while True:
            feeds = into.get(node, [])
            if not feeds:
                return None
            if len(feeds) > 1:
                raise SSPFileError(
                    file, feeds[1][2], f"connector {node[1]!r} of {'.'.join(node[0])!r} is fed by two connections"
                )
            start, step, line = feeds[0]
            transform = _compose(step, transform)
            if start in seen:
                raise SSPFileError(file, line, f"the connections through system connector {start[1]!r} form a cycle")
            if start[0] in components or start[0] == root.path:
                return start, transform
            seen.add(start)
            node = start

    slaves, connections = LDict(), LList()
    slaves.origin = connections.origin = _origin(file, root.line)
    names: dict[str, tuple[str, ...]] = {}
    for path, comp in components.items():
        name = _slave_name(path, file, comp.line)
        if name in names:
            raise SSPFileError(
                file,
                comp.line,
                f"components {'.'.join(names[name][1:])} and {'.'.join(path[1:])} both become slave {name!r}",
            )
        names[name] = path
        entry = LDict(type="fmu", fmu=reader.replacements.get(name) or str(comp.source))
        entry.origin = _origin(file, comp.line)
        entry.origins = {"type": entry.origin, "fmu": entry.origin}
        if comp.implementation in ("CoSimulation", "ModelExchange"):
            entry["interface"] = "co-simulation" if comp.implementation == "CoSimulation" else "model-exchange"
            entry.origins["interface"] = entry.origin
        slaves[name] = entry
        slaves.origins[name] = entry.origin
    for path, comp in components.items():
        _refuse_clocks(comp, reader.replacements.get(_slave_name(path, file, None)) or comp.source, path, file)
    slave_of = {path: _slave_name(path, file, None) for path in components}
    inputs: dict[str, list[tuple[str, str, float, float]]] = {}
    outputs: dict[str, tuple[str, str, float, float]] = {}
    for node in into:
        path, var = node
        kind = components[path].connectors[var].kind if path in components else None
        if kind in ("parameter", "calculatedParameter"):
            upstream = source_of(node)
            if upstream is not None and upstream[0][0] in components:
                raise SSPFileError(
                    file,
                    into[node][0][2],
                    f"parameter {var!r} of {'.'.join(path[1:])!r} is fed by a component at run "
                    "time: not supported (bind a value to it instead)",
                )
        if kind == "input":
            found = source_of(node)
            if found is None:
                continue
            (src_path, src_var), (gain, offset) = found
            line = into[node][0][2]
            if src_path == root.path:
                inputs.setdefault(src_var, []).append((slave_of[path], var, gain, offset))
                continue
            item = LDict({"from": f"{slave_of[src_path]}.{src_var}", "to": f"{slave_of[path]}.{var}"})
            if (gain, offset) != (1.0, 0.0):
                item.update(gain=gain, offset=offset)
            item.origin = _origin(file, line)
            item.origins = {k: item.origin for k in item}
            connections.append(item)
            connections.origins.append(item.origin)
    for name, connector in root.connectors.items():
        if connector.kind == "output":
            found = source_of((root.path, name))
            if found is not None and found[0][0] in components:
                (src_path, src_var), (gain, offset) = found
                outputs[name] = (slave_of[src_path], src_var, gain, offset)
    _bind(reader, components, systems, slaves, edges, file, slave_of)
    by_slave = {slave_of[path]: comp for path, comp in components.items()}
    return Imported(
        root.name, slaves, connections, _experiment(doc, file), inputs, outputs, by_slave, _algorithm(doc, file)
    )


def _experiment(doc: Any, file: str) -> LDict:
    time = LDict()
    ex = doc.find("ssd:DefaultExperiment", NS)
    if ex is None:
        return time
    time.origin = _origin(file, ex.sourceline)
    for attr, key in (("startTime", "start"), ("stopTime", "stop")):
        if ex.get(attr) is not None:
            time[key] = float(ex.get(attr))
            time.origins[key] = time.origin
    for annotation in ex.iterfind("ssd:Annotations/ssc:Annotation", NS):
        attribute = STEP_ATTRIBUTES.get(annotation.get("type"))
        if attribute is None:
            continue
        step = next((e.get(attribute) for e in annotation.iter() if isinstance(e.tag, str) and e.get(attribute)), None)
        if step is not None:
            time["step"] = _number(step, file, annotation.sourceline, f"{annotation.get('type')} {attribute}")
            time.origins["step"] = _origin(file, annotation.sourceline)
    return time


def _algorithm(doc: Any, file: str) -> str | None:
    """The algorithm slfm wrote into its own annotation (None: the file names none)."""
    for annotation in doc.iterfind("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation", NS):
        if annotation.get("type") != STEP_ANNOTATION:
            continue
        for e in annotation.iter():
            value = e.get("algorithm") if isinstance(e.tag, str) else None
            if value is not None:
                if value not in ("gauss-seidel", "jacobi"):
                    raise SSPFileError(
                        file, e.sourceline, f"algorithm {clip(repr(value))}: expected gauss-seidel or jacobi"
                    )
                return value
    return None


def _number(text: str, file: str, line: int | None, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise SSPFileError(file, line, f"{what} {clip(repr(text))}: expected a number") from None
    if not (math.isfinite(value) and value > 0.0):
        raise SSPFileError(file, line, f"{what} {value!r}: expected a finite number > 0")
    return value


# ---------------------------------------------------------------- parameter bindings
def _values(reader: _Reader, binding: Any, file: str) -> tuple[list[tuple[str, Any, str, int | None]], str]:
    """(name, value, type, line) of a binding's parameter set, and the file they come from."""
    inline = binding.find("ssd:ParameterValues/ssv:ParameterSet", NS)
    if inline is not None:
        where, node = file, inline
    elif binding.get("source"):
        kind = binding.get("type", "application/x-ssp-parameter-set")
        if kind != "application/x-ssp-parameter-set":
            raise SSPFileError(file, binding.sourceline, f"parameter binding of type {kind!r} is not supported")
        path = reader.member(binding.get("source"), file, binding.sourceline, "parameter set")
        where = reader.where(reader.name_of(path))
        node = reader.parse(path, "SystemStructureParameterValues.xsd")
    else:
        return [], file
    return _parameters(node, where), where


def _parameters(node: Any, where: str) -> list[tuple[str, Any, str, int | None]]:
    """(name, value, type, line) of each parameter of an ssv:ParameterSet."""
    out = []
    for p in node.iterfind("ssv:Parameters/ssv:Parameter", NS):
        typed = next(t for t in p if isinstance(t.tag, str))
        kind = typed.tag.rsplit("}", 1)[-1]
        text = typed.get("value")
        if kind == "Real":
            value: Any = float(text)
        elif kind == "Integer":
            value = int(text)
        elif kind == "Boolean":
            value = text in ("true", "1")
        elif kind == "String":
            value = text
        else:
            raise SSPFileError(where, p.sourceline, f"parameter {p.get('name')!r}: ssv:{kind} values are not supported")
        out.append((p.get("name"), value, kind, p.sourceline))
    return out


def _mapping(reader: _Reader, binding: Any, file: str) -> dict[str, tuple[str, tuple[float, float]]]:
    node = binding.find("ssd:ParameterMapping", NS)
    if node is None:
        return {}
    inline = node.find("ssm:ParameterMapping", NS)
    if inline is not None:
        where, root = file, inline
    elif node.get("source"):
        path = reader.member(node.get("source"), file, node.sourceline, "parameter mapping")
        where = reader.where(reader.name_of(path))
        root = reader.parse(path, "SystemStructureParameterMapping.xsd")
    else:
        return {}
    return {
        e.get("source"): (e.get("target"), _linear(e, where, f"mapping of {e.get('source')!r}"))
        for e in root.iterfind("ssm:MappingEntry", NS)
    }


def _bind(
    reader: _Reader,
    components: dict[tuple[str, ...], Element],
    systems: dict[tuple[str, ...], Element],
    slaves: LDict,
    edges: dict[tuple, list],
    file: str,
    slave_of: dict[tuple[str, ...], str],
) -> None:
    """Every binding's values onto the slaves' parameters (or initial values, for input and output
    connectors). Deeper bindings first, so that a higher level wins, as the standard says."""
    owners = sorted([*components.values(), *systems.values()], key=lambda e: -len(e.path))
    for owner in owners:
        for binding in owner.bindings:
            values, where = _values(reader, binding, file)
            mapping = _mapping(reader, binding, file)
            prefix = binding.get("prefix", "")
            for name, value, kind, line in values:
                name = prefix + name
                target, (g, o) = mapping.get(name, (name, (1.0, 0.0)))
                if (g, o) != (1.0, 0.0):
                    if kind != "Real":
                        raise SSPFileError(
                            where, line, f"parameter {name!r}: a linear transformation of a {kind} value"
                        )
                    value = g * value + o
                for comp_path, var, transform in _targets(owner, target, components, systems, edges, where, line):
                    if transform != (1.0, 0.0):
                        value_here = transform[0] * value + transform[1]
                    else:
                        value_here = value
                    _assign(slaves[slave_of[comp_path]], components[comp_path], var, value_here, (where, line))


def _targets(
    owner: Element,
    name: str,
    components: dict[tuple[str, ...], Element],
    systems: dict[tuple[str, ...], Element],
    edges: dict[tuple, list[Edge]],
    file: str,
    line: int | None,
) -> list[tuple[tuple[str, ...], str, tuple[float, float]]]:
    """The component variables a hierarchical ``name`` of ``owner`` stands for."""
    if not owner.is_system:
        return [(owner.path, name, (1.0, 0.0))]
    head, _, rest = name.partition(".")
    if rest and head in owner.elements:
        return _targets(owner.elements[head], rest, components, systems, edges, file, line)
    if name in owner.connectors:  # a system connector: its value goes where its connections go
        out, todo = [], [((owner.path, name), (1.0, 0.0))]
        while todo:
            node, transform = todo.pop()
            for dst, step, _ in edges.get(node, []):
                composed = _compose(transform, step)
                if dst[0] in components:
                    out.append((dst[0], dst[1], composed))
                elif len(out) + len(todo) < MAX_ELEMENTS:
                    todo.append((dst, composed))
        return out
    raise SSPFileError(file, line, f"parameter {name!r} matches no connector or element of system {owner.name!r}")


def _assign(entry: LDict, comp: Element, var: str, value: Any, origin: tuple[str, int | None]) -> None:
    connector = comp.connectors.get(var)
    key = "initial" if connector is not None and connector.kind in ("input", "output") else "parameters"
    section = entry.get(key)
    if section is None:
        section = LDict()
        section.origin = origin
        entry[key] = section
        entry.origins[key] = origin
    if isinstance(value, float) and not math.isfinite(value):
        raise SSPFileError(origin[0], origin[1], f"parameter {var!r} = {value!r}: expected a finite number")
    section[var] = value
    section.origins[var] = origin


def _refuse_clocks(comp: Element, fmu: Any, path: tuple, file: str) -> None:
    """SSP 1.0 has no clock connectors: a connector naming an FMI 3.0 clock of the FMU is refused."""
    if not str(fmu).endswith(".fmu"):
        return  # a built-in replacement: no clocks
    try:
        clocks = read_clocks(fmu)
    except FMUDescriptionError:
        return  # an unreadable FMU is reported where the slave is checked
    for name, connector in comp.connectors.items():
        if name in clocks:
            raise SSPFileError(
                file,
                connector.line,
                f"connector {name!r} of {'.'.join(path[1:])!r} is an FMI 3.0 clock ({clocks[name].kind()}): "
                "SSP 1.0 defines no clock connectors",
            )
