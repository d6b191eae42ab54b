"""CPU cost of the CSV sink (orchestrator/results/csv_sink.c) per recorded row of the compiled paper loop.

Runs ``paper_regulation_compiled`` once with its rows kept in memory (30 values per row, 10 001
rows), repeats them to ``--rows`` rows as frames of 500 rows in a file, and times the C sink reading
that file: writing to /dev/null (formatting alone) and to a CSV file (formatting and writing),
the two taking turns over the repetitions. Prints the medians of user and system CPU time per row
(of the sink process, from ``os.wait4``) and checks the CSV it wrote against ``repr``.

Usage: ``python scripts/csv_sink_bench.py [--rows N] [--repeats R]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from orchestrator.results.csv_sink import format_rows, frame_header  # noqa: E402
from orchestrator.results.csv_sink_build import native_sink  # noqa: E402
from orchestrator.results.recorder import Recorder  # noqa: E402
from orchestrator.run.native_engine import build_native_master  # noqa: E402
from orchestrator.scenario.assemble import make_slave, start_values  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402


def rows_of_the_paper_loop() -> np.ndarray:
    """The recorded table (time first) of one compiled paper run, rows in memory only."""
    scn = load_scenario(ROOT / "scenarios" / "paper_regulation_compiled.yaml")[0]
    slaves = {name: make_slave(cfg) for name, cfg in scn.slaves.items()}
    master = build_native_master(scn, slaves)
    master.initialize(start_values(scn))
    steps = round((scn.stop - scn.t0) / scn.h)
    rec = Recorder(None, scn.record, [master.index[n] for n in scn.record], steps)
    master.after_tick.append(rec)
    master.run(steps)
    rec.close()
    master.close()
    return rec.table


def timed(program: Path, out: str, columns: int, frames: Path) -> tuple[float, float]:
    """User and system CPU seconds of one sink run."""
    with open(frames, "rb") as stdin:
        proc = subprocess.Popen([str(program), out, str(columns)], stdin=stdin)
        _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise SystemExit(f"the sink failed with exit code {proc.returncode}")
    return usage.ru_utime, usage.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=200_000, help="rows fed to the sink (default 200000)")
    parser.add_argument("--repeats", type=int, default=5, help="timings per target (default 5)")
    args = parser.parse_args()
    if not 1 <= args.rows <= 10_000_000 or not 1 <= args.repeats <= 100:
        raise SystemExit("--rows must be 1..10000000 and --repeats 1..100")
    program = native_sink()
    if program is None:
        raise SystemExit("the C sink could not be built here (a C compiler is needed)")
    table = rows_of_the_paper_loop()
    table = np.tile(table, (-(-args.rows // len(table)), 1))[: args.rows]
    columns = table.shape[1]
    with tempfile.TemporaryDirectory(prefix="slfm-sink-bench-") as tmp:
        frames = Path(tmp) / "frames.bin"
        with open(frames, "wb") as fh:
            for start in range(0, len(table), 500):
                chunk = table[start : start + 500].astype("<f8").tobytes()
                fh.write(frame_header(len(chunk), text=False) + chunk)
        csv = Path(tmp) / "out.csv"
        samples: dict[str, list[tuple[float, float]]] = {"/dev/null": [], "file": []}
        for _ in range(args.repeats):
            samples["/dev/null"].append(timed(program, os.devnull, columns, frames))
            csv.write_bytes(b"")
            samples["file"].append(timed(program, str(csv), columns, frames))
        if csv.read_bytes() != format_rows(table.astype("<f8").tobytes(), columns):
            raise SystemExit("the sink's CSV differs from repr's text")
        size = csv.stat().st_size
    per_row = size / args.rows
    print(f"{args.rows} rows of {columns} values ({per_row:.0f} bytes of text per row), median of {args.repeats}:")
    for target, times in samples.items():
        user = statistics.median(u for u, _ in times) / args.rows * 1e6
        system = statistics.median(s for _, s in times) / args.rows * 1e6
        print(f"  to {target:9s}  user {user:.3f} us/row   system {system:.3f} us/row")


if __name__ == "__main__":
    main()
