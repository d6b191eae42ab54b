"""Python co-simulation slaves: a base class and the loader for ``package.module:Class`` paths.

A Python slave declares its variables and parameters as class attributes and implements three
hooks, in the (t, x, u, params) spirit of python-control: the slave keeps x itself.

- :meth:`PythonSlave.configure` derives constants from the parameters (also after an event changes one);
- :meth:`PythonSlave.output` returns every output at t from the state and the inputs u at t;
- :meth:`PythonSlave.update` advances the state from t to t + h with u held.
"""

from __future__ import annotations

import importlib
import inspect
import math
import re
from abc import abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

from orchestrator.engine.slave import Slave, Variable
from orchestrator.errors import SlaveClassError, clip, shown

REQUIRED = object()
"""Default of a parameter that the scenario must give."""


@dataclass(frozen=True)
class Param:
    """Declaration of a Python slave parameter.

    Parameters
    ----------
    default : Any
        Value when the scenario gives none; :data:`REQUIRED` if it must give one.
    doc : str
        What the parameter means, with its unit.
    kind : str
        ``float``, ``int``, ``bool``, ``str``, ``floats`` (a list of numbers) or ``any``.
    gt, ge, lt, le : float, optional
        Bounds for numbers (each element for ``floats``).
    choices : tuple, optional
        Allowed values for ``str``.
    """

    default: Any
    doc: str = ""
    kind: str = "float"
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    choices: tuple[str, ...] | None = None

    def check(self, value: Any) -> str | None:
        """None if ``value`` is acceptable, else what was expected and what was found."""
        if self.kind == "any":
            return None
        if self.kind == "str":
            if not isinstance(value, str):
                return f"expected a string, found {type(value).__name__} {value!r}"
            if self.choices and value not in self.choices:
                return f"expected one of {', '.join(self.choices)}, found {value!r}"
            return None
        if self.kind == "bool":
            return None if isinstance(value, bool) else f"expected true or false, found {value!r}"
        if self.kind == "floats":
            if not isinstance(value, list | tuple) or not value:
                return f"expected a non-empty list of numbers, found {value!r}"
            for item in value:
                problem = self._check_number(item, "float")
                if problem:
                    return f"element {item!r}: {problem}"
            return None
        return self._check_number(value, self.kind)

    def _check_number(self, value: Any, kind: str) -> str | None:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return f"expected a number, found {type(value).__name__} {value!r}"
        if kind == "int" and not isinstance(value, int):
            return f"expected an integer, found {value!r}"
        if not math.isfinite(value):
            return f"expected a finite number, found {value!r}"
        for bound, op, ok in (
            (self.gt, ">", lambda b: value > b),
            (self.ge, ">=", lambda b: value >= b),
            (self.lt, "<", lambda b: value < b),
            (self.le, "<=", lambda b: value <= b),
        ):
            if bound is not None and not ok(bound):
                return f"expected a value {op} {bound:g}, found {value!r}"
        return None


@dataclass(frozen=True)
class Feed:
    """What feeds an input, as a Python slave may learn it at validation (:meth:`PythonSlave.scenario_values`).

    Attributes
    ----------
    source : str
        ``slave.variable`` of the source.
    gain, offset : float
        The connection's gain and offset.
    bound : float or None
        The largest magnitude the source can take, when slfm knows it (a signal: a constant, step,
        ramp, sine or table), gain and offset applied; None otherwise.
    """

    source: str
    gain: float
    offset: float
    bound: float | None


class ScenarioView(Protocol):
    """The part of a scenario a Python slave may look at while it is validated."""

    def feed(self, endpoint: str) -> Feed | None:
        """What is connected to ``slave.input`` (None: nothing)."""


def _start(v: Variable) -> Any:
    """An input's value before anything is connected to it: its start, else zero of its type."""
    if v.start is not None:
        return v.start
    return {"String": "", "Binary": b"", "Boolean": False}.get(v.type, 0.0)


class PythonSlave(Slave):
    """Base class of Python co-simulation slaves.

    Subclasses set ``INPUTS``, ``OUTPUTS`` (tuples of :class:`Variable`) and ``PARAMETERS``
    (name to :class:`Param`), and implement :meth:`output` and, if they have state, :meth:`update`.
    """

    INPUTS: ClassVar[tuple[Variable, ...]] = ()
    OUTPUTS: ClassVar[tuple[Variable, ...]] = ()
    PARAMETERS: ClassVar[dict[str, Param]] = {}

    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.params: dict[str, Any] = {}
        self._now = [0.0]  # the time its outputs are for; a master shares its own clock (set_clock)
        self._u = [_start(v) for v in self.INPUTS]
        self._in_pos: list[int] = []
        self._out_pos: list[int] = []
        self._all_inputs = True
        self._all_outputs = True

    # ------------------------------------------------------------------ declared interface
    @classmethod
    def declared_variables(cls) -> dict[str, Variable]:
        """Inputs, outputs and parameters by name (parameters as ``causality="parameter"``)."""
        out = {v.name: v for v in (*cls.INPUTS, *cls.OUTPUTS)}
        for name, spec in cls.PARAMETERS.items():
            out[name] = Variable(name, "parameter", description=spec.doc)
        return out

    @classmethod
    def check_parameters(cls, params: Mapping[str, Any]) -> list[tuple[str, str]]:
        """Problems with a complete parameter set (see :meth:`with_defaults`), as (name, message) pairs.

        The base checks each value against its :class:`Param`; subclasses add conditions that
        involve several parameters, call ``super()`` first and return early if it found problems.
        """
        problems = []
        for name, spec in cls.PARAMETERS.items():
            value = params[name]
            if value is REQUIRED:
                problems.append((name, "is required"))
                continue
            problem = spec.check(value)
            if problem:
                problems.append((name, problem))
        return problems

    @classmethod
    def scenario_values(
        cls, name: str, params: Mapping[str, Any], given: frozenset[str], view: ScenarioView
    ) -> tuple[dict[str, Any], list[tuple[str, str]]]:
        """Parameter values that follow from the rest of the scenario, and problems with it.

        Called at validation, after the connections are known, with the complete parameter set
        (``given``: the names the scenario gave). A derived value never replaces a given one. The
        base derives nothing.

        Returns
        -------
        tuple
            ({name: value}, [(parameter, message), ...])
        """
        return {}, []

    @classmethod
    def with_defaults(cls, given: Mapping[str, Any]) -> dict[str, Any]:
        """Every declared parameter: the given value, else the default (unknown names dropped)."""
        return {name: given.get(name, spec.default) for name, spec in cls.PARAMETERS.items()}

    @classmethod
    def resolve_parameters(cls, given: Mapping[str, Any]) -> dict[str, Any]:
        """Defaults completed with ``given``; raises ValueError listing every problem."""
        unknown = sorted(set(given) - set(cls.PARAMETERS))
        if unknown:
            raise ValueError(f"{cls.__name__} has no parameter {', '.join(unknown)}")
        params = cls.with_defaults(given)
        problems = cls.check_parameters(params)
        if problems:
            raise ValueError("; ".join(f"{name}: {msg}" for name, msg in problems))
        return params

    # ------------------------------------------------------------------ hooks for subclasses
    def configure(self, params: Mapping[str, Any]) -> None:
        """Derive constants from the parameters; called at setup and after a parameter change."""

    def initialize(self, t0: float) -> None:
        """Reset the state to its initial value at t0."""

    @abstractmethod
    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        """Every output at t, in ``OUTPUTS`` order, from the state and the inputs u at t."""

    def update(self, t: float, h: float, u: Sequence[float]) -> None:
        """Advance the state from t to t + h with the inputs u held."""

    # ------------------------------------------------------------------ Slave interface
    def variables(self) -> Mapping[str, Variable]:
        return self.declared_variables()

    @property
    def t(self) -> float:
        """The time of the communication point the slave is at."""
        return self._now[0]

    def set_clock(self, now: list[float]) -> None:
        self._now = now  # the master's t0 + k h itself, never an accumulated sum

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        starts = {v.name for v in self.INPUTS}
        given = {k: v for k, v in values.items() if k not in starts}
        self.params = self.resolve_parameters(given)
        self._u = [values.get(v.name, _start(v)) for v in self.INPUTS]
        self._now[0] = t0
        self.configure(self.params)
        self.initialize(t0)

    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        in_index = {v.name: i for i, v in enumerate(self.INPUTS)}
        out_index = {v.name: i for i, v in enumerate(self.OUTPUTS)}
        self._in_pos = [in_index[n] for n in inputs]
        self._out_pos = [out_index[n] for n in outputs]
        self._all_inputs = self._in_pos == list(range(len(self.INPUTS)))
        self._all_outputs = self._out_pos == list(range(len(self.OUTPUTS)))

    def set_inputs(self, values: Sequence[float]) -> None:
        if self._all_inputs:
            self._u[:] = values
        else:
            u = self._u
            for pos, value in zip(self._in_pos, values):
                u[pos] = value

    def get_outputs(self) -> Sequence[float]:
        y = self.output(self._now[0], self._u)
        if self._all_outputs:
            return y
        return [y[i] for i in self._out_pos]

    def do_step(self, t: float, h: float) -> None:
        self.update(t, h, self._u)
        # The time it stepped to, for a slave driven without a master; under one, the master sets
        # its clock to t0 + k h before anything is read again.
        self._now[0] = t + h

    def set_parameter(self, name: str, value: Any) -> None:
        spec = self.PARAMETERS.get(name)
        if spec is None:
            raise ValueError(f"{type(self).__name__} has no parameter {name!r}")
        params = {**self.params, name: value}
        problems = self.check_parameters(params)
        if problems:
            raise ValueError("; ".join(f"{n}: {m}" for n, m in problems))
        self.params = params
        self.configure(params)


_CLASS_PATH = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*$")


def check_class_path(path: object) -> None:
    """Raise :class:`SlaveClassError` unless ``path`` has the form ``package.module:Class`` (nothing imported)."""
    if not isinstance(path, str) or not _CLASS_PATH.match(path):
        raise SlaveClassError(
            f"expected 'package.module:Class' (dotted Python names, no relative import), found {shown(path)}"
        )


def load_slave_class(path: str) -> type[PythonSlave]:
    """Import the class named by ``package.module:Class``.

    Importing runs the module's code, as running a script does: a scenario runs the code it names
    (``slfm validate --no-import`` checks a scenario without importing anything).

    Raises
    ------
    SlaveClassError
        With what was expected and what was found: not of the form ``package.module:Class``
        (relative and empty names included), a module that cannot be imported (missing, a syntax
        error, an exception while it is imported), no such class, or a class that is not a
        concrete :class:`PythonSlave`.
    """
    check_class_path(path)
    module_name, class_name = path.split(":")
    try:
        module = importlib.import_module(module_name)
    except SyntaxError as exc:
        where = f"{exc.filename}:{exc.lineno}" if exc.filename else module_name
        why = f"{where}: syntax error: {clip(exc.msg)}"
        raise SlaveClassError(f"cannot import module {shown(module_name)}: {why}") from None
    except ImportError as exc:
        raise SlaveClassError(f"cannot import module {shown(module_name)}: {clip(exc)}") from None
    except (Exception, SystemExit) as exc:  # the module's own code failed while it was imported
        raise SlaveClassError(
            f"cannot import module {shown(module_name)}: importing it raised {type(exc).__name__}: {clip(exc)}"
        ) from None
    cls = getattr(module, class_name, None)
    if cls is None:
        names = [n for n, v in vars(module).items() if isinstance(v, type) and issubclass(v, PythonSlave)]
        hint = f" (it has {', '.join(sorted(names)[:20])})" if names else ""
        raise SlaveClassError(f"module {shown(module_name)} has no class {shown(class_name)}{hint}")
    if not (isinstance(cls, type) and issubclass(cls, PythonSlave)):
        raise SlaveClassError(f"{path} is not a subclass of orchestrator.slaves.python.PythonSlave")
    if inspect.isabstract(cls):
        missing = ", ".join(sorted(cls.__abstractmethods__))
        raise SlaveClassError(f"{path} is abstract: it does not implement {missing}()")
    return cls
