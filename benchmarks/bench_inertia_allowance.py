"""What the inertia allowance buys, and what it costs: the thesis's synthesis against the
payload synthesis (the same, designed with 0.75 kg more inertia at COG2).

    python benchmarks/bench_inertia_allowance.py [--out results/bench/inertia_allowance]

The load scenarios on the MuJoCo plant (mass-on-top-body, offset-load-body, sliding-load,
heavy-load-fast) and the point-force scenarios they stand for (mass-on-top, look-around-fast)
on the thesis head, under ``complete`` and ``complete-pio`` designed each way. Prints a
Markdown table of the tracking MSE, the tilt's f̂ error (the report's metric) and the run's
verdict, and writes it to ``OUT/inertia_allowance.md`` with the synthesis times.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONTROLLERS = ("complete", "complete-pio")
SCENARIOS = ("mass-on-top", "mass-on-top-body", "offset-load-body", "sliding-load",
             "look-around-fast", "heavy-load-fast")  # fmt: skip
SYNTHESES = ("thesis", "payload")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "bench" / "inertia_allowance")
    args = ap.parse_args()
    from tiago_ftc.config.loader import default_config_path, load_config
    from tiago_ftc.config.models import RobotConfig, SynthesisConfig
    from tiago_ftc.config.names import load_controller, load_scenario
    from tiago_ftc.evaluate.metrics import trace_metrics
    from tiago_ftc.pipeline.batch import simulate_one
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
    from tiago_ftc.sim.limits import run_verdict

    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    lines = [
        "| scenario | controller | " + " | ".join(
            f"{s}: θ1 / θ2 MSE [deg²], f̂2 [%], verdict" for s in SYNTHESES
        ) + " |",
        "|---|---|" + "---|" * len(SYNTHESES),
    ]  # fmt: skip
    notes = []
    with tempfile.TemporaryDirectory() as tmp:
        designs, configs = {}, {}
        for name in SYNTHESES:
            configs[name] = load_config(default_config_path("synthesis", name), SynthesisConfig)
            t0 = time.perf_counter()
            designs[name] = ensure_synthesis(
                robot=robot, synthesis=configs[name], variants=["weighted-bryson"],
                out=Path(tmp) / name,
            ).result  # fmt: skip
            notes.append(f"synthesis {name}: {time.perf_counter() - t0:.1f} s")
            print(notes[-1], flush=True)
        for sc in SCENARIOS:
            scen = load_scenario(sc)
            for ctrl in CONTROLLERS:
                cells = []
                for name in SYNTHESES:
                    res = simulate_one(
                        robot=robot, synthesis=configs[name], scenario=scen,
                        controller=load_controller(ctrl), designs=designs[name],
                    )  # fmt: skip
                    m = trace_metrics(res.data)
                    cells.append(
                        f"{m['mse_theta1_deg2']:.3g} / {m['mse_theta2_deg2']:.3g}, "
                        f"{m['f2_mean_pct']:.2g}, {run_verdict(res.data, res.diverged)}"
                    )
                lines.append(f"| {sc} | {ctrl} | " + " | ".join(cells) + " |")
                print(lines[-1], flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "inertia_allowance.md").write_text("\n".join(lines + [""] + notes) + "\n")


if __name__ == "__main__":
    main()
