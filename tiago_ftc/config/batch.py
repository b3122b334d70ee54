"""Pydantic model of a batch experiment file (``experiments/*.yaml``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field, PositiveFloat

from tiago_ftc.config.models import StrictModel

__all__ = ["RunGroup", "ExperimentConfig", "resolve_relative"]


class RunGroup(StrictModel):
    """One scenario with the controllers to run on it."""

    scenario: str = Field(description="scenario name or path (relative to the experiment file)")
    controllers: list[str] = Field(min_length=1)


class ExperimentConfig(StrictModel):
    """A batch: synthesis (cached) → runs (skipped when unchanged) → evaluate."""

    name: str
    title: str = "tiago-ftc experiment"
    robot: str = "../configs/robot/tiago_head.yaml"
    synthesis: str = "../configs/synthesis/thesis.yaml"
    seed: int = 0
    duration: PositiveFloat | None = None
    runs: list[RunGroup] = Field(min_length=1)


def resolve_relative(value: str, base: Path) -> str:
    """A path given relative to the experiment file, or a shipped config name unchanged."""
    p = Path(value)
    if p.suffix in (".yaml", ".yml") and not p.is_absolute():
        return str((base / p).resolve())
    return value
