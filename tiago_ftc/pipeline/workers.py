"""Process-pool and Dask workers: one run, or one shard of a sweep, from typed task objects.

Tasks are pickled to the workers; their designs travel through the same payload they are stored
in (:meth:`~tiago_ftc.takagi_sugeno.model.TSModel.to_payload`), never as CasADi objects. Each
process builds a controller's compiled loop once and keeps it for the rest of its tasks; the
shared object itself comes from the compile cache.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.config.sweep import apply_parameters
from tiago_ftc.evaluate.batch import LIMIT_FLAGS, SWEEP_METRICS, batch_metrics, sweep_columns
from tiago_ftc.evaluate.metrics import trace_metrics
from tiago_ftc.pipeline.compile_cache import (
    compile_plant,
    loop_compilers,
    native,
    plant_key,
    start_plant_build,
)
from tiago_ftc.pipeline.run_store import write_run
from tiago_ftc.pipeline.runtime import pool_map
from tiago_ftc.sim.batch import batch_inputs, simulate_batch
from tiago_ftc.sim.closed_loop import ClosedLoop, LoopSpec, build_closed_loop, plant_step_function
from tiago_ftc.sim.codegen import compiler_available
from tiago_ftc.sim.run import RunResult, simulate
from tiago_ftc.synthesis.stage import DesignUnit, UnitMapper, UnitResult, solve_unit

__all__ = [
    "parallel_units",
    "RunTask",
    "ShardTask",
    "run_task",
    "run_tasks",
    "run_shard",
    "loop_groups",
    "run_metrics",
    "build_loop",
    "count_plants",
    "precompile",
    "precompile_plants",
    "start_plant_builds",
]

_LOOPS: dict[tuple[str, str], ClosedLoop] = {}
_WORKSPACE: dict = {}  # a worker's batch buffers, reused from shard to shard

#: Runs per compiled call: a chunk's inputs (≈ 0.8 MB per 60 s run, by parts) stay in the cache
#: between NumPy writing them and the driver reading them, and the per-call cost is nothing
#: (smaller chunks are slower per run, larger ones no faster).
BATCH_RUNS = 8


def build_loop(spec: LoopSpec, backend: str = "auto", *, batched: bool = False) -> ClosedLoop:
    """The loop of ``spec``, built once per process and backend; ``batched``: a sweep's, whose
    compiled batch driver steps several runs per call
    (:func:`~tiago_ftc.pipeline.compile_cache.compile_loop`)."""
    key = (spec.key(), backend, batched)
    if key not in _LOOPS:
        _LOOPS[key] = build_closed_loop(spec, **loop_compilers(backend, batched=batched))
    return _LOOPS[key]


@dataclass(frozen=True)
class RunTask:
    """One run to simulate and store."""

    spec: LoopSpec
    scenario: ScenarioConfig
    seed: int
    duration: float | None
    out: Path
    experiment: str
    resolved: dict
    backend: str
    trace_format: str = "parquet"


def run_task(task: RunTask) -> dict:
    """Simulate and store one run; returns its summary (``simulate --json`` keys)."""
    if task.scenario.plant.engine == "mujoco":
        from tiago_ftc.sim.mujoco_plant import run_on_mujoco

        res = run_on_mujoco(
            task.spec, task.scenario, seed=task.seed, duration=task.duration, compile=native
        )
        rec, trace, side = write_run(
            task.out, task.experiment, res, task.resolved, task.trace_format
        )
        return rec.summary(str(trace), str(side), skipped=False)
    loop = build_loop(task.spec, task.backend)
    res = simulate(
        loop,
        task.scenario,
        robot=task.spec.plant_robot,
        controller=task.spec.controller.name,
        seed=task.seed,
        duration=task.duration,
    )
    rec, trace, side = write_run(task.out, task.experiment, res, task.resolved, task.trace_format)
    return rec.summary(str(trace), str(side), skipped=False)


def run_tasks(tasks: list[RunTask]) -> list[dict]:
    """Simulate and store runs in order, each stored as it finishes; those that share a loop
    build it once (a worker keeps its loops)."""
    return [run_task(t) for t in tasks]


@dataclass(frozen=True)
class ShardTask:
    """One shard of a sweep: runs × controllers on a base scenario."""

    shard: int
    runs: list[dict]  # {"run", "params", "noise_seed"}
    base: dict  # scenario as a dict, before the sampled parameters
    specs: list[LoopSpec]  # one per controller; the substeps are the base scenario's
    duration: float | None
    traces: int = 0  # runs with an index below this also return their whole trace
    lanes: bool = True  # the loops' batch driver steps several runs per call (build_loop)


def run_metrics(res: RunResult) -> dict:
    """The sweep row of one simulated run, from its table (the reference for batches).

    Returns
    -------
    dict
        :data:`~tiago_ftc.evaluate.batch.SWEEP_METRICS`.
    """
    lim = res.limits
    return trace_metrics(res.data) | {
        "diverged": bool(res.diverged),
        "limits_ok": lim.ok,
        **{f: getattr(lim, f) for f in LIMIT_FLAGS},
    }


def loop_groups(spec: LoopSpec, scens: list[ScenarioConfig]) -> list[tuple[LoopSpec, list[int]]]:
    """Runs of a shard grouped by the loop they need (a sampled hardware dimension other than
    the friction scale, a loop input, needs another loop)."""
    groups: dict[str | None, tuple[LoopSpec, list[int]]] = {}
    for i, sc in enumerate(scens):
        if sc.hardware == spec.hardware:
            key = None
        else:
            key = sc.hardware.model_dump_json(exclude={"friction_scale"})
        if key not in groups:
            s = spec if key is None else dataclasses.replace(spec, hardware=sc.hardware)
            groups[key] = (s, [])
        groups[key][1].append(i)
    return list(groups.values())


def _run_group(
    task: ShardTask,
    spec: LoopSpec,
    c: int,
    idx: list[int],
    scens: list[ScenarioConfig],
    shared_inputs: dict,
    cells: dict[tuple[int, int], dict],
    traces: dict,
    timing: dict[str, float],
) -> None:
    """Controller ``c``'s runs ``idx`` of a chunk: one compiled call, then their metrics.

    Fills ``cells[(run index, c)]`` with the rows' metrics and ``traces`` with the whole runs
    asked for; adds to ``timing``. ``shared_inputs`` holds the chunk's inputs by layout.
    """
    loop = build_loop(spec, batched=task.lanes)
    t0 = time.perf_counter()
    group = [scens[i] for i in idx]
    robot = spec.plant_robot
    key = (loop.layout.input_blocks, loop.ts, tuple(idx), robot.model_dump_json())
    if key not in shared_inputs:
        # each distinct input set has its own buffers: a later one must not overwrite an
        # earlier one that another controller still reads
        slot = _WORKSPACE.setdefault(("inputs", len(shared_inputs)), {})
        shared_inputs[key] = batch_inputs(
            loop, group, robot=robot, duration=task.duration, workspace=slot
        )
        timing["inputs_s"] += time.perf_counter() - t0
    sched = loop.blocks.scheduler
    lower, upper = np.asarray(sched.lower), np.asarray(sched.upper)
    res = simulate_batch(
        loop,
        group,
        robot=robot,
        duration=task.duration,
        columns=sweep_columns(len(lower)),
        inputs=shared_inputs[key],
        workspace=_WORKSPACE,
    )
    t1 = time.perf_counter()
    m = batch_metrics(res, robot=robot, premise_lower=lower, premise_upper=upper)
    t2 = time.perf_counter()
    timing["inputs_s"] += res.input_time_s
    timing["loop_s"] += res.wall_time_s
    timing["metrics_s"] += t2 - t1
    per_run = (t2 - t0) / len(idx)
    for k, i in enumerate(idx):
        cells[(i, c)] = {name: _scalar(v[k]) for name, v in m.items()} | {"wall_time_s": per_run}
    for i in idx:
        r = task.runs[i]
        if r["run"] < task.traces:
            one = simulate(loop, scens[i], robot=robot, controller=spec.controller.name)
            traces[(r["run"], spec.controller.name)] = one.data


def run_shard(task: ShardTask) -> dict:
    """Simulate every run of a shard for every controller: a controller's runs go through one
    compiled call per chunk of :data:`BATCH_RUNS` that keeps the signals the metrics need
    (no per-run table).

    Returns
    -------
    dict
        ``shard``, ``rows`` (one dict per run × controller, ordered by run then controller),
        ``traces`` (``{(run, controller): DataFrame}`` for runs below ``task.traces``) and
        ``timing`` (seconds in inputs, compiled calls and metrics).
    """
    scens = [
        ScenarioConfig.model_validate(
            apply_parameters(task.base, r["params"], r["noise_seed"], task.duration)
        )
        for r in task.runs
    ]
    cells: dict[tuple[int, int], dict] = {}
    traces = {}
    timing = {"inputs_s": 0.0, "loop_s": 0.0, "metrics_s": 0.0}
    if scens and scens[0].plant.engine == "mujoco":
        _mujoco_runs(task, scens, cells, traces, timing)
        return _shard_result(task, cells, traces, timing)
    groups = [loop_groups(spec, scens) for spec in task.specs]
    # A shard runs in chunks of BATCH_RUNS: each chunk's arrays stay in the cache between
    # building the inputs, the compiled call and the metrics, and are reused chunk to chunk.
    for start in range(0, len(scens), BATCH_RUNS):
        stop = min(start + BATCH_RUNS, len(scens))
        shared_inputs: dict = {}  # loops with the same input layout share the runs' inputs
        for c, controller_groups in enumerate(groups):
            for spec, all_idx in controller_groups:
                idx = [i for i in all_idx if start <= i < stop]
                if idx:
                    _run_group(task, spec, c, idx, scens, shared_inputs, cells, traces, timing)
    return _shard_result(task, cells, traces, timing)


def _mujoco_runs(task: ShardTask, scens, cells: dict, traces: dict, timing: dict) -> None:
    """A shard on the MuJoCo plant: each run on its own MuJoCo model (its payload is part of
    the model), the same single-run metrics as a batch's."""
    from tiago_ftc.sim.mujoco_plant import run_on_mujoco

    for i, (r, sc) in enumerate(zip(task.runs, scens, strict=True)):
        for c, spec in enumerate(task.specs):
            t0 = time.perf_counter()
            res = run_on_mujoco(
                spec, sc, seed=r["noise_seed"], duration=task.duration, compile=native
            )
            t1 = time.perf_counter()
            cells[(i, c)] = run_metrics(res) | {"wall_time_s": t1 - t0}
            timing["loop_s"] += res.wall_time_s
            timing["metrics_s"] += time.perf_counter() - t1
            if r["run"] < task.traces:
                traces[(r["run"], spec.controller.name)] = res.data


def _shard_result(task: ShardTask, cells: dict, traces: dict, timing: dict) -> dict:
    """The shard's rows (run by run, controller by controller) and what it kept."""
    rows = []
    for i, r in enumerate(task.runs):
        for c, spec in enumerate(task.specs):
            cell = cells[(i, c)]
            rows.append(
                {
                    "run": r["run"],
                    "controller": spec.controller.name,
                    **r["params"],
                    **{k: cell[k] for k in SWEEP_METRICS},
                    "noise_seed": r["noise_seed"],
                    "wall_time_s": cell["wall_time_s"],
                }
            )
    return {"shard": task.shard, "rows": rows, "traces": traces, "timing": timing}


def _scalar(v):
    """NumPy scalar → Python bool or float (plain data for the parent and Dask)."""
    return bool(v) if isinstance(v, np.bool_) else float(v)


def _compile_one(spec: LoopSpec, batched: bool = False) -> str:
    """Build and compile one loop into the on-disk cache (a worker task); returns its key."""
    build_loop(spec, "compiled", batched=batched)
    return spec.key()


def _compile_batched(spec: LoopSpec) -> str:
    return _compile_one(spec, batched=True)


def precompile(
    specs: list[LoopSpec],
    jobs: int,
    on_done: Callable[[str], None] | None = None,
    *,
    batched: bool = False,
) -> int:
    """Compile every distinct loop of ``specs`` into the compile cache before any run
    (``batched``: as a sweep's, :func:`build_loop`).

    Workers that run them then only load the shared object; without this, every worker would
    compile each loop it meets, at the same time as the others. Many loops compile in a worker
    pool; a few (starting a pool costs about as much as three compilations) in this process.
    Returns the number of distinct loops.
    """
    if compiler_available() is None:
        return 0
    distinct = list({s.key(): s for s in specs}.values())

    def done(key):
        if on_done:
            on_done(key)

    one = _compile_batched if batched else _compile_one
    if jobs <= 1 or len(distinct) <= 3 * jobs:
        for s in distinct:
            done(one(s))
    else:
        pool_map(one, distinct, jobs, done)
    return len(distinct)


def _distinct_plants(items) -> list[tuple]:
    """The ``(plant robot, ts, substeps, hardware)`` tuples of ``items`` with distinct plants
    (:func:`~tiago_ftc.pipeline.compile_cache.plant_key`), the first of each."""
    distinct = {}
    for item in items:
        distinct.setdefault(plant_key(*item), item)
    return list(distinct.values())


def start_plant_builds(items) -> int:
    """Start compiling, in the background, the plants the ``hybrid`` backend will need (the
    batch calls this before its synthesis, which leaves a core idle); :func:`precompile_plants`
    then waits for them. ``items``: ``(plant robot, ts, substeps, hardware)`` tuples. Returns
    how many compilations were started (0 without a C compiler or when all are cached)."""
    if compiler_available() is None:
        return 0
    return sum(start_plant_build(plant_step_function(*item)) for item in _distinct_plants(items))


def _spec_plants(specs: list[LoopSpec]) -> list[tuple]:
    """The distinct plants of the hybrid loops ``specs``."""
    return _distinct_plants([(s.plant_robot, s.ts, s.substeps, s.hardware) for s in specs])


def count_plants(specs: list[LoopSpec]) -> int:
    """How many plant libraries the hybrid loops ``specs`` need (0 without a C compiler)."""
    return 0 if compiler_available() is None else len(_spec_plants(specs))


def precompile_plants(specs: list[LoopSpec], on_done: Callable[[str], None] | None = None) -> int:
    """Compile the plant of every distinct (plant, sample time, sub-steps, servo) of ``specs``
    into the compile cache (the ``hybrid`` backend), in this process, or wait for their
    background builds: one library serves every loop of that plant, so there are few, and
    workers then only load them. Returns how many were needed (0 without a C compiler; the
    hybrid loops then run on the VM)."""
    if compiler_available() is None:
        return 0
    items = _spec_plants(specs)
    for item in items:
        compile_plant(plant_step_function(*item))
        if on_done:
            on_done(plant_key(*item))
    return len(items)


def _solve_unit_task(task: tuple) -> tuple[int, UnitResult]:
    """Worker side of :func:`parallel_units`: ``(index, robot, cfg, unit)`` → ``(index, result)``."""
    i, robot, cfg, unit = task
    return i, solve_unit(robot, cfg, unit)


def parallel_units(robot, cfg, jobs: int) -> UnitMapper | None:
    """A ``map_units`` for :func:`~tiago_ftc.synthesis.stage.synthesize` that solves the
    units in the pool's workers, each taking the next one as it is free (None with one job:
    then everything is solved here, as without it). Each unit is solved by the same code
    wherever it runs, so the designs are the same bits.

    This process does not solve any itself: the workers' fork server has imported cvxpy
    (:func:`~tiago_ftc.pipeline.runtime.warm_shared_pool` with ``synthesis``)."""
    if jobs <= 1:
        return None

    def map_units(units: list[DesignUnit]) -> list[UnitResult]:
        results: list[UnitResult | None] = [None] * len(units)

        def got(item: tuple[int, UnitResult]) -> None:
            results[item[0]] = item[1]

        order = sorted(range(len(units)), key=lambda i: -units[i].cost)  # longest first
        pool_map(_solve_unit_task, [(i, robot, cfg, units[i]) for i in order], jobs, got)
        return results

    return map_units
