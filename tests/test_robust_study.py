"""The robustness studies' inputs: plants drawn physically map through the beam solver while the
controllers keep the nominal design, the box-width scenarios draw and design for their box, and
the zero test classifies a physically drawn plant."""

from __future__ import annotations

import importlib.util
import itertools
import math
from dataclasses import replace
from pathlib import Path

import pytest

from fmus.beam import PAPER_BEAM, Beam, solve_modes
from fmus.presets import preset
from fmus.uncertainty import classify_row, rho
from orchestrator.errors import ScenarioError
from orchestrator.scenario.files import load_scenario
from orchestrator.studies.sweep import draws

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
PHYSICAL = SCENARIOS / "robust_physical_study.yaml"
MODAL_KEYS = ("J_t", "omega1", "omega2", "dphi1_0", "phi1_l", "dphi2_0", "phi2_l")


def test_a_physically_drawn_plant_gets_the_modes_of_its_beam_and_the_controllers_keep_the_nominal_design():
    sets = ["model.plant_beam.EI=1.2", "model.plant_beam.rho=0.6", "model.plant_beam.m_p=0.02"]
    proposed, robust, narrow = load_scenario(PHYSICAL, sets)
    plant = proposed.slaves["plant"].values
    # J_t = J_h + rho l^3 / 3 + m_p l^2 = 0.002 + 0.2 + 0.02
    assert plant["J_t"] == pytest.approx(0.222, abs=1e-12)
    beam = Beam(EI=1.2, rho=0.6, l=1.0, J_h=0.002, m_p=0.02)
    first, second = solve_modes(beam, 2)
    assert (plant["omega1"], plant["dphi1_0"], plant["phi1_l"]) == (first.omega, first.dphi0, first.phil)
    assert (plant["omega2"], plant["dphi2_0"], plant["phi2_l"]) == (second.omega, second.dphi0, second.phil)
    assert plant["omega1"] == pytest.approx(19.6527, abs=1e-4)  # stiffer, but heavier and with a tip mass
    nominal = solve_modes(PAPER_BEAM, 2)[0]
    assert nominal.omega == pytest.approx(20.5325, abs=1e-4) and nominal.dphi0 == pytest.approx(7.8259, abs=1e-4)
    # EI alone scales the stiffness: every frequency by sqrt(EI), the unit-mass shapes unchanged
    stiff = load_scenario(PHYSICAL, ["model.plant_beam.EI=1.44"], variant="proposed")[0].slaves["plant"].values
    assert stiff["omega1"] == pytest.approx(1.2 * nominal.omega, rel=1e-9)
    assert stiff["dphi1_0"] == pytest.approx(nominal.dphi0, rel=1e-9) and stiff["J_t"] == PAPER_BEAM.J_t
    # the design: the nominal beam's first mode; robust: dphi1(0) x 1.44 (the +-20 % modal box), narrow: x 1.17
    for scenario, factor in ((proposed, 1.0), (robust, 1.44), (narrow, 1.17)):
        design = scenario.model.design_model
        assert design.J_t == pytest.approx(PAPER_BEAM.J_t, rel=1e-15)
        assert design.modes[0].omega == nominal.omega
        assert design.modes[0].dphi0 == pytest.approx(nominal.dphi0 * factor, rel=1e-12)
        assert scenario.slaves["plant"].values["J_t"] == pytest.approx(0.222, abs=1e-12)


def test_the_physical_box_spans_a_narrower_zero_test_than_the_modal_box():
    """Over the 16 corners of robust_physical_study.yaml's box, J_t dphi1(0) moves by x 0.894 to x 1.170
    (robust_narrow's 0.17); the +-20 % modal box moves it by x 0.64 to x 1.44."""
    nominal = preset("physical")
    ratios = []
    for ei, density, hub, tip in itertools.product((0.8, 1.2), (0.4, 0.6), (0.0016, 0.0024), (0.0, 0.025)):
        beam = replace(PAPER_BEAM, EI=ei, rho=density, J_h=hub, m_p=tip)
        plant = replace(nominal, J_t=beam.J_t, modes=tuple(solve_modes(beam, 2)))
        ratios.append(rho(plant, nominal))
    assert min(ratios) == pytest.approx(0.8944, abs=1e-4)
    assert max(ratios) == pytest.approx(1.1695, abs=1e-4)


def test_the_physical_sweep_draws_the_beam_inside_its_box():
    proposed = load_scenario(PHYSICAL, [])[0]
    points = [values for _, values in draws(proposed.tree["sweep"], proposed)]
    assert len(points) == 500
    for key, low, high in (("EI", 0.8, 1.2), ("rho", 0.4, 0.6), ("J_h", 0.0016, 0.0024), ("m_p", 0.0, 0.025)):
        drawn = [p[f"model.plant_beam.{key}"] for p in points]
        assert low <= min(drawn) < low + 0.02 * (high - low) and high - 0.02 * (high - low) < max(drawn) <= high


@pytest.mark.parametrize("width", [10, 15, 20, 25, 30])
def test_each_box_width_draws_and_designs_for_its_own_box(width):
    name = "robust_design_study.yaml" if width == 20 else f"robust_box_{width}.yaml"
    proposed, robust, _ = load_scenario(SCENARIOS / name, ["sweep.seeds=[61]"])
    w = width / 100.0
    nominal = proposed.slaves["plant"].values
    points = [values for _, values in draws(proposed.tree["sweep"], proposed)]
    for key in MODAL_KEYS:
        factors = [p[f"slaves.plant.parameters.{key}"] / nominal[key] for p in points]
        assert 1 - w <= min(factors) < 1 - 0.9 * w and 1 + 0.9 * w < max(factors) <= 1 + w, key
    assert dict(robust.model.uncertainty) == {"J_t": w, "omega1": w, "dphi1_0": w, "phi1_l": w}
    factor = robust.model.design_model.modes[0].dphi0 / robust.model.modes[0].dphi0
    assert factor == pytest.approx((1 + w) ** 2, rel=1e-12)  # 1.21, 1.3225, 1.44, 1.5625, 1.69
    assert proposed.model.design_model is proposed.model


def test_the_zero_test_classifies_a_physically_drawn_plant():
    proposed, robust, narrow = load_scenario(PHYSICAL, [])
    heavy = {"model.plant_beam.rho": "0.6", "model.plant_beam.m_p": "0.025", "model.plant_beam.EI": "1.0"}
    light = {"model.plant_beam.rho": "0.4", "model.plant_beam.m_p": "0.0", "model.plant_beam.EI": "1.0"}
    # heavy: J_t dphi1(0) x 1.16 of the nominal, inside robust_narrow's x 1.17; light: x 0.90
    assert classify_row(heavy, proposed) == "right-half-plane zero"
    assert classify_row(heavy, robust) is None and classify_row(heavy, narrow) is None
    assert classify_row(light, proposed) is None
    assert classify_row({**heavy, "model.plant_beam.EI": "-1"}, proposed) is None  # an invalid run's row


def test_a_plant_beam_needs_the_physical_preset():
    with pytest.raises(ScenarioError, match=r"model\.plant_beam: plant_beam is only used with preset: physical"):
        load_scenario(SCENARIOS / "robust_design_study.yaml", ["model.plant_beam.EI=1.1"])
    assert math.isclose(preset("physical").J_t, PAPER_BEAM.J_t)


def test_the_robust_design_failure_is_no_zero_but_a_mismatched_chain():
    """The plant scripts/robust_failures.py analyses (seed 31, sample 23 of robust_design_study.yaml):
    recomputed from the sweep's own draw, with its zero test and its canonical view."""
    spec = importlib.util.spec_from_file_location("robust_failures", ROOT / "scripts" / "robust_failures.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    (robust,) = load_scenario(SCENARIOS / "robust_design_study.yaml", [], variant="robust")
    _, values = draws(dict(robust.tree["sweep"], seeds=[31], samples=24), robust)[23]
    view = module.canonical_view(robust, values)
    factors = view["factors"]
    assert (factors["J_t"], factors["omega1"], factors["dphi1_0"]) == pytest.approx((0.828, 0.805, 1.166), abs=5e-4)
    assert view["rho"] == pytest.approx(0.6702, abs=1e-4)  # below 1: no right-half-plane zero
    assert all(re < 0 for re, _ in view["flat_output_zeros"])  # -2.00 +- 28.69j
    assert view["flat_output_zeros"][0] == pytest.approx([-2.0048, 28.6938], abs=1e-3)
    assert view["chain_gain_zbar2"] == pytest.approx(0.6474, abs=1e-4)  # the design: exactly 1
    assert view["residual_zbar3_in_zbar4"] == pytest.approx(68.34, abs=0.01)  # the design: exactly 0
    # on the design itself the chain is exact and the cancellation complete
    design = robust.model.design_model
    first = design.modes[0]
    exact = module.canonical_view(
        robust,
        {
            **{f"slaves.plant.parameters.{k}": v for k, v in (("J_t", design.J_t), ("zeta1", design.zeta[0]))},
            "slaves.plant.parameters.omega1": first.omega,
            "slaves.plant.parameters.dphi1_0": first.dphi0,
            "slaves.plant.parameters.phi1_l": first.phil,
        },
    )
    assert exact["chain_gain_zbar2"] == pytest.approx(1.0, abs=1e-9) and abs(exact["residual_zbar3_in_zbar4"]) < 1e-6
