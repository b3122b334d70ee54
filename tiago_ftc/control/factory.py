"""Build the runtime blocks of a controller config from its verified designs.

This is the one place that maps ``observer:``, ``estimator:`` and ``law:`` of a controller YAML
to blocks; adding an observer or an estimator means adding a block class and a branch here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.controller import ControllerConfig
from tiago_ftc.config.models import THESIS_JOINT_INERTIA
from tiago_ftc.control.blocks import (
    RUIO,
    ApkarianFilter,
    Block,
    FullState,
    IntegralStates,
    LowPassEstimator,
    NoEstimator,
    ObserverEstimator,
    OracleEstimator,
    PDCLaw,
    PDLaw,
    PIObserver,
    ReferenceEstimator,
    Scheduler,
)
from tiago_ftc.errors import ConfigError
from tiago_ftc.synthesis.observers import PIODesign, RUIODesign
from tiago_ftc.synthesis.pdc import PDCDesign
from tiago_ftc.takagi_sugeno.descriptor import build_descriptor_model
from tiago_ftc.takagi_sugeno.model import TSModel

__all__ = ["ControllerBlocks", "controller_blocks", "scheduler_of"]


@dataclass(frozen=True)
class ControllerBlocks:
    """The blocks of one controller.

    Attributes
    ----------
    scheduler : Scheduler
        Premises and memberships of the TS model.
    observer, estimator : Block
    law : PDCLaw or PDLaw
    filter : ApkarianFilter or None
        Only with the PDC law.
    integral : IntegralStates or None
        Only with a PDC design that carries integral states.
    """

    scheduler: Scheduler
    observer: Block
    estimator: Block
    law: PDCLaw | PDLaw
    filter: ApkarianFilter | None
    integral: IntegralStates | None


#: The robot the thesis's gains belong to (its name in ``configs/robot``).
THESIS_PD_ROBOT = "tiago_head"


def pd_inertia_scale(ts_model: TSModel) -> np.ndarray:
    """Per joint, the factor on the PD gains that keeps the thesis's closed-loop bandwidth.

    A PD loop ``Kp e + Kd ė`` on an inertia M has ω_n = √(Kp/M) and ζ = Kd / (2√(Kp M)):
    scaling Kp and Kd by ``M / M_thesis`` keeps both. 1 on the thesis head (its own gains).
    """
    if ts_model.dyn.config.name == THESIS_PD_ROBOT:
        return np.ones(2)
    return ts_model.dyn.joint_inertias() / np.array(THESIS_JOINT_INERTIA)


def scheduler_of(ts_model) -> Scheduler:
    """The symbolic scheduler of a TS model (standard or descriptor: premises with bounds)."""
    return Scheduler(
        tuple(p.fn for p in ts_model.premises),
        ts_model.lower,
        ts_model.upper,
        tuple(p.name for p in ts_model.premises),
    )


def controller_blocks(
    controller: ControllerConfig,
    *,
    ts_model: TSModel,
    pdc: PDCDesign | None,
    observer: RUIODesign | PIODesign | None,
    psi: float,
) -> ControllerBlocks:
    """Blocks of ``controller`` built from its designs.

    Parameters
    ----------
    controller : ControllerConfig
    ts_model : TSModel
        Scheduling and discrete vertices (sample time ``ts_model.ts``).
    pdc : PDCDesign or None
        Required when ``controller.law == "pdc"``.
    observer : RUIODesign, PIODesign or None
        The design named by ``controller.observer`` (None for ``none``).
    psi : float
        Apkarian filter gain, 1/s.

    Raises
    ------
    ConfigError
        A design the controller needs is missing, or the estimator cannot work with the observer.
    """
    sched = scheduler_of(ts_model)
    if controller.observer.startswith("ruio"):
        if not isinstance(observer, RUIODesign):
            raise ConfigError("needs a RUIO design", key_path=f"{controller.name}.observer")
        obs: Block = RUIO(E=observer.E, N=observer.N, G=observer.G, L=observer.L)
    elif controller.observer == "pio":
        if not isinstance(observer, PIODesign):
            raise ConfigError("needs a PI-observer design", key_path=f"{controller.name}.observer")
        obs = PIObserver(A_a=observer.A_a, B_a=observer.B_a, C_a=observer.C_a, L=observer.L)
    else:
        obs = FullState()

    if controller.estimator == "reference":
        est: Block = ReferenceEstimator(Ad=ts_model.Ad, Bd=ts_model.Bd, scheduler=sched)
    elif controller.estimator == "oracle":
        est = OracleEstimator()
    elif controller.estimator == "pio":
        if not isinstance(obs, PIObserver):
            raise ConfigError(
                "estimator 'pio' reads the PI observer's fault estimate: set observer: pio",
                key_path=f"{controller.name}.estimator",
            )
        est = ObserverEstimator()
    else:
        est = NoEstimator()
    if controller.estimator_lowpass_s is not None and controller.estimator != "none":
        ts = ts_model.ts
        est = LowPassEstimator(inner=est, a=ts / (controller.estimator_lowpass_s + ts))

    if controller.law == "pdc":
        if pdc is None:
            raise ConfigError("needs a PDC design", key_path=f"{controller.name}.variant")
        F, P = pdc.law_matrices() or (None, None)
        own = None
        if pdc.ts_form == "descriptor":  # the law blends the descriptor model's rules
            dm = build_descriptor_model(
                ts_model.dyn,
                ts_model.ts,
                bounds=(pdc.descriptor_bounds[0], pdc.descriptor_bounds[1]),
            )
            own = scheduler_of(dm)
        law: PDCLaw | PDLaw = PDCLaw(K=pdc.K, F=F, P=P, scheduler=own)
        filt = ApkarianFilter(psi=psi, ts=ts_model.ts)
        integ = IntegralStates(gain=pdc.integral_gain) if pdc.integral else None
    else:
        scale = pd_inertia_scale(ts_model) if controller.pd.scale_to_robot else np.ones(2)
        Kp = np.array(controller.pd.P) * controller.pd.kp_per_unit * scale
        Kd = np.array(controller.pd.D) * controller.pd.kd_per_unit * scale
        law, filt, integ = PDLaw(Kp=Kp, Kd=Kd, reference=controller.reference), None, None
    return ControllerBlocks(sched, obs, est, law, filt, integ)
