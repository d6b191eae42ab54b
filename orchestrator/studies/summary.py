"""What the runs of a sweep say as statistics.

A run has settled when the step metric the scenario names in ``metrics.settled_by`` (by default its
first step metric; called BY below) has a settling time. Per variant (and per seed when there are
several): how many runs settled, that fraction with its 95 %
confidence interval (Wilson's score interval: sound for fractions near 0 or 1, where the normal
approximation is not), the median settling time, and why the other runs did not settle:

- ``step size``: it settles when run again with the sweep's ``recheck`` overrides (a smaller step);
- a cause a plugin recognises from the row (the paper's plant: ``right-half-plane zero``);
- ``diverged``: a value became infinite or NaN (the run failed); ``failed``: another failure;
- ``control saturation``: the control was at its limit for at least a fifth of the run;
- ``unstable``: BY went more than the whole step past its target (overshoot over 100 %);
- ``not settled``: none of these.
"""

from __future__ import annotations

import math
import re
import statistics
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from typing import Any

_NOT_FINITE = re.compile(r"\b(nan|inf|-inf)\b|not finite")

Z95 = 1.959963984540054
"""The standard normal quantile of 97.5 %."""

Classifier = Callable[[dict[str, str], Any], str | None]


def number(text: str | None) -> float:
    """A sweep.csv cell as a float (NaN for an empty or non-numeric cell)."""
    try:
        return float(text) if text not in (None, "") else math.nan
    except ValueError:
        return math.nan


def not_finite(error: str | None) -> bool:
    """True if a run's error says a value became NaN or infinite."""
    return bool(_NOT_FINITE.search(error or ""))


def settled(row: Mapping[str, str], by: str) -> bool:
    """True if the row's step metric ``by`` settled within the run."""
    return math.isfinite(number(row.get(f"{by}.settling_time")))


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson's score interval for k successes in n trials (nan, nan for n = 0)."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def failure_class(row: dict[str, str], scenario: Any, by: str, classifiers: Sequence[Classifier] = ()) -> str:
    """Why a run did not settle by the step metric ``by`` (see the module's docstring); ``settled``
    for one that did."""
    if row.get("status") == "invalid":
        return "invalid"
    if settled(row, by):
        return "settled"
    if row.get("recheck.status") and math.isfinite(number(row.get("recheck.settling_time"))):
        return "step size"
    for classify in classifiers:
        label = classify(row, scenario)
        if label:
            return label
    if row.get("status") not in ("completed", "terminated"):
        return "diverged" if not_finite(row.get("error")) else "failed"
    if number(row.get("control.saturated_fraction")) >= 0.2:
        return "control saturation"
    if number(row.get(f"{by}.overshoot_pct")) > 100.0:
        return "unstable"
    return "not settled"


def _counts(rows: Sequence[dict[str, str]], by: str) -> dict[str, Any]:
    valid = [r for r in rows if r.get("status") != "invalid"]
    k = sum(settled(r, by) for r in valid)
    low, high = wilson(k, len(valid))
    times = [number(r.get(f"{by}.settling_time")) for r in valid if settled(r, by)]
    return {
        "runs": len(valid),
        "settled": k,
        "fraction": k / len(valid) if valid else math.nan,
        "ci95": [low, high],
        "median_settling_time": statistics.median(times) if times else math.nan,
    }


def summarize(
    rows: Sequence[dict[str, str]],
    scenarios: Mapping[str, Any],
    by: str | None,
    classifiers: Sequence[Classifier] = (),
) -> dict[str, Any]:
    """Per variant: counts, the settled fraction with its 95 % interval, failure classes, and per seed.

    Parameters
    ----------
    rows : sequence of dict
        sweep.csv rows (text cells).
    scenarios : mapping
        Variant name to its nominal scenario (what classifiers compare a row with).
    by : str or None
        The step metric that decides "settled" (``metrics.settled_by``); None (a scenario without step
        metrics): only the runs and their statuses are counted.
    classifiers : sequence of callable
        Plugin classifiers, asked in turn (see orchestrator.plugins.Registry.add_classifier).
    """
    out: dict[str, Any] = {}
    for variant in dict.fromkeys(r["variant"] for r in rows):
        mine = [r for r in rows if r["variant"] == variant]
        if by is None:
            out[variant] = {"runs": len(mine), "statuses": dict(Counter(r.get("status") or "" for r in mine))}
            continue
        entry = _counts(mine, by)
        classes = Counter(failure_class(r, scenarios.get(variant), by, classifiers) for r in mine)
        classes.pop("settled", None)
        entry["not_settled"] = dict(classes.most_common())
        seeds = sorted({r["seed"] for r in mine if r.get("seed")}, key=number)
        if len(seeds) > 1:
            entry["seeds"] = {seed: _counts([r for r in mine if r.get("seed") == seed], by) for seed in seeds}
        out[variant] = entry
    return out


def summary_lines(summary: Mapping[str, Any]) -> list[str]:
    """One line per variant (and seed) for the terminal."""
    lines = []
    for variant, e in summary.items():
        if "statuses" in e:
            counts = ", ".join(f"{n} {status}" for status, n in e["statuses"].items())
            lines.append(f"  {variant}: {e['runs']} runs ({counts}; no step metric says which settled)")
            continue
        low, high = e["ci95"]
        why = ", ".join(f"{n} {label}" for label, n in e["not_settled"].items())
        text = (
            f"  {variant}: {e['settled']}/{e['runs']} settled ({100 * e['fraction']:.0f} %, 95 % CI "
            f"{100 * low:.0f} to {100 * high:.0f} %), median {e['median_settling_time']:.3g} s"
        )
        lines.append(text + (f"; not settled: {why}" if why else ""))
        for seed, s in (e.get("seeds") or {}).items():
            low, high = s["ci95"]
            lines.append(f"    seed {seed}: {s['settled']}/{s['runs']} ({100 * low:.0f} to {100 * high:.0f} %)")
    return lines


def json_ready(value: Any) -> Any:
    """``value`` with NaN and infinities as None (JSON has neither)."""
    if isinstance(value, dict):
        return {k: json_ready(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_ready(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
