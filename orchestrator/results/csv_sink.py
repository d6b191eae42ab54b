"""The process that turns recorded rows into CSV text, off the simulation loop: the Python
fallback of the C sink (orchestrator/results/csv_sink.c, see orchestrator.results.csv_sink_build), same text.

The recorder writes raw little-endian float64 rows to this process's standard input; each chunk
is formatted and appended to the CSV with one write of whole lines.

It ignores SIGINT and SIGTERM (a Ctrl-C reaches the whole process group) and ends when its
input closes, so whatever the simulation sent is on disk even if the simulation was killed.

Usage: ``python -m orchestrator.results.csv_sink FILE COLUMNS`` (the header is already in FILE).
"""

from __future__ import annotations

import io
import os
import signal
import struct
import sys
from typing import cast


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
    while True:
        data = stdin.read1(1 << 20)
        if not data:
            break
        data = pending + data
        whole = len(data) - len(data) % row_bytes
        pending = data[whole:]
        if whole:
            kept = os.lseek(fd, 0, os.SEEK_END)
            text = format_rows(data[:whole], columns)
            done = 0
            try:
                while done < len(text):
                    done += os.write(fd, text[done:])
            except OSError as exc:  # cut back to the last whole row that fitted, as the C sink does
                os.ftruncate(fd, kept + text.rfind(b"\n", 0, done) + 1)
                print(f"slfm csv sink: errno {exc.errno}: cannot write {path}: {exc.strerror}", file=sys.stderr)
                return 3
    os.close(fd)
    return 0


if __name__ == "__main__":
    # The file is complete and closed: skip the interpreter's clean-up, the recorder waits for it
    # (measured: it waits ~2 ms at the end of a run this way, ~9 ms through the interpreter's exit).
    code = main(sys.argv[1:])
    sys.stderr.flush()
    os._exit(code)
