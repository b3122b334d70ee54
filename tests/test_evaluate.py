"""Evaluate stage and batch: metrics with known answers, synthetic runs, end to end, resume."""

from __future__ import annotations

import base64
import html as html_lib
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT, default_config_path, load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.evaluate.metrics import (
    cumulative_abs_error,
    estimation_error,
    mse_deg2,
    observer_error,
    reconstruct_force,
    state_maxima,
)
from tiago_ftc.model.dynamics import HeadDynamics, force_vector
from tiago_ftc.pipeline.run_store import read_trace, resolved_inputs, write_manifest, write_run
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.run import RunResult

LOG_COLUMNS = LoopLayout((), n_premises=2, n_rules=4, substeps=6).log_columns

runner = CliRunner()


def test_mse_and_cumulative_error_known_answers():
    t = np.linspace(0, 1, 101)
    des = np.zeros_like(t)
    theta = np.full_like(t, np.deg2rad(2.0))
    assert mse_deg2(theta, des) == pytest.approx(4.0)
    a, c = cumulative_abs_error(theta, des)
    np.testing.assert_allclose(a, 2.0)
    assert c[-1] == pytest.approx(2.0) and c[0] == pytest.approx(2.0 / 101)
    s = np.deg2rad(3.0) * np.sin(2 * np.pi * 5 * np.arange(1000) / 1000)
    assert mse_deg2(s, np.zeros(1000)) == pytest.approx(4.5, rel=1e-9)  # A²/2


def test_estimation_error_known_answers():
    f = np.concatenate([np.zeros(10), np.full(10, 2.0), np.full(10, 0.1)])
    f_hat = f * 1.1  # 10 % everywhere
    e = estimation_error(f, f_hat)
    assert e["mean_pct"] == pytest.approx(10.0) and e["max_pct"] == pytest.approx(10.0)
    assert e["samples"] == 10  # 0.1 < 10 % of the peak 2.0 is left out
    assert e["peak_normalised_pct"] == pytest.approx(10.0)
    none = estimation_error(np.zeros(5), np.ones(5))
    assert none["mean_pct"] is None and none["peak_normalised_pct"] is None
    o = observer_error(np.zeros(4), np.array([1.0, -1.0, 1.0, -1.0]))
    assert o == {"rms": 1.0, "max": 1.0}
    assert state_maxima({"a": np.array([-3.0, 2.0])}) == {"a": 3.0}


def test_force_reconstruction_inverts_fault_torques():
    dyn = HeadDynamics.default()
    rng = np.random.default_rng(4)
    q = np.column_stack([rng.uniform(-1, 1, 50), rng.uniform(0.3, 0.7, 50)])
    mag = rng.uniform(1, 5, 50)
    phi = rng.uniform(-0.7, 0.7, 50)
    f = np.array(
        [dyn.fault_torques(qq, force_vector(m, p)) for qq, m, p in zip(q, mag, phi, strict=True)]
    )
    J = np.array([dyn.fault_jacobian(qq) for qq in q])
    m_hat, phi_hat = reconstruct_force(J, f, "x")
    np.testing.assert_allclose(m_hat, mag, rtol=1e-9)
    np.testing.assert_allclose(phi_hat, phi, atol=1e-9)


def _synthetic_run(out: Path, scenario: str, controller: str, fault: float, err_deg: float):
    """Store a synthetic run of the 'synthetic' experiment, with real configs in its record."""
    n = 200
    t = np.arange(n) * 0.01
    d = pd.DataFrame(0.0, index=range(n), columns=["t", *LOG_COLUMNS])
    d["t"] = t
    d["theta1_des"] = 0.1 * np.sin(t)
    d["theta1"] = d.theta1_des + np.deg2rad(err_deg)
    d["theta2_des"] = 0.2 * np.sin(t)
    d["theta2"] = d.theta2_des
    d["f2"] = fault
    d["f2_hat"] = 0.95 * fault
    d["dtheta1_hat"] = 0.01
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    synth = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    resolved = resolved_inputs(
        robot, synth, load_scenario(scenario), load_controller(controller), 0, 2.0, "none"
    )
    res = RunResult(scenario, controller, d, False, None, 0.0, 0.0, n, 0)
    rec, _, _ = write_run(out, "synthetic", res, resolved)
    return {"scenario": scenario, "controller": controller, "key": rec.key}


def test_evaluate_on_small_synthetic_runs(tmp_path):
    runs = [
        _synthetic_run(tmp_path, "mass-on-top", "complete-pio", 0.4, 0.5),
        _synthetic_run(tmp_path, "no-fault", "complete-pio", 0.0, 0.1),
        {"scenario": "step", "controller": "tuning-stable", "key": "never-stored"},
    ]
    write_manifest(
        tmp_path,
        "synthetic",
        {"name": "synthetic", "title": "t", "report": {"thesis_comparison": True}, "runs": runs},
    )
    res = runner.invoke(app, ["evaluate", "--out", str(tmp_path), "--json"])
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert js["missing"] == ["step/tuning-stable"]
    tmp_path = tmp_path / "synthetic"
    mse = pd.read_csv(tmp_path / "tables" / "mse.csv")
    row = mse[(mse.scenario == "mass-on-top") & (mse.joint == "theta1")].iloc[0]
    assert row.mse_deg2 == pytest.approx(0.25, rel=1e-6)
    assert row.thesis_complete_mse_deg2 == pytest.approx(0.2672)
    est = pd.read_csv(tmp_path / "tables" / "estimation_error.csv")
    e2 = est[(est.scenario == "mass-on-top") & (est.torque == "f2")].iloc[0]
    assert e2.mean_pct == pytest.approx(5.0, rel=1e-6) and e2.thesis_mean_pct == pytest.approx(
        11.11
    )
    assert np.isnan(est[(est.scenario == "mass-on-top") & (est.torque == "f1")].iloc[0].mean_pct)
    obs = pd.read_csv(tmp_path / "tables" / "observer_error.csv")
    assert obs.rms_rad_s.iloc[0] == pytest.approx(0.01)
    assert (tmp_path / "report.md").is_file() and (tmp_path / "report.html").is_file()


def test_an_up_to_date_evaluation_reads_no_trace(tmp_path, monkeypatch):
    """Whether the stored evaluation is current is decided from the runs' sidecars alone: a
    second evaluate parses no CSV; a changed experiment makes it read the traces and evaluate
    anew."""
    from tiago_ftc.pipeline import evaluation

    runs = [_synthetic_run(tmp_path, "mass-on-top", "complete-pio", 0.4, 0.5)]
    manifest = {"name": "synthetic", "title": "t", "report": {}, "runs": runs}
    write_manifest(tmp_path, "synthetic", manifest)
    args = ["evaluate", "--out", str(tmp_path), "--json"]
    assert runner.invoke(app, args).exit_code == 0
    real_read_trace = evaluation.read_trace

    def no_csv(*a, **k):
        raise AssertionError("a trace was parsed")

    monkeypatch.setattr(evaluation, "read_trace", no_csv)
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["cached"] is True
    # the experiment changed (its title is part of the evaluation's key): the evaluation is
    # stale and reads the traces again
    write_manifest(tmp_path, "synthetic", manifest | {"title": "another title"})
    with pytest.raises(AssertionError, match="a trace was parsed"):
        evaluation.evaluate_experiment(out=tmp_path, experiment="synthetic")
    monkeypatch.setattr(evaluation, "read_trace", real_read_trace)
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["cached"] is False


def test_evaluate_without_runs_exits_2(tmp_path):
    res = runner.invoke(app, ["evaluate", "--out", str(tmp_path)])
    assert res.exit_code == 2
    assert "no runs" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "tables").exists()


def _experiment(tmp_path: Path, duration: float, controllers: list[str] | None = None) -> Path:
    """The thesis experiment with absolute config paths (optionally fewer tracking controllers)."""
    d = yaml.safe_load((CONFIG_ROOT.parent / "experiments" / "thesis.yaml").read_text())
    d["robot"] = str(CONFIG_ROOT / "robot" / "tiago_head.yaml")
    d["synthesis"] = str(CONFIG_ROOT / "synthesis" / "thesis.yaml")
    d["duration"] = duration
    # The servo ablation's other two variants compile two loops each and add nothing to what
    # this end-to-end test checks (make run has them).
    d["runs"] = [
        g
        for g in d["runs"]
        if g["scenario"] not in ("mass-on-top-hw-servo-noff", "mass-on-top-hw-servo-raw")
    ]
    for g in d["runs"]:
        if "plant" in g:
            g["plant"] = str(CONFIG_ROOT / "robot" / Path(g["plant"]).name)
        if controllers is not None and g["scenario"] != "step":
            g["controllers"] = list(controllers)
    p = tmp_path / "exp.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def _check_html_images(html_path: Path) -> int:
    html = html_path.read_text()
    srcs = re.findall(r"<img [^>]*src='([^']+)'", html)
    for s in srcs:
        assert s.startswith("data:image/png;base64,")
        assert base64.b64decode(s.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    return len(srcs)


def _n_runs(exp: Path) -> int:
    d = yaml.safe_load(exp.read_text())
    return sum(len(g["controllers"]) for g in d["runs"])


@pytest.fixture(scope="module")
def thesis_batch(tmp_path_factory):
    """The thesis experiment at 2 s per run, run once for every test that reads it."""
    tmp = tmp_path_factory.mktemp("batch")
    exp = _experiment(tmp, 2.0)
    out = tmp / "out"
    res = runner.invoke(app, ["run", str(exp), "--out", str(out), "--jobs", "2", "--json"])
    assert res.exit_code == 0, res.output
    return exp, out, json.loads(res.stdout)


@pytest.mark.slow
def test_batch_end_to_end_2s(thesis_batch):
    exp, out, js = thesis_batch
    assert len(js["runs"]) == _n_runs(exp) and not any(r["skipped"] for r in js["runs"])
    assert all(r["steps"] == 200 for r in js["runs"])
    out = out / "thesis"
    for t in (
        "summary",
        "mse",
        "estimation_error",
        "step_maxima",
        "observer_error",
        "limits",
        "hardware",
        "premise_bounds",
    ):
        assert (out / "tables" / f"{t}.csv").is_file(), t
    hw = pd.read_csv(out / "tables" / "hardware.csv")
    assert {"effects", "chatter1_Nm", "f_mean_pct", "f_best_pct", "base_scenario"} <= set(
        hw.columns
    )
    assert (hw.effects == "ideal").any() and (hw.effects != "ideal").any()
    assert len(list((out / "figures").glob("*.png"))) >= 16
    assert len(list((out / "figures").glob("*.pdf"))) >= 16
    assert js["evaluation"]["missing"] == []
    # the phases' wall times add up to the command's own (setup is what precedes synthesis)
    phases = js["phases_s"]
    assert set(phases) == {"setup", "synthesis", "compile", "runs"}
    assert all(v >= 0 for v in phases.values())
    assert sum(phases.values()) == pytest.approx(js["wall_time_s"], abs=0.05)
    assert set(js["evaluation"]["phases_s"]) == {"load", "tables", "figures", "report"}
    assert _check_html_images(out / "report.html") >= 16
    md = (out / "report.md").read_text()
    for f in (out / "figures").glob("*.png"):
        assert f"figures/{f.name}" in md
    mse = pd.read_csv(out / "tables" / "mse.csv")
    assert {"reference", "limits_ok", "like_for_like", "ratio_to_thesis"} <= set(mse.columns)
    assert set(mse.reference) == {"pose", "trajectory"}
    like = mse[mse.like_for_like]
    assert set(like.controller) == {
        "complete-pose",
        "complete-literal-pose",
        "no-integral-pose",
        "pid-pose",
    }
    # every row beyond the tolerance gives its measured cause; a PDC row also what its design
    # says: the slowest pole (the synthesis summary's own number) against α, and that the
    # thesis's printed eq. 4.6 makes it the analytic centre (no active constraint)
    (summary,) = (out.parent / "synthesis").glob("*/summary.json")
    designs = json.loads(summary.read_text())["controllers"]
    slowest = designs["weighted-bryson-printed"]["pole_real_range"]
    rows = [ln for ln in md.splitlines() if ln.startswith("- complete-pose ")]
    assert rows, "no complete-pose row beyond the tolerance in a 2 s run"
    # the first half's MSE, recomputed from the stored trace
    tr = read_trace(out / "runs" / "no-fault" / "complete-pose.parquet")
    half = len(tr) // 2
    row = mse[(mse.scenario == "no-fault") & (mse.controller == "complete-pose")]
    for j in (1, 2):
        e = np.rad2deg(tr[f"theta{j}"][:half] - tr[f"theta{j}_des"][:half])
        got = row[row.joint == f"theta{j}"].mse_first_half_deg2.item()
        assert got == pytest.approx(float(np.mean(e**2)), rel=1e-6)
        # the joint's reached speed, whole run and first half (what the thesis reports)
        v = np.abs(tr[f"dtheta{j}"].to_numpy())
        r = row[row.joint == f"theta{j}"]
        assert r.peak_velocity_rad_s.item() == pytest.approx(v.max(), rel=1e-5)  # %.6g table
        assert r.peak_velocity_first_half_rad_s.item() == pytest.approx(v[:half].max(), rel=1e-5)
    assert row.first_half_s.iloc[0] == pytest.approx(tr.t[half])
    for ln in rows:
        assert "Our error fits e ≈" in ln
        assert "Over the first 1 s of the run the MSE is" in ln
        assert f"slowest closed-loop pole at Re z = {slowest[1]:.4f}" in ln
        assert "α = 0.993; the analytic centre of its LMIs" in ln
        assert "active constraint (LMI slack" not in ln
    assert not any("Its design" in ln for ln in md.splitlines() if ln.startswith("- pid-pose "))
    again = json.loads(
        runner.invoke(app, ["run", str(exp), "--out", str(out.parent), "--json"]).stdout
    )
    assert all(r["skipped"] for r in again["runs"]) and again["synthesis"]["cached"]
    assert again["evaluation"]["cached"]


@pytest.mark.slow
def test_figures_drawn_by_workers_equal_figures_drawn_in_process(thesis_batch):
    """The batch drew its figures in two worker processes (one task per figure): drawing three
    of them again in this process (a table figure, the pole maps, a time series) gives the
    same PNG and PDF bytes."""
    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate.evaluation import EvaluatedRun, evaluate_runs
    from tiago_ftc.pipeline.evaluation import FigureTask, draw_figures
    from tiago_ftc.pipeline.run_store import read_manifest, read_run

    _, out, _ = thesis_batch
    figs = out / "thesis" / "figures"
    manifest = read_manifest(out, "thesis")
    spec = ReportSpec.model_validate(manifest["report"])
    kinds = {"mse_vs_thesis", "pole_maps", "states"}
    chosen = [f for f in spec.figures if f.kind in kinds]
    chosen = [next(f for f in chosen if f.kind == k) for k in sorted(kinds)]
    before = {p.name: p.read_bytes() for p in sorted(figs.iterdir())}
    stored = {
        (r["scenario"], r["controller"]): EvaluatedRun.from_record(
            *read_run(out, "thesis", r["scenario"], r["controller"])
        )
        for r in manifest["runs"]
    }
    tables = evaluate_runs(stored, spec=spec, designs=None, with_figures=False).tables
    runs = sorted({(f.scenario, c) for f in chosen if f.kind == "states" for c in f.controllers})
    task = FigureTask(
        out,
        "thesis",
        [f.model_dump(mode="json") for f in chosen],
        runs,
        tables,
        out / "synthesis" / manifest["synthesis_hash"],
    )
    images = draw_figures(task)
    assert sorted(images) == sorted(f.stem for f in chosen)
    after = {p.name: p.read_bytes() for p in sorted(figs.iterdir())}
    assert before == after
    for f in chosen:
        assert images[f.stem] == before[f"{f.stem}.png"]
    # The pole maps are copied from the synthesis folder, not drawn again: drawing them from
    # the stored designs gives those very bytes.
    from tiago_ftc.evaluate.evaluation import build_figure
    from tiago_ftc.pipeline.figures import png_bytes
    from tiago_ftc.pipeline.synthesis_store import load_synthesis

    pole = next(f for f in chosen if f.kind == "pole_maps")
    designs = load_synthesis(task.synthesis_dir)
    drawn = png_bytes(build_figure(pole, {}, designs, tables))
    assert drawn == before[f"{pole.stem}.png"]
    # The workers start on the figures that plot no table before the tables exist: every such
    # figure of the report builds without them, and gives the batch's bytes.
    import matplotlib.pyplot as plt

    from tiago_ftc.evaluate.evaluation import TABLE_FIGURE_KINDS

    for f in spec.figures:
        if f.kind in TABLE_FIGURE_KINDS:
            continue
        fig = build_figure(f, stored, designs, {})
        if f.kind == "states":
            assert png_bytes(fig) == before[f"{f.stem}.png"]
        if fig is not None:
            plt.close(fig)


def _independent_flags(d: pd.DataFrame, robot: RobotConfig, lower, upper, z) -> dict:
    """The four limit flags recomputed from a run's own samples, without the library."""
    q = np.rad2deg(d[["theta1", "theta2"]].to_numpy())
    lo = np.array([j.limits.position_deg[0] for j in robot.joints])
    hi = np.array([j.limits.position_deg[1] for j in robot.joints])
    v = np.array([j.limits.velocity for j in robot.joints])
    return {
        "position_exceeded": bool(((q < lo) | (q > hi)).any()),
        "velocity_exceeded": bool((np.abs(d[["dtheta1", "dtheta2"]].to_numpy()) > v).any()),
        "torque_saturated": bool(
            (np.abs(d[["tau1", "tau2"]].to_numpy()) >= robot.torque_limit * (1 - 1e-9)).any()
        ),
        "ts_box_left": bool(((z < lower) | (z > upper)).any()),
    }


@pytest.mark.slow
def test_every_runs_limit_flags_agree_with_its_samples(thesis_batch):
    """The sidecar's ``limits`` is what the run's own CSV says (docs/fidelity.md)."""
    from tiago_ftc.pipeline.synthesis_store import load_synthesis

    _, out, js = thesis_batch
    designs = load_synthesis(out / "synthesis" / js["synthesis"]["hash"])
    prem = designs.ts_model.premises
    lower = np.array([p.lower for p in prem])
    upper = np.array([p.upper for p in prem])
    n_flagged = 0
    for side in sorted((out / "thesis" / "runs").glob("*/*.json")):
        rec = json.loads(side.read_text())
        d = read_trace(side.with_suffix(".parquet"))
        robot = RobotConfig.model_validate(rec["resolved_config"]["robot"])
        x = d[["dtheta1", "dtheta2", "theta1", "theta2"]].to_numpy()
        z = np.column_stack([p(x) for p in prem])
        want = _independent_flags(d, robot, lower, upper, z)
        lim = rec["limits"]
        got = {k: lim[k] for k in want}
        assert got == want, side
        assert lim["ok"] == (not any(want.values()))
        # the worst values are samples of the run, at their stated times
        for key, col_deg in (("position", True), ("velocity", False), ("torque", False)):
            e = lim[key]
            k = int(np.argmin(np.abs(d.t.to_numpy() - e["t_s"])))
            v = d[e["channel"]].iloc[k]
            assert (np.rad2deg(v) if col_deg else v) == pytest.approx(e["value"], rel=1e-6)
        n_flagged += not lim["ok"]
    assert n_flagged >= 1  # the step tests exceed the velocity limit: the flags do fire


@pytest.mark.slow
def test_report_renders_in_headless_chromium(thesis_batch, tmp_path):
    """Every image of report.html decodes and is visible in a real browser, each shown at least
    at 60 % of its natural width (legible); the verdict, contents and summary are there."""
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        # .ci/run installs Debian's chromium and sets TIAGO_FTC_REQUIRE_BROWSER=1: there the
        # test can never be skipped; a user's machine without a browser skips it, saying why
        assert not os.environ.get("TIAGO_FTC_REQUIRE_BROWSER"), (
            "TIAGO_FTC_REQUIRE_BROWSER is set but no chromium is on PATH"
        )
        pytest.skip("no chromium on PATH (apt-get install chromium); .ci/run requires it")
    _, out, _ = thesis_batch
    page = (out / "thesis" / "report.html").read_text()
    probe = """<script>
window.addEventListener('load', () => {
  const imgs = Array.from(document.images);
  const bad = imgs.filter(i => !(i.complete && i.naturalWidth > 0 && i.naturalHeight > 0
      && i.getBoundingClientRect().width > 100 && i.getBoundingClientRect().height > 50
      && getComputedStyle(i).visibility !== 'hidden' && getComputedStyle(i).display !== 'none'));
  const narrow = imgs.filter(i => i.getBoundingClientRect().width < 0.6 * i.naturalWidth)
      .map(i => [i.alt.slice(0, 40), i.getBoundingClientRect().width, i.naturalWidth]);
  const s = document.getElementById('summary');
  const rows = s ? s.querySelectorAll('tr').length : 0;
  const r = document.createElement('pre'); r.id = 'probe';
  r.textContent = JSON.stringify({n: imgs.length, bad: bad.map(i => i.alt), narrow: narrow,
      verdict: !!document.querySelector('p.verdict'),
      contents: document.querySelectorAll('#contents a').length, summary_rows: rows,
      summary_visible: !!s && s.getBoundingClientRect().height > 0});
  document.body.appendChild(r);
});
</script></body>"""
    probed = tmp_path / "report_probe.html"
    probed.write_text(page.replace("</body>", probe))
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"]
    flags += [f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=10000"]
    dom = subprocess.run(
        [chromium, *flags, "--window-size=1280,2400", "--dump-dom", probed.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
    )
    m = re.search(r'<pre id="probe">(.*?)</pre>', dom.stdout, re.S)
    assert m, dom.stderr[-2000:]
    result = json.loads(html_lib.unescape(m.group(1)))
    assert result["n"] >= 16 and result["bad"] == []
    assert result["narrow"] == []  # at a 1280 px window
    assert result["verdict"] and result["contents"] >= 8
    assert result["summary_visible"] and result["summary_rows"] >= 5
    shot = tmp_path / "report.png"
    subprocess.run(
        [chromium, *flags, "--window-size=1280,2400", f"--screenshot={shot}", probed.as_uri()],
        capture_output=True,
        timeout=120,
    )
    assert shot.is_file() and shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_experiment_exits_2(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(
        yaml.safe_dump(
            {
                "name": "x",
                "runs": [{"scenario": "no-fault", "controllers": ["nope"]}],
                "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
                "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
            }
        )
    )
    res = runner.invoke(app, ["run", str(p), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and "complete-pio" in res.output
    assert not (tmp_path / "o").exists()
    # a controller of the user's own whose tuning the synthesis config lacks: the experiment
    # file and the key path are named
    ctrl = tmp_path / "mine.yaml"
    ctrl.write_text(yaml.safe_dump({"name": "mine", "variant": "nonexistent"}))
    d = yaml.safe_load(p.read_text())
    d["runs"][0]["controllers"] = [str(ctrl)]
    p.write_text(yaml.safe_dump(d))
    res = runner.invoke(app, ["run", str(p), "--out", str(tmp_path / "o"), "--json"])
    err = json.loads(res.stdout)
    assert res.exit_code == 2 and err["file"] == str(p) and err["key_path"] == "mine.variant"
    assert "needs variant 'nonexistent'" in err["error"]
    assert not (tmp_path / "o").exists()


def _files(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()
    }


@pytest.mark.slow
def test_adhoc_runs_never_touch_the_experiment(thesis_batch, tmp_path):
    """Ad-hoc runs (new name; a copied mass-on-top with another mass) leave the batch alone."""
    exp, batch_out, _ = thesis_batch
    out = tmp_path / "out"
    shutil.copytree(batch_out, out)
    assert runner.invoke(app, ["run", str(exp), "--out", str(out), "--jobs", "1"]).exit_code == 0
    before = _files(out / "thesis")
    scen = yaml.safe_load((CONFIG_ROOT / "scenarios" / "mass-on-top.yaml").read_text())
    scen["fault"]["magnitude"]["mass"] = 1.0
    same_name = tmp_path / "heavy.yaml"
    same_name.write_text(yaml.safe_dump(scen))
    scen["name"] = "my-mass"
    new_name = tmp_path / "my_mass.yaml"
    new_name.write_text(yaml.safe_dump(scen))
    common = ["--controller", "complete", "--out", str(out), "--duration", "2"]
    r1 = runner.invoke(app, ["simulate", "--scenario", str(new_name), *common])
    r2 = runner.invoke(app, ["simulate", "--scenario", str(same_name), *common])
    assert r1.exit_code == 0 and r2.exit_code == 0, r1.output + r2.output
    assert (out / "adhoc" / "runs" / "my-mass" / "complete.parquet").is_file()
    assert (out / "adhoc" / "runs" / "mass-on-top" / "complete.parquet").is_file()
    # the same name with other inputs into the thesis experiment is refused, nothing written
    r3 = runner.invoke(
        app, ["simulate", "--scenario", str(same_name), *common, "--experiment", "thesis"]
    )
    assert r3.exit_code == 2 and "--replace" in r3.output and "Traceback" not in r3.output
    # ... and so is a second, different run under the same ad-hoc name
    scen["name"] = "mass-on-top"
    scen["fault"]["magnitude"]["mass"] = 1.5
    same_name.write_text(yaml.safe_dump(scen))
    r4 = runner.invoke(app, ["simulate", "--scenario", str(same_name), *common])
    assert r4.exit_code == 2 and "exists with other inputs" in r4.output
    assert runner.invoke(app, ["run", str(exp), "--out", str(out), "--jobs", "1"]).exit_code == 0
    after = _files(out / "thesis")
    assert after == before  # run CSVs, sidecars, tables, figures, report: byte-identical
    report = (out / "thesis" / "report.md").read_text()
    assert "my-mass" not in report
    mse = pd.read_csv(out / "thesis" / "tables" / "mse.csv")
    listed = yaml.safe_load(exp.read_text())["runs"]
    tracking = [g for g in listed if g["scenario"] != "step"]
    assert len(mse) == 2 * sum(len(g["controllers"]) for g in tracking)
    assert set(mse.scenario) == {g["scenario"] for g in tracking}  # exactly the listed runs
    ev = runner.invoke(app, ["evaluate", "--out", str(out), "--experiment", "adhoc", "--json"])
    assert ev.exit_code == 0, ev.output
    adhoc = pd.read_csv(out / "adhoc" / "tables" / "mse.csv")
    assert set(adhoc.scenario) == {"my-mass", "mass-on-top"} and adhoc.thesis_mse_deg2.isna().all()


@pytest.mark.slow
def test_step_limits_experiment_the_bounded_design_keeps_its_limits(tmp_path):
    """experiments/step-limits.yaml: weighted Bryson exceeds the 3 rad/s velocity limit in its
    own step test; with |u_f| bounded over the step's invariant ellipsoid it does not."""
    exp = CONFIG_ROOT.parent / "experiments" / "step-limits.yaml"
    out = tmp_path / "out"
    res = runner.invoke(app, ["run", str(exp), "--out", str(out), "--jobs", "1", "--json"])
    assert res.exit_code == 0, res.output
    tables = out / "step-limits" / "tables"
    lim = pd.read_csv(tables / "limits.csv").set_index("controller")
    assert lim.loc["tuning-weighted-bryson", "velocity_exceeded"]
    assert not lim.loc["tuning-weighted-bryson", "limits_ok"]
    assert lim.loc["tuning-weighted-bryson-bounded", "limits_ok"]
    step = pd.read_csv(tables / "step_maxima.csv")
    bounded = step[step.variant == "weighted-bryson-bounded"].set_index("quantity")
    assert bounded.loc["u_f", "max"] <= 0.4
    assert bounded.loc["dtheta", "max"] < 3.0
    assert "over the ellipsoid" in bounded.loc["u_f", "constraints"]
    # its report: both figures embedded, no empty tracking tables
    report = out / "step-limits" / "report.md"
    assert _check_html_images(report.with_suffix(".html")) == 2
    text = report.read_text()
    assert "Step tests" in text and "Tracking error (MSE)" not in text


def _mse_without_thesis(scenario, joint, controllers, values, plants=None) -> pd.DataFrame:
    """An ``mse`` table of one scenario and joint outside the thesis (no thesis values)."""
    n = len(controllers)
    return pd.DataFrame(
        {
            "scenario": [scenario] * n,
            "controller": controllers,
            "joint": [joint] * n,
            "mse_deg2": values,
            "thesis_mse_deg2": [np.nan] * n,
            "thesis_complete_mse_deg2": [np.nan] * n,
            "like_for_like": [False] * n,
            "ratio_to_thesis": [np.nan] * n,
            "plant": plants or [""] * n,
            "diverged": [False] * n,
        }
    )


def test_summary_claims_judge_only_what_has_a_reference():
    """Outside the thesis's scenarios no claim is judged against a missing thesis value, and the
    limits claim names the run furthest beyond its limit by the signed margin, whichever bound
    (a premise box need not contain 0: |value| − |limit| would pick the wrong run), with the
    direction said."""
    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate.report import summary_claims

    mse = _mse_without_thesis(
        "mass-on-top", "theta1", ["complete", "complete-literal"], [0.01, 3.0]
    )
    base = {"position_exceeded": False, "velocity_exceeded": False, "torque_saturated": False}
    base |= {"position_violated": False, "reference_at_limit": False}
    lim = pd.DataFrame(
        [
            base
            | {"scenario": "push", "controller": c, "limits_ok": False, "ts_box_left": True}
            | {"worst_premise": "z2", "worst_premise_value": v, "premise_limit": 1.669}
            | {"premise_margin": m}
            for c, v, m in (("a", 1.2, -0.469), ("b", -0.76, -2.43))
        ]
        + [
            base
            | {"scenario": "push", "controller": "c", "limits_ok": True, "ts_box_left": False}
            | {"worst_premise": "z1", "worst_premise_value": 2.0, "premise_limit": 3.0}
            | {"premise_margin": 1.0}
        ]
    )
    for k in ("position", "velocity", "torque"):
        lim[[f"worst_{k}", f"worst_{k}_value", f"{k}_limit", f"{k}_margin"]] = ["x", 0.0, 1.0, 1.0]
    spec = ReportSpec(thesis_comparison=False, candidate_controller="c")
    claims = summary_claims({"mse": mse, "limits": lim}, spec)
    assert not claims.claim.str.contains("at or below the thesis").any()
    assert list(claims.group) == sorted(
        claims.group, key=["reproduction", "improvement", "information"].index
    )
    (mine,) = claims[claims.claim == "c stays inside its operating limits"].itertuples()
    assert mine.status == "pass" and mine.group == "improvement" and mine.measured == "1 of 1 runs"
    (row,) = claims[claims.claim == "Operating limits, every run"].itertuples()
    assert row.status == "info" and row.measured.startswith("1 of 3 runs inside")
    assert (
        "outside the TS premise box: 2 runs, worst push/b z2 = -0.76 (below the lower bound "
        "1.669 by 2.43)"
    ) in row.detail
    one = summary_claims({"limits": lim.iloc[[0, 2]]}, spec)
    assert "outside the TS premise box: 1 run, worst push/a" in one.detail.iloc[-1]
    # positions: a run within the tracking tolerance of a limit is not a violation; the ones
    # beyond it are, and their references running to the limit are counted
    pos = lim.copy()
    pos["ts_box_left"] = False
    pos["position_exceeded"] = [True, True, False]
    pos["position_violated"] = [False, True, False]
    pos["reference_at_limit"] = [True, True, False]
    pos["limits_ok"] = [True, False, True]
    pos[["worst_position", "worst_position_value", "position_limit", "position_margin"]] = [
        ["theta2", 45.3, 45.0, -0.3],
        ["theta1", -81.0, -75.0, -6.0],
        ["theta1", 10.0, 75.0, 65.0],
    ]
    every = summary_claims({"limits": pos}, spec).iloc[-1]
    assert every.measured == (
        "2 of 3 runs inside; 2 references run to a position limit; 1 runs pass one by ≤ 2 deg only"
    )
    assert every.detail == (
        "beyond a position limit by more than the tracking tolerance: 1 run, worst push/b "
        "theta1 = -81 deg (below the lower bound -75 deg by 6 deg)"
    )


def test_rendered_report_states_a_verdict_first_and_nothing_twice():
    """The report opens with the verdict; no "-0"; every assumption line once; a wide table is
    split into parts that each repeat its key columns; the HTML has a table of contents."""
    from tiago_ftc.evaluate.report import render_html, render_markdown, split_columns

    summary = pd.DataFrame(
        [
            ["improvement", "x improves", "≤ 1", "6 of 6 rows", "pass", ""],
            ["reproduction", "y reproduces", "2×", "4 of 6 rows; worst a", "fail", "why; more"],
            ["information", "z", "information", "1", "info", ""],
        ],
        columns=["group", "claim", "tolerance", "measured", "status", "detail"],
    )
    wide = pd.DataFrame(
        {"scenario": ["s"], "controller": ["c"]} | {f"m{k}": [float(k)] for k in range(20)}
    )
    parts = split_columns(wide, max_columns=12)
    assert len(parts) == 2 and all(len(p.columns) <= 12 for p in parts)
    assert all(list(p.columns[:2]) == ["scenario", "controller"] for p in parts)
    assert [c for p in parts for c in p.columns[2:]] == [f"m{k}" for k in range(20)]
    lines = ["A: 1.", "B: 2."]
    md = render_markdown({"mse": wide}, {}, [], [], "T", lines, summary=summary)
    first = md.split("\n")[2]
    assert first.startswith("**Verdict.** Reproduces:") is False  # nothing reproduced here
    assert first.startswith("**Verdict.** Better than the thesis: x improves (6 of 6 rows).")
    assert "Does not reproduce: y reproduces (4 of 6 rows) — why." in first
    assert "Part 1 of 2" in md and "Part 2 of 2" in md
    for text in (md, render_html({"mse": wide}, {}, {}, [], "T", lines, summary=summary)):
        assert "-0 " not in text and "by -0" not in text
        assert all(text.count(a) == 1 for a in lines)
    html_text = render_html({"mse": wide}, {}, {}, [], "T", lines, summary=summary)
    assert "<nav id='contents'>" in html_text and "href='#mse'" in html_text


def test_premise_table_of_a_head_without_the_thesis_structure():
    """A general-structure head lists its own premises, never under the thesis's labels, and
    the report's titles drop "beside Table …" when the thesis is not compared."""
    from tiago_ftc.evaluate.report import _title
    from tiago_ftc.evaluate.tables import premise_table
    from tiago_ftc.takagi_sugeno.model import THESIS_TABLE_3_4, build_ts_model

    d = yaml.safe_load(default_config_path("robot", "tiago_head").read_text())
    d["joints"][1]["link"]["com"] = [0.098, 0.0, 0.01]  # off the tilt axis's plane: M12 ≠ 0
    robot = RobotConfig.model_validate(d)
    model = build_ts_model(HeadDynamics.from_config(robot), 0.01, "exact")
    assert model.kind == "general"
    t = premise_table(model, THESIS_TABLE_3_4, "exact")
    assert list(t.premise) == [p.name for p in model.premises]
    assert np.allclose(t.lower, model.lower) and t.thesis_lower.isna().all()
    # the thesis's structure, another robot: our bounds, no thesis columns
    nominal = build_ts_model(
        HeadDynamics.from_config(
            load_config(default_config_path("robot", "tiago_head"), RobotConfig)
        ),
        0.01,
        "exact",
    )
    t2 = premise_table(nominal, THESIS_TABLE_3_4, "exact", thesis=False)
    assert t2.thesis_lower.isna().all() and "z2 = C21*dtheta1" in set(t2.premise)
    assert _title("mse", thesis=False)[0] == "Tracking error (MSE)"
    assert _title("premise_bounds", thesis=False)[0] == "Premise bounds"
    assert _title("mse")[0] == "Tracking error (MSE) beside Tables 7.4–7.6"


@pytest.mark.parametrize("size_in", [(6.4, 4.8), (7.0, 6.6), (14.0, 3.61)])
def test_png_is_the_pdf_rasterised_at_the_figure_size(size_in):
    """A figure is drawn once, as PDF; its PNG is that page rasterised: the figure's pixel
    size (PDFium's rounding of 6.6 in × 120 dpi = 792.0000001 px corrected), opaque, with
    fixed metadata, and the same picture as matplotlib's own raster of the figure."""
    import io

    import matplotlib.pyplot as plt
    from PIL import Image

    from tiago_ftc.evaluate.plots import FIGURE_DPI
    from tiago_ftc.pipeline.figures import figure_files, rasterize

    fig, ax = plt.subplots(figsize=size_in)
    t = np.linspace(0, 10, 2000)
    ax.plot(t, np.sin(t), lw=2, color="tab:blue", label="sin")
    ax.fill_between(t, -1, np.cos(t), color="tab:orange", alpha=0.5)
    ax.set_title("a title")
    ax.legend(loc="upper right")
    fig.tight_layout()
    agg = io.BytesIO()
    fig.savefig(agg, format="png", dpi=FIGURE_DPI)
    png, pdf = figure_files(fig)
    plt.close(fig)
    assert pdf.startswith(b"%PDF") and rasterize(pdf) == png  # deterministic
    ours = Image.open(io.BytesIO(png))
    ref = Image.open(io.BytesIO(agg.getvalue())).convert("RGB")
    w, h = (round(v * FIGURE_DPI) for v in size_in)
    assert ours.size == ref.size == (w, h)
    assert ours.mode == "RGB" and ours.info.get("Software") == "tiago-ftc"
    a = np.asarray(ours, dtype=float)
    b = np.asarray(ref, dtype=float)
    # the same picture: anti-aliasing differs at edges, nothing else (a shifted or missing
    # line, a swapped colour channel would each cost far more than this)
    assert np.mean(np.abs(a - b)) < 3.0
    assert np.mean(np.abs(a - b[:, :, ::-1])) > 2 * np.mean(np.abs(a - b))


def test_released_layout_engine_draws_the_same_files():
    """After tight_layout, dropping the placeholder layout engine spares every savefig a whole
    extra draw: the PNG and the PDF are the same bytes."""
    import io

    import matplotlib.pyplot as plt

    from tiago_ftc.evaluate import plots
    from tiago_ftc.pipeline.figures import _META_PDF, png_bytes

    def figure():
        fig, axes = plt.subplots(2, 1, figsize=(6, 5))
        t = np.linspace(0, 10, 3000)
        axes[0].plot(t, np.sin(t), label="sin")
        axes[1].semilogy(t, np.exp(-t) + 1e-6)
        axes[0].legend(loc="upper right")
        fig.suptitle("a title")
        fig.tight_layout()
        return fig

    def files(fig):
        pdf = io.BytesIO()
        fig.savefig(pdf, format="pdf", metadata=_META_PDF)
        return png_bytes(fig), pdf.getvalue()

    ref = figure()
    expected = files(ref)
    plt.close(ref)
    fig = figure()
    assert fig.get_layout_engine() is not None  # what tight_layout leaves behind
    plots.release_layout_engine(fig)
    assert fig.get_layout_engine() is None
    assert files(fig) == expected
    plt.close(fig)


def test_mse_overview_keeps_the_thesis_scenarios_and_readable_ticks():
    """The MSE overview has one panel per joint of the scenarios the thesis tabulates; a log
    axis over many decades is labelled 10⁻² … in plain text, a narrow one keeps matplotlib's."""
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    from tiago_ftc.evaluate import plots

    rows = []
    for sc, th in (("no-fault", 0.27), ("mass-on-top", 0.27), ("mass-on-top-hw", np.nan)):
        for j in ("theta1", "theta2"):
            for c, v in (("complete", 1e-4), ("pid-pose", 50.0)):
                rows.append(
                    {"scenario": sc, "joint": j, "controller": c, "mse_deg2": v}
                    | {"thesis_mse_deg2": th, "like_for_like": c == "pid-pose"}
                )
    fig = plots.fig_mse_vs_thesis(pd.DataFrame(rows))
    labels = [ax.get_ylabel().split("\n")[0] for ax in fig.axes]
    assert labels == ["no-fault", "no-fault", "mass-on-top", "mass-on-top"]
    fig.canvas.draw()
    ticks = {t.get_text() for t in fig.axes[0].get_yticklabels()} - {""}
    assert "10⁻²" in ticks and not any("$" in t for t in ticks)
    plt.close(fig)
    assert plots._decade_label(1e-3) == "10⁻³" and plots._decade_label(3e-3) == ""
    fig, ax = plt.subplots()
    ax.bar([0, 1], [2.0e-3, 2.2e-3])
    ax.set_yscale("log")
    plots._decade_ticks(ax)  # less than two decades: matplotlib's own ticks stay
    assert isinstance(ax.yaxis.get_minor_locator(), matplotlib.ticker.LogLocator)
    plt.close(fig)


def test_step_maxima_of_several_controllers_per_tuning():
    """Step runs are told apart by controller: the thesis's four tunings keep their variant
    labels, controllers sharing a tuning (or a PD law, no variant) get their own bar, and
    several step scenarios are prefixed; the ordering claim takes one row per tuning."""
    import matplotlib.pyplot as plt

    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate import plots
    from tiago_ftc.evaluate.report import summary_claims

    def rows(scenario, pairs):
        return [
            {
                "scenario": scenario,
                "controller": c,
                "variant": v,
                "constraints": "",
                "quantity": q,
                "unit": "deg",
                "max": m + k,
                "thesis_max": th,
                "limits_ok": True,
            }
            for k, q in enumerate(("theta1", "theta2"))
            for c, v, m, th in pairs
        ]

    thesis = pd.DataFrame(
        rows("step", [("tuning-stable", "stable", 2.0, 3.0), ("tuning-bryson", "bryson", 1.0, 2.0)])
    )
    assert list(plots._step_labels(thesis).unique()) == ["stable", "bryson"]
    shared = pd.DataFrame(
        rows(
            "stepx",
            [
                ("complete", "weighted-bryson", 1.0, np.nan),
                ("complete-pio", "weighted-bryson", 2.0, np.nan),
                ("pid", "", 5.0, np.nan),
            ],
        )
    )
    assert list(plots._step_labels(shared).unique()) == ["complete", "complete-pio", "pid"]
    two = pd.concat([shared, shared.assign(scenario="stepy")])
    assert "stepy/pid" in set(plots._step_labels(two))
    fig = plots.fig_step_maxima(shared)
    assert [t.get_text() for t in fig.axes[0].get_xticklabels()] == [
        "complete",
        "complete-pio",
        "pid",
    ]
    plt.close(fig)
    # two controllers of one tuning beside another tuning: the ordering is per tuning
    dup = pd.DataFrame(
        rows(
            "step",
            [
                ("tuning-stable", "stable", 2.0, 3.0),
                ("complete", "stable", 2.5, 3.0),
                ("tuning-bryson", "bryson", 1.0, 2.0),
            ],
        )
    )
    (claim,) = summary_claims({"step_maxima": dup}, ReportSpec()).itertuples()
    assert claim.measured == "2 of 2 quantities" and claim.status == "pass"


def test_report_says_what_it_could_not_judge_or_draw():
    """A mismatch claim with only the stock loop on the other plant is information, not a
    failure of 0 of 0 rows; a listed figure with nothing to show is named in both reports."""
    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate.report import render_html, render_markdown, summary_claims

    mse = _mse_without_thesis(
        "no-fault", "theta2", ["pid", "pid@other_head"], [0.5, 1500.0], plants=["", "other_head"]
    )
    claims = summary_claims({"mse": mse}, ReportSpec(thesis_comparison=False))
    (row,) = claims[claims.claim.str.contains("run on other_head")].itertuples()
    assert row.status == "info" and row.measured.startswith("no controller to judge")
    md = render_markdown({}, {}, [], [], "t", [], undrawn=["steps (step_maxima)"])
    html = render_html({}, {}, {}, [], "t", [], undrawn=["steps (step_maxima)"])
    for text in (md, html):
        assert "Not drawn, nothing to show" in text and "steps (step_maxima)" in text


def test_a_report_without_the_thesis_shows_no_thesis_columns():
    """Outside the thesis's scenarios the report's tables leave out the columns that compare
    with it (all empty there), and the MSE paragraph does not count like-for-like rows; with the
    comparison both are shown. The tables themselves keep one schema."""
    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate.report import render_html, render_markdown, verdicts

    mse = _mse_without_thesis("push", "theta1", ["complete", "pid"], [0.1, 20.0])
    for thesis in (False, True):
        said = verdicts({"mse": mse}, ReportSpec(thesis_comparison=thesis))
        md = render_markdown({"mse": mse}, said, [], [], "t", [], thesis=thesis)
        html = render_html({"mse": mse}, said, {}, [], "t", [], thesis=thesis)
        for text in (md, html):
            assert ("thesis_mse_deg2" in text) is thesis
            assert ("ratio_to_thesis" in text) is thesis and ("like_for_like" in text) is thesis
            assert ("like for like with the thesis" in text) is thesis
            assert "mse_deg2" in text and "complete" in text
    assert "thesis_mse_deg2" in mse.columns


def test_observer_figure_shows_only_the_scenarios_and_controllers_it_lists():
    """An ``observer_error`` figure with ``scenarios`` and ``controllers`` reads and plots
    exactly those runs, one panel per listed scenario in the listed order."""
    import matplotlib.pyplot as plt

    from tiago_ftc.config.experiment import FigureSpec
    from tiago_ftc.evaluate.evaluation import figure_inputs
    from tiago_ftc.evaluate.plots import fig_observer_error

    keys = [(sc, c) for sc in ("no-fault", "mass-on-top", "step") for c in ("a", "b", "c")]
    f = FigureSpec(
        kind="observer_error", stem="x", scenarios=["mass-on-top", "no-fault"], controllers=["b"]
    )
    assert figure_inputs(f, keys) == [("no-fault", "b"), ("mass-on-top", "b")]
    every = FigureSpec(kind="observer_error", stem="y")
    assert figure_inputs(every, keys) == keys

    class _Run:  # what the plot reads of a run
        def __init__(self, k):
            t = np.linspace(0.0, 1.0, 11)
            self.data = pd.DataFrame({"t": t, "dtheta1": 0 * t, "dtheta1_hat": k * t})

    runs = {("no-fault", "b"): _Run(1.0), ("mass-on-top", "b"): _Run(2.0)}
    fig = fig_observer_error(runs, ["mass-on-top", "no-fault"])
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["mass-on-top", "no-fault"]
    assert np.allclose(fig.axes[0].lines[0].get_ydata(), 2.0 * np.linspace(0, 1, 11))
    plt.close(fig)


def test_a_row_beyond_the_tolerance_is_set_beside_the_other_runs_of_its_reading():
    """The explanation of a like-for-like row beyond the tolerance quotes the same scenario and
    joint of the other like-for-like controllers, whole run and first half, as ratios."""
    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate.report import row_explanations

    def row(controller, mse, half, thesis):
        return {
            "scenario": "no-fault",
            "controller": controller,
            "joint": "theta2",
            "mse_deg2": mse,
            "thesis_mse_deg2": thesis,
            "like_for_like": True,
            "ratio_to_thesis": mse / thesis,
            "share_accel": 0.6,
            "lag_s": 0.1,
            "accel_s2": 0.4,
            "ref_rms_velocity_deg_s": 10.0,
            "mse_first_half_deg2": half,
            "first_half_s": 30.0,
            "peak_velocity_rad_s": 0.05,
            "peak_velocity_first_half_rad_s": 0.05,
        }

    mse = pd.DataFrame(
        [row("complete-pose", 8.0, 0.5, 1.0), row("pid-pose", 4.0, 0.9, 1.0)]
        + [row("complete", 0.01, 0.01, 1.0) | {"like_for_like": False}]
    )
    text = row_explanations(mse, ReportSpec())
    first = next(t for t in text if t.startswith("complete-pose"))
    assert "pid-pose 4× → 0.9×" in first and "complete " not in first.split("against")[-1]
    assert next(t for t in text if t.startswith("pid-pose")).count("complete-pose 8× → 0.5×")


def test_the_horizon_is_offered_as_a_cause_only_where_the_first_half_is_within_tolerance():
    from tiago_ftc.config.experiment import ReportSpec
    from tiago_ftc.evaluate.report import row_explanations

    base = {
        "scenario": "no-fault",
        "joint": "theta1",
        "thesis_mse_deg2": 1.0,
        "like_for_like": True,
        "share_accel": 0.1,
        "lag_s": 0.5,
        "accel_s2": 0.0,
        "ref_rms_velocity_deg_s": 5.0,
        "first_half_s": 30.0,
        "peak_velocity_rad_s": 0.5,
        "peak_velocity_first_half_rad_s": 0.2,
    }
    mse = pd.DataFrame(
        [
            base
            | {
                "controller": "a",
                "mse_deg2": 9.0,
                "ratio_to_thesis": 9.0,
                "mse_first_half_deg2": 1.2,
            },
            base
            | {
                "controller": "b",
                "mse_deg2": 9.0,
                "ratio_to_thesis": 9.0,
                "mse_first_half_deg2": 9.5,
            },
        ]
    )
    a, b = row_explanations(mse, ReportSpec())
    assert "shorter than" in a and "does not explain" not in a
    assert "does not explain this row" in b and "shorter than" not in b
    # closer, but still far from the thesis: not offered as the cause either
    mse.loc[1, "mse_first_half_deg2"] = 5.0
    assert "does not explain this row" in row_explanations(mse, ReportSpec())[1]


def test_default_figures_follow_the_runs():
    """A report that names no figures gets them from its runs: per tracking scenario the
    errors of every controller, states and torques of the first, the fault estimate and the
    force only where a force acts and only from controllers that estimate it; step responses
    and maxima for step scenarios; pole maps, and the thesis's MSE figure only on request."""
    from tiago_ftc.config.experiment import default_figures

    mass, free, step = (load_scenario(s) for s in ("mass-on-top", "no-fault", "step"))
    pid, comp, wb = (load_controller(c) for c in ("pid", "complete", "tuning-weighted-bryson"))
    odd = free.model_copy(update={"name": "my run/2 (odd)"})
    pairs = [(mass, pid), (mass, comp), (free, comp), (odd, pid), (step, wb)]
    figs = default_figures(pairs)
    by = {(f.kind, f.scenario): f for f in figs}
    assert [f.kind for f in figs].count("pole_maps") == 1
    assert "mse_vs_thesis" not in {f.kind for f in figs}
    assert by[("errors", "mass-on-top")].controllers == ["pid", "complete"]
    assert by[("states", "mass-on-top")].controllers == ["pid"]
    # pid estimates no fault: the estimate and the force come from complete
    assert by[("compensation", "mass-on-top")].controllers == ["complete"]
    assert by[("force", "mass-on-top")].controllers == ["complete"]
    assert ("compensation", "no-fault") not in by and ("force", "no-fault") not in by
    assert by[("step_responses", "step")].controllers == ["tuning-weighted-bryson"]
    assert {"step_maxima", "observer_error"} <= {f.kind for f in figs}
    assert by[("errors", "my run/2 (odd)")].stem == "fig_errors_my-run-2-odd"
    assert len({f.stem for f in figs}) == len(figs)
    assert default_figures(pairs, thesis_comparison=True)[0].kind == "mse_vs_thesis"
    # a force, but no controller that estimates it: nothing to show of the estimate
    assert {f.kind for f in default_figures([(mass, pid)])} == {
        "pole_maps",
        "errors",
        "states",
        "torques",
        "observer_error",
    }


@pytest.mark.slow
def test_runs_of_an_experiment_without_figures_get_the_default_ones(thesis_batch, tmp_path):
    """Ad-hoc ``simulate`` runs (whose experiment names no figures) are evaluated with the
    default figures, drawn and in the report; an experiment file that names none records
    the default set in its manifest."""
    from tiago_ftc.pipeline.batch import plan_batch

    _, out, _ = thesis_batch
    for ctrl in ("complete", "pid"):
        r = runner.invoke(
            app,
            [
                "simulate",
                "--scenario",
                "mass-on-top",
                "--controller",
                ctrl,
                "--duration",
                "2",
                "--out",
                str(out),
                "--experiment",
                "mine",
            ],
        )
        assert r.exit_code == 0, r.output
    r = runner.invoke(app, ["evaluate", "--out", str(out), "--experiment", "mine", "--json"])
    assert r.exit_code == 0, r.output
    figs = out / "mine" / "figures"
    stems = sorted(p.stem for p in figs.glob("*.png"))
    assert stems == sorted(
        [f"fig_{k}_mass-on-top" for k in ("errors", "states", "torques", "compensation", "force")]
        + ["fig_observer_error", "fig_pole_maps"]
    )
    assert sorted(p.stem for p in figs.glob("*.pdf")) == stems
    md = (out / "mine" / "report.md").read_text()
    assert all(f"figures/{s}.png" in md for s in stems)
    assert _check_html_images(out / "mine" / "report.html") == len(stems)

    d = {
        "name": "plain",
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": [{"scenario": "no-fault", "controllers": ["complete-pio"]}],
    }
    (tmp_path / "plain.yaml").write_text(yaml.safe_dump(d))
    plan = plan_batch(tmp_path / "plain.yaml", tmp_path / "out")
    assert [f.kind for f in plan.experiment.report.figures] == [
        "pole_maps",
        "errors",
        "states",
        "torques",
        "observer_error",
    ]
    d["report"] = {"figures": []}  # an explicit empty list: no figures
    (tmp_path / "plain.yaml").write_text(yaml.safe_dump(d))
    assert plan_batch(tmp_path / "plain.yaml", tmp_path / "out").experiment.report.figures == []


def test_every_shipped_controller_has_its_own_colour():
    """One colour per controller across every figure: the shipped controllers, tunings and the
    thesis batch's runs on another plant are all distinct; only a ``-pose`` twin (the same
    controller, the thesis's reading, drawn hatched or dashed) shares its controller's."""
    from tiago_ftc.evaluate.plots import color_of

    names = sorted(p.stem for p in (CONFIG_ROOT / "controllers").glob("*.yaml"))
    names = [n for n in names if not n.endswith("-pose")]
    names += ["complete@tiago_head_urdf", "complete-pio@tiago_head_urdf", "pid@tiago_head_urdf"]
    colours = [color_of(n) for n in names]
    assert len(set(colours)) == len(names), dict(zip(names, colours, strict=True))
    assert color_of("complete-pose") == color_of("complete")
    assert color_of("my-own") == color_of("my-own")  # stable, by the name


def test_position_within_the_tracking_tolerance_is_not_a_violation():
    """A run past a position limit by less than the tracking tolerance is flagged as past it but
    not violating (``ok``); beyond the tolerance it violates; a reference that runs to the limit
    is said; the sweep's flags agree with the run's."""
    from tiago_ftc.sim.limits import TRACKING_TOLERANCE_DEG, limit_flags, run_limits

    robot = RobotConfig.model_validate(
        yaml.safe_load(default_config_path("robot", "tiago_head").read_text())
    )
    hi = robot.joints[1].limits.position_deg[1]
    t = np.linspace(0, 1, 101)
    for over, violated in (
        (0.5 * TRACKING_TOLERANCE_DEG, False),
        (1.5 * TRACKING_TOLERANCE_DEG, True),
    ):
        ref = np.deg2rad(hi) * np.sin(np.pi * t)  # the reference runs exactly to the limit
        q2 = ref + np.deg2rad(over) * np.sin(np.pi * t) ** 8
        d = pd.DataFrame(
            {"t": t, "theta1": 0 * t, "theta2": q2, "dtheta1": 0 * t, "dtheta2": 0 * t}
            | {"tau1": 0 * t, "tau2": 0 * t, "theta1_des": 0 * t, "theta2_des": ref}
        )
        z = np.zeros((len(t), 1))
        lim = run_limits(d, robot=robot, premise_values=z, premise_lower=[-1], premise_upper=[1])
        assert lim.position_exceeded and lim.reference_at_limit
        assert lim.position_violated == violated and lim.ok == (not violated)
        assert ("tracking tolerance" in lim.violations()[0]) == (not violated)
        assert "above the upper position limit" in lim.violations()[0]
        flags = limit_flags(
            [d.theta1.to_numpy(), q2],
            [0 * t, 0 * t],
            [0 * t, 0 * t],
            [z[:, 0]],
            robot=robot,
            premise_lower=[-1],
            premise_upper=[1],
        )
        assert flags["position_exceeded"] and flags["position_violated"] == violated


@pytest.mark.slow
def test_plot_and_compare_on_thesis_runs_adhoc_runs_and_files(thesis_batch, tmp_path):
    """`plot` draws stored runs by name (thesis and ad-hoc experiments) and trace files, alone
    or overlaid, to PNG or PDF, saying where; `compare` prints the metric table of two runs
    whose numbers are the sweep row's metrics of each trace; bad names exit 2 with a
    suggestion."""
    from PIL import Image

    from tiago_ftc.evaluate.metrics import trace_metrics
    from tiago_ftc.pipeline.run_store import read_trace

    _, batch_out, _ = thesis_batch
    out = tmp_path / "out"
    shutil.copytree(batch_out, out)
    sim = ["simulate", "--scenario", "mass-on-top", "--controller", "complete", "--duration", "1"]
    assert runner.invoke(app, [*sim, "--out", str(out)]).exit_code == 0
    # a bare name is found in adhoc first; a thesis run by its experiment
    png = tmp_path / "two.png"
    res = runner.invoke(
        app,
        [
            "plot",
            "mass-on-top/complete",
            "thesis/mass-on-top/complete-pio",
            "--store",
            str(out),
            "--out",
            str(png),
        ],
    )
    assert res.exit_code == 0, res.output
    assert str(png) in res.output and Image.open(png).size[0] >= 800
    # a file (and the default output path, under the store)
    trace = out / "thesis" / "runs" / "no-fault" / "pid.parquet"
    res = runner.invoke(app, ["plot", str(trace), "--store", str(out), "--json"])
    assert res.exit_code == 0, res.output
    written = Path(json.loads(res.stdout)["plot"])
    assert written.parent == out / "plots" and written.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    pdf = tmp_path / "one.pdf"
    assert runner.invoke(app, ["plot", str(trace), "--out", str(pdf)]).exit_code == 0
    assert pdf.read_bytes()[:5] == b"%PDF-"
    # compare: the table's numbers are each trace's metrics
    res = runner.invoke(
        app,
        ["compare", "thesis/mass-on-top/complete-pio", str(trace), "--store", str(out), "--json"],
    )
    assert res.exit_code == 0, res.output
    table = {r["metric"]: r for r in json.loads(res.stdout)["table"]}
    want = trace_metrics(read_trace(out / "thesis/runs/mass-on-top/complete-pio.parquet"))
    got = table["mse_theta2_deg2"]
    assert got["thesis/mass-on-top/complete-pio"] == pytest.approx(want["mse_theta2_deg2"])
    assert got["B − A"] == pytest.approx(
        trace_metrics(read_trace(trace))["mse_theta2_deg2"] - want["mse_theta2_deg2"]
    )
    assert table["limits_ok"]["no-fault/pid"] in (True, False)  # the file's sidecar was read
    human = runner.invoke(app, ["compare", "mass-on-top/complete", str(trace), "--store", str(out)])
    assert human.exit_code == 0 and "mse_theta1_deg2" in human.stdout
    assert "adhoc/mass-on-top/complete" in human.stdout  # which of the two stored runs, said
    # bad input: a typo is suggested; one run is not a comparison; a .txt is not a plot
    res = runner.invoke(app, ["plot", "mass-on-top/complet", "--store", str(out)])
    assert res.exit_code == 2 and "did you mean" in res.output, res.output
    assert runner.invoke(app, ["compare", str(trace)]).exit_code == 2
    res = runner.invoke(app, ["plot", str(trace), "--out", str(tmp_path / "x.txt")])
    assert res.exit_code == 2 and ".png or .pdf" in res.output


@pytest.mark.slow
def test_the_thesis_report_reads_in_a_minute(thesis_batch):
    """report.md of the thesis batch: the verdict first, claims in their three groups, no "-0",
    every assumption line once and none naming a controller per line, no table wider than 12
    columns, and no claim that fails only because a reference touches a limit."""
    _, out, _ = thesis_batch
    md = (out / "thesis" / "report.md").read_text()
    lines = md.split("\n")
    assert lines[2].startswith("**Verdict.** ") and "Better than the thesis:" in lines[2]
    for title in ("### Reproduction of the thesis", "### Where we do better than the thesis"):
        assert title in md
    assert not re.search(r"(?<![\w.])-0(?![.\d])", md), "a '-0' in the report"
    section = md.split("## Assumptions where the thesis is silent")[1].split("## Figures")[0]
    assumptions = [a for a in section.split("\n") if a.startswith("- ")]
    assert assumptions and len(assumptions) == len(set(assumptions))
    assert not any(" of pid" in a or "Reference reading of" in a for a in assumptions)
    widths = [line.count("|") - 1 for line in lines if line.startswith("|")]
    assert max(widths) <= 12
    summary = pd.read_csv(out / "thesis" / "tables" / "summary.csv")
    lim = pd.read_csv(out / "thesis" / "tables" / "limits.csv")
    # a position within the tracking tolerance of its limit is not a violation
    violated = lim.position_violated | lim.velocity_exceeded | lim.torque_saturated
    assert (lim.limits_ok == ~(violated | lim.ts_box_left)).all()
    judged = summary[summary.claim.str.contains("stays inside its operating limits")]
    assert len(judged) == 1 and judged.group.iloc[0] == "improvement"


def test_the_error_decomposition_leaves_out_samples_without_a_reading():
    """A hardware run's missed sample (NaN: its reads failed) is left out of the lag/acceleration
    fit, which is then the fit of the other samples (a CI run's evaluate failed on one)."""
    from tiago_ftc.evaluate.metrics import error_decomposition

    t = np.arange(400) * 0.01
    des, v = np.sin(0.5 * t), 0.5 * np.cos(0.5 * t)
    theta = des - 0.1 * v
    gap = theta.copy()
    gap[[7, 200]] = np.nan
    keep = np.isfinite(gap)
    full = error_decomposition(t, gap, des, v)
    acc = np.gradient(v, t)
    X = np.column_stack([v, acc])[keep]
    want = np.linalg.lstsq(X, (des - theta)[keep], rcond=None)[0]
    assert full["lag_s"] == pytest.approx(want[0]) and full["lag_s"] == pytest.approx(0.1)
