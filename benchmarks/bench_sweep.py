"""Benchmark: 1,000 runs of the 60 s mass-on-top family for complete-pio (mass, onset, φ and
noise varied), with the default process pool and with a Dask LocalCluster.

Wall time includes start-up, synthesis (cached after the first) and compilation (the compile
cache is emptied first). Target: ≤ 60 s on a 2-core machine with the default executor.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    base = yaml.safe_load((ROOT / "experiments" / "robustness.yaml").read_text())
    base |= {
        "controllers": ["complete-pio"],
        "runs": 1000,
        "name": "bench-1000",
        "robot": str(ROOT / "configs" / "robot" / "tiago_head.yaml"),
        "synthesis": str(ROOT / "configs" / "synthesis" / "thesis.yaml"),
    }
    with tempfile.TemporaryDirectory() as tmp:
        sweep = Path(tmp) / "bench.yaml"
        sweep.write_text(yaml.safe_dump(base))
        rows = []
        for label, extra in (
            ("process pool (default)", []),
            ("dask LocalCluster", ["--scheduler", "local"]),
        ):
            out = Path(tmp) / label.split()[0]
            cache = Path(tmp) / f"cache-{label.split()[0]}"
            env = os.environ | {"TIAGO_FTC_CACHE": str(cache)}
            t0 = time.perf_counter()
            subprocess.run(
                [
                    sys.executable,
                    "-m",
                    "tiago_ftc.cli",
                    "sweep",
                    str(sweep),
                    "--out",
                    str(out),
                    "--no-summarise",
                    *extra,
                ],
                check=True,
                env=env,
                stderr=subprocess.DEVNULL,
            )
            wall = time.perf_counter() - t0
            rows.append((label, wall, 1000 / wall))
            shutil.rmtree(out, ignore_errors=True)
    print(
        f"{'executor':28s} {'wall [s]':>9s} {'runs/s':>8s}   (1,000 × 60 s complete-pio, cold start)"
    )
    for label, wall, rps in rows:
        print(f"{label:28s} {wall:9.1f} {rps:8.1f}")


if __name__ == "__main__":
    main()
