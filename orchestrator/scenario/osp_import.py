"""OSP system structures (``OspSystemStructure.xml``, the Open Simulation Platform's format) read into
the same slaves, connections and time defaults as an SSP file (orchestrator.scenario.ssp_import).

What is read: ``StartTime``, ``BaseStepSize``, each ``Simulator`` (its ``source`` FMU relative to the
file's folder, its ``stepSize`` as a whole multiple of the base step, its ``InitialValues``) and each
``VariableConnection`` (its direction from the two variables' causalities, as OSP's engine decides it).
What OSP allows and slfm does not (signal connections through functions, variable groups, which need
OSP model descriptions, sources that are URLs) is refused with the element and its line.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from orchestrator.errors import clip
from orchestrator.scenario.ssp_import import (
    MAX_ELEMENTS,
    MAX_XML_BYTES,
    Element,
    Imported,
    SSPFileError,
    _Reader,
    _slave_name,
)
from orchestrator.scenario.yaml_lines import LDict, LList

NAMESPACE = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
ROOT_TAG = "OspSystemStructure"
_VALUE_TYPES = {"Real": float, "Integer": int, "Boolean": None, "String": str}


def _local(node: Any) -> str:
    return node.tag.rsplit("}", 1)[-1] if isinstance(node.tag, str) else ""


def _children(node: Any, tag: str) -> list[Any]:
    return [c for c in node if _local(c) == tag]


def _child(node: Any, tag: str) -> Any:
    found = _children(node, tag)
    return found[0] if found else None


def read_osp(path: Path) -> Imported:
    """Read an OspSystemStructure.xml into slaves, connections and time defaults.

    Parameters
    ----------
    path : Path
        The file; its simulators' sources are relative to its folder.

    Returns
    -------
    Imported
        With no root connectors (OSP systems have none).

    Raises
    ------
    SSPFileError
        Naming the file and the line.
    """
    from lxml import etree

    from orchestrator.errors import FMUDescriptionError
    from orchestrator.slaves.fmu.description import describe_fmu

    file = str(path)
    reader = _Reader(path.parent, str(path.parent), loose=True)
    if path.stat().st_size > MAX_XML_BYTES:
        raise SSPFileError(file, None, f"is larger than {MAX_XML_BYTES >> 20} MiB; refusing to parse it")
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False)
    try:
        root = etree.parse(str(path), parser).getroot()
    except etree.XMLSyntaxError as exc:
        raise SSPFileError(file, exc.lineno, f"not well-formed XML: {clip(exc.msg)}") from None
    if _local(root) != ROOT_TAG:
        raise SSPFileError(file, root.sourceline, f"expected <{ROOT_TAG}>, found <{clip(_local(root), 40)}>")
    time = LDict()
    time.origin = (file, root.sourceline)
    base: float | None = None
    for tag, key in (("StartTime", "start"), ("BaseStepSize", "step")):
        node = _child(root, tag)
        if node is not None:
            value = _float(node.text, file, node.sourceline, tag)
            time[key] = value
            time.origins[key] = (file, node.sourceline)
            base = value if key == "step" else base
    algorithm = _child(root, "Algorithm")
    if algorithm is not None and (algorithm.text or "").strip() not in ("", "fixedStep"):
        raise SSPFileError(
            file, algorithm.sourceline, f"Algorithm {clip(repr(algorithm.text))}: only fixedStep is supported"
        )
    slaves = LDict()
    slaves.origin = (file, root.sourceline)
    components: dict[str, Element] = {}
    variables: dict[str, Any] = {}
    simulators = _child(root, "Simulators")
    for sim in _children(simulators, "Simulator") if simulators is not None else []:
        if len(slaves) >= MAX_ELEMENTS:
            raise SSPFileError(file, sim.sourceline, f"more than {MAX_ELEMENTS} simulators")
        raw = sim.get("name") or ""
        name = _slave_name(("", raw), file, sim.sourceline)
        if name in slaves:
            raise SSPFileError(file, sim.sourceline, f"simulator {name!r} is defined twice")
        source = reader.member(sim.get("source"), file, sim.sourceline, f"simulator {name!r} source")
        try:
            variables[name] = describe_fmu(source)
        except FMUDescriptionError as exc:
            raise SSPFileError(file, sim.sourceline, f"simulator {name!r}: {exc}") from None
        entry = LDict(type="fmu", fmu=str(source))
        entry.origin = (file, sim.sourceline)
        entry.origins = {"type": entry.origin, "fmu": entry.origin}
        if sim.get("stepSize") is not None:
            step = _float(sim.get("stepSize"), file, sim.sourceline, f"simulator {name!r} stepSize")
            multiple = _multiple(step, base, file, sim.sourceline, name)
            if multiple != 1:
                entry["step_multiple"] = multiple
                entry.origins["step_multiple"] = entry.origin
        _initial_values(sim, entry, variables[name], file, name)
        slaves[name] = entry
        slaves.origins[name] = entry.origin
        components[name] = Element(raw, ("", raw), sim.sourceline, False, source)
    connections = LList()
    connections.origin = (file, root.sourceline)
    links = _child(root, "Connections")
    for c in links if links is not None else []:
        tag = _local(c)
        if not tag:
            continue
        if tag != "VariableConnection":
            raise SSPFileError(
                file, c.sourceline, f"{tag} is not supported (only VariableConnection between two simulators)"
            )
        if len(connections) >= MAX_ELEMENTS:
            raise SSPFileError(file, c.sourceline, f"more than {MAX_ELEMENTS} connections")
        connections.append(_connection(c, variables, file))
        connections.origins.append((file, c.sourceline))
    return Imported("", slaves, connections, time, {}, {}, components)


def _float(text: str | None, file: str, line: int | None, what: str) -> float:
    try:
        value = float((text or "").strip())
    except ValueError:
        raise SSPFileError(file, line, f"{what} {clip(repr(text))}: expected a number") from None
    if not math.isfinite(value) or value < 0.0:
        raise SSPFileError(file, line, f"{what} {value!r}: expected a finite number >= 0")
    return value


def _multiple(step: float, base: float | None, file: str, line: int | None, name: str) -> int:
    if base is None or base <= 0.0:
        raise SSPFileError(file, line, f"simulator {name!r} has a stepSize but the file no BaseStepSize")
    multiple = round(step / base)
    if multiple < 1 or abs(multiple * base - step) > 1e-9 * step:
        raise SSPFileError(
            file, line, f"simulator {name!r} stepSize {step!r} is not a whole multiple of BaseStepSize {base!r}"
        )
    return multiple


def _initial_values(sim: Any, entry: LDict, declared: dict[str, Any], file: str, name: str) -> None:
    values = _child(sim, "InitialValues")
    for item in _children(values, "InitialValue") if values is not None else []:
        var = item.get("variable") or ""
        typed = next((t for t in item if _local(t) in _VALUE_TYPES), None)
        if typed is None or typed.get("value") is None:
            raise SSPFileError(file, item.sourceline, f"initial value of {clip(repr(var))}: expected <Real value=...>")
        kind, text = _local(typed), typed.get("value")
        try:
            value: Any = text in ("true", "1") if kind == "Boolean" else _VALUE_TYPES[kind](text)  # type: ignore[misc]
        except ValueError:
            raise SSPFileError(file, typed.sourceline, f"{var}: {clip(repr(text))} is no {kind}") from None
        v = declared.get(var)
        key = "initial" if v is not None and v.causality in ("input", "output") else "parameters"
        section = entry.get(key)
        if section is None:
            section = LDict()
            section.origin = (file, item.sourceline)
            entry[key] = section
            entry.origins[key] = section.origin
        section[var] = value
        section.origins[var] = (file, item.sourceline)


def _connection(node: Any, variables: dict[str, Any], file: str) -> LDict:
    ends = _children(node, "Variable")
    if len(ends) != 2:
        raise SSPFileError(file, node.sourceline, f"VariableConnection: expected two <Variable>, found {len(ends)}")
    named = []
    for end in ends:
        sim, var = end.get("simulator") or "", end.get("name") or ""
        if sim not in variables:
            raise SSPFileError(file, end.sourceline, f"simulator {clip(repr(sim))}: no such simulator")
        v = variables[sim].get(var)
        if v is None:
            raise SSPFileError(file, end.sourceline, f"{sim} has no variable {clip(repr(var))}")
        named.append((sim, var, v.causality))
    (a, va, ca), (b, vb, cb) = named
    if ca == "output" and cb == "input":
        src, dst = f"{a}.{va}", f"{b}.{vb}"
    elif cb == "output" and ca == "input":
        src, dst = f"{b}.{vb}", f"{a}.{va}"
    else:
        raise SSPFileError(
            file,
            node.sourceline,
            f"VariableConnection {a}.{va} ({ca}) - {b}.{vb} ({cb}): expected an output and an input",
        )
    item = LDict({"from": src, "to": dst})
    item.origin = (file, node.sourceline)
    item.origins = {k: item.origin for k in item}
    return item
