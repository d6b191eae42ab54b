"""Hardware-in-the-loop: protocol, bridge, watchdog, emulator faults, real-time pacing."""

from __future__ import annotations

import itertools
import json
import re
import signal
import socket
import struct
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from orchestrator.cli import main
from orchestrator.engine.pacing import RealTimePacer
from orchestrator.engine.slave import Variable
from orchestrator.errors import SimulationError
from orchestrator.results.recorder import read_csv
from orchestrator.slaves.hil import protocol as pr
from orchestrator.slaves.hil.bridge import HILSlave

ROOT = Path(__file__).resolve().parents[1]
HIL = ROOT / "scenarios" / "hil_loopback.yaml"


# ---------------------------------------------------------------- protocol
def test_round_trip_and_layout():
    p = pr.Packet(pr.MEASUREMENT, 7, 1.5, 3, 1.25, 0.002, (0.1, -2.0, 3e-9))
    data = pr.encode(p)
    assert len(data) == pr.HEADER_SIZE + 3 * 8 + 4 == 72
    assert data[:4] == b"SLFM" and data[4] == 1 and data[5] == pr.MEASUREMENT
    assert struct.unpack_from("<I", data, 8)[0] == 7
    assert pr.decode(data) == p
    hello = pr.Packet(pr.HELLO, 0, 0.0, text=pr.signals_text(["tau"], ["theta_t", "theta_c"]))
    assert pr.parse_signals(pr.decode(pr.encode(hello)).text) == (["tau"], ["theta_t", "theta_c"])


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda d: d[:10], r"shorter than a header"),
        (lambda d: b"ABCD" + d[4:], r"bad magic"),
        (lambda d: d[:4] + b"\x02" + d[5:], r"protocol version 2"),
        (lambda d: d[:5] + b"\x09" + d[6:], r"unknown packet kind 9"),
        (lambda d: d[:-12] + d[-4:], r"declares 3 items but the datagram has"),
        (lambda d: d[:50] + bytes([d[50] ^ 1]) + d[51:], r"CRC mismatch"),
    ],
)
def test_invalid_datagrams_are_refused_with_a_reason(mutate, message):
    data = pr.encode(pr.Packet(pr.MEASUREMENT, 1, 0.0, values=(1.0, 2.0, 3.0)))
    with pytest.raises(pr.ProtocolError, match=message):
        pr.decode(mutate(data))


def test_sequence_comparison_wraps_around():
    assert pr.newer(5, 4) and not pr.newer(4, 5) and not pr.newer(4, 4)
    assert pr.newer(2, 0xFFFFFFFE)  # after wrap-around
    assert not pr.newer(0xFFFFFFFE, 2)


@pytest.mark.slow
@settings(max_examples=3000, deadline=None)
@given(st.binary(max_size=200))
def test_random_bytes_never_escape_as_anything_but_protocol_error(data):
    try:
        pr.decode(data)
    except pr.ProtocolError:
        pass


@settings(max_examples=500, deadline=None)
@given(st.lists(st.floats(allow_nan=False), max_size=20), st.integers(0, 2**32 - 1), st.integers(0, 1))
def test_mutated_packets_decode_exactly_or_are_refused(values, seq, flip):
    data = bytearray(pr.encode(pr.Packet(pr.MEASUREMENT, seq, 1.0, values=tuple(values))))
    if flip:
        data[len(data) // 2] ^= 0x40
    try:
        packet = pr.decode(bytes(data))
    except pr.ProtocolError:
        assert flip
        return
    assert not flip and packet.values == tuple(values) and packet.seq == seq


@settings(max_examples=40, deadline=None)
@given(st.lists(st.binary(min_size=0, max_size=120), min_size=1, max_size=30))
def test_the_bridge_receive_path_survives_random_datagrams(datagrams):
    """Random bytes sent to a configured bridge: counted as invalid, no exception, values held."""
    rig = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rig.bind(("127.0.0.1", 0))
    bridge = HILSlave(
        "plant",
        {"tau": Variable("tau", "input"), "y": Variable("y", "output", start=0.5)},
        {"address": f"127.0.0.1:{rig.getsockname()[1]}"},
    )
    bridge.bind(["tau"], ["y"])
    # a minimal rig: answer the HELLO, then send garbage
    import threading

    def serve():
        _data, addr = rig.recvfrom(4096)
        rig.sendto(pr.encode(pr.Packet(pr.WELCOME, 0, 0.0, text="in=tau;out=y")), addr)
        for d in datagrams:
            rig.sendto(d, addr)

    thread = threading.Thread(target=serve)
    thread.start()
    bridge.setup(0.0, {})
    thread.join()
    time.sleep(0.01)
    assert bridge.get_outputs() == [0.5]  # nothing valid arrived: the start value is held
    assert bridge.stats["received"] == 0
    bridge.terminate()
    rig.close()


# ---------------------------------------------------------------- configure
def test_a_rig_that_does_not_answer_the_handshake_is_a_clear_error():
    silent = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    silent.bind(("127.0.0.1", 0))  # listens, never answers
    bridge = HILSlave(
        "plant",
        {"tau": Variable("tau", "input")},
        {"address": f"127.0.0.1:{silent.getsockname()[1]}", "configure_timeout": 0.5},
    )
    bridge.bind(["tau"], [])
    start = time.perf_counter()
    with pytest.raises(SimulationError, match=r"did not answer the handshake within 0.5 s"):
        bridge.setup(0.0, {})
    assert time.perf_counter() - start >= 0.5  # it waited the whole configure_timeout
    silent.close()


def test_a_rig_with_other_signals_is_refused_with_both_lists(tmp_path, capsys):
    out = tmp_path / "o"
    code = main(
        [
            "run",
            str(HIL),
            "--out",
            str(out),
            "--no-plots",
            "--quiet",
            "--set",
            "time.stop=0.2",
            "--set",
            "record.signals=[plant.theta_t, plant.encoder]",
            "--set",
            "slaves.plant.fmu=" + str(_fmu_with_extra_output(tmp_path)),
            "--set",  # the rig runs the plain plant (by default it would serve the slave's own FMU)
            "slaves.plant.hil.emulator.plant=builtin:SLFMPlant",
        ]
    )
    err = capsys.readouterr().err
    assert code == 1
    assert "declares inputs [tau, tau_d] and outputs [theta_t, theta_c, tau_applied" in err
    assert "but the scenario needs inputs [tau] and outputs [" in err and "encoder" in err


def _fmu_with_extra_output(tmp_path: Path) -> Path:
    """A copy of the plant FMU whose description also lists an output 'encoder' the rig lacks."""
    import zipfile

    from fmus.build import ensure_fmu

    src = ensure_fmu(2)
    dst = tmp_path / "plant_with_encoder.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                var = (
                    '    <ScalarVariable name="encoder" valueReference="900" causality="output" '
                    'variability="continuous" initial="calculated">\n      <Real unit="rad"/>\n'
                    "    </ScalarVariable>\n  </ModelVariables>"
                )
                text = text.replace("  </ModelVariables>", var)
                data = text.encode()
            zout.writestr(item, data)
    return dst


# ---------------------------------------------------------------- the loop
def _run(tmp_path: Path, name: str, scenario: Path, *sets: str) -> tuple[int, dict, Path]:
    out = tmp_path / name
    args = ["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]
    for s in sets:
        args += ["--set", s]
    code = main(args)
    return code, json.loads((out / "metrics.json").read_text())["variants"]["main"], out


@pytest.mark.slow
def test_loopback_follows_the_pure_simulation(tmp_path):
    # 10 s at 1 kHz, as the issue asks: the difference sits in the transient, a shorter run inflates its RMS
    code, m, out = _run(
        tmp_path, "hil", HIL, "slaves.plant.hil.watchdog.misses=500", "slaves.plant.hil.watchdog.timeout=1.0"
    )
    assert code == 0, m["run"]
    _, _, sim_out = _run(tmp_path, "sim", ROOT / "scenarios" / "paper_regulation.yaml")
    h_names, hil = read_csv(out / "results.csv")
    s_names, sim = read_csv(sim_out / "results.csv")
    a, b = hil[:, h_names.index("plant.theta_t")], sim[:, s_names.index("plant.theta_t")]
    rms = float(np.sqrt(np.mean((a - b) ** 2)))
    assert rms <= 1e-3, rms
    assert m["realtime"]["realtime_factor"] <= 1.0 + 1e-9  # paced: never ahead of the wall clock
    assert m["hil"]["received"] > 9900 and m["hil"]["watchdog_tripped"] == 0.0
    assert 0.0 < m["hil"]["rtt_ms_p50"] <= m["hil"]["rtt_ms_p99"]


@pytest.mark.slow
def test_loss_and_jitter_are_survived_and_counted(tmp_path):
    code, m, _out = _run(
        tmp_path,
        "lossy",
        HIL,
        "time.stop=4.0",
        "slaves.plant.hil.emulator.loss=0.1",
        "slaves.plant.hil.emulator.jitter_ms=2.0",
        "slaves.plant.hil.emulator.latency_ms=2.0",
        # the watchdog is not under test here: do not let a loaded CI machine trip it
        "slaves.plant.hil.watchdog.misses=500",
        "slaves.plant.hil.watchdog.timeout=1.0",
    )
    assert code == 0, m["run"]
    # about 10 % of some 4000 measurements never arrive; jitter makes others late (dropped as stale)
    assert 200 < m["hil"]["lost"] < 700
    assert m["hil"]["late"] > 0
    assert m["hil"]["received"] + m["hil"]["late"] + m["hil"]["lost"] > 3900
    assert m["tip"]["final_error"] is not None and abs(m["tip"]["final_error"]) < 0.02  # still regulates
    assert m["tip"]["overshoot_pct"] < 20.0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--loss", "1.5"], r"--loss: expected a probability from 0 to 1, found 1.5"),
        (["--rate", "0"], r"--rate: expected a rate in Hz from 0.001 to 100000, found 0.0"),
        (["--rate", "1e-300"], r"--rate: expected a rate in Hz from 0.001 to 100000, found 1e-300"),
        (["--rate", "nan"], r"--rate: expected a rate in Hz from 0.001 to 100000, found nan"),
        (["--rate", "inf"], r"--rate: expected a rate in Hz from 0.001 to 100000, found inf"),
        (["--latency-ms", "-1"], r"--latency-ms: expected milliseconds from 0 to 10000, found -1.0"),
        (["--fifo-priority", "120"], r"--fifo-priority: expected a priority from 0 to 99, found 120"),
        (["--listen", "127.0.0.1:99999"], r"--listen: expected HOST:PORT with a port from 0 to 65535"),
        (["--listen", "no-such-host.invalid:5000"], r"--listen: cannot resolve host 'no-such-host.invalid'"),
        (["--listen", "192.0.2.1:5000"], r"--listen: 192.0.2.1 \(192.0.2.1\) is not an address of this machine"),
        (
            ["--key-env", "SLFM_TEST_NO_SUCH_VARIABLE"],
            r"the environment variable SLFM_TEST_NO_SUCH_VARIABLE is not set",
        ),
        (["--plant", "/no/such.fmu"], r"--plant /no/such.fmu: FMU file /no/such.fmu does not exist"),
        (
            ["--plant", "builtin:Nope"],
            r"unknown built-in FMU 'builtin:Nope'; expected one of builtin:SLFMPlant, builtin:QuanserRFL",
        ),
        (["--plant", str(HIL)], r"hil_loopback.yaml is not a readable FMU"),
    ],
)
def test_bad_emulator_options_are_refused(args, message, capsys):
    from orchestrator.slaves.hil.emulator import main as emulator_main

    assert emulator_main(args) == 2
    assert re.search(message, capsys.readouterr().err)


def _start_emulator(tmp_path: Path, *extra: str) -> tuple[subprocess.Popen, str, Path]:
    log = tmp_path / "commands.csv"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator.slaves.hil.emulator",
            "--listen",
            "127.0.0.1:0",
            "--log",
            str(log),
            *extra,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    line = proc.stdout.readline()
    assert line.startswith("listening on "), line + proc.stderr.read()
    return proc, line.split("listening on ")[1].strip(), log


def _external(tmp_path: Path, address: str) -> Path:
    # 100 misses (0.1 s at 1 kHz), not the rig's usual 20: a CI machine busy with something else
    # once starved the emulator for over 20 ms and tripped it at t = 0.02 s; the trip still comes
    # well inside the tests' limits.
    path = tmp_path / "external.yaml"
    path.write_text(
        f"extends: {ROOT / 'scenarios' / 'paper_regulation.yaml'}\nplots: []\nslaves:\n  plant:\n    type: hil\n"
        f"    hil: {{address: '{address}', watchdog: {{misses: 100, timeout: 0.2}}}}\n"
    )
    return path


@pytest.mark.slow
def test_a_rig_that_falls_silent_trips_the_watchdog_into_the_safe_command(tmp_path, capsys):
    proc, address, log = _start_emulator(tmp_path, "--stop-after", "1.5")
    try:
        code, m, out = _run(tmp_path, "silent", _external(tmp_path, address), "time.stop=5.0")
    finally:
        proc.terminate()
        proc.wait(timeout=10)
    err = capsys.readouterr().err
    assert code == 1
    assert "watchdog tripped" in err and "the safe command (zero) was sent" in err
    _, data = read_csv(out / "results.csv")
    assert 1.0 < data[-1, 0] < 1.9  # every step up to the trip is kept, and the trip came within the limit
    last = log.read_text().strip().splitlines()[-1].split(",")
    assert int(last[1]) & pr.FLAG_SAFE and all(float(v) == 0.0 for v in last[2:])  # the rig's last command: zero
    assert m["hil"]["watchdog_tripped"] == 1.0


@pytest.mark.slow
def test_a_killed_emulator_trips_the_watchdog_and_keeps_the_results(tmp_path, capsys):
    proc, address, _ = _start_emulator(tmp_path)
    scenario = _external(tmp_path, address)
    runner = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator",
            "run",
            str(scenario),
            "--out",
            str(tmp_path / "k"),
            "--no-plots",
            "--quiet",
            "--set",
            "time.stop=6.0",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(3.0)
    proc.send_signal(signal.SIGKILL)
    _, err = runner.communicate(timeout=60)
    assert runner.returncode == 1, err
    assert "watchdog tripped" in err
    _, data = read_csv(tmp_path / "k" / "results.csv")
    assert data.shape[0] > 500
    m = json.loads((tmp_path / "k" / "metrics.json").read_text())["variants"]["main"]
    assert m["run"]["status"] == "failed" and m["hil"]["watchdog_tripped"] == 1.0


# Pacing tests assert what holds on any machine: a paced run never finishes ahead of the wall clock,
# and a loop that cannot keep up is counted (skip) or stopped (strict). How closely a machine keeps
# to its deadlines is a benchmark's figure (`slfm run scenarios/hil_loopback.yaml` prints it), not a
# test's: a loaded CI machine once missed 51 deadlines of 1 ms in a 1 s run.
@pytest.mark.parametrize("speed", [1.0, 2.0])
def test_a_paced_run_takes_at_least_its_simulated_time(tmp_path, speed):
    started = time.perf_counter()
    code, m, _out = _run(
        tmp_path,
        "rt",
        ROOT / "scenarios" / "paper_regulation.yaml",
        "time.stop=0.5",
        "realtime.enabled=true",
        f"realtime.speed={speed}",
    )
    wall = time.perf_counter() - started
    assert code == 0, m["run"]
    assert wall >= 0.5 / speed  # unpaced, this run takes about 0.02 s
    rt = m["realtime"]
    assert 0.0 < rt["realtime_factor"] <= speed * (1.0 + 1e-9)
    assert 0.0 <= rt["lateness_us_p50"] <= rt["lateness_us_p99"] <= rt["lateness_us_max"]
    assert rt["overruns"] == int(rt["overruns"]) >= 0.0
    assert "SCHED_FIFO" in rt["notes"]  # granted or refused, the report says which


def test_strict_pacing_stops_a_run_that_cannot_keep_up(tmp_path, capsys):
    # a 1 us period at h = 1 ms: no Python loop keeps that, so every tick after the first is late
    code, m, out = _run(
        tmp_path,
        "strict",
        ROOT / "scenarios" / "paper_regulation.yaml",
        "time.stop=1.0",
        "realtime.enabled=true",
        "realtime.speed=1000",
        "realtime.overrun=strict",
        "realtime.max_overruns=5",
    )
    assert code == 1
    assert "6 deadlines missed by more than a period (limit 5)" in capsys.readouterr().err
    assert m["run"]["status"] == "failed" and m["realtime"]["overruns"] == 6.0
    _, data = read_csv(out / "results.csv")
    # every tick completed before the stop is kept (the first tick may or may not count as late)
    assert 5 <= data.shape[0] <= 7
    assert np.allclose(np.diff(data[:, 0]), 1e-3)


def _late_ticks(pacer: RealTimePacer, n: int, work_s: float) -> None:
    for k in range(n):
        pacer(k, k * pacer.h)
        time.sleep(work_s)


def test_skip_pacing_counts_every_late_tick_and_goes_on():
    pacer = RealTimePacer(1e-3, 10, fifo=False)
    _late_ticks(pacer, 10, 3e-3)  # 3 ms of work per 1 ms tick: tick k is at least 2k ms late
    assert pacer.overruns == 9
    assert np.all(pacer.lateness[1:10] >= 2e-3 * np.arange(1, 10) - 1e-6)
    assert pacer.report()["lateness_us_max"] >= 18000.0


def test_strict_pacing_raises_after_the_allowed_overruns():
    pacer = RealTimePacer(1e-3, 10, overrun="strict", max_overruns=3, fifo=False)
    with pytest.raises(SimulationError, match=r"4 deadlines missed by more than a period \(limit 3\)"):
        _late_ticks(pacer, 10, 3e-3)
    assert pacer.ticks == 5


def _blas_threads() -> list[int]:
    from threadpoolctl import threadpool_info

    return [pool["num_threads"] for pool in threadpool_info() if pool["user_api"] == "blas"]


def test_a_paced_run_holds_blas_to_one_thread_and_gives_it_back():
    before = _blas_threads()
    assert before  # numpy's and scipy's OpenBLAS
    pacer = RealTimePacer(1e-3, 10, fifo=False)
    pacer.start()
    try:
        during = _blas_threads()
    finally:
        pacer.stop()
    assert during == [1] * len(before)
    assert _blas_threads() == before
    assert "BLAS held to 1 thread" in pacer.report()["notes"]


@pytest.mark.slow
def test_the_lateness_plot_is_drawn_for_a_paced_run(tmp_path):
    main(
        [
            "run",
            str(ROOT / "scenarios" / "paper_regulation.yaml"),
            "--out",
            str(tmp_path / "p"),
            "--quiet",
            "--set",
            "time.stop=0.3",
            "--set",
            "realtime.enabled=true",
        ]
    )
    assert (tmp_path / "p" / "lateness.png").exists()


def test_a_paced_run_streams_its_rows_every_50_ms():
    from orchestrator.scenario.files import load_scenario

    paper = ROOT / "scenarios" / "paper_regulation.yaml"
    assert load_scenario(paper)[0].flush_rows == 500
    assert load_scenario(paper, ["realtime.enabled=true"])[0].flush_rows == 50  # 50 ms at h = 1 ms
    assert load_scenario(paper, ["realtime.enabled=true", "record.decimation=5"])[0].flush_rows == 10
    assert load_scenario(paper, ["realtime.enabled=true", "record.flush_rows=7"])[0].flush_rows == 7
    assert load_scenario(HIL)[0].flush_rows == 50


@pytest.mark.slow
def test_a_killed_paced_run_loses_at_most_its_last_50_ms(tmp_path):
    out = tmp_path / "k"
    args = ["run", str(ROOT / "scenarios" / "paper_regulation.yaml"), "--out", str(out), "--no-plots", "--quiet"]
    args += ["--set", "time.stop=5.0", "--set", "realtime.enabled=true"]
    proc = subprocess.Popen([sys.executable, "-m", "orchestrator", *args], stderr=subprocess.PIPE, text=True)
    csv_file = out / "results.csv"
    deadline = time.monotonic() + 60
    seen: list[int] = []  # data rows on disk, polled every 10 ms while the run goes
    while not seen or seen[-1] <= 300:
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        rows = len(csv_file.read_text().splitlines()) - 1 if csv_file.exists() else 0
        if rows > 0:
            seen.append(rows)
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)  # no handler, no cleanup: only what was streamed survives
    proc.wait(timeout=30)
    # the rows arrive 50 at a time (they came 500 at a time before: half a second at 1 kHz); a poll
    # may catch the sink in the middle of a write, so only counts seen twice in a row are compared
    stable = [a for a, b in itertools.pairwise(seen) if a == b]
    assert seen[0] < 500 and stable and all(n % 50 == 0 for n in stable), seen
    _, data = read_csv(csv_file)
    assert data.shape[0] % 50 == 0 and data.shape[0] >= seen[-1]
