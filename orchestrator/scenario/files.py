"""Scenario files: reading, ``extends``, variants and ``--set`` overrides, then complete validation.

:func:`load_scenario` returns one :class:`~orchestrator.scenario.model.Scenario` per variant, or
raises :class:`~orchestrator.errors.ScenarioError` listing every problem of the file at once, each
with file, line, key path, what was expected and what was found (the checks are in
orchestrator.scenario.checks).
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from orchestrator import files
from orchestrator.errors import InputError, Problem, ScenarioError, YAMLSyntaxError, clip
from orchestrator.scenario.checks import validate
from orchestrator.scenario.compiled import compile_slaves, nothing_to_compile
from orchestrator.scenario.model import Scenario
from orchestrator.scenario.schema import Ctx, did_you_mean, found
from orchestrator.scenario.spec import name_problem, safe_file_name
from orchestrator.scenario.system import expand_system
from orchestrator.scenario.yaml_lines import MAX_TEXT, LDict, LList, Origin, copy_tree, load, merge

__all__ = ["Scenario", "apply_override", "load_scenario", "merge", "parse_set"]


# ---------------------------------------------------------------------------------------- overrides
def parse_set(text: str) -> tuple[str, Any]:
    """``path.to.key=value`` with the value parsed as YAML (so 0.5 is a number, [1, 2] a list)."""
    if "=" not in text:
        raise ScenarioError([_cli_problem(text, "expected KEY=VALUE")])
    key, raw = text.split("=", 1)
    try:
        value = load(raw, "--set")
    except YAMLSyntaxError as exc:
        raise ScenarioError([_cli_problem(key, exc.message)]) from None
    return key.strip(), value


_STRUCTURAL = (
    "has no effect here: extends and variants are read before any override is applied; "
    "change them in the file (or write a variant for each case)"
)


def _structural(dotted: str) -> bool:
    """True for a key an override cannot change: the file's ``extends`` and ``variants``."""
    return dotted.split(".", 1)[0].strip() in ("extends", "variants")


def _cli_problem(key: str, message: str) -> Problem:
    return Problem("--set", None, key, message)


NAME_MAPS = ("parameters", "initial")
"""Keys of a slave whose keys are variable names, which may hold dots (``Spring_Joint.k``)."""


def key_parts(tree: Any, dotted: str) -> tuple[list[str], str | None]:
    """``dotted`` split into keys; under ``slaves.NAME.parameters`` or ``.initial`` the rest is one
    variable name, dots and all, unless a shorter name there holds a mapping or a list (its items by
    index: ``initial.0``) to descend into.

    Returns
    -------
    (list of str, str or None)
        The keys, and a problem when the key could mean two things (the longest existing name and a
        shorter one holding a mapping).
    """
    parts = dotted.split(".")
    if len(parts) <= 4 or parts[0] != "slaves" or parts[2] not in NAME_MAPS:
        return parts, None
    node = tree.get("slaves") if isinstance(tree, dict) else None
    for part in parts[1:3]:
        node = node.get(part) if isinstance(node, dict) else None
    names = node if isinstance(node, dict) else {}
    rest = parts[3:]
    prefixes = [".".join(rest[:n]) for n in range(len(rest), 0, -1)]
    existing = [p for p in prefixes if p in names]
    nested = [p for p in existing if p != prefixes[0] and isinstance(names[p], dict | list)]  # list: by index
    if prefixes[0] in names and nested:
        return parts, (
            f"names both {'.'.join(parts[:3])}.{prefixes[0]} and {nested[0]!r}'s key "
            f"{prefixes[0][len(nested[0]) + 1 :]!r}: rename one of them"
        )
    if nested and prefixes[0] not in names:
        cut = nested[0].count(".") + 1
        return [*parts[:3], nested[0], *rest[cut:]], None
    return [*parts[:3], prefixes[0]], None


def apply_override(tree: LDict, dotted: str, value: Any, origin: Origin, ctx: Ctx) -> None:
    """Replace the value at ``dotted`` (created if missing); list items are addressed by index."""
    parts, ambiguous = key_parts(tree, dotted)
    if ambiguous:
        ctx.add(origin, dotted, ambiguous)
        return
    node: Any = tree
    for i, part in enumerate(parts[:-1]):
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                ctx.add(origin, dotted, f"{'.'.join(parts[: i + 1])}: no list item {part!r}")
                return
            node = node[int(part)]
            continue
        if not isinstance(node, dict):
            ctx.add(origin, dotted, f"{'.'.join(parts[:i])} is {found(node)}, not a mapping")
            return
        if part not in node or not isinstance(node[part], dict | list):
            child = LDict()
            child.origin = origin
            node[part] = child
            if isinstance(node, LDict):
                node.origins[part] = origin
        node = node[part]
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            ctx.add(origin, dotted, f"no list item {last!r}")
            return
        node[int(last)] = value
        if isinstance(node, LList):
            node.origins[int(last)] = origin
        return
    node[last] = value
    if isinstance(node, LDict):
        node.origins[last] = origin


def _read_tree(path: Path, ctx: Ctx, chain: tuple[Path, ...] = (), cited: Origin | None = None) -> LDict | None:
    """Parse a scenario file and, recursively, the file it ``extends``; None after recording a problem.

    ``cited`` is where the file was named (the ``extends`` line of the file that extends it).
    """
    where, key = (cited, "extends") if cited else ((str(path), None), "")
    if path.suffix.lower() in (".ssp", ".ssd") and not cited:
        return _ssp_scenario(path, "ssp")
    if path.suffix.lower() == ".xml" and not cited:
        kind = _xml_kind(path, ctx)
        return _ssp_scenario(path, kind) if kind else None
    try:
        text = files.read_input(path, "scenario file", MAX_TEXT).decode("utf-8")
    except InputError as exc:
        ctx.add(where, key, str(exc))
        return None
    except UnicodeDecodeError as exc:
        hint = " (an FMU: `slfm info` shows its variables; a scenario names it in slaves.<name>.fmu)"
        ctx.add(
            where,
            key,
            f"not a text file (byte {exc.start} is not UTF-8): expected a YAML scenario"
            + (hint if path.suffix.lower() == ".fmu" else ""),
        )
        return None
    if text.lstrip("\ufeff \t\r\n").startswith("<") and not cited:  # XML by its content, whatever its name
        kind = _xml_kind(path, ctx)
        return _ssp_scenario(path, kind) if kind else None
    try:
        tree = load(text, str(path), cache=True)
    except YAMLSyntaxError as exc:
        ctx.add((exc.file, exc.line), "", exc.message)
        return None
    if not isinstance(tree, LDict):
        where = getattr(tree, "origin", (str(path), 1))
        ctx.add(where, "", f"expected a mapping at the top of the file, found {found(tree)}")
        return None
    parent = tree.get("extends")
    if parent is None:
        return tree
    if not isinstance(parent, str):
        ctx.add(tree.where("extends"), "extends", f"expected a file name, found {found(parent)}")
        return None
    base_path = (path.parent / parent).resolve()
    if base_path in (*chain, path.resolve()):
        ctx.add(tree.where("extends"), "extends", f"{parent} extends itself (through {', '.join(map(str, chain))})")
        return None
    base = _read_tree(base_path, ctx, (*chain, path.resolve()), tree.where("extends"))
    if base is None:
        return None
    del tree["extends"]
    tree.origins.pop("extends", None)
    if "variants" in tree:  # a file's own variants replace the base's, they do not merge with them
        base.pop("variants", None)
    return merge(base, tree)


_XML_KINDS = {
    "OspSystemStructure": "osp",
    "SystemStructureDescription": "ssp",
}
_XML_OTHERS = {
    "fmiModelDescription": "an FMI model description (the modelDescription.xml inside an .fmu): slfm runs "
    "the .fmu itself (slaves.NAME.fmu), and `slfm info FILE.fmu` lists its variables",
    "OspModelDescription": "an OSP model description (variable groups of one FMU): slfm reads the system "
    "structure (OspSystemStructure.xml) that names the FMUs",
    "ssv:ParameterSet": "an SSP parameter set: name it in slaves.NAME.parameters_from or system.parameter_sets",
}
_XML_PEEK = 4096  # bytes read to find the root element


def _xml_kind(path: Path, ctx: Ctx) -> str | None:
    """``osp`` or ``ssp`` for an XML file slfm runs as a system; None after saying what else it is."""
    import re

    where = (str(path), None)
    try:
        head = files.read_input(path, "scenario file", MAX_TEXT)[:_XML_PEEK].decode("utf-8", "replace")
    except InputError as exc:
        ctx.add(where, "", str(exc))
        return None
    body = re.sub(r"<\?.*?\?>|<!--.*?-->|<!DOCTYPE[^>]*>", "", head, flags=re.S)
    match = re.search(r"<\s*([A-Za-z_][\w.:-]*)", body)
    tag = match.group(1) if match else None
    local = tag.rsplit(":", 1)[-1] if tag else None
    if local in _XML_KINDS:
        return _XML_KINDS[local]
    what = _XML_OTHERS.get(local or "") or _XML_OTHERS.get(tag or "")
    if what is None:
        what = f"an XML file whose root element is <{clip(tag, 40)}>" if tag else "not an XML document slfm knows"
    ctx.add(
        where,
        "",
        f"{what}; slfm runs a scenario (YAML), an SSP file (.ssp, .ssd) or an OSP system structure "
        "(OspSystemStructure.xml)",
    )
    return None


def _ssp_scenario(path: Path, kind: str) -> LDict:
    """The scenario an SSP or OSP file is on its own: its system, its experiment, every output recorded."""
    where = (str(path), None)
    system = LDict({kind: path.name})
    system.origin, system.origins = where, {kind: where}
    tree = LDict(name=safe_file_name(path.stem), system=system, time=LDict(), slaves=LDict(), connections=LList())
    tree.origin = where
    tree.origins = {k: where for k in tree}
    for value in tree.values():
        if isinstance(value, LDict | LList):
            value.origin = where
    return tree


def load_scenario(
    path: str | Path,
    sets: Sequence[str] = (),
    variant: str | None = None,
    import_code: bool = True,
    order: bool = True,
) -> list[Scenario]:
    """Load, override and validate a scenario file.

    Parameters
    ----------
    path : str or Path
        The YAML file.
    sets : sequence of str
        ``path.to.key=value`` overrides, applied last (after a variant's own overrides).
    variant : str, optional
        Only this variant.
    import_code : bool
        Import the modules of Python slaves (default). False checks what can be checked without
        running any code the scenario names; the scenarios returned then lack their Python slaves.
    order : bool
        Refuse an algebraic loop of the scenario's algorithm (default). False for what needs no
        evaluation order (an SSP export).

    Returns
    -------
    list of Scenario
        One per variant (one named ``main`` if the file has none).

    Raises
    ------
    ScenarioError
        Listing every problem found, in every variant.
    """
    path = Path(path)
    ctx = Ctx()
    tree = _read_tree(path, ctx)
    if tree is None:
        raise ScenarioError(ctx.problems, ctx.more)
    overrides_cli = [parse_set(text) for text in sets]
    for key, _ in overrides_cli:
        if _structural(key):
            ctx.add(("--set", None), key, _STRUCTURAL)
    variants = tree.pop("variants", None) or LDict()
    variants_origin = tree.origins.pop("variants", (str(path), None))
    if not isinstance(variants, LDict):  # every mapping the loader makes is one
        ctx.add(variants_origin, "variants", f"expected a mapping of variant names, found {found(variants)}")
        variants = LDict()
    names = list(variants) or ["main"]
    if variant is not None:
        if variant not in names:
            ctx.add(variants_origin, "variants", f"no variant {variant!r}{did_you_mean(variant, names)}")
            raise ScenarioError(ctx.problems, ctx.more)
        names = [variant]
    scenarios = []
    asked: Origin | None = None  # where compiled: true was given (a variant's, the file's, --set)
    compiled_any = False
    kept: dict[str, str] = {}
    for name in names:
        overrides = variants.get(name) or {}
        branch = copy_tree(tree)
        if not isinstance(overrides, dict):
            ctx.add(
                variants.where(name), f"variants.{name}", f"expected a mapping of overrides, found {found(overrides)}"
            )
            continue
        if name_problem(name):
            ctx.add(variants.where(name), f"variants.{name}", name_problem(name) or "")
            continue
        for key, value in overrides.items():
            origin = overrides.where(key) if isinstance(overrides, LDict) else variants_origin
            if _structural(str(key)):
                ctx.add(origin, f"variants.{name}.{key}", _STRUCTURAL)
                continue
            apply_override(branch, str(key), copy.deepcopy(value), origin, ctx)
        # The command line has the last word, over the file and over the variant.
        for key, value in overrides_cli:
            if not _structural(key):
                apply_override(branch, key, copy.deepcopy(value), ("--set", None), ctx)
        if "system" in branch and not expand_system(branch, path, ctx):
            continue
        compilation = None
        if branch.get("compiled") is True:  # before validation: the twins are checked as any FMU slave
            asked = branch.where("compiled")
            compilation = compile_slaves(branch)
            compiled_any = compiled_any or bool(compilation.compiled)
            kept.update(compilation.kept)
        scenario = validate(path, branch, name, ctx, import_code, order)
        if scenario is not None:
            scenario.compilation = compilation
            scenarios.append(scenario)
    # One variant asked for alone (--variant, a sweep's run) may have nothing to compile while others
    # do: its run log says so. A whole file with nothing to compile is a mistake.
    if asked is not None and not compiled_any and variant is None:
        ctx.add(asked, "compiled", nothing_to_compile(kept))
    if ctx.problems:
        raise ScenarioError(ctx.problems, ctx.more)
    return scenarios
