"""What every check of a scenario shares: where each key came from, and the list of problems."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from orchestrator.scenario.schema import Ctx, did_you_mean, found
from orchestrator.scenario.yaml_lines import LDict, LList, Origin

__all__ = ["Checker", "did_you_mean", "found", "parse_endpoint"]


def _origin(tree: Any, path: Sequence[Any], default: Origin) -> Origin:
    """Origin of the deepest existing key on ``path``."""
    node, where = tree, default
    for key in path:
        if isinstance(node, LDict) and key in node:
            where = node.where(key)
            node = node[key]
        elif isinstance(node, LList) and isinstance(key, int) and key < len(node):
            where = node.where(key)
            node = node[key]
        else:
            break
    return where


def parse_endpoint(text: str) -> tuple[str, str | None]:
    """``slave.variable`` to its two parts; a bare name has no variable."""
    text = text.strip()
    if "." in text:
        slave, var = text.split(".", 1)
        return slave.strip(), var.strip()
    return text, None


class Checker:
    """Reports problems of one scenario variant, each located at the key path it concerns.

    Parameters
    ----------
    file : Path
        The scenario file (relative paths in it are relative to its folder).
    tree : LDict
        The merged, overridden tree of the variant.
    variant : str
    ctx : Ctx
        Where problems are collected (shared by the variants of a file).
    import_code : bool
        Import the Python slaves' modules (False: check their class strings only).
    """

    def __init__(self, file: Path, tree: LDict, variant: str, ctx: Ctx, import_code: bool = True) -> None:
        self.file, self.tree, self.variant, self.ctx = file, tree, variant, ctx
        self.import_code = import_code
        self.base = file.parent
        self.root_origin: Origin = (str(file), 1)

    def where(self, *path: Any) -> Origin:
        """File and line of the deepest key of ``path`` that exists."""
        return _origin(self.tree, path, self.root_origin)

    def add(self, path: Sequence[Any], message: str) -> None:
        """Record a problem at key ``path`` (list indices shown as ``[i]``)."""
        key = ".".join(str(p) for p in path)
        key = re.sub(r"\.(\d+)(?=\.|$)", r"[\1]", key)
        self.ctx.add(self.where(*path), key, message)

    def declared(self, name: str) -> bool:
        """True if the file declares a slave or signal ``name`` (whether or not it passed its checks)."""
        return any(
            isinstance(self.tree.get(k), dict) and self.tree[k].get(name) is not None for k in ("slaves", "signals")
        )

    @property
    def count(self) -> int:
        """Problems recorded so far (for every variant of the file, a repeated one each time)."""
        return len(self.ctx.problems) + self.ctx.more + self.ctx.merged + self.ctx.repeated
