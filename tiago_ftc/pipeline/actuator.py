"""The bench stage's disk side: load its configs, design and run the bench, save CSV + figure."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from tiago_ftc.actuator.bench import bench_geometry, bench_metrics, design_bench_pdc, simulate_bench
from tiago_ftc.actuator.plots import fig_bench
from tiago_ftc.config.actuator import ActuatorConfig, BenchConfig
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import SynthesisConfig
from tiago_ftc.errors import ConfigError
from tiago_ftc.io import atomic_write
from tiago_ftc.pipeline.figures import save_figure

__all__ = ["run_bench"]


def run_bench(
    *,
    joint: str,
    compensation: bool,
    out: Path,
    model: Path | None = None,
    true: Path | None = None,
    bench: Path | None = None,
    synthesis: Path | None = None,
    duration: float | None = None,
) -> dict:
    """Design the bench PDC, simulate the bench, store ``bench_<joint>_<comp>.csv`` and Fig 8.7.

    Parameters
    ----------
    joint : {"pan", "tilt"}
        Disposition of the servo (the tilt one lifts the pendulum against gravity).
    compensation : bool
        Torque compensation of §8.3 (friction and the current-to-torque map).
    out : Path
        Results folder; files go to ``out/actuator/``.
    model, true, bench, synthesis : Path, optional
        Identified actuator, plant actuator, bench and synthesis YAML (defaults: the shipped
        ``mx64``, ``mx64_true``, ``bench/pendulum`` and ``synthesis/thesis``).
    duration : float, optional
        Override of the bench's duration, s.

    Returns
    -------
    dict
        Paths, metrics and the design's gains, poles and certificate.

    Raises
    ------
    ConfigError
        Unknown joint, a non-positive duration or an invalid config.
    """
    if joint not in ("pan", "tilt"):
        raise ConfigError(f"expected pan or tilt, got {joint!r}", key_path="joint")
    if duration is not None and duration <= 0:
        raise ConfigError(f"must be positive, got {duration}", key_path="duration")
    model_cfg = load_config(model or default_config_path("actuator", "mx64"), ActuatorConfig)
    true_cfg = load_config(true or default_config_path("actuator", "mx64_true"), ActuatorConfig)
    syn = load_config(synthesis or default_config_path("synthesis", "thesis"), SynthesisConfig)
    bench_cfg = load_config(bench or default_config_path("bench", "pendulum"), BenchConfig)
    if duration is not None:
        bench_cfg = bench_cfg.model_copy(update={"duration": duration})
    _, J_model = bench_geometry(bench_cfg, model_cfg)
    design = design_bench_pdc(inertia=J_model, ts=bench_cfg.ts, synthesis=syn)
    df = simulate_bench(true_cfg, model_cfg, bench_cfg, design, joint, compensation)
    m = bench_metrics(df, bench_cfg)
    d = Path(out) / "actuator"
    tag = f"{joint}_{'comp' if compensation else 'nocomp'}"
    csv = d / f"bench_{tag}.csv"
    atomic_write(csv, lambda p: df.to_csv(p, index=False, float_format="%.9g", lineterminator="\n"))
    runs = {("with" if compensation else "without") + " compensation": df}
    other = d / f"bench_{joint}_{'nocomp' if compensation else 'comp'}.csv"
    if other.is_file():
        runs[("without" if compensation else "with") + " compensation"] = pd.read_csv(other)
    fig = save_figure(fig_bench(runs, joint, bench_cfg.band_deg), d / f"fig8_7_bench_{joint}")[0]
    poles = design.poles
    return {
        "joint": joint,
        "compensation": compensation,
        "csv": str(csv),
        "figure": str(fig),
        "metrics": m,
        "settle_time_s": bench_cfg.settle_time,
        "band_deg": bench_cfg.band_deg,
        "pdc": {
            "K": design.K.ravel().tolist(),
            "max_pole_modulus": float(np.abs(poles).max()),
            "pole_real_range": [float(poles.real.min()), float(poles.real.max())],
            "min_margin": design.min_margin,
            "verified": design.verified,
            "status": design.pdc.info.status,
            "attempts": design.pdc.info.attempts,
            "integral_gain": design.pdc.integral_gain,
            "psi": design.psi,
        },
    }
