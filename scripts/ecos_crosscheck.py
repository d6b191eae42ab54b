"""Run SLFMPlant.fmu in a second, independent FMI importer (Ecos) and compare with FMPy.

Usage (ecospy needs the tbb package's libraries on the loader path)::

    LD_LIBRARY_PATH="$(python -c 'import sys; print(sys.prefix)')/lib" python scripts/ecos_crosscheck.py

Prints the largest difference of theta_t and theta_c over a random piecewise-constant torque
sequence and exits 0 when it is at most 1e-9 rad.
"""

from __future__ import annotations

import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from fmus.build import ensure_fmu

TOLERANCE = 1e-9
H = 1e-3
STEPS = 3000


def torque_sequence(seed: int = 7) -> np.ndarray:
    """Torque held for random stretches of 1 to 200 steps."""
    rng = np.random.default_rng(seed)
    u = np.empty(STEPS)
    k = 0
    while k < STEPS:
        n = int(rng.integers(1, 200))
        u[k : k + n] = rng.uniform(-0.2, 0.2)
        k += n
    return u


def run_fmpy(fmu: str, u: np.ndarray) -> np.ndarray:
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="SLFMPlant", instanceName="plant")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    out = np.empty((STEPS, 2))
    for k in range(STEPS):
        slave.setReal([vr["tau"]], [u[k]])
        slave.doStep(k * H, H)
        out[k] = slave.getReal([vr["theta_t"], vr["theta_c"]])
    slave.terminate()
    slave.freeInstance()
    return out


def run_ecos(fmu: str, u: np.ndarray) -> np.ndarray:
    from ecospy import EcosSimulation, EcosSimulationStructure

    structure = EcosSimulationStructure()
    structure.add_model("plant", fmu)
    out = np.empty((STEPS, 2))
    with EcosSimulation(structure=structure, step_size=H) as sim:
        sim.init()
        for k in range(STEPS):
            sim.set_real("plant::tau", float(u[k]))
            sim.step()
            out[k] = sim.get_real("plant::theta_t"), sim.get_real("plant::theta_c")
        sim.terminate()
    return out


def main() -> int:
    """Compare the two importers; return the exit code."""
    fmu = str(ensure_fmu(2))
    u = torque_sequence()
    a, b = run_fmpy(fmu, u), run_ecos(fmu, u)
    diff = float(np.max(np.abs(a - b)))
    print(f"steps={STEPS} h={H} max|theta_fmpy - theta_ecos|={diff:.3e} rad (tolerance {TOLERANCE:g})")
    print(f"final theta_t: fmpy={a[-1, 0]!r} ecos={b[-1, 0]!r}")
    return 0 if diff <= TOLERANCE else 1


if __name__ == "__main__":
    sys.exit(main())
