"""The scenario schema as JSON Schema and as the reference in docs: generated, current, and true to the checks."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from orchestrator.cli import main
from orchestrator.scenario.files import _read_tree
from orchestrator.scenario.reference import json_schema, markdown
from orchestrator.scenario.schema import Ctx
from orchestrator.scenario.yaml_lines import plain

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = sorted((ROOT / "scenarios").glob("*.yaml"))


def test_the_reference_in_docs_is_the_generated_one():
    assert (ROOT / "docs" / "scenario-reference.md").read_text() == markdown(), (
        "docs/scenario-reference.md is stale: slfm schema --markdown --out docs/scenario-reference.md"
    )


def test_the_json_schema_is_valid_and_accepts_every_bundled_scenario():
    schema = json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    for path in BUNDLED:
        tree = plain(_read_tree(path, Ctx()))  # merged with what it extends, as slfm reads it
        errors = [f"{'.'.join(map(str, e.absolute_path))}: {e.message}" for e in validator.iter_errors(tree)]
        assert not errors, f"{path.name}: {errors}"


@pytest.mark.parametrize(
    ("change", "where"),
    [
        ({"colour": "blue"}, ""),  # additional properties are reported at their mapping
        ({"time": {"stop": 1.0, "step": -1}}, "time.step"),
        ({"realtime": {"overrun": "sometimes"}}, "realtime.overrun"),
        ({"slaves": {"plant": {"type": "fmu", "sandbox_timeout": 0}}}, "slaves.plant.sandbox_timeout"),
        ({"slaves": {"9lives": {"type": "python"}}}, "slaves"),
        ({"connections": [{"from": "a.y"}]}, "connections.0"),
        ({"events": [{"time": 1.0, "fault": {"target": "a.y", "kind": "wobble"}}]}, "events.0.fault.kind"),
        ({"metrics": {"band": 1.5}}, "metrics.band"),
    ],
)
def test_what_slfm_refuses_the_json_schema_refuses_too(change, where, tmp_path):
    base = {"time": {"stop": 1.0, "step": 0.1}, "slaves": {"plant": {"type": "fmu", "fmu": "x.fmu"}}}
    doc = {**base, **change}
    errors = list(jsonschema.Draft202012Validator(json_schema()).iter_errors(doc))
    assert any(".".join(map(str, e.absolute_path)).startswith(where) for e in errors), [e.message for e in errors]


def test_slfm_schema_prints_json_and_markdown(tmp_path, capsys):
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert schema["properties"]["realtime"]["properties"]["speed"] == {
        "type": "number",
        "exclusiveMinimum": 0.0,
        "description": "real-time factor wanted (1: real time, 2: twice as fast)",
        "default": 1.0,
    }
    assert schema["properties"]["model"]["properties"]["preset"]["enum"] == ["paper", "physical", "quanser"]
    assert main(["schema", "--markdown", "--out", str(tmp_path / "ref.md")]) == 0
    assert (tmp_path / "ref.md").read_text() == markdown()


def test_a_default_is_written_once_and_used_where_it_is_consumed():
    """The pacer, the bridge and the metrics take the very defaults the schema documents."""
    from orchestrator.engine.pacing import Realtime, RealTimePacer
    from orchestrator.results.metrics import StepSettings
    from orchestrator.scenario.spec import SCHEMA
    from orchestrator.slaves.hil.bridge import HILSettings

    fields = SCHEMA.fields
    assert fields["realtime"].spec.fields["busy_wait_us"].default == Realtime().busy_wait_us == 200.0
    assert RealTimePacer(1e-3, 1).busy == Realtime().busy_wait_us * 1e-6
    hil = fields["slaves"].spec.value.fields["hil"].spec.fields
    assert hil["watchdog"].default == {
        "misses": HILSettings().watchdog.misses,
        "timeout": HILSettings().watchdog.timeout,
    }
    assert fields["metrics"].spec.fields["abs_band"].default == StepSettings().abs_band
