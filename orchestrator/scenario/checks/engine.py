"""Whether a scenario can run on the native engine, from its configuration (``engine: native`` is refused
at validation otherwise, naming the slave and the reason; orchestrator.run.native_engine decides the run)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from orchestrator.scenario.slave_types import slave_type
from orchestrator.slaves.signals import Constant, Ramp, Sine, Step, Table

SIGNALS = (Constant, Step, Ramp, Sine, Table)
"""The signal classes the native loop computes itself."""


def config_obstacle(
    slaves: Mapping[str, Any], connections: Sequence[Any], record: Sequence[str], events: Sequence[Any], paced: bool
) -> str | None:
    """Why a validated scenario cannot run on the native engine, from its configuration alone (None: it may).

    Parameters
    ----------
    slaves : mapping of str to SlaveConfig
    connections : sequence of Connection
    record : sequence of str
    events : sequence of dict
    paced : bool
        The run is paced in real time.
    """
    if paced:
        return "the run is paced in real time"
    for name, cfg in slaves.items():
        native = slave_type(cfg.type).native  # the slave type's record says what the native loop can step
        why = native(cfg) if native is not None else f"is of type {cfg.type}, which the native loop does not step"
        if why:
            return f"slave {name} {why}"
    bound = [(c.src, c.src_var) for c in connections] + [(c.dst, c.dst_var) for c in connections]
    bound += [(n.split(".", 1)[0], n.split(".", 1)[1]) for n in record]
    for slave, var in bound:
        v = slaves[slave].variables.get(var)
        if v is not None and (v.type != "Float64" or v.shape or v.element_of is not None):
            kind = f"an array of {v.type}" if v.shape else v.type
            return f"slave {slave}: {var} is {kind}, a type the native loop does not carry (it carries Float64)"
    for event in events:
        if event.get("fault"):
            return f"the event at t = {event['time']:g} s injects a sensor fault (a Python hook on an output)"
    return None
