"""What streaming the CSV costs the native engine: the compiled paper loop with its rows handed to
the C sink in shared memory (the default), through the pipe, and kept in memory only.

Runs ``paper_regulation_compiled`` on the native engine ``--steps`` steps at a time, the three
cases taking turns in each of ``--repeats`` repetitions (a slow spell of the machine then slows
all three), each run ending when its CSV is complete. Prints per case the median time per step,
the median of the per-repetition quotients against the shared-memory case, and the median time
the recorder's ``close`` took (the end of the run: the sink's last frames).

Usage: ``python scripts/csv_stream_bench.py [--steps N] [--repeats R]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as slfm does: idle OpenBLAS threads spin on the sink's core

from orchestrator.results.recorder import Recorder  # noqa: E402
from orchestrator.run.native_engine import build_native_master  # noqa: E402
from orchestrator.scenario.assemble import make_slave, start_values  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402

CASES = {"shared memory": {"ring": True}, "pipe": {"ring": False}, "rows in memory": None}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=10_000, help="steps per run (default 10000)")
    parser.add_argument("--repeats", type=int, default=20, help="runs per case (default 20)")
    args = parser.parse_args()
    if not 1 <= args.steps <= 10_000_000 or not 1 <= args.repeats <= 1000:
        raise SystemExit("--steps must be 1..10000000 and --repeats 1..1000")
    scn = load_scenario(ROOT / "scenarios" / "paper_regulation_compiled.yaml")[0]
    slaves = {name: make_slave(cfg) for name, cfg in scn.slaves.items()}
    per_step: dict[str, list[float]] = {case: [] for case in CASES}
    closing: dict[str, list[float]] = {case: [] for case in CASES}
    with tempfile.TemporaryDirectory(prefix="slfm-stream-bench-") as tmp:
        for _ in range(args.repeats):
            for case, options in CASES.items():
                master = build_native_master(scn, slaves)
                master.engine = "native"
                master.initialize(start_values(scn))
                path = Path(tmp) / "results.csv" if options is not None else None
                rec = Recorder(path, scn.record, [master.index[n] for n in scn.record], args.steps, **(options or {}))
                master.after_tick.append(rec)
                start = time.perf_counter()
                master.run(args.steps)
                ran = time.perf_counter()
                rec.close()
                end = time.perf_counter()
                per_step[case].append((end - start) / args.steps * 1e6)
                closing[case].append((end - ran) * 1e3)
    for slave in slaves.values():
        slave.close()
    first = per_step["shared memory"]
    print(f"{args.steps} steps of the compiled paper loop on the native engine, {args.repeats} runs per case:")
    for case, times in per_step.items():
        paired = statistics.median(x / y for x, y in zip(times, first))
        print(
            f"  {case:15s} {statistics.median(times):.3f} us/step   {paired:.3f}x the shared memory's"
            f"   close {statistics.median(closing[case]):.3f} ms"
        )


if __name__ == "__main__":
    main()
