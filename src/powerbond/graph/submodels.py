"""Submodels ("capsules"): a bond graph with named, typed ports, instantiated in a parent under a prefix.

:func:`instantiate` copies a submodel into a parent with every name prefixed by the instance name
(``spring`` → ``front.spring``, ``spring.e`` → ``front.spring.e``, parameter ``k`` → ``front.k``,
table calls ``map(u)`` → ``front.map(u)``), its parameters optionally redefined by expressions of
the parent's names, and records the instance's ports in ``parent.ports`` as ``front.top``. Bonds
of the parent name a port as an end (``parent.connect("body_j", "front.top")``, port to port
``parent.connect("front.bottom", "wheel.top")``); :func:`resolve_ports` then joins each such bond to
the port's junction and checks that every instance port has exactly one bond and that joined ports
share a domain. A submodel with instances of its own is flattened the same way, so names nest:
``front.wheel.tyre``.

Pure graph layer: no files (docs/submodels.md describes the model-file sections built on this).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Mapping

from powerbond.errors import ModelError, Problem
from powerbond.expr import Expr, substitute_names
from powerbond.expr.nodes import name_problem

from .elements import Element, as_expr
from .graph import DOMAINS, NAME_PATTERN, RESERVED, Bond, BondGraph, Port, is_reserved
from .signals import Discrete, Event, Signal
from .tables import Table

__all__ = ["DOMAINS", "MAX_MODEL_SIZE", "Port", "instantiate", "model_size", "resolve_ports"]

#: The most entries a model may have once its submodels are flattened: elements, bonds,
#: parameters, signals, tables, inputs, discrete variables, events and ports together. Far above
#: any vehicle (a few thousand); it stops a file that instantiates its submodels exponentially
#: often (each of 25 files holding two instances of the next is 2**24 copies) before it runs out
#: of memory. docs/errors.md.
MAX_MODEL_SIZE = 100_000


def model_size(graph: BondGraph) -> int:
    """The entries of ``graph`` that :data:`MAX_MODEL_SIZE` counts."""
    return (len(graph.elements) + len(graph.bonds) + len(graph.parameters) + len(graph.signals) + len(graph.tables)
            + len(graph.inputs) + len(graph.discrete) + len(graph.events) + len(graph.ports))


def instantiate(parent: BondGraph, name: str, submodel: BondGraph, *,
                parameters: Mapping[str, Expr | str | float] | None = None,
                signals: Mapping[str, Expr | str | float] | None = None,
                tables: Mapping[str, Table] | None = None,
                line: int | None = None) -> dict[str, Port]:
    """Add ``submodel`` to ``parent`` as the instance ``name``; its ports, as ``parent.ports`` now holds them.

    ``parameters`` redefines parameters of the submodel by name, each value an expression of the
    *parent's* names (``{"k": "k_f", "c": 1500}``). ``signals`` redefines signals of the submodel
    (named expressions, not states) the same way, with any expression of the parent's names: its
    signal inputs (``{"crank": "crank", "manifold": "map - p_atm"}``). ``tables`` gives tables of
    the submodel other data (:class:`~powerbond.graph.Table` s with the same number of axes, any
    number of points: a gearbox's ratios and shift schedule). ``line`` (the instance's line in the parent's
    file) goes with the problems raised here and with the redefined parameters. The submodel must
    be valid on its own (its own ports may lack their outside bond) and is not changed.

    Raises :class:`~powerbond.errors.ModelError` for a bad instance name, a name that is already
    taken in ``parent``, an unknown parameter or signal (or a signal that is a state), or a submodel
    with problems of its own.
    """
    where = f"submodel '{name}'"
    problem = _instance_name_problem(name)
    if problem:
        raise ModelError(Problem(problem, where, line))
    size = model_size(parent) + model_size(submodel)
    if size > MAX_MODEL_SIZE:
        raise ModelError(Problem(f"the model would have {size} entries (elements, bonds, parameters, …) with this "
                                 f"instance of {submodel.name}, over the limit of {MAX_MODEL_SIZE}", where, line))
    overrides = dict(parameters or {})
    unknown = [key for key in overrides if key not in submodel.parameters]
    if unknown:
        known = ", ".join(submodel.parameters) or "none"
        raise ModelError([Problem(f"'{key}' is not a parameter of {submodel.name} (its parameters: {known})",
                                  where, line) for key in unknown])
    inputs = dict(signals or {})
    bad = [Problem(f"'{key}' is not a signal of {submodel.name} (its signals: "
                   f"{', '.join(k for k, s in submodel.signals.items() if not s.state) or 'none'})"
                   if key not in submodel.signals else
                   f"signal '{key}' of {submodel.name} is a state (der:): only named expressions can be given",
                   where, line)
           for key in inputs if key not in submodel.signals or submodel.signals[key].state]
    if bad:
        raise ModelError(bad)
    replaced = dict(tables or {})
    bad = [Problem(f"'{key}' is not a table of {submodel.name} (its tables: {', '.join(submodel.tables) or 'none'})"
                   if key not in submodel.tables else
                   f"table '{key}' has {table.dims} axes; {submodel.name}'s has {submodel.tables[key].dims}",
                   where, line)
           for key, table in replaced.items()
           if key not in submodel.tables or table.dims != submodel.tables[key].dims]
    bad += [Problem(f"table '{key}': {message}", where, table.line or line)
            for key, table in replaced.items() for message in table.problems()]
    if bad:
        raise ModelError(bad)
    found = submodel.problems()
    if found:
        raise ModelError([Problem(f"in {submodel.name}: {p}", where, line) for p in found])
    clash = _clashes(parent, name, submodel)
    if clash:
        shown = ", ".join(clash[:6]) + (", …" if len(clash) > 6 else "")
        raise ModelError(Problem(f"the instance's names are already taken in {parent.name}: {shown}", where, line))
    try:
        values = {key: as_expr(value) for key, value in overrides.items()}
        given = {key: as_expr(value) for key, value in inputs.items()}
    except (TypeError, ValueError) as error:
        raise ModelError(Problem(f"a parameter or signal value: {error}", where, line)) from None
    _copy(parent, name, submodel, values, given, replaced, line)
    return {key: port for key, port in parent.ports.items() if key.startswith(name + ".")}


def resolve_ports(graph: BondGraph) -> None:
    """Join the bonds that name an instance port (``front.top``) to that port's junction.

    Every instance port of ``graph`` must be the end of exactly one bond, or be named by one of
    ``graph``'s own ports (which exports it to a parent); the two ports of a port-to-port bond must
    have the same domain. The bonds keep their numbers and lines; the instance ports are then
    removed from ``graph.ports``. Raises :class:`~powerbond.errors.ModelError` with every problem.
    """
    pending = {key: port for key, port in graph.ports.items() if "." in key}
    if not pending:
        return
    instances: dict[str, list[str]] = {}
    for key in pending:
        instance, _, port = key.rpartition(".")
        instances.setdefault(instance, []).append(port)
    found: list[Problem] = []
    uses: dict[str, list[str]] = {key: [] for key in pending}
    bonds = []
    for bond in graph.bonds:
        ends = []
        for end in (bond.tail, bond.head):
            if end in pending:
                uses[end].append(str(bond))
                ends.append(pending[end].element)
                continue
            instance, _, port = end.rpartition(".")
            if end not in graph.elements and instance in instances:
                shown = ", ".join(sorted(instances[instance]))
                found.append(Problem(f"'{port}' is not a port of submodel instance '{instance}' (its ports: {shown})",
                                     str(bond), bond.line))
            ends.append(end)
        if bond.tail in pending and bond.head in pending:
            _domains(found, bond.tail, pending[bond.tail], bond.head, pending[bond.head], str(bond), bond.line)
        bonds.append(Bond(bond.index, ends[0], ends[1], bond.line))
    exported = {}
    for key, port in graph.ports.items():
        if "." not in key and port.element in pending:
            inner = pending[port.element]
            uses[port.element].append(f"port '{key}'")
            _domains(found, key, port, port.element, inner, f"port '{key}'", port.line)
            exported[key] = replace(port, element=inner.element)
    for key, used in uses.items():
        instance = key.rpartition(".")[0]
        where = f"port '{key}' ({pending[key].domain})"
        if not used:
            found.append(Problem(f"is not connected: a port of submodel instance '{instance}' takes exactly one "
                                 "bond", where, pending[key].line))
        elif len(used) > 1:
            found.append(Problem(f"is connected {len(used)} times ({', '.join(used)}): a port takes exactly one "
                                 "bond", where, _first_line(graph, key, pending[key].line)))
    graph.bonds[:] = bonds
    graph._index_size = -1  # the bonds changed in place: rebuild the element → bonds index
    for key in pending:
        del graph.ports[key]
    graph.ports.update(exported)
    if found:
        raise ModelError(found, source=graph.name)


# -- flattening ----------------------------------------------------------------------------------

def _instance_name_problem(name: str) -> str | None:
    if not isinstance(name, str) or not NAME_PATTERN.match(name) or "." in name or is_reserved(name):
        return "an instance name is letters, digits and '_', not starting with a digit (t, pi, e, f, p, q are reserved)"
    return name_problem(name)


def _own_names(graph: BondGraph) -> set[str]:
    return (set(graph.elements) | set(graph.parameters) | set(graph.tables) | set(graph.inputs) | set(graph.signals)
            | set(graph.discrete) | set(graph.events) | set(graph.ports))


def _clashes(parent: BondGraph, name: str, submodel: BondGraph) -> list[str]:
    """Names the instance would bring that ``parent`` already has (the instance name itself included)."""
    taken = _own_names(parent)
    wanted = {f"{name}.{own}" for own in _own_names(submodel)}
    clash = sorted(wanted & taken)
    if name in taken:
        clash.insert(0, name)
    elif not clash and any(existing.startswith(name + ".") for existing in taken):
        clash.insert(0, f"{name} (an instance of that name)")
    return clash


def _copy(parent: BondGraph, prefix: str, sub: BondGraph, overrides: dict[str, Expr], inputs: dict[str, Expr],
          tables: dict[str, Table], line: int | None) -> None:
    def named(own: str) -> str:
        return f"{prefix}.{own}"

    def rename(expr: Expr) -> Expr:
        mapping = {used: named(used) for used in expr.names() if used not in RESERVED}  # t, own e f p q stay
        calls = {func: named(func) for func in expr.calls() if func in sub.tables}
        return substitute_names(expr, mapping, calls=calls)

    for own, expr in sub.parameters.items():
        unit, description = sub.parameter_notes.get(own, ("", ""))
        if own in overrides:
            parent.parameter(named(own), overrides[own], line=line, unit=unit, description=description)
        else:
            parent.parameter(named(own), rename(expr), line=sub.parameter_lines.get(own), unit=unit,
                             description=description)
    for table in sub.tables.values():
        given = tables.get(table.name)
        parent.add_table(replace(given or table, name=named(table.name), line=(given.line or line) if given else table.line))
    for table in sub.inputs.values():
        parent.add_input(replace(table, name=named(table.name)))
    for signal in sub.signals.values():
        if signal.name in inputs:
            parent.add_signal(Signal(named(signal.name), inputs[signal.name], line=line))
            continue
        parent.add_signal(Signal(named(signal.name), rename(signal.expr), signal.state,
                                 None if signal.initial is None else rename(signal.initial), signal.line))
    for variable in sub.discrete.values():
        parent.add_discrete(Discrete(named(variable.name), rename(variable.initial), variable.line,
                                     None if variable.mean is None else rename(variable.mean)))
    for element in sub.elements.values():
        parent.add(Element(named(element.name), element.kind,
                           {law: rename(expr) for law, expr in element.laws.items()}, element.line))
    for bond in sub.bonds:
        parent.connect(named(bond.tail), named(bond.head), line=bond.line)
    for event in sub.events.values():
        parent.add_event(Event(named(event.name), rename(event.condition),
                               tuple((named(target), rename(expr)) for target, expr in event.assignments),
                               event.direction, None if event.guard is None else rename(event.guard), event.line))
    for own, port in sub.ports.items():
        parent.ports[named(own)] = Port(named(port.element), port.domain, line)


def _domains(found: list[Problem], a: str, port_a: Port, b: str, port_b: Port, where: str, line: int | None) -> None:
    if port_a.domain != port_b.domain:
        found.append(Problem(f"joins port '{a}' ({port_a.domain}) to port '{b}' ({port_b.domain}): a bond joins "
                             "ports of the same domain", where, line))


def _first_line(graph: BondGraph, key: str, default: int | None) -> int | None:
    lines = [b.line for b in graph.bonds if key in (b.tail, b.head) and b.line is not None]
    return lines[1] if len(lines) > 1 else default
