"""Runs end to end: the command line, output files, failures, interruption, third-party FMUs, events."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from third_party_fmus import build_python_fmu

from orchestrator.cli import main
from orchestrator.results.recorder import read_csv

ROOT = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).parent
ENV = {**os.environ, "PYTHONPATH": f"{TESTS}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}

OPEN_LOOP = """
name: open_loop
time: {{stop: {stop}, step: 0.001}}
model: {{preset: paper, modes: 2}}
slaves:
  plant: {{type: fmu, fmu: "builtin:SLFMPlant"}}
signals:
  torque: {{type: step, time: 0.1, after: 0.02}}
connections:
  - torque -> plant.tau
record: {{flush_rows: 200}}
metrics:
  step:
    tip: {{signal: plant.theta_t, target: 0.0}}
  control: {{signal: plant.tau}}
"""


def write(tmp_path: Path, text: str, name: str = "scenario.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def run_failing(scenario: Path, capsys) -> tuple[str, np.ndarray]:
    """Run a scenario that must fail (exit 1): its standard error and the rows it kept."""
    out = scenario.parent / "failed"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots"]) == 1
    return capsys.readouterr().err, read_csv(out / "results.csv")[1]


def slfm(*args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "orchestrator", *args], capture_output=True, text=True, env=ENV, **kw)


@pytest.mark.slow
def test_run_writes_every_output_file(tmp_path):
    scenario = write(tmp_path, OPEN_LOOP.format(stop=1.0))
    out = tmp_path / "out"
    proc = slfm("run", str(scenario), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    for name in ("results.csv", "results.mat", "metrics.json", "scenario.resolved.yaml", "run.log", "plant.png"):
        assert (out / name).is_file(), name
    header, data = read_csv(out / "results.csv")
    assert header[0] == "time" and "plant.theta_t" in header and "torque.y" in header
    assert data.shape[0] == 1001
    np.testing.assert_array_equal(data[:, 0], np.arange(1001) * 0.001)
    # full precision: the CSV text reads back bit for bit equal to the binary doubles of the MAT file
    mat = scipy.io.loadmat(out / "results.mat")
    np.testing.assert_array_equal(mat["plant_theta_t"].ravel(), data[:, header.index("plant.theta_t")])
    assert data[-1, header.index("plant.theta_t")] != 0.0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["variants"]["main"]["run"]["status"] == "completed"
    assert metrics["variants"]["main"]["control"]["peak_abs"] == pytest.approx(0.02)
    # the open-loop response is the exact double integrator plus modes: theta = 0.5 tau / J_t t^2
    theta_rigid = data[:, header.index("plant.theta")]
    t = data[:, 0]
    expected = np.where(t > 0.1, 0.5 * 0.02 / 0.16866666666666666 * (t - 0.1) ** 2, 0.0)
    np.testing.assert_allclose(theta_rigid, expected, atol=1e-13)
    assert "plant parameters" in (out / "run.log").read_text()


def test_set_overrides_a_value_from_the_command_line(tmp_path):
    scenario = write(tmp_path, OPEN_LOOP.format(stop=0.5))
    out = tmp_path / "o"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--set", "signals.torque.after=0.04"]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["variants"]["main"]["control"]["peak_abs"] == pytest.approx(0.04)
    resolved = (out / "scenario.resolved.yaml").read_text()
    assert "after: 0.04" in resolved


@pytest.mark.slow
def test_relative_output_folder(tmp_path):
    scenario = write(tmp_path, OPEN_LOOP.format(stop=0.5))
    proc = slfm("run", str(scenario), "--out", "rel", "--no-plots", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    _, data = read_csv(tmp_path / "rel" / "results.csv")
    assert data.shape[0] == 501


@pytest.mark.slow
def test_build_fmu_command_builds_both_models(tmp_path):
    for model in ("SLFMPlant", "QuanserRFL"):
        proc = slfm("build-fmu", "--model", model, "--out", str(tmp_path / f"{model}.fmu"))
        assert proc.returncode == 0, proc.stderr
        assert (tmp_path / f"{model}.fmu").stat().st_size > 10_000


@pytest.mark.slow
def test_help_of_every_command():
    proc = slfm("hil-emulator", "--help")
    assert proc.returncode == 0 and "--stop-after" in proc.stdout
    for command in ("run", "validate", "info", "build-fmu", "sweep", "bench"):
        proc = slfm(command, "--help")
        assert proc.returncode == 0 and "usage: slfm" in proc.stdout
    assert slfm("frobnicate").returncode == 2


@pytest.mark.slow
def test_bench_prints_every_figure_as_json():
    """Structure and consistency only: timings belong in the benchmark, not in a test."""
    proc = slfm("bench", "--json", "--steps", "300", "--repeats", "1")
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    figures = ("closed_loop_us_per_step", "hand_loop_us_per_step", "single_fmu_us_per_step")
    figures += ("fmpy_hand_fmu_us_per_step", "controller_us_per_step", "observer_us_per_step")
    figures += ("sandboxed_fmu_us_per_step",)
    for key in figures:
        assert 0.0 < result[key] < 1e5, key
    assert result["overhead_ratio"] == result["closed_loop_us_per_step"] / result["hand_loop_us_per_step"]
    assert result["single_fmu_ratio"] == result["single_fmu_us_per_step"] / result["fmpy_hand_fmu_us_per_step"]
    # one repetition: the median of the paired quotients is that one quotient
    assert result["overhead_ratio_paired"] == result["overhead_ratio"]
    assert result["single_fmu_ratio_paired"] == result["single_fmu_ratio"]
    assert result["steps"] == 300 and result["recorded_signals"] == 29
    assert result["slaves"] == ["controller", "plant", "observer", "theta_d"]
    # the native engine and the Python master on the same slaves, in the same run
    assert 0.0 < result["native_loop_us_per_step"] < 1e5
    assert 0.0 < result["compiled_python_master_us_per_step"] < 1e5
    ratio = result["compiled_python_master_us_per_step"] / result["native_loop_us_per_step"]
    assert result["native_vs_python_master"] == ratio == result["native_vs_python_master_paired"]
    assert result["native_speedup"] == result["closed_loop_us_per_step"] / result["native_loop_us_per_step"]
    assert result["native_speedup_paired"] == result["native_speedup"]
    assert result["ecos_us_per_step"] is None or result["ecos_us_per_step"] > 0.0, result.get("ecos_note")


def test_the_paired_ratio_cancels_a_slow_spell_that_the_ratio_of_medians_does_not():
    from orchestrator.studies.bench import _paired_ratio

    # the third repetition ran in a slow spell for both cases: 2x each time, paired
    closed, hand = [2.2, 2.2, 10.0], [2.0, 2.0, 9.0]
    assert _paired_ratio(closed, hand) == pytest.approx(1.1)
    assert _paired_ratio([2.0, 3.0, 10.0], [1.0, 3.0, 4.0]) == 2.0  # quotients 2, 1, 2.5


@pytest.mark.slow
def test_bench_of_another_scenario_and_of_a_missing_one(tmp_path):
    scenario = write(tmp_path, OPEN_LOOP.format(stop=1.0))
    proc = slfm("bench", "--json", "--steps", "200", "--repeats", "1", "--scenario", str(scenario))
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert result["slaves"] == ["plant", "torque"] and result["recorded_signals"] == 12
    assert "controller_us_per_step" not in result  # this scenario has none
    proc = slfm("bench", "--scenario", str(tmp_path / "missing.yaml"))
    assert proc.returncode == 2
    assert "missing.yaml" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("bench", "--steps", "-1"), "argument --steps: expected an integer >= 1, found -1"),
        (("bench", "--steps", "0"), "argument --steps: expected an integer >= 1, found 0"),
        (("bench", "--repeats", "two"), "argument --repeats: expected an integer >= 1, found 'two'"),
        (
            ("sweep", str(ROOT / "scenarios" / "fixed_time_sweep.yaml"), "--workers", "0"),
            "argument --workers: expected an integer",
        ),
        (
            ("sweep", str(ROOT / "scenarios" / "fixed_time_sweep.yaml"), "--dask-local", "-2"),
            "argument --dask-local: expected an",
        ),
    ],
)
def test_counts_below_one_are_refused_by_name(args, message):
    proc = slfm(*args)
    assert proc.returncode == 2
    assert message in proc.stderr and "Traceback" not in proc.stderr


def test_info_prints_order_and_delays():
    proc = slfm("info", str(ROOT / "scenarios" / "paper_regulation.yaml"))
    assert proc.returncode == 0, proc.stderr
    assert "evaluation order: controller -> plant -> observer -> theta_d" in proc.stdout
    assert "read first at each step (outputs without direct feedthrough): plant, observer, theta_d" in proc.stdout
    assert "controller.tau -> plant.tau   [same step (feedthrough)]" in proc.stdout
    assert "delayed signals: none" in proc.stdout


def test_nan_output_names_slave_time_and_variable(tmp_path, capsys):
    scenario = write(
        tmp_path,
        """
time: {stop: 3.0, step: 0.001}
slaves:
  controller: {type: python, class: "mock_slaves:Faulty", parameters: {fail_at: 1.234}}
record: {flush_rows: 100}
""",
    )
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots"]) == 1
    err = capsys.readouterr().err
    assert "slave controller.y failed at t = 1.234 s: output is nan" in err
    _, data = read_csv(out / "results.csv")
    assert data.shape[0] == 1234  # every computed step up to the failure
    assert data[-1, 0] == pytest.approx(1.233)
    metrics = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]
    assert metrics["status"] == "failed" and "output is nan" in metrics["error"]
    assert "failed at t = 1.234" in (out / "run.log").read_text()


def test_exception_in_a_python_slave_names_the_slave(tmp_path, capsys):
    scenario = write(
        tmp_path,
        """
time: {stop: 1.0, step: 0.01}
slaves:
  buggy: {type: python, class: "mock_slaves:Faulty", parameters: {fail_at: 0.5, mode: raise}}
""",
    )
    assert main(["run", str(scenario), "--out", str(tmp_path / "o"), "--no-plots"]) == 1
    err = capsys.readouterr().err
    assert "slave buggy failed at t = 0.5 s: ZeroDivisionError: division by zero in the slave's own code" in err


def test_fmu_error_carries_the_fmus_own_log(tmp_path, capsys):
    scenario = write(
        tmp_path,
        OPEN_LOOP.format(stop=1.0) + "events:\n  - {time: 0.5, set: {plant.J_t: -1.0}}\n",
    )
    err, data = run_failing(scenario, capsys)
    assert "slave plant.J_t failed at t = 0.5 s: setting J_t = -1.0 failed" in err
    assert "parameter J_t = -1 is invalid: expected a finite value > 0" in err  # the FMU's log line
    assert data[-1, 0] == pytest.approx(0.499)


def test_events_change_parameters_and_inject_faults(tmp_path):
    scenario = write(
        tmp_path,
        OPEN_LOOP.format(stop=1.0)
        + """
events:
  - {time: 0.3, set: {torque.after: 0.0}}
  - {time: 0.6, fault: {target: plant.theta_t, kind: bias, value: 0.5, duration: 0.2}}
  - {time: 0.9, fault: {target: plant.theta_c, kind: stuck}}
""",
    )
    out = tmp_path / "o"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots"]) == 0
    header, data = read_csv(out / "results.csv")
    col = {n: data[:, i] for i, n in enumerate(header)}
    k = lambda t: round(t * 1000)  # noqa: E731
    assert col["torque.y"][k(0.299)] == 0.02 and col["torque.y"][k(0.3)] == 0.0
    assert col["plant.theta_t"][k(0.6)] - col["plant.theta"][k(0.6)] == pytest.approx(0.5, abs=0.01)
    assert col["plant.theta_t"][k(0.8)] - col["plant.theta"][k(0.8)] == pytest.approx(0.0, abs=0.01)
    assert np.all(col["plant.theta_c"][k(0.9) :] == col["plant.theta_c"][k(0.9)])
    log = (out / "run.log").read_text()
    assert "t = 0.6 s: fault bias (0.5) on plant.theta_t" in log and "fault on plant ended" in log


PY = ("--set", "engine=python")


def _start_long_run(tmp_path: Path) -> tuple[subprocess.Popen, Path]:
    scenario = write(tmp_path, OPEN_LOOP.format(stop=600.0))
    out = tmp_path / "out"
    proc = subprocess.Popen(
        # the Python master (the native engine runs this loop in under a second; tests/test_native_engine.py)
        [sys.executable, "-m", "orchestrator", "run", str(scenario), "--out", str(out), "--no-plots", "--quiet", *PY],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=ENV,
    )
    deadline = time.monotonic() + 60
    while not (out / "results.csv").exists() or (out / "results.csv").stat().st_size < 50_000:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline
        time.sleep(0.05)
    time.sleep(random.uniform(0.0, 1.0))
    return proc, out


def _check_rows(path: Path) -> np.ndarray:
    header, data = read_csv(path)
    assert header[0] == "time"
    assert data.shape[0] > 200
    np.testing.assert_allclose(data[:, 0], np.arange(data.shape[0]) * 0.001, rtol=0, atol=1e-12)
    assert np.all(np.isfinite(data))
    return data


@pytest.mark.slow
def test_sigint_stops_cleanly_and_keeps_every_step(tmp_path):
    proc, out = _start_long_run(tmp_path)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    assert "interrupted (SIGINT) at t = " in stderr
    data = _check_rows(out / "results.csv")
    metrics = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]
    assert metrics["status"] == "interrupted"
    assert metrics["ticks"] == data.shape[0]  # every tick recorded, none lost at the interruption
    assert scipy.io.loadmat(out / "results.mat")["time"].size == data.shape[0]


@pytest.mark.slow
def test_sigkill_leaves_a_readable_csv_up_to_the_last_flush(tmp_path):
    proc, out = _start_long_run(tmp_path)
    proc.kill()
    proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    time.sleep(0.5)  # the CSV sink finishes what it was sent after the simulation died
    _check_rows(out / "results.csv")  # whole rows, consecutive times from t = 0
    assert (out / "results.csv").read_text().endswith("\n")


STOP_FMI3 = """
from pythonfmu3 import Fmi3Causality, Fmi3Slave, Float64
from pythonfmu3.fmi3slave import Fmi3StepResult


class Stop3(Fmi3Slave):
    description = "asks to terminate at t >= 0.2"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.y = 0.0
        self.register_variable(Float64("y", causality=Fmi3Causality.output))

    def do_step(self, current_time, step_size):
        self.y = current_time
        if current_time >= 0.2:
            self.log("giving up at %s" % current_time)
            return Fmi3StepResult(terminateSimulation=True)
        return True
"""


def test_an_fmi3_fmu_asking_to_terminate_ends_the_run_normally_with_its_reason(tmp_path, capsys):
    """FMI 3.0 terminateSimulation: not a failure (exit 0), every tick up to the time reached kept."""
    build_python_fmu(tmp_path, "pythonfmu3", STOP_FMI3, "Stop3")
    scenario = write(tmp_path, "time: {stop: 1.0, step: 0.01}\nslaves:\n  stop: {type: fmu, fmu: Stop3.fmu}\n")
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots"]) == 0
    printed = capsys.readouterr().out
    run = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]
    assert run["status"] == "terminated" and run["error"] is None
    assert "terminated by stop at t = 0.21 s: the FMU asked to terminate the simulation" in run["note"]
    assert run["note"] in printed
    data = read_csv(out / "results.csv")[1]
    np.testing.assert_allclose(data[:, 0], np.arange(22) * 0.01, rtol=0, atol=1e-12)  # up to 0.21, reached


GAIN = """
from {tool} import Fmi{v}Causality, Fmi{v}Slave, Fmi{v}Variability, {real}


class Gain{v}(Fmi{v}Slave):
    author = "slfm tests"
    description = "y = k u, computed in do_step"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u, self.k, self.y = 0.0, 3.0, 0.0
        self.register_variable({real}("u", causality=Fmi{v}Causality.input))
        self.register_variable({real}("k", causality=Fmi{v}Causality.parameter, variability=Fmi{v}Variability.tunable))
        self.register_variable({real}("y", causality=Fmi{v}Causality.output))

    def do_step(self, current_time, step_size):
        self.y = self.k * self.u
        return True
"""


@pytest.mark.slow
@pytest.mark.parametrize(("tool", "version", "real"), [("pythonfmu", 2, "Real"), ("pythonfmu3", 3, "Float64")])
def test_a_third_party_fmu_runs_in_a_scenario(tmp_path, tool, version, real):
    """A third-party FMU, FMI 2.0 or 3.0, in the same loop as our FMI 2.0 plant. The class names
    differ: both tools import the FMU's Python module into this process, by name."""
    build_python_fmu(tmp_path, tool, GAIN.format(tool=tool, v=version, real=real), f"Gain{version}")
    scenario = write(
        tmp_path,
        """
time: {stop: 0.5, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
  gain: {type: fmu, fmu: GAIN.fmu, parameters: {k: 2.5}}
signals:
  torque: {type: step, time: 0.1, after: 0.02}
connections:
  - torque -> plant.tau
  - plant.theta_t -> gain.u
record:
  signals: [gain.u, gain.y, plant.theta_t]
""".replace("GAIN", f"Gain{version}"),
    )
    info = slfm("info", str(scenario))
    assert info.returncode == 0, info.stderr
    assert "plant.theta_t -> gain.u" in info.stdout
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots"]) == 0
    header, data = read_csv(out / "results.csv")
    y, u = data[:, header.index("gain.y")], data[:, header.index("gain.u")]
    # computed inside do_step, so y(t_k+1) = k u(t_k): its own one-step lag; k = 2.5 was applied
    np.testing.assert_allclose(y[1:], 2.5 * u[:-1], rtol=1e-15, atol=0)
    assert u[-1] > 0.0
    bad = write(tmp_path, scenario.read_text().replace("[gain.u, gain.y", "[gain.v, gain.y"), "bad.yaml")
    proc = slfm("validate", str(bad))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "bad.yaml:12: record.signals[0]: gain has no input or output 'v'" in proc.stderr
