"""``tiago-ftc hardware``: the controller on a Dynamixel Protocol 2.0 bus, and a bus emulator.

:func:`run_hardware` drives two current-controlled MX-64(2.0) servos with ROBOTIS's
``dynamixel-sdk`` at the controller's sample time: one GroupSyncRead of Present Current,
Velocity and Position per sample, the same compiled controller as ``simulate`` and ``export``,
torque → Goal Current through the identified servo model, one GroupSyncWrite. The safety
supervisor (:mod:`tiago_ftc.actuator.safety`) checks every sample; on any stop both servos get
Goal Current 0 and Torque Enable 0. The run is logged as ``run.mcap`` (ROS 2 messages) and into
the run store (experiment ``hardware``).

:func:`emulate` serves :class:`~tiago_ftc.actuator.emulator.BusEmulator` on a pseudo-terminal.
docs/hardware.md.
"""

from __future__ import annotations

import dataclasses
import gc
import math
import os
import select
import signal
import threading
import time
import tty
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from tiago_ftc.actuator import protocol as p2
from tiago_ftc.actuator.emulator import (
    RAD_S_PER_VELOCITY_UNIT,
    BusEmulator,
    FaultInjection,
    HeadPhysics,
)
from tiago_ftc.actuator.mx64 import COUNTS_PER_REV, CURRENT_UNIT_MA, ENTRIES
from tiago_ftc.actuator.safety import Stop, Supervisor
from tiago_ftc.config.bus import BusConfig
from tiago_ftc.config.controller import ControllerConfig, required_observers
from tiago_ftc.config.loader import load_config, resolve_resource
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.config.servo import ActuatorConfig
from tiago_ftc.control.controller import BufferedFunction, Controller
from tiago_ftc.errors import ConfigError, TiagoFtcError
from tiago_ftc.io import atomic_write_text, write_json
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.pipeline.mcap_log import trace_to_mcap
from tiago_ftc.pipeline.run_store import write_run
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
from tiago_ftc.sim.run import RunResult
from tiago_ftc.sim.scenario import reference
from tiago_ftc.sim.servo import current_command

__all__ = [
    "BusError",
    "HardwareRun",
    "run_hardware",
    "probe",
    "emulate",
    "open_link",
    "serve",
    "EXIT_DONE",
    "EXIT_SAFETY",
    "EXIT_BUS",
    "EXIT_INTERRUPTED",
]

EXIT_DONE, EXIT_SAFETY, EXIT_BUS, EXIT_INTERRUPTED = 0, 5, 6, 130
#: Attempts of each start-up transfer: no deadline yet, so a slow first reply is waited for.
STARTUP_TRIES = 10
#: How long the line must stay quiet after a failed start-up transaction before the next, ms.
QUIET_MS = 10.0
#: The share of a sample period a read may take (the rest: the controller and the write).
READ_BUDGET = 0.8
#: Present Current (126, 2) + Present Velocity (128, 4) + Present Position (132, 4).
READ_ADDRESS, READ_LENGTH = 126, 10
_A = {name: (e.address, e.size) for name, e in ENTRIES.items()}


class BusError(TiagoFtcError):
    """The bus or a servo did not answer as expected at start-up (exit code 6).

    ``file`` names the port (or the bus file), ``key_path`` the bus file's key to check.
    """

    exit_code = EXIT_BUS

    def __init__(self, message: str, file: str | None = None, key_path: str | None = None):
        self.file, self.key_path, self.detail = file, key_path, message
        where = ": ".join(p for p in (file, key_path) if p)
        super().__init__(f"{where}: {message}" if where else message)


@dataclass
class HardwareRun:
    """What a hardware run did: its samples, the stop, the cycle times and the files."""

    samples: int
    exit_code: int
    stop: Stop | None
    cycle_ms: dict
    overruns: int
    mse_deg2: list[float]
    files: dict[str, str] = field(default_factory=dict)
    torque_off_s: float | None = None  # from the stop until the torque-off commands were sent
    torque_off_confirmed: bool = False  # every servo acknowledged them


# --- the host side: dynamixel-sdk ------------------------------------------------------


#: A gap between two polls of a status-packet wait longer than this, ms, is a stall of this
#: process, not silence of the bus (the wait polls every 0.2 ms).
STALL_MS = 2.0
#: The most stall time one packet's reply timeout is extended by, ms: a bound for a host that
#: keeps stalling; a silent bus is still found after the reply timeout of waiting awake.
STALL_CAP_MS = 100.0


def _sdk():
    import dynamixel_sdk

    return dynamixel_sdk


def _port(name: str, bus: BusConfig):
    """A ``dynamixel_sdk.PortHandler`` whose reply timeout is the bus file's (the SDK's own,
    two 16 ms latency timers, would miss every sample after one lost reply)."""
    sdk = _sdk()

    class Port(sdk.PortHandler):
        def setPacketTimeout(self, packet_length):  # noqa: N802 - the SDK's name
            self.packet_start_time = self.getCurrentTime()
            self.packet_timeout = self.tx_time_per_byte * packet_length + self.reply_timeout_ms
            self.last_poll = self.packet_start_time
            self.stalled_ms = 0.0

        def isPacketTimeout(self):  # noqa: N802
            # The wait polls every 0.2 ms. A longer gap between two polls is time this process
            # did not run (the scheduler, a paused VM): not time the servos were silent, so it
            # does not count towards the reply timeout, up to STALL_CAP_MS per packet.
            now = self.getCurrentTime()
            gap, self.last_poll = now - self.last_poll, now
            if gap > STALL_MS:
                credit = min(gap, STALL_CAP_MS - self.stalled_ms)
                self.packet_start_time += credit
                self.stalled_ms += credit
            return super().isPacketTimeout()

        def readPort(self, length):  # noqa: N802
            # The SDK polls a non-blocking port in a tight loop while it waits for a status
            # packet: wait for bytes on the descriptor instead (woken as soon as they come),
            # so that the wait leaves the CPU to the rest of the machine (an emulator, a
            # robot's other processes) instead of starving it.
            data = self.ser.read(length)
            if not data:
                select.select([self.ser.fileno()], [], [], 2e-4)
                data = self.ser.read(length)
            return data

    port = Port(name)
    port.reply_timeout_ms = bus.reply_timeout_ms
    try:
        opened = port.openPort()
    except Exception as exc:  # serial.SerialException and OSError: the device path
        raise BusError(f"cannot open the port: {exc}", file=name) from None
    if not opened or not port.setBaudRate(bus.baudrate):
        raise BusError(f"cannot open the port at {bus.baudrate} baud", file=name)
    return port


class _Bus:
    """The servos of a bus file through the SDK: start-up, one sample's read and write."""

    def __init__(self, port_name: str, bus: BusConfig):
        sdk = _sdk()
        self.sdk, self.bus = sdk, bus
        self.port = _port(port_name, bus)
        self.ph = sdk.PacketHandler(2.0)
        self.ids = [j.id for j in bus.joints]
        self.round_trips: list[float] = []  # s, of the start-up transactions
        self.round_trip_ms = float("nan")  # their median
        self.loop_timeout_ms = bus.reply_timeout_ms  # the sample loop's reply timeout
        self.reader = sdk.GroupSyncRead(self.port, self.ph, READ_ADDRESS, READ_LENGTH)
        for i in self.ids:
            self.reader.addParam(i)
        self.writer = sdk.GroupSyncWrite(self.port, self.ph, _A["goal_current"][0], 2)

    def close(self) -> None:
        self.port.closePort()

    def _ok(self, result: int, error: int) -> bool:
        return result == self.sdk.COMM_SUCCESS and (error & 0x7F) == 0

    def write(self, dxl_id: int, name: str, value: int, tries: int = 3) -> bool:
        addr, size = _A[name]
        fn = {1: self.ph.write1ByteTxRx, 2: self.ph.write2ByteTxRx, 4: self.ph.write4ByteTxRx}
        for _ in range(tries):
            t0 = time.monotonic()
            result, error = fn[size](self.port, dxl_id, addr, int(value) & (2 ** (8 * size) - 1))
            if self._ok(result, error):
                self.round_trips.append(time.monotonic() - t0)
                return True
            self.drain()
        return False

    def read(self, dxl_id: int, name: str, tries: int = 3) -> int | None:
        addr, size = _A[name]
        fn = {1: self.ph.read1ByteTxRx, 2: self.ph.read2ByteTxRx, 4: self.ph.read4ByteTxRx}
        for _ in range(tries):
            t0 = time.monotonic()
            value, result, error = fn[size](self.port, dxl_id, addr)
            if self._ok(result, error):
                self.round_trips.append(time.monotonic() - t0)
                return int(value)
            self.drain()
        return None

    def drain(self) -> None:
        """After a failed transaction outside the sample loop: wait until the line has been
        quiet for :data:`QUIET_MS` (at most ``startup_timeout_ms``), then drop what came. A
        Protocol 2.0 status packet does not say which request it answers, so a late reply to
        the failed request would be taken for the next one's (a PING's model number read as
        Hardware Error Status)."""
        ser = self.port.ser
        now = time.monotonic()
        deadline, quiet_since, seen = now + self.bus.startup_timeout_ms / 1e3, now, ser.in_waiting
        while (now := time.monotonic()) < deadline and now - quiet_since < QUIET_MS / 1e3:
            time.sleep(0.002)
            if (n := ser.in_waiting) != seen:
                seen, quiet_since = n, time.monotonic()
        self.port.clearPort()

    def start(self, *, dry_run: bool, period_s: float) -> np.ndarray:
        """Ping, check the model, read the error status, set current mode and limits, read the
        start pose, enable torque (unless ``dry_run``). Returns the start pose, rad.

        Start-up waits up to ``startup_timeout_ms`` for each reply, and measures the bus's round
        trip on the way. The sample loop then waits ``reply_timeout_ms``, or 1.5× the median
        start-up round trip when that is longer (a slow adapter or device), raised to at most
        :data:`READ_BUDGET` of the period; a round trip over that budget cannot keep the
        period, and is refused before the torque is enabled."""
        bus = self.bus
        self.port.reply_timeout_ms = bus.startup_timeout_ms
        self.round_trips = []
        for j in bus.joints:
            model, result, error = None, None, 0
            for _ in range(STARTUP_TRIES):
                t0 = time.monotonic()
                model, result, error = self.ph.ping(self.port, j.id)
                if result == self.sdk.COMM_SUCCESS:
                    self.round_trips.append(time.monotonic() - t0)
                    break
                self.drain()
            if result != self.sdk.COMM_SUCCESS:
                raise BusError(
                    f"servo {j.name} (ID {j.id}) does not answer a PING: "
                    f"{self.ph.getTxRxResult(result)}",
                    key_path=f"joints[{bus.joints.index(j)}].id",
                )
            if model != bus.model_number and model not in bus.allow_models:
                raise BusError(
                    f"servo {j.name} (ID {j.id}) is model {model}, not the expected "
                    f"{bus.model_number} (MX-64(2.0)); list it in allow_models if its control "
                    "table is the same",
                    key_path="allow_models",
                )
            status = self.read(j.id, "hardware_error_status", STARTUP_TRIES)
            if status is None:
                raise BusError(f"servo {j.name} (ID {j.id}): Hardware Error Status unreadable")
            if status:
                raise BusError(
                    f"servo {j.name} (ID {j.id}) reports Hardware Error Status 0x{status:02x}: "
                    "clear it (power cycle or REBOOT) before a run"
                )
            steps = [("torque_enable", 0), ("operating_mode", 0)]
            steps.append(("current_limit", round(j.current_limit_mA / CURRENT_UNIT_MA)))
            if bus.return_delay_us is not None:
                steps.append(("return_delay_time", bus.return_delay_us // 2))
            steps.append(("goal_current", 0))
            for name, value in steps:
                if not self.write(j.id, name, value, STARTUP_TRIES):
                    raise BusError(f"servo {j.name} (ID {j.id}) refused writing {name} = {value}")
        q0 = np.zeros(2)
        for k, j in enumerate(bus.joints):
            counts = self.read(j.id, "present_position", STARTUP_TRIES)
            if counts is None:
                raise BusError(f"servo {j.name} (ID {j.id}): Present Position unreadable")
            q0[k] = _rad(_signed(counts, 4), j)
        # the median: one stalled transaction (of about fourteen) says nothing of the bus
        self.round_trip_ms = 1e3 * float(np.median(self.round_trips))
        budget = READ_BUDGET * 1e3 * period_s
        if self.round_trip_ms > budget:
            raise BusError(
                f"the bus's round trip is {self.round_trip_ms:.1f} ms at start-up, more than "
                f"{READ_BUDGET:.0%} of the {1e3 * period_s:g} ms sample: the loop cannot keep "
                "its period (a USB adapter's latency timer left at 16 ms? set it to 1 ms, "
                "docs/hardware.md)",
                key_path="reply_timeout_ms",
            )
        # the bus file's timeout at least (a fast loop, 2 ms, keeps its tolerance of stalls)
        self.loop_timeout_ms = max(bus.reply_timeout_ms, min(1.5 * self.round_trip_ms, budget))
        self.port.reply_timeout_ms = self.loop_timeout_ms
        if not dry_run:
            for j in bus.joints:
                if not self.write(j.id, "torque_enable", 1, STARTUP_TRIES):
                    raise BusError(f"servo {j.name} (ID {j.id}) refused Torque Enable")
        return q0

    def sample(self) -> tuple[bool, int, int, np.ndarray, list[int]]:
        """One GroupSyncRead, retried within the sample: ``(ok, reads, corrupt, raw, errors)``,
        ``raw`` (n_joints, 3) = Present Current, Velocity, Position in register units."""
        sdk = self.sdk
        reads = corrupt = 0
        for _ in range(1 + self.bus.safety.retries):
            reads += 1
            self.port.clearPort()  # no stale bytes of a failed attempt
            self.last_result = self.reader.txPacket()
            if self.last_result != sdk.COMM_SUCCESS:
                continue
            raw, errors, ok = np.zeros((len(self.ids), 3)), [], True
            for k, i in enumerate(self.ids):
                data, result, error = self.ph.readRx(self.port, i, READ_LENGTH)
                self.last_result = result
                if result != sdk.COMM_SUCCESS:
                    corrupt += result == sdk.COMM_RX_CORRUPT
                    ok = False
                    break
                b = bytes(data)
                raw[k] = (
                    int.from_bytes(b[0:2], "little", signed=True),
                    int.from_bytes(b[2:6], "little", signed=True),
                    int.from_bytes(b[6:10], "little", signed=True),
                )
                errors.append(error)
            if ok:
                return True, reads, corrupt, raw, errors
        return False, reads, corrupt, np.zeros((len(self.ids), 3)), []

    def command(self, units: np.ndarray) -> bool:
        """One GroupSyncWrite of Goal Current (register units, servo frame)."""
        self.writer.clearParam()
        for i, u in zip(self.ids, units, strict=True):
            v = int(u) & 0xFFFF
            self.writer.addParam(i, [v & 0xFF, v >> 8])
        return self.writer.txPacket() == self.sdk.COMM_SUCCESS

    def torque_off(self, tries: int) -> tuple[float, bool]:
        """Goal Current 0 and Torque Enable 0 on every servo.

        First without waiting for any reply (a SyncWrite of Goal Current 0 and a broadcast
        WRITE of Torque Enable 0: on the bus within a millisecond, whatever the servos
        answer), then confirmed per servo, each write retried. Returns the seconds until the
        unconfirmed commands were sent and whether every confirmation came back.
        """
        t0 = time.monotonic()
        self.command(np.zeros(len(self.ids)))
        self.ph.write1ByteTxOnly(self.port, p2.BROADCAST_ID, _A["torque_enable"][0], 0)
        sent = time.monotonic() - t0
        # the torque is off already: the confirmations are not real-time, and wait as long as
        # start-up does (a stalled machine or a slow device still acknowledges)
        self.port.reply_timeout_ms = self.bus.startup_timeout_ms
        ok = True
        for j in self.bus.joints:
            ok &= self.write(j.id, "goal_current", 0, tries)
            ok &= self.write(j.id, "torque_enable", 0, tries)
        return sent, ok


def _last(hw: _Bus) -> str:
    """What the SDK said of the last failed transfer, for a stop's message."""
    r = getattr(hw, "last_result", 0)
    return "" if r == hw.sdk.COMM_SUCCESS else f"; last transfer: {hw.ph.getTxRxResult(r)}"


def _signed(value: int, size: int) -> int:
    bits = 8 * size
    return value - (1 << bits) if value >= 1 << (bits - 1) else value


def _rad(counts: float, j) -> float:
    return j.direction * (counts - j.zero_offset) * 2 * math.pi / COUNTS_PER_REV


def load_bus(path: Path) -> tuple[BusConfig, ActuatorConfig]:
    """The bus file and the identified servo model it names (relative to it, or a shipped
    actuator by name)."""
    bus = load_config(path, BusConfig)
    ident = resolve_resource(bus.identified, Path(path), "actuator")
    return bus, load_config(ident, ActuatorConfig)


def probe(*, port: str, bus_path: Path) -> list[dict]:
    """Positions with the torque off (for zero offsets and directions): per joint, the
    raw counts and the angle the bus file makes of them."""
    bus, _ = load_bus(bus_path)
    b = _Bus(port, bus)
    b.port.reply_timeout_ms = bus.startup_timeout_ms  # nothing here is real-time
    try:
        out = []
        for j in bus.joints:
            model, result, _ = b.ph.ping(b.port, j.id)
            if result != b.sdk.COMM_SUCCESS:
                raise BusError(f"servo {j.name} (ID {j.id}) does not answer a PING")
            b.write(j.id, "torque_enable", 0)
            counts = b.read(j.id, "present_position")
            if counts is None:
                raise BusError(f"servo {j.name} (ID {j.id}): Present Position unreadable")
            c = _signed(counts, 4)
            out.append(
                {
                    "joint": j.name,
                    "id": j.id,
                    "model": model,
                    "counts": c,
                    "deg": math.degrees(_rad(c, j)),
                }
            )
        return out
    finally:
        b.close()


# Over 100 lines on purpose: the run from start-up to the stop, every step of a sample beside
# the next (read, convert, supervise, control, command, log) and the one exit path.
def run_hardware(
    *,
    port: str,
    robot: RobotConfig,
    synthesis: SynthesisConfig,
    controller: ControllerConfig,
    scenario: ScenarioConfig,
    bus_path: Path,
    out: Path,
    duration: float | None = None,
    dry_run: bool = False,
    stop_event: threading.Event | None = None,
    on_start=None,
) -> HardwareRun:
    """Run ``controller`` on the servos at ``port`` (docs/hardware.md).

    ``on_start(q0)`` is called once the servos are up (torque on), before the first sample.

    Returns the :class:`HardwareRun` (also when the supervisor stopped it: ``exit_code`` 5 and
    ``stop``); raises :class:`BusError` when the bus does not start. ``stop_event`` (tests, a
    caller's thread) stops it like a Ctrl-C (exit 130).
    """
    bus, identified = load_bus(bus_path)
    stored = ensure_synthesis(
        robot=robot,
        synthesis=synthesis,
        variants=[controller.variant] if controller.law == "pdc" else [],
        observers=required_observers(synthesis, [controller]),
        out=out,
        pole_map=False,
    )
    designs = stored.result
    ctrl = Controller.from_synthesis(
        controller, robot=robot, designs=designs, psi=synthesis.psi_value
    )
    gravity = HeadDynamics.from_config(robot).fn.gravity
    to_current = BufferedFunction(_current_function(identified, gravity, bus))
    ts = ctrl.ts
    n = int(round((duration if duration is not None else scenario.duration) / ts))
    t_grid = np.arange(n) * ts
    th_des, dth_des = reference(scenario, t_grid, robot)
    run_dir = Path(out) / "hardware" / scenario.name / controller.name
    run_dir.mkdir(parents=True, exist_ok=True)
    rows: list[tuple] = []
    internals: list[tuple] = []  # per logged sample: memberships and goal currents
    sup = Supervisor(bus)
    stop: Stop | None = None
    interrupted = False
    overruns = 0
    hw = _Bus(port, bus)
    previous = signal.getsignal(signal.SIGINT)

    def on_sigint(signum, frame):
        nonlocal interrupted
        interrupted = True

    in_main = threading.current_thread() is threading.main_thread()
    if in_main:
        signal.signal(signal.SIGINT, on_sigint)
    # no collector pauses inside the loop (a full collection of this process's heap takes
    # longer than a sample); what it allocates per sample holds no cycles
    gc_was_enabled = gc.isenabled()
    gc.collect()
    gc.freeze()
    gc.disable()
    try:
        q0 = hw.start(dry_run=dry_run, period_s=ts)
        ctrl.reset_at(q0)  # the observer where the head is (0 at 0: the thesis's reset state)
        if on_start is not None:
            on_start(q0)
        t0 = time.monotonic()
        for k in range(n):
            deadline = t0 + k * ts
            while (now := time.monotonic()) < deadline:
                if deadline - now > 1e-3:
                    time.sleep(deadline - now - 5e-4)
            if now - deadline > ts:
                overruns += 1  # this sample starts a whole period late
            if interrupted or (stop_event is not None and stop_event.is_set()):
                stop, interrupted = Stop("interrupted", k), True
                break
            c0 = time.monotonic()
            ok, reads, corrupt, raw, errors = hw.sample()
            c1 = time.monotonic()
            q = np.array([_rad(raw[j, 2], bj) for j, bj in enumerate(bus.joints)])
            qd = np.array(
                [
                    bj.direction * raw[j, 1] * RAD_S_PER_VELOCITY_UNIT
                    for j, bj in enumerate(bus.joints)
                ]
            )
            i_meas = np.array(
                [bj.direction * raw[j, 0] * CURRENT_UNIT_MA for j, bj in enumerate(bus.joints)]
            )
            stop = sup.check(
                k, ok=ok, reads=reads, corrupt=corrupt, q=q if ok else None,
                qd=qd if ok else None, current_mA=i_meas if ok else None, errors=errors or None,
            )  # fmt: skip
            if stop is not None:
                stop = dataclasses.replace(stop, detail=stop.detail + _last(hw))
                break
            if not ok:  # a missed sample below the watchdog's limit: hold the last command
                rows.append((k * ts, *([np.nan] * 13), c1 - c0, 0.0, 0.0, reads, corrupt))
                continue
            ref = np.r_[th_des[k], dth_des[k]]
            try:
                tau, f_hat = ctrl.step(np.array([qd[1], q[0], q[1]]), ref)
                # the feed-forward's velocities: the observer's, as the simulated servo chain
                vel = ctrl.x_hat[0:2]
                i_cmd = to_current(tau, vel, q)[0].copy()
            except Exception as exc:  # the controller must never leave the torque on
                stop = Stop("controller-exception", k, detail=f"{type(exc).__name__}: {exc}")
                break
            lim = np.array([j.current_limit_mA for j in bus.joints])
            i_cmd = np.clip(i_cmd, -lim, lim)
            units = np.array(
                [
                    round(bj.direction * i_cmd[j] / CURRENT_UNIT_MA)
                    for j, bj in enumerate(bus.joints)
                ]
            )
            c2 = time.monotonic()
            if not dry_run:
                hw.command(units)
            c3 = time.monotonic()
            t = k * ts
            internals.append((ctrl.h, i_cmd))
            rows.append(
                (t, *q, *qd, ctrl.dtheta1_hat, *th_des[k], *dth_des[k], *tau, *f_hat,
                 c1 - c0, c2 - c1, c3 - c2, reads, corrupt)
            )  # fmt: skip
        if stop is None and interrupted:
            stop = Stop("interrupted", len(rows))
    finally:
        torque_off = hw.torque_off(bus.safety.stop_retries)
        if gc_was_enabled:
            gc.enable()
        gc.unfreeze()
        hw.close()
        if in_main:
            signal.signal(signal.SIGINT, previous)
    return _finish(
        rows,
        internals,
        stop,
        overruns=overruns,
        torque_off=torque_off,
        bus_timing=(hw.round_trip_ms, hw.loop_timeout_ms),
        run_dir=run_dir,
        out=out,
        robot=robot,
        scenario=scenario,
        controller=controller,
        ts=ts,
        synthesis=synthesis,
        designs=designs,
        synthesis_key=stored.key,
    )


def _current_function(identified: ActuatorConfig, gravity, bus: BusConfig):
    """``(tau (2), velocity (2), q (2)) -> Goal Current (2), mA``: the simulated servo chain's
    controller side (:func:`~tiago_ftc.sim.servo.current_command`: the identified inverse torque
    map, with back-EMF and friction feed-forward at the estimated velocities and the tilt's
    gravity load), as one CasADi function."""
    import casadi as ca

    tau, vel, q = ca.SX.sym("tau", 2), ca.SX.sym("vel", 2), ca.SX.sym("q", 2)
    load = ca.fabs(gravity(q))
    i = current_command(
        identified,
        tau,
        vel,
        load,
        compensate=True,
        feedforward=bus.friction_feedforward,
        smoothing_velocity=bus.feedforward_smoothing_velocity,
    )
    return ca.Function("goal_current", [tau, vel, q], [i])


_COLUMNS = [
    "t", "theta1", "theta2", "dtheta1", "dtheta2", "dtheta1_hat", "theta1_des", "theta2_des",
    "dtheta1_des", "dtheta2_des", "tau1", "tau2", "f1_hat", "f2_hat",
    "read_s", "compute_s", "write_s", "reads", "corrupt",
]  # fmt: skip


def _finish(
    rows,
    internals,
    stop,
    *,
    overruns,
    torque_off,
    bus_timing,
    run_dir,
    out,
    robot,
    scenario,
    controller,
    ts,
    synthesis,
    designs,
    synthesis_key,
):
    """The run's files (MCAP, trace, sidecar, summary) and its :class:`HardwareRun`;
    ``torque_off`` is what :meth:`_Bus.torque_off` returned (seconds, confirmed),
    ``bus_timing`` the start-up round trip and the reply timeout of the loop, ms.

    The MCAP is written here, after the loop, whatever stopped the run (serialising its
    messages inside the loop cost a millisecond a sample)."""
    data = pd.DataFrame(rows, columns=_COLUMNS) if rows else pd.DataFrame(columns=_COLUMNS)
    valid = data.theta1.notna().to_numpy()
    if internals:  # memberships and commanded currents of the samples that had a reading
        h = np.array([x[0] for x in internals])
        cur = np.array([x[1] for x in internals])
        for j in range(h.shape[1]):
            data[f"h{j + 1}"] = np.nan
            data.loc[valid, f"h{j + 1}"] = h[:, j]
        for j in range(2):
            data[f"current{j + 1}_mA"] = np.nan
            data.loc[valid, f"current{j + 1}_mA"] = cur[:, j]
    trace_to_mcap(data, run_dir / "run.mcap", [j.name for j in robot.joints])
    cyc = (data["read_s"] + data["compute_s"] + data["write_s"]).to_numpy() * 1e3
    cycle = {
        "p50": float(np.nanpercentile(cyc, 50)) if len(cyc) else None,
        "p99": float(np.nanpercentile(cyc, 99)) if len(cyc) else None,
        "max": float(np.nanmax(cyc)) if len(cyc) else None,
    }
    err = np.rad2deg(
        data[["theta1", "theta2"]].to_numpy() - data[["theta1_des", "theta2_des"]].to_numpy()
    )
    mse = [float(v) for v in np.nanmean(err**2, axis=0)] if len(data) else [float("nan")] * 2
    code = EXIT_DONE
    if stop is not None:
        code = EXIT_INTERRUPTED if stop.rule == "interrupted" else EXIT_SAFETY
    result = RunResult(
        scenario=scenario.name,
        controller=controller.name,
        data=data,
        diverged=False,
        diverged_at=None,
        wall_time_s=float(len(data) * ts),
        build_time_s=0.0,
        steps=len(data),
        seed=0,
        backend="hardware",
        limits=_measured_limits(data, robot, designs),
    )
    resolved = {
        "robot": robot.model_dump(mode="json"),
        "synthesis": synthesis.model_dump(mode="json"),
        "scenario": scenario.model_dump(mode="json"),
        "controller": controller.model_dump(mode="json"),
    }
    rec, trace, side = write_run(Path(out), "hardware", result, resolved)
    _list_run(Path(out), rec, synthesis_key)
    summary = {
        "samples": len(data),
        "exit_code": code,
        "stop": None if stop is None else stop.__dict__ | {"message": stop.message()},
        "cycle_ms": cycle,
        "bus_round_trip_ms": bus_timing[0],  # the median start-up transaction
        "reply_timeout_ms": bus_timing[1],  # what the sample loop waited
        "overruns": overruns,
        "mse_deg2": mse,
        "torque_off_s": torque_off[0],
        "torque_off_confirmed": torque_off[1],
    }
    write_json(run_dir / "summary.json", summary)
    files = {"mcap": str(run_dir / "run.mcap"), "trace": str(trace), "sidecar": str(side)}
    return HardwareRun(len(data), code, stop, cycle, overruns, mse, files, *torque_off)


def _measured_limits(data: pd.DataFrame, robot: RobotConfig, designs):
    """The limit flags of a hardware run on what was measured (the samples with a reading;
    the premises of the measured state, θ̇1 the observer's), or None without a sample."""
    import casadi as ca

    from tiago_ftc.control.factory import scheduler_of
    from tiago_ftc.sim.limits import run_limits

    d = data[data.theta1.notna()].reset_index(drop=True)
    if not len(d):
        return None
    sched = scheduler_of(designs.ts_model)
    x = ca.SX.sym("x", 4)
    fn = ca.Function("z", [x], [sched.premises(x)]).map(len(d))
    z = np.asarray(fn(d[["dtheta1_hat", "dtheta2", "theta1", "theta2"]].to_numpy().T)).T
    return run_limits(
        d,
        robot=robot,
        premise_values=z,
        premise_lower=np.asarray(sched.lower),
        premise_upper=np.asarray(sched.upper),
        premise_names=sched.names,
    )


def _list_run(out: Path, rec, synthesis_key: str) -> None:
    """List the run in experiment ``hardware``'s manifest, so that ``evaluate --experiment
    hardware`` reads it (beside the simulated runs of the same scenario)."""
    from tiago_ftc.pipeline.run_store import read_manifest, write_manifest

    manifest = read_manifest(out, "hardware") or {
        "name": "hardware",
        "title": "tiago-ftc: runs on the servo bus",
        "report": {},
        "runs": [],
    }
    runs = {(r["scenario"], r["controller"]): r for r in manifest["runs"]}
    runs[(rec.scenario, rec.controller)] = {
        "scenario": rec.scenario,
        "controller": rec.controller,
        "key": rec.key,
    }
    manifest["runs"] = list(runs.values())
    manifest["synthesis_hash"] = synthesis_key
    write_manifest(out, "hardware", manifest)


# --- the emulator ------------------------------------------------------------------------


def open_link(link: Path) -> tuple[int, int]:
    """A pseudo-terminal in raw mode with a symlink at ``link`` to its device.

    Returns ``(master_fd, slave_fd)``; the slave stays open so that the master never reads
    EOF between a client's opening and closing of the port.
    """
    master, slave = os.openpty()
    tty.setraw(slave)
    tty.setraw(master)
    link = Path(link)
    if link.is_symlink() or link.exists():
        link.unlink()
    link.symlink_to(os.ttyname(slave))
    return master, slave


def serve(
    emulator: BusEmulator,
    master: int,
    *,
    stop: threading.Event,
    clock=time.monotonic,
    start: float | None = None,
) -> None:
    """Answer packets on ``master`` until ``stop`` is set (the emulator's clock starts at
    ``start``, default now)."""
    reader = p2.PacketReader()
    t0 = clock() if start is None else start
    latency = emulator.faults.latency_ms * 1e-3
    counts = emulator.counts
    counts |= {"max_gap_ms": 0.0, "max_answer_ms": 0.0}
    last = clock()
    while not stop.is_set():
        ready, _, _ = select.select([master], [], [], 0.001)
        now = clock()
        # the longest the emulator was away from the bus (a stall the host sees as silence)
        counts["max_gap_ms"] = max(counts["max_gap_ms"], 1e3 * (now - last))
        last = now
        if not ready:
            emulator.tick(now - t0)
            continue
        try:
            data = os.read(master, 4096)
        except OSError:
            continue
        for pk in reader.feed(data):
            a = clock()
            replies = emulator.handle(pk, a - t0)
            if replies and latency:
                time.sleep(latency)
            for r in replies:
                os.write(master, r)
            counts["max_answer_ms"] = max(counts["max_answer_ms"], 1e3 * (clock() - a))


def check_emulated(scenario: ScenarioConfig) -> None:
    """Refuse a scenario the emulator cannot put behind the bus: one on the MuJoCo plant (its
    loads are bodies, a hand); the emulator's physics is the compiled plant with a point
    force."""
    if scenario.plant.engine == "mujoco":
        raise ConfigError(
            f"scenario {scenario.name!r} runs on the MuJoCo plant (its loads are bodies); the "
            "emulator's physics is the compiled plant with a point-force fault: use a scenario "
            "without plant.engine mujoco (mass-on-top for mass-on-top-body)",
            key_path="plant.engine",
        )


def emulate(
    *,
    link: Path,
    bus_path: Path,
    robot: RobotConfig,
    scenario: ScenarioConfig,
    faults: FaultInjection,
    out: Path | None = None,
    duration: float | None = None,
    stop: threading.Event | None = None,
    ready: threading.Event | None = None,
) -> dict:
    """Serve the emulated bus at ``link`` until ``stop`` (or ``duration`` s, or a Ctrl-C).

    Writes the emulator's own truth (``truth.csv``: t, q, q̇, joint currents, true fault
    torques per physics step) to ``out`` when given. Returns the packet counts.
    """
    check_emulated(scenario)
    bus, _ = load_bus(bus_path)
    from tiago_ftc.pipeline.compile_cache import native

    physics = HeadPhysics(robot, scenario, compile=native)
    em = BusEmulator(bus, physics, faults)
    master, slave = open_link(link)
    stop = stop or threading.Event()
    timer = None
    if duration is not None:
        timer = threading.Timer(duration, stop.set)
        timer.daemon = True  # a Ctrl-C before the end does not wait for it
        timer.start()
    if ready is not None:
        ready.set()
    gc.collect()
    gc.freeze()  # what is loaded now is never collected: short collections while serving
    # Ctrl-C sets the stop event rather than raising wherever the interpreter happens to be (a
    # physics chunk, a write): the loop ends at its next turn and the truth is written whole
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGINT, lambda signum, frame: stop.set())
    try:
        serve(em, master, stop=stop)
    except KeyboardInterrupt:
        pass
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
        if timer is not None:
            timer.cancel()
        os.close(master)
        os.close(slave)
        Path(link).unlink(missing_ok=True)
        if out is not None:
            cols = ["t", "q1", "q2", "qd1", "qd2", "i1_mA", "i2_mA", "f1", "f2"]
            Path(out).mkdir(parents=True, exist_ok=True)
            frame = pd.DataFrame(physics.truth_table(), columns=cols)
            atomic_write_text(Path(out) / "truth.csv", frame.to_csv(index=False))
            write_json(Path(out) / "registers.json", em.registers())
    return dict(em.counts)
