"""Process-pool worker: one run from plain data (config dicts + arrays), files written atomically.

Kept free of the synthesis imports so that a spawned worker starts quickly.
"""

from __future__ import annotations

from pathlib import Path

from tiago_ftc.config.experiment import ControllerConfig, ScenarioConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.sim.run import simulate
from tiago_ftc.sim.store import run_summary, write_run

__all__ = ["run_task"]


def run_task(task: dict) -> dict:
    """Simulate and store one run.

    Parameters
    ----------
    task : dict
        ``robot``, ``synthesis``, ``scenario``, ``controller`` (config dicts), ``arrays``
        (synthesis arrays by stem), ``seed``, ``duration``, ``out``, ``resolved``, ``backend``.

    Returns
    -------
    dict
        The run summary (``simulate --json`` keys).
    """
    robot = RobotConfig.model_validate(task["robot"])
    synth = SynthesisConfig.model_validate(task["synthesis"])
    scen = ScenarioConfig.model_validate(task["scenario"])
    ctrl = ControllerConfig.model_validate(task["controller"])
    res = simulate(
        robot,
        synth,
        scen,
        ctrl,
        task["arrays"],
        seed=task["seed"],
        duration=task["duration"],
        backend=task["backend"],
    )
    csv, side = write_run(Path(task["out"]), res, task["resolved"], task["backend"])
    return run_summary(res, csv, side)
