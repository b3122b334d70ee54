"""The ``tiago-ftc`` typer application: one thin command per stage."""

from __future__ import annotations

import typer

from tiago_ftc.cli.actuator_cmd import actuator_app
from tiago_ftc.cli.config_cmd import config_app
from tiago_ftc.cli.export_cmd import export
from tiago_ftc.cli.hardware_cmd import hardware_app
from tiago_ftc.cli.look_cmd import compare, plot
from tiago_ftc.cli.model_cmd import model
from tiago_ftc.cli.run_cmd import evaluate_cmd, run
from tiago_ftc.cli.simulate_cmd import simulate
from tiago_ftc.cli.sweep_cmd import sweep
from tiago_ftc.cli.synthesize_cmd import synthesize

app = typer.Typer(
    name="tiago-ftc",
    help="Fault-tolerant control of the TIAGo head: model → synthesize → simulate → evaluate.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        from tiago_ftc import __version__

        typer.echo(f"tiago-ftc {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Fault-tolerant control of the TIAGo head: model → synthesize → simulate → evaluate."""


app.command("model")(model)
app.command("synthesize")(synthesize)
app.command("simulate")(simulate)
app.command("evaluate")(evaluate_cmd)
app.command("run")(run)
app.command("sweep")(sweep)
app.command("export")(export)
app.command("plot")(plot)
app.command("compare")(compare)
app.add_typer(config_app, name="config")
app.add_typer(actuator_app, name="actuator")
app.add_typer(hardware_app, name="hardware")


def main() -> None:
    """Console-script entry point.

    With ``--json`` a usage error (unknown option, missing or malformed value) is also given on
    stdout as a JSON error object, exit code 2, like every other error.
    """
    import sys

    if "--json" not in sys.argv[1:]:
        app()
        return
    from tiago_ftc.cli.common import print_json, usage_error_object

    try:
        rv = app(standalone_mode=False)
    except typer.Abort:
        sys.stderr.write("Aborted!\n")
        sys.exit(1)
    except Exception as exc:
        # click's exceptions, by their public interface: typer ships its own copy of click
        # in some versions and uses the installed one in others
        if not (hasattr(exc, "show") and hasattr(exc, "exit_code")):
            raise
        exc.show()
        if any(c.__name__ == "UsageError" for c in type(exc).__mro__):
            print_json(usage_error_object(exc.format_message()))
        sys.exit(exc.exit_code)
    sys.exit(rv if isinstance(rv, int) else 0)
