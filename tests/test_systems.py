"""Systems as other tools bring them: a .ssd beside its FMUs in sibling folders, FMUs that declare no
dependencies in a loop, OSP system structures and step annotations, dotted variable names, inputs
set without a connection, a Discard whose status query fails. Every run is compared with an
independent FMPy master loop to the last bit."""

from __future__ import annotations

import json
import re
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from native_fmus import build
from third_party_fmus import build_python_fmu

from orchestrator.cli import main
from orchestrator.errors import ScenarioError, SimulationError
from orchestrator.results.recorder import read_csv
from orchestrator.scenario.files import key_parts, load_scenario
from orchestrator.scenario.schema import Ctx


def read_sweep_rows(path: Path) -> list[dict[str, str]]:
    import csv

    with path.open(encoding="utf-8") as f:
        return list(csv.DictReader(f))


NS = (
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
    'xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations"'
)
H, N = 0.01, 20


@pytest.fixture(scope="module")
def lag(tmp_path_factory) -> Path:
    return build("Lag2", tmp_path_factory.mktemp("lag2"))


@pytest.fixture(scope="module")
def typed(tmp_path_factory) -> dict[int, Path]:
    folder = tmp_path_factory.mktemp("typed")
    return {2: build("Typed2", folder), 3: build("Typed3", folder)}


# ---------------------------------------------------------------------------------------- FMPy's loop
class _Instance:
    """One FMU instance through FMPy alone: value references by name, Float64 values only."""

    def __init__(self, path: Path, name: str, values: dict[str, float]) -> None:
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        cls = FMU3Slave if self.md.fmiVersion == "3.0" else FMU2Slave
        self.three = cls is FMU3Slave
        self.fmu = cls(
            guid=self.md.guid,
            unzipDirectory=extract(str(path)),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        if self.three:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.setupExperiment(startTime=0.0)
        for key, value in values.items():
            self.set(key, value)
        if not self.three:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def get(self, name: str) -> float:
        vr = [self.vr[name]]
        return (self.fmu.getFloat64(vr) if self.three else self.fmu.getReal(vr))[0]

    def set(self, name: str, value: float) -> None:
        vr = [self.vr[name]]
        (self.fmu.setFloat64 if self.three else self.fmu.setReal)(vr, [value])

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(t, h)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def fmpy_jacobi(
    fmus: dict[str, tuple[Path, dict[str, float]]],
    connections: list[tuple[str, str]],
    record: list[str],
    steps: int,
    h: float = H,
    multiples: dict[str, int] | None = None,
) -> np.ndarray:
    """Rows (time, *record) of a Jacobi master written against FMPy alone: at each point every
    active FMU's outputs are read (an FMU stepping every m points holds them in between), then every
    input set from those values, then every active FMU steps."""
    multiples = multiples or {}
    inst = {name: _Instance(path, name, values) for name, (path, values) in fmus.items()}
    names = list(dict.fromkeys([*(src for src, _ in connections), *record]))
    held: dict[str, float] = {}
    rows = []
    try:
        for k in range(steps + 1):
            t = k * h
            active = [n for n in inst if k % multiples.get(n, 1) == 0]
            for name in names:  # outputs, and inputs as they were set before this point
                slave, var = name.split(".", 1)
                if slave in active:
                    held[name] = inst[slave].get(var)
            for src, dst in connections:
                slave, var = dst.split(".", 1)
                if slave in active:
                    inst[slave].set(var, held[src])
                    held[dst] = held[src]
            rows.append([t, *(held[r] for r in record)])
            if k < steps:
                for n in active:
                    inst[n].step(t, multiples.get(n, 1) * h)
    finally:
        for i in inst.values():
            i.close()
    return np.array(rows)


def _results(out: Path, names: list[str]) -> np.ndarray:
    header, data = read_csv(out / "results.csv")
    return data[:, [0, *(header.index(n) for n in names)]]


# ---------------------------------------------------------------------------------------- a loose .ssd
def _component(name: str, source: str, params: dict[str, float], connectors: str) -> str:
    rows = "".join(f'<ssv:Parameter name="{k}"><ssv:Real value="{v!r}"/></ssv:Parameter>' for k, v in params.items())
    binding = (
        f'<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" '
        f'name="{name}"><ssv:Parameters>{rows}</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>'
        "</ssd:ParameterBinding></ssd:ParameterBindings>"
        if params
        else ""
    )
    return (
        f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="{source}">\n'
        f"        <ssd:Connectors>{connectors}</ssd:Connectors>{binding}\n      </ssd:Component>"
    )


LAG_CONNECTORS = "".join(
    f'<ssd:Connector name="{n}" kind="{k}"><ssc:Real/></ssd:Connector>'
    for n, k in (("u", "input"), ("aux.u", "input"), ("y", "output"), ("aux.y", "output"))
)


def loop_ssd(source: str, experiment: str) -> str:
    """Two Lag2 FMUs in a loop (neither declares dependencies), dotted names bound, an input bound."""
    a = _component("crane", source, {"x0": 1.0, "Spring_Joint.k": 2.0, "aux.u": 3.0}, LAG_CONNECTORS)
    b = _component("controller", source, {"Spring_Joint.k": 0.5}, LAG_CONNECTORS)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="loop">
  <ssd:System name="root">
    <ssd:Elements>
{a}
{b}
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="crane" startConnector="y" endElement="controller" endConnector="u"/>
      <ssd:Connection startElement="controller" startConnector="y" endElement="crane" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{N * H!r}">{experiment}</ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


OSP_STEP = (
    '<ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm>'
    f'<osp:FixedStepAlgorithm baseStepSize="{H!r}"/></osp:Algorithm></ssc:Annotation></ssd:Annotations>'
)
LOOP = [("crane.y", "controller.u"), ("controller.y", "crane.u")]
RECORDED = ["crane.y", "crane.aux.u", "crane.aux.y", "controller.y"]
RECORD = f"record.signals=[{', '.join(RECORDED)}]"  # an SSP or OSP file alone records its outputs


def _loop_reference(lag: Path) -> np.ndarray:
    fmus = {
        "crane": (lag, {"x0": 1.0, "Spring_Joint.k": 2.0, "aux.u": 3.0}),
        "controller": (lag, {"Spring_Joint.k": 0.5}),
    }
    return fmpy_jacobi(fmus, LOOP, RECORDED, N)


def test_a_loose_ssd_beside_its_fmus_runs_as_fmpy_runs_it(tmp_path, lag, capsys):
    """SSP 1.0 resolves a relative source against the .ssd's own folder (here a sibling's); the OSP
    step annotation gives the step; the loop of undeclared dependencies runs as Jacobi, said in run.log."""
    (tmp_path / "fmi2").mkdir()
    shutil.copy(lag, tmp_path / "fmi2" / "Lag2.fmu")
    ssd = tmp_path / "ssp" / "crane" / "SystemStructure.ssd"
    ssd.parent.mkdir(parents=True)
    ssd.write_text(loop_ssd("../../fmi2/Lag2.fmu", OSP_STEP))
    out = tmp_path / "out"
    assert main(["run", str(ssd), "--out", str(out), "--no-plots", "--quiet", "--set", RECORD]) == 0
    np.testing.assert_array_equal(_results(out, RECORDED), _loop_reference(lag))
    log = (out / "run.log").read_text()
    assert re.search(
        r"run as Jacobi .* declare no dependencies .*: crane\.y -> controller\.u, controller\.y -> crane\.u", log
    )
    assert main(["info", str(ssd)]) == 0
    assert "crane.y -> controller.u   [one step late (Jacobi: a loop of outputs that declare no dependencies)]" in (
        capsys.readouterr().out
    )


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("/tmp/Lag2.fmu", r"expected a relative path relative to the \.ssd's folder"),
        ("https://example.com/Lag2.fmu", r"only paths relative to the \.ssd's folder are supported"),
        ("../none/Lag2.fmu", r"'\.\./none/Lag2\.fmu': no such file at /"),
        ("a" * 5000, r"component source 'a{20,}… \(5000 characters\): longer than 4096"),
    ],
)
def test_a_loose_ssd_still_refuses_absolute_paths_urls_and_missing_files(tmp_path, source, message):
    ssd = tmp_path / "loop.ssd"
    ssd.write_text(loop_ssd(source, OSP_STEP))
    with pytest.raises(ScenarioError, match=message) as caught:
        load_scenario(ssd)
    assert len(str(caught.value)) < 1000


def test_an_ssd_without_a_step_gets_one_message_naming_every_annotation_read(tmp_path, lag):
    ssd = tmp_path / "loop.ssd"
    shutil.copy(lag, tmp_path / "Lag2.fmu")
    ssd.write_text(loop_ssd("Lag2.fmu", ""))
    with pytest.raises(ScenarioError) as caught:
        load_scenario(ssd)
    assert len(caught.value.problems) == 1
    assert re.search(r"time\.step: is required: .* slfm, OMSimulator or OSP\); add time\.step", str(caught.value))
    (scn,) = load_scenario(ssd, [f"time.step={H}"])
    assert scn.h == H


# ---------------------------------------------------------------------------------------- undeclared loops
def _loop_yaml(tmp_path: Path, lag: Path, extra: str = "") -> Path:
    shutil.copy(lag, tmp_path / "Lag2.fmu")
    scenario = tmp_path / "loop.yaml"
    scenario.write_text(
        f"""
time: {{stop: {N * H!r}, step: {H!r}}}
slaves:
  crane: {{type: fmu, fmu: Lag2.fmu, parameters: {{x0: 1.0, Spring_Joint.k: 2.0}}, initial: {{aux.u: 3.0}}}}
  controller: {{type: fmu, fmu: Lag2.fmu, parameters: {{Spring_Joint.k: 0.5}}}}
connections: [crane.y -> controller.u, controller.y -> crane.u]
record:
  signals: [{", ".join(RECORDED)}]
{extra}"""
    )
    return scenario


@pytest.mark.parametrize("sandbox", [False, pytest.param(True, marks=pytest.mark.slow)])
def test_a_loop_of_undeclared_dependencies_runs_as_jacobi_and_as_fmpy(tmp_path, lag, sandbox):
    scenario = _loop_yaml(tmp_path, lag)
    if sandbox:
        scenario.write_text(scenario.read_text().replace("fmu: Lag2.fmu,", "fmu: Lag2.fmu, sandbox: true,"))
    reference = _loop_reference(lag)
    for algorithm in ("gauss-seidel", "jacobi"):
        out = tmp_path / algorithm
        assert (
            main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet", "--set", f"algorithm={algorithm}"])
            == 0
        )
        np.testing.assert_array_equal(_results(out, RECORDED), reference)


def test_a_consumer_outside_the_loop_keeps_the_same_step(tmp_path, lag, typed):
    """Only the loop's connections run as Jacobi: Typed2 (declared feedthrough) reads crane.aux.y at the
    same point, after crane's inputs are set."""
    shutil.copy(typed[2], tmp_path / "Typed2.fmu")
    scenario = _loop_yaml(tmp_path, lag)
    text = scenario.read_text().replace(
        "connections: [", "  probe: {type: fmu, fmu: Typed2.fmu}\nconnections: [crane.aux.y -> probe.r_in, "
    )
    scenario.write_text(text.replace("controller.y]", "controller.y, probe.r_in, probe.r_out]"))
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]) == 0
    header, data = read_csv(out / "results.csv")
    col = {n: data[:, header.index(n)] for n in ("crane.aux.y", "probe.r_in", "probe.r_out")}
    np.testing.assert_array_equal(col["probe.r_in"], col["crane.aux.y"])
    np.testing.assert_array_equal(col["probe.r_out"], 2.0 * col["crane.aux.y"] + 0.5)
    np.testing.assert_array_equal(_results(out, RECORDED), _loop_reference(lag))


def test_a_loop_of_declared_feedthrough_is_refused_with_the_settings_that_run_it(tmp_path, typed):
    shutil.copy(typed[2], tmp_path / "Typed2.fmu")
    scenario = tmp_path / "declared.yaml"
    scenario.write_text(
        "time: {stop: 0.1, step: 0.01}\nslaves:\n  a: {type: fmu, fmu: Typed2.fmu}\n  b: {type: fmu, fmu: Typed2.fmu}\n"
        "connections: [a.r_out -> b.r_in, b.r_out -> a.r_in]\n"
    )
    with pytest.raises(
        ScenarioError,
        match=r"algebraic loop: a\.r_out -> b\.r_in, b\.r_out -> a\.r_in; .*delayed.* --set algorithm=jacobi",
    ):
        load_scenario(scenario)
    (scn,) = load_scenario(scenario, ["algorithm=jacobi"])
    assert scn.algorithm == "jacobi"
    # SSP carries no algorithm: the export does not need an order, and writes the algorithm it was given
    ssp = tmp_path / "declared.ssp"
    assert main(["export-ssp", str(scenario), "--out", str(ssp)]) == 0
    with pytest.raises(ScenarioError, match=r"algebraic loop"):
        load_scenario(ssp, ["time.stop=0.1"])
    assert main(["export-ssp", str(scenario), "--out", str(ssp), "--set", "algorithm=jacobi"]) == 0
    with zipfile.ZipFile(ssp) as zf:
        assert 'algorithm="jacobi"' in zf.read("SystemStructure.ssd").decode()
    (imported,) = load_scenario(ssp)
    assert imported.algorithm == "jacobi"


# ---------------------------------------------------------------------------------------- OSP
def osp_structure(source: str) -> str:
    return f"""<?xml version="1.0" encoding="utf-8" ?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>{H!r}</BaseStepSize>
    <Simulators>
        <Simulator name="crane" source="{source}">
            <InitialValues>
                <InitialValue variable="x0"><Real value="1.0"/></InitialValue>
                <InitialValue variable="Spring_Joint.k"><Real value="2.0"/></InitialValue>
                <InitialValue variable="aux.u"><Real value="3.0"/></InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="controller" source="{source}" stepSize="{2 * H!r}">
            <InitialValues><InitialValue variable="Spring_Joint.k"><Real value="0.5"/></InitialValue></InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="controller" name="u"/><Variable simulator="crane" name="y"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="controller" name="y"/><Variable simulator="crane" name="u"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
"""


def test_an_osp_system_structure_runs_as_fmpy_runs_it(tmp_path, lag):
    (tmp_path / "fmus").mkdir()
    shutil.copy(lag, tmp_path / "fmus" / "Lag2.fmu")
    structure = tmp_path / "crane" / "OspSystemStructure.xml"
    structure.parent.mkdir()
    structure.write_text(osp_structure("../fmus/Lag2.fmu"))
    with pytest.raises(ScenarioError, match=r"time\.stop: is required: an OSP system structure has no stop time"):
        load_scenario(structure)
    out = tmp_path / "out"
    stop = f"time.stop={N * H!r}"
    assert (
        main(["run", str(structure), "--out", str(out), "--no-plots", "--quiet", "--set", stop, "--set", RECORD]) == 0
    )
    fmus = {
        "crane": (lag, {"x0": 1.0, "Spring_Joint.k": 2.0, "aux.u": 3.0}),
        "controller": (lag, {"Spring_Joint.k": 0.5}),
    }
    reference = fmpy_jacobi(fmus, LOOP, RECORDED, N, multiples={"controller": 2})
    np.testing.assert_array_equal(_results(out, RECORDED), reference)
    # the same from a scenario: system: {osp: FILE}
    scenario = tmp_path / "from_osp.yaml"
    scenario.write_text(f"system: {{osp: crane/OspSystemStructure.xml}}\ntime: {{stop: {N * H!r}}}\n")
    (scn,) = load_scenario(scenario)
    assert scn.slaves["controller"].step_multiple == 2 and scn.h == H
    assert scn.slaves["crane"].values["Spring_Joint.k"] == 2.0


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            'name="u"/><Variable simulator="crane" name="y"',
            'name="u"/><Variable simulator="crane" name="aux.u"',
            r"expected an output and an input",
        ),
        ('simulator="crane" name="y"', 'simulator="crane" name="nope"', r"crane has no variable 'nope'"),
        ('stepSize="0.02"', 'stepSize="0.015"', r"stepSize 0\.015 is not a whole multiple of BaseStepSize 0\.01"),
        ("<VariableConnection>", "<SignalConnection>", r"SignalConnection is not supported"),
    ],
)
def test_a_broken_osp_structure_is_a_named_error_with_its_line(tmp_path, lag, old, new, message):
    shutil.copy(lag, tmp_path / "Lag2.fmu")
    structure = tmp_path / "OspSystemStructure.xml"
    text = osp_structure("Lag2.fmu").replace(old, new, 1)
    if new == "<SignalConnection>":
        text = text.replace("</VariableConnection>", "</SignalConnection>", 1)
    structure.write_text(text)
    with pytest.raises(ScenarioError, match=r"OspSystemStructure\.xml:\d+: .*" + message):
        load_scenario(structure, ["time.stop=0.1"])


def test_other_xml_gets_one_line_saying_what_it_looks_like(tmp_path, lag):
    with zipfile.ZipFile(lag) as zf:
        (tmp_path / "modelDescription.xml").write_bytes(zf.read("modelDescription.xml"))
    with pytest.raises(ScenarioError, match=r"an FMI model description .* slfm runs the \.fmu itself") as caught:
        load_scenario(tmp_path / "modelDescription.xml")
    assert "ScalarVariable" not in str(caught.value)
    big = tmp_path / "other.yaml"  # XML by its content, whatever its name
    big.write_text('<?xml version="1.0"?>\n<!-- a comment -->\n<Plant>' + "<Part secret='x'/>" * 200 + "</Plant>\n")
    with pytest.raises(ScenarioError) as caught:
        load_scenario(big)
    assert "an XML file whose root element is <Plant>; slfm runs a scenario (YAML)" in str(caught.value)
    assert "secret" not in str(caught.value) and len(str(caught.value)) < 400


# ---------------------------------------------------------------------------------------- recorded values
@pytest.mark.parametrize("sandbox", [False, pytest.param(True, marks=pytest.mark.slow)])
@pytest.mark.parametrize("version", [2, 3])
def test_an_unconnected_input_is_recorded_as_set(tmp_path, typed, version, sandbox):
    """initial:, --set, a variant, an event: the recorded input is what the FMU holds (its output,
    2 u + 0.5, shows it received that value), for FMI 2.0 and 3.0, in-process and sandboxed."""
    fmu = shutil.copy(typed[version], tmp_path)
    u, y = ("r_in", "r_out") if version == 2 else ("f64_in", "f64_out")
    scenario = tmp_path / "inputs.yaml"
    scenario.write_text(
        f"""
time: {{stop: 0.1, step: 0.01}}
slaves:
  a: {{type: fmu, fmu: {Path(fmu).name}, sandbox: {str(sandbox).lower()}, initial: {{{u}: 1.5}}}}
  b: {{type: fmu, fmu: {Path(fmu).name}, sandbox: {str(sandbox).lower()}}}
events:
  - {{time: 0.05, set: {{a.{u}: 4.0}}}}
record:
  signals: [a.{u}, a.{y}, b.{u}, b.{y}]
variants:
  main: {{}}
  other: {{slaves.b.initial.{u}: 2.5}}
"""
    )
    out = tmp_path / "out"
    assert (
        main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet", "--set", f"slaves.a.initial.{u}=2.0"])
        == 0
    )
    for variant, b_value in (("main", 0.0), ("other", 2.5)):
        header, data = read_csv(out / variant / "results.csv")
        a_in, a_out = data[:, header.index(f"a.{u}")], data[:, header.index(f"a.{y}")]
        expected = np.where(data[:, 0] < 0.05 - 1e-9, 2.0, 4.0)  # --set over initial:, then the event
        np.testing.assert_array_equal(a_in, expected)
        np.testing.assert_array_equal(a_out, 2.0 * expected + 0.5)
        np.testing.assert_array_equal(data[:, header.index(f"b.{u}")], b_value)
        np.testing.assert_array_equal(data[:, header.index(f"b.{y}")], 2.0 * b_value + 0.5)


def test_an_input_bound_by_an_ssp_parameter_is_recorded_as_bound(tmp_path, lag):
    shutil.copy(lag, tmp_path / "Lag2.fmu")
    ssd = tmp_path / "loop.ssd"
    ssd.write_text(loop_ssd("Lag2.fmu", OSP_STEP))
    out = tmp_path / "out"
    assert main(["run", str(ssd), "--out", str(out), "--no-plots", "--quiet", "--set", RECORD]) == 0
    header, data = read_csv(out / "results.csv")
    np.testing.assert_array_equal(data[:, header.index("crane.aux.u")], 3.0)
    np.testing.assert_array_equal(data[:, header.index("crane.aux.y")], 6.0 + data[:, header.index("crane.y")])


# ---------------------------------------------------------------------------------------- dotted names
@pytest.mark.slow
def test_dotted_names_work_in_set_variants_sweeps_events_and_records(tmp_path, lag):
    scenario = _loop_yaml(
        tmp_path,
        lag,
        "events:\n  - {time: 0.1, set: {controller.Spring_Joint.k: 0.25}}\n"
        "variants:\n  main: {}\n  stiff: {slaves.crane.parameters.Spring_Joint.k: 4.0}\n",
    )
    scns = {s.variant: s for s in load_scenario(scenario, ["slaves.controller.parameters.Spring_Joint.k=0.75"])}
    assert scns["main"].slaves["crane"].values["Spring_Joint.k"] == 2.0
    assert scns["stiff"].slaves["crane"].values["Spring_Joint.k"] == 4.0
    assert scns["main"].slaves["controller"].values["Spring_Joint.k"] == 0.75
    with pytest.raises(
        ScenarioError,
        match=r"Spring_Joint\.kk: the FMU has no parameter 'Spring_Joint\.kk'; did you mean 'Spring_Joint\.k'",
    ):
        load_scenario(scenario, ["slaves.crane.parameters.Spring_Joint.kk=1"])
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet", "--variant", "main"]) == 0
    log = (out / "run.log").read_text()
    assert "set controller.Spring_Joint.k = 0.25" in log
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(
        "extends: loop.yaml\nsweep:\n  parameters:\n    slaves.crane.parameters.Spring_Joint.k: {values: [1.0, 3.0]}\n"
    )
    assert main(["sweep", str(sweep), "--out", str(tmp_path / "sw"), "--no-plots", "--workers", "1"]) == 0
    table = (tmp_path / "sw" / "sweep.csv").read_text().splitlines()
    assert "slaves.crane.parameters.Spring_Joint.k" in table[0].split(",")
    assert [row.split(",")[4] for row in table[1:]] == ["completed"] * 4  # 2 values x 2 variants


def test_the_longest_existing_name_wins_and_an_ambiguous_key_names_both():
    tree = {"slaves": {"c": {"parameters": {"gains": {"kp": 1.0}, "gains.kp": 2.0, "table": {"a": 1}}}}}
    assert key_parts({}, "slaves.p.parameters.Spring_Joint.k")[0] == ["slaves", "p", "parameters", "Spring_Joint.k"]
    assert key_parts(tree, "slaves.c.parameters.table.a")[0] == ["slaves", "c", "parameters", "table", "a"]
    assert key_parts(tree, "time.step")[0] == ["time", "step"]
    listed = {"slaves": {"o": {"parameters": {"initial": [1.0, 2.0]}}}}  # a list's items by index
    assert key_parts(listed, "slaves.o.parameters.initial.1")[0] == ["slaves", "o", "parameters", "initial", "1"]
    _, problem = key_parts(tree, "slaves.c.parameters.gains.kp")
    assert problem is not None and "slaves.c.parameters.gains.kp" in problem and "'gains'" in problem
    from orchestrator.scenario.files import apply_override

    ctx = Ctx()
    apply_override(tree, "slaves.c.parameters.gains.kp", 3.0, ("--set", None), ctx)
    assert "rename one of them" in ctx.problems[0].message


# ---------------------------------------------------------------------------------------- a Discard
def test_a_sweep_sets_one_item_of_a_list_parameter():
    """The observer study sweeps slaves.observer.parameters.initial.0: one item, the others kept."""
    scenario = load_scenario(
        Path(__file__).parent.parent / "scenarios" / "observer_study.yaml",
        ["slaves.observer.parameters.initial.0=785.0"],
        "alongside_linear",
    )[0]
    assert list(scenario.slaves["observer"].values["initial"]) == [785.0, 0.0, 0.0, 0.0]


@pytest.mark.parametrize("sandbox", [False, True])
def test_a_discard_whose_status_query_fails_is_a_failed_step(tmp_path, lag, sandbox):
    scenario = _loop_yaml(tmp_path, lag)
    text = scenario.read_text().replace("x0: 1.0,", "x0: 1.0, discard_time: 0.05,")
    scenario.write_text(text.replace("fmu: Lag2.fmu,", f"fmu: Lag2.fmu, sandbox: {str(sandbox).lower()},"))
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]) == 1
    run = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]
    assert run["status"] == "failed"
    assert re.search(
        r"slave crane failed at t = 0\.05 s: fmi2DoStep\(t = 0\.05, h = 0\.01\) could not complete the step and did "
        r"not confirm a stop request \(fmi2GetBooleanStatus\(fmi2Terminated\) returned Discard\); it returned Discard",
        run["error"],
    )
    reference = _loop_reference(lag)[:6]  # every point before the failed step, as FMPy computes them
    np.testing.assert_array_equal(_results(out, RECORDED), reference)


FAILING = """
from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class Failing(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.y = 0.0
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, t, dt):
        self.y = t
        return t < 0.05  # False: the step failed (pythonfmu's only way to say so)
"""


@pytest.mark.parametrize("sandbox", [False, True])
def test_a_pythonfmu_step_that_fails_is_a_failure_not_a_stop(tmp_path, sandbox):
    build_python_fmu(tmp_path, "pythonfmu", FAILING, "Failing")
    scenario = tmp_path / "failing.yaml"
    scenario.write_text(
        "time: {stop: 0.1, step: 0.01}\nslaves:\n"
        f"  f: {{type: fmu, fmu: Failing.fmu, sandbox: {str(sandbox).lower()}}}\n"
    )
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]) == 1
    run = json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]
    assert run["status"] == "failed"
    assert "could not complete the step and did not ask to terminate (a PythonFMU FMI 2.0 FMU" in run["error"]


def test_a_discard_of_an_fmu_called_directly_names_the_slave(tmp_path, lag):
    """The Discard of an FMU called directly is a SimulationError naming the slave."""
    from orchestrator.slaves.fmu.fmi2 import FMUSlave

    slave = FMUSlave("crane", lag)
    try:
        slave.setup(0.0, {"discard_time": 0.0})
        slave.enter_initialization()
        slave.exit_initialization()
        slave.bind([], ["y"])
        with pytest.raises(SimulationError, match=r"slave crane failed at t = 0 s: .*did not confirm a stop request"):
            slave.do_step(0.0, 0.01)
    finally:
        slave.terminate()
        slave.close()


# ---------------------------------------------------------------------------------------- smaller things
def test_a_sweep_parameter_naming_nothing_is_refused_before_any_run(tmp_path, lag, capsys):
    _loop_yaml(tmp_path, lag)
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(
        "extends: loop.yaml\nsweep:\n  parameters:\n    slaves.crane.parameters.stiffness: {values: [1.0, 3.0]}\n"
    )
    out = tmp_path / "sw"
    assert main(["sweep", str(sweep), "--out", str(out), "--no-plots", "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert "sweep.parameters.slaves.crane.parameters.stiffness: names nothing this scenario has" in err
    assert not (out / "sweep.csv").exists()


def test_swept_names_are_checked_against_the_variants_the_sweep_runs(tmp_path):
    """damping_sweep runs plant_states (two modes) only; fixed_time_sweep's first variant has one mode
    and no zeta2, which must not refuse the sweep."""
    out = tmp_path / "damping"
    args = ["sweep", str(Path(__file__).parent.parent / "scenarios" / "damping_sweep.yaml"), "--out", str(out)]
    assert main([*args, "--set", "time.stop=0.02", "--no-plots", "--workers", "1"]) == 0
    rows = read_sweep_rows(out / "sweep.csv")
    assert sorted(float(r["slaves.plant.parameters.zeta2"]) for r in rows) == [
        0.005,
        0.005,
        0.01,
        0.01,
        0.02,
        0.02,
        0.04,
        0.04,
    ]
    assert {r["status"] for r in rows} == {"completed"}


def test_a_seed_that_inherited_seeds_replace_is_refused(tmp_path, lag):
    _loop_yaml(tmp_path, lag)
    (tmp_path / "random.yaml").write_text(
        "extends: loop.yaml\nsweep: {mode: random, samples: 2, seeds: [1, 2], "
        "parameters: {slaves.crane.parameters.x0: {uniform: [0, 1]}}}\n"
    )
    (tmp_path / "seeded.yaml").write_text("extends: random.yaml\nsweep: {seed: 7}\n")
    with pytest.raises(
        ScenarioError,
        match=r"seeded\.yaml:2: sweep\.seed: has no effect: sweep\.seeds \(at .*random\.yaml:2\) replaces it",
    ):
        load_scenario(tmp_path / "seeded.yaml")


@pytest.mark.parametrize("where", ["argument", "fmu", "extends"])
def test_an_over_long_path_is_named_by_its_start_and_length(tmp_path, capsys, where):
    long = "a" * 3000
    scenario = tmp_path / "long.yaml"
    if where == "fmu":
        scenario.write_text(f"time: {{stop: 1, step: 0.1}}\nslaves:\n  p: {{type: fmu, fmu: {long}.fmu}}\n")
    elif where == "extends":
        scenario.write_text(f"extends: {long}.yaml\n")
    target = f"{long}.yaml" if where == "argument" else str(scenario)
    assert main(["validate", target]) == 2
    err = capsys.readouterr().err
    assert re.search(r"… \(30\d\d characters\)", err) and long not in err and "Traceback" not in err


def test_results_mat_without_scipy_reads_back_as_scipys_own():
    """The float columns and signal names of results.mat, written without SciPy, load as what
    scipy.io.savemat writes for them (typed columns still go through SciPy's writer)."""
    import io

    import scipy.io

    from orchestrator.results.recorder import mat5

    rng = np.random.default_rng(7)
    variables = {
        "time": np.arange(1001) * 1e-3,
        "plant_theta_t": rng.standard_normal(1001),
        "signal_names": np.array(["plant.theta_t"], dtype=object),
    }
    buffer = io.BytesIO()
    scipy.io.savemat(buffer, variables, do_compression=True, oned_as="column")
    ours, theirs = (scipy.io.loadmat(io.BytesIO(b)) for b in (mat5(variables), buffer.getvalue()))
    for key in ("time", "plant_theta_t"):
        assert ours[key].shape == theirs[key].shape == (1001, 1)
        np.testing.assert_array_equal(ours[key], theirs[key])
    assert [c.tolist() for c in ours["signal_names"].ravel()] == [["plant.theta_t"]]
    assert mat5({"count": np.arange(3)}) is None  # integers: SciPy writes them


START_UP = """
import sys
from orchestrator.cli import main
from orchestrator import plugins
try:
    main(sys.argv[1:])
except SystemExit:
    pass
heavy = sorted({m.split(".")[0] for m in sys.modules} & {"fmus", "scenarios", "scipy", "matplotlib", "fmpy"})
print("registry", plugins._REGISTRY is not None, heavy)
"""


@pytest.mark.parametrize(
    ("args", "registry"), [(["--version"], False), (["--help"], False), (["build-fmu", "--help"], True)]
)
def test_version_and_help_load_no_plugin(tmp_path, args, registry):
    """--help lists the plugins' commands from their metadata (entry points of slfm.commands), so
    neither it nor --version loads a plugin; a plugin's own command does."""
    import os
    import subprocess
    import sys

    dist = tmp_path / "slfm_commands_probe-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: slfm-commands-probe\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[slfm.commands]\nbuild-fmu = fmus.plugin:register\n")
    root = Path(__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": f"{root}{os.pathsep}{tmp_path}", "SLFM_PLUGINS": ""}
    proc = subprocess.run([sys.executable, "-c", START_UP, *args], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    last = proc.stdout.strip().splitlines()[-1]
    assert last.startswith(f"registry {registry} ")
    if not registry:
        assert last.endswith("[]"), last  # nothing of the plugins, SciPy, Matplotlib or FMPy
    if args == ["--help"]:
        assert re.search(r"build-fmu\s+a plugin's command \(fmus\.plugin:register\)", proc.stdout)
    if registry:
        assert "--model {SLFMPlant,QuanserRFL" in proc.stdout


def test_a_loop_through_one_declared_and_one_assumed_dependency_breaks_at_the_assumed_one(tmp_path, lag, typed):
    """crane.y (assumed) -> probe.r_in, probe.r_out (declared: 2 r_in + 0.5) -> crane.u: the probe reads
    crane.y from the start of the point, crane gets the probe's output of this point, as in FMPy's loop."""
    shutil.copy(typed[2], tmp_path / "Typed2.fmu")
    shutil.copy(lag, tmp_path / "Lag2.fmu")
    scenario = tmp_path / "mixed.yaml"
    scenario.write_text(
        f"time: {{stop: {N * H!r}, step: {H!r}}}\nslaves:\n"
        "  crane: {type: fmu, fmu: Lag2.fmu, parameters: {x0: 1.0, Spring_Joint.k: 2.0}}\n"
        "  probe: {type: fmu, fmu: Typed2.fmu}\n"
        "connections: [crane.y -> probe.r_in, probe.r_out -> crane.u]\n"
        "record: {signals: [crane.y, probe.r_out]}\n"
    )
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]) == 0
    crane, probe = _Instance(lag, "crane", {"x0": 1.0, "Spring_Joint.k": 2.0}), _Instance(typed[2], "probe", {})
    rows = []
    for k in range(N + 1):
        y = crane.get("y")
        probe.set("r_in", y)
        r_out = probe.get("r_out")
        crane.set("u", r_out)
        rows.append([k * H, y, r_out])
        if k < N:
            crane.step(k * H, H)
            probe.step(k * H, H)
    crane.close()
    probe.close()
    np.testing.assert_array_equal(_results(out, ["crane.y", "probe.r_out"]), np.array(rows))
    log = (out / "run.log").read_text()
    assert re.search(r"declare no dependencies .*: crane\.y -> probe\.r_in$", log, re.M)
