"""Summary of a sweep: percentiles, failure rates, worst cases as scenarios, figures."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from tiago_ftc.config.sweep import DIMENSIONS, apply_parameters  # noqa: E402
from tiago_ftc.errors import ConfigError  # noqa: E402
from tiago_ftc.evaluate.batch import LIMIT_FLAGS  # noqa: E402
from tiago_ftc.io import atomic_write, atomic_write_text, to_jsonable  # noqa: E402
from tiago_ftc.pipeline.figures import save_figure  # noqa: E402
from tiago_ftc.pipeline.sweep import read_shards, write_table  # noqa: E402

__all__ = ["summarise_sweep", "failure_flags", "SUMMARY_METRICS"]

SUMMARY_METRICS = [
    "mse_theta1_deg2",
    "mse_theta2_deg2",
    "max_err_theta2_deg",
    "f2_mean_pct",
    "dtheta1_rms",
]


def failure_flags(df: pd.DataFrame, threshold: float) -> pd.Series:
    """A run fails when it diverged or either joint's MSE exceeds ``threshold`` deg²."""
    return df.diverged.astype(bool) | (
        df[["mse_theta1_deg2", "mse_theta2_deg2"]].max(axis=1) > threshold
    )


# Over 100 lines on purpose: every summary file of a sweep written from one loaded table.
def summarise_sweep(directory: Path) -> dict:
    """Write ``summary/`` (JSON, CSV, worst-case scenario YAMLs, figures) of a sweep folder."""
    directory = Path(directory)
    meta_f = directory / "sweep.json"
    if not meta_f.is_file():
        raise ConfigError("not a sweep folder (no sweep.json)", file=str(directory))
    meta = json.loads(meta_f.read_text())
    df = read_shards(directory)
    if df.empty:
        raise ConfigError("the sweep has no finished shards yet", file=str(directory))
    cfg = meta["config"]
    thr = cfg["failure_mse_deg2"]
    df["failed"] = failure_flags(df, thr)
    dims = sorted(cfg["dimensions"])
    sdir = directory / "summary"
    pct_rows = []
    for ctrl, g in df.groupby("controller", sort=False):
        for m in SUMMARY_METRICS:
            v = g[m].dropna()
            if v.empty:
                continue
            pct_rows.append(
                {
                    "controller": ctrl,
                    "metric": m,
                    "p5": v.quantile(0.05),
                    "p50": v.median(),
                    "p95": v.quantile(0.95),
                    "max": v.max(),
                    "mean": v.mean(),
                }
            )
    pct = pd.DataFrame(pct_rows)
    atomic_write(
        sdir / "percentiles.csv", lambda p: pct.to_csv(p, index=False, float_format="%.6g")
    )
    if cfg.get("format") == "parquet":  # typed twins for pandas/DuckDB/Polars
        write_table(sdir / "percentiles.parquet", pct)
    rates = df.groupby("controller", sort=False).agg(
        runs=("run", "size"), failures=("failed", "sum"), diverged=("diverged", "sum")
    )
    rates["failure_rate"] = rates.failures / rates.runs
    # shards written before the limit flags existed lack them
    flags = [c for c in ("limits_ok", *LIMIT_FLAGS) if c in df]
    limits = {
        str(c): {f: float(g[f].astype(bool).mean()) for f in flags}
        for c, g in df.groupby("controller", sort=False)
    }
    worst = {}
    for ctrl, g in df.groupby("controller", sort=False):
        g = g.assign(score=g[["mse_theta1_deg2", "mse_theta2_deg2"]].max(axis=1)).sort_values(
            "score", ascending=False
        )
        items = []
        for rank, row in enumerate(g.head(cfg["worst"]).to_dict("records"), start=1):
            params = {k: float(row[k]) for k in dims}
            scen = apply_parameters(
                meta["base_scenario"], params, int(row["noise_seed"]), cfg.get("duration")
            )
            scen["name"] = f"{meta['name']}-worst-{ctrl}-{rank}"
            scen["description"] = (
                f"worst case {rank} of {ctrl} in sweep {meta['name']} (run {row['run']})"
            )
            path = sdir / "worst" / f"{ctrl}-{rank}.yaml"
            atomic_write_text(
                path,
                f"# Reproduces run {row['run']} of sweep {meta['name']} ({meta['key'][:10]}).\n"
                + yaml.safe_dump(scen, sort_keys=False),
            )
            items.append(
                {
                    "rank": rank,
                    "run": int(row["run"]),
                    "controller": ctrl,
                    "params": params,
                    "scenario": str(path),
                    "noise_seed": int(row["noise_seed"]),
                    "mse_deg2": [float(row["mse_theta1_deg2"]), float(row["mse_theta2_deg2"])],
                    "diverged": bool(row["diverged"]),
                }
            )
        worst[ctrl] = items
    first_fail = _first_failing(
        df,
        "fault.mass"
        if "fault.mass" in dims
        else ("fault.magnitude" if "fault.magnitude" in dims else None),
    )
    figs = _figures(df, cfg, sdir, thr)
    summary = {
        "name": meta["name"],
        "key": meta["key"],
        "runs": int(df.run.nunique()),
        "rows": len(df),
        "failure_threshold_mse_deg2": thr,
        "failure_rate": {c: float(r.failure_rate) for c, r in rates.iterrows()},
        "failures": {c: int(r.failures) for c, r in rates.iterrows()},
        "diverged": {c: int(r.diverged) for c, r in rates.iterrows()},
        # share of runs with each limit flag (docs/fidelity.md): limits_ok, position_exceeded, …
        "limits": limits,
        "first_failure": first_fail,
        "worst": worst,
        "percentiles": str(sdir / "percentiles.csv"),
        **(
            {"percentiles_parquet": str(sdir / "percentiles.parquet")}
            if cfg.get("format") == "parquet"
            else {}
        ),
        "figures": [str(f) for f in figs],
    }
    atomic_write_text(sdir / "summary.json", json.dumps(to_jsonable(summary), indent=2))
    return summary


def _first_failing(df: pd.DataFrame, dim: str | None) -> dict:
    """Per controller: the smallest swept value of ``dim`` at which a run fails, and where at
    least half of the runs fail.

    One definition for both, on the runs' own values: ``smallest_failing`` is the smallest
    value of a failed run; ``half_failing_from`` is the smallest value of a failed run in the
    first of ten equal bins of ``dim`` where at least half of the runs fail (so it is never
    below ``smallest_failing``, as a bin edge could be).
    """
    if dim is None:
        return {}
    out = {}
    edges = np.linspace(df[dim].min(), df[dim].max(), 11)
    for ctrl, g in df.groupby("controller", sort=False):
        failed = g[g.failed]
        idx = np.clip(np.digitize(g[dim], edges) - 1, 0, 9)
        rate = pd.Series(g.failed.values).groupby(idx).mean()
        half = [i for i, r in rate.items() if r >= 0.5]
        in_bin = g[dim][(idx == half[0]) & g.failed.values] if half else g[dim].iloc[:0]
        out[ctrl] = {
            "dimension": dim,
            "smallest_failing": float(failed[dim].min()) if len(failed) else None,
            "half_failing_from": float(in_bin.min()) if len(in_bin) else None,
            "bins": [
                {"from": float(edges[i]), "to": float(edges[i + 1]), "failure_rate": float(r)}
                for i, r in rate.items()
            ],
        }
    return out


def _axis_label(dim: str) -> str:
    """``fault.mass [kg]``: a swept dimension with its unit (:data:`DIMENSIONS`), if it has one."""
    meaning = DIMENSIONS.get(dim, "")
    unit = meaning.split(" — ")[0] if " — " in meaning else ""
    return f"{dim} [{unit}]" if unit and unit != "×" else dim


def _figures(df: pd.DataFrame, cfg: dict, sdir: Path, thr: float) -> list[Path]:
    figs = []
    ctrls = list(dict.fromkeys(df.controller))
    mdim = (
        "fault.mass"
        if "fault.mass" in df
        else ("fault.magnitude" if "fault.magnitude" in df else None)
    )
    if mdim:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharex=True)
        for c in ctrls:
            g = df[df.controller == c]
            for ax, m in zip(axes, ("mse_theta1_deg2", "mse_theta2_deg2"), strict=True):
                ax.semilogy(g[mdim], np.maximum(g[m], 1e-8), ".", ms=3, label=c)
        for ax, j in zip(axes, (1, 2), strict=True):
            ax.axhline(thr, color="k", lw=0.8, ls="--", label="failure threshold")
            ax.set_xlabel(_axis_label(mdim))
            ax.set_ylabel(f"θ{j} MSE [deg²]")
            ax.grid(True, lw=0.3)
            ax.legend(fontsize=7)
        fig.suptitle(f"Tracking MSE against the fault — sweep {cfg['name']}")
        fig.tight_layout()
        figs.append(save_figure(fig, sdir / "mse_vs_fault")[0])
    if cfg.get("heatmap"):
        dx, dy = cfg["heatmap"]
        # constrained layout: the colour bar shares the row, and no axis label runs into the
        # next panel; the panels share their axes, so only the first carries the y label
        fig, axes = plt.subplots(
            1,
            len(ctrls),
            figsize=(4.2 * len(ctrls), 3.8),
            squeeze=False,
            sharex=True,
            sharey=True,
            layout="constrained",
        )
        ex = np.linspace(df[dx].min(), df[dx].max(), 9)
        ey = np.linspace(df[dy].min(), df[dy].max(), 9)
        for ax, c in zip(axes[0], ctrls, strict=True):
            g = df[df.controller == c]
            tot, _, _ = np.histogram2d(g[dx], g[dy], bins=[ex, ey])
            bad, _, _ = np.histogram2d(g[dx][g.failed], g[dy][g.failed], bins=[ex, ey])
            with np.errstate(invalid="ignore", divide="ignore"):
                rate = np.where(tot > 0, bad / tot, np.nan)
            im = ax.pcolormesh(ex, ey, rate.T, vmin=0, vmax=1, cmap="cividis")
            ax.set_title(c, fontsize=9)
            ax.set_xlabel(_axis_label(dx))
        axes[0][0].set_ylabel(_axis_label(dy))
        fig.colorbar(im, ax=axes[0].tolist(), label="failure rate")
        fig.suptitle("Failure rate over two swept dimensions (white: no run in the cell)")
        figs.append(save_figure(fig, sdir / "heatmap")[0])
    fig, ax = plt.subplots(figsize=(7, 4))
    for c in ctrls:
        v = np.sort(
            df[df.controller == c][["mse_theta1_deg2", "mse_theta2_deg2"]].max(axis=1).values
        )
        ax.semilogx(np.maximum(v, 1e-8), np.arange(1, len(v) + 1) / len(v), label=c)
    ax.axvline(thr, color="k", lw=0.8, ls="--", label="failure threshold")
    ax.set_xlabel("max joint MSE [deg²]")
    ax.set_ylabel("fraction of runs ≤")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Distribution of tracking errors")
    fig.tight_layout()
    figs.append(save_figure(fig, sdir / "error_distribution")[0])
    return figs
