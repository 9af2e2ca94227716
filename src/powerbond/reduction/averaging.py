"""Mean-value replacement of a switched part (docs/conventions.md §7, docs/reduction.md "Averaging").

A discrete variable that events switch on a cycle (an injector's needle ``open``, set by an
opening and a closing event on the crank angle) may declare its ``mean``: its average over one
cycle (the injector: θ_on/720). Averaging the variable puts that mean in its place and drops the
events that switch it: the part keeps its elements and laws, only its timing becomes a mean value.
The energy it gives up is the **ripple**: for each element whose law reads the variable,

    P_ripple(t) = P(t) − P_mean(t),    A_ripple = ∫_0^T |P_ripple| dt  [J],

with P = e·f the element's power and P_mean its power with the mean in place of the variable, at
the same conjugate variable (an R with ``flow: f(e)``: P_mean = e·f(e, mean); ``effort: e(f)``:
P_mean = f·e(f, mean); an MSe: P_mean = e(mean)·f; an MSf: P_mean = e·f(mean)). Over one cycle at a
constant conjugate variable ∫P dt = ∫P_mean dt: the ripple is what the mean-value part does not
carry. A_ripple comes from the complete model's run as extra quadrature states (``ripple.ELEMENT``,
integrated with the run's own steps, like the activities) and is judged against the run's total
activity Σ A of the I, C and R elements: a variable whose ripple share is at most ``threshold`` is
averaged, and the reduction reports it like a removal.

Example: a valve that opens a share D of every cycle, f = open·e/R_v, at a slowly varying e gives
|P − P_mean| = (1 − D)·e²/R_v while open and D·e²/R_v while shut, so A_ripple = 2(1 − D)·A_valve
(tests/test_averaging.py, examples/pwm_charger.yaml).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from powerbond.errors import ModelError, Problem
from powerbond.expr import Binary, Call, Expr, Name, Number, substitute_names
from powerbond.graph import BondGraph, Kind, Signal

#: The laws whose mean power is formed at the same conjugate variable: (kind, law) → that variable.
_CONJUGATE = {(Kind.R, "flow"): "e", (Kind.R, "effort"): "f", (Kind.MSE, "effort"): "f", (Kind.MSF, "flow"): "e"}


@dataclass(frozen=True)
class Averaging:
    """One switched variable replaced by its mean: the ripple it gave up and what went with it."""

    variable: str
    mean: Expr
    elements: tuple[str, ...]          # the elements whose laws read it
    events: tuple[str, ...]            # the events that switched it, removed
    ripple: float                      # A_ripple [J] over the judging run
    share: float                       # A_ripple / Σ A of the run's I, C and R elements
    threshold: float                   # averaged when share <= threshold

    @property
    def applied(self) -> bool:
        return self.share <= self.threshold

    def line(self) -> str:
        if not self.applied:
            return (f"kept switched {self.variable} (ripple {self.share:.2e} of the activity, above "
                    f"{self.threshold:g})")
        return (f"averaged {self.variable} -> {self.mean} (ripple {self.share:.2e} of the activity; "
                f"events {', '.join(self.events) or 'none'} removed)")


def switched_variables(graph: BondGraph) -> dict[str, Expr]:
    """The discrete variables of ``graph`` that declare a mean: name → mean."""
    return {name: variable.mean for name, variable in graph.discrete.items() if variable.mean is not None}


def readers(graph: BondGraph, variable: str) -> list[str]:
    """The elements whose laws read ``variable``."""
    return [name for name, element in graph.elements.items()
            if any(variable in expr.names() for expr in element.laws.values())]


def ripple_name(graph: BondGraph, element: str) -> str:
    """The quadrature state of ``element``'s ripple activity: ``ripple.ELEMENT`` (``ripple_2.…`` where taken)."""
    taken = set(graph.signals) | set(graph.parameters) | set(graph.elements) | set(graph.discrete) | set(graph.inputs)
    prefixes = ("ripple", *(f"ripple_{k}" for k in range(2, 100)))
    for prefix in prefixes:
        if not any(name == prefix or name.startswith(prefix + ".") for name in taken):
            return f"{prefix}.{element}"
    raise ModelError(Problem("no free name for its ripple state", f"element '{element}'"), source=graph.name)


def mean_power(graph: BondGraph, element: str, means: dict[str, Expr]) -> Expr:
    """P_mean of ``element`` (module docstring): its power with each variable of ``means`` replaced by its mean."""
    entry = graph.elements[element]
    reading = [law for law, expr in entry.laws.items() if set(means) & expr.names()]
    given = _CONJUGATE.get((entry.kind, reading[0])) if len(reading) == 1 else None
    if given is None:
        laws = ", ".join(reading)
        raise ModelError(Problem(f"its law {laws} reads a switched variable, and only an R's effort: or flow: law "
                                 "or a modulated source's gives its mean power at the same conjugate variable",
                                 f"element '{element}'", entry.line), source=graph.name)
    law = substitute_names(entry.laws[reading[0]], {**means, given: f"{element}.{given}"})
    return Binary("*", Name(f"{element}.{given}"), law)


def with_ripple_states(graph: BondGraph, variables) -> tuple[BondGraph, dict[str, list[str]]]:
    """A copy of ``graph`` with the quadrature d ripple.ELEMENT/dt = |e·f − P_mean| for each element
    that reads one of ``variables``; and variable → its elements' ripple states."""
    means = switched_variables(graph)
    states: dict[str, list[str]] = {}
    signals = dict(graph.signals)
    made = replace(graph, signals=signals)
    for variable in variables:
        states[variable] = []
        for element in readers(graph, variable):
            name = ripple_name(made, element)
            power = Binary("*", Name(f"{element}.e"), Name(f"{element}.f"))
            rate = Call("abs", (Binary("-", power, mean_power(graph, element, {variable: means[variable]})),))
            signals[name] = Signal(name, rate, state=True, initial=Number(0.0))
            states[variable].append(name)
    return made, states


def judge(graph: BondGraph, result, activity, states: dict[str, list[str]], *, threshold: float) -> list[Averaging]:
    """Each switched variable's ripple share (of ``activity``'s total, the same run as ``result``) as
    an :class:`Averaging` record, in declaration order; ``applied`` where it is at most ``threshold``."""
    means = switched_variables(graph)
    total = activity.total
    records = []
    for variable, names in states.items():
        ripple = float(sum(result[name][-1] for name in names))
        records.append(Averaging(variable, means[variable], tuple(readers(graph, variable)),
                                 tuple(switching_events(graph, variable)), ripple,
                                 ripple / total if total > 0 else 0.0, threshold))
    return records


def judged_activity(model, t_end: float | None = None, *, threshold: float, settings: dict):
    """One run of ``model`` (``settings``: ``Model.simulate``'s options) that ranks its elements and
    judges its switched variables: (the :class:`~powerbond.simulation.activity.Activity`, an
    :class:`Averaging` record for each, ``applied`` where its ripple share is at most ``threshold``,
    the run's result)."""
    from powerbond.simulation.activity import rank
    from powerbond.simulation.model import Model

    variables = list(switched_variables(model.graph))
    graph, states = with_ripple_states(model.graph, variables) if variables else (model.graph, {})
    probe = Model(graph, settings=model.settings) if variables else model
    result = probe.simulate(t_end, activity="elements", **settings)
    activity = rank(probe, result)
    return activity, judge(model.graph, result, activity, states, threshold=threshold), result


def switching_events(graph: BondGraph, variable: str) -> list[str]:
    """The events that assign ``variable``; an event that also assigns anything else is a problem."""
    found, problems = [], []
    for name, event in graph.events.items():
        targets = [target for target, _ in event.assignments]
        if variable not in targets:
            continue
        others = [target for target in targets if target != variable]
        if others:
            problems.append(Problem(f"it switches '{variable}' and also assigns {', '.join(others)}: averaging "
                                    f"'{variable}' would lose those", f"event '{name}'", event.line))
        found.append(name)
    if problems:
        raise ModelError(problems, source=graph.name)
    return found


def average(graph: BondGraph, variables) -> BondGraph:
    """A new graph: each of ``variables`` (switched, with a mean) a signal equal to its mean, the
    events that switched it gone. A signal, law or event that read the variable reads the mean."""
    means = switched_variables(graph)
    unknown = [name for name in variables if name not in means]
    if unknown:
        raise ModelError([Problem("not a discrete variable with a declared mean", f"discrete variable '{name}'")
                          for name in unknown], source=graph.name)
    events = dict(graph.events)
    for variable in variables:
        for name in switching_events(graph, variable):
            events.pop(name, None)
    discrete = {name: value for name, value in graph.discrete.items() if name not in variables}
    signals = dict(graph.signals)
    for variable in variables:
        signals[variable] = Signal(variable, means[variable], line=graph.discrete[variable].line)
    dropped = [event for name, event in graph.events.items() if name not in events]
    for name in _machinery(dropped, signals, graph, events, discrete):
        del signals[name]
    return replace(graph, signals=signals, discrete=discrete, events=events)


def _machinery(dropped, signals: dict, graph: BondGraph, events: dict, discrete: dict) -> list[str]:
    """The signals that only the ``dropped`` events read (an injector's crank angle), directly or
    through each other: nothing is left to read them once the events are gone."""
    fixed = [*(expr for element in graph.elements.values() for expr in element.laws.values()),
             *(expr for event in events.values() for expr in _event_expressions(event)),
             *(variable.initial for variable in discrete.values())]
    read_by_fixed = {used for expr in fixed for used in expr.names()}
    candidates = {used for event in dropped for expr in _event_expressions(event) for used in expr.names()} & set(signals)
    gone: set[str] = set()
    changed = True
    while changed:
        changed = False
        for name in sorted(candidates - gone):
            readers_left = [other for other in signals.values() if other.name not in gone and other.name != name
                            and name in other.expr.names()]
            if name not in read_by_fixed and not readers_left:
                gone.add(name)
                candidates |= signals[name].expr.names() & set(signals)
                changed = True
    return [name for name in signals if name in gone]


def _event_expressions(event) -> list[Expr]:
    return [event.condition, *([event.guard] if event.guard is not None else []),
            *(expr for _, expr in event.assignments)]


__all__ = ["Averaging", "average", "judge", "judged_activity", "mean_power", "readers", "ripple_name", "switched_variables",
           "switching_events", "with_ripple_states"]
