"""``tiago-ftc sweep``: robustness campaigns on a process pool or a Dask cluster."""

from __future__ import annotations

import os
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from tiago_ftc.cli.common import (
    console,
    handle_errors,
    phase_bars,
    print_json,
    print_table,
    progress,
)
from tiago_ftc.errors import ConfigError

__all__ = ["sweep", "print_sweep_summary"]


def _unit(dimension: str | None) -> str:
    """`` kg``, `` s`` … of a sweep dimension (its description starts with the unit)."""
    from tiago_ftc.config.sweep import DIMENSIONS

    text = DIMENSIONS.get(dimension or "", "")
    return f" {text.split(' — ')[0]}" if " — " in text else ""


def print_sweep_summary(s: dict) -> None:
    """Rich table of a sweep summary on stderr."""
    t = Table(
        title=f"sweep {s['name']}: {s['runs']} runs, failure = divergence or MSE > {s['failure_threshold_mse_deg2']} deg²"
    )
    for c in (
        "controller",
        "failures",
        "failure rate",
        "diverged",
        "first failing",
        "≥ 50 % failing from",
        "position beyond tolerance / velocity > limit / saturated / TS box left",
    ):
        t.add_column(escape(c), no_wrap=True)  # "[s]" is a unit, not rich markup
    for c, rate in s["failure_rate"].items():
        ff = s["first_failure"].get(c, {})
        sm = ff.get("smallest_failing")
        hf = ff.get("half_failing_from")
        lim = s.get("limits", {}).get(c, {})
        keys = ("position_violated", "velocity_exceeded", "torque_saturated", "ts_box_left")
        shares = [lim.get(k) for k in keys]
        unit = _unit(ff.get("dimension"))
        t.add_row(
            c,
            str(s["failures"][c]),
            f"{100 * rate:.1f} %",
            str(s["diverged"][c]),
            "—" if sm is None else f"{ff['dimension']} = {sm:.3g}{unit}",
            "—" if hf is None else f"{hf:.3g}{unit}",
            "—" if None in shares else " / ".join(f"{100 * x:.1f} %" for x in shares),
        )
    print_table(t)


@handle_errors
def sweep(
    experiment: Path = typer.Argument(..., help="Sweep YAML (e.g. experiments/robustness.yaml)."),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    jobs: int = typer.Option(None, "--jobs", help="Processes (default: all cores)."),
    scheduler: str = typer.Option(
        None, "--scheduler", help="'local' (Dask LocalCluster) or tcp://host:8786."
    ),
    summarise: bool = typer.Option(
        True, "--summarise/--no-summarise", help="Write the summary afterwards."
    ),
    save_traces: int = typer.Option(
        0,
        "--save-traces",
        help="Also keep the whole trace of the first N runs (traces/*, in the sweep's format); the others keep "
        "only their row.",
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Run a sweep in shards (finished shards are skipped on rerun), then summarise it."""
    if jobs is not None and jobs < 1:
        raise ConfigError(f"must be at least 1, got {jobs}", key_path="--jobs")
    n_jobs = jobs or os.cpu_count() or 1
    from tiago_ftc.pipeline.runtime import shared_pool
    from tiago_ftc.pipeline.sweep import check_scheduler, execute_sweep, plan_sweep
    from tiago_ftc.pipeline.sweep_summary import summarise_sweep

    if save_traces < 0:
        raise ConfigError(f"must be at least 0, got {save_traces}", key_path="--save-traces")
    if scheduler is not None:
        check_scheduler(scheduler)
    plan = plan_sweep(experiment, out)
    if scheduler not in (None, "local"):
        from tiago_ftc.pipeline.sweep import _dask_client

        client, _ = _dask_client(scheduler, n_jobs)  # reachability check before writing anything
        client.close()
    n_rows = len(plan.runs) * len(plan.controllers)
    fails = 0
    # one pool for the shards, started (by execute_sweep) before the synthesis and compilation
    with shared_pool(n_jobs if scheduler is None else 1), progress() as prog:
        synth = prog.add_task("synthesis (cached by input hash)", total=1, start=False)
        comp = prog.add_task("compile (generated C loops)", total=None, start=False)
        task = prog.add_task(f"{plan.config.name}: runs", total=n_rows, start=False)

        on_phase, on_compiled = phase_bars(prog, synth, comp, task)

        def on_shard(rows, f, _done):
            nonlocal fails
            fails += f
            prog.update(
                task, advance=rows, description=f"{plan.config.name}: runs (failures: {fails})"
            )

        res = execute_sweep(
            plan,
            jobs=n_jobs,
            scheduler=scheduler,
            on_shard=on_shard,
            save_traces=save_traces,
            on_phase=on_phase,
            on_compiled=on_compiled,
        )
        prog.update(task, completed=n_rows)
    wt = res["worker_time_s"]
    console.print(
        f"{res['shards']} shards ({res['skipped']} reused) in {res['wall_time_s']:.1f} s "
        f"(workers: compiled loop {wt['loop_s']:.1f} s, inputs {wt['inputs_s']:.1f} s, "
        f"metrics {wt['metrics_s']:.1f} s) → {res['directory']}"
    )
    summary = None
    if summarise:
        summary = summarise_sweep(Path(res["directory"]))
        print_sweep_summary(summary)
    if json_out:
        print_json(res | {"summary": summary})
