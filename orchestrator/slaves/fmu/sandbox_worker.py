"""The child process of a sandboxed FMU slave (see orchestrator.slaves.fmu.sandbox): one FMU, driven over pipes.

Frames are ``op (1 byte) | length (uint32 little-endian) | payload``. ``I`` (inputs, doubles) and
``S`` (t, h) get no answer, so a step costs one round trip; an error in them is kept and answered
to the next request. ``G`` is answered with ``Y`` (the outputs, doubles) or ``E`` (an error, JSON);
``C`` (a call, JSON ``[method, args]``) with ``R`` (its result, JSON) or ``E``.

Usage: ``python -m orchestrator.slaves.fmu.sandbox_worker NAME FMU_PATH LOGGING`` (run by the parent only).
"""

from __future__ import annotations

import faulthandler
import json
import os
import select
import struct
import sys
import time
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


def encode_error(exc: BaseException) -> bytes:
    """An exception as JSON: a SimulationError keeps its fields, anything else its type and text."""
    from orchestrator.errors import SimulationError

    if isinstance(exc, SimulationError):
        fields = {"slave": exc.slave, "t": exc.t, "reason": exc.reason, "variable": exc.variable, "log": exc.log}
        return json.dumps({"type": "SimulationError", **fields}).encode()
    return json.dumps({"type": type(exc).__name__, "message": str(exc)}).encode()


def serve(name: str, path: str, logging: bool, rx: FrameReader, tx: BinaryIO) -> int:
    """Answer frames from ``rx`` on ``tx`` until a ``Q`` frame or the end of ``rx``."""
    from orchestrator.slaves.fmu import open_fmu

    slave = open_fmu(name, path, logging)
    pending: BaseException | None = None
    n_in = n_out = 0
    while True:
        frame = rx.read()
        if frame is None or frame[0] == b"Q":
            break
        op, payload = frame
        if op in (b"I", b"S"):
            if pending is None:
                try:
                    if op == b"I":
                        slave.set_inputs(struct.unpack(f"<{n_in}d", payload))
                    else:
                        slave.do_step(*struct.unpack("<dd", payload))
                except Exception as exc:  # answered to the next request, which is where the parent waits
                    pending = exc
            continue
        if pending is not None:
            write_frame(tx, b"E", encode_error(pending))
            pending = None
        elif op == b"G":
            try:
                write_frame(tx, b"Y", struct.pack(f"<{n_out}d", *slave.get_outputs()))
            except Exception as exc:
                write_frame(tx, b"E", encode_error(exc))
        else:
            method, args = json.loads(payload)
            try:
                result: Any = getattr(slave, method)(*args)
                if method == "bind":
                    n_in, n_out = len(args[0]), len(args[1])
                write_frame(tx, b"R", json.dumps(result).encode())
            except Exception as exc:
                write_frame(tx, b"E", encode_error(exc))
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
    name, path, logging = argv
    return serve(name, path, logging == "1", rx, tx)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
