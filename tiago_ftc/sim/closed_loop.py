"""The compiled closed loop: plant RK4 + observer + estimator + law + compensation (SPEC §13).

One sample is one symbolic CasADi function ``step(state, input) -> (state⁺, log)``; the horizon
is ``step.mapaccum(N)``, a single CasADi call with no Python per step. Everything this module
needs arrives as plain data (:class:`LoopSpec`), so a worker process can rebuild it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from tiago_ftc.config.experiment import ControllerConfig
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.control.blocks import (
    PIO_FIELDS,
    RUIO,
    ApkarianFilter,
    FullState,
    IntegralStates,
    NoEstimator,
    PDCLaw,
    PDLaw,
    PIObserver,
    ReferenceEstimator,
    Scheduler,
    saturate,
)
from tiago_ftc.model.dynamics import HeadDynamics, derive_plant, force_vector
from tiago_ftc.sim.codegen import CompiledLoop, compile_loop, compiler_available
from tiago_ftc.ts.model import build_ts_model

__all__ = ["LoopSpec", "ClosedLoop", "build_closed_loop", "LOG_COLUMNS", "STATE_NAMES"]

#: Logged signals per sample, in order (SI units).
LOG_COLUMNS = [
    "theta1",
    "theta2",
    "dtheta1",
    "dtheta2",
    "theta1_des",
    "theta2_des",
    "dtheta1_des",
    "dtheta2_des",
    "dtheta1_hat",
    "tau1",
    "tau2",
    "f1",
    "f2",
    "f1_hat",
    "f2_hat",
    "xI1",
    "xI2",
    "tauf1",
    "tauf2",
    "uf1",
    "uf2",
    "z1",
    "z2",
    "h1",
    "h2",
    "h3",
    "h4",
    "xhat1",
    "xhat2",
    "xhat3",
    "xhat4",
    "force",
    "phi",
]
STATE_NAMES = ["q1", "q2", "qd1", "qd2", "xI1", "xI2", "tauf1", "tauf2"]


@dataclass(frozen=True)
class LoopSpec:
    """Plain-data description of one closed loop (picklable, JSON-able but for the arrays).

    Attributes
    ----------
    robot : dict
        Robot config. The plant is this robot with the scenario's relative parameter errors,
        which enter the loop as inputs (so one compiled loop serves every mismatch).
    controller : dict
        :class:`ControllerConfig` as a dict.
    premises : str
        TS premise kind used by the synthesis.
    ts, psi : float
        Sample time (s) and Apkarian gain (1/s).
    substeps : int
        RK4 sub-steps per sample.
    arrays : dict
        Synthesis arrays needed: ``pdc`` (K), ``ruio`` or ``pio``, ``ts_model``.
    """

    robot: dict
    controller: dict
    premises: str
    ts: float
    psi: float
    substeps: int
    arrays: dict = field(repr=False)

    def key(self) -> str:
        """Hash of the spec, arrays included (dtype, shape and bytes)."""
        import hashlib

        from tiago_ftc.io import canonical_json

        meta = {
            k: getattr(self, k)
            for k in ("robot", "controller", "premises", "ts", "psi", "substeps")
        }
        hsh = hashlib.sha256(canonical_json(meta).encode())
        for group in sorted(self.arrays):
            for name in sorted(self.arrays[group]):
                a = np.ascontiguousarray(self.arrays[group][name])
                hsh.update(f"{group}/{name}:{a.dtype.str}:{a.shape}".encode())
                hsh.update(a.tobytes())
        return hsh.hexdigest()[:16]


@dataclass
class ClosedLoop:
    """The built loop.

    Attributes
    ----------
    step : casadi.Function
        ``(state, input) -> (state⁺, log)``.
    x0 : callable
        ``(q0, qd0) -> state`` initial state vector.
    n_input : int
        Rows of the per-sample input: ``[θ_des (2), θ̇_des (2), |F| (2s+1), φ (2s+1), noise (3),
        mismatch (3)]``.
    """

    step: ca.Function
    n_state: int
    n_input: int
    substeps: int
    ts: float
    compiled: CompiledLoop | None
    _observer: object
    _n_est: int
    _observer_init: str
    _horizons: dict = field(default_factory=dict)

    def x0(self, q0, qd0) -> np.ndarray:
        """Initial state: plant at (q0, qd0), controller states zero, observer per ``observer_init``."""
        q0, qd0 = np.asarray(q0, float), np.asarray(qd0, float)
        x_meas = (
            np.array([0.0, qd0[1], q0[0], q0[1]]) if self._observer_init == "measured" else None
        )
        obs0 = self._observer.initial(x_meas)
        return np.concatenate([q0, qd0, np.zeros(4), obs0, np.zeros(self._n_est)])

    @property
    def backend(self) -> str:
        """``compiled`` (generated C) or ``vm`` (CasADi's virtual machine)."""
        return "compiled" if self.compiled is not None else "vm"

    def horizon(self, n: int) -> ca.Function | None:
        """``mapaccum`` of the step over ``n`` samples for the VM (None when compiled)."""
        if self.compiled is not None:
            return None
        if n not in self._horizons:
            self._horizons[n] = self.step.mapaccum("loop", n)
        return self._horizons[n]

    def run(self, x0: np.ndarray, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Simulate ``inputs.shape[0]`` samples in one compiled call.

        Parameters
        ----------
        x0 : (n_state,) ndarray
        inputs : (N, n_input) ndarray

        Returns
        -------
        states : (N, n_state) ndarray
            State after each sample.
        log : (N, len(LOG_COLUMNS)) ndarray
            Signals at each sample time.
        """
        if self.compiled is not None:
            return self.compiled.run(x0, inputs)
        F = self.horizon(inputs.shape[0])
        S, Y = F(x0, inputs.T)
        return S.full().T, Y.full().T


def _select_backend(step: ca.Function, backend: str) -> CompiledLoop | None:
    if backend not in ("auto", "compiled", "vm"):
        raise ValueError(f"unknown backend {backend!r}; expected auto, compiled or vm")
    if backend == "vm" or (backend == "auto" and compiler_available() is None):
        return None
    return compile_loop(step)


def _plant_rk4(
    forward: ca.Function,
    fault: ca.Function,
    axis: str,
    q,
    qd,
    tau,
    mags,
    phis,
    p,
    ts: float,
    n_sub: int,
):
    """Fixed-step RK4 of the continuous plant with the torque held and the force at stage times.

    ``forward(q, qd, tau, f, p)`` and ``fault(q, F, p)`` come from
    :func:`~tiago_ftc.model.dynamics.derive_plant`; ``p`` holds the plant/model mismatch.
    """
    h = ts / n_sub

    def f(qq, vv, k):
        F = ca.vertcat(*force_vector(mags[k], phis[k], axis))
        return vv, forward(qq, vv, tau, fault(qq, F, p), p)

    for j in range(n_sub):
        a = 2 * j
        k1q, k1v = f(q, qd, a)
        k2q, k2v = f(q + h / 2 * k1q, qd + h / 2 * k1v, a + 1)
        k3q, k3v = f(q + h / 2 * k2q, qd + h / 2 * k2v, a + 1)
        k4q, k4v = f(q + h * k3q, qd + h * k3v, a + 2)
        q = q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        qd = qd + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return q, qd


def build_closed_loop(spec: LoopSpec, backend: str = "auto") -> ClosedLoop:
    """Compose plant, observer, estimator, law and compensation into one CasADi step.

    Parameters
    ----------
    spec : LoopSpec
    backend : {"auto", "compiled", "vm"}
        ``compiled``: generated C (cached); ``vm``: CasADi's virtual machine; ``auto``: compiled
        when a C compiler is available, else the VM.

    Returns
    -------
    ClosedLoop
    """
    ctrl = ControllerConfig.model_validate(spec.controller)
    model = HeadDynamics.from_config(RobotConfig.model_validate(spec.robot))
    plant_forward, plant_fault = derive_plant(model.chain)
    axis = model.chain.fault_axis
    ts_model = build_ts_model(model, spec.ts, spec.premises)
    sched = Scheduler(tuple(p.fn for p in ts_model.premises), ts_model.lower, ts_model.upper)
    limit = model.chain.torque_limit
    n_sub = spec.substeps
    n_stage = 2 * n_sub + 1

    # ---- blocks
    if ctrl.observer == "ruio":
        r = spec.arrays["ruio"]
        obs = RUIO(E=r["E"], N=r["N"], G=r["G"], L=r["L"])
    elif ctrl.observer == "pio":
        p = spec.arrays["pio"]
        obs = PIObserver(**{k: p[k] for k in PIO_FIELDS})
    else:
        obs = FullState()
    est = (
        ReferenceEstimator(Ad=ts_model.Ad, Bd=ts_model.Bd)
        if ctrl.estimator == "reference"
        else NoEstimator()
    )
    integral = False
    if ctrl.law == "pdc":
        K = spec.arrays["pdc"]["K"]
        integral = bool(spec.arrays["pdc"]["integral"])
        law = PDCLaw(K=K)
        filt = ApkarianFilter(psi=spec.psi, ts=spec.ts)
    else:
        Kp = np.array(ctrl.pd.P) * ctrl.pd.kp_per_unit
        Kd = np.array(ctrl.pd.D) * ctrl.pd.kd_per_unit
        law = PDLaw(Kp=Kp, Kd=Kd)
        filt = None
    integ = IntegralStates()

    # ---- symbolic state and input
    n_obs, n_est = obs.n_state, est.n_state
    n_s = 8 + n_obs + n_est
    s = ca.SX.sym("s", n_s)
    n_in = 4 + 2 * n_stage + 3 + 3
    u_in = ca.SX.sym("u", n_in)
    q, qd, xI, tauf = s[0:2], s[2:4], s[4:6], s[6:8]
    s_obs = s[8 : 8 + n_obs]
    s_est = s[8 + n_obs :]
    th_des, dth_des = u_in[0:2], u_in[2:4]
    mags = u_in[4 : 4 + n_stage]
    phis = u_in[4 + n_stage : 4 + 2 * n_stage]
    noise = u_in[4 + 2 * n_stage : 4 + 2 * n_stage + 3]
    mism = u_in[4 + 2 * n_stage + 3 :]  # plant/model mismatch [δm2, δL, δI], constant per run

    y = ca.vertcat(qd[1], q[0], q[1]) + noise
    if isinstance(obs, FullState):
        x_hat, f_obs = obs.estimate(s_obs, y, qd[0])
    else:
        x_hat, f_obs = obs.estimate(s_obs, y)
    x_ctrl = ca.vertcat(x_hat[0], y)  # measured channels are used as measured
    z, h = sched.memberships(x_ctrl)
    theta_meas = y[1:3]

    F0 = ca.vertcat(*force_vector(mags[0], phis[0], axis))
    f_true = plant_fault(q, F0, mism)
    if isinstance(est, ReferenceEstimator):
        _, h_prev = sched.memberships(s_est[0:4])
        f_hat = est.estimate(s_est, h_prev, x_hat)
    elif ctrl.estimator == "oracle":
        f_hat = f_true
    elif obs.estimates_fault and ctrl.estimator == "pio":
        f_hat = f_obs
    else:
        f_hat = ca.SX.zeros(2)

    if ctrl.law == "pdc":
        x_ref = (
            ca.vertcat(dth_des, th_des)
            if ctrl.reference == "trajectory"
            else ca.vertcat(0, 0, th_des)
        )
        parts = ([xI] if integral else []) + [x_ctrl - x_ref, tauf]
        u_f = law(h, ca.vertcat(*parts))
        tau = tauf
        tauf_next = filt.step(tauf, u_f)
        xI_next = integ.step(xI, theta_meas, th_des) if integral else xI
    else:
        tau = law(x_ctrl, th_des, dth_des)
        u_f = tau
        tauf_next = tauf
        xI_next = xI

    G = model.fn.gravity(theta_meas)
    tau_c = tau + (G if ctrl.compensate_gravity else 0) - (f_hat if ctrl.compensate_fault else 0)
    tau_app = saturate(tau_c, limit)
    u_obs = tau_app - G  # the known input of the gravity-free TS model (SPEC §7)
    obs_next = obs.step(s_obs, h, u_obs, y)
    est_next = est.step(x_hat, u_obs) if isinstance(est, ReferenceEstimator) else s_est

    q_next, qd_next = _plant_rk4(
        plant_forward, plant_fault, axis, q, qd, tau_app, mags, phis, mism, spec.ts, n_sub
    )

    s_next = ca.vertcat(q_next, qd_next, xI_next, tauf_next, obs_next, est_next)
    log = ca.vertcat(
        q,
        qd,
        th_des,
        dth_des,
        x_hat[0],
        tau_app,
        f_true,
        f_hat,
        xI,
        tauf,
        u_f,
        z,
        h,
        x_hat,
        mags[0],
        phis[0],
    )
    if log.shape[0] != len(LOG_COLUMNS):
        raise AssertionError("log layout out of sync with LOG_COLUMNS")
    step = ca.Function("closed_loop_step", [s, u_in], [s_next, log], ["s", "u"], ["s_next", "log"])
    runner = _select_backend(step, backend)
    return ClosedLoop(
        step=step,
        n_state=n_s,
        n_input=n_in,
        substeps=n_sub,
        ts=spec.ts,
        compiled=runner,
        _observer=obs,
        _n_est=n_est,
        _observer_init=ctrl.observer_init,
    )
