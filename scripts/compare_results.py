"""Compare two results folders of one experiment: tables byte for byte, traces as values.

    python scripts/compare_results.py A B [--experiment thesis] [--significant N]

A trace is compared as values, whatever its format (Parquet or CSV) on either side: exactly,
or with ``--significant N`` after formatting both sides with ``%.<N>g`` (for a results folder
whose traces were stored at N significant digits). Exit 0 when everything matches, 1
otherwise (each difference printed).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from tiago_ftc.pipeline.run_store import read_trace


def _traces(root: Path) -> dict[str, Path]:
    out = {}
    for p in sorted(root.glob("runs/*/*")):
        if p.suffix in (".parquet", ".csv"):
            out[str(p.relative_to(root).with_suffix(""))] = p
    return out


def _rounded(values: np.ndarray, significant: int) -> np.ndarray:
    fmt = f"%.{significant}g"
    return np.vectorize(lambda v: float(fmt % v), otypes=[float])(values)


def compare(a: Path, b: Path, significant: int | None = None) -> list[str]:
    """The differences between two experiment folders (empty when they match)."""
    problems = []
    for table in sorted((a / "tables").glob("*.csv")):
        other = b / "tables" / table.name
        if not other.is_file() or other.read_bytes() != table.read_bytes():
            problems.append(f"table {table.name} differs")
    ta, tb = _traces(a), _traces(b)
    for name in sorted(set(ta) ^ set(tb)):
        problems.append(f"trace {name} only on one side")
    for name in sorted(set(ta) & set(tb)):
        da, db = read_trace(ta[name]), read_trace(tb[name])
        if list(da.columns) != list(db.columns) or len(da) != len(db):
            problems.append(f"trace {name}: other columns or length")
            continue
        va, vb = da.to_numpy(float), db.to_numpy(float)
        if significant is not None:
            va, vb = _rounded(va, significant), _rounded(vb, significant)
        if not np.array_equal(va, vb, equal_nan=True):
            k = int(np.argmax(np.any(va != vb, axis=1)))
            problems.append(f"trace {name} differs (first at row {k})")
    return problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path)
    parser.add_argument("b", type=Path)
    parser.add_argument("--experiment", default="thesis")
    parser.add_argument("--significant", type=int, default=None)
    args = parser.parse_args()
    problems = compare(args.a / args.experiment, args.b / args.experiment, args.significant)
    for p in problems:
        print(p)
    n = len(_traces(args.a / args.experiment))
    print(f"{n} traces, {len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
