"""The plant FMU: standard compliance, exact stepping, Model Exchange, start values, bad input."""

from __future__ import annotations

import ctypes
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.validation import validate_fmu, validate_model_description
from scipy.linalg import expm
from third_party_fmus import ecos_crosscheck

from fmus import fmi_xml
from fmus import model_description as md
from fmus.build import build_fmu, ensure_fmu
from fmus.presets import preset

ROOT = Path(__file__).resolve().parents[1]
DOUBLE_P = ctypes.POINTER(ctypes.c_double)


@pytest.fixture(scope="module")
def fmu2() -> str:
    return str(ensure_fmu(2))


def state_space(params):
    """A, B, C of the paper's section 2 (independent of the C code)."""
    n = params.n_modes
    A = np.zeros((2 + 2 * n, 2 + 2 * n))
    B = np.zeros(2 + 2 * n)
    C = np.zeros((2, 2 + 2 * n))
    A[0, 1] = 1.0
    B[1] = 1.0 / params.J_t
    C[:, 0] = 1.0
    for j, (m, z) in enumerate(zip(params.modes, params.zeta)):
        i = 2 + 2 * j
        A[i, i + 1] = 1.0
        A[i + 1, i] = -(m.omega**2)
        A[i + 1, i + 1] = -2.0 * z * m.omega
        B[i + 1] = m.dphi0
        C[0, i] = m.phil / params.l
        C[1, i] = m.dphi0
    return A, B, C


def zoh(A, B, h):
    """Exact discretization through the augmented matrix exponential."""
    n = A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = A
    M[:n, n] = B
    E = expm(M * h)
    return E[:n, :n], E[:n, n]


class Logged:
    """FMPy callbacks that keep the FMU's log messages."""

    def __init__(self):
        self.messages: list[str] = []

        def logger(env, name, status, category, message):
            self.messages.append(message.decode())

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        from fmpy import fmi2

        self.callbacks.allocateMemory = fmi2.defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = fmi2.defaultCallbacks.freeMemory


def open_slave(path: str, log: Logged | None = None, kind=FMU2Slave):
    desc = read_model_description(path)
    slave = kind(
        guid=desc.guid, unzipDirectory=extract(path), modelIdentifier=md.MODEL_IDENTIFIER, instanceName="plant"
    )
    slave.instantiate(callbacks=log.callbacks if log else None)
    vr = {v.name: v.valueReference for v in desc.modelVariables}
    return slave, vr


def start(slave) -> None:
    """Through initialization with the FMU's defaults, into StepComplete."""
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


@pytest.mark.slow
@pytest.mark.parametrize("modes", [1, 2, 3])
def test_fmpy_validate_passes(tmp_path, modes):
    path = build_fmu(modes, tmp_path / f"p{modes}.fmu")
    assert validate_fmu(str(path)) == []
    desc = read_model_description(str(path))
    assert validate_model_description(desc, validate_variable_names=True, validate_model_structure=True) == []
    names = {v.name for v in desc.modelVariables}
    assert {f"p{modes}", f"dp{modes}", f"omega{modes}", f"phi{modes}_l"} <= names
    assert f"p{modes + 1}" not in names
    assert desc.coSimulation.canHandleVariableCommunicationStepSize
    assert desc.modelExchange is not None
    # fmpy's own command line agrees
    proc = subprocess.run([sys.executable, "-m", "fmpy", "validate", str(path)], capture_output=True, text=True)
    assert proc.returncode == 0 and "No problems found" in proc.stdout


def test_fmu_carries_its_sources_listed_the_fmi2_way(fmu2):
    names = zipfile.ZipFile(fmu2).namelist()
    generic = (*fmi_xml.WRAPPER_SOURCES[2], *fmi_xml.GENERIC_HEADERS)
    for f in (*md.SOURCE_FILES, *md.HEADER_FILES, *generic, "model_config.h", "fmi2Functions.h"):
        assert f"sources/{f}" in names
    assert not any(n.endswith(".o") for n in names)
    # FMI 2.0 lists the C files in the model description; buildDescription.xml is FMI 3.0's
    assert "sources/buildDescription.xml" not in names
    listed = read_model_description(fmu2).buildConfigurations[0].sourceFileSets[0].sourceFiles
    assert listed == [*md.SOURCE_FILES, *fmi_xml.WRAPPER_SOURCES[2]]


def test_value_references_in_xml_match_the_c_header(fmu2):
    header = (md.SOURCE_DIR / "slfm_vr.h").read_text()
    consts = {m[1]: int(m[2]) for m in re.finditer(r"#define (VR_\w+) (\d+)", header)}
    vr = {v.name: v.valueReference for v in read_model_description(fmu2).modelVariables}
    assert vr["tau"] == consts["VR_TAU"] and vr["theta_t"] == consts["VR_THETA_T"]
    assert vr["J_t"] == consts["VR_J_T"] and vr["dtheta"] == consts["VR_DTHETA"]
    base, stride = consts["VR_MODE_BASE"], consts["VR_MODE_STRIDE"]
    assert vr["p2"] == base + stride + consts["VR_MODE_P"]
    assert vr["phi2_l"] == base + stride + consts["VR_MODE_PHIL"]
    # and the binary answers each XML reference with the XML's start value
    slave, _ = open_slave(fmu2)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for v in read_model_description(fmu2).modelVariables:
        if v.start is not None and v.causality != "input":
            assert slave.getReal([v.valueReference])[0] == pytest.approx(float(v.start), rel=1e-15), v.name
    slave.freeInstance()


@pytest.mark.slow
@pytest.mark.parametrize("zeta", [0.01, 1.0, 2.5])
def test_cosimulation_equals_matrix_exponential(fmu2, zeta):
    """Random torques and random step sizes over 10 s: exact to 1e-10 rad, also critically and over-damped."""
    params = preset("paper", 2, zeta)
    A, B, C = state_space(params)
    rng = np.random.default_rng(int(zeta * 100))
    slave, vr = open_slave(fmu2)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal([vr["zeta1"], vr["zeta2"]], [zeta, zeta])
    slave.exitInitializationMode()
    x = np.zeros(6)
    t, worst, steps = 0.0, 0.0, 0
    while t < 10.0:
        h = float(rng.choice([1e-4, 1e-3, 3.7e-3, 0.02, 0.1]) * rng.uniform(0.5, 1.5))
        u = float(rng.uniform(-0.3, 0.3))
        slave.setReal([vr["tau"]], [u])
        slave.doStep(t, h)
        Ad, Bd = zoh(A, B, h)
        x = Ad @ x + Bd * u
        t += h
        steps += 1
        y = slave.getReal([vr["theta_t"], vr["theta_c"], vr["theta"], vr["dtheta"], vr["p1"], vr["dp2"]])
        expected = [*(C @ x), x[0], x[1], x[2], x[5]]
        worst = max(worst, float(np.max(np.abs(np.array(y) - expected))))
    slave.freeInstance()
    assert steps > 100
    assert worst <= 1e-10, f"max abs error {worst:.3e} over {steps} steps"


def test_model_exchange_derivatives_are_Ax_plus_Bu(fmu2):
    params = preset("paper", 2)
    A, B, _ = state_space(params)
    model, vr = open_slave(fmu2, kind=FMU2Model)
    model.setupExperiment(startTime=0.0)
    model.enterInitializationMode()
    model.exitInitializationMode()
    model.newDiscreteStates()
    model.enterContinuousTimeMode()
    rng = np.random.default_rng(3)
    for _ in range(20):
        x = rng.normal(size=6)
        u = float(rng.normal())
        model.setContinuousStates(x.ctypes.data_as(DOUBLE_P), 6)
        model.setReal([vr["tau"]], [u])
        dx = np.zeros(6)
        model.getDerivatives(dx.ctypes.data_as(DOUBLE_P), 6)
        np.testing.assert_allclose(dx, A @ x + B * u, rtol=1e-14, atol=1e-12)
    model.terminate()
    model.freeInstance()


def test_cosimulation_and_model_exchange_agree(fmu2):
    signal = np.array(
        [(0.0, 0.1, 0.0), (0.7, 0.1, 0.0), (0.7, -0.1, 0.0), (1.4, -0.1, 0.0), (1.4, 0.0, 0.0), (3.0, 0.0, 0.0)],
        dtype=[("time", float), ("tau", float), ("tau_d", float)],
    )
    kw = dict(stop_time=3.0, output_interval=1e-3, input=signal, output=["theta_t", "theta_c"])
    cs = simulate_fmu(fmu2, fmi_type="CoSimulation", **kw)
    me = simulate_fmu(fmu2, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, **kw)
    # ME adds a row before and after each input event; keep the value after it.
    times, last = np.unique(me["time"][::-1], return_index=True)
    keep = len(me) - 1 - last
    assert len(cs) == 3001 and np.allclose(times, cs["time"])
    diff = max(np.max(np.abs(cs[n] - me[n][keep])) for n in ("theta_t", "theta_c"))
    assert diff <= 1e-6, diff
    assert np.max(np.abs(cs["theta_t"])) > 0.01  # the torque did move the link


def test_start_values_and_parameters_change_the_first_sample(fmu2):
    base = simulate_fmu(fmu2, stop_time=0.01, output_interval=1e-3, output=["theta_t", "theta_c", "theta"])
    moved = simulate_fmu(
        fmu2,
        stop_time=0.01,
        output_interval=1e-3,
        output=["theta_t", "theta_c", "theta"],
        start_values={"theta": 0.3, "p1": 0.01},
    )
    assert base["theta"][0] == 0.0
    assert moved["theta"][0] == 0.3
    assert moved["theta_t"][0] == pytest.approx(0.3 + 0.3214 * 0.01, abs=1e-15)
    assert moved["theta_c"][0] == pytest.approx(0.3 + 32.8184 * 0.01, abs=1e-15)
    # a parameter: the same torque accelerates a lighter link faster
    sig = np.array([(0.0, 0.1), (1.0, 0.1)], dtype=[("time", float), ("tau", float)])
    light = simulate_fmu(
        fmu2,
        stop_time=0.01,
        output_interval=1e-3,
        output=["theta"],
        input=sig,
        start_values={"J_t": 0.05, "dphi1_0": 0.0, "dphi2_0": 0.0},
    )
    assert light["theta"][-1] == pytest.approx(0.5 * 0.1 / 0.05 * 0.01**2, rel=1e-12)


def test_torque_limit_and_disturbance(fmu2):
    slave, vr = open_slave(fmu2)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal([vr["tau_max"]], [0.05])
    slave.exitInitializationMode()
    slave.setReal([vr["tau"], vr["tau_d"]], [1.0, 0.01])
    assert slave.getReal([vr["tau_applied"]])[0] == pytest.approx(0.06)
    assert slave.getReal([vr["tau_cmd"]])[0] == 0.05  # limited, without the disturbance
    slave.setReal([vr["tau"]], [-1.0])
    assert slave.getReal([vr["tau_applied"]])[0] == pytest.approx(-0.04)
    assert slave.getReal([vr["tau_cmd"]])[0] == -0.05
    slave.setReal([vr["tau"]], [0.02])
    assert slave.getReal([vr["tau_cmd"]])[0] == 0.02
    slave.freeInstance()


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("J_t", 0.0, r"parameter J_t = 0 is invalid: expected a finite value > 0"),
        ("J_t", float("nan"), r"parameter J_t = nan is invalid"),
        ("omega2", -3.0, r"parameter omega2 = -3 is invalid: expected a finite value > 0"),
        ("zeta1", -0.1, r"parameter zeta1 = -0.1 is invalid: expected a finite value >= 0"),
        ("l", float("inf"), r"parameter l = inf is invalid"),
        ("phi1_l", float("inf"), r"parameter phi1_l = inf is invalid: expected a finite value"),
    ],
)
def test_bad_parameter_is_refused_at_initialization(fmu2, name, value, message):
    log = Logged()
    slave, vr = open_slave(fmu2, log)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal([vr[name]], [value])
    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        slave.exitInitializationMode()
    assert any(re.search(message, m) for m in log.messages), log.messages
    slave.freeInstance()


def test_bad_input_during_the_run_is_refused_and_named(fmu2):
    log = Logged()
    slave, vr = open_slave(fmu2, log)
    start(slave)
    with pytest.raises(Exception, match="fmi2SetReal"):
        slave.setReal([vr["tau"]], [float("nan")])
    assert any("input tau = nan is invalid" in m for m in log.messages), log.messages
    slave.freeInstance()


def test_wrong_call_order_names_the_expected_state(fmu2):
    log = Logged()
    slave, vr = open_slave(fmu2, log)
    with pytest.raises(Exception, match="fmi2DoStep"):
        slave.doStep(0.0, 1e-3)
    assert "fmi2DoStep: expected state StepComplete but was Instantiated" in log.messages
    start(slave)
    with pytest.raises(Exception, match="fmi2SetReal"):
        slave.setReal([vr["theta"]], [1.0])  # a start value, after initialization
    assert any("cannot be set in state StepComplete" in m for m in log.messages)
    slave.freeInstance()


def test_step_at_a_wrong_time_or_size_is_refused(fmu2):
    log = Logged()
    slave, _ = open_slave(fmu2, log)
    start(slave)
    with pytest.raises(Exception, match="fmi2DoStep"):
        slave.doStep(0.5, 1e-3)
    assert any("currentCommunicationPoint = 0.5 but the FMU is at t = 0" in m for m in log.messages)
    slave.freeInstance()
    log2 = Logged()
    slave, _ = open_slave(fmu2, log2)
    start(slave)
    with pytest.raises(Exception, match="fmi2DoStep"):
        slave.doStep(0.0, -1e-3)
    assert any("communicationStepSize = -0.001 is invalid" in m for m in log2.messages)
    slave.freeInstance()


def test_fmu_state_can_be_saved_and_restored(fmu2):
    slave, vr = open_slave(fmu2)
    start(slave)
    slave.setReal([vr["tau"]], [0.1])
    slave.doStep(0.0, 0.1)
    state = slave.getFMUState()
    slave.doStep(0.1, 0.1)
    first = slave.getReal([vr["theta_t"]])[0]
    slave.setFMUState(state)
    slave.doStep(0.1, 0.1)
    assert slave.getReal([vr["theta_t"]])[0] == first
    blob = slave.serializeFMUState(state)
    assert len(blob) > 0
    slave.freeFMUState(state)
    slave.freeInstance()


@pytest.mark.slow
@pytest.mark.parametrize("version", [2, 3])
def test_embedded_sources_rebuild_with_fmpy_and_cmake(tmp_path, version):
    """Another tool rebuilds the binary from the FMU's own sources and buildDescription.xml."""
    from fmpy.build import build_platform_binary

    from fmus.build import ensure_builtin

    fmu = str(ensure_builtin("SLFMPlant", 2, fmi_version=version))
    unzipped = tmp_path / "unzipped"
    with zipfile.ZipFile(fmu) as zf:
        zf.extractall(unzipped)
    library = next((unzipped / "binaries").rglob("SLFMPlant.*"))
    library.unlink()
    (tmp_path / "build").mkdir()
    build_platform_binary(unzipped, build_dir=tmp_path / "build")
    assert library.exists()
    # FMPy's build links no library: the sources need none (no libm), so the binary loads in a
    # process that has not loaded libm itself (this interpreter is linked statically)
    needed = subprocess.run(["nm", "-D", "--undefined-only", str(library)], capture_output=True, text=True).stdout
    assert not re.search(r"\b(sin|cos|exp|sinh|cosh|sqrt|floor|ldexp|log2?|ceil)\b", needed), needed
    load = [sys.executable, "-c", f"import ctypes; ctypes.CDLL({str(library)!r}); print('loaded')"]
    assert subprocess.run(load, capture_output=True, text=True).stdout == "loaded\n"
    rebuilt = tmp_path / "rebuilt.fmu"
    with zipfile.ZipFile(rebuilt, "w") as zf:
        for p in unzipped.rglob("*"):
            if p.is_file():
                zf.write(p, p.relative_to(unzipped).as_posix())
    a = simulate_fmu(fmu, stop_time=0.5, output=["theta_t"], start_values={"tau": 0.1})
    b = simulate_fmu(str(rebuilt), stop_time=0.5, output=["theta_t"], start_values={"tau": 0.1})
    np.testing.assert_array_equal(a["theta_t"], b["theta_t"])


@pytest.mark.slow
@pytest.mark.parametrize("version", [2, 3])
def test_second_importer_ecos_matches_fmpy(version):
    """scripts/ecos_crosscheck.py: Ecos (ecospy from PyPI) running the FMI 2.0 or the FMI 3.0 build
    and FMPy running the FMI 2.0 build agree (measured: bit for bit, both versions)."""
    proc = ecos_crosscheck("--fmi", str(version))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    diff = float(re.search(r"max\|theta_fmpy - theta_ecos\|=(\S+) rad", proc.stdout).group(1))
    assert diff <= 1e-9


def test_the_orchestrators_fmu_slave_reports_errors_of_its_hot_path_calls(fmu2):
    """The FMU slave calls fmi2SetReal/GetReal/DoStep through its own untyped ctypes pointers:
    their status still turns into a SimulationError naming the call, the variable and the FMU's log."""
    from orchestrator.errors import SimulationError
    from orchestrator.slaves.fmu.fmi2 import FMUSlave

    slave = FMUSlave("plant", fmu2)
    slave.bind(["tau"], ["theta_t", "tau_applied"])
    slave.setup(0.0, {})
    slave.enter_initialization()
    slave.exit_initialization()
    slave.set_inputs([0.25])
    assert slave.get_outputs() == [0.0, 0.25]
    slave.do_step(0.0, 1e-3)
    with pytest.raises(
        SimulationError, match=r"slave plant\.tau failed at t = 0\.001 s: fmi2SetReal of the inputs"
    ) as exc:
        slave.set_inputs([float("nan")])
    assert any("input tau = nan is invalid" in line for line in exc.value.log)
    slave.setup(0.0, {})  # reset: a failed FMU is usable again
    slave.enter_initialization()
    slave.exit_initialization()
    with pytest.raises(SimulationError, match=r"fmi2DoStep\(t = 0\.5, h = 0\.001\) returned Error") as exc:
        slave.do_step(0.5, 1e-3)
    assert any("currentCommunicationPoint = 0.5 but the FMU is at t = 0" in line for line in exc.value.log)
    slave.close()
