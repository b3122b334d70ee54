"""The fuzzy-Lyapunov conditions on the descriptor form on a real head (a file of its own: the
16-rule probe takes about a minute, beside the other files on the test workers)."""

from __future__ import annotations

from tiago_ftc.config.models import PDCVariant
from tiago_ftc.synthesis.pdc import strip_probe
from tiago_ftc.takagi_sugeno.augment import augment_pdc


def test_on_pr2_the_fuzzy_descriptor_set_verifies_a_strip_quadratic_is_certified_not_to():
    """PR2 with its default settings at β = 0.955 (benchmarks/bench_conditions.py: the
    quadratic standard set reaches 0.9525, the fuzzy Lyapunov set on the descriptor form
    0.955): the common Lyapunov matrix on the standard form is certified infeasible, the fuzzy
    one over the mass matrix's premises on the descriptor form verifies (re-checked in NumPy)."""
    from tiago_ftc.cli.common import synthesis_config
    from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
    from tiago_ftc.synthesis.regions import INFEASIBLE, VERIFIED
    from tiago_ftc.synthesis.stage import _descriptor_model, _ts_model
    from tiago_ftc.takagi_sugeno.augment import augment_descriptor

    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml")
    cfg = synthesis_config(None, robot)
    model, dm = _ts_model(robot, cfg), _descriptor_model(robot, cfg)
    gain = cfg.variant_integral_gain("weighted-bryson")
    alpha = cfg.region.alpha
    standard = strip_probe(
        augment_pdc(model, cfg.psi_value, True, gain), cfg.weights, alpha, cfg.solver,
        model.names, PDCVariant(tuning="stable"),
    )  # fmt: skip
    fuzzy = strip_probe(
        augment_descriptor(dm, cfg.psi_value, True, gain), cfg.weights, alpha, cfg.solver,
        dm.names, PDCVariant(tuning="stable", conditions="nonquadratic", ts_form="descriptor"),
    )  # fmt: skip
    assert standard(0.955)[0] == INFEASIBLE
    assert fuzzy(0.955)[0] == VERIFIED
