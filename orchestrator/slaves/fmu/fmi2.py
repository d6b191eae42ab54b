"""An FMI 2.0 Co-Simulation FMU as a slave, through FMPy (FMI 3.0: orchestrator.slaves.fmu.fmi3).

The FMU is extracted (safely: orchestrator.slaves.fmu.archive) and instantiated once; a second run
of the same slave resets it instead of re-instantiating (repeated instantiation is what leaks in
long sweeps). When every bound variable is a scalar Float64 the hot-path calls go to the shared
library's functions directly, with value references, buffers and argument tuples prepared in
``bind``; any other binding goes through one typed call per FMI type (orchestrator.slaves.fmu.access).

Ending and failing follow the standard: a step that returns Discard ends the run normally
(:class:`~orchestrator.errors.StopRequested`) only when the FMU confirms a stop request, its
``fmi2GetBooleanStatus(fmi2Terminated)`` returning OK with the flag set; any other answer (Discard,
Error, the flag unset) makes it a failed step, as do the Discards of PythonFMU's FMI 2.0 FMUs, which
answer fmi2Terminated = true after every do_step that returned False (their only way to fail); Error is
a failure; after Fatal the FMU gets no further call, its library is never unloaded and its folder is
kept until the process exits.
"""

from __future__ import annotations

import ctypes
from collections import deque
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from fmpy import fmi2
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Real, fmi2ValueReference

from orchestrator.engine.slave import Slave, Variable
from orchestrator.errors import SimulationError, StopRequested, clip
from orchestrator.slaves.fmu import archive, fast_calls
from orchestrator.slaves.fmu.access import FMI2_FAMILY, TypedAccess, is_plain, slots
from orchestrator.slaves.fmu.description import STATUS, element_names, flatten, read_description, slave_variables

FATAL = 4
_NEVER_UNLOADED: list[Any] = []  # FMUs that returned Fatal: their code may still run, so they stay loaded
_FMI2_TERMINATED, _FMI2_LAST_SUCCESSFUL_TIME = 3, 2  # fmi2StatusKind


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

    EXACT_OUTPUTS = True

    def __init__(self, name: str, path: str | Path, logging: bool = False) -> None:
        super().__init__(name)
        self.path = Path(path)
        self._md = read_description(self.path)
        self._check_interface()
        self._variables = slave_variables(self._md)
        self._vr = {v.name: v.valueReference for v in self._md.modelVariables}
        self._unzipdir = str(archive.extract_fmu(self.path))
        self._logging = logging
        self._log: deque[str] = deque(maxlen=40)
        self._fmu: Any = None
        self._fatal = False
        self._t = 0.0
        self._callbacks = self._make_callbacks()
        # Arguments of the hot-path calls, filled in place: the tuples below never change.
        self._component = ctypes.c_void_p()
        self._t_arg, self._h_arg = ctypes.c_double(), ctypes.c_double()
        self._step_args: tuple = (self._component, self._t_arg, self._h_arg, 1)
        self._hot = (ctypes.c_void_p * 3)()  # the hot functions' addresses, for the C path
        self._calls: Any = None  # the C path of the plain binding (fast_calls), if bound to it
        self.typed_binding = False  # bound to other than scalar Float64 variables (typed calls)

    def _check_interface(self) -> None:
        if self._md.coSimulation is None:
            raise SimulationError(self.name, 0.0, f"{self.path} has no Co-Simulation interface")

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        """Callbacks of this instance, kept alive as long as it is.

        FMPy's formatting proxy (fmpy.logging.addLoggerProxy) is not used: it keeps one process-wide
        pointer to the last logger it was given, so a freed slave's logger would be called by every
        later FMU (a crash). The message is taken as it comes; this project's FMUs send it already
        formatted, with '%' doubled, which is undone here.
        """

        def logger(env: Any, instance: bytes, status: int, category: bytes, message: bytes) -> None:
            text = message.decode("utf-8", "replace").replace("%%", "%") if message else ""
            self._log.append(f"[{STATUS.get(status, status)}] {clip(text)}")

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2.defaultCallbacks.allocateMemory
        cb.freeMemory = fmi2.defaultCallbacks.freeMemory
        return cb

    def variables(self) -> Mapping[str, Variable]:
        return self._variables

    def log_tail(self) -> list[str]:
        return list(self._log)

    @property
    def broken(self) -> bool:
        return self._fatal

    def _fail(self, status: int, what: str, variable: str | None = None) -> SimulationError:
        """The error for a call that returned ``status`` > Warning; after Fatal the FMU is left alone."""
        label = STATUS.get(status, status)
        if status >= FATAL:
            self._fatal = True
            what += f" returned {label}; the FMU gets no further call"
        else:
            what += f" returned {label}"
        return SimulationError(self.name, self._t, what, variable, self.log_tail())

    def _check(self, status: int, what: str, variable: str | None = None) -> None:
        if status > 1:
            raise self._fail(status, what, variable)

    def _alive(self, what: str) -> None:
        if self._fatal:
            raise SimulationError(
                self.name, self._t, f"{what}: the FMU returned Fatal earlier and gets no further call"
            )

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        self._alive("setup")
        self._t = t0
        try:
            if self._fmu is None:
                fmu = self._instantiate()
                self._fmu = fmu  # only an instantiated FMU is kept: a later setup resets it
                self._bind_hot_path(fmu)
            else:
                self._guard("reset", self._fmu.reset)
            self._start(t0)
        except SimulationError:
            raise
        except Exception as exc:
            raise SimulationError(self.name, t0, f"instantiation failed: {exc}", log=self.log_tail()) from None
        for name, value in values.items():
            self._set_one(name, value)

    FMPY_CLASS: Any = FMU2Slave
    CALLBACKS_KEYWORD = "callbacks"  # how FMPY_CLASS.instantiate takes what _make_callbacks returns

    def _identifier(self) -> str:
        return self._md.coSimulation.modelIdentifier

    def _instantiate(self) -> Any:
        fmu = self.FMPY_CLASS(
            guid=self._md.guid,
            unzipDirectory=self._unzipdir,
            modelIdentifier=self._identifier(),
            instanceName=self.name,
        )
        fmu.instantiate(loggingOn=self._logging, **{self.CALLBACKS_KEYWORD: self._callbacks}, **self._options())
        return fmu

    def _options(self) -> dict[str, Any]:
        """Further keywords of FMPY_CLASS.instantiate (FMI 3.0 event mode)."""
        return {}

    def _start(self, t0: float) -> None:
        self._guard("fmi2SetupExperiment", self._fmu.setupExperiment, startTime=t0)

    # ------------------------------------------------------------------ values of any type
    def _family(self, kind: str) -> str:
        return FMI2_FAMILY[kind]

    def _get(self, family: str, vrs: list[int], n: int) -> list[Any]:
        return getattr(self._fmu, f"get{family}")(vrs)

    def _put(self, family: str, vrs: list[int], values: list[Any]) -> None:
        getattr(self._fmu, f"set{family}")(vrs, values)

    def _typed(self, names: Sequence[str]) -> TypedAccess:
        return TypedAccess(slots(self._variables, self._vr, names), self._family, self._get, self._put)

    def _set_one(self, name: str, value: Any) -> None:
        """Set one variable; an array takes a (nested) list of all its elements, row-major."""
        v = self._variables[name]
        names, values = (element_names(name, v.shape), flatten(value)) if v.shape else ([name], [value])
        what = f"setting {name} = {clip(repr(value))}"
        self._guard(what, lambda: self._typed(names).write(values), variable=name)

    def _guard(self, what: str, call: Any, *args: Any, variable: str | None = None, **kwargs: Any) -> Any:
        """Run an FMPy call (which raises on an error status) and report failure as a SimulationError."""
        self._alive(what)
        try:
            return call(*args, **kwargs)
        except SimulationError:
            raise
        except Exception as exc:
            status = getattr(exc, "status", 3)
            if status == FATAL:
                self._fatal = True
            why = f"{what} failed: {clip(exc)}"
            raise SimulationError(self.name, self._t, why, variable, self.log_tail()) from None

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
        self._hot[:] = [ctypes.cast(f, ctypes.c_void_p).value for f in (self._set_real, self._get_real, self._do_step)]
        self._dll = dll
        self._component.value = fmu.component

    def _value_args(self, vrs: Any, count: ctypes.c_size_t, buf: Any) -> tuple:
        """Arguments of fmi2SetReal/GetReal after the instance; FMI 3.0 adds the number of values."""
        return (self._component, vrs, count, buf)

    def enter_initialization(self) -> None:
        self._guard("fmi2EnterInitializationMode", self._fmu.enterInitializationMode)

    def exit_initialization(self) -> None:
        self._guard("fmi2ExitInitializationMode", self._fmu.exitInitializationMode)

    FAST_CALLS = True  # the C path (fast_calls) for a plain binding, where it can be built

    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        self._in_names = list(inputs)
        for method in ("set_inputs", "get_outputs", "do_step"):
            self.__dict__.pop(method, None)
        self._calls = None
        self.typed_binding = not (is_plain(self._variables, inputs) and is_plain(self._variables, outputs))
        if self.typed_binding:
            self._in_access, self._out_access = self._typed(inputs), self._typed(outputs)
            self.set_inputs = self._set_typed  # type: ignore[method-assign]
            self.get_outputs = self._get_typed  # type: ignore[method-assign]
            return
        self._n_in = len(inputs)
        self._in_vr = (fmi2ValueReference * self._n_in)(*(self._vr[n] for n in inputs))
        self._in_buf = (fmi2Real * self._n_in)()
        self._in_count = ctypes.c_size_t(self._n_in)
        self._out_vr = (fmi2ValueReference * len(outputs))(*(self._vr[n] for n in outputs))
        self._out_buf = (fmi2Real * len(outputs))()
        self._out_count = ctypes.c_size_t(len(outputs))
        # A list is what the master stores and checks: from a ctypes array element by element it
        # costs ~1 us per 9 values, through list() of a memoryview 0.3 us (its tolist() takes 1 us).
        self._out_view = memoryview(self._out_buf).cast("B").cast("d")
        # One prepared tuple per call: f(*args) is cheaper than loading four attributes.
        self._set_args = self._value_args(self._in_vr, self._in_count, self._in_buf)
        self._get_args = self._value_args(self._out_vr, self._out_count, self._out_buf)
        self._bind_calls()

    def _bind_calls(self) -> None:
        """The C path for the plain binding: the same calls on the same arrays, without ctypes.

        Only for the classes that declare FAST_CALLS (this one and FMU3Slave: the C code does what
        their hot methods do); what it cannot do itself (an FMU not yet instantiated, values that are
        not numbers, a failed call) it hands to those methods."""
        own = "FAST_CALLS" in type(self).__dict__  # a subclass with hot methods of its own declares none
        mod = fast_calls.module() if self.FAST_CALLS and own else None
        if mod is None:
            return
        cls = type(self)
        fmi3: Any = getattr(self, "_flags", None)  # FMU3Slave's out-arguments of fmi3DoStep
        last_time: Any = getattr(self, "_last_time", None)
        self._calls = calls = mod.Calls(
            self,
            fmi3 is not None,
            ctypes.addressof(self._component),
            *(ctypes.addressof(self._hot) + i * ctypes.sizeof(ctypes.c_void_p) for i in range(3)),
            ctypes.addressof(self._in_vr),
            ctypes.addressof(self._in_buf),
            self._n_in,
            ctypes.addressof(self._out_vr),
            ctypes.addressof(self._out_buf),
            len(self._out_buf),
            *(ctypes.addressof(flag) for flag in fmi3) if fmi3 is not None else (0, 0, 0),
            ctypes.addressof(last_time) if last_time is not None else 0,
            cls.set_inputs.__get__(self),
            cls.get_outputs.__get__(self),
            cls.do_step.__get__(self),
        )
        self.set_inputs, self.get_outputs, self.do_step = calls.set, calls.get, calls.step  # type: ignore[method-assign]

    def busy_call(self) -> str | None:
        """The hot method whose FMU call runs now (or that an interrupt came out of), on the C path."""
        return self._calls.call() if self._calls is not None else None

    def set_inputs(self, values: Sequence[float]) -> None:
        if self._n_in:
            self._in_buf[:] = values
            status = self._set_real(*self._set_args)
            if status > 1:
                self._inputs_failed(status)

    def get_outputs(self) -> Sequence[float]:
        status = self._get_real(*self._get_args)
        if status > 1:
            self._outputs_failed(status)
        return list(self._out_view)

    def _inputs_failed(self, status: int) -> None:
        """Raise the error for a setter of the bound inputs that returned ``status`` (also the native loop's)."""
        self._check(status, f"{self.HOT_FUNCTIONS[0]} of the inputs", ", ".join(self._in_names))

    def _outputs_failed(self, status: int) -> None:
        """Raise the error for a getter of the bound outputs that returned ``status`` (also the native loop's)."""
        self._check(status, f"{self.HOT_FUNCTIONS[1]} of the outputs")

    def _set_typed(self, values: Sequence[Any]) -> None:
        if self._in_names:
            self._guard("setting the inputs", self._in_access.write, values, variable=", ".join(self._in_names))

    def _get_typed(self) -> Sequence[Any]:
        return self._guard("reading the outputs", self._out_access.read)

    def do_step(self, t: float, h: float) -> None:
        self._t_arg.value = t
        self._h_arg.value = h
        status = self._do_step(*self._step_args)
        if status > 1:
            self._t = t
            self._step_failed(status, t, h)
        self._t = t + h  # the current communication point, for errors raised before the next step

    def _step_failed(self, status: int, t: float, h: float) -> None:
        """Raise what a step from t that returned ``status`` means: StopRequested or SimulationError."""
        what = f"{self.HOT_FUNCTIONS[2]}(t = {t!r}, h = {h!r})"
        if status == 2:  # Discard: ended on request, or a step it could not complete
            refused = self._stop_refused()
            if refused is None:
                reached = self._last_successful_time(t)
                raise StopRequested(self.name, reached, "the FMU asked to terminate the simulation (fmi2Terminated)")
            raise self._fail(status, f"{what} could not complete the step and {refused}; it")
        raise self._fail(status, what)

    def _stop_refused(self) -> str | None:
        """Why a Discard of fmi2DoStep is no confirmed stop request (None: it is one)."""
        if str(self._md.generationTool or "").startswith("PythonFMU"):
            return (
                "did not ask to terminate (a PythonFMU FMI 2.0 FMU, which answers fmi2Terminated = true after "
                "every failed do_step)"
            )
        answer, terminated = self._terminated_status()
        if answer > 1:
            label = STATUS.get(answer, answer)
            return f"did not confirm a stop request (fmi2GetBooleanStatus(fmi2Terminated) returned {label})"
        if not terminated:
            return "did not ask to terminate"
        return None

    def _terminated_status(self) -> tuple[int, bool]:
        """fmi2GetBooleanStatus(fmi2Terminated): its status and the flag (false unless the FMU sets it)."""
        flag = ctypes.c_int(0)
        query = self._dll.fmi2GetBooleanStatus
        query.restype = ctypes.c_int
        return query(self._component, _FMI2_TERMINATED, ctypes.byref(flag)), bool(flag.value)

    def _last_successful_time(self, t: float) -> float:
        """fmi2LastSuccessfulTime, or ``t`` when the FMU does not give it."""
        reached = ctypes.c_double(t)
        query = self._dll.fmi2GetRealStatus
        query.restype = ctypes.c_int
        return reached.value if query(self._component, _FMI2_LAST_SUCCESSFUL_TIME, ctypes.byref(reached)) <= 1 else t

    def set_parameter(self, name: str, value: Any) -> None:
        self._set_one(name, value)

    def terminate(self) -> None:
        if self._fmu is not None and not self._fatal:
            try:
                self._fmu.terminate()
            except Exception:  # a failed FMU may refuse; the run's own error is what matters
                pass

    def close(self) -> None:
        """Free the instance, unload the library, remove the extraction folder (not after Fatal)."""
        if self._fatal:
            if self._fmu is not None:
                _NEVER_UNLOADED.append(self._fmu)
            archive.keep(self._unzipdir)
            self._fmu = None
            return
        if self._fmu is not None:
            try:
                self._fmu.freeInstance()
            except Exception:
                pass
            self._fmu = None
        archive.release(self._unzipdir)
