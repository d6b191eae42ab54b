"""The discretization study's loop in continuous time, and its figure with it.

    python scripts/discretization_reference.py [--out DIR] [--rtol 1e-8] [--sweep SWEEP_DIR]

Integrates the paper's loop of discretization_sweep.yaml (variant proposed: two-mode plant,
observer, the 1 Hz matched disturbance) with Radau (controllers/reference.py: observer_loop) for
the switchings with a smooth right side, ``sat`` and ``tanh``, samples it at 0.1 ms (the sweep's
smallest step) and measures what the sweep measures (the chattering of s3, the torque and the
tip from 5 s, cut-off 20 Hz; orchestrator/results/chattering.py): the limit the fixed-step
values approach as h goes to 0. ``sign`` and ``implicit`` have no such curve (the sign's
continuous-time loop slides, and its sliding variable's amplitude goes to 0 with h). Writes
DIR/reference.json once both are measured (a second call with the same DIR and rtol computes
nothing again).

``--sweep SWEEP_DIR`` (a finished ``slfm sweep scenarios/discretization_sweep.yaml --out SWEEP_DIR``)
then redraws SWEEP_DIR/scaling.png with each value dashed across its panel in its series' colour.
Exit codes: 0 done, 2 a sweep folder without its table.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from controllers.reference import observer_loop  # noqa: E402
from orchestrator import files  # noqa: E402
from orchestrator.results.chattering import chattering_metrics  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402

SCENARIO = ROOT / "scenarios" / "discretization_sweep.yaml"
SWITCHINGS = ("sat", "tanh")
SAMPLE = 1e-4
SIGNALS = ("surface", "torque", "tip")


def measure(switching: str, rtol: float) -> dict[str, dict[str, float]]:
    """The chattering metrics of the continuous-time loop with one switching, per signal."""
    (scenario,) = load_scenario(SCENARIO, [f"slaves.controller.parameters.switching={switching}"], variant="proposed")
    d = scenario.slaves["disturbance"].values
    amplitude, frequency, phase = d["amplitude"], d["frequency"], d.get("phase", 0.0)
    stop = scenario.stop
    loop = observer_loop(
        scenario.slaves["controller"].values,
        scenario.slaves["observer"].values,
        scenario.model,
        scenario.slaves["theta_d"].values["value"],
        stop,
        rtol=rtol,
        disturbance=lambda t: amplitude * math.sin(2.0 * math.pi * frequency * t + phase),
    )
    t = np.arange(0.0, stop + 0.5 * SAMPLE, SAMPLE)
    series = {"surface": loop.surface(t), "torque": loop.torque(t), "tip": loop.tip_error(t)}
    out: dict[str, dict[str, float]] = {}
    for name in SIGNALS:
        conf = scenario.metrics["chattering"][name]
        m = chattering_metrics(t, series[name], float(conf["start"]), float(conf["highpass"]))
        out[name] = {k: float(v) for k, v in m.items() if isinstance(v, (int, float))}
    out["radau"] = {"steps": float(len(loop.sol.t) - 1)}
    return out


def redraw(sweep_dir: Path, result: dict[str, Any]) -> list[Path]:
    """scaling.png (and scaling.csv) of a finished sweep, with the continuous-time values."""
    from orchestrator.studies.scaling import scaling_figure
    from orchestrator.studies.sweep import read_table

    meta = json.loads((sweep_dir / "sweep.json").read_text(encoding="utf-8"))
    conf = meta["sweep"]["plots"]["scaling"]
    rows = read_table(sweep_dir / "sweep.csv")
    reference = {}
    for switching, metrics in result["switching"].items():
        values = {f"chattering.{sig}.{key}": v for sig in SIGNALS for key, v in metrics[sig].items()}
        reference[f"proposed, {switching}"] = values
    return scaling_figure(sweep_dir, rows, conf, reference, "continuous time (Radau), sat and tanh")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/discretization_reference", help="output folder (and cache)")
    parser.add_argument("--rtol", type=float, default=1e-8, help="Radau's relative tolerance")
    parser.add_argument("--sweep", help="a discretization_sweep output folder whose figure to redraw")
    args = parser.parse_args(argv)
    if args.sweep and not (Path(args.sweep) / "sweep.csv").exists():
        print(
            f"discretization_reference: --sweep: {args.sweep} holds no sweep.csv (run the sweep first)", file=sys.stderr
        )
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        result = json.loads((out / "reference.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        result = {}
    if result.get("rtol") != args.rtol:
        result = {"rtol": args.rtol, "sample": SAMPLE, "switching": {}}
    for switching in SWITCHINGS:
        if switching not in result["switching"]:
            result["switching"][switching] = measure(switching, args.rtol)
        m = result["switching"][switching]
        print(
            f"proposed, {switching}: s3 amplitude {m['surface']['amplitude']:.3g}, torque variation "
            f"{m['torque']['tv_rate']:.3g} N m/s, tip peak-to-peak {m['tip']['ptp']:.3g} rad "
            f"({m['radau']['steps']:.0f} Radau steps)",
            flush=True,
        )
    files.write_atomic(out / "reference.json", json.dumps(result, indent=1) + "\n")  # only once complete
    print(f"written to {out}")
    if args.sweep:
        for path in redraw(Path(args.sweep), result):
            print(f"redrawn: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
