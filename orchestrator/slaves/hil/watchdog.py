"""When the hardware bridge gives up on a silent rig: shared by every protocol of the bridge."""

from __future__ import annotations


class Liveness:
    """Counts steps without a fresh measurement and the silence since the last one.

    ``misses`` consecutive steps without one (counted once measurements flow) or ``timeout`` seconds
    without any (counted from the first step) trip the bridge.
    """

    def __init__(self, misses: int, timeout: float) -> None:
        self.misses_limit = misses
        self.timeout = timeout
        self.misses = 0
        self.max_missed = 0
        self.last_rx: float | None = None  # the silence timer starts with the first step

    def received(self, now: float) -> None:
        """A fresh measurement arrived at ``now``."""
        self.last_rx = now

    def step(self, fresh: bool, have_rx: bool, now: float) -> str | None:
        """One step's verdict: why the bridge trips, or None."""
        self.misses = 0 if (fresh or not have_rx) else self.misses + 1
        self.max_missed = max(self.max_missed, self.misses)
        if self.last_rx is None:
            self.last_rx = now
        silent = now - self.last_rx
        if self.misses >= self.misses_limit:
            return f"{self.misses} consecutive steps without a measurement (limit {self.misses_limit})"
        if silent > self.timeout:
            return f"no measurement for {silent * 1e3:.1f} ms (limit {self.timeout * 1e3:g} ms)"
        return None
