"""DCP slave descriptions (``.dcpx``): read one (or the one inside a zip) and write one for an FMU.

A description names the slave (uuid), its op modes, time resolutions, heartbeat interval, the host and
port of its UDP/IPv4 control channel and its variables: name, value reference, causality, DCP data
type, start value and unit. :func:`read` checks what the master relies on and names the file, the
line and the element of anything wrong; :func:`for_fmu` derives the description of an FMU put behind
``slfm hil-emulator --protocol dcp`` (the same text the slave writes, so a scenario can be validated
before the slave runs).
"""

from __future__ import annotations

import uuid as uuidlib
import zipfile
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

from orchestrator.engine.slave import Variable
from orchestrator.errors import InputError, clip
from orchestrator.slaves.dcp import pdu as dp

MAX_BYTES = 4 << 20
MAX_VARIABLES = 1024

# DCP's XML element of each data type, and the FMI type name a scenario sees
ELEMENTS = {
    "Uint8": ("uint8", "UInt8"),
    "Uint16": ("uint16", "UInt16"),
    "Uint32": ("uint32", "UInt32"),
    "Uint64": ("uint64", "UInt64"),
    "Int8": ("int8", "Int8"),
    "Int16": ("int16", "Int16"),
    "Int32": ("int32", "Int32"),
    "Int64": ("int64", "Int64"),
    "Float32": ("float32", "Float32"),
    "Float64": ("float64", "Float64"),
}
_FROM_FMI = {fmi: element for element, (_, fmi) in ELEMENTS.items()} | {"Boolean": "Uint8", "Enumeration": "Int64"}


class DescriptionError(InputError):
    """A .dcpx file that cannot be used: the message names the file, the line and what is wrong."""


@dataclass(frozen=True)
class DcpVariable:
    """One variable of a DCP slave."""

    name: str
    vr: int
    causality: str  # input, output, parameter
    data_type: int  # a key of pdu.DATA_TYPES
    start: float | None = None
    unit: str | None = None
    initialization: bool = False  # an output available in the initialization superstate
    depends: tuple[int, ...] = ()  # an initialization output: the inputs (value references) it depends on

    @property
    def fmi_type(self) -> str:
        """The type a scenario sees (FMI 3.0 names)."""
        return ELEMENTS[_element_of(self.data_type)][1]


@dataclass
class Description:
    """What a master needs of a slave description."""

    file: str
    name: str
    uuid: str
    op_modes: tuple[str, ...]
    resolutions: list[tuple[int, int]]  # (numerator, denominator) a slave accepts; empty: any (a range)
    ranges: list[tuple[int, int, int]] = field(default_factory=list)  # (numerator from, to, denominator)
    host: str = "127.0.0.1"
    port: int = 0
    heartbeat: float | None = None  # seconds; the slave monitors the master's INF_state within it
    variables: dict[str, DcpVariable] = field(default_factory=dict)
    variable_steps: bool = False

    def interface(self) -> dict[str, Variable]:
        """The slave's variables as the orchestrator declares them."""
        return {
            v.name: Variable(v.name, v.causality, unit=v.unit, type=v.fmi_type, start=v.start)
            for v in self.variables.values()
        }

    def steps_for(self, h: float) -> tuple[int, int, int] | None:
        """(numerator, denominator, steps) with h = steps * numerator / denominator, or None."""
        target = Fraction(h).limit_denominator(10**9)
        for num, den in self.resolutions:
            steps = target / Fraction(num, den)
            if steps.denominator == 1 and 1 <= steps.numerator < 2**32 and float(steps * Fraction(num, den)) == h:
                return num, den, int(steps)
        for lo, hi, den in self.ranges:
            ticks = target * den
            if ticks.denominator == 1 and lo <= ticks.numerator <= hi and float(Fraction(ticks.numerator, den)) == h:
                return ticks.numerator, den, 1
        return None


def _element_of(data_type: int) -> str:
    name = dp.DATA_TYPES[data_type][0]
    return next(e for e, (n, _) in ELEMENTS.items() if n == name)


def read(path: Path) -> Description:
    """The description in a .dcpx file, or in the one .dcpx file of a zip.

    Raises
    ------
    DescriptionError
        Not found, too large, not well-formed, not a DCP 1.0 description, or missing what the master needs.
    """
    path = Path(path)
    if not path.is_file():
        raise DescriptionError(f"{path}: no such file (a .dcpx slave description, or a zip holding one)")
    if path.stat().st_size > MAX_BYTES and not zipfile.is_zipfile(path):
        raise DescriptionError(f"{path}: larger than {MAX_BYTES >> 20} MiB; refusing to parse it")
    if zipfile.is_zipfile(path):
        with zipfile.ZipFile(path) as z:
            names = [i for i in z.infolist() if i.filename.lower().endswith(".dcpx")]
            if len(names) != 1:
                found = ", ".join(i.filename for i in names) or "none"
                raise DescriptionError(f"{path}: a zip must hold exactly one .dcpx file; found {found}")
            if names[0].file_size > MAX_BYTES:
                raise DescriptionError(f"{path}!{names[0].filename}: larger than {MAX_BYTES >> 20} MiB")
            return parse(z.read(names[0]), f"{path}!{names[0].filename}")
    return parse(path.read_bytes(), str(path))


def parse(data: bytes, file: str) -> Description:
    """A description from the bytes of a .dcpx file named ``file`` (for messages)."""
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        raise DescriptionError(f"{file}, line {exc.lineno}: not well-formed XML: {clip(exc.msg)}") from None

    def fail(node: Any, message: str) -> DescriptionError:
        return DescriptionError(f"{file}, line {node.sourceline}: {message}")

    def number(node: Any, key: str, default: int | None = None, low: int = 0, high: int = 2**32 - 1) -> int:
        text = node.get(key)
        if text is None:
            if default is None:
                raise fail(node, f"<{node.tag}> needs attribute {key}")
            return default
        try:
            value = int(text)
        except ValueError:
            raise fail(node, f"<{node.tag}> {key}={clip(text)!r}: expected an integer") from None
        if not low <= value <= high:
            raise fail(node, f"<{node.tag}> {key}={value}: expected {low} to {high}")
        return value

    if root.tag != "dcpSlaveDescription":
        raise fail(root, f"the root element is <{clip(root.tag)}>, expected <dcpSlaveDescription>")
    major, minor = root.get("dcpMajorVersion"), root.get("dcpMinorVersion")
    if (major, minor) != ("1", "0"):
        raise fail(root, f"DCP version {major}.{minor}: this master speaks DCP 1.0")
    try:
        uuid = str(uuidlib.UUID(root.get("uuid") or ""))
    except ValueError:
        raise fail(root, f"uuid={clip(root.get('uuid'))!r} is not a UUID") from None
    op = root.find("OpMode")
    if op is None:
        raise fail(root, "no <OpMode>")
    modes = tuple(
        m
        for tag, m in (("HardRealTime", "HRT"), ("SoftRealTime", "SRT"), ("NonRealTime", "NRT"))
        if op.find(tag) is not None
    )
    nrt = op.find("NonRealTime")
    variable_steps = False
    resolutions: list[tuple[int, int]] = []
    ranges: list[tuple[int, int, int]] = []
    res = root.find("TimeRes")
    if res is None:
        raise fail(root, "no <TimeRes>")
    for r in res.findall("Resolution"):
        resolutions.append((number(r, "numerator", 1, 1), number(r, "denominator", 1000, 1)))
    for r in res.findall("ResolutionRange"):
        ranges.append(
            (number(r, "numeratorFrom", None, 1), number(r, "numeratorTo", None, 1), number(r, "denominator", None, 1))
        )
    heartbeat = None
    interval = root.find("Heartbeat/MaximumPeriodicInterval")
    flags = root.find("CapabilityFlags")
    if flags is not None:
        variable_steps = flags.get("canHandleVariableSteps") in ("true", "1")
        if interval is not None and flags.get("canMonitorHeartbeat") in ("true", "1"):
            heartbeat = number(interval, "numerator", 1, 1) / number(interval, "denominator", 1, 1)
    if nrt is not None and nrt.get("fixedSteps") in ("false", "0"):
        variable_steps = True
    control = root.find("TransportProtocols/UDP_IPv4/Control")
    if control is None:
        raise fail(root, "no <TransportProtocols><UDP_IPv4><Control host=... port=...>: this master speaks UDP/IPv4")
    host = control.get("host") or ""
    if not host:
        raise fail(control, "<Control> needs attribute host")
    port = number(control, "port", None, 0, 65535)
    variables: dict[str, DcpVariable] = {}
    vrs: set[int] = set()
    nodes = root.findall("Variables/Variable")
    if len(nodes) > MAX_VARIABLES:
        raise fail(root, f"{len(nodes)} variables; at most {MAX_VARIABLES}")
    for v in nodes:
        name = v.get("name") or ""
        if not name:
            raise fail(v, "<Variable> needs attribute name")
        if name in variables:
            raise fail(v, f"variable {clip(name)!r} is declared twice")
        vr = number(v, "valueReference", None, 0, 2**64 - 1)
        if vr in vrs:
            raise fail(v, f"valueReference {vr} of {clip(name)!r} is used twice")
        vrs.add(vr)
        kinds = [
            c for c in v if isinstance(c.tag, str) and c.tag in ("Input", "Output", "Parameter", "StructuralParameter")
        ]
        if len(kinds) != 1:
            raise fail(v, f"variable {clip(name)!r} needs exactly one of <Input>, <Output>, <Parameter>")
        kind = kinds[0]
        typed = [c for c in kind if isinstance(c.tag, str) and c.tag not in ("Dimensions", "Dependencies")]
        if len(typed) != 1 or typed[0].tag not in ELEMENTS:
            found = typed[0].tag if typed else "nothing"
            raise fail(kind, f"variable {clip(name)!r}: expected one of {', '.join(ELEMENTS)}, found {clip(found)}")
        if kind.find("Dimensions") is not None:
            raise fail(kind, f"variable {clip(name)!r} is an array (<Dimensions>): only scalars are exchanged")
        t = typed[0]
        tag = str(t.tag)
        start = t.get("start")
        try:
            start_value = None if start is None else float(start.split()[0])
        except (ValueError, IndexError):
            raise fail(t, f"variable {clip(name)!r}: start={clip(start)!r} is not a number") from None
        causality = {"Input": "input", "Output": "output"}.get(str(kind.tag), "parameter")
        variables[name] = DcpVariable(
            name,
            vr,
            causality,
            dp.DATA_TYPE[ELEMENTS[tag][0]],
            start_value,
            t.get("unit"),
            kind.get("initialization") in ("true", "1"),
        )
    return Description(
        file,
        root.get("dcpSlaveName") or "",
        uuid,
        modes,
        resolutions,
        ranges,
        host,
        port,
        heartbeat,
        variables,
        variable_steps,
    )


def slave_uuid(fmu_guid: str, name: str) -> str:
    """The DCP uuid of an FMU put behind our slave: fixed by the FMU's guid (so validation and slave agree)."""
    return str(uuidlib.uuid5(uuidlib.NAMESPACE_URL, f"slfm-dcp:{fmu_guid}:{name}"))


def write(
    name: str,
    uuid: str,
    variables: list[DcpVariable],
    host: str,
    port: int,
    resolution: tuple[int, int] = (1, 1000),
    heartbeat: float | None = 1.0,
) -> str:
    """The .dcpx text of a slave with SRT and NRT, any time resolution 1/denominator, UDP/IPv4 on host:port."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<dcpSlaveDescription dcpMajorVersion="1" dcpMinorVersion="0" dcpSlaveName={quoteattr(name)} '
        f'uuid="{uuid}" generationTool="slfm-cosim" variableNamingConvention="flat">',
        "    <OpMode>",
        "        <SoftRealTime/>",
        '        <NonRealTime defaultSteps="1" fixedSteps="false" minSteps="1" maxSteps="1000000"/>',
        "    </OpMode>",
    ]
    units = sorted({v.unit for v in variables if v.unit})
    if units:
        lines += [
            "    <UnitDefinitions>",
            *(f"        <Unit name={quoteattr(u)}/>" for u in units),
            "    </UnitDefinitions>",
        ]
    num, den = resolution
    lines += [
        "    <TimeRes>",
        f'        <Resolution numerator="{num}" denominator="{den}" fixed="false" recommended="true"/>',
        f'        <ResolutionRange numeratorFrom="1" numeratorTo="1000000" denominator="{den}"/>',
        "    </TimeRes>",
    ]
    if heartbeat:
        h = Fraction(heartbeat).limit_denominator(1000)
        lines += [
            "    <Heartbeat>",
            f'        <MaximumPeriodicInterval numerator="{h.numerator}" denominator="{h.denominator}"/>',
            "    </Heartbeat>",
        ]
    lines += [
        "    <TransportProtocols>",
        "        <UDP_IPv4>",
        f'            <Control host="{host}" port="{port}"/>',
        f'            <DAT_input_output host="{host}"><AvailablePort port="{port}"/></DAT_input_output>',
        "        </UDP_IPv4>",
        "    </TransportProtocols>",
        '    <CapabilityFlags canAcceptConfigPdus="true" canHandleReset="true" canHandleVariableSteps="true" '
        f'canMonitorHeartbeat="{"true" if heartbeat else "false"}"/>',
        "    <Variables>",
    ]
    for v in variables:
        element = _element_of(v.data_type)
        start = "" if v.start is None and v.causality == "output" else f' start="{_number(v.start or 0.0, element)}"'
        unit = f" unit={quoteattr(v.unit)}" if v.unit and element.startswith("Float") else ""
        kind = {"input": "Input", "output": "Output"}[v.causality]
        init = ' initialization="true"' if v.initialization else ""
        # the standard asks an initialization output for its dependencies there, and none in Run
        deps = "".join(f'<Dependency vr="{d}" dependencyKind="dependent"/>' for d in v.depends)
        tail = f"<Dependencies><Initialization>{deps}</Initialization></Dependencies>" if v.initialization else ""
        lines += [
            f'        <Variable name={quoteattr(v.name)} valueReference="{v.vr}">',
            f"            <{kind}{init}><{element}{start}{unit}/>{tail}</{kind}>",
            "        </Variable>",
        ]
    lines += ["    </Variables>", "</dcpSlaveDescription>", ""]
    return "\n".join(lines)


def _number(value: float, element: str) -> str:
    return repr(float(value)) if element.startswith("Float") else str(int(value))


def fmu_variables(variables: dict[str, Variable]) -> list[DcpVariable]:
    """The DCP variables of an FMU's scalar numeric inputs and outputs (outputs first, then inputs)."""
    usable = [v for v in variables.values() if not v.shape and v.type in _FROM_FMI]
    outputs = [v for v in usable if v.causality == "output"]
    inputs = [v for v in usable if v.causality == "input"]
    input_vrs = tuple(range(len(outputs) + 1, len(outputs) + len(inputs) + 1))
    out: list[DcpVariable] = []
    for vr, v in enumerate([*outputs, *inputs], start=1):
        start = v.start if isinstance(v.start, int | float) else None
        data_type = dp.DATA_TYPE[ELEMENTS[_FROM_FMI[v.type]][0]]
        output = v.causality == "output"
        depends = input_vrs if output and v.feedthrough else ()
        out.append(DcpVariable(v.name, vr, v.causality, data_type, start, v.unit, output, depends))
    return out


def for_fmu(
    path: Path, host: str = "127.0.0.1", port: int = 0, offer: list[str] | None = None, heartbeat: float | None = 1.0
) -> tuple[str, list[DcpVariable], str]:
    """(uuid, variables, .dcpx text) of an FMU put behind our DCP slave (``offer``: only these variables)."""
    from orchestrator.slaves.fmu.description import describe_fmu, read_description

    md = read_description(path)
    guid = getattr(md, "guid", None) or getattr(md, "instantiationToken", None) or path.name
    variables = fmu_variables(describe_fmu(path))
    if offer is not None:
        unknown = [n for n in offer if n not in {v.name for v in variables}]
        if unknown:
            raise DescriptionError(f"{path.name} has no numeric input or output {', '.join(unknown)}")
        variables = [v for v in variables if v.name in offer]
    uuid = slave_uuid(str(guid), path.stem)
    return uuid, variables, write(path.stem, uuid, variables, host, port, heartbeat=heartbeat)
