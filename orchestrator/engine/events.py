"""Timed scenario events: parameter changes, sensor fault injection, ticks of triggered clocks.

Events are ``before_tick`` hooks of the master: an event at time T takes effect at the first
communication point t_k >= T (within half a step), before anything is evaluated at t_k. A fault
acts on one output right after its slave produces it, so every consumer sees the faulty value.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from orchestrator.engine.master import Master
from orchestrator.errors import SimulationError
from orchestrator.settings import setting

FAULT_KINDS = ("bias", "gain", "stuck", "noise", "dropout")


@dataclass(frozen=True)
class Fault:
    """A sensor fault on one output, from the event's time on: every consumer sees the faulty value."""

    target: str = setting(doc="'slave.output' it acts on")
    kind: str = setting(
        doc="bias: + value; gain: x value; stuck: holds the first value; noise: + value N(0, 1); dropout: value",
        choices=FAULT_KINDS,
    )
    value: float = setting(0.0, "the fault's size, in the output's unit (gain: a factor)")
    duration: float = setting(math.inf, "seconds it lasts (default: to the end of the run)", gt=0.0)
    seed: int = setting(0, "seed of the noise", ge=0)


def make_fault(kind: str, value: float, seed: int) -> Callable[[float], float]:
    """The transformation a fault applies to a signal value."""
    if kind == "bias":
        return lambda v: v + value
    if kind == "gain":
        return lambda v: v * value
    if kind == "dropout":
        return lambda v: value
    if kind == "noise":
        rng = np.random.default_rng(seed)
        return lambda v: v + value * float(rng.standard_normal())
    if kind == "stuck":
        held: list[float] = []

        def stuck(v: float) -> float:
            if not held:
                held.append(v)
            return held[0]

        return stuck
    raise ValueError(f"unknown fault kind {kind!r}")


class EventSchedule:
    """Applies a scenario's events to a master as its run passes their times."""

    def __init__(self, master: Master, events: Sequence[dict[str, Any]], log: Callable[[str], None]) -> None:
        self.master = master
        self.log = log
        self.pending = sorted(events, key=lambda e: e["time"])
        self.active: list[tuple[float, str, Callable[[float, list], None]]] = []
        half = 0.5 * master.h
        self._due = [e["time"] - half for e in self.pending]

    def __call__(self, k: int, t: float) -> None:
        while self.pending and t >= self._due[0]:
            event = self.pending.pop(0)
            self._due.pop(0)
            self._apply(event, t)
        for entry in [a for a in self.active if t >= a[0]]:
            self.active.remove(entry)
            self.master.remove_output_hook(entry[1], entry[2])
            self.log(f"t = {t:.6g} s: fault on {entry[1]} ended")

    def _apply(self, event: dict[str, Any], t: float) -> None:
        for target, value in (event.get("set") or {}).items():
            slave, var = target.split(".", 1)
            try:
                self.master.set_value(slave, var, value)
            except SimulationError:
                raise
            except ValueError as exc:
                raise SimulationError(slave, t, f"event could not set {var} = {value!r}: {exc}", var) from None
            self.log(f"t = {t:.6g} s: set {target} = {value!r}")
        for target in event.get("tick") or []:
            slave, var = target.split(".", 1)
            self.master.slaves[slave].tick_clock(var)
            self.log(f"t = {t:.6g} s: tick {target}")
        fault = event.get("fault")
        if fault:
            slave, var = fault["target"].split(".", 1)
            slot = self.master.index[fault["target"]]
            transform = make_fault(fault["kind"], fault["value"], fault["seed"])

            def hook(now: float, values: list, slot: int = slot, transform: Callable = transform) -> None:
                values[slot] = transform(values[slot])

            self.master.add_output_hook(slave, hook)
            end = t + fault["duration"] if math.isfinite(fault["duration"]) else math.inf
            self.active.append((end, slave, hook))
            self.log(f"t = {t:.6g} s: fault {fault['kind']} ({fault['value']!r}) on {fault['target']}")
