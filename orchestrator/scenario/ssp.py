"""SSP files a scenario can read: parameter sets (.ssv) given to an FMU slave by ``parameters_from``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from orchestrator import files
from orchestrator.errors import clip


def read_parameter_set(file: Path) -> list[Any]:
    """The parameters of an SSP parameter set, checked against the SSP schema (FMPy's copy).

    Parameters
    ----------
    file : Path

    Returns
    -------
    list
        FMPy's parameter objects (``name``, ``type``, ``value``).

    Raises
    ------
    InputError
        The file is not a regular file or too large.
    ValueError
        The file is not a valid parameter set; the message is the schema's first complaint.
    """
    from fmpy.ssp.ssd import read_ssv

    files.read_input(file, "parameter set")  # a regular file of bounded size, before FMPy opens it
    try:
        return list(read_ssv(str(file), validate=True).parameters)
    except Exception as exc:  # lxml syntax errors, schema violations: FMPy raises both
        lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
        if len(lines) > 1 and lines[0].startswith("Failed to validate"):  # FMPy's heading names the .ssd
            lines = lines[1:]
        raise ValueError(
            f"{file} is not a valid SSP parameter set: {clip(lines[0]) if lines else type(exc).__name__}"
        ) from None
