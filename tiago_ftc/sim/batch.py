"""Batch experiments: synthesize (cached) → simulate (unchanged runs skipped) → evaluate.

Runs go to a process pool as plain data; each run's files are written atomically, so an
interrupted batch resumes by skipping the runs whose sidecar carries the same input key.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

from tiago_ftc.config.batch import ExperimentConfig, resolve_relative
from tiago_ftc.config.loader import load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.sim.experiment import required_variants
from tiago_ftc.sim.store import read_sidecar, resolved_inputs, run_key, run_paths
from tiago_ftc.sim.worker import run_task
from tiago_ftc.synthesis.store import ensure_synthesis, load_designs

__all__ = ["BatchPlan", "plan_batch", "execute_batch", "clean_partial_files"]


@dataclass
class BatchPlan:
    """Everything a batch needs, validated before anything is written."""

    experiment: ExperimentConfig
    robot: RobotConfig
    synthesis: SynthesisConfig
    pairs: list[tuple]  # (ScenarioConfig, ControllerConfig)
    out: Path

    @property
    def expected(self) -> list[tuple[str, str]]:
        """(scenario, controller) names of every run."""
        return [(s.name, c.name) for s, c in self.pairs]


def plan_batch(path: Path, out: Path) -> BatchPlan:
    """Load and validate the experiment file and every config it names."""
    path = Path(path)
    exp = load_config(path, ExperimentConfig)
    base = path.resolve().parent
    robot = load_config(resolve_relative(exp.robot, base), RobotConfig)
    synth = load_config(resolve_relative(exp.synthesis, base), SynthesisConfig)
    pairs = []
    for g in exp.runs:
        scen = load_scenario(resolve_relative(g.scenario, base))
        for c in g.controllers:
            pairs.append((scen, load_controller(resolve_relative(c, base))))
    required_variants(synth, [c for _, c in pairs])
    return BatchPlan(exp, robot, synth, pairs, Path(out))


def clean_partial_files(out: Path) -> int:
    """Remove temporary files left by an interrupted atomic write; returns how many."""
    n = 0
    root = Path(out)
    if not root.is_dir():
        return 0
    for p in list(root.rglob(".*.tmp")):
        p.unlink(missing_ok=True)
        n += 1
    return n


def execute_batch(
    plan: BatchPlan,
    jobs: int = 1,
    duration: float | None = None,
    backend: str = "auto",
    on_done: Callable[[dict], None] | None = None,
) -> dict:
    """Synthesize, then run every pair whose inputs changed.

    Parameters
    ----------
    plan : BatchPlan
    jobs : int
        Worker processes (1 = in this process).
    duration : float, optional
        Override of every scenario's duration, s (else the experiment's, else the scenario's).
    on_done : callable, optional
        Called with each run summary as it completes (progress display).

    Returns
    -------
    dict
        ``synthesis`` (hash, cached), ``runs`` (summaries, skipped ones flagged), ``wall_time_s``.
    """
    t0 = time.perf_counter()
    out = plan.out
    clean_partial_files(out)
    dur = duration if duration is not None else plan.experiment.duration
    variants = required_variants(plan.synthesis, [c for _, c in plan.pairs])
    summary, sdir, cached = ensure_synthesis(plan.robot, plan.synthesis, variants, out)
    arrays = load_designs(sdir)
    robot_d = json.loads(plan.robot.model_dump_json())
    synth_d = json.loads(plan.synthesis.model_dump_json())
    tasks, results = [], []
    for scen, ctrl in plan.pairs:
        resolved = resolved_inputs(
            plan.robot, plan.synthesis, scen, ctrl, plan.experiment.seed, dur, summary["hash"]
        )
        key = run_key(resolved)
        csv, side = run_paths(out, scen.name, ctrl.name)
        meta = read_sidecar(side)
        if meta is not None and meta.get("key") == key and csv.is_file():
            row = {
                "scenario": scen.name,
                "controller": ctrl.name,
                "csv": str(csv),
                "sidecar": str(side),
                "diverged": meta["diverged"],
                "diverged_at_s": meta.get("diverged_at_s"),
                "mse_deg2": meta["mse_deg2"],
                "wall_time_s": meta["wall_time_s"],
                "build_time_s": meta.get("build_time_s"),
                "steps": meta["steps"],
                "skipped": True,
            }
            results.append(row)
            if on_done:
                on_done(row)
            continue
        need = {
            k: v
            for k, v in arrays.items()
            if k in ("ts_model", "ruio", "pio", f"pdc_{ctrl.variant}")
        }
        tasks.append(
            {
                "robot": robot_d,
                "synthesis": synth_d,
                "scenario": json.loads(scen.model_dump_json()),
                "controller": json.loads(ctrl.model_dump_json()),
                "arrays": need,
                "seed": plan.experiment.seed,
                "duration": dur,
                "out": str(out),
                "resolved": resolved,
                "backend": backend,
            }
        )
    if jobs <= 1 or len(tasks) <= 1:
        for t in tasks:
            row = run_task(t)
            results.append(row)
            if on_done:
                on_done(row)
    else:
        # spawn: CasADi and BLAS state do not survive fork reliably; tasks are plain data.
        with ProcessPoolExecutor(
            max_workers=min(jobs, len(tasks)), mp_context=mp.get_context("spawn")
        ) as pool:
            futures = [pool.submit(run_task, t) for t in tasks]
            for f in as_completed(futures):
                row = f.result()
                results.append(row)
                if on_done:
                    on_done(row)
    order = {p: i for i, p in enumerate(plan.expected)}
    results.sort(key=lambda r: order.get((r["scenario"], r["controller"]), 0))
    return {
        "synthesis": {"hash": summary["hash"], "cached": cached, "dir": str(sdir)},
        "runs": results,
        "wall_time_s": time.perf_counter() - t0,
    }
