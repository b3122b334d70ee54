"""The evaluate stage: read whatever runs exist in DIR, write tables, figures and the report.

It never simulates. Its outputs are skipped when the hash of its inputs (the run keys, the
synthesis used and the package version) is unchanged.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from tiago_ftc import __version__
from tiago_ftc.errors import ConfigError
from tiago_ftc.evaluate import plots
from tiago_ftc.evaluate.figures import plot_pole_maps, save_figure
from tiago_ftc.evaluate.report import render_html, render_markdown, verdicts
from tiago_ftc.evaluate.tables import (
    FAULT_SCENARIOS,
    estimation_table,
    mse_table,
    observer_table,
    premise_table,
    step_maxima_table,
)
from tiago_ftc.io import atomic_write, atomic_write_text, config_hash
from tiago_ftc.ts.model import THESIS_TABLE_3_4

__all__ = ["EvaluationResult", "load_runs", "evaluate", "EXPECTED_THESIS_RUNS"]

#: The chapter-7 runs the report is built for (what "missing" refers to by default).
EXPECTED_THESIS_RUNS = [
    (sc, c)
    for sc in ("no-fault", "mass-on-top", "time-varying-force")
    for c in ("complete", "complete-pio", "no-integral", "pid")
] + [("step", f"tuning-{v}") for v in ("stable", "identity-lqr", "bryson", "weighted-bryson")]


@dataclass(frozen=True)
class EvaluationResult:
    """What the evaluate stage produced."""

    out: Path
    tables: dict[str, Path]
    figures: list[Path]
    report_md: Path
    report_html: Path
    missing: list[str]
    cached: bool
    n_runs: int
    headline: dict


def load_runs(out: Path) -> dict[tuple[str, str], dict]:
    """Every complete run (CSV + readable sidecar) under ``out/runs``."""
    runs = {}
    root = Path(out) / "runs"
    if not root.is_dir():
        return runs
    for side in sorted(root.glob("*/*.json")):
        csv = side.with_suffix(".csv")
        if not csv.is_file():
            continue
        try:
            meta = json.loads(side.read_text())
        except json.JSONDecodeError:
            continue
        runs[(side.parent.name, side.stem)] = {"meta": meta, "csv": csv}
    return runs


def _inputs_key(runs: dict, synth_hash: str | None) -> str:
    return config_hash(
        {
            "runs": {f"{k[0]}/{k[1]}": r["meta"].get("key") for k, r in sorted(runs.items())},
            "synthesis": synth_hash,
            "version": __version__,
        }
    )


def _synthesis_dir(out: Path, runs: dict) -> Path | None:
    for r in runs.values():
        h = r["meta"].get("resolved_config", {}).get("synthesis_hash")
        if h and (Path(out) / "synthesis" / h).is_dir():
            return Path(out) / "synthesis" / h
    return None


def evaluate(
    out: Path,
    expected: list[tuple[str, str]] | None = None,
    force: bool = False,
    title: str = "tiago-ftc: thesis chapter 7 reproduced",
) -> EvaluationResult:
    """Compute tables, figures and the report from the runs in ``out``.

    Parameters
    ----------
    out : Path
        Results folder (with ``runs/`` and ``synthesis/``).
    expected : list of (scenario, controller), optional
        Runs the report should have; absent ones are listed as missing.
    force : bool
        Recompute even if the inputs are unchanged.

    Raises
    ------
    ConfigError
        No runs in ``out``.
    """
    out = Path(out)
    runs = load_runs(out)
    if not runs:
        raise ConfigError(
            f"no runs found under {out / 'runs'}; run 'tiago-ftc simulate' or "
            "'tiago-ftc run' first",
            key_path="--out",
        )
    expected = EXPECTED_THESIS_RUNS if expected is None else expected
    missing = [f"{s}/{c}" for s, c in expected if (s, c) not in runs]
    sdir = _synthesis_dir(out, runs)
    key = _inputs_key(runs, sdir.name if sdir else None)
    stamp = out / "evaluate.json"
    if not force and stamp.is_file():
        old = json.loads(stamp.read_text())
        if old.get("key") == key and all((out / p).is_file() for p in old.get("outputs", [])):
            return EvaluationResult(
                out,
                {k: out / v for k, v in old["tables"].items()},
                [out / f for f in old["figures"]],
                out / "report.md",
                out / "report.html",
                old["missing"],
                True,
                len(runs),
                old.get("headline", {}),
            )
    for r in runs.values():
        r["data"] = pd.read_csv(r["csv"])

    tables = {
        "mse": mse_table(runs),
        "estimation_error": estimation_table(runs),
        "step_maxima": step_maxima_table(runs),
        "observer_error": observer_table(runs),
    }
    ts_model = None
    if sdir is not None and (sdir / "ts_model.npz").is_file():
        with np.load(sdir / "ts_model.npz", allow_pickle=False) as z:
            ts_model = {k: z[k] for k in z.files}
        kind = json.loads((sdir / "summary.json").read_text())["resolved_config"]["synthesis"][
            "premises"
        ]
        tables["premise_bounds"] = premise_table(ts_model, THESIS_TABLE_3_4, kind)
    else:
        kind = "exact"
        tables["premise_bounds"] = pd.DataFrame(
            columns=["premise", "unit", "lower", "upper", "thesis_lower", "thesis_upper"]
        )

    table_paths = {}
    for name, df in tables.items():
        p = out / "tables" / f"{name}.csv"
        atomic_write(
            p, lambda t, df=df: df.to_csv(t, index=False, float_format="%.6g", lineterminator="\n")
        )
        table_paths[name] = p

    figs = _figures(out, runs, ts_model, kind, sdir)
    verdict = verdicts(tables)
    md = render_markdown(tables, verdict, figs, missing, title)
    atomic_write_text(out / "report.md", md)
    atomic_write_text(out / "report.html", render_html(tables, verdict, figs, missing, title))
    headline = _headline(tables)
    outputs = [str(p.relative_to(out)) for p in table_paths.values()] + [
        str(f.relative_to(out)) for f in figs
    ]
    outputs += ["report.md", "report.html"]
    atomic_write_text(
        stamp,
        json.dumps(
            {
                "key": key,
                "outputs": outputs,
                "missing": missing,
                "headline": headline,
                "tables": {k: str(p.relative_to(out)) for k, p in table_paths.items()},
                "figures": [str(f.relative_to(out)) for f in figs],
            },
            indent=2,
            default=float,
        ),
    )
    return EvaluationResult(
        out,
        table_paths,
        figs,
        out / "report.md",
        out / "report.html",
        missing,
        False,
        len(runs),
        headline,
    )


def _headline(tables: dict[str, pd.DataFrame]) -> dict:
    mse = tables["mse"]
    est = tables["estimation_error"]
    return {
        "mse": mse[["scenario", "controller", "joint", "mse_deg2", "thesis_mse_deg2"]].to_dict(
            "records"
        ),
        "estimation": est[
            ["scenario", "controller", "torque", "mean_pct", "thesis_mean_pct"]
        ].to_dict("records"),
    }


def _figures(
    out: Path, runs: dict, ts_model: dict | None, kind: str, sdir: Path | None
) -> list[Path]:
    fdir = out / "figures"
    paths: list[Path] = []

    def save(fig, stem):
        paths.append(save_figure(fig, fdir / stem)[0])

    step = {
        r["meta"]["resolved_config"]["controller"].get("variant") or c: r
        for (s, c), r in sorted(runs.items())
        if s == "step"
    }
    if step:
        save(plots.fig_step_responses(step), "fig7_01_step_responses")
    sched = runs.get(("time-varying-force", "complete-pio")) or runs.get(
        ("time-varying-force", "complete")
    )
    if sched is not None:
        save(plots.fig_premises(sched, "time-varying-force"), "fig7_02_premises_memberships")
        if ts_model is not None:
            save(
                plots.fig_ts_matrices(sched, ts_model, kind, "time-varying-force"),
                "fig7_03_ts_matrices",
            )
    if sdir is not None:
        ctrl, obs = {}, {}
        for f in sorted(sdir.glob("pdc_*.npz")):
            with np.load(f, allow_pickle=False) as z:
                ctrl[f.stem.removeprefix("pdc_")] = {"poles": z["poles"], "region": z["region"]}
        for name in ("ruio", "pio"):
            if (sdir / f"{name}.npz").is_file():
                with np.load(sdir / f"{name}.npz", allow_pickle=False) as z:
                    obs[name] = {"poles": z["poles"], "region": z["region"]}
        if ctrl or obs:
            save(plot_pole_maps(ctrl, obs), "fig7_04_pole_maps")
    numbers = {"mass-on-top": (6, 7, 8, 9, 10), "time-varying-force": (11, 12, 13, 14, 15)}
    for sc in FAULT_SCENARIOS:
        n = numbers[sc]
        comp = runs.get((sc, "complete"))
        if comp is not None:
            save(plots.fig_states(comp, f"complete, {sc}"), f"fig7_{n[0]:02d}_states_{sc}")
            save(plots.fig_torques(comp, f"complete, {sc}"), f"fig7_{n[1]:02d}_torques_{sc}")
        est = {
            c: runs[(sc, c)] for c in ("complete", "complete-pio", "no-integral") if (sc, c) in runs
        }
        if est:
            save(plots.fig_compensation(est, sc), f"fig7_{n[2]:02d}_compensation_{sc}")
        allc = {
            c: runs[(sc, c)]
            for c in ("complete", "complete-pio", "no-integral", "pid")
            if (sc, c) in runs
        }
        if allc:
            save(plots.fig_errors(allc, sc), f"fig7_{n[3]:02d}_errors_{sc}")
        name = "complete-pio" if (sc, "complete-pio") in runs else "complete"
        best = runs.get((sc, name))
        if best is not None:
            J, axis = _jacobians(best)
            save(plots.fig_force(best, J, axis, f"{name}, {sc}"), f"fig7_{n[4]:02d}_force_{sc}")
    obs_runs = {
        k: r
        for k, r in runs.items()
        if k[0] != "step"
        and r["meta"]["resolved_config"]["controller"].get("observer", "none") != "none"
    }
    if obs_runs:
        save(plots.fig_observer_error(obs_runs), "fig_observer_error")
    return paths


def _jacobians(run: dict) -> tuple[np.ndarray, str]:
    """COG2 Jacobians along a run, from the plant robot of its sidecar (kinematics only)."""
    from tiago_ftc.config.models import RobotConfig
    from tiago_ftc.model.dynamics import HeadDynamics

    cfg = RobotConfig.model_validate(run["meta"]["resolved_config"]["robot"])
    dyn = HeadDynamics.from_config(cfg)
    q = run["data"][["theta1", "theta2"]].values
    J = np.asarray(dyn.fn.fault_jacobian.map(len(q))(q.T))  # (3, 2N)
    return J.reshape(3, len(q), 2).transpose(1, 0, 2), cfg.fault_axis
