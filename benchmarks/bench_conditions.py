"""The tightest verified strip per condition set, on the public robot heads.

    python benchmarks/bench_conditions.py [--heads tiago,nao] [--out results/bench/conditions]

For every head in ``configs/robot/heads`` (or the ones named), with the head's default synthesis
settings (``synthesis_for_robot``), the strip search of ``region: auto`` (the same bisection,
probe and NumPy re-check as ``synthesize``) is run on the model with integral states for each
condition set and model form: ``quadratic/standard`` (one common Lyapunov matrix, the thesis's),
``nonquadratic/standard`` (a fuzzy Lyapunov matrix over the premise whose vertices differ most,
the non-PDC law), ``quadratic/descriptor`` (one common Lyapunov matrix on the descriptor form
``E(z) ξ⁺ = A(z) ξ + B u``, its double sums relaxed as Tuan et al. 2001) and
``nonquadratic/descriptor`` (a fuzzy Lyapunov matrix over the mass matrix's premises on the
descriptor form, the non-PDC law; its strip a triple sum). The search starts at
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
#: (condition set, model form) pairs, in the table's order.
SETS = (
    ("quadratic", "standard"),
    ("nonquadratic", "standard"),
    ("quadratic", "descriptor"),
    ("nonquadratic", "descriptor"),
)


def _label(conditions: str, form: str) -> str:
    return f"{conditions}/{form}"


def bench_head(path: Path, sets=SETS) -> dict:
    """The searches of ``sets`` on one head's integral-state model."""
    from tiago_ftc.cli.common import synthesis_config
    from tiago_ftc.config.loader import load_robot
    from tiago_ftc.config.models import PDCVariant
    from tiago_ftc.synthesis.pdc import strip_probe
    from tiago_ftc.synthesis.regions import bisect_region
    from tiago_ftc.synthesis.stage import _descriptor_model, _ts_model
    from tiago_ftc.takagi_sugeno.augment import augment_descriptor, augment_pdc

    robot = load_robot(path)
    cfg = synthesis_config(None, robot)
    model = _ts_model(robot, cfg)
    gain = cfg.variant_integral_gain("weighted-bryson")
    dm = _descriptor_model(robot, cfg)
    alpha = cfg.region.alpha
    row: dict = {
        "head": robot.name,
        "rules": len(model.names),
        "descriptor_rules": dm.n_rules,
        "alpha": alpha,
    }
    for conditions, form in sets:
        if form == "standard":
            aug, names = augment_pdc(model, cfg.psi_value, True, gain), model.names
        else:
            aug, names = augment_descriptor(dm, cfg.psi_value, True, gain), dm.names
        probe = strip_probe(
            aug,
            cfg.weights,
            alpha,
            cfg.solver,
            names,
            PDCVariant(tuning="stable", conditions=conditions, ts_form=form),
        )
        t = time.perf_counter()
        search = bisect_region(
            probe,
            design=f"pdc ({conditions}, {form})",
            parameter="beta",
            target=0.99,
            limit=0.5,
            tol=0.005,
            fixed={"alpha": alpha},
            loosest_first=bool(model.nonphysical_rules),
        )
        row[_label(conditions, form)] = {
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
    ap.add_argument(
        "--sets", default="", help="comma-separated CONDITIONS/FORM (default: all four)"
    )
    args = ap.parse_args()
    sets = [tuple(x.split("/")) for x in args.sets.split(",") if x] or list(SETS)
    labels = [_label(*x) for x in sets]
    names = [h for h in args.heads.split(",") if h]
    paths = [ROOT / "configs" / "robot" / "tiago_head.yaml"] if not names else []
    paths += [p for p in sorted(HEADS.glob("*.yaml")) if not names or p.stem in names]
    rows = []
    for p in paths:
        rows.append(bench_head(p, sets))
        r = rows[-1]
        got = ", ".join(f"{s}: β {r[s]['chosen']} in {r[s]['wall_s']:.0f} s" for s in labels)
        print(f"{r['head']} ({r['rules']} rules): {got}", flush=True)
    lines = [
        "| head | rules (standard / descriptor) | "
        + " | ".join(f"tightest β, {s}" for s in labels)
        + " | search wall [s] ("
        + " / ".join(labels)
        + ") |",
        "|---|---|" + "---|" * len(labels) + "---|",
    ]
    for r in rows:
        cells = []
        for s in labels:
            c = r[s]["chosen"]
            cells.append("none" if c is None else f"{c:.4g}")
        walls = " / ".join(f"{r[s]['wall_s']:.0f}" for s in labels)
        lines.append(
            f"| {r['head']} | {r['rules']} / {r['descriptor_rules']} | "
            + " | ".join(cells)
            + f" | {walls} |"
        )
    table = "\n".join(lines)
    print(table)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "conditions.md").write_text(table + "\n")
    (args.out / "conditions.json").write_text(json.dumps(rows, indent=1, default=str))


if __name__ == "__main__":
    main()
