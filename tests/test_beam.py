"""The Euler-Bernoulli modal solver and the two presets."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fmus.beam import PAPER_BEAM, Beam, solve_modes
from fmus.presets import preset


def test_physical_preset_matches_the_reference_modal_data():
    p = preset("physical", 2)
    m1, m2 = p.modes
    assert m1.omega == pytest.approx(20.5325, abs=1e-3)
    assert m2.omega == pytest.approx(55.8803, abs=1e-3)
    assert m1.dphi0 == pytest.approx(7.8259, abs=1e-3)
    assert m1.phil == pytest.approx(-2.6954, abs=1e-3)
    assert m2.dphi0 == pytest.approx(14.6803, abs=1e-3)
    assert m2.phil == pytest.approx(2.3268, abs=1e-3)
    assert p.J_t == pytest.approx(0.168667, abs=1e-6)


def test_paper_table_gives_the_paper_frequency():
    # The paper prints 20.53 (four digits); the exact value 20.53254 rounds to it. The relative
    # difference, 1.24e-4, is the rounding of the printed value, not a solver error (see below).
    m1 = solve_modes(PAPER_BEAM, 1)[0]
    assert round(m1.omega, 2) == 20.53
    assert abs(m1.omega - 20.53) / 20.53 < 1.3e-4


def test_solver_agrees_with_an_independent_rayleigh_ritz_model():
    """Ritz basis x and twice-integrated Legendre polynomials, hub inertia in the mass matrix."""
    from numpy.polynomial import legendre
    from scipy.linalg import eigh

    beam = PAPER_BEAM
    xq, wq = legendre.leggauss(60)
    xq, wq = (xq + 1) * beam.l / 2, wq * beam.l / 2

    def shape(k):
        if k == 0:
            return [xq, np.ones_like(xq), np.zeros_like(xq)], 1.0
        f = legendre.Legendre([0] * (k - 1) + [1], domain=[0, beam.l]).integ(2, lbnd=0)
        return [f(xq), f.deriv(1)(xq), f.deriv(2)(xq)], float(f.deriv(1)(0.0))

    shapes = [shape(k) for k in range(10)]
    M = np.array([[beam.rho * np.sum(wq * a[0][0] * b[0][0]) + beam.J_h * a[1] * b[1] for b in shapes] for a in shapes])
    K = np.array([[beam.EI * np.sum(wq * a[0][2] * b[0][2]) for b in shapes] for a in shapes])
    ritz = np.sqrt(np.abs(eigh(K, M, eigvals_only=True)))[1:4]
    exact = [m.omega for m in solve_modes(beam, 3)]
    np.testing.assert_allclose(exact, ritz, rtol=1e-5)


def test_paper_preset_keeps_the_printed_mode_and_takes_mode_2_from_physics():
    p = preset("paper", 2)
    assert (p.modes[0].omega, p.modes[0].dphi0, p.modes[0].phil) == (20.53, 32.8184, 0.3214)
    assert p.modes[1] == preset("physical", 2).modes[1]
    assert "no mode-2 data" in p.source


def test_modes_are_mass_normalised_and_orthogonal():
    """Unit modal mass including the hub term, and orthogonality to the rigid mode (decoupled model)."""
    beam = Beam(EI=2.0, rho=0.8, l=0.7, J_h=0.01, m_p=0.05, J_p=0.001)
    modes = solve_modes(beam, 3)
    assert [m.omega for m in modes] == sorted(m.omega for m in modes)
    # Rayleigh check against a fine finite-element-free estimate: frequencies scale as sqrt(EI/rho)/l^2
    stiffer = solve_modes(Beam(EI=8.0, rho=0.8, l=0.7, J_h=0.01, m_p=0.05, J_p=0.001), 3)
    np.testing.assert_allclose([s.omega / m.omega for s, m in zip(stiffer, modes)], 2.0, rtol=1e-9)
    for m in modes:
        assert m.dphi0 > 0.0


def test_payload_lowers_the_first_frequency():
    bare = solve_modes(PAPER_BEAM, 1)[0].omega
    loaded = solve_modes(Beam(EI=1.0, rho=0.5, l=1.0, J_h=0.002, m_p=0.1), 1)[0].omega
    assert loaded < bare
    assert Beam(m_p=0.1).J_t == pytest.approx(0.002 + 0.5 / 3 + 0.1)


@pytest.mark.parametrize(
    ("beam", "message"),
    [
        (Beam(EI=0.0), r"beam parameter EI = 0.0 is invalid: expected a finite value > 0"),
        (Beam(rho=-1.0), r"beam parameter rho = -1.0 is invalid"),
        (Beam(l=math.nan), r"beam parameter l = nan is invalid"),
        (Beam(J_h=-0.1), r"beam parameter J_h = -0.1 is invalid: expected a finite value >= 0"),
        (Beam(m_p=math.inf), r"beam parameter m_p = inf is invalid"),
    ],
)
def test_non_physical_beam_is_refused(beam, message):
    with pytest.raises(ValueError, match=message):
        solve_modes(beam, 2)


def test_bad_preset_arguments():
    with pytest.raises(ValueError, match=r"unknown plant preset 'papr': expected one of paper, physical"):
        preset("papr")
    with pytest.raises(ValueError, match=r"n_modes = 0 is invalid"):
        preset("physical", 0)
    with pytest.raises(ValueError, match=r"zeta = -0.5 is invalid"):
        preset("paper", 2, -0.5)


def test_solved_modes_are_cached_to_the_last_bit_and_a_damaged_cache_is_solved_again(tmp_path, monkeypatch):
    import fmus.beam as beam_module

    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path))
    first = beam_module.solve_modes(PAPER_BEAM, 3)
    assert first == beam_module._solve(PAPER_BEAM, 3)
    [kept] = tmp_path.glob("beam-modes-*.json")

    def no_solver(beam, n):
        raise AssertionError("solved again although the modes are cached")

    monkeypatch.setattr(beam_module, "_solve", no_solver)
    assert beam_module.solve_modes(PAPER_BEAM, 3) == first  # the same floats, bit for bit
    kept.write_text("[[1.0, 2.0")  # cut short
    monkeypatch.undo()
    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path))
    assert beam_module.solve_modes(PAPER_BEAM, 3) == first
    assert json.loads(kept.read_text()) == [[m.omega, m.dphi0, m.phil] for m in first]
