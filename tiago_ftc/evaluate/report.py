"""Markdown and self-contained HTML reports: every table beside the thesis's numbers."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["markdown_table", "verdicts", "assumptions", "render_markdown", "render_html"]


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


def verdicts(tables: dict[str, pd.DataFrame], spec) -> dict[str, str]:
    """One paragraph per table, computed from the table's numbers only.

    ``spec`` (:class:`~tiago_ftc.config.experiment.ReportSpec`) names the controllers compared:
    our run of the thesis's scheme, the candidate improvement and the stock baseline.
    """
    v = {}
    mse = tables.get("mse")
    if mse is not None and len(mse):
        parts = []
        with_thesis = mse.dropna(subset=["thesis_mse_deg2"])
        for name, role in ((spec.thesis_controller, "the thesis's scheme"),):
            rows = with_thesis[with_thesis.controller == name]
            if len(rows):
                above = rows[rows.mse_deg2 > rows.thesis_mse_deg2]
                parts.append(
                    f"{name} ({role}) is at or below the thesis's value on "
                    f"{len(rows) - len(above)} of {len(rows)} rows; above it on "
                    + _fmt_list(
                        f"{r.scenario}/{r.joint} ({r.mse_deg2:.3g} vs {r.thesis_mse_deg2:.3g})"
                        for r in above.itertuples()
                    )
                    + "."
                )
        cand = spec.candidate_controller
        rows = mse[(mse.controller == cand) & mse.thesis_complete_mse_deg2.notna()]
        if cand and len(rows):
            bad = rows[~(rows.mse_deg2 <= rows.thesis_complete_mse_deg2)]
            parts.append(
                f"{cand} is at or below the thesis's {spec.thesis_controller} value on "
                f"{len(rows) - len(bad)} of {len(rows)} rows; not on "
                + _fmt_list(f"{r.scenario}/{r.joint}" for r in bad.itertuples())
                + "."
            )
        base = spec.baseline_controller
        b = mse[mse.controller == base] if base else mse.iloc[0:0]
        if len(b):
            worst = b.loc[b.mse_deg2.idxmax()]
            best = b.loc[b.mse_deg2.idxmin()]
            parts.append(
                f"{base}: best row {best.scenario}/{best.joint} {best.mse_deg2:.3g} deg², worst "
                f"{worst.scenario}/{worst.joint} {worst.mse_deg2:.4g} deg²."
            )
        div = mse[mse.diverged]
        if len(div):
            parts.append(
                "Diverged: "
                + _fmt_list(sorted({f"{r.scenario}/{r.controller}" for r in div.itertuples()}))
                + "."
            )
        v["mse"] = " ".join(parts) or f"{len(mse)} rows."
    est = tables.get("estimation_error")
    if est is not None and len(est):
        faulted = est.dropna(subset=["mean_pct"])
        parts = []
        for (sc, tq), g in faulted.groupby(["scenario", "torque"]):
            best = g.loc[g.mean_pct.idxmin()]
            th = g.thesis_mean_pct.iloc[0]
            parts.append(
                f"{sc}/{tq}: best {best.controller} ({best.estimator}) {best.mean_pct:.2f} % mean"
                + ("" if math.isnan(th) else f" vs thesis {th:.2f} %")
                + (" ✓" if best.mean_pct <= 5 else " ✗ above 5 %")
            )
        v["estimation_error"] = (
            "Mean relative error over the samples with |f| ≥ 10 % of its peak. "
            + ("; ".join(parts) if parts else "No faulted torque in these runs")
            + "."
        )
    step = tables.get("step_maxima")
    if step is not None and len(step):
        g = step.pivot_table(index="variant", columns="quantity", values="max")
        txt = "Peak torque per tuning: " + ", ".join(
            f"{k} {g.loc[k, 'tau']:.2f} N·m" for k in g.index
        )
        th = step.pivot_table(index="variant", columns="quantity", values="thesis_max")
        if "tau" in th and th["tau"].notna().sum() >= 2:
            ours = list(g["tau"].sort_values().index)
            theirs = [k for k in th["tau"].dropna().sort_values().index if k in ours]
            ours = [k for k in ours if k in theirs]
            same = ours == theirs
            txt += (
                ". Ordering by peak torque (gentlest first): ours "
                + " < ".join(ours)
                + ", thesis "
                + " < ".join(theirs)
                + (" — the same." if same else " — different.")
            )
        v["step_maxima"] = txt + ("" if txt.endswith(".") else ".")
    obs = tables.get("observer_error")
    if obs is not None and len(obs):
        gmax = obs.groupby("observer").rms_rad_s.max()
        v["observer_error"] = (
            "Worst RMS error of θ̂̇1 per observer: "
            + ", ".join(f"{k} {val:.3g} rad/s" for k, val in gmax.items())
            + "."
        )
    pb = tables.get("premise_bounds")
    if pb is not None and len(pb):
        parts = []
        for r in pb.itertuples():
            if np.isnan(r.thesis_lower) or np.isnan(r.thesis_upper):
                continue
            parts.append(
                f"{r.premise}: ours [{r.lower:.4g}, {r.upper:.4g}] vs thesis "
                f"[{r.thesis_lower:.4g}, {r.thesis_upper:.4g}]"
                + (
                    " (the thesis's interval misses part of ours)"
                    if r.lower < r.thesis_lower - 1e-12 or r.upper > r.thesis_upper + 1e-12
                    else " (ours lies inside the thesis's)"
                )
            )
        v["premise_bounds"] = (
            "Bounds by optimisation over the operating box. " + "; ".join(parts) + "."
        )
    return v


def assumptions(runs: list) -> list[str]:
    """The modelling choices of these runs, rendered from their resolved configs.

    One line per setting with every distinct value found (so a line never goes stale when a
    config changes).
    """
    lines: dict[str, set] = {}

    def add(key: str, value: str) -> None:
        lines.setdefault(key, set()).add(value)

    for r in runs:
        sc, ctrl, syn, rob = r.scenario, r.controller, r.synthesis, r.robot
        if sc.reference.kind != "step":
            add("Duration of the tracking scenarios", f"{sc.duration:g} s")
        m = sc.fault.magnitude
        if m.kind == "trapezoid":
            amount = f"{m.mass:g} kg" if m.mass is not None else f"{m.magnitude:g} N"
            off = "" if m.t_off is None else f", off at {m.t_off:g} s"
            add(
                f"Fault of {sc.name}",
                f"{amount} on at {m.t_on:g} s{off} ({m.rise:g} s / {m.fall:g} s raised-cosine edges)",
            )
        elif m.kind == "scenario2":
            add(
                f"Fault of {sc.name}",
                f"|F| = {m.slope:g}·(t − {m.t_on:g}) + {m.amplitude:g}·sinc from {m.t_on:g} s, "
                f"φ = {sc.fault.orientation.phi_deg:g}° + {sc.fault.orientation.amplitude_deg:g}°·"
                f"sin({sc.fault.orientation.omega:g} t)",
            )
        add("Plant integration", f"RK4, {sc.substeps} sub-steps per {syn.ts * 1e3:g} ms sample")
        add("Measurement noise σ [θ̇2, θ1, θ2]", str(list(sc.noise.sigma)))
        add("Torque limit", f"±{rob.torque_limit:g} N·m")
        add("TS premises", syn.premises)
        add("Apkarian filter gain ψ", f"{syn.psi_value:g} 1/s")
        add("Bryson exponent", f"{syn.weights.exponent:g}")
        add(
            "RUIO fault direction",
            f"{syn.ruio.fault_direction} ({syn.ruio.nominal} B11), disk "
            f"D({syn.ruio.region.sigma:g}, {syn.ruio.region.r:g})",
        )
        add("TS PI observer disk", f"D({syn.pio.region.sigma:g}, {syn.pio.region.r:g})")
        if ctrl.law == "pd":
            add(
                "PD baseline gains",
                f"Kp = {list(ctrl.pd.P)}·{ctrl.pd.kp_per_unit:g} N·m/rad, "
                f"Kd = {list(ctrl.pd.D)}·{ctrl.pd.kd_per_unit:g} N·m·s/rad",
            )
        add(f"Reference reading of {sc.name}", ctrl.reference)
    return [f"{k}: {', '.join(sorted(v))}." for k, v in sorted(lines.items())]


def render_markdown(
    tables: dict[str, pd.DataFrame],
    verdict: dict[str, str],
    figures: list[Path],
    missing: list[str],
    title: str,
    assumption_lines: list[str],
) -> str:
    """The Markdown report; figure links are relative to the report's folder."""
    out = [
        f"# {title}",
        "",
        "Our numbers beside the thesis's (SPEC §10.1). Generated by `tiago-ftc evaluate`.",
        "",
    ]
    if missing:
        out += ["**Missing runs:** " + ", ".join(missing), ""]
    for name, df in tables.items():
        out += [f"## {name}", "", verdict.get(name, ""), "", markdown_table(df), ""]
    out += (
        ["## Assumptions where the thesis is silent", ""]
        + [f"- {a}" for a in assumption_lines]
        + [""]
    )
    out += ["## Figures", ""]
    for f in figures:
        out += [f"![{f.stem}](figures/{f.name})", ""]
    return "\n".join(out)


def render_html(
    tables: dict[str, pd.DataFrame],
    verdict: dict[str, str],
    images: dict[str, tuple[bytes, str]],
    missing: list[str],
    title: str,
    assumption_lines: list[str],
) -> str:
    """Self-contained HTML: tables inline, figures embedded as base64 PNG.

    ``images``: stem → (PNG bytes, caption).
    """
    css = (
        "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
        "table{border-collapse:collapse;font-size:12px;margin-bottom:1em}"
        "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}th{background:#f2f2f2}"
        "img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}"
    )
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
        f"<style>{css}</style></head><body><h1>{html.escape(title)}</h1>"
    ]
    if missing:
        parts.append("<p><b>Missing runs:</b> " + html.escape(", ".join(missing)) + "</p>")
    for name, df in tables.items():
        parts.append(f"<h2>{html.escape(name)}</h2><p>{html.escape(verdict.get(name, ''))}</p>")
        parts.append(df.to_html(index=False, na_rep="—", float_format=lambda x: _fmt(float(x))))
    parts.append("<h2>Assumptions where the thesis is silent</h2><ul>")
    parts += [f"<li>{html.escape(a)}</li>" for a in assumption_lines]
    parts.append("</ul><h2>Figures</h2>")
    for stem, (png, caption) in images.items():
        b64 = base64.b64encode(png).decode()
        parts.append(
            f"<figure><img alt='{html.escape(stem)}' src='data:image/png;base64,{b64}'>"
            f"<figcaption>{html.escape(caption or stem)}</figcaption></figure>"
        )
    parts.append("</body></html>")
    return "\n".join(parts)
