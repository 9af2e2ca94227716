"""Sequential causality assignment (SCAP), docs/conventions.md §3.

Each bond gets the name of the element that sets its effort (the other end sets its flow; the
causal stroke sits at the end that receives the effort). The order is: sources (required
causality), storage elements with integral preference, resistors, then arbitrary choices on the
bonds that are still free. Each choice is propagated through junctions, TF and GY:

* 0-junction: exactly one bond brings the effort in; the junction sets it on all the others;
* 1-junction: exactly one bond brings the flow in (the junction sets that bond's effort);
* TF: the effort is set by the TF on exactly one of its two bonds; GY: on both or on neither.

A storage element whose integral causality would conflict takes derivative causality (it is then
dependent); two sources that impose the same junction variable are an error naming both.
"""

from __future__ import annotations

from dataclasses import dataclass

from powerbond.errors import ModelError, Problem
from powerbond.graph import Bond, BondGraph, Kind, is_friction


@dataclass(frozen=True)
class Causality:
    """The assignment: ``effort_from[bond.index]`` is the element that sets the bond's effort."""

    effort_from: dict[int, str]
    element_causality: dict[str, str]
    dependent: tuple[str, ...]
    arbitrary: tuple[int, ...]

    def sets_effort(self, bond: Bond, name: str) -> bool:
        return self.effort_from[bond.index] == name


class IncompleteCausality(ModelError):
    """No causality completes the graph after the storage choices: some storage may need to be dependent."""


class _Conflict(Exception):
    def __init__(self, node: str, origins: tuple[str, ...]):
        super().__init__(node)
        self.node = node
        self.origins = origins


class _Assignment:
    """The partial assignment and its propagation (each assignment remembers its origin element)."""

    def __init__(self, graph: BondGraph):
        self.graph = graph
        self.effort_from: dict[int, str | None] = {bond.index: None for bond in graph.bonds}
        self.origin: dict[int, str] = {}
        self._bonds = {name: graph.bonds_of(name) for name in graph.elements}

    def snapshot(self):
        return dict(self.effort_from), dict(self.origin)

    def restore(self, saved) -> None:
        self.effort_from, self.origin = dict(saved[0]), dict(saved[1])

    def set(self, bond: Bond, setter: str, origin: str) -> None:
        self._set(bond, setter, origin)
        self._propagate([bond.tail, bond.head])

    def _set(self, bond: Bond, setter: str, origin: str) -> bool:
        current = self.effort_from[bond.index]
        if current is None:
            self.effort_from[bond.index] = setter
            self.origin[bond.index] = origin
            return True
        if current != setter:
            raise _Conflict(self._junction_near(bond), (self.origin[bond.index], origin))
        return False

    def _junction_near(self, bond: Bond) -> str:
        for end in (bond.head, bond.tail):
            if self.graph.elements[end].kind.is_junction:
                return end
        return bond.head

    def _propagate(self, queue: list[str]) -> None:
        while queue:
            node = queue.pop()
            kind = self.graph.elements[node].kind
            if kind.is_junction:
                changed = self._junction(node, kind)
            elif kind.is_two_port:
                changed = self._two_port(node, kind)
            else:
                changed = []
            for bond in changed:
                queue.extend((bond.tail, bond.head))

    def _junction(self, node: str, kind: Kind) -> list[Bond]:
        bonds = self._bonds[node]
        # the "strong" bond: effort in at a 0-junction, flow in (effort set by the junction) at a 1-junction
        if kind is Kind.ZERO:
            strong = [b for b in bonds if self.effort_from[b.index] not in (None, node)]
            weak_setter, strong_setter = (lambda b: node), (lambda b: b.other(node))
        else:
            strong = [b for b in bonds if self.effort_from[b.index] == node]
            weak_setter, strong_setter = (lambda b: b.other(node)), (lambda b: node)
        free = [b for b in bonds if self.effort_from[b.index] is None]
        if len(strong) > 1:
            raise _Conflict(node, tuple(self.origin[b.index] for b in strong))
        changed = []
        if len(strong) == 1:
            origin = self.origin[strong[0].index]
            for bond in free:
                self._set(bond, weak_setter(bond), origin)
                changed.append(bond)
        elif len(free) == 1:
            bond = free[0]
            origin = next((self.origin[b.index] for b in bonds if b.index in self.origin), node)
            self._set(bond, strong_setter(bond), origin)
            changed.append(bond)
        elif not free:
            raise _Conflict(node, tuple(sorted({self.origin[b.index] for b in bonds})))
        return changed

    def _two_port(self, node: str, kind: Kind) -> list[Bond]:
        first, second = self.graph.two_port_bonds(node)
        known = [b for b in (first, second) if self.effort_from[b.index] is not None]
        if len(known) != 1:
            if len(known) == 2:
                by_node = [self.effort_from[b.index] == node for b in (first, second)]
                consistent = (by_node[0] != by_node[1]) if kind.is_transformer else (by_node[0] == by_node[1])
                if not consistent:
                    raise _Conflict(node, (self.origin[first.index], self.origin[second.index]))
            return []
        done = known[0]
        todo = second if done is first else first
        sets_done = self.effort_from[done.index] == node
        # TF passes effort through (sets it on exactly one side); GY sets it on both or neither
        sets_todo = (not sets_done) if kind.is_transformer else sets_done
        self._set(todo, node if sets_todo else todo.other(node), self.origin[done.index])
        return [todo]


def _conflict_error(graph: BondGraph, conflict: _Conflict) -> ModelError:
    node = graph.elements.get(conflict.node)
    origins = sorted(set(conflict.origins))
    kind = node.kind if node else None
    what = {Kind.ZERO: "its effort", Kind.ONE: "its flow"}.get(kind, "a bond variable")
    label = f"{kind.value}-junction" if kind and kind.is_junction else (kind.value if kind else "element")
    names = " and ".join(f"'{name}'" for name in origins)
    message = (f"causal conflict: {what} is imposed by both {names}" if len(origins) > 1
               else f"causal conflict: no element can set {what} (imposed from {names})")
    return ModelError(Problem(message, f"{label} '{conflict.node}'", node.line if node else None), source=graph.name)


def assign_causality(graph: BondGraph, *, flipped: frozenset[str] = frozenset(),
                     lookahead: bool = False) -> Causality:
    """Assign causality to every bond (sources → storage, integral preferred → resistors → arbitrary).

    Elements named in ``flipped`` prefer the other causality: derivative for a storage element,
    flow out instead of effort out for a resistor (used when the preferred choices leave a singular
    junction structure, docs/conventions.md §3.1).
    With ``lookahead`` every free choice is kept only if the rest of the graph can still be
    completed (slower; used when the plain order paints itself into a corner).
    """
    state = _Assignment(graph)
    try:
        for name, element in graph.elements.items():
            if element.kind.is_source or is_friction(element):  # friction: effort out, like a source
                bond = graph.one_port_bond(name)
                setter = bond.other(name) if element.kind.is_flow_source else name
                state.set(bond, setter, name)
    except _Conflict as conflict:
        raise _conflict_error(graph, conflict) from None
    arbitrary = _complete(state, _decisions(graph, flipped), lookahead=lookahead)
    effort_from = {index: setter for index, setter in state.effort_from.items()}
    _check_complete(graph, effort_from)
    element_causality, dependent = _describe(graph, effort_from)
    return Causality(effort_from, element_causality, tuple(dependent), tuple(arbitrary))


def _decisions(graph: BondGraph, flipped: frozenset[str]) -> list[tuple[Bond, tuple[str, str], str | None]]:
    """The free choices in SCAP order: (bond, setters to try in order, the element deciding or None)."""
    storage, resistors = [], []
    for name, element in graph.elements.items():
        if element.kind.is_storage:
            bond = graph.one_port_bond(name)
            integral = bond.other(name) if element.kind is Kind.I else name
            dependent = name if element.kind is Kind.I else bond.other(name)
            storage.append((bond, (dependent, integral) if name in flipped else (integral, dependent), name))
        elif element.kind is Kind.R and not is_friction(element):
            bond = graph.one_port_bond(name)
            effort_out, flow_out = name, bond.other(name)
            preferred = (flow_out, effort_out) if "flow" in element.laws else (effort_out, flow_out)
            resistors.append((bond, preferred[::-1] if name in flipped else preferred, name))
    return storage + resistors + [(bond, (bond.tail, bond.head), None) for bond in graph.bonds]


def _complete(state: _Assignment, decisions, *, lookahead: bool) -> list[int]:
    """Take the decisions still open, each propagated; return the bonds decided arbitrarily.

    Plain: each decision takes its first option that does not conflict (SCAP). With ``lookahead``:
    a depth-first search that backtracks over the later decisions before giving up an earlier
    one, so the first complete assignment in preference order is found (integral causality for
    the earliest storage elements, then the resistors' preferences).
    """
    if lookahead:
        found = _search(state, decisions)
        if found is None:
            raise IncompleteCausality(Problem("causal conflict: no causality completes this graph", "causality"),
                                      source=state.graph.name)
        return found
    arbitrary = []
    for bond, setters, owner in decisions:
        if state.effort_from[bond.index] is not None:
            continue
        for setter in setters:
            saved = state.snapshot()
            try:
                state.set(bond, setter, owner or setter)
                break
            except _Conflict:
                state.restore(saved)
        else:
            element = state.graph.elements.get(owner) if owner else None
            where = f"element '{owner}'" if owner else str(bond)
            raise IncompleteCausality(Problem("causal conflict: no causality fits here", where,
                                              element.line if element else bond.line), source=state.graph.name)
        if owner is None:
            arbitrary.append(bond.index)
    return arbitrary


def _search(state: _Assignment, decisions, *, budget: int = 50_000) -> list[int] | None:
    """Depth-first search over the open decisions (options in preference order) for a complete
    assignment whose 0- and 1-junctions have no causal cycle of their own; None if none is found."""
    frames: list[list] = []  # [decision index, next option, state before the decision]
    k = 0
    while True:
        while k < len(decisions) and state.effort_from[decisions[k][0].index] is not None:
            k += 1
        if k == len(decisions):
            if not _junction_cycle(state.graph, state.effort_from):
                return [decisions[f[0]][0].index for f in frames if decisions[f[0]][2] is None]
        else:
            frames.append([k, 0, state.snapshot()])
        while True:
            if not frames:
                return None
            frame = frames[-1]
            index, option, saved = frame
            bond, setters, owner = decisions[index]
            state.restore(saved)
            if option >= len(setters):
                frames.pop()
                continue
            frame[1] += 1
            budget -= 1
            if budget < 0:
                return None
            try:
                state.set(bond, setters[option], owner or setters[option])
            except _Conflict:
                continue
            k = index + 1
            break


def _junction_cycle(graph: BondGraph, effort_from: dict[int, str]) -> bool:
    """True when 0- and 1-junctions alone compute a bond variable from itself: a causal cycle of
    unit gain that leaves its variables undetermined. (A cycle through a TF or GY may be regular;
    the equations layer checks such loops numerically.)"""
    edges: dict[tuple[str, int], list[tuple[str, int]]] = {}

    def depends(target, source):
        edges.setdefault(source, []).append(target)

    for name, element in graph.elements.items():
        kind = element.kind
        bonds = graph.bonds_of(name)
        if kind.is_junction:
            if kind is Kind.ZERO:
                strong = next(b for b in bonds if effort_from[b.index] != name)
                common, summed = "e", "f"
            else:
                strong = next(b for b in bonds if effort_from[b.index] == name)
                common, summed = "f", "e"
            for bond in bonds:
                if bond.index != strong.index:
                    depends((common, bond.index), (common, strong.index))
                    depends((summed, strong.index), (summed, bond.index))
    colour: dict = {}
    for start in list(edges):
        if start in colour:
            continue
        stack = [(start, iter(edges.get(start, ())))]
        colour[start] = 1
        while stack:
            node, successors = stack[-1]
            nxt = next(successors, None)
            if nxt is None:
                colour[node] = 2
                stack.pop()
            elif colour.get(nxt) == 1:
                return True
            elif nxt not in colour:
                colour[nxt] = 1
                stack.append((nxt, iter(edges.get(nxt, ()))))
    return False


def _check_complete(graph: BondGraph, effort_from: dict[int, str]) -> None:
    for name, element in graph.elements.items():
        if not element.kind.is_junction:
            continue
        bonds = graph.bonds_of(name)
        if element.kind is Kind.ZERO:
            strong = [b for b in bonds if effort_from[b.index] != name]
        else:
            strong = [b for b in bonds if effort_from[b.index] == name]
        if len(strong) != 1:
            raise _conflict_error(graph, _Conflict(name, tuple(b.other(name) for b in strong)))


def _describe(graph: BondGraph, effort_from: dict[int, str]) -> tuple[dict[str, str], list[str]]:
    described: dict[str, str] = {}
    dependent = []
    for name, element in graph.elements.items():
        kind = element.kind
        if kind.is_one_port:
            sets_effort = effort_from[graph.one_port_bond(name).index] == name
            if kind.is_source:
                described[name] = "effort source" if kind.is_effort_source else "flow source"
            elif is_friction(element):
                described[name] = "effort out (stick-slip friction)"
            elif kind is Kind.R:
                described[name] = "effort out (flow in)" if sets_effort else "flow out (effort in)"
            else:
                integral = (not sets_effort) if kind is Kind.I else sets_effort
                described[name] = "integral" if integral else "derivative"
                if not integral:
                    dependent.append(name)
        elif kind.is_two_port:
            first, _ = graph.two_port_bonds(name)
            described[name] = "effort in on the out bond" if effort_from[first.index] == name else "effort in on the in bond"
        else:
            bonds = graph.bonds_of(name)
            if kind is Kind.ZERO:
                strong = next(b for b in bonds if effort_from[b.index] != name)
            else:
                strong = next(b for b in bonds if effort_from[b.index] == name)
            described[name] = f"set by {strong.other(name)} ({strong})"
    return described, dependent
