"""Many runs of one loop in one compiled call: the engine of sweeps (SPEC §13, §18).

A sweep needs a handful of numbers per run, not its trace. :func:`simulate_batch` builds the
per-sample inputs of every run, simulates them all through the loop's batch driver (one C call
for the whole batch) and returns only the signals the metrics need, as ``(R, N)`` arrays, with
the premises of the plant's true state and where each run diverged. No DataFrame is built.
Pure: nothing here reads or writes files.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.sim.closed_loop import ClosedLoop
from tiago_ftc.sim.run import check_friction_scale, divergence_bounds, scenario_inputs
from tiago_ftc.sim.scenario import initial_position

__all__ = ["BATCH_COLUMNS", "BatchResult", "batch_inputs", "simulate_batch"]

#: Log columns a batch keeps: what the sweep metrics and limit flags are computed from.
BATCH_COLUMNS = (
    "theta1",
    "theta2",
    "theta1_des",
    "theta2_des",
    "dtheta1",
    "dtheta2",
    "dtheta1_hat",
    "tau1",
    "tau2",
    "f1",
    "f2",
    "f1_hat",
    "f2_hat",
)


@dataclass(frozen=True)
class BatchResult:
    """R runs of N samples through one loop.

    Attributes
    ----------
    t : (N,) ndarray
        Sample times, s.
    signals : dict of str to (R, N) ndarray
        The :data:`BATCH_COLUMNS` (SI units: rad, rad/s, N·m), every sample of every run;
        samples after a run's divergence are kept but are not part of its metrics.
    premises : (R, p, N) ndarray
        Premises of the plant's true state.
    n_valid : (R,) int ndarray
        Samples of each run up to and including its divergence (N when it did not diverge):
        the part a single run's table would hold.
    wall_time_s : float
        The compiled call alone, s.
    input_time_s : float
        Building the inputs of every run, s.
    """

    t: np.ndarray
    signals: dict[str, np.ndarray]
    premises: np.ndarray
    n_valid: np.ndarray
    wall_time_s: float
    input_time_s: float

    @property
    def runs(self) -> int:
        return int(self.n_valid.size)

    @property
    def diverged(self) -> np.ndarray:
        """(R,) bool."""
        return self.n_valid < self.t.size


def batch_inputs(
    loop: ClosedLoop,
    scenarios: list[ScenarioConfig],
    *,
    robot: RobotConfig,
    seeds: list[int] | None = None,
    duration: float | None = None,
    workspace: dict | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Sample times (N,) and per-sample inputs (R, N, n_input) of every run of a batch.

    They depend on the loop only through its input layout, so loops that share it share them.
    With ``workspace`` (a dict the caller keeps) the input array is reused from call to call:
    it is valid until the next call with the same workspace.
    """
    seeds = [0] * len(scenarios) if seeds is None else list(seeds)
    if len(seeds) != len(scenarios):
        raise ValueError(f"{len(seeds)} seeds for {len(scenarios)} scenarios")
    lengths = {
        int(round((sc.duration if duration is None else duration) / loop.ts)) for sc in scenarios
    }
    if len(lengths) != 1:
        raise ValueError(
            f"the runs of a batch must have the same length, got {sorted(lengths)} samples"
        )
    shape = (len(scenarios), lengths.pop(), loop.n_input)
    U = _buffer(workspace, "inputs", shape)
    t, shared = None, {}
    for r, (sc, seed) in enumerate(zip(scenarios, seeds, strict=True)):
        t, _ = scenario_inputs(
            sc, loop.layout, loop.ts, seed, duration, robot, out=U[r], shared=shared
        )
    return t, U


def _buffer(workspace: dict | None, name: str, shape: tuple[int, ...]) -> np.ndarray:
    """An uninitialised array, reused from ``workspace`` when one of that shape is there.

    A worker that runs shard after shard keeps its buffers: fresh tens of megabytes per shard
    cost more in page faults than the metrics do.
    """
    if workspace is None:
        return np.empty(shape)
    key = (name, shape)
    if key not in workspace:
        workspace[key] = np.empty(shape)
    return workspace[key]


def simulate_batch(
    loop: ClosedLoop,
    scenarios: list[ScenarioConfig],
    *,
    robot: RobotConfig,
    seeds: list[int] | None = None,
    duration: float | None = None,
    inputs: tuple[np.ndarray, np.ndarray] | None = None,
    workspace: dict | None = None,
) -> BatchResult:
    """Simulate every scenario through ``loop`` in one call.

    Parameters
    ----------
    loop : ClosedLoop
        Built for the batch's controller; every scenario must fit it (same sub-steps).
    scenarios : list of ScenarioConfig
        One per run; all of the same duration.
    robot : RobotConfig
        The simulated robot: its limits define divergence.
    seeds : list of int, optional
        Noise seed of each run (the scenario's own seed wins, as in a single run); default 0.
    duration : float, optional
        Override of every scenario's duration, s.
    inputs : (t, U), optional
        The runs' sample times (N,) and inputs (R, N, n_input) from :func:`batch_inputs`, when
        another loop with the same input layout already built them.
    workspace : dict, optional
        Kept by a caller that runs batch after batch: the big arrays are reused, and the
        result's arrays are valid only until the next call with the same workspace.

    Returns
    -------
    BatchResult
        Numbers equal to those of :func:`~tiago_ftc.sim.run.simulate` run by run.
    """
    if not scenarios:
        raise ValueError("a batch needs at least one scenario")
    t0 = time.perf_counter()
    if inputs is None:
        inputs = batch_inputs(
            loop, scenarios, robot=robot, seeds=seeds, duration=duration, workspace=workspace
        )
    t, U = inputs
    X0 = np.empty((len(scenarios), loop.n_state))
    for r, sc in enumerate(scenarios):
        check_friction_scale(loop, sc)
        X0[r] = loop.x0(initial_position(sc), sc.initial_velocity)
    t_in = time.perf_counter() - t0
    t1 = time.perf_counter()
    n_out = len(BATCH_COLUMNS) + loop.layout.n_premises
    Y = _buffer(workspace, f"log-{n_out}", (len(scenarios), n_out, t.size))
    log, prem, first_bad = loop.run_batch(X0, U, list(BATCH_COLUMNS), out=Y)
    wall = time.perf_counter() - t1
    signals = {c: log[:, i] for i, c in enumerate(BATCH_COLUMNS)}
    # Divergence exactly as divergence_index does it on a single run's log.
    q_max, v_max = divergence_bounds(robot)
    out = np.zeros(log.shape[::2], dtype=bool)  # (R, N)
    for j, name in enumerate(("theta1", "theta2")):
        out |= np.abs(np.rad2deg(signals[name])) > q_max[j]
    for j, name in enumerate(("dtheta1", "dtheta2")):
        out |= np.abs(signals[name]) > v_max[j]
    N = t.size
    first_out = np.where(out.any(axis=1), np.argmax(out, axis=1), N)
    k = np.minimum(first_bad, first_out)
    n_valid = np.where(k < N, k + 1, N)
    return BatchResult(
        t=t,
        signals=signals,
        premises=prem,
        n_valid=n_valid.astype(np.int64),
        wall_time_s=wall,
        input_time_s=t_in,
    )
