"""Tidy tables of SPEC §12.3 from loaded runs (pure: DataFrames in, DataFrames out)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from tiago_ftc.evaluate.metrics import estimation_error, mse_deg2, observer_error, state_maxima
from tiago_ftc.evaluate.thesis import (
    STEP_QUANTITIES,
    THESIS_ESTIMATION,
    THESIS_MSE,
    THESIS_STEP_MAXIMA,
)

__all__ = [
    "mse_table",
    "estimation_table",
    "observer_table",
    "step_maxima_table",
    "premise_table",
]


def _nan(x):
    return np.nan if x is None else x


def mse_table(runs: dict, thesis: bool = True) -> pd.DataFrame:
    """``scenario, controller, joint, mse_deg2, thesis_mse_deg2, thesis_complete_mse_deg2, diverged``."""
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        if r.scenario.reference.kind == "step":
            continue
        d = r.data
        for j in (1, 2):
            joint = f"theta{j}"
            rows.append(
                {
                    "scenario": sc,
                    "controller": ctrl,
                    "joint": joint,
                    "mse_deg2": mse_deg2(d[joint], d[f"{joint}_des"]),
                    "thesis_mse_deg2": THESIS_MSE.get((sc, ctrl, joint), np.nan)
                    if thesis
                    else np.nan,
                    "thesis_complete_mse_deg2": THESIS_MSE.get((sc, "complete", joint), np.nan)
                    if thesis
                    else np.nan,
                    "diverged": r.record.diverged,
                }
            )
    return pd.DataFrame(rows)


def estimation_table(runs: dict, thesis: bool = True) -> pd.DataFrame:
    """``scenario, controller, torque, mean_pct, max_pct, peak_normalised_pct, thesis_*``.

    Only controllers with a fault estimator; "—" (NaN) where the true torque is identically zero.
    """
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        est = r.controller.estimator
        if est == "none":
            continue
        d = r.data
        for k in (1, 2):
            e = estimation_error(d[f"f{k}"], d[f"f{k}_hat"])
            th = (
                THESIS_ESTIMATION.get((sc, f"f{k}"), (np.nan, np.nan))
                if thesis
                else (np.nan, np.nan)
            )
            rows.append(
                {
                    "scenario": sc,
                    "controller": ctrl,
                    "estimator": est,
                    "torque": f"f{k}",
                    "mean_pct": _nan(e["mean_pct"]),
                    "max_pct": _nan(e["max_pct"]),
                    "peak_normalised_pct": _nan(e["peak_normalised_pct"]),
                    "thesis_mean_pct": th[0],
                    "thesis_max_pct": th[1],
                }
            )
    return pd.DataFrame(rows)


def observer_table(runs: dict) -> pd.DataFrame:
    """``scenario, controller, observer, rms_rad_s, max_rad_s`` of θ̂̇1 − θ̇1."""
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        obs = r.controller.observer
        if obs == "none":
            continue
        d = r.data
        e = observer_error(d["dtheta1"], d["dtheta1_hat"])
        rows.append(
            {
                "scenario": sc,
                "controller": ctrl,
                "observer": obs,
                "rms_rad_s": e["rms"],
                "max_rad_s": e["max"],
            }
        )
    return pd.DataFrame(rows)


def step_maxima_table(runs: dict, thesis: bool = True) -> pd.DataFrame:
    """Maxima of every augmented state and input in the step tests (Table 7.2), tidy."""
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        if r.scenario.reference.kind != "step":
            continue
        variant = r.controller.variant or ctrl
        d = r.data
        m = state_maxima(
            {
                "xI_theta1": np.rad2deg(d["xI1"]),
                "xI_theta2": np.rad2deg(d["xI2"]),
                "dtheta": np.concatenate([d["dtheta1"], d["dtheta2"]]),
                "theta1": np.rad2deg(d["theta1"]),
                "theta2": np.rad2deg(d["theta2"]),
                "tau": np.concatenate([d["tauf1"], d["tauf2"]]),
                "u_f": np.concatenate([d["uf1"], d["uf2"]]),
            }
        )
        thesis_row = THESIS_STEP_MAXIMA.get(variant) if thesis else None
        for i, (q, unit) in enumerate(STEP_QUANTITIES):
            rows.append(
                {
                    "scenario": sc,
                    "variant": variant,
                    "quantity": q,
                    "unit": unit,
                    "max": m[q],
                    "thesis_max": thesis_row[i] if thesis_row else np.nan,
                }
            )
    return pd.DataFrame(rows)


def premise_table(
    ts_model, thesis_bounds: dict[str, tuple[float, float]], kind: str
) -> pd.DataFrame:
    """Premise bounds beside the thesis's Table 3.4 (both premise conventions).

    Parameters
    ----------
    ts_model : TSModel
        Gives the bounds the synthesis used.
    thesis_bounds : dict
        Table 3.4: ``{"z1": (lo, hi), "z2": (lo, hi)}`` for z1 = M11, z2 = C21·θ̇1.
    kind : {"exact", "thesis"}
        Premises the synthesis used.
    """
    lo, hi = np.asarray(ts_model.lower), np.asarray(ts_model.upper)
    if kind == "exact":
        m11 = (1.0 / hi[0], 1.0 / lo[0])
        zeta1_thesis = (1.0 / thesis_bounds["z1"][1], 1.0 / thesis_bounds["z1"][0])
        rows = [("zeta1 = 1/M11", "1/(kg·m²)", lo[0], hi[0], *zeta1_thesis)]
    else:
        m11 = (lo[0], hi[0])
        rows = []
    rows.insert(0, ("z1 = M11", "kg·m²", m11[0], m11[1], *thesis_bounds["z1"]))
    rows.append(("z2 = C21*dtheta1", "kg·m²/s", lo[1], hi[1], *thesis_bounds["z2"]))
    return pd.DataFrame(
        rows, columns=["premise", "unit", "lower", "upper", "thesis_lower", "thesis_upper"]
    )
