"""What every slave standing in for a plant over a network link shares: the interface it was
validated against, its log and binding (the HIL bridge and the DCP master)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from orchestrator.engine.slave import Slave, Variable
from orchestrator.engine.types import from_float


class LinkSlave(Slave):
    """A slave whose values cross a link as float64: integer and Boolean outputs become their type again."""

    EXACT_OUTPUTS = True

    def __init__(self, name: str, variables: Mapping[str, Variable]) -> None:
        super().__init__(name)
        self._variables = dict(variables)
        self._log: list[str] = []

    def variables(self) -> Mapping[str, Variable]:
        return self._variables

    def log_tail(self) -> list[str]:
        return self._log[-20:]

    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        self._inputs, self._outputs = list(inputs), list(outputs)
        self._casts = [from_float(self._variables[n].type) for n in outputs]
        self._typed = any(self._casts)
