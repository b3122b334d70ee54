"""Synthetic identification data from a documented "true" actuator (seeded)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from tiago_ftc.actuator.compensation import invert_torque_map
from tiago_ftc.actuator.model import quantize_current, torque_from_current
from tiago_ftc.config.actuator import ActuatorConfig

__all__ = ["torque_samples", "onset_samples"]


def torque_samples(true: ActuatorConfig, n: int, noise_Nm: float, seed: int) -> pd.DataFrame:
    """``current_mA, torque_Nm``: random quantised set-points, measured torque with noise."""
    rng = np.random.default_rng(seed)
    i = quantize_current(true, rng.uniform(-true.current_limit_mA, true.current_limit_mA, n))
    tau = torque_from_current(true, i) + rng.normal(0.0, noise_Nm, n)
    return pd.DataFrame({"current_mA": i, "torque_Nm": tau})


def onset_samples(
    true: ActuatorConfig, loads: np.ndarray, joint: str, noise_mA: float, seed: int
) -> pd.DataFrame:
    """``load_torque_Nm, onset_current_mA``: the set-point at which the loaded joint starts to
    move, ``K_τ*(i) = load + τ_C(load)``, detected at the next set-point step."""
    rng = np.random.default_rng(seed)
    loads = np.asarray(loads, float)
    i = invert_torque_map(true, loads + true.friction.coulomb(loads, joint)) + rng.normal(
        0.0, noise_mA, loads.size
    )
    q = true.current_resolution_mA
    return pd.DataFrame({"load_torque_Nm": loads, "onset_current_mA": np.ceil(i / q) * q})
