"""tiago-ftc export (docs/deploy.md): the C controller equals the simulated one, builds strictly."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.control.controller import Controller
from tiago_ftc.pipeline.export import load_exported
from tiago_ftc.pipeline.synthesis_store import load_synthesis
from tiago_ftc.sim.closed_loop import plant_step_function
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.run import scenario_inputs

runner = CliRunner()
CC = shutil.which("cc") or shutil.which("gcc")
needs_cc = pytest.mark.skipif(CC is None, reason="no C compiler (cc/gcc) on this machine")


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """Synthesis stored once; complete and complete-pio exported and built with strict flags."""
    root = tmp_path_factory.mktemp("export")
    res = runner.invoke(app, ["synthesize", "--out", str(root / "results"), "--json"])
    assert res.exit_code == 0, res.output
    dirs = {}
    for name in ("complete", "complete-pio"):
        d = root / name
        r = runner.invoke(
            app,
            ["export", "--controller", name, "--results", str(root / "results"), "--out", str(d)],
        )
        assert r.exit_code == 0, r.output
        if CC is not None:
            b = subprocess.run(["make", "-C", str(d)], capture_output=True, text=True)
            assert b.returncode == 0, b.stdout + b.stderr
            assert "-Werror" in b.stdout and "-pedantic" in b.stdout and "-std=c99" in b.stdout
        dirs[name] = d
    return root, dirs, json.loads(res.stdout)["hash"]


def test_export_writes_the_whole_project(exported):
    _, dirs, key = exported
    d = dirs["complete-pio"]
    for f in (
        "include/tiago_ftc_controller.h",
        "src/tftc_generated.c",
        "src/tiago_ftc_controller.c",
        "examples/replay.c",
        "Makefile",
        "CMakeLists.txt",
        "params.yaml",
        "README.md",
        "export.json",
    ):
        assert (d / f).is_file(), f
    h = (d / "include/tiago_ftc_controller.h").read_text()
    for api in (
        "size_t tftc_state_size(void);",
        "void tftc_init(void *state);",
        "void tftc_step(void *state, const double y[3], const double ref[4], double tau[2],",
        "#define TFTC_SAMPLE_TIME 0.01",
    ):
        assert api in h, api
    import yaml

    p = yaml.safe_load((d / "params.yaml").read_text())["tiago_ftc_controller"]["ros__parameters"]
    assert p["design_hash"] == key and p["sample_time"] == 0.01 and "pdc" in p and "observer" in p


def _closed_loop_with(ctrl, scenario_name: str):
    """The project's plant driven sample by sample by ``ctrl`` (the exported or Python one)."""
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    synth = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    scen = load_scenario(scenario_name)
    lay = LoopLayout((), n_premises=2, n_rules=4, substeps=scen.substeps)
    t, inp = scenario_inputs(scen, lay, synth.ts, 0)
    plant = plant_step_function(robot, synth.ts, scen.substeps)
    q, qd = np.zeros(2), np.zeros(2)
    th = np.zeros((len(t), 2))
    for k in range(len(t)):
        th[k] = q
        y = np.array([qd[1], q[0], q[1]])
        ref = np.concatenate([inp[k, lay.inputs["theta_des"]], inp[k, lay.inputs["dtheta_des"]]])
        tau, _ = ctrl.step(y, ref)
        qn, qdn = plant(
            q,
            qd,
            tau,
            inp[k, lay.inputs["force_lateral"]],
            inp[k, lay.inputs["force_vertical"]],
            inp[k, lay.inputs["mismatch"]],
        )
        q, qd = np.asarray(qn).ravel(), np.asarray(qdn).ravel()
    return th


@needs_cc
@pytest.mark.slow
@pytest.mark.parametrize("name", ["complete", "complete-pio"])
def test_exported_controller_reproduces_simulate(exported, name):
    """Closed loop with the exported C controller ≡ tiago-ftc simulate (mass-on-top, ≤ 1e-9 rad)."""
    root, dirs, key = exported
    from tiago_ftc.pipeline.batch import simulate_one

    # in memory: the stored CSV keeps 9 significant digits, too few for a 1e-9 rad check
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    synth = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    sim = simulate_one(
        robot=robot,
        synthesis=synth,
        scenario=load_scenario("mass-on-top"),
        controller=load_controller(name),
        designs=load_synthesis(root / "results" / "synthesis" / key),
    ).data
    th = _closed_loop_with(load_exported(dirs[name]), "mass-on-top")
    err = np.abs(th - sim[["theta1", "theta2"]].to_numpy()).max()
    assert err <= 1e-9, err


@needs_cc
def test_replay_equals_the_python_controller(exported, tmp_path):
    """examples/replay on a recorded run ≡ tiago_ftc.control.Controller (≤ 1e-12)."""
    root, dirs, key = exported
    d = dirs["complete-pio"]
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    synth = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    designs = load_synthesis(root / "results" / "synthesis" / key)
    py = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot, designs=designs, psi=synth.psi_value
    )
    rng = np.random.default_rng(0)
    n = 1500
    t = np.arange(n) * 0.01
    rec = pd.DataFrame(
        {
            "t": t,
            "dtheta2": 0.3 * np.cos(0.7 * t) + 0.01 * rng.standard_normal(n),
            "theta1": 0.8 * np.sin(0.3 * t),
            "theta2": 0.4 * np.sin(0.7 * t) + 0.2,
            "theta1_des": 0.9 * np.sin(0.3 * t),
            "theta2_des": 0.45 * np.sin(0.7 * t),
            "dtheta1_des": 0.27 * np.cos(0.3 * t),
            "dtheta2_des": 0.315 * np.cos(0.7 * t),
        }
    )
    inp = tmp_path / "rec.csv"
    rec.to_csv(inp, index=False, float_format="%.17g")
    outp = tmp_path / "out.csv"
    r = subprocess.run([str(d / "build" / "replay"), str(inp), str(outp)], capture_output=True)
    assert r.returncode == 0, r.stderr
    c = pd.read_csv(outp)
    recr = pd.read_csv(inp)
    ys = recr[["dtheta2", "theta1", "theta2"]].to_numpy()
    refs = recr[["theta1_des", "theta2_des", "dtheta1_des", "dtheta2_des"]].to_numpy()
    out = np.array([np.concatenate(py.step(y, rf)) for y, rf in zip(ys, refs, strict=True)])
    assert np.abs(out - c[["tau1", "tau2", "f_hat1", "f_hat2"]].to_numpy()).max() <= 1e-12
    lib = Controller.from_export(d)  # the same library through ctypes
    out_c = np.array([np.concatenate(lib.step(y, rf)) for y, rf in zip(ys, refs, strict=True)])
    assert np.abs(out_c - out).max() <= 1e-12


@needs_cc
def test_library_has_no_heap_and_no_writable_globals(exported):
    """nm: no malloc/calloc/realloc/free, and no data or bss symbols (all state is the caller's)."""
    _, dirs, _ = exported
    for d in dirs.values():
        out = subprocess.run(
            ["nm", str(d / "build" / "libtiago_ftc_controller.a")], capture_output=True, text=True
        ).stdout
        defined = {ln.split()[-1] for ln in out.splitlines() if len(ln.split()) == 3}
        undefined = {ln.split()[-1] for ln in out.splitlines() if " U " in ln} - defined
        assert not undefined & {"malloc", "calloc", "realloc", "free"}, undefined
        assert undefined <= {"fmin", "fmax", "sincos", "sin", "cos", "sqrt", "memcpy", "memset"}
        writable = [
            ln for ln in out.splitlines() if len(ln.split()) == 3 and ln.split()[1] in "DdBbGgSs"
        ]
        assert writable == [], writable


def test_refusals(tmp_path):
    """Unknown controller: exit 2; no stored synthesis: exit 3; not exportable: exit 2."""
    res = runner.invoke(app, ["export", "--controller", "nope", "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and "nope" in res.output
    res = runner.invoke(
        app,
        [
            "export",
            "--controller",
            "complete",
            "--results",
            str(tmp_path / "empty"),
            "--out",
            str(tmp_path / "o"),
        ],
    )
    assert res.exit_code == 3 and "synthesize" in res.output
    assert not (tmp_path / "o").exists()


@needs_cc
@pytest.mark.slow
def test_the_exported_controller_drives_the_mujoco_plant_with_a_load(exported):
    """The built C library driving the MuJoCo head with a welded 0.8 kg box off-centre (20 s
    of offset-load-body) steps exactly as the CasADi controller does there (≤ 1e-9 rad), and
    tracks within the thesis's complete scheme under its point force."""
    pytest.importorskip("mujoco", reason="the mujoco extra (make test installs it)")
    from tiago_ftc.config.scenario import ScenarioConfig
    from tiago_ftc.sim.mujoco_plant import simulate_mujoco

    root, dirs, key = exported
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    synth = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    d = load_scenario("offset-load-body").model_dump()
    d["fault"]["payloads"][0]["t_on"] = 2.0
    scen = ScenarioConfig.model_validate(d)
    designs = load_synthesis(root / "results" / "synthesis" / key)
    py = Controller.from_synthesis(
        load_controller("complete-pio"), robot=robot, designs=designs, psi=synth.psi_value
    )
    runs = [
        simulate_mujoco(robot=robot, controller=c, scenario=scen, ts=synth.ts, duration=20.0)[0]
        for c in (py, load_exported(dirs["complete-pio"]))
    ]
    err = np.abs(runs[0][["theta1", "theta2"]] - runs[1][["theta1", "theta2"]]).to_numpy().max()
    assert err <= 1e-9, err
    c_run = runs[1]
    mse = [
        float(np.mean(np.rad2deg(c_run[f"theta{j}"] - c_run[f"theta{j}_des"]) ** 2)) for j in (1, 2)
    ]
    assert mse[0] <= 0.2672 and mse[1] <= 3.3504
