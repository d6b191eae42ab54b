"""The fixed-step co-simulation master.

Time is ``t_k = t0 + k h`` from the integer tick k, never accumulated. At each tick:

1. ``before_tick`` hooks run (scenario events, real-time pacing);
2. the active slaves are evaluated at t_k. Gauss-Seidel (default): first every output without
   direct feedthrough is read (it is already valid at t_k: it comes from the slave's last step);
   then, in dependency order, each slave gets its inputs from the values known at t_k, and its
   feedthrough outputs are read. Jacobi: every active slave's outputs are read first, then every
   input is set from them, so feedthrough outputs reach their consumers one tick late;
3. ``after_tick`` observers see every value at t_k (recording, progress);
4. every active slave steps from t_k to t_k + m h (m is its step multiple).

A slave with step multiple m is active at ticks that are multiples of m and holds its outputs in
between. A delayed connection carries its source's value from tick k - 1 (its initial value at k = 0).
Under Gauss-Seidel, a loop made only of FMU outputs without declared dependencies is run as Jacobi
runs it (orchestrator.engine.graph.loop_breaks): those connections carry the value their source held
at the start of the tick, before its inputs were set.
docs/exchange-semantics.md has the timing diagram.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, TypedDict

from orchestrator.engine.graph import Connection, plan_order
from orchestrator.engine.slave import Slave, Variable
from orchestrator.engine.slots import slot_getter
from orchestrator.engine.types import is_number
from orchestrator.errors import InternalError, SimulationError, SlfmError, StopRequested, WriteError, clip, shown

ALGORITHMS = ("gauss-seidel", "jacobi")

OutputHook = Callable[[float, list], None]
_isfinite = math.isfinite


def _in_life(name: str, t: float, what: str, call: Callable[..., object], *args: Any) -> None:
    """Run one call of a slave's life; an exception of its code becomes a SimulationError naming it."""
    try:
        call(*args)
    except SlfmError:
        raise
    except Exception as exc:
        raise SimulationError(name, t, f"{what} failed: {type(exc).__name__}: {clip(exc)}") from exc


def bound_outputs(
    variables: Mapping[str, Mapping[str, Variable]], connections: Sequence[Connection], record: Sequence[str]
) -> dict[str, list[str]]:
    """Per slave, the outputs the master reads: connected ones, then recorded ones."""
    outputs: dict[str, list[str]] = {n: [] for n in variables}
    for c in connections:
        if c.src_var not in outputs[c.src]:
            outputs[c.src].append(c.src_var)
    for name in record:
        slave, var = name.split(".", 1)
        if variables[slave][var].causality == "output" and var not in outputs[slave]:
            outputs[slave].append(var)
    return outputs


class ExchangePlan(TypedDict):
    """What :func:`exchange_plan` returns (its docstring says what each entry means)."""

    algorithm: str
    step: float
    read_first: list[str]
    evaluation_order: list[str]
    step_multiples: dict[str, int]
    delayed: list[str]
    as_jacobi: list[str]


def exchange_plan(
    variables: Mapping[str, Mapping[str, Variable]],
    connections: Sequence[Connection],
    h: float,
    multiples: Mapping[str, int],
    algorithm: str = "gauss-seidel",
    record: Sequence[str] = (),
) -> ExchangePlan:
    """What a master for these slaves would do at each tick, from their declared variables alone.

    Returns
    -------
    dict
        ``algorithm``, ``step``, ``read_first`` (slaves whose outputs without feedthrough are read
        before anything is set), ``evaluation_order``, ``step_multiples`` (those other than 1) and
        ``delayed`` (each delayed connection with its initial value) and ``as_jacobi`` (the
        connections of loops of undeclared dependencies, run as Jacobi runs them).
    """
    names = list(variables)
    gauss_seidel = algorithm == "gauss-seidel"
    order, broken = plan_order(names, variables, connections) if gauss_seidel else (names, [])
    outputs = bound_outputs(variables, connections, record)
    sources = {c.src for c in broken}
    read_first = [n for n in order if n in sources or any(not variables[n][v].feedthrough for v in outputs[n])]
    return {
        "algorithm": algorithm,
        "step": h,
        "read_first": read_first if gauss_seidel else [],
        "evaluation_order": order,
        "step_multiples": {n: m for n, m in multiples.items() if m != 1},
        "delayed": [f"{c} (initial {c.initial!r})" for c in connections if c.delayed],
        "as_jacobi": [str(c) for c in broken],
    }


@dataclass
class _Stage:
    """One slave's precomputed part of the tick."""

    name: str
    slave: Slave
    multiple: int
    in_slots: list[tuple[int, int]]  # (position among the inputs, slot) of the recorded inputs
    # Per input: (index into values or delayed, gain, offset, from_delayed, type conversion or None)
    sources: list[tuple[int, float, float, bool, Callable[[Any], Any] | None]]
    plain: bool  # every input is an undelayed copy with gain 1, offset 0 and no conversion
    in_names: list[str]  # the connected inputs, in the order of sources
    plain_sources: list[int]
    out_start: int
    out_end: int
    out_names: list[str]
    pre_read: bool  # has outputs without feedthrough: read at the start of the tick
    post_read: bool  # has feedthrough outputs: read again after its inputs are set
    gather: Callable[[list], Sequence[float]]  # the values list -> this slave's inputs
    set_inputs: Callable[[Sequence[float]], None]  # the slave's own bound methods, looked up once
    get_outputs: Callable[[], Sequence[float]]
    read: Callable[[_Stage, float], None]  # the master's _read or _read_checked for this slave
    numeric: list[int]  # positions of its numeric outputs (the others are strings or bytes)
    n_out: int  # number of bound outputs
    output_hooks: list[OutputHook] = field(default_factory=list)


class Master:
    """Steps a set of slaves at a fixed communication interval.

    Parameters
    ----------
    slaves : mapping of str to Slave
        The slaves, in scenario order (ties in the evaluation order follow it).
    connections : sequence of Connection
    h : float
        Base communication interval (s).
    t0 : float
        Start time (s).
    multiples : mapping of str to int, optional
        Step multiple per slave (default 1).
    algorithm : {"gauss-seidel", "jacobi"}
    record : sequence of str, optional
        Extra ``slave.variable`` names to keep in the value table although nothing is connected to them.
    """

    def __init__(
        self,
        slaves: Mapping[str, Slave],
        connections: Sequence[Connection],
        h: float,
        t0: float = 0.0,
        multiples: Mapping[str, int] | None = None,
        algorithm: str = "gauss-seidel",
        record: Sequence[str] = (),
    ) -> None:
        if algorithm not in ALGORITHMS:
            raise ValueError(f"algorithm must be one of {', '.join(ALGORITHMS)}, found {algorithm!r}")
        if not (h > 0.0 and math.isfinite(h)):
            raise ValueError(f"step size must be a finite value > 0, found {h!r}")
        self.slaves = dict(slaves)
        self.connections = list(connections)
        self.h = float(h)
        self.t0 = float(t0)
        self.algorithm = algorithm
        self.multiples = {n: int((multiples or {}).get(n, 1)) for n in self.slaves}
        variables = {n: s.variables() for n, s in self.slaves.items()}
        names = list(self.slaves)
        if algorithm == "gauss-seidel":
            self.order, self.as_jacobi = plan_order(names, variables, self.connections)
        else:
            self.order, self.as_jacobi = names, []
        self.delayed = [c for c in self.connections if c.delayed]
        self.before_tick: list[Callable[[int, float], None]] = []
        self.after_tick: list[Callable[[int, float, list], None]] = []
        self._record = list(record)
        self._layout(record)
        self.k = 0
        self.set_up: list[str] = []  # slaves whose setup succeeded, in order
        self.now = [self.t0]  # the clock slaves read: t_k of the point being evaluated

    # ------------------------------------------------------------------ set-up
    def _layout(self, record: Sequence[str]) -> None:
        """Assign every bound input and output a slot in one flat value list."""
        variables = {n: s.variables() for n, s in self.slaves.items()}
        outputs = bound_outputs(variables, self.connections, record)
        inputs: dict[str, list[str]] = {n: [] for n in self.slaves}
        for c in self.connections:
            if c.dst_var not in inputs[c.dst]:
                inputs[c.dst].append(c.dst_var)
        recorded_inputs: dict[str, list[str]] = {n: [] for n in self.slaves}
        for name in record:
            owner, var = name.split(".", 1)
            if variables[owner][var].causality == "input" and var not in recorded_inputs[owner]:
                recorded_inputs[owner].append(var)
                if var not in inputs[owner]:
                    inputs[owner].append(var)
        # Slots follow the record list where they can (slaves by first recorded variable, a slave's
        # variables in record order, unrecorded ones after), so the recorder copies one slice.
        rank = {name: i for i, name in enumerate(record)}

        def first(n: str, v: str) -> int:
            return rank.get(f"{n}.{v}", len(rank))

        for n in self.slaves:
            recorded_inputs[n].sort(key=functools.partial(first, n))
            outputs[n].sort(key=functools.partial(first, n))
        blocks = sorted(self.order, key=lambda n: min((first(n, v) for v in outputs[n]), default=len(rank)))
        # Only recorded inputs get a slot: an input is otherwise just a copy of its source.
        self.index: dict[str, int] = {}
        slot = 0
        for n in blocks:
            for v in (*recorded_inputs[n], *outputs[n]):
                self.index[f"{n}.{v}"] = slot
                slot += 1
        # A connection run as Jacobi reads its own slot, copied from the source's after the first reads.
        self._snapshots: list[tuple[int, int]] = []
        snapshot_of: dict[Connection, int] = {}
        for c in self.as_jacobi:
            snapshot_of[c] = slot
            self._snapshots.append((slot, self.index[f"{c.src}.{c.src_var}"]))
            slot += 1
        self.values: list[Any] = [0.0] * slot  # numbers, and strings or bytes of typed slaves
        # A recorded input nothing is connected to shows what it was set to: its start value until
        # initialize() gives it a value and an event changes it (set_value).
        connected_inputs = {(c.dst, c.dst_var) for c in self.connections}
        self._unconnected: dict[str, int] = {}
        self._starts: dict[int, Any] = {}
        for n, names in recorded_inputs.items():
            declared = self.slaves[n].variables()
            for v in names:
                if (n, v) not in connected_inputs:
                    at = self._unconnected[f"{n}.{v}"] = self.index[f"{n}.{v}"]
                    self._starts[at] = self.values[at] = declared[v].start or 0.0
        self.delayed_values = [c.initial for c in self.delayed]
        self._delayed_src = [self.index[f"{c.src}.{c.src_var}"] for c in self.delayed]
        by_dst = {(c.dst, c.dst_var): c for c in self.connections}
        self._stages: dict[str, _Stage] = {}
        for n in self.order:
            slave = self.slaves[n]
            declared = slave.variables()
            sources = []
            for v in inputs[n]:
                if (n, v) not in by_dst:  # recorded but unconnected input: keeps its start value
                    continue
                c = by_dst[(n, v)]
                conv = c.converter(variables[c.src][c.src_var].type, declared[v].type)
                if c.delayed:
                    sources.append((self.delayed.index(c), c.gain, c.offset, True, conv))
                else:
                    at = snapshot_of.get(c, self.index[f"{c.src}.{c.src_var}"])
                    sources.append((at, c.gain, c.offset, False, conv))
            connected = [v for v in inputs[n] if (n, v) in by_dst]
            in_slots = [(i, self.index[f"{n}.{v}"]) for i, v in enumerate(connected) if v in recorded_inputs[n]]
            plain = all(g == 1.0 and o == 0.0 and not d and f is None for _, g, o, d, f in sources)
            outs = outputs[n]
            feedthrough = [declared[v].feedthrough for v in outs]
            start = self.index[f"{n}.{outs[0]}"] if outs else slot
            plain_sources = [src[0] for src in sources]
            # before its methods are looked up: binding may choose them
            _in_life(n, self.t0, "bind", slave.bind, connected, outs)
            numeric = [i for i, v in enumerate(outs) if is_number(declared[v].type)]
            self._stages[n] = st = _Stage(
                name=n,
                slave=slave,
                multiple=self.multiples[n],
                in_slots=in_slots,
                sources=sources,
                plain=plain,
                in_names=connected,
                plain_sources=plain_sources,
                out_start=start,
                out_end=start + len(outs),
                out_names=outs,
                pre_read=not all(feedthrough) or any(c.src == n for c in self.as_jacobi),
                post_read=any(feedthrough),
                gather=slot_getter(plain_sources),
                set_inputs=slave.set_inputs,
                get_outputs=slave.get_outputs,
                read=self._read if slave.EXACT_OUTPUTS and len(numeric) == len(outs) else self._read_checked,
                numeric=numeric,
                n_out=len(outs),
            )
            if in_slots or not plain:  # gains, offsets, delays, conversions or recorded inputs: the general path
                st.gather = functools.partial(self._inputs, st)
        self._sequence = [self._stages[n] for n in self.order]
        self._pre_read = [st for st in self._sequence if st.pre_read]
        self._decimated = any(st.multiple != 1 for st in self._sequence)

    def types(self, names: Sequence[str]) -> list[str]:
        """The value type of each ``slave.variable`` (for recorders)."""
        out = []
        for name in names:
            slave, var = name.split(".", 1)
            out.append(self.slaves[slave].variables()[var].type)
        return out

    def reports(self) -> dict[str, dict[str, float]]:
        """Every set-up slave's report, merged by group (a slave that failed to set up has none)."""
        out: dict[str, dict[str, float]] = {}
        for name in self.set_up:
            for group, values in self.slaves[name].report().items():
                out.setdefault(group, {}).update(values)
        return out

    def describe(self) -> ExchangePlan:
        """The derived exchange plan: what is read first, the evaluation order, multiples, delays."""
        return exchange_plan(
            {n: s.variables() for n, s in self.slaves.items()},
            self.connections,
            self.h,
            self.multiples,
            self.algorithm,
            self._record,
        )

    def add_output_hook(self, slave: str, hook: OutputHook) -> None:
        """Call ``hook(t, values)`` right after ``slave``'s outputs are read (fault injection)."""
        self._stages[slave].output_hooks.append(hook)

    def remove_output_hook(self, slave: str, hook: OutputHook) -> None:
        """Undo :meth:`add_output_hook`."""
        self._stages[slave].output_hooks.remove(hook)

    def set_value(self, slave: str, name: str, value: Any) -> None:
        """Change a parameter or an unconnected input during the run (scenario events); a recorded
        input shows the new value from this point on."""
        self.slaves[slave].set_parameter(name, value)
        at = self._unconnected.get(f"{slave}.{name}")
        if at is not None:
            self.values[at] = value

    def initialize(self, values: Mapping[str, Mapping[str, object]]) -> None:
        """Set up every slave with its parameter and start values and run FMI initialization."""
        for name, at in self._unconnected.items():  # recorded as set, or as declared when nothing sets it
            slave, var = name.split(".", 1)
            given = values.get(slave, {})
            self.values[at] = given[var] if var in given else self._starts[at]
        self.k = 0
        self.delayed_values = [c.initial for c in self.delayed]
        self.set_up = []
        self.now[0] = self.t0
        t0 = self.t0
        for n, s in self.slaves.items():
            s.set_clock(self.now)
            _in_life(n, t0, "setup", s.setup, t0, values.get(n, {}))
            self.set_up.append(n)
        for n, s in self.slaves.items():
            _in_life(n, t0, "entering initialization", s.enter_initialization)
        for n, s in self.slaves.items():
            _in_life(n, t0, "exiting initialization", s.exit_initialization)

    # ------------------------------------------------------------------ the tick
    def time(self, k: int) -> float:
        """t_k = t0 + k h."""
        return self.t0 + k * self.h

    def _inputs(self, st: _Stage, values: list) -> list[float]:
        """A stage's inputs with gains, offsets and delays applied; recorded inputs get their slot."""
        if st.plain:
            vals = [values[i] for i in st.plain_sources]
        else:
            delayed = self.delayed_values
            vals = []
            for j, (i, g, o, d, f) in enumerate(st.sources):
                v = delayed[i] if d else values[i]
                if g != 1.0 or o != 0.0:
                    v = g * v + o
                if f is not None:
                    try:
                        v = f(v)
                    except ValueError as exc:  # a conversion that does not fit the destination's type
                        name, now = st.in_names[j], self.time(self.k)
                        raise SimulationError(st.name, now, f"the value for {name}: {exc}", name) from None
                vals.append(v)
        for pos, slot in st.in_slots:
            values[slot] = vals[pos]
        return vals

    def _read(self, st: _Stage, t: float) -> None:
        """Read a slave whose outputs are numbers of the bound count by construction (an FMU)."""
        outs = st.get_outputs()
        self.values[st.out_start : st.out_end] = outs
        if not _isfinite(sum(outs)):  # one sum catches any NaN or inf among the outputs
            error = self._not_finite(st, t, outs)
            if error is not None:
                raise error
        if st.output_hooks:
            for hook in st.output_hooks:
                hook(t, self.values)

    def _read_checked(self, st: _Stage, t: float) -> None:
        """Read a slave that does not guarantee its outputs (a Python slave): count, type, finiteness.

        The common case costs one length compare and one sum; anything else goes to :meth:`_outputs_problem`.
        """
        outs = st.get_outputs()
        try:
            ok = len(outs) == st.n_out and _isfinite(sum(outs))
        except TypeError:  # not a sequence, or a string or None among the values
            ok = False
        if not ok:
            self._outputs_problem(st, t, outs)
        self.values[st.out_start : st.out_end] = outs
        if st.output_hooks:
            for hook in st.output_hooks:
                hook(t, self.values)

    def _outputs_problem(self, st: _Stage, t: float, outs: Any) -> None:
        """Raise the error for outputs that fail the quick check, or return if they are fine after all
        (finite values whose sum overflowed; strings where strings are declared)."""
        try:
            count = len(outs)
        except TypeError:
            raise SimulationError(st.name, t, f"returned {shown(outs)} instead of a list of outputs") from None
        if count != st.n_out:
            bound = f"{len(st.out_names)} ({', '.join(st.out_names)})"
            raise SimulationError(st.name, t, f"returned {count} output values for {bound}")
        error = self._not_finite(st, t, outs)
        if error is not None:
            raise error

    @staticmethod
    def _not_finite(st: _Stage, t: float, outs: Sequence[Any]) -> SimulationError | None:
        """The error for the first numeric output that is not a finite number (None: they all are,
        and only their sum overflowed)."""
        for i in st.numeric:
            name, value = st.out_names[i], outs[i]
            if not isinstance(value, int | float):
                try:
                    value = float(value)  # a numpy number is a number
                except (TypeError, ValueError):
                    return SimulationError(st.name, t, f"output is {shown(value)}, expected a number", name)
            if not _isfinite(value):
                return SimulationError(st.name, t, f"output is {value!r}", name, st.slave.log_tail())
        return None

    def evaluate(self, k: int) -> None:
        """Bring every active slave's inputs and outputs to t_k (steps 1 to 3 of the tick)."""
        t = self.t0 + k * self.h
        self.now[0] = t
        for hook in self.before_tick:
            hook(k, t)
        values = self.values
        if self.algorithm == "gauss-seidel" and not self._decimated:
            for st in self._pre_read:
                st.read(st, t)
            for at, src in self._snapshots:
                values[at] = values[src]
            for st in self._sequence:
                st.set_inputs(st.gather(values))
                if st.post_read:
                    st.read(st, t)
        elif self.algorithm == "gauss-seidel":
            for st in self._pre_read:
                if k % st.multiple == 0:
                    st.read(st, t)
            for at, src in self._snapshots:
                values[at] = values[src]
            for st in self._sequence:
                if k % st.multiple == 0:
                    st.set_inputs(st.gather(values))
                    if st.post_read:
                        st.read(st, t)
        else:
            active = [st for st in self._sequence if k % st.multiple == 0]
            for st in active:
                st.read(st, t)
            for st in active:
                st.set_inputs(st.gather(values))
        for observer in self.after_tick:
            observer(k, t, values)

    def advance(self, k: int) -> None:
        """Step every active slave from t_k (step 4 of the tick).

        Raises
        ------
        StopRequested
            A slave ended the simulation. If it reached t_{k+1}, the other slaves complete this step
            and t_{k+1} is evaluated (recorded) as the final point before the request is raised.
        """
        t = self.t0 + k * self.h
        h = self.h
        try:
            if self._decimated:
                for st in self._sequence:
                    if k % st.multiple == 0:
                        st.slave.do_step(t, st.multiple * h)
            else:
                for st in self._sequence:
                    st.slave.do_step(t, h)
        except StopRequested as stop:
            self._finish_tick(stop, k)
            raise
        if self._delayed_src:
            self._carry_delayed()
        self.k = k + 1

    def _carry_delayed(self) -> None:
        """Delayed connections take their sources' values at the end of a tick."""
        values, delayed = self.values, self.delayed_values
        for j, src in enumerate(self._delayed_src):
            delayed[j] = values[src]

    def _finish_tick(self, stop: StopRequested, k: int) -> None:
        """After a stop request during the step from t_k: the final point is t_{k+1} if the slave got there."""
        if stop.t < self.time(k + 1) - 1e-9 * self.h:
            return  # it stopped within the step: the last consistent point is t_k, already evaluated
        after = False
        t = self.time(k)
        for st in self._sequence:
            if st.name == stop.slave:
                after = True
            elif after and k % st.multiple == 0:
                try:
                    st.slave.do_step(t, st.multiple * self.h)
                except StopRequested:  # several at once: the first one is the reason
                    pass
        if self._delayed_src:
            self._carry_delayed()
        self.k = k + 1
        self.evaluate(k + 1)

    def run(self, n_steps: int) -> None:
        """Ticks 0 .. n_steps - 1 with steps, then tick n_steps evaluated (the final point).

        Raises
        ------
        SimulationError
            Naming the slave that failed; an error inside a Python slave is reported the same way.
        StopRequested
            A slave ended the simulation; every tick up to the time it reached is evaluated.
        """
        k = self.k
        try:
            while k < n_steps:
                self.evaluate(k)
                self.advance(k)
                k += 1
            self.evaluate(n_steps)
            t_end = self.time(n_steps)
            for name, slave in self.slaves.items():
                _in_life(name, t_end, "finishing the run", slave.finish, t_end)
        except (
            StopRequested,
            SimulationError,
            WriteError,
        ):  # named already; a recorder that cannot write is no slave's fault
            raise
        except Exception as exc:
            raise self._blame(exc, k) from exc

    def _blame(self, exc: Exception, k: int) -> SimulationError:
        """Turn an exception raised by a slave's own code into a SimulationError naming that slave.

        The innermost frame that belongs to a slave decides: a method of the slave object, else a
        function of the module its class comes from (a helper of a controller module).
        """
        frames = []
        tb = exc.__traceback__
        while tb is not None:
            frames.append(tb.tb_frame)
            tb = tb.tb_next
        culprit = None
        for frame in reversed(frames):
            owner = frame.f_locals.get("self")
            culprit = next((n for n, s in self.slaves.items() if owner is s), None)
            if culprit is None:
                module = frame.f_globals.get("__name__")
                culprit = next((n for n, s in self.slaves.items() if type(s).__module__ == module), None)
            if culprit is not None:
                break
        reason = f"{type(exc).__name__}: {clip(exc)}"
        if culprit is None:
            return InternalError(self.time(k), reason)
        return SimulationError(culprit, self.time(k), reason)

    def busy_in(self) -> str | None:
        """From another thread: ``slave NAME (Class.method)`` of a slave call running in C without a
        Python frame of the slave's (an FMU's C path), as that frame would name it; None if there is
        none. Also the call an interrupt came out of, for the main thread's own report."""
        for name, slave in self.slaves.items():
            method = slave.busy_call()
            if method is not None:
                return f"slave {name} ({type(slave).__name__}.{method})"
        return None

    def terminate(self) -> None:
        """Terminate every slave; safe to call after a failure."""
        for s in self.slaves.values():
            try:
                s.terminate()
            except Exception:  # one slave's failure to terminate must not hide the others
                pass

    def close(self) -> None:
        """Release every slave (after :meth:`terminate`, when no run follows with the same slaves)."""
        for s in self.slaves.values():
            try:
                s.close()
            except Exception:  # the same: every slave gets released
                pass
