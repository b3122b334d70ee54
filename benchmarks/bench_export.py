"""Benchmark: nanoseconds per ``tftc_step`` of the exported C controller (docs/deploy.md).

Run with ``make bench``. Synthesises into a temporary folder, exports ``complete`` and
``complete-pio``, builds them with the strict flags and runs ``build/bench`` (200,000 steps,
best of three). Target: ≤ 1 µs per step; also printed as fractions of the 10 ms sample time and
of the thesis's 0.5 ms per cycle.
"""

from __future__ import annotations

import re
import subprocess
import tempfile
from pathlib import Path

from typer.testing import CliRunner

from tiago_ftc.cli.app import app


def main() -> dict:
    runner = CliRunner()
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        res = runner.invoke(app, ["synthesize", "--out", str(root / "results")])
        assert res.exit_code == 0, res.output
        for name in ("complete", "complete-pio"):
            d = root / name
            r = runner.invoke(
                app,
                [
                    "export",
                    "--controller",
                    name,
                    "--results",
                    str(root / "results"),
                    "--out",
                    str(d),
                ],
            )
            assert r.exit_code == 0, r.output
            subprocess.run(["make", "-C", str(d)], check=True, capture_output=True)
            best, line = float("inf"), ""
            for _ in range(3):
                line = subprocess.run(
                    [str(d / "build" / "bench")], check=True, capture_output=True, text=True
                ).stdout.strip()
                best = min(best, float(re.match(r"([\d.]+) ns", line).group(1)))
            state = int(re.search(r"state (\d+) bytes", line).group(1))
            out[name] = {"ns_per_step": best, "state_bytes": state}
            print(
                f"{name:14s} {best:8.1f} ns per tftc_step  state {state} bytes  "
                f"= {best / 1e7:.2e} of the 10 ms sample, {best / 5e5:.2e} of the thesis's 0.5 ms"
            )
    return out


if __name__ == "__main__":
    main()
