"""The controller alone — observer, estimator, PDC, filter, integral, compensation, saturation.

:class:`ControllerBlock` is the controller as one block (named state, one step), the same in
the simulated closed loop and here. One sample is the CasADi function
``tftc_step(s, y, ref) -> (s⁺, tau, f_hat, dtheta1_hat, h, x_hat)`` (docs/deploy.md): that block without the
plant. It is what ``tiago-ftc export`` turns into C, and what :class:`Controller` runs in Python.

State ``s``: :attr:`ControllerBlock.state` (``x_I (2), τ_filter (2), observer (n_o),
estimator (n_e)``); zeros at reset (the observer at ν = 0 as in docs/simulation.md).
"""

from __future__ import annotations

import ctypes
import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import RobotConfig
from tiago_ftc.control.blocks import Signals, saturate
from tiago_ftc.control.factory import ControllerBlocks, controller_blocks
from tiago_ftc.errors import ConfigError
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.synthesis.observers import PIODesign, RUIODesign
from tiago_ftc.synthesis.pdc import PDCDesign
from tiago_ftc.takagi_sugeno.model import TSModel

__all__ = [
    "BufferedFunction",
    "ControllerBlock",
    "controller_block",
    "split",
    "join",
    "ControllerFunction",
    "controller_function",
    "Controller",
    "ExportedController",
    "STEP_NAME",
    "measured_state",
]

#: Name of the generated step function (and its C symbol prefix).
STEP_NAME = "tftc_generated_step"


def split(v: ca.SX, parts: tuple[tuple[str, int], ...]) -> dict[str, ca.SX]:
    """A vector as its named parts (``parts``: name and size, in vector order)."""
    out, k = {}, 0
    for name, n in parts:
        out[name] = v[k : k + n]
        k += n
    if k != v.shape[0]:
        raise ValueError(f"{v.shape[0]} entries, the parts have {k}")
    return out


def join(values: dict[str, ca.SX], parts: tuple[tuple[str, int], ...]) -> ca.SX:
    """Named parts as one vector, in the order of ``parts`` (each of its size)."""
    for name, n in parts:
        if values[name].shape[0] != n:
            raise ValueError(f"part {name!r} has {values[name].shape[0]} entries, expected {n}")
    return ca.vertcat(*[values[name] for name, _ in parts])


def measured_state(q, qd=(0.0, 0.0)) -> np.ndarray:
    """The plant state ``[θ̇1, θ̇2, θ1, θ2]`` an observer can start from, given the head's pose
    ``q`` (rad) and velocities ``qd`` (rad/s): θ̇1 is not measured, so it is taken as 0."""
    return np.array([0.0, float(qd[1]), float(q[0]), float(q[1])])


@dataclass(frozen=True)
class ControllerFunction:
    """The controller's step as a CasADi function and its state size.

    Attributes
    ----------
    step : casadi.Function
        ``(s (n_state), y (3), ref (4)) -> (s_next, tau (2), f_hat (2), dtheta1_hat (1), h,
        x_hat (4))``.
    n_state : int
    n_rules : int
    ts : float
        Sample time, s.
    """

    step: ca.Function
    n_state: int
    n_rules: int
    ts: float
    state_layout: tuple[tuple[str, int], ...] = ()  # named parts of s, in order
    #: ``x_meas -> s`` (the block's :meth:`ControllerBlock.initial`): the state that starts
    #: the observer at a measured plant state ``[θ̇1, θ̇2, θ1, θ2]``
    initial: Callable[[np.ndarray], np.ndarray] | None = field(default=None, compare=False)


@dataclass(frozen=True)
class ControllerBlock:
    """The controller as one block: named state, one :meth:`step`.

    The single definition of the controller's composition — observer, scheduler, estimator,
    law (PDC with Apkarian filter and integral states, or the stock PD), gravity and fault
    compensation, saturation — used by the simulated closed loop and by
    :func:`controller_function` (export, :class:`Controller`), so both run the same
    operations in the same order on the same state layout (:attr:`state`).

    Inside the sample the observer and the estimator give their estimates first and update
    after the law: the law's torque is their known input of the same sample.

    Attributes
    ----------
    config : ControllerConfig
    blocks : ControllerBlocks
    gravity : casadi.Function
        ``G(θ)`` of the model the controller compensates with, N·m.
    torque_limits : (2,) ndarray
        Saturation of the applied torque, N·m.
    ts : float
        Sample time, s.
    """

    config: ControllerConfig
    blocks: ControllerBlocks
    gravity: ca.Function
    torque_limits: np.ndarray
    ts: float

    @property
    def state(self) -> tuple[tuple[str, int], ...]:
        """Named state parts in vector order: integral states, filter, observer, estimator."""
        return (
            ("xI", 2),
            ("tauf", 2),
            ("observer", self.blocks.observer.n_state),
            ("estimator", self.blocks.estimator.n_state),
        )

    @property
    def n_state(self) -> int:
        return sum(n for _, n in self.state)

    def initial(self, x_meas: np.ndarray | None = None) -> np.ndarray:
        """Initial state: zeros; the observer at ν = 0 or consistent with ``x_meas``."""
        obs, est = self.blocks.observer, self.blocks.estimator
        return np.concatenate([np.zeros(4), obs.initial(x_meas), est.initial()])

    def step(self, x: dict[str, ca.SX], u: dict[str, ca.SX]):
        """One sample on symbols.

        Parameters
        ----------
        x : dict
            The state parts of :attr:`state`.
        u : dict
            ``y`` (3) measured ``[θ̇2, θ1, θ2]``; ``theta_des``, ``dtheta_des`` (2 each);
            optionally ``applied`` (2), the torque that reaches the joints this sample when it
            is not the one just computed (a latency the controller knows: its own earlier
            command), ``qd`` (true velocities, read by :class:`FullState`) and ``f_true``
            (true fault, read by the oracle estimator).

        Returns
        -------
        x_next : dict
            The next state parts.
        out : dict
            ``tau`` (applied, saturated), ``f_hat``, ``u_f``, ``z``, ``h``, ``x_hat``, ``G``.
        """
        ctrl, blocks = self.config, self.blocks
        obs, est = blocks.observer, blocks.estimator
        zeros = ca.SX.zeros(2)
        sig = Signals(y=u["y"], qd=u.get("qd", zeros), f_true=u.get("f_true", zeros))
        th_des, dth_des = u["theta_des"], u["dtheta_des"]
        xI, tauf = x["xI"], x["tauf"]
        out = obs.estimate(x["observer"], sig)
        sig.x_hat, sig.f_obs = out["x_hat"], out["f_obs"]
        x_ctrl = ca.vertcat(sig.x_hat[0], sig.y)  # measured channels are used as measured
        z, sig.h = blocks.scheduler.memberships(x_ctrl)
        theta_meas = sig.y[1:3]
        f_hat = est.estimate(x["estimator"], sig)["f_hat"]
        if blocks.filter is not None:
            x_ref = (
                ca.vertcat(dth_des, th_des)
                if ctrl.reference == "trajectory"
                else ca.vertcat(0, 0, th_des)
            )
            parts = ([xI] if blocks.integral else []) + [x_ctrl - x_ref, tauf]
            own = getattr(blocks.law, "scheduler", None)  # a descriptor design's own rules
            h_law = sig.h if own is None else own.memberships(x_ctrl)[1]
            u_f = blocks.law(h_law, ca.vertcat(*parts))
            tau = tauf
            tauf_next = blocks.filter.step(tauf, u_f)
            xI_next = blocks.integral.step(xI, theta_meas, th_des) if blocks.integral else xI
        else:
            tau = blocks.law(x_ctrl, th_des, dth_des)
            u_f, tauf_next, xI_next = tau, tauf, xI
        G = self.gravity(theta_meas)
        tau_c = (
            tau + (G if ctrl.compensate_gravity else 0) - (f_hat if ctrl.compensate_fault else 0)
        )
        tau_app = saturate(tau_c, self.torque_limits)
        # The known input of the gravity-free TS model (docs/synthesis.md): the torque the joints receive.
        sig.u = (tau_app if u.get("applied") is None else u["applied"]) - G
        x_next = {
            "xI": xI_next,
            "tauf": tauf_next,
            "observer": obs.step(x["observer"], sig),
            "estimator": est.step(x["estimator"], sig),
        }
        outputs = {"tau": tau_app, "f_hat": f_hat, "u_f": u_f, "z": z, "h": sig.h}
        return x_next, outputs | {"x_hat": sig.x_hat, "G": G}


def controller_block(
    controller: ControllerConfig,
    *,
    robot: RobotConfig,
    ts_model: TSModel,
    pdc: PDCDesign | None,
    observer: RUIODesign | PIODesign | None,
    psi: float,
    torque_limits: np.ndarray | None = None,
) -> ControllerBlock:
    """The :class:`ControllerBlock` of ``controller`` from its designs, compensating with
    ``robot``'s gravity and saturating at ``torque_limits`` (default the robot's)."""
    model = HeadDynamics.from_config(robot)
    blocks = controller_blocks(controller, ts_model=ts_model, pdc=pdc, observer=observer, psi=psi)
    limits = model.chain.torque_limits if torque_limits is None else torque_limits
    return ControllerBlock(controller, blocks, model.fn.gravity, limits, ts_model.ts)


def controller_function(block: ControllerBlock) -> ControllerFunction:
    """The step of a controller that runs on measurements only (docs/deploy.md): ``block`` without
    the plant (:func:`controller_block` builds it from the designs).

    Raises
    ------
    ConfigError
        The controller needs what a robot does not measure (``observer: none`` reads the true
        pan velocity, ``estimator: oracle`` the true fault).
    """
    controller = block.config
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
    s = ca.SX.sym("s", block.n_state)
    y = ca.SX.sym("y", 3)
    ref = ca.SX.sym("ref", 4)
    x_next, out = block.step(
        split(s, block.state), {"y": y, "theta_des": ref[0:2], "dtheta_des": ref[2:4]}
    )
    fn = ca.Function(
        STEP_NAME,
        [s, y, ref],
        [
            join(x_next, block.state),
            out["tau"],
            out["f_hat"],
            out["x_hat"][0],
            out["h"],
            out["x_hat"],
        ],
        ["s", "y", "ref"],
        ["s_next", "tau", "f_hat", "dtheta1_hat", "h", "x_hat"],
    )
    return ControllerFunction(
        fn, block.n_state, out["h"].shape[0], block.ts, block.state, initial=block.initial
    )


class BufferedFunction:
    """A CasADi function evaluated on NumPy arrays through its function buffer.

    A call with NumPy arguments converts every input and output to DM, about 0.2 ms a call
    on this machine (more than a controller's evaluation); through the buffer, on arrays bound
    once, a call costs about 1 µs. The results are views of those arrays: the next call
    overwrites them (copy what is kept).

    Parameters
    ----------
    fn : casadi.Function
        Dense inputs and outputs (each flattened column-major, as CasADi stores them).
    """

    def __init__(self, fn: ca.Function):
        self._args = [np.zeros(fn.nnz_in(i)) for i in range(fn.n_in())]
        self._res = [np.zeros(fn.nnz_out(i)) for i in range(fn.n_out())]
        self._buffer, self._eval = fn.buffer()
        for i, a in enumerate(self._args):
            self._buffer.set_arg(i, memoryview(a))
        for i, r in enumerate(self._res):
            self._buffer.set_res(i, memoryview(r))

    def __call__(self, *args) -> list[np.ndarray]:
        for a, v in zip(self._args, args, strict=True):
            try:  # a flat argument is copied as it is: this runs at every sample
                a[:] = v
            except ValueError:  # a column: flattened (the caller flattens a matrix column-major)
                a[:] = np.ravel(v)
        self._eval()
        return self._res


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
        self.state_layout = tuple(fn.state_layout)  # named parts of the state, in order
        self.n_state = fn.n_state
        self.n_rules = fn.n_rules
        self.ts = fn.ts
        self._call = BufferedFunction(fn.step)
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
        block = controller_block(
            controller,
            robot=robot,
            ts_model=designs.ts_model,
            pdc=pdc,
            observer=designs.observer(controller.observer),
            psi=psi,
        )
        return cls(controller_function(block))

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

    def state_slice(self, name: str) -> slice:
        """Where one named part (``xI``, ``tauf``, ``observer`` …) sits in :attr:`state`."""
        if not self.state_layout:
            raise ConfigError(
                "the controller lists no state_layout (an export older than this tiago-ftc): "
                "export the controller again",
                key_path="state_layout",
            )
        k = 0
        for part, n in self.state_layout:
            if part == name:
                return slice(k, k + n)
            k += n
        raise KeyError(name)

    def state_part(self, name: str) -> np.ndarray:
        """One named part of the controller's state now (a copy)."""
        return self.state[self.state_slice(name)].copy()

    @property
    def state(self) -> np.ndarray:
        """The controller's state now, (n_state,): a view the next :meth:`step` changes (a
        loop that logs parts of it every sample reads them through :meth:`state_slice`)."""
        return self._state_now()

    def _state_now(self) -> np.ndarray:
        return self._s

    def reset_at(self, q: np.ndarray, qd=(0.0, 0.0)) -> None:
        """:meth:`reset`, the observer started at the head at ``q`` (rad, (2,)) moving at
        ``qd`` (rad/s; :func:`measured_state`): a head that is not at 0 is not kicked by an
        observer that believes it is."""
        initial = self._fn.initial
        self.reset(None if initial is None else initial(measured_state(q, qd)))

    def reset(self, state: np.ndarray | None = None) -> None:
        """Observer, filter, integral and estimator states to zero, or to ``state``
        (n_state,), e.g. the controller block's ``initial(x_meas)``."""
        self._s = np.zeros(self.n_state) if state is None else np.array(state, float)
        self.dtheta1_hat = 0.0
        self.h = None
        self.x_hat = None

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
        s_next, tau, f_hat, dth1, h, x_hat = self._call(self._s, y, ref)
        self._s = s_next.copy()
        self.dtheta1_hat = float(dth1[0])
        self.h = h.copy()  # the rule memberships of this sample
        self.x_hat = x_hat.copy()  # the observer's [θ̇1, θ̇2, θ1, θ2]
        return tau.copy(), f_hat.copy()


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
        self._lib.tftc_memberships.argtypes = [ctypes.c_void_p, dp]
        self._buf = ctypes.create_string_buffer(int(self._lib.tftc_state_size()) + 16)
        self._state = ctypes.cast(self._buf, ctypes.c_void_p)
        self.n_state = int(self.meta["n_state"])
        self.ts = float(self.meta["ts"])
        self.state_bytes = int(self._lib.tftc_state_size())
        # the wrapper's state struct starts with the controller state s[n_state] (doubles)
        self._s_view = np.frombuffer(self._buf, dtype=np.float64, count=self.n_state)
        self.n_rules = int(self.meta["n_rules"])
        self._h = np.zeros(self.n_rules)
        self.state_layout = tuple((str(p), int(n)) for p, n in self.meta.get("state_layout", []))
        self.reset()

    def reset(self, state: np.ndarray | None = None) -> None:
        if state is not None:
            raise ValueError("the exported C controller starts at its reset state only")
        self._lib.tftc_init(self._state)
        self.dtheta1_hat = 0.0
        self.h = np.zeros_like(self._h)
        # the C library does not keep the observer's full estimate (only θ̂̇1): unknown here
        self.x_hat = np.full(4, np.nan)

    def _state_now(self) -> np.ndarray:
        return self._s_view  # the library's buffer (state parts: export.json's state_layout)

    def reset_at(self, q: np.ndarray, qd=(0.0, 0.0)) -> None:
        """:meth:`reset`: the C library has its reset state only (docs/deploy.md)."""
        self.reset()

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
        self._lib.tftc_memberships(self._state, self._h.ctypes.data_as(dp))
        self.h = self._h.copy()  # the rule memberships of this sample
        return tau, f
