"""The nested non-singular terminal sliding-mode controller (paper eq. 14, composite form eq. 33).

Inputs are the one-mode physical state (estimates from the observer, or the plant's own states
for a state-feedback run) and the set-point; the controller maps them to scaled canonical
coordinates zbar (controllers.design_model), builds the nested surfaces, and applies

    v = -fbar(zbar) - Phi - c1 |s3|^p sgn(s3) - c2 |s3|^q sgn(s3) - eta sw(s3),   tau = T00 v

where sw is the chosen replacement of sgn (controllers.switching) and T00 the coordinate scale.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from controllers.bounds import controller_bound
from controllers.common import (
    STATE_INPUTS,
    DesignedController,
    canonical_error,
    limit,
    prepare_model,
    shared_parameters,
)
from controllers.design_model import design_model
from controllers.surfaces import HIGH_POWER, SurfaceGains, surfaces
from controllers.switching import implicit_reaching_law, signed_pow, switch
from fmus.uncertainty import worst_case
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param


class NestedTerminalSMC(DesignedController):
    """Nested non-singular terminal sliding-mode controller with fixed-time reaching."""

    REPORTS = ("bounds.T_ctrl", "robustness.rho_max", "robustness.rhp_zero_min")
    INPUTS = STATE_INPUTS
    OUTPUTS = (
        Variable("tau", "output", unit="N.m", feedthrough=True, description="hub torque command"),
        Variable("s0", "output", feedthrough=True, description="s0 = e = zbar1 - zbar1_d (rad)"),
        Variable("s1", "output", feedthrough=True, description="first nested surface"),
        Variable("s2", "output", feedthrough=True, description="second nested surface"),
        Variable("s3", "output", feedthrough=True, description="terminal surface"),
        Variable("Phi", "output", feedthrough=True, description="ds3/dt without e'''' (scaled units)"),
    )
    PARAMETERS = {
        **shared_parameters("sat"),
        "alpha": Param([1.0, 1.0, 1.0], "linear gains alpha_0..2 (1/s)", "floats", gt=0.0),
        "kappa1": Param([1.0, 1.0, 1.0], "sub-linear gains kappa_01..21", "floats", gt=0.0),
        "kappa2": Param([0.5, 0.5, 0.5], "super-linear gains kappa_02..22", "floats", gt=0.0),
        "gamma1": Param(0.6, "sub-linear exponent, 0 < gamma1 < 1"),
        "gamma2": Param(1.3, "super-linear exponent, > 1 (>= 3 with high_power exact)"),
        "eps": Param(0.01, "regularisation of phi_eps (rad)", gt=0.0),
        "high_power": Param("smooth", "treatment of |s|^gamma2 sgn(s): smooth or exact", "str", choices=HIGH_POWER),
        "c1": Param(3.0, "reaching gain of |s3|^p", gt=0.0),
        "c2": Param(0.5, "reaching gain of |s3|^q", gt=0.0),
        "p": Param(0.5, "reaching exponent, 0 < p < 1"),
        "q": Param(1.5, "reaching exponent, q > 1"),
        "eta": Param(0.05, "switching gain (scaled units rad/s^4), eta > disturbance_bound", gt=0.0),
        "disturbance_bound": Param(
            0.0,
            "bound d of the matched disturbance in scaled units (N m / T00); by default the bound of the "
            "signal connected to disturbance_input",
            ge=0.0,
        ),
        "disturbance_input": Param(
            "plant.tau_d", "slave.input where the matched disturbance torque enters (N m)", "str"
        ),
    }

    @classmethod
    def check_parameters(cls, params: Mapping[str, Any]) -> list[tuple[str, str]]:
        problems = super().check_parameters(params)
        if problems:
            return problems
        problems += surface_gains(params).problems()
        if not 0.0 < params["p"] < 1.0:
            problems.append(("p", f"expected 0 < p < 1 (eq. 14), found {params['p']:g}"))
        if not params["q"] > 1.0:
            problems.append(("q", f"expected q > 1 (eq. 14), found {params['q']:g}"))
        if not params["eta"] > params["disturbance_bound"]:
            problems.append(
                ("eta", f"expected eta > disturbance_bound = {params['disturbance_bound']:g}, found {params['eta']:g}")
            )
        return problems

    @classmethod
    def scenario_values(
        cls, name: str, params: Mapping[str, Any], given: frozenset[str], view: Any
    ) -> tuple[dict[str, Any], list[tuple[str, str]]]:
        """disturbance_bound from what feeds ``disturbance_input``, and eta > it (Theorem 1), in scaled units."""
        if "disturbance_bound" in given:
            return {}, []
        where = params["disturbance_input"]
        feed = view.feed(where)
        if feed is None:
            return {}, []
        scale = design_model(params["model"]).scale
        if feed.bound is None:
            why = (
                f"is required: {where} is fed by {feed.source}, whose bound slfm cannot know; give the bound "
                f"of the matched disturbance in scaled units (N m / T00, T00 = {scale:.4g})"
            )
            return {}, [("disturbance_bound", why)]
        bound = feed.bound / scale
        if params["eta"] > bound:
            return {"disturbance_bound": bound}, []
        why = (
            f"expected eta > the disturbance bound {bound:.4g} (Theorem 1, scaled units: {feed.bound:.4g} N m on "
            f"{where} from {feed.source}, divided by T00 = {scale:.4g}), found {params['eta']:g}"
        )
        return {"disturbance_bound": bound}, [("eta", why)]

    def configure(self, params: Mapping[str, Any]) -> None:
        prepare_model(self, params)
        self.gains = surface_gains(params)
        self._h = params["sample_time"]
        # The reaching law's constants as one tuple: no dictionary lookups in output().
        self._law = tuple(params[k] for k in ("c1", "p", "c2", "q", "switching", "width", "eta", "tau_max"))

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        c1, p, c2, q, switching, width, eta, tau_max = self._law
        e = canonical_error(self, u)
        s, Phi = surfaces(e, self.gains)
        s3 = s[3]
        f = self._f
        # zbar4' = -f . zbar + v and e = zbar - zbar_d with f0 = f1 = 0, so -f . zbar = -f . e here.
        fbar = -(f[0] * (e[0] + self._zd_col[0] * u[4]) + f[1] * e[1] + f[2] * e[2] + f[3] * e[3])
        if switching == "implicit":  # the reaching law at the end of the step (controllers/switching.py)
            _, sw, reach = implicit_reaching_law(s3, self._h, eta, 0.0, c1, p, c2, q)
        else:
            reach = c1 * signed_pow(s3, p) + c2 * signed_pow(s3, q)
            sw = switch(switching, s3, width)
        v = -fbar - Phi - reach - eta * sw
        return (limit(self._scale * v, tau_max), s[0], s[1], s[2], s3, Phi)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        self._h = h

    def report(self) -> dict[str, dict[str, float]]:
        p = self.params
        out = {
            "bounds": controller_bound(
                p["kappa1"], p["kappa2"], p["gamma1"], p["gamma2"], p["c1"], p["c2"], p["p"], p["q"]
            )
        }
        model = p["model"]
        if model.uncertainty:  # the flat output this design regulates, over the scenario's box of plants
            out["robustness"] = worst_case(model, model.design_model, dict(model.uncertainty))
        return out


def surface_gains(params: Mapping[str, Any]) -> SurfaceGains:
    """The surfaces' gains among a NestedTerminalSMC's parameters."""
    return SurfaceGains(
        alpha=tuple(params["alpha"]),
        kappa1=tuple(params["kappa1"]),
        kappa2=tuple(params["kappa2"]),
        gamma1=params["gamma1"],
        gamma2=params["gamma2"],
        eps=params["eps"],
        high_power=params["high_power"],
    )
