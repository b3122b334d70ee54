"""Operating limits of a run: where and by how much it left them (docs/fidelity.md).

A run is judged against the robot's position and velocity limits (Table 3.3, or the robot file),
its torque limit, and the box in which the TS model is exact: the premises, evaluated on the true
state, inside their synthesis bounds. Pure: arrays in, a pydantic record out (it goes into the
run's sidecar).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict

from tiago_ftc.config.models import RobotConfig

__all__ = [
    "Excursion",
    "RunLimits",
    "run_limits",
    "limit_flags",
    "outside",
    "beyond",
    "TORQUE_SATURATION_RTOL",
    "TRACKING_TOLERANCE_DEG",
    "run_verdict",
    "LIMIT_CYCLE_RMS_DEG",
    "LIMIT_CYCLE_MIN_HZ",
]

#: |τ| within this relative distance of the limit counts as saturated (the clip is exact).
TORQUE_SATURATION_RTOL = 1e-9

#: A run beyond a position limit by at most this (deg) is within tracking error of it, not in
#: violation: the thesis's references run exactly to the 75°/45° limits, so any overshoot
#: passes them. 2° is the thesis's own complete scheme's worst RMS tracking error rounded up
#: (√3.35 deg², Table 7.6) (docs/evaluate.md).
TRACKING_TOLERANCE_DEG = 2.0

#: A run's tracking error oscillating by more than this RMS (deg) … (docs/fidelity.md)
LIMIT_CYCLE_RMS_DEG = 5.0
#: … at this frequency or faster (Hz) over its last stretch is a limit cycle, not tracking: the
#: thesis's references move at 0.016–0.03 Hz, so a lag follows them slowly; a loop that chatters
#: between its limits (a servo's stiction against a light head) crosses its mean many times.
LIMIT_CYCLE_MIN_HZ = 0.5


class Excursion(BaseModel):
    """The worst sample of one kind of limit.

    Attributes
    ----------
    exceeded : bool
        Some sample is beyond the limit.
    channel : str
        Column of the worst sample (``theta2``, ``dtheta1``, ``tau2``, ``z1`` …).
    value : float
        Its value (deg for positions; rad/s, N·m or the premise's unit otherwise).
    limit : float
        The bound it is compared with (the nearer one for two-sided limits).
    margin : float
        ``limit − value`` in the direction of the limit: negative when exceeded.
    t_s : float
        Time of the worst sample, s.
    first_t_s : float or None
        First sample beyond the limit, s.
    fraction : float
        Share of samples beyond the limit.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    exceeded: bool
    channel: str
    value: float
    limit: float
    margin: float
    t_s: float
    first_t_s: float | None
    fraction: float


class RunLimits(BaseModel):
    """The ``limits`` object of a run's sidecar.

    Attributes
    ----------
    position_exceeded, velocity_exceeded, torque_saturated, ts_box_left : bool
        Some sample beyond the limit (the position by any amount).
    position_violated : bool
        Some sample beyond a position limit by more than ``tolerance_deg``.
    reference_at_limit : bool
        The reference itself comes within ``tolerance_deg`` of a position limit (or passes it):
        then a position excursion is tracking error at the limit, reported as such.
    tolerance_deg : float
        The tracking tolerance of ``position_violated``, deg.
    stop_hit : bool
        The robot has joint stops and a joint went into one (beyond its limit plus the stops'
        margin): a limit event, whatever the tolerance.
    ok : bool
        No violation: position within its tolerance, velocity, torque and the TS box inside.
    position, velocity, torque, premises : Excursion
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    position_exceeded: bool
    velocity_exceeded: bool
    torque_saturated: bool
    ts_box_left: bool
    position_violated: bool
    reference_at_limit: bool
    tolerance_deg: float
    stop_hit: bool = False
    ok: bool
    position: Excursion
    velocity: Excursion
    torque: Excursion
    premises: Excursion

    def violations(self) -> list[str]:
        """One human sentence per limit left (empty when none is): the position also when only
        within its tolerance, said so."""
        out = []
        if self.position_exceeded:
            e = self.position
            note = (
                f", within the {self.tolerance_deg:g} deg tracking tolerance"
                if not self.position_violated
                else ""
            )
            ref = "; the reference runs to that limit" if self.reference_at_limit else ""
            stop = "; it hit the joint's stop" if self.stop_hit else ""
            out.append(f"{_beyond_text(e, 'position limit', ' deg')}{note}{ref}{stop}")
        if self.velocity_exceeded:
            out.append(_beyond_text(self.velocity, "velocity limit", " rad/s"))
        if self.torque_saturated:
            e = self.torque
            out.append(
                f"{e.channel} at its limit ±{abs(e.limit):.4g} N·m at t = {e.t_s:.2f} s "
                f"(saturated in {100 * e.fraction:.1f} % of samples)"
            )
        if self.ts_box_left:
            out.append(_beyond_text(self.premises, "TS premise bound", ""))
        return out


def _beyond_text(e: Excursion, what: str, unit: str) -> str:
    """``channel = value at t, above the upper … by …`` with the direction said."""
    if what == "velocity limit":
        side = f"beyond ±{abs(e.limit):.4g}{unit}"
    else:
        side = (
            f"above the upper {what} {e.limit:.4g}{unit}"
            if e.value > e.limit
            else f"below the lower {what} {e.limit:.4g}{unit}"
        )
    return (
        f"{e.channel} = {e.value:.4g}{unit} at t = {e.t_s:.2f} s, {side} by "
        f"{abs(e.margin):.3g}{unit} ({100 * e.fraction:.1f} % of samples)"
    )


def _outside(v: np.ndarray, lower, upper) -> np.ndarray:
    """Elementwise: outside ``[lower, upper]`` (NaN is not)."""
    return (v > upper) | (v < lower)


def _beyond(v: np.ndarray, limit, rtol: float = 0.0) -> np.ndarray:
    """Elementwise: ``|v| / limit > 1``, or ``≥ 1 − rtol`` with ``rtol`` (a clip that is exact)."""
    ratio = np.abs(v) / limit
    return ratio >= 1.0 - rtol if rtol else ratio > 1.0


def outside(values: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Samples of ``values`` (N, k) outside ``[lower, upper]`` (k,) in some column, (N,) bool
    (a NaN sample is not outside)."""
    return np.any(_outside(values, lower, upper), axis=1)


def beyond(values: np.ndarray, limit: np.ndarray, rtol: float = 0.0) -> np.ndarray:
    """Samples of ``values`` (N, k) beyond ``limit`` (k,) in magnitude in some column, (N,)
    bool."""
    return np.any(_beyond(values, limit, rtol), axis=1)


def _two_sided(
    t: np.ndarray, values: np.ndarray, lower: np.ndarray, upper: np.ndarray, names: list[str]
) -> Excursion:
    """Worst excursion of ``values`` (N, k) from ``[lower, upper]`` (k,), normalised per column."""
    span = np.where(upper > lower, upper - lower, 1.0)
    excess = np.maximum(values - upper, lower - values) / span  # > 0 outside
    k, j = np.unravel_index(int(np.argmax(excess)), excess.shape)
    v = float(values[k, j])
    near_upper = abs(upper[j] - v) <= abs(v - lower[j])
    limit = float(upper[j] if near_upper else lower[j])
    margin = limit - v if near_upper else v - limit
    out = outside(values, lower, upper)
    first = np.flatnonzero(out)
    return Excursion(
        exceeded=bool(out.any()),
        channel=names[j],
        value=v,
        limit=limit,
        margin=float(margin),
        t_s=float(t[k]),
        first_t_s=float(t[first[0]]) if first.size else None,
        fraction=float(out.mean()),
    )


def _magnitude(
    t: np.ndarray, values: np.ndarray, limit: np.ndarray, names: list[str], rtol: float = 0.0
) -> Excursion:
    """Worst ``|values| / limit`` over (N, k) columns; beyond means ``|v| ≥ limit·(1 − rtol)``."""
    ratio = np.abs(values) / limit
    k, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    out = beyond(values, limit, rtol)
    first = np.flatnonzero(out)
    return Excursion(
        exceeded=bool(out.any()),
        channel=names[j],
        value=float(values[k, j]),
        limit=float(limit[j]),
        margin=float(limit[j] - abs(values[k, j])),
        t_s=float(t[k]),
        first_t_s=float(t[first[0]]) if first.size else None,
        fraction=float(out.mean()),
    )


def run_limits(
    data: pd.DataFrame,
    *,
    robot: RobotConfig,
    premise_values: np.ndarray,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
    premise_names: tuple[str, ...] = (),
    tolerance_deg: float = TRACKING_TOLERANCE_DEG,
) -> RunLimits:
    """Limit flags and worst values of one run.

    Parameters
    ----------
    data : pandas.DataFrame
        The run's log: ``t``, ``theta1``, ``theta2`` (rad), ``dtheta1``, ``dtheta2`` (rad/s),
        ``tau1``, ``tau2`` (applied torque, N·m); ``theta1_des``, ``theta2_des`` (rad) when
        present make ``reference_at_limit``.
    robot : RobotConfig
        Position and velocity limits per joint, and the torque limit.
    premise_values : (N, p) ndarray
        Premises evaluated on the *true* state of every sample.
    premise_lower, premise_upper : (p,) ndarray
        The bounds the synthesis used (the box where the TS model is exact).
    premise_names : tuple of str, optional
        The premises' labels (``"zeta1 = 1/M11(theta2)"``), so that a report names the premise
        as the premise table does; ``z1``, ``z2`` … without.
    tolerance_deg : float
        Tracking tolerance of a position limit, deg (:data:`TRACKING_TOLERANCE_DEG`).

    Returns
    -------
    RunLimits
    """
    t = data["t"].to_numpy()
    joints = robot.joints
    q = np.rad2deg(data[["theta1", "theta2"]].to_numpy())
    lo = np.array([j.limits.position_deg[0] for j in joints])
    hi = np.array([j.limits.position_deg[1] for j in joints])
    pos = _two_sided(t, q, lo, hi, ["theta1", "theta2"])
    v_lim = np.array([j.limits.velocity for j in joints])
    vel = _magnitude(t, data[["dtheta1", "dtheta2"]].to_numpy(), v_lim, ["dtheta1", "dtheta2"])
    tau = _magnitude(
        t,
        data[["tau1", "tau2"]].to_numpy(),
        robot.torque_limits,
        ["tau1", "tau2"],
        rtol=TORQUE_SATURATION_RTOL,
    )
    z = np.asarray(premise_values, float).reshape(len(t), -1)
    prem = _two_sided(
        t,
        z,
        np.asarray(premise_lower, float),
        np.asarray(premise_upper, float),
        list(premise_names) or [f"z{i + 1}" for i in range(z.shape[1])],
    )
    excess = np.max(np.maximum(q - hi, lo - q), initial=-np.inf)
    ref_cols = ["theta1_des", "theta2_des"]
    at_limit = False
    if all(c in data for c in ref_cols):
        r = np.rad2deg(data[ref_cols].to_numpy())
        at_limit = bool(np.max(np.maximum(r - hi, lo - r), initial=-np.inf) >= -tolerance_deg)
    flags = {
        "position_exceeded": pos.exceeded,
        "velocity_exceeded": vel.exceeded,
        "torque_saturated": tau.exceeded,
        "ts_box_left": prem.exceeded,
    }
    violated = bool(excess > tolerance_deg)
    stops = robot.joint_stops
    stop_hit = stops is not None and bool(excess > stops.margin_deg)
    return RunLimits(
        **flags,
        position_violated=violated,
        stop_hit=stop_hit,
        reference_at_limit=at_limit,
        tolerance_deg=float(tolerance_deg),
        ok=not (violated or vel.exceeded or tau.exceeded or prem.exceeded),
        position=pos,
        velocity=vel,
        torque=tau,
        premises=prem,
    )


def limit_flags(
    theta,
    dtheta,
    tau,
    premise_values,
    *,
    robot: RobotConfig,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
    tolerance_deg: float = TRACKING_TOLERANCE_DEG,
) -> dict:
    """The flags of :func:`run_limits` alone (no worst values), for a sweep's rows.

    Parameters
    ----------
    theta, dtheta, tau : sequence of 2 (..., N) ndarrays
        Per joint: positions (rad), velocities (rad/s) and applied torques (N·m) of one run
        ``(N,)`` or of several ``(R, N)``.
    premise_values : sequence of p (..., N) ndarrays
        The premises of the true state.

    Returns
    -------
    dict
        ``position_exceeded``, ``position_violated`` (beyond by more than ``tolerance_deg``),
        ``velocity_exceeded``, ``torque_saturated``, ``ts_box_left``: bool, or (R,) bool arrays.
    """
    joints = robot.joints
    torque = np.asarray(robot.torque_limits, float)

    # Over the samples, by the extremes: a monotone map (rad2deg, |·|, division by a positive
    # limit) commutes with max and min, so "some sample beyond" is "the extreme beyond", bit for
    # bit as the elementwise test of run_limits, which a NaN sample never passes.
    def extremes(v):
        top, bottom = np.max(v, axis=-1), np.min(v, axis=-1)
        if np.isnan(top).any() or np.isnan(bottom).any():  # skip NaN samples, as the test does
            top, bottom = np.fmax.reduce(v, axis=-1), np.fmin.reduce(v, axis=-1)
        return top, bottom

    def out_of(v, lower, upper):
        top, bottom = extremes(v)
        return (top > upper) | (bottom < lower)

    def largest(v):
        top, bottom = extremes(v)
        return np.fmax(top, -bottom)

    pos, violated = [], []
    for j in range(2):
        top, bottom = extremes(theta[j])
        lower, upper = joints[j].limits.position_deg
        top_deg, bottom_deg = np.rad2deg(top), np.rad2deg(bottom)
        pos.append((top_deg > upper) | (bottom_deg < lower))
        violated.append((top_deg > upper + tolerance_deg) | (bottom_deg < lower - tolerance_deg))
    vel = [_beyond(largest(dtheta[j]), joints[j].limits.velocity) for j in range(2)]
    sat = [_beyond(largest(tau[j]), torque[j], TORQUE_SATURATION_RTOL) for j in range(2)]
    box = [
        out_of(z, zl, zh)
        for z, zl, zh in zip(premise_values, premise_lower, premise_upper, strict=True)
    ]
    shape = np.shape(theta[0])[:-1]
    flags = {
        name: np.logical_or.reduce(parts) if parts else np.zeros(shape, dtype=bool)
        for name, parts in (
            ("position_exceeded", pos),
            ("position_violated", violated),
            ("velocity_exceeded", vel),
            ("torque_saturated", sat),
            ("ts_box_left", box),
        )
    }
    return {k: bool(v) if v.ndim == 0 else v for k, v in flags.items()}


def run_verdict(data: pd.DataFrame, diverged: bool, window_s: float = 10.0) -> str:
    """``tracking``, ``limit-cycle`` or ``diverged`` (docs/fidelity.md, "Verdict").

    A run that did not diverge is a limit cycle when, over its last ``window_s`` seconds (its
    last quarter when shorter), the tracking error of a joint oscillates about its mean with an
    RMS above :data:`LIMIT_CYCLE_RMS_DEG` and at :data:`LIMIT_CYCLE_MIN_HZ` or faster (its
    crossings of the mean counted: two per period).

    Parameters
    ----------
    data : pandas.DataFrame
        ``t``, ``theta1``, ``theta2``, ``theta1_des``, ``theta2_des`` (rad).
    diverged : bool
    """
    if diverged:
        return "diverged"
    t = data["t"].to_numpy()
    if len(t) < 4:
        return "tracking"
    span = min(window_s, 0.25 * (t[-1] - t[0]))
    last = t >= t[-1] - span
    for j in (1, 2):
        e = np.rad2deg((data[f"theta{j}"] - data[f"theta{j}_des"]).to_numpy()[last])
        e = e[np.isfinite(e)]
        if len(e) < 4:
            continue
        osc = e - e.mean()
        crossings = int(np.count_nonzero(np.diff(np.signbit(osc))))
        rms = float(np.sqrt(np.mean(osc**2)))
        if rms > LIMIT_CYCLE_RMS_DEG and crossings >= 2 * LIMIT_CYCLE_MIN_HZ * span:
            return "limit-cycle"
    return "tracking"
