"""Shared CLI plumbing: error → exit code mapping, JSON output, rich console on stderr."""

from __future__ import annotations

import functools
import json
import os
import re
import sys
import tempfile
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer
from rich.console import Console
from rich.markup import escape
from rich.measure import Measurement
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table
from rich.text import Text

from tiago_ftc.cli.entry import STOPPING, stop_with_130
from tiago_ftc.errors import ConfigError, TiagoFtcError
from tiago_ftc.io import to_jsonable

if TYPE_CHECKING:
    from tiago_ftc.config.models import RobotConfig, SynthesisConfig

__all__ = [
    "console",
    "handle_errors",
    "print_json",
    "print_table",
    "check_writable",
    "limit_flags_text",
    "phase_bars",
]

#: Progress, messages and errors go to stderr; so does everything with ``--json``, whose stdout
#: is the one JSON object.
console = Console(stderr=True, highlight=False, width=None if sys.stderr.isatty() else 220)
#: A command's result tables go to stdout (``tiago-ftc model > m.txt`` keeps them), unless
#: the command prints JSON there.
results = Console(highlight=False, width=None if sys.stdout.isatty() else 220)
_JSON_MODE = False


def report_console() -> Console:
    """Where a command's result (its tables) is printed: stdout, or stderr with ``--json``."""
    return console if _JSON_MODE else results


def print_table(table: Table, out: Console | None = None) -> None:
    """Print ``table`` on ``out`` (default: the CLI's console), never cutting a value.

    Where the terminal is narrower than the table's longest words need, rich would shorten
    names with "…" and drop whole columns; each row is then printed as a block instead, its
    first cell as a heading and every other one as ``column: value`` on a line of its own.
    """
    out = report_console() if out is None else out
    # measured without the terminal's bound (Measurement.get clamps to it)
    if Measurement.get(out, out.options.update_width(10**6), table).minimum <= out.width:
        out.print(table)
        return
    if table.title:
        out.print(Text.from_markup(str(table.title), style="bold"))
    columns = [(_plain(c.header), [_plain(v) for v in c.cells]) for c in table.columns]
    for r in range(table.row_count):
        (name, first), rest = columns[0], columns[1:]
        out.print(Text(f"{name}: {first[r]}", style="bold"), soft_wrap=True)
        for header, cells in rest:
            out.print(Text(f"  {header}: {cells[r]}"), soft_wrap=True)


def _plain(value: Any) -> str:
    """A table cell or header as plain text (markup resolved; escaped brackets kept)."""
    if isinstance(value, Text):
        return value.plain
    if isinstance(value, str):
        return Text.from_markup(value).plain
    return str(value)


def print_json(obj: Any) -> None:
    """Print one JSON object on stdout."""
    sys.stdout.write(json.dumps(to_jsonable(obj), indent=2) + "\n")
    sys.stdout.flush()


_PARAMETER = re.compile(r"^[a-z][a-z_-]*$")


def _message(exc: TiagoFtcError) -> str:
    """The error as the user should read it: a library parameter name becomes its CLI flag.

    The library names the keyword argument that was wrong (``experiment``, ``scheduler`` …);
    only here is that mapped to the option the user typed (``--experiment``).
    """
    if isinstance(exc, ConfigError) and exc.file is None and exc.key_path:
        if _PARAMETER.match(exc.key_path):
            return f"--{exc.key_path.replace('_', '-')}: {exc.detail}"
    return str(exc)


#: Folders the commands write below ``--out`` whatever the experiment (synthesis store, ad-hoc
#: runs, actuator results), checked before any work.
OUTPUT_FOLDERS = ("synthesis", "adhoc", "actuator")


def check_writable(out: Path) -> None:
    """``--out`` must be a writable folder (or creatable in one) before any work (exit 2)."""
    p = Path(out)
    if p.exists() and not p.is_dir():
        raise ConfigError(f"{p} exists and is not a folder", key_path="out")
    for sub in OUTPUT_FOLDERS:  # a file where a folder of the results belongs
        if (p / sub).exists() and not (p / sub).is_dir():
            raise ConfigError(
                f"{p / sub} is a file where the results' {sub}/ folder belongs; move it away",
                key_path="out",
            )
    probe = p
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir():
        raise ConfigError(f"{p} cannot be created: {probe} is a file", key_path="out")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise ConfigError(f"{p} is not writable (no write permission on {probe})", key_path="out")
    # Permission bits are not the whole story (root, read-only or virtual file systems such as
    # /proc): create and remove a file where the folder would be made.
    try:
        with tempfile.TemporaryFile(dir=probe):
            pass
    except OSError as exc:
        raise ConfigError(
            f"{p} is not writable: cannot create a file in {probe} ({exc.strerror or exc})",
            key_path="out",
        ) from None


#: ``--backend`` values (tiago_ftc.pipeline.compile_cache.BACKENDS, without importing CasADi).
TRACE_FORMAT_HELP = "parquet (the default: full precision, units in the schema) | csv (%.9g)."
BACKEND_HELP = "auto | compiled (generated C) | hybrid (VM + C plant) | vm (CasADi VM)."


def limit_flags_text(limits: dict | None) -> str:
    """A run's limit flags for a table: ``ok``, or what it left (``position (beyond 2°),
    velocity``); ``—`` without a record."""
    if not limits:
        return "—"
    names = (
        ("position_violated", "position"),
        ("velocity_exceeded", "velocity"),
        ("torque_saturated", "torque saturated"),
        ("ts_box_left", "TS box"),
    )
    left = [label for key, label in names if limits.get(key)]
    return ", ".join(left) if left else "ok"


def check_backend(backend: str) -> None:
    """Refuse an unknown ``--backend`` (exit 2)."""
    from tiago_ftc.pipeline.compile_cache import BACKENDS

    if backend not in BACKENDS:
        raise ConfigError(
            f"unknown backend {backend!r}; valid: {', '.join(BACKENDS)}", key_path="--backend"
        )


def check_trace_format(fmt: str) -> None:
    """Refuse an unknown ``--trace-format`` (exit 2)."""
    from tiago_ftc.pipeline.run_store import check_trace_format as check

    check(fmt)


#: Keys every ``--json`` error object has (null when they do not apply; docs/architecture.md).
ERROR_KEYS = ("file", "key_path", "group", "problem", "suggestion")


def _error_fields(exc: TiagoFtcError | None) -> dict:
    """Where an error is (file, key path, problem, constraint group) and what relaxes it:
    every key of :data:`ERROR_KEYS`, null where it does not apply."""
    out = {k: getattr(exc, k, None) or None for k in ERROR_KEYS}
    if getattr(exc, "failing_group", None):
        out["failing_group"] = exc.failing_group
    return out


def usage_error_object(message: str) -> dict:
    """The ``--json`` form of a command-line usage error (unknown option, missing or
    malformed value): exit code 2, like a bad config."""
    return {"error": message, "exit_code": 2, "kind": "UsageError"} | _error_fields(None)


def _error_object(exc: TiagoFtcError) -> dict:
    """The ``--json`` form of an error: what went wrong, the exit code, where."""
    out = {"error": _message(exc), "exit_code": exc.exit_code, "kind": type(exc).__name__}
    out |= _error_fields(exc)
    failures = getattr(exc, "failures", None)
    if failures:  # SynthesisFailures: each design's problem, group and remedy, machine-readable
        out["failures"] = [
            {"error": str(f), "kind": type(f).__name__} | _error_fields(f) for f in failures
        ]
    detail = getattr(exc, "detail", None)
    if isinstance(detail, dict):  # DivergenceError: the summary of what ran
        out["detail"] = detail
    return out


def handle_errors(fn: Callable) -> Callable:
    """Turn project errors into one message on stderr and their exit code (docs/architecture.md)."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        global _JSON_MODE
        _JSON_MODE = bool(kwargs.get("json_out"))
        try:
            out = kwargs.get("out")
            if isinstance(out, Path | str):  # before any work (docs/performance.md)
                check_writable(Path(out))
            return fn(*args, **kwargs)
        except typer.Exit:
            raise
        except TiagoFtcError as exc:  # DivergenceError included: exit 4, the one mapping
            # escape: key paths such as joints[1] or link[head_2_link] are not rich markup
            console.print(
                f"[bold red]error:[/] {escape(_message(exc))}", markup=True, soft_wrap=True
            )
            if kwargs.get("json_out") and not getattr(exc, "json_printed", False):
                print_json(_error_object(exc))
            raise typer.Exit(exc.exit_code) from None
        except KeyboardInterrupt:
            console.print(STOPPING)
            stop_with_130()
        except Exception as exc:  # unexpected: exit 1, traceback only on request
            console.print(
                f"[bold red]internal error:[/] {type(exc).__name__}: {exc}", soft_wrap=True
            )
            if kwargs.get("json_out"):
                print_json(
                    {
                        "error": f"internal error: {type(exc).__name__}: {exc}",
                        "exit_code": 1,
                        "kind": type(exc).__name__,
                    }
                )
            if os.environ.get("TIAGO_FTC_DEBUG"):
                traceback.print_exc()
            else:
                console.print("(set TIAGO_FTC_DEBUG=1 for the traceback)")
            raise typer.Exit(1) from None

    return wrapper


def progress() -> Progress:
    """The progress display of ``run`` and ``sweep``: one bar per phase, its count and time."""
    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
    )


def phase_bars(prog, synthesis, compile_, work) -> tuple[Callable, Callable]:
    """Progress callbacks of the synthesis → compile → runs phases of ``run`` and ``sweep``.

    Returns ``(on_phase, on_compiled)``: ``on_phase(name, total)`` finishes the previous bar and
    starts the next (``"synthesis"``, ``"compile"`` with the number of libraries, then the runs or
    shards); ``on_compiled(key)`` advances the compile bar.
    """

    def on_phase(name: str, total: int) -> None:
        if name == "synthesis":
            prog.start_task(synthesis)
        elif name == "compile":
            prog.update(synthesis, completed=1)
            prog.stop_task(synthesis)
            prog.update(compile_, total=total)
            prog.start_task(compile_)
        else:
            prog.update(compile_, completed=prog.tasks[compile_].total)
            prog.stop_task(compile_)
            prog.start_task(work)

    def on_compiled(_key: str) -> None:
        prog.update(compile_, advance=1)

    return on_phase, on_compiled


def synthesis_config(path: Path | None, robot: RobotConfig) -> SynthesisConfig:
    """The synthesis config a command uses: the file given, else the thesis's on the thesis
    robot and :func:`~tiago_ftc.synthesis.defaults.synthesis_for_robot` on any other."""
    from tiago_ftc.config.loader import default_config_path, load_config
    from tiago_ftc.config.models import SynthesisConfig
    from tiago_ftc.synthesis.defaults import THESIS_ROBOT, synthesis_for_robot

    if path is not None:
        return load_config(path, SynthesisConfig)
    thesis = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    return thesis if robot.name == THESIS_ROBOT else synthesis_for_robot(robot, thesis)


def load_robot_noted(path: Path) -> RobotConfig:
    """The robot of ``path``, each value its URDF's loader chose in place of the file's said on
    stderr (a placeholder velocity limit, a continuous joint's range)."""
    from tiago_ftc.config.loader import load_robot

    notes: list[str] = []
    robot = load_robot(path, notes=notes)
    for note in notes:
        console.print(f"note: {escape(note)}", soft_wrap=True)
    return robot
