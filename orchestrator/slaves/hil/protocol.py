"""The UDP packet of the hardware bridge (layout in docs/hil-protocol.md).

Every packet is one datagram, little-endian::

    magic 4s "SLFM" | version u8 | kind u8 | flags u16 | seq u32 | sent f64 | echo_seq u32 |
    echo_sent f64 | sim_time f64 | n u16 | reserved u16 | payload (n float64, or n bytes of text) |
    crc32 u32 of everything before it

A receiver checks size, magic, version, kind, length and CRC before it looks at anything else, and
never evaluates or unpickles what it receives: a packet that fails is counted and dropped.

With a shared key (optional), flag AUTH is set and a 16-byte tag, HMAC-SHA256 of every byte before
it truncated to 16 bytes, sits between payload and CRC; a receiver with a key refuses a packet
without a valid tag before it uses anything in it. HELLO and WELCOME are signed with the key itself,
the packets of a link with a key derived from it and the random session id the HELLO carries
(:func:`session_key`), so packets recorded from an earlier link cannot be replayed into a later one.
"""

from __future__ import annotations

import hashlib
import hmac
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
FLAG_AUTH = 4  # a tag (HMAC-SHA256, 16 bytes) follows the payload
TAG_SIZE = 16

_HEADER = struct.Struct("<4sBBHIdIddHH")
HEADER_SIZE = _HEADER.size  # 44
MAX_VALUES = 1024
MAX_SIZE = HEADER_SIZE + 8 * MAX_VALUES + TAG_SIZE + 4
MAX_NAMES = 256  # signals one HELLO or WELCOME may declare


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


def _tag(key: bytes, body: bytes) -> bytes:
    return hmac.new(key, body, hashlib.sha256).digest()[:TAG_SIZE]


def session_key(key: bytes, session: str) -> bytes:
    """The key of one link's COMMAND, MEASUREMENT and BYE packets: ``key`` bound to the HELLO's session id."""
    return hmac.new(key, b"slfm-hil-session:" + session.encode("ascii"), hashlib.sha256).digest()


def encode(p: Packet, key: bytes | None = None) -> bytes:
    """The datagram for a packet (signed with ``key`` if one is given)."""
    if p.kind in TEXT_KINDS:
        payload = p.text.encode("utf-8")
        n = len(payload)
    else:
        payload = struct.pack(f"<{len(p.values)}d", *p.values)
        n = len(p.values)
    if n > (8 * MAX_VALUES if p.kind in TEXT_KINDS else MAX_VALUES):
        raise ProtocolError(f"payload of {n} items is too large")
    flags = (p.flags | FLAG_AUTH) if key else (p.flags & ~FLAG_AUTH)
    head = _HEADER.pack(
        MAGIC,
        VERSION,
        p.kind,
        flags,
        p.seq & 0xFFFFFFFF,
        p.sent,
        p.echo_seq & 0xFFFFFFFF,
        p.echo_sent,
        p.sim_time,
        n,
        0,
    )
    body = head + payload
    if key:
        body += _tag(key, body)
    return body + struct.pack("<I", zlib.crc32(body))


def decode(data: bytes, key: bytes | None = None) -> Packet:
    """Parse and check a datagram (and its tag, when ``key`` is given).

    Raises
    ------
    ProtocolError
        For anything but a well-formed packet of this protocol version; with a key, also for a
        packet without a valid tag, and without one for a packet that carries a tag.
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
    tag = TAG_SIZE if flags & FLAG_AUTH else 0
    if len(data) != HEADER_SIZE + size + tag + 4:
        raise ProtocolError(f"{KINDS[kind]} declares {n} items but the datagram has {len(data)} bytes")
    (crc,) = struct.unpack_from("<I", data, len(data) - 4)
    if crc != zlib.crc32(data[:-4]):
        raise ProtocolError("CRC mismatch: the datagram is corrupt")
    if key is not None:
        if not tag:
            raise ProtocolError(f"{KINDS[kind]} is not authenticated (no tag) but this link has a key")
        body = data[: -4 - TAG_SIZE]
        if not hmac.compare_digest(data[-4 - TAG_SIZE : -4], _tag(key, body)):
            raise ProtocolError(f"{KINDS[kind]} has a wrong tag: signed with another key, or forged")
    elif tag:
        raise ProtocolError(f"{KINDS[kind]} is authenticated but this side has no key (hil.key_env)")
    payload = data[HEADER_SIZE : HEADER_SIZE + size]
    flags &= ~FLAG_AUTH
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


def signals_text(inputs: list[str], outputs: list[str], session: str | None = None) -> str:
    """The HELLO/WELCOME text: ``in=a,b;out=c,d`` (and ``;session=ID`` in a signed HELLO)."""
    text = f"in={','.join(inputs)};out={','.join(outputs)}"
    return f"{text};session={session}" if session else text


def _names(text: str, part: str) -> list[str]:
    out = [n for n in part.split(",") if n]
    if len(out) > MAX_NAMES:
        raise ProtocolError(f"signal declaration declares {len(out)} signals; at most {MAX_NAMES}")
    if any(
        len(n) > 200 or not (n.isascii() and n.replace("_", "a").replace("(", "a").replace(")", "a").isalnum())
        for n in out
    ):
        raise ProtocolError(f"signal declaration {text[:80]!r} holds an invalid name")
    return out


def parse_hello(text: str) -> tuple[list[str], list[str], str | None]:
    """Inputs, outputs and session id (None if absent) of a HELLO or WELCOME text; ProtocolError otherwise."""
    parts: dict[str, str] = {}
    for part in text.split(";"):
        key, eq, value = part.partition("=")
        if not eq or key not in ("in", "out", "session") or key in parts:
            raise ProtocolError(f"signal declaration {text[:80]!r} is not 'in=...;out=...'")
        parts[key] = value
    if "in" not in parts or "out" not in parts:
        raise ProtocolError(f"signal declaration {text[:80]!r} is not 'in=...;out=...'")
    session = parts.get("session")
    if session is not None and not (8 <= len(session) <= 64 and all(c in "0123456789abcdef" for c in session)):
        raise ProtocolError(f"session id {session[:80]!r} is not 8 to 64 hexadecimal digits")
    return _names(text, parts["in"]), _names(text, parts["out"]), session


def parse_signals(text: str) -> tuple[list[str], list[str]]:
    """Inputs and outputs of a HELLO or WELCOME text (see :func:`parse_hello`)."""
    inputs, outputs, _ = parse_hello(text)
    return inputs, outputs
