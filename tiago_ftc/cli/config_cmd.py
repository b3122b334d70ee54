"""``tiago-ftc config validate|schema|show``."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from tiago_ftc.cli.common import console, handle_errors, load_robot_noted, print_json
from tiago_ftc.config.loader import load_config, load_yaml, validate
from tiago_ftc.config.registry import KINDS, detect_kind
from tiago_ftc.errors import ConfigError

config_app = typer.Typer(
    help="Validate configs, print their JSON schema or the resolved values.", no_args_is_help=True
)


def _kind_option():
    return typer.Option(
        None,
        "--kind",
        help=f"Config kind ({', '.join(KINDS)}); detected from the keys (else the folder) if omitted.",
    )


def _kind(path: Path, kind: str | None, data: dict) -> str:
    k = kind or detect_kind(path, data)
    if k not in KINDS:
        raise ConfigError(
            f"unknown config kind {k!r}; expected one of {', '.join(KINDS)}", file=str(path)
        )
    return k


@config_app.command("validate")
@handle_errors
def validate_cmd(
    path: Path,
    kind: str = _kind_option(),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Check a config file (YAML, or a robot URDF); exit 2 with the key path of the first problem.

    An experiment or sweep is checked as ``run`` / ``sweep`` would plan it, writing nothing:
    every file it names, each reference against the robot's limits, the servo's sub-steps.
    """
    cfg, k = _load_any(path, kind)
    extra, info = "", {}
    if k == "robot" and cfg.source:
        extra = f" (from {cfg.source})"
    if k == "experiment":
        from tiago_ftc.pipeline.batch import plan_batch  # the numerics, only for this kind

        plan = plan_batch(path, Path("results"))
        n_scen = len({s.name for s, _ in plan.pairs})
        info = {"runs": len(plan.pairs), "scenarios": n_scen}
        extra = f" ({len(plan.pairs)} runs over {n_scen} scenarios, every file it names checked)"
    if k == "sweep":
        from tiago_ftc.pipeline.sweep import plan_sweep

        plan = plan_sweep(path, Path("results"))
        info = {"runs": len(plan.runs), "controllers": len(plan.controllers)}
        extra = (
            f" ({len(plan.runs)} draws × {len(plan.controllers)} controllers, every file it "
            "names checked)"
        )
    console.print(f"{path}: valid {k} config{extra}")
    if json_out:
        print_json({"file": str(path), "kind": k, "valid": True, **info})


@config_app.command("schema")
@handle_errors
def schema_cmd(
    kind: str = typer.Argument("robot", help=f"One of: {', '.join(KINDS)}."),
    json_out: bool = typer.Option(True, "--json", help="JSON on stdout (always)."),
) -> None:
    """Print the JSON schema of a config kind."""
    if kind not in KINDS:
        raise ConfigError(f"unknown config kind {kind!r}; expected one of {', '.join(KINDS)}")
    print_json(KINDS[kind].model_json_schema())


@config_app.command("show")
@handle_errors
def show_cmd(
    path: Path,
    kind: str = _kind_option(),
    json_out: bool = typer.Option(True, "--json", help="JSON on stdout (always)."),
) -> None:
    """Print the resolved config (defaults filled in; a URDF robot resolved) as JSON."""
    cfg, _ = _load_any(path, kind)
    print_json(json.loads(cfg.model_dump_json()))


def _load_any(path: Path, kind: str | None):
    """(validated config, kind); robots go through the robot loader (URDF aware)."""
    if Path(path).suffix.lower() == ".urdf":
        return load_robot_noted(path), "robot"
    data = load_yaml(path)
    k = _kind(path, kind, data)
    if k == "robot":
        return load_robot_noted(path), k
    if k == "scenario":  # a fault table is read and checked with its scenario
        return load_config(path, KINDS[k]), k
    return validate(data, KINDS[k], file=str(path)), k
