"""Our DCP master and slave against DCPLib, the standard's reference implementation, both ways.

    SLFM_DCPLIB=/path/to/DCPLib PYTHONPATH=. python scripts/dcplib_crosscheck.py [--out DIR]

SLFM_DCPLIB is a DCPLib source tree (github.com/modelica/DCPLib) in which the library and its two
examples were built; nothing is fetched or built here. On Debian::

    apt-get install libasio-dev libxerces-c-dev libzip-dev cmake g++
    git clone https://github.com/modelica/DCPLib && cd DCPLib
    cmake -S . -B build -DCMAKE_INSTALL_PREFIX=$PWD/install && cmake --build build -j2 --target install
    for ex in slave master; do
      cmake -S example/$ex -B example/$ex/build -DCMAKE_PREFIX_PATH=$PWD/install && cmake --build example/$ex/build -j2
    done

(a) our master (``type: dcp``, SRT at 100 Hz) against DCPLib's example slave (``dcpslave``, UDP
127.0.0.1:8080, output y = sin(step + a), input a), described by DCPLib's own
``example/master/Example-Slave-Description.xml``: every received y must be sin(n + a) for a whole n.
(b) DCPLib's example master (``dcpmaster``, 127.0.0.1:8081) against our slave on 127.0.0.1:8080
serving the plant FMU with one output and one input (``--offer theta_t,tau``); the example master
reads our .dcpx (as ``Example-Slave-Description.xml``, checked by DCPLib's reader against the DCP
schema), registers, configures, runs for 5 s, stops and deregisters; its exit code and our slave's
counters say what was exchanged. Both use fixed ports 8080 and 8081 (the examples' own).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _paths(base: Path) -> dict[str, Path]:
    paths = {
        "slave": base / "example" / "slave" / "build" / "dcpslave",
        "master": base / "example" / "master" / "build" / "dcpmaster",
        "description": base / "example" / "master" / "Example-Slave-Description.xml",
    }
    missing = [str(p) for p in paths.values() if not p.exists()]
    if missing:
        raise SystemExit(f"dcplib_crosscheck: not a DCPLib build with its examples (missing {', '.join(missing)})")
    return paths


def ours_against_theirs(paths: dict[str, Path], out: Path) -> bool:
    """(a): our master against DCPLib's example slave."""
    log_file = out / "dcplib_slave.log"
    with open(log_file, "w") as sink:  # it logs every PDU: a pipe nobody reads would fill and stall it
        slave = subprocess.Popen([str(paths["slave"])], stdout=sink, stderr=subprocess.STDOUT, text=True)
    time.sleep(1.0)  # it binds 8080 on start
    scenario = out / "dcplib_slave.yaml"
    scenario.write_text(
        "name: dcplib_slave\n"
        "time: {start: 0.0, stop: 3.0, step: 0.01}\n"
        "signals:\n  a: {type: constant, value: 0.5}\n"
        "slaves:\n  dcpslave:\n    type: dcp\n"
        f"    dcp: {{description: '{paths['description']}', mode: SRT, heartbeat: 0.1}}\n"
        "connections:\n  - a -> dcpslave.a\n"
        "record: {signals: [dcpslave.y, dcpslave.a]}\n"
        "realtime: {overrun: skip}\n"
        "plots: []\n"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    run = subprocess.run(
        [sys.executable, "-m", "orchestrator", "run", str(scenario), "--out", str(out / "a"), "--quiet", "--no-plots"],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    time.sleep(0.5)
    slave.terminate()
    slave.wait(timeout=10)
    log = log_file.read_text(errors="replace")
    print(f"(a) slfm run exit {run.returncode}; {run.stderr.strip()[:400]}")
    if run.returncode != 0:
        print(f"(a) our master against DCPLib's example slave: FAILED\n{run.stderr}")
        return False
    from orchestrator.results.recorder import read_csv

    metrics = json.loads((out / "a" / "metrics.json").read_text())["variants"]["main"]["dcp"]
    names, data = read_csv(out / "a" / "results.csv")
    y = data[1:, names.index("dcpslave.y")]
    # every y must be sin(n + a) for a whole n, a = 0.5 once our input arrived (0, its start value, before)
    fits = bool(len(y)) and all(
        any(abs(math.sin(n + a) - v) < 1e-12 for n in range(len(y) + 400) for a in (0.5, 0.0)) for v in y
    )
    first = next(
        (i for i, v in enumerate(y) if any(abs(math.sin(n + 0.5) - v) < 1e-12 for n in range(len(y) + 400))), None
    )
    steps = [line for line in log.splitlines() if "sin(" in line]
    print(
        f"(a) {metrics['received']:.0f} DAT_input_output received ({metrics['lost']:.0f} lost, "
        f"{metrics['invalid']:.0f} invalid), {metrics['sent']:.0f} sent, "
        f"{metrics['heartbeats']:.0f} INF_state answered "
        f"(round trip p50 {metrics.get('rtt_ms_p50', float('nan')):.3f} ms); the slave logged {len(steps)} steps "
        f"with a = 0.5; every y is sin(n + a) for a whole n: {fits} (a = 0.5 from row {first}); "
        f"last y {float(y[-1])!r}"
    )
    received = re.findall(r"Pdu was received with content=type_id=(STC_\w+|CFG_\w+)", log)
    states = re.findall(r"DCP state has changed to (\w+)", log)
    print(f"(a) DCPLib's slave received {', '.join(dict.fromkeys(received))}; its states: {' > '.join(states)}")
    ok = fits and first is not None and metrics["received"] > 100 and states[-1:] == ["ALIVE"]
    print(f"(a) our master against DCPLib's example slave: {'ok' if ok else 'FAILED'}")
    return ok


def theirs_against_ours(paths: dict[str, Path], out: Path) -> bool:
    """(b): DCPLib's example master against our slave."""
    folder = out / "b"
    folder.mkdir(parents=True, exist_ok=True)
    dcpx = folder / "Example-Slave-Description.xml"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    ours = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator.slaves.hil.emulator",
            "--protocol",
            "dcp",
            "--listen",
            "127.0.0.1:8080",
            "--dcpx",
            str(dcpx),
            "--offer",
            "theta_t,tau",
            "--heartbeat",
            "0",
            "--rate",
            "100",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    line = ours.stdout.readline() if ours.stdout else ""
    if not line.startswith("listening on "):
        print(f"(b) our slave did not start: {line} {ours.stderr.read() if ours.stderr else ''}")
        return False
    try:
        master = subprocess.run([str(paths["master"])], cwd=folder, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired as exc:
        master = subprocess.CompletedProcess(exc.cmd, -1, str(exc.stdout or ""), str(exc.stderr or ""))
    time.sleep(0.3)
    ours.terminate()
    _, err = ours.communicate(timeout=10)
    text = master.stdout if isinstance(master.stdout, str) else master.stdout.decode()
    (folder / "dcpmaster.log").write_text(text)
    summary = err.strip().splitlines()[-1] if err.strip() else ""
    print(f"(b) dcpmaster exit {master.returncode}; our slave: {summary}")
    received = [ln for ln in text.splitlines() if "NTF_state_changed" in ln or "RSP_ack" in ln]
    print(f"(b) the example master logged {len(received)} RSP_ack / NTF_state_changed PDUs from our slave")
    ok = master.returncode == 0 and "STC_deregister 1" in summary and "data_sent 0" not in summary
    print(f"(b) DCPLib's example master against our slave: {'ok' if ok else 'FAILED'}")
    return ok


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, help="keep logs and runs here (default: a temporary folder)")
    a = p.parse_args()
    base = os.environ.get("SLFM_DCPLIB")
    if not base:
        print("dcplib_crosscheck: set SLFM_DCPLIB to a DCPLib build (see the docstring)", file=sys.stderr)
        return 2
    paths = _paths(Path(base))
    out = a.out or Path(tempfile.mkdtemp(prefix="slfm-dcplib-"))
    out.mkdir(parents=True, exist_ok=True)
    ok_a = ours_against_theirs(paths, out)
    ok_b = theirs_against_ours(paths, out)
    print(f"logs in {out}")
    return 0 if ok_a and ok_b else 1


if __name__ == "__main__":
    sys.exit(main())
