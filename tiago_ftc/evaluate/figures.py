"""The pole-map figure of a synthesis result (thesis Fig 7.4)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from tiago_ftc.synthesis.stage import SynthesisResult  # noqa: E402

__all__ = ["plot_pole_maps"]


def plot_pole_maps(result: SynthesisResult) -> plt.Figure:
    """Vertex closed-loop poles of every design with its LMI region (thesis Fig 7.4)."""
    nan = np.array([np.nan, np.nan])
    controllers = {
        n: {
            "poles": d.poles,
            "region": nan if d.region is None else [d.region.beta, d.region.alpha],
        }
        for n, d in result.controllers.items()
    }
    observers = {
        n: {"poles": d.poles, "region": [d.region.sigma, d.region.r]}
        for n, d in result.observers.items()
    }
    items = list(controllers.items()) + list(observers.items())
    ncol = min(4, len(items))
    nrow = int(np.ceil(len(items) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.6 * ncol, 3.4 * nrow), squeeze=False)
    t = np.linspace(0, 2 * np.pi, 400)
    for ax, (name, d) in zip(axes.flat, items, strict=False):
        poles = np.asarray(d["poles"])
        ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8, label="unit circle")
        reg = np.asarray(d["region"], dtype=float)
        if name in observers:
            s, r = reg
            ax.fill(
                s + r * np.cos(t),
                r * np.sin(t),
                color="tab:green",
                alpha=0.15,
                label=f"D({s:.3g}, {r:.3g})",
            )
        elif np.all(np.isfinite(reg)):
            b, a = reg
            ax.axvspan(b, a, color="tab:blue", alpha=0.15, label=f"{b:.3g} < Re < {a:.3g}")
        for i, row in enumerate(poles):
            ax.plot(row.real, row.imag, "x", ms=5, label=f"rule {i + 1}")
        ax.set_title(name)
        ax.set_xlabel("Re(z)")
        ax.set_ylabel("Im(z)")
        ax.set_aspect("equal", adjustable="box")
        ax.grid(True, lw=0.3)
        lo = min(poles.real.min(), reg[0] - (reg[1] if name in observers else 0)) - 0.05
        ax.set_xlim(max(-1.05, lo), 1.05)
        ax.legend(fontsize=6, loc="lower left")
    for ax in list(axes.flat)[len(items) :]:
        ax.axis("off")
    fig.suptitle("Vertex closed-loop poles and LMI regions")
    fig.tight_layout()
    return fig
