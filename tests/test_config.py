"""Config validation and the exit-code-2 paths of the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import default_config_path

runner = CliRunner()


def _robot() -> dict:
    return yaml.safe_load(default_config_path("robot", "tiago_head").read_text())


def _write(tmp_path: Path, data, name="robot.yaml") -> Path:
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return p


def _bad_cases():
    def mutate(fn):
        d = _robot()
        fn(d)
        return d

    return {
        "malformed": ("name: [unclosed\n", "malformed YAML"),
        "unknown-key": (mutate(lambda d: d.update(colour="red")), "colour"),
        "wrong-type": (
            mutate(lambda d: d["joints"][0]["link"].update(mass=[1, 2])),
            "joints[0].link.mass",
        ),
        "negative-mass": (
            mutate(lambda d: d["joints"][1]["link"].update(mass=-0.5)),
            "joints[1].link.mass",
        ),
        "inertia-not-pd": (
            mutate(lambda d: d["joints"][1]["link"]["inertia"].update(ixx=-0.001)),
            "joints[1].link.inertia",
        ),
        "limits-reversed": (
            mutate(lambda d: d["joints"][1]["limits"].update(position_deg=[50.0, 45.0])),
            "joints[1].limits.position_deg",
        ),
        "non-numeric": (mutate(lambda d: d.update(torque_limit="lots")), "torque_limit"),
        "missing-key": (mutate(lambda d: d.pop("gravity")), "gravity"),
        "not-a-mapping": ("- 1\n- 2\n", "mapping"),
    }


@pytest.mark.parametrize("case", list(_bad_cases()))
@pytest.mark.parametrize("command", ["validate", "model"])
def test_bad_robot_config_exits_2_with_key_path(tmp_path, case, command):
    data, expected = _bad_cases()[case]
    path = _write(tmp_path, data)
    args = (
        ["config", "validate", str(path)]
        if command == "validate"
        else ["model", "--robot", str(path)]
    )
    res = runner.invoke(app, args)
    assert res.exit_code == 2, res.output
    assert str(path) in res.output
    assert expected in res.output
    assert "Traceback" not in res.output


def test_missing_file_exits_2(tmp_path):
    res = runner.invoke(app, ["model", "--robot", str(tmp_path / "nope.yaml")])
    assert res.exit_code == 2
    assert "file not found" in res.output and "nope.yaml" in res.output


def test_bad_synthesis_config_exits_2(tmp_path):
    d = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    d["region"] = {"alpha": 0.8, "beta": 0.9}
    p = _write(tmp_path, d, "synthesis.yaml")
    res = runner.invoke(app, ["synthesize", "--config", str(p), "--out", str(tmp_path / "out")])
    assert res.exit_code == 2
    assert "region" in res.output and "beta" in res.output
    assert not (tmp_path / "out").exists()


def test_unknown_variant_lists_valid_ones(tmp_path):
    res = runner.invoke(app, ["synthesize", "--variant", "fancy", "--out", str(tmp_path)])
    assert res.exit_code == 2
    assert "weighted-bryson" in res.output


def test_shipped_configs_validate():
    root = default_config_path("robot", "x").parents[1]
    files = sorted(root.glob("*/*.yaml")) + sorted((root.parent / "experiments").glob("*.yaml"))
    kinds = set()
    for p in files:
        res = runner.invoke(app, ["config", "validate", str(p)])
        assert res.exit_code == 0, res.output
        kinds.add(res.output.split("valid ")[1].split()[0])
    assert kinds == {
        "robot",
        "synthesis",
        "scenario",
        "controller",
        "actuator",
        "bench",
        "experiment",
        "sweep",
        "bus",
    }


def test_schema_and_show(tmp_path):
    res = runner.invoke(app, ["config", "schema", "robot"])
    assert res.exit_code == 0 and '"joints"' in res.stdout
    res = runner.invoke(app, ["config", "show", str(default_config_path("synthesis", "thesis"))])
    assert res.exit_code == 0 and '"psi"' in res.stdout
    res = runner.invoke(app, ["config", "schema", "nonsense"])
    assert res.exit_code == 2


# --------------------------------------------------------------------------- CLI manners


def test_version_flag():
    from tiago_ftc import __version__

    res = runner.invoke(app, ["--version"])
    assert res.exit_code == 0 and __version__ in res.output


def _loaded_after(imports: str, modules: tuple[str, ...]) -> list[str]:
    """Which of ``modules`` a fresh interpreter has loaded after ``import <imports>``."""
    import subprocess
    import sys

    code = f"import sys, {imports}; print(','.join(m for m in {modules!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return [m for m in out.stdout.strip().split(",") if m]


def test_the_cli_answers_without_loading_the_numerics():
    """--version, --help and config commands answer at once: building the CLI imports neither
    CasADi, cvxpy, pandas nor matplotlib (each command imports what it needs when it runs), and
    the pipeline imports matplotlib only when it draws."""
    heavy = ("casadi", "cvxpy", "pandas", "matplotlib", "scipy")
    assert _loaded_after("tiago_ftc.cli.app", heavy) == []
    # a warm `run` (everything cached) draws nothing: the pipeline loads matplotlib only to draw
    pipeline = (
        "tiago_ftc.pipeline.batch, tiago_ftc.pipeline.evaluation, "
        "tiago_ftc.pipeline.synthesis_store, tiago_ftc.pipeline.workers"
    )
    assert _loaded_after(pipeline, ("matplotlib",)) == []


def test_json_error_object_on_failure(tmp_path):
    """--json: a failure prints one JSON error object on stdout (message, exit code, where)."""
    res = runner.invoke(app, ["synthesize", "--variant", "fancy", "--out", str(tmp_path), "--json"])
    assert res.exit_code == 2
    js = json.loads(res.stdout)
    assert js["exit_code"] == 2 and "fancy" in js["error"] and js["kind"] == "ConfigError"


def test_kind_is_detected_from_the_content(tmp_path):
    """A scenario saved outside configs/ is validated as a scenario, not as a robot."""
    src = default_config_path("scenarios", "mass-on-top").read_text()
    p = tmp_path / "anywhere.yaml"
    p.write_text(src)
    res = runner.invoke(app, ["config", "validate", str(p), "--json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["kind"] == "scenario"


def test_unwritable_out_exits_2_before_any_work(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("x")
    res = runner.invoke(app, ["synthesize", "--out", str(f / "sub")])
    assert res.exit_code == 2 and "--out" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "synthesis").exists()
    # Permission bits pass (the suite may run as root) but no file can be made: /proc.
    res = runner.invoke(
        app, ["run", "experiments/thesis.yaml", "--out", "/proc/tiago-ftc-out", "--json"]
    )
    assert res.exit_code == 2, res.output
    err = json.loads(res.stdout)
    assert err["exit_code"] == 2 and err["key_path"] == "out" and "not writable" in err["error"]


def test_experiment_paths_are_read_from_its_folder(tmp_path):
    """A robot given as a bare relative ``.urdf`` (or any relative path) is read from the
    experiment's folder, like its YAML references; a missing one names the key."""
    from tiago_ftc.config.loader import CONFIG_ROOT
    from tiago_ftc.pipeline.batch import plan_batch

    sub = tmp_path / "robots"
    sub.mkdir()
    urdf = CONFIG_ROOT / "robot" / "tiago_head_urdf.urdf"
    (sub / "head.urdf").write_text(urdf.read_text())
    exp = {
        "name": "rel",
        "robot": "robots/head.urdf",
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": [{"scenario": "step", "controllers": ["tuning-weighted-bryson"]}],
    }
    path = _write(tmp_path, exp, "exp.yaml")
    plan = plan_batch(path, tmp_path / "out")
    assert plan.robot.name == "tiago_head_urdf"
    assert [j.name for j in plan.robot.joints] == ["head_1_joint", "head_2_joint"]

    exp["robot"] = "robots/missing.urdf"
    path = _write(tmp_path, exp, "exp.yaml")
    r = runner.invoke(app, ["run", str(path), "--out", str(tmp_path / "out")])
    assert r.exit_code == 2
    assert "robot" in r.output and "missing.urdf" in r.output and "not found" in r.output
    assert not (tmp_path / "out").exists()


def test_a_servo_too_stiff_for_the_robot_is_refused_before_any_work(tmp_path):
    """The servo's smoothed friction on a light head needs more RK4 sub-steps than the shipped
    hardware scenario has: exit 2 at planning time, naming the file, the scenario and the
    sub-steps needed, and nothing written (not a failure after the synthesis)."""
    from tiago_ftc.config.loader import CONFIG_ROOT

    robot = _robot()
    robot["name"] = "light_head"
    for j in robot["joints"]:
        j["link"]["mass"] /= 4.0
        j["link"]["inertia"] = {k: v / 4.0 for k, v in j["link"]["inertia"].items()}
    rpath = _write(tmp_path, robot, "light.yaml")
    exp = {
        "name": "light",
        "robot": str(rpath),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": [{"scenario": "mass-on-top-hw", "controllers": ["complete-pio"]}],
    }
    path = _write(tmp_path, exp, "exp.yaml")
    r = runner.invoke(app, ["run", str(path), "--out", str(tmp_path / "out")])
    assert r.exit_code == 2, r.output
    flat = " ".join(r.output.split())
    assert "exp.yaml" in flat and "scenario[mass-on-top-hw].substeps" in flat
    assert "light_head" in flat and "sub-steps per sample" in flat
    assert not (tmp_path / "out").exists()


def test_validate_checks_an_experiment_as_run_would_plan_it(tmp_path):
    """``config validate`` on an experiment follows every file it names and checks what ``run``
    checks before any work (here: a missing robot and a reference beyond a joint limit)."""
    from tiago_ftc.config.loader import CONFIG_ROOT

    exp = {
        "name": "v",
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": [
            {"scenario": "no-fault", "controllers": ["complete", "pid"]},
            {"scenario": "step", "controllers": ["tuning-bryson"]},
        ],
    }
    path = _write(tmp_path, exp, "exp.yaml")
    res = runner.invoke(app, ["config", "validate", str(path), "--json"])
    assert res.exit_code == 0, res.output
    js = json.loads(res.stdout)
    assert (js["kind"], js["runs"], js["scenarios"]) == ("experiment", 3, 2)

    exp["robot"] = "nowhere/robot.yaml"
    res = runner.invoke(app, ["config", "validate", str(_write(tmp_path, exp, "exp.yaml"))])
    assert res.exit_code == 2 and "robot" in res.output and "not found" in res.output

    scen = yaml.safe_load(default_config_path("scenarios", "no-fault").read_text())
    scen["reference"]["sine"][1]["amplitude_deg"] = 80.0  # tilt limit is 45°
    exp["robot"] = str(CONFIG_ROOT / "robot" / "tiago_head.yaml")
    exp["runs"] = [{"scenario": str(_write(tmp_path, scen, "far.yaml")), "controllers": ["pid"]}]
    res = runner.invoke(app, ["config", "validate", str(_write(tmp_path, exp, "exp.yaml"))])
    assert res.exit_code == 2 and "leaves the position limit" in " ".join(res.output.split())


def test_a_shipped_scenario_copied_anywhere_still_runs(tmp_path):
    """Shipped resources resolve by name (``actuator: mx64_true``, ``csv: leaning_person``), so a
    scenario copied out of configs/scenarios/ keeps its servo models and tables; a file of that
    name beside the copy wins over the shipped one; a missing name lists the shipped ones."""
    import shutil

    from tiago_ftc.config.names import load_scenario

    for name in ("mass-on-top-hw", "leaning-person", "look-around"):
        copy = tmp_path / f"{name}.yaml"
        shutil.copy(default_config_path("scenarios", name), copy)
        res = runner.invoke(app, ["config", "validate", str(copy)])
        assert res.exit_code == 0, res.output
    hw = load_scenario(str(tmp_path / "mass-on-top-hw.yaml"))
    assert hw.hardware.actuator is not None and hw.hardware.identified is not None
    res = runner.invoke(
        app,
        [
            "simulate",
            "--scenario",
            str(tmp_path / "mass-on-top-hw.yaml"),
            "--controller",
            "complete-pio",
            "--duration",
            "0.5",
            "--out",
            str(tmp_path / "out"),
        ],
    )
    assert res.exit_code == 0, res.output
    # a table of the same name beside the copy is the user's own, and is used
    own = tmp_path / "leaning_person.csv"
    own.write_text("t,force\n0,0\n1,2\n")
    assert len(load_scenario(str(tmp_path / "leaning-person.yaml")).fault.magnitude.samples.t) == 2
    bad = tmp_path / "bad.yaml"
    data = yaml.safe_load((tmp_path / "mass-on-top-hw.yaml").read_text())
    data["hardware"]["actuator"] = "mx65"
    bad.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["config", "validate", str(bad)])
    assert res.exit_code == 2 and "hardware.actuator" in res.output
    assert "shipped actuator by name: mx64, mx64_true" in res.output


def test_the_emulator_refuses_a_scenario_whose_loads_are_bodies(tmp_path):
    """A MuJoCo-plant scenario (a payload body, a hand) behind the emulated bus would lose its
    load silently (the emulator's physics is the compiled plant): exit 2, naming the key,
    before any link is made."""
    from typer.testing import CliRunner

    from tiago_ftc.cli.app import app

    link = tmp_path / "tty"
    res = CliRunner().invoke(
        app, ["hardware", "emulate", "--link", str(link), "--scenario", "sliding-load"]
    )
    assert res.exit_code == 2 and "plant.engine" in res.output and "MuJoCo plant" in res.output
    assert not link.exists()
