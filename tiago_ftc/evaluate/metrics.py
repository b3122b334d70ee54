"""Metrics of docs/evaluate.md on run tables (pure functions of arrays; no simulation here).

The tracking and estimation metrics reduce the last axis: a run's samples ``(N,)`` give a
number, the runs of a batch ``(R, N)`` give one per run, by the same operations.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "mse_deg2",
    "max_abs_error_deg",
    "cumulative_abs_error",
    "estimation_error",
    "observer_error",
    "state_maxima",
    "reconstruct_force",
    "error_decomposition",
    "trace_metrics",
    "TRACE_METRIC_UNITS",
]


def _number(v):
    """A 0-d result as a float, a per-run result as it is."""
    return float(v) if np.ndim(v) == 0 else v


#: The factor of NumPy's rad2deg (numpy/_core/src/umath/funcs.inc.src): ``x * RAD2DEG`` is
#: ``np.rad2deg(x)`` bit for bit, in one vectorised multiplication.
RAD2DEG = 180.0 / np.pi


def mse_deg2(theta: np.ndarray, theta_des: np.ndarray):
    """Mean squared tracking error in deg² over the whole run.

    Parameters
    ----------
    theta, theta_des : (..., N) ndarray, rad

    Returns
    -------
    float, or (...) ndarray for several runs
    """
    e = (np.asarray(theta, float) - np.asarray(theta_des, float)) * RAD2DEG
    return _number(np.mean(e**2, axis=-1))


def max_abs_error_deg(theta: np.ndarray, theta_des: np.ndarray):
    """Largest absolute tracking error in deg over the whole run (NaN if a sample is NaN).

    Parameters
    ----------
    theta, theta_des : (..., N) ndarray, rad
    """
    # rad2deg is monotone and odd: applied to the largest |error| it gives the largest |error in
    # deg|, bit for bit, at one multiplication instead of N
    e = np.asarray(theta, float) - np.asarray(theta_des, float)
    return _number(np.rad2deg(np.max(np.abs(e), axis=-1)))


def cumulative_abs_error(theta: np.ndarray, theta_des: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Absolute error (deg) and its cumulative sum normalised by the number of samples.

    The last value of the cumulative curve is the mean absolute error (thesis Figs 7.9, 7.14).

    Returns
    -------
    abs_err : (N,) ndarray, deg
    cum : (N,) ndarray, deg
    """
    a = np.abs(np.rad2deg(np.asarray(theta, float) - np.asarray(theta_des, float)))
    return a, np.cumsum(a) / a.size


#: Fraction of a run's peak fault torque below which samples leave the relative errors.
ESTIMATION_MASK = 0.1
#: Peak fault torque (N·m) below which a joint has no fault to estimate.
NO_FAULT_TOL = 1e-9


def estimation_error(
    f: np.ndarray,
    f_hat: np.ndarray,
    threshold: float = ESTIMATION_MASK,
    zero_tol: float = NO_FAULT_TOL,
) -> dict:
    """Fault-torque estimation errors in % (docs/evaluate.md, thesis Table 7.7).

    Over the samples where ``|f| ≥ threshold·max|f|``: the mean and the max of
    ``|f̂ − f| / |f|``; and the peak-normalised ``max|f̂ − f| / max|f|`` over the whole run.

    Parameters
    ----------
    f, f_hat : (..., N) ndarray, N·m
    threshold : float
        Fraction of the peak below which samples are left out of the relative errors.
    zero_tol : float
        Peaks below this (N·m) mean "no fault on this joint": every entry is None (NaN for
        several runs).

    Returns
    -------
    dict
        ``mean_pct``, ``max_pct``, ``peak_normalised_pct`` (None where f ≡ 0), ``samples``:
        floats for one run, (...) arrays for several.
    """
    f = np.asarray(f, float)
    f_hat = np.asarray(f_hat, float)
    af = np.abs(f)
    d = np.abs(f_hat - f)
    peak = np.max(af, axis=-1) if f.shape[-1] else np.zeros(f.shape[:-1])
    floor = threshold * peak[..., None]
    m = af >= floor
    count = np.add.reduce(m, axis=-1, dtype=np.int64)
    with np.errstate(divide="ignore", invalid="ignore"):
        # |f̂ − f| / |f| on the mask, 0 off it: off the mask |f| < floor, so dividing by
        # max(|f|, floor) keeps the quotient finite there and exact on the mask
        rel = d / np.maximum(af, floor) * m.astype(np.float64)
        out = {
            "mean_pct": 100 * (np.sum(rel, axis=-1) / count),
            "max_pct": 100 * np.max(rel, axis=-1, initial=0.0),
            "peak_normalised_pct": 100 * np.max(d, axis=-1, initial=0.0) / peak,
        }
    none = peak <= zero_tol
    if np.ndim(peak) == 0:
        if none:
            return {"mean_pct": None, "max_pct": None, "peak_normalised_pct": None, "samples": 0}
        return {k: float(v) for k, v in out.items()} | {"samples": int(count)}
    return {k: np.where(none, np.nan, v) for k, v in out.items()} | {
        "samples": np.where(none, 0, count)
    }


def observer_error(x: np.ndarray, x_hat: np.ndarray) -> dict:
    """RMS and max of an estimation error (same units as x), over the last axis."""
    e = np.asarray(x_hat, float) - np.asarray(x, float)
    rms, peak = np.sqrt(np.mean(e**2, axis=-1)), np.max(np.abs(e), axis=-1)
    return {"rms": _number(rms), "max": _number(peak)}


def state_maxima(columns: dict[str, np.ndarray]) -> dict[str, float]:
    """Maximum absolute value of every given signal (thesis Table 7.2)."""
    return {k: float(np.max(np.abs(np.asarray(v, float)))) for k, v in columns.items()}


def reconstruct_force(
    J: np.ndarray, f_hat: np.ndarray, axis: str = "x", min_gain: float = 1e-6
) -> tuple[np.ndarray, np.ndarray]:
    """Force magnitude and orientation from estimated joint torques (Figs 7.10, 7.15).

    Solves ``Jᵀ F = f̂`` for ``F = |F|·Rot_axis(φ)(0, 0, −1)``, i.e. for the two in-plane
    components of F, sample by sample.

    Parameters
    ----------
    J : (N, 3, 2) ndarray
        Translational Jacobians of COG2.
    f_hat : (N, 2) ndarray, N·m
    axis : {"x", "y"}
        Base axis of the orientation angle.
    min_gain : float
        Samples whose 2×2 system has |det| below this fraction of the run's largest |det| (near
        singular: the head pointing straight up cannot feel a vertical force) are NaN.

    Returns
    -------
    magnitude : (N,) ndarray, N
    phi : (N,) ndarray, rad
    """
    lateral = 1 if axis == "x" else 0  # the component the lean angle moves the force into
    sign = 1.0 if axis == "x" else -1.0
    A = np.stack([J[:, lateral, :], J[:, 2, :]], axis=-1)  # (N, 2 joints, 2 components)
    det = np.linalg.det(A)
    ok = np.abs(det) > min_gain * max(float(np.max(np.abs(det))), 1e-300)
    comp = np.full((len(J), 2), np.nan)
    comp[ok] = np.linalg.solve(A[ok], f_hat[ok][..., None])[..., 0]
    a = sign * comp[:, 0]  # |F| sin φ
    b = -comp[:, 1]  # |F| cos φ
    return np.hypot(a, b), np.arctan2(a, b)


def error_decomposition(
    t: np.ndarray, theta: np.ndarray, theta_des: np.ndarray, dtheta_des: np.ndarray
) -> dict[str, float]:
    """Least-squares split of a tracking error into lag and acceleration terms.

    Fits ``e = θ_des − θ ≈ a·θ̇_des + b·θ̈_des`` (θ̈_des by central differences). A type-1 loop
    (pure lag) has ``e ≈ a·θ̇_des`` with a the lag in s; a loop whose integral action dominates at
    the reference's frequencies (type 2) has ``e ≈ b·θ̈_des``. This is how the report explains a
    row that is far from the thesis's with a measured cause.

    Parameters
    ----------
    t : (N,) ndarray, s
    theta, theta_des : (N,) ndarray, rad
    dtheta_des : (N,) ndarray, rad/s

    Returns
    -------
    dict
        ``lag_s`` (a), ``accel_s2`` (b), ``share_lag``, ``share_accel`` (fractions of the error's
        mean square carried by each fitted term), ``r2`` (fraction explained by the fit).
    """
    e = np.asarray(theta_des, float) - np.asarray(theta, float)
    v = np.asarray(dtheta_des, float)
    acc = np.gradient(v, np.asarray(t, float))
    keep = np.isfinite(e) & np.isfinite(v) & np.isfinite(acc)
    if not keep.all():  # samples without a reading (a hardware run's missed ones): left out
        e, v, acc = e[keep], v[keep], acc[keep]
    X = np.column_stack([v, acc])
    coef, *_ = np.linalg.lstsq(X, e, rcond=None)
    ms = float(np.mean(e**2)) or 1.0
    fit = X @ coef
    return {
        "lag_s": float(coef[0]),
        "accel_s2": float(coef[1]),
        "share_lag": float(np.mean((coef[0] * v) ** 2) / ms),
        "share_accel": float(np.mean((coef[1] * acc) ** 2) / ms),
        "r2": float(1.0 - np.mean((e - fit) ** 2) / ms),
    }


#: Unit of each :func:`trace_metrics` value.
TRACE_METRIC_UNITS = {
    "mse_theta1_deg2": "deg²",
    "mse_theta2_deg2": "deg²",
    "max_err_theta1_deg": "deg",
    "max_err_theta2_deg": "deg",
    "f1_mean_pct": "%",
    "f2_mean_pct": "%",
    "f1_peak_pct": "%",
    "f2_peak_pct": "%",
    "dtheta1_rms": "rad/s",
}


def trace_metrics(data) -> dict[str, float]:
    """The metrics of one run that its trace alone gives (a sweep row's, bar its flags).

    Parameters
    ----------
    data : pandas.DataFrame
        A run's trace: ``theta*``, ``theta*_des`` (rad), ``f*``, ``f*_hat`` (N·m),
        ``dtheta1``, ``dtheta1_hat`` (rad/s).

    Returns
    -------
    dict
        :data:`TRACE_METRIC_UNITS`'s keys; NaN for an estimation error where the true torque is
        identically zero.
    """
    d = data
    e1 = estimation_error(d.f1.values, d.f1_hat.values)
    e2 = estimation_error(d.f2.values, d.f2_hat.values)
    nan = float("nan")
    return {
        "mse_theta1_deg2": mse_deg2(d.theta1, d.theta1_des),
        "mse_theta2_deg2": mse_deg2(d.theta2, d.theta2_des),
        "max_err_theta1_deg": float(np.max(np.abs(np.rad2deg(d.theta1 - d.theta1_des)))),
        "max_err_theta2_deg": float(np.max(np.abs(np.rad2deg(d.theta2 - d.theta2_des)))),
        "f1_mean_pct": nan if e1["mean_pct"] is None else e1["mean_pct"],
        "f2_mean_pct": nan if e2["mean_pct"] is None else e2["mean_pct"],
        "f1_peak_pct": nan if e1["peak_normalised_pct"] is None else e1["peak_normalised_pct"],
        "f2_peak_pct": nan if e2["peak_normalised_pct"] is None else e2["peak_normalised_pct"],
        "dtheta1_rms": observer_error(d.dtheta1, d.dtheta1_hat)["rms"],
    }
