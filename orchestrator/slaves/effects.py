"""Non-ideal measurement and actuation as Python slaves, connectable between any two slaves.

- ``Sensor``: y_k = Q(u_{k-d} + n_k): a delay of d whole steps, white Gaussian noise n_k of a given
  standard deviation (seeded, so a run is reproducible), then quantization to a step q
  (``counts``: an encoder of that many counts per revolution, q = 2 pi / counts; or ``quantum``).
  Noise before the quantizer is an ADC's order; with no noise it is an encoder's.
- ``Actuator``: y_k = Q(clip(u_k, y_{k-1} - r h, y_{k-1} + r h)): a rate limit r (units per
  second) and quantization of the applied value (the resolution of a drive).

Each passes one signal (input ``u``, output ``y``); quantization rounds to the nearest multiple of
q. Both declare feedthrough (a delay of 0 steps passes u_k at once).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param, PythonSlave

MAX_DELAY = 100_000
"""Whole steps a Sensor may delay (its buffer holds that many values)."""


def quantize(x: float, q: float) -> float:
    """x rounded to the nearest multiple of q (q = 0: x)."""
    return q * round(x / q) if q > 0.0 else x


def _signal(unit: str) -> tuple[tuple[Variable, ...], tuple[Variable, ...]]:
    return (
        (Variable("u", "input", unit=unit, description="the ideal signal"),),
        (Variable("y", "output", unit=unit, feedthrough=True, description="the signal as measured or applied"),),
    )


class Sensor(PythonSlave):
    """Delay, white noise and quantization of a measured signal."""

    INPUTS, OUTPUTS = _signal("")
    PARAMETERS = {
        "noise_std": Param(0.0, "standard deviation of the white Gaussian noise (units of u)", ge=0.0),
        "counts": Param(0, "encoder counts per revolution (quantum 2 pi / counts); 0: see quantum", "int", ge=0),
        "quantum": Param(0.0, "quantization step (units of u), if counts is 0; 0: none", ge=0.0),
        "delay_steps": Param(0, "delay in whole communication steps", "int", ge=0, le=MAX_DELAY),
        "seed": Param(0, "seed of the noise generator", "int", ge=0, le=2**63 - 1),
    }

    @classmethod
    def check_parameters(cls, params: Mapping[str, Any]) -> list[tuple[str, str]]:
        problems = super().check_parameters(params)
        if not problems and params["counts"] and params["quantum"]:
            problems.append(("quantum", "give counts or quantum, not both"))
        return problems

    def configure(self, params: Mapping[str, Any]) -> None:
        counts = params["counts"]
        self._q = 2.0 * math.pi / counts if counts else params["quantum"]
        self._std = params["noise_std"]
        self._delay = params["delay_steps"]

    def initialize(self, t0: float) -> None:
        self._rng = np.random.default_rng(self.params["seed"])
        self._noise = self._draw()
        self._past: deque[float] = deque(maxlen=self._delay)  # u_{k-d} .. u_{k-1}

    def _draw(self) -> float:
        return float(self._rng.normal(0.0, self._std)) if self._std > 0.0 else 0.0

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        # u_{k-d}; before d steps have passed, u_0 stands for the values before it
        value = self._past[0] if self._delay and self._past else u[0]
        return (quantize(value + self._noise, self._q),)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        if self._delay:
            if not self._past:
                self._past.extend([u[0]] * (self._delay - 1))
            self._past.append(u[0])
        self._noise = self._draw()


class Actuator(PythonSlave):
    """Rate limit and quantization of an applied signal."""

    INPUTS, OUTPUTS = _signal("")
    PARAMETERS = {
        "rate_limit": Param(0.0, "largest change per second (units of u per s); 0: none", ge=0.0),
        "quantum": Param(0.0, "resolution of the applied value (units of u); 0: none", ge=0.0),
    }

    def configure(self, params: Mapping[str, Any]) -> None:
        self._rate, self._q = params["rate_limit"], params["quantum"]

    def initialize(self, t0: float) -> None:
        self._last: float | None = None  # the first value passes unlimited
        self._h = 0.0

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        return (self._apply(u[0]),)

    def _apply(self, x: float) -> float:
        last = self._last
        if self._rate > 0.0 and last is not None:
            step = self._rate * self._h
            x = min(max(x, last - step), last + step)
        return quantize(x, self._q)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        self._h = h
        self._last = self._apply(u[0])
