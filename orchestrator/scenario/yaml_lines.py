"""Safe YAML loading that remembers where every key and list item came from, within limits.

Mappings load as :class:`LDict` and sequences as :class:`LList`; both carry ``origin`` (file, line)
of themselves and ``origins`` of their entries, so a validator can say "file:line: key: ...".
Overrides from ``--set`` or a variant keep their own origin.

Every document is bounded before it is built: its size, its nesting depth, the number of values
it expands to (aliases counted as often as they are used, so an alias bomb of a few hundred bytes
is refused rather than expanded), the keys of one mapping, and the digits of an integer.
"""

from __future__ import annotations

import copy
import re
from functools import lru_cache
from typing import Any

import yaml

from orchestrator.errors import YAMLSyntaxError, clip

Origin = tuple[str, int | None]

MAX_TEXT = 4 << 20  # characters of one document
MAX_DEPTH = 64  # nested mappings and lists
MAX_VALUES = 1_000_000  # values a document expands to, aliases expanded
MAX_KEYS = 10_000  # keys of one mapping
MAX_DIGITS = 64  # digits of an integer


class LDict(dict):
    """A dict with the origin of each key."""

    origin: Origin = ("?", None)

    def __init__(self, *args: Any, **kw: Any) -> None:
        super().__init__(*args, **kw)
        self.origins: dict[Any, Origin] = {}

    def where(self, key: Any) -> Origin:
        """Origin of ``key``, or of the mapping itself when the key is absent."""
        return self.origins.get(key, self.origin)


class LList(list):
    """A list with the origin of each item."""

    origin: Origin = ("?", None)

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        self.origins: list[Origin] = []

    def where(self, index: int) -> Origin:
        """Origin of item ``index``."""
        return self.origins[index] if index < len(self.origins) else self.origin


_EXPONENT = re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$")


def _line(node: yaml.Node) -> int:
    return node.start_mark.line + 1


def _expanded(node: yaml.Node, memo: dict[int, int]) -> int:
    """How many values ``node`` stands for once every alias in it is expanded."""
    key = id(node)
    if key not in memo:
        memo[key] = 1  # a recursive alias counts once instead of looping
        if isinstance(node, yaml.MappingNode):
            memo[key] = 1 + sum(_expanded(k, memo) + _expanded(v, memo) for k, v in node.value)
        elif isinstance(node, yaml.SequenceNode):
            memo[key] = 1 + sum(_expanded(child, memo) for child in node.value)
    return memo[key]


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [value for _, value in node.value]
    return list(node.value) if isinstance(node, yaml.SequenceNode) else []


def _culprit(root: yaml.Node, memo: dict[int, int]) -> yaml.Node:
    """Where an expansion past MAX_VALUES comes from: the smallest part that exceeds it on its own, else
    the largest value of the document."""
    node = root
    while True:
        big = max(_children(node), key=lambda child: memo[id(child)], default=None)
        if big is None or memo[id(big)] <= MAX_VALUES:
            return node if node is not root else (big or root)
        node = big


def _loader(file: str) -> type[yaml.SafeLoader]:
    class Loader(yaml.SafeLoader):
        depth = 0

        def compose_node(self, parent: Any, index: Any) -> Any:
            self.depth += 1
            try:
                if self.depth > MAX_DEPTH:
                    line = self.peek_event().start_mark.line + 1
                    raise YAMLSyntaxError(file, line, f"mappings and lists nested deeper than {MAX_DEPTH} levels")
                return super().compose_node(parent, index)
            finally:
                self.depth -= 1

        def compose_document(self) -> Any:
            node = super().compose_document()
            memo: dict[int, int] = {}
            if node is not None and (n := _expanded(node, memo)) > MAX_VALUES:
                why = f"the document expands to {n} values (aliases used over and over); at most {MAX_VALUES}"
                raise YAMLSyntaxError(file, _line(_culprit(node, memo)), why)
            return node

    def integer(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> int:
        digits = sum(ch.isdigit() for ch in node.value)
        if digits > MAX_DIGITS:
            raise YAMLSyntaxError(file, _line(node), f"an integer of {digits} digits; at most {MAX_DIGITS}")
        return loader.construct_yaml_int(node)

    def mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> LDict:
        out = LDict()
        out.origin = (file, node.start_mark.line + 1)
        loader.flatten_mapping(node)
        if len(node.value) > MAX_KEYS:
            raise YAMLSyntaxError(file, _line(node), f"a mapping of {len(node.value)} keys; at most {MAX_KEYS}")
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, str | int | float | bool) and key is not None:
                raise YAMLSyntaxError(file, key_node.start_mark.line + 1, f"a key must be a plain value, found {key!r}")
            if key in out:
                raise YAMLSyntaxError(
                    file,
                    key_node.start_mark.line + 1,
                    f"duplicate key {key!r} (first given on line {out.origins[key][1]})",
                )
            out[key] = loader.construct_object(value_node, deep=True)
            out.origins[key] = (file, key_node.start_mark.line + 1)
        return out

    def sequence(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> LList:
        out = LList(loader.construct_object(child, deep=True) for child in node.value)
        out.origin = (file, node.start_mark.line + 1)
        out.origins = [(file, child.start_mark.line + 1) for child in node.value]
        return out

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, mapping)
    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, sequence)
    Loader.add_constructor("tag:yaml.org,2002:int", integer)
    # YAML 1.2 reads 1e-3 and 1.0e9 as numbers; PyYAML (YAML 1.1) reads them as text (it wants 1.0e+9)
    Loader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT, list("-+0123456789"))
    # a date is no scenario value: kept as written, so the key's check names what it expected
    Loader.add_constructor("tag:yaml.org,2002:timestamp", lambda loader, node: node.value)
    return Loader


CACHED_TEXT = 1 << 20  # documents up to this many characters are kept parsed (16 of them)


def load(text: str, file: str, cache: bool = False) -> Any:
    """Parse YAML text; raises :class:`YAMLSyntaxError` with the line of a syntax error, a duplicate key
    or a limit exceeded (see the module's docstring).

    With ``cache`` the same text of the same file is parsed once per process and handed out as a
    deep copy (a sweep's worker reads its scenario files for every run; parsing costs far more than
    copying).
    """
    if len(text) > MAX_TEXT:
        raise YAMLSyntaxError(file, None, f"{len(text)} characters; a scenario has at most {MAX_TEXT}")
    if not cache or len(text) > CACHED_TEXT:
        return _parse(text, file)
    return copy_tree(_parsed(text, file))


def copy_tree(node: Any, memo: dict[int, Any] | None = None) -> Any:
    """A deep copy of a loaded tree (mappings, lists and their origins; the values are immutable
    scalars), shared nodes (YAML aliases) shared in the copy as in the original; several times
    faster than ``copy.deepcopy``."""
    if not isinstance(node, dict | list):
        return node
    memo = {} if memo is None else memo
    done = memo.get(id(node))
    if done is not None:
        return done
    out: Any
    if isinstance(node, dict):
        out = LDict() if isinstance(node, LDict) else {}
        memo[id(node)] = out
        for key, value in node.items():
            out[key] = copy_tree(value, memo)
    else:
        out = LList() if isinstance(node, LList) else []
        memo[id(node)] = out
        out.extend(copy_tree(value, memo) for value in node)
    if isinstance(node, LDict | LList):
        out.origin = node.origin
        out.origins = copy.copy(node.origins)
    return out


@lru_cache(maxsize=16)
def _parsed(text: str, file: str) -> Any:
    return _parse(text, file)


def _parse(text: str, file: str) -> Any:
    try:
        return yaml.load(text, Loader=_loader(file))
    except YAMLSyntaxError:
        raise
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        what = exc.problem or exc.context or "invalid YAML"
        raise YAMLSyntaxError(file, line, f"YAML syntax error: {what}") from None
    except yaml.YAMLError as exc:
        raise YAMLSyntaxError(file, None, f"YAML error: {clip(exc)}") from None
    except (ValueError, RecursionError) as exc:  # a value PyYAML's constructors cannot build
        raise YAMLSyntaxError(file, None, f"YAML error: {clip(exc)}") from None


def plain(value: Any) -> Any:
    """Deep copy into plain dicts and lists (for writing the resolved scenario)."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value


def merge(base: Any, child: Any) -> Any:
    """``child`` over ``base``: mappings merge key by key (recursively), anything else is replaced."""
    if not (isinstance(base, LDict) and isinstance(child, LDict)):
        return child
    out = LDict(base)
    out.origin = child.origin
    out.origins = dict(base.origins)
    for key, value in child.items():
        out[key] = merge(base[key], value) if key in base else value
        out.origins[key] = child.origins.get(key, child.origin)
    return out
