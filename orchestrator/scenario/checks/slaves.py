"""The slaves of a scenario: FMUs (files or built-in), Python classes, hardware bridges."""

from __future__ import annotations

from typing import Any

from orchestrator import plugins
from orchestrator.engine.slave import Variable
from orchestrator.errors import FMUDescriptionError, SlaveClassError
from orchestrator.scenario.checks.core import Checker, did_you_mean, found
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import INVALID
from orchestrator.scenario.ssp import read_parameter_set
from orchestrator.slaves.python import PythonSlave, load_slave_class


def check_slaves(ck: Checker, specs: dict[str, Any], model: Any) -> dict[str, SlaveConfig]:
    """A configuration per valid slave; problems recorded for the others."""
    out: dict[str, SlaveConfig] = {}
    for name, spec in specs.items():
        if spec is INVALID or spec is None:
            continue
        kind = spec["type"]
        path = ("slaves", name)
        if spec["sandbox"] and kind != "fmu":
            ck.add((*path, "sandbox"), f"only FMU slaves run in a sandbox; this slave is of type {kind}")
        cfg = _fmu_slave(ck, name, spec, model) if kind in ("fmu", "hil") else _python_slave(ck, name, spec, model)
        if cfg is not None:
            out[name] = cfg
    return out


def _fmu_slave(ck: Checker, name: str, spec: dict[str, Any], model: Any) -> SlaveConfig | None:
    kind, path = spec["type"], ("slaves", name)
    if kind == "hil":
        # a bad hil section is reported, but the slave keeps its interface (from its fmu reference)
        # so that connections and records are still checked against it
        check_hil(ck, path, spec.get("hil"))
    fmu_ref = spec.get("fmu")
    if not fmu_ref:
        what = "the FMU whose interface the rig offers" if kind == "hil" else "a file or builtin:NAME"
        ck.add((*path, "type"), f"a slave of type {kind} needs a key 'fmu' ({what})")
        return None
    builtin, fmu_path, values = None, None, {}
    if fmu_ref.startswith("builtin:"):
        builtin = fmu_ref.split(":", 1)[1]
        try:
            provider = plugins.builtin_fmu(builtin)
        except plugins.PluginError as exc:
            ck.add((*path, "fmu"), str(exc))
            return None
        variables = dict(provider.variables(model))
        if model is not None:
            values.update(provider.start_values(model))
    else:
        fmu_path = (ck.base / fmu_ref).resolve()
        try:
            from orchestrator.slaves.fmu.description import describe_fmu

            variables = describe_fmu(fmu_path)
        except FMUDescriptionError as exc:
            ck.add((*path, "fmu"), str(exc))
            return None
    if spec.get("parameters_from"):  # over the model section's values, under explicit parameters
        values.update(_ssv_values(ck, path, variables, spec["parameters_from"]))
    values.update(_fmu_values(ck, path, variables, spec))
    return SlaveConfig(
        name=name,
        type=kind,
        variables=dict(variables),
        values=values,
        step_multiple=spec["step_multiple"],
        fmu=fmu_path,
        builtin=builtin,
        model=model,
        logging=spec["logging"],
        hil=spec.get("hil") if kind == "hil" else None,
        sandbox_timeout=spec["sandbox_timeout"] if spec["sandbox"] and kind == "fmu" else None,
    )


def _python_slave(ck: Checker, name: str, spec: dict[str, Any], model: Any) -> SlaveConfig | None:
    path = ("slaves", name)
    if not spec.get("class"):
        ck.add((*path, "type"), "a slave of type python needs a key 'class' (package.module:Class)")
        return None
    try:
        cls = load_slave_class(spec["class"])
    except SlaveClassError as exc:
        ck.add((*path, "class"), str(exc))
        return None
    values = python_values(ck, (*path, "parameters"), cls, spec.get("parameters") or {}, model)
    inputs = [v.name for v in cls.INPUTS]
    for var, value in (spec.get("initial") or {}).items():
        if var not in inputs:
            ck.add((*path, "initial", var), f"{cls.__name__} has no input {var!r}{did_you_mean(var, inputs)}")
        values[var] = value
    return SlaveConfig(
        name=name,
        type="python",
        variables=cls.declared_variables(),
        values=values,
        step_multiple=spec["step_multiple"],
        cls=cls,
    )


def check_hil(ck: Checker, path: tuple, hil: dict[str, Any] | None) -> bool:
    """Check a hil section: an address or an emulator, addresses and emulator options that exist."""
    from orchestrator.slaves.hil.bridge import parse_address
    from orchestrator.slaves.hil.emulator import build_parser

    if not hil or (not hil.get("address") and hil.get("emulator") is None):
        ck.add((*path, "hil"), "a slave of type hil needs hil.address (HOST:PORT of the rig) or hil.emulator")
        return False
    ok = True
    for key in ("address", "bind"):
        if hil.get(key):
            try:
                parse_address(hil[key])
            except ValueError as exc:
                ck.add((*path, "hil", key), str(exc))
                ok = False
    options = {a.dest for a in build_parser()._actions} - {"help", "listen"}
    for key in hil.get("emulator") or {}:
        if key not in options:
            ck.add(
                (*path, "hil", "emulator", key),
                f"unknown emulator option {key!r}{did_you_mean(key, sorted(options))} "
                f"(expected one of: {', '.join(sorted(options))})",
            )
            ok = False
    return ok


def _ssv_values(ck: Checker, path: tuple, variables: dict[str, Variable], ref: str) -> dict[str, float]:
    """Parameter values of an SSP parameter set (.ssv), checked against the FMU's variables."""
    key = (*path, "parameters_from")
    file = (ck.base / ref).resolve()
    if not file.is_file():
        ck.add(key, f"parameter set file {file} {'is not a file' if file.exists() else 'does not exist'}")
        return {}
    try:
        parameters = read_parameter_set(file)
    except ValueError as exc:
        ck.add(key, str(exc))
        return {}
    values: dict[str, float] = {}
    settable = [n for n, v in variables.items() if v.causality in ("parameter", "input", "output")]
    for p in parameters:
        v = variables.get(p.name)
        if v is None or p.name not in settable:
            ck.add(key, f"{file.name}: the FMU has no variable {p.name!r}{did_you_mean(p.name, settable)}")
        elif p.type != "Real":
            ck.add(key, f"{file.name}: {p.name} is {p.type}; only Real values are read")
        else:
            values[p.name] = float(p.value)
    return values


def _fmu_values(ck: Checker, path: tuple, variables: dict[str, Variable], spec: dict[str, Any]) -> dict[str, Any]:
    values: dict[str, Any] = {}
    for section, allowed in (("parameters", ("parameter",)), ("initial", ("output", "input", "parameter"))):
        for var, value in (spec.get(section) or {}).items():
            v = variables.get(var)
            if v is None or v.causality not in allowed:
                names = [n for n, x in variables.items() if x.causality in allowed]
                what = "parameter" if section == "parameters" else "variable with a start value"
                ck.add((*path, section, var), f"the FMU has no {what} {var!r}{did_you_mean(var, names)}")
                continue
            if section == "parameters" and (isinstance(value, bool) or not isinstance(value, int | float)):
                ck.add((*path, section, var), f"expected a number, found {found(value)}")
                continue
            values[var] = value
    return values


def python_values(
    ck: Checker, path: tuple, cls: type[PythonSlave], given: dict[str, Any], model: Any
) -> dict[str, Any]:
    """Parameters of a Python slave given at key ``path``, checked against the class.

    A class with a parameter named ``model`` gets the scenario's resolved ``model:`` section there
    unless the scenario gives one.
    """
    values = dict(given)
    for key in given:
        if key not in cls.PARAMETERS:
            ck.add((*path, key), f"{cls.__name__} has no parameter {key!r}{did_you_mean(key, list(cls.PARAMETERS))}")
            values.pop(key)
    if "model" in cls.PARAMETERS and "model" not in values and model is not None:
        values["model"] = model
    for key, message in cls.check_parameters(cls.with_defaults(values)):
        ck.add((*path, key), message)
    return values
