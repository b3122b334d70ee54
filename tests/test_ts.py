"""TS model: exactness (hypothesis), memberships, bounds, ZOH, augmentation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.linalg import expm
from scipy.signal import cont2discrete

from tests.conftest import TOL_EXACT
from tiago_ftc.takagi_sugeno.augment import augment_pdc, pi_observer_model, ruio_fault_directions
from tiago_ftc.takagi_sugeno.model import embedding_error, zoh
from tiago_ftc.takagi_sugeno.premises import memberships

deg = np.deg2rad
box = st.tuples(
    st.floats(-3, 3), st.floats(-3, 3), st.floats(deg(-75), deg(75)), st.floats(deg(-60), deg(45))
)
torque = st.tuples(st.floats(-3, 3), st.floats(-3, 3))


@settings(max_examples=300, deadline=None)
@given(x=box, u=torque)
def test_exact_premises_reproduce_vector_field(ts_exact, x, u):
    x, u = np.array(x), np.array(u)
    A, B = ts_exact.blend(ts_exact.memberships(x))
    lhs = A @ x + B @ u
    rhs = ts_exact.vector_field(x, u) - ts_exact.gravity_term(x)
    assert np.linalg.norm(lhs - rhs) <= TOL_EXACT * max(1.0, np.linalg.norm(rhs))


@settings(max_examples=300, deadline=None)
@given(x=box)
def test_memberships_convex_and_reproduce_premises(ts_exact, x):
    x = np.array(x)
    z = ts_exact.premise_values(x)
    h = ts_exact.memberships(x)
    assert h.shape == (4,)
    assert np.all(h >= 0)
    assert h.sum() == pytest.approx(1.0, abs=1e-14)
    corners = np.array(
        [
            [ts_exact.lower[j] if b == 0 else ts_exact.upper[j] for j, b in enumerate(r)]
            for r in ((0, 0), (0, 1), (1, 0), (1, 1))
        ]
    )
    np.testing.assert_allclose(h @ corners, z, rtol=1e-12, atol=1e-15)


def test_memberships_clip_outside_bounds():
    h = memberships(np.array([5.0, -5.0]), np.array([0.0, -1.0]), np.array([1.0, 1.0]))
    np.testing.assert_allclose(h, [0, 0, 1, 0])


def test_premise_bounds_match_closed_forms(ts_exact, ts_thesis):
    k = 0.004861 - 0.004620 + 0.661 * 0.098**2
    amp = 0.5 * k * 3.0  # max |sin 2θ2| = 1 inside [−60°, 45°]
    z1, z2 = ts_thesis.premises
    assert z1.lower == pytest.approx(0.005509, abs=1e-6)
    assert z1.upper == pytest.approx(0.010451, abs=1e-6)
    assert z2.upper == pytest.approx(amp, rel=1e-9) and z2.lower == pytest.approx(-amp, rel=1e-9)
    assert z2.upper == pytest.approx(0.009884, abs=1e-6)
    zeta1 = ts_exact.premises[0]
    assert zeta1.lower == pytest.approx(1 / z1.upper, rel=1e-9)
    assert zeta1.upper == pytest.approx(1 / z1.lower, rel=1e-9)


def test_thesis_premises_embedding_error_is_measured(ts_thesis, ts_exact):
    e = embedding_error(ts_thesis, 400)
    exact = embedding_error(ts_exact, 400)
    assert exact["max_rel"] < 1e-12
    # The linear-in-M11 blend of 1/M11 is not exact: a few percent, not zero.
    assert 1e-3 < e["max_rel"] < 0.5


def test_zoh_matches_expm_integral_and_scipy(ts_exact):
    A, B = ts_exact.A[1], ts_exact.B[1]
    Ad, Bd = zoh(A, B, 0.01)
    np.testing.assert_allclose(Ad, expm(A * 0.01), atol=1e-14)
    # Bd = ∫_0^Ts e^{Aτ} dτ B, by integrating the matrix ODE
    sol = solve_ivp(
        lambda t, y: (expm(A * t) @ B).ravel(), (0, 0.01), np.zeros(8), rtol=1e-12, atol=1e-14
    )
    np.testing.assert_allclose(Bd, sol.y[:, -1].reshape(4, 2), atol=1e-12)
    ref = cont2discrete((A, B, np.eye(4), np.zeros((4, 2))), 0.01, method="zoh")
    np.testing.assert_allclose(Ad, ref[0], atol=1e-13)
    np.testing.assert_allclose(Bd, ref[1], atol=1e-13)


def test_blend_of_discretised_vertices_error_is_small_but_nonzero(ts_exact):
    """Σ h_i zoh(A_i) is not zoh(Σ h_i A_i); quantify the one-step difference."""
    rng = np.random.default_rng(2)
    worst = 0.0
    for _ in range(200):
        h = rng.dirichlet(np.ones(4))
        Ab, Bb = ts_exact.blend(h)
        Ad_exact, Bd_exact = zoh(Ab, Bb, 0.01)
        Ad_bl, Bd_bl = ts_exact.blend(h, discrete=True)
        x = rng.uniform(-1, 1, 4)
        u = rng.uniform(-1, 1, 2)
        step = np.linalg.norm(Ad_exact @ x + Bd_exact @ u - x)
        err = np.linalg.norm((Ad_exact - Ad_bl) @ x + (Bd_exact - Bd_bl) @ u)
        worst = max(worst, err / step)
    # Relative to the state increment of one 10 ms step: below 1 %, but not zero.
    assert 1e-8 < worst < 1e-2, worst


def test_augmented_models(ts_exact):
    aug = augment_pdc(ts_exact, 100.0, integral=True)
    assert aug.A.shape == (4, 8, 8) and aug.B.shape == (8, 2)
    np.testing.assert_allclose(aug.B[6:], np.eye(2))
    np.testing.assert_allclose(aug.A[0][:2, 4:6], np.eye(2))  # x_I integrates θ
    np.testing.assert_allclose(aug.A[2][2:6, 6:], ts_exact.Bd[2])
    aug6 = augment_pdc(ts_exact, 50.0, integral=False)
    assert aug6.A.shape == (4, 6, 6)
    np.testing.assert_allclose(aug6.A[0][4:, 4:], 0.5 * np.eye(2))
    with pytest.raises(ValueError):
        augment_pdc(ts_exact, 300.0)
    R_bar, R_rules = ruio_fault_directions(ts_exact)
    assert R_bar.shape == (4, 1) and R_rules.shape == (4, 4, 1)
    assert R_bar[0, 0] == pytest.approx(ts_exact.Bd[:, 0, 0].mean())
    A_a, B_a, C_a = pi_observer_model(ts_exact)
    assert A_a.shape == (4, 6, 6) and C_a.shape == (3, 6)
    # (A_a, C_a) is observable although θ̇1 is not measured (docs/synthesis.md).
    for Ai in A_a:
        O = np.vstack([C_a @ np.linalg.matrix_power(Ai, k) for k in range(6)])
        assert np.linalg.matrix_rank(O) == 6
