"""The parts of a synthesis that save solves: the cost normalisation inside the strip, and the
``stable`` tuning's design taken from its strip probe.

Each is checked for what it must not change: the designs stay verified (re-checked here in
NumPy, independently of the solve, and a mutated gain refused).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import solve_discrete_are

from tiago_ftc.config.loader import default_config_path, load_robot
from tiago_ftc.config.models import AutoStrip
from tiago_ftc.synthesis import stage
from tiago_ftc.synthesis.pdc import REGION_GAMMA, cost_scale_estimate, verify_pdc_gains


def test_region_dare_estimate_keeps_the_poles_inside_alpha_and_aims_at_gamma():
    """The estimate's DARE of (A/α, B/α) gives a gain whose closed loop has every pole in
    |z| < α (the property it is chosen for), and c = γ₀/λmax of that DARE's solution."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        n, m = 5, 2
        A = np.eye(n) + 0.05 * rng.standard_normal((n, n))
        B = rng.standard_normal((n, m))
        Q, R = rng.uniform(0.1, 2.0, n), rng.uniform(0.1, 2.0, m)
        alpha = 0.95
        P = solve_discrete_are(A / alpha, B / alpha, np.diag(Q), np.diag(R))
        K = np.linalg.solve(np.diag(R) + B.T @ P @ B / alpha**2, B.T @ P @ A / alpha**2)
        assert np.abs(np.linalg.eigvals(A - B @ K)).max() < alpha
        c = cost_scale_estimate(A, B, Q, R, alpha)
        assert c == pytest.approx(REGION_GAMMA / np.linalg.eigvalsh(P).max(), rel=1e-12)
        # without α: the unconstrained optimum's cost, never cheaper than inside |z| < α
        assert cost_scale_estimate(A, B, Q, R) >= c / REGION_GAMMA * (1 - 1e-9)


def test_a_robot_derived_config_normalises_inside_the_strip():
    """The thesis head keeps the thesis's normalisation (its designs unchanged); any other
    head's derived config uses the strip's."""
    from tiago_ftc.cli.common import synthesis_config

    thesis = synthesis_config(None, load_robot(default_config_path("robot", "tiago_head")))
    other = synthesis_config(None, load_robot(default_config_path("robot", "heads/pr2")))
    assert thesis.solver.cost_scale == "dare"
    assert other.solver.cost_scale == "region-dare"


def test_the_first_normalisation_verifies_where_the_dare_estimate_stalled():
    """The Dynamixel pan–tilt's weighted-Bryson design in its automatic strip: the DARE
    estimate stalled on four normalisations there (Clarabel's numerical error), the strip's
    verifies on its first."""
    from tiago_ftc.cli.common import synthesis_config
    from tiago_ftc.config.models import Region
    from tiago_ftc.synthesis.pdc import synthesize_pdc

    robot = load_robot(default_config_path("robot", "heads/dynamixel_pantilt"))
    cfg = synthesis_config(None, robot)
    model = stage._ts_model(robot, cfg)
    v = cfg.variants["weighted-bryson"]
    aug, names = stage._augmented(cfg, model, v, cfg.variant_integral_gain("weighted-bryson"))
    region = Region(alpha=cfg.region.alpha, beta=0.39)
    # the full problem's normalisation (no merged premises' attempt before it)
    solver = cfg.solver.model_copy(update={"merge_premises": False})
    d = synthesize_pdc("weighted-bryson", aug, v, cfg.weights, region, solver, names)
    assert d.info.attempts[0].startswith("c×1:") and d.info.attempts[0].endswith("verified")
    assert len(d.info.attempts) == 1
    ver = verify_pdc_gains(
        aug, d.K, d.Y, d.gamma, v, cfg.weights, region, solver.eps, names, d.cost_scale
    )
    assert ver.verified


@pytest.fixture(scope="module")
def auto_thesis(robot_cfg, synth_cfg):
    """The thesis head with an automatic strip (4 rules: quick), three tunings."""
    auto = AutoStrip(alpha=0.993, beta_max=0.9, beta_min=0.5, tol=0.01)
    cfg = synth_cfg.model_copy(update={"region": auto})
    return robot_cfg, cfg, ["stable", "weighted-bryson", "no-integral"]


def test_the_stable_design_is_its_verified_strip_probe(auto_thesis):
    robot, cfg, names = auto_thesis
    res = stage.synthesize(robot, cfg, names, observers=False)
    d = res.controllers["stable"]
    assert d.info.attempts == [f"strip probe at beta {d.region.beta:g}: {d.info.status}, verified"]
    assert "pdc:stable" not in res.timings  # no unit solved it again
    model = res.ts_model
    v = cfg.variants["stable"]
    aug, rule_names = stage._augmented(cfg, model, v, cfg.variant_integral_gain("stable"))
    ver = verify_pdc_gains(
        aug, d.K, d.Y, None, v, cfg.weights, d.region, cfg.solver.eps, rule_names
    )
    assert ver.verified
    # a mutated gain is refused by the same check
    K = d.K.copy()
    K[0] *= 1.5
    bad = verify_pdc_gains(aug, K, d.Y, None, v, cfg.weights, d.region, cfg.solver.eps, rule_names)
    assert not bad.verified
