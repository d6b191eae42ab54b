"""Every check of one scenario variant, by subject; :func:`validate` runs them all.

The schema (orchestrator.scenario.spec) checks each key on its own; these checks need more than
one key: names that exist, units that agree, loops, the slaves' own parameter rules. Every problem
is recorded with its file, line and key path, so one pass reports all of them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from orchestrator import plugins
from orchestrator.engine.pacing import Realtime
from orchestrator.scenario.checks.clocks import check_clocks
from orchestrator.scenario.checks.connections import check_connections, check_order
from orchestrator.scenario.checks.core import Checker
from orchestrator.scenario.checks.dcp import check_dcp_step
from orchestrator.scenario.checks.derived import check_derived
from orchestrator.scenario.checks.engine import config_obstacle
from orchestrator.scenario.checks.events import check_events
from orchestrator.scenario.checks.outputs import check_metrics, check_plots, check_record
from orchestrator.scenario.checks.signals import check_signals
from orchestrator.scenario.checks.time import check_time
from orchestrator.scenario.limits import Limits, count_problem, run_problem, sweep_problem, sweep_size
from orchestrator.scenario.model import Scenario, SlaveConfig
from orchestrator.scenario.schema import INVALID, Ctx
from orchestrator.scenario.slave_types import configure, slave_type
from orchestrator.scenario.spec import SCHEMA, safe_file_name
from orchestrator.scenario.yaml_lines import LDict, plain
from orchestrator.settings import from_mapping


def validate(
    file: Path, tree: LDict, variant: str, ctx: Ctx, import_code: bool = True, order: bool = True
) -> Scenario | None:
    """The scenario of one variant's tree, or None after recording its problems in ``ctx``.

    With ``import_code`` False no module the scenario names is imported: its Python slaves are
    checked by their class strings only and left out of the scenario (which then cannot run).
    With ``order`` False an algebraic loop is no problem (an export: SSP carries no algorithm).
    """
    ck = Checker(file, tree, variant, ctx, import_code)
    n_before = ck.count
    data = SCHEMA.check(tree, "", ck.root_origin, ctx)
    if data is INVALID:
        data = _salvage(ck)
    t = data.get("time") or {}
    t0, stop, h = t.get("start", 0.0), t.get("stop"), t.get("step")
    n_steps = check_time(ck, t0, stop, h)
    model, summary = _model(ck, data.get("model"))
    slaves = check_slaves(ck, data.get("slaves") or {}, model)
    check_dcp_step(ck, slaves, h)
    check_signals(ck, data.get("signals") or {}, slaves)
    connections = check_connections(ck, data.get("connections") or [], slaves)
    if ck.count == n_before:
        if order:  # an export needs no evaluation order; it needs the derived parameters all the same
            check_order(ck, data.get("algorithm"), slaves, connections)
        check_derived(ck, slaves, connections)
    record = check_record(ck, data.get("record") or {}, slaves)
    rec = data.get("record") or {}
    decimation = rec.get("decimation") or 1
    sampling = h * decimation if isinstance(h, int | float) else None
    metrics = check_metrics(ck, data.get("metrics") or {}, slaves, record, sampling)
    plots = check_plots(ck, data.get("plots") or [], slaves, record)
    connected = {f"{c.dst}.{c.dst_var}" for c in connections}
    events = check_events(ck, data.get("events") or [], slaves, t0, stop, connected)
    check_clocks(ck, slaves, data.get("connections") or [], connections, events, h)
    limits = from_mapping(Limits, data.get("limits"))
    _check_size(ck, limits, n_steps, slaves, record, decimation, data.get("sweep"))
    if ck.count > n_before or not (isinstance(stop, float) and isinstance(h, float)):
        return None  # the schema made every valid time a float
    realtime = _realtime(data.get("realtime"), slaves)
    engine = data.get("engine") or "auto"
    if engine == "native":
        why = config_obstacle(slaves, connections, record, events, realtime is not None)
        if why:
            ck.add(("engine",), f"the native engine cannot run this scenario: {why}; use auto or python")
            return None
    # A paced run has time to spare: stream every 50 ms, so a crash or SIGKILL loses at most that
    # much (500 rows would be half a second at 1 kHz). Unpaced runs keep the cheaper 500.
    paced_rows = max(1, round(0.05 / (h * decimation)))
    flush_rows = rec.get("flush_rows") or (paced_rows if realtime else 500)
    return Scenario(
        file=file,
        name=data.get("name") or safe_file_name(file.stem),
        variant=variant,
        description=data.get("description") or "",
        t0=t0,
        stop=stop,
        h=h,
        n_steps=n_steps,
        algorithm=data.get("algorithm") or "gauss-seidel",
        model=model,
        model_summary=summary,
        slaves=slaves,
        connections=connections,
        events=events,
        record=record,
        decimation=decimation,
        flush_rows=flush_rows,
        metrics=metrics,
        plots=plots,
        output=data.get("output"),
        tree=plain(tree),
        realtime=realtime,
        limits=limits,
        engine=engine,
    )


def _check_size(
    ck: Checker,
    limits: Limits,
    n_steps: int,
    slaves: dict[str, SlaveConfig],
    record: list[str],
    decimation: int,
    sweep: dict[str, Any] | None,
) -> None:
    """A run and a sweep within ``limits`` (see orchestrator.scenario.limits)."""
    problems: list[tuple[tuple[str, ...], str | None] | None]
    problems = [run_problem(limits, n_steps, len(slaves), len(record), decimation)] if n_steps else []
    if sweep:
        if sweep.get("seeds") is not None and "seed" in (ck.tree.get("sweep") or {}):
            seeds = ck.where("sweep", "seeds")
            problems.append(
                (
                    ("sweep", "seed"),
                    f"has no effect: sweep.seeds (at {seeds[0]}:{seeds[1]}) replaces it; remove one of them",
                )
            )
        bad_count = count_problem(sweep)
        problems.append(bad_count)
        if n_steps and not bad_count:
            runs = sweep_size(sweep, len(sweep.get("variants") or [ck.variant]))
            problems.append((("sweep",), sweep_problem(runs, limits, n_steps, len(slaves))))
    for problem in problems:
        if problem and problem[1]:
            ck.add(problem[0], problem[1])


def _salvage(ck: Checker) -> dict[str, Any]:
    """Per-section values after a schema failure, so the semantic checks still report what they can."""
    out = {}
    for name, f in SCHEMA.fields.items():
        if isinstance(ck.tree, dict) and name in ck.tree:
            value = f.spec.check(ck.tree[name], name, ck.where(name), Ctx())
            out[name] = None if value is INVALID else value
        else:
            out[name] = f.default
    return out


def _model(ck: Checker, values: dict[str, Any] | None) -> tuple[Any, tuple[str, dict[str, float]] | None]:
    """The model object of a ``model:`` section, resolved by the plugin that registered it."""
    if not values:
        return None, None
    section = plugins.registry().model
    assert section is not None  # the schema refuses a model: section when no plugin registered one
    try:
        model = section.resolve(values)
    except ValueError as exc:
        key = getattr(exc, "key", "")
        ck.add(("model", key) if key else ("model",), str(exc))
        return None, None
    return model, section.summary(model)


def check_slaves(ck: Checker, specs: dict[str, Any], model: Any) -> dict[str, SlaveConfig]:
    """A configuration per valid slave, by its type; problems recorded for the others."""
    out: dict[str, SlaveConfig] = {}
    for name, spec in specs.items():
        if spec is not INVALID and spec is not None:
            cfg = configure(ck, name, spec, model)
            if cfg is not None:
                out[name] = cfg
    return out


def _lock_step(cfg: SlaveConfig) -> bool:
    """A DCP slave in NRT: a rig's type, stepped in lock-step rather than in real time."""
    return cfg.type == "dcp" and (cfg.options.get("dcp") or {}).get("mode") == "NRT"


def _realtime(spec: dict[str, Any] | None, slaves: dict[str, SlaveConfig]) -> Realtime | None:
    """The pacing settings, or None; a slave of a real-time type (a rig) switches pacing on unless it is
    turned off."""
    settings = from_mapping(Realtime, spec)
    enabled = settings.enabled
    if enabled is None:
        enabled = any(slave_type(cfg.type).realtime and not _lock_step(cfg) for cfg in slaves.values())
    return settings if enabled else None
