"""Any FMU a user brings: every variable type and arrays, Model Exchange, and the standard's rules for
ending, failing and changing values. The FMUs are this project's own test models (tests/fmus/*.c)."""

from __future__ import annotations

import csv
import json
import math
import re
import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from mock_slaves import typed_values
from native_fmus import build

from orchestrator.cli import main
from orchestrator.engine.types import converter, widens
from orchestrator.errors import SimulationError

TESTS = Path(__file__).parent


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("native_fmus")
    return {name: build(name, folder) for name in ("Typed2", "Typed3", "Ball2")}


def scenario(tmp_path: Path, text: str, name: str = "scenario.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def run(path: Path, out: Path, *extra: str) -> int:
    return main(["run", str(path), "--out", str(out), "--no-plots", "--quiet", *extra])


def rows(out: Path) -> list[dict[str, str]]:
    with open(out / "results.csv", newline="") as fh:
        return list(csv.DictReader(fh))


# ------------------------------------------------------------------------------------------- types
TYPED2 = """
time: {{start: 0.0, stop: 1.0, step: 0.1}}
slaves:
  src: {{type: python, class: "mock_slaves:TypedSource", parameters: {{h: 0.1}}}}
  ft: {{type: fmu, fmu: {fmu}}}
connections:
  - src.f64 -> ft.r_in
  - src.i32 -> ft.i_in
  - src.b -> ft.b_in
  - src.s -> ft.s_in
  - src.e -> ft.e_in
record: {{signals: [ft.r_out, ft.i_out, ft.b_out, ft.s_out, ft.e_out, ft.count]}}
"""


def fmpy_outputs_fmi2(fmu: Path, n: int) -> list[dict[str, object]]:
    """The same inputs into the same FMU through FMPy alone: its outputs at every point."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier="Typed2", instanceName="ref")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    out = []
    for k in range(n + 1):
        v = typed_values(k)
        s.setReal([vr["r_in"]], [v["f64"]])
        s.setInteger([vr["i_in"], vr["e_in"]], [v["i32"], v["e"]])
        s.setBoolean([vr["b_in"]], [v["b"]])
        s.setString([vr["s_in"]], [v["s"]])
        r_out = s.getReal([vr["r_out"]])[0]
        i_out, e_out, count = s.getInteger([vr["i_out"], vr["e_out"], vr["count"]])
        b_out = bool(s.getBoolean([vr["b_out"]])[0])
        s_out = s.getString([vr["s_out"]])[0].decode()
        out.append({"r_out": r_out, "i_out": i_out, "e_out": e_out, "count": count, "b_out": b_out, "s_out": s_out})
        if k < n:
            s.doStep(k * 0.1, 0.1)
    s.terminate()
    s.freeInstance()
    return out


def test_every_fmi2_type_is_recorded_with_its_type_and_equals_fmpys_value(fmus, tmp_path):
    path = scenario(tmp_path, TYPED2.format(fmu=fmus["Typed2"]))
    assert run(path, tmp_path / "out") == 0
    got = rows(tmp_path / "out")
    want = fmpy_outputs_fmi2(fmus["Typed2"], 10)
    assert len(got) == 11
    for row, ref in zip(got, want):
        assert float(row["ft.r_out"]) == ref["r_out"] and row["ft.r_out"] == repr(ref["r_out"])
        assert row["ft.i_out"] == str(ref["i_out"]) and row["ft.e_out"] == str(ref["e_out"])
        assert row["ft.count"] == str(ref["count"])
        assert row["ft.b_out"] == ("1" if ref["b_out"] else "0")
        assert row["ft.s_out"] == ref["s_out"]  # quotes and commas survive the CSV
    mat = scipy.io.loadmat(tmp_path / "out" / "results.mat")
    assert mat["ft_i_out"].dtype == np.int32 and mat["ft_i_out"][:, 0].tolist() == [r["i_out"] for r in want]
    assert mat["ft_b_out"].dtype == np.uint8 and mat["ft_b_out"][:, 0].tolist() == [int(r["b_out"]) for r in want]
    assert [str(x[0]) for x in mat["ft_s_out"][:, 0]] == [r["s_out"] for r in want]


TYPED3 = """
time: {{start: 0.0, stop: 0.5, step: 0.1}}
slaves:
  src: {{type: python, class: "mock_slaves:TypedSource", parameters: {{h: 0.1}}}}
  a: {{type: fmu, fmu: {fmu}{sandbox}}}
  b: {{type: fmu, fmu: {fmu}}}
connections:
{connections}
  - src.u1 -> a.u[1]
  - src.u2 -> a.u[2]
  - src.u3 -> a.u[3]
  - a.y -> b.u            # a whole array into an array of the same shape
record: {{signals: all}}
"""
PAIRS = [("f32", "f32"), ("f64", "f64"), ("i8", "i8"), ("u8", "u8"), ("i16", "i16"), ("u16", "u16"), ("i32", "i32")]
PAIRS += [("u32", "u32"), ("i64", "i64"), ("u64", "u64"), ("b", "b"), ("s", "s"), ("bin", "bin"), ("e", "e")]


def fmpy_outputs_fmi3(fmu: Path, n: int) -> list[dict[str, object]]:
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier="Typed3", instanceName="ref")
    s.instantiate()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    setters = {"f32": "Float32", "f64": "Float64", "i8": "Int8", "u8": "UInt8", "i16": "Int16", "u16": "UInt16"}
    setters.update({"i32": "Int32", "u32": "UInt32", "i64": "Int64", "u64": "UInt64", "b": "Boolean"})
    setters.update({"s": "String", "bin": "Binary", "e": "Int64"})
    out = []
    for k in range(n + 1):
        v = typed_values(k)
        for name, kind in setters.items():
            getattr(s, f"set{kind}")([vr[f"{name}_in"]], [v[name]])
        s.setFloat64([vr["u"]], [v["u1"], v["u2"], v["u3"]])
        row = {f"{name}_out": getattr(s, f"get{kind}")([vr[f"{name}_out"]])[0] for name, kind in setters.items()}
        row["y"] = s.getFloat64([vr["y"]], 3)
        row["M"] = s.getFloat64([vr["M"]], 6)
        row["count"] = s.getInt32([vr["count"]])[0]
        out.append(row)
        if k < n:
            s.doStep(k * 0.1, 0.1)
    s.terminate()
    s.freeInstance()
    return out


def _cell(value: object) -> str:
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, bytes):
        return value.hex()
    return str(value)


@pytest.mark.parametrize("sandbox", [False, True], ids=["in-process", "sandboxed"])
def test_every_fmi3_type_and_arrays_are_recorded_with_their_type_and_equal_fmpys_values(fmus, tmp_path, sandbox):
    connections = "\n".join(f"  - src.{s} -> a.{d}_in" for s, d in PAIRS)
    text = TYPED3.format(fmu=fmus["Typed3"], connections=connections, sandbox=", sandbox: true" if sandbox else "")
    path = scenario(tmp_path, text)
    assert run(path, tmp_path / "out") == 0
    got = rows(tmp_path / "out")
    want = fmpy_outputs_fmi3(fmus["Typed3"], 5)
    assert len(got) == 6
    for k, (row, ref) in enumerate(zip(got, want)):
        for _, d in PAIRS:
            assert row[f"a.{d}_out"] == _cell(ref[f"{d}_out"]), (k, d, row[f"a.{d}_out"], ref[f"{d}_out"])
        assert [float(row[f"a.y[{i}]"]) for i in (1, 2, 3)] == ref["y"]
        assert [float(row[f"a.M[{i},{j}]"]) for i in (1, 2) for j in (1, 2, 3)] == ref["M"]
        assert [float(row[f"b.y[{i}]"]) for i in (1, 2, 3)] == [2 * y for y in ref["y"]]  # the whole array arrived
        assert row["a.count"] == str(ref["count"])
    assert int(got[5]["a.u64_out"]) == 2**62 + 5  # 64-bit integers exact, not through a float
    mat = scipy.io.loadmat(tmp_path / "out" / "results.mat")
    assert mat["a_u64_out"].dtype == np.uint64 and mat["a_i8_out"].dtype == np.int8
    assert mat["a_f32_out"].dtype == np.float32


@pytest.mark.parametrize(
    ("src", "dst", "option", "message"),
    [
        ("f64", "i32_in", "", r"Float64 into Int32 narrows: add convert: round \(or floor, ceil, truncate\)"),
        ("i64", "i8_in", "", r"Int64 into Int8 narrows: add convert"),
        ("f64", "b_in", "", r"Float64 into Boolean narrows: add threshold: x"),
        ("s", "f64_in", "", r"String cannot be connected to Float64"),
        ("i32", "f64_in", ", convert: round", r"Int32 into Float64 needs no conversion; remove convert/threshold"),
        ("s", "s_in", ", gain: 2.0", r"gain and offset apply to numbers, not to String"),
        ("u1", "u", "", r"shape mismatch: src.u1 \(Float64\) but a.u \(Float64 \[3\]\)"),
    ],
)
def test_connections_between_types_follow_the_rules_and_name_a_refused_narrowing(
    fmus, tmp_path, capsys, src, dst, option, message
):
    text = f"""
    time: {{start: 0.0, stop: 0.5, step: 0.1}}
    slaves:
      src: {{type: python, class: "mock_slaves:TypedSource"}}
      a: {{type: fmu, fmu: {fmus["Typed3"]}}}
    connections:
      - {{from: src.{src}, to: a.{dst}{option}}}
    """
    assert main(["validate", str(scenario(tmp_path, text))]) == 2
    err = capsys.readouterr().err
    assert re.search(r"connections\[0\]: (type|shape) mismatch", err) and re.search(message, err), err


def test_widening_needs_nothing_and_narrowing_converts_as_asked(fmus, tmp_path):
    assert widens("Int8", "Float64") and widens("Boolean", "Float32") and widens("Int16", "Int64")
    assert widens("UInt8", "Int16") and not widens("UInt64", "Int64") and not widens("Float64", "Float32")
    to_int = converter("Float64", "Int8", "round", None)
    assert [to_int(v) for v in (2.5, -2.5, 2.4999, -0.5)] == [3, -3, 2, -1]
    with pytest.raises(ValueError, match=r"300.0 is outside the range of Int8 \[-128, 127\]"):
        to_int(300.0)
    assert converter("Float64", "Boolean", None, 0.5)(0.6) is True
    text = f"""
    time: {{start: 0.0, stop: 0.5, step: 0.1}}
    slaves:
      src: {{type: python, class: "mock_slaves:TypedSource", parameters: {{h: 0.1}}}}
      a: {{type: fmu, fmu: {fmus["Typed3"]}}}
    connections:
      - {{from: src.f64, to: a.i8_in, gain: 2.0, convert: floor}}
      - {{from: src.f64, to: a.b_in, threshold: 0.3}}
      - {{from: src.i8, to: a.f64_in}}
    record: {{signals: [a.i8_out, a.b_out, a.f64_out]}}
    """
    assert run(scenario(tmp_path, text), tmp_path / "out") == 0
    got = rows(tmp_path / "out")
    for k, row in enumerate(got):
        v = typed_values(k)
        assert row["a.i8_out"] == str(math.floor(2 * v["f64"]))
        assert row["a.b_out"] == ("0" if v["f64"] > 0.3 else "1")  # b_out = not b_in
        assert float(row["a.f64_out"]) == 2 * v["i8"] + 0.5


def test_a_converted_value_out_of_range_is_a_named_failure(fmus, tmp_path, capsys):
    text = f"""
    time: {{start: 0.0, stop: 100.0, step: 0.1}}
    slaves:
      src: {{type: python, class: "mock_slaves:TypedSource", parameters: {{h: 0.1}}}}
      a: {{type: fmu, fmu: {fmus["Typed3"]}}}
    connections:
      - {{from: src.i16, to: a.i8_in, convert: round}}
    """
    assert run(scenario(tmp_path, text), tmp_path / "out") == 1
    err = capsys.readouterr().err
    assert (
        "slave a.i8_in failed at t = 0.1 s: the value for i8_in: -1000 is outside the range of Int8 [-128, 127]" in err
    )
    assert len(rows(tmp_path / "out")) == 1  # t = 0 kept


# ----------------------------------------------------------------- variability, causality, initial
@pytest.mark.parametrize(
    ("section", "message"),
    [
        ("initial: {r_out: 1.0}", r"slaves\.ft\.initial\.r_out: r_out takes no start value \(causality = output, "
         r"variability = continuous, initial = calculated\): the FMU computes it"),
        ("parameters: {i_in: 3}", r"slaves\.ft\.parameters\.i_in: the FMU has no parameter 'i_in'.*"
         r"\(i_in has causality = input, variability = discrete\)"),
        ("parameters: {r_par: true}", r"slaves\.ft\.parameters\.r_par: expected a number, found bool True"),
        ("parameters: {call_log: 3}", r"slaves\.ft\.parameters\.call_log: expected a string, found int 3"),
        ("initial: {i_in: 2.5}", r"slaves\.ft\.initial\.i_in: expected an integer \(Int32\), found float 2\.5"),
    ],
)  # fmt: skip
def test_values_are_checked_against_what_the_fmu_declares(fmus, tmp_path, capsys, section, message):
    text = f"""
    time: {{start: 0.0, stop: 1.0, step: 0.1}}
    slaves:
      ft: {{type: fmu, fmu: {fmus["Typed2"]}, {section}}}
    """
    assert main(["validate", str(scenario(tmp_path, text))]) == 2
    assert re.search(message, capsys.readouterr().err)


def test_an_event_may_change_only_a_tunable_parameter(fmus, tmp_path, capsys):
    text = f"""
    time: {{start: 0.0, stop: 1.0, step: 0.1}}
    slaves:
      ft: {{type: fmu, fmu: {fmus["Typed2"]}}}
    events:
      - {{time: 0.5, set: {{ft.r_fixed: 2.0}}}}
      - {{time: 0.5, set: {{ft.r_par: 2.0}}}}
    """
    assert main(["validate", str(scenario(tmp_path, text))]) == 2
    err = capsys.readouterr().err
    assert "1 problem in scenario" in err
    assert "events[0].set.ft.r_fixed: ft.r_fixed is a parameter with variability = fixed: it can only be set" in err


# ----------------------------------------------------------------------------------- model exchange
def bounce_times(h0: float = 1.0, g: float = 9.81, e: float = 0.7, v_min: float = 0.1) -> list[float]:
    t = math.sqrt(2 * h0 / g)
    v, times = g * t, [t]
    while True:
        v *= e
        if v < v_min:
            return times
        times.append(times[-1] + 2 * v / g)


def test_a_model_exchange_only_fmu_runs_with_state_events_like_fmpy(fmus, tmp_path):
    text = f"""
    time: {{start: 0.0, stop: 3.0, step: 0.01}}
    slaves:
      ball: {{type: fmu, fmu: {fmus["Ball2"]}, tolerance: 1.0e-8}}
    record: {{signals: all}}
    """
    assert run(scenario(tmp_path, text), tmp_path / "out") == 0
    got = rows(tmp_path / "out")
    ref = simulate_fmu(
        str(fmus["Ball2"]),
        stop_time=3.0,
        output_interval=0.01,
        relative_tolerance=1e-8,
        output=["h", "v"],
        record_events=False,
    )
    assert len(got) == len(ref) == 301
    h = np.array([float(r["ball.h"]) for r in got])
    assert np.max(np.abs(h - ref["h"])) < 1e-6  # both CVODE at the same tolerance: within it
    assert got[-1]["ball.bounces"] == str(len(bounce_times()))
    metrics = json.loads((tmp_path / "out" / "metrics.json").read_text())["variants"]["main"]
    assert metrics["model_exchange"]["ball.events"] == len(bounce_times())


def test_event_times_of_the_model_exchange_slave_are_exact_to_a_microsecond(fmus):
    from orchestrator import Master, open_fmu

    ball = open_fmu("ball", fmus["Ball2"], tolerance=1e-9)
    master = Master({"ball": ball}, [], h=0.01, record=["ball.h"])
    master.initialize({})
    master.run(300)
    assert len(ball.event_times) == len(bounce_times())
    assert max(abs(a - b) for a, b in zip(ball.event_times, bounce_times())) < 1e-6
    master.terminate()
    master.close()


def test_an_fmu_with_both_interfaces_runs_as_model_exchange_when_asked(tmp_path):
    """The plant's Model Exchange interface integrated by CVODE gives its exact Co-Simulation steps."""
    text = """
    time: {start: 0.0, stop: 2.0, step: 0.01}
    slaves:
      plant: {type: fmu, fmu: "builtin:SLFMPlant", interface: INTERFACE, tolerance: 1.0e-10}
      torque: {type: python, class: "mock_slaves:Clock", parameters: {h_ref: 100.0}}
    connections:
      - torque.y -> plant.tau
    record: {signals: [plant.theta_t, plant.p1]}
    """
    for kind in ("co-simulation", "model-exchange"):
        assert run(scenario(tmp_path, text.replace("INTERFACE", kind), f"{kind}.yaml"), tmp_path / kind) == 0
    cs, me = rows(tmp_path / "co-simulation"), rows(tmp_path / "model-exchange")
    diff = max(abs(float(a["plant.theta_t"]) - float(b["plant.theta_t"])) for a, b in zip(cs, me))
    assert 0 < diff < 1e-6


def test_an_interface_the_fmu_does_not_offer_is_refused(fmus, tmp_path, capsys):
    text = f"""
    time: {{start: 0.0, stop: 1.0, step: 0.1}}
    slaves:
      ball: {{type: fmu, fmu: {fmus["Ball2"]}, interface: co-simulation}}
    """
    assert main(["validate", str(scenario(tmp_path, text))]) == 2
    assert "slaves.ball.interface: " in (err := capsys.readouterr().err)
    assert "has no co-simulation interface (it offers model-exchange)" in err


# ---------------------------------------------------------------------------------- ending, failing
STOPPING = """
time: {{start: 0.0, stop: 20.0, step: 0.1}}
slaves:
  ft: {{type: fmu, fmu: {fmu}, parameters: {{stop_time: 9.0}}{sandbox}}}
  clock: {{type: python, class: "mock_slaves:Clock", parameters: {{h_ref: 0.1}}}}
record: {{signals: [{record}]}}
"""


@pytest.mark.slow
@pytest.mark.parametrize("model", ["Typed2", "Typed3"])
@pytest.mark.parametrize("sandbox", [False, True], ids=["in-process", "sandboxed"])
@pytest.mark.parametrize("read", [True, False], ids=["outputs read", "outputs not read"])
def test_an_fmu_that_stops_the_run_ends_it_normally_with_the_last_row(fmus, tmp_path, capsys, model, sandbox, read):
    text = STOPPING.format(
        fmu=fmus[model], sandbox=", sandbox: true" if sandbox else "", record="ft.count, clock.y" if read else "clock.y"
    )
    assert run(scenario(tmp_path, text), tmp_path / "out") == 0
    got = rows(tmp_path / "out")
    assert float(got[-1]["time"]) == pytest.approx(9.0) and len(got) == 91
    if read:
        assert got[-1]["ft.count"] == "90"
    note = json.loads((tmp_path / "out" / "metrics.json").read_text())["variants"]["main"]["run"]["note"]
    assert note.startswith("terminated by ft at t = 9 s: the FMU asked to terminate the simulation")
    assert note in capsys.readouterr().out


FATAL = """
time: {{start: 0.0, stop: 2.0, step: 0.1}}
slaves:
  ft: {{type: fmu, fmu: {fmu}, parameters: {{fatal_time: 0.5, call_log: {log}}}{sandbox}}}
  other: {{type: fmu, fmu: {fmu}}}
record: {{signals: [ft.count, other.count]}}
"""


@pytest.mark.parametrize("model", ["Typed2", "Typed3"])
@pytest.mark.parametrize("sandbox", [False, True], ids=["in-process", "sandboxed"])
def test_a_fatal_fmu_gets_no_further_call_and_the_others_end_normally(fmus, tmp_path, capsys, model, sandbox):
    log = tmp_path / "calls.log"
    text = FATAL.format(fmu=fmus[model], log=log, sandbox=", sandbox: true" if sandbox else "")
    assert run(scenario(tmp_path, text), tmp_path / "out") == 1
    err = capsys.readouterr().err
    step = "fmi3DoStep" if model == "Typed3" else "fmi2DoStep"
    assert f"slave ft failed at t = 0.5 s: {step}(t = 0.5, h = 0.1) returned Fatal; the FMU gets no further call" in err
    calls = log.read_text().splitlines()
    assert calls[-1] == step and "AFTER FATAL" not in log.read_text()  # the failing step was its last call
    assert len(rows(tmp_path / "out")) == 6  # t = 0 .. 0.5 kept


@pytest.mark.slow
def test_twenty_fatal_runs_in_one_process_do_not_crash_it(fmus, tmp_path):
    text = FATAL.format(fmu=fmus["Typed2"], log=tmp_path / "calls.log", sandbox="")
    path = scenario(tmp_path, text)
    script = f"""
import sys
from orchestrator.scenario.files import load_scenario
from orchestrator.run.runner import simulate
from orchestrator.slaves.fmu import archive
statuses = [simulate(load_scenario({str(path)!r})[0])["run"]["status"] for _ in range(20)]
print(statuses.count("failed"), archive.live_folders())
"""
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=TESTS)
    assert proc.returncode == 0, proc.stderr[-2000:]
    failed, folders = map(int, proc.stdout.split())
    assert failed == 20
    assert folders == 20  # each Fatal FMU's folder is kept (its code may still run); the healthy ones are freed


def test_a_step_discarded_without_a_stop_request_is_a_failure():
    from orchestrator.slaves.fmu.fmi2 import FMUSlave

    class Discarding(FMUSlave):
        def __init__(self, answer: int) -> None:  # only what _step_failed needs
            self.name, self._t, self._log, self._fatal = "x", 0.0, [], False
            self._md = type("MD", (), {"generationTool": "a tool"})()
            self._answer = answer

        def _terminated_status(self) -> tuple[int, bool]:
            return self._answer, self._answer == 2  # a flag set beside a Discard answer confirms nothing

    with pytest.raises(SimulationError, match=r"could not complete the step and did not ask to terminate; it returned"):
        Discarding(0)._step_failed(2, 0.5, 0.1)
    with pytest.raises(SimulationError, match=r"did not confirm a stop request \(fmi2GetBooleanStatus\(fmi2Term"):
        Discarding(2)._step_failed(2, 0.5, 0.1)


# ---------------------------------------------------------------------------------------- our FMUs
@pytest.mark.parametrize("version", [2, 3])
def test_our_binaries_export_only_the_fmi_entry_points(version):
    from fmus.build import ensure_builtin

    for model in ("SLFMPlant", "QuanserRFL"):
        with zipfile.ZipFile(ensure_builtin(model, 2, version)) as zf:
            name = next(n for n in zf.namelist() if n.endswith(".so"))
            data = zf.read(name)
        library = Path(extract_to := Path(f"/tmp/slfm-nm-{model}-{version}.so"))
        library.write_bytes(data)
        symbols = subprocess.run(["nm", "-D", "--defined-only", str(extract_to)], capture_output=True, text=True)
        names = [line.split()[-1] for line in symbols.stdout.splitlines()]
        library.unlink()
        assert names and all(n.startswith(f"fmi{version}") for n in names), [
            n for n in names if not n.startswith("fmi")
        ]


def test_the_fmi3_description_carries_only_fmi3_attributes():
    from fmus.build import ensure_builtin

    text = zipfile.ZipFile(ensure_builtin("SLFMPlant", 2, 3)).read("modelDescription.xml").decode()
    assert "completedIntegratorStepNotNeeded" not in text and 'needsCompletedIntegratorStep="false"' in text
    assert "canGetAndSetFMUstate" not in text  # FMI 2.0 spelling


# ------------------------------------------------------------------------------------------ the rest
def test_python_slaves_see_the_masters_time_not_an_accumulated_sum(tmp_path):
    text = """
    time: {start: 0.0, stop: 100.0, step: 0.1}
    slaves:
      probe: {type: python, class: "mock_slaves:TimeProbe"}
    record: {signals: [probe.y]}
    """
    assert run(scenario(tmp_path, text), tmp_path / "out") == 0
    got = rows(tmp_path / "out")
    assert all(float(r["probe.y"]) == k * 0.1 for k, r in enumerate(got))
    assert float(got[-1]["probe.y"]) == 100.0  # 0.1 added 1000 times would give 99.9999999999986


def test_slfm_info_piped_into_head_ends_quietly(fmus):
    proc = subprocess.run(
        f"{sys.executable} -m orchestrator info {fmus['Typed3']} | head -3", shell=True, capture_output=True, text=True
    )
    assert proc.returncode == 0 and len(proc.stdout.splitlines()) == 3
    assert "Traceback" not in proc.stderr and "BrokenPipe" not in proc.stderr, proc.stderr


def test_scheduled_execution_only_fmus_are_listed_with_that_interface(tmp_path, capsys):
    fmu = tmp_path / "Clocked.fmu"
    with zipfile.ZipFile(fmu, "w") as zf:
        zf.writestr(
            "modelDescription.xml",
            '<?xml version="1.0" encoding="UTF-8"?>\n<fmiModelDescription fmiVersion="3.0" modelName="Clocked" '
            'instantiationToken="{x}"><ScheduledExecution modelIdentifier="Clocked"/><ModelVariables>'
            '<Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>'
            "</ModelVariables><ModelStructure/></fmiModelDescription>",
        )
    assert main(["info", str(fmu)]) == 0
    assert "interfaces: Scheduled Execution (Clocked)" in capsys.readouterr().out
