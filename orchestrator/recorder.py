"""Recording: every sampled row goes into a preallocated table and is streamed to CSV in chunks.

The CSV is written as the run goes (one ``write`` of whole lines per chunk), so a crash, a slave
error, Ctrl-C or even SIGKILL leaves every row up to the last chunk on disk. Values are written with
``repr``, the shortest text that reads back to the same double.
"""

from __future__ import annotations

import operator
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import scipy.io


class Recorder:
    """An ``after_tick`` observer writing ``results.csv``.

    Parameters
    ----------
    path : Path
        The CSV file (created or truncated).
    names : sequence of str
        Column names (``slave.variable``), after ``time``.
    slots : sequence of int
        Index of each column in the master's value list.
    n_steps : int
        Number of ticks of the run (rows are preallocated for ticks 0..n_steps).
    decimation : int
        Record every ``decimation``-th tick.
    flush_rows : int
        Rows per CSV write.
    """

    def __init__(
        self,
        path: Path,
        names: Sequence[str],
        slots: Sequence[int],
        n_steps: int,
        decimation: int = 1,
        flush_rows: int = 500,
    ) -> None:
        self.path = Path(path)
        self.names = list(names)
        self.decimation = int(decimation)
        self.flush_rows = int(flush_rows)
        self.data = np.empty((n_steps // self.decimation + 1, 1 + len(self.names)))
        self.rows = 0
        self.written = 0
        self._get = operator.itemgetter(*slots) if len(slots) > 1 else (lambda v, i=slots[0]: (v[i],))
        self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.write(self._fd, (",".join(["time", *self.names]) + "\n").encode())

    def __call__(self, k: int, t: float, values: list) -> None:
        if k % self.decimation:
            return
        row = self.data[self.rows]
        row[0] = t
        row[1:] = self._get(values)
        self.rows += 1
        if self.rows - self.written >= self.flush_rows:
            self.flush()

    def flush(self) -> None:
        """Append every row not yet on disk."""
        if self.rows == self.written or self._fd < 0:
            return
        block = self.data[self.written : self.rows].tolist()
        text = "".join(",".join(map(repr, row)) + "\n" for row in block)
        os.write(self._fd, text.encode())
        self.written = self.rows

    def close(self) -> None:
        """Flush and close; safe to call twice."""
        if self._fd >= 0:
            self.flush()
            os.close(self._fd)
            self._fd = -1

    @property
    def table(self) -> np.ndarray:
        """The recorded rows: column 0 is time."""
        return self.data[: self.rows]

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
