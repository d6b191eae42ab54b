"""An FMI 3.0 Co-Simulation FMU as a slave, through FMPy.

The same slave as :class:`~orchestrator.slaves.fmu.fmi2.FMUSlave` (instantiate once, reset between runs,
untyped ctypes hot path); what differs is FMI 3.0's: Float64 for Real, the start time given when
entering initialization, a number of values in fmi3Get/SetFloat64, and fmi3DoStep's out-arguments,
of which terminateSimulation ends the run. Event mode and early return are not requested.
"""

from __future__ import annotations

import ctypes
from typing import Any

from fmpy.fmi3 import FMU3Slave as FMPyFMU3Slave

from orchestrator.errors import SimulationError
from orchestrator.slaves.fmu.description import STATUS
from orchestrator.slaves.fmu.fmi2 import FMUSlave

_CASTS = {"Float64": float, "Float32": float, "Boolean": bool}  # every other settable type is an integer


class FMU3Slave(FMUSlave):
    """A co-simulation slave backed by an FMI 3.0 CS FMU (parameters as for :class:`FMUSlave`)."""

    HOT_FUNCTIONS = ("fmi3SetFloat64", "fmi3GetFloat64", "fmi3DoStep")
    FMPY_CLASS = FMPyFMU3Slave
    CALLBACKS_KEYWORD = "logMessage"

    def __init__(self, name: str, path: Any, logging: bool = False) -> None:
        super().__init__(name, path, logging)
        self._t0 = 0.0
        flags = [ctypes.c_bool() for _ in range(3)]  # eventHandlingNeeded, terminateSimulation, earlyReturn
        self._terminate = flags[1]
        self._last_time = ctypes.c_double()
        self._step_args = (*self._step_args, *map(ctypes.byref, flags), ctypes.byref(self._last_time))
        self._md_types = {v.name: v.type for v in self._md.modelVariables}

    def _make_callbacks(self) -> Any:
        """The log function of this instance; FMPy wraps it and keeps the wrapper with the instance
        (FMI 3.0 passes the message already formatted: no varargs, no process-wide proxy)."""

        def log_message(env: Any, status: int, category: bytes, message: bytes) -> None:
            text = message.decode("utf-8", "replace") if message else ""
            self._log.append(f"[{STATUS.get(status, status)}] {text}")

        return log_message

    def _start(self, t0: float) -> None:
        self._t0 = t0  # FMI 3.0 takes the start time when entering initialization mode

    def _set_one(self, name: str, value: Any) -> None:
        kind = "Int64" if self._md_types[name] == "Enumeration" else self._md_types[name]
        setter = getattr(self._fmu, f"set{kind}")
        cast = _CASTS.get(kind, int)
        self._guard(f"setting {name} = {value!r}", setter, [self._vr[name]], [cast(value)], variable=name)

    def _value_args(self, vrs: Any, count: ctypes.c_size_t, buf: Any) -> tuple:
        return (self._component, vrs, count, buf, count)

    def enter_initialization(self) -> None:
        self._guard("fmi3EnterInitializationMode", self._fmu.enterInitializationMode, None, self._t0)

    def exit_initialization(self) -> None:
        self._guard("fmi3ExitInitializationMode", self._fmu.exitInitializationMode)

    def do_step(self, t: float, h: float) -> None:
        super().do_step(t, h)
        if self._terminate.value:
            raise SimulationError(
                self.name, self._last_time.value, "the FMU asked to terminate the simulation", log=self.log_tail()
            )
