"""The compiled loop over communication points (native_loop.c): its build, its structures, its return codes.

The C file is built into the per-user cache (orchestrator.native) like the CSV sink; the structures
here mirror its ``Stage`` and ``Loop`` field for field (every field 8 bytes wide), and
:func:`library` refuses a build whose layout differs. What fills them from a master and drives the
loop is orchestrator.run.native_engine.
"""

from __future__ import annotations

import ctypes
from functools import cache
from pathlib import Path
from typing import Any, ClassVar

from orchestrator import native
from orchestrator.errors import InternalError

_SOURCE = Path(__file__).with_name("native_loop.c")
_FLAGS = ("-ffp-contract=off", "-fvisibility=default")  # no fused multiply-add: Python's arithmetic, bit for bit

# Stage kinds and the codes slfm_loop_run returns (the enums of native_loop.c).
FMI2, FMI3, CONSTANT, STEP, RAMP, SINE, TABLE_LINEAR, TABLE_HOLD = range(8)
OBSERVE, HOOKS, FAIL_SET, FAIL_GET, NOT_FINITE, FAIL_STEP, BAD_CALL = range(7)
NEVER = -1  # the `hooks` argument when no tick of the run needs Python's hooks


class Stage(ctypes.Structure):
    """One slave's part of the tick (``Stage`` in native_loop.c)."""

    _fields_: ClassVar[list[tuple[str, Any]]] = [
        (name, ctypes.c_int64)
        for name in (
            "kind",
            "multiple",
            "pre_read",
            "post_read",
            "out_start",
            "n_out",
            "src_start",
            "n_in",
            "rec_start",
            "n_rec",
        )
    ] + [
        ("instance", ctypes.c_void_p),
        ("set", ctypes.c_void_p),
        ("get", ctypes.c_void_p),
        ("step", ctypes.c_void_p),
        ("in_vr", ctypes.c_void_p),
        ("in_buf", ctypes.c_void_p),
        ("out_vr", ctypes.c_void_p),
        ("out_buf", ctypes.c_void_p),
        ("terminate", ctypes.c_void_p),
        ("last_time", ctypes.c_void_p),
        ("p", ctypes.c_double * 6),
        ("table_t", ctypes.c_void_p),
        ("table_v", ctypes.c_void_p),
        ("table_n", ctypes.c_int64),
    ]


class Loop(ctypes.Structure):
    """The whole loop (``Loop`` in native_loop.c)."""

    _fields_: ClassVar[list[tuple[str, Any]]] = [
        ("n_stages", ctypes.c_int64),
        ("stages", ctypes.c_void_p),
        ("jacobi", ctypes.c_int64),
        ("decimated", ctypes.c_int64),
        ("t0", ctypes.c_double),
        ("h", ctypes.c_double),
        ("values", ctypes.c_void_p),
        ("reached", ctypes.c_void_p),
        ("delayed", ctypes.c_void_p),
        ("n_delayed", ctypes.c_int64),
        ("delayed_src", ctypes.c_void_p),
        ("src_index", ctypes.c_void_p),
        ("src_gain", ctypes.c_void_p),
        ("src_offset", ctypes.c_void_p),
        ("src_delayed", ctypes.c_void_p),
        ("rec_pairs", ctypes.c_void_p),
        ("n_rec", ctypes.c_int64),
        ("rec_slots", ctypes.c_void_p),
        ("decimation", ctypes.c_int64),
        ("rows", ctypes.c_void_p),
        ("row_capacity", ctypes.c_int64),
        ("row_end", ctypes.c_int64),
        ("k", ctypes.c_int64),
        ("fail_stage", ctypes.c_int64),
        ("fail_status", ctypes.c_int64),
        ("fail_index", ctypes.c_int64),
        ("stage", ctypes.c_int64),
        ("call", ctypes.c_int64),
    ]


def _build(path: Path) -> None:
    native.compile_c([_SOURCE], path, flags=_FLAGS)


@cache
def library() -> ctypes.CDLL:
    """The compiled loop from the build cache (built there first if needed).

    Raises
    ------
    CompilerNotFoundError, BuildError, CacheError
        It is not cached and cannot be built.
    """
    path = native.cached("native-loop", native.digest(_SOURCE.read_bytes(), *_FLAGS), ".so", _build)
    lib = ctypes.CDLL(str(path))  # a CDLL call releases the GIL: the interrupt watcher thread keeps running
    lib.slfm_loop_run.argtypes = [ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64, ctypes.c_int64]
    lib.slfm_loop_run.restype = ctypes.c_int
    lib.slfm_loop_layout.restype = ctypes.c_int64
    lib.slfm_signals_install.restype = ctypes.c_int
    if lib.slfm_loop_layout() != ctypes.sizeof(Stage) * 1000 + ctypes.sizeof(Loop):
        raise InternalError(0.0, f"the native loop {path} does not match its Python layout")
    return lib
