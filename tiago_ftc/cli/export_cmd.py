"""``tiago-ftc export``: a verified controller as dependency-free C (docs/deploy.md)."""

from __future__ import annotations

from pathlib import Path

import typer

from tiago_ftc.cli.common import (
    console,
    handle_errors,
    load_robot_noted,
    print_json,
    synthesis_config,
)
from tiago_ftc.config.loader import default_config_path
from tiago_ftc.config.names import load_controller

__all__ = ["export"]


@handle_errors
def export(
    controller: str = typer.Option(..., "--controller", help="Controller name or YAML path."),
    robot: Path = typer.Option(
        None, "--robot", help="Robot YAML or URDF (default configs/robot/tiago_head.yaml)."
    ),
    config: Path = typer.Option(
        None,
        "--config",
        help="Synthesis YAML (default: the thesis's on the thesis head, derived from the robot on any other).",
    ),
    results: Path = typer.Option(
        Path("results"), "--results", help="Results folder holding the verified synthesis."
    ),
    out: Path = typer.Option(..., "--out", help="Folder the C project is written to."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Write the controller as C99 (header, generated code, wrapper, examples, Makefile, params)."""
    from tiago_ftc.pipeline.export import export_controller

    ctrl = load_controller(controller)
    rob = load_robot_noted(robot or default_config_path("robot", "tiago_head"))
    syn = synthesis_config(config, rob)
    res = export_controller(controller=ctrl, robot=rob, synthesis=syn, results=results, out=out)
    console.print(
        f"exported {res['controller']} (design {res['design_hash']}, {res['n_state']} states, "
        f"{res['n_rules']} rules) to {res['directory']}; build with: make -C {res['directory']}"
    )
    if json_out:
        print_json(res)
