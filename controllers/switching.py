"""Discrete-time replacements for sgn(s), the source of chattering.

- ``sign``: sgn itself; under explicit discretization the control switches every step;
- ``sat``: sat(s / width), a boundary layer of half-width ``width``;
- ``tanh``: tanh(s / width);
- ``implicit``: Acary & Brogliato's implicit discretization. For s' = r(s) - K sgn(s) sampled with
  period h, the value of sgn is taken at the end of the step, which gives the projection
  sgn_k = clip(s_pred / (h K), -1, 1) with s_pred = s_k + h r(s_k): inside the band the switching
  term exactly cancels the predicted motion instead of overshooting it.
"""

from __future__ import annotations

import math

SWITCHING = ("sign", "sat", "tanh", "implicit")


def switch(kind: str, s: float, width: float = 1e-3, s_pred: float = 0.0, hK: float = 1.0) -> float:
    """The value in [-1, 1] that replaces sgn(s).

    Parameters
    ----------
    kind : {"sign", "sat", "tanh", "implicit"}
    s : float
        Sliding variable.
    width : float
        Boundary-layer width for ``sat`` and ``tanh`` (units of s).
    s_pred : float
        ``implicit`` only: s after one step of everything but the switching term.
    hK : float
        ``implicit`` only: sampling period times switching gain.
    """
    if kind == "sign":
        return 1.0 if s > 0.0 else -1.0 if s < 0.0 else 0.0
    if kind == "sat":
        return max(-1.0, min(1.0, s / width))
    if kind == "tanh":
        return math.tanh(s / width)
    if kind == "implicit":
        return max(-1.0, min(1.0, s_pred / hK))
    raise ValueError(f"unknown switching function {kind!r}: expected one of {', '.join(SWITCHING)}")


def signed_pow(x: float, a: float) -> float:
    """|x|^a sgn(x)."""
    return math.copysign(abs(x) ** a, x) if x != 0.0 else 0.0
