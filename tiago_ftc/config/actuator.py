"""Pydantic model of a Dynamixel-style current-controlled servo (docs/actuator.md, thesis ch. 8)."""

from __future__ import annotations

from pydantic import Field, NonNegativeFloat, PositiveFloat

from tiago_ftc.config.models import StrictModel
from tiago_ftc.config.scenario import SineReference
from tiago_ftc.config.servo import ActuatorConfig, FrictionConfig

__all__ = ["FrictionConfig", "ActuatorConfig", "BenchConfig"]


class BenchConfig(StrictModel):
    """The single-joint test bench of thesis §8.4."""

    mass: PositiveFloat = Field(0.5, description="pendulum mass, kg")
    distance: PositiveFloat | None = Field(
        None, description="m; None = m2·L/mass (the head's gravity torque)"
    )
    duration: PositiveFloat = Field(60.0, description="s")
    ts: PositiveFloat = Field(0.01, description="controller sample time, s")
    substeps: int = Field(20, ge=1, description="plant sub-steps per sample (friction is stiff)")
    velocity_noise: NonNegativeFloat = Field(0.01, description="σ of the measured velocity, rad/s")
    position_noise: NonNegativeFloat = Field(0.0, description="σ of the measured angle, rad")
    seed: int = 0
    settle_time: NonNegativeFloat = Field(
        5.0, description="s excluded from the tracking band check"
    )
    band_deg: PositiveFloat = Field(
        2.0, description="± tracking band, deg (thesis: ±2° chattering on hardware)"
    )
    reference: SineReference = Field(
        SineReference(amplitude_deg=45.0, omega=0.2, chirp=-6.6e-3),
        description="the joint's reference; default the thesis's θ2 chirp (docs/simulation.md)",
    )
