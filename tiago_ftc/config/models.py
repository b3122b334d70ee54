"""Pydantic v2 models of every YAML file the project reads.

Every model forbids unknown keys, so a typo is an error instead of a silently ignored value.
Angles are given in degrees in YAML (the keys say so) and converted by the consumers.
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    NonNegativeFloat,
    PositiveFloat,
    Tag,
    field_validator,
    model_validator,
)

__all__ = [
    "StrictModel",
    "DHRow",
    "JointFrame",
    "Inertia",
    "Link",
    "JointLimits",
    "Joint",
    "FaultPoint",
    "RobotConfig",
    "Weights",
    "Region",
    "DiskRegion",
    "AutoStrip",
    "THESIS_JOINT_INERTIA",
    "AutoDisk",
    "StripSetting",
    "DiskSetting",
    "SolverOptions",
    "PDCVariant",
    "RUIOConfig",
    "RUIO_DIRECTIONS",
    "PIObserverConfig",
    "SynthesisConfig",
    "InertiaAllowance",
    "with_inertia_allowance",
]


class StrictModel(BaseModel):
    """Base: unknown keys are errors, instances are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True)


# --------------------------------------------------------------------------- robot


class DHRow(StrictModel):
    """One modified-DH row (Craig): ``T = RotX(alpha) TransX(a) RotZ(theta + offset) TransZ(d)``."""

    alpha_deg: float = Field(description="link twist alpha_{i-1}, deg")
    a: float = Field(description="link length a_{i-1}, m")
    d: float = Field(description="link offset d_i, m")
    theta_offset_deg: float = Field(0.0, description="constant added to the joint angle, deg")


class JointFrame(StrictModel):
    """A URDF joint frame: ``T_parent→child = Trans(xyz)·RPY(rpy)·Rot(axis, q)`` (docs/robots.md)."""

    xyz: tuple[float, float, float] = Field((0.0, 0.0, 0.0), description="origin, m")
    rpy: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="fixed-axis roll, pitch, yaw of the origin, rad"
    )
    axis: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.0), description="rotation axis in the joint (child) frame, normalised"
    )

    @field_validator("axis")
    @classmethod
    def _unit(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        n = float(np.linalg.norm(v))
        if n < 1e-12:
            raise ValueError("the joint axis must not be zero")
        return tuple(float(c) / n for c in v)  # type: ignore[return-value]


class Inertia(StrictModel):
    """Inertia tensor about the link's centre of gravity, in the link frame, kg·m²."""

    ixx: float
    iyy: float
    izz: float
    ixy: float = 0.0
    ixz: float = 0.0
    iyz: float = 0.0

    @model_validator(mode="after")
    def _physical(self) -> Inertia:
        # Positive semi-definite: a point mass (zero tensor about its COM, as simplified URDFs
        # give) is a body; whether the joints then move any inertia is checked on M(q).
        eig = np.linalg.eigvalsh(self.matrix())
        if eig.min() < -1e-12 * max(1.0, float(np.abs(eig).max())):
            raise ValueError(
                f"inertia tensor must be positive semi-definite (smallest eigenvalue {eig.min():.3g})"
            )
        # A physical body also satisfies the triangle inequality of its principal moments.
        e = np.sort(eig)
        if e[0] + e[1] < e[2] * (1 - 1e-9) - 1e-12:  # 1e-12 kg·m²: rounding of a zero tensor
            raise ValueError(
                "principal moments violate the triangle inequality I1 + I2 >= I3 "
                f"({e[0]:.3g} + {e[1]:.3g} < {e[2]:.3g})"
            )
        return self

    def matrix(self) -> np.ndarray:
        """The 3×3 tensor as an ndarray."""
        return np.array(
            [
                [self.ixx, self.ixy, self.ixz],
                [self.ixy, self.iyy, self.iyz],
                [self.ixz, self.iyz, self.izz],
            ]
        )


class Link(StrictModel):
    """Rigid link carried by a joint (a URDF body with its fixed children lumped in)."""

    name: str
    mass: NonNegativeFloat = Field(description="kg (0: a massless frame)")
    com: tuple[float, float, float] = Field(
        (0.0, 0.0, 0.0), description="centre of gravity in the link frame, m"
    )
    inertia: Inertia | None = Field(
        None, description="about the COG, link frame; required unless the link is massless"
    )

    @model_validator(mode="after")
    def _inertia_with_mass(self) -> Link:
        if self.mass > 0 and self.inertia is None:
            raise ValueError("a link with mass needs an inertia tensor")
        return self

    def inertia_matrix(self) -> np.ndarray:
        """3×3 inertia about the COG (zeros for a massless link)."""
        return np.zeros((3, 3)) if self.inertia is None else self.inertia.matrix()


class JointLimits(StrictModel):
    """Operating box of one joint (thesis Table 3.3)."""

    position_deg: tuple[float, float]
    velocity: PositiveFloat = Field(description="|dtheta| limit, rad/s")

    @field_validator("position_deg")
    @classmethod
    def _ordered(cls, v: tuple[float, float]) -> tuple[float, float]:
        if v[0] >= v[1]:
            raise ValueError(f"lower limit {v[0]} must be below upper limit {v[1]}")
        return v


class Joint(StrictModel):
    """A revolute joint: its frame (a DH row or a URDF frame), the link it carries, its limits."""

    name: str
    dh: DHRow | None = None
    frame: JointFrame | None = None
    link: Link
    limits: JointLimits

    @model_validator(mode="after")
    def _one_frame(self) -> Joint:
        if (self.dh is None) == (self.frame is None):
            raise ValueError("give exactly one of 'dh' (modified DH row) and 'frame' (URDF frame)")
        return self


class FaultPoint(StrictModel):
    """Where the external force acts: a point on a link (default the last link's COG)."""

    link: int = Field(-1, description="index into joints (Python convention, -1 = last)")
    point: tuple[float, float, float] | Literal["com"] = "com"


class JointStops(StrictModel):
    """The joints' mechanical stops: a stiff, damped spring beyond each position limit
    (docs/simulation.md, "Joint stops"). Per joint, ``k = ω² m`` and ``c = 2 ζ ω m`` with m
    the joint's smallest inertia over its range, so every head's stop has the same dynamics;
    the stop pushes, never pulls (its torque is clipped to point back into the range)."""

    margin_deg: NonNegativeFloat = Field(
        0.0, description="where the stop begins beyond each position limit, deg"
    )
    omega: PositiveFloat = Field(
        200.0, description="natural frequency of the stop on the joint's inertia, rad/s"
    )
    damping_ratio: NonNegativeFloat = Field(0.7, description="ζ of the stop")


class RobotConfig(StrictModel):
    """A serial revolute chain (the TIAGo head by default)."""

    name: str
    gravity: tuple[float, float, float] = Field(description="gravity in the base frame, m/s²")
    joints: list[Joint] = Field(min_length=1)
    torque_limit: PositiveFloat | tuple[PositiveFloat, PositiveFloat] = Field(
        description="actuator torque saturation, N·m (one value, or one per joint)"
    )
    fault_point: FaultPoint = FaultPoint()
    fault_axis: Literal["x", "y"] = Field(
        "x", description="base axis about which the fault orientation phi leans the force"
    )

    source: str | None = Field(
        None, description="where the robot came from (a URDF path and its head joints)"
    )
    joint_stops: JointStops | None = Field(
        default_factory=JointStops,
        description="the joints' mechanical stops at the position limits; null: none (the "
        "thesis's own simulation has none: its PID reaches 89° on a 45° joint)",
    )
    servo: str | None = Field(
        None,
        description="the servo model its joints are driven by (a shipped actuator such as "
        "mx64_true, docs/actuator.md): a scenario with a hardware.actuator needs one; None: the "
        "robot has no servo model, and no servo is put on it silently",
    )

    @property
    def torque_limits(self) -> np.ndarray:
        """Per-joint torque limits, N·m (n,)."""
        t = self.torque_limit
        return np.full(len(self.joints), float(t)) if isinstance(t, int | float) else np.array(t)

    @model_validator(mode="after")
    def _fault_link_exists(self) -> RobotConfig:
        n = len(self.joints)
        if not -n <= self.fault_point.link < n:
            raise ValueError(f"fault_point.link {self.fault_point.link} is not a joint index")
        return self


# --------------------------------------------------------------------------- synthesis


class Weights(StrictModel):
    """Bryson weights of docs/synthesis.md (thesis Table 7.1): Q_ii = rho_i / e_i**exponent."""

    e_integral_deg: tuple[PositiveFloat, PositiveFloat] = (150.0, 105.0)
    e_velocity: tuple[PositiveFloat, PositiveFloat] = (3.0, 3.0)
    e_position_deg: tuple[PositiveFloat, PositiveFloat] = (75.0, 60.0)
    e_torque: tuple[PositiveFloat, PositiveFloat] = (1.0, 1.0)
    e_input: tuple[PositiveFloat, PositiveFloat] = (1.0, 1.0)
    rho_integral: PositiveFloat = 1e-6
    rho_velocity: PositiveFloat = 0.999
    rho_position: PositiveFloat = 0.01
    rho_torque: PositiveFloat = 0.05
    rho_input: PositiveFloat = 0.05
    exponent: PositiveFloat = 2.0


class Region(StrictModel):
    """Vertical strip beta < Re(z) < alpha of the discrete z-plane (docs/synthesis.md)."""

    alpha: float = 0.993
    beta: float = 0.9

    @property
    def target(self) -> Region:
        """The strip itself (an automatic setting's :attr:`AutoStrip.target` is its first try)."""
        return self

    def describe(self) -> str:
        """``β < Re z < α``, for tables and reports."""
        return f"strip {self.beta:g} < Re z < {self.alpha:g}"

    @model_validator(mode="after")
    def _ordered(self) -> Region:
        if not -1.0 < self.beta < self.alpha <= 1.0:
            raise ValueError(
                f"need -1 < beta < alpha <= 1, got beta={self.beta}, alpha={self.alpha}"
            )
        return self


class DiskRegion(StrictModel):
    """Disk |z - sigma| < r of the discrete z-plane."""

    sigma: float
    r: PositiveFloat

    def describe(self) -> str:
        """``D(σ, r)``, for tables and reports."""
        return f"disk D({self.sigma:g}, {self.r:g})"

    @model_validator(mode="after")
    def _inside_unit_circle(self) -> DiskRegion:
        if abs(self.sigma) + self.r > 1.0 + 1e-12:
            raise ValueError("the disk must lie inside the unit circle: |sigma| + r <= 1")
        return self


#: The thesis head's joint inertias, kg·m²: M11 at the middle of its range over the tilt limits,
#: and M22 (``HeadDynamics.joint_inertias`` of ``configs/robot/tiago_head.yaml``; tested). The
#: thesis's PD gains and strip are tuned for them.
THESIS_JOINT_INERTIA = (0.00798153, 0.00948024)


class AutoStrip(StrictModel):
    """``region: auto``: the tightest strip that verifies, found by bisection on β.

    The target ``beta_max`` (the thesis's 0.9) is tried first; when it is certified infeasible
    β is bisected down towards ``beta_min`` until the bracket is narrower than ``tol``. Every
    step is either verified or certified infeasible (or recorded as a numerical failure), and
    the chosen strip and the steps are stored with the synthesis (docs/synthesis.md).
    """

    mode: Literal["auto"] = "auto"
    alpha: float = Field(0.993, description="upper bound of the strip, kept fixed")
    beta_max: float = Field(0.9, description="the tightest β tried (first), the target")
    beta_min: float = Field(-0.5, description="the loosest β tried")
    tol: PositiveFloat = Field(0.01, description="width of the final bracket on β")
    stiffness_of: tuple[PositiveFloat, PositiveFloat] | None = Field(
        None,
        description="joint inertias (kg·m²) whose closed-loop stiffness a lighter head keeps: "
        "the target becomes 1 − (1 − beta_max)·√(max_j I_j / M_jj) when that is looser "
        "(None: beta_max as it is)",
    )
    conditions: list[Literal["quadratic", "nonquadratic"]] = Field(
        ["quadratic"],
        min_length=1,
        description="condition sets tried in order of conservatism on a variant of "
        "conditions: quadratic when the previous one misses the target: the next searches "
        "only for a tighter strip, and the variant is designed with the set that reached the "
        "tightest (docs/synthesis.md)",
    )

    @property
    def target(self) -> Region:
        """The tightest strip, tried first (before any head's inertia is known)."""
        return Region(alpha=self.alpha, beta=self.beta_max)

    def target_for(self, inertias: np.ndarray) -> float:
        """The β tried first on a head with joint inertias ``inertias`` (kg·m², (2,)).

        A strip bounds how fast the poles may be; with the same pole speeds a head k times
        lighter is k times softer against the same load (stiffness M·ω²). So a lighter head's
        target is widened to the pole speed ω·√k that keeps the reference's stiffness:
        ``1 − β`` scales by √k (k the largest ratio over the joints); a heavier head keeps
        ``beta_max``.
        """
        if self.stiffness_of is None:
            return self.beta_max
        k = float(np.max(np.asarray(self.stiffness_of) / np.asarray(inertias)))
        if k <= 1.0:
            return self.beta_max
        return max(self.beta_min + self.tol, round(1.0 - (1.0 - self.beta_max) * np.sqrt(k), 4))

    def describe(self) -> str:
        """For tables and reports (the chosen strip is in the synthesis summary)."""
        return (
            f"strip auto (the tightest verified, beta <= {self.beta_max:g}) < Re z < {self.alpha:g}"
        )

    @model_validator(mode="after")
    def _ordered(self) -> AutoStrip:
        if not -1.0 < self.beta_min < self.beta_max < self.alpha <= 1.0:
            raise ValueError(
                "need -1 < beta_min < beta_max < alpha <= 1, got "
                f"beta_min={self.beta_min}, beta_max={self.beta_max}, alpha={self.alpha}"
            )
        return self


class AutoDisk(StrictModel):
    """An observer's ``region: auto``: the smallest disk radius around ``sigma`` that verifies.

    ``r_min`` (the target) is tried first, then r is bisected up towards ``r_max`` (default: the
    largest disk inside the unit circle, 1 − |σ| − 0.005).
    """

    mode: Literal["auto"] = "auto"
    sigma: float = Field(0.4, description="centre of the disk, kept fixed")
    r_min: PositiveFloat = Field(0.35, description="the tightest radius tried (first)")
    r_max: PositiveFloat | None = Field(None, description="the loosest radius tried")
    tol: PositiveFloat = Field(0.005, description="width of the final bracket on r")

    def describe(self) -> str:
        """For tables and reports (the chosen disk is in the synthesis summary)."""
        return f"disk auto D({self.sigma:g}, the smallest verified r >= {self.r_min:g})"

    @model_validator(mode="after")
    def _inside_unit_circle(self) -> AutoDisk:
        if not self.r_min < self.radius_max <= 1.0 - abs(self.sigma) + 1e-12:
            raise ValueError(
                f"need r_min < r_max <= 1 - |sigma| = {1 - abs(self.sigma):g}, got "
                f"r_min={self.r_min}, r_max={self.radius_max}"
            )
        return self

    @property
    def radius_max(self) -> float:
        """``r_max``, or the largest disk inside the unit circle with a 0.005 margin."""
        return self.r_max if self.r_max is not None else 1.0 - abs(self.sigma) - 0.005


def _auto_region(v: object) -> object:
    # ``region: auto`` is the automatic region with its defaults
    return {"mode": "auto"} if v == "auto" else v


def _region_kind(v: object) -> str:
    # a mapping with ``mode`` (or a model with one) is an automatic region, any other a fixed
    # one: an error then speaks of the region the user meant
    mode = v.get("mode") if isinstance(v, dict) else getattr(v, "mode", None)
    return "auto" if mode is not None else "fixed"


#: A PDC strip: fixed ``{alpha, beta}`` or ``auto`` (:class:`AutoStrip`).
StripSetting = Annotated[
    Annotated[Region, Tag("fixed")] | Annotated[AutoStrip, Tag("auto")],
    Discriminator(_region_kind),
    BeforeValidator(_auto_region),
]
#: An observer disk: fixed ``{sigma, r}`` or ``auto`` (:class:`AutoDisk`).
DiskSetting = Annotated[
    Annotated[DiskRegion, Tag("fixed")] | Annotated[AutoDisk, Tag("auto")],
    Discriminator(_region_kind),
    BeforeValidator(_auto_region),
]


class SolverOptions(StrictModel):
    """Conic solver used by cvxpy and its tolerances."""

    name: Literal["CLARABEL", "SCS"] = "CLARABEL"
    eps: PositiveFloat = Field(1e-6, description="strict LMIs are imposed as >= eps*I")
    cost_scale: Literal["dare", "region-dare"] = Field(
        "region-dare",
        description="normalisation of an LQR cost for the solver: 1/λmax of vertex 1's DARE "
        "solution ('dare', the thesis head's), or of the DARE whose poles are kept inside the "
        "strip's α ('region-dare'), aiming at γ = 0.1 (docs/synthesis.md)",
    )
    merge_premises: bool = Field(
        False,
        description="solve a PDC design first with the premises of small effect merged into "
        "perturbations (fewer rules, gains not scheduled on them), kept only if every full "
        "vertex passes the NumPy check; else the full problem (docs/synthesis.md)",
    )
    options: dict[str, float | int | bool] = Field(default_factory=dict)


class Envelope(StrictModel):
    """Operating limits imposed by the synthesis over an invariant ellipsoid (docs/synthesis.md).

    The ellipsoid ``{ξ : ξᵀ Y⁻¹ ξ ≤ 1}`` of the design's own Lyapunov matrix must contain the
    initial error of a position step (``step_deg``, per joint); since it is invariant, every
    later state of the TS closed loop stays inside it, and the velocity and input bounds are
    imposed on the whole ellipsoid (Boyd et al. 1994, §7.2.3; Kothare et al. 1996). With an
    LQR tuning the cost becomes the bound γ on the cost of that step.
    """

    step_deg: tuple[float, float] = Field(
        description="position error at the start of the step, per joint, deg"
    )
    velocity_rad_s: PositiveFloat | None = Field(
        None, description="bound on |θ̇j| over the ellipsoid, rad/s"
    )
    input_Nm: PositiveFloat | None = Field(
        None, description="bound on |u_f,j| (hence on |τj|) over the ellipsoid, N·m"
    )

    @model_validator(mode="after")
    def _a_step(self) -> Envelope:
        if not any(self.step_deg):
            raise ValueError("step_deg must not be zero on both joints")
        return self


class PDCVariant(StrictModel):
    """One PDC tuning (docs/synthesis.md), optionally with operating limits (:class:`Envelope`)."""

    tuning: Literal["stable", "identity", "bryson", "weighted-bryson"]
    integral: bool = True
    integral_convention: Literal["sample", "time"] | None = Field(
        None,
        description="this variant's integral state: sample (eq. 4.10 as printed, κ = 1) or time "
        "(κ = ts); None = the synthesis's 'integral'",
    )
    strip: bool = True
    envelope: Envelope | None = None
    conditions: Literal["quadratic", "nonquadratic"] = Field(
        "quadratic",
        description="quadratic: one common Lyapunov matrix and the PDC law (the thesis's); "
        "nonquadratic: a fuzzy Lyapunov function V = ξᵀP(z)⁻¹ξ over the lyapunov_premises and "
        "the non-PDC law u = −F(z)P(z)⁻¹ξ, its membership double sum relaxed as in Tuan et al. "
        "2001 (docs/synthesis.md)",
    )
    ts_form: Literal["standard", "descriptor"] = Field(
        "standard",
        description="the TS form the LMIs are posed on: standard (x⁺ = A(z)x + B(z)u, the "
        "thesis's) or descriptor (E(z)x⁺ = A(z)x + Bu, the mass matrix kept on the left: fewer "
        "rules, double sums relaxed as Tuan et al. 2001; docs/synthesis.md)",
    )
    lyapunov_premises: list[str] | None = Field(
        None,
        min_length=1,
        max_length=3,
        description="premises (keys z1, z2, …) P(z) depends on, with conditions: nonquadratic; "
        "None: the one premise whose vertices differ most",
    )
    objective: Literal["gamma", "centre"] = Field(
        "gamma",
        description=(
            "gamma: minimise the LQR bound γ with [[γI, I], [I, Y]] ⪰ 0 (docs/synthesis.md); centre: "
            "eq. 4.6 as printed, [[γI, 0], [0, Y]] ≻ 0 with a zero initial state, which leaves γ "
            "free: a feasibility problem, solved as an interior-point solver ends it, at the "
            "analytic centre of the LMIs (docs/fidelity.md)"
        ),
    )

    @property
    def fidelity(self) -> bool:
        """A thesis-fidelity reading (eq. 4.6 or 4.10 as printed: ``objective: centre`` or
        ``integral_convention: sample``): solved only when a controller asks for it."""
        return self.objective == "centre" or self.integral_convention == "sample"

    @model_validator(mode="after")
    def _nonquadratic_carries(self) -> PDCVariant:
        # what the fuzzy Lyapunov conditions cannot carry is refused, never dropped
        if self.conditions == "nonquadratic":
            if self.envelope is not None:
                raise ValueError(
                    "conditions 'nonquadratic' cannot carry an envelope: its invariant-ellipsoid "
                    "bounds need one Lyapunov matrix; use conditions: quadratic"
                )
            if self.objective == "centre":
                raise ValueError(
                    "conditions 'nonquadratic' solves for the γ optimum only: objective "
                    "'centre' is the thesis's printed eq. 4.6, posed with one Lyapunov matrix"
                )
        elif self.lyapunov_premises is not None:
            raise ValueError("lyapunov_premises is read with conditions: nonquadratic only")
        if self.ts_form == "descriptor":
            for bad, why in (
                (self.envelope is not None, "an envelope"),
                (self.objective == "centre", "objective 'centre'"),
            ):
                if bad:
                    raise ValueError(
                        f"ts_form 'descriptor' does not carry {why} (its conditions carry the "
                        "LQR bound and the strip only); use ts_form: standard"
                    )
            if self.lyapunov_premises is not None:
                raise ValueError(
                    "with ts_form 'descriptor' the fuzzy Lyapunov matrix depends on the mass "
                    "matrix's premises (those of E(z)): leave lyapunov_premises unset"
                )
        return self

    @model_validator(mode="after")
    def _centre_needs_lqr(self) -> PDCVariant:
        if self.objective == "centre" and (self.tuning == "stable" or self.envelope is not None):
            raise ValueError(
                "objective 'centre' takes an LQR tuning (identity, bryson, weighted-bryson) "
                "without an envelope: the stability LMIs alone are a cone, with no centre"
            )
        return self


#: RUIO fault directions (docs/synthesis.md, §14): ``tilt`` R = [0, B22, 0, 0]ᵀ rejects every tilt load
#: exactly; ``literal`` R̄ = [B11, B22, 0, 0]ᵀ is eq. 5.10 with B11 at a nominal value;
#: ``rule-dependent`` is eq. 5.10 per rule, decoupled in the least-squares sense.
RUIO_DIRECTIONS = ("tilt", "literal", "rule-dependent")


class RUIOConfig(StrictModel):
    """RUIO-TS design (docs/synthesis.md): the directions of ``all_observers`` are synthesised
    (every one when it is not given); ``fault_direction`` is what ``observer: ruio`` means."""

    region: DiskSetting = DiskRegion(sigma=0.2391, r=0.2391)
    fault_direction: Literal["tilt", "literal", "rule-dependent"] = Field(
        "tilt", description="direction of the observer named plain 'ruio' (docs/fidelity.md)"
    )
    nominal: Literal["mean", "min", "max"] = Field(
        "mean", description="vertex statistic of B11, B22 in the rule-independent directions"
    )

    @field_validator("fault_direction", mode="before")
    @classmethod
    def _legacy_name(cls, v: object) -> object:
        # Earlier configs called the literal eq. 5.10 direction 'nominal'.
        return "literal" if v == "nominal" else v


class PIObserverConfig(StrictModel):
    """TS proportional-integral observer design (docs/synthesis.md)."""

    region: DiskSetting = DiskRegion(sigma=0.4, r=0.35)


class InertiaAllowance(StrictModel):
    """Inertia the design allows for a load (docs/synthesis.md, "Inertia allowance"): a point
    mass on the fault link, in the dynamics the TS model, the designs and the observers are
    built on, but not in the controller's gravity compensation — a load's weight stays the
    fault the observer estimates, its inertia is what the model expects."""

    mass: PositiveFloat = Field(description="kg of the allowance")
    point: tuple[float, float, float] | None = Field(
        None, description="where it sits in the fault link's frame, m (None: the fault point)"
    )


def with_inertia_allowance(robot: RobotConfig, allowance: InertiaAllowance) -> RobotConfig:
    """``robot`` with the allowance's point mass merged into its fault link: the link's mass,
    centre of gravity and inertia about it (parallel-axis theorem) become those of the link
    and the point mass together."""
    k = robot.fault_point.link % len(robot.joints)
    link = robot.joints[k].link
    fp = robot.fault_point.point
    p = np.asarray(
        allowance.point if allowance.point is not None else (link.com if fp == "com" else fp),
        float,
    )
    m0, m1 = link.mass, allowance.mass
    c0 = np.asarray(link.com, float)
    c = (m0 * c0 + m1 * p) / (m0 + m1)

    def shift(m: float, r: np.ndarray) -> np.ndarray:
        return m * (float(r @ r) * np.eye(3) - np.outer(r, r))

    inertia = link.inertia_matrix() + shift(m0, c0 - c) + shift(m1, p - c)
    merged = link.model_copy(
        update={
            "mass": m0 + m1,
            "com": tuple(float(v) for v in c),
            "inertia": Inertia(
                ixx=inertia[0, 0],
                iyy=inertia[1, 1],
                izz=inertia[2, 2],
                ixy=inertia[0, 1],
                ixz=inertia[0, 2],
                iyz=inertia[1, 2],
            ),  # fmt: skip
        }
    )
    joints = list(robot.joints)
    joints[k] = joints[k].model_copy(update={"link": merged})
    return robot.model_copy(update={"joints": joints})


class SynthesisConfig(StrictModel):
    """Everything the synthesize stage needs besides the robot."""

    ts: PositiveFloat = Field(0.01, description="sample time, s")
    premises: Literal["exact", "thesis"] = "exact"
    psi: PositiveFloat | None = Field(None, description="Apkarian filter gain, 1/s (None = 1/ts)")
    integral: Literal["sample", "time"] = Field(
        "sample",
        description="x_I⁺ = x_I + κ(θ − θ_des): sample → κ = 1 (eq. 4.10, rad); "
        "time → κ = ts (Σ e·Ts, rad·s, the scale of Table 7.2)",
    )
    weights: Weights = Weights()
    region: StripSetting = Region()
    solver: SolverOptions = SolverOptions()
    variants: dict[str, PDCVariant] = Field(
        default_factory=lambda: {
            "stable": PDCVariant(tuning="stable"),
            "identity-lqr": PDCVariant(tuning="identity"),
            "bryson": PDCVariant(tuning="bryson"),
            "weighted-bryson": PDCVariant(tuning="weighted-bryson"),
            "no-integral": PDCVariant(tuning="weighted-bryson", integral=False),
            "weighted-bryson-printed": PDCVariant(tuning="weighted-bryson", objective="centre"),
            "no-integral-printed": PDCVariant(
                tuning="weighted-bryson", integral=False, objective="centre"
            ),
            "weighted-bryson-sample": PDCVariant(
                tuning="weighted-bryson", integral_convention="sample"
            ),
        }
    )
    all_variants: list[str] | None = Field(
        None,
        description="what `synthesize --variant all` solves; None: every variant but the "
        "thesis-fidelity readings (the others are solved when named or when a controller asks "
        "for them)",
    )
    all_observers: (
        list[Literal["ruio-tilt", "ruio-literal", "ruio-rule-dependent", "pio"]] | None
    ) = Field(
        None,
        description="the observers a synthesis solves unless a controller asks for more; "
        "None: every RUIO direction and the PI observer",
    )
    ruio: RUIOConfig = RUIOConfig()
    pio: PIObserverConfig = PIObserverConfig()
    inertia_allowance: InertiaAllowance | None = Field(
        None,
        description="a load's inertia the designs allow for (a point mass on the fault link, "
        "without its weight); None: the robot as it is",
    )

    @model_validator(mode="after")
    def _all_variants_known(self) -> SynthesisConfig:
        unknown = [n for n in self.all_variants or [] if n not in self.variants]
        if unknown:
            raise ValueError(
                f"all_variants names {', '.join(unknown)}, not in variants "
                f"({', '.join(self.variants)})"
            )
        return self

    @model_validator(mode="after")
    def _psi_range(self) -> SynthesisConfig:
        if self.psi is not None and self.psi * self.ts > 1.0 + 1e-12:
            raise ValueError(f"psi must satisfy 0 < psi <= 1/ts = {1 / self.ts:g}")
        return self

    @property
    def integral_gain(self) -> float:
        """κ of the integral states: 1 (per-sample sum) or ts (time integral), s or 1."""
        return self.ts if self.integral == "time" else 1.0

    def variant_integral(self, name: str) -> Literal["sample", "time"]:
        """The integral convention of variant ``name``: its own, else the synthesis's."""
        own = self.variants[name].integral_convention
        return own if own is not None else self.integral

    def variant_integral_gain(self, name: str) -> float:
        """κ of variant ``name``'s integral states (see :attr:`integral_gain`)."""
        return self.ts if self.variant_integral(name) == "time" else 1.0

    @property
    def psi_value(self) -> float:
        """The Apkarian gain actually used, 1/s."""
        return self.psi if self.psi is not None else 1.0 / self.ts
