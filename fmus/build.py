"""Compile SLFMPlant.fmu from the C sources with the system C compiler.

Usage: ``python -m fmus.build [--modes N] [--out PATH]`` or ``slfm build-fmu``.
The FMU carries its sources and a buildDescription.xml, so other tools can rebuild it elsewhere.
"""

from __future__ import annotations

import argparse
import fcntl
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import fmpy

from fmus import model_description as md
from fmus.beam import PlantParameters, preset

PACKAGE_DIR = Path(__file__).parent
CFLAGS = ["-std=c99", "-O2", "-fPIC", "-shared", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]
FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")


class BuildError(RuntimeError):
    """The C compiler failed or is missing; the message carries its output."""


def default_path(n_modes: int = 2) -> Path:
    """Where the FMU for ``n_modes`` modes is written unless told otherwise."""
    name = "SLFMPlant.fmu" if n_modes == 2 else f"SLFMPlant_{n_modes}modes.fmu"
    return PACKAGE_DIR / name


def _inputs() -> list[Path]:
    """Files whose change makes a built FMU stale."""
    sources = [md.SOURCE_DIR / f for f in (*md.SOURCE_FILES, *md.HEADER_FILES)]
    return [*sources, PACKAGE_DIR / "build.py", PACKAGE_DIR / "model_description.py", PACKAGE_DIR / "beam.py"]


def _build_description(n_modes: int) -> str:
    files = "\n".join(f'      <SourceFile name="{f}"/>' for f in md.SOURCE_FILES)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="{md.MODEL_IDENTIFIER}" description="SLFMPlant with {n_modes} flexible modes">
    <SourceFileSet language="C99">
{files}
    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
"""


def build_fmu(n_modes: int = 2, out: Path | None = None, params: PlantParameters | None = None) -> Path:
    """Compile the plant and package it as an FMI 2.0 FMU (Co-Simulation and Model Exchange).

    Parameters
    ----------
    n_modes : int
        Number of flexible modes (>= 1).
    out : Path, optional
        Output file; default :func:`default_path`.
    params : PlantParameters, optional
        Default parameter values baked into the FMU; default the ``paper`` preset.

    Returns
    -------
    Path
        The written FMU.
    """
    if not isinstance(n_modes, int) or n_modes < 1:
        raise ValueError(f"--modes must be an integer >= 1, got {n_modes!r}")
    params = params or preset("paper", n_modes)
    if params.n_modes != n_modes:
        raise ValueError(f"params have {params.n_modes} modes but n_modes = {n_modes}")
    out = Path(out) if out else default_path(n_modes)
    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        raise BuildError(f"C compiler {cc!r} not found; install gcc (apt-get install gcc) or set CC")

    sources = b"".join((md.SOURCE_DIR / f).read_bytes() for f in (*md.SOURCE_FILES, *md.HEADER_FILES))
    guid = md.guid_for(params, sources)
    fmi_include = Path(fmpy.__file__).parent / "c-code"

    with tempfile.TemporaryDirectory(prefix="slfm-fmu-") as tmp:
        root = Path(tmp)
        src = root / "sources"
        src.mkdir()
        for f in (*md.SOURCE_FILES, *md.HEADER_FILES):
            shutil.copy2(md.SOURCE_DIR / f, src / f)
        for f in FMI_HEADERS:
            shutil.copy2(fmi_include / f, src / f)
        (src / "slfm_config.h").write_text(md.config_header(params, guid))
        (src / "buildDescription.xml").write_text(_build_description(n_modes))
        (root / "modelDescription.xml").write_text(md.render(params, guid))

        bindir = root / "binaries" / fmpy.platform
        bindir.mkdir(parents=True)
        library = bindir / f"{md.MODEL_IDENTIFIER}{fmpy.sharedLibraryExtension}"
        cmd = [cc, *CFLAGS, "-I", str(src), *(str(src / f) for f in md.SOURCE_FILES), "-o", str(library), "-lm"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise BuildError(f"compiling SLFMPlant failed ({' '.join(cmd)}):\n{proc.stderr}")

        out.parent.mkdir(parents=True, exist_ok=True)
        partial = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
            for path in sorted(root.rglob("*")):
                if path.is_file():
                    zf.write(path, path.relative_to(root).as_posix())
        os.replace(partial, out)  # atomic: a reader never sees half an FMU
    return out


def is_stale(fmu: Path) -> bool:
    """True if ``fmu`` is missing or older than any of its sources."""
    if not fmu.exists():
        return True
    built = fmu.stat().st_mtime
    return any(p.stat().st_mtime > built for p in _inputs())


def ensure_fmu(n_modes: int = 2) -> Path:
    """The default FMU for ``n_modes`` modes, built first if it is missing or stale.

    Concurrent callers (parallel tests, sweep workers) serialise on a lock file, so it is built once.
    """
    fmu = default_path(n_modes)
    if not is_stale(fmu):
        return fmu
    lock = fmu.with_name(f".{fmu.name}.lock")
    with open(lock, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        if is_stale(fmu):
            build_fmu(n_modes, fmu)
    return fmu


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(prog="slfm build-fmu", description=__doc__.splitlines()[0])
    parser.add_argument("--modes", type=int, default=2, help="number of flexible modes (default 2)")
    parser.add_argument("--out", type=Path, help="output FMU path (default fmus/SLFMPlant.fmu for 2 modes)")
    args = parser.parse_args(argv)
    try:
        path = build_fmu(args.modes, args.out)
    except (BuildError, ValueError) as exc:
        print(f"slfm build-fmu: error: {exc}", file=sys.stderr)
        return 2 if isinstance(exc, ValueError) else 1
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
