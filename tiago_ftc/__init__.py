"""tiago-ftc: fault-tolerant control of the TIAGo robot head.

Data flows one way: ``model`` (Newton–Euler dynamics) → ``ts`` (Takagi–Sugeno model) →
``synthesis`` (verified LMI designs) → ``control`` / ``sim`` (compiled closed loop) →
``evaluate``. Only :mod:`tiago_ftc.cli` touches the file system.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
