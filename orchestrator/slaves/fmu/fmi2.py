"""An FMI 2.0 Co-Simulation FMU as a slave, through FMPy (FMI 3.0: orchestrator.slaves.fmu.fmi3).

The FMU is extracted and instantiated once; a second run of the same slave resets it instead of
re-instantiating (repeated instantiation is what leaks in long sweeps). The hot-path calls go to
the shared library's functions directly, with value references, buffers and argument tuples
prepared in ``bind``.
"""

from __future__ import annotations

import atexit
import ctypes
import shutil
from collections import deque
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from fmpy import extract, fmi2
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Real, fmi2ValueReference

from orchestrator.engine.slave import Slave, Variable
from orchestrator.errors import SimulationError
from orchestrator.slaves.fmu.description import STATUS, read_description, slave_variables


class FMUSlave(Slave):
    """A co-simulation slave backed by an FMI 2.0 CS FMU.

    Parameters
    ----------
    name : str
        Instance name in the scenario.
    path : str or Path
        The .fmu file.
    logging : bool
        Ask the FMU for debug logging (errors and warnings are always captured).
    """

    def __init__(self, name: str, path: str | Path, logging: bool = False) -> None:
        super().__init__(name)
        self.path = Path(path)
        self._md = read_description(self.path)
        self._variables = slave_variables(self._md)
        self._vr = {v.name: v.valueReference for v in self._md.modelVariables}
        self._unzipdir = extract(str(self.path))
        atexit.register(shutil.rmtree, self._unzipdir, ignore_errors=True)
        self._logging = logging
        self._log: deque[str] = deque(maxlen=40)
        self._fmu: Any = None
        self._t = 0.0
        self._callbacks = self._make_callbacks()
        # Arguments of the hot-path calls, filled in place: the tuples below never change.
        self._component = ctypes.c_void_p()
        self._t_arg, self._h_arg = ctypes.c_double(), ctypes.c_double()
        self._step_args: tuple = (self._component, self._t_arg, self._h_arg, 1)

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        """Callbacks of this instance, kept alive as long as it is.

        FMPy's formatting proxy (fmpy.logging.addLoggerProxy) is not used: it keeps one process-wide
        pointer to the last logger it was given, so a freed slave's logger would be called by every
        later FMU (a crash). The message is taken as it comes; this project's FMUs send it already
        formatted, with '%' doubled, which is undone here.
        """

        def logger(env: Any, instance: bytes, status: int, category: bytes, message: bytes) -> None:
            text = message.decode("utf-8", "replace").replace("%%", "%") if message else ""
            self._log.append(f"[{STATUS.get(status, status)}] {text}")

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2.defaultCallbacks.allocateMemory
        cb.freeMemory = fmi2.defaultCallbacks.freeMemory
        return cb

    def variables(self) -> Mapping[str, Variable]:
        return self._variables

    def log_tail(self) -> list[str]:
        return list(self._log)

    def _check(self, status: int, what: str, variable: str | None = None) -> None:
        if status > 1:
            raise SimulationError(
                self.name, self._t, f"{what} returned {STATUS.get(status, status)}", variable, self.log_tail()
            )

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        self._t = t0
        try:
            if self._fmu is None:
                fmu = self._instantiate()
                self._fmu = fmu  # only an instantiated FMU is kept: a later setup resets it
                self._bind_hot_path(fmu)
            else:
                self._fmu.reset()
            self._start(t0)
        except SimulationError:
            raise
        except Exception as exc:
            raise SimulationError(self.name, t0, f"instantiation failed: {exc}", log=self.log_tail()) from None
        for name, value in values.items():
            self._set_one(name, value)

    FMPY_CLASS: Any = FMU2Slave
    CALLBACKS_KEYWORD = "callbacks"  # how FMPY_CLASS.instantiate takes what _make_callbacks returns

    def _instantiate(self) -> Any:
        fmu = self.FMPY_CLASS(
            guid=self._md.guid,
            unzipDirectory=self._unzipdir,
            modelIdentifier=self._md.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        fmu.instantiate(loggingOn=self._logging, **{self.CALLBACKS_KEYWORD: self._callbacks})
        return fmu

    def _start(self, t0: float) -> None:
        self._fmu.setupExperiment(startTime=t0)

    def _set_one(self, name: str, value: Any) -> None:
        setter, cast = {
            "Real": (self._fmu.setReal, float),
            "Integer": (self._fmu.setInteger, int),
            "Boolean": (self._fmu.setBoolean, bool),
        }[self._variables[name].type]
        self._guard(f"setting {name} = {value!r}", setter, [self._vr[name]], [cast(value)], variable=name)

    def _guard(self, what: str, call: Any, *args: Any, variable: str | None = None) -> None:
        """Run an FMPy call (which raises on an error status) and report failure as a SimulationError."""
        try:
            call(*args)
        except Exception:
            raise SimulationError(self.name, self._t, f"{what} failed", variable, self.log_tail()) from None

    HOT_FUNCTIONS = ("fmi2SetReal", "fmi2GetReal", "fmi2DoStep")

    def _bind_hot_path(self, fmu: Any) -> None:
        """Untyped ctypes pointers to the functions called every step.

        A second CDLL object on the same handle gives function pointers of our own: FMPy's keep the
        argument types FMPy set. Without argument types ctypes passes ctypes objects as they are,
        half the cost of converting through typed arguments (measured: fmi2GetReal 0.61 -> 0.31 us).
        """
        dll = ctypes.CDLL(fmu.dll._name, handle=fmu.dll._handle)
        self._set_real, self._get_real, self._do_step = (getattr(dll, f) for f in self.HOT_FUNCTIONS)
        for f in (self._set_real, self._get_real, self._do_step):
            f.restype = ctypes.c_int
        self._component.value = fmu.component

    def _value_args(self, vrs: Any, count: ctypes.c_size_t, buf: Any) -> tuple:
        """Arguments of fmi2SetReal/GetReal after the instance; FMI 3.0 adds the number of values."""
        return (self._component, vrs, count, buf)

    def enter_initialization(self) -> None:
        self._guard("fmi2EnterInitializationMode", self._fmu.enterInitializationMode)

    def exit_initialization(self) -> None:
        self._guard("fmi2ExitInitializationMode", self._fmu.exitInitializationMode)

    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        for name in (*inputs, *outputs):
            if self._variables[name].type != "Real":
                raise ValueError(
                    f"{self.name}.{name}: only Real (FMI 3.0: Float64) variables can be connected or recorded"
                )
        self._in_names = list(inputs)
        self._out_names = list(outputs)
        self._n_in = len(inputs)
        self._in_vr = (fmi2ValueReference * self._n_in)(*(self._vr[n] for n in inputs))
        self._in_buf = (fmi2Real * self._n_in)()
        self._in_count = ctypes.c_size_t(self._n_in)
        self._out_vr = (fmi2ValueReference * len(outputs))(*(self._vr[n] for n in outputs))
        self._out_buf = (fmi2Real * len(outputs))()
        self._out_count = ctypes.c_size_t(len(outputs))
        # A list is what the master stores and checks: from a ctypes array that costs ~1 us per 9
        # values element by element, from a memoryview's tolist() 0.1 us.
        self._out_view = memoryview(self._out_buf).cast("B").cast("d")
        # One prepared tuple per call: f(*args) is cheaper than loading four attributes.
        self._set_args = self._value_args(self._in_vr, self._in_count, self._in_buf)
        self._get_args = self._value_args(self._out_vr, self._out_count, self._out_buf)

    def set_inputs(self, values: Sequence[float]) -> None:
        if self._n_in:
            self._in_buf[:] = values
            if self._set_real(*self._set_args) > 1:
                self._check(3, f"{self.HOT_FUNCTIONS[0]} of the inputs", ", ".join(self._in_names))

    def get_outputs(self) -> Sequence[float]:
        if self._get_real(*self._get_args) > 1:
            self._check(3, f"{self.HOT_FUNCTIONS[1]} of the outputs")
        return self._out_view.tolist()

    def do_step(self, t: float, h: float) -> None:
        self._t_arg.value = t
        self._h_arg.value = h
        status = self._do_step(*self._step_args)
        if status > 1:
            self._t = t
            self._check(status, f"{self.HOT_FUNCTIONS[2]}(t = {t!r}, h = {h!r})")
        self._t = t + h  # the current communication point, for errors raised before the next step

    def set_parameter(self, name: str, value: float) -> None:
        self._set_one(name, value)

    def terminate(self) -> None:
        if self._fmu is not None:
            try:
                self._fmu.terminate()
            except Exception:  # a failed FMU may refuse; the run's own error is what matters
                pass

    def close(self) -> None:
        """Free the instance and unload the library."""
        if self._fmu is not None:
            try:
                self._fmu.freeInstance()
            except Exception:
                pass
            self._fmu = None
        shutil.rmtree(self._unzipdir, ignore_errors=True)
