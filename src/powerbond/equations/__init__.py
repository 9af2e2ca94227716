"""Equations: causal assignments → ordered straight-line program, loops and dependent storage solved."""

from .program import Assign, ImplicitBlock, Program
from .system import Equations, derive_equations

__all__ = ["Assign", "Equations", "ImplicitBlock", "Program", "derive_equations"]
