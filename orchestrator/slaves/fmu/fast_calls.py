"""The C hot path of FMU slaves (orchestrator/slaves/fmu/fast_calls.c): its build and its loading.

The extension is compiled against this interpreter's headers into the per-user build cache
(orchestrator.native), like the native loop and the CSV sink. Where it cannot be had (no C compiler,
no Python headers, an unusable cache) :func:`module` returns None and the slaves keep their ctypes
calls, which behave the same and cost 0.3-0.5 us more per call.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
import logging
import sys
import sysconfig
from functools import cache
from pathlib import Path
from types import ModuleType

from orchestrator import native
from orchestrator.errors import SlfmError

_SOURCE = Path(__file__).with_name("fast_calls.c")
_NAME = "_fast_calls"  # PyInit__fast_calls
log = logging.getLogger("slfm.native")


def _headers() -> Path | None:
    include = sysconfig.get_paths().get("include")
    return Path(include) if include and (Path(include) / "Python.h").is_file() else None


@cache
def module() -> ModuleType | None:
    """The compiled extension from the build cache (built there first if needed), or None if it
    cannot be had here; why is logged once."""
    include = _headers()
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    if include is None:
        log.info("FMU slaves call through ctypes: this Python has no headers (Python.h) to build their C path")
        return None
    try:
        # the interpreter's version and ABI are inputs: an extension built for another one must not load
        key = native.digest(_SOURCE.read_bytes(), sys.version, suffix, str(include))
        path = native.cached("fast-calls", key, suffix, lambda p: native.compile_c([_SOURCE], p, include=[include]))
        loader = importlib.machinery.ExtensionFileLoader(_NAME, str(path))
        spec = importlib.util.spec_from_file_location(_NAME, path, loader=loader)
        assert spec is not None and spec.loader is not None
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    except (SlfmError, OSError, ImportError) as exc:
        log.info("FMU slaves call through ctypes: their C path cannot be built here: %s", exc)
        return None
    return mod
