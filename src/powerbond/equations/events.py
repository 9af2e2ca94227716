"""The model's events as :class:`~powerbond.equations.program.EventCode` (docs/events.md).

A condition that is a number fires when it crosses zero in the event's direction; a comparison
``a > b`` (or ``>=``) is the number a − b rising, ``a < b`` (or ``<=``) is b − a rising. A guard
(``if:``) must hold at the start of the step and at the crossing.
"""

from __future__ import annotations

import sympy

from powerbond.errors import ModelError, Problem
from powerbond.expr import Compare

from .derive import CausalForm
from .program import EventCode

DIRECTION = {"rising": 1, "falling": -1, "both": 0}


def model_events(form: CausalForm) -> list[EventCode]:
    """The events declared in the graph, in declaration order."""
    graph = form.graph
    constant = set(form.runtime.values())
    codes = []
    for event in graph.events.values():
        where = f"event '{event.name}'"
        condition = event.condition
        if isinstance(condition, Compare):
            left = form.convert(condition.first, f"{where}, when", event.line)
            right = form.convert(condition.rest[0], f"{where}, when", event.line)
            value, direction = (left - right if condition.ops[0] in (">", ">=") else right - left), 1
        else:
            value, direction = form.convert(condition, f"{where}, when", event.line), DIRECTION[event.direction]
        if value.free_symbols <= constant:
            raise ModelError(Problem(f"the condition {event.condition} never changes between events (it depends on "
                                     "no state, signal, input or t), so it can never cross zero", where, event.line))
        guard = None if event.guard is None else form.convert(event.guard, f"{where}, if", event.line, condition=True)
        assignments = tuple((_target(form, name), form.convert(expr, f"{where}, do {name}", event.line))
                            for name, expr in event.assignments)
        codes.append(EventCode(event.name, value, direction, guard, assignments))
    return codes


def _target(form: CausalForm, name: str) -> sympy.Symbol:
    if name in form.discrete:
        return form.discrete[name]
    if name in form.signals:
        return form.signals[name]
    return form.stored[name.rpartition(".")[0]]
