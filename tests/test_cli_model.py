"""``tiago-ftc model``: JSON keys and values of SPEC §12.2."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from tiago_ftc.cli.app import app


def test_model_json():
    res = CliRunner().invoke(app, ["model", "--json"])
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert js["M11"]["lower"] == pytest.approx(0.005509, abs=1e-6)
    assert js["M11"]["upper"] == pytest.approx(0.010451, abs=1e-6)
    assert js["M22"] == pytest.approx(0.009480, abs=1e-6)
    p1, p2 = js["premises"]
    assert p1["lower"] == pytest.approx(1 / js["M11"]["upper"], rel=1e-9)
    assert p1["upper"] == pytest.approx(1 / js["M11"]["lower"], rel=1e-9)
    assert p2["upper"] == pytest.approx(0.009884, abs=1e-6)
    for p in js["premises"] + js["thesis_premises"]:
        assert {"name", "lower", "upper", "thesis_lower", "thesis_upper"} <= set(p)
    assert js["thesis_premises"][0]["thesis_upper"] == pytest.approx(0.0091)
    assert js["thesis_embedding_error"]["max_rel"] > 1e-3
    assert js["exact_embedding_error"]["max_rel"] < 1e-12
    assert js["gravity_torque_at_limits"]["theta2_max"]["G2"] == pytest.approx(-0.4489, abs=1e-4)


def test_model_human_output():
    res = CliRunner().invoke(app, ["model"])
    assert res.exit_code == 0
    assert "M11" in res.output and "thesis" in res.output
