"""Joint stops (docs/simulation.md, "Joint stops"): a stiff, damped spring beyond each position
limit, in the compiled plant and in MuJoCo, recorded as a limit event."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import default_config_path, load_robot
from tiago_ftc.model.dynamics import HeadDynamics

URDF_HEAD = default_config_path("robot", "tiago_head_urdf")


def test_the_stop_pushes_back_beyond_a_limit_and_never_pulls():
    """Inside the range nothing; beyond it −kδ − c q̇ with k = ω²m, c = 2ζωm (m the joint's
    smallest inertia), clipped to point back into the range; the thesis head has none."""
    robot = load_robot(URDF_HEAD)
    dyn = HeadDynamics.from_config(robot)
    stops, st = dyn.stops, robot.joint_stops
    m = dyn._smallest_inertias()
    k, c = st.omega**2 * m, 2 * st.damping_ratio * st.omega * m
    hi = dyn.chain.q_max
    inside = np.asarray(stops([0.1, 0.2], [1.0, -1.0])).ravel()
    assert np.all(inside == 0.0)
    d = np.deg2rad(0.5)
    into = np.asarray(stops(hi + d, [0.2, 0.3])).ravel()  # moving further out
    assert into == pytest.approx(-k * d - c * np.array([0.2, 0.3]))
    leaving = np.asarray(stops(hi + 1e-4, [-5.0, -5.0])).ravel()  # moving back fast
    assert np.all(leaving == 0.0)  # the damper does not pull it out again
    assert (
        HeadDynamics.from_config(load_robot(default_config_path("robot", "tiago_head"))).stops
        is None
    )


def _pid_on_the_urdf_head(tmp_path, robot_file, *extra):
    res = CliRunner().invoke(
        app,
        ["simulate", "--robot", str(robot_file), "--scenario", "mass-on-top", "--controller",
         "pid", "--out", str(tmp_path / "out"), "--json", *extra],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)["runs"][0]


def test_a_run_that_leaves_a_limit_hits_the_stop(tmp_path):
    """The stock PD loop under the mass on the TIAGo URDF head: without stops the tilt falls to
    −77° on its −60° limit; with them it stays within a fraction of a degree of it, and the run
    records the stop as a limit event."""
    stopped = _pid_on_the_urdf_head(tmp_path, URDF_HEAD)
    lim = stopped["limits"]
    assert lim["stop_hit"] and lim["position_exceeded"]
    assert lim["position"]["channel"] == "theta2" and lim["position"]["value"] > -60.5
    free = yaml.safe_load(URDF_HEAD.read_text()) | {"joint_stops": None}
    free["urdf"]["path"] = str(URDF_HEAD.parent / free["urdf"]["path"])
    (tmp_path / "free.yaml").write_text(yaml.safe_dump(free))
    loose = _pid_on_the_urdf_head(tmp_path, tmp_path / "free.yaml", "--experiment", "free")
    assert not loose["limits"]["stop_hit"] and loose["limits"]["position"]["value"] < -70


def test_the_mujoco_head_has_the_same_stops(tmp_path):
    """The same run on the MuJoCo head (its stops as MuJoCo's limit constraint with the same ω
    and ζ): the tilt stays within a degree of its limit there too."""
    pytest.importorskip("mujoco", reason="the mujoco extra (make test installs it)")
    from tiago_ftc.config.names import load_scenario
    from tiago_ftc.config.scenario import ScenarioConfig

    scen = ScenarioConfig.model_validate(
        load_scenario("mass-on-top").model_dump() | {"plant": {"engine": "mujoco"}}
    )
    path = tmp_path / "mass-on-top-mj.yaml"
    path.write_text(yaml.safe_dump(scen.model_dump(mode="json")))
    res = CliRunner().invoke(
        app,
        ["simulate", "--robot", str(URDF_HEAD), "--scenario", str(path), "--controller", "pid",
         "--out", str(tmp_path / "out"), "--json"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    lim = json.loads(res.stdout)["runs"][0]["limits"]
    assert lim["stop_hit"] and lim["position"]["value"] > -61.0
