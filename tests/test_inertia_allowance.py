"""The inertia allowance (docs/synthesis.md, "Inertia allowance"): the designs are built on the
head with a point mass's inertia on the fault link, the controller compensates the robot's own
gravity, and a heavy load no longer turns the fault compensation into acceleration feedback."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import (
    FaultPoint,
    InertiaAllowance,
    SynthesisConfig,
    with_inertia_allowance,
)
from tiago_ftc.model.dynamics import HeadDynamics


@pytest.mark.parametrize("point", [None, (0.098, 0.0, 0.04), (0.05, -0.03, 0.02)])
def test_the_allowance_is_a_point_mass_on_the_fault_link(robot_cfg, point):
    """Against the point mass's own dynamics: M(q) gains m JᵀJ and G(q) gains −m Jᵀg, J the
    translational Jacobian of the point (the fault Jacobian of a robot whose fault point it
    is), at random poses; the merged link's tensor is physical (validated)."""
    m = 0.75
    merged = with_inertia_allowance(robot_cfg, InertiaAllowance(mass=m, point=point))
    at = (
        robot_cfg
        if point is None
        else robot_cfg.model_copy(update={"fault_point": FaultPoint(link=-1, point=point)})
    )
    base, loaded, probe = (HeadDynamics.from_config(r) for r in (robot_cfg, merged, at))
    g = np.asarray(robot_cfg.gravity)
    rng = np.random.default_rng(3)
    for q in rng.uniform(-1.2, 1.2, size=(6, 2)):
        J = probe.fault_jacobian(q)
        np.testing.assert_allclose(
            loaded.mass_matrix(q) - base.mass_matrix(q), m * J.T @ J, atol=1e-12
        )
        np.testing.assert_allclose(loaded.gravity(q) - base.gravity(q), -m * J.T @ g, atol=1e-12)
    assert merged.joints[1].link.mass == pytest.approx(robot_cfg.joints[1].link.mass + m)
    assert merged.joints[0] == robot_cfg.joints[0]


def test_designs_carry_the_allowance_and_the_controller_the_robots_gravity(robot_cfg, tmp_path):
    """The payload synthesis verifies (every LMI re-checked as always) on the heavier model,
    and the loop built from it compensates the robot's own gravity, not the allowance's."""
    from tiago_ftc.config.names import load_controller
    from tiago_ftc.control.controller import controller_block
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

    cfg = load_config(default_config_path("synthesis", "payload"), SynthesisConfig)
    res = ensure_synthesis(
        robot=robot_cfg, synthesis=cfg, variants=["weighted-bryson"], out=tmp_path
    ).result
    design, pio = res.controllers["weighted-bryson"], res.observers["pio"]
    assert design.verification.verified and pio.verification.verified
    model_robot = res.ts_model.dyn.config
    assert model_robot.joints[1].link.mass == pytest.approx(robot_cfg.joints[1].link.mass + 0.75)
    block = controller_block(
        load_controller("complete-pio"), robot=robot_cfg, ts_model=res.ts_model,
        pdc=design, observer=pio, psi=cfg.psi_value,
    )  # fmt: skip
    q = np.array([0.3, -0.4])
    np.testing.assert_allclose(
        np.asarray(block.gravity(q)).ravel(), HeadDynamics.from_config(robot_cfg).gravity(q)
    )


@pytest.mark.slow
def test_an_allowance_holds_a_heavy_load_on_fast_moves(tmp_path):
    """heavy-load-fast (1.5 kg, 8 cm beside COG2, the pan up to 1.3 rad/s): complete-pio
    designed on the head as it is oscillates (the estimate of the inertial torque fed back);
    designed with the 0.75 kg allowance it tracks within 1 deg² per joint and estimates the
    tilt torque within 10 %."""
    from tiago_ftc.evaluate.metrics import trace_metrics
    from tiago_ftc.pipeline.run_store import read_trace

    def run(*config: str) -> dict:
        res = CliRunner().invoke(
            app,
            ["simulate", "--scenario", "heavy-load-fast", "--controller", "complete-pio",
             "--out", str(tmp_path / "out"), "--json", "--replace", *config],
        )  # fmt: skip
        assert res.exit_code == 0, res.output
        (r,) = json.loads(res.stdout)["runs"]
        return r | trace_metrics(read_trace(r["csv"]))

    bare = run()
    allowed = run("--config", str(default_config_path("synthesis", "payload")))
    assert min(bare["mse_deg2"]) > 10.0 and not bare["limits_ok"]
    assert max(allowed["mse_deg2"]) <= 1.0 and allowed["verdict"] == "tracking"
    assert allowed["f2_mean_pct"] <= 10.0
