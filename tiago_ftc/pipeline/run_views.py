"""A look at stored runs without writing code: ``tiago-ftc plot`` and ``tiago-ftc compare``.

A run is named as the run store knows it — ``SCENARIO/CONTROLLER`` (searched in every
experiment of the store: the ``adhoc`` one when it holds the run, else the one experiment that
does) or ``EXPERIMENT/SCENARIO/CONTROLLER`` — or given as a
trace file (``.parquet`` or ``.csv``, with its sidecar ``.json`` beside it when there is one).
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.errors import ConfigError
from tiago_ftc.evaluate.metrics import TRACE_METRIC_UNITS, trace_metrics
from tiago_ftc.io import atomic_write
from tiago_ftc.pipeline.run_store import (
    find_trace,
    list_experiments,
    read_record,
    read_trace,
    run_paths,
)
from tiago_ftc.sim.run import RunRecord

__all__ = ["LoadedRun", "load_run", "compare_table", "plot_runs", "PLOT_SUFFIXES"]

#: File types ``plot`` writes.
PLOT_SUFFIXES = (".png", ".pdf")

#: The trace columns a run needs to be plotted and compared.
_NEEDED = ("t", "theta1", "theta2", "theta1_des", "theta2_des", "tau1", "tau2")


@dataclass(frozen=True)
class LoadedRun:
    """One run to look at.

    Attributes
    ----------
    label : str
        How tables and legends name it (``scenario/controller``, or the file's name).
    scenario, controller : str
        From its sidecar; a bare file without one: the file's folder and stem.
    data : pandas.DataFrame
        Its trace (rad, rad/s, N·m).
    record : RunRecord or None
        Its sidecar (resolved configs, limits), None for a file without one.
    source : Path
        The trace file.
    """

    label: str
    scenario: str
    controller: str
    data: pd.DataFrame
    record: RunRecord | None
    source: Path

    @property
    def robot(self) -> RobotConfig | None:
        """The robot the run was simulated on (its limits), when the sidecar says."""
        return self.record.plant if self.record is not None else None


def _stored_runs(out: Path) -> list[str]:
    """Every ``experiment/scenario/controller`` under ``out``."""
    found = []
    for exp in list_experiments(out):
        for f in sorted((Path(out) / exp / "runs").glob("*/*.json")):
            found.append(f"{exp}/{f.parent.name}/{f.stem}")
    return found


def _from_file(path: Path) -> LoadedRun:
    record = read_record(path.with_suffix(".json"))
    data = _read(path, str(path))
    if record is not None:
        return LoadedRun(record.name, record.scenario, record.controller, data, record, path)
    return LoadedRun(path.stem, path.parent.name, path.stem, data, None, path)


def _read(path: Path, what: str) -> pd.DataFrame:
    try:
        data = read_trace(path)
    except Exception as exc:  # a file that is not a trace: the user's input, exit 2
        raise ConfigError(f"not a readable trace: {exc}", file=what) from None
    missing = [c for c in _NEEDED if c not in data]
    if missing:
        raise ConfigError(f"not a run trace: no column {', '.join(missing)}", file=what)
    return data


def load_run(ref: str, *, out: Path, experiment: str | None = None) -> LoadedRun:
    """The run ``ref`` names (module docstring), from the store ``out`` or a file.

    Raises
    ------
    ConfigError
        No such run or file (the stored runs that come closest are suggested), or several
        experiments hold it and none was named.
    """
    p = Path(ref)
    if p.suffix.lower() in (".parquet", ".csv"):
        if not p.is_file():
            raise ConfigError("trace file not found", file=ref)
        return _from_file(p)
    parts = ref.strip("/").split("/")
    if len(parts) == 3:
        experiments, scenario, controller = [parts[0]], parts[1], parts[2]
    elif len(parts) == 2:
        scenario, controller = parts
        stored = list_experiments(out)
        experiments = (
            [experiment] if experiment else sorted(stored, key=lambda e: (e != "adhoc", e))
        )
    else:
        raise ConfigError(
            f"{ref!r} is neither SCENARIO/CONTROLLER, EXPERIMENT/SCENARIO/CONTROLLER nor a "
            ".parquet/.csv trace file",
            key_path="RUN",
        )
    hits = [e for e in experiments if find_trace(out, e, scenario, controller) is not None]
    if not hits:
        known = _stored_runs(out)
        close = difflib.get_close_matches(
            ref, known + ["/".join(k.split("/")[1:]) for k in known], n=3
        )
        raise ConfigError(
            f"no stored run {ref!r} under {out}",
            key_path="RUN",
            suggestion=(f"did you mean {', '.join(map(repr, close))}?" if close else None)
            or (
                f"{len(known)} runs are stored there (tiago-ftc evaluate lists them)"
                if known
                else "nothing is stored there yet: run tiago-ftc simulate or run first"
            ),
        )
    if len(hits) > 1 and "adhoc" in hits:  # your own runs first, as documented
        hits = ["adhoc"]
        parts = ["adhoc", *parts]  # ... and said so in the label
    if len(hits) > 1 and experiment is None and len(parts) == 2:
        raise ConfigError(
            f"{ref!r} is stored in several experiments ({', '.join(hits)})",
            key_path="RUN",
            suggestion=f"name one: {hits[0]}/{ref} or --experiment {hits[0]}",
        )
    exp = hits[0]
    trace = find_trace(out, exp, scenario, controller)
    record = read_record(run_paths(out, exp, scenario, controller)[1])
    data = _read(trace, str(trace))
    label = "/".join(parts)
    return LoadedRun(label, scenario, controller, data, record, trace)


def _flags(run: LoadedRun) -> dict[str, object]:
    """Divergence and limits from the sidecar (None without one)."""
    rec = run.record
    lim = rec.limits if rec is not None else None
    return {
        "diverged": None if rec is None else rec.diverged,
        "limits_ok": None if lim is None else lim.ok,
        "position_violated": None if lim is None else lim.position_violated,
        "velocity_exceeded": None if lim is None else lim.velocity_exceeded,
        "torque_saturated": None if lim is None else lim.torque_saturated,
    }


def compare_table(runs: list[LoadedRun]) -> pd.DataFrame:
    """The metric table of several runs side by side (one column per run).

    Rows: :func:`~tiago_ftc.evaluate.metrics.trace_metrics` (computed from each trace, as a
    sweep row's), then the sidecar's divergence and limit flags; with two runs a last column
    ``B − A`` for the numbers. Labels that repeat get ``#k`` suffixes.
    """
    labels, seen = [], {}
    for r in runs:
        seen[r.label] = seen.get(r.label, 0) + 1
        labels.append(r.label if seen[r.label] == 1 else f"{r.label}#{seen[r.label]}")
    metrics = [trace_metrics(r.data) | _flags(r) for r in runs]
    rows = []
    for key in metrics[0]:
        row = {"metric": key, "unit": TRACE_METRIC_UNITS.get(key, "")}
        row |= {lab: m[key] for lab, m in zip(labels, metrics, strict=True)}
        if len(runs) == 2:
            a, b = metrics[0][key], metrics[1][key]
            numeric = all(isinstance(v, float) and not math.isnan(v) for v in (a, b))
            row["B − A"] = b - a if numeric else None
        rows.append(row)
    return pd.DataFrame(rows)


def plot_runs(runs: list[LoadedRun], path: Path) -> Path:
    """Draw ``runs`` overlaid (:func:`~tiago_ftc.evaluate.plots.fig_runs`) to ``path``
    (``.png`` or ``.pdf``, written atomically); returns the path."""
    import matplotlib.pyplot as plt

    from tiago_ftc.evaluate.plots import fig_runs
    from tiago_ftc.pipeline.figures import figure_files

    path = Path(path)
    if path.suffix.lower() not in PLOT_SUFFIXES:
        raise ConfigError(f"expected a .png or .pdf file, got {path.name!r}", key_path="--out")
    fig = fig_runs(runs)
    png, pdf = figure_files(fig)
    plt.close(fig)
    data = png if path.suffix.lower() == ".png" else pdf
    atomic_write(path, lambda t: t.write_bytes(data))
    return path
