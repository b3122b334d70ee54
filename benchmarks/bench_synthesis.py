"""Benchmark: synthesise every PDC variant and both observers from scratch (no cache).

Run with ``make bench``. Prints per-design status, γ, margin, pole range and solve time, and
the total wall time (target: ≤ 10 s on a 2-core machine).
"""

from __future__ import annotations

import time

from rich.console import Console

from tiago_ftc.cli.synthesize_cmd import synthesis_table
from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.synthesis.stage import design_summary, synthesize


def main() -> dict:
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    cfg = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    t0 = time.perf_counter()
    res = synthesize(robot, cfg)
    total = time.perf_counter() - t0
    s = design_summary(res)
    Console(width=220).print(synthesis_table(s | {"wall_time_s": total, "hash": "from scratch"}))
    return {"total_s": total, **s}


if __name__ == "__main__":
    main()
