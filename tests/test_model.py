"""Dynamics: closed forms, Pinocchio cross-check, energy, passivity, fault torques."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

from tests.conftest import TOL_EXACT, box_samples
from tiago_ftc.model.chain import dh_transform
from tiago_ftc.model.dynamics import force_vector

I1 = np.diag([0.001192, 0.001402, 0.000889])
I2 = np.diag([0.004620, 0.004861, 0.003132])
m2, L, g = 0.661, 0.098, 9.8


def closed_form_M11(th2):
    return I1[2, 2] + I2[0, 0] * np.cos(th2) ** 2 + (I2[1, 1] + m2 * L**2) * np.sin(th2) ** 2


def test_closed_forms_of_spec(dyn):
    for th2 in np.linspace(-np.pi / 3, np.pi / 4, 11):
        M = dyn.mass_matrix([0.3, th2])
        assert M[0, 0] == pytest.approx(closed_form_M11(th2), abs=TOL_EXACT)
        assert abs(M[0, 1]) < TOL_EXACT and abs(M[1, 0]) < TOL_EXACT
        assert M[1, 1] == pytest.approx(I2[2, 2] + m2 * L**2, abs=TOL_EXACT)
        assert dyn.gravity([0.3, th2])[1] == pytest.approx(-m2 * g * L * np.sin(th2), abs=TOL_EXACT)
    assert dyn.mass_matrix([0, 0])[0, 0] == pytest.approx(0.005509, abs=1e-6)
    assert dyn.mass_matrix([0, np.pi / 4])[0, 0] == pytest.approx(0.008804, abs=1e-6)
    assert dyn.mass_matrix([0, -np.pi / 3])[0, 0] == pytest.approx(0.010451, abs=1e-6)
    assert dyn.mass_matrix([0, 0])[1, 1] == pytest.approx(0.009480, abs=1e-6)
    assert dyn.gravity([0, np.pi / 4])[1] == pytest.approx(-0.4489, abs=1e-4)


def test_bias_matches_corrected_coriolis_terms(dyn):
    """θ̈1 = (τ1 + 2 C21 θ̇1 θ̇2)/M11 and θ̈2 = (τ2 − C21 θ̇1² − G2)/M22 (docs/model.md)."""
    rng = np.random.default_rng(3)
    k = I2[1, 1] - I2[0, 0] + m2 * L**2
    for _ in range(50):
        q = rng.uniform([-1.3, -1.0], [1.3, 0.78])
        qd = rng.uniform(-3, 3, 2)
        tau = rng.uniform(-3, 3, 2)
        C21 = -0.5 * np.sin(2 * q[1]) * k
        M11, M22 = closed_form_M11(q[1]), I2[2, 2] + m2 * L**2
        G2 = -m2 * g * L * np.sin(q[1])
        expect = [(tau[0] + 2 * C21 * qd[0] * qd[1]) / M11, (tau[1] - C21 * qd[0] ** 2 - G2) / M22]
        np.testing.assert_allclose(dyn.forward_dynamics(q, qd, tau), expect, rtol=1e-10, atol=1e-10)


def _pinocchio_model(chain):
    model = pin.Model()
    parent = 0
    for i in range(chain.n):
        T = dh_transform(chain.alpha[i], chain.a[i], chain.d[i], chain.offset[i])
        jid = model.addJoint(parent, pin.JointModelRZ(), pin.SE3(T[:3, :3], T[:3, 3]), f"j{i}")
        model.appendBodyToJoint(
            jid, pin.Inertia(chain.mass[i], chain.com[i], chain.inertia[i]), pin.SE3.Identity()
        )
        parent = jid
    model.gravity = pin.Motion(np.concatenate([chain.gravity, np.zeros(3)]))
    return model


def test_inverse_dynamics_matches_pinocchio(dyn):
    model = _pinocchio_model(dyn.chain)
    data = model.createData()
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(250):
        q = rng.uniform(-np.pi, np.pi, 2)
        qd = rng.uniform(-5, 5, 2)
        qdd = rng.uniform(-50, 50, 2)
        ref = pin.rnea(model, data, q, qd, qdd)
        worst = max(worst, np.abs(dyn.inverse_dynamics(q, qd, qdd) - ref).max())
    assert worst <= 1e-10, worst


def test_mass_matrix_spd_over_box(dyn):
    for x in box_samples(dyn, 300, 1):
        M = dyn.mass_matrix(x[2:])
        np.testing.assert_allclose(M, M.T, atol=1e-15)
        assert np.linalg.eigvalsh(M).min() > 0


def test_skew_symmetry_of_mdot_minus_2c(dyn):
    rng = np.random.default_rng(11)
    h = 1e-6
    for _ in range(50):
        q, qd = rng.uniform(-1, 1, 2), rng.uniform(-3, 3, 2)
        Mdot = (dyn.mass_matrix(q + h * qd) - dyn.mass_matrix(q - h * qd)) / (2 * h)
        C = dyn.coriolis_matrix(q, qd)
        S = Mdot - 2 * C
        assert np.abs(S + S.T).max() < 1e-8
        np.testing.assert_allclose(C @ qd, dyn.bias(q, qd), atol=TOL_EXACT)


def test_energy_conserved_in_passive_motion(dyn):
    x0 = np.array([0.4, 0.2, 1.2, 0.5])  # q1, q2, qd1, qd2

    def rhs(_t, s):
        return np.concatenate([s[2:], dyn.forward_dynamics(s[:2], s[2:], np.zeros(2))])

    sol = solve_ivp(
        rhs,
        (0, 10),
        x0,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
        dense_output=False,
        t_eval=np.linspace(0, 10, 201),
    )
    E = np.array([dyn.energy(s[:2], s[2:]) for s in sol.y.T])
    drift = np.abs(E - E[0]).max() / abs(E[0])
    assert abs(E[0]) > 0.1
    assert drift <= 1e-8, drift


def test_fault_torques_mass_on_top(dyn):
    """A weight m·g straight down at COG2 loads only the tilt joint with m g L sin θ2."""
    for th1, th2 in [(0.0, 0.5), (0.7, -0.9), (-1.1, 0.3)]:
        f = dyn.fault_torques_polar([th1, th2], 0.5 * g, 0.0)
        assert f[0] == pytest.approx(0.0, abs=TOL_EXACT)
        assert f[1] == pytest.approx(0.5 * g * L * np.sin(th2), abs=TOL_EXACT)


def test_fault_torques_are_virtual_work(dyn):
    """Jᵀ F equals the finite-difference derivative of F·p(q) (independent of the Jacobian)."""
    rng = np.random.default_rng(5)
    for _ in range(20):
        q = rng.uniform(-1, 1, 2)
        F = np.array(force_vector(3.0, rng.uniform(-1, 1), "x"))
        fd = np.zeros(2)
        for j in range(2):
            e = np.zeros(2)
            e[j] = 1e-6
            fd[j] = (F @ dyn.cog_position(q + e) - F @ dyn.cog_position(q - e)) / 2e-6
        np.testing.assert_allclose(dyn.fault_torques(q, F), fd, atol=1e-8)
    assert np.linalg.norm(dyn.cog_position([0.0, 0.0]) - [0, 0, L]) < TOL_EXACT


def test_force_orientation_convention():
    np.testing.assert_allclose(force_vector(2.0, 0.0), [0, 0, -2.0])
    np.testing.assert_allclose(force_vector(2.0, np.pi / 2), [0, 2.0, 0], atol=1e-15)
    np.testing.assert_allclose(force_vector(2.0, np.pi / 2, "y"), [-2.0, 0, 0], atol=1e-15)
    with pytest.raises(ValueError):
        force_vector(1.0, 0.0, "z")


def test_api_shapes_and_bad_shapes(dyn):
    assert dyn.inverse_dynamics([0, 0], [0, 0], [0, 0]).shape == (2,)
    assert dyn.mass_matrix([0, 0]).shape == (2, 2)
    assert dyn.cog_position([0, 0]).shape == (3,)
    assert dyn.fault_torques([0, 0], [0, 0, -1]).shape == (2,)
    with pytest.raises(ValueError, match="shape"):
        dyn.mass_matrix([0, 0, 0])


def test_another_pan_tilt_unit_is_a_yaml_change(robot_cfg):
    """Changing parameters in the config changes the derived model accordingly (no new code)."""
    from tiago_ftc.model.dynamics import HeadDynamics

    data = robot_cfg.model_dump()
    data["joints"][1]["link"]["mass"] = 1.0
    data["joints"][1]["link"]["com"] = (0.05, 0.0, 0.0)
    other = HeadDynamics.from_config(type(robot_cfg).model_validate(data))
    assert other.mass_matrix([0, 0])[1, 1] == pytest.approx(I2[2, 2] + 1.0 * 0.05**2, abs=TOL_EXACT)


def test_a_robots_dynamics_are_derived_once_per_content(robot_cfg):
    """`HeadDynamics.from_config` derives a robot once per process: an equal config (another
    object) gets the same model and plant functions, a changed one its own (configs are
    frozen: one cannot change under its model)."""
    from tiago_ftc.model.dynamics import HeadDynamics

    a = HeadDynamics.from_config(robot_cfg)
    same = HeadDynamics.from_config(type(robot_cfg).model_validate(robot_cfg.model_dump()))
    assert same is a and same.plant is a.plant
    data = robot_cfg.model_dump()
    data["joints"][1]["link"]["mass"] *= 1.5
    changed = type(robot_cfg).model_validate(data)
    other = HeadDynamics.from_config(changed)
    assert other is not a
    assert other.mass_matrix([0, 0])[1, 1] > a.mass_matrix([0, 0])[1, 1]
    with pytest.raises(ValueError, match="frozen"):
        changed.joints[1].link.mass = 2.0


def test_the_per_process_models_are_bounded(robot_cfg):
    """A sweep over many robots keeps only the latest models (the oldest one leaves first)."""
    from tiago_ftc.model import dynamics

    first = dynamics.HeadDynamics.from_config(robot_cfg)
    for k in range(dynamics._MAX_MODELS + 2):
        data = robot_cfg.model_dump()
        data["joints"][1]["link"]["mass"] *= 1.0 + 0.01 * (k + 1)
        dynamics.HeadDynamics.from_config(type(robot_cfg).model_validate(data))
    assert len(dynamics._MODELS) == dynamics._MAX_MODELS
    assert dynamics.HeadDynamics.from_config(robot_cfg) is not first  # derived again
