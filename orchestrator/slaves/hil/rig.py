"""The rig emulator behind ``slfm hil-emulator``: the plant FMU in real time behind our protocol.

It answers a HELLO with a WELCOME declaring the FMU's inputs and outputs, then, at its own rate,
applies the newest command (holding the last one), steps the FMU by one period and sends a
MEASUREMENT to the bridge. Fault knobs make it behave like a poor link or a failing rig: added
latency and jitter, packet loss, reordering, corruption, sensor noise, quantization, and silence
after a given time (it keeps reading and logging commands, so a test can see what it received).

It serves one bridge at a time: while a link lasts (from its WELCOME until that bridge's BYE, or
``--peer-timeout`` seconds without a packet from it) HELLO, BYE and COMMAND packets from any other
address are counted and ignored. With ``--key-env`` every packet must carry a valid tag (see
orchestrator.slaves.hil.protocol); a malformed HELLO is counted and answered by nothing. The DCP
slave (orchestrator.slaves.dcp.slave) is this emulator with DCP's state machine and PDUs.
"""

from __future__ import annotations

import argparse
import heapq
import math
import signal
import socket
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from orchestrator import files
from orchestrator.engine.pacing import request_fifo
from orchestrator.engine.types import from_float, is_number
from orchestrator.errors import InputError, SimulationError
from orchestrator.slaves.hil import protocol as pr
from orchestrator.slaves.hil.bridge import link_key
from orchestrator.slaves.hil.transport import resolve_address


class Emulator:
    """The real-time rig emulator; see the module docstring and ``--help`` for the knobs."""

    def __init__(self, args: argparse.Namespace) -> None:
        from orchestrator import plugins
        from orchestrator.slaves.fmu import open_fmu
        from orchestrator.slaves.fmu.description import describe_fmu

        self.args = args
        if args.plant == "builtin" or args.plant.startswith("builtin:"):
            path = plugins.builtin_fmu(args.plant.partition(":")[2] or plugins.default_fmu()).build(None, 2)
        else:
            path = Path(args.plant)
        self.path = path
        variables = describe_fmu(path)
        # numbers travel as float64 (exact for every integer up to 2^53); strings and arrays do not travel
        numeric = {n for n, v in variables.items() if is_number(v.type) and not v.shape}
        self.offered_in = [n for n, v in variables.items() if v.causality == "input" and n in numeric]
        self.offered_out = [n for n, v in variables.items() if v.causality == "output" and n in numeric]
        self.types = {n: v.type for n, v in variables.items()}
        self.quantized = set(_names(args.quantize))
        unknown = sorted(self.quantized - set(self.offered_out))
        if unknown:
            raise ValueError(
                f"--quantize: {', '.join(unknown)} is not a numeric output of the FMU "
                f"(its outputs: {', '.join(self.offered_out) or 'none'})"
            )
        self.key = link_key(args.key_env)
        self.rng = np.random.default_rng(args.seed)
        self.h = 1.0 / args.rate
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(resolve_address(args.listen, local=True))
        self.log = None
        if args.log:  # never through a link or onto a device: a regular file or a new one
            files.start(Path(args.log))
            self.log = open(args.log, "a")  # closed at the end of run()
        self.plant = open_fmu("rig", path)
        self.peer: tuple[str, int] | None = None
        self.link: bytes | None = None  # the session key of the link with the peer
        self.peer_seen = 0.0
        self.ignored = {"invalid": 0, "foreign": 0}
        self.queue: list[tuple[float, int, bytes]] = []  # (send at, order, datagram)
        self.held: bytes | None = None  # a packet kept back to be sent after the next one (reordering)
        self.running = True

    def _welcome(self, packet: pr.Packet, addr: tuple[str, int]) -> None:
        want_in, want_out, session = pr.parse_hello(packet.text)
        if (self.key is None) != (session is None):
            raise pr.ProtocolError("a signed HELLO without a session id")
        ok = all(n in self.offered_in for n in want_in) and all(n in self.offered_out for n in want_out)
        if ok and addr != self.peer:  # a new link; a repeated HELLO of this one is only answered again
            # be ready before saying so: measurements start right after the WELCOME
            self.inputs, self.outputs = want_in, want_out
            self.plant.bind(want_in, want_out)
            self.casts = [from_float(self.types[n]) for n in want_in]
            self.plant.setup(0.0, {})
            self.plant.enter_initialization()
            self.plant.exit_initialization()
            self.command = [0.0] * len(want_in)
            self.cmd_seq, self.cmd_sent, self.have_cmd = 0, 0.0, False
            self.rig_k = 0  # the plant's own time starts at the handshake
            self.seq = 0  # and so do the measurements' sequence numbers
            self.connected = time.perf_counter()  # and --stop-after
            self.link = pr.session_key(self.key, session) if self.key is not None and session else None
        text = pr.signals_text(self.offered_in, self.offered_out)
        flags = 0 if ok else pr.FLAG_FAULT
        welcome = pr.Packet(pr.WELCOME, 0, time.perf_counter(), packet.seq, packet.sent, text=text, flags=flags)
        self.sock.sendto(pr.encode(welcome, self.key), addr)
        if ok:
            self.peer = addr

    def _count(self, kind: str, why: str) -> None:
        self.ignored[kind] += 1
        if self.ignored[kind] <= 3:  # the first few say why; the count says how many
            print(f"slfm hil-emulator: ignored a packet: {why}", file=sys.stderr, flush=True)

    def _receive(self, now: float) -> None:
        while True:
            try:
                data, addr = self.sock.recvfrom(pr.MAX_SIZE)
            except BlockingIOError:
                break
            from_peer = self.peer is not None and addr == self.peer
            if self.peer is not None and not from_peer:
                self._count(
                    "foreign", f"from {addr[0]}:{addr[1]}, while the link with {self.peer[0]}:{self.peer[1]} lasts"
                )
                continue
            # HELLO and WELCOME are signed with the key, the packets of a link with the link's key
            key = self.key if len(data) > 5 and data[5] in pr.TEXT_KINDS else self.link
            try:
                packet = pr.decode(data, key)
                if packet.kind == pr.HELLO:
                    self._welcome(packet, addr)
                    self.peer_seen = now
                    continue
            except pr.ProtocolError as exc:
                self._count("invalid", str(exc))
                continue
            if not from_peer:
                continue  # BYE or COMMAND without a link
            self.peer_seen = now
            if packet.kind == pr.BYE:
                self.running = self.args.serve  # --serve: wait for the next bridge
                self.peer = self.link = None
            elif packet.kind == pr.COMMAND and len(packet.values) == len(self.inputs):
                if self.have_cmd and not pr.newer(packet.seq, self.cmd_seq):
                    continue
                self.command, self.cmd_seq, self.cmd_sent, self.have_cmd = (
                    list(packet.values),
                    packet.seq,
                    packet.sent,
                    True,
                )
                if self.log:
                    self.log.write(
                        f"{time.perf_counter() - self.start:.6f},{packet.flags},"
                        + ",".join(repr(v) for v in packet.values)
                        + "\n"
                    )
                    self.log.flush()
        if self.peer is not None and now - self.peer_seen > self.args.peer_timeout:
            print(
                f"slfm hil-emulator: the link with {self.peer[0]}:{self.peer[1]} ended: "
                f"nothing from it for {self.args.peer_timeout:g} s",
                file=sys.stderr,
                flush=True,
            )
            self.peer = self.link = None

    def _emit(self, data: bytes, now: float) -> None:
        """Send a measurement through the fault knobs: loss, corruption, reordering, latency, jitter."""
        a = self.args
        if self.rng.random() < a.loss:
            return
        if self.rng.random() < a.corrupt:
            b = bytearray(data)
            b[int(self.rng.integers(len(b)))] ^= 0xFF
            data = bytes(b)
        if self.held is None and self.rng.random() < a.reorder:
            self.held = data  # goes out after the next one
            return
        at = now + max((a.latency_ms + a.jitter_ms * self.rng.uniform(-1.0, 1.0)) / 1e3, 0.0)
        self._schedule(at, data)
        if self.held is not None:
            self._schedule(at + 1e-6, self.held)
            self.held = None

    def _schedule(self, at: float, data: bytes) -> None:
        heapq.heappush(self.queue, (at, self._order, data))
        self._order += 1

    def _flush_queue(self, now: float) -> None:
        if self.peer is None:  # the link ended: what was queued for it goes nowhere
            self.queue.clear()
            return
        while self.queue and self.queue[0][0] <= now:
            _, _, data = heapq.heappop(self.queue)
            try:
                self.sock.sendto(data, self.peer)
            except OSError:
                pass

    def run(self) -> int:
        """Serve until BYE, SIGTERM or ``--duration``."""
        a = self.args
        signal.signal(signal.SIGTERM, lambda *_: setattr(self, "running", False))
        print(f"listening on {self.sock.getsockname()[0]}:{self.sock.getsockname()[1]}", flush=True)
        self.sock.setblocking(False)
        if a.fifo_priority:
            # a rig's target runs real-time; without it a loaded machine delays the emulator's wake-ups
            # by milliseconds, which the controller sees as a slower, lagging plant
            granted, note = request_fifo(a.fifo_priority)
            if not granted:
                print(f"slfm hil-emulator: {note}", file=sys.stderr, flush=True)
        self.start = time.perf_counter()
        self._order, self.seq, k = 0, 0, 0
        while self.running:
            deadline = self.start + k * self.h
            now = time.perf_counter()
            if deadline > now:
                time.sleep(deadline - now)
            now = time.perf_counter()
            self._receive(now)
            self._flush_queue(now)
            elapsed = now - self.start
            if a.duration and elapsed > a.duration:
                break
            if self.peer is not None:
                self._step(now, elapsed)
                self._flush_queue(time.perf_counter())  # what is due now leaves now, not a period later
            k += 1
        if self.log:
            self.log.close()
        self.plant.terminate()
        self.plant.close()
        return 0

    def _typed_command(self) -> list[Any]:
        """The command with integer and Boolean inputs as their types again (numbers travel as float64)."""
        return [c(v) if c else v for c, v in zip(self.casts, self.command)]

    def _advance(self) -> list[float] | None:
        """Apply the newest command, step the plant by one period and measure (None: the plant failed)."""
        a = self.args
        self.plant.set_inputs(self._typed_command())
        t = self.rig_k * self.h
        try:
            self.plant.do_step(t, self.h)
        except SimulationError as exc:  # a failed rig falls silent; the bridge's watchdog sees it
            print(f"slfm hil-emulator: {exc}", file=sys.stderr, flush=True)
            return None
        self.rig_k += 1
        y = list(self.plant.get_outputs())
        if a.noise:
            y = [v + a.noise * float(self.rng.standard_normal()) for v in y]
        if a.quantization:
            q = a.quantization
            y = [round(v / q) * q if n in self.quantized else v for v, n in zip(y, self.outputs)]
        return y

    def _step(self, now: float, elapsed: float) -> None:
        """One rig period: apply the newest command, step the plant, send the measurement."""
        a = self.args
        t = self.rig_k * self.h
        y = self._advance()
        if y is None:
            self.peer = None
            return
        if not (a.stop_after and now - self.connected > a.stop_after):
            self.seq += 1
            packet = pr.Packet(pr.MEASUREMENT, self.seq, now, self.cmd_seq, self.cmd_sent, t + self.h, tuple(y))
            self._emit(pr.encode(packet, self.link), now)


def build_parser() -> argparse.ArgumentParser:
    """Options of ``slfm hil-emulator``."""
    p = argparse.ArgumentParser(prog="slfm hil-emulator", description="Run the plant FMU in real time as a HIL rig.")
    p.add_argument(
        "--protocol",
        choices=("slfm", "dcp"),
        default="slfm",
        help="slfm: our HIL protocol (docs/hil-protocol.md, default); dcp: a DCP 1.0 slave over UDP/IPv4",
    )
    p.add_argument("--dcpx", help="dcp: write the slave description (.dcpx) here once the port is bound")
    p.add_argument("--listen", default="127.0.0.1:0", help="HOST:PORT to bind (default 127.0.0.1, any free port)")
    p.add_argument(
        "--plant",
        default="builtin",
        help="the rig's FMU: a file, builtin:NAME, or builtin (the installed plugins' default plant; default)",
    )
    p.add_argument("--rate", type=float, default=1000.0, help="rig loop rate in Hz (default 1000)")
    p.add_argument("--latency-ms", type=float, default=0.0, help="added latency of each measurement (ms)")
    p.add_argument("--jitter-ms", type=float, default=0.0, help="uniform +- jitter on the latency (ms)")
    p.add_argument("--loss", type=float, default=0.0, help="probability a measurement is dropped")
    p.add_argument("--reorder", type=float, default=0.0, help="probability a measurement is sent after the next")
    p.add_argument("--corrupt", type=float, default=0.0, help="probability a byte of a measurement is flipped")
    p.add_argument("--noise", type=float, default=0.0, help="standard deviation of sensor noise (signal units)")
    p.add_argument("--quantization", type=float, default=0.0, help="quantum of --quantize, e.g. 0.00153 rad (4096/rev)")
    p.add_argument(
        "--quantize",
        default="",
        metavar="NAMES",
        help="outputs an encoder measures, comma-separated (quantized by --quantization; the others are not)",
    )
    p.add_argument("--stop-after", type=float, default=0.0, help="stop answering this many seconds after the handshake")
    p.add_argument("--duration", type=float, default=0.0, help="exit after this many seconds (0: until BYE)")
    p.add_argument("--log", help="append every received command to this CSV (time, flags, values)")
    p.add_argument("--seed", type=int, default=0, help="seed of the fault knobs")
    p.add_argument("--key-env", help="environment variable with the link's shared key: authenticate every packet")
    p.add_argument(
        "--peer-timeout",
        type=float,
        default=2.0,
        help="seconds without a packet from the bridge after which its link ends (default 2)",
    )
    p.add_argument("--fail-after", type=float, default=0.0, help="dcp: enter ERROR_HANDLING this many s after STC_run")
    p.add_argument("--nack", help="dcp: answer every PDU of this type (e.g. STC_prepare) with RSP_nack")
    p.add_argument("--offer", help="dcp: describe only these variables, comma-separated (default: all inputs, outputs)")
    p.add_argument(
        "--heartbeat", type=float, default=1.0, help="dcp: heartbeat interval the .dcpx declares, s (0: not monitored)"
    )
    p.add_argument("--serve", action="store_true", help="after a bridge's BYE, wait for the next one (default: exit)")
    p.add_argument(
        "--fifo-priority",
        type=int,
        default=10,
        help="SCHED_FIFO priority to ask for, 1 to 99 (default 10, the bridge pacer's; 0: do not ask)",
    )
    return p


_BOUNDS = {  # option: (lowest, highest, what it is); every value must also be finite
    "rate": (1e-3, 1e5, "a rate in Hz"),
    "latency_ms": (0.0, 1e4, "milliseconds"),
    "jitter_ms": (0.0, 1e4, "milliseconds"),
    "loss": (0.0, 1.0, "a probability"),
    "reorder": (0.0, 1.0, "a probability"),
    "corrupt": (0.0, 1.0, "a probability"),
    "noise": (0.0, 1e6, "a standard deviation"),
    "quantization": (0.0, 1e6, "a quantum"),
    "stop_after": (0.0, 1e7, "seconds"),
    "duration": (0.0, 1e7, "seconds"),
    "peer_timeout": (1e-3, 1e5, "seconds"),
    "fifo_priority": (0, 99, "a priority"),
    "fail_after": (0.0, 1e7, "seconds"),
    "heartbeat": (0.0, 1e4, "seconds"),
}


def _names(text: str | list[str]) -> list[str]:
    """Names from a comma-separated option (a list from a scenario's emulator options)."""
    items = text if isinstance(text, list) else text.split(",")
    return [str(n).strip() for n in items if str(n).strip()]


def check_options(args: argparse.Namespace) -> str | None:
    """What is wrong with the options (the first problem), or None."""
    for name, (low, high, what) in _BOUNDS.items():
        value = getattr(args, name)
        if not (math.isfinite(value) and low <= value <= high):
            return f"--{name.replace('_', '-')}: expected {what} from {low:g} to {high:g}, found {value!r}"
    if args.quantization and not _names(args.quantize):
        return "--quantization: name the outputs it applies to with --quantize NAMES"
    try:
        resolve_address(args.listen, local=True)
    except ValueError as exc:
        return f"--listen: {exc}"
    try:
        link_key(args.key_env)
    except InputError as exc:
        return f"--key-env: {exc}"
    if args.nack:
        from orchestrator.slaves.dcp.pdu import NAMES

        if args.nack not in NAMES.values():
            return f"--nack: expected a PDU name such as STC_prepare, found {args.nack!r}"
    return None
