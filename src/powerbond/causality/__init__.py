"""Causality: which end of each bond sets its effort (SCAP), and the report of it."""

from .assign import Causality, assign_causality

__all__ = ["Causality", "assign_causality"]
