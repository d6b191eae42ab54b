"""``slfm hil-emulator --protocol dcp``: an FMU behind a DCP 1.0 slave over UDP/IPv4 (SRT and NRT).

The slave follows the standard's state machine (ALIVE, CONFIGURATION, PREPARED, CONFIGURED,
INITIALIZED, SYNCHRONIZING, SYNCHRONIZED, RUNNING, COMPUTED, STOPPED, the error states) and checks
every request as the standard orders it: size and type, receiver, sequence id (each control PDU one
after the last), the op mode, whether the PDU is allowed in the state, the state id it names, then its
content; a request that fails is answered RSP_nack with the error code, one that passes RSP_ack, and
every state change is notified (NTF_state_changed). SRT: from STC_run on, the plant steps on the
slave's own clock at the configured time resolution and every output data id is sent each ``steps``
ticks; NRT: one plant step of ``steps`` ticks per STC_do_step, outputs on STC_send_outputs.

The emulator's fault knobs (latency, jitter, loss, reordering, corruption, noise, quantization,
stop-after) act on the DAT_input_output PDUs it sends; ``--fail-after`` drops it into
ERROR_HANDLING with PROTOCOL_ERROR_GENERIC that many seconds after STC_run, ``--nack`` answers the
named PDU type with RSP_nack, to exercise a master's failure paths. A master that falls silent for the
heartbeat interval the .dcpx declares (1 s) sends the slave to ERROR_RESOLVED with
PROTOCOL_ERROR_HEARTBEAT_MISSED.
"""

from __future__ import annotations

import argparse
import select
import signal
import struct
import sys
import time
import uuid as uuidlib
from pathlib import Path

from orchestrator import files
from orchestrator.engine.pacing import request_fifo
from orchestrator.engine.types import from_float
from orchestrator.errors import ProtocolError, WriteError
from orchestrator.slaves.dcp import description as dd
from orchestrator.slaves.dcp import pdu as dp
from orchestrator.slaves.hil.rig import Emulator

S = dp.STATE

# What each request is allowed in (the standard's state machine; INF_state is allowed everywhere)
_RUNNING = (S["SYNCHRONIZING"], S["SYNCHRONIZED"], S["RUNNING"])
_STOPPABLE = tuple(
    S[n]
    for n in (
        "PREPARING PREPARED CONFIGURING CONFIGURED INITIALIZING INITIALIZED SENDING_I SYNCHRONIZING SYNCHRONIZED "
        "RUNNING COMPUTING COMPUTED SENDING_D"
    ).split()
)
ALLOWED: dict[int, tuple[int, ...]] = {
    dp.STC_REGISTER: (S["ALIVE"],),
    dp.STC_DEREGISTER: (S["CONFIGURATION"], S["STOPPED"], S["ERROR_RESOLVED"]),
    dp.STC_PREPARE: (S["CONFIGURATION"],),
    dp.STC_CONFIGURE: (S["PREPARED"],),
    dp.STC_INITIALIZE: (S["CONFIGURED"],),
    dp.STC_RUN: (S["CONFIGURED"], S["SYNCHRONIZED"]),
    dp.STC_DO_STEP: _RUNNING,
    dp.STC_SEND_OUTPUTS: (S["INITIALIZED"], S["COMPUTED"]),
    dp.STC_STOP: _STOPPABLE,
    dp.STC_RESET: (S["STOPPED"], S["ERROR_RESOLVED"]),
    dp.INF_ERROR: dp.ERROR_STATES,
    dp.DAT_INPUT_OUTPUT: tuple(S[n] for n in ("CONFIGURED INITIALIZING INITIALIZED SENDING_I".split()))
    + _RUNNING
    + (S["COMPUTING"], S["COMPUTED"], S["SENDING_D"]),
}
_CONFIG = (
    dp.CFG_TIME_RES,
    dp.CFG_STEPS,
    dp.CFG_INPUT,
    dp.CFG_OUTPUT,
    dp.CFG_CLEAR,
    dp.CFG_SCOPE,
    dp.CFG_TARGET_NETWORK_INFORMATION,
    dp.CFG_SOURCE_NETWORK_INFORMATION,
)
for _kind in _CONFIG:
    ALLOWED[_kind] = (S["CONFIGURATION"],)


class Refused(Exception):  # noqa: N818 - control flow inside the slave: the request is answered RSP_nack
    def __init__(self, error: str) -> None:
        super().__init__(error)
        self.code = dp.ERROR[error]


class DCPRig(Emulator):
    """The DCP slave; see the module docstring and ``slfm hil-emulator --help``."""

    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__(args)
        host, port = self.sock.getsockname()[:2]
        offer = [n for n in args.offer.split(",") if n] if args.offer else None
        self.heartbeat = args.heartbeat or None
        self.uuid, variables, self.dcpx = dd.for_fmu(self.path, host, port, offer, self.heartbeat)
        self.dcp_vars = {v.vr: v for v in variables}
        self.nack_type = next((t for t, n in dp.NAMES.items() if n == args.nack), None) if args.nack else None
        self.requests: dict[str, int] = {}  # control PDUs received, by name (what a test checks the master sent)
        self.counts = {"data_sent": 0, "data_received": 0, "invalid": 0, "foreign": 0, "nacks": 0, "stale": 0}
        self._clear_link()

    # ------------------------------------------------------------------ link state
    def _clear_link(self) -> None:
        self.state = S["ALIVE"]
        self.master: tuple[str, int] | None = None
        self.peer = None  # where outputs go (the emulator's send queue uses it)
        self.dcp_id = 0
        self.last_seq = 0
        self.op_mode = dp.OP_MODE["SRT"]
        self.error = 0
        self._clear_config()

    def _clear_config(self) -> None:
        self.res: tuple[int, int] | None = None
        self.steps: dict[int, int] = {}
        self.in_cfg: dict[int, dict[int, tuple[int, int]]] = {}  # data id: {pos: (vr, source type)}
        self.out_cfg: dict[int, dict[int, int]] = {}  # data id: {pos: vr}
        self.targets: dict[int, tuple[str, int]] = {}
        self.scopes: dict[int, int] = {}
        self.in_seq: dict[int, int] = {}
        self.out_seq: dict[int, int] = {}
        self.started = False  # the real-time clock (SRT) runs
        self.initialized = False
        self.resume = S["RUNNING"]  # the state STC_send_outputs returns to after a step

    def _to(self, state: int) -> None:
        self.state = state
        if self.master is not None:
            self._send(dp.make(dp.NTF_STATE_CHANGED, sender=self.dcp_id, state=state), self.master)

    def _send(self, pdu: dp.Pdu, addr: tuple[str, int]) -> None:
        try:
            self.sock.sendto(dp.encode(pdu), addr)
        except OSError:
            pass

    def _fail(self, error: str) -> None:
        """ERROR_HANDLING, then ERROR_RESOLVED once the plant is safe (its inputs zeroed)."""
        self.error = dp.ERROR[error]
        self.started = False
        self._to(S["ERROR_HANDLING"])
        self.command = [0.0] * len(self.command)
        self._to(S["ERROR_RESOLVED"])
        print(
            f"slfm hil-emulator: DCP slave in ERROR_RESOLVED: {dp.error_name(self.error)}", file=sys.stderr, flush=True
        )

    # ------------------------------------------------------------------ receiving
    def _receive(self, now: float) -> None:
        while True:
            try:
                data, addr = self.sock.recvfrom(dp.MAX_SIZE + 1)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                continue
            # a registered slave hears its master, and data from where its own outputs go (a peer, or itself)
            if self.master is not None and addr != self.master and addr not in self.targets.values():
                self._count(
                    "foreign", f"from {addr[0]}:{addr[1]}, while registered to {self.master[0]}:{self.master[1]}"
                )
                continue
            try:
                pdu = dp.decode(data)
            except ProtocolError as exc:
                self._count("invalid", str(exc))
                continue
            if pdu.type == dp.DAT_INPUT_OUTPUT:
                self._data(pdu)
            elif pdu.type in dp.REQUESTS:
                self._request(pdu, addr, now)
            else:
                self._count("invalid", f"{pdu.name} is not a request")
        if self.master is not None and self.state not in (S["ALIVE"], *dp.ERROR_STATES):
            if self.heartbeat and now - self.peer_seen > self.heartbeat:
                self._fail("PROTOCOL_ERROR_HEARTBEAT_MISSED")
        silence = max(self.args.peer_timeout, self.heartbeat or 0.0)
        if self.master is not None and self.heartbeat and now - self.peer_seen > silence:
            print(
                f"slfm hil-emulator: the link with {self.master[0]}:{self.master[1]} ended: "
                f"nothing from it for {self.args.peer_timeout:g} s",
                file=sys.stderr,
                flush=True,
            )
            self._clear_link()
            self.running = self.running and self.args.serve

    def _count(self, kind: str, why: str) -> None:
        self.counts[kind] += 1
        if self.counts[kind] <= 3:
            print(f"slfm hil-emulator: ignored a PDU: {why}", file=sys.stderr, flush=True)

    def _data(self, pdu: dp.Pdu) -> None:
        cfg = self.in_cfg.get(pdu["data_id"])
        if cfg is None or self.state not in ALLOWED[dp.DAT_INPUT_OUTPUT]:
            self._count(
                "invalid", f"DAT_input_output for data id {pdu['data_id']} in state {dp.state_name(self.state)}"
            )
            return
        last = self.in_seq.get(pdu["data_id"])
        if last is not None and not dp.newer(pdu["seq"], last):
            self.counts["stale"] += 1
            return
        try:
            values = dp.unpack_values(self.in_fmt[pdu["data_id"]], pdu.payload)
        except ProtocolError as exc:
            self._count("invalid", str(exc))
            return
        self.in_seq[pdu["data_id"]] = pdu["seq"]
        self.counts["data_received"] += 1
        for pos, value in enumerate(values):
            self.command[self.in_index[(pdu["data_id"], pos)]] = value
        if self.log:
            self.log.write(
                f"{time.perf_counter() - self.start:.6f},0," + ",".join(repr(v) for v in self.command) + "\n"
            )
            self.log.flush()

    def _request(self, pdu: dp.Pdu, addr: tuple[str, int], now: float) -> None:
        if pdu.type not in (dp.STC_DO_STEP, dp.STC_SEND_OUTPUTS, dp.INF_STATE):  # the per-step ones are many
            self.requests[pdu.name] = self.requests.get(pdu.name, 0) + 1
        registered = self.state != S["ALIVE"]
        if registered and pdu["receiver"] != self.dcp_id:
            self._count("invalid", f"{pdu.name} for receiver {pdu['receiver']}; this slave is {self.dcp_id}")
            return
        self.peer_seen = now
        error: str | None = None
        if registered:
            expected = (self.last_seq + 1) & 0xFFFF
            self.last_seq = pdu["seq"]
            if pdu["seq"] != expected:
                error = "INVALID_SEQUENCE_ID"
        if pdu.type == dp.INF_STATE and error is None:
            sender = self.dcp_id if registered else pdu["receiver"]
            self._send(dp.make(dp.RSP_STATE_ACK, seq=pdu["seq"], sender=sender, state=self.state), addr)
            return
        if error is None and pdu.type == dp.STC_DO_STEP and self.op_mode != dp.OP_MODE["NRT"]:
            error = "NOT_SUPPORTED_PDU"
        if error is None and self.state not in ALLOWED.get(pdu.type, ()):
            error = "PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE"
        if error is None and "state" in pdu.fields and pdu["state"] != self.state:
            error = "INVALID_STATE_ID"
        if error is None and pdu.type == self.nack_type:
            error = "PROTOCOL_ERROR_GENERIC"
        if error is None and pdu.type == dp.INF_ERROR:
            self._send(dp.make(dp.RSP_ERROR_ACK, seq=pdu["seq"], sender=self.dcp_id, error=self.error), addr)
            return
        if error is None:
            try:
                self._check(pdu, now)
            except Refused as exc:
                error = str(exc)
        sender = self.dcp_id if registered else pdu["receiver"]
        if error is not None:
            self.counts["nacks"] += 1
            exp = (pdu["seq"] + 1) & 0xFFFF if not registered else (self.last_seq + 1) & 0xFFFF
            nack = dp.make(dp.RSP_NACK, seq=pdu["seq"], sender=sender, exp_seq=exp, error=dp.ERROR[error])
            self._send(nack, addr)
            return
        if pdu.type == dp.STC_REGISTER:
            self.master, self.dcp_id, self.last_seq = addr, pdu["receiver"], pdu["seq"]
            self.op_mode = pdu["op_mode"]
            sender = self.dcp_id
        self._send(dp.make(dp.RSP_ACK, seq=pdu["seq"], sender=sender), addr)
        self._apply(pdu, now)

    def _check(self, pdu: dp.Pdu, now: float) -> None:
        """The content checks of one request (raises Refused with the error code)."""
        kind = pdu.type
        if kind == dp.STC_REGISTER:
            if pdu.fields["uuid"] != uuidlib.UUID(self.uuid).bytes:
                raise Refused("INVALID_UUID")
            if pdu["op_mode"] not in (dp.OP_MODE["SRT"], dp.OP_MODE["NRT"]):
                raise Refused("INVALID_OP_MODE")
            if pdu["major"] != dp.MAJOR:
                raise Refused("INVALID_MAJOR_VERSION")
            if pdu["minor"] != dp.MINOR:
                raise Refused("INVALID_MINOR_VERSION")
        elif kind == dp.CFG_TIME_RES:
            if pdu["numerator"] == 0 or pdu["denominator"] == 0:
                raise Refused("INVALID_TIME_RESOLUTION")
        elif kind == dp.CFG_STEPS:
            if pdu["steps"] == 0:
                raise Refused("INVALID_STEPS")
        elif kind == dp.CFG_INPUT:
            v = self.dcp_vars.get(pdu["target_vr"])
            if v is None or v.causality != "input":
                raise Refused("INVALID_VALUE_REFERENCE")
            if pdu["source_data_type"] != v.data_type:
                raise Refused("INVALID_SOURCE_DATA_TYPE")
        elif kind == dp.CFG_OUTPUT:
            v = self.dcp_vars.get(pdu["source_vr"])
            if v is None or v.causality != "output":
                raise Refused("INVALID_VALUE_REFERENCE")
        elif kind == dp.CFG_SOURCE_NETWORK_INFORMATION:
            if pdu["port"] != self.sock.getsockname()[1]:
                raise Refused("INVALID_NETWORK_INFORMATION")  # this slave receives on its control port only
        elif kind == dp.CFG_TARGET_NETWORK_INFORMATION:
            if pdu["port"] == 0:
                raise Refused("INVALID_NETWORK_INFORMATION")
        elif kind == dp.STC_PREPARE:
            self._check_complete()
        elif kind == dp.STC_RUN:
            if self.op_mode == dp.OP_MODE["SRT"] and 0 < pdu["start_time"] < int(time.time()):
                raise Refused("INVALID_START_TIME")
        elif kind == dp.STC_DO_STEP and pdu["steps"] == 0:
            raise Refused("INVALID_STEPS")

    def _check_complete(self) -> None:
        if self.res is None:
            raise Refused("INCOMPLETE_CONFIG_TIME_RESOLUTION")
        for cfg, error in (
            (self.in_cfg, "INCOMPLETE_CONFIG_GAP_INPUT_POS"),
            (self.out_cfg, "INCOMPLETE_CONFIG_GAP_OUTPUT_POS"),
        ):
            for positions in cfg.values():
                if sorted(positions) != list(range(len(positions))):
                    raise Refused(error)
        if any(d not in self.targets for d in self.out_cfg):
            raise Refused("INCOMPLETE_CONFIG_NW_INFO_OUTPUT")

    def _apply(self, pdu: dp.Pdu, now: float) -> None:
        """The effect of an accepted request."""
        kind = pdu.type
        if kind == dp.STC_REGISTER:
            self._to(S["CONFIGURATION"])
        elif kind == dp.STC_DEREGISTER:
            self._to(S["ALIVE"])
            self._clear_link()
            self.running = self.args.serve
        elif kind == dp.CFG_TIME_RES:
            self.res = (pdu["numerator"], pdu["denominator"])
        elif kind == dp.CFG_STEPS:
            self.steps[pdu["data_id"]] = pdu["steps"]
        elif kind == dp.CFG_INPUT:
            self.in_cfg.setdefault(pdu["data_id"], {})[pdu["pos"]] = (pdu["target_vr"], pdu["source_data_type"])
        elif kind == dp.CFG_OUTPUT:
            self.out_cfg.setdefault(pdu["data_id"], {})[pdu["pos"]] = pdu["source_vr"]
        elif kind == dp.CFG_SCOPE:
            self.scopes[pdu["data_id"]] = pdu["scope"]
        elif kind == dp.CFG_TARGET_NETWORK_INFORMATION:
            self.targets[pdu["data_id"]] = (dp.int_to_ip(pdu["ip"]), pdu["port"])
        elif kind == dp.CFG_CLEAR:
            self._clear_config()
        elif kind == dp.STC_PREPARE:
            self._to(S["PREPARING"])
            self._to(S["PREPARED"])
        elif kind == dp.STC_CONFIGURE:
            self._to(S["CONFIGURING"])
            self._configure()
            self._to(S["CONFIGURED"])
        elif kind == dp.STC_INITIALIZE:
            self._to(S["INITIALIZING"])
            self._initialize()
            self._to(S["INITIALIZED"])
        elif kind == dp.STC_SEND_OUTPUTS:
            if self.state == S["INITIALIZED"]:
                self._to(S["SENDING_I"])
                self._send_outputs(now, initialization=True)
                self._to(S["CONFIGURED"])
            else:
                self._to(S["SENDING_D"])
                self._send_outputs(now)
                self._to(self.resume)
        elif kind == dp.STC_RUN:
            self._initialize()
            if self.state == S["CONFIGURED"]:
                self._to(S["SYNCHRONIZING"])
                self.run_started = time.perf_counter()
                if self.op_mode == dp.OP_MODE["SRT"]:
                    delay = max(pdu["start_time"] - time.time(), 0.0) if pdu["start_time"] > 0 else 0.0
                    self.next_tick = time.perf_counter() + delay
                    self.started = True
                else:
                    self._to(S["SYNCHRONIZED"])
            else:
                self._to(S["RUNNING"])
        elif kind == dp.STC_DO_STEP:
            self.resume = self.state
            self._to(S["COMPUTING"])
            ok = self._advance_steps(pdu["steps"])
            if ok:
                self._to(S["COMPUTED"])
        elif kind == dp.STC_STOP:
            self.started = False
            self._to(S["STOPPING"])
            self.command = [0.0] * len(self.command)
            self._to(S["STOPPED"])
        elif kind == dp.STC_RESET:
            self._clear_config()
            self.error = 0
            self._to(S["CONFIGURATION"])

    # ------------------------------------------------------------------ the plant
    def _configure(self) -> None:
        self.inputs: list[str] = []
        self.in_index: dict[tuple[int, int], int] = {}
        self.in_fmt: dict[int, struct.Struct] = {}
        for data_id, positions in sorted(self.in_cfg.items()):
            types = []
            for pos in range(len(positions)):
                vr, source = positions[pos]
                self.in_index[(data_id, pos)] = len(self.inputs)
                self.inputs.append(self.dcp_vars[vr].name)
                types.append(source)
            self.in_fmt[data_id] = dp.payload_format(types)
        self.outputs, self.out_layout = [], {}
        for data_id, sources in sorted(self.out_cfg.items()):
            index = []
            for pos in range(len(sources)):
                index.append(len(self.outputs))
                self.outputs.append(self.dcp_vars[sources[pos]].name)
            types = [self.dcp_vars[sources[p]].data_type for p in range(len(sources))]
            self.out_layout[data_id] = (index, types, dp.payload_format(types))
        self.plant.bind(self.inputs, self.outputs)
        self.casts = [from_float(self.types[n]) for n in self.inputs]
        self.plant.setup(0.0, {})
        self.plant.enter_initialization()
        num, den = self.res or (1, 1000)
        self.h = num / den
        starts = {v.name: v.start for v in self.dcp_vars.values()}
        self.command: list[float] = [float(starts[n] or 0.0) for n in self.inputs]
        self.rig_k = 0
        self.ticks = 0
        self.initialized = False
        self.y: list[float] = []

    def _initialize(self) -> None:
        if not self.initialized:
            self.plant.set_inputs(self._typed_command())
            self.plant.exit_initialization()
            self.y = list(self.plant.get_outputs())
            self.initialized = True

    def _advance_steps(self, steps: int) -> bool:
        num, den = self.res or (1, 1000)
        self.h = steps * num / den
        y = self._advance()
        if y is None:
            self._fail("PROTOCOL_ERROR_GENERIC")
            return False
        self.y = y
        return True

    def _send_outputs(self, now: float, initialization: bool = False, due: list[int] | None = None) -> None:
        a = self.args
        if a.stop_after and self.started is not None and now - getattr(self, "run_started", now) > a.stop_after:
            return
        for data_id, (index, types, fmt) in self.out_layout.items():
            if due is not None and data_id not in due:
                continue
            if initialization and self.scopes.get(data_id, 0) == 2:
                continue
            target = self.targets[data_id]
            seq = (self.out_seq.get(data_id, 0) + 1) & 0xFFFF
            self.out_seq[data_id] = seq
            try:
                payload = dp.pack_values(fmt, types, [self.y[i] for i in index])
            except ProtocolError as exc:
                self._count("invalid", f"an output does not fit its DCP type: {exc}")
                continue
            self.peer = target
            self.counts["data_sent"] += 1
            self._emit(dp.encode(dp.make(dp.DAT_INPUT_OUTPUT, payload, seq=seq, data_id=data_id)), now)

    def _tick(self, now: float) -> None:
        """One SRT tick of the time resolution: step the plant, send the outputs that are due."""
        num, den = self.res or (1, 1000)
        self.h = num / den
        y = self._advance()
        if y is None:
            self._fail("PROTOCOL_ERROR_GENERIC")
            return
        self.y = y
        self.ticks += 1
        due = [d for d in self.out_layout if self.ticks % self.steps.get(d, 1) == 0]
        self._send_outputs(now, due=due)
        if self.state == S["SYNCHRONIZING"]:
            self._to(S["SYNCHRONIZED"])
        if self.args.fail_after and now - self.run_started > self.args.fail_after:
            self._fail("PROTOCOL_ERROR_GENERIC")

    # ------------------------------------------------------------------ the loop
    def run(self) -> int:
        """Serve until STC_deregister (or, with --serve, forever), SIGTERM or ``--duration``."""
        a = self.args
        signal.signal(signal.SIGTERM, lambda *_: setattr(self, "running", False))
        if a.dcpx:
            try:
                files.write_atomic(Path(a.dcpx), self.dcpx)
            except WriteError as exc:
                print(f"slfm hil-emulator: --dcpx: {exc}", file=sys.stderr, flush=True)
                return 1
        host, port = self.sock.getsockname()[:2]
        print(f"listening on {host}:{port}", flush=True)
        self.sock.setblocking(False)
        if a.fifo_priority:
            granted, note = request_fifo(a.fifo_priority)
            if not granted:
                print(f"slfm hil-emulator: {note}", file=sys.stderr, flush=True)
        self.start = time.perf_counter()
        self._order = 0
        self.peer_seen = self.start
        while self.running:
            now = time.perf_counter()
            wait = 0.05
            if self.started:
                wait = max(min(self.next_tick - now, wait), 0.0)
            if self.queue:
                wait = max(min(self.queue[0][0] - now, wait), 0.0)
            if wait > 0:
                try:
                    select.select([self.sock], [], [], wait)
                except InterruptedError:
                    pass
            now = time.perf_counter()
            self._receive(now)
            self._flush_queue(now)
            if a.duration and now - self.start > a.duration:
                break
            if self.started and now >= self.next_tick and self.state in _RUNNING:
                self._tick(now)
                self.next_tick += self.h
                self._flush_queue(time.perf_counter())
        if self.log:
            self.log.close()
        self.plant.terminate()
        self.plant.close()
        counts = ", ".join(f"{k} {v}" for k, v in self.counts.items())
        requests = ", ".join(f"{k} {v}" for k, v in self.requests.items())
        print(f"slfm hil-emulator: {counts}; requests: {requests}", file=sys.stderr, flush=True)
        return 0
