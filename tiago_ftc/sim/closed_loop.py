"""The closed loop: plant RK4 + observer + estimator + law + compensation (docs/performance.md).

One sample is one symbolic CasADi function ``step(state, input) -> (state⁺, log)`` whose
vectors follow a :class:`~tiago_ftc.sim.layout.LoopLayout`; the horizon is
``step.mapaccum(N)`` (CasADi's VM) or a compiled C driver supplied by the caller. Everything the
loop needs arrives in a :class:`LoopSpec` of typed designs.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import casadi as ca
import numpy as np

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.scenario import HardwareConfig
from tiago_ftc.control.controller import ControllerBlock, controller_block, measured_state
from tiago_ftc.control.factory import ControllerBlocks
from tiago_ftc.errors import ConfigError
from tiago_ftc.io import canonical_json
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.sim import servo
from tiago_ftc.sim.blocks import (
    DelayLine,
    PlantBlock,
    SensorBlock,
    ServoBlock,
    plant_rk4,
    servo_torque,
)
from tiago_ftc.sim.codegen import PREMISES_NAME
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.recipe import BatchInputs
from tiago_ftc.sim.scenario import initial_position, starts_at_fit_centre
from tiago_ftc.synthesis.observers import PIODesign, RUIODesign
from tiago_ftc.synthesis.pdc import PDCDesign
from tiago_ftc.takagi_sugeno.model import TSModel

__all__ = [
    "DivergenceRule",
    "LoopSpec",
    "LoopBlocks",
    "loop_blocks",
    "ClosedLoop",
    "HorizonRunner",
    "build_closed_loop",
    "plant_step_function",
    "check_servo_stiffness",
]


@dataclass(frozen=True)
class DivergenceRule:
    """A run diverges at the first sample where ``|x·scale| > threshold`` (or its log is not
    finite); that sample is its last valid one. ``signal``: one of
    :meth:`ClosedLoop.signal_names`."""

    signal: str
    scale: float
    threshold: float


class HorizonRunner(Protocol):
    """A compiled horizon: ``run(x0, U) -> (S, Y)`` on NumPy arrays.

    A runner with ``batched`` true also has
    ``run_batch(X0, inputs, columns, divergence) -> (signals, n_valid)``
    (many runs in one call, see :meth:`ClosedLoop.run_batch`).
    """

    batched: bool

    def run(self, x0: np.ndarray, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...

    def run_batch(
        self,
        x0: np.ndarray,
        inputs: BatchInputs,
        columns: np.ndarray,
        divergence: tuple[np.ndarray, np.ndarray],
        out: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]: ...


@dataclass(frozen=True)
class LoopSpec:
    """Everything one closed loop is built from (picklable: designs travel as payloads).

    Attributes
    ----------
    robot : RobotConfig
        The plant is this robot with the scenario's relative parameter errors, which enter the
        loop as inputs (so one compiled loop serves every mismatch).
    controller : ControllerConfig
    ts_model : TSModel
        Scheduling and vertices; its ``ts`` is the sample time, s.
    pdc : PDCDesign or None
        The controller's PDC variant (None for the PD law).
    observer : RUIODesign, PIODesign or None
        The controller's observer (None for ``observer: none``).
    psi : float
        Apkarian filter gain, 1/s.
    substeps : int
        RK4 sub-steps per sample.
    plant : RobotConfig or None
        A structural mismatch: the plant is this robot while the controller (its designs and
        its gravity compensation) is the one of ``robot``; None runs on ``robot``.
    """

    robot: RobotConfig
    controller: ControllerConfig
    ts_model: TSModel = field(repr=False)
    pdc: PDCDesign | None = field(repr=False)
    observer: RUIODesign | PIODesign | None = field(repr=False)
    psi: float
    substeps: int
    plant: RobotConfig | None = None
    hardware: HardwareConfig | None = None

    @property
    def plant_robot(self) -> RobotConfig:
        """The robot that is simulated."""
        return self.plant if self.plant is not None else self.robot

    @property
    def ts(self) -> float:
        """Sample time, s."""
        return self.ts_model.ts

    def key(self) -> str:
        """Hash of the spec: configs, scalars and every design array (dtype, shape, bytes).

        Computed once per object (it costs about a millisecond; a sweep asks for it per chunk).
        """
        memo = self.__dict__.get("_key")
        if memo is None:
            memo = self._compute_key()
            object.__setattr__(self, "_key", memo)  # frozen: a memo, not a field
        return memo

    def _compute_key(self) -> str:
        hsh = hashlib.sha256(
            canonical_json(
                {
                    "robot": self.robot.model_dump(mode="json"),
                    "controller": self.controller.model_dump(mode="json"),
                    "psi": self.psi,
                    "substeps": self.substeps,
                }
                | ({} if self.plant is None else {"plant": self.plant.model_dump(mode="json")})
                | (
                    {}
                    if self.hardware is None
                    # the friction scale is a loop input: one loop serves every value
                    else {
                        "hardware": self.hardware.model_dump(
                            mode="json", exclude={"friction_scale"}
                        )
                    }
                )
            ).encode()
        )
        for label, d in (("ts", self.ts_model), ("pdc", self.pdc), ("obs", self.observer)):
            if d is None:
                continue
            arrays, meta = d.to_payload()
            hsh.update(f"{label}:{canonical_json(meta)}".encode())
            for name in sorted(arrays):
                a = np.ascontiguousarray(arrays[name])
                hsh.update(f"{label}/{name}:{a.dtype.str}:{a.shape}".encode())
                hsh.update(a.tobytes())
        return hsh.hexdigest()[:16]


@dataclass
class ClosedLoop:
    """A built loop.

    Attributes
    ----------
    step : casadi.Function
        ``(state, input) -> (state⁺, log)``.
    layout : LoopLayout
    parts : LoopBlocks
        The blocks the step is composed of (their initial states make :meth:`x0`).
    ts : float
        Sample time, s.
    compiled : HorizonRunner or None
        Generated-C horizon; None runs CasADi's VM.
    observer_init : {"zero", "measured"}
    native_plant : bool
        On the VM, the step calls the plant as generated C (the ``hybrid`` backend).
    """

    step: ca.Function
    layout: LoopLayout
    parts: LoopBlocks
    ts: float
    compiled: HorizonRunner | None
    observer_init: str
    max_friction_scale: float | None = None  # servo in the loop: stable up to this scale
    native_plant: bool = False
    _horizons: dict = field(default_factory=dict, repr=False)

    @property
    def n_state(self) -> int:
        return self.layout.n_state

    @property
    def n_input(self) -> int:
        return self.layout.n_input

    @property
    def substeps(self) -> int:
        return self.layout.substeps

    @property
    def blocks(self) -> ControllerBlocks:
        """The controller's runtime blocks (scheduler, observer, estimator, law)."""
        return self.parts.controller.blocks

    def x0(self, q0, qd0, *, measured: bool = False) -> np.ndarray:
        """Initial state: plant at (q0, qd0), controller states zero, observer per
        ``observer_init`` (or consistent with the measured start when ``measured``), the
        encoder at the start pose and no torque in the delay line."""
        q0, qd0 = np.asarray(q0, float), np.asarray(qd0, float)
        measured = measured or self.observer_init == "measured"
        x_meas = measured_state(q0, qd0) if measured else None
        p = self.parts
        return np.concatenate(
            [
                p.plant.initial(q0, qd0),
                p.controller.initial(x_meas),
                p.sensor.initial(q0),
                p.delay.initial(),
            ]
        )

    def start(self, scenario, robot) -> np.ndarray:
        """The initial state of ``scenario`` on ``robot``: :meth:`x0` at the scenario's start.

        A reference fitted about the middle of a range that does not contain 0
        (:func:`~tiago_ftc.sim.scenario.fit_centre`) starts the plant there, and the observer
        with it: the thesis's ν = 0 is the head at rest at 0, and an observer that far from the
        head kicks it with its first estimates."""
        q0 = initial_position(scenario, robot)
        centred = starts_at_fit_centre(scenario, robot)
        return self.x0(q0, scenario.initial_velocity, measured=centred)

    @property
    def backend(self) -> str:
        """``compiled`` (generated C), ``hybrid`` (the VM calling the plant as generated C) or
        ``vm`` (CasADi's virtual machine)."""
        if self.compiled is not None:
            return "compiled"
        return "hybrid" if self.native_plant else "vm"

    def horizon(self, n: int) -> ca.Function | None:
        """``mapaccum`` of the step over ``n`` samples for the VM (None when compiled)."""
        if self.compiled is not None:
            return None
        if n not in self._horizons:
            self._horizons[n] = self.step.mapaccum("loop", n)
        return self._horizons[n]

    def prepare(self, n: int) -> None:
        """Build what :meth:`run` needs for an ``n``-sample horizon now (the VM's chunk
        functions), so that timing ``run`` measures the simulation alone."""
        if self.compiled is None:
            for c in {min(VM_CHUNK, n), n % VM_CHUNK} - {0}:
                self._buffer(c)

    def _buffer(self, n: int):
        """CasADi buffer of the ``n``-sample horizon, built once."""
        key = ("buffer", n)
        if key not in self._horizons:
            self._horizons[key] = self.horizon(n).buffer()
        return self._horizons[key]

    def premise_values(self, x: np.ndarray) -> np.ndarray:
        """Premise variables of states ``x`` (N, 4) ``[θ̇1, θ̇2, θ1, θ2]``, (N, n_premises).

        The mapped CasADi functions are built once per length (building one costs more than
        evaluating it on a whole run).
        """
        n = x.shape[0]
        key = ("premises", n)
        if key not in self._horizons:
            self._horizons[key] = [fn.map(n) for fn in self.blocks.scheduler.premise_fns]
        return np.column_stack([np.asarray(f(x.T)).reshape(-1) for f in self._horizons[key]])

    def signal_names(self) -> list[str]:
        """What a batch can keep of each sample: the log columns, then ``true_z<i>``, the
        premises of the plant's true state."""
        n = self.layout.n_premises
        return self.layout.log_columns + [f"true_z{i + 1}" for i in range(n)]

    def run_batch(
        self,
        x0: np.ndarray,
        inputs: BatchInputs | np.ndarray,
        columns: list[str],
        divergence: tuple[DivergenceRule, ...] = (),
        out: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Simulate R runs of N samples, keeping the signals ``columns`` of each.

        Generated C runs every run in one call, assembling each sample's inputs from their
        parts; CasADi's VM runs them one after another on the expanded inputs. A run stops at
        its divergence. The samples are those of :meth:`run`, bit for bit.

        Parameters
        ----------
        x0 : (R, n_state) ndarray
        inputs : BatchInputs or (R, N, n_input) ndarray
            The runs' inputs, by parts (:func:`~tiago_ftc.sim.batch.batch_inputs`) or whole.
        columns : list of str
            Signals kept (:meth:`signal_names`).
        divergence : tuple of DivergenceRule
            When a run diverges (besides a non-finite log).
        out : (R, len(columns), N) ndarray, optional
            Filled instead of a new array (compiled loops).

        Returns
        -------
        signals : (R, len(columns), N) ndarray
            The kept signals (contiguous per run and signal), NaN after each run's last valid
            sample.
        n_valid : (R,) int64 ndarray
            Samples up to and including each run's divergence, N without one.
        """
        if not isinstance(inputs, BatchInputs):
            U = np.asarray(inputs, dtype=np.float64)
            inputs = BatchInputs.from_array(np.arange(U.shape[1]) * self.ts, U)
        names = self.signal_names()
        idx = np.array([_signal_index(names, c) for c in columns], dtype=np.int64)
        rules = np.array([_signal_index(names, d.signal) for d in divergence], dtype=np.int64)
        params = np.array([(d.scale, d.threshold) for d in divergence], dtype=float).reshape(-1, 2)
        if self.compiled is not None and self.compiled.batched:
            return self.compiled.run_batch(x0, inputs, idx, (rules, params), out=out)
        R, N = inputs.runs, inputs.t.size
        signals = np.full((R, idx.size, N), np.nan)
        n_valid = np.empty(R, dtype=np.int64)
        q, qd = self.layout.log["q"], self.layout.log["qd"]
        for r in range(R):
            _, log = self.run(x0[r], inputs.expand_run(r))
            x = np.hstack([log, self.premise_values(np.hstack([log[:, qd], log[:, q]]))])
            with np.errstate(all="ignore"):
                stop = ~np.all(np.isfinite(log), axis=1)
                for col, (scale, threshold) in zip(rules, params, strict=True):
                    stop |= np.abs(x[:, col] * scale) > threshold
            n = int(np.argmax(stop)) + 1 if stop.any() else N
            n_valid[r] = n
            signals[r, :, :n] = x[:n, idx].T
        return signals, n_valid

    def run(self, x0: np.ndarray, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Simulate ``inputs.shape[0]`` samples in one call.

        Parameters
        ----------
        x0 : (n_state,) ndarray
        inputs : (N, n_input) ndarray

        Returns
        -------
        states : (N, n_state) ndarray
            State after each sample.
        log : (N, layout.n_log) ndarray
            Signals at each sample time.
        """
        if self.compiled is not None:
            return self.compiled.run(x0, inputs)
        n = inputs.shape[0]
        x = np.ascontiguousarray(x0, dtype=float)
        U = np.ascontiguousarray(inputs, dtype=float)
        n_s, n_in = self.step.nnz_in(0), self.step.size1_in(1)
        if x.size != n_s or U.shape != (n, n_in):  # CasADi's buffers only check "large enough"
            raise ValueError(
                f"x0 has {x.size} entries and inputs shape {U.shape}; the loop needs "
                f"{n_s} and ({n}, {n_in})"
            )
        S = np.empty((n, self.step.size1_out(0)))
        Y = np.empty((n, self.step.size1_out(1)))
        # The VM runs the horizon VM_CHUNK samples per call, the state carried from call to
        # call (the same arithmetic, so the same bits): building a mapaccum costs time in
        # proportion to its length, and a short one's work vectors stay in cache. CasADi's
        # buffer evaluation reads and writes NumPy memory directly: converting to and from DM
        # would cost as much as the simulation. A horizon's (n_input, c) input and (n_state, c) outputs are
        # column-major, i.e. row-major (c, ·) slices of the arrays here.
        for k in range(0, n, VM_CHUNK):
            c = min(VM_CHUNK, n - k)
            buf, evaluate = self._buffer(c)
            u = U[k : k + c]
            buf.set_arg(0, memoryview(x))
            buf.set_arg(1, memoryview(u))
            buf.set_res(0, memoryview(S[k : k + c]))
            buf.set_res(1, memoryview(Y[k : k + c]))
            evaluate()
            if buf.ret() != 0:
                raise RuntimeError(f"CasADi's VM failed on the closed loop (code {buf.ret()})")
            x = S[k + c - 1].copy()
        return S, Y


#: Samples per VM call in :meth:`ClosedLoop.run` (see there).
VM_CHUNK = 250


def check_servo_stiffness(
    hw: HardwareConfig, plant: HeadDynamics, ts: float, substeps: int
) -> float:
    """Refuse a servo friction too steep for the loop's RK4 sub-steps (it would blow up).

    Returns the largest friction scale the loop integrates stably (checked per run).
    """
    m = [np.diag(plant.mass_matrix([0.0, q2])) for q2 in np.linspace(-np.pi / 2, np.pi / 2, 7)]
    j_min = float(np.min(m))
    need = servo.stiffness_substeps(hw.actuator, hw.friction_smoothing_velocity, j_min, ts)
    if substeps < need:
        raise ConfigError(
            f"the servo friction (stiction {hw.actuator.friction.static} N·m smoothed over "
            f"{hw.friction_smoothing_velocity} rad/s) needs at least {need} RK4 sub-steps per "
            f"sample, the scenario has {substeps}: raise 'substeps' or "
            "'hardware.friction_smoothing_velocity'",
            key_path="hardware.friction_smoothing_velocity",
        )
    return servo.max_stable_friction_scale(
        hw.actuator, hw.friction_smoothing_velocity, j_min, ts, substeps
    )


def _signal_index(names: list[str], name: str) -> int:
    try:
        return names.index(name)
    except ValueError:
        raise ValueError(f"no signal {name!r} in this loop") from None


def _hybrid_step(s, u_in, s_next, log, plant_args, plant: ca.Function) -> ca.Function:
    """The step as an MX graph: the controller's SX part on the VM, the plant ``plant``
    (compiled) called once per sample. ``s_next``'s first four entries are the placeholders
    of the plant's output (the plant's state ``[q̇; q]`` comes first in the layout)."""
    rest = s_next[4:]
    ctrl = ca.Function("closed_loop_controller", [s, u_in], [*plant_args, rest, log], {"cse": True})
    S, U = ca.MX.sym("s", s.shape[0]), ca.MX.sym("u", u_in.shape[0])
    out = ctrl(S, U)
    qn, qdn = plant(*out[: len(plant_args)])
    return ca.Function(
        "closed_loop_step",
        [S, U],
        [ca.vertcat(qdn, qn, out[-2]), out[-1]],
        ["s", "u"],
        ["s_next", "log"],
    )


def plant_step_function(
    robot: RobotConfig, ts: float, substeps: int, hardware: HardwareConfig | None = None
) -> ca.Function:
    """The plant of the closed loop alone:
    ``(q, qd, drive, force_lateral, force_vertical, mismatch) -> (q⁺, qd⁺)``.

    ``drive`` is the joint torque held over the sample (2), N·m; with a servo in the loop
    (``hardware.actuator``) it is ``[Goal Current (2), friction scale]`` instead, the torque
    then following the stage states through the servo model.
    ``force_lateral`` and ``force_vertical`` are the force's base-frame components at the
    ``2·substeps + 1`` RK4 stage times of the sample (as the loop's inputs carry them),
    ``mismatch`` the relative parameter errors. For running an exported controller against the
    same plant (docs/deploy.md), and as the compiled plant of the ``hybrid`` backend: the same graph
    as inside :func:`build_closed_loop`'s step.
    """
    model = HeadDynamics.from_config(robot)
    forward, fault = model.plant
    n_st = 2 * substeps + 1
    q, qd = ca.SX.sym("q", 2), ca.SX.sym("qd", 2)
    if hardware is None or hardware.actuator is None:
        drive = ca.SX.sym("tau", 2)
        tau = drive
    else:
        drive = ca.SX.sym("drive", 3)
        torque_fn = servo_torque(hardware)

        def tau(qq, vv):
            return torque_fn(drive[0:2], vv, ca.fabs(model.fn.gravity(qq)), drive[2])

    # One sub-step as its own function, called ``substeps`` times: the same operations as the
    # unrolled RK4 (h = (ts/substeps)/1 is the same double as ts/substeps), so the same bits,
    # but its C is one sub-step long. Unrolled, gcc spent 0.9–3.5 s of a cold run on each
    # plant library (the servo plant's 14 sub-steps were 21,000 lines of straight code).
    lat3, vert3 = ca.SX.sym("force_lateral", 3), ca.SX.sym("force_vertical", 3)
    p = ca.SX.sym("mismatch", 3)
    qn, qdn = plant_rk4(
        forward,
        fault,
        model.chain.fault_axis,
        q,
        qd,
        tau,
        lat3,
        vert3,
        p,
        ts / substeps,
        1,
        model.stops,
    )
    # cse: common subexpressions computed once (the servo's gravity load repeats the dynamics'
    # kinematics): a quarter fewer operations, 10 % less time with the servo (4 % without),
    # each merged node the very same operation on the same operands, so the same bits.
    substep = ca.Function("plant_substep", [q, qd, drive, lat3, vert3, p], [qn, qdn], {"cse": True})
    Q, QD = ca.MX.sym("q", 2), ca.MX.sym("qd", 2)
    D = ca.MX.sym("drive", drive.numel())
    LAT, VERT = ca.MX.sym("force_lateral", n_st), ca.MX.sym("force_vertical", n_st)
    P = ca.MX.sym("mismatch", 3)
    qn, qdn = Q, QD
    for j in range(substeps):
        qn, qdn = substep(qn, qdn, D, LAT[2 * j : 2 * j + 3], VERT[2 * j : 2 * j + 3], P)
    return ca.Function("plant_step", [Q, QD, D, LAT, VERT, P], [qn, qdn])


@dataclass(frozen=True)
class LoopBlocks:
    """The blocks of one closed loop, in the order of its state vector."""

    plant: PlantBlock
    controller: ControllerBlock
    sensor: SensorBlock
    delay: DelayLine
    servo: ServoBlock | None

    @property
    def state(self) -> tuple[tuple[str, int], ...]:
        """The loop's state parts: the plant's, the controller's, the sensor's, the delay's."""
        return self.plant.state + self.controller.state + self.sensor.state + self.delay.state


def spec_controller_block(spec: LoopSpec) -> ControllerBlock:
    """The controller of ``spec``: it knows ``spec.robot`` (its designs and gravity
    compensation) and saturates at the plant's torque limits (whichever engine simulates it)."""
    plant = HeadDynamics.from_config(spec.plant_robot)
    return controller_block(
        spec.controller,
        robot=spec.robot,
        ts_model=spec.ts_model,
        pdc=spec.pdc,
        observer=spec.observer,
        psi=spec.psi,
        torque_limits=plant.chain.torque_limits,
    )


def loop_blocks(spec: LoopSpec) -> LoopBlocks:
    """The blocks of ``spec``'s loop: the plant is ``spec.plant_robot``; the controller knows
    ``spec.robot`` (its designs and gravity compensation) and saturates at the plant's limits."""
    plant = HeadDynamics.from_config(spec.plant_robot)
    hw = spec.hardware
    controller = spec_controller_block(spec)
    return LoopBlocks(
        plant=PlantBlock(plant, spec.ts, spec.substeps),
        controller=controller,
        sensor=SensorBlock(hw, spec.ts),
        delay=DelayLine(0 if hw is None else hw.latency_samples),
        servo=None
        if hw is None or hw.actuator is None
        else ServoBlock(hw, controller.gravity, plant.fn.gravity),
    )


def build_closed_loop(
    spec: LoopSpec,
    *,
    compiler: Callable[[ca.Function, ca.Function], HorizonRunner] | None = None,
    plant_compiler: Callable[[LoopSpec], ca.Function] | None = None,
) -> ClosedLoop:
    """Compose the loop's blocks (:func:`loop_blocks`) into one CasADi step: sensors →
    controller (given the torque the delay line applies) → delay line → servo → plant.

    ``compiler`` (``(step, true premises) -> HorizonRunner``, the compile cache) runs it as
    generated C, else
    CasADi's VM runs it, calling the plant as ``plant_compiler(spec)`` (``hybrid``) if given.
    """
    b, hw = loop_blocks(spec), spec.hardware
    lay = LoopLayout.of(b.state, spec, n_premises=len(spec.ts_model.premises))
    s, u_in = ca.SX.sym("s", lay.n_state), ca.SX.sym("u", lay.n_input)
    x, w = lay.split_state(s), lay.split_input(u_in)
    q, qd = x["q"], x["qd"]
    sensor_next, meas = b.sensor.step(x, {"q": q, "qd": qd, "noise": w["noise"]})
    y, f_true = meas["y"], b.plant.fault_torque(x, w)
    ctrl_in = {"y": y, "theta_des": w["theta_des"], "dtheta_des": w["dtheta_des"]}
    ctrl_in |= {"applied": b.delay.applied(x), "qd": qd, "f_true": f_true}
    ctrl_next, c = b.controller.step(x, ctrl_in)
    delay_next, d = b.delay.step(x, {"tau_cmd": c["tau"]})
    log = {k: w[k] for k in ("theta_des", "dtheta_des")} | {"q": q, "qd": qd, "f": f_true}
    log |= {k: c[k] for k in ("f_hat", "u_f", "z", "h", "x_hat")} | {"tau": d["applied"]}
    log |= {"dtheta1_hat": c["x_hat"][0], "xI": x["xI"], "tauf": x["tauf"]}
    log |= {"force": w["force"][0], "phi": w["phi"][0]}
    log |= {} if hw is None else {"y_meas": y, "tau_cmd": c["tau"]}
    drive = tau_plant = d["applied"]
    if b.servo is not None:
        servo_in = {"tau": d["applied"], "x_hat": c["x_hat"], "y": y}
        _, sv = b.servo.step({}, servo_in | {"friction_scale": w["friction_scale"][0]})
        drive, tau_plant = sv["drive"], sv["torque"]
        log |= {"current": sv["current"], "tau_servo": tau_plant(q, qd)}
    plant_in = {k: w[k] for k in ("force_lateral", "force_vertical", "mismatch")}
    hybrid = compiler is None and plant_compiler is not None
    # hybrid: the plant's output is the compiled plant's, placed by _hybrid_step
    plant_next = (
        {"qd": ca.SX.sym("qd_next", 2), "q": ca.SX.sym("q_next", 2)}
        if hybrid
        else b.plant.step(x, plant_in | {"tau": tau_plant})[0]
    )
    s_next = lay.join_state(plant_next | ctrl_next | sensor_next | delay_next)
    if hybrid:  # the plant as generated C shared by every loop of that plant; the rest on the VM
        plant_args = [q, qd, drive, *plant_in.values()]
        step = _hybrid_step(s, u_in, s_next, lay.join_log(log), plant_args, plant_compiler(spec))
    else:  # cse: the RK4 stages and the rules repeat subexpressions (equal bits when merged)
        outs = [s_next, lay.join_log(log)]
        step = ca.Function("closed_loop_step", [s, u_in], outs, ["s", "u"], ["s_next", "log"], {"cse": True})  # fmt: skip
    # the premises of the plant's *true* state, for the TS-box flag of batched sweeps
    true_z = b.controller.blocks.scheduler.premises(ca.vertcat(qd, q))
    premises = ca.Function(PREMISES_NAME, [s], [true_z], ["s"], ["z"])
    compiled = None if compiler is None else compiler(step, premises)
    scale = b.servo and check_servo_stiffness(hw, b.plant.model, spec.ts, spec.substeps)
    init = spec.controller.observer_init
    return ClosedLoop(step, lay, b, spec.ts, compiled, init, scale, native_plant=hybrid)
