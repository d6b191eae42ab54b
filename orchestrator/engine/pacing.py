"""Real-time pacing: a ``before_tick`` hook that holds tick k until its wall-clock deadline.

Deadlines are absolute (start + k h / speed), so lateness never accumulates; the hook sleeps to a
short margin before the deadline and busy-waits the rest, which holds 1 ms periods to a few
microseconds on a stock kernel. During the loop the garbage collector is frozen (it can pause for
milliseconds); SCHED_FIFO and CPU pinning are requested and the outcome is reported, not assumed.
BLAS is held to one thread: its worker threads were started before the switch to SCHED_FIFO and
stay ordinary, so a real-time caller waiting on them inherits every other process's load (measured
on this 2-core VM with one busy process beside the run: the observer's first matrix exponential
stalled the loop 60 to 190 ms in 2 of 6 runs; 0 of 8 with BLAS held to one). Every tick's lateness is
kept in a preallocated array.
"""

from __future__ import annotations

import gc
import os
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from threadpoolctl import threadpool_limits

from orchestrator.errors import SimulationError
from orchestrator.settings import setting

OVERRUN_POLICIES = ("skip", "strict")


def request_fifo(priority: int) -> tuple[bool, str]:
    """Ask for SCHED_FIFO at ``priority`` for this process.

    Parameters
    ----------
    priority : int
        Real-time priority, 1 (lowest) to 99.

    Returns
    -------
    granted : bool
    note : str
        What happened, for the run's report: granted, or refused and why.
    """
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except (OSError, AttributeError) as exc:
        return False, f"SCHED_FIFO not permitted ({exc}); running with the default scheduler"
    return True, f"SCHED_FIFO priority {priority}"


def restore_scheduler() -> None:
    """Put this process back on SCHED_OTHER (a no-op where that cannot be done)."""
    try:
        os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    except (OSError, AttributeError):
        pass


@dataclass(frozen=True)
class Realtime:
    """Real-time pacing: hold each tick until its wall-clock deadline (on by itself when a slave is hil)."""

    enabled: bool | None = setting(None, "pace to the wall clock (default: on when a slave is of type hil)")
    speed: float = setting(1.0, "real-time factor wanted (1: real time, 2: twice as fast)", gt=0.0)
    busy_wait_us: float = setting(200.0, "busy-wait this long before each deadline instead of sleeping (us)", ge=0.0)
    overrun: str = setting(
        "skip", "skip: count late ticks and go on; strict: stop after max_overruns", choices=OVERRUN_POLICIES
    )
    max_overruns: int = setting(10, "late ticks (by more than a period) allowed with overrun: strict", ge=0)
    fifo: bool = setting(True, "ask for SCHED_FIFO (needs privileges; the report says whether it was granted)")
    cpu: int | None = setting(None, "pin the process to this CPU", ge=0)


class RealTimePacer:
    """Paces a master to the wall clock.

    Parameters
    ----------
    h : float
        Communication step (s).
    n_steps : int
        Ticks of the run (for the lateness buffer).
    settings : Realtime, optional
        Speed, busy-wait, overrun policy, scheduling (see :class:`Realtime`; defaults there).
    **changes
        Fields of :class:`Realtime` to change from ``settings``.
    """

    def __init__(self, h: float, n_steps: int, settings: Realtime | None = None, **changes: Any) -> None:
        s = replace(settings or Realtime(), **changes)
        self.settings = s
        self.h = h
        self.period = h / s.speed
        self.busy = s.busy_wait_us * 1e-6
        self.overrun = s.overrun
        self.max_overruns = s.max_overruns
        self.lateness = np.zeros(n_steps + 1)
        self.overruns = 0
        self.ticks = 0
        self.notes: list[str] = []
        self._fifo, self._cpu = s.fifo, s.cpu
        self._start = self._last = 0.0
        self._blas: threadpool_limits | None = None

    def start(self) -> None:
        """Prepare the process: GC frozen, BLAS on one thread, scheduling and pinning requested."""
        gc.collect()
        gc.freeze()
        gc.disable()
        self._blas = threadpool_limits(limits=1, user_api="blas")
        self.notes.append("BLAS held to 1 thread")
        if self._cpu is not None:
            try:
                os.sched_setaffinity(0, {self._cpu})
                self.notes.append(f"pinned to CPU {self._cpu}")
            except (OSError, AttributeError) as exc:
                self.notes.append(f"CPU pinning refused: {exc}")
        if self._fifo:
            self.notes.append(request_fifo(10)[1])

    def stop(self) -> None:
        """Undo :meth:`start` (the scheduler is put back to SCHED_OTHER)."""
        gc.enable()
        gc.unfreeze()
        if self._blas is not None:
            self._blas.restore_original_limits()
            self._blas = None
        if self._fifo:
            restore_scheduler()

    def __call__(self, k: int, t: float) -> None:
        if k == 0:
            self._start = time.perf_counter()
        deadline = self._start + k * self.period
        now = time.perf_counter()
        if deadline - now > self.busy:
            time.sleep(deadline - now - self.busy)
        while time.perf_counter() < deadline:
            pass
        self._last = time.perf_counter()
        late = self._last - deadline
        if k < len(self.lateness):
            self.lateness[k] = late
        self.ticks = k + 1
        if late > self.period:
            self.overruns += 1
            if self.overrun == "strict" and self.overruns > self.max_overruns:
                raise SimulationError(
                    "realtime", t, f"{self.overruns} deadlines missed by more than a period (limit {self.max_overruns})"
                )

    def report(self) -> dict[str, float | str]:
        """Lateness p50/p99/max (us), overruns and the achieved real-time factor."""
        late = self.lateness[: self.ticks] * 1e6
        wall = self._last - self._start if self.ticks > 1 else 0.0
        out: dict[str, float | str] = {
            "lateness_us_p50": float(np.median(late)) if len(late) else 0.0,
            "lateness_us_p99": float(np.percentile(late, 99)) if len(late) else 0.0,
            "lateness_us_max": float(late.max()) if len(late) else 0.0,
            "overruns": float(self.overruns),
            "realtime_factor": (self.ticks - 1) * self.h / wall if wall > 0 else 0.0,
            "notes": "; ".join(self.notes),
        }
        return out
