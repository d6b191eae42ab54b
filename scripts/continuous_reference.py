"""The fixed-time study's design-model loop in continuous time (controllers/reference.py).

    python scripts/continuous_reference.py [--out DIR] [--rtol 1e-10]

Integrates the nested controller's loop on its design model (fixed_time_sweep.yaml, variant
design_states) with Radau from 1e-2 to 1e5 rad in half decades (the sweep's grid) and on to 1e20
rad, prints the time to the 1 mrad tip band, the cost of each decade and the asymptote (the time
from 1e20 rad), and writes DIR/reference.json and DIR/reference.csv.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from controllers.reference import band_time  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402

ERRORS = [10.0 ** (k / 2) for k in range(-4, 11)] + [1e6, 1e8, 1e10, 1e12, 1e16, 1e20]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/continuous_reference", help="output folder")
    parser.add_argument("--rtol", type=float, default=1e-10, help="Radau's relative tolerance")
    args = parser.parse_args(argv)
    (scenario,) = load_scenario(ROOT / "scenarios" / "fixed_time_sweep.yaml", [], variant="design_states")
    params = scenario.slaves["controller"].values
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    points = {}
    print(f"{'initial error (rad)':>20} {'band time (s)':>14} {'Radau steps':>12}")
    for x in ERRORS:
        r = band_time(params, x, rtol=args.rtol)
        points[f"{x:.6g}"] = r
        print(f"{x:>20.6g} {r['abs_band_time']:>14.6f} {r['steps']:>12.0f}", flush=True)
    times = {float(k): v["abs_band_time"] for k, v in points.items()}
    increments = {}
    for x in times:
        below = next((y for y in times if math.isclose(y, x / 10, rel_tol=1e-9)), None)
        if below is not None:
            increments[f"{x:.6g}"] = times[x] - times[below]
    result = {"rtol": args.rtol, "points": points, "increments": increments, "asymptote": times[1e20]}
    (out / "reference.json").write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    with (out / "reference.csv").open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["initial_error", "abs_band_time", "steps"])
        for k, v in points.items():
            w.writerow([k, f"{v['abs_band_time']:.9g}", int(v["steps"])])
    print("decade increments (s): " + ", ".join(f"{k}: {v:.3f}" for k, v in increments.items()))
    print(f"asymptote (from 1e20 rad): {result['asymptote']:.4f} s; written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
