"""What the console script decides before it imports the CLI: whether a command is a first
run, whose workers' fork server is best started at once.

The standard library and PyYAML only: this runs before typer, rich, pydantic or NumPy load.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["first_run", "start_workers_early", "start_for_a_first_run"]

#: ``tiago-ftc run``'s default experiment (``cli.run_cmd.DEFAULT_EXPERIMENT``), without
#: importing the config layer.
DEFAULT_EXPERIMENT = Path(__file__).resolve().parents[2] / "experiments" / "thesis.yaml"

#: ``run``'s options that take a value (the others are flags).
_VALUED = ("--out", "--jobs", "--duration", "--backend")


def first_run(out: Path, experiment: Path, *, sweep: bool = False) -> bool:
    """Whether ``out`` holds nothing of this experiment (or sweep) yet, judged by its ``name``
    alone, before anything heavy is imported; False for a file that cannot be read (the plan
    reports it)."""
    import glob

    import yaml

    try:
        name = yaml.safe_load(Path(experiment).read_text(encoding="utf-8")).get("name")
    except Exception:  # noqa: BLE001 — the plan reports a bad file with its key path
        return False
    if not isinstance(name, str) or not name:
        return False
    if sweep:
        return not any((Path(out) / "sweeps").glob(f"{glob.escape(name)}-*"))
    return not (Path(out) / name).exists()


def start_workers_early(out: Path, experiment: Path, *, sweep: bool = False) -> bool:
    """Start the workers' fork server now for a :func:`first_run`; returns whether it did.

    A first run simulates, so the server's imports are best spent on the second core while
    this process imports and plans; a folder that already holds results is usually a warm
    rerun with nothing to simulate, and the server is left to start later, only if needed
    (unconditionally it cost a warm `make run` 1.1 → 1.4 s). A first `run` also solves its
    designs in the workers, so its server imports cvxpy (a sweep's designs are usually
    stored).
    """
    if not first_run(out, experiment, sweep=sweep):
        return False
    from tiago_ftc.pipeline.forkserver import start_fork_server

    return start_fork_server(synthesis=not sweep)


def start_for_a_first_run(args: list[str]) -> bool:
    """Start the fork server now (with cvxpy, for the synthesis) when ``args`` (the command
    line after the program name) is a ``run`` that will simulate: a first run of its
    experiment in its results folder, with more than one job. Returns whether it started.

    This reads the command line as ``run`` does (experiment, ``--out``, ``--jobs``) without
    its parser, 0.4 s of imports earlier than ``run`` itself can. A misreading costs nothing
    but that head start: ``run`` decides again (:func:`start_workers_early`, idempotent), and
    a server nobody uses leaves with the command.
    """
    if not args or args[0] != "run" or "--help" in args:
        return False
    out, experiment, jobs = Path("results"), None, None
    rest, i = args[1:], 0
    while i < len(rest):
        a = rest[i]
        if a in _VALUED:
            value = rest[i + 1] if i + 1 < len(rest) else ""
            out = Path(value) if a == "--out" else out
            jobs = value if a == "--jobs" else jobs
            i += 2
            continue
        if a.startswith("--out="):
            out = Path(a.partition("=")[2])
        elif a.startswith("--jobs="):
            jobs = a.partition("=")[2]
        elif not a.startswith("-") and experiment is None:
            experiment = Path(a)
        i += 1
    try:
        n_jobs = int(jobs) if jobs is not None else (os.cpu_count() or 1)
    except ValueError:
        return False  # run refuses it
    return n_jobs > 1 and start_workers_early(out, experiment or DEFAULT_EXPERIMENT)
