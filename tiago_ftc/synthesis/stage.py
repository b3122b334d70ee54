"""The synthesize stage: every PDC variant and both observers, as one frozen result."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.errors import ConfigError
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.synthesis.observers import (
    PIODesign,
    RUIODesign,
    ruio_existence,
    synthesize_pio,
    synthesize_ruio,
)
from tiago_ftc.synthesis.pdc import PDCDesign, synthesize_pdc
from tiago_ftc.takagi_sugeno.augment import augment_pdc, pi_observer_model, ruio_fault_directions
from tiago_ftc.takagi_sugeno.model import TSModel, build_ts_model

__all__ = ["SynthesisResult", "synthesize", "resolve_variants", "design_summary", "pdc_stem"]

#: Artifact names of a synthesis (file stems of its NPZ files); spelled here and nowhere else.
TS_MODEL_STEM = "ts_model"
RUIO_STEM = "ruio"
PIO_STEM = "pio"
RESULT_STEM = "synthesis"
_PDC_PREFIX = "pdc_"


def pdc_stem(variant: str) -> str:
    """Artifact name of a PDC variant."""
    return f"{_PDC_PREFIX}{variant}"


@dataclass(frozen=True)
class SynthesisResult:
    """Designs of one synthesis config.

    Attributes
    ----------
    ts_model : TSModel
    controllers : dict[str, PDCDesign]
    ruio : RUIODesign or None
    pio : PIODesign or None
    timings : dict[str, float]
        Wall time per design, s (model building included under ``model``).
    """

    ts_model: TSModel
    controllers: dict[str, PDCDesign]
    ruio: RUIODesign | None
    pio: PIODesign | None
    ruio_existence: dict
    timings: dict[str, float] = field(default_factory=dict)

    def observer(self, name: str) -> RUIODesign | PIODesign | None:
        """``ruio``, ``pio`` or ``none`` → the design (None for ``none``).

        Raises
        ------
        KeyError
            The observer is named but was not synthesised.
        """
        if name == "none":
            return None
        d = {"ruio": self.ruio, "pio": self.pio}[name]
        if d is None:
            raise KeyError(f"observer {name!r} was not synthesised")
        return d

    def artifacts(self) -> dict[str, tuple[dict[str, np.ndarray], dict]]:
        """Every design as ``stem -> (arrays, meta)``: what a store writes, one file each."""
        out = {TS_MODEL_STEM: self.ts_model.to_payload()}
        for name, d in self.controllers.items():
            out[pdc_stem(name)] = d.to_payload()
        if self.ruio is not None:
            out[RUIO_STEM] = self.ruio.to_payload()
        if self.pio is not None:
            out[PIO_STEM] = self.pio.to_payload()
        out[RESULT_STEM] = (
            {},
            {
                "ruio_existence": self.ruio_existence,
                "timings": self.timings,
                "controllers": list(self.controllers),
            },
        )
        return out

    @classmethod
    def from_artifacts(cls, artifacts: dict[str, tuple[dict, dict]]) -> SynthesisResult:
        """Inverse of :meth:`artifacts` (designs missing from ``artifacts`` stay absent)."""
        meta = artifacts.get(RESULT_STEM, ({}, {}))[1]
        controllers = {
            stem.removeprefix(_PDC_PREFIX): PDCDesign.from_payload(*payload)
            for stem, payload in sorted(artifacts.items())
            if stem.startswith(_PDC_PREFIX)
        }
        order = [c for c in meta.get("controllers", []) if c in controllers]
        controllers = {k: controllers[k] for k in order + sorted(set(controllers) - set(order))}
        return cls(
            ts_model=TSModel.from_payload(*artifacts[TS_MODEL_STEM]),
            controllers=controllers,
            ruio=RUIODesign.from_payload(*artifacts[RUIO_STEM]) if RUIO_STEM in artifacts else None,
            pio=PIODesign.from_payload(*artifacts[PIO_STEM]) if PIO_STEM in artifacts else None,
            ruio_existence=meta.get("ruio_existence", {}),
            timings=meta.get("timings", {}),
        )

    def merged_with(self, newer: SynthesisResult) -> SynthesisResult:
        """This result with ``newer``'s designs added (``newer`` wins where both have one)."""
        return SynthesisResult(
            ts_model=newer.ts_model,
            controllers=self.controllers | newer.controllers,
            ruio=newer.ruio or self.ruio,
            pio=newer.pio or self.pio,
            ruio_existence=newer.ruio_existence or self.ruio_existence,
            timings=self.timings | newer.timings,
        )


def resolve_variants(cfg: SynthesisConfig, variant: str) -> list[str]:
    """``all`` or one configured variant name; anything else is a ConfigError listing the valid ones."""
    if variant == "all":
        return list(cfg.variants)
    if variant not in cfg.variants:
        raise ConfigError(
            f"unknown variant {variant!r}; valid: all, {', '.join(cfg.variants)}",
            key_path="--variant",
        )
    return [variant]


def synthesize(
    robot: RobotConfig,
    cfg: SynthesisConfig,
    variants: list[str] | None = None,
    observers: bool = True,
) -> SynthesisResult:
    """Build the TS model and synthesise the requested PDC variants and the observers.

    Parameters
    ----------
    robot : RobotConfig
    cfg : SynthesisConfig
    variants : list of str, optional
        Subset of ``cfg.variants`` (default all).
    observers : bool
        Also synthesise the RUIO-TS and the TS PI observer.

    Raises
    ------
    InfeasibleError
        On the first design that is infeasible or fails verification.
    """
    t0 = time.perf_counter()
    dyn = HeadDynamics.from_config(robot)
    model = build_ts_model(dyn, cfg.ts, cfg.premises)
    timings = {"model": time.perf_counter() - t0}
    controllers = {}
    for name in variants if variants is not None else list(cfg.variants):
        v = cfg.variants[name]
        t = time.perf_counter()
        aug = augment_pdc(model, cfg.psi_value, v.integral)
        controllers[name] = synthesize_pdc(
            name, aug, v, cfg.weights, cfg.region, cfg.solver, model.names
        )
        timings[f"pdc:{name}"] = time.perf_counter() - t
    ruio = pio = None
    R_bar, R_rules = ruio_fault_directions(model, cfg.ruio.nominal)
    exist = ruio_existence(model.Ad, model.C, R_bar)
    if observers:
        t = time.perf_counter()
        ruio = synthesize_ruio(
            model.Ad,
            model.Bd,
            model.C,
            R_bar,
            R_rules,
            cfg.ruio.region,
            cfg.solver,
            model.names,
            cfg.ruio.fault_direction,
        )
        timings["ruio"] = time.perf_counter() - t
        t = time.perf_counter()
        A_a, B_a, C_a = pi_observer_model(model)
        pio = synthesize_pio(A_a, B_a, C_a, cfg.pio.region, cfg.solver, model.names)
        timings["pio"] = time.perf_counter() - t
    timings["total"] = time.perf_counter() - t0
    return SynthesisResult(model, controllers, ruio, pio, exist, timings)


def design_summary(res: SynthesisResult) -> dict:
    """JSON-ready summary (SPEC §12.2 ``synthesize --json`` keys)."""
    ctrl = {}
    for name, d in res.controllers.items():
        ctrl[name] = {
            "status": d.info.status,
            "verified": d.verification.verified,
            "min_margin": d.verification.min_margin,
            "margins_by_group": d.verification.group_margins,
            "solve_time_s": d.info.solve_time_s,
            "objective": d.info.objective,
            "gamma": d.gamma,
            "cost_scale": d.cost_scale,
            "pole_real_range": list(d.pole_real_range),
            "max_pole_modulus": d.max_pole_modulus,
            "region": None
            if d.region is None
            else {"alpha": d.region.alpha, "beta": d.region.beta},
            "integral": d.integral,
            "n_states": int(d.K.shape[2]),
            "solver": d.info.solver,
        }
    obs = {}
    if res.ruio is not None:
        r = res.ruio
        obs["ruio"] = _observer_summary(r) | {
            "decoupling_residual": r.decoupling_residual,
            "fault_direction": r.fault_direction,
            "existence": res.ruio_existence,
        }
    if res.pio is not None:
        obs["pio"] = _observer_summary(res.pio)
    return {"controllers": ctrl, "observers": obs, "timings_s": res.timings}


def _observer_summary(d: RUIODesign | PIODesign) -> dict:
    """Status, certificate and disk-region figures common to both observers."""
    return {
        "status": d.info.status,
        "verified": d.verification.verified,
        "min_margin": d.verification.min_margin,
        "solve_time_s": d.info.solve_time_s,
        "max_pole_modulus": d.max_pole_modulus,
        "max_distance_from_centre": float(np.abs(d.poles - d.region.sigma).max()),
        "region": {"sigma": d.region.sigma, "r": d.region.r},
        "solver": d.info.solver,
    }
