"""Formatting a float table as CSV rows in C: the same bytes as Python's ``"%.<P>g" % x``.

A 60 s run's trace is 6,001 rows × 34 columns; Python formats its 204,000 values in about
50 ms (one ``%`` per row, CPython's correctly rounded ``dtoa``), and the thesis batch's 67 runs
spent 3.2 s of CPU there, as much as the simulations. This module compiles (once, into the
compile cache) a small C routine that writes the rows about ten times faster.

How it stays exact: for ``|x|`` in a sane range it scales ``x`` by a power of ten so that the
``P`` significant digits are the integer part, ``s = |x|·10^(P−1−e)`` in ``[10^(P−1), 10^P)``,
and rounds ``s`` to the nearest integer. The scaling costs at most a few ulps of ``s``, so the
rounding is the correctly rounded one unless the fraction of ``s`` lies within that error of
one half; those values (about one in a million), non-finite values, huge or tiny magnitudes and
``P`` > 13 are formatted by the C library's ``snprintf("%.*g")``, which glibc rounds correctly
(ties to even), as CPython does. The ``%g`` layout (fixed or exponent, trailing zeros dropped)
follows C99 §7.19.6.1, which CPython implements too. Equality with Python's formatting is a
property test, on random bit patterns, powers of ten, ties and their neighbours.

Without a C compiler (or if the library cannot be built) :func:`format_rows` returns None and
callers use the Python path.
"""

from __future__ import annotations

import ctypes
import functools

import numpy as np

__all__ = [
    "available",
    "format_rows",
    "format_rows_bytes",
    "parse_rows",
    "start_build",
    "MAX_FAST_PRECISION",
]

#: Largest precision whose values the fast path formats (beyond it every value goes to
#: ``snprintf``, still exact, only slower): the scaling error must stay well below one unit.
MAX_FAST_PRECISION = 13

#: Bytes a formatted value can take: sign, digits, point, exponent, separator.
_VALUE_BYTES = 32

_SOURCE = (
    f"#define MAX_FAST {MAX_FAST_PRECISION}\n#define VALUE_BYTES {_VALUE_BYTES}\n"
    + r"""
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double P10[23] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                               1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static const char DIGITS2[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

static int slow(double x, int prec, char *out) {
    return snprintf(out, VALUE_BYTES, "%.*g", prec, x);
}

/* |a|·10^k with exactly representable powers (at most three roundings) */
static double scale(double a, int k) {
    if (k >= 0) {
        while (k > 22) { a *= 1e22; k -= 22; }
        return a * P10[k];
    }
    k = -k;
    while (k > 22) { a /= 1e22; k -= 22; }
    return a / P10[k];
}

static int one(double x, int prec, char *out) {
    if (isnan(x)) { memcpy(out, "nan", 3); return 3; } /* glibc would write "-nan" for some */
    if (prec < 1 || prec > MAX_FAST || !isfinite(x)) return slow(x, prec, out);
    if (x == 0.0) {
        if (signbit(x)) { out[0] = '-'; out[1] = '0'; return 2; }
        out[0] = '0';
        return 1;
    }
    double a = fabs(x);
    if (a < 1e-250 || a > 1e250) return slow(x, prec, out);
    /* decimal exponent from the binary one: floor(log10 a) or one below it (the loop below
       corrects it), without log10's cost */
    int e2;
    frexp(a, &e2); /* a = f·2^e2, f in [0.5, 1): log10 a in [(e2-1)·log10 2, e2·log10 2) */
    int e = (int)floor((double)(e2 - 1) * 0.30102999566398120);
    const double lo = P10[prec - 1], hi = P10[prec];
    double s = 0.0;
    int ok = 0;
    for (int it = 0; it < 3; it++) {
        s = scale(a, prec - 1 - e);
        if (s < lo) e--;
        else if (s >= hi) e++;
        else { ok = 1; break; }
    }
    if (!ok) return slow(x, prec, out);
    double fl = floor(s), fr = s - fl;
    /* the computed s is within a few ulps (ulp <= 2^-52 * hi) of the exact product */
    if (fabs(fr - 0.5) <= hi * 4e-15) return slow(x, prec, out);
    uint64_t n = (uint64_t)fl + (fr > 0.5 ? 1u : 0u);
    if ((double)n >= hi) { n /= 10; e++; }
    char d[16];
    int i = prec - 1;
    for (; i >= 1; i -= 2) { /* two digits per division */
        unsigned two = (unsigned)(n % 100);
        n /= 100;
        d[i] = DIGITS2[2 * two + 1];
        d[i - 1] = DIGITS2[2 * two];
    }
    if (i == 0) d[0] = (char)('0' + n % 10);
    int sig = prec; /* significant digits kept: trailing zeros dropped (not the first) */
    while (sig > 1 && d[sig - 1] == '0') sig--;
    int p = 0;
    if (x < 0) out[p++] = '-';
    if (e < -4 || e >= prec) {
        out[p++] = d[0];
        if (sig > 1) { out[p++] = '.'; memcpy(out + p, d + 1, sig - 1); p += sig - 1; }
        out[p++] = 'e';
        int ae = e < 0 ? -e : e;
        out[p++] = e < 0 ? '-' : '+';
        if (ae >= 100) { out[p++] = (char)('0' + ae / 100); ae %= 100; out[p++] = (char)('0' + ae / 10); }
        else out[p++] = (char)('0' + ae / 10);
        out[p++] = (char)('0' + ae % 10);
    } else if (e >= 0) {
        memcpy(out + p, d, e + 1); p += e + 1;
        int nfrac = sig - (e + 1);
        if (nfrac > 0) { out[p++] = '.'; memcpy(out + p, d + e + 1, nfrac); p += nfrac; }
    } else {
        out[p++] = '0'; out[p++] = '.';
        for (int i = 0; i < -e - 1; i++) out[p++] = '0';
        memcpy(out + p, d, sig); p += sig;
    }
    return p;
}

/* One value of a CSV field starting at *pp, correctly rounded, as strtod reads it; flags
   bit 0: the field is not an integer (a point, an exponent, nan or inf). Returns 0 on a
   field that is not a number (the caller falls back to pandas). The text ends in a newline,
   which stops every digit loop, so they need no bounds check. */
static int parse_one(const char **pp, const char *end, double *out, int *flags) {
    const char *p = *pp, *start = p;
    int neg = 0;
    if (*p == '-') { neg = 1; p++; } else if (*p == '+') p++;
    if ((*p | 32) == 'n' || (*p | 32) == 'i') { /* nan, inf, infinity in any case */
        static const char *words[3] = {"infinity", "inf", "nan"};
        for (int w = 0; w < 3; w++) {
            size_t n = strlen(words[w]), i = 0;
            while (i < n && p + i < end && (p[i] | 32) == words[w][i]) i++;
            if (i == n && (p + n >= end || p[n] == ',' || p[n] == '\n')) {
                *out = w == 2 ? NAN : (neg ? -INFINITY : INFINITY);
                *flags |= 1; *pp = p + n; return 1;
            }
        }
        return 0;
    }
    uint64_t m = 0;
    int nd = 0, k = 0, any = 0, exact = 1;
    while (*p == '0') { p++; any = 1; }
    while ((unsigned)(*p - '0') < 10u) {
        if (nd < 19) { m = m * 10 + (uint64_t)(*p - '0'); nd++; } else { k++; exact = 0; }
        p++; any = 1;
    }
    if (*p == '.') {
        *flags |= 1; p++;
        if (m == 0) while (*p == '0') { p++; k--; any = 1; }
        while ((unsigned)(*p - '0') < 10u) {
            if (nd < 19) { m = m * 10 + (uint64_t)(*p - '0'); nd++; k--; } else exact = 0;
            p++; any = 1;
        }
    }
    if (!any) return 0;
    if (*p == 'e' || *p == 'E') {
        *flags |= 1; p++;
        int eneg = 0, ev = 0, edig = 0;
        if (*p == '-' || *p == '+') { eneg = (*p == '-'); p++; }
        while ((unsigned)(*p - '0') < 10u) { if (ev < 100000) ev = ev * 10 + (*p - '0'); p++; edig++; }
        if (!edig) return 0;
        k += eneg ? -ev : ev;
    }
    *pp = p;
    if (m == 0) { *out = neg ? -0.0 : 0.0; return 1; }
    /* Clinger's fast path: m and 10^|k| exact doubles, one correctly rounded operation */
    if (exact && m <= (1ULL << 53) && k >= -22 && k <= 22) {
        double v = k >= 0 ? (double)m * P10[k] : (double)m / P10[-k];
        *out = neg ? -v : v;
        return 1;
    }
    char buf[512]; /* "%f" of the largest double is 310 characters */
    long n = (long)(p - start);
    if (n >= (long)sizeof buf) return 0;
    memcpy(buf, start, (size_t)n); buf[n] = 0;
    char *stop;
    *out = strtod(buf, &stop); /* glibc: correctly rounded */
    return stop == buf + n;
}

/* Rows of cols comma-separated numbers, each row ending in a newline, into out (row-major,
   at most max_rows rows); int_cols[c] is set to 0 for a column with a non-integer field.
   Returns the rows read, or -1 if the text is not such a table. */
long tiago_parse_rows(const char *text, long len, long cols, long max_rows, double *out,
                      int *int_cols) {
    const char *p = text, *end = text + len;
    long r = 0;
    if (len < 1 || text[len - 1] != '\n') return -1; /* the sentinel of parse_one's loops */
    for (long c = 0; c < cols; c++) int_cols[c] = 1;
    while (p < end) {
        if (r >= max_rows) return -1;
        for (long c = 0; c < cols; c++) {
            int flags = 0;
            if (!parse_one(&p, end, out + r * cols + c, &flags)) return -1;
            if (flags) int_cols[c] = 0;
            char want = (c + 1 < cols) ? ',' : '\n';
            if (p >= end || *p != want) return -1;
            p++;
        }
        r++;
    }
    return r;
}

/* rows x cols values (row-major) as CSV rows; returns the bytes written */
long tiago_format_rows(const double *x, long rows, long cols, int prec, char *out) {
    long p = 0;
    for (long r = 0; r < rows; r++) {
        for (long c = 0; c < cols; c++) {
            p += one(x[r * cols + c], prec, out + p);
            out[p++] = (c + 1 < cols) ? ',' : '\n';
        }
    }
    return p;
}
"""
)


def start_build() -> bool:
    """Compile the formatter in the background (a batch does this while it solves, so that
    its workers find the library in the cache); the first :func:`format_rows` of this process
    waits for it. Returns whether a build was started."""
    from tiago_ftc.pipeline.compile_cache import start_library_build

    return start_library_build("csv_format", _SOURCE)


@functools.cache
def _library():
    """The loaded formatter, or None (no compiler, or it failed to build or load)."""
    from tiago_ftc.pipeline.compile_cache import build_library

    try:
        lib = ctypes.CDLL(str(build_library("csv_format", _SOURCE)))
    except (OSError, RuntimeError):
        return None
    fn = lib.tiago_format_rows
    fn.restype = ctypes.c_long
    fn.argtypes = [
        np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS"),
        ctypes.c_long,
        ctypes.c_long,
        ctypes.c_int,
        np.ctypeslib.ndpointer(dtype=np.uint8, flags="C_CONTIGUOUS"),
    ]
    parse = lib.tiago_parse_rows
    parse.restype = ctypes.c_long
    parse.argtypes = [
        ctypes.c_char_p,
        ctypes.c_long,
        ctypes.c_long,
        ctypes.c_long,
        np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS"),
        np.ctypeslib.ndpointer(dtype=np.intc, flags="C_CONTIGUOUS"),
    ]
    return fn, parse


def available() -> bool:
    """Whether the compiled formatter can be used: builds it into the compile cache (or waits
    for :func:`start_build`) and loads it, once per process."""
    return _library() is not None


def format_rows(values: np.ndarray, precision: int) -> str | None:
    """``values`` (rows, cols) as CSV rows, each value as ``"%.<precision>g" % v`` and each
    row ending in ``"\\n"``; None when the compiled formatter is not available.

    Parameters
    ----------
    values : (rows, cols) float64 ndarray
    precision : int
        Significant digits, 1–17 (a double has no more).
    """
    body = format_rows_bytes(values, precision)
    return None if body is None else bytes(body).decode("ascii")


def format_rows_bytes(values: np.ndarray, precision: int) -> memoryview | None:
    """:func:`format_rows` as the formatter wrote it (ASCII bytes, no copy): what a file
    takes as is (a run's trace is 2.8 MB; decoding it and encoding it again cost 5 ms)."""
    if values.ndim != 2 or values.dtype != np.float64 or not 1 <= precision <= 17:
        raise ValueError("a 2-D float64 array and a precision of 1 to 17 digits are required")
    lib = _library()
    if lib is None:
        return None
    fn = lib[0]
    x = np.ascontiguousarray(values)
    rows, cols = x.shape
    if rows == 0 or cols == 0:
        return memoryview(b"")
    buf = np.empty(rows * cols * _VALUE_BYTES, dtype=np.uint8)  # not zeroed
    n = fn(x, rows, cols, int(precision), buf)
    return memoryview(buf)[:n]


def parse_rows(text: bytes, cols: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The numbers of CSV rows (``cols`` comma-separated fields, each row ending in
    ``"\\n"``, no header) as a (rows, cols) float64 array, each correctly rounded as C's
    ``strtod`` (and so Python's ``float``) reads it, and whether each column holds integers
    only (no point, exponent, nan or inf in any of its fields: pandas reads such a column as
    int64). None without the compiled library, or when ``text`` is not such a table (the
    caller then reads it with pandas).

    Parsing a 60 s run's trace takes about 6 ms, against 20 ms for ``pandas.read_csv``: most
    fields (up to 19 significant digits and a decimal exponent within ±22) are one exactly
    rounded multiplication or division of two exact doubles (Clinger's fast path); the others
    go to ``strtod``.
    """
    lib = _library()
    if lib is None or cols < 1:
        return None
    max_rows = text.count(b"\n")
    out = np.empty((max_rows, cols), dtype=np.float64)
    ints = np.empty(cols, dtype=np.intc)
    n = lib[1](text, len(text), cols, max_rows, out, ints)
    if n < 0:
        return None
    return out[:n], ints.astype(bool)
