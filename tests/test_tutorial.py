"""docs/first-robot.md: every command block of the tutorial runs as written (docs/first-robot.md)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TUTORIAL = ROOT / "docs" / "first-robot.md"


def _blocks() -> list[str]:
    return re.findall(r"```sh\n(.*?)```", TUTORIAL.read_text(), re.S)


def test_the_tutorial_has_its_steps():
    """URDF → model → synthesize → a scenario inside the limits → simulate → export."""
    text = "\n".join(_blocks())
    for cmd in ("model", "synthesize", "simulate", "plot", "compare", "export"):
        assert f"tiago-ftc {cmd} " in text, cmd
    assert "clip_to_limits: true" in text


@pytest.mark.slow
def test_every_tutorial_command_runs(tmp_path):
    """Each ``sh`` block runs with ``bash -e`` from a copy of the files it names (the
    repository's layout), the CLI first on PATH; what the page says happens, happens."""
    for rel in ("docs/tutorial/my_pantilt.urdf", "configs/scenarios/mass-on-top.yaml"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / rel, tmp_path / rel)
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    outputs = []
    for block in _blocks():
        res = subprocess.run(
            ["bash", "-e", "-c", block],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=600,
        )
        assert res.returncode == 0, f"{block}\n{res.stdout[-3000:]}\n{res.stderr[-3000:]}"
        outputs.append(res.stdout + res.stderr)
    joined = " ".join(" ".join(outputs).split())
    assert "exit code 2" in joined and "it reaches 45 deg where the limit is 40.11 deg" in joined
    assert "4 rules" in joined
    runs = tmp_path / "results" / "adhoc" / "runs" / "my-mass-on-top"
    assert (runs / "complete-pio.parquet").is_file() and (runs / "pid.parquet").is_file()
    assert (tmp_path / "my_runs.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "my_pantilt" in (tmp_path / "export" / "complete-pio" / "README.md").read_text()
    assert list((tmp_path / "export" / "complete-pio" / "build").glob("*"))  # built
