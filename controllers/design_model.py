"""The one-mode design model of the paper (section 3.2) and its controllable canonical form.

State psi = [theta, theta', p1, p1'], input the hub torque, outputs [theta_t, theta_c]. The
transformation z = T psi (T built from the last row q of the inverse controllability matrix:
T = [q; qA; qA^2; qA^3]) gives the integrator chain z1' = z2, z2' = z3, z3' = z4,
z4' = -f . z + u of eq. (4).

The entries of z are tiny (T[0, 0] ~ 4e-4 for the paper's numbers), which would make the
fractional powers |s|^gamma of the controller act very differently from the paper. Everything
downstream therefore works in the scaled coordinates zbar = z / T[0, 0]: zbar1 is the flat output
theta + c p1 in radians (equal to the tip angle at rest), zbar2..4 its derivatives, and the input
becomes v = u / T[0, 0]. Gains are then in radians and seconds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fmus.beam import PlantParameters


@dataclass(frozen=True)
class DesignModel:
    """One-mode model, its canonical transformation and the scaled coordinates.

    Attributes
    ----------
    A, B, C : ndarray
        Physical one-mode model (4x4, 4, 2x4).
    T : ndarray
        Canonical transformation z = T psi.
    A_c, B_c, C_c : ndarray
        Canonical form (A_c companion, B_c = e4, C_c = C T^-1).
    scale : float
        T[0, 0]; zbar = z / scale, v = u / scale.
    T_bar, C_bar : ndarray
        Scaled transformation zbar = T_bar psi and output matrix y = C_bar zbar.
    f : ndarray
        Characteristic-polynomial coefficients f0..f3 (z4' = -f . z + u).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    T: np.ndarray
    A_c: np.ndarray
    B_c: np.ndarray
    C_c: np.ndarray
    scale: float
    T_bar: np.ndarray
    C_bar: np.ndarray
    f: np.ndarray

    def z_desired(self, theta_d: float) -> np.ndarray:
        """Scaled canonical set-point zbar_d = T_bar psi_d with psi_d = [theta_d, 0, 0, 0] (eq. 5)."""
        return self.T_bar @ np.array([theta_d, 0.0, 0.0, 0.0])

    def to_physical(self, zbar: np.ndarray) -> np.ndarray:
        """psi from scaled canonical coordinates."""
        return np.linalg.solve(self.T_bar, zbar)


def one_mode_matrices(params: PlantParameters) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A, B, C of the paper's model truncated to its first flexible mode."""
    m, zeta = params.modes[0], params.zeta[0]
    A = np.array(
        [
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, -(m.omega**2), -2.0 * zeta * m.omega],
        ]
    )
    B = np.array([0.0, 1.0 / params.J_t, 0.0, m.dphi0])
    C = np.array([[1.0, 0.0, m.phil / params.l, 0.0], [1.0, 0.0, m.dphi0, 0.0]])
    return A, B, C


def design_model(params: PlantParameters) -> DesignModel:
    """Canonical form of the first-mode model the controllers are designed on (``params.design_model``:
    the plant's own, or a robust design chosen by ``model.design``).

    Raises
    ------
    ValueError
        If the model is not controllable (for example dphi1(0) = 1 / (J_t ... ) cancels the mode).
    """
    A, B, C = one_mode_matrices(params.design_model)
    W = np.column_stack([B, A @ B, A @ A @ B, A @ A @ A @ B])
    if np.linalg.matrix_rank(W) < 4:
        raise ValueError("the one-mode design model is not controllable: check J_t and dphi1_0")
    q = np.linalg.inv(W)[-1]
    T = np.vstack([q, q @ A, q @ A @ A, q @ A @ A @ A])
    Ti = np.linalg.inv(T)
    A_c = T @ A @ Ti
    # Exact structure: round away the 1e-16 residue of the inversion.
    A_c[:3] = np.eye(4)[1:]
    f = -A_c[3].copy()
    B_c = np.array([0.0, 0.0, 0.0, 1.0])
    scale = float(T[0, 0])
    T_bar = T / scale
    return DesignModel(
        A=A,
        B=B,
        C=C,
        T=T,
        A_c=A_c,
        B_c=B_c,
        C_c=C @ Ti,
        scale=scale,
        T_bar=T_bar,
        C_bar=C @ np.linalg.inv(T_bar),
        f=f,
    )
