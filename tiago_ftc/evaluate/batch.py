"""Per-run metrics of a batch of runs, vectorised over the runs (sweeps, SPEC §18).

The same definitions as the single-run metrics (:mod:`tiago_ftc.evaluate.metrics`) and limit
flags (:func:`tiago_ftc.sim.limits.run_limits`), computed on ``(R, N)`` arrays at once: a sweep
never builds a per-run table. A run that diverged is measured on its samples up to the
divergence, as its single-run table would be.
"""

from __future__ import annotations

import numpy as np

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.sim.batch import BatchResult
from tiago_ftc.sim.limits import TORQUE_SATURATION_RTOL

__all__ = ["LIMIT_FLAGS", "SWEEP_FLAGS", "SWEEP_METRICS", "batch_metrics"]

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


def _estimation(f: np.ndarray, f_hat: np.ndarray, threshold: float = 0.1, zero_tol: float = 1e-9):
    """Mean relative and peak-normalised errors, %, per row (NaN where f ≡ 0)."""
    af = np.abs(f)
    peak = np.max(af, axis=1)
    m = af >= threshold * peak[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.abs(f_hat - f) / np.where(m, af, 1.0)
        mean = 100 * (np.where(m, rel, 0.0).sum(axis=1) / m.sum(axis=1))
        peak_pct = 100 * np.max(np.abs(f_hat - f), axis=1) / peak
    none = peak <= zero_tol
    return np.where(none, np.nan, mean), np.where(none, np.nan, peak_pct)


def _outside(values: list[np.ndarray], lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """(R,) whether any sample of any (R, n) channel leaves its ``[lower, upper]``.

    The same decision as run_limits' normalised excess ``max(v − hi, lo − v) / span > 0``:
    for finite bounds that is ``v > hi or v < lo`` (NaN is inside in both).
    """
    out = np.zeros(values[0].shape[0], dtype=bool)
    for v, lo, hi in zip(values, lower, upper, strict=True):
        out |= np.any((v > hi) | (v < lo), axis=1)
    return out


def _beyond(values: list[np.ndarray], limit: np.ndarray, rtol: float = 0.0) -> np.ndarray:
    """(R,) whether any ``|v| / limit`` is beyond 1 (``≥ 1 − rtol`` when rtol is given)."""
    out = np.zeros(values[0].shape[0], dtype=bool)
    for v, lim in zip(values, limit, strict=True):
        ratio = np.abs(v) / lim
        out |= np.any(ratio >= 1.0 - rtol if rtol else ratio > 1.0, axis=1)
    return out


def _block(
    s: dict[str, np.ndarray],
    prem: np.ndarray,
    robot: RobotConfig,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
) -> dict[str, np.ndarray]:
    """Metrics of runs of equal length: ``s`` maps columns to (R, n), ``prem`` is (R, p, n)."""
    out = {}
    q = []
    for j in (1, 2):
        th = np.rad2deg(s[f"theta{j}"])
        e = np.rad2deg(s[f"theta{j}"] - s[f"theta{j}_des"])
        out[f"mse_theta{j}_deg2"] = np.mean(e**2, axis=1)
        out[f"max_err_theta{j}_deg"] = np.max(np.abs(e), axis=1)
        q.append(th)
    for j in (1, 2):
        out[f"f{j}_mean_pct"], out[f"f{j}_peak_pct"] = _estimation(s[f"f{j}"], s[f"f{j}_hat"])
    out["dtheta1_rms"] = np.sqrt(np.mean((s["dtheta1_hat"] - s["dtheta1"]) ** 2, axis=1))
    joints = robot.joints
    lo = [j.limits.position_deg[0] for j in joints]
    hi = [j.limits.position_deg[1] for j in joints]
    flags = {
        "position_exceeded": _outside(q, lo, hi),
        "velocity_exceeded": _beyond(
            [s["dtheta1"], s["dtheta2"]], [j.limits.velocity for j in joints]
        ),
        "torque_saturated": _beyond(
            [s["tau1"], s["tau2"]],
            np.asarray(robot.torque_limits, float),
            rtol=TORQUE_SATURATION_RTOL,
        ),
        "ts_box_left": _outside(
            [prem[:, i] for i in range(prem.shape[1])],
            np.asarray(premise_lower, float),
            np.asarray(premise_upper, float),
        ),
    }
    out["limits_ok"] = ~np.any([flags[f] for f in LIMIT_FLAGS], axis=0)
    return out | flags


def batch_metrics(
    res: BatchResult,
    *,
    robot: RobotConfig,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
) -> dict[str, np.ndarray]:
    """Every :data:`SWEEP_METRICS` column for every run of a batch.

    Parameters
    ----------
    res : BatchResult
    robot : RobotConfig
        The simulated robot (position, velocity and torque limits).
    premise_lower, premise_upper : (p,) ndarray
        The synthesis bounds of the premises (the TS box).

    Returns
    -------
    dict of str to (R,) ndarray
        Float columns (NaN where a fault torque is identically zero) and bool flags.
    """
    # Every run over the whole horizon at once (no copy of the arrays), then the diverged runs
    # again over their samples up to the divergence, as a single run's table would hold them.
    with np.errstate(all="ignore"):  # a diverged run's tail may be inf or NaN
        out = _block(res.signals, res.premises, robot, premise_lower, premise_upper)
        for r in np.flatnonzero(res.diverged):
            n = int(res.n_valid[r])
            s = {c: a[r : r + 1, :n] for c, a in res.signals.items()}
            m = _block(s, res.premises[r : r + 1, :, :n], robot, premise_lower, premise_upper)
            for k, v in m.items():
                out[k][r] = v[0]
    out["diverged"] = res.diverged.copy()
    return out
