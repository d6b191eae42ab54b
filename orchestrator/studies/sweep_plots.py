"""Plots and the fixed-time table of a sweep: histograms, scatter against each swept value, and the
time to an absolute error band against the initial error on a log axis, with a bound the scenario
names (for example the sum of settling-time bounds its slaves report)."""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from orchestrator import files
from orchestrator.results.plots import save_figure, subplots

DEFAULT_METRICS = ("tip.settling_time", "tip.abs_band_time", "tip.overshoot_pct", "tip.ise", "control.peak_abs")


def _num(text: str | None) -> float:
    try:
        return float(text) if text not in (None, "") else math.nan
    except ValueError:
        return math.nan


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def plot_sweep(out: Path, rows: Sequence[dict[str, str]], keys: Sequence[str], spec: dict[str, Any]) -> list[Path]:
    """Write the sweep's PNGs (and fixed_time.csv) into ``out``; returns the files written."""
    conf = spec.get("plots") or {}
    metrics = conf.get("metrics") or DEFAULT_METRICS
    variants = sorted({r["variant"] for r in rows})
    written: list[Path] = []
    for metric in metrics:
        fig, ax = subplots(figsize=(7, 4))
        for v in variants:
            data = [_num(r.get(metric)) for r in rows if r["variant"] == v]
            data = [d for d in data if math.isfinite(d)]
            if data:
                ax.hist(data, bins=30, alpha=0.6, label=f"{v} ({len(data)} runs)")
        ax.set_xlabel(metric)
        ax.set_ylabel("runs")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
        else:
            ax.set_title(f"no finite value of {metric} in any run", fontsize=8)
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        written.append(save_figure(fig, out / f"hist_{_safe(metric)}.png", 100))

        numeric_keys = [k for k in keys if any(math.isfinite(_num(r.get(k))) for r in rows)]
        if numeric_keys:
            fig, axes = subplots(1, len(numeric_keys), figsize=(4 * len(numeric_keys), 3.5), squeeze=False)
            for ax, key in zip(axes[0], numeric_keys):
                for v in variants:
                    sel = [r for r in rows if r["variant"] == v]
                    ax.scatter([_num(r.get(key)) for r in sel], [_num(r.get(metric)) for r in sel], s=8, label=v)
                ax.set_xlabel(key, fontsize=7)
                ax.set_ylabel(metric, fontsize=7)
                ax.grid(True, alpha=0.3)
            axes[0, 0].legend(fontsize=7)
            fig.tight_layout()
            written.append(save_figure(fig, out / f"scatter_{_safe(metric)}.png", 100))
    if conf.get("fixed_time"):
        written += fixed_time_figure(out, rows, conf["fixed_time"])
    return written


def fixed_time_figure(out: Path, rows: Sequence[dict[str, str]], conf: dict[str, Any]) -> list[Path]:
    """Time to the absolute band against |x| (log axis) per variant and group; ``bound.columns``, if
    given, are summed per run and their largest sum drawn as a line labelled ``bound.label``."""
    x_key, y_key = conf["x"], conf.get("y") or "tip.abs_band_time"
    groups = conf.get("group") or []
    bound_conf = conf.get("bound") or {}
    series: dict[str, list[tuple[float, float]]] = {}
    bounds = []
    for r in rows:
        label = r["variant"] + "".join(f", {g.split('.')[-1]} = {r.get(g)}" for g in groups)
        series.setdefault(label, []).append((abs(_num(r.get(x_key))), _num(r.get(y_key))))
        total = sum(_num(r.get(c)) for c in bound_conf.get("columns") or [])
        if bound_conf.get("columns") and math.isfinite(total):
            bounds.append(total)
    fig, ax = subplots(figsize=(7.5, 4.5))
    table = []
    for label, points in sorted(series.items()):
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=label, markersize=4)
        table += [(label, x, y) for x, y in points]
    if bounds:
        bound = max(bounds)
        name = bound_conf.get("label") or " + ".join(bound_conf["columns"])
        ax.axhline(bound, color="k", linestyle="--", linewidth=1, label=f"{name} = {bound:.3g} s")
    ax.set_xscale("log")
    ax.set_xlabel(f"|{x_key}| (initial error)")
    ax.set_ylabel(f"{y_key} (s); missing: never reached")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    png = save_figure(fig, out / "fixed_time.png", 110)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["series", x_key, y_key])
    writer.writerows([(label, repr(x), "" if math.isnan(y) else repr(y)) for label, x, y in table])
    return [png, files.write_atomic(out / "fixed_time.csv", buffer.getvalue())]
