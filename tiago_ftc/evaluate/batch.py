"""Per-run metrics of a batch of runs (sweeps, docs/performance.md): the single-run functions, run by run.

A batch keeps, of each run, the signals its metrics need (:func:`sweep_columns`), up to and
including the sample at which it diverged (:func:`~tiago_ftc.sim.batch.simulate_batch`); each
metric of a sweep row is then the function the single-run tables use
(:mod:`tiago_ftc.evaluate.metrics`, :func:`~tiago_ftc.sim.limits.limit_flags`) on that run's
valid samples. One definition of every metric, wherever it is computed.
"""

from __future__ import annotations

import numpy as np

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.evaluate.metrics import estimation_error, max_abs_error_deg, mse_deg2, observer_error
from tiago_ftc.sim.batch import BatchResult
from tiago_ftc.sim.limits import limit_flags

__all__ = ["LIMIT_FLAGS", "SWEEP_FLAGS", "SWEEP_METRICS", "batch_metrics", "sweep_columns"]

#: The limit flags of a run (docs/fidelity.md), named as in its sidecar's ``limits``.
LIMIT_FLAGS = (
    "position_exceeded",
    "position_violated",
    "velocity_exceeded",
    "torque_saturated",
    "ts_box_left",
)

#: The bool columns of a sweep row.
SWEEP_FLAGS = ("diverged", "limits_ok", *LIMIT_FLAGS)

#: Columns of a sweep row computed from the run (units in the names; the flags are bool).
SWEEP_METRICS = (
    "mse_theta1_deg2",
    "mse_theta2_deg2",
    "max_err_theta1_deg",
    "max_err_theta2_deg",
    "f1_mean_pct",
    "f2_mean_pct",
    "f1_peak_pct",
    "f2_peak_pct",
    "dtheta1_rms",
    *SWEEP_FLAGS,
)

_PAIRS = ("theta", "dtheta", "tau")


def sweep_columns(n_premises: int) -> tuple[str, ...]:
    """The signals a batch keeps for :func:`batch_metrics` (log columns and true premises)."""
    joints = tuple(f"{p}{j}" for p in _PAIRS for j in (1, 2))
    return (
        joints
        + ("theta1_des", "theta2_des", "dtheta1_hat", "f1", "f2", "f1_hat", "f2_hat")
        + tuple(f"true_z{i + 1}" for i in range(n_premises))
    )


def _metrics(sig: dict[str, np.ndarray], robot, lower, upper) -> dict:
    """:data:`SWEEP_METRICS` (bar ``diverged``) of runs whose signals are ``(..., N)``."""
    out = {}
    for j in (1, 2):
        q, q_des = sig[f"theta{j}"], sig[f"theta{j}_des"]
        out[f"mse_theta{j}_deg2"] = mse_deg2(q, q_des)
        out[f"max_err_theta{j}_deg"] = max_abs_error_deg(q, q_des)
    for j in (1, 2):
        est = estimation_error(sig[f"f{j}"], sig[f"f{j}_hat"])  # NaN without a fault
        out[f"f{j}_mean_pct"] = est["mean_pct"]
        out[f"f{j}_peak_pct"] = est["peak_normalised_pct"]
    out["dtheta1_rms"] = observer_error(sig["dtheta1"], sig["dtheta1_hat"])["rms"]
    flags = limit_flags(
        *([sig[f"{p}1"], sig[f"{p}2"]] for p in _PAIRS),
        [sig[f"true_z{i + 1}"] for i in range(len(lower))],
        robot=robot,
        premise_lower=lower,
        premise_upper=upper,
    )
    # a position counts as violated beyond the tracking tolerance only, as in run_limits
    ok = ~(flags["position_violated"] | flags["velocity_exceeded"])
    ok &= ~(flags["torque_saturated"] | flags["ts_box_left"])
    return out | flags | {"limits_ok": ok}


def batch_metrics(
    res: BatchResult,
    *,
    robot: RobotConfig,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
) -> dict[str, np.ndarray]:
    """Every :data:`SWEEP_METRICS` column for every run of a batch that kept
    :func:`sweep_columns`.

    Parameters
    ----------
    res : BatchResult
    robot : RobotConfig
        The simulated robot.
    premise_lower, premise_upper : (p,) ndarray
        The synthesis bounds of the premises (the TS box).

    Returns
    -------
    dict of str to (R,) ndarray
        Float columns (NaN where a fault torque is identically zero) and bool flags.
    """
    R, N = res.runs, res.t.size
    full = np.flatnonzero(res.n_valid == N)
    # the runs that ran to the end together (the arrays themselves when all did), each
    # diverged one on its valid samples
    rows_full = slice(None) if full.size == R else full
    out: dict[str, np.ndarray] = {}
    with np.errstate(all="ignore"):  # a diverged run's last sample may be inf or NaN
        parts = [(full, {k: v[rows_full] for k, v in res.signals.items()})]
        for r in np.flatnonzero(res.n_valid < N):
            n = res.n_valid[r]
            parts.append((np.array([r]), {k: v[r : r + 1, :n] for k, v in res.signals.items()}))
        for rows, sig in parts:
            if not rows.size:
                continue
            for k, v in _metrics(sig, robot, premise_lower, premise_upper).items():
                if k not in out:
                    out[k] = np.empty(R, dtype=np.asarray(v).dtype)
                out[k][rows] = v
    return out | {"diverged": res.diverged.copy()}
