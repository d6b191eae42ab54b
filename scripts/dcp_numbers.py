"""The numbers of docs/hil.md's DCP section, measured on this machine in one go.

    PYTHONPATH=. python scripts/dcp_numbers.py [--out DIR] [--seconds 10]

1. the host's floor: a bare paced loop (the pacer of the runs, same settings, nothing else in the
   tick) with a loopback UDP echo every 10 ticks (a child process at SCHED_FIFO 10, as the slave asks
   for), read in the next tick's drain as the DCP master reads its heartbeat answer: lateness
   p50/p99/max and round trip p50/p99;
2. ``dcp_loopback`` SRT at 1 kHz: lateness, overruns, data PDUs received and lost, INF_state round
   trip, tip RMS and max difference from the pure simulation (paper_regulation.yaml);
3. the same with the fault knobs (10 % loss, 2 +- 2 ms latency), and ``hil_loopback`` (our protocol)
   with the same knobs, both with their scenarios' watchdog: completed or tripped, the counters;
4. ``dcp_loopback`` NRT against its ``simulation`` variant: byte-identical results.csv or not.

Timing depends on what else the machine is doing; quote the figures with the date and the load.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "dcp_loopback.yaml"
HIL = ROOT / "scenarios" / "hil_loopback.yaml"
ECHO = (
    "import os,socket,sys\n"
    "try: os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10))\n"
    "except OSError: pass\n"
    "s=socket.socket(socket.AF_INET,socket.SOCK_DGRAM);s.bind(('127.0.0.1',0))\n"
    "print(s.getsockname()[1],flush=True)\n"
    "while True:\n"
    "    d,a=s.recvfrom(2048)\n"
    "    if d==b'end': break\n"
    "    s.sendto(d,a)\n"
)


def floor(seconds: float, h: float = 1e-3) -> dict[str, float]:
    """A bare paced loop with a UDP echo every 10 ticks (see the module docstring)."""
    from orchestrator.engine.pacing import Realtime, RealTimePacer

    echo = subprocess.Popen([sys.executable, "-c", ECHO], stdout=subprocess.PIPE, text=True)
    assert echo.stdout is not None
    port = int(echo.stdout.readline())
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.connect(("127.0.0.1", port))
    sock.setblocking(False)
    n = round(seconds / h)
    pacer = RealTimePacer(h, n, Realtime(enabled=True, busy_wait_us=300.0, overrun="skip"))
    pacer.start()
    rtt: list[float] = []
    sent: dict[int, float] = {}
    try:
        for k in range(n + 1):
            pacer(k, k * h)
            while True:
                try:
                    data = sock.recv(64)
                except BlockingIOError:
                    break
                seq = int(data)
                rtt.append(time.perf_counter() - sent.pop(seq))
            if k % 10 == 0:
                sent[k] = time.perf_counter()
                sock.send(str(k).encode())
    finally:
        pacer.stop()
        sock.send(b"end")
        sock.close()
        echo.wait(timeout=5)
    report = pacer.report()
    samples = np.array(rtt) * 1e3
    return {
        "lateness_us_p50": float(report["lateness_us_p50"]),
        "lateness_us_p99": float(report["lateness_us_p99"]),
        "lateness_us_max": float(report["lateness_us_max"]),
        "overruns": float(report["overruns"]),
        "rtt_ms_p50": float(np.median(samples)),
        "rtt_ms_p99": float(np.percentile(samples, 99)),
    }


def run(out: Path, variant: str, *sets: str, scenario: Path = SCENARIO) -> tuple[int, dict, str]:
    """``slfm run`` of one variant; (exit code, its metrics, stderr)."""
    args = [sys.executable, "-m", "orchestrator", "run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]
    if variant:
        args += ["--variant", variant]
    for s in sets:
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    metrics = json.loads((out / "metrics.json").read_text())["variants"] if (out / "metrics.json").exists() else {}
    return proc.returncode, metrics.get(variant or "main", {}), proc.stderr


def tip(out: Path) -> np.ndarray:
    """time and plant.theta_t of a results.csv."""
    from orchestrator.results.recorder import read_csv

    names, data = read_csv(out / "results.csv")
    return data[:, [names.index("time"), names.index("plant.theta_t")]]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, help="keep the runs here (default: a temporary folder)")
    p.add_argument("--seconds", type=float, default=10.0, help="length of the floor loop (default 10)")
    a = p.parse_args()
    out = a.out or Path(tempfile.mkdtemp(prefix="slfm-dcp-numbers-"))
    when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    print(f"date {when}, load {os.getloadavg()[0]:.2f}, {os.cpu_count()} CPUs")
    f = floor(a.seconds)
    print(
        f"host floor (bare paced loop, 1 kHz, {a.seconds:g} s): lateness p50/p99/max {f['lateness_us_p50']:.2f} / "
        f"{f['lateness_us_p99']:.2f} / {f['lateness_us_max']:.0f} us, overruns {f['overruns']:.0f}; "
        f"UDP echo round trip p50/p99 {f['rtt_ms_p50']:.3f} / {f['rtt_ms_p99']:.3f} ms"
    )
    code, _, err = run(out / "pure", "", scenario=ROOT / "scenarios" / "paper_regulation.yaml")
    if code:
        print(f"the pure simulation failed: {err.strip()}")
        return 1
    reference = tip(out / "pure")
    knobs = "{loss: 0.1, latency_ms: 2.0, jitter_ms: 2.0}"
    cases = (
        ("DCP SRT, clean link", SCENARIO, "srt", "srt", ()),
        (
            "DCP SRT, 10 % loss, 2 +- 2 ms latency",
            SCENARIO,
            "srt",
            "srt_faults",
            (f"slaves.plant.dcp.emulator={knobs}",),
        ),
        ("our protocol, clean link", HIL, "", "hil", ()),
        ("our protocol, same faults", HIL, "", "hil_faults", (f"slaves.plant.hil.emulator={knobs}",)),
    )
    for name, scenario, variant, folder_name, sets in cases:
        folder = out / folder_name
        code, m, err = run(folder, variant, *sets, scenario=scenario)
        d, r = m.get("dcp", m.get("hil", {})), m.get("realtime", {})
        nan = float("nan")
        line = (
            f"{name}: exit {code} ({m.get('run', {}).get('status', '?')}); lateness p50/p99/max "
            f"{r.get('lateness_us_p50', nan):.2f} / {r.get('lateness_us_p99', nan):.2f} / "
            f"{r.get('lateness_us_max', nan):.0f} us, overruns {r.get('overruns', nan):.0f}; "
            f"received {d.get('received', 0):.0f}, lost {d.get('lost', 0):.0f}, late {d.get('late', 0):.0f}, "
            f"invalid {d.get('invalid', 0):.0f}, max missed in a row {d.get('max_missed_in_a_row', 0):.0f}, "
            f"watchdog tripped {d.get('watchdog_tripped', nan):.0f}; round trip p50/p99 "
            f"{d.get('rtt_ms_p50', nan):.3f} / {d.get('rtt_ms_p99', nan):.3f} ms"
        )
        if (folder / "results.csv").exists():
            got = tip(folder)
            n = min(len(got), len(reference))
            diff = got[:n, 1] - reference[:n, 1]
            line += f"; tip RMS difference {np.sqrt(np.mean(diff**2)):.2e} rad (max {np.abs(diff).max():.2e})"
            settle = m.get("tip", {}).get("settling_time")
            if settle is not None:
                line += f", settles in {settle:.3f} s"
        if code:
            line += f"; {err.strip().splitlines()[0] if err.strip() else ''}"
        print(line)
    code_a, _, _ = run(out / "nrt", "nrt")
    code_b, _, _ = run(out / "simulation", "simulation")
    same = (
        code_a == code_b == 0
        and (out / "nrt" / "results.csv").read_bytes() == (out / "simulation" / "results.csv").read_bytes()
    )
    print(f"NRT: exit {code_a}; results.csv byte-identical to variant simulation: {'yes' if same else 'NO'}")
    if code_a == 0:
        diff = tip(out / "nrt")[:, 1] - reference[:, 1]
        print(f"NRT against paper_regulation.yaml as it is: tip max difference {np.abs(diff).max():.2e} rad")
    print(f"runs kept in {out}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
