"""Figures of thesis ch. 8: torque-map and Coulomb fits (Figs 8.4, 8.5), bench tracking (Fig 8.7)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

__all__ = ["fig_torque_fit", "fig_coulomb_fit", "fig_bench"]


def fig_torque_fit(
    samples: pd.DataFrame, coefficients: list[float], rms: float, test: pd.DataFrame | None = None
):
    """Fig 8.4: measured torque against the current set-point, with the fitted map."""
    fig, (ax, axr) = plt.subplots(
        2, 1, figsize=(7, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]}
    )
    i = np.linspace(samples.current_mA.min(), samples.current_mA.max(), 500)
    ax.plot(samples.current_mA, samples.torque_Nm, ".", ms=4, label="samples")
    if test is not None:
        ax.plot(test.current_mA, test.torque_Nm, "x", ms=4, label="held-back test set")
    ax.plot(
        i,
        np.polyval(coefficients, i),
        "k",
        label=f"degree-{len(coefficients) - 1} fit (RMS {rms:.3g} N·m)",
    )
    ax.set_ylabel("torque [N·m]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
    axr.plot(
        samples.current_mA,
        samples.torque_Nm - np.polyval(coefficients, samples.current_mA),
        ".",
        ms=3,
    )
    axr.axhline(0, color="k", lw=0.6)
    axr.set_xlabel("current set-point [mA]")
    axr.set_ylabel("residual [N·m]")
    axr.grid(True, lw=0.3)
    fig.suptitle("Current → torque map (thesis Fig 8.4)")
    fig.tight_layout()
    return fig


def fig_coulomb_fit(
    onset: pd.DataFrame, torque_map: list[float], coefficients: list[float], joint: str
):
    """Fig 8.5: Coulomb friction against the load, from motion-onset set-points."""
    fig, ax = plt.subplots(figsize=(7, 4))
    tc = np.polyval(torque_map, onset.onset_current_mA) - onset.load_torque_Nm
    ax.plot(onset.load_torque_Nm, tc, "o", ms=4, label="K(i_onset) − load")
    lo, hi = onset.load_torque_Nm.min(), onset.load_torque_Nm.max()
    x = np.linspace(lo, hi if hi > lo else lo + 1e-9, 200)
    ax.plot(x, np.polyval(coefficients, x), "k", label=f"fit (degree {len(coefficients) - 1})")
    ax.set_xlabel("gravity load [N·m]")
    ax.set_ylabel("Coulomb friction [N·m]")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Coulomb friction, {joint} disposition (thesis Fig 8.5)")
    fig.tight_layout()
    return fig


def fig_bench(runs: dict[str, pd.DataFrame], joint: str, band: float):
    """Fig 8.7: bench tracking with and without compensation."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    first = next(iter(runs.values()))
    axes[0].plot(first.t, np.rad2deg(first.theta_des), "k--", lw=0.8, label="reference")
    for label, df in runs.items():
        axes[0].plot(df.t, np.rad2deg(df.theta), label=label)
        axes[1].plot(df.t, np.rad2deg(df.theta - df.theta_des), lw=0.8, label=label)
        axes[2].plot(df.t, df.current_mA, lw=0.8, label=label)
    axes[1].axhspan(-band, band, color="tab:green", alpha=0.12, label=f"±{band}° band")
    axes[0].set_ylabel("θ [deg]")
    axes[1].set_ylabel("error [deg]")
    axes[2].set_ylabel("current set-point [mA]")
    axes[2].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Test bench, {joint} disposition (thesis Fig 8.7)")
    fig.tight_layout()
    return fig
