"""Elements, bonds, parameters: the bond graph as data (no files, no causality)."""

from .elements import C, GY, TF, Element, I, Kind, One, R, Se, Sf, Zero, parse_kind
from .graph import Bond, BondGraph
from .parameters import resolve_parameters

__all__ = ["Bond", "BondGraph", "C", "Element", "GY", "I", "Kind", "One", "R", "Se", "Sf", "TF", "Zero",
           "parse_kind", "resolve_parameters"]
