"""``tiago-ftc actuator identify|bench`` (thesis ch. 8)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import typer
import yaml

from tiago_ftc.cli.common import console, handle_errors, print_json
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.errors import ConfigError

actuator_app = typer.Typer(
    help="Dynamixel MX-64 model: identification from CSV, test-bench simulation.",
    no_args_is_help=True,
)


@actuator_app.command("identify")
@handle_errors
def identify_cmd(
    data: Path = typer.Option(..., "--data", help="CSV with columns current_mA, torque_Nm."),
    onset: Path = typer.Option(
        None, "--onset", help="CSV with columns load_torque_Nm, onset_current_mA."
    ),
    joint: str = typer.Option(
        "tilt", "--joint", help="Disposition of the onset data: tilt (load-dependent) or pan."
    ),
    test: Path = typer.Option(
        None, "--test", help="Held-back CSV (current_mA, torque_Nm) to check the fit."
    ),
    degree: int = typer.Option(5, "--degree", help="Degree of the torque map."),
    base: Path = typer.Option(
        None, "--base", help="Actuator YAML the fit is merged into (default mx64)."
    ),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Fit the current→torque map (and the Coulomb map), check invertibility, write a config."""
    from tiago_ftc.actuator import identify as idf
    from tiago_ftc.actuator.plots import fig_coulomb_fit, fig_torque_fit
    from tiago_ftc.config.actuator import ActuatorConfig
    from tiago_ftc.io import atomic_write_text
    from tiago_ftc.pipeline.figures import save_figure

    if joint not in ("tilt", "pan"):
        raise ConfigError(f"expected tilt or pan, got {joint!r}", key_path="--joint")
    if degree < 1:
        raise ConfigError(f"must be at least 1, got {degree}", key_path="--degree")
    base_cfg = load_config(base or default_config_path("actuator", "mx64"), ActuatorConfig)
    samples = idf.read_samples(data, idf.TORQUE_COLUMNS)
    fit = idf.fit_torque_map(samples, degree, source=str(data))
    result = {"torque_map": fit.to_dict()}
    test_df = None
    if test is not None:
        test_df = idf.read_samples(test, idf.TORQUE_COLUMNS)
        r = test_df.torque_Nm.values - fit.evaluate(test_df.current_mA.values)
        result["test_set"] = {"samples": len(r), "rms_residual_Nm": float(np.sqrt(np.mean(r**2)))}
    coul = None
    if onset is not None:
        odf = idf.read_samples(onset, idf.ONSET_COLUMNS)
        coul = idf.fit_coulomb(odf, fit.coefficients, source=str(onset))
        result["coulomb_map"] = coul.to_dict() | {"joint": joint}
    try:
        cfg = idf.identified_config(base_cfg, fit, coul, joint)
    except ValueError as exc:  # pydantic: the fit does not cover the base's current range
        raise ConfigError(
            f"the fitted map is not valid over ±{base_cfg.current_limit_mA:.0f} mA: {exc}",
            file=str(data),
        ) from None
    d = Path(out) / "actuator"
    figs = [
        save_figure(
            fig_torque_fit(samples, fit.coefficients, fit.rms_residual_Nm, test_df),
            d / "fig8_4_torque_map",
        )[0]
    ]
    if coul is not None:
        figs.append(
            save_figure(
                fig_coulomb_fit(odf, fit.coefficients, coul.coefficients, joint),
                d / f"fig8_5_coulomb_{joint}",
            )[0]
        )
    cfg_path = d / "identified.yaml"
    atomic_write_text(
        cfg_path,
        f"# Identified from {data}"
        + (f" and {onset}" if onset else "")
        + "\n"
        + yaml.safe_dump(json.loads(cfg.model_dump_json()), sort_keys=False),
    )
    result |= {"config": str(cfg_path), "figures": [str(f) for f in figs]}
    console.print(
        f"torque map: degree {fit.degree}, RMS residual {fit.rms_residual_Nm:.4g} N·m, "
        f"invertible {fit.invertible} (min slope {fit.min_slope_Nm_per_mA:.3g} N·m/mA)"
    )
    if "test_set" in result:
        console.print(f"held-back test set: RMS {result['test_set']['rms_residual_Nm']:.4g} N·m")
    if coul is not None:
        console.print(
            f"Coulomb ({joint}): degree {coul.degree}, RMS {coul.rms_residual_Nm:.4g} N·m"
        )
    console.print(f"config: {cfg_path}")
    if json_out:
        print_json(result)


@actuator_app.command("bench")
@handle_errors
def bench_cmd(
    joint: str = typer.Option(..., "--joint", help="pan or tilt disposition."),
    compensation: bool = typer.Option(
        True, "--compensation/--no-compensation", help="Torque compensation (§8.3)."
    ),
    model: Path = typer.Option(
        None, "--model", help="Identified actuator YAML (default configs/actuator/mx64.yaml)."
    ),
    true: Path = typer.Option(
        None, "--true", help="Plant actuator YAML (default configs/actuator/mx64_true.yaml)."
    ),
    bench: Path = typer.Option(
        None, "--bench", help="Bench YAML (default configs/bench/pendulum.yaml)."
    ),
    duration: float = typer.Option(None, "--duration", help="s (default: the bench's)."),
    out: Path = typer.Option(Path("results"), "--out", help="Output folder."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """One servo with a pendulum tracking the bench reference under the head's PDC tuning."""
    from tiago_ftc.pipeline.actuator import run_bench

    res = run_bench(
        joint=joint,
        compensation=compensation,
        out=out,
        model=model,
        true=true,
        bench=bench,
        duration=duration,
    )
    m = res["metrics"]
    console.print(
        f"bench {joint} ({'with' if compensation else 'without'} compensation): "
        f"max |e| after {res['settle_time_s']:.0f} s = {m['max_abs_after_settle_deg']:.3f}°, "
        f"RMS {m['rms_after_settle_deg']:.3f}°, within ±{res['band_deg']}°: {m['within_band']}"
    )
    console.print(f"written: {res['csv']}, {res['figure']}")
    if json_out:
        print_json(res)
