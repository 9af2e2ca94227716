"""Elements, bonds, parameters, tables, signals and events: the bond graph as data (no files, no causality)."""

from .elements import C, GY, TF, Element, I, Kind, One, R, Se, Sf, Zero, is_friction, parse_kind
from .graph import Bond, BondGraph
from .parameters import resolve_parameters
from .signals import Discrete, Event, Signal, discrete, event, signal, state
from .tables import Table

__all__ = ["Bond", "BondGraph", "C", "Discrete", "Element", "Event", "GY", "I", "Kind", "One", "R", "Se", "Sf",
           "Signal", "TF", "Table", "Zero", "discrete", "event", "is_friction", "parse_kind", "resolve_parameters",
           "signal", "state"]
