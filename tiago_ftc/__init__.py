"""tiago-ftc: fault-tolerant control of the TIAGo robot head.

Data flows one way: ``config`` → ``model`` (Newton–Euler dynamics) → ``takagi_sugeno`` →
``synthesis`` (verified LMI designs) → ``control`` (runtime blocks) → ``sim`` (compiled closed
loop) → ``evaluate`` / ``actuator`` → ``pipeline`` (stores, caches, orchestration) → ``cli``.
Only :mod:`tiago_ftc.pipeline`, :mod:`tiago_ftc.cli` and :mod:`tiago_ftc.io` touch the file
system (see ``docs/architecture.md``).
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
