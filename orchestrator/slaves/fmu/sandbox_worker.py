"""The child process of a sandboxed FMU slave (see orchestrator.slaves.fmu.sandbox): one FMU, driven over pipes.

Frames are ``op (1 byte) | length (uint32 little-endian) | payload``. ``I`` (inputs, doubles) and
``S`` (t, h) get no answer, so a step costs one round trip; an error in them is kept and answered
to the next request. ``G`` is answered with ``Y`` (the outputs, doubles) or ``E`` (an error, JSON);
``C`` (a call, JSON ``[method, args]``) with ``R`` (its result, JSON) or ``E``.

Usage: ``python -m orchestrator.slaves.fmu.sandbox_worker NAME FMU_PATH LOGGING OPTIONS_JSON`` (run by the
parent only).
"""

from __future__ import annotations

import faulthandler
import json
import os
import select
import struct
import sys
import time
from collections.abc import Sequence
from typing import Any, BinaryIO

FRAME_HEAD = struct.Struct("<cI")
# Poll this long before blocking: a vCPU that halts while its process waits takes 100 µs or more
# to wake on these VMs (measured, paper scenario with a sandboxed plant: 235 µs per step blocking at
# once, 62 to 77 with this poll, 24 to 28 in-process).
SPIN_S = 0.0005


def wait_readable(fd: int, timeout: float | None) -> bool:
    """Spin on ``fd`` for :data:`SPIN_S`, then block up to ``timeout`` (None: forever)."""
    end = time.perf_counter() + SPIN_S
    while time.perf_counter() < end:
        if select.select([fd], [], [], 0)[0]:
            return True
    return bool(select.select([fd], [], [], timeout)[0])


def write_frame(stream: BinaryIO, op: bytes, payload: bytes = b"") -> None:
    """Write one frame (the caller flushes)."""
    stream.write(FRAME_HEAD.pack(op, len(payload)))
    stream.write(payload)


class FrameReader:
    """Frames from a pipe's file descriptor, read in as large pieces as are waiting."""

    def __init__(self, fd: int) -> None:
        self.fd = fd
        self.buf = bytearray()

    def _fill(self, n: int, deadline: float | None) -> bool:
        while len(self.buf) < n:
            left = None if deadline is None else deadline - time.perf_counter()
            if (left is not None and left <= 0) or not wait_readable(self.fd, left):
                raise TimeoutError
            chunk = os.read(self.fd, 65536)
            if not chunk:
                return False
            self.buf += chunk
        return True

    def read(self, deadline: float | None = None) -> tuple[bytes, bytes] | None:
        """The next frame; None at the end of the stream; TimeoutError past ``deadline``."""
        if not self._fill(FRAME_HEAD.size, deadline):
            return None
        op, n = FRAME_HEAD.unpack_from(self.buf)
        if not self._fill(FRAME_HEAD.size + n, deadline):
            return None
        payload = bytes(self.buf[FRAME_HEAD.size : FRAME_HEAD.size + n])
        del self.buf[: FRAME_HEAD.size + n]
        return op, payload


def encode_error(exc: BaseException, fatal: bool = False) -> bytes:
    """An exception as JSON: a SimulationError or StopRequested keeps its fields, anything else its type and text."""
    from orchestrator.errors import SimulationError, StopRequested

    if isinstance(exc, StopRequested):
        return json.dumps({"type": "StopRequested", "slave": exc.slave, "t": exc.t, "reason": exc.reason}).encode()
    if isinstance(exc, SimulationError):
        fields = {"slave": exc.slave, "t": exc.t, "reason": exc.reason, "variable": exc.variable, "log": exc.log}
        return json.dumps({"type": "SimulationError", "fatal": fatal, **fields}).encode()
    return json.dumps({"type": type(exc).__name__, "message": str(exc)}).encode()


def encode_values(values: Any) -> bytes:
    """Values of any type as JSON (bytes as hex), for bindings that are not all Float64."""
    return json.dumps([v.hex() if isinstance(v, bytes) else v for v in values]).encode()


class _Stepper:
    """What the child does with the frames of one FMU; errors wait for the parent's next request.

    A stop request that reached the end of its step is answered like the in-process slave's: the
    outputs at the end of that step are still read once, then the request is reported.
    """

    def __init__(self, slave: Any) -> None:
        self.slave = slave
        self.pending: BaseException | None = None
        self.stop: Any = None  # a StopRequested not yet reported
        self.stop_reached = False  # it reached the end of its step: one more read is answered
        self.n_in = self.n_out = 0
        self.typed = False
        self.binary_in: list[bool] = []

    def bind(self, inputs: list[str], outputs: list[str], typed: bool) -> None:
        self.slave.bind(inputs, outputs)
        self.n_in, self.n_out, self.typed = len(inputs), len(outputs), typed
        variables = self.slave.variables()
        self.binary_in = [variables[n].type == "Binary" for n in inputs]

    def inputs(self, payload: bytes) -> None:
        values: Sequence[Any]
        if self.typed:
            values = [bytes.fromhex(v) if b else v for v, b in zip(json.loads(payload), self.binary_in)]
        else:
            values = struct.unpack(f"<{self.n_in}d", payload)
        self.slave.set_inputs(values)

    def step(self, payload: bytes) -> None:
        from orchestrator.errors import StopRequested

        t, h = struct.unpack("<dd", payload)
        try:
            self.slave.do_step(t, h)
        except StopRequested as exc:
            self.stop, self.stop_reached = exc, exc.t >= t + h - 1e-9 * h

    def outputs(self) -> tuple[bytes, bytes]:
        if self.stop is not None and not self.stop_reached:
            return b"E", encode_error(self.stop)
        self.stop_reached = False
        values = self.slave.get_outputs()
        return b"Y", encode_values(values) if self.typed else struct.pack(f"<{self.n_out}d", *values)


def serve(name: str, path: str, logging: bool, rx: FrameReader, tx: BinaryIO, options: dict | None = None) -> int:
    """Answer frames from ``rx`` on ``tx`` until a ``Q`` frame or the end of ``rx``."""
    from orchestrator.slaves.fmu import open_fmu

    slave = open_fmu(name, path, logging, **(options or {}))
    write_frame(tx, b"R", b"null")  # ready: the parent's timeout counts from here, not from start-up
    tx.flush()
    st = _Stepper(slave)
    while True:
        frame = rx.read()
        if frame is None or frame[0] == b"Q":
            break
        op, payload = frame
        if op in (b"I", b"S"):
            if st.pending is None and st.stop is None:
                try:
                    st.inputs(payload) if op == b"I" else st.step(payload)
                except Exception as exc:  # answered to the next request, which is where the parent waits
                    st.pending = exc
            continue
        if st.pending is not None:
            write_frame(tx, b"E", encode_error(st.pending, slave.broken))
            st.pending = None
        elif op == b"G":
            try:
                write_frame(tx, *st.outputs())
            except Exception as exc:
                write_frame(tx, b"E", encode_error(exc, slave.broken))
        else:
            method, args = json.loads(payload)
            try:
                result: Any = None
                if method == "bind":
                    st.bind(args[0], args[1], bool(args[2]))
                else:
                    result = getattr(slave, method)(*args)
                write_frame(tx, b"R", json.dumps(result).encode())
            except Exception as exc:
                write_frame(tx, b"E", encode_error(exc, slave.broken))
        tx.flush()
    slave.close()
    return 0


def main(argv: list[str]) -> int:
    """Entry point: the protocol keeps the original stdin and stdout; the FMU's prints go to stderr."""
    rx = FrameReader(os.dup(0))
    tx = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # an FMU that prints must not corrupt the frames
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    faulthandler.enable()  # a crash leaves the Python stack on stderr, which the parent reports
    name, path, logging, options = argv
    return serve(name, path, logging == "1", rx, tx, json.loads(options))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
