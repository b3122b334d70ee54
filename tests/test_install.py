"""The lean-install step (scripts/compact_venv.py) changes no file's content."""

from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _compact():
    spec = importlib.util.spec_from_file_location("compact_venv", ROOT / "scripts/compact_venv.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_duplicates_become_hard_links_with_the_same_bytes(tmp_path):
    mod = _compact()
    site = tmp_path / "lib/python3.11/site-packages"
    (site / "pkg").mkdir(parents=True)
    big = bytes(range(256)) * 1024  # 256 KiB
    other = big[::-1]
    paths = [site / "pkg/libx.so", site / "pkg/libx.so.3", site / "pkg/libx.so.3.7"]
    for p in paths:
        p.write_bytes(big)
    (site / "pkg/liby.so").write_bytes(other)  # same size, other bytes: kept apart
    small = [site / "pkg/a.txt", site / "pkg/b.txt"]
    for p in small:
        p.write_bytes(b"tiny")  # below MIN_BYTES: not worth a hash

    freed = mod.link_duplicates(site)

    assert freed == 2 * len(big)
    assert len({p.stat().st_ino for p in paths}) == 1
    assert all(p.read_bytes() == big for p in paths)
    assert (site / "pkg/liby.so").read_bytes() == other
    assert (site / "pkg/liby.so").stat().st_ino != paths[0].stat().st_ino
    assert small[0].stat().st_ino != small[1].stat().st_ino
    assert not list(site.rglob("*.compact-tmp"))
    assert mod.link_duplicates(site) == 0  # idempotent


def test_bytecode_skips_test_suites_only(tmp_path):
    mod = _compact()
    site = tmp_path / "lib/python3.11/site-packages"
    (site / "pkg/tests").mkdir(parents=True)
    (site / "pkg/core.py").write_text("X = 1\n")
    (site / "pkg/tests/test_core.py").write_text("def test_x():\n    pass\n")

    assert mod.compile_bytecode(site)

    assert list((site / "pkg/__pycache__").glob("core.*.pyc"))
    assert not (site / "pkg/tests/__pycache__").exists()
