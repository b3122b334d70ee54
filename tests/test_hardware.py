"""The servo bus: Protocol 2.0 packets, the MX-64 control table, the emulator, ``hardware run``
with its safety supervisor, and the MCAP log."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from tests.conftest import as_from_a_terminal
from tiago_ftc.actuator import protocol as p2
from tiago_ftc.actuator.emulator import BusEmulator
from tiago_ftc.actuator.mx64 import ServoMemory
from tiago_ftc.cli.common import synthesis_config
from tiago_ftc.config.bus import BusConfig
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.control.controller import Controller
from tiago_ftc.pipeline.hardware import (
    EXIT_BUS,
    EXIT_DONE,
    EXIT_INTERRUPTED,
    EXIT_SAFETY,
    BusError,
    run_hardware,
)
from tiago_ftc.pipeline.mcap_log import TOPICS

BUS = default_config_path("bus", "mx64_pantilt")

#: Every test here runs on the wall clock with the emulator in another process.
pytestmark = pytest.mark.realtime

# --- packets against the e-manual's examples (Protocol 2.0) -----------------------------

EXAMPLES = [
    (p2.instruction_packet(1, p2.PING), "FF FF FD 00 01 03 00 01 19 4E"),
    (p2.status_packet(1, 0, bytes([0x06, 0x04, 0x26])), "FF FF FD 00 01 07 00 55 00 06 04 26 65 5D"),
    (p2.instruction_packet(1, p2.READ, bytes([0x84, 0, 4, 0])), "FF FF FD 00 01 07 00 02 84 00 04 00 1D 15"),
    (p2.status_packet(1, 0, bytes([0xA6, 0, 0, 0])), "FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0"),
    (p2.instruction_packet(1, p2.WRITE, bytes([0x74, 0, 0, 2, 0, 0])), "FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89"),
    (p2.status_packet(1), "FF FF FD 00 01 04 00 55 00 A1 0C"),
    (p2.instruction_packet(0xFE, p2.SYNC_READ, bytes([0x84, 0, 4, 0, 1, 2])), "FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA"),
    (
        p2.instruction_packet(0xFE, p2.SYNC_WRITE, bytes([0x74, 0, 4, 0, 1, 0x96, 0, 0, 0, 2, 0xAA, 0, 0, 0])),
        "FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87",
    ),
    (
        p2.instruction_packet(0xFE, p2.BULK_READ, bytes([1, 0x90, 0, 2, 0, 2, 0x92, 0, 1, 0])),
        "FF FF FD 00 FE 0D 00 92 01 90 00 02 00 02 92 00 01 00 1A 05",
    ),
]  # fmt: skip


@pytest.mark.parametrize(("packet", "manual"), EXAMPLES)
def test_packets_are_the_e_manuals_bytes(packet, manual):
    """Instruction and status packets, CRC included, as the e-manual prints them; decoded
    back whole; and ROBOTIS's SDK computes the same CRC (an independent implementation)."""
    from dynamixel_sdk.protocol2_packet_handler import Protocol2PacketHandler

    assert packet.hex(" ").upper() == manual
    (pk,) = p2.PacketReader().feed(packet)
    assert pk.crc_ok and p2.instruction_packet(pk.id, pk.instruction, pk.params) == packet
    sdk = Protocol2PacketHandler()
    assert sdk.updateCRC(0, bytearray(packet), len(packet) - 2) == packet[-2] | packet[-1] << 8


def test_byte_stuffing_round_trips_and_matches_the_sdk():
    from dynamixel_sdk.protocol2_packet_handler import Protocol2PacketHandler

    body = bytes([0xFF, 0xFF, 0xFD, 0x01, 0xFF, 0xFF, 0xFD, 0xFD])
    assert p2.stuff(body) == bytes([0xFF, 0xFF, 0xFD, 0xFD, 0x01, 0xFF, 0xFF, 0xFD, 0xFD, 0xFD])
    assert p2.unstuff(p2.stuff(body)) == body
    pkt = p2.status_packet(2, 0, body)
    assert bytes(Protocol2PacketHandler().removeStuffing(list(pkt)))[9 : 9 + len(body)] == body
    # split anywhere, with noise before it: the reader still finds the one packet
    reader = p2.PacketReader()
    got = reader.feed(b"\x00\xff\x13" + pkt[:6]) + reader.feed(pkt[6:])
    assert len(got) == 1 and got[0].params == bytes([0]) + body


def _bus() -> BusConfig:
    return load_config(BUS, BusConfig)


def _ask(em: BusEmulator, packet: bytes, now: float = 0.0) -> list[p2.Packet]:
    out = []
    for pk in p2.PacketReader().feed(packet):
        for r in em.handle(pk, now):
            out += p2.PacketReader().feed(r)
    return out


def test_status_errors_follow_the_e_manual():
    """CRC error, instruction error, data range error, access error (EEPROM with the torque
    on, a read-only entry), data length error; and the Alert bit with a hardware error."""
    em = BusEmulator(_bus(), None)
    bad = bytearray(p2.instruction_packet(1, p2.READ, bytes([0x84, 0, 4, 0])))
    bad[-1] ^= 0xFF
    assert _ask(em, bytes(bad))[0].error == 0x03
    assert _ask(em, p2.instruction_packet(1, 0x77))[0].error == 0x02
    assert _ask(em, p2.instruction_packet(1, p2.READ, bytes([0x94, 0x02, 4, 0])))[0].error == 0x04
    assert _ask(em, p2.instruction_packet(1, p2.WRITE, bytes([64, 0, 1])))[0].error == 0
    assert _ask(em, p2.instruction_packet(1, p2.WRITE, bytes([11, 0, 0])))[0].error == 0x07
    assert (
        _ask(em, p2.instruction_packet(1, p2.WRITE, bytes([132, 0, 1, 0, 0, 0])))[0].error == 0x07
    )
    assert _ask(em, p2.instruction_packet(1, p2.WRITE, bytes([102, 0, 0x10])))[0].error == 0x05
    big = (5000).to_bytes(2, "little", signed=True)
    assert _ask(em, p2.instruction_packet(1, p2.WRITE, bytes([102, 0]) + big))[0].error == 0x04
    (ping,) = _ask(em, p2.instruction_packet(2, p2.PING))
    assert int.from_bytes(ping.params[1:3], "little") == 311  # MX-64(2.0)
    assert len(_ask(em, p2.instruction_packet(p2.BROADCAST_ID, p2.PING))) == 2
    assert _ask(em, p2.instruction_packet(3, p2.PING)) == []  # nobody is ID 3
    em.servos[2].set("hardware_error_status", 0x20)
    assert _ask(em, p2.instruction_packet(2, p2.PING))[0].error & p2.ALERT


def test_a_servo_memory_keeps_what_it_was_written_and_refuses_the_rest():
    m = ServoMemory(7)
    assert m.get("id") == 7 and m.get("model_number") == 311 and m.get("operating_mode") == 3
    assert m.write(102, (-1000).to_bytes(2, "little", signed=True)) == 0
    assert m.get("goal_current") == -1000
    err, data = m.read(126, 10)
    assert err == 0 and len(data) == 10


def test_the_emulator_answers_sync_and_bulk_reads_in_the_ids_order():
    em = BusEmulator(_bus(), None)
    replies = _ask(em, p2.instruction_packet(0xFE, p2.SYNC_READ, bytes([132, 0, 4, 0, 2, 1])))
    assert [r.id for r in replies] == [2, 1]
    assert all(int.from_bytes(r.params[1:5], "little") == 2048 for r in replies)
    replies = _ask(
        em, p2.instruction_packet(0xFE, p2.BULK_READ, bytes([1, 0, 0, 2, 0, 2, 146, 0, 1, 0]))
    )
    assert [(r.id, len(r.params) - 1) for r in replies] == [(1, 2), (2, 1)]
    assert (
        _ask(
            em, p2.instruction_packet(0xFE, p2.SYNC_WRITE, bytes([102, 0, 2, 0, 1, 5, 0, 2, 6, 0]))
        )
        == []
    )
    assert em.servos[1].get("goal_current") == 5 and em.servos[2].get("goal_current") == 6


# --- the closed loop through the emulator -----------------------------------------------


class Emulator:
    """``tiago-ftc hardware emulate`` in its own process (the host's busy polling would
    starve a thread of the same interpreter)."""

    def __init__(self, folder: Path, *flags: str, bus: Path = BUS):
        self.link = folder / "dxl"
        self.out = folder / "emulator"
        cmd = [
            sys.executable,
            "-m",
            "tiago_ftc.cli",
            "hardware",
            "emulate",
            "--link",
            str(self.link),
        ]
        cmd += ["--bus", str(bus), "--out", str(self.out), "--duration", "120", *flags]
        self.proc = subprocess.Popen(
            cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            preexec_fn=as_from_a_terminal,
        )  # fmt: skip
        t0 = time.monotonic()
        while not self.link.exists():
            if self.proc.poll() is not None or time.monotonic() - t0 > 90:
                raise RuntimeError(f"the emulator did not start: {self.proc.communicate()}")
            time.sleep(0.05)

    def truth(self) -> pd.DataFrame:
        """Stop it (Ctrl-C) and read what it logged (its registers in ``self.registers``)."""
        for attempt in range(3):  # a Ctrl-C again if a loaded machine kept it from the first
            self.proc.send_signal(2)
            try:
                self.proc.communicate(timeout=30)
                break
            except subprocess.TimeoutExpired:
                if attempt == 2:
                    self.proc.kill()
                    raise
        self.registers = json.loads((self.out / "registers.json").read_text())
        return pd.read_csv(self.out / "truth.csv")


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    """One results folder for the module: the thesis designs are solved once, here."""
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

    out = tmp_path_factory.mktemp("hw")
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    variant = load_controller("complete-pio").variant
    ensure_synthesis(
        robot=robot, synthesis=synthesis_config(None, robot), variants=[variant], out=out,
        pole_map=False,
    )  # fmt: skip
    # the shipped bus with a watchdog of 10 samples: what these tests check is each rule's
    # logic, not whether this machine keeps a 10 ms loop under its load (docs/hardware.md)
    _bus_file(out / "bus.yaml", comm_failures=10)
    return out


def _bus_file(path: Path, **changes) -> Path:
    data = yaml.safe_load(BUS.read_text())
    for key, value in changes.items():
        if key == "tilt_soft_limits":
            data["joints"][1]["soft_limits_deg"] = value
        elif key == "model_number":
            data[key] = value
        else:
            data["safety"][key] = value
    from tiago_ftc.config.loader import resolve_resource

    data["identified"] = str(resolve_resource(data["identified"], BUS, "actuator"))
    path.write_text(yaml.safe_dump(data))
    return path


def _run(store: Path, emu: Emulator, *, duration: float, bus: Path | None = None, **kw):
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    syn = synthesis_config(None, robot)
    return run_hardware(
        port=str(emu.link),
        robot=robot,
        synthesis=syn,
        controller=load_controller(kw.pop("controller", "complete-pio")),
        scenario=load_scenario("mass-on-top"),
        bus_path=bus or store / "bus.yaml",
        out=store,
        duration=duration,
        **kw,
    )


def _mcap(path: Path) -> dict[str, int]:
    """Messages per (topic, schema name), read back with the MCAP reader and its ROS 2
    decoder."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    counts: dict = {}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, _, msg in reader.iter_decoded_messages():
            key = (channel.topic, schema.name)
            counts[key] = counts.get(key, 0) + 1
            if channel.topic == "/joint_states":
                assert list(msg.name) == ["pan", "tilt"] and len(msg.position) == 2
    return counts


def test_a_closed_loop_through_the_emulator_tracks_and_logs(store, tmp_path):
    """4 s of complete-pio over the emulated bus: exit 0, tracking, torque off at the end,
    the MCAP log read back with the ROS 2 schema names, the run in the store."""
    emu = Emulator(tmp_path)
    res = _run(store, emu, duration=4.0)
    truth = emu.truth()
    assert res.exit_code == EXIT_DONE and res.stop is None and res.samples == 400
    assert res.mse_deg2[0] < 1.0 and res.mse_deg2[1] < 1.0
    assert res.cycle_ms["p50"] < 10.0
    trace = pd.read_parquet(res.files["trace"])
    valid = int(trace.theta1.notna().sum())  # a sample whose reads all failed holds its command
    assert len(trace) == 400 and valid >= 390
    counts = _mcap(Path(res.files["mcap"]))
    for topic, schema in TOPICS.items():
        if topic != "/ftc/fault_true":  # a simulation's truth, not the bus's
            assert counts[(topic, schema)] == valid
    assert {"h1", "h4", "current1_mA", "current2_mA", "f2_hat"} <= set(trace.columns)
    side = json.loads(Path(res.files["sidecar"]).read_text())
    assert side["experiment"] == "hardware" and side["backend"] == "hardware"
    # the emulator's head followed the measured one, and its currents were off at the end
    assert truth.q2.abs().max() > np.deg2rad(5)
    assert (truth[["i1_mA", "i2_mA"]].iloc[-3:] == 0).all().all()
    assert all(s["torque_enable"] == 0 for s in emu.registers["servos"].values())
    assert res.torque_off_confirmed
    _evaluated_beside_simulation(store, res, emu)


def _evaluated_beside_simulation(store: Path, res, emu: Emulator) -> None:
    """``evaluate --experiment hardware`` puts the run beside the simulation of its scenario's
    -hw twin (simulated into the same store), with f̂ against the emulator's truth kept in the
    run's folder, its limit flags and cycle times."""
    import shutil

    from typer.testing import CliRunner

    from tiago_ftc.cli.app import app

    run_dir = Path(res.files["mcap"]).parent
    shutil.copy(emu.out / "truth.csv", run_dir / "truth.csv")
    sim = ["simulate", "--scenario", "mass-on-top-hw", "--controller", "complete-pio"]
    assert CliRunner().invoke(app, [*sim, "--duration", "4", "--out", str(store)]).exit_code == 0
    r = CliRunner().invoke(app, ["evaluate", "--out", str(store), "--experiment", "hardware"])
    assert r.exit_code == 0, r.output
    table = pd.read_csv(store / "hardware" / "tables" / "hardware_vs_simulation.csv")
    hw = table[table.source == "hardware"].iloc[0]
    sim_row = table[table.source == "simulate"].iloc[0]
    assert (sim_row.experiment, sim_row.scenario) == ("adhoc", "mass-on-top-hw")
    assert hw.mse_theta2_deg2 < 1.0
    # 4 s: the mass (on at 10 s) is not on yet, so f̂'s error is undefined on both, alike
    assert np.isnan(hw.f2_mean_pct) == np.isnan(sim_row.f2_mean_pct)
    assert hw.cycle_p50_ms == pytest.approx(res.cycle_ms["p50"], rel=1e-5)  # CSV: 6 digits
    assert hw.limits_ok in (True, False)
    assert "beside the simulation" in (store / "hardware" / "report.md").read_text()


def _narrow(tmp_path: Path, **changes) -> Path:
    return _bus_file(tmp_path / "bus.yaml", comm_failures=10, **changes)


def _stopped(res, rule: str, emu: Emulator, ts: float = 0.01) -> None:
    """The stop names its rule, the torque-off writes took less than a sample and reached
    both servos within one sample of the stop (their Torque Enable and Goal Current 0), and the
    log is complete up to the stop."""
    emu.truth()
    assert res.stop is not None and res.stop.rule == rule, res.stop
    assert res.exit_code == (EXIT_INTERRUPTED if rule == "interrupted" else EXIT_SAFETY)
    assert res.torque_off_s is not None and res.torque_off_s < ts
    # a silent bus cannot acknowledge (nor, at times, a corrupting one); the others do
    if rule not in ("comm-loss", "corrupt-replies"):
        assert res.torque_off_confirmed
    n = _mcap(Path(res.files["mcap"]))[("/joint_states", "sensor_msgs/msg/JointState")]
    trace = pd.read_parquet(res.files["trace"])
    assert len(trace) == res.samples and n == trace.theta1.notna().sum()
    assert res.stop.sample >= res.samples - 1
    regs = emu.registers
    if rule == "comm-loss":
        return  # the emulator's cut cable: nothing reaches the servos any more
    for servo in regs["servos"].values():
        assert servo["torque_enable"] == 0 and servo["goal_current"] == 0
    off = [t for t, _, on in regs["torque_events"] if on == 0]
    # the emulator's clock starts at the first Torque Enable, a few ms before the run's
    assert off and max(off) < (res.stop.sample + 1) * ts + 0.03


@pytest.mark.parametrize(
    ("rule", "flags", "bus_changes"),
    [
        ("position", (), {"tilt_soft_limits": [-60.0, 3.0]}),
        ("velocity", (), {"velocity_limit": 0.15}),
        ("comm-loss", ("--silent-after", "1.0"), {}),
        ("corrupt-replies", ("--corrupt", "0.5", "--faults-from", "1.0"), {}),
        ("hardware-error", ("--hardware-error-at", "1.0"), {}),
    ],
)
def test_every_safety_rule_stops_with_the_torque_off(store, tmp_path, rule, flags, bus_changes):
    bus = _narrow(tmp_path, **bus_changes)
    emu = Emulator(tmp_path, *flags, bus=bus)
    res = _run(store, emu, duration=5.0, bus=bus)
    _stopped(res, rule, emu)
    if rule == "position":
        assert res.stop.joint == "tilt" and res.stop.value > 3.0


def test_an_exception_in_the_controller_is_a_stop(store, tmp_path, monkeypatch):
    step = Controller.step
    calls = {"n": 0}

    def failing(self, y, ref):
        calls["n"] += 1
        if calls["n"] == 80:
            raise FloatingPointError("the observer blew up")
        return step(self, y, ref)

    monkeypatch.setattr(Controller, "step", failing)
    emu = Emulator(tmp_path)
    res = _run(store, emu, duration=5.0)
    _stopped(res, "controller-exception", emu)
    assert "the observer blew up" in res.stop.detail


def test_ctrl_c_stops_with_130_and_the_torque_off(store, tmp_path):
    emu = Emulator(tmp_path)
    stop = threading.Event()
    threading.Timer(2.5, stop.set).start()  # the designs are stored: the loop runs by then
    res = _run(store, emu, duration=10.0, stop_event=stop)
    assert res.samples > 20
    _stopped(res, "interrupted", emu)


def test_the_cli_run_exits_130_on_sigint(store, tmp_path):
    """A real Ctrl-C (SIGINT to the command's process group) on ``hardware run``."""
    emu = Emulator(tmp_path)
    cmd = [sys.executable, "-m", "tiago_ftc.cli", "hardware", "run", "--port", str(emu.link)]
    cmd += ["--controller", "complete-pio", "--duration", "30", "--out", str(store), "--json"]
    cmd += ["--bus", str(store / "bus.yaml")]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        preexec_fn=as_from_a_terminal, start_new_session=True,
    )  # fmt: skip
    # the loop has started when the command says so on stderr; then a second of samples
    line = ""
    while "Ctrl-C stops" not in line:
        line = proc.stderr.readline()
        assert line, "the run ended before it started"
    time.sleep(1.0)
    os.killpg(proc.pid, 2)
    out, err = proc.communicate(timeout=60)
    emu.truth()
    assert proc.returncode == EXIT_INTERRUPTED, err
    assert json.loads(out)["stop"]["rule"] == "interrupted"


def test_a_bus_nobody_answers_on_is_exit_6(store, tmp_path):
    """A pty with no emulator behind it: the PINGs time out, exit 6, nothing driven."""
    import pty

    master, slave = pty.openpty()
    link = tmp_path / "dead"
    link.symlink_to(os.ttyname(slave))
    fake = type("E", (), {"link": link})()
    with pytest.raises(BusError, match="does not answer a PING") as exc:
        _run(store, fake, duration=1.0)
    assert exc.value.exit_code == EXIT_BUS
    os.close(master)
    os.close(slave)


def test_a_slow_device_gets_the_reply_timeout_its_round_trip_needs(store, tmp_path):
    """A device that answers 4.5 ms late (beyond the 3 ms reply timeout): start-up waits for
    it, measures the round trip, and the loop waits 1.5× that, so no sample is lost and no late
    reply is read as the next request's (the Hardware Error Status read as the ping's model
    number, before the start-up timeout)."""
    emu = Emulator(tmp_path, "--latency-ms", "4.5")
    res = _run(store, emu, duration=2.0)
    emu.truth()
    assert res.exit_code == EXIT_DONE, res.stop
    summary = json.loads((Path(res.files["mcap"]).parent / "summary.json").read_text())
    assert 4.5 < summary["bus_round_trip_ms"] < 8.0
    assert summary["reply_timeout_ms"] == pytest.approx(
        max(3.0, min(1.5 * summary["bus_round_trip_ms"], 8.0))
    )
    trace = pd.read_parquet(res.files["trace"])
    assert trace.theta1.notna().mean() > 0.97  # the odd sample a loaded machine loses


def test_a_bus_too_slow_for_the_period_is_refused_before_the_torque(store, tmp_path):
    """A round trip over 80 % of the 10 ms sample: exit 6 with the measured round trip and
    the adapter's latency timer named, and the torque never enabled."""
    emu = Emulator(tmp_path, "--latency-ms", "9")
    with pytest.raises(BusError, match=r"round trip is \d+\.\d ms.*latency timer") as exc:
        _run(store, emu, duration=1.0)
    assert exc.value.exit_code == EXIT_BUS
    emu.truth()
    assert emu.registers["torque_events"] == []  # Torque Enable was never written 1


def test_a_wrong_servo_model_is_refused_by_name(store, tmp_path):
    """The bus file expects another model than the MX-64(2.0)s that answer: exit 6, the model
    named, no torque enabled."""
    bus = _narrow(tmp_path, model_number=1020)
    emu = Emulator(tmp_path, bus=bus)
    with pytest.raises(BusError, match="is model 311, not the expected 1020"):
        _run(store, emu, duration=1.0, bus=bus)
    truth = emu.truth()
    assert (truth[["i1_mA", "i2_mA"]] == 0).all().all()
