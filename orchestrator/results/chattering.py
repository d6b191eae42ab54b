"""Chattering of a sampled signal over a window (definitions: docs/chattering.md).

- ``tv_rate``: total variation sum |y_{k+1} - y_k| per second of the window;
- ``hp_rms``, ``amplitude``: RMS and half the peak-to-peak of the part above ``highpass`` Hz (a
  fourth-order Butterworth high-pass run forwards and backwards, so without phase lag; the first
  and last two periods of the cut-off are left out, where the filter has its edge transient);
- ``dominant_hz``, ``dominant_amplitude``: the largest line of the window's spectrum at or above
  ``highpass`` Hz (Hann window, amplitude corrected for the window's coherent gain, so a sine of
  amplitude A on a line reads A);
- ``cycle_samples``: the period, in samples, of a discrete-time limit cycle at the end of the
  window: the smallest p >= 2 with which the high-passed part repeats, |x_k - x_{k-p}| <=
  ``cycle_tolerance`` x its peak-to-peak over the last samples (NaN when there is none, or at
  rest); the high-pass keeps a slow drift from passing for a cycle;
- ``ptp``, ``rms``: peak-to-peak and RMS of y minus its target (when one is given) over the window,
  the steady state a band time cannot see;
- ``cycle_hz``, ``cycle_amplitude``: a sustained limit cycle of any period: the frequency of the
  high-passed part (from its upward zero crossings) when that part does not decay over the window (half its
  peak-to-peak over the last quarter of the window is at least ``SUSTAINED`` of that over the first
  quarter, and the line carries at least half the part's RMS times sqrt 2, so it is one oscillation,
  not noise); NaN when there is none. ``cycle_amplitude`` is half the peak-to-peak of the high-passed
  part over the last quarter. A cycle below ``ROUNDING`` times the largest |y| is not reported.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

import numpy as np

KEYS = (
    "window_start",
    "tv_rate",
    "hp_rms",
    "amplitude",
    "dominant_hz",
    "dominant_amplitude",
    "cycle_samples",
    "ptp",
    "rms",
    "cycle_hz",
    "cycle_amplitude",
)
"""What each chattering entry of metrics.json holds (and its sweep.csv columns)."""

MIN_SAMPLES = 16
"""A window shorter than this gives NaN: too few samples for a spectrum or a cycle."""

EDGE_PERIODS = 2.0
"""Periods of the cut-off left out at each end of the high-passed window (the filter's edge transient)."""

CYCLE_TAIL = 1024
"""Samples at the end of the window searched for a limit cycle (periods up to a quarter of it)."""


ROUNDING = 1e-9
"""A cycle below this fraction of the signal's largest value is rounding, not a cycle (1e-9 of 100 rad is 1e-7)."""

SUSTAINED = 0.7
"""A cycle whose last-quarter amplitude is below this fraction of its first-quarter one is a decay."""


def sustained_cycle(x: np.ndarray, dt: float, cutoff: float, floor: float = 0.0) -> tuple[float, float]:
    """Frequency (Hz) and amplitude of a sustained oscillation of the high-passed ``x``; NaNs if none
    or if its amplitude is not above ``floor`` (the signal's rounding)."""
    quarter = len(x) // 4
    if quarter < MIN_SAMPLES:
        return math.nan, math.nan
    first, last = 0.5 * float(np.ptp(x[:quarter])), 0.5 * float(np.ptp(x[-quarter:]))
    _, line = dominant_line(x, dt, cutoff)
    rms = float(np.sqrt(np.mean(x**2)))
    if not (last > floor and last >= SUSTAINED * first and line >= 0.5 * math.sqrt(2.0) * rms):
        return math.nan, math.nan
    # the period from the upward zero crossings (interpolated), finer than the spectrum's 1 / window
    k = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    if len(k) < 3:
        return math.nan, math.nan
    crossings = (k + x[k] / (x[k] - x[k + 1])) * dt
    return float((len(k) - 1) / (crossings[-1] - crossings[0])), last


def _nan(start: float) -> dict[str, float]:
    return {k: (start if k == "window_start" else math.nan) for k in KEYS}


def highpass(y: np.ndarray, dt: float, cutoff: float) -> np.ndarray:
    """The part of ``y`` above ``cutoff`` Hz (zero-phase fourth-order Butterworth, mean removed).

    Raises
    ------
    ValueError
        If ``cutoff`` is not below the Nyquist frequency 1 / (2 dt).
    """
    nyquist = 0.5 / dt
    if not 0.0 < cutoff < nyquist:
        raise ValueError(f"high-pass cut-off {cutoff:g} Hz: expected 0 < cut-off < {nyquist:g} Hz (Nyquist)")
    from scipy.signal import butter, sosfiltfilt  # here: SciPy's start-up only for a high-pass

    sos = butter(4, cutoff, btype="highpass", fs=1.0 / dt, output="sos")
    x = y - np.mean(y)
    return sosfiltfilt(sos, x, padtype="even", padlen=min(len(x) - 1, math.ceil(4.0 / (cutoff * dt))))


@lru_cache(maxsize=8)
def _hann(n: int) -> np.ndarray:
    """The Hann window of n samples (the same windows over and over in a sweep), read-only."""
    w = np.hanning(n)
    w.flags.writeable = False
    return w


def dominant_line(x: np.ndarray, dt: float, cutoff: float = 0.0) -> tuple[float, float]:
    """Frequency (Hz) and amplitude of the largest line of ``x``'s Hann-windowed spectrum at or
    above ``cutoff`` (never the DC line)."""
    w = _hann(len(x))
    spectrum = np.abs(np.fft.rfft((x - np.mean(x)) * w))
    spectrum[: max(1, math.ceil(cutoff * len(x) * dt))] = 0.0
    k = int(np.argmax(spectrum))
    if spectrum[k] == 0.0:
        return math.nan, 0.0
    one_sided = 1.0 if 2 * k == len(x) else 2.0  # the Nyquist line has no mirror image to fold in
    return k / (len(x) * dt), float(one_sided * spectrum[k] / np.sum(w))


def cycle_period(y: np.ndarray, tolerance: float) -> float:
    """Smallest period p >= 2 (samples) with which the tail of ``y`` repeats within ``tolerance`` of
    its peak-to-peak; NaN when the tail is at rest or repeats with none."""
    tail = y[-CYCLE_TAIL:]
    span = float(np.ptp(tail))
    if not span > 1e-12 * max(1.0, float(np.max(np.abs(tail)))):
        return math.nan
    for p in range(2, len(tail) // 4 + 1):
        if float(np.max(np.abs(tail[p:] - tail[:-p]))) <= tolerance * span:
            return float(p)
    return math.nan


def chattering_metrics(
    t: np.ndarray,
    y: np.ndarray,
    start: float,
    cutoff: float,
    target: float | np.ndarray = 0.0,
    cycle_tolerance: float = 0.05,
) -> dict[str, Any]:
    """Chattering of ``y`` from ``start`` to the end (see the module's docstring).

    Parameters
    ----------
    t, y : ndarray
        Time (uniformly sampled) and signal.
    start : float
        Window start (s).
    cutoff : float
        High-pass cut-off (Hz), below the Nyquist frequency of the sampling.
    target : float or ndarray
        Subtracted before ``ptp`` (a set-point, for an error's peak-to-peak).
    cycle_tolerance : float
        Tolerance of the limit-cycle search, a fraction of the peak-to-peak.

    Returns
    -------
    dict
        KEYS; NaN where the window holds fewer than MIN_SAMPLES samples.
    """
    inside = t >= start - 1e-12
    if np.count_nonzero(inside) < MIN_SAMPLES or not math.isfinite(start):
        return _nan(start)
    tw, yw = t[inside], y[inside]
    dt = float(np.median(np.diff(tw)))
    duration = float(tw[-1] - tw[0])
    error = yw - (target[inside] if isinstance(target, np.ndarray) else target)
    edge = math.ceil(EDGE_PERIODS / (cutoff * dt))
    hp = highpass(yw, dt, cutoff)[edge : len(yw) - edge]
    freq, amp = dominant_line(yw, dt, cutoff)
    floor = ROUNDING * float(np.max(np.abs(yw)))
    cycle_hz, cycle_amplitude = sustained_cycle(hp, dt, cutoff, floor) if len(hp) >= MIN_SAMPLES else (math.nan,) * 2
    return {
        "window_start": float(tw[0]),
        "tv_rate": float(np.sum(np.abs(np.diff(yw)))) / duration,
        "hp_rms": float(np.sqrt(np.mean(hp**2))) if len(hp) >= MIN_SAMPLES else math.nan,
        "amplitude": 0.5 * float(np.ptp(hp)) if len(hp) >= MIN_SAMPLES else math.nan,
        "dominant_hz": freq,
        "dominant_amplitude": amp,
        "cycle_samples": cycle_period(hp, cycle_tolerance) if len(hp) >= MIN_SAMPLES else math.nan,
        "ptp": float(np.ptp(error)),
        "rms": float(np.sqrt(np.mean(error**2))),
        "cycle_hz": cycle_hz,
        "cycle_amplitude": cycle_amplitude,
    }
