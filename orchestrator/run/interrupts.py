"""Ctrl-C, SIGTERM and SIGHUP during a run: the first stops at the next tick, the second stops now.

The first SIGINT, SIGTERM or SIGHUP sets a flag that a ``before_tick`` hook turns into KeyboardInterrupt
between two ticks, so no slave call or recorded row is cut in half and the run ends normally
("interrupted", results and metrics written). A slave that hangs never reaches the next tick, so
a second signal raises KeyboardInterrupt at once if Python code runs (a Python slave looping or
sleeping). If it does not (an FMU hanging in C code, where Python cannot raise), a watcher thread,
woken by the signal through :func:`signal.set_wakeup_fd`, waits :data:`GRACE` seconds and then calls
the salvage function (it keeps what was recorded and writes metrics.json) and ends the process
with exit code 130.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import socket
import sys
import threading
from collections.abc import Callable, Iterator
from types import FrameType
from typing import Any

GRACE = 1.0
"""Seconds the main thread has, after the second signal, to stop by itself."""

SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)  # SIGHUP: the terminal went away


class InterruptGuard:
    """Install the two-stage handling of SIGINT and SIGTERM while a ``with`` block runs.

    Parameters
    ----------
    salvage : callable, optional
        Called from the watcher thread with the reason, before the process ends after a second
        signal the main thread did not answer; it must not wait for the main thread.

    Notes
    -----
    Outside the main thread (a worker thread running scenarios) nothing is installed: only the main
    thread receives signals.
    """

    def __init__(self, salvage: Callable[[str], None] | None = None) -> None:
        self.salvage = salvage
        self.signal: int | None = None  # the first signal received
        self.count = 0
        self._previous: dict[int, Any] = {}
        self._wakeup_old = -1
        self._pair: tuple[socket.socket, socket.socket] | None = None
        self._watcher: threading.Thread | None = None
        self._done = threading.Event()

    @property
    def name(self) -> str:
        """The first signal's name (SIGINT when none came: a KeyboardInterrupt from elsewhere)."""
        return signal.Signals(self.signal).name if self.signal else "SIGINT"

    def __enter__(self) -> InterruptGuard:
        if threading.current_thread() is not threading.main_thread():
            return self
        for sig in SIGNALS:
            self._previous[sig] = signal.signal(sig, self._handle)
        self._pair = socket.socketpair()
        for end in self._pair:
            end.setblocking(False)
        self._wakeup_old = signal.set_wakeup_fd(self._pair[1].fileno(), warn_on_full_buffer=False)
        self._watcher = threading.Thread(target=self._watch, name="slfm-interrupts", daemon=True)
        self._watcher.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._pair is None:
            return
        self._done.set()
        signal.set_wakeup_fd(self._wakeup_old)
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        try:
            self._pair[1].send(b"\0")  # wake the watcher so it sees it is done
        except OSError:
            pass
        if self._watcher is not None:
            self._watcher.join(timeout=GRACE)
        for end in self._pair:
            end.close()
        self._pair = None

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        self.count += 1
        if self.signal is None:
            self.signal = signum
        if self.count >= 2:
            raise KeyboardInterrupt(f"{signal.Signals(signum).name} (second signal)")

    def __call__(self, k: int, t: float) -> None:
        """The ``before_tick`` hook: stop between two ticks after the first signal."""
        if self.signal is not None:
            raise KeyboardInterrupt(self.name)

    def _watch(self) -> None:
        assert self._pair is not None
        reader = self._pair[0]
        received = 0
        while not self._done.is_set():
            select.select([reader], [], [], None)
            try:
                data = reader.recv(64)
            except BlockingIOError:
                continue
            except OSError:
                return
            ours = [b for b in data if b in SIGNALS]
            if ours and self.signal is None:  # the main thread, stuck in C code, has not run its handler
                self.signal = ours[0]
            received += len(ours)
            if received >= 2 and not self._done.wait(GRACE):
                self._hard_exit()

    def _hard_exit(self) -> None:
        """The main thread did not stop within GRACE of the second signal: salvage and end."""
        where = hung_in()
        reason = f"{self.name} twice; {where} did not return within {GRACE:g} s, so the process ended"
        try:
            if self.salvage is not None:
                self.salvage(reason)
            sys.stderr.write(f"slfm: interrupted: {reason}\n")
            sys.stderr.flush()
        finally:
            os._exit(130)


def _slave_of(frames: list[FrameType]) -> str | None:
    """``slave NAME (Class.method)`` of the innermost frame that runs a slave's method, or None."""
    from orchestrator.engine.slave import Slave

    for frame in frames:
        owner = frame.f_locals.get("self")
        if isinstance(owner, Slave):
            return f"slave {owner.name} ({type(owner).__name__}.{frame.f_code.co_name})"
        busy_in = getattr(owner, "busy_in", None)  # a master calling its slaves from C says which call runs
        if callable(busy_in) and busy_in() is not None:
            return str(busy_in())
    return None


def hung_in() -> str:
    """What the main thread is executing, as ``slave NAME`` when it is inside a slave's method."""
    ident = threading.main_thread().ident  # set once a thread has started: always, for the main one
    frame = sys._current_frames().get(ident) if ident is not None else None
    frames = []
    while frame is not None:
        frames.append(frame)
        frame = frame.f_back
    return _slave_of(frames) or "the main thread"


def raised_in(exc: BaseException) -> str | None:
    """The slave whose code was running where ``exc`` was raised (a KeyboardInterrupt), or None."""
    frames = []
    tb = exc.__traceback__
    while tb is not None:
        frames.append(tb.tb_frame)
        tb = tb.tb_next
    return _slave_of(frames[::-1])


@contextlib.contextmanager
def terminate_as_interrupt() -> Iterator[None]:
    """SIGTERM and SIGHUP raise KeyboardInterrupt, as Ctrl-C does, while the block runs (in the main thread).

    For loops whose unit of work is a whole run (a sweep): stopping at once loses only the runs in
    flight, and the ``finally`` clauses that stop workers and keep the table run either way.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handle(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt(signal.Signals(signum).name)

    previous = {sig: signal.signal(sig, handle) for sig in (signal.SIGTERM, signal.SIGHUP)}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
