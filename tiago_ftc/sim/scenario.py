"""Reference trajectories and fault profiles as functions of time (docs/simulation.md). NumPy only.

They are sampled on the controller's grid (references) and on the RK4 stage times (fault)
before the compiled loop runs, so the loop itself never calls back into Python.
"""

from __future__ import annotations

import numpy as np

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.scenario import (
    MagnitudeProfile,
    OrientationProfile,
    ScenarioConfig,
    start_pose_deg,
)

__all__ = [
    "reference",
    "reference_violation",
    "clip_reference",
    "fault_magnitude",
    "fault_orientation",
    "fault_angle",
    "initial_position",
    "stage_times",
]

G0 = 9.8  # m/s², as in the robot config; the trapezoid's mass is converted with it


def reference(
    cfg: ScenarioConfig, t: np.ndarray, robot: RobotConfig | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Desired positions and velocities, on the trajectory's clock ``reference.time_scale``·t.

    Parameters
    ----------
    cfg : ScenarioConfig
    t : (N,) ndarray, s

    Returns
    -------
    theta_des : (N, 2) ndarray, rad
    dtheta_des : (N, 2) ndarray, rad/s
    """
    ref = cfg.reference
    # the trajectory's own clock; ×1.0 is exact, so the default changes no bit
    t = np.asarray(t, float) * ref.time_scale
    th = np.zeros((t.size, 2))
    dth = np.zeros((t.size, 2))
    if ref.kind == "sine":
        for j, s in enumerate(ref.sine):
            A = np.deg2rad(s.amplitude_deg)
            phase = s.omega * t + s.chirp * t**2
            th[:, j] = A * np.sin(phase)
            dth[:, j] = A * np.cos(phase) * (s.omega + 2 * s.chirp * t)
    elif ref.kind == "table":
        th, dth = _table_reference(ref.table.samples, t)
    else:
        for j, s in enumerate(ref.step):
            th[:, j] = np.deg2rad(s.to_deg)
    if ref.time_scale != 1.0:
        dth = dth * ref.time_scale
    if robot is not None and ref.fit_to_limits is not None:
        th, dth = fit_reference(th, dth, robot, ref.fit_to_limits)
    if robot is not None and ref.clip_to_limits:
        th, dth = clip_reference(th, dth, robot)
    return th, dth


def fit_centre(robot: RobotConfig, n: int = 2) -> np.ndarray:
    """Where a fitted reference is centred, rad (n,): 0 for a joint whose position limits
    contain 0 (the thesis's trajectories are about 0), the middle of its range otherwise (a
    joint whose zero is outside its range, e.g. 10°…170°)."""
    out = np.zeros(n)
    for j, jt in enumerate(robot.joints[:n]):
        lo, hi = np.deg2rad(jt.limits.position_deg)
        if not lo <= 0.0 <= hi:
            out[j] = 0.5 * (lo + hi)
    return out


def starts_at_fit_centre(cfg: ScenarioConfig, robot: RobotConfig) -> bool:
    """The plant of ``cfg`` starts at a :func:`fit_centre` away from 0 (a fitted reference
    on a joint whose range does not contain 0, and no start pose of the scenario's own)."""
    return (
        cfg.reference.fit_to_limits is not None
        and cfg.initial_position_deg is None
        and bool(fit_centre(robot).any())
    )


def fit_reference(
    theta: np.ndarray, dtheta: np.ndarray, robot: RobotConfig, fraction: float
) -> tuple[np.ndarray, np.ndarray]:
    """Each joint's reference scaled down (never up) to reach at most ``fraction`` of its
    position limits (on the side it goes to) and of its velocity limit over these samples:
    the same trajectory shape on a head with a smaller range. A joint whose range does not
    contain 0 gets its reference about the range's middle instead (:func:`fit_centre`;
    :func:`initial_position` starts the plant there too)."""
    th, dth = theta.copy(), dtheta.copy()
    centre = fit_centre(robot, th.shape[1])
    for j, jt in enumerate(robot.joints[: th.shape[1]]):
        lo, hi = np.deg2rad(jt.limits.position_deg) - centre[j]
        bounds = [1.0]
        if th[:, j].max() > 0:
            bounds.append(fraction * max(hi, 0.0) / th[:, j].max())
        if th[:, j].min() < 0:
            bounds.append(fraction * max(-lo, 0.0) / -th[:, j].min())
        if np.abs(dth[:, j]).max() > 0:
            bounds.append(fraction * jt.limits.velocity / np.abs(dth[:, j]).max())
        scale = min(bounds)
        th[:, j] *= scale
        dth[:, j] *= scale
        if centre[j] != 0.0:  # not even + 0.0 where it is 0: −0.0 stays −0.0
            th[:, j] += centre[j]
    return th, dth


def _table_reference(samples, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A recorded trajectory at ``t``: a C¹ cubic through the samples (Hermite through their
    velocities when given, else PCHIP), its derivative as the velocity; the first and last
    poses held, at zero velocity, outside the table's time span."""
    from scipy.interpolate import CubicHermiteSpline, PchipInterpolator

    if samples is None:  # a csv: entry is read by tiago_ftc.config.loader.load_config
        raise ValueError("the reference table's samples were not loaded (load the scenario file)")
    ts = np.asarray(samples.t, float)
    q = np.deg2rad(np.column_stack([samples.theta1_deg, samples.theta2_deg]))
    if samples.dtheta1_deg_s is not None:
        v = np.deg2rad(np.column_stack([samples.dtheta1_deg_s, samples.dtheta2_deg_s]))
        spline = CubicHermiteSpline(ts, q, v, axis=0, extrapolate=False)
    else:
        spline = PchipInterpolator(ts, q, axis=0, extrapolate=False)
    inside = (t >= ts[0]) & (t <= ts[-1])
    th = np.where(t[:, None] < ts[0], q[0], q[-1])
    dth = np.zeros((t.size, 2))
    th[inside] = spline(t[inside])
    dth[inside] = spline.derivative()(t[inside])
    return th, dth


#: A reference exactly at a limit is allowed (the thesis's references touch them).
LIMIT_TOL = 1e-9


def clip_reference(
    theta: np.ndarray, dtheta: np.ndarray, robot: RobotConfig
) -> tuple[np.ndarray, np.ndarray]:
    """The reference held inside the position limits, its velocity zero where it is held."""
    lo = np.deg2rad([j.limits.position_deg[0] for j in robot.joints])
    hi = np.deg2rad([j.limits.position_deg[1] for j in robot.joints])
    th = np.clip(theta, lo, hi)
    held = (theta < lo) | (theta > hi)
    return th, np.where(held, 0.0, dtheta)


def reference_violation(cfg: ScenarioConfig, robot: RobotConfig, t: np.ndarray) -> dict | None:
    """The first sample where the reference leaves a position or velocity limit, or None.

    Returns
    -------
    dict or None
        ``joint``, ``kind`` (``position`` / ``velocity``), ``value`` (the first sample beyond),
        ``peak`` (the farthest the reference goes on that side), ``limit`` (deg or rad/s) and
        ``t_s``.
    """
    # a fitted reference is checked as fitted (a clipped one is not checked)
    th, dth = reference(cfg, t, robot if cfg.reference.fit_to_limits is not None else None)
    found = []
    for j, jt in enumerate(robot.joints[: th.shape[1]]):
        lo, hi = jt.limits.position_deg
        q = np.rad2deg(th[:, j])
        v = dth[:, j]
        vmax = jt.limits.velocity
        for kind, values, bad in (
            ("position", q, (q < lo - LIMIT_TOL) | (q > hi + LIMIT_TOL)),
            ("velocity", v, np.abs(v) > vmax + LIMIT_TOL),
        ):
            idx = np.flatnonzero(bad)
            if idx.size:
                k = int(idx[0])
                x = float(values[k])
                limit = vmax if kind == "velocity" else (lo if x < lo else hi)
                if kind == "position":  # the farthest on the side of the limit it passes
                    peak = float(values.min() if limit == lo else values.max())
                else:
                    peak = float(values[np.argmax(np.abs(values))])
                found.append(
                    {
                        "joint": jt.name,
                        "kind": kind,
                        "value": x,
                        "peak": peak,
                        "limit": float(limit),
                        "t_s": float(t[k]),
                    }
                )
    return min(found, key=lambda c: c["t_s"]) if found else None


def initial_position(cfg: ScenarioConfig, robot: RobotConfig | None = None) -> np.ndarray:
    """Plant start pose, rad: as configured, else 0 for sine trajectories, the step's origin for
    steps and the first sample's pose for a recorded trajectory; moved by :func:`fit_centre`
    when the reference is fitted to ``robot``'s limits."""
    if cfg.initial_position_deg is not None:
        return np.deg2rad(cfg.initial_position_deg)
    pose = np.deg2rad(start_pose_deg(cfg.reference))
    if robot is not None and cfg.reference.fit_to_limits is not None:
        centre = fit_centre(robot, len(pose))
        if centre.any():
            pose = pose + centre
    return pose


def _raised_cosine(x: np.ndarray) -> np.ndarray:
    """0 before the ramp, 1 after it, ½(1 − cos πx) on it; the cosine only where it is needed
    (a sweep evaluates it at every RK4 stage of every run; the ends are exact: cos 0 = 1 and
    cos π = −1 in floating point)."""
    x = np.asarray(x, float)
    out = (x >= 1.0).astype(float)
    ramp = (x > 0.0) & (x < 1.0)
    out[ramp] = 0.5 * (1.0 - np.cos(np.pi * x[ramp]))
    return out


def fault_magnitude(
    p: MagnitudeProfile, t: np.ndarray, g: float = G0, out: np.ndarray | None = None
) -> np.ndarray:
    """|F|(t), N (see :class:`MagnitudeProfile`).

    ``out`` (the shape of ``t``, possibly a strided view) receives the values and is returned:
    a sweep writes each run's magnitudes straight into its batch's input array.
    """
    t = np.asarray(t, float)
    if p.kind == "trapezoid" and t.ndim == 2 and t.shape[0] > 2:
        return _trapezoid_rows(p, t, g, out)
    if p.kind == "none":
        mag = np.zeros_like(t)
    elif p.kind == "table":
        ts, f = np.asarray(p.samples.t), np.asarray(p.samples.force)
        right = float(f[-1]) if p.after_end == "hold" else 0.0
        mag = np.interp(t, ts, f, left=0.0, right=right)
    elif p.kind == "trapezoid":
        mag = _trapezoid(p, t, g)
    else:
        # scenario2: slope·τ + amplitude·sinc(τ), τ = t − t_on ≥ 0 (sin(τ)/τ → 1 at τ = 0)
        tau = t - p.t_on
        mag = p.slope * tau + p.amplitude * np.sinc(tau / np.pi)
        mag = np.where(tau >= 0, mag, 0.0)
    if out is None:
        return mag
    out[...] = mag
    return out


def _trapezoid(p: MagnitudeProfile, t: np.ndarray, g: float) -> np.ndarray:
    F = p.mass * g if p.mass is not None else p.magnitude
    up = _raised_cosine((t - p.t_on) / p.rise) if p.rise > 0 else (t >= p.t_on).astype(float)
    if p.t_off is None:
        down = np.ones_like(t)
    elif p.fall > 0:
        down = 1.0 - _raised_cosine((t - p.t_off) / p.fall)
    else:
        down = (t < p.t_off).astype(float)
    return F * up * down


def _trapezoid_rows(
    p: MagnitudeProfile, t: np.ndarray, g: float, out: np.ndarray | None = None
) -> np.ndarray:
    """The trapezoid at the RK4 stage times (N, S), row by row where it matters.

    A row (one sample's stage times) that overlaps neither ramp has the value of its first
    stage at every stage, so only the rows that touch a ramp are evaluated in full: the same
    numbers as :func:`_trapezoid` on the whole array (a sweep builds this for every run).
    """
    first, last = t[:, 0], t[:, -1]
    touch = (last >= p.t_on) & (first <= p.t_on + p.rise)
    if p.t_off is not None:
        touch |= (last >= p.t_off) & (first <= p.t_off + p.fall)
    out = np.empty(t.shape) if out is None else out
    out[...] = _trapezoid(p, first, g)[:, None]
    rows = np.flatnonzero(touch)
    out[rows] = _trapezoid(p, t[rows], g)
    return out


def fault_orientation(p: OrientationProfile, t: np.ndarray) -> np.ndarray:
    """φ(t), rad."""
    t = np.asarray(t, float)
    return np.deg2rad(p.phi_deg + p.amplitude_deg * np.sin(p.omega * t))


def _table_angles(fault):
    """A table profile's own orientation samples (``phi_deg``), or None."""
    m = fault.magnitude
    return m.samples.phi_deg if m.kind == "table" and m.samples.phi_deg is not None else None


def constant_fault_angle(fault) -> float | None:
    """φ, rad, of a fault whose orientation does not vary in time; None if it does."""
    if _table_angles(fault) is not None or fault.orientation.amplitude_deg != 0.0:
        return None
    return float(np.deg2rad(fault.orientation.phi_deg + 0.0))


def fault_angle(fault, t: np.ndarray) -> np.ndarray:
    """φ(t), rad, of a fault: a table's ``phi_deg`` column when it has one, else the profile
    (a constant lean without evaluating its sine)."""
    t = np.asarray(t, float)
    phi0 = constant_fault_angle(fault)
    if phi0 is not None:
        return np.full(t.shape, phi0)
    table = _table_angles(fault)
    if table is not None:
        return np.deg2rad(np.interp(t, fault.magnitude.samples.t, table))
    return fault_orientation(fault.orientation, t)


def stage_times(t_k: np.ndarray, ts: float, substeps: int) -> np.ndarray:
    """RK4 stage times of every sample: (N, 2·substeps + 1), from t_k to t_k + ts in h/2 steps."""
    h = ts / substeps
    offs = np.arange(2 * substeps + 1) * (h / 2)
    return t_k[:, None] + offs[None, :]
