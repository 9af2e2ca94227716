"""From a causal bond graph to the straight-line :class:`~powerbond.equations.program.Program`.

Every bond variable is assigned exactly once, at the end that outputs it (docs/conventions.md §4):

* Se: e = E(t, …); Sf: f = F(t, …)
* I (integral): f = p / m or f = Φ(p), dp/dt = e;  C (integral): e = q / c, k·q or Φ(q), dq/dt = f
* R: e = R·f or Φ(f) (effort out), f = e / R or Ψ(e) (flow out), inverted where needed
* TF (n): e_in = n·e_out, f_out = n·f_in;  GY (r): e_in = r·f_out, e_out = r·f_in
* 0-junction: e_i = e_strong, f_strong = −s_strong Σ_{i≠strong} s_i f_i  (s = +1 for a bond into it)
* 1-junction: f_i = f_strong, e_strong = −s_strong Σ_{i≠strong} s_i e_i

* friction R (stick–slip): e = hold if stuck, else the capacity in the slip direction, where
  hold keeps the slip's rate zero (``friction.py``);
* signals: ``name = expr``; signal states: d name/dt = expr.

Algebraic loops (cycles among the assignments) are torn and solved (``loops.py``); storage
elements in derivative causality are eliminated (``dependent.py``). Discrete variables and the
tables' data offsets are run-time parameters (events change the former).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy

from powerbond.causality import Causality
from powerbond.errors import ModelError, Problem
from powerbond.expr import to_sympy
from powerbond.expr.sympy_form import to_sympy_condition
from powerbond.graph import BondGraph, Kind, is_friction

from .laws import invert
from .lookup import Lookup1, Lookup2, input_offset_name, table_offset_name


@dataclass(frozen=True)
class Node:
    """One causal assignment: ``target = expr``, or (``implicit``) ``residual(target) = 0``."""

    target: sympy.Symbol
    expr: sympy.Expr
    element: str
    implicit: bool = False


@dataclass(frozen=True)
class Storage:
    """A storage element's place in the equations (port variables count positive into it).

    ``received`` is what it receives, as a port variable: the rate of its state in integral
    causality (e for I, f for C), the law's variable in derivative causality (f for I, e for C).
    ``output`` is the bond symbol it gives back; its port value is ``output_sign · output``.
    A dependent element's stored quantity is ``stored_from_port`` with ``port`` = the received value.
    """

    name: str
    kind: Kind
    symbol: sympy.Symbol
    integral: bool
    received: sympy.Expr
    output: sympy.Symbol
    output_sign: int
    stored_from_port: sympy.Expr | None = None
    port: sympy.Symbol | None = None


@dataclass(frozen=True)
class Friction:
    """A stick–slip R: its port flow (the slip), the effort while slipping forward (f > 0) and
    backward, and its symbols: ``hold`` (the effort that keeps it stuck), ``stuck`` and
    ``direction`` (discrete: 1/0 and ±1). ``forward`` is ``None`` for a freewheel (it never slips
    forward: it holds any effort above its backward drag)."""

    name: str
    effort: sympy.Symbol
    flow: sympy.Expr
    forward: sympy.Expr | None
    backward: sympy.Expr
    hold: sympy.Symbol
    stuck: sympy.Symbol
    direction: sympy.Symbol


class CausalForm:
    """The assignments of a graph under a causality, before they are ordered."""

    def __init__(self, graph: BondGraph, causality: Causality):
        self.graph = graph
        self.causality = causality
        self.time = sympy.Symbol("t", real=True)
        self.parameters = {name: sympy.Symbol(name, real=True) for name in graph.parameters}
        #: Run-time values that are not parameters: discrete variables, then the table data offsets.
        self.discrete = {name: sympy.Symbol(name, real=True) for name in graph.discrete}
        self.offsets = {**{table_offset_name(n): sympy.Symbol(table_offset_name(n), real=True) for n in graph.tables},
                        **{input_offset_name(n): sympy.Symbol(input_offset_name(n), real=True) for n in graph.inputs}}
        self.signals = {name: sympy.Symbol(name, real=True) for name in graph.signals}
        self.signal_rates: dict[str, sympy.Expr] = {}
        self.friction: dict[str, Friction] = {}
        for name, element in graph.elements.items():
            if is_friction(element):
                for variable in ("stuck", "direction"):
                    self.discrete[f"{name}.{variable}"] = sympy.Symbol(f"{name}.{variable}", real=True)
        self.effort: dict[int, sympy.Symbol] = {}
        self.flow: dict[int, sympy.Symbol] = {}
        for bond in graph.bonds:
            label = self._bond_label(bond)
            self.effort[bond.index] = sympy.Symbol(label.format("e"), real=True)
            self.flow[bond.index] = sympy.Symbol(label.format("f"), real=True)
        self.nodes: list[Node] = []
        self.storage: dict[str, Storage] = {}
        self.inputs: dict[str, sympy.Symbol] = {}
        self.inverted: dict[str, str] = {}
        self.stored = {name: sympy.Symbol(f"{name}.{'p' if e.kind is Kind.I else 'q'}", real=True)
                       for name, e in graph.elements.items() if e.kind.is_storage}
        for name, element in graph.elements.items():
            self._element(name, element)
        for name, sig in graph.signals.items():
            where = f"signal '{name}'" + (", der" if sig.state else "")
            value = self.convert(sig.expr, where, sig.line)
            if sig.state:
                self.signal_rates[name] = value
            else:
                self.nodes.append(Node(self.signals[name], value, f"signal {name}"))

    @property
    def runtime(self) -> dict[str, sympy.Symbol]:
        """Every entry of the run-time parameter vector, in order: parameters, discrete, offsets."""
        return {**self.parameters, **self.discrete, **self.offsets}

    def _bond_label(self, bond) -> str:
        ends = [end for end in (bond.head, bond.tail) if self.graph.elements[end].kind.is_one_port]
        ends.sort(key=lambda end: not self.graph.elements[end].kind.is_source)
        return f"{ends[0]}.{{}}" if ends else f"{{}}[{bond.index + 1}]"

    # -- expressions -------------------------------------------------------------------------
    def law(self, name: str, law: str, local: dict[str, sympy.Symbol] | None = None) -> sympy.Expr:
        element = self.graph.elements[name]
        return self.convert(element.laws[law], f"element '{name}', {law}", element.line, local)

    def convert(self, expr, where: str, line: int | None, local: dict[str, sympy.Symbol] | None = None, *,
                condition: bool = False) -> sympy.Basic:
        """The sympy form of a model expression (names resolved as the graph validated them); with
        ``condition`` a boolean (a number means "not zero")."""
        local = local or {}

        def symbol_for(used: str) -> sympy.Basic:
            if used == "t":
                return self.time
            for names in (local, self.parameters, self.discrete, self.signals):
                if used in names:
                    return names[used]
            if used in self.graph.inputs:
                return self.input_value(used)
            owner, _, variable = used.rpartition(".")
            return self.reference(owner, variable)

        convert = to_sympy_condition if condition else to_sympy
        try:
            return convert(expr, symbol_for, functions=self.table_calls)
        except (ValueError, TypeError) as error:
            raise ModelError(Problem(f"cannot use this expression: {error}", where, line)) from None

    def input_value(self, name: str) -> sympy.Expr:
        """Input ``name`` at time t: its table looked up at ``t``."""
        return Lookup1(self.time, self.offsets[input_offset_name(name)])

    @cached_property
    def table_calls(self) -> dict:
        """Each table's name → the builder of its lookup call (for ``to_sympy(functions=…)``)."""
        calls = {}
        for name, table in self.graph.tables.items():
            offset = self.offsets[table_offset_name(name)]
            calls[name] = (lambda u, offset=offset: Lookup1(u, offset)) if table.dims == 1 else \
                (lambda u, w, offset=offset: Lookup2(u, w, offset))
        return calls

    def reference(self, owner: str, variable: str) -> sympy.Symbol:
        """The symbol of ``owner.variable`` (validated by the graph already)."""
        element = self.graph.elements[owner]
        if variable in ("p", "q"):
            return self.stored[owner]
        if variable in ("stuck", "direction"):
            return self.discrete[f"{owner}.{variable}"]
        if variable == "hold":
            return sympy.Symbol(f"{owner}.hold", real=True)
        if element.kind.is_one_port:
            bond = self.graph.one_port_bond(owner)
        else:
            bond = self.strong_bond(owner)
        return self.effort[bond.index] if variable == "e" else self.flow[bond.index]

    def strong_bond(self, junction: str):
        """The bond that brings the effort into a 0-junction, or the flow into a 1-junction."""
        setter = self.causality.effort_from
        for bond in self.graph.bonds_of(junction):
            into_zero = setter[bond.index] != junction
            if into_zero == (self.graph.elements[junction].kind is Kind.ZERO):
                return bond
        raise AssertionError(f"junction {junction} has no strong bond")

    # -- elements ------------------------------------------------------------------------------
    def _assign(self, target, expr, element: str) -> None:
        self.nodes.append(Node(target, expr, element))

    def _element(self, name: str, element) -> None:
        kind = element.kind
        if kind.is_one_port:
            bond = self.graph.one_port_bond(name)
            e, f = self.effort[bond.index], self.flow[bond.index]
            sets_effort = self.causality.effort_from[bond.index] == name
            if kind.is_effort_source:
                self._assign(e, self.law(name, "effort"), name)
                self.inputs[name] = e
            elif kind.is_flow_source:
                self._assign(f, self.law(name, "flow"), name)
                self.inputs[name] = f
            elif is_friction(element):
                self._friction(name, element, e, f, sets_effort)
            elif kind is Kind.R:
                self._resistor(name, element, e, f, sets_effort)
            else:
                self._storage(name, element, e, f, sets_effort)
        elif kind.is_two_port:
            self._two_port(name, kind)
        else:
            self._junction(name, kind)

    def _resistor(self, name, element, e, f, sets_effort: bool) -> None:
        """e = Φ(f) or f = Ψ(e) on the port variables (e, s·f), s = +1 when the bond points into it."""
        s = self.graph.one_port_bond(name).sign_at(name)
        if "resistance" in element.laws:
            resistance = self.law(name, "resistance", self._no_own_variables(name, "resistance", "an effort: (of f) "
                                                                            "or flow: (of e) law"))
            self._assign(e, resistance * s * f, name) if sets_effort else self._assign(f, s * e / resistance, name)
            return
        port_flow = sympy.Dummy(f"{name}_f", real=True)
        if "effort" in element.laws:
            law = self.law(name, "effort", {"e": e, "f": port_flow})
            if sets_effort:
                self._assign(e, law.xreplace({port_flow: s * f}), name)
                return
            solution = invert(law, port_flow, e)
            if solution is not None and port_flow not in solution.free_symbols:
                self.inverted[name] = "symbolic"
                self._assign(f, s * solution, name)
            else:
                self.inverted[name] = "numeric"
                self.nodes.append(Node(f, law.xreplace({port_flow: s * f}) - e, name, implicit=True))
            return
        law = self.law(name, "flow", {"e": e, "f": port_flow})
        if not sets_effort:
            self._assign(f, s * law, name)
            return
        solution = invert(law, e, s * f)
        if solution is not None and e not in solution.free_symbols:
            self.inverted[name] = "symbolic"
            self._assign(e, solution, name)
        else:
            self.inverted[name] = "numeric"
            self.nodes.append(Node(e, law - s * f, name, implicit=True))

    def _friction(self, name, element, e, f, sets_effort: bool) -> None:
        """e = hold if stuck, else forward (slipping with f > 0) or backward (f < 0); see friction.py."""
        if not sets_effort:  # the causality layer gives friction effort-out, like a source
            raise AssertionError(f"friction element {name} without effort-out causality")
        s = self.graph.one_port_bond(name).sign_at(name)
        hold = self.reference(name, "hold")
        stuck, direction = self.discrete[f"{name}.stuck"], self.discrete[f"{name}.direction"]
        law = "friction" if "friction" in element.laws else "freewheel"
        capacity = self.law(name, law, self._no_own_variables(name, law, "a capacity of other variables"))
        if law == "friction":
            forward, backward = capacity, -capacity
            slipping = sympy.Piecewise((forward, direction > 0), (backward, True))
        else:
            forward, backward = None, -capacity
            slipping = backward
        # the slipping effort its own assignment: it does not depend on the holds, so the hold block
        # reads it once instead of inlining it in every residual (friction.py)
        sliding = sympy.Symbol(f"{name}.slipping", real=True)
        self._assign(sliding, slipping, name)
        self._assign(e, sympy.Piecewise((hold, stuck > sympy.Rational(1, 2)), (sliding, True)), name)
        self.friction[name] = Friction(name, e, s * f, forward, backward, hold, stuck, direction)

    def _no_own_variables(self, name: str, law: str, instead: str) -> dict:
        """No local names for ``law`` (its element's own e and f would define it by itself)."""
        element = self.graph.elements[name]
        used = sorted(element.laws[law].names() & {"e", "f"})
        if used:
            raise ModelError(Problem(f"the {law} law cannot use the element's own {' or '.join(used)}; give "
                                     f"{instead} instead", f"element '{name}', {law}", element.line))
        return {}

    def _storage(self, name, element, e, f, sets_effort: bool) -> None:
        """I: f = p/m or Φ(p), dp/dt = e; C: e = k·q, q/c or Φ(q), dq/dt = f (port variables)."""
        s = self.graph.one_port_bond(name).sign_at(name)
        stored = self.stored[name]
        is_inertia = element.kind is Kind.I
        integral = (not sets_effort) if is_inertia else sets_effort
        own = {"p" if is_inertia else "q": stored}  # an inertia m(p), a stiffness k(q) may be nonlinear
        if is_inertia:
            law = stored / self.law(name, "inertia", own) if "inertia" in element.laws else self.law(name, "flow", own)
            law_out, law_sign, other, other_sign = f, s, e, 1
        else:
            if "stiffness" in element.laws:
                law = self.law(name, "stiffness", own) * stored
            elif "compliance" in element.laws:
                law = stored / self.law(name, "compliance", own)
            else:
                law = self.law(name, "effort", {"q": stored})
            law_out, law_sign, other, other_sign = e, 1, f, s
        if integral:
            self._assign(law_out, law_sign * law, name)
            self.storage[name] = Storage(name, element.kind, stored, True, other_sign * other, law_out, law_sign)
            return
        # derivative causality: the element receives its law's variable and gives back the rate
        port = sympy.Dummy(f"{name}_port", real=True)
        stored_value = invert(law, stored, port)
        if stored_value is None:
            raise ModelError(Problem(
                "this storage element is in derivative causality but its law has no unique inverse; "
                "give it a linear law or change the graph", f"element '{name}'", element.line))
        received = law_sign * law_out
        self._assign(stored, stored_value.xreplace({port: received}), name)
        self.storage[name] = Storage(name, element.kind, stored, False, received, other, other_sign, stored_value, port)

    def _two_port(self, name: str, kind: Kind) -> None:
        first, second = self.graph.two_port_bonds(name)
        ratio = self.law(name, "ratio")
        e1, f1, e2, f2 = self.effort[first.index], self.flow[first.index], self.effort[second.index], self.flow[second.index]
        sets_first = self.causality.effort_from[first.index] == name
        if kind.is_transformer:
            if sets_first:
                self._assign(e1, ratio * e2, name)
                self._assign(f2, ratio * f1, name)
            else:
                self._assign(e2, e1 / ratio, name)
                self._assign(f1, f2 / ratio, name)
        else:
            if sets_first:
                self._assign(e1, ratio * f2, name)
                self._assign(e2, ratio * f1, name)
            else:
                self._assign(f2, e1 / ratio, name)
                self._assign(f1, e2 / ratio, name)

    def _junction(self, name: str, kind: Kind) -> None:
        strong = self.strong_bond(name)
        common, summed = (self.effort, self.flow) if kind is Kind.ZERO else (self.flow, self.effort)
        others = [bond for bond in self.graph.bonds_of(name) if bond.index != strong.index]
        for bond in others:
            self._assign(common[bond.index], common[strong.index], name)
        total = sympy.Add(*[bond.sign_at(name) * summed[bond.index] for bond in others])
        self._assign(summed[strong.index], -strong.sign_at(name) * total, name)
