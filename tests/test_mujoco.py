"""The MuJoCo plant (docs/simulation.md, "MuJoCo plant"): the same head as the compiled plant,
loads that are bodies, their torque on the joints."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.control.controller import Controller
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.pipeline.batch import simulate_one
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

pytest.importorskip("mujoco", reason="the mujoco extra (make test installs it)")

from tiago_ftc.sim.mujoco_plant import simulate_mujoco  # noqa: E402


@pytest.fixture(scope="module")
def designs(robot_cfg, synth_cfg, tmp_path_factory):
    out = tmp_path_factory.mktemp("mj")
    return ensure_synthesis(
        robot=robot_cfg, synthesis=synth_cfg, variants=["weighted-bryson"], out=out
    ).result


def _scenario(base: str, **changes) -> ScenarioConfig:
    d = load_scenario(base).model_dump()
    for key, value in changes.items():
        d[key] = value
    return ScenarioConfig.model_validate(d)


def _hold(pose, payload: dict | None = None, duration: float = 8.0, **fault) -> ScenarioConfig:
    """The head held at ``pose`` on the MuJoCo plant, with a payload or another fault."""
    return _scenario(
        "step",
        name="hold",
        duration=duration,
        initial_position_deg=pose,
        reference={"kind": "step", "step": [{"from_deg": p, "to_deg": p} for p in pose]},
        fault=({"payloads": [payload]} if payload else {}) | fault,
        plant={"engine": "mujoco"},
    )


def test_without_a_load_mujoco_is_the_compiled_plant(designs, robot_cfg, synth_cfg):
    """The same controller on both plants, 60 s of the thesis's reference scaled inside the
    limits and no fault: the trajectories agree to 1e-6 rad (both RK4: MuJoCo at 1 ms, the
    compiled plant at Ts/6), so the MuJoCo model has the robot's frames, masses and inertias."""
    ctrl = load_controller("complete-pio")
    ref = load_scenario("no-fault").model_dump()["reference"] | {"fit_to_limits": 0.8}
    scen = _scenario("no-fault", reference=ref)
    compiled = simulate_one(
        robot=robot_cfg, synthesis=synth_cfg, scenario=scen, controller=ctrl, designs=designs
    ).data
    c = Controller.from_synthesis(ctrl, robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value)
    data, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=scen, ts=synth_cfg.ts)
    assert len(data) == len(compiled) == 6000
    for col in ("theta1", "theta2"):
        assert np.abs(data[col] - compiled[col]).max() < 1e-6, col
    assert np.abs(data.dtheta1 - compiled.dtheta1).max() < 1e-5


@pytest.mark.parametrize("point", ["com", (0.098, 0.03, 0.05)], ids=["at-com", "off-com"])
def test_a_point_force_on_mujoco_is_the_compiled_plant_s(designs, robot_cfg, synth_cfg, point):
    """A constant point force from the start, down and sideways (it loads both joints), at the
    tilt link's COM or off it: MuJoCo applies it on a massless body at the fault point through
    each RK4 stage's Jacobian, as the compiled plant applies Jᵀ(q)F, so with both at 1 ms
    steps the runs agree to rounding; a raised-cosine rise held at each step's midpoint stays
    within 1e-5 rad of the compiled plant's stage-time force."""
    robot = robot_cfg.model_copy(
        update={"fault_point": robot_cfg.fault_point.model_copy(update={"point": point})}
    )
    ctrl = load_controller("complete-pio")
    ref = load_scenario("no-fault").model_dump()["reference"] | {"fit_to_limits": 0.8}
    c = Controller.from_synthesis(ctrl, robot=robot, designs=designs, psi=synth_cfg.psi_value)
    for rise, tol in ((0.0, 1e-12), (1.0, 1e-5)):
        fault = {
            "magnitude": {"kind": "trapezoid", "mass": 0.5, "t_on": 2.0 * rise, "rise": rise},
            "orientation": {"phi_deg": 30.0},
        }
        scen = _scenario("no-fault", reference=ref, fault=fault, duration=10.0, substeps=10)
        compiled = simulate_one(
            robot=robot, synthesis=synth_cfg, scenario=scen, controller=ctrl, designs=designs
        ).data
        data, _ = simulate_mujoco(robot=robot, controller=c, scenario=scen, ts=synth_cfg.ts)
        assert np.abs(compiled.f1).max() > 0.05 and np.abs(compiled.f2).max() > 0.05
        for col in ("theta1", "theta2"):
            assert np.abs(data[col] - compiled[col]).max() < tol, (rise, col)
        for col in ("f1", "f2"):  # the true fault torque, Jᵀ(q)F at each sample
            assert np.abs(data[col] - compiled[col]).max() < max(100 * tol, 1e-8), (rise, col)


def test_a_welded_payload_exerts_its_weight_on_a_still_head(designs, robot_cfg, synth_cfg):
    """A 0.5 kg box welded at COG2 on a head held at a pose: once still, the torque the load
    exerts on the tilt joint (MuJoCo's weld constraint forces on the head's DOFs) is its weight
    times the lever arm, JᵀF of the compiled model's fault Jacobian with F = (0, 0, −m g) at
    COG2 (a hand computation by another code path)."""
    pose = (10.0, 20.0)
    scen = _hold(pose, {"mass": 0.5, "size": [0.05] * 3, "pos": [0.098, 0, 0], "t_on": 1.0})
    c = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value
    )
    data, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=scen, ts=synth_cfg.ts)
    last = data.iloc[-1]
    assert abs(last.dtheta2) < 1e-4 and abs(last.theta2 - np.deg2rad(pose[1])) < 1e-3
    dyn = HeadDynamics.from_config(robot_cfg)
    _, fault = dyn.plant
    q = np.array([last.theta1, last.theta2])
    want = np.asarray(fault(q, [0.0, 0.0, -0.5 * 9.8], [0.0, 0.0, 0.0])).ravel()
    assert last.f2 == pytest.approx(want[1], rel=0.01)
    assert data.f2[data.t < 1.0].abs().max() == 0.0  # nothing before it is put on
    assert last.f2_hat == pytest.approx(last.f2, rel=0.05)  # and the PI observer sees it


def test_payload_scenarios_run_from_the_command_line(tmp_path):
    """mass-on-top-body through ``simulate``: stored as a run (backend mujoco), the tilt tracked
    within the thesis's complete scheme under its point force and f̂2 within 10 % of the torque
    MuJoCo reports."""
    out = tmp_path / "out"
    res = CliRunner().invoke(
        app,
        ["simulate", "--scenario", "mass-on-top-body", "--controller", "complete-pio", "--out",
         str(out), "--json"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    import json

    from tiago_ftc.evaluate.metrics import trace_metrics
    from tiago_ftc.pipeline.run_store import read_trace

    run = json.loads(res.stdout)["runs"][0]
    assert json.loads(Path(run["csv"]).with_suffix(".json").read_text())["backend"] == "mujoco"
    m = trace_metrics(read_trace(run["csv"]))
    assert m["mse_theta1_deg2"] <= 0.2672 and m["mse_theta2_deg2"] <= 3.3504
    assert m["f2_mean_pct"] <= 10.0


def test_simulate_plant_names_the_engine(tmp_path):
    """``simulate --plant mujoco`` runs a point-force scenario on the MuJoCo plant (runs named
    ``<scenario>-mujoco``, backend mujoco), on the compiled plant's trajectory to 1e-6 rad;
    ``--plant casadi`` cannot take a payload body (exit 2, the flag named)."""
    import json

    from tiago_ftc.pipeline.run_store import read_trace

    out = str(tmp_path / "out")
    base = ["simulate", "--scenario", "no-fault", "--controller", "complete", "--duration", "3"]
    runs = {}
    for flags in ([], ["--plant", "mujoco"]):
        res = CliRunner().invoke(app, [*base, *flags, "--out", out, "--json"])
        assert res.exit_code == 0, res.output
        runs[tuple(flags)] = json.loads(res.stdout)["runs"][0]
    on = runs[("--plant", "mujoco")]
    assert on["scenario"] == "no-fault-mujoco"
    assert json.loads(Path(on["csv"]).with_suffix(".json").read_text())["backend"] == "mujoco"
    a, b = read_trace(runs[()]["csv"]), read_trace(on["csv"])
    for col in ("theta1", "theta2"):
        np.testing.assert_allclose(b[col], a[col], rtol=0, atol=1e-6)
    res = CliRunner().invoke(
        app, ["simulate", "--scenario", "mass-on-top-body", "--plant", "casadi", "--out", out]
    )
    assert res.exit_code == 2 and "--plant" in res.output and "payloads" in res.output


def test_what_the_mujoco_plant_needs_is_checked():
    with pytest.raises(ValidationError, match="need plant"):
        _scenario(
            "mass-on-top",
            fault={"payloads": [{"mass": 0.5, "size": [0.05] * 3, "pos": [0, 0, 0], "t_on": 1}]},
        )
    with pytest.raises(ValidationError, match="has 3 sizes"):
        _scenario(
            "mass-on-top",
            fault={"payloads": [{"mass": 0.5, "size": [0.05], "pos": [0, 0, 0], "t_on": 1}]},
            plant={"engine": "mujoco"},
        )
    with pytest.raises(ValidationError, match="apply to attach: rest only"):
        _scenario(
            "mass-on-top",
            fault={
                "payloads": [
                    {"mass": 0.5, "size": [0.05] * 3, "pos": [0, 0, 0], "t_on": 1, "friction": 0.3}
                ]
            },  # fmt: skip
            plant={"engine": "mujoco"},
        )


#: A 5 cm, 0.5 kg box resting centred at COG2 on a plate under it, its z along the tilt link's x
#: (up at theta2 = 0).
RESTING = {
    "mass": 0.5, "size": [0.05] * 3, "pos": [0.098, 0, 0], "rpy_deg": [0, 90, 0], "t_on": 1.0,
    "attach": "rest",
}  # fmt: skip


def test_a_resting_payload_weighs_on_a_still_head_as_a_welded_one(designs, robot_cfg, synth_cfg):
    """A box resting on its support (μ = 0.6, the head held at a 20° tilt < atan μ) stays on;
    once the head is still, the torque its contacts exert on the tilt joint is its weight times
    the lever arm — the hand computation JᵀF at its centre (COG2), as for a welded box."""
    c = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value
    )
    from tiago_ftc.sim.mujoco_plant import load_events

    scen = _hold((10.0, 20.0), RESTING)
    data, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=scen, ts=synth_cfg.ts)
    last = data.iloc[-1]
    assert abs(last.dtheta2) < 1e-3
    _, fault = HeadDynamics.from_config(robot_cfg).plant
    q = np.array([last.theta1, last.theta2])
    want = np.asarray(fault(q, [0.0, 0.0, -0.5 * 9.8], [0.0, 0.0, 0.0])).ravel()
    assert last.f2 == pytest.approx(want[1], rel=0.01)
    assert data.f2[data.t < 1.0].abs().max() == 0.0
    assert data.load1_on[data.t >= 1.0].min() == 1.0 and data.load1_on[data.t < 1.0].max() == 0.0
    assert load_events(data, scen) == [
        {"load": 1, "attach": "rest", "mass_kg": 0.5, "t_on": 1.0, "left_at": None}
    ]


def test_a_resting_payload_slides_off_past_atan_mu(designs, robot_cfg, synth_cfg):
    """μ = 0.2 on the same 20° tilt (tan 20° = 0.36 > μ): the box slides off its support; the
    time is reported, its torque is there before and exactly zero once it has fallen clear."""
    c = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value
    )
    from tiago_ftc.sim.mujoco_plant import load_events

    scen = _hold((10.0, 20.0), RESTING | {"friction": 0.2}, duration=4.0)
    data, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=scen, ts=synth_cfg.ts)
    (ev,) = load_events(data, scen)
    assert ev["left_at"] is not None and 1.0 < ev["left_at"] < 2.0
    before = data[(data.t >= 1.02) & (data.t < ev["left_at"] - 0.05)]
    assert before.f2.mean() > 0.05  # it weighs on the head while it slides
    assert data.f2[data.t > ev["left_at"] + 0.5].abs().max() == 0.0


def test_sliding_load_reports_when_it_left(tmp_path):
    """The shipped sliding-load scenario through ``simulate``: the box (μ = 0.6) leaves the
    head once the tilt nears atan μ = 31°, the table's note and the run's JSON say when, and
    the tilt is tracked throughout."""
    import json

    res = CliRunner().invoke(
        app,
        ["simulate", "--scenario", "sliding-load", "--controller", "complete", "--out",
         str(tmp_path / "out"), "--json", "--duration", "40"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    (run,) = json.loads(res.stdout)["runs"]
    (ev,) = run["loads"]
    assert ev["attach"] == "rest" and 30.0 < ev["left_at"] < 36.0
    assert f"left the head at {ev['left_at']:.2f} s" in res.stderr
    from tiago_ftc.pipeline.run_store import read_trace

    d = read_trace(run["csv"])
    k = int(np.flatnonzero((d.t > 30) & (d.load1_on < 0.5))[0])
    assert 28.0 < abs(np.rad2deg(d.theta2[k])) < 45.0  # it went near atan 0.6, not before
    assert max(run["mse_deg2"]) < 1.0


def _load_sweep(tmp_path: Path, scenario: str, dims: dict, runs: int = 2) -> Path:
    import yaml

    p = tmp_path / "loads.yaml"
    p.write_text(
        yaml.safe_dump(
            {
                "name": "loads",
                "scenario": scenario,
                "controllers": ["complete-pio"],
                "robot": "tiago_head",  # shipped configs by name, from any folder
                "synthesis": "thesis",
                "runs": runs,
                "seed": 3,
                "shard_size": 1,
                "duration": 14.0,
                "dimensions": dims,
            }
        )
    )
    return p


def test_a_sweep_varies_payload_bodies_on_the_mujoco_plant(tmp_path):
    """payload.mass and payload.y on offset-load-body: each run is its own MuJoCo model, rows
    are the single-run metrics of that run (a stored run of the same scenario reproduces its
    row), and a heavier load weighs more on the tilt."""
    from tiago_ftc.pipeline.sweep import read_shards

    grid = {"payload.mass": {"dist": "grid", "values": [0.2, 1.0]}}
    path = _load_sweep(
        tmp_path,
        "offset-load-body",
        grid | {"payload.y": {"dist": "grid", "values": [0.02]}},
        runs=1,
    )
    res = CliRunner().invoke(app, ["sweep", str(path), "--out", str(tmp_path / "out")])
    assert res.exit_code == 0, res.output
    (d,) = list((tmp_path / "out" / "sweeps").iterdir())
    rows = read_shards(d).sort_values("payload.mass")
    assert list(rows["payload.mass"]) == [0.2, 1.0] and set(rows["payload.y"]) == {0.02}
    assert rows.mse_theta2_deg2.iloc[1] > rows.mse_theta2_deg2.iloc[0]
    # the row is the run: the same scenario simulated on its own gives the same MSE
    scen = load_scenario("offset-load-body").model_dump()
    scen["fault"]["payloads"][0] |= {"mass": 1.0, "pos": [0.098, 0.02, 0.04]}
    scen |= {"name": "heavy", "duration": 14.0}
    scen["noise"]["seed"] = int(rows.noise_seed.iloc[1])
    (tmp_path / "heavy.yaml").write_text(__import__("yaml").safe_dump(scen))
    one = CliRunner().invoke(
        app,
        ["simulate", "--scenario", str(tmp_path / "heavy.yaml"), "--controller", "complete-pio",
         "--out", str(tmp_path / "one"), "--json"],
    )  # fmt: skip
    assert one.exit_code == 0, one.output
    import json

    mse = json.loads(one.stdout)["runs"][0]["mse_deg2"]
    assert mse[1] == pytest.approx(rows.mse_theta2_deg2.iloc[1], rel=1e-9)


@pytest.mark.parametrize(
    ("scenario", "dims", "said"),
    [
        ("mass-on-top", {"payload.mass": {"dist": "uniform", "low": 0.1, "high": 1}}, "needs a base scenario with a payload"),
        ("offset-load-body", {"payload.friction": {"dist": "uniform", "low": 0.1, "high": 1}}, "no effect on a welded payload"),
    ],
)  # fmt: skip
def test_payload_dimensions_the_base_cannot_take_are_refused(tmp_path, scenario, dims, said):
    res = CliRunner().invoke(
        app, ["sweep", str(_load_sweep(tmp_path, scenario, dims)), "--out", str(tmp_path / "o")]
    )
    assert res.exit_code == 2 and said in res.output
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").rglob("*.parquet"))


def test_a_pushing_hand_presses_with_its_force_on_a_head_that_holds(designs, robot_cfg, synth_cfg):
    """A hand on a 500 N/m spring pushing COG2 along the base's y with a nominal 2 N, the head
    held at a pose by complete-pio: once still, it presses with 2 N (the head is back on its
    reference), the torque on the joints is JᵀF of the compiled model's fault Jacobian, and
    the PI observer estimates it; nothing before the push."""
    pose = (10.0, 20.0)
    push = {"force": {"kind": "trapezoid", "magnitude": 2.0, "t_on": 1.0, "rise": 0.5},
            "direction": [0.0, 1.0, 0.0]}  # fmt: skip
    scen = _hold(pose, duration=10.0, pushes=[push])
    c = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value
    )
    data, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=scen, ts=synth_cfg.ts)
    last = data.iloc[-1]
    assert last.push1_force == pytest.approx(2.0, rel=0.01)
    _, fault = HeadDynamics.from_config(robot_cfg).plant
    q = np.array([last.theta1, last.theta2])
    want = np.asarray(fault(q, [0.0, last.push1_force, 0.0], [0.0, 0.0, 0.0])).ravel()
    assert [last.f1, last.f2] == pytest.approx(list(want), rel=0.005)
    assert [last.f1_hat, last.f2_hat] == pytest.approx([last.f1, last.f2], rel=0.02)
    assert data[data.t < 1.0][["f1", "f2", "push1_force"]].abs().to_numpy().max() == 0.0


def test_the_hand_presses_by_its_spring_and_never_pulls():
    """The hand stands force/k past the point's reference position along u: on the path it
    presses with the nominal force, less by k × how far the point is ahead, damped by the
    relative speed; a point past the hand (or no force) gets nothing."""
    from tiago_ftc.sim.mujoco_plant import _hand_force

    u = np.array([0.0, 1.0, 0.0])
    hand = {"force": np.array([0.0, 3.0]), "u": u, "k": 500.0, "c": 5.0}
    ref = np.array([0.1, 0.2, 0.3])
    still = np.zeros(3)
    np.testing.assert_allclose(_hand_force(hand, 1, ref, still, ref), 3.0 * u)
    ahead = ref + 0.002 * u  # the head gave way 2 mm: 3 − 500 · 0.002 = 2 N
    np.testing.assert_allclose(_hand_force(hand, 1, ahead, still, ref), 2.0 * u)
    np.testing.assert_allclose(_hand_force(hand, 1, ref, 0.1 * u, ref), 2.5 * u)
    assert not _hand_force(hand, 1, ref + 0.01 * u, still, ref).any()  # past the hand
    assert not _hand_force(hand, 0, ref, still, ref).any()  # no force, no push
    assert not _hand_force(hand, 1, ref, 1.0 * u, ref).any()  # never pulls


def test_pushes_need_the_mujoco_plant():
    push = {"force": {"kind": "trapezoid", "magnitude": 2.0}, "direction": [0, 1, 0]}
    with pytest.raises(ValidationError, match="pushes are a hand on a spring"):
        _scenario("mass-on-top", fault={"pushes": [push]})
    with pytest.raises(ValidationError, match="direction must not be zero"):
        _scenario(
            "mass-on-top",
            fault={"pushes": [push | {"direction": [0, 0, 0]}]},
            plant={"engine": "mujoco"},
        )


def test_the_loads_table_puts_each_load_beside_its_point_force(tmp_path):
    """An experiment with a resting load and the point force it stands for: the loads table's
    row is computed from the two traces (MSE of each, the impact error, the pan torque and its
    estimate's error while the load acts, when it left; the table keeps six digits), and the
    report's claims judge it."""
    import json

    import pandas as pd

    from tiago_ftc.evaluate.metrics import mse_deg2
    from tiago_ftc.evaluate.tables import LOAD_IMPACT_WINDOW_S
    from tiago_ftc.pipeline.run_store import read_trace

    exp = tmp_path / "loads.yaml"
    exp.write_text(
        "name: loads\nduration: 40.0\nruns:\n"
        "  - {scenario: sliding-load, controllers: [complete-pio]}\n"
        "  - {scenario: mass-on-top, controllers: [complete-pio]}\n"
        "report:\n  thesis_comparison: true\n  load_counterparts: {sliding-load: mass-on-top}\n"
        "  figures: []\n"
    )
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["run", str(exp), "--out", str(out), "--json"])
    assert res.exit_code == 0, res.output
    runs = {r["scenario"]: r for r in json.loads(res.stdout)["runs"]}
    body, point = read_trace(runs["sliding-load"]["csv"]), read_trace(runs["mass-on-top"]["csv"])
    (row,) = pd.read_csv(out / "loads" / "tables" / "loads.csv").itertuples()
    assert (row.scenario, row.controller, row.counterpart) == (
        "sliding-load", "complete-pio", "mass-on-top",
    )  # fmt: skip
    assert row.mse_theta2_deg2 == pytest.approx(mse_deg2(body.theta2, body.theta2_des), rel=1e-5)
    assert row.counterpart_mse_theta2_deg2 == pytest.approx(
        mse_deg2(point.theta2, point.theta2_des), rel=1e-5
    )
    (ev,) = runs["sliding-load"]["loads"]
    assert row.left_at_s == pytest.approx(ev["left_at"]) and 30.0 < row.left_at_s < 36.0
    t = body.t.to_numpy()
    w = (t >= 30.0) & (t < 30.0 + LOAD_IMPACT_WINDOW_S)
    err = np.rad2deg(np.abs(body[["theta1", "theta2"]].to_numpy()
                            - body[["theta1_des", "theta2_des"]].to_numpy()))  # fmt: skip
    assert row.impact_err_deg == pytest.approx(err[w].max(), rel=1e-5)
    acts = t >= 30.0
    assert row.f1_rms_Nm == pytest.approx(np.sqrt(np.mean(body.f1.to_numpy()[acts] ** 2)), rel=1e-5)
    summary = pd.read_csv(out / "loads" / "tables" / "summary.csv")
    claim = summary[summary.claim.str.contains("under physical loads")].iloc[0]
    ok = row.mse_theta1_deg2 <= 0.2672 and row.mse_theta2_deg2 <= 3.3504 and row.f2_mean_pct <= 10
    assert claim.status == ("pass" if ok else "fail")
    assert (
        "the load left at"
        in summary[summary.claim.str.startswith("What a physical")].iloc[0].measured
    )


def test_loads_that_meet_push_each_other(designs, robot_cfg, synth_cfg):
    """Two boxes resting side by side on the head held at 25° of tilt: the slippery one
    (μ = 0.3, atan μ = 17°) slides downhill into the sticky one (μ = 1.0) and stays there,
    held by it; alone it slides off. Once the head holds it carries both weights: the sum
    of JᵀF at each box's centre (the compiled model's fault Jacobian there), within 1 %."""
    from tiago_ftc.config.models import FaultPoint
    from tiago_ftc.sim.mujoco_plant import load_events

    c = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value
    )
    box = {"mass": 0.3, "size": [0.05] * 3, "rpy_deg": [0.0, 90.0, 0.0], "t_on": 1.0,
           "attach": "rest"}  # fmt: skip
    sticky = box | {"pos": [0.098, 0.0, 0.0], "friction": 1.0}
    slippery = box | {"pos": [0.098, -0.0505, 0.0], "friction": 0.3}  # 0.5 mm uphill of it
    pose = (0.0, 25.0)
    both = _hold(pose, payloads=[sticky, slippery], duration=6.0)
    data, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=both, ts=synth_cfg.ts)
    assert [e["left_at"] for e in load_events(data, both)] == [None, None]
    alone = _hold(pose, payloads=[slippery], duration=3.0)
    data_alone, _ = simulate_mujoco(robot=robot_cfg, controller=c, scenario=alone, ts=synth_cfg.ts)
    (ev,) = load_events(data_alone, alone)
    assert ev["left_at"] is not None and ev["left_at"] < 2.0
    tail = data[data.t >= 4.0]  # the head holds (the boxes' contacts chatter a little)
    assert np.sqrt((tail.dtheta2**2).mean()) < 0.02
    q = np.array([tail.theta1.mean(), tail.theta2.mean()])
    want = 0.0
    for at in ([0.098, 0.0, 0.0], [0.098, -0.050, 0.0]):  # the slippery box against the other
        probe = robot_cfg.model_copy(update={"fault_point": FaultPoint(link=-1, point=at)})
        _, fault = HeadDynamics.from_config(probe).plant
        want += np.asarray(fault(q, [0.0, 0.0, -0.3 * 9.8], [0.0, 0.0, 0.0])).ravel()[1]
    assert tail.f2.mean() == pytest.approx(want, rel=0.01)
