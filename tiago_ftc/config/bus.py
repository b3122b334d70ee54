"""Pydantic model of a Dynamixel bus file (``configs/bus/*.yaml``, docs/hardware.md)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, PositiveFloat, PositiveInt, model_validator

from tiago_ftc.config.models import StrictModel

__all__ = ["BusJoint", "SafetyConfig", "BusConfig"]


class BusJoint(StrictModel):
    """One servo of the head: its ID and how it is mounted."""

    name: str
    id: int = Field(ge=0, le=252, description="Dynamixel ID")
    direction: Literal[1, -1] = Field(1, description="+1: the servo turns with the joint")
    zero_offset: int = Field(
        2048, ge=0, le=4095, description="Present Position (counts) at the joint's 0 rad"
    )
    current_limit_mA: PositiveFloat = Field(
        2000.0, le=6521.76, description="written to Current Limit (38) at start-up, mA"
    )
    soft_limits_deg: tuple[float, float] = Field(
        description="the supervisor stops the run beyond these joint positions, deg"
    )

    @model_validator(mode="after")
    def _ordered(self) -> BusJoint:
        lo, hi = self.soft_limits_deg
        if not -180.0 < lo < hi < 180.0:
            raise ValueError(f"soft_limits_deg must be increasing within ±180, got {[lo, hi]}")
        return self


class SafetyConfig(StrictModel):
    """The supervisor's rules beyond the soft position limits (docs/hardware.md)."""

    velocity_limit: PositiveFloat = Field(4.0, description="|θ̇| beyond this stops, rad/s")
    current_margin: PositiveFloat = Field(
        1.2, description="|Present Current| beyond margin × current limit stops"
    )
    comm_failures: PositiveInt = Field(
        3, description="consecutive samples without a valid reading that stop the run"
    )
    retries: int = Field(2, ge=0, description="read attempts after a failed one, same sample")
    corrupt_window: PositiveInt = Field(50, description="samples of the corrupt-reply rate")
    corrupt_rate: float = Field(
        0.2, gt=0, le=1, description="corrupt replies per read over the window that stop"
    )
    stop_retries: PositiveInt = Field(5, description="attempts of each torque-off write")


class BusConfig(StrictModel):
    """A Dynamixel Protocol 2.0 bus with the head's two servos."""

    baudrate: PositiveInt = 1_000_000
    reply_timeout_ms: PositiveFloat = Field(
        3.0, description="wait for a status packet before a read counts as failed, ms"
    )
    startup_timeout_ms: PositiveFloat = Field(
        50.0,
        description="wait for a status packet during start-up, ms (not real-time: a slow "
        "adapter or device still answers, and no late reply is read as the next one's)",
    )
    return_delay_us: int | None = Field(
        0, ge=0, le=508, description="written to Return Delay Time (9) at start-up (None: kept)"
    )
    model_number: int = Field(311, description="expected Model Number (MX-64(2.0): 311)")
    allow_models: list[int] = Field(
        [], description="other model numbers accepted at start-up (same control table)"
    )
    joints: list[BusJoint] = Field(min_length=2, max_length=2)
    safety: SafetyConfig = SafetyConfig()
    identified: str = Field(
        "../actuator/mx64.yaml",
        description="the servo model the torque → current map inverts (relative to this file)",
    )
    friction_feedforward: bool = Field(
        True, description="add the identified back-EMF and friction at the estimated velocities"
    )
    feedforward_smoothing_velocity: PositiveFloat | None = Field(
        0.02,
        description="rad/s, v_ε of the feed-forward's smoothed sign (as a scenario's hardware "
        "chain; None: the identified servo's own)",
    )

    @model_validator(mode="after")
    def _distinct(self) -> BusConfig:
        ids = [j.id for j in self.joints]
        if len(set(ids)) != len(ids):
            raise ValueError(f"the joints need distinct IDs, got {ids}")
        return self
