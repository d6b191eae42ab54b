"""sandbox: true: an FMU that crashes or hangs ends the run with a named error; results are kept."""

from __future__ import annotations

import filecmp
import json
import subprocess
import sys
from pathlib import Path

import pytest
from third_party_fmus import build_python_fmu

from orchestrator.cli import main
from orchestrator.results.recorder import read_csv

ROOT = Path(__file__).resolve().parents[1]

# y = u until t = FAIL_AT; then a real fault of a third-party FMU: a null-pointer read or a hang.
FAULTY = """
import ctypes
import time

from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class {name}(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.y = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        if current_time >= 0.3:
            {fault}
        self.y = self.u
        return True
"""


def scenario(tmp_path: Path, fmu: str, sandbox: bool, timeout: float = 30.0) -> Path:
    path = tmp_path / "loop.yaml"
    path.write_text(
        "time: {stop: 1.0, step: 0.001}\n"
        "slaves:\n"
        '  plant: {type: fmu, fmu: "builtin:SLFMPlant"}\n'
        f"  faulty: {{type: fmu, fmu: {fmu}, sandbox: {str(sandbox).lower()}, sandbox_timeout: {timeout}}}\n"
        "signals:\n"
        "  torque: {type: step, time: 0.1, after: 0.02}\n"
        "connections:\n"
        "  - torque -> plant.tau\n"
        "  - plant.theta_t -> faulty.u\n"
    )
    return path


def test_a_crashing_fmu_in_a_sandbox_is_a_named_error_and_every_tick_is_kept(tmp_path, capsys):
    build_python_fmu(tmp_path, "pythonfmu", FAULTY.format(name="Crasher", fault="ctypes.string_at(0)"), "Crasher")
    out = tmp_path / "out"
    assert main(["run", str(scenario(tmp_path, "Crasher.fmu", True)), "--out", str(out), "--no-plots"]) == 1
    err = capsys.readouterr().err
    assert "slave faulty failed at t = 0.3 s: the FMU's process died (SIGSEGV) during the step from t = 0.3 s" in err
    assert "Fatal Python error: Segmentation fault" in err and "Crasher.py" in err  # where, from the child
    _, data = read_csv(out / "results.csv")
    assert data.shape[0] == 301 and data[-1, 0] == pytest.approx(0.3)  # t = 0 .. 0.3, nothing lost
    m = json.loads((out / "metrics.json").read_text())["variants"]["main"]
    assert m["run"]["status"] == "failed" and "SIGSEGV" in m["run"]["error"]


@pytest.mark.slow
def test_the_same_fmu_in_process_takes_the_whole_run_down(tmp_path):
    """Why the sandbox exists: in-process, the crash kills slfm (faulthandler at least says where)."""
    build_python_fmu(tmp_path, "pythonfmu", FAULTY.format(name="Crasher2", fault="ctypes.string_at(0)"), "Crasher2")
    path = scenario(tmp_path, "Crasher2.fmu", False)
    proc = subprocess.run(
        [sys.executable, "-m", "orchestrator", "run", str(path), "--out", str(tmp_path / "o"), "--no-plots"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == -11  # SIGSEGV
    assert "Segmentation fault" in proc.stderr and "do_step" in proc.stderr
    assert not (tmp_path / "o" / "metrics.json").exists()


def test_a_hanging_fmu_in_a_sandbox_is_killed_after_its_timeout(tmp_path, capsys):
    build_python_fmu(tmp_path, "pythonfmu", FAULTY.format(name="Hanger", fault="time.sleep(3600)"), "Hanger")
    out = tmp_path / "out"
    code = main(["run", str(scenario(tmp_path, "Hanger.fmu", True, timeout=1.0)), "--out", str(out), "--no-plots"])
    assert code == 1
    err = capsys.readouterr().err
    assert "slave faulty failed at t = 0.3 s: no answer within 1 s during the step from t = 0.3 s" in err
    assert "the FMU hangs; its process was killed" in err
    _, data = read_csv(out / "results.csv")
    assert data.shape[0] == 301


@pytest.mark.slow
def test_a_sandboxed_plant_gives_the_same_bits_and_the_same_fmu_errors(tmp_path):
    paper = ROOT / "scenarios" / "paper_regulation.yaml"
    for label, sandbox in (("inproc", "false"), ("sandbox", "true")):
        args = ["run", str(paper), "--out", str(tmp_path / label), "--no-plots", "--quiet"]
        assert main([*args, "--set", "time.stop=2.0", "--set", f"slaves.plant.sandbox={sandbox}"]) == 0
    assert filecmp.cmp(tmp_path / "inproc" / "results.csv", tmp_path / "sandbox" / "results.csv", shallow=False)
    # an error the FMU itself reports (a bad parameter mid-run) reads the same through the sandbox
    errors = {}
    for label, sandbox in (("inproc", "false"), ("sandbox", "true")):
        out = tmp_path / f"{label}_bad"
        args = ["run", str(paper), "--out", str(out), "--no-plots", "--quiet", "--set", "time.stop=1.0"]
        args += ["--set", f"slaves.plant.sandbox={sandbox}"]
        args += ["--set", "events=[{time: 0.5, set: {plant.J_t: -1.0}}]"]
        assert main(args) == 1
        errors[label] = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]["error"]
    assert errors["inproc"] == errors["sandbox"]
    assert "J_t" in errors["sandbox"] and "t = 0.5" in errors["sandbox"]


@pytest.mark.slow
def test_an_fmi3_fmu_runs_in_a_sandbox_too(tmp_path):
    from fmus.build import ensure_builtin

    fmu3 = ensure_builtin("SLFMPlant", 2, fmi_version=3)
    paper = ROOT / "scenarios" / "paper_regulation.yaml"
    for label, sets in (("fmi2", []), ("fmi3_boxed", [f"slaves.plant.fmu={fmu3}", "slaves.plant.sandbox=true"])):
        args = ["run", str(paper), "--out", str(tmp_path / label), "--no-plots", "--quiet", "--set", "time.stop=1.0"]
        assert main(args + [a for s in sets for a in ("--set", s)]) == 0
    assert filecmp.cmp(tmp_path / "fmi2" / "results.csv", tmp_path / "fmi3_boxed" / "results.csv", shallow=False)


def test_info_names_the_sandboxed_slaves(capsys):
    paper = str(ROOT / "scenarios" / "paper_regulation.yaml")
    assert main(["info", paper, "--set", "slaves.plant.sandbox=true", "--set", "slaves.plant.sandbox_timeout=5"]) == 0
    assert "in a sandbox (a child process each): plant (timeout 5 s)" in capsys.readouterr().out
    assert main(["info", paper]) == 0
    assert "sandbox" not in capsys.readouterr().out


def test_only_fmu_slaves_can_be_sandboxed(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "time: {stop: 1.0, step: 0.001}\n"
        "slaves:\n"
        "  pd: {type: python, class: 'controllers.pd:JointPD', sandbox: true}\n"
    )
    assert main(["validate", str(path)]) == 2
    assert f"{path}:3: slaves.pd.sandbox: has no effect on a slave of type python; only on type fmu" in (
        capsys.readouterr().err
    )


CRASH_AT = """
import ctypes

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class CrashAt(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.y = 0.0
        self.fail_at = 1.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))
        self.register_variable(
            Real("fail_at", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable)
        )

    def do_step(self, current_time, step_size):
        if current_time >= self.fail_at:
            ctypes.string_at(0)
        self.y = self.u
        return True
"""


@pytest.mark.slow
def test_a_sweep_replaces_a_sandbox_whose_fmu_crashed(tmp_path):
    from orchestrator.studies.sweep import read_table, run_sweep

    build_python_fmu(tmp_path, "pythonfmu", CRASH_AT, "CrashAt")
    path = scenario(tmp_path, "CrashAt.fmu", True)
    path.write_text(
        path.read_text() + "sweep:\n  mode: grid\n  parameters:\n"
        "    slaves.faulty.parameters.fail_at: {values: [0.2, 0.4, 0.6]}\n"
    )
    run_sweep(path, tmp_path / "sw", [], workers=1, progress=False, plots=False)
    rows = read_table(tmp_path / "sw" / "sweep.csv")
    assert [r["status"] for r in rows] == ["failed"] * 3
    # each run met its own crash: a dead sandbox reused would repeat the first run's error
    for row, t in zip(rows, ("0.2", "0.4", "0.6")):
        assert f"failed at t = {t} s: the FMU's process died (SIGSEGV)" in row["error"], row["error"]


def test_a_sandbox_whose_process_cannot_start_is_a_named_failure(tmp_path, monkeypatch, capsys):
    import orchestrator.slaves.fmu.sandbox as sandbox

    monkeypatch.setattr(sandbox.sys, "executable", "/bin/false")  # the child exits at once, code 1
    paper = str(ROOT / "scenarios" / "paper_regulation.yaml")
    args = ["run", paper, "--out", str(tmp_path / "o"), "--no-plots", "--quiet", "--set", "slaves.plant.sandbox=true"]
    assert main(args) == 1
    err = capsys.readouterr().err
    assert "slave plant failed at t = 0 s: the FMU's process exited with code 1 during bind" in err
    assert "Traceback" not in err
