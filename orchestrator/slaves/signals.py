"""Set-point and disturbance sources: Python slaves with one output ``y`` and no inputs."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from orchestrator import files
from orchestrator.engine.slave import Variable
from orchestrator.errors import InputError, TableError, clip, shown
from orchestrator.slaves.python import REQUIRED, Param, PythonSlave

_Y = (Variable("y", "output", description="signal value"),)


class Constant(PythonSlave):
    """y = value."""

    OUTPUTS = _Y
    PARAMETERS = {"value": Param(REQUIRED, "the constant value")}

    @classmethod
    def bound(cls, params: Mapping[str, Any]) -> float:
        return abs(params["value"])

    def configure(self, params: Mapping[str, Any]) -> None:
        self._y = (params["value"],)  # built once: no lookups per step

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        return self._y


class Step(PythonSlave):
    """y = before for t < time, after from t >= time."""

    OUTPUTS = _Y
    PARAMETERS = {
        "time": Param(0.0, "switching time (s)"),
        "before": Param(0.0, "value before the step"),
        "after": Param(REQUIRED, "value from the step on"),
    }

    @classmethod
    def bound(cls, params: Mapping[str, Any]) -> float:
        return max(abs(params["before"]), abs(params["after"]))

    def configure(self, params: Mapping[str, Any]) -> None:
        self._law = (params["before"], params["after"], params["time"])

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        before, after, time = self._law
        # Compare with a tolerance so a step at a communication point is seen at that point.
        return (after if t >= time - 1e-12 else before,)


class Ramp(PythonSlave):
    """y = offset + slope * (t - start) between start and stop, held outside."""

    OUTPUTS = _Y
    PARAMETERS = {
        "slope": Param(REQUIRED, "rate (unit/s)"),
        "start": Param(0.0, "start time (s)"),
        "stop": Param(math.inf, "time after which the value is held (s)", ge=0.0),
        "offset": Param(0.0, "value before start"),
    }

    @classmethod
    def bound(cls, params: Mapping[str, Any]) -> float:
        span = max(params["stop"] - params["start"], 0.0)
        return abs(params["offset"]) + (abs(params["slope"]) * span if params["slope"] else 0.0)

    def configure(self, params: Mapping[str, Any]) -> None:
        self._law = tuple(params[k] for k in ("start", "stop", "offset", "slope"))

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        start, stop, offset, slope = self._law
        return (offset + slope * min(max(t - start, 0.0), max(stop - start, 0.0)),)


class Sine(PythonSlave):
    """y = offset + amplitude * sin(2 pi frequency (t - start) + phase) from start on, offset before."""

    OUTPUTS = _Y
    PARAMETERS = {
        "amplitude": Param(REQUIRED, "amplitude"),
        "frequency": Param(REQUIRED, "frequency (Hz)", ge=0.0),
        "phase": Param(0.0, "phase (rad)"),
        "offset": Param(0.0, "offset"),
        "start": Param(0.0, "start time (s)"),
    }

    @classmethod
    def bound(cls, params: Mapping[str, Any]) -> float:
        return abs(params["offset"]) + abs(params["amplitude"])

    def configure(self, params: Mapping[str, Any]) -> None:
        self._law = tuple(params[k] for k in ("start", "offset", "amplitude", "frequency", "phase"))

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        start, offset, amplitude, frequency, phase = self._law
        if t < start:
            return (offset,)
        return (offset + amplitude * math.sin(2.0 * math.pi * frequency * (t - start) + phase),)


def read_table(path: Path, column: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Read a CSV with a header: first column time (strictly increasing), then values.

    Parameters
    ----------
    path : Path
        A regular text file of at most :data:`orchestrator.files.MAX_INPUT_BYTES`.
    column : str, optional
        The value column by header name (default: the second column).

    Returns
    -------
    tuple of ndarray
        Times and values, finite.

    Raises
    ------
    TableError
        Naming the file and, for a bad row, its line and what was found.
    """
    try:
        text = files.read_input(path, "table").decode("utf-8")
    except InputError as exc:
        raise TableError(str(exc)) from None
    except UnicodeDecodeError as exc:
        raise TableError(f"table {path} is not a text file (byte {exc.start} is not UTF-8): expected CSV") from None
    try:
        rows = [row for row in csv.reader(io.StringIO(text, newline="")) if row]
    except csv.Error as exc:
        raise TableError(f"table {path} is not valid CSV: {exc}") from None
    if len(rows) < 2:
        found = "nothing" if not rows else "only a header"
        raise TableError(f"table {path} needs a header line and at least one row of numbers; it has {found}")
    header = [h.strip() for h in rows[0]]
    col = 1 if column is None else (header.index(column) if column in header else -1)
    if col < 0 or col >= len(header):
        names = ", ".join(clip(h, 40) for h in header[:20])
        if column is None:
            raise TableError(f"table {path} has one column ({names}); expected time and a column of values")
        raise TableError(f"table {path} has no column {shown(column)} (columns: {names})")
    times: list[float] = []
    values: list[float] = []
    for lineno, row in enumerate(rows[1:], start=2):
        try:
            t, v = float(row[0]), float(row[col])
        except (ValueError, IndexError):
            raise TableError(
                f"{path}:{lineno}: expected numbers in columns 1 and {col + 1}, found {shown(row)}"
            ) from None
        if not (math.isfinite(t) and math.isfinite(v)):
            raise TableError(f"{path}:{lineno}: expected finite numbers, found {shown(row)}")
        if times and t <= times[-1]:
            raise TableError(f"{path}:{lineno}: the time column must increase strictly; {t:g} follows {times[-1]:g}")
        times.append(t)
        values.append(v)
    return np.array(times), np.array(values)


class Table(PythonSlave):
    """y from a CSV table (time in the first column), linear interpolation or zero-order hold, held at the ends."""

    OUTPUTS = _Y
    PARAMETERS = {
        "file": Param(REQUIRED, "CSV file, relative to the scenario file", kind="str"),
        "column": Param("", "column name (default: the second column)", kind="str"),
        "interpolation": Param("linear", "linear or hold", kind="str", choices=("linear", "hold")),
        "base_dir": Param(".", "folder that 'file' is relative to (set by the scenario loader)", kind="str"),
    }

    @classmethod
    def bound(cls, params: Mapping[str, Any]) -> float:
        _, values = read_table(Path(params["base_dir"]) / params["file"], params["column"] or None)
        return float(np.max(np.abs(values)))

    def configure(self, params: Mapping[str, Any]) -> None:
        path = Path(params["base_dir"]) / params["file"]
        self._t, self._v = read_table(path, params["column"] or None)
        self._hold = params["interpolation"] == "hold"

    @property
    def points(self) -> tuple[np.ndarray, np.ndarray, bool]:
        """The configured table: times, values, and True for zero-order hold (the native loop's copy)."""
        return self._t, self._v, self._hold

    def output(self, t: float, u: Sequence[float]) -> Sequence[float]:
        if self._hold:
            i = int(np.searchsorted(self._t, t + 1e-12, side="right")) - 1
            return (float(self._v[max(i, 0)]),)
        return (float(np.interp(t, self._t, self._v)),)


SIGNAL_TYPES: dict[str, type[PythonSlave]] = {
    "constant": Constant,
    "step": Step,
    "ramp": Ramp,
    "sine": Sine,
    "table": Table,
}
