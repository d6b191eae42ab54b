"""slfm export-ssp: SSP 1.0 packages that FMPy's schema accepts and Ecos runs with their parameters."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest
from fmpy.ssp.ssd import read_ssd, read_ssv
from third_party_fmus import ecos_crosscheck

from orchestrator.cli import main
from orchestrator.scenario.files import load_scenario

ROOT = Path(__file__).resolve().parents[1]
PHYSICAL = ROOT / "scenarios" / "physical_regulation.yaml"


def _description(package: Path) -> str:
    with zipfile.ZipFile(package) as zf:
        return ElementTree.fromstring(zf.read("SystemStructure.ssd")).get("description")


@pytest.mark.parametrize("name", ["paper_regulation", "physical_regulation"])
def test_the_package_validates_against_the_ssp_schemas_and_carries_the_scenarios_values(tmp_path, name, capsys):
    scenario = ROOT / "scenarios" / f"{name}.yaml"
    out = tmp_path / f"{name}.ssp"
    assert main(["export-ssp", str(scenario), "--out", str(out)]) == 0
    assert f"parameter set {name}.main" in capsys.readouterr().out
    ssd = read_ssd(str(out), validate=True)  # SystemStructureDescription.xsd, as FMPy ships it
    (plant,) = [e for e in ssd.system.elements if e.name == "plant"]
    with zipfile.ZipFile(out) as zf:
        assert "resources/plant.fmu" in zf.namelist()
        ssv = tmp_path / "plant.ssv"
        ssv.write_bytes(zf.read("resources/plant.ssv"))
    values = {p.name: float(p.value) for p in read_ssv(str(ssv), validate=True).parameters}
    expected = load_scenario(scenario)[0].slaves["plant"].values
    assert len(values) >= 10 and values == {k: float(v) for k, v in expected.items()}  # bit for bit
    kinds = {c.name: c.kind for c in plant.connectors}
    assert kinds["theta_t"] == "output" and kinds["J_t"] == "parameter" and kinds["tau"] == "input"
    assert "exported by slfm-cosim without its Python slaves: observer, controller, theta_d" in _description(out)


def test_an_fmu_the_scenario_gives_no_values_gets_no_parameter_binding(tmp_path):
    out = tmp_path / "quanser.ssp"
    assert main(["export-ssp", str(ROOT / "scenarios" / "quanser_regulation.yaml"), "--out", str(out)]) == 0
    (plant,) = [e for e in read_ssd(str(out), validate=True).system.elements if e.name == "plant"]
    assert plant.parameterBindings == []
    assert "resources/plant.ssv" not in zipfile.ZipFile(out).namelist()


def test_ecos_runs_the_package_with_its_parameter_set_exactly_like_fmpy(tmp_path):
    out = tmp_path / "physical.ssp"
    # Ecos reads components and the connections between them only: no root-system connectors
    assert main(["export-ssp", str(PHYSICAL), "--out", str(out), "--components-only"]) == 0
    proc = ecos_crosscheck("--ssp", str(out))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    diff = float(re.search(r"max\|theta_fmpy - theta_ecos\|=(\S+) rad", proc.stdout)[1])
    assert diff <= 1e-12
    # the physical beam is not the FMU's default (paper) plant: the parameter set was applied
    applied = float(re.search(r"max\|theta_ssp - theta_fmu_defaults\|=(\S+) rad", proc.stdout)[1])
    assert applied > 0.1


def test_connections_between_fmus_keep_their_gain_and_offset(tmp_path):
    scenario = tmp_path / "two.yaml"
    scenario.write_text(
        "name: two_fmus\n"
        "time: {start: 0.0, stop: 1.0, step: 0.001}\n"
        "slaves:\n"
        "  plant: {type: fmu, fmu: 'builtin:SLFMPlant'}\n"
        "  twin: {type: fmu, fmu: 'builtin:SLFMPlant', parameters: {tau_max: 0.5}}\n"
        "connections:\n"
        "  - {from: plant.tau_applied, to: twin.tau, gain: 2.5, offset: 0.1}\n"
        "  - plant.tau_applied -> twin.tau_d\n"
    )
    out = tmp_path / "two.ssp"
    assert main(["export-ssp", str(scenario), "--out", str(out)]) == 0
    ssd = read_ssd(str(out), validate=True)
    ends = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    assert ends == {("plant", "tau_applied", "twin", "tau"), ("plant", "tau_applied", "twin", "tau_d")}
    # FMPy's reader drops the transformation: read it from the XML
    with zipfile.ZipFile(out) as zf:
        root = ElementTree.fromstring(zf.read("SystemStructure.ssd"))
    ns = {
        "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
        "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    }
    transforms = {
        c.get("endConnector"): c.find("ssc:LinearTransformation", ns) for c in root.iterfind(".//ssd:Connection", ns)
    }
    assert (transforms["tau"].get("factor"), transforms["tau"].get("offset")) == ("2.5", "0.1")
    assert transforms["tau_d"] is None
    assert "without its Python slaves" not in _description(out)
    with zipfile.ZipFile(out) as zf:
        twin_ssv = zf.read("resources/twin.ssv").decode()
    assert '<ssv:Parameter name="tau_max"><ssv:Real value="0.5"/>' in twin_ssv


def test_a_scenario_without_fmus_or_an_out_folder_is_refused(tmp_path, capsys):
    scenario = tmp_path / "python_only.yaml"
    scenario.write_text(
        "time: {start: 0.0, stop: 1.0, step: 0.001}\nslaves:\n  pd: {type: python, class: 'controllers.pd:JointPD'}\n"
    )
    assert main(["export-ssp", str(scenario), "--out", str(tmp_path / "x.ssp")]) == 2
    assert "slaves: no FMU slave to export" in capsys.readouterr().err
    assert not (tmp_path / "x.ssp").exists()
    assert main(["export-ssp", str(PHYSICAL), "--out", str(tmp_path)]) == 2
    assert "is a folder, expected an .ssp file name" in capsys.readouterr().err
    (tmp_path / "afile").write_text("")
    assert main(["export-ssp", str(PHYSICAL), "--out", str(tmp_path / "afile" / "x.ssp")]) == 2
    assert f"cannot write {tmp_path / 'afile'}: it, or a folder on its path, is a file" in capsys.readouterr().err


OPEN_LOOP = """
time: {{stop: 2.0, step: 0.001}}
{model}
slaves:
  plant: {{type: fmu, fmu: "builtin:SLFMPlant"{extra}}}
signals:
  torque: {{type: step, time: 0.1, after: 0.05}}
connections:
  - torque -> plant.tau
"""


def _open_loop(tmp_path: Path, name: str, model: str = "", extra: str = "") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(OPEN_LOOP.format(model=model, extra=extra))
    out = tmp_path / name
    assert main(["run", str(path), "--out", str(out), "--no-plots", "--quiet"]) == 0
    return out / "results.csv"


def test_a_parameter_set_read_back_gives_the_exported_plant(tmp_path):
    package = tmp_path / "physical.ssp"
    assert main(["export-ssp", str(PHYSICAL), "--out", str(package)]) == 0
    with zipfile.ZipFile(package) as zf:
        (tmp_path / "beam.ssv").write_bytes(zf.read("resources/plant.ssv"))
    physical = "model: {preset: physical}"
    reference = _open_loop(tmp_path, "preset", model=physical)
    # the paper preset, overridden by the parameter set: the physical beam again, bit for bit
    imported = _open_loop(tmp_path, "imported", extra=", parameters_from: beam.ssv")
    assert imported.read_bytes() == reference.read_bytes()
    # explicit parameters still win over the parameter set
    heavier = ", parameters: {J_t: 0.3}"
    overridden = _open_loop(tmp_path, "overridden", extra=", parameters_from: beam.ssv" + heavier)
    assert overridden.read_bytes() != reference.read_bytes()
    assert overridden.read_bytes() == _open_loop(tmp_path, "heavier", model=physical, extra=heavier).read_bytes()


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, r"parameter set file .*absent\.ssv does not exist"),
        ("not xml", r"is not a valid SSP parameter set: .*Start tag expected"),
        (
            '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0">'
            "<ssv:Parameters/></ssv:ParameterSet>",
            r"is not a valid SSP parameter set: ERROR \(line 1, column 0\).*'name' is required",
        ),
        (
            '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0"'
            ' name="p"><ssv:Parameters><ssv:Parameter name="omega_1"><ssv:Real value="3"/></ssv:Parameter>'
            "</ssv:Parameters></ssv:ParameterSet>",
            r"absent\.ssv: the FMU has no variable 'omega_1'; did you mean 'omega1'\?",
        ),
    ],
)
def test_a_bad_parameter_set_is_a_located_problem(tmp_path, content, message, capsys):
    if content is not None:
        (tmp_path / "absent.ssv").write_text(content)
    path = tmp_path / "s.yaml"
    path.write_text(OPEN_LOOP.format(model="", extra=", parameters_from: absent.ssv"))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}:5: slaves.plant.parameters_from: " in err, err
    assert re.search(message, err), err
