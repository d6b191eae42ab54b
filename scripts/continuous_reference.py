"""The fixed-time study's loops in continuous time (controllers/reference.py), and the figure with them.

    python scripts/continuous_reference.py [--out DIR] [--series NAME,...] [--max-error X] [--errors X,...]
                                           [--rtol R] [--check] [--sweep SWEEP_DIR]

Integrates, with Radau, the settings of fixed_time_sweep.yaml that use the nested controller:
``design_states`` (the design model, in the surfaces' coordinates) from 1e-2 to 1e5 rad in half
decades (the sweep's grid) and on to 1e20 rad; ``plant_states`` (the two-mode plant fed its true
states: the surfaces plus the driven second mode) and ``plant_observer`` (plant, observer and
controller, relative to the set-point) over the sweep's grid. Prints the time to the 1 mrad tip
band, the cost of each decade and the design model's asymptote (the time from 1e20 rad), and
writes DIR/reference.json (``points``, ``increments`` and ``asymptote``: design_states; ``series``
and ``series_increments``: every setting) and DIR/reference.csv; after each point it keeps what it
has in DIR/reference.partial.json, so that a second call with the same DIR and tolerances computes
only what is missing (``--max-error X`` stops each setting's grid at X rad; ``--errors X,Y``
integrates those initial errors instead of the grid; where Radau cannot go on, the point keeps
the time it reached, ``failed_at``, and a NaN band time). ``--check``
integrates every point again at a tenth of the tolerance, keeps it under ``check`` and prints the
largest difference of the band times (``check.NAME.max_difference``).

``--sweep SWEEP_DIR`` (a finished ``slfm sweep scenarios/fixed_time_sweep.yaml --out SWEEP_DIR``)
then redraws SWEEP_DIR/fixed_time.png and fixed_time.csv with the continuous-time curves dashed
beside the fixed-step ones, in the colour of each setting's h = 0.1 ms series, and the asymptote.
Exit codes: 0 done, 2 a wrong argument or a sweep folder without its table.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from controllers.reference import IntegrationError, band_time, observer_band_time  # noqa: E402
from orchestrator import files  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402

SCENARIO = ROOT / "scenarios" / "fixed_time_sweep.yaml"
GRID = [10.0 ** (k / 2) for k in range(-4, 11)]
ERRORS = {
    "design_states": [*GRID, 1e6, 1e8, 1e10, 1e12, 1e16, 1e20],
    "plant_states": GRID,
    "plant_observer": GRID,
}
RTOL = {"design_states": 1e-10, "plant_states": 1e-10, "plant_observer": 1e-9}
PARTIAL = "reference.partial.json"
FINE_STEP = "0.0001"
"""The fixed-step series whose colour a reference takes (the sweep's smaller step)."""


def point(series: str, x: float, rtol: float) -> dict[str, float]:
    """One band time of one setting in continuous time."""
    (scenario,) = load_scenario(SCENARIO, [], variant=series)
    controller = scenario.slaves["controller"].values
    if series == "design_states":
        return band_time(controller, x, rtol=rtol)
    if series == "plant_states":
        return band_time(controller, x, rtol=rtol, plant=scenario.model)
    try:
        return observer_band_time(controller, scenario.slaves["observer"].values, scenario.model, x, rtol=rtol)
    except IntegrationError as exc:  # kept as a point: where the integration ends is the result
        print(f"continuous_reference: {exc}", file=sys.stderr)
        return {"abs_band_time": math.nan, "steps": math.nan, "final_tip_error": math.nan, "failed_at": exc.reached}


def increments(times: dict[float, float]) -> dict[str, float]:
    """The cost of each decade: t(x) - t(x / 10) where both are points."""
    out = {}
    for x in times:
        below = next((y for y in times if math.isclose(y, x / 10, rel_tol=1e-9)), None)
        if below is not None:
            out[f"{x:.6g}"] = times[x] - times[below]
    return out


def write(out: Path, result: dict[str, Any], done: bool) -> None:
    """reference.json when every chosen point is computed; before that reference.partial.json, so
    that a folder holding reference.json is a finished one."""
    files.write_atomic(out / ("reference.json" if done else PARTIAL), json.dumps(result, indent=1) + "\n")
    if done:
        (out / PARTIAL).unlink(missing_ok=True)
    rows = ["series,initial_error,abs_band_time,steps"]
    for name, pts in result["series"].items():
        rows += [f"{name},{k},{v['abs_band_time']:.9g},{v['steps']:.0f}" for k, v in pts.items()]
    files.write_atomic(out / "reference.csv", "\n".join(rows) + "\n")


def redraw(sweep_dir: Path, result: dict[str, Any]) -> list[Path]:
    """fixed_time.png and fixed_time.csv of a finished sweep, with the reference curves."""
    from orchestrator.studies.sweep import read_table
    from orchestrator.studies.sweep_plots import ReferenceCurve, fixed_time_figure

    meta = json.loads((sweep_dir / "sweep.json").read_text(encoding="utf-8"))
    conf = meta["sweep"]["plots"]["fixed_time"]
    rows = read_table(sweep_dir / "sweep.csv")
    curves = []
    for name, pts in result["series"].items():
        good = [(float(k), v["abs_band_time"]) for k, v in pts.items() if float(k) <= max(GRID) * 1.0001]
        asymptote = result["asymptote"] if name == "design_states" and "asymptote" in result else None
        like = f"{name}, {conf['group'][0].split('.')[-1]} = {FINE_STEP}" if conf.get("group") else name
        curves.append(ReferenceCurve(f"{name}, continuous time (Radau)", tuple(good), like, asymptote))
    return fixed_time_figure(sweep_dir, rows, conf, conf["y"].split(".")[0], curves)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/continuous_reference", help="output folder (and cache)")
    parser.add_argument("--series", default=",".join(ERRORS), help=f"comma-separated, of {', '.join(ERRORS)}")
    parser.add_argument("--max-error", type=float, default=math.inf, help="only initial errors up to this (rad)")
    parser.add_argument("--errors", help="comma-separated initial errors (rad) to integrate instead of the grid")
    parser.add_argument(
        "--rtol", type=float, help="Radau's relative tolerance (default: 1e-10; 1e-9 with the observer)"
    )
    parser.add_argument(
        "--check", action="store_true", help="integrate every point again at a tenth of the tolerance, and compare"
    )
    parser.add_argument("--sweep", help="a fixed_time_sweep output folder whose figure to redraw with the curves")
    args = parser.parse_args(argv)
    chosen = [s.strip() for s in args.series.split(",") if s.strip()]
    unknown = [s for s in chosen if s not in ERRORS]
    if unknown or not chosen:
        print(
            f"continuous_reference: --series: expected some of {', '.join(ERRORS)}, found {args.series}",
            file=sys.stderr,
        )
        return 2
    errors = None
    if args.errors is not None:
        try:
            errors = [float(x) for x in args.errors.split(",")]
        except ValueError:
            errors = []
        if not errors or not all(0.0 < x < math.inf for x in errors) or len(errors) > 100:
            print(
                f"continuous_reference: --errors: expected 1 to 100 values > 0 (rad), found {args.errors}",
                file=sys.stderr,
            )
            return 2
    if args.sweep and not (Path(args.sweep) / "sweep.csv").exists():
        print(f"continuous_reference: --sweep: {args.sweep} holds no sweep.csv (run the sweep first)", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        known = out / PARTIAL if (out / PARTIAL).exists() else out / "reference.json"
        result = json.loads(known.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        result = {}
    result.setdefault("series", {})
    result.setdefault("rtol", {})
    print(f"{'setting':>16} {'initial error (rad)':>20} {'band time (s)':>14} {'Radau steps':>12}")
    for name in chosen:
        rtol = args.rtol or RTOL[name]
        if result["rtol"].get(name) != rtol:  # another tolerance: nothing of it is re-used
            result["series"][name], result["rtol"][name] = {}, rtol
        pts = result["series"][name]
        for x in [x for x in (errors or ERRORS[name]) if x <= args.max_error * (1 + 1e-9)]:
            key = f"{x:.6g}"
            if key not in pts:
                pts[key] = point(name, x, rtol)
                write(out, result, done=False)
            r = pts[key]
            print(f"{name:>16} {x:>20.6g} {r['abs_band_time']:>14.6f} {r['steps']:>12.0f}", flush=True)
            if "failed_at" in r:
                print(f"{'':>16} {'':>20} Radau stopped at t = {r['failed_at']:.6g} s", flush=True)
            if args.check:
                check = result.setdefault("check", {})
                if check.get(name, {}).get("rtol") != rtol / 10:
                    check[name] = {"rtol": rtol / 10, "points": {}}
                if key not in check[name]["points"]:
                    check[name]["points"][key] = point(name, x, rtol / 10)
                    write(out, result, done=False)
                c = check[name]["points"][key]
                print(f"{'(rtol / 10)':>16} {x:>20.6g} {c['abs_band_time']:>14.6f} {c['steps']:>12.0f}", flush=True)
        if args.check:
            checked = result["check"][name]
            pairs = [(v["abs_band_time"], pts[k]["abs_band_time"]) for k, v in checked["points"].items() if k in pts]
            # a NaN on one side only is a disagreement; on both, the same verdict (outside at the end)
            diffs = [0.0 if math.isnan(a) and math.isnan(b) else abs(a - b) for a, b in pairs]
            checked["max_difference"] = math.nan if any(math.isnan(d) for d in diffs) else max(diffs)
            print(f"{name}: at rtol {rtol / 10:g} the band times differ by at most {checked['max_difference']:.2g} s")
        times = {float(k): v["abs_band_time"] for k, v in pts.items()}
        result.setdefault("series_increments", {})[name] = increments(times)
        print(f"{name}: decade increments (s): " + ", ".join(f"{k}: {v:.3f}" for k, v in increments(times).items()))
    design = result["series"].get("design_states", {})
    if "1e+20" in design:
        result["points"], result["asymptote"] = design, design["1e+20"]["abs_band_time"]
        result["increments"] = result["series_increments"]["design_states"]
        print(f"asymptote of design_states (from 1e20 rad): {result['asymptote']:.4f} s")
    write(out, result, done=True)
    print(f"written to {out}")
    if args.sweep:
        for path in redraw(Path(args.sweep), result):
            print(f"redrawn: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
