"""The pole-map figure of a synthesis result (thesis Fig 7.4)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from tiago_ftc.evaluate import plots  # noqa: E402, F401  (its palette and figure resolution)
from tiago_ftc.synthesis.stage import SynthesisResult  # noqa: E402

__all__ = ["plot_pole_maps"]

#: Panels per row of the pole map.
MAX_COLUMNS = 4
_RULE_MARKERS = ("x", "+", "1", "4", "3", "2", "^", "v")
_BLUE, _GREEN = "#0072B2", "#009E73"


def _style_panel(ax, title: str, first: bool) -> None:
    """Title, labels and ticks of one pole-map panel (only the first of a row labels Im z)."""
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("Re z", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.locator_params(axis="x", nbins=4)
    ax.grid(True, lw=0.3)
    if first:
        ax.set_ylabel("Im z", fontsize=8)
    else:
        ax.set_yticklabels([])


def _plot_vertex_poles(ax, poles: np.ndarray, handles: dict) -> None:
    """The poles of every vertex (``poles``: (rules, n)): one marker per rule, named in the
    legend, up to :data:`_RULE_MARKERS`'s eight; beyond that (a general TS model has 2^p
    rules) one marker for all, as distinct markers would repeat and the legend would cover
    the panels."""
    if len(poles) > len(_RULE_MARKERS):
        flat = np.ravel(poles)
        h = ax.plot(flat.real, flat.imag, "x", color="k", ms=4, ls="none")[0]
        handles.setdefault(f"vertex poles ({len(poles)} rules)", h)
        return
    for i, p in enumerate(poles):
        h = ax.plot(p.real, p.imag, _RULE_MARKERS[i], color="k", ms=5, ls="none")[0]
        handles.setdefault(f"rule {i + 1}", h)


def plot_pole_maps(result: SynthesisResult) -> plt.Figure:
    """Vertex closed-loop poles of every design with its LMI region (thesis Fig 7.4).

    One panel per design, at most :data:`MAX_COLUMNS` to a row (so that the figure is legible at
    a report's width): the PDC designs first, with shared axes zoomed on the strip, then the
    observers from a new row, with shared axes over their disks; one legend outside the panels.
    """
    ctrl = list(result.controllers.items())
    obs = list(result.observers.items())
    ncol = min(MAX_COLUMNS, max(len(ctrl), len(obs), 1))
    ctrl_rows, obs_rows = -(-len(ctrl) // ncol), -(-len(obs) // ncol)
    nrow = max(ctrl_rows + obs_rows, 1)
    fig, axes = plt.subplots(nrow, ncol, figsize=(2.7 * ncol, 2.9 * nrow + 0.8), squeeze=False)
    for ax in axes.ravel()[len(ctrl) :]:
        ax.axis("off")  # switched back on below for the observers' panels
    t = np.linspace(0, 2 * np.pi, 400)
    handles: dict[str, object] = {}
    if ctrl:
        allp = np.concatenate([d.poles.ravel() for _, d in ctrl])
        regs = [d.region for _, d in ctrl if d.region is not None]
        x_lo = min([allp.real.min()] + [r.beta for r in regs]) - 0.02
        x_hi = max([min(1.0, allp.real.max())] + [r.alpha for r in regs]) + 0.01
        y = max(float(np.abs(allp.imag).max()), 0.05) * 1.15
        for k, (name, d) in enumerate(ctrl):
            ax = axes[k // ncol, k % ncol]
            if d.region is not None:
                h = ax.axvspan(d.region.beta, d.region.alpha, color=_BLUE, alpha=0.15)
                handles.setdefault("strip β < Re z < α", h)
            h = ax.plot(np.cos(t), np.sin(t), color="0.5", lw=0.8)[0]
            handles.setdefault("unit circle", h)
            _plot_vertex_poles(ax, d.poles, handles)
            ax.set_xlim(x_lo, x_hi)
            ax.set_ylim(-y, y)
            reg = "" if d.region is None else f"\n{d.region.beta:g} < Re z < {d.region.alpha:g}"
            _style_panel(ax, f"PDC {name}{reg}", first=k % ncol == 0)
    if obs:
        lo = min(d.region.sigma - d.region.r for _, d in obs)
        hi = max(d.region.sigma + d.region.r for _, d in obs)
        r_max = max(d.region.r for _, d in obs)
        pad = 0.05
        for k, (name, d) in enumerate(obs):
            ax = axes[ctrl_rows + k // ncol, k % ncol]
            ax.axis("on")
            s, r = d.region.sigma, d.region.r
            h = ax.fill(s + r * np.cos(t), r * np.sin(t), color=_GREEN, alpha=0.15)[0]
            handles.setdefault("disk D(σ, r)", h)
            ax.plot(np.cos(t), np.sin(t), color="0.5", lw=0.8)
            _plot_vertex_poles(ax, d.poles, handles)
            ax.set_xlim(lo - pad, hi + pad)
            ax.set_ylim(-r_max - pad, r_max + pad)
            ax.set_aspect("equal", adjustable="box")
            _style_panel(ax, f"{name}\nD({s:.3g}, {r:.3g})", first=k % ncol == 0)
    fig.legend(
        list(handles.values()),
        list(handles.keys()),
        loc="lower center",
        ncol=min(len(handles), 8),
        fontsize=7,
        frameon=False,
    )
    fig.suptitle("Vertex poles of every design and its LMI region (thesis Fig 7.4)", fontsize=10)
    fig.tight_layout(rect=(0, 0.8 / fig.get_figheight(), 1, 0.95), h_pad=2.5)
    return fig
