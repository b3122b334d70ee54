"""Resolve scenario and controller names (or paths) to validated configs."""

from __future__ import annotations

from pathlib import Path

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.loader import CONFIG_ROOT, load_config
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import ConfigError

__all__ = ["scenario_path", "available", "load_scenario", "load_controller"]


def available(kind: str) -> list[str]:
    """Names of the shipped configs of a kind (``scenarios`` or ``controllers``)."""
    return sorted(p.stem for p in (CONFIG_ROOT / kind).glob("*.yaml"))


def _resolve(kind: str, name: str, option: str) -> Path:
    p = Path(name)
    if p.suffix in (".yaml", ".yml") or p.is_file():
        return p
    f = CONFIG_ROOT / kind / f"{name}.yaml"
    if not f.is_file():
        raise ConfigError(
            f"unknown {kind[:-1]} {name!r}; valid: {', '.join(available(kind))} "
            f"(or a path to a YAML file)",
            key_path=option,
        )
    return f


def scenario_path(name: str) -> Path:
    """The file a scenario name or path refers to (ConfigError for an unknown name)."""
    return _resolve("scenarios", name, "scenario")


def load_scenario(name: str) -> ScenarioConfig:
    """A shipped scenario by name, or a user's scenario file by path."""
    return load_config(_resolve("scenarios", name, "scenario"), ScenarioConfig)


def load_controller(name: str) -> ControllerConfig:
    """A shipped controller by name, or a controller file by path."""
    return load_config(_resolve("controllers", name, "controller"), ControllerConfig)
