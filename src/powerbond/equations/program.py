"""The straight-line program: what the equations layer hands to code generation.

A :class:`Program` computes, from time ``t``, the state vector ``x`` and the parameter vector ``p``:

1. ``steps`` in order — each an :class:`Assign` (``target = expr``) or an :class:`ImplicitBlock`
   (unknowns solved from residual equations by Newton's method at run time);
2. ``derivatives`` — dx_i/dt, one expression per state;
3. ``outputs`` — the reported signals (bond efforts and flows, element powers, …).

Every expression uses only: the time symbol, state symbols, parameter symbols and the targets of
earlier steps. ``jacobian`` (when given) holds exact entries d(dx_i/dt)/dx_j computed after
``jacobian_steps`` (assignments, and :class:`BlockSensitivity` solves for the implicit blocks'
unknowns), for the rows of the states before the quadratures (no method reads a quadrature's
row); when it is ``None`` (a program built by hand) the code generator differentiates numerically.
``breakpoints`` are expressions of the parameters only: times at which the right-hand side is
discontinuous (``t <= l/v`` gives ``l/v``); solvers stop and restart exactly there.
``events`` are zero crossings located by the solvers, each followed by assignments to states or
discrete variables (entries of ``p`` named in ``discrete_names``, which events may change).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Union

if TYPE_CHECKING:  # only the annotations: the cached path never imports sympy
    import sympy


@dataclass(frozen=True)
class Assign:
    """``target = expr``."""

    target: sympy.Symbol
    expr: sympy.Expr


@dataclass(frozen=True)
class ImplicitBlock:
    """Unknowns ``u`` with residuals ``r(u) = 0``, solved by damped Newton at run time.

    ``inner`` are assignments evaluated from the current guess of the unknowns before the residuals
    (the torn part of an algebraic loop). ``jacobian[i][j] = d residuals[i] / d unknowns[j]`` as a
    total derivative through ``inner``. ``label`` names the elements involved, for messages.
    """

    unknowns: tuple[sympy.Symbol, ...]
    inner: tuple[Assign, ...]
    residuals: tuple[sympy.Expr, ...]
    jacobian: tuple[tuple[sympy.Expr, ...], ...]
    label: str = ""

    def is_linear(self) -> bool:
        """Whether the residuals are linear in the unknowns: no entry of the Jacobian depends on
        them, through ``inner`` either (the frictions' holds; code generation then solves the block
        without evaluating its Jacobian twice)."""
        depends = set(self.unknowns)
        for step in self.inner:
            if step.expr.free_symbols & depends:
                depends.add(step.target)
        return not any(entry.free_symbols & depends for row in self.jacobian for entry in row)


Step = Union[Assign, ImplicitBlock]


@dataclass(frozen=True)
class BlockSensitivity:
    """The slopes of an implicit block's unknowns u with respect to the states, by the implicit function
    theorem: r(u, x) = 0 gives ``matrix`` · D = −R, where ``matrix`` is the block's ∂r/∂u at its solution
    and ``slopes[k][b]`` = ∂r_b/∂x_j for the k-th state j the block reads (u held; R's column k);
    D's column k, du_a/dx_j, goes to ``targets[k][a]``. A Jacobian step (``Program.jacobian_steps``),
    solved at run time on the LU of ``matrix``."""

    matrix: tuple[tuple[sympy.Expr, ...], ...]
    slopes: tuple[tuple[sympy.Expr, ...], ...]
    targets: tuple[tuple[sympy.Symbol, ...], ...]
    label: str = ""


JacobianStep = Union[Assign, BlockSensitivity]


#: Event directions of a friction element's mode changes (docs/conventions.md §6): its lock rises
#: from exactly zero too (a slip leaving rest); its unlock as well, and it also fires at once wherever
#: another firing leaves its guard holding and its condition above zero (a capacity dropped by an event);
#: its reverse fires only so, never at a crossing (a slip that an event left running against the
#: friction's direction).
FROM_ZERO, SETTLED, AFTER_EVENT = 3, 4, 5
#: A friction's slip within this of zero counts as zero [its flow's units]: a lock or an unlock leaves
#: the slip zero only to within rounding (about 1e-12), of either sign; a lock condition that starts
#: within it rises "from zero" (runtime.c PB_SLIP_ZERO), and a reverse needs more than it.
SLIP_ZERO = 1e-9


@dataclass(frozen=True)
class EventCode:
    """Event ``name``: when ``condition`` crosses zero in ``direction`` (+1 rising: from < 0 to >= 0,
    −1 falling, 0 both; :data:`FROM_ZERO` and :data:`SETTLED` for friction modes) while ``guard`` (a condition or None) holds, assign ``target = expr`` for
    each assignment, every value computed before any is written. ``initial`` events are applied
    once at the start instead."""

    name: str
    condition: sympy.Expr
    direction: int
    guard: sympy.Basic | None
    assignments: tuple[tuple[sympy.Symbol, sympy.Expr], ...]
    initial: bool = False


@dataclass(frozen=True)
class Program:
    time: sympy.Symbol
    states: tuple[sympy.Symbol, ...]
    parameters: tuple[sympy.Symbol, ...]
    steps: tuple[Step, ...]
    derivatives: tuple[sympy.Expr, ...]
    outputs: tuple[sympy.Expr, ...]
    breakpoints: tuple[sympy.Expr, ...] = ()
    jacobian_steps: tuple[JacobianStep, ...] = ()
    jacobian: tuple[tuple[int, int, sympy.Expr], ...] | None = None
    state_names: tuple[str, ...] = field(default=())
    output_names: tuple[str, ...] = field(default=())
    parameter_names: tuple[str, ...] = field(default=())
    events: tuple[EventCode, ...] = ()
    discrete_names: tuple[str, ...] = ()
    #: The last ``n_quadratures`` states are integrals nothing in the program reads (activities).
    n_quadratures: int = 0
    #: The states the mixed Euler always takes implicitly (indices; the model file's ``stiff``).
    stiff_states: tuple[int, ...] = ()
    #: ``(element, kind, law, expression text)`` of the laws that are constants of the parameters,
    #: which the compiled system checks against each run's values (finite, in range: elements.py).
    law_checks: tuple[tuple[str, str, str, str], ...] = ()

    @property
    def implicit_blocks(self) -> tuple[ImplicitBlock, ...]:
        return tuple(step for step in self.steps if isinstance(step, ImplicitBlock))
