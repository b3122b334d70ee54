"""``tiago-ftc config validate|schema|show``."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from tiago_ftc.cli.common import console, handle_errors, print_json
from tiago_ftc.config.loader import load_yaml, validate
from tiago_ftc.config.registry import KINDS, detect_kind
from tiago_ftc.errors import ConfigError

config_app = typer.Typer(
    help="Validate configs, print their JSON schema or the resolved values.", no_args_is_help=True
)


def _kind_option():
    return typer.Option(
        None, "--kind", help=f"Config kind ({', '.join(KINDS)}); guessed from the path if omitted."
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
def validate_cmd(path: Path, kind: str = _kind_option()) -> None:
    """Check a YAML config file; exit 2 with the key path of the first problem."""
    data = load_yaml(path)
    k = _kind(path, kind, data)
    validate(data, KINDS[k], file=str(path))
    console.print(f"{path}: valid {k} config")


@config_app.command("schema")
@handle_errors
def schema_cmd(kind: str = typer.Argument("robot", help=f"One of: {', '.join(KINDS)}.")) -> None:
    """Print the JSON schema of a config kind."""
    if kind not in KINDS:
        raise ConfigError(f"unknown config kind {kind!r}; expected one of {', '.join(KINDS)}")
    print_json(KINDS[kind].model_json_schema())


@config_app.command("show")
@handle_errors
def show_cmd(path: Path, kind: str = _kind_option()) -> None:
    """Print the resolved config (defaults filled in) as JSON."""
    data = load_yaml(path)
    k = _kind(path, kind, data)
    cfg = validate(data, KINDS[k], file=str(path))
    print_json(json.loads(cfg.model_dump_json()))
