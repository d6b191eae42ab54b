"""The discretization study's loop in continuous time, and its figure with it.

    python scripts/discretization_reference.py [--out DIR] [--rtol 1e-8] [--layers N] [--sweep SWEEP_DIR]

Integrates the paper's loop of discretization_sweep.yaml (two-mode plant, observer, the 1 Hz
matched disturbance) with Radau (controllers/reference.py: observer_loop), samples it at 0.1 ms
(the sweep's smallest step) and measures what the sweep measures (the chattering of the sliding
variable, the torque and the tip from 5 s, cut-off 20 Hz; orchestrator/results/chattering.py):
the limit the fixed-step values approach as h goes to 0.

- ``sat`` and ``tanh`` (variant proposed) have a smooth right side: their own loop.
- ``sign`` and ``implicit`` (variants proposed and smc_canonical) have none; as h goes to 0 both
  tend to the ideal sliding motion (Filippov's), which is the limit of the loop with sgn replaced
  by sat(s / w) as the boundary layer w goes to 0. Integrated for w = the scenario's width (0.05)
  and N - 1 further widths, each a tenth of the one before (``--layers N``, default 8: down to
  5e-9; narrower, the sliding variable comes down to what Radau's absolute tolerance of 1e-9 on
  the states resolves, and stops scaling with w): the sliding variable's amplitude goes to 0 with
  w, the torque's variation converges to the equivalent control's; the values at the smallest w
  are that limit.

Writes DIR/reference.json once all are measured (``switching``: sat and tanh; ``boundary_layer``:
per controller and width; ``limit``: per controller, the smallest width's values); after each
loop it keeps what it has in DIR/reference.partial.json, so that a second call with the same DIR
and rtol computes only what is missing.

``--sweep SWEEP_DIR`` (a finished ``slfm sweep scenarios/discretization_sweep.yaml --out SWEEP_DIR``)
then redraws SWEEP_DIR/scaling.png with the continuous-time values of the proposed controller's sat
and tanh and the SMC's sat (its widest layer) dashed across each panel in their series' colour, and
the sliding limit of the torque variation and the tip dotted in the colours
of the sign and implicit series.
Exit codes: 0 done, 2 a wrong argument or a sweep folder without its table, 1 Radau failed.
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
SLIDING = {"proposed": "nested", "smc_canonical": "linear"}
"""The variants whose sign and implicit rows get the boundary-layer limit, and their law."""
LIMIT_OF = ("sign", "implicit")
SAMPLE = 1e-4
SIGNALS = ("surface", "torque", "tip")
PARTIAL = "reference.partial.json"
MAX_LAYERS = 9


def measure(variant: str, switching: str, rtol: float, boundary_layer: float | None = None) -> dict[str, Any]:
    """The chattering metrics of one continuous-time loop, per signal (and its Radau steps)."""
    (scenario,) = load_scenario(SCENARIO, [f"slaves.controller.parameters.switching={switching}"], variant=variant)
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
        law=SLIDING.get(variant, "nested"),
        boundary_layer=boundary_layer,
    )
    t = np.arange(0.0, stop + 0.5 * SAMPLE, SAMPLE)
    series = {"surface": loop.surface(t), "torque": loop.torque(t), "tip": loop.tip_error(t)}
    out: dict[str, Any] = {}
    for name in SIGNALS:
        conf = scenario.metrics["chattering"][name]
        m = chattering_metrics(t, series[name], float(conf["start"]), float(conf["highpass"]))
        out[name] = {k: float(v) for k, v in m.items() if isinstance(v, (int, float))}
    out["radau"] = {"steps": float(len(loop.sol.t) - 1)}
    return out


def scenario_width(variant: str) -> float:
    """The controller's boundary layer in the scenario (where the sequence of widths starts)."""
    from controllers.nntsm import NestedTerminalSMC
    from controllers.smc import LinearSMC

    (scenario,) = load_scenario(SCENARIO, [], variant=variant)
    cls = NestedTerminalSMC if SLIDING[variant] == "nested" else LinearSMC
    return float(cls.with_defaults(scenario.slaves["controller"].values)["width"])


def widths(variant: str, layers: int) -> list[float]:
    """The scenario's width and ``layers - 1`` more, each a tenth of the one before."""
    w0 = scenario_width(variant)
    return [float(f"{w0 * 10.0**-k:.6g}") for k in range(layers)]


def summary(result: dict[str, Any]) -> None:
    """The limit of each sliding controller: its smallest width's values, and how they converge."""
    result["limit"] = {}
    for variant, runs in result["boundary_layer"].items():
        ws = sorted(runs, key=float, reverse=True)
        last = runs[ws[-1]]
        tv = [runs[w]["torque"]["tv_rate"] for w in ws]
        result["limit"][variant] = {
            "width": float(ws[-1]),
            **{f"{sig}.{k}": last[sig][k] for sig in SIGNALS for k in ("amplitude", "tv_rate", "ptp")},
            # how far the last tenfold narrowing moved the torque's variation, relative
            "torque.tv_rate_change": abs(tv[-1] - tv[-2]) / abs(tv[-1]) if len(tv) > 1 else math.nan,
            # s amplitude / w at the smallest width (beside the wider ones: constant when it scales with w)
            "surface.amplitude_per_width": last["surface"]["amplitude"] / float(ws[-1]),
        }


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
    # the SMC's widest layer is the scenario's own width: its sat loop
    smc = result["boundary_layer"].get("smc_canonical", {}).get(f"{scenario_width('smc_canonical'):g}")
    if smc is not None:
        reference["smc_canonical, sat"] = {
            f"chattering.{sig}.{key}": v for sig in SIGNALS for key, v in smc[sig].items()
        }
    limits = {}
    for variant, limit in result.get("limit", {}).items():
        # the sliding variable's limit is 0 (its amplitude scales with w): only what converges is drawn
        values = {f"chattering.{k}": limit[k] for k in ("torque.tv_rate", "tip.ptp")}
        limits.update({f"{variant}, {switching}": values for switching in LIMIT_OF})
    return scaling_figure(
        sweep_dir,
        rows,
        conf,
        reference,
        "continuous time (Radau): proposed, sat and tanh; SMC, sat",
        limits,
        "sliding limit (Radau, sat(s/w), w -> 0), sign and implicit",
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/discretization_reference", help="output folder (and cache)")
    parser.add_argument("--rtol", type=float, default=1e-8, help="Radau's relative tolerance")
    parser.add_argument("--layers", type=int, default=8, help=f"boundary layers per controller (1 to {MAX_LAYERS})")
    parser.add_argument("--sweep", help="a discretization_sweep output folder whose figure to redraw")
    args = parser.parse_args(argv)
    if not 1 <= args.layers <= MAX_LAYERS:
        print(f"discretization_reference: --layers: expected 1 to {MAX_LAYERS}, found {args.layers}", file=sys.stderr)
        return 2
    if args.sweep and not (Path(args.sweep) / "sweep.csv").exists():
        print(
            f"discretization_reference: --sweep: {args.sweep} holds no sweep.csv (run the sweep first)", file=sys.stderr
        )
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        known = out / PARTIAL if (out / PARTIAL).exists() else out / "reference.json"
        result = json.loads(known.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        result = {}
    if result.get("rtol") != args.rtol:
        result = {"rtol": args.rtol, "sample": SAMPLE}
    result.setdefault("switching", {})
    result.setdefault("boundary_layer", {})

    def keep() -> None:
        files.write_atomic(out / PARTIAL, json.dumps(result, indent=1) + "\n")

    for switching in SWITCHINGS:
        if switching not in result["switching"]:
            result["switching"][switching] = measure("proposed", switching, args.rtol)
            keep()
        m = result["switching"][switching]
        print(
            f"proposed, {switching}: s3 amplitude {m['surface']['amplitude']:.3g}, torque variation "
            f"{m['torque']['tv_rate']:.3g} N m/s, tip peak-to-peak {m['tip']['ptp']:.3g} rad "
            f"({m['radau']['steps']:.0f} Radau steps)",
            flush=True,
        )
    for variant in SLIDING:
        runs = result["boundary_layer"].setdefault(variant, {})
        for w in widths(variant, args.layers):
            key = f"{w:g}"
            if key not in runs:
                try:
                    runs[key] = measure(variant, "sign", args.rtol, boundary_layer=w)
                except RuntimeError as exc:
                    print(f"discretization_reference: {variant}, boundary layer {key}: {exc}", file=sys.stderr)
                    return 1
                keep()
            m = runs[key]
            print(
                f"{variant}, sat(s/{key}): s amplitude {m['surface']['amplitude']:.3g} "
                f"({m['surface']['amplitude'] / w:.3g} w), torque variation {m['torque']['tv_rate']:.4g} N m/s, "
                f"tip peak-to-peak {m['tip']['ptp']:.3g} rad ({m['radau']['steps']:.0f} Radau steps)",
                flush=True,
            )
        for extra in [k for k in runs if k not in {f"{w:g}" for w in widths(variant, args.layers)}]:
            del runs[extra]  # another --layers: the limit is the smallest width asked for
    summary(result)
    files.write_atomic(out / "reference.json", json.dumps(result, indent=1) + "\n")  # only once complete
    (out / PARTIAL).unlink(missing_ok=True)
    print(f"written to {out}")
    if args.sweep:
        for path in redraw(Path(args.sweep), result):
            print(f"redrawn: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
