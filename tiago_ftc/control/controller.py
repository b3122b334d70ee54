"""The controller alone — observer, estimator, PDC, filter, integral, compensation, saturation.

One sample is the CasADi function ``tftc_step(s, y, ref) -> (s⁺, tau, f_hat, dtheta1_hat, h)``
(SPEC §16): the same blocks, in the same order, as the controller part of the simulated closed
loop, without the plant. It is what ``tiago-ftc export`` turns into C, and what
:class:`Controller` runs in Python.

State ``s = [x_I (2), τ_filter (2), observer (n_o), estimator (n_e)]``; zeros at reset (the
observer at ν = 0 as in SPEC §9).
"""

from __future__ import annotations

import ctypes
import json
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.control.blocks import Signals, saturate
from tiago_ftc.control.factory import controller_blocks
from tiago_ftc.errors import ConfigError
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.synthesis.observers import PIODesign, RUIODesign
from tiago_ftc.synthesis.pdc import PDCDesign
from tiago_ftc.takagi_sugeno.model import TSModel

__all__ = [
    "compose_controller",
    "ControllerFunction",
    "controller_function",
    "Controller",
    "ExportedController",
    "STEP_NAME",
]

#: Name of the generated step function (and its C symbol prefix).
STEP_NAME = "tftc_generated_step"


@dataclass(frozen=True)
class ControllerFunction:
    """The controller's step as a CasADi function and its state size.

    Attributes
    ----------
    step : casadi.Function
        ``(s (n_state), y (3), ref (4)) -> (s_next, tau (2), f_hat (2), dtheta1_hat (1), h)``.
    n_state : int
    n_rules : int
    ts : float
        Sample time, s.
    """

    step: ca.Function
    n_state: int
    n_rules: int
    ts: float


def compose_controller(
    controller: ControllerConfig,
    blocks,
    gravity: ca.Function,
    torque_limits: np.ndarray,
    x_obs: ca.SX,
    x_est: ca.SX,
    xI: ca.SX,
    tauf: ca.SX,
    sig: Signals,
    th_des: ca.SX,
    dth_des: ca.SX,
    applied: ca.SX | None = None,
) -> dict[str, ca.SX]:
    """One sample of the controller on symbols: the single definition of its composition.

    ``applied`` is the torque that reaches the joints this sample when it is not the one just
    computed (a latency the controller knows: it is its own command from earlier samples); the
    observer is then given that torque as its known input.

    Used by :func:`controller_function` (export, :class:`Controller`) and by the simulated
    closed loop, so both run the same operations in the same order. ``sig`` carries ``y`` (and,
    for the blocks that read them, the true ``qd`` and ``f_true``); it is completed in place
    (``x_hat``, ``f_obs``, ``h``, ``u``).

    Returns
    -------
    dict
        ``tau`` (applied, saturated), ``f_hat``, ``u_f``, ``z``, ``xI_next``, ``tauf_next``,
        ``obs_next``, ``est_next``, ``G`` (the gravity it compensated), N·m / rad.
    """
    obs, est = blocks.observer, blocks.estimator
    y = sig.y
    out = obs.estimate(x_obs, sig)
    sig.x_hat, sig.f_obs = out["x_hat"], out["f_obs"]
    x_ctrl = ca.vertcat(sig.x_hat[0], y)  # measured channels are used as measured
    z, sig.h = blocks.scheduler.memberships(x_ctrl)
    theta_meas = y[1:3]
    f_hat = est.estimate(x_est, sig)["f_hat"]

    # Control law (PDC with Apkarian filter and integral states, or the stock PD).
    if blocks.filter is not None:
        x_ref = (
            ca.vertcat(dth_des, th_des)
            if controller.reference == "trajectory"
            else ca.vertcat(0, 0, th_des)
        )
        parts = ([xI] if blocks.integral else []) + [x_ctrl - x_ref, tauf]
        u_f = blocks.law(sig.h, ca.vertcat(*parts))
        tau = tauf
        tauf_next = blocks.filter.step(tauf, u_f)
        xI_next = blocks.integral.step(xI, theta_meas, th_des) if blocks.integral else xI
    else:
        tau = blocks.law(x_ctrl, th_des, dth_des)
        u_f, tauf_next, xI_next = tau, tauf, xI

    # Gravity and fault compensation, saturation; the observer sees the gravity-free input.
    G = gravity(theta_meas)
    tau_c = (
        tau
        + (G if controller.compensate_gravity else 0)
        - (f_hat if controller.compensate_fault else 0)
    )
    tau_app = saturate(tau_c, torque_limits)
    # The known input of the gravity-free TS model (SPEC §7): the torque the joints receive.
    sig.u = (tau_app if applied is None else applied) - G
    return {
        "tau": tau_app,
        "f_hat": f_hat,
        "u_f": u_f,
        "z": z,
        "xI_next": xI_next,
        "tauf_next": tauf_next,
        "obs_next": obs.step(x_obs, sig),
        "est_next": est.step(x_est, sig),
        "G": G,
    }


def controller_function(
    controller: ControllerConfig,
    *,
    robot: RobotConfig,
    ts_model: TSModel,
    pdc: PDCDesign | None,
    observer: RUIODesign | PIODesign | None,
    psi: float,
) -> ControllerFunction:
    """Build the step of a controller that runs on measurements only (SPEC §16).

    Raises
    ------
    ConfigError
        The controller needs what a robot does not measure (``observer: none`` reads the true
        pan velocity, ``estimator: oracle`` the true fault).
    """
    if controller.observer == "none":
        raise ConfigError(
            "observer 'none' reads the true pan velocity, which the robot does not measure: "
            "only controllers with an observer can be exported",
            key_path=f"{controller.name}.observer",
        )
    if controller.estimator == "oracle":
        raise ConfigError(
            "estimator 'oracle' reads the true fault torque: it cannot be exported",
            key_path=f"{controller.name}.estimator",
        )
    model = HeadDynamics.from_config(robot)
    blocks = controller_blocks(controller, ts_model=ts_model, pdc=pdc, observer=observer, psi=psi)
    n_o, n_e = blocks.observer.n_state, blocks.estimator.n_state
    n = 4 + n_o + n_e
    s = ca.SX.sym("s", n)
    y = ca.SX.sym("y", 3)
    ref = ca.SX.sym("ref", 4)
    sig = Signals(y=y, qd=ca.SX.zeros(2), f_true=ca.SX.zeros(2))
    c = compose_controller(
        controller,
        blocks,
        model.fn.gravity,
        model.chain.torque_limits,
        s[4 : 4 + n_o],
        s[4 + n_o : n],
        s[0:2],
        s[2:4],
        sig,
        ref[0:2],
        ref[2:4],
    )
    s_next = ca.vertcat(c["xI_next"], c["tauf_next"], c["obs_next"], c["est_next"])
    fn = ca.Function(
        STEP_NAME,
        [s, y, ref],
        [s_next, c["tau"], c["f_hat"], sig.x_hat[0], sig.h],
        ["s", "y", "ref"],
        ["s_next", "tau", "f_hat", "dtheta1_hat", "h"],
    )
    return ControllerFunction(fn, n, ts_model.n_rules, ts_model.ts)


class Controller:
    """The exported controller in Python: ``reset()``, ``step(y, ref) -> (tau, f_hat)``.

    Backed by the CasADi function (:meth:`from_synthesis`) or by the exported C library
    through ctypes (``tiago_ftc.pipeline.export.load_exported``), with the same interface.

    Parameters
    ----------
    fn : ControllerFunction
    """

    def __init__(self, fn: ControllerFunction):
        self._fn = fn
        self.n_state = fn.n_state
        self.ts = fn.ts
        self.reset()

    @classmethod
    def from_synthesis(
        cls,
        controller: ControllerConfig,
        *,
        robot: RobotConfig,
        designs,
        psi: float,
    ) -> Controller:
        """The controller of ``controller`` from a :class:`SynthesisResult` (in memory)."""
        pdc = designs.controllers[controller.variant] if controller.law == "pdc" else None
        return cls(
            controller_function(
                controller,
                robot=robot,
                ts_model=designs.ts_model,
                pdc=pdc,
                observer=designs.observer(controller.observer),
                psi=psi,
            )
        )

    @classmethod
    def from_export(cls, directory) -> ExportedController:
        """The controller of an export folder (``tiago-ftc export``), run by its built C library.

        Reads ``export.json`` and loads ``build/libtiago_ftc_controller.so`` through ctypes
        (build it first with ``make -C DIR``).

        Raises
        ------
        ConfigError
            Not an export folder, or the library is not built.
        """
        return ExportedController(directory)

    def reset(self) -> None:
        """Observer, filter, integral and estimator states to zero."""
        self._s = np.zeros(self.n_state)
        self.dtheta1_hat = 0.0

    def step(self, y, ref) -> tuple[np.ndarray, np.ndarray]:
        """One sample.

        Parameters
        ----------
        y : (3,) array
            Measured ``[θ̇2 (rad/s), θ1 (rad), θ2 (rad)]`` at sample k.
        ref : (4,) array
            ``[θ1_des, θ2_des (rad), θ̇1_des, θ̇2_des (rad/s)]``.

        Returns
        -------
        tau : (2,) ndarray
            Torque to apply over [k, k+1), N·m (compensated and saturated).
        f_hat : (2,) ndarray
            Fault-torque estimate, N·m.
        """
        out = self._fn.step(self._s, np.asarray(y, float), np.asarray(ref, float))
        self._s = np.asarray(out[0]).ravel()
        self.dtheta1_hat = float(out[3])
        return np.asarray(out[1]).ravel(), np.asarray(out[2]).ravel()


class ExportedController(Controller):
    """The exported C library through ctypes, with :class:`Controller`'s interface.

    Parameters
    ----------
    directory : path
        An export folder whose library has been built (``make -C DIR``).
    """

    def __init__(self, directory: Path):
        directory = Path(directory)
        meta_path = directory / "export.json"
        lib_path = directory / "build" / "libtiago_ftc_controller.so"
        if not meta_path.is_file():
            raise ConfigError("not an exported controller (no export.json)", file=str(directory))
        if not lib_path.is_file():
            raise ConfigError(
                f"the library is not built: run 'make -C {directory}'", file=str(lib_path)
            )
        self.meta = json.loads(meta_path.read_text())
        self._lib = ctypes.CDLL(str(lib_path.resolve()))
        self._lib.tftc_state_size.restype = ctypes.c_size_t
        self._lib.tftc_dtheta1_hat.restype = ctypes.c_double
        dp = ctypes.POINTER(ctypes.c_double)
        self._lib.tftc_step.argtypes = [ctypes.c_void_p, dp, dp, dp, dp]
        self._buf = ctypes.create_string_buffer(int(self._lib.tftc_state_size()) + 16)
        self._state = ctypes.cast(self._buf, ctypes.c_void_p)
        self.n_state = int(self.meta["n_state"])
        self.ts = float(self.meta["ts"])
        self.state_bytes = int(self._lib.tftc_state_size())
        self.reset()

    def reset(self) -> None:
        self._lib.tftc_init(self._state)
        self.dtheta1_hat = 0.0

    def step(self, y, ref) -> tuple[np.ndarray, np.ndarray]:
        y = np.ascontiguousarray(y, dtype=float)
        ref = np.ascontiguousarray(ref, dtype=float)
        tau, f = np.zeros(2), np.zeros(2)
        dp = ctypes.POINTER(ctypes.c_double)
        self._lib.tftc_step(
            self._state,
            y.ctypes.data_as(dp),
            ref.ctypes.data_as(dp),
            tau.ctypes.data_as(dp),
            f.ctypes.data_as(dp),
        )
        self.dtheta1_hat = float(self._lib.tftc_dtheta1_hat(self._state))
        return tau, f
