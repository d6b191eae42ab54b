"""Every file in tests/broken/ is refused with exit code 2 and a located message, never a traceback.

Each file states the key path it is wrong at (``# key:``) and a regular expression for the message
(``# expect:``), and marks the offending line with ``# <- error``.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from orchestrator.cli import main

BROKEN = sorted((Path(__file__).parent / "broken").glob("*.yaml"))


def expectations(path: Path) -> tuple[str, str, int]:
    lines = path.read_text().splitlines()
    key = next(line.split(":", 1)[1].strip() for line in lines if line.startswith("# key:"))
    expect = next(line.split(":", 1)[1].strip() for line in lines if line.startswith("# expect:"))
    line = next(i for i, text in enumerate(lines, start=1) if "# <- error" in text)
    return key, expect, line


def test_the_corpus_is_large_enough():
    assert len(BROKEN) >= 30


@pytest.mark.parametrize("path", BROKEN, ids=[p.stem for p in BROKEN])
def test_broken_scenario_is_reported_with_file_line_and_key(path, capsys):
    key, expect, line = expectations(path)
    code = main(["validate", str(path)])
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err and "internal error" not in err, err
    located = [m for m in err.splitlines() if f"{path}:{line}:" in m]
    assert located, f"no problem reported at {path.name}:{line}:\n{err}"
    wanted = f" {key}: " if key else ": "
    assert any(wanted in m and re.search(expect, m) for m in located), f"expected {key!r} / {expect!r}, got:\n{err}"


def test_every_problem_of_a_file_is_reported_at_once(tmp_path, capsys):
    path = tmp_path / "many.yaml"
    path.write_text(
        "time: {stop: 1.0, step: -1}\n"
        "slaves:\n"
        '  plant: {type: fmu, fmu: "builtin:SLFMPlant", parameters: {Jt: 1}}\n'
        "connections:\n"
        "  - plant.theta_t -> nowhere.u\n"
        "colour: blue\n"
    )
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "4 problems in scenario" in err
    for where in (
        f"{path}:1: time.step",
        f"{path}:3: slaves.plant.parameters.Jt",
        f"{path}:5: connections[0]",
        f"{path}:6: colour",
    ):
        assert where in err, err


def test_set_override_errors_name_the_command_line(capsys):
    code = main(["validate", "scenarios/paper_regulation.yaml", "--set", "time.step=-0.5"])
    err = capsys.readouterr().err
    assert code == 2
    assert "--set: time.step: expected a number > 0, found float -0.5" in err


def test_missing_scenario_file(tmp_path, capsys):
    assert main(["validate", str(tmp_path / "absent.yaml")]) == 2
    assert "cannot read scenario file" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.parametrize("name", ["unknown_top_key", "algebraic_loop", "yaml_syntax_error"])
def test_broken_scenarios_through_the_command_line(name):
    path = Path(__file__).parent / "broken" / f"{name}.yaml"
    key, expect, line = expectations(path)
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parent)}  # the loop case uses tests/mock_slaves.py
    proc = subprocess.run(
        [sys.executable, "-m", "orchestrator", "validate", str(path)], capture_output=True, text=True, env=env
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert re.search(expect, proc.stderr) and f":{line}:" in proc.stderr
    assert f" {key}: " in proc.stderr if key else True


def test_a_bad_hil_section_is_the_only_problem_reported(capsys):
    # the plant keeps its interface, so the connections and records that name it are not
    # reported as well (they were: 17 follow-on problems for one misspelt emulator option)
    code = main(["validate", "scenarios/hil_loopback.yaml", "--set", "slaves.plant.hil.emulator.bogus=1"])
    err = capsys.readouterr().err
    assert code == 2
    assert "1 problem in scenario" in err and "unknown emulator option 'bogus'" in err, err
