"""Observer synthesis: RUIO-TS (docs/synthesis.md, thesis ch. 5.1) and the TS PI observer (docs/synthesis.md).

Both use the disk region D(σ, r) with a common P for all rules, written as the convex LMI

    [[−rP, P N_i − σP], [(P N_i − σP)ᵀ, −rP]] ≺ 0.

For the RUIO the thesis's BMI becomes linear with U = P E and Y_i = P K_i, since
``P N_i = P A_i + U C A_i − Y_i C``; the decoupling ``T R̄ = 0`` becomes ``P R̄ + U C R̄ = 0``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.models import DiskRegion, SolverOptions
from tiago_ftc.synthesis.lmi import (
    LMI,
    DesignPayload,
    LMIProblem,
    SolveInfo,
    Verification,
    cp,
    verify_lmis,
)

__all__ = [
    "RUIODesign",
    "PIODesign",
    "synthesize_ruio",
    "synthesize_pio",
    "pio_designer",
    "ruio_designer",
    "disk_search",
    "ruio_existence",
    "project_decoupling",
    "DECOUPLING_TOL",
]

#: Largest accepted ‖T R̄‖ for exact decoupling.
DECOUPLING_TOL = 1e-9


def disk_remedy(key: str, region: DiskRegion) -> str:
    """What relaxes an observer's disk constraint, naming the config key ``<key>.region``."""
    return (
        f"widen {key}.region (now sigma {region.sigma:g}, r {region.r:g}: poles in "
        f"[{region.sigma - region.r:.3g}, {region.sigma + region.r:.3g}]), a larger r with "
        "sigma + r < 1"
    )


def _disk_block(P, PN, region: DiskRegion, bm):
    r, s = region.r, region.sigma
    X = PN - s * P
    # Negated so that every LMI in the project reads "block ⪰ eps·I".
    return -bm([[-r * P, X], [X.T, -r * P]])


def _observer_lmis(n: int, rule_names: list[str], PN, region) -> list[LMI]:
    """``P ⪰ I`` and every rule's disk LMI, ``PN(v, i)`` the rule's ``P N_i``."""
    lmis = [LMI("positivity", "P>=I", lambda v, bm: v["P"] - np.eye(n))]
    for i, rn in enumerate(rule_names):
        lmis.append(
            LMI(
                "disk",
                f"disk[{rn}]",
                lambda v, bm, i=i: _disk_block(v["P"], PN(v, i), region, bm),
            )
        )
    return lmis


@dataclass(frozen=True)
class RUIODesign(DesignPayload):
    """A verified RUIO-TS (eq. 5.4): ``ν⁺ = Σh(N_i ν + G_i u + L_i y)``, ``x̂ = ν − E y``.

    Attributes
    ----------
    E : (4, 3) ndarray
    T : (4, 4) ndarray
        ``I + E C``.
    K : (n_rules, 4, 3) ndarray
    N, G, L : (n_rules, 4, 4), (n_rules, 4, 2), (n_rules, 4, 3) ndarray
    P : (4, 4) ndarray
    R : (4, 1) ndarray or (n_rules, 4, 1)
        Fault direction(s) used.
    decoupling_residual : float
        ``max_i ‖T R_i‖`` (2-norm).
    poles : (n_rules, 4) complex ndarray
        Eigenvalues of ``N_i``.
    """

    E: np.ndarray
    T: np.ndarray
    K: np.ndarray
    N: np.ndarray
    G: np.ndarray
    L: np.ndarray
    P: np.ndarray
    R: np.ndarray
    fault_direction: str
    decoupling_residual: float
    poles: np.ndarray
    region: DiskRegion
    info: SolveInfo
    verification: Verification

    _MODELS = {"region": DiskRegion}

    @property
    def max_pole_modulus(self) -> float:
        """Largest |λ(N_i)|."""
        return float(np.abs(self.poles).max())


@dataclass(frozen=True)
class PIODesign(DesignPayload):
    """A verified TS PI observer on ``x_a = [x; f]``: ``x̂_a⁺ = Σh(A_a,i x̂_a + B_a,i u + L_i(y − C_a x̂_a))``.

    Attributes
    ----------
    L : (n_rules, 6, 3) ndarray
    P : (6, 6) ndarray
    A_a, B_a, C_a : the augmented model the gains belong to.
    poles : (n_rules, 6) complex ndarray
        Eigenvalues of ``A_a,i − L_i C_a``.
    """

    L: np.ndarray
    P: np.ndarray
    A_a: np.ndarray
    B_a: np.ndarray
    C_a: np.ndarray
    poles: np.ndarray
    region: DiskRegion
    info: SolveInfo
    verification: Verification

    _MODELS = {"region": DiskRegion}

    @property
    def max_pole_modulus(self) -> float:
        """Largest |λ|."""
        return float(np.abs(self.poles).max())


def ruio_existence(A: np.ndarray, C: np.ndarray, R: np.ndarray) -> dict:
    """Existence conditions of the UIO (thesis eq. 5.3).

    ``rank(C R) = rank(R)`` (decoupling is solvable), and, with the minimum-norm decoupling
    ``E = −R (CR)⁺``, the pairs ``(T A_i, C)`` must be detectable. Reports the ranks.

    Parameters
    ----------
    A : (n_rules, n, n) ndarray
    C : (p, n) ndarray
    R : (n, q) ndarray

    Returns
    -------
    dict
        ``rank_R``, ``rank_CR``, ``decouplable``, ``observability_ranks`` (of (T A_i, C)),
        ``detectable`` (every unobservable mode of (T A_i, C) strictly inside the unit circle),
        ``exists``.
    """
    rank_R = int(np.linalg.matrix_rank(R))
    CR = C @ R
    rank_CR = int(np.linalg.matrix_rank(CR))
    E = -R @ np.linalg.pinv(CR)
    T = np.eye(A.shape[1]) + E @ C
    n = A.shape[1]
    obs_ranks, detectable = [], True
    for Ai in A:
        TA = T @ Ai
        O = np.vstack([C @ np.linalg.matrix_power(TA, k) for k in range(n)])
        obs_ranks.append(int(np.linalg.matrix_rank(O)))
        for lam in np.linalg.eigvals(TA):
            if abs(lam) >= 1 - 1e-12:
                pbh = np.vstack([lam * np.eye(n) - TA, C])
                if np.linalg.matrix_rank(pbh) < n:
                    detectable = False
    dec = rank_CR == rank_R
    return {
        "rank_R": rank_R,
        "rank_CR": rank_CR,
        "decouplable": dec,
        "observability_ranks": obs_ranks,
        "detectable": detectable,
        "exists": dec and detectable,
    }


def project_decoupling(E: np.ndarray, C: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Smallest correction of E making ``(I + E C) R = 0`` hold to rounding.

    The interior-point solution satisfies the equality only to solver tolerance; the projection
    ``E ← E − (R + E C R)(C R)⁺`` restores it exactly, and the verifier then checks the LMIs
    with the projected E.
    """
    CR = C @ R
    return E - (R + E @ CR) @ np.linalg.pinv(CR)


def synthesize_ruio(
    Ad: np.ndarray,
    Bd: np.ndarray,
    C: np.ndarray,
    R_bar: np.ndarray,
    R_rules: np.ndarray,
    region: DiskRegion,
    solver: SolverOptions,
    rule_names: list[str],
    fault_direction: str = "tilt",
) -> RUIODesign:
    """Convex RUIO-TS synthesis (docs/synthesis.md).

    Parameters
    ----------
    Ad, Bd : (n_rules, 4, 4), (n_rules, 4, 2) ndarray
        Discrete TS vertices (no filter, no integral states).
    C : (3, 4) ndarray
    R_bar : (4, 1) ndarray
        Rule-independent fault direction, exactly decoupled (``tilt`` and ``literal``).
    R_rules : (n_rules, 4, 1) ndarray
        Thesis's rule-dependent directions (``fault_direction="rule-dependent"``: least-squares
        decoupling, minimising ``Σ‖P R_i + U C R_i‖``).
    region : DiskRegion
    solver : SolverOptions
    rule_names : list of str
    fault_direction : {"tilt", "literal", "rule-dependent"}
        Label stored with the design; ``rule-dependent`` decouples ``R_rules`` in the
        least-squares sense, the others ``R_bar`` exactly.

    Raises
    ------
    InfeasibleError
    NumericalError
    """
    designer = ruio_designer(Ad, Bd, C, R_bar, R_rules, rule_names, fault_direction, region)
    return designer(region, solver)


def ruio_designer(
    Ad: np.ndarray,
    Bd: np.ndarray,
    C: np.ndarray,
    R_bar: np.ndarray,
    R_rules: np.ndarray,
    rule_names: list[str],
    fault_direction: str,
    disk,
) -> Callable[..., RUIODesign]:
    """``design(region, solver, diagnose=True)``: :func:`synthesize_ruio`'s problem, posed once
    on ``disk`` (a :class:`DiskRegion`, or :func:`disk_search`'s disk whose radius is a cvxpy
    Parameter) and solved, then verified on ``region``'s numbers, at each call."""
    exact = fault_direction != "rule-dependent"
    n_r, n, _ = Ad.shape
    p = C.shape[0]
    P = cp.Variable((n, n), symmetric=True)
    U = cp.Variable((n, p))
    Ys = {f"Y{i}": cp.Variable((n, p)) for i in range(n_r)}
    variables = {"P": P, "U": U} | Ys

    def PN(v, i):
        return v["P"] @ Ad[i] + v["U"] @ C @ Ad[i] - v[f"Y{i}"] @ C

    def lmis_on(region) -> list[LMI]:
        return _observer_lmis(n, rule_names, PN, region)

    equalities = []
    objective = cp.trace(P) / n
    if exact:
        equalities.append(("decoupling", P @ R_bar + U @ C @ R_bar == 0))
    else:
        objective = sum(cp.norm(P @ Ri + U @ C @ Ri) for Ri in R_rules) + 1e-6 * objective
    problem = LMIProblem(f"ruio-{fault_direction}", variables, lmis_on(disk), objective, equalities)
    Rs = [R_bar] if exact else list(R_rules)

    def design(region: DiskRegion, solver: SolverOptions, diagnose: bool = True) -> RUIODesign:
        lmis = lmis_on(region)
        problem.remedies["disk"] = disk_remedy("ruio", region)

        def recover(values):
            """The observer's matrices from a solution, and the LMIs verified on them."""
            Pv = values["P"]
            Pinv = np.linalg.inv(Pv)
            E = Pinv @ values["U"]
            if exact:
                E = project_decoupling(E, C, R_bar)
            K = np.array([Pinv @ values[f"Y{i}"] for i in range(n_r)])
            T = np.eye(n) + E @ C
            residual = max(float(np.linalg.norm(T @ Ri)) for Ri in Rs)
            used = {"P": Pv, "U": Pv @ E} | {f"Y{i}": Pv @ K[i] for i in range(n_r)}
            extra = {"decoupling": DECOUPLING_TOL - residual} if exact else None
            return (Pv, E, K, T, residual), verify_lmis(lmis, used, solver.eps, extra)

        (Pv, E, K, T, residual), info, ver = problem.solve_checked(
            solver, recover, diagnose=diagnose
        )
        N = np.array([T @ Ad[i] - K[i] @ C for i in range(n_r)])
        G = np.array([T @ Bd[i] for i in range(n_r)])
        L = np.array([K[i] - N[i] @ E for i in range(n_r)])
        poles = np.array([np.linalg.eigvals(Ni) for Ni in N])
        return RUIODesign(
            E=E,
            T=T,
            K=K,
            N=N,
            G=G,
            L=L,
            P=Pv,
            R=R_bar if exact else R_rules,
            fault_direction=fault_direction,
            decoupling_residual=residual,
            poles=poles,
            region=region,
            info=info,
            verification=ver,
        )

    return design


def synthesize_pio(
    A_a: np.ndarray,
    B_a: np.ndarray,
    C_a: np.ndarray,
    region: DiskRegion,
    solver: SolverOptions,
    rule_names: list[str],
) -> PIODesign:
    """TS PI observer gains from the disk LMI with a common P (docs/synthesis.md).

    ``P (A_a,i − L_i C_a) = P A_a,i − Y_i C_a``; ``L_i = P⁻¹ Y_i``.
    """
    return pio_designer(A_a, B_a, C_a, rule_names, region)(region, solver)


def pio_designer(
    A_a: np.ndarray, B_a: np.ndarray, C_a: np.ndarray, rule_names: list[str], disk
) -> Callable[..., PIODesign]:
    """``design(region, solver, diagnose=True)``: :func:`synthesize_pio`'s problem, posed once
    on ``disk`` (as :func:`ruio_designer`'s) and solved, then verified on ``region``, per call."""
    n_r, n, _ = A_a.shape
    p = C_a.shape[0]
    P = cp.Variable((n, n), symmetric=True)
    variables = {"P": P} | {f"Y{i}": cp.Variable((n, p)) for i in range(n_r)}

    def PN(v, i):
        return v["P"] @ A_a[i] - v[f"Y{i}"] @ C_a

    def lmis_on(region) -> list[LMI]:
        return _observer_lmis(n, rule_names, PN, region)

    problem = LMIProblem("pio", variables, lmis_on(disk), cp.trace(P) / n)

    def design(region: DiskRegion, solver: SolverOptions, diagnose: bool = True) -> PIODesign:
        lmis = lmis_on(region)
        problem.remedies["disk"] = disk_remedy("pio", region)

        def recover(values):
            """The observer gains L_i = P⁻¹Y_i, and the LMIs verified on them."""
            Pv = values["P"]
            L = np.array([np.linalg.solve(Pv, values[f"Y{i}"]) for i in range(n_r)])
            used = {"P": Pv} | {f"Y{i}": Pv @ L[i] for i in range(n_r)}
            return (Pv, L), verify_lmis(lmis, used, solver.eps)

        (Pv, L), info, ver = problem.solve_checked(solver, recover, diagnose=diagnose)
        poles = np.array([np.linalg.eigvals(A_a[i] - L[i] @ C_a) for i in range(n_r)])
        return PIODesign(
            L=L,
            P=Pv,
            A_a=A_a,
            B_a=B_a,
            C_a=C_a,
            poles=poles,
            region=region,
            info=info,
            verification=ver,
        )

    return design


@dataclass(frozen=True)
class _Disk:
    """A disk whose radius is a cvxpy Parameter (what the disk LMIs read of a region)."""

    sigma: float
    r: object


def disk_search(build: Callable[[object], Callable[..., object]], sigma: float):
    """``design(region, solver, diagnose=True)`` for the disks of one radius search (centre
    ``sigma``): ``build(disk)`` (:func:`pio_designer`, :func:`ruio_designer`) poses the problem
    once with the radius a cvxpy Parameter, so cvxpy canonicalises it once for the whole search
    and each probe only sets r and solves. Every probe's solution is verified on its own
    radius, as a design posed on that disk would be."""
    radius = cp.Parameter(name="r", nonneg=True)
    design = build(_Disk(sigma, radius))

    def at(region: DiskRegion, solver: SolverOptions, diagnose: bool = True):
        if region.sigma != sigma:
            raise ValueError(f"this search's disks have centre {sigma}, not {region.sigma}")
        radius.value = float(region.r)
        return design(region, solver, diagnose)

    return at
