"""Non-ideal measurement and actuation as Python slaves, connectable between any two slaves.

- ``Sensor``: y_k = Q(u_{k-d} + n_k): a delay of d whole steps, white Gaussian noise n_k of a given
  standard deviation (seeded, so a run is reproducible), then quantization to a step q
  (``counts``: an encoder of that many counts per revolution, q = 2 pi / counts; or ``quantum``).
  Noise before the quantizer is an ADC's order; with no noise it is an encoder's.
- ``OffsetSensor``: a signal measured as a base plus an offset by two instruments, as a rig
  measures a quantity an encoder cannot reach: y_base = Q_b(base_{k-d}) (an encoder, no noise),
  offset = Q_o(u_{k-d} - base_{k-d} + n_k + bias) (an analog gauge: white noise, the resolution
  of its converter and a residual bias), y = y_base + offset. Only the base is quantized by
  counts; the offset's error does not grow with the base.
- ``Actuator``: y_k = Q(clip(u_k, y_{k-1} - r h, y_{k-1} + r h)): a rate limit r (units per
  second) and quantization of the applied value (the resolution of a drive).

Sensor and Actuator pass one signal (input ``u``, output ``y``); quantization rounds to the
nearest multiple of q. All declare feedthrough (a delay of 0 steps passes u_k at once).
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


def _quantum(params: Mapping[str, Any], counts: str, quantum: str) -> float:
    """The step of a quantizer given as counts per revolution or as a quantum (0: none)."""
    return 2.0 * math.pi / params[counts] if params[counts] else params[quantum]


class _Delay:
    """u_{k-d} of a stream of values (before d steps have passed, u_0 stands for the values before it)."""

    def __init__(self, steps: int) -> None:
        self._steps = steps
        self._past: deque[float] = deque(maxlen=steps)  # u_{k-d} .. u_{k-1}

    def value(self, u: float) -> float:
        return self._past[0] if self._steps and self._past else u

    def push(self, u: float) -> None:
        if self._steps:
            if not self._past:
                self._past.extend([u] * (self._steps - 1))
            self._past.append(u)


def _signal(unit: str) -> tuple[tuple[Variable, ...], tuple[Variable, ...]]:
    return (
        (Variable("u", "input", unit=unit, description="the ideal signal"),),
        (Variable("y", "output", unit=unit, feedthrough=True, description="the signal as measured or applied"),),
    )


def _counts_or_quantum(problems: list[tuple[str, str]], params: Mapping[str, Any]) -> list[tuple[str, str]]:
    """A sensor's quantization is given by encoder counts or by a quantum, not both."""
    if not problems and params["counts"] and params["quantum"]:
        problems.append(("quantum", "give counts or quantum, not both"))
    return problems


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
        return _counts_or_quantum(super().check_parameters(params), params)

    def configure(self, params: Mapping[str, Any]) -> None:
        self._q = _quantum(params, "counts", "quantum")
        self._std = params["noise_std"]
        self._delay = params["delay_steps"]

    def initialize(self, t0: float) -> None:
        self._rng = np.random.default_rng(self.params["seed"])
        self._noise = self._draw()
        self._past = _Delay(self._delay)

    def _draw(self) -> float:
        return float(self._rng.normal(0.0, self._std)) if self._std > 0.0 else 0.0

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        return (quantize(self._past.value(u[0]) + self._noise, self._q),)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        self._past.push(u[0])
        self._noise = self._draw()


class OffsetSensor(PythonSlave):
    """A signal measured as a quantized base plus a noisy, separately measured offset."""

    INPUTS = (
        Variable("u", "input", description="the ideal signal"),
        Variable("base", "input", description="the ideal base the encoder reads (u - base is the offset)"),
    )
    OUTPUTS = (
        Variable("y", "output", feedthrough=True, description="the signal as measured: y_base + offset"),
        Variable("y_base", "output", feedthrough=True, description="the base as the encoder reads it"),
        Variable("offset", "output", feedthrough=True, description="the offset as the gauge reads it"),
    )
    PARAMETERS = {
        "counts": Param(
            0, "encoder counts per revolution of the base (quantum 2 pi / counts); 0: see quantum", "int", ge=0
        ),
        "quantum": Param(0.0, "quantization step of the base, if counts is 0; 0: none", ge=0.0),
        "noise_std": Param(0.0, "standard deviation of the gauge's white Gaussian noise (units of u)", ge=0.0),
        "offset_quantum": Param(0.0, "resolution of the gauge's converter (units of u); 0: none", ge=0.0),
        "offset_bias": Param(0.0, "bias left in the offset after its removal at start (units of u)"),
        "delay_steps": Param(0, "delay of both readings in whole communication steps", "int", ge=0, le=MAX_DELAY),
        "seed": Param(0, "seed of the noise generator", "int", ge=0, le=2**63 - 1),
    }

    @classmethod
    def check_parameters(cls, params: Mapping[str, Any]) -> list[tuple[str, str]]:
        return _counts_or_quantum(super().check_parameters(params), params)

    def configure(self, params: Mapping[str, Any]) -> None:
        self._q = _quantum(params, "counts", "quantum")
        self._q_offset, self._bias = params["offset_quantum"], params["offset_bias"]
        self._std = params["noise_std"]

    def initialize(self, t0: float) -> None:
        self._rng = np.random.default_rng(self.params["seed"])
        self._noise = self._draw()
        self._signal_past, self._base_past = _Delay(self.params["delay_steps"]), _Delay(self.params["delay_steps"])

    def _draw(self) -> float:
        return float(self._rng.normal(0.0, self._std)) if self._std > 0.0 else 0.0

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        signal, base = self._signal_past.value(u[0]), self._base_past.value(u[1])
        read = quantize(base, self._q)
        offset = quantize(signal - base + self._noise + self._bias, self._q_offset)
        return (read + offset, read, offset)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        self._signal_past.push(u[0])
        self._base_past.push(u[1])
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
