"""Recording signals that are not all floats: integers, Booleans, enumerations, strings, binaries.

:func:`make_recorder` gives the fast all-float :class:`~orchestrator.results.recorder.Recorder`
when every recorded signal is a float, and a :class:`TypedRecorder` otherwise. The typed one keeps
each value as it came and writes it as its type: integers and enumerations as integers, Booleans
and clocks (1 where the clock ticked) as 1 or 0, floats with ``repr`` (exact), strings quoted as
CSV needs, binaries as hexadecimal. In
results.mat integers keep their width, Booleans are logical, strings and binaries (hex) are cell
arrays. Rows are appended to results.csv every ``flush_rows`` rows from this process (no sink).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from orchestrator import files
from orchestrator.engine.slots import slot_getter
from orchestrator.engine.types import FLOATS, RANGES
from orchestrator.results.recorder import Recorder, header_line, mat_key, save_mat

_DTYPES = {
    "Float64": np.float64,
    "Float32": np.float32,
    "Int8": np.int8,
    "UInt8": np.uint8,
    "Int16": np.int16,
    "UInt16": np.uint16,
    "Int32": np.int32,
    "UInt32": np.uint32,
    "Int64": np.int64,
    "UInt64": np.uint64,
    "Enumeration": np.int64,
    "Boolean": np.bool_,
    "Clock": np.bool_,
}


def make_recorder(
    path: Path | None,
    names: Sequence[str],
    slots: Sequence[int],
    types: Sequence[str],
    n_steps: int,
    decimation: int = 1,
    flush_rows: int = 500,
) -> Recorder | TypedRecorder:
    """The recorder for these signals: the all-float one when it can be, the typed one otherwise."""
    if all(t in FLOATS for t in types):
        return Recorder(path, names, slots, n_steps, decimation, flush_rows)
    return TypedRecorder(path, names, slots, types, decimation, flush_rows)


def _cell(kind: str, value: Any) -> Any:
    if kind in ("Boolean", "Clock"):  # a clock's column: 1 where it ticked
        return 1 if value else 0
    if kind in RANGES:
        return int(value)
    if kind in FLOATS:
        return repr(float(value))
    if kind == "Binary":
        return bytes(value).hex()
    return value


class TypedRecorder:
    """An ``after_tick`` observer for signals of any type (parameters as for Recorder, plus ``types``)."""

    def __init__(
        self,
        path: Path | None,
        names: Sequence[str],
        slots: Sequence[int],
        types: Sequence[str],
        decimation: int = 1,
        flush_rows: int = 500,
    ) -> None:
        self.path = Path(path) if path is not None else None
        self.names, self.types = list(names), list(types)
        self.decimation = int(decimation)
        self._get = slot_getter(slots)
        self._rows: list[tuple] = []
        self._written = 0
        self._flush_rows = int(flush_rows)
        if self.path is not None:
            files.start(self.path, header_line(self.names).encode())

    @property
    def rows(self) -> int:
        """Rows recorded so far."""
        return len(self._rows)

    def __call__(self, k: int, t: float, values: list) -> None:
        if k % self.decimation:
            return
        self._rows.append((t, *self._get(values)))
        if len(self._rows) - self._written >= self._flush_rows:
            self.flush()

    def flush(self) -> None:
        """Append the rows not yet written to the CSV."""
        if self.path is None or self._written == len(self._rows):
            return
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        kinds = ["Float64", *self.types]
        for row in self._rows[self._written :]:
            writer.writerow([_cell(k, v) for k, v in zip(kinds, row)])
        files.append(self.path, buffer.getvalue().encode())
        self._written = len(self._rows)

    def close(self) -> None:
        """Write what is left; safe to call twice."""
        self.flush()

    def column(self, name: str) -> np.ndarray:
        """One recorded signal as an array of its type (strings and binaries: an object array)."""
        if name == "time":
            return np.array([r[0] for r in self._rows], dtype=float)
        i = 1 + self.names.index(name)
        kind = self.types[i - 1]
        values = [r[i] for r in self._rows]
        if kind in _DTYPES:
            return np.array(values, dtype=_DTYPES[kind])
        return np.array(values, dtype=object)

    @property
    def table(self) -> np.ndarray:
        """The rows as floats (column 0 is time); strings and binaries are NaN here."""
        out = np.full((len(self._rows), 1 + len(self.names)), math.nan)
        numeric = [i for i, k in enumerate(self.types, start=1) if k in _DTYPES]
        for r, row in enumerate(self._rows):
            out[r, 0] = row[0]
            for i in numeric:
                out[r, i] = float(row[i])
        return out

    def write_mat(self, path: Path) -> None:
        """MATLAB file: ``time``, one variable per signal with its type, ``signal_names``."""
        out: dict[str, object] = {"time": self.column("time")}
        for name, kind in zip(self.names, self.types):
            col = self.column(name)
            if kind == "Binary":
                col = np.array([bytes(v).hex() for v in col], dtype=object)
            out[mat_key(name)] = col
        out["signal_names"] = np.array(list(self.names), dtype=object)
        save_mat(path, out)
