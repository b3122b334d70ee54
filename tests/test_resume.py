"""A killed batch resumes: finished runs are skipped, no file is ever left truncated."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from tests.conftest import as_from_a_terminal, interrupt_when
from tiago_ftc.config.loader import CONFIG_ROOT
from tiago_ftc.pipeline.run_store import read_trace
from tiago_ftc.pipeline.runtime import GC_THRESHOLDS

CONTROLLERS = ["complete", "complete-pio", "no-integral", "pid"]


def _experiment(tmp_path: Path) -> Path:
    """Two tracking groups of the thesis experiment (3 s runs), four controllers, no figures.

    The figures and the other groups are the end-to-end batch test's business; this one is
    about the run store surviving SIGKILL.
    """
    d = yaml.safe_load((CONFIG_ROOT.parent / "experiments" / "thesis.yaml").read_text())
    d["robot"] = str(CONFIG_ROOT / "robot" / "tiago_head.yaml")
    d["synthesis"] = str(CONFIG_ROOT / "synthesis" / "thesis.yaml")
    d["duration"] = 3.0
    d["runs"] = [
        {"scenario": s, "controllers": list(CONTROLLERS)} for s in ("no-fault", "mass-on-top")
    ]
    d["report"] = {**d.get("report", {}), "figures": []}
    p = tmp_path / "exp.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


@pytest.mark.slow
def test_interrupted_batch_resumes_without_truncated_files(tmp_path):
    exp = _experiment(tmp_path)
    n_runs = 2 * len(CONTROLLERS)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "tiago_ftc.cli", "run", str(exp), "--out", str(out), "--jobs", "1"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    runs_dir = out / "thesis" / "runs"
    while time.time() < deadline and len(list(runs_dir.glob("*/*.json"))) < 3:
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done_before = {str(p.relative_to(runs_dir)) for p in runs_dir.glob("*/*.json")}
    assert 3 <= len(done_before) < n_runs
    res = subprocess.run(cmd + ["--json"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    js = json.loads(res.stdout)
    skipped = [(r["scenario"], r["controller"]) for r in js["runs"] if r["skipped"]]
    assert len(skipped) >= len(done_before)
    assert not list(out.rglob("*.tmp"))
    for trace in runs_dir.glob("*/*.parquet"):
        d = read_trace(trace)
        assert len(d) == 300 and d.columns[0] == "t" and "h4" in d.columns and "h5" not in d.columns
    assert len(list(runs_dir.glob("*/*.parquet"))) == n_runs


@pytest.mark.slow
def test_ctrl_c_stops_a_run_within_two_seconds(tmp_path):
    """SIGINT to the process group of `run` (pool workers included): exit 130 within 2 s,
    'stopping…', no traceback from any process, finished runs kept whole, nothing partial."""
    d = yaml.safe_load(_experiment(tmp_path).read_text())
    d["duration"] = 30.0
    d["runs"] = [
        {"scenario": s, "controllers": list(CONTROLLERS)}
        for s in ("no-fault", "mass-on-top", "time-varying-force")
    ]
    exp = tmp_path / "long.yaml"
    exp.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    runs_dir = out / "thesis" / "runs"
    cmd = [sys.executable, "-m", "tiago_ftc.cli", "run", str(exp), "--out", str(out)]
    code, elapsed, err = interrupt_when(
        cmd + ["--jobs", "2", "--backend", "vm"], lambda: bool(list(runs_dir.glob("*/*.json")))
    )
    # 130, or death by SIGINT (a shell reports 130 too): CPython ends a `python -m` process
    # by SIGINT when the KeyboardInterrupt ended an exec of generated source, even if caught
    assert code in (130, -signal.SIGINT), err
    assert elapsed <= 2.0, elapsed
    assert "stopping" in err and "Traceback" not in err
    done = list(runs_dir.glob("*/*.json"))
    assert done and len(done) < 12
    for side in done:  # every kept run is whole: its CSV has every sample
        assert len(read_trace(side.with_suffix(".parquet"))) == 3000
    assert not list(out.rglob("*.tmp")) and not list(out.rglob("*.part"))


def _pid(_task) -> int:
    import os

    return os.getpid()


def test_shared_pool_keeps_its_workers_from_phase_to_phase():
    """`run` starts its workers once: every pool_map inside shared_pool uses the same two."""
    import os

    from tiago_ftc.pipeline.runtime import _SHARED, pool_map, shared_pool

    first, second = [], []
    with shared_pool(2):
        pool_map(_pid, list(range(6)), 2, first.append)
        pool_map(_pid, list(range(6)), 2, second.append)
        assert _SHARED
    assert not _SHARED  # closed with the block
    workers = set(first) | set(second)
    assert len(workers) <= 2 and os.getpid() not in workers
    # without it, each call starts (and stops) its own workers
    third = []
    pool_map(_pid, list(range(6)), 2, third.append)
    assert not set(third) & workers


def _worker_view(name: str) -> tuple[int, str | None, bool, tuple, int]:
    import gc
    import os
    import sys

    preloaded = "tiago_ftc.evaluate.plots" in sys.modules
    return os.getppid(), os.environ.get(name), preloaded, gc.get_threshold(), gc.get_freeze_count()


def test_workers_are_forks_of_the_preloaded_server_with_the_current_environment(monkeypatch):
    """Workers come from the fork server, which has imported the numerics and the plotting (a
    worker finds them loaded though nothing it runs here imports them), not from this process;
    and they see this
    process's environment as it was when their pool started, not the server's (a setting
    changed after the server started still reaches them)."""
    import multiprocessing as mp
    import os

    from tiago_ftc.pipeline.runtime import pool_map, start_fork_server

    assert "forkserver" in mp.get_all_start_methods()  # Linux and macOS
    assert start_fork_server()
    monkeypatch.setenv("TIAGO_FTC_PROBE", "after the server started")
    seen = []
    pool_map(_worker_view, ["TIAGO_FTC_PROBE"] * 4, 2, seen.append)
    assert {ppid for ppid, *_ in seen} != {os.getpid()}
    assert all(v == "after the server started" for _, v, *_ in seen)
    assert all(preloaded for _, _, preloaded, *_ in seen)
    # each worker tunes its collector and freezes what it inherited
    assert all(thresholds == GC_THRESHOLDS for *_, thresholds, _ in seen)
    assert all(frozen > 100_000 for *_, frozen in seen)


def test_the_cli_tunes_its_garbage_collector_before_its_imports():
    """`tiago-ftc` sets the collector's thresholds before it imports the CLI (whose imports
    it speeds up too); the library itself leaves the interpreter's as they are."""
    import subprocess
    import sys

    code = (
        "import gc, sys\n"
        "import tiago_ftc.cli.app as app\n"
        "print(gc.get_threshold())\n"
        "app.main = lambda: print(gc.get_threshold())\n"
        "from tiago_ftc.cli.entry import main\n"
        "main()\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    library, cli = out.stdout.split("\n")[:2]
    assert library != str(GC_THRESHOLDS) and cli == str(GC_THRESHOLDS)


def test_runs_of_one_loop_travel_together_in_chunks_longest_first():
    """A worker task is the runs of one loop (one build per loop, not one per worker), cut so
    that no task exceeds a third of a worker's share, the most expensive first; every run
    appears exactly once."""
    from types import SimpleNamespace

    from tiago_ftc.pipeline.batch import _loop_groups

    def task(key, substeps, backend="vm"):
        spec = SimpleNamespace(key=lambda: key, ts=0.01, substeps=substeps, hardware=None)
        scen = SimpleNamespace(duration=60.0)
        return SimpleNamespace(spec=spec, backend=backend, duration=None, scenario=scen)

    # the thesis batch's shape: many loops of three runs (one loop with 14 sub-steps)
    tasks = [task(f"loop{k}", 14 if k == 5 else 6) for k in range(20) for _ in range(3)]
    groups = _loop_groups(tasks, jobs=2)
    assert [len(g) for g in groups] == [3] * 20
    assert all(len({t.spec.key() for t in g}) == 1 for g in groups)
    assert groups[0][0].spec.key() == "loop5"  # 14 sub-steps: the longest first
    # one loop, 40 runs: cut into six tasks, not sent as one
    many = [task("same", 6) for _ in range(40)]
    chunks = _loop_groups(many, jobs=2)
    assert [len(c) for c in chunks] == [7, 7, 7, 7, 7, 5]
    assert sorted(map(id, sum(chunks, []))) == sorted(map(id, many))


def test_a_ctrl_c_while_workers_start_is_not_lost():
    """Starting the fork server (or spawned workers) ignores SIGINT in this process, so that
    they inherit it; a Ctrl-C in that window is kept pending (blocked) and raised once the
    handler is back, instead of being lost while the command runs on. (In a fresh
    interpreter: a test runner's workers handle SIGINT their own way.)"""
    code = (
        "import os, signal, time\n"
        "from tiago_ftc.pipeline.runtime import _quietly as quietly\n"
        "try:\n"
        "    quietly(lambda: os.kill(os.getpid(), signal.SIGINT))\n"
        "    time.sleep(0.5)\n"
        "    print('lost')\n"
        "except KeyboardInterrupt:\n"
        "    handler = signal.getsignal(signal.SIGINT) is signal.default_int_handler\n"
        "    blocked = signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, set())\n"
        "    print('raised', handler, blocked)\n"
    )
    res = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, preexec_fn=as_from_a_terminal
    )
    assert res.stdout.strip() == "raised True False", res.stdout + res.stderr


def test_a_compiler_killed_by_ctrl_c_is_the_ctrl_c():
    """A background compiler shares the terminal's process group: killed by the Ctrl-C, it
    makes the command stop as for one (KeyboardInterrupt), not fail as an internal error."""
    import signal

    from tiago_ftc.pipeline.compile_cache import _check_compiler

    with pytest.raises(KeyboardInterrupt):
        _check_compiler(-signal.SIGINT, "")
    with pytest.raises(RuntimeError, match="C compilation failed: boom"):
        _check_compiler(1, "boom")
    _check_compiler(0, "")


def test_ctrl_c_during_the_clis_own_imports_says_stopping(tmp_path):
    """The entry point imports the CLI under a Ctrl-C guard: exit 130 and the one line,
    whether the interrupt comes bare or wrapped by the import machinery."""
    from tiago_ftc.cli.entry import _interrupted

    wrapped = RuntimeError("Error calling __set_name__")
    wrapped.__cause__ = KeyboardInterrupt()
    assert _interrupted(KeyboardInterrupt()) and _interrupted(wrapped)
    assert not _interrupted(RuntimeError("other"))
    code = (
        "import builtins, sys\n"
        "real = builtins.__import__\n"
        "def imp(name, *a, **k):\n"
        "    if name == 'tiago_ftc.cli.app': raise KeyboardInterrupt\n"
        "    return real(name, *a, **k)\n"
        "builtins.__import__ = imp\n"
        "from tiago_ftc.cli.entry import main\n"
        "main()\n"
    )
    res = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, preexec_fn=as_from_a_terminal
    )
    assert res.returncode == 130 and res.stderr.startswith("stopping…")
    assert "Traceback" not in res.stderr
