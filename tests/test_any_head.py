"""Synthesis on any head: automatic regions, variant sets, robot-derived defaults, kept designs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.cli.common import synthesis_config
from tiago_ftc.config.loader import CONFIG_ROOT, default_config_path, load_config, load_robot
from tiago_ftc.config.models import AutoDisk, AutoStrip, Region, SynthesisConfig
from tiago_ftc.errors import ConfigError, TiagoFtcError
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.synthesis.defaults import (
    NEED_TIME,
    PLACEHOLDER_EFFORT,
    WORKING_VARIANTS,
    sample_time_for,
    synthesis_for_robot,
    torque_need,
    usable_torque_limits,
)
from tiago_ftc.synthesis.pdc import strip_probe
from tiago_ftc.synthesis.regions import INFEASIBLE, NUMERICAL, VERIFIED, bisect_region
from tiago_ftc.synthesis.stage import resolve_variants, synthesize
from tiago_ftc.takagi_sugeno.augment import augment_pdc

HEADS = sorted(p.stem for p in (CONFIG_ROOT / "robot" / "heads").glob("*.yaml"))


# --- the bisection itself --------------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(edge=st.floats(-0.45, 0.85), tol=st.sampled_from([0.01, 0.02, 0.05]))
def test_bisection_finds_the_edge_of_a_monotone_verdict(edge, tol):
    """β verifies iff β ≤ edge: the chosen β verifies, is within tol of the edge, and the
    closest tighter probe failed; the target is always the first probe."""
    calls = []

    def probe(beta):
        calls.append(beta)
        return (VERIFIED, "") if beta <= edge else (INFEASIBLE, "cert")

    s = bisect_region(
        probe, design="t", parameter="beta", target=0.9, limit=-0.5, tol=tol, fixed={}
    )
    assert calls[0] == 0.9
    assert s.chosen is not None and s.chosen <= edge < s.chosen + tol * (1 + 1e-9) + 1e-12
    assert s.tighter_failed.verdict == INFEASIBLE and s.tighter_failed.value > s.chosen
    assert all(step.verdict in (VERIFIED, INFEASIBLE) for step in s.steps)


def test_a_probes_verdict_does_not_depend_on_the_probes_before_it(robot_cfg, synth_cfg, ts_exact):
    """Each probe is solved by a new solver: on the thesis head beta 0.97 is certified
    infeasible whether it comes first or after a verified 0.96 (a reused solver returned a
    solver error there)."""
    aug = augment_pdc(
        ts_exact, synth_cfg.psi_value, True, synth_cfg.variant_integral_gain("stable")
    )
    alone = strip_probe(aug, synth_cfg.weights, 0.993, synth_cfg.solver, ts_exact.names)
    after = strip_probe(aug, synth_cfg.weights, 0.993, synth_cfg.solver, ts_exact.names)
    assert after(0.96)[0] == VERIFIED
    assert alone(0.97) == after(0.97) and alone(0.97)[0] == INFEASIBLE


def test_bisection_for_a_disk_and_when_nothing_verifies():
    """For a radius tighter is smaller; with no verified value there is no choice, only the
    reason (with the loosest probe's verdict)."""
    s = bisect_region(
        lambda r: (VERIFIED, "") if r >= 0.42 else (INFEASIBLE, ""),
        design="pio",
        parameter="r",
        target=0.3,
        limit=0.6,
        tol=0.005,
        fixed={"sigma": 0.4},
    )
    assert 0.42 <= s.chosen < 0.425 and s.tighter_failed.value < s.chosen
    none = bisect_region(
        lambda r: (NUMERICAL, "stalled"),
        design="pio",
        parameter="r",
        target=0.3,
        limit=0.6,
        tol=0.005,
        fixed={},
    )
    assert none.chosen is None and "not even the loosest r = 0.6" in none.reason
    assert "numerical" in none.reason and none.steps[-1].value == 0.6
    back = type(none).from_json(json.loads(json.dumps(none.to_json())))
    assert back == none
    # loosest first: one probe settles a problem that fails everywhere; one that verifies
    # there is searched as usual
    calls = []

    def probe(r):
        calls.append(r)
        return (INFEASIBLE, "cert") if r < 0.7 else (VERIFIED, "")

    kw = dict(design="pio", parameter="r", target=0.3, limit=0.6, tol=0.005, fixed={})
    one = bisect_region(probe, loosest_first=True, **kw)
    assert one.chosen is None and calls == [0.6] and "loosest r = 0.6" in one.reason
    calls.clear()
    kw["limit"] = 0.9
    found = bisect_region(probe, loosest_first=True, **kw)
    assert calls[:2] == [0.9, 0.3] and 0.7 <= found.chosen < 0.705


# --- automatic regions on a real head --------------------------------------------------------


@pytest.fixture(scope="module")
def tight_auto(synth_cfg):
    """The thesis head with a target strip too narrow to verify: the search must widen it."""
    return synth_cfg.model_copy(
        update={
            "region": AutoStrip(alpha=0.993, beta_max=0.99, beta_min=0.5, tol=0.01),
            "variants": {k: synth_cfg.variants[k] for k in ("stable", "weighted-bryson")},
        }
    )


def test_auto_strip_is_the_tightest_that_verifies(robot_cfg, tight_auto, ts_exact):
    """Monotone: the chosen β verifies, a β one tolerance tighter is certified infeasible
    (re-solved here, not read from the record), and every design's poles lie in the strip."""
    res = synthesize(robot_cfg, tight_auto, ["stable", "weighted-bryson"], observers=False)
    rec = res.regions["weighted-bryson"]
    assert rec == res.regions["stable"]  # one closed-loop model, one search
    beta = rec["chosen"]
    assert 0.5 < beta < 0.99 and rec["steps"][0] == {
        "value": 0.99,
        "verdict": "infeasible",
        "detail": rec["steps"][0]["detail"],
    }
    for d in res.controllers.values():
        assert d.verification.verified and d.region == Region(alpha=0.993, beta=beta)
        assert d.pole_real_range[0] > beta
    aug = augment_pdc(
        ts_exact, tight_auto.psi_value, True, tight_auto.variant_integral_gain("stable")
    )
    probe = strip_probe(aug, tight_auto.weights, 0.993, tight_auto.solver, ts_exact.names)
    tighter = min(s["value"] for s in rec["steps"] if s["value"] > beta)
    assert tighter - beta <= tight_auto.region.tol * (1 + 1e-9)
    assert probe(beta)[0] == VERIFIED
    assert probe(tighter)[0] == INFEASIBLE


def test_auto_disk_widens_a_too_small_observer_disk(robot_cfg, synth_cfg):
    """PI observer with a target disk that is certified infeasible: the smallest verified r."""
    cfg = synth_cfg.model_copy(
        update={
            "variants": {},
            "pio": synth_cfg.pio.model_copy(
                update={"region": AutoDisk(sigma=0.4, r_min=0.1, tol=0.01)}
            ),
        }
    )
    res = synthesize(robot_cfg, cfg, [], observers=True)
    rec = res.regions["pio"]
    assert rec["steps"][0]["verdict"] == "infeasible" and 0.25 < rec["chosen"] <= 0.3
    d = res.pio
    assert d.region.r == rec["chosen"] and np.abs(d.poles - 0.4).max() < rec["chosen"]
    tighter = [s for s in rec["steps"] if s["value"] < rec["chosen"]]
    assert max(tighter, key=lambda s: s["value"])["verdict"] == "infeasible"


def test_searches_in_worker_processes_give_the_serial_designs(robot_cfg, synth_cfg, tight_auto):
    """With workers (two closed-loop models' strip searches, the PI observer's disk search in a
    worker): the same regions and the same bits as everything solved in this process."""
    from tiago_ftc.pipeline.workers import parallel_units

    cfg = tight_auto.model_copy(
        update={
            "variants": tight_auto.variants | {"no-integral": synth_cfg.variants["no-integral"]},
            "pio": tight_auto.pio.model_copy(
                update={"region": AutoDisk(sigma=0.4, r_min=0.1, tol=0.02)}
            ),
        }
    )
    names = ["stable", "weighted-bryson", "no-integral"]
    serial = synthesize(robot_cfg, cfg, names, observers=True)
    pooled = synthesize(
        robot_cfg, cfg, names, observers=True, map_units=parallel_units(robot_cfg, cfg, 2)
    )
    assert serial.regions == pooled.regions
    assert serial.regions["no-integral"] != serial.regions["stable"]  # two models, two searches
    assert list(serial.controllers) == list(pooled.controllers) == names
    for name in names:
        a, b = serial.controllers[name], pooled.controllers[name]
        assert np.array_equal(a.K, b.K) and np.array_equal(a.Y, b.Y), name
    for name, d in serial.observers.items():
        e = pooled.observers[name]
        assert np.array_equal(d.P, e.P) and np.array_equal(d.L, e.L), name


def test_a_disk_search_that_finds_nothing_names_the_failing_group(robot_cfg, synth_cfg):
    """The search's probes take the certificate's verdict only; when not even the loosest disk
    verifies, its certificate is localised: the refusal names the disk group."""
    cfg = synth_cfg.model_copy(
        update={
            "variants": {},
            "pio": synth_cfg.pio.model_copy(
                update={"region": AutoDisk(sigma=0.4, r_min=0.05, r_max=0.1, tol=0.02)}
            ),
        }
    )
    res = synthesize(robot_cfg, cfg, [], observers=True, keep_verified=True)
    exc = res.failures["pio"]
    assert exc.group == "disk" and "not even the loosest r = 0.1 verifies" in str(exc)
    assert "pio" not in res.observers


def test_region_settings_parse_and_refuse():
    """``region: auto`` is the automatic strip with its defaults; a nonsense one is refused."""
    cfg = SynthesisConfig.model_validate({"region": "auto", "pio": {"region": "auto"}})
    assert isinstance(cfg.region, AutoStrip) and cfg.region.target == Region(alpha=0.993, beta=0.9)
    assert isinstance(cfg.pio.region, AutoDisk) and cfg.pio.region.radius_max == pytest.approx(
        0.595
    )
    with pytest.raises(ValueError, match="beta_min < beta_max"):
        SynthesisConfig.model_validate({"region": {"mode": "auto", "beta_max": -0.7}})
    with pytest.raises(ValueError):
        SynthesisConfig.model_validate({"region": {"mode": "auto", "beta": 0.5}})


# --- variant sets, robot-derived defaults ----------------------------------------------------


def test_variant_all_leaves_the_fidelity_readings_out(synth_cfg):
    names = resolve_variants(synth_cfg, "all")
    assert names == ["stable", "identity-lqr", "bryson", "weighted-bryson", "no-integral"]
    assert resolve_variants(synth_cfg, "weighted-bryson-printed") == ["weighted-bryson-printed"]
    with pytest.raises(ConfigError, match="valid: all"):
        resolve_variants(synth_cfg, "nope")


def test_variant_all_on_another_head_is_its_working_set(robot_cfg, synth_cfg):
    """A robot-derived config's ``all`` is the tunings its controllers use and the stabilising
    design; the thesis's tuning study is left to when it is named. On the thesis head, and
    with a config file, ``all`` is every variant but the fidelity readings, as before."""
    nao = synthesis_config(None, load_robot(CONFIG_ROOT / "robot" / "heads" / "nao.yaml"))
    assert nao.all_variants == list(WORKING_VARIANTS)
    assert resolve_variants(nao, "all") == ["stable", "weighted-bryson", "no-integral"]
    assert resolve_variants(nao, "bryson") == ["bryson"]  # still there, when named
    assert set(nao.variants) == set(synth_cfg.variants)
    assert synthesis_for_robot(robot_cfg, synth_cfg).all_variants is None
    assert synth_cfg.all_variants is None
    # a config's own list is kept on any robot, and a name it has no variant for is refused
    own = synth_cfg.model_copy(update={"all_variants": ["weighted-bryson"]})
    derived = synthesis_for_robot(load_robot(CONFIG_ROOT / "robot" / "heads" / "nao.yaml"), own)
    assert resolve_variants(derived, "all") == ["weighted-bryson"]
    with pytest.raises(ValueError, match="all_variants names nope, not in variants"):
        SynthesisConfig.model_validate({"all_variants": ["weighted-bryson", "nope"]})


def test_defaults_derived_from_the_thesis_robot_are_the_thesis_bounds(robot_cfg, synth_cfg):
    """On the thesis head the limit-derived Bryson bounds are Table 7.1's own; every region is
    automatic around the thesis's targets."""
    derived = synthesis_for_robot(robot_cfg, synth_cfg)
    assert derived.weights == synth_cfg.weights
    assert derived.region.target == synth_cfg.region
    # a lighter head's strip target keeps the thesis's stiffness: 1 − β scales by √k
    heavy, light = np.array([0.1, 0.1]), np.array(derived.region.stiffness_of) / 4
    assert derived.region.target_for(heavy) == 0.9
    assert derived.region.target_for(light) == pytest.approx(1 - 0.1 * 2)
    assert (derived.pio.region.sigma, derived.pio.region.r_min) == (0.4, 0.35)
    assert synthesis_config(None, robot_cfg) == synth_cfg  # the thesis head keeps thesis.yaml


def test_defaults_for_another_head_come_from_its_limits():
    rob = load_robot(CONFIG_ROOT / "robot" / "heads" / "nao.yaml")
    cfg = synthesis_config(None, rob)
    lim = [j.limits for j in rob.joints]
    assert cfg.weights.e_position_deg == tuple(
        max(abs(a), abs(b)) for a, b in (lm.position_deg for lm in lim)
    )
    assert cfg.weights.e_integral_deg == tuple(b - a for a, b in (lm.position_deg for lm in lim))
    assert cfg.weights.e_velocity == tuple(lm.velocity for lm in lim)
    assert cfg.weights.e_torque == tuple(t / 3 for t in rob.torque_limits)
    assert isinstance(cfg.region, AutoStrip) and cfg.ts == 0.01  # NAO keeps the thesis's 10 ms
    given_file = synthesis_config(default_config_path("synthesis", "thesis"), rob)
    assert given_file == load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)


@pytest.mark.parametrize("head", HEADS)
def test_the_shipped_heads_effort_limits_are_taken_as_given(head):
    """All but iCub's neck yaw: 20 N·m, 93× what the neck needs at the speed that crosses its
    range in 1 s (its URDF's 100 rad/s is a placeholder too)."""
    rob = load_robot(CONFIG_ROOT / "robot" / "heads" / f"{head}.yaml")
    limits, placeholders = usable_torque_limits(rob)
    assert placeholders == ([1] if head == "icub" else [])
    kept = [j for j in range(2) if j not in placeholders]
    assert np.array_equal(limits[kept], rob.torque_limits[kept])


def test_a_placeholder_effort_limit_is_replaced_by_a_multiple_of_the_need(tmp_path):
    """A URDF effort of 100 N·m on a 2 N·m camera head (a placeholder, as many URDFs carry)
    would make the one-step error sampling, the Bryson bounds and the LMIs those of a 100 N·m
    actuator: the derived config works with PLACEHOLDER_EFFORT × the joint's need instead."""
    text = (
        (Path(__file__).parent / "data" / "hanging_cam.urdf")
        .read_text()
        .replace('effort="2.0"', 'effort="100.0"')
    )
    (tmp_path / "cam.urdf").write_text(text)
    rob = load_robot(tmp_path / "cam.urdf")
    dyn = HeadDynamics.from_config(rob)
    need = torque_need(dyn)
    # the need by hand: the largest |G| plus the heaviest M_jj times the velocity limit / 10 ms
    q = [np.array([a, b]) for a in np.linspace(-3, 3, 21) for b in np.linspace(-0.8, 0.8, 21)]
    G = max(np.abs(np.asarray(dyn.fn.gravity(x)).ravel())[1] for x in q)
    M = max(np.asarray(dyn.fn.mass(x))[1, 1] for x in q)
    assert need[1] == pytest.approx(G + M * 3.0 / NEED_TIME)
    limits, placeholders = usable_torque_limits(rob)
    assert placeholders == [0, 1]
    assert np.allclose(limits, PLACEHOLDER_EFFORT * need) and np.all(limits < 100)
    cfg = synthesis_config(None, rob)
    assert cfg.weights.e_torque == pytest.approx(tuple(limits / 3))
    capped = rob.model_copy(update={"torque_limit": tuple(float(t) for t in limits)})
    assert cfg.ts == sample_time_for(HeadDynamics.from_config(capped), 0.01)
    # the original file, with its own 2 N·m, is taken as given
    assert (
        usable_torque_limits(load_robot(Path(__file__).parent / "data" / "hanging_cam.urdf"))[1]
        == []
    )
    # `model` says so, and its JSON carries the need and the limit a derived synthesis uses
    res = CliRunner().invoke(app, ["model", "--robot", str(tmp_path / "cam.urdf")])
    assert res.exit_code == 0, res.output
    assert res.output.count("read as a URDF placeholder") == 2
    res = CliRunner().invoke(app, ["model", "--robot", str(tmp_path / "cam.urdf"), "--json"])
    out = json.loads(res.output)
    assert out["usable_torque_limit"] == pytest.approx(list(limits))
    assert out["torque_need"] == pytest.approx(list(need))


def test_pd_gains_keep_the_thesis_bandwidth_on_another_head(ts_exact):
    """Kp/M and Kd/M per joint (ω_n² and 2ζω_n) are the thesis head's on any head."""
    from tiago_ftc.config.controller import ControllerConfig
    from tiago_ftc.config.models import THESIS_JOINT_INERTIA as THESIS_PD_INERTIA
    from tiago_ftc.control.factory import controller_blocks
    from tiago_ftc.synthesis.stage import _ts_model

    def joint_inertias(model):
        return model.dyn.joint_inertias()

    assert joint_inertias(ts_exact) == pytest.approx(THESIS_PD_INERTIA, rel=1e-6)
    pid = load_config(default_config_path("controllers", "pid"), ControllerConfig)
    pid = pid.model_copy(update={"observer": "none"})  # the law alone
    thesis = controller_blocks(pid, ts_model=ts_exact, pdc=None, observer=None, psi=100.0).law
    nao = _ts_model(load_robot(CONFIG_ROOT / "robot" / "heads" / "nao.yaml"), SynthesisConfig())
    other = controller_blocks(pid, ts_model=nao, pdc=None, observer=None, psi=100.0).law
    M_t, M_n = np.array(THESIS_PD_INERTIA), joint_inertias(nao)
    np.testing.assert_allclose(other.Kp / M_n, thesis.Kp / M_t, rtol=1e-6)
    np.testing.assert_allclose(other.Kd / M_n, thesis.Kd / M_t, rtol=1e-6)
    assert np.all(other.Kp < thesis.Kp)  # NAO's head is lighter


@pytest.mark.parametrize("head", HEADS)
def test_shipped_heads_load_and_model(head):
    """Every shipped public head loads (its URDF's header names source and licence) and gives
    an exact TS model; iCub's neck has vertices that are no mechanical plant."""
    from tiago_ftc.model.dynamics import HeadDynamics
    from tiago_ftc.takagi_sugeno.model import build_ts_model

    path = CONFIG_ROOT / "robot" / "heads" / f"{head}.yaml"
    urdf = path.with_suffix(".urdf").read_text()
    assert "Kinematic and inertial elements of" in urdf or "Written for tiago-ftc" in urdf
    rob = load_robot(path)
    model = build_ts_model(HeadDynamics.from_config(rob), 0.01, "exact")
    assert model.n_rules == 32
    assert bool(model.nonphysical_rules) == (head == "icub")


# --- failures keep what verified -------------------------------------------------------------


def test_a_failed_design_does_not_throw_the_verified_ones_away(tmp_path, monkeypatch):
    """One variant certified infeasible (an impossible envelope): the others are stored, the
    failure is listed in summary.json, `synthesize` exits 3 after printing the verified ones,
    and a second call does not solve the verified designs again."""
    monkeypatch.delenv("TIAGO_FTC_SYNTHESIS_CACHE", raising=False)
    d = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    d["variants"] = {
        "weighted-bryson": {"tuning": "weighted-bryson"},
        "impossible": {
            "tuning": "weighted-bryson",
            "envelope": {"step_deg": [75.0, 52.5], "input_Nm": 1e-4},
        },
    }
    cfg = tmp_path / "mixed.yaml"
    cfg.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    args = ["synthesize", "--config", str(cfg), "--out", str(out), "--json"]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 3, res.output
    assert "verified design(s) stored; 1 failed: impossible" in res.stderr
    assert json.loads(res.stdout)["problem"] == "pdc:impossible"
    (summary,) = (out / "synthesis").glob("*/summary.json")
    s = json.loads(summary.read_text())
    assert list(s["controllers"]) == ["weighted-bryson"] and "impossible" in s["failures"]
    assert (summary.parent / "pdc_weighted-bryson.npz").is_file()
    assert not (summary.parent / "pdc_impossible.npz").exists()
    with pytest.raises(TiagoFtcError, match="pdc:impossible"):
        synthesize(
            load_robot(default_config_path("robot", "tiago_head")),
            SynthesisConfig.model_validate(d),
            ["impossible"],
            observers=False,
        )


# --- the descriptor form -----------------------------------------------------------------------


@pytest.mark.parametrize("head", ["thesis", "pantilt_y"])
def test_both_forms_agree_with_the_nonlinear_step_to_second_order(head, dyn):
    """One-step error of the standard (ZOH of the frozen vertices, blended) and descriptor
    (E(z)x⁺ = A(z)x + Bu, semi-implicit Euler) forms against RK4 of the nonlinear model: small,
    and O(Ts²) (halving Ts divides the largest error by three to six)."""
    from tiago_ftc.model.dynamics import HeadDynamics
    from tiago_ftc.takagi_sugeno.descriptor import descriptor_premises, one_step_errors
    from tiago_ftc.takagi_sugeno.model import build_ts_model

    if head != "thesis":
        dyn = HeadDynamics.from_file(CONFIG_ROOT.parent / "tests" / "data" / f"{head}.yaml")
    errs = [one_step_errors(build_ts_model(dyn, ts, "exact"), 60) for ts in (0.01, 0.005)]
    for form in ("standard", "descriptor"):
        assert errs[0][form]["rms_rel"] < 0.05, (form, errs[0][form])
        ratio = errs[0][form]["max_abs"] / errs[1][form]["max_abs"]
        assert 3.0 < ratio < 6.0, (form, ratio)  # 2 would be first order, 8 third
    prem = descriptor_premises(dyn)
    assert prem == (
        ["M_11(theta2)", "H_21(theta2, dtheta)"]
        if head == "thesis"
        else ["M_11(theta2)", "M_12(theta2)", "H_21(theta2, dtheta)", "H_12(theta2, dtheta)"]
    )


def test_model_prints_both_forms(tmp_path):
    res = CliRunner().invoke(app, ["model", "--json"])
    assert res.exit_code == 0, res.output
    s = json.loads(res.stdout)
    assert s["forms"]["standard"]["rules"] == 4 and s["forms"]["descriptor"]["rules"] == 4
    assert set(s["one_step_error"]) == {"standard", "descriptor", "left_out"}
    urdf = CliRunner().invoke(
        app, ["model", "--robot", str(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml")]
    )
    assert "descriptor form" in urdf.stdout and "4 premises, 16 rules" in urdf.stdout
    assert "thesis lower" not in urdf.stdout  # the thesis's bounds only beside the thesis head


def test_a_fast_head_gets_a_faster_loop():
    """The Dynamixel pan–tilt's frozen-premise step errs by 14 % at 10 ms: its derived config
    samples at 2 ms (within 3.5 %); the thesis head and PR2 keep 10 ms."""
    from tiago_ftc.model.dynamics import HeadDynamics
    from tiago_ftc.takagi_sugeno.descriptor import one_step_errors
    from tiago_ftc.takagi_sugeno.model import build_ts_model

    dyn = HeadDynamics.from_config(
        load_robot(CONFIG_ROOT / "robot" / "heads" / "dynamixel_pantilt.yaml")
    )
    ts = sample_time_for(dyn, 0.01)
    assert ts == 0.002
    assert one_step_errors(build_ts_model(dyn, ts, "exact"), 60)["standard"]["rms_rel"] < 0.035
    assert sample_time_for(HeadDynamics.default(), 0.01) == 0.01
    pr2 = HeadDynamics.from_config(load_robot(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml"))
    assert sample_time_for(pr2, 0.01) == 0.01


@pytest.mark.parametrize(
    "head,joints",
    [
        ("tiago", "head_1_joint,head_2_joint"),
        ("pr2", "head_pan_joint,head_tilt_joint"),
        ("romeo", "NeckYaw,NeckPitch"),  # HeadPitch, further down the chain, stays locked
        ("icub", "neck_pitch,neck_yaw"),  # a tilt–pan neck: the chain's order
        ("nao", "HeadYaw,HeadPitch"),
        ("dynamixel_pantilt", "pan_joint,tilt_joint"),  # its only two movable joints
    ],
)
def test_a_whole_robot_urdf_finds_its_head_joints_by_name(head, joints):
    """``--robot whole_robot.urdf`` with no YAML: the head/neck joints named pan/yaw and
    tilt/pitch, nearest to each other in one chain, in the chain's order."""
    rob = load_robot(CONFIG_ROOT / "robot" / "heads" / f"{head}.urdf")
    assert rob.source.endswith(f"#{joints}")
    yml = load_robot(CONFIG_ROOT / "robot" / "heads" / f"{head}.yaml")
    # the YAML may name the servo model (a URDF cannot): everything else is the URDF's
    assert rob.model_copy(update={"servo": yml.servo}) == yml.model_copy(
        update={"name": rob.name, "source": rob.source}
    )


def _robot_urdf(joints: list[tuple[str, str, str, str]]) -> str:
    """A URDF of revolute joints ``(name, parent, child, axis)``, each child a small box."""
    links = {"base"} | {c for _, _, c, _ in joints}
    body = "".join(
        f'<link name="{n}"><inertial><mass value="0.3"/><origin xyz="0.02 0 0.03"/>'
        '<inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>'
        for n in sorted(links - {"base"})
    )
    js = "".join(
        f'<joint name="{n}" type="revolute"><parent link="{p}"/><child link="{c}"/>'
        f'<origin xyz="0 0 0.05"/><axis xyz="{a}"/>'
        '<limit lower="-1" upper="1" effort="3" velocity="3"/></joint>'
        for n, p, c, a in joints
    )
    return f'<robot name="r"><link name="base"/>{body}{js}</robot>'


@pytest.mark.parametrize(
    "joints,expected",
    [
        (  # a pan–tilt unit on a base with an arm: pan and tilt of any name, not the arm's
            [("shoulder_pan_joint", "base", "upper", "0 0 1"),
             ("shoulder_lift_joint", "upper", "fore", "0 1 0"),
             ("ptu_pan", "base", "ptu_pan_link", "0 0 1"),
             ("ptu_tilt", "ptu_pan_link", "ptu_tilt_link", "0 1 0")],
            "ptu_pan,ptu_tilt",
        ),
        (  # Nextage: two head joints named by number, an arm beside them
            [("CHEST_JOINT0", "base", "chest", "0 0 1"),
             ("HEAD_JOINT1", "head0", "head1", "0 1 0"),
             ("HEAD_JOINT0", "chest", "head0", "0 0 1"),
             ("LARM_JOINT0", "chest", "larm", "0 0 1")],
            "HEAD_JOINT0,HEAD_JOINT1",
        ),
        (  # the only two movable joints, the tilt listed first: the chain's order
            [("tilt", "pan_link", "tilt_link", "0 1 0"), ("pan", "base", "pan_link", "0 0 1")],
            "pan,tilt",
        ),
    ],
)  # fmt: skip
def test_more_head_joint_names_are_recognised(tmp_path, joints, expected):
    p = tmp_path / "r.urdf"
    p.write_text(_robot_urdf(joints))
    assert load_robot(p).source.endswith(f"#{expected}")


_OFF_ZERO_HEAD = """<robot name="off_zero">
  <link name="base_link"/>
  <link name="pan_link"><inertial><origin xyz="0 0 0.02"/><mass value="0.25"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="8e-5"/></inertial></link>
  <joint name="head_pan_joint" type="revolute"><origin xyz="0 0 0.3"/><parent link="base_link"/>
    <child link="pan_link"/><axis xyz="0 0 1"/>
    <limit effort="2" lower="0.2" upper="3.0" velocity="3"/></joint>
  <link name="tilt_link"><inertial><origin xyz="0.03 0.005 0.04"/><mass value="0.5"/>
    <inertia ixx="6e-4" ixy="0" ixz="0" iyy="5e-4" iyz="0" izz="4e-4"/></inertial></link>
  <joint name="head_tilt_joint" type="revolute"><origin xyz="0 0 0.04"/><parent link="pan_link"/>
    <child link="tilt_link"/><axis xyz="0 1 0"/>
    <limit effort="2" lower="-0.6" upper="0.9" velocity="3"/></joint>
</robot>"""


def test_a_fitted_reference_is_centred_in_a_range_without_zero(tmp_path):
    """A pan whose range is 11°…172° cannot follow a trajectory about 0, however scaled: the
    fitted reference is about the range's middle there, the plant and its observer start
    there, and complete-pio tracks it with default settings (before: exit 2, suggesting the
    fit that was already set). A joint whose range contains 0 is fitted about 0 as before."""
    from tiago_ftc.config.scenario import ScenarioConfig
    from tiago_ftc.sim.scenario import fit_centre, initial_position, reference

    urdf = tmp_path / "off_zero.urdf"
    urdf.write_text(_OFF_ZERO_HEAD)
    rob = load_robot(urdf)
    sc = load_config(default_config_path("scenarios", "mass-on-top"), ScenarioConfig)
    sc = sc.model_copy(update={"reference": sc.reference.model_copy(update={"fit_to_limits": 0.8})})
    assert fit_centre(rob) == pytest.approx([1.6, 0.0])
    t = np.arange(6000) * 0.01
    th, _ = reference(sc, t, rob)
    lo, hi = np.deg2rad(rob.joints[0].limits.position_deg)
    assert lo < th[:, 0].min() and th[:, 0].max() < hi
    assert th[:, 0].max() - 1.6 == pytest.approx(0.8 * (hi - 1.6))  # 80 % of the half range
    plain = sc.model_copy(
        update={"reference": sc.reference.model_copy(update={"fit_to_limits": None})}
    )
    th0, _ = reference(plain, t)
    scale = th[:, 1].max() / th0[:, 1].max()  # the tilt (0 in range): about 0, as before
    assert np.array_equal(th[:, 1], th0[:, 1] * scale)
    assert initial_position(sc, rob) == pytest.approx([1.6, 0.0])
    out = str(tmp_path / "out")
    assert (
        CliRunner()
        .invoke(
            app, ["synthesize", "--robot", str(urdf), "--out", out, "--variant", "weighted-bryson"]
        )
        .exit_code
        == 0
    )
    res = CliRunner().invoke(
        app,
        ["simulate", "--robot", str(urdf), "--scenario", "mass-on-top", "--fit-to-limits", "0.8",
         "--controller", "complete-pio", "--out", out, "--json"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    (run,) = json.loads(res.stdout)["runs"]
    assert max(run["mse_deg2"]) <= 1.0 and run["limits_ok"] and run["verdict"] == "tracking"


def test_a_typo_in_a_key_gets_a_suggestion_and_a_region_error_speaks_of_its_kind():
    from tiago_ftc.config.loader import validate

    cases = [
        ({"soler": {}}, "soler", "did you mean 'solver'?"),
        ({"variants": {"x": {"tunning": "stable"}}}, "variants.x.tunning", "'tuning'"),
        ({"region": {"alpah": 0.9, "beta": 0.5}}, "region.alpah", "did you mean 'alpha'?"),
        ({"pio": {"region": {"mode": "auto", "sigmaa": 0.3}}}, "pio.region.sigmaa", "'sigma'"),
    ]
    for data, where, said in cases:
        with pytest.raises(ConfigError) as exc:
            validate(data, SynthesisConfig, file="s.yaml")
        assert where in str(exc.value) and said in str(exc.value), str(exc.value)
        assert "fixed" not in str(exc.value).split(":")[1]  # no union tag in the key path


def test_a_file_where_the_synthesis_folder_belongs_is_refused_before_any_solve(tmp_path):
    (tmp_path / "synthesis").write_text("not a folder")
    res = CliRunner().invoke(app, ["synthesize", "--out", str(tmp_path), "--json"])
    assert res.exit_code == 2, res.output
    err = json.loads(res.stdout)
    assert err["key_path"] == "out" and "synthesis/ folder" in err["error"]


@pytest.mark.slow
def _cam(tmp_path, **replace) -> Path:
    """tests/data/hanging_cam.urdf with its text replaced (old=new pairs, in order)."""
    text = (Path(__file__).parent / "data" / "hanging_cam.urdf").read_text()
    for old, new in replace.values():
        assert old in text
        text = text.replace(old, new, 1)
    (tmp_path / "cam.urdf").write_text(text)
    return tmp_path / "cam.urdf"


def test_a_placeholder_velocity_limit_becomes_the_speed_that_crosses_the_range(tmp_path):
    """``velocity="100"`` (iCub's URDF) or ``"0"`` is no head's speed: it would widen the Coriolis
    premises and the Bryson bound until no strip verifies. The loader works with the joint's
    range over RANGE_CROSSING_TIME instead, and says so (``model``, its JSON, stderr of the
    commands); a velocity in (0, PLACEHOLDER_VELOCITY] and a robot YAML's limits are kept."""
    from tiago_ftc.config.urdf import PLACEHOLDER_VELOCITY, RANGE_CROSSING_TIME

    p = _cam(tmp_path, a=('velocity="3.0"', 'velocity="100"'), b=('velocity="3.0"', 'velocity="0"'))
    notes: list[str] = []
    rob = load_robot(p, notes=notes)
    # yaw spans ±3 rad, pitch ±0.8 rad
    assert rob.joints[0].limits.velocity == pytest.approx(6.0 / RANGE_CROSSING_TIME)
    assert rob.joints[1].limits.velocity == pytest.approx(1.6 / RANGE_CROSSING_TIME)
    assert len(notes) == 2 and "'yaw'" in notes[0] and "'pitch'" in notes[1]
    assert "over 12.6 rad/s" in notes[0] and "not positive" in notes[1]
    res = CliRunner().invoke(app, ["model", "--robot", str(p), "--json"])
    assert res.exit_code == 0 and json.loads(res.stdout)["loader_notes"] == notes
    res = CliRunner().invoke(app, ["model", "--robot", str(p)])
    assert res.output.count("read as a URDF placeholder; the head works with") == 2
    # just inside the bound, and the YAML's own limits: kept as given, nothing said
    edge = f'velocity="{PLACEHOLDER_VELOCITY - 1e-6:.6f}"'
    p = _cam(tmp_path, a=('velocity="3.0"', edge))
    notes = []
    assert load_robot(p, notes=notes).joints[0].limits.velocity == pytest.approx(
        PLACEHOLDER_VELOCITY, abs=1e-5
    )
    assert notes == []
    y = tmp_path / "cam.yaml"
    y.write_text(
        "urdf: {path: cam.urdf}\nlimits: [{position_deg: [-90, 90], velocity: 40},"
        " {position_deg: [-40, 40], velocity: 2}]\n"
    )
    _cam(tmp_path, a=('velocity="3.0"', 'velocity="100"'))
    assert load_robot(y, notes=notes).joints[0].limits.velocity == 40 and notes == []


def test_a_continuous_pan_joint_works_over_one_turn(tmp_path):
    """A continuous joint has no position limits; the loader gives it one turn about its zero
    (and says so) instead of refusing the head."""
    p = _cam(
        tmp_path,
        a=('type="revolute"', 'type="continuous"'),
        b=('lower="-3.0" upper="3.0" ', ""),
    )
    notes: list[str] = []
    rob = load_robot(p, notes=notes)
    assert rob.joints[0].limits.position_deg == (-180.0, 180.0)
    assert rob.joints[0].limits.velocity == 3.0  # its own, a real head's speed
    assert len(notes) == 1 and "continuous" in notes[0] and "'yaw'" in notes[0]


@pytest.mark.parametrize("head", HEADS)
def test_the_shipped_heads_velocity_limits_are_taken_as_given_but_icubs(head):
    notes: list[str] = []
    load_robot(CONFIG_ROOT / "robot" / "heads" / f"{head}.yaml", notes=notes)
    assert len(notes) == (2 if head == "icub" else 0), notes


@pytest.mark.parametrize(
    "placeholders", [None, "100", "0"], ids=["as-given", "placeholder-limits", "zero-limits"]
)
def test_a_head_unlike_the_shipped_ones_verifies_and_tracks_with_defaults(tmp_path, placeholders):
    """Out of the box on a head unlike every shipped one (a camera hanging from a ceiling
    mount: the base frame flipped, the tilt about x): ``synthesize --variant all`` verifies
    every design and prints the region it achieved, and complete-pio tracks the thesis's
    mass-on-top, fitted to 80 % of the limits, within 1 deg² per joint inside the limits. The
    same holds when its URDF carries placeholder limits, 100 N·m and 100 rad/s on every joint
    (without the rules that read them as such, every design with integral states failed), or
    an exporter's default 0 for both (refused before)."""
    urdf = str(Path(__file__).parent / "data" / "hanging_cam.urdf")
    if placeholders:
        text = Path(urdf).read_text().replace('effort="2.0"', f'effort="{placeholders}"')
        urdf = str(tmp_path / "cam.urdf")
        Path(urdf).write_text(text.replace('velocity="3.0"', f'velocity="{placeholders}"'))
        notes: list[str] = []
        load_robot(urdf, notes=notes)
        assert len(notes) == (4 if placeholders == "0" else 2)  # each joint's effort, velocity
    out = str(tmp_path / "out")
    res = CliRunner().invoke(app, ["synthesize", "--robot", urdf, "--out", out, "--json"])
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert js["controllers"] and all(c["verified"] for c in js["controllers"].values())
    assert set(js["controllers"]) == set(WORKING_VARIANTS)  # the working set, said so
    assert "not solved by --variant all on this robot: identity-lqr, bryson" in res.stderr
    assert all(o["verified"] for o in js["observers"].values())
    # the observers its controllers use; the thesis's other RUIO directions are named
    assert set(js["observers"]) == {"ruio-tilt", "pio"}
    assert "observers not solved on this robot: ruio-literal, ruio-rule-dependent" in res.stderr
    assert "region auto" in res.stderr
    res = CliRunner().invoke(
        app,
        ["simulate", "--robot", urdf, "--scenario", "mass-on-top", "--fit-to-limits", "0.8",
         "--controller", "complete-pio", "--out", out, "--json"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    (run,) = json.loads(res.stdout)["runs"]
    assert max(run["mse_deg2"]) <= 1.0 and run["limits_ok"] and run["verdict"] == "tracking"


def test_the_physical_range_suggested_keeps_the_vertices_away_from_singular():
    """iCub's suggestion: every corner of the M⁻¹ premise box positive definite with the
    margin (at the bare edge, ±38.4°, the corners are nearly singular and the designs were
    certified infeasible; ±31.4° verifies them, docs/synthesis.md), and the range is the widest
    such: a little wider breaks the margin."""
    from tiago_ftc.takagi_sugeno.model import PHYSICAL_MARGIN, physical_tilt_range

    dyn = HeadDynamics.from_file(CONFIG_ROOT / "robot" / "heads" / "icub.yaml")
    fit = physical_tilt_range(dyn)
    lo, hi = np.deg2rad(fit["position_deg"])

    def corners_ok(a_, b_, k):
        inv = np.array([np.linalg.inv(dyn.mass_matrix([0.0, q])) for q in np.linspace(a_, b_, 401)])
        a, c, b = inv[:, 0, 0], inv[:, 0, 1], inv[:, 1, 1]
        return a.min() * b.min() > k * np.abs(c).max() ** 2

    assert corners_ok(lo, hi, PHYSICAL_MARGIN * 0.999)
    assert not corners_ok(lo - 0.01, hi + 0.01, PHYSICAL_MARGIN)
    assert corners_ok(lo - 0.05, hi + 0.05, 1.0)  # the bare edge lies further out
    assert fit["position_deg"][1] == pytest.approx(31.4, abs=0.1)
    # `model` names the same range, and its JSON carries it
    path = str(CONFIG_ROOT / "robot" / "heads" / "icub.yaml")
    res = CliRunner().invoke(app, ["model", "--robot", path])
    assert "with joint 'neck_yaw' limited to [-31.4, 31.4] deg" in " ".join(res.output.split())
    js = json.loads(CliRunner().invoke(app, ["model", "--robot", path, "--json"]).stdout)
    assert js["physical_range"]["position_deg"] == pytest.approx(list(fit["position_deg"]))
    # a head whose vertices are all physical gets no suggestion
    assert (
        physical_tilt_range(HeadDynamics.from_file(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml"))
        is None
    )
