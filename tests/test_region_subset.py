"""A region probe's corner subset (:func:`tiago_ftc.synthesis.regions.corner_subset`): a few
rules' LMIs, whose certificate of infeasibility is the full problem's, settle a probe first."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import head_closed_loop

from tiago_ftc.cli.common import synthesis_config
from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
from tiago_ftc.config.models import Region
from tiago_ftc.synthesis import pdc, stage
from tiago_ftc.synthesis.pdc import strip_probe
from tiago_ftc.synthesis.regions import INFEASIBLE, VERIFIED, corner_subset
from tiago_ftc.synthesis.stage import _ts_model
from tiago_ftc.takagi_sugeno.premises import corner_bits


def test_the_subset_is_the_corners_of_the_two_strongest_premises():
    rng = np.random.default_rng(3)
    bits = corner_bits(5)
    scale = np.array([0.01, 1.0, 0.1, 2.0, 0.001])  # premises 4 and 2 (1-based) move A most
    D = rng.standard_normal((5, 3, 3))
    A = np.array([np.eye(3) + np.einsum("k,k,kij->ij", b, scale, D) for b in bits])
    subset = corner_subset(A)
    assert subset is not None and len(subset) == 8
    strong, weak = [1, 3], [0, 2, 4]
    # all four corners of the strong premises, each with the weak ones all low and all high
    seen = {(tuple(bits[i, strong]), tuple(bits[i, weak])) for i in subset}
    assert {s for s, _ in seen} == {(0, 0), (0, 1), (1, 0), (1, 1)}
    assert {w for _, w in seen} == {(0, 0, 0), (1, 1, 1)}
    # too few rules to save anything, or no product of premises
    assert corner_subset(A[:8]) is None and corner_subset(A[:24]) is None


@pytest.fixture(scope="module")
def tiago_pro():
    """TIAGo Pro's head, integral model: its tightest strip is beta 0.75 (docs/robots.md)."""
    cfg, aug, names, v = head_closed_loop("tiago_pro", "stable")
    return cfg, aug, names, v, cfg.solver.model_copy(update={"merge_premises": False})


def test_a_subset_certificate_is_one_of_the_full_problem(tiago_pro):
    """At beta 0.8 the corner rules refute the probe; the full 32-rule problem, solved on its
    own, is certified infeasible there too. At beta 0.7 the subset cannot refute, and the
    full problem's verified solution answers."""
    cfg, aug, names, v, solver = tiago_pro
    probe = strip_probe(aug, cfg.weights, cfg.region.alpha, solver, names, v, {})
    verdict, detail = probe(0.8)
    assert verdict == INFEASIBLE and detail.endswith("on 8 of 32 rules")
    data = pdc._problem_data(
        aug, pdc._stable(v), cfg.weights, Region(alpha=cfg.region.alpha, beta=0.8), rule_names=names
    )
    full, _ = pdc._problem(data, names)
    values, info = full.attempt(solver)
    assert values is None and full.certified_infeasible(info)
    verdict, detail = probe(0.7)
    assert verdict == VERIFIED and "rules" not in detail


def test_a_model_with_only_lqr_designs_is_designed_at_the_target_without_a_probe():
    """PR2's no-integral model (one LQR variant) is not searched: its corners do not refute the
    target, and its design verified there is the search's answer. The integral model, whose
    ``stable`` tuning is a probe's problem, is searched as before."""
    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml")
    cfg = synthesis_config(None, robot)
    model = _ts_model(robot, cfg)
    found = stage._strip_searches(model, cfg, ["stable", "no-integral"])
    assert found.provisional == {"no-integral"} and "stable" in found.records
    assert found.strips["no-integral"][0].beta == 0.9
    unit = stage._with_strip(stage.DesignUnit(variants=("no-integral",)), found)
    assert unit.provisional
    res = stage.solve_unit(robot, cfg, unit, model=model)
    record = res.regions["no-integral"]
    assert record["chosen"] == 0.9 and len(record["steps"]) == 1
    assert record["steps"][0]["detail"] == "the no-integral design there, verified"
    assert res.controllers["no-integral"].verification.verified


def test_a_provisional_target_that_fails_is_searched_by_its_unit(tiago_pro, monkeypatch):
    """With the corner refutation switched off, TIAGo Pro's no-integral model is designed at the
    target first; that fails, and the unit searches the strip itself: the record of the search
    the synthesis's own process makes, below the target, the next tighter probe certified
    infeasible, and the design in that strip."""
    cfg = tiago_pro[0]
    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / "tiago_pro.yaml")
    model = _ts_model(robot, cfg)
    monkeypatch.setattr(stage, "corner_certificate", lambda *a, **k: None)
    found = stage._strip_searches(model, cfg, ["no-integral"])
    assert found.provisional == {"no-integral"}
    unit = stage._with_strip(stage.DesignUnit(variants=("no-integral",)), found)
    res = stage.solve_unit(robot, cfg, unit, model=model)
    record = res.regions["no-integral"]
    assert (
        record
        == stage._strip_searches(model, cfg, ["no-integral"], defer=False).records["no-integral"]
    )
    beta = record["chosen"]
    assert beta < 0.9 and record["steps"][0]["value"] == 0.9
    tighter = min((s for s in record["steps"] if s["value"] > beta), key=lambda s: s["value"])
    assert tighter["verdict"] == INFEASIBLE
    design = res.controllers["no-integral"]
    assert design.verification.verified and design.region.beta == beta


def test_a_head_whose_vertices_are_no_plant_is_settled_by_one_probe_per_search():
    """iCub's 24 non-mechanical vertices: no model is designed provisionally, each strip search
    and the PI observer's disk search probe the loosest value first, and its certificate ends
    the search."""
    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / "icub.yaml")
    cfg = synthesis_config(None, robot)
    model = _ts_model(robot, cfg)
    assert model.nonphysical_rules
    found = stage._strip_searches(model, cfg, ["stable", "no-integral"])
    assert not found.provisional and set(found.failed) == {"stable", "no-integral"}
    for name in ("stable", "no-integral"):
        steps = found.records[name]["steps"]
        assert [s["value"] for s in steps] == [cfg.region.beta_min]
        assert steps[0]["verdict"] == INFEASIBLE
    res = stage.solve_unit(robot, cfg, stage.DesignUnit(observer="pio"), model=model)
    # the refused search is recorded too (summary.json's regions): one step, certified
    steps = res.regions["pio"]["steps"]
    assert [s["value"] for s in steps] == [cfg.pio.region.radius_max]
    assert steps[0]["verdict"] == INFEASIBLE and res.regions["pio"]["chosen"] is None
    ((name, exc),) = res.failures
    assert name == "pio" and "limits.position_deg" in exc.suggestion
    # the loosest disk alone: no target probed before it ("; the target was …")
    assert f"not even the loosest r = {cfg.pio.region.radius_max:g}" in str(exc)
    assert "the target was" not in str(exc)
