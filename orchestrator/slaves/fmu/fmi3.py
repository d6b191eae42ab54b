"""An FMI 3.0 Co-Simulation FMU as a slave, through FMPy.

The same slave as :class:`~orchestrator.slaves.fmu.fmi2.FMUSlave` (instantiate once, reset between runs,
untyped ctypes hot path, typed calls for everything else); what differs is FMI 3.0's: Float64 for
Real, every integer width, Binary, arrays (one value reference, many values), the start time given
when entering initialization, a number of values in every getter and setter, and fmi3DoStep's
out-arguments, of which terminateSimulation ends the run normally at the last successful time.
An FMU with ``hasEventMode`` runs as :class:`~orchestrator.slaves.fmu.events.EventFMU3Slave` (event
mode, early return, clocks); this class runs the others without event mode.
"""

from __future__ import annotations

import ctypes
from typing import Any

from fmpy.fmi3 import FMU3Slave as FMPyFMU3Slave

from orchestrator.errors import StopRequested, clip
from orchestrator.slaves.fmu.description import STATUS
from orchestrator.slaves.fmu.fmi2 import FMUSlave


class FMU3Slave(FMUSlave):
    """A co-simulation slave backed by an FMI 3.0 CS FMU (parameters as for :class:`FMUSlave`)."""

    HOT_FUNCTIONS = ("fmi3SetFloat64", "fmi3GetFloat64", "fmi3DoStep")
    FAST_CALLS = True  # fast_calls.c steps it as do_step below does
    FMPY_CLASS = FMPyFMU3Slave
    CALLBACKS_KEYWORD = "logMessage"

    def __init__(self, name: str, path: Any, logging: bool = False) -> None:
        super().__init__(name, path, logging)
        self._t0 = 0.0
        flags = [ctypes.c_bool() for _ in range(3)]  # eventHandlingNeeded, terminateSimulation, earlyReturn
        self._flags = flags
        self._terminate = flags[1]
        self._last_time = ctypes.c_double()
        self._step_args = (*self._step_args, *map(ctypes.byref, flags), ctypes.byref(self._last_time))

    def _make_callbacks(self) -> Any:
        """The log function of this instance; FMPy wraps it and keeps the wrapper with the instance
        (FMI 3.0 passes the message already formatted: no varargs, no process-wide proxy)."""

        def log_message(env: Any, status: int, category: bytes, message: bytes) -> None:
            text = message.decode("utf-8", "replace") if message else ""
            self._log.append(f"[{STATUS.get(status, status)}] {clip(text)}")

        return log_message

    def _start(self, t0: float) -> None:
        self._t0 = t0  # FMI 3.0 takes the start time when entering initialization mode

    def _family(self, kind: str) -> str:
        return "Int64" if kind == "Enumeration" else kind

    def _get(self, family: str, vrs: list[int], n: int) -> list[Any]:
        return getattr(self._fmu, f"get{family}")(vrs, n)

    def _value_args(self, vrs: Any, count: ctypes.c_size_t, buf: Any) -> tuple:
        return (self._component, vrs, count, buf, count)

    def enter_initialization(self) -> None:
        self._guard("fmi3EnterInitializationMode", self._fmu.enterInitializationMode, None, self._t0)

    def exit_initialization(self) -> None:
        self._guard("fmi3ExitInitializationMode", self._fmu.exitInitializationMode)

    def do_step(self, t: float, h: float) -> None:
        self._t_arg.value = t
        self._h_arg.value = h
        status = self._do_step(*self._step_args)
        if status > 1 or self._terminate.value:
            self._t = t
            self._step_failed(status, t, h)
        self._t = t + h

    def _step_failed(self, status: int, t: float, h: float) -> None:
        """Raise what a step from t that returned ``status`` (or asked to terminate) means."""
        if self._terminate.value and status <= 2:
            raise StopRequested(
                self.name, self._last_time.value, "the FMU asked to terminate the simulation (terminateSimulation)"
            )
        what = f"fmi3DoStep(t = {t!r}, h = {h!r})"
        if status == 2:
            what += " could not complete the step and did not ask to terminate; it"
        raise self._fail(status, what)
