"""The evaluate stage's disk side: load exactly the runs an experiment lists, save what it makes.

Outputs under ``<out>/<experiment>/``: ``tables/*.csv``, ``figures/*.png|pdf``, ``report.md``,
``report.html`` and ``evaluate.json`` (the input key; outputs are skipped when it is unchanged).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tiago_ftc import __version__
from tiago_ftc.config.experiment import ReportSpec
from tiago_ftc.errors import ConfigError
from tiago_ftc.evaluate.evaluation import EvaluatedRun, evaluate_runs
from tiago_ftc.evaluate.report import render_html, render_markdown
from tiago_ftc.io import atomic_write, atomic_write_text, config_hash, read_json, write_json
from tiago_ftc.pipeline.figures import png_bytes, save_figure
from tiago_ftc.pipeline.run_store import (
    experiment_dir,
    list_experiments,
    read_manifest,
    read_run,
)
from tiago_ftc.pipeline.synthesis_store import load_synthesis

__all__ = ["EvaluationOutputs", "evaluate_experiment", "resolve_experiment"]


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


def evaluate_experiment(*, out: Path, experiment: str, force: bool = False) -> EvaluationOutputs:
    """Evaluate exactly the runs the experiment's manifest lists, and save the outputs.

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
    runs, missing = {}, []
    for item in manifest["runs"]:
        got = read_run(out, experiment, item["scenario"], item["controller"])
        name = f"{item['scenario']}/{item['controller']}"
        if got is None or got[0].key != item["key"]:
            missing.append(name)
            continue
        runs[(item["scenario"], item["controller"])] = got
    if not runs:
        raise ConfigError(
            f"none of the runs of experiment {experiment!r} is stored; run it first",
            file=str(d),
        )
    sdir = out / "synthesis" / str(manifest.get("synthesis_hash"))
    key = config_hash(
        {
            "runs": {f"{s}/{c}": r[0].key for (s, c), r in sorted(runs.items())},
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
        return EvaluationOutputs(
            experiment,
            d,
            {k: d / v for k, v in old["tables"].items()},
            [d / f for f in old["figures"]],
            d / "report.md",
            d / "report.html",
            old["missing"],
            True,
            len(runs),
            old.get("headline", {}),
        )
    designs = load_synthesis(sdir) if (sdir / "ts_model.npz").is_file() else None
    spec = ReportSpec.model_validate(manifest.get("report") or {})
    ev = evaluate_runs(
        {k: EvaluatedRun.from_record(*r) for k, r in runs.items()},
        spec=spec,
        designs=designs,
        missing=missing,
    )
    table_paths = {}
    for name, df in ev.tables.items():
        p = d / "tables" / f"{name}.csv"
        atomic_write(
            p, lambda t, df=df: df.to_csv(t, index=False, float_format="%.6g", lineterminator="\n")
        )
        table_paths[name] = p
    images, figs, captioned = {}, [], []
    for stem, (fig, caption) in ev.figures.items():
        png = png_bytes(fig)
        images[stem] = (png, caption)
        figs.append(save_figure(fig, d / "figures" / stem, png=png)[0])
        captioned.append((figs[-1], caption))
    if len(ev.summary):
        p = d / "tables" / "summary.csv"
        atomic_write(p, lambda t: ev.summary.to_csv(t, index=False, lineterminator="\n"))
        table_paths["summary"] = p
    title = manifest.get("title") or f"tiago-ftc: {experiment}"
    extra = {"summary": ev.summary, "explanations": ev.explanations, "flags": ev.flags}
    atomic_write_text(
        d / "report.md",
        render_markdown(ev.tables, ev.verdicts, captioned, missing, title, ev.assumptions, **extra),
    )
    atomic_write_text(
        d / "report.html",
        render_html(ev.tables, ev.verdicts, images, missing, title, ev.assumptions, **extra),
    )
    headline = ev.headline()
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
    return EvaluationOutputs(
        experiment,
        d,
        table_paths,
        figs,
        d / "report.md",
        d / "report.html",
        missing,
        False,
        len(runs),
        headline,
    )
