"""Linear-surface sliding-mode controller: the stand-in for the paper's FOSMC / "SMC 2-Mode" baseline.

Sharma & Janardhanan (2024) estimate a linear sliding variable s = C x with a functional observer
and apply u = -(CB)^-1 (C A x + k sgn s). Their surface and gains are not public; this controller
keeps that structure, s = c . (psi - psi_d) on the one-mode design model fed by the same observer
as the proposed scheme:

    tau = -(c B)^-1 (c A psi + lam s + k |c B| sw(s))

with the surface chosen by ``surface``:

- ``joint``: s = de_c/dt + lam_s e_c on the clamped-joint angle theta_c = theta + dphi1(0) p1, the
  classical rigid-body surface on the hub measurement (the flexible mode is left to itself);
- ``tip``: the same on the tip angle theta_t = theta + phi1(l)/l p1;
- ``canonical``: s = c0 e + c1 e' + c2 e'' + e^(3) on the flat-output error, the roots of
  s^3 + c2 s^2 + c1 s + c0 at ``poles`` (the best a linear surface can do on this model);
- ``custom``: c = ``coefficients`` on [theta, theta', p1, p1'].
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from controllers.common import (
    STATE_INPUTS,
    DesignedController,
    canonical_error,
    limit,
    prepare_model,
    shared_parameters,
)
from controllers.design_model import design_model, one_mode_matrices
from controllers.switching import implicit_reaching, switch
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param

SURFACES = ("joint", "tip", "canonical", "custom")


def surface_vector(params: Mapping[str, Any]) -> np.ndarray:
    """The surface coefficients c on [theta, theta', p1, p1'] (s = c . (psi - psi_d))."""
    kind = params["surface"]
    model = params["model"].design_model
    m = model.modes[0]
    if kind == "custom":
        return np.array(params["coefficients"], dtype=float)
    if kind in ("joint", "tip"):
        w = m.dphi0 if kind == "joint" else m.phil / model.l
        lam = params["lam_s"]
        return np.array([lam, 1.0, lam * w, w])
    dm = design_model(model)
    c = np.real(np.poly(params["poles"]))  # [1, c2, c1, c0] of the error polynomial
    return c[::-1] @ dm.T_bar  # the surface on zbar - zbar_d, mapped back to psi


class LinearSMC(DesignedController):
    """Sliding-mode control on a linear surface s = c . (psi - psi_d)."""

    INPUTS = STATE_INPUTS
    OUTPUTS = (
        Variable("tau", "output", unit="N.m", feedthrough=True, description="hub torque command"),
        Variable("s", "output", feedthrough=True, description="linear sliding variable"),
        Variable("s0", "output", feedthrough=True, description="flat-output error zbar1 - zbar1_d (rad)"),
    )
    PARAMETERS = {
        **shared_parameters("sign"),
        "surface": Param("joint", "joint, tip, canonical or custom", "str", choices=SURFACES),
        "lam_s": Param(2.0, "joint/tip: surface slope (1/s)", gt=0.0),
        "poles": Param([-2.0, -2.5, -3.0], "canonical: roots of the surface polynomial (1/s)", "floats", lt=0.0),
        "coefficients": Param([1.0, 1.0, 0.0, 0.0], "custom: c on [theta, theta', p1, p1']", "floats"),
        "k": Param(0.5, "switching gain (units of s per second)", gt=0.0),
        "lam": Param(5.0, "linear reaching gain (1/s)", ge=0.0),
    }

    @classmethod
    def check_parameters(cls, params: Mapping[str, Any]) -> list[tuple[str, str]]:
        problems = super().check_parameters(params)
        if problems:
            return problems
        if len(params["poles"]) != 3:
            problems.append(("poles", f"expected 3 poles (a surface on e and 3 derivatives), found {params['poles']}"))
        if len(params["coefficients"]) != 4:
            problems.append(("coefficients", f"expected 4 values, found {params['coefficients']}"))
        if not problems:
            _, B, _ = one_mode_matrices(params["model"].design_model)
            if abs(float(surface_vector(params) @ B)) < 1e-12:
                problems.append(("surface", "c B = 0: the torque does not act on this surface"))
        return problems

    def configure(self, params: Mapping[str, Any]) -> None:
        prepare_model(self, params)
        A, B, _ = one_mode_matrices(params["model"].design_model)
        c = surface_vector(params)
        self._c = tuple(map(float, c))
        self._cA = tuple(map(float, c @ A))
        self._cB = float(c @ B)
        self._h = params["sample_time"]
        self._law = tuple(params[k] for k in ("lam", "k", "switching", "width", "tau_max"))  # no lookups per step

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        lam, k, switching, width, tau_max = self._law
        c, cA = self._c, self._cA
        err = (u[0] - u[4], u[1], u[2], u[3])  # psi - psi_d with psi_d = [theta_d, 0, 0, 0]
        s = c[0] * err[0] + c[1] * err[1] + c[2] * err[2] + c[3] * err[3]
        drift = cA[0] * u[0] + cA[1] * u[1] + cA[2] * u[2] + cA[3] * u[3]  # c A psi (A psi_d = 0)
        if switching == "implicit":  # the reaching law at the end of the step (controllers/switching.py)
            x, sw = implicit_reaching(s, self._h, k, lam)
            linear = lam * x
        else:
            linear = lam * s
            sw = switch(switching, s, width)
        tau = -(drift + linear + k * sw) / self._cB
        return (limit(tau, tau_max), s, canonical_error(self, u)[0])

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        self._h = h
