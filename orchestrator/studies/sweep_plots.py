"""Plots and the fixed-time table of a sweep: histograms, scatter against each swept value, and the
time to an absolute error band against the initial error on a log axis, with a bound the scenario
names (for example the sum of settling-time bounds its slaves report)."""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from orchestrator import files
from orchestrator.results.plots import save_figure, subplots
from orchestrator.studies.scaling import scaling_figure
from orchestrator.studies.summary import not_finite, number


def default_metrics(by: str | None, rows: Sequence[dict[str, str]]) -> list[str]:
    """The columns drawn when the sweep names none: the settled_by metric's times, overshoot and ISE,
    and the control's peak, those of them the table has."""
    keys = ("settling_time", "abs_band_time", "overshoot_pct", "ise") if by else ()
    wanted = [*(f"{by}.{k}" for k in keys), "control.peak_abs"]
    return [c for c in wanted if rows and c in rows[0]]


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def plot_sweep(
    out: Path, rows: Sequence[dict[str, str]], keys: Sequence[str], spec: dict[str, Any], by: str | None
) -> list[Path]:
    """Write the sweep's PNGs (and fixed_time.csv) into ``out``; returns the files written. ``by`` is the
    step metric that decides "settled" (the default columns and the fixed-time figure's y)."""
    conf = spec.get("plots") or {}
    metrics = conf.get("metrics") or default_metrics(by, rows)
    variants = sorted({r["variant"] for r in rows})
    written: list[Path] = []
    for metric in metrics:
        fig, ax = subplots(figsize=(7, 4))
        for v in variants:
            data = [number(r.get(metric)) for r in rows if r["variant"] == v]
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

        numeric_keys = [k for k in keys if any(math.isfinite(number(r.get(k))) for r in rows)]
        if numeric_keys:
            fig, axes = subplots(1, len(numeric_keys), figsize=(4 * len(numeric_keys), 3.5), squeeze=False)
            for ax, key in zip(axes[0], numeric_keys):
                for v in variants:
                    sel = [r for r in rows if r["variant"] == v]
                    ax.scatter([number(r.get(key)) for r in sel], [number(r.get(metric)) for r in sel], s=8, label=v)
                ax.set_xlabel(key, fontsize=7)
                ax.set_ylabel(metric, fontsize=7)
                ax.grid(True, alpha=0.3)
            axes[0, 0].legend(fontsize=7)
            fig.tight_layout()
            written.append(save_figure(fig, out / f"scatter_{_safe(metric)}.png", 100))
    if conf.get("fixed_time"):
        written += fixed_time_figure(out, rows, conf["fixed_time"], by)
    if conf.get("scaling"):
        written += scaling_figure(out, rows, conf["scaling"])
    return written


def _series_label(row: dict[str, str], groups: Sequence[str]) -> str:
    return row["variant"] + "".join(f", {g.split('.')[-1]} = {row.get(g)}" for g in groups)


def decade_increments(points: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    """(x, y(x) - y(x / 10)) for every x whose tenth is also a point with a finite y: how much one
    more decade of initial error costs. Fixed-time behaviour shows as increments that shrink."""
    by_x = {round(math.log10(x), 6): y for x, y in points if x > 0 and math.isfinite(y)}
    out = []
    for key, y in sorted(by_x.items()):
        below = by_x.get(round(key - 1.0, 6))
        if below is not None:
            out.append((10.0**key, y - below))
    return out


@dataclass(frozen=True)
class ReferenceCurve:
    """A curve computed outside the sweep (for example the same loop in continuous time), drawn
    dashed beside the sweep's series in the colour of the series ``like`` names (if it is one)."""

    label: str
    points: tuple[tuple[float, float], ...]
    like: str = ""
    asymptote: float | None = None  # drawn as a dotted line across the panel, with its value


def fixed_time_figure(
    out: Path,
    rows: Sequence[dict[str, str]],
    conf: dict[str, Any],
    by: str | None,
    reference: Sequence[ReferenceCurve] = (),
) -> list[Path]:
    """Time to the absolute band against |x| (log axis) per variant and group, and below it the cost
    of each further decade of |x|; runs that failed (a value blew up) are marked x at the top, runs
    that never reached the band within the run v. ``bound.columns``, if given, are summed per run
    (the finite ones) and each series' largest sum is drawn as a dashed line in its colour.
    ``reference`` curves are drawn dashed (their decade costs too) and listed in fixed_time.csv."""
    x_key, y_key = conf["x"], conf.get("y") or f"{by}.abs_band_time"
    groups = conf.get("group") or []
    bound_conf = conf.get("bound") or {}
    series: dict[str, list[tuple[float, float, str]]] = {}
    bounds: dict[str, float] = {}
    blew_up = True  # every failed run's error says NaN or infinity
    for r in rows:
        label = _series_label(r, groups)
        series.setdefault(label, []).append((abs(number(r.get(x_key))), number(r.get(y_key)), r.get("status") or ""))
        blew_up = blew_up and (r.get("status") in ("completed", "terminated") or not_finite(r.get("error")))
        parts = [number(r.get(c)) for c in bound_conf.get("columns") or []]
        total = sum(p for p in parts if math.isfinite(p))
        if any(math.isfinite(p) for p in parts):
            bounds[label] = max(bounds.get(label, 0.0), total)
    fig, (ax, inc) = subplots(2, 1, figsize=(8.5, 7.5), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    finite_y = [y for pts in series.values() for _, y, _ in pts if math.isfinite(y)]
    finite_y += [y for curve in reference for _, y in curve.points if math.isfinite(y)]
    top = 1.1 * max([*finite_y, *bounds.values(), 1.0])
    table = []
    colours: dict[str, str] = {}
    for index, (label, points) in enumerate(sorted(series.items())):
        points.sort()
        mark = top * (1.0 - 0.025 * index)  # staggered, so that marks at the same x stay apart
        good = [(x, y) for x, y, _ in points if math.isfinite(y)]
        (line,) = ax.plot([p[0] for p in good], [p[1] for p in good], "o-", label=label, markersize=4)
        colours[label] = line.get_color()
        failed = [x for x, y, status in points if not math.isfinite(y) and status not in ("completed", "terminated")]
        unreached = [x for x, y, status in points if not math.isfinite(y) and status in ("completed", "terminated")]
        if failed:
            ax.plot(failed, [mark] * len(failed), "x", color=line.get_color(), markersize=7)
        if unreached:
            ax.plot(unreached, [mark] * len(unreached), "v", color=line.get_color(), markersize=6)
        if label in bounds:
            ax.axhline(bounds[label], color=line.get_color(), linestyle="--", linewidth=0.8)
        steps = decade_increments(good)
        if steps:
            inc.plot([p[0] for p in steps], [p[1] for p in steps], "o-", color=line.get_color(), markersize=4)
        increments = dict(steps)
        for x, y, status in points:
            reached = "" if math.isnan(y) else repr(y)
            table.append((label, repr(x), reached, status, repr(increments[x]) if x in increments else ""))
    for curve in reference:
        good = sorted((x, y) for x, y in curve.points if math.isfinite(y))
        style = {"color": colours[curve.like]} if curve.like in colours else {}
        (line,) = ax.plot([p[0] for p in good], [p[1] for p in good], "--", linewidth=1.4, label=curve.label, **style)
        if curve.asymptote is not None:
            ax.axhline(curve.asymptote, color=line.get_color(), linestyle=":", linewidth=1.0)
            ax.annotate(
                f"asymptote {curve.asymptote:.4g} s",
                (1.0, curve.asymptote),
                xycoords=("axes fraction", "data"),
                fontsize=6.5,
                color=line.get_color(),
                xytext=(-4, 3),
                textcoords="offset points",
                ha="right",
            )
        steps = decade_increments(good)
        if steps:
            inc.plot([p[0] for p in steps], [p[1] for p in steps], "--", color=line.get_color(), linewidth=1.4)
        increments = dict(steps)
        table += [
            (curve.label, repr(x), repr(y), "reference", repr(increments[x]) if x in increments else "")
            for x, y in good
        ]
    failed_label = "failed: a value became NaN or infinite" if blew_up else "failed (the error is in sweep.csv)"
    ax.plot([], [], "kx", label=failed_label)
    ax.plot([], [], "kv", label="not within the run")
    if bounds:
        name = bound_conf.get("label") or " + ".join(bound_conf["columns"])
        ax.plot([], [], "k--", linewidth=0.8, label=name)
    ax.set_xscale("log")
    ax.set_ylabel(f"{y_key} (s)")
    ax.set_ylim(0.0, top * 1.05)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper left")
    inc.axhline(0.0, color="k", linewidth=0.5)
    inc.set_xlabel(f"|{x_key}| (initial error)")
    inc.set_ylabel("cost of the last decade (s)", fontsize=8)
    inc.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    png = save_figure(fig, out / "fixed_time.png", 110)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["series", x_key, y_key, "status", "increment_from_a_decade_below"])
    writer.writerows(table)
    return [png, files.write_atomic(out / "fixed_time.csv", buffer.getvalue())]
