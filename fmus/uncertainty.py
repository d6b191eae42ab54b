"""A box of plants around the nominal one, the zeros it gives the design's flat output, and a design
model that no plant of the box makes non-minimum phase.

The controllers regulate the flat output of their one-mode design model, y_f = theta + c p1 with
c = -1 / (J_t dphi1(0)) of the design (it has no zeros there). On a true plant with other numbers,

    y_f / tau = [(1 - rho) s^2 + 2 zeta1 omega1 s + omega1^2] / (J_t s^2 (s^2 + 2 zeta1 omega1 s + omega1^2)),
    rho = (J_t dphi1(0))_plant / (J_t dphi1(0))_design,

(the second mode does not enter y_f), so rho > 1 puts a zero in the right half-plane near
omega1 / sqrt(rho - 1): sliding on y_f then destabilises the loop. rho is largest at the corner of
the box with both J_t and dphi1(0) high; a design whose J_t dphi1(0) is that corner's keeps rho <= 1
for every plant in the box.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace
from typing import Any

import numpy as np

from fmus.beam import ModalData, PlantParameters


def rho(plant: PlantParameters, design: PlantParameters) -> float:
    """(J_t dphi1(0)) of the plant over that of the design: the flat output is minimum phase iff rho <= 1."""
    return plant.J_t * plant.modes[0].dphi0 / (design.J_t * design.modes[0].dphi0)


def flat_output_zeros(plant: PlantParameters, design: PlantParameters) -> np.ndarray:
    """Zeros of tau -> y_f (the design's flat output) on ``plant`` (complex, any order)."""
    r, mode, zeta = rho(plant, design), plant.modes[0], plant.zeta[0]
    return np.roots([1.0 - r, 2.0 * zeta * mode.omega, mode.omega**2]).astype(complex)


def perturbed(plant: PlantParameters, factors: dict[str, float]) -> PlantParameters:
    """``plant`` with the named modal data multiplied by their factors."""
    first = plant.modes[0]
    mode = ModalData(
        omega=first.omega * factors.get("omega1", 1.0),
        dphi0=first.dphi0 * factors.get("dphi1_0", 1.0),
        phil=first.phil * factors.get("phi1_l", 1.0),
    )
    zeta = (plant.zeta[0] * factors.get("zeta1", 1.0), *plant.zeta[1:])
    return replace(plant, J_t=plant.J_t * factors.get("J_t", 1.0), modes=(mode, *plant.modes[1:]), zeta=zeta)


def corners(plant: PlantParameters, box: dict[str, float]) -> list[PlantParameters]:
    """Every corner of the box (2^k plants for k varied keys)."""
    keys = [k for k, v in box.items() if v]
    return [
        perturbed(plant, {k: 1.0 + sign * box[k] for k, sign in zip(keys, signs)})
        for signs in itertools.product((-1.0, 1.0), repeat=len(keys))
    ]


def worst_case(plant: PlantParameters, design: PlantParameters, box: dict[str, float]) -> dict[str, float]:
    """Over the box's corners: the largest rho, the slowest right-half-plane zero of y_f (rad/s; inf:
    none), and the fraction of corners with one."""
    rhos, slowest, bad = [], float("inf"), 0
    cases = corners(plant, box)
    for case in cases:
        rhos.append(rho(case, design))
        rhp = [z.real for z in flat_output_zeros(case, design) if z.real > 0.0]
        if rhp:
            bad += 1
            slowest = min(slowest, float(min(rhp)))  # a float: sweep.csv writes repr
    return {"rho_max": max(rhos), "rhp_zero_min": slowest, "rhp_corners": bad / len(cases)}


def robust_design(plant: PlantParameters, box: dict[str, float]) -> PlantParameters:
    """The nominal plant with dphi1(0) raised so that rho <= 1 on the whole box (the worst corner's J_t dphi1(0))."""
    factor = max(rho(case, plant) for case in corners(plant, box))
    first = plant.modes[0]
    mode = replace(first, dphi0=first.dphi0 * max(factor, 1.0))
    return replace(plant, modes=(mode, *plant.modes[1:]), design=None, uncertainty=())


def classify_row(row: dict[str, str], scenario: Any) -> str | None:
    """A sweep classifier (orchestrator.plugins): ``right-half-plane zero`` for a run whose sampled plant
    makes the design's flat output non-minimum phase (rho > 1), else None. The plant is the row's
    modal values (``slaves.PLANT.parameters.*``) or, when the row draws ``model.plant_beam.*``, the
    modes of that beam."""
    model = getattr(scenario, "model", None)
    name = next((n for n, cfg in getattr(scenario, "slaves", {}).items() if cfg.builtin == "SLFMPlant"), None)
    if not isinstance(model, PlantParameters) or name is None:
        return None

    def value(key: str, nominal: float) -> float:
        try:
            return float(row.get(key) or nominal)
        except ValueError:
            return nominal

    drawn = {k.rpartition(".")[2]: k for k in row if k.startswith("model.plant_beam.")}
    if drawn:
        from fmus.plugin import resolve_model

        section = dict(scenario.tree.get("model") or {})
        beam = {**(section.get("plant_beam") or {})}
        beam.update({part: value(key, beam.get(part, math.nan)) for part, key in drawn.items()})
        try:
            plant = resolve_model({**section, "plant_beam": beam, "design": "nominal"})
        except ValueError:  # a non-physical draw: its run is an invalid row already
            return None
    else:
        first = model.modes[0]
        plant = replace(
            model,
            J_t=value(f"slaves.{name}.parameters.J_t", model.J_t),
            modes=(replace(first, dphi0=value(f"slaves.{name}.parameters.dphi1_0", first.dphi0)), *model.modes[1:]),
        )
    return "right-half-plane zero" if rho(plant, model.design_model) > 1.0 else None
