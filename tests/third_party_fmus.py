"""FMUs made by other tools (pythonfmu, pythonfmu3) for the tests: not written by this project."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def build_python_fmu(tmp_path: Path, tool: str, source: str, name: str) -> Path:
    """An FMU made by pythonfmu (FMI 2.0) or pythonfmu3 (FMI 3.0): not written by this project."""
    (tmp_path / f"{name}.py").write_text(source)
    build = subprocess.run(
        [sys.executable, "-m", tool, "build", "-f", str(tmp_path / f"{name}.py"), "-d", str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert build.returncode == 0, build.stderr
    return tmp_path / f"{name}.fmu"
