"""The thesis's figures (Figs 7.1–7.15 analogues) from loaded runs. Returns matplotlib figures."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.layout_engine  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

from tiago_ftc.evaluate.metrics import cumulative_abs_error, reconstruct_force  # noqa: E402

__all__ = [
    "fig_step_responses",
    "fig_premises",
    "fig_ts_matrices",
    "fig_states",
    "fig_torques",
    "fig_compensation",
    "fig_errors",
    "fig_force",
    "fig_observer_error",
    "fig_mse_vs_thesis",
    "fig_step_maxima",
    "fig_runs",
    "color_of",
    "style_of",
    "OKABE_ITO",
]

DEG = 180.0 / np.pi

#: Okabe–Ito palette: distinguishable with every common colour-vision deficiency.
OKABE_ITO = (
    "#0072B2",  # blue
    "#E69F00",  # orange
    "#009E73",  # bluish green
    "#D55E00",  # vermillion
    "#CC79A7",  # reddish purple
    "#56B4E9",  # sky blue
    "#F0E442",  # yellow
    "#000000",
)
#: Paul Tol's "muted" scheme: a second set, distinct from Okabe–Ito, for more controllers.
TOL_MUTED = (
    "#332288",  # indigo
    "#88CCEE",  # cyan
    "#44AA99",  # teal
    "#117733",  # green
    "#999933",  # olive
    "#DDCC77",  # sand
    "#CC6677",  # rose
    "#882255",  # wine
    "#AA4499",  # purple
)
#: One colour per shipped controller and tuning, distinct across every figure; the ``-pose``
#: twin (the same controller reading the reference as the thesis does) shares its colour and is
#: drawn hatched or dashed. A controller run on another plant (``name@plant``) has its own.
_BASE_COLORS = {
    "complete": OKABE_ITO[0],
    "complete-pio": OKABE_ITO[2],
    "no-integral": OKABE_ITO[1],
    "pid": OKABE_ITO[3],
    "complete-literal": OKABE_ITO[4],
    "complete-lowpass": OKABE_ITO[5],
    "complete-pio-lowpass": TOL_MUTED[3],
    "complete@": TOL_MUTED[0],
    "complete-pio@": TOL_MUTED[2],
    "pid@": TOL_MUTED[7],
    "no-integral@": TOL_MUTED[4],
    "stable": TOL_MUTED[6],
    "identity-lqr": TOL_MUTED[5],
    "bryson": TOL_MUTED[1],
    "weighted-bryson": TOL_MUTED[8],
}
#: A controller of the user's own gets one of matplotlib's ``tab20`` colours, picked by its
#: name's hash (stable across processes, unlike ``hash``).
_SPARE_COLORS = tuple(matplotlib.colors.to_hex(c) for c in matplotlib.colormaps["tab20"].colors)
plt.rcParams["axes.prop_cycle"] = matplotlib.cycler(color=list(OKABE_ITO))


def color_of(name: str) -> str:
    """Colour of a controller or tuning, the same in every figure (the ``-pose`` twin shares
    it; ``name@plant`` has its own)."""
    base, at, _plant = name.partition("@")
    base = base.removesuffix("-pose").removeprefix("tuning-")
    key = f"{base}@" if at else base
    if key in _BASE_COLORS:
        return _BASE_COLORS[key]
    return _SPARE_COLORS[sum(map(ord, key)) % len(_SPARE_COLORS)]


def style_of(name: str) -> str:
    """Line style: dashed for the thesis's (pose) reading, solid for ours."""
    return "--" if name.endswith("-pose") else "-"


COLORS = _BASE_COLORS


#: Resolution the figures are rendered at (PNG, and the PDF's raster parts), dpi.
FIGURE_DPI = 120
# Figures are laid out at the resolution they are saved at: the layout and the PNG then use
# one Agg renderer, whose text metrics are cached per renderer.
plt.rcParams["figure.dpi"] = FIGURE_DPI


def _best_legend(ax, loc: str = "upper right", **kw):
    """A legend at a fixed place (``loc``): the same on every draw, PNG and PDF alike."""
    return ax.legend(loc=loc, **kw)


def _legend(ax, loc: str = "upper right"):
    _best_legend(ax, loc, fontsize=7)
    ax.grid(True, lw=0.3)


def fig_step_responses(runs: dict, limits: dict | None = None) -> plt.Figure:
    """Fig 7.1: step responses of the tunings (``runs``: variant -> run), with the limits.

    ``limits``: ``{"theta1": (lo, hi), "theta2": (lo, hi)}`` in deg and ``"velocity"`` in rad/s,
    drawn as dotted lines so that a response leaving its operating box is seen at once.
    """
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for variant, r in runs.items():
        d = r.data
        c = color_of(variant)
        for j, ax in enumerate(axes[:2], start=1):
            ax.plot(d.t, d[f"theta{j}"] * DEG, color=c, label=variant)
        axes[2].plot(d.t, d.dtheta1, color=c, label=f"{variant} θ̇1")
        axes[2].plot(d.t, d.dtheta2, color=c, ls=":", label=f"{variant} θ̇2")
    d = next(iter(runs.values())).data
    for j, ax in enumerate(axes[:2], start=1):
        ax.plot(d.t, d[f"theta{j}_des"] * DEG, "k--", lw=0.8, label="reference")
        if limits and f"theta{j}" in limits:
            for v in limits[f"theta{j}"]:
                ax.axhline(v, color="0.3", ls=":", lw=1.0)
        ax.set_ylabel(f"θ{j} [deg]")
        _legend(ax)
    if limits and "velocity" in limits:
        for v in (-limits["velocity"], limits["velocity"]):
            axes[2].axhline(v, color="0.3", ls=":", lw=1.0)
    axes[2].set_ylabel("θ̇ [rad/s]")
    _best_legend(axes[2], fontsize=6, ncol=2)
    axes[2].grid(True, lw=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Step responses of the PDC tunings (thesis Fig 7.1); dotted: operating limits")
    fig.tight_layout()
    return fig


def fig_premises(run, title: str) -> plt.Figure:
    """Fig 7.2: θ̇1 (true and estimated), θ2, premises and memberships."""
    d = run.data
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(d.t, d.dtheta1, label="θ̇1")
    axes[0].plot(d.t, d.dtheta1_hat, "--", label="θ̂̇1")
    axes[0].set_ylabel("[rad/s]")
    axes[1].plot(d.t, d.theta2 * DEG, label="θ2")
    axes[1].set_ylabel("[deg]")
    ax2 = axes[2]
    ax2.plot(d.t, d.z1, label="z1 (ζ1 = 1/M11 or M11)")
    ax2.set_ylabel("z1")
    ax2b = ax2.twinx()
    ax2b.plot(d.t, d.z2, color="tab:orange", label="z2 = C21·θ̇1")
    ax2b.set_ylabel("z2 [kg·m²/s]")
    ax2b.legend(fontsize=7, loc="lower right")
    for i in range(1, 5):
        axes[3].plot(d.t, d[f"h{i}"], label=f"h{i}")
    axes[3].set_ylabel("membership")
    for ax in axes:
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Scheduling signals — {title} (thesis Fig 7.2)")
    fig.tight_layout()
    return fig


def fig_ts_matrices(run, ts_model, kind: str, title: str) -> plt.Figure:
    """Fig 7.3: the nonlinear entries of A(z), B(z) against the vertex bounding box."""
    d = run.data
    M22 = float(ts_model.M22)
    zeta1 = d.z1 if kind == "exact" else 1.0 / d.z1
    entries = {
        "A(1,2) = 2ζ1ζ2 [1/s]": 2 * zeta1 * d.z2,
        "A(2,1) = −ζ2/M22 [1/s]": -d.z2 / M22,
        "B(1,1) = ζ1 [1/(kg·m²)]": zeta1,
    }
    idx = {
        "A(1,2) = 2ζ1ζ2 [1/s]": ("A", 0, 1),
        "A(2,1) = −ζ2/M22 [1/s]": ("A", 1, 0),
        "B(1,1) = ζ1 [1/(kg·m²)]": ("B", 0, 0),
    }
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, (label, y) in zip(axes, entries.items(), strict=True):
        m, r, c = idx[label]
        v = np.asarray(getattr(ts_model, m))[:, r, c]
        ax.plot(d.t, y, label="along the run")
        ax.axhspan(v.min(), v.max(), color="tab:gray", alpha=0.15, label="vertex bounding box")
        ax.axhline(v.min(), color="k", lw=0.6)
        ax.axhline(v.max(), color="k", lw=0.6)
        ax.set_ylabel(label, fontsize=8)
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"TS matrix entries inside the vertex box — {title} (thesis Fig 7.3)")
    fig.tight_layout()
    return fig


def fig_states(run, title: str) -> plt.Figure:
    """Figs 7.6 / 7.11: joint positions against the references and velocities with estimates."""
    d = run.data
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for j in (1, 2):
        ax = axes[0, j - 1]
        ax.plot(d.t, d[f"theta{j}"] * DEG, label=f"θ{j}")
        ax.plot(d.t, d[f"theta{j}_des"] * DEG, "k--", lw=0.8, label="reference")
        ax.set_ylabel(f"θ{j} [deg]")
        _legend(ax)
        ax = axes[1, j - 1]
        ax.plot(d.t, d[f"dtheta{j}"], label=f"θ̇{j}")
        if j == 1:
            ax.plot(d.t, d.dtheta1_hat, "--", label="θ̂̇1 (observer)")
        ax.set_ylabel(f"θ̇{j} [rad/s]")
        ax.set_xlabel("t [s]")
        _legend(ax)
    fig.suptitle(f"States — {title}")
    fig.tight_layout()
    return fig


def fig_torques(run, title: str, gravity: np.ndarray | None = None) -> plt.Figure:
    """Figs 7.7 / 7.12: the torque split τ' = τ + G − f̂ (saturated) per joint.

    Parameters
    ----------
    run : EvaluatedRun
    title : str
    gravity : (N, 2) ndarray, optional
        Gravity torque G(θ) along the run, N·m (drawn when the controller compensates it).
    """
    d = run.data
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for j, ax in enumerate(axes, start=1):
        ax.plot(d.t, d[f"tauf{j}"], color=OKABE_ITO[0], label=f"τ{j} state feedback (filtered)")
        if gravity is not None:
            ax.plot(d.t, gravity[:, j - 1], color=OKABE_ITO[1], label=f"G{j}(θ) gravity")
        ax.plot(d.t, -d[f"f{j}_hat"], "--", color=OKABE_ITO[2], label=f"−f̂{j} fault")
        ax.plot(d.t, d[f"tau{j}"], color="k", lw=0.9, label=f"τ'{j} applied")
        ax.plot(d.t, -d[f"f{j}"], ":", color=OKABE_ITO[3], label=f"−f{j} true fault")
        ax.set_ylabel(f"joint {j} [N·m]")
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Torque split τ' = τ + G − f̂ — {title}")
    fig.tight_layout()
    return fig


def fig_compensation(runs: dict, title: str) -> plt.Figure:
    """Figs 7.8 / 7.13: true fault torques against each estimator's f̂, and the error f̂ − f.

    Estimates that agree lie on top of each other in the upper panels; the error panels below
    separate them (each estimator's line is there, at the scale of its error).
    """
    fig, axes = plt.subplots(
        2, 2, figsize=(10, 6), sharex=True, gridspec_kw={"height_ratios": [3, 2]}
    )
    first = next(iter(runs.values())).data
    for j in (1, 2):
        ax, err = axes[0, j - 1], axes[1, j - 1]
        # on top (zorder), so that noisy estimates do not hide the truth they are judged by
        ax.plot(first.t, first[f"f{j}"], "k", lw=1.4, label=f"f{j} true", zorder=5)
        for name, r in runs.items():
            c = color_of(name)
            ax.plot(r.data.t, r.data[f"f{j}_hat"], "--", color=c, label=f"f̂{j} {name}")
            err.plot(r.data.t, r.data[f"f{j}_hat"] - r.data[f"f{j}"], color=c, lw=0.9, label=name)
        ax.set_ylabel(f"f{j} [N·m]")
        ax.set_title(f"joint {j}", fontsize=9)
        _legend(ax)
        err.axhline(0.0, color="k", lw=0.6)
        err.set_ylabel(f"f̂{j} − f{j} [N·m]")
        err.set_xlabel("t [s]")
        err.grid(True, lw=0.3)
    fig.suptitle(f"Fault torques, their estimates and the estimation error — {title}")
    fig.tight_layout()
    return fig


def fig_errors(runs: dict, title: str) -> plt.Figure:
    """Figs 7.9 / 7.14: absolute tracking errors and their normalised cumulative sums."""
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for name, r in runs.items():
        d = r.data
        for j in (1, 2):
            a, c = cumulative_abs_error(d[f"theta{j}"], d[f"theta{j}_des"])
            axes[0, j - 1].semilogy(
                d.t,
                np.maximum(a, 1e-8),
                color=color_of(name),
                ls=style_of(name),
                lw=0.8,
                label=name,
            )
            axes[1, j - 1].semilogy(
                d.t, np.maximum(c, 1e-10), color=color_of(name), ls=style_of(name), label=name
            )
    for j in (1, 2):
        axes[0, j - 1].set_ylabel(f"|e{j}| [deg]")
        axes[1, j - 1].set_ylabel(f"Σ|e{j}|/N [deg]")
        axes[1, j - 1].set_xlabel("t [s]")
        _legend(axes[0, j - 1])
        _legend(axes[1, j - 1])
    for ax in axes.flat:
        _decade_ticks(ax)
    fig.suptitle(f"Absolute and cumulative errors — {title}")
    fig.tight_layout()
    return fig


def fig_force(
    run,
    J: np.ndarray,
    axis: str,
    title: str,
    mask_fraction: float = 0.1,
    min_gain: float = 0.05,
) -> plt.Figure:
    """Figs 7.10 / 7.15: true and reconstructed force magnitude and orientation, joint torques.

    The force is recovered from f̂ through the 2×2 map from its in-plane components to the joint
    torques. Where that map is ill-conditioned (|det| below ``min_gain`` of its largest value
    over the run: the head near upright cannot feel a vertical force) or where the true joint
    torques pass through zero (norm below ``mask_fraction`` of its peak), the inversion turns
    small torque errors into spikes: those samples are masked, the figure says how many, and the
    axes are scaled to the true force, not to the spikes.
    """
    d = run.data
    mag, phi = reconstruct_force(J, d[["f1_hat", "f2_hat"]].values, axis, min_gain=min_gain)
    on = d.force.values > 1e-9
    fnorm = np.hypot(d.f1.values, d.f2.values)
    strong = fnorm >= mask_fraction * max(float(fnorm.max()), 1e-12)
    keep = on & strong & np.isfinite(mag)
    n_zero = int(np.sum(on & ~strong))
    n_sing = int(np.sum(on & strong & ~np.isfinite(mag)))
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(d.t, d.force, "k", label="|F| true", zorder=5)
    axes[0].plot(d.t, np.where(keep, mag, np.nan), "--", color=OKABE_ITO[0], label="|F| from f̂")
    fmax = float(d.force.max()) if len(d) else 1.0
    axes[0].set_ylim(0.0, 1.5 * fmax if fmax > 0 else 1.0)
    axes[0].set_ylabel("|F| [N]")
    axes[1].plot(d.t, np.where(on, d.phi * DEG, np.nan), "k", label="φ true", zorder=5)
    axes[1].plot(d.t, np.where(keep, phi * DEG, np.nan), "--", color=OKABE_ITO[0], label="φ from f̂")
    axes[1].set_ylabel("φ [deg]")
    axes[1].set_ylim(-100, 100)
    for j, c in ((1, OKABE_ITO[0]), (2, OKABE_ITO[1])):
        axes[2].plot(d.t, d[f"f{j}"], color=c, label=f"f{j} true", zorder=5)
        axes[2].plot(d.t, d[f"f{j}_hat"], "--", color=c, label=f"f̂{j}")
    ft = np.abs(d[["f1", "f2"]].values)
    lim = 1.3 * float(ft.max()) if ft.size and ft.max() > 0 else 1.0
    axes[2].set_ylim(-lim, lim)
    axes[2].set_ylabel("[N·m]")
    for ax in axes:
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    note = []
    if n_zero:
        note.append(
            f"{n_zero} samples at torque zero crossings (|f| < {100 * mask_fraction:g} % of peak)"
        )
    if n_sing:
        note.append(f"{n_sing} where the force-to-torque map is near singular")
    sub = ("masked: " + "; ".join(note)) if note else "no sample masked"
    fig.suptitle(f"Force reconstruction — {title}\n{sub}", fontsize=9)
    fig.tight_layout()
    return fig


def fig_observer_error(runs: dict, order: list[str] | None = None) -> plt.Figure:
    """θ̂̇1 − θ̇1 of every run in ``runs`` (``(scenario, controller) -> run``), one panel per
    scenario: in ``order`` where it lists them, the rest alphabetically."""
    present = {sc for sc, _ in runs}
    first = [sc for sc in (order or []) if sc in present]
    scenarios = first + sorted(present - set(first))
    fig, axes = plt.subplots(
        len(scenarios), 1, figsize=(8, 2.6 * len(scenarios)), sharex=True, squeeze=False
    )
    for ax, sc in zip(axes[:, 0], scenarios, strict=True):
        for (s, name), r in sorted(runs.items()):
            if s != sc:
                continue
            d = r.data
            ax.plot(
                d.t,
                d.dtheta1_hat - d.dtheta1,
                color=color_of(name),
                ls=style_of(name),
                lw=0.8,
                label=name,
            )
        ax.set_ylabel("θ̂̇1 − θ̇1 [rad/s]")
        ax.set_title(sc, fontsize=9)
        _legend(ax)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle("Observer error of the unmeasured pan velocity")
    fig.tight_layout()
    return fig


def fig_mse_vs_thesis(mse) -> plt.Figure:
    """Our MSE per scenario and joint beside the thesis's Tables 7.4–7.6 (log scale).

    ``mse``: the tidy ``mse`` table. Panels: the scenarios the thesis tabulates (all of them
    when it tabulates none); bars: every controller; black markers: the thesis's value of each
    bar's ``thesis_counterpart`` (hollow where the reading is not the thesis's).
    """
    if mse.thesis_mse_deg2.notna().any():  # the thesis's scenarios only: Tables 7.4–7.6
        mse = mse[mse.scenario.isin(mse.scenario[mse.thesis_mse_deg2.notna()])]
    keys = [(sc, j) for sc in dict.fromkeys(mse.scenario) for j in ("theta1", "theta2")]
    ctrls = list(dict.fromkeys(mse.controller))
    fig, axes = plt.subplots(len(keys), 1, figsize=(9, 2.0 * len(keys)), sharex=True)
    axes = np.atleast_1d(axes)
    x = np.arange(len(ctrls))
    for ax, (sc, j) in zip(axes, keys, strict=True):
        rows = mse[(mse.scenario == sc) & (mse.joint == j)].set_index("controller")
        vals = [rows.mse_deg2.get(c, np.nan) for c in ctrls]
        bars = ax.bar(x, vals, color=[color_of(c) for c in ctrls])
        for b, c in zip(bars, ctrls, strict=True):
            if c.endswith("-pose"):  # the thesis's reading: hatched, same colour as ours
                b.set_hatch("//")
                b.set_edgecolor("white")
        for k, c in enumerate(ctrls):
            th = rows.thesis_mse_deg2.get(c, np.nan) if c in rows.index else np.nan
            if np.isfinite(th):
                like = bool(rows.like_for_like.get(c, False))
                ax.plot(
                    k,
                    th,
                    "D",
                    ms=6,
                    mec="k",
                    mfc="k" if like else "none",
                    label="thesis (same reading)" if like else "thesis (other reading)",
                )
        ax.set_yscale("log")
        shown = [v for v in vals + list(rows.thesis_mse_deg2) if np.isfinite(v) and v > 0]
        if shown:  # bars and diamonds inside the panel, with room above for the markers
            ax.set_ylim(min(shown) / 3.0, max(shown) * 6.0)
        _decade_ticks(ax)
        ax.set_ylabel(f"{sc}\n{j} [deg²]", fontsize=7)
        ax.grid(True, axis="y", lw=0.3)
        h, lab = ax.get_legend_handles_labels()
        if h:
            uniq = dict(zip(lab, h, strict=True))
            ax.legend(uniq.values(), uniq.keys(), fontsize=6, loc="upper left")
    axes[-1].set_xticks(x)
    axes[-1].set_xticklabels(ctrls, rotation=30, ha="right", fontsize=7)
    fig.suptitle(
        "Tracking MSE beside the thesis's Tables 7.4–7.6 (log scale; hatched: the thesis's reading)"
    )
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.35 / fig.get_figheight()))  # room for the title
    return fig


def release_layout_engine(fig: plt.Figure) -> None:
    """Drop the placeholder layout engine ``tight_layout`` leaves behind, once laid out.

    With any engine set, every ``savefig`` first draws the whole figure (rendering disabled)
    to run the layout, for nothing: the layout is done and the placeholder does nothing.
    Measured over the thesis's 17 figures: 4 % of their time. The files are the same bytes
    (tested).
    """
    if isinstance(fig.get_layout_engine(), matplotlib.layout_engine.PlaceHolderLayoutEngine):
        fig.set_layout_engine(None)


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _decade_label(value: float, _pos=None) -> str:
    """``10⁻²`` for a power of ten, nothing between decades (a log axis' major ticks)."""
    if not value > 0:
        return ""
    k = np.log10(value)
    if abs(k - round(k)) > 1e-9:
        return ""
    return "10" + str(int(round(k))).translate(_SUPERSCRIPT)


def _decade_ticks(ax) -> None:
    """Label a log y-axis' decades in plain Unicode (10⁻²) instead of matplotlib's mathtext,
    without minor ticks, when it spans two decades or more (else it keeps matplotlib's ticks,
    whose minor labels are then the only ones).

    Same labels; mathtext parses every distinct label once per backend and resolution, and
    the minor ticks of MSEs spanning nine decades are 70 tick objects a panel,
    built again at every layout and draw.
    """
    lo, hi = ax.get_ylim()
    if not (lo > 0 and hi / lo >= 100.0):
        return
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(_decade_label))
    ax.yaxis.set_minor_locator(matplotlib.ticker.NullLocator())


def _step_labels(step):
    """One bar label per step run: its tuning when every run has its own (the thesis's four),
    else the controller, prefixed by the scenario when there are several."""
    runs = step.drop_duplicates(["scenario", "controller"])
    if runs.variant.ne("").all() and runs.variant.is_unique:
        return step.variant
    if step.scenario.nunique() > 1:
        return step.scenario + "/" + step.controller
    return step.controller


def fig_step_maxima(step) -> plt.Figure:
    """Our step-test maxima per tuning beside the thesis's Table 7.2 (diamonds)."""
    quantities = list(dict.fromkeys(step.quantity))
    step = step.assign(label=_step_labels(step))
    labels = list(dict.fromkeys(step.label))
    fig, axes = plt.subplots(1, len(quantities), figsize=(2.0 * len(quantities), 3.6))
    axes = np.atleast_1d(axes)
    x = np.arange(len(labels))
    for ax, q in zip(axes, quantities, strict=True):
        rows = step[step.quantity == q].set_index("label")
        ax.bar(x, [rows["max"].get(v, np.nan) for v in labels], color=[color_of(v) for v in labels])
        th = [rows["thesis_max"].get(v, np.nan) for v in labels]
        ax.plot(x, th, "D", ms=6, mfc="k", mec="k", ls="none", label="thesis")
        unit = rows["unit"].iloc[0] if len(rows) else ""
        ax.set_title(f"{q} [{unit}]", fontsize=8)
        ax.set_xticks(x)
        ax.set_xticklabels(labels, rotation=45, ha="right", fontsize=6)
        ax.grid(True, axis="y", lw=0.3)
    _best_legend(axes[0], fontsize=6)
    fig.suptitle("Step-test maxima beside the thesis's Table 7.2 (diamonds)")
    fig.tight_layout()
    return fig


def _run_colours(runs: list) -> list[str]:
    """Each overlaid run's colour: its controller's when the controllers differ, else the
    palette in order (the same controller in several scenarios)."""
    ctrls = [r.controller for r in runs]
    if len(set(ctrls)) == len(ctrls):
        return [color_of(c) for c in ctrls]
    return [OKABE_ITO[k % 6] if k < 6 else TOL_MUTED[k % 9] for k in range(len(runs))]


def fig_runs(runs: list) -> plt.Figure:
    """One run, or several overlaid: positions against the reference, applied torques, f̂
    against f, velocities, and where each run leaves a limit (``tiago-ftc plot``).

    Parameters
    ----------
    runs : list
        Objects with ``label`` (str), ``controller`` (str), ``data`` (a run's trace, rad, rad/s,
        N·m) and ``robot`` (RobotConfig or None: its limits are drawn dotted when known).
    """
    fig, axes = plt.subplots(5, 2, figsize=(10, 11), sharex=True)
    colours = _run_colours(runs)
    for j in (1, 2):
        col = axes[:, j - 1]
        for r, c in zip(runs, colours, strict=True):
            d = r.data
            col[0].plot(d.t, d[f"theta{j}"] * DEG, color=c, label=r.label)
            col[0].plot(d.t, d[f"theta{j}_des"] * DEG, ":", color=c, lw=0.9)
            col[1].plot(d.t, d[f"tau{j}"], color=c, lw=0.9, label=r.label)
            col[2].plot(d.t, d[f"f{j}"], color=c, lw=1.4, label=f"f{j} {r.label}")
            col[2].plot(d.t, d[f"f{j}_hat"], "--", color=c, lw=0.9, label=f"f̂{j} {r.label}")
            col[3].plot(d.t, d[f"dtheta{j}"], color=c, lw=0.9, label=r.label)
        robot = next((r.robot for r in runs if r.robot is not None), None)
        if robot is not None:
            lim = robot.joints[j - 1].limits
            for v in lim.position_deg:
                col[0].axhline(v, color="0.3", ls=":", lw=1.0)
            for v in (-lim.velocity, lim.velocity):
                col[3].axhline(v, color="0.3", ls=":", lw=1.0)
            for v in (-robot.torque_limits[j - 1], robot.torque_limits[j - 1]):
                col[1].axhline(v, color="0.3", ls=":", lw=1.0)
        # one band per run: the samples beyond a position or velocity limit of this joint
        for k, (r, c) in enumerate(zip(runs, colours, strict=True)):
            rob = r.robot
            if rob is None:
                continue
            lim = rob.joints[j - 1].limits
            q = r.data[f"theta{j}"].to_numpy() * DEG
            out = (q < lim.position_deg[0]) | (q > lim.position_deg[1])
            out |= np.abs(r.data[f"dtheta{j}"].to_numpy()) > lim.velocity
            col[4].fill_between(r.data.t, k, k + 0.8 * out, step="mid", color=c, lw=0)
        col[4].set_yticks([k + 0.4 for k in range(len(runs))])
        col[4].set_yticklabels([r.label for r in runs], fontsize=6)
        col[4].set_ylim(-0.1, len(runs))
        for ax, ylabel in zip(
            col,
            (
                f"θ{j} [deg] (dotted: θ{j}_des)",
                f"τ{j} applied [N·m]",
                f"f{j}, f̂{j} [N·m]",
                f"θ̇{j} [rad/s]",
                "beyond a limit",
            ),
            strict=True,
        ):
            ax.set_ylabel(ylabel, fontsize=8)
            ax.grid(True, lw=0.3)
        col[-1].set_xlabel("t [s]")
        col[0].set_title(f"joint {j}", fontsize=9)
        _best_legend(col[0], "upper right", fontsize=6)
        _best_legend(col[2], "upper right", fontsize=6)
    fig.suptitle(
        ", ".join(r.label for r in runs) + " (dotted horizontal lines: the robot's limits)",
        fontsize=9,
    )
    fig.tight_layout()
    return fig
