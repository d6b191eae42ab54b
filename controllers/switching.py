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
import sys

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


class SwitchingInputError(ValueError):
    """An input of the implicit reaching law is not a finite number in its range (NaN, inf, h <= 0, ...)."""


class SwitchingOverflowError(OverflowError):
    """The implicit reaching law's value at the end of the step does not fit a double."""


def _check(name: str, value: float, low: float, strict: bool) -> None:
    if not math.isfinite(value) or (value <= low if strict else value < low):
        expected = f"a finite number {'>' if strict else '>='} {low:g}" if math.isfinite(low) else "a finite number"
        raise SwitchingInputError(f"implicit switching: {name} = {value!r}: expected {expected}")


def _bracketed_newton(r: float, h: float, lam: float, c1: float, p: float, c2: float, q: float) -> float | None:
    """The root x > 0 of x (1 + h lam) + h c1 x^p + h c2 x^q = r by Newton inside a bracket, or None
    where it does not converge to 1e-14 of r (roots far below 1e-55, powers beyond a double)."""
    a, hc1, hc2 = 1.0 + h * lam, h * c1, h * c2
    lo, hi = 0.0, r / a
    x = hi
    try:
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
        else:
            return None
        residual = a * x + hc1 * x**p + hc2 * x**q - r
    except (OverflowError, ZeroDivisionError):
        return None
    return x if x > 0.0 and abs(residual) <= 1e-14 * r else None


def _log_root(log_r: float, terms: tuple[tuple[float, float], ...]) -> float:
    """The y with sum(b_i exp(e_i y)) = exp(log_r), every b_i > 0 and e_i > 0, given as (ln b_i, e_i).

    F(y) = ln sum(b_i exp(e_i y)) - log_r is a log-sum-exp of affine functions of y, so it is convex
    and increasing (F' is a weighted mean of the e_i). Newton started right of the root, at the
    smallest single-term root (every term alone is <= the sum), stays right of it and converges
    monotonically; no power is ever formed, so nothing overflows or underflows.
    """
    y = min((log_r - lb) / e for lb, e in terms)
    for _ in range(100):
        z = [lb + e * y for lb, e in terms]
        m = max(z)
        w = [math.exp(v - m) for v in z]
        total = sum(w)
        f = m + math.log(total) - log_r
        slope = sum(wi * e for wi, (_, e) in zip(w, terms)) / total
        step = f / slope
        if step <= 0.0:  # at the root to rounding: F(y) <= 0 can only come from the last bit
            break
        y -= step
        if step <= 4e-16 * max(abs(y), 1.0):
            break
    return y


def implicit_reaching_law(
    s: float, h: float, K: float, lam: float = 0.0, c1: float = 0.0, p: float = 0.5, c2: float = 0.0, q: float = 1.5
) -> tuple[float, float, float]:
    """The implicit reaching law: the end-of-step x, the selected sgn value and the power-law terms at x.

    Solves x + h (lam x + c1 |x|^p sgn x + c2 |x|^q sgn x) + h K sigma = s with sigma in Sgn(x)
    (sigma = sgn x if x != 0, any value of [-1, 1] if x = 0). The left side is strictly increasing in
    x, so the solution is unique. Newton inside a bracket finds it where it converges to 1e-14 of s
    (the compiled twin does the same); elsewhere (roots far below 1e-55, powers beyond a double) it
    is found in ln |x| (:func:`_log_root`), to a few ulp for every root a double holds.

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
        s_{k+1} under the discrete law (0.0 when it is below the smallest double).
    sigma : float
        The value in [-1, 1] that replaces sgn(s): sgn(x) when x != 0.
    power : float
        c1 |x|^p sgn x + c2 |x|^q sgn x at x, to a few ulp also where x is subnormal or underflows to 0.

    Raises
    ------
    SwitchingInputError
        An input is NaN, infinite or out of its range.
    SwitchingOverflowError
        The power-law terms at x exceed the largest double.
    """
    _check("s", s, -math.inf, False)
    _check("h", h, 0.0, True)
    for name, value in (("K", K), ("lam", lam), ("c1", c1), ("c2", c2)):
        _check(name, value, 0.0, False)
    _check("p", p, 0.0, True)
    _check("q", q, 0.0, True)
    hK = h * K
    if abs(s) <= hK:
        return 0.0, (s / hK if hK > 0.0 else 0.0), 0.0
    # x > 0 solves a x + h c1 x^p + h c2 x^q = r; r > 0, and a >= 1 keeps the problem well posed.
    r = abs(s) - hK
    x = _bracketed_newton(r, h, lam, c1, p, c2, q)
    if x is not None:  # the common case, computed as the compiled twin computes it (fmus/src/sliding.c)
        xs = math.copysign(x, s)
        try:
            power = c1 * signed_pow(xs, p) + c2 * signed_pow(xs, q)
        except OverflowError:
            power = math.inf
        if math.isfinite(power):
            return xs, math.copysign(1.0, s), power
    hlam = h * lam
    log_h = math.log(h)
    terms = [(math.log1p(hlam) if math.isfinite(hlam) else log_h + math.log(lam), 1.0)]
    powers = [(c, e) for c, e in ((c1, p), (c2, q)) if c > 0.0]
    terms += [(log_h + math.log(c), e) for c, e in powers]
    y = _log_root(math.log(r), tuple(terms))
    x = math.exp(y)
    log_power = [math.log(c) + e * y for c, e in powers]
    if x >= sys.float_info.min and max([log_h + v for v in log_power], default=0.0) < _LOG_MAX:
        # y carries |y| ulp of absolute error; one Newton step on g(x) = r brings x to a few ulp.
        try:
            g = _a_x(hlam, x) + h * sum(c * x**e for c, e in powers) - r
            slope = 1.0 + hlam + h * sum(c * e * x ** (e - 1.0) for c, e in powers)
        except OverflowError:  # x^q beyond a double while h c2 x^q is not: keep the log-space root
            slope = math.inf
        if math.isfinite(slope) and 0.0 < x - g / slope:
            x -= g / slope
            y = math.log(x)
            log_power = [math.log(c) + e * y for c, e in powers]
    if log_power and max(log_power) > _LOG_MAX:
        raise SwitchingOverflowError(
            f"implicit switching: the reaching law at |x| = {x:.6g} is e^{max(log_power):.6g}, beyond the largest "
            f"double (s = {s:.6g}, h = {h:g}, c1 = {c1:g}, p = {p:g}, c2 = {c2:g}, q = {q:g})"
        )
    if log_power and _a_x(hlam, x) <= 0.5 * r:
        power = (r - _a_x(hlam, x)) / h  # the power terms carry the equation: take them from it, no cancellation
    else:
        power = _power_terms(x, powers, log_power)
    return math.copysign(x, s), math.copysign(1.0, s), math.copysign(power, s)


def _power_terms(x: float, powers: list[tuple[float, float]], log_power: list[float]) -> float:
    """sum(c x^e): from x where x holds every bit (rounded once), else from ln x (|ln x| ulp)."""
    if x >= sys.float_info.min:
        try:
            return sum(c * x**e for c, e in powers)
        except OverflowError:  # x^e beyond a double while c x^e is not (c < 1)
            pass
    return sum(math.exp(v) for v in log_power)


def _a_x(hlam: float, x: float) -> float:
    """(1 + h lam) x, without overflowing 1 + h lam when x is small."""
    return x + hlam * x


_LOG_MAX = math.log(1.7976931348623157e308) - 1.0  # margin for the sum of two terms


def implicit_reaching(
    s: float, h: float, K: float, lam: float = 0.0, c1: float = 0.0, p: float = 0.5, c2: float = 0.0, q: float = 1.5
) -> tuple[float, float]:
    """The end-of-step sliding variable x and the selected sgn value of the implicit reaching law.

    :func:`implicit_reaching_law` without the power-law terms; same parameters and errors.

    Returns
    -------
    x : float
        s_{k+1} under the discrete law.
    sigma : float
        The value in [-1, 1] that replaces sgn(s): sgn(x) when x != 0.
    """
    x, sigma, _ = implicit_reaching_law(s, h, K, lam, c1, p, c2, q)
    return x, sigma


def signed_pow(x: float, a: float) -> float:
    """|x|^a sgn(x)."""
    return math.copysign(abs(x) ** a, x) if x != 0.0 else 0.0
