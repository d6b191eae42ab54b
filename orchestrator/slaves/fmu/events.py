"""FMI 3.0 FMUs with events and clocks as slaves: Co-Simulation in event mode, and Scheduled Execution.

Both keep the slave interface; what the other slaves see is in docs/exchange-semantics.md:

- Input clocks tick at their own times (:class:`~orchestrator.slaves.fmu.clocks.Schedule`): a
  periodic one at ``anchor + j interval``, a changing or countdown one when the FMU announced it, a
  triggered one when its input (a connected output clock, a scenario signal) is true at a
  communication point, or a ``tick`` event asks (:meth:`ClockedSlave.tick_clock`). Ticks at a
  communication point are handled in ``set_inputs``, after the point's inputs are set, in priority
  order; ticks inside a communication step in ``do_step``, at their own time (Co-Simulation: the FMU
  is stopped there by early return on request or by a shorter ``fmi3DoStep``, see
  :func:`~orchestrator.slaves.fmu.clocks.tick_capability`; an FMU that can do neither is refused).
- The intervals the FMU gives (``fixed``/``tunable`` without ``intervalDecimal``, ``changing``,
  ``countdown``) are read in Initialization Mode, and again after every event (a changing clock's
  after its tick), with their qualifiers.
- Output clocks are polled after every event iteration and model partition; an output clock's value
  is True at a communication point where it ticked since the previous one.
- Clocked variables are read only at their clocks' ticks (and once after initialization); between
  ticks a clocked output keeps its value.
- Co-Simulation: the FMU is instantiated with ``eventModeUsed`` (and ``earlyReturnAllowed`` when it can
  return early). An event the FMU asks for in a step (``eventHandlingNeeded``, or an early return at
  an event) is handled at once in Event Mode, and the step goes on to the communication point; a
  point where a discrete-time input changes or an input clock ticks is an event too (the FMU's
  ``nextEventTime`` is its own to report from ``fmi3DoStep``; it is kept for error messages and
  :meth:`EventFMU3Slave.next_event_time`): inputs are set in Event Mode, ``fmi3UpdateDiscreteStates`` runs until
  nothing more is needed (at most :data:`MAX_EVENT_ITERATIONS` times) and Step Mode follows.
- Scheduled Execution: ``fmi3ActivateModelPartition`` for each tick, at the tick's time; ticks
  between communication points are activated in ``do_step`` at their own time.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from fmpy.fmi3 import (
    FMU3ScheduledExecution,
    fmi3Boolean,
    fmi3Clock,
    fmi3ClockUpdateCallback,
    fmi3Float64,
    fmi3InstanceEnvironment,
    fmi3IntervalQualifier,
    fmi3LockPreemptionCallback,
    fmi3LogMessageCallback,
    fmi3UnlockPreemptionCallback,
    fmi3ValueReference,
)

from orchestrator.errors import SimulationError, StopRequested
from orchestrator.slaves.fmu.clocks import (
    TICK_TOLERANCE,
    ClockInfo,
    Schedule,
    off_grid,
    ordered,
    read_clocks,
    tick_capability,
)
from orchestrator.slaves.fmu.fmi3 import FMU3Slave

MAX_EVENT_ITERATIONS = 1000
"""fmi3UpdateDiscreteStates calls in one event before the FMU is said not to converge."""
MAX_EARLY_RETURNS = 100_000
"""Early returns within one communication step before the step is said not to advance."""
_NOT_YET_KNOWN, _UNCHANGED, _CHANGED = 0, 1, 2  # fmi3IntervalQualifier


class ClockedSlave(FMU3Slave):
    """What the event-mode and the Scheduled Execution slaves share: clocks, their ticks, cached outputs."""

    def __init__(self, name: str, path: str | Path, logging: bool = False) -> None:
        super().__init__(name, path, logging)
        self._clock_info = read_clocks(self.path)
        self._inputs_clocks = [c for c in self._clock_info.values() if c.causality == "input"]
        self._output_clocks = [c for c in self._clock_info.values() if c.causality == "output"]
        self._schedule = Schedule(self._inputs_clocks)
        # the clocks a variable belongs to (FMI 3.0's clocks attribute)
        self._clocked = {v.name: [c.name for c in (getattr(v, "clocks", None) or [])] for v in self._md.modelVariables}
        self._ticked: set[str] = set()  # output clocks that ticked since the last point
        self._events = 0
        self._stop: StopRequested | None = None

    def tick_clock(self, name: str) -> None:
        """A triggered input clock ticks at the current communication point (a scenario's tick event)."""
        clock = self._clock_info.get(name)
        if clock is None or clock.causality != "input":
            names = ", ".join(c.name for c in self._inputs_clocks) or "none"
            raise ValueError(f"{self.name} has no input clock {name!r} (input clocks: {names})")
        self._schedule.pending.add(name)

    def clock_ticks(self) -> dict[str, list[float]]:
        """Every tick of every clock in this run, by clock name."""
        return {name: list(times) for name, times in self._schedule.times.items()}

    def report(self) -> dict[str, dict[str, float]]:
        out: dict[str, dict[str, float]] = {
            "clocks": {f"{self.name}.{c}": float(len(t)) for c, t in self._schedule.times.items()}
        }
        out["clocks"][f"{self.name}.events"] = float(self._events)
        return out

    # ------------------------------------------------------------------ binding
    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        self._in_names, self._out_names = list(inputs), list(outputs)
        kinds = {n: self._variables[n].type for n in (*inputs, *outputs)}
        self._in_clock_pos = [(i, self._clock_info[n]) for i, n in enumerate(inputs) if kinds[n] == "Clock"]
        data_in = [(i, n) for i, n in enumerate(inputs) if kinds[n] != "Clock"]
        self._data_in_pos = [i for i, _ in data_in]
        self._in_access = self._typed([n for _, n in data_in])
        self._discrete_in = [
            j for j, (_, n) in enumerate(data_in) if self._variables[n].variability not in ("continuous", None)
        ]
        self._last_discrete: list[Any] | None = None
        self._out_clock_pos = [(i, n) for i, n in enumerate(outputs) if kinds[n] == "Clock"]
        live = [(i, n) for i, n in enumerate(outputs) if kinds[n] != "Clock" and not self._clocked.get(n)]
        self._live_pos = [i for i, _ in live]
        self._live_access = self._typed([n for _, n in live]) if live else None
        by_clock: dict[str, list[tuple[int, str]]] = {}
        for i, n in enumerate(outputs):
            for c in self._clocked.get(n, []) if kinds[n] != "Clock" else []:
                by_clock.setdefault(c, []).append((i, n))
        self._clocked_out = {c: ([i for i, _ in io], self._typed([n for _, n in io])) for c, io in by_clock.items()}
        self._values: list[Any] = [self._variables[n].start or 0 for n in outputs]
        for i, _ in self._out_clock_pos:
            self._values[i] = False
        self._n_in = len(inputs)

    def set_inputs(self, values: Sequence[Any]) -> None:
        for i, clock in self._in_clock_pos:
            if values[i]:
                self._schedule.pending.add(clock.name)
        data = [values[i] for i in self._data_in_pos]
        discrete = [data[j] for j in self._discrete_in]
        changed = self._last_discrete is not None and discrete != self._last_discrete
        self._last_discrete = discrete
        self._point(self._t, data, changed)

    def get_outputs(self) -> Sequence[Any]:
        if self._live_access is not None:
            for i, v in zip(self._live_pos, self._guard("reading the outputs", self._live_access.read)):
                self._values[i] = v
        for i, name in self._out_clock_pos:
            self._values[i] = name in self._ticked
        return list(self._values)

    def _point(self, t: float, data: list[Any], changed: bool) -> None:
        raise NotImplementedError

    # ------------------------------------------------------------------ clocks
    def _start_schedule(self) -> None:
        """Restart the schedule with the intervals the description or the FMU gives (Initialization Mode)."""
        intervals: dict[str, float] = {}
        shifts: dict[str, float] = {}
        first: dict[str, float] = {}
        for c in self._inputs_clocks:
            if not c.time_based:
                continue
            if c.periodic and c.interval is not None:  # constant, or fixed/tunable the importer may set
                intervals[c.name] = c.interval
                continue
            got, qualifier = self._interval(c)
            if c.periodic:
                if qualifier == _NOT_YET_KNOWN or not (got > 0.0 and math.isfinite(got)):
                    raise SimulationError(
                        self.name,
                        self._t,
                        f"input clock {c.name} ({c.kind()}) has no interval: fmi3GetIntervalDecimal gave "
                        f"{got!r} (qualifier {qualifier})",
                    )
                intervals[c.name] = got
                shifts[c.name] = self._shift(c)
            elif qualifier != _NOT_YET_KNOWN:
                first[c.name] = self._checked(c, got)
        self._schedule.start(self._t, intervals, shifts)
        for name, interval in first.items():  # FMI 3.0: t_0 = t_start + T_interval,0
            self._schedule.announce(self._clock_info[name], self._t + interval, interval)

    def _follow_intervals(self, t: float, ticked: set[str], countdowns: bool = True) -> None:
        """Read the intervals the FMU may have changed in the event at ``t`` and schedule from them:
        countdown clocks after every event, changing ones after their own tick, tunable ones without
        ``intervalDecimal`` after every event."""
        for c in self._inputs_clocks:
            kind = c.interval_variability
            if not (
                (kind == "countdown" and countdowns)
                or (kind == "changing" and c.name in ticked)
                or (kind == "tunable" and c.interval is None)
            ):
                continue
            got, qualifier = self._interval(c)
            if kind == "tunable":
                if qualifier == _CHANGED and got != self._schedule.intervals[c.name]:
                    self._schedule.retime(c, self._checked(c, got, positive=True))
            elif qualifier == _CHANGED:
                self._schedule.announce(c, t + self._checked(c, got), got)
            elif qualifier == _UNCHANGED and kind == "changing":  # the same interval again, from this tick
                last = self._schedule.intervals.get(c.name, 0.0)
                self._schedule.announce(c, t + last, last)

    def _checked(self, clock: ClockInfo, interval: float, positive: bool = False) -> float:
        if not (math.isfinite(interval) and (interval > 0.0 if positive else interval >= 0.0)):
            raise SimulationError(
                self.name,
                self._t,
                f"input clock {clock.name} ({clock.kind()}): fmi3GetIntervalDecimal gave the interval {interval!r}",
            )
        return interval

    def _interval(self, clock: ClockInfo) -> tuple[float, int]:
        vr = (fmi3ValueReference * 1)(clock.vr)
        value, qualifier = (fmi3Float64 * 1)(), (fmi3IntervalQualifier * 1)()
        self._guard(f"fmi3GetIntervalDecimal({clock.name})", self._fmu.getIntervalDecimal, vr, value, qualifier)
        return value[0], qualifier[0]

    def _shift(self, clock: ClockInfo) -> float:
        vr = (fmi3ValueReference * 1)(clock.vr)
        value = (fmi3Float64 * 1)()
        self._guard(f"fmi3GetShiftDecimal({clock.name})", self._fmu.getShiftDecimal, vr, value)
        if not (math.isfinite(value[0]) and value[0] >= 0.0):
            raise SimulationError(
                self.name, self._t, f"input clock {clock.name}: fmi3GetShiftDecimal gave the shift {value[0]!r}"
            )
        return value[0]

    def _poll_output_clocks(self, t: float) -> list[str]:
        """The output clocks that tick now (their clocked outputs are read)."""
        if not self._output_clocks:
            return []
        vrs = (fmi3ValueReference * len(self._output_clocks))(*(c.vr for c in self._output_clocks))
        flags = (fmi3Clock * len(self._output_clocks))()
        self._guard(
            "fmi3GetClock of the output clocks", self._fmu.fmi3GetClock, self._fmu.component, vrs, len(vrs), flags
        )
        ticked = [c.name for c, f in zip(self._output_clocks, flags) if f]
        for name in ticked:
            self._ticked.add(name)
            self._schedule.record(self._clock_info[name], t)
            self._read_clocked(name)
        return ticked

    def _read_clocked(self, clock: str) -> None:
        entry = self._clocked_out.get(clock)
        if entry is not None:
            positions, access = entry
            for i, v in zip(positions, self._guard(f"reading the outputs of clock {clock}", access.read)):
                self._values[i] = v

    def _read_all_clocked(self) -> None:
        """Clocked outputs once after initialization (their values before the first tick)."""
        for clock in self._clocked_out:
            try:
                self._read_clocked(clock)
            except SimulationError:
                pass  # an FMU may refuse a clocked variable outside its clock's ticks: it keeps its start


class EventFMU3Slave(ClockedSlave):
    """An FMI 3.0 Co-Simulation FMU with ``hasEventMode``: event mode, early return, clocks."""

    def __init__(self, name: str, path: str | Path, logging: bool = False) -> None:
        super().__init__(name, path, logging)
        cs = self._md.coSimulation
        self._early = bool(cs.canReturnEarlyAfterIntermediateUpdate or cs.mightReturnEarlyFromDoStep)
        self._capability = tick_capability(self.path) if self._inputs_clocks else None
        self._return_at: float | None = None  # the tick the intermediate update callback asks to return at
        self._in_event_mode = False
        self._next_event = math.inf
        self._grid: float | None = None  # the step whose grid the periodic clocks were checked against

    def _check_grid(self, t: float, h: float) -> None:
        """Periodic input clocks whose intervals the FMU gave at run time must meet the grid too, unless
        the FMU can be stopped at their ticks."""
        if self._capability is None:
            clocks = [replace(c, interval=self._schedule.intervals[c.name]) for c in self._inputs_clocks if c.periodic]
            for clock, why in check_grid(clocks, h):
                raise SimulationError(
                    self.name,
                    t,
                    f"input clock {clock.name} ({clock.kind()}) misses communication points: {why}, and the FMU "
                    "can neither return early on request nor take a variable communication step",
                )
        self._grid = h

    def _options(self) -> dict[str, Any]:
        options: dict[str, Any] = {"eventModeUsed": True, "earlyReturnAllowed": self._early}
        if self._capability == "early return":
            options["intermediateUpdate"] = self._intermediate_update
        return options

    def _intermediate_update(
        self,
        env: Any,
        time: float,
        set_requested: bool,
        get_allowed: bool,
        step_finished: bool,
        can_return_early: bool,
        requested: Any,
        return_time: Any,
    ) -> None:
        """Ask the FMU to return at the tick inside the step (nothing else is exchanged in between)."""
        if can_return_early and self._return_at is not None:
            requested[0] = True
            return_time[0] = max(self._return_at, time)

    def next_event_time(self) -> float:
        """The time of the FMU's next time event, as its last event said (inf: none announced)."""
        return self._next_event

    def setup(self, t0: float, values: Any) -> None:
        self._stop = None
        self._grid = None
        self._return_at = None
        self._in_event_mode = False
        self._next_event = math.inf
        self._ticked.clear()
        self._events = 0
        super().setup(t0, values)

    def exit_initialization(self) -> None:
        self._start_schedule()  # FMI 3.0: the FMU's intervals are asked in Initialization Mode
        super().exit_initialization()
        self._in_event_mode = True  # with eventModeUsed the FMU leaves initialization into Event Mode
        self._read_all_clocked()
        self._last_discrete = None

    def _point(self, t: float, data: list[Any], changed: bool) -> None:
        if self._stop is not None:  # the final point after a stop request: no further event
            return
        due = self._schedule.due(t)
        if not (self._in_event_mode or due or changed):
            if data:
                self._guard("setting the inputs", self._in_access.write, data, variable=", ".join(self._in_names))
            return
        if not self._in_event_mode:
            self._guard("fmi3EnterEventMode", self._fmu.enterEventMode)
        if data:
            self._guard("setting the inputs", self._in_access.write, data, variable=", ".join(self._in_names))
        self._iterate(due[0][1] if due else t, due)  # a periodic tick's own time, anchor + j interval
        self._enter_step_mode()

    def _set_clocks(self, due: list[tuple[ClockInfo, float]]) -> None:
        vrs = (fmi3ValueReference * len(due))(*(c.vr for c, _ in due))
        on = (fmi3Clock * len(due))(*([True] * len(due)))
        self._guard("fmi3SetClock", self._fmu.fmi3SetClock, self._fmu.component, vrs, len(due), on)
        for clock, when in due:
            self._schedule.record(clock, when)

    def _iterate(self, t: float, due: list[tuple[ClockInfo, float]]) -> None:
        """Set the ticking clocks, then fmi3UpdateDiscreteStates until the FMU needs no more (a clock
        announced for this same time is set in the same event), polling the output clocks and the
        intervals after each call; the ticked clocks' outputs are read at the end."""
        self._events += 1
        ticked = list(due)
        if due:
            self._set_clocks(due)
        for _ in range(MAX_EVENT_ITERATIONS):
            need, terminate, _, _, defined, next_time = self._guard(
                "fmi3UpdateDiscreteStates", self._fmu.updateDiscreteStates
            )
            self._poll_output_clocks(t)
            self._follow_intervals(t, {c.name for c, _ in due})
            due = []
            if terminate:
                self._stop = StopRequested(self.name, t, "the FMU asked to terminate the simulation in an event")
                raise self._stop
            if not need:
                due = self._schedule.due(t)  # a countdown of interval 0, or a changing clock's 0
                if not due:
                    self._next_event = next_time if defined else math.inf
                    break
                self._set_clocks(due)
                ticked += due
        else:
            raise SimulationError(
                self.name,
                t,
                f"the event did not converge: fmi3UpdateDiscreteStates still asked for another iteration "
                f"(discreteStatesNeedUpdate) after {MAX_EVENT_ITERATIONS} calls",
                log=self.log_tail(),
            )
        for clock, _ in ticked:
            self._read_clocked(clock.name)

    def _enter_step_mode(self) -> None:
        self._guard("fmi3EnterStepMode", self._fmu.enterStepMode)
        self._in_event_mode = False

    def _step(self, now: float, h: float, t: float) -> float:
        """One fmi3DoStep from ``now`` over ``h``: the time reached (before ``now + h``: an early return)."""
        self._t_arg.value = now
        self._h_arg.value = h
        status = self._do_step(*self._step_args)
        if self._terminate.value and status <= 2:
            self._t = t
            raise StopRequested(
                self.name, self._last_time.value, "the FMU asked to terminate the simulation (terminateSimulation)"
            )
        if status > 1:
            self._t = now
            raise self._fail(status, f"fmi3DoStep(t = {now!r}, h = {h!r})")
        early = bool(self._flags[2].value) and self._last_time.value < now + h
        return self._last_time.value if early else now + h

    def do_step(self, t: float, h: float) -> None:
        if self._grid is None or self._grid != h:
            self._check_grid(t, h)
        if self._in_event_mode:  # no set_inputs came at this point (nothing bound): leave Event Mode here
            self._point(t, [], False)
        self._ticked.clear()
        end, now = t + h, t
        for _ in range(MAX_EARLY_RETURNS):
            tick = self._schedule.next_inside(now, end)
            if tick is not None and self._capability is None:
                self._t = now
                raise SimulationError(
                    self.name,
                    now,
                    f"{self._tick_inside(tick, t, end)}, and the FMU can neither return early on request "
                    "(canReturnEarlyAfterIntermediateUpdate) nor take a variable communication step "
                    "(canHandleVariableCommunicationStepSize)",
                )
            if tick is not None and self._capability == "variable step":
                reached = self._step(now, tick - now, t)
            else:
                self._return_at = tick
                try:
                    reached = self._step(now, end - now, t)
                finally:
                    self._return_at = None
            at_tick = tick is not None and abs(reached - tick) <= TICK_TOLERANCE * max(h, 1e-300)
            if tick is not None and not at_tick and reached > tick:
                self._t = now
                raise SimulationError(
                    self.name,
                    now,
                    f"{self._tick_inside(tick, t, end)}: asked to return there, the FMU reached t = {reached!r}",
                )
            if at_tick or self._flags[0].value:  # a tick, or eventHandlingNeeded: an event where it is
                when = tick if at_tick and tick is not None else reached
                self._t = when
                self._guard("fmi3EnterEventMode", self._fmu.enterEventMode)
                self._in_event_mode = True
                self._iterate(when, self._schedule.due(when) if at_tick else [])
                self._enter_step_mode()
                reached = when
            if reached >= end:
                self._t = end
                return
            if not reached > now:
                raise SimulationError(self.name, now, f"fmi3DoStep returned early at t = {reached!r} without advancing")
            now = reached
        raise SimulationError(self.name, t, f"fmi3DoStep returned early {MAX_EARLY_RETURNS} times in one step")

    def _tick_inside(self, tick: float, t: float, end: float) -> str:
        """Which input clock ticks at ``tick``, inside the step from ``t`` to ``end``."""
        clock = next((c for c in self._inputs_clocks if self._schedule.next_time(c) == tick), self._inputs_clocks[0])
        return (
            f"input clock {clock.name} ({clock.kind()}) ticks at t = {tick!r}, inside the communication step "
            f"from {t!r} to {end!r}"
        )


def check_grid(clocks: Sequence[ClockInfo], h: float) -> list[tuple[ClockInfo, str]]:
    """The periodic input clocks whose ticks miss the communication points of step ``h``, with why."""
    out = []
    for c in clocks:
        if c.causality == "input" and c.periodic:
            why = off_grid(c, h)
            if why:
                out.append((c, why))
    return out


class ScheduledSlave(ClockedSlave):
    """An FMI 3.0 FMU that offers only Scheduled Execution: one model partition per input clock.

    Preemption never happens (partitions run one after the other in this thread), so the lock
    callbacks do nothing; ``clockUpdate`` marks that output clocks or countdown intervals are to be read.
    """

    FMPY_CLASS = FMU3ScheduledExecution

    def _check_interface(self) -> None:
        if getattr(self._md, "scheduledExecution", None) is None:
            raise SimulationError(self.name, 0.0, f"{self.path} has no Scheduled Execution interface")

    def _identifier(self) -> str:
        return self._md.scheduledExecution.modelIdentifier

    def _instantiate(self) -> Any:
        fmu = self.FMPY_CLASS(
            guid=self._md.guid,
            unzipDirectory=self._unzipdir,
            modelIdentifier=self._identifier(),
            instanceName=self.name,
        )
        self._updated = False

        def clock_update(env: Any) -> None:
            self._updated = True

        self._se_callbacks = (
            fmi3ClockUpdateCallback(clock_update),
            fmi3LockPreemptionCallback(lambda: None),
            fmi3UnlockPreemptionCallback(lambda: None),
        )
        self._log_callback = fmi3LogMessageCallback(self._callbacks)
        resources = str(Path(self._unzipdir) / "resources") + "/"
        fmu.component = fmu.fmi3InstantiateScheduledExecution(
            self.name.encode(),
            self._md.guid.encode(),
            resources.encode(),
            fmi3Boolean(False),
            fmi3Boolean(self._logging),
            fmi3InstanceEnvironment(),
            self._log_callback,
            *self._se_callbacks,
        )
        if not fmu.component:
            raise SimulationError(self.name, self._t, "fmi3InstantiateScheduledExecution failed", log=self.log_tail())
        return fmu

    def _bind_hot_path(self, fmu: Any) -> None:
        self._component.value = fmu.component  # no doStep, no untyped hot path

    def setup(self, t0: float, values: Any) -> None:
        self._ticked.clear()
        self._events = 0
        super().setup(t0, values)

    def exit_initialization(self) -> None:
        self._start_schedule()
        super().exit_initialization()
        self._read_all_clocked()

    def _point(self, t: float, data: list[Any], changed: bool) -> None:
        if data:
            self._guard("setting the inputs", self._in_access.write, data, variable=", ".join(self._in_names))
        self._activate(self._schedule.due(t))

    def _activate(self, due: list[tuple[ClockInfo, float]]) -> None:
        """Each partition in turn; a countdown clock announced for the same time joins the queue."""
        queue = list(due)
        while queue:
            clock, when = queue.pop(0)
            self._updated = False
            self._t = when
            what = f"fmi3ActivateModelPartition({clock.name}, {when!r})"
            self._guard(what, self._fmu.fmi3ActivateModelPartition, self._fmu.component, clock.vr, when)
            self._events += 1
            self._schedule.record(clock, when)
            self._read_clocked(clock.name)
            if self._updated:
                self._poll_output_clocks(when)
            self._follow_intervals(when, {clock.name}, countdowns=self._updated)
            queue = ordered(queue + self._schedule.due(when))

    def do_step(self, t: float, h: float) -> None:
        self._ticked.clear()
        self._activate(self._schedule.due_before(t + h))
        self._t = t + h


__all__ = ["MAX_EVENT_ITERATIONS", "ClockedSlave", "EventFMU3Slave", "ScheduledSlave", "check_grid"]
