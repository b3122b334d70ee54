"""Shared fixtures and the tolerance tiers of STYLE.md."""

from __future__ import annotations

import os
import shutil
import tempfile

import numpy as np
import pytest

from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.takagi_sugeno.model import build_ts_model


def as_from_a_terminal() -> None:
    """``preexec_fn``: the child starts with SIGINT's default disposition, as a command typed
    at a terminal does. A suite started in the background (``cmd &`` in a script, a CI runner)
    ignores SIGINT, every child inherits that, and Python then installs no Ctrl-C handler."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)


def interrupt_when(cmd: list[str], ready, timeout: float = 120.0) -> tuple[int, float, str]:
    """Start ``cmd`` in its own process group, wait until ``ready()`` is true (some work is
    finished), send SIGINT to the whole group as a terminal's Ctrl-C would, and wait.

    The time is the command's own exit (when a shell's prompt comes back); the group's other
    processes (the workers' fork server finishing its teardown) must be gone within 10 s more:
    nothing is left behind.

    Returns
    -------
    returncode, seconds from the signal to the command's exit, stderr
    """
    import signal
    import subprocess
    import time

    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        p = subprocess.Popen(
            cmd, stdout=out, stderr=err, start_new_session=True, preexec_fn=as_from_a_terminal
        )
        deadline = time.time() + timeout
        while time.time() < deadline and not ready():
            time.sleep(0.05)
        if not ready():
            p.kill()
            raise AssertionError("no work finished in time")
        t0 = time.time()
        os.killpg(p.pid, signal.SIGINT)
        p.wait(timeout=30)
        elapsed = time.time() - t0
        for _ in range(200):  # the rest of the group leaves by itself
            try:
                os.killpg(p.pid, 0)
            except ProcessLookupError:
                break
            time.sleep(0.05)
        else:
            os.killpg(p.pid, signal.SIGKILL)
            raise AssertionError("processes of the command were left behind")
        err.seek(0)
        return p.returncode, elapsed, err.read().decode(errors="replace")


#: Exact algebra (symbolic identities evaluated in floating point).
TOL_EXACT = 1e-10
#: One integration step against a tight reference, rad.
TOL_STEP = 1e-9
#: Interior-point solutions.
TOL_IPM = 1e-6


@pytest.fixture(scope="session")
def robot_cfg() -> RobotConfig:
    return load_config(default_config_path("robot", "tiago_head"), RobotConfig)


@pytest.fixture(scope="session")
def synth_cfg() -> SynthesisConfig:
    return load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)


@pytest.fixture(scope="session")
def dyn() -> HeadDynamics:
    return HeadDynamics.default()


@pytest.fixture(scope="session")
def ts_exact(dyn):
    return build_ts_model(dyn, 0.01, "exact")


@pytest.fixture(scope="session")
def ts_thesis(dyn):
    return build_ts_model(dyn, 0.01, "thesis")


def head_closed_loop(head: str, variant: str):
    """A shipped head's derived synthesis config and the closed-loop model of one variant:
    ``(cfg, aug, rule names, variant)``."""
    from tiago_ftc.cli.common import synthesis_config
    from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
    from tiago_ftc.synthesis.stage import _augmented, _ts_model

    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / f"{head}.yaml")
    cfg = synthesis_config(None, robot)
    v = cfg.variants[variant]
    aug, names = _augmented(cfg, _ts_model(robot, cfg), v, cfg.variant_integral_gain(variant))
    return cfg, aug, names, v


def box_samples(dyn: HeadDynamics, n: int, seed: int) -> np.ndarray:
    """States x = [θ̇1, θ̇2, θ1, θ2] uniform in the operating box, (n, 4)."""
    ch = dyn.chain
    rng = np.random.default_rng(seed)
    lo = np.array([-ch.qd_max[0], -ch.qd_max[1], ch.q_min[0], ch.q_min[1]])
    hi = np.array([ch.qd_max[0], ch.qd_max[1], ch.q_max[0], ch.q_max[1]])
    return rng.uniform(lo, hi, size=(n, 4))


#: Files whose tests take longest, scheduled first so that no worker is left with a long tail
#: (``make test`` runs one file per xdist worker).
_LONG_FILES = (
    "test_evaluate.py",
    "test_urdf.py",
    "test_sweep.py",
    "test_sim.py",
    "test_synthesis.py",
    "test_servo.py",
)


def pytest_collection_modifyitems(config, items):
    def rank(item) -> int:
        name = item.path.name
        return _LONG_FILES.index(name) if name in _LONG_FILES else len(_LONG_FILES)

    items.sort(key=rank)  # stable: the order within a file is kept


def pytest_configure(config):
    """One synthesis cache for the whole run (xdist workers and CLI subprocesses inherit it).

    Each test still gets its own results folder; the shared cache only spares re-solving the
    same LMIs in every one of them (``TIAGO_FTC_SYNTHESIS_CACHE``, docs/architecture.md).
    Tests of solving itself unset it.
    """
    # The suite checks numbers, not speed (make bench does): loops compile at -O0, which is
    # twice as fast to build and gives the same bits (test_every_optimisation_level_...).
    os.environ.setdefault("TIAGO_FTC_OPT_LEVEL", "0")
    if hasattr(config, "workerinput") or os.environ.get("TIAGO_FTC_SYNTHESIS_CACHE"):
        return  # an xdist worker (the controller set it) or the user's own cache
    d = tempfile.mkdtemp(prefix="tiago-ftc-synthesis-")
    os.environ["TIAGO_FTC_SYNTHESIS_CACHE"] = d
    config._tiago_ftc_synthesis_cache = d


def pytest_unconfigure(config):
    d = getattr(config, "_tiago_ftc_synthesis_cache", None)
    if d:
        shutil.rmtree(d, ignore_errors=True)
        os.environ.pop("TIAGO_FTC_SYNTHESIS_CACHE", None)


def assert_export_steps_as_casadi(tmp_path, variant: str, update: dict, controller: str) -> dict:
    """Synthesise the thesis's weighted-bryson as ``variant`` with ``update`` (a condition set
    or a model form), export ``complete-pio`` on it as ``controller``, build the C99 library
    and check that it steps exactly as the CasADi controller over 200 random samples.
    Returns the export's ``params.yaml`` parameters."""
    import subprocess

    import yaml
    from typer.testing import CliRunner

    from tiago_ftc.cli.app import app
    from tiago_ftc.config.loader import default_config_path, load_config
    from tiago_ftc.config.models import RobotConfig, SynthesisConfig
    from tiago_ftc.config.names import load_controller
    from tiago_ftc.control.controller import Controller, ExportedController
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

    synth = yaml.safe_load(default_config_path("synthesis", "thesis").read_text())
    synth["variants"][variant] = synth["variants"]["weighted-bryson"] | update
    (tmp_path / "synth.yaml").write_text(yaml.safe_dump(synth))
    ctrl = yaml.safe_load(default_config_path("controllers", "complete-pio").read_text())
    ctrl |= {"name": controller, "variant": variant}
    (tmp_path / "ctrl.yaml").write_text(yaml.safe_dump(ctrl))
    res, out = tmp_path / "res", tmp_path / "export"
    cfg = ["--config", str(tmp_path / "synth.yaml")]
    r = CliRunner().invoke(app, ["synthesize", *cfg, "--variant", variant, "--out", str(res)])
    assert r.exit_code == 0, r.output
    r = CliRunner().invoke(
        app, ["export", "--controller", str(tmp_path / "ctrl.yaml"), *cfg, "--results",
              str(res), "--out", str(out)],
    )  # fmt: skip
    assert r.exit_code == 0, r.output
    b = subprocess.run(["make", "-C", str(out)], capture_output=True, text=True)
    assert b.returncode == 0, b.stdout + b.stderr
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    syn = load_config(tmp_path / "synth.yaml", SynthesisConfig)
    designs = ensure_synthesis(robot=robot, synthesis=syn, variants=[variant], out=res).result
    py = Controller.from_synthesis(
        load_controller(str(tmp_path / "ctrl.yaml")), robot=robot, designs=designs,
        psi=syn.psi_value,
    )  # fmt: skip
    c = ExportedController(out)
    rng = np.random.default_rng(0)
    for _ in range(200):
        y, ref = rng.normal(size=3) * 0.3, rng.normal(size=4) * 0.3
        (tau_a, f_a), (tau_b, f_b) = py.step(y, ref), c.step(y, ref)
        assert np.array_equal(tau_a, tau_b) and np.array_equal(f_a, f_b)
    return yaml.safe_load((out / "params.yaml").read_text())["tiago_ftc_controller"][
        "ros__parameters"
    ]
