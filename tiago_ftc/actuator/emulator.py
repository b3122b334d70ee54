"""A Protocol 2.0 bus of MX-64(2.0) servos with the head's physics behind it (docs/hardware.md).

:class:`BusEmulator` answers instruction packets as the servos of a bus file would: PING, READ,
WRITE, SYNC_READ, SYNC_WRITE, BULK_READ (others: instruction error), status packets with the
e-manual's error numbers and the Alert bit. Behind the registers, :class:`HeadPhysics` integrates
the project's plant with the servo model of a scenario's hardware chain (torque map, back-EMF,
Stribeck friction) and the scenario's fault, on the clock it is given (a real-time clock when
served on a pseudo-terminal, :mod:`tiago_ftc.pipeline.hardware`). Fault injection (dropped or
corrupt replies, latency, silence, a hardware error) is seeded, for tests.

Pure logic: bytes in, bytes out; the serving loop lives in the pipeline.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from tiago_ftc.actuator import protocol as p2
from tiago_ftc.actuator.mx64 import (
    COUNTS_PER_REV,
    CURRENT_UNIT_MA,
    VELOCITY_UNIT_RPM,
    ServoMemory,
)
from tiago_ftc.config.bus import BusConfig
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.control.controller import BufferedFunction
from tiago_ftc.model.dynamics import HeadDynamics, force_components
from tiago_ftc.sim.closed_loop import plant_step_function
from tiago_ftc.sim.scenario import fault_angle, fault_magnitude, initial_position

__all__ = ["HeadPhysics", "BusEmulator", "FaultInjection", "RAD_S_PER_VELOCITY_UNIT"]

#: Present Velocity unit in rad/s (0.229 rpm).
RAD_S_PER_VELOCITY_UNIT = VELOCITY_UNIT_RPM * 2 * math.pi / 60.0
#: Physics steps per compiled call.
CHUNK = 10
#: Steps whose forces are computed together (:meth:`HeadPhysics._chunk_forces`).
FORCE_BLOCK = 1000
#: Hardware Error Status bit the emulator raises on request: overload (bit 5).
OVERLOAD = 0x20


class HeadPhysics:
    """The head behind the servos: plant, servo model and fault, stepped at ``dt``.

    Parameters
    ----------
    robot : RobotConfig
    scenario : ScenarioConfig
        Its fault acts on the head; its ``hardware.actuator`` is the servo (required).
    dt : float
        Physics step, s (the goal currents are held over it).
    substeps : int
        RK4 sub-steps per ``dt`` (the servo's friction is stiff).
    compile : callable, optional
        ``SX function -> function`` evaluated natively (the pipeline's compile cache); None:
        CasADi's virtual machine, about ten times slower per call.
    """

    def __init__(
        self,
        robot: RobotConfig,
        scenario: ScenarioConfig,
        dt: float = 1e-3,
        substeps: int = 2,
        compile=None,
    ):
        hw = scenario.hardware
        if hw is None or hw.actuator is None:
            raise ValueError("the emulated head needs a scenario with hardware.actuator (a servo)")
        self.scenario, self.dt, self.substeps = scenario, dt, substeps
        self.model = HeadDynamics.from_config(robot)
        step = plant_step_function(robot, dt, substeps, hw)
        n_st = 2 * substeps + 1
        x, d = ca.MX.sym("x", 4), ca.MX.sym("drive", 3)
        lat, vert = ca.MX.sym("lat", n_st), ca.MX.sym("vert", n_st)
        qn, qdn = step(x[0:2], x[2:4], d, lat, vert, ca.DM.zeros(3))
        # expanded to one SX graph: a tenth of the MX graph's time per call
        one = ca.Function("emulated_step", [x, d, lat, vert], [ca.vertcat(qn, qdn)]).expand()
        fault = self.model.plant[1]
        if compile is not None:
            one, fault = compile(one), compile(fault)
        # up to CHUNK steps per call (the currents are held between packets): one call per
        # advance, whatever its length
        self._acc = {n: one.mapaccum(n) for n in range(1, CHUNK + 1)}
        # called through their buffers (no DM conversions: a reply waits on every call)
        self._calls = {n: BufferedFunction(f) for n, f in self._acc.items()}
        self._blocks: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # forces per block of steps
        self._fault = fault
        self.axis = self.model.chain.fault_axis
        self.q = np.asarray(initial_position(scenario, robot), float).copy()
        self.qd = np.zeros(2)
        self.t = 0.0
        self.current_mA = np.zeros(2)  # joint frame, held
        # (t, q1, q2, qd1, qd2, i1, i2) per step, in a growing array (a list of tuples would
        # give the garbage collector tens of thousands of objects to walk: pauses of tens of ms)
        self._truth = np.zeros((60_000, 7))
        self._n = 0

    def _chunk_forces(self, k0: int, m: int) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`_forces` of a chunk, sliced from blocks of :data:`FORCE_BLOCK` steps computed
        once each (the same elementwise values: a chunk's force costs a slice, not a
        profile evaluation)."""
        out = []
        for b in range(k0 // FORCE_BLOCK, (k0 + m - 1) // FORCE_BLOCK + 1):
            if b not in self._blocks:
                if len(self._blocks) > 2:  # the physics only moves forward
                    del self._blocks[min(self._blocks)]
                self._blocks[b] = self._forces(b * FORCE_BLOCK, FORCE_BLOCK)
            lo = max(k0 - b * FORCE_BLOCK, 0)
            hi = min(k0 + m - b * FORCE_BLOCK, FORCE_BLOCK)
            out.append(tuple(f[:, lo:hi] for f in self._blocks[b]))
        if len(out) == 1:
            return out[0]
        return tuple(np.concatenate(parts, axis=1) for parts in zip(*out, strict=True))

    def _forces(self, k0: int, m: int) -> tuple[np.ndarray, np.ndarray]:
        """Base-frame force components at the RK4 stage times of steps k0 … k0+m−1:
        (n_stages, m) each."""
        n_st = 2 * self.substeps + 1
        ts = (k0 + np.arange(m))[None, :] * self.dt + (
            np.arange(n_st)[:, None] * (self.dt / (2 * self.substeps))
        )
        mag = fault_magnitude(self.scenario.fault.magnitude, ts.ravel()).reshape(ts.shape)
        phi = fault_angle(self.scenario.fault, ts.ravel()).reshape(ts.shape)
        return force_components(mag, phi, self.axis)

    def truth_table(self) -> np.ndarray:
        """The logged steps with the true fault torques: (n, 9) columns t, q1, q2, q̇1, q̇2,
        i1, i2 (mA, joint frame), f1, f2 (N·m, at each step's start), computed in one call."""
        rows = self._truth[: self._n]
        if not len(rows):
            return np.zeros((0, 9))
        k = np.round(rows[:, 0] / self.dt).astype(int)
        lat, vert = self._forces(0, int(k.max()) + 1)
        F = self._force_vectors(lat[0][k], vert[0][k])
        f = np.asarray(self._fault.map(len(k))(rows[:, 1:3].T, F, np.zeros((3, len(k)))))
        return np.c_[rows, f.reshape(2, -1).T]

    def _force_vectors(self, lat: np.ndarray, vert: np.ndarray) -> np.ndarray:
        F = np.zeros((3, lat.shape[-1]))
        F[1 if self.axis == "x" else 0], F[2] = lat, vert
        return F

    def advance(self, t: float) -> None:
        """Step to time ``t`` (s) with the held currents, logging the truth per step."""
        k0 = int(round(self.t / self.dt))
        m = int(np.floor(t / self.dt + 1e-9)) - k0
        drive = np.array([self.current_mA[0], self.current_mA[1], 1.0])
        while m > 0:
            n = min(m, CHUNK)
            lat, vert = self._chunk_forces(k0, n)
            x0 = np.concatenate((self.q, self.qd))
            # CasADi's buffers are column-major: a (rows, n) input goes in as its transpose, and
            # the held drive as n copies (a call with arrays would repeat the column itself)
            (out,) = self._calls[n](x0, np.tile(drive, n), lat.T, vert.T)
            X = out.reshape(n, 4).T
            starts = np.concatenate((x0[:, None], X[:, :-1]), axis=1)
            if self._n + n > len(self._truth):
                self._truth = np.concatenate([self._truth, np.zeros_like(self._truth)])
            rows = self._truth[self._n : self._n + n]
            rows[:, 0] = (k0 + np.arange(n)) * self.dt
            rows[:, 1:5] = starts.T
            rows[:, 5:7] = self.current_mA
            self._n += n
            self.q, self.qd = X[0:2, -1].copy(), X[2:4, -1].copy()
            k0 += n
            m -= n
            self.t = k0 * self.dt
            if not np.all(np.isfinite(self.q)):
                raise FloatingPointError(f"the emulated head diverged at t = {self.t:.3f} s")


@dataclass
class FaultInjection:
    """What the emulator does wrong on purpose (tests, docs/hardware.md). Times are on the
    physics clock, which starts at the first Torque Enable."""

    drop: float = 0.0  # probability a reply is not sent
    corrupt: float = 0.0  # probability a reply has one byte flipped (its CRC fails)
    latency_ms: float = 0.0  # added before every reply
    silent_after: float | None = None  # nothing received or answered after this time, s
    hardware_error_at: float | None = None  # overload on the tilt servo from this time, s
    faults_from: float | None = None  # drop/corrupt only from this physics time on, s
    seed: int = 0
    rng: np.random.Generator = field(init=False)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)


class BusEmulator:
    """The servos of a bus file answering Protocol 2.0 packets.

    Parameters
    ----------
    bus : BusConfig
        IDs, directions and zero offsets (how the head is assembled).
    physics : HeadPhysics or None
        The head behind the registers (None: servos that do not move).
    faults : FaultInjection, optional
    """

    def __init__(self, bus: BusConfig, physics: HeadPhysics | None, faults=None):
        self.bus, self.physics = bus, physics
        self.faults = faults or FaultInjection()
        self.servos = {j.id: ServoMemory(j.id) for j in bus.joints}
        self.joint_of = {j.id: k for k, j in enumerate(bus.joints)}
        self.counts = {"packets": 0, "dropped": 0, "corrupted": 0, "crc_errors": 0}
        #: bus time of the first Torque Enable: the physics' (and the fault's) t = 0
        self.t_start: float | None = None
        #: (physics time s, ID, Torque Enable) at every change of a servo's Torque Enable
        self.torque_events: list[tuple[float, int, int]] = []
        self._torque = {i: 0 for i in self.servos}
        self._sync(0.0)

    # --- physics ⇄ registers -----------------------------------------------------------

    def _sync(self, now: float) -> None:
        """Advance the physics to ``now`` and refresh every present value."""
        ph = self.physics
        if self.t_start is None and any(m.get("torque_enable") for m in self.servos.values()):
            self.t_start = now
        if ph is not None and self.t_start is not None:
            ph.advance(now - self.t_start)
        for dxl_id, mem in self.servos.items():
            k = self.joint_of[dxl_id]
            j = self.bus.joints[k]
            q = 0.0 if ph is None else ph.q[k]
            qd = 0.0 if ph is None else ph.qd[k]
            counts = j.zero_offset + j.direction * q * COUNTS_PER_REV / (2 * math.pi)
            mem.set("present_position", round(counts))
            mem.set("present_velocity", round(j.direction * qd / RAD_S_PER_VELOCITY_UNIT))
            on = mem.get("torque_enable") == 1
            mem.set("present_current", mem.get("goal_current") if on else 0)
            mem.set("moving", int(abs(qd) > 0.01))
            mem.set("realtime_tick", int(now * 1000) % 32768)
            at = self.faults.hardware_error_at
            if at is not None and ph is not None and ph.t >= at and k == len(self.servos) - 1:
                mem.set("hardware_error_status", OVERLOAD)
                mem.set("torque_enable", 0)  # the servo's shutdown
        for i, mem in self.servos.items():
            on = mem.get("torque_enable")
            if on != self._torque[i]:
                self._torque[i] = on
                t = 0.0 if self.t_start is None else now - self.t_start
                self.torque_events.append((t, i, on))
        if ph is not None:
            ph.current_mA = np.array([self._joint_current(i) for i in self.servos])

    def _joint_current(self, dxl_id: int) -> float:
        mem = self.servos[dxl_id]
        j = self.bus.joints[self.joint_of[dxl_id]]
        if mem.get("torque_enable") != 1 or mem.get("operating_mode") != 0:
            return 0.0  # torque off (or a mode the emulator does not drive): no current
        limit = mem.get("current_limit")
        units = max(-limit, min(limit, mem.get("goal_current")))
        return j.direction * units * CURRENT_UNIT_MA

    def registers(self) -> dict:
        """Each servo's Torque Enable, Goal Current and Hardware Error Status now, and the
        Torque Enable changes (for judging a run's stop)."""
        return {
            "servos": {
                str(i): {
                    k: m.get(k) for k in ("torque_enable", "goal_current", "hardware_error_status")
                }
                for i, m in self.servos.items()
            },
            "torque_events": [list(e) for e in self.torque_events],
        }

    def tick(self, now: float) -> None:
        """Keep the physics within a step of ``now`` between packets (a reply then has at most
        a step left to integrate before it is sent: one buffered call, about 0.2 ms)."""
        if self.physics is not None and self.t_start is not None:
            self.physics.advance(now - self.t_start)

    # --- packets -----------------------------------------------------------------------

    def handle(self, packet: p2.Packet, now: float) -> list[bytes]:
        """The status packets ``packet`` asks for, at time ``now`` (s), after fault injection."""
        self.counts["packets"] += 1
        f = self.faults
        started = self.t_start is not None
        if f.silent_after is not None and started and now - self.t_start >= f.silent_after:
            return []  # a cut cable: nothing arrives, nothing is answered
        replies = self._answer(packet, now)
        if f.faults_from is not None and (
            self.t_start is None or now - self.t_start < f.faults_from
        ):
            return replies
        out = []
        for r in replies:
            if f.drop and f.rng.random() < f.drop:
                self.counts["dropped"] += 1
                continue
            if f.corrupt and f.rng.random() < f.corrupt:
                self.counts["corrupted"] += 1
                b = bytearray(r)
                b[7 + int(f.rng.integers(len(b) - 9))] ^= 0x5A  # a payload byte: CRC fails
                r = bytes(b)
            out.append(r)
        return out

    def _status(self, dxl_id: int, error: int, params: bytes = b"") -> bytes:
        if self.servos[dxl_id].get("hardware_error_status"):
            error |= p2.ALERT
        return p2.status_packet(dxl_id, error, params)

    def _replies_to(self, dxl_id: int, instruction: int) -> bool:
        level = self.servos[dxl_id].get("status_return_level")
        if instruction == p2.PING:
            return True
        if instruction == p2.READ:
            return level >= 1
        return level >= 2

    def _answer(self, pk: p2.Packet, now: float) -> list[bytes]:
        ours = pk.id in self.servos
        if not pk.crc_ok:
            self.counts["crc_errors"] += 1
            return [self._status(pk.id, 0x03)] if ours else []
        ins, prm = pk.instruction, pk.params
        if ins == p2.PING:
            ids = list(self.servos) if pk.id == p2.BROADCAST_ID else [pk.id] if ours else []
            return [self._status(i, 0, self.servos[i].read(0, 2)[1] + bytes([45])) for i in ids]
        if ins in (p2.SYNC_READ, p2.SYNC_WRITE, p2.BULK_READ):
            if pk.id != p2.BROADCAST_ID:
                return [self._status(pk.id, 0x02)] if ours else []
            return self._group(ins, prm, now)
        if pk.id == p2.BROADCAST_ID and ins == p2.WRITE and len(prm) >= 3:
            self._sync(now)  # every servo acts, none replies
            for mem in self.servos.values():
                mem.write(int.from_bytes(prm[0:2], "little"), prm[2:])
            self._sync(now)
            return []
        if not ours:
            return []
        if ins == p2.READ:
            if len(prm) != 4:
                return [self._status(pk.id, 0x05)]
            self._sync(now)
            addr, n = int.from_bytes(prm[0:2], "little"), int.from_bytes(prm[2:4], "little")
            err, data = self.servos[pk.id].read(addr, n)
            return [self._status(pk.id, err, data)] if self._replies_to(pk.id, ins) else []
        if ins == p2.WRITE:
            if len(prm) < 3:
                return [self._status(pk.id, 0x05)]
            self._sync(now)  # the held currents up to now, then the new value
            err = self.servos[pk.id].write(int.from_bytes(prm[0:2], "little"), prm[2:])
            self._sync(now)
            return [self._status(pk.id, err)] if self._replies_to(pk.id, ins) else []
        return [self._status(pk.id, 0x02)]  # an instruction this emulator does not serve

    def _group(self, ins: int, prm: bytes, now: float) -> list[bytes]:
        self._sync(now)
        out = []
        if ins == p2.BULK_READ:
            for k in range(0, len(prm) - 4, 5):
                i = prm[k]
                addr = int.from_bytes(prm[k + 1 : k + 3], "little")
                n = int.from_bytes(prm[k + 3 : k + 5], "little")
                if i in self.servos:
                    err, data = self.servos[i].read(addr, n)
                    out.append(self._status(i, err, data))
            return out
        if len(prm) < 4:
            return []
        addr, n = int.from_bytes(prm[0:2], "little"), int.from_bytes(prm[2:4], "little")
        if ins == p2.SYNC_READ:
            for i in prm[4:]:
                if i in self.servos:
                    err, data = self.servos[i].read(addr, n)
                    out.append(self._status(i, err, data))
            return out
        for k in range(4, len(prm) - n, n + 1):  # SYNC_WRITE: no status packets
            i = prm[k]
            if i in self.servos:
                self.servos[i].write(addr, prm[k + 1 : k + 1 + n])
        self._sync(now)
        return out
