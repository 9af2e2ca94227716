"""Causality: which end of each bond sets its effort (SCAP), and the report of it."""

from .assign import Causality, IncompleteCausality, assign_causality

__all__ = ["Causality", "IncompleteCausality", "assign_causality"]
