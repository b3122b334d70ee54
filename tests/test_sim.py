"""Closed-loop simulation: plant accuracy, physical checks, reference loop, reproducibility."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from typer.testing import CliRunner

from tests.conftest import TOL_STEP
from tiago_ftc.cli.app import app
from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.model.dynamics import derive_plant, force_vector
from tiago_ftc.pipeline.batch import simulate_one
from tiago_ftc.pipeline.run_store import read_trace, trace_units
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
from tiago_ftc.sim.blocks import plant_rk4
from tiago_ftc.sim.closed_loop import LoopSpec
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.run import scenario_inputs
from tiago_ftc.sim.scenario import fault_angle, fault_magnitude, reference, stage_times
from tiago_ftc.takagi_sugeno.model import build_ts_model

runner = CliRunner()


@pytest.fixture(scope="module")
def designs(robot_cfg, synth_cfg, tmp_path_factory):
    out = tmp_path_factory.mktemp("synth")
    return ensure_synthesis(
        robot=robot_cfg, synthesis=synth_cfg, variants=list(synth_cfg.variants), out=out
    ).result


@pytest.fixture(scope="module")
def arrays(designs):
    """Plain arrays of every design, by artifact name (what the reference loop reads)."""
    return {stem: payload[0] for stem, payload in designs.artifacts().items()}


def simulate(robot, synth, scen, ctrl, designs, **kw):
    return simulate_one(
        robot=robot, synthesis=synth, scenario=scen, controller=ctrl, designs=designs, **kw
    )


LAYOUT6 = LoopLayout((), n_premises=2, n_rules=4, substeps=6)
LOG_COLUMNS = LAYOUT6.log_columns


def _scenario(**changes) -> ScenarioConfig:
    data = load_scenario("no-fault").model_dump()
    data.update(changes)
    return ScenarioConfig.model_validate(data)


def test_plant_rk4_one_step_against_tight_solve_ivp(dyn):
    import casadi as ca

    q, qd, tau = ca.SX.sym("q", 2), ca.SX.sym("qd", 2), ca.SX.sym("tau", 2)
    ns = ScenarioConfig.model_fields["substeps"].default
    lat, vert = ca.SX.sym("fl", 2 * ns + 1), ca.SX.sym("fv", 2 * ns + 1)
    fw, ft = derive_plant(dyn.chain)
    qn, qdn = plant_rk4(fw, ft, "x", q, qd, tau, lat, vert, ca.DM.zeros(3), 0.01, ns)
    step = ca.Function("s", [q, qd, tau, lat, vert], [qn, qdn])
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(20):
        q0, v0, u = rng.uniform(-1, 1, 2), rng.uniform(-3, 3, 2), rng.uniform(-3, 3, 2)
        F, phi = rng.uniform(0, 6), rng.uniform(-1, 1)
        qn_v, qdn_v = (
            np.asarray(a).ravel()
            for a in step(
                q0,
                v0,
                u,
                np.full(2 * ns + 1, F * np.sin(phi)),
                np.full(2 * ns + 1, -F * np.cos(phi)),
            )
        )

        def rhs(_t, s, u=u, F=F, phi=phi):
            f = dyn.fault_torques(s[:2], force_vector(F, phi))
            return np.concatenate([s[2:], dyn.forward_dynamics(s[:2], s[2:], u, f)])

        ref = solve_ivp(
            rhs, (0, 0.01), np.concatenate([q0, v0]), method="DOP853", rtol=1e-13, atol=1e-14
        ).y[:, -1]
        worst = max(worst, np.abs(qn_v - ref[:2]).max())
    assert worst <= TOL_STEP, worst


def test_scenario_profiles():
    mot = load_scenario("mass-on-top")
    t = np.array([0.0, 9.99, 10.5, 11.0, 30.0, 50.5, 51.0, 59.0])
    m = fault_magnitude(mot.fault.magnitude, t)
    np.testing.assert_allclose(m, [0, 0, 0.5 * 4.9, 4.9, 4.9, 0.5 * 4.9, 0, 0], atol=1e-12)
    tvf = load_scenario("time-varying-force")
    m2 = fault_magnitude(tvf.fault.magnitude, np.array([19.9, 20.0, 25.0]))
    np.testing.assert_allclose(m2, [0.0, 3.0, 0.05 * 5 + 3 * np.sin(5) / 5], atol=1e-12)
    th, dth = reference(mot, np.array([10.0]))
    assert th[0, 0] == pytest.approx(np.deg2rad(75) * np.sin(1.0))
    assert th[0, 1] == pytest.approx(np.deg2rad(45) * np.sin(2.0 - 0.66))
    assert dth[0, 1] == pytest.approx(np.deg2rad(45) * np.cos(2.0 - 0.66) * (0.2 - 2 * 6.6e-3 * 10))


def test_gravity_compensation_and_constant_reference_hold_still(robot_cfg, synth_cfg, designs):
    scen = _scenario(
        reference={
            "kind": "step",
            "step": [{"from_deg": 20, "to_deg": 20}, {"from_deg": 30, "to_deg": 30}],
        },
        duration=3.0,
    )
    for name in ("tuning-weighted-bryson", "complete-pio", "complete"):
        ctrl = ControllerConfig.model_validate(
            load_controller(name).model_dump() | {"observer_init": "measured"}
        )
        res = simulate(robot_cfg, synth_cfg, scen, ctrl, designs)
        assert np.abs(res.data.theta1 - np.deg2rad(20)).max() < 1e-9, name
        assert np.abs(res.data.theta2 - np.deg2rad(30)).max() < 1e-9, name
        assert (
            np.abs(
                res.data.tau2
                - robot_cfg.joints[1].link.mass * 9.8 * 0.098 * -np.sin(np.deg2rad(30))
            ).max()
            < 1e-9
        )


def test_known_constant_fault_with_perfect_estimate_gives_zero_steady_state_error(
    robot_cfg, synth_cfg, designs
):
    scen = _scenario(
        reference={
            "kind": "step",
            "step": [{"from_deg": 0, "to_deg": 10}, {"from_deg": 0, "to_deg": 20}],
        },
        fault={
            "magnitude": {"kind": "trapezoid", "mass": 0.5, "t_on": 0.0, "rise": 0.0},
            "orientation": {"phi_deg": 30},
        },
        duration=30.0,
    )
    base = load_controller("no-integral").model_dump()
    oracle = ControllerConfig.model_validate(
        base | {"name": "oracle", "observer": "none", "estimator": "oracle"}
    )
    blind = ControllerConfig.model_validate(
        base | {"name": "blind", "observer": "none", "estimator": "none", "compensate_fault": False}
    )
    r_ok = simulate(robot_cfg, synth_cfg, scen, oracle, designs)
    r_blind = simulate(robot_cfg, synth_cfg, scen, blind, designs)
    tail = r_ok.data.t > 27
    err_ok = np.abs(r_ok.data[tail][["theta1", "theta2"]].values - np.deg2rad([10, 20])).max()
    err_blind = np.abs(r_blind.data[tail][["theta1", "theta2"]].values - np.deg2rad([10, 20])).max()
    assert np.abs(r_ok.data[tail][["f1", "f2"]].values).min() > 0.05  # the fault loads both joints
    assert err_ok < 1e-6
    assert err_blind > 1e-2  # without integral action or compensation the error stays


def test_ruio_velocity_estimate_converges_without_fault(robot_cfg, synth_cfg, designs):
    res = simulate(
        robot_cfg,
        synth_cfg,
        load_scenario("no-fault"),
        load_controller("complete"),
        designs,
        duration=10.0,
    )
    d = res.data
    err = np.abs(d.dtheta1_hat - d.dtheta1)
    assert err[d.t > 1.0].max() < 1e-2
    assert err[d.t > 5.0].max() < err[d.t < 0.5].max()


def _plain_loop(robot_cfg, synth_cfg, scen, ctrl, arrays, n):
    """Reference implementation of the closed loop: a Python loop with NumPy, sample by sample."""
    from tiago_ftc.model.dynamics import HeadDynamics

    dyn = HeadDynamics.from_config(robot_cfg)
    ts_m = build_ts_model(dyn, synth_cfg.ts, synth_cfg.premises)
    ts, psi, ns = synth_cfg.ts, synth_cfg.psi_value, scen.substeps
    K = arrays[f"pdc_{ctrl.variant}"]["K"]
    lay = LoopLayout((), n_premises=2, n_rules=4, substeps=ns)
    t, inp = scenario_inputs(scen, lay, ts, 0)
    st_t = stage_times(t, ts, ns)
    q, qd = np.zeros(2), np.zeros(2)
    xI, tauf = np.zeros(2), np.zeros(2)
    ru, pio = arrays["ruio-tilt" if ctrl.observer == "ruio-tilt" else "ruio-literal"], arrays["pio"]
    kappa = synth_cfg.integral_gain
    nu, xa = np.zeros(4), np.zeros(6)
    x_prev, u_prev, valid = np.zeros(4), np.zeros(2), 0.0
    rows = []
    for k in range(n):
        th_d, dth_d = inp[k, lay.inputs["theta_des"]], inp[k, lay.inputs["dtheta_des"]]
        # the force from the scenario itself, not from the loop's precomputed components
        mags, phis = (
            fault_magnitude(scen.fault.magnitude, st_t[k]),
            fault_angle(scen.fault, st_t[k]),
        )
        y = np.array([qd[1], q[0], q[1]])
        if ctrl.observer.startswith("ruio"):
            x_hat = nu - ru["E"] @ y
        else:
            x_hat = xa[:4]
        x_c = np.concatenate([[x_hat[0]], y])
        h = ts_m.memberships(x_c)
        if ctrl.estimator == "reference":
            hp = ts_m.memberships(x_prev)
            A = np.tensordot(hp, ts_m.Ad, 1)
            B = np.tensordot(hp, ts_m.Bd, 1)
            f_hat = valid * np.linalg.solve(B[:2], (x_hat - A @ x_prev - B @ u_prev)[:2])
        else:
            f_hat = xa[4:]
        xi = np.concatenate([xI, x_c - np.concatenate([dth_d, th_d]), tauf])
        u_f = -np.tensordot(h, K, 1) @ xi
        G = dyn.gravity(y[1:])
        tau_app = np.clip(tauf + G - f_hat, -3, 3)
        u_obs = tau_app - G
        rows.append(np.concatenate([q, qd, [x_hat[0]], tau_app, f_hat]))
        if ctrl.observer.startswith("ruio"):
            nu = (
                np.tensordot(h, ru["N"], 1) @ nu
                + np.tensordot(h, ru["G"], 1) @ u_obs
                + np.tensordot(h, ru["L"], 1) @ y
            )
        else:
            innov = y - pio["C_a"] @ xa
            xa = (
                np.tensordot(h, pio["A_a"], 1) @ xa
                + np.tensordot(h, pio["B_a"], 1) @ u_obs
                + np.tensordot(h, pio["L"], 1) @ innov
            )
        x_prev, u_prev, valid = x_hat, u_obs, 1.0
        xI = xI + kappa * (y[1:] - th_d)
        tauf = (1 - psi * ts) * tauf + psi * ts * u_f
        hh = ts / ns

        def acc(qq, vv, j, mags=mags, phis=phis, tau_app=tau_app):
            f = dyn.fault_torques(qq, force_vector(mags[j], phis[j]))
            return dyn.forward_dynamics(qq, vv, tau_app, f)

        for j in range(ns):
            a = 2 * j
            k1q, k1v = qd, acc(q, qd, a)
            k2q, k2v = qd + hh / 2 * k1v, acc(q + hh / 2 * k1q, qd + hh / 2 * k1v, a + 1)
            k3q, k3v = qd + hh / 2 * k2v, acc(q + hh / 2 * k2q, qd + hh / 2 * k2v, a + 1)
            k4q, k4v = qd + hh * k3v, acc(q + hh * k3q, qd + hh * k3v, a + 2)
            q = q + hh / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
            qd = qd + hh / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return np.array(rows)


@pytest.mark.slow
@pytest.mark.parametrize("controller", ["complete", "complete-pio"])
def test_compiled_loop_matches_plain_step_loop(robot_cfg, synth_cfg, designs, arrays, controller):
    scen = load_scenario("time-varying-force")
    data = scen.model_dump()
    data["fault"]["magnitude"]["t_on"] = 1.0  # the force acts inside the 5 s window
    scen = ScenarioConfig.model_validate(data)
    ctrl = load_controller(controller)
    n = 500
    ref = _plain_loop(robot_cfg, synth_cfg, scen, ctrl, arrays, n)
    res = simulate(robot_cfg, synth_cfg, scen, ctrl, designs, duration=n * synth_cfg.ts)
    cols = [
        "theta1",
        "theta2",
        "dtheta1",
        "dtheta2",
        "dtheta1_hat",
        "tau1",
        "tau2",
        "f1_hat",
        "f2_hat",
    ]
    got = res.data[cols].values
    assert np.abs(res.data[["f1", "f2"]].values).max() > 0.02
    assert np.abs(got - ref).max() <= 1e-9


def test_every_optimisation_level_gives_the_same_bits(robot_cfg, synth_cfg, designs, monkeypatch):
    """No FMA contraction, no fast-math: -O0 and -O2 loops produce identical runs."""
    from tiago_ftc.pipeline import workers

    scen, ctrl = load_scenario("mass-on-top"), load_controller("complete-pio")
    runs = []
    for level in ("0", "2"):
        monkeypatch.setenv("TIAGO_FTC_OPT_LEVEL", level)
        workers._LOOPS.clear()  # a fresh build per level (the process keeps built loops)
        runs.append(simulate(robot_cfg, synth_cfg, scen, ctrl, designs, duration=5.0).data)
    workers._LOOPS.clear()
    np.testing.assert_array_equal(runs[0].values, runs[1].values)


def test_hybrid_plants_build_at_o1_unless_a_level_is_set_and_give_the_same_bits(
    robot_cfg, synth_cfg, designs, monkeypatch
):
    """The hybrid backend's plant libraries build at -O1 by default (``plant_cflags``), at
    ``$TIAGO_FTC_OPT_LEVEL`` when it is set; either way a run has the same bits."""
    from tiago_ftc.pipeline import compile_cache, workers
    from tiago_ftc.sim.codegen import CFLAGS

    scen, ctrl = load_scenario("mass-on-top"), load_controller("complete")
    runs = []
    for level in (None, "0"):
        if level is None:
            monkeypatch.delenv("TIAGO_FTC_OPT_LEVEL", raising=False)
            assert compile_cache.plant_cflags() == ["-O1", *CFLAGS[1:]]
        else:
            monkeypatch.setenv("TIAGO_FTC_OPT_LEVEL", level)
            assert compile_cache.plant_cflags() == ["-O0", *CFLAGS[1:]]
        workers._LOOPS.clear()
        compile_cache._PLANTS.clear()
        runs.append(
            simulate(robot_cfg, synth_cfg, scen, ctrl, designs, duration=5.0, backend="hybrid").data
        )
    workers._LOOPS.clear()
    compile_cache._PLANTS.clear()
    np.testing.assert_array_equal(runs[0].values, runs[1].values)


def test_vm_and_compiled_backends_agree(robot_cfg, synth_cfg, designs):
    scen, ctrl = load_scenario("mass-on-top"), load_controller("complete-pio")
    a = simulate(robot_cfg, synth_cfg, scen, ctrl, designs, duration=12.0, backend="vm")
    b = simulate(robot_cfg, synth_cfg, scen, ctrl, designs, duration=12.0, backend="compiled")
    assert np.abs(a.data.values - b.data.values).max() < 1e-9


def _noisy_scenario(tmp_path):
    d = yaml.safe_load(
        open(load_scenario.__globals__["CONFIG_ROOT"] / "scenarios" / "mass-on-top.yaml")
    )
    d["name"] = "noisy"
    d["noise"] = {"sigma": [0.01, 0.001, 0.001]}
    p = tmp_path / "noisy.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def test_same_seed_gives_byte_identical_traces(tmp_path):
    scen = _noisy_scenario(tmp_path)

    def csv_bytes(out, seed):
        args = [
            "simulate",
            "--scenario",
            str(scen),
            "--controller",
            "complete-pio",
            "--out",
            str(out),
            "--duration",
            "3",
            "--seed",
            str(seed),
        ]
        res = runner.invoke(app, args)
        assert res.exit_code == 0, res.output
        return (out / "adhoc" / "runs" / "noisy" / "complete-pio.parquet").read_bytes()

    first, second = csv_bytes(tmp_path / "out0", 7), csv_bytes(tmp_path / "out1", 7)
    assert first == second
    assert csv_bytes(tmp_path / "o3", 8) != first


def test_cli_simulate_json_files_and_sidecar(tmp_path):
    res = runner.invoke(
        app,
        [
            "simulate",
            "--scenario",
            "mass-on-top",
            "--controller",
            "all",
            "--out",
            str(tmp_path),
            "--duration",
            "2",
            "--json",
        ],
    )
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert [r["controller"] for r in js["runs"]] == [
        "complete",
        "complete-pio",
        "no-integral",
        "pid",
    ]
    for r in js["runs"]:
        assert r["steps"] == 200 and not r["diverged"] and len(r["mse_deg2"]) == 2
        assert r["trace"] == r["csv"] and r["trace"].endswith(".parquet")
        assert list(read_trace(r["trace"]).columns) == ["t", *LOG_COLUMNS]
        assert set(trace_units(r["trace"])) == {"t", *LOG_COLUMNS}
        side = json.loads(open(r["sidecar"]).read())
        assert {"key", "seed", "versions", "resolved_config", "diverged", "wall_time_s"} <= set(
            side
        )
        assert side["resolved_config"]["controller"]["name"] == r["controller"]


def test_divergence_exits_4_and_is_recorded(tmp_path):
    d = load_scenario("mass-on-top").model_dump()
    d["name"] = "crush"
    d["fault"]["magnitude"] = {"kind": "trapezoid", "magnitude": 2000.0, "t_on": 0.5, "rise": 0.1}
    p = tmp_path / "crush.yaml"
    p.write_text(yaml.safe_dump(json.loads(ScenarioConfig.model_validate(d).model_dump_json())))
    res = runner.invoke(
        app,
        [
            "simulate",
            "--scenario",
            str(p),
            "--controller",
            "pid",
            "--out",
            str(tmp_path),
            "--duration",
            "5",
            "--json",
        ],
    )
    assert res.exit_code == 4, res.output
    run = json.loads(res.stdout)["runs"][0]
    assert run["diverged"] and run["diverged_at_s"] < 5
    assert json.loads(open(run["sidecar"]).read())["diverged"] is True


@pytest.mark.parametrize(
    "args, expected",
    [
        (["--scenario", "no-such"], "mass-on-top"),
        (["--scenario", "mass-on-top", "--controller", "lqg"], "complete-pio"),
        (["--scenario", "mass-on-top", "--duration", "-1"], "--duration"),
    ],
)
def test_unknown_names_exit_2_listing_valid_ones(tmp_path, args, expected):
    res = runner.invoke(app, ["simulate", *args, "--out", str(tmp_path / "o")])
    assert res.exit_code == 2, res.output
    assert expected in res.output
    assert not (tmp_path / "o").exists()


def test_loop_spec_is_plain_data(robot_cfg, synth_cfg, designs):
    import pickle

    from tiago_ftc.sim.run import loop_spec

    spec = loop_spec(
        robot_cfg, synth_cfg, load_scenario("no-fault"), load_controller("complete"), designs
    )
    again = pickle.loads(pickle.dumps(spec))
    assert isinstance(again, LoopSpec) and again.key() == spec.key()
    # a worker receives the same TS model with every task: rebuilt once, then reused
    assert pickle.loads(pickle.dumps(spec)).ts_model is again.ts_model
    arrays, meta = spec.ts_model.to_payload()
    for k in ("A", "B", "Ad", "Bd", "C"):
        assert np.array_equal(getattr(again.ts_model, k), arrays[k])
    # another payload is rebuilt, not served from the cache: a wider premise box whose stored
    # vertices were not recomputed is refused
    from tiago_ftc.takagi_sugeno.model import _ts_model_from_payload

    with pytest.raises(ValueError, match="does not match"):
        _ts_model_from_payload(dict(arrays, upper=arrays["upper"] * 1.5), meta)


def test_symbolic_mismatch_equals_a_modified_robot(robot_cfg, dyn):
    """The plant's relative parameter errors (loop inputs) equal a robot built with them."""
    from tiago_ftc.config.models import RobotConfig
    from tiago_ftc.model.dynamics import HeadDynamics

    dm, dL, dI = 0.2, -0.1, 0.3
    data = robot_cfg.model_dump()
    last = data["joints"][-1]["link"]
    last["mass"] *= 1 + dm
    last["com"] = tuple(c * (1 + dL) for c in last["com"])
    for j in data["joints"]:
        for k in ("ixx", "iyy", "izz"):
            j["link"]["inertia"][k] *= 1 + dI
    other = HeadDynamics.from_config(RobotConfig.model_validate(data))
    assert_plant_is_model(dyn.chain, other, [dm, dL, dI], q_range=1.0, f_atol=1e-12, tol=1e-10)


def assert_plant_is_model(chain, model, mismatch, *, q_range, f_atol, tol, runs=20, seed=9):
    """``derive_plant(chain)`` with relative errors ``mismatch`` against ``model``'s fault
    torques and forward dynamics at random states (|q| ≤ q_range rad)."""
    fw, ft = derive_plant(chain)
    rng = np.random.default_rng(seed)
    for _ in range(runs):
        q = rng.uniform(-q_range, q_range, 2)
        qd, tau = rng.uniform(-3, 3, 2), rng.uniform(-3, 3, 2)
        F = rng.uniform(-5, 5, 3)
        f_ref = model.fault_torques(q, F)
        np.testing.assert_allclose(np.asarray(ft(q, F, mismatch)).ravel(), f_ref, atol=f_atol)
        np.testing.assert_allclose(
            np.asarray(fw(q, qd, tau, f_ref, mismatch)).ravel(),
            model.forward_dynamics(q, qd, tau, f_ref),
            rtol=tol,
            atol=tol,
        )


def test_pd_law_honours_the_reference_reading():
    """pose: position set-points only (D acts on −θ̂̇); trajectory: D acts on θ̇_des − θ̂̇."""
    import casadi as ca

    from tiago_ftc.control.blocks import PDLaw

    x = ca.DM([0.2, -0.1, 0.3, 0.4])  # [θ̇1, θ̇2, θ1, θ2]
    th_d, dth_d = ca.DM([0.5, 0.1]), ca.DM([1.0, -2.0])
    Kp, Kd = np.array([0.125, 0.625]), np.array([0.128, 0.136])
    pose = np.asarray(PDLaw(Kp, Kd, "pose")(x, th_d, dth_d)).ravel()
    traj = np.asarray(PDLaw(Kp, Kd, "trajectory")(x, th_d, dth_d)).ravel()
    e = np.array([0.5 - 0.3, 0.1 - 0.4])
    np.testing.assert_allclose(pose, Kp * e - Kd * np.array([0.2, -0.1]), atol=1e-15)
    np.testing.assert_allclose(
        traj, Kp * e + Kd * (np.array([1.0, -2.0]) - [0.2, -0.1]), atol=1e-15
    )


# --------------------------------------------------------------------------- fault tables


def test_table_fault_reproduces_the_trapezoid(tmp_path):
    """The mass-on-top trapezoid sampled at the RK4 stage times, read back as a table (≤ 1e-9 N)."""
    from tiago_ftc.config.loader import load_config
    from tiago_ftc.sim.scenario import fault_magnitude, stage_times

    scen = load_scenario("mass-on-top")
    t = np.arange(6000) * 0.01
    st = stage_times(t, 0.01, scen.substeps)
    ref = fault_magnitude(scen.fault.magnitude, st)
    ts = st.ravel()
    keep = np.concatenate([[True], np.diff(ts) > 1e-12])  # stage times overlap at sample edges
    csv = tmp_path / "trap.csv"
    with csv.open("w") as fh:
        fh.write("t,force\n")
        for a, b in zip(ts[keep], ref.ravel()[keep], strict=True):
            fh.write(f"{float(a)!r},{float(b)!r}\n")
    d = scen.model_dump(mode="json")
    d["fault"]["magnitude"] = {"kind": "table", "csv": csv.name, "after_end": "hold"}
    p = tmp_path / "table.yaml"
    p.write_text(yaml.safe_dump(d))
    tab = load_config(p, ScenarioConfig)
    got = fault_magnitude(tab.fault.magnitude, st)
    assert np.abs(got - ref).max() <= 1e-9
    assert tab.fault.magnitude.samples is not None  # the data travel with the config (hash)


@pytest.mark.parametrize(
    "rows,where",
    [
        ("t,force\n0,0\n1,abc\n", "row 3, column 'force'"),
        ("t,force\n0,0\n0,1\n", "row 3, column 't'"),
        ("t,force\n0,0\n1,inf\n", "row 3, column 'force'"),
        ("time,force\n0,0\n1,1\n", "missing column 't'"),
    ],
)
def test_bad_fault_tables_exit_2_with_row_and_column(tmp_path, rows, where):
    from typer.testing import CliRunner

    from tiago_ftc.cli.app import app

    (tmp_path / "f.csv").write_text(rows)
    d = load_scenario("mass-on-top").model_dump(mode="json")
    d["fault"]["magnitude"] = {"kind": "table", "csv": "f.csv"}
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(d))
    res = CliRunner().invoke(app, ["config", "validate", str(p), "--kind", "scenario"])
    assert res.exit_code == 2 and where in res.output and "f.csv" in res.output, res.output


def test_shipped_leaning_profile_runs_with_its_angle():
    """The recorded-style example: force and lean angle from the table, zero outside it."""
    from tiago_ftc.sim.scenario import fault_angle, fault_magnitude

    scen = load_scenario("leaning-person")
    t = np.array([5.0, 20.0, 45.0])
    f = fault_magnitude(scen.fault.magnitude, t)
    assert f[0] == 0.0 and 4.0 < f[1] < 8.5 and f[2] == 0.0
    phi = np.rad2deg(fault_angle(scen.fault, t))
    assert np.all((phi > 9.0) & (phi < 31.0))


def _write_table(path, t, q1, q2, v1=None, v2=None):
    cols = ["t", "theta1_deg", "theta2_deg"] + (
        [] if v1 is None else ["dtheta1_deg_s", "dtheta2_deg_s"]
    )
    rows = [t, q1, q2] + ([] if v1 is None else [v1, v2])
    with path.open("w") as fh:
        fh.write(",".join(cols) + "\n")
        for r in zip(*rows, strict=True):
            fh.write(",".join(f"{x:.12g}" for x in r) + "\n")


def _table_scenario(tmp_path, csv_name, duration=60.0):
    f = tmp_path / f"{csv_name}.yaml"
    f.write_text(
        yaml.safe_dump(
            {
                "name": f"table-{csv_name}",
                "duration": duration,
                "reference": {"kind": "table", "table": {"csv": f"{csv_name}.csv"}},
            }
        )
    )
    from tiago_ftc.config.loader import load_config

    return load_config(f, ScenarioConfig)


def test_a_recorded_reference_reproduces_the_analytic_one(tmp_path, designs, robot_cfg, synth_cfg):
    """The thesis's sine references tabulated every 50 ms: the Hermite interpolant (velocities
    given) and PCHIP (positions only) give the references and the closed loop of the analytic
    scenario; the table is read relative to the scenario file and hashed with it."""
    from tiago_ftc.sim.scenario import initial_position, reference

    sine = load_scenario("no-fault")
    t = np.round(np.arange(0.0, 60.0 + 1e-9, 0.05), 6)
    th, dth = reference(sine, t)
    q, v = np.rad2deg(th), np.rad2deg(dth)
    _write_table(tmp_path / "hermite.csv", t, q[:, 0], q[:, 1], v[:, 0], v[:, 1])
    _write_table(tmp_path / "pchip.csv", t, q[:, 0], q[:, 1])
    tk = np.arange(6000) * 0.01
    th_k, dth_k = reference(sine, tk)

    def mse_of(scen):
        d = simulate_one(
            robot=robot_cfg,
            synthesis=synth_cfg,
            scenario=scen,
            controller=load_controller("complete"),
            designs=designs,
        ).data
        return [np.mean(np.rad2deg(d[f"theta{j}"] - d[f"theta{j}_des"]) ** 2) for j in (1, 2)]

    mse = {}
    # PCHIP flattens each extremum between samples (its slope there is zero): 1e-4 rad and
    # 5e-3 rad/s near the chirp's peaks
    for name, tol_q, tol_v in (("hermite", 1e-7, 1e-5), ("pchip", 1e-4, 5e-3)):
        scen = _table_scenario(tmp_path, name)
        assert len(scen.reference.table.samples.t) == t.size  # inlined: part of the run's hash
        th_t, dth_t = reference(scen, tk)
        np.testing.assert_allclose(th_t, th_k, atol=tol_q)  # rad
        np.testing.assert_allclose(dth_t, dth_k, atol=tol_v)  # rad/s
        np.testing.assert_array_equal(initial_position(scen), [0.0, 0.0])
        mse[name] = mse_of(scen)
    mse_sine = mse_of(sine)
    np.testing.assert_allclose(mse["hermite"], mse_sine, rtol=1e-5)
    np.testing.assert_allclose(mse["pchip"], mse_sine, rtol=1e-2)


def test_a_recorded_reference_holds_its_ends_and_starts_the_plant_on_it(tmp_path):
    """Waypoints of a gaze planner: PCHIP does not overshoot between them; before the first
    and after the last sample the pose is held at zero velocity; the plant starts at the
    first sample's pose."""
    from tiago_ftc.sim.scenario import initial_position, reference

    _write_table(tmp_path / "gaze.csv", [1.0, 3.0, 5.0, 8.0], [10, 40, 40, -20], [-5, 20, 0, 0])
    scen = _table_scenario(tmp_path, "gaze", duration=10.0)
    t = np.linspace(0.0, 10.0, 1001)
    th, dth = reference(scen, t)
    q = np.rad2deg(th)
    np.testing.assert_allclose(initial_position(scen), np.deg2rad([10.0, -5.0]))
    before, after = t < 1.0, t > 8.0
    np.testing.assert_allclose(q[before], [[10.0, -5.0]] * before.sum())
    np.testing.assert_allclose(q[after], [[-20.0, 0.0]] * after.sum(), atol=1e-12)
    assert np.all(dth[before | after] == 0.0)
    assert q[:, 0].max() <= 40.0 + 1e-12 and q[:, 0].min() >= -20.0 - 1e-12  # no overshoot
    flat = (t >= 3.0) & (t <= 5.0)
    np.testing.assert_allclose(q[flat, 0], 40.0, atol=1e-12)  # held between equal waypoints
    # the velocity is the position's derivative (central differences, inside the table and
    # away from the waypoints, where the cubic's second derivative jumps)
    knots = np.array([1.0, 3.0, 5.0, 8.0])
    inner = (t > 1.0) & (t < 8.0) & (np.abs(t[:, None] - knots).min(axis=1) > 0.015)
    np.testing.assert_allclose(
        np.gradient(th[:, 1], t)[inner], dth[inner, 1], atol=2e-3 * np.abs(dth[:, 1]).max()
    )


def test_a_time_scaled_reference_is_the_same_trajectory_on_a_faster_clock(tmp_path):
    """θ_ref(s·t) with velocity s·θ̇_ref(s·t): the thesis's chirp at s = 2 is the sine with
    ω and the chirp term scaled by 2 and 4 (closed form); a table scales the same way."""
    from tiago_ftc.sim.scenario import reference

    sine = load_scenario("no-fault")
    d = sine.model_dump(mode="json")
    d["reference"]["time_scale"] = 2.0
    fast = ScenarioConfig.model_validate(d)
    for s in d["reference"]["sine"]:
        s["omega"], s["chirp"] = 2 * s["omega"], 4 * s["chirp"]
    d["reference"]["time_scale"] = 1.0
    closed = ScenarioConfig.model_validate(d)
    t = np.arange(6000) * 0.01
    for a, b in zip(reference(fast, t), reference(closed, t), strict=True):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)
    _write_table(
        tmp_path / "ramp.csv", [0.0, 10.0], [0.0, 20.0], [0.0, -10.0], [2.0, 2.0], [-1, -1]
    )
    ramp = _table_scenario(tmp_path, "ramp", duration=10.0).model_dump(mode="json")
    ramp["reference"]["time_scale"] = 0.5
    th, dth = reference(ScenarioConfig.model_validate(ramp), np.array([4.0, 30.0]))
    np.testing.assert_allclose(np.rad2deg(th), [[4.0, -2.0], [20.0, -10.0]], atol=1e-12)
    np.testing.assert_allclose(np.rad2deg(dth), [[1.0, -0.5], [0.0, 0.0]], atol=1e-12)


@pytest.mark.parametrize(
    ("content", "match"),
    [
        ("t,theta1_deg\n0,0\n1,2\n", "row 1: missing column 'theta2_deg'"),
        ("t,theta1_deg,theta2_deg\n0,0,0\n1,1,x\n", "row 3, column 'theta2_deg': not a number"),
        ("t,theta1_deg,theta2_deg\n0,0,0\n0,1,1\n", "row 3, column 't': t = 0 s is not after"),
        ("t,theta1_deg,theta2_deg\n0,0,0\n", "needs at least two rows"),
        (None, "reference.table.csv: reference table file not found"),
    ],
)
def test_a_bad_reference_table_is_refused_naming_file_row_and_column(tmp_path, content, match):
    if content is not None:
        (tmp_path / "bad.csv").write_text(content)
    (tmp_path / "bad.yaml").write_text(
        "name: bad\nreference: {kind: table, table: {csv: bad.csv}}\n"
    )
    res = CliRunner().invoke(app, ["config", "validate", str(tmp_path / "bad.yaml")])
    assert res.exit_code == 2
    assert match in " ".join(res.output.split())
    assert "Traceback" not in res.output


# --------------------------------------------------------------------------- hardware chain


def _hw_run(designs, robot_cfg, synth_cfg, hardware: dict | None, controller="complete"):
    d = load_scenario("mass-on-top").model_dump(mode="json")
    d["duration"] = 12.0
    d["hardware"] = hardware
    scen = ScenarioConfig.model_validate(d)
    return simulate_one(
        robot=robot_cfg,
        synthesis=synth_cfg,
        scenario=scen,
        controller=load_controller(controller),
        designs=designs,
    ).data


def test_encoder_and_velocity_register_quantise_exactly(designs, robot_cfg, synth_cfg):
    """θ measured in 4096 counts per revolution, θ̇2 in 0.229 rpm units: exact values."""
    d = _hw_run(
        designs, robot_cfg, synth_cfg, {"encoder_counts_per_rev": 4096, "velocity": "register"}
    )
    dq, dv = 2 * np.pi / 4096, 0.229 * 2 * np.pi / 60
    for j in (1, 2):
        np.testing.assert_array_equal(d[f"y_theta{j}"], np.floor(d[f"theta{j}"] / dq + 0.5) * dq)
    np.testing.assert_array_equal(d.y_dtheta2, np.floor(d.dtheta2 / dv + 0.5) * dv)
    assert len(np.unique(np.round(d.y_theta2 / dq))) < len(d)  # really quantised


def test_velocity_by_difference_of_quantised_positions(designs, robot_cfg, synth_cfg):
    d = _hw_run(
        designs, robot_cfg, synth_cfg, {"encoder_counts_per_rev": 4096, "velocity": "difference"}
    )
    np.testing.assert_allclose(
        d.y_dtheta2.to_numpy()[1:], np.diff(d.y_theta2.to_numpy()) / 0.01, rtol=0, atol=1e-12
    )


@pytest.mark.parametrize("n", [1, 3])
def test_latency_shifts_the_applied_torque_by_n_samples(designs, robot_cfg, synth_cfg, n):
    d = _hw_run(designs, robot_cfg, synth_cfg, {"latency_samples": n})
    for j in (1, 2):
        cmd, app_ = d[f"tau{j}_cmd"].to_numpy(), d[f"tau{j}"].to_numpy()
        np.testing.assert_array_equal(app_[n:], cmd[:-n])
        assert np.all(app_[:n] == 0.0)


def test_ideal_hardware_section_changes_nothing(designs, robot_cfg, synth_cfg):
    """hardware present but ideal: every column of the ideal loop is the same to the bit."""
    a = _hw_run(designs, robot_cfg, synth_cfg, None)
    b = _hw_run(designs, robot_cfg, synth_cfg, {})
    for c in a.columns:
        np.testing.assert_array_equal(a[c].to_numpy(), b[c].to_numpy(), err_msg=c)
    np.testing.assert_array_equal(b.tau1_cmd, b.tau1)


def test_lowpass_on_the_fault_estimate_is_a_first_order_filter(designs, robot_cfg, synth_cfg):
    """estimator_lowpass_s: f(k) = f(k−1) + a (f̂_raw(k) − f(k−1)), a = Ts/(τ + Ts), exactly."""
    d = load_scenario("mass-on-top").model_dump(mode="json")
    d["duration"] = 15.0
    scen = ScenarioConfig.model_validate(d)
    raw = load_controller("complete-pio").model_copy(update={"compensate_fault": False})
    lp = raw.model_copy(update={"name": "lp", "estimator_lowpass_s": 0.05})

    def run(c):
        return simulate_one(
            robot=robot_cfg, synthesis=synth_cfg, scenario=scen, controller=c, designs=designs
        ).data

    a_raw, a_lp = run(raw), run(lp)
    # without compensation the estimate does not feed back: the filter acts on the same signal
    a = 0.01 / (0.05 + 0.01)
    for k in (1, 2):
        fr, fl = a_raw[f"f{k}_hat"].to_numpy(), a_lp[f"f{k}_hat"].to_numpy()
        prev = np.concatenate([[0.0], fl[:-1]])
        np.testing.assert_allclose(fl, prev + a * (fr - prev), rtol=0, atol=1e-12)


def test_batch_on_the_vm_equals_the_compiled_batch(robot_cfg, synth_cfg, designs):
    """Without a compiler a batch runs run by run on CasADi's VM: the compiled batch driver
    (every run in one call, a diverged run stopped at its divergence) keeps the same signals
    bit for bit (log columns and the true premises) and the same valid lengths; each run's
    kept signals are its single run's log; the sweep's metrics of every run equal the
    single-run functions on that run's valid samples."""
    from tiago_ftc.evaluate.batch import batch_metrics, sweep_columns
    from tiago_ftc.evaluate.metrics import estimation_error, mse_deg2
    from tiago_ftc.pipeline.compile_cache import compile_loop
    from tiago_ftc.sim.batch import BatchResult, batch_inputs, divergence_rules
    from tiago_ftc.sim.closed_loop import build_closed_loop
    from tiago_ftc.sim.run import loop_spec

    scen = _variant(  # the mass put on within the window: both estimation errors exist
        "mass-on-top", duration=3.0, **{"fault.magnitude.t_on": 0.5, "fault.magnitude.t_off": 2.5}
    )
    spec = loop_spec(robot_cfg, synth_cfg, scen, load_controller("complete-pio"), designs)
    vm = build_closed_loop(spec)
    cc = build_closed_loop(spec, compiler=compile_loop)
    inputs = batch_inputs(cc, [scen] * 4, robot=robot_cfg, seeds=[1, 2, 3, 4])
    t, U = inputs.t, inputs.expand()
    X0 = np.stack([cc.x0([0.0, 0.0], [0.0, 0.0])] * 4)
    qd = cc.layout.state["qd"].start
    X0[2, qd] = 35.0  # θ̇1 beyond 10× its 3 rad/s limit: the run diverges at its first sample
    X0[3, qd + 1] = np.nan  # a non-finite log from the first sample
    div = divergence_rules(robot_cfg)
    cols = list(sweep_columns(2)) + ["xhat1"]
    sig_vm, n_vm = vm.run_batch(X0, inputs, cols, div)
    sig_cc, n_cc = cc.run_batch(X0, inputs, cols, div)
    assert n_cc.tolist() == n_vm.tolist() == [t.size, t.size, 1, 1]
    assert np.array_equal(sig_cc, sig_vm, equal_nan=True)
    assert np.isnan(sig_cc[2:, :, 1:]).all()
    # whole input arrays give the same numbers as the parts the driver assembles
    whole = cc.run_batch(X0, U, cols, div)
    for x, y in zip(whole, (sig_cc, n_cc), strict=True):
        assert np.array_equal(x, y, equal_nan=True)
    # each run's signals are its single run's log and true premises
    for r in range(4):
        _, log = cc.run(X0[r], U[r])
        q, qdl = cc.layout.log["q"], cc.layout.log["qd"]
        x = np.hstack([log, cc.premise_values(np.hstack([log[:, qdl], log[:, q]]))])
        idx = [cc.signal_names().index(c) for c in cols]
        n = n_cc[r]
        assert np.array_equal(sig_cc[r][:, :n], x[:n, idx].T, equal_nan=True)
    # the metrics: the single-run functions on each run's valid samples
    res = BatchResult(t, {c: sig_cc[:, i] for i, c in enumerate(cols)}, n_cc, 0.0, 0.0)
    sched = cc.blocks.scheduler
    m = batch_metrics(res, robot=robot_cfg, premise_lower=sched.lower, premise_upper=sched.upper)
    assert m["diverged"].tolist() == [False, False, True, True]
    for r in range(4):
        n = n_cc[r]
        sig = {c: sig_cc[r, i, :n] for i, c in enumerate(cols)}
        with np.errstate(all="ignore"):
            want = mse_deg2(sig["theta2"], sig["theta2_des"])
            est = estimation_error(sig["f2"], sig["f2_hat"])["mean_pct"]
        assert np.array_equal(m["mse_theta2_deg2"][r], want, equal_nan=True)
        assert np.array_equal(m["f2_mean_pct"][r], np.nan if est is None else est, equal_nan=True)
    assert np.isfinite(m["f2_mean_pct"][:2]).all()  # the tilt carries the load
    assert m["velocity_exceeded"][2] and not m["limits_ok"][2]


def test_compiled_batch_of_mixed_runs_equals_each_single_run(robot_cfg, synth_cfg, designs):
    """Runs with their own references and a varying lean (no shared block, per-sample force
    components) through the generated batch driver: each run's kept signals are its single
    run's log, bit for bit."""
    from tiago_ftc.pipeline.compile_cache import compile_loop
    from tiago_ftc.sim.batch import batch_inputs, divergence_rules
    from tiago_ftc.sim.closed_loop import build_closed_loop
    from tiago_ftc.sim.recipe import CONSTANT, PER_SAMPLE, SHARED
    from tiago_ftc.sim.run import loop_spec

    runs = [
        _variant("time-varying-force", duration=2.0),
        _variant("step", duration=2.0, **{"noise.sigma": [1e-2, 1e-3, 1e-3]}),
        _variant("mass-on-top", duration=2.0, substeps=6, **{"fault.magnitude.t_on": 0.5}),
    ]
    spec = loop_spec(robot_cfg, synth_cfg, runs[0], load_controller("complete"), designs)
    cc = build_closed_loop(spec, compiler=compile_loop)
    inputs = batch_inputs(cc, runs, robot=robot_cfg, seeds=[4, 5, 6])
    kinds = set(inputs.recipe[:, 0].tolist())
    assert SHARED not in kinds and {PER_SAMPLE, CONSTANT} <= kinds
    X0 = np.stack([cc.x0(np.deg2rad([10.0, -5.0]), [0.0, 0.0])] * 3)
    cols = cc.layout.log_columns
    log_b, n_valid = cc.run_batch(X0, inputs, cols, divergence_rules(robot_cfg))
    for r, (sc, seed) in enumerate(zip(runs, [4, 5, 6], strict=True)):
        _, U = scenario_inputs(sc, cc.layout, cc.ts, seed, robot=robot_cfg)
        _, log = cc.run(X0[r], U)
        assert np.array_equal(log_b[r], log.T), sc.name
    assert (n_valid == inputs.t.size).all()


def test_vm_buffers_equal_casadi_dm_evaluation(robot_cfg, synth_cfg, designs):
    """The VM run reads and writes NumPy memory through CasADi's function buffer, a chunk of
    VM_CHUNK samples per call: the same bits as calling one whole-horizon mapaccum on DM
    arguments, and a wrongly sized x0 or input is refused."""
    from tiago_ftc.sim.closed_loop import VM_CHUNK, build_closed_loop
    from tiago_ftc.sim.run import loop_spec

    scen = load_scenario("mass-on-top-hw").model_copy(update={"duration": 6.0})
    loop = build_closed_loop(
        loop_spec(robot_cfg, synth_cfg, scen, load_controller("complete"), designs)
    )
    _, U = scenario_inputs(scen, loop.layout, loop.ts, 3)
    assert len(U) > 2 * VM_CHUNK and len(U) % VM_CHUNK  # whole chunks and a partial one
    x0 = loop.x0([0.1, -0.2], [0.0, 0.0])
    S, Y = loop.run(x0, U)
    S_dm, Y_dm = loop.horizon(len(U))(x0, U.T)
    assert np.array_equal(S, S_dm.full().T) and np.array_equal(Y, Y_dm.full().T)
    S2, _ = loop.run(x0, U)  # the cached buffer, evaluated again
    assert np.array_equal(S, S2)
    with pytest.raises(ValueError, match="x0 has"):
        loop.run(np.append(x0, 0.0), U)
    with pytest.raises(ValueError, match="inputs shape"):
        loop.run(x0, U[:, :-1])


@settings(max_examples=60, deadline=None)
@given(
    t_on=st.floats(0.0, 40.0),
    rise=st.sampled_from([0.0, 0.004, 1.0, 2.7]),
    length=st.one_of(st.none(), st.sampled_from([0.0, 0.003]), st.floats(0.0, 20.0)),
    fall=st.sampled_from([0.0, 0.004, 1.0, 1.9]),
    magnitude=st.floats(0.0, 5.0),
    substeps=st.integers(1, 14),
)
def test_trapezoid_by_rows_is_the_trapezoid_bit_for_bit(
    t_on, rise, length, fall, magnitude, substeps
):
    """The sweep's row-wise trapezoid (full evaluation only on rows touching a ramp) gives the
    whole-array formula's bits, signed zeros included."""
    from tiago_ftc.config.scenario import MagnitudeProfile
    from tiago_ftc.sim.scenario import _trapezoid, _trapezoid_rows, stage_times

    p = MagnitudeProfile.model_validate(
        {
            "kind": "trapezoid",
            "magnitude": magnitude,
            "t_on": t_on,
            "rise": rise,
            "t_off": None if length is None else t_on + rise + length,
            "fall": fall,
        }
    )
    ts = stage_times(np.arange(4000) * 0.01, 0.01, substeps)
    a, b = _trapezoid(p, ts, 9.8), _trapezoid_rows(p, ts, 9.8)
    assert np.array_equal(a.view(np.int64), b.view(np.int64))


@pytest.mark.parametrize("scenario", ["mass-on-top", "time-varying-force-hw"])
def test_vm_and_generated_c_give_the_same_bits(robot_cfg, synth_cfg, designs, scenario):
    """A batch may run a loop on CasADi's VM instead of compiling it (backend auto): the two
    give the same log bit for bit, the servo chain (quantiser, clipping, friction) included; so
    does the hybrid backend (the VM calling the plant as generated C)."""
    from tiago_ftc.pipeline.compile_cache import compile_loop, spec_plant
    from tiago_ftc.sim.closed_loop import build_closed_loop
    from tiago_ftc.sim.run import loop_spec

    scen = load_scenario(scenario).model_copy(update={"duration": 2.0})
    spec = loop_spec(robot_cfg, synth_cfg, scen, load_controller("complete-pio"), designs)
    vm = build_closed_loop(spec)
    cc = build_closed_loop(spec, compiler=compile_loop)
    hy = build_closed_loop(spec, plant_compiler=spec_plant)
    _, U = scenario_inputs(scen, vm.layout, vm.ts, 3, None, robot_cfg)
    x0 = vm.x0([0.0, 0.0], [0.0, 0.0])
    a, b, c = vm.run(x0, U), cc.run(x0, U), hy.run(x0, U)
    assert (vm.backend, cc.backend, hy.backend) == ("vm", "compiled", "hybrid")
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert np.array_equal(a[0], c[0]) and np.array_equal(a[1], c[1])
    # the hybrid step calls the compiled plant: its VM runs only the controller's part
    ops = [str(hy.step.instruction_MX(k)) for k in range(hy.step.n_instructions())]
    assert len(ops) < 20 and any("plant_step(" in op for op in ops)


def test_auto_backend_compiles_only_loops_that_simulate_long_enough():
    """backend auto in a batch: a loop simulated for fewer than AUTO_COMPILE_SAMPLES samples in
    total runs hybrid (the VM calling the compiled plant); one simulated longer (its runs summed) is compiled; an explicit
    backend is kept."""
    import dataclasses
    from types import SimpleNamespace

    from tiago_ftc.pipeline.batch import AUTO_COMPILE_SAMPLES, _choose_backends

    @dataclasses.dataclass(frozen=True)
    class Task:
        spec: object
        scenario: object
        duration: float | None
        backend: str

    def spec(key):
        return SimpleNamespace(key=lambda: key, ts=0.01)

    long_s = AUTO_COMPILE_SAMPLES * 0.01 / 2 + 1.0  # two of these pass the threshold
    tasks = [
        Task(spec("a"), SimpleNamespace(duration=60.0), None, "auto"),
        Task(spec("b"), SimpleNamespace(duration=60.0), long_s, "auto"),
        Task(spec("b"), SimpleNamespace(duration=60.0), long_s, "auto"),
        Task(spec("c"), SimpleNamespace(duration=60.0), None, "compiled"),
    ]
    got = [t.backend for t in _choose_backends(tasks)]
    assert got == ["hybrid", "compiled", "compiled", "compiled"]


@pytest.mark.parametrize("axis", ["x", "y"])
@pytest.mark.parametrize("name", ["mass-on-top", "time-varying-force", "leaning-person"])
def test_force_inputs_equal_the_in_loop_force_bit_for_bit(name, axis):
    """The loop takes the force's base-frame components at the RK4 stage times as inputs
    (the orientation's sine and cosine once per run, not 2s+1 times per sample): they equal, bit
    for bit, what CasADi's force_vector computes from magnitude and orientation inside a loop,
    constant (Scenario I) or time-varying (Scenario II) orientation alike."""
    import casadi as ca

    from tiago_ftc.model.dynamics import force_components, force_from_components

    scen = load_scenario(name)
    lay = LoopLayout((), n_premises=2, n_rules=4, substeps=6, fault_axis=axis)
    t, inp = scenario_inputs(scen, lay, 0.01, 0)
    st_t = stage_times(t, 0.01, 6)
    mags, phis = fault_magnitude(scen.fault.magnitude, st_t), fault_angle(scen.fault, st_t)
    m, p = ca.SX.sym("m"), ca.SX.sym("p")
    in_loop = ca.Function("F", [m, p], [ca.vertcat(*force_vector(m, p, axis))]).map(mags.size)
    F_ref = np.asarray(in_loop(mags.ravel(), phis.ravel())).T.reshape(*mags.shape, 3)
    lat, vert = inp[:, lay.inputs["force_lateral"]], inp[:, lay.inputs["force_vertical"]]
    F = np.stack(np.broadcast_arrays(*force_from_components(lat, vert, axis)), axis=-1)
    assert np.array_equal(F, F_ref)  # exact, signs of zero included
    assert np.array_equal(np.signbit(F), np.signbit(F_ref))
    assert np.array_equal(inp[:, lay.inputs["force"]][:, 0], mags[:, 0])
    assert np.array_equal(inp[:, lay.inputs["phi"]][:, 0], phis[:, 0])
    # the orientation is constant under the mass, a profile in II, a table column for the lean
    assert (np.ptp(phis) == 0) == (name == "mass-on-top")
    with pytest.raises(ValueError, match="fault axis"):
        force_components(mags, phis, "z")


@pytest.mark.slow
def test_literal_controller_reproduces_the_issue_number(tmp_path):
    """complete-literal is eqs. 4.10 (per-sample integral) and 5.10 (R̄ = [B11, B22, 0, 0]ᵀ) as
    printed: the tilt load leaks into θ1 exactly as the project measured before the tilt
    direction, 3.49 deg² under the mass (docs/fidelity.md), where complete keeps θ1 at the
    thesis's level or below."""
    args = ["simulate", "--scenario", "mass-on-top", "--out", str(tmp_path), "--json"]
    got = {}
    for ctrl in ("complete-literal", "complete"):
        res = runner.invoke(app, [*args, "--controller", ctrl])
        assert res.exit_code == 0, res.output
        (run,) = json.loads(res.stdout)["runs"]
        got[ctrl] = run["mse_deg2"][0]
    assert got["complete-literal"] == pytest.approx(3.49, rel=0.01)
    assert got["complete"] <= 0.2672


def test_hybrid_plants_are_shared_only_when_the_plant_is_the_same(robot_cfg, tmp_path, monkeypatch):
    """The hybrid backend's compiled plant is shared by loops whose plant is the same: the
    sensors and latency of the hardware chain are not the plant's, the true servo and the
    sub-steps are. A background build (started before the synthesis) is what a later
    compile_plant loads, and it evaluates like the symbolic plant, bit for bit."""
    from tiago_ftc.pipeline import compile_cache as cc
    from tiago_ftc.sim.closed_loop import plant_step_function

    monkeypatch.setenv("TIAGO_FTC_CACHE", str(tmp_path))
    hw = load_scenario("mass-on-top-hw").hardware
    other_sensors = hw.model_copy(update={"latency_samples": 0, "velocity": "ideal"})
    other_servo = hw.model_copy(update={"friction_smoothing_velocity": 0.05})
    key = cc.plant_key(robot_cfg, 0.01, 14, hw)
    assert cc.plant_key(robot_cfg, 0.01, 14, other_sensors) == key
    assert cc.plant_key(robot_cfg, 0.01, 14, other_servo) != key
    assert cc.plant_key(robot_cfg, 0.01, 12, hw) != key
    assert cc.plant_key(robot_cfg, 0.01, 14, None) != key
    # a chain without a servo model has the plain plant
    no_servo = hw.model_copy(update={"actuator": None})
    assert cc.plant_key(robot_cfg, 0.01, 14, no_servo) == cc.plant_key(robot_cfg, 0.01, 14, None)

    fn = plant_step_function(robot_cfg, 0.01, 6)
    assert cc.start_plant_build(fn) is True
    assert cc.start_plant_build(fn) is False  # already building
    ext = cc.compile_plant(fn)  # waits for the background build
    assert len(list(tmp_path.glob("plant_step_*.so"))) == 1 and not cc._PENDING
    assert cc.start_plant_build(fn) is False  # cached
    rng = np.random.default_rng(4)
    args = [rng.normal(size=(fn.size1_in(i), 1)) for i in range(fn.n_in())]
    for a, b in zip(fn(*args), ext(*args), strict=True):
        assert np.array_equal(np.asarray(a), np.asarray(b))


@pytest.mark.parametrize("servo", [False, True])
def test_plant_library_is_one_substep_long_and_gives_the_unrolled_bits(robot_cfg, servo):
    """The hybrid backend's plant calls one RK4 sub-step ``substeps`` times: the same bits as
    the unrolled RK4 inside the VM and compiled loops (random states, drives, forces and
    mismatches), with C of one sub-step (gcc's time on the servo plant was 2 s of a cold run)."""
    import casadi as ca

    from tiago_ftc.model.dynamics import HeadDynamics
    from tiago_ftc.pipeline.compile_cache import _plant_source
    from tiago_ftc.sim.blocks import servo_torque
    from tiago_ftc.sim.closed_loop import plant_step_function

    hw = load_scenario("mass-on-top-hw").hardware if servo else None
    ns = 14 if servo else 6
    model = HeadDynamics.from_config(robot_cfg)
    fw, ft = derive_plant(model.chain)
    q, qd = ca.SX.sym("q", 2), ca.SX.sym("qd", 2)
    drive = ca.SX.sym("drive", 3 if servo else 2)
    if servo:
        torque = servo_torque(hw)

        def tau(qq, vv):
            return torque(drive[0:2], vv, ca.fabs(model.fn.gravity(qq)), drive[2])
    else:
        tau = drive
    lat, vert = ca.SX.sym("fl", 2 * ns + 1), ca.SX.sym("fv", 2 * ns + 1)
    p = ca.SX.sym("p", 3)
    qn, qdn = plant_rk4(fw, ft, model.chain.fault_axis, q, qd, tau, lat, vert, p, 0.01, ns)
    unrolled = ca.Function("u", [q, qd, drive, lat, vert, p], [qn, qdn])
    folded = plant_step_function(robot_cfg, 0.01, ns, hw)
    rng = np.random.default_rng(7)
    for _ in range(50):
        args = [
            rng.uniform(-1, 1, 2),
            rng.uniform(-3, 3, 2),
            np.r_[rng.uniform(-2, 2, 2), rng.uniform(0.5, 1.5)] if servo else rng.uniform(-3, 3, 2),
            rng.uniform(-6, 6, 2 * ns + 1),
            rng.uniform(-6, 6, 2 * ns + 1),
            rng.uniform(-0.2, 0.2, 3),
        ]
        for a, b in zip(unrolled(*args), folded(*args), strict=True):
            assert np.array_equal(np.asarray(a), np.asarray(b))
    one = plant_step_function(robot_cfg, 0.01, 1, hw)
    lines = len(_plant_source(folded).splitlines())
    assert lines < 1.2 * len(_plant_source(one).splitlines())


def test_background_plant_builds_are_cancelled_cleanly(robot_cfg, tmp_path, monkeypatch):
    """A batch that fails (or is interrupted) before it needs its background plant builds stops
    them: no compiler left running, no library half-installed in the cache."""
    from tiago_ftc.pipeline import compile_cache as cc
    from tiago_ftc.sim.closed_loop import plant_step_function

    monkeypatch.setenv("TIAGO_FTC_CACHE", str(tmp_path))
    assert cc.start_plant_build(plant_step_function(robot_cfg, 0.01, 5))
    procs = [b._proc for b in cc._PENDING.values()]
    assert cc.cancel_plant_builds() == 1 and not cc._PENDING
    assert all(p.poll() is not None for p in procs)
    assert not list(tmp_path.glob("*.so*"))


def _variant(name: str, **changes) -> ScenarioConfig:
    data = load_scenario(name).model_dump()
    for path, value in changes.items():
        node = data
        *head, last = path.split(".")
        for k in head:
            node = node[k]
        node[last] = value
    return ScenarioConfig.model_validate(data)


@pytest.mark.parametrize("axis", ["x", "y"])
@pytest.mark.parametrize("actuator", [False, True])
@pytest.mark.parametrize("mix", ["one-lean", "mixed"])
def test_batch_inputs_by_parts_expand_to_each_runs_inputs(axis, actuator, mix):
    """A batch passes its inputs by parts (shared reference, per-run signals, constants and a
    recipe): expanded they are scenario_inputs of each run, bit for bit, whether the runs
    share a reference and a constant lean (the sweep's case) or not."""
    from types import SimpleNamespace

    from tiago_ftc.sim.batch import batch_inputs
    from tiago_ftc.sim.recipe import SHARED

    s = 6
    runs = [
        _variant(
            "time-varying-force",
            **{
                "duration": 4.0,
                "fault.orientation.amplitude_deg": 0.0,
                "fault.orientation.phi_deg": 30.0,
                "noise.sigma": [1e-2, 1e-3, 2e-3],
            },
        ),
        _variant(
            "mass-on-top",
            **{
                "duration": 4.0,
                "substeps": s,
                "fault.magnitude.t_on": 1.5,
                "fault.magnitude.rise": 0.5,
                "fault.orientation.phi_deg": -50.0,
                "mismatch.m2": 0.1,
                "noise.sigma": [0.0, 5e-4, 0.0],
            },
        ),
        _variant("no-fault", **{"duration": 4.0, "substeps": s, "noise.seed": 7}),
    ]
    if mix == "mixed":  # a varying lean and another reference
        runs += [
            _variant("time-varying-force", duration=4.0),
            _variant("step", duration=4.0),
            _variant("leaning-person", duration=4.0),  # a table, its own lean column
        ]
    layout = LoopLayout(
        (),
        n_premises=2,
        n_rules=4,
        substeps=s,
        with_actuator=actuator,
        fault_axis=axis,
    )
    loop = SimpleNamespace(layout=layout, ts=0.01)
    seeds = list(range(3, 3 + len(runs)))
    parts = batch_inputs(loop, runs, robot=None, seeds=seeds)
    U = parts.expand()
    for r, (sc, seed) in enumerate(zip(runs, seeds, strict=True)):
        t, expected = scenario_inputs(sc, layout, 0.01, seed, robot=None)
        assert np.array_equal(parts.t, t)
        assert np.array_equal(U[r], expected, equal_nan=True), sc.name
        assert np.array_equal(np.signbit(U[r]), np.signbit(expected))  # −0.0 too
    with pytest.raises(ValueError, match="shorter than one sample"):
        batch_inputs(loop, [_variant("no-fault", duration=0.004, substeps=s)], robot=None)
    shared = parts.recipe[:, 0] == SHARED
    if mix == "one-lean":  # the reference once, 2s+1 magnitudes and 3 draws per run and sample
        assert shared.sum() == 4 and parts.per_sample.shape[2] == 2 * s + 1 + 3
    else:
        assert not shared.any()


def test_simulate_writes_the_same_mcap_as_a_hardware_run(tmp_path):
    """``simulate --mcap``: each run also as ROS 2 messages beside its trace, one message per
    sample on every topic the trace has, the true fault torques included."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    from tiago_ftc.pipeline.mcap_log import TOPICS

    res = runner.invoke(
        app,
        ["simulate", "--scenario", "mass-on-top", "--controller", "complete-pio",
         "--duration", "2", "--out", str(tmp_path), "--mcap", "--json"],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    run = json.loads(res.stdout)["runs"][0]
    trace = read_trace(run["csv"])
    counts: dict = {}
    with open(run["mcap"], "rb") as f:
        for schema, channel, _, msg in make_reader(
            f, decoder_factories=[DecoderFactory()]
        ).iter_decoded_messages():
            counts[(channel.topic, schema.name)] = counts.get((channel.topic, schema.name), 0) + 1
            if channel.topic == "/ftc/fault_true":
                last_f = list(msg.data)
    expected = {
        t: s for t, s in TOPICS.items() if t not in ("/ftc/cycle_time", "/ftc/goal_current")
    }
    assert {(t, s): len(trace) for t, s in expected.items()} == counts
    assert last_f == pytest.approx(trace[["f1", "f2"]].iloc[-1].to_list())


def test_simulate_fits_a_scenarios_reference_to_the_limits(tmp_path):
    """``simulate --fit-to-limits 0.8``: the run is named ``<scenario>-fit0.8`` and its reference
    reaches at most 80 % of each joint's position limit; a fraction outside (0, 1] exits 2
    naming the option."""
    import json

    from typer.testing import CliRunner

    from tiago_ftc.cli.app import app
    from tiago_ftc.pipeline.run_store import read_trace

    args = ["simulate", "--scenario", "mass-on-top", "--controller", "pid", "--duration", "20",
            "--out", str(tmp_path)]  # fmt: skip
    res = CliRunner().invoke(app, [*args, "--fit-to-limits", "0.8", "--json"])
    assert res.exit_code == 0, res.output
    (run,) = json.loads(res.stdout)["runs"]
    assert run["scenario"] == "mass-on-top-fit0.8"
    d = read_trace(run["csv"])
    assert np.rad2deg(d.theta1_des.abs().max()) <= 0.8 * 75.0 + 1e-9
    assert np.rad2deg(d.theta2_des.max()) <= 0.8 * 45.0 + 1e-9
    bad = CliRunner().invoke(app, [*args, "--fit-to-limits", "1.5"])
    assert bad.exit_code == 2 and "--fit-to-limits" in bad.output


def test_a_controller_reset_at_the_heads_pose_is_not_kicked(designs, robot_cfg, synth_cfg):
    """``hardware run`` starts its controller where the servos report the head
    (``Controller.reset_at``): the observer's state is the block's ``initial`` at that pose,
    and at rest there its fault estimates are those of a head at rest at 0 — not the kick of
    an observer that believes the head is at 0 (at 0 both are the thesis's reset state)."""
    from tiago_ftc.control.controller import Controller

    ctrl = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot_cfg, designs=designs, psi=synth_cfg.psi_value
    )
    ctrl.reset_at(np.zeros(2))
    assert np.array_equal(ctrl.state, np.zeros(ctrl.n_state))

    def estimates(y, ref):  # f̂ over the first three samples at rest
        return np.array([ctrl.step(y, ref)[1] for _ in range(3)])

    at_zero = estimates(np.zeros(3), np.zeros(4))
    q = np.array([0.6, -0.4])
    ref = np.r_[q, 0.0, 0.0]
    ctrl.reset()
    kicked = estimates(np.r_[0.0, q], ref)
    ctrl.reset_at(q)
    f_hat = estimates(np.r_[0.0, q], ref)
    assert np.abs(kicked).max() > 1.0  # N·m (7.7 on the pan): the observer's error as a fault
    # at rest at q with gravity compensated there is no fault to see, as at 0
    assert np.abs(f_hat - at_zero).max() < 1e-9
