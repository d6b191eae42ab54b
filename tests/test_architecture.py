"""The block diagram holds: imports go one way, the engine never reaches for the paper's code.

Layers of orchestrator/, lowest first; a module may import its own layer and those below it, never
one above, and never the paper's packages (fmus, controllers, scenarios reach the engine through
orchestrator.plugins only). Function-level imports count like any other: a cycle hidden inside a
function is still a cycle.
"""

from __future__ import annotations

import ast
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from third_party_fmus import build_python_fmu

ROOT = Path(__file__).resolve().parents[1]
PAPER = ("fmus", "controllers", "scenarios")


def _layers_of_the_docs() -> list[tuple[str, ...]]:
    """The layers, lowest first, read from the diagram that opens docs/architecture.md (the one copy):
    its first line is the chain from the top down to ``base``, whose modules stand in parentheses."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    block = text.split("```")[1]
    lines = block.strip().splitlines()
    chain = [name.strip() for name in lines[0].split("─>")]
    column = lines[1].find("(")  # the base modules stand in a column of their own under "base"
    base = re.search(r"\(([^)]*)\)", " ".join(line[column:] for line in lines[1:]))
    assert chain[-1] == "base" and base, "docs/architecture.md: the diagram lost its chain or its base modules"
    modules = tuple(m.strip() for m in base.group(1).split(",") if m.strip())
    layers = [modules, *((name,) for name in reversed(chain[:-1]))]
    return [*layers[:-1], (*layers[-1], "__main__", "__init__")]


LAYERS = _layers_of_the_docs()


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted((ROOT / "orchestrator").rglob("*.py")):
        parts = path.relative_to(ROOT).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


def _layer(module: str) -> int:
    top = module.split(".")[1] if "." in module else "__init__"
    return next(i for i, names in enumerate(LAYERS) if top in names)


def _imports(path: Path, module: str, known: set[str]) -> set[str]:
    """Every module ``path`` imports, anywhere in it, resolved to the longest known module name."""
    found = set()
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text())):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                head = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(head + ([base] if base else []))
            # `from package import module` imports the module; `from module import name`, the module
            names = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
        for name in names:
            if name.split(".")[0] in PAPER:
                found.add(name)
                continue
            while name and name not in known:
                name = name.rpartition(".")[0]
            if name:
                found.add(name)
    found.discard(module)
    return found


def _graph() -> dict[str, set[str]]:
    modules = _modules()
    return {m: _imports(p, m, set(modules)) for m, p in modules.items()}


def test_every_module_belongs_to_a_layer():
    for module in _modules():
        assert _layer(module) >= 0


def test_imports_go_down_the_layers_and_never_to_the_paper():
    bad = []
    for module, targets in _graph().items():
        for target in targets:
            if target.split(".")[0] in PAPER:
                bad.append(f"{module} -> {target} (paper code: register it through orchestrator.plugins)")
            elif target.startswith("orchestrator") and _layer(target) > _layer(module):
                bad.append(f"{module} (layer {_layer(module)}) -> {target} (layer {_layer(target)})")
    assert not bad, "\n".join(sorted(bad))


def test_there_is_no_import_cycle():
    graph = {m: {t for t in ts if t in _modules()} for m, ts in _graph().items()}
    # a package's __init__ importing its own submodules is how a package exposes them, not a cycle
    graph = {m: {t for t in ts if not t.startswith(m + ".")} for m, ts in graph.items()}
    state: dict[str, int] = {}
    cycles = []

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                cycles.append(" -> ".join([*stack[stack.index(nxt) :], nxt]))
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])
    assert not cycles, "\n".join(cycles)


def test_the_checker_sees_a_paper_ward_edge(tmp_path):
    """The walk itself: a function-level import of paper code is found."""
    path = tmp_path / "m.py"
    path.write_text("def f():\n    from fmus.build import ensure_fmu\n    from orchestrator.engine import master\n")
    found = _imports(path, "orchestrator.engine.m", {"orchestrator.engine", "orchestrator.engine.master"})
    assert found == {"fmus.build", "orchestrator.engine.master"}


CONTROLLER = """
from orchestrator.engine.slave import Variable
from orchestrator.slaves.python import Param, PythonSlave


class Gain(PythonSlave):
    INPUTS = (Variable("e", "input"),)
    OUTPUTS = (Variable("u", "output", feedthrough=True),)
    PARAMETERS = {"k": Param(2.0, "gain")}

    def output(self, t, u):
        return [self.params["k"] * u[0]]
"""

FMU = """
from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class Integrator(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.x = 1.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("x", causality=Fmi2Causality.output))

    def do_step(self, t, dt):
        self.x += dt * self.u
        return True
"""


@pytest.mark.slow
def test_a_third_party_fmu_and_a_users_controller_load_nothing_of_the_paper(tmp_path):
    build_python_fmu(tmp_path, "pythonfmu", FMU, "Integrator")
    (tmp_path / "my_controller.py").write_text(CONTROLLER)
    (tmp_path / "loop.yaml").write_text(
        textwrap.dedent(
            """
            time: {start: 0.0, stop: 1.0, step: 0.01}
            slaves:
              plant: {type: fmu, fmu: Integrator.fmu}
              ctrl: {type: python, class: "my_controller:Gain", parameters: {k: -1.0}}
            connections:
              - plant.x -> ctrl.e
              - {from: ctrl.u, to: plant.u, delayed: true, initial: -1.0}
            """
        )
    )
    script = textwrap.dedent(
        f"""
        import sys
        sys.path.insert(0, {str(tmp_path)!r})
        from pathlib import Path
        from orchestrator.scenario.files import load_scenario
        from orchestrator.run.runner import run_scenarios
        [result] = run_scenarios(load_scenario({str(tmp_path / "loop.yaml")!r}), Path({str(tmp_path / "out")!r}))
        print(result.status, result.table[-1, 1 + result.names.index("plant.x")])
        print(sorted(m for m in sys.modules if m.split(".")[0] in {PAPER!r}))
        """
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    status, x, loaded = (
        proc.stdout.splitlines()[0].split()[0],
        float(proc.stdout.split()[1]),
        proc.stdout.splitlines()[1],
    )
    assert status == "completed"
    expected, u_held = 1.0, -1.0  # the plant steps with the command of the tick before
    for _ in range(100):
        expected, u_held = expected + 0.01 * u_held, -expected
    assert abs(x - expected) < 1e-12
    assert loaded == "[]"


PAPER_WORDS = re.compile(
    r"\b(tip|joint|hub|theta\w*|tau_\w+|torque|flexible|manipulator|sliding|observer_states|SLFMPlant|QuanserRFL)\b",
    re.IGNORECASE,
)
"""The paper's signal, metric and model names: the generic engine must not know them."""


def _paper_words(text: str) -> list[str]:
    return [m.group(0) for m in PAPER_WORDS.finditer(text)]


def test_the_engine_speaks_no_word_of_the_paper():
    hits = []
    for path in sorted((ROOT / "orchestrator").rglob("*")):
        if path.suffix in (".py", ".c", ".h"):
            for number, line in enumerate(path.read_text().splitlines(), start=1):
                for word in _paper_words(line):
                    hits.append(f"{path.relative_to(ROOT)}:{number}: {word!r}")
    assert not hits, "\n".join(hits)


def test_the_word_check_sees_the_paper():
    """The pattern itself: metric, signal and model names are found, unrelated words are not."""
    assert _paper_words('out["tip"] = m; name in ("theta", "theta_t"); SLFMPlant; tau_max') == [
        "tip",
        "theta",
        "theta_t",
        "SLFMPlant",
        "tau_max",
    ]
    assert _paper_words("multiple, tipping, jointly, observers, a rate") == []
