"""The native engine (orchestrator/engine/native_loop.c): the same bytes as the Python master on the same
FMUs, the same failures, a real Ctrl-C, no allocation per step, and the choice between the engines."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from native_fmus import build

from fmus.build import ensure_builtin
from orchestrator import native
from orchestrator.cli import main
from orchestrator.errors import ScenarioError
from orchestrator.run.native_engine import EngineError, NativeMaster, build_native_master
from orchestrator.scenario.files import load_scenario

ROOT = Path(__file__).resolve().parents[1]
TIMING = ("wall_time_s", "realtime_factor", "us_per_step", "engine")


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("native_engine_fmus")
    out = {name: build(name, folder) for name in ("Typed2", "Typed3")}
    out["plant2"] = ensure_builtin("SLFMPlant", 1)
    out["plant3"] = ensure_builtin("SLFMPlant", 2, fmi_version=3)
    out["quanser"] = ensure_builtin("QuanserRFL")
    return out


def write(tmp_path: Path, text: str, name: str = "scenario.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def run(path: Path, out: Path, *extra: str) -> int:
    return main(["run", str(path), "--out", str(out), "--no-plots", "--quiet", *extra])


def metrics(out: Path) -> dict:
    doc = json.loads((out / "metrics.json").read_text())
    for variant in doc["variants"].values():
        for key in TIMING:
            variant["run"].pop(key, None)
    return doc


def log_lines(out: Path, word: str) -> list[str]:
    return [line.split(" ", 2)[2] for line in (out / "run.log").read_text().splitlines() if word in line]


def both(tmp_path: Path, path: Path, *extra: str) -> tuple[Path, Path, int]:
    """Run ``path`` on the Python master and on the native engine; the two output folders and the exit code."""
    py, nat = tmp_path / "python", tmp_path / "native"
    code_py = run(path, py, "--set", "engine=python", *extra)
    code_nat = run(path, nat, "--set", "engine=native", *extra)
    assert code_py == code_nat
    assert log_lines(py, "engine:") == ["INFO [main] engine: python"]
    assert log_lines(nat, "engine:") == ["INFO [main] engine: native"]
    return py, nat, code_nat


def same_results(py: Path, nat: Path) -> None:
    csv_py = (py / "results.csv").read_bytes()
    assert csv_py.count(b"\n") > 2
    assert (nat / "results.csv").read_bytes() == csv_py
    assert metrics(nat) == metrics(py)


LOOP = """
name: loop
description: three FMUs in a loop (FMI 2.0 plant, FMI 3.0 plant, the Quanser rig) and every built-in signal
time: {{start: 0.0, stop: 2.0, step: 0.001}}
slaves:
  a: {{type: fmu, fmu: {plant2}}}
  b: {{type: fmu, fmu: {plant3}, step_multiple: 2}}
  q: {{type: fmu, fmu: {quanser}, step_multiple: 3}}
signals:
  s1: {{type: step, time: 0.5, before: 0.0, after: 0.2}}
  r1: {{type: ramp, slope: 0.4, start: 0.1, stop: 1.5, offset: -0.1}}
  c1: {{type: constant, value: 1}}
  w: {{type: sine, amplitude: 0.3, frequency: 3.0, start: 0.2, offset: 0.05}}
  tab: {{type: table, file: {table}}}
  hold: {{type: table, file: {table}, interpolation: hold}}
connections:
  - s1 -> a.tau
  - {{from: b.tau_applied, to: a.tau_d, gain: -0.5, offset: 0.01}}
  - {{from: a.tau_applied, to: b.tau, delayed: true, initial: 0.3}}
  - r1 -> b.tau_d
  - {{from: w.y, to: q.V, gain: 10.0}}
  - {{from: tab.y, to: q.tau_d, gain: 0.01}}
record:
  signals: [a.theta_t, b.theta_t, q.theta_t, q.V_applied, a.tau, b.tau, q.V, hold.y, c1.y, tab.y, b.tau_cmd, a.tau_d]
metrics:
  step:
    tip: {{signal: a.theta_t, target: 0.1}}
  control: {{signal: q.V_applied, limit: 10.0}}
events:
  - {{time: 0.7, set: {{w.amplitude: 0.6}}}}
  - {{time: 1.2003, set: {{a.zeta1: 0.2}}}}
  - {{time: 1.5, set: {{s1.after: -0.3}}}}
"""


def loop_scenario(tmp_path: Path, fmus: dict[str, Path]) -> Path:
    table = tmp_path / "table.csv"
    table.write_text("time,v\n0,0\n0.3,1.5\n0.75,-2\n1.0,0.25\n1.9,3\n")
    return write(tmp_path, LOOP.format(table=table, **fmus))


@pytest.mark.parametrize(
    "extra",
    [(), ("--set", "algorithm=jacobi"), ("--set", "record.decimation=7", "--set", "record.flush_rows=3")],
    ids=["gauss-seidel", "jacobi", "decimated"],
)
def test_three_fmus_in_a_loop_give_the_python_masters_bytes(tmp_path, fmus, extra):
    py, nat, code = both(tmp_path, loop_scenario(tmp_path, fmus), *extra)
    assert code == 0
    same_results(py, nat)
    assert log_lines(nat, "set ") == log_lines(py, "set ")  # the events at the same points
    assert len(log_lines(nat, "set ")) == 3


def test_the_paper_plant_driven_by_a_signal_gives_the_python_masters_bytes(tmp_path):
    path = write(
        tmp_path,
        """
        time: {start: 0.0, stop: 3.0, step: 0.0005}
        model: {preset: paper, modes: 2, zeta: 0.01}
        slaves:
          plant: {type: fmu, fmu: builtin:SLFMPlant}
        signals:
          tau: {type: sine, amplitude: 0.5, frequency: 2.0, phase: 0.3}
        connections:
          - tau -> plant.tau
        metrics:
          step:
            tip: {signal: plant.theta_t, target: 0.5}
            joint: {signal: plant.theta_c, target: 0.5}
        """,
    )
    py, nat, code = both(tmp_path, path)
    assert code == 0
    same_results(py, nat)


# ------------------------------------------------------------------------------------------- failures
TYPED = """
time: {{start: 0.0, stop: 1.0, step: 0.01}}
slaves:
  ft: {{type: fmu, fmu: {fmu}, parameters: {{{params}}}}}
  second: {{type: fmu, fmu: {fmu}}}
signals:
  u: {{type: step, time: 0.3, before: 0.25, after: {after}}}
connections:
  - u -> ft.{inp}
  - ft.{out} -> second.{inp}
record: {{signals: [ft.{out}, second.{out}, ft.{inp}]}}
"""


@pytest.mark.parametrize(
    "model, params, after, status, reason",
    [
        ("Typed2", "stop_time: 0.5", "1.0", 0, "terminated by ft at t = 0.5 s"),
        ("Typed3", "stop_time: 0.5", "1.0", 0, "terminated by ft at t = 0.5 s"),
        ("Typed2", "fatal_time: 0.42", "1.0", 1, "slave ft failed at t = 0.42 s: fmi2DoStep"),
        ("Typed3", "fatal_time: 0.42", "1.0", 1, "slave ft failed at t = 0.42 s: fmi3DoStep"),
        ("Typed2", "r_par: 0.5", "1.0e308", 1, "slave ft.r_out failed at t = 0.3 s: output is inf"),
    ],
    ids=["fmi2-stop", "fmi3-stop", "fmi2-fatal", "fmi3-fatal", "not-finite"],
)
def test_failures_inside_the_native_loop_are_the_python_masters(tmp_path, fmus, model, params, after, status, reason):
    inp, out = ("r_in", "r_out") if model == "Typed2" else ("f64_in", "f64_out")
    path = write(tmp_path, TYPED.format(fmu=fmus[model], params=params, after=after, inp=inp, out=out))
    py, nat, code = both(tmp_path, path)
    assert code == status
    same_results(py, nat)
    assert any(reason in line for line in log_lines(nat, "[main]"))
    assert [line.replace(str(nat), "OUT") for line in log_lines(nat, "ERROR")] == [
        line.replace(str(py), "OUT") for line in log_lines(py, "ERROR")
    ]
    assert log_lines(nat, "terminated by") == log_lines(py, "terminated by")


@pytest.mark.slow
def test_an_interrupt_stops_the_native_loop_at_the_next_point_with_every_row_kept(tmp_path):
    path = write(
        tmp_path,
        """
        time: {start: 0.0, stop: 4000.0, step: 0.001}
        model: {preset: paper, modes: 2, zeta: 0.01}
        engine: native
        slaves:
          plant: {type: fmu, fmu: builtin:SLFMPlant}
        signals:
          tau: {type: sine, amplitude: 0.5, frequency: 2.0}
        connections:
          - tau -> plant.tau
        record: {signals: [plant.theta_t], decimation: 3}
        """,
    )
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "orchestrator", "run", str(path), "--out", str(out), "--no-plots", "--quiet"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while not (out / "results.csv").exists() or (out / "results.csv").stat().st_size < 100_000:
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=60)
    assert proc.returncode == 130
    run_info = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]
    assert run_info["status"] == "interrupted"
    ticks = run_info["ticks"]
    assert 0 < ticks < 4_000_000
    assert run_info["error"] == f"interrupted (SIGINT) at t = {ticks * 0.001:.6g} s"
    lines = (out / "results.csv").read_text().splitlines()
    assert len(lines) - 1 == (ticks - 1) // 3 + 1  # every tick before the interrupted one, every third recorded
    assert float(lines[-1].split(",")[0]) == 0.001 * ((ticks - 1) // 3 * 3)
    assert log_lines(out, "engine:") == ["INFO [main] engine: native"]


# ------------------------------------------------------------------------------------------- the choice
PYTHON_SLAVE = """
time: {start: 0.0, stop: 0.1, step: 0.01}
engine: ENGINE
slaves:
  p: {type: python, class: "mock_slaves:Gain"}
  q: {type: python, class: "mock_slaves:Gain"}
signals:
  u: {type: constant, value: 1.0}
connections:
  - u -> p.u
  - p.y -> q.u
"""


def test_auto_falls_back_to_python_and_says_why(tmp_path):
    out = tmp_path / "out"
    assert run(write(tmp_path, PYTHON_SLAVE.replace("ENGINE", "auto")), out) == 0
    (line,) = log_lines(out, "engine:")
    assert line == "INFO [main] engine: python (auto fell back: slave p is a Python slave (mock_slaves:Gain))"


def test_engine_native_that_cannot_run_natively_is_exit_2_naming_the_slave(tmp_path, capsys):
    path = write(tmp_path, PYTHON_SLAVE.replace("ENGINE", "native"))
    assert run(path, tmp_path / "out") == 2
    err = capsys.readouterr().err
    assert "engine: the native engine cannot run this scenario: slave p is a Python slave (mock_slaves:Gain)" in err
    assert not (tmp_path / "out" / "results.csv").exists()


def test_each_reason_to_fall_back_is_named(tmp_path, fmus):
    base = loop_scenario(tmp_path, fmus)
    cases = {
        "slaves.a.sandbox=true": "slave a runs in a sandbox process",
        "slaves.a.interface=model-exchange": "slave a is a Model Exchange FMU",
        "realtime.enabled=true": "the run is paced in real time",
        "events.0={time: 0.5, fault: {target: a.theta_t, kind: bias, value: 1.0}}": "injects a sensor fault",
    }
    for override, reason in cases.items():
        (scn,) = load_scenario(base, [override])
        with pytest.raises(ScenarioError, match=f"engine: the native engine cannot run this scenario: .*{reason}"):
            load_scenario(base, [override, "engine=native"])
        if scn.realtime is not None or scn.events[0].get("fault"):
            continue  # the runner attaches the pacer and the fault's hook; the validation refused them above
        master = build_native_master(scn)
        try:
            engine, why = master.engine_choice()
            assert engine == "python" and reason in why
        finally:
            master.close()


def test_no_compiler_falls_back_and_native_is_refused(tmp_path, fmus, monkeypatch):
    path = write(
        tmp_path,
        f"""
        time: {{start: 0.0, stop: 0.1, step: 0.01}}
        slaves:
          ft: {{type: fmu, fmu: {fmus["Typed2"]}}}
        signals:
          u: {{type: constant, value: 1.0}}
        connections:
          - u -> ft.r_in
        record: {{signals: [ft.r_out]}}
        """,
    )
    from orchestrator.engine import native_loop

    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path / "empty-cache"))
    monkeypatch.setenv("CC", "no-such-compiler-slfm")
    native._compiler.cache_clear()
    native_loop.library.cache_clear()
    try:
        (scn,) = load_scenario(path)
        master = build_native_master(scn)
        engine, why = master.engine_choice()
        assert engine == "python" and "the native loop cannot be built here" in why and "no-such-compiler-slfm" in why
        master.engine = "native"
        with pytest.raises(EngineError, match="engine: native cannot run this scenario: the native loop cannot be"):
            master.engine_choice()
        master.close()
    finally:
        native_loop.library.cache_clear()
        native._compiler.cache_clear()


def test_a_master_built_for_a_sweep_is_native(tmp_path, fmus):
    (scn,) = load_scenario(loop_scenario(tmp_path, fmus))
    from orchestrator.run.runner import simulate

    result = simulate(scn)
    assert result["run"]["status"] == "completed"
    assert result["run"]["engine"] == "native"
    master = build_native_master(scn)
    assert isinstance(master, NativeMaster) and master.engine_choice() == ("native", None)
    master.close()


# ------------------------------------------------------------------------------------------- memory
@pytest.mark.slow
def test_the_native_loop_allocates_nothing_per_step(tmp_path, fmus):
    """Every allocation in the process is counted (a malloc hook, LD_PRELOAD) while the C loop runs: none,
    over three FMUs, every signal, events and the recorder's flushes, for a short and a ten times longer run."""
    if sys.platform != "linux":
        pytest.skip("the malloc hook is glibc's (LD_PRELOAD)")
    hook = native.compile_c([ROOT / "tests/native/alloc_counter.c"], tmp_path / "alloc_counter.so", libraries=())
    path = loop_scenario(tmp_path, fmus)
    env = {**os.environ, "PYTHONPATH": str(ROOT), "LD_PRELOAD": str(hook)}
    probe = [sys.executable, str(ROOT / "tests/native/alloc_probe.py"), str(path), str(tmp_path / "runs"), "2", "20"]
    proc = subprocess.run(probe, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert result["control"] >= 1  # the hook counts
    short, long = result["2"], result["20"]
    assert short["engine"] == long["engine"] == "native"
    assert (short["ticks"], long["ticks"]) == (2000, 20000)
    assert long["calls"] > short["calls"] > 4  # split at the three events and at the recorder's flushes
    assert short["allocations"] == long["allocations"] == 0


# ------------------------------------------------------------------------------------------- sweeps
SWEPT = """
name: swept
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper, modes: 2, zeta: 0.01}
slaves:
  plant: {type: fmu, fmu: builtin:SLFMPlant}
signals:
  tau: {type: step, time: 0.1, before: 0.0, after: 0.2}
connections:
  - tau -> plant.tau
metrics:
  step:
    tip: {signal: plant.theta_t, target: 0.05}
sweep:
  parameters:
    signals.tau.after: {values: [0.05, 0.1, 0.2]}
    slaves.plant.parameters.zeta1: {values: [0.01, 0.05]}
"""


@pytest.mark.slow
def test_a_sweep_runs_natively_in_every_worker_with_the_python_masters_table(tmp_path):
    from orchestrator.studies.sweep import read_table, run_sweep

    path = write(tmp_path, SWEPT)
    tables = {}
    for engine in ("python", "auto"):
        run_sweep(path, tmp_path / engine, [f"engine={engine}"], workers=2, progress=False, plots=False)
        tables[engine] = read_table(tmp_path / engine / "sweep.csv")
    assert len(tables["auto"]) == len(tables["python"]) == 6
    assert {r["run.engine"] for r in tables["auto"]} == {"native"}
    assert {r["run.engine"] for r in tables["python"]} == {"python"}
    assert all(r["status"] == "completed" and r["tip.ise"] != "" for r in tables["auto"])

    def result(row: dict) -> dict:
        return {k: v for k, v in row.items() if k not in ("run.wall_time_s", "run.engine")}

    assert [result(r) for r in tables["auto"]] == [result(r) for r in tables["python"]]


# ------------------------------------------------------------------------------------------- compiled
@pytest.mark.slow
@pytest.mark.parametrize("name", ["paper_regulation", "paper_comparison", "quanser_regulation"])
def test_the_papers_loops_with_compiled_slaves_run_natively_with_the_python_masters_bytes(tmp_path, name):
    """The bundled scenarios with their observer and controllers compiled (every variant of the comparison):
    the native engine by default, and the Python master's results.csv and metrics.json on the same FMUs."""
    from compiled_scenarios import compiled_copy

    (tmp_path / "scenarios").mkdir()
    path = compiled_copy(name, tmp_path / "scenarios")
    py, nat = tmp_path / "python", tmp_path / "auto"
    assert run(path, py, "--set", "engine=python", "--set", "time.stop=3.0") == 0
    assert run(path, nat, "--set", "time.stop=3.0") == 0
    engines = {line.split("engine: ")[1] for line in log_lines(nat, "engine:")}
    assert engines == {"native"}
    csvs = sorted(p.relative_to(py) for p in py.rglob("results.csv"))
    assert csvs and csvs == sorted(p.relative_to(nat) for p in nat.rglob("results.csv"))
    for csv in csvs:
        assert (nat / csv).read_bytes() == (py / csv).read_bytes(), csv
    assert metrics(nat) == metrics(py)
    assert len(metrics(nat)["variants"]) == len(csvs)


def test_the_bundled_compiled_scenario_runs_natively_by_default():
    (scn,) = load_scenario(ROOT / "scenarios" / "paper_regulation_compiled.yaml")
    master = build_native_master(scn)
    try:
        assert scn.engine == "auto" and master.engine_choice() == ("native", None)
    finally:
        master.close()


@pytest.mark.slow
def test_an_fmu_hanging_inside_the_native_loop_is_named_and_its_rows_kept_after_a_second_signal(tmp_path, fmus):
    """Typed2 spins in C from t = 2.5 s; two SIGINTs end the process after the grace time, as on the
    Python master: the same message naming the slave's call, the same rows, the same tick count."""
    path = write(
        tmp_path,
        f"""
        time: {{start: 0.0, stop: 10.0, step: 0.001}}
        slaves:
          ft: {{type: fmu, fmu: {fmus["Typed2"]}, parameters: {{hang_time: 2.5}}}}
        signals:
          u: {{type: sine, amplitude: 1.0, frequency: 1.0}}
        connections:
          - u -> ft.r_in
        record: {{signals: [ft.r_out], flush_rows: 100000}}
        """,
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    found = {}
    for engine in ("python", "native"):
        out = tmp_path / engine
        cmd = [sys.executable, "-m", "orchestrator", "run", str(path), "--out", str(out), "--no-plots", "--quiet"]
        proc = subprocess.Popen([*cmd, "--set", f"engine={engine}"], env=env, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 60
        while "engine:" not in ((out / "run.log").read_text() if (out / "run.log").exists() else ""):
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
        time.sleep(2.0)  # well past t = 2.5 s on either engine
        proc.send_signal(signal.SIGINT)
        time.sleep(0.3)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        assert proc.returncode == 130
        found[engine] = (err.decode().strip().splitlines()[-1], metrics(out), (out / "results.csv").read_bytes())
    assert found["native"] == found["python"]
    message, doc, rows = found["native"]
    why = "slave ft (FMUSlave.do_step) did not return within 1 s, so the process ended"
    assert message == f"slfm: interrupted: SIGINT twice; {why}"
    assert doc["variants"]["main"]["run"]["ticks"] == 2500 and rows.count(b"\n") == 2502
