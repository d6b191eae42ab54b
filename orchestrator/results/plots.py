"""PNG plots of recorded runs: one figure per plot spec, one panel per signal, variants overlaid."""

from __future__ import annotations

import io
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # Matplotlib is imported by the first figure: a run without plots needs none of it
    from matplotlib.figure import Figure

from orchestrator import files


def subplots(*grid: int, figsize: tuple[float, float], **kw: Any) -> tuple[Figure, Any]:
    """A figure and its axes, like pyplot.subplots but without pyplot's global state: nothing picks a
    backend at import and no figure outlives its function (a PNG needs only the figure).

    The axes are one Axes or an array of them, as ``grid`` and ``squeeze`` make them.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    return fig, fig.subplots(*grid, **kw)


def save_figure(fig: Figure, path: Path, dpi: int) -> Path:
    """Write ``fig`` as a PNG whole or not at all (see orchestrator.files.write_atomic).

    Raises
    ------
    WriteError
    """
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    return files.write_atomic(path, buffer.getvalue())


def default_plots(names: Sequence[str]) -> list[dict[str, Any]]:
    """One figure per slave with its recorded signals, when a scenario asks for no plots."""
    by_slave: dict[str, list[str]] = {}
    for name in names:
        by_slave.setdefault(name.split(".", 1)[0], []).append(name)
    return [{"name": slave, "title": slave, "signals": sigs[:8], "ylabel": ""} for slave, sigs in by_slave.items()]


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def _panels(spec: Mapping[str, Any]) -> list[list[str]]:
    return [[item] if isinstance(item, str) else list(item) for item in spec["signals"]]


def plot_runs(
    out_dir: Path,
    runs: Mapping[str, tuple[Sequence[str], np.ndarray]],
    specs: Sequence[Mapping[str, Any]],
    references: Mapping[str, float] | None = None,
    own_specs: Mapping[str, Sequence[Mapping[str, Any]]] | None = None,
) -> list[Path]:
    """Write one PNG per spec into ``out_dir``.

    Parameters
    ----------
    out_dir : Path
    runs : mapping
        Variant name to (column names without ``time``, table with time in column 0).
    specs : sequence of mapping
        Each with ``name``, ``signals`` (a name per panel, or a list of names sharing a panel),
        optional ``title`` and ``ylabel``.
    references : mapping, optional
        Signal name to a constant drawn as a dashed line (set-points).
    own_specs : mapping, optional
        Variant name to its own specs: in a comparison, a variant with a spec of the same name (and
        ``prefix`` removed, see the runner) draws that spec's signals in each panel, so that the
        proposed controller's s0 and a baseline's s share the panel of one figure.

    Returns
    -------
    list of Path
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for spec in specs:
        panels = _panels(spec)
        own = {
            variant: _panels(match)
            for variant, candidates in (own_specs or {}).items()
            for match in candidates
            if match.get("name") == spec.get("compares", spec["name"]) and len(_panels(match)) == len(panels)
        }
        fig, axes = subplots(len(panels), 1, figsize=(8, 2.2 * len(panels) + 0.8), sharex=True, squeeze=False)
        for i, (ax, panel) in enumerate(zip(axes[:, 0], panels)):
            shown_signals: list[str] = []
            for variant, (names, table) in runs.items():
                variant_panel = own[variant][i] if variant in own else panel
                for signal in variant_panel:
                    if signal not in names or not len(table):
                        continue
                    several = len(variant_panel) > 1 or variant_panel != panel
                    label = " ".join(x for x in (variant if len(runs) > 1 else "", signal if several else "") if x)
                    style = "--" if variant_panel.index(signal) else "-"
                    ax.plot(
                        table[:, 0],
                        table[:, 1 + list(names).index(signal)],
                        style,
                        label=label or signal,
                        linewidth=1.0,
                    )
                    if signal not in shown_signals:
                        shown_signals.append(signal)
            for signal in shown_signals or panel:
                if references and signal in references:
                    ax.axhline(references[signal], color="m", linestyle=":", linewidth=1.0, label="reference")
            ax.set_ylabel(spec.get("ylabel") or panel[0], fontsize=8)
            ax.set_title(", ".join(shown_signals or panel), fontsize=8, loc="left")
            ax.grid(True, alpha=0.3)
            if len(runs) > 1 or len(panel) > 1 or (references and any(s in references for s in panel)):
                ax.legend(fontsize=7, loc="best")
        axes[-1, 0].set_xlabel("time (s)")
        fig.suptitle(spec.get("title") or spec["name"], fontsize=10)
        fig.tight_layout()
        path = out_dir / f"{_safe(spec['name'])}.png"
        written.append(save_figure(fig, path, 110))
    return written


def plot_lateness(out_dir: Path, lateness_s: np.ndarray, h: float) -> Path:
    """Histogram of the real-time lateness of every tick (log count axis), with the period marked."""
    out_dir.mkdir(parents=True, exist_ok=True)
    fig, ax = subplots(figsize=(7, 3.5))
    us = np.asarray(lateness_s) * 1e6
    ax.hist(us, bins=100, log=bool(len(us)))
    ax.axvline(h * 1e6, color="r", linestyle="--", linewidth=1, label=f"period {h * 1e6:g} us")
    ax.set_xlabel("lateness of the tick (us)")
    ax.set_ylabel("ticks")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    return save_figure(fig, out_dir / "lateness.png", 100)
