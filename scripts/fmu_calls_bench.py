"""Cost of one FMU slave call on its C path (orchestrator/slaves/fmu/fast_calls.c) and on its ctypes path.

The paper plant FMU (built-in SLFMPlant, 2 modes) bound to its input and its 10 outputs, once with
each path; set_inputs, get_outputs and do_step are timed with ``timeit``, the two paths taking turns
over the repetitions. Prints the median microseconds per call of each and their ratio.

Usage: ``python scripts/fmu_calls_bench.py [--calls N] [--repeats R]``
"""

from __future__ import annotations

import argparse
import statistics
import timeit
from collections.abc import Callable

from fmus.build import ensure_builtin
from orchestrator.slaves.fmu.fmi2 import FMUSlave

OUTPUTS = ["theta_t", "theta_c", "tau_applied", "tau_cmd", "theta", "dtheta", "p1", "dp1", "p2", "dp2"]


def plant(fast: bool) -> FMUSlave:
    """The plant slave, bound and initialized, on the C path (``fast``) or on the ctypes path."""
    slave = FMUSlave("plant", ensure_builtin("SLFMPlant", 2))
    slave.FAST_CALLS = fast
    slave.bind(["tau"], OUTPUTS)
    slave.setup(0.0, {})
    slave.enter_initialization()
    slave.exit_initialization()
    if (slave._calls is not None) != fast:
        raise SystemExit("the C path could not be built here (a C compiler and Python's headers are needed)")
    return slave


def calls(slave: FMUSlave) -> dict[str, Callable[[], object]]:
    def step() -> None:
        slave.do_step(slave._t, 1e-3)

    return {"set_inputs": lambda: slave.set_inputs((0.01,)), "get_outputs": slave.get_outputs, "do_step": step}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=100_000, help="calls per timing (default 100000)")
    parser.add_argument("--repeats", type=int, default=5, help="timings per call and path (default 5)")
    args = parser.parse_args()
    slaves = {"C": plant(True), "ctypes": plant(False)}
    samples: dict[tuple[str, str], list[float]] = {}
    for _ in range(args.repeats):
        for path, slave in slaves.items():
            for name, call in calls(slave).items():
                us = timeit.timeit(call, number=args.calls) / args.calls * 1e6
                samples.setdefault((path, name), []).append(us)
    for name in ("set_inputs", "get_outputs", "do_step"):
        c, py = (statistics.median(samples[(path, name)]) for path in ("C", "ctypes"))
        print(f"{name:12s} C path {c:.3f} us   ctypes path {py:.3f} us   ratio {c / py:.2f}")
    for slave in slaves.values():
        slave.close()


if __name__ == "__main__":
    main()
