"""One closed-loop run: a built loop + a scenario → a :class:`RunResult` (docs/architecture.md).

Pure: nothing here reads or writes files. The pipeline builds the loop (with its compile cache),
stores the result as CSV + sidecar (:class:`RunRecord`), and reads it back.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Literal

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict, Field

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import ConfigError, DivergenceError
from tiago_ftc.model.dynamics import HeadDynamics, force_components
from tiago_ftc.sim.closed_loop import ClosedLoop, LoopSpec, check_servo_stiffness
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.limits import RunLimits, run_limits
from tiago_ftc.sim.scenario import (
    constant_fault_angle,
    fault_angle,
    fault_magnitude,
    reference,
    reference_violation,
    stage_times,
)
from tiago_ftc.synthesis.stage import SynthesisResult

__all__ = [
    "RunResult",
    "RunRecord",
    "loop_spec",
    "check_servo_substeps",
    "scenario_inputs",
    "InputParts",
    "input_parts",
    "reference_identity",
    "simulate",
    "divergence_index",
    "divergence_bounds",
    "check_friction_scale",
    "divergence_error",
    "check_reference",
]


@dataclass(frozen=True)
class RunResult:
    """Outcome of one run.

    Attributes
    ----------
    scenario, controller : str
    data : pandas.DataFrame
        ``t`` and the layout's log columns, one row per sample (truncated at divergence).
    diverged : bool
    diverged_at : float or None
        Time of the first sample beyond 10× the operating limits or not finite, s.
    wall_time_s : float
        Simulation wall time (the horizon call only).
    build_time_s : float
        Time to prepare the horizon.
    steps : int
    seed : int
    backend : str
        ``compiled`` or ``vm``.
    limits : RunLimits or None
        Where the run left its operating limits (docs/fidelity.md).
    loads : list of dict or None
        Per payload body (the MuJoCo plant): its attachment, when it was put on and when it
        left the head (``left_at``, s, or None) (:func:`~tiago_ftc.sim.mujoco_plant.load_events`).
    """

    scenario: str
    controller: str
    data: pd.DataFrame
    diverged: bool
    diverged_at: float | None
    wall_time_s: float
    build_time_s: float
    steps: int
    seed: int
    backend: str = "vm"
    limits: RunLimits | None = None
    loads: list[dict] | None = None

    def mse_deg2(self) -> list[float]:
        """MSE of θ1 and θ2 against their references, deg²."""
        d = self.data
        return [
            float(np.mean(np.rad2deg(d[f"theta{j}"] - d[f"theta{j}_des"]) ** 2)) for j in (1, 2)
        ]

    @property
    def name(self) -> str:
        """``scenario/controller``."""
        return f"{self.scenario}/{self.controller}"


class RunRecord(BaseModel):
    """The sidecar of a stored run (``<controller>.json`` beside its CSV).

    ``key`` is the hash of ``resolved_config`` (every input the numbers depend on); a run is
    identified by experiment, scenario, controller *and* key.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    experiment: str
    scenario: str
    controller: str
    key: str
    seed: int
    steps: int
    diverged: bool
    diverged_at_s: float | None
    mse_deg2: list[float | None] = Field(min_length=2, max_length=2)
    wall_time_s: float
    build_time_s: float | None = None
    backend: str
    limits: RunLimits | None = None
    verdict: Literal["tracking", "limit-cycle", "diverged"] | None = None
    loads: list[dict] | None = None
    versions: dict[str, str]
    resolved_config: dict

    @property
    def name(self) -> str:
        """``scenario/controller``."""
        return f"{self.scenario}/{self.controller}"

    def configs(self) -> tuple[RobotConfig, SynthesisConfig, ScenarioConfig, ControllerConfig]:
        """The validated configs the run was made with."""
        r = self.resolved_config
        return (
            RobotConfig.model_validate(r["robot"]),
            SynthesisConfig.model_validate(r["synthesis"]),
            ScenarioConfig.model_validate(r["scenario"]),
            ControllerConfig.model_validate(r["controller"]),
        )

    @property
    def plant(self) -> RobotConfig:
        """The robot the run was simulated on (the design robot unless a mismatch was asked)."""
        r = self.resolved_config
        return RobotConfig.model_validate(r.get("plant") or r["robot"])

    @property
    def synthesis_hash(self) -> str | None:
        return self.resolved_config.get("synthesis_hash")

    def summary(self, trace: str, sidecar: str, skipped: bool) -> dict:
        """The per-run summary of ``simulate --json`` / ``run --json`` (docs/architecture.md).

        ``trace`` is the stored trace file (Parquet or CSV); ``csv`` names the same file, the
        key scripts written for CSV-only traces read.
        """
        return {
            "experiment": self.experiment,
            "scenario": self.scenario,
            "controller": self.controller,
            "key": self.key,
            "trace": trace,
            "csv": trace,
            "sidecar": sidecar,
            "diverged": self.diverged,
            "diverged_at_s": self.diverged_at_s,
            "mse_deg2": self.mse_deg2,
            "wall_time_s": self.wall_time_s,
            "build_time_s": self.build_time_s,
            "steps": self.steps,
            "limits_ok": None if self.limits is None else self.limits.ok,
            "limits": None if self.limits is None else self.limits.model_dump(mode="json"),
            "verdict": self.verdict,
            "loads": self.loads,
            "skipped": skipped,
        }


def loop_spec(
    robot: RobotConfig,
    synth: SynthesisConfig,
    scenario: ScenarioConfig,
    controller: ControllerConfig,
    designs: SynthesisResult,
    plant: RobotConfig | None = None,
) -> LoopSpec:
    """The loop of ``controller`` designed on ``robot``, run on ``plant`` (default ``robot``).

    Raises
    ------
    KeyError
        A design the controller needs is not in ``designs``.
    """
    return LoopSpec(
        robot=robot,
        controller=controller,
        ts_model=designs.ts_model,
        pdc=designs.controllers[controller.variant] if controller.law == "pdc" else None,
        observer=designs.observer(controller.observer),
        psi=synth.psi_value,
        substeps=scenario.substeps,
        plant=plant,
        hardware=scenario.hardware,
    )


@dataclass(frozen=True)
class InputParts:
    """A run's loop inputs before they are packed (:func:`input_parts`).

    Attributes
    ----------
    t : (N,) ndarray
        Sample times, s.
    reference_key : tuple
        Equal for runs whose reference signals are the same arrays.
    theta_des, dtheta_des : (N, 2) ndarray
        Reference, rad and rad/s.
    magnitude : (N, 2s+1) ndarray
        |F| at the RK4 stage times, N.
    phi : float or None
        The fault's constant orientation, rad; None when it varies.
    phis : (N, 2s+1) ndarray or None
        The orientation at the stage times when it varies, rad.
    normals : (N, 3) ndarray
        The run's standard-normal draws; the noise is ``normals · sigma``.
    sigma : (3,) ndarray
        Noise standard deviations on ``[θ̇2, θ1, θ2]``.
    mismatch : (3,) ndarray
        Relative plant errors ``[m2, L, I]``.
    friction_scale : float or None
        The servo's friction scale, when the loop takes it as an input.
    """

    t: np.ndarray
    reference_key: tuple
    theta_des: np.ndarray
    dtheta_des: np.ndarray
    magnitude: np.ndarray
    phi: float | None
    phis: np.ndarray | None
    normals: np.ndarray
    sigma: np.ndarray
    mismatch: np.ndarray
    friction_scale: float | None


def reference_identity(scenario: ScenarioConfig, robot: RobotConfig | None) -> str:
    """What a run's reference depends on, as one string: the reference and the robot (its
    limits clip it)."""
    return scenario.reference.model_dump_json() + (
        "" if robot is None else "\n" + robot.model_dump_json()
    )


def input_parts(
    scenario: ScenarioConfig,
    layout: LoopLayout,
    ts: float,
    seed: int,
    duration: float | None = None,
    robot: RobotConfig | None = None,
    shared: dict | None = None,
    magnitude_out: np.ndarray | None = None,
    reference_key: str | None = None,
) -> InputParts:
    """The signals a run's loop inputs are made of (see :func:`scenario_inputs`).

    ``magnitude_out`` (N, 2s+1), if given, receives the fault magnitudes (and is the
    returned parts' ``magnitude``): a batch writes them straight into its input array.
    ``reference_key`` identifies the reference and robot in ``shared`` (default: their JSON),
    for a batch that has established once that its runs share them (serialising a recorded
    reference for every run would cost more than its inputs).
    """
    if scenario.substeps != layout.substeps:
        raise ValueError(
            f"scenario has {scenario.substeps} RK4 sub-steps, the loop {layout.substeps}"
        )
    T = scenario.duration if duration is None else duration
    n = int(round(T / ts))
    shared = {} if shared is None else shared
    times = ("times", n, ts, scenario.substeps)
    if times not in shared:
        t = np.arange(n) * ts
        shared[times] = (t, stage_times(t, ts, scenario.substeps))
    t, st = shared[times]
    if reference_key is None:
        reference_key = reference_identity(scenario, robot)
    ref = ("reference", times, reference_key)
    if ref not in shared:
        shared[ref] = reference(scenario, t, robot)
    th, dth = shared[ref]
    rng = np.random.default_rng(seed if scenario.noise.seed is None else scenario.noise.seed)
    mm = scenario.mismatch
    friction = None
    if "friction_scale" in layout.inputs:
        hw = scenario.hardware
        friction = 1.0 if hw is None else float(hw.friction_scale)
    phi0 = constant_fault_angle(scenario.fault)  # most faults lean one way: one sin, one cos
    return InputParts(
        t=t,
        reference_key=ref,
        theta_des=th,
        dtheta_des=dth,
        magnitude=fault_magnitude(scenario.fault.magnitude, st, out=magnitude_out),
        phi=phi0,
        phis=fault_angle(scenario.fault, st) if phi0 is None else None,
        normals=rng.standard_normal((n, 3)),
        sigma=np.asarray(scenario.noise.sigma, dtype=float),
        mismatch=np.array([mm.m2, mm.L, mm.inertia], dtype=float),
        friction_scale=friction,
    )


def scenario_inputs(
    scenario: ScenarioConfig,
    layout: LoopLayout,
    ts: float,
    seed: int,
    duration: float | None = None,
    robot: RobotConfig | None = None,
    out: np.ndarray | None = None,
    shared: dict | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Per-sample inputs of the loop and the sample times.

    ``robot`` (the simulated one) clips the reference to its limits when the scenario asks
    for it (``reference.clip_to_limits``). ``out`` (N, n_input), if given, receives the inputs.
    ``shared``, a dict kept by a caller that builds many runs' inputs, holds what runs with the
    same reference and length have in common (the sample and stage times, the reference).

    Returns
    -------
    t : (N,) ndarray, s
    inputs : (N, layout.n_input) ndarray
    """
    p = input_parts(scenario, layout, ts, seed, duration, robot, shared)
    n = p.t.size
    extra = {}
    if p.friction_scale is not None:
        extra["friction_scale"] = np.broadcast_to(p.friction_scale, (n, 1))
    phis = p.phi if p.phis is None else p.phis
    lateral, vertical = force_components(p.magnitude, phis, layout.fault_axis)
    inputs = layout.pack_inputs(
        out,
        theta_des=p.theta_des,
        dtheta_des=p.dtheta_des,
        force=p.magnitude[:, 0],
        phi=np.broadcast_to(p.phi, (n,)) if p.phis is None else p.phis[:, 0],
        force_lateral=lateral,
        force_vertical=vertical,
        noise=p.normals * p.sigma,
        # constant blocks as read-only broadcast views: packing copies them once, into place
        mismatch=np.broadcast_to(p.mismatch, (n, 3)),
        **extra,
    )
    return p.t, inputs


def check_friction_scale(loop: ClosedLoop, scenario: ScenarioConfig) -> None:
    """Refuse a servo friction scale the loop's RK4 sub-steps cannot integrate stably.

    Raises
    ------
    ConfigError
        Key path ``hardware.friction_scale`` (exit 2).
    """
    hw = scenario.hardware
    if loop.max_friction_scale is not None and hw is not None:
        if hw.friction_scale > loop.max_friction_scale:
            raise ConfigError(
                f"friction scale {hw.friction_scale:g} is beyond what {loop.substeps} RK4 "
                f"sub-steps integrate stably ({loop.max_friction_scale:.3g}): raise 'substeps' "
                "or 'hardware.friction_smoothing_velocity'",
                key_path="hardware.friction_scale",
            )


def divergence_bounds(robot: RobotConfig) -> tuple[np.ndarray, np.ndarray]:
    """Position (deg) and velocity (rad/s) magnitudes beyond which a run has diverged: 10× the
    operating limits."""
    q_lim = np.array(
        [max(abs(j.limits.position_deg[0]), abs(j.limits.position_deg[1])) for j in robot.joints]
    )
    v_lim = np.array([j.limits.velocity for j in robot.joints])
    return 10 * q_lim, 10 * v_lim


def divergence_index(log: np.ndarray, layout: LoopLayout, robot: RobotConfig) -> int | None:
    """First sample whose plant state is not finite or beyond 10× the operating limits."""
    q_max, v_max = divergence_bounds(robot)
    q = log[:, layout.log["q"]]
    qd = log[:, layout.log["qd"]]
    bad = ~np.all(np.isfinite(log), axis=1)
    bad |= np.any(np.abs(np.rad2deg(q)) > q_max, axis=1)
    bad |= np.any(np.abs(qd) > v_max, axis=1)
    idx = np.flatnonzero(bad)
    return int(idx[0]) if idx.size else None


def simulate(
    loop: ClosedLoop,
    scenario: ScenarioConfig,
    *,
    robot: RobotConfig,
    controller: str,
    seed: int = 0,
    duration: float | None = None,
) -> RunResult:
    """Run one scenario through a built loop.

    Parameters
    ----------
    loop : ClosedLoop
        Built by :func:`~tiago_ftc.sim.closed_loop.build_closed_loop` for this controller.
    scenario : ScenarioConfig
    robot : RobotConfig
        Gives the operating limits that define divergence.
    controller : str
        Name recorded with the result.
    seed : int
        Seed of the measurement noise (unless the scenario fixes its own).
    duration : float, optional
        Override of ``scenario.duration``, s.
    """
    t0 = time.perf_counter()
    check_friction_scale(loop, scenario)
    t, inputs = scenario_inputs(scenario, loop.layout, loop.ts, seed, duration, robot)
    loop.prepare(len(t))  # building the VM's functions is not part of the simulation
    build = time.perf_counter() - t0
    x0 = loop.start(scenario, robot)
    t1 = time.perf_counter()
    _, log = loop.run(x0, inputs)
    wall = time.perf_counter() - t1
    k = divergence_index(log, loop.layout, robot)
    if k is not None:
        log = log[: k + 1]
        t = t[: k + 1]
    data = pd.DataFrame(log, columns=loop.layout.log_columns)
    data.insert(0, "t", t)
    sched = loop.blocks.scheduler
    x_true = data[["dtheta1", "dtheta2", "theta1", "theta2"]].to_numpy()
    z_true = loop.premise_values(x_true)
    limits = run_limits(
        data,
        robot=robot,
        premise_values=z_true,
        premise_lower=np.asarray(sched.lower),
        premise_upper=np.asarray(sched.upper),
        premise_names=sched.names,
    )
    return RunResult(
        scenario=scenario.name,
        controller=controller,
        data=data,
        diverged=k is not None,
        diverged_at=None if k is None else float(t[k]),
        wall_time_s=wall,
        build_time_s=build,
        steps=len(t),
        seed=seed,
        backend=loop.backend,
        limits=limits,
    )


def check_reference(
    scenario: ScenarioConfig,
    robot: RobotConfig,
    ts: float,
    duration: float | None = None,
    file: str | None = None,
) -> None:
    """Refuse a reference that leaves the robot's limits (docs/robots.md), unless it is clipped.

    Raises
    ------
    ConfigError
        Naming the joint, the limit and the first time (exit 2, nothing written).
    """
    if scenario.reference.clip_to_limits:
        return
    T = scenario.duration if duration is None else duration
    t = np.arange(int(round(T / ts))) * ts
    bad = reference_violation(scenario, robot, t)
    if bad is None:
        return
    unit = "deg" if bad["kind"] == "position" else "rad/s"
    fit = (
        ""  # nothing is suggested that is already set
        if scenario.reference.fit_to_limits is not None
        else "reference.fit_to_limits: 0.8 (scaled inside the limits; simulate "
        "--fit-to-limits 0.8 does it for one run) or "
    )
    raise ConfigError(
        f"the reference of scenario {scenario.name!r} leaves the {bad['kind']} limit of joint "
        f"{bad['joint']!r} of robot {robot.name!r}: it reaches {bad['peak']:.4g} {unit} where "
        f"the limit is {bad['limit']:.4g} {unit} (first beyond it at t = {bad['t_s']:.2f} s); "
        f"change the reference, or set {fit}reference.clip_to_limits: true",
        file=file,
        key_path=f"scenario[{scenario.name}].reference",
    )


def check_servo_substeps(
    scenario: ScenarioConfig, robot: RobotConfig, ts: float, file: str | None = None
) -> None:
    """Refuse, before any work, a servo model on a robot that has none (``RobotConfig.servo``),
    and a servo friction too stiff for the scenario's RK4 sub-steps on this robot (the loop
    builder would refuse it later, after the synthesis).

    Raises
    ------
    ConfigError
        Naming the scenario, the sub-steps it has and the ones it needs (exit 2).
    """
    hw = scenario.hardware
    if hw is None or hw.actuator is None:
        return
    if robot.servo is None:
        raise ConfigError(
            f"scenario {scenario.name!r} puts a servo model (hardware.actuator) on robot "
            f"{robot.name!r}, whose robot file names none: a servo's friction and torque map "
            "belong to the robot that has it. Set servo: in the robot file to the model its "
            "joints have (mx64_true: the TIAGo head's Dynamixel MX-64), or use a scenario without "
            "hardware.actuator",
            file=file,
            key_path=f"scenario[{scenario.name}].hardware.actuator",
        )
    try:
        check_servo_stiffness(hw, HeadDynamics.from_config(robot), ts, scenario.substeps)
    except ConfigError as exc:
        raise ConfigError(
            f"scenario {scenario.name!r} on robot {robot.name!r}: {exc.detail}",
            file=file,
            key_path=f"scenario[{scenario.name}].substeps",
        ) from None


def divergence_error(result: dict) -> DivergenceError | None:
    """The :class:`DivergenceError` (exit 4) naming every diverged run of a batch's result
    (its ``runs`` summaries), or None when none diverged. The runs are stored either way:
    the caller reports them, then raises this.

    ``result`` becomes the error's ``detail`` (the summary ``--json`` prints).
    """
    bad = [r for r in result["runs"] if r["diverged"]]
    if not bad:
        return None
    what = ", ".join(
        f"{r['scenario']}/{r['controller']}"
        + ("" if r["diverged_at_s"] is None else f" at {r['diverged_at_s']:.2f} s")
        for r in bad
    )
    return DivergenceError(f"diverged: {what}", detail=result)
