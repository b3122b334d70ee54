"""The file-system primitives: atomic writes, NPZ+JSON artifacts, canonical hashing, versions.

Together with :mod:`tiago_ftc.pipeline` and :mod:`tiago_ftc.cli` this is the only code that
touches the disk (an import-linter contract and a test keep it so).
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import tempfile
from collections.abc import Callable
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "atomic_write",
    "atomic_write_text",
    "read_json",
    "read_npz_artifact",
    "remove_partial_files",
    "write_json",
    "write_npz_artifact",
    "canonical_json",
    "config_hash",
    "package_versions",
    "to_jsonable",
]

_PACKAGES = ("tiago-ftc", "numpy", "scipy", "casadi", "cvxpy", "clarabel", "pydantic")


def to_jsonable(obj: Any) -> Any:
    """Convert NumPy scalars/arrays (recursively) into plain JSON types."""
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, float) and not np.isfinite(obj):
        return None
    return obj


def canonical_json(obj: Any) -> str:
    """JSON with sorted keys and no whitespace: the input of :func:`config_hash`."""
    return json.dumps(to_jsonable(obj), sort_keys=True, separators=(",", ":"))


def config_hash(obj: Any, length: int = 16) -> str:
    """Hex SHA-256 prefix of the canonical JSON of ``obj``."""
    return hashlib.sha256(canonical_json(obj).encode()).hexdigest()[:length]


def package_versions() -> dict[str, str]:
    """Installed versions of the packages whose numbers a result depends on.

    Read once per process: each lookup parses a METADATA file.
    """
    return dict(_package_versions())


@functools.cache
def _package_versions() -> tuple[tuple[str, str], ...]:
    out = []
    for name in _PACKAGES:
        try:
            out.append((name, metadata.version(name)))
        except metadata.PackageNotFoundError:
            out.append((name, "not installed"))
    return tuple(out)


def atomic_write(path: str | Path, writer: Callable[[Path], None]) -> Path:
    """Write ``path`` through a temporary sibling, then rename it into place.

    An interrupted write leaves either the old file or the new one, never a truncated one.

    Parameters
    ----------
    path : path-like
        Destination.
    writer : callable
        Called with the temporary path; must write the complete file there.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        writer(tmp_path)
        os.chmod(tmp_path, 0o666 & ~_umask())  # mkstemp creates 0600; give the usual mode
        os.replace(tmp_path, path)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Atomically write a text file (UTF-8)."""
    return atomic_write(path, lambda p: p.write_text(text, encoding="utf-8"))


def write_json(path: str | Path, obj: Any) -> Path:
    """Atomically write ``obj`` as indented, key-sorted JSON (NumPy values converted)."""
    return atomic_write_text(path, json.dumps(to_jsonable(obj), indent=2, sort_keys=True))


def read_json(path: str | Path) -> dict | None:
    """A JSON file as a dict, or None when it is missing or unreadable."""
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return None


#: Key of the JSON metadata stored inside an artifact NPZ (a unicode array: no pickle needed).
META_KEY = "__meta__"


def write_npz_artifact(path: str | Path, arrays: dict[str, np.ndarray], meta: dict) -> Path:
    """One artifact file: its arrays plus its JSON metadata, atomically, never pickled."""
    payload = {k: np.asarray(v) for k, v in arrays.items()}
    if META_KEY in payload:
        raise ValueError(f"array name {META_KEY!r} is reserved")
    if any(a.dtype == object for a in payload.values()):
        raise TypeError("object arrays would need pickle; convert them first")
    payload[META_KEY] = np.array(canonical_json(meta))

    def _save(p: Path) -> None:
        with open(p, "wb") as fh:
            np.savez(fh, **payload)

    return atomic_write(path, _save)


def read_npz_artifact(path: str | Path) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and metadata written by :func:`write_npz_artifact` (``allow_pickle=False``)."""
    with np.load(path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files if k != META_KEY}
        meta = json.loads(str(z[META_KEY])) if META_KEY in z.files else {}
    return arrays, meta


def remove_partial_files(root: str | Path) -> int:
    """Remove temporary files left by an interrupted :func:`atomic_write`; returns how many."""
    root = Path(root)
    if not root.is_dir():
        return 0
    n = 0
    for p in list(root.rglob(".*.tmp")):
        p.unlink(missing_ok=True)
        n += 1
    return n
