"""Automatic D-regions: the tightest strip (or observer disk) that verifies, by bisection.

A region setting ``auto`` names a target (the thesis's strip lower bound β = 0.9, an observer's
disk radius) and a loosest value. The target is tried first; when it does not verify, values
2, 4, 8 … tolerances looser are tried until one verifies (at most the loosest value), and the
bracket between the tightest value that failed and the loosest that verified is halved until
it is no wider than the tolerance. Every step is a full solve of
the problem's stability-and-region LMIs followed by the NumPy re-check, so each step is either
*verified*, *certified infeasible* by the solver, or a *numerical* failure (neither); the steps
and their verdicts are recorded with the result, and the chosen value is always a verified one.

On a model with many rules, a probe first solves the LMIs of a few of them
(:func:`corner_subset`): those constraints are a subset of the full problem's, over a subset of
its variables, so a certificate of infeasibility there is one for the full problem. Only a
probe the subset does not refute solves every rule.

Stability and a D-region with one Lyapunov matrix are monotone in the region (a solution for a
region is one for every region containing it), so the bisection's answer is the tightest value
on the grid it visits, up to the tolerance.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from tiago_ftc.takagi_sugeno.premises import corner_bits

__all__ = [
    "RegionStep",
    "RegionSearch",
    "bisect_region",
    "corner_subset",
    "premise_effects",
    "VERIFIED",
    "INFEASIBLE",
    "NUMERICAL",
]

VERIFIED = "verified"
INFEASIBLE = "infeasible"
NUMERICAL = "numerical"

Verdict = Literal["verified", "infeasible", "numerical"]


@dataclass(frozen=True)
class RegionStep:
    """One probe of a region search.

    Attributes
    ----------
    value : float
        The region parameter tried (β of a strip, r of a disk).
    verdict : str
        ``verified`` (solved and re-checked in NumPy), ``infeasible`` (a certificate of the
        solver) or ``numerical`` (neither).
    detail : str
        The solver's status, or the failing constraint group.
    """

    value: float
    verdict: Verdict
    detail: str = ""


@dataclass(frozen=True)
class RegionSearch:
    """The record of one automatic region: what was tried, what was chosen, and why.

    Attributes
    ----------
    design : str
        Which problem the search is for (``pdc`` with or without integral states, ``pio`` …).
    parameter : str
        ``beta`` (strip lower bound, tighter is larger) or ``r`` (disk radius, tighter is
        smaller).
    target, limit : float
        The tightest and the loosest value tried.
    chosen : float or None
        The tightest verified value (None: not even ``limit`` verified).
    steps : tuple of RegionStep
    reason : str
        One sentence: why this value.
    fixed : dict
        The region's other, fixed parameters (``alpha`` of a strip, ``sigma`` of a disk).
    """

    design: str
    parameter: str
    target: float
    limit: float
    chosen: float | None
    steps: tuple[RegionStep, ...]
    reason: str
    fixed: dict

    @property
    def tighter_failed(self) -> RegionStep | None:
        """The probe just tighter than the chosen value (None when the target verified)."""
        if self.chosen is None:
            return None
        sign = 1.0 if self.parameter == "beta" else -1.0
        tighter = [s for s in self.steps if sign * (s.value - self.chosen) > 0]
        return min(tighter, key=lambda s: abs(s.value - self.chosen), default=None)

    def to_json(self) -> dict:
        """JSON-ready form (``summary.json``'s ``regions``)."""
        return {
            "design": self.design,
            "parameter": self.parameter,
            "target": self.target,
            "limit": self.limit,
            "chosen": self.chosen,
            "fixed": dict(self.fixed),
            "reason": self.reason,
            "steps": [
                {"value": s.value, "verdict": s.verdict, "detail": s.detail} for s in self.steps
            ],
        }

    @classmethod
    def from_json(cls, d: dict) -> RegionSearch:
        """Inverse of :meth:`to_json`."""
        steps = tuple(RegionStep(s["value"], s["verdict"], s.get("detail", "")) for s in d["steps"])
        return cls(
            d["design"],
            d["parameter"],
            d["target"],
            d["limit"],
            d["chosen"],
            steps,
            d["reason"],
            d.get("fixed", {}),
        )


def bisect_region(
    probe: Callable[[float], tuple[Verdict, str]],
    *,
    design: str,
    parameter: str,
    target: float,
    limit: float,
    tol: float,
    fixed: dict,
    loosest_first: bool = False,
) -> RegionSearch:
    """Bisection for the tightest region parameter that verifies.

    Parameters
    ----------
    probe : callable
        ``probe(value) -> (verdict, detail)``: solves and re-checks the problem at one value.
    design, parameter, fixed
        Recorded as they are (see :class:`RegionSearch`).
    target, limit : float
        The tightest and loosest values; ``target`` is tried first.
    tol : float
        The search stops once the bracket is no wider than this (to a rounding error: a
        bracket of 0.79 − 0.78 is one tolerance of 0.01, not a hair more).
    loosest_first : bool
        Probe ``limit`` first and stop there when it does not verify (a problem expected to
        fail everywhere: one certificate settles it).

    Returns
    -------
    RegionSearch
    """
    steps: list[RegionStep] = []

    def run(x: float) -> Verdict:
        verdict, detail = probe(x)
        steps.append(RegionStep(float(x), verdict, detail))
        return verdict

    def done(chosen: float | None, reason: str) -> RegionSearch:
        return RegionSearch(design, parameter, target, limit, chosen, tuple(steps), reason, fixed)

    def not_even_the_loosest(also: str) -> RegionSearch:
        last = steps[-1]
        return done(
            None,
            f"not even the loosest {parameter} = {limit:g} verifies ({last.verdict}"
            f"{': ' + last.detail if last.detail else ''}){also}",
        )

    if loosest_first and run(limit) != VERIFIED:
        return not_even_the_loosest("")
    if run(target) == VERIFIED:
        return done(target, f"the target {parameter} = {target:g} verifies")
    first = steps[-1]
    # Expanding steps away from the target (2, 4, 8 … tolerances): the tightest region is
    # usually near the target, and a bracket found there needs few halvings.
    bad, good, k = target, None, 1
    while good is None:
        x = round(target + (limit - target) * min(1.0, tol * 2**k / abs(limit - target)), 6)
        if run(x) == VERIFIED:
            good = x
        elif x == limit:
            return not_even_the_loosest(f"; the target was {first.verdict}")
        else:
            bad, k = x, k + 1
    while abs(bad - good) > tol * (1 + 1e-9):
        mid = round(0.5 * (good + bad), 6)  # six decimals: values that read as written
        if run(mid) == VERIFIED:
            good = mid
        else:
            bad = mid
    failed = next(s for s in steps if s.value == bad)
    return done(
        good,
        f"{parameter} = {good:.4g} is the tightest that verifies; {parameter} = {bad:.4g} is "
        f"{'certified infeasible' if failed.verdict == INFEASIBLE else 'a numerical failure'}"
        f" (bracket ≤ {tol:g})",
    )


def premise_effects(A: np.ndarray) -> list[np.ndarray]:
    """Per premise of the vertices ``A`` (2^p, n, n), the singular values of its effect: half
    the mean difference between the vertices at its upper and at its lower bound."""
    p = int(round(np.log2(len(A))))
    bits = corner_bits(p)
    return [
        np.linalg.svd((A[bits[:, k] == 1] - A[bits[:, k] == 0]).mean(axis=0) / 2, compute_uv=False)
        for k in range(p)
    ]


#: Fewest rules a model needs before a probe tries :func:`corner_subset` first.
SUBSET_MIN_RULES = 16


def corner_subset(A: np.ndarray) -> tuple[int, ...] | None:
    """A few rules of the vertices ``A`` (n_rules, n, n) whose LMIs alone are likely infeasible
    wherever the full problem is: the corners of the two premises that move the vertices most,
    with every other premise at its lower bound or every one at its upper bound (8 rules).

    A premise's influence is the largest singular value of its effect (:func:`premise_effects`). None when the model has fewer than
    :data:`SUBSET_MIN_RULES` rules (or not 2^p of them): the subset would save little.

    Returns
    -------
    tuple of int or None
        Rule indices, ascending.
    """
    N = len(A)
    p = int(round(np.log2(N))) if N > 0 else 0
    if N < SUBSET_MIN_RULES or 2**p != N:
        return None
    bits = corner_bits(p)
    influence = [sv[0] for sv in premise_effects(A)]
    rest = sorted(range(p), key=lambda k: -influence[k])[2:]
    # every other premise at one bound: all lower, or all upper
    return tuple(i for i in range(N) if len(set(bits[i, rest])) == 1)
