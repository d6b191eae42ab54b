"""Sweeps: a 200-run sweep, the Dask executor, resumption after an interruption (the studies: test_claims)."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from orchestrator.cli import main
from orchestrator.results.recorder import read_csv
from orchestrator.studies.sweep import SweepError, read_table, run_sweep

ROOT = Path(__file__).resolve().parents[1]
MONTE_CARLO = ROOT / "scenarios" / "robustness_montecarlo.yaml"
# the sweep machinery, not the physics, is under test here: one seed, two variants, no recheck
SHORT = ["time.stop=0.5", "sweep.seeds=[2026]", "sweep.variants=[proposed, smc_canonical]", "sweep.recheck=null"]
COMPARE = [c for c in ("tip.ise", "tip.iae", "tip.final_error", "control.peak_abs", "control.energy", "run.ticks")]


@pytest.mark.slow
def test_a_200_run_sweep_completes_with_one_row_per_run(tmp_path):
    summary = run_sweep(MONTE_CARLO, tmp_path / "mc", SHORT, workers=2, progress=False, plots=True)
    rows = read_table(tmp_path / "mc" / "sweep.csv")
    assert summary["runs"] == 200 and len(rows) == 200
    assert [int(r["run"]) for r in rows] == list(range(200))
    assert {r["variant"] for r in rows} == {"proposed", "smc_canonical"}
    assert all(r["status"] == "completed" for r in rows)
    # the sampled values are in the table, within their ranges, and reproducible from the seed
    j = [float(r["slaves.plant.parameters.J_t"]) for r in rows]
    assert min(j) >= 0.168667 * 0.8 - 1e-9 and max(j) <= 0.168667 * 1.2 + 1e-9 and len(set(j)) == 100
    zeta = [float(r["slaves.plant.parameters.zeta1"]) for r in rows]
    assert min(zeta) >= 0.005 and max(zeta) <= 0.05
    assert all(float(r["run.ticks"]) == 500 for r in rows)
    assert (tmp_path / "mc" / "hist_tip.ise.png").exists() and (tmp_path / "mc" / "scatter_tip.ise.png").exists()


@pytest.mark.slow
def test_dask_local_cluster_gives_the_same_table_as_local_processes(tmp_path):
    sets = [*SHORT, "sweep.samples=6"]
    run_sweep(MONTE_CARLO, tmp_path / "local", sets, workers=2, progress=False, plots=False)
    run_sweep(MONTE_CARLO, tmp_path / "dask", sets, dask_local=2, progress=False, plots=False)
    local = read_table(tmp_path / "local" / "sweep.csv")
    dask = read_table(tmp_path / "dask" / "sweep.csv")
    assert len(local) == len(dask) == 12
    for a, b in zip(local, dask):
        assert {k: v for k, v in a.items() if k != "run.wall_time_s"} == {
            k: v for k, v in b.items() if k != "run.wall_time_s"
        }
    assert local[0]["tip.ise"] != ""  # the compared cells are real numbers, written with repr


@pytest.mark.slow
def test_an_interrupted_sweep_resumes_with_only_the_missing_runs(tmp_path):
    out = tmp_path / "mc"
    args = [
        sys.executable,
        "-m",
        "orchestrator",
        "sweep",
        str(MONTE_CARLO),
        "--out",
        str(out),
        "--workers",
        "1",
        "--no-plots",
        "--set",
        "time.stop=1.0",
        "--set",
        "sweep.samples=30",
        *(arg for pair in (("--set", x) for x in SHORT[1:]) for arg in pair),
    ]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while len(read_table(out / "sweep.csv")) < 5:
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=60)
    assert proc.returncode == 130
    before = read_table(out / "sweep.csv")
    assert 5 <= len(before) < 60
    resumed = subprocess.run(args, capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert f"60 runs, {60 - len(before)} run now, {len(before)} already done" in resumed.stdout
    after = read_table(out / "sweep.csv")
    assert [int(r["run"]) for r in after] == list(range(60))
    # the rows kept from before the interruption are untouched
    kept = {r["run"]: r for r in before}
    assert all(kept[r["run"]] == r for r in after if r["run"] in kept)


@pytest.mark.slow
def test_a_different_sweep_into_the_same_folder_is_refused(tmp_path):
    run_sweep(MONTE_CARLO, tmp_path / "s", [*SHORT, "sweep.samples=2"], workers=1, progress=False, plots=False)
    with pytest.raises(SweepError, match=r"holds a different sweep"):
        run_sweep(MONTE_CARLO, tmp_path / "s", [*SHORT, "sweep.samples=3"], workers=1, progress=False, plots=False)


@pytest.mark.slow
def test_failed_and_invalid_runs_are_rows_with_their_error(tmp_path):
    # omega1 swept through 0 and negative values: the FMU refuses them at initialization
    sets = [*SHORT, "sweep.samples=4", 'sweep.parameters={"slaves.plant.parameters.omega1": {"values": [20.0, -1.0]}}']
    run_sweep(MONTE_CARLO, tmp_path / "f", sets, workers=1, progress=False, plots=False)
    rows = read_table(tmp_path / "f" / "sweep.csv")
    bad = [r for r in rows if r["slaves.plant.parameters.omega1"] == "-1.0"]
    assert bad and all(r["status"] == "failed" for r in bad)
    assert all("parameter omega1 = -1 is invalid" in r["error"] for r in bad)
    assert all(r["status"] == "completed" for r in rows if r not in bad)


def test_sweep_without_a_sweep_section(tmp_path, capsys):
    assert main(["sweep", str(ROOT / "scenarios" / "paper_regulation.yaml"), "--out", str(tmp_path / "x")]) == 2
    assert "this scenario has no sweep section" in capsys.readouterr().err


def test_an_unreachable_scheduler_is_a_clear_error(tmp_path, monkeypatch, capsys):
    import distributed

    def refuse(address, timeout=None):  # what Client raises after its connection timeout
        raise OSError(f"Timed out trying to connect to {address} after {timeout}")

    monkeypatch.setattr(distributed, "Client", refuse)
    args = ["sweep", str(MONTE_CARLO), "--out", str(tmp_path / "s"), "--set", "sweep.samples=2"]
    assert main([*args, "--scheduler", "tcp://127.0.0.1:9"]) == 2
    err = capsys.readouterr().err
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:9: Timed out trying to connect" in err


@pytest.mark.parametrize("command", ["run", "sweep"])
def test_an_out_path_that_is_a_file_is_refused(tmp_path, command, capsys):
    taken = tmp_path / "taken"
    taken.write_text("not a folder")
    scenario = MONTE_CARLO if command == "sweep" else ROOT / "scenarios" / "paper_regulation.yaml"
    assert main([command, str(scenario), "--out", str(taken)]) == 2
    assert f"slfm {command}: --out {taken}: exists and is not a folder" in capsys.readouterr().err
    assert taken.read_text() == "not a folder"


def _rss_mb() -> float:
    import os

    return int(Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.mark.slow
def test_hundreds_of_runs_with_the_same_slaves_do_not_grow_memory():
    """What a sweep worker does: the FMU instantiated once and reset, every run's buffers released.
    Measured: 0.49 MB of growth over 1 550 runs (scipy's Riccati solver keeps ~0.2 kB per call)."""
    import gc

    from orchestrator.run.runner import simulate
    from orchestrator.scenario.assemble import make_slave
    from orchestrator.scenario.files import load_scenario

    scn = load_scenario(ROOT / "scenarios" / "paper_regulation.yaml", ["time.stop=0.2"])[0]
    slaves = {name: make_slave(cfg) for name, cfg in scn.slaves.items()}
    for _ in range(50):  # allocator and caches settle
        simulate(scn, slaves)
    gc.collect()
    before = _rss_mb()
    statuses = {simulate(scn, slaves)["run"]["status"] for _ in range(400)}
    gc.collect()
    assert statuses == {"completed"}
    assert _rss_mb() - before < 2.0  # a leaked recorder alone would be 400 x 43 kB = 17 MB


EVENT_SCENARIO = """
time: {start: 0.0, stop: 2.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  torque: {type: constant, value: 0.0}
connections:
  - torque -> plant.tau
events:
  - {time: 0.5, set: {torque.value: 0.02}}
record: {signals: [plant.theta]}
metrics:
  step:
    hub: {signal: plant.theta, target: 1.0}
plots: []
sweep:
  parameters:
    slaves.plant.parameters.J_t: {values: [0.2, 0.4]}
"""


def test_a_sweep_applies_the_scenarios_timed_events_like_a_run(tmp_path):
    path = tmp_path / "ev.yaml"
    path.write_text(EVENT_SCENARIO)
    run_sweep(path, tmp_path / "sweep", workers=1, progress=False, plots=False)
    rows = {float(r["slaves.plant.parameters.J_t"]): r for r in read_table(tmp_path / "sweep" / "sweep.csv")}
    for inertia in (0.2, 0.4):
        out = tmp_path / f"run{inertia}"
        assert (
            main(["run", str(path), "--out", str(out), "--quiet", "--set", f"slaves.plant.parameters.J_t={inertia}"])
            == 0
        )
        names, data = read_csv(out / "results.csv")
        theta_end = data[-1, names.index("plant.theta")]
        # a torque of 0.02 N m from t = 0.5 s: theta(2 s) = 0.02 (1.5 s)^2 / (2 J_t), the event applied
        assert theta_end == pytest.approx(0.02 * 1.5**2 / (2 * inertia), rel=1e-9)
        assert float(rows[inertia]["hub.final_error"]) == pytest.approx(theta_end - 1.0, abs=1e-15)


SWEEPS = sorted(
    p
    for p in (Path(__file__).parent.parent / "scenarios").glob("*.yaml")
    if "\nsweep:" in p.read_text(encoding="utf-8")
)


@pytest.mark.parametrize("path", SWEEPS, ids=lambda p: p.stem)
def test_every_bundled_sweep_loads_its_first_sample_in_every_variant_it_runs(path):
    """The first sample's overrides are valid in each swept variant (a swept key that stops naming
    what it names, such as one item of a list parameter, refuses every run of a study)."""
    from orchestrator.scenario.files import load_scenario
    from orchestrator.studies.sweep import draws, overrides

    nominal = load_scenario(path)
    spec = nominal[0].tree["sweep"]
    variants = spec.get("variants") or [s.variant for s in nominal]
    _, sample = draws(spec, nominal[0])[0]
    for variant in variants:
        (scenario,) = load_scenario(path, overrides(sample, spec), variant)
        assert scenario.variant == variant
