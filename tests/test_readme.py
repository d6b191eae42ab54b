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
