"""Config kinds by name, and guessing the kind of a file from its folder."""

from __future__ import annotations

from pathlib import Path

from pydantic import BaseModel

from tiago_ftc.config.actuator import ActuatorConfig, BenchConfig
from tiago_ftc.config.bus import BusConfig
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
    "bus": BusConfig,
}


#: Keys that only one kind of file has at its top level (content first, docs/performance.md).
_SIGNATURES: tuple[tuple[str, tuple[str, ...]], ...] = (
    # Most specific first: controllers and benches also have a 'reference' key.
    ("sweep", ("dimensions",)),
    ("experiment", ("runs",)),
    # before robot: a bus file has joints too
    ("bus", ("baudrate", "reply_timeout_ms", "safety", "model_number")),
    ("robot", ("joints", "urdf")),
    ("bench", ("band_deg", "settle_time", "velocity_noise")),
    ("actuator", ("torque_map", "friction", "current_limit_mA")),
    ("controller", ("law", "observer", "estimator")),
    ("synthesis", ("variants", "weights", "premises", "ruio", "pio")),
    ("scenario", ("reference", "fault")),
)


def detect_kind(path: str | Path, data: dict | None = None) -> str:
    """Kind of a config file: from its top-level keys (a scenario saved anywhere is still a
    scenario), else from its folder (``configs/robot/x.yaml`` → ``robot``); a ``.urdf`` is a
    robot."""
    if Path(path).suffix.lower() == ".urdf":
        return "robot"
    if data:
        keys = set(data)
        for kind, sig in _SIGNATURES:
            if keys & set(sig):
                return kind
    parent = Path(path).resolve().parent.name
    aliases = {"scenarios": "scenario", "controllers": "controller", "experiments": "experiment"}
    kind = aliases.get(parent, parent)
    return kind if kind in KINDS else "robot"
