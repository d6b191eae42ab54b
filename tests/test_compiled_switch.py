"""``compiled: true`` / ``--compiled``: every Python slave with a compiled twin run as the twin.

The switch is checked against the hand-made compiled copies of tests/compiled_scenarios.py (the
same slaves, parameters and derived values), and the studies' tables against the Python slaves':
fixed_time_sweep and robustness_montecarlo, reduced here, the same sweep.csv cell for cell but
the wall time and the engine, and the same summary.json.
"""

from __future__ import annotations

import csv
import json
import textwrap
from pathlib import Path

import pytest
from compiled_scenarios import SCENARIOS, compiled_copy

from orchestrator.cli import main
from orchestrator.errors import ScenarioError
from orchestrator.scenario.files import load_scenario

MACHINE = ("run.wall_time_s", "run.engine")  # the only columns that may differ


def _slaves(scenarios):
    return {
        scn.variant: {
            name: (cfg.type, cfg.fmu_ref if cfg.is_fmu else cfg.cls, cfg.values, cfg.twin_values)
            for name, cfg in scn.slaves.items()
        }
        for scn in scenarios
    }


@pytest.mark.parametrize("name", ["fixed_time_sweep", "robustness_montecarlo", "paper_comparison"])
def test_switch_gives_the_compiled_copy(tmp_path, name):
    """Every variant: the switch's slaves are the hand-made copy's (FMU, parameters, derived values)."""
    switched = load_scenario(SCENARIOS / f"{name}.yaml", ["compiled=true"])
    by_hand = load_scenario(compiled_copy(name, tmp_path))
    assert _slaves(switched) == _slaves(by_hand)
    assert {cfg.type for scn in switched for cfg in scn.slaves.values()} == {"fmu", "signal"}
    compiled = {scn.variant: scn.compilation.compiled for scn in switched}
    assert compiled["smc_canonical" if name != "fixed_time_sweep" else "smc_design_states"]["controller"] == (
        "builtin:LinearSMC"
    )


def test_variant_and_command_line_values_reach_the_compiled_slave():
    """A variant's slaves.controller.parameters.eta and a --set of the same kind apply to the twin."""
    proposed, robust = load_scenario(
        SCENARIOS / "robustness_montecarlo.yaml", ["compiled=true", "slaves.observer.parameters.k1=2.5"]
    )[:2]
    assert proposed.slaves["controller"].fmu_ref == "builtin:NestedTerminalSMC"
    assert proposed.slaves["controller"].twin_values["eta"] == 30.0
    assert proposed.slaves["controller"].values["eta"] == 30.0  # the FMU's own parameter, derived from it
    assert proposed.slaves["observer"].values["k1"] == 2.5
    bars = [
        {k: v for k, v in s.slaves["controller"].values.items() if k.startswith("T_bar")} for s in (proposed, robust)
    ]
    assert bars[0] != bars[1] and len(bars[0]) == 16


def test_compiled_false_and_no_key_leave_python_slaves():
    for sets in ([], ["compiled=false"], ["compiled=true", "compiled=false"]):
        scn = load_scenario(SCENARIOS / "paper_regulation.yaml", sets)[0]
        assert scn.slaves["controller"].type == "python" and scn.compilation is None


def test_slave_without_twin_stays_python_and_the_log_says_so(tmp_path):
    out = tmp_path / "run"
    args = ["run", str(SCENARIOS / "measurement_sweep.yaml"), "--compiled", "--variant", "sat"]
    assert main([*args, "--set", "time.stop=0.05", "--out", str(out), "--no-plots", "--quiet"]) == 0
    log = (out / "run.log").read_text()
    assert (
        "[sat] compiled: observer -> builtin:FixedTimeObserver, controller -> builtin:NestedTerminalSMC; "
        "stays Python (no compiled twin): tip_sensor (orchestrator.slaves.effects:Sensor), "
        "joint_sensor (orchestrator.slaves.effects:Sensor)" in log
    )
    assert "[sat] engine: python (auto fell back: slave tip_sensor is a Python slave" in log
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["variants"]["sat"]["run"]["engine"] == "python"


def test_all_compiled_run_is_native_and_logged(tmp_path):
    out = tmp_path / "run"
    args = ["run", "paper_regulation", "--compiled", "--set", "time.stop=0.05"]
    assert main([*args, "--out", str(out), "--no-plots", "--quiet"]) == 0
    log = (out / "run.log").read_text()
    assert "[main] compiled: observer -> builtin:FixedTimeObserver, controller -> builtin:NestedTerminalSMC\n" in log
    assert "[main] engine: native\n" in log


def test_nothing_to_compile_is_refused_by_name(tmp_path, capsys):
    # every slave an FMU already
    assert main(["validate", str(SCENARIOS / "paper_regulation_compiled.yaml"), "--compiled"]) == 2
    err = capsys.readouterr().err
    assert "--set: compiled: nothing to compile: this scenario has no Python slave" in err
    assert "controllers.nntsm:NestedTerminalSMC" in err
    # Python slaves, none with a twin; the key given in the file is located by its line
    scenario = tmp_path / "sensor.yaml"
    scenario.write_text(
        textwrap.dedent(
            """\
            time: {stop: 0.01, step: 0.001}
            compiled: true
            slaves:
              plant: {type: fmu, fmu: builtin:SLFMPlant}
              sensor: {type: python, class: orchestrator.slaves.effects:Sensor}
            connections: [plant.theta_t -> sensor.u]
            """
        )
    )
    with pytest.raises(ScenarioError, match=r"sensor.yaml:2: compiled: nothing to compile: no Python slave has a "):
        load_scenario(scenario)
    with pytest.raises(ScenarioError, match=r"\(sensor \(orchestrator.slaves.effects:Sensor\)\)"):
        load_scenario(scenario)


def test_one_variant_with_nothing_to_compile_is_a_note(tmp_path):
    """Asked for alone (a sweep's run, --variant), a variant whose slaves are FMUs already is no error
    when the file compiles something; its log line says there was nothing."""
    scenario = tmp_path / "mixed.yaml"
    scenario.write_text(
        f"extends: {SCENARIOS / 'paper_regulation_compiled.yaml'}\n"
        "variants:\n"
        "  fmus: {}\n"
        "  python_pd:\n"
        "    slaves.controller: {type: python, class: 'controllers.pd:JointPD'}\n"
        "    connections: [plant.theta_c -> controller.theta_c, theta_d -> controller.theta_d,"
        " controller.tau -> plant.tau, plant.theta_t -> observer.y1, plant.theta_c -> observer.y2,"
        " plant.tau_cmd -> observer.u]\n"
        "    plots: []\n"
    )
    both = load_scenario(scenario, ["compiled=true"])
    assert [s.compilation.compiled for s in both] == [{}, {"controller": "builtin:JointPD"}]
    alone = load_scenario(scenario, ["compiled=true"], variant="fmus")[0]
    assert alone.compilation.describe() == "compiled: nothing to compile (no Python slave)"


def test_compiled_must_be_a_boolean(capsys):
    assert main(["validate", "paper_regulation", "--set", "compiled=yes please"]) == 2
    assert "--set: compiled: expected true or false, found" in capsys.readouterr().err


def _sweep(scenario: Path, out: Path, sets: list[str], compiled: bool) -> tuple[list[dict[str, str]], dict]:
    args = ["sweep", str(scenario), "--out", str(out), "--no-plots", "--workers", "1"]
    args += [a for s in sets for a in ("--set", s)]
    assert main([*args, *(["--compiled"] if compiled else [])]) == 0
    with (out / "sweep.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    return rows, json.loads((out / "summary.json").read_text())


def _same_tables(tmp_path: Path, name: str, sets: list[str]) -> tuple[list[dict[str, str]], dict]:
    """Both sweeps; asserts every cell but the machine's equal, and returns the compiled one."""
    python, summary_p = _sweep(SCENARIOS / f"{name}.yaml", tmp_path / "python", sets, False)
    compiled, summary_c = _sweep(SCENARIOS / f"{name}.yaml", tmp_path / "compiled", sets, True)
    assert {r["run.engine"] for r in python} == {"python"}
    assert {r["run.engine"] for r in compiled} == {"native"}
    assert len(python) == len(compiled) > 0
    for a, b in zip(python, compiled):
        assert {k: v for k, v in a.items() if k not in MACHINE} == {k: v for k, v in b.items() if k not in MACHINE}
    for a, b in zip(python, compiled):  # the tolerance, on the numbers themselves
        for key in [k for k in a if k.endswith("settling_time") or k.endswith("abs_band_time")]:
            if a[key]:
                assert abs(float(a[key]) - float(b[key])) <= 1e-9
    assert summary_p == summary_c
    return compiled, summary_c


FIXED_TIME_REDUCED = [
    "time.stop=2.0",
    "sweep.parameters={signals.theta_d.value: {values: [0.01]}, time.step: {values: [1.0e-3, 5.0e-4]}}",
    *(f"metrics.chattering.{n}.start=1.5" for n in ("tip", "torque", "surface")),
]


def test_fixed_time_sweep_reduced_same_table(tmp_path):
    """fixed_time_sweep, one initial error x 2 steps x 4 variants over 2 s: the compiled table is the Python one."""
    rows, summary = _same_tables(tmp_path, "fixed_time_sweep", FIXED_TIME_REDUCED)
    assert len(rows) == 8
    assert {v: s["settled"] for v, s in summary.items()} == {
        "design_states": 2,
        "plant_states": 2,
        "plant_observer": 2,
        "smc_design_states": 0,
    }


def test_monte_carlo_reduced_same_table_and_recheck(tmp_path):
    """robustness_montecarlo, 2 plants x 3 variants over 4 s with the recheck at 0.5 ms, compiled."""
    sets = ["sweep.samples=2", "sweep.seeds=[11]", "time.stop=4.0", "sweep.recheck={time.step: 5.0e-4}"]
    rows, summary = _same_tables(tmp_path, "robustness_montecarlo", sets)
    assert len(rows) == 6
    assert any(r["recheck.status"] for r in rows)  # the recheck ran, compiled as well
    assert sum(s["settled"] for s in summary.values()) < 6


@pytest.mark.slow
def test_fixed_time_sweep_whole_grid_at_1ms_same_table(tmp_path):
    """Every initial error of the study (15) x 4 variants at h = 1 ms over 20 s: the same table."""
    sets = [
        "time.stop=20.0",
        "sweep.parameters={signals.theta_d.value: {logspace: [-2, 5, 15]}, time.step: {values: [1.0e-3]}}",
        *(f"metrics.chattering.{n}.start=15.0" for n in ("tip", "torque", "surface")),
    ]
    rows, _ = _same_tables(tmp_path, "fixed_time_sweep", sets)
    assert len(rows) == 60
    assert sum(r["status"] == "failed" for r in rows) > 0  # the diverging errors, failing the same way


@pytest.mark.slow
def test_monte_carlo_ten_plants_same_table(tmp_path):
    """robustness_montecarlo, 10 sampled plants x 3 variants, the study's horizon and recheck at 0.1 ms."""
    rows, _ = _same_tables(tmp_path, "robustness_montecarlo", ["sweep.samples=10", "sweep.seeds=[11]"])
    assert len(rows) == 30
