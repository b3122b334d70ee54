"""The fork server the worker pools fork their workers from, startable before any heavy import.

A worker forked from a server that has already imported the numerics and the plotting starts
in milliseconds instead of 1.2 s of imports. This module imports nothing but the standard
library, so that ``run`` and ``sweep`` can start the server first thing: its imports then run
on the second core while the command itself imports, loads its configs and plans (≈ 1.4 s
with that core otherwise idle), instead of competing with the synthesis and the plant builds
for it afterwards.
"""

from __future__ import annotations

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
    "quietly",
    "quietly_starting_workers",
    "start_fork_server",
    "stop_fork_server",
]

#: Modules a forked worker finds imported (the fork server imports them once). The first
#: tunes the server's garbage collector (:func:`tune_gc`; its own imports then take 12 % less
#: CPU, 1.52 against 1.71 s), the last freezes what they created; the forks inherit both.
PRELOAD = [
    "tiago_ftc.pipeline.forkserver_gc",
    "tiago_ftc.pipeline.workers",
    "tiago_ftc.pipeline.evaluation",
    "tiago_ftc.pipeline.figures",
    "tiago_ftc.evaluate.plots",
    "tiago_ftc.pipeline.forkserver_freeze",
]

#: Collection thresholds (generations 0, 1, 2) of the project's own processes: the CLI, the
#: fork server and its workers (CPython's default is 700, 10, 10). Matplotlib's artists, cvxpy's
#: expression trees and the imports allocate millions of container objects, and with the
#: default a generation-0 pass ran every 700 of them: 0.85 s of the thesis batch's 8 s of
#: evaluation in one process, 0.3 s of its synthesis and imports (0.24 s and 0.05 s with
#: these). Garbage in cycles is still collected, in fewer, larger passes.
GC_THRESHOLDS = (20_000, 20, 20)


def tune_gc() -> None:
    """Set :data:`GC_THRESHOLDS` in this process (the CLI and the fork server, whose forks
    inherit them)."""
    gc.set_threshold(*GC_THRESHOLDS)


#: What a server started for a synthesis imports too, before :data:`PRELOAD`'s last module
#: (the freeze): the LMI modelling layer and its solver, 0.9 s a worker then need not pay.
SYNTHESIS_PRELOAD = ["cvxpy", "clarabel"]


def context(*, synthesis: bool = False):
    """The pools' start method: a fork server that has imported :data:`PRELOAD` (and
    :data:`SYNTHESIS_PRELOAD` with ``synthesis``, if it is started by this call), spawn where
    there is none."""
    if "forkserver" not in mp.get_all_start_methods():
        return mp.get_context("spawn")
    ctx = mp.get_context("forkserver")
    extra = SYNTHESIS_PRELOAD if synthesis else []
    ctx.set_forkserver_preload(PRELOAD[:-1] + extra + PRELOAD[-1:])
    return ctx


def quietly(submit: Callable):
    """``submit()`` with SIGINT ignored in this process: the processes it starts (workers, the
    fork server) inherit that, and a Ctrl-C while they boot prints no traceback from them.

    SIGINT is blocked meanwhile too, so that a Ctrl-C in that window is not lost to this
    process: Linux keeps a blocked signal pending even while it is ignored, and it raises
    KeyboardInterrupt here once the handler is back and the signal unblocked. (Lost, the
    command ran to its end, or a compiler it had started, killed by that Ctrl-C, failed
    seconds later.) ``submit`` must not unblock SIGINT itself: the resource tracker, which
    does around its own start, is started before (:func:`start_fork_server`).
    """
    main = threading.current_thread() is threading.main_thread()  # signals: main only
    if not main:
        return submit()
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        return submit()
    finally:
        signal.signal(signal.SIGINT, previous)
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)


def quietly_starting_workers(submit: Callable):
    """``submit()``, which may start pool workers: with SIGINT ignored here only where the
    workers are spawned (they inherit the ignored signal through exec). Forks of the fork
    server inherit the server's own ignored SIGINT, so this process keeps its Ctrl-C while
    the first submit waits for the server to finish its imports."""
    if context().get_start_method() == "forkserver":
        return submit()
    return quietly(submit)


def start_fork_server(*, synthesis: bool = False) -> bool:
    """Start the fork server now, in the background; False where the pools spawn instead.

    ``synthesis``: the command will solve LMIs in the workers, so the server imports cvxpy
    too (:data:`SYNTHESIS_PRELOAD`; a sweep, whose synthesis is usually stored, does not wait
    for those imports before its first fork).

    Idempotent (one server per process). SIGINT is ignored while it starts, so that it (and
    the resource tracker) inherit that and a Ctrl-C during its imports prints nothing. A
    server whose parent exits while it is still importing leaves as soon as its imports are
    done (it reads its parent's end of a pipe first thing).
    """
    if "forkserver" not in mp.get_all_start_methods():
        return False
    from multiprocessing import forkserver, resource_tracker

    # started outside quietly(): it unblocks SIGINT around its own start, which would drop a
    # Ctrl-C pending in quietly()'s window (its own start ignores SIGINT the same way)
    resource_tracker.ensure_running()
    context(synthesis=synthesis)  # sets the preload list, which the server reads as it starts
    # single-threaded BLAS in the server: a process forked from it has no BLAS threads to lose
    previous = os.environ.get("OPENBLAS_NUM_THREADS")
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    try:
        quietly(forkserver.ensure_running)
    finally:
        if previous is None:
            os.environ.pop("OPENBLAS_NUM_THREADS", None)
        else:
            os.environ["OPENBLAS_NUM_THREADS"] = previous
    return True


def stop_fork_server() -> None:
    """Stop this process's fork server now, if it runs (Ctrl-C: the command is leaving).

    SIGTERM ends it at once, even while it is still importing (it ignores only SIGINT), and
    the server is reaped here; a later pool would start a new one. Uses the stdlib server's
    private state, so it does nothing where that differs (Python versions without it).
    """
    from multiprocessing import forkserver

    server = getattr(forkserver, "_forkserver", None)
    pid = getattr(server, "_forkserver_pid", None)
    alive = getattr(server, "_forkserver_alive_fd", None)
    if server is None or pid is None:
        return
    with server._lock:
        try:
            os.kill(pid, signal.SIGTERM)
            os.waitpid(pid, 0)
        except (ProcessLookupError, ChildProcessError):
            pass
        if alive is not None:
            try:
                os.close(alive)
            except OSError:
                pass
        server._forkserver_pid = None
        server._forkserver_alive_fd = None
