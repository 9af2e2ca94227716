"""Ideal stick–slip friction without chatter (docs/events.md, "Friction").

A friction R (law ``friction: T`` or ``freewheel: T``) has effort-out causality and two discrete
variables: ``stuck`` (1/0) and ``direction`` (±1). Slipping, its effort is the capacity in the
slip direction (+T forward, −T backward). A freewheel (one-way clutch) never slips forward: it
holds any effort ≥ −T and runs free backward (f < 0) with the drag effort −T.
Stuck, its effort is ``hold``: the effort that keeps the slip f (the flow into it, a function
of the states) from changing,

    0 = df/dt = Σ_j ∂f/∂x_j · dx_j/dt + ∂f/∂t     with this element's effort = hold,

an equation linear in ``hold`` for linear inertias; it is solved with the other equations (loops.py).
Mode changes are events located by the solver, never a sign test inside the right-hand side:

* lock: slipping and f crosses zero → stuck if backward ≤ hold ≤ forward, else it slips the other
  way; armed where the step starts with a capacity (forward > backward) or with f within SLIP_ZERO
  of zero: with no capacity a crossing changes no effort and is not located;
* engage: slipping with |f| > SLIP_ZERO and min(forward − backward, −direction · f) rises through
  SLIP_ZERO (a capacity rising from zero finds the slip against the direction an unlocated crossing
  left): the direction turns to the sign of f;
* unlock: stuck and hold rises through forward (slip forward) or falls through backward (backward);
* reverse: slipping against its direction (−direction · f > SLIP_ZERO) right after another event
  (one that set the slip): the direction turns to the sign of f at once, so the friction never
  drives its own slip; a lock whose condition starts within SLIP_ZERO of zero (an unlock leaves
  the slip zero only to within rounding, of either sign) rises "from zero" when it passes SLIP_ZERO;
* at the start: stuck if f = 0 and the hold is strictly within capacity, else slipping in the sign of f
  (or the way the hold pushes).

The slip is then exactly constant while stuck (zero up to the root-finding tolerance at the lock),
and every change of mode is one event.
"""

from __future__ import annotations

import sympy

from powerbond.errors import ModelError, Problem

from .derive import CausalForm, Node
from .jacobian import partial
from .program import AFTER_EVENT, FROM_ZERO, SETTLED, SLIP_ZERO, Assign, EventCode, Step
from .dependent import resolve

HALF = sympy.Rational(1, 2)


def hold_nodes(form: CausalForm, steps: list[Step]) -> list[Node]:
    """One implicit node per friction element: ``df/dt = 0`` with its effort equal to ``hold``.

    ``steps`` are the ordered assignments without these nodes (``hold`` still a free symbol).
    """
    if not form.friction:
        return []
    rates = {s.symbol: s.received for s in form.storage.values() if s.integral}
    rates.update({form.signals[name]: rate for name, rate in form.signal_rates.items()})
    slips = resolve(steps, [f.flow for f in form.friction.values()])
    holds = {f.hold for f in form.friction.values()}
    efforts = {f.effort for f in form.friction.values()}
    coupled = _coupled(steps, holds | efforts | {f.stuck for f in form.friction.values()})
    nodes = []
    for friction in form.friction.values():
        element = form.graph.elements[friction.name]
        slip = friction.flow.xreplace(slips)
        if slip.free_symbols & (holds | efforts):
            raise ModelError(Problem("the slip of this friction element depends on friction efforts without an "
                                     "inertia in between; put an inertia on each side", f"element '{friction.name}'",
                                     element.line))
        stuck_here = {friction.stuck: sympy.Integer(1)}
        rate = partial(slip, form.time)
        for state in sorted(slip.free_symbols & rates.keys(), key=str):
            rate += partial(slip, state) * rates[state].xreplace(coupled).xreplace(stuck_here)
        if friction.hold not in rate.free_symbols:
            raise ModelError(Problem("no effort of this friction element can hold it stuck (its slip does not "
                                     "depend on an inertia it drives)", f"element '{friction.name}'", element.line))
        nodes.append(Node(friction.hold, rate, friction.name, implicit=True))
    return nodes


def _coupled(steps: list[Step], seeds: set[sympy.Symbol]) -> dict[sympy.Symbol, sympy.Expr]:
    """The assignments of ``steps`` (in program order) that reach ``seeds`` (the holds, the stuck flags
    and the friction efforts), each resolved down to the seeds and to assignments that do not reach
    them. A hold's rate inlines only these: what the holds cannot change (an engine's torque, a
    road load) stays one assignment before the block, computed once, not in every residual."""
    coupled: dict[sympy.Symbol, sympy.Expr] = {}
    for step in steps:
        if isinstance(step, Assign) and step.expr.free_symbols & (seeds | coupled.keys()):
            coupled[step.target] = step.expr.xreplace(coupled)
    return coupled


def friction_events(form: CausalForm) -> list[EventCode]:
    """The lock, unlock and initial events of every friction element (module docstring)."""
    events = []
    for f in form.friction.values():
        if f.forward is None:  # a freewheel
            within = f.backward <= f.hold
            pushed = sympy.Integer(-1)
        else:
            within = sympy.And(f.backward <= f.hold, f.hold <= f.forward)
            pushed = sympy.Piecewise((1, f.hold > f.forward), (-1, f.hold < f.backward), (f.direction, True))
        holds = sympy.Piecewise((1, within), (0, True))
        slipping, stuck = f.stuck < HALF, f.stuck > HALF
        # the slip has crossed zero: its sign now is the way it slips on (a hold beyond capacity the
        # other way turns it back at the next crossing); exactly at rest, the way the hold pushes
        moving = sympy.Piecewise((-1, f.flow < 0), (1, f.flow > 0), (pushed, True)) \
            if f.forward is not None else sympy.Integer(-1)
        if f.forward is None:
            events.append(EventCode(f"{f.name}.lock", -f.direction * f.flow, FROM_ZERO, slipping,
                                    ((f.stuck, holds), (f.direction, moving))))
        else:
            # with no capacity the slip's crossings change no effort: they are not located (a converter's
            # open lock-up clutch crosses at every coupling point), unless the slip starts the step
            # within SLIP_ZERO of zero (a brake applied to a wheel at rest: the capacity that rises
            # moves it); engage (the slip beyond SLIP_ZERO: nearer, that is the lock's): a capacity
            # that rises from zero while the slip runs against the direction turns the direction to
            # the slip's sign
            width = f.forward - f.backward
            events.append(EventCode(f"{f.name}.lock", -f.direction * f.flow, FROM_ZERO,
                                    sympy.And(slipping, sympy.Or(width > 0, sympy.Abs(f.flow) <= SLIP_ZERO)),
                                    ((f.stuck, holds), (f.direction, moving))))
            events.append(EventCode(f"{f.name}.engage", sympy.Min(width, -f.direction * f.flow) - SLIP_ZERO, 1,
                                    sympy.And(slipping, sympy.Abs(f.flow) > SLIP_ZERO),
                                    ((f.direction, sympy.Piecewise((-1, f.flow < 0), (1, True))),)))
        events.append(EventCode(f"{f.name}.reverse", -f.direction * f.flow - SLIP_ZERO, AFTER_EVENT, slipping,
                                ((f.direction, sympy.Piecewise((-1, f.flow < 0), (1, True))),)))
        if f.forward is not None:
            events.append(EventCode(f"{f.name}.unlock_forward", f.hold - f.forward, SETTLED, stuck,
                                    ((f.stuck, sympy.Integer(0)), (f.direction, sympy.Integer(1)))))
        events.append(EventCode(f"{f.name}.unlock_backward", f.backward - f.hold, SETTLED, stuck,
                                ((f.stuck, sympy.Integer(0)), (f.direction, sympy.Integer(-1)))))
        # at the start stuck only strictly within the capacity: an unlock event must see its function
        # rise from below zero (a zero capacity holding zero would never let go)
        strictly = f.backward < f.hold if f.forward is None else sympy.And(f.backward < f.hold, f.hold < f.forward)
        start_stuck = sympy.Piecewise((1, sympy.And(sympy.Eq(f.flow, 0), strictly)), (0, True))
        events.append(EventCode(f"{f.name}.start", sympy.Integer(0), 0, None,
                                ((f.stuck, start_stuck), (f.direction, moving)), initial=True))
    return events

