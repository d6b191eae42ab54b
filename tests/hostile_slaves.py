"""Python slaves that break their contract or misbehave on purpose, each in one way (tests/test_hostile.py)."""

from __future__ import annotations

import time

from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param, PythonSlave

_IN = (Variable("u", "input"),)
_TWO = (Variable("y", "output"), Variable("z", "output"))


class Outputs(PythonSlave):
    """Declares outputs y and z; from t >= at on, output() returns what ``kind`` says instead."""

    INPUTS = _IN
    OUTPUTS = _TWO
    PARAMETERS = {
        "kind": Param("fine", kind="str", choices=("fine", "one", "three", "text", "none", "scalar", "huge")),
        "at": Param(0.05),
    }

    def output(self, t, u):
        if t < self.params["at"] or self.params["kind"] == "fine":
            return (u[0], 2.0 * u[0])
        return {
            "one": (u[0],),
            "three": (u[0], 1.0, 2.0),
            "text": (u[0], "high"),
            "none": (u[0], None),
            "scalar": 5.0,
            "huge": (1e308, 1e308),  # finite, though their sum is not
        }[self.params["kind"]]


def fail_in_helper(t: float) -> float:
    """A module-level helper of a slave that fails (the blame goes to the slave of this module)."""
    raise ArithmeticError(f"the helper gave up at {t:g}")


class Fails(PythonSlave):
    """Raises in the stage of its life that ``stage`` names."""

    INPUTS = _IN
    OUTPUTS = (Variable("y", "output"),)
    PARAMETERS = {
        "stage": Param("none", kind="str", choices=("none", "configure", "initialize", "output", "update", "helper")),
        "at": Param(0.05),
    }

    def configure(self, params):
        if params["stage"] == "configure":
            raise ValueError("configure: bad gains")

    def initialize(self, t0):
        if self.params["stage"] == "initialize":
            raise ValueError("initialize: no state")

    def output(self, t, u):
        if self.params["stage"] == "output" and t >= self.params["at"]:
            raise ValueError("output: lost")
        return (u[0],)

    def update(self, t, h, u):
        if t >= self.params["at"]:
            if self.params["stage"] == "update":
                raise ValueError("update: diverged")
            if self.params["stage"] == "helper":
                fail_in_helper(t)


class FailsToConstruct(PythonSlave):
    """Its constructor raises."""

    INPUTS = _IN
    OUTPUTS = (Variable("y", "output"),)

    def __init__(self, name):
        raise RuntimeError("no hardware attached")

    def output(self, t, u):
        return (0.0,)


class FailsToBind(PythonSlave):
    """Its bind raises."""

    INPUTS = _IN
    OUTPUTS = (Variable("y", "output"),)

    def bind(self, inputs, outputs):
        raise KeyError("port map")

    def output(self, t, u):
        return (u[0],)


class Stuck(PythonSlave):
    """From t >= at on, update() never returns: it spins (``how: spin``) or sleeps (``how: sleep``)."""

    INPUTS = _IN
    OUTPUTS = (Variable("y", "output"),)
    PARAMETERS = {"how": Param("spin", kind="str", choices=("spin", "sleep")), "at": Param(0.2)}

    def output(self, t, u):
        return (u[0],)

    def update(self, t, h, u):
        if t >= self.params["at"]:
            while self.params["how"] == "spin":
                pass
            time.sleep(3600)
