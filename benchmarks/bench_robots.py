"""Synthesis on public robot heads with default settings, and the mass-on-top test on each.

    python benchmarks/bench_robots.py [--heads tiago,nao] [--out results/bench/robots]

For every head in ``configs/robot/heads`` (or the ones named), through the CLI exactly as a user
runs it, with no config edit:

1. ``tiago-ftc model --robot HEAD --json``: premises and rules of the standard and descriptor
   forms;
2. ``tiago-ftc synthesize --robot HEAD --variant all --json`` into a fresh folder: exit code,
   the synthesis stage's own time (``summary.json``'s ``timings_s.total``) and the command's
   wall time, the sample time, the automatic regions chosen (strip β of the integral and no-integral
   models, PI-observer disk radius);
3. when it verified, ``tiago-ftc simulate --robot HEAD --controller complete-pio`` on the
   thesis's mass-on-top scenario with its reference fitted to 80 % of the head's limits
   (``reference.fit_to_limits: 0.8``): the tracking MSE per joint and whether every limit held.

Prints a Markdown table (the one in docs/robots.md) and writes it with the raw numbers to
``OUT/robots.md`` and ``OUT/robots.json``. The machine's speed drifts: each row carries the time
of a fixed pure-Python loop measured just before its synthesis.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
HEADS = ROOT / "configs" / "robot" / "heads"
CLI = [sys.executable, "-m", "tiago_ftc.cli"]


def _probe() -> float:
    """Seconds of a fixed 10-million-addition loop: this machine's speed right now."""
    t = time.perf_counter()
    s = 0
    for i in range(10_000_000):
        s += i
    return time.perf_counter() - t


def _cli(args: list[str], env: dict) -> tuple[int, dict | None, float]:
    """Run the CLI; (exit code, its JSON or None, wall s)."""
    t = time.perf_counter()
    p = subprocess.run([*CLI, *args], capture_output=True, text=True, env=env, cwd=ROOT)
    wall = time.perf_counter() - t
    try:
        out = json.loads(p.stdout) if p.stdout.strip() else None
    except json.JSONDecodeError:
        out = None
    return p.returncode, out, wall


def bench_head(head: str, out: Path, env: dict) -> dict:
    robot = HEADS / f"{head}.yaml"
    row: dict = {"head": head}
    _, model, _ = _cli(["model", "--robot", str(robot), "--json"], env)
    row["rules_standard"] = model["forms"]["standard"]["rules"]
    row["rules_descriptor"] = model["forms"]["descriptor"]["rules"]
    row["nonphysical_vertices"] = len(model["nonphysical_rules"])
    row["probe_s"] = _probe()
    folder = out / head
    shutil.rmtree(folder, ignore_errors=True)  # a fresh folder: nothing stored is reused
    rc, syn, wall = _cli(
        ["synthesize", "--robot", str(robot), "--variant", "all", "--out", str(folder), "--json"],
        env,
    )
    row |= {"synthesize_exit": rc, "synthesis_wall_s": wall}
    if rc != 0 or syn is None:
        summary = next(folder.glob("synthesis/*/summary.json"), None)
        row["failures"] = json.loads(summary.read_text())["failures"] if summary else syn
        return row
    summary = json.loads(next(folder.glob("synthesis/*/summary.json")).read_text())
    row["stage_s"] = summary["timings_s"]["total"]
    row["ts_ms"] = 1e3 * summary["resolved_config"]["synthesis"]["ts"]
    regions = syn.get("regions", {})
    row["beta_integral"] = regions.get("weighted-bryson", {}).get("chosen")
    row["beta_no_integral"] = regions.get("no-integral", {}).get("chosen")
    row["pio_r"] = regions.get("pio", {}).get("chosen")
    row["probes"] = sum(len(r["steps"]) for r in regions.values())
    scenario = yaml.safe_load((ROOT / "configs" / "scenarios" / "mass-on-top.yaml").read_text())
    scenario["name"] = "mass-on-top-fitted"
    scenario["reference"]["fit_to_limits"] = 0.8
    path = folder / "mass-on-top-fitted.yaml"
    path.write_text(yaml.safe_dump(scenario))
    rc, sim, _ = _cli(
        [
            "simulate",
            "--robot",
            str(robot),
            "--scenario",
            str(path),
            "--controller",
            "complete-pio",
            "--out",
            str(folder),
            "--json",
        ],
        env,
    )
    row["simulate_exit"] = rc
    if sim is not None and sim.get("runs"):
        run = sim["runs"][0]
        row["mse_deg2"] = run["mse_deg2"]
        row["limits_ok"] = run["limits_ok"]
        row["diverged"] = run["diverged"]
    return row


def table(rows: list[dict]) -> str:
    head = (
        "| head | rules (standard / descriptor) | Ts [ms] | synthesize | strip β (integral / none) "
        "| PIO disk r | synthesis stage [s] | synthesize wall [s] | probe [s] | "
        "complete-pio MSE θ1 / θ2 [deg²] | limits held |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n"
    )
    lines = []
    for r in rows:
        ok = r["synthesize_exit"] == 0

        def f(v, fmt="{:.3f}"):
            return "—" if v is None else fmt.format(v)

        mse = r.get("mse_deg2")
        lines.append(
            f"| {r['head']} | {r['rules_standard']} / {r['rules_descriptor']} | "
            f"{f(r.get('ts_ms'), '{:g}')} | "
            f"{'verified' if ok else 'exit ' + str(r['synthesize_exit'])} | "
            f"{f(r.get('beta_integral'))} / {f(r.get('beta_no_integral'))} | "
            f"{f(r.get('pio_r'))} | {f(r.get('stage_s'), '{:.1f}')} | "
            f"{r['synthesis_wall_s']:.0f} | "
            f"{r['probe_s']:.2f} | "
            f"{'—' if mse is None else f'{mse[0]:.3g} / {mse[1]:.3g}'} | "
            f"{'—' if mse is None else ('yes' if r.get('limits_ok') else 'no')} |"
        )
    return head + "\n".join(lines) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--heads", default=None, help="comma-separated head names (default: all)")
    p.add_argument("--out", default=str(ROOT / "results" / "bench" / "robots"))
    a = p.parse_args()
    heads = a.heads.split(",") if a.heads else sorted(h.stem for h in HEADS.glob("*.yaml"))
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k != "TIAGO_FTC_SYNTHESIS_CACHE"}
    rows = []
    for h in heads:
        rows.append(bench_head(h, out, env))
        print(json.dumps(rows[-1]), flush=True)
    md = table(rows)
    (out / "robots.md").write_text(md)
    (out / "robots.json").write_text(json.dumps(rows, indent=2))
    print(md)


if __name__ == "__main__":
    main()
