"""An FMU slave in a process of its own (``sandbox: true``): a third-party FMU that crashes
(segfault, abort) or hangs ends the run with a named error instead of taking slfm down with it.

In-process, a segfault inside an FMU kills the interpreter: no message, no metrics, and rows not
yet streamed to the CSV are lost. Here the FMU runs in ``orchestrator.slaves.fmu.sandbox_worker``; a dead
child or one that does not answer within ``timeout`` seconds becomes a :class:`SimulationError`
naming the slave, the time and the call, with the child's last stderr lines, and the runner keeps
everything recorded up to the previous tick. Inputs and steps are sent without waiting, so a
step costs one pipe round trip on top of the FMU's own work (``slfm bench``:
``sandboxed_fmu_us_per_step`` 15.5 µs against 3.2 to 3.7 in-process on a 2-core VM).
"""

from __future__ import annotations

import json
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from orchestrator import procs
from orchestrator.engine.slave import Slave, Variable
from orchestrator.errors import SimulationError, StopRequested
from orchestrator.slaves.fmu.access import is_plain
from orchestrator.slaves.fmu.description import describe_fmu
from orchestrator.slaves.fmu.sandbox_worker import FRAME_HEAD, FrameReader, encode_values

STARTUP_S = 60.0
"""Seconds a sandbox child may take to start and open its FMU before its first answer."""


class SandboxedFMU(Slave):
    """The :class:`~orchestrator.engine.slave.Slave` interface of an FMU that runs in a child process.

    Parameters
    ----------
    name : str
    path : str or Path
        The .fmu file (FMI 2.0 or 3.0 Co-Simulation).
    logging : bool
        The FMU's debug logging.
    timeout : float
        Seconds to wait for any answer of the child before it is declared hung and killed.
    options : dict, optional
        How the child opens the FMU (``interface``, ``tolerance``, ``max_step``: see open_fmu).
    """

    EXACT_OUTPUTS = True

    def __init__(
        self,
        name: str,
        path: str | Path,
        logging: bool = False,
        timeout: float = 30.0,
        options: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(name)
        self.path = Path(path)
        self.timeout = timeout
        self._variables = describe_fmu(self.path)  # without loading the binary here
        self._stderr = tempfile.TemporaryFile()
        self._proc: subprocess.Popen | None = procs.popen(
            [
                sys.executable,
                "-m",
                "orchestrator.slaves.fmu.sandbox_worker",
                name,
                str(self.path),
                "1" if logging else "0",
                json.dumps(options or {}),
            ],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self._stderr,
        )
        assert self._proc.stdin is not None and self._proc.stdout is not None  # both are pipes
        self._tx = self._proc.stdin.fileno()
        self._rx = FrameReader(self._proc.stdout.fileno())
        self._started = False  # the child said it is ready
        self._out = bytearray()  # frames not yet written: inputs and steps wait for the next request
        self._t = 0.0
        self._in = self._outs = struct.Struct("<")
        self._in_head = b""
        self._step_head = FRAME_HEAD.pack(b"S", 16)  # t and h
        self._get_frame = FRAME_HEAD.pack(b"G", 0)
        self._stepped = False  # a step was sent since the last answer
        self._failed: SimulationError | None = None
        self._fatal = False  # the FMU returned Fatal: the child makes no further call to it
        self._typed = False  # values travel as JSON (a binding that is not all Float64)
        self._n_out = 0
        self._final: dict[str, Any] = {}  # report and clock ticks, kept when the run ends

    # ------------------------------------------------------------------ the pipe
    def _died(self, what: str) -> SimulationError:
        proc, code = self._proc, None
        if proc is not None:
            try:
                code = proc.wait(timeout=self.timeout)
            except subprocess.TimeoutExpired:  # its pipe closed but it lives on: end it
                proc.kill()
                code = proc.wait()
        if code is not None and code < 0:
            how = f"died ({signal.Signals(-code).name})"
        else:
            how = f"exited with code {code}"
        self._stderr.seek(0)
        lines = self._stderr.read().decode(errors="replace").strip().splitlines()
        # faulthandler's dump (the worker enables it) puts the innermost call first: keep its head
        fatal = next((i for i, line in enumerate(lines) if line.startswith("Fatal Python error")), None)
        log = [line for line in lines[fatal:] if line.strip()][:8] if fatal is not None else lines[-8:]
        self._proc = None
        err = SimulationError(self.name, self._t, f"the FMU's process {how} during {what}", log=log)
        self._failed = err
        return err

    def _hung(self, what: str) -> SimulationError:
        if self._proc is not None:
            self._proc.kill()
            self._proc.wait()
            self._proc = None
        why = f"no answer within {self.timeout:g} s during {what}: the FMU hangs; its process was killed"
        self._failed = SimulationError(self.name, self._t, why)
        return self._failed

    def _flush(self, what: str) -> None:
        if self._failed is not None:
            raise self._failed
        data = bytes(self._out)  # a few dozen bytes per step
        self._out.clear()
        try:
            while data:
                data = data[os.write(self._tx, data) :]
        except OSError:  # BrokenPipeError: the child is gone
            raise self._died(what) from None

    def _ready(self, what: str) -> None:
        """The child's first frame, sent once its FMU is open: an interpreter's start-up on a busy
        machine can outlast a short timeout, which is meant for the FMU's calls."""
        try:
            frame = self._rx.read(time.perf_counter() + max(self.timeout, STARTUP_S))
        except TimeoutError:
            raise self._hung(f"start-up before {what}") from None
        if frame is None:
            raise self._died(what)
        if frame[0] == b"E":
            raise self._error(json.loads(frame[1]))
        self._started = True

    def _reply(self, what: str) -> tuple[bytes, bytes]:
        if not self._started:
            self._ready(what)
        try:
            frame = self._rx.read(time.perf_counter() + self.timeout)
        except TimeoutError:
            raise self._hung(what) from None
        if frame is None:
            raise self._died(what)
        op, payload = frame
        if op == b"E":
            raise self._error(json.loads(payload))
        return op, payload

    def _error(self, e: dict[str, Any]) -> Exception:
        if e["type"] == "StopRequested":
            return StopRequested(e["slave"], e["t"], e["reason"])
        if e["type"] == "SimulationError":
            self._fatal = self._fatal or e.get("fatal", False)
            return SimulationError(e["slave"], e["t"], e["reason"], e["variable"], e["log"])
        if e["type"] in ("ValueError", "TypeError", "KeyError"):
            return ValueError(e["message"])
        return SimulationError(self.name, self._t, f"{e['type']}: {e['message']}")

    def _call(self, method: str, *args: Any) -> Any:
        payload = json.dumps([method, list(args)]).encode()
        self._out += FRAME_HEAD.pack(b"C", len(payload)) + payload
        self._flush(method)
        return json.loads(self._reply(method)[1])

    # ------------------------------------------------------------------ Slave interface
    @property
    def broken(self) -> bool:
        return self._proc is None or self._fatal

    def variables(self) -> Mapping[str, Variable]:
        return self._variables

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        self._t = t0
        self._call("setup", t0, dict(values))

    def enter_initialization(self) -> None:
        self._call("enter_initialization")

    def exit_initialization(self) -> None:
        self._call("exit_initialization")

    def bind(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        self._typed = not (is_plain(self._variables, inputs) and is_plain(self._variables, outputs))
        self._call("bind", list(inputs), list(outputs), self._typed)
        self._in, self._outs = struct.Struct(f"<{len(inputs)}d"), struct.Struct(f"<{len(outputs)}d")
        self._in_head = FRAME_HEAD.pack(b"I", self._in.size)
        self._n_out = len(outputs)
        self._binary = [self._variables[n].type == "Binary" for n in outputs]

    def set_inputs(self, values: Sequence[Any]) -> None:
        if self._typed:
            data = encode_values(values)
            self._out += FRAME_HEAD.pack(b"I", len(data)) + data
        else:
            self._out += self._in_head + self._in.pack(*values)

    def get_outputs(self) -> Sequence[Any]:
        what = f"the step from t = {self._t:.6g} s or the read after it" if self._stepped else "get_outputs"
        self._out += self._get_frame
        self._flush(what)
        self._stepped = False
        payload = self._reply(what)[1]
        if not self._typed:
            return list(self._outs.unpack(payload))
        return [bytes.fromhex(v) if b else v for v, b in zip(json.loads(payload), self._binary)]

    def do_step(self, t: float, h: float) -> None:
        self._t = t
        self._stepped = True
        self._out += self._step_head + struct.pack("<dd", t, h)
        if not self._n_out:
            # nothing reads this FMU's outputs, so nothing would collect a failure or a stop request of
            # its step: wait for the child's answer now (one round trip), as the in-process slave would
            self.get_outputs()

    def set_parameter(self, name: str, value: float) -> None:
        self._call("set_parameter", name, value)

    def tick_clock(self, name: str) -> None:
        self._call("tick_clock", name)

    def clock_ticks(self) -> dict[str, list[float]]:
        """The child's clock ticks (JSON carries every float exactly)."""
        if self._failed is None and self._proc is not None:
            return self._call("clock_ticks")
        return self._final.get("clock_ticks", {})

    def terminate(self) -> None:
        if self._proc is not None and self._failed is None:
            try:
                # what the run's metrics read after close, when the child is gone
                self._final = {"report": self._call("report"), "clock_ticks": self._call("clock_ticks")}
                self._call("terminate")
            except (SimulationError, StopRequested, ValueError):
                pass  # terminate must not raise for a slave that failed

    def close(self) -> None:
        if self._proc is not None:
            try:
                self._out += FRAME_HEAD.pack(b"Q", 0)
                os.write(self._tx, bytes(self._out))
                self._proc.wait(timeout=self.timeout)
            except (OSError, subprocess.TimeoutExpired):
                self._proc.kill()
                self._proc.wait()
            self._proc = None
        self._stderr.close()

    def report(self) -> dict[str, dict[str, float]]:
        if self._failed is None and self._proc is not None:
            return self._call("report")
        return self._final.get("report", {})

    def log_tail(self) -> list[str]:
        if self._failed is not None or self._proc is None:
            return self._failed.log if self._failed else []
        return self._call("log_tail")
