"""Premise variables, their bounds over the operating box and product memberships (docs/model.md)."""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import casadi as ca
import numpy as np
from scipy.optimize import minimize

__all__ = [
    "Premise",
    "PremiseBox",
    "corner_bits",
    "rule_names",
    "memberships",
    "memberships_casadi",
    "bound_over_box",
]


@dataclass(frozen=True)
class Premise:
    """One premise variable ``z = expr(x)`` with its bounds.

    Attributes
    ----------
    name : str
        Symbolic name, e.g. ``"zeta1 = 1/M11"``.
    key : str
        Short identifier used in rule names and tables (``"z1"``).
    fn : casadi.Function
        ``x (4) -> z`` (scalar).
    lower, upper : float
        Bounds over the operating box, found by optimisation.
    thesis_lower, thesis_upper : float or None
        The thesis's printed bounds (Table 3.4) for the same quantity, if it has them.
    """

    name: str
    key: str
    fn: ca.Function
    lower: float
    upper: float
    thesis_lower: float | None = None
    thesis_upper: float | None = None

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """Evaluate on states ``x`` of shape (4,) or (N, 4)."""
        x = np.atleast_2d(x)
        return np.asarray(self.fn.map(x.shape[0])(x.T)).reshape(-1)


def corner_bits(n_premises: int) -> np.ndarray:
    """Corner of each rule: ``bits[i, j] = 1`` when rule ``i`` takes premise ``j``'s upper bound.

    Rules are ordered with the first premise as the most significant bit.
    """
    return np.array(list(product((0, 1), repeat=n_premises)), dtype=int)


class PremiseBox:
    """The premises' bounds of a model with a ``premises`` tuple (both TS forms)."""

    premises: tuple[Premise, ...]

    @property
    def lower(self) -> np.ndarray:
        """Premise lower bounds, (p,)."""
        return np.array([p.lower for p in self.premises])

    @property
    def upper(self) -> np.ndarray:
        """Premise upper bounds, (p,)."""
        return np.array([p.upper for p in self.premises])


def rule_names(premises: tuple[Premise, ...] | list[Premise]) -> list[str]:
    """Names like ``"z1lo-z2hi"`` of the 2^p rules."""
    bits = corner_bits(len(premises))
    return [
        "-".join(f"{p.key}{'hi' if b else 'lo'}" for p, b in zip(premises, row, strict=True))
        for row in bits
    ]


def memberships(z: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Product memberships ``h_i(z)`` of the 2^p rules.

    Parameters
    ----------
    z : (p,) or (N, p) ndarray
        Premise values; clipped to their bounds first.
    lower, upper : (p,) ndarray
        Premise bounds.

    Returns
    -------
    h : (2^p,) or (N, 2^p) ndarray
        Non-negative, summing to one, with ``Σ h_i z_corner_i = clip(z)``.
    """
    z = np.asarray(z, dtype=float)
    single = z.ndim == 1
    z = np.atleast_2d(z)
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    zc = np.clip(z, lo, hi)
    w_lo = (hi - zc) / (hi - lo)
    w = np.stack([w_lo, 1.0 - w_lo], axis=-1)  # (N, p, 2)
    bits = corner_bits(len(lo))
    h = np.ones((z.shape[0], bits.shape[0]))
    for j in range(len(lo)):
        h *= w[:, j, bits[:, j]]
    return h[0] if single else h


def memberships_casadi(z: ca.SX | ca.MX, lower: np.ndarray, upper: np.ndarray):
    """Symbolic twin of :func:`memberships` for one premise vector ``z`` (p×1)."""
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    p = len(lo)
    ws = []
    for j in range(p):
        zc = ca.fmin(ca.fmax(z[j], lo[j]), hi[j])
        w_lo = (hi[j] - zc) / (hi[j] - lo[j])
        ws.append((w_lo, 1 - w_lo))
    hs = []
    for row in corner_bits(p):
        h = 1
        for j, b in enumerate(row):
            h = h * ws[j][b]
        hs.append(h)
    return ca.vertcat(*hs)


def bound_over_box(
    fn: ca.Function, lo: np.ndarray, hi: np.ndarray, grid: int = 9
) -> tuple[float, float]:
    """Minimum and maximum of a scalar function over a box, by grid search + L-BFGS-B polish.

    The grid (``grid`` points per dimension, corners included) finds the basin; a bounded
    quasi-Newton run with the exact CasADi gradient then converges to the extremum.

    Parameters
    ----------
    fn : casadi.Function
        ``x (n) -> scalar``.
    lo, hi : (n,) ndarray
        Box.
    grid : int
        Grid points per dimension.

    Returns
    -------
    (lower, upper) : tuple of float
    """
    n = len(lo)
    x = ca.SX.sym("x", n)
    expr = fn(x)
    val_grad = ca.Function("vg", [x], [expr, ca.gradient(expr, x)])
    axes = [
        np.linspace(lo[k], hi[k], grid) if hi[k] > lo[k] else np.array([lo[k]]) for k in range(n)
    ]
    pts = np.array(np.meshgrid(*axes, indexing="ij")).reshape(n, -1)
    vals = np.asarray(fn.map(pts.shape[1])(pts)).reshape(-1)
    out = []
    for sign in (1.0, -1.0):
        best = float(np.min(sign * vals))
        starts = pts[:, np.argsort(sign * vals)[:4]]
        for x0 in starts.T:

            def obj(xv, s=sign):
                v, g = val_grad(xv)
                return s * float(v), s * np.asarray(g).reshape(-1)

            res = minimize(
                obj,
                x0,
                jac=True,
                method="L-BFGS-B",
                bounds=list(zip(lo, hi, strict=True)),
                options={"ftol": 1e-15, "gtol": 1e-12, "maxiter": 200},
            )
            best = min(best, float(res.fun))
        out.append(sign * best)
    return out[0], out[1]
