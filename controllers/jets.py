"""Truncated Taylor arithmetic on time derivatives, for exact chain rules through nested surfaces.

A jet is a tuple ``(x, x', x'', ...)`` of a signal and its time derivatives at one instant.
Sums, products (Leibniz) and compositions with scalar functions (Faa di Bruno) are exact up to the
jet's order, so the derivative of a nested sliding surface is computed without finite differences.
Jets are plain tuples of floats: small and fast enough for a 1 kHz controller in Python.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

Jet = tuple[float, ...]


def truncate(x: Sequence[float], order: int) -> Jet:
    """The first ``order + 1`` coefficients."""
    return tuple(x[: order + 1])


def derivative(x: Sequence[float]) -> Jet:
    """Jet of dx/dt, one order lower."""
    return tuple(x[1:])


def add(*jets: Sequence[float]) -> Jet:
    """Sum of jets of equal length."""
    return tuple(map(sum, zip(*jets)))


def scale(c: float, x: Sequence[float]) -> Jet:
    """c times a jet."""
    return tuple(c * v for v in x)


def mul(a: Sequence[float], b: Sequence[float]) -> Jet:
    """Product by Leibniz' rule: (ab)^(k) = sum C(k, j) a^(j) b^(k - j)."""
    n = min(len(a), len(b))
    return tuple(sum(math.comb(k, j) * a[j] * b[k - j] for j in range(k + 1)) for k in range(n))


def compose(x: Sequence[float], f: Sequence[float]) -> Jet:
    """Jet of f(x(t)) from the jet of x and the derivatives f, f', f'', f''' at x(t) (Faa di Bruno).

    Parameters
    ----------
    x : sequence of float
        Jet of the inner signal, order 0 to 3.
    f : sequence of float
        f(x0), f'(x0), ... with at least ``len(x)`` entries.
    """
    n = len(x)
    if n > 4:
        raise ValueError(f"compose supports jets up to order 3, got order {n - 1}")
    out = [f[0]]
    if n > 1:
        x1 = x[1]
        out.append(f[1] * x1)
    if n > 2:
        x2 = x[2]
        out.append(f[2] * x1 * x1 + f[1] * x2)
    if n > 3:
        out.append(f[3] * x1 * x1 * x1 + 3.0 * f[2] * x1 * x2 + f[1] * x[3])
    return tuple(out)


def power_derivatives(r: float, a: float, n: int) -> list[float]:
    """Derivatives 0..n-1 of r**a at r > 0: a (a - 1) ... (a - k + 1) r**(a - k)."""
    out, coef = [], 1.0
    for k in range(n):
        out.append(coef * r ** (a - k))
        coef *= a - k
    return out


def smooth_power(x: Sequence[float], gamma: float, eps: float) -> Jet:
    """Jet of x (x^2 + eps^2)^((gamma - 1) / 2): |x|^gamma sgn(x) away from 0, linear near 0, smooth.

    This is the paper's phi_eps (Definition 1) for gamma < 1, and the smoothed high-power term for
    gamma > 1, whose derivatives stay bounded at 0 for every gamma.
    """
    r = add(mul(x, x), (eps * eps,) + (0.0,) * (len(x) - 1))
    return mul(x, compose(r, power_derivatives(r[0], 0.5 * (gamma - 1.0), len(x))))


def signed_power(x: Sequence[float], gamma: float) -> Jet:
    """Jet of |x|^gamma sgn(x) itself.

    Its k-th derivative contains |x|^(gamma - k), unbounded at x = 0 for k > gamma: callers must keep
    gamma >= the jet's order (the controller requires gamma2 >= 3 for this choice).
    """
    x0 = x[0]
    a, s = abs(x0), (1.0 if x0 > 0 else -1.0 if x0 < 0 else 0.0)
    n = len(x)
    if n - 1 > gamma:
        raise ValueError(f"|x|^{gamma:g} sgn(x) has no bounded derivative of order {n - 1} at 0")
    f = [s * a**gamma]
    coef = gamma
    for k in range(1, n):
        # d^k/dx^k |x|^g sgn(x) = g (g - 1) ... (g - k + 1) |x|^(g - k) sgn(x)^(k + 1)
        f.append(coef * (a ** (gamma - k) if gamma - k > 0 else 1.0) * (s if k % 2 == 0 else 1.0))
        coef *= gamma - k
    return compose(x, f)
