"""Pydantic model of a batch experiment file (``experiments/*.yaml``) and its report section."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Literal

from pydantic import Field, PositiveFloat, field_validator

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.loader import resolve_resource
from tiago_ftc.config.models import StrictModel
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import ConfigError

__all__ = [
    "RunGroup",
    "FigureSpec",
    "ReportSpec",
    "ExperimentConfig",
    "resolve_relative",
    "referenced_file",
    "CONFIG_SUFFIXES",
    "ADHOC_EXPERIMENT",
    "FIGURE_KINDS",
    "default_figures",
]

#: Experiment that ad-hoc ``tiago-ftc simulate`` runs are stored under by default.
ADHOC_EXPERIMENT = "adhoc"

#: Figure kinds the evaluate stage can draw (what each shows is in ``docs/evaluate.md``).
FIGURE_KINDS = (
    "step_responses",  # θ and τ of every listed controller (thesis Fig 7.1)
    "premises",  # premises and memberships along one run (Fig 7.2)
    "ts_matrices",  # scheduled TS entries along one run (Fig 7.3)
    "pole_maps",  # vertex poles and LMI regions of every design (Fig 7.4)
    "states",  # states and references of one run (Figs 7.6, 7.11)
    "torques",  # torque split of one run (Figs 7.7, 7.12)
    "compensation",  # true and estimated fault torques (Figs 7.8, 7.13)
    "errors",  # tracking errors of several controllers (Figs 7.9, 7.14)
    "force",  # force reconstructed from the fault estimate (Figs 7.10, 7.15)
    "observer_error",  # θ̂̇1 error of every observer run
    "mse_vs_thesis",  # MSE of every tracking run beside Tables 7.4–7.6
    "step_maxima",  # step-test maxima beside Table 7.2
)

_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


class RunGroup(StrictModel):
    """One scenario with the controllers to run on it (optionally on another plant)."""

    scenario: str = Field(description="scenario name or path (relative to the experiment file)")
    controllers: list[str] = Field(min_length=1)
    plant: str | None = Field(
        None,
        description="robot YAML or URDF the runs are simulated on, while the controllers are "
        "designed on the experiment's robot (a structural mismatch); relative to the file",
    )
    plant_label: str | None = Field(
        None,
        description="suffix of the run names, '<controller>@<label>' (default the plant's name)",
    )

    @field_validator("plant_label")
    @classmethod
    def _safe_label(cls, v: str | None) -> str | None:
        if v is not None and not _NAME.match(v):
            raise ValueError("letters, digits, '.', '_' and '-' only")
        return v


class FigureSpec(StrictModel):
    """One figure of the report: what it shows and which runs it shows."""

    kind: Literal[FIGURE_KINDS]  # type: ignore[valid-type]
    stem: str = Field(description="file name without extension, under figures/")
    scenario: str | None = Field(None, description="scenario name (not for pole_maps)")
    scenarios: list[str] = Field(
        default_factory=list,
        description="observer_error: the scenarios shown, one panel each (default: every "
        "tracking scenario of the experiment)",
    )
    controllers: list[str] = Field(
        default_factory=list,
        description="controllers shown (the first available one for single-run kinds)",
    )
    caption: str = ""

    @field_validator("stem")
    @classmethod
    def _safe_stem(cls, v: str) -> str:
        if not _NAME.match(v):
            raise ValueError("letters, digits, '.', '_' and '-' only")
        return v


class ReportSpec(StrictModel):
    """What the report of an experiment shows and against what it is judged (docs/fidelity.md)."""

    thesis_comparison: bool = Field(
        False,
        description="the scenarios are the thesis's: tables carry Tables 7.2, 7.4-7.7 beside ours",
    )
    thesis_controller: str = Field(
        "complete-pose",
        description="our run of the thesis's scheme in the thesis's reading (like for like)",
    )
    trajectory_controller: str | None = Field(
        "complete", description="the same scheme in our reading (velocity feed-forward)"
    )
    literal_controller: str | None = Field(
        "complete-literal",
        description="the scheme as printed: eq. 5.10 RUIO direction, eq. 4.10 integral",
    )
    candidate_controller: str | None = Field(
        "complete-pio", description="the controller we claim improves on the thesis's numbers"
    )
    baseline_controller: str | None = Field("pid-pose", description="the robot's stock loop")
    ratio_tolerance: float = Field(
        2.0, gt=1.0, description="a like-for-like row reproduces the thesis within this factor"
    )
    ratio_floor: float = Field(
        3.0, gt=1.0, description="beyond this factor a row does not reproduce the thesis at all"
    )
    mismatch_tolerance_deg2: float = Field(
        1.0,
        gt=0,
        description="runs on another plant (structural mismatch) pass when every MSE is below this",
    )
    load_counterparts: dict[str, str] = Field(
        default_factory=dict,
        description="per scenario with physical loads (MuJoCo plant), the point-force scenario "
        "it is compared with (the loads table: the same controller's MSE under each)",
    )
    figures: list[FigureSpec] | None = Field(
        None,
        description="the report's figures; omitted: a default set drawn from the experiment's "
        "runs (default_figures, docs/evaluate.md); [] for none",
    )


def _stem(name: str) -> str:
    """A scenario name as a file-name part (letters, digits, '.', '_' and '-')."""
    out = re.sub(r"[^A-Za-z0-9._-]+", "-", name).strip("-.")
    return out or "scenario"


#: The default figures of one scenario: (kind, stem prefix, which controllers, caption); the
#: controllers are ``all`` of the scenario's, its ``first`` or the ones that estimate the fault
#: (``estimating``, only where a force acts), ``{c}`` the first of them in the caption.
_SCENARIO_FIGURES = {
    "step": [("step_responses", "steps", "all", "Step responses, {s}, with the limits dotted.")],
    "tracking": [
        ("errors", "errors", "all", "Tracking errors of every controller, {s}."),
        ("states", "states", "first", "States and references of {c}, {s}."),
        ("torques", "torques", "first", "Torque split of {c}, {s}."),
        ("compensation", "compensation", "estimating", "True and estimated fault torques, {s}."),
        (
            "force",
            "force",
            "first estimating",
            "Force reconstructed from the estimate of {c}, {s}.",
        ),
    ],
}


def default_figures(
    pairs: list[tuple[ScenarioConfig, ControllerConfig]], *, thesis_comparison: bool = False
) -> list[FigureSpec]:
    """The figures of a report that names none, from the runs it covers.

    Per tracking scenario (in the order of ``pairs``): the tracking errors of every controller,
    the states and the torque split of its first controller and, when a force acts, the true and
    estimated fault torques and the reconstructed force of the first controller that estimates
    it. Per step scenario: the step responses. Once: the pole maps of the designs, the step
    maxima (if any step scenario), the θ̂̇1 error of every observer (if any tracking scenario)
    and, with ``thesis_comparison``, the MSE beside the thesis's tables.

    Parameters
    ----------
    pairs : list of (ScenarioConfig, ControllerConfig)
        The runs, as the experiment lists them (controller names as the runs are named).
    thesis_comparison : bool
        The scenarios are the thesis's.
    """
    by_scenario: dict[str, tuple[ScenarioConfig, list[ControllerConfig]]] = {}
    for scen, ctrl in pairs:
        by_scenario.setdefault(scen.name, (scen, []))[1].append(ctrl)
    once = [("pole_maps", "Vertex closed-loop poles of every design inside its LMI region.")]
    if thesis_comparison:
        once.insert(0, ("mse_vs_thesis", "Tracking MSE of every run beside Tables 7.4–7.6."))
    figs = [FigureSpec(kind=k, stem=f"fig_{k}", caption=c) for k, c in once]
    kinds: set[str] = set()
    stems: set[str] = set()
    for name, (scen, ctrls) in by_scenario.items():
        part = _stem(name)
        while part in stems:  # two names that differ only in characters a file name drops
            part += "_"
        stems.add(part)
        kind = "step" if scen.reference.kind == "step" else "tracking"
        kinds.add(kind)
        forced = scen.fault.magnitude.kind != "none"
        chosen = {
            "all": [c.name for c in ctrls],
            "first": [ctrls[0].name],
            "estimating": [c.name for c in ctrls if c.estimator != "none"] if forced else [],
        }
        chosen["first estimating"] = chosen["estimating"][:1]
        for fig_kind, prefix, which, caption in _SCENARIO_FIGURES[kind]:
            names = chosen[which]
            if names:
                figs.append(
                    FigureSpec(
                        kind=fig_kind,
                        stem=f"fig_{prefix}_{part}",
                        scenario=name,
                        controllers=names,
                        caption=caption.format(s=name, c=names[0]),
                    )
                )
    if "step" in kinds:
        caption = "Maxima of every step run (beside Table 7.2 for the thesis's tunings)."
        figs.append(FigureSpec(kind="step_maxima", stem="fig_step_maxima", caption=caption))
    if "tracking" in kinds:
        caption = "Error of the estimated pan velocity of every observer run."
        figs.append(FigureSpec(kind="observer_error", stem="fig_observer_error", caption=caption))
    return figs


class ExperimentConfig(StrictModel):
    """A batch: synthesis (cached) → runs (skipped when unchanged) → evaluate.

    Its runs are stored under ``<out>/<name>/runs/`` and its report covers exactly them.
    """

    name: str
    title: str = "tiago-ftc experiment"
    robot: str = Field(
        "tiago_head",
        description="robot YAML or URDF: a path from this file, or a shipped robot by name",
    )
    synthesis: str = Field(
        "thesis", description="synthesis YAML: a path from this file, or a shipped config by name"
    )
    seed: int = 0
    duration: PositiveFloat | None = None
    runs: list[RunGroup] = Field(min_length=1)
    report: ReportSpec = Field(default_factory=ReportSpec)

    @field_validator("name")
    @classmethod
    def _safe_name(cls, v: str) -> str:
        if not _NAME.match(v):
            raise ValueError("a folder name: letters, digits, '.', '_' and '-' only")
        if v in ("synthesis", "sweeps", "actuator"):
            raise ValueError(f"{v!r} is reserved for the shared stores under the results folder")
        return v


#: Suffixes that make a reference in an experiment or sweep file a path (else a shipped name).
CONFIG_SUFFIXES = (".yaml", ".yml", ".urdf")


def resolve_relative(value: str, base: Path) -> str:
    """A path given relative to the experiment file (a config or URDF file, or any value with a
    folder in it), or a shipped config name unchanged."""
    p = Path(value)
    is_path = p.suffix.lower() in CONFIG_SUFFIXES or len(p.parts) > 1
    if is_path and not p.is_absolute():
        return str((base / p).resolve())
    return value


def referenced_file(value: str, base: Path, *, file: str, key_path: str) -> Path:
    """The file a robot, synthesis or plant reference of ``file`` names, resolved against
    ``base`` (the folder of ``file``).

    Raises
    ------
    ConfigError
        The file does not exist: names ``file``, ``key_path`` and the resolved path.

    A bare name that is no file there is a shipped robot (``robot``, ``plant`` keys) or
    synthesis config (``synthesis``) of that name: ``robot: tiago_head``.
    """
    p = Path(resolve_relative(value, base))
    if not p.is_file():
        kind = "synthesis" if key_path == "synthesis" else "robot"
        p = resolve_resource(value, Path(file), kind)
    if not p.is_file():
        raise ConfigError(
            f"{value!r} not found (resolved to {p}); expected a YAML or URDF file, "
            "relative paths are read from this file's folder",
            file=file,
            key_path=key_path,
        )
    return p
