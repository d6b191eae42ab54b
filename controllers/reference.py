"""The nested controller's loop on its design model in continuous time: the reference for every
fixed-step curve of the fixed-time study.

On the design model the controller cancels the drift exactly, so in the surfaces' own coordinates
the closed loop is a triangular system (eq. 11 solved for s_i', the reaching law for s3):

    s_i' = s_{i+1} - g_i(s_i),  i = 0, 1, 2,     g_i(x) = alpha_i x + kappa_i1 phi_eps(x) + kappa_i2 h(x)
    s3'  = -c1 |s3|^p sgn s3 - c2 |s3|^q sgn s3 - eta sat(s3 / width)

(with ``sign`` switching sat is replaced by its boundary layer of the same width: a discontinuous
right side has no classical solution to integrate). The error e and its derivatives follow from
s0..s3 and the derivatives of g_0, g_1; the tip error is C_bar[0] . e. Working in s rather than in
the plant's coordinates keeps every quantity relative to the error: from 1e20 rad nothing is
subtracted from 1e20 to find a millirad. Integrated by scipy's Radau (implicit, stiff, adaptive).

The same holds on a plant with more modes when the controller reads the plant's own rigid-body and
first-mode states (the fixed-time study's ``plant_states``): the modes are decoupled, so theta and
p1 move exactly as on the design model and the surfaces obey the same triangular system; every
further mode j is driven, open loop, by the torque the surfaces ask for,

    p_j'' + 2 zeta_j omega_j p_j' + omega_j^2 p_j = phi_j'(0) tau,   tau = T00 (f . zbar - Phi + ds3/dt)

and adds phi_j(l)/l p_j to the tip. Those modes ride along as extra states of the same integration.

With the observer in the loop (``plant_observer``) nothing decouples: :func:`observer_loop`
integrates the plant (every mode), the observer of eq. (24) in continuous time and the controller
acting on its estimates, both plant and observer relative to the set-point (theta - theta_d and
zbar_hat - zbar_d: the rigid body makes both rest there), so that Radau's tolerances act on the
errors and no rounding of theta_d reaches them. There the sub-linear powers |x|^a sgn x of the
reaching law and of the observer's injection, whose slope is unbounded at 0, are taken as
x (x^2 + delta^2)^((a - 1)/2) with delta = 1e-9 (scaled units): equal to within 1e-9 of x for
|x| >> delta, and Lipschitz, so that an implicit solver's Newton iteration converges where s3 and
the output errors cross zero. The same loop closes with the linear SMC of controllers/smc.py
(``law="linear"``), and with sgn replaced by sat(s / w) (``boundary_layer=w``): the smooth right
side whose limit as w goes to 0 is the ideal sliding motion that ``sign`` and ``implicit``
switching tend to as the step goes to 0.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from controllers.design_model import design_model
from controllers.nntsm import surface_gains
from controllers.surfaces import SurfaceGains, surfaces
from fmus.beam import PlantParameters


@dataclass(frozen=True)
class Law:
    """The reaching law of s3 (scaled units)."""

    c1: float
    p: float
    c2: float
    q: float
    eta: float
    width: float


def _g(x: float, k: int, gains: SurfaceGains) -> tuple[float, float, float]:
    """g_k(x), g_k'(x), g_k''(x) for the smooth terms x (x^2 + eps^2)^m."""
    value, d1, d2 = gains.alpha[k] * x, gains.alpha[k], 0.0
    u = x * x + gains.eps**2
    for kappa, gamma in ((gains.kappa1[k], gains.gamma1), (gains.kappa2[k], gains.gamma2)):
        m = 0.5 * (gamma - 1.0)
        value += kappa * x * u**m
        d1 += kappa * u ** (m - 1.0) * ((1.0 + 2.0 * m) * x * x + gains.eps**2)
        d2 += (
            kappa
            * 2.0
            * x
            * u ** (m - 2.0)
            * ((m - 1.0) * ((1.0 + 2.0 * m) * x * x + gains.eps**2) + (1.0 + 2.0 * m) * u)
        )
    return value, d1, d2


@dataclass(frozen=True)
class Modes:
    """The plant's modes beyond the design model's, driven by the torque (none: the design model)."""

    omega: np.ndarray
    zeta: np.ndarray
    dphi0: np.ndarray
    tip: np.ndarray  # phi_j(l) / l
    f23: tuple[float, float]  # the design model's f2, f3 (f0 = f1 = 0: the rigid body)
    scale: float  # T00: tau = T00 v


def _reach(s3: float, law: Law) -> float:
    """ds3/dt by the reaching law (scaled units)."""
    a3 = abs(s3)
    reach = math.copysign(law.c1 * a3**law.p + law.c2 * a3**law.q, s3) if s3 != 0.0 else 0.0
    return -reach - law.eta * max(-1.0, min(1.0, s3 / law.width))


def torque(s: np.ndarray, gains: SurfaceGains, law: Law, modes: Modes) -> float:
    """The controller's torque (N m) at the surfaces s0..s3: v = e'''' + f . zbar, e'''' = ds3/dt - Phi."""
    e = error_from_surfaces(s, gains)
    phi = surfaces((float(e[0]), float(e[1]), float(e[2]), float(e[3])), gains)[1]
    return modes.scale * (_reach(float(s[3]), law) - phi + modes.f23[0] * e[2] + modes.f23[1] * e[3])


def _rhs(t: float, s: np.ndarray, gains: SurfaceGains, law: Law, modes: Modes) -> np.ndarray:
    s0, s1, s2, s3 = s[:4]
    out = np.empty(len(s))
    out[:4] = (s1 - _g(s0, 0, gains)[0], s2 - _g(s1, 1, gains)[0], s3 - _g(s2, 2, gains)[0], _reach(s3, law))
    if len(modes.omega):
        tau = torque(s[:4], gains, law, modes)
        p, dp = s[4::2], s[5::2]
        out[4::2] = dp
        out[5::2] = -2.0 * modes.zeta * modes.omega * dp - modes.omega**2 * p + modes.dphi0 * tau
    return out


def _jac(t: float, s: np.ndarray, gains: SurfaceGains, law: Law, modes: Modes) -> np.ndarray:
    a3 = abs(s3 := s[3])
    J = np.zeros((4, 4))
    for i in range(3):
        J[i, i], J[i, i + 1] = -_g(s[i], i, gains)[1], 1.0
    J[3, 3] = -(law.c1 * law.p * a3 ** (law.p - 1.0) + law.c2 * law.q * a3 ** (law.q - 1.0)) if s3 != 0.0 else 0.0
    J[3, 3] -= law.eta / law.width if a3 < law.width else 0.0
    return J


def _sliding(t: float, s: np.ndarray, gains: SurfaceGains, law: Law, modes: Modes) -> float:
    return abs(s[3]) - SLIDING


_sliding.terminal = True  # type: ignore[attr-defined]

SLIDING = 1e-10
"""|s3| (scaled units) below which s3 is taken as 0: from there the reaching law needs at most
2 sqrt(1e-10) / c1 (7e-6 s for c1 = 3) to reach it, and on the design model s3 stays 0."""


def surfaces_from_error(e: np.ndarray, gains: SurfaceGains) -> np.ndarray:
    """s0..s3 of an error jet (e, e', e'', e''') by eq. (11)."""
    g0, d0, dd0 = _g(e[0], 0, gains)
    s1 = e[1] + g0
    ds1 = e[2] + d0 * e[1]  # s1'
    g1, d1, _ = _g(s1, 1, gains)
    s2 = ds1 + g1
    ds2 = e[3] + dd0 * e[1] ** 2 + d0 * e[2] + d1 * ds1  # s2'
    s3 = ds2 + _g(s2, 2, gains)[0]
    return np.array([e[0], s1, s2, s3])


def error_from_surfaces(s: np.ndarray, gains: SurfaceGains) -> np.ndarray:
    """(e, e', e'', e''') of the surfaces s0..s3 (the inverse of :func:`surfaces_from_error`)."""
    s0, s1, s2, _ = s
    g0, d0, dd0 = _g(s0, 0, gains)
    g1, d1, _ = _g(s1, 1, gains)
    e1 = s1 - g0
    ds1 = s2 - g1
    e2 = ds1 - d0 * e1
    ds2 = s[3] - _g(s2, 2, gains)[0]
    e3 = ds2 - dd0 * e1**2 - d0 * e2 - d1 * ds1
    return np.array([s0, e1, e2, e3])


def band_time(
    params: Mapping[str, Any],
    initial_error: float,
    band: float = 1e-3,
    stop: float = 60.0,
    rtol: float = 1e-10,
    plant: PlantParameters | None = None,
) -> dict[str, float]:
    """Time until the tip error stays inside ``band`` (rad), the link starting at rest
    ``initial_error`` rad from the set-point, in continuous time, on the controller's design model
    or on ``plant`` with the controller fed its true states.

    Parameters
    ----------
    params : mapping
        The controller's resolved parameters (a scenario's ``slaves.controller`` values).
    initial_error : float
        theta_d - theta(0), rad (> 0).
    band : float
        Absolute tip band (rad).
    stop : float
        End of the integration (s).
    rtol : float
        Relative tolerance of Radau (the absolute one is 1e-6 of the band).
    plant : PlantParameters, optional
        A plant whose rigid body and first mode are the design model's, with further modes (None:
        the design model itself).

    Returns
    -------
    dict
        ``abs_band_time`` (s; NaN if the tip is outside the band at ``stop``), ``steps`` (accepted
        Radau steps), ``final_tip_error`` (rad).

    Raises
    ------
    ValueError
        The exact high-power term, or a plant whose rigid body or first mode is not the design
        model's (its modes would not decouple from the surfaces).
    """
    if params["high_power"] != "smooth":
        raise ValueError(
            f"high_power: the continuous-time reference integrates the smooth high-power term, found "
            f"{params['high_power']!r}"
        )
    gains = surface_gains(params)
    law = Law(params["c1"], params["p"], params["c2"], params["q"], params["eta"], params["width"])
    dm = design_model(params["model"])
    modes = extra_modes(params["model"], plant, (float(dm.f[2]), float(dm.f[3])), dm.scale)
    # at rest, theta_d away: psi - psi_d = (-X, 0, 0, 0), e = T_bar (psi - psi_d)
    e0 = dm.T_bar @ np.array([-initial_error, 0.0, 0.0, 0.0])
    tip_row = np.asarray(dm.C_bar[0], dtype=float)
    # two phases: reaching (s3 -> 0, where |s3|^p is not Lipschitz: stopped at |s3| = SLIDING), then
    # sliding with s3 = 0, a smooth system
    pieces: list[tuple[np.ndarray, Any]] = []
    s_start = np.concatenate([surfaces_from_error(e0, gains), np.zeros(2 * len(modes.omega))])
    start, steps = 0.0, 0
    for events in (_sliding, None):
        if events is not None and abs(s_start[3]) <= SLIDING:
            continue
        if events is None:
            s_start = np.array([*s_start[:3], 0.0, *s_start[4:]])
        options: dict[str, Any] = {
            "method": "Radau",
            "jac": None if len(modes.omega) else _jac,  # with driven modes: finite differences
            "rtol": rtol,
            "atol": 1e-6 * band,
            "dense_output": True,
            "events": events,
            "args": (gains, law, modes),
        }
        sol = solve_ivp(_rhs, (start, stop), s_start, **options)
        if sol.status == -1:
            raise RuntimeError(f"Radau failed from {initial_error:g} rad: {sol.message}")
        dense = sol.sol
        if dense is None:  # dense_output=True always gives one
            raise RuntimeError("Radau returned no dense output")
        pieces.append((sol.t, dense))
        steps += len(sol.t) - 1
        start, s_start = float(sol.t[-1]), sol.y[:, -1]
        if start >= stop:
            break

    def tip_of(y: np.ndarray) -> Any:
        return tip_row @ error_from_surfaces(y[:4], gains) + modes.tip @ y[4::2]

    def tip_at(x: float) -> float:
        dense = next((f for ts, f in pieces if x <= ts[-1]), pieces[-1][1])
        return float(tip_of(dense(x)))

    # the last exit from the band, on the solver's steps and a 1 ms grid of the dense output
    grid = np.arange(0.0, stop, 1e-3)
    t_parts, tip_parts, lo_t = [], [], 0.0
    for ts, dense in pieces:
        tp = np.union1d(ts, grid[(grid >= lo_t) & (grid <= ts[-1])])
        t_parts.append(tp)
        tip_parts.append(tip_of(dense(tp)))
        lo_t = float(ts[-1])
    t, tip = np.concatenate(t_parts), np.concatenate(tip_parts)
    entered = last_entry(t, tip, band, tip_at)
    return {"abs_band_time": entered, "steps": float(steps), "final_tip_error": float(tip[-1])}


def extra_modes(
    design: PlantParameters, plant: PlantParameters | None, f23: tuple[float, float], scale: float
) -> Modes:
    """The modes of ``plant`` beyond the design model's first, checked to share its rigid body and first mode."""
    if plant is None:
        none = np.zeros(0)
        return Modes(none, none, none, none, f23, scale)
    ours = design.design_model
    pairs = [(ours.J_t, plant.J_t), (ours.zeta[0], plant.zeta[0])]
    pairs += [(getattr(ours.modes[0], k), getattr(plant.modes[0], k)) for k in ("omega", "dphi0", "phil")]
    if not all(math.isclose(a, b, rel_tol=1e-12) for a, b in pairs):
        raise ValueError(
            "plant: the continuous-time reference with true states needs the design model's J_t and first mode "
            "in the plant (then the further modes decouple from the surfaces); this plant differs"
        )
    extra = plant.modes[1:]
    return Modes(
        omega=np.array([m.omega for m in extra]),
        zeta=np.array(plant.zeta[1:]),
        dphi0=np.array([m.dphi0 for m in extra]),
        tip=np.array([m.phil / plant.l for m in extra]),
        f23=f23,
        scale=scale,
    )


DELTA = 1e-9
"""Below this |x| (scaled units) the sub-linear powers of the observer loop are smoothed (see above)."""


def _soft_pow(x: float, a: float) -> float:
    return x * (x * x + DELTA * DELTA) ** (0.5 * (a - 1.0))


class IntegrationError(RuntimeError):
    """Radau could not integrate the loop to its end: where it stopped and why."""

    def __init__(self, theta_d: float, reached: float, message: str) -> None:
        super().__init__(f"Radau failed towards {theta_d:g} rad at t = {reached:.6g} s: {message}")
        self.reached = reached


@dataclass(frozen=True)
class ObserverLoop:
    """A solved observer loop: the dense solution and how to read the signals of the scenario from it."""

    sol: Any
    tip_error: Any  # t -> theta_t - theta_d (rad)
    torque: Any  # t -> the controller's torque (N m)
    surface: Any  # t -> the sliding variable (s3, or the linear SMC's s; scaled units)


LAWS = ("nested", "linear")
"""The controllers :func:`observer_loop` closes the loop with: controllers.nntsm's nested one and
controllers.smc's linear SMC."""


def _switch_of(controller: Mapping[str, Any], boundary_layer: float | None) -> Any:
    """The smooth replacement of sgn: the controller's own (sat or tanh), or sat(s / boundary_layer)."""
    if boundary_layer is not None:
        if not boundary_layer > 0.0:
            raise ValueError(f"boundary_layer: expected a width > 0, found {boundary_layer!r}")
        width = float(boundary_layer)
        return lambda s: max(-1.0, min(1.0, s / width))
    if controller["switching"] not in ("sat", "tanh"):
        raise ValueError(
            "switching: the continuous-time loop needs a smooth right side (sat or tanh, or a boundary_layer "
            f"for sign and implicit), found {controller['switching']!r}"
        )
    width = float(controller["width"])
    if controller["switching"] == "tanh":
        return lambda s: math.tanh(s / width)
    return lambda s: max(-1.0, min(1.0, s / width))


def _nested_law(controller: Mapping[str, Any], boundary_layer: float | None) -> Any:
    """psi - psi_d -> (torque, s3) of the nested controller (sub-linear |s3|^p smoothed below DELTA)."""
    from controllers.nntsm import NestedTerminalSMC

    controller = NestedTerminalSMC.with_defaults(controller)
    if controller["high_power"] != "smooth":
        raise ValueError(f"high_power: the reference integrates the smooth term, found {controller['high_power']!r}")
    switch = _switch_of(controller, boundary_layer)
    gains = surface_gains(controller)
    c1, p, c2, q, eta = (float(controller[k]) for k in ("c1", "p", "c2", "q", "eta"))
    dm = design_model(controller["model"])
    T_c, f, scale = dm.T_bar, dm.f, dm.scale

    def law(err: np.ndarray) -> tuple[float, float]:
        e = T_c @ err  # f . zbar_d = 0 (the rigid body: f0 = 0), so f . zbar = f . e
        sv, phi = surfaces((float(e[0]), float(e[1]), float(e[2]), float(e[3])), gains)
        s3 = sv[3]
        reach = c1 * _soft_pow(s3, p) + c2 * math.copysign(abs(s3) ** q, s3)
        return scale * (float(f @ e) - phi - reach - eta * switch(s3)), s3

    return law, controller["tau_max"]


def _linear_law(controller: Mapping[str, Any], boundary_layer: float | None) -> Any:
    """psi - psi_d -> (torque, s) of the linear SMC: tau = -(c A psi + lam s + k sw(s)) / (c B)."""
    from controllers.design_model import one_mode_matrices
    from controllers.smc import LinearSMC, surface_vector

    controller = LinearSMC.with_defaults(controller)
    switch = _switch_of(controller, boundary_layer)
    A, B, _ = one_mode_matrices(controller["model"].design_model)
    c = surface_vector(controller)
    cA, cB, lam, k = c @ A, float(c @ B), float(controller["lam"]), float(controller["k"])

    def law(err: np.ndarray) -> tuple[float, float]:
        s = float(c @ err)  # A psi_d = 0: c A psi = c A (psi - psi_d)
        return -(float(cA @ err) + lam * s + k * switch(s)) / cB, s

    return law, controller["tau_max"]


def observer_loop(
    controller: Mapping[str, Any],
    observer: Mapping[str, Any],
    plant: PlantParameters,
    theta_d: float,
    stop: float,
    rtol: float = 1e-8,
    atol: float = 1e-9,
    disturbance: Any = None,
    law: str = "nested",
    boundary_layer: float | None = None,
) -> ObserverLoop:
    """The paper's loop in continuous time: the plant (every mode) at rest at 0, the observer of
    eq. (24) from its ``initial`` estimate, the controller on the estimates, and a matched
    disturbance torque ``disturbance(t)`` (N m) on the plant only, as plant.tau_d.

    The plant and the observer are integrated relative to the set-point (theta - theta_d and
    zbar_hat - zbar_d; the rigid body makes both equilibria at rest), so that the tolerances and
    the smoothing of the sub-linear powers act on the errors, not on theta_d.

    Parameters
    ----------
    controller, observer : mapping
        The parameters of the scenario's controller and fixed-time observer.
    plant : PlantParameters
        The plant (every mode is integrated).
    theta_d : float
        The set-point (rad); the plant starts at rest at 0.
    stop : float
        End of the integration (s).
    rtol, atol : float
        Radau's tolerances.
    disturbance : callable, optional
        t -> the matched disturbance torque (N m).
    law : {"nested", "linear"}
        The controller: controllers.nntsm's nested one or controllers.smc's linear SMC.
    boundary_layer : float, optional
        Replace sgn by sat(s / boundary_layer), whatever the controller's switching: the smooth
        right side whose limit as the width goes to 0 is the sliding motion of ``sign`` and
        ``implicit``. None: the controller's own switching, which must be ``sat`` or ``tanh``.

    Raises
    ------
    ValueError
        The exact high-power term, a switching without a smooth right side and no boundary
        layer, or an unknown law.
    IntegrationError
        Radau could not go on (a RuntimeError; ``reached`` is the time it stopped at).
    """
    from controllers.observer import FixedTimeObserver, linear_gain

    if law not in LAWS:
        raise ValueError(f"law: expected one of {', '.join(LAWS)}, found {law!r}")
    control, tau_max = (_nested_law if law == "nested" else _linear_law)(controller, boundary_layer)
    observer = FixedTimeObserver.with_defaults(observer)
    dmo = design_model(observer["model"])
    L = linear_gain(dmo, observer)
    direction = L / np.linalg.norm(L, 2)
    k1, k2, mu1, mu2, clip = (observer[k] for k in ("k1", "k2", "mu1", "mu2", "e_clip"))
    n = plant.n_modes
    omega = np.array([m.omega for m in plant.modes])
    zeta = np.array(plant.zeta)
    dphi0 = np.array([m.dphi0 for m in plant.modes])
    tip_gain = np.array([m.phil / plant.l for m in plant.modes])
    Ti_o, A_o, B_o, C_o = np.linalg.inv(dmo.T_bar), dmo.A_c, dmo.B_c / dmo.scale, dmo.C_bar

    def torque_of(z_rel: np.ndarray) -> tuple[float, float]:
        tau, s = control(Ti_o @ z_rel)  # psi_hat - psi_d (T_bar^-1 zbar_d = psi_d)
        return (max(-tau_max, min(tau_max, tau)) if tau_max > 0.0 else tau), s

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        p, dp, z = x[2 : 2 + 2 * n : 2], x[3 : 2 + 2 * n : 2], x[2 + 2 * n :]
        tau = torque_of(z)[0]
        applied = tau + (disturbance(t) if disturbance is not None else 0.0)
        # y - C_bar zbar_hat, both relative to theta_d (C_bar zbar_d = [theta_d, theta_d])
        ey = np.array([x[0] + tip_gain @ p, x[0] + dphi0 @ p]) - C_o @ z
        m = [k1 * _soft_pow(float(e), mu1) + k2 * math.copysign(min(abs(float(e)), clip) ** mu2, e) for e in ey]
        out = np.empty(len(x))
        out[0], out[1] = x[1], applied / plant.J_t
        out[2 : 2 + 2 * n : 2] = dp
        out[3 : 2 + 2 * n : 2] = -2.0 * zeta * omega * dp - omega**2 * p + dphi0 * applied
        out[2 + 2 * n :] = A_o @ z + B_o * tau + L @ ey + direction @ np.array(m)  # A_c zbar_d = 0
        return out

    x0 = np.zeros(6 + 2 * n)
    x0[0] = -theta_d
    x0[2 + 2 * n :] = dmo.T_bar @ (np.array(observer["initial"], dtype=float) - np.array([theta_d, 0.0, 0.0, 0.0]))
    sol = solve_ivp(rhs, (0.0, stop), x0, method="Radau", rtol=rtol, atol=atol, dense_output=True)
    if sol.status == -1 or sol.sol is None:
        raise IntegrationError(theta_d, float(sol.t[-1]), str(sol.message))
    dense = sol.sol

    def tip_error(t: Any) -> Any:
        y = dense(t)
        return y[0] + tip_gain @ y[2 : 2 + 2 * n : 2]

    def along(t: np.ndarray, which: int) -> np.ndarray:
        z = dense(t)[2 + 2 * n :]
        return np.array([torque_of(z[:, k])[which] for k in range(z.shape[1])])

    return ObserverLoop(sol, tip_error, lambda t: along(np.atleast_1d(t), 0), lambda t: along(np.atleast_1d(t), 1))


def observer_band_time(
    controller: Mapping[str, Any],
    observer: Mapping[str, Any],
    plant: PlantParameters,
    initial_error: float,
    band: float = 1e-3,
    stop: float = 60.0,
    rtol: float = 1e-9,
) -> dict[str, float]:
    """Time until the tip error stays inside ``band`` (rad) in continuous time, the plant starting
    at rest ``initial_error`` rad from the set-point and the observer at its ``initial`` estimate,
    the controller acting on the estimates (:func:`observer_loop`).

    Parameters
    ----------
    controller, observer : mapping
        The resolved parameters of the scenario's nested controller and fixed-time observer.
    plant : PlantParameters
        The plant (every mode is integrated).
    initial_error : float
        theta_d - theta(0), rad (> 0).
    band, stop : float
        Absolute tip band (rad) and end of the integration (s).
    rtol : float
        Relative tolerance of Radau (the absolute one is 1e-6 of the band). At 1e-8 the time from
        1e3 rad is off in the second decimal; 1e-9 and 1e-10 agree to 7e-4 s over the fixed-time grid.

    Returns
    -------
    dict
        ``abs_band_time`` (s; NaN if the tip is outside the band at ``stop``), ``steps`` (accepted
        Radau steps), ``final_tip_error`` (rad).
    """
    loop = observer_loop(controller, observer, plant, initial_error, stop, rtol=rtol, atol=1e-6 * band)
    t = np.union1d(loop.sol.t, np.arange(0.0, stop, 1e-3))
    entered = last_entry(t, loop.tip_error(t), band, lambda x: float(loop.tip_error(x)))
    return {
        "abs_band_time": entered,
        "steps": float(len(loop.sol.t) - 1),
        "final_tip_error": float(loop.tip_error(stop)),
    }


def last_entry(t: np.ndarray, tip: np.ndarray, band: float, tip_at: Any) -> float:
    """The time the tip last enters |tip| <= band on the samples (t, tip), refined by bisection on
    ``tip_at`` (a dense output); NaN if it is outside at the last sample, 0 if never outside."""
    outside = np.flatnonzero(np.abs(tip) > band)
    if len(outside) and outside[-1] == len(t) - 1:
        return math.nan
    if not len(outside):
        return 0.0
    k = outside[-1]  # crossing between t[k] and t[k+1]
    lo, hi = float(t[k]), float(t[k + 1])
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if abs(tip_at(mid)) > band:
            lo = mid
        else:
            hi = mid
    return hi
