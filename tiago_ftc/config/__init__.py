"""Configuration models and loaders."""

from tiago_ftc.config.loader import (
    CONFIG_ROOT,
    default_config_path,
    load_config,
    load_yaml,
    validate,
)
from tiago_ftc.config.models import RobotConfig, SynthesisConfig

__all__ = [
    "CONFIG_ROOT",
    "RobotConfig",
    "SynthesisConfig",
    "default_config_path",
    "load_config",
    "load_yaml",
    "validate",
]
