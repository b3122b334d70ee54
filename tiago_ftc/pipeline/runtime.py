"""The processes a command runs in: worker pool, fork server, garbage-collector settings.

A command with several parallel phases (synthesis units, compile, runs, figures) opens one
:func:`shared_pool`; every :func:`pool_map` inside it uses the same workers, which keep what
they built (compiled loops) from one phase to the next. The workers are forks of a fork server
(``multiprocessing``'s ``forkserver`` start method) that has imported the numerics and the
plotting once, so a worker starts in milliseconds; where there is no fork server they are
spawned. Never a fork of the command's own process: its CasADi and BLAS state do not survive
a fork reliably.

Ctrl-C belongs to the command: the server and the workers ignore SIGINT, and on Ctrl-C the
pending tasks are cancelled and the workers terminated before KeyboardInterrupt reaches the
CLI.
"""

from __future__ import annotations

import contextlib
import gc
import multiprocessing as mp
import os
import signal
import threading
from collections.abc import Callable

__all__ = [
    "GC_THRESHOLDS",
    "PRELOAD",
    "SYNTHESIS_PRELOAD",
    "tune_gc",
    "context",
    "start_fork_server",
    "shared_pool",
    "warm_shared_pool",
    "pool_map",
]

#: Modules a forked worker finds imported (the fork server imports them once).
PRELOAD = [
    "tiago_ftc.pipeline.workers",
    "tiago_ftc.pipeline.evaluation",
    "tiago_ftc.pipeline.figures",
    "tiago_ftc.evaluate.plots",
]

#: What a server started for a synthesis imports too: the LMI modelling layer and its solver.
SYNTHESIS_PRELOAD = ["cvxpy", "clarabel"]

#: Collection thresholds (generations 0, 1, 2) of the CLI and its workers (CPython's default
#: is 700, 10, 10). Matplotlib's artists, cvxpy's expression trees and the imports allocate
#: millions of container objects; larger, rarer passes still collect every cycle.
GC_THRESHOLDS = (20_000, 20, 20)


def tune_gc() -> None:
    """Set :data:`GC_THRESHOLDS` in this process."""
    gc.set_threshold(*GC_THRESHOLDS)


def context(*, synthesis: bool = False):
    """The pools' start method: a fork server that imports :data:`PRELOAD` (and
    :data:`SYNTHESIS_PRELOAD` with ``synthesis``, if the server is started after this call);
    spawn where there is no fork server."""
    if "forkserver" not in mp.get_all_start_methods():
        return mp.get_context("spawn")
    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(PRELOAD + (SYNTHESIS_PRELOAD if synthesis else []))
    return ctx


def _quietly(submit: Callable):
    """``submit()`` with SIGINT ignored (and blocked) in this process, so that the processes
    it starts inherit the ignored signal and a Ctrl-C while they boot prints no traceback from
    them. A Ctrl-C in that window stays pending (blocked) and is raised here afterwards."""
    if threading.current_thread() is not threading.main_thread():  # signals: main only
        return submit()
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        return submit()
    finally:
        signal.signal(signal.SIGINT, previous)
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)


def start_fork_server(*, synthesis: bool = False) -> bool:
    """Start the fork server now, in the background; False where the pools spawn instead.

    Idempotent. ``synthesis``: the server also imports cvxpy and Clarabel, for the designs
    solved in the workers. It starts with SIGINT ignored and single-threaded OpenBLAS, which
    its forks inherit (a fork has no BLAS threads to lose).
    """
    if "forkserver" not in mp.get_all_start_methods():
        return False
    from multiprocessing import forkserver, resource_tracker

    # started outside _quietly(): it unblocks SIGINT around its own start
    resource_tracker.ensure_running()
    context(synthesis=synthesis)  # the preload list, read by the server as it starts
    previous = os.environ.get("OPENBLAS_NUM_THREADS")
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    try:
        _quietly(forkserver.ensure_running)
    finally:
        if previous is None:
            os.environ.pop("OPENBLAS_NUM_THREADS", None)
        else:
            os.environ["OPENBLAS_NUM_THREADS"] = previous
    return True


def _init_worker(env: dict[str, str] | None = None) -> None:
    """Pool-worker initializer: Ctrl-C is the parent's to handle; the parent's environment as
    it was when the pool started (a fork inherits the server's, which may be older); the
    project's GC settings, with what the worker inherited frozen out of the collector's walk."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if env is not None:
        os.environ.clear()
        os.environ.update(env)
    tune_gc()
    gc.freeze()


#: The pool of :func:`shared_pool`, while one is open (this process only).
_SHARED: dict = {}


def _new_pool(workers: int, submit: Callable):
    """A process pool (forks of the fork server where there is one) and ``submit(pool)``'s
    result; the first tasks start the workers, quietly where they are spawned."""
    from concurrent.futures import ProcessPoolExecutor

    start_fork_server()
    pool = ProcessPoolExecutor(
        max_workers=workers,
        mp_context=context(),
        initializer=_init_worker,
        initargs=(dict(os.environ),),
    )
    return pool, _starting_workers(lambda: submit(pool))


def _starting_workers(submit: Callable):
    """``submit()``, which may start workers: quietly (:func:`_quietly`) where they are
    spawned; forks of the fork server inherit its ignored SIGINT, so this process keeps its
    Ctrl-C while the first submit waits for the server's imports."""
    if context().get_start_method() == "forkserver":
        return submit()
    return _quietly(submit)


def _terminate(pool, interrupted: bool = True) -> None:
    """Stop a pool now (Ctrl-C, or an error): pending tasks cancelled, this process's worker
    processes terminated, then the pool shut down (its manager thread sees the workers gone).

    During the termination a second Ctrl-C must not stop it: SIGINT is ignored. After a
    Ctrl-C it stays ignored (the command is ending); after an error the handler is put back,
    so that a library caller (a test runner, a notebook) keeps its Ctrl-C.
    """
    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    try:
        for p in mp.active_children():
            p.terminate()
        for p in mp.active_children():
            p.join(timeout=1.0)
        pool.shutdown(wait=True, cancel_futures=True)
    finally:
        if main and not interrupted:
            signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def shared_pool(jobs: int):
    """Inside the block, every :func:`pool_map` uses one pool of ``jobs`` workers.

    The pool starts with the first :func:`pool_map` that needs it, so a block with nothing to
    do in parallel starts none. With ``jobs`` ≤ 1 nothing changes.
    """
    if jobs <= 1 or "jobs" in _SHARED:
        yield
        return
    _SHARED["jobs"] = jobs
    try:
        yield
    except BaseException as exc:
        pool = _SHARED.get("pool")
        _SHARED.clear()
        if pool is not None:
            _terminate(pool, interrupted=isinstance(exc, KeyboardInterrupt))
        raise
    else:
        pool = _SHARED.get("pool")
        _SHARED.clear()
        if pool is not None:
            pool.shutdown(wait=True)


def warm_shared_pool(*, synthesis: bool = False) -> bool:
    """Start the open :func:`shared_pool`'s fork server now, so that its imports run on the
    other core while this process solves or compiles (``synthesis``: with cvxpy, for designs
    solved in the workers). Returns whether it started anything."""
    if "jobs" not in _SHARED or "pool" in _SHARED:
        return False
    return start_fork_server(synthesis=synthesis)


def pool_map(fn, tasks: list, jobs: int, on_result, meanwhile: Callable | None = None) -> None:
    """Run ``fn`` over ``tasks`` in a process pool, calling ``on_result`` as each finishes.

    The pool of an open :func:`shared_pool` is used when there is one; else a pool of
    ``min(jobs, len(tasks))`` workers is started for this call. ``meanwhile()``, if given, runs
    in this process once ``tasks`` are submitted and returns more tasks for ``fn``.

    On Ctrl-C the pending tasks are cancelled and the workers terminated at once (finished
    results were already handed to ``on_result``), then KeyboardInterrupt is re-raised.
    """
    from concurrent.futures import as_completed

    def submit_all(pool, items):
        return _starting_workers(lambda: [pool.submit(fn, t) for t in items])

    shared = pool = _SHARED.get("pool")
    try:
        if shared is not None:
            futures = submit_all(shared, tasks)
        elif "jobs" in _SHARED:  # the first parallel phase of a shared_pool block
            pool, futures = _new_pool(_SHARED["jobs"], lambda p: [p.submit(fn, t) for t in tasks])
            shared = _SHARED["pool"] = pool
        else:
            pool, futures = _new_pool(
                min(jobs, len(tasks)), lambda p: [p.submit(fn, t) for t in tasks]
            )
        if meanwhile is not None:
            futures += submit_all(shared if shared is not None else pool, meanwhile())
        for f in as_completed(futures):
            on_result(f.result())
    except KeyboardInterrupt:
        if shared is not None:
            _SHARED.clear()
        if pool is not None:  # None: interrupted before the pool existed
            _terminate(pool)
        raise
    else:
        if shared is None:
            pool.shutdown(wait=True)
