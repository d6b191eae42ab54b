"""Turn a validated :class:`~orchestrator.scenario.model.Scenario` into slave objects and a master."""

from __future__ import annotations

from orchestrator.engine.master import Master
from orchestrator.engine.slave import Slave
from orchestrator.errors import SimulationError, SlfmError, clip
from orchestrator.scenario.model import Scenario, SlaveConfig
from orchestrator.scenario.slave_types import slave_type


def make_slave(cfg: SlaveConfig) -> Slave:
    """The slave object for one configuration (not yet set up), made by its type's factory."""
    return slave_type(cfg.type).make(cfg)


def twin_report(cfg: SlaveConfig) -> dict[str, dict[str, float]]:
    """What a compiled twin's Python class reports for the same parameters (design-time bounds);
    nothing for other slaves."""
    if cfg.twin is None:
        return {}
    twin = cfg.twin(cfg.name)
    twin.params = twin.resolve_parameters(cfg.twin_values)
    twin.configure(twin.params)
    report: dict[str, dict[str, float]] = twin.report()
    return report


def make_slaves(scn: Scenario) -> dict[str, Slave]:
    """Every slave of ``scn``, made in scenario order.

    Raises
    ------
    SimulationError
        A slave's own code failed while it was made (named); the slaves made before it are closed.
    SlfmError
        What the slave reports on purpose (a missing compiler, an FMU that cannot be used).
    """
    made: dict[str, Slave] = {}
    try:
        for name, cfg in scn.slaves.items():
            try:
                made[name] = make_slave(cfg)
            except SlfmError:
                raise
            except Exception as exc:
                raise SimulationError(name, scn.t0, f"cannot be created: {type(exc).__name__}: {clip(exc)}") from exc
    except BaseException:
        for slave in made.values():
            slave.close()
        raise
    return made


def build_master(scn: Scenario, slaves: dict[str, Slave] | None = None, master_class: type[Master] = Master) -> Master:
    """A master for ``scn``; pass ``slaves`` to reuse already created slaves (sweeps, benchmarks).

    Slaves it makes itself are closed again if the master cannot be built.
    """
    own = slaves is None
    slaves = slaves or make_slaves(scn)
    try:
        return master_class(
            slaves,
            scn.connections,
            h=scn.h,
            t0=scn.t0,
            multiples={name: cfg.step_multiple for name, cfg in scn.slaves.items()},
            algorithm=scn.algorithm,
            record=scn.record,
        )
    except BaseException:
        if own:
            for slave in slaves.values():
                slave.close()
        raise


def start_values(scn: Scenario) -> dict[str, dict[str, object]]:
    """Parameter and start values per slave, as passed to :meth:`Master.initialize`."""
    return {name: dict(cfg.values) for name, cfg in scn.slaves.items()}
