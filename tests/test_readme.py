"""The README's Python example runs as printed."""

from __future__ import annotations

import contextlib
import io
import math
import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_the_python_api_example_closes_the_loop():
    text = README.read_text()
    section = text[text.index("## Python API") :]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    namespace: dict = {"__name__": "readme_example"}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, str(README), "exec"), namespace)
    master = namespace["master"]
    assert master.k == 10_000
    assert master.slaves["pd"].params["kp"] == 0.3  # the mid-run change took effect
    tip = master.values[master.index["plant.theta_t"]]
    assert abs(tip - math.pi / 4) < 0.01  # measured 0.7825 rad: the PD has nearly settled
    assert out.getvalue() == f"tip angle at t = 10 s: {tip:.4f} rad\n"


def test_every_relative_link_in_the_readme_and_docs_exists():
    root = README.parent
    broken = []
    for page in [README, *sorted((root / "docs").glob("*.md"))]:
        for target in re.findall(r"\]\(([^)#:]+)(?:#[^)]*)?\)", page.read_text()):
            if not (page.parent / target).exists():
                broken.append(f"{page.relative_to(root)} -> {target}")
    assert not broken, broken


def test_the_readme_is_a_front_door():
    text = README.read_text()
    assert len(text.encode()) < 10_000
    assert "python3 -m pip install -e . && slfm run scenarios/paper_regulation.yaml" in text
    assert 'python3 -m pip install -e ".[test,ecos]" && python3 -m pytest -q' in text
