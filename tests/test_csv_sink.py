"""The CSV sinks (C program and its Python twin) and the recorder that feeds them."""

from __future__ import annotations

import ctypes
import math
import os
import signal
import struct
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from orchestrator.results import csv_sink_build, recorder
from orchestrator.results.csv_sink import TEXT_FLAG, format_rows, frame_header
from orchestrator.results.csv_sink_build import _floor_log10, _power, native_sink
from orchestrator.results.recorder import Recorder, read_csv
from orchestrator.results.sink_ring import SinkRing


@pytest.fixture(scope="module")
def sink() -> Path:
    program = native_sink()
    assert program is not None, "the C sink did not build (is gcc installed?)"
    return program


def rows_frame(data: bytes) -> bytes:
    return frame_header(len(data), text=False) + data


def run_sink(program: Path, tmp_path: Path, data: bytes, columns: int, pieces: int = 1, framed: bool = False) -> bytes:
    """The CSV the sink writes from ``data``: rows of doubles sent as one frame, or frames as they are."""
    out = tmp_path / "out.csv"
    out.write_bytes(b"")
    data = data if framed else rows_frame(data)
    proc = subprocess.Popen([str(program), str(out), str(columns)], stdin=subprocess.PIPE)
    step = max(1, len(data) // pieces + 3)  # odd sizes: rows and values split across reads
    for i in range(0, len(data), step):
        proc.stdin.write(data[i : i + step])
        proc.stdin.flush()
    proc.stdin.close()
    assert proc.wait(timeout=60) == 0
    return out.read_bytes()


def python_sink(tmp_path: Path) -> Path:
    """The Python sink as one program path (run_sink starts a program with FILE COLUMNS)."""
    program = tmp_path / "python-sink"
    program.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m orchestrator.results.csv_sink "$@"\n')
    program.chmod(0o755)
    return program


def edge_values() -> list[float]:
    powers2 = [2.0**e for e in range(-1074, 1024)]
    powers10 = [10.0**e for e in range(-323, 309)]
    values = powers2 + powers10 + [float(i) for i in range(-300, 300)] + [i * 0.001 for i in range(3000)]
    values += [math.nextafter(v, math.inf) for v in powers2[:-1]] + [math.nextafter(v, 0.0) for v in powers10]
    values += [0.0, -0.0, math.inf, -math.inf, math.nan, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308]
    return values + [-v for v in values]


def test_c_sink_writes_exactly_what_repr_writes(sink, tmp_path):
    rng = np.random.default_rng(20261214)
    n = 300_000
    bits = rng.integers(0, 2**63, n, dtype=np.uint64) | (rng.integers(0, 2, n, dtype=np.uint64) << np.uint64(63))
    random_doubles = bits.view(np.float64)
    random_doubles = random_doubles[np.isfinite(random_doubles)]
    smooth = np.sin(np.arange(30_000) * 1e-3) * np.exp(-np.arange(30_000) * 1e-4)  # simulation-like
    values = np.concatenate([random_doubles, smooth, edge_values()])
    values = values[: len(values) // 7 * 7]
    data = values.astype("<f8").tobytes()
    got = run_sink(sink, tmp_path, data, 7, pieces=37)
    assert got == format_rows(data, 7)
    assert got.count(b"\n") == len(values) // 7
    # the same code as the recorder's library, on the same values
    lib = csv_sink_build.formatter()
    assert lib is not None
    out = ctypes.create_string_buffer(lib.slfm_text_bytes(len(values)))
    length = lib.slfm_format_rows(data, len(values), 7, out)
    assert out.raw[:length] == got


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (5e-324, "5e-324"),
        (1e16, "1e+16"),
        (1e-5, "1e-05"),
        (1e-4, "0.0001"),
        (0.1 + 0.2, "0.30000000000000004"),
        (123456789012345680.0, "1.2345678901234568e+17"),
        (1e22, "1e+22"),
        (2.0**-1022, "2.2250738585072014e-308"),
        (-0.0, "-0.0"),
        (1.0, "1.0"),
        (math.inf, "inf"),
        (-math.nan, "nan"),
    ],
)
def test_c_sink_text_of_known_values(sink, tmp_path, value, text):
    assert run_sink(sink, tmp_path, struct.pack("<d", value), 1) == f"{text}\n".encode()


@pytest.mark.parametrize("python", [False, True], ids=["c", "python"])
def test_a_frame_cut_short_keeps_its_whole_rows_and_lines(sink, tmp_path, python):
    program = python_sink(tmp_path) if python else sink
    # a simulation killed while sending: three rows of 2 announced, two and a half arrived
    data = frame_header(48, text=False) + struct.pack("<4d", 1.5, 2.5, 3.5, 4.5) + struct.pack("<d", 9.0)
    assert run_sink(program, tmp_path, data, 2, framed=True) == b"1.5,2.5\n3.5,4.5\n"
    text = b"1.0,2.0\n3.0,4.0\n5.0,6"
    data = frame_header(len(text) + 3, text=True) + text
    assert run_sink(program, tmp_path, data, 2, pieces=4, framed=True) == b"1.0,2.0\n3.0,4.0\n"


@pytest.mark.parametrize("python", [False, True], ids=["c", "python"])
def test_rows_and_text_frames_interleave_in_order(sink, tmp_path, python):
    program = python_sink(tmp_path) if python else sink
    rng = np.random.default_rng(7)
    values = rng.normal(size=(300, 3)) * 10.0 ** rng.integers(-12, 12, size=(300, 3))
    stream = b""
    for i, (lo, hi) in enumerate([(0, 40), (40, 41), (41, 200), (200, 300)]):
        chunk = values[lo:hi].astype("<f8").tobytes()
        if i % 2:
            text = format_rows(chunk, 3)
            stream += frame_header(len(text), text=True) + text
        else:
            stream += rows_frame(chunk)
    got = run_sink(program, tmp_path, stream, 3, pieces=11, framed=True)
    assert got == format_rows(values.astype("<f8").tobytes(), 3)


@pytest.mark.parametrize("python", [False, True], ids=["c", "python"])
def test_a_header_that_is_no_frame_is_refused(sink, tmp_path, python):
    command = [sys.executable, "-m", "orchestrator.results.csv_sink"] if python else [str(sink)]
    out = tmp_path / "x.csv"
    out.write_bytes(b"")
    wrong = [(frame_header(17, text=False), "17 bytes of rows"), (frame_header(0, text=True), "0 bytes of text")]
    for header, why in wrong:
        proc = subprocess.run([*command, str(out), "2"], input=header + bytes(17), capture_output=True)
        assert proc.returncode == 2
        assert f"a frame header of {why}: not a frame of 2 columns" in proc.stderr.decode()
    assert out.read_bytes() == b""


def test_a_row_wider_than_one_read(sink, tmp_path):
    columns = 200_000  # 1.6 MB per row, more than the sink reads at once
    data = np.arange(2 * columns, dtype="<f8").tobytes()
    assert run_sink(sink, tmp_path, data, columns, pieces=5) == format_rows(data, columns)


@pytest.mark.parametrize("python", [False, True], ids=["c", "python"])
def test_bad_arguments_and_files_are_refused(sink, tmp_path, python):
    command = [sys.executable, "-m", "orchestrator.results.csv_sink"] if python else [str(sink)]
    missing = tmp_path / "no" / "such" / "dir.csv"
    proc = subprocess.run([*command, str(missing), "3"], input=b"", capture_output=True)
    assert proc.returncode == 1
    assert f"cannot open {missing}" in proc.stderr.decode()
    if not python:
        proc = subprocess.run([str(sink), str(tmp_path / "x.csv"), "three"], input=b"", capture_output=True)
        assert proc.returncode == 2
        assert "usage:" in proc.stderr.decode() and "COLUMNS a positive integer" in proc.stderr.decode()


def test_power_tables_are_exact():
    for num, den in [(1, 1), (9, 1), (10, 1), (1, 10), (1, 11), (3, 4), (2**1023, 1), (1, 2**1074), (3, 4 * 2**1074)]:
        k = _floor_log10(num, den)
        assert Fraction(10) ** k <= Fraction(num, den) < Fraction(10) ** (k + 1)
    for k in (-324, -30, -1, 0, 1, 17, 23, 292):
        g, beta = _power(k)
        assert Fraction(2) ** beta <= Fraction(10) ** -k < Fraction(2) ** (beta + 1)
        exact = Fraction(10) ** -k * Fraction(2) ** (125 - beta)
        assert exact <= g < exact + 1  # rounded up, and exact where 10^-k * 2^(125 - beta) is an integer
        assert (g == exact) == (exact.denominator == 1)


@pytest.mark.parametrize("native", [True, False], ids=["c-sink", "python-sink"])
def test_recorder_streams_every_row_it_keeps(tmp_path, monkeypatch, native):
    if not native:
        monkeypatch.setattr(csv_sink_build, "native_sink", lambda: None)
    names = ["a.x", "b.y", "c.z"]
    path = tmp_path / "rows.csv"
    # Slots out of order (no single slice), fewer ticks announced than come (the buffer grows),
    # every second tick recorded, chunks of 7 rows.
    rec = Recorder(path, names, [2, 0, 3], n_steps=10, decimation=2, flush_rows=7)
    rng = np.random.default_rng(3)
    kept = []
    for k in range(101):
        values = list(rng.normal(size=4) * 10.0 ** rng.integers(-20, 20, size=4))
        rec(k, k * 1e-3, values)
        if k % 2 == 0:
            kept.append([k * 1e-3, values[2], values[0], values[3]])
    rec.close()
    expected = np.array(kept)
    assert rec.rows == 51
    np.testing.assert_array_equal(rec.table, expected)
    header, data = read_csv(path)
    assert header == ["time", *names]
    np.testing.assert_array_equal(data, expected)  # exact: every value reads back to the same double
    assert path.read_bytes().split(b"\n", 1)[1] == format_rows(expected.astype("<f8").tobytes(), 4)


def sink_is_busy(rec: Recorder) -> bool:
    """Whether the sink has rows to format that the recorder's next chunk could find waiting."""
    if rec._ring is not None:
        return rec._ring.rows_unfinished()[0] > 0
    return rec._sink_is_behind()


@pytest.mark.parametrize("native", [True, False], ids=["c-sink", "python-sink"])
def test_the_recorder_formats_what_a_stopped_sink_leaves_waiting(tmp_path, monkeypatch, native):
    if not native:
        monkeypatch.setattr(csv_sink_build, "native_sink", lambda: None)
    assert csv_sink_build.formatter() is not None, "the C formatter did not build (is gcc installed?)"
    path = tmp_path / "rows.csv"
    rec = Recorder(path, ["a.x", "b.y"], [0, 1], n_steps=600, flush_rows=50)
    assert rec._proc is not None
    assert (rec._ring is not None) == native  # the C sink reads payloads from shared memory, the Python one does not
    formatted_here = []
    format_here = rec._format
    monkeypatch.setattr(rec, "_format", lambda rows, *at: formatted_here.append(len(rows)) or format_here(rows, *at))
    rng = np.random.default_rng(11)
    values = rng.normal(size=(600, 2)) * 10.0 ** rng.integers(-15, 15, size=(600, 2))
    os.kill(rec._proc.pid, signal.SIGSTOP)  # the sink reads nothing: chunks wait
    try:
        for k in range(300):
            rec(k, k * 1e-3, list(values[k]))
    finally:
        os.kill(rec._proc.pid, signal.SIGCONT)
    # Of six chunks of 50 rows (3 doubles each): with the ring, those after two unfinished ones; through
    # the pipe, those that find a whole chunk waiting in it (all but the first).
    here = 4 if native else 5
    assert formatted_here == [50 * 3 * 8] * here

    def drained() -> None:  # a SCHED_IDLE sink runs only when a core is free
        deadline = time.monotonic() + 120
        while sink_is_busy(rec) and time.monotonic() < deadline:
            time.sleep(0.01)

    for k in range(300, 600):  # a sink that keeps up gets rows
        if k % 50 == 0:
            drained()
        rec(k, k * 1e-3, list(values[k]))
    rec.close()
    assert len(formatted_here) == here
    expected = np.column_stack([np.arange(600) * 1e-3, values])
    assert path.read_bytes().split(b"\n", 1)[1] == format_rows(expected.astype("<f8").tobytes(), 3)


def test_the_sink_bench_checks_its_text_and_its_arguments():
    script = [sys.executable, "scripts/csv_sink_bench.py"]
    root = Path(__file__).resolve().parents[1]
    done = subprocess.run([*script, "--rows", "1200", "--repeats", "1"], cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "1200 rows of 30 values" in done.stdout and "to file" in done.stdout and "to /dev/null" in done.stdout
    done = subprocess.run([*script, "--rows", "0"], cwd=root, capture_output=True, text=True)
    assert done.returncode == 1 and "--rows must be 1..10000000" in done.stderr


def start_ring_sink(sink: Path, out: Path, columns: int, ring: SinkRing) -> subprocess.Popen:
    out.write_bytes(b"")
    command = [str(sink), str(out), str(columns), str(ring.size), str(ring.fd), str(ring.ack_write)]
    proc = subprocess.Popen(
        command, stdin=subprocess.PIPE, stderr=subprocess.PIPE, pass_fds=(ring.fd, ring.ack_write), bufsize=0
    )
    ring.started()
    return proc


def test_the_c_sink_reads_payloads_from_a_shared_ring(sink, tmp_path):
    ring = SinkRing(2048)
    out = tmp_path / "ring.csv"
    proc = start_ring_sink(sink, out, 3, ring)
    rng = np.random.default_rng(5)
    expected, wrapped = b"", 0
    for i in range(40):
        rows = (rng.normal(size=(i % 7 + 1, 3)) * 10.0 ** rng.integers(-9, 9, size=(i % 7 + 1, 3))).astype("<f8")
        payload = rows.tobytes()
        expected += format_rows(payload, 3)
        if i % 5 == 4:  # through the pipe, between frames in the ring
            proc.stdin.write(frame_header(len(payload), text=False) + payload)
            ring.piped(len(payload), rows=True)
            continue
        text = i % 3 == 0  # text of odd lengths: the next payload starts at the next multiple of 8
        if text:
            payload = format_rows(payload, 3)
        offset, flags = ring.place(len(payload))
        ring.map[offset : offset + len(payload)] = payload
        wrapped += bool(flags & SinkRing.WRAP_FLAG)
        header = ring.put(flags, len(payload), rows=not text) | (TEXT_FLAG if text else 0)
        proc.stdin.write(header.to_bytes(8, "little"))
        proc.stdin.flush()
    ring.wait_all()  # every frame acknowledged: the CSV is complete before the sink exits
    assert out.read_bytes() == expected
    assert wrapped >= 2 and ring.rows_unfinished() == (0, 0)
    proc.stdin.close()
    assert proc.wait(timeout=60) == 0
    ring.close()


def test_a_ring_frame_past_the_ring_or_without_one_is_refused(sink, tmp_path):
    ring = SinkRing(4096)
    proc = start_ring_sink(sink, tmp_path / "x.csv", 2, ring)
    header = (4096 + 16) | SinkRing.RING_FLAG
    _, err = proc.communicate(header.to_bytes(8, "little"), timeout=60)
    assert proc.returncode == 2
    assert "a frame of 4112 bytes at 0: past the ring's end (4096 bytes)" in err.decode()
    ring.close()
    header = (16 | SinkRing.RING_FLAG).to_bytes(8, "little")
    proc = subprocess.run([str(sink), str(tmp_path / "x.csv"), "2"], input=header, capture_output=True)
    assert proc.returncode == 2
    assert "a frame header of 16 bytes of rows in a ring: not a frame of 2 columns" in proc.stderr.decode()
    proc = subprocess.run([str(sink), "x.csv", "2", "4100", "3", "4"], input=b"", capture_output=True)
    assert proc.returncode == 2 and "RING_BYTES a multiple of 8" in proc.stderr.decode()
    ring = SinkRing(4096)  # said to be twice as large as it is
    command = [str(sink), str(tmp_path / "x.csv"), "2", "8192", str(ring.fd), str(ring.ack_write)]
    proc = subprocess.run(command, input=b"", capture_output=True, pass_fds=(ring.fd, ring.ack_write))
    assert proc.returncode == 2 and f"descriptor {ring.fd} is no ring of 8192 bytes" in proc.stderr.decode()
    ring.close()


@pytest.mark.parametrize("native", [True, False], ids=["c-sink", "python-sink"])
def test_the_recorder_formats_the_rest_when_its_sink_is_killed(tmp_path, monkeypatch, native):
    if not native:
        monkeypatch.setattr(csv_sink_build, "native_sink", lambda: None)
    path = tmp_path / "rows.csv"
    rec = Recorder(path, ["a.x", "b.y"], [0, 1], n_steps=400, flush_rows=20)
    assert rec._proc is not None
    values = np.random.default_rng(2).normal(size=(400, 2))
    for k in range(400):
        if k == 150:
            os.kill(rec._proc.pid, signal.SIGKILL)
        rec(k, k * 1e-3, list(values[k]))
    rec.close()
    assert rec._proc is None and rec._ring is None
    expected = np.column_stack([np.arange(400) * 1e-3, values])
    assert path.read_bytes().split(b"\n", 1)[1] == format_rows(expected.astype("<f8").tobytes(), 3)


def test_a_recorder_does_not_wait_for_its_sink_to_exit(tmp_path):
    for earlier, _ in recorder._exiting:  # other tests' sinks
        earlier.wait(timeout=60)
    recorder._reap()
    path = tmp_path / "rows.csv"
    rec = Recorder(path, ["a.x"], [0], n_steps=1000, flush_rows=100)
    proc = rec._proc
    assert proc is not None and rec._ring is not None
    for k in range(1000):
        rec(k, k * 1e-3, [k * 0.5])
    rec.flush()
    rec._ring.wait_all()  # every frame written
    os.kill(proc.pid, signal.SIGSTOP)  # a sink that cannot exit now
    try:
        rec.close()  # returns all the same: the CSV is complete
        assert proc.poll() is None and rec._proc is None and [p for p, _ in recorder._exiting] == [proc]
        _, data = read_csv(path)
        np.testing.assert_array_equal(data, np.column_stack([np.arange(1000) * 1e-3, np.arange(1000) * 0.5]))
    finally:
        os.kill(proc.pid, signal.SIGCONT)
    assert proc.wait(timeout=60) == 0
    ring = recorder._exiting[0][1]
    recorder._reap()
    assert recorder._exiting == [] and ring.fd == -1 and ring.map.closed


def test_the_stream_bench_runs_its_three_cases_and_checks_its_arguments():
    script = [sys.executable, "scripts/csv_stream_bench.py"]
    root = Path(__file__).resolve().parents[1]
    done = subprocess.run([*script, "--steps", "600", "--repeats", "1"], cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0] == "600 steps of the compiled paper loop on the native engine, 1 runs per case:"
    assert [line.split("  ")[1].strip() for line in lines[1:]] == ["shared memory", "pipe", "rows in memory"]
    assert "1.000x the shared memory's" in lines[1]
    done = subprocess.run([*script, "--repeats", "0"], cwd=root, capture_output=True, text=True)
    assert done.returncode == 1 and "--steps must be 1..10000000 and --repeats 1..1000" in done.stderr


def test_chunks_too_big_for_the_ring_go_through_the_pipe_in_order(tmp_path, monkeypatch):
    monkeypatch.setattr(recorder, "_RING_MAX", 16384)  # a quarter of it: 4096 bytes, less than a chunk of 150 rows
    path = tmp_path / "rows.csv"
    rec = Recorder(path, ["a.x", "b.y", "c.z"], [0, 1, 2], n_steps=1000, flush_rows=150)
    assert rec._ring is not None and rec._ring.size == 16384
    values = np.random.default_rng(4).normal(size=(1000, 3))
    for k in range(1000):
        rec(k, k * 1e-3, list(values[k]))
        if k == 499:
            rec.flush()  # a chunk of 50 rows (1600 bytes) fits in the ring, between those that do not
    frames, in_ring = rec._ring._frames, rec._ring._made
    rec.close()
    assert frames == 7  # six chunks of 150 rows (or of those before the flush), and the one of 50
    assert in_ring == 50 * 4 * 8  # only that one in the ring
    expected = np.column_stack([np.arange(1000) * 1e-3, values])
    assert path.read_bytes().split(b"\n", 1)[1] == format_rows(expected.astype("<f8").tobytes(), 4)


KILLED_SIMULATION = """
import os, signal, sys
from orchestrator.results.recorder import Recorder
rec = Recorder(sys.argv[1], ["a.x", "b.y"], [0, 1], n_steps=600, flush_rows=50, ring=sys.argv[2] == "ring")
os.kill(rec._proc.pid, signal.SIGSTOP)  # behind: every chunk waits for it, in the ring or in the pipe
for k in range(300):
    rec(k, k * 1e-3, [k * 0.5, -k * 1.0])
open(sys.argv[3], "w").write(str(rec._proc.pid))  # not to stdout: the sink holds that open
os.kill(os.getpid(), signal.SIGKILL)  # the simulation dies (an FMU's segfault, the OOM killer)
"""


@pytest.mark.parametrize("ring", ["ring", "pipe"])
def test_what_a_killed_simulation_sent_reaches_the_disk(tmp_path, ring):
    path = tmp_path / "rows.csv"
    root = Path(__file__).resolve().parents[1]
    pid_file = tmp_path / "sink.pid"
    command = [sys.executable, "-c", KILLED_SIMULATION, str(path), ring, str(pid_file)]
    child = subprocess.run(command, cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
    assert child.returncode == -signal.SIGKILL
    sink_pid = int(pid_file.read_text())
    os.kill(sink_pid, signal.SIGCONT)
    deadline = time.monotonic() + 60
    while Path(f"/proc/{sink_pid}").exists() and time.monotonic() < deadline:  # reaped by init once done
        time.sleep(0.01)
    k = np.arange(300)
    expected = np.column_stack([k * 1e-3, k * 0.5, -k * 1.0])
    assert path.read_bytes().split(b"\n", 1)[1] == format_rows(expected.astype("<f8").tobytes(), 3)


@pytest.mark.parametrize("sent", [False, True], ids=["before-the-header", "after-the-header"])
def test_an_interrupt_in_the_middle_of_a_frame_loses_no_row(tmp_path, monkeypatch, sent):
    path = tmp_path / "rows.csv"
    rec = Recorder(path, ["a.x"], [0], n_steps=1000, flush_rows=100)
    assert rec._ring is not None
    write_header, calls = rec._write_header, []

    def interrupted(header: int) -> None:  # the interrupt guard's second signal, in the middle of a frame
        calls.append(header)
        if len(calls) == 3 and sent:
            write_header(header)  # the sink writes this frame: it must not be written twice
        if len(calls) == 3:
            raise KeyboardInterrupt
        write_header(header)

    monkeypatch.setattr(rec, "_write_header", interrupted)
    with pytest.raises(KeyboardInterrupt):
        for k in range(1000):
            rec(k, k * 1e-3, [k * 0.25])
    assert rec.rows == 300 and rec._ring._frames == 3  # counted, and sent or not
    rec.close()  # waits for no acknowledgement that may not come, and sends nothing more
    k = np.arange(300)
    assert path.read_bytes().split(b"\n", 1)[1] == format_rows(np.column_stack([k * 1e-3, k * 0.25]).tobytes(), 2)
