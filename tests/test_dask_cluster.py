"""A real Dask cluster on 127.0.0.1 (`dask scheduler` + two `dask worker` processes, not a
LocalCluster): the sweep gives the pool's rows, and survives a worker killed mid-sweep."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT
from tiago_ftc.pipeline.sweep import read_shards

runner = CliRunner()
DASK = str(Path(sys.executable).parent / "dask")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_port(port: int, timeout: float = 30.0) -> None:
    t_end = time.time() + timeout
    while time.time() < t_end:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.05)
    raise AssertionError(f"scheduler did not listen on {port}")


def _sweep(tmp_path: Path) -> Path:
    d = {
        "name": "cluster",
        "scenario": "mass-on-top",
        "controllers": ["complete-pio", "pid"],
        "robot": str(CONFIG_ROOT / "robot" / "tiago_head.yaml"),
        "synthesis": str(CONFIG_ROOT / "synthesis" / "thesis.yaml"),
        "runs": 24,
        "seed": 3,
        "shard_size": 2,
        "duration": 20.0,
        "dimensions": {"fault.mass": {"dist": "uniform", "low": 0.0, "high": 2.0}},
    }
    p = tmp_path / "cluster.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def _rows(out: Path):
    (d,) = list((out / "sweeps").iterdir())
    return read_shards(d).drop(columns="wall_time_s")


def test_tcp_cluster_same_rows_and_a_killed_worker_is_survived(tmp_path):
    sw = _sweep(tmp_path)
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    procs = [
        subprocess.Popen(
            [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port)]
            + ["--dashboard-address", ":0"],
            start_new_session=True,
            **quiet,
        )
    ]
    try:
        _wait_port(port)
        workers = [
            subprocess.Popen(
                [DASK, "worker", address, "--nworkers", "1", "--nthreads", "1"]
                + ["--no-nanny", "--no-dashboard", "--name", f"w{k}"],
                start_new_session=True,  # its own group: killing it kills its nanny's child too
                **quiet,
            )
            for k in (1, 2)
        ]
        procs += workers
        out = tmp_path / "cluster"
        cmd = [sys.executable, "-m", "tiago_ftc.cli", "sweep", str(sw), "--out", str(out)]
        sweep = subprocess.Popen(
            cmd + ["--scheduler", address, "--no-summarise"],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        # kill one worker (and its process) as soon as the first shard has come back
        t_end = time.time() + 120
        while time.time() < t_end and not list(out.rglob("shards/*.csv")):
            if sweep.poll() is not None:
                break
            time.sleep(0.05)
        done_at_kill = len(list(out.rglob("shards/*.csv")))
        still_running = sweep.poll() is None
        os.killpg(workers[0].pid, signal.SIGKILL)
        _, err = sweep.communicate(timeout=180)
        assert sweep.returncode == 0, err
        assert still_running and 1 <= done_at_kill < 12, done_at_kill  # killed mid-sweep
        assert len(list(out.rglob("shards/*.csv"))) == 12
    finally:
        for p in procs:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait(timeout=10)
    ref = tmp_path / "pool"
    res = runner.invoke(app, ["sweep", str(sw), "--out", str(ref), "--jobs", "1", "--no-summarise"])
    assert res.exit_code == 0, res.output
    a, b = _rows(out), _rows(ref)
    assert len(a) == 48 and list(a.columns) == list(b.columns)
    for c in a.columns:
        if a[c].dtype.kind == "f":
            np.testing.assert_array_equal(a[c].to_numpy(), b[c].to_numpy(), err_msg=c)
        else:
            assert (a[c].to_numpy() == b[c].to_numpy()).all(), c
