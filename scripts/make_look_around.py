"""Generate ``data/references/look_around.csv``: a gaze planner's output for the head.

The head looks at a sequence of targets (pan, tilt in degrees), moving to each one along a
minimum-jerk profile (zero velocity and acceleration at both ends, the shape a planner hands a
position controller) and dwelling there; sampled every 20 ms with the planned velocities.
Columns: t (s), theta1_deg, theta2_deg (deg), dtheta1_deg_s, dtheta2_deg_s (deg/s).
Run: ``.venv/bin/python scripts/make_look_around.py``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

DEFAULT = Path(__file__).resolve().parents[1] / "data/references/look_around.csv"

#: (pan, tilt) targets in degrees, the move's duration (s) and the dwell after it (s).
TARGETS = [
    ((0.0, 0.0), 0.0, 2.0),
    ((40.0, -20.0), 2.5, 3.0),
    ((-30.0, -35.0), 3.5, 2.5),
    ((-60.0, 10.0), 2.5, 3.0),
    ((20.0, 30.0), 3.0, 2.0),
    ((65.0, -10.0), 2.5, 3.0),
    ((0.0, -45.0), 3.0, 3.0),
    ((0.0, 0.0), 2.5, 2.0),
]


def min_jerk(q0: np.ndarray, q1: np.ndarray, T: float, s: np.ndarray):
    """Position and velocity of the minimum-jerk move from ``q0`` to ``q1`` in ``T`` s at
    times ``s`` (0 ≤ s ≤ T) into it."""
    x = s[:, None] / T
    shape = 10 * x**3 - 15 * x**4 + 6 * x**5
    rate = (30 * x**2 - 60 * x**3 + 30 * x**4) / T
    return q0 + (q1 - q0) * shape, (q1 - q0) * rate


def main(path: Path = DEFAULT, dt: float = 0.02) -> Path:
    t_all, q_all, v_all = [], [], []
    t0, q0 = 0.0, np.array(TARGETS[0][0])
    for target, move, dwell in TARGETS:
        q1 = np.array(target)
        if move > 0:
            s = np.arange(0.0, move, dt)
            q, v = min_jerk(q0, q1, move, s)
            t_all.append(t0 + s), q_all.append(q), v_all.append(v)
            t0 += move
        s = np.arange(0.0, dwell, dt)
        t_all.append(t0 + s), q_all.append(np.tile(q1, (s.size, 1)))
        v_all.append(np.zeros((s.size, 2)))
        t0, q0 = t0 + dwell, q1
    t = np.concatenate(t_all + [[t0]])
    q = np.vstack(q_all + [q0[None]])
    v = np.vstack(v_all + [np.zeros((1, 2))])
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as fh:
        fh.write("t,theta1_deg,theta2_deg,dtheta1_deg_s,dtheta2_deg_s\n")
        for k in range(t.size):
            fh.write(f"{t[k]:.2f},{q[k, 0]:.6f},{q[k, 1]:.6f},{v[k, 0]:.6f},{v[k, 1]:.6f}\n")
    return path


if __name__ == "__main__":
    print(main())
