"""Takagi–Sugeno model of the pan–tilt head (docs/model.md, thesis ch. 3.2).

State ``x = [θ̇1, θ̇2, θ1, θ2]`` (rad/s, rad), input ``u = [τ1, τ2]`` (N·m), with gravity kept
outside: ``ẋ = A(x) x + B(x) u + g_v(θ2)``. The nonlinear entries are functions of two
scheduling quantities derived from the CasADi model,

    ζ1 = 1/M11(θ2),    ζ2 = C21(θ2)·θ̇1,    C21 = -½ dM11/dθ2,

    A = [[0, 2ζ1ζ2, 0, 0], [-ζ2/M22, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0]]
    B = [[ζ1, 0], [0, 1/M22], [0, 0], [0, 0]]

Every entry is affine in each ζ separately, so product memberships on (ζ1, ζ2) reproduce
A(x), B(x) exactly. The thesis schedules on z1 = M11 instead, whose vertex blend is not exact.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Literal

import casadi as ca
import numpy as np
from scipy.linalg import expm

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.errors import ModelStructureError
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.takagi_sugeno.premises import (
    Premise,
    PremiseBox,
    bound_over_box,
    corner_bits,
    memberships,
    rule_names,
)

__all__ = [
    "TSModel",
    "build_ts_model",
    "zoh",
    "THESIS_TABLE_3_4",
    "OUTPUT_MATRIX",
    "embedding_error",
    "general_structure",
    "physical_tilt_range",
    "PHYSICAL_MARGIN",
    "nonphysical_input_block",
]

#: Thesis Table 3.4: bounds of z1 = M11 and z2 = C21·θ̇1 as printed.
THESIS_TABLE_3_4 = {"z1": (0.0055, 0.0091), "z2": (-0.0110, 0.0110)}

#: Measured outputs [θ̇2, θ1, θ2] (θ̇1 is not measured), docs/synthesis.md.
OUTPUT_MATRIX = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


def zoh(A: np.ndarray, B: np.ndarray, ts: float) -> tuple[np.ndarray, np.ndarray]:
    """Zero-order-hold discretisation ``expm([[A, B], [0, 0]] ts)``.

    Parameters
    ----------
    A : (n, n) ndarray
    B : (n, m) ndarray
    ts : float, s

    Returns
    -------
    Ad : (n, n) ndarray
    Bd : (n, m) ndarray
    """
    n, m = B.shape
    blk = np.zeros((n + m, n + m))
    blk[:n, :n] = A
    blk[:n, n:] = B
    E = expm(blk * ts)
    return E[:n, :n], E[:n, n:]


def _check_structure(dyn: HeadDynamics) -> None:
    """The TS form assumes a 2R head with M12 ≡ 0, M22 constant, G1 ≡ 0, M11 = M11(θ2)."""
    if dyn.n != 2:
        raise ModelStructureError(
            f"the TS model needs a 2-joint pan–tilt chain, got {dyn.n} joints"
        )
    rng = np.random.default_rng(0)
    ch = dyn.chain
    qs = rng.uniform(ch.q_min, ch.q_max, size=(16, 2))
    M0 = dyn.mass_matrix(qs[0])
    for q in qs:
        M = dyn.mass_matrix(q)
        scale = abs(M0).max()
        if abs(M[0, 1]) > 1e-9 * scale:
            raise ModelStructureError("M12 is not zero: the pan and tilt inertias are coupled")
        if abs(M[1, 1] - M0[1, 1]) > 1e-9 * scale:
            raise ModelStructureError("M22 depends on the configuration")
        if abs(M[0, 0] - dyn.mass_matrix([0.0, q[1]])[0, 0]) > 1e-9 * scale:
            raise ModelStructureError("M11 depends on the pan angle")
        if abs(dyn.gravity(q)[0]) > 1e-9:
            raise ModelStructureError("gravity loads the pan joint: its axis is not vertical")


def nonphysical_input_block(b: np.ndarray) -> bool:
    """Whether a vertex's velocity-row input block (2, 2) — an inverse mass matrix, times Ts
    once discretised — is not positive definite."""
    return bool(np.linalg.eigvalsh(0.5 * (b + b.T))[0] <= 0.0)


#: How far from singular a vertex of M⁻¹ must be for :func:`physical_tilt_range`: ``min a ·
#: min b ≥ PHYSICAL_MARGIN · max c²`` (each corner's |c|/√(ab) ≤ 0.71). At the bare edge (1) the
#: corners are nearly singular and no common Lyapunov matrix exists: on iCub's neck the yaw's
#: ±38.4° is certified infeasible down to β = −0.5; ±31.4° (margin 2) verifies every design.
PHYSICAL_MARGIN = 2.0


def physical_tilt_range(
    dyn: HeadDynamics, n: int = 401, margin: float = PHYSICAL_MARGIN
) -> dict | None:
    """The widest range of the second joint, centred in its limits, over which every corner
    of the premise box of M⁻¹ is a mechanical plant (positive definite) with ``margin``.

    The entries of M⁻¹ depend on the second joint alone; their independent ranges combine into
    corners ``[[a, c], [c, b]]``, all positive definite iff ``min a > 0`` and
    ``min a · min b > max c²``; this asks ``min a · min b ≥ margin · max c²``
    (:data:`PHYSICAL_MARGIN`). The range is found by bisection on its width (40 steps), the
    entries sampled at ``n`` angles per candidate range.

    Returns
    -------
    dict or None
        None when the whole range is already physical; else ``position_deg`` (lower, upper),
        and ``premises``: the entries' ranges there (``M^-1_11``, ``M^-1_12``, ``M^-1_22``).
    """
    lo, hi = dyn.chain.q_min[1], dyn.chain.q_max[1]
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)

    def entries(f: float) -> np.ndarray:
        q2 = np.linspace(mid - f * half, mid + f * half, n)
        inv = np.array([np.linalg.inv(dyn.mass_matrix([0.0, a])) for a in q2])
        return np.stack([inv[:, 0, 0], inv[:, 0, 1], inv[:, 1, 1]], axis=1)

    def physical(e: np.ndarray, k: float = margin) -> bool:
        a, c, b = e[:, 0], e[:, 1], e[:, 2]
        return bool(a.min() > 0 and a.min() * b.min() > k * np.abs(c).max() ** 2)

    if physical(entries(1.0), 1.0):  # every vertex physical already: nothing to suggest
        return None
    good, bad = 0.0, 1.0
    for _ in range(40):
        f = 0.5 * (good + bad)
        good, bad = (f, bad) if physical(entries(f)) else (good, f)
    if good <= 0.0:
        return None  # not even a vanishing range: M⁻¹ itself is no inertia (refused earlier)
    e = entries(good)
    names = ("M^-1_11", "M^-1_12", "M^-1_22")
    return {
        "position_deg": (
            float(np.rad2deg(mid - good * half)),
            float(np.rad2deg(mid + good * half)),
        ),
        "premises": {k: (float(e[:, i].min()), float(e[:, i].max())) for i, k in enumerate(names)},
    }


@dataclass(frozen=True)
class TSModel(PremiseBox):
    """Vertex models and scheduling of the TS representation.

    Attributes
    ----------
    kind : {"exact", "thesis"}
        Premise choice.
    premises : tuple of Premise
        The p = 2 premise variables with their bounds.
    A, B : (n_rules, 4, 4), (n_rules, 4, 2) ndarray
        Continuous vertex matrices (without gravity).
    Ad, Bd : (n_rules, 4, 4), (n_rules, 4, 2) ndarray
        ZOH-discretised vertices at ``ts``.
    ts : float
        Sample time, s.
    M22 : float
        Constant tilt inertia, kg·m².
    C : (3, 4) ndarray
        Output matrix.
    names : list of str
        Rule names by corner.
    """

    kind: str
    premises: tuple[Premise, ...]
    A: np.ndarray
    B: np.ndarray
    Ad: np.ndarray
    Bd: np.ndarray
    ts: float
    M22: float
    C: np.ndarray
    names: list[str]
    dyn: HeadDynamics = field(repr=False)
    _matrices_fn: ca.Function = field(repr=False)

    def to_payload(self) -> tuple[dict[str, np.ndarray], dict]:
        """Arrays and JSON metadata of this model: the one serialised form (NPZ + JSON).

        The symbolic parts (premise functions, dynamics) are rebuilt from the robot config in
        the metadata by :meth:`from_payload`; the premise bounds come from the arrays, so the
        bound optimisation is not repeated.
        """
        arrays = {
            "A": self.A,
            "B": self.B,
            "Ad": self.Ad,
            "Bd": self.Bd,
            "C": self.C,
            "lower": self.lower,
            "upper": self.upper,
        }
        meta = {
            "kind": self.kind,
            "ts": self.ts,
            "M22": self.M22,
            "names": list(self.names),
            "premises": [
                {"key": p.key, "name": p.name, "thesis": [p.thesis_lower, p.thesis_upper]}
                for p in self.premises
            ],
            "robot": json.loads(self.dyn.config.model_dump_json()),
        }
        return arrays, meta

    @classmethod
    def from_payload(cls, arrays: dict[str, np.ndarray], meta: dict) -> TSModel:
        """Inverse of :meth:`to_payload`; refuses a payload whose vertices its robot does not give.

        Raises
        ------
        ValueError
            The stored vertices differ from those rebuilt from the stored robot and bounds.
        """
        dyn = HeadDynamics.from_config(RobotConfig.model_validate(meta["robot"]))
        model = build_ts_model(
            dyn, meta["ts"], meta["kind"], bounds=(arrays["lower"], arrays["upper"])
        )
        for k in ("A", "B", "Ad", "Bd", "C"):
            if not np.array_equal(getattr(model, k), arrays[k]):
                raise ValueError(f"TS model artifact: {k} does not match its robot and bounds")
        return model

    def __reduce__(self):
        # Pickled (process pools) through the same payload as on disk: CasADi objects stay out.
        return (_ts_model_from_payload, self.to_payload())

    @property
    def n_rules(self) -> int:
        """Number of rules, 2^p."""
        return self.A.shape[0]

    @property
    def nonphysical_rules(self) -> list[str]:
        """Rules whose vertex is no mechanical plant: its input block (the inverse mass matrix
        the premises' corners combine) is not positive definite. Independent premise ranges
        can combine that way for a strongly coupled head; such vertices share no Lyapunov
        matrix with the physical ones, and a common design may then be infeasible."""
        return [
            self.names[i] for i in range(self.n_rules) if nonphysical_input_block(self.B[i][:2, :])
        ]

    def premise_values(self, x: np.ndarray) -> np.ndarray:
        """Premises at states ``x`` (4,) or (N, 4) → (p,) or (N, p)."""
        x = np.asarray(x, float)
        z = np.stack([p(x) for p in self.premises], axis=-1)
        return z[0] if x.ndim == 1 else z

    def memberships(self, x: np.ndarray) -> np.ndarray:
        """Memberships at states ``x`` → (n_rules,) or (N, n_rules)."""
        return memberships(self.premise_values(x), self.lower, self.upper)

    def blend(self, h: np.ndarray, discrete: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """``Σ h_i A_i`` and ``Σ h_i B_i`` (continuous or discrete vertices)."""
        A, B = (self.Ad, self.Bd) if discrete else (self.A, self.B)
        return np.tensordot(h, A, axes=1), np.tensordot(h, B, axes=1)

    def matrices(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The exact nonlinear A(x), B(x) of the quasi-LPV form (not blended)."""
        out = self._matrices_fn(np.asarray(x, float))
        return np.asarray(out[0]), np.asarray(out[1])

    def gravity_term(self, x: np.ndarray) -> np.ndarray:
        """``g_v = [−M⁻¹ G; 0]`` (the thesis head: ``[0, −G2/M22, 0, 0]``), rad/s² (4,)."""
        q = [x[2], x[3]]
        G = self.dyn.gravity(q)
        return np.concatenate([-np.linalg.solve(self.dyn.mass_matrix(q), G), [0.0, 0.0]])

    def vector_field(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The nonlinear model ``ẋ`` from forward dynamics, (4,)."""
        qdd = self.dyn.forward_dynamics(x[2:], x[:2], u)
        return np.concatenate([qdd, x[:2]])


def _vertices(AB_of_z: ca.Function, prem, ts: float):
    """Continuous and ZOH vertices at the premise-box corners, rules ordered by corner."""
    lo = np.array([pr.lower for pr in prem])
    hi = np.array([pr.upper for pr in prem])
    As, Bs, Ads, Bds = [], [], [], []
    for row in corner_bits(len(prem)):
        zc = np.where(row == 1, hi, lo)
        Ai, Bi = (np.asarray(m) for m in AB_of_z(zc))
        Adi, Bdi = zoh(Ai, Bi, ts)
        As.append(Ai)
        Bs.append(Bi)
        Ads.append(Adi)
        Bds.append(Bdi)
    return np.array(As), np.array(Bs), np.array(Ads), np.array(Bds)


#: Models this process has unpickled, by payload digest (a few designs per process at most).
_UNPICKLED: dict[str, TSModel] = {}


def _ts_model_from_payload(arrays: dict, meta: dict) -> TSModel:
    """Unpickle: the model rebuilt from its payload once per process and payload.

    Rebuilding derives the dynamics and the premise functions again; a sweep worker
    receives the same model with every shard it is sent, so the rebuilt (immutable) model is
    reused for an identical payload.
    """
    h = hashlib.sha256(json.dumps(meta, sort_keys=True, default=str).encode())
    for k in sorted(arrays):
        a = np.ascontiguousarray(arrays[k])
        h.update(f"{k}:{a.dtype.str}:{a.shape}".encode())
        h.update(a.tobytes())
    key = h.hexdigest()
    if key not in _UNPICKLED:
        if len(_UNPICKLED) >= 16:
            _UNPICKLED.pop(next(iter(_UNPICKLED)))
        _UNPICKLED[key] = TSModel.from_payload(arrays, meta)
    return _UNPICKLED[key]


def _zeta_expressions(dyn: HeadDynamics):
    """Symbolic M11(θ2), C21(θ2) derived from the CasADi mass matrix."""
    th2 = ca.SX.sym("th2")
    M = dyn.fn.mass(ca.vertcat(0, th2))
    M11 = M[0, 0]
    C21 = -0.5 * ca.jacobian(M11, th2)
    return th2, M11, C21


def build_ts_model(
    dyn: HeadDynamics,
    ts: float = 0.01,
    premises: Literal["exact", "thesis", "general"] = "exact",
    bounds: tuple[np.ndarray, np.ndarray] | None = None,
) -> TSModel:
    """Build the TS model of docs/model.md from the CasADi dynamics.

    Parameters
    ----------
    dyn : HeadDynamics
    ts : float
        Sample time for the ZOH vertices, s.
    premises : {"exact", "thesis", "general"}
        ``exact``: ζ1 = 1/M11, ζ2 = C21·θ̇1 (default) for a head with the thesis's structure
        (M12 ≡ 0, M22 constant, G1 ≡ 0), otherwise the general construction; ``thesis``:
        z1 = M11, z2 = C21·θ̇1; ``general``: premises found from the symbolic model for any 2-DOF
        head (:func:`_build_general`; on the thesis head it finds ζ1 and ζ2 again).
    bounds : ((p,), (p,)) ndarray, optional
        Premise bounds found earlier (a stored model); by default they are found by
        optimisation over the operating box.

    Returns
    -------
    TSModel
    """
    if premises not in ("exact", "thesis", "general"):
        raise ValueError(f"unknown premises {premises!r}")
    if premises == "general":
        return _build_general(dyn, ts, bounds)
    try:
        _check_structure(dyn)
    except ModelStructureError:
        if premises == "thesis":
            raise  # the thesis's z1 = M11 needs the thesis's structure
        return _build_general(dyn, ts, bounds)  # exact premises for any 2-DOF head (docs/robots.md)
    th2, M11e, C21e = _zeta_expressions(dyn)
    M22 = float(dyn.mass_matrix([0.0, 0.0])[1, 1])
    x = ca.SX.sym("x", 4)
    sub = lambda e: ca.substitute(e, th2, x[3])  # noqa: E731
    M11x, C21x = sub(M11e), sub(C21e)
    z2 = C21x * x[0]
    z1 = 1.0 / M11x if premises == "exact" else M11x

    # A(ζ1, ζ2), B(ζ1, ζ2); the thesis's premise enters as ζ1 = 1/z1.
    zs = ca.SX.sym("z", 2)
    zeta1 = zs[0] if premises == "exact" else 1.0 / zs[0]
    zeta2 = zs[1]
    A_sym = ca.vertcat(
        ca.horzcat(0, 2 * zeta1 * zeta2, 0, 0),
        ca.horzcat(-zeta2 / M22, 0, 0, 0),
        ca.horzcat(1, 0, 0, 0),
        ca.horzcat(0, 1, 0, 0),
    )
    B_sym = ca.vertcat(ca.horzcat(zeta1, 0), ca.horzcat(0, 1.0 / M22), ca.SX.zeros(2, 2))
    AB_of_z = ca.Function("AB_of_z", [zs], [A_sym, B_sym])
    zx = ca.vertcat(z1, z2)
    matrices_fn = ca.Function("AB_of_x", [x], list(AB_of_z(zx)))

    ch = dyn.chain
    box_lo = np.array([-ch.qd_max[0], -ch.qd_max[1], ch.q_min[0], ch.q_min[1]])
    box_hi = np.array([ch.qd_max[0], ch.qd_max[1], ch.q_max[0], ch.q_max[1]])
    keys = ("z1", "z2")
    labels = (
        ("zeta1 = 1/M11(theta2)", "zeta2 = C21(theta2)*dtheta1")
        if premises == "exact"
        else (
            "z1 = M11(theta2)",
            "z2 = C21(theta2)*dtheta1",
        )
    )
    prem = []
    for k, (key, label) in enumerate(zip(keys, labels, strict=True)):
        fn = ca.Function(key, [x], [zx[k]])
        if bounds is None:
            lo, hi = bound_over_box(fn, box_lo, box_hi)
        else:
            lo, hi = float(bounds[0][k]), float(bounds[1][k])
        th = THESIS_TABLE_3_4[key]
        if premises == "exact" and key == "z1":
            th = (1.0 / th[1], 1.0 / th[0])  # the thesis bounds M11; ζ1 = 1/M11
        prem.append(Premise(label, key, fn, lo, hi, th[0], th[1]))

    A, B, Ad, Bd = _vertices(AB_of_z, prem, ts)
    return TSModel(
        kind=premises,
        premises=tuple(prem),
        A=A,
        B=B,
        Ad=Ad,
        Bd=Bd,
        ts=float(ts),
        M22=M22,
        C=OUTPUT_MATRIX.copy(),
        names=rule_names(prem),
        dyn=dyn,
        _matrices_fn=matrices_fn,
    )


def _box(dyn: HeadDynamics) -> tuple[np.ndarray, np.ndarray]:
    ch = dyn.chain
    lo = np.array([-ch.qd_max[0], -ch.qd_max[1], ch.q_min[0], ch.q_min[1]])
    hi = np.array([ch.qd_max[0], ch.qd_max[1], ch.q_max[0], ch.q_max[1]])
    return lo, hi


def general_structure(
    dyn: HeadDynamics, n_samples: int = 64, seed: int = 0, descriptor: bool = False
) -> dict:
    """Premises of the quasi-LPV form of any 2-DOF head, found from the symbolic model.

    With gravity kept outside (it is compensated), ``q̈ = M⁻¹(q)(τ − h(q, q̇))`` and ``h`` is a
    quadratic form in q̇. Each monomial ``q̇_j q̇_k`` (j ≤ k) is assigned to column k with the
    coefficient ``c·q̇_j``, so ``h = H(q, q̇) q̇`` and

        A = [[−M⁻¹ H, 0], [I, 0]],   B = [[M⁻¹], [0]].

    The candidates are the entries of M⁻¹ and of H; constants are dropped and entries that are a
    constant multiple of an earlier candidate are merged. Every entry of A and B is then a
    constant, a premise, or a sum of products of two *distinct* premises, so product memberships
    reproduce A(x), B(x) exactly (multilinear interpolation is exact for multilinear functions).
    On the thesis head this finds ζ1 = 1/M11 and ζ2 = C21·θ̇1 again.

    With ``descriptor`` the candidates are the entries of M itself and of H: the premises of
    the descriptor form ``E(z) x⁺ = A(z) x + B u`` with ``E = blkdiag(M, I)``, whose input
    matrix is constant (``inv`` then holds M's entries).

    Returns
    -------
    dict
        ``x`` (SX 4), ``premises`` (list of (label, SX expression)), ``inv`` and ``H``
        (2×2 lists of ("const", value) / ("premise", index, factor)).
    """
    x = ca.SX.sym("x", 4)
    qd, q = x[0:2], x[2:4]
    M = dyn.fn.mass(q)
    det = M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]
    inv = [[M[1, 1] / det, -M[0, 1] / det], [-M[1, 0] / det, M[0, 0] / det]]
    if descriptor:
        inv = [[M[0, 0], M[0, 1]], [M[1, 0], M[1, 1]]]
    label = "M_{}{}(theta2)" if descriptor else "(M^-1)_{}{}(theta2)"
    h = dyn.fn.bias(q, qd)
    Hess = [ca.hessian(h[i], qd)[0] for i in range(2)]  # 2 c_ijk
    H = [[ca.SX(0), ca.SX(0)], [ca.SX(0), ca.SX(0)]]
    for i in range(2):
        for k in range(2):
            for j in range(k + 1):
                coeff = 0.5 * Hess[i][j, k] if j == k else Hess[i][j, k]
                H[i][k] = H[i][k] + coeff * qd[j]
    lo, hi = _box(dyn)
    rng = np.random.default_rng(seed)
    X = rng.uniform(lo, hi, size=(n_samples, 4)).T
    premises: list[tuple[str, ca.SX]] = []
    samples: list[np.ndarray] = []

    def values(expr: ca.SX) -> np.ndarray:
        return np.asarray(ca.Function("c", [x], [expr]).map(X.shape[1])(X)).reshape(-1)

    # "Constant" is judged against the size of the entries of the same matrix: an analytically
    # zero entry evaluates to ~1e-34, not to 0, and must not become a premise.
    ref_inv = max(float(np.abs(values(inv[i][j])).max()) for i in range(2) for j in range(2))
    ref_H = max(float(np.abs(values(H[i][k])).max()) for i in range(2) for k in range(2))

    def classify(expr: ca.SX, label: str, ref: float):
        v = values(expr)
        tol = 1e-12 * max(ref, 1e-300)
        if np.ptp(v) <= tol:
            c = float(np.mean(v))
            return ("const", 0.0 if abs(c) <= tol else c)
        scale = float(np.abs(v).max())
        for k, z in enumerate(samples):
            c = float(v @ z / (z @ z))
            if np.abs(v - c * z).max() <= 1e-10 * scale:
                return ("premise", k, c)
        premises.append((label, expr))
        samples.append(v)
        return ("premise", len(premises) - 1, 1.0)

    inv_cls = [[None, None], [None, None]]
    for i, j in ((0, 0), (0, 1), (1, 1)):
        inv_cls[i][j] = classify(inv[i][j], label.format(i + 1, j + 1), ref_inv)
    inv_cls[1][0] = inv_cls[0][1]  # symmetric
    H_cls = [[None, None], [None, None]]
    for k in range(2):
        for i in range(2):
            H_cls[i][k] = classify(H[i][k], f"H_{i + 1}{k + 1}(theta2, dtheta)", ref_H)
    return {"x": x, "premises": premises, "inv": inv_cls, "H": H_cls}


def premises_over_box(
    dyn: HeadDynamics,
    x: ca.SX,
    prem_exprs: list[tuple[str, ca.SX]],
    bounds: tuple[np.ndarray, np.ndarray] | None,
    prefix: str,
) -> list[Premise]:
    """:class:`Premise` objects (keys ``prefix1`` …) of the expressions in ``x``, bounded over
    the operating box (or by ``bounds``, a stored design's)."""
    lo_box, hi_box = _box(dyn)
    prem = []
    for k, (label, expr) in enumerate(prem_exprs):
        key = f"{prefix}{k + 1}"
        fn = ca.Function(key, [x], [expr])
        if bounds is None:
            lo, hi = bound_over_box(fn, lo_box, hi_box)
        else:
            lo, hi = float(bounds[0][k]), float(bounds[1][k])
        if hi - lo <= 1e-12 * max(abs(lo), abs(hi), 1e-300):
            hi = lo + max(abs(lo), 1.0) * 1e-9  # a degenerate interval: keep memberships finite
        prem.append(Premise(f"{key} = {label}", key, fn, lo, hi))
    return prem


def _build_general(
    dyn: HeadDynamics, ts: float, bounds: tuple[np.ndarray, np.ndarray] | None
) -> TSModel:
    """The TS model of :func:`general_structure`, vertices at the premise-box corners."""
    if dyn.n != 2:
        raise ModelStructureError(f"the TS model needs a 2-joint head, got {dyn.n} joints")
    st = general_structure(dyn)
    x, prem_exprs = st["x"], st["premises"]
    p = len(prem_exprs)
    if p == 0:
        raise ModelStructureError("no premise found: the head's model is linear (use one rule)")
    zs = ca.SX.sym("z", p)

    def val(c):
        return ca.SX(c[1]) if c[0] == "const" else c[2] * zs[c[1]]

    inv_s = ca.vertcat(
        ca.horzcat(val(st["inv"][0][0]), val(st["inv"][0][1])),
        ca.horzcat(val(st["inv"][1][0]), val(st["inv"][1][1])),
    )
    H_s = ca.vertcat(
        ca.horzcat(val(st["H"][0][0]), val(st["H"][0][1])),
        ca.horzcat(val(st["H"][1][0]), val(st["H"][1][1])),
    )
    Avel = -inv_s @ H_s
    A_sym = ca.vertcat(
        ca.horzcat(Avel, ca.SX.zeros(2, 2)), ca.horzcat(ca.SX.eye(2), ca.SX.zeros(2, 2))
    )
    B_sym = ca.vertcat(inv_s, ca.SX.zeros(2, 2))
    AB_of_z = ca.Function("AB_of_z", [zs], [A_sym, B_sym])
    zx = ca.vertcat(*[e for _, e in prem_exprs])
    matrices_fn = ca.Function("AB_of_x", [x], list(AB_of_z(zx)))
    prem = premises_over_box(dyn, x, prem_exprs, bounds, "z")
    A, B, Ad, Bd = _vertices(AB_of_z, prem, ts)
    M_ref = dyn.mass_matrix([0.0, 0.0])
    return TSModel(
        kind="general",
        premises=tuple(prem),
        A=A,
        B=B,
        Ad=Ad,
        Bd=Bd,
        ts=float(ts),
        M22=float(M_ref[1, 1]),
        C=OUTPUT_MATRIX.copy(),
        names=rule_names(prem),
        dyn=dyn,
        _matrices_fn=matrices_fn,
    )


def embedding_error(model: TSModel, n_samples: int = 2000, seed: int = 0) -> dict[str, float]:
    """Relative error of the blended TS vector field against the nonlinear model.

    Samples states uniformly in the operating box and torques within the actuator limit, and
    compares ``Σ h_i (A_i x + B_i u)`` with ``f(x, u) - g_v``.

    Returns
    -------
    dict
        ``max_rel`` and ``rms_rel`` (relative to ``‖f - g_v‖``), and ``max_abs`` (rad/s²).
    """
    rng = np.random.default_rng(seed)
    ch = model.dyn.chain
    lo = np.array([-ch.qd_max[0], -ch.qd_max[1], ch.q_min[0], ch.q_min[1]])
    hi = -lo.copy()
    hi[2:] = [ch.q_max[0], ch.q_max[1]]
    X = rng.uniform(lo, hi, size=(n_samples, 4))
    U = rng.uniform(-ch.torque_limit, ch.torque_limit, size=(n_samples, 2))
    H = model.memberships(X)
    rel, ab = [], []
    for x, u, h in zip(X, U, H, strict=True):
        A, B = model.blend(h)
        ts_f = A @ x + B @ u
        ref = model.vector_field(x, u) - model.gravity_term(x)
        err = np.linalg.norm(ts_f - ref)
        ab.append(err)
        rel.append(err / max(np.linalg.norm(ref), 1e-12))
    rel_a = np.array(rel)
    return {
        "max_rel": float(rel_a.max()),
        "rms_rel": float(np.sqrt(np.mean(rel_a**2))),
        "max_abs": float(np.max(ab)),
    }
