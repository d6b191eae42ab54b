"""Run a scenario's variants with the allocation counter (alloc_counter.c, LD_PRELOAD) around every call of
the native loop; prints {"control": N, STOP: {"allocations", "calls", "engine", "ticks"}, ...} as JSON.

Usage: ``LD_PRELOAD=alloc_counter.so python alloc_probe.py SCENARIO OUT STOP...`` (one run per stop time).
"""

from __future__ import annotations

import ctypes
import json
import sys
from pathlib import Path

from orchestrator.engine import native_loop
from orchestrator.run.runner import run_scenarios
from orchestrator.scenario.files import load_scenario


def main(path: str, out: str, stops: list[str]) -> dict[str, object]:
    counter = ctypes.CDLL(None)  # the preloaded counter's symbols are global
    counter.allocations.restype = ctypes.c_longlong
    counter.counting_on()
    ctypes.create_string_buffer(1 << 20)  # the control: an allocation the counter must see
    counter.counting_off()
    result: dict[str, object] = {"control": counter.allocations()}
    lib = native_loop.library()
    real = ctypes.c_void_p(ctypes.cast(lib.slfm_loop_run, ctypes.c_void_p).value)
    calls = []

    def counted(loop: object, observe: int, hooks: int, evaluated: int) -> int:
        calls.append(observe)
        args = (ctypes.c_int64(observe), ctypes.c_int64(hooks), ctypes.c_int64(evaluated))
        return counter.counted_call(real, loop, *args)

    lib.slfm_loop_run = counted
    for stop in stops:
        (scn,) = load_scenario(path, [f"time.stop={stop}"])
        before, n = counter.allocations(), len(calls)
        (run,) = run_scenarios([scn], Path(out) / stop, progress=False, plots=False)
        info = run.metrics["run"]
        result[stop] = {
            "allocations": counter.allocations() - before,
            "calls": len(calls) - n,
            "engine": info["engine"],
            "ticks": info["ticks"],
        }
    return result


if __name__ == "__main__":
    print(json.dumps(main(sys.argv[1], sys.argv[2], sys.argv[3:])))
