"""A validated scenario: what each slave is, how they connect, what is recorded and measured."""

from __future__ import annotations

import builtins
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from orchestrator import plugins
from orchestrator.engine.graph import Connection
from orchestrator.engine.pacing import Realtime
from orchestrator.engine.slave import Slave, Variable
from orchestrator.scenario.compiled import Compilation
from orchestrator.scenario.limits import Limits


@dataclass
class SlaveConfig:
    """A slave as the scenario asks for it, resolved: the keys every slave has, what implements it,
    and ``options``, the checked keys of its own type (orchestrator.scenario.slave_types).

    ``fmu`` is an FMU file; ``builtin`` names a plugin's FMU instead, built (into the per-user cache)
    only when a run needs its binary, so validating a scenario never needs a compiler.
    """

    name: str
    type: str  # a registered slave type: fmu, python, hil, signal, or a plugin's
    variables: dict[str, Variable]
    values: dict[str, Any]
    step_multiple: int = 1
    fmu: Path | None = None
    builtin: str | None = None
    model: Any = None  # the scenario's resolved model section, for a built-in FMU
    cls: builtins.type[Slave] | None = None  # builtins: the field `type` hides the builtin here
    options: dict[str, Any] = field(default_factory=dict)
    twin: Any = None  # a compiled twin's Python slave class; its parameters in twin_values
    twin_values: dict[str, Any] = field(default_factory=dict)

    @property
    def logging(self) -> bool:
        """The FMU's debug logging."""
        return bool(self.options.get("logging", False))

    @property
    def hil(self) -> dict[str, Any] | None:
        """A bridge's link settings."""
        return self.options.get("hil")

    @property
    def sandbox_timeout(self) -> float | None:
        """Set when the FMU runs in a child process: seconds without an answer before it is hung."""
        return self.options.get("sandbox_timeout") if self.options.get("sandbox") else None

    @property
    def interface(self) -> str | None:
        """co-simulation or model-exchange (None: what the FMU offers first)."""
        return self.options.get("interface")

    @property
    def is_fmu(self) -> bool:
        """True for a slave backed by an FMU (a file or a built-in one), whatever runs it."""
        return self.fmu is not None or self.builtin is not None

    @property
    def fmu_ref(self) -> str:
        """How the scenario names the FMU: a path, or ``builtin:NAME``."""
        return f"builtin:{self.builtin}" if self.builtin else str(self.fmu)

    @property
    def fmu_options(self) -> dict[str, Any]:
        """How the FMU is run: its interface and, for Model Exchange, the integrator's settings."""
        return {
            "interface": self.interface,
            "tolerance": self.options.get("tolerance", 1e-6),
            "max_step": self.options.get("max_step"),
        }

    def fmu_file(self, fmi_version: int = 2) -> Path:
        """The FMU file, building a built-in one into the cache first if needed.

        Raises
        ------
        CompilerNotFoundError
            A built-in FMU is not cached and there is no C compiler.
        """
        if self.fmu is not None:
            return self.fmu
        if self.builtin is None:
            raise ValueError(f"slave {self.name!r} has no FMU")
        provider = plugins.builtin_fmu(self.builtin)
        sample = self.options.get("sample")
        if sample is not None and provider.sampled is not None:  # the checks refused it otherwise
            return provider.sampled(sample)
        return provider.build(self.model, fmi_version)


@dataclass
class Scenario:
    """One fully validated run configuration (one variant of a file)."""

    file: Path
    name: str
    variant: str
    description: str
    t0: float
    stop: float
    h: float
    n_steps: int
    algorithm: str
    model: Any  # the resolved model: section (a plugin's object), or None
    model_summary: tuple[str, dict[str, float]] | None
    slaves: dict[str, SlaveConfig]
    connections: list[Connection]
    events: list[dict[str, Any]]
    record: list[str]
    decimation: int
    flush_rows: int
    metrics: dict[str, Any]
    plots: list[dict[str, Any]]
    output: str | None
    tree: dict[str, Any]
    realtime: Realtime | None = None  # pacing, when the run is paced
    engine: str = "auto"  # auto, native or python (orchestrator.run.native_engine)
    limits: Limits = field(default_factory=Limits)
    compilation: Compilation | None = None  # what compiled: true replaced (None: not asked)

    def time(self, k: int) -> float:
        """t_k = t0 + k h."""
        return self.t0 + k * self.h
