"""Run scenarios end to end: output folder, recording, events, metrics, plots, log.

Layout of an output folder::

    OUT/scenario.resolved.yaml   every variant as it ran, with the derived order and plant parameters
    OUT/run.log                  what happened, including every slave error with the slave's log
    OUT/metrics.json             {"scenario": ..., "variants": {NAME: {...}}}
    OUT/results.csv, results.mat, *.png           (one variant)
    OUT/NAME/results.csv, results.mat, *.png      (several variants) and OUT/compare_*.png
"""

from __future__ import annotations

import contextlib
import json
import logging
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, TypedDict

import numpy as np
import yaml

from orchestrator import files
from orchestrator.engine.events import EventSchedule
from orchestrator.engine.master import Master
from orchestrator.engine.pacing import RealTimePacer
from orchestrator.errors import SimulationError, StopRequested, WriteError
from orchestrator.logs import run_log
from orchestrator.results.chattering import chattering_metrics
from orchestrator.results.metrics import StepSettings, control_metrics, observer_metrics, step_metrics
from orchestrator.results.plots import default_plots, plot_lateness, plot_runs
from orchestrator.results.recorder import Recorder
from orchestrator.results.typed import TypedRecorder, make_recorder
from orchestrator.run.interrupts import InterruptGuard, raised_in
from orchestrator.run.native_engine import build_native_master
from orchestrator.run.progress import ProgressBar
from orchestrator.scenario.assemble import start_values, twin_report
from orchestrator.scenario.model import Scenario

RunState = Literal["completed", "terminated", "failed", "interrupted"]  # terminated: a slave ended the run


class _RunStatusKeys(TypedDict):
    status: RunState
    error: str | None
    ticks: int


class RunStatus(_RunStatusKeys, total=False):
    """How a variant's run ended: ``run`` in its metrics (metrics.json, a sweep row's ``run.*``).

    Every run has ``status``, ``error`` and ``ticks``; the others are there when the run got as far.
    """

    note: str | None  # terminated: by whom, when, why
    simulated_time_s: float
    wall_time_s: float
    realtime_factor: float
    us_per_step: float
    engine: str | None  # native or python: the loop that ran (None: none ran)


def _status(status: RunState, error: str | None, note: str | None, ticks: int, wall_time_s: float) -> RunStatus:
    """The status of an in-memory run (:func:`simulate`) or of one that failed to start."""
    return {"status": status, "error": error, "note": note, "ticks": ticks, "wall_time_s": wall_time_s}


@dataclass
class RunResult:
    """What one variant's run produced."""

    variant: str
    status: RunState
    error: str | None
    ticks: int
    wall_time: float
    names: list[str]
    table: np.ndarray
    metrics: dict[str, Any] = field(default_factory=dict)
    out_dir: Path | None = None
    plan: dict[str, Any] = field(default_factory=dict)
    note: str | None = None  # terminated: by whom, when, why
    write_error: WriteError | None = None  # an output of a finished run that could not be written


def _finite(obj: Any) -> Any:
    """JSON cannot hold NaN or inf: write them as null."""
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def compute_metrics(scn: Scenario, rec: Recorder | TypedRecorder) -> dict[str, Any]:
    """The metrics groups the scenario asks for, from the recorded signals."""
    spec = scn.metrics or {}
    out: dict[str, Any] = {}
    if rec.rows < 2:
        return out
    t = rec.column("time")
    for name, g in (spec.get("step") or {}).items():
        settings = StepSettings(spec["band"], spec["abs_band"], spec["steady_window"])
        out[name] = step_metrics(t, rec.column(g["signal"]), _reference(rec, g), settings)
    if spec.get("control"):
        out["control"] = control_metrics(t, rec.column(spec["control"]["signal"]), spec["control"].get("limit"))
    obs = spec.get("observer")
    if obs:
        out["observer"] = observer_metrics(
            t, [rec.column(s) for s in obs["estimate"]], [rec.column(s) for s in obs["truth"]], obs["band"]
        )
    if spec.get("chattering"):
        judge = out.get(spec.get("settled_by") or "")
        out["chattering"] = {
            name: _chattering(t, rec, c, judge, spec["steady_window"]) for name, c in spec["chattering"].items()
        }
    return out


def _reference(rec: Recorder | TypedRecorder, spec: dict[str, Any]) -> Any:
    """A metric's target: a recorded signal, a number, or 0."""
    target = spec.get("target")
    return rec.column(target) if isinstance(target, str) else (target if target is not None else 0.0)


def _chattering(t: Any, rec: Recorder | TypedRecorder, c: dict[str, Any], judge: dict | None, window: float) -> dict:
    """One chattering entry; its window starts when the settled_by metric settled (or ``window`` before
    the end)."""
    start = c["start"]
    if start == "settled":
        settled_at = (judge or {}).get("settling_time", math.nan)
        start = settled_at if math.isfinite(settled_at) else float(t[-1]) - window
    signal = rec.column(c["signal"])
    return chattering_metrics(t, signal, start, c["highpass"], _reference(rec, c), c["cycle_tolerance"])


def simulate(scn: Scenario, slaves: dict | None = None) -> dict[str, Any]:
    """Run one variant in memory and return its metrics (sweeps): no files, no plots.

    Parameters
    ----------
    scn : Scenario
    slaves : dict, optional
        Slave objects to reuse (an FMU slave is then reset instead of instantiated again).

    Returns
    -------
    dict
        The metrics groups as in metrics.json, with ``run.status`` ``completed``, ``terminated`` or
        ``failed``. Slaves it made itself are closed (FMU instances and folders freed) before it returns.
    """
    own = slaves is None
    try:
        master = build_native_master(scn, slaves)
    except SimulationError as exc:
        return {"run": _status("failed", str(exc), None, 0, 0.0)}
    rec = make_recorder(
        None, scn.record, [master.index[n] for n in scn.record], master.types(scn.record), scn.n_steps, scn.decimation
    )
    master.after_tick.append(rec)
    if scn.events:  # the same schedule as a run's, without its log lines
        master.before_tick.append(EventSchedule(master, scn.events, lambda message: None))
    status: RunState = "completed"
    error: str | None = None
    note: str | None = None
    start = time.perf_counter()
    try:
        master.initialize(start_values(scn))
        master.run(scn.n_steps)
    except StopRequested as exc:
        status, note = "terminated", str(exc)
    except SimulationError as exc:
        status, error = "failed", str(exc)
    finally:
        master.terminate()
        if own:
            master.close()
    metrics = _metrics_of(scn, rec, master)
    wall = time.perf_counter() - start
    metrics["run"] = _status(status, error, note, master.k, wall)
    metrics["run"]["engine"] = master.engine_used
    return metrics


class _Live:
    """The variant being run, for a salvage from the interrupt watcher (see orchestrator.run.interrupts)."""

    scn: Scenario | None = None
    rec: Recorder | TypedRecorder | None = None
    master: Any = None


def _metrics_of(scn: Scenario, rec: Recorder | TypedRecorder, master: Any) -> dict[str, Any]:
    metrics = compute_metrics(scn, rec)
    for group, values in master.reports().items():
        metrics.setdefault(group, {}).update(values)
    for cfg in scn.slaves.values():
        for group, values in twin_report(cfg).items():
            metrics.setdefault(group, {}).update(values)
    return metrics


def _failed_to_start(scn: Scenario, error: str, log: logging.Logger) -> RunResult:
    log.error("[%s] %s", scn.variant, error)
    run = _status("failed", error, None, 0, 0.0)
    table = np.zeros((0, len(scn.record) + 1))
    return RunResult(scn.variant, "failed", error, 0, 0.0, list(scn.record), table, {"run": run})


def run_variant(
    scn: Scenario,
    out_dir: Path,
    log: logging.Logger,
    progress: bool = True,
    guard: InterruptGuard | None = None,
    live: _Live | None = None,
) -> RunResult:
    """Run one variant into ``out_dir``; never raises for a failing simulation.

    Parameters
    ----------
    scn : Scenario
    out_dir : Path
        Created if missing; gets results.csv and results.mat.
    log : logging.Logger
    progress : bool
        A progress bar on a terminal.
    guard : InterruptGuard, optional
        Stops the run at the next tick after a signal (default: a guard of its own).
    live : optional
        Where the running variant is published for a salvage after a second signal.

    Raises
    ------
    WriteError
        results.csv cannot be created (nothing ran).
    """
    files.make_folder(out_dir)
    try:
        master = build_native_master(scn)
    except SimulationError as exc:  # a slave could not be made or bound: it is named, nothing ran
        return _failed_to_start(scn, str(exc), log)
    try:
        rec = make_recorder(
            out_dir / "results.csv",
            scn.record,
            [master.index[n] for n in scn.record],
            master.types(scn.record),
            scn.n_steps,
            scn.decimation,
            scn.flush_rows,
        )
    except BaseException:
        master.close()
        raise
    plan = _log_plan(scn, master, log)
    master.after_tick.append(rec)
    if scn.events:
        master.before_tick.append(EventSchedule(master, scn.events, lambda m: log.info("[%s] %s", scn.variant, m)))
    bar = ProgressBar(scn.n_steps, scn.variant) if progress else None
    if bar:
        master.after_tick.append(bar)
    write_error: WriteError | None = None
    own_guard = guard is None
    guard = guard or InterruptGuard()
    master.before_tick.append(guard)
    pacer = None
    if scn.realtime is not None:
        pacer = RealTimePacer(scn.h, scn.n_steps, scn.realtime)
        master.before_tick.append(pacer)  # last: evaluation starts right at the deadline
    if live is not None:
        live.scn, live.rec, live.master = scn, rec, master
    try:
        engine, why = master.engine_choice()
    except BaseException:
        master.close()
        rec.close()
        raise
    if scn.compilation is not None:
        log.info("[%s] %s", scn.variant, scn.compilation.describe())
    log.info(
        "[%s] engine: %s%s", scn.variant, engine, f" (auto fell back: {why})" if why and scn.engine == "auto" else ""
    )
    start = time.perf_counter()
    try:
        status, error, note, write_error = _run_to_the_end(scn, master, guard, own_guard, pacer)
    finally:
        wall = time.perf_counter() - start
        if pacer:
            pacer.stop()
        master.terminate()
        master.close()  # this run's own slaves: free FMU instances now, not at interpreter exit
        try:
            rec.close()
        except WriteError as exc:
            write_error = write_error or exc
        if bar:
            bar.close()
        if live is not None:
            live.scn = None
    if error:
        log.error("[%s] %s", scn.variant, error)
        log.error("[%s] %d recorded rows kept in %s", scn.variant, rec.rows, rec.path)
    if note:
        log.info("[%s] %s", scn.variant, note)
    metrics, late_error = _outputs(scn, out_dir, rec, master, pacer, log)
    write_error = write_error or late_error
    sim_time = master.time(master.k) - scn.t0
    run: RunStatus = {
        "status": status,
        "error": error,
        "note": note,
        "ticks": master.k,
        "simulated_time_s": sim_time,
        "wall_time_s": wall,
        "realtime_factor": sim_time / wall if wall > 0 else math.inf,
        "us_per_step": 1e6 * wall / max(master.k, 1),
        "engine": master.engine_used or engine,
    }
    metrics["run"] = run
    if write_error is not None and str(write_error) != error:
        log.error("[%s] %s", scn.variant, write_error)
    log.info("[%s] %s: %d ticks in %.3f s wall", scn.variant, status, master.k, wall)
    return RunResult(
        scn.variant,
        status,
        error,
        master.k,
        wall,
        list(scn.record),
        rec.table.copy(),
        metrics,
        out_dir,
        plan,
        note,
        write_error,
    )


def _log_plan(scn: Scenario, master: Master, log: logging.Logger) -> dict[str, Any]:
    """The evaluation plan, logged with the connections that run as Jacobi and why."""
    plan = {**master.describe(), "steps": scn.n_steps}
    log.info("[%s] evaluation plan: %s", scn.variant, json.dumps(plan))
    if master.as_jacobi:
        log.info(
            "[%s] run as Jacobi (the value before the source's inputs are set at each point), because "
            "they close a loop only through outputs that declare no dependencies (FMI then assumes "
            "each depends on every input): %s",
            scn.variant,
            ", ".join(str(c) for c in master.as_jacobi),
        )
    return plan


def _run_to_the_end(
    scn: Scenario, master: Master, guard: InterruptGuard, own_guard: bool, pacer: RealTimePacer | None
) -> tuple[RunState, str | None, str | None, WriteError | None]:
    """Initialize and run; how it ended: (status, error, note, the write error that ended it)."""
    try:
        with guard if own_guard else contextlib.nullcontext():
            master.initialize(start_values(scn))
            if pacer:
                pacer.start()
            master.run(scn.n_steps)
    except StopRequested as exc:
        return "terminated", None, str(exc), None
    except SimulationError as exc:
        return "failed", str(exc), None, None
    except WriteError as exc:  # results.csv could not take more rows: the run cannot go on
        return "failed", str(exc), None, exc
    except KeyboardInterrupt as exc:
        inside = raised_in(exc) if guard.count >= 2 else None
        how = f"{guard.name} twice, stopped inside {inside}" if inside else guard.name
        return "interrupted", f"interrupted ({how}) at t = {master.time(master.k):.6g} s", None, None
    return "completed", None, None, None


def _outputs(
    scn: Scenario,
    out_dir: Path,
    rec: Recorder | TypedRecorder,
    master: Master,
    pacer: RealTimePacer | None,
    log: logging.Logger,
) -> tuple[dict[str, Any], WriteError | None]:
    """results.mat, the metrics and, for a paced run, its timing and lateness plot; the first write
    that failed (the others are still written)."""
    write_error: WriteError | None = None
    try:
        rec.write_mat(out_dir / "results.mat")
    except WriteError as exc:
        write_error = exc
    metrics = _metrics_of(scn, rec, master)
    if pacer:
        metrics["realtime"] = pacer.report()
        log.info("[%s] real time: %s", scn.variant, json.dumps(metrics["realtime"]))
        try:
            plot_lateness(out_dir, pacer.lateness[: pacer.ticks], scn.h)
        except WriteError as exc:
            write_error = write_error or exc
    return metrics, write_error


def _references(scn: Scenario) -> dict[str, float]:
    refs = {}
    for g in ((scn.metrics or {}).get("step") or {}).values():
        if isinstance(g.get("target"), int | float):
            refs[g["signal"]] = float(g["target"])
    return refs


def run_scenarios(
    scenarios: Sequence[Scenario], out_dir: Path, progress: bool = True, plots: bool = True
) -> list[RunResult]:
    """Run every variant, then write metrics.json, the resolved scenario and the plots.

    Parameters
    ----------
    scenarios : sequence of Scenario
        The variants of one file (from :func:`~orchestrator.scenario.files.load_scenario`).
    out_dir : Path
        Output folder (created).
    progress : bool
        Show a progress bar on a terminal.
    plots : bool
        Write PNG plots.

    Returns
    -------
    list of RunResult

    Raises
    ------
    WriteError
        An output could not be written (after everything else that could be was written).
    """
    files.make_folder(out_dir)
    live = _Live()
    results: list[RunResult] = []

    def salvage(reason: str) -> None:  # from the interrupt watcher: the main thread is stuck in a slave
        done = list(results)
        if live.scn is not None and live.rec is not None:
            if hasattr(live.master, "salvage_sync"):  # the native loop's rows so far
                live.master.salvage_sync()
            live.rec.close()
            metrics = _metrics_of(live.scn, live.rec, live.master)
            run: RunStatus = {"status": "interrupted", "error": f"interrupted: {reason}", "ticks": live.master.k}
            metrics["run"] = run
            done.append(
                RunResult(live.scn.variant, "interrupted", reason, live.master.k, 0.0, [], np.zeros(0), metrics)
            )
        _write_metrics(out_dir, scenarios[0], done)

    with run_log(out_dir / "run.log") as log, InterruptGuard(salvage) as guard:
        _run_all(scenarios, out_dir, log, progress, plots, guard, live, results)
    return results


def _write_metrics(out_dir: Path, first: Scenario, results: Sequence[RunResult]) -> None:
    doc = {"scenario": first.name, "file": str(first.file), "variants": {r.variant: r.metrics for r in results}}
    files.write_atomic(out_dir / "metrics.json", json.dumps(_finite(doc), indent=2) + "\n")


def _run_all(
    scenarios: Sequence[Scenario],
    out_dir: Path,
    log: logging.Logger,
    progress: bool,
    plots: bool,
    guard: InterruptGuard,
    live: _Live,
    results: list[RunResult],
) -> None:
    first = scenarios[0]
    log.info("scenario %s (%s), variants: %s", first.name, first.file, ", ".join(s.variant for s in scenarios))
    if first.model_summary is not None:
        source, parameters = first.model_summary
        log.info("plant parameters: %s", parameters)
        log.info("plant parameter source: %s", source)

    several = len(scenarios) > 1
    resolved: dict[str, Any] = {}
    write_errors: list[WriteError] = []
    try:
        for scn in scenarios:
            vdir = out_dir / scn.variant if several else out_dir
            result = run_variant(scn, vdir, log, progress, guard, live)
            results.append(result)
            resolved[scn.variant] = {**scn.tree, "resolved": _resolved_extra(scn, result.plan)}
            if result.write_error is not None and result.status != "failed":  # a failed run says so itself
                write_errors.append(result.write_error)
            if plots and result.ticks:
                specs = scn.plots or default_plots(result.names)
                plot_runs(vdir, {scn.variant: (result.names, result.table)}, specs, _references(scn))
            if result.status == "interrupted" or result.write_error is not None:
                break
        if plots and several and any(r.ticks for r in results):
            specs = first.plots or default_plots(results[0].names)
            runs = {r.variant: (r.names, r.table) for r in results}
            own = {scn.variant: scn.plots for scn in scenarios if scn.plots}
            compare = [{**s, "name": f"compare_{s['name']}", "compares": s["name"]} for s in specs]
            plot_runs(out_dir, runs, compare, _references(first), own)
    finally:
        _write_metrics(out_dir, first, results)
        files.write_atomic(
            out_dir / "scenario.resolved.yaml",
            yaml.safe_dump(resolved if several else resolved.get(first.variant, {}), sort_keys=False),
        )
    if write_errors:
        raise write_errors[0]


def _resolved_extra(scn: Scenario, plan: dict[str, Any]) -> dict[str, Any]:
    extra: dict[str, Any] = {"variant": scn.variant, "plan": plan}
    if scn.model_summary is not None:
        source, parameters = scn.model_summary
        extra["plant_parameters"] = parameters
        extra["plant_parameter_source"] = source
    return extra
