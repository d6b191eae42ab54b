"""Signal sources (constant, step, ramp, sine, table): Python slaves with one output ``y``."""

from __future__ import annotations

from typing import Any

from orchestrator.errors import TableError
from orchestrator.scenario.checks.core import Checker, did_you_mean, found
from orchestrator.scenario.checks.slaves import python_values
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import INVALID
from orchestrator.slaves.signals import SIGNAL_TYPES, read_table


def check_signals(ck: Checker, specs: dict[str, Any], slaves: dict[str, SlaveConfig]) -> None:
    """Add a configuration per valid signal to ``slaves``."""
    for name, spec in specs.items():
        path = ("signals", name)
        if spec is INVALID:
            continue
        if name in slaves:
            ck.add(path, f"a signal cannot have the name of slave {name!r}")
            continue
        kind = spec.get("type")
        if kind not in SIGNAL_TYPES:
            hint = did_you_mean(kind, list(SIGNAL_TYPES)) if isinstance(kind, str) else ""
            ck.add((*path, "type"), f"expected one of {', '.join(SIGNAL_TYPES)}, found {found(kind)}{hint}")
            continue
        cls = SIGNAL_TYPES[kind]
        given = {k: v for k, v in spec.items() if k != "type"}
        if kind == "table":
            given.setdefault("base_dir", str(ck.base))
        values = python_values(ck, path, cls, given, None)
        if kind == "table" and isinstance(values.get("file"), str):
            table = ck.base / values["file"]
            try:  # read now, so a bad table is a problem of the scenario, not a failure of the run
                read_table(table, values.get("column") or None)
            except TableError as exc:
                message = str(exc)
                key = "column" if "has no column" in message and values.get("column") else "file"
                ck.add((*path, key), f"table file {table} does not exist" if not table.exists() else message)
        slaves[name] = SlaveConfig(name=name, type="signal", variables=cls.declared_variables(), values=values, cls=cls)
