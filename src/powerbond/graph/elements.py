"""Bond graph element kinds, their laws and their ports (docs/conventions.md §1–§2).

An :class:`Element` holds its kind and its laws as parsed expressions (never text that is run).
Law names by kind (bare ``e``, ``f``, ``p``, ``q`` inside a law are the element's own variables):

====================  ==============================================================
kind                  laws
====================  ==============================================================
Se, MSe               ``effort``: e(t, …) [effort unit]
Sf, MSf               ``flow``: f(t, …) [flow unit]
I                     ``inertia`` (f = p / inertia) or ``flow``: f(p, …); ``p0``
C                     ``compliance`` (e = q / compliance), ``stiffness`` (e = k·q)
                      or ``effort``: e(q, …); ``q0``
R                     ``resistance`` (e = R·f), ``effort``: e(f, …) or ``flow``: f(e, …);
                      ``friction``: T (ideal Coulomb stick–slip, ±T while slipping, any
                      |e| <= T while stuck) or ``freewheel``: T (one-way clutch: runs
                      free backward, f < 0, with e = −T; stuck for any e >= −T)
TF, MTF               ``ratio`` n: e_in = n·e_out, f_out = n·f_in
GY, MGY               ``ratio`` r: e_in = r·f_out, e_out = r·f_in
0, 1                  none
====================  ==============================================================
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Mapping

from powerbond.expr import Expr, Number, parse


class Kind(str, Enum):
    SE = "Se"
    SF = "Sf"
    MSE = "MSe"
    MSF = "MSf"
    I = "I"  # noqa: E741 - the bond graph name
    C = "C"
    R = "R"
    TF = "TF"
    GY = "GY"
    MTF = "MTF"
    MGY = "MGY"
    ZERO = "0"
    ONE = "1"

    @property
    def is_effort_source(self) -> bool:
        return self in (Kind.SE, Kind.MSE)

    @property
    def is_flow_source(self) -> bool:
        return self in (Kind.SF, Kind.MSF)

    @property
    def is_source(self) -> bool:
        return self.is_effort_source or self.is_flow_source

    @property
    def is_storage(self) -> bool:
        return self in (Kind.I, Kind.C)

    @property
    def is_one_port(self) -> bool:
        return self.is_source or self.is_storage or self is Kind.R

    @property
    def is_transformer(self) -> bool:
        return self in (Kind.TF, Kind.MTF)

    @property
    def is_gyrator(self) -> bool:
        return self in (Kind.GY, Kind.MGY)

    @property
    def is_two_port(self) -> bool:
        return self.is_transformer or self.is_gyrator

    @property
    def is_junction(self) -> bool:
        return self in (Kind.ZERO, Kind.ONE)


#: The laws each kind accepts; the first group names alternatives of which exactly one is required.
LAWS: dict[Kind, tuple[tuple[str, ...], tuple[str, ...]]] = {
    Kind.SE: (("effort",), ()),
    Kind.MSE: (("effort",), ()),
    Kind.SF: (("flow",), ()),
    Kind.MSF: (("flow",), ()),
    Kind.I: (("inertia", "flow"), ("p0",)),
    Kind.C: (("compliance", "stiffness", "effort"), ("q0",)),
    Kind.R: (("resistance", "effort", "flow", "friction", "freewheel"), ()),
    Kind.TF: (("ratio",), ()),
    Kind.MTF: (("ratio",), ()),
    Kind.GY: (("ratio",), ()),
    Kind.MGY: (("ratio",), ()),
    Kind.ZERO: ((), ()),
    Kind.ONE: ((), ()),
}

#: The element's own variables a law may use by their bare names.
LOCAL_NAMES: dict[Kind, frozenset[str]] = {
    Kind.I: frozenset({"p"}),
    Kind.C: frozenset({"q"}),
    Kind.R: frozenset({"e", "f"}),
}

#: ``NAME.var`` references other expressions may make to an element of this kind.
VARIABLES: dict[Kind, frozenset[str]] = {
    **{kind: frozenset({"e", "f"}) for kind in (Kind.SE, Kind.SF, Kind.MSE, Kind.MSF, Kind.R)},
    Kind.I: frozenset({"e", "f", "p"}),
    Kind.C: frozenset({"e", "f", "q"}),
    Kind.ZERO: frozenset({"e"}),
    Kind.ONE: frozenset({"f"}),
    **{kind: frozenset() for kind in (Kind.TF, Kind.MTF, Kind.GY, Kind.MGY)},
}


#: The laws that make an R an ideal stick–slip element (docs/events.md, "Friction").
FRICTION_LAWS = ("friction", "freewheel")


def is_friction(element: "Element") -> bool:
    """Whether ``element`` is an R with a stick–slip law (its mode changes at events)."""
    return element.kind is Kind.R and any(law in element.laws for law in FRICTION_LAWS)


def parse_kind(text: str) -> Kind:
    """The kind named by ``text`` ("Se", "I", "0", …); ``ValueError`` naming the known kinds otherwise."""
    for kind in Kind:
        if kind.value == str(text):
            return kind
    known = ", ".join(kind.value for kind in Kind)
    raise ValueError(f"unknown element type {text!r} (known: {known})")


def as_expr(value: Expr | str | float | int) -> Expr:
    """A law value as an expression: numbers and expression text are parsed by the safe parser."""
    if isinstance(value, Expr):
        return value
    if isinstance(value, bool):
        raise TypeError("a law must be a number or an expression, not a boolean")
    if isinstance(value, (int, float)):
        return Number(float(value))
    if isinstance(value, str):
        return parse(value)
    raise TypeError(f"a law must be a number or an expression, not {type(value).__name__}")


@dataclass(frozen=True)
class Element:
    """A named element: its kind, its laws (parsed), and the line of the file that declared it."""

    name: str
    kind: Kind
    laws: Mapping[str, Expr] = field(default_factory=dict)
    line: int | None = None

    def law(self, name: str) -> Expr | None:
        return self.laws.get(name)

    def problems(self) -> list[str]:
        """What is wrong with this element's laws (missing, extra, conflicting, local names)."""
        required, optional = LAWS[self.kind]
        found = [name for name in required if name in self.laws]
        messages = []
        if required and not found:
            messages.append(f"{self.kind.value} needs one of: {', '.join(required)}")
        if len(found) > 1:
            messages.append(f"give only one of {', '.join(found)}")
        for name in self.laws:
            if name not in required and name not in optional:
                allowed = ", ".join(required + optional) or "none"
                messages.append(f"unknown law {name!r} for {self.kind.value} (allowed: {allowed})")
        return messages


def _laws(**values) -> dict[str, Expr]:
    return {name: as_expr(value) for name, value in values.items() if value is not None}


# Constructors for models built in Python: ``Se("engine", "T0*thr")``, ``I("body", inertia="m")``.

def Se(name: str, effort, *, modulated: bool = False) -> Element:
    return Element(name, Kind.MSE if modulated else Kind.SE, _laws(effort=effort))


def Sf(name: str, flow, *, modulated: bool = False) -> Element:
    return Element(name, Kind.MSF if modulated else Kind.SF, _laws(flow=flow))


def I(name: str, *, inertia=None, flow=None, p0=None) -> Element:  # noqa: E743
    return Element(name, Kind.I, _laws(inertia=inertia, flow=flow, p0=p0))


def C(name: str, *, compliance=None, stiffness=None, effort=None, q0=None) -> Element:
    return Element(name, Kind.C, _laws(compliance=compliance, stiffness=stiffness, effort=effort, q0=q0))


def R(name: str, *, resistance=None, effort=None, flow=None, friction=None, freewheel=None) -> Element:
    return Element(name, Kind.R, _laws(resistance=resistance, effort=effort, flow=flow, friction=friction,
                                       freewheel=freewheel))


def TF(name: str, ratio, *, modulated: bool = False) -> Element:
    return Element(name, Kind.MTF if modulated else Kind.TF, _laws(ratio=ratio))


def GY(name: str, ratio, *, modulated: bool = False) -> Element:
    return Element(name, Kind.MGY if modulated else Kind.GY, _laws(ratio=ratio))


def Zero(name: str) -> Element:
    return Element(name, Kind.ZERO)


def One(name: str) -> Element:
    return Element(name, Kind.ONE)
