"""The plant as an FMI 3.0 FMU: the same physics and instance rules as the FMI 2.0 build."""

from __future__ import annotations

import filecmp
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from fmus import fmi_xml
from fmus import model_description as md
from fmus.build import build_model, ensure_builtin, main, quanser_spec
from orchestrator.cli import main as slfm

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def fmu3() -> str:
    return str(ensure_builtin("SLFMPlant", 2, fmi_version=3))


@pytest.fixture(scope="module")
def fmu2() -> str:
    return str(ensure_builtin("SLFMPlant", 2))


class Logged3:
    """An FMI 3.0 log callback that keeps the FMU's messages."""

    def __init__(self) -> None:
        self.messages: list[str] = []

    def __call__(self, env, status, category, message) -> None:
        self.messages.append(message.decode())


def open3(path: str, log: Logged3 | None = None, token: str | None = None) -> tuple[FMU3Slave, dict[str, int]]:
    desc = read_model_description(path)
    slave = FMU3Slave(
        guid=token or desc.guid,
        unzipDirectory=extract(path),
        modelIdentifier=desc.coSimulation.modelIdentifier,
        instanceName="plant3",
    )
    slave.instantiate(logMessage=log)
    return slave, {v.name: v.valueReference for v in desc.modelVariables}


@pytest.mark.slow
def test_fmpy_validates_the_fmi3_builds(tmp_path, fmu3):
    quanser = build_model(quanser_spec(), tmp_path / "QuanserRFL_fmi3.fmu", fmi_version=3)
    for path in (fmu3, str(quanser)):
        assert validate_fmu(path) == [], path
        proc = subprocess.run([sys.executable, "-m", "fmpy", "validate", path], capture_output=True, text=True)
        assert proc.returncode == 0 and "No problems found" in proc.stdout, proc.stdout + proc.stderr


def test_the_fmi3_description_declares_the_same_variables_plus_time(fmu2, fmu3):
    d2, d3 = read_model_description(fmu2), read_model_description(fmu3)
    assert d3.fmiVersion == "3.0" and d3.coSimulation is not None and d3.modelExchange is not None
    v2 = {v.name: (v.valueReference, v.causality, v.variability, v.start) for v in d2.modelVariables}
    v3 = {v.name: (v.valueReference, v.causality, v.variability, v.start) for v in d3.modelVariables}
    time = v3.pop("time")
    assert time[:2] == (fmi_xml.TIME_VR, "independent")
    assert {n: (vr, c, var) for n, (vr, c, var, _) in v3.items()} == {
        n: (vr, c, var) for n, (vr, c, var, _) in v2.items()
    }
    assert all(float(v3[n][3]) == float(v2[n][3]) for n in v2 if v2[n][3] is not None)
    # FMI 3.0 names the state a derivative belongs to by value reference
    by_name = {v.name: v for v in d3.modelVariables}
    assert by_name["der(p1)"].derivative.name == "p1"
    assert [u.variable.name for u in d3.outputs] == [u.variable.name for u in d2.outputs]
    assert d3.guid != d2.guid  # another binary, another token


@pytest.mark.parametrize("kind", ["CoSimulation", "ModelExchange"])
def test_fmi3_and_fmi2_builds_agree_bit_for_bit_through_fmpy(fmu2, fmu3, kind):
    signal = np.array([(0.0, 0.5, 0.0), (1.0, -0.2, 0.05)], dtype=[("time", float), ("tau", float), ("tau_d", float)])
    out = ["theta_t", "theta_c", "tau_applied", "tau_cmd", "p1", "dp2"]
    r2, r3 = (
        simulate_fmu(
            f,
            fmi_type=kind,
            stop_time=2.0,
            output_interval=1e-3,
            input=signal,
            output=out,
            start_values={"tau_max": 0.3},
        )
        for f in (fmu2, fmu3)
    )
    for name in out:
        assert np.array_equal(r2[name], r3[name]), name
    assert abs(r3["theta_t"][-1]) > 0.1  # the input did move the link
    # tau_cmd is the limited command without the disturbance: what an observer may be told
    # (FMPy interpolates the input linearly from t = 0 to 1 and holds it after)
    early, late = r3["time"] < 0.25, r3["time"] > 1.01
    assert np.all(r3["tau_cmd"][early] == 0.3) and np.all(r3["tau_cmd"][late] == -0.2)
    assert np.allclose(r3["tau_applied"][late], -0.15)
    assert np.all(np.abs(r3["tau_cmd"]) <= 0.3) and np.max(r3["tau_applied"] - r3["tau_cmd"]) == pytest.approx(0.05)


def test_an_fmi3_plant_runs_the_paper_scenario_like_the_fmi2_plant(tmp_path, fmu3):
    runs = {}
    for label, plant in (("fmi2", "builtin:SLFMPlant"), ("fmi3", fmu3)):
        code = slfm(
            [
                "run",
                str(ROOT / "scenarios" / "paper_regulation.yaml"),
                "--out",
                str(tmp_path / label),
                "--no-plots",
                "--quiet",
                "--set",
                "time.stop=2.0",
                "--set",
                f"slaves.plant.fmu={plant}",
            ]
        )
        assert code == 0
        runs[label] = tmp_path / label / "results.csv"
    assert filecmp.cmp(runs["fmi2"], runs["fmi3"], shallow=False)


def test_fmi3_instance_rules_and_messages(fmu3):
    log = Logged3()
    slave, vr = open3(fmu3, log)
    with pytest.raises(Exception, match="fmi3DoStep"):
        slave.doStep(0.0, 1e-3)
    assert "fmi3DoStep: expected state StepMode but was Instantiated" in log.messages
    slave.reset()
    slave.enterInitializationMode(startTime=0.5)
    slave.exitInitializationMode()
    slave.setFloat64([vr["tau"]], [0.3])
    for k in range(10):
        slave.doStep(0.5 + k * 1e-3, 1e-3)
    assert slave.getFloat64([fmi_xml.TIME_VR])[0] == pytest.approx(0.51, abs=1e-12)
    with pytest.raises(Exception, match="fmi3SetFloat64"):
        slave.setFloat64([fmi_xml.TIME_VR], [3.0])
    assert any("value reference 0 is the time, which is not settable" in m for m in log.messages)
    slave.reset()
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    with pytest.raises(Exception, match="fmi3SetFloat64"):
        slave.setFloat64([vr["tau"]], [math.nan])
    assert any("input tau = nan is invalid" in m for m in log.messages), log.messages
    slave.reset()
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    with pytest.raises(Exception, match="fmi3DoStep"):
        slave.doStep(0.25, 1e-3)
    assert any("fmi3DoStep: currentCommunicationPoint = 0.25 but the FMU is at t = 0" in m for m in log.messages)
    slave.freeInstance()


def test_a_wrong_instantiation_token_is_refused_with_both_tokens(fmu3):
    log = Logged3()
    with pytest.raises(Exception, match="Failed to instantiate"):
        open3(fmu3, log, token="{00000000-0000-0000-0000-000000000000}")
    assert any("instantiationToken {00000000-0000-0000-0000-000000000000} does not match" in m for m in log.messages)


def test_fmi3_state_snapshots_replay_a_step_exactly(fmu3):
    slave, vr = open3(fmu3)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.setFloat64([vr["tau"]], [0.4])
    for k in range(50):
        slave.doStep(k * 1e-3, 1e-3)
    saved = slave.getFMUState()
    serialized = slave.serializeFMUState(saved)
    outs = [vr["theta_t"], vr["p1"]]

    def next_values(t: float) -> list[float]:
        slave.doStep(t, 1e-3)
        return slave.getFloat64(outs)

    first = next_values(0.05)
    slave.setFMUState(slave.deserializeFMUState(serialized))
    assert next_values(0.05) == first
    slave.setFMUState(saved)
    assert next_values(0.05) == first
    slave.freeFMUState(saved)
    slave.terminate()
    slave.freeInstance()


def test_build_fmu_command_writes_an_fmi3_fmu(tmp_path, capsys):
    out = tmp_path / "one_mode.fmu"
    assert main(["--modes", "1", "--fmi", "3", "--out", str(out)]) == 0
    desc = read_model_description(str(out))
    assert desc.fmiVersion == "3.0" and "p2" not in {v.name for v in desc.modelVariables}
    assert md.MODEL_IDENTIFIER == desc.coSimulation.modelIdentifier
    with pytest.raises(SystemExit):
        main(["--fmi", "4"])
    assert "invalid choice: 4" in capsys.readouterr().err


@pytest.mark.parametrize("version", [2, 3])
def test_slfm_info_shows_an_fmus_interface(fmu2, fmu3, version, capsys):
    assert slfm(["info", fmu3 if version == 3 else fmu2]) == 0
    out = capsys.readouterr().out
    assert f"FMI {version}.0, model SLFMPlant, generated by slfm-cosim" in out
    assert ("instantiation token {" if version == 3 else "GUID {") in out
    assert "interfaces: Co-Simulation (SLFMPlant), Model Exchange (SLFMPlant)" in out
    table = out[out.index("    name ") : out.index("  descriptions:")]
    rows = {line.split()[0]: line for line in table.splitlines()[1:]}
    real = "Float64" if version == 3 else "Real"
    assert rows["tau"].split()[:5] == ["tau", "1", real, "-", "input"] and re.search(
        r"N\.m +connect to it$", rows["tau"]
    )
    assert rows["theta_t"].split()[4] == "output" and rows["theta_t"].endswith("connect from it, record it")
    assert rows["J_t"].split()[4:7] == ["parameter", "tunable", "exact"]
    assert float(rows["J_t"].split()[7]) == pytest.approx(0.168667, rel=1e-5)
    if version == 3:  # the independent variable is listed, and not something to connect
        assert rows["time"].split()[4] == "independent" and rows["time"].endswith("no: independent")


def test_slfm_info_on_a_missing_or_broken_fmu_says_why(tmp_path, capsys):
    assert slfm(["info", str(tmp_path / "absent.fmu")]) == 2
    assert f"FMU file {tmp_path / 'absent.fmu'} does not exist" in capsys.readouterr().err
    broken = tmp_path / "broken.fmu"
    broken.write_bytes(b"PK\x03\x04 not really a zip")
    assert slfm(["info", str(broken)]) == 2
    assert f"{broken} is not a readable FMU" in capsys.readouterr().err


def test_an_fmu_given_where_a_scenario_is_expected_is_a_clear_error(fmu2, capsys):
    assert slfm(["run", fmu2]) == 2
    err = capsys.readouterr().err
    assert "not a text file (byte" in err and "expected a YAML scenario" in err
    assert "`slfm info` shows its variables" in err and "Traceback" not in err


def test_the_hil_emulator_serves_an_fmi3_plant(tmp_path, fmu3):
    code = slfm(
        [
            "run",
            str(ROOT / "scenarios" / "hil_loopback.yaml"),
            "--out",
            str(tmp_path / "hil3"),
            "--no-plots",
            "--quiet",
            "--set",
            "time.stop=0.5",
            "--set",
            f"slaves.plant.hil.emulator.plant={fmu3}",
            # the watchdog is not under test here
            "--set",
            "slaves.plant.hil.watchdog.misses=500",
            "--set",
            "slaves.plant.hil.watchdog.timeout=1.0",
        ]
    )
    assert code == 0
    m = json.loads((tmp_path / "hil3" / "metrics.json").read_text())["variants"]["main"]
    assert m["hil"]["received"] > 400 and m["hil"]["invalid"] == 0.0
