"""A Model Exchange FMU as a co-simulation slave: integrated between communication points.

Over each step from t to t + h (inputs held, continuous) the FMU's states are integrated by CVODE
(FMPy's SUNDIALS binding, BDF with a dense linear solver), with the events the standard defines:
time events (the FMU's next event time), state events (roots of its event indicators, located by
CVODE) and step events (completedIntegratorStep). At each event the FMU goes through event mode
and its discrete states are updated until it needs no further iteration, then integration restarts.
A change of a discrete input is an event at the communication point where it is set. A stop request
in event iteration ends the run normally (:class:`~orchestrator.errors.StopRequested`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from fmpy.fmi2 import FMU2Model
from fmpy.fmi3 import FMU3Model

from orchestrator.errors import SimulationError, StopRequested
from orchestrator.slaves.fmu.fmi2 import FMUSlave
from orchestrator.slaves.fmu.fmi3 import FMU3Slave


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)


class _HeldInputs:
    """What FMPy's solver expects of an input object: inputs are held by the master, so nothing."""

    def apply(self, time: float, continuous: bool = True, discrete: bool = True, after_event: bool = False) -> None:
        """Inputs are set by the master at communication points."""


class _Events(FMUSlave):
    """Event handling shared by the FMI 2.0 and 3.0 Model Exchange slaves.

    Listed before the FMU slave class in each subclass's bases, so that its methods come first.
    """

    tolerance: float
    max_step: float | None
    _exit_name: str
    _update_name: str
    _time: float  # the FMU's time, set from exit_initialization on
    _next_event: float

    def __init__(
        self, name: str, path: Any, logging: bool = False, tolerance: float = 1e-6, max_step: float | None = None
    ) -> None:
        super().__init__(name, path, logging)  # the FMU slave class that follows this one in the subclass
        self.tolerance = tolerance
        self.max_step = max_step
        self.event_times: list[float] = []
        self._solver: Any = None
        self._discrete_inputs: list[int] = []
        self._previous_inputs: list[Any] | None = None

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        self._previous_inputs = None
        self.event_times = []
        super().setup(t0, values)

    def _check_interface(self) -> None:
        if self._md.modelExchange is None:
            raise SimulationError(self.name, 0.0, f"{self.path} has no Model Exchange interface")

    def _identifier(self) -> str:
        return self._md.modelExchange.modelIdentifier

    def _bind_hot_path(self, fmu: Any) -> None:  # no fmi*DoStep: values go through the typed calls
        pass

    def _derivatives(self, fmu: Any) -> Any:
        """The FMU's call that fills the state derivatives."""
        raise NotImplementedError

    def _update(self) -> tuple:
        """One event-iteration update of the discrete states."""
        raise NotImplementedError

    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        self._in_names = list(inputs)
        self._in_access, self._out_access = self._typed(inputs), self._typed(outputs)
        self._discrete_inputs = [i for i, n in enumerate(inputs) if self._variables[n].variability != "continuous"]
        self.set_inputs = self._set_inputs_me  # type: ignore[method-assign]
        self.get_outputs = self._get_typed  # type: ignore[method-assign]

    def exit_initialization(self) -> None:
        self._guard(self._exit_name, self._fmu.exitInitializationMode)
        self._time = self._t
        self._iterate_events(initial=True)
        self._guard("enterContinuousTimeMode", self._fmu.enterContinuousTimeMode)
        self._start_solver()

    def _start_solver(self) -> None:
        from fmpy.sundials import CVodeSolver

        md = self._md
        nx, nz = md.numberOfContinuousStates, md.numberOfEventIndicators
        fmu = self._fmu
        self._solver = CVodeSolver(
            nx=nx,
            nz=nz,
            get_x=fmu.getContinuousStates,
            set_x=fmu.setContinuousStates,
            get_dx=self._derivatives(fmu),
            get_z=fmu.getEventIndicators,
            get_nominals=fmu.getNominalsOfContinuousStates,
            set_time=fmu.setTime,
            input=_HeldInputs(),
            startTime=self._time,
            maxStep=self.max_step if self.max_step else math.inf,
            relativeTolerance=self.tolerance,
        )

    def _set_inputs_me(self, values: Sequence[Any]) -> None:
        if not self._in_names:
            return
        previous, self._previous_inputs = self._previous_inputs, list(values)
        if previous is None or list(values) == previous:
            self._set_typed(values)
            return
        if any(values[i] != previous[i] for i in self._discrete_inputs):  # only in event mode
            self._guard("enterEventMode", self._fmu.enterEventMode)
            self._set_typed(values)
            self._iterate_events()
            self._guard("enterContinuousTimeMode", self._fmu.enterContinuousTimeMode)
            self.event_times.append(self._time)
        else:
            self._set_typed(values)
        # Inputs are held over each step, so the derivatives jump here: the integrator restarts
        # rather than extrapolate its history across the jump.
        self._solver.reset(self._time)

    def _iterate_events(self, initial: bool = False) -> None:
        """Update discrete states until the FMU needs no further iteration."""
        while True:
            needed, terminate, _, _, defined, next_time = self._guard(self._update_name, self._update)
            if terminate:
                raise StopRequested(self.name, self._time, "the FMU asked to terminate in event iteration")
            if not needed:
                break
        self._next_event = next_time if defined else math.inf

    def do_step(self, t: float, h: float) -> None:
        end = t + h
        time = self._time
        needs_step_call = bool(getattr(self._md.modelExchange, "needsCompletedIntegratorStep", True))
        while time < end and not _close(time, end):
            target = min(end, self._next_event)
            try:
                state_event, _, time = self._solver.step(time, target)
            except RuntimeError as exc:  # CVODE failed (tolerance unreachable, error test)
                self._t = time
                raise SimulationError(self.name, time, f"the integrator failed: {exc}", log=self.log_tail()) from None
            self._guard("setTime", self._fmu.setTime, time)
            step_event = False
            if needs_step_call:
                step_event, terminate = self._guard("completedIntegratorStep", self._fmu.completedIntegratorStep)
                if terminate:
                    self._time = self._t = time
                    raise StopRequested(self.name, time, "the FMU asked to terminate (completedIntegratorStep)")
            time_event = _close(time, self._next_event)
            if state_event or step_event or time_event:
                self._time = self._t = time
                self._guard("enterEventMode", self._fmu.enterEventMode)
                self._iterate_events()
                self._guard("enterContinuousTimeMode", self._fmu.enterContinuousTimeMode)
                self._solver.reset(time)
                self.event_times.append(time)
        self._time = end  # exactly the communication point (the solver stops there within 1e-12)
        self._guard("setTime", self._fmu.setTime, end)
        self._t = end

    def report(self) -> dict[str, dict[str, float]]:
        return {"model_exchange": {f"{self.name}.events": float(len(self.event_times))}}

    def terminate(self) -> None:
        self._solver = None
        super().terminate()


class ModelExchangeSlave(_Events, FMUSlave):
    """An FMI 2.0 Model Exchange FMU integrated as a slave.

    Parameters
    ----------
    name, path, logging
        As for :class:`~orchestrator.slaves.fmu.fmi2.FMUSlave`.
    tolerance : float
        Relative tolerance of the integrator (absolute: tolerance times each state's nominal).
    max_step : float, optional
        Largest internal step of the integrator (s); none: no limit.
    """

    FMPY_CLASS = FMU2Model
    _exit_name, _update_name = "fmi2ExitInitializationMode", "fmi2NewDiscreteStates"

    def _derivatives(self, fmu: Any) -> Any:
        return fmu.getDerivatives

    def _update(self) -> tuple:
        return self._fmu.newDiscreteStates()


class ModelExchange3Slave(_Events, FMU3Slave):
    """An FMI 3.0 Model Exchange FMU integrated as a slave (parameters as :class:`ModelExchangeSlave`)."""

    FMPY_CLASS = FMU3Model
    _exit_name, _update_name = "fmi3ExitInitializationMode", "fmi3UpdateDiscreteStates"

    def _derivatives(self, fmu: Any) -> Any:
        return fmu.getContinuousStateDerivatives

    def _update(self) -> tuple:
        return self._fmu.updateDiscreteStates()
