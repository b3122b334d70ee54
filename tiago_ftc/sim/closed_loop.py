"""The closed loop: plant RK4 + observer + estimator + law + compensation (SPEC §13).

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
from tiago_ftc.control.blocks import Signals
from tiago_ftc.control.controller import compose_controller
from tiago_ftc.control.factory import ControllerBlocks, controller_blocks
from tiago_ftc.errors import ConfigError
from tiago_ftc.io import canonical_json
from tiago_ftc.model.dynamics import HeadDynamics, force_from_components
from tiago_ftc.sim import servo
from tiago_ftc.sim.codegen import PREMISES_NAME
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.recipe import BatchInputs
from tiago_ftc.sim.reductions import DivergenceRule, Reduction, encode, reduce_samples
from tiago_ftc.synthesis.observers import PIODesign, RUIODesign
from tiago_ftc.synthesis.pdc import PDCDesign
from tiago_ftc.takagi_sugeno.model import TSModel

__all__ = [
    "LoopSpec",
    "ClosedLoop",
    "HorizonRunner",
    "build_closed_loop",
    "plant_step_function",
    "check_servo_stiffness",
]


class HorizonRunner(Protocol):
    """A compiled horizon: ``run(x0, U) -> (S, Y)`` on NumPy arrays.

    A runner with ``batched`` true also has ``run_batch(X0, inputs, columns) -> (Y, first_bad)``
    (many runs in one call, see :meth:`ClosedLoop.run_batch`).
    """

    def run(self, x0: np.ndarray, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...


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
    blocks : ControllerBlocks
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
    blocks: ControllerBlocks
    ts: float
    compiled: HorizonRunner | None
    observer_init: str
    hardware: HardwareConfig | None = None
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

    def x0(self, q0, qd0) -> np.ndarray:
        """Initial state: plant at (q0, qd0), controller states zero, observer per ``observer_init``."""
        q0, qd0 = np.asarray(q0, float), np.asarray(qd0, float)
        x_meas = np.array([0.0, qd0[1], q0[0], q0[1]]) if self.observer_init == "measured" else None
        hw0 = None
        hw = self.hardware
        if hw is not None and hw.n_state:
            # The encoder starts at the start pose; the delay line holds no torque yet.
            dq = hw.position_quantum
            prev = q0 if dq is None else np.floor(q0 / dq + 0.5) * dq
            hw0 = np.concatenate(
                [prev if hw.velocity == "difference" else [], np.zeros(2 * hw.latency_samples)]
            )
        return self.layout.initial_state(
            q0, qd0, self.blocks.observer.initial(x_meas), self.blocks.estimator.initial(), hw0
        )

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

    def run_batch(
        self,
        x0: np.ndarray,
        inputs: BatchInputs | np.ndarray,
        columns: list[str],
        reductions: tuple[Reduction, ...] = (),
        divergence: tuple[DivergenceRule, ...] = (),
        out: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Simulate R runs of N samples, folding each run's samples into a few numbers.

        Generated C runs every run in one call, assembling each sample's inputs from their
        parts and folding the reductions as it goes (a diverged run stops at its divergence);
        CasADi's VM runs them one after another on the expanded inputs and folds them in
        NumPy (:func:`~tiago_ftc.sim.reductions.reduce_samples`). The samples are those of
        :meth:`run`, bit for bit; the sums differ from NumPy's by rounding only.

        Parameters
        ----------
        x0 : (R, n_state) ndarray
        inputs : BatchInputs or (R, N, n_input) ndarray
            The runs' inputs, by parts (:func:`~tiago_ftc.sim.batch.batch_inputs`) or whole.
        columns : list of str
            Log columns kept as signals (:attr:`LoopLayout.log_columns`).
        reductions : tuple of Reduction
            Folded over each run's valid samples.
        divergence : tuple of DivergenceRule
            When a run diverges (besides a non-finite log).
        out : (R, len(columns), N) ndarray, optional
            Filled instead of a new array (compiled loops).

        Returns
        -------
        signals : (R, len(columns), N) ndarray
            The kept signals (contiguous per run and signal), NaN after each run's last valid
            sample.
        values : (R, len(reductions)) ndarray
        n_valid : (R,) int64 ndarray
            Samples up to and including each run's divergence, N without one.
        """
        if not isinstance(inputs, BatchInputs):
            U = np.asarray(inputs, dtype=np.float64)
            inputs = BatchInputs.from_array(np.arange(U.shape[1]) * self.ts, U)
        names = self.layout.log_columns
        idx = np.array([names.index(c) for c in columns], dtype=np.int64)
        n_prem = self.layout.n_premises
        if self.compiled is not None and getattr(self.compiled, "batched", False):
            ri, rf, di, df = encode(reductions, divergence, names, n_prem)
            return self.compiled.run_batch(x0, inputs, idx, (ri, rf), (di, df), out=out)
        R, N = inputs.runs, inputs.t.size
        signals = np.full((R, idx.size, N), np.nan)
        values = np.empty((R, len(reductions)))
        n_valid = np.empty(R, dtype=np.int64)
        q, qd = self.layout.log["q"], self.layout.log["qd"]
        for r in range(R):
            _, log = self.run(x0[r], inputs.expand_run(r))
            nonfinite = np.flatnonzero(~np.all(np.isfinite(log), axis=1))
            prem = self.premise_values(np.hstack([log[:, qd], log[:, q]]))
            values[r], n = reduce_samples(
                np.hstack([log, prem]),
                reductions,
                divergence,
                names,
                n_prem,
                int(nonfinite[0]) if nonfinite.size else N,
            )
            n_valid[r] = n
            signals[r, :, :n] = log[:n, idx].T
        return signals, values, n_valid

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
        # proportion to its length, and a short one's work vectors stay in cache. CasADi's buffer evaluation
        # reads and writes NumPy memory directly: converting to and from DM would cost as much
        # as the simulation. A horizon's (n_input, c) input and (n_state, c) outputs are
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


def _plant_rk4(
    forward: ca.Function,
    fault: ca.Function,
    axis: str,
    q,
    qd,
    tau,
    lateral,
    vertical,
    p,
    ts: float,
    n_sub: int,
):
    """Fixed-step RK4 of the continuous plant with the torque held and the force at stage times.

    ``forward(q, qd, tau, f, p)`` and ``fault(q, F, p)`` come from
    :func:`~tiago_ftc.model.dynamics.derive_plant`; ``p`` holds the plant/model mismatch;
    ``lateral``, ``vertical`` (2·n_sub + 1) are the force's base-frame components at the stage
    times (:func:`~tiago_ftc.model.dynamics.force_components`).
    """
    h = ts / n_sub

    def f(qq, vv, k):
        F = ca.vertcat(*force_from_components(lateral[k], vertical[k], axis))
        tq = tau(qq, vv) if callable(tau) else tau  # a servo: torque depends on the state
        return vv, forward(qq, vv, tq, fault(qq, F, p), p)

    for j in range(n_sub):
        a = 2 * j
        k1q, k1v = f(q, qd, a)
        k2q, k2v = f(q + h / 2 * k1q, qd + h / 2 * k1v, a + 1)
        k3q, k3v = f(q + h / 2 * k2q, qd + h / 2 * k2v, a + 1)
        k4q, k4v = f(q + h * k3q, qd + h * k3v, a + 2)
        q = q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        qd = qd + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return q, qd


def _sensors(hw: HardwareConfig, q, qd, state, ts: float):
    """Measured ``[θ̇2, θ1, θ2]`` through the encoder and the velocity measurement (SPEC §17).

    Returns the measurement and the next "previous quantised positions" state (empty unless
    the velocity is a difference of positions).
    """
    dq = hw.position_quantum
    qm = q if dq is None else ca.floor(q / dq + 0.5) * dq
    if hw.velocity == "register":
        u = hw.velocity_quantum
        v2 = ca.floor(qd[1] / u + 0.5) * u
        prev_next = ca.SX.zeros(0)
    elif hw.velocity == "difference":
        prev = state[0:2]
        v2 = (qm[1] - prev[1]) / ts
        prev_next = qm
    else:
        v2 = qd[1]
        prev_next = ca.SX.zeros(0)
    return ca.vertcat(v2, qm[0], qm[1]), prev_next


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


def _hybrid_step(s, u_in, s_next, log, plant_args, plant: ca.Function) -> ca.Function:
    """The step as an MX graph: the controller's SX part on the VM, the plant ``plant``
    (compiled) called once per sample. ``s_next``'s first four entries are the placeholders
    of the plant's output (the layout puts q, q̇ first)."""
    rest = s_next[4:]
    ctrl = ca.Function("closed_loop_controller", [s, u_in], [*plant_args, rest, log], {"cse": True})
    S, U = ca.MX.sym("s", s.shape[0]), ca.MX.sym("u", u_in.shape[0])
    out = ctrl(S, U)
    qn, qdn = plant(*out[: len(plant_args)])
    return ca.Function(
        "closed_loop_step",
        [S, U],
        [ca.vertcat(qn, qdn, out[-2]), out[-1]],
        ["s", "u"],
        ["s_next", "log"],
    )


def _servo_torque_function(hw: HardwareConfig) -> ca.Function:
    """The plant-side servo torque ``(i, v, load, k) -> τ`` (SPEC §17), one function called at
    every RK4 stage: building the servo's expression once and calling it is the same graph
    (same operations, same bits) at a tenth of the construction time of 4 × sub-steps
    Python-built copies."""
    i_s, v_s, l_s, k_s = (ca.SX.sym(n, d) for n, d in (("i", 2), ("v", 2), ("load", 2), ("k", 1)))
    return ca.Function(
        "servo_torque",
        [i_s, v_s, l_s, k_s],
        [servo.net_torque(hw.actuator, i_s, v_s, l_s, k_s, hw.friction_smoothing_velocity)],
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
    same plant (SPEC §16), and as the compiled plant of the ``hybrid`` backend: the same graph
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
        servo_torque = _servo_torque_function(hardware)

        def tau(qq, vv):
            return servo_torque(drive[0:2], vv, ca.fabs(model.fn.gravity(qq)), drive[2])

    # One sub-step as its own function, called ``substeps`` times: the same operations as the
    # unrolled RK4 (h = (ts/substeps)/1 is the same double as ts/substeps), so the same bits,
    # but its C is one sub-step long. Unrolled, gcc spent 0.9–3.5 s of a cold run on each
    # plant library (the servo plant's 14 sub-steps were 21,000 lines of straight code).
    lat3, vert3 = ca.SX.sym("force_lateral", 3), ca.SX.sym("force_vertical", 3)
    p = ca.SX.sym("mismatch", 3)
    qn, qdn = _plant_rk4(
        forward, fault, model.chain.fault_axis, q, qd, tau, lat3, vert3, p, ts / substeps, 1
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


def build_closed_loop(
    spec: LoopSpec,
    *,
    compiler: Callable[[ca.Function], HorizonRunner] | None = None,
    plant_compiler: Callable[[LoopSpec], ca.Function] | None = None,
) -> ClosedLoop:
    """Compose plant, observer, estimator, law and compensation into one CasADi step.

    Parameters
    ----------
    spec : LoopSpec
    compiler : callable, optional
        ``step -> HorizonRunner`` (the pipeline's compile cache); None runs CasADi's VM.
    plant_compiler : callable, optional
        ``spec -> Function``: :func:`plant_step_function` of the spec's plant (its
        ``plant_robot``, sample time, sub-steps and hardware), compiled; with no ``compiler``,
        the VM's step calls the plant through it.

    Returns
    -------
    ClosedLoop
    """
    ctrl = spec.controller
    model = HeadDynamics.from_config(spec.robot)  # what the controller knows
    plant = model if spec.plant is None else HeadDynamics.from_config(spec.plant)
    plant_forward, plant_fault = plant.plant
    axis = plant.chain.fault_axis
    blocks = controller_blocks(
        ctrl, ts_model=spec.ts_model, pdc=spec.pdc, observer=spec.observer, psi=spec.psi
    )
    obs, est = blocks.observer, blocks.estimator
    hw = spec.hardware
    lay = LoopLayout(
        n_observer=obs.n_state,
        n_estimator=est.n_state,
        n_premises=len(spec.ts_model.premises),
        n_rules=spec.ts_model.n_rules,
        substeps=spec.substeps,
        n_hardware=0 if hw is None else hw.n_state,
        with_hardware=hw is not None,
        with_actuator=hw is not None and hw.actuator is not None,
        fault_axis=axis,
    )
    s = ca.SX.sym("s", lay.n_state)
    u_in = ca.SX.sym("u", lay.n_input)
    x, w = lay.split_state(s), lay.split_input(u_in)
    q, qd, th_des, dth_des = x["q"], x["qd"], w["theta_des"], w["dtheta_des"]

    # Measurements, the true fault (for the log and the oracle) and the state estimate.
    if hw is None:
        y = ca.vertcat(qd[1], q[0], q[1]) + w["noise"]
    else:
        y, hw_meas_next = _sensors(hw, q, qd, x.get("hardware"), spec.ts)
        y = y + w["noise"]
    F0 = ca.vertcat(*force_from_components(w["force_lateral"][0], w["force_vertical"][0], axis))
    sig = Signals(y=y, qd=qd, f_true=plant_fault(q, F0, w["mismatch"]))
    line, applied = None, None
    if hw is not None and hw.latency_samples:
        # The torque reaching the joints is the one commanded latency_samples ago; the
        # controller knows it (its own earlier command) and gives it to the observer.
        line = x["hardware"][(2 if hw.velocity == "difference" else 0) :]
        applied = line[0:2]
    c = compose_controller(
        ctrl,
        blocks,
        model.fn.gravity,
        plant.chain.torque_limits,  # the plant's actuators saturate
        x["observer"],
        x["estimator"],
        x["xI"],
        x["tauf"],
        sig,
        th_des,
        dth_des,
        applied,
    )
    tau_app, f_hat = c["tau"], c["f_hat"]
    tau_cmd = tau_app
    if line is not None:
        tau_app = applied
        hw_line_next = ca.vertcat(line[2:], tau_cmd)
    else:
        hw_line_next = ca.SX.zeros(0)

    servo_log = {}
    tau_plant = tau_app
    max_scale = None
    if lay.with_actuator:
        max_scale = check_servo_stiffness(hw, plant, spec.ts, spec.substeps)
        # Controller side: joint torque → quantised Goal Current through the believed servo,
        # at the controller's velocity estimates and its own gravity model's load.
        v_hat = ca.vertcat(sig.x_hat[0], sig.x_hat[1])
        load_hat = ca.fabs(model.fn.gravity(ca.vertcat(sig.y[1], sig.y[2])))
        i_cmd = servo.current_command(
            hw.believed_actuator,
            tau_app,
            v_hat,
            load_hat,
            compensate=hw.compensate_actuator,
            feedforward=hw.friction_feedforward,
            smoothing_velocity=hw.feedforward_smoothing_velocity,
        )
        scale = w["friction_scale"][0]
        servo_torque = _servo_torque_function(hw)
        drive = ca.vertcat(i_cmd, scale)

        def tau_plant(qq, vv):  # plant side, at every RK4 stage
            load = ca.fabs(plant.fn.gravity(qq))
            return servo_torque(i_cmd, vv, load, scale)

        servo_log = {"current": i_cmd, "tau_servo": tau_plant(q, qd)}

    hybrid = compiler is None and plant_compiler is not None
    if hybrid:
        # the hybrid step puts the plant's output first in the next state (_hybrid_step)
        if (lay.state["q"], lay.state["qd"]) != (slice(0, 2), slice(2, 4)):
            raise ValueError("the loop layout must start its state with q, q̇")
        # the plant's step as its own function, run as generated C shared by every loop of
        # this plant; the rest of the step stays on the VM
        q_next, qd_next = ca.SX.sym("q_next", 2), ca.SX.sym("qd_next", 2)
        plant_args = [
            q,
            qd,
            drive if lay.with_actuator else tau_plant,
            w["force_lateral"],
            w["force_vertical"],
            w["mismatch"],
        ]
    else:
        q_next, qd_next = _plant_rk4(
            plant_forward,
            plant_fault,
            axis,
            q,
            qd,
            tau_plant,
            w["force_lateral"],
            w["force_vertical"],
            w["mismatch"],
            spec.ts,
            spec.substeps,
        )
    s_next = lay.join_state(
        {
            "q": q_next,
            "qd": qd_next,
            "xI": c["xI_next"],
            "tauf": c["tauf_next"],
            "observer": c["obs_next"],
            "estimator": c["est_next"],
        }
        | (
            {"hardware": ca.vertcat(hw_meas_next, hw_line_next)}
            if hw is not None and hw.n_state
            else {}
        )
    )
    log = lay.join_log(
        {
            "q": q,
            "qd": qd,
            "theta_des": th_des,
            "dtheta_des": dth_des,
            "dtheta1_hat": sig.x_hat[0],
            "tau": tau_app,
            "f": sig.f_true,
            "f_hat": f_hat,
            "xI": x["xI"],
            "tauf": x["tauf"],
            "u_f": c["u_f"],
            "z": c["z"],
            "h": sig.h,
            "x_hat": sig.x_hat,
            "force": w["force"][0],
            "phi": w["phi"][0],
        }
        | ({} if hw is None else {"y_meas": y, "tau_cmd": tau_cmd})
        | servo_log
    )
    # cse: the RK4 stages and the rules repeat subexpressions; merging them takes 20–27 % of
    # the VM's instructions (and time) off the hardware loops. Equal expressions evaluate to
    # equal bits, so no result changes (gcc -O2 did this already for the compiled loops).
    if hybrid:
        step = _hybrid_step(s, u_in, s_next, log, plant_args, plant_compiler(spec))
    else:
        step = ca.Function(
            "closed_loop_step",
            [s, u_in],
            [s_next, log],
            ["s", "u"],
            ["s_next", "log"],
            {"cse": True},
        )
    # The premises of the plant's *true* state, for the TS-box flag of batched sweeps (the
    # logged z are the controller's, from its estimates).
    premises = ca.Function(
        PREMISES_NAME, [s], [blocks.scheduler.premises(ca.vertcat(qd, q))], ["s"], ["z"]
    )
    return ClosedLoop(
        step=step,
        layout=lay,
        blocks=blocks,
        ts=spec.ts,
        compiled=None if compiler is None else compiler(step, premises),
        observer_init=ctrl.observer_init,
        hardware=hw,
        max_friction_scale=max_scale,
        native_plant=hybrid,
    )
