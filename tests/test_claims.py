"""The paper's claims tested the right way: the disturbance bound of Theorem 1, the right-half-plane
zero of the flat output and the robust design, Monte Carlo statistics, the fixed-time and observer
studies."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import ss2zpk

from fmus.presets import preset
from fmus.uncertainty import corners, flat_output_zeros, rho, robust_design, worst_case
from orchestrator.cli import main
from orchestrator.errors import ScenarioError
from orchestrator.scenario.files import load_scenario
from orchestrator.studies.summary import failure_class, summarize, wilson
from orchestrator.studies.sweep import read_table, run_sweep
from orchestrator.studies.sweep_plots import decade_increments

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
PAPER = preset("paper")
BOX = {"J_t": 0.2, "omega1": 0.2, "dphi1_0": 0.2, "phi1_l": 0.2}
T00 = 4.0e-4  # the paper plant's scaling of the torque (N m per scaled unit), printed by the design model


def _controller_values(sets: list[str], variant: str = "proposed") -> dict:
    (scenario,) = load_scenario(SCENARIOS / "robustness_montecarlo.yaml", sets, variant=variant)
    return scenario.slaves["controller"].values


# ---------------------------------------------------------------- Theorem 1: eta > the disturbance bound
def test_the_disturbance_bound_comes_from_the_connected_signal():
    values = _controller_values([])
    # 0.01 N m of the sine on plant.tau_d, over T00
    assert values["disturbance_bound"] == pytest.approx(0.01 / T00, rel=1e-3)
    halved = _controller_values(["signals.disturbance.amplitude=0.005"])
    assert halved["disturbance_bound"] == pytest.approx(0.005 / T00, rel=1e-3)


def test_a_switching_gain_below_the_disturbance_bound_is_refused_with_the_numbers():
    with pytest.raises(
        ScenarioError,
        match=r"slaves\.controller\.parameters\.eta: expected eta > the disturbance bound 24\.99 \(Theorem 1, "
        r"scaled units: 0\.01 N m on plant\.tau_d from disturbance\.y, divided by T00 = 0\.0004\d*\), found 5",
    ):
        _controller_values(["slaves.controller.parameters.eta=5"])


def test_a_disturbance_bound_given_by_the_user_wins_and_one_from_a_slave_is_required():
    assert _controller_values(["slaves.controller.parameters.disturbance_bound=1.5"])["disturbance_bound"] == 1.5
    with pytest.raises(ScenarioError, match=r"disturbance_bound: is required: plant\.tau is fed by controller\.tau"):
        _controller_values(["slaves.controller.parameters.disturbance_input=plant.tau"])


def test_without_a_disturbance_the_paper_gain_is_accepted():
    (scenario,) = load_scenario(SCENARIOS / "paper_regulation.yaml")
    assert scenario.slaves["controller"].values.get("disturbance_bound", 0.0) == 0.0


# ---------------------------------------------------------------- the flat output's zeros
def _flat_output_zeros_by_scipy(plant, design) -> np.ndarray:
    """tau -> theta + c p1 (c of the design) on the one-mode part of ``plant``, through a state space."""
    mode, zeta = plant.modes[0], plant.zeta[0]
    A = np.array([[0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -(mode.omega**2), -2 * zeta * mode.omega]])
    B = np.array([[0.0], [1.0 / plant.J_t], [0.0], [mode.dphi0]])
    c = -1.0 / (design.J_t * design.modes[0].dphi0)
    C = np.array([[1.0, 0.0, c, 0.0]])
    zeros, _, _ = ss2zpk(A, B, C, np.zeros((1, 1)))
    return zeros


@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")  # scipy's spurious zero at rho = 1
@pytest.mark.parametrize("factors", [(1.0, 1.0), (1.2, 1.2), (0.8, 1.2), (1.1, 1.05)])
def test_flat_output_zeros_match_a_state_space_computation(factors):
    j, d = factors
    first = PAPER.modes[0]
    plant = replace(PAPER, J_t=PAPER.J_t * j, modes=(replace(first, dphi0=first.dphi0 * d), *PAPER.modes[1:]))
    ours = np.sort_complex(flat_output_zeros(plant, PAPER))
    # at rho = 1 the s^2 term cancels: one zero, and scipy adds a spurious one near infinity
    scipy_zeros = np.sort_complex([z for z in _flat_output_zeros_by_scipy(plant, PAPER) if abs(z) < 1e6])
    assert len(ours) == len(scipy_zeros) == (1 if j * d == 1.0 else 2)
    assert np.allclose(ours, scipy_zeros, rtol=1e-6)
    if j * d > 1.0:  # a right-half-plane zero near omega1 / sqrt(rho - 1)
        assert max(ours.real) == pytest.approx(first.omega / math.sqrt(j * d - 1.0), rel=0.05)


def test_the_worst_corner_of_the_box_and_the_robust_design():
    nominal = worst_case(PAPER, PAPER, BOX)
    assert len(corners(PAPER, BOX)) == 16
    assert nominal["rho_max"] == pytest.approx(1.44)
    assert nominal["rhp_zero_min"] == pytest.approx(20.53 * 0.8 / math.sqrt(0.44), rel=0.02)
    assert nominal["rhp_corners"] == 0.25  # J_t and dphi1(0) both high: 4 of 16 corners
    robust = robust_design(PAPER, BOX)
    assert robust.modes[0].dphi0 == pytest.approx(PAPER.modes[0].dphi0 * 1.44)
    assert robust.J_t == PAPER.J_t and robust.modes[1:] == PAPER.modes[1:]
    checked = worst_case(PAPER, robust, BOX)
    assert checked["rho_max"] == pytest.approx(1.0) and checked["rhp_zero_min"] == math.inf
    assert all(rho(case, robust) <= 1.0 + 1e-12 for case in corners(PAPER, BOX))


@pytest.mark.slow
def test_the_robustness_report_names_the_worst_zero(tmp_path):
    out = tmp_path / "r"
    sets = ["--set", "time.stop=0.2", "--variant", "proposed"]
    assert main(["run", str(SCENARIOS / "robustness_montecarlo.yaml"), "--out", str(out), "--quiet", *sets]) == 0
    m = json.loads((out / "metrics.json").read_text())["variants"]["proposed"]
    assert m["robustness"]["rho_max"] == pytest.approx(1.44)
    assert m["robustness"]["rhp_zero_min"] == pytest.approx(20.53 * 0.8 / math.sqrt(0.44), rel=0.02)


def _settles(tmp_path, variant: str, factor: float) -> dict:
    out = tmp_path / variant
    plant = [
        f"slaves.plant.parameters.J_t={PAPER.J_t * factor}",
        f"slaves.plant.parameters.dphi1_0={PAPER.modes[0].dphi0 * factor}",
        "signals.disturbance.amplitude=0.0",
        "time.stop=12.0",
    ]
    args = ["run", str(SCENARIOS / "robustness_montecarlo.yaml"), "--variant", variant, "--out", str(out)]
    assert main([*args, "--quiet", "--no-plots", *(x for s in plant for x in ("--set", s))]) == 0
    return json.loads((out / "metrics.json").read_text())["variants"][variant]["tip"]


def test_a_plant_with_a_right_half_plane_zero_defeats_the_nominal_design_not_the_robust_one(tmp_path):
    # J_t and dphi1(0) 20 % high: rho = 1.44 on the nominal design
    nominal, robust = _settles(tmp_path, "proposed", 1.2), _settles(tmp_path, "robust", 1.2)
    assert nominal["settling_time"] is None and nominal["overshoot_pct"] > 100.0  # measured 3770 %
    assert robust["settling_time"] is not None and robust["settling_time"] < 8.0  # measured 4.42 s
    assert robust["overshoot_pct"] < 10.0  # measured 5.95 %


# ---------------------------------------------------------------- Monte Carlo statistics
def test_wilson_interval():
    assert wilson(0, 10) == (0.0, pytest.approx(0.27753, abs=1e-5))
    assert wilson(10, 10) == pytest.approx((0.72247, 1.0), abs=1e-5)
    low, high = wilson(95, 100)
    assert low == pytest.approx(0.8882, abs=1e-4) and high == pytest.approx(0.9785, abs=1e-4)
    assert all(math.isnan(v) for v in wilson(0, 0))


@pytest.mark.parametrize(
    ("row", "label"),
    [
        ({"status": "completed", "tip.settling_time": "2.5"}, "settled"),
        ({"status": "invalid"}, "invalid"),
        (
            {"status": "failed", "error": "output is nan", "recheck.status": "completed", "recheck.settling_time": "3"},
            "step size",
        ),
        ({"status": "failed", "error": "slave controller.tau failed at t = 0.009 s: output is nan"}, "diverged"),
        ({"status": "failed", "error": "fmi2DoStep returned error"}, "failed"),
        (
            {"status": "completed", "control.saturated_fraction": "0.5", "tip.overshoot_pct": "500"},
            "control saturation",
        ),
        ({"status": "completed", "control.saturated_fraction": "0.0", "tip.overshoot_pct": "150"}, "unstable"),
        ({"status": "completed", "tip.overshoot_pct": "20"}, "not settled"),
        ({"status": "completed", "recheck.status": "completed", "recheck.settling_time": ""}, "not settled"),
    ],
)
def test_failure_classes(row, label):
    assert failure_class(row, None, "tip") == label


def test_a_plugin_classifier_is_asked_before_the_generic_classes():
    row = {"variant": "a", "status": "failed", "error": "output is nan"}
    assert failure_class(row, None, "tip", [lambda r, s: "right-half-plane zero"]) == "right-half-plane zero"
    assert failure_class(row, None, "tip", [lambda r, s: None]) == "diverged"


def test_summary_per_variant_and_seed():
    rows = [
        {"variant": "v", "seed": str(seed), "status": "completed", "tip.settling_time": t}
        for seed, t in [(1, "2.0"), (1, "4.0"), (2, ""), (2, "3.0")]
    ]
    s = summarize(rows, {}, "tip")["v"]
    assert (s["runs"], s["settled"], s["fraction"], s["median_settling_time"]) == (4, 3, 0.75, 3.0)
    assert s["not_settled"] == {"not settled": 1}
    assert s["seeds"]["1"]["settled"] == 2 and s["seeds"]["2"]["settled"] == 1
    assert s["ci95"] == list(wilson(3, 4))


SHORT = ["time.stop=0.3", "sweep.variants=[proposed]", "sweep.recheck=null", "sweep.samples=3"]


def _monte_carlo(out: Path, seeds: str) -> list[dict[str, str]]:
    summary = run_sweep(
        SCENARIOS / "robustness_montecarlo.yaml",
        out,
        [*SHORT, f"sweep.seeds={seeds}"],
        workers=1,
        progress=False,
        plots=False,
    )
    rows = read_table(out / "sweep.csv")
    assert summary["runs"] == len(rows)
    return rows


@pytest.mark.slow
def test_seeds_are_independent_samples_reproducible_one_by_one(tmp_path):
    rows, alone = _monte_carlo(tmp_path / "a", "[5, 6]"), _monte_carlo(tmp_path / "b", "[6]")
    assert len(rows) == 6
    key = "slaves.plant.parameters.J_t"
    five = [r[key] for r in rows if r["seed"] == "5"]
    six = [r[key] for r in rows if r["seed"] == "6"]
    assert len(five) == len(six) == 3 and not set(five) & set(six)
    assert six == [r[key] for r in alone]
    summary = json.loads((tmp_path / "a" / "summary.json").read_text())["proposed"]
    assert set(summary["seeds"]) == {"5", "6"} and summary["runs"] == 6


# ---------------------------------------------------------------- the fixed-time study
def test_decade_increments():
    points = [(1.0, 3.0), (10.0, 4.0), (100.0, 4.5), (1000.0, math.nan), (1e4, 5.0), (3.16, 3.5)]
    assert decade_increments(points) == [(10.0, 1.0), (100.0, 0.5)]


def _grid(errors: list[float]) -> str:
    """The fixed-time sweep's grid on fewer initial errors, at h = 1 ms only."""
    return f"sweep.parameters={{signals.theta_d.value: {{values: {errors}}}, time.step: {{values: [0.001]}}}}"


@pytest.mark.slow
def test_the_fixed_time_study(tmp_path):
    """Increments that shrink for the nested controller on its design model, a constant cost per
    decade for the linear surface, and the step size ending the run at 1e4 rad with h = 1 ms."""
    out = tmp_path / "ft"
    sets = ["time.stop=12.0", "sweep.variants=[design_states, smc_design_states]", _grid([1.0, 10.0, 100.0, 1e3, 1e4])]
    args = ["sweep", str(SCENARIOS / "fixed_time_sweep.yaml"), "--out", str(out), "--workers", "2"]
    assert main([*args, *(x for s in sets for x in ("--set", s))]) == 0
    assert (out / "fixed_time.png").stat().st_size > 10_000
    with open(out / "fixed_time.csv", newline="") as fh:
        table = list(csv.DictReader(fh))
    by = {
        v: {float(r["signals.theta_d.value"]): r for r in table if r["series"].startswith(v + ",")}
        for v in ("design_states", "smc_design_states")
    }
    nested, linear = by["design_states"], by["smc_design_states"]
    assert nested[1e4]["status"] == "failed" and nested[1e4]["tip.abs_band_time"] == ""
    steps = [float(nested[x]["increment_from_a_decade_below"]) for x in (10.0, 100.0, 1000.0)]
    # measured 1.15, 0.885, 0.835 s: shrinking, and below the linear surface's ~1.35 s per decade
    assert steps[0] > steps[1] > steps[2] > 0.5
    costs = [float(linear[x]["increment_from_a_decade_below"]) for x in (10.0, 100.0, 1000.0, 10000.0)]
    assert all(1.1 < c < 1.5 for c in costs) and linear[1e4]["status"] == "completed"
    assert all(s < c for s, c in zip(steps[1:], costs[1:]))


@pytest.mark.slow
def test_the_step_size_is_told_apart_by_a_recheck(tmp_path):
    """The nested controller diverges at 1e4 rad with h = 1 ms, and settles at h = 0.1 ms."""
    out = tmp_path / "rc"
    sets = ["time.stop=8.0", "sweep.variants=[design_states]", "sweep.recheck={time.step: 1.0e-4}", _grid([1.0, 1e4])]
    args = ["sweep", str(SCENARIOS / "fixed_time_sweep.yaml"), "--out", str(out), "--workers", "1", "--no-plots"]
    assert main([*args, *(x for s in sets for x in ("--set", s))]) == 0
    rows = {float(r["signals.theta_d.value"]): r for r in read_table(out / "sweep.csv")}
    assert rows[1e4]["status"] == "failed" and "output is nan" in rows[1e4]["error"]
    assert rows[1e4]["recheck.status"] == "completed" and 0.5 < float(rows[1e4]["recheck.settling_time"]) < 8.0
    assert rows[1.0]["recheck.status"] == ""  # settled: not run again
    summary = json.loads((out / "summary.json").read_text())["design_states"]
    assert summary["not_settled"] == {"step size": 1}


# ---------------------------------------------------------------- the observer study
def _observer(tmp_path, variant: str, sets: list[str]) -> tuple[dict, Path]:
    out = tmp_path / variant
    args = ["run", str(SCENARIOS / "observer_study.yaml"), "--variant", variant, "--out", str(out), "--quiet"]
    assert main([*args, *(x for s in sets for x in ("--set", s))]) == 0
    return json.loads((out / "metrics.json").read_text())["variants"][variant], out


@pytest.mark.slow
def test_the_observer_started_10x_off_in_the_paper_loop_converges(tmp_path):
    m, out = _observer(tmp_path, "in_loop_10x", ["time.stop=12.0"])
    # measured 5.09 s to the 2 % band (T_FTSMO 5.52 s), the tip settles at 9.59 s (15 s run)
    assert 3.0 < m["observer"]["convergence_time"] < m["bounds"]["T_ftsmo"]
    assert m["tip"]["settling_time"] is not None
    assert (out / "estimates.png").stat().st_size > 10_000


@pytest.mark.slow
def test_the_nonlinear_injection_does_not_meet_its_fixed_time_bound(tmp_path):
    """k1 = k2 = ||L||: T_FTSMO of eq. (32) is about 1e-4 s; measured are seconds."""
    sets = ["time.stop=6.0", "slaves.observer.parameters.initial=[78.5, 0, 0, 0]"]
    m, _ = _observer(tmp_path, "alongside_nonlinear", sets)
    bound, measured = m["bounds"]["T_ftsmo"], m["observer"]["convergence_time"]
    assert bound == pytest.approx(1.07e-4, rel=0.02)
    assert measured > 1e4 * bound
