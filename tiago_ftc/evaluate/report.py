"""Markdown and self-contained HTML reports: every table beside the thesis's numbers."""

from __future__ import annotations

import base64
import functools
import html
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

from tiago_ftc.evaluate.thesis import THESIS_MSE, THESIS_REACHED_SPEED_RAD_S
from tiago_ftc.sim.limits import TRACKING_TOLERANCE_DEG

__all__ = [
    "markdown_table",
    "verdicts",
    "summary_claims",
    "headline",
    "split_columns",
    "row_explanations",
    "limit_flags",
    "assumptions",
    "render_markdown",
    "render_html",
    "TABLE_INFO",
]


def _fmt(v) -> str:
    if isinstance(v, float | np.floating):
        if math.isnan(v):
            return "—"
        a = abs(v)
        return f"{v:.4g}" if a == 0 or 1e-3 <= a < 1e5 else f"{v:.3e}"
    return str(v)


def markdown_table(df: pd.DataFrame) -> str:
    """A GitHub-style Markdown table (NaN shown as —)."""
    cols = list(df.columns)
    out = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for row in df.itertuples(index=False):
        out.append("| " + " | ".join(_fmt(v) for v in row) + " |")
    return "\n".join(out)


def _fmt_list(items) -> str:
    items = list(items)
    return ", ".join(items) if items else "none"


#: Human title and one-line explanation of every table the evaluate stage writes.
TABLE_INFO: dict[str, tuple[str, str]] = {
    "summary": (
        "Summary: what reproduces the thesis, and where we do better",
        "Each claim with its tolerance, the measured number and the verdict, computed from the "
        "tables below.",
    ),
    "mse": (
        "Tracking error (MSE) beside Tables 7.4–7.6",
        "Mean squared error of each joint over the run, deg². 'like_for_like' rows read the "
        "reference as the thesis does (pose); lag_s / accel_s2 fit e ≈ a·θ̇_des + b·θ̈_des; "
        "mse_first_half_deg2 is the MSE before first_half_s (half the run).",
    ),
    "estimation_error": (
        "Fault-torque estimation error beside Table 7.7",
        "Relative error |f̂ − f|/|f| in % over the samples with |f| ≥ 10 % of its peak; "
        "peak-normalised max|f̂ − f|/max|f| is robust near zero crossings.",
    ),
    "step_maxima": (
        "Step tests: maxima of every state and input beside Table 7.2",
        "Maxima of every run of a step scenario (Table 7.2's: steps from half the lower to half "
        "the upper limit, no fault, full state); x_I in the unit of the synthesis's integral "
        "convention. Step runs are judged here, not in the tracking MSE table.",
    ),
    "observer_error": (
        "Error of the unmeasured pan velocity estimate",
        "RMS and maximum of θ̂̇1 − θ̇1 per run, rad/s.",
    ),
    "limits": (
        "Operating limits per run",
        "Position and velocity limits (Table 3.3), torque saturation and the TS model's box "
        "(true premises inside the synthesis bounds); worst value and its time.",
    ),
    "hardware": (
        "Through the hardware chain (sensors, latency, servo) beside the ideal loop",
        "Encoder quantisation, velocity register, latency and the MX-64 servo (quantised current, "
        "torque map, friction) inside the loop; each hardware run beside its ideal counterpart, "
        "the single-effect rows are the ablation; f̂ best = the best-estimated torque's mean "
        "error; chatter = RMS of the law's torque change per sample.",
    ),
    "hardware_vs_simulation": (
        "Runs on the servo bus beside the simulation of the same scenario",
        "Each hardware run (experiment hardware) with the simulated run of its scenario's -hw "
        "twin (else the scenario itself) and the same controller found in the store; f̂ errors "
        "of a hardware run are against the bus emulator's truth when it was kept in the run's "
        "folder (truth.csv), else empty; cycle = read + compute + write per sample.",
    ),
    "loads": (
        "Physical loads (MuJoCo plant) beside the point force they stand for",
        "Payload bodies welded or resting on the head, or a pushing hand, in the MuJoCo plant: "
        "the true fault torque is what they exert on the joints. Beside each run, the same "
        "controller under the point-force scenario it stands for; impact_err_deg = largest "
        "tracking error in the first 2 s after a load is put on; f1_rms_Nm and f1_err_rms_Nm = "
        "the pan torque the load exerts and the error of its estimate (RMS while it acts, N·m: "
        "the pan torque is mostly inertial and small, so its relative error says little); "
        "left_at_s = when a resting load slid or fell off.",
    ),
    "premise_bounds": (
        "Premise bounds beside Table 3.4",
        "Bounds of the premise variables by optimisation over the operating box.",
    ),
}


#: The summary's groups, in the order the report shows them.
GROUPS = {
    "reproduction": "Reproduction of the thesis",
    "improvement": "Where we do better than the thesis",
    "information": "Information (numbers without a verdict, or beyond the thesis's claims)",
}


def _claim(
    group: str, claim: str, tolerance: str, measured: str, status: str, detail: str = ""
) -> dict:
    return {
        "group": group,
        "claim": claim,
        "tolerance": tolerance,
        "measured": measured,
        "status": status,
        "detail": detail,
    }


def _ablation_cause(hwt: pd.DataFrame, controller: str) -> str:
    """The measured cause of a hardware-chain miss: each effect alone (the ablation rows)."""
    abl = hwt[
        (hwt.controller == controller)
        & hwt.scenario.str.contains("-hw-")
        & (hwt.base_scenario == "mass-on-top")
    ]
    if not len(abl):
        return "no single-effect rows for this controller (add mass-on-top-hw-* runs)"
    parts = [
        f"{r.effects}: {r.mse_theta1_deg2:.3g}/{r.mse_theta2_deg2:.3g} deg², f̂ {r.f_mean_pct:.2g} %"
        for r in abl.sort_values("f_mean_pct", ascending=False).itertuples()
    ]
    return "each effect alone, mass-on-top (largest f̂ error first) — " + "; ".join(parts)


def _on_mse(claim):
    """A claim on the MSE table: no rows without one."""

    @functools.wraps(claim)
    def on_tables(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
        mse = tables.get("mse", pd.DataFrame())
        return claim(mse, spec) if len(mse) else []

    return on_tables


def _reproduction_detail(beyond: pd.DataFrame, tol: float) -> str:
    """Why rows miss the thesis, as far as measured: how many are within the tolerance over the
    first half of the run (the thesis does not state its runs' duration)."""
    if not len(beyond):
        return ""
    half = beyond.mse_first_half_deg2 / beyond.thesis_mse_deg2
    n = int(((half <= tol) & (half >= 1 / tol)).sum())
    return (
        f"{n} of the {len(beyond)} rows beyond it are within {tol:g}× over the first half of "
        "the run (the thesis's runs were probably shorter than ours); each row is explained "
        "below"
    )


@_on_mse
def _claims_thesis_reproduction(mse: pd.DataFrame, spec) -> list[dict]:
    """The thesis's reading against Tables 7.4–7.6: within the tolerance, above the floor,
    and θ1 unchanged by a tilt-only load."""
    rows: list[dict] = []
    tol, floor = spec.ratio_tolerance, spec.ratio_floor
    like = mse[(mse.controller == spec.thesis_controller) & mse.like_for_like]
    if len(like):
        worst = like.loc[like.ratio_to_thesis.abs().idxmax()]
        within = like[(like.ratio_to_thesis <= tol) & (like.ratio_to_thesis >= 1 / tol)]
        above_floor = like[(like.ratio_to_thesis > floor) | (like.ratio_to_thesis < 1 / floor)]
        rows.append(
            _claim(
                "reproduction",
                f"{spec.thesis_controller} (thesis reading) reproduces Tables 7.4–7.6",
                f"every row within {tol:g}× of the thesis",
                f"{len(within)} of {len(like)} rows; worst {worst.scenario}/{worst.joint} "
                f"{worst.mse_deg2:.3g} vs {worst.thesis_mse_deg2:.3g} deg² "
                f"({worst.ratio_to_thesis:.2g}×)",
                "pass" if len(within) == len(like) else "fail",
                _reproduction_detail(like.drop(within.index), tol),
            )
        )
        rows.append(
            _claim(
                "reproduction",
                f"{spec.thesis_controller}: no row beyond the hard floor",
                f"within {floor:g}×",
                f"{len(like) - len(above_floor)} of {len(like)} rows",
                "pass" if not len(above_floor) else "fail",
            )
        )
        nf = like[like.scenario == "no-fault"].set_index("joint").mse_deg2
        mt = like[like.scenario == "mass-on-top"].set_index("joint").mse_deg2
        if "theta1" in nf and "theta1" in mt:
            change = abs(mt["theta1"] - nf["theta1"]) / max(nf["theta1"], 1e-12)
            rows.append(
                _claim(
                    "reproduction",
                    "A tilt-only load leaves θ1 unchanged (Tables 7.4/7.5)",
                    "θ1 MSE changes by ≤ 10 %",
                    f"{nf['theta1']:.4g} → {mt['theta1']:.4g} deg² ({100 * change:.2g} %)",
                    "pass" if change <= 0.10 else "fail",
                )
            )
    return rows


@_on_mse
def _claims_our_reading(mse: pd.DataFrame, spec) -> list[dict]:
    """Our reading and the literal one: θ1 under the mass at or below the thesis's complete
    scheme."""
    rows: list[dict] = []
    for name, label in (
        (spec.trajectory_controller, "our reading"),
        (spec.literal_controller, "eqs. 4.10 and 5.10 as printed"),
    ):
        r = mse[
            (mse.controller == name) & (mse.scenario == "mass-on-top") & (mse.joint == "theta1")
        ]
        if name and len(r) and not np.isnan(r.iloc[0].thesis_complete_mse_deg2):
            r = r.iloc[0]
            th = r.thesis_complete_mse_deg2
            ok = r.mse_deg2 <= th
            literal = name == spec.literal_controller
            rows.append(
                _claim(
                    "information" if literal else "improvement",
                    f"{name} ({label}): θ1 under the mass at or below the thesis",
                    f"≤ {th:.4g} deg² (thesis complete)",
                    f"{r.mse_deg2:.4g} deg²",
                    "pass" if ok else ("info" if literal else "fail"),
                    ""
                    if ok or not literal
                    else "the tilt load is not along the literal R̄: it perturbs θ̂̇1",
                )
            )
    return rows


@_on_mse
def _claims_candidate(mse: pd.DataFrame, spec) -> list[dict]:
    """The candidate controller against the thesis's complete scheme, row by row."""
    rows: list[dict] = []
    cand = spec.candidate_controller
    c = mse[(mse.controller == cand) & mse.thesis_complete_mse_deg2.notna()] if cand else []
    if cand and len(c):
        better = c[c.mse_deg2 <= c.thesis_complete_mse_deg2]
        rows.append(
            _claim(
                "improvement",
                f"{cand} improves on the thesis's complete scheme",
                "every row at or below Tables 7.4–7.6 (complete)",
                f"{len(better)} of {len(c)} rows",
                "pass" if len(better) == len(c) else "fail",
            )
        )
    return rows


@_on_mse
def _claims_baseline(mse: pd.DataFrame, spec) -> list[dict]:
    """The stock loop under load (information)."""
    rows: list[dict] = []
    base = spec.baseline_controller
    b = mse[mse.controller == base] if base else []
    if base and len(b):
        worst = b.loc[b.mse_deg2.idxmax()]
        rows.append(
            _claim(
                "information",
                f"{base} (stock loop) under load",
                "information",
                f"worst {worst.scenario}/{worst.joint} {worst.mse_deg2:.4g} deg²"
                + (
                    ""
                    if np.isnan(worst.thesis_mse_deg2)
                    else f" (thesis {worst.thesis_mse_deg2:.4g})"
                ),
                "info",
            )
        )
    return rows


def _claims_mismatch(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
    """Controllers designed on the experiment's robot and run on another plant."""
    rows: list[dict] = []
    mse = tables.get("mse", pd.DataFrame())
    if len(mse) and "plant" in mse and (mse.plant != "").any():
        mm = mse[mse.plant != ""]
        tol_mm = spec.mismatch_tolerance_deg2
        for plant, g in mm.groupby("plant", sort=False):
            base = spec.baseline_controller or ""
            judged = (
                g[~g.controller.str.startswith(base.removesuffix("-pose") + "@")] if base else g
            )
            parts = []
            for c, gc in g.groupby("controller", sort=False):
                nominal = mse[(mse.controller == c.split("@")[0]) & (mse.plant == "")]
                w = gc.loc[gc.mse_deg2.idxmax()]
                nom = nominal[(nominal.scenario == w.scenario) & (nominal.joint == w.joint)]
                parts.append(
                    f"{c}: worst {w.scenario}/{w.joint} {w.mse_deg2:.3g} deg²"
                    + (f" (nominal plant {nom.mse_deg2.iloc[0]:.3g})" if len(nom) else "")
                )
            ok = bool((judged.mse_deg2 <= tol_mm).all()) and not bool(judged.diverged.any())
            rows.append(
                _claim(
                    "improvement",
                    f"Designed on the experiment's robot, run on {plant}",
                    f"every MSE ≤ {tol_mm:g} deg², no divergence (the stock loop shown, not judged)",
                    f"{int((judged.mse_deg2 <= tol_mm).sum())} of {len(judged)} rows"
                    if len(judged)
                    else "no controller to judge: only the stock loop ran on it",
                    ("pass" if ok else "fail") if len(judged) else "info",
                    "; ".join(parts),
                )
            )
    return rows


def _claims_hardware(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
    """The hardware chain against the thesis's complete scheme (MSE and f̂)."""
    rows: list[dict] = []
    hwt = tables.get("hardware", pd.DataFrame())
    if len(hwt) and spec.thesis_comparison:  # judged against the thesis's Tables 7.5/7.6
        full = hwt[hwt.scenario.str.endswith("-hw")]
        names = [
            c
            for c in dict.fromkeys(full.controller)
            for base in (spec.candidate_controller, spec.trajectory_controller)
            if base and (c == base or c.startswith(f"{base}-lowpass"))
        ]
        for name in names:
            g = full[full.controller == name]
            g = g[g.base_scenario.isin(["mass-on-top", "time-varying-force"])]
            if not name or not len(g):
                continue
            th = {
                b: (
                    THESIS_MSE.get((b, "complete", "theta1")),
                    THESIS_MSE.get((b, "complete", "theta2")),
                )
                for b in g.base_scenario
            }
            ok_mse = all(
                r.mse_theta1_deg2 <= th[r.base_scenario][0]
                and r.mse_theta2_deg2 <= th[r.base_scenario][1]
                for r in g.itertuples()
            )
            ok_f = bool((g.f_best_pct.dropna() <= 10.0).all())
            rows.append(
                _claim(
                    "improvement",
                    f"{name} through the hardware chain stays at or below the thesis's complete",
                    "MSE ≤ Tables 7.5/7.6 (complete) and the best-estimated torque's mean f̂ "
                    "error ≤ 10 % (the thesis's level)",
                    "; ".join(
                        f"{r.base_scenario}: {r.mse_theta1_deg2:.3g}/{r.mse_theta2_deg2:.3g} deg², "
                        f"f̂ best {r.f_best_pct:.2g} %, mean over torques {r.f_mean_pct:.2g} %"
                        for r in g.itertuples()
                    ),
                    "pass" if ok_mse and ok_f else "fail",
                    "" if ok_mse and ok_f else _ablation_cause(hwt, name),
                )
            )
    return rows


def _claims_estimation(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
    """Fault estimation against Table 7.7."""
    rows: list[dict] = []
    est = tables.get("estimation_error", pd.DataFrame())
    if len(est):
        g = est.dropna(subset=["mean_pct", "thesis_mean_pct"])
        if len(g):
            best = g.groupby(["scenario", "torque"]).mean_pct.min()
            th = g.groupby(["scenario", "torque"]).thesis_mean_pct.first()
            ok = (best <= th).sum()
            rows.append(
                _claim(
                    "reproduction",
                    "Fault estimation at least as accurate as Table 7.7",
                    "best estimator's mean error ≤ the thesis's, per torque",
                    f"{ok} of {len(best)} rows",
                    "pass" if ok == len(best) else "fail",
                )
            )
    return rows


def _claims_step_ordering(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
    """The tunings' step-test maxima in the order of Table 7.2."""
    rows: list[dict] = []
    step = tables.get("step_maxima", pd.DataFrame())
    if len(step) and step.thesis_max.notna().any():
        same, total, diffs = 0, 0, []
        for q, g in step.groupby("quantity", sort=False):
            # one row per tuning: Table 7.2 is per variant, whichever controllers ran it
            g = g.dropna(subset=["thesis_max"]).drop_duplicates("variant")
            if len(g) < 2:
                continue
            total += 1
            ours = list(g.sort_values("max").variant)
            theirs = list(g.sort_values("thesis_max").variant)
            if ours == theirs:
                same += 1
            else:
                diffs.append(f"{q}: ours {' < '.join(ours)} | thesis {' < '.join(theirs)}")
        if total:
            rows.append(
                _claim(
                    "reproduction",
                    "Step-test ordering of the tunings as in Table 7.2",
                    "same ordering of the maxima, per quantity",
                    f"{same} of {total} quantities",
                    "pass" if same == total else "fail",
                    "; ".join(diffs[:3]) + (f"; … {len(diffs) - 3} more" if len(diffs) > 3 else ""),
                )
            )
    return rows


def _limit_parts(lim: pd.DataFrame) -> list[str]:
    """Per kind of limit: how many runs left it and the worst of them, direction said."""
    parts = []
    kinds = (
        (
            "position_violated",
            "position",
            "deg",
            "beyond a position limit by more than the tracking tolerance",
        ),
        ("velocity_exceeded", "velocity", "rad/s", "beyond a velocity limit"),
        ("torque_saturated", "torque", "N·m", "at the torque limit (saturated)"),
        ("ts_box_left", "premise", "", "outside the TS premise box"),
    )
    for flag, key, unit, what in kinds:
        hit = lim[lim[flag].astype(bool)] if flag in lim else lim.iloc[:0]
        if not len(hit):
            continue
        # the margin is signed (negative beyond the limit) and knows which bound was hit
        w = hit.loc[hit[f"{key}_margin"].idxmin()]
        runs = "run" if len(hit) == 1 else "runs"
        u = f" {unit}" if unit else ""
        value, limit = w[f"worst_{key}_value"], w[f"{key}_limit"]
        if key == "torque":
            where = f"±{abs(limit):.4g}{u}"
        elif key == "velocity":
            where = f"beyond ±{abs(limit):.4g}{u} by {-w[f'{key}_margin']:.3g}{u}"
        else:
            side = "above the upper" if value > limit else "below the lower"
            where = f"{side} bound {limit:.4g}{u} by {-w[f'{key}_margin']:.3g}{u}"
        parts.append(
            f"{what}: {len(hit)} {runs}, worst {w.scenario}/{w.controller} "
            f"{w[f'worst_{key}']} = {value:.4g}{u} ({where})"
        )
    return parts


def _claims_limits(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
    """Where runs left their operating limits: the candidate judged, every run reported.

    A position counts as violated only beyond the tracking tolerance (the thesis's references
    run exactly to the limits, so any overshoot passes them); a reference that runs to a
    limit is counted and said.
    """
    rows: list[dict] = []
    lim = tables.get("limits", pd.DataFrame())
    if not len(lim):
        return rows
    if "position_violated" not in lim:  # a table of flags alone: every excursion counts
        lim = lim.assign(position_violated=lim.position_exceeded, reference_at_limit=False)
    tol = f"{TRACKING_TOLERANCE_DEG:g} deg"
    cand = spec.candidate_controller
    mine = lim[lim.controller.str.split("@").str[0] == cand] if cand else lim.iloc[:0]
    if len(mine):
        bad = mine[~mine.limits_ok.astype(bool)]
        rows.append(
            _claim(
                "improvement",
                f"{cand} stays inside its operating limits",
                f"position within {tol} of its limits (tracking tolerance); velocity, torque "
                "unsaturated, TS box",
                f"{len(mine) - len(bad)} of {len(mine)} runs",
                "pass" if not len(bad) else "fail",
                "; ".join(_limit_parts(bad)),
            )
        )
    bad = lim[~lim.limits_ok.astype(bool)]
    at_limit = int(lim.reference_at_limit.astype(bool).sum())
    grazing = int((lim.position_exceeded.astype(bool) & ~lim.position_violated.astype(bool)).sum())
    rows.append(
        _claim(
            "information",
            "Operating limits, every run",
            f"a position past its limit by ≤ {tol} is tracking error, not a violation",
            f"{len(lim) - len(bad)} of {len(lim)} runs inside; {at_limit} references run to a "
            f"position limit; {grazing} runs pass one by ≤ {tol} only",
            "info",
            "; ".join(_limit_parts(bad)),
        )
    )
    return rows


def _claims_loads(tables: dict[str, pd.DataFrame], spec) -> list[dict]:
    """Physical loads: the candidate against the thesis's complete scheme under the point
    force each load stands for, and what the body changes (information)."""
    rows: list[dict] = []
    loads = tables.get("loads", pd.DataFrame())
    cand = spec.candidate_controller
    g = loads[loads.controller == cand] if cand and len(loads) else pd.DataFrame()
    if not len(g):
        return rows
    judged = g[g.counterpart != ""] if spec.thesis_comparison else g.iloc[:0]
    th = {
        (r.scenario, j): THESIS_MSE.get((r.counterpart, "complete", f"theta{j}"))
        for r in judged.itertuples()
        for j in (1, 2)
    }
    judged = judged[[th[(r.scenario, 1)] is not None for r in judged.itertuples()]]
    if len(judged):
        ok = [
            r.mse_theta1_deg2 <= th[(r.scenario, 1)]
            and r.mse_theta2_deg2 <= th[(r.scenario, 2)]
            and not r.f2_mean_pct > 10.0
            for r in judged.itertuples()
        ]
        rows.append(
            _claim(
                "improvement",
                f"{cand} under physical loads stays at or below the thesis's complete scheme "
                "under the point force",
                "MSE ≤ the thesis's complete under the counterpart scenario (Tables 7.4–7.6) and "
                "the tilt's mean f̂ error ≤ 10 % of the joint torque MuJoCo reports",
                "; ".join(
                    f"{r.scenario}: {r.mse_theta1_deg2:.3g}/{r.mse_theta2_deg2:.3g} deg² "
                    f"(≤ {th[(r.scenario, 1)]:.4g}/{th[(r.scenario, 2)]:.4g}), "
                    f"f̂2 {r.f2_mean_pct:.2g} %"
                    for r in judged.itertuples()
                ),
                "pass" if all(ok) else "fail",
            )
        )
    parts = []
    for r in g.itertuples():
        part = f"{r.scenario}: {r.mse_theta1_deg2:.3g}/{r.mse_theta2_deg2:.3g} deg²"
        if r.counterpart:
            part += (
                f" against {r.counterpart_mse_theta1_deg2:.3g}/"
                f"{r.counterpart_mse_theta2_deg2:.3g} under the point force ({r.counterpart})"
            )
        if not np.isnan(r.impact_err_deg):
            part += f", impact {r.impact_err_deg:.2g}°"
        if not np.isnan(r.f1_err_rms_Nm):
            part += f", pan f̂ error {r.f1_err_rms_Nm:.2g} N·m RMS on {r.f1_rms_Nm:.2g} N·m"
        if not np.isnan(r.left_at_s):
            part += f", the load left at {r.left_at_s:.2f} s"
        parts.append(part)
    rows.append(
        _claim(
            "information",
            f"What a physical load changes for {cand}",
            "information",
            "; ".join(parts),
            "info",
        )
    )
    return rows


#: The report's claims, in the order the summary lists them: each ``(tables, spec) -> rows``,
#: no rows when its runs are absent.
CLAIMS = (
    _claims_thesis_reproduction,
    _claims_our_reading,
    _claims_candidate,
    _claims_baseline,
    _claims_mismatch,
    _claims_hardware,
    _claims_loads,
    _claims_estimation,
    _claims_step_ordering,
    _claims_limits,
)


def summary_claims(tables: dict[str, pd.DataFrame], spec) -> pd.DataFrame:
    """The report's headline: each claim, its tolerance, the number and pass/fail.

    Computed from the tables only (:data:`CLAIMS`); a claim whose runs are absent is left out.
    ``group`` is one of :data:`GROUPS` (the rows sorted by it, stably); ``status`` is
    ``pass``, ``fail`` or ``info`` (a number shown without a verdict).
    """
    rows = [row for claim in CLAIMS for row in claim(tables, spec)]
    cols = ["group", "claim", "tolerance", "measured", "status", "detail"]
    df = pd.DataFrame(rows, columns=cols)
    order = {g: k for k, g in enumerate(GROUPS)}
    return df.sort_values("group", key=lambda g: g.map(order), kind="stable").reset_index(drop=True)


def _said(r) -> str:
    """One claim as the verdict names it: the claim and its measured number (its first
    clause, so that the paragraph stays a paragraph)."""
    measured = str(r.measured).split("; ")[0]
    return f"{r.claim} ({measured})"


def headline(summary: pd.DataFrame) -> str:
    """The report's verdict: one paragraph from the claims, each part with its number.

    What reproduces (reproduction claims that pass), what we do better (improvement claims that
    pass), what does not reproduce and why (reproduction claims that fail, with their detail),
    and what falls short of our own claims (improvement claims that fail).
    """
    if summary is None or not len(summary):
        return ""
    g = {k: summary[summary.group == k] for k in GROUPS}
    rep, imp = g["reproduction"], g["improvement"]
    sentences = []
    for rows, lead in (
        (rep[rep.status == "pass"], "Reproduces"),
        (imp[imp.status == "pass"], "Better than the thesis"),
    ):
        if len(rows):
            sentences.append(f"{lead}: " + "; ".join(_said(r) for r in rows.itertuples()) + ".")
    for rows, lead in (
        (rep[rep.status == "fail"], "Does not reproduce"),
        (imp[imp.status == "fail"], "Falls short"),
    ):
        if len(rows):
            parts = []
            for r in rows.itertuples():
                why = str(r.detail).split("; ")[0] if r.detail else ""
                why = why if len(why) <= 160 else why[:157] + "…"
                parts.append(_said(r) + (f" — {why}" if why else ""))
            sentences.append(f"{lead}: " + "; ".join(parts) + ".")
    n = {k: int((summary.status == k).sum()) for k in ("pass", "fail", "info")}
    sentences.append(
        f"Of {len(summary)} claims, {n['pass']} pass, {n['fail']} fail and {n['info']} are "
        "information; each is below with its tolerance."
    )
    return " ".join(sentences)


def row_explanations(
    mse: pd.DataFrame, spec, design_notes: dict[str, str] | None = None
) -> list[str]:
    """A measured cause for every like-for-like row beyond the tolerance.

    The cause is read from the error's decomposition ``e ≈ a·θ̇_des + b·θ̈_des``: a lag-dominated
    error is a type-1 loop; an acceleration-dominated error is a loop whose integral action is
    still effective at the reference's frequencies (the error grows with the square of the
    reference's frequency). The thesis's row is set beside the pure lag that would produce it,
    ``sqrt(MSE_thesis) / rms(θ̇_des)``. ``design_notes`` (controller → sentence) adds what the
    controller's design says (its slowest pole, the active constraint).
    """
    design_notes = design_notes or {}
    out = []
    if not len(mse):
        return out
    like = mse[mse.like_for_like & mse.ratio_to_thesis.notna()]
    tol = spec.ratio_tolerance
    for r in like.itertuples():
        if 1 / tol <= r.ratio_to_thesis <= tol:
            continue
        side = "above" if r.ratio_to_thesis > 1 else "below"
        kind = "acceleration (θ̈_des)" if r.share_accel >= 0.5 else "lag (θ̇_des)"
        lag_thesis = math.sqrt(r.thesis_mse_deg2) / max(r.ref_rms_velocity_deg_s, 1e-12)
        out.append(
            f"{r.controller} {r.scenario}/{r.joint}, {side} the thesis: {r.mse_deg2:.3g} vs "
            f"{r.thesis_mse_deg2:.3g} deg² ({r.ratio_to_thesis:.2g}×). Our error fits "
            f"e ≈ {r.lag_s:.3g} s·θ̇_des + {r.accel_s2:.3g} s²·θ̈_des (the {kind} term dominates; "
            f"θ̈_des carries {100 * r.share_accel:.0f} % of the MSE); the thesis's value is a pure "
            f"lag of {lag_thesis:.3g} s."
            + _first_half(r, tol)
            + _same_row_elsewhere(like, r)
            + (f" {design_notes[r.controller]}" if r.controller in design_notes else "")
        )
    return out


def _same_row_elsewhere(like: pd.DataFrame, r) -> str:
    """The same scenario and joint of the other like-for-like controllers, whole run against
    first half, each as a ratio to the thesis's value: whether the duration moves them all
    alike (a controller with fixed gains, the PID, cannot be tuned towards the thesis)."""
    if not np.isfinite(r.mse_first_half_deg2):
        return ""
    other = like[
        (like.scenario == r.scenario)
        & (like.joint == r.joint)
        & (like.controller != r.controller)
        & like.thesis_mse_deg2.notna()
        & np.isfinite(like.mse_first_half_deg2)
    ]
    if not len(other):
        return ""
    parts = [
        f"{o.controller} {o.mse_deg2 / o.thesis_mse_deg2:.2g}× → "
        f"{o.mse_first_half_deg2 / o.thesis_mse_deg2:.2g}×"
        for o in other.itertuples()
    ]
    return (
        " The other runs in the thesis's reading, same scenario and joint, whole run → first "
        "half, against the thesis: " + "; ".join(parts) + "."
    )


def _first_half(r, tol: float) -> str:
    """The row's MSE over the first half of its run (a run of half the duration, the thesis
    not stating its own); nothing for a run too short to have one. The horizon is offered as
    a cause only where the first half comes within ``tol`` of the thesis's value."""
    h = r.mse_first_half_deg2
    if not np.isfinite(h):
        return ""
    ratio = h / r.thesis_mse_deg2
    text = (
        f" Over the first {r.first_half_s:g} s of the run the MSE is {h:.3g} deg² "
        f"({ratio:.2g}× the thesis's value)."
    )
    if not 1 / tol <= ratio <= tol:
        return text + (
            f" That is not within {tol:g}× of the thesis either: the duration does not explain "
            "this row."
        )
    peak, peak_half = r.peak_velocity_rad_s, r.peak_velocity_first_half_rad_s
    if np.isfinite(peak) and peak > THESIS_REACHED_SPEED_RAD_S:
        text += (
            f" The joint reaches |θ̇| = {peak:.2g} rad/s over the run ({peak_half:.2g} within "
            f"the first half), where the thesis reports its runs reached ±"
            f"{THESIS_REACHED_SPEED_RAD_S:g} rad/s (§8): consistent with runs shorter than the "
            f"{2 * r.first_half_s:.0f} s simulated here (docs/simulation.md fixes the duration; the thesis "
            "does not state it)."
        )
    return text


def verdicts(tables: dict[str, pd.DataFrame], spec) -> dict[str, str]:
    """One short computed paragraph per table (the claims are in :func:`summary_claims`)."""
    v = {}
    mse = tables.get("mse")
    if mse is not None and len(mse):
        n_like = int(mse.like_for_like.sum())
        div = mse[mse.diverged]
        like = f", {n_like} like for like with the thesis" if spec.thesis_comparison else ""
        v["mse"] = f"{len(mse)} rows{like}." + (
            " Diverged: "
            + _fmt_list(sorted({f"{r.scenario}/{r.controller}" for r in div.itertuples()}))
            + "."
            if len(div)
            else ""
        )
    est = tables.get("estimation_error")
    if est is not None and len(est):
        faulted = est.dropna(subset=["mean_pct"])
        parts = []
        for (sc, tq), g in faulted.groupby(["scenario", "torque"]):
            best = g.loc[g.mean_pct.idxmin()]
            th = g.thesis_mean_pct.iloc[0]
            parts.append(
                f"{sc}/{tq}: best {best.controller} ({best.estimator}) {best.mean_pct:.2f} %"
                + ("" if math.isnan(th) else f" vs thesis {th:.2f} %")
            )
        v["estimation_error"] = ("; ".join(parts) if parts else "No faulted torque") + "."
    step = tables.get("step_maxima")
    if step is not None and len(step):
        cons = step.drop_duplicates(["variant", "constraints"])
        v["step_maxima"] = (
            "Constraints per tuning: "
            + "; ".join(f"{r.variant or r.controller}: {r.constraints}" for r in cons.itertuples())
            + "."
        )
    obs = tables.get("observer_error")
    if obs is not None and len(obs):
        gmax = obs.groupby("observer").rms_rad_s.max()
        v["observer_error"] = (
            "Worst RMS per observer: "
            + ", ".join(f"{k} {val:.3g} rad/s" for k, val in gmax.items())
            + "."
        )
    lim = tables.get("limits")
    if lim is not None and len(lim):
        bad = lim[~lim.limits_ok.astype(bool)]
        v["limits"] = (
            f"{len(bad)} of {len(lim)} runs leave a limit (a position only beyond the "
            f"{TRACKING_TOLERANCE_DEG:g} deg tracking tolerance)."
            if len(bad)
            else f"All {len(lim)} runs stay inside their limits."
        )
    loads = tables.get("loads")
    if loads is not None and len(loads):
        parts = []
        for sc, g in loads.groupby("scenario", sort=False):
            best = g.loc[(g.mse_theta1_deg2 + g.mse_theta2_deg2).idxmin()]
            part = f"{sc}: best {best.controller} {best.mse_theta1_deg2:.3g}/{best.mse_theta2_deg2:.3g} deg²"
            left = g.dropna(subset=["left_at_s"])
            if len(left):
                part += ", the load left at " + ", ".join(
                    f"{r.left_at_s:.2f} s ({r.controller})" for r in left.itertuples()
                )
            parts.append(part)
        v["loads"] = "; ".join(parts) + "."
    pb = tables.get("premise_bounds")
    if pb is not None and len(pb):
        parts = []
        for r in pb.itertuples():
            if np.isnan(r.thesis_lower) or np.isnan(r.thesis_upper):
                continue
            parts.append(
                f"{r.premise}: ours [{r.lower:.4g}, {r.upper:.4g}] vs thesis "
                f"[{r.thesis_lower:.4g}, {r.thesis_upper:.4g}]"
            )
        if parts:
            v["premise_bounds"] = "; ".join(parts) + "."
    return v


def limit_flags(limit_rows: pd.DataFrame, details: dict[str, list[str]]) -> list[str]:
    """One line per run that leaves a limit: ``scenario/controller: what, where, when``."""
    out = []
    for r in limit_rows.itertuples():
        if r.limits_ok:
            continue
        key = f"{r.scenario}/{r.controller}"
        out.append(f"{key}: " + "; ".join(details.get(key, ["a limit is exceeded"])))
    return out


def assumptions(runs: list) -> list[str]:
    """The modelling choices of these runs, rendered from their resolved configs.

    One line per setting, stated once: with one value, the value; with several, each value
    with the designs, observers or controllers it belongs to (so a line never goes stale when a
    config changes, and nothing repeats per controller).
    """
    lines: dict[str, dict[str, set]] = {}

    def add(key: str, value: str, who: str = "") -> None:
        lines.setdefault(key, {}).setdefault(value, set()).add(who)

    for r in runs:
        sc, ctrl, syn, rob = r.scenario, r.controller, r.synthesis, r.robot
        if sc.reference.kind != "step":
            add("Duration of the tracking scenarios", f"{sc.duration:g} s")
        m = sc.fault.magnitude
        if m.kind == "trapezoid":
            amount = f"{m.mass:g} kg" if m.mass is not None else f"{m.magnitude:g} N"
            off = "" if m.t_off is None else f", off at {m.t_off:g} s"
            add(
                "Fault",
                f"{amount} on at {m.t_on:g} s{off} ({m.rise:g} s / {m.fall:g} s raised-cosine edges)",
                sc.name,
            )
        elif m.kind == "table":
            n = len(m.samples.t)
            add(
                "Fault",
                f"table of {n} samples over {m.samples.t[0]:g}–{m.samples.t[-1]:g} s"
                + (f" ({m.csv})" if m.csv else "")
                + f", linear between samples, {m.after_end} after the last",
                sc.name,
            )
        elif m.kind == "scenario2":
            add(
                "Fault",
                f"|F| = {m.slope:g}·(t − {m.t_on:g}) + {m.amplitude:g}·sinc from {m.t_on:g} s, "
                f"φ = {sc.fault.orientation.phi_deg:g}° + {sc.fault.orientation.amplitude_deg:g}°·"
                f"sin({sc.fault.orientation.omega:g} t)",
                sc.name,
            )
        add(
            "Plant integration",
            f"RK4, {sc.substeps} sub-steps per {syn.ts * 1e3:g} ms sample",
            sc.name,
        )
        add("Measurement noise σ [θ̇2, θ1, θ2]", str(list(sc.noise.sigma)))
        add("Torque limit", " / ".join(f"±{v:g}" for v in rob.torque_limits) + " N·m")
        add("TS premises", syn.premises)
        add("Apkarian filter gain ψ", f"{syn.psi_value:g} 1/s")
        add("Bryson exponent", f"{syn.weights.exponent:g}")
        if ctrl.observer.startswith("ruio"):
            direction = syn.ruio.fault_direction if ctrl.observer == "ruio" else ctrl.observer[5:]
            add(
                "RUIO fault direction",
                f"{direction}, {syn.ruio.region.describe()}",
                ctrl.observer,
            )
        add(
            "Integral states",
            "Σ e·Ts (rad·s, Table 7.2's scale)"
            if syn.integral == "time"
            else "Σ e per sample (eq. 4.10, rad)",
        )
        if ctrl.observer == "pio":
            add("TS PI observer disk", syn.pio.region.describe().removeprefix("disk "))
        if ctrl.law == "pd":
            add(
                "PD baseline gains",
                f"Kp = {list(ctrl.pd.P)}·{ctrl.pd.kp_per_unit:g} N·m/rad, "
                f"Kd = {list(ctrl.pd.D)}·{ctrl.pd.kd_per_unit:g} N·m·s/rad",
                ctrl.name,
            )
        add("Reference reading", ctrl.reference, ctrl.name)
    out = []
    for key, values in sorted(lines.items()):
        if len(values) == 1:
            out.append(f"{key}: {next(iter(values))}.")
            continue
        parts = [
            v + (f" ({', '.join(sorted(w for w in who if w))})" if any(who) else "")
            for v, who in sorted(values.items())
        ]
        out.append(f"{key}: " + "; ".join(parts) + ".")
    return out


def split_columns(df: pd.DataFrame, max_columns: int = 12) -> list[pd.DataFrame]:
    """``df`` as tables of at most ``max_columns`` columns, each repeating the key columns.

    The key columns are the leading non-numeric ones (scenario, controller, joint …), so that
    every part reads on its own; a table narrow enough comes back whole.
    """
    if len(df.columns) <= max_columns:
        return [df]
    keys = []
    for c in df.columns:
        if pd.api.types.is_numeric_dtype(df[c]) or pd.api.types.is_bool_dtype(df[c]):
            break
        keys.append(c)
    keys = keys[: max(1, max_columns // 2)]
    rest = [c for c in df.columns if c not in keys]
    width = max(1, max_columns - len(keys))
    n = math.ceil(len(rest) / width)
    size = math.ceil(len(rest) / n)  # parts of even width
    return [df[keys + rest[k : k + size]] for k in range(0, len(rest), size)]


def _title(name: str, thesis: bool = True) -> tuple[str, str]:
    """A table's title and explanation; without the thesis comparison, no "beside Table …"."""
    title, expl = TABLE_INFO.get(name, (name.replace("_", " ").capitalize(), ""))
    if not thesis:
        title = "Summary: the claims, measured" if name == "summary" else title
        title = re.sub(r" beside Tables? [\d.–, ]+$", "", title)
        # the sentences about the thesis's columns, which such a report does not show
        expl = re.sub(r" ?'like_for_like' rows [^;.]*[;.]", "", expl).strip()
    return title, expl


#: Columns that compare a row with the thesis's numbers: shown only in a report that makes that
#: comparison (the CSV tables keep them, so that every experiment's tables share one schema).
_THESIS_COLUMNS = ("like_for_like", "ratio_to_thesis")


def _shown(df: pd.DataFrame, thesis: bool) -> pd.DataFrame:
    """``df`` as a report shows it: without the thesis columns unless the thesis is compared."""
    if thesis:
        return df
    drop = [c for c in df.columns if c.startswith("thesis_") or c in _THESIS_COLUMNS]
    return df.drop(columns=drop)


def _status_md(v: str) -> str:
    return {"pass": "✓ pass", "fail": "✗ fail", "info": "ℹ info"}.get(v, v)


def _summary_groups(summary: pd.DataFrame):
    """(group title, its claims without the group column) in :data:`GROUPS` order."""
    for key, title in GROUPS.items():
        g = summary[summary.group == key]
        if len(g):
            yield key, title, g.drop(columns="group")


def _parts(df: pd.DataFrame) -> list[tuple[str, pd.DataFrame]]:
    """A wide table's parts with their labels ("" for a table shown whole)."""
    parts = split_columns(df)
    if len(parts) == 1:
        return [("", parts[0])]
    return [(f"Part {k} of {len(parts)}", p) for k, p in enumerate(parts, start=1)]


def render_markdown(
    tables: dict[str, pd.DataFrame],
    verdict: dict[str, str],
    figures: list[tuple[Path, str]],
    missing: list[str],
    title: str,
    assumption_lines: list[str],
    summary: pd.DataFrame | None = None,
    explanations: list[str] | None = None,
    flags: list[str] | None = None,
    thesis: bool = True,
    undrawn: list[str] | None = None,
) -> str:
    """The Markdown report; figure links are relative to the report's folder.

    It opens with the verdict (:func:`headline`), then the claims by group, then every table
    (split into parts no wider than :func:`split_columns` allows).
    ``figures``: (path, caption) pairs; ``undrawn``: the listed figures with nothing to show.
    """
    out = [f"# {title}", ""]
    if summary is not None and len(summary):
        out += [f"**Verdict.** {headline(summary)}", ""]
    out += ["Generated by `tiago-ftc evaluate`; every number is computed.", ""]
    if missing:
        out += ["**Missing runs:** " + ", ".join(missing), ""]
    if summary is not None and len(summary):
        t, expl = _title("summary", thesis)
        out += [f"## {t}", "", expl, ""]
        for _, gtitle, g in _summary_groups(summary):
            df = g.assign(status=g.status.map(_status_md))
            out += [f"### {gtitle}", "", markdown_table(df), ""]
    if explanations:
        out += ["### Rows beyond the tolerance, and why", ""] + [f"- {e}" for e in explanations]
        out += [""]
    if flags:
        out += ["### Limits left, per run", ""] + [f"- {f}" for f in flags] + [""]
    for name, df in tables.items():
        if not len(df):  # e.g. no tracking runs in a step-test experiment
            continue
        t, expl = _title(name, thesis)
        said = [verdict[name], ""] if verdict.get(name) else []
        out += [f"## {t}", "", expl, "", *said]
        for label, part in _parts(_shown(df, thesis)):
            out += ([f"*{label}*", ""] if label else []) + [markdown_table(part), ""]
    out += (
        ["## Assumptions where the thesis is silent", ""]
        + [f"- {a}" for a in assumption_lines]
        + [""]
    )
    out += ["## Figures", ""]
    if undrawn:
        out += [_undrawn_line(undrawn), ""]
    for f, caption in figures:
        out += [f"![{caption or f.stem}](figures/{f.name})", "", f"*{caption or f.stem}*", ""]
    return "\n".join(out)


def _undrawn_line(undrawn: list[str]) -> str:
    return (
        "Not drawn, nothing to show (none of their runs or designs exist): "
        + ", ".join(undrawn)
        + "."
    )


# Over 100 lines on purpose: one page written top to bottom, its parts in the order the report
# shows them, each a few lines of markup.
def render_html(
    tables: dict[str, pd.DataFrame],
    verdict: dict[str, str],
    images: dict[str, tuple[bytes, str]],
    missing: list[str],
    title: str,
    assumption_lines: list[str],
    summary: pd.DataFrame | None = None,
    explanations: list[str] | None = None,
    flags: list[str] | None = None,
    thesis: bool = True,
    undrawn: list[str] | None = None,
) -> str:
    """Self-contained HTML: verdict and contents first, then the claims by group, the tables
    inline (split as in :func:`render_markdown`), the figures embedded as base64 PNG.

    ``images``: stem → (PNG bytes, caption).
    """
    css = (
        "body{font-family:sans-serif;max-width:1150px;margin:2em auto;color:#222;line-height:1.4}"
        "table{border-collapse:collapse;font-size:12px;margin-bottom:1em}"
        "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}th{background:#f2f2f2}"
        "td.claim,td.detail,td.tolerance,td.measured{text-align:left}"
        ".pass{background:#cfe3f3;font-weight:bold}.fail{background:#f6d5b9;font-weight:bold}"
        ".info{background:#eee}p.expl{color:#555;font-style:italic}"
        "p.verdict{background:#f7f7f7;border-left:4px solid #777;padding:0.6em 1em}"
        "img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}"
        "figcaption{font-size:13px;color:#333;margin-bottom:1.5em}"
        ".wide{overflow-x:auto}nav ol{columns:2}"
    )
    esc = html.escape
    has_summary = summary is not None and len(summary)
    sections = []  # (anchor, title) for the contents
    if has_summary:
        sections.append(("summary", _title("summary", thesis)[0]))
    sections += [(name, _title(name, thesis)[0]) for name, df in tables.items() if len(df)]
    sections += [("assumptions", "Assumptions where the thesis is silent"), ("figures", "Figures")]
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(title)}</title>"
        f"<style>{css}</style></head><body><h1>{esc(title)}</h1>"
    ]
    if has_summary:
        parts.append(f"<p class='verdict'><b>Verdict.</b> {esc(headline(summary))}</p>")
    parts.append("<p>Generated by <code>tiago-ftc evaluate</code>; every number is computed.</p>")
    parts.append(
        "<nav id='contents'><h2>Contents</h2><ol>"
        + "".join(f"<li><a href='#{esc(a)}'>{esc(t)}</a></li>" for a, t in sections)
        + "</ol></nav>"
    )
    if missing:
        parts.append("<p><b>Missing runs:</b> " + esc(", ".join(missing)) + "</p>")
    if has_summary:
        t, expl = _title("summary", thesis)
        parts.append(f"<section id='summary'><h2>{esc(t)}</h2><p class='expl'>{esc(expl)}</p>")
        for key, gtitle, g in _summary_groups(summary):
            parts.append(f"<h3 id='claims-{key}'>{esc(gtitle)}</h3>")
            parts.append("<table><tr>" + "".join(f"<th>{c}</th>" for c in g.columns) + "</tr>")
            for r in g.itertuples(index=False):
                cells = []
                for c, v in zip(g.columns, r, strict=True):
                    cls = v if c == "status" else c
                    text = _status_md(v) if c == "status" else v
                    cells.append(f"<td class='{esc(str(cls))}'>{esc(str(text))}</td>")
                parts.append("<tr>" + "".join(cells) + "</tr>")
            parts.append("</table>")
        if explanations:
            parts.append("<h3>Rows beyond the tolerance, and why</h3><ul>")
            parts += [f"<li>{esc(e)}</li>" for e in explanations]
            parts.append("</ul>")
        if flags:
            parts.append("<h3>Limits left, per run</h3><ul>")
            parts += [f"<li>{esc(f)}</li>" for f in flags]
            parts.append("</ul>")
        parts.append("</section>")
    for name, df in tables.items():
        if not len(df):
            continue
        t, expl = _title(name, thesis)
        parts.append(f"<h2 id='{esc(name)}'>{esc(t)}</h2><p class='expl'>{esc(expl)}</p>")
        parts.append(f"<p>{esc(verdict.get(name, ''))}</p>")
        for label, part in _parts(_shown(df, thesis)):
            if label:
                parts.append(f"<p><i>{esc(label)}</i></p>")
            parts.append("<div class='wide'>")
            parts.append(
                part.to_html(index=False, na_rep="—", float_format=lambda x: _fmt(float(x)))
            )
            parts.append("</div>")
    parts.append("<h2 id='assumptions'>Assumptions where the thesis is silent</h2><ul>")
    parts += [f"<li>{esc(a)}</li>" for a in assumption_lines]
    parts.append("</ul><h2 id='figures'>Figures</h2>")
    if undrawn:
        parts.append(f"<p>{esc(_undrawn_line(undrawn))}</p>")
    for n, (stem, (png, caption)) in enumerate(images.items(), start=1):
        b64 = base64.b64encode(png).decode()
        parts.append(
            f"<figure id='fig-{esc(stem)}'><img alt='{esc(caption or stem)}' "
            f"src='data:image/png;base64,{b64}'>"
            f"<figcaption>Figure {n}. {esc(caption or stem)}</figcaption></figure>"
        )
    parts.append("</body></html>")
    return "\n".join(parts)
