"""The native engine: the Python master's loop run in C (orchestrator/engine/native_loop.c) when it can be.

:class:`NativeMaster` is a :class:`~orchestrator.engine.master.Master` (same layout, same evaluation
plan, same slots) whose :meth:`~NativeMaster.run` hands the ticks to C when every slave is an
in-process Co-Simulation FMU bound to scalar Float64 variables or a built-in time signal, and every
hook and observer is one the loop knows (the recorder, the progress bar, timed parameter events, the
interrupt guard). The C loop returns to Python wherever Python has work: a timed event's tick (the
hooks run there, so the run is split at event times), a flush of the recorder, a signal, the end.
Anything unusual (an FMU's error status, a stop request, a non-finite output) is handed back to the
Python master's own code at the point where it happened, so errors, kept rows and exit codes are
those of the Python master. Otherwise :meth:`~NativeMaster.run` is the Python master's, and
:meth:`~NativeMaster.engine_choice` says why.
"""

from __future__ import annotations

import ctypes
import math
import sys
from collections.abc import Sequence
from typing import Any

from orchestrator.engine import native_loop as nl
from orchestrator.engine.events import EventSchedule
from orchestrator.engine.master import Master, _in_life
from orchestrator.engine.slave import Slave
from orchestrator.errors import InputError, InternalError, SimulationError, SlfmError, StopRequested, WriteError
from orchestrator.results.recorder import Recorder
from orchestrator.run.interrupts import InterruptGuard
from orchestrator.run.progress import ProgressBar
from orchestrator.scenario.assemble import build_master
from orchestrator.scenario.checks.engine import SIGNALS
from orchestrator.slaves.fmu.fmi2 import FMUSlave
from orchestrator.slaves.fmu.fmi3 import FMU3Slave
from orchestrator.slaves.python import PythonSlave
from orchestrator.slaves.signals import Constant, Ramp, Sine, Step, Table

ENGINES = ("auto", "native", "python")
_BAR_TICKS = 1 << 16  # at most this many ticks between two calls of a progress bar
_KINDS = {Constant: nl.CONSTANT, Step: nl.STEP, Ramp: nl.RAMP, Sine: nl.SINE}
_LAWS = {  # each signal's parameters in the order native_loop.c reads them
    Constant: ("value",),
    Step: ("before", "after", "time"),
    Ramp: ("start", "stop", "offset", "slope"),
    Sine: ("start", "offset", "amplitude", "frequency", "phase"),
}


class EngineError(InputError):
    """A scenario asks for ``engine: native`` and cannot run on it (names the slave and the reason); exit 2."""


def _unavailable() -> str | None:
    """Why the compiled loop cannot be had here, or None."""
    if sys.byteorder != "little":
        return "this machine is big-endian (the recorder's rows are little-endian doubles)"
    try:
        nl.library()
    except SlfmError as exc:
        return f"the native loop cannot be built here: {exc}"
    return None


def slave_obstacle(name: str, slave: Slave) -> str | None:
    """Why the native loop cannot step ``slave`` (None: it can)."""
    if type(slave) in (FMUSlave, FMU3Slave):
        return None
    if type(slave) in SIGNALS:
        return None
    from orchestrator.slaves.fmu.events import ClockedSlave
    from orchestrator.slaves.fmu.me import ModelExchangeSlave
    from orchestrator.slaves.fmu.sandbox import SandboxedFMU
    from orchestrator.slaves.hil.bridge import HILSlave

    cls = type(slave)
    if isinstance(slave, ModelExchangeSlave) or type(slave).__name__ == "ModelExchange3Slave":
        return f"slave {name} is a Model Exchange FMU (the native loop steps Co-Simulation FMUs)"
    if isinstance(slave, ClockedSlave):
        return (
            f"slave {name} is an FMI 3.0 FMU with event mode or clocks (the native loop steps Co-Simulation "
            "FMUs without events)"
        )
    if isinstance(slave, SandboxedFMU):
        return f"slave {name} runs in a sandbox process"
    if isinstance(slave, HILSlave):
        return f"slave {name} is a hardware bridge"
    if isinstance(slave, PythonSlave):
        return f"slave {name} is a Python slave ({cls.__module__}:{cls.__qualname__})"
    return f"slave {name} is a {cls.__qualname__}, which the native loop does not step"


class NativeMaster(Master):
    """A :class:`Master` that runs its ticks in C when it can (parameters as for Master, plus ``engine``).

    Parameters
    ----------
    engine : {"auto", "native", "python"}
        auto: native when possible, else the Python master; native: raise :class:`EngineError` when
        not possible; python: always the Python master.
    """

    def __init__(self, *args: Any, engine: str = "auto", **kwargs: Any) -> None:
        if engine not in ENGINES:
            raise ValueError(f"engine must be one of {', '.join(ENGINES)}, found {engine!r}")
        super().__init__(*args, **kwargs)
        self.engine = engine
        self.engine_used: str | None = None  # the engine the last run() used
        self._loop: nl.Loop | None = None

    # ------------------------------------------------------------------ the choice
    def _obstacle(self) -> str | None:
        for name, slave in self.slaves.items():
            why = slave_obstacle(name, slave)
            if why:
                return why
        if getattr(self, "_snapshots", None):
            loop = ", ".join(str(c) for c in self.as_jacobi)
            return f"connections run as Jacobi inside the Gauss-Seidel order ({loop}), which the native loop does not"
        for st in self._sequence:
            if getattr(st.slave, "typed_binding", False) or any(src[4] is not None for src in st.sources):
                return f"slave {st.name} is bound to a type the native loop does not carry (it carries Float64)"
            if st.output_hooks:
                return f"a fault acts on an output of slave {st.name} (a Python hook)"
        recorders = [o for o in self.after_tick if type(o) is Recorder]
        for observer in self.after_tick:
            if type(observer) not in (Recorder, ProgressBar):
                return f"an observer the native loop cannot call is attached ({type(observer).__qualname__})"
        if len(recorders) > 1:
            return "more than one recorder is attached"
        for hook in self.before_tick:
            if type(hook) is EventSchedule:
                if any(e.get("fault") for e in hook.pending) or hook.active:
                    return "the events inject a sensor fault (a Python hook on an output)"
            elif type(hook) is not InterruptGuard:
                what = type(hook).__qualname__
                if what == "RealTimePacer":
                    return "the run is paced in real time"
                return f"a hook the native loop cannot call is attached ({what})"
        return _unavailable()

    def engine_choice(self) -> tuple[str, str | None]:
        """The engine :meth:`run` would use with the hooks attached now, and why not native (None: it is).

        Raises
        ------
        EngineError
            ``engine: native`` and it cannot be: names the slave or the hook, and the reason.
        """
        if self.engine == "python":
            return "python", "the scenario asks for engine: python"
        why = self._obstacle()
        if why is None:
            return "native", None
        if self.engine == "native":
            raise EngineError(f"engine: native cannot run this scenario: {why}; use engine: auto or python")
        return "python", why

    def run(self, n_steps: int) -> None:
        engine, _ = self.engine_choice()
        self.engine_used = engine
        if engine == "python":
            super().run(n_steps)
            return
        try:
            self._run_native(n_steps)
            t_end = self.time(n_steps)
            for name, slave in self.slaves.items():
                _in_life(name, t_end, "finishing the run", slave.finish, t_end)
        except StopRequested as stop:
            self.stopped = stop
            raise
        except (SimulationError, WriteError):
            raise
        except Exception as exc:
            raise self._blame(exc, self.k) from exc

    # ------------------------------------------------------------------ the native run
    def _run_native(self, n_steps: int) -> None:
        lib = nl.library()
        rec = next((o for o in self.after_tick if type(o) is Recorder), None)
        bars = [o for o in self.after_tick if type(o) is ProgressBar]
        schedules = [h for h in self.before_tick if type(h) is EventSchedule]
        lay = _Layout(self, rec)
        self._loop = lay.loop
        if lib.slfm_signals_install() != 0:
            raise InternalError(self.time(self.k), "cannot install the native loop's signal handlers")
        try:
            k = self.k
            self._hooks(k, lay)
            evaluated = False
            while True:
                observe = self._next_observe(k, evaluated, n_steps, lay, rec, bool(bars))
                hooks = self._next_hook(k, schedules)
                lay.loop.k = k
                rc = lib.slfm_loop_run(ctypes.byref(lay.loop), observe, hooks, int(evaluated))
                k = lay.loop.k
                if rc == nl.OBSERVE:
                    self._observed(k, lay, rec, bars)
                    if k == n_steps:
                        break
                    evaluated = True
                elif rc == nl.HOOKS:
                    self._hooks(k, lay)
                    evaluated = False
                else:
                    self._failed(rc, k, lay)
        finally:
            lib.slfm_signals_restore()
            if not lay.handed_over:  # else the Python master has gone on from where C stopped
                self._sync(lay)
            lay.release()
            self._loop = None

    def _hooks(self, k: int, lay: _Layout) -> None:
        """Python's before-tick hooks at tick k (events, the interrupt guard), with the master as Python left it."""
        self._sync(lay)
        t = self.time(k)
        self.now[0] = t
        for hook in self.before_tick:
            hook(k, t)
        lay.load_signals()  # an event may have changed a signal's parameters
        lay.values[: len(self.values)] = [float(v) for v in self.values]  # or a recorded input's value

    def _next_observe(
        self, k: int, evaluated: bool, n_steps: int, lay: _Layout, rec: Recorder | None, bar: bool
    ) -> int:
        """The next tick after whose evaluation Python must act: a flush, a full buffer, the end."""
        limit = n_steps
        if bar:
            limit = min(limit, k + _BAR_TICKS)
        if rec is not None:
            d = rec.decimation
            first = k + 1 if evaluated else k
            first += -first % d  # the next recorded tick
            free = lay.free_rows()
            if free == 0:
                lay.grow()
                free = lay.free_rows()
            limit = min(limit, first + (free - 1) * d)
            pending = (rec._end - rec._sent) // rec._row_bytes
            wanted = rec._flush_bytes // rec._row_bytes - pending  # rows until the recorder would flush
            if wanted <= free:
                limit = min(limit, first + (max(wanted, 1) - 1) * d)
        return max(limit, k)

    def _next_hook(self, k: int, schedules: Sequence[EventSchedule]) -> int:
        """The first tick after k at which an event is due (its hooks must run there), or _NEVER."""
        best = nl.NEVER
        for schedule in schedules:
            if not schedule.pending:
                continue
            due = schedule._due[0]
            j = max(k + 1, math.ceil((due - self.t0) / self.h) - 1)
            while self.time(j) < due:
                j += 1
            best = j if best == nl.NEVER else min(best, j)
        return best

    def _observed(self, k: int, lay: _Layout, rec: Recorder | None, bars: Sequence[ProgressBar]) -> None:
        """After tick k was evaluated in C: the recorder's rows (flushed where it would flush), the bar."""
        if rec is not None:
            rec._end = lay.loop.row_end * rec._row_bytes
            if rec._end - rec._sent >= rec._flush_bytes:
                rec.flush()  # copies out of the buffer, which keeps its size
        for bar in bars:
            bar(k, self.time(k), self.values)

    def _sync(self, lay: _Layout) -> None:
        """Bring the Python master to where the C loop is: values, delays, tick, clocks, recorded rows."""
        loop = lay.loop
        self.values[:] = lay.values[: len(self.values)]
        self.delayed_values[:] = lay.delayed[: len(self.delayed_values)]
        self.k = loop.k
        self.now[0] = self.time(loop.k)
        for i, st in enumerate(self._sequence):
            if isinstance(st.slave, FMUSlave):
                st.slave._t = lay.reached[i]
        if lay.rec is not None:
            lay.rec._end = loop.row_end * lay.rec._row_bytes

    def _failed(self, rc: int, k: int, lay: _Layout) -> None:
        """Hand a failure in the C loop to the Python master's own code at the point where it happened."""
        lay.release()
        self._sync(lay)
        lay.handed_over = True
        loop = lay.loop
        t = self.time(k)
        if rc == nl.BAD_CALL or not 0 <= loop.fail_stage < len(self._sequence):
            raise InternalError(t, f"the native loop refused its arguments (code {rc}) at tick {k}")
        st = self._sequence[loop.fail_stage]
        slave: Any = st.slave
        status = int(loop.fail_status)
        if rc == nl.FAIL_GET:
            slave._outputs_failed(status)
        elif rc == nl.FAIL_SET:
            slave._inputs_failed(status)
        elif rc == nl.NOT_FINITE:
            error = self._not_finite(st, t, self.values[st.out_start : st.out_end])
            if error is not None:
                raise error
        elif rc == nl.FAIL_STEP:
            h = st.multiple * self.h if self._decimated else self.h
            slave._t = t
            try:
                slave._step_failed(status, t, h)
            except StopRequested as stop:
                self._finish_tick(stop, k)
                raise
        raise InternalError(t, f"the native loop stopped at tick {k} with code {rc} and nothing failed")

    def busy_in(self) -> str | None:
        """From another thread while C runs: ``slave NAME (Class.method)`` of the FMU call in progress, as
        the Python master's frames would name it (None: no FMU call is in progress)."""
        loop = self._loop
        if loop is None or not loop.call or not 0 <= loop.stage < len(self._sequence):
            return super().busy_in()
        st = self._sequence[loop.stage]
        method = ("set_inputs", "get_outputs", "do_step")[loop.call - 1]
        return f"slave {st.name} ({type(st.slave).__name__}.{method})"

    def salvage_sync(self) -> None:
        """From another thread while C runs (a salvage after a second signal): the rows and tick so far."""
        loop = self._loop
        rec = next((o for o in self.after_tick if type(o) is Recorder), None)
        if loop is not None:
            self.k = loop.k
            if rec is not None:
                rec._end = loop.row_end * rec._row_bytes


def _addr(obj: Any) -> int:
    return ctypes.addressof(obj)


def _pointer(fn: Any) -> int:
    value = ctypes.cast(fn, ctypes.c_void_p).value
    assert value is not None
    return value


class _Layout:
    """The C structures of one native run, made from a master's stages; they own every array C uses."""

    def __init__(self, master: NativeMaster, rec: Recorder | None) -> None:
        self.master = master
        self.rec = rec
        self.handed_over = False  # a failure was handed to the Python master's own code
        seq = master._sequence
        n = len(seq)
        self.stages = (nl.Stage * n)()
        self.values = (ctypes.c_double * max(len(master.values), 1))(*map(float, master.values))
        self.reached = (ctypes.c_double * max(n, 1))()
        self.delayed = (ctypes.c_double * max(len(master.delayed_values), 1))(*map(float, master.delayed_values))
        self.delayed_src = (ctypes.c_int64 * max(len(master._delayed_src), 1))(*master._delayed_src)
        sources = [src for st in seq for src in st.sources]
        pairs = [x for st in seq for pair in st.in_slots for x in pair]
        self.src_index = (ctypes.c_int64 * max(len(sources), 1))(*(s[0] for s in sources))
        self.src_gain = (ctypes.c_double * max(len(sources), 1))(*(float(s[1]) for s in sources))
        self.src_offset = (ctypes.c_double * max(len(sources), 1))(*(float(s[2]) for s in sources))
        self.src_delayed = (ctypes.c_int64 * max(len(sources), 1))(*(int(s[3]) for s in sources))
        self.rec_pairs = (ctypes.c_int64 * max(len(pairs), 1))(*pairs)
        self._tables: list[Any] = []
        src_start = rec_start = 0
        for i, st in enumerate(seq):
            c = self.stages[i]
            c.multiple = st.multiple
            c.pre_read, c.post_read = int(st.pre_read), int(st.post_read)
            c.out_start, c.n_out = st.out_start, st.n_out
            c.src_start, c.n_in = src_start, len(st.sources)
            c.rec_start, c.n_rec = rec_start, len(st.in_slots)
            src_start += len(st.sources)
            rec_start += len(st.in_slots)
            slave: Any = st.slave
            if isinstance(slave, FMUSlave):
                c.kind = nl.FMI3 if isinstance(slave, FMU3Slave) else nl.FMI2
                c.instance = slave._component.value
                c.set, c.get, c.step = (_pointer(f) for f in (slave._set_real, slave._get_real, slave._do_step))
                c.in_vr, c.in_buf = _addr(slave._in_vr), _addr(slave._in_buf)
                c.out_vr, c.out_buf = _addr(slave._out_vr), _addr(slave._out_buf)
                if isinstance(slave, FMU3Slave):
                    c.terminate, c.last_time = _addr(slave._terminate), _addr(slave._last_time)
                self.reached[i] = slave._t
        self.loop = loop = nl.Loop()
        loop.n_stages = n
        loop.stages = _addr(self.stages)
        loop.jacobi = int(master.algorithm == "jacobi")
        loop.decimated = int(master._decimated)
        loop.t0, loop.h = master.t0, master.h
        loop.values, loop.reached, loop.delayed = _addr(self.values), _addr(self.reached), _addr(self.delayed)
        loop.n_delayed = len(master.delayed_values)
        loop.delayed_src = _addr(self.delayed_src)
        loop.src_index, loop.src_gain = _addr(self.src_index), _addr(self.src_gain)
        loop.src_offset, loop.src_delayed = _addr(self.src_offset), _addr(self.src_delayed)
        loop.rec_pairs = _addr(self.rec_pairs)
        loop.k = master.k
        self._rows: Any = None
        if rec is not None:
            slots = [master.index[name] for name in rec.names]
            self.rec_slots = (ctypes.c_int64 * max(len(slots), 1))(*slots)
            loop.n_rec = len(slots)
            loop.rec_slots = _addr(self.rec_slots)
            loop.decimation = rec.decimation
            loop.row_end = rec._end // rec._row_bytes
            self.export()
        self.load_signals()

    def load_signals(self) -> None:
        """Each signal's law from its slave's parameters (again after an event changed one)."""
        self._tables.clear()
        for i, st in enumerate(self.master._sequence):
            slave: Any = st.slave
            if isinstance(slave, FMUSlave):
                continue
            c = self.stages[i]
            p = slave.params
            if isinstance(slave, Table):
                t, v, hold = slave.points
                self._tables.append((t, v))  # kept alive while C reads them
                c.kind = nl.TABLE_HOLD if hold else nl.TABLE_LINEAR
                c.table_t, c.table_v, c.table_n = t.ctypes.data, v.ctypes.data, len(t)
                continue
            c.kind = _KINDS[type(slave)]
            for j, key in enumerate(_LAWS[type(slave)]):
                c.p[j] = float(p[key])

    # ------------------------------------------------------------------ the recorder's buffer
    def export(self) -> None:
        """Give C the recorder's buffer (it cannot be resized while C holds it)."""
        rec = self.rec
        assert rec is not None
        self._rows = (ctypes.c_char * len(rec._data)).from_buffer(rec._data)
        self.loop.rows = _addr(self._rows)
        self.loop.row_capacity = len(rec._data) // rec._row_bytes

    def release(self) -> None:
        """Take the buffer back from C (Python may append or grow it)."""
        self._rows = None
        self.loop.rows = None
        self.loop.row_capacity = 0

    def free_rows(self) -> int:
        return int(self.loop.row_capacity - self.loop.row_end)

    def grow(self) -> None:
        """Double the recorder's buffer, as the recorder does when a run records more rows than announced."""
        rec = self.rec
        assert rec is not None
        self.release()
        rec._data.extend(bytes(len(rec._data)))
        self.export()


def build_native_master(scn: Any, slaves: dict[str, Slave] | None = None) -> NativeMaster:
    """:func:`~orchestrator.scenario.assemble.build_master` with the scenario's ``engine`` choice."""
    master = build_master(scn, slaves, NativeMaster)
    assert isinstance(master, NativeMaster)
    master.engine = scn.engine
    return master
