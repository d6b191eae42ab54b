"""The one point where model-specific code reaches the generic engine.

The orchestrator knows nothing of any particular plant. A plugin registers what a scenario may
name by a short reference:

- built-in FMUs (``fmu: builtin:NAME``): how to list their variables without compiling anything,
  how to build them (into the per-user cache, see :mod:`orchestrator.native`), and which start
  values a scenario's ``model:`` section gives them;
- the ``model:`` section of a scenario file: its schema and how to turn it into the model object
  that Python slaves with a ``model`` parameter receive;
- folders of bundled scenarios, reachable by name (``slfm run paper_regulation``);
- slave types (``type: NAME`` of a slave): their keys, checks and factory (:class:`SlaveType`). The
  engine registers its own (fmu, python, hil and the signal sources) the same way, in
  orchestrator.scenario.slave_types.

Plugins are found through the ``slfm.plugins`` entry-point group (this project's own: ``fmus`` and
``scenarios``, see pyproject.toml) and the ``SLFM_PLUGINS`` environment variable
(``module:function`` items separated by commas). Each is a function ``register(registry)``.
They are loaded the first time something asks for them, so a scenario made of a third-party FMU and
a user's own controller never imports the plant code of this project.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

from orchestrator.errors import InputError, clip, shown

GROUP = "slfm.plugins"


class PluginError(InputError):
    """A plugin cannot be loaded, or a reference names nothing any plugin registered."""


@dataclass(frozen=True)
class BuiltinFMU:
    """An FMU a plugin can build, named in scenarios as ``builtin:NAME``.

    Attributes
    ----------
    name : str
    description : str
        One line for listings.
    variables : callable
        ``variables(model)`` -> mapping of name to :class:`~orchestrator.engine.slave.Variable`,
        exactly what the built FMU declares, computed without a compiler. ``model`` is the scenario's
        resolved ``model:`` section or None.
    build : callable
        ``build(model, fmi_version)`` -> Path of the FMU (built into the cache when needed).
    start_values : callable
        ``start_values(model)`` -> values the ``model:`` section gives the FMU's parameters.
    twin : str or None
        ``package.module:Class`` of a Python slave this FMU is the compiled twin of: a scenario gives
        the FMU that class's parameters (checked by the class, completed with the ``model:`` section
        and what the class derives from the scenario), and ``derive`` turns them into the FMU's own.
    derive : callable or None
        ``derive(params, step)`` -> the FMU's parameter values for the twin's checked parameters
        (defaults completed) and the slave's communication step (s); raises ValueError with a
        message for the user.
    sampled : callable or None
        ``sampled(interval)`` -> Path of the FMU's sampled FMI 3.0 build: an input clock ``sample``
        of ``interval`` seconds (``fixed``) clocks every output, so the model runs at its ticks only
        (a slave's ``sample:`` key); None when the FMU has no such build.
    """

    name: str
    description: str
    variables: Callable[[Any], Mapping[str, Any]]
    build: Callable[[Any, int], Path]
    start_values: Callable[[Any], dict[str, float]] = lambda model: {}
    twin: str | None = None
    derive: Callable[[Mapping[str, Any], float | None], dict[str, float]] | None = None
    sampled: Callable[[float], Path] | None = None


@dataclass(frozen=True)
class ModelSection:
    """The ``model:`` section of scenario files.

    Attributes
    ----------
    spec : orchestrator.scenario.schema.Spec
        Its schema (checked like every other section; appears in ``slfm schema``).
    resolve : callable
        ``resolve(checked_values)`` -> the model object; raises ValueError with a message for the user.
    summary : callable
        ``summary(model)`` -> (where the numbers come from, parameter values) for logs and reports.
    """

    spec: Any
    resolve: Callable[[dict[str, Any]], Any]
    summary: Callable[[Any], tuple[str, dict[str, float]]]


@dataclass(frozen=True)
class SlaveType:
    """A kind of slave a scenario names with ``type: NAME``.

    Attributes
    ----------
    name : str
    doc : str
        One line for the schema and listings.
    options : mapping
        The keys a slave of this type has beyond the common ones (``type``, ``parameters``, ``initial``,
        ``step_multiple``): name to an ``orchestrator.scenario.schema.Field``. A key of another type is
        refused on this one, naming the types it belongs to.
    configure : callable
        ``configure(checker, name, spec, model)`` -> ``SlaveConfig`` or None: checks what needs more than
        the schema (files, classes, values), records problems on the checker, and resolves the slave's
        variables and start values. ``spec`` is the slave's mapping checked against the schema.
    make : callable
        ``make(config)`` -> the :class:`~orchestrator.engine.slave.Slave` object (not yet set up).
    reusable : bool
        A sweep worker may keep one instance and reset it between runs (FMU instances).
    realtime : bool
        A scenario with a slave of this type is paced in real time unless it turns pacing off (a rig).
    native : callable, optional
        ``native(config)`` -> None if the native stepping engine can step this slave, else why not;
        without it, a slave of this type always runs on the Python master.
    """

    name: str
    doc: str
    options: Mapping[str, Any]
    configure: Callable[[Any, str, dict[str, Any], Any], Any]
    make: Callable[[Any], Any]
    reusable: bool = False
    realtime: bool = False
    native: Callable[[Any], str | None] | None = None


@dataclass(frozen=True)
class PluginCommand:
    """A subcommand of ``slfm`` that a plugin adds (``slfm build-fmu``).

    Attributes
    ----------
    help : str
    configure : callable
        ``configure(parser)`` adds the command's arguments to its argparse parser.
    run : callable
        ``run(args)`` -> exit code.
    """

    help: str
    configure: Callable[[Any], None]
    run: Callable[[Any], int]


@dataclass
class Registry:
    """What the loaded plugins registered."""

    fmus: dict[str, BuiltinFMU] = field(default_factory=dict)
    model: ModelSection | None = None
    scenario_dirs: list[Path] = field(default_factory=list)
    default_scenario: str | None = None
    default_fmu: str | None = None
    commands: dict[str, PluginCommand] = field(default_factory=dict)
    slave_types: dict[str, SlaveType] = field(default_factory=dict)
    classifiers: list[Callable[[dict[str, str], Any], str | None]] = field(default_factory=list)
    loaded: list[str] = field(default_factory=list)

    def add_fmu(self, fmu: BuiltinFMU, default: bool = False) -> None:
        """Register a built-in FMU (a later plugin with the same name replaces it); ``default``: the one
        tools use when told ``builtin`` without a name (``slfm hil-emulator``)."""
        self.fmus[fmu.name] = fmu
        if default and self.default_fmu is None:
            self.default_fmu = fmu.name

    def set_model(self, section: ModelSection) -> None:
        """Register the ``model:`` section."""
        self.model = section

    def add_slave_type(self, kind: SlaveType) -> None:
        """Register a slave type (a later registration with the same name replaces it)."""
        self.slave_types[kind.name] = kind

    def add_command(self, name: str, command: PluginCommand) -> None:
        """Register a subcommand of ``slfm``."""
        self.commands[name] = command

    def add_classifier(self, classify: Callable[[dict[str, str], Any], str | None]) -> None:
        """Register a failure classifier for sweeps: ``classify(row, scenario)`` gets a sweep.csv row of a
        run that did not settle and the nominal scenario of its variant, and names the cause it
        recognises (for example a right-half-plane zero of the plant the row sampled), or None."""
        self.classifiers.append(classify)

    def add_scenarios(self, folder: Path, default: str | None = None) -> None:
        """Register a folder of bundled scenarios (``*.yaml``); ``default`` is what ``slfm run`` runs alone."""
        self.scenario_dirs.append(Path(folder))
        if default is not None and self.default_scenario is None:
            self.default_scenario = default


_REGISTRY: Registry | None = None
COMMANDS = "slfm.commands"
"""The entry-point group that names the commands a plugin adds (value: the plugin that adds it)."""


def listed_commands() -> dict[str, str] | None:
    """The commands installed plugins declare, name to plugin, read from their metadata alone
    (nothing is imported); None when that cannot tell them all (plugins named by SLFM_PLUGINS, or a
    plugin whose installed metadata predates the group): then only loading the plugins can."""
    if os.environ.get("SLFM_PLUGINS", "").strip():
        return None
    declared = {ep.name: ep.value for ep in metadata.entry_points(group=COMMANDS)}
    plugins = {ep.value for ep in metadata.entry_points(group=GROUP)}
    if not declared and plugins:
        return None
    return declared


def _entry_points() -> list[tuple[str, Callable[[Registry], None] | str]]:
    found: list[tuple[str, Any]] = [(ep.value, ep) for ep in metadata.entry_points(group=GROUP)]
    for item in filter(None, (s.strip() for s in os.environ.get("SLFM_PLUGINS", "").split(","))):
        found.append((item, item))
    return found


def _load(ref: str, ep: Any) -> Callable[[Registry], None]:
    try:
        if isinstance(ep, str):
            module, _, attr = ep.partition(":")
            return getattr(importlib.import_module(module), attr or "register")
        return ep.load()
    except Exception as exc:  # a broken plugin must be named, not crash every command
        raise PluginError(f"cannot load the slfm plugin {clip(ref)}: {type(exc).__name__}: {clip(str(exc))}") from None


def registry() -> Registry:
    """Every plugin's registrations (loaded on the first call).

    Raises
    ------
    PluginError
        A plugin cannot be imported or fails while registering.
    """
    global _REGISTRY
    if _REGISTRY is None:
        reg = Registry()
        for ref, ep in _entry_points():
            register = _load(ref, ep)
            try:
                register(reg)
            except Exception as exc:
                raise PluginError(
                    f"the slfm plugin {clip(ref)} failed to register: {type(exc).__name__}: {exc}"
                ) from None
            reg.loaded.append(ref)
        _REGISTRY = reg
    return _REGISTRY


def builtin_fmu(name: str) -> BuiltinFMU:
    """The built-in FMU called ``name``.

    Raises
    ------
    PluginError
        No plugin registered it; the message lists those that exist.
    """
    fmus = registry().fmus
    if name not in fmus:
        choices = ", ".join(f"builtin:{n}" for n in fmus) or "none (no slfm plugin is installed)"
        raise PluginError(f"unknown built-in FMU {shown('builtin:' + name)}; expected one of {choices}")
    return fmus[name]


def default_fmu() -> str:
    """The name of the built-in FMU a plugin marked as the default.

    Raises
    ------
    PluginError
        None is marked.
    """
    name = registry().default_fmu
    if name is None:
        raise PluginError("no installed slfm plugin names a default built-in FMU; give builtin:NAME or a file")
    return name
