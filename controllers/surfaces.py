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

from controllers.jets import add, derivative, scale, signed_power, smooth_power, truncate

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


def surfaces(e: tuple[float, float, float, float], g: SurfaceGains) -> tuple[list[float], float]:
    """Sliding variables s0..s3 and Phi for the error and its first three derivatives.

    Parameters
    ----------
    e : tuple
        (e, e', e'', e''') in scaled units.
    g : SurfaceGains

    Returns
    -------
    s : list of 4 floats
        s0, s1, s2, s3.
    Phi : float
        ds3/dt without the e'''' term, so that ds3/dt = e'''' + Phi.
    """
    jet = (*e, 0.0)
    values = [jet[0]]
    high = signed_power if g.high_power == "exact" else None
    for i in range(3):
        x = truncate(jet, len(jet) - 2)
        sub = smooth_power(x, g.gamma1, g.eps)
        sup = high(x, g.gamma2) if high else smooth_power(x, g.gamma2, g.eps)
        jet = add(derivative(jet), scale(g.alpha[i], x), scale(g.kappa1[i], sub), scale(g.kappa2[i], sup))
        values.append(jet[0])
    return values, jet[1]
