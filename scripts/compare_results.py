"""Compare two results folders of one experiment: tables byte for byte, traces as values.

    python scripts/compare_results.py A B [--experiment thesis]

A trace is compared whatever its format (Parquet or CSV) on either side: where one side is a
CSV (nine significant digits), the other side's values are formatted the same way first, so
a full-precision Parquet trace matches the CSV written from the same run exactly. Exit 0 when
everything matches, 1 otherwise (each difference printed).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from tiago_ftc.pipeline.run_store import CSV_FLOAT_FORMAT, read_trace


def _traces(root: Path) -> dict[str, Path]:
    out = {}
    for p in sorted(root.glob("runs/*/*")):
        if p.suffix in (".parquet", ".csv"):
            out[str(p.relative_to(root).with_suffix(""))] = p
    return out


def _as_csv_values(values: np.ndarray) -> np.ndarray:
    fmt = np.vectorize(lambda v: float(CSV_FLOAT_FORMAT % v), otypes=[float])
    return fmt(values)


def compare(a: Path, b: Path) -> list[str]:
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
        if (ta[name].suffix == ".csv") != (tb[name].suffix == ".csv"):
            va, vb = (
                _as_csv_values(v) if p.suffix != ".csv" else v
                for v, p in ((va, ta[name]), (vb, tb[name]))
            )
        if not np.array_equal(va, vb, equal_nan=True):
            k = int(np.argmax(np.any(va != vb, axis=1)))
            problems.append(f"trace {name} differs (first at row {k})")
    return problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path)
    parser.add_argument("b", type=Path)
    parser.add_argument("--experiment", default="thesis")
    args = parser.parse_args()
    problems = compare(args.a / args.experiment, args.b / args.experiment)
    for p in problems:
        print(p)
    n = len(_traces(args.a / args.experiment))
    print(f"{n} traces, {len(problems)} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
