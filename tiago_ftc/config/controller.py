"""Pydantic models of controller YAML files (docs/simulation.md): law, observer, estimator, reference reading."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, NonNegativeFloat, PositiveFloat, model_validator

from tiago_ftc.config.models import StrictModel, SynthesisConfig
from tiago_ftc.errors import ConfigError

__all__ = ["PDGains", "ControllerConfig", "required_observers", "required_variants"]


class PDGains(StrictModel):
    """The robot's joint position loop (thesis Table 7.3), in Dynamixel register units.

    SI gains: ``Kp = P·kp_per_unit`` (N·m/rad), ``Kd = D·kd_per_unit`` (N·m·s/rad).
    """

    P: tuple[NonNegativeFloat, NonNegativeFloat] = (1.0, 5.0)
    I: tuple[NonNegativeFloat, NonNegativeFloat] = (0.0, 0.0)
    D: tuple[NonNegativeFloat, NonNegativeFloat] = (32.0, 34.0)
    kp_per_unit: PositiveFloat = 1.0 / 8.0
    kd_per_unit: PositiveFloat = 4.0 / 1000.0
    scale_to_robot: bool = Field(
        True,
        description="on a robot other than the thesis head, scale Kp and Kd by its joint "
        "inertias over the thesis head's: the same bandwidth and damping (docs/robots.md)",
    )

    @model_validator(mode="after")
    def _no_integral(self) -> PDGains:
        if any(self.I):
            raise ValueError(
                "the robot's loop is a PD (Table 7.3: I = 0); integral gains are not supported"
            )
        return self


class ControllerConfig(StrictModel):
    """A controller: law, observer, estimator and compensation (docs/simulation.md)."""

    name: str
    description: str = ""
    law: Literal["pdc", "pd"] = "pdc"
    variant: str | None = Field("weighted-bryson", description="synthesis variant of the PDC law")
    observer: Literal["ruio", "ruio-tilt", "ruio-literal", "ruio-rule-dependent", "pio", "none"] = (
        Field(
            "ruio",
            description="ruio: the RUIO-TS with the synthesis's fault_direction; ruio-<direction>: "
            "a given direction (docs/fidelity.md); pio: the TS PI observer; none: full state",
        )
    )
    estimator: Literal["reference", "pio", "oracle", "none"] = Field(
        "reference", description="oracle: the true fault torques (an upper bound, and for tests)"
    )
    compensate_gravity: bool = True
    compensate_fault: bool = True
    reference: Literal["trajectory", "pose"] = Field(
        "trajectory", description="trajectory: x − [θ̇_des, θ_des]; pose: x − [0, 0, θ_des]"
    )
    pd: PDGains | None = None
    estimator_lowpass_s: PositiveFloat | None = Field(
        None,
        description="time constant of a first-order low-pass on the fault estimate, s (against "
        "quantisation and velocity-register noise, docs/simulation.md); None: unfiltered",
    )
    thesis_counterpart: Literal["complete", "no-integral", "pid"] | None = Field(
        None,
        description="the column of the thesis's Tables 7.4-7.6 this controller is compared with "
        "(like for like only with reference: pose, docs/fidelity.md)",
    )
    observer_init: Literal["zero", "measured"] = Field(
        "zero",
        description="zero: ν = 0 (thesis, docs/simulation.md); measured: start at the measured state, θ̇1 = 0",
    )

    @model_validator(mode="after")
    def _consistent(self) -> ControllerConfig:
        if self.estimator == "pio" and self.observer != "pio":
            raise ValueError("estimator 'pio' needs observer 'pio'")
        if self.estimator == "reference" and self.observer == "none":
            raise ValueError("estimator 'reference' needs an observer (ruio or pio)")
        if self.compensate_fault and self.estimator == "none":
            raise ValueError("compensate_fault needs an estimator")
        if self.law == "pd" and self.pd is None:
            raise ValueError("law 'pd' needs the 'pd' gains")
        if self.law == "pdc" and not self.variant:
            raise ValueError("law 'pdc' needs a synthesis 'variant'")
        return self


def required_observers(synth: SynthesisConfig, controllers: list[ControllerConfig]) -> list[str]:
    """The observers the controllers need (``ruio`` is the config's fault direction), in
    order."""
    need = []
    for c in controllers:
        name = f"ruio-{synth.ruio.fault_direction}" if c.observer == "ruio" else c.observer
        if name != "none" and name not in need:
            need.append(name)
    return need


def required_variants(
    synth: SynthesisConfig, controllers: list[ControllerConfig], file: str | None = None
) -> list[str]:
    """PDC variants the controllers need, in order; a ConfigError if one is not configured.

    ``file``: the experiment or sweep that names the controllers, for the message.
    """
    need = []
    for c in controllers:
        if c.law == "pdc":
            if c.variant not in synth.variants:
                raise ConfigError(
                    f"controller {c.name!r} needs variant {c.variant!r}, which the synthesis "
                    f"config does not define (defined: {', '.join(synth.variants)})",
                    file=file,
                    key_path=f"{c.name}.variant",
                )
            if c.variant not in need:
                need.append(c.variant)
    return need
