"""Small slaves whose outputs make the exchange semantics visible; shared by several tests."""

from __future__ import annotations

from collections.abc import Sequence

from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param, PythonSlave

CALLS: list[tuple[str, str, float]] = []
"""(slave, call, t) in the order the master made them, for the tests that pin the call order."""


class Clock(PythonSlave):
    """y = t / h_ref: the tick number, so a delay shows as an off-by-one."""

    OUTPUTS = (Variable("y", "output"),)
    PARAMETERS = {"h_ref": Param(1.0, "tick length")}

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        return (round(t / self.params["h_ref"], 9),)


class Gain(PythonSlave):
    """y = k u, direct feedthrough."""

    INPUTS = (Variable("u", "input"),)
    OUTPUTS = (Variable("y", "output", feedthrough=True),)
    PARAMETERS = {"k": Param(1.0, "gain")}

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        CALLS.append((self.name, "output", t))
        return (self.params["k"] * u[0],)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        CALLS.append((self.name, "update", t))


class UnitDelay(PythonSlave):
    """y_k = u_{k-1} (state x, no feedthrough); y_0 = x0."""

    INPUTS = (Variable("u", "input"),)
    OUTPUTS = (Variable("y", "output"),)
    PARAMETERS = {"x0": Param(0.0, "initial state")}

    def initialize(self, t0: float) -> None:
        self.x = self.params["x0"]

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        CALLS.append((self.name, "output", t))
        return (self.x,)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        CALLS.append((self.name, "update", t))
        self.x = u[0]


class Integrator(PythonSlave):
    """x' = u integrated exactly over the step it is given: shows the step size a slave receives."""

    INPUTS = (Variable("u", "input"),)
    OUTPUTS = (Variable("x", "output"), Variable("last_h", "output"))

    def initialize(self, t0: float) -> None:
        self.x = 0.0
        self.last_h = 0.0

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        return (self.x, self.last_h)

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        self.x += h * u[0]
        self.last_h = h


class Faulty(PythonSlave):
    """Raises or returns NaN at a chosen time, for the failure-reporting tests."""

    OUTPUTS = (Variable("y", "output"),)
    PARAMETERS = {
        "fail_at": Param(1.0, "time of the failure (s)"),
        "mode": Param("nan", "nan or raise", kind="str", choices=("nan", "raise")),
    }

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        if t >= self.params["fail_at"] - 1e-12:
            if self.params["mode"] == "raise":
                raise ZeroDivisionError("division by zero in the slave's own code")
            return (float("nan"),)
        return (t,)
