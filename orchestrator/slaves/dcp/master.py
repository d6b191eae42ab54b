"""``type: dcp``: a DCP 1.0 master for one slave over UDP/IPv4, standing in for a plant slave.

Lifecycle, mapped onto the slave interface:

- setup: read the slave's description (a .dcpx, or the one the emulator writes when the scenario
  starts it), open the link (loopback unless ``bind`` names another interface; PDUs from any address
  but the slave's control address are never seen), then STC_register, CFG_time_res, CFG_steps,
  CFG_scope, CFG_input and CFG_output per position, CFG_source/target_network_information,
  STC_prepare and STC_configure, each answered RSP_ack and each state reached (NTF_state_changed)
  before the next;
- exit_initialization: the inputs as DAT_input_output, STC_initialize and STC_send_outputs when the
  slave offers outputs in initialization (the t0 outputs), then STC_run twice (SYNCHRONIZING,
  SYNCHRONIZED, RUNNING);
- each step, SRT: the inputs go out as one DAT_input_output, the newest valid output PDU is used
  (16-bit sequence ids, wrap-aware, within :data:`~orchestrator.slaves.hil.bridge.WINDOW`); the
  slave runs on its own clock, our real-time pacing drives the exchange. NRT: inputs, STC_do_step,
  COMPUTED, STC_send_outputs, the outputs, RUNNING: lock-step and deterministic;
- heartbeat: INF_state every ``heartbeat`` seconds; its RSP_state_ack gives the round trip and the
  state. A slave in ERROR_HANDLING or ERROR_RESOLVED ends the run with its state and error code
  (INF_error); a RSP_nack ends it with the PDU refused and the error code; a slave that does not
  answer within ``configure_timeout`` ends it with the request and the state it was in;
- watchdog and safe state as for our protocol (:class:`~orchestrator.slaves.hil.watchdog.Liveness`);
- terminate (also after a failure and on Ctrl-C): zero inputs, STC_stop, STC_deregister.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import threading
import time
import uuid as uuidlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from orchestrator import procs
from orchestrator.engine.slave import Variable
from orchestrator.errors import ProtocolError, SimulationError, WatchdogError
from orchestrator.settings import from_mapping, setting
from orchestrator.slaves.dcp import description as dd
from orchestrator.slaves.dcp import pdu as dp
from orchestrator.slaves.hil.bridge import RESYNC, WINDOW, Watchdog
from orchestrator.slaves.hil.link_slave import LinkSlave
from orchestrator.slaves.hil.transport import UdpLink
from orchestrator.slaves.hil.watchdog import Liveness

S = dp.STATE
IN_ID, OUT_ID = 1, 2  # data ids: inputs (master to slave), outputs (slave to master)
DCP_ID = 1  # the id the master gives its one slave


@dataclass(frozen=True)
class DCPSettings:
    """The link to a DCP slave over UDP/IPv4 (docs/hil-protocol.md, DCP section)."""

    description: str | None = setting(None, "the slave's .dcpx file, or a zip holding one (relative to this file)")
    address: str | None = setting(None, "HOST:PORT of the slave's control channel (default: the description's)")
    bind: str = setting("127.0.0.1:0", "local HOST:PORT to send from (default: loopback, any free port)")
    mode: str = setting(
        "SRT", "SRT: the slave runs on its own clock, paced; NRT: lock-step STC_do_step", choices=("SRT", "NRT")
    )
    configure_timeout: float = setting(2.0, "seconds to wait for each answer of the slave outside the run", gt=0.0)
    heartbeat: float = setting(0.05, "seconds between INF_state heartbeats (their round trip is reported)", gt=0.0)
    watchdog: Watchdog = setting(Watchdog(), "when a silent slave trips the bridge into its safe state")
    emulator: dict[str, Any] | None = setting(
        None, "options of slfm hil-emulator --protocol dcp, started on a free loopback port with the slave's fmu"
    )


class DCPError(SimulationError):
    """The DCP slave refused a request, fell into an error state or did not answer (named, with codes)."""


class DCPSlave(LinkSlave):
    """A DCP slave behind this master, standing in for a plant slave.

    Parameters
    ----------
    name : str
    variables : mapping
        The interface the scenario was validated against.
    config : mapping
        The scenario's ``dcp`` section (:class:`DCPSettings`), plus ``step`` (the communication step, s)
        and, with an emulator, ``plant`` (its FMU).
    """

    def __init__(self, name: str, variables: Mapping[str, Variable], config: Mapping[str, Any]) -> None:
        super().__init__(name, variables)
        config = dict(config)
        self.step = float(config.pop("step", 0.0))
        self.plant = config.pop("plant", None)
        self.settings = from_mapping(DCPSettings, config)
        self.nrt = self.settings.mode == "NRT"
        self._link: UdpLink | None = None
        self._emulator: subprocess.Popen | None = None
        self._tmp: str | None = None
        self._inputs: list[str] = []
        self._outputs: list[str] = []
        self._t = 0.0
        self.state: int | None = None
        self._lock = threading.Lock()  # the control sequence id, shared with the keep-alive thread
        self._idle: tuple[threading.Thread, threading.Event] | None = None

    # ------------------------------------------------------------------ interface

    def setup(self, t0: float, values: Mapping[str, Any]) -> None:
        self.close()
        self._t = t0
        self.state = None
        self._seq = int.from_bytes(uuidlib.uuid4().bytes[:2], "little")  # any start; each request one more
        self._in_seq = 0
        self._last_rx_seq = 0
        self._have_rx = False
        self._fresh = False
        self._tripped = False
        self._jump: tuple[int, int] | None = None
        self._answer: dp.Pdu | None = None
        self._awaiting = -1
        self._heartbeat: tuple[int, float] | None = None  # (seq, sent) of the INF_state in flight
        self._idle_beats: set[int] = set()  # sequence ids of the keep-alive INF_state PDUs
        self._next_heartbeat = 0.0
        self._error_state: int | None = None
        self._running = False
        self._rtt: list[float] = []
        self._step_ms: list[float] = []
        self.stats = {
            "received": 0,
            "gaps": 0,
            "late": 0,
            "invalid": 0,
            "out_of_window": 0,
            "resyncs": 0,
            "sent": 0,
            "max_missed_in_a_row": 0,
            "heartbeats": 0,
        }
        self._command = [_number(self._variables[n].start) for n in self._inputs]
        self._y: list[Any] = [_number(self._variables[n].start) for n in self._outputs]
        if values:
            self._log.append(f"{len(values)} parameter/start values are not sent to a DCP slave: {', '.join(values)}")
        desc = self._description()
        self.desc = desc
        address = self.settings.address or f"{desc.host}:{desc.port}"
        try:
            self._link = UdpLink(address, self.settings.bind)
        except (ValueError, OSError) as exc:
            raise DCPError(self.name, self._t, f"cannot open the link to the DCP slave at {address}: {exc}") from None
        self.where = f"{self._link.peer[0]}:{self._link.peer[1]}"
        self._plan(desc)
        self._configure(desc)
        self._liveness = Liveness(self.settings.watchdog.misses, self.settings.watchdog.timeout)

    def _description(self) -> dd.Description:
        if self.settings.emulator is not None:
            return self._start_emulator()
        assert self.settings.description, "the validator requires a description or an emulator"
        try:
            return dd.read(Path(self.settings.description))
        except dd.DescriptionError as exc:
            raise DCPError(self.name, self._t, str(exc)) from None

    def _start_emulator(self) -> dd.Description:
        self._tmp = tempfile.mkdtemp(prefix="slfm-dcp-")
        dcpx = Path(self._tmp) / "slave.dcpx"
        args = [sys.executable, "-m", "orchestrator.slaves.hil.emulator", "--protocol", "dcp"]
        args += ["--listen", "127.0.0.1:0", "--dcpx", str(dcpx), "--plant", str(self.plant)]
        for key, value in (self.settings.emulator or {}).items():
            text = ",".join(map(str, value)) if isinstance(value, list) else str(value)
            args += [f"--{key.replace('_', '-')}", text]
        self._emulator = procs.popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self._emulator.stdout.readline() if self._emulator.stdout else ""
        if not line.startswith("listening on "):
            err = self._emulator.stderr.read() if self._emulator.poll() is not None and self._emulator.stderr else ""
            raise DCPError(self.name, self._t, f"the DCP slave did not start: {line.strip()} {err.strip()}")
        try:
            return dd.read(dcpx)
        except dd.DescriptionError as exc:
            raise DCPError(self.name, self._t, f"the DCP slave wrote an unusable description: {exc}") from None

    def _plan(self, desc: dd.Description) -> None:
        """Value references, DCP data types and the time resolution of this run, checked against the slave."""
        problems = []
        for names, causality in ((self._inputs, "input"), (self._outputs, "output")):
            for n in names:
                v = desc.variables.get(n)
                if v is None or v.causality != causality:
                    problems.append(f"no {causality} {n!r}")
        mode = "NRT" if self.nrt else "SRT"
        if mode not in desc.op_modes:
            problems.append(f"op mode {mode} not offered (it offers {', '.join(desc.op_modes) or 'none'})")
        res = desc.steps_for(self.step) if self.step > 0 else None
        if res is None:
            problems.append(f"no time resolution fits the step of {self.step:g} s")
        if problems:
            offered = ", ".join(f"{v.name} ({v.causality})" for v in desc.variables.values())
            raise DCPError(
                self.name,
                self._t,
                f"the DCP slave described in {desc.file} does not fit the scenario: {'; '.join(problems)} "
                f"(it declares {offered or 'no variables'})",
            )
        assert res is not None
        self.numerator, self.denominator, self.steps = res
        self.in_vars = [desc.variables[n] for n in self._inputs]
        self.out_vars = [desc.variables[n] for n in self._outputs]
        self.in_types = [v.data_type for v in self.in_vars]
        self.in_fmt = dp.payload_format(self.in_types)
        self.out_fmt = dp.payload_format([v.data_type for v in self.out_vars])
        self.init_outputs = bool(self.out_vars) and all(v.initialization for v in self.out_vars)

    # ------------------------------------------------------------------ requests
    def _send(self, pdu: dp.Pdu) -> bool:
        assert self._link is not None
        return self._link.send(dp.encode(pdu))

    def _received(self) -> dp.Pdu | None:
        """The answer to the request awaited, once _pump has received it."""
        return self._answer

    def _request(self, kind: int, timeout: float | None = None, **fields: int | bytes) -> dp.Pdu:
        """Send one request and wait for its answer; raise DCPError on RSP_nack or silence."""
        with self._lock:
            self._seq = (self._seq + 1) & 0xFFFF
            pdu = dp.make(kind, seq=self._seq, receiver=DCP_ID, **fields)
        self._awaiting, self._answer = self._seq, None
        timeout = self.settings.configure_timeout if timeout is None else timeout
        deadline = time.perf_counter() + timeout
        resend = kind == dp.STC_REGISTER  # only registration repeats (every other request has a new id)
        self._send(pdu)
        next_send = time.perf_counter() + 0.05
        while (answer := self._received()) is None:
            now = time.perf_counter()
            if now >= deadline:
                raise DCPError(
                    self.name,
                    self._t,
                    f"the DCP slave at {self.where} did not answer {pdu.name} within {timeout:g} s "
                    f"(its last state: {self._state_text()})",
                )
            if resend and now >= next_send:
                self._send(pdu)
                next_send = now + 0.05
            self._pump(min(deadline, next_send if resend else deadline) - now)
        self._awaiting = -1
        if answer.type == dp.RSP_NACK:
            raise DCPError(
                self.name,
                self._t,
                f"the DCP slave at {self.where} answered {pdu.name} with RSP_nack: {dp.error_name(answer['error'])} "
                f"(its state: {self._state_text()})",
            )
        return answer

    def _await(self, target: int, timeout: float | None = None, what: str = "") -> None:
        """Wait until the slave notifies state ``target``."""
        timeout = self.settings.configure_timeout if timeout is None else timeout
        deadline = time.perf_counter() + timeout
        while self.state != target:
            self._raise_on_error()
            now = time.perf_counter()
            if now >= deadline:
                raise DCPError(
                    self.name,
                    self._t,
                    f"the DCP slave at {self.where} did not reach {dp.state_name(target)}{what} within "
                    f"{timeout:g} s (its last state: {self._state_text()})",
                )
            self._pump(deadline - now)
        self._raise_on_error()

    def _state_text(self) -> str:
        return "none notified" if self.state is None else dp.state_name(self.state)

    def _pump(self, timeout: float) -> None:
        """Handle what arrives within ``timeout`` seconds (at least one datagram if one comes)."""
        assert self._link is not None
        data = self._link.wait(dp.MAX_SIZE + 1, timeout)
        while data is not None:
            self._handle(data)
            data = self._link.receive(dp.MAX_SIZE + 1)

    def _handle(self, data: bytes) -> None:
        try:
            pdu = dp.decode(data)
        except ProtocolError as exc:
            self._invalid(str(exc))
            return
        kind = pdu.type
        if kind == dp.DAT_INPUT_OUTPUT:
            self._data(pdu)
        elif kind == dp.NTF_STATE_CHANGED and pdu["sender"] == DCP_ID:
            self.state = pdu["state"]
            if self.state in dp.ERROR_STATES:
                self._error_state = self.state
        elif kind == dp.RSP_STATE_ACK and (
            (self._heartbeat and pdu["seq"] == self._heartbeat[0]) or pdu["seq"] in self._idle_beats
        ):
            if self._heartbeat and pdu["seq"] == self._heartbeat[0]:
                self._rtt.append(time.perf_counter() - self._heartbeat[1])
                self._heartbeat = None
            self._idle_beats.discard(pdu["seq"])
            self.state = pdu["state"]
            if self.state in dp.ERROR_STATES:
                self._error_state = self.state
        elif kind in (dp.RSP_ACK, dp.RSP_NACK, dp.RSP_STATE_ACK, dp.RSP_ERROR_ACK) and pdu["seq"] == self._awaiting:
            self._answer = pdu
        else:
            self._invalid(f"unexpected {pdu.name} {dict(pdu.fields)}")

    def _invalid(self, why: str) -> None:
        self.stats["invalid"] += 1
        if self.stats["invalid"] <= 3:
            self._log.append(f"dropped a PDU: {why}")

    def _data(self, pdu: dp.Pdu) -> None:
        if pdu["data_id"] != OUT_ID:
            self._invalid(f"DAT_input_output for data id {pdu['data_id']}")
            return
        try:
            values = dp.unpack_values(self.out_fmt, pdu.payload)
        except ProtocolError as exc:
            self._invalid(str(exc))
            return
        seq = pdu["seq"]
        if not self._have_rx:
            self._last_rx_seq = (seq - 1) & 0xFFFF
        ahead = dp.ahead(seq, self._last_rx_seq)
        if 0 < ahead <= WINDOW:
            self.stats["gaps"] += ahead - 1
            self._jump = None
        elif not self._follow(seq, ahead):
            return
        self._have_rx = True
        self._last_rx_seq = seq
        self._y = [c(v) if c else v for c, v in zip(self._casts, values)] if self._typed else list(values)
        self._fresh = True
        self.stats["received"] += 1
        if hasattr(self, "_liveness"):
            self._liveness.received(time.perf_counter())

    def _follow(self, seq: int, ahead: int) -> bool:
        """An output PDU outside the window: True once :data:`RESYNC` such PDUs in a row agree."""
        last, count = self._jump or (None, 0)
        count = count + 1 if last is not None and 0 < dp.ahead(seq, last) <= WINDOW else 1
        self._jump = (seq, count)
        if count >= RESYNC:
            self.stats["resyncs"] += 1
            self._jump = None
            self._log.append(f"followed the slave's sequence to {seq} after {RESYNC} PDUs agreed")
            return True
        self.stats["late" if ahead == 0 or ahead >= 0x8000 else "out_of_window"] += 1
        return False

    def _raise_on_error(self) -> None:
        if self._error_state is None:
            return
        state, self._error_state = self._error_state, None
        code = "unknown (no RSP_error_ack)"
        try:
            answer = self._request(dp.INF_ERROR, timeout=min(self.settings.configure_timeout, 0.5))
            if answer.type == dp.RSP_ERROR_ACK:
                code = dp.error_name(answer["error"])
        except DCPError:
            pass
        raise DCPError(
            self.name, self._t, f"the DCP slave at {self.where} entered {dp.state_name(state)}: error {code}"
        )

    # ------------------------------------------------------------------ configuration
    def _configure(self, desc: dd.Description) -> None:
        assert self._link is not None
        uuid = uuidlib.UUID(desc.uuid).bytes
        mode = dp.OP_MODE["NRT" if self.nrt else "SRT"]
        self._request(dp.STC_REGISTER, state=S["ALIVE"], uuid=uuid, op_mode=mode, major=dp.MAJOR, minor=dp.MINOR)
        self._await(S["CONFIGURATION"])
        self._request(dp.CFG_TIME_RES, numerator=self.numerator, denominator=self.denominator)
        self._request(dp.CFG_STEPS, steps=self.steps, data_id=OUT_ID)
        if self.in_vars:
            self._request(dp.CFG_SCOPE, data_id=IN_ID, scope=0)
        self._request(dp.CFG_SCOPE, data_id=OUT_ID, scope=0)
        for pos, v in enumerate(self.in_vars):
            self._request(dp.CFG_INPUT, data_id=IN_ID, pos=pos, target_vr=v.vr, source_data_type=v.data_type)
        for pos, v in enumerate(self.out_vars):
            self._request(dp.CFG_OUTPUT, data_id=OUT_ID, pos=pos, source_vr=v.vr)
        host, port = self._link.local
        slave_host, slave_port = self._link.peer
        if self.in_vars:
            self._request(
                dp.CFG_SOURCE_NETWORK_INFORMATION,
                data_id=IN_ID,
                transport=dp.UDP_IPV4,
                port=slave_port,
                ip=dp.ip_to_int(slave_host),
            )
        self._request(
            dp.CFG_TARGET_NETWORK_INFORMATION, data_id=OUT_ID, transport=dp.UDP_IPV4, port=port, ip=dp.ip_to_int(host)
        )
        self._request(dp.STC_PREPARE, state=S["CONFIGURATION"])
        self._await(S["PREPARED"])
        self._request(dp.STC_CONFIGURE, state=S["PREPARED"])
        self._await(S["CONFIGURED"])
        self._log.append(
            f"registered and configured the DCP slave {desc.name!r} at {self.where} ({self.settings.mode}, "
            f"resolution {self.numerator}/{self.denominator} s, {self.steps} per step)"
        )

    def exit_initialization(self) -> None:
        self._send_inputs()
        if self.init_outputs:
            self._request(dp.STC_INITIALIZE, state=S["CONFIGURED"])
            self._await(S["INITIALIZED"])
            self._fresh = False
            self._request(dp.STC_SEND_OUTPUTS, state=S["INITIALIZED"])
            self._await(S["CONFIGURED"])
            self._wait_fresh(self.settings.configure_timeout)
        self._fresh = self.init_outputs and self._have_rx
        self._running = False
        self._keep_alive()

    def _keep_alive(self) -> None:
        """INF_state from a thread until the first step: the engine's start-up between initialization and
        the first step may outlast the heartbeat interval the slave monitors."""
        stop = threading.Event()
        interval = min(self.settings.heartbeat * 5, (self.desc.heartbeat or 1.0) / 4, 0.25)

        def beat() -> None:
            while not stop.wait(interval):
                with self._lock:
                    self._seq = (self._seq + 1) & 0xFFFF
                    self._idle_beats.add(self._seq)
                    self._send(dp.make(dp.INF_STATE, seq=self._seq, receiver=DCP_ID))

        thread = threading.Thread(target=beat, name=f"dcp-keep-alive-{self.name}", daemon=True)
        thread.start()
        self._idle = (thread, stop)

    def _stop_keep_alive(self) -> None:
        if self._idle is not None:
            thread, stop = self._idle
            stop.set()
            thread.join()
            self._idle = None

    def _start(self) -> None:
        """STC_run twice, at the first step: the slave's clock starts with our paced loop, not before it
        (a slave sending for the engine's start-up time would fill the socket's buffer)."""
        self._stop_keep_alive()
        fresh = self._fresh
        self._request(dp.STC_RUN, state=S["CONFIGURED"], start_time=0)
        self._await(S["SYNCHRONIZED"])
        self._request(dp.STC_RUN, state=S["SYNCHRONIZED"], start_time=0)
        self._await(S["RUNNING"])
        self._running = True
        # the silence timer starts with the run, not with the outputs of initialization
        self._liveness = Liveness(self.settings.watchdog.misses, self.settings.watchdog.timeout)
        self._fresh = fresh or self._fresh

    def _wait_fresh(self, timeout: float) -> bool:
        deadline = time.perf_counter() + timeout
        while not self._fresh:
            now = time.perf_counter()
            if now >= deadline:
                return False
            self._pump(deadline - now)
        return True

    # ------------------------------------------------------------------ the run
    def set_inputs(self, values: Sequence[float]) -> None:
        if not self._tripped:
            self._command = list(values)

    def _send_inputs(self) -> None:
        if not self.in_vars:
            return
        self._in_seq = (self._in_seq + 1) & 0xFFFF
        payload = dp.pack_values(self.in_fmt, self.in_types, self._command)
        if self._send(dp.make(dp.DAT_INPUT_OUTPUT, payload, seq=self._in_seq, data_id=IN_ID)):
            self.stats["sent"] += 1

    def _drain(self) -> None:
        assert self._link is not None
        data = self._link.receive(dp.MAX_SIZE + 1)
        while data is not None:
            self._handle(data)
            data = self._link.receive(dp.MAX_SIZE + 1)

    def get_outputs(self) -> Sequence[float]:
        if self._link is not None and not self.nrt:
            self._drain()
        return self._y

    def _beat(self, now: float) -> None:
        """An INF_state when one is due (none in flight): the heartbeat and the round-trip sample."""
        if now < self._next_heartbeat or (self._heartbeat and now - self._heartbeat[1] < 1.0):
            return
        with self._lock:
            self._seq = (self._seq + 1) & 0xFFFF
            self._heartbeat = (self._seq, time.perf_counter())
            self._send(dp.make(dp.INF_STATE, seq=self._seq, receiver=DCP_ID))
        self.stats["heartbeats"] += 1
        self._next_heartbeat = now + self.settings.heartbeat

    def do_step(self, t: float, h: float) -> None:
        self._t = t
        if not self._running:
            self._start()
        now = time.perf_counter()
        if self.nrt:
            self._lock_step(now)
        else:
            self._send_inputs()
            self._beat(now)
            self._drain()
        self._raise_on_error()
        why = self._liveness.step(self._fresh, self._have_rx, time.perf_counter())
        self.stats["max_missed_in_a_row"] = self._liveness.max_missed
        self._fresh = False
        if why:
            self.trip()
            raise WatchdogError(self.name, t, f"watchdog tripped: {why}; the safe command (zero) was sent")

    def _lock_step(self, now: float) -> None:
        self._beat(now)
        self._fresh = False
        self._send_inputs()
        self._request(dp.STC_DO_STEP, state=S["RUNNING"], steps=self.steps)
        self._await(S["COMPUTED"], what=f" after STC_do_step at t = {self._t:g} s")
        self._request(dp.STC_SEND_OUTPUTS, state=S["COMPUTED"])
        self._await(S["RUNNING"], what=f" after STC_send_outputs at t = {self._t:g} s")
        self._wait_fresh(self.settings.watchdog.timeout)
        self._step_ms.append((time.perf_counter() - now) * 1e3)

    def finish(self, t: float) -> None:
        if self.stats["received"] == 0:
            dropped = {k: self.stats[k] for k in ("invalid", "late", "out_of_window") if self.stats[k]}
            detail = f"; dropped: {dropped}" if dropped else ""
            raise DCPError(
                self.name,
                t,
                f"no output PDU arrived from the DCP slave during the run ({self.stats['sent']} input PDUs "
                f"sent{detail}): the recorded outputs are start values, not measurements",
            )

    def trip(self) -> None:
        """Enter the safe state: zero inputs, latched until the next setup."""
        self._tripped = True
        self._command = [0.0] * len(self._inputs)
        for _ in range(3):  # UDP: say it more than once
            self._send_inputs()

    def terminate(self) -> None:
        if self._link is None:
            self.close()
            return
        self._stop_keep_alive()
        try:
            self._command = [0.0] * len(self._inputs)
            self._send_inputs()
            self._error_state = None
            if self.state not in (None, S["ALIVE"], S["CONFIGURATION"], S["STOPPED"], *dp.ERROR_STATES):
                self._request(dp.STC_STOP, timeout=0.5, state=self.state)
                self._await(S["STOPPED"], timeout=0.5)
            elif self.state is None:  # never answered: say stop anyway
                with self._lock:
                    self._seq = (self._seq + 1) & 0xFFFF
                    self._send(dp.make(dp.STC_STOP, seq=self._seq, receiver=DCP_ID, state=S["RUNNING"]))
            if self.state in (S["CONFIGURATION"], S["STOPPED"], *dp.ERROR_STATES):
                self._request(dp.STC_DEREGISTER, timeout=0.5, state=self.state)
                self._await(S["ALIVE"], timeout=0.5)
        except (DCPError, ProtocolError) as exc:
            self._log.append(f"ending the link: {exc}")
        self.close()

    def close(self) -> None:
        """Close the link and stop a slave this master started."""
        self._stop_keep_alive()
        if self._link is not None:
            self._link.close()
            self._link = None
        if self._emulator is not None:
            self._emulator.terminate()
            try:
                self._emulator.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self._emulator.kill()
            self._emulator = None
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None

    def report(self) -> dict[str, dict[str, float]]:
        out = {k: float(v) for k, v in getattr(self, "stats", {}).items()}
        out["lost"] = float(max(out.get("gaps", 0.0) - out.get("late", 0.0), 0))
        for key, samples in (
            ("rtt_ms", np.array(getattr(self, "_rtt", [])) * 1e3),
            ("step_ms", np.array(getattr(self, "_step_ms", []))),
        ):
            if len(samples):
                out[f"{key}_p50"] = float(np.median(samples))
                out[f"{key}_p99"] = float(np.percentile(samples, 99))
                out[f"{key}_max"] = float(samples.max())
        out["watchdog_tripped"] = float(getattr(self, "_tripped", False))
        return {"dcp": out}


def _number(value: object) -> float:
    """A start value as a number (0 without one)."""
    return float(value) if isinstance(value, int | float) else 0.0


def make_master(name: str, variables: Mapping[str, Variable], dcp: Mapping[str, Any], plant: str | None) -> DCPSlave:
    """The master for one scenario slave (``plant``: the FMU an emulator serves)."""
    config = dict(dcp)
    if config.get("emulator") is not None and plant is not None:
        config["plant"] = plant
    return DCPSlave(name, variables, config)
