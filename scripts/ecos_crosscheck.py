"""Run SLFMPlant.fmu in a second, independent FMI importer (Ecos) and compare with FMPy.

Usage (ecospy needs the tbb package's libraries on the loader path)::

    LD_LIBRARY_PATH="$(python -c 'import sys; print(sys.prefix)')/lib" python scripts/ecos_crosscheck.py
    ... python scripts/ecos_crosscheck.py --ssp PACKAGE.ssp    # from `slfm export-ssp`
    ... python scripts/ecos_crosscheck.py --fmi 3              # Ecos runs the FMI 3.0 build
    ... python scripts/ecos_crosscheck.py --system PACKAGE.ssp --parameter-set NAME --stop 2 \
            --variables link::theta_t,rig::theta --out ecos.csv   # any package, as Ecos runs it

Prints the largest difference of theta_t and theta_c over a random piecewise-constant torque
sequence and exits 0 when it is at most 1e-9 rad. With ``--ssp``, Ecos loads the package and its
parameter set for the component ``plant``, FMPy runs the package's FMU with the values it reads
from the package's .ssv, and a third line gives the difference from the FMU's own defaults (to
show that the parameter set was applied). With ``--fmi 3``, Ecos runs the FMI 3.0 build of the
plant and FMPy the FMI 2.0 build: the same physics behind two standards and two importers.
With ``--system``, Ecos runs a whole package at h = 1 ms and writes the given variables after
every step (time first) to ``--out``: what an SSP import is compared with.
"""

from __future__ import annotations

import argparse
import sys
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from fmus.build import ensure_builtin, ensure_fmu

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


def run_fmpy(fmu: str, u: np.ndarray, values: dict[str, float] | None = None) -> np.ndarray:
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="SLFMPlant", instanceName="plant")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    for name, value in (values or {}).items():
        slave.setReal([vr[name]], [value])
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


def run_ecos(fmu: str | None, u: np.ndarray, ssp: str | None = None, parameter_set: str | None = None) -> np.ndarray:
    from ecospy import EcosSimulation, EcosSimulationStructure

    if ssp is None:
        structure = EcosSimulationStructure()
        structure.add_model("plant", fmu)
        source = {"structure": structure}
    else:
        source = {"ssp_path": ssp}
    out = np.empty((STEPS, 2))
    with EcosSimulation(step_size=H, **source) as sim:
        sim.init(parameter_set=parameter_set)
        for k in range(STEPS):
            sim.set_real("plant::tau", float(u[k]))
            sim.step()
            out[k] = sim.get_real("plant::theta_t"), sim.get_real("plant::theta_c")
        sim.terminate()
    return out


def run_ecos_system(ssp: str, parameter_set: str | None, stop: float, variables: list[str]) -> np.ndarray:
    """Rows (t, variables...) after each step of Ecos running the package ``ssp``."""
    from ecospy import EcosSimulation

    steps = round(stop / H)
    out = np.empty((steps, 1 + len(variables)))
    with EcosSimulation(step_size=H, ssp_path=ssp) as sim:
        sim.init(parameter_set=parameter_set)
        for k in range(steps):
            sim.step()
            out[k] = [(k + 1) * H, *(sim.get_real(v) for v in variables)]
        sim.terminate()
    return out


def ssp_plant(ssp: str, tmp: str) -> tuple[str, str, dict[str, float]]:
    """The package's plant FMU (extracted into tmp), its parameter set's name and values, read by FMPy."""
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(ssp)
    plant = next(e for e in ssd.system.elements if e.name == "plant")
    values = {}
    name = None
    for binding in plant.parameterBindings:
        for pset in binding.parameterValues:
            name = pset.name
            values.update({p.name: float(p.value) for p in pset.parameters})
    with zipfile.ZipFile(ssp) as zf:
        fmu = zf.extract(plant.source, tmp)
    return fmu, name, values


def main(argv: list[str] | None = None) -> int:
    """Compare the two importers; return the exit code."""
    import tempfile

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ssp", help="an SSP package from `slfm export-ssp` (its component 'plant')")
    parser.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="FMI version of the build Ecos runs")
    parser.add_argument("--system", help="run this SSP package as it is (with --variables, --stop, --out)")
    parser.add_argument("--parameter-set", help="--system: the parameter set Ecos applies")
    parser.add_argument("--stop", type=float, default=1.0, help="--system: end time (s)")
    parser.add_argument("--variables", default="", help="--system: comma-separated element::variable names")
    parser.add_argument("--out", help="--system: the CSV file written")
    args = parser.parse_args(argv)
    if args.system:
        names = [v for v in args.variables.split(",") if v]
        rows = run_ecos_system(args.system, args.parameter_set, args.stop, names)
        np.savetxt(args.out, rows, delimiter=",", header=",".join(["time", *names]), comments="", fmt="%.17g")
        print(f"ecos ran {args.system}: {len(rows)} steps, {len(names)} variables -> {args.out}")
        return 0
    u = torque_sequence()
    with tempfile.TemporaryDirectory() as tmp:
        if args.ssp:
            fmu, parameter_set, values = ssp_plant(args.ssp, tmp)
            a, b = run_fmpy(fmu, u, values), run_ecos(None, u, args.ssp, parameter_set)
        else:
            fmu = str(ensure_fmu(2))
            a, b = run_fmpy(fmu, u), run_ecos(str(ensure_builtin("SLFMPlant", 2, fmi_version=args.fmi)), u)
        diff = float(np.max(np.abs(a - b)))
        print(f"steps={STEPS} h={H} max|theta_fmpy - theta_ecos|={diff:.3e} rad (tolerance {TOLERANCE:g})")
        print(f"final theta_t: fmpy={a[-1, 0]!r} ecos={b[-1, 0]!r}")
        if args.ssp:
            defaults = run_fmpy(fmu, u)
            print(
                f"parameter set {parameter_set}: max|theta_ssp - theta_fmu_defaults|="
                f"{float(np.max(np.abs(b - defaults))):.3e} rad"
            )
    return 0 if diff <= TOLERANCE else 1


if __name__ == "__main__":
    sys.exit(main())
