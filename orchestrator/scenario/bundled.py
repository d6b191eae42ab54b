"""Scenarios shipped with installed plugins, reachable by name (``slfm run paper_regulation``).

A path that exists always wins over a name. ``slfm scenarios`` lists what is bundled; ``slfm
scenarios --copy DIR`` writes the files out for editing (with the files they extend and read).
"""

from __future__ import annotations

from pathlib import Path

from orchestrator import files, plugins
from orchestrator.errors import InputError, Problem, ScenarioError, clip, shown

SUFFIXES = (".yaml", ".yml")


def bundled() -> dict[str, Path]:
    """Every bundled scenario by name (the file's stem), in the order the plugins registered them."""
    out: dict[str, Path] = {}
    for folder in plugins.registry().scenario_dirs:
        for path in sorted(folder.iterdir()):
            if path.suffix in SUFFIXES and path.is_file():
                out.setdefault(path.stem, path)
    return out


def resolve(text: str) -> Path:
    """The scenario file ``text`` names: a path if one exists, else a bundled scenario of that name.

    Raises
    ------
    ScenarioError
        Neither exists; the message says what was looked for.
    """
    too_long = files.path_problem(text)
    if too_long:
        raise InputError(f"scenario {too_long}")
    path = Path(text)
    if path.exists() or not text:
        return path
    name = path.stem if path.suffix in SUFFIXES else path.name
    if path.parent == Path(".") and path.suffix in (*SUFFIXES, ""):
        found = bundled().get(name)
        if found is not None:
            return found
    names = ", ".join(bundled()) or "none"
    raise ScenarioError(
        [
            Problem(
                clip(text),
                None,
                "",
                f"cannot read scenario file {shown(text)}: no such file, and no bundled scenario of that name "
                f"(bundled: {names}; `slfm scenarios` describes them)",
            )
        ]
    )


def description(path: Path) -> str:
    """The first line of a scenario's ``description:`` (read without validating the file)."""
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("description:"):
            return line.split(":", 1)[1].strip().strip("'\"")
    return ""


def copy_to(folder: Path) -> list[Path]:
    """Write every bundled scenario and the data files beside it into ``folder``; returns what was written."""
    files.make_folder(folder)
    written = []
    for source_dir in plugins.registry().scenario_dirs:
        for path in sorted(source_dir.iterdir()):
            if path.is_file() and path.suffix in (*SUFFIXES, ".csv", ".ssv", ".ssp", ".ssd"):
                written.append(files.write_atomic(folder / path.name, path.read_bytes()))
    return written
