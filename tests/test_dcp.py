"""The bridge over DCP 1.0: PDUs byte for byte, descriptions, our slave's state machine, the master,
failures, fuzzing, and (when a DCPLib build is given) the reference implementation."""

from __future__ import annotations

import json
import os
import re
import socket
import struct
import subprocess
import sys
import time
import uuid
import zipfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from orchestrator.cli import main
from orchestrator.engine.slave import Variable
from orchestrator.errors import ProtocolError
from orchestrator.results.recorder import read_csv
from orchestrator.slaves.dcp import description as dd
from orchestrator.slaves.dcp import pdu as dp
from orchestrator.slaves.dcp.master import DCPSlave

ROOT = Path(__file__).resolve().parents[1]
DCP = ROOT / "scenarios" / "dcp_loopback.yaml"
UUID = uuid.UUID("b5279485-720d-4542-9f29-bee4d9a75ef9")


# ---------------------------------------------------------------- wire format
# Every PDU we send or accept, written out from the standard's layout (DCP 1.0, little-endian):
# requests type_id | pdu_seq_id u16 | receiver u8 | ..., responses type_id | resp_seq_id u16 | sender u8 | ...,
# NTF_state_changed type_id | sender | state_id, DAT_input_output type_id | pdu_seq_id u16 | data_id u16 | payload.
WIRE = [
    (
        dp.make(dp.STC_REGISTER, seq=0x1234, receiver=1, state=0x00, uuid=UUID.bytes, op_mode=1, major=1, minor=0),
        "01 3412 01 00 b5279485720d45429f29bee4d9a75ef9 01 01 00",
    ),
    (dp.make(dp.STC_DEREGISTER, seq=0x1234, receiver=1, state=0x10), "02 3412 01 10"),
    (dp.make(dp.STC_PREPARE, seq=0x1234, receiver=1, state=0x01), "03 3412 01 01"),
    (dp.make(dp.STC_CONFIGURE, seq=0x1234, receiver=1, state=0x03), "04 3412 01 03"),
    (dp.make(dp.STC_INITIALIZE, seq=0x1234, receiver=1, state=0x05), "05 3412 01 05"),
    (
        dp.make(dp.STC_RUN, seq=0x1234, receiver=1, state=0x05, start_time=0x0102030405060708),
        "06 3412 01 05 0807060504030201",
    ),
    (dp.make(dp.STC_DO_STEP, seq=0x1234, receiver=1, state=0x0B, steps=10), "07 3412 01 0b 0a000000"),
    (dp.make(dp.STC_SEND_OUTPUTS, seq=0x1234, receiver=1, state=0x0D), "08 3412 01 0d"),
    (dp.make(dp.STC_STOP, seq=0x1234, receiver=1, state=0x0B), "09 3412 01 0b"),
    (dp.make(dp.STC_RESET, seq=0x1234, receiver=1, state=0x12), "0a 3412 01 12"),
    (dp.make(dp.CFG_TIME_RES, seq=0x1234, receiver=1, numerator=1, denominator=1000), "20 3412 01 01000000 e8030000"),
    (dp.make(dp.CFG_STEPS, seq=0x1234, receiver=1, steps=5, data_id=2), "21 3412 01 05000000 0200"),
    (
        dp.make(dp.CFG_INPUT, seq=0x1234, receiver=1, data_id=1, pos=3, target_vr=11, source_data_type=9),
        "22 3412 01 0100 0300 0b00000000000000 09",
    ),
    (
        dp.make(dp.CFG_OUTPUT, seq=0x1234, receiver=1, data_id=2, pos=1, source_vr=0x0102),
        "23 3412 01 0200 0100 0201000000000000",
    ),
    (dp.make(dp.CFG_CLEAR, seq=0x1234, receiver=1), "24 3412 01"),
    (
        dp.make(
            dp.CFG_TARGET_NETWORK_INFORMATION,
            seq=0x1234,
            receiver=1,
            data_id=2,
            transport=0,
            port=8080,
            ip=dp.ip_to_int("127.0.0.1"),
        ),
        "25 3412 01 0200 00 901f 0100007f",
    ),
    (
        dp.make(
            dp.CFG_SOURCE_NETWORK_INFORMATION,
            seq=0x1234,
            receiver=1,
            data_id=1,
            transport=0,
            port=8081,
            ip=dp.ip_to_int("192.168.1.20"),
        ),
        "26 3412 01 0100 00 911f 1401a8c0",
    ),
    (dp.make(dp.CFG_SCOPE, seq=0x1234, receiver=1, data_id=2, scope=0), "2b 3412 01 0200 00"),
    (dp.make(dp.INF_STATE, seq=0x1234, receiver=1), "80 3412 01"),
    (dp.make(dp.INF_ERROR, seq=0x1234, receiver=1), "81 3412 01"),
    (dp.make(dp.RSP_ACK, seq=0x1234, sender=1), "b0 3412 01"),
    (dp.make(dp.RSP_NACK, seq=0x1234, sender=1, exp_seq=0x1235, error=0x2011), "b1 3412 01 3512 1120"),
    (dp.make(dp.RSP_STATE_ACK, seq=0x1234, sender=1, state=0x0B), "b2 3412 01 0b"),
    (dp.make(dp.RSP_ERROR_ACK, seq=0x1234, sender=1, error=0x1002), "b3 3412 01 0210"),
    (dp.make(dp.NTF_STATE_CHANGED, sender=1, state=0x0B), "e0 01 0b"),
    (dp.make(dp.DAT_INPUT_OUTPUT, struct.pack("<d", 0.5), seq=0xFFFF, data_id=2), "f0 ffff 0200 000000000000e03f"),
]


@pytest.mark.parametrize(("pdu", "wire"), WIRE, ids=[p.name for p, _ in WIRE])
def test_every_pdu_matches_the_standard_layout_byte_for_byte(pdu, wire):
    data = bytes.fromhex(wire.replace(" ", ""))
    assert dp.encode(pdu) == data
    assert dp.decode(data) == pdu


def test_the_fixed_sizes_are_the_standards():
    # DCP 1.0's sizes (without the TCP length prefix); DCPLib's SIZE_HANDLING agrees
    expected = {
        dp.STC_REGISTER: 24,
        dp.STC_PREPARE: 5,
        dp.STC_RUN: 13,
        dp.STC_DO_STEP: 9,
        dp.CFG_TIME_RES: 12,
        dp.CFG_STEPS: 10,
        dp.CFG_INPUT: 17,
        dp.CFG_OUTPUT: 16,
        dp.CFG_TARGET_NETWORK_INFORMATION: 13,
        dp.CFG_SCOPE: 7,
        dp.INF_STATE: 4,
        dp.RSP_ACK: 4,
        dp.RSP_NACK: 8,
        dp.RSP_STATE_ACK: 5,
        dp.RSP_ERROR_ACK: 6,
        dp.NTF_STATE_CHANGED: 3,
        dp.DAT_INPUT_OUTPUT: 5,
    }
    assert {k: dp.SIZES[k] for k in expected} == expected


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"", r"an empty datagram"),
        (b"\x42\x00\x00\x01", r"unknown or unsupported PDU type id 0x42"),
        (bytes.fromhex("03341201"), r"STC_prepare of 4 bytes; the standard's layout has 5"),
        (bytes.fromhex("0334120101ff"), r"STC_prepare of 6 bytes"),
        (bytes.fromhex("03341201ee"), r"STC_prepare: unknown state id 238"),
        (bytes.fromhex("f00100"), r"DAT_input_output of 3 bytes is shorter than its fixed part \(5\)"),
        (bytes.fromhex("253412010200 01 901f 0100007f"), r"transport protocol 1 is not supported"),
        (bytes.fromhex("22341201 0100 0000 0b00000000000000 63"), r"CFG_input: unknown data type 99"),
        (b"\xf0" + bytes(dp.MAX_SIZE), r"longer than any PDU accepted"),
    ],
)
def test_malformed_pdus_are_refused_with_a_reason(data, message):
    with pytest.raises(ProtocolError, match=message):
        dp.decode(data)


def test_sequence_ids_are_16_bit_and_wrap():
    assert dp.newer(1, 0xFFFF) and not dp.newer(0xFFFF, 1) and not dp.newer(5, 5)
    assert dp.ahead(2, 0xFFFE) == 4
    assert dp.encode(dp.make(dp.INF_STATE, seq=0x10001, receiver=1))[1:3] == b"\x01\x00"


@settings(max_examples=3000, deadline=None)
@given(st.binary(max_size=64))
def test_random_bytes_decode_to_what_they_encode_or_are_refused(data):
    try:
        pdu = dp.decode(data)
    except ProtocolError:
        return
    assert dp.encode(pdu) == data


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(WIRE), st.integers(0, 40), st.integers(0, 255))
def test_truncated_or_mutated_pdus_never_escape_as_anything_but_protocol_error(case, cut, byte):
    data = bytearray(bytes.fromhex(case[1].replace(" ", "")))
    data[cut % len(data)] = byte
    for candidate in (bytes(data), bytes(data[: cut % len(data)])):
        try:
            dp.decode(candidate)
        except ProtocolError:
            pass


def test_payloads_pack_by_data_type_and_check_their_size():
    types = [dp.DATA_TYPE["float64"], dp.DATA_TYPE["int32"], dp.DATA_TYPE["uint8"]]
    fmt = dp.payload_format(types)
    data = dp.pack_values(fmt, types, [0.25, -7, 1])
    assert data == struct.pack("<diB", 0.25, -7, 1)
    assert dp.unpack_values(fmt, data) == (0.25, -7, 1)
    with pytest.raises(ProtocolError, match="payload of 12 bytes; the configuration has 13"):
        dp.unpack_values(fmt, data[:-1])
    with pytest.raises(ProtocolError, match="cannot pack"):
        dp.pack_values(fmt, types, [0.0, 2**40, 0])


# ---------------------------------------------------------------- descriptions
def _plant_fmu() -> Path:
    from orchestrator import plugins

    return Path(plugins.builtin_fmu("SLFMPlant").build(None, 2))


def test_a_written_description_reads_back_with_its_interface(tmp_path):
    uid, variables, text = dd.for_fmu(_plant_fmu(), "127.0.0.1", 4321)
    desc = dd.parse(text.encode(), "x.dcpx")
    assert desc.uuid == uid and (desc.host, desc.port) == ("127.0.0.1", 4321)
    assert desc.op_modes == ("SRT", "NRT") and desc.heartbeat == 1.0
    assert [v.name for v in variables][:2] == ["theta_t", "theta_c"]
    assert desc.variables["tau"].causality == "input" and desc.variables["theta_t"].unit == "rad"
    assert desc.steps_for(1e-3) == (1, 1000, 1) and desc.steps_for(0.01) == (1, 1000, 10)
    assert desc.interface()["tau"] == Variable("tau", "input", unit="N.m", type="Float64", start=0.0)
    zipped = tmp_path / "slave.zip"
    with zipfile.ZipFile(zipped, "w") as z:
        z.writestr("inside/slave.dcpx", text)
    assert dd.read(zipped).uuid == uid


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda t: t.replace("<Variables>", "<Variables"), r"x\.dcpx, line \d+: not well-formed XML"),
        (lambda t: t.replace('dcpMajorVersion="1"', 'dcpMajorVersion="2"'), r"line 2: DCP version 2\.0"),
        (lambda t: t.replace('uuid="', 'uuid="x'), r"line 2: uuid=.* is not a UUID"),
        (lambda t: t.replace("<Control", "<Kontrol"), r"no <TransportProtocols><UDP_IPv4><Control"),
        (
            lambda t: t.replace('valueReference="2"', 'valueReference="1"'),
            r"line \d+: valueReference 1 of 'theta_c' is used twice",
        ),
        (lambda t: t.replace('port="4321"/>', 'port="70000"/>', 1), r"<Control> port=70000: expected 0 to 65535"),
        (
            lambda t: t.replace('<Float64 unit="rad"/>', "<Real/>", 1),
            r"variable 'theta_t': expected one of .*found Real",
        ),
    ],
)
def test_a_bad_description_names_file_line_and_problem(edit, message):
    _, _, text = dd.for_fmu(_plant_fmu(), "127.0.0.1", 4321)
    with pytest.raises(dd.DescriptionError, match=message):
        dd.parse(edit(text).encode(), "x.dcpx")


def test_a_missing_description_and_a_zip_without_one_are_named(tmp_path):
    with pytest.raises(dd.DescriptionError, match=r"nothere\.dcpx: no such file"):
        dd.read(tmp_path / "nothere.dcpx")
    z = tmp_path / "empty.zip"
    with zipfile.ZipFile(z, "w") as f:
        f.writestr("readme.txt", "no description here")
    with pytest.raises(dd.DescriptionError, match=r"exactly one \.dcpx file; found none"):
        dd.read(z)


# ---------------------------------------------------------------- our slave
def _start_slave(tmp_path: Path, *extra: str) -> tuple[subprocess.Popen, tuple[str, int], dd.Description]:
    dcpx = tmp_path / "slave.dcpx"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "orchestrator.slaves.hil.emulator",
            "--protocol",
            "dcp",
            "--listen",
            "127.0.0.1:0",
            "--dcpx",
            str(dcpx),
            *extra,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    line = proc.stdout.readline()
    assert line.startswith("listening on "), line + proc.stderr.read()
    host, port = line.split("listening on ")[1].strip().rsplit(":", 1)
    return proc, (host, int(port)), dd.read(dcpx)


def _stop(proc: subprocess.Popen) -> str:
    proc.terminate()
    _, err = proc.communicate(timeout=10)
    return err


class Client:
    """A raw DCP master on a socket, for probing the slave's state machine."""

    def __init__(self, address: tuple[str, int]) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(2.0)
        self.address, self.seq = address, 100

    def send(self, kind: int, **fields: object) -> dp.Pdu:
        self.seq += 1
        self.sock.sendto(dp.encode(dp.make(kind, seq=self.seq, receiver=1, **fields)), self.address)
        while True:
            pdu = dp.decode(self.sock.recv(2048))
            if pdu.type in (dp.RSP_ACK, dp.RSP_NACK, dp.RSP_STATE_ACK, dp.RSP_ERROR_ACK):
                return pdu

    def register(self, desc: dd.Description, mode: str = "SRT", uid: bytes | None = None) -> dp.Pdu:
        return self.send(
            dp.STC_REGISTER, state=0, uuid=uid or uuid.UUID(desc.uuid).bytes, op_mode=dp.OP_MODE[mode], major=1, minor=0
        )


def test_the_slave_refuses_what_the_standard_refuses_with_its_error_code(tmp_path):
    proc, address, desc = _start_slave(tmp_path)
    try:
        c = Client(address)
        nack = c.register(desc, uid=UUID.bytes)
        assert (nack.type, nack["error"]) == (dp.RSP_NACK, dp.ERROR["INVALID_UUID"])
        assert c.register(desc).type == dp.RSP_ACK
        assert c.send(dp.INF_STATE)["state"] == dp.STATE["CONFIGURATION"]
        c.seq += 5  # a control PDU out of sequence
        nack = c.send(dp.CFG_TIME_RES, numerator=1, denominator=1000)
        assert nack["error"] == dp.ERROR["INVALID_SEQUENCE_ID"]
        nack = c.send(dp.STC_CONFIGURE, state=dp.STATE["PREPARED"])
        assert nack["error"] == dp.ERROR["PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE"]
        nack = c.send(dp.STC_PREPARE, state=dp.STATE["RUNNING"])
        assert nack["error"] == dp.ERROR["INVALID_STATE_ID"]
        nack = c.send(dp.STC_PREPARE, state=dp.STATE["CONFIGURATION"])  # nothing configured yet
        assert nack["error"] == dp.ERROR["INCOMPLETE_CONFIG_TIME_RESOLUTION"]
        nack = c.send(dp.CFG_INPUT, data_id=1, pos=0, target_vr=desc.variables["theta_t"].vr, source_data_type=9)
        assert nack["error"] == dp.ERROR["INVALID_VALUE_REFERENCE"]  # an output is no input
        nack = c.send(dp.CFG_INPUT, data_id=1, pos=0, target_vr=desc.variables["tau"].vr, source_data_type=6)
        assert nack["error"] == dp.ERROR["INVALID_SOURCE_DATA_TYPE"]
        nack = c.send(dp.STC_DO_STEP, state=dp.STATE["CONFIGURATION"], steps=1)
        assert nack["error"] == dp.ERROR["NOT_SUPPORTED_PDU"]  # registered for SRT
        assert c.send(dp.STC_DEREGISTER, state=dp.STATE["CONFIGURATION"]).type == dp.RSP_ACK
    finally:
        proc.terminate()
        proc.communicate(timeout=10)


def test_the_slave_counts_and_drops_random_pdus_and_foreign_senders(tmp_path):
    proc, address, desc = _start_slave(tmp_path, "--serve")
    rng = np.random.default_rng(3)
    try:
        master, stranger = Client(address), Client(address)
        for _ in range(300):  # random and truncated datagrams before anyone registers
            stranger.sock.sendto(rng.bytes(int(rng.integers(0, 40))), address)
        assert master.register(desc).type == dp.RSP_ACK
        for _ in range(300):  # a registered slave hears only its master
            stranger.sock.sendto(dp.encode(dp.make(dp.INF_STATE, seq=0, receiver=1)), address)
        ack = master.send(dp.INF_STATE)
        assert ack["state"] == dp.STATE["CONFIGURATION"]
    finally:
        err = _stop(proc)
    counts = err.strip().splitlines()[-1]
    foreign = int(counts.split("foreign ")[1].split(",")[0])
    invalid = int(counts.split("invalid ")[1].split(",")[0])
    assert foreign == 300 and invalid >= 250, counts


# ---------------------------------------------------------------- the master
def _run(tmp_path: Path, name: str, scenario: Path, *sets: str, variant: str | None = None) -> tuple[int, dict, Path]:
    out = tmp_path / name
    args = ["run", str(scenario), "--out", str(out), "--no-plots", "--quiet"]
    if variant:
        args += ["--variant", variant]
    for s in sets:
        args += ["--set", s]
    code = main(args)
    m = json.loads((out / "metrics.json").read_text())["variants"][variant or "main"]
    return code, m, out


def test_nrt_reproduces_the_simulation_byte_for_byte(tmp_path):
    code, m, out = _run(tmp_path, "nrt", DCP, "time.stop=1.0", variant="nrt")
    assert code == 0 and m["dcp"]["received"] == 1001 and m["dcp"]["lost"] == 0 and "realtime" not in m
    code, _, ref = _run(tmp_path, "simulation", DCP, "time.stop=1.0", variant="simulation")
    assert code == 0
    assert (out / "results.csv").read_bytes() == (ref / "results.csv").read_bytes()


@pytest.mark.slow
def test_nrt_reproduces_the_whole_ten_second_simulation(tmp_path):
    assert _run(tmp_path, "nrt", DCP, variant="nrt")[0] == 0
    assert _run(tmp_path, "simulation", DCP, variant="simulation")[0] == 0
    assert (tmp_path / "nrt" / "results.csv").read_bytes() == (tmp_path / "simulation" / "results.csv").read_bytes()


def _tip_difference(a: Path, b: Path) -> np.ndarray:
    na, da = read_csv(a / "results.csv")
    nb, db = read_csv(b / "results.csv")
    n = min(len(da), len(db))
    return da[:n, na.index("plant.theta_t")] - db[:n, nb.index("plant.theta_t")]


@pytest.mark.slow
def test_srt_at_1_khz_for_10_s_follows_the_simulation(tmp_path):
    code, m, out = _run(tmp_path, "srt", DCP, variant="srt")
    assert code == 0, m["run"]
    assert m["dcp"]["watchdog_tripped"] == 0.0 and m["dcp"]["received"] >= 9000 and m["dcp"]["invalid"] == 0
    assert m["dcp"]["heartbeats"] > 100 and m["dcp"]["rtt_ms_p50"] > 0.0
    assert "lateness_us_p99" in m["realtime"]
    assert _run(tmp_path, "pure", ROOT / "scenarios" / "paper_regulation.yaml")[0] == 0
    diff = _tip_difference(out, tmp_path / "pure")
    # 1e-3 rad is the benchmark's figure on a machine that keeps its deadlines (scripts/dcp_numbers.py);
    # a loaded one's overruns give up to 4e-3, a wrong exchange (a variable, a step off) far more
    assert np.sqrt(np.mean(diff**2)) <= 1e-2


@pytest.mark.slow
def test_loss_and_latency_are_survived_and_counted(tmp_path):
    code, m, _out = _run(
        tmp_path,
        "faults",
        DCP,
        "slaves.plant.dcp.emulator={loss: 0.1, latency_ms: 2.0, jitter_ms: 2.0, seed: 1}",
        "slaves.plant.dcp.watchdog={misses: 500, timeout: 1.0}",
        "time.stop=3.0",
        variant="srt",
    )
    assert code == 0, m["run"]
    d = m["dcp"]
    assert d["lost"] > 50 and d["late"] > 0 and d["received"] > 1500 and d["max_missed_in_a_row"] >= 1


def test_a_slave_that_falls_silent_trips_the_watchdog_and_keeps_every_row(tmp_path, capsys):
    code, m, out = _run(
        tmp_path, "silent", DCP, "slaves.plant.dcp.emulator={stop_after: 0.5}", "time.stop=2.0", variant="srt"
    )
    assert code == 1
    assert "watchdog tripped" in capsys.readouterr().err
    assert m["run"]["status"] == "failed" and m["dcp"]["watchdog_tripped"] == 1.0
    _, data = read_csv(out / "results.csv")
    assert data.shape[0] >= 500


def _external(tmp_path: Path, desc_file: Path, mode: str = "SRT", stop: float = 1.0) -> Path:
    path = tmp_path / "external.yaml"
    path.write_text(
        f"extends: {ROOT / 'scenarios' / 'paper_regulation.yaml'}\nplots: []\ntime: {{stop: {stop}}}\n"
        f"slaves:\n  plant:\n    type: dcp\n"
        f"    dcp: {{description: '{desc_file}', mode: {mode}, configure_timeout: 0.5}}\n"
    )
    return path


def test_a_slave_that_never_answers_is_named_and_stopped(tmp_path, capsys):
    mute = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    mute.bind(("127.0.0.1", 0))
    _, _, text = dd.for_fmu(_plant_fmu(), "127.0.0.1", mute.getsockname()[1])
    (tmp_path / "mute.dcpx").write_text(text)
    code, m, _ = _run(tmp_path, "mute", _external(tmp_path, tmp_path / "mute.dcpx"))
    err = capsys.readouterr().err
    assert code == 1 and m["run"]["status"] == "failed"
    assert f"the DCP slave at 127.0.0.1:{mute.getsockname()[1]} did not answer STC_register within 0.5 s" in err
    mute.settimeout(0.5)
    got = []
    try:
        while True:
            got.append(dp.decode(mute.recv(2048)).name)
    except TimeoutError:
        pass
    assert "STC_register" in got and got[-1] == "STC_stop"  # told to stop on the way out


def test_a_nack_is_a_named_failure_with_its_error_code(tmp_path, capsys):
    proc, _, _ = _start_slave(tmp_path, "--nack", "STC_prepare")
    try:
        code, _m, _ = _run(tmp_path, "nack", _external(tmp_path, tmp_path / "slave.dcpx"))
    finally:
        err = _stop(proc)
    assert code == 1
    assert "answered STC_prepare with RSP_nack: PROTOCOL_ERROR_GENERIC (0x1001) (its state: CONFIGURATION)" in (
        capsys.readouterr().err
    )
    assert "STC_deregister 1" in err  # the master ends the registration it made


def test_a_slave_in_an_error_state_ends_the_run_with_state_and_code(tmp_path, capsys):
    proc, _, _ = _start_slave(tmp_path, "--fail-after", "0.5")
    try:
        code, m, out = _run(tmp_path, "error", _external(tmp_path, tmp_path / "slave.dcpx", stop=3.0))
    finally:
        err = _stop(proc)
    assert code == 1 and m["run"]["status"] == "failed"
    assert "entered ERROR_RESOLVED: error PROTOCOL_ERROR_GENERIC (0x1001)" in capsys.readouterr().err
    _, data = read_csv(out / "results.csv")
    assert data.shape[0] >= 400  # every row before the failure kept
    assert "STC_deregister 1" in err


def test_the_master_counts_and_drops_random_datagrams():
    slave = DCPSlave("plant", {"y": Variable("y", "output")}, {"description": "unused", "step": 1e-3})
    slave.bind([], ["y"])
    slave.stats = {"invalid": 0, "received": 0, "gaps": 0, "late": 0, "out_of_window": 0, "resyncs": 0}
    slave._log, slave._heartbeat, slave._awaiting, slave._have_rx, slave._jump = [], None, -1, False, None
    slave.out_fmt, slave._error_state, slave.state = dp.payload_format([9]), None, None
    rng = np.random.default_rng(5)
    good = dp.encode(dp.make(dp.DAT_INPUT_OUTPUT, struct.pack("<d", 0.75), seq=7, data_id=2))
    for _ in range(2000):
        n = int(rng.integers(0, 30))
        data = rng.bytes(n) if rng.random() < 0.5 else good[: max(n % len(good), 1)]
        slave._handle(data)
    slave._handle(good)
    assert slave.get_outputs() == [0.75] and slave.stats["received"] >= 1
    assert slave.stats["invalid"] >= 1500


# ---------------------------------------------------------------- scenario checks
@pytest.mark.parametrize(
    ("dcp", "message"),
    [
        ("{}", r"slaves\.plant\.dcp: a slave of type dcp needs dcp\.description"),
        ("{description: nothere.dcpx}", r"slaves\.plant\.dcp\.description: .*nothere\.dcpx: no such file"),
        ("{emulator: {lost: 0.1}}", r"dcp\.emulator\.lost: unknown emulator option 'lost'; did you mean 'loss'"),
        ("{emulator: {}, mode: HRT}", r"slaves\.plant\.dcp\.mode: expected one of SRT, NRT"),
    ],
)
def test_bad_dcp_sections_are_refused_with_the_key(tmp_path, capsys, dcp, message):
    path = tmp_path / "bad.yaml"
    path.write_text(
        f"extends: {ROOT / 'scenarios' / 'paper_regulation.yaml'}\nslaves:\n  plant:\n    type: dcp\n    dcp: {dcp}\n"
    )
    assert main(["validate", str(path)]) == 2
    assert re.search(message, capsys.readouterr().err)


# ---------------------------------------------------------------- the reference implementation
DCPLIB = os.environ.get("SLFM_DCPLIB")


@pytest.mark.slow
@pytest.mark.skipif(not DCPLIB, reason="SLFM_DCPLIB (a DCPLib build, see scripts/dcplib_crosscheck.py) is not set")
def test_against_dcplib_both_ways(tmp_path):
    proc = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "dcplib_crosscheck.py"), "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "(a) our master against DCPLib's example slave: ok" in proc.stdout
    assert "(b) DCPLib's example master against our slave: ok" in proc.stdout


def test_the_heartbeat_is_kept_while_the_engine_starts_up(tmp_path):
    # between initialization and the first step the engine prepares its run (files, pacing) for as long
    # as it takes; a slave monitoring a 0.2 s heartbeat must not fall into its error state meanwhile
    proc, _, desc = _start_slave(tmp_path, "--heartbeat", "0.2")
    slave = DCPSlave(
        "plant", desc.interface(), {"description": str(tmp_path / "slave.dcpx"), "step": 1e-3, "mode": "NRT"}
    )
    try:
        slave.bind(["tau"], ["theta_t", "theta_c"])
        slave.setup(0.0, {})
        slave.enter_initialization()
        slave.exit_initialization()
        time.sleep(1.0)
        for k in range(3):
            slave.set_inputs([0.1])
            slave.do_step(k * 1e-3, 1e-3)
        assert slave.state == dp.STATE["RUNNING"] and slave.get_outputs()[0] > 0.0
    finally:
        slave.terminate()
        err = _stop(proc)
    assert "STC_stop 1" in err and "STC_deregister 1" in err


def test_the_silence_timer_starts_with_the_run_not_with_initialization(tmp_path):
    # the t0 outputs arrive at initialization; an engine that takes longer than the watchdog's timeout to
    # reach its first step must not trip on that gap, with a slave whose outputs come late
    proc, _, desc = _start_slave(tmp_path, "--latency-ms", "5")
    config = {"description": str(tmp_path / "slave.dcpx"), "step": 1e-3, "watchdog": {"misses": 50, "timeout": 0.1}}
    slave = DCPSlave("plant", desc.interface(), config)
    try:
        slave.bind(["tau"], ["theta_t"])
        slave.setup(0.0, {})
        slave.exit_initialization()
        time.sleep(0.3)
        for k in range(20):
            slave.do_step(k * 1e-3, 1e-3)
            time.sleep(1e-3)
        assert slave.stats["received"] >= 2
    finally:
        slave.terminate()
        _stop(proc)
