"""Every key of every shipped config, mutated: ``config validate`` answers 0 or 2, never 1.

Each mutation of one key path — a wrong type, a list, a negative number, NaN, the key missing,
an extra key beside it — is written into a copy of the project's config tree (so that relative
references still resolve) and validated through the CLI. Valid (exit 0) or refused with a clear
error (exit 2, naming the file); never an internal error (exit 1) or a traceback.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest
import typer
import yaml
from typer.testing import CliRunner

from tiago_ftc.cli.app import app
from tiago_ftc.config.loader import CONFIG_ROOT

ROOT = CONFIG_ROOT.parent
SHIPPED = sorted(
    p.relative_to(ROOT)
    for p in [*CONFIG_ROOT.rglob("*.yaml"), *(ROOT / "experiments").glob("*.yaml")]
)
runner = CliRunner()
#: The click command, built once (typer's runner rebuilds it on every call: 70 % of the time).
COMMAND = typer.main.get_command(app)
#: A mutation already tried on a config of the same folder (scenarios share most keys).
SEEN: set = set()


def _paths(node, prefix=()):
    """Every key path of a YAML document (mappings by key, sequences by index)."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield (*prefix, k)
            yield from _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node[:3]):  # a long list's later items are alike
            yield (*prefix, i)
            yield from _paths(v, (*prefix, i))


def _parent(doc, path):
    node = doc
    for k in path[:-1]:
        node = node[k]
    return node


def _mutations(value):
    """(label, new value) pairs for one key; ``None`` as the value means: remove the key."""
    out = [("string", "not-a-value"), ("list", [1, 2, 3]), ("nan", math.nan), ("missing", None)]
    if isinstance(value, int | float) and not isinstance(value, bool):
        out.append(("negative", -abs(value) - 1))
    if isinstance(value, dict):
        out.append(("extra", {**value, "no_such_key": 1}))
    return out


def _mutate(doc, path, new):
    parent = _parent(doc, path)
    key = path[-1]
    if new is None:
        if isinstance(parent, list):
            parent.pop(key)
        else:
            parent.pop(key)
    else:
        parent[key] = new


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    """A copy of the configs, experiments and data (relative references resolve inside it)."""
    root = tmp_path_factory.mktemp("fuzz")
    for name in ("configs", "experiments", "data"):
        shutil.copytree(ROOT / name, root / name)
    return root


def _validate(path: Path):
    return runner.invoke(app, ["config", "validate", str(path)])


@pytest.mark.slow
@pytest.mark.parametrize("rel", SHIPPED, ids=[str(p) for p in SHIPPED])
def test_every_key_mutated_gives_exit_0_or_2(tree, rel, monkeypatch):
    import typer.testing

    monkeypatch.setattr(typer.testing, "_get_command", lambda _app: COMMAND)
    source = tree / rel
    original = yaml.safe_load(source.read_text())
    assert _validate(source).exit_code == 0  # the shipped file itself is valid
    bad = []
    n = 0
    for path in _paths(original):
        value = _parent(original, path)[path[-1]]
        for label, new in _mutations(value):
            seen = (rel.parent, path, label, repr(value))
            if seen in SEEN:
                continue
            SEEN.add(seen)
            doc = yaml.safe_load(source.read_text())
            _mutate(doc, path, new)
            target = source.with_name(f".fuzz-{source.name}")
            target.write_text(yaml.safe_dump(doc, sort_keys=False))
            res = _validate(target)
            n += 1
            if res.exit_code not in (0, 2) or "Traceback" in res.output:
                where = ".".join(map(str, path))
                bad.append(f"{where} ({label}): exit {res.exit_code}: {res.output.strip()[-300:]}")
    assert n > 0
    assert not bad, "\n".join(bad)
