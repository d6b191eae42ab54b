"""Throughput of a 200-run sweep with 1 and with 2 local workers, measured in one run.

Usage: python scripts/sweep_scaling.py [--stop SECONDS]   (simulated time per run, default 2.0)
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from orchestrator.studies.sweep import run_sweep

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "robustness_montecarlo.yaml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop", type=float, default=2.0, help="simulated seconds per run (default 2.0)")
    args = parser.parse_args()
    sets = [f"time.stop={args.stop}"]
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        for workers in (1, 2):
            s = run_sweep(SCENARIO, Path(tmp) / f"w{workers}", sets, workers=workers, progress=False, plots=False)
            rates[workers] = s["runs_per_s"]
            print(f"workers={workers}: {s['done_now']} runs in {s['wall_time_s']:.2f} s = {s['runs_per_s']:.2f} runs/s")
    print(f"speed-up 2 workers / 1 worker = {rates[2] / rates[1]:.2f}")


if __name__ == "__main__":
    main()
