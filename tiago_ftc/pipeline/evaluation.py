"""The evaluate stage's disk side: load exactly the runs an experiment lists, save what it makes.

Outputs under ``<out>/<experiment>/``: ``tables/*.csv``, ``figures/*.png|pdf``, ``report.md``,
``report.html`` and ``evaluate.json`` (the input key; outputs are skipped when it is unchanged).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from tiago_ftc import __version__
from tiago_ftc.config.experiment import FigureSpec, ReportSpec, default_figures
from tiago_ftc.errors import ConfigError
from tiago_ftc.evaluate.evaluation import (
    TABLE_FIGURE_KINDS,
    EvaluatedRun,
    build_figure,
    evaluate_runs,
    figure_inputs,
)
from tiago_ftc.evaluate.report import render_html, render_markdown
from tiago_ftc.evaluate.tables import hardware_comparison
from tiago_ftc.io import (
    atomic_write,
    atomic_write_text,
    config_hash,
    read_json,
    remove_partial_files,
    write_json,
)
from tiago_ftc.pipeline.run_store import (
    experiment_dir,
    find_trace,
    list_experiments,
    read_manifest,
    read_record,
    read_run,
    read_trace,
    run_paths,
)
from tiago_ftc.pipeline.runtime import pool_map
from tiago_ftc.pipeline.synthesis_store import (
    draw_pole_map,
    has_pole_map,
    load_synthesis,
    pole_map_files,
)

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "EvaluationOutputs",
    "FigureTask",
    "draw_figures",
    "evaluate_experiment",
    "resolve_experiment",
]


@dataclass(frozen=True)
class EvaluationOutputs:
    """What the evaluate stage wrote (or found unchanged)."""

    experiment: str
    directory: Path
    tables: dict[str, Path]
    figures: list[Path]
    report_md: Path
    report_html: Path
    missing: list[str]
    cached: bool
    n_runs: int
    headline: dict
    #: wall time of ``load`` (runs read), ``tables``, ``figures`` and ``report``, s (empty
    #: when nothing changed)
    phases_s: dict = dataclasses.field(default_factory=dict)


def resolve_experiment(out: Path, experiment: str | None) -> str:
    """The experiment to evaluate: the one named, or the only one stored under ``out``."""
    names = list_experiments(out)
    if experiment is not None:
        if experiment not in names:
            raise ConfigError(
                f"no experiment {experiment!r} under {out} (stored: {', '.join(names) or 'none'}); "
                "run 'tiago-ftc run' or 'tiago-ftc simulate' first",
                key_path="experiment",
            )
        return experiment
    if len(names) == 1:
        return names[0]
    if not names:
        raise ConfigError(
            f"no runs found under {out}; run 'tiago-ftc simulate' or 'tiago-ftc run' first",
            key_path="out",
        )
    raise ConfigError(
        f"several experiments under {out} ({', '.join(names)}); choose one with --experiment",
        key_path="experiment",
    )


@dataclass(frozen=True)
class FigureTask:
    """Figures of one evaluation for one worker: it reads their runs itself (plain data)."""

    out: Path
    experiment: str
    figures: list[dict]  # FigureSpec dumps
    runs: list[tuple[str, str]]  # (scenario, controller) the figures are drawn from
    tables: dict  # name -> DataFrame
    synthesis_dir: Path | None


_RUN_CACHE: dict = {}  # a figure worker's parsed runs, by file and its modification time


def _cached_run(out: Path, experiment: str, scenario: str, controller: str):
    """A stored run read once per worker process (several figures plot the same runs); a
    rewritten run (another modification time of its sidecar) is read again."""
    _, side = run_paths(out, experiment, scenario, controller)
    try:
        key = (str(side), side.stat().st_mtime_ns)
    except FileNotFoundError:
        return None
    if key not in _RUN_CACHE:
        got = read_run(out, experiment, scenario, controller)
        _RUN_CACHE[key] = None if got is None else EvaluatedRun.from_record(*got)
    return _RUN_CACHE[key]


def _stored_pole_map(f: FigureSpec, sdir: Path | None, designs, stem: Path) -> bytes | None:
    """A pole-map figure is the synthesis folder's own ``pole_map`` (the same function of the
    same designs, saved the same way): copied, not drawn again; drawn into that folder first
    when a batch left it to the figure workers. None without a synthesis folder, or without
    designs to draw a missing map from."""
    if f.kind != "pole_maps" or sdir is None:
        return None
    if not has_pole_map(sdir):
        if designs is None:
            return None
        draw_pole_map(designs, sdir)
    src_png, src_pdf = pole_map_files(sdir)
    png, pdf = src_png.read_bytes(), src_pdf.read_bytes()
    atomic_write(Path(f"{stem}.png"), lambda t: t.write_bytes(png))
    atomic_write(Path(f"{stem}.pdf"), lambda t: t.write_bytes(pdf))
    return png


def _draw_one(f: FigureSpec, runs: dict, designs, tables: dict, sdir: Path | None, stem: Path):
    """Draw and save (PNG and PDF) one figure; its PNG, or None when it has nothing to show."""
    stored = _stored_pole_map(f, sdir, designs, stem)
    if stored is not None:
        return stored
    fig = build_figure(f, runs, designs, tables)
    if fig is None:
        return None
    from tiago_ftc.pipeline.figures import figure_files, save_figure  # matplotlib: drawing only

    files = figure_files(fig)
    save_figure(fig, stem, files=files)
    return files[0]


def draw_figures(task: FigureTask) -> dict[str, bytes]:
    """Draw, save (PNG and PDF) and return the PNG of each figure of ``task`` (worker side)."""
    d = experiment_dir(task.out, task.experiment)
    runs = {}
    for sc, c in task.runs:
        got = _cached_run(task.out, task.experiment, sc, c)
        if got is not None:
            runs[(sc, c)] = got
    sdir = task.synthesis_dir
    designs = load_synthesis(sdir) if sdir is not None else None
    images = {}
    for fd in task.figures:
        f = FigureSpec.model_validate(fd)
        png = _draw_one(f, runs, designs, task.tables, sdir, d / "figures" / f.stem)
        if png is not None:
            images[f.stem] = png
    return images


#: Seconds to build, draw and save one figure of a kind (PNG + PDF, thesis batch, this 2-core
#: machine), for ordering the figure tasks; kinds not listed take about 0.35 s. Reading a run
#: from disk in the worker adds about 0.02 s.
FIGURE_COST_S = {
    "mse_vs_thesis": 1.0,
    "observer_error": 1.1,
    "pole_maps": 1.2,
    "step_maxima": 0.7,
    "errors": 0.8,
}


def _figure_cost(f: FigureSpec, n_runs: int) -> float:
    return FIGURE_COST_S.get(f.kind, 0.35) + 0.02 * n_runs


def _draw_all(
    out: Path,
    experiment: str,
    spec: ReportSpec,
    keys: list[tuple[str, str]],
    designs,
    sdir: Path | None,
    tables_now: Callable[[], tuple[dict, dict]],
    jobs: int,
    on_figure: Callable[[str], None] | None,
) -> dict[str, bytes]:
    """Every figure of ``spec``: in this process, or one task per figure over ``jobs`` worker
    processes (each reads the runs its figure needs from disk). The same files either way.

    ``tables_now()`` reads the runs and computes and writes the tables, returning
    ``(tables, runs)``. In parallel the figures that plot no table
    (:data:`~tiago_ftc.evaluate.evaluation.TABLE_FIGURE_KINDS`) start first, so that the
    workers draw while this process computes the tables.
    """
    d = experiment_dir(out, experiment)
    images: dict[str, bytes] = {}
    if jobs <= 1 or len(spec.figures) <= 1:
        tables, runs = tables_now()
        for f in spec.figures:
            png = _draw_one(
                f,
                runs,
                designs,
                tables,
                sdir if designs is not None else None,
                d / "figures" / f.stem,
            )
            if png is not None:
                images[f.stem] = png
            if on_figure:
                on_figure(f.stem)
        return images
    # the longest first, so that no long one starts last (longest processing time first)
    order = sorted(spec.figures, key=lambda f: -_figure_cost(f, len(figure_inputs(f, keys))))
    early = [f for f in order if f.kind not in TABLE_FIGURE_KINDS]
    late = [f for f in order if f.kind in TABLE_FIGURE_KINDS]

    def task(f: FigureSpec, tables: dict) -> FigureTask:
        sd = sdir if designs is not None else None
        return FigureTask(
            out, experiment, [f.model_dump(mode="json")], figure_inputs(f, keys), tables, sd
        )

    def done(result: dict[str, bytes]) -> None:
        images.update(result)
        if on_figure:
            for stem in result:
                on_figure(stem)

    def the_rest() -> list[FigureTask]:
        tables, _ = tables_now()
        return [task(f, tables) for f in late]

    try:
        if early:
            pool_map(draw_figures, [task(f, {}) for f in early], jobs, done, meanwhile=the_rest)
        else:
            pool_map(draw_figures, the_rest(), jobs, done)
    except KeyboardInterrupt:
        remove_partial_files(d / "figures")  # a terminated worker's temporary file
        raise
    return images


def _hardware_rows(out: Path, experiment: str, records: dict, evruns: dict) -> list[dict]:
    """The rows of :func:`~tiago_ftc.evaluate.tables.hardware_comparison`: each hardware run of
    ``records`` (with its cycle times from its ``summary.json`` and the emulator's truth from
    its ``truth.csv`` when kept there), then the simulated run of the same controller on the
    scenario's ``-hw`` twin, else on the scenario itself, from ``adhoc``, ``thesis`` or any
    other experiment of the store (the first found)."""
    rows = []
    others = sorted(
        (e for e in list_experiments(out) if e != experiment), key=lambda e: (e != "adhoc", e)
    )
    for (sc, ctrl), (rec, _) in records.items():
        if rec.backend != "hardware":
            continue
        run_dir = out / "hardware" / sc / ctrl
        summary = read_json(run_dir / "summary.json") or {}
        data = evruns[(sc, ctrl)].data.copy()
        data["f1"], data["f2"] = np.nan, np.nan
        truth = run_dir / "truth.csv"
        if truth.is_file():  # the emulator's clock starts with the torque, as the run's does
            tr = pd.read_csv(truth)
            for j in (1, 2):
                data[f"f{j}"] = np.interp(data.t, tr.t, tr[f"f{j}"], left=np.nan, right=np.nan)
        rows.append(
            {"source": "hardware", "experiment": experiment, "scenario": sc, "controller": ctrl,
             "data": data, "limits": rec.limits, "cycle": summary.get("cycle_ms"),
             "overruns": summary.get("overruns")}
        )  # fmt: skip
        for twin in (f"{sc}-hw", sc):
            found = next(
                (e for e in others if read_run(out, e, twin, ctrl) is not None and e != "hardware"),
                None,
            )
            if found is not None:
                srec, sdata = read_run(out, found, twin, ctrl)
                rows.append(
                    {"source": "simulate", "experiment": found, "scenario": twin,
                     "controller": ctrl, "data": sdata, "limits": srec.limits}
                )  # fmt: skip
                break
    return rows


def _stored_records(out: Path, experiment: str, manifest: dict) -> tuple[dict, list[str]]:
    """``{(scenario, controller): (RunRecord, trace path)}`` of the manifest's runs stored with
    their listed key, and the names of the others. The sidecars alone decide; the traces are
    read only when the evaluation is not current."""
    records, missing = {}, []
    for item in manifest["runs"]:
        _, side = run_paths(out, experiment, item["scenario"], item["controller"])
        rec = read_record(side)
        trace = find_trace(out, experiment, item["scenario"], item["controller"])
        if rec is None or trace is None or rec.key != item["key"]:
            missing.append(f"{item['scenario']}/{item['controller']}")
            continue
        records[(item["scenario"], item["controller"])] = (rec, trace)
    return records, missing


def _report_spec(manifest: dict, records: dict) -> ReportSpec:
    """The experiment's report spec; ad-hoc runs get the default figures of what is stored."""
    spec = ReportSpec.model_validate(manifest.get("report") or {})
    if spec.figures is not None:
        return spec
    pairs = []
    for (_, c), (rec, _) in records.items():
        _, _, scen, ctrl = rec.configs()
        pairs.append((scen, ctrl.model_copy(update={"name": c})))
    figs = default_figures(pairs, thesis_comparison=spec.thesis_comparison)
    return spec.model_copy(update={"figures": figs})


def _write_tables(d: Path, tables: dict[str, pd.DataFrame]) -> dict[str, Path]:
    """Each table as ``tables/<name>.csv`` (six significant digits); returns their paths."""
    paths = {}
    for name, df in tables.items():
        p = d / "tables" / f"{name}.csv"
        atomic_write(
            p, lambda t, df=df: df.to_csv(t, index=False, float_format="%.6g", lineterminator="\n")
        )
        paths[name] = p
    return paths


def _write_report(d: Path, ev, spec: ReportSpec, drawn: dict, missing: list, title: str):
    """``report.md`` and ``report.html`` (the figures in the report's order, whoever drew
    them); returns the figures' PNG paths."""
    images, figs, captioned = {}, [], []
    for f in spec.figures:
        if f.stem not in drawn:
            continue
        images[f.stem] = (drawn[f.stem], f.caption)
        figs.append(d / "figures" / f"{f.stem}.png")
        captioned.append((figs[-1], f.caption))
    extra = {"summary": ev.summary, "explanations": ev.explanations, "flags": ev.flags}
    extra["thesis"] = spec.thesis_comparison
    extra["undrawn"] = [f"{f.stem} ({f.kind})" for f in spec.figures if f.stem not in drawn]
    atomic_write_text(
        d / "report.md",
        render_markdown(ev.tables, ev.verdicts, captioned, missing, title, ev.assumptions, **extra),
    )
    atomic_write_text(
        d / "report.html",
        render_html(ev.tables, ev.verdicts, images, missing, title, ev.assumptions, **extra),
    )
    return figs


def _write_stamp(stamp, key, d, table_paths, figs, missing, headline) -> None:
    """``evaluate.json``: the evaluation's key and outputs, which make a rerun reuse them."""
    rel = lambda p: str(p.relative_to(d))  # noqa: E731
    outputs = [rel(p) for p in table_paths.values()] + [rel(f) for f in figs]
    write_json(
        stamp,
        {
            "key": key,
            "outputs": outputs + ["report.md", "report.html"],
            "missing": missing,
            "headline": headline,
            "tables": {k: rel(p) for k, p in table_paths.items()},
            "figures": [rel(f) for f in figs],
        },
    )


def evaluate_experiment(
    *,
    out: Path,
    experiment: str,
    force: bool = False,
    jobs: int = 1,
    on_figure: Callable[[str], None] | None = None,
) -> EvaluationOutputs:
    """Evaluate exactly the runs the experiment's manifest lists, and save the outputs.

    ``jobs`` > 1 draws the figures in that many worker processes; ``on_figure(stem)`` is
    called as each figure is saved (progress). An evaluation whose inputs did not change
    (its stamp, ``evaluate.json``) is reused unless ``force``.

    Raises
    ------
    ConfigError
        The experiment has no manifest or none of its runs is stored.
    """
    out = Path(out)
    manifest = read_manifest(out, experiment)
    if manifest is None:
        raise ConfigError(f"no experiment {experiment!r} under {out}", key_path="experiment")
    d = experiment_dir(out, experiment)
    records, missing = _stored_records(out, experiment, manifest)
    if not records:
        raise ConfigError(
            f"none of the runs of experiment {experiment!r} is stored; run it first",
            file=str(d),
        )
    sdir = out / "synthesis" / str(manifest.get("synthesis_hash"))
    key = config_hash(
        {
            "runs": {f"{s}/{c}": r[0].key for (s, c), r in sorted(records.items())},
            "missing": missing,
            "report": manifest.get("report", {}),
            "title": manifest.get("title"),
            "synthesis": sdir.name,
            "version": __version__,
        }
    )
    stamp = d / "evaluate.json"
    old = None if force else read_json(stamp)
    if old and old.get("key") == key and all((d / p).is_file() for p in old.get("outputs", [])):
        tables = {k: d / v for k, v in old["tables"].items()}
        figures = [d / f for f in old["figures"]]
        return EvaluationOutputs(
            experiment, d, tables, figures, d / "report.md", d / "report.html",
            old["missing"], True, len(records), old.get("headline", {}),
        )  # fmt: skip
    designs = load_synthesis(sdir) if (sdir / "ts_model.npz").is_file() else None
    spec = _report_spec(manifest, records)
    table_paths, state = {}, {}

    def tables_now() -> tuple[dict, dict]:
        """Read the traces, compute and write the tables (while workers draw, if any)."""
        t = time.perf_counter()
        evruns = {
            k: EvaluatedRun.from_record(rec, read_trace(p)) for k, (rec, p) in records.items()
        }
        state["load"] = time.perf_counter() - t
        ev = evaluate_runs(evruns, spec=spec, designs=designs, missing=missing, with_figures=False)
        rows = _hardware_rows(out, experiment, records, evruns)
        if rows:
            ev.tables["hardware_vs_simulation"] = hardware_comparison(rows)
        table_paths.update(_write_tables(d, ev.tables))
        state["tables"] = time.perf_counter() - t - state["load"]
        state["ev"] = ev
        return ev.tables, evruns

    t_draw = time.perf_counter()
    drawn = _draw_all(
        out, experiment, spec, list(records), designs, sdir, tables_now, jobs, on_figure
    )
    t_figures = time.perf_counter()
    ev = state["ev"]
    if len(ev.summary):
        p = d / "tables" / "summary.csv"
        atomic_write(p, lambda t: ev.summary.to_csv(t, index=False, lineterminator="\n"))
        table_paths["summary"] = p
    title = manifest.get("title") or f"tiago-ftc: {experiment}"
    figs = _write_report(d, ev, spec, drawn, missing, title)
    headline = ev.headline()
    _write_stamp(stamp, key, d, table_paths, figs, missing, headline)
    phases = {
        "load": state["load"],
        "tables": state["tables"],
        # the figures overlap the load and tables where workers draw them
        "figures": t_figures - t_draw - state["load"] - state["tables"],
        "report": time.perf_counter() - t_figures,
    }
    return EvaluationOutputs(
        experiment, d, table_paths, figs, d / "report.md", d / "report.html",
        missing, False, len(records), headline, phases,
    )  # fmt: skip
