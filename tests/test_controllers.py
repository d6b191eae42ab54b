"""The paper's controller and observer: transformation, jets, surfaces, switching, observer, acceptance."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from decimal import Decimal, localcontext
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

from controllers.design_model import design_model, one_mode_matrices
from controllers.jets import compose, mul, power_derivatives, signed_power, smooth_power
from controllers.nntsm import NestedTerminalSMC
from controllers.observer import FixedTimeObserver
from controllers.smc import LinearSMC
from controllers.surfaces import SurfaceGains, surfaces
from controllers.switching import (
    SwitchingInputError,
    SwitchingOverflowError,
    implicit_reaching,
    implicit_reaching_law,
    signed_pow,
    switch,
)
from fmus.presets import preset
from orchestrator.cli import main

ROOT = Path(__file__).resolve().parents[1]
PAPER = preset("paper", 1)
GAINS = SurfaceGains(
    alpha=(1.0, 1.0, 1.0), kappa1=(1.0, 1.0, 1.0), kappa2=(0.5, 0.5, 0.5), gamma1=0.6, gamma2=1.3, eps=0.01
)


# ---------------------------------------------------------------- transformation
@pytest.mark.parametrize("name", ["paper", "physical"])
def test_canonical_form_structure(name):
    dm = design_model(preset(name, 1))
    np.testing.assert_array_equal(dm.A_c[:3], np.eye(4)[1:])
    np.testing.assert_allclose(dm.T @ dm.A @ np.linalg.inv(dm.T), dm.A_c, atol=1e-9 * np.abs(dm.A_c).max())
    np.testing.assert_allclose(dm.T @ dm.B, dm.B_c, atol=1e-12)
    np.testing.assert_allclose(dm.C_c, dm.C @ np.linalg.inv(dm.T))
    m, zeta = preset(name, 1).modes[0], preset(name, 1).zeta[0]
    # characteristic polynomial s^2 (s^2 + 2 zeta w s + w^2)
    np.testing.assert_allclose(dm.f, [0.0, 0.0, m.omega**2, 2 * zeta * m.omega], atol=1e-9)
    assert abs(np.linalg.det(dm.T)) > 0 and np.linalg.cond(dm.T_bar) < 1e6


def test_scaled_coordinates_are_the_flat_output_in_radians():
    dm = design_model(PAPER)
    assert dm.scale == pytest.approx(4.0e-4, rel=0.01)  # T[0, 0], the notes' 4e-4
    assert dm.T_bar[0, 0] == 1.0
    assert abs(dm.T_bar[0, 1]) < 2e-3 and abs(dm.T_bar[0, 3]) < 2e-3  # damping adds small rate terms
    # undamped: zbar1 = theta + c p1 exactly, with c = -1/(J_t dphi1(0))
    undamped = design_model(PAPER.with_damping(0.0))
    np.testing.assert_allclose(
        undamped.T_bar[0], [1.0, 0.0, -1.0 / (PAPER.J_t * PAPER.modes[0].dphi0), 0.0], rtol=1e-9, atol=1e-12
    )
    # a chain of four integrators from the torque: T_bar[0] A^k B = 0 for k < 3, 1/T00 for k = 3
    row = dm.T_bar[0]
    for k in range(3):
        assert abs(row @ np.linalg.matrix_power(dm.A, k) @ dm.B) < 1e-9
    assert row @ np.linalg.matrix_power(dm.A, 3) @ dm.B == pytest.approx(1.0 / dm.scale)


def test_desired_state_in_canonical_coordinates():
    dm = design_model(PAPER)
    zd = dm.z_desired(math.pi / 4)
    np.testing.assert_allclose(zd, dm.T_bar @ [math.pi / 4, 0, 0, 0])
    np.testing.assert_allclose(zd, [math.pi / 4, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(dm.to_physical(zd), [math.pi / 4, 0, 0, 0], atol=1e-12)


# ---------------------------------------------------------------- jets
def test_jet_product_and_composition_are_exact():
    # x(t) = 1 + 2t + t^3 at t = 0.5: x = 2.125, x' = 2.75, x'' = 3, x''' = 6
    x = (2.125, 2.75, 3.0, 6.0)
    y = (math.sin(0.5), math.cos(0.5), -math.sin(0.5), -math.cos(0.5))
    xy = mul(x, y)
    assert xy[2] == pytest.approx(x[2] * y[0] + 2 * x[1] * y[1] + x[0] * y[2])
    # d^3/dt^3 exp(x(t)) = e^x (x'^3 + 3 x' x'' + x''')
    ex = compose(x, [math.exp(x[0])] * 4)
    assert ex[3] == pytest.approx(math.exp(2.125) * (2.75**3 + 3 * 2.75 * 3.0 + 6.0), rel=1e-14)
    assert power_derivatives(4.0, 0.5, 3) == pytest.approx([2.0, 0.25, -1 / 32])


@pytest.mark.parametrize("gamma", [0.6, 1.3, 3.5])
def test_power_jets_match_finite_differences(gamma):
    def path(t):  # a smooth path through zero and back
        return 0.02 * math.sin(3.0 * t) - 0.004

    t0, h = 0.37, 1e-3
    jet = (path(t0), 0.06 * math.cos(3 * t0), -0.18 * math.sin(3 * t0), -0.54 * math.cos(3 * t0))
    for fn, g in ((lambda v: v * (v * v + 1e-4) ** ((gamma - 1) / 2), lambda j: smooth_power(j, gamma, 0.01)),):
        vals = [fn(path(t0 + k * h)) for k in range(-3, 4)]
        d1 = (vals[1] - 8 * vals[2] + 8 * vals[4] - vals[5]) / (12 * h)
        d2 = (-vals[1] + 16 * vals[2] - 30 * vals[3] + 16 * vals[4] - vals[5]) / (12 * h * h)
        d3 = (vals[0] - 8 * vals[1] + 13 * vals[2] - 13 * vals[4] + 8 * vals[5] - vals[6]) / (8 * h**3)
        exact = g(jet)
        assert exact[0] == pytest.approx(vals[3], rel=1e-14)
        np.testing.assert_allclose(exact[1:], [d1, d2, d3], rtol=2e-4)


def test_exact_high_power_is_refused_where_its_derivative_is_unbounded():
    with pytest.raises(ValueError, match=r"no bounded derivative of order 3 at 0"):
        signed_power((0.0, 1.0, 0.0, 0.0), 1.5)
    assert signed_power((0.0, 1.0, 0.0, 0.0), 3.0) == (0.0, 0.0, 0.0, 6.0)  # d^3/dt^3 t^3 = 6


def test_phi_eps_bounds_hold_as_upper_bounds_only():
    """x phi_eps(x) <= min(eps^(g-1) x^2, |x|^(g+1)) for all x; the paper's lower bound (15) fails."""
    g, eps = 0.6, 0.01
    x = np.concatenate([-np.logspace(-5, 1, 50), np.logspace(-5, 1, 50)])
    xphi = x * x * (x * x + eps * eps) ** ((g - 1) / 2)
    assert np.all(xphi <= eps ** (g - 1) * x * x * (1 + 1e-12))
    assert np.all(xphi <= np.abs(x) ** (g + 1) * (1 + 1e-12))
    # the paper's eps^(g-1) x^2 <= x phi_eps(x) is false away from 0, e.g. at x = 10 eps:
    assert 0.1 * 0.1 * (0.01 + 1e-4) ** ((g - 1) / 2) < eps ** (g - 1) * 0.1**2


# ---------------------------------------------------------------- surfaces and Phi
def test_first_surface_by_hand():
    s, _ = surfaces((0.3, 0.0, 0.0, 0.0), GAINS)
    phi = 0.3 * (0.09 + 1e-4) ** ((0.6 - 1) / 2)
    high = 0.3 * (0.09 + 1e-4) ** ((1.3 - 1) / 2)
    assert s[0] == 0.3
    assert s[1] == pytest.approx(1.0 * 0.3 + 1.0 * phi + 0.5 * high, rel=1e-14)


@pytest.mark.slow
def test_phi_matches_finite_differences_along_a_simulated_trajectory():
    """One-mode plant under the controller (state feedback). Inside each zero-order-hold interval the
    trajectory is smooth and known exactly, so ds3/dt = e'''' + Phi can be checked by differences."""
    dm = design_model(PAPER)
    A, B, _ = one_mode_matrices(PAPER)
    h = 1e-3
    ctrl = NestedTerminalSMC("c")
    ctrl.setup(0.0, {"model": PAPER})
    ctrl.bind(["theta", "dtheta", "p1", "dp1", "theta_d"], ["tau", "s3", "Phi"])
    M = np.zeros((5, 5))
    M[:4, :4], M[:4, 4] = A, B

    def flow(x, u, tau):
        """State after tau with the torque u held; tau < 0 runs the exact solution backwards."""
        E = expm(M * tau)
        return E[:4, :4] @ x + E[:4, 4] * u

    def s3_at(x):
        e = dm.T_bar @ x - dm.z_desired(math.pi / 4)
        return surfaces(tuple(e), ctrl.gains)[0][3]

    x = np.zeros(4)
    checked = 0
    for k in range(3000):
        ctrl.set_inputs([*x, math.pi / 4])
        u = ctrl.get_outputs()[0]
        if k in (5, 200, 700, 1500, 2900):
            mid, d = flow(x, u, h / 2), 2e-5  # the middle of the hold interval, away from its jumps
            s = [s3_at(flow(mid, u, j * d)) for j in (-2, -1, 1, 2)]
            fd = (s[0] - 8 * s[1] + 8 * s[2] - s[3]) / (12 * d)
            e = tuple(dm.T_bar @ mid - dm.z_desired(math.pi / 4))
            e4 = -dm.f @ (dm.T_bar @ mid) + u / dm.scale  # zbar4' of the design model
            _, Phi = surfaces(e, ctrl.gains)
            assert e4 + Phi == pytest.approx(fd, rel=1e-6, abs=1e-8), f"t = {k * h}"
            checked += 1
        x = flow(x, u, h)
    assert checked == 5
    assert abs(x[0] - math.pi / 4) < 0.02 * math.pi / 4  # and the loop did regulate, to the 2 % band


# ---------------------------------------------------------------- switching
def test_switching_functions():
    assert switch("sign", 0.3) == 1.0 and switch("sign", -1e-9) == -1.0 and switch("sign", 0.0) == 0.0
    assert switch("sat", 0.01, width=0.05) == pytest.approx(0.2) and switch("sat", 1.0, width=0.05) == 1.0
    assert switch("tanh", 0.05, width=0.05) == pytest.approx(math.tanh(1.0))
    with pytest.raises(ValueError, match=r"implicit switching is solved with the reaching law"):
        switch("implicit", 1.0)
    assert signed_pow(-8.0, 1 / 3) == pytest.approx(-2.0) and signed_pow(0.0, 0.5) == 0.0
    with pytest.raises(ValueError, match=r"unknown switching function 'bang': expected one of sign, sat"):
        switch("bang", 1.0)


def test_implicit_discretization_stops_chattering():
    """s' = -K sgn(s) with period h: explicit sign chatters with amplitude hK, implicit lands on 0."""
    h, K = 1e-3, 2.0
    explicit, implicit = [0.0105], [0.0105]
    for _ in range(40):
        explicit.append(explicit[-1] - h * K * switch("sign", explicit[-1]))
        x, sigma = implicit_reaching(implicit[-1], h, K)
        assert x == implicit[-1] - h * K * sigma
        implicit.append(x)
    assert implicit[-1] == 0.0 and all(v == 0.0 for v in implicit[10:])
    tail = np.abs(np.diff(explicit[10:]))
    assert np.all(tail == pytest.approx(h * K))  # switches every step


def test_implicit_reaching_satisfies_its_inclusion_on_random_inputs():
    """x + h (lam x + c1 |x|^p sgn x + c2 |x|^q sgn x) + h K sigma = s with sigma in Sgn(x)."""
    rng = np.random.default_rng(7)
    for _ in range(2000):
        s = float(rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(-8, 4))
        h, K = 10.0 ** rng.uniform(-4, -2), float(rng.uniform(0.0, 50.0))
        lam, c1, c2 = (float(v) for v in rng.uniform(0.0, 20.0, 3))
        p, q = float(rng.uniform(0.1, 0.95)), float(rng.uniform(1.05, 3.0))
        x, sigma = implicit_reaching(s, h, K, lam, c1, p, c2, q)
        if x == 0.0:
            assert -1.0 <= sigma <= 1.0 and abs(s) <= h * K
        else:
            assert sigma == math.copysign(1.0, x) and math.copysign(1.0, x) == math.copysign(1.0, s)
        residual = x + h * (lam * x + c1 * signed_pow(x, p) + c2 * signed_pow(x, q)) + h * K * sigma - s
        assert abs(residual) <= 1e-12 * max(abs(s), 1.0), (s, h, K, lam, c1, p, c2, q, x, residual)
    # no switching gain: the power-law terms alone, still exact; and x never overshoots 0
    x, sigma = implicit_reaching(1e-6, 1e-3, 0.0, 0.0, 3.0, 0.5)
    assert 0.0 < x < 1e-6 and sigma == 1.0
    assert x + 1e-3 * 3.0 * math.sqrt(x) == pytest.approx(1e-6, rel=1e-12)


def _decimal_residual(x: float, power: float, s: float, h: float, K: float, lam: float, c1, p, c2, q):
    """The inclusion's residual at x and the power terms' error, both relative, in 60-digit decimals."""
    with localcontext() as ctx:
        ctx.prec = 60
        X, D = Decimal(abs(x)), Decimal
        r = D(abs(s)) - D(h) * D(K)
        terms = D(c1) * X ** D(p) + D(c2) * X ** D(q) if X > 0 else D(0)
        residual = X * (1 + D(h) * D(lam)) + D(h) * terms - r
        power_error = abs(D(abs(power)) - terms) / terms if X > 0 else D(0)
        return float(abs(residual) / D(abs(s))), float(power_error)


def test_implicit_reaching_is_exact_on_the_extreme_corner():
    """Roots from 1e-300 to 1e300: small p with h c1 >> |s| (roots far below 1e-55), huge s with q = 3."""
    rng = np.random.default_rng(24)
    worst_residual = worst_power = 0.0
    for _ in range(1000):
        s = float(rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(-300, 300))
        h, K = 10.0 ** rng.uniform(-6, 0), float(rng.uniform(0.0, 50.0) * 10.0 ** rng.uniform(-300, 0))
        lam, c1, c2 = (float(10.0**v) for v in rng.uniform(-3, 6, 3))
        p, q = float(rng.uniform(0.01, 0.99)), float(rng.uniform(1.01, 3.0))
        try:
            x, sigma, power = implicit_reaching_law(s, h, K, lam, c1, p, c2, q)
        except SwitchingOverflowError:  # c2 |x|^q itself beyond a double: checked below
            continue
        if abs(s) <= h * K:
            assert x == 0.0 and -1.0 <= sigma <= 1.0
            continue
        assert sigma == math.copysign(1.0, s) and math.copysign(1.0, power) == sigma
        if abs(x) < sys.float_info.min:  # the root is a subnormal or below: the power terms carry the equation
            assert h * abs(power) + abs(x) * (1.0 + h * lam) == pytest.approx(abs(s) - h * K, rel=1e-15)
            continue
        assert math.copysign(1.0, x) == sigma
        residual, power_error = _decimal_residual(x, power, s, h, K, lam, c1, p, c2, q)
        worst_residual, worst_power = max(worst_residual, residual), max(worst_power, power_error)
    assert worst_residual <= 1e-14 and worst_power <= 1e-14, (worst_residual, worst_power)
    # the corner that used to stop at the iteration cap: root 2.5e-301 from s = 1e-7, h c1 = 1e3, p = 0.1
    x, _, power = implicit_reaching_law(1e-7, 1e-3, 0.0, 0.0, 1e6, 0.1)
    assert x == pytest.approx((1e-10) ** 10, rel=1e-13) and power == pytest.approx(1e-4, rel=1e-15)
    x, sigma = implicit_reaching(-1e300, 1e-3, 1.0, 0.0, 1.0, 0.5, 1.0, 3.0)
    assert x == pytest.approx(-1e101, rel=1e-14) and sigma == -1.0


@pytest.mark.parametrize(
    ("args", "error", "match"),
    [
        ((math.nan, 1e-3, 1.0), SwitchingInputError, r"implicit switching: s = nan: expected a finite number"),
        ((math.inf, 1e-3, 1.0), SwitchingInputError, r"s = inf: expected a finite number"),
        ((1.0, 0.0, 1.0), SwitchingInputError, r"h = 0\.0: expected a finite number > 0"),
        ((1.0, 1e-3, -1.0), SwitchingInputError, r"K = -1\.0: expected a finite number >= 0"),
        ((1.0, 1e-3, 1.0, 0.0, math.nan), SwitchingInputError, r"c1 = nan: expected a finite number >= 0"),
        ((1.0, 1e-3, 1.0, 0.0, 1.0, 0.0), SwitchingInputError, r"p = 0\.0: expected a finite number > 0"),
        (
            (1e308, 1e-6, 0.0, 0.0, 1.0, 0.5, 1e6, 3.0),
            SwitchingOverflowError,
            r"the reaching law at \|x\| = 4\.64159e\+102 is e\^723\.0\d*, beyond the largest double",
        ),
    ],
)
def test_implicit_reaching_names_nan_and_overflow(args, error, match):
    with pytest.raises(error, match=match):
        implicit_reaching_law(*args)


def test_controller_chattering_by_switching_function(tmp_path):
    """Total variation of the torque: sign chatters, the boundary layer and the implicit scheme do not."""
    tv = {}
    for kind in ("sign", "sat", "implicit"):
        out = tmp_path / kind
        code = main(
            [
                "run",
                str(ROOT / "scenarios/paper_regulation.yaml"),
                "--out",
                str(out),
                "--no-plots",
                "--quiet",
                "--set",
                f"slaves.controller.parameters.switching={kind}",
                "--set",
                "slaves.controller.parameters.eta=2.0",
                "--set",
                "time.stop=4.0",
            ]
        )
        assert code == 0
        tv[kind] = json.loads((out / "metrics.json").read_text())["variants"]["main"]["control"]["total_variation"]
    assert tv["sign"] > 5 * tv["sat"]
    assert tv["sign"] > 5 * tv["implicit"]


# ---------------------------------------------------------------- parameter validation
@pytest.mark.parametrize(
    ("cls", "given", "message"),
    [
        (NestedTerminalSMC, {"gamma1": 1.0}, r"gamma1: expected 0 < gamma1 < 1 \(Definition 1\), found 1"),
        (NestedTerminalSMC, {"gamma2": 1.0}, r"gamma2: expected gamma2 > 1"),
        (NestedTerminalSMC, {"p": 0.0}, r"p: expected 0 < p < 1"),
        (NestedTerminalSMC, {"q": 1.0}, r"q: expected q > 1"),
        (NestedTerminalSMC, {"eta": 0.1, "disturbance_bound": 0.1}, r"eta: expected eta > disturbance_bound = 0.1"),
        (NestedTerminalSMC, {"alpha": [1.0, 0.0, 1.0]}, r"alpha: element 0.0: expected a value > 0"),
        (NestedTerminalSMC, {"c1": -1.0}, r"c1: expected a value > 0, found -1.0"),
        (FixedTimeObserver, {"mu1": 1.2}, r"mu1: expected 0 < mu1 < 1"),
        (FixedTimeObserver, {"mu2": 0.5}, r"mu2: expected mu2 > 1"),
        (FixedTimeObserver, {"k1": 0.0}, r"k1: expected a value > 0"),
        (FixedTimeObserver, {"poles": [-1.0, -1.0, -2.0, -3.0], "gain_design": "poles"}, r"poles: expected 4 distinct"),
        (LinearSMC, {"poles": [-1.0, -2.0]}, r"poles: expected 3 poles"),
        (NestedTerminalSMC, {"alpah": [1.0]}, r"NestedTerminalSMC has no parameter alpah"),
    ],
)
def test_theorem_conditions_are_enforced(cls, given, message):
    with pytest.raises(ValueError, match=message):
        cls.resolve_parameters({"model": PAPER, **given})


def test_bounds_from_the_gains():
    ctrl = NestedTerminalSMC("c")
    ctrl.setup(0.0, {"model": PAPER})
    b = ctrl.report()["bounds"]
    assert b["T0"] == pytest.approx(1 / (1.0 * 0.4) + 1 / (0.5 * 0.3))  # defaults kappa 1/0.5, gammas 0.6/1.3
    assert b["T3"] == pytest.approx(1 / (3.0 * 0.5) + 1 / (0.5 * 0.5))
    assert b["T_ctrl"] == pytest.approx(3 * b["T0"] + b["T3"])
    obs = FixedTimeObserver("o")
    obs.setup(0.0, {"model": PAPER})
    eps1 = np.linalg.norm(obs.dm.C_bar, 2) * np.linalg.norm(obs.K1, 2)
    assert obs.report()["bounds"]["T_ftsmo"] == pytest.approx(2 / (eps1 * 0.5) + 2 / (eps1 * 0.5))


# ---------------------------------------------------------------- observer convergence
def _observer_run(tmp_path, name, modes, initial):
    out = tmp_path / name
    code = main(
        [
            "run",
            str(ROOT / "tests/data/observer_alongside.yaml"),
            "--out",
            str(out),
            "--no-plots",
            "--quiet",
            "--set",
            f"model.modes={modes}",
            "--set",
            f"slaves.observer.parameters.initial={initial}",
        ]
    )
    assert code == 0
    return json.loads((out / "metrics.json").read_text())["variants"]["main"], out


@pytest.mark.parametrize(
    "initial",
    ["[0.0785, 0, 0, 0]", "[0.785, 0, 0, 0]", "[7.85, 0, 0, 0]", "[78.5, 0, 0, 0]", "[-78.5, 5.0, 0.1, -2.0]"],
)
def test_observer_converges_within_its_bound_from_any_initial_error(tmp_path, initial):
    """On the design model (one mode), from 0.1x to 100x the set-point: inside T_FTSMO of eq. (32)."""
    m, _ = _observer_run(tmp_path, "run", 1, initial)
    t_conv, bound = m["observer"]["convergence_time"], m["bounds"]["T_ftsmo"]
    assert t_conv is not None and t_conv <= bound, (t_conv, bound)
    assert m["observer"]["rms_error"] < 0.01


def test_observer_initial_error_decays_on_the_two_mode_plant(tmp_path):
    """With the unmodelled second mode the estimate keeps a bias; the part due to a 100x initial error
    (difference to a run started without error) still dies out within T_FTSMO."""
    from orchestrator.results.metrics import first_time_inside
    from orchestrator.results.recorder import read_csv

    m_bad, out_bad = _observer_run(tmp_path, "bad", 2, "[78.5, 0, 0, 0]")
    _, out_good = _observer_run(tmp_path, "good", 2, "[0, 0, 0, 0]")
    header, bad = read_csv(out_bad / "results.csv")
    _, good = read_csv(out_good / "results.csv")
    cols = [header.index(f"observer.{n}") for n in ("theta_hat", "dtheta_hat", "p1_hat", "dp1_hat")]
    truth = [header.index(f"plant.{n}") for n in ("theta", "dtheta", "p1", "dp1")]
    scale = np.max(np.abs(good[:, truth]), axis=0)
    diff = np.max(np.abs(bad[:, cols] - good[:, cols]) / scale, axis=1)
    assert diff[0] > 50
    assert first_time_inside(bad[:, 0], diff <= 0.02) <= m_bad["bounds"]["T_ftsmo"]


# ---------------------------------------------------------------- the paper's results
@pytest.mark.slow
def test_paper_comparison_reproduces_the_paper(tmp_path):
    out = tmp_path / "cmp"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "orchestrator",
            "run",
            str(ROOT / "scenarios/paper_comparison.yaml"),
            "--out",
            str(out),
            "--quiet",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    v = json.loads((out / "metrics.json").read_text())["variants"]
    tip = v["proposed"]["tip"]
    assert tip["settling_time"] <= 3.0
    assert tip["overshoot_pct"] <= 2.0
    assert tip["steady_state_rms"] <= 1e-3
    for key, paper in (("ise", 0.651), ("iae", 1.165), ("itse", 0.462), ("itae", 1.088)):
        assert abs(tip[key] / paper - 1) <= 0.25, (key, tip[key])
    pd_settling = v["pd"]["tip"]["settling_time"]
    assert pd_settling is None or pd_settling > tip["settling_time"]  # None: never settles
    assert v["smc"]["tip"]["overshoot_pct"] > tip["overshoot_pct"]
    assert v["proposed"]["bounds"]["T_ftsmo"] < v["proposed"]["bounds"]["T_ctrl"]  # eq. (34)
    for name in ("compare_outputs.png", "compare_control.png", "proposed/results.csv", "pd/results.mat"):
        assert (out / name).exists()


@pytest.mark.slow
def test_physical_preset_tip_reaches_the_set_point(tmp_path):
    out = tmp_path / "phys"
    assert main(["run", str(ROOT / "scenarios/physical_regulation.yaml"), "--out", str(out), "--quiet"]) == 0
    m = json.loads((out / "metrics.json").read_text())["variants"]["main"]
    assert m["tip"]["settling_time"] <= 5.0
    assert abs(m["tip"]["final_error"]) < 1e-3
    assert (out / "estimates.png").exists() and (out / "sliding.png").exists()


def test_unrolled_surfaces_equal_the_generic_jet_arithmetic():
    from controllers.jets import add, derivative, scale, smooth_power, truncate

    def reference(e, g):
        jet = (*e, 0.0)
        out = [jet[0]]
        for i in range(3):
            x = truncate(jet, len(jet) - 2)
            jet = add(
                derivative(jet),
                scale(g.alpha[i], x),
                scale(g.kappa1[i], smooth_power(x, g.gamma1, g.eps)),
                scale(g.kappa2[i], smooth_power(x, g.gamma2, g.eps)),
            )
            out.append(jet[0])
        return out, jet[1]

    rng = np.random.default_rng(5)
    for _ in range(200):
        e = tuple(rng.normal(scale=[0.5, 1.0, 3.0, 10.0]))
        s, phi = surfaces(e, GAINS)
        s_ref, phi_ref = reference(e, GAINS)
        np.testing.assert_allclose(s, s_ref, rtol=1e-12, atol=1e-12)
        assert phi == pytest.approx(phi_ref, rel=1e-11, abs=1e-11)


# ---------------------------------------------------------------- parameters changed during a run
def _fresh_output(cls, params, u, t=0.5):
    """Output of a slave set up from scratch with ``params``: the reference for a changed one."""
    slave = cls("ref")
    slave.setup(0.0, params)
    return tuple(slave.output(t, u))


@pytest.mark.parametrize(
    ("cls", "params", "name", "value"),
    [
        (NestedTerminalSMC, {"model": PAPER}, "c1", 6.0),
        (NestedTerminalSMC, {"model": PAPER}, "eta", 0.2),
        (NestedTerminalSMC, {"model": PAPER, "tau_max": 0.5}, "tau_max", 0.01),
        (LinearSMC, {"model": PAPER, "surface": "canonical"}, "k", 2.0),
        ("controllers.pd:JointPD", {}, "kp", 1.5),
        ("orchestrator.slaves.signals:Constant", {"value": 1.0}, "value", 2.0),
        ("orchestrator.slaves.signals:Step", {"time": 0.1, "after": 1.0}, "after", 3.0),
        ("orchestrator.slaves.signals:Sine", {"amplitude": 1.0, "frequency": 1.0}, "phase", 1.0),
        ("orchestrator.slaves.signals:Ramp", {"slope": 1.0, "start": 0.0, "stop": 2.0}, "slope", -1.0),
    ],
)
def test_a_parameter_set_during_a_run_takes_effect_at_once(cls, params, name, value):
    """Slaves cache their constants in configure(); set_parameter (scenario events) must refresh them."""
    from orchestrator.slaves.python import load_slave_class

    cls = load_slave_class(cls) if isinstance(cls, str) else cls
    u = [0.3, -0.2, 0.01, 0.05, math.pi / 4][: len(cls.INPUTS)]
    slave = cls("s")
    slave.setup(0.0, params)
    before = tuple(slave.output(0.5, u))
    slave.set_parameter(name, value)
    after = tuple(slave.output(0.5, u))
    assert after != before
    assert after == _fresh_output(cls, {**params, name: value}, u)
