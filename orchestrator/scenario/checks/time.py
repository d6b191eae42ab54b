"""The time axis: start, stop and a step that divides the run into whole steps."""

from __future__ import annotations

from orchestrator.scenario.checks.core import Checker


def check_time(ck: Checker, t0: float | None, stop: float | None, h: float | None) -> int:
    """The number of communication steps, or 0 after recording a problem."""
    if not (isinstance(t0, float) and isinstance(stop, float) and isinstance(h, float)):
        return 0
    if stop <= t0:
        ck.add(("time", "stop"), f"expected a stop time after start = {t0:g}, found {stop:g}")
        return 0
    n = (stop - t0) / h
    if n < 1.0:
        ck.add(("time", "step"), f"expected a step that fits the run (stop - start = {stop - t0:g} s), found {h:g}")
        return 0
    # rounding of (stop - start) / step is a few ulps of n; 1e-9 n is far above that and far below a step
    if abs(n - round(n)) > 1e-9 * n:
        ck.add(("time", "step"), f"(stop - start) / step = {n:.12g} is not a whole number of steps")
        return 0
    return round(n)
