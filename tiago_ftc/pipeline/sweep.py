"""Robustness sweeps: sampling with per-run seed streams, sharded execution, resume.

Executors: in-process (``jobs=1``), a local process pool (default), or a Dask distributed
cluster (``scheduler="local"`` for an in-process ``LocalCluster``, or ``tcp://host:port``).
All of them get the same plain-data shard tasks, so per-run numbers do not depend on the
executor.
"""

from __future__ import annotations

import itertools
import json
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from pydantic import ValidationError

from tiago_ftc.config.controller import ControllerConfig, required_observers, required_variants
from tiago_ftc.config.experiment import referenced_file, resolve_relative
from tiago_ftc.config.loader import load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.config.sweep import SweepConfig, apply_parameters
from tiago_ftc.errors import ConfigError, RefusedControllers
from tiago_ftc.evaluate.batch import SWEEP_FLAGS
from tiago_ftc.io import (
    atomic_write,
    config_hash,
    package_versions,
    remove_partial_files,
    write_json,
)
from tiago_ftc.pipeline.run_store import write_trace
from tiago_ftc.pipeline.runtime import pool_map, warm_shared_pool
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis, refused_controllers
from tiago_ftc.pipeline.workers import (
    ShardTask,
    loop_groups,
    precompile,
    run_shard,
)
from tiago_ftc.sim.run import check_reference, check_servo_substeps, loop_spec

__all__ = [
    "write_table",
    "SweepPlan",
    "sweep_loops",
    "plan_sweep",
    "sample_runs",
    "execute_sweep",
    "sweep_dir",
    "read_shards",
    "check_scheduler",
]

#: Fewest runs to simulate for which a sweep builds its loops with the vector step
#: (``build_loop(batched=True)``, docs/sweeps.md). The vector step costs about a second more
#: compilation, once, and saves several ms of CPU per 60 s run: it pays from about 200 runs
#: (docs/performance.md).
LANES_MIN_RUNS = 200


@dataclass
class SweepPlan:
    """A validated sweep: configs, sampled runs and the output folder."""

    config: SweepConfig
    robot: RobotConfig
    synthesis: SynthesisConfig
    base: dict
    controllers: list[dict]
    runs: list[dict]
    key: str
    directory: Path


def sample_runs(cfg: SweepConfig) -> list[dict]:
    """Every run's parameters and noise seed.

    Grid dimensions form a cartesian product; at each grid point ``cfg.runs`` random draws are
    made. Run ``i`` draws from ``SeedSequence(cfg.seed).spawn(N)[i]`` (its parameters in the
    sorted order of the dimension names, then its noise seed), so a run's numbers depend only
    on its index.
    """
    grid_keys = sorted(k for k, d in cfg.dimensions.items() if d.dist == "grid")
    rand_keys = sorted(k for k, d in cfg.dimensions.items() if d.dist != "grid")
    grid = list(itertools.product(*[cfg.dimensions[k].values for k in grid_keys])) or [()]
    n = len(grid) * cfg.runs
    children = np.random.SeedSequence(cfg.seed).spawn(n)
    runs = []
    for i in range(n):
        rng = np.random.default_rng(children[i])
        params = dict(zip(grid_keys, (float(v) for v in grid[i // cfg.runs]), strict=True))
        for k in rand_keys:
            d = cfg.dimensions[k]
            if d.dist == "uniform":
                params[k] = float(rng.uniform(d.low, d.high))
            elif d.dist == "normal":
                params[k] = float(rng.normal(d.mean, d.std))
            else:
                params[k] = float(d.values[int(rng.integers(len(d.values)))])
        noise_seed = int(children[i].generate_state(1, dtype=np.uint32)[0])
        runs.append({"run": i, "params": params, "noise_seed": noise_seed})
    return runs


def sweep_loops(plan: SweepPlan, runs: list[dict], specs: list) -> list:
    """The loops ``runs`` need: ``specs`` (the base scenario's, one per controller), or, when a
    hardware dimension that changes the loop is sampled (a latency, an encoder resolution, a
    velocity source; the friction scale is an input), one per controller and variant met."""
    structural = [
        k
        for k in plan.config.dimensions
        if k.startswith("hardware.") and k != "hardware.friction_scale"
    ]
    if not structural or not runs:
        return list(specs)
    scens = [
        ScenarioConfig.model_validate(
            apply_parameters(plan.base, r["params"], r["noise_seed"], plan.config.duration)
        )
        for r in runs
    ]
    return [s for spec in specs for s, _ in loop_groups(spec, scens)]


def sweep_dir(out: Path, cfg: SweepConfig, key: str) -> Path:
    """``out/sweeps/<name>-<hash>``."""
    return Path(out) / "sweeps" / f"{cfg.name}-{key[:10]}"


def plan_sweep(path: Path, out: Path) -> SweepPlan:
    """Validate the sweep file and everything it names; sample the runs. Writes nothing."""
    path = Path(path)
    cfg = load_config(path, SweepConfig)
    base_dir = path.resolve().parent
    here = str(path)
    robot = load_config(
        referenced_file(cfg.robot, base_dir, file=here, key_path="robot"), RobotConfig
    )
    synth = load_config(
        referenced_file(cfg.synthesis, base_dir, file=here, key_path="synthesis"),
        SynthesisConfig,
    )
    scen = load_scenario(resolve_relative(cfg.scenario, base_dir))
    ctrls = [load_controller(resolve_relative(c, base_dir)) for c in cfg.controllers]
    required_variants(synth, ctrls, file=str(path))
    runs = sample_runs(cfg)
    _check_first_run(path, cfg, scen, runs)
    check_servo_substeps(scen, robot, synth.ts, file=str(path))
    _check_references(path, cfg, scen, robot, synth.ts, runs)
    resolved = {
        "sweep": json.loads(cfg.model_dump_json()),
        "robot": json.loads(robot.model_dump_json()),
        "synthesis": json.loads(synth.model_dump_json()),
        "scenario": json.loads(scen.model_dump_json()),
        "controllers": [json.loads(c.model_dump_json()) for c in ctrls],
    }
    key = config_hash(resolved)
    return SweepPlan(
        cfg,
        robot,
        synth,
        json.loads(scen.model_dump_json()),
        [json.loads(c.model_dump_json()) for c in ctrls],
        runs,
        key,
        sweep_dir(out, cfg, key),
    )


def _check_references(
    path: Path, cfg: SweepConfig, scen: ScenarioConfig, robot, ts: float, runs: list[dict]
) -> None:
    """The base scenario's reference, and the fastest sampled ``reference.time_scale``'s,
    within the robot's limits (docs/robots.md), before any work. The fastest covers every other
    run: over the same horizon it plays a superset of the trajectory, its velocity scaled most.
    """
    check_reference(scen, robot, ts, cfg.duration, file=str(path))
    scales = [
        r["params"]["reference.time_scale"] for r in runs if "reference.time_scale" in r["params"]
    ]
    if not scales or max(scales) <= 1.0:
        return
    fastest = scen.model_copy(
        update={"reference": scen.reference.model_copy(update={"time_scale": max(scales)})}
    )
    try:
        check_reference(fastest, robot, ts, cfg.duration, file=str(path))
    except ConfigError as exc:
        raise ConfigError(
            f"reference.time_scale up to {max(scales):.4g}: {exc.detail}",
            file=str(path),
            key_path="dimensions.reference.time_scale",
        ) from None


def _check_first_run(path: Path, cfg: SweepConfig, scen: ScenarioConfig, runs: list[dict]) -> None:
    """Build the first sampled scenario now: a dimension the base scenario cannot take (say a
    friction scale without a servo) is a bad input (exit 2), not a worker's crash mid-sweep."""
    if not runs:
        return
    r = runs[0]
    try:
        ScenarioConfig.model_validate(
            apply_parameters(
                json.loads(scen.model_dump_json()), r["params"], r["noise_seed"], cfg.duration
            )
        )
    except (ValueError, ValidationError) as exc:
        msg = str(exc).strip().splitlines()[0]
        if isinstance(exc, ValidationError):
            err = exc.errors()[0]
            msg = f"{'.'.join(str(x) for x in err['loc'])}: {err['msg']}"
        raise ConfigError(
            f"the base scenario {scen.name!r} cannot take these dimensions: {msg}",
            file=str(path),
            key_path="dimensions",
        ) from None


def check_scheduler(address: str) -> None:
    """Reject a malformed scheduler address before anything runs."""
    if address == "local":
        return
    if (
        not address.startswith(("tcp://", "tls://", "inproc://"))
        or ":" not in address.split("://", 1)[1]
    ):
        raise ConfigError(
            f"expected 'local' or an address like tcp://host:8786, got {address!r}",
            key_path="scheduler",
        )


def _dask_client(address: str, jobs: int):
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise ConfigError(
            "Dask is not installed: pip install 'tiago-ftc[dask]'", key_path="scheduler"
        ) from None
    if address == "local":
        cluster = LocalCluster(
            n_workers=jobs, threads_per_worker=1, processes=True, dashboard_address=None
        )
        return Client(cluster), cluster
    try:
        return Client(address, timeout="3s"), None
    except (OSError, TimeoutError) as exc:
        raise ConfigError(
            f"scheduler {address} is unreachable: {exc}", key_path="scheduler"
        ) from None


def _shard_path(directory: Path, shard: int, fmt: str = "csv") -> Path:
    return directory / "shards" / f"shard-{shard:05d}.{fmt}"


def _column_type(name: str):
    """The type of a sweep table column, the same in every shard (one Parquet schema)."""
    if name in ("run", "noise_seed"):
        return "int64"
    if name in SWEEP_FLAGS:
        return bool
    if name == "controller":
        return str
    return "float64"


def _typed_frame(rows: list[dict]) -> pd.DataFrame:
    """A shard's rows as a table with fixed column types, built column by column."""
    if not rows:
        return pd.DataFrame()
    cols = {}
    for c in rows[0]:
        t = _column_type(c)
        values = [r[c] for r in rows]
        cols[c] = values if t is str else np.asarray(values, dtype=t)
    return pd.DataFrame(cols)


def write_table(path: Path, df: pd.DataFrame) -> None:
    """Write a sweep table atomically as CSV or Parquet (by the path's suffix)."""
    if path.suffix == ".parquet":
        atomic_write(path, lambda p: df.to_parquet(p, index=False, engine="pyarrow"))
    else:
        atomic_write(
            path, lambda p: df.to_csv(p, index=False, float_format="%.12g", lineterminator="\n")
        )


def read_shards(directory: Path) -> pd.DataFrame:
    """All finished shards of a sweep as one table (sorted by run and controller).

    CSV and Parquet shards are both read (a sweep writes one format; its config says which).
    """
    sdir = Path(directory) / "shards"
    files = sorted(sdir.glob("shard-*.csv")) + sorted(sdir.glob("shard-*.parquet"))
    if not files:
        return pd.DataFrame()
    frames = [pd.read_parquet(f) if f.suffix == ".parquet" else pd.read_csv(f) for f in files]
    df = pd.concat(frames, ignore_index=True)
    return df.sort_values(["run", "controller"], kind="stable").reset_index(drop=True)


def _lacks_traces(d: Path, plan: SweepPlan, shard: int, save_traces: int) -> bool:
    """A run of ``shard`` with an index below ``save_traces`` has no trace file of some
    controller."""
    size, fmt = plan.config.shard_size, plan.config.format
    runs = [r["run"] for r in plan.runs[shard * size : (shard + 1) * size]]
    return any(
        not (d / "traces" / f"run-{run:05d}-{c['name']}.{fmt}").is_file()
        for run in runs
        if run < save_traces
        for c in plan.controllers
    )


# Over 100 lines on purpose: the sweep's phases (synthesis, compile, shards, resume) share the
# plan, the progress callbacks and the timing; each phase is a few lines calling its module.
def execute_sweep(
    plan: SweepPlan,
    jobs: int = 1,
    scheduler: str | None = None,
    on_shard: Callable[[int, int, int], None] | None = None,
    save_traces: int = 0,
    on_phase: Callable[[str, int], None] | None = None,
    on_compiled: Callable[[str], None] | None = None,
) -> dict:
    """Run every unfinished shard and write it as it completes.

    Parameters
    ----------
    plan : SweepPlan
    jobs : int
        Processes (pool or LocalCluster workers); 1 with no scheduler runs in this process.
    scheduler : str, optional
        ``"local"`` or a Dask scheduler address.
    on_shard : callable, optional
        ``(rows_in_shard, failures_in_shard, shards_done)`` after each shard (progress).
    save_traces : int
        The first this many runs also keep their whole trace (``traces/run-<i>-<controller>.<format>``,
        the columns of a thesis run); the others keep only their row.
    on_phase : callable, optional
        ``(name, total)`` as ``"synthesis"``, ``"compile"`` (loops) and ``"shards"`` start.
    on_compiled : callable, optional
        ``(loop key)`` as each loop is compiled.

    Returns
    -------
    dict
        ``directory``, ``shards`` (total), ``skipped`` (already finished), ``wall_time_s``,
        ``worker_time_s`` (seconds the workers spent in compiled calls, inputs and metrics).
    """
    t0 = time.perf_counter()
    cfg = plan.config
    d = plan.directory
    out_root = d.parents[1]
    d.mkdir(parents=True, exist_ok=True)
    remove_partial_files(d)
    ctrls = [ControllerConfig.model_validate(c) for c in plan.controllers]
    variants = required_variants(plan.synthesis, ctrls)
    n_shards = (len(plan.runs) + cfg.shard_size - 1) // cfg.shard_size
    # the shards still to run (finished ones are skipped: resume), and the finished ones that
    # lack a trace asked for now (a sweep run first without --save-traces): run again, which
    # gives the same rows, so that the traces are written rather than silently missing
    todo = [
        s
        for s in range(n_shards)
        if not _shard_path(d, s, cfg.format).is_file() or _lacks_traces(d, plan, s, save_traces)
    ]
    if scheduler is None and todo:
        warm_shared_pool()  # shards to run: the workers start up during synthesis and compile
    if on_phase:
        on_phase("synthesis", 1)
    # no pole map: a sweep's synthesis folder is its designs (`synthesize` draws the map)
    stored = ensure_synthesis(
        robot=plan.robot,
        synthesis=plan.synthesis,
        variants=variants,
        observers=required_observers(plan.synthesis, ctrls),
        out=out_root,
        pole_map=False,
    )
    refused = refused_controllers(stored.result, ctrls)
    if refused:  # a sweep's table needs every controller: refused before any run
        raise RefusedControllers(refused)
    base = ScenarioConfig.model_validate(plan.base)
    specs = [loop_spec(plan.robot, plan.synthesis, base, c, stored.result) for c in ctrls]
    todo_runs = [r for s in todo for r in plan.runs[s * cfg.shard_size : (s + 1) * cfg.shard_size]]
    lanes = len(todo_runs) >= LANES_MIN_RUNS
    if scheduler is None:
        # once, before the workers start: otherwise each worker compiles every loop itself
        # (a cluster's workers have their own caches and compile there); every sampled
        # hardware variant's too, which the shards would otherwise meet one by one
        # a MuJoCo plant's runs build their own models: nothing to compile
        loops = [] if base.plant.engine == "mujoco" else sweep_loops(plan, todo_runs, specs)
        if on_phase:
            on_phase("compile", len({s.key() for s in loops}))
        precompile(loops, jobs, on_compiled, batched=lanes)
    elif on_phase:
        on_phase("compile", 0)
    write_json(
        d / "sweep.json",
        {
            "name": cfg.name,
            "key": plan.key,
            "synthesis_hash": stored.key,
            "versions": package_versions(),
            "config": cfg.model_dump(mode="json"),
            "base_scenario": plan.base,
            "controllers": plan.controllers,
            "robot": plan.robot.model_dump(mode="json"),
            "runs": len(plan.runs),
        },
    )
    skipped = n_shards - len(todo)
    tasks = [
        ShardTask(
            shard=s,
            runs=plan.runs[s * cfg.shard_size : (s + 1) * cfg.shard_size],
            base=plan.base,
            specs=specs,
            duration=cfg.duration,
            traces=save_traces,
            lanes=lanes,
        )
        for s in todo
    ]
    done = skipped
    timing = {"inputs_s": 0.0, "loop_s": 0.0, "metrics_s": 0.0}

    def finish(result: dict) -> None:
        nonlocal done
        for k, v in result.get("timing", {}).items():
            timing[k] = timing.get(k, 0.0) + v
        df = _typed_frame(result["rows"])
        # traces first: a shard file marks the shard (and its traces) finished
        for (run, ctrl), trace in sorted(result.get("traces", {}).items()):
            write_trace(d / "traces" / f"run-{run:05d}-{ctrl}.{cfg.format}", trace)
        write_table(_shard_path(d, result["shard"], cfg.format), df)
        done += 1
        if on_shard:
            fails = int(
                (
                    (df.diverged.astype(bool))
                    | (
                        df[["mse_theta1_deg2", "mse_theta2_deg2"]].max(axis=1)
                        > cfg.failure_mse_deg2
                    )
                ).sum()
            )
            on_shard(len(df), fails, done)

    if on_phase:
        on_phase("shards", len(tasks))
    try:
        _run_shards(tasks, jobs, scheduler, finish)
    except KeyboardInterrupt:
        remove_partial_files(d)  # a terminated worker's or writer's temporary file
        raise
    return {
        "directory": str(d),
        "shards": n_shards,
        "skipped": skipped,
        "wall_time_s": time.perf_counter() - t0,
        # summed over the workers: the compiled calls, building inputs, metrics (this call's
        # shards only)
        "worker_time_s": timing,
    }


def _run_shards(tasks: list[ShardTask], jobs: int, scheduler: str | None, finish) -> None:
    """Every shard task on the chosen executor, ``finish`` called as each one completes."""
    if scheduler is not None:
        client, cluster = _dask_client(scheduler, jobs)
        try:
            from dask.distributed import as_completed as dask_completed

            futures = client.map(run_shard, tasks, pure=False)
            for f in dask_completed(futures):
                finish(f.result())
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    elif jobs <= 1 or len(tasks) <= 1:
        for t in tasks:
            finish(run_shard(t))
    else:
        pool_map(run_shard, tasks, jobs, finish)
