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


def typed_values(k: int) -> dict[str, object]:
    """The value of each typed source output at tick k (also what tests expect an FMU got)."""
    return {
        "f64": 0.25 * k,
        "f32": 0.5 * k,
        "i8": (k % 200) - 100,
        "u8": k % 250,
        "i16": -1000 * k,
        "u16": 1000 * k,
        "i32": -70000 * k,
        "u32": 70000 * k,
        "i64": -(2**40) * k,
        "u64": 2**62 + k,
        "b": k % 2 == 0,
        "s": f'tick {k}, "quoted"',
        "bin": bytes([k % 256, 255 - k % 256]),
        "e": 1 + k % 3,
        "u1": float(k),
        "u2": -float(k),
        "u3": 0.5,
    }


class TypedSource(PythonSlave):
    """An output of every FMI 3.0 type, changing every tick (see typed_values)."""

    OUTPUTS = tuple(
        Variable(name, "output", type=kind)
        for name, kind in (
            ("f64", "Float64"),
            ("f32", "Float32"),
            ("i8", "Int8"),
            ("u8", "UInt8"),
            ("i16", "Int16"),
            ("u16", "UInt16"),
            ("i32", "Int32"),
            ("u32", "UInt32"),
            ("i64", "Int64"),
            ("u64", "UInt64"),
            ("b", "Boolean"),
            ("s", "String"),
            ("bin", "Binary"),
            ("e", "Enumeration"),
            ("u1", "Float64"),
            ("u2", "Float64"),
            ("u3", "Float64"),
        )
    )
    PARAMETERS = {"h": Param(0.1, "the scenario's step, to count ticks (s)", gt=0.0)}

    def output(self, t: float, u: Sequence[float]) -> Sequence[object]:
        values = typed_values(round(t / self.params["h"]))
        return [values[v.name] for v in self.OUTPUTS]


class TimeProbe(PythonSlave):
    """y = the time it is told, so a test can see whether it drifts from t0 + k h."""

    OUTPUTS = (Variable("y", "output"),)

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        return (t,)
