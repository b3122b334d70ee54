"""Run a scenario for several controllers against a cached synthesis and store the runs."""

from __future__ import annotations

from pathlib import Path

from tiago_ftc.config.experiment import ControllerConfig, ScenarioConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.errors import ConfigError
from tiago_ftc.sim.run import simulate
from tiago_ftc.sim.store import resolved_inputs, run_summary, write_run
from tiago_ftc.synthesis.store import ensure_synthesis, load_designs

__all__ = ["run_scenario", "required_variants"]


def required_variants(synth: SynthesisConfig, controllers: list[ControllerConfig]) -> list[str]:
    """PDC variants the controllers need; a ConfigError if one is not configured."""
    need = []
    for c in controllers:
        if c.law == "pdc":
            if c.variant not in synth.variants:
                raise ConfigError(
                    f"controller {c.name!r} needs variant {c.variant!r}, which the synthesis "
                    f"config does not define (defined: {', '.join(synth.variants)})",
                    key_path="variant",
                )
            if c.variant not in need:
                need.append(c.variant)
    return need


def run_scenario(
    robot: RobotConfig,
    synth: SynthesisConfig,
    scenario: ScenarioConfig,
    controllers: list[ControllerConfig],
    out: Path,
    seed: int = 0,
    duration: float | None = None,
    backend: str = "auto",
) -> list[dict]:
    """Simulate ``scenario`` for each controller and write the run files.

    Returns
    -------
    list of dict
        One summary per run (SPEC §12.2 ``simulate --json`` keys).
    """
    variants = required_variants(synth, controllers)
    summary, sdir, _ = ensure_synthesis(robot, synth, variants, out)
    arrays = load_designs(sdir)
    rows = []
    for c in controllers:
        res = simulate(
            robot, synth, scenario, c, arrays, seed=seed, duration=duration, backend=backend
        )
        resolved = resolved_inputs(robot, synth, scenario, c, seed, duration, summary["hash"])
        csv, side = write_run(out, res, resolved, backend)
        rows.append(run_summary(res, csv, side))
    return rows
