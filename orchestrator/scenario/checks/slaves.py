"""The slaves of a scenario: FMUs (files or built-in), Python classes, hardware bridges."""

from __future__ import annotations

from typing import Any

from orchestrator import plugins
from orchestrator.engine.slave import Variable
from orchestrator.engine.types import FLOATS, RANGES
from orchestrator.errors import FMUDescriptionError, SlaveClassError, shown
from orchestrator.files import path_problem
from orchestrator.scenario.checks.core import Checker, did_you_mean, found
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.ssp import read_parameter_set
from orchestrator.slaves.fmu import choose_interface
from orchestrator.slaves.fmu.description import describe_fmu, flatten
from orchestrator.slaves.python import PythonSlave, check_class_path, load_slave_class


def fmu_slave(ck: Checker, name: str, spec: dict[str, Any], model: Any) -> SlaveConfig | None:
    """A slave backed by an FMU (a file or builtin:NAME): its variables and start values."""
    kind, path = spec["type"], ("slaves", name)
    fmu_ref = spec.get("fmu")
    if not fmu_ref:
        what = "the FMU whose interface the rig offers" if kind == "hil" else "a file or builtin:NAME"
        ck.add((*path, "type"), f"a slave of type {kind} needs a key 'fmu' ({what})")
        return None
    builtin, fmu_path, values = None, None, {}
    twin, twin_values = None, {}
    if fmu_ref.startswith("builtin:"):
        builtin = fmu_ref.split(":", 1)[1]
        try:
            provider = plugins.builtin_fmu(builtin)
        except plugins.PluginError as exc:
            ck.add((*path, "fmu"), str(exc))
            return None
        if spec.get("sample") is not None and provider.sampled is None:
            sampled = ", ".join(f"builtin:{n}" for n, p in plugins.registry().fmus.items() if p.sampled) or "none"
            ck.add((*path, "sample"), f"{fmu_ref} has no sampled build (those that have one: {sampled})")
            return None
        variables = dict(provider.variables(model))
        if model is not None:
            values.update(provider.start_values(model))
        if provider.twin is not None:  # the twin's parameters, not the FMU's own variables
            try:
                twin = load_slave_class(provider.twin)
            except SlaveClassError as exc:
                ck.add((*path, "fmu"), str(exc))
                return None
            given = spec.get("parameters") or {}
            twin_values = python_values(ck, (*path, "parameters"), twin, given, model, twin_of=fmu_ref)
            if spec.get("parameters_from"):  # its FMU values are derived from the twin's after this
                ck.add(
                    (*path, "parameters_from"),
                    f"the compiled model {fmu_ref} takes {twin.__name__}'s parameters under 'parameters'; "
                    "a parameter set of its FMU variables applies to the FMU file (slfm build-fmu) instead",
                )
            spec = {**spec, "parameters": None, "parameters_from": None}
    else:
        if spec.get("sample") is not None:
            ck.add(
                (*path, "sample"),
                f"sample: is for a builtin:NAME with a sampled build, not the file {fmu_ref} (an FMU file "
                "declares its own clocks)",
            )
            return None
        too_long = path_problem(fmu_ref)
        if too_long:
            ck.add((*path, "fmu"), too_long)
            return None
        fmu_path = (ck.base / fmu_ref).resolve()
        try:
            variables = describe_fmu(fmu_path)
            if spec.get("interface"):
                choose_interface(fmu_path, spec["interface"])
        except FMUDescriptionError as exc:
            ck.add((*path, "interface" if fmu_path.is_file() and spec.get("interface") else "fmu"), str(exc))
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
        twin=twin,
        twin_values=twin_values,
    )


def python_slave(ck: Checker, name: str, spec: dict[str, Any], model: Any) -> SlaveConfig | None:
    """A slave of a PythonSlave class: the class, its checked parameters and initial inputs."""
    path = ("slaves", name)
    if not spec.get("class"):
        ck.add((*path, "type"), "a slave of type python needs a key 'class' (package.module:Class)")
        return None
    try:
        if not ck.import_code:  # slfm validate --no-import: the form only, no code of the scenario runs
            check_class_path(spec["class"])
            return None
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


def check_hil(ck: Checker, path: tuple, hil: dict[str, Any] | None, key: str = "hil") -> bool:
    """Check a hil section (or the dcp section, ``key``): an address or an emulator, addresses that resolve
    (``bind`` to one of this machine), a key variable that is set, and emulator options that exist and
    are in range."""
    from orchestrator.slaves.hil.bridge import link_key, resolve_address
    from orchestrator.slaves.hil.rig import build_parser, check_options

    if not hil or (not hil.get("address") and hil.get("emulator") is None):
        ck.add((*path, key), f"a slave of type {key} needs {key}.address (HOST:PORT of the rig) or {key}.emulator")
        return False
    ok = True
    for field in ("address", "bind"):
        if hil.get(field):
            try:
                resolve_address(hil[field], local=field == "bind")
            except ValueError as exc:
                ck.add((*path, key, field), str(exc))
                ok = False
    try:
        link_key(hil.get("key_env"))
    except ValueError as exc:
        ck.add((*path, key, "key_env"), str(exc).removeprefix("hil.key_env: "))
        ok = False
    parser = build_parser()
    actions = {a.dest: a for a in parser._actions if a.dest not in ("help", "listen", "key_env", "protocol", "dcpx")}
    options = parser.parse_args([])
    for option_name, value in (hil.get("emulator") or {}).items():
        where = (*path, key, "emulator", option_name)
        action = actions.get(option_name)
        if action is None:
            ck.add(
                where,
                f"unknown emulator option {option_name!r}{did_you_mean(option_name, sorted(actions))} "
                f"(expected one of: {', '.join(sorted(actions))})",
            )
            ok = False
            continue
        convert = action.type
        try:
            setattr(options, option_name, convert(value) if callable(convert) else value)
        except (TypeError, ValueError):
            kinds: dict[object, str] = {float: "a number", int: "an integer"}
            kind = kinds.get(convert, "a value")
            ck.add(where, f"expected {kind}, found {found(value)}")
            ok = False
    problem = check_options(options) if ok else None
    if problem:
        option = problem.split(" ", 1)[0].split(":", 1)[0].lstrip("-").replace("-", "_")
        ck.add((*path, key, "emulator", option), problem)
        ok = False
    return ok


def _ssv_values(ck: Checker, path: tuple, variables: dict[str, Variable], ref: str) -> dict[str, float]:
    """Parameter values of an SSP parameter set (.ssv), checked against the FMU's variables."""
    key = (*path, "parameters_from")
    file = (ck.base / ref).resolve()
    if not file.exists():
        ck.add(key, f"parameter set file {file} does not exist")
        return {}
    try:
        parameters = read_parameter_set(file)
    except ValueError as exc:  # InputError (not a regular file, too large) included
        ck.add(key, str(exc))
        return {}
    values: dict[str, float] = {}
    settable = [n for n, v in variables.items() if v.causality in ("parameter", "input", "output")]
    for p in parameters:
        v = variables.get(p.name)
        name = shown(p.name)
        if v is None or p.name not in settable:
            ck.add(key, f"{file.name}: the FMU has no variable {name}{did_you_mean(p.name, settable)}")
        elif p.type != "Real":
            ck.add(key, f"{file.name}: {p.name} is {p.type}; only Real values are read")
        elif p.name in values and values[p.name] != float(p.value):
            ck.add(key, f"{file.name}: {p.name} is given twice, as {values[p.name]:g} and as {float(p.value):g}")
        else:
            values[p.name] = float(p.value)
    return values


def _settable_at_start(v: Variable) -> bool:
    """What FMI lets an importer set before initialization: inputs, and non-constant exact/approx values."""
    return v.causality == "input" or (v.variability != "constant" and v.initial in ("exact", "approx"))


def _attributes(v: Variable) -> str:
    parts = [f"causality = {v.causality}"]
    parts += [f"{k} = {getattr(v, k)}" for k in ("variability", "initial") if getattr(v, k)]
    return ", ".join(parts)


def value_problem(v: Variable, value: Any) -> str | None:
    """None if ``value`` suits the variable's type (and shape), else what was expected and found."""
    if v.shape:
        size = 1
        for n in v.shape:
            size *= n
        flat = flatten(value)
        if not isinstance(value, list) or len(flat) != size:
            return f"expected a list of {size} values for an array of shape {list(v.shape)}, found {found(value)}"
        element = Variable(v.name, v.causality, type=v.type)
        return next((p for p in (value_problem(element, x) for x in flat) if p), None)
    kind = v.type
    if kind in FLOATS:
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        return None if ok else f"expected a number, found {found(value)}"
    if kind == "Boolean":
        return None if isinstance(value, bool) else f"expected true or false (Boolean), found {found(value)}"
    if kind in RANGES:
        if isinstance(value, bool) or not isinstance(value, int):
            return f"expected an integer ({kind}), found {found(value)}"
        lo, hi = RANGES[kind]
        return None if lo <= value <= hi else f"expected an integer in [{lo}, {hi}] ({kind}), found {value}"
    if kind == "String":
        return None if isinstance(value, str) else f"expected a string, found {found(value)}"
    if kind == "Binary":
        try:
            bytes.fromhex(value)
            return None
        except (TypeError, ValueError):
            return f"expected hexadecimal text (Binary), found {found(value)}"
    return f"variables of type {kind} cannot be given a value"


def _fmu_values(ck: Checker, path: tuple, variables: dict[str, Variable], spec: dict[str, Any]) -> dict[str, Any]:
    values: dict[str, Any] = {}
    for section in ("parameters", "initial"):
        for var, value in (spec.get(section) or {}).items():
            v = variables.get(var)
            key = (*path, section, var)
            if section == "parameters":
                if v is None or v.causality != "parameter":
                    names = [n for n, x in variables.items() if x.causality == "parameter"]
                    extra = f" ({var} has {_attributes(v)})" if v is not None else ""
                    ck.add(key, f"the FMU has no parameter {var!r}{did_you_mean(var, names)}{extra}")
                    continue
                if v.variability == "constant":
                    ck.add(key, f"{var} is a constant ({_attributes(v)}): it cannot be set")
                    continue
            else:
                if v is None:
                    names = [n for n, x in variables.items() if _settable_at_start(x)]
                    ck.add(key, f"the FMU has no variable with a start value {var!r}{did_you_mean(var, names)}")
                    continue
                if not _settable_at_start(v):
                    ck.add(
                        key,
                        f"{var} takes no start value ({_attributes(v)}): the FMU computes it"
                        if v.initial == "calculated"
                        else f"{var} takes no start value ({_attributes(v)})",
                    )
                    continue
            if v.type == "Binary" and isinstance(value, str) and value_problem(v, value) is None:
                value = bytes.fromhex(value)
            else:
                problem = value_problem(v, value)
                if problem:
                    ck.add(key, problem)
                    continue
            values[var] = value
    return values


def python_values(
    ck: Checker, path: tuple, cls: type[PythonSlave], given: dict[str, Any], model: Any, twin_of: str = ""
) -> dict[str, Any]:
    """Parameters of a Python slave given at key ``path``, checked against the class.

    A class with a parameter named ``model`` gets the scenario's resolved ``model:`` section there
    unless the scenario gives one. ``twin_of``: the compiled model (``builtin:NAME``) that takes the
    class's parameters, named in the messages instead.
    """
    values = dict(given)
    for key in given:
        if key not in cls.PARAMETERS:
            if twin_of:
                names = [k for k in cls.PARAMETERS if k != "model"]
                ck.add(
                    (*path, key),
                    f"the compiled model {twin_of} has no parameter {key!r}{did_you_mean(key, names)} "
                    f"(it takes the parameters of {cls.__name__}: {', '.join(names)})",
                )
            else:
                ck.add(
                    (*path, key), f"{cls.__name__} has no parameter {key!r}{did_you_mean(key, list(cls.PARAMETERS))}"
                )
            values.pop(key)
    if "model" in cls.PARAMETERS and "model" not in values and model is not None:
        values["model"] = model
    for key, message in cls.check_parameters(cls.with_defaults(values)):
        ck.add((*path, key), message)
    return values
