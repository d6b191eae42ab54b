"""Every published number re-made by its command (scripts/claims.py, scripts/claims.yaml), and the
continuous-time reference of the fixed-time study (controllers/reference.py)."""

from __future__ import annotations

import csv
import importlib.util
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from controllers.nntsm import surface_gains
from controllers.reference import band_time, error_from_surfaces, surfaces_from_error
from controllers.surfaces import surfaces
from fmus.presets import preset
from orchestrator.errors import SweepError
from orchestrator.scenario.files import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SPEC = importlib.util.spec_from_file_location("claims", ROOT / "scripts" / "claims.py")
claims = importlib.util.module_from_spec(SPEC)
sys.modules["claims"] = claims
SPEC.loader.exec_module(claims)


def _design_params() -> dict:
    (scenario,) = load_scenario(ROOT / "scenarios" / "fixed_time_sweep.yaml", [], variant="design_states")
    return scenario.slaves["controller"].values


# ---------------------------------------------------------------- the claims script
def test_numbers_print_as_the_documents_print_them():
    assert claims.render(1.2345e-5, {"format": ".2e"}) == "1.23e-5"
    assert claims.render(31622.8, {"format": ".3g"}) == "3.16e4"
    assert claims.render(2.02, {"format": "#.4g"}) == "2.020"
    assert claims.render(-0.51, {"format": ".2f", "minus_sign": "unicode"}) == "−0.51"
    assert claims.render(-8.3e-5, {"format": ".0e", "minus_sign": "unicode"}) == "−8e-5"  # the sign alone
    assert claims.render(math.nan, {"nan": "—"}) == "—" and claims.render(math.nan, {}) == "NaN"
    assert claims.render(1.6e-14, {"format": ".2g", "below": 1e-12}) == "< 1e-12"


def test_every_claim_names_a_line_its_document_has():
    commands, registered = claims.load_registry()
    assert len(registered) >= 60
    for claim in registered:
        text = (ROOT / claim["doc"]).read_text(encoding="utf-8")
        assert claims._pattern(claim["text"]).search(text), (claim["doc"], claim["text"])
        assert claims._sources(claim) <= set(commands)


def test_the_readme_states_how_many_claims_the_registry_holds():
    commands, registered = claims.load_registry()
    fast = sum(not claims.claim_speed(claim, commands) for claim in registered)
    stated = re.search(r"(\d+) claims \((\d+) of them fast\)", (ROOT / "README.md").read_text(encoding="utf-8"))
    assert stated and (int(stated[1]), int(stated[2])) == (len(registered), fast)


def test_a_registry_mistake_is_named(tmp_path):
    bad = tmp_path / "claims.yaml"
    bad.write_text(
        "commands:\n  a: {run: x.yaml, speed: fast}\n"
        "claims:\n  - {doc: README.md, text: '{} {}', values: [{from: a}]}\n"
    )
    with pytest.raises(claims.ClaimsError, match=r"claims\[0\]: 2 places \{\} in text but 1 values"):
        claims.load_registry(bad)
    bad.write_text(
        "commands:\n  a: {run: x.yaml, speed: fast}\nclaims:\n  - {doc: README.md, text: '{}', values: [{from: b}]}\n"
    )
    with pytest.raises(claims.ClaimsError, match=r"claims\[0\]\.values\[0\]: from: expected one of a, found b"):
        claims.load_registry(bad)
    bad.write_text("commands:\n  a: {run: x.yaml, speed: soon}\nclaims: []\n")
    with pytest.raises(claims.ClaimsError, match=r"commands\.a: expected one of run:, sweep: .* speed: fast or slow"):
        claims.load_registry(bad)


def test_values_come_from_the_row_the_column_and_the_arithmetic_named(tmp_path):
    out = tmp_path / "s"
    out.mkdir()
    (out / "sweep.csv").write_text(
        "run,variant,x,t\n0,a,1.0,2.5\n1,a,10.0,4.0\n2,b,1.0,7.0\n2,b,1.0,7.0\n3,b,10.0,\n", encoding="utf-8"
    )
    (out / "summary.json").write_text(json.dumps({"v": {"n.1": 3}}), encoding="utf-8")
    outs, cache = {"s": out}, {}

    def value(**spec):
        return claims.measure({"from": "s", **spec}, outs, cache)

    assert value(column="t", where={"variant": "a", "x": 10.0}) == 4.0
    assert value(column="t", where={"variant": "a", "x": 10.0}, minus={"where": {"variant": "a", "x": 1.0}}) == 1.5
    assert value(column="t", where={"variant": "b", "x": 1.0}, divide={"where": {"variant": "a", "x": 1.0}}) == 2.8
    assert value(column="t", where={"x": {"max": 1.0}}, reduce="max") == 7.0  # run 2 held twice: once
    assert value(column="t", where={"variant": "b"}, reduce="count") == 1.0
    assert value(column="t", where={"variant": "a"}, reduce="sum") == 6.5
    assert math.isnan(value(column="t", where={"variant": "b", "x": 10.0}))
    assert value(file="summary.json", key=["v", "n.1"]) == 3.0
    with pytest.raises(claims.ClaimsError, match=r"2 rows match \{'x': 1\.0\}, expected one"):
        value(column="t", where={"x": 1.0})
    with pytest.raises(claims.ClaimsError, match=r"no key 'v\.m' \(stops at 'm'\)"):
        value(file="summary.json", key="v.m")
    # a failure class with no member is left out of summary.json: its count is the default given
    assert value(file="summary.json", key="v.m.unstable", default=0.0) == 0.0
    assert value(file="summary.json", key=["v", "n.1"], default=0.0) == 3.0
    # a figure's table (no run column): rows by their own keys
    (out / "scaling.csv").write_text("series,column,slope,r2\na,t,1.5,0.99\nb,t,0.5,0.9\n", encoding="utf-8")
    assert value(file="scaling.csv", column="slope", where={"series": "b", "column": "t"}) == 0.5
    with pytest.raises(claims.ClaimsError, match=r"scaling\.csv: 2 rows match \{'column': 't'\}, expected one"):
        value(file="scaling.csv", column="slope", where={"column": "t"})


def test_several_numbers_combine_into_one(tmp_path):
    out = tmp_path / "s"
    out.mkdir()
    (out / "sweep.csv").write_text("run,x,t\n0,1.0,2.0\n1,10.0,3.5\n2,100.0,4.5\n3,1000.0,\n", encoding="utf-8")
    (out / "r.json").write_text(json.dumps({"t": {"1": 2.0, "10": 3.5, "100": 4.5}}), encoding="utf-8")
    outs, cache = {"s": out}, {}
    decades = [  # the cost of each decade: the time at its end minus the time at its start
        {"column": "t", "where": {"x": 10.0}, "minus": {"where": {"x": 1.0}}},
        {"column": "t", "where": {"x": 100.0}, "minus": {"where": {"x": 10.0}}},
    ]

    def value(**spec):
        return claims.measure({"from": "s", **spec}, outs, cache)

    assert value(of=decades, combine="min") == 1.0
    assert value(of=decades, combine="max") == 1.5
    assert value(of=decades, combine="mean", scale=2.0) == 2.5
    # the parts share the value's file; a part names its own key
    assert value(file="r.json", of=[{"key": ["t", "1"]}, {"key": ["t", "100"]}], combine="max") == 4.5
    assert value(column="t", where={"x": 1.0}, minus={"where": {"x": 100.0}}, abs=True) == 2.5
    # a missing number (the empty cell) is not skipped: the combination is missing too
    assert math.isnan(value(of=[*decades, {"column": "t", "where": {"x": 1000.0}}], combine="max"))
    assert value(of=decades, combine="sum") == 2.5
    with pytest.raises(
        claims.ClaimsError, match=r"of: expected a list of parts and combine: min, max, mean, sum, found 'x'"
    ):
        value(of=decades, combine="x")
    bad = tmp_path / "claims.yaml"
    bad.write_text(
        "commands:\n  a: {run: x.yaml, speed: fast}\n"
        "claims:\n  - {doc: README.md, text: '{}', values: [{from: a, of: [{key: k}, {from: b, key: k}]}]}\n"
    )
    with pytest.raises(claims.ClaimsError, match=r"claims\[0\]\.values\[0\]: from: expected one of a, found b"):
        claims.load_registry(bad)
    mixed = {"values": [{"from": "a", "of": [{"key": "k"}, {"from": "b", "key": "k"}]}]}
    assert claims._sources(mixed) == {"a", "b"}


def test_a_signal_differs_from_another_runs_by_its_largest_difference(tmp_path):
    outs = {name: tmp_path / name for name in ("a", "b", "c")}
    for out, tip in zip(outs.values(), ("0.0,1.0,2.0", "0.0,1.5,1.0", "0.0,1.0"), strict=True):
        out.mkdir()
        rows = "".join(f"{t},{y}\n" for t, y in zip(("0.0", "0.1", "0.2"), tip.split(","), strict=False))
        (out / "results.csv").write_text("time,plant.theta_t\n" + rows, encoding="utf-8")
    cache: dict = {}
    spec = {"from": "a", "signal": "plant.theta_t", "reduce": "max_abs_diff", "against": "b"}
    assert claims.measure(spec, outs, cache) == 1.0
    with pytest.raises(claims.ClaimsError, match=r"plant\.theta_t: the runs of a and c differ in time"):
        claims.measure({**spec, "against": "c"}, outs, cache)
    with pytest.raises(claims.ClaimsError, match=r"max_abs_diff needs against: a command, found None"):
        claims.measure({k: v for k, v in spec.items() if k != "against"}, outs, cache)
    assert claims._sources({"values": [spec]}) == {"a", "b"}


def test_a_command_passes_its_arguments_and_keeps_its_figures_when_asked(tmp_path):
    script = claims.Command("r", "script", "scripts/x.py", None, (), True, "r.json", ("--series", "a"))
    assert script.argv(tmp_path)[1:] == ["scripts/x.py", "--out", str(tmp_path), "--series", "a"]
    assert script.shown() == "python scripts/x.py --series a"
    plain = claims.Command("s", "sweep", "s.yaml", None, (), True, None)
    figures = claims.Command("s", "sweep", "s.yaml", None, (), True, None, plots=True)
    assert "--no-plots" in plain.argv(tmp_path) and "--no-plots" not in figures.argv(tmp_path)


@pytest.mark.slow
def test_the_fast_claims_reproduce(tmp_path):
    done = subprocess.run(
        [sys.executable, "scripts/claims.py", "--check", "--fast", "--runs", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert " 0 slow;" in done.stdout and ", 0 do not" in done.stdout, done.stdout


@pytest.mark.slow
@pytest.mark.study
def test_every_claim_reproduces(tmp_path):
    """The long studies too (about an hour on one core, and about 50 minutes more for the robust design
    studies, measured as 25 minutes on two workers): ``pytest -m study``."""
    done = subprocess.run(
        [sys.executable, "scripts/claims.py", "--check", "--runs", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr


# ---------------------------------------------------------------- the continuous-time reference
def test_the_reference_surfaces_are_the_controllers_and_invert():
    params = _design_params()
    gains = surface_gains(params)
    rng = np.random.default_rng(24)
    for _ in range(200):
        e = rng.normal(0.0, 1.0, 4) * 10.0 ** rng.uniform(-3, 3)
        s = surfaces_from_error(e, gains)
        assert s == pytest.approx(surfaces(tuple(e), gains)[0], rel=1e-10, abs=1e-12)
        assert error_from_surfaces(s, gains) == pytest.approx(e, rel=1e-8, abs=1e-9 * np.max(np.abs(e)))


def test_the_reference_agrees_with_a_fixed_step_run_where_the_step_does_not_matter(tmp_path):
    from orchestrator.cli import main

    reference = band_time(_design_params(), 0.01, stop=5.0)
    out = tmp_path / "run"
    rc = main(
        [
            "run",
            str(ROOT / "scenarios" / "fixed_time_sweep.yaml"),
            "--variant",
            "design_states",
            "--set",
            "signals.theta_d.value=0.01",
            "--set",
            "time.stop=5.0",
            "--no-plots",
            "--quiet",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    fixed = json.loads((out / "metrics.json").read_text())["variants"]["design_states"]["tip"]["abs_band_time"]
    # measured: 1.1607 s in continuous time, 1.162 s at h = 1 ms
    assert reference["abs_band_time"] == pytest.approx(1.1607, abs=5e-4)
    assert abs(fixed - reference["abs_band_time"]) < 2e-3
    assert abs(reference["final_tip_error"]) < 1e-12


def test_the_reference_refuses_the_exact_high_power_term():
    params = {**_design_params(), "high_power": "exact"}
    with pytest.raises(ValueError, match=r"high_power: the continuous-time reference integrates the smooth"):
        band_time(params, 1.0)


@pytest.mark.slow
def test_the_reference_levels_off():
    """From 1e8 and 1e20 rad the time differs by less than 3 ms: the asymptote (5.765 s)."""
    params = _design_params()
    far, farther = band_time(params, 1e8)["abs_band_time"], band_time(params, 1e20)["abs_band_time"]
    assert 5.7 < far < farther < far + 3e-3


def _run_fixed_step(tmp_path: Path, variant: str, theta_d: float, stop: float) -> float:
    from orchestrator.cli import main

    out = tmp_path / variant
    sets = [f"signals.theta_d.value={theta_d}", f"time.stop={stop}"]
    args = ["run", str(ROOT / "scenarios" / "fixed_time_sweep.yaml"), "--variant", variant, "--no-plots", "--quiet"]
    assert main([*args, "--out", str(out), *(x for s in sets for x in ("--set", s))]) == 0
    return json.loads((out / "metrics.json").read_text())["variants"][variant]["tip"]["abs_band_time"]


def test_the_true_state_reference_carries_the_second_mode_and_agrees_with_a_fixed_step_run(tmp_path):
    (scenario,) = load_scenario(ROOT / "scenarios" / "fixed_time_sweep.yaml", [], variant="plant_states")
    params = scenario.slaves["controller"].values
    with_mode2 = band_time(params, 0.01, stop=5.0, plant=scenario.model)
    design = band_time(_design_params(), 0.01, stop=5.0)
    # measured: 1.1667 s with mode 2 (1.167 s at h = 1 ms), 1.1607 s on the design model
    assert with_mode2["abs_band_time"] == pytest.approx(1.1667, abs=5e-4)
    assert with_mode2["abs_band_time"] - design["abs_band_time"] > 3e-3
    assert abs(_run_fixed_step(tmp_path, "plant_states", 0.01, 5.0) - with_mode2["abs_band_time"]) < 2e-3


def test_the_true_state_reference_refuses_a_plant_whose_first_mode_is_not_the_design_models():
    (scenario,) = load_scenario(
        ROOT / "scenarios" / "fixed_time_sweep.yaml", ["model.zeta=0.05"], variant="plant_states"
    )
    params = {**_design_params()}  # designed on zeta = 0.01
    with pytest.raises(ValueError, match=r"plant: the continuous-time reference with true states needs the design"):
        band_time(params, 1.0, plant=scenario.model)


@pytest.mark.slow
def test_the_observer_loop_reference_agrees_with_a_fixed_step_run(tmp_path):
    from controllers.reference import observer_band_time

    (scenario,) = load_scenario(ROOT / "scenarios" / "fixed_time_sweep.yaml", [], variant="plant_observer")
    ref = observer_band_time(
        scenario.slaves["controller"].values, scenario.slaves["observer"].values, scenario.model, 0.01, stop=5.0
    )
    # measured: 1.1487 s in continuous time, 1.149 s at h = 1 ms and 0.1 ms
    assert ref["abs_band_time"] == pytest.approx(1.1487, abs=5e-4) and abs(ref["final_tip_error"]) < 1e-6
    assert abs(_run_fixed_step(tmp_path, "plant_observer", 0.01, 5.0) - ref["abs_band_time"]) < 2e-3


def test_the_fixed_time_figure_draws_and_lists_reference_curves(tmp_path):
    from orchestrator.studies.sweep_plots import ReferenceCurve, fixed_time_figure

    rows = [
        {"variant": "a", "x": str(x), "t": str(t), "status": "completed", "step": "0.1"}
        for x, t in ((1.0, 2.0), (10.0, 3.0), (100.0, 3.5))
    ]
    curve = ReferenceCurve("a, continuous", ((1.0, 1.9), (10.0, 2.8), (100.0, 3.2)), "a, step = 0.1", 3.3)
    written = fixed_time_figure(tmp_path, rows, {"x": "x", "y": "t", "group": ["step"]}, "tip", [curve])
    assert [p.name for p in written] == ["fixed_time.png", "fixed_time.csv"]
    with open(tmp_path / "fixed_time.csv", newline="") as fh:
        table = [r for r in csv.DictReader(fh) if r["status"] == "reference"]
    assert [(r["series"], float(r["x"]), float(r["t"])) for r in table] == [
        ("a, continuous", 1.0, 1.9),
        ("a, continuous", 10.0, 2.8),
        ("a, continuous", 100.0, 3.2),
    ]
    assert [float(r["increment_from_a_decade_below"] or "nan") for r in table][1:] == pytest.approx([0.9, 0.4])


def test_the_continuous_time_loop_refuses_a_switching_without_a_smooth_right_side():
    from controllers.reference import observer_loop

    (scenario,) = load_scenario(
        ROOT / "scenarios" / "discretization_sweep.yaml",
        ["slaves.controller.parameters.switching=sign"],
        variant="proposed",
    )
    with pytest.raises(ValueError, match=r"switching: the continuous-time loop needs a smooth right side .*'sign'"):
        observer_loop(
            scenario.slaves["controller"].values, scenario.slaves["observer"].values, scenario.model, 0.785, 1.0
        )


def test_the_scaling_figure_draws_a_reference_without_adding_it_to_the_slopes(tmp_path):
    from orchestrator.studies.scaling import scaling_figure

    rows = [{"variant": "a", "h": str(h), "y": str(3.0 * h), "g": "x"} for h in (1e-4, 1e-3, 1e-2)]
    conf = {"x": "h", "group": ["g"], "fit": ["y"]}
    scaling_figure(tmp_path, rows, conf, {"a, x": {"y": 1e-4}}, "continuous time")
    with open(tmp_path / "scaling.csv", newline="") as fh:
        table = list(csv.DictReader(fh))
    assert len(table) == 1 and float(table[0]["slope_against_h"]) == pytest.approx(1.0)
    assert (tmp_path / "scaling.png").stat().st_size > 10_000


def test_the_model_numbers_are_the_solvers_and_the_designs(tmp_path):
    spec = importlib.util.spec_from_file_location("model_numbers", ROOT / "scripts" / "model_numbers.py")
    numbers = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(numbers)
    assert numbers.main(["--out", str(tmp_path / "m")]) == 0
    model = json.loads((tmp_path / "m" / "model.json").read_text(encoding="utf-8"))
    first, second = model["beam"]["modes"]
    assert first["omega"] == pytest.approx(20.5325, abs=1e-4) and second["dphi0"] == pytest.approx(14.6803, abs=1e-4)
    box = model["physical_box"]
    assert box["corners"] == 16 and box["J_t"]["min"] == pytest.approx(0.8)  # J_h and rho both 20 % low, no tip mass
    assert box["rho"]["min"] == pytest.approx(0.8944, abs=1e-4) and box["rho"]["max"] == pytest.approx(1.1695, abs=1e-4)
    # c = -1/(J_t dphi1(0)) when zeta = 0; the paper's mode 1 and zeta = 0.01 move it only slightly
    assert model["plant"]["zeta_omega"][1] == pytest.approx(0.01 * second["omega"])  # the paper run's zeta2 = 0.01
    c, paper = model["design"]["c"], preset("paper", 1)
    assert c == pytest.approx(-1.0 / (paper.J_t * paper.modes[0].dphi0), rel=1e-3)
    observer = model["observer"]
    assert observer["direction"] == pytest.approx(1.0 / observer["L_norm"])
    assert all(pole[0] < 0.0 for pole in observer["poles"])  # a stable observer: complex pairs [re, im]
    eig = observer["theorem2_eigenvalues"]
    assert eig == sorted(eig) and eig[0] < 0.0 < eig[-1]  # indefinite: Theorem 2's condition fails
    (tmp_path / "file").write_text("x", encoding="utf-8")
    assert numbers.main(["--out", str(tmp_path / "file")]) == 1  # a file where the folder should be


# ------------------------------------------- the observer loop in continuous time, boundary layers
def _discretization(variant: str, switching: str) -> tuple:
    (scenario,) = load_scenario(
        ROOT / "scenarios" / "discretization_sweep.yaml",
        [f"slaves.controller.parameters.switching={switching}"],
        variant=variant,
    )
    d = scenario.slaves["disturbance"].values
    return scenario, lambda t: d["amplitude"] * math.sin(2.0 * math.pi * d["frequency"] * t)


def test_the_observer_loop_reference_from_10_rad_is_integrated_relative_to_the_set_point():
    from controllers.reference import observer_band_time

    (scenario,) = load_scenario(ROOT / "scenarios" / "fixed_time_sweep.yaml", [], variant="plant_observer")
    ref = observer_band_time(
        scenario.slaves["controller"].values, scenario.slaves["observer"].values, scenario.model, 10.0, stop=12.0
    )
    # measured: 4.9645 s in continuous time (rtol 1e-8 and 1e-9 alike), 4.983 s at h = 0.1 ms, 5.158 s at 1 ms;
    # the tolerance acts on the errors, so the loop at rest ends exactly there
    assert ref["abs_band_time"] == pytest.approx(4.9645, abs=5e-4)
    assert abs(ref["final_tip_error"]) < 1e-9


def test_the_linear_smc_loop_is_the_limit_of_the_fixed_step_runs(tmp_path):
    """The SMC's continuous-time loop (sat switching, observer, disturbance) against the fixed-step
    runs at 0.2 and 0.1 ms over 1 s: the runs' torque approaches it at first order in h."""
    from controllers.reference import observer_loop
    from orchestrator.cli import main

    scenario, disturbance = _discretization("smc_canonical", "sat")
    theta_d = scenario.slaves["theta_d"].values["value"]
    loop = observer_loop(
        scenario.slaves["controller"].values,
        scenario.slaves["observer"].values,
        scenario.model,
        theta_d,
        1.0,
        disturbance=disturbance,
        law="linear",
    )
    errors = []
    for h in (2e-4, 1e-4):
        out = tmp_path / f"h{h:g}"
        sets = ["slaves.controller.parameters.switching=sat", f"time.step={h}", "time.stop=1.0"]
        args = ["run", str(ROOT / "scenarios" / "discretization_sweep.yaml"), "--variant", "smc_canonical"]
        assert main([*args, "--no-plots", "--quiet", "--out", str(out), *(x for s in sets for x in ("--set", s))]) == 0
        with open(out / "results.csv", newline="") as fh:
            rows = list(csv.DictReader(fh))
        t = np.array([float(r["time"]) for r in rows])
        tau = np.array([float(r["controller.tau"]) for r in rows])
        s = np.array([float(r["controller.s"]) for r in rows])
        assert loop.torque(t[0])[0] == pytest.approx(tau[0], rel=1e-12)  # the same law at the same state
        assert loop.surface(t[0])[0] == pytest.approx(s[0], rel=1e-12)
        errors.append(float(np.max(np.abs(loop.torque(t) - tau))))
    peak = float(np.max(np.abs(loop.torque(np.linspace(0.0, 1.0, 1001)))))
    # measured: 3.3e-4 N m at 0.1 ms against a peak of 0.147 N m, about twice that at 0.2 ms
    assert errors[1] < 5e-3 * peak
    assert 1.6 < errors[0] / errors[1] < 2.5


def test_the_boundary_layer_loop_narrows_the_sliding_variable_with_the_width():
    """sat(s / w) for the SMC's sign: over 3 to 5 s, inside the layer, s ~ w d / (k + lam w), so a
    tenfold narrower layer gives a tenfold smaller s less the linear term (factor 9.6 for k = 0.5,
    lam = 5, w = 5e-3 and 5e-4), and the torque stays what the disturbance asks for."""
    from controllers.reference import observer_loop

    scenario, disturbance = _discretization("smc_canonical", "sign")
    peaks, torques = [], []
    t = np.linspace(3.0, 5.0, 4001)
    for w in (5e-3, 5e-4):
        loop = observer_loop(
            scenario.slaves["controller"].values,
            scenario.slaves["observer"].values,
            scenario.model,
            scenario.slaves["theta_d"].values["value"],
            5.0,
            disturbance=disturbance,
            law="linear",
            boundary_layer=w,
        )
        s = loop.surface(t)
        assert np.max(np.abs(s)) < w  # inside the layer: sat is linear there
        peaks.append(float(np.ptp(s)))
        torques.append(loop.torque(t))
    assert peaks[0] / peaks[1] == pytest.approx(9.6, rel=0.1)
    assert np.max(np.abs(torques[0] - torques[1])) < 0.05 * np.max(np.abs(torques[1]))


def test_the_continuous_time_loop_refuses_a_bad_boundary_layer_or_law():
    from controllers.reference import observer_loop

    scenario, _ = _discretization("proposed", "sign")
    args = (scenario.slaves["controller"].values, scenario.slaves["observer"].values, scenario.model, 0.785, 1.0)
    with pytest.raises(ValueError, match=r"boundary_layer: expected a width > 0, found 0.0"):
        observer_loop(*args, boundary_layer=0.0)
    with pytest.raises(ValueError, match=r"law: expected one of nested, linear, found 'pid'"):
        observer_loop(*args, law="pid")


def _script(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_reference_script_checks_its_points_at_a_tenth_of_the_tolerance(tmp_path, capsys):
    script = _script("continuous_reference")
    args = ["--series", "design_states", "--max-error", "0.032", "--check", "--out", str(tmp_path)]
    assert script.main(args) == 0
    result = json.loads((tmp_path / "reference.json").read_text())
    check = result["check"]["design_states"]
    assert check["rtol"] == pytest.approx(1e-11) and sorted(check["points"]) == ["0.01", "0.0316228"]
    main_times = [result["series"]["design_states"][k]["abs_band_time"] for k in ("0.01", "0.0316228")]
    checked = [check["points"][k]["abs_band_time"] for k in ("0.01", "0.0316228")]
    assert check["max_difference"] == pytest.approx(max(abs(a - b) for a, b in zip(main_times, checked)))
    assert check["max_difference"] < 1e-6  # measured: 1.1607 s and 1.5624 s at both tolerances, 5e-10 s apart
    assert "the band times differ by at most" in capsys.readouterr().out


def test_the_sliding_limit_is_the_narrowest_layer_with_its_convergence():
    script = _script("discretization_reference")

    def run(amplitude: float, tv: float) -> dict:
        return {
            "surface": {"amplitude": amplitude, "tv_rate": 1.0, "ptp": 2.0 * amplitude},
            "torque": {"amplitude": 1e-8, "tv_rate": tv, "ptp": 3e-5},
            "tip": {"amplitude": 1e-10, "tv_rate": 1e-5, "ptp": 6e-6},
        }

    result = {
        "boundary_layer": {
            "proposed": {"0.05": run(5e-5, 8e-5), "0.005": run(5e-6, 6.6e-5), "0.0005": run(5e-7, 6.4e-5)}
        }
    }
    script.summary(result)
    limit = result["limit"]["proposed"]
    assert limit["width"] == 5e-4 and limit["torque.tv_rate"] == 6.4e-5 and limit["surface.ptp"] == 1e-6
    assert limit["torque.tv_rate_change"] == pytest.approx(0.2e-5 / 6.4e-5)
    assert limit["surface.amplitude_per_width"] == pytest.approx(1e-3)


def test_the_discretization_reference_refuses_a_number_of_layers_out_of_range(capsys):
    script = _script("discretization_reference")
    assert script.main(["--layers", "0"]) == 2
    assert "--layers: expected 1 to 9, found 0" in capsys.readouterr().err


def test_the_scaling_figure_draws_limits_dotted_beside_the_references(tmp_path):
    from orchestrator.studies.scaling import scaling_figure

    rows = [{"variant": "a", "h": str(h), "y": str(3.0 * h), "g": g} for h in (1e-4, 1e-3, 1e-2) for g in "xz"]
    conf = {"x": "h", "group": ["g"], "fit": ["y"]}
    plain, dotted = tmp_path / "plain", tmp_path / "dotted"
    plain.mkdir(), dotted.mkdir()
    scaling_figure(plain, rows, conf, {"a, x": {"y": 1e-4}}, "continuous time")
    scaling_figure(dotted, rows, conf, {"a, x": {"y": 1e-4}}, "continuous time", {"a, z": {"y": 2e-4}}, "limit")
    assert (plain / "scaling.csv").read_text() == (dotted / "scaling.csv").read_text()  # the slopes alone
    assert (plain / "scaling.png").read_bytes() != (dotted / "scaling.png").read_bytes()


@pytest.mark.slow
def test_the_observer_loop_from_1e7_rad_escapes_where_radau_stops_at_every_tolerance():
    """From 1e7 rad the loop's state grows without bound within 1.4 ms: Radau stops at the same
    time, with the same state, at rtol 1e-8 and 1e-10 (measured: 1.39264 ms at 1e-8, 1e-9 and 1e-10)."""
    from controllers.reference import IntegrationError, observer_band_time

    (scenario,) = load_scenario(ROOT / "scenarios" / "fixed_time_sweep.yaml", [], variant="plant_observer")
    args = (scenario.slaves["controller"].values, scenario.slaves["observer"].values, scenario.model, 1e7)
    reached = []
    for rtol in (1e-8, 1e-10):
        with pytest.raises(
            IntegrationError, match=r"Radau failed towards 1e\+07 rad at t = 0\.0013926\d* s: Required"
        ) as exc:
            observer_band_time(*args, stop=0.01, rtol=rtol)
        reached.append(exc.value.reached)
    assert reached[0] == pytest.approx(reached[1], rel=1e-6)


def test_the_reference_script_keeps_where_the_integration_stopped(tmp_path, capsys):
    script = _script("continuous_reference")
    assert script.main(["--series", "plant_observer", "--errors", "1e7", "--rtol", "1e-8", "--out", str(tmp_path)]) == 0
    point = json.loads((tmp_path / "reference.json").read_text())["series"]["plant_observer"]["1e+07"]
    assert math.isnan(point["abs_band_time"]) and point["failed_at"] == pytest.approx(1.39264e-3, rel=1e-5)
    assert "Radau stopped at t = 0.00139264 s" in capsys.readouterr().out
    assert script.main(["--errors", "1e3,x", "--out", str(tmp_path)]) == 2
    assert "--errors: expected 1 to 100 values > 0 (rad), found 1e3,x" in capsys.readouterr().err


def test_runs_are_selected_by_why_they_did_not_settle_as_the_summary_counts_them(tmp_path):
    from orchestrator.studies.summary import summarize
    from orchestrator.studies.sweep import failure_classes

    out = tmp_path / "mc"
    out.mkdir()
    meta = {"signature": "x", "scenario": "scenarios/robustness_montecarlo.yaml", "sets": [], "sweep": {}, "runs": 5}
    (out / "sweep.json").write_text(json.dumps(meta), encoding="utf-8")
    header = "run,variant,status,error,slaves.plant.parameters.omega1,slaves.plant.parameters.J_t"
    header += ",tip.settling_time,tip.overshoot_pct,control.saturated_fraction"
    rows = [
        "0,proposed,completed,,21.0,,2.5,0.0,0.0",
        "1,proposed,completed,,19.0,,,150.0,0.0",  # unstable
        "2,proposed,failed,slave controller.tau failed at t = 4.4 s: output is nan,17.0,,,,",  # diverged
        "3,proposed,completed,,20.0,,,150.0,0.0",  # unstable
        "4,proposed,completed,,18.0,0.4,,,0.0",  # J_t doubled: the flat output's zero in the right half-plane
    ]
    (out / "sweep.csv").write_text("\n".join([header, *rows]) + "\n", encoding="utf-8")
    classes = failure_classes(out, ROOT)
    assert classes == {
        "0": "settled",
        "1": "unstable",
        "2": "diverged",
        "3": "unstable",
        "4": "right-half-plane zero",
    }
    # the classes summary.json counts for the same rows
    nominal = {s.variant: s for s in load_scenario(ROOT / "scenarios" / "robustness_montecarlo.yaml")}
    from orchestrator import plugins

    table = list(csv.DictReader((out / "sweep.csv").open(encoding="utf-8")))
    counted = summarize(table, nominal, "tip", plugins.registry().classifiers)["proposed"]["not_settled"]
    assert counted == {"unstable": 2, "diverged": 1, "right-half-plane zero": 1}
    outs, cache = {"mc": out}, {}

    def value(**spec):
        return claims.measure({"from": "mc", "column": "slaves.plant.parameters.omega1", **spec}, outs, cache)

    assert value(where={"class": "unstable"}, reduce="mean") == 19.5
    assert value(where={"class": "diverged"}) == 17.0
    assert value(where={"class": "settled", "variant": "proposed"}, reduce="count") == 1.0
    assert math.isnan(value(where={"class": "step size"}, reduce="mean"))
    with pytest.raises(SweepError, match=r"no sweep\.json: not a sweep's folder"):
        failure_classes(tmp_path, ROOT)
