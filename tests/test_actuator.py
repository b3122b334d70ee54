"""Actuator: identification accuracy, compensation inverse, friction properties, bench, bad data."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from tiago_ftc.actuator.compensation import current_for_torque, invert_torque_map
from tiago_ftc.actuator.identify import (
    TORQUE_COLUMNS,
    fit_coulomb,
    fit_torque_map,
    read_samples,
)
from tiago_ftc.actuator.model import friction_torque, net_torque, torque_from_current
from tiago_ftc.actuator.samples import onset_samples, torque_samples
from tiago_ftc.cli.app import app
from tiago_ftc.config.actuator import ActuatorConfig
from tiago_ftc.config.loader import CONFIG_ROOT, default_config_path, load_config
from tiago_ftc.errors import ConfigError

runner = CliRunner()
DATA = CONFIG_ROOT.parent / "data" / "actuator"


@pytest.fixture(scope="module")
def true_act() -> ActuatorConfig:
    return load_config(default_config_path("actuator", "mx64_true"), ActuatorConfig)


@pytest.fixture(scope="module")
def model_act() -> ActuatorConfig:
    return load_config(default_config_path("actuator", "mx64"), ActuatorConfig)


@pytest.mark.parametrize("noise", [0.01, 0.03])
def test_identification_recovers_true_map_within_noise(true_act, noise):
    train = torque_samples(true_act, 300, noise, seed=11)
    test = torque_samples(true_act, 200, noise, seed=12)
    fit = fit_torque_map(train)
    assert fit.invertible
    assert fit.rms_residual_Nm <= 1.2 * noise
    held = np.sqrt(np.mean((test.torque_Nm - fit.evaluate(test.current_mA)) ** 2))
    assert held <= 1.2 * noise
    i = np.linspace(-4000, 4000, 801)  # the fit against the truth: well below the noise
    assert (
        np.sqrt(np.mean((fit.evaluate(i) - np.polyval(true_act.torque_map, i)) ** 2)) < 0.3 * noise
    )


def test_coulomb_identification(true_act):
    loads = np.linspace(0, 1.3, 30)
    fit = fit_torque_map(torque_samples(true_act, 300, 0.005, seed=1))
    c = fit_coulomb(onset_samples(true_act, loads, "tilt", 2.0, seed=2), fit.coefficients)
    truth = true_act.friction.coulomb(loads, "tilt")
    assert np.abs(np.polyval(c.coefficients, loads) - truth).max() < 0.02
    pan = fit_coulomb(onset_samples(true_act, np.zeros(10), "pan", 2.0, seed=3), fit.coefficients)
    assert pan.degree == 0 and pan.coefficients[0] == pytest.approx(
        true_act.friction.coulomb_pan, abs=0.01
    )


def test_shipped_samples_fit(model_act):
    fit = fit_torque_map(read_samples(DATA / "mx64_torque.csv", TORQUE_COLUMNS))
    np.testing.assert_allclose(fit.coefficients, model_act.torque_map, rtol=1e-9)
    assert fit.rms_residual_Nm <= 1.2 * 0.02  # generated with σ = 0.02 N·m


def test_compensation_inverts_the_model(model_act):
    taus = np.concatenate([np.linspace(-2.4, -0.3, 60), np.linspace(0.3, 2.4, 60)])
    for joint, load in (("pan", 0.0), ("tilt", 0.8)):
        for v in (-1.0, -0.2, 0.2, 0.7):  # outside the stiction band
            exact = current_for_torque(model_act, taus, v, load, joint, quantize=False)
            np.testing.assert_allclose(
                net_torque(model_act, exact, v, load, joint), taus, atol=1e-9
            )
            q = current_for_torque(model_act, taus, v, load, joint)
            produced = net_torque(model_act, q, v, load, joint)
            assert np.all(np.abs(produced - taus) <= 0.01 * np.abs(taus)), (joint, v)
    np.testing.assert_allclose(
        torque_from_current(model_act, invert_torque_map(model_act, [-1.5, 0.0, 2.0])),
        [-1.5, 0.0, 2.0],
        atol=1e-12,
    )


def test_friction_is_odd_continuous_and_bounded(model_act):
    v = np.linspace(-2, 2, 40001)
    for joint, load in (("pan", 0.0), ("tilt", 1.0)):
        f = friction_torque(model_act, v, load, joint)
        np.testing.assert_allclose(friction_torque(model_act, -v, load, joint), -f, atol=1e-15)
        # Continuous (no jump at v = 0): the largest step shrinks with the grid spacing, bounded by
        # the smoothed sign's slope τ_S/v_ε.
        dv = v[1] - v[0]
        lip = model_act.friction.static / model_act.friction.smoothing_velocity
        assert np.abs(np.diff(f)).max() <= 1.01 * lip * dv
        fine = np.linspace(-1e-3, 1e-3, 20001)
        assert np.abs(
            np.diff(friction_torque(model_act, fine, load, joint))
        ).max() <= 1.01 * lip * (fine[1] - fine[0])
        assert (
            np.abs(f).max()
            <= max(model_act.friction.static, model_act.friction.coulomb(load, joint)) + 1e-12
        )
        assert friction_torque(model_act, 0.0, load, joint) == 0.0
    # Stribeck: near-zero speed friction approaches stiction, high speed the Coulomb level
    assert friction_torque(model_act, 0.01, 0.0, "pan") == pytest.approx(
        model_act.friction.static, rel=0.05
    )
    assert friction_torque(model_act, 1.0, 0.0, "pan") == pytest.approx(
        model_act.friction.coulomb_pan, rel=1e-6
    )


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize(
    "text, expected",
    [
        ("current,torque\n1,2\n", "missing column"),
        ("current_mA,torque_Nm\n1,2\n2,abc\n", "non-numeric"),
        ("current_mA,torque_Nm\n1,2\n2,3\n3,4\n", "cannot fix a degree-5"),
        (
            "current_mA,torque_Nm\n"
            + "".join(f"{i},{np.sin(i / 600):.6f}\n" for i in range(-4000, 4001, 250)),
            "not invertible",
        ),
    ],
)
def test_bad_data_exits_2(tmp_path, text, expected):
    p = _write(tmp_path, "s.csv", text)
    res = runner.invoke(
        app, ["actuator", "identify", "--data", str(p), "--out", str(tmp_path / "o")]
    )
    assert res.exit_code == 2, res.output
    assert expected in res.output and str(p) in res.output and "Traceback" not in res.output
    assert not (tmp_path / "o").exists()
    with pytest.raises(ConfigError):
        fit_torque_map(read_samples(p, TORQUE_COLUMNS), source=str(p))


def test_identify_cli_json(tmp_path):
    res = runner.invoke(
        app,
        [
            "actuator",
            "identify",
            "--data",
            str(DATA / "mx64_torque.csv"),
            "--onset",
            str(DATA / "mx64_onset_tilt.csv"),
            "--test",
            str(DATA / "mx64_torque_test.csv"),
            "--out",
            str(tmp_path),
            "--json",
        ],
    )
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    coef = js["torque_map"]["coefficients"]
    assert len(coef) == 6 and js["torque_map"]["rms_residual_Nm"] < 0.024
    assert np.polyval(coef, 4000.0) == pytest.approx(
        3.0, abs=0.02
    )  # mA → N·m, highest degree first
    assert js["test_set"]["rms_residual_Nm"] < 0.024
    assert js["coulomb_map"]["degree"] == 5
    cfg = load_config(js["config"], ActuatorConfig)
    assert cfg.torque_map == coef


@pytest.mark.slow
def test_pan_bench_with_compensation_tracks_within_band(tmp_path):
    res = runner.invoke(
        app, ["actuator", "bench", "--joint", "pan", "--out", str(tmp_path), "--json"]
    )
    assert res.exit_code == 0, res.output
    m = json.loads(res.stdout)["metrics"]
    assert m["within_band"] and m["max_abs_after_settle_deg"] <= 2.0
    res = runner.invoke(
        app,
        [
            "actuator",
            "bench",
            "--joint",
            "pan",
            "--no-compensation",
            "--out",
            str(tmp_path),
            "--json",
        ],
    )
    m_off = json.loads(res.stdout)["metrics"]
    assert m_off["max_abs_after_settle_deg"] > 5 * m["max_abs_after_settle_deg"]
    df = pd.read_csv(tmp_path / "actuator" / "bench_pan_comp.csv")
    q = df.current_mA.values / 4.5
    np.testing.assert_allclose(q, np.round(q), atol=1e-6)  # set-points are quantised
    assert (tmp_path / "actuator" / "fig8_7_bench_pan.png").is_file()


def test_bench_pdc_is_a_synthesis_client():
    """The bench design is the head's synthesis on a one-rule model: same tuning, strip, ψ, κ."""
    from tiago_ftc.actuator.bench import bench_model, design_bench_pdc
    from tiago_ftc.config.models import SynthesisConfig
    from tiago_ftc.synthesis.pdc import pdc_weights

    syn = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    d = design_bench_pdc(inertia=0.01, ts=0.01, synthesis=syn)
    assert d.verified and d.pdc.info.attempts[-1].endswith("verified")
    a, b = syn.region.alpha, syn.region.beta
    assert b < d.poles.real.min() and d.poles.real.max() < a
    assert d.psi == syn.psi_value and d.pdc.integral_gain == syn.integral_gain
    # the tilt joint's weights, one joint wide
    Q, R = pdc_weights("weighted-bryson", syn.weights, True, (1,))
    np.testing.assert_allclose(d.pdc.Q, Q)
    np.testing.assert_allclose(d.pdc.R, R)
    aug = bench_model(0.01, 0.01, d.psi, d.pdc.integral_gain)
    np.testing.assert_allclose(d.poles, np.linalg.eigvals(aug.A[0] - aug.B @ d.pdc.K[0]))
