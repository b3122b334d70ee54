"""The emulator's physics (``actuator.emulator.HeadPhysics``): the buffered, block-forced path
it steps with gives the states of the compiled step called plainly, step by step."""

from __future__ import annotations

import numpy as np

from tiago_ftc.actuator.emulator import HeadPhysics
from tiago_ftc.config.names import load_scenario


def test_buffered_advances_are_the_plain_steps(robot_cfg):
    """Random advances (0.5–12 ms, crossing the 1,000-step force blocks) with random held
    currents: every logged state equals the one-step function called with NumPy arguments
    on the forces evaluated for that very step."""
    ph = HeadPhysics(robot_cfg, load_scenario("time-varying-force-hw"))
    rng = np.random.default_rng(0)
    t = 0.0
    while t < 2.5:
        t += rng.uniform(0.0005, 0.012)
        ph.current_mA[:] = rng.uniform(-800, 800, 2)
        ph.advance(t)
    truth = ph.truth_table()
    one = ph._acc[1]  # the same compiled step, called the plain way
    for k in rng.choice(len(truth) - 1, size=60, replace=False):
        lat, vert = ph._forces(int(k), 1)
        drive = np.r_[truth[k, 5:7], 1.0]
        x = np.asarray(one(truth[k, 1:5], drive, lat, vert)).ravel()
        np.testing.assert_array_equal(x, truth[k + 1, 1:5])
