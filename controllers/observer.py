"""The fixed-time sliding-mode observer of eq. (24), on the one-mode model, fed by the plant's outputs.

In scaled canonical coordinates (controllers.design_model):

    zbar' = A_c zbar + B_c v + L ey + K1 |ey|^mu1 sgn(ey) + K2 |ey_c|^mu2 sgn(ey_c),  ey = y - C_bar zbar

with v = tau / T00, y = [theta_t, theta_c] measured on the (two-mode) plant, and ey_c = ey clipped
to +-e_clip before the super-linear power. K_i = k_i L / ||L|| (the nonlinear injection acts along
the linear gain's direction).

The paper leaves L as "a design constant". Two designs are offered:

- ``kalman`` (default): the steady-state Kalman gain for process noise intensities
  Q = diag(q1..q4) on zbar' and measurement noise intensities R = diag(r_t, r_c). The unmodelled
  second mode deflects quasi-statically under torque and enters theta_c about six times more than
  theta_t (relative to their mode-1 content); a larger r_c tells the observer to trust theta_c
  less, which is what keeps the observer-based loop as fast as state feedback on the two-mode plant;
- ``poles``: place the poles of A_c - L C_bar.

Discretization, chosen to stay stable for large initial errors: over each of ``substeps`` sub-steps
the linear part is solved exactly (matrix exponential, inputs held), and the nonlinear injection is
held at its value at the start of the sub-step. Without the clip, the mu2 > 1 term is only
conditionally stable under such a scheme (h k |e|^(mu2 - 1) < 2); with it, any error is bounded.
The second mode is not in the model, so ey does not vanish: expect a small oscillating bias.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from controllers.bounds import observer_bound
from controllers.design_model import DesignModel, design_model
from controllers.switching import signed_pow
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import REQUIRED, Param, PythonSlave

_MEMO: dict[tuple[Any, ...], Any] = {}
_MEMO_SIZE = 64


def _key(*parts: Any) -> tuple[Any, ...]:
    """A memo key: arrays by shape and bytes (the exact values), the rest as given."""
    return tuple((p.shape, p.dtype.str, p.tobytes()) if isinstance(p, np.ndarray) else p for p in parts)


def _memo(key: tuple[Any, ...], compute: Any) -> Any:
    """``compute()`` once per process for the same exact inputs; copies handed out.

    The design does not change between a sweep's runs (the plant varies, the design model does
    not), and a Riccati solution or a matrix exponential costs more than the rest of a short run's
    set-up.
    """
    if key not in _MEMO:
        if len(_MEMO) >= _MEMO_SIZE:
            _MEMO.clear()
        _MEMO[key] = compute()
    value = _MEMO[key]
    return tuple(v.copy() for v in value) if isinstance(value, tuple) else value.copy()


def linear_gain(dm: DesignModel, params: Mapping[str, Any]) -> np.ndarray:
    """The observer's linear injection gain L (4x2) by the chosen design."""
    if params["gain_design"] == "poles":
        poles = np.array(params["poles"], dtype=float)

        def placed() -> np.ndarray:
            from scipy.signal import place_poles  # 0.33 s to import: only for this design, not for every run

            return place_poles(dm.A_c.T, dm.C_bar.T, poles).gain_matrix.T

        return _memo(_key("poles", dm.A_c, dm.C_bar, poles), placed)
    Q = np.diag(np.array(params["process_noise"], dtype=float))
    R = np.diag(np.array(params["measurement_noise"], dtype=float))

    def kalman() -> np.ndarray:
        from scipy.linalg import solve_continuous_are  # SciPy's start-up only where a gain is designed

        P = solve_continuous_are(dm.A_c.T, dm.C_bar.T, Q, R)
        return P @ dm.C_bar.T @ np.linalg.inv(R)

    return _memo(_key("kalman", dm.A_c, dm.C_bar, Q, R), kalman)


def discretization(
    dm: DesignModel, L: np.ndarray, direction: np.ndarray, h_sub: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One sub-step of the observer's linear part with v, y and the injection held, exactly.

    Returns
    -------
    rows : ndarray (4 x 6)
        [Ad, Gw D]: the state's and the injection's (m, a 2-vector) effect on zbar.
    Gv : ndarray (4)
        The scaled input's.
    Gy : ndarray (4 x 2)
        The measurements'.
    """

    def exact() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        from scipy.linalg import expm  # SciPy's start-up only where the observer is discretized

        F = dm.A_c - L @ dm.C_bar
        G = np.column_stack([dm.B_c, L, np.eye(4)])
        M = np.zeros((11, 11))
        M[:4, :4] = F
        M[:4, 4:] = G
        E = expm(M * h_sub)
        # K_i = k_i D, so the injection K1 |e|^mu1 + K2 |e|^mu2 is D m with m a 2-vector: fold Gw D.
        return np.column_stack([E[:4, :4], E[:4, 7:] @ direction]), E[:4, 4], E[:4, 5:7]

    return _memo(_key("step", dm.A_c, dm.B_c, dm.C_bar, L, direction, float(h_sub)), exact)


class FixedTimeObserver(PythonSlave):
    """Fixed-time sliding-mode observer of the first-mode canonical state."""

    REPORTS = ("bounds.T_ftsmo",)
    INPUTS = (
        Variable("y1", "input", unit="rad", description="measured tip angle theta_t"),
        Variable("y2", "input", unit="rad", description="measured clamped-joint angle theta_c"),
        Variable("u", "input", unit="N.m", description="torque applied to the plant"),
    )
    OUTPUTS = (
        Variable("theta_hat", "output", unit="rad"),
        Variable("dtheta_hat", "output", unit="rad/s"),
        Variable("p1_hat", "output"),
        Variable("dp1_hat", "output"),
        Variable("z1_hat", "output", unit="rad", description="scaled canonical estimate (flat output)"),
        Variable("z2_hat", "output"),
        Variable("z3_hat", "output"),
        Variable("z4_hat", "output"),
        Variable("ey1", "output", unit="rad", feedthrough=True, description="output error of theta_t"),
        Variable("ey2", "output", unit="rad", feedthrough=True, description="output error of theta_c"),
        Variable("y1_hat", "output", unit="rad", description="estimated tip angle C_bar zbar (row 1)"),
        Variable("y2_hat", "output", unit="rad", description="estimated clamped-joint angle C_bar zbar (row 2)"),
    )
    PARAMETERS = {
        "model": Param(REQUIRED, "plant parameters of the design model (from the scenario's model section)", "any"),
        "gain_design": Param("kalman", "linear gain L: kalman or poles", "str", choices=("kalman", "poles")),
        "process_noise": Param(
            [1e2, 1e2, 1e2, 1e10], "kalman: intensities [q1..q4] on zbar1'..zbar4'", "floats", gt=0.0
        ),
        "measurement_noise": Param([1.0, 1e4], "kalman: intensities [r_t, r_c] of the output noise", "floats", gt=0.0),
        "poles": Param(
            [-30.0, -35.0, -40.0, -45.0], "poles: eigenvalues of A_c - L C_bar (1/s, distinct)", "floats", lt=0.0
        ),
        "k1": Param(1.0, "gain of the sub-linear injection, K1 = k1 L/||L||", gt=0.0),
        "k2": Param(1.0, "gain of the super-linear injection, K2 = k2 L/||L||", gt=0.0),
        "mu1": Param(0.5, "sub-linear exponent, 0 < mu1 < 1"),
        "mu2": Param(1.5, "super-linear exponent, mu2 > 1"),
        "e_clip": Param(1e3, "output error clip before the mu2 power (rad)", gt=0.0),
        "substeps": Param(1, "sub-steps per communication step", "int", ge=1),
        "initial": Param([0.0, 0.0, 0.0, 0.0], "initial estimate of [theta, dtheta, p1, dp1]", "floats"),
    }

    @classmethod
    def check_parameters(cls, params: Mapping[str, Any]) -> list[tuple[str, str]]:
        problems = super().check_parameters(params)
        if problems:
            return problems
        if not 0.0 < params["mu1"] < 1.0:
            problems.append(("mu1", f"expected 0 < mu1 < 1 (eq. 24), found {params['mu1']:g}"))
        if not params["mu2"] > 1.0:
            problems.append(("mu2", f"expected mu2 > 1 (eq. 24), found {params['mu2']:g}"))
        if len(params["process_noise"]) != 4:
            problems.append(("process_noise", f"expected 4 values [q1..q4], found {params['process_noise']}"))
        if len(params["measurement_noise"]) != 2:
            problems.append(("measurement_noise", f"expected 2 values [r_t, r_c], found {params['measurement_noise']}"))
        if len(params["poles"]) != 4 or len(set(params["poles"])) != 4:
            problems.append(("poles", f"expected 4 distinct negative poles, found {list(params['poles'])}"))
        if len(params["initial"]) != 4:
            problems.append(("initial", f"expected 4 values [theta, dtheta, p1, dp1], found {list(params['initial'])}"))
        return problems

    def configure(self, params: Mapping[str, Any]) -> None:
        dm = design_model(params["model"])
        self.dm = dm
        self.L = linear_gain(dm, params)
        direction = self.L / np.linalg.norm(self.L, 2)
        self.K1 = params["k1"] * direction
        self.K2 = params["k2"] * direction
        self._direction = direction
        self._C = [tuple(map(float, row)) for row in dm.C_bar]
        self._Ti = [tuple(map(float, row)) for row in np.linalg.inv(dm.T_bar)]
        self._h_sub: float | None = None
        # The injection's constants as one tuple: no dictionary lookups in update().
        self._injection = tuple(params[k] for k in ("substeps", "mu1", "mu2", "e_clip", "k1", "k2"))

    def _discretize(self, h_sub: float) -> None:
        """Exact sub-step of the linear part with v, y and the injection held (one matrix exponential)."""
        rows, Gv, Gy = discretization(self.dm, self.L, self._direction, h_sub)
        # Scalar rows: for 4 states, plain floats are several times faster than numpy calls.
        self._rows = [tuple(map(float, row)) for row in rows]
        self._Gv = tuple(map(float, Gv))
        self._Gy = [tuple(map(float, row)) for row in Gy]
        self._h_sub = h_sub

    def initialize(self, t0: float) -> None:
        self.z = [float(v) for v in self.dm.T_bar @ np.array(self.params["initial"], dtype=float)]

    def _errors(self, y0: float, y1: float) -> tuple[float, float]:
        """ey = y - C_bar zbar for the current estimate."""
        z0, z1, z2, z3 = self.z
        c0, c1 = self._C
        return (
            y0 - (c0[0] * z0 + c0[1] * z1 + c0[2] * z2 + c0[3] * z3),
            y1 - (c1[0] * z0 + c1[1] * z1 + c1[2] * z2 + c1[3] * z3),
        )

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        z = self.z
        psi = [r[0] * z[0] + r[1] * z[1] + r[2] * z[2] + r[3] * z[3] for r in self._Ti]
        c0, c1 = self._C
        y0_hat = c0[0] * z[0] + c0[1] * z[1] + c0[2] * z[2] + c0[3] * z[3]
        y1_hat = c1[0] * z[0] + c1[1] * z[1] + c1[2] * z[2] + c1[3] * z[3]
        return (*psi, *z, u[0] - y0_hat, u[1] - y1_hat, y0_hat, y1_hat)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        n, mu1, mu2, clip, k1, k2 = self._injection
        if self._h_sub is None or abs(self._h_sub - h / n) > 1e-15:
            self._discretize(h / n)
        y0, y1 = u[0], u[1]
        v = u[2] / self.dm.scale
        drive = [gv * v + gy[0] * y0 + gy[1] * y1 for gv, gy in zip(self._Gv, self._Gy)]
        for _ in range(n):
            ey0, ey1 = self._errors(y0, y1)
            c0, c1 = max(-clip, min(clip, ey0)), max(-clip, min(clip, ey1))
            m0 = k1 * signed_pow(ey0, mu1) + k2 * signed_pow(c0, mu2)
            m1 = k1 * signed_pow(ey1, mu1) + k2 * signed_pow(c1, mu2)
            z0, z1, z2, z3 = self.z
            self.z = [
                r[0] * z0 + r[1] * z1 + r[2] * z2 + r[3] * z3 + r[4] * m0 + r[5] * m1 + d
                for r, d in zip(self._rows, drive)
            ]

    def report(self) -> dict[str, dict[str, float]]:
        b = observer_bound(self.dm.C_bar, self.K1, self.K2, self.params["mu1"], self.params["mu2"])
        return {"bounds": {"T_ftsmo": b["T_ftsmo"]}, "observer_design": {"eps1": b["eps1"], "eps2": b["eps2"]}}
