"""The synthesis config of a robot that has none of its own: the thesis's method, adapted."""

from __future__ import annotations

import numpy as np

from tiago_ftc.config.models import (
    THESIS_JOINT_INERTIA,
    AutoDisk,
    AutoStrip,
    RobotConfig,
    SynthesisConfig,
)
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.takagi_sugeno.descriptor import one_step_errors
from tiago_ftc.takagi_sugeno.model import build_ts_model

__all__ = [
    "THESIS_ROBOT",
    "SAMPLE_TIMES",
    "WORKING_VARIANTS",
    "STEP_ERROR_BOUND",
    "synthesis_for_robot",
    "sample_time_for",
    "torque_need",
    "usable_torque_limits",
]

#: The thesis's robot: the one ``configs/synthesis/thesis.yaml`` was tuned for.
THESIS_ROBOT = "tiago_head"
#: Sample times a robot-derived config chooses from, s (the thesis's first).
SAMPLE_TIMES = (0.01, 0.005, 0.002, 0.001)
#: The largest RMS relative one-step error of the standard TS form a sample time may give (the
#: thesis head's is 0.9 % at 10 ms; NAO's 3.0 %).
STEP_ERROR_BOUND = 0.035


def sample_time_for(dyn: HeadDynamics, base_ts: float) -> float:
    """The largest of :data:`SAMPLE_TIMES` (at most ``base_ts``) at which the frozen-premise
    step of the TS model stays within :data:`STEP_ERROR_BOUND` of the nonlinear step.

    The one-step error relative to the step is about proportional to the sample time (the
    error is O(Ts²), the step O(Ts)), so it is measured once at ``base_ts`` and scaled: a head
    whose dynamics are fast for the thesis's 10 ms (a light Dynamixel pan–tilt: 14 %) gets a
    faster loop.
    """
    err = one_step_errors(build_ts_model(dyn, base_ts, "exact"), n_samples=40)["standard"]
    rms = err["rms_rel"]
    if not np.isfinite(rms):
        return base_ts
    for ts in SAMPLE_TIMES:
        if ts <= base_ts + 1e-12 and rms * ts / base_ts <= STEP_ERROR_BOUND:
            return ts
    return SAMPLE_TIMES[-1]


#: What ``--variant all`` solves on a robot with a derived config: the tunings its controllers
#: use (``complete*``: weighted-bryson; ``no-integral``) and the plain stabilising design (the
#: strip search's own solution, so free). The thesis's tuning study (identity-lqr, bryson:
#: Tables 7.1–7.2 compare them on TIAGo) is solved when named or when a controller asks for it.
WORKING_VARIANTS = ("stable", "weighted-bryson", "no-integral")

#: An effort limit above this multiple of a joint's :func:`torque_need` is read as a URDF
#: placeholder (100 N·m on a 0.2 kg camera head) and the derived config uses this multiple
#: instead. The shipped heads' limits are 0.05–18× their need but iCub's yaw (93×, the URDF's 20 N·m
#: on a neck that needs 0.2 N·m), the placeholders seen 250×.
PLACEHOLDER_EFFORT = 40.0
#: The time in which :func:`torque_need` takes a joint to its velocity limit, s (the thesis's
#: sample time; the thesis head's 3 N·m limit is its need over it).
NEED_TIME = 0.01


def torque_need(dyn: HeadDynamics, grid: int = 21) -> np.ndarray:
    """What each joint needs, N·m (2,): its largest gravity torque over the position box plus
    the torque that takes its heaviest pose from rest to its velocity limit in
    :data:`NEED_TIME`."""
    ch = dyn.chain
    g = np.zeros(2)
    m = np.zeros(2)
    for q1 in np.linspace(ch.q_min[0], ch.q_max[0], grid):
        for q2 in np.linspace(ch.q_min[1], ch.q_max[1], grid):
            q = np.array([q1, q2])
            g = np.maximum(g, np.abs(np.asarray(dyn.fn.gravity(q), dtype=float).ravel()))
            m = np.maximum(m, np.diag(np.asarray(dyn.fn.mass(q), dtype=float)))
    return g + m * np.asarray(ch.qd_max, dtype=float) / NEED_TIME


def usable_torque_limits(
    robot: RobotConfig, need: np.ndarray | None = None
) -> tuple[np.ndarray, list[int]]:
    """The torque limits a derived config works with, N·m (2,), and the joints whose limit
    was read as a placeholder (above :data:`PLACEHOLDER_EFFORT` × :func:`torque_need`: that
    multiple is used instead). ``need``: the robot's :func:`torque_need`, when known."""
    limit = np.asarray(robot.torque_limits[:2], dtype=float)
    if need is None:
        need = torque_need(HeadDynamics.from_config(robot))
    cap = PLACEHOLDER_EFFORT * need
    return np.minimum(limit, cap), [j for j in range(2) if limit[j] > cap[j]]


def synthesis_for_robot(robot: RobotConfig, base: SynthesisConfig) -> SynthesisConfig:
    """The synthesis config for a robot without one of its own (docs/synthesis.md).

    ``base`` is the thesis's (``configs/synthesis/thesis.yaml``): its Apkarian filter,
    integral convention, LQR weights ρ and variants are kept; what depends on the robot is
    taken from it: the Bryson bounds from its limits, as the thesis's are from the TIAGo's (ē_θ
    the largest |position limit|, ē_I the joint's range, ē_θ̇ its velocity limit, ē_τ and ē_u a
    third of its torque limit: 75°, 150°, 3 rad/s and 1 N·m on the thesis head; a placeholder
    effort limit is replaced first, :func:`usable_torque_limits`), the sample
    time from its dynamics (:func:`sample_time_for`), the LQR cost normalised inside the strip
    (``solver.cost_scale: region-dare``: one solve where the DARE estimate needed up to five),
    and every region ``auto`` around the
    thesis's targets (the tightest that verifies on this robot; on a head lighter than the
    thesis's the strip's target is widened to keep the thesis's closed-loop stiffness,
    :meth:`AutoStrip.target_for`), and ``--variant all`` solves :data:`WORKING_VARIANTS`, with
    the default RUIO direction and the PI observer (``all_observers``). On the thesis head
    everything but the regions is the thesis's own.
    """
    lo = np.array([j.limits.position_deg[0] for j in robot.joints[:2]])
    hi = np.array([j.limits.position_deg[1] for j in robot.joints[:2]])
    vel = [float(j.limits.velocity) for j in robot.joints[:2]]
    dyn = HeadDynamics.from_config(robot)
    limits, placeholders = usable_torque_limits(robot, torque_need(dyn))
    torque = [float(t) / 3.0 for t in limits]
    weights = base.weights.model_copy(
        update={
            "e_position_deg": tuple(float(x) for x in np.maximum(np.abs(lo), np.abs(hi))),
            "e_integral_deg": tuple(float(x) for x in hi - lo),
            "e_velocity": tuple(vel),
            "e_torque": tuple(torque),
            "e_input": tuple(torque),
        }
    )
    ts, solver = base.ts, base.solver
    if robot.name != THESIS_ROBOT:
        if placeholders:  # the one-step error is sampled over the torques the loop can use
            usable = robot.model_copy(update={"torque_limit": tuple(float(t) for t in limits)})
            dyn = HeadDynamics.from_config(usable)
        ts = sample_time_for(dyn, base.ts)
        solver = solver.model_copy(update={"cost_scale": "region-dare", "merge_premises": True})
    working, observers = base.all_variants, base.all_observers
    if working is None and robot.name != THESIS_ROBOT:
        working = [n for n in WORKING_VARIANTS if n in base.variants]
    if observers is None and robot.name != THESIS_ROBOT:
        # what `observer: ruio` and `observer: pio` mean; the thesis's other RUIO directions
        # (docs/fidelity.md) are solved when a controller asks for one
        observers = [f"ruio-{base.ruio.fault_direction}", "pio"]
    strip, pio, ruio = base.region.target, base.pio.region, base.ruio.region
    return base.model_copy(
        update={
            "ts": ts,
            "solver": solver,
            "all_variants": working,
            "all_observers": observers,
            "weights": weights,
            "region": AutoStrip(
                alpha=strip.alpha, beta_max=strip.beta, stiffness_of=THESIS_JOINT_INERTIA
            ),
            "pio": base.pio.model_copy(update={"region": AutoDisk(sigma=pio.sigma, r_min=pio.r)}),
            "ruio": base.ruio.model_copy(
                update={"region": AutoDisk(sigma=ruio.sigma, r_min=ruio.r)}
            ),
        }
    )
