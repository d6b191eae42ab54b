"""Slave types are records registered through the plugin registry; a plugin adds one without
touching orchestrator/, and the engine's own types are found without loading any plugin."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from orchestrator import plugins
from orchestrator.scenario import slave_types

ROOT = Path(__file__).resolve().parents[1]

PLUGIN = '''
"""A test plugin: slaves of type `leaky`, a first-order lag y' = (u - y) / tau with its own key `tau`."""

from orchestrator.engine.slave import Variable
from orchestrator.plugins import SlaveType
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import Field, Num
from orchestrator.slaves.python import PythonSlave


class Leaky(PythonSlave):
    INPUTS = (Variable("u", "input"),)
    OUTPUTS = (Variable("y", "output"),)

    def __init__(self, name, tau):
        super().__init__(name)
        self.tau = tau

    def output(self, t, u):
        return [self.x]

    def setup(self, t0, values):
        super().setup(t0, values)
        self.x = 0.0

    def update(self, t, h, u):
        self.x += h * (u[0] - self.x) / self.tau


def configure(ck, name, spec, model):
    if spec["tau"] < 10 * 1e-3:
        ck.add(("slaves", name, "tau"), f"expected tau of at least 10 steps, found {spec['tau']}")
        return None
    return SlaveConfig(name=name, type="leaky", variables=Leaky.declared_variables(), values={},
                       step_multiple=spec["step_multiple"], cls=Leaky)


def register(registry):
    registry.add_slave_type(SlaveType(
        "leaky", "a first-order lag", {"tau": Field(Num(gt=0.0), required=True, doc="leaky: time constant (s)")},
        configure, lambda cfg: Leaky(cfg.name, cfg.options["tau"]),
    ))
'''

SCENARIO = """
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  lag: {type: leaky, tau: 0.25}
signals:
  one: {type: constant, value: 1.0}
connections:
  - one -> lag.u
record: {signals: [lag.y]}
metrics:
  step:
    lag: {signal: lag.y, target: 1.0}
plots: []
"""


def _slfm(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(tmp_path), str(ROOT)]),
        "SLFM_PLUGINS": "leaky_plugin:register",
    }
    return subprocess.run(
        [sys.executable, "-m", "orchestrator", *args], capture_output=True, text=True, env=env, cwd=tmp_path
    )


@pytest.mark.slow
def test_a_plugin_registers_a_slave_type_and_a_scenario_runs_it(tmp_path):
    (tmp_path / "leaky_plugin.py").write_text(PLUGIN)
    (tmp_path / "lag.yaml").write_text(SCENARIO)
    proc = _slfm(tmp_path, "run", "lag.yaml", "--out", "out", "--quiet", "--no-plots")
    assert proc.returncode == 0, proc.stderr
    metrics = json.loads((tmp_path / "out" / "metrics.json").read_text())["variants"]["main"]
    # explicit Euler of a first-order lag: y_k = 1 - (1 - h / tau)^k, at t = 1 s (k = 1000)
    y_end = 1.0 - (1.0 - 0.001 / 0.25) ** 1000
    assert metrics["lag"]["final_error"] == pytest.approx(y_end - 1.0, rel=1e-9)
    # 2 % band: 1 - (1 - h/tau)^k >= 0.98 from k = ceil(ln 0.02 / ln(1 - h/tau)) = 977 on
    assert metrics["lag"]["settling_time"] == pytest.approx(0.977, abs=1e-12)
    assert "lag: settling 0.977 s" in proc.stdout


def test_a_plugin_types_own_keys_are_checked_and_refused_on_other_types(tmp_path):
    (tmp_path / "leaky_plugin.py").write_text(PLUGIN)
    bad = SCENARIO.replace("tau: 0.25", "tau: 0.001").replace(
        "  - one -> lag.u\n", "  - one -> lag.u\n  - one -> ctl.u\n"
    )
    bad = bad.replace(
        "slaves:\n", "slaves:\n  ctl: {type: python, class: 'orchestrator.slaves.effects:Sensor', tau: 1}\n"
    )
    (tmp_path / "bad.yaml").write_text(bad)
    proc = _slfm(tmp_path, "validate", "bad.yaml")
    assert proc.returncode == 2, proc.stdout
    assert "slaves.lag.tau: expected tau of at least 10 steps, found 0.001" in proc.stderr
    assert "slaves.ctl.tau: has no effect on a slave of type python; only on type leaky" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_an_unknown_type_lists_the_registered_ones(tmp_path):
    (tmp_path / "leaky_plugin.py").write_text(PLUGIN)
    (tmp_path / "typo.yaml").write_text(SCENARIO.replace("type: leaky", "type: leeky"))
    proc = _slfm(tmp_path, "validate", "typo.yaml")
    assert proc.returncode == 2
    assert (
        "slaves.lag.type: expected one of fmu, python, hil, dcp, leaky, found str 'leeky'; did you mean 'leaky'?"
        in (proc.stderr)
    )


def test_the_engines_own_types_are_records_like_a_plugins():
    types = slave_types.engine_types()
    assert list(types) == ["fmu", "python", "hil", "dcp"]
    assert all(isinstance(t, plugins.SlaveType) for t in types.values())
    assert types["fmu"].reusable and not types["python"].reusable and types["hil"].realtime
    assert set(types["hil"].options) == {"fmu", "parameters_from", "hil"}
    assert types["dcp"].realtime and set(types["dcp"].options) == {"fmu", "dcp"}
    assert slave_types.slave_type("signal").make is not None
    with pytest.raises(
        plugins.PluginError, match=r"expected one of fmu, python, hil.*found str 'fmx'; did you mean 'fmu'"
    ):
        slave_types.slave_type("fmx")


def test_a_scenario_of_the_engines_types_loads_no_plugin(tmp_path):
    (tmp_path / "s.yaml").write_text(
        textwrap.dedent(
            """
            time: {start: 0.0, stop: 0.01, step: 0.001}
            slaves:
              s: {type: python, class: 'orchestrator.slaves.effects:Sensor'}
            signals:
              one: {type: constant, value: 1.0}
            connections: [one -> s.u]
            """
        )
    )
    script = (
        "from orchestrator import plugins\n"
        "from orchestrator.scenario.files import load_scenario\n"
        f"load_scenario({str(tmp_path / 's.yaml')!r})\n"
        "print(plugins._REGISTRY is None)\n"
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "True"
