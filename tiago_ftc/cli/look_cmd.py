"""``tiago-ftc plot`` and ``tiago-ftc compare``: a look at stored runs without writing code."""

from __future__ import annotations

import math
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from tiago_ftc.cli.common import check_writable, console, handle_errors, print_json, print_table

__all__ = ["plot", "compare"]

_RUN_HELP = (
    "A run: SCENARIO/CONTROLLER or EXPERIMENT/SCENARIO/CONTROLLER from the store (--store), or a "
    "trace file (.parquet, .csv)."
)


def _load(refs: list[str], store: Path, experiment: str | None):
    from tiago_ftc.pipeline.run_views import load_run

    return [load_run(r, out=store, experiment=experiment) for r in refs]


@handle_errors
def plot(
    runs: list[str] = typer.Argument(..., help=_RUN_HELP + " Several are overlaid."),
    out: Path = typer.Option(
        None,
        "--out",
        help="PNG or PDF file to write (default: STORE/plots/<first run>[+N].png).",
    ),
    store: Path = typer.Option(Path("results"), "--store", help="The run store (results folder)."),
    experiment: str = typer.Option(
        None, "--experiment", help="Experiment to look in (default: adhoc first, then any)."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Draw runs: states against the reference, torques, f̂ against f, limit flags."""
    from tiago_ftc.errors import ConfigError
    from tiago_ftc.pipeline.run_views import PLOT_SUFFIXES, plot_runs

    if out is not None and out.suffix.lower() not in PLOT_SUFFIXES:
        raise ConfigError(f"expected a .png or .pdf file, got {out.name!r}", key_path="--out")
    loaded = _load(runs, store, experiment)
    if out is None:
        first = loaded[0].label.replace("/", "_")
        out = (
            store / "plots" / (first + (f"+{len(loaded) - 1}" if len(loaded) > 1 else "") + ".png")
        )
    check_writable(out.parent)
    path = plot_runs(loaded, out)
    console.print(f"wrote {path}")
    if json_out:
        print_json({"plot": str(path), "runs": [str(r.source) for r in loaded]})


def _cell(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, float):
        return "—" if math.isnan(v) else f"{v:.4g}"
    return str(v)


@handle_errors
def compare(
    runs: list[str] = typer.Argument(..., help=_RUN_HELP + " Two or more."),
    store: Path = typer.Option(Path("results"), "--store", help="The run store (results folder)."),
    experiment: str = typer.Option(
        None, "--experiment", help="Experiment to look in (default: adhoc first, then any)."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Print the metric table of runs side by side (the second minus the first for two)."""
    from tiago_ftc.errors import ConfigError
    from tiago_ftc.pipeline.run_views import compare_table

    if len(runs) < 2:
        raise ConfigError("give at least two runs to compare", key_path="RUN")
    df = compare_table(_load(runs, store, experiment))
    t = Table(title="runs compared (metrics from each trace; flags from its sidecar)")
    for c in df.columns:
        t.add_column(escape(str(c)), no_wrap=True)
    for row in df.itertuples(index=False):
        t.add_row(*(escape(_cell(v)) for v in row))
    print_table(t)
    if json_out:
        print_json({"runs": runs, "table": df.to_dict("records")})
