"""FMUs as slaves: FMI 2.0 and 3.0 Co-Simulation (FMI 3.0 with event mode and clocks), Model Exchange,
FMI 3.0 Scheduled Execution, in-process or in a sandbox process."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from orchestrator.errors import FMUDescriptionError
from orchestrator.slaves.fmu.description import interfaces, read_description

if TYPE_CHECKING:  # the slaves import FMPy's FMI modules: only a run needs them, not a validation
    from orchestrator.slaves.fmu.fmi2 import FMUSlave


def choose_interface(path: str | Path, interface: str | None = None) -> str:
    """``interface`` if the FMU offers it; by default Co-Simulation when offered, else Model Exchange.

    Raises
    ------
    FMUDescriptionError
        The FMU does not offer the interface asked for.
    """
    offered = interfaces(read_description(path))
    if interface is None:
        return offered[0]
    if interface not in offered:
        raise FMUDescriptionError(f"{path} has no {interface} interface (it offers {', '.join(offered)})")
    return interface


def open_fmu(
    name: str,
    path: str | Path,
    logging: bool = False,
    interface: str | None = None,
    tolerance: float = 1e-6,
    max_step: float | None = None,
) -> FMUSlave:
    """The slave for an FMU file, FMI 2.0 or 3.0, Co-Simulation or Model Exchange.

    Parameters
    ----------
    name : str
    path : str or Path
    logging : bool
        The FMU's debug logging.
    interface : {"co-simulation", "model-exchange", "scheduled-execution"}, optional
        Default: Co-Simulation when the FMU offers it, else Model Exchange, else Scheduled Execution.
    tolerance, max_step : float
        Model Exchange: the integrator's relative tolerance and largest step (s).

    Raises
    ------
    FMUDescriptionError
        The file is missing, not an FMU, or does not offer the interface.
    """
    from orchestrator.slaves.fmu.events import EventFMU3Slave, ScheduledSlave
    from orchestrator.slaves.fmu.fmi2 import FMUSlave
    from orchestrator.slaves.fmu.fmi3 import FMU3Slave
    from orchestrator.slaves.fmu.me import ModelExchange3Slave, ModelExchangeSlave

    kind = choose_interface(path, interface)
    md = read_description(path)
    fmi3 = md.fmiVersion == "3.0"
    if kind == "model-exchange":
        cls = ModelExchange3Slave if fmi3 else ModelExchangeSlave
        return cls(name, path, logging, tolerance=tolerance, max_step=max_step)
    if kind == "scheduled-execution":
        return ScheduledSlave(name, path, logging)
    if fmi3 and md.coSimulation.hasEventMode:
        return EventFMU3Slave(name, path, logging)
    return FMU3Slave(name, path, logging) if fmi3 else FMUSlave(name, path, logging)
