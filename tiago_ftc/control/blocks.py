"""Runtime laws, observers and estimators as symbolic CasADi blocks (docs/synthesis.md, §8).

Observers and fault estimators share one protocol, :class:`Block`: ``n_state``,
``initial(x0)`` (NumPy), ``estimate(s, sig)`` returning the named signals the block provides at
sample ``k``, and ``step(s, sig)`` returning its next state. ``sig`` (:class:`Signals`) holds the
symbolic signals of sample ``k`` that blocks may read. The closed loop
(:mod:`tiago_ftc.sim.closed_loop`) composes them into one CasADi function, so the same code
serves a one-step call and the compiled horizon.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import casadi as ca
import numpy as np

from tiago_ftc.takagi_sugeno.model import OUTPUT_MATRIX as OUTPUT_C
from tiago_ftc.takagi_sugeno.premises import memberships_casadi

__all__ = [
    "Block",
    "Signals",
    "Scheduler",
    "PDCLaw",
    "ApkarianFilter",
    "IntegralStates",
    "PDLaw",
    "RUIO",
    "PIObserver",
    "FullState",
    "ReferenceEstimator",
    "OracleEstimator",
    "ObserverEstimator",
    "NoEstimator",
    "LowPassEstimator",
    "blend",
    "saturate",
]


@dataclass
class Signals:
    """Symbolic signals of one sample that blocks read (filled in as the loop is composed).

    Attributes
    ----------
    y : (3,) SX
        Measurements ``[θ̇2, θ1, θ2]`` (with noise), rad/s, rad.
    qd : (2,) SX
        True joint velocities (only :class:`FullState` reads them: θ̇1 measured), rad/s.
    f_true : (2,) SX
        True fault torques at the sample time (only :class:`OracleEstimator`), N·m.
    h : (n_rules,) SX
        Memberships at the controller's state estimate.
    u : (2,) SX
        Known input of the gravity-free TS model, ``τ_applied − G(θ)``, N·m.
    x_hat : (4,) SX
        State estimate ``[θ̇1, θ̇2, θ1, θ2]`` (set by the observer).
    f_obs : (2,) SX
        The observer's own fault estimate (zeros when it has none), N·m.
    """

    y: ca.SX
    qd: ca.SX
    f_true: ca.SX
    h: ca.SX | None = None
    u: ca.SX | None = None
    x_hat: ca.SX | None = None
    f_obs: ca.SX | None = None
    extra: dict = field(default_factory=dict)


class Block(Protocol):
    """What the loop needs of an observer or an estimator."""

    n_state: int

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        """Initial state (NumPy), optionally consistent with a known plant state ``x0``."""
        ...

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        """Signals this block provides at sample ``k`` (``x_hat``/``f_obs`` or ``f_hat``)."""
        ...

    def step(self, s: ca.SX, sig: Signals) -> ca.SX:
        """Next state of the block."""
        ...


def blend(h: ca.SX, mats: np.ndarray) -> ca.SX:
    """``Σ_i h_i M_i`` for constant vertex matrices ``mats`` (n_rules, r, c)."""
    out = 0
    for i in range(mats.shape[0]):
        out = out + h[i] * ca.DM(mats[i])
    return out


def saturate(u: ca.SX, limit) -> ca.SX:
    """Element-wise clip to ``[−limit, limit]`` (a scalar, or one limit per element)."""
    lim = ca.DM(np.broadcast_to(np.asarray(limit, float), (u.shape[0],)).copy())
    return ca.fmin(ca.fmax(u, -lim), lim)


@dataclass(frozen=True)
class Scheduler:
    """Premises of an (estimated) state and their product memberships (docs/model.md)."""

    premise_fns: tuple[ca.Function, ...]
    lower: np.ndarray
    upper: np.ndarray
    names: tuple[str, ...] = ()  # the premises' labels ("zeta1 = 1/M11(theta2)" …), for reports

    def premises(self, x: ca.SX) -> ca.SX:
        """z (p×1) at state x = [θ̇1, θ̇2, θ1, θ2]."""
        return ca.vertcat(*[f(x) for f in self.premise_fns])

    def memberships(self, x: ca.SX) -> tuple[ca.SX, ca.SX]:
        """(z, h) with z clipped inside :func:`memberships_casadi`."""
        z = self.premises(x)
        return z, memberships_casadi(z, self.lower, self.upper)


@dataclass(frozen=True)
class PDCLaw:
    """``u_f = −Σ h_i K_i ξ̃`` (eq. 4.1) with ξ̃ = [x_I; x − x_ref; τ].

    With ``F`` and ``P`` (a design of ``conditions: nonquadratic``) the non-PDC law
    ``u_f = −F(h) P(h)⁻¹ ξ̃`` instead, ``F(h) = Σ h_i F_i``, ``P(h) = Σ h_i P_i``: a linear
    solve per sample (symbolic, so that the compiled loop and the C export carry it).
    With ``scheduler`` (a design on the descriptor form) ``h`` are that scheduler's memberships
    of the same state, its own rules, not the observer's.
    """

    K: np.ndarray  # (n_rules, 2, n_xi)
    F: np.ndarray | None = None  # (n_rules, 2, n_xi)
    P: np.ndarray | None = None  # (n_rules, n_xi, n_xi)
    scheduler: Scheduler | None = None

    def __call__(self, h: ca.SX, xi: ca.SX) -> ca.SX:
        if self.P is None:
            return -blend(h, self.K) @ xi
        return -blend(h, self.F) @ ca.solve(blend(h, self.P), xi)


@dataclass(frozen=True)
class ApkarianFilter:
    """``τ(k+1) = (1 − ψTs) τ(k) + ψTs u_f(k)`` (eq. 4.3, sign corrected)."""

    psi: float
    ts: float
    n_state: int = 2

    def initial(self) -> np.ndarray:
        return np.zeros(2)

    def step(self, tau: ca.SX, u_f: ca.SX) -> ca.SX:
        return (1.0 - self.psi * self.ts) * tau + self.psi * self.ts * u_f


@dataclass(frozen=True)
class IntegralStates:
    """``x_I(k+1) = x_I(k) + κ (θ(k) − θ_des(k))`` (eq. 4.10; κ = 1 per sample or Ts, docs/fidelity.md)."""

    gain: float = 1.0
    n_state: int = 2

    def initial(self) -> np.ndarray:
        return np.zeros(2)

    def step(self, xi: ca.SX, theta: ca.SX, theta_des: ca.SX) -> ca.SX:
        return xi + self.gain * (theta - theta_des)


@dataclass(frozen=True)
class PDLaw:
    """The robot's joint loop, per joint, SI gains (docs/simulation.md).

    ``reference="trajectory"``: ``τ = Kp (θ_des − θ) + Kd (θ̇_des − θ̂̇)``;
    ``reference="pose"``: position set-points only, ``τ = Kp (θ_des − θ) − Kd θ̂̇`` (what a
    Dynamixel position loop does with a goal position and no velocity profile).
    """

    Kp: np.ndarray
    Kd: np.ndarray
    reference: str = "trajectory"

    def __call__(self, x: ca.SX, theta_des: ca.SX, dtheta_des: ca.SX) -> ca.SX:
        v_ref = dtheta_des if self.reference == "trajectory" else 0.0
        return ca.DM(self.Kp) * (theta_des - x[2:4]) + ca.DM(self.Kd) * (v_ref - x[0:2])


@dataclass(frozen=True)
class RUIO:
    """RUIO-TS (eq. 5.4): ``ν⁺ = Σh(N_i ν + G_i u + L_i y)``, ``x̂ = ν − E y``."""

    E: np.ndarray
    N: np.ndarray
    G: np.ndarray
    L: np.ndarray
    n_state: int = 4

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        """ν(0): zero (docs/simulation.md), or such that x̂(0) = x0 (``x0`` with the measured channels)."""
        if x0 is None:
            return np.zeros(4)
        return np.asarray(x0, float) + self.E @ (OUTPUT_C @ np.asarray(x0, float))

    def estimate(self, nu: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        """x̂; the RUIO has no fault estimate of its own (zeros)."""
        return {"x_hat": nu - ca.DM(self.E) @ sig.y, "f_obs": ca.SX.zeros(2)}

    def step(self, nu: ca.SX, sig: Signals) -> ca.SX:
        h = sig.h
        return blend(h, self.N) @ nu + blend(h, self.G) @ sig.u + blend(h, self.L) @ sig.y


@dataclass(frozen=True)
class PIObserver:
    """TS PI observer on ``[x; f]`` (docs/synthesis.md), predictor form."""

    A_a: np.ndarray
    B_a: np.ndarray
    C_a: np.ndarray
    L: np.ndarray
    n_state: int = 6

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        """x̂_a(0): zero, or ``[x0; 0]``."""
        return np.zeros(6) if x0 is None else np.concatenate([np.asarray(x0, float), np.zeros(2)])

    def estimate(self, xa: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        return {"x_hat": xa[0:4], "f_obs": xa[4:6]}

    def step(self, xa: ca.SX, sig: Signals) -> ca.SX:
        h = sig.h
        innov = sig.y - ca.DM(self.C_a) @ xa
        return blend(h, self.A_a) @ xa + blend(h, self.B_a) @ sig.u + blend(h, self.L) @ innov


@dataclass(frozen=True)
class FullState:
    """No observer: θ̇1 is measured (step tests of thesis §7.1)."""

    n_state: int = 0

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        return np.zeros(0)

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        return {"x_hat": ca.vertcat(sig.qd[0], sig.y), "f_obs": ca.SX.zeros(2)}

    def step(self, s: ca.SX, sig: Signals) -> ca.SX:
        return s


@dataclass(frozen=True)
class ReferenceEstimator:
    """Reference-control fault estimate (docs/synthesis.md reading of eqs. 5.11–5.12).

    ``f̂(k−1) = Θ_f [x̂(k) − (A(x̂(k−1)) x̂(k−1) + B(x̂(k−1)) u(k−1))]_vel`` with Θ_f the inverse
    of the velocity rows of the blended discrete B. State: ``[x̂(k−1) (4); u(k−1) (2); valid]``.
    """

    Ad: np.ndarray
    Bd: np.ndarray
    scheduler: Scheduler
    n_state: int = 7

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        return np.zeros(7)

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        x_prev, u_prev, valid = s[0:4], s[4:6], s[6]
        _, h_prev = self.scheduler.memberships(x_prev)
        A = blend(h_prev, self.Ad)
        B = blend(h_prev, self.Bd)
        resid = sig.x_hat - (A @ x_prev + B @ u_prev)
        return {"f_hat": valid * ca.solve(B[0:2, :], resid[0:2])}

    def step(self, s: ca.SX, sig: Signals) -> ca.SX:
        return ca.vertcat(sig.x_hat, sig.u, 1.0)


@dataclass(frozen=True)
class LowPassEstimator:
    """A first-order low-pass on another estimator's f̂: ``f(k) = f(k−1) + a (f̂_inner(k) − f(k−1))``.

    ``a = Ts / (τ + Ts)``; state ``[inner state; f(k−1) (2)]``.
    """

    inner: object
    a: float

    @property
    def n_state(self) -> int:
        return self.inner.n_state + 2

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        return np.concatenate([self.inner.initial(x0), np.zeros(2)])

    def _split(self, s):
        n = self.inner.n_state
        return s[0:n], s[n : n + 2]

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        inner, prev = self._split(s)
        raw = self.inner.estimate(inner, sig)["f_hat"]
        f = prev + self.a * (raw - prev)
        sig.extra["lowpass_f_hat"] = f  # the step stores it; building it twice doubles the loop
        return {"f_hat": f}

    def step(self, s: ca.SX, sig: Signals) -> ca.SX:
        inner, _ = self._split(s)
        f = sig.extra.get("lowpass_f_hat")
        if f is None:  # step without estimate: the block protocol allows it
            f = self.estimate(s, sig)["f_hat"]
        return ca.vertcat(self.inner.step(inner, sig), f)


@dataclass(frozen=True)
class _Stateless:
    """Base of the estimators without state."""

    n_state: int = 0

    def initial(self, x0: np.ndarray | None = None) -> np.ndarray:
        return np.zeros(0)

    def step(self, s: ca.SX, sig: Signals) -> ca.SX:
        return s


@dataclass(frozen=True)
class OracleEstimator(_Stateless):
    """f̂ = the true fault torque (a reference for what perfect estimation would give)."""

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        return {"f_hat": sig.f_true}


@dataclass(frozen=True)
class ObserverEstimator(_Stateless):
    """f̂ = the observer's own fault estimate (the TS PI observer's f̂)."""

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        return {"f_hat": sig.f_obs}


@dataclass(frozen=True)
class NoEstimator(_Stateless):
    """f̂ ≡ 0."""

    def estimate(self, s: ca.SX, sig: Signals) -> dict[str, ca.SX]:
        return {"f_hat": ca.SX.zeros(2)}
