"""``hardware run`` over the bus emulator beside ``simulate`` of the matching ``*-hw`` scenario.

    python benchmarks/bench_hardware.py [--duration 60] [--controller complete-pio]
                                        [--out results/bench/hardware]

1. ``tiago-ftc hardware emulate`` on a pseudo-terminal (the head of ``mass-on-top-hw``: its
   servo model and its 0.5 kg mass, on the emulator's real-time clock);
2. ``tiago-ftc hardware run --scenario mass-on-top`` on it for ``--duration`` seconds;
3. ``tiago-ftc simulate --scenario mass-on-top-hw`` (the same chain, simulated);
4. the tracking MSE of both, the tilt's fault estimate against the emulator's own truth
   (``estimation_error``: mean |f̂ − f|/|f| where |f| ≥ 10 % of its peak), and the cycle times.

Prints a Markdown table and writes it with the raw numbers to ``OUT/hardware.md``/``.json``.
"""

from __future__ import annotations

import argparse
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "tiago_ftc.cli"]


def main() -> None:
    from tiago_ftc.evaluate.metrics import estimation_error

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--controller", default="complete-pio")
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "bench" / "hardware")
    args = ap.parse_args()
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    link = out / "dxl"
    emu = subprocess.Popen(
        [*CLI, "hardware", "emulate", "--link", str(link), "--out", str(out / "emulator")],
        stdout=subprocess.DEVNULL,
        stderr=open(out / "emulator.log", "w"),  # noqa: SIM115 - the child's stderr
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    t0 = time.monotonic()
    while not link.exists():
        if time.monotonic() - t0 > 120 or emu.poll() is not None:
            raise SystemExit("the emulator did not start")
        time.sleep(0.1)
    ctrl = ["--controller", args.controller, "--out", str(out), "--json"]
    run = subprocess.run(
        [*CLI, "hardware", "run", "--port", str(link), "--scenario", "mass-on-top",
         "--duration", str(args.duration), *ctrl],
        capture_output=True, text=True, cwd=ROOT,
    )  # fmt: skip
    emu.send_signal(signal.SIGINT)
    emu.wait(timeout=120)
    hw = json.loads(run.stdout)
    sim = subprocess.run(
        [*CLI, "simulate", "--scenario", "mass-on-top-hw", "--duration", str(args.duration), *ctrl],
        capture_output=True, text=True, cwd=ROOT,
    )  # fmt: skip
    sim_run = json.loads(sim.stdout)["runs"][0]
    trace = pd.read_parquet(hw["files"]["trace"])
    truth = pd.read_csv(out / "emulator" / "truth.csv")
    # the emulator's clock starts at Torque Enable, the run's a few ms later: the truth at the
    # run's sample times, nearest step
    ok = trace.f2_hat.notna().to_numpy()  # samples without a reading have no estimate
    f_true = np.interp(trace.t[ok], truth.t, truth.f2)
    est_hw = estimation_error(f_true, trace.f2_hat.to_numpy()[ok])
    sim_trace = pd.read_parquet(sim_run["csv"])
    est_sim = estimation_error(sim_trace.f2.to_numpy(), sim_trace.f2_hat.to_numpy())
    row = {
        "controller": args.controller,
        "duration_s": args.duration,
        "hardware": {
            "exit_code": hw["exit_code"],
            "mse_deg2": hw["mse_deg2"],
            "f2_hat_error_mean_pct": est_hw["mean_pct"],
            "cycle_ms": hw["cycle_ms"],
            "overruns": hw["overruns"],
            "samples": hw["samples"],
            "stop": hw["stop"],
        },
        "simulate": {"mse_deg2": sim_run["mse_deg2"], "f2_hat_error_mean_pct": est_sim["mean_pct"]},
        "rel_tilt_f_hat_vs_emulator_truth_pct": est_hw["mean_pct"],
    }
    h, s = row["hardware"], row["simulate"]
    c = h["cycle_ms"]
    table = "\n".join(
        [
            "| run | θ1 MSE [deg²] | θ2 MSE [deg²] | f̂2 error, mean [%] | cycle p50 / p99 [ms] | overruns |",
            "|---|---|---|---|---|---|",
            f"| hardware run over the emulator ({args.duration:g} s) | {h['mse_deg2'][0]:.4g} | "
            f"{h['mse_deg2'][1]:.4g} | {h['f2_hat_error_mean_pct']:.3g} | {c['p50']:.2f} / "
            f"{c['p99']:.2f} | {h['overruns']} |",
            f"| simulate mass-on-top-hw | {s['mse_deg2'][0]:.4g} | {s['mse_deg2'][1]:.4g} | "
            f"{s['f2_hat_error_mean_pct']:.3g} | — | — |",
        ]
    )
    print(table)
    (out / "hardware.md").write_text(table + "\n")
    (out / "hardware.json").write_text(json.dumps(row, indent=1))


if __name__ == "__main__":
    main()
