"""LMI synthesis: DARE cross-check, region properties, verification, infeasibility."""

from __future__ import annotations

import json
import signal

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import solve_discrete_are
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT, default_config_path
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
    """Single vertex, no region, trace objective → the DARE gain (docs/synthesis.md)."""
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
        "weighted-bryson-printed",
        "no-integral-printed",
        "weighted-bryson-sample",
    }
    # each variant's integral convention is in its design (the loop's κ comes from there)
    assert result.controllers["weighted-bryson-sample"].integral_gain == 1.0
    assert result.controllers["weighted-bryson"].integral_gain == synth_cfg.ts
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
    """C e1 = 0 forces T e1 = e1 while the R_i differ in their first entry (docs/synthesis.md)."""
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
        aug = augment_pdc(result.ts_model, synth_cfg.psi_value, d.integral, d.integral_gain)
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
    aug = augment_pdc(result.ts_model, synth_cfg.psi_value, True, d.integral_gain)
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
    assert exc.value.group in {"strip-lower", "strip-upper"}
    # the message names the config value that relaxes the group it localised
    first = {"strip-lower": "lower region.beta (now 0.9", "strip-upper": "raise region.alpha"}
    assert exc.value.suggestion.startswith(f"widen the strip: {first[exc.value.group]}")
    assert "(now 0.901)" in exc.value.suggestion and exc.value.suggestion in str(exc.value)


def test_an_infeasible_strip_is_refused_after_one_cost_and_shared(ts_exact, synth_cfg, monkeypatch):
    """After the first cost normalisation fails, the stability-and-region problem is asked
    before the rest of the ladder; its certificate, shared through ``region_verdicts``, refuses
    every later variant on the same closed-loop model without solving anything."""
    from tiago_ftc.synthesis import lmi

    calls = []
    real = lmi.LMIProblem._run

    def counting(self, *a, **k):
        calls.append(self.name)
        return real(self, *a, **k)

    monkeypatch.setattr(lmi.LMIProblem, "_run", counting)
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, True)
    verdicts: dict = {}
    errors = []
    for name in ("weighted-bryson", "bryson", "identity-lqr", "stable"):
        with pytest.raises(InfeasibleError) as exc:
            synthesize_pdc(
                name,
                aug,
                synth_cfg.variants[name],
                synth_cfg.weights,
                Region(alpha=0.901, beta=0.9),
                synth_cfg.solver,
                ts_exact.names,
                region_verdicts=verdicts,
            )
        errors.append(exc.value)
        if name == "weighted-bryson":
            first = len(calls)
    assert len(verdicts) == 1
    # one LQR attempt (not the ladder of five), then the feasibility problem and its localisation
    assert calls[:first].count("pdc:weighted-bryson") == 1, calls
    assert set(calls[1:first]) == {"pdc:weighted-bryson (stability and region only)"}
    assert len(calls) == first  # the other variants solved nothing
    assert {e.group for e in errors} == {errors[0].group}
    assert [e.problem for e in errors] == [
        "pdc:weighted-bryson",
        "pdc:bryson",
        "pdc:identity-lqr",
        "pdc:stable",
    ]
    assert all("certified infeasible" in str(e) for e in errors)


def test_too_small_observer_disk_is_infeasible(ts_exact, synth_cfg):
    A_a, B_a, C_a = pi_observer_model(ts_exact)
    with pytest.raises(InfeasibleError) as exc:
        synthesize_pio(
            A_a, B_a, C_a, DiskRegion(sigma=0.05, r=0.02), synth_cfg.solver, ts_exact.names
        )
    assert exc.value.group == "disk"
    assert "widen pio.region (now sigma 0.05, r 0.02" in str(exc.value)


def test_cli_infeasible_exits_3_and_keeps_only_what_verified(tmp_path):
    d = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    d["region"] = {"alpha": 0.901, "beta": 0.9}
    d["variants"] = {"weighted-bryson": {"tuning": "weighted-bryson"}}
    d["pio"]["region"] = {"sigma": 0.05, "r": 0.02}
    cfg = tmp_path / "narrow.yaml"
    cfg.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["synthesize", "--config", str(cfg), "--out", str(out), "--json"])
    assert res.exit_code == 3, res.output
    err = json.loads(res.stdout)
    assert err["exit_code"] == 3 and err["kind"] == "SynthesisFailures"
    # every failure, machine-readable: where it is and which config value relaxes it
    strip, disk = err["failures"]
    assert strip["problem"] == "pdc:weighted-bryson" and strip["group"].startswith("strip-")
    assert "region." in strip["suggestion"]
    assert (disk["problem"], disk["group"]) == ("pio", "disk")
    assert disk["suggestion"].startswith("widen pio.region")
    # the RUIO designs verified: they are stored, the failures listed beside them
    (summary,) = (out / "synthesis").glob("*/summary.json")
    s = json.loads(summary.read_text())
    assert s["controllers"] == {} and set(s["failures"]) == {"weighted-bryson", "pio"}
    assert sorted(s["observers"]) == ["ruio-literal", "ruio-rule-dependent", "ruio-tilt"]
    assert not list(summary.parent.glob("pdc_*.npz")) and not (summary.parent / "pio.npz").exists()


def test_cli_infeasible_with_nothing_verified_writes_nothing(tmp_path):
    d = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    d["variants"] = {"weighted-bryson": {"tuning": "weighted-bryson"}}
    d["solver"]["options"] = {"max_iter": 1}  # no design can come back
    cfg = tmp_path / "narrow.yaml"
    cfg.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    before = signal.getsignal(signal.SIGINT)
    res = CliRunner().invoke(app, ["synthesize", "--config", str(cfg), "--out", str(out)])
    assert res.exit_code == 3, res.output
    assert not out.exists()
    # the worker pool the error ended gives the caller its Ctrl-C back (a test runner's later
    # subprocesses would otherwise inherit an ignored SIGINT)
    assert signal.getsignal(signal.SIGINT) is before


def test_cli_synthesize_json_and_cache(tmp_path, monkeypatch):
    monkeypatch.delenv("TIAGO_FTC_SYNTHESIS_CACHE", raising=False)  # this test solves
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


def test_shared_synthesis_cache_seeds_a_new_results_folder(tmp_path, monkeypatch):
    """TIAGO_FTC_SYNTHESIS_CACHE: solved once, then copied (same bytes) into other folders."""
    shared = tmp_path / "shared"
    monkeypatch.setenv("TIAGO_FTC_SYNTHESIS_CACHE", str(shared))
    runner = CliRunner()
    args = ["synthesize", "--variant", "stable", "--json", "--out"]
    first = json.loads(runner.invoke(app, [*args, str(tmp_path / "a")]).stdout)
    assert first["cached"] is False and (shared / first["hash"] / "summary.json").is_file()
    second = json.loads(runner.invoke(app, [*args, str(tmp_path / "b")]).stdout)
    assert second["cached"] is True and second["hash"] == first["hash"]
    a, b = (tmp_path / x / "synthesis" / first["hash"] for x in ("a", "b"))
    files = sorted(p.name for p in a.iterdir())
    assert files == sorted(p.name for p in b.iterdir())
    for f in files:
        assert (a / f).read_bytes() == (b / f).read_bytes(), f
    # a variant the shared copy lacks is solved, and the fuller folder replaces the shared one
    third = runner.invoke(
        app, ["synthesize", "--variant", "bryson", "--json", "--out", str(tmp_path / "b")]
    )
    assert json.loads(third.stdout)["cached"] is False
    assert (shared / first["hash"] / "pdc_bryson.npz").is_file()
    assert not [p for p in shared.iterdir() if p.name.startswith(".")]  # no temporaries left


# --------------------------------------------------------------------------- RUIO directions


def test_every_ruio_direction_is_synthesised(result):
    """tilt and literal decouple exactly; rule-dependent is a least-squares residual (docs/fidelity.md)."""
    assert result.default_ruio == "ruio-tilt" and result.ruio is result.observers["ruio-tilt"]
    tilt, lit = result.observers["ruio-tilt"], result.observers["ruio-literal"]
    b22 = result.ts_model.Bd[:, 1, 1].mean()
    np.testing.assert_allclose(tilt.R[:, 0], [0.0, b22, 0.0, 0.0], atol=1e-15)
    assert lit.R[0, 0] == pytest.approx(result.ts_model.Bd[:, 0, 0].mean())
    for d in (tilt, lit):
        assert d.verification.verified and d.decoupling_residual <= 1e-9
    rd = result.observers["ruio-rule-dependent"]
    assert rd.verification.verified and rd.decoupling_residual > 1e-6


def _observer_error_under_fault(design, model, direction, n=400):
    """θ̇1 estimation error of a RUIO on its own TS model, fault along ``direction``.

    The plant is the blended discrete TS model with fixed memberships, closed by a stabilising
    state feedback on the *estimate* (so the fault changes the trajectory); only the observer's
    error dynamics e⁺ = N e + T R f can make the error depend on f.
    """
    h = np.array([0.1, 0.2, 0.3, 0.4])
    A = np.tensordot(h, model.Ad, 1)
    B = np.tensordot(h, model.Bd, 1)
    N = np.tensordot(h, design.N, 1)
    G = np.tensordot(h, design.G, 1)
    L = np.tensordot(h, design.L, 1)
    C = model.C
    K = np.array([[0.02, 0.0, 0.3, 0.0], [0.0, 0.02, 0.0, 0.3]])
    out = {}
    for amp in (0.0, 0.4):
        x = np.array([0.1, -0.2, 0.3, -0.1])
        nu = np.zeros(4)
        err = []
        for k in range(n):
            y = C @ x
            x_hat = nu - design.E @ y
            err.append(x_hat[0] - x[0])
            u = -K @ x_hat
            f = amp * (1.0 + np.sin(0.05 * k))
            nu = N @ nu + G @ u + L @ y
            x = A @ x + B @ u + direction * f
        out[amp] = np.array(err)
    return out


def test_fault_along_the_decoupled_direction_leaves_the_estimate_unchanged(result):
    """A fault along R leaves θ̂̇1 − θ̇1 unchanged (≤ 1e-9 rad/s); off R it does not."""
    m = result.ts_model
    tilt, lit = result.observers["ruio-tilt"], result.observers["ruio-literal"]
    e = _observer_error_under_fault(tilt, m, tilt.R[:, 0])
    assert np.abs(e[0.4] - e[0.0]).max() <= 1e-9
    # a tilt-only load (f1 = 0) is along the tilt direction but not the literal one
    tilt_load = np.array([0.0, m.Bd[:, 1, 1].mean(), 0.0, 0.0])
    e_lit = _observer_error_under_fault(lit, m, tilt_load)
    assert np.abs(e_lit[0.4] - e_lit[0.0]).max() > 1e-3


def test_a_pan_fault_cannot_be_decoupled(ts_exact, synth_cfg):
    """Why pan faults are estimated, not decoupled (docs/fidelity.md).

    A pan torque enters the discrete model along the first column of B_i (θ̇1 and, through the
    hold, θ1). Decoupling it leaves T A_i with an eigenvalue at z ≈ −1 (the ZOH sampling zero
    of the pan double integrator seen through θ1) that the output cannot move: even the disk
    |z| < 0.999 is certified infeasible.
    """
    from tiago_ftc.synthesis.observers import synthesize_ruio

    R = ts_exact.Bd[:, :, [0]].mean(axis=0)
    C = ts_exact.C
    T = np.eye(4) - R @ np.linalg.pinv(C @ R) @ C
    for Ai in ts_exact.Ad:
        lam = np.linalg.eigvals(T @ Ai)
        assert np.abs(lam + 1.0).min() < 1e-4
    with pytest.raises(InfeasibleError) as exc:
        synthesize_ruio(
            ts_exact.Ad,
            ts_exact.Bd,
            C,
            R,
            None,
            DiskRegion(sigma=0.0, r=0.999),
            synth_cfg.solver,
            ts_exact.names,
            "pan",
        )
    assert "certified infeasible" in str(exc.value)


# --------------------------------------------------------------------------- robust numerics


@pytest.mark.parametrize("alpha,beta", [(0.98, 0.9), (0.99, 0.85), (0.995, 0.9), (0.998, 0.85)])
def test_neighbouring_strips_verify(robot_cfg, synth_cfg, alpha, beta):
    """Tunings that used to fail with 'solver_error' now verify (full grid in docs/synthesis.md)."""
    cfg = synth_cfg.model_copy(update={"region": Region(alpha=alpha, beta=beta)})
    res = synthesize(robot_cfg, cfg, ["identity-lqr", "bryson", "weighted-bryson"], observers=False)
    for name, d in res.controllers.items():
        assert d.verification.verified, name
        assert beta < d.poles.real.min() and d.poles.real.max() < alpha, name
        assert d.info.attempts and d.info.attempts[-1].endswith("verified")


def test_numerical_failure_is_not_called_infeasible(monkeypatch, ts_exact, synth_cfg):
    """A solver that never converges and gives no certificate → NumericalError, 'numerical: …'."""
    from tiago_ftc.errors import NumericalError
    from tiago_ftc.synthesis import lmi

    monkeypatch.setattr(
        lmi.LMIProblem,
        "_run",
        lambda self, cons, opts, objective=None, prob=None: ("solver_error", 0.0, None),
    )
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, True)
    with pytest.raises(NumericalError) as exc:
        synthesize_pdc(
            "weighted-bryson",
            aug,
            synth_cfg.variants["weighted-bryson"],
            synth_cfg.weights,
            synth_cfg.region,
            synth_cfg.solver,
            ts_exact.names,
        )
    msg = str(exc.value)
    assert (
        msg.startswith("numerical: pdc:weighted-bryson") and "infeasib" in msg
    )  # "without a certificate of infeasibility"
    assert "try" in msg and exc.value.exit_code == 3


def test_variant_all_reports_every_failure(monkeypatch, robot_cfg, synth_cfg):
    """One failing tuning does not stop the others: every failure is listed together."""
    from tiago_ftc.errors import NumericalError, SynthesisFailures
    from tiago_ftc.synthesis import stage

    real = stage.synthesize_pdc

    def flaky(name, *args, **kwargs):
        if name in ("stable", "bryson"):
            raise NumericalError("forced", problem=f"pdc:{name}")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(stage, "synthesize_pdc", flaky)
    with pytest.raises(SynthesisFailures) as exc:
        synthesize(robot_cfg, synth_cfg, ["stable", "identity-lqr", "bryson"], observers=False)
    assert [f.problem for f in exc.value.failures] == ["pdc:stable", "pdc:bryson"]
    assert exc.value.exit_code == 3 and "2 design(s) failed" in str(exc.value)


# --- operating limits over an invariant ellipsoid (Envelope) ------------------------------------


def _weighted_bryson_with(ts_exact, synth_cfg, **bounds):
    """(augmented model, variant, design) of weighted Bryson with an envelope on the
    75/52.5° step; ``bounds``: ``input_Nm`` and/or ``velocity_rad_s``."""
    from tiago_ftc.config.models import Envelope, PDCVariant

    variant = PDCVariant(
        tuning="weighted-bryson", envelope=Envelope(step_deg=(75.0, 52.5), **bounds)
    )
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, True, synth_cfg.integral_gain)
    cfg = synth_cfg
    design = synthesize_pdc(
        "bounded", aug, variant, cfg.weights, cfg.region, cfg.solver, ts_exact.names
    )
    return aug, variant, design


@pytest.fixture(scope="module")
def bounded(ts_exact, synth_cfg):
    """The weighted-Bryson design with |u_f| ≤ 0.4 N·m over the ellipsoid of the 75/52.5° step."""
    return _weighted_bryson_with(ts_exact, synth_cfg, input_Nm=0.4)


def test_envelope_bounds_hold_along_every_blended_trajectory(bounded):
    """Physical property: from the step's initial error, the TS closed loop under *any*
    memberships (random convex h per sample) never leaves the ellipsoid {ξᵀY⁻¹ξ ≤ 1} and its
    filter input never exceeds the bound."""
    aug, _, d = bounded
    assert d.verification.verified
    groups = {name.split("[")[0] for name in d.verification.margins}
    assert {"contains-step", "input-bound", "lqr", "strip-upper", "strip-lower"} <= groups
    S = d.S
    P = np.linalg.inv(d.Y)  # Lyapunov matrix of the scaled state ξ / S
    xi0 = np.zeros(len(S))
    xi0[4:6] = np.deg2rad([75.0, 52.5])  # ξ = [x_I; θ̇; θ; τ]: the position error
    rng = np.random.default_rng(7)
    worst_v, worst_u = 0.0, 0.0
    for _ in range(20):
        xi = xi0.copy()
        for _k in range(400):
            h = rng.dirichlet(np.full(len(d.K), 0.3))
            K = np.tensordot(h, d.K, axes=1)
            A = np.tensordot(h, aug.A, axes=1)
            u = -K @ xi
            worst_u = max(worst_u, float(np.abs(u).max()))
            worst_v = max(worst_v, float((xi / S) @ P @ (xi / S)))
            xi = (A - aug.B @ K) @ xi
    assert worst_v <= 1.0 + 1e-9
    assert worst_u <= 0.4 + 1e-9
    assert worst_u > 0.01  # the bound is exercised, not vacuous


def test_envelope_violations_are_refused_by_the_numpy_check(bounded, synth_cfg, ts_exact):
    aug, variant, d = bounded
    eps = synth_cfg.solver.eps
    args = (variant, synth_cfg.weights, synth_cfg.region, eps, ts_exact.names, d.cost_scale)
    ok = verify_pdc_gains(aug, d.K, d.Y, d.gamma, *args)
    assert ok.verified
    # a larger Y no longer fits under the input bound; a smaller one no longer holds the step
    assert "input-bound" in verify_pdc_gains(aug, d.K, 4.0 * d.Y, d.gamma, *args).failing_groups
    assert "envelope" in verify_pdc_gains(aug, d.K, 0.25 * d.Y, d.gamma, *args).failing_groups


def test_envelope_config_errors_name_the_key(tmp_path):
    d = yaml.safe_load(default_config_path("synthesis", "step-limits").read_text())
    d["variants"]["weighted-bryson-bounded"]["envelope"]["step_deg"] = [0.0, 0.0]
    p = tmp_path / "synthesis.yaml"
    p.write_text(yaml.safe_dump(d))
    res = CliRunner().invoke(app, ["config", "validate", str(p), "--kind", "synthesis"])
    assert res.exit_code == 2, res.output
    assert "envelope" in res.output and "step_deg" in res.output
    assert "Traceback" not in res.output


def test_an_unreachable_envelope_is_reported_numerical_with_its_own_lever(ts_exact, synth_cfg):
    """|θ̇| ≤ 3 rad/s over the ellipsoid of the 75/52.5° step: Clarabel stops without a
    certificate, so the failure is numerical (never claimed infeasible) and says what to try."""
    from tiago_ftc.errors import NumericalError

    with pytest.raises(NumericalError, match="looser envelope bounds"):
        _weighted_bryson_with(ts_exact, synth_cfg, velocity_rad_s=3.0)


def test_a_solution_failing_the_check_is_retried_stricter_then_called_numerical(synth_cfg):
    """A returned solution a hair below ε/2 is the solver's accuracy, not infeasibility: the
    problem is solved again with a larger imposed margin; if no solution passes, the failure
    is numerical (exit 3, the failing group named), never "infeasible"."""
    import cvxpy as cp

    from tiago_ftc.errors import NumericalError
    from tiago_ftc.synthesis.lmi import LMI, LMIProblem, verify_lmis

    eps = synth_cfg.solver.eps
    X = cp.Variable((1, 1), symmetric=True)
    lmis = [LMI("g", "X>=0", lambda v, bm: v["X"])]
    problem = LMIProblem("toy", {"X": X}, lmis, cp.trace(X))

    def short_by(amount):  # the check sees the solution minus `amount`, as a solver's error would
        return lambda values: (values["X"], verify_lmis(lmis, {"X": values["X"] - amount}, eps))

    x, info, ver = problem.solve_checked(synth_cfg.solver, short_by(0.9 * eps))
    assert ver.verified and float(x[0, 0]) == pytest.approx(10 * eps, rel=1e-3)
    assert info.attempts[0].startswith("margin 1ε") and "check fails in g" in info.attempts[0]
    assert info.attempts[-1] == "margin 10ε: optimal, verified"
    with pytest.raises(NumericalError) as exc:
        problem.solve_checked(synth_cfg.solver, short_by(1e3 * eps))
    err = exc.value
    assert err.failing_group == "g" and err.exit_code == 3 and err.problem == "toy"
    assert str(err).startswith("numerical: toy: solver reported 'optimal'")
    assert "3 solutions refused" in str(err) and "not been shown infeasible" in str(err)


def test_pi_observer_of_a_turned_tilt_frame_verifies(tmp_path, synth_cfg):
    """The published head with its tilt frame turned about y (a general five-premise model):
    its PI observer's first solution missed ε/2 by ~2e-6 in 'disk' (Clarabel 0.11) and was
    refused as infeasible; retried with a stricter imposed margin, it verifies."""
    from tiago_ftc.config.loader import load_robot
    from tiago_ftc.model.dynamics import HeadDynamics
    from tiago_ftc.takagi_sugeno.augment import pi_observer_model
    from tiago_ftc.takagi_sugeno.model import build_ts_model

    src = (CONFIG_ROOT / "robot" / "tiago_head_urdf.urdf").read_text()
    tilt = '<origin xyz="0.005 0.0 0.098" rpy="1.5707963267948966 0 0"/>'
    assert tilt in src
    urdf = tmp_path / "turned.urdf"
    urdf.write_text(
        src.replace(
            tilt, tilt.replace('rpy="1.5707963267948966 0 0"', 'rpy="0 1.5707963267948966 0"')
        )
    )
    model = build_ts_model(HeadDynamics.from_config(load_robot(urdf)), synth_cfg.ts, "exact")
    assert model.kind == "general"
    A_a, B_a, C_a = pi_observer_model(model)
    d = synthesize_pio(A_a, B_a, C_a, synth_cfg.pio.region, synth_cfg.solver, model.names)
    assert d.verification.verified and d.verification.min_margin >= synth_cfg.solver.eps / 2
    assert d.info.attempts[-1].endswith("verified")
    assert all("check fails in disk" in a for a in d.info.attempts[:-1])
    assert np.abs(d.poles - synth_cfg.pio.region.sigma).max() < synth_cfg.pio.region.r


def _barrier(lmis, values):
    """−Σ log det of the blocks, by slogdet (independent of the Cholesky in the solver)."""
    total = 0.0
    for c in lmis:
        M = np.asarray(c.build(values, np.block), dtype=float)
        sign, logdet = np.linalg.slogdet(0.5 * (M + M.T))
        assert sign > 0, c.name
        total -= logdet
    return total


def test_analytic_centre_closed_forms():
    """Intervals, a simplex and a matrix interval have centres known in closed form."""
    from tiago_ftc.synthesis.lmi import LMI, analytic_centre

    one = np.ones((1, 1))
    simplex = [
        LMI("x", "x", lambda v, bm: v["x"][0:1, 0:1]),
        LMI("y", "y", lambda v, bm: v["x"][1:2, 0:1]),
        LMI("s", "1-x-y", lambda v, bm: one - v["x"][0:1, 0:1] - v["x"][1:2, 0:1]),
    ]
    vals, info = analytic_centre(simplex, {"x": np.array([[0.01], [0.9]])})
    assert info.converged
    np.testing.assert_allclose(vals["x"].ravel(), [1 / 3, 1 / 3], atol=1e-10)
    # {0 ≺ Y ≺ I} (3×3 symmetric): the centre is I/2, whatever the start
    box = [LMI("lo", "Y", lambda v, bm: v["Y"]), LMI("hi", "I-Y", lambda v, bm: np.eye(3) - v["Y"])]
    start = np.diag([0.1, 0.5, 0.98]) + 0.01 * (np.ones((3, 3)) - np.eye(3))
    vals, info = analytic_centre(box, {"Y": start}, symmetric={"Y"})
    assert info.converged
    np.testing.assert_allclose(vals["Y"], np.eye(3) / 2, atol=1e-10)
    with pytest.raises(ValueError, match="strictly feasible"):
        analytic_centre(box, {"Y": 2 * np.eye(3)}, symmetric={"Y"})


def test_printed_lqr_design_is_the_analytic_centre(result, synth_cfg, ts_exact):
    """eq. 4.6 as printed (objective: centre): the barrier of its LMIs is stationary at the
    design (finite differences along random feasible directions), no LMI is active, and every
    pole lies inside the strip, not on it."""
    from tiago_ftc.synthesis.lmi import LMI
    from tiago_ftc.synthesis.pdc import _data_lmis, _problem_data

    for name in ("weighted-bryson-printed", "no-integral-printed"):
        d = result.controllers[name]
        v = synth_cfg.variants[name]
        aug = augment_pdc(ts_exact, synth_cfg.psi_value, v.integral, synth_cfg.integral_gain)
        data = _problem_data(aug, v, synth_cfg.weights, synth_cfg.region, d.cost_scale)
        lmis = [c for c in _data_lmis(data, ts_exact.names) if c.group != "gamma"]
        lmis.append(LMI("gamma", "Y", lambda v, bm: v["Y"]))
        S, S_u = data["S"], data["S_u"]
        x = {"Y": d.Y} | {
            f"W{i}": np.diag(1 / S_u) @ d.K[i] @ np.diag(S) @ d.Y for i in range(len(d.K))
        }
        phi0 = _barrier(lmis, x)
        rng = np.random.default_rng(1)
        for _ in range(5):
            # small steps: the feasible set is thin (1e-3 relative leaves it), so the cubic
            # term would swamp a first-order test at larger ones
            D = {k: rng.standard_normal(np.shape(a)) * 1e-6 * np.abs(a).max() for k, a in x.items()}
            D["Y"] = 0.5 * (D["Y"] + D["Y"].T)
            plus = _barrier(lmis, {k: x[k] + D[k] for k in x})
            minus = _barrier(lmis, {k: x[k] - D[k] for k in x})
            slope = (plus - minus) / 2
            curvature = plus + minus - 2 * phi0
            assert curvature > 0
            assert abs(slope) <= 1e-2 * curvature  # stationary: first order ≪ second order
        # the γ optimum of the same tuning lies on the boundary: a far larger barrier
        twin = result.controllers[name.removesuffix("-printed")]
        xt = {"Y": twin.Y} | {
            f"W{i}": np.diag(1 / S_u) @ twin.K[i] @ np.diag(S) @ twin.Y for i in range(len(d.K))
        }
        assert _barrier(lmis, xt) > phi0 + 10
        assert d.verification.group_margins["strip-upper"] > 10 * synth_cfg.solver.eps
        a, b = synth_cfg.region.alpha, synth_cfg.region.beta
        assert b + 1e-3 < d.poles.real.min() and d.poles.real.max() < a - 1e-3, name
        assert any("analytic centre" in note for note in d.info.attempts)
        # the γ reported is the bound the centre achieves, above the optimum of its twin
        assert d.gamma > twin.gamma


def test_centre_objective_refuses_the_stability_cone():
    from pydantic import ValidationError

    from tiago_ftc.config.models import PDCVariant

    with pytest.raises(ValidationError, match="centre"):
        PDCVariant(tuning="stable", objective="centre")


def test_centre_variant_alone_equals_the_one_started_from_its_twin(result, robot_cfg, synth_cfg):
    """Started from the γ twin's solution or solving it itself: the same problem, the same bits."""
    alone = synthesize(robot_cfg, synth_cfg, variants=["no-integral-printed"], observers=False)
    d, ref = alone.controllers["no-integral-printed"], result.controllers["no-integral-printed"]
    assert any("γ solution of no-integral" in n for n in ref.info.attempts)
    assert not any("γ solution of" in n for n in d.info.attempts)
    np.testing.assert_array_equal(d.K, ref.K)
    np.testing.assert_array_equal(d.Y, ref.Y)


def test_centre_does_not_depend_on_the_cost_normalisation(result, synth_cfg, ts_exact):
    """(Y, W) ↦ (Y, W)/k maps the LMIs of cost scale c onto those of k·c by congruence, so the
    analytic centre, hence the gains, are the same (docs/fidelity.md)."""
    from tiago_ftc.synthesis.lmi import LMI, analytic_centre
    from tiago_ftc.synthesis.pdc import _data_lmis, _problem_data

    d = result.controllers["no-integral-printed"]
    v = synth_cfg.variants["no-integral-printed"]
    aug = augment_pdc(ts_exact, synth_cfg.psi_value, v.integral, synth_cfg.integral_gain)
    gains = []
    for k in (1.0, 10.0):
        data = _problem_data(aug, v, synth_cfg.weights, synth_cfg.region, d.cost_scale * k)
        lmis = [c for c in _data_lmis(data, ts_exact.names) if c.group != "gamma"]
        lmis.append(LMI("gamma", "Y", lambda v, bm: v["Y"]))
        S, S_u = data["S"], data["S_u"]
        start = {"Y": d.Y / k} | {
            f"W{i}": np.diag(1 / S_u) @ d.K[i] @ np.diag(S) @ d.Y / k for i in range(len(d.K))
        }
        vals, info = analytic_centre(lmis, start, symmetric={"Y"})
        assert info.converged
        Yi = np.linalg.inv(vals["Y"])
        gains.append([np.diag(S_u) @ vals[f"W{i}"] @ Yi @ np.diag(1 / S) for i in range(len(d.K))])
    np.testing.assert_allclose(gains[1], gains[0], rtol=1e-6, atol=1e-9 * np.abs(d.K).max())
    np.testing.assert_allclose(gains[0], d.K, rtol=1e-6, atol=1e-9 * np.abs(d.K).max())


@settings(max_examples=25, deadline=None)
@given(st.integers(min_value=0, max_value=2**31 - 1))
def test_analytic_centre_is_stationary_on_random_lmis(seed):
    """Random bounded LMI sets: the returned point is strictly feasible and the barrier's
    gradient −Σ tr(F_j⁻¹ A_jk), computed here with a plain inverse, vanishes there."""
    from tiago_ftc.synthesis.lmi import LMI, analytic_centre

    rng = np.random.default_rng(seed)
    p, d = 3, 4
    A = []
    for _ in range(3):
        M = rng.standard_normal((p + 1, d, d))
        M = 0.5 * (M + M.transpose(0, 2, 1))
        M[0] = np.eye(d) * (1 + np.abs(np.linalg.eigvalsh(M[0])).max())  # x = 0 inside
        A.append(M)

    def block(M):
        return lambda v, bm: M[0] + np.tensordot(v["x"].ravel(), M[1:], axes=1)

    lmis = [LMI("rand", f"F{j}", block(M)) for j, M in enumerate(A)]
    for k in range(p):  # |x_k| < 1 keeps the set bounded
        e = np.eye(p)[k]
        lmis.append(LMI("box", f"hi{k}", lambda v, bm, e=e: np.atleast_2d(1 - e @ v["x"].ravel())))
        lmis.append(LMI("box", f"lo{k}", lambda v, bm, e=e: np.atleast_2d(1 + e @ v["x"].ravel())))
    vals, info = analytic_centre(lmis, {"x": np.zeros((p, 1))})
    assert info.converged
    x = vals["x"].ravel()
    grad = np.zeros(p)
    for M in A:
        F = M[0] + np.tensordot(x, M[1:], axes=1)
        assert np.linalg.eigvalsh(F).min() > 0
        Finv = np.linalg.inv(F)
        grad -= np.array([np.trace(Finv @ M[k + 1]) for k in range(p)])
    grad += 1 / (1 - x) - 1 / (1 + x)  # the box's barrier −log(1 − x) − log(1 + x)
    assert np.abs(x).max() < 1
    assert np.abs(grad).max() <= 1e-6


def test_centre_variant_reuses_its_twin_whatever_the_requested_order(robot_cfg, synth_cfg):
    """The variants are solved in the config's order, so a run that lists the centre variant's
    controller first still starts it from its γ twin (no second γ solve)."""
    res = synthesize(
        robot_cfg, synth_cfg, variants=["no-integral-printed", "no-integral"], observers=False
    )
    notes = res.controllers["no-integral-printed"].info.attempts
    assert notes[0] == "γ solution of no-integral (the same problem)"


def test_a_batch_leaves_the_pole_map_to_its_figure_workers(
    robot_cfg, synth_cfg, tmp_path, monkeypatch
):
    """A batch's synthesis skips the pole map (the one solving process would spend 1.5–2 s on
    it); a later call that wants it draws it into the folder, the same bytes wherever drawn."""
    from tiago_ftc.pipeline.synthesis_store import (
        draw_pole_map,
        ensure_synthesis,
        has_pole_map,
        load_synthesis,
        pole_map_files,
    )

    monkeypatch.delenv("TIAGO_FTC_SYNTHESIS_CACHE", raising=False)  # solved here, not shared
    args = dict(robot=robot_cfg, synthesis=synth_cfg, variants=["stable"], out=tmp_path / "a")
    first = ensure_synthesis(**args, pole_map=False)
    assert not first.cached and not has_pole_map(first.directory)
    again = ensure_synthesis(**args)  # cached, and now drawn
    assert again.cached and has_pole_map(again.directory)
    other = tmp_path / "b"
    other.mkdir()
    draw_pole_map(load_synthesis(again.directory), other)
    for a, b in zip(pole_map_files(again.directory), pole_map_files(other), strict=True):
        assert a.read_bytes() == b.read_bytes()


def test_the_same_synthesis_gives_the_same_artifacts_byte_for_byte(
    robot_cfg, synth_cfg, tmp_path, monkeypatch
):
    """Same config → identical design files: the solve's wall time is not stored with the
    designs (summary.json keeps it), so two syntheses from scratch write the same NPZ bytes."""
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

    monkeypatch.delenv("TIAGO_FTC_SYNTHESIS_CACHE", raising=False)
    dirs = []
    for label in ("a", "b"):
        st = ensure_synthesis(
            robot=robot_cfg,
            synthesis=synth_cfg,
            variants=["stable", "weighted-bryson-printed"],
            out=tmp_path / label,
            pole_map=False,
        )
        assert not st.cached
        dirs.append(st.directory)
    files = sorted(p.name for p in dirs[0].glob("*.npz"))
    assert "pdc_weighted-bryson-printed.npz" in files
    assert files == sorted(p.name for p in dirs[1].glob("*.npz"))
    for name in files:
        assert (dirs[0] / name).read_bytes() == (dirs[1] / name).read_bytes(), name
    # the wall times are in the summary, and a later variant added to the folder keeps them
    summary = json.loads((dirs[0] / "summary.json").read_text())
    assert summary["controllers"]["stable"]["solve_time_s"] > 0
    more = ensure_synthesis(
        robot=robot_cfg, synthesis=synth_cfg, variants=["bryson"], out=tmp_path / "a"
    )
    assert set(more.summary["controllers"]) == {"stable", "weighted-bryson-printed", "bryson"}
    for name in ("stable", "weighted-bryson-printed"):
        before = summary["controllers"][name]["solve_time_s"]
        assert more.summary["controllers"][name]["solve_time_s"] == before
    assert more.summary["timings_s"]["pdc:stable"] == summary["timings_s"]["pdc:stable"]


def test_clarabel_runs_single_threaded_unless_the_config_says_otherwise(synth_cfg, monkeypatch):
    """The problems are far too small for Clarabel's threads (half the CPU time on 2 cores):
    one thread by default, and ``solver.options`` still wins; the answer does not change."""
    import cvxpy as cp

    from tiago_ftc.synthesis.lmi import LMI, LMIProblem, verify_lmis

    seen: list[dict] = []
    solve = cp.Problem.solve

    def spy(self, *args, **kwargs):
        seen.append(dict(kwargs))
        return solve(self, *args, **kwargs)

    monkeypatch.setattr(cp.Problem, "solve", spy)
    X = cp.Variable((2, 2), symmetric=True)
    target = np.array([[2.0, 0.5], [0.5, 1.0]])
    lmis = [LMI("g", "X>=A", lambda v, bm: v["X"] - target)]
    problem = LMIProblem("toy", {"X": X}, lmis, cp.trace(X))

    def check(values):
        return values["X"], verify_lmis(lmis, values, synth_cfg.solver.eps)

    x1, _, _ = problem.solve_checked(synth_cfg.solver, check)
    assert seen[-1]["max_threads"] == 1
    two = synth_cfg.solver.model_copy(update={"options": {"max_threads": 2}})
    x2, _, _ = problem.solve_checked(two, check)
    assert seen[-1]["max_threads"] == 2
    np.testing.assert_allclose(x1, x2, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(x1, target + synth_cfg.solver.eps * np.eye(2), atol=1e-6)


def test_designs_solved_in_the_workers_are_the_bits_solved_here(robot_cfg, synth_cfg):
    """`run` spreads the designs over its workers (forks of a server with single-threaded
    BLAS), a centre variant in the unit of its γ twin; every array of every design is the
    same bits as when this process solves them one after the other (with BLAS threads of its
    own: the synthesis runs BLAS on one thread wherever it is)."""
    from threadpoolctl import threadpool_limits

    from tiago_ftc.pipeline.runtime import shared_pool, start_fork_server
    from tiago_ftc.pipeline.workers import parallel_units
    from tiago_ftc.synthesis.stage import design_units

    names = ["weighted-bryson", "weighted-bryson-printed", "no-integral"]
    units = design_units(synth_cfg, names)
    assert units[0].variants == ("weighted-bryson", "weighted-bryson-printed")
    with threadpool_limits(limits=2, user_api="blas"):
        here = synthesize(robot_cfg, synth_cfg, names)
    assert start_fork_server(synthesis=True)
    with shared_pool(2):
        there = synthesize(
            robot_cfg, synth_cfg, names, map_units=parallel_units(robot_cfg, synth_cfg, 2)
        )
    # the config's order, whoever solved them
    assert list(there.controllers) == [n for n in synth_cfg.variants if n in names]
    a, b = here.artifacts(), there.artifacts()
    assert a.keys() == b.keys()
    for stem, (arrays, _) in a.items():
        for key, value in arrays.items():
            assert np.asarray(value).tobytes() == np.asarray(b[stem][0][key]).tobytes(), (stem, key)


def test_the_pole_map_is_drawn_once(result, tmp_path, monkeypatch):
    """The pole map (twelve panels, the evaluation's most expensive figure) is laid out once
    and drawn once, as its PDF (the PNG is that PDF rasterised), not laid out again by a
    save."""
    import matplotlib.figure

    from tiago_ftc.pipeline.synthesis_store import draw_pole_map, has_pole_map

    draws = []
    draw = matplotlib.figure.Figure.draw

    def counted(self, renderer):
        draws.append(type(renderer).__name__)
        return draw(self, renderer)

    monkeypatch.setattr(matplotlib.figure.Figure, "draw", counted)
    draw_pole_map(result, tmp_path)
    assert has_pole_map(tmp_path)
    assert draws == ["MixedModeRenderer"], draws  # the PDF backend's


def test_failures_in_the_workers_reach_the_cli_whole(robot_cfg, tmp_path):
    """An infeasible strip and a too small observer disk solved in `run`'s workers fail as
    when solved here: the same errors, in the same order, with their constraint groups and
    remedies (the project's errors pickle with their attributes)."""
    import pickle

    from tiago_ftc.config.models import SynthesisConfig
    from tiago_ftc.errors import ConfigError, NumericalError, SynthesisFailures
    from tiago_ftc.pipeline.runtime import shared_pool, start_fork_server
    from tiago_ftc.pipeline.workers import parallel_units

    for err in (NumericalError("m", "pdc:x", "s", "g"), ConfigError("bad", "f.yaml", "a.b")):
        back = pickle.loads(pickle.dumps(err))
        assert (type(back), str(back), back.__dict__) == (type(err), str(err), err.__dict__)
    d = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    d["region"] = {"alpha": 0.901, "beta": 0.9}
    d["variants"] = {"weighted-bryson": {"tuning": "weighted-bryson"}}
    d["pio"]["region"] = {"sigma": 0.05, "r": 0.02}
    cfg = SynthesisConfig.model_validate(d)
    with pytest.raises(SynthesisFailures) as here:
        synthesize(robot_cfg, cfg)
    assert start_fork_server(synthesis=True)
    with shared_pool(2), pytest.raises(SynthesisFailures) as there:
        synthesize(robot_cfg, cfg, map_units=parallel_units(robot_cfg, cfg, 2))
    fields = [
        [(type(f).__name__, f.problem, f.group, f.suggestion, str(f)) for f in e.value.failures]
        for e in (here, there)
    ]
    assert fields[0] == fields[1] and len(fields[0]) == 2
