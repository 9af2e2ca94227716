"""Activity quadratures (seed 000 §2.3, MORA): A = ∫ |P| dt of every one-port element and bond,
and energy quadratures E = ∫ P_in dt of every one-port element (the energy ledger).

With ``derive_equations(graph, activity="elements")`` the program carries one extra state per
one-port element, ``activity:NAME``, whose rate is the absolute power |e·f| [W] on its bond; with
``activity="bonds"`` also one per bond that joins no one-port element (``activity:bond3``; a
one-port element's bond has the element's activity); with ``activity="energy"`` one per one-port
element, ``energy:NAME``, the signed power into it. They start at 0 and feed nothing back. Integrated inside the compiled loop with the model's own steps, the activities do not
depend on the output sampling (docs/activity.md).
"""

from __future__ import annotations

import sympy

from powerbond.graph import BondGraph

from .derive import CausalForm

ACTIVITY_PREFIX = "activity:"
ENERGY_PREFIX = "energy:"
#: What ``activity=`` may ask for: the one-port elements, the elements and every junction bond, or
#: ("energy") each one-port element's signed energy ∫ P_in dt, P_in the power into it (conventions §1).
LEVELS = ("elements", "bonds", "energy")


def activity_name(name: str) -> str:
    """The state name of the activity of element or bond ``name`` (``bond3``)."""
    return ACTIVITY_PREFIX + name


def energy_quadratures(graph: BondGraph, form: CausalForm) -> list[tuple[sympy.Symbol, sympy.Expr]]:
    """(``energy:NAME``, power into the element) for every one-port element: e·f when its bond
    points into it, −e·f when it leaves it (docs/conventions.md §1) [W]."""
    quadratures = []
    for name, element in graph.elements.items():
        if element.kind.is_one_port:
            bond = graph.one_port_bond(name)
            sign = 1 if bond.head == name else -1
            quadratures.append((sympy.Symbol(ENERGY_PREFIX + name, real=True),
                                sign * form.effort[bond.index] * form.flow[bond.index]))
    return quadratures


def activity_quadratures(graph: BondGraph, form: CausalForm, *, bonds: bool) -> list[tuple[sympy.Symbol, sympy.Expr]]:
    """(state symbol, |e·f|) for every one-port element, then (``bonds``) for every bond between
    junctions or two-ports."""
    quadratures = []
    for name, element in graph.elements.items():
        if element.kind.is_one_port:
            bond = graph.one_port_bond(name)
            quadratures.append((name, bond))
    if bonds:
        quadratures += [(f"bond{bond.index + 1}", bond) for bond in graph.bonds
                        if not any(graph.elements[end].kind.is_one_port for end in (bond.tail, bond.head))]
    return [(sympy.Symbol(activity_name(name), real=True),
             sympy.Abs(form.effort[bond.index] * form.flow[bond.index])) for name, bond in quadratures]
