"""The nested non-singular terminal sliding surfaces of eq. (11) and their derivative Phi.

    s0 = e,   s_{i+1} = s_i' + alpha_i s_i + kappa_i1 phi_eps(s_i) + kappa_i2 h(s_i),  i = 0, 1, 2

phi_eps(x) = x (x^2 + eps^2)^((gamma1 - 1)/2) (Definition 1). The high-power term h is either
``exact``, |x|^gamma2 sgn(x), or ``smooth``, x (x^2 + eps^2)^((gamma2 - 1)/2). Phi of eq. (13)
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


# Jets of x (x^2 + eps^2)^a for jet lengths 2, 3 and 4, unrolled (Leibniz and Faa di Bruno with
# r = x^2 + eps^2, q = r^a, y = x q): the controller's hot path. ``jets.smooth_power`` computes the
# same and serves as the oracle in tests/test_controllers.py.
def _p2(x0: float, x1: float, a: float, eps2: float) -> tuple[float, float]:
    r = x0 * x0 + eps2
    q0 = r**a
    g1 = a * q0 / r
    return x0 * q0, x1 * q0 + x0 * g1 * 2.0 * x0 * x1


def _p3(x0: float, x1: float, x2: float, a: float, eps2: float) -> tuple[float, float, float]:
    r = x0 * x0 + eps2
    q0 = r**a
    g1 = a * q0 / r
    g2 = (a - 1.0) * g1 / r
    r1 = 2.0 * x0 * x1
    q1 = g1 * r1
    q2 = g2 * r1 * r1 + g1 * 2.0 * (x1 * x1 + x0 * x2)
    return x0 * q0, x1 * q0 + x0 * q1, x2 * q0 + 2.0 * x1 * q1 + x0 * q2


def _p4(x0: float, x1: float, x2: float, x3: float, a: float, eps2: float) -> tuple[float, ...]:
    r = x0 * x0 + eps2
    q0 = r**a
    g1 = a * q0 / r
    g2 = (a - 1.0) * g1 / r
    g3 = (a - 2.0) * g2 / r
    r1 = 2.0 * x0 * x1
    r2 = 2.0 * (x1 * x1 + x0 * x2)
    r3 = 2.0 * (3.0 * x1 * x2 + x0 * x3)
    q1 = g1 * r1
    q2 = g2 * r1 * r1 + g1 * r2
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
    # Level i needs s_i and its derivatives to one order less than s_i's jet; d/dt s_i shifts it.
    e0, e1, e2, e3 = e
    a1, a2, eps2 = 0.5 * (g.gamma1 - 1.0), 0.5 * (g.gamma2 - 1.0), g.eps * g.eps
    (al0, al1, al2), (k10, k11, k12), (k20, k21, k22) = g.alpha, g.kappa1, g.kappa2
    exact = g.high_power == "exact"
    p = _p4(e0, e1, e2, e3, a1, eps2)
    q = signed_power((e0, e1, e2, e3), g.gamma2) if exact else _p4(e0, e1, e2, e3, a2, eps2)
    s10 = e1 + al0 * e0 + k10 * p[0] + k20 * q[0]
    s11 = e2 + al0 * e1 + k10 * p[1] + k20 * q[1]
    s12 = e3 + al0 * e2 + k10 * p[2] + k20 * q[2]
    s13 = al0 * e3 + k10 * p[3] + k20 * q[3]
    p = _p3(s10, s11, s12, a1, eps2)
    q = signed_power((s10, s11, s12), g.gamma2) if exact else _p3(s10, s11, s12, a2, eps2)
    s20 = s11 + al1 * s10 + k11 * p[0] + k21 * q[0]
    s21 = s12 + al1 * s11 + k11 * p[1] + k21 * q[1]
    s22 = s13 + al1 * s12 + k11 * p[2] + k21 * q[2]
    p = _p2(s20, s21, a1, eps2)
    q = signed_power((s20, s21), g.gamma2) if exact else _p2(s20, s21, a2, eps2)
    s30 = s21 + al2 * s20 + k12 * p[0] + k22 * q[0]
    s31 = s22 + al2 * s21 + k12 * p[1] + k22 * q[1]
    return [e0, s10, s20, s30], s31
