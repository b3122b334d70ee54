"""Generate ``data/faults/leaning_person.csv``: a recorded-style force profile (seeded).

A person leans on the head from t = 15 s: the force rises over 2 s to about 6 N, sways with the
person's posture (0.3 Hz, ±1 N; the lean angle 20° ± 10°), carries low-pass sensor-like noise
(seed 7), and is released over 1.5 s at t = 40 s. Columns: t (s), force (N), phi_deg (deg).
Run: ``.venv/bin/python scripts/make_leaning_profile.py``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

DEFAULT = Path(__file__).resolve().parents[1] / "data/faults/leaning_person.csv"


def main(path: Path = DEFAULT) -> Path:
    rng = np.random.default_rng(7)
    t = np.round(np.arange(0.0, 60.0 + 1e-9, 0.02), 6)
    ramp_in = np.clip((t - 15.0) / 2.0, 0.0, 1.0)
    ramp_out = 1.0 - np.clip((t - 40.0) / 1.5, 0.0, 1.0)
    env = 0.5 * (1 - np.cos(np.pi * ramp_in)) * 0.5 * (1 + np.cos(np.pi * (1 - ramp_out)))
    noise = np.convolve(rng.standard_normal(t.size), np.ones(25) / 25, mode="same")
    force = env * (6.0 + 1.0 * np.sin(2 * np.pi * 0.3 * t) + 0.4 * noise)
    phi = 20.0 + 10.0 * np.sin(2 * np.pi * 0.3 * t + 0.5)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as fh:
        fh.write("t,force,phi_deg\n")
        for a, b, c in zip(t, np.maximum(force, 0.0), phi, strict=True):
            fh.write(f"{a:.2f},{b:.6f},{c:.4f}\n")
    return path


if __name__ == "__main__":
    print(main())
