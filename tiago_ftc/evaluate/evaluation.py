"""The evaluate stage, pure: stored runs + designs + a report spec → tables, figures, verdicts.

It never simulates and never touches the disk: the pipeline loads the runs an experiment lists
and saves what this returns.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.experiment import FigureSpec, ReportSpec
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.evaluate.report import (
    assumptions,
    limit_flags,
    row_explanations,
    summary_claims,
    verdicts,
)
from tiago_ftc.evaluate.tables import (
    estimation_table,
    hardware_table,
    limits_table,
    loads_table,
    mse_table,
    observer_table,
    premise_table,
    step_maxima_table,
)
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.sim.run import RunRecord
from tiago_ftc.synthesis.stage import SynthesisResult
from tiago_ftc.takagi_sugeno.model import THESIS_TABLE_3_4

__all__ = [
    "EvaluatedRun",
    "Evaluation",
    "evaluate_runs",
    "build_figure",
    "figure_inputs",
    "TABLE_FIGURE_KINDS",
]


@dataclass(frozen=True)
class EvaluatedRun:
    """A stored run as the evaluate stage sees it: its record, its samples, its configs."""

    record: RunRecord
    data: pd.DataFrame
    robot: RobotConfig = field(repr=False)
    synthesis: SynthesisConfig = field(repr=False)
    scenario: ScenarioConfig = field(repr=False)
    controller: ControllerConfig = field(repr=False)
    plant: RobotConfig | None = field(default=None, repr=False)

    @classmethod
    def from_record(cls, record: RunRecord, data: pd.DataFrame) -> EvaluatedRun:
        plant = record.plant if "plant" in record.resolved_config else None
        if record.backend == "hardware":
            # what a bus does not measure (the true fault, the controller's internals) is
            # unknown, not zero: the tables and figures read NaN there
            missing = [c for c in _SIMULATED_ONLY if c not in data]
            data = data.assign(**{c: np.nan for c in missing})
            # a sample whose reads all failed has no reading (the command was held): the
            # tables judge the samples that were measured
            data = data[data["theta1"].notna()].reset_index(drop=True)
        return cls(record, data, *record.configs(), plant=plant)

    @property
    def plant_robot(self) -> RobotConfig:
        """The robot that was simulated (the design robot unless a structural mismatch)."""
        return self.plant if self.plant is not None else self.robot


#: Trace columns of a simulated run that a hardware run's trace has not.
_SIMULATED_ONLY = (
    "f1", "f2", "xI1", "xI2", "tauf1", "tauf2", "uf1", "uf2", "z1", "z2", "force", "phi",
)  # fmt: skip


@dataclass
class Evaluation:
    """What the evaluate stage produced (nothing saved yet).

    Attributes
    ----------
    tables : dict[str, DataFrame]
    figures : dict[str, (matplotlib Figure, caption)]
        By file stem, in the report's order.
    verdicts : dict[str, str]
        One computed paragraph per table.
    assumptions : list of str
        Rendered from the resolved configs of the runs.
    missing : list of str
        Runs the experiment lists that are not stored.
    summary : DataFrame
        The headline claims (:func:`~tiago_ftc.evaluate.report.summary_claims`).
    explanations : list of str
        Measured causes of the like-for-like rows beyond the tolerance.
    flags : list of str
        One line per run that leaves an operating limit.
    """

    tables: dict[str, pd.DataFrame]
    figures: dict[str, tuple[object, str]]
    verdicts: dict[str, str]
    assumptions: list[str]
    missing: list[str]
    summary: pd.DataFrame = field(default_factory=pd.DataFrame)
    explanations: list[str] = field(default_factory=list)
    flags: list[str] = field(default_factory=list)

    def headline(self) -> dict:
        """MSE and estimation rows beside the thesis (``evaluate --json``)."""
        mse, est = self.tables["mse"], self.tables["estimation_error"]
        cols_m = [
            "scenario",
            "controller",
            "reference",
            "joint",
            "mse_deg2",
            "thesis_mse_deg2",
            "like_for_like",
            "limits_ok",
        ]
        cols_e = ["scenario", "controller", "torque", "mean_pct", "thesis_mean_pct"]
        return {
            "summary": self.summary.to_dict("records") if len(self.summary) else [],
            "mse": mse[cols_m].to_dict("records") if len(mse) else [],
            "estimation": est[cols_e].to_dict("records") if len(est) else [],
        }


def evaluate_runs(
    runs: dict[tuple[str, str], EvaluatedRun],
    *,
    spec: ReportSpec,
    designs: SynthesisResult | None,
    missing: list[str] | None = None,
    with_figures: bool = True,
) -> Evaluation:
    """Tables, figures and verdicts of exactly ``runs``.

    Parameters
    ----------
    runs : dict
        ``(scenario, controller) -> EvaluatedRun``: the runs the experiment lists.
    spec : ReportSpec
        Which figures show which runs, and whether the thesis's numbers go beside ours.
    designs : SynthesisResult or None
        The synthesis the runs used (pole maps, premise bounds).
    missing : list of str, optional
        Listed runs that are not stored (reported).
    with_figures : bool
        False leaves ``figures`` empty: the caller draws them (:func:`build_figure`), e.g. in
        parallel.
    """
    thesis = spec.thesis_comparison
    tables = {
        "mse": mse_table(runs, thesis),
        "estimation_error": estimation_table(runs, thesis),
        "step_maxima": step_maxima_table(runs, thesis),
        "observer_error": observer_table(runs),
        "limits": limits_table(runs),
    }
    hw = hardware_table(runs)
    if len(hw):
        tables["hardware"] = hw
    loads = loads_table(runs, spec.load_counterparts)
    if len(loads):
        tables["loads"] = loads
    kind = _premise_kind(runs)
    if designs is not None:
        tables["premise_bounds"] = premise_table(designs.ts_model, THESIS_TABLE_3_4, kind, thesis)
    figures = {}
    for f in spec.figures if with_figures else []:
        fig = build_figure(f, runs, designs, tables)
        if fig is not None:
            figures[f.stem] = (fig, f.caption)
    details = {
        f"{sc}/{c}": r.record.limits.violations()
        for (sc, c), r in runs.items()
        if r.record.limits is not None
    }
    return Evaluation(
        tables=tables,
        figures=figures,
        verdicts=verdicts(tables, spec),
        assumptions=assumptions(list(runs.values())),
        missing=list(missing or []),
        summary=summary_claims(tables, spec),
        explanations=row_explanations(tables["mse"], spec, _design_notes(runs, designs)),
        flags=limit_flags(tables["limits"], details),
    )


def _design_notes(runs: dict, designs) -> dict[str, str]:
    """Per PDC controller, what its design says about its speed: the slowest closed-loop pole
    against the strip's upper bound α, and whether that bound is the active constraint."""
    if designs is None:
        return {}
    out = {}
    for r in runs.values():
        ctrl = r.controller
        d = designs.controllers.get(ctrl.variant) if ctrl.law == "pdc" else None
        if d is None or ctrl.name in out or d.region is None:
            continue
        slowest = float(d.poles.real.max())
        margin = d.verification.group_margins.get("strip-upper")
        eps = r.synthesis.solver.eps
        centre = d.objective == "centre"
        active = margin is not None and margin <= 10 * eps and not centre
        # Ts/(1 − z) ≈ −Ts/ln z for a real pole near 1: the loop's slowest time constant
        speed = f" (time constant {r.synthesis.ts / (1 - slowest):.2g} s)" if slowest < 1 else ""
        out[ctrl.name] = (
            f"Its design ({ctrl.variant}): slowest closed-loop pole at Re z = {slowest:.4f}"
            f"{speed}, α = {d.region.alpha:g}"
            + (
                f"; the strip's upper bound is the active constraint (LMI slack {margin:.1e}):"
                " the optimum lies on α, which places the slowest pole (docs/fidelity.md"
                " measures α against the weights)"
                if active
                else "; the analytic centre of its LMIs (eq. 4.6 as printed leaves γ free): no"
                " constraint is active, the weights and the strip shape the design together"
                if centre
                else ""
            )
            + "."
        )
    return out


def _premise_kind(runs: dict) -> str:
    """The premises of the synthesis the runs used (``exact`` or ``thesis``)."""
    return next(iter(runs.values())).synthesis.premises if runs else "exact"


def _shown(f: FigureSpec, scenario: str, controller: str) -> bool:
    """Whether a multi-scenario figure (``observer_error``) shows this run: its scenario among
    ``f.scenarios`` and its controller among ``f.controllers`` (empty lists: every one)."""
    return (not f.scenarios or scenario in f.scenarios) and (
        not f.controllers or controller in f.controllers
    )


def _pick(f: FigureSpec, runs: dict) -> dict[str, EvaluatedRun]:
    return {c: runs[(f.scenario, c)] for c in f.controllers if (f.scenario, c) in runs}


def figure_inputs(f: FigureSpec, keys: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """The ``(scenario, controller)`` runs among ``keys`` that figure ``f`` is drawn from."""
    if f.kind in ("mse_vs_thesis", "step_maxima", "pole_maps"):
        return []  # tables or designs only
    if f.kind == "observer_error":
        return [(sc, c) for sc, c in keys if _shown(f, sc, c)]
    return [(f.scenario, c) for c in f.controllers if (f.scenario, c) in keys]


#: Figure kinds that plot the evaluation's tables; every other kind needs only its runs (and the
#: designs), so it can be drawn before the tables exist.
TABLE_FIGURE_KINDS = frozenset({"mse_vs_thesis", "step_maxima"})


def build_figure(f: FigureSpec, runs: dict, designs: SynthesisResult | None, tables: dict):
    """One figure of the spec, or None when none of its runs (or designs) exist.

    Parameters
    ----------
    f : FigureSpec
    runs : dict
        ``(scenario, controller) -> EvaluatedRun``; at least :func:`figure_inputs` of ``f``.
    designs : SynthesisResult or None
    tables : dict of str to DataFrame
        The evaluation's tables (some figures plot them).
    """
    from tiago_ftc.evaluate import plots  # matplotlib only when a figure is drawn

    fig = _build_figure(f, runs, designs, tables)
    if fig is not None:
        plots.release_layout_engine(fig)
    return fig


def _build_figure(f: FigureSpec, runs: dict, designs: SynthesisResult | None, tables: dict):
    from tiago_ftc.evaluate import plots
    from tiago_ftc.evaluate.figures import plot_pole_maps

    kind = _premise_kind(runs)
    # only the TABLE_FIGURE_KINDS read ``tables``
    if f.kind == "mse_vs_thesis":
        mse = tables["mse"]
        if f.controllers:
            mse = mse[mse.controller.isin(f.controllers)]
        return plots.fig_mse_vs_thesis(mse) if len(mse) else None
    if f.kind == "step_maxima":
        step = tables["step_maxima"]
        return plots.fig_step_maxima(step) if len(step) else None
    if f.kind == "pole_maps":
        return plot_pole_maps(designs) if designs is not None else None
    if f.kind == "observer_error":
        obs = {
            k: r for k, r in runs.items() if _shown(f, *k) and r.scenario.reference.kind != "step"
        }
        obs = {k: r for k, r in obs.items() if r.controller.observer != "none"}
        return plots.fig_observer_error(obs, f.scenarios) if obs else None
    chosen = _pick(f, runs)
    if not chosen:
        return None
    if f.kind == "step_responses":
        rob = next(iter(chosen.values())).plant_robot
        limits = {f"theta{i + 1}": j.limits.position_deg for i, j in enumerate(rob.joints[:2])} | {
            "velocity": min(j.limits.velocity for j in rob.joints)
        }
        return plots.fig_step_responses(
            {(r.controller.variant or c): r for c, r in chosen.items()}, limits
        )
    if f.kind in ("compensation", "errors"):
        fn = plots.fig_compensation if f.kind == "compensation" else plots.fig_errors
        return fn(chosen, f.scenario)
    name, run = next(iter(chosen.items()))
    title = f"{name}, {f.scenario}"
    if f.kind == "premises":
        return plots.fig_premises(run, f.scenario)
    if f.kind == "ts_matrices":
        return (
            None
            if designs is None
            else plots.fig_ts_matrices(run, designs.ts_model, kind, f.scenario)
        )
    if f.kind == "states":
        return plots.fig_states(run, title)
    if f.kind == "torques":
        G = _gravity(run) if run.controller.compensate_gravity else None
        return plots.fig_torques(run, title, G)
    if f.kind == "force":
        J, axis = _jacobians(run)
        return plots.fig_force(run, J, axis, title)
    raise ValueError(f"unknown figure kind {f.kind!r}")


def _jacobians(run: EvaluatedRun) -> tuple[np.ndarray, str]:
    """COG2 Jacobians along a run, from the plant robot of its record (kinematics only)."""
    dyn = HeadDynamics.from_config(run.plant_robot)
    q = run.data[["theta1", "theta2"]].values
    J = np.asarray(dyn.fn.fault_jacobian.map(len(q))(q.T))  # (3, 2N)
    return J.reshape(3, len(q), 2).transpose(1, 0, 2), run.plant_robot.fault_axis


def _gravity(run: EvaluatedRun) -> np.ndarray:
    """Gravity torque G(θ) the controller compensates along a run, (N, 2) N·m."""
    dyn = HeadDynamics.from_config(run.robot)
    q = run.data[["theta1", "theta2"]].values
    return np.asarray(dyn.fn.gravity.map(len(q))(q.T)).T
