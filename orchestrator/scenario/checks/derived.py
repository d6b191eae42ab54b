"""Parameters of Python slaves that follow from the rest of the scenario (PythonSlave.scenario_values).

Run after the connections are checked: a slave may ask what feeds one of its inputs, and how large
that source can be (a controller derives the bound of a matched disturbance from the signal
connected to the plant's disturbance input, and refuses a switching gain below it).
"""

from __future__ import annotations

from orchestrator.engine.graph import Connection
from orchestrator.engine.slave import Slave
from orchestrator.scenario.checks.core import Checker, parse_endpoint
from orchestrator.scenario.model import SlaveConfig
from orchestrator.slaves.python import Feed, PythonSlave


class _View:
    def __init__(self, slaves: dict[str, SlaveConfig], connections: list[Connection]) -> None:
        self._slaves = slaves
        self._into = {(c.dst, c.dst_var): c for c in connections}

    def feed(self, endpoint: str) -> Feed | None:
        slave, var = parse_endpoint(endpoint)
        c = self._into.get((slave, var)) if var is not None else None
        if c is None:
            return None
        return Feed(f"{c.src}.{c.src_var}", c.gain, c.offset, self._bound(c))

    def _bound(self, c: Connection) -> float | None:
        cfg = self._slaves.get(c.src)
        if cfg is None or cfg.type != "signal" or cfg.cls is None or not issubclass(cfg.cls, PythonSlave):
            return None
        bound_of = getattr(cfg.cls, "bound", None)
        if bound_of is None:
            return None
        try:
            bound = float(bound_of(cfg.cls.with_defaults(cfg.values)))
        except (ValueError, TypeError, OSError):  # a table that cannot be read is reported by its own check
            return None
        out = abs(c.gain) * bound + abs(c.offset)
        return max(out, abs(c.initial)) if c.delayed else out


def check_derived(ck: Checker, slaves: dict[str, SlaveConfig], connections: list[Connection]) -> None:
    """Add each Python slave's derived parameters to its configuration; record its problems.

    A compiled twin (an FMU that takes a Python class's parameters) derives them the same way, then
    gets its FMU parameter values from them.
    """
    view = _View(slaves, connections)
    for name, cfg in slaves.items():
        cls: type[Slave] | None = cfg.cls if cfg.type == "python" else cfg.twin
        if cls is None or not issubclass(cls, PythonSlave):
            continue
        values = cfg.values if cfg.type == "python" else cfg.twin_values
        given = {k: v for k, v in values.items() if k in cls.PARAMETERS}
        derived, problems = cls.scenario_values(name, cls.with_defaults(given), frozenset(given), view)
        for key, value in derived.items():
            if key not in given:
                values[key] = value
        for key, message in problems:
            ck.add(("slaves", name, "parameters", key), message)
        if cfg.twin is not None and not problems:
            _compiled_values(ck, name, cfg)


def _compiled_values(ck: Checker, name: str, cfg: SlaveConfig) -> None:
    """A compiled twin's FMU parameters from its checked twin parameters (plugins.BuiltinFMU.derive)."""
    from orchestrator import plugins

    assert cfg.builtin is not None and cfg.twin is not None
    derive = plugins.builtin_fmu(cfg.builtin).derive
    if derive is None:
        return
    h = (ck.tree.get("time") or {}).get("step")
    step = h * cfg.step_multiple if isinstance(h, int | float) else None
    try:
        cfg.values.update(derive(cfg.twin.with_defaults(cfg.twin_values), step))
    except ValueError as exc:  # numpy's LinAlgError included
        ck.add(("slaves", name, "parameters"), f"the compiled model builtin:{cfg.builtin} cannot be designed: {exc}")
