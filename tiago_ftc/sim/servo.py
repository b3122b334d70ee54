"""The MX-64 servo inside the compiled loop (docs/simulation.md): symbolic twins of :mod:`tiago_ftc.actuator`.

Two halves, one per side of the cable:

* the **controller side** turns the law's joint torque into a Goal Current: through the
  identified model (inverse torque map, with back-EMF and friction feed-forward at the estimated
  velocities, thesis §8.3) or through the datasheet's linear constant; then the set-point is
  quantised to the register's resolution and clipped to the current limit;
* the **plant side** turns the held current into the torque that reaches the joint at every
  RK4 stage: the true torque map, minus back-EMF, minus Stribeck friction (pan: constant
  Coulomb level; tilt: a polynomial of the gravity load), scaled by a loop input so that one
  compiled loop serves a friction sweep.

Every expression mirrors a NumPy function of :mod:`tiago_ftc.actuator.model` /
:mod:`tiago_ftc.actuator.compensation`; the tests compare them on grids.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from tiago_ftc.config.servo import ActuatorConfig

__all__ = [
    "JOINTS",
    "polyval",
    "torque_from_current",
    "friction_torque",
    "invert_torque_map",
    "quantize_current",
    "current_command",
    "net_torque",
    "stiffness_substeps",
    "max_stable_friction_scale",
]

#: Disposition of each head joint's servo (joint 0 pans, joint 1 tilts).
JOINTS = ("pan", "tilt")

#: Newton steps of the inverse map from the linear initial guess (converged to < 1e-9 mA on
#: the shipped maps; the tests check it against the NumPy inversion).
NEWTON_STEPS = 8


def polyval(coeffs, x):
    """Horner evaluation, ``numpy.polyval`` order."""
    acc = 0.0 * x + float(coeffs[0])
    for c in coeffs[1:]:
        acc = acc * x + float(c)
    return acc


def torque_from_current(cfg: ActuatorConfig, current_mA):
    """K_τ*(i) with the current clipped to ±limit and the torque to ±torque_limit, N·m."""
    i = ca.fmin(ca.fmax(current_mA, -cfg.current_limit_mA), cfg.current_limit_mA)
    tau = polyval(cfg.torque_map, i)
    return ca.fmin(ca.fmax(tau, -cfg.torque_limit), cfg.torque_limit)


def friction_torque(
    cfg: ActuatorConfig, velocity, load, joint: str, smoothing_velocity: float | None = None
):
    """Smoothed Stribeck friction τ_fric(θ̇, load), N·m (odd in θ̇).

    ``smoothing_velocity`` overrides the servo file's v_ε (the loop's plant uses a larger one:
    see :func:`stiffness_substeps`).
    """
    f = cfg.friction
    if joint == "pan":
        tc = f.coulomb_pan
    else:
        lo, hi = f.coulomb_tilt_range
        tc = polyval(f.coulomb_tilt, ca.fmin(ca.fmax(ca.fabs(load), lo), hi))
    level = tc + (f.static - tc) * ca.exp(-((velocity / f.stribeck_velocity) ** 2))
    v_eps = f.smoothing_velocity if smoothing_velocity is None else smoothing_velocity
    return ca.tanh(velocity / v_eps) * level + f.viscous * velocity


def invert_torque_map(cfg: ActuatorConfig, torque):
    """i with K_τ*(i) = τ, mA: Newton from the linear guess, clipped to ±current limit.

    The map is validated strictly increasing on the range, so the clipped iteration stays
    inside it; torques beyond the map's range give the current limit (as the NumPy inverse).
    """
    lim = cfg.current_limit_mA
    d = np.polyder(cfg.torque_map)
    k_lin = float(np.polyval(cfg.torque_map, lim) - np.polyval(cfg.torque_map, -lim)) / (2 * lim)
    i = ca.fmin(ca.fmax(torque / k_lin, -lim), lim)
    for _ in range(NEWTON_STEPS):
        i = ca.fmin(ca.fmax(i - (polyval(cfg.torque_map, i) - torque) / polyval(d, i), -lim), lim)
    return i


def quantize_current(cfg: ActuatorConfig, current_mA):
    """Round to the set-point resolution (half up), clip to ±current limit, mA."""
    q = cfg.current_resolution_mA
    i = ca.floor(current_mA / q + 0.5) * q
    return ca.fmin(ca.fmax(i, -cfg.current_limit_mA), cfg.current_limit_mA)


def current_command(
    cfg: ActuatorConfig,
    torque,
    velocity,
    load,
    *,
    compensate: bool,
    feedforward: bool,
    smoothing_velocity: float | None = None,
):
    """Goal Current of both joints for the joint torques ``torque`` (2,), mA (quantised).

    Parameters
    ----------
    cfg : ActuatorConfig
        The servo the controller believes.
    torque : (2,) SX
        Desired joint torques, N·m.
    velocity : (2,) SX
        The controller's velocity estimates, rad/s.
    load : (2,) SX
        Estimated gravity load of each joint, N·m (for the tilt's Coulomb level).
    compensate : bool
        Invert the torque map (else: the datasheet's linear constant).
    feedforward : bool
        With ``compensate``: add back-EMF and friction at the estimated velocities.
    smoothing_velocity : float, optional
        v_ε of the feed-forward's smoothed sign, rad/s (None: the servo file's own).
    """
    out = []
    for j, joint in enumerate(JOINTS):
        need = torque[j]
        if compensate:
            if feedforward:
                need = (
                    need
                    + cfg.cemf_coefficient * velocity[j]
                    + friction_torque(cfg, velocity[j], load[j], joint, smoothing_velocity)
                )
            i = invert_torque_map(cfg, need)
        else:
            i = need * (cfg.current_limit_mA / cfg.torque_limit)
        out.append(quantize_current(cfg, i))
    return ca.vertcat(*out)


def net_torque(cfg: ActuatorConfig, current_mA, velocity, load, scale, smoothing_velocity: float):
    """Torque reaching both joints: ``K_τ*(i) − τ_CEMF(θ̇) − scale·τ_fric(θ̇, load)``, N·m."""
    b = cfg.cemf_coefficient
    return ca.vertcat(
        *[
            torque_from_current(cfg, current_mA[j])
            - b * velocity[j]
            - scale * friction_torque(cfg, velocity[j], load[j], joint, smoothing_velocity)
            for j, joint in enumerate(JOINTS)
        ]
    )


#: RK4's stability limit on the negative real axis, |h·λ| < 2.785.
_RK4_REAL_LIMIT = 2.78


def stiffness_substeps(
    cfg: ActuatorConfig, smoothing_velocity: float, inertia_min: float, ts: float
) -> int:
    """Fewest RK4 sub-steps per sample that keep the nominal friction's steepest slope stable.

    Near θ̇ = 0 the smoothed friction acts as a damper of slope τ_S/v_ε (+ back-EMF); RK4 is
    stable on the real axis for h·slope/J < 2.78. A margin of 2 is kept, so that friction
    scales up to about 2 (see :func:`max_stable_friction_scale`) stay integrable.
    """
    slope = cfg.friction.static / smoothing_velocity + cfg.cemf_coefficient + cfg.friction.viscous
    h_max = _RK4_REAL_LIMIT * inertia_min / slope / 2.0
    return int(np.ceil(ts / h_max))


def max_stable_friction_scale(
    cfg: ActuatorConfig, smoothing_velocity: float, inertia_min: float, ts: float, substeps: int
) -> float:
    """Largest friction scale a loop with ``substeps`` RK4 sub-steps integrates stably (no margin)."""
    h = ts / substeps
    room = _RK4_REAL_LIMIT * inertia_min / h - cfg.cemf_coefficient - cfg.friction.viscous
    return max(room, 0.0) / (cfg.friction.static / smoothing_velocity)
