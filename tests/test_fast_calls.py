"""The C path of FMU slaves (orchestrator/slaves/fmu/fast_calls.c) against their ctypes path: the same
rows, metrics and log lines on whole runs, the same errors (text, slave, time, log tail) on failing calls."""

from __future__ import annotations

import ctypes
import math
import re
from pathlib import Path

import pytest
from native_fmus import build
from test_native_engine import TYPED, log_lines, metrics, run, write

from fmus.build import ensure_builtin
from orchestrator.errors import SimulationError
from orchestrator.slaves.fmu import fast_calls
from orchestrator.slaves.fmu.fmi2 import FMUSlave
from orchestrator.slaves.fmu.fmi3 import FMU3Slave


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict:
    assert fast_calls.module() is not None, "the C path did not build (gcc and Python's headers are needed)"
    folder = tmp_path_factory.mktemp("fast_calls_fmus")
    return {name: build(name, folder) for name in ("Typed2", "Typed3")}


def run_both(tmp_path, monkeypatch, scenario, *extra) -> dict:
    found = {}
    for fast in (True, False):
        for cls in (FMUSlave, FMU3Slave):
            monkeypatch.setattr(cls, "FAST_CALLS", fast)
        out = tmp_path / ("c" if fast else "ctypes")
        code = run(scenario, out, "--set", "engine=python", *extra)
        errors = [line.replace(str(out), "OUT") for line in log_lines(out, "ERROR")]
        lines = [re.sub(r" in [0-9.]+ s wall", "", line).replace(str(out), "OUT") for line in log_lines(out, "[main]")]
        found[fast] = (code, (out / "results.csv").read_bytes(), metrics(out), errors, lines)
    return found


@pytest.mark.parametrize(
    "model, params, after, status",
    [
        ("Typed2", "r_par: 0.5", "1.0", 0),
        ("Typed2", "stop_time: 0.5", "1.0", 0),
        ("Typed3", "stop_time: 0.5", "1.0", 0),
        ("Typed2", "fatal_time: 0.42", "1.0", 1),
        ("Typed3", "fatal_time: 0.42", "1.0", 1),
        ("Typed2", "r_par: 0.5", "1.0e308", 1),
    ],
    ids=["fmi2", "fmi2-stop", "fmi3-stop", "fmi2-fatal", "fmi3-fatal", "not-finite"],
)
def test_runs_on_the_c_path_are_the_ctypes_paths(tmp_path, monkeypatch, fmus, model, params, after, status):
    inp, out = ("r_in", "r_out") if model == "Typed2" else ("f64_in", "f64_out")
    scenario = write(tmp_path, TYPED.format(fmu=fmus[model], params=params, after=after, inp=inp, out=out))
    found = run_both(tmp_path, monkeypatch, scenario)
    assert found[True] == found[False]
    assert found[True][0] == status and found[True][1].count(b"\n") > 10


def test_the_compiled_paper_loop_on_the_c_path_is_the_ctypes_paths(tmp_path, monkeypatch):
    scenario = Path(__file__).resolve().parents[1] / "scenarios" / "paper_regulation_compiled.yaml"
    found = run_both(tmp_path, monkeypatch, scenario, "--set", "time.stop=0.5")
    assert found[True] == found[False]
    assert found[True][0] == 0 and found[True][1].count(b"\n") == 502


def plant(name: str, fmi_version: int) -> FMUSlave:
    cls = FMU3Slave if fmi_version == 3 else FMUSlave
    slave = cls(name, ensure_builtin("SLFMPlant", 1, fmi_version=fmi_version))
    slave.bind(["tau"], ["theta_t", "theta_c", "tau_applied"])
    return slave


def start(slave: FMUSlave) -> None:
    slave.setup(0.0, {})
    slave.enter_initialization()
    slave.exit_initialization()


def failure(call, *args) -> tuple[str, str, float, list[str]]:
    with pytest.raises(SimulationError) as info:
        call(*args)
    exc = info.value
    return str(exc), exc.slave, exc.t, list(exc.log)


@pytest.mark.parametrize("fmi_version", [2, 3])
def test_failing_calls_raise_the_same_errors_on_both_paths(monkeypatch, fmi_version):
    """An input the plant refuses, then a read and a step of the instance it left in Error: the
    same values, messages, slave, time and FMU log lines, and the C path really was the one taken."""
    got = {}
    for fast in (True, False):
        for cls in (FMUSlave, FMU3Slave):
            monkeypatch.setattr(cls, "FAST_CALLS", fast)
        slave = plant("p", fmi_version)
        try:
            assert (slave._calls is not None) == fast
            start(slave)
            slave.set_inputs([0.5])
            good = slave.get_outputs()
            slave.do_step(0.0, 1e-3)
            stepped = slave.get_outputs()
            refused = failure(slave.set_inputs, [math.inf])
            read = slave.get_outputs()  # FMI lets an instance in Error be read
            step = failure(slave.do_step, 1e-3, 1e-3)
            got[fast] = (good, stepped, refused, read, step, slave._t)
        finally:
            slave.close()
    assert got[True] == got[False]
    setter = "fmi3SetFloat64" if fmi_version == 3 else "fmi2SetReal"
    refused = got[True][2][0]
    assert refused.startswith(f"slave p.tau failed at t = 0.001 s: {setter} of the inputs returned Error")
    assert "input tau = inf is invalid: expected a finite value" in "\n".join(got[True][2][3])
    assert got[True][1] != got[True][0]  # it stepped
    stepper = "fmi3DoStep" if fmi_version == 3 else "fmi2DoStep"
    assert got[True][4][0].startswith(f"slave p failed at t = 0.001 s: {stepper}(t = 0.001, h = 0.001) returned Error")


def test_values_that_are_not_numbers_and_an_fmu_not_yet_set_up_fail_as_on_the_ctypes_path(monkeypatch):
    messages = {}
    for fast in (True, False):
        monkeypatch.setattr(FMUSlave, "FAST_CALLS", fast)
        slave = plant("p", 2)
        try:
            with pytest.raises(AttributeError) as early:  # before setup: no FMU functions to call yet
                slave.set_inputs([0.1])
            start(slave)
            with pytest.raises(TypeError) as wrong:
                slave.set_inputs(["0.1"])
            with pytest.raises(ValueError) as count:
                slave.set_inputs([0.1, 0.2])
            slave.set_inputs([True])  # a bool is a number, as for ctypes
            messages[fast] = (str(early.value), str(wrong.value), str(count.value), slave.get_outputs())
        finally:
            slave.close()
    assert messages[True] == messages[False]


def test_the_call_in_progress_is_named_for_the_interrupt_watcher(monkeypatch):
    """What a second Ctrl-C reports while an FMU call runs in C: the master names the slave and the
    method, as a Python frame of the slave would show it; nothing once the call returned."""
    from orchestrator.engine.master import Master

    slave = plant("p", 2)
    try:
        master = Master({"p": slave}, [], h=1e-3, record=["p.theta_t"])
        master.initialize({})
        seen = []
        dll_step = slave._do_step

        def watching(instance, t, h, flag):  # the FMU's step, with a look from "another thread" while it runs
            seen.append(master.busy_in())
            return dll_step(ctypes.c_void_p(instance), ctypes.c_double(t), ctypes.c_double(h), flag)

        hook = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)(watching)
        slave._hot[2] = ctypes.cast(hook, ctypes.c_void_p).value
        master.run(2)
        assert seen == ["slave p (FMUSlave.do_step)"] * 2
        assert master.busy_in() is None
    finally:
        slave.close()
