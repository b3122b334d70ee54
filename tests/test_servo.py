"""The MX-64 servo inside the loop (docs/simulation.md): symbolic twins against the NumPy actuator model,
the current command the loop logs, the torque the plant feels, friction scale and stiffness."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from tests.conftest import TOL_EXACT
from tiago_ftc.actuator import compensation as np_comp
from tiago_ftc.actuator import model as np_servo
from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT, load_config
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.config.servo import ActuatorConfig
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.pipeline.batch import simulate_one
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
from tiago_ftc.sim import servo
from tiago_ftc.sim.run import loop_spec

runner = CliRunner()
TRUE = load_config(CONFIG_ROOT / "actuator" / "mx64_true.yaml", ActuatorConfig)
FITTED = load_config(CONFIG_ROOT / "actuator" / "mx64.yaml", ActuatorConfig)


def _fn(expr_builder, n_in: int):
    """A CasADi function of ``n_in`` scalar inputs from a builder of SX expressions."""
    xs = [ca.SX.sym(f"x{k}") for k in range(n_in)]
    return ca.Function("f", xs, [expr_builder(*xs)])


def _eval(f, *arrays) -> np.ndarray:
    return np.asarray(f.map(len(arrays[0]))(*[np.asarray(a, float) for a in arrays])).ravel()


@pytest.mark.parametrize("cfg", [TRUE, FITTED], ids=["true", "identified"])
def test_servo_expressions_equal_the_numpy_model(cfg):
    rng = np.random.default_rng(4)
    i = rng.uniform(-5000, 5000, 400)  # beyond the limit too
    v = np.concatenate([rng.normal(0, 0.05, 200), rng.uniform(-3, 3, 200)])
    load = rng.uniform(0, 1.6, 400)
    np.testing.assert_allclose(
        _eval(_fn(lambda x: servo.torque_from_current(cfg, x), 1), i),
        np_servo.torque_from_current(cfg, i),
        rtol=0,
        atol=TOL_EXACT,
    )
    for joint in servo.JOINTS:
        f = _fn(lambda a, b, j=joint: servo.friction_torque(cfg, a, b, j), 2)
        np.testing.assert_allclose(
            _eval(f, v, load), np_servo.friction_torque(cfg, v, load, joint), atol=TOL_EXACT
        )
    tau = rng.uniform(-3.2, 3.2, 400)
    inv = _eval(_fn(lambda x: servo.invert_torque_map(cfg, x), 1), tau)
    np.testing.assert_allclose(inv, np_comp.invert_torque_map(cfg, tau), rtol=0, atol=1e-6)
    q = _eval(_fn(lambda x: servo.quantize_current(cfg, x), 1), i)
    np.testing.assert_array_equal(q, np_servo.quantize_current(cfg, i))


def test_back_emf_coefficient_of_the_documented_servo():
    """K_τ = dK/di at 4000 mA = 3.5e-4 + 3·2e-11·4000² + 5·3.125e-19·4000⁴ N·m/mA = 1.71 N·m/A;
    K_τ²/R with R = 12.4 Ω (mx64_true.yaml, worked by hand)."""
    k = (3.5e-4 + 3 * 2e-11 * 4000.0**2 + 5 * 3.125e-19 * 4000.0**4) * 1e3
    assert k == pytest.approx(1.71, rel=1e-12)
    assert TRUE.cemf_coefficient == pytest.approx(1.71**2 / 12.4, rel=1e-12)


def test_pan_friction_acts_on_the_pan_and_the_tilts_on_the_tilt():
    """Zero current: each joint feels −back-EMF − its own disposition's friction."""
    i, v, load = ca.SX.sym("i", 2), ca.SX.sym("v", 2), ca.SX.sym("l", 2)
    f = ca.Function("n", [i, v, load], [servo.net_torque(TRUE, i, v, load, 1.0, 0.02)])
    vel, ld = np.array([0.3, 0.3]), np.array([1.0, 1.0])  # same velocity and load on both
    got = np.asarray(f([0, 0], vel, ld)).ravel()
    cfg = TRUE.model_copy(
        update={"friction": TRUE.friction.model_copy(update={"smoothing_velocity": 0.02})}
    )
    b = np_servo.cemf_coefficient(cfg)
    expect = [-b * 0.3 - float(np_servo.friction_torque(cfg, 0.3, 1.0, j)) for j in ("pan", "tilt")]
    np.testing.assert_allclose(got, expect, atol=TOL_EXACT)
    assert got[0] != pytest.approx(got[1])  # the dispositions differ (0.12 vs τ_C(1 N·m))
    # the load moves only the tilt's Coulomb level
    got2 = np.asarray(f([0, 0], vel, [0.2, 0.2])).ravel()
    assert got2[0] == got[0] and got2[1] != got[1]


@pytest.fixture(scope="module")
def designs(robot_cfg, synth_cfg, tmp_path_factory):
    return ensure_synthesis(
        robot=robot_cfg,
        synthesis=synth_cfg,
        variants=list(synth_cfg.variants),
        out=tmp_path_factory.mktemp("syn"),
    ).result


def _servo_scenario(**hw) -> ScenarioConfig:
    d = load_scenario("mass-on-top-hw-servo").model_dump(mode="json")
    d["duration"] = 12.0
    d["hardware"] = d["hardware"] | hw
    return ScenarioConfig.model_validate(d)


def _run(designs, robot_cfg, synth_cfg, scen, controller="complete-pio"):
    return simulate_one(
        robot=robot_cfg,
        synthesis=synth_cfg,
        scenario=scen,
        controller=load_controller(controller),
        designs=designs,
    ).data


def test_uncompensated_current_is_the_quantised_linear_constant(designs, robot_cfg, synth_cfg):
    d = _run(designs, robot_cfg, synth_cfg, _servo_scenario(compensate_actuator=False))
    for j in (1, 2):
        np.testing.assert_array_equal(
            d[f"current{j}_mA"], np_comp.linear_current(FITTED, d[f"tau{j}"].to_numpy())
        )
    assert np.all(np.abs(np.remainder(d.current2_mA / 4.5 + 0.5, 1.0) - 0.5) < 1e-9)


def test_compensated_current_inverts_the_identified_model(designs, robot_cfg, synth_cfg):
    """Goal Current = quantised K̂⁻¹(τ + τ̂_CEMF(v̂) + τ̂_fric(v̂, |Ĝ(θ_meas)|)), τ̂_fric with the
    feed-forward's own sign smoothing."""
    scen = _servo_scenario()
    d = _run(designs, robot_cfg, synth_cfg, scen)
    v_eps = scen.hardware.feedforward_smoothing_velocity  # the feed-forward's own sign smoothing
    believed = FITTED.model_copy(
        update={"friction": FITTED.friction.model_copy(update={"smoothing_velocity": v_eps})}
    )
    dyn = HeadDynamics.from_config(robot_cfg)
    G2 = np.array([dyn.gravity([a, b])[1] for a, b in zip(d.y_theta1, d.y_theta2, strict=True)])
    v_hat = [d.xhat1.to_numpy(), d.xhat2.to_numpy()]
    loads = [np.zeros(len(d)), np.abs(G2)]
    for j, joint in enumerate(servo.JOINTS):
        raw = np_comp.current_for_torque(
            believed, d[f"tau{j + 1}"].to_numpy(), v_hat[j], loads[j], joint, quantize=False
        )
        got = d[f"current{j + 1}_mA"].to_numpy()
        expect = np_servo.quantize_current(FITTED, raw)
        # equal to the bit except where the unquantised value sits on a rounding boundary
        edge = np.abs(np.remainder(raw / 4.5, 1.0) - 0.5) < 1e-6
        assert edge.mean() < 0.01
        np.testing.assert_array_equal(got[~edge], expect[~edge])
        assert np.all(np.abs(got - raw) <= 4.5 / 2 + 1e-6)


def test_the_plant_feels_the_true_servo_torque(designs, robot_cfg, synth_cfg):
    scen = _servo_scenario(friction_scale=1.5)
    d = _run(designs, robot_cfg, synth_cfg, scen)
    dyn = HeadDynamics.from_config(robot_cfg)
    G2 = np.array([dyn.gravity([a, b])[1] for a, b in zip(d.theta1, d.theta2, strict=True)])
    cfg = TRUE.model_copy(
        update={"friction": TRUE.friction.model_copy(update={"smoothing_velocity": 0.02})}
    )
    loads = [np.zeros(len(d)), np.abs(G2)]
    for j, joint in enumerate(servo.JOINTS):
        i, v = d[f"current{j + 1}_mA"].to_numpy(), d[f"dtheta{j + 1}"].to_numpy()
        expect = (
            np_servo.torque_from_current(cfg, i)
            - np_servo.cemf_torque(cfg, v)
            - 1.5 * np_servo.friction_torque(cfg, v, loads[j], joint)
        )
        np.testing.assert_allclose(d[f"tau{j + 1}_servo"], expect, rtol=0, atol=1e-9)


def test_friction_scale_is_a_loop_input(designs, robot_cfg, synth_cfg):
    """One loop (same key) for every scale; the scale changes the run; 0 removes friction."""
    ctrl = load_controller("complete-pio")
    keys = {
        loop_spec(robot_cfg, synth_cfg, _servo_scenario(friction_scale=s), ctrl, designs).key()
        for s in (0.0, 1.0, 2.0)
    }
    assert len(keys) == 1
    a = _run(designs, robot_cfg, synth_cfg, _servo_scenario(friction_scale=0.0))
    b = _run(designs, robot_cfg, synth_cfg, _servo_scenario(friction_scale=2.0))
    assert not np.allclose(a.theta1, b.theta1)
    np.testing.assert_allclose(
        a.tau1_servo,
        np_servo.torque_from_current(TRUE, a.current1_mA) - np_servo.cemf_torque(TRUE, a.dtheta1),
        atol=1e-12,
    )


def _write(tmp_path, hw: dict, substeps: int = 14):
    d = yaml.safe_load((CONFIG_ROOT / "scenarios" / "mass-on-top-hw-servo.yaml").read_text())
    d["hardware"] = d["hardware"] | hw
    d["hardware"]["actuator"] = str(CONFIG_ROOT / "actuator" / "mx64_true.yaml")
    d["hardware"]["identified"] = str(CONFIG_ROOT / "actuator" / "mx64.yaml")
    d |= {"substeps": substeps, "duration": 2.0}
    p = tmp_path / "servo.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


@pytest.mark.parametrize(
    "hw,substeps,key",
    [
        # the nominal friction is too steep for 6 sub-steps
        ({"friction_smoothing_velocity": 0.001}, 6, "hardware.friction_smoothing_velocity"),
        # 14 sub-steps integrate scales up to about 2.1: 3 is refused, not blown up
        ({"friction_scale": 3.0}, 14, "hardware.friction_scale"),
    ],
)
def test_friction_the_loop_cannot_integrate_exits_2(tmp_path, hw, substeps, key):
    p = _write(tmp_path, hw, substeps=substeps)
    out = tmp_path / "out"
    args = ["simulate", "--scenario", str(p), "--controller", "complete-pio", "--out", str(out)]
    res = runner.invoke(app, args)
    assert res.exit_code == 2, res.output
    assert key in res.output and "sub-steps" in res.output
    assert not list(out.rglob("*.csv"))


def test_missing_servo_file_exits_2_with_the_key(tmp_path):
    p = _write(tmp_path, {})
    d = yaml.safe_load(p.read_text())
    d["hardware"]["identified"] = "nowhere/mx64.yaml"
    p.write_text(yaml.safe_dump(d))
    res = runner.invoke(app, ["config", "validate", str(p)])
    assert res.exit_code == 2 and "hardware.identified" in res.output and "not found" in res.output


def test_friction_scale_sweep_dimension(tmp_path):
    sw = {
        "name": "friction",
        "scenario": str(_write(tmp_path, {})),
        "controllers": ["complete-pio"],
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": 1,
        "seed": 1,
        "shard_size": 3,
        "duration": 3.0,
        "dimensions": {"hardware.friction_scale": {"dist": "grid", "values": [0.0, 1.0, 2.0]}},
    }
    p = tmp_path / "sweep.yaml"
    p.write_text(yaml.safe_dump(sw))
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(p), "--out", str(out), "--jobs", "1", "--no-summarise"])
    assert res.exit_code == 0, res.output
    from tiago_ftc.pipeline.sweep import read_shards

    (d,) = list((out / "sweeps").iterdir())
    rows = read_shards(d)
    assert sorted(rows["hardware.friction_scale"]) == [0.0, 1.0, 2.0]
    assert rows.mse_theta1_deg2.nunique() == 3 and not rows.diverged.any()


def test_friction_scale_on_a_scenario_without_servo_exits_2_before_any_work(tmp_path):
    sw = {
        "name": "bad",
        "scenario": "mass-on-top",
        "controllers": ["complete-pio"],
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": 2,
        "shard_size": 2,
        "duration": 2.0,
        "dimensions": {"hardware.friction_scale": {"dist": "uniform", "low": 0.5, "high": 1.5}},
    }
    p = tmp_path / "sweep.yaml"
    p.write_text(yaml.safe_dump(sw))
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(p), "--out", str(out), "--jobs", "1"])
    assert res.exit_code == 2, res.output
    assert "dimensions" in res.output and "hardware.actuator" in res.output
    assert not out.exists()


def test_a_servo_model_goes_only_on_a_robot_that_names_one(tmp_path):
    """A robot file says which servo model its joints have (``servo:``); a scenario that puts
    one (hardware.actuator) on a robot that names none is refused before any work (exit 2,
    naming the key), never run with a silent MX-64; the TIAGo heads name theirs."""
    from typer.testing import CliRunner

    from tiago_ftc.cli.app import app
    from tiago_ftc.config.loader import default_config_path, load_robot
    from tiago_ftc.config.names import load_scenario
    from tiago_ftc.errors import ConfigError
    from tiago_ftc.sim.run import check_servo_substeps

    heads = default_config_path("robot", "tiago_head").parent / "heads"
    assert load_robot(default_config_path("robot", "tiago_head")).servo == "mx64_true"
    assert load_robot(heads / "tiago.yaml").servo == "mx64_true"
    pr2 = load_robot(heads / "pr2.yaml")
    assert pr2.servo is None
    hw = load_scenario("mass-on-top-hw")
    with pytest.raises(ConfigError, match="names none") as exc:
        check_servo_substeps(hw, pr2, 0.01)
    assert exc.value.key_path == "scenario[mass-on-top-hw].hardware.actuator"
    check_servo_substeps(load_scenario("mass-on-top"), pr2, 0.01)  # no servo asked: fine
    out = tmp_path / "out"
    res = CliRunner().invoke(
        app,
        ["simulate", "--robot", str(heads / "pr2.yaml"), "--scenario", "mass-on-top-hw",
         "--controller", "complete-pio", "--duration", "0.5", "--out", str(out)],
    )  # fmt: skip
    assert res.exit_code == 2 and "servo" in res.output
    assert not (out / "synthesis").exists()  # before any work
