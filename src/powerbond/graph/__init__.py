"""Elements, bonds, parameters, tables, signals and events: the bond graph as data (no files, no causality)."""

from .elements import C, GY, TF, Element, I, Kind, One, R, Se, Sf, Zero, is_friction, parse_kind
from .graph import DOMAINS, Bond, BondGraph, Port
from .parameters import resolve_parameters
from .signals import Discrete, Event, Signal, discrete, event, signal, state
from .submodels import instantiate, resolve_ports
from .tables import Table

__all__ = ["Bond", "BondGraph", "C", "DOMAINS", "Discrete", "Element", "Event", "GY", "I", "Kind", "One", "Port",
           "R", "Se", "Sf", "Signal", "TF", "Table", "Zero", "discrete", "event", "instantiate", "is_friction",
           "parse_kind", "resolve_parameters", "resolve_ports", "signal", "state"]
