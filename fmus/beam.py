"""Modal data of a pinned-free Euler-Bernoulli link with hub and payload inertia.

The assumed-mode model of the paper (section 2) needs, per flexible mode, the natural frequency
omega_j, the hub slope dphi_j(0) and the tip deflection phi_j(l) of a mode shape normalised to unit
modal mass, plus the total rigid-body inertia J_t. This module computes them from the beam's
physical data; fmus.presets defines the named parameter sets built on it.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # NumPy and SciPy are imported where a beam is solved: loading the plugin needs neither
    import numpy as np


__all__ = [
    "PAPER_BEAM",
    "Beam",
    "ModalData",
    "PlantParameters",
    "solve_modes",
]


@dataclass(frozen=True)
class Beam:
    """Physical data of the link.

    Parameters
    ----------
    EI : float
        Flexural rigidity (N m^2).
    rho : float
        Linear mass density (kg/m).
    l : float
        Length (m).
    J_h : float
        Hub inertia (kg m^2).
    m_p : float
        Payload mass at the tip (kg).
    J_p : float
        Payload inertia at the tip (kg m^2).
    """

    EI: float = 1.0
    rho: float = 0.5
    l: float = 1.0
    J_h: float = 0.002
    m_p: float = 0.0
    J_p: float = 0.0

    def check(self) -> None:
        """Raise ValueError naming the first non-physical value."""
        for name in ("EI", "rho", "l"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"beam parameter {name} = {value!r} is invalid: expected a finite value > 0")
        for name in ("J_h", "m_p", "J_p"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"beam parameter {name} = {value!r} is invalid: expected a finite value >= 0")

    @property
    def J_t(self) -> float:
        """Total rigid-body inertia about the hub (kg m^2)."""
        return self.J_h + self.rho * self.l**3 / 3.0 + self.m_p * self.l**2 + self.J_p


@dataclass(frozen=True)
class ModalData:
    """One flexible mode: frequency (rad/s), hub slope and tip deflection of the unit-mass shape."""

    omega: float
    dphi0: float
    phil: float


@dataclass(frozen=True)
class PlantParameters:
    """Everything the plant FMU is parameterised with.

    Parameters
    ----------
    J_t : float
        Total inertia (kg m^2).
    l : float
        Link length (m).
    modes : tuple of ModalData
        Flexible modes, lowest first.
    zeta : tuple of float
        Modal damping ratio per mode.
    source : str
        Where the numbers come from, for reports.
    design : PlantParameters, optional
        The controllers' design model when it is not this plant (``model.design: robust``).
    uncertainty : tuple of (str, float)
        Relative half-widths of the box of plants around this one (``model.uncertainty``).
    """

    J_t: float
    l: float
    modes: tuple[ModalData, ...]
    zeta: tuple[float, ...]
    source: str = ""
    design: PlantParameters | None = None
    uncertainty: tuple[tuple[str, float], ...] = ()

    @property
    def design_model(self) -> PlantParameters:
        """What the controllers are designed on: :attr:`design`, or this plant itself."""
        return self.design or self

    @property
    def n_modes(self) -> int:
        """Number of flexible modes."""
        return len(self.modes)

    def fmu_parameters(self) -> dict[str, float]:
        """Parameter values keyed by the plant FMU's variable names."""
        values = {"J_t": self.J_t, "l": self.l}
        for j, (mode, zeta) in enumerate(zip(self.modes, self.zeta), start=1):
            values[f"omega{j}"] = mode.omega
            values[f"zeta{j}"] = zeta
            values[f"dphi{j}_0"] = mode.dphi0
            values[f"phi{j}_l"] = mode.phil
        return values

    def with_damping(self, zeta: float | tuple[float, ...]) -> PlantParameters:
        """Copy with the damping ratio of every mode (a float) or of each mode (a tuple) replaced."""
        values = tuple(zeta) if isinstance(zeta, tuple | list) else (float(zeta),) * self.n_modes
        if len(values) != self.n_modes:
            raise ValueError(f"zeta has {len(values)} values but the plant has {self.n_modes} modes")
        return replace(self, zeta=values)


def _boundary_matrix(beta: float, beam: Beam) -> np.ndarray:
    """Boundary conditions applied to phi = A sin + B cos + C sinh + D cosh (of beta x).

    Each row is divided by the power of beta its derivative brings, and the tip rows by cosh(beta l),
    so the determinant stays of order one while its roots are unchanged.
    """
    import numpy as np

    bl = beta * beam.l
    s, c = math.sin(bl), math.cos(bl)
    sh, ch = math.sinh(bl), math.cosh(bl)
    hub = beam.J_h * beta**3 / beam.rho
    tip_j = beam.J_p * beta**3 / beam.rho
    tip_m = beam.m_p * beta / beam.rho
    d0 = np.array([s, c, sh, ch])  # phi / 1
    d1 = np.array([c, -s, ch, sh])  # phi' / beta
    d2 = np.array([-s, -c, sh, ch])  # phi'' / beta^2
    d3 = np.array([-c, s, ch, sh])  # phi''' / beta^3
    return np.array(
        [
            [0.0, 1.0, 0.0, 1.0],  # phi(0) = 0
            [hub, -1.0, hub, 1.0],  # EI phi''(0) + J_h w^2 phi'(0) = 0
            (d2 - tip_j * d1) / ch,  # EI phi''(l) - J_p w^2 phi'(l) = 0
            (d3 + tip_m * d0) / ch,  # EI phi'''(l) + m_p w^2 phi(l) = 0
        ]
    )


@functools.lru_cache(maxsize=4)
def _gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights on [-1, 1]; computing them is an eigenproblem of size n (30 ms for 200), so once."""
    import numpy as np

    x, w = np.polynomial.legendre.leggauss(n)
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


def _shape(beta: float, beam: Beam) -> ModalData:
    import numpy as np

    _, _, vt = np.linalg.svd(_boundary_matrix(beta, beam))
    a, b, c, d = vt[-1]
    x, w = _gauss_legendre(200)
    x = 0.5 * beam.l * (x + 1.0)
    w = 0.5 * beam.l * w
    bx = beta * x
    phi = a * np.sin(bx) + b * np.cos(bx) + c * np.sinh(bx) + d * np.cosh(bx)
    bl = beta * beam.l
    phi_l = a * math.sin(bl) + b * math.cos(bl) + c * math.sinh(bl) + d * math.cosh(bl)
    dphi_0 = beta * (a + c)
    dphi_l = beta * (a * math.cos(bl) - b * math.sin(bl) + c * math.cosh(bl) + d * math.sinh(bl))
    mass = beam.rho * float(w @ phi**2) + beam.J_h * dphi_0**2 + beam.m_p * phi_l**2 + beam.J_p * dphi_l**2
    scale = 1.0 / math.sqrt(mass)
    if dphi_0 < 0.0:  # sign convention: positive hub slope
        scale = -scale
    omega = beta**2 * math.sqrt(beam.EI / beam.rho)
    return ModalData(omega=float(omega), dphi0=float(dphi_0 * scale), phil=float(phi_l * scale))


def solve_modes(beam: Beam, n_modes: int) -> list[ModalData]:
    """Solve the pinned-free eigenproblem for the lowest flexible modes.

    A solution is kept in the per-user cache (orchestrator.native.cache_dir), keyed by the beam, the
    number of modes and this file's source, because SciPy's root finder alone costs half a second of
    every command that resolves a model; the cached numbers are the solver's to the last bit.

    Parameters
    ----------
    beam : Beam
        Physical data; non-physical values raise ValueError.
    n_modes : int
        Number of flexible modes wanted (>= 1).

    Returns
    -------
    list of ModalData
        Lowest first, unit modal mass, positive dphi(0).
    """
    beam.check()
    if not isinstance(n_modes, int) or n_modes < 1:
        raise ValueError(f"n_modes = {n_modes!r} is invalid: expected an integer >= 1")
    path = _cache_path(beam, n_modes)
    modes = _read_modes(path, n_modes)
    if modes is None:
        modes = _solve(beam, n_modes)
        _write_modes(path, modes)
    return modes


@functools.cache
def _source_digest() -> str:
    from orchestrator.native import digest

    with open(__file__, "rb") as f:
        return digest(f.read())


def _cache_path(beam: Beam, n_modes: int) -> Any:
    from orchestrator.native import cache_dir, digest

    return cache_dir() / f"beam-modes-{digest(_source_digest(), repr(beam), str(n_modes))}.json"


def _read_modes(path: Any, n_modes: int) -> list[ModalData] | None:
    """The cached modes, or None when there are none (or they are not a list of n_modes modes)."""
    import json

    try:
        with open(path, encoding="utf-8") as f:
            rows = json.load(f)
        modes = [ModalData(omega=float(o), dphi0=float(d), phil=float(p)) for o, d, p in rows]
    except (OSError, ValueError, TypeError):
        return None
    return modes if len(modes) == n_modes and all(map(math.isfinite, (v for r in rows for v in r))) else None


def _write_modes(path: Any, modes: list[ModalData]) -> None:
    """Keep ``modes`` for the next command; a cache that cannot be written only costs the next one time."""
    import json

    from orchestrator import files
    from orchestrator.errors import WriteError

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        files.write_atomic(path, json.dumps([[m.omega, m.dphi0, m.phil] for m in modes]))
    except (OSError, WriteError):
        pass


def _solve(beam: Beam, n_modes: int) -> list[ModalData]:
    """The lowest ``n_modes`` roots of the boundary determinant, each a unit-mass mode shape."""
    import numpy as np
    from scipy.optimize import brentq

    def det(beta: float) -> float:
        return float(np.linalg.det(_boundary_matrix(beta, beam)))

    # Roots are about pi / l apart in beta; a grid of 1/40 of that cannot step over one.
    step = math.pi / beam.l / 40.0
    beta, f = step / 4.0, det(step / 4.0)
    modes: list[ModalData] = []
    while len(modes) < n_modes:
        nxt = beta + step
        fn = det(nxt)
        if f == 0.0 or f * fn < 0.0:
            root = beta if f == 0.0 else brentq(det, beta, nxt, xtol=1e-14, rtol=1e-15)
            modes.append(_shape(root, beam))
        beta, f = nxt, fn
    return modes


PAPER_BEAM = Beam(EI=1.0, rho=0.5, l=1.0, J_h=0.002, m_p=0.0, J_p=0.0)
"""The beam of the paper's Table 1."""
