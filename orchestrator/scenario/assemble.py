"""Turn a validated :class:`~orchestrator.scenario.model.Scenario` into slave objects and a master."""

from __future__ import annotations

from orchestrator.engine.master import Master
from orchestrator.engine.slave import Slave
from orchestrator.errors import SimulationError, SlfmError, clip
from orchestrator.scenario.model import Scenario, SlaveConfig
from orchestrator.slaves.fmu import open_fmu


def make_slave(cfg: SlaveConfig) -> Slave:
    """The slave object for one configuration (not yet set up)."""
    if cfg.type == "fmu" and cfg.sandbox_timeout is not None:
        from orchestrator.slaves.fmu.sandbox import SandboxedFMU

        return SandboxedFMU(
            cfg.name, cfg.fmu_file(), logging=cfg.logging, timeout=cfg.sandbox_timeout, options=cfg.fmu_options
        )
    if cfg.type == "fmu":
        return open_fmu(cfg.name, cfg.fmu_file(), logging=cfg.logging, **cfg.fmu_options)
    if cfg.type == "hil":
        from orchestrator.slaves.hil.bridge import HILSlave

        hil = dict(cfg.hil or {})
        emulator = hil.get("emulator")
        if emulator is not None and "plant" not in emulator:  # the emulator serves the slave's own FMU
            hil["emulator"] = {**emulator, "plant": str(cfg.fmu_file())}
        return HILSlave(cfg.name, cfg.variables, hil)
    assert cfg.cls is not None  # the validator guarantees a class for python slaves and signals
    return cfg.cls(cfg.name)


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


def build_master(scn: Scenario, slaves: dict[str, Slave] | None = None) -> Master:
    """A master for ``scn``; pass ``slaves`` to reuse already created slaves (sweeps, benchmarks).

    Slaves it makes itself are closed again if the master cannot be built.
    """
    own = slaves is None
    slaves = slaves or make_slaves(scn)
    try:
        return Master(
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
