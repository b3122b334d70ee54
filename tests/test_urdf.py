"""Robots from URDF (docs/robots.md): loader, lumping, dynamics against Pinocchio, exact TS, errors."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
from tiago_ftc.errors import ConfigError
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.pipeline.run_store import read_trace
from tiago_ftc.synthesis.defaults import WORKING_VARIANTS
from tiago_ftc.takagi_sugeno.model import build_ts_model

runner = CliRunner()
DATA = Path(__file__).parent / "data"
TIAGO_URDF = CONFIG_ROOT / "robot" / "tiago_head_urdf.urdf"
TIAGO_YAML = CONFIG_ROOT / "robot" / "tiago_head_urdf.yaml"
TEST_URDF = DATA / "pantilt_y.urdf"
TEST_YAML = DATA / "pantilt_y.yaml"

#: (robot source, URDF, head joints, joints Pinocchio must lock)
HEADS = {
    "tiago": (TIAGO_YAML, TIAGO_URDF, ("head_1_joint", "head_2_joint"), ()),
    "pantilt_y": (TEST_YAML, TEST_URDF, ("pan_joint", "tilt_joint"), ("torso_joint",)),
}


@pytest.fixture(scope="module", params=list(HEADS))
def head(request):
    src, urdf, names, locked = HEADS[request.param]
    dyn = HeadDynamics.from_file(src)
    full = pin.buildModelFromUrdf(str(urdf))
    ids = [full.getJointId(n) for n in locked]
    model = pin.buildReducedModel(full, ids, pin.neutral(full)) if ids else full
    assert [model.names[i] for i in range(1, model.njoints)] == list(names)
    return request.param, dyn, model


def test_inverse_dynamics_mass_and_gravity_match_pinocchio(head):
    """≥ 200 random states: τ, M(q), G(q) to ≤ 1e-9 (N·m, kg·m²) against a reduced model."""
    name, dyn, model = head
    data = model.createData()
    ch = dyn.chain
    rng = np.random.default_rng(1)
    worst = np.zeros(3)
    for _ in range(250):
        q = rng.uniform(ch.q_min, ch.q_max)
        v = rng.uniform(-ch.qd_max, ch.qd_max)
        a = rng.uniform(-20.0, 20.0, 2)
        tau = np.asarray(dyn.fn.inverse(q, v, a)).ravel()
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        G = pin.computeGeneralizedGravity(model, data, q)
        worst = np.maximum(
            worst,
            [
                np.abs(tau - pin.rnea(model, data, q, v, a)).max(),
                np.abs(dyn.mass_matrix(q) - M).max(),
                np.abs(dyn.gravity(q) - G).max(),
            ],
        )
    assert worst.max() <= 1e-9, (name, worst)


def test_tiago_urdf_head_is_the_published_one():
    """The camera is lumped into the tilt body: 0.881 kg and a 0.71 N·m peak gravity torque."""
    r = load_robot(TIAGO_URDF)
    assert [j.name for j in r.joints] == ["head_1_joint", "head_2_joint"]
    assert r.joints[1].link.mass == pytest.approx(0.66123 + 0.2197)
    np.testing.assert_allclose(r.torque_limits, [5.197, 2.77])
    assert r.joints[0].limits.position_deg == pytest.approx((-75.0, 75.0))
    assert r.joints[1].limits.position_deg == pytest.approx((-60.0, 45.0))
    dyn = HeadDynamics.from_config(r)
    q2 = np.linspace(np.deg2rad(-60), np.deg2rad(45), 400)
    peak = max(abs(dyn.gravity([0.0, v])[1]) for v in q2)
    assert peak == pytest.approx(0.712, abs=2e-3)
    assert abs(dyn.mass_matrix([0.0, 0.3])[0, 1]) > 1e-7  # products of inertia couple the joints
    # the YAML beside it names the servo its joints have, which a URDF cannot say
    assert load_robot(TIAGO_YAML) == r.model_copy(
        update={"name": "tiago_head_urdf", "servo": "mx64_true"}
    )


def test_lumping_matches_the_sum_of_the_parts():
    """Mass, COM and inertia of a lumped body: parallel axes, rotated frames (test head)."""
    r = load_robot(TEST_YAML)
    pan, tilt = r.joints
    assert pan.link.mass == pytest.approx(0.4)  # pan_link has no inertial: bracket + riser
    assert tilt.link.mass == pytest.approx(0.9)
    I = tilt.link.inertia_matrix()
    assert np.all(np.linalg.eigvalsh(I) > 0)
    # the tilt body's inertia about the tilt axis (y) from Pinocchio's merged body
    full = pin.buildModelFromUrdf(str(TEST_URDF))
    body = full.inertias[full.getJointId("tilt_joint")]
    assert body.mass == pytest.approx(0.9)
    np.testing.assert_allclose(body.lever, tilt.link.com, atol=1e-12)
    np.testing.assert_allclose(body.inertia, I, atol=1e-12)


@pytest.mark.parametrize("name", list(HEADS))
def test_general_ts_model_is_exact(name):
    """Σ h_i A_i, Σ h_i B_i equal A(x), B(x) anywhere in the box (hypothesis, ≤ 1e-10 rel.)."""
    dyn = HeadDynamics.from_file(HEADS[name][0])
    m = build_ts_model(dyn, 0.01, "exact")
    assert m.kind == "general" and m.n_rules == 2 ** len(m.premises)
    ch = dyn.chain
    lo = np.array([-ch.qd_max[0], -ch.qd_max[1], ch.q_min[0], ch.q_min[1]])
    hi = np.array([ch.qd_max[0], ch.qd_max[1], ch.q_max[0], ch.q_max[1]])

    @settings(max_examples=150, deadline=None, derandomize=True)
    @given(st.lists(st.floats(0.0, 1.0), min_size=4, max_size=4))
    def check(u):
        x = lo + np.array(u) * (hi - lo)
        A, B = m.matrices(x)
        Ah, Bh = m.blend(m.memberships(x))
        scale = max(np.abs(A).max(), np.abs(B).max())
        assert np.abs(Ah - A).max() <= 1e-10 * scale
        assert np.abs(Bh - B).max() <= 1e-10 * scale
        # and A(x) x + B(x) u is the gravity-free vector field
        uu = np.array([0.3, -0.2])
        f = m.vector_field(x, uu) - m.gravity_term(x)
        assert np.abs(A @ x + B @ uu - f).max() <= 1e-10 * max(np.abs(f).max(), 1.0)

    check()


def test_general_builder_finds_the_thesis_premises(ts_exact, dyn):
    """On the thesis head the general construction gives ζ1, ζ2 and the same vertices."""
    g = build_ts_model(dyn, 0.01, "general")
    assert g.n_rules == 4
    np.testing.assert_allclose(g.lower, ts_exact.lower, rtol=1e-12)
    np.testing.assert_allclose(g.upper, ts_exact.upper, rtol=1e-12)
    np.testing.assert_allclose(g.Ad, ts_exact.Ad, atol=1e-12)
    np.testing.assert_allclose(g.Bd, ts_exact.Bd, atol=1e-12)


def test_model_cli_reports_premises_and_rules_for_a_urdf():
    res = runner.invoke(app, ["model", "--robot", str(TIAGO_URDF), "--json"])
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    text = json.dumps(js)
    assert "32" in text and "M^-1" in text


# --------------------------------------------------------------------------- bad input


def _urdf(tmp_path, text: str) -> Path:
    p = tmp_path / "bad.urdf"
    p.write_text(text)
    return p


def _expect_exit_2(args, *needles):
    res = runner.invoke(app, args)
    assert res.exit_code == 2, res.output
    assert "Traceback" not in res.output
    for n in needles:
        assert n in res.output, (n, res.output)


def test_bad_urdf_inputs_exit_2_naming_file_and_element(tmp_path):
    good = TEST_URDF.read_text()
    # a URDF that does not parse
    p = _urdf(tmp_path, good.replace("</robot>", ""))
    _expect_exit_2(["config", "validate", str(p)], "bad.urdf", "does not parse")
    # three movable joints, none named as a head's: the movable ones are listed (named pan
    # and tilt, the test head's are found)
    assert load_robot(TEST_URDF).source.endswith("#pan_joint,tilt_joint")
    p = _urdf(tmp_path, good.replace("pan_joint", "j_a").replace("tilt_joint", "j_b"))
    _expect_exit_2(["model", "--robot", str(p)], "j_a", "j_b", "torso_joint")
    # a missing joint name
    y = tmp_path / "r.yaml"
    y.write_text(f"urdf: {{path: {TEST_URDF}, joints: [pan_joint, nope_joint]}}\n")
    _expect_exit_2(["model", "--robot", str(y)], "nope_joint")
    # a joint that is not revolute
    p = _urdf(
        tmp_path,
        good.replace('name="tilt_joint" type="revolute"', 'name="tilt_joint" type="prismatic"'),
    )
    y.write_text(f"urdf: {{path: {p}, joints: [pan_joint, tilt_joint]}}\n")
    _expect_exit_2(["model", "--robot", str(y)], "tilt_joint", "prismatic", "revolute")
    # an inertia that is not positive definite after lumping
    p = _urdf(
        tmp_path,
        good.replace(
            'ixx="0.003" iyy="0.0035" izz="0.0025"', 'ixx="-0.01" iyy="0.0035" izz="0.0025"'
        ),
    )
    y.write_text(f"urdf: {{path: {p}, joints: [pan_joint, tilt_joint]}}\n")
    _expect_exit_2(["model", "--robot", str(y)], "bad.urdf", "tilt_link", "positive semi-definite")
    # a head joint without an axis (a fixed joint's zero axis is ignored, as URDF says)
    p = _urdf(tmp_path, good.replace('<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>', 1))
    y.write_text(f"urdf: {{path: {p}, joints: [pan_joint, tilt_joint]}}\n")
    _expect_exit_2(["model", "--robot", str(y)], "joint[pan_joint].axis", "zero axis")


def _two_link_urdf(tilt_inertial: str) -> str:
    """A bare pan–tilt: the pan link a box, the tilt link as given; generated-file habits
    included (a fixed joint with a zero axis)."""
    return f"""<?xml version="1.0"?>
<robot name="bare">
  <link name="base"/>
  <joint name="pan" type="revolute">
    <parent link="base"/><child link="pan_link"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="3" velocity="3"/>
  </joint>
  <link name="pan_link">
    <inertial><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tilt" type="revolute">
    <parent link="pan_link"/><child link="tilt_link"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="3" velocity="3"/>
  </joint>
  <link name="tilt_link">{tilt_inertial}</link>
  <joint name="camera_joint" type="fixed">
    <parent link="tilt_link"/><child link="camera"/>
    <origin xyz="0.05 0 0"/><axis xyz="0 0 0"/>
  </joint>
  <link name="camera"/>
</robot>
"""


def test_point_masses_are_bodies_but_a_joint_must_move_some_inertia(tmp_path):
    """Simplified models give point masses (a zero tensor about the COM): a tilt body that is
    a point mass off the axis has M22 = m·d²; one on the axis moves nothing, and the model is
    refused naming the pose (exit 2), not divided by zero later."""
    point = '<inertial><origin xyz="0.1 0 0"/><mass value="0.4"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>'
    off = _urdf(tmp_path, _two_link_urdf(point))
    dyn = HeadDynamics.from_file(off)
    assert dyn.mass_matrix([0.0, 0.3])[1, 1] == pytest.approx(0.4 * 0.1**2, rel=1e-12)
    on = tmp_path / "on.urdf"
    on.write_text(_two_link_urdf(point.replace('xyz="0.1 0 0"', 'xyz="0 0 0"')))
    _expect_exit_2(["model", "--robot", str(on)], "on.urdf", "mass matrix is singular", "tilt = ")


def test_the_summary_says_when_gravity_loads_the_first_joint():
    """The made-up head's mount is tilted: gravity loads its pan joint; not the thesis's."""
    from tiago_ftc.takagi_sugeno.summary import model_summary

    assert model_summary(HeadDynamics.from_file(TEST_YAML))["G1_max"] > 1e-3
    assert model_summary(HeadDynamics.default())["G1_max"] < 1e-12
    res = runner.invoke(app, ["model", "--robot", str(TEST_YAML)])
    assert res.exit_code == 0 and "gravity also loads the first joint" in res.output


def test_loader_errors_are_config_errors(tmp_path):
    with pytest.raises(ConfigError) as exc:
        load_robot(tmp_path / "missing.urdf")
    assert "not found" in str(exc.value)


@pytest.mark.slow
def test_synthesis_and_tracking_on_the_tiago_urdf_head(tmp_path):
    """Every variant and observer verifies; complete-pio tracks the mass-on-top within 1 deg²."""
    out = tmp_path / "out"
    res = runner.invoke(
        app, ["synthesize", "--robot", str(TIAGO_YAML), "--out", str(out), "--json"]
    )
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert all(c["verified"] for c in js["controllers"].values())
    # the variants a user of the head needs (the thesis's tuning study and fidelity readings
    # only on request), in the automatic strip, found from the thesis's target
    assert set(js["controllers"]) == set(WORKING_VARIANTS)
    # the thesis's 0.9, or a little looser where this head is a little lighter
    assert 0.89 <= js["regions"]["weighted-bryson"]["target"] <= 0.9
    assert "region auto (" in res.stderr
    assert {"ruio-tilt", "pio"} <= set(js["observers"])
    assert all(o["verified"] for o in js["observers"].values())
    res = runner.invoke(
        app,
        [
            "simulate",
            "--robot",
            str(TIAGO_YAML),
            "--scenario",
            "mass-on-top",
            "--controller",
            "complete-pio",
            "--out",
            str(out),
            "--json",
        ],
    )
    assert res.exit_code == 0, res.output
    run = json.loads(res.stdout)["runs"][0]
    assert not run["diverged"] and max(run["mse_deg2"]) <= 1.0


# --------------------------------------------------------------------------- limits, mismatch


def _scenario(tmp_path: Path, amp1: float, clip: bool = False) -> Path:
    p = tmp_path / "far.yaml"
    clip_line = "  clip_to_limits: true\n" if clip else ""
    p.write_text(
        "name: far\nduration: 20\nreference:\n  kind: sine\n"
        + clip_line
        + f"  sine:\n    - {{amplitude_deg: {amp1}, omega: 0.1}}\n"
        "    - {amplitude_deg: 30.0, omega: 0.2}\nfault: {magnitude: {kind: none}}\n"
    )
    return p


def test_reference_beyond_a_limit_is_refused_unless_clipped(tmp_path):
    out = tmp_path / "out"
    args = ["simulate", "--controller", "complete", "--out", str(out)]
    _expect_exit_2(
        ["simulate", "--scenario", str(_scenario(tmp_path, 80.0)), *args[1:]],
        "pan",
        "75",
        "t = 12.16 s",
        "clip_to_limits",
        "far.yaml",
    )
    assert not out.exists()  # nothing written, not even the synthesis
    res = runner.invoke(
        app, ["simulate", "--scenario", str(_scenario(tmp_path, 80.0, clip=True)), *args[1:]]
    )
    assert res.exit_code == 0, res.output

    d = read_trace(out / "adhoc" / "runs" / "far" / "complete.parquet")
    assert np.rad2deg(d.theta1_des).max() <= 75.0 + 1e-6  # the CSV keeps 9 significant digits
    assert np.rad2deg(d.theta1_des).max() == pytest.approx(75.0)


def test_structural_mismatch_runs_on_the_plant(tmp_path):
    """--plant: designed on the thesis model, simulated on the URDF head; named <ctrl>@<plant>."""
    out = tmp_path / "out"
    common = ["--scenario", "mass-on-top", "--controller", "complete-pio", "--duration", "20"]
    res = runner.invoke(
        app, ["simulate", *common, "--plant", str(TIAGO_YAML), "--out", str(out), "--json"]
    )
    assert res.exit_code == 0, res.output
    run = json.loads(res.stdout)["runs"][0]
    assert run["controller"] == "complete-pio@tiago_head_urdf"
    side = json.loads(Path(run["sidecar"]).read_text())
    assert side["resolved_config"]["plant"]["name"] == "tiago_head_urdf"
    assert side["resolved_config"]["robot"]["name"] == "tiago_head"
    nominal = runner.invoke(app, ["simulate", *common, "--out", str(out), "--json"])
    nom = json.loads(nominal.stdout)["runs"][0]
    # a different plant gives different numbers, and the loop still tracks
    assert run["mse_deg2"] != nom["mse_deg2"] and max(run["mse_deg2"]) < 1.0

    d = read_trace(run["trace"])
    plant = HeadDynamics.from_file(TIAGO_YAML)
    # the plant's torque limits saturate the applied torque (2.77 N·m on the tilt joint)
    assert np.abs(d.tau2).max() <= plant.chain.torque_limits[1] + 1e-12


def test_vertices_that_are_no_mechanical_plant_are_found_and_named(tmp_path):
    """A pitch–yaw neck (iCub-like: the yaw body a point mass 11 cm off its axis) couples the
    joints strongly; its independent premise ranges combine into vertices whose inverse mass
    matrix is indefinite. `model` lists them; the thesis head has none."""
    from tiago_ftc.takagi_sugeno.model import build_ts_model, nonphysical_input_block

    assert nonphysical_input_block(np.array([[1.0, 2.0], [2.0, 1.0]]))
    assert not nonphysical_input_block(np.array([[2.0, 1.0], [1.0, 2.0]]))
    assert build_ts_model(HeadDynamics.default(), 0.01, "exact").nonphysical_rules == []
    point = (
        '<inertial><origin xyz="0.02 -0.11 0"/><mass value="1.3"/>'
        '<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>'
    )
    text = (
        _two_link_urdf(point)
        .replace('<axis xyz="0 0 1"/><limit lower="-1"', '<axis xyz="0 1 0"/><limit lower="-1"')
        .replace('<axis xyz="0 1 0"/><limit lower="-0.8"', '<axis xyz="0 0 1"/><limit lower="-0.8"')
    )
    wide = tmp_path / "neck.urdf"
    wide.write_text(text)
    bad = build_ts_model(HeadDynamics.from_file(wide), 0.01, "exact").nonphysical_rules
    assert 0 < len(bad) < 32
    res = runner.invoke(app, ["model", "--robot", str(wide)])
    assert res.exit_code == 0 and f"{len(bad)} of 32 vertices are no mechanical plant" in res.output


def test_every_missing_urdf_limit_is_reported_at_once(tmp_path):
    """A URDF without limits gets one error listing all of them (both joints' positions,
    velocities and efforts), not one per try; the robot YAML's values fill them."""
    bare = re.sub(
        r"<limit [^>]*/>",
        "",
        _two_link_urdf(
            "<inertial><mass value='0.2'/>"
            "<inertia ixx='0.001' iyy='0.001' izz='0.001' ixy='0' ixz='0' iyz='0'/></inertial>"
        ),
    )
    p = _urdf(tmp_path, bare)
    res = runner.invoke(app, ["model", "--robot", str(p)])
    assert res.exit_code == 2, res.output
    text = " ".join(res.output.split())
    for joint in ("'pan'", "'tilt'"):
        for what in ("position limits", "velocity limit", "effort limit"):
            assert f"joint {joint}: {what}" in text, text
    y = tmp_path / "r.yaml"
    y.write_text(
        f"urdf: {{path: {p}}}\ntorque_limit: [3, 3]\n"
        "limits: [{position_deg: [-60, 60], velocity: 3}, {position_deg: [-45, 45], velocity: 3}]\n"
    )
    assert runner.invoke(app, ["config", "validate", str(y)]).exit_code == 0
