"""FMI 3.0 clocks: what a model description declares of them, and when an input clock ticks.

FMPy reads a Clock variable's causality and ``intervalVariability`` but not its interval, shift or
priority; those come from the XML here. When each kind ticks (FMI 3.0, 2.2.9):

- ``constant``: ``intervalDecimal`` (and ``shiftDecimal``) of the description;
- ``fixed``, ``tunable``: ``intervalDecimal`` when the description gives it, else the FMU's
  ``fmi3GetIntervalDecimal`` (and ``fmi3GetShiftDecimal``) in Initialization Mode; a tunable clock's
  interval is asked again after every event, and a changed one applies from the last tick on;
- ``changing``: the first tick ``fmi3GetIntervalDecimal`` after the start (Initialization Mode), each
  next one the interval the FMU gives in the event where the clock ticked, after that tick;
- ``countdown``: the FMU announces each tick in an event (qualifier ``fmi3IntervalChanged``): the
  tick is the event's time plus the interval;
- ``triggered``: ticks when its source says so (a clock connection, a scenario signal, a ``tick`` event).

Tick ``j`` of a periodic clock is at ``anchor + j interval`` computed from the integer j, never
accumulated (the anchor is ``t0 + shift``, or the last tick before a tunable interval changed).
"""

from __future__ import annotations

import math
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lxml import etree

from orchestrator.errors import FMUDescriptionError

INTERVAL_KINDS = ("constant", "fixed", "tunable", "changing", "countdown", "triggered")
PERIODIC = ("constant", "fixed", "tunable")
ANNOUNCED = ("changing", "countdown")  # the FMU gives each next tick's interval
TICK_TOLERANCE = 1e-9  # of the interval: a communication point this close to a tick is the tick's point


@dataclass(frozen=True)
class ClockInfo:
    """One Clock variable of a model description."""

    name: str
    vr: int
    causality: str  # input or output
    interval_variability: str
    interval: float | None = None  # intervalDecimal (s)
    shift: float = 0.0  # shiftDecimal (s)
    priority: int | None = None
    description: str = ""

    @property
    def periodic(self) -> bool:
        """Ticks at ``anchor + j interval`` (constant, fixed, tunable)."""
        return self.interval_variability in PERIODIC

    @property
    def time_based(self) -> bool:
        """Ticks by itself, at times the description or the FMU gives (every kind but triggered)."""
        return self.interval_variability != "triggered"

    def kind(self) -> str:
        """``constant 0.03 s``, ``triggered``, ... for listings and messages."""
        if self.interval is not None and self.interval_variability != "triggered":
            shift = f", shift {self.shift:g} s" if self.shift else ""
            return f"{self.interval_variability} {self.interval:g} s{shift}"
        return self.interval_variability


def _description(path: Path) -> Any:
    try:
        with zipfile.ZipFile(path) as zf:
            return etree.fromstring(zf.read("modelDescription.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, etree.XMLSyntaxError) as exc:
        raise FMUDescriptionError(f"{path} is not a readable FMU: {exc}") from None


def tick_capability(path: str | Path) -> str | None:
    """How a Co-Simulation FMU can be stopped at an input clock's tick inside a communication step.

    ``"early return"``: it declares ``canReturnEarlyAfterIntermediateUpdate`` (with
    ``providesIntermediateUpdate``), so the slave asks it to return at the tick from the intermediate
    update callback; ``"variable step"``: it declares ``canHandleVariableCommunicationStepSize``, so
    the slave ends its ``fmi3DoStep`` at the tick; None: neither, its ticks must meet the grid.
    """
    cs = _description(Path(path)).find("CoSimulation")
    if cs is None:
        return None
    if cs.get("canReturnEarlyAfterIntermediateUpdate") == "true" and cs.get("providesIntermediateUpdate") == "true":
        return "early return"
    if cs.get("canHandleVariableCommunicationStepSize") == "true":
        return "variable step"
    return None


def read_clocks(path: str | Path) -> dict[str, ClockInfo]:
    """The Clock variables of an FMU file by name (empty for FMI 2.0 or an FMU without clocks).

    Raises
    ------
    FMUDescriptionError
        A Clock with an interval variability FMI 3.0 does not define, or a constant clock without
        intervalDecimal.
    """
    path = Path(path)
    root = _description(path)
    out: dict[str, ClockInfo] = {}
    variables = root.find("ModelVariables")
    for el in variables.iter("Clock") if variables is not None else ():
        name = el.get("name", "")
        kind = el.get("intervalVariability", "")
        if kind not in INTERVAL_KINDS:
            raise FMUDescriptionError(
                f"{path}: clock {name}: intervalVariability {kind!r} is not one of {', '.join(INTERVAL_KINDS)}"
            )
        interval = _decimal(path, name, el, "intervalDecimal")
        if kind == "constant" and interval is None:
            raise FMUDescriptionError(f"{path}: clock {name} is constant but has no intervalDecimal")
        out[name] = ClockInfo(
            name=name,
            vr=int(el.get("valueReference", "0")),
            causality=el.get("causality", "local"),
            interval_variability=kind,
            interval=interval,
            shift=_decimal(path, name, el, "shiftDecimal") or 0.0,
            priority=int(priority) if (priority := el.get("priority")) else None,
            description=el.get("description", ""),
        )
    return out


def _decimal(path: Path, name: str, el: Any, attribute: str) -> float | None:
    text = el.get(attribute)
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value >= 0.0) or (attribute == "intervalDecimal" and value == 0.0):
        raise FMUDescriptionError(f"{path}: clock {name}: {attribute} = {text!r} is not a valid time")
    return value


def off_grid(clock: ClockInfo, h: float) -> str | None:
    """Why a periodic clock's ticks do not all fall on communication points of step ``h`` (None: they do)."""
    if clock.interval is None:
        return None
    for what, value in (("interval", clock.interval), ("shift", clock.shift)):
        n = value / h
        if abs(n - round(n)) > TICK_TOLERANCE * max(n, 1.0):
            return f"its {what} {value:g} s is not a whole number of communication steps of {h:g} s"
    return None


@dataclass
class Schedule:
    """When a slave's input clocks tick: periodic ones by their interval, changing and countdown ones
    when announced, triggered ones when asked; every tick's time is kept (``times``)."""

    clocks: list[ClockInfo]
    t0: float = 0.0
    anchor: dict[str, float] = field(default_factory=dict)  # periodic: the time of tick 0 of its interval
    next_index: dict[str, int] = field(default_factory=dict)
    intervals: dict[str, float] = field(default_factory=dict)
    announced: dict[str, float] = field(default_factory=dict)  # changing, countdown: the next tick's time
    pending: set[str] = field(default_factory=set)  # triggered ticks asked for the current point
    times: dict[str, list[float]] = field(default_factory=dict)

    def start(self, t0: float, intervals: dict[str, float], shifts: dict[str, float] | None = None) -> None:
        """Restart at ``t0`` with the periodic clocks' intervals (and shifts, when not the description's)."""
        self.t0 = t0
        self.intervals = dict(intervals)
        shifts = shifts or {}
        self.anchor = {c.name: t0 + shifts.get(c.name, c.shift) for c in self.clocks if c.name in self.intervals}
        self.next_index = {name: 0 for name in self.anchor}
        self.announced.clear()
        self.pending.clear()
        self.times = {c.name: [] for c in self.clocks}

    def tick_time(self, clock: ClockInfo, j: int) -> float:
        """anchor + j interval."""
        return self.anchor[clock.name] + j * self.intervals[clock.name]

    def next_time(self, clock: ClockInfo) -> float:
        """The next tick of a periodic or announced clock (inf: none)."""
        if clock.name in self.next_index:
            return self.tick_time(clock, self.next_index[clock.name])
        return self.announced.get(clock.name, math.inf)

    def tolerance(self, clock: ClockInfo) -> float:
        """How close to a tick a time is the tick's time."""
        return TICK_TOLERANCE * self.intervals.get(clock.name, 1.0)

    def announce(self, clock: ClockInfo, when: float, interval: float) -> None:
        """An announced clock's next tick is at ``when``, ``interval`` after the event that announced it."""
        self.announced[clock.name] = when
        if interval > 0.0:  # the tolerance of its ticks (an interval of 0 ticks in the same event)
            self.intervals[clock.name] = interval

    def retime(self, clock: ClockInfo, interval: float) -> None:
        """A tunable clock's new interval: the next tick is the last one plus it."""
        ticks = self.times.get(clock.name)
        if ticks:
            self.anchor[clock.name], self.next_index[clock.name] = ticks[-1], 1
        self.intervals[clock.name] = interval

    def due(self, t: float) -> list[tuple[ClockInfo, float]]:
        """The clocks that tick at ``t`` (a tick within the tolerance), in priority order, each with its
        tick time; consumes them (a periodic clock moves on to its next tick)."""
        out = []
        for c in self.clocks:
            when = self.next_time(c)
            if c.name in self.pending:
                out.append((c, t))
            elif abs(when - t) <= self.tolerance(c):
                out.append((c, when))
            else:
                continue
            self.consume(c)
        return ordered(out)

    def next_inside(self, start: float, end: float) -> float | None:
        """The first tick of a time-based clock after ``start`` and before ``end`` (not at either)."""
        inside = [
            when
            for c in self.clocks
            if start + self.tolerance(c) < (when := self.next_time(c)) < end - self.tolerance(c)
        ]
        return min(inside) if inside else None

    def due_before(self, end: float) -> list[tuple[ClockInfo, float]]:
        """The ticks of time-based clocks before ``end`` (not at it), consumed, in time order."""
        out = []
        for c in self.clocks:
            while (when := self.next_time(c)) < end - self.tolerance(c):
                out.append((c, when))
                self.consume(c)
        return ordered(out)

    def consume(self, clock: ClockInfo) -> None:
        """The clock's current tick is taken."""
        self.pending.discard(clock.name)
        if clock.name in self.next_index:
            self.next_index[clock.name] += 1
        self.announced.pop(clock.name, None)

    def record(self, clock: ClockInfo, t: float) -> None:
        """Keep a tick's time."""
        self.times.setdefault(clock.name, []).append(t)


def ordered(ticks: list[tuple[ClockInfo, float]]) -> list[tuple[ClockInfo, float]]:
    """By time, then priority (FMI 3.0: a smaller number first)."""
    return sorted(ticks, key=lambda item: (item[1], item[0].priority if item[0].priority is not None else 0))
