"""FMI 3.0 clocks in a scenario: what drives each input clock, and whether its ticks meet the grid.

- A clock connects to a clock; a number connects to a clock only from a scenario signal (it ticks
  where the signal is not 0).
- A time-based input clock ticks on its own: a source is accepted only if both are periodic clocks
  of the same interval.
- A triggered input clock needs a source: a connection, or a ``tick`` event.
- Co-Simulation: a periodic input clock's ticks must fall on communication points of the slave's step,
  unless the FMU can be stopped at a tick inside a step (early return on request, or a variable
  communication step: :func:`~orchestrator.slaves.fmu.clocks.tick_capability`).
"""

from __future__ import annotations

import math
from typing import Any

from orchestrator.engine.graph import Connection
from orchestrator.errors import FMUDescriptionError
from orchestrator.scenario.checks.core import Checker, parse_endpoint
from orchestrator.scenario.model import SlaveConfig
from orchestrator.slaves.fmu import choose_interface
from orchestrator.slaves.fmu.clocks import ClockInfo, off_grid, read_clocks, tick_capability


def _clocks(cfg: SlaveConfig) -> dict[str, ClockInfo]:
    sample = cfg.options.get("sample")
    if cfg.builtin is not None and sample is not None:  # a sampled build: known without building it
        return {"sample": ClockInfo("sample", 0, "input", "fixed", float(sample))}
    if cfg.fmu is None or not any(v.type == "Clock" for v in cfg.variables.values()):
        return {}
    try:
        return read_clocks(cfg.fmu)
    except FMUDescriptionError:
        return {}  # reported with the slave already


def check_clocks(
    ck: Checker,
    slaves: dict[str, SlaveConfig],
    items: list[Any],
    connections: list[Connection],
    events: list[dict[str, Any]],
    h: Any,
) -> None:
    """Record a problem for each clock that is driven wrongly, not at all, or off the grid."""
    clocks = {name: _clocks(cfg) for name, cfg in slaves.items()}
    ticked = {t for ev in events for t in ev.get("tick") or []}
    driven: set[tuple[str, str]] = set()
    for c in connections:
        src_type = slaves[c.src].variables[c.src_var].type
        dst_type = slaves[c.dst].variables[c.dst_var].type
        if "Clock" not in (src_type, dst_type):
            continue
        path = ("connections", _index(items, c))
        driven.add((c.dst, c.dst_var))
        src, dst = clocks[c.src].get(c.src_var), clocks[c.dst].get(c.dst_var)
        if src_type != "Clock" and slaves[c.src].type != "signal":
            ck.add(
                path,
                f"{c.dst}.{c.dst_var} is a clock: its source must be a clock or a scenario signal, "
                f"found {c.src}.{c.src_var} ({src_type})",
            )
        elif dst is not None and dst.time_based:
            if src is None or not (src.periodic and dst.periodic):
                what = f"{c.src}.{c.src_var} is {src.kind() if src else 'a signal'}"
                ck.add(
                    path,
                    f"incompatible clocks: {what} but {c.dst}.{c.dst_var} ticks on its own ({dst.kind()}); "
                    "only a triggered input clock takes a source",
                )
            elif not _same(src.interval, dst.interval):
                ck.add(
                    path,
                    f"incompatible clock intervals: {c.src}.{c.src_var} ticks every {src.interval:g} s, "
                    f"{c.dst}.{c.dst_var} every {dst.interval:g} s",
                )
    for name, cfg in slaves.items():
        step = h * cfg.step_multiple if isinstance(h, int | float) else None
        scheduled = _interface(cfg) == "scheduled-execution"
        stops_at_ticks = scheduled or (bool(clocks[name]) and cfg.fmu is not None and _capability(cfg) is not None)
        for clock in clocks[name].values():
            if clock.causality != "input":
                continue
            ref = f"{name}.{clock.name}"
            if not clock.time_based:
                if (name, clock.name) not in driven and ref not in ticked:
                    ck.add(
                        ("slaves", name),
                        f"input clock {ref} ({clock.kind()}) has no source: connect an output clock or a "
                        f"signal to it, or tick it with an event (tick: [{ref}])",
                    )
            elif clock.periodic and step is not None and not stops_at_ticks:
                why = off_grid(clock, step)
                if why and cfg.builtin is not None:  # the sampled law is held between ticks on the grid
                    ck.add(
                        ("slaves", name, "sample"),
                        f"the sampled law's clock {ref} ticks every {clock.interval:g} s, but {why}: give a "
                        f"whole multiple of {step:g} s",
                    )
                elif why:
                    ck.add(
                        ("time", "step"),
                        f"input clock {ref} ({clock.kind()}) misses communication points: {why}, and {name}'s FMU "
                        "can neither return early on request (canReturnEarlyAfterIntermediateUpdate) nor take a "
                        "variable communication step (canHandleVariableCommunicationStepSize)",
                    )


def check_tick_targets(ck: Checker, path: tuple, targets: list[Any], slaves: dict[str, SlaveConfig]) -> None:
    """A ``tick`` event names triggered input clocks."""
    for i, target in enumerate(targets):
        slave, var = parse_endpoint(str(target))
        cfg = slaves.get(slave)
        v = cfg.variables.get(var or "") if cfg is not None else None
        if v is None or v.type != "Clock" or v.causality != "input":
            names = [f"{n}.{x}" for n, s in slaves.items() for x, w in s.variables.items() if w.type == "Clock"]
            ck.add((*path, i), f"no input clock {target!r} (clocks: {', '.join(names) or 'none'})")
            continue
        clock = _clocks(cfg).get(var or "") if cfg is not None else None
        if clock is not None and clock.interval_variability != "triggered":
            ck.add((*path, i), f"{target} is {clock.kind()}: only a triggered clock is ticked by an event")


def _interface(cfg: SlaveConfig) -> str | None:
    try:
        return choose_interface(cfg.fmu, cfg.interface) if cfg.fmu is not None else None
    except FMUDescriptionError:
        return None


def _capability(cfg: SlaveConfig) -> str | None:
    try:
        return tick_capability(cfg.fmu) if cfg.fmu is not None else None
    except FMUDescriptionError:
        return None


def _same(a: float | None, b: float | None) -> bool:
    return a is not None and b is not None and math.isclose(a, b, rel_tol=1e-12)


def _index(items: list[Any], c: Connection) -> int:
    """The connections entry a connection came from (the first that names both ends)."""
    for i, item in enumerate(items):
        text = (
            item if isinstance(item, str) else f"{item.get('from')}->{item.get('to')}" if isinstance(item, dict) else ""
        )
        if f"{c.src}.{c.src_var}" in text.replace(" ", "") and f"{c.dst}.{c.dst_var}" in text.replace(" ", ""):
            return i
    return 0
