"""Turn a validated :class:`~orchestrator.scenario.model.Scenario` into slave objects and a master."""

from __future__ import annotations

from orchestrator.engine.master import Master
from orchestrator.engine.slave import Slave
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


def build_master(scn: Scenario, slaves: dict[str, Slave] | None = None) -> Master:
    """A master for ``scn``; pass ``slaves`` to reuse already created slaves (sweeps, benchmarks)."""
    slaves = slaves or {name: make_slave(cfg) for name, cfg in scn.slaves.items()}
    return Master(
        slaves,
        scn.connections,
        h=scn.h,
        t0=scn.t0,
        multiples={name: cfg.step_multiple for name, cfg in scn.slaves.items()},
        algorithm=scn.algorithm,
        record=scn.record,
    )


def start_values(scn: Scenario) -> dict[str, dict[str, object]]:
    """Parameter and start values per slave, as passed to :meth:`Master.initialize`."""
    return {name: dict(cfg.values) for name, cfg in scn.slaves.items()}
