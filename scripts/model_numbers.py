"""The numbers docs/ quotes from the model and the designs rather than from a run, computed.

    python scripts/model_numbers.py [--out DIR]

- ``beam``: the Euler-Bernoulli solver's modes of Table 1's beam (the physical preset), each
  mode's omega, dphi0 (phi'(0)) and phil (phi(l)), and J_t;
- ``physical_box``: over the corners of robust_physical_study.yaml's box (EI, rho and J_h by their
  percent, m_p over its range), the smallest and largest ratio to the nominal beam of J_t, omega1
  and J_t dphi1(0) (the zero test's rho);
- ``plant``: the paper run's plant (paper_comparison.yaml, variant proposed): each mode's
  open-loop decay rate zeta omega (1/s) and frequency omega / 2 pi (Hz);
- ``design``: its design model: the flat output's coefficient c (zbar1 = theta + c p1) and T[0,0];
- ``observer``: its default linear gain L (a steady-state Kalman gain): the 2-norm of L, the
  injection direction's factor 1/||L|| (K_i = k_i L/||L||), the poles of A - L C, the eigenvalues
  of Theorem 2's matrix C^T C (A - L C) + (A - L C)^T C^T C and those of sym(C K1), all in the
  scaled canonical coordinates the observer works in.

Writes DIR/model.json (default: runs/model_numbers) and prints it.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from controllers.design_model import design_model  # noqa: E402
from controllers.observer import linear_gain  # noqa: E402
from fmus.beam import PAPER_BEAM, solve_modes  # noqa: E402
from fmus.presets import preset  # noqa: E402
from fmus.uncertainty import rho  # noqa: E402
from orchestrator import files  # noqa: E402
from orchestrator.scenario.files import load_scenario  # noqa: E402

PAPER = ROOT / "scenarios" / "paper_comparison.yaml"
PHYSICAL = ROOT / "scenarios" / "robust_physical_study.yaml"
BEAM_KEYS = ("EI", "rho", "J_h", "m_p")


def beam_modes() -> dict[str, Any]:
    """The physical preset's modes as the beam solver gives them."""
    plant = preset("physical", 2)
    modes = [{"omega": m.omega, "dphi0": m.dphi0, "phil": m.phil} for m in plant.modes]
    return {"J_t": plant.J_t, "modes": modes}


def _range(spec: dict[str, Any], nominal: float) -> tuple[float, float]:
    if "percent" in spec:
        return nominal * (1 - spec["percent"] / 100.0), nominal * (1 + spec["percent"] / 100.0)
    low, high = spec["uniform"]
    return float(low), float(high)


def physical_box() -> dict[str, Any]:
    """Ratios to the nominal physical plant over the corners of the physical study's beam box."""
    (scenario, *_) = load_scenario(PHYSICAL, [])
    parameters = scenario.tree["sweep"]["parameters"]
    nominal = preset("physical", 2)
    ranges = [_range(parameters[f"model.plant_beam.{k}"], getattr(PAPER_BEAM, k)) for k in BEAM_KEYS]
    ratios: dict[str, list[float]] = {"J_t": [], "omega1": [], "rho": []}
    for corner in itertools.product(*ranges):
        beam = replace(PAPER_BEAM, **dict(zip(BEAM_KEYS, corner, strict=True)))
        plant = replace(nominal, J_t=beam.J_t, modes=tuple(solve_modes(beam, 2)))
        ratios["J_t"].append(plant.J_t / nominal.J_t)
        ratios["omega1"].append(plant.modes[0].omega / nominal.modes[0].omega)
        ratios["rho"].append(rho(plant, nominal))
    box = {k: {"min": min(v), "max": max(v)} for k, v in ratios.items()}
    return {"corners": len(ratios["rho"]), **box}


def _sorted(values: np.ndarray) -> list[Any]:
    """Eigenvalues in ascending order of real part: real ones as floats, complex ones as [re, im]."""
    out = sorted(np.asarray(values, dtype=complex), key=lambda z: (z.real, z.imag))
    return [float(z.real) if abs(z.imag) < 1e-12 * max(1.0, abs(z)) else [z.real, z.imag] for z in out]


def design_and_observer() -> tuple[dict[str, Any], dict[str, Any], dict[str, Any]]:
    """The paper run's plant, design model and observer gain, and what controllers.md derives from them."""
    (scenario,) = load_scenario(PAPER, [], variant="proposed")
    model = scenario.model
    plant = {
        "zeta_omega": [z * m.omega for z, m in zip(model.zeta, model.modes, strict=True)],
        "hz": [m.omega / (2.0 * np.pi) for m in model.modes],
    }
    dm = design_model(scenario.model)
    params = scenario.slaves["observer"].values
    L = linear_gain(dm, params)
    norm = float(np.linalg.norm(L, 2))
    C, A = dm.C_bar, dm.A_c
    closed = A - L @ C
    theorem2 = C.T @ C @ closed + closed.T @ C.T @ C
    K1 = params["k1"] * L / norm
    CK = C @ K1
    design = {"c": float(dm.T_bar[0, 2]), "scale": dm.scale}
    observer = {
        "L_norm": norm,
        "direction": 1.0 / norm,
        "poles": _sorted(np.linalg.eigvals(closed)),
        "theorem2_eigenvalues": _sorted(np.linalg.eigvalsh(0.5 * (theorem2 + theorem2.T))),
        "sym_CK_eigenvalues": _sorted(np.linalg.eigvalsh(0.5 * (CK + CK.T))),
    }
    return plant, design, observer


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=str(ROOT / "runs" / "model_numbers"), help="folder of model.json")
    args = parser.parse_args(argv)
    plant, design, observer = design_and_observer()
    numbers = {
        "beam": beam_modes(),
        "physical_box": physical_box(),
        "plant": plant,
        "design": design,
        "observer": observer,
    }
    text = json.dumps(numbers, indent=2)
    try:
        files.write_atomic(files.make_folder(Path(args.out)) / "model.json", text + "\n")
    except (OSError, ValueError) as exc:  # WriteError, or InputError: a file where the folder should be
        print(f"model_numbers: {exc}", file=sys.stderr)
        return 1
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
