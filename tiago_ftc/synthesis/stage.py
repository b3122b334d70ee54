"""The synthesize stage: every PDC variant and both observers, as one frozen result."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from tiago_ftc.config.models import RUIO_DIRECTIONS, RobotConfig, SynthesisConfig
from tiago_ftc.errors import (
    ConfigError,
    InfeasibleError,
    NumericalError,
    SynthesisFailures,
    TiagoFtcError,
)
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

__all__ = [
    "SynthesisResult",
    "synthesize",
    "resolve_variants",
    "design_summary",
    "pdc_stem",
    "ruio_name",
]

#: Artifact names of a synthesis (file stems of its NPZ files); spelled here and nowhere else.
TS_MODEL_STEM = "ts_model"
PIO_STEM = "pio"
RESULT_STEM = "synthesis"
_PDC_PREFIX = "pdc_"
_RUIO_PREFIX = "ruio-"


def pdc_stem(variant: str) -> str:
    """Artifact name of a PDC variant."""
    return f"{_PDC_PREFIX}{variant}"


def ruio_name(direction: str) -> str:
    """Observer (and artifact) name of the RUIO-TS with a fault direction: ``ruio-tilt`` …"""
    return f"{_RUIO_PREFIX}{direction}"


@dataclass(frozen=True)
class SynthesisResult:
    """Designs of one synthesis config.

    Attributes
    ----------
    ts_model : TSModel
    controllers : dict[str, PDCDesign]
    observers : dict[str, RUIODesign | PIODesign]
        ``ruio-<direction>`` for every RUIO fault direction (SPEC §14) and ``pio``.
    default_ruio : str
        Name of the observer a controller's plain ``observer: ruio`` means.
    ruio_existence : dict
        Existence check (eq. 5.3) per RUIO observer name.
    timings : dict[str, float]
        Wall time per design, s (model building included under ``model``).
    """

    ts_model: TSModel
    controllers: dict[str, PDCDesign]
    observers: dict[str, RUIODesign | PIODesign]
    default_ruio: str
    ruio_existence: dict
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def ruio(self) -> RUIODesign | None:
        """The default RUIO-TS (what ``observer: ruio`` means), if synthesised."""
        d = self.observers.get(self.default_ruio)
        return d if isinstance(d, RUIODesign) else None

    @property
    def pio(self) -> PIODesign | None:
        """The TS PI observer, if synthesised."""
        d = self.observers.get(PIO_STEM)
        return d if isinstance(d, PIODesign) else None

    def has_all_observers(self) -> bool:
        """Whether every RUIO direction and the PI observer are present."""
        need = {ruio_name(d) for d in RUIO_DIRECTIONS} | {PIO_STEM}
        return need <= set(self.observers)

    def observer(self, name: str) -> RUIODesign | PIODesign | None:
        """``ruio``, ``ruio-<direction>``, ``pio`` or ``none`` → the design (None for ``none``).

        Raises
        ------
        KeyError
            The observer is named but was not synthesised.
        """
        if name == "none":
            return None
        key = self.default_ruio if name == "ruio" else name
        if key not in self.observers:
            raise KeyError(f"observer {name!r} was not synthesised")
        return self.observers[key]

    def artifacts(self) -> dict[str, tuple[dict[str, np.ndarray], dict]]:
        """Every design as ``stem -> (arrays, meta)``: what a store writes, one file each."""
        out = {TS_MODEL_STEM: self.ts_model.to_payload()}
        for name, d in self.controllers.items():
            out[pdc_stem(name)] = d.to_payload()
        for name, d in self.observers.items():
            out[name] = d.to_payload()
        out[RESULT_STEM] = (
            {},
            {
                "ruio_existence": self.ruio_existence,
                "controllers": list(self.controllers),
                "observers": list(self.observers),
                "default_ruio": self.default_ruio,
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
        observers: dict[str, RUIODesign | PIODesign] = {}
        for name in meta.get("observers", []):
            if name not in artifacts:
                continue
            kind = PIODesign if name == PIO_STEM else RUIODesign
            observers[name] = kind.from_payload(*artifacts[name])
        return cls(
            ts_model=TSModel.from_payload(*artifacts[TS_MODEL_STEM]),
            controllers=controllers,
            observers=observers,
            default_ruio=meta.get("default_ruio", ruio_name("tilt")),
            ruio_existence=meta.get("ruio_existence", {}),
            timings=meta.get("timings", {}),
        )

    def merged_with(self, newer: SynthesisResult) -> SynthesisResult:
        """This result with ``newer``'s designs added (``newer`` wins where both have one)."""
        return SynthesisResult(
            ts_model=newer.ts_model,
            controllers=self.controllers | newer.controllers,
            observers=self.observers | newer.observers,
            default_ruio=newer.default_ruio,
            ruio_existence=self.ruio_existence | newer.ruio_existence,
            timings=self.timings | newer.timings,
        )


def resolve_variants(cfg: SynthesisConfig, variant: str) -> list[str]:
    """``all`` or one configured variant name; anything else is a ConfigError listing the valid ones."""
    if variant == "all":
        return list(cfg.variants)
    if variant not in cfg.variants:
        raise ConfigError(
            f"unknown variant {variant!r}; valid: all, {', '.join(cfg.variants)}",
            key_path="variant",
        )
    return [variant]


def synthesize(
    robot: RobotConfig,
    cfg: SynthesisConfig,
    variants: list[str] | None = None,
    observers: bool = True,
) -> SynthesisResult:
    """Build the TS model and synthesise the requested PDC variants and the observers.

    Every requested design is attempted; failures are collected and raised together.

    Parameters
    ----------
    robot : RobotConfig
    cfg : SynthesisConfig
    variants : list of str, optional
        Subset of ``cfg.variants`` (default all).
    observers : bool
        Also synthesise the RUIO-TS (every fault direction of SPEC §14) and the TS PI observer.

    Raises
    ------
    InfeasibleError or NumericalError
        The one design that failed.
    SynthesisFailures
        Several designs failed; each is listed.
    """
    t0 = time.perf_counter()
    dyn = HeadDynamics.from_config(robot)
    model = build_ts_model(dyn, cfg.ts, cfg.premises)
    timings = {"model": time.perf_counter() - t0}
    failures: list[TiagoFtcError] = []
    controllers = {}
    # in the config's order, so that a γ twin is solved before the centre variant it starts
    requested = list(cfg.variants) if variants is None else list(dict.fromkeys(variants))
    order = [n for n in cfg.variants if n in requested]
    region_verdicts: dict = {}  # one feasibility verdict per closed-loop model and region
    for name in order + [n for n in requested if n not in cfg.variants]:
        v = cfg.variants[name]
        t = time.perf_counter()
        aug = augment_pdc(model, cfg.psi_value, v.integral, cfg.variant_integral_gain(name))
        # a centre variant starts from its γ twin's solution when that is already solved
        twin = None
        if v.objective == "centre":
            gamma_twin = v.model_copy(update={"objective": "gamma"})
            twin = next(
                (
                    controllers[o]
                    for o, ov in cfg.variants.items()
                    if o in controllers and ov == gamma_twin
                ),
                None,
            )
        try:
            controllers[name] = synthesize_pdc(
                name,
                aug,
                v,
                cfg.weights,
                cfg.region,
                cfg.solver,
                model.names,
                start=twin,
                region_verdicts=region_verdicts,
            )
        except (InfeasibleError, NumericalError) as exc:
            failures.append(exc)
        timings[f"pdc:{name}"] = time.perf_counter() - t
    designs: dict[str, RUIODesign | PIODesign] = {}
    exist = {}
    for direction in RUIO_DIRECTIONS:
        R_bar, R_rules = ruio_fault_directions(model, cfg.ruio.nominal, direction)
        name = ruio_name(direction)
        exist[name] = ruio_existence(
            model.Ad, model.C, np.hstack(list(R_rules)) if direction == "rule-dependent" else R_bar
        )
        if not observers:
            continue
        t = time.perf_counter()
        try:
            designs[name] = synthesize_ruio(
                model.Ad,
                model.Bd,
                model.C,
                R_bar,
                R_rules,
                cfg.ruio.region,
                cfg.solver,
                model.names,
                direction,
            )
        except (InfeasibleError, NumericalError) as exc:
            failures.append(exc)
        timings[name] = time.perf_counter() - t
    if observers:
        t = time.perf_counter()
        A_a, B_a, C_a = pi_observer_model(model)
        try:
            designs[PIO_STEM] = synthesize_pio(
                A_a, B_a, C_a, cfg.pio.region, cfg.solver, model.names
            )
        except (InfeasibleError, NumericalError) as exc:
            failures.append(exc)
        timings[PIO_STEM] = time.perf_counter() - t
    if len(failures) == 1:
        raise failures[0]
    if failures:
        raise SynthesisFailures(failures)
    timings["total"] = time.perf_counter() - t0
    return SynthesisResult(
        model, controllers, designs, ruio_name(cfg.ruio.fault_direction), exist, timings
    )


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
            "design": "analytic centre" if d.objective == "centre" else "gamma optimum",
            "cost_scale": d.cost_scale,
            "pole_real_range": list(d.pole_real_range),
            "max_pole_modulus": d.max_pole_modulus,
            "region": None
            if d.region is None
            else {"alpha": d.region.alpha, "beta": d.region.beta},
            "integral": d.integral,
            "n_states": int(d.K.shape[2]),
            "solver": d.info.solver,
            "attempts": list(d.info.attempts),
        }
    obs = {}
    for name, d in res.observers.items():
        obs[name] = _observer_summary(d)
        if isinstance(d, RUIODesign):
            obs[name] |= {
                "decoupling_residual": d.decoupling_residual,
                "fault_direction": d.fault_direction,
                "fault_vector": [float(v) for v in np.ravel(d.R)[:4]] if d.R.ndim == 2 else None,
                "existence": res.ruio_existence.get(name),
            }
    return {
        "controllers": ctrl,
        "observers": obs,
        "default_ruio": res.default_ruio,
        "timings_s": res.timings,
    }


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
        "attempts": list(d.info.attempts),
    }
