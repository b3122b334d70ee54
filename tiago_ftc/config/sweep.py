"""Pydantic model of a robustness sweep (``experiments/robustness.yaml``)."""

from __future__ import annotations

import copy
from typing import Literal

from pydantic import Field, PositiveFloat, PositiveInt, field_validator, model_validator

from tiago_ftc.config.models import StrictModel
from tiago_ftc.config.scenario import start_pose_deg

__all__ = ["Distribution", "SweepConfig", "DIMENSIONS", "apply_parameters"]

#: Dimensions a sweep may vary, with their unit and meaning.
DIMENSIONS: dict[str, str] = {
    "fault.mass": "kg — mass on COG2 (trapezoid magnitude m·g)",
    "fault.magnitude": "N — trapezoid force magnitude",
    "fault.t_on": "s — fault onset (the fault keeps its duration)",
    "fault.duration": "s — time from onset to the start of the fall",
    "fault.phi_deg": "deg — constant orientation of the force about the fault axis",
    "noise.dtheta2": "rad/s — σ of the tilt-velocity measurement noise",
    "noise.theta1": "rad — σ of the pan-angle measurement noise",
    "noise.theta2": "rad — σ of the tilt-angle measurement noise",
    "noise.position": "rad — σ of both angle channels",
    "mismatch.m2": "relative error of the tilt link's mass in the plant",
    "mismatch.L": "relative error of the COG2 distance L in the plant",
    "mismatch.inertia": "relative error of both inertia tensors in the plant",
    "initial.theta1_deg": "deg — initial pan angle",
    "initial.theta2_deg": "deg — initial tilt angle",
    "initial.dtheta1": "rad/s — initial pan velocity",
    "initial.dtheta2": "rad/s — initial tilt velocity",
    "hardware.latency_samples": "samples — latency between measurement and torque (rounded)",
    "hardware.encoder_counts_per_rev": "counts per revolution of the encoders (rounded; 0 = ideal)",
    "hardware.friction_scale": "scale of the plant servo's friction (needs hardware.actuator)",
    "reference.time_scale": "× — plays the reference faster (> 1) or slower (< 1)",
    "payload.mass": "kg — mass of the scenario's first payload body (MuJoCo plant)",
    "payload.x": "m — shift of the first payload along the fault link's x (from its pose)",
    "payload.y": "m — shift of the first payload along the fault link's y",
    "payload.z": "m — shift of the first payload along the fault link's z",
    "payload.friction": "μ — friction of the first payload on its support (attach: rest)",
}


class Distribution(StrictModel):
    """How one dimension varies: a random draw per run, or a grid (cartesian product)."""

    dist: Literal["uniform", "normal", "choice", "grid"]
    low: float | None = None
    high: float | None = None
    mean: float | None = None
    std: float | None = None
    values: list[float] | None = None

    @model_validator(mode="after")
    def _complete(self) -> Distribution:
        if self.dist == "uniform":
            if self.low is None or self.high is None:
                raise ValueError("uniform needs 'low' and 'high'")
            if not self.low < self.high:
                raise ValueError(f"empty range: low {self.low} must be below high {self.high}")
        elif self.dist == "normal":
            if self.mean is None or self.std is None:
                raise ValueError("normal needs 'mean' and 'std'")
            if self.std <= 0:
                raise ValueError(f"std must be positive, got {self.std}")
        elif not self.values:
            raise ValueError(f"{self.dist} needs a non-empty 'values' list")
        return self


class SweepConfig(StrictModel):
    """A Monte-Carlo / grid robustness campaign over one base scenario."""

    name: str
    description: str = ""
    scenario: str = Field(description="base scenario name or path")
    controllers: list[str] = Field(min_length=1)
    robot: str = Field(
        "tiago_head",
        description="robot YAML or URDF: a path from this file, or a shipped robot by name",
    )
    synthesis: str = Field(
        "thesis", description="synthesis YAML: a path from this file, or a shipped config by name"
    )
    runs: PositiveInt = Field(description="random draws (per grid point when grids are present)")
    seed: int = Field(
        0, ge=0, description="root of numpy.random.SeedSequence; every run spawns its own stream"
    )
    shard_size: PositiveInt = Field(50, description="runs per shard file")
    format: Literal["csv", "parquet"] = Field(
        "csv",
        description="shard, summary and saved-trace files: csv, or parquet (typed columns, one "
        "dataset for pandas/DuckDB/Polars)",
    )
    duration: PositiveFloat | None = Field(None, description="s; overrides the scenario's")
    failure_mse_deg2: PositiveFloat = Field(
        10.0, description="a run fails when a joint's MSE exceeds this"
    )
    dimensions: dict[str, Distribution] = Field(min_length=1)
    heatmap: tuple[str, str] | None = None
    worst: PositiveInt = Field(3, description="worst cases kept per controller")

    @field_validator("dimensions")
    @classmethod
    def _known(cls, v: dict[str, Distribution]) -> dict[str, Distribution]:
        unknown = sorted(set(v) - set(DIMENSIONS))
        if unknown:
            raise ValueError(
                f"unknown dimension(s) {', '.join(unknown)}; valid: {', '.join(DIMENSIONS)}"
            )
        if "fault.mass" in v and "fault.magnitude" in v:
            raise ValueError("vary either fault.mass or fault.magnitude, not both")
        return v

    @model_validator(mode="after")
    def _heatmap_dims(self) -> SweepConfig:
        if self.heatmap is not None:
            missing = [d for d in self.heatmap if d not in self.dimensions]
            if missing:
                raise ValueError(f"heatmap dimension(s) {', '.join(missing)} are not swept")
        return self


def _check_fault_dimensions(mag: dict, params: dict[str, float]) -> None:
    """Refuse a fault dimension that would do nothing to the base scenario's force profile, or
    silently replace it: a sweep over it would report the effect of a parameter that never
    changed (a table's onset, a table's own orientation column) or of another scenario."""
    base = mag["kind"]
    sized = "fault.mass" in params or "fault.magnitude" in params
    kind = "trapezoid" if sized else base
    for key in params:
        if key in ("fault.mass", "fault.magnitude") and base not in ("none", "trapezoid"):
            raise ValueError(
                f"{key} would replace the base scenario's {base!r} force profile by a "
                "trapezoid; sweep a scenario whose fault is a trapezoid (or none)"
            )
        if key == "fault.t_on" and kind not in ("trapezoid", "scenario2"):
            raise ValueError(
                f"fault.t_on has no effect on a {kind!r} force profile (a trapezoid's or "
                "Scenario II's onset); "
                + ("sweep fault.mass or fault.magnitude too" if kind == "none" else "use one")
            )
        if key == "fault.duration" and kind != "trapezoid":
            raise ValueError(f"fault.duration is a trapezoid's; the base profile is {kind!r}")
        if key == "fault.phi_deg" and kind == "table" and (mag.get("samples") or {}).get("phi_deg"):
            raise ValueError(
                "fault.phi_deg has no effect: the base scenario's table gives the orientation "
                "(its phi_deg column)"
            )


def _apply_payload(fault: dict, key: str, v: float) -> None:
    """One payload dimension on the (copied) fault of a run: the first payload's."""
    loads = fault.get("payloads") or []
    if not loads:
        raise ValueError(f"{key} needs a base scenario with a payload body (fault.payloads)")
    first = dict(loads[0])
    what = key.split(".", 1)[1]
    if what == "mass":
        if not v > 0.0:
            raise ValueError(f"payload.mass must be positive, got {v:g}")
        first["mass"] = v
    elif what == "friction":
        if first.get("attach", "weld") != "rest":
            raise ValueError("payload.friction has no effect on a welded payload (attach: rest)")
        if not v > 0.0:
            raise ValueError(f"payload.friction must be positive, got {v:g}")
        first["friction"] = v
    else:
        pos = list(first["pos"])
        pos["xyz".index(what)] += v
        first["pos"] = pos
    fault["payloads"] = [first, *loads[1:]]


def apply_parameters(
    base: dict, params: dict[str, float], noise_seed: int, duration: float | None
) -> dict:
    """A scenario dict with one run's sampled parameters applied (see ``DIMENSIONS``).

    ``base`` is left as it is. Only the parts a parameter may change are copied; the rest (a
    recorded reference's or force's samples: thousands of values) is shared with ``base``, so
    the result must not be modified below its top level.
    """
    s = dict(base)
    s["fault"] = copy.deepcopy({k: v for k, v in base["fault"].items() if k != "magnitude"})
    s["fault"]["magnitude"] = dict(base["fault"]["magnitude"])
    s["reference"] = dict(base["reference"])
    for key in ("noise", "mismatch"):
        s[key] = copy.deepcopy(base[key])
    mag = s["fault"]["magnitude"]
    _check_fault_dimensions(mag, params)
    fault_len = (mag["t_off"] - mag["t_on"]) if mag.get("t_off") is not None else None
    sigma = list(s["noise"]["sigma"])
    init_pos = list(s.get("initial_position_deg") or start_pose_deg(s["reference"]))
    init_vel = list(s["initial_velocity"])
    for key, v in params.items():
        if key in ("fault.mass", "fault.magnitude"):
            mag.update({"kind": "trapezoid", "mass": None, "magnitude": None})
            mag["mass" if key == "fault.mass" else "magnitude"] = float(v)
        elif key == "fault.t_on":
            mag["t_on"] = float(v)
        elif key == "fault.duration":
            fault_len = float(v)
        elif key == "fault.phi_deg":
            s["fault"]["orientation"]["phi_deg"] = float(v)
        elif key == "noise.dtheta2":
            sigma[0] = float(v)
        elif key == "noise.theta1":
            sigma[1] = float(v)
        elif key == "noise.theta2":
            sigma[2] = float(v)
        elif key == "noise.position":
            sigma[1] = sigma[2] = float(v)
        elif key.startswith("mismatch."):
            s["mismatch"][key.split(".", 1)[1]] = float(v)
        elif key == "initial.theta1_deg":
            init_pos[0] = float(v)
        elif key == "initial.theta2_deg":
            init_pos[1] = float(v)
        elif key == "initial.dtheta1":
            init_vel[0] = float(v)
        elif key == "initial.dtheta2":
            init_vel[1] = float(v)
        elif key == "reference.time_scale":
            if s["reference"]["kind"] == "step":
                raise ValueError("reference.time_scale has no effect on a step reference")
            if not float(v) > 0.0:
                raise ValueError(f"reference.time_scale must be positive, got {float(v):g}")
            s["reference"]["time_scale"] = float(v)
        elif key == "hardware.friction_scale":
            # A loop input: the same compiled loop serves every value.
            hw = dict(s.get("hardware") or {})
            if hw.get("actuator") is None:
                raise ValueError("hardware.friction_scale needs a scenario with hardware.actuator")
            hw["friction_scale"] = max(float(v), 0.0)
            s["hardware"] = hw
        elif key.startswith("payload."):
            _apply_payload(s["fault"], key, float(v))
        elif key.startswith("hardware."):
            # Structural: the loop is rebuilt (and compiled once) per distinct value.
            hw = dict(s.get("hardware") or {})
            n = int(round(float(v)))
            if key == "hardware.encoder_counts_per_rev":
                hw["encoder_counts_per_rev"] = n if n > 0 else None
            else:
                hw["latency_samples"] = max(n, 0)
            s["hardware"] = hw
        else:  # validated by SweepConfig; kept as a guard for direct callers
            raise ValueError(f"unknown dimension {key!r}")
    if fault_len is not None and mag["kind"] == "trapezoid":
        mag["t_off"] = mag["t_on"] + fault_len
    s["noise"]["sigma"] = sigma
    s["noise"]["seed"] = int(noise_seed)
    s["initial_position_deg"] = init_pos
    s["initial_velocity"] = init_vel
    if duration is not None:
        s["duration"] = float(duration)
    return s
