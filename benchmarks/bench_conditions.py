"""The tightest verified strip per condition set, on the public robot heads.

    python benchmarks/bench_conditions.py [--heads tiago,nao] [--out results/bench/conditions]

For every head in ``configs/robot/heads`` (or the ones named), with the head's default synthesis
settings (``synthesis_for_robot``), the strip search of ``region: auto`` (the same bisection,
probe and NumPy re-check as ``synthesize``) is run on the model with integral states for each
condition set: ``quadratic`` (one common Lyapunov matrix) and ``nonquadratic`` (a fuzzy Lyapunov
matrix over the premise whose vertices differ most, the non-PDC law). The search starts at
β = 0.99 and goes down to 0.5 with a 0.005 bracket, so that it measures the edge itself rather than
stopping at a head's target. Also the thesis head with its own settings.

Prints a Markdown table (the one in docs/robots.md) and writes it with the raw search records to
``OUT/conditions.md`` and ``OUT/conditions.json``.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HEADS = ROOT / "configs" / "robot" / "heads"
SETS = ("quadratic", "nonquadratic")


def bench_head(path: Path) -> dict:
    """Both searches on one head's integral-state model."""
    from tiago_ftc.cli.common import synthesis_config
    from tiago_ftc.config.loader import load_robot
    from tiago_ftc.config.models import PDCVariant
    from tiago_ftc.synthesis.pdc import strip_probe
    from tiago_ftc.synthesis.regions import bisect_region
    from tiago_ftc.synthesis.stage import _ts_model
    from tiago_ftc.takagi_sugeno.augment import augment_pdc

    robot = load_robot(path)
    cfg = synthesis_config(None, robot)
    model = _ts_model(robot, cfg)
    aug = augment_pdc(model, cfg.psi_value, True, cfg.variant_integral_gain("weighted-bryson"))
    alpha = cfg.region.alpha
    row: dict = {"head": robot.name, "rules": len(model.names), "alpha": alpha}
    for conditions in SETS:
        probe = strip_probe(
            aug,
            cfg.weights,
            alpha,
            cfg.solver,
            model.names,
            PDCVariant(tuning="stable", conditions=conditions),
        )
        t = time.perf_counter()
        search = bisect_region(
            probe,
            design=f"pdc ({conditions})",
            parameter="beta",
            target=0.99,
            limit=0.5,
            tol=0.005,
            fixed={"alpha": alpha},
            loosest_first=bool(model.nonphysical_rules),
        )
        row[conditions] = {
            "chosen": search.chosen,
            "probes": len(search.steps),
            "wall_s": time.perf_counter() - t,
            "search": search.to_json(),
        }
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--heads", default="", help="comma-separated head names (default: all)")
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "bench" / "conditions")
    args = ap.parse_args()
    names = [h for h in args.heads.split(",") if h]
    paths = [ROOT / "configs" / "robot" / "tiago_head.yaml"] if not names else []
    paths += [p for p in sorted(HEADS.glob("*.yaml")) if not names or p.stem in names]
    rows = []
    for p in paths:
        rows.append(bench_head(p))
        r = rows[-1]
        got = ", ".join(f"{s}: β {r[s]['chosen']} in {r[s]['wall_s']:.0f} s" for s in SETS)
        print(f"{r['head']} ({r['rules']} rules): {got}", flush=True)
    lines = [
        "| head | rules | tightest β, quadratic | tightest β, nonquadratic | search wall [s] "
        "(quadratic / nonquadratic) |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        cells = []
        for s in SETS:
            c = r[s]["chosen"]
            cells.append("none" if c is None else f"{c:.4g}")
        walls = " / ".join(f"{r[s]['wall_s']:.0f}" for s in SETS)
        lines.append(f"| {r['head']} | {r['rules']} | {cells[0]} | {cells[1]} | {walls} |")
    table = "\n".join(lines)
    print(table)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "conditions.md").write_text(table + "\n")
    (args.out / "conditions.json").write_text(json.dumps(rows, indent=1, default=str))


if __name__ == "__main__":
    main()
