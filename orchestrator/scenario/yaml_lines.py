"""Safe YAML loading that remembers where every key and list item came from.

Mappings load as :class:`LDict` and sequences as :class:`LList`; both carry ``origin`` (file, line)
of themselves and ``origins`` of their entries, so a validator can say "file:line: key: ...".
Overrides from ``--set`` or a variant keep their own origin.
"""

from __future__ import annotations

from typing import Any

import yaml

from orchestrator.errors import YAMLSyntaxError

Origin = tuple[str, int | None]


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


def _loader(file: str) -> type[yaml.SafeLoader]:
    class Loader(yaml.SafeLoader):
        pass

    def mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> LDict:
        out = LDict()
        out.origin = (file, node.start_mark.line + 1)
        loader.flatten_mapping(node)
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
    return Loader


def load(text: str, file: str) -> Any:
    """Parse YAML text; raises :class:`YAMLSyntaxError` with the line of a syntax error or duplicate key."""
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
        raise YAMLSyntaxError(file, None, f"YAML error: {exc}") from None


def plain(value: Any) -> Any:
    """Deep copy into plain dicts and lists (for writing the resolved scenario)."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value
