"""Robustness sweeps: executor independence, resume, worst-case reproduction, bad input."""

from __future__ import annotations

import json
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT
from tiago_ftc.config.names import load_scenario
from tiago_ftc.config.sweep import SweepConfig
from tiago_ftc.pipeline.sweep import read_shards, sample_runs

runner = CliRunner()


def _sweep(tmp_path: Path, name="small", runs=6, shard=2, duration=4.0, **changes) -> Path:
    d = {
        "name": name,
        "scenario": "mass-on-top",
        "controllers": ["complete-pio", "pid"],
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": runs,
        "seed": 7,
        "shard_size": shard,
        "duration": duration,
        "failure_mse_deg2": 1.0,
        "dimensions": {
            "fault.mass": {"dist": "uniform", "low": 0.0, "high": 2.0},
            "fault.t_on": {"dist": "uniform", "low": 0.5, "high": 2.0},
            "fault.phi_deg": {"dist": "choice", "values": [-30.0, 0.0, 30.0]},
            "noise.position": {"dist": "uniform", "low": 0.0, "high": 1e-3},
            "mismatch.m2": {"dist": "normal", "mean": 0.0, "std": 0.1},
        },
        "heatmap": ["fault.mass", "fault.t_on"],
        "worst": 2,
    } | changes
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def _rows(out: Path) -> pd.DataFrame:
    (d,) = list((out / "sweeps").iterdir())
    return read_shards(d)


def test_sampling_is_per_run_and_reproducible(tmp_path):
    cfg = SweepConfig.model_validate(yaml.safe_load(_sweep(tmp_path, runs=5).read_text()))
    a, b = sample_runs(cfg), sample_runs(cfg)
    assert a == b and len(a) == 5
    assert len({r["noise_seed"] for r in a}) == 5
    more = SweepConfig.model_validate(cfg.model_dump() | {"runs": 8})
    assert sample_runs(more)[:5] == a  # a run's draws depend only on its index
    g = SweepConfig.model_validate(
        cfg.model_dump()
        | {
            "dimensions": cfg.model_dump()["dimensions"]
            | {"fault.mass": {"dist": "grid", "values": [0.5, 1.0, 1.5]}},
            "heatmap": None,
        }
    )
    rg = sample_runs(g)
    assert len(rg) == 15 and sorted({r["params"]["fault.mass"] for r in rg}) == [0.5, 1.0, 1.5]


@pytest.mark.slow
def test_same_numbers_with_jobs_1_and_jobs_2(tmp_path):
    """The pool gives the in-process rows (a real Dask cluster: tests/test_dask_cluster.py)."""
    sw = _sweep(tmp_path)
    tables = {}
    for label, extra in (("j1", ["--jobs", "1"]), ("j2", ["--jobs", "2"])):
        out = tmp_path / label
        res = runner.invoke(app, ["sweep", str(sw), "--out", str(out), *extra, "--no-summarise"])
        assert res.exit_code == 0, res.output
        tables[label] = _rows(out)
    ref = tables["j1"]
    assert len(ref) == 12
    pd.testing.assert_frame_equal(
        ref.drop(columns="wall_time_s"), tables["j2"].drop(columns="wall_time_s")
    )


def test_large_sweeps_step_their_runs_in_lanes_with_the_same_rows(tmp_path, monkeypatch):
    """Below LANES_MIN_RUNS a sweep's loops keep the one-lane driver; at or above it they
    step several runs per call: the same rows, and the cache holds the lanes library."""
    from tiago_ftc.pipeline import sweep as sweep_mod
    from tiago_ftc.pipeline import workers

    sw = _sweep(tmp_path, runs=9, shard=9, duration=1.0, controllers=["complete-pio"])
    tables = {}
    for label, threshold in (("one", 10), ("lanes", 9)):
        monkeypatch.setattr(sweep_mod, "LANES_MIN_RUNS", threshold)
        monkeypatch.setattr(workers, "_LOOPS", {})  # this process's loops, built afresh
        monkeypatch.setenv("TIAGO_FTC_CACHE", str(tmp_path / f"cc-{label}"))
        out = tmp_path / label
        res = runner.invoke(app, ["sweep", str(sw), "--out", str(out), "--jobs", "1"])
        assert res.exit_code == 0, res.output
        tables[label] = _rows(out).drop(columns="wall_time_s")
        libs = [p.read_bytes() for p in (tmp_path / f"cc-{label}").glob("closed_loop*.so")]
        assert len(libs) == 1
        assert (b"tiago_ftc_lanes" in libs[0]) == (label == "lanes")
    assert len(tables["one"]) == 9
    pd.testing.assert_frame_equal(tables["one"], tables["lanes"])


@pytest.mark.slow
def test_killed_sweep_resumes_without_redoing_shards(tmp_path):
    sw = _sweep(tmp_path, name="resume", runs=24, shard=1, duration=20.0)
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "tiago_ftc.cli",
        "sweep",
        str(sw),
        "--out",
        str(out),
        "--jobs",
        "1",
        "--no-summarise",
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and len(list(out.glob("sweeps/*/shards/shard-*.csv"))) < 2:
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    shards = sorted(out.glob("sweeps/*/shards/shard-*.csv"))
    assert 2 <= len(shards) < 24
    mtimes = {p.name: p.stat().st_mtime_ns for p in shards}
    res = subprocess.run(cmd + ["--json"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    js = json.loads(res.stdout)
    assert js["skipped"] >= len(shards) and js["shards"] == 24
    for p in shards:
        assert p.stat().st_mtime_ns == mtimes[p.name]  # finished shards were not redone
    assert not list(out.rglob("*.tmp"))
    df = _rows(out)
    assert len(df) == 48 and sorted(df.run.unique()) == list(range(24))
    fresh = tmp_path / "fresh"
    assert (
        runner.invoke(
            app, ["sweep", str(sw), "--out", str(fresh), "--jobs", "1", "--no-summarise"]
        ).exit_code
        == 0
    )
    pd.testing.assert_frame_equal(
        df.drop(columns="wall_time_s"), _rows(fresh).drop(columns="wall_time_s")
    )


@pytest.mark.slow
def test_worst_case_scenario_reproduces_its_row(tmp_path):
    sw = _sweep(tmp_path, name="worst", runs=4, shard=2)
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(sw), "--out", str(out), "--jobs", "1", "--json"])
    assert res.exit_code == 0, res.output
    summary = json.loads(res.stdout)["summary"]
    assert set(summary["failure_rate"]) == {"complete-pio", "pid"}
    rows = _rows(out)
    for c, shares in summary["limits"].items():  # the share of runs with each limit flag
        mine = rows[rows.controller == c]
        assert set(shares) == {
            "limits_ok",
            "position_exceeded",
            "position_violated",
            "velocity_exceeded",
            "torque_saturated",
            "ts_box_left",
        }
        for flag, share in shares.items():
            assert share == pytest.approx(mine[flag].astype(bool).mean())
    for f in summary["figures"]:
        assert Path(f).is_file()
    w = summary["worst"]["pid"][0]
    sim = runner.invoke(
        app,
        [
            "simulate",
            "--scenario",
            w["scenario"],
            "--controller",
            "pid",
            "--out",
            str(tmp_path / "re"),
            "--json",
        ],
    )
    assert sim.exit_code == 0, sim.output
    run = json.loads(sim.stdout)["runs"][0]
    np.testing.assert_allclose(run["mse_deg2"], w["mse_deg2"], rtol=1e-9)
    again = runner.invoke(
        app, ["evaluate", "--out", str(next((out / "sweeps").iterdir())), "--json"]
    )
    assert again.exit_code == 0 and json.loads(again.stdout)["worst"]["pid"][0]["run"] == w["run"]


@pytest.mark.parametrize(
    "change, expected",
    [
        (
            {"dimensions": {"fault.colour": {"dist": "uniform", "low": 0, "high": 1}}},
            "unknown dimension",
        ),
        (
            {"dimensions": {"fault.mass": {"dist": "uniform", "low": 1.0, "high": 1.0}}},
            "empty range",
        ),
        ({"runs": -5}, "runs"),
        ({"dimensions": {"fault.mass": {"dist": "choice", "values": []}}}, "non-empty"),
    ],
)
def test_bad_sweep_exits_2_writing_nothing(tmp_path, change, expected):
    sw = _sweep(tmp_path, **change)
    d = yaml.safe_load(sw.read_text())
    d.pop("heatmap")
    sw.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(sw), "--out", str(out)])
    assert res.exit_code == 2, res.output
    assert expected in res.output and "Traceback" not in res.output
    assert not out.exists()


@pytest.mark.parametrize("address", ["tcp://127.0.0.1:1", "not-an-address"])
def test_unreachable_or_malformed_scheduler_exits_2(tmp_path, address):
    out = tmp_path / "out"
    res = runner.invoke(
        app, ["sweep", str(_sweep(tmp_path)), "--out", str(out), "--scheduler", address]
    )
    assert res.exit_code == 2, res.output
    assert "--scheduler" in res.output
    assert not out.exists()


@pytest.mark.slow
def test_ctrl_c_stops_a_sweep_within_two_seconds(tmp_path):
    """SIGINT to the process group: exit 130 within 2 s, 'stopping…', no traceback, shards kept."""
    from tests.conftest import interrupt_when

    exp = _sweep(tmp_path, name="long", runs=400, shard=10, duration=20.0)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "tiago_ftc.cli", "sweep", str(exp), "--out", str(out)]
    code, elapsed, err = interrupt_when(
        cmd + ["--jobs", "2"], lambda: bool(list(out.rglob("shards/*.csv")))
    )
    # 130, or death by SIGINT (a shell reports 130 too): CPython ends a `python -m` process
    # by SIGINT when the KeyboardInterrupt ended an exec of generated source, even if caught
    assert code in (130, -signal.SIGINT), err
    assert elapsed <= 2.0, elapsed
    assert "stopping" in err and "Traceback" not in err
    assert list(out.rglob("shards/*.csv"))  # the finished shards are kept


def test_hardware_dimensions_rebuild_the_loop_per_value(tmp_path):
    """hardware.latency_samples as a sweep dimension: each value runs its own loop, compiled
    with the others before the shards start (not by each worker as its shards meet it)."""
    sw = _sweep(
        tmp_path,
        name="hw",
        runs=1,
        shard=2,
        duration=4.0,
        controllers=["complete-pio"],
        dimensions={
            "hardware.latency_samples": {"dist": "grid", "values": [0.0, 1.0]},
            "hardware.encoder_counts_per_rev": {"dist": "grid", "values": [0.0, 4096.0]},
        },
        heatmap=["hardware.latency_samples", "hardware.encoder_counts_per_rev"],
    )
    out = tmp_path / "out"
    from tiago_ftc.pipeline.sweep import execute_sweep, plan_sweep

    # every loop the sampled hardware needs is compiled before the first shard, once
    phases, compiled = {}, []
    execute_sweep(
        plan_sweep(sw, out), jobs=1, on_phase=phases.__setitem__, on_compiled=compiled.append
    )
    assert phases["compile"] == 4 and len(set(compiled)) == 4
    rows = _rows(out)
    assert len(rows) == 4
    key = ["hardware.latency_samples", "hardware.encoder_counts_per_rev"]
    mse = rows.set_index(key).mse_theta1_deg2
    assert mse.nunique() == 4  # four distinct loops, four distinct results
    assert np.isfinite(rows.mse_theta2_deg2).all() and not rows.diverged.any()


def test_parquet_shards_round_trip_as_one_typed_dataset(tmp_path):
    """format: parquet — typed columns, the shard folder reads as one dataset, same rows as CSV."""
    import pyarrow.parquet as pq  # a dev dependency (the 'parquet' extra)

    rows = {}
    for fmt in ("csv", "parquet"):
        (tmp_path / fmt).mkdir()
        sw = _sweep(tmp_path / fmt, name=f"pq-{fmt}", runs=3, shard=2, duration=2.0, format=fmt)
        out = tmp_path / fmt / "out"
        summarise = [] if fmt == "parquet" else ["--no-summarise"]
        res = runner.invoke(app, ["sweep", str(sw), "--out", str(out), "--jobs", "1", *summarise])
        assert res.exit_code == 0, res.output
        rows[fmt] = _rows(out)
    (d,) = list((tmp_path / "parquet" / "out" / "sweeps").iterdir())
    files = sorted((d / "shards").glob("*.parquet"))
    assert len(files) == 2 and not list((d / "shards").glob("*.csv"))
    table = pq.read_table(d / "shards")  # the folder as one dataset
    assert table.num_rows == 6
    schema = {f.name: str(f.type) for f in table.schema}
    assert schema["run"] == "int64" and schema["diverged"] == "bool"
    assert schema["controller"] in ("string", "large_string")
    assert schema["mse_theta1_deg2"] == "double"
    assert all(pq.read_schema(f).equals(pq.read_schema(files[0])) for f in files)
    a, b = rows["csv"].drop(columns="wall_time_s"), rows["parquet"].drop(columns="wall_time_s")
    assert list(a.columns) == list(b.columns)
    for c in a.columns:
        if a[c].dtype.kind == "f":
            np.testing.assert_allclose(a[c], b[c], rtol=1e-11, atol=0, err_msg=c)
        else:
            assert (a[c].to_numpy() == b[c].to_numpy()).all(), c
    assert (d / "summary" / "percentiles.parquet").is_file()


def _shard_against_single_runs(tmp_path: Path, sw: Path, first: int, last: int):
    """Run the sweep file ``sw``'s runs ``first:last`` as one shard and, one by one, through the per-run
    path (simulate → table → pandas metrics and limit flags); every row must equal its run's
    metrics to 1e-12. Returns the shard's rows and how many runs diverged."""
    from tiago_ftc.config.controller import ControllerConfig, required_variants
    from tiago_ftc.config.scenario import ScenarioConfig
    from tiago_ftc.config.sweep import apply_parameters
    from tiago_ftc.pipeline.sweep import plan_sweep
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
    from tiago_ftc.pipeline.workers import ShardTask, build_loop, run_metrics, run_shard
    from tiago_ftc.sim.run import loop_spec, simulate

    plan = plan_sweep(sw, tmp_path / "out")
    ctrls = [ControllerConfig.model_validate(c) for c in plan.controllers]
    stored = ensure_synthesis(
        robot=plan.robot,
        synthesis=plan.synthesis,
        variants=required_variants(plan.synthesis, ctrls),
        out=tmp_path / "out",
    )
    base = ScenarioConfig.model_validate(plan.base)
    specs = [loop_spec(plan.robot, plan.synthesis, base, c, stored.result) for c in ctrls]
    runs = plan.runs[first:last]
    got = run_shard(
        ShardTask(shard=0, runs=runs, base=plan.base, specs=specs, duration=plan.config.duration)
    )
    assert len(got["rows"]) == len(runs) * len(ctrls)
    diverged = 0
    for row in got["rows"]:
        spec = specs[[c.name for c in ctrls].index(row["controller"])]
        r = runs[row["run"] - first]
        scen = ScenarioConfig.model_validate(
            apply_parameters(plan.base, r["params"], r["noise_seed"], plan.config.duration)
        )
        res = simulate(build_loop(spec), scen, robot=spec.plant_robot, controller=row["controller"])
        ref = run_metrics(res)
        diverged += ref["diverged"]
        for k, v in ref.items():
            if isinstance(v, bool):
                assert row[k] is v, (row["run"], row["controller"], k)
            elif np.isnan(v):
                assert np.isnan(row[k]), (row["run"], row["controller"], k)
            else:
                assert abs(row[k] - v) <= 1e-12 * max(1.0, abs(v)), (row["run"], k, row[k], v)
    return got["rows"], diverged


def test_batched_metrics_equal_the_per_run_metrics(tmp_path):
    """A 20-run shard of the robustness campaign (two controllers, one diverging run) through
    one compiled call per controller and metrics vectorised over the runs: every row equals the
    per-run path (simulate → table → pandas metrics and limit flags) to 1e-12."""
    root = Path(__file__).resolve().parents[1]
    d = yaml.safe_load((root / "experiments" / "robustness.yaml").read_text())
    d |= {
        "controllers": ["complete-pio", "pid"],
        "runs": 50,
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
    }
    sw = tmp_path / "batch.yaml"
    sw.write_text(yaml.safe_dump(d))
    rows, diverged = _shard_against_single_runs(tmp_path, sw, 30, 50)  # run 43 (2.9 kg) diverges
    assert [r["run"] for r in rows[:4]] == [30, 30, 31, 31]
    assert diverged >= 1  # the truncated-run path was exercised
    # every run passes a position limit (the reference runs to it); only some by more than
    # the tracking tolerance, which is what limits_ok counts
    assert {r["position_exceeded"] for r in rows} == {True}
    assert {r["limits_ok"] for r in rows} == {False, True}


def test_a_recorded_reference_sweeps_like_a_single_run(tmp_path):
    """The planner trajectory of look-around (a table reference, the plant starting on it),
    masses, orientations and the trajectory's speed varied (so every run has a reference of
    its own in the batch): the shard's rows equal the single runs' metrics."""
    sw = _sweep(
        tmp_path,
        name="look-around",
        scenario=str(CONFIG_ROOT / "scenarios" / "look-around.yaml"),
        controllers=["complete-pio"],
        runs=4,
        seed=3,
        duration=16.0,
        dimensions={
            "fault.mass": {"dist": "uniform", "low": 0.0, "high": 1.5},
            "fault.phi_deg": {"dist": "uniform", "low": -40.0, "high": 40.0},
            "initial.theta2_deg": {"dist": "uniform", "low": -5.0, "high": 5.0},
            "reference.time_scale": {"dist": "uniform", "low": 0.8, "high": 1.3},
        },
        heatmap=None,
    )
    rows, diverged = _shard_against_single_runs(tmp_path, sw, 0, 4)
    assert diverged == 0 and len({r["mse_theta2_deg2"] for r in rows}) == 4


def test_save_traces_keeps_whole_runs_beside_the_rows(tmp_path):
    """--save-traces N: the first N runs also keep their trace (a thesis run's columns); its MSE
    is the row's. Run right after the plain sweep (its shards finished, none traced), the
    shards that hold those runs run again and write the traces; the rows stay the same."""
    sw = _sweep(tmp_path, name="traces", runs=3, shard=2, duration=2.0)
    out = tmp_path / "out"
    plain = ["sweep", str(sw), "--out", str(out), "--jobs", "1", "--no-summarise"]
    assert runner.invoke(app, plain).exit_code == 0
    (d,) = list((out / "sweeps").iterdir())
    before = read_shards(d)
    assert not (d / "traces").exists()
    res = runner.invoke(
        app,
        [
            "sweep",
            str(sw),
            "--out",
            str(out),
            "--jobs",
            "1",
            "--no-summarise",
            "--save-traces",
            "2",
        ],
    )
    assert res.exit_code == 0, res.output
    (d,) = list((out / "sweeps").iterdir())
    files = sorted(p.name for p in (d / "traces").iterdir())
    assert files == [f"run-{i:05d}-{c}.csv" for i in (0, 1) for c in ("complete-pio", "pid")]
    timing = [c for c in before.columns if c.endswith("time_s")]  # the wall clock's, not results
    pd.testing.assert_frame_equal(read_shards(d).drop(columns=timing), before.drop(columns=timing))
    assert "1 reused" in res.output  # the shard without a traced run is not run again
    rows = read_shards(d).set_index(["run", "controller"])
    tr = pd.read_csv(d / "traces" / "run-00001-pid.csv")
    assert {"t", "theta1", "f2_hat", "xhat4"} <= set(tr.columns)
    mse = float(np.mean(np.rad2deg(tr.theta2 - tr.theta2_des) ** 2))
    assert mse == pytest.approx(rows.loc[(1, "pid"), "mse_theta2_deg2"], rel=1e-6)


@pytest.mark.parametrize(
    "scenario, dims, expected",
    [
        ("leaning-person", ["fault.phi_deg"], "its phi_deg column"),
        ("leaning-person", ["fault.t_on"], "no effect on a 'table' force profile"),
        ("leaning-person", ["fault.mass"], "would replace the base scenario's 'table'"),
        ("time-varying-force", ["fault.magnitude"], "'scenario2' force profile by a trapezoid"),
        ("time-varying-force", ["fault.duration"], "the base profile is 'scenario2'"),
        ("no-fault", ["fault.t_on"], "sweep fault.mass or fault.magnitude too"),
    ],
)
def test_a_fault_dimension_the_base_cannot_take_is_refused(scenario, dims, expected):
    """A dimension that would do nothing to the base's force profile (a table's onset, its own
    orientation column) or silently replace it is a bad input, not a sweep of nothing."""
    from tiago_ftc.config.sweep import apply_parameters

    base = json.loads(load_scenario(scenario).model_dump_json())
    with pytest.raises(ValueError, match=re.escape(expected)):
        apply_parameters(base, {d: 1.0 for d in dims}, 0, None)


def test_fault_dimensions_the_base_takes_are_applied():
    from tiago_ftc.config.sweep import apply_parameters

    nf = json.loads(load_scenario("no-fault").model_dump_json())
    s = apply_parameters(nf, {"fault.mass": 0.3, "fault.t_on": 4.0}, 0, None)
    mag = s["fault"]["magnitude"]
    assert (mag["kind"], mag["mass"], mag["t_on"]) == ("trapezoid", 0.3, 4.0)
    tvf = json.loads(load_scenario("time-varying-force").model_dump_json())
    assert apply_parameters(tvf, {"fault.t_on": 25.0}, 0, None)["fault"]["magnitude"]["t_on"] == 25
    lean = json.loads(load_scenario("leaning-person").model_dump_json())
    assert apply_parameters(lean, {"mismatch.m2": 0.1}, 0, None)["mismatch"]["m2"] == 0.1


def test_applying_a_run_leaves_the_base_scenario_as_it_was():
    """apply_parameters copies only what a parameter may change (a recorded reference's
    samples are shared, not copied per run): every dimension, applied to each base that takes
    it, leaves the base equal to its snapshot and gives a scenario that validates."""
    import copy

    from tiago_ftc.config.scenario import ScenarioConfig
    from tiago_ftc.config.sweep import DIMENSIONS, apply_parameters

    value = {"hardware.encoder_counts_per_rev": 4096.0, "hardware.latency_samples": 1.0}
    for name in ("look-around", "leaning-person", "mass-on-top-hw-servo"):
        base = json.loads(load_scenario(name).model_dump_json())
        snapshot = copy.deepcopy(base)
        for key in DIMENSIONS:
            params = {key: value.get(key, 1.25)}
            try:
                s = apply_parameters(base, params, 3, 8.0)
            except ValueError:  # a dimension this base cannot take (refused at plan time)
                continue
            ScenarioConfig.model_validate(s)
            s["name"] = "changed"  # what the worst-case writer does to its copy
            assert base == snapshot, (name, key)
        t = apply_parameters(base, {"reference.time_scale": 2.0, "mismatch.L": 0.1}, 1, None)
        assert t["reference"]["time_scale"] == 2.0 and t["mismatch"]["L"] == 0.1
        assert base["reference"]["time_scale"] == 1.0 and base == snapshot


def test_cli_refuses_a_dimension_the_base_scenario_cannot_take(tmp_path):
    dims = {"fault.t_on": {"dist": "uniform", "low": 1.0, "high": 2.0}}
    sw = _sweep(tmp_path, scenario="leaning-person", dimensions=dims, heatmap=None)
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(sw), "--out", str(out), "--json"])
    assert res.exit_code == 2, res.output
    err = json.loads(res.stdout)
    assert err["key_path"] == "dimensions" and "no effect on a 'table'" in err["error"]
    assert not out.exists()


@pytest.mark.parametrize(
    ("scenario", "scale", "match"),
    [
        ("no-fault", 30.0, "reference.time_scale up to 30: the reference of scenario"),
        ("step", 1.5, "reference.time_scale has no effect on a step reference"),
    ],
)
def test_a_time_scale_the_reference_cannot_take_is_refused(tmp_path, scenario, scale, match):
    """30× the thesis's pan sine leaves the 3 rad/s limit (exit 2 before any work, naming the
    dimension); a step has no clock to scale."""
    sw = _sweep(
        tmp_path,
        scenario=scenario,
        dimensions={"reference.time_scale": {"dist": "grid", "values": [1.0, scale]}},
        heatmap=None,
    )
    out = tmp_path / "out"
    res = runner.invoke(app, ["sweep", str(sw), "--out", str(out)])
    assert res.exit_code == 2, res.output
    assert match in " ".join(res.output.split())
    assert not out.exists()


def test_swept_dimensions_are_labelled_with_their_units():
    """A figure axis of a swept dimension carries the unit its definition gives
    (config.sweep.DIMENSIONS); a relative or unknown dimension carries none."""
    from tiago_ftc.config.sweep import DIMENSIONS
    from tiago_ftc.pipeline.sweep_summary import _axis_label

    assert _axis_label("fault.mass") == "fault.mass [kg]"
    assert _axis_label("fault.phi_deg") == "fault.phi_deg [deg]"
    assert _axis_label("initial.dtheta1") == "initial.dtheta1 [rad/s]"
    assert _axis_label("mismatch.L") == "mismatch.L"  # a relative error
    assert _axis_label("reference.time_scale") == "reference.time_scale"  # a factor (×)
    assert _axis_label("not.a.dimension") == "not.a.dimension"
    for dim, meaning in DIMENSIONS.items():
        if " — " in meaning and not meaning.startswith("×"):
            assert _axis_label(dim).endswith(f"[{meaning.split(' — ')[0]}]")


def test_first_failure_figures_share_one_definition():
    """ "≥ 50 % failing from" is a failed run's value, never below the first failing one (a bin
    edge could be: the contradiction a user found)."""

    from tiago_ftc.pipeline.sweep_summary import _first_failing

    mass = np.linspace(0.0, 0.1, 41)
    failed = mass >= 0.0362  # the second bin [0.01, 0.02) … holds no failure; bin 4 is mixed
    df = pd.DataFrame({"controller": "pid", "fault.mass": mass, "failed": failed})
    ff = _first_failing(df, "fault.mass")["pid"]
    assert ff["smallest_failing"] == pytest.approx(mass[failed].min())
    assert ff["half_failing_from"] >= ff["smallest_failing"]
    assert ff["half_failing_from"] in set(mass[failed])
