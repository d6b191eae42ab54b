"""Compile SLFMPlant.fmu from the C sources with the system C compiler.

Usage: ``python -m fmus.build [--modes N] [--fmi 2|3] [--out PATH]`` or ``slfm build-fmu``.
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
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import fmpy

from fmus import fmi_xml, quanser
from fmus import model_description as md
from fmus.beam import PlantParameters, preset

PACKAGE_DIR = Path(__file__).parent
CFLAGS = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]


class BuildError(RuntimeError):
    """The C compiler failed or is missing; the message carries its output."""


@dataclass(frozen=True)
class ModelSpec:
    """What the generic build needs to know of one model."""

    identifier: str
    source_files: tuple[str, ...]  # the physics
    header_files: tuple[str, ...]
    render: Callable[[str, int], str]  # modelDescription.xml for a GUID and an FMI version
    config: Callable[[str], str]  # model_config.h for a GUID
    label: str


def slfm_spec(n_modes: int = 2, params: PlantParameters | None = None) -> ModelSpec:
    """SLFMPlant with ``n_modes`` flexible modes (defaults: the paper preset)."""
    if not isinstance(n_modes, int) or n_modes < 1:
        raise ValueError(f"--modes must be an integer >= 1, got {n_modes!r}")
    params = params or preset("paper", n_modes)
    if params.n_modes != n_modes:
        raise ValueError(f"params have {params.n_modes} modes but n_modes = {n_modes}")
    return ModelSpec(
        md.MODEL_IDENTIFIER,
        md.SOURCE_FILES,
        md.HEADER_FILES,
        lambda g, v: md.render(params, g, v),
        lambda g: md.config_header(params, g),
        f"SLFMPlant with {n_modes} flexible modes",
    )


def quanser_spec(params: quanser.QuanserParameters | None = None) -> ModelSpec:
    """QuanserRFL (defaults: the literature values of the rig)."""
    params = params or quanser.QuanserParameters()
    return ModelSpec(
        quanser.MODEL_IDENTIFIER,
        quanser.SOURCE_FILES,
        quanser.HEADER_FILES,
        lambda g, v: quanser.render(params, g, v),
        lambda g: quanser.config_header(params, g),
        "Quanser Rotary Flexible Link, voltage input",
    )


BUILTINS = ("SLFMPlant", "QuanserRFL")


def default_path(n_modes: int = 2, model: str = "SLFMPlant", fmi_version: int = 2) -> Path:
    """Where a built-in FMU is written unless told otherwise (``_fmi3`` marks an FMI 3.0 build)."""
    name = model if model == "QuanserRFL" or n_modes == 2 else f"{model}_{n_modes}modes"
    return PACKAGE_DIR / (f"{name}_fmi3.fmu" if fmi_version == 3 else f"{name}.fmu")


def _inputs() -> list[Path]:
    """Files whose change makes a built FMU stale."""
    files = {*md.SOURCE_FILES, *md.HEADER_FILES, *quanser.SOURCE_FILES, *quanser.HEADER_FILES}
    files |= {*fmi_xml.GENERIC_HEADERS, *(f for v in fmi_xml.FMI_VERSIONS for f in fmi_xml.WRAPPER_SOURCES[v])}
    python = ("build.py", "model_description.py", "beam.py", "fmi_xml.py", "quanser.py")
    return [*(fmi_xml.SOURCE_DIR / f for f in sorted(files)), *(PACKAGE_DIR / f for f in python)]


def _build_description(spec: ModelSpec, source_files: Sequence[str]) -> str:
    files = "\n".join(f'      <SourceFile name="{f}"/>' for f in source_files)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="{spec.identifier}" description="{spec.label}">
    <SourceFileSet language="C99">
{files}
    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
"""


def compile_c(sources: Sequence[Path], out: Path, include: Sequence[Path] = (), shared: bool = True) -> Path:
    """Compile C sources into a shared library (or a program) with the project's flags; warnings are errors.

    Parameters
    ----------
    sources : sequence of Path
    out : Path
        The library or program to write.
    include : sequence of Path
        Extra header folders.
    shared : bool
        A shared library (``-fPIC -shared``), else a program.

    Raises
    ------
    BuildError
        No compiler (``$CC``, default ``cc``), or it failed; the message carries its output.
    """
    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        raise BuildError(f"C compiler {cc!r} not found; install gcc (apt-get install gcc) or set CC")
    flags = [arg for d in include for arg in ("-I", str(d))]
    kind = ["-fPIC", "-shared"] if shared else []
    cmd = [cc, *CFLAGS, *kind, *flags, *(str(f) for f in sources), "-o", str(out), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise BuildError(f"compiling {out.name} failed ({' '.join(cmd)}):\n{proc.stderr}")
    return out


def build_once(target: Path, stale: Callable[[], bool], build: Callable[[], object]) -> Path:
    """``build()`` unless ``target`` is up to date; concurrent callers (parallel tests, sweep workers)
    serialise on a lock file beside it, so it is built once.

    Parameters
    ----------
    target : Path
        What ``build`` writes.
    stale : callable
        True while ``target`` is missing or older than its sources (checked again under the lock).
    build : callable
        Writes ``target`` (atomically, so a reader never sees half of it).
    """
    if not stale():
        return target
    target.parent.mkdir(parents=True, exist_ok=True)
    with open(target.with_name(f".{target.name}.lock"), "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        if stale():
            build()
    return target


def build_model(spec: ModelSpec, out: Path, fmi_version: int = 2) -> Path:
    """Compile a model with the generic FMI wrapper and package it as an FMU (CS and ME).

    Parameters
    ----------
    spec : ModelSpec
    out : Path
        The FMU to write (atomically).
    fmi_version : {2, 3}
        FMI 2.0 or FMI 3.0: the same physics and instance logic behind either standard's API.

    Returns
    -------
    Path
    """
    if fmi_version not in fmi_xml.FMI_VERSIONS:
        raise ValueError(f"--fmi must be one of {', '.join(map(str, fmi_xml.FMI_VERSIONS))}, got {fmi_version!r}")
    source_files = fmi_xml.sources(spec.source_files, fmi_version)
    files = (*source_files, *spec.header_files, *fmi_xml.GENERIC_HEADERS)
    description = spec.render("{GUID}", fmi_version)
    guid = fmi_xml.guid_for(description, b"".join((fmi_xml.SOURCE_DIR / f).read_bytes() for f in files))
    fmi_include = Path(fmpy.__file__).parent / "c-code"
    with tempfile.TemporaryDirectory(prefix="slfm-fmu-") as tmp:
        root = Path(tmp)
        src = root / "sources"
        src.mkdir()
        for f in files:
            shutil.copy2(fmi_xml.SOURCE_DIR / f, src / f)
        for f in fmi_xml.FMI_HEADERS[fmi_version]:
            shutil.copy2(fmi_include / f, src / f)
        (src / "model_config.h").write_text(spec.config(guid))
        (src / "buildDescription.xml").write_text(_build_description(spec, source_files))
        (root / "modelDescription.xml").write_text(spec.render(guid, fmi_version))
        bindir = (
            root / "binaries" / (fmpy.platform_tuple if fmi_version == 3 else fmpy.platform)
        )  # x86_64-linux, linux64
        bindir.mkdir(parents=True)
        library = bindir / f"{spec.identifier}{fmpy.sharedLibraryExtension}"
        compile_c([src / f for f in source_files], library, include=[src])
        out.parent.mkdir(parents=True, exist_ok=True)
        partial = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
            for path in sorted(root.rglob("*")):
                if path.is_file():
                    zf.write(path, path.relative_to(root).as_posix())
        os.replace(partial, out)  # atomic: a reader never sees half an FMU
    return out


def build_fmu(
    n_modes: int = 2, out: Path | None = None, params: PlantParameters | None = None, fmi_version: int = 2
) -> Path:
    """Compile SLFMPlant with ``n_modes`` flexible modes (defaults: the paper preset) into ``out``."""
    spec = slfm_spec(n_modes, params)
    return build_model(spec, Path(out) if out else default_path(n_modes, fmi_version=fmi_version), fmi_version)


def is_stale(fmu: Path) -> bool:
    """True if ``fmu`` is missing or older than any of its sources."""
    if not fmu.exists():
        return True
    built = fmu.stat().st_mtime
    return any(p.stat().st_mtime > built for p in _inputs())


def ensure_builtin(model: str = "SLFMPlant", n_modes: int = 2, fmi_version: int = 2) -> Path:
    """A built-in FMU at its default path, built first (once, see :func:`build_once`) if missing or stale."""
    if model not in BUILTINS:
        raise ValueError(f"unknown built-in model {model!r}: expected one of {', '.join(BUILTINS)}")
    fmu = default_path(n_modes, model, fmi_version)
    spec = quanser_spec if model == "QuanserRFL" else lambda: slfm_spec(n_modes)
    return build_once(fmu, lambda: is_stale(fmu), lambda: build_model(spec(), fmu, fmi_version))


def ensure_fmu(n_modes: int = 2) -> Path:
    """The default SLFMPlant FMU for ``n_modes`` modes, built first if it is missing or stale."""
    return ensure_builtin("SLFMPlant", n_modes)


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(prog="slfm build-fmu", description=__doc__.splitlines()[0])
    parser.add_argument("--model", choices=BUILTINS, default="SLFMPlant", help="which plant (default SLFMPlant)")
    parser.add_argument("--modes", type=int, default=2, help="SLFMPlant: number of flexible modes (default 2)")
    parser.add_argument("--fmi", type=int, choices=fmi_xml.FMI_VERSIONS, default=2, help="FMI version (default 2)")
    parser.add_argument("--out", type=Path, help="output FMU path (default fmus/<model>[_fmi3].fmu)")
    args = parser.parse_args(argv)
    try:
        if args.model == "QuanserRFL":
            path = build_model(quanser_spec(), args.out or default_path(2, "QuanserRFL", args.fmi), args.fmi)
        else:
            path = build_fmu(args.modes, args.out, fmi_version=args.fmi)
    except (BuildError, ValueError) as exc:
        print(f"slfm build-fmu: error: {exc}", file=sys.stderr)
        return 2 if isinstance(exc, ValueError) else 1
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
