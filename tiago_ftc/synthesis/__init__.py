"""LMI synthesis with independent verification: PDC variants, RUIO-TS, TS PI observer."""

from tiago_ftc.synthesis.lmi import LMI, LMIProblem, Verification, verify_lmis
from tiago_ftc.synthesis.observers import (
    PIODesign,
    RUIODesign,
    ruio_existence,
    synthesize_pio,
    synthesize_ruio,
)
from tiago_ftc.synthesis.pdc import PDCDesign, lqr_lmi_gain, synthesize_pdc
from tiago_ftc.synthesis.stage import SynthesisResult, design_summary, resolve_variants, synthesize

__all__ = [
    "LMI",
    "LMIProblem",
    "PDCDesign",
    "PIODesign",
    "RUIODesign",
    "SynthesisResult",
    "Verification",
    "design_summary",
    "lqr_lmi_gain",
    "resolve_variants",
    "ruio_existence",
    "synthesize",
    "synthesize_pdc",
    "synthesize_pio",
    "synthesize_ruio",
    "verify_lmis",
]
