"""What an FMU declares, read from its model description alone (no binary is loaded).

Every FMI 2.0 type (Real, Integer, Boolean, String, Enumeration) and every FMI 3.0 type (Float32/64,
Int8 to UInt64, Boolean, String, Binary, Enumeration) becomes a slave variable with its FMI 3.0 type
name; an FMI 3.0 array is declared whole (with its shape) and element by element (``y[1]``,
``A[2,3]``: 1-based, row-major, FMI's structured names). An FMI 3.0 Clock is a variable of type
``Clock`` (its interval and priority: orchestrator.slaves.fmu.clocks).
"""

from __future__ import annotations

import functools
import itertools
import os
import stat
from pathlib import Path
from typing import Any

from orchestrator.engine.slave import Variable
from orchestrator.engine.types import ALIASES, parse_start
from orchestrator.errors import FMUDescriptionError
from orchestrator.files import named, path_problem
from orchestrator.slaves.fmu.archive import check_archive

STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}
INTERFACES = ("co-simulation", "model-exchange", "scheduled-execution")
EXCHANGED = ("input", "output", "parameter", "structuralParameter")


def describe_fmu(path: str | Path) -> dict[str, Variable]:
    """Read an FMU's variables without loading its binary.

    Parameters
    ----------
    path : str or Path
        The .fmu file.

    Returns
    -------
    dict of str to Variable
        Inputs, outputs and parameters (arrays whole and by element); outputs carry whether they
        depend directly on an input.
    """
    return slave_variables(read_description(path))


def read_description(path: str | Path) -> Any:
    """The FMU's model description (FMPy's), or an FMUDescriptionError saying why it cannot be used.

    Parameters
    ----------
    path : str or Path
        The .fmu file.

    Returns
    -------
    fmpy.model_description.ModelDescription
    """
    path = Path(path)
    too_long = path_problem(path)
    if too_long:
        raise FMUDescriptionError(f"FMU file {too_long}")
    try:
        info = os.stat(path)
    except OSError:
        info = None
    if info is None or not stat.S_ISREG(info.st_mode):
        raise FMUDescriptionError(f"FMU file {named(path)} does not exist")
    # read once per version of the file: validation, the slave and each run of a sweep all ask
    return _read(str(path), info.st_ino, info.st_size, info.st_mtime_ns)


@functools.lru_cache(maxsize=64)
def _read(file: str, inode: int, size: int, mtime_ns: int) -> Any:
    from fmpy import read_model_description  # here: FMPy's start-up only where an FMU file is read

    path = Path(file)
    check_archive(path)  # an archive that could not be extracted safely is refused at validation already
    try:
        md = read_model_description(str(path), validate=False)
    except Exception as exc:  # FMPy raises several types for a broken archive or XML
        raise FMUDescriptionError(f"{path} is not a readable FMU: {exc}") from None
    if md.fmiVersion not in ("2.0", "3.0"):
        raise FMUDescriptionError(f"{path} is FMI {md.fmiVersion}; expected FMI 2.0 or 3.0")
    if not interfaces(md):
        raise FMUDescriptionError(
            f"{path} offers no interface; slfm runs Co-Simulation, Model Exchange and Scheduled Execution FMUs"
        )
    return md


def interfaces(md: Any) -> list[str]:
    """The interfaces an FMU offers, as scenarios name them (``co-simulation``, ``model-exchange``)."""
    offered = (md.coSimulation, md.modelExchange, getattr(md, "scheduledExecution", None))
    return [name for name, iface in zip(INTERFACES, offered) if iface is not None]


def effective_initial(causality: str, variability: str | None, initial: str | None) -> str | None:
    """``initial`` as declared, or the standard's default for its causality and variability (inputs and
    the independent variable have none, whatever a reader fills in)."""
    if causality in ("input", "independent"):
        return None
    if initial:
        return initial
    if causality in ("parameter", "structuralParameter") or variability == "constant":
        return "exact"
    if causality in ("output", "local", "calculatedParameter"):
        return "calculated"
    return None  # inputs and the independent variable have none


def element_names(name: str, shape: tuple[int, ...]) -> list[str]:
    """``name[1]``, ``name[2]``, ... (or ``name[1,1]``, ...) in row-major order."""
    return [f"{name}[{','.join(str(i + 1) for i in index)}]" for index in itertools.product(*(range(n) for n in shape))]


def flatten(value: Any) -> list[Any]:
    """A nested list (an array value in a scenario) in row-major order."""
    if isinstance(value, list | tuple):
        return [x for item in value for x in flatten(item)]
    return [value]


def slave_variables(md: Any) -> dict[str, Variable]:
    """The variables of a model description as the slave interface declares them."""
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    feedthrough: dict[str, bool] = {}
    assumed: set[str] = set()  # outputs of a Co-Simulation FMU whose feedthrough is not declared
    for unknown in md.outputs:
        deps = unknown.dependencies
        # No dependency list means "may depend on every input" (FMI 2.0, 3.3.3).
        feedthrough[unknown.variable.name] = True if deps is None else any(d.name in inputs for d in deps)
        if deps is None and inputs and md.coSimulation is not None:
            assumed.add(unknown.variable.name)
    if md.coSimulation is not None and inputs:  # an output the model structure leaves out: assumed too
        assumed.update(v.name for v in md.modelVariables if v.causality == "output" and v.name not in feedthrough)
    out: dict[str, Variable] = {}
    for v in md.modelVariables:
        if v.causality not in EXCHANGED:
            continue
        kind = ALIASES.get(v.type, v.type)
        unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
        shape = tuple(v.shape or ())
        causality = "parameter" if v.causality == "structuralParameter" else v.causality
        common = dict(
            causality=causality,
            unit=unit,
            type=kind,
            feedthrough=feedthrough.get(v.name, v.causality == "output"),
            dependencies_declared=v.name not in assumed,
            description=v.description or "",
            variability=v.variability,
            initial=effective_initial(v.causality, v.variability, v.initial),
        )
        starts = _starts(kind, v.start, shape)
        out[v.name] = Variable(name=v.name, start=starts[0] if not shape else None, shape=shape, **common)
        if shape:
            for i, element in enumerate(element_names(v.name, shape)):
                out[element] = Variable(name=element, start=starts[i], element_of=(v.name, i), **common)
    return out


def _starts(kind: str, text: str | None, shape: tuple[int, ...]) -> list[object]:
    """The start value of a scalar (a list of one), or of each element of an array."""
    size = 1
    for n in shape:
        size *= n
    if text in (None, ""):
        return [None] * size
    if kind in ("String",) and not shape:
        return [text]
    parts = str(text).split()
    if len(parts) == 1 and size > 1:
        parts = parts * size
    values = [parse_start(kind, p) for p in parts]
    return values + [None] * (size - len(values))
