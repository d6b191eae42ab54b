"""The Quanser Rotary Flexible Link plant (voltage input), its modal mapping and the voltage slave."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu
from scipy.linalg import expm

from controllers.quanser import TorqueToVoltage
from fmus.build import ensure_builtin
from fmus.presets import preset
from fmus.quanser import QuanserParameters, design_parameters
from orchestrator.cli import main
from orchestrator.results.recorder import read_csv

ROOT = Path(__file__).resolve().parents[1]
RIG = QuanserParameters()


@pytest.fixture(scope="module")
def rig_fmu() -> str:
    return str(ensure_builtin("QuanserRFL"))


def rig_matrices(p: QuanserParameters, friction: bool = True):
    """x = [theta, alpha, theta', alpha'], u = torque before back-EMF and friction (independent of the C code)."""
    J = np.array([[p.J_eq + p.J_l, p.J_l], [p.J_l, p.J_l]])
    K = np.array([[0.0, 0.0], [0.0, p.K_s]])
    D = np.array([[p.damping if friction else 0.0, 0.0], [0.0, 0.0]])
    Ji = np.linalg.inv(J)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Ji @ K, -Ji @ D]])
    B = np.concatenate([np.zeros(2), Ji @ [1.0, 0.0]])
    return A, B


def open_rig(path: str, **start):
    desc = read_model_description(path)
    vr = {v.name: v.valueReference for v in desc.modelVariables}
    s = FMU2Slave(guid=desc.guid, unzipDirectory=extract(path), modelIdentifier="QuanserRFL", instanceName="rig")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in start.items():
        s.setReal([vr[k]], [v])
    s.exitInitializationMode()
    return s, vr


def test_fmpy_validate(rig_fmu):
    assert validate_fmu(rig_fmu) == []


@pytest.mark.slow
def test_stepping_equals_the_matrix_exponential(rig_fmu):
    A, B = rig_matrices(RIG)
    rng = np.random.default_rng(4)
    s, vr = open_rig(rig_fmu)
    x, t, worst = np.zeros(4), 0.0, 0.0
    while t < 5.0:
        h = float(rng.choice([1e-4, 1e-3, 2e-3, 0.01]))
        v = float(rng.uniform(-8.0, 8.0))
        s.setReal([vr["V"]], [v])
        s.doStep(t, h)
        M = np.zeros((5, 5))
        M[:4, :4], M[:4, 4] = A, B
        E = expm(M * h)
        x = E[:4, :4] @ x + E[:4, 4] * RIG.k_tau * v
        t += h
        got = s.getReal([vr["theta"], vr["alpha"], vr["dtheta"], vr["dalpha"]])
        worst = max(worst, float(np.max(np.abs(np.array(got) - x))))
    s.freeInstance()
    assert worst <= 1e-10, worst


def test_clamp_motor_torque_and_encoder(rig_fmu):
    s, vr = open_rig(rig_fmu, theta=0.01)
    s.setReal([vr["V"]], [25.0])
    assert s.getReal([vr["V_applied"]])[0] == 10.0
    assert s.getReal([vr["tau_motor"]])[0] == pytest.approx(RIG.k_tau * 10.0)
    s.setReal([vr["tau_d"]], [0.5])
    # the limited command without the disturbance (what an observer may be told)
    assert s.getReal([vr["tau_cmd"]])[0] == pytest.approx(RIG.k_tau * 10.0)
    q = 2 * math.pi / 4096
    theta_c = s.getReal([vr["theta_c"]])[0]
    assert theta_c == pytest.approx(round(0.01 / q) * q, abs=1e-15) and abs(theta_c - 0.01) <= q / 2
    s.freeInstance()


def test_bad_rig_parameter_is_refused(rig_fmu):
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        open_rig(rig_fmu, K_s=0.0)


def test_modal_form_has_the_same_transfer_function():
    """Without friction and back-EMF, the modal design model and the rig agree at every frequency."""
    A, B = rig_matrices(RIG, friction=False)
    C = np.array([[1.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]])  # tip, servo
    p = design_parameters(RIG, zeta=0.0)
    m = p.modes[0]
    Am = np.array([[0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -(m.omega**2), 0]], dtype=float)
    Bm = np.array([0, 1 / p.J_t, 0, m.dphi0])
    Cm = np.array([[1, 0, m.phil / p.l, 0], [1, 0, m.dphi0, 0]])
    for w in (0.3, 3.0, 17.0, 50.0, 200.0):
        g = C @ np.linalg.solve(1j * w * np.eye(4) - A, B)
        gm = Cm @ np.linalg.solve(1j * w * np.eye(4) - Am, Bm)
        np.testing.assert_allclose(g, gm, rtol=1e-9)
    assert preset("quanser", 1).modes[0].omega == pytest.approx(m.omega)
    with pytest.raises(ValueError, match=r"the 'quanser' preset is the lumped rig: modes must be 1"):
        preset("quanser", 2)


def test_torque_to_voltage_inverts_the_motor_model():
    slave = TorqueToVoltage("v")
    slave.setup(0.0, {"model": design_parameters()})
    slave.bind(["tau", "dtheta", "dp1"], ["V", "tau_eff"])
    slave.set_inputs([0.05, 2.0, 0.01])
    v, tau_eff = slave.get_outputs()
    rate = 2.0 + design_parameters().modes[0].dphi0 * 0.01
    assert RIG.k_tau * v - RIG.damping * rate == pytest.approx(0.05)
    assert tau_eff == pytest.approx(0.05)
    slave.set_inputs([10.0, 0.0, 0.0])
    v, tau_eff = slave.get_outputs()
    assert v == 10.0 and tau_eff == pytest.approx(RIG.k_tau * 10.0)  # clamped: the observer is told


@pytest.mark.slow
def test_quanser_regulation_in_simulation_and_through_the_emulator(tmp_path):
    sim = tmp_path / "sim"
    assert (
        main(
            [
                "run",
                str(ROOT / "scenarios/quanser_regulation.yaml"),
                "--out",
                str(sim),
                "--quiet",
                "--set",
                "time.stop=4.0",
            ]
        )
        == 0
    )
    m = json.loads((sim / "metrics.json").read_text())["variants"]["main"]
    assert m["tip"]["settling_time"] <= 3.0 and abs(m["tip"]["final_error"]) < 5e-3
    assert m["control"]["peak_abs"] < 10.0  # within the amplifier
    hil = tmp_path / "hil"
    assert (
        main(
            [
                "run",
                str(ROOT / "scenarios/quanser_hil.yaml"),
                "--out",
                str(hil),
                "--quiet",
                "--no-plots",
                "--set",
                "time.stop=4.0",
                "--set",
                "slaves.plant.hil.watchdog.misses=500",  # the watchdog is not under test here
                "--set",
                "slaves.plant.hil.watchdog.timeout=1.0",
            ]
        )
        == 0
    )
    hm = json.loads((hil / "metrics.json").read_text())["variants"]["main"]
    assert hm["hil"]["watchdog_tripped"] == 0.0
    h_names, a = read_csv(hil / "results.csv")
    s_names, b = read_csv(sim / "results.csv")
    diff = a[:, h_names.index("plant.theta_t")] - b[:, s_names.index("plant.theta_t")]
    # the free-running link adds one to two periods of delay, more on a loaded machine
    assert float(np.sqrt(np.mean(diff**2))) < 2e-2
    assert hm["tip"]["settling_time"] is not None and hm["tip"]["settling_time"] <= 3.0
