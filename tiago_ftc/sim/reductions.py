"""Per-run reductions of a batch's samples, accumulated while the loop runs (sweeps, SPEC §18).

A sweep needs a handful of numbers per run, so the batch driver keeps no trace of the tracking
errors, velocities, torques or premises: each :class:`Reduction` folds one signal (or the
difference of two, scaled) over the run's valid samples — up to and including the sample at
which the run diverged — into one number, inside the compiled loop. What the numbers mean
(which MSE, which limit) is the evaluation's business (:mod:`tiago_ftc.evaluate.batch`); this
module only says how they are folded, and :func:`reduce_samples` folds them the same way in
NumPy for loops without a compiler (and as the tests' reference). Pure: no files.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "SUM_SQUARES",
    "MAX_ABS",
    "OUTSIDE",
    "ABS_RATIO_ABOVE",
    "ABS_RATIO_AT_LEAST",
    "ESTIMATION_MEAN_PCT",
    "ESTIMATION_PEAK_PCT",
    "Reduction",
    "DivergenceRule",
    "encode",
    "reduce_samples",
]

SUM_SQUARES = 0  #: Σ ((x_a − x_b)·scale)², compensated (Neumaier) summation
MAX_ABS = 1  #: max |(x_a − x_b)·scale| (NaN if any sample is NaN)
OUTSIDE = 2  #: 1 if any x_a·scale > hi or x_a·scale < lo, else 0
ABS_RATIO_ABOVE = 3  #: 1 if any |x_a| / lo > hi, else 0
ABS_RATIO_AT_LEAST = 4  #: 1 if any |x_a| / lo ≥ hi, else 0
#: Relative estimation error of x_b for x_a, % (SPEC §10): the mean of |x_b − x_a| / |x_a| over
#: the samples where |x_a| ≥ lo·max|x_a|, NaN when max|x_a| ≤ hi (nothing to estimate). Two
#: passes: the run's peak first.
ESTIMATION_MEAN_PCT = 5
#: Peak-normalised estimation error, %: max|x_b − x_a| / max|x_a| (NaN when max|x_a| ≤ hi).
ESTIMATION_PEAK_PCT = 6
_KINDS = range(7)
_TWO_SIGNALS = (SUM_SQUARES, MAX_ABS, ESTIMATION_MEAN_PCT, ESTIMATION_PEAK_PCT)


@dataclass(frozen=True)
class Reduction:
    """One number per run folded from its samples.

    Attributes
    ----------
    name : str
    kind : int
        One of the kinds above.
    a, b : str
        Signal names: a log column (:attr:`LoopLayout.log_columns`) or ``true_z<i>``, the
        i-th premise (1-based) of the plant's true state; ``b`` only for the differences and
        the estimation errors (None: ``x_b = 0``; the estimation errors need it).
    scale, lo, hi : float
        As the kinds use them (``lo`` is the limit of the ratio kinds, ``hi`` its threshold).
    """

    name: str
    kind: int
    a: str
    b: str | None = None
    scale: float = 1.0
    lo: float = 0.0
    hi: float = 0.0


@dataclass(frozen=True)
class DivergenceRule:
    """A run diverges at the first sample where ``|x·scale| > threshold`` (or its log is not
    finite); that sample is its last valid one."""

    signal: str
    scale: float
    threshold: float


def _index(name: str, columns: list[str], n_premises: int) -> int:
    """Index of a signal in the vector ``[log (ny), true premises (p)]``."""
    if name.startswith("true_z"):
        i = int(name[len("true_z") :]) - 1
        if not 0 <= i < n_premises:
            raise ValueError(f"no premise {name!r}: the loop has {n_premises}")
        return len(columns) + i
    try:
        return columns.index(name)
    except ValueError:
        raise ValueError(f"no log column {name!r}") from None


def encode(
    reductions: tuple[Reduction, ...] | list[Reduction],
    divergence: tuple[DivergenceRule, ...] | list[DivergenceRule],
    columns: list[str],
    n_premises: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The driver's arrays: reductions ``(n, 3)`` int64 (kind, a, b; b = −1 for none) and
    ``(n, 3)`` float (scale, lo, hi); divergence rules ``(d,)`` int64 and ``(d, 2)`` float."""
    ri = np.zeros((len(reductions), 3), dtype=np.int64)
    rf = np.zeros((len(reductions), 3))
    for j, r in enumerate(reductions):
        if r.kind not in _KINDS:
            raise ValueError(f"reduction {r.name!r}: unknown kind {r.kind}")
        if r.b is not None and r.kind not in _TWO_SIGNALS:
            raise ValueError(f"reduction {r.name!r}: only differences of two signals take b")
        if r.b is None and r.kind in (ESTIMATION_MEAN_PCT, ESTIMATION_PEAK_PCT):
            raise ValueError(f"reduction {r.name!r}: an estimation error needs its estimate b")
        ri[j] = (
            r.kind,
            _index(r.a, columns, n_premises),
            -1 if r.b is None else _index(r.b, columns, n_premises),
        )
        rf[j] = (r.scale, r.lo, r.hi)
    di = np.array([_index(d.signal, columns, n_premises) for d in divergence], dtype=np.int64)
    df = np.array([(d.scale, d.threshold) for d in divergence], dtype=float).reshape(-1, 2)
    return ri, rf, di, df


def reduce_samples(
    x: np.ndarray,
    reductions: tuple[Reduction, ...] | list[Reduction],
    divergence: tuple[DivergenceRule, ...] | list[DivergenceRule],
    columns: list[str],
    n_premises: int,
    first_nonfinite: int,
) -> tuple[np.ndarray, int]:
    """The reductions of one run in NumPy, as the compiled batch driver folds them.

    Parameters
    ----------
    x : (N, ny + p) ndarray
        The run's log and the premises of its true state at every sample.
    first_nonfinite : int
        First sample whose log is not finite, or N.

    Returns
    -------
    values : (n,) ndarray
        One number per reduction, over the valid samples.
    n_valid : int
        Samples up to and including the divergence (N when the run did not diverge).
    """
    ri, rf, di, df = encode(reductions, divergence, columns, n_premises)
    N = x.shape[0]
    with np.errstate(all="ignore"):
        out = np.zeros(N, dtype=bool)
        for col, (scale, thr) in zip(di, df, strict=True):
            out |= np.abs(x[:, col] * scale) > thr
        k = min(first_nonfinite, int(np.argmax(out)) if out.any() else N)
        n = k + 1 if k < N else N
        xv = x[:n]
        values = np.empty(len(ri))
        for j, ((kind, a, b), (scale, lo, hi)) in enumerate(zip(ri, rf, strict=True)):
            va = xv[:, a]
            if kind in (SUM_SQUARES, MAX_ABS):
                e = ((va - xv[:, b]) if b >= 0 else va) * scale
                values[j] = np.sum(e * e) if kind == SUM_SQUARES else np.max(np.abs(e))
            elif kind == OUTSIDE:
                values[j] = float(np.any((va * scale > hi) | (va * scale < lo)))
            elif kind == ABS_RATIO_ABOVE:
                values[j] = float(np.any(np.abs(va) / lo > hi))
            elif kind == ABS_RATIO_AT_LEAST:
                values[j] = float(np.any(np.abs(va) / lo >= hi))
            else:
                af, d = np.abs(va), np.abs(xv[:, b] - va)
                peak = np.max(af)
                if kind == ESTIMATION_PEAK_PCT:
                    value = 100 * np.max(d) / peak
                else:
                    m = af >= lo * peak
                    value = 100 * (np.sum(d[m] / af[m]) / np.count_nonzero(m))
                values[j] = np.nan if peak <= hi else value
    return values, n
