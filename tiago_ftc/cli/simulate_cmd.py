"""``tiago-ftc simulate``: closed-loop runs of a scenario for one or all controllers."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from tiago_ftc.cli.common import (
    BACKEND_HELP,
    TRACE_FORMAT_HELP,
    check_backend,
    check_trace_format,
    console,
    handle_errors,
    limit_flags_text,
    load_robot_noted,
    print_json,
    print_table,
    synthesis_config,
)
from tiago_ftc.config.experiment import ADHOC_EXPERIMENT
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.names import load_controller, load_scenario, scenario_path
from tiago_ftc.errors import ConfigError

__all__ = ["simulate"]


def _fitted(scen, fraction: float):
    """``scen`` with its reference fitted to ``fraction`` of the limits, under its own name."""
    from pydantic import ValidationError

    from tiago_ftc.config.scenario import ScenarioConfig

    d = scen.model_dump()
    d["reference"]["fit_to_limits"] = fraction
    d["name"] = f"{scen.name}-fit{fraction:g}"
    try:
        return ScenarioConfig.model_validate(d)
    except ValidationError:
        raise ConfigError(
            f"must be in (0, 1], got {fraction:g}", key_path="--fit-to-limits"
        ) from None


#: ``--plant`` values that name an engine (``plant.engine``), not a robot file.
ENGINES = ("mujoco", "casadi")


def _on_engine(scen, engine: str):
    """``scen`` on another plant engine, under the name ``<scenario>-<engine>``; a scenario the
    engine cannot run (a payload on the compiled plant) is refused by its own check."""
    from pydantic import ValidationError

    from tiago_ftc.config.scenario import ScenarioConfig

    if scen.plant.engine == engine:
        return scen
    d = scen.model_dump()
    d["plant"] = {"engine": engine}
    d["name"] = f"{scen.name}-{engine}"
    try:
        return ScenarioConfig.model_validate(d)
    except ValidationError as exc:
        msg = "; ".join(e["msg"].removeprefix("Value error, ") for e in exc.errors())
        raise ConfigError(msg, key_path="--plant") from None


# Over 100 lines on purpose: its options (one typer parameter per flag); the body is a few checks,
# one simulate_runs call and the table.
@handle_errors
def simulate(
    scenario: str = typer.Option(
        ..., "--scenario", help="Scenario name or path to a scenario YAML."
    ),
    controller: str = typer.Option(
        "all", "--controller", help="Controller name, path, or 'all' (the scenario's list)."
    ),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    duration: float = typer.Option(None, "--duration", help="Override the scenario duration, s."),
    seed: int = typer.Option(0, "--seed", help="Seed of the measurement noise."),
    fit_to_limits: float = typer.Option(
        None,
        "--fit-to-limits",
        help="Scale the reference to this fraction (0–1] of the robot's position and velocity "
        "limits (the scenario's reference.fit_to_limits; runs named <scenario>-fit<fraction>).",
    ),
    config: Path = typer.Option(
        None,
        "--config",
        help="Synthesis YAML (default: the thesis's on the thesis head, derived from the robot on any other).",
    ),
    robot: Path = typer.Option(
        None,
        "--robot",
        help="Robot YAML or URDF the controller is designed on (default configs/robot/tiago_head.yaml).",
    ),
    plant: Path = typer.Option(
        None,
        "--plant",
        help="mujoco or casadi: the plant engine (runs named <scenario>-<engine>); else a robot "
        "YAML or URDF to simulate instead (structural mismatch; runs named <ctrl>@<plant>).",
    ),
    backend: str = typer.Option("auto", "--backend", help=BACKEND_HELP),
    trace_format: str = typer.Option(
        "parquet", "--trace-format", help=TRACE_FORMAT_HELP, show_default=False
    ),
    experiment: str = typer.Option(
        ADHOC_EXPERIMENT, "--experiment", help="Experiment the runs are stored under."
    ),
    replace: bool = typer.Option(
        False, "--replace", help="Overwrite a stored run of the same name made from other inputs."
    ),
    mcap: bool = typer.Option(
        False,
        "--mcap",
        help="Also write each run as <trace>.mcap (ROS 2 messages, docs/hardware.md).",
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Simulate the closed loop; writes DIR/<experiment>/runs/<scenario>/<controller>.parquet (or .csv) + .json."""
    from tiago_ftc.pipeline.batch import simulate_runs
    from tiago_ftc.sim.run import check_reference, divergence_error

    if duration is not None and duration <= 0:
        raise ConfigError(f"must be positive, got {duration}", key_path="--duration")
    check_backend(backend)
    check_trace_format(trace_format)
    scen = load_scenario(scenario)
    if fit_to_limits is not None:
        scen = _fitted(scen, fit_to_limits)
    names = scen.controllers if controller == "all" else [controller]
    ctrls = [load_controller(n) for n in names]
    rob = load_robot_noted(robot or default_config_path("robot", "tiago_head"))
    syn = synthesis_config(config, rob)
    if plant is not None and str(plant) in ENGINES:
        scen, plant = _on_engine(scen, str(plant)), None
    plant_cfg = None if plant is None else load_config(plant, RobotConfig)
    # A reference beyond the simulated robot's limits: exit 2 naming the scenario file.
    check_reference(scen, plant_cfg or rob, syn.ts, duration, file=str(scenario_path(scenario)))
    res = simulate_runs(
        scenario=scen,
        controllers=ctrls,
        robot=rob,
        synthesis=syn,
        out=out,
        experiment=experiment,
        seed=seed,
        duration=duration,
        backend=backend,
        trace_format=trace_format,
        replace=replace,
        plant=plant_cfg,
    )
    diverged = divergence_error(res)
    runs = res["runs"]
    if mcap:
        from tiago_ftc.pipeline.mcap_log import trace_to_mcap
        from tiago_ftc.pipeline.run_store import read_trace

        joints = [j.name for j in (plant_cfg or rob).joints]
        for r in runs:
            r["mcap"] = str(
                trace_to_mcap(
                    read_trace(Path(r["csv"])), Path(r["csv"]).with_suffix(".mcap"), joints
                )
            )
    t = Table(title=f"scenario {scen.name}")
    for c in (
        "controller",
        "θ1 MSE [deg²]",
        "θ2 MSE [deg²]",
        "verdict",
        "limits",
        "steps",
        "sim wall [ms]",
        "csv",
    ):
        t.add_column(escape(c), no_wrap=True)  # "[s]" is a unit, not rich markup
    for r in runs:
        t.add_row(
            r["controller"],
            f"{r['mse_deg2'][0]:.4g}",
            f"{r['mse_deg2'][1]:.4g}",
            str(r.get("verdict")),
            limit_flags_text(r.get("limits")),
            str(r["steps"]),
            f"{1e3 * r['wall_time_s']:.1f}",
            r["csv"],
        )
    print_table(t)
    for r in runs:
        for ld in r.get("loads") or []:
            if ld["left_at"] is not None:
                console.print(
                    f"{r['controller']}: load {ld['load']} ({ld['attach']}, {ld['mass_kg']:g} kg) "
                    f"left the head at {ld['left_at']:.2f} s (put on at {ld['t_on']:g} s)"
                )
    if json_out:
        print_json(res)
    if diverged is not None:
        diverged.json_printed = json_out  # the summary above already says what diverged
        raise diverged
