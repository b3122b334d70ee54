"""``tiago-ftc hardware run|emulate|probe``: the controller on a Dynamixel bus (docs/hardware.md)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer
from rich.table import Table

from tiago_ftc.cli.common import (
    console,
    handle_errors,
    load_robot_noted,
    print_json,
    print_table,
    report_console,
    synthesis_config,
)
from tiago_ftc.config.loader import default_config_path
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.errors import ConfigError

hardware_app = typer.Typer(
    help="Dynamixel Protocol 2.0 bus: run a controller on two MX-64s, emulate them, probe them.",
    no_args_is_help=True,
)

_BUS_HELP = "Bus YAML (default configs/bus/mx64_pantilt.yaml)."
_ROBOT_HELP = "Robot YAML or URDF (default configs/robot/tiago_head.yaml)."


def _robot(path: Path | None) -> RobotConfig:
    return load_robot_noted(path or default_config_path("robot", "tiago_head"))


@hardware_app.command("run")
@handle_errors
def run_cmd(
    port: str = typer.Option(..., "--port", help="Serial device: a USB adapter or a pty."),
    controller: str = typer.Option(..., "--controller", help="Controller name or path."),
    robot: Path = typer.Option(None, "--robot", help=_ROBOT_HELP),
    scenario: str = typer.Option(
        "mass-on-top", "--scenario", help="Scenario whose reference is tracked (name or path)."
    ),
    duration: float = typer.Option(
        None, "--duration", help="Run length, s (default the scenario's)."
    ),
    bus: Path = typer.Option(None, "--bus", help=_BUS_HELP),
    config: Path = typer.Option(None, "--config", help="Synthesis YAML (default as simulate)."),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    dry_run: bool = typer.Option(
        False, "--dry-run", help="Everything but Torque Enable: read, control, log."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Run a controller on the servos; writes OUT/hardware/<scenario>/<controller>/run.mcap.

    Exit codes: 0 done, 5 safety stop (rule, joint, value and sample named), 6 the bus or a
    servo did not answer at start-up, 130 Ctrl-C. Torque is off after every one of them.
    """
    from tiago_ftc.pipeline.hardware import run_hardware

    if duration is not None and duration <= 0:
        raise ConfigError(f"must be positive, got {duration}", key_path="--duration")
    rob = _robot(robot)
    res = run_hardware(
        port=port,
        robot=rob,
        synthesis=synthesis_config(config, rob),
        controller=load_controller(controller),
        scenario=load_scenario(scenario),
        bus_path=bus or default_config_path("bus", "mx64_pantilt"),
        out=out,
        duration=duration,
        dry_run=dry_run,
        on_start=lambda q0: console.print(
            f"running from {np.rad2deg(q0).round(1).tolist()} deg"
            f"{' (dry run: torque off)' if dry_run else ''}; Ctrl-C stops with the torque off"
        ),
    )
    t = Table(title=f"hardware run {controller} on {port}")
    for c in ("samples", "θ1 MSE [deg²]", "θ2 MSE [deg²]", "cycle p50 / p99 [ms]", "overruns"):
        t.add_column(c)
    c = res.cycle_ms
    cyc = "—" if c["p50"] is None else f"{c['p50']:.2f} / {c['p99']:.2f}"
    t.add_row(
        str(res.samples), f"{res.mse_deg2[0]:.4g}", f"{res.mse_deg2[1]:.4g}", cyc, str(res.overruns)
    )
    print_table(t)
    if res.stop is not None:
        console.print(res.stop.message(), soft_wrap=True)
    report_console().print(f"log: {res.files['mcap']}")
    if json_out:
        print_json(
            {
                "exit_code": res.exit_code,
                "samples": res.samples,
                "stop": None if res.stop is None else res.stop.__dict__,
                "mse_deg2": res.mse_deg2,
                "cycle_ms": res.cycle_ms,
                "overruns": res.overruns,
                "torque_off_s": res.torque_off_s,
                "torque_off_confirmed": res.torque_off_confirmed,
                "files": res.files,
            }
        )
    raise typer.Exit(res.exit_code)


@hardware_app.command("emulate")
@handle_errors
def emulate_cmd(
    link: Path = typer.Option(..., "--link", help="Symlink to create to the emulator's pty."),
    bus: Path = typer.Option(None, "--bus", help=_BUS_HELP),
    robot: Path = typer.Option(None, "--robot", help=_ROBOT_HELP),
    scenario: str = typer.Option(
        "mass-on-top-hw",
        "--scenario",
        help="Scenario of the head behind the servos: its fault and its hardware.actuator.",
    ),
    drop: float = typer.Option(0.0, "--drop", help="Probability of a lost reply."),
    corrupt: float = typer.Option(0.0, "--corrupt", help="Probability of a corrupt reply."),
    latency_ms: float = typer.Option(0.0, "--latency-ms", help="Added before each reply, ms."),
    silent_after: float = typer.Option(None, "--silent-after", help="No replies after, s."),
    hardware_error_at: float = typer.Option(
        None, "--hardware-error-at", help="The tilt servo reports an overload from, s."
    ),
    faults_from: float = typer.Option(
        None, "--faults-from", help="Drop and corrupt only from this time on, s (default: always)."
    ),
    duration: float = typer.Option(
        None, "--duration", help="Serve this long, s (default: until Ctrl-C)."
    ),
    seed: int = typer.Option(0, "--seed", help="Seed of the fault injection."),
    out: Path = typer.Option(None, "--out", help="Folder for the emulator's truth.csv."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """A Protocol 2.0 bus of two MX-64(2.0) with the head's physics behind it, on a pty."""
    from tiago_ftc.actuator.emulator import FaultInjection
    from tiago_ftc.pipeline.hardware import check_emulated, emulate

    for name, p in (("--drop", drop), ("--corrupt", corrupt)):
        if not 0.0 <= p <= 1.0:
            raise ConfigError(f"a probability in [0, 1], got {p}", key_path=name)
    faults = FaultInjection(
        drop=drop,
        corrupt=corrupt,
        latency_ms=latency_ms,
        silent_after=silent_after,
        hardware_error_at=hardware_error_at,
        faults_from=faults_from,
        seed=seed,
    )
    scen = load_scenario(scenario)
    check_emulated(scen)
    console.print(f"emulating on {link} (Ctrl-C stops)")
    counts = emulate(
        link=link,
        bus_path=bus or default_config_path("bus", "mx64_pantilt"),
        robot=_robot(robot),
        scenario=scen,
        faults=faults,
        out=out,
        duration=duration,
    )
    if json_out:
        print_json(counts)
    else:
        report_console().print(", ".join(f"{k} {v}" for k, v in counts.items()))
    if out is not None:
        console.print(f"written: {out / 'truth.csv'}, {out / 'registers.json'}")


@hardware_app.command("probe")
@handle_errors
def probe_cmd(
    port: str = typer.Option(..., "--port", help="Serial device."),
    bus: Path = typer.Option(None, "--bus", help=_BUS_HELP),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Torque off, read each servo's position: for zero offsets and directions."""
    from tiago_ftc.pipeline.hardware import probe

    rows = probe(port=port, bus_path=bus or default_config_path("bus", "mx64_pantilt"))
    if json_out:
        print_json({"joints": rows})
        return
    t = Table(title=f"positions on {port} (torque off)")
    for c in ("joint", "ID", "model", "counts", "angle [deg]"):
        t.add_column(c)
    for r in rows:
        t.add_row(r["joint"], str(r["id"]), str(r["model"]), str(r["counts"]), f"{r['deg']:.2f}")
    print_table(t)
