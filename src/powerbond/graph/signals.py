"""Signals, discrete variables and events: the non-energetic part of a model.

* A :class:`Signal` is a named expression (``error: v_ref - body.f``) or, with ``state=True``, an
  extra state whose rate is the expression (``integral: {der: error}``: d integral/dt = error).
* A :class:`Discrete` variable keeps its value between events (``gear: 1``); it may declare its
  ``mean``, its average over the cycle of events that switch it (an injector's duty θ_on/720),
  which a mean-value model puts in its place (:mod:`powerbond.reduction.averaging`).
* An :class:`Event` fires when its condition crosses zero (``direction`` "rising": from below to
  zero or above, "falling", or "both"; a comparison ``a > b`` means a − b rising, ``a < b`` means
  b − a rising), located by the solver; when its guard holds there, its assignments change
  discrete variables or states, all computed before any is written (docs/events.md).

Expressions may use parameters, ``t``, element variables (``body.f``), other signals, inputs,
discrete variables and table calls.
"""

from __future__ import annotations

from dataclasses import dataclass

from powerbond.expr import Compare, Expr

from .elements import as_expr

DIRECTIONS = ("rising", "falling", "both")


@dataclass(frozen=True)
class Signal:
    """``name = expr``, or (``state``) d name/dt = expr with ``name(0) = initial``."""

    name: str
    expr: Expr
    state: bool = False
    initial: Expr | None = None
    line: int | None = None


@dataclass(frozen=True)
class Discrete:
    """A variable changed only by events; ``initial`` is an expression of parameters; ``mean``
    (optional, any expression) its average over one cycle of the events that switch it."""

    name: str
    initial: Expr
    line: int | None = None
    mean: Expr | None = None


@dataclass(frozen=True)
class Event:
    """When ``condition`` crosses zero in ``direction`` and ``guard`` holds: ``target = expr`` for each assignment."""

    name: str
    condition: Expr
    assignments: tuple[tuple[str, Expr], ...]
    direction: str = "rising"
    guard: Expr | None = None
    line: int | None = None

    def problems(self) -> list[str]:
        found = []
        if self.direction not in DIRECTIONS:
            found.append(f"direction must be one of {', '.join(DIRECTIONS)}, not {self.direction!r}")
        if isinstance(self.condition, Compare):
            if len(self.condition.ops) != 1 or self.condition.ops[0] not in ("<", "<=", ">", ">="):
                found.append(f"the condition {self.condition} never changes from a number crossing zero: write a "
                             "number that crosses zero (v - v_up) or one comparison a > b / a < b")
            elif self.direction != "rising":
                found.append("a comparison fires when it becomes true; give a direction only with a number")
        elif not is_numeric(self.condition):
            found.append(f"the condition {self.condition} is not a number that crosses zero: write v - v_up "
                         "or a comparison a > b")
        targets = [target for target, _ in self.assignments]
        for target in sorted({t for t in targets if targets.count(t) > 1}):
            found.append(f"assigns '{target}' twice")
        return found


def is_numeric(expr: Expr) -> bool:
    """Whether ``expr`` is a number (not a comparison, ``and``/``or``/``not``) at its top."""
    from powerbond.expr import BoolOp, Not

    return not isinstance(expr, (Compare, BoolOp, Not))


def signal(name: str, expr, *, line: int | None = None) -> Signal:
    """A named expression: ``signal("error", "v_ref - body.f")``."""
    return Signal(name, as_expr(expr), line=line)


def state(name: str, der, *, initial=0.0, line: int | None = None) -> Signal:
    """An extra state: ``state("integral", der="error", initial=0)``."""
    return Signal(name, as_expr(der), state=True, initial=as_expr(initial), line=line)


def discrete(name: str, initial, *, mean=None, line: int | None = None) -> Discrete:
    """``discrete("gear", 1)``; ``discrete("open", 0, mean="theta_on/720")`` for a switched variable."""
    return Discrete(name, as_expr(initial), line=line, mean=None if mean is None else as_expr(mean))


def event(name: str, when, assignments: dict, *, direction: str = "rising", guard=None,
          line: int | None = None) -> Event:
    """``event("upshift", "body.f > v_up", {"gear": 2}, guard="gear == 1")``."""
    return Event(name, as_expr(when), tuple((target, as_expr(value)) for target, value in assignments.items()),
                 direction=direction, guard=None if guard is None else as_expr(guard), line=line)
