"""Imported by the fork server alone (first of :data:`~tiago_ftc.pipeline.forkserver.PRELOAD`):
the server leaves with ``os._exit`` once told to stop, without the interpreter's teardown of the
numerics and plotting it imported.

That teardown takes ≈ 0.5 s (more on a loaded machine), and whatever waits for the command's
output waits for it too: the server holds the command's stderr, and starts it only once the
command itself has exited (when its end of the server's "alive" pipe closes) — so a Ctrl-C's
2 s budget paid it on top of the command's own exit. The server has nothing to flush or
remove (its workers exit on their own; the command owns the socket's folder).

Importing this module anywhere else does nothing: the exit hook is only installed when the
import comes from :func:`multiprocessing.forkserver.main`, as the preload list does.
"""

from __future__ import annotations

import atexit
import os
import sys

__all__ = ["in_fork_server"]


def in_fork_server() -> bool:
    """Whether this import runs inside ``multiprocessing.forkserver.main`` (its preloading)."""
    frame = sys._getframe(1)
    suffix = os.path.join("multiprocessing", "forkserver.py")
    while frame is not None:
        code = frame.f_code
        if code.co_name == "main" and code.co_filename.endswith(suffix):
            return True
        frame = frame.f_back
    return False


if in_fork_server():
    # the last hook registered runs first: nothing after it (module teardown included) runs
    atexit.register(os._exit, 0)
