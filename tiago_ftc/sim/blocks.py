"""The simulated side of the closed loop as blocks: plant, sensor chain, delay line, servo.

Every block has named state parts (``state``: name and size, in vector order), an ``initial``
state, and one ``step(x, u) -> (x_next, out)`` on CasADi symbols, with ``x`` and ``x_next``
dicts of its state parts and ``u``, ``out`` dicts of named signals. The closed loop
(:func:`~tiago_ftc.sim.closed_loop.build_closed_loop`) composes them with the controller's
block (:class:`~tiago_ftc.control.controller.ControllerBlock`); the loop's layout is the
concatenation of their states. Pure: no files.

The plant's state is ``[q̇; q]``, the order of the TS model and of the controller's estimate.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np

from tiago_ftc.config.scenario import HardwareConfig
from tiago_ftc.model.dynamics import HeadDynamics, force_from_components
from tiago_ftc.sim import servo

__all__ = ["PlantBlock", "SensorBlock", "DelayLine", "ServoBlock", "plant_rk4", "servo_torque"]


def plant_rk4(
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
    stops: ca.Function | None = None,
):
    """Fixed-step RK4 of the continuous plant with the torque held and the force at stage times.

    ``forward(q, qd, tau, f, p)`` and ``fault(q, F, p)`` come from
    :func:`~tiago_ftc.model.dynamics.derive_plant`; ``p`` holds the plant/model mismatch;
    ``lateral``, ``vertical`` (2·n_sub + 1) are the force's base-frame components at the stage
    times (:func:`~tiago_ftc.model.dynamics.force_components`); ``tau`` is the torque, or a
    function ``(q, q̇) -> τ`` of the stage state (a servo); ``stops`` (``HeadDynamics.stops``)
    adds the joints' stop torques at every stage.
    """
    h = ts / n_sub

    def f(qq, vv, k):
        F = ca.vertcat(*force_from_components(lateral[k], vertical[k], axis))
        tq = tau(qq, vv) if callable(tau) else tau
        if stops is not None:
            tq = tq + stops(qq, vv)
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


def servo_torque(hw: HardwareConfig) -> ca.Function:
    """The plant-side servo torque ``(i, v, load, k) -> τ`` (docs/simulation.md), one function called at
    every RK4 stage: the same graph (same operations, same bits) as building the servo's
    expression at every stage, at a fraction of the construction time."""
    i_s, v_s, l_s, k_s = (ca.SX.sym(n, d) for n, d in (("i", 2), ("v", 2), ("load", 2), ("k", 1)))
    return ca.Function(
        "servo_torque",
        [i_s, v_s, l_s, k_s],
        [servo.net_torque(hw.actuator, i_s, v_s, l_s, k_s, hw.friction_smoothing_velocity)],
    )


@dataclass(frozen=True)
class PlantBlock:
    """The head: RK4 sub-steps of its Newton–Euler dynamics over one sample.

    Inputs: ``tau`` (2, N·m, held over the sample) or a function ``(q, q̇) -> τ`` (a servo);
    ``force_lateral``, ``force_vertical`` (2·substeps + 1) at the stage times; ``mismatch``
    (3) the relative parameter errors. Outputs: ``f_true`` (2), the true fault torque at the
    sample time, N·m.
    """

    model: HeadDynamics
    ts: float
    substeps: int
    state: tuple[tuple[str, int], ...] = (("qd", 2), ("q", 2))

    def initial(self, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        return np.concatenate([qd0, q0])

    def fault_torque(self, x: dict, u: dict) -> ca.SX:
        """The true fault torque at the sample time (the first stage's force), N·m."""
        _, fault = self.model.plant
        axis = self.model.chain.fault_axis
        F0 = ca.vertcat(*force_from_components(u["force_lateral"][0], u["force_vertical"][0], axis))
        return fault(x["q"], F0, u["mismatch"])

    def step(self, x: dict, u: dict):
        forward, fault = self.model.plant
        q, qd = plant_rk4(
            forward,
            fault,
            self.model.chain.fault_axis,
            x["q"],
            x["qd"],
            u["tau"],
            u["force_lateral"],
            u["force_vertical"],
            u["mismatch"],
            self.ts,
            self.substeps,
            self.model.stops,
        )
        return {"qd": qd, "q": q}, {"f_true": self.fault_torque(x, u)}


@dataclass(frozen=True)
class SensorBlock:
    """Measured ``y = [θ̇2, θ1, θ2]`` (docs/simulation.md): the encoder's quantum, the velocity measurement
    (ideal, the register's quantum, or a difference of positions), plus the noise input.

    State: the previous quantised positions (only for ``velocity: difference``). Inputs ``q``,
    ``qd``, ``noise`` (3); output ``y``. ``hardware`` None is the ideal sensor.
    """

    hardware: HardwareConfig | None
    ts: float

    @property
    def state(self) -> tuple[tuple[str, int], ...]:
        hw = self.hardware
        return (("sensor", 2 if hw is not None and hw.velocity == "difference" else 0),)

    def initial(self, q0: np.ndarray) -> np.ndarray:
        """The encoder starts at the start pose."""
        if self.state[0][1] == 0:
            return np.zeros(0)
        dq = self.hardware.position_quantum
        return q0 if dq is None else np.floor(q0 / dq + 0.5) * dq

    def step(self, x: dict, u: dict):
        hw, q, qd = self.hardware, u["q"], u["qd"]
        if hw is None:
            return {"sensor": x["sensor"]}, {"y": ca.vertcat(qd[1], q[0], q[1]) + u["noise"]}
        dq = hw.position_quantum
        qm = q if dq is None else ca.floor(q / dq + 0.5) * dq
        prev_next = x["sensor"]
        if hw.velocity == "register":
            vq = hw.velocity_quantum
            v2 = ca.floor(qd[1] / vq + 0.5) * vq
        elif hw.velocity == "difference":
            v2 = (qm[1] - x["sensor"][1]) / self.ts
            prev_next = qm
        else:
            v2 = qd[1]
        return {"sensor": prev_next}, {"y": ca.vertcat(v2, qm[0], qm[1]) + u["noise"]}


@dataclass(frozen=True)
class DelayLine:
    """The command latency: the torque reaching the joints is the one commanded ``samples``
    ago (zero before the first commands). Input ``tau_cmd``; output ``applied``. The output
    depends on the state only, so the controller reads it (:meth:`applied`) before it steps.
    """

    samples: int

    @property
    def state(self) -> tuple[tuple[str, int], ...]:
        return (("delay", 2 * self.samples),)

    def initial(self) -> np.ndarray:
        return np.zeros(2 * self.samples)

    def applied(self, x: dict) -> ca.SX | None:
        """The torque applied this sample (None without latency: the one just commanded)."""
        return x["delay"][0:2] if self.samples else None

    def step(self, x: dict, u: dict):
        if not self.samples:
            return {"delay": x["delay"]}, {"applied": u["tau_cmd"]}
        line = x["delay"]
        return {"delay": ca.vertcat(line[2:], u["tau_cmd"])}, {"applied": line[0:2]}


@dataclass(frozen=True)
class ServoBlock:
    """The MX-64 in the loop (docs/simulation.md): the controller side turns the joint torque into a
    quantised Goal Current through the servo it believes in; the plant side turns that current
    into torque through the true servo, at every RK4 stage.

    Inputs: ``tau`` (2), the torque to realise; ``x_hat`` (4) and ``y`` (3), the controller's
    state estimate and the measurements (its velocity estimate and, through its own gravity
    model, the load the servo works against); ``friction_scale`` (1); stateless. Outputs:
    ``current`` (2, mA), ``drive`` (the plant function's drive input: current and friction
    scale), ``torque`` (a function ``(q, q̇) -> τ`` for the plant).
    """

    hardware: HardwareConfig
    controller_gravity: Callable
    plant_gravity: Callable
    state: tuple[tuple[str, int], ...] = ()

    def step(self, x: dict, u: dict):
        hw, y, x_hat = self.hardware, u["y"], u["x_hat"]
        load_hat = ca.fabs(self.controller_gravity(ca.vertcat(y[1], y[2])))
        i_cmd = servo.current_command(
            hw.believed_actuator,
            u["tau"],
            ca.vertcat(x_hat[0], x_hat[1]),
            load_hat,
            compensate=hw.compensate_actuator,
            feedforward=hw.friction_feedforward,
            smoothing_velocity=hw.feedforward_smoothing_velocity,
        )
        scale = u["friction_scale"]
        torque_fn = servo_torque(hw)

        def torque(qq, vv):
            return torque_fn(i_cmd, vv, ca.fabs(self.plant_gravity(qq)), scale)

        return {}, {"current": i_cmd, "drive": ca.vertcat(i_cmd, scale), "torque": torque}
