"""Operating limits of a run: where and by how much it left them (SPEC §14).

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

__all__ = ["Excursion", "RunLimits", "run_limits", "TORQUE_SATURATION_RTOL"]

#: |τ| within this relative distance of the limit counts as saturated (the clip is exact).
TORQUE_SATURATION_RTOL = 1e-9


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
    ok : bool
        None of the four.
    position, velocity, torque, premises : Excursion
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    position_exceeded: bool
    velocity_exceeded: bool
    torque_saturated: bool
    ts_box_left: bool
    ok: bool
    position: Excursion
    velocity: Excursion
    torque: Excursion
    premises: Excursion

    def violations(self) -> list[str]:
        """One human sentence per violated limit (empty when ``ok``)."""
        out = []
        for flag, e, what, unit in (
            (self.position_exceeded, self.position, "position limit", " deg"),
            (self.velocity_exceeded, self.velocity, "velocity limit", " rad/s"),
            (self.torque_saturated, self.torque, "torque limit (saturated)", " N·m"),
            (self.ts_box_left, self.premises, "TS premise bound", ""),
        ):
            if not flag:
                continue
            by = f" by {abs(e.margin):.3g}{unit}" if e.margin < 0 else ""
            out.append(
                f"{e.channel} = {e.value:.4g}{unit} at t = {e.t_s:.2f} s, beyond the {what} "
                f"{e.limit:.4g}{unit}{by} ({100 * e.fraction:.1f} % of samples)"
            )
        return out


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
    outside = np.any(excess > 0, axis=1)
    first = np.flatnonzero(outside)
    return Excursion(
        exceeded=bool(outside.any()),
        channel=names[j],
        value=v,
        limit=limit,
        margin=float(margin),
        t_s=float(t[k]),
        first_t_s=float(t[first[0]]) if first.size else None,
        fraction=float(outside.mean()),
    )


def _magnitude(
    t: np.ndarray, values: np.ndarray, limit: np.ndarray, names: list[str], rtol: float = 0.0
) -> Excursion:
    """Worst ``|values| / limit`` over (N, k) columns; beyond means ``|v| ≥ limit·(1 − rtol)``."""
    ratio = np.abs(values) / limit
    k, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    beyond = ratio >= 1.0 - rtol if rtol else ratio > 1.0
    outside = np.any(beyond, axis=1)
    first = np.flatnonzero(outside)
    return Excursion(
        exceeded=bool(outside.any()),
        channel=names[j],
        value=float(values[k, j]),
        limit=float(limit[j]),
        margin=float(limit[j] - abs(values[k, j])),
        t_s=float(t[k]),
        first_t_s=float(t[first[0]]) if first.size else None,
        fraction=float(outside.mean()),
    )


def run_limits(
    data: pd.DataFrame,
    *,
    robot: RobotConfig,
    premise_values: np.ndarray,
    premise_lower: np.ndarray,
    premise_upper: np.ndarray,
) -> RunLimits:
    """Limit flags and worst values of one run.

    Parameters
    ----------
    data : pandas.DataFrame
        The run's log: ``t``, ``theta1``, ``theta2`` (rad), ``dtheta1``, ``dtheta2`` (rad/s),
        ``tau1``, ``tau2`` (applied torque, N·m).
    robot : RobotConfig
        Position and velocity limits per joint, and the torque limit.
    premise_values : (N, p) ndarray
        Premises evaluated on the *true* state of every sample.
    premise_lower, premise_upper : (p,) ndarray
        The bounds the synthesis used (the box where the TS model is exact).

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
        [f"z{i + 1}" for i in range(z.shape[1])],
    )
    flags = {
        "position_exceeded": pos.exceeded,
        "velocity_exceeded": vel.exceeded,
        "torque_saturated": tau.exceeded,
        "ts_box_left": prem.exceeded,
    }
    return RunLimits(
        **flags,
        ok=not any(flags.values()),
        position=pos,
        velocity=vel,
        torque=tau,
        premises=prem,
    )
