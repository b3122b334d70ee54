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
    variants = dict(synth_cfg.variants) | {"wb-d": v.model_copy(update={"ts_form": "descriptor"})}
    cfg = synth_cfg.model_copy(update={"variants": variants})
    res = synthesize(robot_cfg, cfg, ["weighted-bryson", "wb-d"], observers=False)
    return cfg, res


def test_a_descriptor_design_is_verified_in_the_strip(descriptor_synthesis):
    """Verified, stored with its form and premise bounds, its vertex poles (of E_i⁻¹(A_i − B K_i))
    inside the strip."""
    cfg, res = descriptor_synthesis
    d = res.controllers["wb-d"]
    assert d.ts_form == "descriptor" and d.verification.verified
    assert d.descriptor_bounds.shape == (2, 2) and d.K.shape[0] == 4
    lo, hi = d.pole_real_range
    assert cfg.region.beta < lo and hi < cfg.region.alpha
    assert {"lqr", "strip-upper", "strip-lower"} <= set(d.verification.group_margins)


def test_a_mutated_descriptor_design_is_refused(descriptor_synthesis, robot_cfg):
    """The re-check rebuilds every relaxed double-sum block from the stored matrices: one
    changed gain or a scaled Lyapunov matrix fails it."""
    cfg, res = descriptor_synthesis
    d, v = res.controllers["wb-d"], cfg.variants["wb-d"]
    dm = build_descriptor_model(HeadDynamics.from_config(robot_cfg), cfg.ts)
    aug = augment_descriptor(dm, cfg.psi_value, True, cfg.variant_integral_gain("wb-d"))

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
        ({"conditions": "nonquadratic"}, "conditions 'nonquadratic'"),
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
