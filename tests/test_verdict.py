"""A run's verdict: tracking, limit-cycle or diverged (docs/fidelity.md, "Verdict")."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.sim.limits import LIMIT_CYCLE_MIN_HZ, LIMIT_CYCLE_RMS_DEG, run_verdict


def _trace(error_deg) -> pd.DataFrame:
    t = np.arange(6000) * 0.01
    ref = np.deg2rad(45.0) * np.sin(0.2 * t)
    return pd.DataFrame(
        {"t": t, "theta1": 0 * t, "theta1_des": 0 * t, "theta2_des": ref}
        | {"theta2": ref + np.deg2rad(error_deg(t))}
    )


def test_a_chattering_loop_is_a_limit_cycle_and_a_lag_is_tracking():
    """An error oscillating ±50° at 2.5 Hz over the run's end (the newcomer's light head through
    the hardware chain) is a limit cycle; the same amplitude as a slow lag of the reference, or a
    fast oscillation below the RMS threshold, is tracking; a diverged run is diverged."""
    chatter = _trace(lambda t: np.where(t > 30, 50.0 * np.sin(2 * np.pi * 2.5 * t), 0.0))
    assert run_verdict(chatter, diverged=False) == "limit-cycle"
    lag = _trace(lambda t: 8.0 * np.cos(0.2 * t))  # 8° behind a 0.03 Hz reference
    assert run_verdict(lag, diverged=False) == "tracking"
    small = LIMIT_CYCLE_RMS_DEG * 0.5 * np.sqrt(2)  # RMS half the threshold
    fine = _trace(lambda t: small * np.sin(2 * np.pi * 3 * LIMIT_CYCLE_MIN_HZ * t))
    assert run_verdict(fine, diverged=False) == "tracking"
    assert run_verdict(chatter, diverged=True) == "diverged"


def test_simulate_prints_and_returns_the_verdict_and_the_limit_flags(tmp_path):
    res = CliRunner().invoke(
        app,
        ["simulate", "--scenario", "mass-on-top", "--controller", "complete-pio", "--duration",
         "4", "--out", str(tmp_path), "--json"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    run = json.loads(res.stdout)["runs"][0]
    assert run["verdict"] == "tracking" and run["limits"]["ok"] is True
    human = CliRunner().invoke(
        app,
        ["simulate", "--scenario", "mass-on-top", "--controller", "complete-pio", "--duration",
         "4", "--out", str(tmp_path)],
    )  # fmt: skip
    assert "verdict" in human.stdout and "tracking" in human.stdout
