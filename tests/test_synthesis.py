"""LMI synthesis: DARE cross-check, region properties, verification, infeasibility."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml
from scipy.linalg import solve_discrete_are
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import default_config_path
from tiago_ftc.config.models import DiskRegion, Region, SolverOptions
from tiago_ftc.errors import InfeasibleError
from tiago_ftc.synthesis.observers import ruio_existence, synthesize_pio
from tiago_ftc.synthesis.pdc import lqr_lmi_gain, pdc_scaling, synthesize_pdc, verify_pdc_gains
from tiago_ftc.synthesis.stage import synthesize
from tiago_ftc.takagi_sugeno.augment import augment_pdc, pi_observer_model, ruio_fault_directions

TIGHT = SolverOptions(
    eps=1e-10, options={"tol_gap_abs": 1e-11, "tol_gap_rel": 1e-11, "tol_feas": 1e-11}
)


@pytest.fixture(scope="module")
def result(robot_cfg, synth_cfg):
    return synthesize(robot_cfg, synth_cfg)


def _dare_gain(A, B, Q, R):
    P = solve_discrete_are(A, B, Q, R)
    return np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A), P


def test_lmi_lqr_equals_dare_on_a_tiago_vertex(ts_exact, synth_cfg):
    """Single vertex, no region, trace objective → the DARE gain (SPEC §5.4)."""
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, integral=False)
    S, S_u = pdc_scaling(synth_cfg.weights, integral=False)
    A = np.diag(1 / S) @ aug.A[3] @ np.diag(S)
    B = np.diag(1 / S) @ aug.B @ np.diag(S_u)
    Q, R = np.eye(6), np.eye(2)
    K, P = lqr_lmi_gain(A, B, Q, R, TIGHT)
    Kd, Pd = _dare_gain(A, B, Q, R)
    assert np.abs(K - Kd).max() / np.abs(Kd).max() <= 1e-4
    assert np.abs(P - Pd).max() / np.abs(Pd).max() <= 1e-6


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_lmi_lqr_equals_dare_on_random_systems(seed):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(4, 4)) * 0.6
    B = rng.normal(size=(4, 2))
    Q = np.diag(rng.uniform(0.5, 2, 4))
    R = np.diag(rng.uniform(0.5, 2, 2))
    K, _ = lqr_lmi_gain(A, B, Q, R, TIGHT)
    Kd, _ = _dare_gain(A, B, Q, R)
    assert np.abs(K - Kd).max() / np.abs(Kd).max() <= 1e-4


def test_every_design_verified_with_poles_in_regions(result, synth_cfg):
    a, b = synth_cfg.region.alpha, synth_cfg.region.beta
    assert set(result.controllers) == {
        "stable",
        "identity-lqr",
        "bryson",
        "weighted-bryson",
        "no-integral",
    }
    for name, d in result.controllers.items():
        assert d.verification.verified, name
        assert d.verification.min_margin >= synth_cfg.solver.eps / 2
        assert b < d.poles.real.min() and d.poles.real.max() < a, name
        assert d.max_pole_modulus < 1.0
    r = result.ruio
    assert r.verification.verified
    assert np.abs(r.poles - r.region.sigma).max() < r.region.r
    assert r.decoupling_residual <= 1e-9
    np.testing.assert_allclose(r.T @ r.R, 0, atol=1e-12)
    p = result.pio
    assert p.verification.verified
    assert np.abs(p.poles - p.region.sigma).max() < p.region.r


def test_ruio_matrices_are_consistent(result):
    """N_i = T A_i − K_i C, G_i = T B_i, L_i = K_i − N_i E (eq. 5.4)."""
    r, m = result.ruio, result.ts_model
    for i in range(m.n_rules):
        np.testing.assert_allclose(r.N[i], r.T @ m.Ad[i] - r.K[i] @ m.C, atol=1e-12)
        np.testing.assert_allclose(r.G[i], r.T @ m.Bd[i], atol=1e-12)
        np.testing.assert_allclose(r.L[i], r.K[i] - r.N[i] @ r.E, atol=1e-12)
    ex = ruio_existence(m.Ad, m.C, r.R)
    assert ex["exists"] and ex["rank_CR"] == ex["rank_R"] == 1


def test_rule_dependent_directions_cannot_be_decoupled(ts_exact):
    """C e1 = 0 forces T e1 = e1 while the R_i differ in their first entry (SPEC §6)."""
    _, R_rules = ruio_fault_directions(ts_exact)
    D = np.hstack(list(R_rules))  # (4, n_rules)
    assert np.linalg.matrix_rank(D) == 2
    ex = ruio_existence(ts_exact.Ad, ts_exact.C, D)
    assert not ex["decouplable"]


def test_random_memberships_blended_loop_in_strip_and_lyapunov(result, synth_cfg):
    """Σ h_i(Ã_i − B̃ K_i) has poles in the strip and ΔV < 0 with the synthesised Y (1,000 h)."""
    from tiago_ftc.synthesis.pdc import pdc_scaling as scaling

    rng = np.random.default_rng(0)
    a, b = synth_cfg.region.alpha, synth_cfg.region.beta
    for name, d in result.controllers.items():
        aug = augment_pdc(result.ts_model, synth_cfg.psi_value, d.integral)
        S, _ = scaling(synth_cfg.weights, d.integral)
        P_s = np.linalg.inv(d.Y)
        P = np.diag(1 / S) @ P_s @ np.diag(1 / S)  # physical coordinates
        for h in rng.dirichlet(np.ones(4), size=1000 if name == "weighted-bryson" else 200):
            Acl = np.tensordot(h, aug.A - aug.B[None] @ d.K, axes=1)
            lam = np.linalg.eigvals(Acl)
            assert b < lam.real.min() and lam.real.max() < a, name
            assert np.linalg.eigvalsh(Acl.T @ P @ Acl - P).max() < 0, name


def test_verifier_rejects_perturbed_gain(result, synth_cfg):
    d = result.controllers["weighted-bryson"]
    v = synth_cfg.variants["weighted-bryson"]
    aug = augment_pdc(result.ts_model, synth_cfg.psi_value, True)
    names = result.ts_model.names
    ok = verify_pdc_gains(
        aug,
        d.K,
        d.Y,
        d.gamma,
        v,
        synth_cfg.weights,
        synth_cfg.region,
        synth_cfg.solver.eps,
        names,
        d.cost_scale,
    )
    assert ok.verified
    K_bad = d.K.copy()
    K_bad[0] *= 1.02
    bad = verify_pdc_gains(
        aug,
        K_bad,
        d.Y,
        d.gamma,
        v,
        synth_cfg.weights,
        synth_cfg.region,
        synth_cfg.solver.eps,
        names,
        d.cost_scale,
    )
    assert not bad.verified
    assert bad.failing_groups


def test_narrow_strip_is_infeasible(ts_exact, synth_cfg):
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, True)
    with pytest.raises(InfeasibleError) as exc:
        synthesize_pdc(
            "weighted-bryson",
            aug,
            synth_cfg.variants["weighted-bryson"],
            synth_cfg.weights,
            Region(alpha=0.901, beta=0.9),
            synth_cfg.solver,
            ts_exact.names,
        )
    assert exc.value.group in {"strip-lower", "strip-upper", "lqr"}


def test_too_small_observer_disk_is_infeasible(ts_exact, synth_cfg):
    A_a, B_a, C_a = pi_observer_model(ts_exact)
    with pytest.raises(InfeasibleError) as exc:
        synthesize_pio(
            A_a, B_a, C_a, DiskRegion(sigma=0.05, r=0.02), synth_cfg.solver, ts_exact.names
        )
    assert exc.value.group == "disk"


def test_cli_infeasible_exits_3_and_writes_nothing(tmp_path):
    d = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    d["region"] = {"alpha": 0.901, "beta": 0.9}
    d["variants"] = {"weighted-bryson": {"tuning": "weighted-bryson"}}
    cfg = tmp_path / "narrow.yaml"
    cfg.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["synthesize", "--config", str(cfg), "--out", str(out), "--json"])
    assert res.exit_code == 3, res.output
    assert "strip" in res.output
    assert not out.exists()


def test_cli_synthesize_json_and_cache(tmp_path):
    runner = CliRunner()
    res = runner.invoke(app, ["synthesize", "--out", str(tmp_path), "--json"])
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert js["cached"] is False
    for name, c in js["controllers"].items():
        assert c["verified"] and c["status"] in ("optimal", "optimal_inaccurate"), name
        assert 0.9 < c["pole_real_range"][0] <= c["pole_real_range"][1] < 0.993
    assert js["observers"]["ruio-tilt"]["decoupling_residual"] <= 1e-9
    d = tmp_path / "synthesis" / js["hash"]
    for f in (
        "summary.json",
        "pdc_weighted-bryson.npz",
        "ruio-tilt.npz",
        "ruio-literal.npz",
        "pio.npz",
        "pole_map.png",
    ):
        assert (d / f).is_file(), f
    summary = json.loads((d / "summary.json").read_text())
    assert summary["hash"] == js["hash"] and "versions" in summary and "resolved_config" in summary
    again = json.loads(runner.invoke(app, ["synthesize", "--out", str(tmp_path), "--json"]).stdout)
    assert again["cached"] is True and again["hash"] == js["hash"]
    forced = json.loads(
        runner.invoke(app, ["synthesize", "--out", str(tmp_path), "--json", "--force"]).stdout
    )
    assert forced["cached"] is False
