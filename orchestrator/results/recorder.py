"""Recording: every sampled row is kept in memory and streamed to results.csv as the run goes.

Each tick packs one row of doubles into a preallocated byte buffer (one C call, ~0.4 us for 27
values; appending to an ``array`` took 1.2 us). Every ``flush_rows`` rows the new bytes are sent to
a separate process (orchestrator/results/csv_sink.c, or its Python twin orchestrator.results.csv_sink) that
formats them and appends whole lines to the CSV, on another core; a crash, a slave error, Ctrl-C
or even SIGKILL of the simulation leaves every row sent so far on disk, because the sink finishes
its input before it exits. Values are written as Python's ``repr`` writes them, the shortest text
that reads back to the same double. If the sink cannot be started or dies, the recorder formats
in-process instead, with ``repr``.

The C sink gets its payloads in memory shared with this process (orchestrator.results.sink_ring),
only the frames' headers through the pipe, and says when it has written each frame; the Python
sink gets them through the pipe. A loop that records faster than the sink formats (the native
engine's: a row costs the sink more than a step costs the loop) finds the sink behind at its next
flush (two chunks of rows not finished; through the pipe, a whole chunk still waiting in it) and
then formats that chunk itself, with the C sink's own code, and sends the text, so that both cores
share the formatting instead of the loop waiting for one. Near the run's end it does so as soon as
the rows still to come are fewer than those the sink has yet to format, so that the two finish
together. Once the C sink has written every frame, the CSV is complete and the run goes on
without waiting for the sink to exit.
"""

from __future__ import annotations

import csv
import ctypes
import fcntl
import io
import mmap
import os
import re
import struct
import subprocess
import sys
import tempfile
import termios
import zlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from orchestrator import files
from orchestrator.engine.slots import slot_getter
from orchestrator.errors import WriteError
from orchestrator.results.csv_sink import TEXT_FLAG, format_rows, frame_header
from orchestrator.results.csv_sink_build import formatter, sink_command, uses_ring
from orchestrator.results.sink_ring import SinkRing

_F_SETPIPE_SZ = 1031  # Linux: enlarge the pipe so the loop does not wait for the sink
_RING_MAX = 1 << 24  # bytes of the C sink's ring
_BEHIND = 2  # frames of rows the sink has not finished: one it formats, one waiting


class Recorder:
    """An ``after_tick`` observer writing ``results.csv``.

    Parameters
    ----------
    path : Path or None
        The CSV file (created or truncated; the header is written at once); None keeps the rows
        in memory only (sweeps).
    names : sequence of str
        Column names (``slave.variable``), after ``time``.
    slots : sequence of int
        Index of each column in the master's value list.
    n_steps : int
        Number of ticks of the run (sizes the buffer; it grows if more come).
    decimation : int
        Record every ``decimation``-th tick.
    flush_rows : int
        Rows per chunk sent to the CSV.
    sink : bool
        Format in a separate process (default); False formats in-process.
    ring : bool
        Hand the C sink its payloads in shared memory (default); False sends them through the
        pipe (for comparison: ``scripts/csv_stream_bench.py``).
    """

    def __init__(
        self,
        path: Path | None,
        names: Sequence[str],
        slots: Sequence[int],
        n_steps: int,
        decimation: int = 1,
        flush_rows: int = 500,
        sink: bool = True,
        ring: bool = True,
    ) -> None:
        self.path = Path(path) if path is not None else None
        self.names = list(names)
        self.decimation = int(decimation)
        self.width = 1 + len(self.names)
        self._row_bytes = 8 * self.width
        self._pack = struct.Struct(f"<{self.width}d").pack_into
        self._get = slot_getter(slots)
        # room for the whole run (at most 2^20 rows at first: a longer run grows the buffer as it goes)
        self._data = bytearray(self._row_bytes * min(max(int(n_steps), 0) // self.decimation + 2, 1 << 20))
        self._end = 0  # bytes of whole rows recorded
        self._last = self._row_bytes * (max(int(n_steps), 0) // self.decimation + 1)  # where the rows should end
        self._sent = 0  # bytes of them on their way to the CSV
        self._flush_bytes = self._row_bytes * int(flush_rows) if self.path is not None else 1 << 62
        self._table: np.ndarray | None = None
        self._columns: tuple[np.ndarray | None, dict[str, np.ndarray]] = (None, {})  # of that table
        self._proc: subprocess.Popen | None = None
        self._fd = -1
        self._write_failed = False
        self._formatter: ctypes.CDLL | None = None
        self._text = bytearray()  # the text of a chunk formatted here
        self._waiting = bytearray(4)  # FIONREAD's answer: bytes in the pipe the sink has not read
        self._ring: SinkRing | None = None
        self._abandoned = False  # a frame to the sink was cut short: the CSV on disk says how far it got
        if self.path is None:
            return
        files.start(self.path, header_line(self.names).encode())
        if sink:
            _reap()
            self._errors = tempfile.TemporaryFile()  # the sink's reason, should it fail to write
            self._formatter = formatter()  # the C sink's formatter, to share its work
            shared = self._ring = self._new_ring(int(flush_rows)) if ring else None
            try:
                self._proc = proc = subprocess.Popen(
                    sink_command(self.path.resolve(), self.width, shared),
                    stdin=subprocess.PIPE,
                    stderr=self._errors,
                    cwd=str(Path(__file__).resolve().parents[2]),
                    pass_fds=(shared.fd, shared.ack_write) if shared is not None else (),
                )
                assert proc.stdin is not None  # a pipe
                self._fd = proc.stdin.fileno()
                try:
                    fcntl.fcntl(self._fd, _F_SETPIPE_SZ, 1 << 20)
                except OSError:  # a smaller pipe only means the loop may wait for the sink
                    pass
            except OSError:
                self._proc = None
            if shared is not None:
                shared.started()
            if self._proc is None:
                self._formatter = None
                self._close_ring()

    def _new_ring(self, flush_rows: int) -> SinkRing | None:
        """The ring a C sink reads payloads from: room for four chunks of text, at most 16 MB (its
        pages are made when it is; a wider chunk goes through the pipe); None where there is no C
        sink or no shared memory."""
        if not uses_ring():
            return None
        chunk = self._row_bytes * flush_rows
        if self._formatter is not None:
            chunk = max(chunk, self._formatter.slfm_text_bytes(flush_rows * self.width))
        size = min(-(-4 * chunk // 4096) * 4096, _RING_MAX)
        try:
            return SinkRing(size)
        except OSError:
            return None

    def _close_ring(self) -> None:
        if self._ring is not None:
            self._ring.close()
            self._ring = None

    @property
    def rows(self) -> int:
        """Rows recorded so far."""
        return self._end // self._row_bytes

    def __call__(self, k: int, t: float, values: list) -> None:
        if k % self.decimation:
            return
        end = self._end
        if end == len(self._data):
            self._data.extend(bytes(end))  # more ticks than announced: double the buffer
        self._pack(self._data, end, t, *self._get(values))
        self._end = end = end + self._row_bytes
        if end - self._sent >= self._flush_bytes:
            self.flush()

    def flush(self) -> None:
        """Send every row not yet on its way to the CSV (nothing more once writing it failed: rows
        appended after the rows the failure lost would leave a gap in the table)."""
        if self._end == self._sent or self.path is None or self._write_failed:
            return
        if self._proc is not None and self._abandoned:  # no more frames: it writes what it got, this the rest
            self._sink_ended()
        if self._proc is not None:
            try:
                with memoryview(self._data)[self._sent : self._end] as rows:
                    if self._ring is not None and len(rows) <= self._ring.size // 4:
                        self._send_in_ring(rows, self._ring)
                    elif self._sink_is_behind():
                        self._send(self._format_here(rows), text=True)
                    else:
                        self._send(rows, text=False)
                self._sent = self._end
                return
            except OSError:  # the sink died: why?
                self._sink_ended()
            except BaseException:  # an interrupt in the middle of a frame: what the sink got is not known
                self._abandoned = True
                raise
        try:
            files.append(self.path, format_rows(self._data[self._sent : self._end], self.width))
        except WriteError:
            self._write_failed = True
            raise
        self._sent = self._end

    def _send_in_ring(self, rows: memoryview, ring: SinkRing) -> None:
        """One frame of rows, or of their text when the sink has not finished two frames of rows,
        its payload in the ring; OSError if the sink is gone."""
        n = len(rows) // 8
        frames, pending = ring.rows_unfinished()
        # near the end, rows the sink would format after the loop is done are formatted here meanwhile
        left = self._last - self._end  # bytes of rows to come, if the run is as long as announced
        if self._formatter is not None and (frames >= _BEHIND or (frames and 0 <= left <= pending)):
            need = self._formatter.slfm_text_bytes(n)
            if need <= ring.size // 4:
                offset, flags = ring.place(need)
                length = self._format(rows, ring.map, offset)
                self._write_header(ring.put(flags, length, rows=False) | TEXT_FLAG)
                return
        offset, flags = ring.place(len(rows))
        ring.map[offset : offset + len(rows)] = rows
        self._write_header(ring.put(flags, len(rows), rows=True))

    def _write_header(self, header: int) -> None:
        view = memoryview(header.to_bytes(8, "little"))
        while view:
            view = view[os.write(self._fd, view) :]

    def _sink_is_behind(self) -> bool:
        """Whether a whole chunk still waits in the pipe (and this process can format one)."""
        if self._formatter is None:
            return False
        try:
            fcntl.ioctl(self._fd, termios.FIONREAD, self._waiting)
        except OSError:  # no such query here: the sink formats everything
            self._formatter = None
            return False
        return int.from_bytes(self._waiting, sys.byteorder) >= self._flush_bytes

    def _format_here(self, rows: memoryview) -> memoryview:
        """The CSV text of whole rows in this process's own buffer."""
        assert self._formatter is not None  # only when _sink_is_behind said so
        need = self._formatter.slfm_text_bytes(len(rows) // 8)
        if len(self._text) < need:
            self._text = bytearray(need)
        return memoryview(self._text)[: self._format(rows, self._text, 0)]

    def _format(self, rows: memoryview, into: bytearray | mmap.mmap, offset: int) -> int:
        """Write the CSV text of whole rows at ``into[offset:]`` (room for ``slfm_text_bytes`` of
        their values) with the C sink's own formatter (the same bytes); returns its length."""
        assert self._formatter is not None  # only when there is one
        n = len(rows) // 8
        src = (ctypes.c_char * len(rows)).from_buffer(rows)
        out = (ctypes.c_char * self._formatter.slfm_text_bytes(n)).from_buffer(into, offset)
        length: int = self._formatter.slfm_format_rows(src, n, self.width, out)
        del src, out  # they pin the buffers
        return length

    def _send(self, payload: memoryview, text: bool) -> None:
        """One frame to the sink; OSError if its pipe is gone."""
        view = memoryview(frame_header(len(payload), text))
        while view:
            view = view[os.write(self._fd, view) :]
        view = payload
        while view:
            view = view[os.write(self._fd, view) :]
        if self._ring is not None:
            self._ring.piped(len(payload), rows=not text)
            self._ring.rows_unfinished()  # its acknowledgements read, so that their pipe never fills

    def _sink_ended(self) -> None:
        """After the sink's pipe broke or closed: its failure to write is ours; any other end of it
        (killed, no memory) leaves the formatting to this process, from the last whole row on disk."""
        proc, self._proc = self._proc, None
        assert proc is not None and proc.stdin is not None and self.path is not None  # only while the sink runs
        try:
            proc.stdin.close()
        except OSError:
            pass
        code = proc.wait()
        self._close_ring()
        abandoned, self._abandoned = self._abandoned, False
        self._errors.seek(0)
        message = self._errors.read().decode(errors="replace").strip()
        if code == 3:  # it could not write the file, and cut it back to its last whole row
            found = re.search(r"errno (\d+): cannot write .*: (.*)$", message)
            why = files.reason(OSError(int(found[1]), found[2])) if found else "the CSV sink could not write it"
            self._write_failed = True
            raise WriteError(self.path, why)
        if code != 0 or abandoned:
            on_disk = _whole_rows(self.path)
            self._sent = min(on_disk, self.rows) * self._row_bytes

    def close(self) -> None:
        """Flush, then wait until the CSV is complete; safe to call twice.

        Raises
        ------
        WriteError
            The CSV could not be written (a full disk, a file-size limit); it holds every whole row
            written before.
        """
        try:
            self.flush()
        finally:
            if self._proc is not None and (self._abandoned or not self._sink_finished()):
                self._sink_ended()
                self.flush()  # what a sink that ended early did not write

    def _sink_finished(self) -> bool:
        """Whether the sink acknowledged every frame: the CSV is complete, and the sink is left to
        exit by itself (reaped later); False if it ended first, or has no ring to say so."""
        if self._ring is None:
            return False
        try:
            self._ring.wait_all()
        except OSError:
            return False
        proc, self._proc = self._proc, None
        assert proc is not None and proc.stdin is not None  # only while the sink runs
        try:
            proc.stdin.close()
        except OSError:
            pass
        self._errors.close()
        assert self._ring is not None  # checked above
        _exiting.append((proc, self._ring))  # unmapped once the sink is gone (it takes longer than the rest of close)
        self._ring = None
        return True

    @property
    def table(self) -> np.ndarray:
        """The recorded rows: column 0 is time."""
        if self._table is None or len(self._table) != self.rows:
            # A copy: a view would pin the buffer, which must stay free to grow.
            self._table = np.frombuffer(self._data[: self._end], dtype=float).reshape(-1, self.width)
        return self._table

    def column(self, name: str) -> np.ndarray:
        """One recorded signal by ``slave.variable`` name (or ``time``), contiguous (the metrics' passes
        over a long run's column cost up to half again as much on a strided view of the table)."""
        table = self.table
        if self._columns[0] is not table:
            self._columns = (table, {})
        found = self._columns[1].get(name)
        if found is None:
            index = 0 if name == "time" else 1 + self.names.index(name)
            found = self._columns[1][name] = np.ascontiguousarray(table[:, index])
        return found

    def write_mat(self, path: Path) -> None:
        """Write the recorded rows as a MATLAB file: ``time``, one variable per signal, ``signal_names``."""
        write_mat(path, self.names, self.table)


_exiting: list[tuple[subprocess.Popen, SinkRing]] = []  # sinks that finished their CSV and exit on their own


def _reap() -> None:
    """Collect the exit status of every sink in ``_exiting`` that has exited, and close its ring."""
    running = []
    for proc, ring in _exiting:
        if proc.poll() is None:
            running.append((proc, ring))
        else:
            ring.close()
    _exiting[:] = running


def _whole_rows(path: Path) -> int:
    """Cut a CSV back to its last complete line (a writer killed mid-line); the data rows it holds.

    Raises
    ------
    WriteError
    """
    try:
        with open(path, "rb+") as fh:
            data = fh.read()
            end = data.rfind(b"\n") + 1
            fh.truncate(end)
    except OSError as exc:
        raise WriteError(path, files.reason(exc)) from None
    return max(data.count(b"\n", 0, end) - 1, 0)


def header_line(names: Sequence[str]) -> str:
    """The CSV header: ``time`` and the signal names, quoted where CSV needs it (``a.M[1,2]``)."""
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerow(["time", *names])
    return buffer.getvalue()


def mat_key(name: str) -> str:
    """A signal's variable name in results.mat: ``slave.var`` becomes ``slave_var`` (MATLAB names)."""
    key = name.replace(".", "_").replace("(", "_").replace(")", "").replace("[", "_").replace("]", "")
    return key.replace(",", "_")[:63]


def write_mat(path: Path, names: Sequence[str], table: np.ndarray) -> None:
    """MATLAB v5 file with ``time``, one vector per signal (dots become ``_``) and ``signal_names``."""
    out: dict[str, object] = {"time": table[:, 0]}
    for i, name in enumerate(names):
        out[mat_key(name)] = table[:, 1 + i]
    out["signal_names"] = np.array(list(names), dtype=object)
    save_mat(path, out)


def save_mat(path: Path, variables: dict[str, object]) -> None:
    """A MATLAB file written whole or not at all (a full disk leaves no half file to misread)."""
    data = mat5(variables)
    if data is None:  # other types than float columns and names: SciPy's writer (its start-up too)
        buffer = io.BytesIO()
        import scipy.io

        # scipy-stubs name only paths, but savemat writes to any binary file object (its docs say so)
        scipy.io.savemat(buffer, variables, do_compression=True, oned_as="column")  # type: ignore[arg-type]
        data = buffer.getvalue()
    files.write_atomic(path, data)


_MI_INT8, _MI_INT32, _MI_UINT32, _MI_UINT16, _MI_DOUBLE, _MI_MATRIX, _MI_COMPRESSED = 1, 5, 6, 4, 9, 14, 15
_MX_CELL, _MX_CHAR, _MX_DOUBLE = 1, 4, 6


def _element(kind: int, data: bytes) -> bytes:
    """A MAT-file data element: its tag, its data, padding to 8 bytes."""
    return struct.pack("<II", kind, len(data)) + data + b"\0" * (-len(data) % 8)


def _matrix(name: str, cls: int, shape: tuple[int, int], body: bytes) -> bytes:
    head = _element(_MI_UINT32, struct.pack("<II", cls, 0)) + _element(_MI_INT32, struct.pack("<ii", *shape))
    return _element(_MI_MATRIX, head + _element(_MI_INT8, name.encode("ascii")) + body)


def mat5(variables: dict[str, object]) -> bytes | None:
    """A compressed MATLAB 5 file of float columns (as n x 1 doubles) and arrays of names (as n x 1
    cells of text), without SciPy; None for anything else.

    What ``scipy.io.savemat(..., do_compression=True, oned_as="column")`` writes for the same
    variables reads back the same with ``scipy.io.loadmat`` (tests/test_systems.py).
    """
    parts = []
    for name, value in variables.items():
        if not isinstance(value, np.ndarray) or value.ndim != 1 or not name.isascii():
            return None
        if value.dtype == np.float64:
            column = np.ascontiguousarray(value, dtype="<f8").tobytes()
            parts.append(_matrix(name, _MX_DOUBLE, (len(value), 1), _element(_MI_DOUBLE, column)))
        elif value.dtype == object and all(isinstance(v, str) and v and v.isascii() for v in value):
            cells = b"".join(
                _matrix("", _MX_CHAR, (1, len(v)), _element(_MI_UINT16, v.encode("utf-16-le"))) for v in value
            )
            parts.append(_matrix(name, _MX_CELL, (len(value), 1), cells))
        else:
            return None
    text = b"MATLAB 5.0 MAT-file Platform: posix, Created by: slfm-cosim"
    header = text.ljust(116, b" ") + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM"
    out = [header]
    for part in parts:
        packed = zlib.compress(part)
        out.append(struct.pack("<II", _MI_COMPRESSED, len(packed)) + packed)
    return b"".join(out)


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """Read a results.csv back: column names (``time`` first) and the numbers.

    A last line cut short (a run killed while writing) is ignored, so the file is always readable.
    """
    with open(path) as fh:
        header = next(csv.reader([fh.readline()]))
        rows = []
        for line in fh:
            if not line.endswith("\n"):
                break
            rows.append([float(x) for x in line.split(",")])
    return header, np.array(rows).reshape(-1, len(header))
