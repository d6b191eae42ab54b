"""Other tools run the compiled slaves: FMPy's own loop, Ecos, and a plain C host on a target.

The package is ``slfm export-ssp --components-only`` of scenarios/paper_regulation_compiled.yaml
with the set-point as the controller's start value (the tools have no signal sources).
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from compiled_scenarios import SCENARIOS, run
from third_party_fmus import ecos_crosscheck

from fmus.build import ensure_builtin
from fmus.compiled import fmu_values, twin_class
from orchestrator import native
from orchestrator.results.recorder import read_csv

ROOT = Path(__file__).resolve().parent.parent
THETA_D = "0.7853981633974483"
SET_POINT = ("--set", f"slaves.controller.initial.theta_d={THETA_D}")


def _package(tmp_path: Path) -> Path:
    from orchestrator.cli import main

    out = tmp_path / "paper.ssp"
    scenario = str(SCENARIOS / "paper_regulation_compiled.yaml")
    assert main(["export-ssp", scenario, "--components-only", *SET_POINT, "--out", str(out)]) == 0
    return out


def _column(path: Path, name: str) -> np.ndarray:
    names, table = read_csv(path)
    return table[:, names.index(name)]


@pytest.mark.slow
def test_fmpy_loop_runs_the_exported_package_like_slfm(tmp_path):
    """scripts/fmpy_loop.py (FMPy alone, Gauss-Seidel in slfm's order) over the 10 s paper run."""
    package = _package(tmp_path)
    ours = tmp_path / "ours"
    run(SCENARIOS / "paper_regulation_compiled.yaml", ours)
    out = tmp_path / "fmpy.csv"
    proc = subprocess.run(
        [
            *(sys.executable, str(ROOT / "scripts" / "fmpy_loop.py"), str(package)),
            *("--order", "controller,plant,observer", "--stop", "10"),
            *("--variables", "plant.theta_t,controller.tau,observer.dp1_hat", "--out", str(out)),
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    for mine, theirs in (("plant.theta_t",) * 2, ("controller.tau",) * 2, ("observer.dp1_hat",) * 2):
        a, b = _column(ours / "results.csv", mine), _column(out, theirs)
        assert a.shape == b.shape == (10001,)
        assert np.max(np.abs(a - b)) <= 1e-9
    assert np.max(np.abs(_column(ours / "results.csv", "plant.theta_t") - _column(out, "plant.theta_t"))) == 0.0


@pytest.mark.slow
def test_ecos_runs_the_exported_package_like_a_jacobi_run_of_slfm(tmp_path):
    """Ecos steps all components from the outputs of the step before (Jacobi) after an initialization
    that carries the controller's torque at t0 to the plant: slfm's Jacobi run with that torque as
    the plant's start value gives Ecos's tip over the 10 s paper run."""
    if importlib.util.find_spec("ecospy") is None:  # imported by the script, with its libraries' path
        pytest.skip("Ecos (ecospy) is not installed")
    package = _package(tmp_path)
    gauss = tmp_path / "gauss"
    run(SCENARIOS / "paper_regulation_compiled.yaml", gauss)
    tau0 = float(_column(gauss / "results.csv", "controller.tau")[0])
    ours = tmp_path / "jacobi"
    run(
        SCENARIOS / "paper_regulation_compiled.yaml",
        ours,
        *("--set", "algorithm=jacobi", *SET_POINT, "--set", f"slaves.plant.initial.tau={tau0!r}"),
    )
    out = tmp_path / "ecos.csv"
    proc = ecos_crosscheck(
        *("--system", str(package), "--parameter-set", "paper_regulation_compiled.main", "--stop", "10"),
        *("--variables", "plant::theta_t", "--out", str(out)),
    )
    assert proc.returncode == 0, proc.stderr
    ecos = _column(out, "plant::theta_t")  # after each step: t_1 .. t_N
    mine = _column(ours / "results.csv", "plant.theta_t")[1:]
    assert ecos.shape == mine.shape == (10000,)
    assert np.max(np.abs(ecos - mine)) <= 1e-9


def test_plain_c_host_runs_the_controller_sources_like_the_python_slave(tmp_path):
    """fmus/host/law_host.c compiled with the sources inside the NestedTerminalSMC FMU (no FMI),
    fed the estimates of a Python run, prints the Python controller's torque bit for bit."""
    py = tmp_path / "py"
    run(SCENARIOS / "paper_regulation.yaml", py, "--set", "time.stop=0.5")
    names, table = read_csv(py / "results.csv")
    col = {n: table[:, i] for i, n in enumerate(names)}
    with zipfile.ZipFile(ensure_builtin("NestedTerminalSMC")) as zf:
        zf.extractall(tmp_path / "fmu")
    src = tmp_path / "fmu" / "sources"
    host = tmp_path / "law_host"
    sources = [ROOT / "fmus" / "host" / "law_host.c", *(src / f for f in ("nntsm.c", "sliding.c", "table_model.c"))]
    native.compile_c(sources, host, include=[src], shared=False)
    from fmus.plugin import resolve_model

    tree = yaml.safe_load((SCENARIOS / "paper_regulation.yaml").read_text())
    given = tree["slaves"]["controller"]["parameters"]
    params = twin_class("NestedTerminalSMC").with_defaults({**given, "model": resolve_model(tree["model"])})
    lines = [f"set {k} {v!r}" for k, v in fmu_values("NestedTerminalSMC", params, 1e-3).items()]
    inputs = ("observer.theta_hat", "observer.dtheta_hat", "observer.p1_hat", "observer.dp1_hat", "theta_d.y")
    lines += ["step 0.001 " + " ".join(repr(float(col[n][k])) for n in inputs) for k in range(len(table))]
    proc = subprocess.run([str(host)], input="\n".join(lines) + "\n", capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    printed = np.array([[float(x) for x in line.split()] for line in proc.stdout.splitlines()])
    assert printed.shape == (len(table), 6)
    for i, out in enumerate(("tau", "s0", "s1", "s2", "s3", "Phi")):
        assert np.array_equal(printed[:, i], col[f"controller.{out}"]), out


def test_plain_c_host_names_a_parameter_the_law_does_not_have(tmp_path):
    with zipfile.ZipFile(ensure_builtin("JointPD")) as zf:
        zf.extractall(tmp_path / "fmu")
    src = tmp_path / "fmu" / "sources"
    host = tmp_path / "law_host"
    native.compile_c(
        [ROOT / "fmus" / "host" / "law_host.c", src / "joint_pd.c", src / "sliding.c", src / "table_model.c"],
        host,
        include=[src],
        shared=False,
    )
    proc = subprocess.run(
        [str(host)], input="set kp 2.0\nstep 0.001 0.1 0.5\nset kq 1\n", capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert [float(x) for x in proc.stdout.split()] == [2.0 * (0.5 - 0.1), 0.0]
    assert proc.stderr.strip() == "law_host: line 3: no parameter or input kq"


def test_the_exported_package_carries_every_derived_parameter(tmp_path):
    """What Python derives for a compiled slave (the observer's discretized matrices, the design
    quantities) reaches the package's parameter sets, value for value, as the run sets them."""
    from orchestrator.scenario.files import load_scenario
    from orchestrator.scenario.ssp import read_parameter_set

    package = _package(tmp_path)
    [scn] = load_scenario(SCENARIOS / "paper_regulation_compiled.yaml", [f"{SET_POINT[1]}"])
    with zipfile.ZipFile(package) as zf:
        zf.extractall(tmp_path / "pkg")
    for name in ("observer", "controller"):
        written = {p.name: float(p.value) for p in read_parameter_set(tmp_path / "pkg" / "resources" / f"{name}.ssv")}
        given = {k: v for k, v in scn.slaves[name].values.items() if isinstance(v, float)}
        assert len(given) > 10 and {k: written[k] for k in given} == given
