"""Start-up of the ``slfm`` command: wall time of short commands, for one checkout or two compared.

Each command runs as ``slfm`` runs it (a fresh interpreter importing orchestrator.cli and calling
main), ``--repeats`` times; with ``--before DIR`` the two checkouts alternate run by run, so that a
busy machine slows both alike, and the ratio before / after is printed per command::

    git worktree add /tmp/before <commit>
    python scripts/startup_bench.py --before /tmp/before --repeats 15

The commands: ``--version``, ``--help``, ``validate scenarios/paper_regulation.yaml`` and a
10-step run of an FMU made by pythonfmu (another tool's FMU: built into a temporary folder first).
Figures are medians in seconds of wall time and of CPU time (user + system of the child process:
what the wall time is on an idle machine, for a start-up that runs on one core); they measure this
machine, not a target.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

FMU_SOURCE = """
from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class Integrator(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u, self.x = 1.0, 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("x", causality=Fmi2Causality.output))

    def do_step(self, t, dt):
        self.x += dt * self.u
        return True
"""

SCENARIO = """
time: {stop: 0.1, step: 0.01}
slaves:
  plant: {type: fmu, fmu: Integrator.fmu, initial: {u: 2.0}}
record:
  signals: [plant.x, plant.u]
"""


def third_party_run(folder: Path) -> Path:
    """A scenario of 10 steps of a pythonfmu FMU, in ``folder``."""
    (folder / "Integrator.py").write_text(FMU_SOURCE)
    build = [sys.executable, "-m", "pythonfmu", "build", "-f", str(folder / "Integrator.py"), "-d", str(folder)]
    subprocess.run(build, check=True, capture_output=True)
    scenario = folder / "ten_steps.yaml"
    scenario.write_text(SCENARIO)
    return scenario


def commands(folder: Path) -> dict[str, list[str]]:
    scenario = third_party_run(folder)
    out = folder / "out"
    return {
        "--version": ["--version"],
        "--help": ["--help"],
        "validate paper_regulation": ["validate", str(ROOT / "scenarios" / "paper_regulation.yaml")],
        "run 10 steps (pythonfmu FMU)": ["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"],
    }


def once(checkout: Path, args: list[str]) -> tuple[float, float]:
    """Wall and CPU time of one ``slfm ARGS`` with ``checkout`` first on the path."""
    env = {**os.environ, "PYTHONPATH": str(checkout)}
    code = "import sys; from orchestrator.cli import main; sys.exit(main())"
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", code, *args], env=env, cwd=checkout, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise SystemExit(f"slfm {' '.join(args)} in {checkout} failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return wall, (after.ru_utime - used.ru_utime) + (after.ru_stime - used.ru_stime)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", type=Path, help="another checkout to compare with (run alternately)")
    parser.add_argument("--after", type=Path, default=ROOT, help="the checkout measured (default: this one)")
    parser.add_argument("--repeats", type=int, default=11, help="runs per command and checkout (default 11)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        table = commands(Path(tmp))
        load = os.getloadavg()[0]
        print(f"python {sys.version.split()[0]}, {os.cpu_count()} cores, load {load:.1f}, {args.repeats} runs each")
        header = f"{'command':<30} {'wall':>7} {'cpu':>7}"
        if args.before:
            header += f" {'wall before':>12} {'cpu before':>11} {'ratio wall':>11} {'ratio cpu':>10}"
        print(header + "   (median s; ratio = before / after)")
        for label, argv in table.items():
            after, before = [], []
            for _ in range(args.repeats):
                if args.before:
                    before.append(once(args.before, argv))
                after.append(once(args.after, argv))
            wall, cpu = (statistics.median(x[i] for x in after) for i in (0, 1))
            line = f"{label:<30} {wall:7.3f} {cpu:7.3f}"
            if args.before:
                wall_b, cpu_b = (statistics.median(x[i] for x in before) for i in (0, 1))
                line += f" {wall_b:12.3f} {cpu_b:11.3f} {wall_b / wall:11.2f} {cpu_b / cpu:10.2f}"
            print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
