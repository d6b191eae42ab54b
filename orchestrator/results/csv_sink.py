"""The process that turns recorded rows into CSV text, off the simulation loop: the Python
fallback of the C sink (orchestrator/results/csv_sink.c, see orchestrator.results.csv_sink_build), same text.

The recorder writes frames to this process's standard input: an 8-byte little-endian header (the
payload's length in bytes, bit 63 set for text) and the payload, rows of little-endian float64 or
whole CSV lines. What arrives is appended to the CSV in whole lines. (The C sink can also take the
payloads from memory shared with the recorder, orchestrator.results.sink_ring; this one is given
them through the pipe.)

It ignores SIGINT and SIGTERM (a Ctrl-C reaches the whole process group) and ends when its
input closes, so whatever the simulation sent is on disk even if the simulation was killed (of a
frame cut short, the whole rows or lines that arrived).

Usage: ``python -m orchestrator.results.csv_sink FILE COLUMNS`` (the header is already in FILE).
"""

from __future__ import annotations

import io
import os
import signal
import struct
import sys
from typing import cast

TEXT_FLAG = 1 << 63
FRAME_MAX = 1 << 40  # bytes of one frame's payload, as in csv_sink.c


def frame_header(length: int, text: bool) -> bytes:
    """The header of a frame of ``length`` payload bytes (rows of doubles, or CSV lines)."""
    return struct.pack("<Q", length | (TEXT_FLAG if text else 0))


def format_rows(data: bytes | bytearray, columns: int) -> bytes:
    """CSV lines for whole rows of little-endian float64 (``repr``: the shortest exact text)."""
    fmt = ",".join(["%r"] * columns) + "\n"
    return "".join([fmt % row for row in struct.iter_unpack(f"<{columns}d", data)]).encode()


def main(argv: list[str]) -> int:
    """Append rows read from standard input to the CSV file ``argv[0]`` with ``argv[1]`` columns."""
    path, columns = argv[0], int(argv[1])
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, signal.SIG_IGN)
    # Never preempt the simulation (see yield_to_the_simulation in csv_sink.c).
    try:
        os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))
    except (AttributeError, OSError):  # not Linux
        os.nice(10)
    row_bytes = 8 * columns
    try:
        fd = os.open(path, os.O_WRONLY | os.O_APPEND)
    except OSError as exc:  # the recorder sees the closed pipe and formats in-process instead
        print(f"slfm csv sink: cannot open {path}: {exc.strerror}", file=sys.stderr)
        return 1
    stdin = cast(io.BufferedReader, sys.stdin.buffer)  # the pipe from the recorder: buffered, so read1
    pending = b""
    left, text = 0, False  # of the frame being read
    while True:
        data = stdin.read1(1 << 20)
        if not data:
            break
        data = pending + data
        at = 0
        while True:
            if left == 0:
                if len(data) - at < 8:
                    break
                (header,) = struct.unpack_from("<Q", data, at)
                text, left = bool(header & TEXT_FLAG), header & ~TEXT_FLAG
                if left == 0 or left > FRAME_MAX or (not text and left % row_bytes):
                    kind = "text" if text else "rows"
                    print(
                        f"slfm csv sink: a frame header of {left} bytes of {kind}: not a frame of {columns} columns",
                        file=sys.stderr,
                    )
                    return 2
                at += 8
            n = min(left, len(data) - at)
            n = data.rfind(b"\n", at, at + n) + 1 - at if text else n - n % row_bytes
            if n <= 0:
                break
            out = data[at : at + n] if text else format_rows(data[at : at + n], columns)
            if not _append(fd, path, out):
                return 3
            at += n
            left -= n
        pending = data[at:]
    os.close(fd)
    return 0


def _append(fd: int, path: str, text: bytes) -> bool:
    """Append whole lines; on a failed write, cut the file back to its last whole line that fitted,
    as the C sink does, say why, and return False."""
    kept = os.lseek(fd, 0, os.SEEK_END)
    done = 0
    try:
        while done < len(text):
            done += os.write(fd, text[done:])
    except OSError as exc:
        os.ftruncate(fd, kept + text.rfind(b"\n", 0, done) + 1)
        print(f"slfm csv sink: errno {exc.errno}: cannot write {path}: {exc.strerror}", file=sys.stderr)
        return False
    return True


if __name__ == "__main__":
    # The file is complete and closed: skip the interpreter's clean-up, the recorder waits for it
    # (measured: it waits ~2 ms at the end of a run this way, ~9 ms through the interpreter's exit).
    code = main(sys.argv[1:])
    sys.stderr.flush()
    os._exit(code)
