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

from orchestrator.results import csv_sink_build
from orchestrator.results.csv_sink import format_rows, frame_header
from orchestrator.results.csv_sink_build import _floor_log10, _power, native_sink
from orchestrator.results.recorder import Recorder, read_csv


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


@pytest.mark.parametrize("native", [True, False], ids=["c-sink", "python-sink"])
def test_the_recorder_formats_what_a_stopped_sink_leaves_waiting(tmp_path, monkeypatch, native):
    if not native:
        monkeypatch.setattr(csv_sink_build, "native_sink", lambda: None)
    assert csv_sink_build.formatter() is not None, "the C formatter did not build (is gcc installed?)"
    path = tmp_path / "rows.csv"
    rec = Recorder(path, ["a.x", "b.y"], [0, 1], n_steps=600, flush_rows=50)
    assert rec._proc is not None
    formatted_here = []
    format_here = rec._format_here
    monkeypatch.setattr(rec, "_format_here", lambda rows: formatted_here.append(len(rows)) or format_here(rows))
    rng = np.random.default_rng(11)
    values = rng.normal(size=(600, 2)) * 10.0 ** rng.integers(-15, 15, size=(600, 2))
    os.kill(rec._proc.pid, signal.SIGSTOP)  # the sink reads nothing: every chunk after the first waits
    try:
        for k in range(300):
            rec(k, k * 1e-3, list(values[k]))
    finally:
        os.kill(rec._proc.pid, signal.SIGCONT)
    assert len(formatted_here) == 5  # chunks 2 to 6 of 50 rows (3 doubles each) found the first waiting
    assert formatted_here == [50 * 3 * 8] * 5

    def drained() -> None:  # a SCHED_IDLE sink runs only when a core is free
        deadline = time.monotonic() + 120
        while rec._sink_is_behind() and time.monotonic() < deadline:
            time.sleep(0.01)

    for k in range(300, 600):  # a sink that keeps up gets rows
        if k % 50 == 0:
            drained()
        rec(k, k * 1e-3, list(values[k]))
    rec.close()
    assert len(formatted_here) == 5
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
