"""Scenario files: loading, overrides, variants and complete validation before anything runs.

:func:`load_scenario` returns one :class:`Scenario` per variant, or raises
:class:`~orchestrator.errors.ScenarioError` listing every problem of the file at once, each with
file, line, key path, what was expected and what was found.
"""

from __future__ import annotations

import copy
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fmus.beam import Beam, PlantParameters, preset
from orchestrator.engine.graph import AlgebraicLoopError, Connection, evaluation_order
from orchestrator.engine.slave import Variable
from orchestrator.errors import Problem, ScenarioError
from orchestrator.scenario.schema import (
    INVALID,
    Ctx,
    did_you_mean,
    found,
)
from orchestrator.scenario.spec import BUILTIN_PLANT, SCHEMA, name_problem
from orchestrator.scenario.yaml_lines import LDict, LList, Origin, YAMLSyntaxError, load, plain
from orchestrator.slaves.python import PythonSlave, SlaveClassError, load_slave_class
from orchestrator.slaves.signals import SIGNAL_TYPES


@dataclass
class SlaveConfig:
    """A slave as the scenario asks for it, resolved."""

    name: str
    type: str  # fmu, python, hil, signal
    variables: dict[str, Variable]
    values: dict[str, Any]
    step_multiple: int = 1
    fmu: Path | None = None
    cls: type[PythonSlave] | None = None
    logging: bool = False
    hil: dict[str, Any] | None = None
    sandbox_timeout: float | None = None  # set: the FMU runs in a child process (orchestrator.slaves.fmu.sandbox)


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
    plant: PlantParameters | None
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
    realtime: dict[str, Any] | None = None

    def time(self, k: int) -> float:
        """t_k = t0 + k h."""
        return self.t0 + k * self.h


# ---------------------------------------------------------------------------------------- overrides
def parse_set(text: str) -> tuple[str, Any]:
    """``path.to.key=value`` with the value parsed as YAML (so 0.5 is a number, [1, 2] a list)."""
    if "=" not in text:
        raise ScenarioError([_cli_problem(text, "expected KEY=VALUE")])
    key, raw = text.split("=", 1)
    try:
        value = load(raw, "--set")
    except YAMLSyntaxError as exc:
        raise ScenarioError([_cli_problem(key, exc.message)]) from None
    return key.strip(), value


def _cli_problem(key: str, message: str) -> Problem:
    return Problem("--set", None, key, message)


def apply_override(tree: LDict, dotted: str, value: Any, origin: Origin, ctx: Ctx) -> None:
    """Replace the value at ``dotted`` (created if missing); list items are addressed by index."""
    parts = dotted.split(".")
    node: Any = tree
    for i, part in enumerate(parts[:-1]):
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                ctx.add(origin, dotted, f"{'.'.join(parts[: i + 1])}: no list item {part!r}")
                return
            node = node[int(part)]
            continue
        if not isinstance(node, dict):
            ctx.add(origin, dotted, f"{'.'.join(parts[:i])} is {found(node)}, not a mapping")
            return
        if part not in node or not isinstance(node[part], dict | list):
            child = LDict()
            child.origin = origin
            node[part] = child
            if isinstance(node, LDict):
                node.origins[part] = origin
        node = node[part]
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            ctx.add(origin, dotted, f"no list item {last!r}")
            return
        node[int(last)] = value
        if isinstance(node, LList):
            node.origins[int(last)] = origin
        return
    node[last] = value
    if isinstance(node, LDict):
        node.origins[last] = origin


# ---------------------------------------------------------------------------------------- helpers
def _origin(tree: Any, path: Sequence[Any], default: Origin) -> Origin:
    """Origin of the deepest existing key on ``path``."""
    node, where = tree, default
    for key in path:
        if isinstance(node, LDict) and key in node:
            where = node.where(key)
            node = node[key]
        elif isinstance(node, LList) and isinstance(key, int) and key < len(node):
            where = node.where(key)
            node = node[key]
        else:
            break
    return where


def _parse_endpoint(text: str) -> tuple[str, str | None]:
    text = text.strip()
    if "." in text:
        slave, var = text.split(".", 1)
        return slave.strip(), var.strip()
    return text, None


# ---------------------------------------------------------------------------------------- validation
class _Validator:
    def __init__(self, file: Path, tree: LDict, variant: str, ctx: Ctx) -> None:
        self.file, self.tree, self.variant, self.ctx = file, tree, variant, ctx
        self.base = file.parent
        self.root_origin: Origin = (str(file), 1)

    def where(self, *path: Any) -> Origin:
        return _origin(self.tree, path, self.root_origin)

    def add(self, path: Sequence[Any], message: str) -> None:
        key = ".".join(str(p) for p in path)
        key = re.sub(r"\.(\d+)(?=\.|$)", r"[\1]", key)
        self.ctx.add(self.where(*path), key, message)

    def run(self) -> Scenario | None:
        n_before = len(self.ctx.problems)
        data = SCHEMA.check(self.tree, "", self.root_origin, self.ctx)
        if data is INVALID:
            data = self._salvage()
        t = data.get("time") or {}
        t0, stop, h = t.get("start", 0.0), t.get("stop"), t.get("step")
        n_steps = self._check_time(t0, stop, h)
        plant = self._model(data.get("model"))
        slaves = self._slaves(data.get("slaves") or {}, plant)
        self._signals(data.get("signals") or {}, slaves)
        connections = self._connections(data.get("connections") or [], slaves)
        if len(self.ctx.problems) == n_before:
            self._order(data.get("algorithm"), slaves, connections)
        record = self._record(data.get("record") or {}, slaves)
        metrics = self._metrics(data.get("metrics") or {}, slaves, record)
        plots = self._plots(data.get("plots") or [], slaves, record)
        events = self._events(data.get("events") or [], slaves, t0, stop)
        if len(self.ctx.problems) > n_before:
            return None
        realtime = self._realtime(data.get("realtime"), slaves)
        decimation = (data.get("record") or {}).get("decimation") or 1
        # A paced run has time to spare: stream every 50 ms, so a crash or SIGKILL loses at most that
        # much (500 rows would be half a second at 1 kHz). Unpaced runs keep the cheaper 500.
        paced_rows = max(1, round(0.05 / (h * decimation)))
        flush_rows = (data.get("record") or {}).get("flush_rows") or (paced_rows if realtime else 500)
        return Scenario(
            file=self.file,
            name=data.get("name") or self.file.stem,
            variant=self.variant,
            description=data.get("description") or "",
            t0=t0,
            stop=stop,
            h=h,
            n_steps=n_steps,
            algorithm=data.get("algorithm") or "gauss-seidel",
            plant=plant,
            slaves=slaves,
            connections=connections,
            events=events,
            record=record,
            decimation=decimation,
            flush_rows=flush_rows,
            metrics=metrics,
            plots=plots,
            output=data.get("output"),
            tree=plain(self.tree),
            realtime=realtime,
        )

    @staticmethod
    def _realtime(spec: dict[str, Any] | None, slaves: dict[str, SlaveConfig]) -> dict[str, Any] | None:
        """The pacing settings, or None; a hil slave switches pacing on unless it is turned off."""
        spec = dict(spec or {})
        enabled = spec.get("enabled")
        if enabled is None:
            enabled = any(cfg.type == "hil" for cfg in slaves.values())
        return spec if enabled else None

    def _salvage(self) -> dict[str, Any]:
        """Per-section values after a schema failure, so the semantic checks still report what they can."""
        out = {}
        for name, f in SCHEMA.fields.items():
            if isinstance(self.tree, dict) and name in self.tree:
                value = f.spec.check(self.tree[name], name, self.where(name), Ctx())
                out[name] = None if value is INVALID else value
            else:
                out[name] = f.default
        return out

    def _check_time(self, t0: float | None, stop: float | None, h: float | None) -> int:
        if not all(isinstance(x, float) for x in (t0, stop, h)):
            return 0
        if stop <= t0:
            self.add(("time", "stop"), f"expected a stop time after start = {t0:g}, found {stop:g}")
            return 0
        n = (stop - t0) / h
        if abs(n - round(n)) > 1e-6 * max(1.0, n):
            self.add(("time", "step"), f"(stop - start) / step = {n:.6g} is not a whole number of steps")
            return 0
        return round(n)

    def _model(self, model: dict[str, Any] | None) -> PlantParameters | None:
        if not model:
            return None
        try:
            beam = Beam(**{k: v for k, v in model["beam"].items() if v is not None}) if model.get("beam") else None
            if beam is not None and model.get("preset") == "paper":
                self.add(("model", "beam"), "a beam is only used with preset: physical (the paper preset is fixed)")
                return None
            return preset(model.get("preset") or "paper", model.get("modes") or 2, model.get("zeta") or 0.0, beam)
        except ValueError as exc:
            self.add(("model",), str(exc))
            return None

    def _slaves(self, specs: dict[str, Any], plant: PlantParameters | None) -> dict[str, SlaveConfig]:
        from fmus.build import BUILTINS, ensure_builtin
        from orchestrator.slaves.fmu.fmi2 import FMUDescriptionError, describe_fmu

        out: dict[str, SlaveConfig] = {}
        for name, spec in specs.items():
            if spec is INVALID or spec is None:
                continue
            kind = spec["type"]
            path = ("slaves", name)
            if spec["sandbox"] and kind != "fmu":
                self.add((*path, "sandbox"), f"only FMU slaves run in a sandbox; this slave is of type {kind}")
            if kind in ("fmu", "hil"):
                fmu_ref = spec.get("fmu") or (BUILTIN_PLANT if kind == "hil" else None)
                if not fmu_ref:
                    self.add((*path, "type"), "a slave of type fmu needs a key 'fmu' (a file or builtin:SLFMPlant)")
                    continue
                if kind == "hil":
                    # a bad hil section is reported, but the slave keeps its interface (from its fmu
                    # reference) so that connections and records are still checked against it
                    self._hil(path, spec.get("hil"))
                if fmu_ref.startswith("builtin:"):
                    model = fmu_ref.split(":", 1)[1]
                    if model not in BUILTINS:
                        choices = ", ".join(f"builtin:{b}" for b in BUILTINS)
                        self.add((*path, "fmu"), f"unknown built-in FMU {fmu_ref!r}; expected one of {choices}")
                        continue
                    fmu_path = ensure_builtin(model, plant.n_modes if plant and model == "SLFMPlant" else 2)
                else:
                    fmu_path = (self.base / fmu_ref).resolve()
                try:
                    variables = describe_fmu(fmu_path)
                except FMUDescriptionError as exc:
                    self.add((*path, "fmu"), str(exc))
                    continue
                values: dict[str, Any] = {}
                if fmu_ref == BUILTIN_PLANT and plant is not None:
                    values.update(plant.fmu_parameters())
                if spec.get("parameters_from"):  # over the model preset, under explicit parameters
                    values.update(self._ssv_values(path, variables, spec["parameters_from"]))
                values.update(self._fmu_values(path, variables, spec))
                out[name] = SlaveConfig(
                    name=name,
                    type=kind,
                    variables=dict(variables),
                    values=values,
                    step_multiple=spec["step_multiple"],
                    fmu=fmu_path,
                    logging=spec["logging"],
                    hil=spec.get("hil") if kind == "hil" else None,
                    sandbox_timeout=spec["sandbox_timeout"] if spec["sandbox"] and kind == "fmu" else None,
                )
            else:
                if not spec.get("class"):
                    self.add((*path, "type"), "a slave of type python needs a key 'class' (package.module:Class)")
                    continue
                try:
                    cls = load_slave_class(spec["class"])
                except SlaveClassError as exc:
                    self.add((*path, "class"), str(exc))
                    continue
                values = self._python_values((*path, "parameters"), cls, spec.get("parameters") or {}, plant)
                for var, value in (spec.get("initial") or {}).items():
                    if var not in {v.name for v in cls.INPUTS}:
                        names = [v.name for v in cls.INPUTS]
                        self.add(
                            (*path, "initial", var),
                            f"{cls.__name__} has no input {var!r}{did_you_mean(var, names)}",
                        )
                    values[var] = value
                out[name] = SlaveConfig(
                    name=name,
                    type="python",
                    variables=cls.declared_variables(),
                    values=values,
                    step_multiple=spec["step_multiple"],
                    cls=cls,
                )
        return out

    def _hil(self, path: tuple, hil: dict[str, Any] | None) -> bool:
        """Check a hil section: an address or an emulator, addresses and emulator options that exist."""
        from orchestrator.slaves.hil.bridge import parse_address
        from orchestrator.slaves.hil.emulator import build_parser

        if not hil or (not hil.get("address") and hil.get("emulator") is None):
            self.add((*path, "hil"), "a slave of type hil needs hil.address (HOST:PORT of the rig) or hil.emulator")
            return False
        ok = True
        for key in ("address", "bind"):
            if hil.get(key):
                try:
                    parse_address(hil[key])
                except ValueError as exc:
                    self.add((*path, "hil", key), str(exc))
                    ok = False
        options = {a.dest for a in build_parser()._actions} - {"help", "listen"}
        for key in hil.get("emulator") or {}:
            if key not in options:
                self.add(
                    (*path, "hil", "emulator", key),
                    f"unknown emulator option {key!r}{did_you_mean(key, sorted(options))} "
                    f"(expected one of: {', '.join(sorted(options))})",
                )
                ok = False
        return ok

    def _ssv_values(self, path: tuple, variables: dict[str, Variable], ref: str) -> dict[str, float]:
        """Parameter values of an SSP parameter set (.ssv), checked against the FMU's variables."""
        from fmpy.ssp.ssd import read_ssv

        key = (*path, "parameters_from")
        file = (self.base / ref).resolve()
        if not file.is_file():
            self.add(key, f"parameter set file {file} {'is not a file' if file.exists() else 'does not exist'}")
            return {}
        try:
            pset = read_ssv(str(file), validate=True)
        except Exception as exc:  # lxml syntax errors, schema violations: FMPy raises both
            lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
            if len(lines) > 1 and lines[0].startswith("Failed to validate"):  # FMPy's heading names the .ssd
                lines = lines[1:]
            self.add(key, f"{file} is not a valid SSP parameter set: {lines[0] if lines else type(exc).__name__}")
            return {}
        values: dict[str, float] = {}
        settable = [n for n, v in variables.items() if v.causality in ("parameter", "input", "output")]
        for p in pset.parameters:
            v = variables.get(p.name)
            if v is None or p.name not in settable:
                self.add(key, f"{file.name}: the FMU has no variable {p.name!r}{did_you_mean(p.name, settable)}")
            elif p.type != "Real":
                self.add(key, f"{file.name}: {p.name} is {p.type}; only Real values are read")
            else:
                values[p.name] = float(p.value)
        return values

    def _fmu_values(self, path: tuple, variables: dict[str, Variable], spec: dict[str, Any]) -> dict[str, Any]:
        values: dict[str, Any] = {}
        for section, allowed in (("parameters", ("parameter",)), ("initial", ("output", "input", "parameter"))):
            for var, value in (spec.get(section) or {}).items():
                v = variables.get(var)
                if v is None or v.causality not in allowed:
                    names = [n for n, x in variables.items() if x.causality in allowed]
                    what = "parameter" if section == "parameters" else "variable with a start value"
                    self.add(
                        (*path, section, var),
                        f"the FMU has no {what} {var!r}{did_you_mean(var, names)}",
                    )
                    continue
                if section == "parameters" and (isinstance(value, bool) or not isinstance(value, int | float)):
                    self.add((*path, section, var), f"expected a number, found {found(value)}")
                    continue
                values[var] = value
        return values

    def _python_values(
        self, path: tuple, cls: type[PythonSlave], given: dict[str, Any], plant: PlantParameters | None
    ) -> dict[str, Any]:
        """Parameters of a Python slave given at key ``path``, checked against the class."""
        values = dict(given)
        for key in given:
            if key not in cls.PARAMETERS:
                self.add(
                    (*path, key),
                    f"{cls.__name__} has no parameter {key!r}{did_you_mean(key, list(cls.PARAMETERS))}",
                )
                values.pop(key)
        if "model" in cls.PARAMETERS and "model" not in values and plant is not None:
            values["model"] = plant
        for key, message in cls.check_parameters(cls.with_defaults(values)):
            self.add((*path, key), message)
        return values

    def _signals(self, specs: dict[str, Any], slaves: dict[str, SlaveConfig]) -> None:
        for name, spec in specs.items():
            path = ("signals", name)
            if spec is INVALID:
                continue
            if name in slaves:
                self.add(path, f"a signal cannot have the name of slave {name!r}")
                continue
            kind = spec.get("type")
            if kind not in SIGNAL_TYPES:
                hint = did_you_mean(kind, list(SIGNAL_TYPES)) if isinstance(kind, str) else ""
                self.add((*path, "type"), f"expected one of {', '.join(SIGNAL_TYPES)}, found {found(kind)}{hint}")
                continue
            cls = SIGNAL_TYPES[kind]
            given = {k: v for k, v in spec.items() if k != "type"}
            if kind == "table":
                given.setdefault("base_dir", str(self.base))
            values = self._python_values(path, cls, given, None)
            if kind == "table" and "file" in values and not (self.base / str(values["file"])).is_file():
                self.add((*path, "file"), f"table file {self.base / str(values['file'])} does not exist")
            slaves[name] = SlaveConfig(
                name=name, type="signal", variables=cls.declared_variables(), values=values, cls=cls
            )

    def _endpoint(
        self, text: str, path: tuple, slaves: dict[str, SlaveConfig], causality: str
    ) -> tuple[str, str] | None:
        slave, var = _parse_endpoint(text)
        if slave not in slaves:
            self.add(path, f"no slave or signal named {slave!r}{did_you_mean(slave, list(slaves))}")
            return None
        cfg = slaves[slave]
        if var is None:
            if cfg.type != "signal":
                self.add(path, f"expected 'slave.variable', found {text!r}")
                return None
            var = "y"
        v = cfg.variables.get(var)
        if v is None or v.causality != causality:
            names = [n for n, x in cfg.variables.items() if x.causality == causality]
            self.add(
                path,
                f"{slave} has no {causality} {var!r}{did_you_mean(var, names)} ({causality}s: {', '.join(names)})",
            )
            return None
        return slave, var

    def _connections(self, items: list[Any], slaves: dict[str, SlaveConfig]) -> list[Connection]:
        out: list[Connection] = []
        seen: dict[tuple[str, str], int] = {}
        for i, item in enumerate(items):
            path = ("connections", i)
            if item is INVALID:
                continue
            if isinstance(item, str):
                if item.count("->") != 1:
                    self.add(path, f"expected 'slave.output -> slave.input', found {item!r}")
                    continue
                src_text, dst_text = item.split("->")
                opts: dict[str, Any] = {"gain": 1.0, "offset": 0.0, "delayed": False, "initial": 0.0}
            else:
                src_text, dst_text = item["from"], item["to"]
                opts = {k: item[k] for k in ("gain", "offset", "delayed", "initial")}
            src = self._endpoint(src_text, path, slaves, "output")
            dst = self._endpoint(dst_text, path, slaves, "input")
            if not (src and dst):
                continue
            sv, dv = slaves[src[0]].variables[src[1]], slaves[dst[0]].variables[dst[1]]
            if sv.type != dv.type:
                self.add(path, f"type mismatch: {src[0]}.{src[1]} is {sv.type} but {dst[0]}.{dst[1]} is {dv.type}")
                continue
            if sv.unit and dv.unit and sv.unit != dv.unit:
                self.add(
                    path,
                    f"unit mismatch: {src[0]}.{src[1]} is in {sv.unit} but {dst[0]}.{dst[1]} expects {dv.unit}",
                )
                continue
            if dst in seen:
                self.add(path, f"{dst[0]}.{dst[1]} is already connected by connections[{seen[dst]}]")
                continue
            seen[dst] = i
            out.append(Connection(src[0], src[1], dst[0], dst[1], **opts))
        return out

    def _order(self, algorithm: str | None, slaves: dict[str, SlaveConfig], connections: list[Connection]) -> None:
        if algorithm == "jacobi":
            return
        try:
            evaluation_order(list(slaves), {n: s.variables for n, s in slaves.items()}, connections)
        except AlgebraicLoopError as exc:
            self.add(("connections",), str(exc))

    def _signal_ref(self, text: Any, path: tuple, slaves: dict[str, SlaveConfig]) -> str | None:
        if not isinstance(text, str):
            self.add(path, f"expected 'slave.variable', found {found(text)}")
            return None
        slave, var = _parse_endpoint(text)
        if slave not in slaves:
            self.add(path, f"no slave or signal named {slave!r}{did_you_mean(slave, list(slaves))}")
            return None
        var = var or ("y" if slaves[slave].type == "signal" else None)
        variables = slaves[slave].variables
        if var is None or var not in variables or variables[var].causality == "parameter":
            names = [n for n, v in variables.items() if v.causality != "parameter"]
            self.add(path, f"{slave} has no input or output {var!r}{did_you_mean(str(var), names)}")
            return None
        return f"{slave}.{var}"

    def _record(self, record: dict[str, Any], slaves: dict[str, SlaveConfig]) -> list[str]:
        wanted = record.get("signals", "all")
        if wanted in ("all", None):
            # Every output; inputs are copies of the outputs connected to them (list one to record it).
            return [
                f"{n}.{v}"
                for n, s in slaves.items()
                for v, var in s.variables.items()
                if var.causality == "output" and var.type == "Real"
            ]
        out = []
        for i, text in enumerate(wanted):
            ref = self._signal_ref(text, ("record", "signals", i), slaves)
            if ref and ref not in out:
                out.append(ref)
        return out

    def _metrics(self, metrics: dict[str, Any], slaves: dict[str, SlaveConfig], record: list[str]) -> dict[str, Any]:
        out = dict(metrics)
        for group in ("tip", "joint", "control"):
            spec = metrics.get(group)
            if not spec:
                continue
            ref = self._signal_ref(spec["signal"], ("metrics", group, "signal"), slaves)
            target = spec.get("target")
            if isinstance(target, str):
                target = self._signal_ref(target, ("metrics", group, "target"), slaves)
                if target and target not in record:
                    record.append(target)
            elif target is not None and (isinstance(target, bool) or not isinstance(target, int | float)):
                self.add(("metrics", group, "target"), f"expected a number or 'slave.variable', found {found(target)}")
            if ref and ref not in record:
                record.append(ref)
            out[group] = {**spec, "signal": ref, "target": target}
        obs = metrics.get("observer")
        if obs:
            if len(obs["estimate"]) != len(obs["truth"]):
                self.add(("metrics", "observer"), "estimate and truth must list the same number of signals")
            for key in ("estimate", "truth"):
                for i, text in enumerate(obs[key]):
                    ref = self._signal_ref(text, ("metrics", "observer", key, i), slaves)
                    if ref and ref not in record:
                        record.append(ref)
        return out

    def _plots(self, plots: list[Any], slaves: dict[str, SlaveConfig], record: list[str]) -> list[dict[str, Any]]:
        for i, spec in enumerate(plots):
            if spec is INVALID:
                continue
            for j, item in enumerate(spec["signals"]):
                panel = [item] if isinstance(item, str) else item
                for m, text in enumerate(panel):
                    where = ("plots", i, "signals", j) if isinstance(item, str) else ("plots", i, "signals", j, m)
                    ref = self._signal_ref(text, where, slaves)
                    if ref and ref not in record:
                        record.append(ref)
        return [p for p in plots if p is not INVALID]

    def _events(self, events: list[Any], slaves: dict[str, SlaveConfig], t0: Any, stop: Any) -> list[dict[str, Any]]:
        out = []
        for i, ev in enumerate(events):
            path = ("events", i)
            if ev is INVALID:
                continue
            if (ev.get("set") is None) == (ev.get("fault") is None):
                self.add(path, "an event needs exactly one of 'set' or 'fault'")
                continue
            if isinstance(t0, float) and isinstance(stop, float) and not t0 <= ev["time"] <= stop:
                self.add((*path, "time"), f"expected a time within [{t0:g}, {stop:g}], found {ev['time']:g}")
            for target in ev.get("set") or {}:
                slave, var = _parse_endpoint(target)
                cfg = slaves.get(slave)
                if cfg is None or var is None or var not in cfg.variables:
                    names = [
                        f"{n}.{v}"
                        for n, s in slaves.items()
                        for v, x in s.variables.items()
                        if x.causality == "parameter"
                    ]
                    self.add((*path, "set", target), f"no parameter {target!r}{did_you_mean(target, names)}")
                elif cfg.variables[var].causality != "parameter":
                    self.add((*path, "set", target), f"{target} is an {cfg.variables[var].causality}, not a parameter")
            fault = ev.get("fault")
            if fault:
                slave, var = _parse_endpoint(fault["target"])
                cfg = slaves.get(slave)
                if cfg is None or var not in cfg.variables or cfg.variables[var].causality != "output":
                    names = [
                        f"{n}.{v}" for n, s in slaves.items() for v, x in s.variables.items() if x.causality == "output"
                    ]
                    self.add(
                        (*path, "fault", "target"),
                        f"no output {fault['target']!r}{did_you_mean(fault['target'], names)}",
                    )
            out.append(ev)
        return out


def merge(base: Any, child: Any) -> Any:
    """``child`` over ``base``: mappings merge key by key (recursively), anything else is replaced."""
    if not (isinstance(base, LDict) and isinstance(child, LDict)):
        return child
    out = LDict(base)
    out.origin = child.origin
    out.origins = dict(base.origins)
    for key, value in child.items():
        out[key] = merge(base[key], value) if key in base else value
        out.origins[key] = child.origins.get(key, child.origin)
    return out


def _read_tree(path: Path, ctx: Ctx, chain: tuple[Path, ...] = (), cited: Origin | None = None) -> LDict | None:
    """Parse a scenario file and, recursively, the file it ``extends``; None after recording a problem.

    ``cited`` is where the file was named (the ``extends`` line of the file that extends it).
    """
    where, key = (cited, "extends") if cited else ((str(path), None), "")
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        ctx.add(where, key, f"cannot read scenario file {path}: {exc.strerror}")
        return None
    except UnicodeDecodeError as exc:
        hint = " (an FMU: `slfm info` shows its variables; a scenario names it in slaves.<name>.fmu)"
        ctx.add(
            where,
            key,
            f"not a text file (byte {exc.start} is not UTF-8): expected a YAML scenario"
            + (hint if path.suffix.lower() == ".fmu" else ""),
        )
        return None
    try:
        tree = load(text, str(path))
    except YAMLSyntaxError as exc:
        ctx.add((exc.file, exc.line), "", exc.message)
        return None
    if not isinstance(tree, LDict):
        where = getattr(tree, "origin", (str(path), 1))
        ctx.add(where, "", f"expected a mapping at the top of the file, found {found(tree)}")
        return None
    parent = tree.get("extends")
    if parent is None:
        return tree
    if not isinstance(parent, str):
        ctx.add(tree.where("extends"), "extends", f"expected a file name, found {found(parent)}")
        return None
    base_path = (path.parent / parent).resolve()
    if base_path in (*chain, path.resolve()):
        ctx.add(tree.where("extends"), "extends", f"{parent} extends itself (through {', '.join(map(str, chain))})")
        return None
    base = _read_tree(base_path, ctx, (*chain, path.resolve()), tree.where("extends"))
    if base is None:
        return None
    del tree["extends"]
    tree.origins.pop("extends", None)
    if "variants" in tree:  # a file's own variants replace the base's, they do not merge with them
        base.pop("variants", None)
    return merge(base, tree)


def load_scenario(path: str | Path, sets: Sequence[str] = (), variant: str | None = None) -> list[Scenario]:
    """Load, override and validate a scenario file.

    Parameters
    ----------
    path : str or Path
        The YAML file.
    sets : sequence of str
        ``path.to.key=value`` overrides, applied last (after a variant's own overrides).
    variant : str, optional
        Only this variant.

    Returns
    -------
    list of Scenario
        One per variant (one named ``main`` if the file has none).

    Raises
    ------
    ScenarioError
        Listing every problem found, in every variant.
    """
    path = Path(path)
    ctx = Ctx()
    tree = _read_tree(path, ctx)
    if tree is None:
        raise ScenarioError(ctx.problems)
    overrides_cli = [parse_set(text) for text in sets]
    variants = tree.pop("variants", None) or {}
    variants_origin = tree.origins.pop("variants", (str(path), None))
    if not isinstance(variants, dict):
        ctx.add(variants_origin, "variants", f"expected a mapping of variant names, found {found(variants)}")
        variants = {}
    names = list(variants) or ["main"]
    if variant is not None:
        if variant not in names:
            ctx.add(variants_origin, "variants", f"no variant {variant!r}{did_you_mean(variant, names)}")
            raise ScenarioError(ctx.problems)
        names = [variant]
    scenarios = []
    for name in names:
        overrides = variants.get(name) or {}
        branch = copy.deepcopy(tree)
        if not isinstance(overrides, dict):
            ctx.add(
                variants.where(name), f"variants.{name}", f"expected a mapping of overrides, found {found(overrides)}"
            )
            continue
        if name_problem(name):
            ctx.add(variants.where(name), f"variants.{name}", name_problem(name) or "")
            continue
        for key, value in overrides.items():
            origin = overrides.where(key) if isinstance(overrides, LDict) else variants_origin
            apply_override(branch, str(key), copy.deepcopy(value), origin, ctx)
        # The command line has the last word, over the file and over the variant.
        for key, value in overrides_cli:
            apply_override(branch, key, copy.deepcopy(value), ("--set", None), ctx)
        scenario = _Validator(path, branch, name, ctx).run()
        if scenario is not None:
            scenarios.append(scenario)
    if ctx.problems:
        raise ScenarioError(ctx.problems)
    return scenarios
