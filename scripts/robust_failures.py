"""What makes a plant of the box defeat the robust design: one sampled plant run again with one cause removed at a time.

    python scripts/robust_failures.py [--out DIR] [--seed 31] [--sample 23]

Takes sample SAMPLE of seed SEED of scenarios/robust_design_study.yaml (the draw the sweep makes,
recomputed here), runs the robust design on it as the study did, then: at h = 0.1 ms, without
the disturbance, with the plant's own states fed to the controller instead of the observer's
estimates (no observer, no disturbance), and from there with mode 2 decoupled, with omega1 put
back to its nominal value and with smaller set-points. For each run it writes whether the tip
settles, the settling time, the overshoot, the largest |s3| and the tip's dominant frequency over
the last 5 s, and the saturated fraction of the torque; with the plant's rho (the zero test), the
zeros of the design's flat output and the plant written in the design model's canonical
coordinates (the chain gain of zbar2' and the coefficient of zbar3 in zbar4' that the
controller's cancellation of fbar leaves). Writes DIR/failures.json and prints a table.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from controllers.design_model import design_model, one_mode_matrices  # noqa: E402
from fmus.beam import ModalData  # noqa: E402
from fmus.uncertainty import flat_output_zeros, rho  # noqa: E402
from orchestrator.cli import main as slfm  # noqa: E402
from orchestrator.results.recorder import read_csv  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402
from orchestrator.studies.sweep import draws, overrides  # noqa: E402

SCENARIO = ROOT / "scenarios" / "robust_design_study.yaml"
PLANT = "slaves.plant.parameters."
TRUE_STATES = [
    "plant.theta_t -> observer.y1",
    "plant.theta_c -> observer.y2",
    "plant.tau_cmd -> observer.u",
    "plant.theta -> controller.theta",
    "plant.dtheta -> controller.dtheta",
    "plant.p1 -> controller.p1",
    "plant.dp1 -> controller.dp1",
    "theta_d -> controller.theta_d",
    "controller.tau -> plant.tau",
    "disturbance -> plant.tau_d",
]
QUIET = ["signals.disturbance.amplitude=0.0"]
STATES = [*QUIET, f"connections={json.dumps(TRUE_STATES)}"]


def _setpoint(value: float) -> list[str]:
    return [f"{k}={value!r}" for k in ("signals.theta_d.value", "metrics.step.tip.target", "metrics.step.joint.target")]


def cases(nominal_omega1: float) -> dict[str, list[str]]:
    """The runs, by name: the --set overrides each adds to the sample's."""
    return {
        "as_drawn": [],
        "h_0.1ms": ["time.step=0.0001"],
        "no_disturbance": QUIET,
        "true_states": STATES,
        "true_states_h_0.1ms": [*STATES, "time.step=0.0001"],
        "true_states_mode2_decoupled": [*STATES, f"{PLANT}dphi2_0=0.001", f"{PLANT}phi2_l=0.001"],
        "true_states_omega1_nominal": [*STATES, f"{PLANT}omega1={nominal_omega1!r}"],
        **{f"true_states_step_{v:g}": [*STATES, *_setpoint(v)] for v in (0.01, 0.1, 0.3)},
    }


def _run(sets: list[str], folder: Path) -> dict[str, Any]:
    """One run of the robust variant; its tip metrics and what results.csv shows of the last 5 s."""
    args = ["run", str(SCENARIO), "--variant", "robust", "--out", str(folder), "--no-plots", "--quiet"]
    for s in sets:
        args += ["--set", s]
    code = slfm(args)
    if code not in (0, 1):  # 1: the run failed (a NaN), which is a result here
        raise SystemExit(f"slfm {' '.join(args)} exited {code}")
    metrics = json.loads((folder / "metrics.json").read_text())["variants"]["robust"]
    names, table = read_csv(folder / "results.csv")
    col = {n: table[:, i] for i, n in enumerate(names)}
    t = col["time"]
    last = t >= t[-1] - 5.0
    tip = col["plant.theta_t"][last] - np.mean(col["plant.theta_t"][last])
    freqs = np.fft.rfftfreq(tip.size, float(t[1] - t[0]))
    return {
        "status": metrics["run"]["status"],
        "settled": metrics["tip"]["settling_time"] is not None,
        "settling_time": metrics["tip"]["settling_time"],
        "overshoot_pct": metrics["tip"]["overshoot_pct"],
        "s3_max_last_5s": float(np.nanmax(np.abs(col["controller.s3"][last]))),
        "tip_frequency_hz": float(freqs[int(np.argmax(np.abs(np.fft.rfft(tip))))]),
        "tip_peak_to_peak_last_5s": float(np.ptp(col["plant.theta_t"][last])),
        "saturated_fraction": metrics["control"]["saturated_fraction"],
    }


def canonical_view(scenario: Any, values: dict[str, float]) -> dict[str, Any]:
    """The sampled first mode against the robust design: rho, the flat output's zeros, and the
    plant's one-mode model in the design's scaled canonical coordinates."""
    model = scenario.model
    first = model.modes[0]
    plant = replace(
        model,
        J_t=values[f"{PLANT}J_t"],
        modes=(
            ModalData(values[f"{PLANT}omega1"], values[f"{PLANT}dphi1_0"], values[f"{PLANT}phi1_l"]),
            *model.modes[1:],
        ),
        zeta=(values[f"{PLANT}zeta1"],) * model.n_modes,
        design=None,
    )
    design = model.design_model
    dm = design_model(design)
    A, B, _ = one_mode_matrices(plant)
    Az = dm.T @ A @ np.linalg.inv(dm.T)
    b = dm.T @ B  # the effect of v = u / T00 on zbar
    zeros = flat_output_zeros(plant, design)
    return {
        "rho": rho(plant, design),
        "flat_output_zeros": [[float(z.real), float(z.imag)] for z in zeros],
        "chain_gain_zbar2": float(Az[1, 2]),
        "input_gain_zbar4": float(b[3]),
        "residual_zbar3_in_zbar4": float(Az[3, 2] + b[3] * dm.f[2]),
        "factors": {  # the modal values against the nominal plant's (the damping is drawn, not scaled)
            k[len(PLANT) :]: values[k] / _nominal(scenario, k)
            for k in values
            if k.startswith(PLANT) and not k[len(PLANT) :].startswith("zeta")
        },
        "nominal_omega1": first.omega,
    }


def _nominal(scenario: Any, key: str) -> float:
    return float(scenario.slaves["plant"].values[key[len(PLANT) :]])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/robust_failures", help="output folder")
    parser.add_argument("--seed", type=int, default=31, help="the sweep seed the plant was drawn with")
    parser.add_argument("--sample", type=int, default=23, help="the sample's index within its seed")
    args = parser.parse_args(argv)
    (scenario,) = load_scenario(SCENARIO, [], variant="robust")
    spec = dict(scenario.tree["sweep"], seeds=[args.seed], samples=args.sample + 1)
    _, values = draws(spec, scenario)[args.sample]
    sample = overrides(values, spec)
    view = canonical_view(scenario, {**values, f"{PLANT}zeta2": values[f"{PLANT}zeta1"]})
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, extra in cases(view["nominal_omega1"]).items():
            runs[name] = _run([*sample, *extra], Path(tmp) / name)
            r = runs[name]
            shown = f"{r['settling_time']:.3f} s" if r["settled"] else "not settled"
            print(
                f"{name:32} {shown:>12}  overshoot {r['overshoot_pct']:9.4g} %  |s3| {r['s3_max_last_5s']:9.3g}  "
                f"tip {r['tip_frequency_hz']:.2f} Hz",
                flush=True,
            )
    result = {"seed": args.seed, "sample": args.sample, "values": values, **view, "runs": runs}
    (out / "failures.json").write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    factors = ", ".join(f"{k} {100 * (v - 1):+.1f} %" for k, v in view["factors"].items())
    print(f"rho {view['rho']:.4f}; {factors}; written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
