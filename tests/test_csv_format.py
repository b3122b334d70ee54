"""The compiled CSV formatter writes exactly what Python's ``"%.<P>g" % x`` writes."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from tiago_ftc.io import csv_bytes, csv_text
from tiago_ftc.pipeline import csv_format


def _python(values: np.ndarray, precision: int) -> str:
    fmt = f"%.{precision}g"
    return "".join(",".join(fmt % v for v in row) + "\n" for row in values.tolist())


@pytest.fixture(scope="module")
def fast():
    assert csv_format.available(), "a C compiler is on this machine: the formatter must build"
    return csv_format.format_rows


def _hard_values(rng: np.random.Generator, precision: int) -> np.ndarray:
    """Random bit patterns (every exponent, subnormals, NaN, inf), powers of ten and their
    neighbours, exact decimal ties at ``precision`` digits and their neighbours."""
    bits = rng.integers(0, 2**64, size=40_000, dtype=np.uint64).view(np.float64)
    p10 = 10.0 ** np.arange(-320, 309)
    if precision <= 15:
        n = rng.integers(10 ** (precision - 1), 10**precision, 10_000).astype(np.float64)
    else:
        n = rng.integers(1, 10**15, 10_000).astype(np.float64)
    ties = (n + 0.5) * 10.0 ** rng.integers(-12, 12, n.size)
    special = [0.0, -0.0, np.inf, -np.inf, np.nan, 5e-324, -5e-324, 1e-5, 9.99999999e-5, 1e-4]
    special += [99999.99995, 123456789.5, 2.5, 0.5, 2.0**53, 1e16, -1.0, 1.0]
    return np.concatenate(
        [
            bits,
            p10,
            np.nextafter(p10, 0.0),
            np.nextafter(p10, np.inf),
            -p10,
            ties,
            np.nextafter(ties, np.inf),
            np.nextafter(ties, -np.inf),
            rng.standard_normal(20_000) * 10.0 ** rng.integers(-15, 15, 20_000),
            special,
        ]
    )


@pytest.mark.parametrize("precision", [1, 6, 9, 12, 13, 15, 17])
def test_the_formatter_equals_python_on_hard_values(fast, precision):
    rng = np.random.default_rng(precision)
    vals = _hard_values(rng, precision).reshape(-1, 1)
    got = fast(vals, precision).split("\n")
    want = _python(vals, precision).split("\n")
    bad = [(v, g, w) for v, g, w in zip(vals[:, 0].tolist(), got, want, strict=False) if g != w]
    assert len(got) == len(want) and not bad, bad[:5]


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=1, max_size=60),
    st.integers(1, 4),
    st.integers(1, 17),
)
def test_rows_and_separators_equal_python(values, cols, precision):
    rows = len(values) // cols
    assume(rows > 0)
    x = np.array(values[: rows * cols], dtype=np.float64).reshape(rows, cols)
    assert csv_format.format_rows(x, precision) == _python(x, precision)


def test_a_run_table_has_the_same_bytes_either_way(fast):
    """``csv_text`` with the formatter gives the bytes of its Python path and of pandas."""
    rng = np.random.default_rng(0)
    df = pd.DataFrame(
        rng.standard_normal((500, 6)) * 10.0 ** rng.integers(-9, 9, (500, 6)),
        columns=["t", "theta1", "theta2", "tau1", "f1", "f1_hat"],
    )
    df.iloc[::7, 3] = 0.0
    df.iloc[::11, 4] = -0.0
    fast_text = csv_text(df, "%.9g", csv_format.format_rows_bytes)
    assert fast_text == csv_text(df, "%.9g")
    assert fast_text == df.to_csv(index=False, float_format="%.9g", lineterminator="\n")
    # not a %.Pg format: the formatter is not used, and the result is still pandas'
    assert csv_text(df, "%.4f", csv_format.format_rows_bytes) == df.to_csv(
        index=False, float_format="%.4f", lineterminator="\n"
    )
    # the bytes a run's file gets: the formatter's own buffer, the same content
    assert csv_bytes(df, "%.9g", csv_format.format_rows_bytes) == fast_text.encode()
    assert csv_bytes(df, "%.9g") == fast_text.encode()
    with_nan = df.copy()
    with_nan.iloc[3, 2] = np.nan  # not a plain table: pandas writes it
    assert (
        csv_bytes(with_nan, "%.9g", csv_format.format_rows_bytes)
        == with_nan.to_csv(index=False, float_format="%.9g", lineterminator="\n").encode()
    )


def test_bad_arguments_are_refused(fast):
    with pytest.raises(ValueError):
        fast(np.zeros(3), 9)
    with pytest.raises(ValueError):
        fast(np.zeros((2, 2)), 0)
    with pytest.raises(ValueError):
        fast(np.zeros((2, 2), dtype=np.float32), 9)
    assert fast(np.zeros((0, 3)), 9) == ""


@pytest.mark.parametrize("precision", [6, 9, 17])
def test_the_parser_reads_what_python_float_reads(fast, precision):
    """Every value the formatter writes (hard values: random bit patterns, subnormals, powers
    of ten and their neighbours, ties) is read back as Python's correctly rounded ``float``
    reads the text, bit for bit; integer-only columns are told apart."""
    rng = np.random.default_rng(100 + precision)
    vals = _hard_values(rng, precision)
    vals = vals[: vals.size // 4 * 4].reshape(-1, 4)
    text = fast(vals, precision)
    got, integers = csv_format.parse_rows(text.encode(), 4)
    want = np.array([[float(f) for f in line.split(",")] for line in text.splitlines()])
    assert got.shape == want.shape
    assert got.tobytes() == want.tobytes()  # NaN's bits included: the parser writes NAN
    assert not integers.any()
    ints = np.array([[0.0, -3.0], [12.0, 0.0], [-0.0, 7.0]])
    assert csv_format.parse_rows(fast(ints, 9).encode(), 2)[1].tolist() == [True, True]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(allow_nan=False, allow_infinity=True), min_size=1, max_size=40))
def test_the_parser_reads_any_decimal_spelling(values):
    """Fields spelled otherwise than the formatter does (up to 17 digits, leading zeros,
    exponents with a sign or padding, a '+' sign) are read as ``float`` reads them."""
    spellings = [repr, lambda v: f"{v:.17e}", lambda v: f"{v:+.3E}", lambda v: f"{v:.20f}"]
    fields = [spellings[i % 4](v) for i, v in enumerate(values)]
    text = "\n".join(fields) + "\n"
    got = csv_format.parse_rows(text.encode(), 1)
    assert got is not None
    assert got[0][:, 0].tobytes() == np.array([float(f) for f in fields]).tobytes()


def test_a_stored_trace_reads_as_pandas_reads_it(fast, tmp_path):
    """``read_trace`` gives ``pandas.read_csv``'s frame: the same columns, dtypes (integer-only
    columns as int64) and bits; a file that is not one of ours goes to pandas."""
    from tiago_ftc.io import csv_text
    from tiago_ftc.pipeline.run_store import read_trace

    rng = np.random.default_rng(3)
    df = pd.DataFrame(
        rng.standard_normal((400, 6)) * 10.0 ** rng.integers(-20, 9, (400, 6)),
        columns=["t", "theta1", "force", "f1", "f1_hat", "mode"],
    )
    df["force"] = 0.0
    df.loc[::9, "force"] = -0.0
    df["mode"] = rng.integers(0, 3, 400).astype(float)
    df.loc[5, "f1"] = np.nan
    df.loc[6, "f1_hat"] = np.inf
    path = tmp_path / "run.csv"
    path.write_text(csv_text(df, "%.9g", csv_format.format_rows_bytes))
    got, want = read_trace(path), pd.read_csv(path)
    assert list(got.columns) == list(want.columns)
    assert [got[c].dtype for c in got] == [want[c].dtype for c in want]
    assert want["force"].dtype == np.int64  # the case the parser must tell apart
    for c in want:
        assert got[c].to_numpy().tobytes() == want[c].to_numpy().tobytes(), c
    pd.testing.assert_frame_equal(got, want, check_exact=True)
    quoted = tmp_path / "quoted.csv"
    quoted.write_text('"a,b",c\n1,2\n')
    pd.testing.assert_frame_equal(read_trace(quoted), pd.read_csv(quoted))
    ragged = tmp_path / "ragged.csv"
    ragged.write_text("a,b\n1,2\n3\n")
    pd.testing.assert_frame_equal(read_trace(ragged), pd.read_csv(ragged))
