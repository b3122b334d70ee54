"""The console script's entry point (``tiago-ftc``, ``python -m tiago_ftc.cli``).

It imports nothing heavy before it can take a Ctrl-C: the CLI's own imports (typer, rich,
pydantic, NumPy …) take about a second, and a Ctrl-C during them stops the command like one
later does — "stopping…", exit 130 — instead of printing the import machinery's traceback.
"""

from __future__ import annotations

import sys

__all__ = ["main", "stop_with_130", "STOPPING"]

STOPPING = "stopping… (finished runs and shards are kept; run again to resume)"


def main() -> None:
    """Import the CLI, then run it."""
    try:
        from tiago_ftc.pipeline.runtime import tune_gc

        tune_gc()  # before the imports, which allocate millions of objects
        from tiago_ftc.cli.app import main as run_cli
    except BaseException as exc:
        if not _interrupted(exc):
            raise
        sys.stderr.write(STOPPING + "\n")
        stop_with_130()
    run_cli()


def stop_with_130() -> None:
    """Leave with exit status 130 after a Ctrl-C this process has handled (a shell reports
    130 too where CPython ends the process by SIGINT instead)."""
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
