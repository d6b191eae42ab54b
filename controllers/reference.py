"""The nested controller's loop on its design model in continuous time: the reference for every
fixed-step curve of the fixed-time study.

On the design model the controller cancels the drift exactly, so in the surfaces' own coordinates
the closed loop is a triangular system (eq. 11 solved for s_i', the reaching law for s3):

    s_i' = s_{i+1} - g_i(s_i),  i = 0, 1, 2,     g_i(x) = alpha_i x + kappa_i1 phi_eps(x) + kappa_i2 h(x)
    s3'  = -c1 |s3|^p sgn s3 - c2 |s3|^q sgn s3 - eta sat(s3 / width)

(with ``sign`` switching sat is replaced by its boundary layer of the same width: a discontinuous
right side has no classical solution to integrate). The error e and its derivatives follow from
s0..s3 and the derivatives of g_0, g_1; the tip error is C_bar[0] . e. Working in s rather than in
the plant's coordinates keeps every quantity relative to the error: from 1e20 rad nothing is
subtracted from 1e20 to find a millirad. Integrated by scipy's Radau (implicit, stiff, adaptive).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from controllers.design_model import design_model
from controllers.surfaces import SurfaceGains


@dataclass(frozen=True)
class Law:
    """The reaching law of s3 (scaled units)."""

    c1: float
    p: float
    c2: float
    q: float
    eta: float
    width: float


def _g(x: float, k: int, gains: SurfaceGains) -> tuple[float, float, float]:
    """g_k(x), g_k'(x), g_k''(x) for the smooth terms x (x^2 + eps^2)^m."""
    value, d1, d2 = gains.alpha[k] * x, gains.alpha[k], 0.0
    u = x * x + gains.eps**2
    for kappa, gamma in ((gains.kappa1[k], gains.gamma1), (gains.kappa2[k], gains.gamma2)):
        m = 0.5 * (gamma - 1.0)
        value += kappa * x * u**m
        d1 += kappa * u ** (m - 1.0) * ((1.0 + 2.0 * m) * x * x + gains.eps**2)
        d2 += (
            kappa
            * 2.0
            * x
            * u ** (m - 2.0)
            * ((m - 1.0) * ((1.0 + 2.0 * m) * x * x + gains.eps**2) + (1.0 + 2.0 * m) * u)
        )
    return value, d1, d2


def _rhs(t: float, s: np.ndarray, gains: SurfaceGains, law: Law) -> np.ndarray:
    s0, s1, s2, s3 = s
    a3 = abs(s3)
    reach = math.copysign(law.c1 * a3**law.p + law.c2 * a3**law.q, s3) if s3 != 0.0 else 0.0
    return np.array(
        [
            s1 - _g(s0, 0, gains)[0],
            s2 - _g(s1, 1, gains)[0],
            s3 - _g(s2, 2, gains)[0],
            -reach - law.eta * max(-1.0, min(1.0, s3 / law.width)),
        ]
    )


def _jac(t: float, s: np.ndarray, gains: SurfaceGains, law: Law) -> np.ndarray:
    a3 = abs(s3 := s[3])
    J = np.zeros((4, 4))
    for i in range(3):
        J[i, i], J[i, i + 1] = -_g(s[i], i, gains)[1], 1.0
    J[3, 3] = -(law.c1 * law.p * a3 ** (law.p - 1.0) + law.c2 * law.q * a3 ** (law.q - 1.0)) if s3 != 0.0 else 0.0
    J[3, 3] -= law.eta / law.width if a3 < law.width else 0.0
    return J


def _sliding(t: float, s: np.ndarray, gains: SurfaceGains, law: Law) -> float:
    return abs(s[3]) - SLIDING


_sliding.terminal = True  # type: ignore[attr-defined]

SLIDING = 1e-10
"""|s3| (scaled units) below which s3 is taken as 0: from there the reaching law needs at most
2 sqrt(1e-10) / c1 (7e-6 s for c1 = 3) to reach it, and on the design model s3 stays 0."""


def surfaces_from_error(e: np.ndarray, gains: SurfaceGains) -> np.ndarray:
    """s0..s3 of an error jet (e, e', e'', e''') by eq. (11)."""
    g0, d0, dd0 = _g(e[0], 0, gains)
    s1 = e[1] + g0
    ds1 = e[2] + d0 * e[1]  # s1'
    g1, d1, _ = _g(s1, 1, gains)
    s2 = ds1 + g1
    ds2 = e[3] + dd0 * e[1] ** 2 + d0 * e[2] + d1 * ds1  # s2'
    s3 = ds2 + _g(s2, 2, gains)[0]
    return np.array([e[0], s1, s2, s3])


def error_from_surfaces(s: np.ndarray, gains: SurfaceGains) -> np.ndarray:
    """(e, e', e'', e''') of the surfaces s0..s3 (the inverse of :func:`surfaces_from_error`)."""
    s0, s1, s2, _ = s
    g0, d0, dd0 = _g(s0, 0, gains)
    g1, d1, _ = _g(s1, 1, gains)
    e1 = s1 - g0
    ds1 = s2 - g1
    e2 = ds1 - d0 * e1
    ds2 = s[3] - _g(s2, 2, gains)[0]
    e3 = ds2 - dd0 * e1**2 - d0 * e2 - d1 * ds1
    return np.array([s0, e1, e2, e3])


def band_time(
    params: Mapping[str, Any], initial_error: float, band: float = 1e-3, stop: float = 60.0, rtol: float = 1e-10
) -> dict[str, float]:
    """Time until the tip error stays inside ``band`` (rad), the link starting at rest
    ``initial_error`` rad from the set-point, on the controller's design model in continuous time.

    Parameters
    ----------
    params : mapping
        The controller's resolved parameters (a scenario's ``slaves.controller`` values).
    initial_error : float
        theta_d - theta(0), rad (> 0).
    band : float
        Absolute tip band (rad).
    stop : float
        End of the integration (s).
    rtol : float
        Relative tolerance of Radau (the absolute one is 1e-6 of the band).

    Returns
    -------
    dict
        ``abs_band_time`` (s; NaN if the tip is outside the band at ``stop``), ``steps`` (accepted
        Radau steps), ``final_tip_error`` (rad).
    """
    if params["high_power"] != "smooth":
        raise ValueError(
            f"high_power: the continuous-time reference integrates the smooth high-power term, found "
            f"{params['high_power']!r}"
        )
    gains = SurfaceGains(
        alpha=tuple(params["alpha"]),
        kappa1=tuple(params["kappa1"]),
        kappa2=tuple(params["kappa2"]),
        gamma1=params["gamma1"],
        gamma2=params["gamma2"],
        eps=params["eps"],
        high_power=params["high_power"],
    )
    law = Law(params["c1"], params["p"], params["c2"], params["q"], params["eta"], params["width"])
    dm = design_model(params["model"])
    # at rest, theta_d away: psi - psi_d = (-X, 0, 0, 0), e = T_bar (psi - psi_d)
    e0 = dm.T_bar @ np.array([-initial_error, 0.0, 0.0, 0.0])
    tip_row = np.asarray(dm.C_bar[0], dtype=float)
    # two phases: reaching (s3 -> 0, where |s3|^p is not Lipschitz: stopped at |s3| = SLIDING), then
    # sliding with s3 = 0, a smooth system
    pieces: list[tuple[np.ndarray, Any]] = []
    start, s_start, steps = 0.0, surfaces_from_error(e0, gains), 0
    for events in (_sliding, None):
        if events is not None and abs(s_start[3]) <= SLIDING:
            continue
        if events is None:
            s_start = np.array([*s_start[:3], 0.0])
        options: dict[str, Any] = {
            "method": "Radau",
            "jac": _jac,
            "rtol": rtol,
            "atol": 1e-6 * band,
            "dense_output": True,
            "events": events,
            "args": (gains, law),
        }
        sol = solve_ivp(_rhs, (start, stop), s_start, **options)
        if sol.status == -1:
            raise RuntimeError(f"Radau failed from {initial_error:g} rad: {sol.message}")
        dense = sol.sol
        if dense is None:  # dense_output=True always gives one
            raise RuntimeError("Radau returned no dense output")
        pieces.append((sol.t, dense))
        steps += len(sol.t) - 1
        start, s_start = float(sol.t[-1]), sol.y[:, -1]
        if start >= stop:
            break

    def tip_at(x: float) -> float:
        dense = next((f for ts, f in pieces if x <= ts[-1]), pieces[-1][1])
        return float(tip_row @ error_from_surfaces(dense(x), gains))

    # the last exit from the band, on the solver's steps and a 1 ms grid of the dense output
    grid = np.arange(0.0, stop, 1e-3)
    t_parts, tip_parts, lo_t = [], [], 0.0
    for ts, dense in pieces:
        tp = np.union1d(ts, grid[(grid >= lo_t) & (grid <= ts[-1])])
        t_parts.append(tp)
        tip_parts.append(tip_row @ error_from_surfaces(dense(tp), gains))
        lo_t = float(ts[-1])
    t, tip = np.concatenate(t_parts), np.concatenate(tip_parts)
    outside = np.flatnonzero(np.abs(tip) > band)
    if len(outside) and outside[-1] == len(t) - 1:
        entered = math.nan
    elif not len(outside):
        entered = 0.0
    else:
        k = outside[-1]  # crossing between t[k] and t[k+1], refined by bisection on the dense output
        lo, hi = float(t[k]), float(t[k + 1])
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if abs(tip_at(mid)) > band:
                lo = mid
            else:
                hi = mid
        entered = hi
    return {"abs_band_time": entered, "steps": float(steps), "final_tip_error": float(tip[-1])}
