"""MX-64 servo model (thesis eq. 8.3): ``J θ̈ = K_τ*(i_set) − τ_CEMF − τ_fric``.

All quantities at the output shaft: current in mA, torque in N·m, velocity in rad/s.
"""

from __future__ import annotations

import numpy as np

from tiago_ftc.config.actuator import ActuatorConfig

__all__ = [
    "torque_from_current",
    "map_slope",
    "cemf_coefficient",
    "cemf_torque",
    "friction_torque",
    "quantize_current",
    "net_torque",
]


def torque_from_current(cfg: ActuatorConfig, current_mA) -> np.ndarray:
    """K_τ*(i): the polynomial current → torque map, saturated at ±torque_limit."""
    i = np.clip(np.asarray(current_mA, float), -cfg.current_limit_mA, cfg.current_limit_mA)
    return np.clip(np.polyval(cfg.torque_map, i), -cfg.torque_limit, cfg.torque_limit)


def map_slope(cfg: ActuatorConfig, current_mA) -> np.ndarray:
    """dK_τ*/di, N·m/mA."""
    return np.polyval(np.polyder(cfg.torque_map), np.asarray(current_mA, float))


def cemf_coefficient(cfg: ActuatorConfig) -> float:
    """Back-EMF damping at the output, N·m·s/rad (:attr:`ActuatorConfig.cemf_coefficient`)."""
    return cfg.cemf_coefficient


def cemf_torque(cfg: ActuatorConfig, velocity) -> np.ndarray:
    """τ_CEMF(θ̇), N·m."""
    return cemf_coefficient(cfg) * np.asarray(velocity, float)


def friction_torque(cfg: ActuatorConfig, velocity, load, joint: str) -> np.ndarray:
    """Smoothed Stribeck friction τ_fric(θ̇, load) (odd in θ̇, continuous)."""
    f = cfg.friction
    v = np.asarray(velocity, float)
    tc = f.coulomb(load, joint)
    level = tc + (f.static - tc) * np.exp(-((v / f.stribeck_velocity) ** 2))
    return np.tanh(v / f.smoothing_velocity) * level + f.viscous * v


def quantize_current(cfg: ActuatorConfig, current_mA) -> np.ndarray:
    """Round to the set-point resolution and clip to the current limit."""
    q = cfg.current_resolution_mA
    i = np.round(np.asarray(current_mA, float) / q) * q
    return np.clip(i, -cfg.current_limit_mA, cfg.current_limit_mA)


def net_torque(cfg: ActuatorConfig, current_mA, velocity, load, joint: str) -> np.ndarray:
    """``K_τ*(i) − τ_CEMF(θ̇) − τ_fric(θ̇, load)``: what accelerates the load (N·m)."""
    return (
        torque_from_current(cfg, current_mA)
        - cemf_torque(cfg, velocity)
        - friction_torque(cfg, velocity, load, joint)
    )
