"""Settling-time bounds claimed by the paper, computed from the chosen gains.

They are reported next to measured times; they are the paper's formulas, not verified guarantees
(the observer bound in particular rests on an inequality that does not hold in general: see
docs/controllers.md).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def fixed_time_lemma(a: float, b: float, lam1: float, lam2: float) -> float:
    """Polyakov's bound 1 / (a (1 - lam1)) + 1 / (b (lam2 - 1)) for V' <= -a V^lam1 - b V^lam2."""
    return 1.0 / (a * (1.0 - lam1)) + 1.0 / (b * (lam2 - 1.0))


def controller_bound(
    kappa1: Sequence[float],
    kappa2: Sequence[float],
    gamma1: float,
    gamma2: float,
    c1: float,
    c2: float,
    p: float,
    q: float,
) -> dict[str, float]:
    """Theorem 1: T_ctrl <= T0 + T1 + T2 + T3 with T3 = 1/(c1 (1-p)) + 1/(c2 (q-1)) and
    T_i = 1/(kappa_i1 (1-gamma1)) + 1/(kappa_i2 (gamma2-1))."""
    out = {f"T{i}": fixed_time_lemma(kappa1[i], kappa2[i], gamma1, gamma2) for i in range(3)}
    out["T3"] = fixed_time_lemma(c1, c2, p, q)
    out["T_ctrl"] = sum(out[f"T{i}"] for i in range(4))
    return out


def observer_bound(C: np.ndarray, K1: np.ndarray, K2: np.ndarray, mu1: float, mu2: float) -> dict[str, float]:
    """Eq. (20): T_FTSMO <= 2/(eps1 (1-mu1)) + 2/(eps2 (mu2-1)), eps_i = ||C_C||_2 ||K_i||_2."""
    norm_c = float(np.linalg.norm(C, 2))
    eps1, eps2 = norm_c * float(np.linalg.norm(K1, 2)), norm_c * float(np.linalg.norm(K2, 2))
    return {"T_ftsmo": 2.0 / (eps1 * (1.0 - mu1)) + 2.0 / (eps2 * (mu2 - 1.0)), "eps1": eps1, "eps2": eps2}
