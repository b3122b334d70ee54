"""Merged premises (:func:`tiago_ftc.synthesis.pdc.merged_premises`): a design solved on fewer
rules is kept only when every full vertex passes the NumPy check, and its verdicts never
certify the full problem."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import head_closed_loop

from tiago_ftc.cli.common import synthesis_config
from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
from tiago_ftc.config.models import Region
from tiago_ftc.synthesis import pdc
from tiago_ftc.synthesis.pdc import merged_premises, synthesize_pdc, verify_pdc_gains
from tiago_ftc.synthesis.stage import _augmented, _ts_model
from tiago_ftc.takagi_sugeno.premises import corner_bits


@pytest.fixture(scope="module")
def pr2():
    """PR2's head with its derived config: 32 rules, (M⁻¹)22 (z3) nearly constant."""
    return head_closed_loop("pr2", "weighted-bryson")


def test_only_a_premise_of_small_rank_one_effect_merges(pr2):
    cfg, aug, names, v = pr2
    data = pdc._problem_data(aug, v, cfg.weights, Region(alpha=0.993, beta=0.9), rule_names=names)
    merge = merged_premises(data["A_s"])
    assert merge is not None and merge.premises == (2,)  # z3 = (M⁻¹)22 only
    assert len(merge.groups) == 16 and sorted(i for g in merge.groups for i in g) == list(range(32))
    bits = corner_bits(5)
    for j, g in enumerate(merge.groups):
        # a group's rules differ in z3 alone, and its vertex is their mean
        assert len({tuple(np.delete(bits[i], 2)) for i in g}) == 1
        assert np.allclose(merge.mid[j], data["A_s"][list(g)].mean(axis=0), atol=1e-15)
    # the thesis head's two premises are both large: nothing merges
    thesis = load_robot(CONFIG_ROOT / "robot" / "tiago_head.yaml")
    tcfg = synthesis_config(None, thesis)
    taug, tnames = _augmented(tcfg, _ts_model(thesis, tcfg), v, tcfg.integral_gain)
    tdata = pdc._problem_data(taug, v, tcfg.weights, tcfg.region.target, rule_names=tnames)
    assert merged_premises(tdata["A_s"]) is None
    assert not tcfg.solver.merge_premises and cfg.solver.merge_premises


def test_a_merged_design_is_verified_on_every_full_vertex(pr2):
    """The design comes from the merged problem, its gains are the same across each group,
    and the full 32-vertex LMIs, rebuilt in NumPy, pass; γ is no worse than the full
    problem's by more than a percent (z3 moves the vertices by 5e-5)."""
    cfg, aug, names, v = pr2
    region = Region(alpha=0.993, beta=0.9)
    merged = synthesize_pdc("wb", aug, v, cfg.weights, region, cfg.solver, names)
    assert "z3 merged (16 of 32 rules)" in merged.info.attempts[0]
    assert merged.info.attempts[0].endswith("verified") and len(merged.info.attempts) == 1
    bits = corner_bits(5)
    for i in np.flatnonzero(bits[:, 2] == 0):  # each rule and its z3 twin: one gain
        twin = int(np.flatnonzero((bits == np.where(np.arange(5) == 2, 1, bits[i])).all(1))[0])
        assert twin != i and np.array_equal(merged.K[i], merged.K[twin])
    assert not np.array_equal(merged.K[0], merged.K[-1])  # the other premises still schedule
    ver = verify_pdc_gains(
        aug, merged.K, merged.Y, merged.gamma, v, cfg.weights, region, cfg.solver.eps, names,
        merged.cost_scale,
    )  # fmt: skip
    assert ver.verified and len(ver.margins) == 1 + 3 * 32
    full_solver = cfg.solver.model_copy(update={"merge_premises": False})
    full = synthesize_pdc("wb", aug, v, cfg.weights, region, full_solver, names)
    assert "merged" not in " ".join(full.info.attempts)
    assert merged.gamma <= 1.01 * full.gamma


def test_a_merged_solution_that_fails_the_full_check_is_refused(pr2, monkeypatch):
    """With no room for what the rank-one perturbations leave out (inflation 0: z3 frozen at
    its mean), the merged design fails on the full vertices: it is refused and the full
    problem solved. A merged problem that is infeasible (inflation 1e4) certifies nothing:
    the full problem is solved and verifies."""
    cfg, aug, names, v = pr2
    region = Region(alpha=0.993, beta=0.9)
    for inflation, verdict in ((0.0, "check fails"), (1e4, "merged: ")):
        monkeypatch.setattr(pdc, "MERGE_INFLATION", inflation)
        d = synthesize_pdc("wb", aug, v, cfg.weights, region, cfg.solver, names)
        assert verdict in d.info.attempts[0], d.info.attempts
        assert "merged" not in d.info.attempts[-1] and d.info.attempts[-1].endswith("verified")
        assert d.verification.verified


def test_a_strip_below_its_target_is_designed_on_the_full_problem():
    """Where a search had to go below the target, the strip is at the edge of what verifies
    and a merged design (posed with margin to spare) would fail the full check: the unit
    solves the full problem at once; at the target it tries the merged one first."""
    from tiago_ftc.synthesis.stage import DesignUnit, solve_unit

    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml")
    cfg = synthesis_config(None, robot)
    target = cfg.region.target_for(_ts_model(robot, cfg).dyn.joint_inertias())
    for beta, merged in ((target, True), (target - 0.05, False)):
        unit = DesignUnit(variants=("no-integral",), region=Region(alpha=0.993, beta=beta))
        res = solve_unit(robot, cfg, unit)
        attempts = res.controllers["no-integral"].info.attempts
        assert ("merged" in attempts[0]) is merged, attempts
