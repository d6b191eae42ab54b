"""slfm as an installed package: a wheel that works outside the checkout and writes nothing into
itself, native builds in a per-user cache shared by every environment, no compiler needed to
validate, bundled scenarios by name."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from orchestrator import native
from orchestrator.cli import main
from orchestrator.errors import CacheError

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("orchestrator", "fmus", "controllers", "scenarios")
BUNDLED = sorted(p.stem for p in (ROOT / "scenarios").glob("*.yaml"))


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(ROOT)],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    return next(out.glob("slfm_cosim-*.whl"))


def _venv(path: Path, wheel: Path) -> Path:
    """A fresh virtualenv with the wheel installed (not editable).

    Its dependencies come from this environment's site-packages, added as plain path entries: the
    .pth files there (this checkout's editable install) are not processed, so nothing of the
    checkout is importable from the new environment.
    """
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(path)], check=True)
    python = path / "bin" / "python"
    deps = {sysconfig.get_path("purelib"), sysconfig.get_path("platlib")}
    (_site(python) / "_dependencies.pth").write_text("\n".join(sorted(deps)) + "\n")
    proc = subprocess.run(  # without PYTHONPATH: a checkout on it (its egg-info) would pass for the installed wheel
        [sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps", str(wheel)],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": ""},
    )
    assert proc.returncode == 0, proc.stderr
    return python


def _site(python: Path) -> Path:
    out = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], capture_output=True, text=True
    )
    return Path(out.stdout.strip())


def _files(site: Path) -> dict[str, int]:
    return {
        str(p.relative_to(site)): p.stat().st_size for pkg in PACKAGES for p in (site / pkg).rglob("*") if p.is_file()
    }


def _slfm(python: Path, cwd: Path, cache: Path, *args: str, **env: str) -> subprocess.CompletedProcess:
    environment = {**os.environ, "SLFM_CACHE_DIR": str(cache), "PYTHONPATH": "", **env}
    return subprocess.run(
        [str(python), "-m", "orchestrator", *args], capture_output=True, text=True, cwd=cwd, env=environment
    )


@pytest.mark.slow
def test_the_wheel_holds_every_package_and_its_data(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    for init in ROOT.glob("**/__init__.py"):
        rel = init.relative_to(ROOT)
        if rel.parts[0] in PACKAGES:
            assert rel.as_posix() in names, f"{rel} is missing from the wheel"
    sources = {"fmus/src/slfm_plant.c", "fmus/src/fmu_instance.h", "orchestrator/results/csv_sink.c"}
    assert sources | {"orchestrator/slaves/fmu/fast_calls.c", "orchestrator/engine/native_loop.c"} <= set(names)
    assert {f"scenarios/{n}.yaml" for n in BUNDLED} <= set(names)
    assert not any(n.endswith((".fmu", ".so", ".pyc")) for n in names)
    entry_points = next(n for n in names if n.endswith("entry_points.txt"))
    text = zipfile.ZipFile(wheel).read(entry_points).decode()
    assert "[slfm.plugins]" in text and "fmus.plugin:register" in text and "slfm = orchestrator.cli:main" in text
    assert "[slfm.commands]" in text and "build-fmu = fmus.plugin:register" in text  # --help lists it unloaded
    assert any(n.endswith("licenses/LICENSE") for n in names)


@pytest.mark.slow
def test_an_installed_wheel_runs_from_any_folder_and_never_writes_into_itself(wheel, tmp_path):
    python = _venv(tmp_path / "venv", wheel)
    site = _site(python)
    before = _files(site)
    work, cache = tmp_path / "elsewhere", tmp_path / "cache"
    work.mkdir()
    where = subprocess.run(
        [str(python), "-c", "import orchestrator, fmus; print(orchestrator.__file__, fmus.__file__)"],
        capture_output=True,
        text=True,
        cwd=work,
        env={**os.environ, "PYTHONPATH": ""},
    )
    assert where.returncode == 0 and all(p.startswith(str(site)) for p in where.stdout.split()), where.stderr

    proc = _slfm(python, work, cache, "--version")
    assert proc.returncode == 0 and proc.stdout.strip() == "slfm 0.1.0"
    proc = _slfm(python, work, cache, "--help")  # the installed metadata names build-fmu: no plugin loaded
    assert (
        proc.returncode == 0
        and "build-fmu" in proc.stdout
        and "a plugin's command (fmus.plugin:register)" in proc.stdout
    )
    proc = _slfm(python, work, cache, "run", "paper_regulation", "--out", "out", "--no-plots", "--quiet")
    assert proc.returncode == 0, proc.stderr
    tip = json.loads((work / "out" / "metrics.json").read_text())["variants"]["main"]["tip"]
    assert round(tip["settling_time"], 2) == 2.64 and round(tip["ise"], 4) == 0.6664  # as docs/results.md
    listed = _slfm(python, work, cache, "scenarios").stdout.split("\n")
    assert sorted(line.split()[0] for line in listed if line) == BUNDLED
    for name in BUNDLED:
        proc = _slfm(python, work, cache, "validate", name)
        assert proc.returncode == 0, proc.stderr
    proc = _slfm(python, work, cache, "hil-emulator", "--help")
    assert proc.returncode == 0 and "--plant" in proc.stdout
    proc = _slfm(
        python, work, cache, "run", "hil_loopback", "--out", "hil", "--no-plots", "--quiet", "--set", "time.stop=0.3",
        "--set", "slaves.plant.hil.watchdog.misses=500", "--set", "slaves.plant.hil.watchdog.timeout=1.0",
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert json.loads((work / "hil" / "metrics.json").read_text())["variants"]["main"]["hil"]["received"] > 100
    assert _files(site) == before  # nothing written into the installed package
    assert sorted(p.suffix for p in cache.glob("SLFMPlant-*")) == [".fmu", ".sha256"]


@pytest.mark.slow
def test_two_environments_of_a_user_share_one_build(wheel, tmp_path):
    cache = tmp_path / "cache"
    logs = []
    for env in ("a", "b"):
        python = _venv(tmp_path / env, wheel)
        work = tmp_path / f"work-{env}"
        work.mkdir()
        proc = _slfm(
            python,
            work,
            cache,
            "run",
            "paper_regulation",
            "--out",
            "out",
            "--no-plots",
            "--quiet",
            "--set",
            "time.stop=0.1",
        )
        assert proc.returncode == 0, proc.stderr
        logs.append((work / "out" / "run.log").read_text())
    assert "compiled SLFMPlant-2m-fmi2" in logs[0]
    assert "compiled" not in logs[1].replace("compiled nothing", "")
    assert "using cached SLFMPlant-2m-fmi2" in logs[1] and "(compiled nothing)" in logs[1]
    assert len(list(cache.glob("SLFMPlant-*.fmu"))) == 1


def _no_compiler(cache: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "CC"}
    return {**env, "PATH": "/nonexistent", "SLFM_CACHE_DIR": str(cache)}


@pytest.mark.slow
def test_every_bundled_scenario_validates_without_a_compiler(tmp_path):
    env = _no_compiler(tmp_path / "empty-cache")
    for name in BUNDLED:
        proc = subprocess.run(
            [sys.executable, "-m", "orchestrator", "validate", name], capture_output=True, text=True, env=env
        )
        assert proc.returncode == 0, proc.stderr
    proc = subprocess.run(
        [sys.executable, "-m", "orchestrator", "info", "paper_regulation"], capture_output=True, text=True, env=env
    )
    assert proc.returncode == 0 and "evaluation order: controller -> plant -> observer -> theta_d" in proc.stdout
    # nothing was built: the only entries are the beam's solved modes (tests/test_beam.py)
    cache = tmp_path / "empty-cache"
    assert [p.name for p in cache.iterdir() if not p.name.startswith("beam-modes-")] == []
    assert [p.suffix for p in cache.iterdir()] == [".json"] * len(list(cache.iterdir()))


@pytest.mark.slow
def test_a_run_that_needs_a_compiler_and_has_none_says_so_in_one_line(tmp_path):
    env = _no_compiler(tmp_path / "empty-cache")
    proc = subprocess.run(
        [sys.executable, "-m", "orchestrator", "run", "paper_regulation", "--out", str(tmp_path / "o"), "--no-plots"],
        capture_output=True,
        text=True,
        env=env,
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert (
        "needs a C compiler, and 'cc' is not on PATH: install a C compiler (Debian/Ubuntu: apt-get install gcc"
        in lines[0]
    )


def test_a_cached_build_is_used_without_a_compiler(tmp_path, monkeypatch):
    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path))
    from fmus.build import ensure_builtin

    built = ensure_builtin("SLFMPlant", 1)
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("CC", raising=False)
    assert ensure_builtin("SLFMPlant", 1) == built


@pytest.mark.slow
def test_a_damaged_cached_fmu_is_detected_and_rebuilt(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path))
    from fmus.build import ensure_builtin

    fmu = ensure_builtin("SLFMPlant", 1)
    good = fmu.read_bytes()
    fmu.write_bytes(good[: len(good) // 2])  # a truncated zip
    caplog.set_level("INFO", logger="slfm")
    assert ensure_builtin("SLFMPlant", 1) == fmu
    assert fmu.read_bytes() == good
    assert "does not match its checksum: rebuilding" in caplog.text
    fmu.with_name(fmu.name + ".sha256").write_text("0" * 64)  # a wrong checksum: rebuilt too
    ensure_builtin("SLFMPlant", 1)
    assert zipfile.ZipFile(fmu).testzip() is None


def test_the_cache_key_follows_the_inputs(tmp_path, monkeypatch):
    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path))
    from fmus import build, fmi_xml

    first = build.cache_key(build.slfm_spec(1), 2)
    assert build.cache_key(build.slfm_spec(1), 3) != first and build.cache_key(build.slfm_spec(2), 2) != first
    sources = tmp_path / "src"
    sources.mkdir()
    for f in fmi_xml.SOURCE_DIR.iterdir():
        (sources / f.name).write_bytes(f.read_bytes())
    (sources / "slfm_plant.c").write_text((sources / "slfm_plant.c").read_text() + "\n/* changed */\n")
    monkeypatch.setattr(fmi_xml, "SOURCE_DIR", sources)
    assert build.cache_key(build.slfm_spec(1), 2) != first


@pytest.mark.slow
def test_concurrent_builders_compile_once(tmp_path):
    script = (
        "import logging, sys; logging.basicConfig(level=logging.INFO, stream=sys.stdout, format='%(message)s');"
        "from fmus.build import ensure_builtin; print('path', ensure_builtin('SLFMPlant', 3))"
    )
    env = {**os.environ, "SLFM_CACHE_DIR": str(tmp_path)}
    procs = [
        subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=env) for _ in range(4)
    ]
    outs = [p.communicate()[0] for p in procs]
    assert all(p.returncode == 0 for p in procs)
    assert len({line for out in outs for line in out.splitlines() if line.startswith("path")}) == 1
    assert sum(out.count("compiled SLFMPlant-3m") for out in outs) == 1
    assert len(list(tmp_path.glob("SLFMPlant-3m-*.fmu"))) == 1 and not list(tmp_path.glob(".*.tmp"))


def test_an_unusable_cache_is_a_named_error_with_exit_1(tmp_path, monkeypatch, capsys):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("SLFM_CACHE_DIR", str(blocker / "cache"))
    with pytest.raises(CacheError, match=rf"cannot use the build cache {blocker}/cache: Not a directory; "):
        native.cached("thing", "0123456789ab", "", lambda p: p.write_text("x"))
    code = main(["run", "paper_regulation", "--out", str(tmp_path / "o"), "--no-plots", "--quiet"])
    err = capsys.readouterr().err
    assert code == 1 and "Traceback" not in err
    assert f"slfm run: cannot use the build cache {blocker}/cache: Not a directory" in err


def test_a_full_disk_while_caching_says_so(tmp_path, monkeypatch):
    monkeypatch.setenv("SLFM_CACHE_DIR", str(tmp_path))

    def full(path: Path) -> None:
        raise OSError(28, "No space left on device")

    with pytest.raises(CacheError, match=r"No space left on device \(the disk is full\)"):
        native.cached("thing", "0123456789ab", "", full)
    assert list(tmp_path.iterdir()) == [tmp_path / f".thing-0123456789ab-{native.find_compiler().digest}.lock"]


def test_bundled_scenarios_by_name_and_a_path_wins_over_a_name(tmp_path, monkeypatch, capsys):
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    assert "paper_regulation" in out and "Observer-based fixed-time nested SMC" in out
    assert main(["scenarios", "--copy", str(tmp_path / "mine")]) == 0
    copied = sorted(p.name for p in (tmp_path / "mine").iterdir())
    assert [f"{n}.yaml" for n in BUNDLED] == [c for c in copied if c.endswith(".yaml")]
    monkeypatch.chdir(tmp_path / "mine")
    (tmp_path / "mine" / "paper_regulation.yaml").write_text(
        (tmp_path / "mine" / "paper_regulation.yaml").read_text().replace("name: paper_regulation", "name: my_copy")
    )
    assert main(["validate", "paper_regulation.yaml"]) == 0  # the local file, not the bundled one
    assert str(tmp_path / "mine") in capsys.readouterr().out
    monkeypatch.chdir(tmp_path)
    assert main(["validate", "paper_regulation"]) == 0  # no such file here: the bundled one
    assert str(ROOT / "scenarios" / "paper_regulation.yaml") in capsys.readouterr().out
    assert main(["validate", "no_such_scenario"]) == 2
    err = capsys.readouterr().err
    assert "cannot read scenario file 'no_such_scenario': no such file, and no bundled scenario of that name" in err


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0 and capsys.readouterr().out.strip() == "slfm 0.1.0"
