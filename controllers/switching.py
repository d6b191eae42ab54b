"""Discrete-time replacements for sgn(s), the source of chattering.

- ``sign``: sgn itself; under explicit discretization the control switches every step;
- ``sat``: sat(s / width), a boundary layer of half-width ``width``;
- ``tanh``: tanh(s / width);
- ``implicit``: Acary & Brogliato's implicit discretization of the whole reaching law. For
  s' = -(lam s + c1 |s|^p sgn s + c2 |s|^q sgn s) - K Sgn(s) sampled with period h, every term is
  taken at the end of the step: x = s_{k+1} solves the inclusion

      x + h (lam x + c1 |x|^p sgn x + c2 |x|^q sgn x) + h K Sgn(x)  contains  s_k

  (``implicit_reaching``), and the control applies the reaching law at x with sgn replaced by the
  selected value in [-1, 1]. Inside |s_k| <= h K the sliding variable lands on 0 in one step instead
  of overshooting it; outside, the finite-time terms cannot overshoot either (explicit |s|^p with
  p < 1 chatters near 0 too, its slope being unbounded there).
"""

from __future__ import annotations

import math

SWITCHING = ("sign", "sat", "tanh", "implicit")


def switch(kind: str, s: float, width: float = 1e-3) -> float:
    """The value in [-1, 1] that replaces sgn(s) in an explicit scheme.

    Parameters
    ----------
    kind : {"sign", "sat", "tanh"}
    s : float
        Sliding variable.
    width : float
        Boundary-layer width for ``sat`` and ``tanh`` (units of s).
    """
    if kind == "sign":
        return 1.0 if s > 0.0 else -1.0 if s < 0.0 else 0.0
    if kind == "sat":
        return max(-1.0, min(1.0, s / width))
    if kind == "tanh":
        return math.tanh(s / width)
    if kind == "implicit":
        raise ValueError("implicit switching is solved with the reaching law: use implicit_reaching")
    raise ValueError(f"unknown switching function {kind!r}: expected one of {', '.join(SWITCHING)}")


def implicit_reaching(
    s: float, h: float, K: float, lam: float = 0.0, c1: float = 0.0, p: float = 0.5, c2: float = 0.0, q: float = 1.5
) -> tuple[float, float]:
    """The end-of-step sliding variable x and the selected sgn value of the implicit reaching law.

    Solves x + h (lam x + c1 |x|^p sgn x + c2 |x|^q sgn x) + h K sigma = s with sigma in Sgn(x)
    (sigma = sgn x if x != 0, any value of [-1, 1] if x = 0) exactly: the left side is strictly
    increasing in x, so the solution is unique.

    Parameters
    ----------
    s : float
        Sliding variable now, s_k.
    h : float
        Sampling period (s), > 0.
    K : float
        Switching gain, >= 0.
    lam, c1, c2 : float
        Linear and power-law reaching gains, >= 0.
    p, q : float
        Exponents of the power-law terms, > 0.

    Returns
    -------
    x : float
        s_{k+1} under the discrete law.
    sigma : float
        The value in [-1, 1] that replaces sgn(s): sgn(x) when x != 0.
    """
    hK = h * K
    if abs(s) <= hK:
        return 0.0, (s / hK if hK > 0.0 else 0.0)
    r = abs(s) - hK  # x > 0 solves g(x) = r, g(x) = x (1 + h lam) + h c1 x^p + h c2 x^q, with g(x) >= x
    a, hc1, hc2 = 1.0 + h * lam, h * c1, h * c2
    lo, hi = 0.0, r / a
    x = hi
    for _ in range(200):
        g = a * x + hc1 * x**p + hc2 * x**q - r
        if g > 0.0:
            hi = x
        else:
            lo = x
        slope = a + (hc1 * p * x ** (p - 1.0) if x > 0.0 else math.inf) + hc2 * q * x ** (q - 1.0)
        b = x - g / slope
        if not lo < b < hi:  # Newton left the bracket: bisect
            b = 0.5 * (lo + hi)
        if abs(b - x) <= 1e-15 * max(x, 1e-300) or hi - lo <= 1e-15 * hi:
            x = b
            break
        x = b
    return math.copysign(x, s), math.copysign(1.0, s)


def signed_pow(x: float, a: float) -> float:
    """|x|^a sgn(x)."""
    return math.copysign(abs(x) ** a, x) if x != 0.0 else 0.0
