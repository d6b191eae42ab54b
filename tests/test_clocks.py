"""FMI 3.0 events and clocks: event mode in Co-Simulation, input and output clocks, Scheduled Execution.

Our own clocked FMU (tests/fmus/clocked3.c) is always tested. The Modelica Reference-FMUs (Clocks,
Stair, BouncingBall) are yardsticks built locally, not committed: set SLFM_REFERENCE_FMUS to the
folder of their FMI 3.0 build (the .fmu files; docs/exchange.md says how to build them).
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import os
import textwrap
import zipfile
from pathlib import Path

import pytest
from native_fmus import build

from orchestrator.cli import main
from orchestrator.engine.master import Master
from orchestrator.errors import SimulationError, StopRequested
from orchestrator.slaves.fmu import open_fmu
from orchestrator.slaves.fmu.clocks import read_clocks
from orchestrator.slaves.fmu.events import MAX_EVENT_ITERATIONS, EventFMU3Slave, ScheduledSlave
from orchestrator.slaves.fmu.info import fmu_summary
from orchestrator.slaves.fmu.sandbox import SandboxedFMU

REFERENCE = os.environ.get("SLFM_REFERENCE_FMUS")


@pytest.fixture(scope="module")
def clocked(tmp_path_factory) -> Path:
    return build("Clocked3", tmp_path_factory.mktemp("clocked"))


@pytest.fixture(scope="module")
def early(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("early")
    return {model: build(model, folder) for model in ("Early3", "Split3", "Rigid3")}


def reference_fmu(name: str) -> Path:
    path = Path(REFERENCE or "") / f"{name}.fmu"
    if not REFERENCE or not path.is_file():
        pytest.skip(f"the Reference-FMUs build is absent (SLFM_REFERENCE_FMUS={REFERENCE!r} has no {name}.fmu)")
    return path


def run_master(slave, h: float, n: int, record: list[str], events=None, values=None, stop_ok=False) -> list[list]:
    m = Master({"c": slave}, [], h, record=[f"c.{r}" for r in record])
    rows: list[list] = []
    m.after_tick.append(lambda k, t, v: rows.append([t, *(v[m.index[f"c.{r}"]] for r in record)]))
    if events:
        m.before_tick.append(lambda k, t: [slave.tick_clock(c) for c in events.get(k, [])])
    m.initialize({"c": values or {}})
    try:
        m.run(n)
    except StopRequested:
        if not stop_ok:
            raise
    finally:
        m.terminate()
    return rows


def scenario(tmp_path: Path, text: str, name: str = "clocks.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


# ------------------------------------------------------------------------------ our clocked FMU
def test_the_description_gives_each_clock_its_kind_interval_and_priority(clocked):
    clocks = read_clocks(clocked)
    assert {n: (c.causality, c.kind(), c.priority) for n, c in clocks.items()} == {
        "sample": ("input", "constant 0.03 s", 1),
        "trigger": ("input", "triggered", 2),
        "alarm": ("output", "triggered", None),
    }
    text = fmu_summary(clocked)
    assert "sample" in text and "clock, constant 0.03 s, priority 1: ticks by itself" in text
    assert "clock, triggered, priority 2: connect a clock or signal to it, or tick it (events)" in text


def test_periodic_ticks_are_exact_and_counted_by_hand(clocked):
    s = open_fmu("c", clocked)
    assert isinstance(s, EventFMU3Slave)
    h, n = 0.01, 30  # 0 .. 0.30 s: sample ticks at 0, 0.03, ..., 0.30 (11), alarm every 4th (2)
    rows = run_master(s, h, n, ["sample_count", "held", "alarm"], values={"event_time": 0.05})
    ticks = s.clock_ticks()
    assert ticks["sample"] == [0.0 + k * 0.03 for k in range(11)]  # bit for bit: t0 + k interval
    assert [r[1] for r in rows if r[0] in ticks["sample"]] == list(range(1, 12))
    assert ticks["alarm"] == [ticks["sample"][3], ticks["sample"][7]]
    assert [r[0] for r in rows if r[3]] == [0.0 + 9 * h, 0.0 + 21 * h]  # the alarm column: 1 where it ticked
    assert s.report()["clocks"] == {"c.sample": 11.0, "c.trigger": 0.0, "c.alarm": 2.0, "c.events": 12.0}
    # events: the 11 sample ticks (the first with the one after initialization) and the time event at 0.05 s
    s.close()


@pytest.mark.slow
def test_triggered_ticks_come_at_the_scheduled_events_and_drive_a_connected_clock(tmp_path, clocked):
    text = f"""
    time: {{start: 0.0, stop: 0.3, step: 0.01}}
    signals:
      u: {{type: ramp, slope: 1.0, stop: 10.0}}
      mode: {{type: step, time: 0.155, after: 2.0}}
    slaves:
      a: {{type: fmu, fmu: {clocked}, parameters: {{alarm_every: 2}}}}
      b: {{type: fmu, fmu: {clocked}, parameters: {{event_time: 0.05}}}}
    connections:
      - u -> a.u
      - u -> b.u
      - a.alarm -> b.trigger
      - {{from: mode, to: b.mode, convert: round}}
    events:
      - {{time: 0.1, tick: [a.trigger]}}
      - {{time: 0.25, tick: [a.trigger, b.trigger]}}
    record: {{signals: all}}
    """
    results = {}
    for sandbox in (False, True):
        path = scenario(
            tmp_path,
            text.replace("parameters: {event_time", f"sandbox: {str(sandbox).lower()}, parameters: {{event_time"),
        )
        out = tmp_path / f"out{sandbox}"
        assert main(["run", str(path), "--out", str(out), "--no-plots", "--quiet"]) == 0
        rows = list(csv.DictReader(open(out / "results.csv")))
        results[sandbox] = (rows, json.loads((out / "metrics.json").read_text())["variants"]["main"]["clocks"])
    rows, clocks = results[False]
    assert results[True] == results[False]  # in-process and sandboxed identical
    t = [float(r["time"]) for r in rows]
    a_triggered = [t[i] for i, r in enumerate(rows) if i and r["a.trigger_count"] != rows[i - 1]["a.trigger_count"]]
    assert a_triggered == [t[10], t[25]]  # the events' points: 0.1 and 0.25
    alarm = [t[i] for i, r in enumerate(rows) if r["a.alarm"] == "1"]
    assert alarm == [t[3], t[9], t[15], t[21], t[27]]  # every 2nd sample tick: 0.03, 0.09, ...
    b_triggers = [int(r["b.trigger_count"]) for r in rows]
    assert b_triggers[-1] == len(alarm) + 1  # a.alarm in the same point, and the event at 0.25
    assert all(b_triggers[i] > b_triggers[i - 1] for i in (3, 9, 15, 21, 25, 27))
    assert int(rows[-1]["b.mode_changes"]) == 1 and int(rows[-1]["b.events"]) == 1
    assert clocks["a.sample"] == 11 and clocks["b.trigger"] == 6 and clocks["a.alarm"] == 5


def test_a_sandboxed_clocked_fmu_ticks_exactly_as_in_process(clocked):
    names = ["sample_count", "held", "alarm", "trigger_count", "trigger_time", "events"]
    events = {4: ["trigger"], 17: ["trigger"]}
    runs = []
    for slave in (open_fmu("c", clocked), SandboxedFMU("c", clocked)):
        rows = run_master(slave, 0.01, 20, names, events=events, values={"event_time": 0.07, "alarm_every": 3})
        runs.append((rows, slave.clock_ticks(), slave.report()))
        slave.close()
    assert runs[1] == runs[0]
    rows, ticks, report = runs[0]
    assert ticks["trigger"] == [rows[4][0], rows[17][0]] and ticks["alarm"] == [0.0 + 2 * 0.03, 0.0 + 5 * 0.03]
    assert report["clocks"]["c.events"] == 7 + 2 + 1  # 7 sample ticks, 2 triggers, the time event


def test_an_fmu_that_iterates_forever_is_a_named_error(clocked):
    s = open_fmu("c", clocked)
    with pytest.raises(
        SimulationError,
        match=rf"slave c failed at t = 0 s: the event did not converge.*after {MAX_EVENT_ITERATIONS} calls",
    ):
        run_master(s, 0.01, 3, ["sample_count"], values={"loop_forever": True})
    s.close()


def test_bad_clock_connections_are_named_at_validation(tmp_path, clocked, capsys):
    base = f"""
    time: {{start: 0.0, stop: 0.3, step: STEP}}
    signals:
      pulse: {{type: constant, value: 0.0}}
    slaves:
      a: {{type: fmu, fmu: {clocked}}}
      b: {{type: fmu, fmu: {clocked}}}
    connections:
      - pulse -> a.trigger
    """
    cases = {
        "- a.alarm -> b.u": "type mismatch: a.alarm (Clock) into b.u (Float64): a clock connects only to a clock",
        "- a.held -> b.trigger": "b.trigger is a clock: its source must be a clock or a scenario signal, "
        "found a.held (Float64)",
        "- a.alarm -> b.sample\n  - pulse -> b.trigger": "incompatible clocks: a.alarm is triggered but b.sample "
        "ticks on its own (constant 0.03 s)",
        "": "input clock b.trigger (triggered) has no source",
    }
    for extra, message in cases.items():
        path = scenario(tmp_path, textwrap.dedent(base).replace("STEP", "0.01") + "  " + extra + "\n")
        assert main(["validate", str(path)]) == 2
        assert message in capsys.readouterr().err
    path = scenario(tmp_path, textwrap.dedent(base).replace("STEP", "0.02") + "  - pulse -> b.trigger\n")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "input clock a.sample (constant 0.03 s) misses communication points: its interval 0.03 s" in err
    assert "is not a whole number of communication steps of 0.02 s" in err


def test_a_tick_event_must_name_a_triggered_input_clock(tmp_path, clocked, capsys):
    path = scenario(
        tmp_path,
        f"""
        time: {{start: 0.0, stop: 0.3, step: 0.01}}
        slaves:
          a: {{type: fmu, fmu: {clocked}}}
        events:
          - {{time: 0.1, tick: [a.trigger, a.sample, a.u]}}
        """,
    )
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "a.sample is constant 0.03 s: only a triggered clock is ticked by an event" in err
    assert "no input clock 'a.u'" in err


# ------------------------------------------------------------------ ticks inside a communication step
EARLY_NAMES = ["sample_count", "sample_time", "burst_count", "burst_time", "early_returns", "steps"]


def burst_ticks(first: float, stop: float) -> list[float]:
    """Early3's countdown by hand: t_1 = 0 + first, t_k+1 = t_k + (k + 1) first."""
    ticks, t = [], 0.0 + first
    while t <= stop:
        ticks.append(t)
        t = t + (len(ticks) + 1) * first
    return ticks


def test_ticks_between_communication_points_come_by_early_return_exact_to_the_bit(early):
    s = open_fmu("c", early["Early3"])
    assert isinstance(s, EventFMU3Slave) and s._capability == "early return"
    rows = run_master(s, 0.01, 30, EARLY_NAMES)  # 0 .. 0.30 s on a grid of 0.01 s
    ticks = s.clock_ticks()
    # sample: interval and shift from the FMU (0.025 s, 0): 13 ticks, every other one inside a step
    assert ticks["sample"] == [0.0 + 0.0 + j * 0.025 for j in range(13)]
    # burst: a countdown with a new interval after every tick: 0.013, 0.039, 0.078, 0.13, 0.195, 0.273
    assert ticks["burst"] == burst_ticks(0.013, 0.3) and len(ticks["burst"]) == 6
    last = dict(zip(["t", *EARLY_NAMES], rows[-1]))
    # inside a step: 6 sample ticks (odd j) and 5 burst ticks (0.13 is a communication point)
    assert last["early_returns"] == 11 and last["steps"] == 30 + 11
    assert s.report()["clocks"] == {"c.sample": 13.0, "c.burst": 6.0, "c.pulse": 0.0, "c.beat": 1.0, "c.events": 19.0}
    # what the others see at a point: the last tick inside the step before it, at the FMU's own time
    at = {round(r[0], 9): dict(zip(EARLY_NAMES, r[1:])) for r in rows}
    assert at[0.03]["sample_count"] == 2 and at[0.03]["sample_time"] == ticks["sample"][1]
    assert at[0.2]["burst_count"] == 5 and at[0.2]["burst_time"] == ticks["burst"][4]
    assert at[0.19]["burst_count"] == 4 and at[0.19]["burst_time"] == ticks["burst"][3]
    assert run_master(s, 0.01, 30, EARLY_NAMES) == rows and s.clock_ticks() == ticks  # reset: a sweep's next run
    s.close()


def test_an_fmu_with_a_variable_step_is_stopped_at_the_ticks_by_shorter_steps(early):
    runs = {}
    for model in ("Early3", "Split3"):
        s = open_fmu("c", early[model])
        rows = run_master(s, 0.01, 30, EARLY_NAMES, values={"sample_interval": 0.03, "sample_shift": 0.005})
        runs[model] = (s.clock_ticks(), [r[:4] for r in rows], rows[-1][5:])
        s.close()
    assert runs["Split3"][:2] == runs["Early3"][:2]  # the same ticks and counts, by either capability
    ticks = runs["Split3"][0]
    assert ticks["sample"] == [0.0 + 0.005 + j * 0.03 for j in range(10)]  # shift 0.005: all inside steps
    assert runs["Early3"][2] == [10 + 5, 30 + 15] and runs["Split3"][2] == [0, 30 + 15]


def test_changing_and_tunable_intervals_the_fmu_gives_are_followed_after_every_tick(early):
    s = open_fmu("c", early["Early3"])
    names = ["pulse_count", "pulse_time", "beat_count", "beat_time"]
    m = Master({"c": s}, [], 0.01, record=[f"c.{r}" for r in names])
    rows: list[list] = []
    m.after_tick.append(lambda k, t, v: rows.append([t, *(v[m.index[f"c.{r}"]] for r in names)]))
    m.before_tick.append(lambda k, t: s.set_parameter("beat_interval", 0.05) if k == 10 else None)
    m.initialize({"c": {"pulse_first": 0.011, "beat_interval": 0.04}})
    m.run(30)
    m.terminate()
    ticks = s.clock_ticks()
    # changing: after tick k the FMU gives (1 + k // 2) 0.011 (fmi3IntervalUnchanged every other tick)
    pulse, t = [], 0.0 + 0.011
    while t <= 0.3:
        pulse.append(t)
        t = t + (1 + len(pulse) // 2) * 0.011
    assert ticks["pulse"] == pulse and len(pulse) == 9  # 0.011 0.022 0.044 0.066 0.099 0.132 0.176 0.22 0.275
    # tunable: 0.04 until beat_interval = 0.05 is set at t = 0.1; the event there reports it, and the
    # next tick is the last one (0.08) plus the new interval
    assert ticks["beat"] == [0.0, 0.04, 0.08] + [0.08 + j * 0.05 for j in range(1, 5)]
    assert rows[-1][1] == 9 and rows[-1][3] == 7 and rows[-1][2] == pulse[-1]
    s.close()


def test_a_sandboxed_fmu_returns_early_exactly_as_in_process(early):
    runs = []
    for slave in (open_fmu("c", early["Early3"]), SandboxedFMU("c", early["Early3"])):
        rows = run_master(slave, 0.01, 20, EARLY_NAMES, values={"burst_first": 0.007})
        runs.append((rows, slave.clock_ticks(), slave.report()))
        slave.close()
    assert runs[1] == runs[0]
    assert runs[0][1]["burst"] == burst_ticks(0.007, 0.2)


def test_an_fmu_that_cannot_stop_inside_a_step_is_refused_naming_the_clock_and_both_numbers(clocked, early):
    s = open_fmu("c", clocked)  # Clocked3: a constant 0.03 s clock, no early return, no variable step
    with pytest.raises(
        SimulationError,
        match=r"input clock sample \(constant 0.03 s\) misses communication points: its interval 0.03 s is not "
        r"a whole number of communication steps of 0.02 s, and the FMU can neither return early on request nor "
        r"take a variable communication step",
    ):
        run_master(s, 0.02, 3, ["sample_count"])
    s.close()
    s = open_fmu("c", early["Rigid3"])  # the interval the FMU gives meets the grid, the countdown does not
    with pytest.raises(
        SimulationError,
        match=r"input clock burst \(countdown\) ticks at t = 0.013, inside the communication step from 0.01 to "
        r"0.02, and the FMU can neither return early on request \(canReturnEarlyAfterIntermediateUpdate\)",
    ):
        run_master(s, 0.01, 5, ["burst_count"], values={"sample_interval": 0.02})
    s.close()


def test_validation_accepts_an_off_grid_clock_where_the_fmu_can_take_a_variable_step(tmp_path, clocked):
    variable = tmp_path / "Clocked3.fmu"  # Clocked3 declaring canHandleVariableCommunicationStepSize
    with zipfile.ZipFile(clocked) as src, zipfile.ZipFile(variable, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(
                    b'canHandleVariableCommunicationStepSize="false"', b'canHandleVariableCommunicationStepSize="true"'
                )
            dst.writestr(item, data)
    text = """
    time: {start: 0.0, stop: 0.3, step: 0.02}
    slaves:
      a: {type: fmu, fmu: FMU}
    events:
      - {time: 0.1, tick: [a.trigger]}
    """
    for fmu, code in ((clocked, 2), (variable, 0)):
        assert main(["validate", str(scenario(tmp_path, text.replace("FMU", str(fmu))))]) == code
    s = open_fmu("c", variable)
    rows = run_master(s, 0.02, 15, ["sample_count"])
    assert s.clock_ticks()["sample"] == [0.0 + j * 0.03 for j in range(11)]  # 0 .. 0.3, every other one inside
    assert rows[-1][1] == 11
    s.close()


def test_in_a_scenario_the_fmu_holds_the_inputs_of_the_point_and_the_others_see_ticks_at_points(tmp_path, early):
    path = scenario(
        tmp_path,
        f"""
        time: {{start: 0.0, stop: 0.1, step: 0.01}}
        signals:
          u: {{type: ramp, slope: 1.0, stop: 10.0}}
        slaves:
          a: {{type: fmu, fmu: {early["Early3"]}}}
        connections:
          - u -> a.u
        record: {{signals: all}}
        """,
    )
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "--no-plots", "--quiet"]) == 0
    rows = {round(float(r["time"]), 9): r for r in csv.DictReader(open(out / "results.csv"))}
    # the tick at 0.025 inside the step from 0.02: u as set at 0.02, seen by the others at 0.03
    assert float(rows[0.03]["a.held"]) == float(rows[0.02]["u.y"]) and float(rows[0.02]["a.held"]) == 0.0 + 0.0
    assert (
        float(rows[0.03]["a.sample_time"]) == 0.025 and rows[0.1]["a.early_returns"] == "5"
    )  # .013 .025 .039 .075 .078
    log = (out / "run.log").read_text()
    assert "engine: python (auto fell back: slave a is an FMI 3.0 FMU with event mode or clocks" in log


# ------------------------------------------------------------------------- the Reference-FMUs
CLOCKS_REFERENCE = [  # Clocks' schedule (its model description), as the Reference-FMUs' own scs_synchronous gives it
    (0, 1, 1, 0, 2), (1, 2, 2, 0, 4), (2, 3, 2, 0, 5), (3, 4, 2, 0, 6), (4, 5, 2, 1, 8),
    (5, 6, 2, 1, 9), (6, 7, 2, 1, 10), (7, 8, 2, 1, 11), (8, 9, 3, 1, 13), (9, 10, 4, 1, 15),
]  # fmt: skip


def test_the_reference_fmu_clocks_runs_in_scheduled_execution():
    s = open_fmu("c", reference_fmu("Clocks"))
    assert isinstance(s, ScheduledSlave)
    names = ["inClock1Ticks", "inClock2Ticks", "inClock3Ticks", "totalInClockTicks", "outClock"]
    rows = run_master(s, 1.0, 9, names, events={0: ["inClock2"], 1: ["inClock2"], 8: ["inClock2"], 9: ["inClock2"]})
    assert [tuple(r[:5]) for r in rows] == CLOCKS_REFERENCE
    ticks = s.clock_ticks()
    assert ticks["inClock1"] == [float(k) for k in range(10)]
    assert ticks["inClock2"] == [0.0, 1.0, 8.0, 9.0] and ticks["inClock3"] == [4.0]
    assert ticks["outClock"] == [2.0, 6.0, 9.0]  # totalInClockTicks reached 5, 10, 15
    s.close()


def _reference_result(fmu: Path, model: str) -> list[list[float]]:
    with zipfile.ZipFile(fmu) as zf:
        text = zf.read(f"extra/org.fmi-standard.fmi-ls-ref/{model}_out.csv").decode()
    return [[float(x) for x in row] for row in list(csv.reader(io.StringIO(text)))[1:]]


@pytest.mark.parametrize(
    ("model", "h", "n", "names"), [("Stair", 0.2, 50, ["counter"]), ("BouncingBall", 0.01, 300, ["h", "v"])]
)
def test_reference_fmus_in_event_mode_match_their_reference_results(model, h, n, names):
    fmu = reference_fmu(model)
    s = open_fmu("c", fmu)
    assert isinstance(s, EventFMU3Slave)
    rows = run_master(s, h, n, names, stop_ok=model == "Stair")  # Stair stops when its counter reaches 10
    ref = _reference_result(fmu, model)
    assert len(rows) == len(ref)
    for mine, theirs in zip(rows, ref):
        assert mine[0] == pytest.approx(theirs[0], abs=1e-12)
        assert mine[1:] == pytest.approx(theirs[1:], abs=1e-9)
    events = s.report()["clocks"]["c.events"] - 1  # the first is the one after initialization
    if model == "Stair":
        assert events == sum(1 for a, b in itertools.pairwise(ref) if b[1] != a[1])  # the counter's steps
    s.close()


def test_a_second_run_of_the_same_slave_ticks_the_same(clocked):
    """Sweeps reuse a slave: reset, and the clocks start again from t0."""
    s = open_fmu("c", clocked)
    first = run_master(s, 0.01, 12, ["sample_count", "alarm"], events={5: ["trigger"]})
    ticks = s.clock_ticks()
    second = run_master(s, 0.01, 12, ["sample_count", "alarm"], events={5: ["trigger"]})
    assert second == first and s.clock_ticks() == ticks
    assert ticks["trigger"] == [pytest.approx(0.05, abs=1e-15)] and len(ticks["sample"]) == 5
    s.close()


def test_export_ssp_refuses_clock_connections(tmp_path, clocked, capsys):
    path = scenario(
        tmp_path,
        f"""
        time: {{start: 0.0, stop: 0.3, step: 0.01}}
        slaves:
          a: {{type: fmu, fmu: {clocked}, parameters: {{alarm_every: 2}}}}
          b: {{type: fmu, fmu: {clocked}}}
        connections:
          - a.alarm -> b.trigger
        events:
          - {{time: 0.1, tick: [a.trigger]}}
        """,
    )
    assert main(["export-ssp", str(path), "--out", str(tmp_path / "x.ssp")]) == 2
    err = capsys.readouterr().err
    assert "SSP 1.0 defines no clock connectors, so a.alarm -> b.trigger cannot be exported" in err
    assert not (tmp_path / "x.ssp").exists()


def test_ssp_import_refuses_a_connector_on_a_clock(tmp_path, clocked, capsys):
    (tmp_path / "Clocked3.fmu").write_bytes(clocked.read_bytes())
    ssd = tmp_path / "SystemStructure.ssd"
    ssd.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="clocked">\n'
        '  <ssd:System name="root">\n'
        "    <ssd:Elements>\n"
        '      <ssd:Component name="a" type="application/x-fmu-sharedlibrary" source="Clocked3.fmu">\n'
        "        <ssd:Connectors>\n"
        '          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>\n'
        '          <ssd:Connector name="alarm" kind="output"><ssc:Real/></ssd:Connector>\n'
        "        </ssd:Connectors>\n"
        "      </ssd:Component>\n"
        "    </ssd:Elements>\n"
        "  </ssd:System>\n"
        "</ssd:SystemStructureDescription>\n"
    )
    assert main(["validate", str(ssd)]) == 2
    err = capsys.readouterr().err
    assert (
        "SystemStructure.ssd:8: connector 'alarm' of 'a' is an FMI 3.0 clock (triggered): SSP 1.0 defines no clock"
        in err
    )
