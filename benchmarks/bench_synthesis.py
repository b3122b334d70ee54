"""Benchmark: synthesise every PDC variant and both observers from scratch (no cache).

Run with ``make bench``. Prints per-design status, γ, margin, pole range and solve time, and
the total wall time (target: ≤ 10 s on a 2-core machine).
"""

from __future__ import annotations

import time

from rich.console import Console
from rich.table import Table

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
    t = Table(title=f"synthesis from scratch: {total:.2f} s wall")
    for c in (
        "design",
        "status",
        "verified",
        "γ",
        "min margin",
        "pole Re range / max |λ-σ|",
        "solve [s]",
        "wall [s]",
    ):
        t.add_column(c)
    for name, d in s["controllers"].items():
        g = "—" if d["gamma"] is None else f"{d['gamma']:.4g}"
        lo, hi = d["pole_real_range"]
        t.add_row(
            name,
            d["status"],
            str(d["verified"]),
            g,
            f"{d['min_margin']:.3e}",
            f"[{lo:.4f}, {hi:.4f}]",
            f"{d['solve_time_s']:.3f}",
            f"{s['timings_s'][f'pdc:{name}']:.3f}",
        )
    for name, d in s["observers"].items():
        extra = f", ‖TR̄‖ = {d['decoupling_residual']:.1e}" if "decoupling_residual" in d else ""
        t.add_row(
            name,
            d["status"],
            str(d["verified"]),
            "—",
            f"{d['min_margin']:.3e}",
            f"{d['max_distance_from_centre']:.4f} < r = {d['region']['r']}{extra}",
            f"{d['solve_time_s']:.3f}",
            f"{s['timings_s'][name]:.3f}",
        )
    Console(width=150).print(t)
    return {"total_s": total, **s}


if __name__ == "__main__":
    main()
