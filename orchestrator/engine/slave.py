"""The one interface every co-simulation slave implements: FMUs, Python slaves, the hardware bridge.

The lifecycle mirrors FMI 2.0 co-simulation::

    setup(t0, values) -> enter_initialization() -> [set_inputs] -> exit_initialization()
    -> loop { set_inputs(u_k); y_k = get_outputs(); do_step(t_k, h) } -> terminate()

Before the loop, :meth:`Slave.bind` fixes which inputs the master will set and which outputs it
reads, in which order, so the hot path passes plain sequences and no names.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

from orchestrator.engine.types import canonical


@dataclass(frozen=True)
class Variable:
    """A variable a slave declares.

    Parameters
    ----------
    name : str
        Name used in scenarios (``slave.name``).
    causality : {"input", "output", "parameter"}
        Role of the variable.
    unit : str, optional
        Unit string; connections between two variables with units must agree.
    type : str
        FMI 3.0's type name (``Float64``, ``Int32``, ``Boolean``, ``String``, ...; see
        orchestrator.engine.types; FMI 2.0's ``Real`` and ``Integer`` are accepted for Float64 and Int32).
        Connections join equal types or widen; narrowing needs a conversion.
    start : object, optional
        Start value.
    feedthrough : bool
        Outputs only: True if the value at t depends on the inputs set at the same t.
        Decides the evaluation order; an output that is False may be read before its inputs are set.
    dependencies_declared : bool
        Outputs only: False when ``feedthrough`` is assumed, not declared (an FMU output without a
        dependency list); a loop made only of such outputs is run as Jacobi runs it.
    description : str
        Free text for ``slfm info`` and error messages.
    variability : str, optional
        FMI's: ``constant``, ``fixed``, ``tunable``, ``discrete`` or ``continuous`` (None: not declared).
    initial : str, optional
        FMI's: ``exact``, ``approx`` or ``calculated`` (None: not declared).
    shape : tuple of int
        An array's dimensions (empty for a scalar). Its elements are declared too, as ``name[i]`` or
        ``name[i,j]`` (1-based, FMI's structured names), each with ``element_of`` set.
    element_of : tuple of (str, int), optional
        For an array element: the array's name and the element's position in it (0-based, row-major).
    """

    name: str
    causality: str
    unit: str | None = None
    type: str = "Float64"
    start: object = None
    feedthrough: bool = False
    dependencies_declared: bool = True
    description: str = ""
    variability: str | None = None
    initial: str | None = None
    shape: tuple[int, ...] = ()
    element_of: tuple[str, int] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "type", canonical(self.type))


class Slave(ABC):
    """Base of every co-simulation slave; the master cannot tell implementations apart."""

    REPORTS: ClassVar[tuple[str, ...]] = ()
    """``group.key`` entries of :meth:`report` that studies tabulate (sweep.csv columns)."""

    EXACT_OUTPUTS: ClassVar[bool] = False
    """True if :meth:`get_outputs` always returns exactly the bound outputs as numbers of their types
    (an FMU, the hardware bridge); the master then skips counting and type-checking them."""

    def __init__(self, name: str) -> None:
        self.name = name

    @abstractmethod
    def variables(self) -> Mapping[str, Variable]:
        """Every variable the slave offers, by name."""

    @abstractmethod
    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        """Instantiate, and apply parameter and start values, before initialization."""

    def set_clock(self, now: list[float]) -> None:
        """The master's clock, before :meth:`setup`: ``now[0]`` is t0 + k h at every communication
        point (the master updates it). A slave that needs the time reads it there."""

    def enter_initialization(self) -> None:
        """Enter initialization mode; inputs set from here on are the initial inputs."""

    def exit_initialization(self) -> None:
        """Leave initialization mode; outputs are now valid at t0."""

    @abstractmethod
    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        """Fix the order of the values passed to :meth:`set_inputs` and returned by :meth:`get_outputs`."""

    @abstractmethod
    def set_inputs(self, values: Sequence[float]) -> None:
        """Set the bound inputs, in bind order, valid from the current communication point."""

    @abstractmethod
    def get_outputs(self) -> Sequence[float]:
        """Values of the bound outputs at the current communication point, in bind order."""

    @abstractmethod
    def do_step(self, t: float, h: float) -> None:
        """Advance from t to t + h with the inputs held.

        Raises StopRequested when the slave ends the simulation (FMI's terminate request), with the time
        it reached; SimulationError when it fails.
        """

    def set_parameter(self, name: str, value: float) -> None:
        """Change a parameter during the run (scenario events)."""
        raise ValueError(f"slave {self.name!r} does not support changing parameter {name!r} during a run")

    def tick_clock(self, name: str) -> None:
        """Tick the triggered input clock ``name`` at the current communication point (scenario events)."""
        raise ValueError(f"slave {self.name!r} has no input clock {name!r}")

    def clock_ticks(self) -> dict[str, list[float]]:
        """The time of every tick of each of the slave's clocks in this run (FMI 3.0 clocks), by name."""
        return {}

    def finish(self, t: float) -> None:
        """The run reached its last point ``t``: raise SimulationError if its result cannot be trusted
        (a hardware bridge that never received a measurement). Called before :meth:`terminate`."""

    def terminate(self) -> None:
        """End the run; called once, also after a failure. Must not raise for a slave that failed."""

    @property
    def broken(self) -> bool:
        """True once the slave cannot run again (a sandboxed FMU whose process died): sweeps that
        reuse slaves between runs make a new one instead."""
        return False

    def close(self) -> None:
        """Release what the slave holds (an FMU instance and its library, a socket) once no run will
        follow; after :meth:`terminate`. Must not raise."""

    def report(self) -> dict[str, dict[str, float]]:
        """Numbers the slave computed for the run's metrics, grouped (for example ``{"bounds": {...}}``)."""
        return {}

    def log_tail(self) -> list[str]:
        """The slave's most recent log lines, for error messages."""
        return []

    def busy_call(self) -> str | None:
        """The name of the hot method (``do_step``, ...) running now in C code of the slave's own,
        with no Python frame to show it (read from another thread); None for most slaves."""
        return None
