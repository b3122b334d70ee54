"""The run store: runs belong to the experiment that made them.

Layout under the results folder ``out``::

    <out>/<experiment>/experiment.json              manifest: the runs it lists, their keys
    <out>/<experiment>/runs/<scenario>/<controller>.csv   one row per sample, SI units
    <out>/<experiment>/runs/<scenario>/<controller>.json  RunRecord sidecar

A run is identified by experiment, scenario and controller names *and* the hash of its resolved
inputs (``key``). Ad-hoc ``simulate`` runs go to the ``adhoc`` experiment; writing a run whose
name exists with another key is refused (:class:`RunConflictError`, exit 2) unless the caller
replaces it on purpose — an experiment re-running its own changed run does.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pandas as pd

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import RunConflictError
from tiago_ftc.io import (
    atomic_write,
    config_hash,
    csv_bytes,
    package_versions,
    read_json,
    write_json,
)
from tiago_ftc.pipeline import csv_format
from tiago_ftc.pipeline.csv_format import format_rows_bytes
from tiago_ftc.sim.run import RunRecord, RunResult

__all__ = [
    "CSV_FLOAT_FORMAT",
    "experiment_dir",
    "run_paths",
    "resolved_inputs",
    "run_key",
    "read_record",
    "check_conflict",
    "write_run",
    "write_trace_csv",
    "read_run",
    "read_manifest",
    "write_manifest",
]

#: Nine significant digits: sub-µrad resolution at a third of the file size of full precision.
CSV_FLOAT_FORMAT = "%.9g"
MANIFEST = "experiment.json"


def experiment_dir(out: Path, experiment: str) -> Path:
    """``<out>/<experiment>``."""
    return Path(out) / experiment


def run_paths(out: Path, experiment: str, scenario: str, controller: str) -> tuple[Path, Path]:
    """(csv, sidecar) paths of a run."""
    d = experiment_dir(out, experiment) / "runs" / scenario
    return d / f"{controller}.csv", d / f"{controller}.json"


def resolved_inputs(
    robot: RobotConfig,
    synth: SynthesisConfig,
    scenario: ScenarioConfig,
    controller: ControllerConfig,
    seed: int,
    duration: float | None,
    synthesis_hash: str,
    plant: RobotConfig | None = None,
) -> dict:
    """Everything a run's numbers depend on, as plain JSON (``plant``: a structural mismatch)."""
    out = {
        "robot": robot.model_dump(mode="json"),
        "synthesis": synth.model_dump(mode="json"),
        "synthesis_hash": synthesis_hash,
        "scenario": scenario.model_dump(mode="json"),
        "controller": controller.model_dump(mode="json"),
        "seed": seed,
        "duration": scenario.duration if duration is None else duration,
    }
    if plant is not None:
        out["plant"] = plant.model_dump(mode="json")
    return out


def run_key(resolved: dict) -> str:
    """Hash of a run's resolved inputs."""
    return config_hash(resolved)


def read_record(sidecar: Path) -> RunRecord | None:
    """The sidecar of a run, or None if missing, unreadable or of another schema."""
    data = read_json(sidecar)
    if data is None:
        return None
    try:
        return RunRecord.model_validate(data)
    except ValueError:
        return None


def check_conflict(out: Path, experiment: str, scenario: str, controller: str, key: str) -> None:
    """Refuse to overwrite a stored run of the same name that was made from other inputs.

    Raises
    ------
    RunConflictError
        With the stored and the new key and what to do instead.
    """
    csv, side = run_paths(out, experiment, scenario, controller)
    rec = read_record(side)
    if rec is not None and rec.key != key and csv.is_file():
        raise RunConflictError(
            f"run {scenario}/{controller} of experiment {experiment!r} exists with other inputs "
            f"(stored key {rec.key}, new key {key}); give the scenario another name, store it "
            "elsewhere with --experiment NAME, or overwrite it on purpose with --replace",
            file=str(side),
        )


def write_trace_csv(path: Path, data: pd.DataFrame) -> Path:
    """A run's trace as CSV (:data:`CSV_FLOAT_FORMAT`), written atomically from the compiled
    formatter's bytes (Python's formatting where there is no compiler: the same bytes)."""
    body = csv_bytes(data, CSV_FLOAT_FORMAT, format_rows_bytes)
    return atomic_write(path, lambda p: p.write_bytes(body))


def write_run(
    out: Path, experiment: str, result: RunResult, resolved: dict
) -> tuple[RunRecord, Path, Path]:
    """Write the CSV and its sidecar atomically; returns the record and both paths."""
    csv, side = run_paths(out, experiment, result.scenario, result.controller)
    write_trace_csv(csv, result.data)
    rec = RunRecord(
        experiment=experiment,
        scenario=result.scenario,
        controller=result.controller,
        key=run_key(resolved),
        seed=result.seed,
        steps=result.steps,
        diverged=result.diverged,
        diverged_at_s=result.diverged_at,
        mse_deg2=result.mse_deg2(),
        wall_time_s=result.wall_time_s,
        build_time_s=result.build_time_s,
        backend=result.backend,
        limits=result.limits,
        versions=package_versions(),
        resolved_config=resolved,
    )
    write_json(side, rec.model_dump(mode="json"))
    return rec, csv, side


def read_trace(csv: Path) -> pd.DataFrame:
    """A stored run's trace (its CSV: ``t`` and the log columns, SI units).

    The frame ``pandas.read_csv`` gives, bit for bit (tested), read by the compiled parser
    (:func:`~tiago_ftc.pipeline.csv_format.parse_rows`: 9.5 instead of 20.5 ms for a 60 s
    run; the evaluation reads every run, and the figure workers read theirs again), or by
    pandas itself where that parser is missing or the file is not one of ours.
    """
    raw = Path(csv).read_bytes()
    head, sep, body = raw.partition(b"\n")
    names = head.decode("utf-8", errors="replace").split(",")
    simple = sep and body and b'"' not in head and len(set(names)) == len(names)
    got = csv_format.parse_rows(body, len(names)) if simple else None
    if got is None:
        return pd.read_csv(io.BytesIO(raw))
    values, integers = got
    if integers.any() and np.abs(values[:, integers]).max(initial=0.0) >= 2.0**53:
        return pd.read_csv(io.BytesIO(raw))  # integers beyond a double's: pandas decides
    cols = np.asfortranarray(values)  # each column contiguous, as read_csv builds them
    return pd.DataFrame(
        {n: cols[:, j].astype(np.int64) if integers[j] else cols[:, j] for j, n in enumerate(names)}
    )


def read_run(out: Path, experiment: str, scenario: str, controller: str):
    """(RunRecord, DataFrame) of a stored run, or None when it is missing or incomplete."""
    csv, side = run_paths(out, experiment, scenario, controller)
    rec = read_record(side)
    if rec is None or not csv.is_file():
        return None
    return rec, read_trace(csv)


def read_manifest(out: Path, experiment: str) -> dict | None:
    """``experiment.json`` of an experiment, or None."""
    return read_json(experiment_dir(out, experiment) / MANIFEST)


def write_manifest(out: Path, experiment: str, manifest: dict) -> Path:
    """Write ``experiment.json`` atomically."""
    return write_json(experiment_dir(out, experiment) / MANIFEST, manifest)


def list_experiments(out: Path) -> list[str]:
    """Names of the experiments with a manifest under ``out``."""
    root = Path(out)
    if not root.is_dir():
        return []
    return sorted(p.parent.name for p in root.glob(f"*/{MANIFEST}"))
