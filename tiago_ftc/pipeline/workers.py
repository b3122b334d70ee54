"""Process-pool and Dask workers: one run, or one shard of a sweep, from typed task objects.

Tasks are pickled to the workers; their designs travel through the same payload they are stored
in (:meth:`~tiago_ftc.takagi_sugeno.model.TSModel.to_payload`), never as CasADi objects. Each
process builds a controller's compiled loop once and keeps it for the rest of its tasks; the
shared object itself comes from the compile cache.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.config.sweep import apply_parameters
from tiago_ftc.evaluate.metrics import estimation_error, mse_deg2, observer_error
from tiago_ftc.pipeline.compile_cache import select_compiler
from tiago_ftc.pipeline.run_store import write_run
from tiago_ftc.sim.closed_loop import ClosedLoop, LoopSpec, build_closed_loop
from tiago_ftc.sim.run import simulate

__all__ = ["pool_map", "RunTask", "ShardTask", "run_task", "run_shard", "build_loop"]

_LOOPS: dict[tuple[str, str], ClosedLoop] = {}


def build_loop(spec: LoopSpec, backend: str = "auto") -> ClosedLoop:
    """The loop of ``spec``, built once per process and backend."""
    key = (spec.key(), backend)
    if key not in _LOOPS:
        _LOOPS[key] = build_closed_loop(spec, compiler=select_compiler(backend))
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


def run_task(task: RunTask) -> dict:
    """Simulate and store one run; returns its summary (``simulate --json`` keys)."""
    loop = build_loop(task.spec, task.backend)
    res = simulate(
        loop,
        task.scenario,
        robot=task.spec.plant_robot,
        controller=task.spec.controller.name,
        seed=task.seed,
        duration=task.duration,
    )
    rec, csv, side = write_run(task.out, task.experiment, res, task.resolved)
    return rec.summary(str(csv), str(side), skipped=False)


@dataclass(frozen=True)
class ShardTask:
    """One shard of a sweep: runs × controllers on a base scenario."""

    shard: int
    runs: list[dict]  # {"run", "params", "noise_seed"}
    base: dict  # scenario as a dict, before the sampled parameters
    specs: list[LoopSpec]  # one per controller; the substeps are the base scenario's
    duration: float | None


def _metrics(res) -> dict:
    d = res.data
    e1 = estimation_error(d.f1.values, d.f1_hat.values)
    e2 = estimation_error(d.f2.values, d.f2_hat.values)
    nan = float("nan")
    return {
        "mse_theta1_deg2": mse_deg2(d.theta1, d.theta1_des),
        "mse_theta2_deg2": mse_deg2(d.theta2, d.theta2_des),
        "max_err_theta1_deg": float(np.max(np.abs(np.rad2deg(d.theta1 - d.theta1_des)))),
        "max_err_theta2_deg": float(np.max(np.abs(np.rad2deg(d.theta2 - d.theta2_des)))),
        "f1_mean_pct": nan if e1["mean_pct"] is None else e1["mean_pct"],
        "f2_mean_pct": nan if e2["mean_pct"] is None else e2["mean_pct"],
        "f1_peak_pct": nan if e1["peak_normalised_pct"] is None else e1["peak_normalised_pct"],
        "f2_peak_pct": nan if e2["peak_normalised_pct"] is None else e2["peak_normalised_pct"],
        "dtheta1_rms": observer_error(d.dtheta1, d.dtheta1_hat)["rms"],
        "diverged": bool(res.diverged),
    }


def run_shard(task: ShardTask) -> dict:
    """Simulate every run of a shard for every controller.

    Returns
    -------
    dict
        ``shard`` and ``rows`` (one dict per run × controller).
    """
    rows = []
    for r in task.runs:
        scen = ScenarioConfig.model_validate(
            apply_parameters(task.base, r["params"], r["noise_seed"], task.duration)
        )
        for spec in task.specs:
            if scen.hardware != spec.hardware:  # a sampled hardware dimension: another loop
                spec = dataclasses.replace(spec, hardware=scen.hardware)
            loop = build_loop(spec)
            t0 = time.perf_counter()
            res = simulate(loop, scen, robot=spec.plant_robot, controller=spec.controller.name)
            rows.append(
                {
                    "run": r["run"],
                    "controller": spec.controller.name,
                    **r["params"],
                    **_metrics(res),
                    "noise_seed": r["noise_seed"],
                    "wall_time_s": time.perf_counter() - t0,
                }
            )
    return {"shard": task.shard, "rows": rows}


def _ignore_sigint() -> None:
    """Pool-worker initializer: Ctrl-C is the parent's to handle (no worker tracebacks)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def pool_map(fn, tasks: list, jobs: int, on_result) -> None:
    """Run ``fn`` over ``tasks`` in a spawn process pool, calling ``on_result`` as each finishes.

    On Ctrl-C the pending tasks are cancelled and the workers terminated at once (finished
    results were already handed to ``on_result``, i.e. stored), then KeyboardInterrupt is
    re-raised for the CLI to report.
    """
    import multiprocessing as mp
    import signal
    import threading
    from concurrent.futures import ProcessPoolExecutor, as_completed

    # spawn: CasADi and BLAS state do not survive fork reliably.
    pool = ProcessPoolExecutor(
        max_workers=min(jobs, len(tasks)),
        mp_context=mp.get_context("spawn"),
        initializer=_ignore_sigint,
    )
    try:
        # The workers are spawned while the tasks are submitted. An ignored SIGINT survives
        # exec and CPython then installs no KeyboardInterrupt handler, so a Ctrl-C that reaches
        # a worker still booting (before its initializer ran) cannot print a traceback.
        main = threading.current_thread() is threading.main_thread()  # signals: main only
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
        try:
            futures = [pool.submit(fn, t) for t in tasks]
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)
        for f in as_completed(futures):
            on_result(f.result())
    except KeyboardInterrupt:
        # Stopping: a second Ctrl-C must not interrupt the shutdown (or the atexit hooks).
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        procs = list((getattr(pool, "_processes", None) or {}).values())
        # shutdown() drops its reference to the manager thread: keep one to join below
        manager = getattr(pool, "_executor_manager_thread", None)
        pool.shutdown(wait=False, cancel_futures=True)
        for p in procs:
            p.terminate()
        for p in procs:
            p.join(timeout=1.0)
        # Let the executor's manager thread notice the dead workers and close its wake-up pipe
        # now: left running, it races the interpreter's exit hook that writes to that pipe
        # (an "OSError: Bad file descriptor" traceback at exit).
        if manager is not None:
            manager.join(timeout=1.0)
        raise
    else:
        pool.shutdown(wait=True)
