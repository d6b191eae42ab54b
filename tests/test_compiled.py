"""The compiled observer and controllers (fmus/compiled.py, fmus/src/*.c) against their Python twins.

Every comparison runs a bundled scenario twice, with the Python slaves and with their compiled
twins (tests/compiled_scenarios.py), and asserts the largest difference of every recorded signal
(tip, torque, estimates, surfaces) and the metrics.
"""

from __future__ import annotations

import re
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from compiled_scenarios import SCENARIOS, compare_runs, compiled_copy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from fmus.build import build_model, compiled_spec, ensure_builtin
from fmus.compiled import LAWS, fmu_values, twin_class, variables
from fmus.presets import preset
from orchestrator.cli import main
from orchestrator.slaves.fmu import open_fmu
from orchestrator.slaves.fmu.clocks import read_clocks
from orchestrator.slaves.fmu.events import EventFMU3Slave

TOLERANCE = 1e-12


def test_paper_regulation_short_horizon_is_bit_identical(tmp_path):
    """Fast tier: the first 0.3 s of the paper loop, every recorded signal equal to the Python slaves'."""
    worst, a, b = compare_runs(
        SCENARIOS / "paper_regulation.yaml",
        compiled_copy("paper_regulation", tmp_path),
        tmp_path,
        "--set",
        "time.stop=0.3",
    )
    assert worst == 0.0
    assert a == b
    assert (
        b["variants"]["main"]["bounds"]["T_ftsmo"] > 0
    )  # the compiled twins report their Python class's design bounds


@pytest.mark.slow
@pytest.mark.parametrize("name", ["paper_regulation", "paper_comparison", "quanser_regulation", "observer_study"])
def test_bundled_scenarios_give_the_python_slaves_numbers(tmp_path, name):
    """Every variant: each recorded value within 1e-12 (in fact equal) and the same metrics.json."""
    worst, a, b = compare_runs(SCENARIOS / f"{name}.yaml", compiled_copy(name, tmp_path), tmp_path)
    assert worst <= TOLERANCE
    assert a == b


@pytest.mark.slow
def test_robust_variant_of_the_monte_carlo_study(tmp_path):
    worst, a, b = compare_runs(
        SCENARIOS / "robustness_montecarlo.yaml",
        compiled_copy("robustness_montecarlo", tmp_path),
        tmp_path,
        "--variant",
        "robust",
    )
    assert worst <= TOLERANCE
    assert a == b
    assert b["variants"]["robust"]["robustness"]["rho_max"] == a["variants"]["robust"]["robustness"]["rho_max"]


@pytest.mark.slow
@pytest.mark.parametrize("switching", ["sign", "sat", "tanh", "implicit"])
@pytest.mark.parametrize("step", ["1.0e-3", "5.0e-3"])
def test_discretization_sweep_switching_schemes(tmp_path, switching, step):
    """The discretization sweep's grid points, both controllers (NNTSM and linear SMC), every scheme."""
    worst, a, b = compare_runs(
        SCENARIOS / "discretization_sweep.yaml",
        compiled_copy("discretization_sweep", tmp_path),
        tmp_path,
        "--set",
        f"slaves.controller.parameters.switching={switching}",
        "--set",
        f"time.step={step}",
    )
    assert worst <= TOLERANCE
    assert a == b


def test_implicit_switching_at_another_step_is_bit_identical(tmp_path):
    """Fast tier: implicit switching (the reaching law solved in C as in Python) at h = 2 ms, 0.3 s."""
    worst, a, b = compare_runs(
        SCENARIOS / "paper_regulation.yaml",
        compiled_copy("paper_regulation", tmp_path),
        tmp_path,
        *("--set", "slaves.controller.parameters.switching=implicit"),
        *("--set", "time.step=0.002", "--set", "time.stop=0.3"),
    )
    assert worst == 0.0
    assert a == b


def _instance(name: str, version: int, values: dict[str, float]):
    fmu = str(ensure_builtin(name, 2, version))
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    cls = FMU3Slave if version == 3 else FMU2Slave
    slave = cls(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=name, instanceName=name)
    slave.instantiate()
    if version == 2:
        slave.setupExperiment(startTime=0.0)
    set_real = slave.setFloat64 if version == 3 else slave.setReal
    set_real([vr[k] for k in values], list(values.values()))
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, vr


@pytest.mark.parametrize("version", [2, 3])
def test_observer_own_discretization_is_within_1e_9_relative_of_python(version):
    """Without h_design the C code discretizes with its own matrix exponential (Taylor series with
    scaling and squaring) instead of scipy's (Pade). ||F h||_1 = 54 at h = 1 ms (the Kalman design
    with q4 = 1e10 is stiff), the two exponentials differ by 2e-13 in entries up to 50, and the
    observer carries that to ~4e-10 relative in its outputs over 2000 steps: within 1e-9, never the
    1e-12 a run at the step it was derived for gets (bit-identical, tests above)."""
    from controllers.observer import FixedTimeObserver
    from fmus.presets import preset

    model = preset("paper", 2)
    params = FixedTimeObserver.with_defaults({"model": model})
    values = fmu_values("FixedTimeObserver", params)  # no step: h_design = 0
    assert values["h_design"] == 0.0
    slave, vr = _instance("FixedTimeObserver", version, values)
    py = FixedTimeObserver("obs")
    py.set_clock([0.0])
    py.setup(0.0, {"model": model})
    rng = np.random.default_rng(3)
    get = slave.getFloat64 if version == 3 else slave.getReal
    set_ = slave.setFloat64 if version == 3 else slave.setReal
    outs = [v.name for v in FixedTimeObserver.OUTPUTS]
    worst = 0.0
    h = 1e-3
    for k in range(2000):
        u = [0.3 * np.sin(0.01 * k) + 1e-3 * rng.standard_normal(), 0.3 * np.sin(0.01 * k), 0.05 * np.cos(0.02 * k)]
        set_([vr["y1"], vr["y2"], vr["u"]], u)
        got = get([vr[o] for o in outs])
        want = py.output(k * h, u)
        worst = max(worst, max(abs(g - w) for g, w in zip(got, want)))
        py.update(k * h, h, u)
        slave.doStep(k * h, h)
    assert 0.0 < worst <= 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("name", list(LAWS))
@pytest.mark.parametrize("version", [2, 3])
def test_each_fmu_passes_fmpy_validate(name, version):
    fmu = ensure_builtin(name, 2, version)
    proc = subprocess.run(["fmpy", "validate", str(fmu)], capture_output=True, text=True)
    assert proc.returncode == 0 and "No problems found" in proc.stdout, proc.stdout + proc.stderr


@pytest.mark.parametrize("name", list(LAWS))
@pytest.mark.parametrize("version", [2, 3])
def test_each_fmu_carries_its_sources_and_exports_only_fmi_symbols(tmp_path, name, version):
    fmu = ensure_builtin(name, 2, version)
    with zipfile.ZipFile(fmu) as zf:
        names = zf.namelist()
        zf.extractall(tmp_path)
    assert f"sources/{LAWS[name].source}" in names and "sources/table_model.c" in names
    (library,) = tmp_path.glob("binaries/*/*.so")
    nm = subprocess.run(["nm", "-D", "--defined-only", str(library)], capture_output=True, text=True, check=True)
    exported = [line.split()[-1] for line in nm.stdout.splitlines() if line.split()[1] in "TDB"]
    prefix = f"fmi{version}"
    assert exported and all(s.startswith(prefix) for s in exported), exported
    md = read_model_description(str(fmu))
    assert md.modelExchange is None and md.coSimulation is not None
    units = {v.name: v.unit for v in md.modelVariables}
    assert units.get("tau", units.get("theta_hat", units.get("V"))) in ("N.m", "rad", "V")


def test_variables_match_the_python_twin_interface():
    """Inputs and outputs of each compiled law are its twin's, with the same units and feedthrough."""
    from fmus.plugin import _compiled_variables

    for name in LAWS:
        cls = twin_class(name)
        declared = _compiled_variables(name)
        for v in (*cls.INPUTS, *cls.OUTPUTS):
            assert declared[v.name].causality == v.causality
            assert declared[v.name].unit == v.unit, (name, v.name)
            assert declared[v.name].feedthrough == v.feedthrough, (name, v.name)
        assert {n for n, v in declared.items() if v.causality != "parameter"} == {
            v.name for v in (*cls.INPUTS, *cls.OUTPUTS)
        }
    assert [v.name for v in variables("JointPD")][:4] == ["theta_c", "theta_d", "tau", "rate"]


def test_unknown_parameter_of_a_compiled_model_is_named(tmp_path, capsys):
    text = compiled_copy("paper_regulation", tmp_path).read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("      eta: 0.05\n", "      eta: 0.05\n      etta: 1.0\n"))
    assert main(["validate", str(bad)]) == 2
    err = capsys.readouterr().err
    assert re.search(
        r"slaves\.controller\.parameters\.etta: the compiled model builtin:NestedTerminalSMC has no parameter "
        r"'etta'; did you mean 'eta'\? \(it takes the parameters of NestedTerminalSMC: switching, width",
        err,
    ), err


def test_twin_checks_apply_to_the_compiled_model(tmp_path, capsys):
    """The Python class's own checks (Theorem 1's eta > disturbance bound, exponents) name the key."""
    text = compiled_copy("paper_regulation", tmp_path).read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("      p: 0.5\n", "      p: 1.5\n"))
    assert main(["validate", str(bad)]) == 2
    assert "slaves.controller.parameters.p: expected 0 < p < 1 (eq. 14), found 1.5" in capsys.readouterr().err


def test_the_fmu_refuses_a_bad_value_with_the_variable_named(capfd):
    """Other importers set the FMU's own parameters: an unknown switching code is refused by name."""
    from fmpy.fmi1 import FMICallException

    values = fmu_values("NestedTerminalSMC", {**twin_class("NestedTerminalSMC").with_defaults({}), "model": None})
    fmu = str(ensure_builtin("NestedTerminalSMC"))
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="NestedTerminalSMC", instanceName="c")
    slave.instantiate(loggingOn=True)
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr[k] for k in values], list(values.values()))
    slave.setReal([vr["switching"]], [7.0])
    slave.enterInitializationMode()
    with pytest.raises(FMICallException, match="fmi2ExitInitializationMode failed"):
        slave.exitInitializationMode()
    assert "parameter switching = 7 is invalid: expected 0 (sign), 1 (sat), 2 (tanh) or 3 (implicit)" in (
        capfd.readouterr().out
    )
    with pytest.raises(FMICallException):  # a fixed parameter once running: refused too
        slave.setReal([vr["eta"]], [1.0])


def _running_controller(name: str) -> tuple[FMU2Slave, dict[str, int]]:
    values = fmu_values("NestedTerminalSMC", {**twin_class("NestedTerminalSMC").with_defaults({}), "model": None})
    fmu = str(ensure_builtin("NestedTerminalSMC"))
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="NestedTerminalSMC", instanceName=name)
    slave.instantiate(loggingOn=True)
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr[k] for k in values], list(values.values()))
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, vr


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_a_running_fmu_refuses_a_non_finite_input_by_name_and_keeps_the_last_value(capfd, bad):
    """Once running, only the inputs are checked again (the parameters passed at initialization): a
    value that is not finite is refused with the input named, whichever input it is, and the one
    before it stays; the instance is then in Error, as FMI asks."""
    from fmpy.fmi1 import FMICallException

    good, vr = _running_controller("good")
    inputs = ["theta", "dtheta", "p1", "dp1", "theta_d"]
    good.setReal([vr[n] for n in inputs], [0.1, 0.2, 0.01, 0.02, 0.5])
    expected = good.getReal([vr["tau"], vr["s3"]])
    capfd.readouterr()
    for name in inputs:
        slave, _ = _running_controller(name)
        slave.setReal([vr[n] for n in inputs], [0.1, 0.2, 0.01, 0.02, 0.5])
        with pytest.raises(FMICallException, match="fmi2SetReal failed"):
            slave.setReal([vr["theta"], vr[name]], [0.1, bad])
        message = f"fmi2SetReal at t = 0: input {name} = {bad} is invalid: expected a finite value"
        assert message in capfd.readouterr().out
        assert slave.getReal([vr[name]]) == good.getReal([vr[name]])  # the value before the refused one
        assert slave.getReal([vr["tau"], vr["s3"]]) == expected
        with pytest.raises(FMICallException):  # in Error: no further step
            slave.doStep(0.0, 1e-3)
        slave.freeInstance()
    good.doStep(0.0, 1e-3)  # a finite input steps as before
    good.freeInstance()


def test_a_reset_fmu_checks_its_parameters_again(capfd):
    """After a run and a reset, a bad parameter is caught at the end of initialization as on the first run."""
    from fmpy.fmi1 import FMICallException

    slave, vr = _running_controller("again")
    slave.doStep(0.0, 1e-3)
    slave.reset()
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr["eta"]], [float("nan")])
    slave.enterInitializationMode()
    with pytest.raises(FMICallException, match="fmi2ExitInitializationMode failed"):
        slave.exitInitializationMode()
    assert "parameter eta = nan is invalid: expected a finite value" in capfd.readouterr().out
    slave.freeInstance()


def test_build_fmu_command_builds_a_compiled_law(tmp_path, capsys):
    out = tmp_path / "ctrl.fmu"
    assert main(["build-fmu", "--model", "LinearSMC", "--fmi", "3", "--out", str(out)]) == 0
    md = read_model_description(str(out))
    assert md.fmiVersion == "3.0" and md.coSimulation.modelIdentifier == "LinearSMC"
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["switching"]) == 0.0  # LinearSMC's default: sign
    assert float(start["cB"]) != 0.0  # the joint surface on the paper's design model


def test_scenario_bundled_with_compiled_slaves_runs(tmp_path):
    """scenarios/paper_regulation_compiled.yaml: the paper loop with all three slaves FMUs, 1 s."""
    out = tmp_path / "run"
    assert (
        main(["run", "paper_regulation_compiled", "--out", str(out), "--no-plots", "--quiet", "--set", "time.stop=1.0"])
        == 0
    )
    log = (out / "run.log").read_text()
    assert "FixedTimeObserver-fmi2" in log and "NestedTerminalSMC-fmi2" in log
    assert Path(out / "results.csv").stat().st_size > 0


@pytest.mark.slow
def test_monte_carlo_sweep_table_is_the_same_with_compiled_slaves(tmp_path):
    """robustness_montecarlo (nominal, robust, linear SMC) over two sampled plants: sweep.csv equal
    cell for cell but the wall time and the engine (the compiled runs are native)."""
    tables = []
    for label, scenario in (
        ("python", SCENARIOS / "robustness_montecarlo.yaml"),
        ("compiled", compiled_copy("robustness_montecarlo", tmp_path)),
    ):
        out = tmp_path / label
        args = ["sweep", str(scenario), "--out", str(out), "--no-plots", "--workers", "1"]
        assert main([*args, "--set", "sweep.samples=2", "--set", "sweep.seeds=[11]"]) == 0
        lines = (out / "sweep.csv").read_text().splitlines()
        header = lines[0].split(",")
        engine = header.index("run.engine")
        assert {row.split(",")[engine] for row in lines[1:]} == {"python" if label == "python" else "native"}
        keep = [i for i, n in enumerate(header) if n not in ("run.wall_time_s", "run.engine")]
        tables.append([[row.split(",")[i] for i in keep] for row in lines])
    assert len(tables[0]) == 7 and tables[0] == tables[1]
    column = lines[0].split(",").index("robustness.rhp_zero_min")
    assert {row.split(",")[column] for row in lines[1:]} == {"25.136197833197773", "inf", ""}
    robust = [row for row in tables[1] if row[3] == "robust"]
    assert len(robust) == 2 and all(row[4] == "completed" for row in robust)


@pytest.mark.parametrize("name", ["NestedTerminalSMC", "LinearSMC", "FixedTimeObserver", "TorqueToVoltage", "JointPD"])
def test_fmi3_build_gives_the_fmi2_builds_bits(name):
    """The same law behind FMI 3.0's entry points: every output equal over 300 steps of random inputs."""
    cls = twin_class(name)
    values = fmu_values(name, {**cls.with_defaults({}), "model": None}, 1e-3)
    a, vr = _instance(name, 2, values)
    b, _ = _instance(name, 3, values)
    inputs = [vr[v.name] for v in cls.INPUTS]
    outputs = [vr[v.name] for v in cls.OUTPUTS]
    rng = np.random.default_rng(5)
    for k in range(300):
        u = list(rng.uniform(-0.5, 0.5, len(inputs)))
        a.setReal(inputs, u)
        b.setFloat64(inputs, u)
        assert a.getReal(outputs) == b.getFloat64(outputs)
        a.doStep(k * 1e-3, 1e-3)
        b.doStep(k * 1e-3, 1e-3)


def test_a_parameter_set_on_a_compiled_twin_is_refused_by_name(tmp_path, capsys):
    text = compiled_copy("paper_regulation", tmp_path).read_text()
    bad = tmp_path / "bad.yaml"
    (tmp_path / "c.ssv").write_text("<x/>")
    bad.write_text(
        text.replace(
            "    fmu: builtin:NestedTerminalSMC\n", "    fmu: builtin:NestedTerminalSMC\n    parameters_from: c.ssv\n"
        )
    )
    assert main(["validate", str(bad)]) == 2
    assert (
        "slaves.controller.parameters_from: the compiled model builtin:NestedTerminalSMC takes NestedTerminalSMC's "
        "parameters under 'parameters'" in capsys.readouterr().err
    )


@pytest.mark.parametrize("name", list(LAWS))
def test_stepping_allocates_nothing(name):
    """FMI 2.0 allocates through the importer's allocateMemory: counted, nothing after initialization
    over 500 steps of setting inputs, reading every output and stepping."""
    import ctypes

    from fmpy.fmi2 import defaultCallbacks, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFunctions

    libc = ctypes.CDLL(None)
    libc.calloc.restype, libc.calloc.argtypes = ctypes.c_void_p, [ctypes.c_size_t, ctypes.c_size_t]
    count = [0]

    def allocate(n, size):
        count[0] += 1
        return libc.calloc(n, size)

    allocator = fmi2CallbackAllocateMemoryTYPE(allocate)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = defaultCallbacks.logger
    callbacks.allocateMemory = allocator
    callbacks.freeMemory = defaultCallbacks.freeMemory
    callbacks.stepFinished = defaultCallbacks.stepFinished
    cls = twin_class(name)
    values = fmu_values(name, {**cls.with_defaults({}), "model": None})  # no h_design: the observer's expm runs
    fmu = str(ensure_builtin(name))
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=name, instanceName=name)
    slave.instantiate(callbacks=callbacks)
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr[k] for k in values], list(values.values()))
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    after_init = count[0]
    inputs = [vr[v.name] for v in cls.INPUTS]
    outputs = [vr[v.name] for v in cls.OUTPUTS]
    t = 0.0
    for k in range(500):
        slave.setReal(inputs, [0.01 * np.sin(0.01 * k * (i + 1)) for i in range(len(inputs))])
        assert all(np.isfinite(slave.getReal(outputs)))
        h = 1e-3 if k < 250 else 2e-3 / 3  # a second step length: the observer discretizes again
        slave.doStep(t, h)
        t += h
    assert after_init >= 3 and count[0] == after_init
    slave.terminate()
    slave.freeInstance()


def _sampled_fmu(name: str, interval: float, folder: Path) -> Path:
    return build_model(compiled_spec(name, sample=interval), folder / f"{name}.fmu", 3)


@pytest.mark.parametrize("name", ["NestedTerminalSMC", "LinearSMC", "JointPD", "FixedTimeObserver"])
def test_a_sampled_fmi3_build_at_k_h_gives_the_python_twin_at_step_multiple_k(tmp_path, name):
    """The law at the ticks of its input clock (interval 4 h) against the Python slave the master
    would step every 4th tick by 4 h (inputs sampled there, outputs held between): every output at
    every one of 301 points equal to the bit."""
    h, m, n = 1e-3, 4, 300
    cls = twin_class(name)
    params = {**cls.with_defaults({}), "model": preset("paper", 2)}
    twin, sampled = cls("c"), open_fmu("c", _sampled_fmu(name, m * h, tmp_path))
    assert isinstance(sampled, EventFMU3Slave)
    inputs, outputs = [v.name for v in cls.INPUTS], [v.name for v in cls.OUTPUTS]
    for s in (twin, sampled):
        s.bind(inputs, outputs)
    twin.setup(0.0, {k: v for k, v in params.items() if k in cls.PARAMETERS})  # the model, if it takes one
    sampled.setup(0.0, fmu_values(name, params, m * h))
    for s in (twin, sampled):
        s.enter_initialization()
        s.exit_initialization()
    rng = np.random.default_rng(5)
    held: list[float] = []
    seen = []
    for k in range(n + 1):
        u = list(rng.uniform(-0.5, 0.5, len(inputs)))
        sampled.set_inputs(u)
        if k % m == 0:
            twin.set_inputs(u)
            held = list(twin.get_outputs())
        assert list(sampled.get_outputs()) == held, f"t = {k * h}"
        seen.append(tuple(held))
        if k < n:
            sampled.do_step(0.0 + k * h, h)
            if k % m == 0:
                twin.do_step(0.0 + k * h, m * h)
    assert sampled.clock_ticks()["sample"] == [0.0 + j * (m * h) for j in range(n // m + 1)]
    assert len(set(seen)) == n // m + 1  # a new value at every tick, held in between
    sampled.close()


def test_a_sampled_build_without_event_mode_runs_the_law_every_step(tmp_path):
    """An importer that does not use event mode (FMPy's simulate, most tools) cannot tick the clock:
    the sampled build then gives the unsampled build's bits at every step."""
    name = "NestedTerminalSMC"
    cls = twin_class(name)
    values = fmu_values(name, {**cls.with_defaults({}), "model": None}, 1e-3)
    plain, vr = _instance(name, 3, values)
    fmu = str(_sampled_fmu(name, 4e-3, tmp_path))
    md = read_model_description(fmu)
    assert md.coSimulation.hasEventMode and [v.name for v in md.modelVariables if v.type == "Clock"] == ["sample"]
    sampled = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=name, instanceName=name)
    sampled.instantiate()  # eventModeUsed = false
    sampled.setFloat64([vr[k] for k in values], list(values.values()))
    sampled.enterInitializationMode()
    sampled.exitInitializationMode()
    inputs, outputs = [vr[v.name] for v in cls.INPUTS], [vr[v.name] for v in cls.OUTPUTS]
    rng = np.random.default_rng(7)
    for k in range(100):
        u = list(rng.uniform(-0.5, 0.5, len(inputs)))
        plain.setFloat64(inputs, u)
        sampled.setFloat64(inputs, u)
        assert plain.getFloat64(outputs) == sampled.getFloat64(outputs)
        plain.doStep(k * 1e-3, 1e-3)
        sampled.doStep(k * 1e-3, 1e-3)


def test_a_sample_clock_is_refused_for_fmi2_and_a_bad_interval_by_name():
    with pytest.raises(ValueError, match=r"clock sample: FMI 2.0 has no clocks \(build for FMI 3.0\)"):
        compiled_spec("JointPD", sample=0.004).render("{GUID}", 2)
    with pytest.raises(
        ValueError, match=r"JointPD: the sample interval must be a finite number of seconds > 0, got -1"
    ):
        compiled_spec("JointPD", sample=-1)


def test_build_fmu_builds_a_sampled_law_that_fmpy_validates(tmp_path, capsys):
    out = tmp_path / "pd.fmu"
    assert main(["build-fmu", "--model", "JointPD", "--fmi", "3", "--sample", "0.004", "--out", str(out)]) == 0
    assert {n: c.kind() for n, c in read_clocks(out).items()} == {"sample": "fixed 0.004 s"}
    proc = subprocess.run(["fmpy", "validate", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0 and "No problems found" in proc.stdout, proc.stdout + proc.stderr
    capsys.readouterr()
    assert main(["build-fmu", "--model", "JointPD", "--sample", "0.004", "--out", str(tmp_path / "x.fmu")]) == 2
    assert "clock sample: FMI 2.0 has no clocks (build for FMI 3.0)" in capsys.readouterr().err
    assert main(["build-fmu", "--sample", "0.004", "--out", str(tmp_path / "y.fmu")]) == 2
    assert "--sample is for a compiled law (NestedTerminalSMC" in capsys.readouterr().err


def _with_controller(tmp_path: Path, name: str, lines: str) -> Path:
    """The compiled paper loop (or the Python one: ``python``) with lines added to its controller."""
    src = SCENARIOS / "paper_regulation.yaml" if name == "python" else compiled_copy("paper_regulation", tmp_path)
    out = tmp_path / f"{name}.yaml"
    out.write_text(f"extends: {src}\nname: {name}\nslaves:\n  controller:\n{lines}")
    return out


def test_a_scenario_samples_a_compiled_law_by_its_clock(tmp_path):
    """``sample: 0.004`` at h = 1 ms: the sampled FMI 3.0 build, equal to the Python law at step_multiple 4."""
    sampled = _with_controller(tmp_path, "sampled", "    sample: 0.004\n")
    stepped = _with_controller(tmp_path, "python", "    step_multiple: 4\n")
    worst, a, b = compare_runs(stepped, sampled, tmp_path, "--set", "time.stop=0.3")
    assert worst == 0.0
    ticks = b["variants"]["main"].pop("clocks")
    assert ticks == {"controller.sample": 76.0, "controller.events": 76.0}  # t = 0, 0.004, ..., 0.3
    assert a == b
    log = (tmp_path / "compiled" / "run.log").read_text()
    assert "NestedTerminalSMC-sample0.004-fmi3" in log and "event mode or clocks" in log


@pytest.mark.parametrize(
    ("where", "lines", "message"),
    [
        (
            "compiled",
            "    sample: 0.0025\n",
            r"slaves\.controller\.sample: the sampled law's clock controller\.sample ticks every 0\.0025 s, but its "
            r"interval 0\.0025 s is not a whole number of communication steps of 0\.001 s: give a whole multiple "
            r"of 0\.001 s",
        ),
        ("compiled", "    sample: 0.0\n", r"slaves\.controller\.sample: expected a number > 0, found float 0\.0"),
        ("plant", "", r"slaves\.plant\.sample: builtin:SLFMPlant has no sampled build \(those that have one: "),
    ],
)
def test_a_bad_sample_is_named(tmp_path, capsys, where, lines, message):
    if where == "plant":
        scenario = tmp_path / "plant.yaml"
        scenario.write_text(
            f"extends: {compiled_copy('paper_regulation', tmp_path)}\nname: p\nslaves:\n  plant:\n    sample: 0.01\n"
        )
    else:
        scenario = _with_controller(tmp_path, "bad", lines)
    assert main(["validate", str(scenario)]) == 2
    assert re.search(message, capsys.readouterr().err)


def test_sample_is_refused_for_an_fmu_file(tmp_path, capsys):
    fmu = ensure_builtin("NestedTerminalSMC", 2, 3)
    scenario = _with_controller(tmp_path, "file", f"    fmu: {fmu}\n    sample: 0.004\n")
    assert main(["validate", str(scenario)]) == 2
    assert re.search(
        r"slaves\.controller\.sample: sample: is for a builtin:NAME with a sampled build, not the file .*"
        r"NestedTerminalSMC.*\.fmu \(an FMU file declares its own clocks\)",
        capsys.readouterr().err,
    )
