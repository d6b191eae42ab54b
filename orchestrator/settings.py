"""Settings classes: a dataclass field per scenario key, with its default written once.

A component that takes settings (the real-time pacer, the HIL bridge, fault injection, the
metrics) declares them as a dataclass whose fields use :func:`setting`; the scenario schema is
derived from it (orchestrator.scenario.schema.Obj.of), so the file's keys, their defaults and
bounds, the generated JSON Schema and the scenario reference in docs all come from that one place.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from typing import Any


def setting(
    default: Any = dataclasses.MISSING,
    doc: str = "",
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    choices: tuple[str, ...] | None = None,
) -> Any:
    """A dataclass field that is also a scenario key.

    Parameters
    ----------
    default : Any, optional
        The default; none means the key is required.
    doc : str
        What it means, with its unit (shown by ``slfm schema`` and in docs/scenario-reference.md).
    gt, ge, lt : float, optional
        Bounds of a number.
    choices : tuple of str, optional
        The allowed values of a string.
    """
    meta = {"doc": doc, "gt": gt, "ge": ge, "lt": lt, "choices": choices}
    return dataclasses.field(default=default, metadata=meta)


def from_mapping(cls: type, values: dict[str, Any] | None) -> Any:
    """An instance of the settings class ``cls`` from checked scenario values (nested ones too)."""
    values = dict(values or {})
    hints = field_types(cls)
    for f in dataclasses.fields(cls):
        inner = hints[f.name]
        if isinstance(inner, type) and dataclasses.is_dataclass(inner) and isinstance(values.get(f.name), dict):
            values[f.name] = from_mapping(inner, values[f.name])
        elif f.name in values and values[f.name] is None and f.default is not dataclasses.MISSING:
            values[f.name] = f.default
    return cls(**{k: v for k, v in values.items() if k in hints})


def field_types(cls: type) -> dict[str, Any]:
    """Each field's type with ``| None`` removed (what the schema derives its check from)."""
    out = {}
    for name, hint in typing.get_type_hints(cls).items():
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        optional = typing.get_origin(hint) in (typing.Union, types.UnionType)
        out[name] = args[0] if optional and len(args) == 1 else hint
    return out
