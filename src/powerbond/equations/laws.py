"""Constitutive laws as sympy expressions, and their inversion (docs/conventions.md §2, §4).

A law given in one causal form and needed in the other is inverted symbolically when the inverse
is unique (linear in the variable, or a single solution from ``sympy.solve`` for laws without
``abs``/``sign``/``min``/``max``/conditions); otherwise the caller solves it numerically at run
time as a one-unknown implicit equation.
"""

from __future__ import annotations

import sympy

_NONSMOOTH = (sympy.Abs, sympy.sign, sympy.Min, sympy.Max, sympy.Piecewise, sympy.floor, sympy.ceiling, sympy.Mod)


def is_linear_in(expr: sympy.Expr, variables) -> bool:
    """True when ``expr`` is affine in ``variables`` (its gradient does not depend on them)."""
    variables = set(variables)
    if not (expr.free_symbols & variables):
        return True
    for variable in variables:
        slope = sympy.diff(expr, variable)
        if slope.free_symbols & variables or slope.has(sympy.Piecewise, sympy.DiracDelta, sympy.Heaviside):
            return False
    return True


def invert(expr: sympy.Expr, variable: sympy.Symbol, value: sympy.Expr) -> sympy.Expr | None:
    """The unique ``variable`` with ``expr(variable) = value``, or ``None`` when none is found."""
    if variable not in expr.free_symbols:
        return None
    if is_linear_in(expr, [variable]):
        slope = sympy.diff(expr, variable)
        if slope == 0:
            return None
        offset = expr.xreplace({variable: sympy.Integer(0)})
        return (value - offset) / slope
    if expr.has(*_NONSMOOTH):
        return None
    unknown = sympy.Dummy("y")
    try:
        solutions = sympy.solve(sympy.Eq(expr, unknown), variable, dict=False)
    except (NotImplementedError, ValueError, TypeError, RecursionError):
        return None
    if len(solutions) != 1:
        return None
    solution = solutions[0]
    if solution.has(sympy.I) or solution.has(sympy.zoo, sympy.nan):
        return None
    return solution.xreplace({unknown: value})
