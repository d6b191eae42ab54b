"""slfm-cosim's co-simulation engine, scenario files, results and studies.

The names most code needs are here, imported on first use (``import orchestrator`` itself loads
nothing else)::

    from orchestrator import Connection, Master, Param, PythonSlave, Variable, open_fmu

The layers and what each module does: docs/architecture.md (tests/test_architecture.py reads its
diagram and keeps imports going down).
"""

from __future__ import annotations

import importlib
from typing import Any

_API = {
    "Master": "orchestrator.engine.master",
    "Connection": "orchestrator.engine.graph",
    "Slave": "orchestrator.engine.slave",
    "Variable": "orchestrator.engine.slave",
    "PythonSlave": "orchestrator.slaves.python",
    "Param": "orchestrator.slaves.python",
    "open_fmu": "orchestrator.slaves.fmu",
    "load_scenario": "orchestrator.scenario.files",
    "run_scenarios": "orchestrator.run.runner",
    "simulate": "orchestrator.run.runner",
}

__all__ = sorted(_API)


def __getattr__(name: str) -> Any:
    if name in _API:
        return getattr(importlib.import_module(_API[name]), name)
    raise AttributeError(f"module 'orchestrator' has no attribute {name!r}")
