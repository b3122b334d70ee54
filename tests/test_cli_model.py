"""``tiago-ftc model``: JSON keys and values of docs/architecture.md."""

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


def test_a_table_wider_than_the_terminal_is_listed_row_by_row_never_cut():
    """rich shortens cells with "…" and drops columns that do not fit; a terminal narrower
    than the table's longest words gets each row as a block of ``column: value`` lines."""
    import io

    from rich.console import Console
    from rich.table import Table

    from tiago_ftc.cli.common import print_table
    from tiago_ftc.cli.synthesize_cmd import synthesis_table

    design = {
        "gamma": 43.03,
        "status": "optimal_inaccurate",
        "verified": True,
        "min_margin": 9.1e-7,
        "pole_real_range": [0.9075, 0.9913],
        "max_pole_modulus": 0.9913,
        "solve_time_s": 0.5,
    }
    summary = {
        "hash": "0123456789abcdef",
        "wall_time_s": 1.0,
        "controllers": {"weighted-bryson-printed-with-a-long-name": design},
        "observers": {},
    }
    for width, listed in ((60, True), (300, False)):
        buf = io.StringIO()
        print_table(synthesis_table(summary), Console(file=buf, width=width, color_system=None))
        text = buf.getvalue()
        assert "…" not in text
        assert all(len(line) <= width for line in text.splitlines() if not listed)
        for value in ("weighted-bryson-printed-with-a-long-name", "optimal_inaccurate", "43.03"):
            assert value in text
        assert ("solve [s]: 0.500" in text) == listed  # the unit kept, escaped markup resolved
        assert ("┃" in text) != listed
    small = Table("a", "b")
    small.add_row("1", "2")
    buf = io.StringIO()
    print_table(small, Console(file=buf, width=60, color_system=None))
    assert "┃" in buf.getvalue()  # a table that fits stays a table


def test_the_result_tables_go_to_stdout_and_json_keeps_stdout_to_itself():
    """``tiago-ftc model > m.txt`` keeps the tables; with --json stdout is the JSON alone."""
    res = CliRunner().invoke(app, ["model"])
    assert "M11" in res.stdout and "exact premises" in res.stdout
    res = CliRunner().invoke(app, ["model", "--json"])
    json.loads(res.stdout)


def _cli(*args: str):
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "tiago_ftc.cli", *args], capture_output=True, text=True
    )


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["simulate", "--json", "--scenario", "no-fault", "--bogus"], "--bogus"),
        (["simulate", "--json", "--scenario", "no-fault", "--seed", "abc"], "--seed"),
        (["simulate", "--json"], "--scenario"),
    ],
)
def test_a_usage_error_with_json_is_a_json_error_object(args, says):
    """Unknown option, malformed value, missing option: exit 2 and the documented keys on
    stdout, null where they do not apply; the usage text stays on stderr."""
    p = _cli(*args)
    assert p.returncode == 2, p.stderr
    obj = json.loads(p.stdout)
    assert obj["exit_code"] == 2 and obj["kind"] == "UsageError" and says in obj["error"]
    for key in ("file", "key_path", "group", "problem", "suggestion"):
        assert key in obj and obj[key] is None
    assert "Usage:" in p.stderr


def test_a_project_error_with_json_names_every_key():
    p = _cli("simulate", "--json", "--scenario", "no-such-scenario")
    assert p.returncode == 2
    obj = json.loads(p.stdout)
    assert {
        "error",
        "exit_code",
        "kind",
        "file",
        "key_path",
        "group",
        "problem",
        "suggestion",
    } <= set(obj)
    assert obj["group"] is None and obj["problem"] is None
