"""Reading and writing an FMU's variables of any type, arrays element by element.

The FMU slaves keep an untyped ctypes fast path for the common case (every bound variable a scalar
Float64); :class:`TypedAccess` serves every other binding: one getter or setter call per FMI type per
step, FMI 3.0 arrays read and written whole, values handed over as Python objects of their type
(float, int, bool, str, bytes) in bind order.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from orchestrator.engine.slave import Variable

# FMI 3.0 type -> the FMI 2.0 function family that carries it (FMI 2.0 has four).
FMI2_FAMILY = {
    "Float64": "Real",
    "Int32": "Integer",
    "Enumeration": "Integer",
    "Boolean": "Boolean",
    "String": "String",
}


@dataclass(frozen=True)
class Slot:
    """Where a bound name lives: its FMI type, value reference, element and array size."""

    type: str
    vr: int
    element: int  # position in the array (0 for a scalar)
    size: int  # elements of the value reference


def slots(variables: Mapping[str, Variable], vrs: Mapping[str, int], names: Sequence[str]) -> list[Slot]:
    """The slot of each bound name (an array element points into its array)."""
    out = []
    for name in names:
        v = variables[name]
        if v.element_of is not None:
            array, element = v.element_of
            size = 1
            for n in variables[array].shape:
                size *= n
            out.append(Slot(v.type, vrs[array], element, size))
        else:
            size = 1
            for n in v.shape:
                size *= n
            out.append(Slot(v.type, vrs[name], 0, size))
    return out


def is_plain(variables: Mapping[str, Variable], names: Sequence[str]) -> bool:
    """True if every name is a scalar Float64 (the FMU slaves' fast path)."""
    return all(
        variables[n].type == "Float64" and not variables[n].shape and variables[n].element_of is None for n in names
    )


class TypedAccess:
    """Get or set a fixed list of variables of any types in one call per type.

    Parameters
    ----------
    bound : list of Slot
        In bind order.
    family : callable
        ``family(fmi3_type)`` -> the name used by the FMPy getter and setter (``Float64`` or ``Real``).
    getter, setter : callable
        ``getter(family, vrs, n_values)`` -> flat list; ``setter(family, vrs, values)``.
    """

    def __init__(
        self,
        bound: list[Slot],
        family: Callable[[str], str],
        getter: Callable[[str, list[int], int], list[Any]],
        setter: Callable[[str, list[int], list[Any]], None],
    ) -> None:
        self._get, self._set = getter, setter
        # FMI 2.0 numbers value references per type: a reference is only unique within its family
        groups: dict[str, list[int]] = {}  # family -> value references, each once, in first-bound order
        sizes: dict[tuple[str, int], int] = {}
        for s in bound:
            fam = family(s.type)
            vrs = groups.setdefault(fam, [])
            if s.vr not in vrs:
                vrs.append(s.vr)
            sizes[(fam, s.vr)] = s.size
        self._groups = [(fam, vrs, sum(sizes[(fam, v)] for v in vrs)) for fam, vrs in groups.items()]
        offset = {}
        for g, (fam, vrs, _) in enumerate(self._groups):
            position = 0
            for vr in vrs:
                offset[(fam, vr)] = (g, position)
                position += sizes[(fam, vr)]
        where = [offset[(family(s.type), s.vr)] for s in bound]
        self._where = [(g, i + s.element) for (g, i), s in zip(where, bound)]
        self._casts = [_CASTS.get(s.type) for s in bound]
        covered = set(self._where)
        complete = all((g, i) in covered for g, (_, _, n) in enumerate(self._groups) for i in range(n))
        # What is written: when some elements of an array are not bound, the others keep the values
        # read before the first write (a getter may not be allowed before initialization, so it is
        # only called when needed).
        self._current: list[list[Any]] | None = [[None] * n for _, _, n in self._groups] if complete else None

    def read(self) -> list[Any]:
        """Every bound value, in bind order."""
        flat = [self._get(fam, vrs, n) for fam, vrs, n in self._groups]
        return [_value(flat[g][i], cast) for (g, i), cast in zip(self._where, self._casts)]

    def write(self, values: Sequence[Any]) -> None:
        """Set every bound value (an array that is bound element by element is written whole)."""
        if self._current is None:
            self._current = [self._get(fam, vrs, n) for fam, vrs, n in self._groups]
        for (g, i), value in zip(self._where, values):
            self._current[g][i] = value
        for (fam, vrs, _), group in zip(self._groups, self._current):
            self._set(fam, vrs, group)


def _value(raw: Any, cast: Callable[[Any], Any] | None) -> Any:
    return cast(raw) if cast is not None else raw


def _string(raw: Any) -> str:
    return raw.decode("utf-8", "replace") if isinstance(raw, bytes) else ("" if raw is None else str(raw))


_CASTS: dict[str, Callable[[Any], Any]] = {"Boolean": bool, "String": _string, "Float32": float}
