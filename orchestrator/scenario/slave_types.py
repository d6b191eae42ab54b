"""The slave types a scenario can name (``type: NAME``): the engine's own and the plugins'.

Each type is one :class:`~orchestrator.plugins.SlaveType` record: the keys it adds to a slave's
mapping, how those are checked and resolved into a :class:`~orchestrator.scenario.model.SlaveConfig`,
how the slave object is made, and what sweeps, pacing and the native engine may do with it. The
engine's own types (``fmu``, ``python``, ``hil`` and ``signal``, the sources of the ``signals:``
section) are registered here through the same ``add_slave_type`` call a plugin uses; a plugin's type
is looked up only when a scenario names a type the engine does not have, so a scenario made of
the engine's own types loads no plugin.
"""

from __future__ import annotations

from typing import Any

from orchestrator import plugins
from orchestrator.engine.slave import Slave
from orchestrator.errors import InputError
from orchestrator.scenario.schema import Bool, Enum, Field, MapOf, Num, Obj, Spec, Str, did_you_mean, found
from orchestrator.slaves.dcp.master import DCPSettings
from orchestrator.slaves.hil.bridge import HILSettings

COMMON = {
    "type": Field(Str(), required=True, doc="what runs it: fmu, python, hil, dcp, or a type a plugin registers"),
    "parameters": Field(MapOf(Spec()), default={}, doc="parameter values by name"),
    "initial": Field(MapOf(Spec()), default={}, doc="start values of inputs, outputs or states"),
    "step_multiple": Field(Num(integer=True, ge=1), default=1, doc="step every k communication steps"),
}
"""The keys every slave has, whatever its type."""

_FMU_FILE = Field(Str(), doc="fmu, hil, dcp: an FMU file (relative to this file) or builtin:NAME")
_PARAMETERS_FROM = Field(Str(), doc="fmu: an SSP parameter set (.ssv), under explicit parameters")
FMU_OPTIONS = {
    "fmu": _FMU_FILE,
    "parameters_from": _PARAMETERS_FROM,
    "logging": Field(Bool(), default=False, doc="fmu: the FMU's debug logging"),
    "sandbox": Field(Bool(), default=False, doc="fmu: run the FMU in a child process (a crash is an error)"),
    "sandbox_timeout": Field(Num(gt=0.0), default=30.0, doc="seconds without an answer before a sandbox is hung"),
    "interface": Field(
        Enum(("co-simulation", "model-exchange", "scheduled-execution")),
        doc="fmu: which interface runs (default: Co-Simulation if offered, else Model Exchange, else "
        "Scheduled Execution)",
    ),
    "tolerance": Field(Num(gt=0.0), default=1e-6, doc="model-exchange: relative tolerance of the integrator"),
    "max_step": Field(Num(gt=0.0), doc="model-exchange: largest internal step of the integrator (s)"),
    "sample": Field(
        Num(gt=0.0),
        doc="fmu, a builtin:NAME with a sampled build (the compiled laws): its FMI 3.0 build whose input "
        "clock 'sample' ticks every this many seconds, the law running at the ticks only",
    ),
}
PYTHON_OPTIONS = {"class": Field(Str(), doc="python: package.module:Class, a subclass of PythonSlave")}
HIL_OPTIONS = {
    "fmu": _FMU_FILE,
    "parameters_from": _PARAMETERS_FROM,
    "hil": Field(Obj.of(HILSettings), doc="hil: the link to the rig"),
}
DCP_OPTIONS = {
    "fmu": _FMU_FILE,
    "dcp": Field(Obj.of(DCPSettings), doc="dcp: the link to a DCP 1.0 slave over UDP/IPv4"),
}


def _configure_fmu(ck: Any, name: str, spec: dict[str, Any], model: Any) -> Any:
    from orchestrator.scenario.checks.slaves import fmu_slave  # the checks import the schema, which imports this

    return fmu_slave(ck, name, spec, model)


def _configure_python(ck: Any, name: str, spec: dict[str, Any], model: Any) -> Any:
    from orchestrator.scenario.checks.slaves import python_slave

    return python_slave(ck, name, spec, model)


def _configure_hil(ck: Any, name: str, spec: dict[str, Any], model: Any) -> Any:
    from orchestrator.scenario.checks.slaves import check_hil, fmu_slave

    # a bad hil section is reported, but the slave keeps its interface (from its fmu reference) so
    # that connections and records are still checked against it
    check_hil(ck, ("slaves", name), spec.get("hil"))
    return fmu_slave(ck, name, spec, model)


def _configure_dcp(ck: Any, name: str, spec: dict[str, Any], model: Any) -> Any:
    from orchestrator.scenario.checks.dcp import check_dcp_slave
    from orchestrator.scenario.checks.slaves import check_hil, fmu_slave

    return check_dcp_slave(ck, name, spec, model, fmu_slave, check_hil)


def _no_configure(ck: Any, name: str, spec: dict[str, Any], model: Any) -> Any:
    raise InputError("signal sources are configured from the signals section")


def _make_fmu(cfg: Any) -> Slave:
    from orchestrator.slaves.fmu import open_fmu

    if cfg.sandbox_timeout is not None:
        from orchestrator.slaves.fmu.sandbox import SandboxedFMU

        return SandboxedFMU(
            cfg.name, cfg.fmu_file(), logging=cfg.logging, timeout=cfg.sandbox_timeout, options=cfg.fmu_options
        )
    return open_fmu(cfg.name, cfg.fmu_file(), logging=cfg.logging, **cfg.fmu_options)


def _make_hil(cfg: Any) -> Slave:
    from orchestrator.slaves.hil.bridge import HILSlave

    hil = dict(cfg.hil or {})
    emulator = hil.get("emulator")
    if emulator is not None and "plant" not in emulator:  # the emulator serves the slave's own FMU
        hil["emulator"] = {**emulator, "plant": str(cfg.fmu_file())}
    return HILSlave(cfg.name, cfg.variables, hil)


def _make_dcp(cfg: Any) -> Slave:
    from orchestrator.slaves.dcp.master import make_master

    dcp = cfg.options.get("dcp") or {}
    return make_master(cfg.name, cfg.variables, dcp, str(cfg.fmu_file()) if dcp.get("emulator") is not None else None)


def _make_class(cfg: Any) -> Slave:
    return cfg.cls(cfg.name)


def _native_fmu(cfg: Any) -> str | None:
    if cfg.sandbox_timeout is not None:
        return "runs in a sandbox process"
    if cfg.interface == "model-exchange":
        return "is a Model Exchange FMU (the native loop steps Co-Simulation FMUs)"
    return None


def _native_python(cfg: Any) -> str | None:
    cls = cfg.cls
    return f"is a Python slave ({cls.__module__}:{cls.__qualname__})" if cls is not None else "is a Python slave"


def _native_hil(cfg: Any) -> str | None:
    return "is a hardware bridge"


def _native_signal(cfg: Any) -> str | None:
    from orchestrator.slaves.signals import Constant, Ramp, Sine, Step, Table

    return None if cfg.cls in (Constant, Step, Ramp, Sine, Table) else _native_python(cfg)


def register(registry: plugins.Registry) -> None:
    """Register the engine's own slave types on ``registry``."""
    registry.add_slave_type(
        plugins.SlaveType(
            "fmu",
            "an FMI 2.0 or 3.0 FMU (Co-Simulation or Model Exchange), a file or builtin:NAME",
            FMU_OPTIONS,
            _configure_fmu,
            _make_fmu,
            reusable=True,
            native=_native_fmu,
        )
    )
    registry.add_slave_type(
        plugins.SlaveType(
            "python",
            "a PythonSlave subclass (package.module:Class)",
            PYTHON_OPTIONS,
            _configure_python,
            _make_class,
            native=_native_python,
        )
    )
    registry.add_slave_type(
        plugins.SlaveType(
            "hil",
            "a rig (or its emulator) over the HIL protocol, with the interface of an FMU",
            HIL_OPTIONS,
            _configure_hil,
            _make_hil,
            realtime=True,
            native=_native_hil,
        )
    )
    registry.add_slave_type(
        plugins.SlaveType(
            "dcp",
            "a DCP 1.0 slave over UDP/IPv4 (a rig, a tool, or our own in front of an FMU), from its .dcpx",
            DCP_OPTIONS,
            _configure_dcp,
            _make_dcp,
            realtime=True,  # SRT; a slave in NRT is stepped in lock-step, unpaced
        )
    )
    registry.add_slave_type(
        plugins.SlaveType(
            "signal",
            "a source of the signals section (constant, step, ramp, sine, table)",
            {},
            _no_configure,
            _make_class,
            native=_native_signal,
        )
    )


_CORE: plugins.Registry | None = None


def _core() -> plugins.Registry:
    global _CORE
    if _CORE is None:
        _CORE = plugins.Registry()
        register(_CORE)
    return _CORE


def configure(ck: Any, name: str, spec: dict[str, Any], model: Any) -> Any:
    """A slave's configuration by its type's ``configure``, with its type's own keys as ``options``;
    None if it has problems (recorded on ``ck``)."""
    cfg = slave_type(spec["type"]).configure(ck, name, spec, model)
    if cfg is not None:
        cfg.options = {k: v for k, v in spec.items() if k not in COMMON}
    return cfg


def engine_types() -> dict[str, plugins.SlaveType]:
    """The engine's own slave types (``signal`` is not a ``type:`` a slave can name)."""
    return {n: t for n, t in _core().slave_types.items() if n != "signal"}


def slave_type(name: str) -> plugins.SlaveType:
    """The slave type called ``name``: the engine's own, else a plugin's (plugins load only then).

    Raises
    ------
    PluginError
        No such type; the message lists those that exist.
    """
    core = _core().slave_types
    if name in core:
        return core[name]
    registered = plugins.registry().slave_types
    if name not in registered:
        names = [*engine_types(), *registered]
        raise plugins.PluginError(f"expected one of {', '.join(names)}, found {found(name)}{did_you_mean(name, names)}")
    return registered[name]


def owners(key: str) -> list[str]:
    """The types whose slaves have ``key`` among their own options (the plugins' are asked only when
    no type of the engine has it: this is for an error message)."""
    mine = [n for n, t in engine_types().items() if key in t.options]
    if mine:
        return mine
    try:
        registered = plugins.registry().slave_types
    except plugins.PluginError:
        return []
    return sorted(n for n, t in registered.items() if key in t.options)
