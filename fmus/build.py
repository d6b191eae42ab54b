"""Compile the built-in FMUs (the plants SLFMPlant, QuanserRFL and the compiled laws of fmus.compiled) from C.

Usage: ``slfm build-fmu [--model M] [--modes N] [--fmi 2|3] [--sample SECONDS] [--out PATH]`` (default: ``<model>.fmu``
in the current folder). Scenarios and the Python API get the same FMUs through
:func:`ensure_builtin`, which builds each one once into the per-user cache
(:mod:`orchestrator.native`) keyed by everything that goes into it. Each FMU carries its sources
(FMI 2.0: listed in the model description; FMI 3.0: in sources/buildDescription.xml), so other
tools can rebuild it elsewhere.
"""

from __future__ import annotations

import argparse
import functools
import sys
import tempfile
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import fmpy

from fmus import compiled, fmi_xml, quanser
from fmus import model_description as md
from fmus.beam import PlantParameters
from fmus.presets import preset
from orchestrator import files, native
from orchestrator.errors import BuildError, CompilerNotFoundError, WriteError

# Only the FMI entry points leave the shared library: two of our FMUs in one host that loads with
# RTLD_GLOBAL must not bind each other's internal functions. The plants link no library (their
# physics needs no libm): the binary FMPy rebuilds from the embedded sources, which links none,
# loads anywhere. The compiled laws need pow, tanh and exp: they link libm.
FMU_FLAGS = ("-fvisibility=hidden",)


@dataclass(frozen=True)
class ModelSpec:
    """What the generic build needs to know of one model."""

    identifier: str
    source_files: tuple[str, ...]  # the physics
    header_files: tuple[str, ...]
    render: Callable[[str, int], str]  # modelDescription.xml for a GUID and an FMI version
    config: Callable[[str], str]  # model_config.h for a GUID
    label: str
    cache_name: str  # what the cached build is called (model, modes)
    libraries: tuple[str, ...] = ()


def slfm_spec(n_modes: int = 2, params: PlantParameters | None = None) -> ModelSpec:
    """SLFMPlant with ``n_modes`` flexible modes (defaults: the paper preset)."""
    if not isinstance(n_modes, int) or isinstance(n_modes, bool) or n_modes < 1:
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
        f"SLFMPlant-{n_modes}m",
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
        "QuanserRFL",
    )


def compiled_spec(name: str, sample: float | None = None) -> ModelSpec:
    """A compiled law of fmus.compiled (its parameters' start values: the twin's defaults); with
    ``sample``, its sampled FMI 3.0 build: the law runs at the ticks of an input clock of that interval."""
    law = compiled.law(name)
    if sample is not None:
        compiled.sample_clock(name, sample)  # a bad interval is refused before anything is built
    return ModelSpec(
        name,
        (law.source, *compiled.SHARED_SOURCES),
        compiled.SHARED_HEADERS,
        lambda g, v: compiled.render(name, g, v, sample),
        lambda g: compiled.config_header(name, g, sample),
        law.label,
        name if sample is None else f"{name}-sample{sample!r}",
        ("m",),
    )


BUILTINS = ("SLFMPlant", "QuanserRFL", *compiled.LAWS)


def _spec(model: str, n_modes: int) -> ModelSpec:
    if model not in BUILTINS:
        raise ValueError(f"unknown built-in model {model!r}: expected one of {', '.join(BUILTINS)}")
    if model in compiled.LAWS:
        return compiled_spec(model)
    return quanser_spec() if model == "QuanserRFL" else slfm_spec(n_modes)


def _build_description(spec: ModelSpec, source_files: Sequence[str]) -> str:
    listed = "\n".join(f'      <SourceFile name="{f}"/>' for f in source_files)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="{spec.identifier}" description="{spec.label}">
    <SourceFileSet language="C99">
{listed}
    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
"""


def _fmi_headers() -> Path:
    return Path(fmpy.__file__).parent / "c-code"


def _package(spec: ModelSpec, fmi_version: int) -> tuple[dict[str, bytes], str]:
    """Every file of the FMU but its binary, and the model identifier; the GUID derives from them."""
    if fmi_version not in fmi_xml.FMI_VERSIONS:
        raise ValueError(f"--fmi must be one of {', '.join(map(str, fmi_xml.FMI_VERSIONS))}, got {fmi_version!r}")
    source_files = fmi_xml.sources(spec.source_files, fmi_version)
    names = (*source_files, *spec.header_files, *fmi_xml.GENERIC_HEADERS)
    sources = {f"sources/{f}": (fmi_xml.SOURCE_DIR / f).read_bytes() for f in names}
    for f in fmi_xml.FMI_HEADERS[fmi_version]:
        sources[f"sources/{f}"] = (_fmi_headers() / f).read_bytes()
    guid = fmi_xml.guid_for(spec.render("{GUID}", fmi_version), b"".join(sources.values()))
    sources["sources/model_config.h"] = spec.config(guid).encode()
    if fmi_version == 3:  # FMI 2.0 lists its sources in the model description itself
        sources["sources/buildDescription.xml"] = _build_description(spec, source_files).encode()
    sources["modelDescription.xml"] = spec.render(guid, fmi_version).encode()
    return sources, ",".join(source_files)


def build_model(spec: ModelSpec, out: Path, fmi_version: int = 2) -> Path:
    """Compile a model with the generic FMI wrapper and package it as an FMU (CS and ME).

    Parameters
    ----------
    spec : ModelSpec
    out : Path
        The FMU to write (atomically: a reader never sees half of it).
    fmi_version : {2, 3}
        FMI 2.0 or FMI 3.0: the same physics and instance logic behind either standard's API.

    Returns
    -------
    Path
    """
    contents, source_list = _package(spec, fmi_version)
    with tempfile.TemporaryDirectory(prefix="slfm-fmu-") as tmp:
        root = Path(tmp)
        for name, data in contents.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_bytes(data)
        bindir = root / "binaries" / (fmpy.platform_tuple if fmi_version == 3 else fmpy.platform)
        bindir.mkdir(parents=True)
        library = bindir / f"{spec.identifier}{fmpy.sharedLibraryExtension}"
        sources = [root / "sources" / f for f in source_list.split(",")]
        native.compile_c(sources, library, include=[root / "sources"], flags=FMU_FLAGS, libraries=spec.libraries)
        files.make_folder(out.parent)
        with files.replacing(out) as partial:
            with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
                for path in sorted(root.rglob("*")):
                    if path.is_file():  # a fixed date: the same inputs give the same bytes
                        info = zipfile.ZipInfo(path.relative_to(root).as_posix(), date_time=(1980, 1, 1, 0, 0, 0))
                        info.external_attr = 0o644 << 16
                        zf.writestr(info, path.read_bytes(), zipfile.ZIP_DEFLATED)
    return out


def cache_key(spec: ModelSpec, fmi_version: int) -> tuple[str, str]:
    """(name, digest) of a model's cached build: everything that goes into the FMU but the binary."""
    contents, _ = _package(spec, fmi_version)
    parts = [name.encode() + b"\0" + data for name, data in sorted(contents.items())]
    return f"{spec.cache_name}-fmi{fmi_version}", native.digest(*parts, " ".join((*FMU_FLAGS, *spec.libraries)))


def ensure_builtin(model: str = "SLFMPlant", n_modes: int = 2, fmi_version: int = 2) -> Path:
    """A built-in FMU from the per-user cache, built there first if missing or damaged.

    Parameters
    ----------
    model : str
        One of BUILTINS.
    n_modes : int
        SLFMPlant: number of flexible modes.
    fmi_version : {2, 3}

    Returns
    -------
    Path
    """
    spec, name, key = _builtin_key(model, n_modes, fmi_version)
    return native.cached(name, key, ".fmu", lambda path: build_model(spec, path, fmi_version))


def ensure_sampled(model: str, interval: float) -> Path:
    """A compiled law's sampled FMI 3.0 build (an input clock ``sample`` of ``interval`` seconds)
    from the per-user cache, built there first if missing or damaged.

    Raises
    ------
    ValueError
        ``model`` is not a compiled law, or ``interval`` is not a finite number of seconds > 0.
    """
    spec = compiled_spec(model, interval)
    name, key = cache_key(spec, 3)
    return native.cached(name, key, ".fmu", lambda path: build_model(spec, path, 3))


@functools.lru_cache(maxsize=32)
def _builtin_key(model: str, n_modes: int, fmi_version: int) -> tuple[ModelSpec, str, str]:
    """A built-in model's spec and cache key, derived once per process (each run of a sweep asks)."""
    spec = _spec(model, n_modes)
    return (spec, *cache_key(spec, fmi_version))


def ensure_fmu(n_modes: int = 2) -> Path:
    """The default SLFMPlant FMU (FMI 2.0) for ``n_modes`` modes, from the cache."""
    return ensure_builtin("SLFMPlant", n_modes)


def build_fmu(
    n_modes: int = 2, out: Path | None = None, params: PlantParameters | None = None, fmi_version: int = 2
) -> Path:
    """Compile SLFMPlant with ``n_modes`` flexible modes (defaults: the paper preset) into ``out``."""
    suffix = "_fmi3" if fmi_version == 3 else ""
    name = "SLFMPlant" if n_modes == 2 else f"SLFMPlant_{n_modes}modes"
    return build_model(slfm_spec(n_modes, params), Path(out or f"{name}{suffix}.fmu"), fmi_version)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``slfm build-fmu``."""
    parser.add_argument(
        "--model", choices=BUILTINS, default="SLFMPlant", help="which plant or compiled law (default SLFMPlant)"
    )
    parser.add_argument("--modes", type=int, default=2, help="SLFMPlant: number of flexible modes (default 2)")
    parser.add_argument("--fmi", type=int, choices=fmi_xml.FMI_VERSIONS, default=2, help="FMI version (default 2)")
    parser.add_argument("--out", type=Path, help="output FMU path (default <model>[_fmi3].fmu in this folder)")
    parser.add_argument(
        "--sample",
        type=float,
        metavar="SECONDS",
        help="a compiled law, FMI 3.0: the law runs at the ticks of an input clock 'sample' of this interval",
    )


def run(args: argparse.Namespace) -> int:
    """``slfm build-fmu`` with parsed arguments; returns the exit code."""
    try:
        if args.sample is not None and args.model not in compiled.LAWS:
            raise ValueError(f"--sample is for a compiled law ({', '.join(compiled.LAWS)}), not {args.model}")
        if args.model != "SLFMPlant":
            out = args.out or Path(f"{args.model}{'_fmi3' if args.fmi == 3 else ''}.fmu")
            spec = compiled_spec(args.model, args.sample) if args.sample is not None else _spec(args.model, args.modes)
            path = build_model(spec, out, args.fmi)
        else:
            path = build_fmu(args.modes, args.out, fmi_version=args.fmi)
    except (CompilerNotFoundError, ValueError) as exc:
        print(f"slfm build-fmu: error: {exc}", file=sys.stderr)
        return 2
    except BuildError as exc:
        print(f"slfm build-fmu: error: {exc}", file=sys.stderr)
        return 1
    except WriteError as exc:
        print(f"slfm build-fmu: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"slfm build-fmu: cannot write {args.out}: {files.reason(exc)}", file=sys.stderr)
        return 1
    print(path)
    return 0


def main(argv: list[str] | None = None) -> int:
    """``python -m fmus.build``; returns the exit code."""
    parser = argparse.ArgumentParser(prog="slfm build-fmu", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
