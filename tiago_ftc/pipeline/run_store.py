"""The run store: runs belong to the experiment that made them.

Layout under the results folder ``out``::

    <out>/<experiment>/experiment.json              manifest: the runs it lists, their keys
    <out>/<experiment>/runs/<scenario>/<controller>.parquet   one row per sample, SI units
                                                    (or .csv: ``trace_format="csv"``)
    <out>/<experiment>/runs/<scenario>/<controller>.json  RunRecord sidecar

A run is identified by experiment, scenario and controller names *and* the hash of its resolved
inputs (``key``). Ad-hoc ``simulate`` runs go to the ``adhoc`` experiment; writing a run whose
name exists with another key is refused (:class:`RunConflictError`, exit 2) unless the caller
replaces it on purpose — an experiment re-running its own changed run does.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import ConfigError, RunConflictError
from tiago_ftc.io import atomic_write, config_hash, package_versions, read_json, write_json
from tiago_ftc.sim.layout import column_unit
from tiago_ftc.sim.limits import run_verdict
from tiago_ftc.sim.run import RunRecord, RunResult

__all__ = [
    "TRACE_FORMATS",
    "UNITS_KEY",
    "check_trace_format",
    "experiment_dir",
    "run_paths",
    "find_trace",
    "resolved_inputs",
    "run_key",
    "read_record",
    "check_conflict",
    "write_run",
    "write_trace",
    "read_trace",
    "trace_units",
    "read_run",
    "read_manifest",
    "write_manifest",
]

MANIFEST = "experiment.json"
#: Formats a run's trace is stored in, the default first (the file's suffix names it).
TRACE_FORMATS = ("parquet", "csv")
#: Key of the Parquet schema metadata that holds the columns' units (JSON: column → unit).
UNITS_KEY = b"tiago_ftc.units"


def check_trace_format(fmt: str, key_path: str = "--trace-format") -> str:
    """``fmt`` if it is one of :data:`TRACE_FORMATS`, else a :class:`ConfigError` (exit 2)."""
    if fmt not in TRACE_FORMATS:
        raise ConfigError(
            f"expected one of {', '.join(TRACE_FORMATS)}, got {fmt!r}", key_path=key_path
        )
    return fmt


def experiment_dir(out: Path, experiment: str) -> Path:
    """``<out>/<experiment>``."""
    return Path(out) / experiment


def run_paths(
    out: Path, experiment: str, scenario: str, controller: str, trace_format: str = "parquet"
) -> tuple[Path, Path]:
    """(trace, sidecar) paths of a run whose trace is stored as ``trace_format``."""
    d = experiment_dir(out, experiment) / "runs" / scenario
    return d / f"{controller}.{trace_format}", d / f"{controller}.json"


def find_trace(out: Path, experiment: str, scenario: str, controller: str) -> Path | None:
    """The stored trace of a run, whichever of :data:`TRACE_FORMATS` it is in, or None."""
    for fmt in TRACE_FORMATS:
        path = run_paths(out, experiment, scenario, controller, fmt)[0]
        if path.is_file():
            return path
    return None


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


def write_trace(path: Path, data: pd.DataFrame) -> Path:
    """A run's trace, atomically, in the format its suffix names.

    Parquet (pyarrow): every value as computed (float64), the columns' units in the schema
    metadata (:data:`UNITS_KEY`). CSV (pyarrow's writer): a header row, then every value in
    the shortest decimal that reads back as the same double, so both formats hold the same
    numbers.
    """
    path = Path(path)
    if path.suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pandas(data, preserve_index=False)
        units = {c: column_unit(c) for c in data.columns}
        meta = dict(table.schema.metadata or {}) | {UNITS_KEY: json.dumps(units).encode()}
        table = table.replace_schema_metadata(meta)
        return atomic_write(path, lambda p: pq.write_table(table, p, compression="zstd"))
    if path.suffix == ".csv":
        import pyarrow as pa
        import pyarrow.csv as pcsv

        table = pa.Table.from_pandas(data, preserve_index=False)
        options = pcsv.WriteOptions(include_header=False)

        def write(p: Path) -> None:
            with open(p, "wb") as fh:
                fh.write((",".join(map(str, data.columns)) + "\n").encode())
                pcsv.write_csv(table, fh, options)

        return atomic_write(path, write)
    raise ValueError(f"no trace format for {path.name!r} (expected {TRACE_FORMATS})")


def read_trace(path: Path) -> pd.DataFrame:
    """A stored trace (``t`` and the log columns, SI units), Parquet or CSV by its suffix."""
    path = Path(path)
    if path.suffix == ".parquet":
        return pd.read_parquet(path, engine="pyarrow")
    return pd.read_csv(path)


def trace_units(path: Path) -> dict[str, str]:
    """The units stored with a Parquet trace (column → unit); empty for a CSV."""
    if Path(path).suffix != ".parquet":
        return {}
    import pyarrow.parquet as pq

    meta = pq.read_schema(path).metadata or {}
    return json.loads(meta.get(UNITS_KEY, b"{}"))


def write_run(
    out: Path, experiment: str, result: RunResult, resolved: dict, trace_format: str = "parquet"
) -> tuple[RunRecord, Path, Path]:
    """Write the trace and its sidecar atomically; returns the record and both paths.

    A trace of the run in the other format is removed: one run, one trace.
    """
    trace, side = run_paths(out, experiment, result.scenario, result.controller, trace_format)
    write_trace(trace, result.data)
    for fmt in TRACE_FORMATS:
        if fmt != trace_format:
            run_paths(out, experiment, result.scenario, result.controller, fmt)[0].unlink(
                missing_ok=True
            )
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
        verdict=run_verdict(result.data, result.diverged),
        loads=result.loads,
        versions=package_versions(),
        resolved_config=resolved,
    )
    write_json(side, rec.model_dump(mode="json"))
    return rec, trace, side


def read_run(out: Path, experiment: str, scenario: str, controller: str):
    """(RunRecord, DataFrame) of a stored run, or None when it is missing or incomplete."""
    _, side = run_paths(out, experiment, scenario, controller)
    rec = read_record(side)
    trace = find_trace(out, experiment, scenario, controller)
    if rec is None or trace is None:
        return None
    return rec, read_trace(trace)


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
