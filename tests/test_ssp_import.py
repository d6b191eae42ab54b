"""SSP import: packages written by hand and by `slfm export-ssp`, run here and by Ecos; bad packages."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from ssp_packages import MAPPING, hand_ssd, lowered_ssd, write_package
from third_party_fmus import ecos_crosscheck

from orchestrator.cli import main
from orchestrator.errors import ScenarioError
from orchestrator.results.recorder import read_csv
from orchestrator.scenario.files import load_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"


def _run(target: Path | str, out: Path, *sets: str) -> tuple[list[str], np.ndarray]:
    args = ["run", str(target), "--out", str(out), "--quiet", "--no-plots"]
    assert main([*args, *(x for s in sets for x in ("--set", s))]) == 0
    return read_csv(out / "results.csv")


def test_a_hand_written_package_runs_like_ecos_runs_it_written_out(tmp_path):
    hand = write_package(tmp_path / "hand.ssp", hand_ssd())
    lowered = write_package(tmp_path / "lowered.ssp", lowered_ssd())
    header, ours = _run(hand, tmp_path / "hand")
    names = ["link::theta_t", "link::tau_cmd", "drive_rig::theta", "drive_rig::alpha", "drive_rig::theta_t"]
    proc = ecos_crosscheck(
        "--system", str(lowered), "--parameter-set", "hand", "--stop", "2.0",
        "--variables", ",".join(names), "--out", str(tmp_path / "ecos.csv"),
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout + proc.stderr
    ecos = np.loadtxt(tmp_path / "ecos.csv", delimiter=",", skiprows=1)
    columns = [header.index(n.replace("::", ".")) for n in names]
    assert ecos.shape == (2000, 1 + len(names))
    assert np.array_equal(ours[1:, 0], ecos[:, 0])  # the same communication points
    diff = float(np.max(np.abs(ours[1:, columns] - ecos[:, 1:])))
    print(f"max |slfm(hand package) - ecos(lowered package)| = {diff:.3e}")
    assert diff <= 1e-12
    assert abs(ours[-1, header.index("drive_rig.theta")]) > 1e-3  # the link's torque did drive the rig
    # and our import of the written-out package is the same run
    _, flat = _run(lowered, tmp_path / "lowered", "time.step=0.001")  # Ecos's package has no step annotation
    assert np.array_equal(ours, flat)


def test_what_the_package_gives_a_scenario(tmp_path):
    (scn,) = load_scenario(write_package(tmp_path / "hand.ssp", hand_ssd()))
    link, rig = scn.slaves["link"].values, scn.slaves["drive_rig"].values
    assert link["J_t"] == pytest.approx(0.15, rel=1e-15)  # 150 g m^2 through the mapping's factor 0.001
    assert link["tau_max"] == 0.05 and link["tau"] == 0.03 and rig["K_s"] == 1.1
    (c,) = scn.connections
    # N.m -> mN.m (x1000), the linear transformation (x0.5), mN.m -> N.m (x0.001)
    assert (c.src, c.src_var, c.dst, c.dst_var) == ("link", "tau_cmd", "drive_rig", "tau_d")
    assert c.gain == pytest.approx(0.5, rel=1e-15) and c.offset == 0.0
    assert (scn.t0, scn.stop, scn.h) == (0.0, 2.0, 0.001)


def test_unit_conversions_follow_the_units_and_can_be_suppressed(tmp_path):
    ssd = hand_ssd().replace('<ssc:LinearTransformation factor="0.5"/>', "")
    ssd = ssd.replace(
        '<ssd:Connection startConnector="torque" endElement="rig" endConnector="tau_d"/>',
        '<ssd:Connection startConnector="torque" endElement="rig" endConnector="tau_d" suppressUnitConversion="true"/>',
    )
    (scn,) = load_scenario(write_package(tmp_path / "u.ssp", ssd))
    assert scn.connections[0].gain == pytest.approx(1000.0)  # only N.m -> mN.m is converted
    offset = hand_ssd().replace('factor="0.001"/></ssc:Unit>', 'factor="0.001" offset="2.0"/></ssc:Unit>')
    (scn,) = load_scenario(write_package(tmp_path / "o.ssp", offset))
    c = scn.connections[0]  # into mN.m: (v - 2) / 0.001 ... and back: 0.001 v + 2
    assert c.gain == pytest.approx(0.5) and c.offset == pytest.approx(2.0 - 0.5 * 2.0)


def _broken(tmp_path: Path, old: str, new: str, **extra: str) -> str:
    ssd = hand_ssd()
    assert old in ssd
    package = write_package(tmp_path / "bad.ssp", ssd.replace(old, new), extra)
    with pytest.raises(ScenarioError) as info:
        load_scenario(package)
    return str(info.value)


LINK = 'type="application/x-fmu-sharedlibrary" source="resources/link.fmu"'
TORQUE = '<ssd:Connector name="torque" kind="input"><ssc:Real unit="mN.m"/></ssd:Connector>'
BOOLEAN_MAP = (
    '<ssc:BooleanMappingTransformation><ssc:MapEntry source="true" target="false"/></ssc:BooleanMappingTransformation>'
)
BROKEN = [
    ('version="1.0" name="hand"', 'name="hand"', r"SystemStructure\.ssd:2: does not follow the SSP schema: .*version"),
    (
        'version="1.0" name="hand"',
        'version="2.0" name="hand"',
        r"SSP 2\.0 is not supported: this importer reads SSP 1\.0",
    ),
    (
        'endConnector="tau_d"/>',
        'endConnector="tau_dd"/>',
        r"SystemStructure\.ssd:36: connection endConnector 'tau_dd': element 'rig' has no such connector",
    ),
    (
        'source="resources/link.fmu"',
        'source="../link.fmu"',
        r"SystemStructure\.ssd:5: component source '\.\./link\.fmu' leaves the package",
    ),
    ('source="resources/link.fmu"', 'source="/etc/passwd"', r"expected a relative path inside the package"),
    (
        'source="resources/link.fmu"',
        'source="resources/none.fmu"',
        r"'resources/none\.fmu': no such file in the package",
    ),
    ('source="resources/link.fmu"', 'source="https://example.com/x.fmu"', r"only paths inside the package"),
    (
        '<ssc:Real unit="mN.m"/>',
        '<ssc:Real unit="rad"/>',
        r"SystemStructure\.ssd:41: unit mismatch without a conversion: tau_cmd is in N\.m, torque in rad",
    ),
    ('<ssc:Real unit="mN.m"/>', '<ssc:Real unit="lbf.ft"/>', r"unit 'lbf\.ft' is not defined in ssd:Units"),
    (LINK, LINK.replace("x-fmu-sharedlibrary", "x-ssp-package"), r"only FMUs .* are supported"),
    ('<ssc:LinearTransformation factor="0.5"/>', BOOLEAN_MAP, r"ssc:BooleanMappingTransformation is not supported"),
    (TORQUE, TORQUE.replace('"input"', '"inout"'), r"inout connectors are not supported"),
    ('endConnector="tau_d"/>', 'endConnector="K_s"/>', r"parameter 'K_s' of 'drive\.rig' is fed by a component at run"),
]


@pytest.mark.parametrize(("old", "new", "message"), BROKEN)
def test_a_broken_package_is_a_named_error_with_its_line(tmp_path, old, new, message):
    assert re.search(message, _broken(tmp_path, old, new)), _broken(tmp_path, old, new)


def test_broken_parameter_files_are_named_with_their_own_lines(tmp_path):
    bad_ssv = (
        '<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/'
        'SystemStructureParameterValues" version="1.0" name="hand">\n  <ssv:Parameters>\n'
        '    <ssv:Parameter name="nonsense"><ssv:Real value="1.0"/></ssv:Parameter>\n  </ssv:Parameters>\n'
        "</ssv:ParameterSet>\n"
    )
    text = _broken(tmp_path, "resources/rig.ssv", "resources/bad.ssv", **{"resources/bad.ssv": bad_ssv})
    assert re.search(
        r"bad\.ssv:4: slaves\.drive_rig\.parameters\.nonsense: the FMU has no parameter 'nonsense'", text
    ), text
    partial = MAPPING.replace('<ssm:MappingEntry source="limit" target="tau_max"/>', "")  # limit is then a wrong name
    text = _broken(tmp_path, "resources/link.ssm", "resources/partial.ssm", **{"resources/partial.ssm": partial})
    assert re.search(r"link\.ssv:\d+: slaves\.link\.parameters\.limit:", text), text


def test_no_system_structure_and_a_cycle_of_system_connectors(tmp_path):
    empty = tmp_path / "empty.ssp"
    with zipfile.ZipFile(empty, "w") as zf:
        zf.writestr("readme.txt", "no system here")
    with pytest.raises(ScenarioError, match=r"empty\.ssp: has no SystemStructure\.ssd at its top"):
        load_scenario(empty)
    cycle = hand_ssd().replace(
        '<ssd:Connection startConnector="torque" endElement="rig" endConnector="tau_d"/>',
        '<ssd:Connection startConnector="torque" endElement="rig" endConnector="tau_d"/>\n'
        '          <ssd:Connection startConnector="torque" endConnector="torque"/>',
    )
    with pytest.raises(ScenarioError, match=r"connector 'torque' of 'bench\.drive' is fed by two connections"):
        load_scenario(write_package(tmp_path / "c.ssp", cycle))


def test_a_zip_member_leaving_the_package_is_refused(tmp_path):
    package = write_package(tmp_path / "z.ssp", hand_ssd())
    with zipfile.ZipFile(package, "a") as zf:
        zf.writestr("../escape.txt", "x")
    with pytest.raises(ScenarioError, match=r"member '\.\./escape\.txt' is '\.\.' \(a path out of the archive\)"):
        load_scenario(package)
    assert not (tmp_path.parent / "escape.txt").exists()


# ---------------------------------------------------------------- round trip and the bundled example
@pytest.mark.slow
@pytest.mark.parametrize("name", ["paper_regulation", "physical_regulation", "quanser_regulation"])
def test_export_then_import_gives_the_same_results_byte_for_byte(tmp_path, name):
    _run(name, tmp_path / "orig")
    package = tmp_path / f"{name}.ssp"
    assert main(["export-ssp", name, "--out", str(package)]) == 0
    tree = yaml.safe_load((tmp_path / "orig" / "scenario.resolved.yaml").read_text())
    tree.pop("resolved")
    tree["slaves"].pop("plant")
    tree["system"] = {"ssp": package.name}
    (tmp_path / "imported.yaml").write_text(yaml.safe_dump(tree, sort_keys=False))
    _run(tmp_path / "imported.yaml", tmp_path / "imported")
    assert (tmp_path / "orig" / "results.csv").read_bytes() == (tmp_path / "imported" / "results.csv").read_bytes()
    # the package runs on its own too: its experiment and step are in it, the root connectors drive the plant
    header, rows = _run(package, tmp_path / "alone")
    assert rows.shape[0] == round(tree["time"]["stop"] / tree["time"]["step"]) + 1 and "plant.theta_t" in header


def test_the_exported_package_has_root_connectors_for_the_python_ports(tmp_path):
    package = tmp_path / "p.ssp"
    assert main(["export-ssp", "paper_regulation", "--out", str(package)]) == 0
    ssd = zipfile.ZipFile(package).read("SystemStructure.ssd").decode()
    for port in ("plant_theta_t", "plant_theta_c", "plant_tau_cmd", "plant_tau"):
        assert f'<ssd:Connector name="{port}"' in ssd
    assert '<ssd:Connection startConnector="plant_tau" endElement="plant" endConnector="tau"/>' in ssd
    assert 'stepSize="0.001"' in ssd
    tree = yaml.safe_load((SCENARIOS / "paper_regulation.yaml").read_text())
    drive = tmp_path / "drive.yaml"
    drive.write_text(
        f"system: {{ssp: {package}}}\ntime: {{stop: 1.0}}\n"
        "signals: {torque: {type: constant, value: 0.01}}\n"
        "connections: [torque -> paper_regulation.plant_tau]\n"
        "slaves: {}\n"
    )
    header, rows = _run(drive, tmp_path / "drive")
    assert rows[-1, header.index("plant.tau_applied")] == 0.01 and tree["time"]["step"] == 0.001


def test_a_root_connector_that_does_not_exist_is_named(tmp_path):
    package = tmp_path / "p.ssp"
    assert main(["export-ssp", "paper_regulation", "--out", str(package)]) == 0
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        f"system: {{ssp: {package}}}\nsignals: {{u: {{type: constant, value: 1.0}}}}\n"
        "connections: [u -> paper_regulation.plant_taux]\nslaves: {}\n"
    )
    expected = (
        r"bad\.yaml:3: connections\[0\]: paper_regulation\.plant_taux: the SSP's root system has no input connector "
        r"'plant_taux' that reaches a component; did you mean 'plant_tau'\?"
    )
    with pytest.raises(ScenarioError, match=expected):
        load_scenario(bad)


@pytest.mark.slow
def test_the_bundled_example_attaches_the_paper_loop_by_connector_names(tmp_path):
    header, rows = _run("ssp_plant_system", tmp_path / "ssp")
    ref_header, ref = _run("paper_regulation", tmp_path / "paper")
    # the same run as the paper's: the imported plant is arm_link, reached through two levels of connectors
    for name in ("theta_t", "theta_c", "tau_cmd", "p2"):
        assert np.array_equal(rows[:, header.index(f"arm_link.{name}")], ref[:, ref_header.index(f"plant.{name}")])
    assert np.array_equal(rows[:, header.index("controller.tau")], ref[:, ref_header.index("controller.tau")])
    with open(tmp_path / "ssp" / "scenario.resolved.yaml") as fh:
        assert "builtin:SLFMPlant" in fh.read()


def test_reading_a_package_is_bounded_in_its_elements(tmp_path, monkeypatch):
    from orchestrator.scenario import ssp_import

    package = write_package(tmp_path / "m.ssp", hand_ssd())
    monkeypatch.setattr(ssp_import, "MAX_ELEMENTS", 2)
    with pytest.raises(ScenarioError, match=r"SystemStructure\.ssd:\d+: more than 2 elements"):
        load_scenario(package)
    monkeypatch.setattr(ssp_import, "MAX_ELEMENTS", 3)
    assert set(load_scenario(package)[0].slaves) == {"link", "drive_rig"}


def test_integer_boolean_and_string_values_survive_the_round_trip(tmp_path):
    from native_fmus import build

    fmu = build("Typed2", tmp_path)
    scenario = tmp_path / "typed.yaml"
    scenario.write_text(
        f"time: {{stop: 0.01, step: 0.001}}\n"
        f"slaves:\n  t: {{type: fmu, fmu: {fmu}, parameters: {{r_par: 2.5}},\n"
        "      initial: {i_in: 7, b_in: true, s_in: hi}}\n"
    )
    package = tmp_path / "typed.ssp"
    assert main(["export-ssp", str(scenario), "--out", str(package)]) == 0
    ssv = zipfile.ZipFile(package).read("resources/t.ssv").decode()
    for text in (
        '<ssv:Integer value="7"/>',
        '<ssv:Boolean value="true"/>',
        '<ssv:String value="hi"/>',
        'ssv:Real value="2.5"',
    ):
        assert text in ssv, ssv
    (scn,) = load_scenario(package, ["time.step=0.001"])
    assert {k: scn.slaves["t"].values[k] for k in ("i_in", "b_in", "s_in", "r_par")} == {
        "i_in": 7,
        "b_in": True,
        "s_in": "hi",
        "r_par": 2.5,
    }
    for target, out in ((scenario, "a"), (package, "b")):  # string columns: compared as bytes
        assert main(["run", str(target), "--out", str(tmp_path / out), "--quiet", "--no-plots"]) == 0
    assert (tmp_path / "a" / "results.csv").read_bytes() == (tmp_path / "b" / "results.csv").read_bytes()


def test_a_cycle_through_system_connectors_is_refused(tmp_path):
    ssd = hand_ssd().replace(
        '<ssd:Connection startElement="link" startConnector="tau_cmd" endElement="drive" endConnector="torque">\n'
        '        <ssc:LinearTransformation factor="0.5"/>\n      </ssd:Connection>',
        '<ssd:Connection startElement="drive" startConnector="torque" endElement="drive" endConnector="torque"/>',
    )
    assert ssd != hand_ssd()
    with pytest.raises(ScenarioError, match=r"the connections through system connector 'torque' form a cycle"):
        load_scenario(write_package(tmp_path / "cycle.ssp", ssd))
