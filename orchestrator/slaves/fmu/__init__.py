"""FMUs as slaves: FMI 2.0 and 3.0 Co-Simulation, in-process or in a sandbox process."""

from __future__ import annotations

from pathlib import Path

from orchestrator.slaves.fmu.description import read_description
from orchestrator.slaves.fmu.fmi2 import FMUSlave
from orchestrator.slaves.fmu.fmi3 import FMU3Slave


def open_fmu(name: str, path: str | Path, logging: bool = False) -> FMUSlave:
    """The slave for an FMU file: :class:`FMUSlave` for FMI 2.0, ``FMU3Slave`` for FMI 3.0.

    Raises
    ------
    FMUDescriptionError
        The file is missing, not an FMU, or has no FMI 2.0 / 3.0 Co-Simulation.
    """
    if read_description(path).fmiVersion == "3.0":
        return FMU3Slave(name, path, logging)
    return FMUSlave(name, path, logging)
