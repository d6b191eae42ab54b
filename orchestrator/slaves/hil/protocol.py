"""The UDP packet of the hardware bridge (layout in docs/hil-protocol.md).

Every packet is one datagram, little-endian::

    magic 4s "SLFM" | version u8 | kind u8 | flags u16 | seq u32 | sent f64 | echo_seq u32 |
    echo_sent f64 | sim_time f64 | n u16 | reserved u16 | payload (n float64, or n bytes of text) |
    crc32 u32 of everything before it

A receiver checks size, magic, version, kind, length and CRC before it looks at anything else, and
never evaluates or unpickles what it receives: a packet that fails is counted and dropped.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

from orchestrator.errors import ProtocolError

MAGIC = b"SLFM"
VERSION = 1
HELLO, WELCOME, COMMAND, MEASUREMENT, BYE = 1, 2, 3, 4, 5
KINDS = {HELLO: "HELLO", WELCOME: "WELCOME", COMMAND: "COMMAND", MEASUREMENT: "MEASUREMENT", BYE: "BYE"}
TEXT_KINDS = (HELLO, WELCOME)
FLAG_SAFE = 1  # the sender is in its safe state (a bridge after a trip; a rig holding zero)
FLAG_FAULT = 2  # the sender refuses the exchange (for example a signal mismatch)

_HEADER = struct.Struct("<4sBBHIdIddHH")
HEADER_SIZE = _HEADER.size  # 44
MAX_VALUES = 1024
MAX_SIZE = HEADER_SIZE + 8 * MAX_VALUES + 4


@dataclass(frozen=True)
class Packet:
    """A decoded packet; ``values`` for COMMAND/MEASUREMENT, ``text`` for HELLO/WELCOME."""

    kind: int
    seq: int
    sent: float
    echo_seq: int = 0
    echo_sent: float = 0.0
    sim_time: float = 0.0
    values: tuple[float, ...] = ()
    text: str = ""
    flags: int = 0


def encode(p: Packet) -> bytes:
    """The datagram for a packet."""
    if p.kind in TEXT_KINDS:
        payload = p.text.encode("utf-8")
        n = len(payload)
    else:
        payload = struct.pack(f"<{len(p.values)}d", *p.values)
        n = len(p.values)
    if n > (8 * MAX_VALUES if p.kind in TEXT_KINDS else MAX_VALUES):
        raise ProtocolError(f"payload of {n} items is too large")
    head = _HEADER.pack(
        MAGIC,
        VERSION,
        p.kind,
        p.flags,
        p.seq & 0xFFFFFFFF,
        p.sent,
        p.echo_seq & 0xFFFFFFFF,
        p.echo_sent,
        p.sim_time,
        n,
        0,
    )
    body = head + payload
    return body + struct.pack("<I", zlib.crc32(body))


def decode(data: bytes) -> Packet:
    """Parse and check a datagram.

    Raises
    ------
    ProtocolError
        For anything but a well-formed packet of this protocol version.
    """
    if len(data) < HEADER_SIZE + 4:
        raise ProtocolError(f"datagram of {len(data)} bytes is shorter than a header ({HEADER_SIZE + 4})")
    if len(data) > MAX_SIZE:
        raise ProtocolError(f"datagram of {len(data)} bytes is longer than any packet ({MAX_SIZE})")
    magic, version, kind, flags, seq, sent, echo_seq, echo_sent, sim_time, n, _ = _HEADER.unpack_from(data)
    if magic != MAGIC:
        raise ProtocolError(f"bad magic {magic!r}, expected {MAGIC!r}")
    if version != VERSION:
        raise ProtocolError(f"protocol version {version}, expected {VERSION}")
    if kind not in KINDS:
        raise ProtocolError(f"unknown packet kind {kind}")
    size = n if kind in TEXT_KINDS else 8 * n
    if len(data) != HEADER_SIZE + size + 4:
        raise ProtocolError(f"{KINDS[kind]} declares {n} items but the datagram has {len(data)} bytes")
    (crc,) = struct.unpack_from("<I", data, len(data) - 4)
    if crc != zlib.crc32(data[:-4]):
        raise ProtocolError("CRC mismatch: the datagram is corrupt")
    payload = data[HEADER_SIZE:-4]
    if kind in TEXT_KINDS:
        try:
            text = payload.decode("utf-8")
        except UnicodeDecodeError:
            raise ProtocolError(f"{KINDS[kind]} text is not UTF-8") from None
        return Packet(kind, seq, sent, echo_seq, echo_sent, sim_time, (), text, flags)
    values = struct.unpack(f"<{n}d", payload)
    return Packet(kind, seq, sent, echo_seq, echo_sent, sim_time, values, "", flags)


def newer(seq: int, last: int) -> bool:
    """True if ``seq`` comes after ``last`` in 32-bit wrap-around order (RFC 1982 style)."""
    return 0 < ((seq - last) & 0xFFFFFFFF) < 0x80000000


def signals_text(inputs: list[str], outputs: list[str]) -> str:
    """The HELLO/WELCOME text: ``in=a,b;out=c,d``."""
    return f"in={','.join(inputs)};out={','.join(outputs)}"


def parse_signals(text: str) -> tuple[list[str], list[str]]:
    """Inverse of :func:`signals_text`; raises ProtocolError on anything else."""
    parts = dict(part.split("=", 1) for part in text.split(";") if "=" in part)
    if set(parts) != {"in", "out"}:
        raise ProtocolError(f"signal declaration {text[:80]!r} is not 'in=...;out=...'")

    def names(s: str) -> list[str]:
        out = [n for n in s.split(",") if n]
        if any(not n.replace("_", "a").replace("(", "a").replace(")", "a").isalnum() for n in out):
            raise ProtocolError(f"signal declaration {text[:80]!r} holds an invalid name")
        return out

    return names(parts["in"]), names(parts["out"])
