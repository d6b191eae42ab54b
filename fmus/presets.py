"""The named parameter sets of the plant: ``paper``, ``physical`` and ``quanser``.

``paper`` keeps mode 1 exactly as the paper prints it and takes higher modes from the beam physics;
``physical`` takes every mode from the Euler-Bernoulli solver (fmus.beam); ``quanser`` is the
Quanser rig in modal form (fmus.quanser).
"""

from __future__ import annotations

import math

from fmus.beam import PAPER_BEAM, Beam, ModalData, PlantParameters, solve_modes
from fmus.quanser import design_parameters

_PAPER_MODE_1 = ModalData(omega=20.53, dphi0=32.8184, phil=0.3214)


def _paper(n_modes: int, zeta: float) -> PlantParameters:
    physical = solve_modes(PAPER_BEAM, n_modes)
    return PlantParameters(
        J_t=PAPER_BEAM.J_t,
        l=PAPER_BEAM.l,
        modes=(_PAPER_MODE_1, *physical[1:]),
        zeta=(zeta,) * n_modes,
        source="paper: mode 1 as printed in Table 1 (omega1 = 20.53, dphi1(0) = 32.8184, phi1(l) = 0.3214); "
        "modes 2+ from the beam of Table 1 (the paper gives no mode-2 data)",
    )


def _physical(n_modes: int, zeta: float, beam: Beam = PAPER_BEAM) -> PlantParameters:
    return PlantParameters(
        J_t=beam.J_t,
        l=beam.l,
        modes=tuple(solve_modes(beam, n_modes)),
        zeta=(zeta,) * n_modes,
        source=f"physical: every mode from the Euler-Bernoulli solver for {beam}",
    )


PRESETS = ("paper", "physical", "quanser")


def preset(name: str, n_modes: int = 2, zeta: float = 0.01, beam: Beam | None = None) -> PlantParameters:
    """Plant parameters of a named preset.

    Parameters
    ----------
    name : {"paper", "physical", "quanser"}
        ``paper``: mode 1 exactly as printed in the paper, higher modes from the beam physics.
        ``physical``: every mode from the beam solver.
        ``quanser``: the Quanser Rotary Flexible Link in modal form (one mode; fmus.quanser).
    n_modes : int
        Number of flexible modes.
    zeta : float
        Damping ratio of every mode.
    beam : Beam, optional
        For ``physical`` only: the beam to solve (default: the paper's Table 1).

    Returns
    -------
    PlantParameters
    """
    if not (math.isfinite(zeta) and zeta >= 0.0):
        raise ValueError(f"zeta = {zeta!r} is invalid: expected a finite value >= 0")
    if name == "paper":
        if beam is not None:
            raise ValueError("the 'paper' preset has fixed beam data; give a beam with the 'physical' preset")
        return _paper(n_modes, zeta)
    if name == "physical":
        return _physical(n_modes, zeta, beam or PAPER_BEAM)
    if name == "quanser":
        if n_modes != 1 or beam is not None:
            raise ValueError("the 'quanser' preset is the lumped rig: modes must be 1 and no beam can be given")
        return design_parameters(zeta=zeta)
    raise ValueError(f"unknown plant preset {name!r}: expected one of {', '.join(PRESETS)}")
