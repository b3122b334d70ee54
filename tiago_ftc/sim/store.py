"""Run files: ``DIR/runs/<scenario>/<controller>.csv`` and a JSON sidecar (SPEC §12.3)."""

from __future__ import annotations

import json
from pathlib import Path

from tiago_ftc.config.experiment import ControllerConfig, ScenarioConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.io import atomic_write, atomic_write_text, config_hash, package_versions, to_jsonable
from tiago_ftc.sim.run import RunResult

__all__ = ["run_paths", "run_key", "write_run", "read_sidecar", "run_summary", "CSV_FLOAT_FORMAT"]

#: Nine significant digits: sub-µrad resolution at a third of the file size of full precision.
CSV_FLOAT_FORMAT = "%.9g"


def run_paths(out: Path, scenario: str, controller: str) -> tuple[Path, Path]:
    """(csv, json) paths of a run."""
    d = Path(out) / "runs" / scenario
    return d / f"{controller}.csv", d / f"{controller}.json"


def resolved_inputs(
    robot: RobotConfig,
    synth: SynthesisConfig,
    scenario: ScenarioConfig,
    controller: ControllerConfig,
    seed: int,
    duration: float | None,
    synthesis_hash: str,
) -> dict:
    """Everything a run's numbers depend on, as plain JSON."""
    return {
        "robot": json.loads(robot.model_dump_json()),
        "synthesis": json.loads(synth.model_dump_json()),
        "synthesis_hash": synthesis_hash,
        "scenario": json.loads(scenario.model_dump_json()),
        "controller": json.loads(controller.model_dump_json()),
        "seed": seed,
        "duration": scenario.duration if duration is None else duration,
    }


def run_key(resolved: dict) -> str:
    """Hash of a run's resolved inputs."""
    return config_hash(resolved)


def write_run(out: Path, res: RunResult, resolved: dict, backend: str) -> tuple[Path, Path]:
    """Write the CSV and its sidecar atomically; returns their paths."""
    csv, side = run_paths(out, res.scenario, res.controller)
    atomic_write(
        csv,
        lambda p: res.data.to_csv(
            p, index=False, float_format=CSV_FLOAT_FORMAT, lineterminator="\n"
        ),
    )
    meta = {
        "scenario": res.scenario,
        "controller": res.controller,
        "key": run_key(resolved),
        "seed": res.seed,
        "steps": res.steps,
        "diverged": res.diverged,
        "diverged_at_s": res.diverged_at,
        "mse_deg2": res.mse_deg2(),
        "wall_time_s": res.wall_time_s,
        "build_time_s": res.build_time_s,
        "backend": backend,
        "versions": package_versions(),
        "resolved_config": resolved,
    }
    atomic_write_text(side, json.dumps(to_jsonable(meta), indent=2, sort_keys=True))
    return csv, side


def read_sidecar(path: Path) -> dict | None:
    """The sidecar of a run, or None if missing or unreadable."""
    try:
        return json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError):
        return None


def run_summary(res: RunResult, csv: Path, side: Path, skipped: bool = False) -> dict:
    """The per-run summary of ``simulate --json`` / ``run --json`` (SPEC §12.2)."""
    return {
        "scenario": res.scenario,
        "controller": res.controller,
        "csv": str(csv),
        "sidecar": str(side),
        "diverged": res.diverged,
        "diverged_at_s": res.diverged_at,
        "mse_deg2": res.mse_deg2(),
        "wall_time_s": res.wall_time_s,
        "build_time_s": res.build_time_s,
        "steps": res.steps,
        "skipped": skipped,
    }
