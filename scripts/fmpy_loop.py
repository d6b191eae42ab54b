"""Run an SSP package of Co-Simulation FMUs in a loop written with FMPy alone (no slfm in the loop).

Usage::

    python scripts/fmpy_loop.py PACKAGE.ssp --order controller,plant,observer --stop 10 --step 0.001 \
        --variables plant.theta_t,controller.tau --out fmpy.csv

Each component is FMPy's FMU2Slave with the values of its parameter binding (.ssv) applied before
initialization. At every communication point t_k, in ``--order``, each component's connected inputs
are set from their sources' outputs as they are at that moment, then every component steps: the
Gauss-Seidel exchange slfm's master uses (docs/exchange-semantics.md), here without slfm, so that a
package exported by ``slfm export-ssp`` can be checked against the run it came from. Unconnected
inputs keep their start values. Writes time and the ``--variables`` at t_0 .. t_N to ``--out``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssd, read_ssv

MAX_STEPS = 10_000_000


def run(package: str, order: list[str], stop: float, h: float, variables: list[str]) -> np.ndarray:
    """Rows (t, variables...) at every communication point of the package run in FMPy."""
    ssd = read_ssd(package)
    components = {e.name: e for e in ssd.system.elements}
    missing = [n for n in order if n not in components] + [n for n in components if n not in order]
    if missing:
        raise SystemExit(f"--order must name every component once: {', '.join(sorted(components))}")
    steps = round(stop / h)
    if not 0 < steps <= MAX_STEPS:
        raise SystemExit(f"--stop / --step gives {steps} steps: expected 1 to {MAX_STEPS}")
    feeds: dict[str, list[tuple[str, str, str]]] = {n: [] for n in components}
    for c in ssd.system.connections:
        if c.startElement and c.endElement:
            feeds[c.endElement].append((c.endConnector, c.startElement, c.startConnector))
    with tempfile.TemporaryDirectory() as tmp:
        slaves, refs = {}, {}
        with zipfile.ZipFile(package) as zf:
            for name in order:
                element = components[name]
                fmu = zf.extract(element.source, tmp)
                md = read_model_description(fmu)
                refs[name] = {v.name: v.valueReference for v in md.modelVariables}
                slave = FMU2Slave(
                    guid=md.guid,
                    unzipDirectory=extract(fmu, str(Path(tmp) / name)),
                    modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name,
                )
                slave.instantiate()
                slave.setupExperiment(startTime=0.0)
                for binding in element.parameterBindings:
                    ssv = read_ssv(zf.extract(binding.source, tmp))
                    values = {p.name: float(p.value) for p in ssv.parameters}
                    slave.setReal([refs[name][k] for k in values], list(values.values()))
                slave.enterInitializationMode()
                slave.exitInitializationMode()
                slaves[name] = slave
        probes = [(v.split(".", 1)[0], refs[v.split(".", 1)[0]][v.split(".", 1)[1]]) for v in variables]
        out = np.empty((steps + 1, 1 + len(variables)))
        for k in range(steps + 1):
            t = k * h
            for name in order:
                for dst, src, var in feeds[name]:
                    value = slaves[src].getReal([refs[src][var]])[0]
                    slaves[name].setReal([refs[name][dst]], [value])
            out[k] = [t, *(slaves[s].getReal([vr])[0] for s, vr in probes)]
            if k < steps:
                for name in order:
                    slaves[name].doStep(currentCommunicationPoint=t, communicationStepSize=h)
        for slave in slaves.values():
            slave.terminate()
            slave.freeInstance()
    return out


def main(argv: list[str] | None = None) -> int:
    """Run the package; returns the exit code."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("package", help="an SSP package of FMI 2.0 Co-Simulation FMUs")
    parser.add_argument("--order", required=True, help="comma-separated components in evaluation order")
    parser.add_argument("--stop", type=float, default=1.0, help="end time (s)")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step (s)")
    parser.add_argument("--variables", required=True, help="comma-separated component.variable names")
    parser.add_argument("--out", required=True, help="the CSV file written")
    args = parser.parse_args(argv)
    names = [v for v in args.variables.split(",") if v]
    rows = run(args.package, args.order.split(","), args.stop, args.step, names)
    np.savetxt(args.out, rows, delimiter=",", header=",".join(["time", *names]), comments="", fmt="%.17g")
    print(f"fmpy ran {args.package}: {len(rows) - 1} steps, {len(names)} variables -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
