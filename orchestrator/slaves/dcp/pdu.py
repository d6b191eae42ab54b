"""DCP 1.0 protocol data units (PDUs) as they travel in one UDP/IPv4 datagram each.

Layouts follow the Distributed Co-Simulation Protocol 1.0 (Modelica Association, 2019), little-endian,
without the 4-byte length prefix DCP uses only on stream transports (TCP). Every request (STC_*, CFG_*,
INF_*) begins ``type_id u8 | pdu_seq_id u16 | receiver u8``; a response (RSP_*) ``type_id u8 |
resp_seq_id u16 | sender u8``; a notification ``type_id u8 | sender u8``; a data PDU ``type_id u8 |
pdu_seq_id u16 | data_id u16 | payload``. docs/hil-protocol.md lists every field.

A receiver checks the size, the type and every enumerated field before it reads anything else; DCP has no
checksum and no authentication, so a PDU that passes these checks is trusted as it is.
"""

from __future__ import annotations

import struct
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from orchestrator.errors import ProtocolError

MAJOR, MINOR = 1, 0

# PDU type ids
STC_REGISTER, STC_DEREGISTER, STC_PREPARE, STC_CONFIGURE, STC_INITIALIZE = 0x01, 0x02, 0x03, 0x04, 0x05
STC_RUN, STC_DO_STEP, STC_SEND_OUTPUTS, STC_STOP, STC_RESET = 0x06, 0x07, 0x08, 0x09, 0x0A
CFG_TIME_RES, CFG_STEPS, CFG_INPUT, CFG_OUTPUT, CFG_CLEAR = 0x20, 0x21, 0x22, 0x23, 0x24
CFG_TARGET_NETWORK_INFORMATION, CFG_SOURCE_NETWORK_INFORMATION, CFG_SCOPE = 0x25, 0x26, 0x2B
INF_STATE, INF_ERROR = 0x80, 0x81
RSP_ACK, RSP_NACK, RSP_STATE_ACK, RSP_ERROR_ACK = 0xB0, 0xB1, 0xB2, 0xB3
NTF_STATE_CHANGED = 0xE0
DAT_INPUT_OUTPUT = 0xF0

_REQ = ("seq", "receiver")
_STC = (*_REQ, "state")
_NET = (*_REQ, "data_id", "transport", "port", "ip")
_LAYOUTS: dict[int, tuple[str, str, tuple[str, ...]]] = {
    # type: (name, struct format of the whole PDU, field names after type_id)
    STC_REGISTER: ("STC_register", "<BHBB16sBBB", (*_STC, "uuid", "op_mode", "major", "minor")),
    STC_DEREGISTER: ("STC_deregister", "<BHBB", _STC),
    STC_PREPARE: ("STC_prepare", "<BHBB", _STC),
    STC_CONFIGURE: ("STC_configure", "<BHBB", _STC),
    STC_INITIALIZE: ("STC_initialize", "<BHBB", _STC),
    STC_RUN: ("STC_run", "<BHBBq", (*_STC, "start_time")),
    STC_DO_STEP: ("STC_do_step", "<BHBBI", (*_STC, "steps")),
    STC_SEND_OUTPUTS: ("STC_send_outputs", "<BHBB", _STC),
    STC_STOP: ("STC_stop", "<BHBB", _STC),
    STC_RESET: ("STC_reset", "<BHBB", _STC),
    CFG_TIME_RES: ("CFG_time_res", "<BHBII", (*_REQ, "numerator", "denominator")),
    CFG_STEPS: ("CFG_steps", "<BHBIH", (*_REQ, "steps", "data_id")),
    CFG_INPUT: ("CFG_input", "<BHBHHQB", (*_REQ, "data_id", "pos", "target_vr", "source_data_type")),
    CFG_OUTPUT: ("CFG_output", "<BHBHHQ", (*_REQ, "data_id", "pos", "source_vr")),
    CFG_CLEAR: ("CFG_clear", "<BHB", _REQ),
    CFG_TARGET_NETWORK_INFORMATION: ("CFG_target_network_information", "<BHBHBHI", _NET),
    CFG_SOURCE_NETWORK_INFORMATION: ("CFG_source_network_information", "<BHBHBHI", _NET),
    CFG_SCOPE: ("CFG_scope", "<BHBHB", (*_REQ, "data_id", "scope")),
    INF_STATE: ("INF_state", "<BHB", _REQ),
    INF_ERROR: ("INF_error", "<BHB", _REQ),
    RSP_ACK: ("RSP_ack", "<BHB", ("seq", "sender")),
    RSP_NACK: ("RSP_nack", "<BHBHH", ("seq", "sender", "exp_seq", "error")),
    RSP_STATE_ACK: ("RSP_state_ack", "<BHBB", ("seq", "sender", "state")),
    RSP_ERROR_ACK: ("RSP_error_ack", "<BHBH", ("seq", "sender", "error")),
    NTF_STATE_CHANGED: ("NTF_state_changed", "<BBB", ("sender", "state")),
    DAT_INPUT_OUTPUT: ("DAT_input_output", "<BHH", ("seq", "data_id")),
}
_STRUCTS = {t: struct.Struct(fmt) for t, (_, fmt, _) in _LAYOUTS.items()}
NAMES = {t: name for t, (name, _, _) in _LAYOUTS.items()}
SIZES = {t: s.size for t, s in _STRUCTS.items()}
"""Exact size of each PDU in bytes (for DAT_input_output: its fixed part, before the payload)."""

REQUESTS = frozenset(t for t in _LAYOUTS if t < 0xB0)
MAX_PAYLOAD = 8192
MAX_SIZE = SIZES[DAT_INPUT_OUTPUT] + MAX_PAYLOAD

STATES = {
    0x00: "ALIVE",
    0x01: "CONFIGURATION",
    0x02: "PREPARING",
    0x03: "PREPARED",
    0x04: "CONFIGURING",
    0x05: "CONFIGURED",
    0x06: "INITIALIZING",
    0x07: "INITIALIZED",
    0x08: "SENDING_I",
    0x09: "SYNCHRONIZING",
    0x0A: "SYNCHRONIZED",
    0x0B: "RUNNING",
    0x0C: "COMPUTING",
    0x0D: "COMPUTED",
    0x0E: "SENDING_D",
    0x0F: "STOPPING",
    0x10: "STOPPED",
    0x11: "ERROR_HANDLING",
    0x12: "ERROR_RESOLVED",
}
STATE = {name: code for code, name in STATES.items()}
ERROR_STATES = (STATE["ERROR_HANDLING"], STATE["ERROR_RESOLVED"])

OP_MODES = {0: "HRT", 1: "SRT", 2: "NRT"}
OP_MODE = {name: code for code, name in OP_MODES.items()}
SCOPES = {0: "Initialization_Run_NonRealTime", 1: "Initialization", 2: "Run"}
UDP_IPV4 = 0

ERRORS = {
    0x0000: "NONE",
    0x1001: "PROTOCOL_ERROR_GENERIC",
    0x1002: "PROTOCOL_ERROR_HEARTBEAT_MISSED",
    0x1003: "PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE",
    0x1004: "PROTOCOL_ERROR_PROPERTY_VIOLATED",
    0x1005: "PROTOCOL_ERROR_STATE_TRANSITION_IN_PROGRESS",
    0x2001: "INVALID_LENGTH",
    0x2002: "INVALID_LOG_CATEGORY",
    0x2003: "INVALID_LOG_LEVEL",
    0x2004: "INVALID_LOG_MODE",
    0x2005: "INVALID_MAJOR_VERSION",
    0x2006: "INVALID_MINOR_VERSION",
    0x2007: "INVALID_NETWORK_INFORMATION",
    0x2008: "INVALID_OP_MODE",
    0x2009: "INVALID_PAYLOAD",
    0x200A: "INVALID_SCOPE",
    0x200B: "INVALID_SOURCE_DATA_TYPE",
    0x200C: "INVALID_START_TIME",
    0x200D: "INVALID_STATE_ID",
    0x200E: "INVALID_STEPS",
    0x200F: "INVALID_TIME_RESOLUTION",
    0x2010: "INVALID_TRANSPORT_PROTOCOL",
    0x2011: "INVALID_UUID",
    0x2012: "INVALID_VALUE_REFERENCE",
    0x2013: "INVALID_SEQUENCE_ID",
    0x3001: "INCOMPLETE_CONFIG_GAP_INPUT_POS",
    0x3002: "INCOMPLETE_CONFIG_GAP_OUTPUT_POS",
    0x3003: "INCOMPLETE_CONFIG_GAP_TUNABLE_POS",
    0x3004: "INCOMPLETE_CONFIG_NW_INFO_INPUT",
    0x3005: "INCOMPLETE_CONFIG_NW_INFO_OUTPUT",
    0x3006: "INCOMPLETE_CONFIG_NW_INFO_TUNABLE",
    0x3007: "INCOMPLETE_CONFIG_SCOPE",
    0x3008: "INCOMPLETE_CONFIG_STEPS",
    0x3009: "INCOMPLETE_CONFIG_TIME_RESOLUTION",
    0x300A: "INCOMPLETE_CONFIGURATION",
    0x4001: "NOT_SUPPORTED_LOG_ON_NOTIFICATION",
    0x4002: "NOT_SUPPORTED_LOG_ON_REQUEST",
    0x4003: "NOT_SUPPORTED_VARIABLE_STEPS",
    0x4004: "NOT_SUPPORTED_TRANSPORT_PROTOCOL",
    0x4005: "NOT_SUPPORTED_PDU",
    0x4006: "NOT_SUPPORTED_PDU_SIZE",
}
ERROR = {name: code for code, name in ERRORS.items()}

DATA_TYPES = {  # DCP data type id: (name, struct code)
    0: ("uint8", "B"),
    1: ("uint16", "H"),
    2: ("uint32", "I"),
    3: ("uint64", "Q"),
    4: ("int8", "b"),
    5: ("int16", "h"),
    6: ("int32", "i"),
    7: ("int64", "q"),
    8: ("float32", "f"),
    9: ("float64", "d"),
}
DATA_TYPE = {name: code for code, (name, _) in DATA_TYPES.items()}

_ENUMS: dict[str, tuple[Mapping[int, object], str]] = {
    "state": (STATES, "state id"),
    "op_mode": (OP_MODES, "op mode"),
    "scope": (SCOPES, "scope"),
    "source_data_type": (DATA_TYPES, "data type"),
}


def state_name(code: int) -> str:
    """``RUNNING`` for 0x0B; an unknown id as hex."""
    return STATES.get(code, f"0x{code:02X}")


def error_name(code: int) -> str:
    """``INVALID_UUID (0x2011)``; an unknown code as hex."""
    return f"{ERRORS.get(code, 'unknown error')} (0x{code:04X})"


@dataclass(frozen=True)
class Pdu:
    """A decoded PDU: its type id, its fields by name (see the layouts above) and a data PDU's payload."""

    type: int
    fields: dict[str, int | bytes] = field(default_factory=dict)
    payload: bytes = b""

    def __getitem__(self, key: str) -> int:
        value = self.fields[key]
        assert isinstance(value, int), key
        return value

    @property
    def name(self) -> str:
        """The PDU's name in the standard, e.g. ``STC_register``."""
        return NAMES[self.type]


def make(kind: int, payload: bytes = b"", /, **fields: int | bytes) -> Pdu:
    """A PDU of type ``kind``; every field of its layout must be given."""
    names = _LAYOUTS[kind][2]
    missing = [n for n in names if n not in fields]
    extra = [n for n in fields if n not in names]
    if missing or extra:
        raise ValueError(f"{NAMES[kind]}: missing fields {missing}, unknown fields {extra}")
    return Pdu(kind, {n: fields[n] for n in names}, payload)


def encode(pdu: Pdu) -> bytes:
    """The datagram of a PDU (sequence numbers are taken modulo 2^16).

    Raises
    ------
    ProtocolError
        A field out of its range, or a payload larger than :data:`MAX_PAYLOAD`.
    """
    fields = dict(pdu.fields)
    for key in ("seq", "exp_seq"):
        if key in fields:
            fields[key] = int(fields[key]) & 0xFFFF
    if len(pdu.payload) > MAX_PAYLOAD:
        raise ProtocolError(f"{pdu.name}: payload of {len(pdu.payload)} bytes exceeds {MAX_PAYLOAD}")
    try:
        head = _STRUCTS[pdu.type].pack(pdu.type, *(fields[n] for n in _LAYOUTS[pdu.type][2]))
    except (struct.error, KeyError) as exc:
        raise ProtocolError(f"{NAMES.get(pdu.type, pdu.type)}: cannot encode {fields}: {exc}") from None
    return head + pdu.payload


def decode(data: bytes) -> Pdu:
    """Parse and check one datagram.

    Raises
    ------
    ProtocolError
        An empty or oversized datagram, an unknown or unsupported type id, a size other than the type's,
        an enumerated field (state, op mode, scope, data type, transport protocol) with an unknown value.
    """
    if not data:
        raise ProtocolError("an empty datagram")
    if len(data) > MAX_SIZE:
        raise ProtocolError(f"datagram of {len(data)} bytes is longer than any PDU accepted ({MAX_SIZE})")
    kind = data[0]
    if kind not in _LAYOUTS:
        raise ProtocolError(f"unknown or unsupported PDU type id 0x{kind:02X}")
    name, _, names = _LAYOUTS[kind]
    size = SIZES[kind]
    if kind == DAT_INPUT_OUTPUT:
        if len(data) < size:
            raise ProtocolError(f"{name} of {len(data)} bytes is shorter than its fixed part ({size})")
    elif kind in (CFG_TARGET_NETWORK_INFORMATION, CFG_SOURCE_NETWORK_INFORMATION) and len(data) >= 7 and data[6]:
        raise ProtocolError(f"{name}: transport protocol {data[6]} is not supported (only UDP_IPv4, 0)")
    elif len(data) != size:
        raise ProtocolError(f"{name} of {len(data)} bytes; the standard's layout has {size}")
    values = _STRUCTS[kind].unpack_from(data)[1:]
    fields = dict(zip(names, values, strict=True))
    for key, (known, what) in _ENUMS.items():
        if key in fields and fields[key] not in known:
            raise ProtocolError(f"{name}: unknown {what} {fields[key]}")
    return Pdu(kind, fields, bytes(data[size:]) if kind == DAT_INPUT_OUTPUT else b"")


def newer(seq: int, last: int) -> bool:
    """True if 16-bit sequence number ``seq`` comes after ``last`` (wrap-around order)."""
    return 0 < ((seq - last) & 0xFFFF) < 0x8000


def ahead(seq: int, last: int) -> int:
    """How far ``seq`` is after ``last`` modulo 2^16 (0: the same; above 0x7FFF: behind)."""
    return (seq - last) & 0xFFFF


def payload_format(types: Sequence[int]) -> struct.Struct:
    """The struct of a data payload holding values of these DCP data types, in position order."""
    return struct.Struct("<" + "".join(DATA_TYPES[t][1] for t in types))


def pack_values(fmt: struct.Struct, types: Sequence[int], values: Sequence[float]) -> bytes:
    """A payload; integer types take the value rounded toward zero.

    Raises
    ------
    ProtocolError
        A value that does not fit its type.
    """
    try:
        return fmt.pack(*(v if DATA_TYPES[t][1] in "fd" else int(v) for t, v in zip(types, values, strict=True)))
    except (struct.error, ValueError, OverflowError) as exc:
        raise ProtocolError(f"cannot pack {list(values)[:8]} as {[DATA_TYPES[t][0] for t in types]}: {exc}") from None


def unpack_values(fmt: struct.Struct, payload: bytes) -> tuple[float, ...]:
    """The values of a payload; ProtocolError if its size is not the configured one."""
    if len(payload) != fmt.size:
        raise ProtocolError(f"DAT_input_output payload of {len(payload)} bytes; the configuration has {fmt.size}")
    return fmt.unpack(payload)


def ip_to_int(address: str) -> int:
    """``127.0.0.1`` as the uint32 DCP carries (0x7F000001; little-endian on the wire)."""
    parts = [int(p) for p in address.split(".")]
    return (parts[0] << 24) | (parts[1] << 16) | (parts[2] << 8) | parts[3]


def int_to_ip(value: int) -> str:
    """The dotted address of a network-information uint32."""
    return ".".join(str((value >> s) & 0xFF) for s in (24, 16, 8, 0))
