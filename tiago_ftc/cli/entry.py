"""The console script's entry point (``tiago-ftc``, ``python -m tiago_ftc.cli``).

It imports nothing heavy before it can take a Ctrl-C: the CLI's own imports (typer, rich,
pydantic, NumPy …) take about a second, and a Ctrl-C during them stops the command like one
later does — "stopping…", exit 130 — instead of printing the import machinery's traceback.
"""

from __future__ import annotations

import sys
from typing import NoReturn

__all__ = ["main", "leave", "stop_with_130", "STOPPING"]

STOPPING = "stopping… (finished runs and shards are kept; run again to resume)"


def main() -> None:
    """Import the CLI, then run it."""
    try:
        from tiago_ftc.pipeline.forkserver import stop_fork_server, tune_gc  # stdlib only

        tune_gc()  # before the imports, which it speeds up too
        from tiago_ftc.cli.early import start_for_a_first_run

        # a first `run`: the workers' server imports on the second core from now on, while
        # this process imports the CLI (0.4 s earlier than `run` itself could start it)
        start_for_a_first_run(sys.argv[1:])
        from tiago_ftc.cli.app import main as run_cli
    except BaseException as exc:
        if not _interrupted(exc):
            raise
        sys.stderr.write(STOPPING + "\n")
        if "stop_fork_server" in locals():
            stop_fork_server()  # it holds this command's stdout and stderr too
        stop_with_130()
    try:
        run_cli()
    except SystemExit as exc:
        leave(exc.code)
    leave(0)


def leave(code: object) -> NoReturn:
    """End the process as ``sys.exit(code)`` would, without the interpreter's teardown.

    A command's work is done and its files are written: what remains of a normal exit is
    freeing every object of the heap (CasADi functions, pandas frames, matplotlib's caches),
    0.3–0.5 s after a cold `run` (measured; the command's own last line is printed before).
    The exit handlers still run (logging, multiprocessing's), non-daemon threads are waited
    for as at a normal exit, and the standard streams are flushed; then ``os._exit``.
    """
    import atexit
    import os
    import threading

    if code is None:
        status = 0
    elif isinstance(code, int):
        status = code
    else:  # sys.exit("message") prints the message and exits 1
        sys.stderr.write(f"{code}\n")
        status = 1
    for t in threading.enumerate():
        if t is not threading.current_thread() and not t.daemon:
            t.join()
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a reader that left (`| head`), a closed stream
            pass
    os._exit(status)


def stop_with_130() -> None:
    """Leave with exit status 130 after a Ctrl-C this process has handled.

    CPython ends a process by SIGINT (status −2 to a parent) when a KeyboardInterrupt ended
    code run from a string — the ``exec`` of generated source that dataclasses, namedtuples
    and pydantic do while modules load — even if that interrupt was caught afterwards, as
    the CLI's was. Its flag for that is cleared first where it is reachable (CPython ≤ 3.11
    exports it; elsewhere the process ends by SIGINT, which a shell reports as 130 too).
    """
    try:
        import ctypes

        ctypes.c_int.in_dll(ctypes.pythonapi, "_Py_UnhandledKeyboardInterrupt").value = 0
    except (ValueError, AttributeError, OSError):
        pass
    raise SystemExit(130) from None


def _interrupted(exc: BaseException | None) -> bool:
    """Whether a Ctrl-C is behind ``exc``: import machinery wraps it at times (a class body's
    ``__set_name__`` turns it into a RuntimeError whose cause it is)."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False
