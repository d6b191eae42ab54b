"""Bundled scenarios with their Python observer and controllers swapped for the compiled twins.

``compiled_copy(name, folder)`` writes the scenario (and every file it extends) into ``folder``
with each ``type: python`` slave whose class has a compiled twin turned into ``type: fmu``,
``fmu: builtin:NAME``, the parameters left as they are. ``compare_runs`` runs both and returns the
largest difference of every recorded signal and the metrics of both.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fmus.compiled import LAWS
from orchestrator.cli import main
from orchestrator.results.recorder import read_csv

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
TWINS = {law.twin: name for name, law in LAWS.items()}


def _swap(node: Any) -> Any:
    if isinstance(node, dict):
        out = {k: _swap(v) for k, v in node.items()}
        if out.get("type") == "python" and out.get("class") in TWINS:
            out["type"] = "fmu"
            out["fmu"] = f"builtin:{TWINS[out.pop('class')]}"
        return out
    if isinstance(node, list):
        return [_swap(v) for v in node]
    return node


def compiled_copy(name: str, folder: Path, edit: dict[str, Any] | None = None) -> Path:
    """``scenarios/NAME.yaml`` with compiled twins, written into ``folder`` (``edit``: top-level keys replaced)."""
    tree = _swap(yaml.safe_load((SCENARIOS / f"{name}.yaml").read_text()))
    if edit:
        tree.update(edit)
    if "extends" in tree:
        compiled_copy(Path(tree["extends"]).stem, folder)
    out = folder / f"{name}.yaml"
    out.write_text(yaml.safe_dump(tree, sort_keys=False))
    return out


def run(scenario: Path, out: Path, *args: str) -> dict[str, Any]:
    """Run a scenario (all its variants) and return its metrics.json."""
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet", *args]) == 0
    return json.loads((out / "metrics.json").read_text())


def results(out: Path) -> dict[str, tuple[list[str], np.ndarray]]:
    """Every results.csv of a run folder, by variant folder ('' for a single variant)."""
    found = {}
    for csv in sorted(out.rglob("results.csv")):
        names, table = read_csv(csv)
        found[csv.parent.relative_to(out).as_posix() if csv.parent != out else ""] = (names, table)
    return found


def comparable(metrics: dict[str, Any]) -> dict[str, Any]:
    """metrics.json without what names the file or measures the machine (scenario, file, run timing)."""

    def strip(node: Any) -> Any:
        if isinstance(node, dict):
            return {k: strip(v) for k, v in node.items() if k not in ("scenario", "file", "run", "realtime")}
        return node

    return strip(metrics)


def compare_runs(python: Path, compiled: Path, tmp: Path, *args: str) -> tuple[float, dict, dict]:
    """Run both scenarios; (largest |difference| of any recorded value, python metrics, compiled metrics)."""
    a = run(python, tmp / "python", *args)
    b = run(compiled, tmp / "compiled", *args)
    ra, rb = results(tmp / "python"), results(tmp / "compiled")
    assert ra.keys() == rb.keys() and ra
    worst = 0.0
    for key in ra:
        (na, ta), (nb, tb) = ra[key], rb[key]
        assert na == nb and ta.shape == tb.shape
        worst = max(worst, float(np.max(np.abs(ta - tb))))
    return worst, comparable(a), comparable(b)
