"""Pydantic model of a Dynamixel-style current-controlled servo (docs/actuator.md, thesis ch. 8).

Separate from :mod:`tiago_ftc.config.actuator` (the bench) so that scenarios can carry a servo
in their hardware chain (docs/simulation.md) without an import cycle.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, model_validator

from tiago_ftc.config.models import StrictModel

__all__ = ["FrictionConfig", "ActuatorConfig"]


class FrictionConfig(StrictModel):
    """Stribeck friction at the output shaft.

    ``τ_f(v) = sgn(v)·[τ_C + (τ_S − τ_C)·exp(−(v/v_s)²)] + b·v`` with ``sgn`` smoothed by
    ``tanh(v/v_ε)``; τ_C is constant for the pan joint and a polynomial of the gravity load
    for the tilt joint.
    """

    static: NonNegativeFloat = Field(0.2, description="stiction τ_S, N·m (thesis §8.2)")
    coulomb_pan: NonNegativeFloat = Field(description="τ_C of the pan disposition, N·m")
    coulomb_tilt: list[float] = Field(
        description="τ_C(load) polynomial, numpy.polyval order, load in N·m"
    )
    coulomb_tilt_range: tuple[float, float] = Field(
        (0.0, 1.3), description="load range of the tilt fit, N·m"
    )
    stribeck_velocity: PositiveFloat = Field(0.05, description="v_s, rad/s")
    viscous: NonNegativeFloat = Field(0.0, description="b, N·m·s/rad (neglected by default)")
    smoothing_velocity: PositiveFloat = Field(1e-3, description="v_ε of the smoothed sign, rad/s")

    def coulomb(self, load: np.ndarray | float, joint: str) -> np.ndarray:
        """τ_C for a joint disposition and gravity load |τ_g| (N·m)."""
        if joint == "pan":
            return np.full_like(np.asarray(load, float), self.coulomb_pan)
        lo, hi = self.coulomb_tilt_range
        return np.polyval(self.coulomb_tilt, np.clip(np.abs(load), lo, hi))


class ActuatorConfig(StrictModel):
    """Servo parameters (output side)."""

    name: str
    torque_map: list[float] = Field(
        min_length=2, description="K_τ*(i): current in mA → torque in N·m, polyval order"
    )
    current_limit_mA: PositiveFloat = Field(description="largest current set-point, mA")
    current_resolution_mA: PositiveFloat = Field(4.5, description="set-point quantum, mA (MX-64)")
    torque_limit: PositiveFloat = Field(3.0, description="N·m")
    resistance: PositiveFloat = Field(12.4, description="winding resistance R, Ω")
    gear_ratio: PositiveFloat = Field(200.0)
    rotor_inertia: PositiveFloat = Field(description="rotor inertia reflected to the output, kg·m²")
    friction: FrictionConfig

    @property
    def cemf_coefficient(self) -> float:
        """Back-EMF damping at the output, N·m·s/rad.

        With K_ω* = 1/K_τ* (SI motor constants are equal) the back-EMF voltage K_ω·ω drives a
        current K_ω·ω/R against the set-point, i.e. a torque K_τ²·ω/R; K_τ is taken as the map's
        slope at full current (its linear region), in N·m/A.
        """
        k = float(np.polyval(np.polyder(self.torque_map), self.current_limit_mA)) * 1e3
        return k * k / self.resistance

    @model_validator(mode="after")
    def _monotonic(self) -> ActuatorConfig:
        i = np.linspace(-self.current_limit_mA, self.current_limit_mA, 2001)
        if np.any(np.polyval(np.polyder(self.torque_map), i) <= 0):
            raise ValueError(
                "torque_map must be strictly increasing over ±current_limit_mA (invertible)"
            )
        return self
