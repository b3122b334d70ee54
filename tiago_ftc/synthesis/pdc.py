"""PDC state-feedback synthesis with the LQR-LMI cost and the D-stability strip (docs/synthesis.md).

Decision variables ``Y = Yᵀ ≻ 0`` and ``W_i`` (``K_i = W_i Y⁻¹``), ``M_i = Ã_i Y − B̃ W_i``:

* stability (Lyapunov, discrete):  ``[[Y, M_iᵀ], [M_i, Y]] ≻ 0``
* LQR (thesis eq. 4.6):  minimise γ s.t. ``[[γI, I], [I, Y]] ⪰ 0`` and
  ``[[Y, M_iᵀ, Y Q½, W_iᵀ], [M_i, Y, 0, 0], [Q½ Y, 0, I, 0], [W_i, 0, 0, R⁻¹]] ⪰ 0``
* strip β < Re(λ) < α (thesis §4.3):  ``2αY − M_i − M_iᵀ ≻ 0`` and ``M_i + M_iᵀ − 2βY ≻ 0``

``conditions: nonquadratic`` replaces Y by a fuzzy Lyapunov matrix ``Y(z) = Σ_c w_c(z) Y_c``
over a few premises and the PDC law by ``u = −W(z) Y(z)⁻¹ ξ`` (:func:`nonquadratic_lmis`).

``objective: centre`` reads eq. 4.6 as printed instead: ``[[γI, 0], [0, Y]] ≻ 0`` leaves γ
free, and the design is the analytic centre of the LQR and strip LMIs (``_centre_design``).

The problem is posed in scaled coordinates ``ξ = S ξ_s``, ``u = S_u u_s`` (S = diag ē) with the
cost normalised by an estimate of 1/γ from the DARE of one vertex, which makes every variant
well conditioned (docs/synthesis.md). Gains are returned in physical units.
"""

from __future__ import annotations

import dataclasses
import itertools
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_discrete_are

from tiago_ftc.config.models import Envelope, PDCVariant, Region, SolverOptions, Weights
from tiago_ftc.errors import InfeasibleError, NumericalError
from tiago_ftc.synthesis.lmi import (
    LMI,
    DesignPayload,
    LMIProblem,
    SolveInfo,
    Verification,
    analytic_centre,
    cp,
    first_verified,
    verify_lmis,
)
from tiago_ftc.synthesis.regions import (
    INFEASIBLE,
    NUMERICAL,
    VERIFIED,
    corner_subset,
    premise_effects,
)
from tiago_ftc.takagi_sugeno.augment import AugmentedModel
from tiago_ftc.takagi_sugeno.model import nonphysical_input_block
from tiago_ftc.takagi_sugeno.premises import corner_bits

__all__ = [
    "PDCDesign",
    "synthesize_pdc",
    "pdc_weights",
    "pdc_scaling",
    "pdc_lmis",
    "envelope_data",
    "verify_pdc_gains",
    "COST_LADDER",
    "strip_probe",
    "is_probe_problem",
    "probe_design",
    "nonquadratic_lmis",
    "LyapunovPartition",
    "lyapunov_partition",
]


@dataclass(frozen=True)
class PDCDesign(DesignPayload):
    """A verified PDC design.

    Attributes
    ----------
    name : str
        Variant name.
    K : (n_rules, n_u, n_x) ndarray
        Gains in physical units, ``u_f = −Σ h_i K_i ξ``.
    Y : (n_x, n_x) ndarray
        Lyapunov matrix in scaled coordinates (``P_s = Y⁻¹``).
    S, S_u : (n_x,), (n_u,) ndarray
        State and input scaling.
    Q, R : (n_x,), (n_u,) ndarray
        Diagonal LQR weights in physical units (before normalisation).
    cost_scale : float
        Normalisation c applied to Q and R in scaled coordinates.
    gamma : float or None
        LQR bound γ (scaled, normalised cost): the optimum with ``objective: gamma``, the bound
        the analytic centre achieves with ``objective: centre``; None for ``stable``.
    poles : (n_rules, n_x) complex ndarray
        Vertex closed-loop poles of ``Ã_i − B̃ K_i``.
    info : SolveInfo
    verification : Verification
    integral : bool
    region : Region or None
        The strip the design was verified in (None without one).
    integral_gain : float
        κ of the integral states, ``x_I⁺ = x_I + κ (θ − θ_des)``: 1 or Ts (s).
    objective : str
        ``gamma`` (the γ optimum) or ``centre`` (the analytic centre: eq. 4.6 as printed).
    conditions : str
        ``quadratic`` (Y is one matrix) or ``nonquadratic`` (Y holds the vertices ``Y_c`` of the
        fuzzy Lyapunov matrix, shape (n_vertices, n_x, n_x)).
    lyapunov_vertex : (n_rules,) int ndarray or None
        With ``nonquadratic``: the Lyapunov vertex ``c`` of each rule (its corner in the
        Lyapunov premises), so that ``Y(z) = Σ_i h_i Y_{c(i)}``.
    lyapunov_premises : list of str or None
        The premises (keys) Y(z) depends on.
    ts_form : str
        ``standard`` or ``descriptor``: the rules (and K's first axis) are then those of the
        descriptor model, whose memberships the law blends at run time.
    descriptor_bounds : (2, p) ndarray or None
        With ``descriptor``: the lower and upper bounds of its premises, which rebuild the same
        scheduler wherever the design is used.
    """

    name: str
    K: np.ndarray
    Y: np.ndarray
    S: np.ndarray
    S_u: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    cost_scale: float
    gamma: float | None
    poles: np.ndarray
    info: SolveInfo
    verification: Verification
    integral: bool
    region: Region | None
    integral_gain: float = 1.0
    objective: str = "gamma"
    conditions: str = "quadratic"
    lyapunov_vertex: np.ndarray | None = None
    lyapunov_premises: list[str] | None = None
    ts_form: str = "standard"
    descriptor_bounds: np.ndarray | None = None

    _MODELS = {"region": Region}
    _OMIT_DEFAULT = (
        "conditions",
        "lyapunov_vertex",
        "lyapunov_premises",
        "ts_form",
        "descriptor_bounds",
    )

    def law_matrices(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The non-PDC law ``u_f = −F(h) P(h)⁻¹ ξ`` in physical units, or None (PDC law).

        Returns ``F`` (n_rules, n_u, n_x) and ``P`` (n_rules, n_x, n_x), blended with the rule
        memberships: ``P_i = diag(S) Y_{c(i)}`` and ``F_i = K_i P_i``, so that the law is
        ``K_i ξ`` at rule i's vertex.
        """
        if self.conditions != "nonquadratic":
            return None
        P = np.array([np.diag(self.S) @ self.Y[c] for c in self.lyapunov_vertex])
        F = np.array([self.K[i] @ P[i] for i in range(len(self.K))])
        return F, P

    @property
    def pole_real_range(self) -> tuple[float, float]:
        """(min, max) real part over all vertex poles."""
        return float(self.poles.real.min()), float(self.poles.real.max())

    @property
    def max_pole_modulus(self) -> float:
        """Largest |λ| over all vertex poles."""
        return float(np.abs(self.poles).max())


def pdc_scaling(
    weights: Weights, integral: bool, joints: tuple[int, ...] = (0, 1)
) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal scalings ``S = diag(ē_ξ)`` and ``S_u = diag(ē_u)`` in SI units (rad, rad/s, N·m).

    ``joints`` picks the per-joint entries (the head: both; a one-joint bench: the one it is).
    """
    j = list(joints)

    def pick(v):
        return [v[i] for i in j]

    e = []
    if integral:
        e += pick(np.deg2rad(weights.e_integral_deg))
    e += pick(weights.e_velocity) + pick(np.deg2rad(weights.e_position_deg))
    e += pick(weights.e_torque)
    return np.array(e, dtype=float), np.array(pick(weights.e_input), dtype=float)


def pdc_weights(
    tuning: str, weights: Weights, integral: bool, joints: tuple[int, ...] = (0, 1)
) -> tuple[np.ndarray, np.ndarray]:
    """Diagonal Q and R of a tuning (docs/synthesis.md), physical units.

    ``identity``: Q = I, R = I; ``bryson``: Q_ii = 1/ē_i², R likewise; ``weighted-bryson``:
    Q_ii = ρ_i/ē_i^k with k = ``weights.exponent`` (the thesis prints k = 1, our default 2).
    """
    S, S_u = pdc_scaling(weights, integral, joints)
    n = len(joints)
    if tuning == "identity":
        return np.ones_like(S), np.ones_like(S_u)
    if tuning == "bryson":
        return 1.0 / S**2, 1.0 / S_u**2
    if tuning == "weighted-bryson":
        k = weights.exponent
        rho = ([weights.rho_integral] * n if integral else []) + [weights.rho_velocity] * n
        rho += [weights.rho_position] * n + [weights.rho_torque] * n
        return np.array(rho) / S**k, np.full(n, weights.rho_input) / S_u**k
    raise ValueError(f"tuning {tuning!r} has no LQR weights")


def envelope_data(
    envelope: Envelope,
    S: np.ndarray,
    S_u: np.ndarray,
    integral: bool,
    joints: tuple[int, ...] = (0, 1),
) -> dict:
    """An :class:`Envelope` in the scaled coordinates ``ξ_s = ξ / S`` of the problem.

    Returns ``xi0`` (n, 1): the step's initial error; ``velocity``: ``[(index, bound)]`` of the
    velocity entries; ``input``: per input, the bound on ``(W Y⁻¹ ξ_s)_j``.
    """
    n_j = len(S_u)
    off = n_j if integral else 0  # ξ = [x_I; θ̇; θ; τ] (x_I only with integral states)
    xi0 = np.zeros(len(S))
    xi0[off + n_j : off + 2 * n_j] = np.deg2rad([envelope.step_deg[j] for j in joints])
    out = {"xi0": (xi0 / S).reshape(-1, 1), "velocity": [], "input": []}
    if envelope.velocity_rad_s is not None:
        out["velocity"] = [(off + j, envelope.velocity_rad_s / S[off + j]) for j in range(n_j)]
    if envelope.input_Nm is not None:
        out["input"] = [envelope.input_Nm / S_u[j] for j in range(n_j)]
    return out


# Over 100 lines on purpose: every constraint group of one PDC design (LQR bound, strip,
# filter, integral states) assembled together, each group's name beside its matrices.
def _scale_lmi(lqr: bool, n: int) -> LMI:
    """What fixes the scale of the homogeneous conditions: the γ bound ``[[γI, I], [I, Y]] ⪰ 0``
    with an LQR cost, else ``Y ⪰ I``."""
    I_n = np.eye(n)
    if lqr:
        return LMI("gamma", "gamma", lambda v, bm: bm([[v["gamma"] * I_n, I_n], [I_n, v["Y"]]]))
    return LMI("positivity", "Y>=I", lambda v, bm: v["Y"] - I_n)


def _closed_loop(A: np.ndarray, B: np.ndarray):
    """``M(v, i) = A_i Y − B W_i``: the closed loop of rule i times Y."""

    def M(v, i):
        return A[i] @ v["Y"] - B @ v[f"W{i}"]

    return M


def _lqr_block(bm, Y, M, W, Y_next, Qh, Rinv, g=None):
    """The thesis's LQR block (eq. 4.6, docs/synthesis.md) with ``Y_next`` in its next-state
    corner: ``[[Y, Mᵀ, Y Q½, Wᵀ], [M, Y⁺, 0, 0], [Q½ Y, 0, gI, 0], [W, 0, 0, g R⁻¹]]``; ``g`` is
    γ for the initial-state bound, else the identity blocks are unscaled."""
    n, m = Y.shape[0], W.shape[0]
    Z = np.zeros
    I_c, R_c = (np.eye(n), np.diag(Rinv)) if g is None else (g * np.eye(n), g * np.diag(Rinv))
    return bm(
        [
            [Y, M.T, Y @ np.diag(Qh), W.T],
            [M, Y_next, Z((n, n)), Z((n, m))],
            [np.diag(Qh) @ Y, Z((n, n)), I_c, Z((n, m))],
            [W, Z((m, n)), Z((m, n)), R_c],
        ]
    )


def pdc_lmis(
    A: np.ndarray,
    B: np.ndarray,
    names: list[str],
    lqr: bool,
    region: Region | None,
    Qh: np.ndarray | None = None,
    Rinv: np.ndarray | None = None,
    envelope: dict | None = None,
) -> list[LMI]:
    """The LMI list of docs/synthesis.md in (scaled) coordinates, with an optional envelope.

    Variables in ``values``: ``Y`` (n×n), ``W{i}`` (m×n) and, with ``lqr``, ``gamma``.

    ``envelope`` (:func:`envelope_data`) replaces the bound for every initial state by the
    containment of one, ``[[1, ξ0ᵀ], [ξ0, Y]] ⪰ 0``, and the LQR blocks become those of the
    initial-state bound (``γI`` and ``γR⁻¹`` in place of ``I`` and ``R⁻¹``: J(ξ0) ≤ γ, and Y, W
    do not depend on a scaling of Q and R). Since ``Y⁻¹`` is a Lyapunov matrix of every vertex
    closed loop, the ellipsoid is invariant; ``[[v², e_kᵀY], [Y e_k, Y]] ⪰ 0`` bounds state k
    and ``[[u², W_i[j]], [W_i[j]ᵀ, Y]] ⪰ 0`` input j of rule i on all of it (and, the law being
    a convex blend of the rules, of the PDC law).
    """
    n, m = B.shape
    I_n = np.eye(n)
    lmis: list[LMI] = []
    if envelope is not None:
        xi0 = envelope["xi0"]
        lmis.append(
            LMI(
                "envelope",
                "contains-step",
                lambda v, bm: bm([[np.ones((1, 1)), xi0.T], [xi0, v["Y"]]]),
            )
        )
        for k, bound in envelope["velocity"]:
            e = I_n[k : k + 1]
            lmis.append(
                LMI(
                    "velocity-bound",
                    f"velocity-bound[{k}]",
                    lambda v, bm, e=e, b=bound: bm(
                        [[np.full((1, 1), b * b), e @ v["Y"]], [v["Y"] @ e.T, v["Y"]]]
                    ),
                )
            )
        for j, bound in enumerate(envelope["input"]):
            for i, rn in enumerate(names):
                lmis.append(
                    LMI(
                        "input-bound",
                        f"input-bound[{rn}][u{j + 1}]",
                        lambda v, bm, i=i, j=j, b=bound: bm(
                            [
                                [np.full((1, 1), b * b), v[f"W{i}"][j : j + 1, :]],
                                [v[f"W{i}"][j : j + 1, :].T, v["Y"]],
                            ]
                        ),
                    )
                )
    else:
        lmis.append(_scale_lmi(lqr, n))
    M = _closed_loop(A, B)

    for i, rn in enumerate(names):
        if lqr:

            def lqr_block(v, bm, i=i):
                # the initial-state bound (envelope): γ scales the cost blocks
                g = v["gamma"] if envelope is not None else 1.0
                return _lqr_block(bm, v["Y"], M(v, i), v[f"W{i}"], v["Y"], Qh, Rinv, g)

            lmis.append(LMI("lqr", f"lqr[{rn}]", lqr_block))
        else:
            lmis.append(
                LMI(
                    "stability",
                    f"stability[{rn}]",
                    lambda v, bm, i=i: bm([[v["Y"], M(v, i).T], [M(v, i), v["Y"]]]),
                )
            )
        if region is not None:
            a, b = region.alpha, region.beta
            lmis.append(
                LMI(
                    "strip-upper",
                    f"strip-upper[{rn}]",
                    lambda v, bm, i=i, a=a: 2 * a * v["Y"] - M(v, i) - M(v, i).T,
                )
            )
            lmis.append(
                LMI(
                    "strip-lower",
                    f"strip-lower[{rn}]",
                    lambda v, bm, i=i, b=b: M(v, i) + M(v, i).T - 2 * b * v["Y"],
                )
            )
    return lmis


@dataclass(frozen=True)
class LyapunovPartition:
    """How the rules split over the premises of a fuzzy Lyapunov matrix.

    Attributes
    ----------
    premises : tuple of int
        Indices of the Lyapunov premises.
    vertex : (n_rules,) int ndarray
        Each rule's corner in the Lyapunov premises (``0 … 2^len(premises) − 1``).
    classes : tuple of tuple of int
        Rules that differ only in the Lyapunov premises, indexed by vertex:
        ``classes[g][c]`` is the rule of class g at Lyapunov vertex c.
    """

    premises: tuple[int, ...]
    vertex: np.ndarray
    classes: tuple[tuple[int, ...], ...]

    @property
    def n_vertices(self) -> int:
        """Number of Lyapunov vertices ``Y_c``."""
        return 2 ** len(self.premises)


def lyapunov_partition(n_rules: int, premises: tuple[int, ...]) -> LyapunovPartition:
    """The :class:`LyapunovPartition` of ``n_rules = 2^p`` corner rules (first premise the
    most significant bit, as :func:`~tiago_ftc.takagi_sugeno.premises.corner_bits`)."""
    p = int(round(np.log2(n_rules)))
    bits = corner_bits(p)
    sub = list(premises)
    rest = [j for j in range(p) if j not in sub]
    weights = 2 ** np.arange(len(sub))[::-1]
    vertex = bits[:, sub] @ weights if sub else np.zeros(n_rules, dtype=int)
    key = bits[:, rest] @ (2 ** np.arange(len(rest))[::-1]) if rest else np.zeros(n_rules, int)
    classes: dict[int, list[int]] = {}
    for i in range(n_rules):
        classes.setdefault(int(key[i]), [0] * 2 ** len(sub))[int(vertex[i])] = i
    return LyapunovPartition(
        tuple(sub), vertex.astype(int), tuple(tuple(c) for _, c in sorted(classes.items()))
    )


def _premise_keys(rule_names: list[str]) -> list[str]:
    """Premise keys (``z1`` …) from rule names such as ``z1lo-z2hi``."""
    return [part[:-2] for part in rule_names[0].split("-")]


def _lyapunov_premises(
    A_s: np.ndarray, keys: list[str] | None, rule_names: list[str]
) -> tuple[int, ...]:
    """Indices of the Lyapunov premises: the given keys, or the premise whose vertex matrices
    differ most (in the problem's scaled coordinates), the one a common Y copes with worst."""
    names = _premise_keys(rule_names)
    if keys is not None:
        unknown = [k for k in keys if k not in names]
        if unknown:
            raise ValueError(
                f"lyapunov_premises {unknown} are not premises of this model (it has {names})"
            )
        return tuple(sorted(names.index(k) for k in keys))
    bits = corner_bits(len(names))
    spread = []
    for j in range(len(names)):
        lo, hi = A_s[bits[:, j] == 0], A_s[bits[:, j] == 1]
        spread.append(float(np.abs(hi - lo).max()))
    return (int(np.argmax(spread)),)


def _vertex_scale_lmis(lqr: bool, n: int, r: int) -> list[LMI]:
    """:func:`_scale_lmi` for each vertex ``Y{c}`` of a fuzzy Lyapunov matrix."""
    I_n = np.eye(n)
    if lqr:
        return [
            LMI(
                "gamma",
                f"gamma[Y{c}]",
                lambda v, bm, c=c: bm([[v["gamma"] * I_n, I_n], [I_n, v[f"Y{c}"]]]),
            )
            for c in range(r)
        ]
    return [LMI("positivity", f"Y{c}>=I", lambda v, bm, c=c: v[f"Y{c}"] - I_n) for c in range(r)]


def nonquadratic_lmis(
    A: np.ndarray,
    B: np.ndarray,
    names: list[str],
    part: LyapunovPartition,
    lqr: bool,
    region: Region | None,
    Qh: np.ndarray | None = None,
    Rinv: np.ndarray | None = None,
) -> list[LMI]:
    """Fuzzy-Lyapunov conditions with the non-PDC law (docs/synthesis.md, "Condition sets").

    ``V(ξ) = ξᵀ Y(z)⁻¹ ξ`` with ``Y(z) = Σ_c w_c(z) Y_c`` (w: the memberships of the Lyapunov
    premises) and ``u = −W(z) Y(z)⁻¹ ξ``, ``W(z) = Σ_i h_i W_i`` (Guerra & Vermeiren 2004, in
    discrete time). With ``M(z) = A(z) Y(z) − B W(z)`` the decrease (and LQR) condition is the
    thesis's block with ``Y → Y(z)`` in its (1,1) corner and ``Y(z⁺)`` in the next-state one,
    affine in ``Y(z⁺)``: one condition per next vertex ``b``. In the current premises
    ``M(z)`` is a double sum ``Σ_g u_g Σ_a Σ_c w_a w_c X_{g,a,c}`` (rule ``(g, a)`` with
    ``Y_c``), relaxed per class g as Tuan et al. (2001, Theorem 2.2):
    ``X_aa ≻ 0`` and ``2/(r−1)·X_aa + X_ac + X_ca ≻ 0`` (a ≠ c). The strip holds for every
    frozen z: ``2αY(z) − M(z) − M(z)ᵀ ≻ 0`` with ``M(z) = A_cl(z) Y(z)``, the same double sum.
    With no Lyapunov premise (one vertex) these are the quadratic conditions of
    :func:`pdc_lmis` exactly.

    Variables in ``values``: ``Y{c}`` (n×n), ``W{i}`` (m×n) and, with ``lqr``, ``gamma``.
    """
    n, m = B.shape
    r = part.n_vertices
    lmis: list[LMI] = _vertex_scale_lmis(lqr, n, r)

    def M(v, i, c):
        return A[i] @ v[f"Y{c}"] - B @ v[f"W{i}"]

    def decrease(v, bm, i, c, b):
        Mi, Y, Yn, W = M(v, i, c), v[f"Y{c}"], v[f"Y{b}"], v[f"W{i}"]
        if not lqr:
            return bm([[Y, Mi.T], [Mi, Yn]])
        return _lqr_block(bm, Y, Mi, W, Yn, Qh, Rinv)

    def upper(v, bm, i, c, b):
        return 2 * region.alpha * v[f"Y{c}"] - M(v, i, c) - M(v, i, c).T

    def lower(v, bm, i, c, b):
        return M(v, i, c) + M(v, i, c).T - 2 * region.beta * v[f"Y{c}"]

    def relaxed(group: str, term, next_vertices) -> None:
        for rules in part.classes:
            for b in next_vertices:
                tag = "" if b is None else f"→Y{b}"
                for a, i in enumerate(rules):
                    lmis.append(
                        LMI(
                            group,
                            f"{group}[{names[i]}]{tag}",
                            lambda v, bm, i=i, a=a, b=b: term(v, bm, i, a, b),
                        )
                    )
                    for c, k in enumerate(rules):
                        if c == a:
                            continue
                        lmis.append(
                            LMI(
                                group,
                                f"{group}[{names[i]}|Y{c}]{tag}",
                                lambda v, bm, i=i, k=k, a=a, c=c, b=b: (
                                    (2.0 / (r - 1)) * term(v, bm, i, a, b)
                                    + term(v, bm, i, c, b)
                                    + term(v, bm, k, a, b)
                                ),
                            )
                        )

    relaxed("lqr" if lqr else "stability", decrease, range(r))
    if region is not None:
        relaxed("strip-upper", upper, [None])
        relaxed("strip-lower", lower, [None])
    return lmis


def descriptor_lmis(
    A: np.ndarray,
    B: np.ndarray,
    E: np.ndarray,
    names: list[str],
    part: LyapunovPartition,
    lqr: bool,
    region: Region | None,
    Qh: np.ndarray | None = None,
    Rinv: np.ndarray | None = None,
    nonquadratic: bool = False,
) -> list[LMI]:
    """Quadratic (or, with ``nonquadratic``, fuzzy-Lyapunov) conditions on the descriptor form
    ``E(z) ξ⁺ = A(z) ξ + B u`` (docs/synthesis.md, "Condition sets").

    The PDC law ``u = −W(z) Y⁻¹ ξ`` (``W(z) = Σ_i h_i W_i``, one common ``Y``) gives the closed
    loop ``ξ⁺ = Φ(z) ξ`` with ``Φ Y = E(z)⁻¹ M(z)``, ``M = A Y − B W``. The thesis's conditions on
    Φ, multiplied by ``E(z)`` on both sides (a congruence: E(z) is the mass matrix block, always
    invertible), become

    - decrease and LQR: the thesis's block with ``E Y Eᵀ`` in place of the next-state ``Y``;
    - strip: ``2α E Y Eᵀ − M Eᵀ − E Mᵀ ≻ 0`` and ``M Eᵀ + E Mᵀ − 2β E Y Eᵀ ≻ 0``,

    each exactly a double sum: E depends on the premises of M only (``part``: the rules split
    into classes g of equal H premises, indexed by their E vertex a), so each condition is
    ``Σ_g u_g Σ_a Σ_c w_a w_c X_{g,a,c}`` with ``X_{g,a,c}`` built from ``M_{(g,a)}`` and
    ``E_a Y E_cᵀ``, relaxed per class as Tuan et al. (2001, Theorem 2.2): ``X_aa ≻ 0`` and
    ``2/(r−1)·X_aa + X_ac + X_ca ≻ 0`` (a ≠ c). No product is bounded: the only conservatism
    beyond the common Y is the relaxation's.

    Variables in ``values``: ``Y`` (n×n), ``W{i}`` (m×n) and, with ``lqr``, ``gamma``.

    ``nonquadratic``: :func:`descriptor_nonquadratic_lmis` instead.
    """
    if nonquadratic:
        return descriptor_nonquadratic_lmis(A, B, E, names, part, lqr, region, Qh, Rinv)
    n, m = B.shape
    r = part.n_vertices
    Ev = _e_vertices(E, part)
    lmis: list[LMI] = [_scale_lmi(lqr, n)]
    M = _closed_loop(A, B)

    def EYE(v, a, c):
        return Ev[a] @ v["Y"] @ Ev[c].T

    def decrease(v, bm, i, a, c):
        Mi, Y, W = M(v, i), v["Y"], v[f"W{i}"]
        if not lqr:
            return bm([[Y, Mi.T], [Mi, EYE(v, a, c)]])
        return _lqr_block(bm, Y, Mi, W, EYE(v, a, c), Qh, Rinv)

    def upper(v, bm, i, a, c):
        Mi = M(v, i)
        return 2 * region.alpha * EYE(v, a, c) - Mi @ Ev[c].T - Ev[c] @ Mi.T

    def lower(v, bm, i, a, c):
        Mi = M(v, i)
        return Mi @ Ev[c].T + Ev[c] @ Mi.T - 2 * region.beta * EYE(v, a, c)

    def relaxed(group: str, term) -> None:
        for rules in part.classes:
            for a, i in enumerate(rules):
                lmis.append(
                    LMI(group, f"{group}[{names[i]}]", lambda v, bm, i=i, a=a: term(v, bm, i, a, a))
                )
                for c, k in enumerate(rules):
                    if c == a:
                        continue
                    lmis.append(
                        LMI(
                            group,
                            f"{group}[{names[i]}|E{c}]",
                            lambda v, bm, i=i, k=k, a=a, c=c: (
                                (2.0 / (r - 1)) * term(v, bm, i, a, a)
                                + term(v, bm, i, a, c)
                                + term(v, bm, k, c, a)
                            ),
                        )
                    )

    relaxed("lqr" if lqr else "stability", decrease)
    if region is not None:
        relaxed("strip-upper", upper)
        relaxed("strip-lower", lower)
    return lmis


def _e_vertices(E: np.ndarray, part: LyapunovPartition) -> list[np.ndarray]:
    """E at each vertex of its own premises (``part``: the rules by their E vertex)."""
    first = {int(part.vertex[i]): i for i in reversed(range(len(E)))}
    return [E[first[c]] for c in range(part.n_vertices)]


def descriptor_nonquadratic_lmis(
    A: np.ndarray,
    B: np.ndarray,
    E: np.ndarray,
    names: list[str],
    part: LyapunovPartition,
    lqr: bool,
    region: Region | None,
    Qh: np.ndarray | None = None,
    Rinv: np.ndarray | None = None,
) -> list[LMI]:
    """Fuzzy-Lyapunov conditions on the descriptor form ``E(z) ξ⁺ = A(z) ξ + B u``
    (docs/synthesis.md, "Condition sets").

    ``V(ξ) = ξᵀ Y(z)⁻¹ ξ`` with ``Y(z) = Σ_a w_a Y_a`` over the mass matrix's premises (those
    of E: ``part``, rule i = (class g, E vertex a)) and the non-PDC law
    ``u = −W(z) Y(z)⁻¹ ξ``. With ``M(z) = A(z) Y(z) − B W(z) = Σ_g u_g Σ_a Σ_c w_a w_c
    (A_(g,a) Y_c − B W_(g,a))``:

    - decrease and LQR: ``[[Y(z), Mᵀ, …], [M, E(z) Y(z⁺) E(z)ᵀ, …], …] ≻ 0`` (the
      descriptor block with Y(z) in its first corner), affine in ``Y(z⁺)``: one condition per
      next vertex b, each a double sum ``X_(g,a,c)`` = the block of ``Y_a``, ``A_(g,a) Y_c −
      B W_(g,a)``, ``E_a Y_b E_cᵀ``, relaxed per class as Tuan et al. (2001, Theorem 2.2);
    - strip, for every frozen z: ``2α E Y Eᵀ − M Eᵀ − E Mᵀ ≻ 0`` (and the lower edge), a
      triple sum in the w's (E, Y and M each carry one), imposed on every multiset {a, c, d}
      of E vertices as the sum of its distinct orderings ≻ 0 (the sum of the terms with
      equal monomial: Sala & Ariño's 2007 relaxation at its first degree).

    With one E vertex these are :func:`descriptor_lmis` exactly. Variables in ``values``:
    ``Y{a}`` (n×n), ``W{i}`` (m×n) and, with ``lqr``, ``gamma``.
    """
    n, m = B.shape
    r = part.n_vertices
    Ev = _e_vertices(E, part)
    lmis: list[LMI] = _vertex_scale_lmis(lqr, n, r)

    def M(v, i, c):
        return A[i] @ v[f"Y{c}"] - B @ v[f"W{i}"]

    def decrease(v, bm, i, a, c, b):
        Y, Mi, W, nxt = v[f"Y{a}"], M(v, i, c), v[f"W{i}"], Ev[a] @ v[f"Y{b}"] @ Ev[c].T
        if not lqr:
            return bm([[Y, Mi.T], [Mi, nxt]])
        return _lqr_block(bm, Y, Mi, W, nxt, Qh, Rinv)

    group = "lqr" if lqr else "stability"
    for rules in part.classes:
        for b in range(r):
            for a, i in enumerate(rules):
                lmis.append(
                    LMI(
                        group,
                        f"{group}[{names[i]}]→Y{b}",
                        lambda v, bm, i=i, a=a, b=b: decrease(v, bm, i, a, a, b),
                    )
                )
                for c, k in enumerate(rules):
                    if c == a:
                        continue
                    lmis.append(
                        LMI(
                            group,
                            f"{group}[{names[i]}|E{c}]→Y{b}",
                            lambda v, bm, i=i, k=k, a=a, c=c, b=b: (
                                (2.0 / (r - 1)) * decrease(v, bm, i, a, a, b)
                                + decrease(v, bm, i, a, c, b)
                                + decrease(v, bm, k, c, a, b)
                            ),
                        )
                    )
    if region is None:
        return lmis

    def strip_term(v, rules, a, c, d, edge):
        # E_a Y_c E_dᵀ and M_(g,a),c E_dᵀ: the (a, c, d) term of the triple sum
        Mi = M(v, rules[a], c)
        EYE = Ev[a] @ v[f"Y{c}"] @ Ev[d].T
        if edge == "upper":
            return 2 * region.alpha * EYE - Mi @ Ev[d].T - Ev[d] @ Mi.T
        return Mi @ Ev[d].T + Ev[d] @ Mi.T - 2 * region.beta * EYE

    for g, rules in enumerate(part.classes):
        for triple in itertools.combinations_with_replacement(range(r), 3):
            orders = sorted(set(itertools.permutations(triple)))
            tag = "".join(str(x) for x in triple)
            for edge in ("upper", "lower"):
                lmis.append(
                    LMI(
                        f"strip-{edge}",
                        f"strip-{edge}[class {g}|E{tag}]",
                        lambda v, bm, rules=rules, orders=orders, edge=edge: sum(
                            strip_term(v, rules, a, c, d, edge) for a, c, d in orders
                        ),
                    )
                )
    return lmis


#: Multipliers tried on the DARE cost normalisation, in order (docs/synthesis.md). The gains do not
#: depend on a common scaling of Q and R (Y scales by 1/c, W likewise), only the conditioning
#: does: a strip shifts the optimal γ away from the DARE estimate by one to two decades, and
#: Clarabel's interior point then stalls on some (α, β); one of these lands γ near O(1).
COST_LADDER = (1.0, 0.1, 0.01, 10.0, 1e-3)


# Over 100 lines on purpose: one design from its LMIs to the verified result (solve, NumPy
# re-check, margins, refusal) in the order of the thesis's chapter 4, each step beside the next.
def synthesize_pdc(
    name: str,
    aug: AugmentedModel,
    variant: PDCVariant,
    weights: Weights,
    region: Region,
    solver: SolverOptions,
    rule_names: list[str],
    start: PDCDesign | None = None,
    region_verdicts: dict | None = None,
) -> PDCDesign:
    """Synthesise and verify one PDC variant.

    Tries the cost normalisations of :data:`COST_LADDER` in turn and accepts the first solution
    that passes the NumPy verification; every attempt is recorded in ``info.attempts``.
    ``objective: centre`` then moves to the analytic centre; ``start``, the verified γ design of
    the same variant with ``objective: gamma`` (the same problem, so the same solution), saves
    solving it again.

    Parameters
    ----------
    name : str
        Variant name used in messages.
    aug : AugmentedModel
        Vertices ``Ã_i`` and common ``B̃`` (physical units).
    variant : PDCVariant
    weights : Weights
    region : Region
        Strip; used when ``variant.strip``.
    solver : SolverOptions
    rule_names : list of str
    start : PDCDesign, optional
        The verified γ design of the same variant (for ``objective: centre``).
    region_verdicts : dict, optional
        Shared by the variants of one synthesis: the verdict of the stability-and-region
        feasibility problem per closed-loop model and region, so that it is solved once (an
        infeasible strip is then refused at once for every variant on the same model).

    Returns
    -------
    PDCDesign

    Raises
    ------
    InfeasibleError
        The solver certified infeasibility (names the constraint group).
    NumericalError
        No certificate, and no attempt's solution passed the verification (the failing
        group named) or none came back.
    """
    label = f"pdc:{name}"
    setting = _Setting(aug, variant, weights, region, solver, rule_names)
    if variant.objective == "centre" and start is not None and start.objective == "gamma":
        data = _problem_data(
            aug, variant, weights, region, cost_scale=start.cost_scale, rule_names=rule_names
        )
        note = f"γ solution of {start.name} (the same problem)"
        info = dataclasses.replace(start.info, solve_time_s=0.0, attempts=[note])
        K, Yv, gamma, info, ver = _centre_design(label, setting, data, start.K, start.Y, info)
        return _design(name, aug, variant, data, K, Yv, gamma, info, ver)
    base = _problem_data(
        aug, variant, weights, region, rule_names=rule_names, normalisation=solver.cost_scale
    )
    ladder = COST_LADDER if base["lqr"] else (1.0,)
    problems: list[LMIProblem] = []
    region_checked = False
    verdicts = {} if region_verdicts is None else region_verdicts
    key = (  # the stability-and-region problem this variant implies
        np.asarray(aug.A).tobytes(),
        np.asarray(aug.B).tobytes(),
        None if aug.E is None else np.asarray(aug.E).tobytes(),
        variant.strip,
        variant.conditions,
        None if base["lyapunov"] is None else base["lyapunov"].premises,
        region.alpha,
        region.beta,
        solver.name,
        solver.eps,
    )

    def raise_if_region_infeasible() -> None:
        # The LQR problem's stability and region LMIs alone are a necessary condition
        # (homogeneous in (Y, W), so Y ⪰ I loses nothing), and that smaller problem is well
        # conditioned: a certificate there is a certificate for the variant.
        nonlocal region_checked
        region_checked = True
        if key not in verdicts:
            feas = _problem_data(aug, _stable(variant), weights, region, rule_names=rule_names)
            feas["name"] = f"{name} (stability and region only)"
            fproblem, _ = _problem(feas, rule_names)
            _, finfo = fproblem.attempt(solver)
            verdicts[key] = None
            if fproblem.certified_infeasible(finfo):
                group = fproblem.diagnose(solver, solver.eps)
                verdicts[key] = (group, fproblem.remedy(group))
        if verdicts[key] is not None:
            group, remedy = verdicts[key]
            raise InfeasibleError(
                f"certified infeasible by {solver.name}: {_NO_LYAPUNOV[variant.conditions]}"
                f"{' (descriptor form)' if aug.E is not None else ''} "
                "places every vertex in the region, whatever the cost",
                group=group,
                problem=label,
                suggestion=remedy,
            )

    if verdicts.get(key) is not None:
        raise_if_region_infeasible()  # another variant's certificate covers this one

    def attempts():
        merged = _merged_problem(base | {"name": name}) if solver.merge_premises else None
        if merged is not None:
            # the merged premises' problem first: a fraction of the rules; its solution is
            # kept only if every full vertex passes the check, and its verdicts certify nothing
            problem, merge = merged
            zs = ", ".join(f"z{k + 1}" for k in merge.premises)

            def solve_merged(problem=problem, merge=merge):
                values, info = problem.attempt(solver)
                status = info.status if values is not None else f"merged: {info.status}"
                return _expanded(values, merge), dataclasses.replace(info, status=status)

            label = f"c×1, {zs} merged ({len(merge.groups)} of {len(aug.A)} rules)"
            yield label, base | {"name": name}, solve_merged
        for k, mult in enumerate(ladder):
            if k == 1 and base["lqr"]:
                # The first normalisation failed: before the others (each as costly, and an
                # infeasible strip makes every one of them run to the iteration limit), ask the
                # cheap necessary condition whether any cost can succeed.
                raise_if_region_infeasible()
            data = _problem_data(
                aug, variant, weights, region, cost_scale=base["c"] * mult, rule_names=rule_names
            )
            data["name"] = name
            problem, _ = _problem(data, rule_names)
            problems.append(problem)
            yield f"c×{mult:g}", data, lambda problem=problem: problem.attempt(solver)

    def check(values, data):
        K, Yv, gamma = _gains(values, data, len(aug.A))
        ver = verify_pdc_gains(
            aug, K, Yv, gamma, variant, weights, region, solver.eps, rule_names, data["c"]
        )
        return (K, Yv, gamma, data), ver

    result, info, ver, log = first_verified(attempts(), check)
    if ver is not None:
        K, Yv, gamma, data = result
        if variant.objective == "centre":
            K, Yv, gamma, info, ver = _centre_design(label, setting, data, K, Yv, info)
        return _design(name, aug, variant, data, K, Yv, gamma, info, ver)
    if not log.certified and base["lqr"] and not region_checked:
        raise_if_region_infeasible()  # no certificate from the LQR problem: try the smaller one
    # A solution came back but none passes the independent check: refuse it (numerical).
    log.raise_if_refused(label, hint=problems[-1].hint)
    try:
        problems[-1].raise_failure(solver, log.infos)
    except InfeasibleError as exc:
        if not base["lqr"]:  # this variant's problem is the stability-and-region one
            verdicts[key] = (exc.group, exc.suggestion)
        raise
    raise AssertionError("unreachable")  # raise_failure always raises


def strip_probe(
    aug: AugmentedModel,
    weights: Weights,
    alpha: float,
    solver: SolverOptions,
    rule_names: list[str],
    variant: PDCVariant | None = None,
    keep: dict | None = None,
) -> Callable[[float], tuple[str, str]]:
    """``probe(beta) -> (verdict, detail)`` for :func:`~tiago_ftc.synthesis.regions.bisect_region`.

    One probe solves the stability-and-strip LMIs of ``aug`` (the ``stable`` tuning: a
    necessary condition of every tuning on the same model, homogeneous in (Y, W)) and
    re-checks the solution in NumPy: ``verified``, ``infeasible`` with a certificate, or
    ``numerical``. β is a cvxpy Parameter: the problem is canonicalised once for the whole
    search, and each probe only solves it again. ``variant`` gives the condition set (the
    quadratic one without it). ``keep``, when given, receives every verified solution by β
    (for :func:`probe_design`: the ``stable`` tuning's design is that solution).
    """
    stable = _stable(variant or PDCVariant(tuning="stable"))
    beta = cp.Parameter(name="beta")
    data = _problem_data(
        aug, stable, weights, Region(alpha=alpha, beta=alpha - 0.5), rule_names=rule_names
    )
    n, m = data["B_s"].shape
    variables = _lyapunov_variables(data)
    variables |= {f"W{i}": cp.Variable((m, n)) for i in range(len(aug.A))}
    lmis = _data_lmis(data | {"region": _Strip(alpha, beta)}, rule_names)
    problem = LMIProblem("stability and strip", variables, lmis, _trace_objective(variables, n))
    # the merged premises' problem settles the probes it verifies, until one it does not:
    # a search that goes on past that probe is near the edge, where the full problem decides
    merged = (
        _merged_problem(data | {"region": _Strip(alpha, beta), "name": "stability and strip"})
        if solver.merge_premises and not data["nonphysical"]
        else None
    )
    live = merged is not None
    # a few rules' problem first (regions.corner_subset): its certificate is the full one's
    corners = _corner_problem(data, rule_names, _Strip(alpha, beta))
    sub_feasible = -np.inf  # the largest β the corners did not refute: they cannot below

    def refuted(b: float) -> str | None:
        """The corner rules' certificate at β, if they give one."""
        nonlocal sub_feasible
        if corners is None or b <= sub_feasible:
            return None
        certificate, feasible = _corner_verdict(*corners, len(aug.A), solver)
        if feasible:
            sub_feasible = b
        return certificate

    def verified_merged(region: Region):
        """The merged premises' solution, when every full vertex passes the check."""
        mproblem, merge = merged
        mvalues, info = mproblem.attempt(solver)
        values = _expanded(mvalues, merge)
        if values is None:
            return None
        K, Yv, _ = _gains(values, data, len(aug.A))
        ver = verify_pdc_gains(aug, K, Yv, None, stable, weights, region, solver.eps, rule_names)
        return (K, Yv, info, ver) if ver.verified else None

    def probe(b: float) -> tuple[str, str]:
        nonlocal live
        beta.value = float(b)
        region = Region(alpha=alpha, beta=b)
        certificate = refuted(b)
        if certificate is not None:
            return INFEASIBLE, certificate
        # a verified merged solution settles the probe; anything else asks the full problem,
        # whose verdict is the certificate
        found = verified_merged(region) if live else None
        live = found is not None
        if found is not None:
            if keep is not None:
                keep[float(b)] = found
            return VERIFIED, f"{found[2].status}, {len(merged[1].groups)} of {len(aug.A)} rules"
        values, info = problem.attempt(solver)
        if values is None:
            verdict = INFEASIBLE if problem.certified_infeasible(info) else NUMERICAL
            return verdict, info.status
        K, Yv, _ = _gains(values, data, len(aug.A))
        ver = verify_pdc_gains(aug, K, Yv, None, stable, weights, region, solver.eps, rule_names)
        if ver.verified:
            if keep is not None:
                keep[float(b)] = (K, Yv, info, ver)
            return VERIFIED, info.status
        return NUMERICAL, f"{info.status}, check fails in {', '.join(ver.failing_groups)}"

    return probe


def _corner_problem(data: dict, rule_names: list[str], region) -> tuple[LMIProblem, int] | None:
    """The stability-and-region LMIs of ``data`` on the corner rules only
    (:func:`~tiago_ftc.synthesis.regions.corner_subset`; quadratic, standard form), and their
    number; None when the model has no such subset. Its constraints are a subset of the full
    problem's over a subset of its variables: its certificate of infeasibility is the full
    problem's."""
    if data["lyapunov"] is not None or data["E_s"] is not None or data["nonphysical"]:
        return None
    subset = corner_subset(data["A_s"])
    if subset is None:
        return None
    sub = data | {"A_s": data["A_s"][list(subset)], "region": region}
    n, m = data["B_s"].shape
    variables = _lyapunov_variables(sub) | {
        f"W{j}": cp.Variable((m, n)) for j in range(len(subset))
    }
    lmis = _data_lmis(sub, [rule_names[i] for i in subset])
    problem = LMIProblem(
        "stability and region (corner rules)", variables, lmis, _trace_objective(variables, n)
    )
    return problem, len(subset)


def _corner_verdict(
    problem: LMIProblem, k: int, n_rules: int, solver: SolverOptions
) -> tuple[str | None, bool]:
    """Solve :func:`_corner_problem`'s problem: ``(certificate, feasible)``, the certificate's
    description when it is one (else None) and whether a solution came back."""
    values, info = problem.attempt(solver)
    if problem.certified_infeasible(info):
        return f"{info.status} on {k} of {n_rules} rules", False
    return None, values is not None


def corner_certificate(
    aug: AugmentedModel,
    variant: PDCVariant,
    region: Region,
    rule_names: list[str],
    *,
    weights: Weights,
    solver: SolverOptions,
) -> str | None:
    """The corner rules' certificate that ``variant``'s stability-and-region problem on
    ``aug`` is infeasible in ``region`` (one solve on a few rules), or None: not refuted there
    (or no corner subset). A cheap refutation only: None proves nothing."""
    data = _problem_data(aug, _stable(variant), weights, region, rule_names=rule_names)
    corners = _corner_problem(data, rule_names, region)
    return None if corners is None else _corner_verdict(*corners, len(aug.A), solver)[0]


def is_probe_problem(variant: PDCVariant) -> bool:
    """Whether a variant's own problem is a strip probe's (:func:`strip_probe`): the
    ``stable`` tuning with its strip and nothing else, so a verified probe is its design."""
    # the integral states are the augmented model's, which the probe shares by construction
    plain = variant.model_copy(update={"integral": True, "integral_convention": None})
    return plain == _stable(variant)


def probe_design(
    name: str,
    aug: AugmentedModel,
    variant: PDCVariant,
    weights: Weights,
    region: Region,
    rule_names: list[str],
    solution: tuple,
) -> PDCDesign:
    """The design of a :func:`is_probe_problem` variant from the verified probe ``solution``
    (``strip_probe``'s ``keep`` entry at ``region.beta``): verified by the probe already."""
    K, Yv, info, ver = solution
    data = _problem_data(aug, variant, weights, region, rule_names=rule_names)
    note = f"strip probe at beta {region.beta:g}: {info.status}, verified"
    info = dataclasses.replace(info, attempts=[note])
    return _design(name, aug, variant, data, K, Yv, None, info, ver)


#: What certifies an infeasible region, per condition set.
_NO_LYAPUNOV = {
    "quadratic": "no common Lyapunov matrix",
    "nonquadratic": "no fuzzy Lyapunov matrix (over these premises)",
}


def _stable(variant: PDCVariant) -> PDCVariant:
    """The stability-and-region problem of a variant: its conditions, no cost, strip on."""
    return PDCVariant(
        tuning="stable",
        strip=variant.strip,
        conditions=variant.conditions,
        lyapunov_premises=variant.lyapunov_premises,
        ts_form=variant.ts_form,
    )


@dataclass(frozen=True)
class _Strip:
    """A strip whose β is a cvxpy Parameter (what :func:`pdc_lmis` reads of a region)."""

    alpha: float
    beta: object


def _design(
    name: str,
    aug: AugmentedModel,
    variant: PDCVariant,
    data: dict,
    K: np.ndarray,
    Yv: np.ndarray,
    gamma: float | None,
    info: SolveInfo,
    ver: Verification,
) -> PDCDesign:
    """The :class:`PDCDesign` of verified gains."""
    E = aug.E if aug.E is not None else [np.eye(aug.n_x)] * len(K)
    poles = np.array(
        [np.linalg.eigvals(np.linalg.solve(E[i], aug.A[i] - aug.B @ K[i])) for i in range(len(K))]
    )
    n, m = data["B_s"].shape
    Q, R = (data["Q"], data["R"]) if data["lqr"] else (np.zeros(n), np.zeros(m))
    return PDCDesign(
        name=name,
        K=K,
        Y=Yv,
        S=data["S"],
        S_u=data["S_u"],
        Q=Q,
        R=R,
        cost_scale=data["c"],
        gamma=gamma,
        poles=poles,
        info=info,
        verification=ver,
        integral=aug.integral,
        region=data["region"],
        integral_gain=aug.integral_gain,
        objective=variant.objective,
        conditions=variant.conditions,
        lyapunov_vertex=None if data["lyapunov"] is None else data["lyapunov"].vertex,
        lyapunov_premises=None if data["lyapunov"] is None else data["lyapunov_keys"],
    )


@dataclass(frozen=True)
class _Setting:
    """What one variant's synthesis is posed on (the arguments of :func:`synthesize_pdc`)."""

    aug: AugmentedModel
    variant: PDCVariant
    weights: Weights
    region: Region
    solver: SolverOptions
    rule_names: list[str]


def _centre_design(
    label: str, st: _Setting, data: dict, K: np.ndarray, Yv: np.ndarray, info: SolveInfo
) -> tuple[np.ndarray, np.ndarray, float, SolveInfo, Verification]:
    """Eq. 4.6 as printed: the analytic centre of the LQR and region LMIs and of ``Y ≻ 0``.

    The printed bound ``[[γI, 0], [0, Y]] ≻ 0`` ("assuming zero initial state") does not couple
    γ to Y, so minimising γ constrains nothing and an interior-point solver ends at the analytic
    centre of the remaining LMIs. It is computed by Newton's method on their log-det barrier,
    started from the verified γ solution (strictly feasible, if barely); γ is then reported as
    the bound this design achieves, the smallest with ``[[γI, I], [I, Y]] ⪰ 2εI``.
    """
    aug, solver = st.aug, st.solver
    S, S_u = data["S"], data["S_u"]
    lmis = [c for c in _data_lmis(data, st.rule_names) if c.group != "gamma"]
    lmis.append(LMI("gamma", "Y (printed [[γI, 0], [0, Y]])", lambda v, bm: v["Y"]))
    start = {"Y": Yv} | {
        f"W{i}": (np.diag(1 / S_u) @ K[i] @ np.diag(S)) @ Yv for i in range(len(K))
    }
    t0 = time.perf_counter()
    try:
        values, centre = analytic_centre(lmis, start, symmetric={"Y"})
    except ValueError as exc:
        raise NumericalError(
            str(exc), problem=label, suggestion="use objective: gamma for this variant"
        ) from exc
    dt = time.perf_counter() - t0
    if not centre.converged:
        raise NumericalError(
            f"the analytic centre did not converge: Newton decrement {centre.decrement:.2g} "
            f"after {centre.iterations} steps",
            problem=label,
            suggestion="use objective: gamma for this variant, or a wider region",
        )
    values["gamma"] = np.asarray(_gamma_bound(values["Y"], solver.eps))
    K, Yv, gamma = _gains(values, data, len(aug.A))
    ver = verify_pdc_gains(
        aug, K, Yv, gamma, st.variant, st.weights, st.region, solver.eps, st.rule_names, data["c"]
    )
    ver.raise_if_failed(label, "analytic centre")
    note = f"analytic centre: {centre.iterations} Newton steps, decrement {centre.decrement:.1e}"
    info = dataclasses.replace(
        info, solve_time_s=info.solve_time_s + dt, attempts=[*info.attempts, note]
    )
    return K, Yv, gamma, info, ver


def _gamma_bound(Y: np.ndarray, eps: float) -> float:
    """Smallest γ with ``[[γI, I], [I, Y]] ⪰ 2εI``: ``(γ − 2ε)(λ − 2ε) ≥ 1`` for every
    eigenvalue λ of Y, i.e. ``γ = 2ε + 1/(λ_min(Y) − 2ε)``."""
    lam = float(np.linalg.eigvalsh(Y).min())
    return 2 * eps + 1.0 / (lam - 2 * eps)


def _varying_premises(E: np.ndarray) -> tuple[int, ...]:
    """The premises whose two corners give different vertex matrices ``E`` (n_rules, n, n)."""
    p = int(round(np.log2(len(E))))
    bits = corner_bits(p)
    return tuple(j for j in range(p) if np.abs(E[bits[:, j] == 1] - E[bits[:, j] == 0]).max() > 0)


def _data_lmis(data: dict, rule_names: list[str]) -> list[LMI]:
    """The LMIs of one set of problem data: the same list is solved and verified."""
    if data.get("E_s") is not None:
        return descriptor_lmis(
            data["A_s"],
            data["B_s"],
            data["E_s"],
            rule_names,
            data["e_part"],
            data["lqr"],
            data["region"],
            data["Qh"],
            data["Rinv"],
            nonquadratic=data["lyapunov"] is not None,
        )
    if data["lyapunov"] is not None:
        return nonquadratic_lmis(
            data["A_s"],
            data["B_s"],
            rule_names,
            data["lyapunov"],
            data["lqr"],
            data["region"],
            data["Qh"],
            data["Rinv"],
        )
    return pdc_lmis(
        data["A_s"],
        data["B_s"],
        rule_names,
        data["lqr"],
        data["region"],
        data["Qh"],
        data["Rinv"],
        envelope=data["envelope"],
    )


def _problem(data: dict, rule_names: list[str]) -> tuple[LMIProblem, dict]:
    """The cvxpy problem of one set of problem data (scaled coordinates)."""
    n, m = data["B_s"].shape
    variables = _lyapunov_variables(data)
    variables |= {f"W{i}": cp.Variable((m, n)) for i in range(len(data["A_s"]))}
    if data["lqr"]:
        variables["gamma"] = cp.Variable()
    lmis = _data_lmis(data, rule_names)
    objective = variables["gamma"] if data["lqr"] else _trace_objective(variables, n)
    hint = "looser envelope bounds" if data["envelope"] is not None else ""
    problem = LMIProblem(
        f"pdc:{data['name']}", variables, lmis, objective, hint=hint, remedies=_remedies(data)
    )
    return problem, variables


#: A premise is merged (:func:`merged_premises`) when its change of the vertices is at most
#: this fraction of the largest premise's and of rank one to this fraction.
MERGE_RATIO = 1e-2
#: How much wider than the measured change a merged premise's perturbation is posed: it also
#: covers what its rank-one part and the mean over the other premises leave out.
MERGE_INFLATION = 1.5


@dataclass(frozen=True)
class Merge:
    """Vertices with some premises merged into perturbations (:func:`merged_premises`).

    Attributes
    ----------
    premises : tuple of int
        The merged premises (0-based).
    groups : tuple of tuple of int
        The full rules each reduced rule stands for (those differing only in merged premises).
    mid : (r, n, n) ndarray
        Each reduced rule's vertex: the mean of its group's.
    u, v : (r, q, n) ndarray
        Merged premise k of reduced rule j moves its vertex by ``δ u[j, k] v[j, k]ᵀ``, |δ| ≤ 1.
    """

    premises: tuple[int, ...]
    groups: tuple[tuple[int, ...], ...]
    mid: np.ndarray
    u: np.ndarray
    v: np.ndarray


def merged_premises(A: np.ndarray) -> Merge | None:
    """The premises of the vertices ``A`` (n_rules, n, n) whose effect is small enough to be a
    perturbation instead of a split of every rule, or None when there is none.

    Premise k's effect is half the mean difference between the vertices at its upper and lower
    bound; it is merged when its largest singular value is at most :data:`MERGE_RATIO` of the
    largest premise's and its second at most that fraction of its first (rank one). The gains
    then do not depend on it, and each reduced rule's LMIs carry one multiplier per merged
    premise (Petersen's lemma: ``L + δ(UᵀV + VᵀU) ⪰ 0`` for all |δ| ≤ 1 if
    ``[[L − λUᵀU, Vᵀ], [V, λ]] ⪰ 0``). The vertices are ZOH-discretised, so a premise's change is
    neither exactly of rank one nor the same at every corner: the perturbation is posed
    :data:`MERGE_INFLATION` times wider, and a design is kept only when every full vertex's LMIs
    pass the NumPy check (:func:`synthesize_pdc`).
    """
    N = len(A)
    p = int(round(np.log2(N)))
    if N < 2 or 2**p != N:
        return None
    bits = corner_bits(p)
    sv = premise_effects(A)
    top = max(s[0] for s in sv)
    merged = tuple(
        k for k, s in enumerate(sv) if s[0] <= MERGE_RATIO * top and s[1] <= MERGE_RATIO * s[0]
    )
    if not merged or len(merged) == p:
        return None
    keep = [k for k in range(p) if k not in merged]
    by_key: dict[tuple, list[int]] = {}
    for i in range(N):
        by_key.setdefault(tuple(bits[i, keep]), []).append(i)
    groups = tuple(tuple(g) for g in by_key.values())
    mid, us, vs = [], [], []
    for g in groups:
        G = np.array(g)
        mid.append(A[G].mean(axis=0))
        u_j, v_j = [], []
        for k in merged:
            hi, lo = G[bits[G, k] == 1], G[bits[G, k] == 0]
            U, sig, Vt = np.linalg.svd((A[hi].mean(axis=0) - A[lo].mean(axis=0)) / 2)
            r = np.sqrt(sig[0])
            u_j.append(U[:, 0] * r * MERGE_INFLATION)
            v_j.append(Vt[0] * r)
        us.append(u_j)
        vs.append(v_j)
    return Merge(merged, groups, np.array(mid), np.array(us), np.array(vs))


def _merged_problem(data: dict) -> tuple[LMIProblem, Merge] | None:
    """The LMI problem of ``data`` (quadratic, standard form, no envelope) on the reduced
    rules of :func:`merged_premises`, or None when nothing merges. Solved only: its solution
    is checked on every full vertex (:func:`verify_pdc_gains`), and its verdicts certify
    nothing of the full problem."""
    if data["lyapunov"] is not None or data.get("E_s") is not None or data["envelope"] is not None:
        return None
    merge = merged_premises(data["A_s"])
    if merge is None:
        return None
    B, lqr, region = data["B_s"], data["lqr"], data["region"]
    n, m = B.shape
    q = len(merge.premises)
    Z = np.zeros
    variables = {"Y": cp.Variable((n, n), symmetric=True)}
    variables |= {f"W{j}": cp.Variable((m, n)) for j in range(len(merge.groups))}
    kinds = ["lqr" if lqr else "stability"] + (["strip-upper", "strip-lower"] if region else [])
    variables |= {f"lam{j}-{g}": cp.Variable(q) for j in range(len(merge.groups)) for g in kinds}
    if lqr:
        variables["gamma"] = cp.Variable()
    closed_loop = _closed_loop(merge.mid, B)  # reduced rule j's A_j Y − B W_j

    def robust(L, lam, U, V):
        """``[[L − Σ λ_k U_kᵀU_k, Vᵀ], [V, diag λ]]``: U rows constant, V rows affine in Y."""
        UU = sum(lam[k] * np.outer(U[k], U[k]) for k in range(q))
        Vs = cp.vstack(V)
        return cp.bmat([[L - UU, Vs.T], [Vs, cp.diag(lam)]])

    def block(v, j, group):
        Y, W, lam = v["Y"], v[f"W{j}"], v[f"lam{j}-{group}"]
        M = closed_loop(v, j)
        u, w = merge.u[j], merge.v[j]
        if group in ("lqr", "stability"):  # M sits below the first block row
            pad = 2 * n + m if lqr else n
            U = [np.r_[Z(n), u[k], Z(pad - n)] for k in range(q)]
            V = [cp.hstack([w[k] @ Y, Z(pad)]) for k in range(q)]
            if lqr:
                L = _lqr_block(cp.bmat, Y, M, W, Y, data["Qh"], data["Rinv"])
            else:
                L = cp.bmat([[Y, M.T], [M, Y]])
            return robust(L, lam, U, V)
        a, b = region.alpha, region.beta
        L = 2 * a * Y - M - M.T if group == "strip-upper" else M + M.T - 2 * b * Y
        return robust(L, lam, list(u), [w[k] @ Y for k in range(q)])

    lmis = [_scale_lmi(lqr, n)]
    for j in range(len(merge.groups)):
        for g in kinds:
            lmis.append(LMI(g, f"{g}[merged {j}]", lambda v, bm, j=j, g=g: block(v, j, g)))
    objective = variables["gamma"] if lqr else _trace_objective(variables, n)
    return LMIProblem(f"pdc:{data['name']} (merged premises)", variables, lmis, objective), merge


def _expanded(values: dict | None, merge: Merge) -> dict | None:
    """A merged problem's solution on the full rules: each rule the gain of its group."""
    if values is None:
        return None
    out = {"Y": values["Y"]} | ({"gamma": values["gamma"]} if "gamma" in values else {})
    for j, g in enumerate(merge.groups):
        out |= {f"W{i}": values[f"W{j}"] for i in g}
    return out


def _lyapunov_variables(data: dict) -> dict:
    """``Y`` (quadratic) or ``Y0 … Y{r−1}`` (nonquadratic), symmetric n×n cvxpy variables."""
    n = data["B_s"].shape[0]
    part = data["lyapunov"]
    if part is None:
        return {"Y": cp.Variable((n, n), symmetric=True)}
    return {f"Y{c}": cp.Variable((n, n), symmetric=True) for c in range(part.n_vertices)}


def _trace_objective(variables: dict, n: int):
    """The stability problem's objective: the mean trace of its Lyapunov matrices."""
    if "Y" in variables:
        # the quadratic problem's objective exactly as before: the same canonicalisation, so
        # the same solutions bit for bit (the thesis batch's designs)
        return cp.trace(variables["Y"]) / n
    Ys = [v for k, v in variables.items() if k.startswith("Y")]
    return cp.sum([cp.trace(Y) for Y in Ys]) / (n * len(Ys))


def _remedies(data: dict) -> dict[str, str]:
    """Per constraint group, the config value that relaxes it (said with a certificate)."""
    out = {}
    if data.get("nonphysical"):
        out["stability"] = (
            f"{data['nonphysical']} of the TS model's {data['n_rules']} vertices are no "
            "mechanical plant (their inverse mass matrix, combined from independent premise "
            "ranges, is indefinite) and share no Lyapunov matrix with the others: narrower "
            "position limits shrink the premises' ranges and may make them physical (iCub's "
            "neck: tilt ±10° instead of ±55°); `tiago-ftc model` lists them"
        )
    region = data["region"]
    if region is not None:
        # The certificate is for the strip as a whole with the rest; which bound the
        # localisation names depends on the order the groups are added, so both are said.
        a, b = region.alpha, region.beta
        out["strip-lower"] = (
            f"widen the strip: lower region.beta (now {b:g}; no pole may be faster than "
            f"Re z = beta) or raise region.alpha (now {a:g})"
        )
        out["strip-upper"] = (
            f"widen the strip: raise region.alpha (now {a:g}) towards 1 (every pole must lie "
            f"left of it, i.e. be at least that fast) or lower region.beta (now {b:g})"
        )
    if data["envelope"] is not None:
        bounds = "a smaller step_deg, larger velocity_rad_s / input_Nm"
        for g in ("envelope", "velocity-bound", "input-bound"):
            out[g] = f"loosen variants.{data['name']}.envelope ({bounds})"
    return out


def _gains(values: dict, data: dict, n_rules: int) -> tuple[np.ndarray, np.ndarray, float | None]:
    """Physical gains K_i, the scaled Y and γ from a solution in scaled coordinates."""
    S, S_u = data["S"], data["S_u"]
    part = data["lyapunov"]
    if part is None:
        Yv = values["Y"]
        Yinv = [np.linalg.inv(Yv)] * n_rules
    else:  # vertex gains K_i = W_i Y_{c(i)}⁻¹: the non-PDC law at rule i's vertex
        Yv = np.array([values[f"Y{c}"] for c in range(part.n_vertices)])
        inv = [np.linalg.inv(Y) for Y in Yv]
        Yinv = [inv[c] for c in part.vertex]
    K = np.array(
        [np.diag(S_u) @ values[f"W{i}"] @ Yinv[i] @ np.diag(1 / S) for i in range(n_rules)]
    )
    gamma = float(values["gamma"]) if data["lqr"] else None
    return K, Yv, gamma


def _problem_data(
    aug: AugmentedModel,
    variant: PDCVariant,
    weights: Weights,
    region: Region,
    cost_scale: float | None = None,
    rule_names: list[str] | None = None,
    normalisation: str = "dare",
) -> dict:
    """Scaled vertices, normalised weights and the region of one variant (deterministic).

    ``cost_scale`` is the normalisation c of Q and R in scaled coordinates; None estimates it
    from one vertex's DARE solution as ``normalisation`` says (:func:`cost_scale_estimate`).
    ``rule_names`` name the premises of ``variant.lyapunov_premises`` (``conditions:
    nonquadratic``).
    """
    S, S_u = pdc_scaling(weights, aug.integral, aug.joints)
    A_s = np.array([np.diag(1 / S) @ Ai @ np.diag(S) for Ai in aug.A])
    B_s = np.diag(1 / S) @ aug.B @ np.diag(S_u)
    E_s = e_part = None
    if aug.E is not None:  # the descriptor form: E in the same coordinates
        E_s = np.array([np.diag(1 / S) @ Ei @ np.diag(S) for Ei in aug.E])
        e_part = lyapunov_partition(len(aug.E), _varying_premises(E_s))
    lqr = variant.tuning != "stable"
    part = None
    if variant.conditions == "nonquadratic":
        # on the descriptor form Y(z) follows E(z): the mass matrix's premises (descriptor_lmis)
        part = (
            e_part
            if e_part is not None
            else lyapunov_partition(
                len(aug.A), _lyapunov_premises(A_s, variant.lyapunov_premises, rule_names)
            )
        )
    # velocity rows and filter-torque columns (two joints, or a one-joint bench)
    rows = [i for i, n in enumerate(aug.state_names) if n.startswith("dtheta")]
    cols = [i for i, n in enumerate(aug.state_names) if n.startswith("tau")]
    out = {
        "name": "",
        "lyapunov": part,
        "lyapunov_keys": None
        if part is None
        else [_premise_keys(rule_names)[j] for j in part.premises],
        # vertices whose input block (Ts·M⁻¹ where the premises' corners combine) is no
        # mechanical plant: said with an infeasibility certificate (docs/robots.md)
        "nonphysical": (
            sum(nonphysical_input_block(Ai[np.ix_(rows, cols)]) for Ai in aug.A)
            if aug.E is None  # descriptor: the mass matrix itself, E's velocity block
            else sum(nonphysical_input_block(Ei[np.ix_(rows, rows)]) for Ei in aug.E)
        )
        if rows and len(rows) == len(cols)
        else 0,
        "n_rules": len(aug.A),
        "S": S,
        "S_u": S_u,
        "A_s": A_s,
        "B_s": B_s,
        "E_s": E_s,
        "e_part": e_part,
        "lqr": lqr,
        "c": 1.0,
        "Qh": None,
        "Rinv": None,
        "Q": None,
        "R": None,
        "region": region if variant.strip else None,
        "envelope": None
        if variant.envelope is None
        else envelope_data(variant.envelope, S, S_u, aug.integral, aug.joints),
    }
    if lqr:
        Q, R = pdc_weights(variant.tuning, weights, aug.integral, aug.joints)
        Q_s, R_s = Q * S**2, R * S_u**2
        c = cost_scale
        if c is None:
            # of the explicit vertex E⁻¹A, E⁻¹B in the descriptor form
            A0, B0 = (
                (A_s[0], B_s)
                if E_s is None
                else (np.linalg.solve(E_s[0], A_s[0]), np.linalg.solve(E_s[0], B_s))
            )
            alpha = region.alpha if variant.strip and normalisation == "region-dare" else None
            c = cost_scale_estimate(A0, B0, Q_s, R_s, alpha)
        out |= {"c": c, "Qh": np.sqrt(c * Q_s), "Rinv": 1.0 / (c * R_s), "Q": Q, "R": R}
    return out


#: The γ a ``region-dare`` normalisation aims at: the solves that stalled on 32-rule heads had
#: γ ≳ 1 at the end (docs/synthesis.md).
REGION_GAMMA = 0.1


def cost_scale_estimate(
    A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: np.ndarray, alpha: float | None = None
) -> float:
    """The normalisation c of an LQR cost (scaled coordinates) that makes the optimal γ O(1).

    Without ``alpha``: ``1/λmax(P)`` of the DARE of ``(A, B, Q, R)`` (``Q``, ``R`` diagonals),
    the unconstrained optimum's cost (``cost_scale: dare``). With ``alpha``: ``γ₀/λmax(P_α)``,
    ``P_α`` the DARE of ``(A/α, B/α)``, whose gain keeps every pole inside ``|z| < α``: the
    price of the strip's upper edge, which the unconstrained estimate misses by up to four
    decades on a head whose slow modes sit near z = 1 (measured within 1.7–2.9× of the strip's
    optimum on two heads); ``γ₀`` is :data:`REGION_GAMMA`. 1 when the DARE has no solution.
    """
    As, Bs = (A, B) if alpha is None else (A / alpha, B / alpha)
    try:
        P = solve_discrete_are(As, Bs, np.diag(Q), np.diag(R))
    except (np.linalg.LinAlgError, ValueError):
        return 1.0
    lam = float(np.linalg.eigvalsh(P).max())
    if not np.isfinite(lam) or lam <= 0:
        return 1.0
    return (1.0 if alpha is None else REGION_GAMMA) / lam


def verify_pdc_gains(
    aug: AugmentedModel,
    K: np.ndarray,
    Y: np.ndarray,
    gamma: float | None,
    variant: PDCVariant,
    weights: Weights,
    region: Region,
    eps: float,
    rule_names: list[str],
    cost_scale: float | None = None,
) -> Verification:
    """Rebuild every LMI of a PDC design from its physical gains ``K`` and ``Y`` and check it.

    Parameters
    ----------
    aug : AugmentedModel
    K : (n_rules, n_u, n_x) ndarray
        Gains in physical units.
    Y : (n_x, n_x) or (n_vertices, n_x, n_x) ndarray
        Scaled Lyapunov matrix, or the vertices of the fuzzy one (``conditions:
        nonquadratic``; ``W_i = K_i Y_{c(i)}`` in scaled units).
    gamma : float or None
        LQR bound (None for the ``stable`` tuning).
    eps : float
        Margin the problem was posed with; blocks pass at ``λ_min ≥ eps/2``.
    cost_scale : float, optional
        The cost normalisation the design was solved with (``PDCDesign.cost_scale``); None
        re-estimates it from the DARE, as the first attempt does.
    """
    data = _problem_data(aug, variant, weights, region, cost_scale, rule_names=rule_names)
    S, S_u = data["S"], data["S_u"]
    lmis = _data_lmis(data, rule_names)
    part = data["lyapunov"]
    if part is None:
        values = {"Y": Y}
        Ys = [Y] * len(K)
    else:
        if Y.shape[0] != part.n_vertices:
            raise ValueError(
                f"{Y.shape[0]} Lyapunov vertices, the conditions have {part.n_vertices}"
            )
        values = {f"Y{c}": Y[c] for c in range(part.n_vertices)}
        Ys = [Y[c] for c in part.vertex]
    values |= {f"W{i}": (np.diag(1 / S_u) @ K[i] @ np.diag(S)) @ Ys[i] for i in range(len(K))}
    if data["lqr"]:
        values["gamma"] = gamma
    return verify_lmis(lmis, values, eps)


def lqr_lmi_gain(
    A: np.ndarray,
    B: np.ndarray,
    Q: np.ndarray,
    R: np.ndarray,
    solver: SolverOptions,
    passes: int = 2,
) -> tuple[np.ndarray, np.ndarray]:
    """Single-model LMI-LQR with a trace objective: the cross-check against the DARE (docs/synthesis.md).

    Minimises ``trace(X)`` subject to ``[[X, I], [I, Y]] ⪰ 0`` (so ``X ⪰ Y⁻¹ = P``) and the LQR
    block of eq. 4.6; at the optimum ``P`` is the stabilising DARE solution.

    Parameters
    ----------
    A : (n, n) ndarray
    B : (n, m) ndarray
    Q : (n, n) ndarray
        Positive definite.
    R : (m, m) ndarray
        Positive definite.
    passes : int
        Solves; after each, Q and R are rescaled by 1/trace(P) so that the next solve sees
        trace(P) ≈ 1 (the gain is invariant to a common scaling of Q and R).

    Returns
    -------
    K : (m, n) ndarray
        ``u = −K x``.
    P : (n, n) ndarray
        ``Y⁻¹`` for the original Q and R.
    """
    c = 1.0
    for _ in range(max(1, passes)):
        K, P_c = _lqr_lmi_once(A, B, c * Q, c * R, solver)
        P = P_c / c  # P scales linearly with a common factor on Q and R
        c = 1.0 / float(np.trace(P))
    return K, P


def _lqr_lmi_once(A, B, Q, R, solver):
    n, m = B.shape
    Qh = np.real(_sqrtm_psd(Q))
    Rinv = np.linalg.inv(R)
    Y = cp.Variable((n, n), symmetric=True)
    X = cp.Variable((n, n), symmetric=True)
    W = cp.Variable((m, n))
    I_n = np.eye(n)
    Z = np.zeros

    def block(v, bm):
        Mi = A @ v["Y"] - B @ v["W"]
        return bm(
            [
                [v["Y"], Mi.T, v["Y"] @ Qh, v["W"].T],
                [Mi, v["Y"], Z((n, n)), Z((n, m))],
                [Qh @ v["Y"], Z((n, n)), I_n, Z((n, m))],
                [v["W"], Z((m, n)), Z((m, n)), Rinv],
            ]
        )

    lmis = [
        LMI("trace", "trace", lambda v, bm: bm([[v["X"], I_n], [I_n, v["Y"]]])),
        LMI("lqr", "lqr", block),
    ]
    problem = LMIProblem("lqr-lmi", {"Y": Y, "X": X, "W": W}, lmis, cp.trace(X))
    values, _ = problem.solve(solver)
    K = values["W"] @ np.linalg.inv(values["Y"])
    return K, np.linalg.inv(values["Y"])


def _sqrtm_psd(Q: np.ndarray) -> np.ndarray:
    w, V = np.linalg.eigh(0.5 * (Q + Q.T))
    return V @ np.diag(np.sqrt(np.clip(w, 0, None))) @ V.T
