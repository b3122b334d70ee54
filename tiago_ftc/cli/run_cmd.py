"""``tiago-ftc run`` and ``tiago-ftc evaluate``."""

from __future__ import annotations

import os
from pathlib import Path

import typer
from rich.table import Table

from tiago_ftc.cli.common import (
    BACKEND_HELP,
    TRACE_FORMAT_HELP,
    check_backend,
    check_trace_format,
    console,
    handle_errors,
    phase_bars,
    print_json,
    print_table,
    progress,
    report_console,
)
from tiago_ftc.config.loader import CONFIG_ROOT
from tiago_ftc.errors import ConfigError

__all__ = ["run", "evaluate_cmd"]

DEFAULT_EXPERIMENT = CONFIG_ROOT.parent / "experiments" / "thesis.yaml"


def _evaluation_json(ev) -> dict:
    return {
        "experiment": ev.experiment,
        "tables": {k: str(v) for k, v in ev.tables.items()},
        "figures": [str(f) for f in ev.figures],
        "report": {"md": str(ev.report_md), "html": str(ev.report_html)},
        "missing": ev.missing,
        "cached": ev.cached,
        "runs": ev.n_runs,
        "phases_s": ev.phases_s,
    }


# Over 100 lines on purpose: its options (one typer parameter per flag) and the progress display
# of the batch's phases; the work is one execute_batch call.
@handle_errors
def run(
    experiment: Path = typer.Argument(
        None, help="Experiment YAML (default experiments/thesis.yaml)."
    ),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    jobs: int = typer.Option(None, "--jobs", help="Worker processes (default: all cores)."),
    duration: float = typer.Option(
        None, "--duration", help="Override every scenario's duration, s."
    ),
    backend: str = typer.Option("auto", "--backend", help=BACKEND_HELP),
    trace_format: str = typer.Option(
        "parquet", "--trace-format", help=TRACE_FORMAT_HELP, show_default=False
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Synthesize (cached) → simulate (unchanged runs skipped) → evaluate; resumable."""
    if jobs is not None and jobs < 1:
        raise ConfigError(f"must be at least 1, got {jobs}", key_path="--jobs")
    n_jobs = jobs or os.cpu_count() or 1
    from tiago_ftc.pipeline.batch import execute_batch, plan_batch
    from tiago_ftc.pipeline.evaluation import evaluate_experiment
    from tiago_ftc.pipeline.runtime import shared_pool
    from tiago_ftc.sim.run import divergence_error

    if duration is not None and duration <= 0:
        raise ConfigError(f"must be positive, got {duration}", key_path="--duration")
    check_backend(backend)
    check_trace_format(trace_format)
    plan = plan_batch(experiment or DEFAULT_EXPERIMENT, out)
    # one pool of workers for the compile, runs and figures phases (started by the first)
    with shared_pool(n_jobs), progress() as prog:
        # One bar per phase, so that none reads 0/N (or N/N) while another phase works.
        synth = prog.add_task("synthesis (cached by input hash)", total=1, start=False)
        comp = prog.add_task("compile (generated C: loops, plants)", total=None, start=False)
        task = prog.add_task(
            f"{plan.experiment.name}: runs (simulate)", total=len(plan.pairs), start=False
        )
        evaluation = prog.add_task("evaluation (tables, report)", total=1, start=False)
        n_fig = len(plan.experiment.report.figures)
        figures = prog.add_task("figures (PNG + PDF)", total=n_fig, start=False)

        phase, compiled = phase_bars(prog, synth, comp, task)

        def done(row):
            tag = "skipped" if row["skipped"] else f"{1e3 * row['wall_time_s']:.0f} ms"
            prog.update(
                task, advance=1, description=f"{row['scenario']}/{row['controller']} ({tag})"
            )

        res = execute_batch(
            plan,
            jobs=n_jobs,
            duration=duration,
            backend=backend,
            trace_format=trace_format,
            on_done=done,
            on_phase=phase,
            on_compiled=compiled,
        )
        diverged = divergence_error(res)
        prog.stop_task(task)
        prog.update(task, description=f"{plan.experiment.name}: runs (simulate)")
        prog.start_task(evaluation)

        def figure_done(stem):
            prog.start_task(figures)
            prog.update(figures, advance=1, description=f"figures (PNG + PDF): {stem}")

        ev = evaluate_experiment(
            out=out, experiment=plan.experiment.name, jobs=n_jobs, on_figure=figure_done
        )
        prog.update(evaluation, completed=1)
        prog.stop_task(evaluation)
        prog.update(figures, completed=n_fig, description="figures (PNG + PDF)")
        prog.stop_task(figures)
    skipped = sum(r["skipped"] for r in res["runs"])
    console.print(
        f"synthesis {res['synthesis']['hash']} ({'cached' if res['synthesis']['cached'] else 'solved'}); "
        f"{len(res['runs']) - skipped} runs simulated, {skipped} reused; evaluation "
        f"{'reused' if ev.cached else 'written'}: {len(ev.tables)} tables, {len(ev.figures)} figures, "
        f"{ev.report_html}"
    )
    verdicts = [r.get("verdict") for r in res["runs"]]
    left = sum(r.get("limits_ok") is False for r in res["runs"])
    report_console().print(
        "verdicts: "
        + ", ".join(f"{verdicts.count(v)} {v}" for v in ("tracking", "limit-cycle", "diverged"))
        + f"; {left} of {len(verdicts)} runs leave a limit (a position beyond the 2° tracking "
        "tolerance, a velocity, a saturated torque or the TS box)"
    )
    ph = res.get("phases_s", {})
    ev_ph = ev.phases_s
    if ph and not (res["synthesis"]["cached"] and skipped == len(res["runs"]) and ev.cached):
        parts = [f"{k} {ph[k]:.1f} s" for k in ("synthesis", "compile", "runs") if k in ph]
        if ev_ph:
            rest = ev_ph.get("load", 0) + ev_ph.get("tables", 0) + ev_ph.get("report", 0)
            parts += [f"evaluation {rest:.1f} s", f"figures {ev_ph.get('figures', 0):.1f} s"]
        console.print("wall time: " + ", ".join(parts))
    if json_out:
        print_json(res | {"evaluation": _evaluation_json(ev)})
    if diverged is not None:
        diverged.json_printed = json_out  # the summary above already says what diverged
        raise diverged


@handle_errors
def evaluate_cmd(
    out: Path = typer.Option(Path("results"), "--out", help="Results folder."),
    experiment: str = typer.Option(
        None, "--experiment", help="Experiment to evaluate (default: the only one stored)."
    ),
    force: bool = typer.Option(False, "--force", help="Recompute even if nothing changed."),
    jobs: int = typer.Option(
        None, "--jobs", help="Worker processes drawing the figures (default: all cores)."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Tables, figures and the report from whatever runs exist in DIR; says what is missing.

    On a sweep folder (one with ``sweep.json``) it writes the sweep summary instead.
    """
    from tiago_ftc.pipeline.evaluation import evaluate_experiment, resolve_experiment

    if (Path(out) / "sweep.json").is_file():
        from tiago_ftc.cli.sweep_cmd import print_sweep_summary
        from tiago_ftc.pipeline.sweep_summary import summarise_sweep

        s = summarise_sweep(Path(out))
        print_sweep_summary(s)
        if json_out:
            print_json(s)
        return
    if jobs is not None and jobs < 1:
        raise ConfigError(f"must be at least 1, got {jobs}", key_path="--jobs")
    ev = evaluate_experiment(
        out=out,
        experiment=resolve_experiment(out, experiment),
        force=force,
        jobs=jobs or os.cpu_count() or 1,
    )
    if ev.missing:
        console.print("[yellow]missing runs:[/] " + ", ".join(ev.missing))
    t = Table(
        title=f"evaluation of {ev.experiment}: {ev.n_runs} runs ({'reused' if ev.cached else 'written'})"
    )
    t.add_column("output")
    t.add_column("path")
    for k, v in ev.tables.items():
        t.add_row(f"table {k}", str(v))
    t.add_row("figures", f"{len(ev.figures)} in {ev.directory / 'figures'}")
    t.add_row("report", f"{ev.report_md}, {ev.report_html}")
    print_table(t)
    if json_out:
        print_json(_evaluation_json(ev))
