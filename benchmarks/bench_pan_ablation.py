"""The pan fault estimate through the hardware chain, one element at a time.

    python benchmarks/bench_pan_ablation.py [--out results/bench/pan_ablation]

The two shipped scenarios with a pan torque (``time-varying-force``: Scenario II's force about
the base's x; ``leaning-person``: a recorded push) on the thesis head, with the hardware chain
of ``time-varying-force-hw`` taken apart: ideal, each element alone (4096-count encoders, one
sample of latency, the velocity register, the MX-64 servo with its inverse map and friction
feed-forward), the servo without feed-forward, the whole chain, and the whole chain without
the encoder or without the servo. ``complete-pio`` and ``complete-pio-lowpass`` (a 50 ms
low-pass on f̂) on each. Prints a Markdown table of the f̂1 / f̂2 mean errors (the report's
metric: relative error over the samples where |f| ≥ 10 % of its peak), the tracking MSE and
the RMS of f̂1 − f1, and writes it to ``OUT/pan_ablation.md``.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CONTROLLERS = ("complete-pio", "complete-pio-lowpass")
SCENARIOS = ("time-varying-force", "leaning-person")


def chains() -> dict[str, dict | None]:
    """The hardware sections compared, by name."""
    from tiago_ftc.config.names import load_scenario

    full = load_scenario("time-varying-force-hw").model_dump()["hardware"]
    servo_keys = ("actuator", "identified", "compensate_actuator", "friction_feedforward",
                  "friction_smoothing_velocity")  # fmt: skip
    servo = {k: full[k] for k in servo_keys}
    return {
        "ideal": None,
        "encoder only": {"encoder_counts_per_rev": 4096},
        "latency only": {"latency_samples": 1},
        "velocity register only": {"velocity": "register", "velocity_unit_rpm": 0.229},
        "servo only": servo,
        "servo, no friction feed-forward": servo | {"friction_feedforward": False},
        "whole chain": full,
        "whole chain, ideal encoder": full | {"encoder_counts_per_rev": None},
        "whole chain, no servo": {k: v for k, v in full.items() if k not in servo_keys},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "bench" / "pan_ablation")
    args = ap.parse_args()
    from tiago_ftc.config.loader import default_config_path, load_config
    from tiago_ftc.config.models import RobotConfig, SynthesisConfig
    from tiago_ftc.config.names import load_controller, load_scenario
    from tiago_ftc.config.scenario import ScenarioConfig
    from tiago_ftc.evaluate.metrics import trace_metrics
    from tiago_ftc.pipeline.batch import simulate_one
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    syn = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    with tempfile.TemporaryDirectory() as tmp:
        designs = ensure_synthesis(
            robot=robot, synthesis=syn, variants=["weighted-bryson"], out=Path(tmp)
        ).result
        lines = [
            "| scenario | hardware chain | controller | f̂1 / f̂2 mean error [%] | "
            "θ1 / θ2 MSE [deg²] | RMS f̂1 − f1 [N·m] |",
            "|---|---|---|---|---|---|",
        ]
        for base in SCENARIOS:
            for name, hw in chains().items():
                d = load_scenario(base).model_dump()
                d["hardware"] = hw
                d["substeps"] = 14 if hw and "actuator" in hw else 6  # the servo's stiff friction
                scen = ScenarioConfig.model_validate(d)
                for ctrl in CONTROLLERS:
                    res = simulate_one(
                        robot=robot, synthesis=syn, scenario=scen,
                        controller=load_controller(ctrl), designs=designs,
                    )  # fmt: skip
                    m, data = trace_metrics(res.data), res.data
                    rms = float(np.sqrt(((data.f1_hat - data.f1) ** 2).mean()))
                    lines.append(
                        f"| {base} | {name} | {ctrl} | {m['f1_mean_pct']:.1f} / "
                        f"{m['f2_mean_pct']:.1f} | {m['mse_theta1_deg2']:.3g} / "
                        f"{m['mse_theta2_deg2']:.3g} | {rms:.2e} |"
                    )
                    print(lines[-1], flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "pan_ablation.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
