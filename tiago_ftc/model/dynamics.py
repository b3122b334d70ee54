"""Symbolic rigid-body dynamics of a serial chain and its NumPy facade :class:`HeadDynamics`.

All functions are CasADi ``Function`` objects derived once from the recursive Newton–Euler
algorithm; the later stages (TS model, compiled simulation) reuse them directly.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.errors import ConfigError
from tiago_ftc.model.chain import Chain
from tiago_ftc.model.rnea import forward_kinematics, rnea

__all__ = [
    "HeadDynamics",
    "derive_dynamics",
    "DynamicsFunctions",
    "force_vector",
    "force_components",
    "force_from_components",
]


@dataclass(frozen=True)
class DynamicsFunctions:
    """CasADi functions of the chain (``n`` joints; all column vectors).

    Attributes
    ----------
    inverse : Function
        ``(q, qd, qdd) -> tau``.
    mass : Function
        ``q -> M (n×n)``, ``M = ∂tau/∂qdd``.
    gravity : Function
        ``q -> G``, ``G = tau(q, 0, 0)``.
    bias : Function
        ``(q, qd) -> h``, Coriolis and centrifugal torques.
    coriolis : Function
        ``(q, qd) -> C`` with ``C qd = h`` (Christoffel symbols), so ``Ṁ - 2C`` is skew.
    forward : Function
        ``(q, qd, tau, f) -> qdd`` solving ``M qdd = tau + f - h - G``.
    fault_point : Function
        ``q -> p (3)``, point of application of the external force in the base frame.
    fault_jacobian : Function
        ``q -> J (3×n)``, translational Jacobian of that point.
    fault_torques : Function
        ``(q, F) -> f = Jᵀ F``.
    potential : Function
        ``q -> V``, gravitational potential energy, J.
    kinetic : Function
        ``(q, qd) -> T``, kinetic energy, J.
    com_positions : Function
        ``q -> (3×n)`` COG of every link in the base frame.
    """

    inverse: ca.Function
    mass: ca.Function
    gravity: ca.Function
    bias: ca.Function
    coriolis: ca.Function
    forward: ca.Function
    fault_point: ca.Function
    fault_jacobian: ca.Function
    fault_torques: ca.Function
    potential: ca.Function
    kinetic: ca.Function
    com_positions: ca.Function


def derive_dynamics(chain: Chain) -> DynamicsFunctions:
    """Derive M, G, h, C and forward dynamics symbolically (docs/model.md).

    Parameters
    ----------
    chain : Chain

    Returns
    -------
    DynamicsFunctions
    """
    n = chain.n
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
    tau_full = rnea(chain, q, qd, qdd)
    M = ca.jacobian(tau_full, qdd)
    G = ca.substitute(tau_full, ca.vertcat(qd, qdd), ca.SX.zeros(2 * n))
    h = ca.simplify(ca.substitute(tau_full, qdd, ca.SX.zeros(n)) - G)
    # Christoffel symbols of the first kind: C_kj = Σ_i c_ijk qd_i.
    dM = [ca.jacobian(M[:, j], q) for j in range(n)]  # dM[j][k, i] = ∂M_kj/∂q_i
    C = ca.SX.zeros(n, n)
    for k in range(n):
        for j in range(n):
            for i in range(n):
                c = 0.5 * (dM[j][k, i] + dM[i][k, j] - dM[j][i, k])
                C[k, j] += c * qd[i]
    tau, fext = ca.SX.sym("tau", n), ca.SX.sym("f", n)
    qdd_sol = ca.solve(M, tau + fext - h - G)

    frames = forward_kinematics(chain, q)
    coms = [frames[i][1] + frames[i][0] @ ca.DM(chain.com[i]) for i in range(n)]
    R_f, p_f = frames[chain.fault_link]
    point = p_f + R_f @ ca.DM(chain.fault_point)
    J = ca.jacobian(point, q)
    force = ca.SX.sym("F", 3)
    g = ca.DM(chain.gravity)
    V = sum(-float(chain.mass[i]) * ca.dot(g, coms[i]) for i in range(n))
    T = 0.5 * ca.dot(qd, M @ qd)

    return DynamicsFunctions(
        inverse=ca.Function(
            "inverse_dynamics", [q, qd, qdd], [tau_full], ["q", "qd", "qdd"], ["tau"]
        ),
        mass=ca.Function("mass_matrix", [q], [M], ["q"], ["M"]),
        gravity=ca.Function("gravity", [q], [G], ["q"], ["G"]),
        bias=ca.Function("bias", [q, qd], [h], ["q", "qd"], ["h"]),
        coriolis=ca.Function("coriolis", [q, qd], [C], ["q", "qd"], ["C"]),
        forward=ca.Function(
            "forward_dynamics", [q, qd, tau, fext], [qdd_sol], ["q", "qd", "tau", "f"], ["qdd"]
        ),
        fault_point=ca.Function("fault_point", [q], [point], ["q"], ["p"]),
        fault_jacobian=ca.Function("fault_jacobian", [q], [J], ["q"], ["J"]),
        fault_torques=ca.Function("fault_torques", [q, force], [J.T @ force], ["q", "F"], ["f"]),
        potential=ca.Function("potential", [q], [V], ["q"], ["V"]),
        kinetic=ca.Function("kinetic", [q, qd], [T], ["q", "qd"], ["T"]),
        com_positions=ca.Function("com_positions", [q], [ca.horzcat(*coms)], ["q"], ["p"]),
    )


def force_vector(magnitude, phi, axis: str = "x"):
    """External force in the base frame from magnitude and orientation (docs/model.md).

    ``phi = 0`` presses straight down; ``phi`` leans the force about the base ``axis``:
    ``F = |F|·Rot_axis(phi)·(0, 0, -1)``. Works on floats, NumPy arrays and CasADi symbols.

    Parameters
    ----------
    magnitude : float or array, N
    phi : float or array, rad
    axis : {"x", "y"}

    Returns
    -------
    F : (3,) sequence (list of three entries of the input's type)
    """
    sin = ca.sin if isinstance(phi, ca.SX | ca.MX) else np.sin
    cos = ca.cos if isinstance(phi, ca.SX | ca.MX) else np.cos
    if axis == "x":
        return [0.0 * magnitude, magnitude * sin(phi), -magnitude * cos(phi)]
    if axis == "y":
        return [-magnitude * sin(phi), 0.0 * magnitude, -magnitude * cos(phi)]
    raise ValueError(f"unknown fault axis {axis!r}; expected 'x' or 'y'")


def force_components(magnitude, phi, axis: str = "x") -> tuple[np.ndarray, np.ndarray]:
    """The two non-zero base-frame components of :func:`force_vector`, in NumPy.

    Returns ``(lateral, vertical)``: ``F_y`` (axis ``x``) or ``F_x`` (axis ``y``), and ``F_z``.
    The same values as :func:`force_vector` bit for bit (``−(m·c)`` is ``(−m)·c``: rounding is
    symmetric); a scalar ``phi`` (a constant orientation) costs one sine and one cosine.
    """
    magnitude, phi = np.asarray(magnitude, float), np.asarray(phi, float)
    if axis not in ("x", "y"):
        raise ValueError(f"unknown fault axis {axis!r}; expected 'x' or 'y'")
    lateral = magnitude * np.sin(phi)
    vertical = magnitude * np.cos(phi)
    np.negative(vertical, out=vertical)
    if axis == "y":
        np.negative(lateral, out=lateral)
    return lateral, vertical


def force_from_components(lateral, vertical, axis: str = "x"):
    """The base-frame force ``(3,)`` of :func:`force_components` (CasADi or NumPy entries).

    The third axis' component is a structural zero, as :func:`force_vector`'s ``0·|F|`` is
    once CasADi has simplified it.
    """
    if axis == "x":
        return [0.0, lateral, vertical]
    if axis == "y":
        return [lateral, 0.0, vertical]
    raise ValueError(f"unknown fault axis {axis!r}; expected 'x' or 'y'")


def _vec(x, n: int, name: str) -> np.ndarray:
    arr = np.asarray(x, dtype=float).reshape(-1)
    if arr.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got {np.shape(x)}")
    return arr


_MODELS: dict[str, HeadDynamics] = {}  # HeadDynamics.from_config's, by robot config
_MAX_MODELS = 16


@dataclass(frozen=True)
class HeadDynamics:
    """NumPy facade over the CasADi dynamics of a pan–tilt head (docs/architecture.md).

    Examples
    --------
    >>> dyn = HeadDynamics.default()
    >>> round(float(dyn.mass_matrix([0.0, 0.0])[0, 0]), 6)
    0.005509
    """

    config: RobotConfig
    chain: Chain = field(repr=False)
    fn: DynamicsFunctions = field(repr=False)

    @classmethod
    def from_config(cls, cfg: RobotConfig) -> HeadDynamics:
        """Build from a validated :class:`RobotConfig`.

        Built once per process and robot (by content): a batch builds a loop per run from a
        handful of robots. The result is
        immutable (CasADi functions), so sharing it changes nothing.
        """
        key = cfg.model_dump_json()
        dyn = _MODELS.get(key)
        if dyn is None:
            chain = Chain.from_config(cfg)
            dyn = cls(config=cfg, chain=chain, fn=derive_dynamics(chain))
            dyn._check_mass_matrix()
            if len(_MODELS) >= _MAX_MODELS:  # a sweep over robots keeps the latest ones only
                del _MODELS[next(iter(_MODELS))]
            _MODELS[key] = dyn
        return dyn

    @functools.cached_property
    def stops(self) -> ca.Function | None:
        """``(q, q̇) -> τ`` of the joints' stops (``RobotConfig.joint_stops``), or None.

        Beyond a position limit (plus the margin) the joint feels ``−k δ − c q̇``, clipped so
        that it never pulls the joint further out: ``k = ω² m``, ``c = 2ζω m`` with m the joint's
        smallest inertia M_jj over the position limits (the stop's dynamics the same on every
        head, and stable for RK4 sub-steps h with ω h ≤ 1)."""
        cfg = self.config.joint_stops
        if cfg is None:
            return None
        m = self._smallest_inertias()
        k = cfg.omega**2 * m
        c = 2.0 * cfg.damping_ratio * cfg.omega * m
        margin = np.deg2rad(cfg.margin_deg)
        lo, hi = self.chain.q_min - margin, self.chain.q_max + margin
        q, qd = ca.SX.sym("q", self.n), ca.SX.sym("qd", self.n)
        tau = []
        for j in range(self.n):
            push_down = ca.fmin(0.0, -k[j] * (q[j] - hi[j]) - c[j] * qd[j])
            push_up = ca.fmax(0.0, -k[j] * (q[j] - lo[j]) - c[j] * qd[j])
            tau.append(ca.if_else(q[j] > hi[j], push_down, ca.if_else(q[j] < lo[j], push_up, 0.0)))
        return ca.Function("joint_stops", [q, qd], [ca.vertcat(*tau)])

    def _smallest_inertias(self) -> np.ndarray:
        """Per joint, the smallest M_jj over a grid of the joints after the first (M depends on
        those only), kg·m²."""
        grids = [
            np.deg2rad(np.linspace(*j.limits.position_deg, 61)) for j in self.config.joints[1:]
        ]
        poses = np.array(np.meshgrid(*grids, indexing="ij")).reshape(len(grids), -1)
        Q = np.vstack([np.zeros(poses.shape[1]), poses])
        M = np.asarray(self.fn.mass.map(Q.shape[1])(Q)).reshape(self.n, Q.shape[1], self.n)
        return np.array([M[j, :, j].min() for j in range(self.n)])

    @functools.cached_property
    def plant(self) -> tuple[ca.Function, ca.Function]:
        """:func:`derive_plant` of this head, derived once: ``(forward, fault_torques)``."""
        return derive_plant(self.chain)

    def _check_mass_matrix(self) -> None:
        """M(q) positive definite over the joints' position limits (it depends on the joints
        after the first only): a joint that moves no inertia (a point-mass body on its axis)
        has no dynamics to control — refused with the pose where it happens (exit 2)."""
        grids = [
            np.deg2rad(np.linspace(*j.limits.position_deg, 61)) for j in self.config.joints[1:]
        ]
        poses = np.array(np.meshgrid(*grids, indexing="ij")).reshape(len(grids), -1)
        Q = np.vstack([np.zeros(poses.shape[1]), poses])
        M = np.asarray(self.fn.mass.map(Q.shape[1])(Q)).reshape(self.n, Q.shape[1], self.n)
        M = np.moveaxis(M, 1, 0)
        eig = np.linalg.eigvalsh(M)
        k = int(np.argmin(eig[:, 0]))
        if eig[k, 0] <= 1e-9 * float(np.abs(eig).max()):
            pose = ", ".join(
                f"{j.name} = {d:.1f}°"
                for j, d in zip(self.config.joints[1:], np.rad2deg(Q[1:, k]), strict=True)
            )
            raise ConfigError(
                f"robot {self.config.name!r}: the mass matrix is singular at {pose} (smallest "
                f"eigenvalue {eig[k, 0]:.3g} kg·m²): a joint moves no inertia there, so it has "
                "no dynamics to control; give its bodies their inertia",
                file=self.config.source,
                key_path=f"robot[{self.config.name}].joints",
            )

    @classmethod
    def from_yaml(cls, path: str | Path) -> HeadDynamics:
        """Build from a robot YAML file (raises :class:`~tiago_ftc.errors.ConfigError`)."""
        return cls.from_config(load_config(path, RobotConfig))

    @classmethod
    def from_file(cls, path: str | Path) -> HeadDynamics:
        """Build from a robot YAML (``.yaml``/``.yml``, DH rows or an ``urdf:`` key) or a ``.urdf``."""
        cfg = load_config(path, RobotConfig)
        try:
            return cls.from_config(cfg)
        except ConfigError as exc:  # the mass-matrix check: name the file the user gave
            raise ConfigError(exc.detail, file=str(path), key_path=exc.key_path) from None

    @classmethod
    def default(cls) -> HeadDynamics:
        """The TIAGo head of thesis Table 3.2 (``configs/robot/tiago_head.yaml``)."""
        return cls.from_yaml(default_config_path("robot", "tiago_head"))

    @property
    def n(self) -> int:
        """Number of joints."""
        return self.chain.n

    def inverse_dynamics(self, q, qd, qdd) -> np.ndarray:
        """``tau = M qdd + h + G``, N·m, shape (n,)."""
        n = self.n
        out = self.fn.inverse(_vec(q, n, "q"), _vec(qd, n, "qd"), _vec(qdd, n, "qdd"))
        return np.asarray(out).reshape(n)

    def mass_matrix(self, q) -> np.ndarray:
        """Joint-space inertia matrix M(q), kg·m², shape (n, n)."""
        return np.asarray(self.fn.mass(_vec(q, self.n, "q")))

    def joint_inertias(self, n: int = 25) -> np.ndarray:
        """Each joint's inertia M_jj at the middle of its range over the second joint's limits
        (M depends on it alone), kg·m², shape (2,)."""
        lo, hi = self.chain.q_min[1], self.chain.q_max[1]
        diag = np.array([np.diag(self.mass_matrix([0.0, q2])) for q2 in np.linspace(lo, hi, n)])
        return 0.5 * (diag.min(axis=0) + diag.max(axis=0))

    def gravity(self, q) -> np.ndarray:
        """Gravity torques G(q), N·m, shape (n,)."""
        return np.asarray(self.fn.gravity(_vec(q, self.n, "q"))).reshape(self.n)

    def bias(self, q, qd) -> np.ndarray:
        """Coriolis and centrifugal torques h(q, qd), N·m, shape (n,)."""
        return np.asarray(self.fn.bias(_vec(q, self.n, "q"), _vec(qd, self.n, "qd"))).reshape(
            self.n
        )

    def coriolis_matrix(self, q, qd) -> np.ndarray:
        """Christoffel Coriolis matrix C(q, qd) with ``C qd = h``, shape (n, n)."""
        return np.asarray(self.fn.coriolis(_vec(q, self.n, "q"), _vec(qd, self.n, "qd")))

    def forward_dynamics(self, q, qd, tau, f_ext=None) -> np.ndarray:
        """Accelerations from torques: ``M qdd = tau + f_ext - h - G``, rad/s², shape (n,).

        Parameters
        ----------
        q, qd : (n,) array_like
        tau : (n,) array_like
            Actuator torques, N·m.
        f_ext : (n,) array_like, optional
            External joint torques (e.g. from :meth:`fault_torques`), N·m.
        """
        n = self.n
        f = np.zeros(n) if f_ext is None else _vec(f_ext, n, "f_ext")
        out = self.fn.forward(_vec(q, n, "q"), _vec(qd, n, "qd"), _vec(tau, n, "tau"), f)
        return np.asarray(out).reshape(n)

    def cog_position(self, q) -> np.ndarray:
        """Point of application of the fault force (COG2) in the base frame, m, shape (3,)."""
        return np.asarray(self.fn.fault_point(_vec(q, self.n, "q"))).reshape(3)

    def fault_jacobian(self, q) -> np.ndarray:
        """Translational Jacobian of that point, shape (3, n)."""
        return np.asarray(self.fn.fault_jacobian(_vec(q, self.n, "q")))

    def fault_torques(self, q, force) -> np.ndarray:
        """Joint torques ``Jᵀ F`` of a base-frame force at COG2, N·m, shape (n,)."""
        return np.asarray(
            self.fn.fault_torques(_vec(q, self.n, "q"), _vec(force, 3, "force"))
        ).reshape(self.n)

    def fault_torques_polar(self, q, magnitude: float, phi: float) -> np.ndarray:
        """Joint torques of a force given by magnitude (N) and orientation phi (rad)."""
        return self.fault_torques(q, force_vector(magnitude, phi, self.chain.fault_axis))

    def energy(self, q, qd) -> float:
        """Total mechanical energy ``T + V``, J."""
        n = self.n
        T = float(self.fn.kinetic(_vec(q, n, "q"), _vec(qd, n, "qd")))
        return T + float(self.fn.potential(_vec(q, n, "q")))


def derive_plant(chain: Chain) -> tuple[ca.Function, ca.Function]:
    """Forward dynamics and fault torques with symbolic plant/model mismatch (docs/simulation.md): the
    simulated plant. Its joint-angle trigonometry is :func:`tiago_ftc.model.trig.sincos`
    (arithmetic, within 1 ulp of the C library's), so that a batched step vectorises it.

    Returns
    -------
    forward : Function
        ``(q, qd, tau, f, p) -> qdd`` with ``p = [δm2, δL, δI]`` relative parameter errors.
    fault_torques : Function
        ``(q, F, p) -> Jᵀ F`` at the (possibly displaced) COG2.
    """
    from tiago_ftc.model.rnea import joint_angles, link_inertials
    from tiago_ftc.model.trig import sincos

    n = chain.n
    q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
    p = ca.SX.sym("p", 3)
    # The kinematics in symbols S_i = sin θ_i, C_i = cos θ_i, replaced at the end by the
    # arithmetic pair of tiago_ftc.model.trig: the RK4 stages hold 48 of the 49 sin/cos pairs of
    # a sweep's step, and as arithmetic they vectorise across the batch's SIMD lanes (the C
    # library's calls do not), the same bits on every backend. Derivatives in q go through
    # the chain rule (dS/dθ = C, dC/dθ = −S), so that no derivative of the polynomials is built.
    S, C = ca.SX.sym("S", n), ca.SX.sym("C", n)
    trig = [(S[i], C[i]) for i in range(n)]
    tau_full = rnea(chain, q, qd, qdd, mismatch=p, trig=trig)
    M = ca.jacobian(tau_full, qdd)
    b = ca.substitute(tau_full, qdd, ca.SX.zeros(n))  # h + G
    tau, fext = ca.SX.sym("tau", n), ca.SX.sym("f", n)
    _, com, _ = link_inertials(chain, p)
    R_f, p_f = forward_kinematics(chain, q, trig=trig)[chain.fault_link]
    point = np.asarray(chain.fault_point, float).reshape(3)
    if chain.fault_link == n - 1 and np.allclose(point, chain.com[-1]):
        pt = com[-1]  # the force acts at the (displaced) COG2
    else:
        pt = ca.DM(point)
    x = p_f + R_f @ pt
    J = ca.jacobian(x, q) + ca.jacobian(x, S) @ ca.diag(C) - ca.jacobian(x, C) @ ca.diag(S)
    force = ca.SX.sym("F", 3)
    pairs = [sincos(th) for th in joint_angles(chain, q)]
    arith = ca.vertcat(*[s for s, _ in pairs], *[c for _, c in pairs])
    qdd_sol, f_sol = ca.substitute(
        [ca.solve(M, tau + fext - b), J.T @ force], [ca.vertcat(S, C)], [arith]
    )
    forward = ca.Function(
        "plant_forward", [q, qd, tau, fext, p], [qdd_sol], ["q", "qd", "tau", "f", "p"], ["qdd"]
    )
    fault = ca.Function("plant_fault_torques", [q, force, p], [f_sol], ["q", "F", "p"], ["f"])
    return forward, fault
