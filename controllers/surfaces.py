"""The nested non-singular terminal sliding surfaces of eq. (14) and their derivative Phi.

    s0 = e,   s_{i+1} = s_i' + alpha_i s_i + kappa_i1 phi_eps(s_i) + kappa_i2 h(s_i),  i = 0, 1, 2

phi_eps(x) = x (x^2 + eps^2)^((gamma1 - 1)/2) (Definition 1). The high-power term h is either
``exact``, |x|^gamma2 sgn(x), or ``smooth``, x (x^2 + eps^2)^((gamma2 - 1)/2). Phi of eq. (17)
needs the third time derivative of h(s0): it contains |s0|^(gamma2 - 3), unbounded at s0 = 0 when
gamma2 < 3 (a singularity the paper does not mention). ``exact`` therefore requires gamma2 >= 3;
``smooth`` (the default) is bounded for every gamma2 > 1 and equals |x|^gamma2 sgn(x) for |x| >> eps.

Phi is the time derivative of s3 with e'''' left out; it is computed exactly by propagating jets
(e, e', e'', e''', 0) through the three levels.
"""

from __future__ import annotations

from dataclasses import dataclass

from controllers.jets import signed_power

HIGH_POWER = ("smooth", "exact")


@dataclass(frozen=True)
class SurfaceGains:
    """Gains of the three surface levels (all in scaled, radian units).

    Parameters
    ----------
    alpha, kappa1, kappa2 : tuple of 3 floats
        Linear, sub-linear and super-linear gains per level.
    gamma1 : float
        Sub-linear exponent, 0 < gamma1 < 1.
    gamma2 : float
        Super-linear exponent, gamma2 > 1 (>= 3 with ``high_power="exact"``).
    eps : float
        Regularisation of phi_eps (and of the smooth high-power term), rad.
    high_power : {"smooth", "exact"}
    """

    alpha: tuple[float, float, float]
    kappa1: tuple[float, float, float]
    kappa2: tuple[float, float, float]
    gamma1: float
    gamma2: float
    eps: float
    high_power: str = "smooth"

    def problems(self) -> list[tuple[str, str]]:
        """Violated conditions of Theorem 1, as (parameter, message)."""
        out = []
        for name in ("alpha", "kappa1", "kappa2"):
            values = getattr(self, name)
            if len(values) != 3:
                out.append((name, f"expected 3 values (one per surface level), found {len(values)}"))
            elif any(v <= 0 for v in values):
                out.append((name, f"expected positive gains (Theorem 1), found {list(values)}"))
        if not 0.0 < self.gamma1 < 1.0:
            out.append(("gamma1", f"expected 0 < gamma1 < 1 (Definition 1), found {self.gamma1:g}"))
        if not self.gamma2 > 1.0:
            out.append(("gamma2", f"expected gamma2 > 1 (Definition 2), found {self.gamma2:g}"))
        elif self.high_power == "exact" and self.gamma2 < 3.0:
            out.append(
                (
                    "gamma2",
                    f"expected gamma2 >= 3 with high_power: exact (Phi needs the third derivative of "
                    f"|s0|^gamma2, unbounded at 0 for gamma2 < 3), found {self.gamma2:g}; "
                    "use high_power: smooth",
                )
            )
        if not self.eps > 0.0:
            out.append(("eps", f"expected eps > 0, found {self.eps:g}"))
        return out


def _regularised_power(x: tuple[float, ...], a: float, eps2: float) -> tuple[float, ...]:
    """Jet of x (x^2 + eps^2)^a, unrolled: the hot path of the controller.

    The same quantity as ``jets.smooth_power`` (the tests use that as the oracle), written out by
    Leibniz and Faa di Bruno for jets of length 2 to 4: r = x^2 + eps^2, q = r^a, y = x q.
    """
    n = len(x)
    x0 = x[0]
    r = x0 * x0 + eps2
    q0 = r**a
    g1 = a * q0 / r  # dq/dr
    if n == 2:
        x1 = x[1]
        return (x0 * q0, x1 * q0 + x0 * g1 * 2.0 * x0 * x1)
    x1, x2 = x[1], x[2]
    r1 = 2.0 * x0 * x1
    r2 = 2.0 * (x1 * x1 + x0 * x2)
    g2 = (a - 1.0) * g1 / r  # d2q/dr2
    q1 = g1 * r1
    q2 = g2 * r1 * r1 + g1 * r2
    if n == 3:
        return (x0 * q0, x1 * q0 + x0 * q1, x2 * q0 + 2.0 * x1 * q1 + x0 * q2)
    x3 = x[3]
    r3 = 2.0 * (3.0 * x1 * x2 + x0 * x3)
    g3 = (a - 2.0) * g2 / r  # d3q/dr3
    q3 = g3 * r1 * r1 * r1 + 3.0 * g2 * r1 * r2 + g1 * r3
    return (
        x0 * q0,
        x1 * q0 + x0 * q1,
        x2 * q0 + 2.0 * x1 * q1 + x0 * q2,
        x3 * q0 + 3.0 * x2 * q1 + 3.0 * x1 * q2 + x0 * q3,
    )


def surfaces(e: tuple[float, float, float, float], g: SurfaceGains) -> tuple[list[float], float]:
    """Sliding variables s0..s3 and Phi for the error and its first three derivatives.

    Parameters
    ----------
    e : tuple
        The error and its first three time derivatives, in scaled units.
    g : SurfaceGains

    Returns
    -------
    s : list of 4 floats
        s0, s1, s2, s3.
    Phi : float
        ds3/dt without the fourth derivative of e, so that ds3/dt = e^(4) + Phi.
    """
    jet = (*e, 0.0)
    values = [jet[0]]
    a1, a2, eps2 = 0.5 * (g.gamma1 - 1.0), 0.5 * (g.gamma2 - 1.0), g.eps * g.eps
    exact = g.high_power == "exact"
    for i in range(3):
        x = jet[:-1]  # s_i to one order less than the jet: what s_{i+1} needs besides d/dt s_i
        sub = _regularised_power(x, a1, eps2)
        sup = signed_power(x, g.gamma2) if exact else _regularised_power(x, a2, eps2)
        alpha, k1, k2 = g.alpha[i], g.kappa1[i], g.kappa2[i]
        jet = tuple(d + alpha * xv + k1 * sv + k2 * pv for d, xv, sv, pv in zip(jet[1:], x, sub, sup))
        values.append(jet[0])
    return values, jet[1]
