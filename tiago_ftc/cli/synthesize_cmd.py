"""``tiago-ftc synthesize``: PDC variants + observers, verified, cached by config hash."""

from __future__ import annotations

import os
import time
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from tiago_ftc.cli.common import (
    console,
    handle_errors,
    load_robot_noted,
    print_json,
    print_table,
    report_console,
    synthesis_config,
)
from tiago_ftc.config.loader import default_config_path
from tiago_ftc.errors import ConfigError

__all__ = ["synthesize", "synthesis_table"]


@handle_errors
def synthesize(
    config: Path = typer.Option(
        None,
        "--config",
        help="Synthesis YAML (default: the thesis's on the thesis head, derived from the robot on any other).",
    ),
    robot: Path = typer.Option(
        None, "--robot", help="Robot YAML or URDF (default configs/robot/tiago_head.yaml)."
    ),
    variant: str = typer.Option("all", "--variant", help="PDC variant name or 'all'."),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    force: bool = typer.Option(False, "--force", help="Redo even if a cached result exists."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
    jobs: int = typer.Option(None, "--jobs", help="Worker processes (default: all cores)."),
) -> None:
    """Solve the LMIs, verify every block in NumPy, store gains and certificates."""
    from tiago_ftc.pipeline.runtime import shared_pool, warm_shared_pool
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis, is_stored
    from tiago_ftc.pipeline.workers import parallel_units
    from tiago_ftc.synthesis.stage import every_observer, resolve_variants

    if jobs is not None and jobs < 1:
        raise ConfigError(f"must be at least 1, got {jobs}", key_path="--jobs")

    rob_path = robot or default_config_path("robot", "tiago_head")
    rob = load_robot_noted(rob_path)
    cfg = synthesis_config(config, rob)
    names = resolve_variants(cfg, variant)
    t0 = time.perf_counter()
    # designs to solve: spread over the cores (the workers start while this process searches
    # the automatic regions); a stored synthesis starts nothing
    n_jobs = 1 if is_stored(rob, cfg, names, out) and not force else jobs or os.cpu_count() or 1
    with shared_pool(n_jobs):
        warm_shared_pool(synthesis=True)
        stored = ensure_synthesis(
            robot=rob,
            synthesis=cfg,
            variants=names,
            out=out,
            force=force,
            map_units=parallel_units(rob, cfg, n_jobs),
        )
    summary, directory, cached = stored.summary, stored.directory, stored.cached
    wall = time.perf_counter() - t0
    shown = {k: v for k, v in summary["controllers"].items() if k in names}
    result = {
        "hash": summary["hash"],
        "dir": str(directory),
        "cached": cached,
        "wall_time_s": wall,
        "controllers": shown,
        "observers": summary["observers"],
        "timings_s": summary.get("timings_s", {}),
    }
    print_table(synthesis_table(result))
    for line in region_lines(summary.get("regions", {})):
        report_console().print(line, soft_wrap=True)
    report_console().print(f"artifacts: {result['dir']}")
    left = [n for n in cfg.variants if n not in names] if variant == "all" else []
    if left:  # what `all` did not solve here is a flag away: say so, and how
        report_console().print(
            f"not solved by --variant all on this robot: {', '.join(left)} "
            f"(solved when named, e.g. --variant {left[0]}, or when a controller asks for one)",
            soft_wrap=True,
        )
    unsolved = [o for o in every_observer() if o not in stored.result.observers]
    if unsolved and not stored.result.failures:
        report_console().print(
            f"observers not solved on this robot: {', '.join(unsolved)} (solved when a "
            "controller asks for one, e.g. `simulate --controller complete-literal`)",
            soft_wrap=True,
        )
    failures = stored.result.failures
    if failures:
        console.print(
            f"{len(shown) + len(summary['observers'])} verified design(s) stored; "
            f"{len(failures)} failed: {', '.join(failures)}"
        )
        stored.result.raise_failures()  # exit 3, every failure with its group and remedy
    if json_out:
        print_json(result | {"regions": summary.get("regions", {})})


def region_lines(regions: dict) -> list[str]:
    """One line per automatic region search: the region chosen, the probes, and why."""
    lines, seen = [], set()
    for r in regions.values():
        key = (r["design"], r["chosen"], len(r["steps"]))
        if key in seen:  # the variants of one closed-loop model share their search
            continue
        seen.add(key)
        users = [
            n for n, o in regions.items() if (o["design"], o["chosen"], len(o["steps"])) == key
        ]
        if r["parameter"] == "beta":
            chosen = (
                "none"
                if r["chosen"] is None
                else f"{r['chosen']:.4g} < Re z < {r['fixed']['alpha']:g}"
            )
        else:
            chosen = (
                "none"
                if r["chosen"] is None
                else f"|z − {r['fixed']['sigma']:g}| < {r['chosen']:.4g}"
            )
        if "conditions" in r:
            chosen += f", {r['conditions']} conditions"
        for step in (o for o in r.get("ladder", []) if o["design"] != r["design"]):
            got = "none" if step["chosen"] is None else f"{step['chosen']:.4g}"
            chosen += f" (before: {step['design']} reached {got})"
        verdicts = ", ".join(f"{s['value']:.4g} {s['verdict']}" for s in r["steps"])
        lines.append(
            f"region auto ({', '.join(users)}): {chosen} — {r['reason']}; probes: {verdicts}"
        )
    return lines


def synthesis_table(res: dict) -> Table:
    """Rich table of a synthesis summary: status, verification, γ, LMI slack, poles, time.

    "LMI slack" is the smallest eigenvalue over every verified block: the check passes at ε/2,
    so it reads ≈ ε for an active constraint — a feasibility certificate, not a robustness margin.
    A design with ``objective: centre`` shows "(centre)" beside γ: the bound it achieves.
    """
    state = "cached" if res.get("cached") else "solved"
    t = Table(title=f"synthesis {res.get('hash', '')} ({state}, {res['wall_time_s']:.2f} s)")
    for c in (
        "design",
        "status",
        "verified",
        "γ",
        "LMI slack ≥ ε",
        "pole Re range / max |λ−σ|",
        "|λ|max",
        "solve [s]",
    ):
        t.add_column(escape(c), no_wrap=True)  # "[s]" is a unit, not rich markup
    for name, d in res["controllers"].items():
        g = "—" if d["gamma"] is None else f"{d['gamma']:.4g}"
        if d.get("design") == "analytic centre":
            g += " (centre)"  # the bound the centre achieves, not an optimum
        lo, hi = d["pole_real_range"]
        t.add_row(
            name,
            d["status"],
            str(d["verified"]),
            g,
            f"{d['min_margin']:.3e}",
            f"[{lo:.4f}, {hi:.4f}]",
            f"{d['max_pole_modulus']:.4f}",
            f"{d['solve_time_s']:.3f}",
        )
    for name, d in res["observers"].items():
        extra = f", ‖TR̄‖ = {d['decoupling_residual']:.1e}" if "decoupling_residual" in d else ""
        t.add_row(
            name,
            d["status"],
            str(d["verified"]),
            "—",
            f"{d['min_margin']:.3e}",
            f"{d['max_distance_from_centre']:.4f} < r = {d['region']['r']}{extra}",
            f"{d['max_pole_modulus']:.4f}",
            f"{d['solve_time_s']:.3f}",
        )
    return t
