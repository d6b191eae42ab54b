"""Parameter sweeps: grid or seeded random sampling over any scenario value, on local processes or Dask.

A sweep is the ``sweep:`` section of a scenario::

    sweep:
      mode: grid                 # or random (then ``samples`` and ``seed``)
      variants: [proposed, smc]  # default: every variant of the file
      parameters:
        signals.setpoint.value: {logspace: [-2, 2, 9]}     # 10^-2 .. 10^2, 9 points
        slaves.plant.parameters.u_max: {values: [0.0, 0.5]}
        slaves.plant.parameters.inertia: {percent: 20}     # +-20 % of the resolved nominal value
        model.zeta: {uniform: [0.005, 0.05]}               # random mode
        slaves.estimator.parameters.initial.0: {values: [1, 10], also: [slaves.plant.initial.x]}

Every run is the scenario with the sample applied as ``--set`` overrides, so it is validated like
any scenario; a run that fails or whose sample is invalid is a row with its error. Rows are appended
to ``sweep.csv`` as runs finish; running the same sweep into the same folder skips the runs already
there. Each worker process keeps its FMU instances and resets them between runs.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from orchestrator import files, plugins
from orchestrator.errors import InputError, Problem, ScenarioError, SweepError, clip, shown
from orchestrator.results.chattering import KEYS as CHATTERING_KEYS
from orchestrator.run.interrupts import terminate_as_interrupt
from orchestrator.scenario.files import Scenario, key_parts, load_scenario
from orchestrator.scenario.limits import sweep_problem, sweep_size
from orchestrator.scenario.slave_types import slave_type
from orchestrator.studies import executors
from orchestrator.studies.summary import failure_class, json_ready, settled, summarize

STEP_KEYS = (
    "settling_time",
    "abs_band_time",
    "overshoot_pct",
    "undershoot_pct",
    "steady_state_rms",
    "ise",
    "iae",
    "itse",
    "itae",
    "final_error",
)
"""The columns of each step metric (NAME.KEY)."""
GROUP_KEYS = {
    "control": ("peak_abs", "energy", "total_variation", "saturated_fraction"),
    "observer": ("convergence_time", "rms_error"),
}
"""The columns of the other metrics groups, when a scenario asks for them."""
RUN_COLUMNS = ["run.ticks", "run.wall_time_s", "run.engine"]
RECHECK_COLUMNS = ["recheck.status", "recheck.settling_time", "recheck.error"]
MAX_TABLE_BYTES = 1 << 30  # a sweep.csv read back to resume
DISTRIBUTIONS = ("values", "logspace", "linspace", "uniform", "normal", "percent")


# ---------------------------------------------------------------------------------------- sampling
def _nominal(scn: Scenario, key: str) -> float:
    """The resolved value of ``key`` in the nominal scenario (for percentages)."""
    parts, _ = key_parts(scn.tree, key)
    if len(parts) == 4 and parts[0] == "slaves" and parts[2] == "parameters" and parts[1] in scn.slaves:
        value = scn.slaves[parts[1]].values.get(parts[3])
        if isinstance(value, int | float):
            return float(value)
    node: Any = scn.tree
    for part in parts:
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            node = None
            break
    if isinstance(node, bool) or not isinstance(node, int | float):
        raise SweepError(f"sweep.parameters.{key}: percent needs a numeric value in the scenario, found {node!r}")
    return float(node)


def _points(key: str, spec: dict[str, Any], nominal: Any) -> list[Any]:
    """The discrete values of a grid parameter."""
    if "values" in spec:
        return list(spec["values"])
    if "logspace" in spec or "linspace" in spec:
        kind = "logspace" if "logspace" in spec else "linspace"
        a, b, n = spec[kind]
        if n != int(n) or n < 1:
            raise SweepError(f"sweep.parameters.{key}.{kind}: expected [start, stop, count], found {spec[kind]}")
        fn = np.logspace if kind == "logspace" else np.linspace
        return [float(v) for v in fn(a, b, int(n))]
    if "percent" in spec:
        p = spec["percent"] / 100.0
        return [nominal() * (1 - p), nominal(), nominal() * (1 + p)]
    raise SweepError(f"sweep.parameters.{key}: a grid needs values, logspace, linspace or percent (mode: random?)")


def _draw(key: str, spec: dict[str, Any], nominal: Any, rng: np.random.Generator) -> Any:
    """One random value of a parameter."""
    if "uniform" in spec:
        a, b = spec["uniform"][:2]
        return float(rng.uniform(a, b))
    if "normal" in spec:
        mu, sigma = spec["normal"][:2]
        return float(rng.normal(mu, sigma))
    if "percent" in spec:
        p = spec["percent"] / 100.0
        return float(nominal() * rng.uniform(1 - p, 1 + p))
    points = _points(key, spec, nominal)
    return points[int(rng.integers(len(points)))]


def samples(spec: dict[str, Any], nominal_scenario: Scenario) -> list[dict[str, Any]]:
    """Every sample of a sweep, in a fixed order (the same on every machine and executor)."""
    return [values for _, values in draws(spec, nominal_scenario)]


def draws(spec: dict[str, Any], nominal_scenario: Scenario) -> list[tuple[int | None, dict[str, Any]]]:
    """Every sample of a sweep with the seed it was drawn with (None in grid mode), in a fixed order."""
    params: dict[str, dict[str, Any]] = spec["parameters"]
    for key, p in params.items():
        given = [d for d in DISTRIBUTIONS if d in p]
        if len(given) != 1:
            raise SweepError(
                f"sweep.parameters.{key}: expected exactly one of {', '.join(DISTRIBUTIONS)}, found {given}"
            )

    def nominal_of(key: str) -> Callable[[], float]:
        return lambda: _nominal(nominal_scenario, key)

    if spec.get("mode", "grid") == "grid":
        axes = [(k, _points(k, p, nominal_of(k))) for k, p in params.items()]
        out: list[dict[str, Any]] = [{}]
        for key, points in axes:
            out = [{**s, key: v} for s in out for v in points]
        return [(None, s) for s in out]
    result: list[tuple[int | None, dict[str, Any]]] = []
    for seed in spec.get("seeds") or [spec.get("seed", 0)]:
        rng = np.random.default_rng(seed)
        result += [
            (seed, {k: _draw(k, p, nominal_of(k), rng) for k, p in params.items()})
            for _ in range(spec.get("samples", 100))
        ]
    return result


def _exists(tree: Any, key: str) -> bool:
    parts, _ = key_parts(tree, key)
    node = tree
    for part in parts:
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return False
    return True


def _check_names(scenario: Path, sets: list[str], spec: dict[str, Any], first: dict[str, Any], nominal: Any) -> None:
    """Refuse, before any run, a swept key that names nothing the scenario has (every run would fail).

    A key absent from the file is tried with the first sample's values: a problem the scenario
    then has at that key (an FMU without such a parameter, an unknown section) names it.
    """
    new = [k for k in spec["parameters"] if not _exists(nominal.tree, k)]
    if not new:
        return
    try:
        load_scenario(scenario, [*sets, *overrides(first, spec)], nominal.variant)
    except ScenarioError as exc:
        for problem in exc.problems:
            key = problem.key or ""
            hit = next((k for k in new if key == k or k.startswith(f"{key}.") or key.startswith(f"{k}.")), None)
            if hit is not None:
                raise SweepError(
                    f"sweep.parameters.{hit}: names nothing this scenario has, so every run would fail: "
                    f"{key}: {problem.message}"
                ) from None


def overrides(sample: dict[str, Any], spec: dict[str, Any]) -> list[str]:
    """``--set`` strings for a sample (a parameter's ``also`` keys get the same value)."""
    out = []
    for key, value in sample.items():
        for target in (key, *spec["parameters"][key].get("also", [])):
            out.append(f"{target}={json.dumps(value)}")
    return out


# ---------------------------------------------------------------------------------------- one run
_CACHE: dict[tuple[str, str, float | None, str], Any] = {}
"""Per worker process: FMU slaves by (name, file, sandbox timeout), instantiated once and reset
between runs; replaced when broken (a sandbox whose FMU crashed)."""


def _flatten(metrics: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested metrics groups as dotted column names (chattering.tau.tv_rate)."""
    out: dict[str, Any] = {}
    for key, value in metrics.items():
        if isinstance(value, dict):
            out.update(_flatten(value, f"{prefix}{key}."))
        elif prefix:
            out[f"{prefix}{key}"] = value
    return out


@dataclass(frozen=True)
class SweepTask:
    """One run of a sweep: a sample for one variant, sent to a worker process or a Dask worker."""

    run: int  # the row: sample * number of variants + the variant's position
    sample: int
    seed: int | None  # what the sample was drawn with (None in grid mode)
    variant: str
    values: dict[str, Any]  # the sample: swept key -> value
    path: str  # the scenario file
    sets: list[str]  # --set overrides: the command line's, then the sample's (then a recheck's)


def run_task(task: SweepTask) -> dict[str, Any]:
    """Run one sample of one variant; never raises: problems become the row's error."""
    from orchestrator.run.runner import simulate
    from orchestrator.scenario.assemble import make_slave

    row: dict[str, Any] = {
        "run": task.run,
        "sample": task.sample,
        "seed": task.seed,
        "variant": task.variant,
        **task.values,
    }
    try:
        scn = load_scenario(task.path, task.sets, task.variant)[0]
        slaves = {}
        for name, cfg in scn.slaves.items():
            key = (name, str(cfg.fmu_file()) if cfg.is_fmu else "", cfg.sandbox_timeout, repr(cfg.fmu_options))
            if slave_type(cfg.type).reusable:
                if key not in _CACHE or _CACHE[key].broken:
                    _CACHE[key] = make_slave(cfg)
                slaves[name] = _CACHE[key]
            else:
                slaves[name] = make_slave(cfg)
        metrics = simulate(scn, slaves)
        row.update(_flatten(metrics))
        row["status"] = metrics["run"]["status"]
        row["error"] = metrics["run"]["error"] or ""
    except ScenarioError as exc:
        row.update(status="invalid", error=" | ".join(str(p) for p in exc.problems))
    except Exception as exc:  # a bug or a broken slave must cost one row, not the sweep
        row.update(status="failed", error=f"{type(exc).__name__}: {exc}")
    return row


# ---------------------------------------------------------------------------------------- the table
def _signature(path: Path, sets: list[str], spec: dict[str, Any]) -> str:
    text = (
        files.read_input(Path(path), "scenario file") + json.dumps([sets, spec], sort_keys=True, default=str).encode()
    )
    return hashlib.sha256(text).hexdigest()[:16]


def _columns(keys: list[str], scenarios: Iterable[Scenario], recheck: bool = False) -> list[str]:
    """The table's columns: run identity, swept keys, metrics, what the slaves declare they report."""
    scenarios = list(scenarios)
    classes = (cfg.cls or cfg.twin for scn in scenarios for cfg in scn.slaves.values())  # a compiled twin's too
    reports = {r for cls in classes if cls for r in cls.REPORTS}
    specs = [scn.metrics or {} for scn in scenarios]
    steps = dict.fromkeys(n for m in specs for n in (m.get("step") or {}))
    groups = [g for g in GROUP_KEYS if any(m.get(g) for m in specs)]
    names = dict.fromkeys(n for m in specs for n in (m.get("chattering") or {}))
    metric_columns = [
        *(f"{n}.{k}" for n in steps for k in STEP_KEYS),
        *(f"{g}.{k}" for g in groups for k in GROUP_KEYS[g]),
        *(f"chattering.{n}.{k}" for n in names for k in CHATTERING_KEYS),
    ]
    extra = RECHECK_COLUMNS if recheck else []
    return [
        "run",
        "sample",
        "seed",
        "variant",
        "status",
        "error",
        *keys,
        *metric_columns,
        *sorted(reports),
        *RUN_COLUMNS,
        *extra,
    ]


def _cell(value: Any) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, list | dict):
        return json.dumps(value)
    return repr(value) if isinstance(value, float) else str(value)


def read_table(path: Path) -> list[dict[str, str]]:
    """The rows of a sweep.csv (cells as text; empty for a missing value).

    Raises
    ------
    SweepError
        The file is not a sweep table: a row without a whole run number, or not CSV text.
    """
    if not path.exists():
        return []
    try:
        text = files.read_input(path, "sweep table", MAX_TABLE_BYTES).decode("utf-8")
        rows = list(csv.DictReader(io.StringIO(text, newline="")))
    except InputError as exc:
        raise SweepError(str(exc)) from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise SweepError(f"{path} is not a sweep table ({clip(exc)}); remove it or choose another --out") from None
    for line, row in enumerate(rows, start=2):
        if not str(row.get("run") or "").isdigit():
            raise SweepError(
                f"{path}:{line}: expected a run number in column 'run', found {shown(row.get('run'))}; "
                "the table is damaged: remove it (the runs are made again) or choose another --out"
            )
    return rows


def _read_meta(path: Path) -> dict[str, Any] | None:
    """The sweep.json of a folder (None if there is none); a damaged one is a SweepError."""
    if not path.exists():
        return None
    try:
        meta = json.loads(files.read_input(path, "sweep record", 1 << 20))
    except InputError as exc:
        raise SweepError(str(exc)) from None
    except ValueError as exc:
        meta = exc
    if not isinstance(meta, dict) or not isinstance(meta.get("signature"), str):
        raise SweepError(f"{path} is not a sweep record; remove it (with sweep.csv) or choose another --out")
    return meta


def failure_classes(out: Path, root: Path | None = None) -> dict[str, str]:
    """Why each run of the finished sweep in ``out`` did not settle, as summary.json counts it.

    Parameters
    ----------
    out : Path
        The sweep's folder (sweep.json and sweep.csv).
    root : Path, optional
        The folder the sweep's scenario path in sweep.json is relative to (default: the current one).

    Returns
    -------
    dict
        Run number (as in sweep.csv) to its class: ``settled``, or a class of
        :func:`orchestrator.studies.summary.failure_class`; empty for a sweep without step metrics.

    Raises
    ------
    SweepError
        ``out`` holds no sweep (or a damaged sweep.json).
    """
    meta = _read_meta(out / "sweep.json")
    if meta is None:
        raise SweepError(f"{out}: no sweep.json: not a sweep's folder")
    scenario = Path(str(meta["scenario"]))
    nominal = load_scenario(
        root / scenario if root is not None and not scenario.is_absolute() else scenario, meta["sets"]
    )
    by = (nominal[0].metrics or {}).get("settled_by")
    if by is None:
        return {}
    variants = {scn.variant: scn for scn in nominal}
    classifiers = plugins.registry().classifiers
    return {
        r["run"]: failure_class(r, variants.get(r["variant"]), by, classifiers) for r in read_table(out / "sweep.csv")
    }


def run_sweep(
    scenario: Path,
    out: Path,
    sets: Iterable[str] = (),
    workers: int | None = None,
    scheduler: str | None = None,
    dask_local: int | None = None,
    progress: bool = True,
    plots: bool = True,
) -> dict[str, Any]:
    """Run (or finish) a sweep into ``out``.

    Parameters
    ----------
    scenario : Path
        Scenario file with a ``sweep:`` section.
    out : Path
        Output folder: sweep.csv (one row per run), sweep.json, plots. A folder holding the same
        sweep is resumed; one holding another sweep is refused.
    sets : iterable of str
        ``--set`` overrides applied to every run.
    workers : int, optional
        Local worker processes (default: every core).
    scheduler, dask_local : optional
        Run on a Dask scheduler at this address, or on a local Dask cluster of this many workers.
    progress, plots : bool

    Returns
    -------
    dict
        Counts and timing: runs, done now, skipped, failed, wall time, runs per second.
    """
    sets = list(sets)
    nominal = load_scenario(scenario, sets)
    spec = nominal[0].tree.get("sweep")
    if not spec:
        raise ScenarioError([Problem(str(scenario), None, "sweep", "this scenario has no sweep section")])
    variants = spec.get("variants") or [s.variant for s in nominal]
    unknown = [v for v in variants if v not in {s.variant for s in nominal}]
    if unknown:
        raise SweepError(f"sweep.variants: no variant {', '.join(unknown)} in {scenario}")
    too_many = sweep_problem(
        sweep_size(spec, len(variants)), nominal[0].limits, nominal[0].n_steps, len(nominal[0].slaves)
    )
    if too_many:
        raise SweepError(f"{scenario}: sweep: {too_many}")
    points = draws(spec, nominal[0])
    keys = list(spec["parameters"])
    if points:  # against a variant the sweep runs (another may lack what it sweeps: a one-mode plant)
        swept = next(s for s in nominal if s.variant == variants[0])
        _check_names(scenario, sets, spec, points[0][1], swept)
    tasks = [
        SweepTask(
            run=i * len(variants) + j,
            sample=i,
            seed=seed,
            variant=v,
            values=s,
            path=str(scenario),
            sets=[*sets, *overrides(s, spec)],
        )
        for i, (seed, s) in enumerate(points)
        for j, v in enumerate(variants)
    ]
    files.make_folder(out)
    meta_path, table_path = out / "sweep.json", out / "sweep.csv"
    signature = _signature(scenario, sets, spec)
    meta = _read_meta(meta_path)
    if meta is not None and meta["signature"] != signature:
        raise SweepError(f"{out} holds a different sweep (another scenario, sweep or --set); choose another --out")
    recheck = spec.get("recheck") or {}
    judge = (nominal[0].metrics or {}).get("settled_by")
    if recheck and judge is None:
        raise SweepError(f"{scenario}: sweep.recheck runs again what did not settle: it needs a metric in metrics.step")
    columns = _columns(keys, nominal, bool(recheck))
    previous = read_table(table_path)
    if previous and list(previous[0]) != columns:
        raise SweepError(f"{table_path} has other columns than this sweep writes; choose another --out")
    files.write_atomic(
        meta_path,
        json.dumps(
            {"signature": signature, "scenario": str(scenario), "sets": sets, "sweep": spec, "runs": len(tasks)},
            indent=2,
            default=str,
        ),
    )
    done = {int(r["run"]) for r in previous if r.get("status")}
    todo = [t for t in tasks if t.run not in done]
    if not table_path.exists():
        files.start(table_path, _row_text(columns))
    start = time.perf_counter()
    failed = 0
    finished = 0
    executor = (
        executors.dask(run_task, todo, scheduler, dask_local or 2)
        if (scheduler or dask_local)
        else executors.local(run_task, todo, workers or _cores())
    )
    try:
        with terminate_as_interrupt():
            for row in executor:
                files.append(table_path, _row_text([_cell(row.get(c)) for c in columns]))
                finished += 1
                failed += row.get("status") not in ("completed", "terminated")
                if progress:
                    _progress(finished, len(todo), failed, time.perf_counter() - start)
    finally:
        executor.close()  # stops the workers now if the loop ended early (an interrupt, a write error)
        if progress and todo:
            sys.stderr.write("\n")
    rechecked = (
        _recheck(table_path, columns, tasks, recheck, judge, workers, scheduler, dask_local) if recheck and judge else 0
    )
    _sort_table(table_path, columns)
    rows = read_table(table_path)
    by_variant = {scn.variant: scn for scn in nominal}
    result = summarize(rows, by_variant, judge, plugins.registry().classifiers)
    files.write_atomic(out / "summary.json", json.dumps(json_ready(result), indent=2, default=str) + "\n")
    if plots:
        from orchestrator.studies.sweep_plots import plot_sweep

        plot_sweep(out, rows, keys, spec, judge)
    wall = time.perf_counter() - start
    statuses = [r.get("status") for r in rows]
    return {
        "summary": result,
        "rechecked": rechecked,
        "runs": len(tasks),
        "done_now": finished,
        "skipped": len(tasks) - len(todo),
        "failed_now": failed,
        "invalid": statuses.count("invalid"),
        "failed": sum(st not in ("completed", "terminated", "invalid") for st in statuses),
        "wall_time_s": wall,
        "runs_per_s": finished / wall if wall > 0 else math.inf,
    }


def _recheck(
    table_path: Path,
    columns: list[str],
    tasks: list[SweepTask],
    recheck: dict[str, Any],
    judge: str,
    workers: int | None,
    scheduler: str | None,
    dask_local: int | None,
) -> int:
    """Run every run that did not settle again with the ``recheck`` overrides; the result goes into
    its row's recheck.* columns (rows that have one already are not run again)."""
    rows = read_table(table_path)
    pending = {
        int(r["run"])
        for r in rows
        if not settled(r, judge) and r.get("status") != "invalid" and not r.get("recheck.status")
    }
    if not pending:
        return 0
    extra = [f"{key}={json.dumps(value)}" for key, value in recheck.items()]
    todo = [replace(t, sets=[*t.sets, *extra]) for t in tasks if t.run in pending]
    executor = (
        executors.dask(run_task, todo, scheduler, dask_local or 2)
        if (scheduler or dask_local)
        else executors.local(run_task, todo, workers or _cores())
    )
    results: dict[int, dict[str, Any]] = {}
    try:
        with terminate_as_interrupt():
            for row in executor:
                results[int(row["run"])] = row
    finally:
        executor.close()
    for r in rows:
        again = results.get(int(r["run"]))
        if again is not None:
            r["recheck.status"] = again.get("status") or ""
            r["recheck.settling_time"] = _cell(again.get(f"{judge}.settling_time"))
            r["recheck.error"] = again.get("error") or ""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    files.write_atomic(table_path, buffer.getvalue())
    return len(results)


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def _progress(done: int, total: int, failed: int, elapsed: float) -> None:
    if not sys.stderr.isatty():
        return
    eta = elapsed / done * (total - done) if done else 0.0
    sys.stderr.write(f"\rruns {done}/{total}  failed {failed}  elapsed {elapsed:6.1f} s  ETA {eta:6.1f} s")
    sys.stderr.flush()


def _row_text(cells: list[str]) -> bytes:
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerow(cells)
    return buffer.getvalue().encode("utf-8")


def _sort_table(path: Path, columns: list[str]) -> None:
    """Rewrite the table in run order (rows arrive in completion order); atomic."""
    rows = sorted(read_table(path), key=lambda r: int(r["run"]))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    files.write_atomic(path, buffer.getvalue())
    try:
        import pyarrow.csv as pacsv
        import pyarrow.parquet as pq
    except ImportError:  # Parquet is optional
        return
    parquet = io.BytesIO()
    pq.write_table(pacsv.read_csv(path), parquet)
    files.write_atomic(path.with_suffix(".parquet"), parquet.getvalue())
