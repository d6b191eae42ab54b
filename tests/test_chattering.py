"""Chattering metrics on signals with known answers, and the measurement and actuation effects."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from orchestrator.cli import main
from orchestrator.errors import ScenarioError
from orchestrator.results.chattering import chattering_metrics, cycle_period, highpass
from orchestrator.scenario.files import load_scenario
from orchestrator.slaves.effects import Actuator, OffsetSensor, Sensor, quantize
from orchestrator.studies.scaling import power_fit
from orchestrator.studies.sweep import read_table

ROOT = Path(__file__).resolve().parents[1]
H = 1e-3
T = np.arange(0, 4000) * H  # 4 s at 1 kHz: spectral lines every 0.25 Hz


def test_a_square_wave_of_known_period_and_amplitude():
    a, period = 0.3, 10  # samples: 100 Hz
    y = a * np.where((np.arange(len(T)) % period) < period // 2, 1.0, -1.0)
    m = chattering_metrics(T, y, 0.0, 10.0)
    assert m["cycle_samples"] == 10
    assert m["dominant_hz"] == pytest.approx(100.0)
    # the fundamental of a square wave sampled P times a period: 4 a / (P sin(pi / P)), 4 a / pi as P grows
    assert m["dominant_amplitude"] == pytest.approx(4 * a / (period * math.sin(math.pi / period)), rel=1e-3)
    switches = (len(T) - 1) // (period // 2)
    assert m["tv_rate"] == pytest.approx(2 * a * switches / (T[-1] - T[0]), rel=1e-12)
    assert m["amplitude"] == pytest.approx(a, rel=0.05) and m["ptp"] == pytest.approx(2 * a)
    assert m["hp_rms"] == pytest.approx(a, rel=0.02)


def test_a_period_two_cycle_at_the_nyquist_frequency():
    y = 0.5 + 0.01 * (-1.0) ** np.arange(len(T))
    m = chattering_metrics(T, y, 0.0, 10.0)
    assert m["cycle_samples"] == 2 and m["dominant_hz"] == pytest.approx(500.0)
    assert m["dominant_amplitude"] == pytest.approx(0.01, rel=1e-6)
    assert m["tv_rate"] == pytest.approx(0.02 / H, rel=1e-3) and m["ptp"] == pytest.approx(0.02)


def test_a_sine_reads_its_amplitude_and_a_slow_part_is_filtered_out():
    y = 0.2 * np.sin(2 * math.pi * 50.0 * T) + 3.0 * np.sin(2 * math.pi * 0.5 * T)
    m = chattering_metrics(T, y, 0.0, 10.0)
    assert m["dominant_hz"] == pytest.approx(50.0) and m["dominant_amplitude"] == pytest.approx(0.2, rel=0.01)
    assert m["amplitude"] == pytest.approx(0.2, rel=0.03) and m["hp_rms"] == pytest.approx(0.2 / math.sqrt(2), rel=0.02)
    assert m["cycle_samples"] == 20  # the 50 Hz part, 20 samples a period; the slow part is filtered out


def test_white_noise_of_known_variance():
    sigma = 0.05
    t = np.arange(200_000) * H
    y = np.random.default_rng(1).normal(0.0, sigma, len(t))
    m = chattering_metrics(t, y, 0.0, 10.0)
    # E|y_{k+1} - y_k| = 2 sigma / sqrt(pi); the high-pass keeps 490 of 500 Hz of a flat spectrum
    assert m["tv_rate"] == pytest.approx(2 * sigma / math.sqrt(math.pi) / H, rel=0.01)
    assert m["hp_rms"] == pytest.approx(sigma * math.sqrt(490 / 500), rel=0.01)
    assert math.isnan(m["cycle_samples"])


def test_the_window_the_target_and_short_or_resting_signals():
    y = np.where(T < 1.0, 50.0 * np.sin(7 * T), 1.0 + 0.001 * (-1.0) ** np.arange(len(T)))
    m = chattering_metrics(T, y, 1.0, 10.0, target=1.0)
    assert m["window_start"] == pytest.approx(1.0) and m["ptp"] == pytest.approx(0.002)
    assert m["tv_rate"] == pytest.approx(0.002 / H, rel=1e-3)
    assert all(math.isnan(v) for k, v in chattering_metrics(T, y, 3.995, 10.0).items() if k != "window_start")
    rest = chattering_metrics(T, np.full(len(T), 2.0), 0.0, 10.0)
    assert rest["tv_rate"] == 0.0 and rest["amplitude"] == 0.0 and math.isnan(rest["cycle_samples"])
    assert cycle_period(np.tile([0.0, 1.0, 1.0, 0.5, -1.0], 100), 1e-9) == 5


def test_a_sustained_cycle_is_found_with_its_frequency_and_a_decaying_one_or_noise_is_not():
    t = np.arange(0, 10.0, H)
    cycle = chattering_metrics(t, 100.0 + 4e-5 * np.sin(2 * math.pi * 9.5 * t), 5.0, 1.0, target=100.0)
    assert cycle["cycle_hz"] == pytest.approx(9.5, rel=1e-4) and cycle["cycle_amplitude"] == pytest.approx(
        4e-5, rel=1e-3
    )
    assert cycle["rms"] == pytest.approx(4e-5 / math.sqrt(2), rel=1e-3) and cycle["ptp"] == pytest.approx(
        8e-5, rel=1e-4
    )
    decay = chattering_metrics(t, 4e-5 * np.exp(-t) * np.sin(2 * math.pi * 9.5 * t), 5.0, 1.0)
    assert math.isnan(decay["cycle_hz"]) and math.isnan(decay["cycle_amplitude"]) and decay["rms"] > 0.0
    noise = chattering_metrics(t, np.random.default_rng(3).normal(0.0, 1.0, len(t)), 5.0, 1.0)
    assert math.isnan(noise["cycle_hz"]) and noise["rms"] == pytest.approx(1.0, rel=0.03)
    # a cycle of a billionth of the signal's size is its rounding, not a cycle
    rounding = chattering_metrics(t, 100.0 + 1e-8 * np.sin(2 * math.pi * 9.5 * t), 5.0, 1.0, target=100.0)
    assert math.isnan(rounding["cycle_hz"]) and rounding["ptp"] == pytest.approx(2e-8, rel=1e-3)


def test_a_cut_off_above_nyquist_is_refused():
    with pytest.raises(ValueError, match=r"high-pass cut-off 600 Hz: expected 0 < cut-off < 500 Hz \(Nyquist\)"):
        highpass(np.zeros(100), H, 600.0)


def test_a_scenario_cut_off_above_the_recording_nyquist_is_a_named_error(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(
        f"extends: {ROOT / 'scenarios/paper_regulation.yaml'}\n"
        "record: {decimation: 4}\n"
        "metrics:\n  chattering:\n    tau: {signal: controller.tau, highpass: 200.0}\n"
    )
    with pytest.raises(
        ScenarioError,
        match=r"c\.yaml:5: metrics\.chattering\.tau\.highpass: expected a cut-off below "
        r"the recording's Nyquist frequency 125 Hz .*found 200",
    ):
        load_scenario(path)


# ---------------------------------------------------------------- measurement and actuation effects
def _drive(slave, values, params, h=H):
    slave.setup(0.0, params)
    slave.bind(["u"], ["y"])
    out = []
    for k, u in enumerate(values):
        slave.set_inputs([u])
        out.append(slave.get_outputs()[0])
        slave.do_step(k * h, h)
    return np.array(out)


def test_sensor_delay_quantization_and_seeded_noise():
    u = np.linspace(0.0, 1.0, 50)
    delayed = _drive(Sensor("s"), u, {"delay_steps": 3})
    assert np.array_equal(delayed[3:], u[:-3]) and np.all(delayed[:3] == u[0])
    q = 2 * math.pi / 4096
    coded = _drive(Sensor("s"), u, {"counts": 4096})
    assert np.allclose(coded, np.round(u / q) * q, atol=0, rtol=0) and np.max(np.abs(coded - u)) <= q / 2
    noisy = _drive(Sensor("s"), np.zeros(20_000), {"noise_std": 0.01, "seed": 3})
    assert np.std(noisy) == pytest.approx(0.01, rel=0.02)
    assert np.array_equal(noisy, _drive(Sensor("s"), np.zeros(20_000), {"noise_std": 0.01, "seed": 3}))
    assert not np.array_equal(noisy, _drive(Sensor("s"), np.zeros(20_000), {"noise_std": 0.01, "seed": 4}))
    with pytest.raises(ValueError, match=r"give counts or quantum, not both"):
        _drive(Sensor("s"), u, {"counts": 10, "quantum": 0.1})


def _drive_offset(params, signal, base, h=H):
    slave = OffsetSensor("rig")
    slave.setup(0.0, params)
    slave.bind(["u", "base"], ["y", "y_base", "offset"])
    out = []
    for k, (u, b) in enumerate(zip(signal, base)):
        slave.set_inputs([u, b])
        out.append(slave.get_outputs())
        slave.do_step(k * h, h)
    return np.array(out)


def test_offset_sensor_quantizes_the_base_only_and_adds_the_gauge_reading():
    rng = np.random.default_rng(7)
    base = rng.uniform(-1.0, 1.0, 2000)
    offset = 1e-4 * rng.standard_normal(2000)  # a deflection far below one count
    q = 2 * math.pi / 4096
    y, y_base, read = _drive_offset({"counts": 4096}, base + offset, base).T
    assert np.array_equal(y_base, np.round(base / q) * q)
    assert np.allclose(read, offset, rtol=0, atol=1e-15) and np.array_equal(y, y_base + read)
    # the signal's error is the base's quantization error alone: at most half a count, however large the base
    assert np.max(np.abs(y - (base + offset))) <= q / 2 + 1e-15
    # the gauge: its own resolution, a residual bias and seeded noise, none of it on the base
    _, y_base2, coarse = _drive_offset({"offset_quantum": 1e-3, "offset_bias": 2e-3}, base + offset, base).T
    assert np.array_equal(y_base2, base) and set(np.round(coarse / 1e-3, 9)) <= {1.0, 2.0, 3.0}
    noisy = _drive_offset({"noise_std": 1e-3, "seed": 3}, np.zeros(20_000), np.zeros(20_000))
    assert np.std(noisy[:, 2]) == pytest.approx(1e-3, rel=0.02) and np.all(noisy[:, 1] == 0.0)
    assert np.array_equal(noisy, _drive_offset({"noise_std": 1e-3, "seed": 3}, np.zeros(20_000), np.zeros(20_000)))
    delayed = _drive_offset({"delay_steps": 2}, np.arange(10.0), -np.arange(10.0))
    assert np.array_equal(delayed[2:, 1], -np.arange(8.0)) and np.array_equal(delayed[2:, 0], np.arange(8.0))
    with pytest.raises(ValueError, match=r"give counts or quantum, not both"):
        _drive_offset({"counts": 10, "quantum": 0.1}, [0.0], [0.0])


def test_actuator_rate_limit_and_quantization():
    u = np.concatenate([np.zeros(5), np.ones(200)])
    y = _drive(Actuator("a"), u, {"rate_limit": 10.0})  # 0.01 per 1 ms step
    assert np.allclose(np.diff(y)[4:104], 0.01) and y[-1] == 1.0 and np.max(np.abs(np.diff(y))) <= 0.01 + 1e-15
    coarse = _drive(Actuator("a"), np.linspace(-0.02, 0.02, 41), {"quantum": 0.005})
    assert set(np.round(coarse / 0.005, 9)) <= set(range(-4, 5)) and quantize(0.0126, 0.005) == pytest.approx(0.015)


def test_effects_in_a_scenario_and_chattering_in_metrics_json(tmp_path):
    path = tmp_path / "fx.yaml"
    path.write_text(
        f"extends: {ROOT / 'scenarios/paper_regulation.yaml'}\n"
        "time: {stop: 4.0}\n"
        "slaves:\n"
        "  tip_sensor: {type: python, class: 'orchestrator.slaves.effects:Sensor',"
        " parameters: {noise_std: 1.0e-4, delay_steps: 1, seed: 5}}\n"
        "  joint_sensor: {type: python, class: 'orchestrator.slaves.effects:Sensor', parameters: {counts: 4096}}\n"
        "  motor: {type: python, class: 'orchestrator.slaves.effects:Actuator', parameters: {quantum: 1.0e-4}}\n"
        "connections:\n"
        "  - plant.theta_t -> tip_sensor.u\n  - tip_sensor.y -> observer.y1\n"
        "  - plant.theta_c -> joint_sensor.u\n  - joint_sensor.y -> observer.y2\n"
        "  - plant.tau_cmd -> observer.u\n"
        "  - observer.theta_hat -> controller.theta\n  - observer.dtheta_hat -> controller.dtheta\n"
        "  - observer.p1_hat -> controller.p1\n  - observer.dp1_hat -> controller.dp1\n"
        "  - theta_d -> controller.theta_d\n  - controller.tau -> motor.u\n  - motor.y -> plant.tau\n"
        "metrics:\n  chattering:\n    tau: {signal: motor.y}\n    tip: {signal: plant.theta_t, target: theta_d}\n"
        "plots: []\n"
    )
    runs = {}
    ideal = ["tip_sensor.parameters.noise_std=0", "joint_sensor.parameters.counts=0", "motor.parameters.quantum=0"]
    for label, sets in (("effects", []), ("ideal", ideal)):
        out = tmp_path / label
        args = ["run", str(path), "--out", str(out), "--quiet", "--no-plots"]
        assert main([*args, *(x for s in sets for x in ("--set", f"slaves.{s}"))]) == 0
        runs[label] = json.loads((out / "metrics.json").read_text())["variants"]["main"]
    m = runs["effects"]
    tau, tip = m["chattering"]["tau"], m["chattering"]["tip"]
    assert tau["window_start"] == pytest.approx(m["tip"]["settling_time"]) and m["tip"]["settling_time"] < 4.0
    assert tip["ptp"] > 0.0 and tau["hp_rms"] > 0.0
    # noise, encoder and torque quantization reach the torque: far more variation than without them
    # (measured: 12x the high-pass RMS, 1.6x the total variation, which the slow decay still dominates)
    assert tau["hp_rms"] > 5 * runs["ideal"]["chattering"]["tau"]["hp_rms"]
    assert tau["tv_rate"] > runs["ideal"]["chattering"]["tau"]["tv_rate"]


# ---------------------------------------------------------------- the discretization study
def test_power_fit():
    xs = [1e-4, 1e-3, 1e-2]
    slope, r2, n = power_fit(xs, [3.0 * x**1.5 for x in xs])
    assert slope == pytest.approx(1.5) and r2 == pytest.approx(1.0) and n == 3
    assert math.isnan(power_fit([1.0, 1.0], [2.0, 3.0])[0])
    assert power_fit([1.0, 10.0, -1.0, 100.0], [1.0, 10.0, 5.0, math.nan])[2] == 2


@pytest.mark.slow
def test_explicit_sign_chatters_with_an_amplitude_proportional_to_h_and_implicit_does_not(tmp_path):
    out = tmp_path / "disc"
    sets = [
        "sweep.variants=[proposed]",
        "sweep.parameters={time.step: {values: [0.001, 0.005]}, "
        "slaves.controller.parameters.switching: {values: [sign, implicit]}}",
        "time.stop=7.0",
    ]
    args = ["sweep", str(ROOT / "scenarios/discretization_sweep.yaml"), "--out", str(out), "--workers", "2"]
    assert main([*args, *(x for s in sets for x in ("--set", s))]) == 0
    rows = {
        (float(r["time.step"]), r["slaves.controller.parameters.switching"]): r for r in read_table(out / "sweep.csv")
    }

    def col(h, kind, key):
        return float(rows[(h, kind)][key])

    # measured: s3 amplitude 1.23e-4 and 6.12e-4 for sign (slope 1.0), 1.3e-7 and 4.5e-6 for implicit
    ratio = col(0.005, "sign", "chattering.surface.amplitude") / col(0.001, "sign", "chattering.surface.amplitude")
    assert 3.5 < ratio < 7.0
    for h in (0.001, 0.005):
        assert col(h, "implicit", "chattering.surface.amplitude") < 0.05 * col(
            h, "sign", "chattering.surface.amplitude"
        )
    # the torque's total variation per second: sign about 1/h, implicit not; measured ratio 126 at 5 ms
    assert col(0.005, "sign", "chattering.torque.tv_rate") > 30 * col(0.005, "implicit", "chattering.torque.tv_rate")
    assert col(0.001, "sign", "chattering.torque.tv_rate") > 2.5 * col(0.005, "sign", "chattering.torque.tv_rate")
    with open(out / "scaling.csv", newline="") as fh:
        slopes = {(r["series"], r["column"]): float(r["slope_against_time.step"]) for r in csv.DictReader(fh)}
    assert slopes[("proposed, sign", "chattering.surface.amplitude")] == pytest.approx(
        math.log10(ratio) / math.log10(5)
    )
    assert (out / "scaling.png").stat().st_size > 10_000


@pytest.mark.slow
def test_the_observer_loop_ends_in_a_limit_cycle_from_100_rad_at_1_ms(tmp_path):
    """The 9.5 Hz cycle of the fixed-time study (docs/sweeps.md): sustained, with |s3| beyond the
    0.05 boundary layer; gone without the second mode."""
    base = [
        "run", str(ROOT / "scenarios" / "fixed_time_sweep.yaml"), "--variant", "plant_observer",
        "--set", "signals.theta_d.value=100", "--no-plots", "--quiet",
    ]  # fmt: skip
    found = {}
    for name, extra in (("two_modes", []), ("one_mode", ["--set", "model.modes=1"])):
        assert main([*base, *extra, "--out", str(tmp_path / name)]) == 0
        metrics = json.loads((tmp_path / name / "metrics.json").read_text())
        found[name] = metrics["variants"]["plant_observer"]["chattering"]
    cycle = found["two_modes"]
    # measured: 9.51 Hz, tip peak-to-peak 8.1e-5 rad, s3 amplitude 0.080
    assert cycle["tip"]["cycle_hz"] == pytest.approx(9.5, abs=0.1)
    assert cycle["surface"]["cycle_hz"] == pytest.approx(cycle["tip"]["cycle_hz"], rel=1e-3)
    assert cycle["surface"]["cycle_amplitude"] > 0.05 and cycle["tip"]["ptp"] > 1e-5
    assert found["one_mode"]["tip"]["ptp"] < 1e-9 and found["one_mode"]["tip"]["cycle_hz"] is None  # NaN: JSON null
