"""How sweep metrics scale with a swept value: log-log panels with fitted power-law slopes
(scaling.png) and the slopes as a table (scaling.csv).

For each series (a variant, split further by the ``group`` keys) and each ``fit`` column, the
slope is the least-squares fit of log10 y against log10 x over the runs where both are finite and
positive: y ~ x^slope. ``plain`` columns are drawn against a log x axis without a fit. A reference
value computed outside the sweep (for example the same loop in continuous time, the limit of small
x) is drawn as a dashed line across its column's panel, in the colour of its series.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from orchestrator import files
from orchestrator.results.plots import save_figure, subplots
from orchestrator.studies.summary import number


def power_fit(xs: Sequence[float], ys: Sequence[float]) -> tuple[float, float, int]:
    """Slope and r^2 of log10 y against log10 x over the positive finite pairs, and their count
    (slope and r^2 NaN for fewer than two distinct x)."""
    pts = [(math.log10(x), math.log10(y)) for x, y in zip(xs, ys) if x > 0 and y > 0 and math.isfinite(x * y)]
    if len({p[0] for p in pts}) < 2:
        return math.nan, math.nan, len(pts)
    lx, ly = np.array(pts).T
    slope, intercept = np.polyfit(lx, ly, 1)
    residual = ly - (slope * lx + intercept)
    spread = float(np.sum((ly - np.mean(ly)) ** 2))
    r2 = 1.0 - float(np.sum(residual**2)) / spread if spread > 0 else 1.0
    return float(slope), r2, len(pts)


def _label(row: dict[str, str], groups: Sequence[str]) -> str:
    return row["variant"] + "".join(f", {row.get(g)}" for g in groups)


def scaling_figure(
    out: Path,
    rows: Sequence[dict[str, str]],
    conf: dict[str, Any],
    reference: Mapping[str, Mapping[str, float]] | None = None,
    reference_label: str = "reference",
    limits: Mapping[str, Mapping[str, float]] | None = None,
    limits_label: str = "limit",
) -> list[Path]:
    """scaling.png (one panel per column) and scaling.csv (the fitted slopes) in ``out``; ``reference``
    maps a series to {column: value}, each drawn dashed in the series' colour, ``limits`` likewise
    dotted (scaling.csv holds the sweep's slopes only)."""
    x_key, groups = conf["x"], conf.get("group") or []
    fit, plain = list(conf.get("fit") or []), list(conf.get("plain") or [])
    columns = fit + plain
    series: dict[str, list[dict[str, str]]] = {}
    for r in rows:
        series.setdefault(_label(r, groups), []).append(r)
    fig, axes = subplots(len(columns), 1, figsize=(8.0, 3.2 * len(columns)), squeeze=False, sharex=True)
    table = []
    for ax, column in zip(axes[:, 0], columns):
        for label, sel in sorted(series.items()):
            pts = sorted((number(r.get(x_key)), number(r.get(column))) for r in sel)
            pts = [(x, y) for x, y in pts if math.isfinite(x) and math.isfinite(y)]
            if column in fit:
                pts = [(x, y) for x, y in pts if x > 0 and y > 0]
                slope, r2, n = power_fit([p[0] for p in pts], [p[1] for p in pts])
                table.append((label, column, repr(slope), repr(r2), n))
                text = f"{label}: slope {slope:.2f}" if math.isfinite(slope) else f"{label}: no fit"
            else:
                text = label
            if pts:
                (line,) = ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", markersize=3, label=text)
                for values, style in ((reference, "--"), (limits, ":")):
                    value = (values or {}).get(label, {}).get(column)
                    if value is not None and math.isfinite(value) and (value > 0 or column not in fit):
                        ax.axhline(value, color=line.get_color(), linestyle=style, linewidth=1.0)
        ax.set_xscale("log")
        if column in fit:
            ax.set_yscale("log")
        ax.set_ylabel(column, fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        if reference:
            ax.plot([], [], "k--", linewidth=1.0, label=reference_label)
        if limits:
            ax.plot([], [], "k:", linewidth=1.0, label=limits_label)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6, ncol=2)
    axes[-1, 0].set_xlabel(x_key)
    fig.tight_layout()
    png = save_figure(fig, out / "scaling.png", 110)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["series", "column", f"slope_against_{x_key}", "r2", "points"])
    writer.writerows(table)
    return [png, files.write_atomic(out / "scaling.csv", buffer.getvalue())]
