"""A terminal progress bar, shown only on a terminal and only once a run has taken a second."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressBar:
    """An ``after_tick`` observer; costs one bit test on most ticks.

    Parameters
    ----------
    total : int
        Number of ticks.
    label : str
        Shown before the bar.
    stream : TextIO
        Where to draw (standard error by default); nothing is drawn unless it is a terminal.
    """

    def __init__(self, total: int, label: str = "", stream: TextIO | None = None) -> None:
        self.total = max(total, 1)
        self.label = label
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty()
        self.start = time.perf_counter()
        self.drawn = False

    def __call__(self, k: int, t: float, values: list) -> None:
        if k & 511 or not self.enabled:
            return
        elapsed = time.perf_counter() - self.start
        if elapsed < 1.0:
            return
        frac = k / self.total
        eta = elapsed / frac - elapsed if frac > 0 else 0.0
        bar = "#" * int(30 * frac)
        self.stream.write(f"\r{self.label} [{bar:<30}] {100 * frac:5.1f}%  t = {t:8.3f} s  ETA {eta:5.1f} s")
        self.stream.flush()
        self.drawn = True

    def close(self) -> None:
        """End the bar's line if one was drawn."""
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()
