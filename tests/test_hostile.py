"""Hostile and broken input, faults of the machine, signals and leaks: a named error and the right exit
code, never a traceback, a hang, a silent wrong result, an orphan or a file written where it must not be.

tests/broken/ holds the scenario files that validation refuses; this file covers what needs a run, a
process, a socket or a file system: slaves that break their contract, archives that point outside,
outputs that cannot be written, signals, leaks and the HIL link under attack.
"""

from __future__ import annotations

import json
import os
import re
import resource
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import threading
import time
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest
from native_fmus import build

from orchestrator.cli import main
from orchestrator.engine.slave import Variable
from orchestrator.errors import FMUDescriptionError, SimulationError
from orchestrator.results.recorder import read_csv
from orchestrator.slaves.fmu import archive
from orchestrator.slaves.hil import protocol as pr
from orchestrator.slaves.hil.bridge import RESYNC, HILSlave

ROOT = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).parent
ENV = {**os.environ, "PYTHONPATH": f"{TESTS}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}

LOOP = """
time: {{stop: {stop}, step: 0.001}}
slaves:
  plant: {{type: fmu, fmu: "builtin:SLFMPlant"}}
  s: {{type: python, class: "hostile_slaves:{cls}", parameters: {{{params}}}}}
signals:
  torque: {{type: step, time: 0.01, after: 0.02}}
connections:
  - torque -> plant.tau
  - plant.theta_t -> s.u
"""


def write(folder: Path, text: str, name: str = "scenario.yaml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def loop(folder: Path, cls: str, params: str = "", stop: float = 0.2) -> Path:
    return write(folder, LOOP.format(stop=stop, cls=cls, params=params))


def run(scenario: Path, out: Path, *extra: str) -> int:
    return main(["run", str(scenario), "--out", str(out), "--no-plots", "--quiet", *extra])


def slfm(*args: str, timeout: float = 60, **kw) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "orchestrator", *args], capture_output=True, text=True, env=ENV, timeout=timeout, **kw
    )


def status(out: Path) -> dict:
    return json.loads((out / "metrics.json").read_text())["variants"]["main"]["run"]


@pytest.fixture(scope="module")
def typed2(tmp_path_factory) -> Path:
    return build("Typed2", tmp_path_factory.mktemp("typed2"))


# ---------------------------------------------------------------- the Python-slave contract
@pytest.mark.parametrize(
    ("kind", "message"),
    [
        ("one", r"slave s failed at t = 0\.05 s: returned 1 output values for 2 \(y, z\)"),
        ("three", r"slave s failed at t = 0\.05 s: returned 3 output values for 2 \(y, z\)"),
        ("text", r"slave s\.z failed at t = 0\.05 s: output is 'high', expected a number"),
        ("none", r"slave s\.z failed at t = 0\.05 s: output is None, expected a number"),
        ("scalar", r"slave s failed at t = 0\.05 s: returned 5\.0 instead of a list of outputs"),
    ],
)
def test_outputs_that_break_the_contract_are_named_and_the_rows_before_are_kept(tmp_path, capsys, kind, message):
    out = tmp_path / "out"
    assert run(loop(tmp_path, "Outputs", f"kind: {kind}"), out) == 1
    err = capsys.readouterr().err
    assert re.search(message, err), err
    assert "Traceback" not in err
    _, rows = read_csv(out / "results.csv")
    assert rows.shape[0] == 50 and np.allclose(np.diff(rows[:, 0]), 0.001)  # t = 0 .. 0.049, none shifted
    assert status(out)["status"] == "failed"


def test_finite_outputs_whose_sum_overflows_are_no_error(tmp_path, capsys):
    out = tmp_path / "out"
    assert run(loop(tmp_path, "Outputs", "kind: huge"), out) == 0, capsys.readouterr().err
    names, rows = read_csv(out / "results.csv")
    assert rows[-1, names.index("s.z")] == 1e308


@pytest.mark.parametrize(
    ("cls", "params", "message"),
    [
        ("Fails", "stage: configure", r"slave s failed at t = 0 s: setup failed: ValueError: configure: bad gains"),
        ("Fails", "stage: initialize", r"slave s failed at t = 0 s: setup failed: ValueError: initialize: no state"),
        ("Fails", "stage: output", r"slave s failed at t = 0\.05 s: ValueError: output: lost"),
        ("Fails", "stage: update", r"slave s failed at t = 0\.05 s: ValueError: update: diverged"),
        ("Fails", "stage: helper", r"slave s failed at t = 0\.05 s: ArithmeticError: the helper gave up at 0\.05"),
        ("FailsToConstruct", "", r"slave s failed at t = 0 s: cannot be created: RuntimeError: no hardware attached"),
        ("FailsToBind", "", r"slave s failed at t = 0 s: bind failed: KeyError: 'port map'"),
    ],
)
def test_an_exception_anywhere_in_a_slaves_life_names_the_slave(tmp_path, capsys, cls, params, message):
    out = tmp_path / "out"
    assert run(loop(tmp_path, cls, params), out) == 1
    err = capsys.readouterr().err
    assert re.search(message, err), err
    assert "Traceback" not in err and "orchestrator failed" not in err
    run_status = status(out)
    assert run_status["status"] == "failed" and re.search(message, run_status["error"])


# ---------------------------------------------------------------- class strings
@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("def broken(:\n", r"cannot import module 'mod_\w+': .*mod_\w+\.py:1: syntax error: "),
        ("raise RuntimeError('no licence server')\n", r"importing it raised RuntimeError: no licence server"),
        ("import sys\nsys.exit(3)\n", r"importing it raised SystemExit: 3"),
        (
            "import no_such_dependency_xyz\n",
            r"cannot import module 'mod_\w+': No module named 'no_such_dependency_xyz'",
        ),
    ],
)
def test_a_module_that_cannot_be_imported_is_named_with_the_class_string(
    tmp_path, capsys, monkeypatch, source, message
):
    module = f"mod_{tmp_path.name.replace('-', '_')}"
    (tmp_path / f"{module}.py").write_text(source)
    monkeypatch.syspath_prepend(str(tmp_path))
    scenario = write(
        tmp_path, f"time: {{stop: 1.0, step: 0.001}}\nslaves:\n  c: {{type: python, class: '{module}:C'}}\n"
    )
    assert main(["validate", str(scenario)]) == 2
    err = capsys.readouterr().err
    assert f"{scenario}:3: slaves.c.class: " in err and re.search(message, err), err


def test_no_module_is_imported_with_no_import(tmp_path, capsys, monkeypatch):
    (tmp_path / "mod_sentinel.py").write_text(f"open({str(tmp_path / 'imported')!r}, 'w').close()\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    scenario = write(
        tmp_path, "time: {stop: 1.0, step: 0.001}\nslaves:\n  c: {type: python, class: 'mod_sentinel:C'}\n"
    )
    assert main(["validate", "--no-import", str(scenario)]) == 0
    assert "the classes of c were checked by their form only" in capsys.readouterr().out
    assert not (tmp_path / "imported").exists()
    assert main(["validate", str(scenario)]) == 2  # importing it runs its code, as a script would
    assert (tmp_path / "imported").exists()


def test_a_megabyte_class_string_is_not_echoed_whole(tmp_path, capsys):
    scenario = write(
        tmp_path, "time: {stop: 1.0, step: 0.001}\nslaves:\n  c: {type: python, class: '" + "a" * (1 << 20) + ":X'}\n"
    )
    assert main(["validate", str(scenario)]) == 2
    err = capsys.readouterr().err
    assert len(err) < 2000 and "…" in err and "slaves.c.class: cannot import module 'aaaa" in err


# ---------------------------------------------------------------- sizes and counts
def test_a_mapping_of_more_than_ten_thousand_keys_is_refused(tmp_path, capsys):
    scenario = write(
        tmp_path, "time: {stop: 1.0, step: 0.001}\nslaves:\n  c:\n" + "".join(f"    k{i}: 1\n" for i in range(10_001))
    )
    assert main(["validate", str(scenario)]) == 2
    assert f"{scenario}:4: a mapping of 10001 keys; at most 10000" in capsys.readouterr().err


def test_thousands_of_problems_are_counted_and_the_first_hundred_shown(tmp_path, capsys):
    body = "".join(f"  p{i}: {{type: python, class: 'controllers.pd:JointPD', junk{i}: 1}}\n" for i in range(3000))
    scenario = write(tmp_path, "time: {stop: 1.0, step: 0.001}\nslaves:\n" + body + "colour: blue\n")
    assert main(["validate", str(scenario)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("slfm validate: 3001 problems in scenario:")
    assert "… and 2901 more (the first 100 are shown)" in err and err.count(f"{scenario}:") == 100


def test_a_400_digit_integer_through_set_is_refused(capsys):
    assert main(["validate", "paper_regulation", "--set", "time.stop=" + "9" * 400]) == 2
    assert "--set: time.stop: an integer of 400 digits; at most 64" in capsys.readouterr().err


def test_raising_a_limit_lets_a_long_run_validate(capsys):
    assert main(["validate", "paper_regulation", "--set", "time.stop=1.0e6"]) == 2
    err = capsys.readouterr().err
    assert "1e+09 steps" in err and "--set limits.max_steps=1e+09" in err
    assert (
        main(
            [
                "validate",
                "paper_regulation",
                "--set",
                "time.stop=1.0e6",
                "--set",
                "limits.max_steps=1e9",
                "--set",
                "record.decimation=1000",
            ]
        )
        == 0
    )


@pytest.mark.slow
@pytest.mark.parametrize("where", ["scenario", "extends", "table", "parameter set"])
def test_a_named_pipe_is_refused_not_read(tmp_path, where):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    texts = {
        "scenario": None,
        "extends": "extends: pipe\n",
        "table": 'time: {stop: 1.0, step: 0.001}\nslaves:\n  plant: {type: fmu, fmu: "builtin:SLFMPlant"}\n'
        "signals:\n  sp: {type: table, file: pipe}\n",
        "parameter set": "time: {stop: 1.0, step: 0.001}\nslaves:\n"
        '  plant: {type: fmu, fmu: "builtin:SLFMPlant", parameters_from: pipe}\n',
    }
    target = fifo if texts[where] is None else write(tmp_path, texts[where])
    proc = slfm("validate", str(target), timeout=30)  # a blocking read would hang until the timeout
    assert proc.returncode == 2, proc.stderr
    assert "pipe: not a regular file (a folder, pipe or device)" in proc.stderr and "Traceback" not in proc.stderr


def test_an_empty_scenario_argument_is_refused(capsys):
    assert main(["validate", ""]) == 2
    assert "found an empty argument" in capsys.readouterr().err


# ---------------------------------------------------------------- FMU archives
def _evil(typed2: Path, folder: Path, name: str, add) -> Path:
    path = folder / f"{name}.fmu"
    with zipfile.ZipFile(typed2) as src, zipfile.ZipFile(path, "w") as dst, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # zipfile warns of a repeated name: here it is the point
        for info in src.infolist():
            dst.writestr(info, src.read(info))
        add(dst)
    return path


def _member(zf: zipfile.ZipFile, name: str, data: bytes = b"x", mode: int = stat.S_IFREG | 0o644) -> None:
    info = zipfile.ZipInfo(name)
    info.external_attr = mode << 16
    zf.writestr(info, data)


SENTINEL = Path(tempfile.gettempdir()) / "slfm-hostile-sentinel"
ARCHIVES = {
    "absolute": (lambda zf: _member(zf, str(SENTINEL / "abs")), r"member '/.*abs' is an absolute path"),
    "dotdot": (
        lambda zf: _member(zf, "resources/../../../slfm-hostile-dotdot"),
        r"is '\.\.' \(a path out of the archive\)",
    ),
    "backslash": (lambda zf: _member(zf, "resources\\..\\..\\evil"), r"is a backslash \(a Windows path\)"),
    "symlink": (
        lambda zf: _member(zf, "resources/link", b"/etc", stat.S_IFLNK | 0o777),
        r"'resources/link' is a symbolic link",
    ),
    "symlinked folder": (
        lambda zf: (
            _member(zf, "resources/dir", str(SENTINEL).encode(), stat.S_IFLNK | 0o777),
            _member(zf, "resources/dir/x"),
        ),
        r"'resources/dir' is a symbolic link",
    ),
    "device": (lambda zf: _member(zf, "resources/tty", b"", stat.S_IFCHR | 0o666), r"is a device, pipe or socket"),
    "too many members": (
        lambda zf: [_member(zf, f"resources/m{i}", b"") for i in range(archive.MAX_MEMBERS)],
        r"has 2000\d members; at most 20000 are extracted",
    ),
    "a name twice with other contents": (
        lambda zf: (_member(zf, "resources/twice", b"one"), _member(zf, "resources/twice", b"other")),
        r"member 'resources/twice' appears twice with different contents",
    ),
    "too large": (
        lambda zf: _member(zf, "resources/big", b"\0" * 200_000),
        r"declares \d+ bytes uncompressed; at most 100000",
    ),
}


@pytest.mark.slow
@pytest.mark.parametrize("kind", list(ARCHIVES))
def test_an_unsafe_fmu_archive_is_refused_before_anything_is_written(typed2, tmp_path, kind):
    add, message = ARCHIVES[kind]
    fmu = _evil(typed2, tmp_path, kind.replace(" ", "_"), add)
    scenario = write(tmp_path, f"time: {{stop: 0.01, step: 0.001}}\nslaves:\n  ft: {{type: fmu, fmu: {fmu}}}\n")
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    env = {**ENV, "TMPDIR": str(scratch), "SLFM_FMU_MAX_BYTES": "100000"}
    for command in ("validate", "run"):
        extra = ["--out", str(tmp_path / "out"), "--no-plots"] if command == "run" else []
        proc = subprocess.run(
            [sys.executable, "-m", "orchestrator", command, str(scenario), *extra],
            capture_output=True,
            text=True,
            env=env,
        )
        assert proc.returncode == 2, proc.stderr
        assert re.search(message, proc.stderr) and "Traceback" not in proc.stderr, proc.stderr
    assert not SENTINEL.exists() and not (Path(tempfile.gettempdir()) / "slfm-hostile-dotdot").exists()
    assert list(scratch.iterdir()) == []  # not even an extraction folder is left behind


def test_a_member_repeated_with_the_same_contents_is_one_member(typed2, tmp_path, capsys):
    # some zip tools add a folder twice (an FMI 3.0 Reference-FMU does): nothing is ambiguous
    fmu = _evil(typed2, tmp_path, "twice", lambda zf: [_member(zf, "extra/notes.txt", b"same") for _ in range(2)])
    scenario = write(tmp_path, f"time: {{stop: 0.01, step: 0.001}}\nslaves:\n  ft: {{type: fmu, fmu: {fmu}}}\n")
    assert run(scenario, tmp_path / "out") == 0, capsys.readouterr().err


def _private_tmp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Extraction folders of this test only (other runs on the machine make and remove their own)."""
    private = tmp_path / "tmp"
    private.mkdir()
    monkeypatch.setenv("TMPDIR", str(private))
    monkeypatch.setattr(tempfile, "tempdir", str(private))


def test_extraction_counts_the_bytes_a_member_really_has(typed2, tmp_path, monkeypatch):
    fmu = _evil(typed2, tmp_path, "liar", lambda zf: _member(zf, "resources/big", b"\0" * 300_000))
    monkeypatch.setattr(archive, "_checked_members", lambda zf, path: zf.infolist())  # as if its header lied
    monkeypatch.setenv("SLFM_FMU_MAX_BYTES", "100000")
    _private_tmp(tmp_path, monkeypatch)
    before = set(Path(tempfile.gettempdir()).glob("slfm-fmu-*"))
    with pytest.raises(FMUDescriptionError, match=r"extracts to more than 100000 bytes"):
        archive.extract_fmu(fmu)
    assert set(Path(tempfile.gettempdir()).glob("slfm-fmu-*")) == before


# ---------------------------------------------------------------- outputs that cannot be written
PAPER = ROOT / "scenarios" / "paper_regulation.yaml"


@pytest.mark.parametrize("name", ["results.csv", "metrics.json", "run.log"])
def test_an_output_that_is_a_link_is_refused_and_its_target_untouched(tmp_path, capsys, name):
    out = tmp_path / "out"
    out.mkdir()
    target = tmp_path / "precious.txt"
    target.write_text("keep me\n")
    (out / name).symlink_to(target)
    assert run(PAPER, out, "--set", "time.stop=0.2") == 1
    err = capsys.readouterr().err
    assert f"cannot write {out / name}: it is a symbolic link, not a regular file" in err, err
    assert target.read_text() == "keep me\n" and (out / name).is_symlink()


def _fsize_limit(limit: int):
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return apply


@pytest.mark.slow
def test_a_file_size_limit_mid_run_is_one_line_and_the_csv_keeps_whole_rows(tmp_path):
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "orchestrator", "run", str(PAPER), "--out", str(out), "--no-plots", "--quiet"],
        capture_output=True,
        text=True,
        env=ENV,
        preexec_fn=_fsize_limit(1_000_000),  # a few 500-row chunks of the 29-column table, not all of it
        timeout=60,
    )
    assert proc.returncode == 1, proc.stderr
    assert f"cannot write {out / 'results.csv'}: File too large (a file-size limit, ulimit -f)" in proc.stderr
    assert "Traceback" not in proc.stderr
    text = (out / "results.csv").read_text()
    assert text.endswith("\n") and len(text) <= 1_000_000
    _, rows = read_csv(out / "results.csv")
    assert rows.shape[0] > 100 and np.allclose(np.diff(rows[:, 0]), 0.001)  # whole rows, from t = 0, none lost
    run_status = status(out)
    assert run_status["status"] == "failed" and "File too large" in run_status["error"]


def _refused(proc: subprocess.CompletedProcess, path: Path) -> None:
    assert proc.returncode == 1, proc.stderr
    assert f"cannot write {path}: it is" in proc.stderr and "slfm replaces only regular files" in proc.stderr


@pytest.mark.slow
def test_commands_that_write_one_file_replace_only_a_regular_file(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    link = tmp_path / "link.ssp"
    link.symlink_to(tmp_path / "elsewhere.ssp")
    _refused(slfm("build-fmu", "--out", str(fifo)), fifo)
    _refused(slfm("export-ssp", str(PAPER), "--out", str(link)), link)
    _refused(slfm("schema", "--out", str(fifo)), fifo)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and link.is_symlink() and not (tmp_path / "elsewhere.ssp").exists()
    copies = tmp_path / "copies"
    copies.mkdir()
    (copies / "paper_regulation.yaml").symlink_to(tmp_path / "victim.yaml")
    _refused(slfm("scenarios", "--copy", str(copies)), copies / "paper_regulation.yaml")
    assert not (tmp_path / "victim.yaml").exists()
    log = tmp_path / "commands.csv"
    log.symlink_to(tmp_path / "victim.csv")
    proc = slfm("hil-emulator", "--log", str(log), "--duration", "0.1")
    assert proc.returncode == 1 and f"--log: cannot write {log}: it is a symbolic link" in proc.stderr, proc.stderr


# ---------------------------------------------------------------- signals
@pytest.fixture
def started():
    """Start ``slfm run`` processes; whatever a failed assertion leaves running is killed afterwards."""
    procs: list[subprocess.Popen] = []

    def start(scenario: Path, out: Path) -> subprocess.Popen:
        proc = subprocess.Popen(
            [sys.executable, "-m", "orchestrator", "run", str(scenario), "--out", str(out), "--no-plots", "--quiet"],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=ENV,
        )
        procs.append(proc)
        return proc

    yield start
    for proc in procs:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


def _wait_stuck(proc: subprocess.Popen, csv: Path, rows: int) -> None:
    """Until ``csv`` holds ``rows`` lines and stops growing: the run is stuck in a slave."""
    deadline, last, since = time.monotonic() + 30, -1, time.monotonic()
    while True:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline
        size = csv.stat().st_size if csv.exists() else 0
        if size != last:
            last, since = size, time.monotonic()
        elif size and csv.read_text().count("\n") > rows and time.monotonic() - since > 0.3:
            return
        time.sleep(0.05)


HUNG = {
    "a Python slave spinning": ("Stuck", "how: spin, at: 0.2"),
    "a Python slave sleeping": ("Stuck", "how: sleep, at: 0.2"),
}


@pytest.mark.parametrize(
    ("what", "sig"),
    [(w, s) for w in [*HUNG, "an FMU spinning in C"] for s in ("SIGINT", "SIGTERM")]
    + [("a Python slave spinning", "SIGHUP")],
)
@pytest.mark.slow
def test_a_second_signal_ends_a_run_whose_slave_hangs_within_a_second(typed2, tmp_path, started, what, sig):
    if what in HUNG:
        text = LOOP.format(stop=100.0, cls=HUNG[what][0], params=HUNG[what][1])
    else:
        text = (
            "time: {stop: 100.0, step: 0.001}\nslaves:\n"
            f"  ft: {{type: fmu, fmu: {typed2}, parameters: {{hang_time: 0.2}}}}\n"
        )
    scenario = write(
        tmp_path, text + "record: {flush_rows: 20, signals: [" + ("s.y" if what in HUNG else "ft.count") + "]}\n"
    )
    out = tmp_path / "out"
    proc = started(scenario, out)
    _wait_stuck(proc, out / "results.csv", 150)
    proc.send_signal(getattr(signal, sig))
    time.sleep(0.3)
    assert proc.poll() is None  # the first signal waits for the next tick, which never comes
    proc.send_signal(getattr(signal, sig))
    _, err = proc.communicate(timeout=60)  # a guard against a hang, not a speed: the second signal ends it now
    assert proc.returncode == 130, err
    run_status = status(out)
    assert run_status["status"] == "interrupted" and f"{sig} twice" in run_status["error"]
    slave = "s" if what in HUNG else "ft"
    assert f"slave {slave} (" in run_status["error"] and "Traceback" not in err
    _, rows = read_csv(out / "results.csv")
    assert rows.shape[0] >= 150 and np.allclose(np.diff(rows[:, 0]), 0.001)


@pytest.mark.slow
def test_one_sigterm_stops_a_run_at_the_next_tick(tmp_path, started):
    out = tmp_path / "out"
    proc = started(
        write(tmp_path, LOOP.format(stop=600.0, cls="Outputs", params="") + "record: {flush_rows: 50}\n"), out
    )
    deadline = time.monotonic() + 30
    while not (out / "results.csv").exists() or (out / "results.csv").stat().st_size < 20_000:
        assert proc.poll() is None and time.monotonic() < deadline
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and "interrupted (SIGTERM) at t = " in err, err
    run_status = status(out)
    _, rows = read_csv(out / "results.csv")
    assert run_status["status"] == "interrupted" and run_status["ticks"] == rows.shape[0]


# ---------------------------------------------------------------- leaks
def _children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z":
                out.append(int(entry.name))
    return out


def _alive(pids: list[int]) -> list[int]:
    alive = []
    for pid in pids:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            alive.append(pid)
    return alive


def _kill_and_check_children(proc: subprocess.Popen, want: int) -> None:
    deadline = time.monotonic() + 30
    try:
        while len(children := _children(proc.pid)) < want:
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.1)
    finally:
        proc.kill()
        proc.communicate(timeout=10)
    deadline = time.monotonic() + 30  # a guard against a hang: the loop ends once they are gone
    while _alive(children) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _alive(children) == [], f"children still running after SIGKILL of their parent: {_alive(children)}"


@pytest.mark.slow
def test_sigkill_of_a_sweep_leaves_no_worker_running(tmp_path):
    scenario = write(
        tmp_path,
        LOOP.format(stop=20.0, cls="Outputs", params="")
        + "sweep:\n  parameters:\n    signals.torque.after: {linspace: [0.01, 0.02, 8]}\n",
    )
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator",
            "sweep",
            str(scenario),
            "--out",
            str(tmp_path / "sw"),
            "--workers",
            "2",
            "--no-plots",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=ENV,
    )
    _kill_and_check_children(proc, 2)


@pytest.mark.slow
def test_sigkill_of_a_hil_run_leaves_no_emulator_running(tmp_path):
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator",
            "run",
            "hil_loopback",
            "--out",
            str(tmp_path / "o"),
            "--no-plots",
            "--quiet",
            "--set",
            "time.stop=60",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=ENV,
    )
    _kill_and_check_children(proc, 2)  # the emulator and the CSV sink


def _fds() -> int:
    return len(os.listdir("/proc/self/fd"))


def _rss_mb() -> float:
    return int(Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


@pytest.mark.slow
@pytest.mark.parametrize(("calls", "sandbox"), [(500, False), (6, True)])
def test_simulate_releases_everything_it_makes(tmp_path, monkeypatch, calls, sandbox):
    from orchestrator.run.runner import simulate
    from orchestrator.scenario.files import load_scenario

    _private_tmp(tmp_path, monkeypatch)

    text = LOOP.format(stop=0.005, cls="Outputs", params="")
    if sandbox:
        text = text.replace('fmu: "builtin:SLFMPlant"}', 'fmu: "builtin:SLFMPlant", sandbox: true}')
    scn = load_scenario(write(tmp_path, text))[0]
    folders = lambda: len(list(Path(tempfile.gettempdir()).glob("slfm-fmu-*")))  # noqa: E731
    for _ in range(10):  # warm up: imports, caches, the first allocations
        assert simulate(scn)["run"]["status"] == "completed"
    fds, rss, held, on_disk = _fds(), _rss_mb(), archive.live_folders(), folders()
    children = set(_children(os.getpid()))
    for _ in range(calls):
        assert simulate(scn)["run"]["status"] == "completed"
    assert set(_children(os.getpid())) <= children
    assert (archive.live_folders(), folders()) == (held, on_disk)
    assert _fds() <= fds + 2
    assert _rss_mb() - rss < 25.0, f"{_rss_mb() - rss:.1f} MB more after {calls} calls"


# ---------------------------------------------------------------- the HIL link under attack
class Rig:
    """A hand-made rig on loopback: answers the bridge's HELLO, then sends what a test tells it to."""

    def __init__(self, key: bytes | None = None) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(5.0)
        self.key, self.link, self.peer = key, None, None
        self.port = self.sock.getsockname()[1]

    def welcome(self, text: str = "in=tau;out=y") -> None:
        while True:  # the next HELLO (what an earlier link's bridge sent last is skipped)
            data, self.peer = self.sock.recvfrom(pr.MAX_SIZE)
            try:
                hello = pr.decode(data, self.key)
            except pr.ProtocolError:
                continue
            if hello.kind == pr.HELLO:
                break
        session = pr.parse_hello(hello.text)[2]
        self.link = pr.session_key(self.key, session) if self.key else None
        self.sock.sendto(pr.encode(pr.Packet(pr.WELCOME, 0, 0.0, text=text), self.key), self.peer)

    def measure(self, seq: int, y: float, key: bytes | str | None = "link") -> None:
        packet = pr.Packet(pr.MEASUREMENT, seq, time.perf_counter(), values=(y,))
        self.sock.sendto(pr.encode(packet, self.link if key == "link" else key), self.peer)

    def close(self) -> None:
        self.sock.close()


def _bridge(rig: Rig, **settings) -> HILSlave:
    bridge = HILSlave(
        "plant",
        {"tau": Variable("tau", "input"), "y": Variable("y", "output", start=0.5)},
        {"address": f"127.0.0.1:{rig.port}", "configure_timeout": 2.0, **settings},
    )
    bridge.bind(["tau"], ["y"])
    return bridge


def _connect(rig: Rig, bridge: HILSlave, text: str = "in=tau;out=y") -> None:
    thread = threading.Thread(target=rig.welcome, args=(text,))
    thread.start()
    bridge.setup(0.0, {})
    thread.join()


def _read(bridge: HILSlave) -> float:
    time.sleep(0.02)  # loopback delivers at once; give the kernel a moment all the same
    return bridge.get_outputs()[0]


def test_a_forged_measurement_far_ahead_does_not_capture_the_link():
    rig = Rig()
    bridge = _bridge(rig)
    _connect(rig, bridge)
    rig.measure(1, 1.0)
    assert _read(bridge) == 1.0
    rig.measure(1 + 2**31 - 1, -99.0)  # one packet, from the rig's own address, 2^31 - 1 ahead
    rig.measure(2, 2.0)
    assert _read(bridge) == 2.0
    for seq in range(3, 60):
        rig.measure(seq, float(seq))
    assert _read(bridge) == 59.0
    assert bridge.stats["out_of_window"] == 1 and bridge.stats["received"] == 59 and bridge.stats["resyncs"] == 0
    bridge.terminate()
    rig.close()


def test_a_rig_that_restarts_its_count_is_followed_after_agreeing_packets_only():
    rig = Rig()
    bridge = _bridge(rig)
    _connect(rig, bridge)
    for seq in range(1, 11):
        rig.measure(seq, 1.0)
    assert _read(bridge) == 1.0
    for seq in range(100_000, 100_000 + RESYNC - 1):  # a jump: not followed yet
        rig.measure(seq, 7.0)
    assert _read(bridge) == 1.0
    rig.measure(100_000 + RESYNC - 1, 7.0)  # the RESYNC-th packet that agrees
    assert _read(bridge) == 7.0 and bridge.stats["resyncs"] == 1
    bridge.terminate()
    rig.close()


def test_with_a_key_forged_and_unsigned_packets_are_dropped_before_use(monkeypatch):
    monkeypatch.setenv("SLFM_TEST_HIL_KEY", "correct horse battery staple")
    rig = Rig(b"correct horse battery staple")
    bridge = _bridge(rig, key_env="SLFM_TEST_HIL_KEY")
    _connect(rig, bridge)
    rig.measure(1, 1.0)
    assert _read(bridge) == 1.0
    for seq in range(2, 2 + 2 * RESYNC):  # a consistent forged stream: unsigned, then signed with another key
        rig.measure(seq, -1.0, key=None if seq % 2 else b"another key of the same length!!")
    rig.measure(2, 2.0)
    assert _read(bridge) == 2.0
    assert bridge.stats["invalid"] == 2 * RESYNC and bridge.stats["received"] == 2
    bridge.terminate()
    rig.close()


def test_a_replayed_packet_of_an_earlier_link_is_refused(monkeypatch):
    monkeypatch.setenv("SLFM_TEST_HIL_KEY", "correct horse battery staple")
    rig = Rig(b"correct horse battery staple")
    first = _bridge(rig, key_env="SLFM_TEST_HIL_KEY")
    _connect(rig, first)
    rig.measure(1, 1.0)
    recorded = pr.encode(pr.Packet(pr.MEASUREMENT, 2, 0.0, values=(-5.0,)), rig.link)  # a packet of this link
    first.terminate()
    second = _bridge(rig, key_env="SLFM_TEST_HIL_KEY")
    _connect(rig, second)  # a new link: a new session id, so a new key
    rig.sock.sendto(recorded, rig.peer)
    assert _read(second) == 0.5 and second.stats["invalid"] == 1  # the start value is held
    second.terminate()
    rig.close()


def test_a_malformed_welcome_is_counted_and_a_good_one_still_accepted():
    rig = Rig()
    bridge = _bridge(rig, configure_timeout=1.0)

    def answer() -> None:
        _, peer = rig.sock.recvfrom(pr.MAX_SIZE)
        for text in ("in=tau;;;out=y", "in=tau;out=y;x=1", "in=" + "a," * 300 + ";out=y"):
            rig.sock.sendto(pr.encode(pr.Packet(pr.WELCOME, 0, 0.0, text=text)), peer)
        rig.sock.sendto(pr.encode(pr.Packet(pr.WELCOME, 0, 0.0, text="in=tau;out=y")), peer)

    thread = threading.Thread(target=answer)
    thread.start()
    bridge.setup(0.0, {})
    thread.join()
    assert bridge.stats["invalid"] == 3
    bridge.terminate()
    rig.close()


def test_only_malformed_welcomes_end_the_handshake_with_the_reason():
    rig = Rig()
    bridge = _bridge(rig, configure_timeout=0.5)
    stop = threading.Event()

    def answer() -> None:
        while not stop.is_set():
            try:
                _, peer = rig.sock.recvfrom(pr.MAX_SIZE)
            except OSError:
                return
            rig.sock.sendto(pr.encode(pr.Packet(pr.WELCOME, 0, 0.0, text="in=tau;out=y;x=1")), peer)

    thread = threading.Thread(target=answer, daemon=True)
    thread.start()
    last = r"the last: signal declaration 'in=tau;out=y;x=1' is not 'in=...;out=...'"
    with pytest.raises(
        SimulationError, match=rf"did not answer the handshake within 0\.5 s \(\d+ invalid answers; {last}\)"
    ):
        bridge.setup(0.0, {})
    stop.set()
    bridge.close()
    rig.close()


def test_a_hil_run_that_never_received_a_measurement_fails(tmp_path, capsys):
    rig = Rig()
    thread = threading.Thread(
        target=rig.welcome, args=("in=tau;out=theta_t,theta_c,theta,dtheta,p1,dp1,p2,dp2,tau_applied",)
    )
    thread.start()
    scenario = write(
        tmp_path,
        "time: {stop: 0.05, step: 0.001}\nslaves:\n  plant:\n    type: hil\n    fmu: builtin:SLFMPlant\n"
        f"    hil: {{address: '127.0.0.1:{rig.port}', watchdog: {{timeout: 30.0}}}}\n"
        "signals:\n  torque: {type: constant, value: 0.0}\nconnections:\n  - torque -> plant.tau\n"
        "realtime: {enabled: false}\nrecord: {signals: [plant.theta_t]}\n",
    )
    out = tmp_path / "out"
    assert run(scenario, out) == 1
    thread.join()
    err = capsys.readouterr().err
    assert "slave plant failed at t = 0.05 s: no measurement arrived from the rig during the run (5" in err, err
    assert "the recorded outputs are start values, not measurements" in err
    assert status(out)["status"] == "failed"
    rig.close()


def _emulator(*args: str) -> tuple[subprocess.Popen, int]:
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator",
            "hil-emulator",
            "--listen",
            "127.0.0.1:0",
            "--fifo-priority",
            "0",
            *args,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=ENV,
    )
    line = proc.stdout.readline()
    assert line.startswith("listening on "), proc.stderr.read()
    return proc, int(line.rsplit(":", 1)[1])


@pytest.mark.slow
def test_the_emulator_serves_one_bridge_and_ignores_every_other_address():
    emulator, port = _emulator("--duration", "8")
    try:
        bridge = HILSlave(
            "plant",
            {"tau": Variable("tau", "input"), "theta_t": Variable("theta_t", "output")},
            {"address": f"127.0.0.1:{port}"},
        )
        bridge.bind(["tau"], ["theta_t"])
        bridge.setup(0.0, {})
        intruder = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        intruder.bind(("127.0.0.1", 0))
        intruder.settimeout(0.2)
        intruder.sendto(pr.encode(pr.Packet(pr.HELLO, 0, 0.0, text="in=tau;out=theta_t")), ("127.0.0.1", port))
        intruder.sendto(pr.encode(pr.Packet(pr.BYE, 1, 0.0)), ("127.0.0.1", port))
        intruder.sendto(pr.encode(pr.Packet(pr.COMMAND, 2, 0.0, values=(99.0,))), ("127.0.0.1", port))
        with pytest.raises(TimeoutError):
            intruder.recvfrom(pr.MAX_SIZE)  # no WELCOME for the intruder
        received = bridge.stats["received"]
        for k in range(300):  # 0.3 s of the real link after the intrusion
            bridge.get_outputs()
            bridge.do_step(k * 0.001, 0.001)
            time.sleep(0.001)
        assert bridge.stats["received"] > received + 100  # the link went on: the BYE did not end it
        bridge.terminate()
        intruder.close()
    finally:
        emulator.wait(timeout=10)
        err = emulator.stderr.read()
    assert err.count("ignored a packet: from 127.0.0.1:") == 3, err


@pytest.mark.slow
def test_a_malformed_hello_does_not_kill_the_emulator():
    emulator, port = _emulator("--duration", "5")
    try:
        client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        client.settimeout(1.0)
        for text in ("in=tau;;;out", "in=\u00e9\u00e8;out=x", "out=theta_t", "in=tau;out=theta_t;session=zz"):
            client.sendto(pr.encode(pr.Packet(pr.HELLO, 0, 0.0, text=text)), ("127.0.0.1", port))
        client.sendto(pr.encode(pr.Packet(pr.HELLO, 0, 0.0, text="in=tau;out=theta_t")), ("127.0.0.1", port))
        welcome = pr.decode(client.recvfrom(pr.MAX_SIZE)[0])
        assert welcome.kind == pr.WELCOME and not welcome.flags & pr.FLAG_FAULT
        client.sendto(pr.encode(pr.Packet(pr.BYE, 1, 0.0)), ("127.0.0.1", port))
        assert emulator.wait(timeout=5) == 0  # it ran on, and ended at the BYE
        client.close()
    finally:
        if emulator.poll() is None:
            emulator.kill()
    assert emulator.stderr.read().count("ignored a packet:") == 3  # the first three say why


# ---------------------------------------------------------------- sweeps
SWEEP = (
    LOOP.format(stop=0.05, cls="Outputs", params="")
    + "sweep:\n  parameters:\n    signals.torque.after: {values: [0.01, 0.02]}\n"
)


@pytest.mark.parametrize(
    ("damage", "message"),
    [
        ({"sweep.json": "{not json"}, r"sweep\.json is not a sweep record; remove it \(with sweep\.csv\)"),
        ({"sweep.json": "[1, 2]"}, r"sweep\.json is not a sweep record"),
        ({"sweep.csv": "run,sample\nx,0\n"}, r"sweep\.csv:2: expected a run number in column 'run', found 'x'"),
        ({"sweep.csv": b"\xff\xfe\x00garbage"}, r"sweep\.csv is not a sweep table"),
    ],
)
def test_a_damaged_sweep_folder_is_a_named_error_not_a_traceback(tmp_path, capsys, damage, message):
    scenario = write(tmp_path, SWEEP)
    out = tmp_path / "sw"
    out.mkdir()
    for name, content in damage.items():
        (out / name).write_bytes(content if isinstance(content, bytes) else content.encode())
    assert main(["sweep", str(scenario), "--out", str(out), "--workers", "1", "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert re.search(message, err) and "Traceback" not in err, err


@pytest.mark.slow
def test_a_sweep_whose_every_run_is_invalid_exits_2(tmp_path, capsys):
    scenario = write(
        tmp_path, SWEEP.replace("signals.torque.after: {values: [0.01, 0.02]}", "time.step: {values: [-1.0, 0.0]}")
    )
    assert main(["sweep", str(scenario), "--out", str(tmp_path / "sw"), "--workers", "1", "--no-plots"]) == 2
    assert "every run is invalid" in capsys.readouterr().err


@pytest.mark.slow
def test_a_sweep_larger_than_its_limit_is_refused_with_its_real_variant_count(tmp_path, capsys):
    values = ", ".join(str(0.01 + i * 1e-7) for i in range(30_000))
    text = SWEEP.replace("{values: [0.01, 0.02]}", f"{{values: [{values}]}}")
    text += "variants:\n" + "".join(f"  v{i}: {{signals.torque.time: 0.0{i + 1}}}\n" for i in range(4))
    scenario = write(tmp_path, text)
    assert main(["validate", str(scenario)]) == 0  # one variant at a time is within the limit
    assert main(["sweep", str(scenario), "--out", str(tmp_path / "sw"), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "sweep: 1.2e+05 runs (samples times variants); a sweep has at most 1e+05" in err, err
    assert not (tmp_path / "sw" / "sweep.csv").exists()
