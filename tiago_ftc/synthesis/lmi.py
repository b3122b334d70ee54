"""LMI building blocks: one description serves the cvxpy problem and the NumPy verifier.

Each constraint is a function ``build(values, bmat) -> matrix`` that must satisfy
``matrix ⪰ eps·I``. With cvxpy variables and ``cp.bmat`` it yields the constraint; with the
recovered NumPy matrices and ``np.block`` the verifier rebuilds the same block independently of
the solver and checks its smallest eigenvalue (docs/synthesis.md: never trust a status alone).
"""

from __future__ import annotations

import dataclasses
import importlib
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tiago_ftc.config.models import SolverOptions
from tiago_ftc.errors import InfeasibleError, NumericalError

__all__ = [
    "DesignPayload",
    "LMI",
    "LMIProblem",
    "SolveInfo",
    "Verification",
    "verify_lmis",
    "first_verified",
    "AttemptLog",
    "sym",
    "analytic_centre",
    "CentreInfo",
    "SOLVER_DEFAULTS",
]

Builder = Callable[[dict[str, Any], Callable], Any]


class _LazyModule:
    """A module imported on first attribute access.

    cvxpy (with SciPy's statistics) takes half a second to import; loading stored designs,
    simulating and every sweep worker never solve anything and should not pay for it.
    """

    def __init__(self, name: str):
        self._name = name
        self._module = None

    def __getattr__(self, attr: str):
        if self._module is None:
            self._module = importlib.import_module(self._name)
        return getattr(self._module, attr)


cp = _LazyModule("cvxpy")

# cvxpy's status strings (cvxpy.settings), spelled out so that checking one imports nothing
_OK = {"optimal", "optimal_inaccurate"}

#: Solver settings used unless ``solver.options`` says otherwise. Clarabel's PSD-cone work is
#: threaded by default; these problems (≈130 variables, 26×26 blocks) are far too small for
#: it: on 2 cores one thread solves the weighted-Bryson design in 0.44 s of CPU against 0.73 s
#: (wall 0.45 against 0.95 s), to the same bits, and leaves the other core to the builds that
#: run beside the synthesis.
SOLVER_DEFAULTS: dict[str, dict[str, float | int | bool]] = {"CLARABEL": {"max_threads": 1}}
#: Statuses that carry a certificate of (primal) infeasibility — Clarabel's "almost infeasible"
#: (cvxpy's infeasible_inaccurate) is a certificate met at its reduced tolerances and is named as
#: such in the message; anything else that is not optimal is a numerical failure and is never
#: reported as infeasibility.
_CERTIFIED_INFEASIBLE = {"infeasible", "infeasible_inaccurate"}
#: The group an infeasibility certificate names when it was not localised (a search's probe).
UNLOCALISED = "unlocalised"


def sym(X):
    """Symmetric part ``(X + Xᵀ)/2`` (cvxpy needs an exactly symmetric expression)."""
    return (X + X.T) / 2


@dataclass(frozen=True)
class LMI:
    """One block constraint ``build(values, bmat) ⪰ eps·I``.

    Attributes
    ----------
    group : str
        Constraint group reported on failure (``lqr``, ``strip-upper``, ``disk`` ...).
    name : str
        Unique label, e.g. ``lqr[z1lo-z2hi]``.
    build : callable
        ``(values: dict, bmat) -> square matrix`` for cvxpy expressions and NumPy arrays alike.
    """

    group: str
    name: str
    build: Builder


@dataclass(frozen=True)
class Verification:
    """Smallest eigenvalue of every LMI block, rebuilt in NumPy.

    Attributes
    ----------
    margins : dict[str, float]
        Per constraint name.
    group_margins : dict[str, float]
        Minimum per group.
    min_margin : float
        Over all blocks.
    threshold : float
        ``eps / 2``: a block passes if its smallest eigenvalue is at least this.
    verified : bool
    failing_groups : list of str
    """

    margins: dict[str, float]
    group_margins: dict[str, float]
    min_margin: float
    threshold: float
    verified: bool
    failing_groups: list[str]

    def raise_if_failed(
        self, problem: str, status: str | None = None, attempts: int = 1, hint: str = ""
    ) -> None:
        """Refuse a solution that fails the check: :class:`NumericalError` naming the first
        failing group, if any.

        A returned solution is never a certificate of infeasibility: the problem may well be
        feasible, the solver's answer is not accurate enough to trust.

        Parameters
        ----------
        problem : str
            Problem label (``pdc:weighted-bryson``, ``ruio`` ...).
        status : str, optional
            What the solver reported, quoted in the message.
        attempts : int
            How many solutions were refused.
        hint : str
            The problem's own first lever, put before the generic suggestion.
        """
        if self.verified:
            return
        g = self.failing_groups[0]
        said = f"solver reported '{status}' but " if status else ""
        tries = f" ({attempts} solutions refused)" if attempts > 1 else ""
        raise NumericalError(
            f"{said}the NumPy check fails in group '{g}': smallest eigenvalue "
            f"{self.group_margins[g]:.3g} < {self.threshold:.3g}{tries}",
            problem=problem,
            suggestion=f"try {hint + ', ' if hint else ''}solver.eps 1e-5 (more room for the "
            "solver's accuracy), another solver (SCS), or a wider region; the problem has not "
            "been shown infeasible",
            failing_group=g,
        )


def verify_lmis(
    lmis: list[LMI], values: dict[str, Any], eps: float, extra: dict[str, float] | None = None
) -> Verification:
    """Rebuild every block with NumPy and check ``λ_min ≥ eps/2``.

    Parameters
    ----------
    lmis : list of LMI
    values : dict
        NumPy values of the decision variables (recomputed from the recovered gains).
    eps : float
        The margin the problem was posed with.
    extra : dict, optional
        Additional named margins (must be ≥ 0 to pass), e.g. ``decoupling: tol - residual``.
    """
    margins: dict[str, float] = {}
    groups: dict[str, float] = {}
    for c in lmis:
        Mx = np.asarray(c.build(values, np.block), dtype=float)
        if not np.all(np.isfinite(Mx)):
            lam = -np.inf
        else:
            lam = float(np.linalg.eigvalsh(0.5 * (Mx + Mx.T)).min())
        margins[c.name] = lam
        groups[c.group] = min(groups.get(c.group, np.inf), lam)
    thr = eps / 2
    failing = [g for g, m in groups.items() if not m >= thr]
    for name, m in (extra or {}).items():
        margins[name] = m
        groups[name] = m
        if not m >= 0:
            failing.append(name)
    finite = [m for n, m in margins.items() if n not in (extra or {})]
    return Verification(
        margins=margins,
        group_margins=groups,
        min_margin=float(min(finite)) if finite else float("nan"),
        threshold=thr,
        verified=not failing,
        failing_groups=failing,
    )


@dataclass
class AttemptLog:
    """What a sequence of solve-and-check attempts gave (:func:`first_verified`).

    Attributes
    ----------
    infos : list of SolveInfo
        Every solve, in order.
    notes : list of str
        One line per attempt (label, status, verdict), for ``SolveInfo.attempts``.
    refused : tuple of (Verification, SolveInfo), optional
        The last solution the check refused.
    n_refused : int
    certified : bool
        A solve returned a certificate of infeasibility (the attempts stopped there).
    """

    infos: list[SolveInfo] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    refused: tuple[Verification, SolveInfo] | None = None
    n_refused: int = 0
    certified: bool = False

    def raise_if_refused(self, problem: str, hint: str = "") -> None:
        """No certificate but a solution was refused: :class:`NumericalError` (its group)."""
        if self.refused is not None and not self.certified:
            ver, info = self.refused
            ver.raise_if_failed(problem, info.status, attempts=self.n_refused, hint=hint)


def first_verified(attempts, check):
    """Try ``attempts`` in turn until a solution passes the independent check.

    Parameters
    ----------
    attempts : iterable of (label, context, solve)
        ``solve() -> (values or None, SolveInfo)``; evaluated lazily, one after the other.
    check : callable
        ``check(values, context) -> (result, Verification)``: recovers what the caller uses
        and verifies the LMIs on it.

    Returns
    -------
    result, info, ver, log
        ``ver`` is None when no solution passed (``result`` and ``info`` too); ``info`` carries
        the total solve time and every attempt's note; ``log`` is the :class:`AttemptLog`.
    """
    log = AttemptLog()
    for label, context, solve in attempts:
        values, info = solve()
        log.infos.append(info)
        if values is None:
            log.notes.append(f"{label}: {info.status}")
            if info.status in _CERTIFIED_INFEASIBLE:
                log.certified = True
                break
            continue
        result, ver = check(values, context)
        if ver.verified:
            log.notes.append(f"{label}: {info.status}, verified")
            total = sum(i.solve_time_s for i in log.infos)
            info = dataclasses.replace(info, solve_time_s=total, attempts=log.notes)
            return result, info, ver, log
        log.notes.append(f"{label}: {info.status}, check fails in {', '.join(ver.failing_groups)}")
        log.refused, log.n_refused = (ver, info), log.n_refused + 1
    return None, None, None, log


#: Margins the strict LMIs are imposed with, in multiples of ε, tried in turn while a returned
#: solution fails the independent check at ε/2 (:meth:`LMIProblem.solve_checked`).
STRICTNESS = (1.0, 10.0, 100.0)


@dataclass(frozen=True)
class SolveInfo:
    """What the solver reported."""

    solver: str
    status: str
    solve_time_s: float
    objective: float | None
    iterations: int | None = None
    attempts: list[str] = field(default_factory=list)


@dataclass
class LMIProblem:
    """A set of LMIs over named cvxpy variables, with an objective and equality constraints.

    Parameters
    ----------
    name : str
        Problem label for messages (``pdc:weighted-bryson``).
    variables : dict[str, cvxpy.Variable]
    lmis : list of LMI
    objective : cvxpy expression
        Minimised.
    equalities : list of (group, cvxpy constraint)
    hint : str
        What to try first when the solver fails without a certificate (the problem's own
        levers), put before the generic suggestion.
    remedies : dict[str, str]
        Per constraint group, the config value that relaxes it; said with a certificate of
        infeasibility localised to that group.
    """

    name: str
    variables: dict[str, Any]
    lmis: list[LMI]
    objective: Any
    equalities: list[tuple[str, Any]] = field(default_factory=list)
    hint: str = ""
    remedies: dict[str, str] = field(default_factory=dict)
    #: cvxpy problems built by :meth:`attempt`, by margin: solved again when the problem's
    #: cvxpy Parameters change, without a second canonicalisation (a region search)
    _built: dict = field(default_factory=dict, repr=False)

    def remedy(self, group: str) -> str:
        """What relaxes ``group`` (empty when the problem names nothing for it)."""
        return self.remedies.get(group, "")

    def _constraints(self, eps: float, groups: set[str] | None = None) -> list:
        cons = []
        for c in self.lmis:
            if groups is not None and c.group not in groups:
                continue
            X = sym(c.build(self.variables, cp.bmat))
            cons.append(X >> eps * np.eye(X.shape[0]))
        for g, e in self.equalities:
            if groups is None or g in groups:
                cons.append(e)
        return cons

    def _run(
        self, cons: list, opts: SolverOptions, objective=None, prob=None
    ) -> tuple[str, float, float | None]:
        if prob is None:
            prob = cp.Problem(
                cp.Minimize(objective if objective is not None else self.objective), cons
            )
        t0 = time.perf_counter()
        try:
            with warnings.catch_warnings():
                # "Solution may be inaccurate" is not a verdict: the NumPy verifier decides.
                warnings.simplefilter("ignore", UserWarning)
                options = SOLVER_DEFAULTS.get(opts.name, {}) | opts.options
                # a new solver each time: cvxpy's reuse of the last one (a region search's
                # re-solves) made a verdict depend on the probes before it (TIAGo's head at
                # beta 0.97: certified infeasible solved first, a solver error after 0.96)
                prob.solve(solver=getattr(cp, opts.name), warm_start=False, **options)
            status = prob.status
        except cp.SolverError:
            # Clarabel reports some infeasible problems as a numerical error (docs/synthesis.md).
            status = "solver_error"
        dt = time.perf_counter() - t0
        val = prob.value if status in _OK else None
        return status, dt, (float(val) if val is not None and np.isfinite(val) else None)

    def groups(self) -> list[str]:
        """Constraint groups in order of first appearance."""
        seen: list[str] = []
        for g in [c.group for c in self.lmis] + [g for g, _ in self.equalities]:
            if g not in seen:
                seen.append(g)
        return seen

    def diagnose(self, opts: SolverOptions, eps: float) -> str:
        """The first group whose addition makes the feasibility problem infeasible.

        Only called once the whole problem was certified infeasible; this localises the
        certificate (an inaccurate infeasibility status counts here), and falls back to the last
        group, without which the certified problem would be a strict prefix.
        """
        active: set[str] = set()
        groups = self.groups()
        for g in groups:
            active.add(g)
            status, _, _ = self._run(
                self._constraints(eps, active), opts, objective=cp.Constant(0.0)
            )
            if status in _CERTIFIED_INFEASIBLE:
                return g
        return groups[-1]

    def attempt(
        self, opts: SolverOptions, strictness: float = 1.0
    ) -> tuple[dict[str, np.ndarray] | None, SolveInfo]:
        """One solve that never raises: ``(values or None, info)``.

        ``values`` is None unless the solver returned a (possibly inaccurate) optimum; the caller
        verifies it in NumPy either way. The strict LMIs are imposed as ``⪰ strictness·ε·I``.
        """
        margin = opts.eps * strictness
        if margin not in self._built:
            self._built[margin] = cp.Problem(cp.Minimize(self.objective), self._constraints(margin))
        status, dt, val = self._run([], opts, prob=self._built[margin])
        info = SolveInfo(solver=opts.name, status=status, solve_time_s=dt, objective=val)
        if status not in _OK:
            return None, info
        values = {k: np.asarray(v.value, dtype=float) for k, v in self.variables.items()}
        return values, info

    def certified_infeasible(self, info: SolveInfo) -> bool:
        """Whether the solver's status is a certificate of infeasibility."""
        return info.status in _CERTIFIED_INFEASIBLE

    def raise_failure(
        self, opts: SolverOptions, infos: list[SolveInfo], diagnose: bool = True
    ) -> None:
        """Raise the right error after failed attempts: certified infeasible or numerical.

        ``diagnose``: localise a certificate to its constraint group (:meth:`diagnose`, more
        solves); a region search's probe only needs the verdict, and names the group
        "unlocalised".
        """
        said = ", ".join(f"'{i.status}'" for i in infos)
        if any(self.certified_infeasible(i) for i in infos):
            group = self.diagnose(opts, opts.eps) if diagnose else UNLOCALISED
            raise InfeasibleError(
                f"certified infeasible by {opts.name} (statuses {said})",
                group=group,
                problem=self.name,
                suggestion=self.remedy(group),
            )
        # nothing is suggested that is already set
        levers = [self.hint] if self.hint else []
        if opts.eps > 1e-7:
            levers.append("solver.eps 1e-7")
        levers.append("a wider region (or region: auto)")
        if "max_iter" not in opts.options:
            levers.append("solver.options such as {max_iter: 500}")
        raise NumericalError(
            f"{len(infos)} attempt(s) returned {said} without a certificate of infeasibility",
            problem=self.name,
            suggestion=f"try {', '.join(levers)}; the problem has not been shown infeasible",
        )

    def solve_checked(
        self,
        opts: SolverOptions,
        check: Callable[[dict], tuple[Any, Verification]],
        diagnose: bool = True,
    ):
        """Solve and check in NumPy; while the check fails, solve again with a stricter margin.

        ``check(values) -> (result, Verification)`` recovers what the caller uses (gains) and
        verifies the LMIs on it, always at ε/2 (:func:`verify_lmis`). Each retry imposes the
        strict LMIs with a larger margin (:data:`STRICTNESS`): a solution a hair below ε/2 is
        the solver's accuracy, not infeasibility, and room above ε lets it pass.

        Returns
        -------
        result, SolveInfo, Verification
            Of the first solution that passes; ``info.attempts`` lists every attempt.

        Raises
        ------
        InfeasibleError
            A certificate of infeasibility (localised to a group).
        NumericalError
            No certificate, and no solution passed the check (or none came back).
        """
        attempts = (
            (f"margin {k:g}ε", None, lambda k=k: self.attempt(opts, strictness=k))
            for k in STRICTNESS
        )
        result, info, ver, log = first_verified(attempts, lambda values, _: check(values))
        if ver is not None:
            return result, info, ver
        log.raise_if_refused(self.name, hint=self.hint)
        self.raise_failure(opts, log.infos, diagnose)
        raise AssertionError("unreachable")  # raise_failure always raises

    def solve(self, opts: SolverOptions) -> tuple[dict[str, np.ndarray], SolveInfo]:
        """Solve once; on failure raise :class:`InfeasibleError` (certificate) or
        :class:`NumericalError` (anything else).

        Returns
        -------
        values : dict[str, ndarray]
            Variable values (not yet verified).
        info : SolveInfo
        """
        values, info = self.attempt(opts)
        if values is None:
            self.raise_failure(opts, [info])
        return values, info


#: :class:`SolveInfo`'s wall-clock field, left out of a design's stored form (0 when loaded).
_WALL = "solve_time_s"


class DesignPayload:
    """Mixin: a frozen design dataclass ⇄ (arrays, JSON metadata), its one serialised form.

    NumPy fields go to the arrays; :class:`SolveInfo`, :class:`Verification` and pydantic
    regions go to the metadata, as do plain values. Subclasses list their pydantic-typed
    fields in ``_MODELS`` (field name → model class) so that :meth:`from_payload` can rebuild
    them.
    """

    _MODELS: dict[str, type] = {}
    #: Fields left out while they hold their default (added after artifacts existed: a design
    #: that does not use them serialises as before, byte for byte).
    _OMIT_DEFAULT: tuple[str, ...] = ()

    def to_payload(self) -> tuple[dict[str, np.ndarray], dict]:
        """``(arrays, meta)``; see the class docstring."""
        import dataclasses

        arrays: dict[str, np.ndarray] = {}
        meta: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name in self._OMIT_DEFAULT and not isinstance(v, np.ndarray) and v == f.default:
                continue
            if isinstance(v, np.ndarray):
                arrays[f.name] = v
            elif isinstance(v, SolveInfo):
                # the solve's wall time is not part of the design (summary.json keeps it): the
                # same problem gives the same artifact, byte for byte
                meta[f.name] = {k: x for k, x in dataclasses.asdict(v).items() if k != _WALL}
            elif isinstance(v, Verification):
                meta[f.name] = dataclasses.asdict(v)
            elif hasattr(v, "model_dump"):
                meta[f.name] = v.model_dump(mode="json")
            else:
                meta[f.name] = v
        return arrays, meta

    @classmethod
    def from_payload(cls, arrays: dict[str, np.ndarray], meta: dict):
        """Inverse of :meth:`to_payload`."""
        import dataclasses

        kwargs: dict[str, Any] = {}
        for f in dataclasses.fields(cls):
            if f.name in arrays:
                kwargs[f.name] = np.asarray(arrays[f.name])
            elif f.name == "info":
                kwargs[f.name] = SolveInfo(**({_WALL: 0.0} | meta[f.name]))
            elif f.name == "verification":
                kwargs[f.name] = Verification(**meta[f.name])
            elif f.name in cls._MODELS:
                v = meta.get(f.name)
                kwargs[f.name] = None if v is None else cls._MODELS[f.name].model_validate(v)
            elif f.name in meta or f.default is dataclasses.MISSING:
                kwargs[f.name] = meta[f.name]
            # else: a field added later, absent from older artifacts: its default
        return cls(**kwargs)


@dataclass(frozen=True)
class CentreInfo:
    """How :func:`analytic_centre` converged.

    Attributes
    ----------
    iterations : int
        Newton steps taken.
    decrement : float
        Newton decrement ``λ = sqrt(gᵀ H⁻¹ g)`` of the barrier at the returned point: the
        certificate of centrality (the barrier exceeds its minimum by at most about ``λ²/2``).
    barrier : float
        ``−Σ log det F_j`` at the returned point.
    converged : bool
        ``decrement ≤ tol``.
    """

    iterations: int
    decrement: float
    barrier: float
    converged: bool


# Over 100 lines on purpose: one damped Newton iteration whose barrier, line search and stopping
# rules share its local state; split, they would pass it all around.
def analytic_centre(
    lmis: list[LMI],
    start: dict[str, np.ndarray],
    symmetric: set[str] = frozenset(),
    tol: float = 1e-5,
    max_iter: int = 200,
) -> tuple[dict[str, np.ndarray], CentreInfo]:
    """The analytic centre of ``{x : F_j(x) ≻ 0 for every LMI j}``, by damped Newton.

    The centre minimises the log-det barrier ``φ(x) = −Σ_j log det F_j(x)``; it is the point an
    interior-point method returns for a feasibility problem (its central path converges to the
    analytic centre of the optimal face, here the whole feasible set). Every block must be affine
    in the variables; its coefficient matrices are read off the builders by evaluating them on a
    basis, so the LMIs are the ones the verifier checks.

    Parameters
    ----------
    lmis : list of LMI
        Blocks ``F_j`` (their NumPy builders are used with ``np.block``).
    start : dict[str, ndarray]
        A strictly feasible point: every block positive definite.
    symmetric : set of str
        Variables that are symmetric matrices (one coordinate per upper-triangle entry).
    tol : float
        Converged when the Newton decrement is at most this: the barrier is then within about
        ``tol²/2`` of its minimum. Newton goes on to ``tol/1000`` or until no step lowers the
        barrier in double precision.
    max_iter : int

    Returns
    -------
    values : dict[str, ndarray]
        The centre (same names and shapes as ``start``).
    CentreInfo

    Raises
    ------
    ValueError
        ``start`` is not strictly feasible, or the barrier is not strictly convex in some
        coordinate (its centre is not unique).
    """
    names = list(start)
    shapes = {k: np.shape(start[k]) for k in names}
    coords: list[tuple[str, tuple[int, ...]]] = []
    for k in names:
        shp = shapes[k]
        if k in symmetric:
            coords += [(k, (a, b)) for a in range(shp[0]) for b in range(a, shp[1])]
        else:
            coords += [(k, idx) for idx in np.ndindex(*shp)]

    def unpack(x: np.ndarray) -> dict[str, np.ndarray]:
        out = {k: np.zeros(shapes[k]) for k in names}
        for xi, (k, idx) in zip(x, coords, strict=True):
            out[k][idx] = xi
            if k in symmetric:
                out[k][idx[::-1]] = xi
        return out

    def pack(values: dict[str, np.ndarray]) -> np.ndarray:
        return np.array([np.asarray(values[k], dtype=float)[idx] for k, idx in coords])

    def block(c: LMI, values: dict) -> np.ndarray:
        M = np.asarray(c.build(values, np.block), dtype=float)
        return 0.5 * (M + M.T)

    zero = unpack(np.zeros(len(coords)))
    F0 = [block(c, zero) for c in lmis]
    basis = np.eye(len(coords))
    # (p, d, d) coefficient matrices per block: F_j(x) = F0_j + Σ_k x_k Fk_j[k]
    Fk = [np.empty((len(coords), *f.shape)) for f in F0]
    for k in range(len(coords)):
        vals = unpack(basis[k])
        for j, c in enumerate(lmis):
            Fk[j][k] = block(c, vals) - F0[j]
    # Each block depends on few coordinates (a rule's LMI on Y and its own W_i): keep those.
    active = [np.flatnonzero(np.any(fk != 0, axis=(1, 2))) for fk in Fk]
    Fk = [fk[a] for fk, a in zip(Fk, active, strict=True)]

    def blocks_at(x: np.ndarray):
        """``(F_j(x), coefficient matrices, active coordinates)`` of every block."""
        for f0, fk, a in zip(F0, Fk, active, strict=True):
            yield f0 + np.tensordot(x[a], fk, axes=1), fk, a

    def barrier(x: np.ndarray) -> float:
        total = 0.0
        for F, _, _ in blocks_at(x):
            try:
                L = np.linalg.cholesky(F)
            except np.linalg.LinAlgError:
                return np.inf
            total -= 2.0 * float(np.log(np.diag(L)).sum())
        return total

    x = pack(start)
    phi = barrier(x)
    if not np.isfinite(phi):
        raise ValueError("analytic_centre: the starting point is not strictly feasible")
    dec = np.inf
    steps = 0
    while steps < max_iter:
        steps += 1
        g = np.zeros(len(coords))
        H = np.zeros((len(coords), len(coords)))
        for F, fk, a in blocks_at(x):
            # With F = L Lᵀ and B_k = L⁻¹ F_k L⁻ᵀ: ∂φ/∂x_k = −tr B_k and
            # ∂²φ/∂x_k∂x_l = tr(B_k B_l) = ⟨B_k, B_l⟩ (B symmetric): one matrix product.
            Linv = np.linalg.inv(np.linalg.cholesky(F))
            B = (Linv @ fk @ Linv.T).reshape(len(a), -1)  # (p_j, d²)
            g[a] -= B[:, :: F.shape[0] + 1].sum(axis=1)
            H[np.ix_(a, a)] += B @ B.T
        try:
            dx = -np.linalg.solve(H, g)
        except np.linalg.LinAlgError as exc:
            raise ValueError(
                "analytic_centre: the barrier's Hessian is singular (a coordinate enters no "
                "block, or the feasible set is flat in it)"
            ) from exc
        dec = float(np.sqrt(max(-g @ dx, 0.0)))
        if dec <= 1e-3 * tol:
            break
        # Damped Newton (1/(1+λ) keeps a self-concordant barrier's iterate strictly feasible),
        # then a longer step while it lowers the barrier more.
        t = 1.0 if dec < 0.25 else 1.0 / (1.0 + dec)
        best_t, best_phi = 0.0, phi
        while True:
            trial = barrier(x + t * dx)
            if trial < best_phi:
                best_t, best_phi = t, trial
            if t >= 1.0 or trial > best_phi:
                break
            t = min(1.0, 2.0 * t)
        if best_t == 0.0:
            break  # no decrease at machine precision: as central as this arithmetic allows
        x, phi = x + best_t * dx, best_phi
    return unpack(x), CentreInfo(
        iterations=steps, decrement=dec, barrier=float(phi), converged=dec <= tol
    )
