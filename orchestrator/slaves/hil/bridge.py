"""The hardware I/O bridge: a slave with the plant's interface whose values travel to a rig over UDP.

Lifecycle (ros2_control style, mapped onto the slave interface):

- configure (``setup``): open a loopback socket (another address only when one is given), start
  the emulator if the scenario asks for one, handshake: HELLO with the signals the scenario
  uses, WELCOME with the signals the rig offers; a rig offering other signals is refused with
  both lists, a rig that does not answer within ``configure_timeout`` is an error;
- active (``set_inputs`` / ``do_step`` / ``get_outputs``): each step sends one COMMAND; the
  newest valid MEASUREMENT is used, stale, reordered, wrong-sized or corrupt packets are counted
  and dropped, the last value is held on a loss, round-trip time is measured from the echo. A
  measurement is accepted only if its sequence number is at most :data:`WINDOW` ahead of the last
  one; a stream that jumps (a rig that restarted) is followed after :data:`RESYNC` consecutive
  packets agree, never after one. With ``key_env``, every packet is authenticated (HMAC) and one
  without a valid tag is counted and dropped before anything in it is used;
- finish: a run that never received a measurement is a failure, not a result;
- watchdog: ``misses`` consecutive steps without a new measurement (counted once measurements
  flow), or ``timeout`` seconds without one (from the first step), trip the bridge: it sends the
  safe command (zero) and latches it, and the run stops with a WatchdogError naming what tripped
  and when;
- deactivate (``terminate``): safe command, BYE, socket closed, emulator stopped.
"""

from __future__ import annotations

import os
import secrets
import subprocess
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from orchestrator import procs
from orchestrator.engine.slave import Variable
from orchestrator.errors import InputError, SimulationError, WatchdogError
from orchestrator.settings import from_mapping, setting
from orchestrator.slaves.hil import protocol as pr
from orchestrator.slaves.hil.link_slave import LinkSlave
from orchestrator.slaves.hil.transport import UdpLink, parse_address, resolve_address
from orchestrator.slaves.hil.watchdog import Liveness

__all__ = ["HILSettings", "HILSlave", "Watchdog", "link_key", "parse_address", "resolve_address"]


@dataclass(frozen=True)
class Watchdog:
    """When the bridge gives up on a rig that falls silent (and sends the safe command)."""

    misses: int = setting(20, "consecutive steps without a new measurement (counted once measurements flow)", ge=1)
    timeout: float = setting(0.1, "seconds without any measurement, counted from the first step", gt=0.0)


@dataclass(frozen=True)
class HILSettings:
    """The link to a rig, or to the emulator the bridge starts, over the HIL protocol (docs/hil-protocol.md)."""

    address: str | None = setting(None, "HOST:PORT of the rig")
    bind: str = setting("127.0.0.1:0", "local HOST:PORT to send from (default: loopback, any free port)")
    configure_timeout: float = setting(2.0, "seconds to wait for the rig's answer to the handshake", gt=0.0)
    watchdog: Watchdog = setting(Watchdog(), "when a silent rig trips the bridge into its safe state")
    emulator: dict[str, Any] | None = setting(None, "options of slfm hil-emulator, started on a free loopback port")
    key_env: str | None = setting(
        None, "environment variable holding the link's shared key: every packet is then authenticated (HMAC-SHA256)"
    )


WINDOW = 1024
"""Sequence numbers a measurement may be ahead of the last accepted one (a second of losses at 1 kHz)."""

RESYNC = 5
"""Consecutive packets outside the window that must agree before the bridge follows them."""

KEY_ENV_CHILD = "SLFM_HIL_KEY"
"""The variable through which a bridge hands its key to the emulator it starts (never on a command line)."""


def link_key(name: str | None) -> bytes | None:
    """The key in environment variable ``name`` (None without a name).

    Raises
    ------
    InputError
        The variable is not set, or is shorter than 16 characters.
    """
    if not name:
        return None
    value = os.environ.get(name)
    if value is None:
        raise InputError(f"hil.key_env: the environment variable {name} is not set")
    if len(value) < 16:
        raise InputError(f"hil.key_env: the key in {name} has {len(value)} characters; at least 16 are needed")
    return value.encode("utf-8")


class HILSlave(LinkSlave):
    """A rig (or its emulator) behind the UDP protocol, standing in for a plant slave.

    Parameters
    ----------
    name : str
    variables : mapping
        The interface it stands in for (the plant FMU's variables).
    config : mapping
        The scenario's ``hil`` section (:class:`HILSettings`; defaults there).
    """

    def __init__(self, name: str, variables: Mapping[str, Variable], config: Mapping[str, Any]) -> None:
        super().__init__(name, variables)
        self.settings = from_mapping(HILSettings, dict(config))
        self.misses_limit = self.settings.watchdog.misses
        self.timeout = self.settings.watchdog.timeout
        self.configure_timeout = self.settings.configure_timeout
        self._sock: UdpLink | None = None
        self._emulator: subprocess.Popen | None = None
        self._inputs: list[str] = []
        self._outputs: list[str] = []
        self._t = 0.0

    # ------------------------------------------------------------------ interface

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        self.close()
        self._t = t0
        self._seq = 0
        self._last_rx_seq = 0
        self._last_rx_sent = 0.0
        self._have_rx = False
        self._command = [0.0] * len(self._inputs)
        self._y: list[Any] = [self._variables[n].start or 0.0 for n in self._outputs]
        self._fresh = False
        self._tripped = False
        # gaps: sequence numbers skipped when a newer packet was accepted; late: packets that came after a
        # newer one (dropped as stale); lost = gaps - late is what never arrived.
        self.stats = {
            "received": 0,
            "gaps": 0,
            "late": 0,
            "invalid": 0,
            "out_of_window": 0,
            "resyncs": 0,
            "sent": 0,
            "max_missed_in_a_row": 0,
        }
        self._jump: tuple[int, int] | None = None  # (last seq, count) of packets outside the window
        self._key = link_key(self.settings.key_env)
        self._link: bytes | None = None  # the session key of this link once the handshake is done
        self._rtt: list[float] = []
        if values:
            self._log.append(f"{len(values)} parameter/start values are not sent to a rig: {', '.join(values)}")
        address = self.settings.address or ""
        if self.settings.emulator is not None:
            address = self._start_emulator()
        try:
            self._sock = UdpLink(address, self.settings.bind)
        except (ValueError, OSError) as exc:
            raise SimulationError(self.name, self._t, f"cannot open the link to {address}: {exc}") from None
        self.rig = self._sock.peer
        self._handshake()
        self._liveness = Liveness(self.misses_limit, self.timeout)

    def _start_emulator(self) -> str:
        emu = self.settings.emulator or {}
        args = [sys.executable, "-m", "orchestrator.slaves.hil.emulator", "--listen", "127.0.0.1:0"]
        for key, value in emu.items():
            text = ",".join(map(str, value)) if isinstance(value, list) else str(value)
            args += [f"--{key.replace('_', '-')}", text]
        env = None
        if self._key is not None:
            args += ["--key-env", KEY_ENV_CHILD]
            env = {**os.environ, KEY_ENV_CHILD: self._key.decode("utf-8")}
        self._emulator = emulator = procs.popen(
            args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
        )
        assert emulator.stdout is not None and emulator.stderr is not None  # both are pipes
        line = emulator.stdout.readline()
        if not line.startswith("listening on "):
            err = emulator.stderr.read() if emulator.poll() is not None else ""
            raise SimulationError(self.name, self._t, f"the HIL emulator did not start: {line.strip()} {err.strip()}")
        return line.split("listening on ", 1)[1].strip()

    def _handshake(self) -> None:
        session = secrets.token_hex(16) if self._key is not None else None
        text = pr.signals_text(self._inputs, self._outputs, session)
        hello = pr.encode(pr.Packet(pr.HELLO, 0, time.perf_counter(), text=text), self._key)
        deadline = time.perf_counter() + self.configure_timeout
        link = self._sock
        assert link is not None  # opened by setup before the handshake
        refused = ""  # the last answer that was not a usable WELCOME
        while time.perf_counter() < deadline:
            link.send(hello)
            data = link.wait(pr.MAX_SIZE, 0.05)
            if data is None:
                continue
            try:
                packet = pr.decode(data, self._key)
                if packet.kind != pr.WELCOME:
                    continue
                rig_in, rig_out = pr.parse_signals(packet.text)
            except pr.ProtocolError as exc:  # malformed, forged or unsigned: counted, and the wait goes on
                self.stats["invalid"] += 1
                refused = str(exc)
                continue
            missing_in = [n for n in self._inputs if n not in rig_in]
            missing_out = [n for n in self._outputs if n not in rig_out]
            if missing_in or missing_out or packet.flags & pr.FLAG_FAULT:
                raise SimulationError(
                    self.name,
                    self._t,
                    f"the rig at {self.rig[0]}:{self.rig[1]} declares inputs [{', '.join(rig_in)}] and outputs "
                    f"[{', '.join(rig_out)}] but the scenario needs inputs [{', '.join(self._inputs)}] and outputs "
                    f"[{', '.join(self._outputs)}] (missing: {', '.join(missing_in + missing_out)})",
                )
            if session is not None and self._key is not None:  # a session exactly when there is a key
                self._link = pr.session_key(self._key, session)
            self._log.append(f"handshake with {self.rig[0]}:{self.rig[1]}: in={rig_in} out={rig_out}")
            return
        invalid = self.stats["invalid"]
        why = f" ({invalid} invalid answers; the last: {refused})" if invalid else ""
        raise SimulationError(
            self.name,
            self._t,
            f"the rig at {self.rig[0]}:{self.rig[1]} did not answer the handshake within "
            f"{self.configure_timeout:g} s{why}",
        )

    def set_inputs(self, values: Sequence[float]) -> None:
        if not self._tripped:
            self._command = list(values)

    def _drain(self) -> None:
        """Read every waiting datagram; keep the newest valid measurement."""
        sock = self._sock
        assert sock is not None  # open from setup to close
        while True:
            data = sock.receive(pr.MAX_SIZE)
            if data is None:  # nothing waiting, or the rig's port is closed (ICMP): a miss, not a crash
                return
            try:
                packet = pr.decode(data, self._link)
            except pr.ProtocolError as exc:
                self.stats["invalid"] += 1
                if self.stats["invalid"] <= 3:
                    self._log.append(f"dropped an invalid packet: {exc}")
                continue
            if packet.kind != pr.MEASUREMENT or len(packet.values) != len(self._outputs):
                self.stats["invalid"] += 1
                continue
            ahead = (packet.seq - self._last_rx_seq) & 0xFFFFFFFF
            if 0 < ahead <= WINDOW:
                self.stats["gaps"] += ahead - 1
                self._jump = None
            elif not self._follow(packet.seq, ahead):
                continue
            self._have_rx = True
            self._last_rx_seq, self._last_rx_sent = packet.seq, packet.sent
            values = packet.values
            self._y = [c(v) if c else v for c, v in zip(self._casts, values)] if self._typed else list(values)
            self._fresh = True
            self.stats["received"] += 1
            now = time.perf_counter()
            self._liveness.received(now)
            if packet.echo_sent > 0.0:
                self._rtt.append(now - packet.echo_sent)

    def _follow(self, seq: int, ahead: int) -> bool:
        """A measurement outside the window: True once :data:`RESYNC` such packets in a row agree."""
        last, count = self._jump or (None, 0)
        count = count + 1 if last is not None and 0 < (seq - last) & 0xFFFFFFFF <= WINDOW else 1
        self._jump = (seq, count)
        if count >= RESYNC:
            self.stats["resyncs"] += 1
            self._jump = None
            self._log.append(f"followed the rig's sequence to {seq} after {RESYNC} packets agreed")
            return True
        self.stats["late" if ahead == 0 or ahead >= 0x80000000 else "out_of_window"] += 1
        return False

    def get_outputs(self) -> Sequence[float]:
        self._drain()
        return self._y

    def _send(self, values: Sequence[float], flags: int = 0, kind: int = pr.COMMAND) -> None:
        self._seq += 1
        packet = pr.Packet(
            kind,
            self._seq,
            time.perf_counter(),
            self._last_rx_seq,
            self._last_rx_sent,
            self._t,
            tuple(values),
            flags=flags,
        )
        assert self._sock is not None  # a bridge sends only while it is set up
        if self._sock.send(pr.encode(packet, self._link)):  # nobody listens: the watchdog decides
            self.stats["sent"] += 1

    def do_step(self, t: float, h: float) -> None:
        self._t = t
        self._send(self._command)
        # Consecutive misses count once measurements flow; before the first, the timeout alone applies.
        why = self._liveness.step(self._fresh, self._have_rx, time.perf_counter())
        self.stats["max_missed_in_a_row"] = self._liveness.max_missed
        self._fresh = False
        if why:
            self.trip()
            raise WatchdogError(self.name, t, f"watchdog tripped: {why}; the safe command (zero) was sent")

    def finish(self, t: float) -> None:
        if self.stats["received"] == 0:
            dropped = {k: self.stats[k] for k in ("invalid", "late", "out_of_window") if self.stats[k]}
            detail = f"; dropped: {dropped}" if dropped else ""
            raise SimulationError(
                self.name,
                t,
                f"no measurement arrived from the rig during the run ({self.stats['sent']} commands sent{detail}): "
                "the recorded outputs are start values, not measurements",
            )

    def trip(self) -> None:
        """Enter the safe state: zero command, latched until the next setup."""
        self._tripped = True
        self._command = [0.0] * len(self._inputs)
        for _ in range(3):  # UDP: say it more than once
            self._send(self._command, pr.FLAG_SAFE)

    def terminate(self) -> None:
        if self._sock is not None:
            self._send([0.0] * len(self._inputs), pr.FLAG_SAFE)
            self._send([], kind=pr.BYE)
        self.close()

    def close(self) -> None:
        """Close the socket and stop an emulator this bridge started."""
        if self._sock is not None:
            self._sock.close()
            self._sock = None
        if self._emulator is not None:
            self._emulator.terminate()
            try:
                self._emulator.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self._emulator.kill()
            self._emulator = None

    def report(self) -> dict[str, dict[str, float]]:
        rtt = np.array(self._rtt) * 1e3
        out = {f"{k}": float(v) for k, v in self.stats.items()}
        out["lost"] = float(max(self.stats["gaps"] - self.stats["late"], 0))
        if len(rtt):
            out.update(
                rtt_ms_p50=float(np.median(rtt)), rtt_ms_p99=float(np.percentile(rtt, 99)), rtt_ms_max=float(rtt.max())
            )
        out["watchdog_tripped"] = float(self._tripped)
        return {"hil": out}
