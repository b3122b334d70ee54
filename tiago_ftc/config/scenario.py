"""Pydantic models of scenario YAML files (docs/simulation.md): references, fault profiles, noise, mismatch."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, PositiveInt, model_validator

from tiago_ftc.config.models import StrictModel
from tiago_ftc.config.servo import ActuatorConfig

__all__ = [
    "SineReference",
    "TableSamples",
    "StepReference",
    "ReferenceSamples",
    "TableReference",
    "ReferenceConfig",
    "start_pose_deg",
    "MagnitudeProfile",
    "OrientationProfile",
    "FaultConfig",
    "NoiseConfig",
    "MismatchConfig",
    "ScenarioConfig",
    "HardwareConfig",
]


class SineReference(StrictModel):
    """``θ_des(t) = A·sin(ω t + c t²)`` for one joint (thesis §7.3)."""

    amplitude_deg: float
    omega: float = Field(description="rad/s")
    chirp: float = Field(0.0, description="c in rad/s², the quadratic phase term")


class StepReference(StrictModel):
    """Constant set-point; the plant starts at ``from_deg`` (thesis §7.1 step tests)."""

    from_deg: float
    to_deg: float


class ReferenceSamples(StrictModel):
    """A recorded trajectory of both joints: samples ``t`` (s), positions (deg) and optionally
    velocities (deg/s) — what a trajectory planner hands the head."""

    t: list[float] = Field(min_length=2)
    theta1_deg: list[float]
    theta2_deg: list[float]
    dtheta1_deg_s: list[float] | None = None
    dtheta2_deg_s: list[float] | None = None

    @model_validator(mode="after")
    def _consistent(self) -> ReferenceSamples:
        if (self.dtheta1_deg_s is None) != (self.dtheta2_deg_s is None):
            raise ValueError("give the velocities of both joints (dtheta1_deg_s, dtheta2_deg_s)")
        _check_samples(self, ("theta1_deg", "theta2_deg", "dtheta1_deg_s", "dtheta2_deg_s"))
        return self


class TableReference(StrictModel):
    """A reference from a table (``csv:`` path relative to the scenario file, read into
    ``samples`` when the scenario is loaded, so the data are part of the run's hash).

    Between samples the positions follow a C¹ cubic: Hermite through the given velocities
    when the table has them, else shape-preserving (PCHIP: no overshoot between waypoints),
    whose derivative is the velocity reference. Before the first sample and after the last
    the reference holds that sample's pose at zero velocity. The plant starts at the first
    sample's pose unless ``initial_position_deg`` says otherwise.
    """

    csv: str | None = Field(
        None,
        description="CSV with columns t, theta1_deg, theta2_deg[, dtheta1_deg_s, dtheta2_deg_s]",
    )
    samples: ReferenceSamples | None = Field(None, description="the samples (from csv)")

    @model_validator(mode="after")
    def _given(self) -> TableReference:
        if self.samples is None and self.csv is None:
            raise ValueError("a table reference needs 'csv' (a file) or 'samples'")
        return self


class ReferenceConfig(StrictModel):
    """Reference trajectories of both joints."""

    kind: Literal["sine", "step", "table"] = "sine"
    sine: tuple[SineReference, SineReference] | None = None
    step: tuple[StepReference, StepReference] | None = None
    table: TableReference | None = None
    time_scale: PositiveFloat = Field(
        1.0,
        description="plays the trajectory faster (> 1) or slower (< 1): θ_des(t) = θ_ref(s·t), "
        "θ̇_des(t) = s·θ̇_ref(s·t) (a sweep's reference.time_scale: how fast can it track?)",
    )
    fit_to_limits: float | None = Field(
        None,
        gt=0.0,
        le=1.0,
        description="scale each joint's reference down so that it reaches at most this fraction "
        "of the robot's position and velocity limits (the thesis's trajectories on a smaller "
        "head; about the middle of a range that does not contain 0); None: as written",
    )
    clip_to_limits: bool = Field(
        False,
        description="clip the reference to the robot's position limits (and its velocity to "
        "zero there) instead of refusing a reference that leaves them (docs/robots.md)",
    )

    @model_validator(mode="after")
    def _present(self) -> ReferenceConfig:
        if getattr(self, self.kind) is None:
            what = "csv: a file, or samples" if self.kind == "table" else "two joints"
            raise ValueError(f"reference kind '{self.kind}' needs the '{self.kind}' entry ({what})")
        return self


def start_pose_deg(reference: ReferenceConfig | dict) -> list[float]:
    """Where the plant starts unless ``initial_position_deg`` says otherwise, deg: at rest at 0
    under sine references (docs/simulation.md), at the step's origin, at a recorded trajectory's first
    pose. ``reference`` is the model or its dict (a sweep's runs are dicts until validated).
    """

    def get(obj, key):
        return obj.get(key) if isinstance(obj, dict) else getattr(obj, key)

    kind = get(reference, "kind") or "sine"
    if kind == "step":
        return [float(get(s, "from_deg")) for s in get(reference, "step")]
    if kind == "table":
        table = get(reference, "table")
        samples = None if table is None else get(table, "samples")
        if samples is None:
            raise ValueError(
                "the reference table's samples were not loaded (load the scenario file)"
            )
        return [float(get(samples, "theta1_deg")[0]), float(get(samples, "theta2_deg")[0])]
    return [0.0, 0.0]


class TableSamples(StrictModel):
    """A recorded force profile: samples ``t`` (s), ``force`` (N) and optionally ``phi_deg``."""

    t: list[float] = Field(min_length=2)
    force: list[float]
    phi_deg: list[float] | None = None

    @model_validator(mode="after")
    def _consistent(self) -> TableSamples:
        _check_samples(self, ("force", "phi_deg"))
        return self


def _check_samples(table: StrictModel, columns: tuple[str, ...]) -> None:
    """``t`` finite and strictly increasing; every given column as long as ``t`` and finite."""
    n = len(table.t)
    for name in columns:
        v = getattr(table, name)
        if v is not None and len(v) != n:
            raise ValueError(f"'{name}' has {len(v)} samples, 't' has {n}")
    arr = np.asarray(table.t, float)
    if not np.all(np.isfinite(arr)) or not np.all(np.diff(arr) > 0):
        k = int(np.flatnonzero(~(np.diff(arr) > 0))[0]) + 1 if np.all(np.isfinite(arr)) else 0
        raise ValueError(f"'t' must be finite and strictly increasing (sample {k})")
    for name in columns:
        v = getattr(table, name)
        if v is not None and not np.all(np.isfinite(v)):
            raise ValueError(f"'{name}' has a value that is not finite")


class MagnitudeProfile(StrictModel):
    """Force magnitude |F|(t), N.

    ``none``: 0. ``trapezoid``: ``mass·g`` (or ``magnitude``) switched on at ``t_on`` with a
    raised-cosine rise of ``rise`` s and off at ``t_off`` with a fall of ``fall`` s.
    ``scenario2``: for t ≥ t_on, ``slope·(t − t_on) + amplitude·sin(t − t_on)/(t − t_on)``.
    ``table``: a recorded profile (``csv:`` path relative to the scenario file, read into
    ``samples`` when the scenario is loaded, so the data are part of the run's hash), linearly
    interpolated at the RK4 stage times; zero before its first sample, ``after_end`` after its
    last.
    """

    kind: Literal["none", "trapezoid", "scenario2", "table"] = "none"
    csv: str | None = Field(None, description="table: CSV with columns t, force[, phi_deg]")
    samples: TableSamples | None = Field(None, description="table: the samples (from csv)")
    after_end: Literal["zero", "hold"] = Field(
        "zero", description="table: the force after the last sample"
    )
    mass: NonNegativeFloat | None = Field(None, description="kg; |F| = mass·g")
    magnitude: NonNegativeFloat | None = Field(None, description="N; alternative to mass")
    t_on: NonNegativeFloat = 0.0
    t_off: float | None = None
    rise: NonNegativeFloat = 1.0
    fall: NonNegativeFloat = 1.0
    slope: float = 0.05
    amplitude: float = 3.0

    @model_validator(mode="after")
    def _consistent(self) -> MagnitudeProfile:
        if self.kind == "table" and self.samples is None and self.csv is None:
            raise ValueError("a table profile needs 'csv' (a file) or 'samples'")
        if self.kind == "trapezoid":
            if (self.mass is None) == (self.magnitude is None):
                raise ValueError("a trapezoid needs exactly one of 'mass' (kg) or 'magnitude' (N)")
            if self.t_off is not None and self.t_off < self.t_on + self.rise:
                raise ValueError(
                    f"t_off {self.t_off} is before the end of the rise ({self.t_on + self.rise})"
                )
        return self


class OrientationProfile(StrictModel):
    """Orientation φ(t) of the force about the fault axis: ``phi_deg + amplitude_deg·sin(ω t)``."""

    phi_deg: float = 0.0
    amplitude_deg: float = 0.0
    omega: float = 0.0


class PayloadConfig(StrictModel):
    """A load that is a body (docs/simulation.md, "MuJoCo plant"): put on the head at ``t_on``,
    welded to the fault link at its pose, taken off at ``t_off``. MuJoCo plant only."""

    shape: Literal["box", "cylinder"] = "box"
    mass: PositiveFloat = Field(description="kg")
    size: tuple[PositiveFloat, ...] = Field(
        description="m: a box's three edge lengths, a cylinder's radius and length"
    )
    pos: tuple[float, float, float] = Field(
        description="its centre in the fault link's frame (the tilt link's), m"
    )
    rpy_deg: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="orientation there")
    t_on: NonNegativeFloat = Field(
        description="s: put on (welded at its pose, at rest on the head)"
    )
    t_off: PositiveFloat | None = Field(None, description="s: taken off; None: stays")
    attach: Literal["weld", "rest"] = Field(
        "weld",
        description="weld: fixed to the link at its pose; rest: set on a support plate under "
        "it (fixed to the link, normal along the payload's own z), held by contact and "
        "friction only, so it may slide and fall off",
    )
    friction: PositiveFloat = Field(
        0.6, description="rest: Coulomb friction coefficient μ between payload and support"
    )
    drop_height: NonNegativeFloat = Field(
        0.0, description="rest: m above its resting pose it is let go at t_on (0: set down)"
    )
    support_size: tuple[PositiveFloat, PositiveFloat] | None = Field(
        None,
        description="rest: the support plate's edge lengths along the payload's x and y, m "
        "(None: 1.5 times the payload's footprint)",
    )

    @model_validator(mode="after")
    def _sizes(self) -> PayloadConfig:
        want = 3 if self.shape == "box" else 2
        if len(self.size) != want:
            raise ValueError(f"a {self.shape} has {want} sizes, got {len(self.size)}")
        if self.t_off is not None and self.t_off <= self.t_on:
            raise ValueError(f"t_off {self.t_off} is not after t_on {self.t_on}")
        if self.attach == "weld":
            # what differs from the defaults (a dumped and re-read scenario sets every field)
            given = [
                k
                for k in ("friction", "drop_height", "support_size")
                if getattr(self, k) != type(self).model_fields[k].default
            ]
            if given:
                raise ValueError(
                    f"{', '.join(sorted(given))} apply to attach: rest only (a welded load "
                    "neither slides nor drops)"
                )
        return self

    def footprint(self) -> tuple[float, float, float]:
        """Edge lengths along the payload's own x, y and z (a cylinder's diameter twice), m."""
        if self.shape == "box":
            return tuple(float(x) for x in self.size)
        return (2 * self.size[0], 2 * self.size[0], float(self.size[1]))


class PushConfig(StrictModel):
    """A hand pushing the head (docs/simulation.md, "MuJoCo plant"): a mocap body on a spring
    of stiffness ``stiffness`` pressing along ``direction`` on a point of the fault link. The
    hand follows where that point would be on the head's reference path and stands
    ``force(t)/stiffness`` further along ``direction``: it presses with ``force`` on a head
    that tracks, less on one that gives way (``stiffness`` times its error along
    ``direction``), and never pulls. MuJoCo plant only."""

    force: MagnitudeProfile = Field(description="the push's nominal force |F|(t), N")
    direction: tuple[float, float, float] = Field(
        description="push direction in the head's base (world) frame; normalised"
    )
    point: tuple[float, float, float] | None = Field(
        None, description="contact point in the fault link's frame, m (None: the fault point)"
    )
    stiffness: PositiveFloat = Field(500.0, description="N/m of the hand's spring")
    damping: NonNegativeFloat = Field(5.0, description="N·s/m of the hand's spring")

    @model_validator(mode="after")
    def _a_push(self) -> PushConfig:
        if not np.linalg.norm(self.direction) > 0:
            raise ValueError("direction must not be zero")
        if self.force.kind == "none":
            raise ValueError("a push needs a force profile (force.kind trapezoid, table …)")
        return self


class FaultConfig(StrictModel):
    """External force at COG2 (docs/model.md), and loads that are bodies (MuJoCo plant)."""

    magnitude: MagnitudeProfile = MagnitudeProfile()
    orientation: OrientationProfile = OrientationProfile()
    pushes: list[PushConfig] = Field(
        default_factory=list, description="hands pushing the head (plant.engine: mujoco)"
    )
    payloads: list[PayloadConfig] = Field(
        default_factory=list, description="bodies put on the head (plant.engine: mujoco)"
    )


class PlantConfig(StrictModel):
    """What simulates the head: the project's compiled CasADi plant, or MuJoCo."""

    engine: Literal["casadi", "mujoco"] = Field(
        "casadi",
        description="casadi: the compiled loop (the default); mujoco: a MuJoCo model of the same "
        "robot, 1 ms steps, payload bodies (docs/simulation.md)",
    )


class NoiseConfig(StrictModel):
    """Gaussian measurement noise on y = [θ̇2, θ1, θ2] (rad/s, rad, rad), seeded."""

    sigma: tuple[NonNegativeFloat, NonNegativeFloat, NonNegativeFloat] = (0.0, 0.0, 0.0)
    seed: int | None = Field(
        None, ge=0, description="fixes the noise stream; overrides --seed when set"
    )


class MismatchConfig(StrictModel):
    """Relative errors of the plant's parameters with respect to the model's (0 = none)."""

    m2: float = Field(0.0, gt=-1.0)
    L: float = Field(0.0, gt=-1.0)
    inertia: float = Field(
        0.0, gt=-1.0, description="common relative error of both inertia tensors"
    )


class HardwareConfig(StrictModel):
    """The hardware chain (docs/simulation.md), inside the compiled loop: sensors, latency and servo.

    Absent: the ideal loop of chapter 7. Dynamixel MX-64 values: 4096 counts per revolution
    (0.088°), Present Velocity in 0.229 rpm units (0.0240 rad/s), Goal Current in the servo
    file's resolution. With ``actuator`` the law's joint torque becomes a quantised current
    command, and the plant feels the true servo's torque map, back-EMF and friction.
    """

    encoder_counts_per_rev: PositiveInt | None = Field(
        None, description="position quantisation of θ1, θ2 (None: ideal positions)"
    )
    velocity: Literal["ideal", "register", "difference"] = Field(
        "ideal",
        description="measured θ̇2: ideal; register (quantised in velocity_unit_rpm); difference "
        "of quantised positions over one sample",
    )
    velocity_unit_rpm: PositiveFloat = Field(0.229, description="register unit, rpm (MX-64)")
    latency_samples: int = Field(
        0, ge=0, le=50, description="samples between the measurement and the applied torque"
    )
    actuator: ActuatorConfig | None = Field(
        None,
        description="the servo in the plant (a path to an actuator YAML, relative to the "
        "scenario, read in at load): current-command quantisation, torque map, back-EMF and "
        "Stribeck friction per joint (pan: constant Coulomb level, tilt: load-dependent)",
    )
    identified: ActuatorConfig | None = Field(
        None,
        description="the servo model the controller believes (path as for actuator); "
        "None: the controller knows the true servo",
    )
    compensate_actuator: bool = Field(
        True,
        description="the controller inverts the identified torque map (thesis §8.3); false: "
        "current = torque × current limit / torque limit (the datasheet's linear constant)",
    )
    friction_feedforward: bool = Field(
        True,
        description="with compensate_actuator: add the identified back-EMF and friction "
        "torques at the estimated velocities before inverting the map",
    )
    feedforward_smoothing_velocity: PositiveFloat | None = Field(
        0.02,
        description="rad/s, v_ε of the friction feed-forward's smoothed sign: at velocity "
        "estimates inside the stiction band a sharp sign flips the feed-forward on noise; "
        "None: the identified servo's own v_ε",
    )
    friction_scale: NonNegativeFloat = Field(
        1.0,
        description="scale of the plant servo's friction (a loop input: one compiled loop "
        "serves every value; a sweep dimension)",
    )
    friction_smoothing_velocity: PositiveFloat = Field(
        0.02,
        description="rad/s, v_ε of the smoothed sign(θ̇) of the plant's friction in the loop; "
        "the servo file's own v_ε (1 mrad/s) is too stiff for RK4 at 10 ms / substeps",
    )

    @property
    def position_quantum(self) -> float | None:
        """rad per count, or None."""
        if self.encoder_counts_per_rev is None:
            return None
        return 2.0 * np.pi / self.encoder_counts_per_rev

    @property
    def velocity_quantum(self) -> float:
        """rad/s per register unit."""
        return self.velocity_unit_rpm * 2.0 * np.pi / 60.0

    @model_validator(mode="after")
    def _servo_options(self) -> HardwareConfig:
        if self.actuator is None and self.identified is not None:
            raise ValueError("'identified' needs 'actuator' (the servo in the plant)")
        return self

    @property
    def believed_actuator(self) -> ActuatorConfig | None:
        """The servo model the controller uses (the identified one, else the true one)."""
        return self.identified if self.identified is not None else self.actuator

    @property
    def n_state(self) -> int:
        """Loop state it needs: the previous quantised positions and the torque delay line."""
        return (2 if self.velocity == "difference" else 0) + 2 * self.latency_samples


class ScenarioConfig(StrictModel):
    """One closed-loop experiment (docs/simulation.md)."""

    name: str
    description: str = ""
    duration: PositiveFloat = Field(60.0, description="s (the thesis does not state it)")
    reference: ReferenceConfig
    fault: FaultConfig = FaultConfig()
    noise: NoiseConfig = NoiseConfig()
    mismatch: MismatchConfig = MismatchConfig()
    initial_velocity: tuple[float, float] = Field((0.0, 0.0), description="rad/s")
    initial_position_deg: tuple[float, float] | None = Field(
        None, description="deg; default 0 for trajectories, the step origin for steps"
    )
    hardware: HardwareConfig | None = Field(
        None,
        description="sensor quantisation, velocity measurement and latency (docs/simulation.md)",
    )
    substeps: PositiveInt = Field(
        6, description="RK4 sub-steps per 10 ms sample (6: one-step error < 1e-9 rad)"
    )
    controllers: list[str] = Field(
        default_factory=lambda: ["complete", "complete-pio", "no-integral", "pid"],
        description="what '--controller all' means for this scenario",
    )
    plant: PlantConfig = PlantConfig()

    @model_validator(mode="after")
    def _payloads_need_mujoco(self) -> ScenarioConfig:
        if self.fault.pushes and self.plant.engine != "mujoco":
            raise ValueError(
                "fault.pushes are a hand on a spring: they need plant: {engine: mujoco} (a "
                "point force on the compiled plant is fault.magnitude)"
            )
        if self.fault.payloads and self.plant.engine != "mujoco":
            raise ValueError(
                "fault.payloads are bodies: they need plant: {engine: mujoco} (the compiled "
                "plant models a fault as a force)"
            )
        if self.plant.engine == "mujoco" and self.hardware is not None:
            raise ValueError(
                "the MuJoCo plant runs the ideal loop: drop hardware, or use engine: casadi"
            )
        return self
