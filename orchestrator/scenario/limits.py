"""How large one run and one sweep may be, checked before anything is allocated or started.

A step of 1e-15 s or a grid of 10^12 points is almost always a typing mistake, and would end in an
allocation error or a machine busy for months. The limits are generous for real work, each refusal
says the limit, what the input asked for and what it would cost, and ``limits:`` in the scenario
(or ``--set limits.max_steps=...``) raises them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from orchestrator.settings import setting

SECONDS_PER_SLAVE_STEP = 5e-6
"""A rough cost of one slave in one tick (slfm bench: about 20 us per tick for the paper's four slaves)."""


@dataclass(frozen=True)
class Limits:
    """Upper bounds of one run and one sweep (raise them for a run that really is this large)."""

    max_steps: float = setting(1e8, "communication steps of one run", gt=0.0)
    max_record_mb: float = setting(4096.0, "memory of the recorded rows of one run (MB)", gt=0.0)
    max_runs: float = setting(1e5, "runs of one sweep (samples times variants)", gt=0.0)


def _duration(seconds: float) -> str:
    for unit, size in (("years", 365 * 86400.0), ("days", 86400.0), ("hours", 3600.0), ("minutes", 60.0)):
        if seconds >= 2 * size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.3g} s"


def _size(n_bytes: float) -> str:
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n_bytes >= size:
            return f"{n_bytes / size:.3g} {unit}"
    return f"{n_bytes:.0f} bytes"


def run_cost(n_steps: int, n_slaves: int, columns: int, decimation: int) -> tuple[float, float]:
    """Estimated seconds of computing and bytes of recorded rows of one run."""
    seconds = n_steps * max(n_slaves, 1) * SECONDS_PER_SLAVE_STEP
    rows = n_steps // max(decimation, 1) + 1
    return seconds, rows * (columns + 1) * 8.0


def run_problem(
    limits: Limits, n_steps: int, n_slaves: int, columns: int, decimation: int
) -> tuple[tuple[str, ...], str] | None:
    """The key path and the reason a run of ``n_steps`` steps recording ``columns`` signals is refused, or None."""
    seconds, record_bytes = run_cost(n_steps, n_slaves, columns, decimation)
    cost = f"estimated {_duration(seconds)} of computing and {_size(record_bytes)} of recorded rows"
    if n_steps > limits.max_steps:
        return ("time", "step"), (
            f"{n_steps:.4g} steps ((stop - start) / step); a run has at most {limits.max_steps:.4g} ({cost}); "
            f"raise it with limits.max_steps (--set limits.max_steps={n_steps:.4g})"
        )
    if record_bytes > limits.max_record_mb * 1e6:
        return ("record",), (
            f"{n_steps // max(decimation, 1) + 1:.4g} rows of {columns + 1} columns need {_size(record_bytes)} "
            f"in memory; at most {limits.max_record_mb:g} MB (limits.max_record_mb); record fewer signals, "
            "raise record.decimation or raise the limit"
        )
    return None


def sweep_size(spec: dict[str, Any], n_variants: int) -> int:
    """The number of runs of a checked sweep section, computed without making a sample."""
    if spec.get("mode", "grid") == "random":
        return int(spec.get("samples") or 100) * len(spec.get("seeds") or [0]) * n_variants
    total = 1
    for p in (spec.get("parameters") or {}).values():
        if not isinstance(p, dict):
            continue
        if p.get("values") is not None:
            total *= len(p["values"])
        elif space := p.get("logspace") or p.get("linspace"):
            total *= max(int(space[2]), 1)
        elif p.get("percent") is not None:
            total *= 3
    return total * n_variants


def sweep_problem(runs: int, limits: Limits, n_steps: int, n_slaves: int) -> str | None:
    """Why a sweep of ``runs`` runs is refused, or None."""
    if runs <= limits.max_runs:
        return None
    seconds = runs * n_steps * max(n_slaves, 1) * SECONDS_PER_SLAVE_STEP
    return (
        f"{runs:.4g} runs (samples times variants); a sweep has at most {limits.max_runs:.4g} "
        f"(estimated {_duration(seconds)} of computing on one core); raise it with limits.max_runs "
        f"(--set limits.max_runs={runs:.4g})"
    )


def count_problem(spec: dict[str, Any]) -> tuple[tuple[str, ...], str] | None:
    """A logspace or linspace count that is not a whole number >= 1 (key path and reason), or None."""
    for key, p in (spec.get("parameters") or {}).items():
        for kind in ("logspace", "linspace"):
            if isinstance(p, dict) and p.get(kind) and (p[kind][2] != int(p[kind][2]) or p[kind][2] < 1):
                return ("sweep", "parameters", key, kind), f"expected a whole count >= 1, found {p[kind][2]:g}"
    return None
