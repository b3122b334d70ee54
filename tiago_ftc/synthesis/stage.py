"""The synthesize stage: every PDC variant and both observers, as one frozen result."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import threadpool_limits

from tiago_ftc.config.models import (
    RUIO_DIRECTIONS,
    AutoDisk,
    AutoStrip,
    DiskRegion,
    PDCVariant,
    Region,
    RobotConfig,
    SolverOptions,
    SynthesisConfig,
    with_inertia_allowance,
)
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
    disk_search,
    pio_designer,
    ruio_designer,
    ruio_existence,
)
from tiago_ftc.synthesis.pdc import (
    PDCDesign,
    corner_certificate,
    is_probe_problem,
    probe_design,
    strip_probe,
    synthesize_pdc,
)
from tiago_ftc.synthesis.regions import (
    INFEASIBLE,
    NUMERICAL,
    VERIFIED,
    RegionSearch,
    RegionStep,
    bisect_region,
)
from tiago_ftc.takagi_sugeno.augment import (
    augment_descriptor,
    augment_pdc,
    pi_observer_model,
    ruio_fault_directions,
)
from tiago_ftc.takagi_sugeno.descriptor import DescriptorModel, build_descriptor_model
from tiago_ftc.takagi_sugeno.model import TSModel, build_ts_model, physical_tilt_range

__all__ = [
    "DesignUnit",
    "SynthesisResult",
    "UnitMapper",
    "UnitResult",
    "design_units",
    "every_observer",
    "resolve_observers",
    "design_robot",
    "solve_unit",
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
        ``ruio-<direction>`` for every RUIO fault direction (docs/fidelity.md) and ``pio``.
    default_ruio : str
        Name of the observer a controller's plain ``observer: ruio`` means.
    ruio_existence : dict
        Existence check (eq. 5.3) per RUIO observer name.
    timings : dict[str, float]
        Wall time per design, s (model building included under ``model``).
    regions : dict[str, dict]
        Per design with an automatic region, the search's record
        (:meth:`~tiago_ftc.synthesis.regions.RegionSearch.to_json`).
    failures : dict[str, TiagoFtcError]
        The designs that failed, by name (``synthesize(..., keep_verified=True)``); the
        verified ones are in ``controllers`` and ``observers``.
    """

    ts_model: TSModel
    controllers: dict[str, PDCDesign]
    observers: dict[str, RUIODesign | PIODesign]
    default_ruio: str
    ruio_existence: dict
    timings: dict[str, float] = field(default_factory=dict)
    regions: dict[str, dict] = field(default_factory=dict)
    failures: dict[str, TiagoFtcError] = field(default_factory=dict)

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
                "regions": self.regions,
            },
        )
        return out

    def raise_failures(self) -> None:
        """Raise the failure (one) or :class:`SynthesisFailures` (several), if any."""
        failures = list(self.failures.values())
        if len(failures) == 1:
            raise failures[0]
        if failures:
            raise SynthesisFailures(failures)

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
            regions=meta.get("regions", {}),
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
            regions=self.regions | newer.regions,
            failures=newer.failures,
        )


def resolve_variants(cfg: SynthesisConfig, variant: str) -> list[str]:
    """``all`` or one configured variant name; anything else is a ConfigError listing the valid ones.

    ``all`` is the variants a user of the robot needs: ``cfg.all_variants`` when given (a
    robot-derived config's, :func:`~tiago_ftc.synthesis.defaults.synthesis_for_robot`), else
    every variant but the thesis-fidelity readings (:attr:`PDCVariant.fidelity`). The others
    are solved when named or when an experiment's controller asks for them.
    """
    if variant == "all":
        if cfg.all_variants is not None:
            return list(cfg.all_variants)
        return [n for n, v in cfg.variants.items() if not v.fidelity]
    if variant not in cfg.variants:
        raise ConfigError(
            f"unknown variant {variant!r}; valid: all, {', '.join(cfg.variants)}",
            key_path="variant",
        )
    return [variant]


def every_observer() -> list[str]:
    """Every observer a synthesis can solve: the RUIO-TS of each fault direction, then the PI
    observer."""
    return [ruio_name(d) for d in RUIO_DIRECTIONS] + [PIO_STEM]


def resolve_observers(cfg: SynthesisConfig, extra: Sequence[str] = ()) -> list[str]:
    """The observers a synthesis solves: ``cfg.all_observers`` (every one when None) and
    ``extra`` (those its controllers ask for), in :func:`every_observer`'s order."""
    wanted = set(every_observer() if cfg.all_observers is None else cfg.all_observers)
    wanted |= set(extra)
    return [o for o in every_observer() if o in wanted]


@dataclass(frozen=True)
class DesignUnit:
    """Designs solved together, in order, by one process: a variant and the centre variants
    that start from its solution (``variants``: any after the first are those), or one observer
    (``observer``: a RUIO name or :data:`PIO_STEM`). ``cost`` is a rough solve time, s, for
    spreading units over processes. ``region`` is the strip an automatic region search chose
    for the unit's variants (None: the config's fixed strip), ``looser`` the strips tried next
    when the design fails there (one tolerance step looser each), ``conditions`` the condition
    set that search reached it with (None: the variant's own). ``provisional``: ``region`` is
    the automatic strip's target, not searched (:func:`_strip_searches`): when the design fails
    there, the unit searches the strip itself and designs in what it finds."""

    variants: tuple[str, ...] = ()
    observer: str | None = None
    cost: float = 0.0
    region: Region | None = None
    looser: tuple[Region, ...] = ()
    conditions: str | None = None
    provisional: bool = False


@dataclass
class StripSearches:
    """What the ``region: auto`` searches of one synthesis found, per variant: the strip (with
    the looser fallbacks and the condition set that reached it), the search record, the error
    of a variant no strip verifies for, and the designs the searches solved already (a
    ``stable`` tuning's problem is a probe's: :func:`~tiago_ftc.synthesis.pdc.probe_design`),
    and the variants whose strip is the target, not searched (``DesignUnit.provisional``)."""

    strips: dict[str, tuple[Region, tuple[Region, ...], str]] = field(default_factory=dict)
    records: dict[str, dict] = field(default_factory=dict)
    failed: dict[str, TiagoFtcError] = field(default_factory=dict)
    designs: dict[str, PDCDesign] = field(default_factory=dict)
    provisional: set[str] = field(default_factory=set)


@dataclass
class UnitResult:
    """What one :class:`DesignUnit` gave: its verified designs, its failures (design name,
    error), wall times and the records of its automatic region searches."""

    controllers: dict[str, PDCDesign] = field(default_factory=dict)
    observers: dict[str, RUIODesign | PIODesign] = field(default_factory=dict)
    failures: list[tuple[str, TiagoFtcError]] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    regions: dict[str, dict] = field(default_factory=dict)


#: Rough solve times, s, of one design (this 2-core machine, thesis config), for balancing.
_UNIT_COST = {
    "integral": 0.45,
    "no-integral": 0.15,
    "centre": 0.1,
    "observer": 0.05,
    "pio-auto": 4.0,  # a 32-rule head's PI-observer disk search: about ten probes
}


def design_units(
    cfg: SynthesisConfig, variants: list[str] | None = None, observers: bool | list[str] = True
) -> list[DesignUnit]:
    """The independent units of a synthesis, in the config's order (variants, then the RUIO
    directions, then the PI observer); a centre variant joins the unit of its requested γ twin
    (the same problem, solved once). ``observers``: every one (True), none (False), or these
    names."""
    requested = list(cfg.variants) if variants is None else list(dict.fromkeys(variants))
    order = [n for n in cfg.variants if n in requested]
    chains: dict[str, list[str]] = {}
    for name in order:
        v = cfg.variants[name]
        twin = None
        if v.objective == "centre":
            gamma_twin = v.model_copy(update={"objective": "gamma"})
            twin = next((o for o in chains if cfg.variants[o] == gamma_twin), None)
        chains.setdefault(twin or name, []).append(name)
    units = []
    for names in chains.values():
        first = cfg.variants[names[0]]
        cost = _UNIT_COST["integral" if first.integral else "no-integral"]
        cost += _UNIT_COST["centre"] * (len(names) - 1)
        units.append(DesignUnit(variants=tuple(names), cost=cost))
    # unknown names are the unit solver's to report (as synthesize_pdc would)
    units += [DesignUnit(variants=(n,)) for n in requested if n not in cfg.variants]
    names = every_observer() if observers is True else list(observers or [])
    units += [
        DesignUnit(observer=o, cost=_UNIT_COST["observer"])
        for o in every_observer()
        if o in names and o != PIO_STEM
    ]
    if PIO_STEM in names:
        # a PI observer's disk search can be a synthesis's longest unit: it starts first
        pio_auto = isinstance(cfg.pio.region, AutoDisk)
        units.append(
            DesignUnit(observer=PIO_STEM, cost=_UNIT_COST["pio-auto" if pio_auto else "observer"])
        )
    return units


#: TS models built by this process, by robot and model settings (a worker solving several
#: units builds its model once).
_MODELS: dict[str, TSModel] = {}


def design_robot(robot: RobotConfig, cfg: SynthesisConfig) -> RobotConfig:
    """The robot the TS model and the designs are built on: ``robot``, with the synthesis's
    inertia allowance merged into its fault link when there is one (the controller still
    compensates ``robot``'s own gravity)."""
    if cfg.inertia_allowance is None:
        return robot
    return with_inertia_allowance(robot, cfg.inertia_allowance)


def _ts_model(robot: RobotConfig, cfg: SynthesisConfig) -> TSModel:
    robot = design_robot(robot, cfg)
    key = repr((robot.model_dump(mode="json"), cfg.ts, cfg.premises))
    if key not in _MODELS:
        _MODELS.clear()  # one robot at a time: a sweep over robots must not hoard models
        _MODELS[key] = build_ts_model(HeadDynamics.from_config(robot), cfg.ts, cfg.premises)
    return _MODELS[key]


#: The descriptor model of the robot the stage works on (one at a time, as the TS model).
_DESCRIPTORS: dict[str, DescriptorModel] = {}


def _descriptor_model(robot: RobotConfig, cfg: SynthesisConfig) -> DescriptorModel:
    key = repr((robot.model_dump(mode="json"), cfg.ts))
    if key not in _DESCRIPTORS:
        _DESCRIPTORS.clear()
        _DESCRIPTORS[key] = build_descriptor_model(HeadDynamics.from_config(robot), cfg.ts)
    return _DESCRIPTORS[key]


def _augmented(cfg: SynthesisConfig, model: TSModel, v: PDCVariant, gain: float):
    """The augmented model of variant ``v`` in its TS form, and its rule names."""
    if v.ts_form == "descriptor":
        dm = _descriptor_model(model.dyn.config, cfg)
        return augment_descriptor(dm, cfg.psi_value, v.integral, gain), dm.names
    return augment_pdc(model, cfg.psi_value, v.integral, gain), model.names


def solve_unit(
    robot: RobotConfig,
    cfg: SynthesisConfig,
    unit: DesignUnit,
    *,
    model: TSModel | None = None,
    region_verdicts: dict | None = None,
) -> UnitResult:
    """Solve and verify the designs of one unit (any process: plain data in and out).

    ``model`` is the TS model of ``robot`` and ``cfg`` (built here when not given);
    ``region_verdicts`` is shared by the units one process solves (see
    :func:`~tiago_ftc.synthesis.pdc.synthesize_pdc`).
    """
    # BLAS on one thread: with OpenBLAS's default (a thread per core) the analytic centre's
    # Newton steps (130×130 systems) came out with other last bits on another number of
    # cores, and in the fork server's single-threaded workers than in the CLI process
    with threadpool_limits(limits=1, user_api="blas"):
        return _solve_unit(robot, cfg, unit, model, region_verdicts)


def _unit_solver(cfg: SynthesisConfig, unit: DesignUnit, model: TSModel) -> SolverOptions:
    """The solver options of a unit's designs: the config's, without merged premises in a
    strip a search found below its target. That strip lies at the edge of what verifies, where
    a merged-premise design (posed with margin to spare) fails the full check: the full problem
    at once."""
    setting = cfg.region
    if (
        cfg.solver.merge_premises
        and isinstance(setting, AutoStrip)
        and unit.region is not None
        and unit.region.beta != setting.target_for(model.dyn.joint_inertias())
    ):
        return cfg.solver.model_copy(update={"merge_premises": False})
    return cfg.solver


def _solve_unit(robot, cfg, unit, model, region_verdicts) -> UnitResult:
    model = _ts_model(robot, cfg) if model is None else model
    verdicts = {} if region_verdicts is None else region_verdicts
    res = UnitResult()
    solver = _unit_solver(cfg, unit, model)

    def variant(name: str) -> tuple[PDCVariant, object, list[str]]:
        """The variant as the unit designs it (its search's condition set), its model."""
        v = cfg.variants[name]
        if unit.conditions is not None and unit.conditions != v.conditions:
            v = v.model_copy(update={"conditions": unit.conditions})
        aug, names = _augmented(cfg, model, v, cfg.variant_integral_gain(name))
        return v, aug, names

    def design(name: str, region: Region, twin: PDCDesign | None) -> PDCDesign:
        v, aug, names = variant(name)
        d = synthesize_pdc(
            name, aug, v, cfg.weights, region, solver, names, start=twin, region_verdicts=verdicts
        )
        if v.ts_form == "descriptor":
            dm = _descriptor_model(model.dyn.config, cfg)
            d = dataclasses.replace(
                d, ts_form="descriptor", descriptor_bounds=np.array([dm.lower, dm.upper])
            )
        return d

    if unit.provisional and unit.variants:
        # the target strip, not searched: its design verified there is the search's answer;
        # when it fails, the strip is searched here and the unit designed in what it finds
        first, t = unit.variants[0], time.perf_counter()
        try:
            res.controllers[first] = design(first, unit.region, None)
            record = _target_record(first, variant(first)[0], cfg, unit.region.beta)
            res.regions |= {name: record for name in unit.variants}
        except (InfeasibleError, NumericalError):
            found = _strip_searches(model, cfg, [first], defer=False)
            res.regions |= {name: found.records[first] for name in unit.variants}
            if first in found.failed:
                res.failures += [(name, found.failed[first]) for name in unit.variants]
                res.timings[f"pdc:{first}"] = time.perf_counter() - t
                return res
            unit = _with_strip(dataclasses.replace(unit, provisional=False), found)
            solver = _unit_solver(cfg, unit, model)
        res.timings[f"pdc:{first}"] = time.perf_counter() - t
    for name in unit.variants:
        if name in res.controllers:  # the provisional target's design
            continue
        t = time.perf_counter()
        # a unit's later variants are centres started from its first one's solution
        twin = res.controllers.get(unit.variants[0]) if name != unit.variants[0] else None
        regions = [unit.region or cfg.region.target, *unit.looser]
        for k, region in enumerate(regions):
            try:
                res.controllers[name] = design(name, region, twin)
                break
            except (InfeasibleError, NumericalError) as exc:
                if k == len(regions) - 1:
                    res.failures.append((name, exc))
        res.timings[f"pdc:{name}"] = time.perf_counter() - t
    if unit.observer is None:
        return res
    t = time.perf_counter()
    key = "pio" if unit.observer == PIO_STEM else "ruio"
    setting = cfg.pio.region if unit.observer == PIO_STEM else cfg.ruio.region

    def build(disk):
        """The unit's observer problem on ``disk``: ``design(region, solver, diagnose)``."""
        if unit.observer == PIO_STEM:
            A_a, B_a, C_a = pi_observer_model(model)
            return pio_designer(A_a, B_a, C_a, model.names, disk)
        direction = unit.observer.removeprefix(_RUIO_PREFIX)
        R_bar, R_rules = ruio_fault_directions(model, cfg.ruio.nominal, direction)
        return ruio_designer(
            model.Ad, model.Bd, model.C, R_bar, R_rules, model.names, direction, disk
        )

    def design(region: DiskRegion) -> RUIODesign | PIODesign:
        return build(region)(region, cfg.solver)

    try:
        if isinstance(setting, AutoDisk):
            searched = disk_search(build, setting.sigma)
            found, _ = auto_disk(
                lambda region, diagnose: searched(region, cfg.solver, diagnose),
                setting,
                unit.observer,
                key,
                lambda: _nonphysical_hint(model),
                loosest_first=bool(model.nonphysical_rules),
                # recorded whatever it found: a search that ends in a refusal too
                on_search=lambda s: res.regions.__setitem__(unit.observer, s.to_json()),
            )
            res.observers[unit.observer] = found
        else:
            res.observers[unit.observer] = design(setting)
    except (InfeasibleError, NumericalError) as exc:
        res.failures.append((unit.observer, exc))
    res.timings[unit.observer] = time.perf_counter() - t
    return res


def auto_disk(
    design: Callable[[DiskRegion, bool], RUIODesign | PIODesign],
    setting: AutoDisk,
    name: str,
    key: str,
    hint: Callable[[], str] = lambda: "",
    loosest_first: bool = False,
    on_search: Callable[[RegionSearch], None] | None = None,
) -> tuple[RUIODesign | PIODesign, RegionSearch]:
    """The observer design in the smallest disk that verifies (:func:`bisect_region` on r).

    ``design(region, diagnose)`` solves and verifies one disk; the probes do not localise a
    certificate of infeasibility (the verdict is what the search needs), the loosest disk's
    failure does when nothing verifies. ``loosest_first``: the loosest disk is probed first
    (vertices that are no plant: its certificate settles the search in one probe).
    ``on_search(search)`` is called once the search ends, before a refusal is raised.

    Raises
    ------
    InfeasibleError or NumericalError
        Not even the loosest disk verifies: the error of that design, with the search's
        reason in its message.
    """
    found: dict[float, RUIODesign | PIODesign] = {}
    errors: dict[float, TiagoFtcError] = {}

    def probe(r: float) -> tuple[str, str]:
        try:
            found[r] = design(DiskRegion(sigma=setting.sigma, r=r), False)
            return VERIFIED, found[r].info.status
        except InfeasibleError as exc:
            errors[r] = exc
            return INFEASIBLE, "certified infeasible"
        except NumericalError as exc:
            errors[r] = exc
            return NUMERICAL, str(exc)[:120]

    search = bisect_region(
        probe,
        design=name,
        parameter="r",
        target=setting.r_min,
        limit=setting.radius_max,
        tol=setting.tol,
        fixed={"sigma": setting.sigma},
        loosest_first=loosest_first,
    )
    if on_search is not None:
        on_search(search)
    if search.chosen is None:
        exc = errors[setting.radius_max]
        if isinstance(exc, InfeasibleError):  # the loosest disk's certificate, localised
            try:
                design(DiskRegion(sigma=setting.sigma, r=setting.radius_max), True)
            except InfeasibleError as localised:
                exc = localised
            except NumericalError:
                pass
        message = f"region: auto: {search.reason}"
        hint_text = hint() or (
            f"no disk around sigma {setting.sigma:g} verifies up to r = {setting.radius_max:g}: "
            f"one common P cannot place every vertex's observer poles in a disk with this centre; "
            f"{key}.region.sigma sets the centre"
        )
        if isinstance(exc, InfeasibleError):
            raise InfeasibleError(
                message, group=exc.group, problem=exc.problem, suggestion=hint_text
            )
        raise NumericalError(message, problem=exc.problem, suggestion=hint_text)
    return found[search.chosen], search


def _search_key(v: PDCVariant, aug) -> bytes:
    """What a strip search depends on: the closed-loop model and the condition set."""
    key = np.asarray(aug.A).tobytes() + np.asarray(aug.B).tobytes()
    return key + repr((v.conditions, v.lyapunov_premises, v.ts_form)).encode()


def _search_design(v: PDCVariant, gain: float) -> str:
    """What a strip search's record calls its problem: ``pdc (κ = 1, quadratic)`` …"""
    kind = f"κ = {gain:g}" if v.integral else "no integral states"
    form = "" if v.ts_form == "standard" else ", descriptor form"
    return f"pdc ({kind}, {v.conditions}{form})"


def _strip_searches(
    model: TSModel, cfg: SynthesisConfig, names: list[str], defer: bool = True
) -> StripSearches:
    """Resolve ``region: auto`` for the variants ``names`` (one search per closed-loop model).

    With ``defer``, a model none of whose variants is a probe's problem (no ``stable`` tuning:
    every design there is an LQR one) is not searched when its corner rules do not refute
    the target (:func:`~tiago_ftc.synthesis.pdc.corner_certificate`): its variants are
    designed at the target, provisionally (``DesignUnit.provisional``), and a verified design
    there is the search's answer, found without a probe.
    """
    setting = cfg.region
    out = StripSearches()
    strips, records, failed = out.strips, out.records, out.failed
    if not isinstance(setting, AutoStrip):
        return out
    if defer:
        names = _deferred(model, cfg, names, out)
    searches: dict[bytes, tuple[RegionSearch, dict]] = {}
    hint: str | None = None  # what a failure says of the model: computed once, when needed
    target = setting.target_for(model.dyn.joint_inertias())

    def search(v: PDCVariant, aug, gain: float, limit: float, rule_names):
        """The search of this closed-loop model and condition set, and its verified probe
        solutions by β."""
        key = _search_key(v, aug) + repr(limit).encode()
        if key not in searches:
            kept: dict = {}
            probe = strip_probe(aug, cfg.weights, setting.alpha, cfg.solver, rule_names, v, kept)
            found = bisect_region(
                probe,
                design=_search_design(v, gain),
                parameter="beta",
                target=target,
                limit=limit,
                tol=setting.tol,
                fixed={"alpha": setting.alpha},
                # vertices that are no mechanical plant: the loosest strip first, whose
                # certificate (the usual verdict) settles the search in one probe
                loosest_first=bool(model.nonphysical_rules),
            )
            searches[key] = (found, kept)
        return searches[key]

    for name in names:
        v = cfg.variants.get(name)
        if v is None or not v.strip:
            continue
        gain = cfg.variant_integral_gain(name)
        aug, rule_names = _augmented(cfg, model, v, gain)
        best, kept = search(v, aug, gain, setting.beta_min, rule_names)
        tried, chosen_set = [best], v.conditions
        # the condition-set ladder: a less conservative set only where the previous one
        # missed the target, searched only above what it reached
        ladder = setting.conditions
        later = ladder[ladder.index(v.conditions) + 1 :] if v.conditions in ladder else []
        for conditions in later:
            if best.chosen is not None and best.chosen >= target:
                break
            floor = setting.beta_min if best.chosen is None else best.chosen + setting.tol
            if floor > target:
                break
            nxt, nxt_kept = search(
                v.model_copy(update={"conditions": conditions}), aug, gain, floor, rule_names
            )
            tried.append(nxt)
            if nxt.chosen is not None and (best.chosen is None or nxt.chosen > best.chosen):
                best, kept, chosen_set = nxt, nxt_kept, conditions
        records[name] = best.to_json() | {
            "conditions": chosen_set,
            "ladder": [t.to_json() for t in tried] if len(tried) > 1 else [],
        }
        if best.chosen is None:
            if hint is None:
                hint = _nonphysical_hint(model)
            failed[name] = InfeasibleError(
                f"no strip verifies between beta {setting.beta_max:g} and {setting.beta_min:g} "
                f"(region: auto): {best.reason}",
                group="stability",
                problem=f"pdc:{name}",
                suggestion=hint
                or "lower region.beta_min, or check the robot's limits and inertias",
            )
            continue
        beta = best.chosen
        looser = tuple(
            Region(alpha=setting.alpha, beta=beta - k * setting.tol)
            for k in (1, 2)
            if beta - k * setting.tol > -1.0
        )
        strips[name] = (Region(alpha=setting.alpha, beta=beta), looser, records[name]["conditions"])
        if chosen_set == v.conditions and is_probe_problem(v) and beta in kept:
            out.designs[name] = probe_design(
                name, aug, v, cfg.weights, strips[name][0], rule_names, kept[beta]
            )
    return out


def _deferred(model: TSModel, cfg: SynthesisConfig, names: list[str], out: StripSearches):
    """The variants of ``names`` to search; the others (see :func:`_strip_searches`) get the
    target strip, provisionally, in ``out``."""
    setting = cfg.region
    if model.nonphysical_rules:  # the loosest strip's certificate settles these: searched
        return names
    target = Region(alpha=setting.alpha, beta=setting.target_for(model.dyn.joint_inertias()))
    by_model: dict[bytes, tuple[PDCVariant, object, list[str], list[str]]] = {}
    for name in names:
        v = cfg.variants.get(name)
        if v is None or not v.strip:
            continue
        aug, rule_names = _augmented(cfg, model, v, cfg.variant_integral_gain(name))
        by_model.setdefault(_search_key(v, aug), (v, aug, rule_names, []))[3].append(name)
    later: set[str] = set()
    for v, aug, rule_names, group in by_model.values():
        if any(is_probe_problem(cfg.variants[n]) for n in group):
            continue
        refuted = corner_certificate(
            aug, v, target, rule_names, weights=cfg.weights, solver=cfg.solver
        )
        if refuted is None:
            later.update(group)
            for name in group:
                out.strips[name] = (target, (), cfg.variants[name].conditions)
    out.provisional = later
    return [n for n in names if n not in later]


def _target_record(name: str, v: PDCVariant, cfg: SynthesisConfig, beta: float) -> dict:
    """The record of a provisional strip whose design verified at the target: the search's
    answer, with the design's own solve and check as its one step."""
    setting = cfg.region
    search = RegionSearch(
        design=_search_design(v, cfg.variant_integral_gain(name)),
        parameter="beta",
        target=beta,
        limit=setting.beta_min,
        chosen=beta,
        steps=(RegionStep(beta, VERIFIED, f"the {name} design there, verified"),),
        reason=f"the target beta = {beta:g} verifies (the {name} design there)",
        fixed={"alpha": setting.alpha},
    )
    return search.to_json() | {"conditions": v.conditions, "ladder": []}


def _with_computed_strip(
    model: TSModel, cfg: SynthesisConfig, failures: dict[str, TiagoFtcError]
) -> dict[str, TiagoFtcError]:
    """Failures of a fixed strip, with the tightest strip that verifies on this head (found by
    the search of ``region: auto`` from the fixed β down) in their suggestion."""
    strip = {
        name: exc
        for name, exc in failures.items()
        if isinstance(exc, InfeasibleError)
        and exc.group.startswith("strip")
        and isinstance(cfg.region, Region)
    }
    if not strip:
        return failures
    region = cfg.region
    auto = AutoStrip(
        alpha=region.alpha, beta_max=region.beta, beta_min=min(-0.5, region.beta - 0.1)
    )
    records = _strip_searches(
        model, cfg.model_copy(update={"region": auto}), list(strip), defer=False
    ).records
    out = dict(failures)
    for name, exc in strip.items():
        rec = records.get(name, {})
        if rec.get("chosen") is None:
            continue
        out[name] = InfeasibleError(
            exc.detail,
            group=exc.group,
            problem=exc.problem,
            suggestion=f"region.beta {rec['chosen']:g} verifies on this head (the tightest strip "
            f"with alpha {region.alpha:g}, found by bisection), or set region: auto",
        )
    return out


def _nonphysical_hint(model: TSModel) -> str:
    """With vertices that are no mechanical plant, what to say: the tilt range (computed for
    this head) over which every vertex is one."""
    bad = model.nonphysical_rules
    if not bad:
        return ""
    fit = physical_tilt_range(model.dyn)
    joint = model.dyn.config.joints[1]
    head = (
        f"{len(bad)} of the TS model's {len(model.names)} vertices are no mechanical plant "
        "(their inverse mass matrix, combined from independent premise ranges, is indefinite)"
    )
    if fit is None:
        return head
    a, b = fit["position_deg"]
    ranges = ", ".join(f"{k} in [{lo:.4g}, {hi:.4g}]" for k, (lo, hi) in fit["premises"].items())
    return (
        f"{head}; with joint {joint.name!r} limited to [{a:.1f}, {b:.1f}] deg every vertex is "
        f"one, with margin ({ranges}): set its limits.position_deg in the robot YAML"
    )


#: ``map_units(units) -> results``: solves :class:`DesignUnit` s (in this process, or spread
#: over several) and returns their :class:`UnitResult` s in the same order.
UnitMapper = Callable[[list[DesignUnit]], list[UnitResult]]


def synthesize(
    robot: RobotConfig,
    cfg: SynthesisConfig,
    variants: list[str] | None = None,
    observers: bool | list[str] = True,
    *,
    map_units: UnitMapper | None = None,
    keep_verified: bool = False,
) -> SynthesisResult:
    """Build the TS model and synthesise the requested PDC variants and the observers.

    Every requested design is attempted; failures are collected and raised together. The
    designs come in independent units (:func:`design_units`), solved here one after the
    other, or by ``map_units`` (the pipeline spreads them over its worker processes: the
    same designs, bit for bit, since every unit is solved by the same deterministic code).

    Parameters
    ----------
    robot : RobotConfig
    cfg : SynthesisConfig
    variants : list of str, optional
        Subset of ``cfg.variants`` (default all).
    observers : bool or list of str
        Also synthesise the RUIO-TS (every fault direction of docs/fidelity.md) and the TS PI
        observer (True), or the observers named (``ruio-<direction>``, ``pio``).
    map_units : callable, optional
        ``units -> results`` in the same order, each unit solved by :func:`solve_unit` with
        this ``robot`` and ``cfg``; default: in this process.
    keep_verified : bool
        Return the verified designs with the failures in ``failures`` instead of raising.

    With ``region: auto`` the strip of each closed-loop model is searched first (in this
    process, :mod:`~tiago_ftc.synthesis.regions`), and its variants are designed in it.

    Raises
    ------
    InfeasibleError or NumericalError
        The one design that failed.
    SynthesisFailures
        Several designs failed; each is listed.
    """
    t0 = time.perf_counter()
    model = _ts_model(robot, cfg)
    timings = {"model": time.perf_counter() - t0}
    names = list(cfg.variants) if variants is None else list(dict.fromkeys(variants))
    _check_lyapunov_premises(model, cfg, names)
    found = _strip_searches(model, cfg, names)
    timings["regions"] = time.perf_counter() - t0 - timings["model"]
    region_failed = found.failed
    todo = [n for n in names if n not in region_failed and n not in found.designs]
    units = [_with_strip(u, found) for u in design_units(cfg, todo, observers)]
    if map_units is None:
        verdicts: dict = {}  # one feasibility verdict per closed-loop model and region
        results = [solve_unit(robot, cfg, u, model=model, region_verdicts=verdicts) for u in units]
    else:
        results = map_units(units) if units else []
    controllers: dict[str, PDCDesign] = dict(found.designs)
    designs: dict[str, RUIODesign | PIODesign] = {}
    failed: list[tuple[str, TiagoFtcError]] = list(region_failed.items())
    regions = dict(found.records)
    for r in results:
        controllers |= r.controllers
        designs |= r.observers
        failed += r.failures
        timings |= r.timings
        regions |= r.regions
    # the config's order, whatever the units' (a centre variant's unit is its γ twin's), then
    # the observers'
    rank = {n: i for i, n in enumerate(cfg.variants)}
    observer_order = [u.observer for u in design_units(cfg, [], True)]
    rank |= {name: len(rank) + i for i, name in enumerate(observer_order)}
    controllers = dict(sorted(controllers.items(), key=lambda kv: rank.get(kv[0], len(rank))))
    failures = dict(sorted(failed, key=lambda f: rank.get(f[0], len(rank))))
    failures = _with_computed_strip(model, cfg, failures)
    exist = {}
    for direction in RUIO_DIRECTIONS:
        R_bar, R_rules = ruio_fault_directions(model, cfg.ruio.nominal, direction)
        exist[ruio_name(direction)] = ruio_existence(
            model.Ad, model.C, np.hstack(list(R_rules)) if direction == "rule-dependent" else R_bar
        )
    timings["total"] = time.perf_counter() - t0
    result = SynthesisResult(
        model,
        controllers,
        designs,
        ruio_name(cfg.ruio.fault_direction),
        exist,
        timings,
        regions,
        failures,
    )
    if not keep_verified:
        result.raise_failures()
    return result


def _check_lyapunov_premises(model: TSModel, cfg: SynthesisConfig, names: list[str]) -> None:
    """Refuse, before any solve, Lyapunov premises this head's model does not have."""
    keys = [p.key for p in model.premises]
    for name in names:
        v = cfg.variants.get(name)
        wrong = [k for k in (v.lyapunov_premises or []) if k not in keys] if v else []
        if wrong:
            raise ConfigError(
                f"{wrong} are not premises of this head's TS model; expected some of {keys} "
                "(`tiago-ftc model` lists them)",
                key_path=f"variants.{name}.lyapunov_premises",
            )


def _with_strip(unit: DesignUnit, found: StripSearches) -> DesignUnit:
    """``unit`` with the strip its first variant's search chose (all of a unit share a model)."""
    if not unit.variants or unit.variants[0] not in found.strips:
        return unit
    region, looser, conditions = found.strips[unit.variants[0]]
    provisional = unit.variants[0] in found.provisional
    return dataclasses.replace(
        unit, region=region, looser=looser, conditions=conditions, provisional=provisional
    )


def design_summary(res: SynthesisResult) -> dict:
    """JSON-ready summary (docs/architecture.md ``synthesize --json`` keys)."""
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
            "conditions": d.conditions,
            "ts_form": d.ts_form,
            "n_rules": int(d.K.shape[0]),
            "lyapunov_premises": d.lyapunov_premises,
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
        "regions": res.regions,
        "failures": {name: str(exc) for name, exc in res.failures.items()},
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
