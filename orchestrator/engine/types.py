"""The value types of slave variables and the rules for connecting one type to another.

Names are FMI 3.0's: ``Float64 Float32 Int8 UInt8 Int16 UInt16 Int32 UInt32 Int64 UInt64 Boolean
Enumeration String Binary``. FMI 2.0's ``Real`` and ``Integer`` are ``Float64`` and ``Int32``.

A connection may join a type to itself or widen it: any integer (and Boolean, and Enumeration) to a
float, Float32 to Float64, an integer to an integer type whose range holds it. Anything else (a float
into an integer, a number into a Boolean, a wider integer into a narrower one) needs an explicit
conversion on the connection: ``convert: round | floor | ceil | truncate`` into an integer, or
``threshold: x`` (true when the value is greater than x) into a Boolean; at run time a value that
does not fit the destination's range is an error, never a silent wrap-around. A ``Clock`` (FMI 3.0)
carries whether it ticked at a communication point; it connects to clocks only (and a number into a
clock ticks it where the number is not 0: scenario signals; checks refuse other sources).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

FLOATS = ("Float64", "Float32")
SIGNED = ("Int8", "Int16", "Int32", "Int64")
UNSIGNED = ("UInt8", "UInt16", "UInt32", "UInt64")
INTEGERS = (*SIGNED, *UNSIGNED)
TYPES = (*FLOATS, *INTEGERS, "Boolean", "Enumeration", "String", "Binary", "Clock")
ALIASES = {"Real": "Float64", "Integer": "Int32"}
CONVERSIONS = ("round", "floor", "ceil", "truncate")

RANGES: dict[str, tuple[int, int]] = {
    **{f"Int{b}": (-(2 ** (b - 1)), 2 ** (b - 1) - 1) for b in (8, 16, 32, 64)},
    **{f"UInt{b}": (0, 2**b - 1) for b in (8, 16, 32, 64)},
    "Enumeration": (-(2**63), 2**63 - 1),
    "Boolean": (0, 1),
}


class TypeRuleError(ValueError):
    """A connection between two types that the rules above do not allow (the message says why)."""


def canonical(name: str) -> str:
    """The FMI 3.0 name of a type (``Real`` -> ``Float64``); unknown names raise ValueError."""
    name = ALIASES.get(name, name)
    if name not in TYPES:
        raise ValueError(f"unknown variable type {name!r}: expected one of {', '.join(TYPES)} (or Real, Integer)")
    return name


def is_number(t: str) -> bool:
    """Floats, integers, Enumeration and Boolean (0 or 1)."""
    return t in FLOATS or t in RANGES


def widens(src: str, dst: str) -> bool:
    """True if every value of ``src`` is a value of ``dst`` (no conversion needed)."""
    if src == dst:
        return True
    if dst in FLOATS:
        return (src in RANGES) or (src == "Float32" and dst == "Float64")
    if dst in RANGES and src in RANGES and dst != "Boolean":
        (lo_s, hi_s), (lo_d, hi_d) = RANGES[src], RANGES[dst]
        return lo_d <= lo_s and hi_s <= hi_d
    return False


def converter(src: str, dst: str, convert: str | None, threshold: float | None) -> Callable[[object], object] | None:
    """The function a connection applies to its values, or None when none is needed.

    Raises
    ------
    TypeRuleError
        The types cannot be joined as asked; the message says what would make it valid.
    """
    if convert is not None and threshold is not None:
        raise TypeRuleError("give either convert or threshold, not both")
    if "Clock" in (src, dst) and src != dst:
        if src == "Clock" or not is_number(src):
            raise TypeRuleError("a clock connects only to a clock")
        return bool  # a number into a clock (a scenario signal): it ticks where the value is not 0
    if widens(src, dst):
        if convert is not None or threshold is not None:
            raise TypeRuleError(f"{src} into {dst} needs no conversion; remove convert/threshold")
        return None
    if not (is_number(src) and is_number(dst)):
        raise TypeRuleError(f"{src} cannot be connected to {dst}")
    if dst == "Boolean":
        if threshold is None:
            raise TypeRuleError(f"{src} into Boolean narrows: add threshold: x (true when the value is > x)")
        x = float(threshold)

        def above(v: Any) -> bool:
            return v > x

        return above
    if convert is None:
        hint = "convert: round (or floor, ceil, truncate)"
        raise TypeRuleError(f"{src} into {dst} narrows: add {hint} to the connection")
    if threshold is not None:
        raise TypeRuleError(f"threshold only converts into Boolean, not {dst}")
    rounding: dict[str, Callable[[Any], int]] = {
        "round": _round_half_away,
        "floor": math.floor,
        "ceil": math.ceil,
        "truncate": math.trunc,
    }
    to_int = rounding[convert]
    lo, hi = RANGES[dst]

    def convert_value(v: object) -> int:
        if isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"{v!r} has no {dst} value")
        n = to_int(v)
        if not lo <= n <= hi:
            raise ValueError(f"{v!r} is outside the range of {dst} [{lo}, {hi}]")
        return n

    return convert_value


def _round_half_away(v: float) -> int:
    """Nearest integer, halves away from zero (C's lround), not Python's round-half-even."""
    return math.floor(v + 0.5) if v >= 0 else -math.floor(-v + 0.5)


def parse_start(t: str, text: str | None) -> object:
    """A start value from its description text, as a value of type ``t`` (None if there is none)."""
    if text in (None, ""):
        return None
    if t in FLOATS:
        return float(text)
    if t == "Boolean":
        return text in ("true", "1")
    if t in RANGES:
        return int(text)
    if t == "Binary":
        return bytes.fromhex(text)
    return text


def from_float(t: str) -> Callable[[float], int] | None:
    """How a number that travelled as float64 (the HIL protocol) becomes a value of type ``t`` again."""
    if t == "Boolean":
        return lambda v: v != 0.0
    if t in RANGES:
        return round  # an integer sent as float64 is exact; round() gives it back as an int
    return None
