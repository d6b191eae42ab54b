"""A small declarative schema for scenario files.

Each spec checks one value, records every problem it finds (file, line, key path, expected, found)
and returns the normalised value, so one pass reports everything wrong with a file.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import typing
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from orchestrator.errors import Problem
from orchestrator.scenario.yaml_lines import Origin
from orchestrator.settings import field_types

INVALID = object()
"""Returned by a spec for a value that failed (its problem is already recorded)."""


MAX_PROBLEMS = 1000
"""Problems kept for the report; more are counted (validation time stays linear in the input)."""


class Ctx:
    """Collects problems while a scenario is checked (each once, at most :data:`MAX_PROBLEMS` kept)."""

    def __init__(self) -> None:
        self.problems: list[Problem] = []
        self.more = 0  # problems found beyond MAX_PROBLEMS
        self._seen: set[Problem] = set()
        self._required: set[tuple[str, str]] = set()
        self.merged = 0  # problems not shown because an earlier one says the same
        self.repeated = 0  # problems another variant of the file recorded already (shown once)

    def add(self, origin: Origin, path: str, message: str) -> None:
        """Record a problem at ``origin`` for key path ``path``."""
        problem = Problem(origin[0], origin[1], path, message)
        if problem in self._seen:
            self.repeated += 1
            return
        if message.startswith("is required") and (origin[0], path) in self._required:
            self.merged += 1  # one missing value, one message: the first (a check that knows why) says it
            return
        if message.startswith("is required"):
            self._required.add((origin[0], path))
        if len(self.problems) >= MAX_PROBLEMS:
            self.more += 1
            return
        self._seen.add(problem)
        self.problems.append(problem)


def found(value: Any) -> str:
    """How a found value is shown in messages."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return f"{type(value).__name__} {value!r}"


def _abbreviates(word: str, option: str) -> bool:
    """True if the letters of ``word`` appear in ``option`` in order, starting with its first (ctrl, controller)."""
    if len(word) < 3 or not option.startswith(word[0]):
        return False
    rest = iter(option)
    return all(ch in rest for ch in word)


def did_you_mean(word: str, options: list[str]) -> str:
    """A ``; did you mean 'x'?`` suffix, or an empty string."""
    close = difflib.get_close_matches(str(word), options, n=1, cutoff=0.6)
    if not close:
        close = [o for o in options if _abbreviates(str(word).lower(), o.lower())][:1]
    return f"; did you mean {close[0]!r}?" if close else ""


class Spec:
    """Base: accept anything."""

    @property
    def expected(self) -> str:
        """What a value must be, for messages (a class attribute in checks whose text is fixed)."""
        return "any value"

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        """Normalised ``value``, or :data:`INVALID` after recording why."""
        return value

    def fail(self, value: Any, path: str, origin: Origin, ctx: Ctx, expected: str | None = None) -> Any:
        ctx.add(origin, path, f"expected {expected or self.expected}, found {found(value)}")
        return INVALID

    def json_schema(self) -> dict[str, Any]:
        """This check as JSON Schema (draft 2020-12), for editors; see ``slfm schema``."""
        return {}


@dataclass
class Num(Spec):
    """A finite number with optional bounds."""

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    integer: bool = False

    @property
    def expected(self) -> str:
        what = "an integer" if self.integer else "a number"
        bounds = [f"> {self.gt:g}" if self.gt is not None else "", f">= {self.ge:g}" if self.ge is not None else ""]
        bounds.append(f"< {self.lt:g}" if self.lt is not None else "")
        text = " and ".join(b for b in bounds if b)
        return f"{what} {text}".strip()

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return self.fail(value, path, origin, ctx)
        if self.integer and not isinstance(value, int):
            return self.fail(value, path, origin, ctx)
        if isinstance(value, int) and abs(value) > 2**63:
            return self.fail(value, path, origin, ctx, f"{self.expected} (of magnitude at most 2^63)")
        if not math.isfinite(value):
            return self.fail(value, path, origin, ctx, f"{self.expected} (finite)")
        if (
            (self.gt is not None and not value > self.gt)
            or (self.ge is not None and not value >= self.ge)
            or (self.lt is not None and not value < self.lt)
        ):
            return self.fail(value, path, origin, ctx)
        return int(value) if self.integer else float(value)

    def json_schema(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": "integer" if self.integer else "number"}
        for key, bound in (("exclusiveMinimum", self.gt), ("minimum", self.ge), ("exclusiveMaximum", self.lt)):
            if bound is not None:
                out[key] = bound
        return out


class Str(Spec):
    """A string."""

    expected = "a string"

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        return value if isinstance(value, str) else self.fail(value, path, origin, ctx)

    def json_schema(self) -> dict[str, Any]:
        return {"type": "string"}


class Bool(Spec):
    """true or false."""

    expected = "true or false"

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        return value if isinstance(value, bool) else self.fail(value, path, origin, ctx)

    def json_schema(self) -> dict[str, Any]:
        return {"type": "boolean"}


@dataclass
class Enum(Spec):
    """One of a fixed set of strings."""

    choices: tuple[str, ...]

    @property
    def expected(self) -> str:
        return "one of " + ", ".join(self.choices)

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        if value in self.choices:
            return value
        hint = did_you_mean(value, list(self.choices)) if isinstance(value, str) else ""
        ctx.add(origin, path, f"expected {self.expected}, found {found(value)}{hint}")
        return INVALID

    def json_schema(self) -> dict[str, Any]:
        return {"enum": list(self.choices)}


@dataclass
class ListOf(Spec):
    """A list whose items all match ``item``."""

    item: Spec
    min_len: int = 0

    @property
    def expected(self) -> str:
        return "a list" + (f" of at least {self.min_len} items" if self.min_len else "")

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        if not isinstance(value, list) or len(value) < self.min_len:
            return self.fail(value, path, origin, ctx)
        where = getattr(value, "where", lambda i: origin)
        out = [self.item.check(v, f"{path}[{i}]", where(i), ctx) for i, v in enumerate(value)]
        return INVALID if any(v is INVALID for v in out) else out

    def json_schema(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": "array", "items": self.item.json_schema()}
        if self.min_len:
            out["minItems"] = self.min_len
        return out


@dataclass
class MapOf(Spec):
    """A mapping with free keys (names) and values matching ``value``."""

    value: Spec
    key_check: Callable[[str], str | None] | None = None
    key_pattern: str = ""  # what key_check accepts, for the JSON Schema
    expected = "a mapping"

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        if value is None:
            return {}
        if not isinstance(value, dict):
            return self.fail(value, path, origin, ctx)
        where = getattr(value, "where", lambda k: origin)
        out = {}
        for k, v in value.items():
            if v is None:  # an explicit null removes what a base file or variant set (a slave, a signal)
                continue
            sub = f"{path}.{k}" if path else str(k)
            problem = self.key_check(k) if self.key_check else None
            if problem:
                ctx.add(where(k), sub, problem)
                continue
            out[k] = self.value.check(v, sub, where(k), ctx)
        return out

    def json_schema(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": ["object", "null"], "additionalProperties": self.value.json_schema()}
        if self.key_pattern:
            out["propertyNames"] = {"pattern": self.key_pattern}
        return out


@dataclass
class Field:
    """A key of an :class:`Obj`."""

    spec: Spec
    required: bool = False
    default: Any = None
    doc: str = ""


@dataclass
class Obj(Spec):
    """A mapping with known keys; unknown keys are problems with a suggestion."""

    fields: dict[str, Field] = field(default_factory=dict)
    doc: str = ""
    unknown: Callable[[str, Any], str | None] | None = None  # the message for an unknown key and its value
    expected = "a mapping"

    @classmethod
    def of(cls, settings: type, doc: str = "") -> Obj:
        """The mapping of a settings dataclass (orchestrator.settings): a key per field, its default,
        bounds and documentation taken from the field, so they are written once."""
        return _obj_of(settings, doc)

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        if value is None:
            value = {}
        if not isinstance(value, dict):
            return self.fail(value, path, origin, ctx)
        where = getattr(value, "where", lambda k: origin)
        out: dict[str, Any] = {}
        bad = False
        for k in value:
            if k not in self.fields:
                sub = f"{path}.{k}" if path else str(k)
                hint = self.unknown(str(k), value[k]) if self.unknown else None
                ctx.add(
                    where(k),
                    sub,
                    hint
                    or f"unknown key {k!r}{did_you_mean(str(k), list(self.fields))} "
                    f"(expected one of: {', '.join(self.fields)})",
                )
                bad = True
        for name, f in self.fields.items():
            sub = f"{path}.{name}" if path else name
            if name not in value:
                if f.required:
                    ctx.add(getattr(value, "origin", origin), sub, f"is required ({f.doc or f.spec.expected})")
                    bad = True
                out[name] = f.default
                continue
            if value[name] is None and f.default is None and not f.required:
                out[name] = None  # an explicit null means "not given" (it can remove what a base file set)
                continue
            out[name] = f.spec.check(value[name], sub, where(name), ctx)
            bad = bad or out[name] is INVALID
        return INVALID if bad else out

    def json_schema(self) -> dict[str, Any]:
        properties = {}
        for name, f in self.fields.items():
            prop = dict(f.spec.json_schema())
            if f.doc:
                prop["description"] = f.doc
            if _json_value(f.default):
                prop["default"] = f.default
            properties[name] = prop
        out: dict[str, Any] = {"type": ["object", "null"], "properties": properties, "additionalProperties": False}
        required = [n for n, f in self.fields.items() if f.required]
        if required:
            out["required"] = required
        if self.doc:
            out["description"] = self.doc
        return out


@dataclass
class Either(Spec):
    """The first of several specs whose shape fits (decided by ``pick``)."""

    pick: Callable[[Any], Spec | None]
    expected_text: str = ""
    alternatives: tuple[Spec, ...] = ()  # what pick can return, for the JSON Schema

    @property
    def expected(self) -> str:
        return self.expected_text

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        spec = self.pick(value)
        if spec is None:
            return self.fail(value, path, origin, ctx)
        return spec.check(value, path, origin, ctx)

    def json_schema(self) -> dict[str, Any]:
        return {"anyOf": [a.json_schema() for a in self.alternatives], "description": self.expected_text}


def _json_value(value: Any) -> bool:
    """True for a default worth writing into the JSON Schema (given, and finite if a number)."""
    if value is None or value == {} or value == []:
        return False
    return not (isinstance(value, float) and not math.isfinite(value))


def _spec_of(hint: Any, meta: Any) -> Spec:
    """The check of one settings field, from its type and its :func:`~orchestrator.settings.setting` bounds."""
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        return Obj.of(hint)
    if hint is bool:
        return Bool()
    if hint in (int, float):
        return Num(gt=meta.get("gt"), ge=meta.get("ge"), lt=meta.get("lt"), integer=hint is int)
    if hint is str:
        return Enum(tuple(meta["choices"])) if meta.get("choices") else Str()
    if typing.get_origin(hint) is dict:
        return MapOf(Spec())
    raise TypeError(f"no scenario check for a settings field of type {hint!r}")


def _obj_of(cls: type, doc: str = "") -> Obj:
    """The :class:`Obj` of a settings dataclass: a key per field, its default and bounds from the field."""
    types_ = field_types(cls)
    fields = {}
    for f in dataclasses.fields(cls):
        required = f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        default = None if required or f.default is dataclasses.MISSING else f.default
        if dataclasses.is_dataclass(default) and not isinstance(default, type):  # the checked tree stays plain data
            default = dataclasses.asdict(default)
        fields[f.name] = Field(
            _spec_of(types_[f.name], f.metadata), required=required, default=default, doc=f.metadata.get("doc", "")
        )
    return Obj(fields, doc=doc or (cls.__doc__ or "").strip().splitlines()[0])
