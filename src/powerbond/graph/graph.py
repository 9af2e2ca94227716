"""The bond graph: named elements, bonds ``[tail, head]`` and the parameters their laws use.

A bond carries positive power from its tail to its head (docs/conventions.md §1). The graph knows
nothing of files or causality; :meth:`BondGraph.problems` returns every structural problem at once.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass, field

from powerbond.errors import ModelError, Problem
from powerbond.expr import Expr, check_calls

from .elements import LOCAL_NAMES, VARIABLES, Element, Kind, as_expr, is_friction, law_value_problems, warn_law_values
from .signals import Discrete, Event, Signal
from .tables import Table

#: A name: letters, digits and '_', not starting with a digit; the names a submodel instance brings
#: in are dotted (``front.spring``: docs/submodels.md), each part such a name.
NAME_PATTERN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
RESERVED = frozenset({"t", "pi", "e", "f", "p", "q"})
#: The energy domains a port may belong to; only ports of the same domain are joined.
DOMAINS = ("rotational", "translational", "hydraulic", "gas", "electrical", "thermal")


def is_reserved(name: str) -> bool:
    """``t pi e f p q``, or a dotted name ending in one (``front.e`` would read as a variable of ``front``)."""
    return name in RESERVED or name.rpartition(".")[2] in RESERVED


@dataclass(frozen=True)
class Port:
    """An external port of a submodel: the junction ``element`` that takes the one bond from outside."""

    element: str
    domain: str
    line: int | None = None


@dataclass(frozen=True)
class Bond:
    """Bond number ``index`` (0-based, in declaration order) from ``tail`` to ``head``."""

    index: int
    tail: str
    head: str
    line: int | None = None

    def other(self, name: str) -> str:
        return self.head if name == self.tail else self.tail

    def sign_at(self, name: str) -> int:
        """+1 where the bond points into ``name`` (its head), −1 where it leaves it."""
        return 1 if name == self.head else -1

    def __str__(self) -> str:
        return f"bond {self.index + 1} [{self.tail}, {self.head}]"


@dataclass
class BondGraph:
    """Elements by name (in order), bonds, and parameter definitions (expressions of each other)."""

    name: str = "model"
    elements: dict[str, Element] = field(default_factory=dict)
    bonds: list[Bond] = field(default_factory=list)
    parameters: dict[str, Expr] = field(default_factory=dict)
    parameter_lines: dict[str, int] = field(default_factory=dict)
    #: A parameter's declared unit and description (``{value: …, unit: kg, description: …}`` in a
    #: model file), where the model gives them: name → (unit, description).
    parameter_notes: dict[str, tuple[str, str]] = field(default_factory=dict)
    description: str = ""
    #: Tables called as functions in expressions: ``name(u)`` / ``name(u, w)``.
    tables: dict[str, Table] = field(default_factory=dict)
    #: Inputs: 1-D tables over time, used as plain names (``v_ref`` means its value at ``t``).
    inputs: dict[str, Table] = field(default_factory=dict)
    signals: dict[str, Signal] = field(default_factory=dict)
    discrete: dict[str, Discrete] = field(default_factory=dict)
    events: dict[str, Event] = field(default_factory=dict)
    #: Ports by name. A plain name (``top``) is a port of this graph, for a parent to connect when it
    #: is used as a submodel; ``front.top`` is a port of the instance ``front`` that
    #: :func:`powerbond.graph.resolve_ports` has not yet joined to its bond (docs/submodels.md).
    ports: dict[str, Port] = field(default_factory=dict)
    _index: dict[str, list[Bond]] = field(default_factory=dict, init=False, repr=False, compare=False)
    _index_size: int = field(default=-1, init=False, repr=False, compare=False)
    _warned: set = field(default_factory=set, init=False, repr=False, compare=False)

    # -- building -----------------------------------------------------------------------
    @classmethod
    def from_parts(cls, name: str, elements, bonds, *, parameters=None) -> "BondGraph":
        """A graph from its elements, ``(tail, head)`` bonds and ``{name: value}`` parameters."""
        graph = cls(name)
        for key, value in (parameters or {}).items():
            graph.parameter(key, value)
        for element in elements:
            graph.add(element)
        for tail, head in bonds:
            graph.connect(tail, head)
        return graph

    def add(self, element: Element) -> Element:
        if element.name in self.elements:
            raise ModelError(Problem("declared twice", f"element '{element.name}'", element.line))
        self.elements[element.name] = element
        return element

    def connect(self, tail: str, head: str, *, line: int | None = None) -> Bond:
        bond = Bond(len(self.bonds), str(tail), str(head), line)
        self.bonds.append(bond)
        return bond

    def parameter(self, name: str, value, *, line: int | None = None, unit: str = "", description: str = "") -> None:
        self.parameters[name] = as_expr(value)
        if line is not None:
            self.parameter_lines[name] = line
        if unit or description:
            self.parameter_notes[name] = (unit, description)

    def add_table(self, table: Table) -> Table:
        self.tables[table.name] = table
        return table

    def add_input(self, table: Table) -> Table:
        """An input: a 1-D table over time ``t`` [s], used by its name."""
        self.inputs[table.name] = table
        return table

    def add_signal(self, signal: Signal) -> Signal:
        self.signals[signal.name] = signal
        return signal

    def add_discrete(self, variable: Discrete) -> Discrete:
        self.discrete[variable.name] = variable
        return variable

    def add_event(self, event: Event) -> Event:
        self.events[event.name] = event
        return event

    def add_port(self, name: str, element: str, domain: str, *, line: int | None = None) -> Port:
        """Port ``name`` at the junction ``element``, of ``domain`` (one of :data:`DOMAINS`)."""
        if name in self.ports:
            raise ModelError(Problem("declared twice", f"port '{name}'", line))
        port = self.ports[name] = Port(str(element), str(domain), line)
        return port

    def table_arities(self) -> dict[str, int]:
        """Each table's name and its number of arguments (for :func:`powerbond.expr.check_calls`)."""
        return {name: table.dims for name, table in self.tables.items()}

    def state_targets(self) -> set[str]:
        """Names an event may assign: discrete variables, signal states, ``NAME.p`` / ``NAME.q``."""
        targets = set(self.discrete) | {name for name, s in self.signals.items() if s.state}
        targets |= {f"{n}.{'p' if e.kind is Kind.I else 'q'}" for n, e in self.elements.items() if e.kind.is_storage}
        return targets

    # -- queries ------------------------------------------------------------------------
    def bonds_of(self, name: str) -> list[Bond]:
        """The bonds at ``name``, in bond order (an index by element, rebuilt when bonds change)."""
        if self._index_size != len(self.bonds):
            index: dict[str, list[Bond]] = {}
            for bond in self.bonds:
                index.setdefault(bond.tail, []).append(bond)
                if bond.head != bond.tail:
                    index.setdefault(bond.head, []).append(bond)
            self._index, self._index_size = index, len(self.bonds)
        return list(self._index.get(name, ()))

    def one_port_bond(self, name: str) -> Bond:
        (bond,) = self.bonds_of(name)
        return bond

    def two_port_bonds(self, name: str) -> tuple[Bond, Bond]:
        """The (in, out) bonds of a TF or GY: "in" ends at it, "out" leaves it."""
        bonds = self.bonds_of(name)
        incoming = [bond for bond in bonds if bond.head == name]
        outgoing = [bond for bond in bonds if bond.tail == name]
        return incoming[0], outgoing[0]

    # -- validation ---------------------------------------------------------------------
    def problems(self) -> list[Problem]:
        """Every structural and naming problem: names, dangling bonds, port counts, law names."""
        found: list[Problem] = []
        for name, element in self.elements.items():
            where = f"element '{name}'"
            if not NAME_PATTERN.match(name):
                found.append(Problem("a name is letters, digits and '_', not starting with a digit", where, element.line))
            if is_reserved(name) or name in self.parameters:
                found.append(Problem(f"the name '{name}' is reserved or also a parameter", where, element.line))
            found += [Problem(message, where, element.line) for message in element.problems()]
        for name, line in ((n, self.parameter_lines.get(n)) for n in self.parameters):
            if not NAME_PATTERN.match(name) or is_reserved(name):
                found.append(Problem("not a valid parameter name (t, pi, e, f, p, q are reserved)", f"parameter '{name}'", line))
        found += self._bond_problems()
        found += self._port_problems()
        found += self._external_port_problems()
        found += self._name_problems()
        found += self._namespace_problems()
        found += self._signal_problems()
        return found

    def check(self) -> None:
        """Raise :class:`ModelError` with every problem, if there is any; warn of ranged laws out of
        range at the initial point (:meth:`check_values` with the parameters' own values)."""
        problems = self.problems() or self.value_problems()
        if problems:
            raise ModelError(problems, source=self.name)
        self.check_values()

    def value_problems(self, values: dict[str, float] | None = None) -> list[Problem]:
        """Constant laws not finite or out of range (``elements.LAW_RANGES``) with the parameter ``values``
        (default: their definitions; no problems when those cannot be evaluated)."""
        return law_value_problems(self, values)

    def check_values(self, values: dict[str, float] | None = None) -> None:
        """:class:`ModelError` for :meth:`value_problems`; a warning, once each, for a ranged law out of
        range at the initial point. Call it with the values a run uses (after ``--set``)."""
        if problems := self.value_problems(values):
            raise ModelError(problems, source=self.name)
        warn_law_values(self, values, warned=self._warned)

    def _bond_problems(self) -> list[Problem]:
        found = []
        for bond in self.bonds:
            for end in (bond.tail, bond.head):
                if end in self.ports and "." in end:
                    found.append(Problem(f"'{end}' is a port of a submodel instance: resolve_ports(graph) joins it",
                                         str(bond), bond.line))
                elif end not in self.elements:
                    found.append(Problem(f"'{end}' is not an element", str(bond), bond.line))
            if bond.tail == bond.head:
                found.append(Problem("a bond cannot join an element to itself", str(bond), bond.line))
        return found

    def _port_problems(self) -> list[Problem]:
        found = []
        # the graph's own ports each stand for the one bond a parent will connect (docs/submodels.md)
        outside = Counter(port.element for key, port in self.ports.items() if "." not in key)
        for name, element in self.elements.items():
            bonds = [b for b in self.bonds_of(name) if b.tail in self.elements and b.head in self.elements]
            where = f"element '{name}' ({element.kind.value})"
            if element.kind.is_one_port and len(bonds) != 1:
                found.append(Problem(f"a one-port element needs exactly one bond, it has {len(bonds)}", where, element.line))
            elif element.kind.is_two_port:
                ins = sum(1 for b in bonds if b.head == name)
                outs = sum(1 for b in bonds if b.tail == name)
                if (ins, outs) != (1, 1):
                    found.append(Problem(
                        f"a TF or GY needs exactly one bond ending at it and one leaving it, it has {ins} in and {outs} out",
                        where, element.line))
            elif element.kind.is_junction and len(bonds) + outside[name] < 2:
                ports = f" and {outside[name]} port" if outside[name] else ""
                found.append(Problem(f"a junction needs at least two bonds, it has {len(bonds)}{ports}", where,
                                     element.line))
        return found

    def _external_port_problems(self) -> list[Problem]:
        """This graph's ports: plain names, of a known domain, each at a junction; ``front.top`` not left open."""
        found = []
        for name, port in self.ports.items():
            where = f"port '{name}'"
            if "." in name:
                found.append(Problem(f"the port of submodel instance '{name.rpartition('.')[0]}' is not joined to "
                                     "a bond: call resolve_ports(graph)", where, port.line))
                continue
            if not NAME_PATTERN.match(name) or is_reserved(name):
                found.append(Problem("not a valid port name (letters, digits, '_'; t, pi, e, f, p, q are reserved)",
                                     where, port.line))
            if port.domain not in DOMAINS:
                found.append(Problem(f"unknown domain '{port.domain}' (domains: {', '.join(DOMAINS)})", where,
                                     port.line))
            element = self.elements.get(port.element)
            if element is None:
                found.append(Problem(f"'{port.element}' is not an element", where, port.line))
            elif not element.kind.is_junction:
                found.append(Problem(f"a port is a 0- or 1-junction, '{port.element}' is an element of type "
                                     f"{element.kind.value}",
                                     where, port.line))
            if name in self.elements:
                found.append(Problem(f"the name is also an element's: in a model that uses this one, "
                                     f"'INSTANCE.{name}' must mean the port", where, port.line))
        return found

    def _name_problems(self) -> list[Problem]:
        """Names used in laws and parameters must be parameters, ``t``, own variables or ``NAME.var``."""
        found = []
        for name, expr in self.parameters.items():
            for used in sorted(expr.names()):
                if used in self.parameters:
                    continue
                if used == "t" or "." in used:
                    found.append(Problem(f"a parameter cannot depend on '{used}'", f"parameter '{name}'",
                                         self.parameter_lines.get(name)))
                elif used not in self.parameters:
                    found.append(Problem(f"unknown name '{used}'", f"parameter '{name}'", self.parameter_lines.get(name)))
        arities = self.table_arities()
        for element in self.elements.values():
            local = LOCAL_NAMES.get(element.kind, frozenset())
            for law_name, expr in element.laws.items():
                where = f"element '{element.name}', {law_name}"
                found += [Problem(message, where, element.line) for message in check_calls(expr, arities)]
                constant = law_name in ("p0", "q0")
                for used in sorted(expr.names()):
                    problem = self._name_problem(used, local=frozenset() if constant else local, constant=constant)
                    if problem:
                        found.append(Problem(problem, where, element.line))
        return found

    def _namespace_problems(self) -> list[Problem]:
        """Tables, inputs, signals and discrete variables: valid names, each used once in the model."""
        found = []
        owners: dict[str, str] = {**{n: "parameter" for n in self.parameters}, **{n: "element" for n in self.elements}}
        for what, items in (("table", self.tables), ("input", self.inputs), ("signal", self.signals),
                            ("discrete variable", self.discrete)):
            for name, item in items.items():
                where = f"{what} '{name}'"
                if not NAME_PATTERN.match(name) or is_reserved(name):
                    found.append(Problem("not a valid name (letters, digits, '_'; t, pi, e, f, p, q are reserved)",
                                         where, item.line))
                elif name in owners:
                    found.append(Problem(f"the name is also a {owners[name]}'s", where, item.line))
                owners.setdefault(name, what)
        for name, table in {**self.tables, **self.inputs}.items():
            what = "input" if name in self.inputs else "table"
            found += [Problem(message, f"{what} '{name}'" + (f" ({table.source})" if table.source else ""), table.line)
                      for message in table.problems()]
        for name, table in self.inputs.items():
            if table.dims != 1:
                found.append(Problem("an input is one column over time", f"input '{name}'", table.line))
        return found

    def _signal_problems(self) -> list[Problem]:
        """Names and calls in signals, discrete initial values and events; event targets."""
        found = []
        arities = self.table_arities()

        def check(expr, where, line, *, constant=False):
            found.extend(Problem(message, where, line) for message in check_calls(expr, arities))
            for used in sorted(expr.names()):
                problem = self._name_problem(used, local=frozenset(), constant=constant)
                if problem:
                    found.append(Problem(problem, where, line))

        for name, sig in self.signals.items():
            check(sig.expr, f"signal '{name}'" + (", der" if sig.state else ""), sig.line)
            if sig.initial is not None:
                check(sig.initial, f"signal '{name}', initial", sig.line, constant=True)
        for name, variable in self.discrete.items():
            check(variable.initial, f"discrete variable '{name}'", variable.line, constant=True)
            if variable.mean is not None:
                check(variable.mean, f"discrete variable '{name}', mean", variable.line)
        targets = self.state_targets()
        for name, event in self.events.items():
            where = f"event '{name}'"
            found += [Problem(message, where, event.line) for message in event.problems()]
            check(event.condition, f"{where}, when", event.line)
            if event.guard is not None:
                check(event.guard, f"{where}, if", event.line)
            for target, expr in event.assignments:
                if target not in targets:
                    shown = ", ".join(sorted(targets)) or "none: declare a discrete variable"
                    found.append(Problem(f"'{target}' cannot be assigned (discrete variables and states: {shown})",
                                         f"{where}, do", event.line))
                check(expr, f"{where}, do {target}", event.line)
        return found

    def _name_problem(self, used: str, *, local: frozenset[str], constant: bool) -> str | None:
        if used in self.parameters or used in local:
            return None
        if used in self.signals or used in self.discrete or used in self.inputs:
            return f"an initial value or constant cannot depend on '{used}'" if constant else None
        if used == "t":
            return "an initial state cannot depend on t" if constant else None
        if "." in used:
            if constant:
                return f"an initial state cannot depend on '{used}'"
            owner, _, variable = used.rpartition(".")
            if owner not in self.elements:
                return f"'{owner}' in '{used}' is not an element"
            kind = self.elements[owner].kind
            allowed = VARIABLES[kind] | ({"stuck", "hold", "direction"} if is_friction(self.elements[owner]) else set())
            if variable not in allowed:
                shown = ", ".join(f"{owner}.{v}" for v in sorted(allowed)) or "none"
                return f"'{used}' is not a variable of a {kind.value} (available: {shown})"
            return None
        return f"unknown name '{used}'"

    # -- identity -----------------------------------------------------------------------
    def canonical(self) -> dict:
        """A plain description of the structure and laws (parameter values excluded), for hashing."""
        return {
            "elements": [[e.name, e.kind.value, sorted((k, str(v)) for k, v in e.laws.items())] for e in self.elements.values()],
            "bonds": [[b.tail, b.head] for b in self.bonds],
            "parameters": list(self.parameters),
            "tables": [[name, table.dims] for name, table in self.tables.items()],
            "inputs": list(self.inputs),
            "signals": [[s.name, str(s.expr), s.state] for s in self.signals.values()],
            "discrete": list(self.discrete),
            "events": [[e.name, str(e.condition), e.direction, str(e.guard), [[k, str(v)] for k, v in e.assignments]]
                       for e in self.events.values()],
        }


__all__ = ["Bond", "BondGraph", "DOMAINS", "Kind", "Port"]
