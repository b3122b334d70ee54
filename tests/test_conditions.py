"""Condition sets: the fuzzy-Lyapunov (nonquadratic) conditions beside the quadratic ones."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from pydantic import ValidationError

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import AutoStrip, PDCVariant, Region, SolverOptions
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.control.blocks import PDCLaw
from tiago_ftc.errors import ConfigError
from tiago_ftc.pipeline.batch import simulate_one
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
from tiago_ftc.synthesis.lmi import LMIProblem, cp, verify_lmis
from tiago_ftc.synthesis.pdc import (
    lyapunov_partition,
    nonquadratic_lmis,
    pdc_lmis,
    strip_probe,
    verify_pdc_gains,
)
from tiago_ftc.synthesis.stage import synthesize
from tiago_ftc.takagi_sugeno.augment import augment_pdc
from tiago_ftc.takagi_sugeno.premises import memberships

#: Two stable vertex matrices with no common quadratic Lyapunov function (found by a random
#: search; the quadratic problem is certified infeasible below), but a switched one.
PAIR = np.array([[[0.632, 0.518], [-1.066, 0.554]], [[0.425, 0.531], [0.465, 0.479]]])
SOLVER = SolverOptions()


def _solve(lmis, variables, objective):
    problem = LMIProblem("test", variables, lmis, objective)
    values, info = problem.attempt(SOLVER)
    return problem, values, info


def test_a_pair_without_a_common_lyapunov_matrix_has_a_fuzzy_one():
    """Quadratic: certified infeasible. Nonquadratic: verified in NumPy, and V = xᵀY(z)⁻¹x
    falls along random switching sequences (the property the conditions promise)."""
    B = np.zeros((2, 1))
    names = ["z1lo", "z1hi"]
    Y = cp.Variable((2, 2), symmetric=True)
    W = {f"W{i}": cp.Variable((1, 2)) for i in range(2)}
    q, values, info = _solve(pdc_lmis(PAIR, B, names, False, None), {"Y": Y} | W, cp.trace(Y))
    assert values is None and q.certified_infeasible(info)

    part = lyapunov_partition(2, (0,))
    Ys = {f"Y{c}": cp.Variable((2, 2), symmetric=True) for c in range(2)}
    W = {f"W{i}": cp.Variable((1, 2)) for i in range(2)}
    lmis = nonquadratic_lmis(PAIR, B, names, part, False, None)
    _, values, info = _solve(lmis, Ys | W, cp.trace(Ys["Y0"]) + cp.trace(Ys["Y1"]))
    assert values is not None
    assert verify_lmis(lmis, values, SOLVER.eps).verified

    Pinv = [np.linalg.inv(values[f"Y{c}"]) for c in range(2)]
    rng = np.random.default_rng(3)
    for _ in range(20):
        x, s = rng.normal(size=2), int(rng.integers(2))
        for _ in range(200):
            nxt = int(rng.integers(2))
            x_next = PAIR[s] @ x
            assert x_next @ Pinv[nxt] @ x_next < x @ Pinv[s] @ x
            x, s = x_next, nxt


def test_one_lyapunov_vertex_is_the_quadratic_problem(synth_cfg, ts_exact):
    """With no Lyapunov premise the nonquadratic blocks are the quadratic ones, block by block."""
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, True)
    n, m = aug.B.shape
    rng = np.random.default_rng(0)
    G = rng.normal(size=(n, n))
    values = {"Y": G @ G.T + n * np.eye(n), "gamma": 3.0}
    values |= {f"W{i}": rng.normal(size=(m, n)) for i in range(len(aug.A))}
    Qh, Rinv = rng.uniform(0.5, 2, n), rng.uniform(0.5, 2, m)
    region = Region(alpha=0.99, beta=0.5)
    quad = pdc_lmis(aug.A, aug.B, ts_exact.names, True, region, Qh, Rinv)
    part = lyapunov_partition(len(aug.A), ())
    fuzzy = nonquadratic_lmis(aug.A, aug.B, ts_exact.names, part, True, region, Qh, Rinv)
    a = verify_lmis(quad, values, 1e-6).margins
    b = verify_lmis(fuzzy, values | {"Y0": values["Y"]}, 1e-6).margins
    assert sorted(a.values()) == pytest.approx(sorted(b.values()), rel=1e-12, abs=1e-12)


@pytest.fixture(scope="module")
def nq_synthesis(synth_cfg, robot_cfg):
    """The thesis head's weighted-bryson variant under both condition sets (same strip)."""
    v = synth_cfg.variants["weighted-bryson"]
    variants = dict(synth_cfg.variants) | {
        "wb-nq": v.model_copy(update={"conditions": "nonquadratic"})
    }
    cfg = synth_cfg.model_copy(update={"variants": variants})
    res = synthesize(robot_cfg, cfg, ["weighted-bryson", "wb-nq"], observers=False)
    return cfg, res


def test_nonquadratic_design_is_verified_and_at_least_as_good(nq_synthesis):
    """Verified in the thesis's strip, its poles in it, and its LQR bound (in the cost's own
    units, γ/c) no worse than the common-Lyapunov design's: the quadratic solution is one of
    its feasible points."""
    cfg, res = nq_synthesis
    q, nq = res.controllers["weighted-bryson"], res.controllers["wb-nq"]
    assert nq.conditions == "nonquadratic" and nq.lyapunov_premises == ["z1"]
    assert nq.Y.shape == (2, 8, 8) and nq.verification.verified
    lo, hi = nq.pole_real_range
    assert cfg.region.beta < lo and hi < cfg.region.alpha
    assert nq.gamma / nq.cost_scale <= q.gamma / q.cost_scale * (1 + 1e-3)


def test_a_mutated_nonquadratic_design_is_refused(nq_synthesis, ts_exact):
    """The NumPy re-check rebuilds every fuzzy block: one changed Lyapunov vertex, or one
    changed gain, and it fails."""
    cfg, res = nq_synthesis
    d = res.controllers["wb-nq"]
    v = cfg.variants["wb-nq"]
    aug = augment_pdc(ts_exact, cfg.psi_value, True, cfg.variant_integral_gain("wb-nq"))

    def check(K, Y):
        return verify_pdc_gains(
            aug,
            K,
            Y,
            d.gamma,
            v,
            cfg.weights,
            cfg.region,
            cfg.solver.eps,
            ts_exact.names,
            d.cost_scale,
        )

    assert check(d.K, d.Y).verified
    Y = d.Y.copy()
    Y[1] *= 0.5
    assert not check(d.K, Y).verified
    K = d.K.copy()
    K[3] *= 1.5
    assert not check(K, d.Y).verified


def test_the_non_pdc_law_is_the_vertex_gain_at_a_vertex_and_a_solve_between(nq_synthesis):
    d = nq_synthesis[1].controllers["wb-nq"]
    F, P = d.law_matrices()
    law = PDCLaw(K=d.K, F=F, P=P)
    h, xi = ca.SX.sym("h", len(d.K)), ca.SX.sym("xi", d.K.shape[2])
    fn = ca.Function("law", [h, xi], [law(h, xi)])
    x = np.linspace(-1, 1, d.K.shape[2])
    for i in range(len(d.K)):
        e = np.eye(len(d.K))[i]
        assert np.asarray(fn(e, x)).ravel() == pytest.approx(-d.K[i] @ x, rel=1e-9, abs=1e-12)
    w = memberships(np.array([0.3, 0.7]), np.zeros(2), np.ones(2))
    want = -np.tensordot(w, F, 1) @ np.linalg.solve(np.tensordot(w, P, 1), x)
    assert np.asarray(fn(w, x)).ravel() == pytest.approx(want, rel=1e-9)


def test_a_nonquadratic_controller_tracks_in_the_compiled_loop(nq_synthesis, robot_cfg, tmp_path):
    """complete-pio with the fuzzy-Lyapunov law: the compiled loop (a linear solve per sample)
    tracks the thesis's mass-on-top as well as with the quadratic gains (within 10 %)."""
    cfg, _ = nq_synthesis
    designs = ensure_synthesis(
        robot=robot_cfg, synthesis=cfg, variants=["weighted-bryson", "wb-nq"], out=tmp_path
    ).result
    scen = load_scenario("mass-on-top")
    mse = {}
    for variant in ("weighted-bryson", "wb-nq"):
        ctrl = ControllerConfig.model_validate(
            load_controller("complete-pio").model_dump() | {"variant": variant}
        )
        res = simulate_one(
            robot=robot_cfg, synthesis=cfg, scenario=scen, controller=ctrl, designs=designs
        )
        err = np.rad2deg(
            np.c_[res.data.theta1 - res.data.theta1_des, res.data.theta2 - res.data.theta2_des]
        )
        mse[variant] = (err**2).mean(axis=0)
    assert np.all(mse["wb-nq"] < 1.1 * mse["weighted-bryson"] + 1e-3), mse


def test_what_a_condition_set_cannot_carry_is_refused(robot_cfg, synth_cfg):
    with pytest.raises(ValidationError, match="cannot carry an envelope"):
        PDCVariant(tuning="bryson", conditions="nonquadratic", envelope={"step_deg": [10, 10]})
    with pytest.raises(ValidationError, match="objective 'centre'"):
        PDCVariant(tuning="bryson", conditions="nonquadratic", objective="centre")
    with pytest.raises(ValidationError, match="nonquadratic only"):
        PDCVariant(tuning="bryson", lyapunov_premises=["z1"])
    v = PDCVariant(tuning="stable", conditions="nonquadratic", lyapunov_premises=["z9"])
    cfg = synth_cfg.model_copy(update={"variants": {"odd": v}})
    with pytest.raises(ConfigError, match="z9") as exc:
        synthesize(robot_cfg, cfg, observers=False)
    assert exc.value.key_path == "variants.odd.lyapunov_premises"


@pytest.mark.parametrize(
    ("reach", "chosen", "conditions", "probed"),
    [
        ({"quadratic": 0.8, "nonquadratic": 0.85}, 0.85, "nonquadratic", True),
        ({"quadratic": 0.9, "nonquadratic": 0.95}, 0.9, "quadratic", False),
        ({"quadratic": 0.8, "nonquadratic": 0.8}, 0.8, "quadratic", True),
    ],
)
def test_the_ladder_tries_nonquadratic_only_above_what_quadratic_reached(
    robot_cfg, synth_cfg, monkeypatch, reach, chosen, conditions, probed
):
    """region auto with the ladder: the less conservative set is searched only when the
    quadratic one missed the target, only above what it reached, and wins only if tighter."""
    import tiago_ftc.synthesis.stage as stage

    calls: list[tuple[str, float]] = []

    def fake_probe(aug, weights, alpha, solver, names, variant, keep=None):
        def probe(beta):
            calls.append((variant.conditions, beta))
            return (
                ("verified", "")
                if beta <= reach[variant.conditions] + 1e-9
                else ("infeasible", "cert")
            )

        return probe

    monkeypatch.setattr(stage, "strip_probe", fake_probe)
    auto = AutoStrip(beta_max=0.9, conditions=["quadratic", "nonquadratic"])
    cfg = synth_cfg.model_copy(update={"region": auto})
    model = stage._ts_model(robot_cfg, cfg)
    found = stage._strip_searches(model, cfg, ["weighted-bryson"], defer=False)
    records, failed = found.records, found.failed
    region, _, got = found.strips["weighted-bryson"]
    assert not failed and got == conditions == records["weighted-bryson"]["conditions"]
    assert region.beta == pytest.approx(chosen, abs=auto.tol)
    nq = [b for c, b in calls if c == "nonquadratic"]
    assert bool(nq) == probed
    assert all(b > reach["quadratic"] for b in nq)  # only tighter than quadratic's reach


@pytest.mark.parametrize(("head", "beta"), [("tiago_pro", 0.79), ("romeo", 0.89)])
def test_on_a_real_head_nonquadratic_verifies_a_strip_quadratic_is_certified_not_to(head, beta):
    """With the head's default settings (the integral-state model, α = 0.993), the common
    Lyapunov matrix for this strip is certified infeasible by Clarabel, and the fuzzy one over
    1/M11 verifies (benchmarks/bench_conditions.py found these strips: docs/robots.md)."""
    from tiago_ftc.cli.common import synthesis_config
    from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
    from tiago_ftc.synthesis.regions import INFEASIBLE, VERIFIED
    from tiago_ftc.synthesis.stage import _ts_model

    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / f"{head}.yaml")
    cfg = synthesis_config(None, robot)
    model = _ts_model(robot, cfg)
    aug = augment_pdc(model, cfg.psi_value, True, cfg.variant_integral_gain("weighted-bryson"))
    alpha = cfg.region.alpha
    verdict = {
        c: strip_probe(
            aug, cfg.weights, alpha, cfg.solver, model.names,
            PDCVariant(tuning="stable", conditions=c),
        )(beta)[0]
        for c in ("quadratic", "nonquadratic")
    }  # fmt: skip
    assert verdict == {"quadratic": INFEASIBLE, "nonquadratic": VERIFIED}


@pytest.mark.skipif(
    __import__("shutil").which("cc") is None and __import__("shutil").which("gcc") is None,
    reason="no C compiler (cc/gcc) on this machine",
)
def test_the_exported_c_carries_the_non_pdc_law(tmp_path):
    """``export`` of a nonquadratic controller: the C99 library (no heap, built with -Werror)
    steps exactly as the CasADi controller on random measurements."""
    from conftest import assert_export_steps_as_casadi

    params = assert_export_steps_as_casadi(
        tmp_path, "wb-nq", {"conditions": "nonquadratic"}, "complete-pio-nq"
    )
    assert params["pdc"]["conditions"] == "nonquadratic"
