"""The time axis: start, stop and a step that divides the run into whole steps."""

from __future__ import annotations

from orchestrator.scenario.checks.core import Checker


def check_time(ck: Checker, t0: float | None, stop: float | None, h: float | None) -> int:
    """The number of communication steps, or 0 after recording a problem."""
    if not all(isinstance(x, float) for x in (t0, stop, h)):
        return 0
    if stop <= t0:
        ck.add(("time", "stop"), f"expected a stop time after start = {t0:g}, found {stop:g}")
        return 0
    n = (stop - t0) / h
    if abs(n - round(n)) > 1e-6 * max(1.0, n):
        ck.add(("time", "step"), f"(stop - start) / step = {n:.6g} is not a whole number of steps")
        return 0
    return round(n)
