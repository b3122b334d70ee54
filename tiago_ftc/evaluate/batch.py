"""Per-run metrics of a batch of runs, vectorised over the runs (sweeps, SPEC §18).

The same definitions as the single-run metrics (:mod:`tiago_ftc.evaluate.metrics`) and limit
flags (:func:`tiago_ftc.sim.limits.run_limits`), folded by the compiled batch driver while it
runs (:func:`sweep_reductions` says what it folds), so a sweep never builds a per-run table
nor keeps a run's samples: the fault estimation errors, which need a run's peak before its
samples can be weighed, are folded in a second pass over the run inside the driver. A run that
diverged is measured on its samples up to the divergence, as its single-run table would be.
"""

from __future__ import annotations

import numpy as np

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.evaluate.metrics import ESTIMATION_MASK, NO_FAULT_TOL
from tiago_ftc.sim.batch import BatchResult
from tiago_ftc.sim.limits import TORQUE_SATURATION_RTOL
from tiago_ftc.sim.reductions import (
    ABS_RATIO_ABOVE,
    ABS_RATIO_AT_LEAST,
    ESTIMATION_MEAN_PCT,
    ESTIMATION_PEAK_PCT,
    MAX_ABS,
    OUTSIDE,
    SUM_SQUARES,
    Reduction,
)

__all__ = ["LIMIT_FLAGS", "SWEEP_FLAGS", "SWEEP_METRICS", "batch_metrics", "sweep_reductions"]

#: The limit flags of a run (SPEC §14), named as in its sidecar's ``limits``.
LIMIT_FLAGS = ("position_exceeded", "velocity_exceeded", "torque_saturated", "ts_box_left")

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


#: NumPy's rad2deg factor (the single-run metrics convert with np.rad2deg).
_RAD2DEG = 180.0 / np.pi


def sweep_reductions(
    robot: RobotConfig, premise_lower: np.ndarray, premise_upper: np.ndarray
) -> tuple[Reduction, ...]:
    """What the batch driver folds for a sweep row: the tracking errors' sums of squares and
    maxima (deg), the θ̇1 estimate's sum of squares, and the limit flags of SPEC §14 (each
    the single-run definition of :func:`~tiago_ftc.sim.limits.run_limits`, sample by sample).

    Parameters
    ----------
    robot : RobotConfig
        The simulated robot (position, velocity and torque limits).
    premise_lower, premise_upper : (p,) ndarray
        The synthesis bounds of the premises (the TS box).
    """
    reds = []
    for j, jt in enumerate(robot.joints, start=1):
        q, qd = f"theta{j}", f"theta{j}_des"
        reds += [
            Reduction(f"sse_theta{j}", SUM_SQUARES, q, qd, _RAD2DEG),
            Reduction(f"max_err_theta{j}_deg", MAX_ABS, q, qd, _RAD2DEG),
            Reduction(f"position{j}", OUTSIDE, q, None, _RAD2DEG, *jt.limits.position_deg),
            Reduction(
                f"velocity{j}", ABS_RATIO_ABOVE, f"dtheta{j}", None, 1.0, jt.limits.velocity, 1.0
            ),
        ]
    for j, lim in enumerate(np.asarray(robot.torque_limits, float), start=1):
        reds.append(
            Reduction(
                f"torque{j}",
                ABS_RATIO_AT_LEAST,
                f"tau{j}",
                None,
                1.0,
                float(lim),
                1.0 - TORQUE_SATURATION_RTOL,
            )
        )
    reds.append(Reduction("sse_dtheta1_hat", SUM_SQUARES, "dtheta1_hat", "dtheta1"))
    # the single-run definition's mask and "no fault" tolerance
    mask, none = ESTIMATION_MASK, NO_FAULT_TOL
    for j in (1, 2):
        f, f_hat = f"f{j}", f"f{j}_hat"
        reds += [
            Reduction(f"f{j}_mean_pct", ESTIMATION_MEAN_PCT, f, f_hat, 1.0, mask, none),
            Reduction(f"f{j}_peak_pct", ESTIMATION_PEAK_PCT, f, f_hat, 1.0, mask, none),
        ]
    for i, (lo, hi) in enumerate(zip(premise_lower, premise_upper, strict=True), start=1):
        reds.append(
            Reduction(f"premise{i}", OUTSIDE, f"true_z{i}", None, 1.0, float(lo), float(hi))
        )
    return tuple(reds)


def batch_metrics(
    res: BatchResult,
    *,
    robot: RobotConfig,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
) -> dict[str, np.ndarray]:
    """Every :data:`SWEEP_METRICS` column for every run of a batch simulated with
    :func:`sweep_reductions`.

    Parameters
    ----------
    res : BatchResult
        With the reductions of :func:`sweep_reductions`.
    robot : RobotConfig
        The simulated robot.
    premise_lower, premise_upper : (p,) ndarray
        The synthesis bounds of the premises (the TS box).

    Returns
    -------
    dict of str to (R,) ndarray
        Float columns (NaN where a fault torque is identically zero) and bool flags.
    """
    v, n = res.values, res.n_valid.astype(float)
    out: dict[str, np.ndarray] = {}
    with np.errstate(all="ignore"):  # a diverged run's last sample may be inf or NaN
        for j in (1, 2):
            out[f"mse_theta{j}_deg2"] = v[f"sse_theta{j}"] / n
            out[f"max_err_theta{j}_deg"] = v[f"max_err_theta{j}_deg"].copy()
        for j in (1, 2):
            out[f"f{j}_mean_pct"] = v[f"f{j}_mean_pct"].copy()
            out[f"f{j}_peak_pct"] = v[f"f{j}_peak_pct"].copy()
        out["dtheta1_rms"] = np.sqrt(v["sse_dtheta1_hat"] / n)
    n_prem = len(premise_lower)
    flags = {
        "position_exceeded": (v["position1"] > 0) | (v["position2"] > 0),
        "velocity_exceeded": (v["velocity1"] > 0) | (v["velocity2"] > 0),
        "torque_saturated": (v["torque1"] > 0) | (v["torque2"] > 0),
        "ts_box_left": np.any([v[f"premise{i}"] > 0 for i in range(1, n_prem + 1)], axis=0)
        if n_prem
        else np.zeros(res.runs, dtype=bool),
    }
    out["limits_ok"] = ~np.any([flags[f] for f in LIMIT_FLAGS], axis=0)
    out["diverged"] = res.diverged.copy()
    return out | flags
