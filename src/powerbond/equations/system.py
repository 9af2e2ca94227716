"""The derived equations of a bond graph: the program for code generation and the report.

``derive_equations(graph)`` runs causality, builds the causal assignments, orders them (solving
algebraic loops), eliminates dependent storage elements, and packages everything as
:class:`Equations`: explicit state equations x' = f(x, u, t) in the states p (I) and q (C), every
bond's effort and flow and every one-port element's power as outputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import sympy

from powerbond.causality import Causality, IncompleteCausality, assign_causality
from powerbond.errors import ModelError, Problem
from powerbond.graph import BondGraph, Kind
from powerbond.graph.elements import constant_laws

from .activity import LEVELS, activity_quadratures, energy_quadratures
from .breakpoints import find_breakpoints
from .dependent import UnsupportedDependent, dependent_nodes, resolve
from .depth import guarded
from .derive import CausalForm
from .events import model_events
from .friction import friction_events, hold_nodes
from .jacobian import forward_jacobian
from .loops import DIFFERENTIABLE_LIMIT, Loop, SingularLoop, order_steps
from .program import Assign, Program


@dataclass(frozen=True)
class Output:
    """A reported signal: ``name`` ("body.e", "body.power", "bond3.f"), its expression."""

    name: str
    expr: sympy.Expr


@dataclass
class Equations:
    graph: BondGraph
    causality: Causality
    form: CausalForm
    program: Program
    loops: list[Loop] = field(default_factory=list)

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.program.state_names

    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(self.form.inputs)

    @property
    def dependent(self) -> tuple[str, ...]:
        return self.causality.dependent

    @property
    def inverted(self) -> dict[str, str]:
        return dict(self.form.inverted)

    @cached_property
    def _with_inputs(self) -> dict[sympy.Symbol, sympy.Expr]:
        """Assigned symbols resolved down to states, parameters, time and the source values."""
        inputs = set(self.form.inputs.values())
        steps = [s for s in self.program.steps if not (isinstance(s, Assign) and s.target in inputs)]
        return resolve(steps)

    def state_equations(self) -> dict[str, sympy.Expr]:
        """dx/dt for every state, as an expression of states, parameters, sources and ``t``."""
        resolved = self._with_inputs
        return {name: expr.xreplace(resolved) for name, expr in zip(self.program.state_names, self.program.derivatives)}

    def source_equations(self) -> dict[str, sympy.Expr]:
        """Each source's value, as written in the model."""
        assigned = {s.target: s.expr for s in self.program.steps if isinstance(s, Assign)}
        return {f"{name}.{str(symbol).rsplit('.', 1)[-1]}": assigned[symbol] for name, symbol in self.form.inputs.items()}


@guarded("derive them")
def derive_equations(graph: BondGraph, *, activity: str | None = None) -> Equations:
    """Causality, assignments, loops, dependent storage, outputs → :class:`Equations`.

    The graph must be valid (``graph.check()``, as :class:`~powerbond.Model` does on creation).
    With ``activity`` ("elements" or "bonds") the program also integrates the one-port elements'
    (and the junction bonds') activity ∫|e·f| dt (``activity.py``).
    """
    causality, form, steps, loops = _causal_steps(graph)
    return _package(graph, causality, form, steps, loops, activity=activity)


@guarded("derive them")
def with_activity(equations: Equations, activity: str | None) -> Equations:
    """``equations`` (of any activity) with the quadratures of ``activity`` instead (None: none):
    ``derive_equations(…, activity=…)`` without deriving the causality and the ordered steps again."""
    return _package(equations.graph, equations.causality, equations.form, list(equations.program.steps),
                    equations.loops, activity=activity)


def _package(graph, causality, form, steps, loops, *, activity: str | None) -> Equations:
    """States, derivatives, outputs, Jacobian, breakpoints and events of the ordered steps."""
    storage = [s for s in form.storage.values() if s.integral]
    states = [s.symbol for s in storage] + [form.signals[name] for name in form.signal_rates]
    derivatives = [s.received for s in storage] + list(form.signal_rates.values())
    quadratures = []
    if activity:
        if activity not in LEVELS:
            raise ValueError(f"activity must be one of {LEVELS}, not {activity!r}")
        quadratures = (energy_quadratures(graph, form) if activity == "energy"
                       else activity_quadratures(graph, form, bonds=activity == "bonds"))
        for symbol, rate in quadratures:
            states.append(symbol)
            derivatives.append(rate)
    outputs = _outputs(graph, form)
    # the quadratures' rows are left zero: no method reads them (their states are no unknowns of W)
    jacobian = forward_jacobian(steps, derivatives[:len(derivatives) - len(quadratures)], states)
    every = [step.expr for step in steps if isinstance(step, Assign)]
    every += [r for step in steps if not isinstance(step, Assign) for r in step.residuals]
    breakpoints = find_breakpoints(every, form.time, set(form.parameters.values()))
    runtime = form.runtime
    program = Program(
        time=form.time,
        states=tuple(states),
        parameters=tuple(runtime.values()),
        steps=tuple(steps),
        derivatives=tuple(derivatives),
        outputs=tuple(o.expr for o in outputs),
        breakpoints=tuple(breakpoints),
        jacobian_steps=tuple(jacobian[0]) if jacobian else (),
        jacobian=tuple(jacobian[1]) if jacobian else None,
        state_names=tuple(str(s) for s in states),
        output_names=tuple(o.name for o in outputs),
        parameter_names=tuple(runtime),
        events=tuple(friction_events(form) + model_events(form)),
        discrete_names=tuple(form.discrete),
        n_quadratures=len(quadratures),
        law_checks=tuple(constant_laws(graph)),
    )
    return Equations(graph, causality, form, program, loops)


def _causal_steps(graph: BondGraph):
    """Causality and ordered steps (docs/conventions.md §3.1, step 5).

    When the plain SCAP order cannot complete the graph, it is rerun looking ahead at every choice.
    When integral causality leaves the junction structure singular (a capacitor loop or inductor
    cutset closed through other junctions), storage elements are moved to derivative causality, one
    at a time, until the structure is regular.
    """
    forced: frozenset[str] = frozenset()
    outcome = _attempt(graph, forced, lookahead=False)
    if isinstance(outcome, Exception):
        outcome = _attempt(graph, forced, lookahead=True)
    for _ in range(MAX_FLIPS):
        if not isinstance(outcome, Exception):
            return outcome
        fallback = None
        for name in _candidates(graph, outcome, forced):
            trial = _attempt(graph, forced | {name}, lookahead=True)
            if not isinstance(trial, Exception):
                return trial
            progressed = isinstance(trial, SingularLoop) and (
                not isinstance(outcome, SingularLoop) or trial.elements != outcome.elements)
            if fallback is None and progressed:
                fallback = name
        if fallback is None:
            break
        forced = forced | {fallback}
        outcome = _attempt(graph, forced, lookahead=True)
    if isinstance(outcome, SingularLoop):
        raise ModelError(Problem(str(outcome), "causality"), source=graph.name)
    if isinstance(outcome, Exception):
        raise outcome
    return outcome


def _candidates(graph: BondGraph, failure: Exception, forced: frozenset[str]) -> list[str]:
    """Elements whose preferred causality to flip: storage elements and resistors within a few bonds
    of a singular loop, nearest first, then every other storage element (the last declared first)."""
    storage = [n for n in reversed(graph.elements) if graph.elements[n].kind.is_storage and n not in forced]
    if not isinstance(failure, SingularLoop):
        return storage
    distance = {member: 0 for member in failure.elements}
    frontier = list(failure.elements)
    for hop in range(1, NEAR_HOPS + 1):
        frontier = [b.other(n) for n in frontier for b in graph.bonds_of(n) if b.other(n) not in distance]
        for name in frontier:
            distance.setdefault(name, hop)
    flippable = [n for n in reversed(graph.elements) if n not in forced and n in distance
                 and (graph.elements[n].kind.is_storage or graph.elements[n].kind is Kind.R)]
    near = sorted(flippable, key=lambda n: distance[n])
    return near + [n for n in storage if n not in near]


def _attempt(graph: BondGraph, forced: frozenset[str], *, lookahead: bool):
    try:
        causality = assign_causality(graph, flipped=forced, lookahead=lookahead)
    except IncompleteCausality as error:
        return error
    form = CausalForm(graph, causality)
    try:
        steps, loops = order_steps(form.nodes)
        extra = []
        if causality.dependent:
            try:
                extra = dependent_nodes(form, steps)
            except UnsupportedDependent:  # ψ passes through a larger linear loop: solve it symbolically
                extra = dependent_nodes(form, order_steps(form.nodes, symbolic_limit=DIFFERENTIABLE_LIMIT)[0])
            steps, loops = order_steps(form.nodes + extra)
        if form.friction:
            extra += hold_nodes(form, steps)
            steps, loops = order_steps(form.nodes + extra)
    except (SingularLoop, UnsupportedDependent) as error:
        return error
    return causality, form, steps, loops


MAX_FLIPS = 6
NEAR_HOPS = 3


def _outputs(graph: BondGraph, form: CausalForm) -> list[Output]:
    """Computed signals: dependent storage values, signals, inputs, discrete variables, friction holds,
    one-port e and f, and the e and f of the bonds that join no one-port element. Powers and the
    other bonds' variables follow from these (``Result``), so nothing is computed twice."""
    outputs = [Output(str(s.symbol), s.symbol) for s in form.storage.values() if not s.integral]
    outputs += [Output(name, form.signals[name]) for name in graph.signals if name not in form.signal_rates]
    outputs += [Output(name, form.input_value(name)) for name in graph.inputs]
    outputs += [Output(name, symbol) for name, symbol in form.discrete.items()]
    outputs += [Output(str(f.hold), f.hold) for f in form.friction.values()]
    for name, element in graph.elements.items():
        if element.kind.is_one_port:
            bond = graph.one_port_bond(name)
            outputs += [Output(f"{name}.e", form.effort[bond.index]), Output(f"{name}.f", form.flow[bond.index])]
    for bond in graph.bonds:
        if not any(graph.elements[end].kind.is_one_port for end in (bond.tail, bond.head)):
            outputs += [Output(f"bond{bond.index + 1}.e", form.effort[bond.index]),
                        Output(f"bond{bond.index + 1}.f", form.flow[bond.index])]
    return outputs
