"""The descriptor form: its model against the nonlinear step, its verified synthesis
(``ts_form: descriptor``), the law on its own rules, the compiled loop and the C export."""

from __future__ import annotations

import shutil

import casadi as ca
import numpy as np
import pytest
from pydantic import ValidationError

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.loader import default_config_path, load_robot
from tiago_ftc.config.models import PDCVariant
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.control.factory import controller_blocks
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.pipeline.batch import simulate_one
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
from tiago_ftc.synthesis.pdc import verify_pdc_gains
from tiago_ftc.synthesis.stage import synthesize
from tiago_ftc.takagi_sugeno.augment import augment_descriptor
from tiago_ftc.takagi_sugeno.descriptor import build_descriptor_model, descriptor_step

HEADS = default_config_path("robot", "tiago_head").parent / "heads"


@pytest.mark.parametrize("head", ["tiago_head", "dynamixel_pantilt", "nao"])
def test_the_descriptor_vertices_blend_to_the_descriptor_step(head):
    """E(h)⁻¹(A(h) x + B u) with the product memberships of the state is the semi-implicit
    Euler step of the nonlinear model exactly (E and A are affine in M and H), on the thesis
    head and on heads whose M12 ≠ 0 (16 rules)."""
    path = default_config_path("robot", head)
    robot = load_robot(path if path.is_file() else HEADS / f"{head}.yaml")
    dyn = HeadDynamics.from_config(robot)
    dm = build_descriptor_model(dyn, 0.01)
    assert dm.n_rules == 2 ** len(dm.premises) and np.allclose(dm.B[:2], 0.01 * np.eye(2))
    rng = np.random.default_rng(1)
    ch = dyn.chain
    for _ in range(25):
        x = np.r_[rng.uniform(-1, 1, 2) * ch.qd_max, rng.uniform(ch.q_min, ch.q_max)]
        u = rng.uniform(-1, 1, 2)
        E, A = dm.blend(dm.memberships(x)[0])
        got = np.linalg.solve(E, A @ x + dm.B @ u)
        want = descriptor_step(dyn, x, u, 0.01)
        assert got == pytest.approx(want, rel=1e-9, abs=1e-12)


@pytest.fixture(scope="module")
def descriptor_synthesis(synth_cfg, robot_cfg):
    """The thesis head's weighted-bryson on both forms, the thesis's strip."""
    v = synth_cfg.variants["weighted-bryson"]
    variants = dict(synth_cfg.variants) | {
        "wb-d": v.model_copy(update={"ts_form": "descriptor"}),
        "wb-dn": v.model_copy(update={"ts_form": "descriptor", "conditions": "nonquadratic"}),
    }
    cfg = synth_cfg.model_copy(update={"variants": variants})
    res = synthesize(robot_cfg, cfg, ["weighted-bryson", "wb-d", "wb-dn"], observers=False)
    return cfg, res


@pytest.mark.parametrize("name", ["wb-d", "wb-dn"])
def test_a_descriptor_design_is_verified_in_the_strip(descriptor_synthesis, name):
    """Verified, stored with its form and premise bounds, its vertex poles (of E_i⁻¹(A_i − B K_i))
    inside the strip; the fuzzy-Lyapunov one with a Lyapunov vertex per E vertex (the mass
    matrix's premise: two on the thesis head)."""
    cfg, res = descriptor_synthesis
    d = res.controllers[name]
    assert d.ts_form == "descriptor" and d.verification.verified
    assert d.descriptor_bounds.shape == (2, 2) and d.K.shape[0] == 4
    lo, hi = d.pole_real_range
    assert cfg.region.beta < lo and hi < cfg.region.alpha
    assert {"lqr", "strip-upper", "strip-lower"} <= set(d.verification.group_margins)
    if name == "wb-dn":
        assert d.conditions == "nonquadratic" and d.Y.shape[0] == 2
        assert sorted(set(d.lyapunov_vertex.tolist())) == [0, 1]
        F, P = d.law_matrices()
        assert F.shape == (4, 2, 8) and P.shape == (4, 8, 8)


def test_the_fuzzy_descriptor_conditions_are_the_quadratic_ones_with_equal_lyapunov_vertices():
    """With every Y_a equal to one Y, each fuzzy-Lyapunov decrease block (for every next
    vertex) is the quadratic descriptor block of the same rules exactly, relaxed blocks
    included; and the strip's multiset sums are positive combinations of its terms."""
    from tiago_ftc.config.models import Region
    from tiago_ftc.synthesis.pdc import descriptor_lmis, lyapunov_partition

    rng = np.random.default_rng(5)
    n, m, rules = 4, 2, 4
    A = np.eye(n) + 0.05 * rng.standard_normal((rules, n, n))
    B = rng.standard_normal((n, m))
    E = np.array([np.eye(n) * (1 + 0.1 * (i // 2)) for i in range(rules)])
    part = lyapunov_partition(rules, (0,))
    names = [f"z1{'lo' if i < 2 else 'hi'}-z2{'lo' if i % 2 == 0 else 'hi'}" for i in range(rules)]
    Y = np.eye(n) * 3.0
    W = {f"W{i}": 0.1 * rng.standard_normal((m, n)) for i in range(rules)}
    v = {"Y": Y, "Y0": Y, "Y1": Y} | W
    region = Region(alpha=0.99, beta=0.5)
    quad = {
        c.name: c.build(v, np.block) for c in descriptor_lmis(A, B, E, names, part, False, region)
    }
    fuzzy = descriptor_lmis(A, B, E, names, part, False, region, nonquadratic=True)
    decrease = [c for c in fuzzy if c.group == "stability"]
    assert len(decrease) == 2 * len([c for c in quad if c.startswith("stability")])
    for c in decrease:
        np.testing.assert_allclose(c.build(v, np.block), quad[c.name.split("→")[0]], atol=1e-14)
    # strip: 2 classes × C(4, 3) = 4 multisets of two E vertices, each edge
    assert len([c for c in fuzzy if c.group == "strip-upper"]) == 2 * 4


@pytest.mark.parametrize("name", ["wb-d", "wb-dn"])
def test_a_mutated_descriptor_design_is_refused(descriptor_synthesis, robot_cfg, name):
    """The re-check rebuilds every relaxed double-sum block from the stored matrices: one
    changed gain or a scaled Lyapunov matrix fails it."""
    cfg, res = descriptor_synthesis
    d, v = res.controllers[name], cfg.variants[name]
    dm = build_descriptor_model(HeadDynamics.from_config(robot_cfg), cfg.ts)
    aug = augment_descriptor(dm, cfg.psi_value, True, cfg.variant_integral_gain(name))

    def check(K, Y):
        return verify_pdc_gains(
            aug, K, Y, d.gamma, v, cfg.weights, cfg.region, cfg.solver.eps, dm.names,
            d.cost_scale,
        )  # fmt: skip

    assert check(d.K, d.Y).verified
    K = d.K.copy()
    K[2] *= 1.5
    assert not check(K, d.Y).verified
    assert not check(d.K, 0.2 * d.Y).verified


def test_the_law_blends_the_descriptor_rules(descriptor_synthesis, robot_cfg):
    """At run time the PDC law of a descriptor design uses the descriptor model's memberships
    of the controller's state, not the observer's (standard) rules."""
    cfg, res = descriptor_synthesis
    d = res.controllers["wb-d"]
    from tiago_ftc.synthesis.stage import _ts_model

    model = _ts_model(robot_cfg, cfg)
    blocks = controller_blocks(
        ControllerConfig.model_validate(
            load_controller("complete").model_dump()
            | {
                "variant": "wb-d",
                "observer": "none",
                "estimator": "none",
                "compensate_fault": False,
            }
        ),
        ts_model=model,
        pdc=d,
        observer=None,
        psi=cfg.psi_value,
    )
    sched = blocks.law.scheduler
    assert sched is not None and len(sched.names) == 2 and sched.names[0].startswith("d1")
    x = ca.SX.sym("x", 4)
    fn = ca.Function("h", [x], [sched.memberships(x)[1]])
    dm = build_descriptor_model(model.dyn, cfg.ts, bounds=tuple(d.descriptor_bounds))
    state = np.array([0.3, -0.2, 0.4, 0.5])
    assert np.asarray(fn(state)).ravel() == pytest.approx(dm.memberships(state)[0], rel=1e-12)


def test_a_descriptor_controller_tracks_in_the_compiled_loop(
    descriptor_synthesis, robot_cfg, tmp_path
):
    """complete-pio with the descriptor design tracks the thesis's mass-on-top within 1 deg²
    per joint, as the standard design does."""
    cfg, _ = descriptor_synthesis
    designs = ensure_synthesis(
        robot=robot_cfg, synthesis=cfg, variants=["wb-d"], out=tmp_path
    ).result
    ctrl = ControllerConfig.model_validate(
        load_controller("complete-pio").model_dump() | {"variant": "wb-d"}
    )
    res = simulate_one(
        robot=robot_cfg, synthesis=cfg, scenario=load_scenario("mass-on-top"), controller=ctrl,
        designs=designs,
    )  # fmt: skip
    err = np.rad2deg(
        np.c_[res.data.theta1 - res.data.theta1_des, res.data.theta2 - res.data.theta2_des]
    )
    assert not res.diverged and np.all((err**2).mean(axis=0) < 1.0)


def test_what_the_descriptor_form_cannot_carry_is_refused():
    for extra, what in (
        ({"conditions": "nonquadratic", "lyapunov_premises": ["z1"]}, "leave lyapunov_premises"),
        ({"objective": "centre"}, "objective 'centre'"),
        ({"envelope": {"step_deg": [10, 10]}}, "an envelope"),
    ):
        with pytest.raises(ValidationError, match=what):
            PDCVariant(tuning="bryson", ts_form="descriptor", **extra)


@pytest.mark.skipif(
    shutil.which("cc") is None and shutil.which("gcc") is None,
    reason="no C compiler (cc/gcc) on this machine",
)
def test_the_exported_c_carries_the_descriptor_law(tmp_path):
    """``export`` of a descriptor controller: the C99 library steps exactly as the CasADi
    controller (its own scheduler compiled in)."""
    from conftest import assert_export_steps_as_casadi

    assert_export_steps_as_casadi(tmp_path, "wb-d", {"ts_form": "descriptor"}, "complete-pio-d")


@pytest.mark.skipif(
    shutil.which("cc") is None and shutil.which("gcc") is None,
    reason="no C compiler (cc/gcc) on this machine",
)
def test_the_exported_c_carries_the_fuzzy_descriptor_law(tmp_path):
    """The non-PDC law on the descriptor rules (F(h) P(h)⁻¹ with the descriptor scheduler's
    memberships) steps in C exactly as in CasADi."""
    from conftest import assert_export_steps_as_casadi

    assert_export_steps_as_casadi(
        tmp_path,
        "wb-dn",
        {"ts_form": "descriptor", "conditions": "nonquadratic"},
        "complete-pio-dn",
    )
