"""Timed events: parameter changes and fault injection on outputs."""

from __future__ import annotations

from typing import Any

from orchestrator.scenario.checks.clocks import check_tick_targets
from orchestrator.scenario.checks.core import Checker, did_you_mean, parse_endpoint
from orchestrator.scenario.checks.slaves import value_problem
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import INVALID


def check_events(
    ck: Checker, events: list[Any], slaves: dict[str, SlaveConfig], t0: Any, stop: Any, connected: Any = ()
) -> list[dict]:
    """The valid events; each sets existing parameters (or an FMU's input nothing is connected to,
    of the ``slave.input`` names in ``connected``) or faults an existing output within the run."""
    out = []
    for i, ev in enumerate(events):
        path = ("events", i)
        if ev is INVALID:
            continue
        if sum(ev.get(k) is not None for k in ("set", "fault", "tick")) != 1:
            ck.add(path, "an event needs exactly one of 'set', 'fault' or 'tick'")
            continue
        check_tick_targets(ck, (*path, "tick"), ev.get("tick") or [], slaves)
        if isinstance(t0, float) and isinstance(stop, float) and not t0 <= ev["time"] <= stop:
            ck.add((*path, "time"), f"expected a time within [{t0:g}, {stop:g}], found {ev['time']:g}")
        for target, value in (ev.get("set") or {}).items():
            slave, var = parse_endpoint(target)
            cfg = slaves.get(slave)
            if cfg is None or var is None or var not in cfg.variables:
                names = [
                    f"{n}.{v}" for n, s in slaves.items() for v, x in s.variables.items() if x.causality == "parameter"
                ]
                ck.add((*path, "set", target), f"no parameter {target!r}{did_you_mean(target, names)}")
            elif cfg.variables[var].causality == "input" and cfg.is_fmu and f"{slave}.{var}" in connected:
                ck.add((*path, "set", target), f"{target} is an input fed by a connection: an event cannot set it")
            elif cfg.variables[var].causality == "input" and cfg.is_fmu:
                if problem := value_problem(cfg.variables[var], value):
                    ck.add((*path, "set", target), problem)
            elif cfg.variables[var].causality != "parameter":
                ck.add((*path, "set", target), f"{target} is an {cfg.variables[var].causality}, not a parameter")
            elif cfg.variables[var].variability not in (None, "tunable"):
                v = cfg.variables[var]
                ck.add(
                    (*path, "set", target),
                    f"{target} is a parameter with variability = {v.variability}: it can only be set before "
                    f"the run (under slaves.{slave}.parameters), not by an event; only tunable parameters "
                    "change during a run",
                )
            elif cfg.is_fmu and (problem := value_problem(cfg.variables[var], value)):
                ck.add((*path, "set", target), problem)
        fault = ev.get("fault")
        if fault:
            slave, var = parse_endpoint(fault["target"])
            cfg = slaves.get(slave)
            if cfg is None or var not in cfg.variables or cfg.variables[var].causality != "output":
                names = [
                    f"{n}.{v}" for n, s in slaves.items() for v, x in s.variables.items() if x.causality == "output"
                ]
                ck.add(
                    (*path, "fault", "target"), f"no output {fault['target']!r}{did_you_mean(fault['target'], names)}"
                )
        out.append(ev)
    return out
