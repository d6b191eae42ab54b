"""Recording: every sampled row is kept in memory and streamed to results.csv as the run goes.

Rows go into a flat array of doubles (one C-level append per tick). Every ``flush_rows`` rows the
new ones are sent, as raw bytes, to a separate process (orchestrator.csv_sink) that formats them
and appends whole lines to the CSV. The text formatting, the dearest part of recording, thus runs
on another core; a crash, a slave error, Ctrl-C or even SIGKILL of the simulation leaves every row
sent so far on disk, because the sink finishes its input before it exits. Values are written with
``repr``, the shortest text that reads back to the same double. If the sink cannot be started or
dies, the recorder formats in-process instead, with the same function.
"""

from __future__ import annotations

import fcntl
import operator
import os
import subprocess
import sys
from array import array
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import scipy.io

from orchestrator.csv_sink import format_rows

_F_SETPIPE_SZ = 1031  # Linux: enlarge the pipe so the loop does not wait for the sink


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
        Number of ticks of the run (a hint; the recorder grows as needed).
    decimation : int
        Record every ``decimation``-th tick.
    flush_rows : int
        Rows per chunk sent to the CSV.
    sink : bool
        Format in a separate process (default); False formats in-process.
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
    ) -> None:
        self.path = Path(path) if path is not None else None
        self.names = list(names)
        self.decimation = int(decimation)
        self.flush_rows = int(flush_rows)
        self.width = 1 + len(self.names)
        self._buf = array("d")
        self.rows = 0
        self.written = 0
        self._table: np.ndarray | None = None
        if len(slots) > 1:
            self._get = operator.itemgetter(*slots)
        else:
            self._get = (lambda v, i=slots[0]: (v[i],)) if slots else (lambda v: ())
        self._proc: subprocess.Popen | None = None
        self._fd = -1
        if self.path is None:
            self.flush_rows = 1 << 62  # nothing to stream
            return
        with open(self.path, "w") as fh:
            fh.write(",".join(["time", *self.names]) + "\n")
        if sink:
            try:
                self._proc = subprocess.Popen(
                    [sys.executable, "-m", "orchestrator.csv_sink", str(self.path.resolve()), str(self.width)],
                    stdin=subprocess.PIPE,
                    cwd=str(Path(__file__).resolve().parents[1]),
                )
                self._fd = self._proc.stdin.fileno()
                try:
                    fcntl.fcntl(self._fd, _F_SETPIPE_SZ, 1 << 20)
                except OSError:  # a smaller pipe only means the loop may wait for the sink
                    pass
            except OSError:
                self._proc = None

    def __call__(self, k: int, t: float, values: list) -> None:
        if k % self.decimation:
            return
        buf = self._buf
        buf.append(t)
        buf.extend(self._get(values))
        self.rows += 1
        if self.rows - self.written >= self.flush_rows:
            self.flush()

    def flush(self) -> None:
        """Send every row not yet on its way to the CSV."""
        if self.rows == self.written or self.path is None:
            return
        data = self._buf[self.written * self.width : self.rows * self.width].tobytes()
        self.written = self.rows
        if self._proc is not None:
            try:
                view = memoryview(data)
                while view:
                    view = view[os.write(self._fd, view) :]
                return
            except OSError:  # the sink died: keep recording, format here
                self._proc = None
        with open(self.path, "ab") as fh:
            fh.write(format_rows(data, self.width))

    def close(self) -> None:
        """Flush, then wait until the CSV is complete; safe to call twice."""
        self.flush()
        if self._proc is not None:
            self._proc.stdin.close()
            self._proc.wait()
            self._proc = None

    @property
    def table(self) -> np.ndarray:
        """The recorded rows: column 0 is time."""
        if self._table is None or len(self._table) != self.rows:
            self._table = np.frombuffer(self._buf.tobytes(), dtype=float).reshape(-1, self.width)
        return self._table

    def column(self, name: str) -> np.ndarray:
        """One recorded signal by ``slave.variable`` name (or ``time``)."""
        if name == "time":
            return self.table[:, 0]
        return self.table[:, 1 + self.names.index(name)]

    def write_mat(self, path: Path) -> None:
        """Write the recorded rows as a MATLAB file: ``time``, one variable per signal, ``signal_names``."""
        write_mat(path, self.names, self.table)


def write_mat(path: Path, names: Sequence[str], table: np.ndarray) -> None:
    """MATLAB v5 file with ``time``, one vector per signal (dots become ``_``) and ``signal_names``."""
    out: dict[str, object] = {"time": table[:, 0]}
    for i, name in enumerate(names):
        key = name.replace(".", "_").replace("(", "_").replace(")", "")[:63]
        out[key] = table[:, 1 + i]
    out["signal_names"] = np.array(list(names), dtype=object)
    scipy.io.savemat(path, out, do_compression=True, oned_as="column")


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """Read a results.csv back: column names (``time`` first) and the numbers.

    A last line cut short (a run killed while writing) is ignored, so the file is always readable.
    """
    with open(path) as fh:
        header = fh.readline().rstrip("\n").split(",")
        rows = []
        for line in fh:
            if not line.endswith("\n"):
                break
            rows.append([float(x) for x in line.split(",")])
    return header, np.array(rows).reshape(-1, len(header))
