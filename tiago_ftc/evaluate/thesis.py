"""The thesis's published numbers (docs/evaluate.md): the anchor our tables are set beside."""

from __future__ import annotations

__all__ = [
    "THESIS_MSE",
    "THESIS_ESTIMATION",
    "THESIS_STEP_MAXIMA",
    "STEP_QUANTITIES",
    "THESIS_REACHED_SPEED_RAD_S",
]

#: The joint speeds the thesis reports its tracking runs reached, rad/s (§8: "the range of
#: reached maximum angular speeds has been observed to be relatively low (∈ ±0.1 [rad/s]) for
#: given reference trajectories"): a hint at how long its runs were, which it does not state.
THESIS_REACHED_SPEED_RAD_S = 0.1

#: MSE in deg², Tables 7.4–7.6: (scenario, controller, joint) -> value.
THESIS_MSE: dict[tuple[str, str, str], float] = {}
for _sc, _rows in {
    "no-fault": {"theta1": (0.2672, 22.4914, 0.1588), "theta2": (0.7585, 13.9740, 0.8299)},
    "mass-on-top": {"theta1": (0.2672, 22.5578, 0.1584), "theta2": (3.3504, 56.0422, 2789.7548)},
    "time-varying-force": {
        "theta1": (0.5037, 34.9081, 6982.1631),
        "theta2": (2.7949, 71.5806, 10276.7359),
    },
}.items():
    for _joint, (_c, _n, _p) in _rows.items():
        THESIS_MSE[(_sc, "complete", _joint)] = _c
        THESIS_MSE[(_sc, "no-integral", _joint)] = _n
        THESIS_MSE[(_sc, "pid", _joint)] = _p

#: Fault-estimation error in %, Table 7.7: (scenario, torque) -> (mean, max).
THESIS_ESTIMATION: dict[tuple[str, str], tuple[float, float]] = {
    ("mass-on-top", "f2"): (11.11, 11.68),
    ("time-varying-force", "f1"): (9.89, 18.08),
    ("time-varying-force", "f2"): (10.11, 15.08),
}

#: Step-test maxima, Table 7.2, in the order of :data:`STEP_QUANTITIES`.
STEP_QUANTITIES = [
    ("xI_theta1", "deg"),
    ("xI_theta2", "deg"),
    ("dtheta", "rad/s"),
    ("theta1", "deg"),
    ("theta2", "deg"),
    ("tau", "N·m"),
    ("u_f", "N·m"),
]
THESIS_STEP_MAXIMA: dict[str, tuple[float, ...]] = {
    "stable": (10.37, 7.73, 20.22, 109.42, 72.11, 3.31, 3.31),
    "identity-lqr": (8.45, 7.33, 18.04, 86.42, 58.09, 2.75, 2.75),
    "bryson": (30.24, 24.68, 3.97, 50.93, 41.48, 0.48, 0.48),
    "weighted-bryson": (39.12, 30.59, 2.98, 49.21, 39.90, 0.46, 0.46),
}
