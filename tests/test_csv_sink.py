"""The CSV sinks (C program and its Python twin) and the recorder that feeds them."""

from __future__ import annotations

import math
import struct
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from orchestrator.results import csv_sink_build
from orchestrator.results.csv_sink import format_rows
from orchestrator.results.csv_sink_build import _floor_log10, _power, native_sink
from orchestrator.results.recorder import Recorder, read_csv


@pytest.fixture(scope="module")
def sink() -> Path:
    program = native_sink()
    assert program is not None, "the C sink did not build (is gcc installed?)"
    return program


def run_sink(program: Path, tmp_path: Path, data: bytes, columns: int, pieces: int = 1) -> bytes:
    out = tmp_path / "out.csv"
    out.write_bytes(b"")
    proc = subprocess.Popen([str(program), str(out), str(columns)], stdin=subprocess.PIPE)
    step = max(1, len(data) // pieces + 3)  # odd sizes: rows and values split across reads
    for i in range(0, len(data), step):
        proc.stdin.write(data[i : i + step])
        proc.stdin.flush()
    proc.stdin.close()
    assert proc.wait(timeout=60) == 0
    return out.read_bytes()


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


def test_a_partial_last_row_is_not_written(sink, tmp_path):
    data = struct.pack("<4d", 1.5, 2.5, 3.5, 4.5) + struct.pack("<d", 9.0)  # two rows of 2, then half a row
    assert run_sink(sink, tmp_path, data, 2) == b"1.5,2.5\n3.5,4.5\n"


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
