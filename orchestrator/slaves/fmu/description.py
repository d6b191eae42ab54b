"""What an FMU declares, read from its model description alone (no binary is loaded)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fmpy import read_model_description

from orchestrator.engine.slave import Variable
from orchestrator.errors import FMUDescriptionError

STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}
# FMI type -> the slave interface's; FMI 3.0's Float64 is what FMI 2.0 calls Real.
_INTEGERS = ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")
_TYPES = {"Real": "Real", "Float64": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"}
_TYPES.update(dict.fromkeys(_INTEGERS, "Integer"))


def describe_fmu(path: str | Path) -> dict[str, Variable]:
    """Read an FMU's variables without loading its binary.

    Parameters
    ----------
    path : str or Path
        The .fmu file.

    Returns
    -------
    dict of str to Variable
        Inputs, outputs and parameters; outputs carry whether they depend directly on an input.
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
    if not path.is_file():
        raise FMUDescriptionError(f"FMU file {path} does not exist")
    try:
        md = read_model_description(str(path), validate=False)
    except Exception as exc:  # FMPy raises several types for a broken archive or XML
        raise FMUDescriptionError(f"{path} is not a readable FMU: {exc}") from None
    if md.fmiVersion not in ("2.0", "3.0") or md.coSimulation is None:
        raise FMUDescriptionError(
            f"{path} is FMI {md.fmiVersion} {'with' if md.coSimulation else 'without'} Co-Simulation; "
            "expected FMI 2.0 or 3.0 Co-Simulation"
        )
    return md


def slave_variables(md: Any) -> dict[str, Variable]:
    """The variables of a model description as the slave interface declares them."""
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    feedthrough: dict[str, bool] = {}
    for unknown in md.outputs:
        deps = unknown.dependencies
        # No dependency list means "may depend on every input" (FMI 2.0, 3.3.3).
        feedthrough[unknown.variable.name] = True if deps is None else any(d.name in inputs for d in deps)
    out: dict[str, Variable] = {}
    for v in md.modelVariables:
        if v.causality not in ("input", "output", "parameter") or v.type not in _TYPES or v.dimensions:
            continue  # arrays (FMI 3.0 dimensions) and strings, binaries, clocks cannot be exchanged
        unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
        start = float(v.start) if v.start not in (None, "") and v.type != "Boolean" else None
        out[v.name] = Variable(
            name=v.name,
            causality=v.causality,
            unit=unit,
            type=_TYPES[v.type],
            start=start,
            feedthrough=feedthrough.get(v.name, v.causality == "output"),
            description=v.description or "",
            variability=v.variability,
            initial=v.initial,
        )
    return out
