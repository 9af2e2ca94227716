"""Activity quadratures (seed 000 §2.3, MORA): A = ∫ |P| dt of every one-port element and bond.

With ``derive_equations(graph, activity=True)`` the program carries one extra state per one-port
element and per bond that joins no one-port element, ``activity:NAME`` (``activity:bond3`` for
bond 3), whose rate is the absolute power |e·f| [W] on that bond (a one-port element's bond has
the element's activity); they start at 0 and feed nothing back. Integrated inside the compiled loop with the model's own steps, the activities do not
depend on the output sampling (docs/activity.md).
"""

from __future__ import annotations

import sympy

from powerbond.graph import BondGraph

from .derive import CausalForm

ACTIVITY_PREFIX = "activity:"


def activity_name(name: str) -> str:
    """The state name of the activity of element or bond ``name`` (``bond3``)."""
    return ACTIVITY_PREFIX + name


def activity_quadratures(graph: BondGraph, form: CausalForm) -> list[tuple[sympy.Symbol, sympy.Expr]]:
    """(state symbol, |e·f|) for every one-port element, then for every bond between junctions or two-ports."""
    quadratures = []
    for name, element in graph.elements.items():
        if element.kind.is_one_port:
            bond = graph.one_port_bond(name)
            quadratures.append((name, bond))
    quadratures += [(f"bond{bond.index + 1}", bond) for bond in graph.bonds
                    if not any(graph.elements[end].kind.is_one_port for end in (bond.tail, bond.head))]
    return [(sympy.Symbol(activity_name(name), real=True),
             sympy.Abs(form.effort[bond.index] * form.flow[bond.index])) for name, bond in quadratures]
