"""Removing elements from a bond graph, with one precise meaning (docs/conventions.md §7).

* An I, C or R element bonded to a **1-junction** is removed with its bond: its effort is zero in
  the junction's effort sum. Bonded to a **0-junction**, likewise: its flow is zero in the flow sum.
  Bonded to anything else (a TF, GY, source or storage element), it becomes a zero effort source
  ``Se`` of the same name: its effort is zero.
* Then, until nothing changes: a junction left with no bond goes; a junction left with one bond
  becomes a zero source of its own name (a 1-junction imposes zero effort on that bond, a
  0-junction zero flow); a zero effort source on a 1-junction, or a zero flow source on a
  0-junction, goes with its bond; a zero source on a TF passes through it (zero effort or flow
  on the other side) and the TF goes, a GY swaps it (zero effort on one side is zero flow on the
  other); a junction with exactly two bonds, one in and one out, that no expression names, is
  replaced by one bond from the first neighbour to the second.

Removing a spring therefore means zero spring force (a free joint on a 1-junction), not infinite
stiffness; docs/activity.md says how that maps onto seed 000's wording.
"""

from __future__ import annotations

from powerbond.errors import ModelError, Problem
from powerbond.expr import Number
from powerbond.graph import BondGraph, Element, Kind


def referenced_elements(graph: BondGraph) -> set[str]:
    """Elements whose variables some law, signal or event names (``body.f``): they cannot go."""
    exprs = [expr for element in graph.elements.values() for expr in element.laws.values()]
    exprs += [s.expr for s in graph.signals.values()]
    for event in graph.events.values():
        exprs += [event.condition] + ([event.guard] if event.guard is not None else [])
        exprs += [expr for _, expr in event.assignments]
        exprs += [_Target(target) for target, _ in event.assignments]
    owners = set()
    for expr in exprs:
        for used in expr.names():
            owner = used.rpartition(".")[0]
            if owner in graph.elements:
                owners.add(owner)
    return owners


class _Target:
    """An event target (``mass.p``) seen as a name."""

    def __init__(self, name: str):
        self._name = name

    def names(self) -> frozenset[str]:
        return frozenset({self._name})


def remove_elements(graph: BondGraph, names, *, name: str | None = None) -> BondGraph:
    """A new graph: ``graph`` without the elements ``names`` (I, C or R), simplified (module docstring)."""
    names = list(names)
    problems = []
    for removed in names:
        element = graph.elements.get(removed)
        if element is None:
            problems.append(Problem("no such element", f"element '{removed}'"))
        elif element.kind not in (Kind.I, Kind.C, Kind.R):
            problems.append(Problem(f"only I, C and R elements are removed, not a {element.kind.value}",
                                    f"element '{removed}'"))
    named = referenced_elements(graph) & set(names)
    problems += [Problem("an expression uses its variables; it cannot be removed", f"element '{n}'") for n in sorted(named)]
    if problems:
        raise ModelError(problems, source=graph.name)
    elements = dict(graph.elements)
    bonds = [[bond.tail, bond.head] for bond in graph.bonds]
    for removed in names:
        (bond,) = [b for b in bonds if removed in b]
        neighbour = bond[0] if bond[1] == removed else bond[1]
        if elements[neighbour].kind.is_junction:
            bonds.remove(bond)
            del elements[removed]
        else:
            elements[removed] = Element(removed, Kind.SE, {"effort": Number(0.0)}, line=elements[removed].line)
    _simplify(elements, bonds, referenced_junctions(graph))
    reduced = BondGraph(name or graph.name, description=graph.description)
    for key, value in graph.parameters.items():
        reduced.parameter(key, value, line=graph.parameter_lines.get(key))
    for element in elements.values():
        reduced.add(element)
    for tail, head in bonds:
        reduced.connect(tail, head)
    reduced.tables.update(graph.tables)
    reduced.inputs.update(graph.inputs)
    reduced.signals.update(graph.signals)
    reduced.discrete.update(graph.discrete)
    reduced.events.update(graph.events)
    reduced.ports.update(graph.ports)
    return reduced


def referenced_junctions(graph: BondGraph) -> set[str]:
    return {name for name in referenced_elements(graph) if graph.elements[name].kind.is_junction}


def _zero(element: Element) -> str | None:
    """"effort" / "flow" for a zero effort / flow source, else None."""
    law = "effort" if element.kind is Kind.SE else "flow" if element.kind is Kind.SF else None
    if law is None:
        return None
    value = element.laws.get(law)
    return law if isinstance(value, Number) and value.value == 0.0 else None


def _simplify(elements: dict[str, Element], bonds: list[list[str]], keep: set[str]) -> None:
    changed = True
    while changed:
        changed = False
        for name in list(elements):
            if name not in elements:
                continue
            element = elements[name]
            mine = [b for b in bonds if name in b]
            if element.kind.is_junction:
                if not mine:
                    del elements[name]
                    changed = True
                elif len(mine) == 1 and name not in keep:
                    law = "effort" if element.kind is Kind.ONE else "flow"
                    kind = Kind.SE if law == "effort" else Kind.SF
                    elements[name] = Element(name, kind, {law: Number(0.0)}, line=element.line)
                    changed = True
                elif len(mine) == 2 and name not in keep:
                    into = [b for b in mine if b[1] == name]
                    out = [b for b in mine if b[0] == name]
                    if len(into) == 1 and len(out) == 1 and into[0][0] != out[0][1]:
                        bonds.remove(into[0])
                        bonds.remove(out[0])
                        bonds.append([into[0][0], out[0][1]])
                        del elements[name]
                        changed = True
                continue
            zero = _zero(element)
            if zero is None or len(mine) != 1:
                continue
            bond = mine[0]
            neighbour = bond[0] if bond[1] == name else bond[1]
            other = elements[neighbour]
            if (other.kind is Kind.ONE and zero == "effort") or (other.kind is Kind.ZERO and zero == "flow"):
                if neighbour in keep and len([b for b in bonds if neighbour in b]) <= 2:
                    continue
                bonds.remove(bond)
                del elements[name]
                changed = True
            elif other.kind.is_two_port and neighbour not in keep:
                (far,) = [b for b in bonds if neighbour in b and b is not bond]
                law = zero if other.kind.is_transformer else ("flow" if zero == "effort" else "effort")
                kind = Kind.SE if law == "effort" else Kind.SF
                bonds.remove(bond)
                del elements[name]
                elements[neighbour] = Element(neighbour, kind, {law: Number(0.0)}, line=other.line)
                far[far.index(neighbour)] = neighbour
                changed = True
