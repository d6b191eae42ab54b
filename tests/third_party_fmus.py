"""Other tools for the tests: FMUs made by pythonfmu and pythonfmu3, and Ecos as a second importer."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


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


def ecos_crosscheck(*args: str) -> subprocess.CompletedProcess:
    """Run scripts/ecos_crosscheck.py (ecospy needs the tbb package's libraries on the loader path)."""
    env = {**os.environ, "LD_LIBRARY_PATH": f"{sys.prefix}/lib:{os.environ.get('LD_LIBRARY_PATH', '')}"}
    script = ROOT / "scripts" / "ecos_crosscheck.py"
    return subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True, env=env)
