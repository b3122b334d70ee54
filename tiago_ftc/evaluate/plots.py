"""The thesis's figures (Figs 7.1–7.15 analogues) from loaded runs. Returns matplotlib figures."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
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
]

DEG = 180.0 / np.pi
COLORS = {
    "complete": "tab:blue",
    "complete-pio": "tab:green",
    "no-integral": "tab:orange",
    "pid": "tab:red",
}


def _legend(ax):
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, lw=0.3)


def fig_step_responses(runs: dict) -> plt.Figure:
    """Fig 7.1: step responses of the tunings (``runs``: variant -> run)."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for variant, r in runs.items():
        d = r.data
        for j, ax in enumerate(axes, start=1):
            ax.plot(d.t, d[f"theta{j}"] * DEG, label=variant)
    for j, ax in enumerate(axes, start=1):
        d = next(iter(runs.values())).data
        ax.plot(d.t, d[f"theta{j}_des"] * DEG, "k--", lw=0.8, label="reference")
        ax.set_ylabel(f"θ{j} [deg]")
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Step responses of the PDC tunings (thesis Fig 7.1)")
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


def fig_torques(run, title: str) -> plt.Figure:
    """Figs 7.7 / 7.12: PDC torque, applied (compensated) torque and the fault estimate."""
    d = run.data
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for j, ax in enumerate(axes, start=1):
        ax.plot(d.t, d[f"tauf{j}"], label=f"τ{j} (PDC, filtered)")
        ax.plot(d.t, d[f"tau{j}"], label=f"τ'{j} applied")
        ax.plot(d.t, -d[f"f{j}_hat"], "--", label=f"−f̂{j} (compensation)")
        ax.set_ylabel(f"joint {j} [N·m]")
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Torques — {title}")
    fig.tight_layout()
    return fig


def fig_compensation(runs: dict, title: str) -> plt.Figure:
    """Figs 7.8 / 7.13: true fault torques against each estimator's f̂."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    first = next(iter(runs.values())).data
    for j, ax in enumerate(axes, start=1):
        ax.plot(first.t, first[f"f{j}"], "k", lw=1.4, label=f"f{j} true")
        for name, r in runs.items():
            ax.plot(
                r.data.t,
                r.data[f"f{j}_hat"],
                "--",
                color=COLORS.get(name),
                label=f"f̂{j} {name}",
            )
        ax.set_ylabel(f"f{j} [N·m]")
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Fault torques and their estimates — {title}")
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
                d.t, np.maximum(a, 1e-8), color=COLORS.get(name), lw=0.8, label=name
            )
            axes[1, j - 1].semilogy(d.t, np.maximum(c, 1e-10), color=COLORS.get(name), label=name)
    for j in (1, 2):
        axes[0, j - 1].set_ylabel(f"|e{j}| [deg]")
        axes[1, j - 1].set_ylabel(f"Σ|e{j}|/N [deg]")
        axes[1, j - 1].set_xlabel("t [s]")
        _legend(axes[0, j - 1])
        _legend(axes[1, j - 1])
    fig.suptitle(f"Absolute and cumulative errors — {title}")
    fig.tight_layout()
    return fig


def fig_force(run, J: np.ndarray, axis: str, title: str) -> plt.Figure:
    """Figs 7.10 / 7.15: true and reconstructed force magnitude and orientation, joint torques."""
    d = run.data
    mag, phi = reconstruct_force(J, d[["f1_hat", "f2_hat"]].values, axis)
    on = d.force.values > 1e-9
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(d.t, d.force, "k", label="|F| true")
    axes[0].plot(d.t, np.where(on | (mag > 0.05), mag, np.nan), "--", label="|F| from f̂")
    axes[0].set_ylabel("|F| [N]")
    axes[1].plot(d.t, np.where(on, d.phi * DEG, np.nan), "k", label="φ true")
    axes[1].plot(d.t, np.where(on, phi * DEG, np.nan), "--", label="φ from f̂")
    axes[1].set_ylabel("φ [deg]")
    axes[1].set_ylim(-100, 100)
    for j, c in ((1, "tab:blue"), (2, "tab:orange")):
        axes[2].plot(d.t, d[f"f{j}"], color=c, label=f"f{j} true")
        axes[2].plot(d.t, d[f"f{j}_hat"], "--", color=c, label=f"f̂{j}")
    axes[2].set_ylabel("[N·m]")
    for ax in axes:
        _legend(ax)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Force reconstruction — {title}")
    fig.tight_layout()
    return fig


def fig_observer_error(runs: dict) -> plt.Figure:
    """θ̂̇1 − θ̇1 of every observer in every tracking scenario."""
    scenarios = sorted({sc for sc, _ in runs})
    fig, axes = plt.subplots(
        len(scenarios), 1, figsize=(8, 2.6 * len(scenarios)), sharex=True, squeeze=False
    )
    for ax, sc in zip(axes[:, 0], scenarios, strict=True):
        for (s, name), r in sorted(runs.items()):
            if s != sc:
                continue
            d = r.data
            ax.plot(d.t, d.dtheta1_hat - d.dtheta1, color=COLORS.get(name), lw=0.8, label=name)
        ax.set_ylabel("θ̂̇1 − θ̇1 [rad/s]")
        ax.set_title(sc, fontsize=9)
        _legend(ax)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle("Observer error of the unmeasured pan velocity")
    fig.tight_layout()
    return fig
