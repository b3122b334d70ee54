"""The descriptor form of the head's TS model, beside the standard one, and their one-step errors.

Standard form (what the synthesis uses): ``x⁺ = A_d(z) x + B_d(z) u`` with ``x = [θ̇; θ]``, each
vertex the zero-order hold of ``A = [[−M⁻¹H, 0], [I, 0]]``, ``B = [[M⁻¹], [0]]`` over one sample;
its premises are the distinct non-constant entries of M⁻¹ and H.

Descriptor form: M(q) kept on the left,

    E(z) x⁺ = A(z) x + B u,   E = blkdiag(M, I),
    A = [[M − Ts·H, 0], [Ts·I, I]]   (θ̇ row: M (θ̇⁺ − θ̇) = Ts (u − H θ̇)),
    B = [[Ts·I], [0]],

a semi-implicit Euler step (θ⁺ = θ + Ts θ̇ with the old velocity, exact in the premises: E and
A are affine in the entries of M and H, so product memberships reproduce them exactly). The
input matrix is constant, and the premises are the non-constant entries of M and H.

:func:`one_step_errors` measures both against the nonlinear step (RK4 with fine sub-steps of the
gravity-compensated dynamics) over the operating box.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.takagi_sugeno.model import TSModel, general_structure, premises_over_box
from tiago_ftc.takagi_sugeno.premises import (
    Premise,
    PremiseBox,
    corner_bits,
    memberships,
    rule_names,
)

__all__ = [
    "DescriptorModel",
    "build_descriptor_model",
    "descriptor_premises",
    "descriptor_step",
    "one_step_errors",
]


@dataclass(frozen=True)
class DescriptorModel(PremiseBox):
    """The descriptor TS model ``E(z) x⁺ = A(z) x + B u`` of a head (module docstring).

    Attributes
    ----------
    premises : tuple of Premise
        The distinct non-constant entries of M and H, with their bounds over the box.
    E, A : (n_rules, 4, 4) ndarray
        Vertices at the premise-box corners, rules ordered as :func:`rule_names` (the same
        product memberships as the standard form's).
    B : (4, 2) ndarray
        Common input matrix ``[[Ts I], [0]]``.
    ts : float
        Sample time, s.
    names : list of str
        Rule names.
    """

    premises: tuple[Premise, ...]
    E: np.ndarray
    A: np.ndarray
    B: np.ndarray
    ts: float
    names: list[str]

    @property
    def n_rules(self) -> int:
        """Number of rules, 2^p."""
        return self.E.shape[0]

    def premise_values(self, x: np.ndarray) -> np.ndarray:
        """Premises at states ``x`` (N, 4) or (4,) ``[θ̇; θ]``."""
        X = np.atleast_2d(np.asarray(x, float))
        return np.array([[float(p.fn(xi)) for p in self.premises] for xi in X])

    def blend(self, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(E(h), A(h))`` for memberships ``h`` (n_rules,)."""
        return np.tensordot(h, self.E, axes=1), np.tensordot(h, self.A, axes=1)

    def memberships(self, x: np.ndarray) -> np.ndarray:
        """Rule memberships at states ``x`` (N, 4)."""
        return memberships(self.premise_values(x), self.lower, self.upper)


def build_descriptor_model(
    dyn: HeadDynamics, ts: float, bounds: tuple[np.ndarray, np.ndarray] | None = None
) -> DescriptorModel:
    """The descriptor TS model of ``dyn`` (semi-implicit Euler, module docstring).

    Parameters
    ----------
    dyn : HeadDynamics
    ts : float
        Sample time, s.
    bounds : (lower, upper), optional
        Premise bounds to use (a stored design's), else found over the operating box.
    """
    st = general_structure(dyn, descriptor=True)
    prem = premises_over_box(dyn, st["x"], st["premises"], bounds, "d")
    p = len(prem)

    def entry(c, z):
        return c[1] if c[0] == "const" else c[2] * z[c[1]]

    lo = np.array([q.lower for q in prem])
    hi = np.array([q.upper for q in prem])
    I2 = np.eye(2)
    Es, As = [], []
    for row in corner_bits(p):
        z = np.where(row == 1, hi, lo)
        M = np.array([[entry(st["inv"][i][j], z) for j in range(2)] for i in range(2)])
        H = np.array([[entry(st["H"][i][j], z) for j in range(2)] for i in range(2)])
        Es.append(np.block([[M, np.zeros((2, 2))], [np.zeros((2, 2)), I2]]))
        As.append(np.block([[M - ts * H, np.zeros((2, 2))], [ts * I2, I2]]))
    B = np.vstack([ts * I2, np.zeros((2, 2))])
    return DescriptorModel(
        premises=tuple(prem),
        E=np.array(Es),
        A=np.array(As),
        B=B,
        ts=float(ts),
        names=rule_names(prem),
    )


def descriptor_premises(dyn: HeadDynamics) -> list[str]:
    """Labels of the descriptor form's premises (distinct non-constant entries of M and H)."""
    return [label for label, _ in general_structure(dyn, descriptor=True)["premises"]]


def descriptor_step(dyn: HeadDynamics, x: np.ndarray, u: np.ndarray, ts: float) -> np.ndarray:
    """One step of the descriptor model from ``x = [θ̇; θ]`` (4,) with torque ``u`` (2,) N·m,
    gravity compensated: ``E(x)⁻¹ (A(x) x + B u)``."""
    qd, q = x[:2], x[2:]
    M = dyn.mass_matrix(q)
    h = dyn.bias(q, qd)  # Coriolis and centrifugal: gravity is compensated
    qd_next = qd + ts * np.linalg.solve(M, u - h)  # M (θ̇⁺ − θ̇) = Ts (u − H θ̇)
    return np.concatenate([qd_next, q + ts * qd])


def _exact_step(model: TSModel, x: np.ndarray, u: np.ndarray, n_sub: int) -> np.ndarray:
    """RK4 of the gravity-compensated nonlinear dynamics over one sample, ``n_sub`` sub-steps."""

    def f(xx):
        return model.vector_field(xx, u) - model.gravity_term(xx)

    h = model.ts / n_sub
    for _ in range(n_sub):
        k1 = f(x)
        k2 = f(x + 0.5 * h * k1)
        k3 = f(x + 0.5 * h * k2)
        k4 = f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def one_step_errors(model: TSModel, n_samples: int = 100, seed: int = 0, n_sub: int = 5) -> dict:
    """One-step error of both forms against the nonlinear step, over the operating box.

    States are sampled uniformly in the box (positions and velocities within the limits),
    torques within the torque limit. The error is ``‖x⁺_form − x⁺_exact‖`` relative to
    ``‖x⁺_exact − x‖`` (the step's own size), per sample. The reference is RK4 with ``n_sub``
    sub-steps (its own error is orders of magnitude below either form's); a sample where it
    or a form's is not finite (iCub's URDF allows 100 rad/s: its Coriolis terms overflow at the
    box's corners) is left out and counted.

    Returns
    -------
    dict
        ``standard`` and ``descriptor``: ``max_rel``, ``rms_rel`` and ``max_abs`` (rad, rad/s);
        ``left_out``: the samples without a finite reference.
    """
    rng = np.random.default_rng(seed)
    ch = model.dyn.chain
    lo = np.array([-ch.qd_max[0], -ch.qd_max[1], ch.q_min[0], ch.q_min[1]])
    hi = np.array([ch.qd_max[0], ch.qd_max[1], ch.q_max[0], ch.q_max[1]])
    X = rng.uniform(lo, hi, size=(n_samples, 4))
    U = rng.uniform(-ch.torque_limit, ch.torque_limit, size=(n_samples, 2))
    H = model.memberships(X)
    errs: dict[str, list[tuple[float, float]]] = {"standard": [], "descriptor": []}
    left_out = 0
    for x, u, h in zip(X, U, H, strict=True):
        with np.errstate(all="ignore"):
            exact = _exact_step(model, x, u, n_sub)
        if not np.all(np.isfinite(exact)):
            left_out += 1
            continue
        Ad, Bd = model.blend(h, discrete=True)
        with np.errstate(all="ignore"):
            size = max(float(np.linalg.norm(exact - x)), 1e-300)
        steps = {
            "standard": Ad @ x + Bd @ u,
            "descriptor": descriptor_step(model.dyn, x, u, model.ts),
        }
        with np.errstate(all="ignore"):
            e = {form: float(np.linalg.norm(nxt - exact)) for form, nxt in steps.items()}
        if not all(np.isfinite(v) for v in e.values()) or not np.isfinite(size):
            left_out += 1
            continue
        for form, v in e.items():
            errs[form].append((v / size, v))
    out: dict = {"left_out": left_out}
    for form, v in errs.items():
        rel, ab = np.array(v).T if v else (np.full(1, np.nan), np.full(1, np.nan))
        out[form] = {
            "max_rel": float(rel.max()),
            "rms_rel": float(np.sqrt(np.mean(rel**2))),
            "max_abs": float(ab.max()),
        }
    return out
