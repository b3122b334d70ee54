"""Config kinds by name, and guessing the kind of a file from its folder."""

from __future__ import annotations

from pathlib import Path

from pydantic import BaseModel

from tiago_ftc.config.actuator import ActuatorConfig, BenchConfig
from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.experiment import ExperimentConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.config.sweep import SweepConfig

__all__ = ["KINDS", "detect_kind"]

KINDS: dict[str, type[BaseModel]] = {
    "robot": RobotConfig,
    "synthesis": SynthesisConfig,
    "scenario": ScenarioConfig,
    "controller": ControllerConfig,
    "experiment": ExperimentConfig,
    "sweep": SweepConfig,
    "actuator": ActuatorConfig,
    "bench": BenchConfig,
}


def detect_kind(path: str | Path, data: dict | None = None) -> str:
    """Kind of a config file from its folder (``configs/robot/x.yaml`` → ``robot``); in
    ``experiments/`` a file with ``dimensions`` is a sweep, otherwise a batch experiment."""
    parent = Path(path).resolve().parent.name
    aliases = {"scenarios": "scenario", "controllers": "controller", "experiments": "experiment"}
    kind = aliases.get(parent, parent)
    if kind == "experiment" and data is not None and "dimensions" in data:
        return "sweep"
    return kind if kind in KINDS else "robot"
