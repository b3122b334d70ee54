"""Benchmark: sweep throughput against the compute floor, the 10,000-run sweep, and the cold and
warm thesis pipeline (``make run``), docs/performance.md.

- **Floor**: runs × single-run loop time ÷ cores, the single-run loop time measured here, in
  this process, as the mean of the compiled horizon call over 20 of the sweep's own runs (warm,
  one run per call, nothing else timed). The batch driver's own per-run time (the same step
  plus what a sweep needs beside it) is printed beside it.
- **Sweep**: ``tiago-ftc sweep`` (default process pool, one worker per core) of the 60 s
  mass-on-top family for ``complete-pio``; *cold* with empty compile and synthesis caches
  (start-up, synthesis and compilation included), *warm* with both caches filled. Efficiency =
  floor ÷ wall time.
- **Pipeline**: ``tiago-ftc run experiments/thesis.yaml`` cold (empty caches, a new results
  folder) and warm (the same folder again: every stage reused).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
CORES = os.cpu_count() or 1


def _sweep_file(tmp: Path, runs: int) -> Path:
    base = yaml.safe_load((ROOT / "experiments" / "robustness.yaml").read_text())
    base |= {
        "controllers": ["complete-pio"],
        "runs": runs,
        "name": f"bench-{runs}",
        "robot": str(ROOT / "configs" / "robot" / "tiago_head.yaml"),
        "synthesis": str(ROOT / "configs" / "synthesis" / "thesis.yaml"),
    }
    p = tmp / f"bench-{runs}.yaml"
    p.write_text(yaml.safe_dump(base))
    return p


def _cli(args: list[str], env: dict) -> tuple[float, dict | None]:
    t0 = time.perf_counter()
    res = subprocess.run(
        [sys.executable, "-m", "tiago_ftc.cli", *args],
        check=True,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    wall = time.perf_counter() - t0
    try:
        return wall, json.loads(res.stdout)
    except json.JSONDecodeError:
        return wall, None


def _sweep_runs(sweep: Path, out: Path, n: int):
    """The sweep's plan, its first controller's compiled loop and its first ``n`` scenarios."""
    from tiago_ftc.config.controller import ControllerConfig, required_variants
    from tiago_ftc.config.scenario import ScenarioConfig
    from tiago_ftc.config.sweep import apply_parameters
    from tiago_ftc.pipeline.sweep import plan_sweep
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
    from tiago_ftc.pipeline.workers import build_loop
    from tiago_ftc.sim.run import loop_spec

    plan = plan_sweep(sweep, out)
    ctrl = ControllerConfig.model_validate(plan.controllers[0])
    stored = ensure_synthesis(
        robot=plan.robot,
        synthesis=plan.synthesis,
        variants=required_variants(plan.synthesis, [ctrl]),
        out=out,
    )
    base = ScenarioConfig.model_validate(plan.base)
    loop = build_loop(
        loop_spec(plan.robot, plan.synthesis, base, ctrl, stored.result), batched=True
    )
    scens = [
        ScenarioConfig.model_validate(
            apply_parameters(plan.base, r["params"], r["noise_seed"], plan.config.duration)
        )
        for r in plan.runs[:n]
    ]
    return plan, loop, scens


def single_run_loop_time(sweep: Path, out: Path, n: int = 20) -> float:
    """Mean compiled-horizon time of one run over ``n`` of the sweep's runs, s (warm caches)."""
    from tiago_ftc.sim.run import scenario_inputs
    from tiago_ftc.sim.scenario import initial_position

    plan, loop, scens = _sweep_runs(sweep, out, n)
    times = []
    for sc in scens:
        _, U = scenario_inputs(sc, loop.layout, loop.ts, 0, plan.config.duration, plan.robot)
        x0 = loop.x0(initial_position(sc), sc.initial_velocity)
        loop.run(x0, U)  # the first call of a shape pays for the allocation
        t0 = time.perf_counter()
        loop.run(x0, U)
        times.append(time.perf_counter() - t0)
    return float(np.mean(times))


def batch_loop_time(sweep: Path, out: Path, n: int = 8) -> float:
    """Per-run time of the sweep's batch driver on ``n`` of its runs in one call, s: the
    step, the true premises, assembling the inputs from their parts and keeping the signals
    of the sweep's metrics (inputs built beforehand; warm)."""
    from tiago_ftc.evaluate.batch import sweep_columns
    from tiago_ftc.sim.batch import batch_inputs, divergence_rules
    from tiago_ftc.sim.scenario import initial_position

    plan, loop, scens = _sweep_runs(sweep, out, n)
    inputs = batch_inputs(loop, scens, robot=plan.robot, duration=plan.config.duration)
    X0 = np.stack([loop.x0(initial_position(sc), sc.initial_velocity) for sc in scens])
    cols = list(sweep_columns(loop.layout.n_premises))
    div = divergence_rules(plan.robot)
    times = []
    for _ in range(4):
        t0 = time.perf_counter()
        loop.run_batch(X0, inputs, cols, div)
        times.append((time.perf_counter() - t0) / n)
    return float(np.min(times[1:]))


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp_:
        tmp = Path(tmp_)
        rows = []

        def env_for(label: str) -> dict:
            return os.environ | {
                "TIAGO_FTC_CACHE": str(tmp / f"cc-{label}"),
                "TIAGO_FTC_SYNTHESIS_CACHE": str(tmp / f"sc-{label}"),
            }

        s1k, s10k = _sweep_file(tmp, 1000), _sweep_file(tmp, 10000)
        loop_times = []
        for label, sweep, runs, env_label in (
            ("1,000 runs, cold", s1k, 1000, "a"),
            ("1,000 runs, warm caches", s1k, 1000, "a"),
            ("10,000 runs, cold", s10k, 10000, "b"),
        ):
            out = tmp / f"out-{len(rows)}"
            wall, res = _cli(
                ["sweep", str(sweep), "--out", str(out), "--no-summarise", "--json"],
                env_for(env_label),
            )
            inner = res["wall_time_s"] if res else float("nan")
            loop_in = res["worker_time_s"]["loop_s"] if res else float("nan")
            rows.append((label, runs, wall, inner, loop_in))
            # the floor's loop time, measured between the sweeps (this machine's speed drifts)
            os.environ.update(env_for(env_label))
            loop_times.append(single_run_loop_time(sweep, tmp / f"floor-{len(rows)}"))
        t_loop = float(np.mean(loop_times))
        spread = ", ".join(f"{1e3 * x:.2f}" for x in loop_times)
        print(
            f"single-run loop time (60 s complete-pio run, compiled): {1e3 * t_loop:.2f} ms"
            f" (mean of {spread} ms, measured after each sweep)"
        )
        from tiago_ftc.pipeline.compile_cache import lane_plan

        t_batch = batch_loop_time(s1k, tmp / "floor-batch")
        lanes, target = lane_plan()
        print(
            f"batch driver, per run (8 runs per call, stepped {lanes} at a time"
            f" ({target or 'baseline'} lanes): the step, the true premises, inputs assembled"
            f" from their parts, the metrics' signals kept): {1e3 * t_batch:.2f} ms"
        )
        print(f"floor = runs × {1e3 * t_loop:.2f} ms ÷ {CORES} cores")
        batch_floor = 10_000 * t_batch / CORES
        ten_k = next((r for r in rows if r[1] == 10_000), None)
        if ten_k is not None:
            print(
                f"against the batch driver's own time (10,000 × {1e3 * t_batch:.2f} ms ÷"
                f" {CORES} = {batch_floor:.1f} s), the 10,000-run sweep is at"
                f" {batch_floor / ten_k[2]:.2f}"
            )
        print(
            f"{'sweep (process pool)':26s} {'wall [s]':>9s} {'runs/s':>8s} {'floor [s]':>10s}"
            f" {'floor/wall':>11s} {'execute [s]':>12s} {'floor/exec':>11s}"
            f" {'in-sweep floor [s]':>19s} {'its ratio':>10s}"
        )
        for label, runs, wall, inner, loop_in in rows:
            floor = runs * t_loop / CORES
            floor_in = loop_in / CORES
            print(
                f"{label:26s} {wall:9.1f} {runs / wall:8.1f} {floor:10.1f} {floor / wall:11.2f}"
                f" {inner:12.1f} {floor / inner:11.2f} {floor_in:19.1f} {floor_in / inner:10.2f}"
            )
        print("floor: runs × the idle single-run loop time ÷ cores; floor/wall: efficiency of the")
        print("whole command (start-up, synthesis, compilation included); execute: the command's")
        print(
            "own timing (synthesis + shards); in-sweep floor: the compiled calls' own time inside"
        )
        print("the workers ÷ cores (the loop's speed with every core busy), its ratio: ÷ execute.")

        out = tmp / "thesis"
        env = env_for("thesis")
        args = ["run", str(ROOT / "experiments" / "thesis.yaml"), "--out", str(out), "--json"]
        cold, res = _cli(args, env)
        warm, _ = _cli(args, env)
        print(f"thesis pipeline (make run): cold {cold:.1f} s, warm {warm:.1f} s")
        if res is not None:  # where the cold run's time went
            phases = res["phases_s"] | res["evaluation"]["phases_s"]
            start = cold - res["wall_time_s"] - sum(res["evaluation"]["phases_s"].values())
            parts = [f"start-up and imports {start:.1f}"]
            parts += [f"{k} {v:.1f}" for k, v in phases.items() if k != "setup"]
            print("  cold run, s: " + ", ".join(parts))


if __name__ == "__main__":
    main()
