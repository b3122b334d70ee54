"""Augmented discrete models for synthesis: PDC (docs/synthesis.md), RUIO (§6), PI observer (§7)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiago_ftc.takagi_sugeno.model import TSModel

__all__ = [
    "AugmentedModel",
    "augment_pdc",
    "augment_descriptor",
    "ruio_fault_directions",
    "pi_observer_model",
    "POSITION_SELECT",
]

#: C_des: selects [θ1, θ2] from x = [θ̇1, θ̇2, θ1, θ2].
POSITION_SELECT = np.array([[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class AugmentedModel:
    """Vertex models with a common input matrix.

    Attributes
    ----------
    A : (n_rules, n_x, n_x) ndarray
    B : (n_x, n_u) ndarray
        Common to all rules.
    state_names : list of str
    integral : bool
        Whether the first two states are the integral states.
    integral_gain : float
        κ of ``x_I(k+1) = x_I(k) + κ (θ − θ_des)``: 1 (per-sample sum) or Ts (time integral).
    joints : tuple of int
        Which joints' Bryson weights the states stand for (``(0, 1)`` for the head; a one-joint
        bench uses the weights of the joint it reproduces).
    E : (n_rules, n_x, n_x) ndarray or None
        The descriptor form's left-hand matrices (``E_i ξ⁺ = A_i ξ + B u``,
        :func:`augment_descriptor`); None for the standard form (E = I).
    """

    A: np.ndarray
    B: np.ndarray
    state_names: list[str]
    integral: bool
    integral_gain: float = 1.0
    joints: tuple[int, ...] = (0, 1)
    E: np.ndarray | None = None  # (n_rules, n_x, n_x): the descriptor form, E_i ξ⁺ = A_i ξ + B u

    @property
    def n_x(self) -> int:
        """Number of states."""
        return self.A.shape[1]

    @property
    def n_u(self) -> int:
        """Number of inputs."""
        return self.B.shape[1]


def augment_pdc(
    model: TSModel, psi: float, integral: bool = True, integral_gain: float = 1.0
) -> AugmentedModel:
    """Apkarian-filtered (and optionally integral-augmented) vertices (docs/synthesis.md).

    ``ξ = [x_I (2); x (4); τ (2)]`` with

        Ã_i = [[I, κ C_des, 0], [0, A_i, B_i], [0, 0, (1 − ψ Ts) I]],   B̃ = [0; 0; ψ Ts I]

    (sign-corrected eq. 4.3: the filter pole is 1 − ψTs, stable for 0 < ψ ≤ 1/Ts).

    Parameters
    ----------
    model : TSModel
    psi : float
        Filter gain, 1/s.
    integral : bool
        Include the integral states ``x_I(k+1) = x_I(k) + κ (θ(k) − θ_des(k))``.
    integral_gain : float
        κ: 1 sums the error per sample (eq. 4.10 as printed, rad); ``Ts`` makes x_I the time
        integral Σ e·Ts (rad·s), the scale of the thesis's Table 7.2 maxima (docs/fidelity.md).
    """
    return _augmented(model.Ad, model.Bd, None, model.ts, psi, integral, integral_gain)


def _augmented(
    A_x: np.ndarray,
    B_x: np.ndarray,
    E_x: np.ndarray | None,
    ts: float,
    psi: float,
    integral: bool,
    integral_gain: float,
) -> AugmentedModel:
    """The augmented vertices from the plant's (A_x (r, 4, 4), B_x (r, 4, 2) or (4, 2), and
    E_x (r, 4, 4) for the descriptor form), with the filter and integral states around them."""
    a_f = 1.0 - psi * ts
    if not -1.0 < a_f < 1.0 + 1e-12:
        raise ValueError(f"Apkarian filter pole 1 - psi*ts = {a_f} is not stable")
    n_r = len(A_x)
    n_i = 2 if integral else 0
    n = n_i + 4 + 2
    A = np.zeros((n_r, n, n))
    E = None if E_x is None else np.tile(np.eye(n), (n_r, 1, 1))
    B_x = np.broadcast_to(B_x, (n_r, 4, 2))
    for i in range(n_r):
        if integral:
            A[i, :2, :2] = np.eye(2)
            A[i, :2, 2:6] = integral_gain * POSITION_SELECT
        A[i, n_i : n_i + 4, n_i : n_i + 4] = A_x[i]
        A[i, n_i : n_i + 4, n_i + 4 :] = B_x[i]
        A[i, n_i + 4 :, n_i + 4 :] = a_f * np.eye(2)
        if E is not None:
            E[i, n_i : n_i + 4, n_i : n_i + 4] = E_x[i]
    B = np.zeros((n, 2))
    B[n_i + 4 :, :] = psi * ts * np.eye(2)
    names = (["xI1", "xI2"] if integral else []) + [
        "dtheta1",
        "dtheta2",
        "theta1",
        "theta2",
        "tau1",
        "tau2",
    ]
    return AugmentedModel(
        A=A,
        B=B,
        state_names=names,
        integral=integral,
        integral_gain=integral_gain if integral else 1.0,
        E=E,
    )


def augment_descriptor(
    model, psi: float, integral: bool = True, integral_gain: float = 1.0
) -> AugmentedModel:
    """The descriptor form of :func:`augment_pdc`: ``Ẽ_i ξ⁺ = Ã_i ξ + B̃ u`` (docs/synthesis.md).

    With the descriptor vertices ``E_i = blkdiag(M_i, I)``, ``A_i``, ``B = [[Ts I], [0]]`` of
    :func:`~tiago_ftc.takagi_sugeno.descriptor.build_descriptor_model`:

        Ẽ_i = blkdiag(I, D E_i, I),
        Ã_i = [[I, κ C_des, 0], [0, D A_i, D B], [0, 0, (1 − ψ Ts) I]],   B̃ = [0; 0; ψ Ts I],

    ``D = blkdiag(M̄⁻¹, I)`` with M̄ the mean of the vertices' mass matrices (a row scaling: the
    same model, better conditioned).

    Parameters
    ----------
    model : DescriptorModel
    psi, integral, integral_gain
        As :func:`augment_pdc`.
    """
    # The velocity rows divided by the mean vertex mass matrix: a row scaling D (D E ξ⁺ =
    # D A ξ + D B u) leaves every condition congruent to itself, but E's velocity block is then
    # near I rather than at the scale of the inertias (1e-4 kg·m² on a small head), which the
    # interior-point solver needs.
    D = np.eye(4)
    D[:2, :2] = np.linalg.inv(model.E[:, :2, :2].mean(axis=0))
    return _augmented(D @ model.A, D @ model.B, D @ model.E, model.ts, psi, integral, integral_gain)


def ruio_fault_directions(
    model: TSModel, nominal: str = "mean", direction: str = "literal"
) -> tuple[np.ndarray, np.ndarray]:
    """Fault directions for the RUIO (docs/synthesis.md, §14).

    Parameters
    ----------
    model : TSModel
    nominal : {"mean", "min", "max"}
        Vertex statistic of the discrete B11 and B22 in the rule-independent direction.
    direction : {"literal", "tilt", "rule-dependent"}
        ``literal``: R̄ = [B11, B22, 0, 0]ᵀ (eq. 5.10 at a nominal B11); ``tilt``:
        R̄ = [0, B22, 0, 0]ᵀ, which a tilt-only load excites exactly (θ̇1 is unmeasured, so a
        decoupled direction [a, B22] leaves a θ̂̇1 disturbance ∝ B11 f1 − a f2: a = 0 rejects
        every f1 = 0 load). ``rule-dependent`` returns the literal R̄ beside the per-rule R_i.

    Returns
    -------
    R_bar : (4, 1) ndarray
        Rule-independent direction of the discrete vertices.
    R_rules : (n_rules, 4, 1) ndarray
        The thesis's rule-dependent ``R_i = [B_i(1,1), B_i(2,2), 0, 0]ᵀ`` (eq. 5.10).
    """
    b11 = model.Bd[:, 0, 0]
    b22 = model.Bd[:, 1, 1]
    stat = {"mean": np.mean, "min": np.min, "max": np.max}[nominal]
    if direction == "tilt":
        # A tilt torque enters along the second column of B: [B12, B22]. On the thesis head
        # B12 ≡ 0 and this is [0, B22]; with M12 ≠ 0 (an off-axis COM, products of inertia) the
        # pan velocity also feels it, in the continuous ratio B12/B22 at the nominal statistic.
        ratio = stat(model.B[:, 0, 1] / model.B[:, 1, 1])
        a = float(ratio * stat(b22))
    else:
        a = float(stat(b11))
    R_bar = np.array([[a], [stat(b22)], [0.0], [0.0]])
    R_rules = np.zeros((model.n_rules, 4, 1))
    R_rules[:, 0, 0] = b11
    R_rules[:, 1, 0] = b22
    return R_bar, R_rules


def pi_observer_model(model: TSModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fault-augmented vertices ``x_a = [x; f]`` of the TS PI observer (docs/synthesis.md).

    Returns
    -------
    A_a : (n_rules, 6, 6) ndarray
        ``[[A_i, B_i], [0, I]]`` — the joint fault torques enter like the input.
    B_a : (n_rules, 6, 2) ndarray
        ``[B_i; 0]``.
    C_a : (3, 6) ndarray
        ``[C, 0]``.
    """
    n_r = model.n_rules
    A_a = np.zeros((n_r, 6, 6))
    B_a = np.zeros((n_r, 6, 2))
    for i in range(n_r):
        A_a[i, :4, :4] = model.Ad[i]
        A_a[i, :4, 4:] = model.Bd[i]
        A_a[i, 4:, 4:] = np.eye(2)
        B_a[i, :4] = model.Bd[i]
    C_a = np.hstack([model.C, np.zeros((3, 2))])
    return A_a, B_a, C_a
