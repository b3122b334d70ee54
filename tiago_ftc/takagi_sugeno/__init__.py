"""Takagi–Sugeno model: premises, memberships, vertices, ZOH, augmented models."""

from tiago_ftc.takagi_sugeno.augment import (
    AugmentedModel,
    augment_pdc,
    pi_observer_model,
    ruio_fault_directions,
)
from tiago_ftc.takagi_sugeno.model import (
    OUTPUT_MATRIX,
    THESIS_TABLE_3_4,
    TSModel,
    build_ts_model,
    embedding_error,
    zoh,
)
from tiago_ftc.takagi_sugeno.premises import Premise, memberships, memberships_casadi, rule_names

__all__ = [
    "OUTPUT_MATRIX",
    "THESIS_TABLE_3_4",
    "AugmentedModel",
    "Premise",
    "TSModel",
    "augment_pdc",
    "build_ts_model",
    "embedding_error",
    "memberships",
    "memberships_casadi",
    "pi_observer_model",
    "ruio_fault_directions",
    "rule_names",
    "zoh",
]
