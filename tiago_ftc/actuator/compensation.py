"""Torque compensation (thesis §8.3): desired torque → current set-point through the model."""

from __future__ import annotations

import numpy as np

from tiago_ftc.actuator.model import cemf_torque, friction_torque, quantize_current
from tiago_ftc.config.actuator import ActuatorConfig

__all__ = ["invert_torque_map", "current_for_torque", "linear_current"]


def invert_torque_map(cfg: ActuatorConfig, torque, newton_steps: int = 3) -> np.ndarray:
    """i with K_τ*(i) = τ (mA): interpolation in a 1 mA table of the (validated monotonic)
    polynomial, then Newton steps; torques beyond the map's range give the current limit."""
    tau = np.asarray(torque, float)
    grid, values = _table(cfg)
    i = np.interp(tau, values, grid)
    inside = (tau > values[0]) & (tau < values[-1])
    d = np.polyder(cfg.torque_map)
    for _ in range(newton_steps):
        step = (np.polyval(cfg.torque_map, i) - tau) / np.polyval(d, i)
        i = np.where(inside, np.clip(i - step, grid[0], grid[-1]), i)
    return i


_TABLES: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}


def _table(cfg: ActuatorConfig) -> tuple[np.ndarray, np.ndarray]:
    key = (tuple(cfg.torque_map), cfg.current_limit_mA)
    if key not in _TABLES:
        grid = np.linspace(
            -cfg.current_limit_mA, cfg.current_limit_mA, int(2 * cfg.current_limit_mA) + 1
        )
        _TABLES[key] = (grid, np.polyval(cfg.torque_map, grid))
    return _TABLES[key]


def current_for_torque(
    cfg: ActuatorConfig, torque, velocity, load, joint: str, quantize: bool = True
) -> np.ndarray:
    """Current set-point producing the net torque ``torque`` after CEMF and friction.

    ``i = K_τ*⁻¹(τ′ + τ_CEMF(θ̇) + τ_fric(θ̇, load))``, quantised to the set-point resolution.
    Inside the stiction band (|θ̇| ≲ v_ε) the friction term is what the smoothed model predicts;
    the real breakaway torque there is not compensated exactly.
    """
    need = (
        np.asarray(torque, float)
        + cemf_torque(cfg, velocity)
        + friction_torque(cfg, velocity, load, joint)
    )
    i = invert_torque_map(cfg, need)
    return quantize_current(cfg, i) if quantize else i


def linear_current(cfg: ActuatorConfig, torque, quantize: bool = True) -> np.ndarray:
    """The uncompensated set-point: τ′ divided by the datasheet-style linear constant
    (torque limit over current limit), with no friction or CEMF term."""
    k = cfg.torque_limit / cfg.current_limit_mA
    i = np.asarray(torque, float) / k
    return quantize_current(cfg, i) if quantize else i
