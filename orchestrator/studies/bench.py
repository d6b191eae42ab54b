"""``slfm bench``: cost per communication step of the closed loop, of the orchestrator, and of the FMU.

Everything is measured in one process and one run, after a warm-up, over several repetitions;
per-step figures are the median over repetitions of (wall time / steps), and p99 comes from the
per-tick durations of one more, instrumented, repetition. The ratios are quotients of those
medians, as specified; the ``_paired`` ratios are the median of the per-repetition quotients, a
second estimate (over six runs on a noisy VM it spread more than the quotient of medians). The
hand-written loop uses the very same slave objects, bound to the same variables, and keeps the
same rows in memory: what it does not have is the orchestrator (ordering, connection transfer,
checks, hooks) and the CSV stream.
"""

from __future__ import annotations

import gc
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from orchestrator.engine.graph import Connection
from orchestrator.engine.master import Master
from orchestrator.engine.slave import Slave
from orchestrator.errors import SlfmError
from orchestrator.interop.ssp_export import export_ssp
from orchestrator.results.recorder import Recorder
from orchestrator.run.native_engine import build_native_master
from orchestrator.scenario.assemble import build_master, make_slave, start_values
from orchestrator.scenario.checks.engine import config_obstacle
from orchestrator.scenario.files import Scenario, load_scenario
from orchestrator.slaves.fmu.fmi2 import FMUSlave

Timed = tuple[Callable[[Any], None], Callable[[], Any]]  # (run, untimed setup returning run's argument)


def _samples_us(cases: dict[str, Timed], steps: int, repeats: int) -> dict[str, list[float]]:
    """Each case's time per step in every repetition; the cases take turns, repetition by
    repetition, so that a drift of the machine's speed (these are shared VMs) hits them alike."""
    for run, setup in cases.values():
        run(setup())  # warm-up
    samples: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(repeats):
        for name, (run, setup) in cases.items():
            state = setup()
            gc.collect()
            start = time.perf_counter()
            run(state)
            samples[name].append((time.perf_counter() - start) / steps * 1e6)
    return samples


def _medians_us(cases: dict[str, Timed], steps: int, repeats: int) -> dict[str, float]:
    """Median over repetitions of each case's time per step (see :func:`_samples_us`)."""
    return {name: statistics.median(values) for name, values in _samples_us(cases, steps, repeats).items()}


def _paired_ratio(a: list[float], b: list[float]) -> float:
    """Median of a_i / b_i over repetitions; each pair ran back to back, so a slow spell that lasts
    a whole pair cancels in its quotient."""
    return statistics.median(x / y for x, y in zip(a, b))


def _p99_us(durations_ns: list[int]) -> float:
    return float(np.percentile(np.diff(np.array(durations_ns)), 99)) / 1e3


def _closed_loop(
    scn: Scenario, steps: int, repeats: int, tmp: Path, fast: Scenario | None = None
) -> tuple[dict[str, float], dict[str, Any]]:
    slaves = {name: make_slave(cfg) for name, cfg in scn.slaves.items()}
    values = start_values(scn)

    def prepare(record_csv: bool) -> tuple[Master, Recorder | None]:
        master = build_master(scn, slaves)
        master.initialize(values)
        rec = None
        if record_csv:
            rec = Recorder(tmp / "bench.csv", scn.record, [master.index[n] for n in scn.record], steps)
            master.after_tick.append(rec)
        return master, rec

    def orchestrated(prepared: tuple[Master, Recorder]) -> None:
        master, rec = prepared
        master.run(steps)
        rec.close()  # the run is over when the CSV is complete

    # The same slaves, bound by the master exactly as above, driven by a loop written for this scenario.
    def hand(m: Master) -> None:
        stages = [m._stages[n] for n in m.order]
        slots = [m.index[n] for n in scn.record]
        values = m.values
        table = np.empty((steps + 1, 1 + len(slots)))
        h = scn.h
        for k in range(steps + 1):
            t = k * h
            for st in stages:
                if st.pre_read:
                    values[st.out_start : st.out_end] = st.slave.get_outputs()
            for st in stages:
                st.slave.set_inputs([values[i] for i in st.plain_sources])
                if st.post_read:
                    values[st.out_start : st.out_end] = st.slave.get_outputs()
            row = table[k]
            row[0] = t
            row[1:] = [values[i] for i in slots]
            if k < steps:
                for st in stages:
                    st.slave.do_step(t, h)

    cases: dict[str, Timed] = {
        "closed": (orchestrated, lambda: prepare(True)),
        "hand": (hand, lambda: prepare(False)[0]),
    }
    fast_slaves: dict[str, Any] = {}
    if fast is not None:  # the loop the native engine can run, on both engines, taking turns with the above
        fast_slaves = {name: make_slave(cfg) for name, cfg in fast.slaves.items()}

        def on(engine: str, csv: bool = True) -> tuple[Master, Recorder]:
            master = build_native_master(fast, fast_slaves)
            master.engine = engine
            master.initialize(start_values(fast))
            path = tmp / f"bench-{engine}.csv" if csv else None
            rec = Recorder(path, fast.record, [master.index[n] for n in fast.record], steps)
            master.after_tick.append(rec)
            return master, rec

        cases["native"] = (orchestrated, lambda: on("native"))
        cases["native_memory"] = (orchestrated, lambda: on("native", csv=False))  # the rows kept, no CSV
        cases["fast_python"] = (orchestrated, lambda: on("python"))
    loops = _samples_us(cases, steps, repeats)
    for slave in fast_slaves.values():
        slave.close()
    closed, hand_us = statistics.median(loops["closed"]), statistics.median(loops["hand"])
    master, rec = prepare(True)
    assert rec is not None  # prepare(True) records
    ticks: list[int] = []
    master.before_tick.append(lambda k, t: ticks.append(time.perf_counter_ns()))
    master.run(steps)
    rec.close()
    closed_p99 = _p99_us(ticks)

    # Own cost of the controller and the observer: replay their recorded inputs.
    own = {}
    for name in ("controller", "observer"):
        st = master._stages.get(name)
        if st is None:
            continue
        slave = st.slave
        inputs = [[0.1 * (i + 1)] * len(st.sources) for i in range(8)]

        def replay(_: Any, slave: Slave = slave, inputs: list[list[float]] = inputs) -> None:
            for k in range(steps):
                slave.set_inputs(inputs[k & 7])
                slave.get_outputs()
                slave.do_step(k * scn.h, scn.h)

        own[f"{name}_us_per_step"] = _medians_us({name: (replay, lambda: None)}, steps, repeats)[name]
    result = {
        "closed_loop_us_per_step": closed,
        "closed_loop_p99_us": closed_p99,
        "hand_loop_us_per_step": hand_us,
        "overhead_ratio": closed / hand_us,
        "overhead_ratio_paired": _paired_ratio(loops["closed"], loops["hand"]),
        **own,
    }
    if fast is not None:
        native_us, python_us = statistics.median(loops["native"]), statistics.median(loops["fast_python"])
        result.update(
            {
                "native_loop_us_per_step": native_us,
                "native_loop_memory_us_per_step": statistics.median(loops["native_memory"]),
                "compiled_python_master_us_per_step": python_us,
                "native_vs_python_master": python_us / native_us,
                "native_vs_python_master_paired": _paired_ratio(loops["fast_python"], loops["native"]),
                "native_speedup": closed / native_us,  # against this scenario's own (Python-slave) loop
                "native_speedup_paired": _paired_ratio(loops["closed"], loops["native"]),
                "native_recorded_signals": len(fast.record),
            }
        )
    master.close()
    return result, {"slaves": list(master.order), "recorded_signals": len(scn.record)}


def _single_fmu(scn: Scenario, steps: int, repeats: int) -> dict[str, float]:
    """The scenario's first FMU alone: its first connected input held at 0.01, its first two outputs read."""
    name, cfg = next((n, c) for n, c in scn.slaves.items() if c.is_fmu)
    fmu = cfg.fmu_file()
    u_name = next(c.dst_var for c in scn.connections if c.dst == name)
    y_names = [v for v, var in cfg.variables.items() if var.causality == "output"][:2]
    plant = FMUSlave("plant", fmu)

    from orchestrator.slaves.fmu.sandbox import SandboxedFMU
    from orchestrator.slaves.signals import Constant

    src = Constant("u")
    boxed = SandboxedFMU("plant", fmu)
    conn = [Connection("u", "y", "plant", u_name)]

    def setup(plant_slave: Any) -> Master:
        m = Master({"u": src, "plant": plant_slave}, conn, h=1e-3, record=[f"plant.{y}" for y in y_names])
        m.initialize({"u": {"value": 0.01}})
        return m

    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(fmu))
    identifier = md.coSimulation.modelIdentifier
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=identifier, instanceName="hand")
    slave.instantiate()

    def fmpy_setup() -> None:
        slave.reset()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()

    def fmpy_hand(_: Any) -> None:
        tau, out = [vr[u_name]], [vr[y] for y in y_names]
        for k in range(steps):
            slave.setReal(tau, [0.01])
            slave.doStep(k * 1e-3, 1e-3)
            slave.getReal(out)

    def run(m: Master) -> None:
        m.run(steps)

    cases = {
        "single": (run, lambda: setup(plant)),
        "hand": (fmpy_hand, fmpy_setup),
        "sandboxed": (run, lambda: setup(boxed)),
    }
    samples = _samples_us(cases, steps, repeats)
    single, hand = statistics.median(samples["single"]), statistics.median(samples["hand"])
    slave.freeInstance()
    plant.close()
    boxed.terminate()
    boxed.close()
    return {
        "single_fmu_us_per_step": single,
        "fmpy_hand_fmu_us_per_step": hand,
        "single_fmu_ratio": single / hand,
        "single_fmu_ratio_paired": _paired_ratio(samples["single"], samples["hand"]),
        # the same FMU behind `sandbox: true` (a child process, one pipe round trip per step)
        "sandboxed_fmu_us_per_step": statistics.median(samples["sandboxed"]),
    }


def _native_scenario(scenario: Path, scn: Scenario, tmp: Path) -> tuple[Scenario, str]:
    """The loop the native engine measures, and what it is.

    The scenario's compiled twin (``NAME_compiled.yaml`` beside it), or the scenario itself when it can
    run natively, or else its first FMU driven by a sine signal with every signal recorded.
    """
    twin = scenario.with_name(f"{scenario.stem}_compiled.yaml")
    if twin.is_file():
        return load_scenario(twin)[0], twin.stem
    if config_obstacle(scn.slaves, scn.connections, scn.record, scn.events, scn.realtime is not None) is None:
        return scn, scn.name
    name, cfg = next((n, c) for n, c in scn.slaves.items() if c.is_fmu)
    u_name = next(v for v, var in cfg.variables.items() if var.causality == "input")
    tree = {
        "name": f"{scn.name}_{name}_sine",
        "time": {"start": scn.t0, "stop": scn.stop, "step": scn.h},
        "slaves": {name: {"type": "fmu", "fmu": cfg.fmu_ref}},
        "signals": {"u": {"type": "sine", "amplitude": 0.01, "frequency": 1.0}},
        "connections": [f"u -> {name}.{u_name}"],
        "record": {"signals": "all"},
    }
    if scn.tree.get("model"):
        tree["model"] = scn.tree["model"]
    path = tmp / "native_loop.yaml"
    path.write_text(yaml.safe_dump(tree, sort_keys=False))
    return load_scenario(path)[0], f"{name} of {scn.name} driven by a sine signal (no compiled twin)"


ECOS_PROBE = """
import json, sys, time
from ecospy import EcosSimulation
ssp, steps, repeats, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
out = []
for _ in range(repeats + 1):  # the first is the warm-up
    with EcosSimulation(step_size=h, ssp_path=ssp) as sim:
        sim.init()
        start = time.perf_counter()
        sim.step(steps)
        out.append((time.perf_counter() - start) / steps * 1e6)
        sim.terminate()
print(json.dumps(out[1:]))
"""


def _ecos(scn: Scenario, steps: int, repeats: int, tmp: Path) -> dict[str, Any]:
    """Ecos (ecospy, when installed) stepping the native loop's FMUs and their connections, from an SSP
    package of them (signal-driven inputs keep their start values; Ecos records nothing)."""
    try:
        package = export_ssp(scn, tmp / "ecos.ssp", ports=False)
    except SlfmError as exc:
        return {"ecos_us_per_step": None, "ecos_note": str(exc)}
    env = {**os.environ, "LD_LIBRARY_PATH": f"{sys.prefix}/lib:{os.environ.get('LD_LIBRARY_PATH', '')}"}
    args = [sys.executable, "-c", ECOS_PROBE, str(package), str(steps), str(repeats), repr(scn.h)]
    proc = subprocess.run(args, capture_output=True, text=True, env=env, timeout=600)
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        return {"ecos_us_per_step": None, "ecos_note": f"Ecos did not run: {last}"}
    return {"ecos_us_per_step": statistics.median(json.loads(proc.stdout))}


def run_bench(scenario: Path, steps: int = 10000, repeats: int = 5) -> dict[str, Any]:
    """All benchmark figures as one dictionary (microseconds per step unless the key says otherwise).

    Parameters
    ----------
    scenario : Path
        The closed loop to measure; its first FMU slave is also measured alone.
    steps, repeats : int
    """
    scn = load_scenario(scenario)[0]
    with tempfile.TemporaryDirectory(prefix="slfm-bench-") as tmp:
        fast, what = _native_scenario(Path(scenario), scn, Path(tmp))
        loop, info = _closed_loop(scn, steps, repeats, Path(tmp), fast)
        ecos = _ecos(fast, steps, repeats, Path(tmp))
    if ecos["ecos_us_per_step"] is not None:
        ecos["native_to_ecos_ratio"] = loop["native_loop_us_per_step"] / ecos["ecos_us_per_step"]
        ecos["native_memory_to_ecos_ratio"] = loop["native_loop_memory_us_per_step"] / ecos["ecos_us_per_step"]
    out: dict[str, Any] = {**loop, "native_loop": what, **ecos, **_single_fmu(scn, steps, repeats)}
    out["steps"] = steps
    out["repeats"] = repeats
    out["cores"] = os.cpu_count()
    out["realtime_factor_closed_loop"] = scn.h * 1e6 / loop["closed_loop_us_per_step"]
    out.update(info)
    return out


def print_bench(result: dict[str, Any], as_json: bool = False) -> None:
    """Print the figures of :func:`run_bench`: one JSON object, or one line per figure."""
    if as_json:
        print(json.dumps(result))
        return
    for key, value in result.items():
        text = f"{value:.3f}" if isinstance(value, float) and math.isfinite(value) else str(value)
        print(f"{key:32s} {text}")
