"""Performance metrics computed from recorded signals (definitions: docs/metrics.md).

- settling time: first t after which |y - target| <= band * |target - y(0)| for the rest of the run
  (MATLAB ``stepinfo`` convention); ``abs_band_time`` is the same with an absolute band in the
  signal's unit, which is what fixed-time claims are about;
- overshoot / undershoot in percent of the step;
- ISE, IAE, ITSE, ITAE of e = y - target over the run (trapezoidal rule);
- steady state: RMS of e over the last ``steady_window`` seconds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from orchestrator.settings import setting


def _trapz(y: np.ndarray, t: np.ndarray, dt: np.ndarray | None = None) -> float:
    """The trapezoidal integral of ``y`` over ``t`` (``dt``: ``np.diff(t)``, when the caller has it)."""
    if len(t) < 2:
        return 0.0
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * (np.diff(t) if dt is None else dt)))


def first_time_inside(t: np.ndarray, inside: np.ndarray) -> float:
    """First time from which ``inside`` holds to the end; NaN if it does not hold at the end."""
    if len(inside) == 0 or not inside[-1]:
        return math.nan
    outside = np.flatnonzero(~inside)
    return float(t[0]) if len(outside) == 0 else float(t[outside[-1] + 1])


@dataclass(frozen=True)
class StepSettings:
    """How step responses are judged (every metrics group of a scenario uses the same)."""

    band: float = setting(0.02, "settling band, a fraction of the step", gt=0.0, lt=1.0)
    abs_band: float = setting(1e-2, "absolute band for abs_band_time, in the signal's unit", gt=0.0)
    steady_window: float = setting(1.0, "steady state: RMS error over this final window (s)", gt=0.0)


def step_metrics(
    t: np.ndarray, y: np.ndarray, target: float | np.ndarray, settings: StepSettings | None = None
) -> dict[str, float]:
    """Step-response metrics of ``y`` against ``target``.

    Parameters
    ----------
    t, y : ndarray
        Time and signal.
    target : float or ndarray
        Set-point (a constant or a signal of the same length; its final value defines the band).
    settings : StepSettings, optional
        Relative settling band, absolute band, steady-state window (defaults there).

    Returns
    -------
    dict
        settling_time, abs_band_time, overshoot_pct, undershoot_pct, steady_state_rms, ise, iae,
        itse, itae, final_error. Times are NaN where the signal never settles.
    """
    s = settings or StepSettings()
    band, abs_band, steady_window = s.band, s.abs_band, s.steady_window
    ref = np.broadcast_to(np.asarray(target, dtype=float), y.shape)
    final = float(ref[-1])
    e = y - ref
    step = final - float(y[0])
    scale = abs(step) if step != 0.0 else 1.0
    direction = 1.0 if step >= 0.0 else -1.0
    over = direction * (y - final)
    under = direction * (float(y[0]) - y)
    last = t >= t[-1] - steady_window
    # each array once: the integrals of a 600 000-sample run cost more than stepping it natively
    dt, e2, ae = np.diff(t), e**2, np.abs(e)
    return {
        "settling_time": first_time_inside(t, np.abs(y - final) <= band * scale),
        "abs_band_time": first_time_inside(t, ae <= abs_band),
        "overshoot_pct": max(0.0, float(np.max(over)) / scale * 100.0),
        "undershoot_pct": max(0.0, float(np.max(under)) / scale * 100.0),
        "steady_state_rms": float(np.sqrt(np.mean(e[last] ** 2))),
        "ise": _trapz(e2, t, dt),
        "iae": _trapz(ae, t, dt),
        "itse": _trapz(t * e2, t, dt),
        "itae": _trapz(t * ae, t, dt),
        "final_error": float(e[-1]),
    }


def control_metrics(t: np.ndarray, u: np.ndarray, limit: float | None = None) -> dict[str, float]:
    """Peak, energy (integral of u^2), total variation (sum |u_k+1 - u_k|, the chattering measure)
    and the fraction of samples at the actuator limit."""
    saturated = float(np.mean(np.abs(u) >= limit * (1.0 - 1e-9))) if limit else 0.0
    with np.errstate(over="ignore", invalid="ignore"):  # a diverged run gives inf, which is the answer
        energy = _trapz(u**2, t)
    return {
        "peak_abs": float(np.max(np.abs(u))),
        "energy": energy,
        "total_variation": float(np.sum(np.abs(np.diff(u)))),
        "saturated_fraction": saturated,
    }


def observer_metrics(
    t: np.ndarray, estimates: Sequence[np.ndarray], truths: Sequence[np.ndarray], band: float = 0.02
) -> dict[str, float]:
    """Convergence of an observer.

    Each channel's error is divided by the largest magnitude of its true signal, and the worst
    channel is taken: ``convergence_time`` is when that normalised error enters ``band`` for good,
    ``rms_error`` its RMS from then on (over the whole run if it never converges).
    """
    errors = []
    for est, truth in zip(estimates, truths):
        scale = float(np.max(np.abs(truth))) or 1.0
        errors.append(np.abs(est - truth) / scale)
    worst = np.max(np.vstack(errors), axis=0)
    tc = first_time_inside(t, worst <= band)
    after = worst[t >= tc] if math.isfinite(tc) else worst
    return {
        "convergence_time": tc,
        "rms_error": float(np.sqrt(np.mean(after**2))),
        "max_error_after": float(np.max(after)),
    }
