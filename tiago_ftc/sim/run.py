"""One closed-loop run: scenario + controller + synthesis arrays → a tidy table (SPEC §12.3)."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from tiago_ftc.config.experiment import ControllerConfig, ScenarioConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.sim.closed_loop import LOG_COLUMNS, ClosedLoop, LoopSpec, build_closed_loop
from tiago_ftc.sim.scenario import (
    fault_magnitude,
    fault_orientation,
    initial_position,
    reference,
    stage_times,
)

__all__ = [
    "RunResult",
    "loop_spec",
    "scenario_inputs",
    "simulate",
    "divergence_index",
]


@dataclass(frozen=True)
class RunResult:
    """Outcome of one run.

    Attributes
    ----------
    scenario, controller : str
    data : pandas.DataFrame
        ``t`` and :data:`LOG_COLUMNS`, one row per sample (truncated at divergence).
    diverged : bool
    diverged_at : float or None
        Time of the first sample beyond 10× the operating limits or not finite, s.
    wall_time_s : float
        Simulation wall time (compiled call only).
    build_time_s : float
        Time to build the CasADi loop.
    steps : int
    seed : int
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

    def mse_deg2(self) -> list[float]:
        """MSE of θ1 and θ2 against their references, deg²."""
        d = self.data
        return [
            float(np.mean(np.rad2deg(d[f"theta{j}"] - d[f"theta{j}_des"]) ** 2)) for j in (1, 2)
        ]


def loop_spec(
    robot: RobotConfig,
    synth: SynthesisConfig,
    scenario: ScenarioConfig,
    controller: ControllerConfig,
    arrays: dict,
) -> LoopSpec:
    """Plain-data spec of the loop; ``arrays`` holds the synthesis NPZ contents by stem."""
    need = {"ts_model": arrays["ts_model"]}
    if controller.law == "pdc":
        need["pdc"] = arrays[f"pdc_{controller.variant}"]
    if controller.observer in ("ruio", "pio"):
        need[controller.observer] = arrays[controller.observer]
    return LoopSpec(
        robot=json.loads(robot.model_dump_json()),
        controller=json.loads(controller.model_dump_json()),
        premises=synth.premises,
        ts=synth.ts,
        psi=synth.psi_value,
        substeps=scenario.substeps,
        arrays=need,
    )


def scenario_inputs(
    scenario: ScenarioConfig, ts: float, seed: int, duration: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Per-sample inputs of the compiled loop and the sample times.

    Returns
    -------
    t : (N,) ndarray, s
    inputs : (N, 4 + 2(2s+1) + 6) ndarray
        ``[θ_des, θ̇_des, |F| at the RK4 stage times, φ at the stage times, noise, mismatch]``.
    """
    T = scenario.duration if duration is None else duration
    n = int(round(T / ts))
    t = np.arange(n) * ts
    th, dth = reference(scenario, t)
    st = stage_times(t, ts, scenario.substeps)
    mags = fault_magnitude(scenario.fault.magnitude, st)
    phis = fault_orientation(scenario.fault.orientation, st)
    rng = np.random.default_rng(seed if scenario.noise.seed is None else scenario.noise.seed)
    noise = rng.standard_normal((n, 3)) * np.asarray(scenario.noise.sigma)
    mm = scenario.mismatch
    mism = np.tile([mm.m2, mm.L, mm.inertia], (n, 1))
    return t, np.hstack([th, dth, mags, phis, noise, mism])


def divergence_index(log: np.ndarray, robot: RobotConfig) -> int | None:
    """First sample whose plant state is not finite or beyond 10× the operating limits."""
    q_lim = np.array(
        [max(abs(j.limits.position_deg[0]), abs(j.limits.position_deg[1])) for j in robot.joints]
    )
    v_lim = np.array([j.limits.velocity for j in robot.joints])
    q = log[:, 0:2]
    qd = log[:, 2:4]
    bad = ~np.all(np.isfinite(log), axis=1)
    bad |= np.any(np.abs(np.rad2deg(q)) > 10 * q_lim, axis=1)
    bad |= np.any(np.abs(qd) > 10 * v_lim, axis=1)
    idx = np.flatnonzero(bad)
    return int(idx[0]) if idx.size else None


def simulate(
    robot: RobotConfig,
    synth: SynthesisConfig,
    scenario: ScenarioConfig,
    controller: ControllerConfig,
    arrays: dict,
    seed: int = 0,
    duration: float | None = None,
    loop: ClosedLoop | None = None,
    backend: str = "auto",
) -> RunResult:
    """Run one scenario with one controller.

    Parameters
    ----------
    robot, synth, scenario, controller
        Validated configs.
    arrays : dict
        Synthesis arrays by stem (``ts_model``, ``pdc_<variant>``, ``ruio``, ``pio``).
    seed : int
        Seed of the measurement noise.
    duration : float, optional
        Override of ``scenario.duration``, s.
    loop : ClosedLoop, optional
        A loop already built for the same spec (reused across runs of a sweep).
    backend : {"auto", "compiled", "vm"}
        See :func:`~tiago_ftc.sim.closed_loop.build_closed_loop`.
    """
    t0 = time.perf_counter()
    if loop is None:
        loop = build_closed_loop(loop_spec(robot, synth, scenario, controller, arrays), backend)
    t, inputs = scenario_inputs(scenario, synth.ts, seed, duration)
    loop.horizon(len(t))  # the mapaccum is part of building, not of the simulation
    build = time.perf_counter() - t0
    x0 = loop.x0(initial_position(scenario), scenario.initial_velocity)
    t1 = time.perf_counter()
    _, log = loop.run(x0, inputs)
    wall = time.perf_counter() - t1
    k = divergence_index(log, robot)
    if k is not None:
        log = log[: k + 1]
        t = t[: k + 1]
    data = pd.DataFrame(log, columns=LOG_COLUMNS)
    data.insert(0, "t", t)
    return RunResult(
        scenario=scenario.name,
        controller=controller.name,
        data=data,
        diverged=k is not None,
        diverged_at=None if k is None else float(t[k]),
        wall_time_s=wall,
        build_time_s=build,
        steps=len(t),
        seed=seed,
    )
