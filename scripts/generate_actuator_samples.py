"""Regenerate the shipped identification samples in data/actuator/ (seeded, deterministic).

.venv/bin/python scripts/generate_actuator_samples.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tiago_ftc.actuator.samples import onset_samples, torque_samples
from tiago_ftc.config.actuator import ActuatorConfig
from tiago_ftc.config.loader import load_config

ROOT = Path(__file__).resolve().parents[1]
NOISE_NM = 0.02  # σ of the torque measurement, N·m
NOISE_MA = 6.0  # σ of the onset detection, mA


def main() -> None:
    true = load_config(ROOT / "configs" / "actuator" / "mx64_true.yaml", ActuatorConfig)
    out = ROOT / "data" / "actuator"
    out.mkdir(parents=True, exist_ok=True)
    torque_samples(true, 240, NOISE_NM, seed=1).to_csv(
        out / "mx64_torque.csv", index=False, float_format="%.6f"
    )
    torque_samples(true, 120, NOISE_NM, seed=2).to_csv(
        out / "mx64_torque_test.csv", index=False, float_format="%.6f"
    )
    onset_samples(true, np.linspace(0.0, 1.3, 27), "tilt", NOISE_MA, seed=3).to_csv(
        out / "mx64_onset_tilt.csv", index=False, float_format="%.6f"
    )
    onset_samples(true, np.zeros(12), "pan", NOISE_MA, seed=4).to_csv(
        out / "mx64_onset_pan.csv", index=False, float_format="%.6f"
    )
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
