"""Sine and cosine of a joint angle as CasADi arithmetic: the same numbers on every backend,
and code a SIMD lane can run.

The C library's ``sin``/``cos`` is one opaque call per value: compiled, each lane of a batched
step has to make its own (:mod:`tiago_ftc.sim.lanes`), and they were about half of a sweep's
step (49 ``sincos`` per 10 ms sample of the ``complete-pio`` loop with 6 RK4 sub-steps). Here
the pair is built from ``+ − ×`` and ``floor`` (fdlibm's argument reduction and kernels), so
the generated step is straight-line arithmetic that vectorises lane by lane, and CasADi's VM,
the generated C and every SIMD lane compute the same operations in the same order: the same
bits everywhere (the flags keep FMA contraction off).

Accuracy (tested against the C library on random and special arguments): within 1 ulp for
|x| ≤ 1e3 rad and 2 ulp for |x| ≤ 1e5 rad, which covers every angle a run reaches before it
is declared diverged.

- **Reduction** (fdlibm ``__ieee754_rem_pio2``, medium case): ``n = floor(x·2/π + ½)``,
  ``r = ((x − n·p1) − n·p2) − n·p3`` with π/2 split into 33 + 33 + 53 bits, so that each
  product is exact for ``|n| < 2²⁰``; ``|r| ≤ π/4`` (up to rounding).
- **Kernels** (fdlibm ``__kernel_sin``/``__kernel_cos``, minimax on [−π/4, π/4], < 1 ulp).
- **Quadrant** ``q = n mod 4`` from ``floor`` of ``n/2`` and ``n/4`` (exact for integers):
  ``sin x = a·s + b·c``, ``cos x = a·c − b·s`` with ``(a, b) = (cos, sin)(q·π/2)``, each in
  {0, ±1}: one product of each sum is ±0, so the selection is exact for finite kernel values.

Derivatives: ``floor`` has derivative 0 in CasADi, so ``d/dx`` of the pair is that of the
kernels of ``r`` with ``dr/dx = 1``: the pair's own derivative, ``(cos x, −sin x)`` to
rounding (tested), as Jacobians of the kinematics need.
"""

from __future__ import annotations

import casadi as ca

__all__ = ["sincos"]

_INV_PIO2 = 6.36619772367581382433e-01  # 2/π
_PIO2_1 = 1.57079632673412561417e00  # first 33 bits of π/2
_PIO2_2 = 6.07710050630396597660e-11  # next 33 bits
_PIO2_3 = 2.02226624879595063154e-21  # π/2 − p1 − p2, rounded

# __kernel_sin: sin r ≈ r + r³(S1 + r²·(S2 + …))
_S1 = -1.66666666666666324348e-01
_S2 = 8.33333333332248946124e-03
_S3 = -1.98412698298579493134e-04
_S4 = 2.75573137070700676789e-06
_S5 = -2.50507602534068634195e-08
_S6 = 1.58969099521155010221e-10
# __kernel_cos: cos r ≈ 1 − r²/2 + r⁴(C1 + r²·(C2 + …))
_C1 = 4.16666666666666019037e-02
_C2 = -1.38888888888741095749e-03
_C3 = 2.48015872894767294178e-05
_C4 = -2.75573143513906633035e-07
_C5 = 2.08757232129817482790e-09
_C6 = -1.13596475577881948265e-11


def sincos(x):
    """``(sin x, cos x)`` of a CasADi expression as arithmetic (see the module docstring).

    Parameters
    ----------
    x : casadi.SX or casadi.MX
        Angle, rad (any shape; elementwise).

    Returns
    -------
    (sin x, cos x)
        Of the same kind and shape as ``x``.
    """
    n = ca.floor(x * _INV_PIO2 + 0.5)
    r = ((x - n * _PIO2_1) - n * _PIO2_2) - n * _PIO2_3
    z = r * r
    w = z * z
    # sin r (k_sin.c, no tail)
    rs = _S2 + z * (_S3 + z * _S4) + z * w * (_S5 + z * _S6)
    s = r + (z * r) * (_S1 + z * rs)
    # cos r (k_cos.c, no tail)
    rc = z * (_C1 + z * (_C2 + z * _C3)) + w * w * (_C4 + z * (_C5 + z * _C6))
    hz = 0.5 * z
    v = 1.0 - hz
    c = v + (((1.0 - v) - hz) + z * rc)
    # quadrant: q = n mod 4 = 2h + j
    half = ca.floor(n * 0.5)
    j = n - 2.0 * half  # 0 or 1
    h = half - 2.0 * ca.floor(n * 0.25)  # 0 or 1
    # sin x = a·s + b·c and cos x = a·c − b·s with (a, b) = (cos, sin)(q·π/2) ∈ {0, ±1}: one
    # product is ±0, so each sum is exact; a and b are ready before the kernels
    sign = 1.0 - 2.0 * h
    a = sign * (1.0 - j)
    b = sign * j
    return a * s + b * c, a * c - b * s
