"""Breakpoints: times where the right-hand side jumps because a condition on ``t`` changes.

A relation ``lhs op rhs`` whose sides depend on ``t`` and parameters only, and are affine in ``t``,
switches at t* = −d(0)/d′ with d = lhs − rhs. Solvers stop exactly at each t* and restart, so a
fixed or variable step never smears the switch (docs/conventions.md §5).
"""

from __future__ import annotations

import sympy
from sympy.core.relational import Relational


def find_breakpoints(expressions, time: sympy.Symbol, parameters: set[sympy.Symbol]) -> list[sympy.Expr]:
    found: list[sympy.Expr] = []
    seen: set[sympy.Expr] = set()
    allowed = parameters | {time}
    for expr in expressions:
        for relation in expr.atoms(Relational):
            difference = relation.lhs - relation.rhs
            symbols = difference.free_symbols
            if time not in symbols or not symbols <= allowed:
                continue
            slope = sympy.diff(difference, time)
            if slope.free_symbols & {time} or slope == 0:
                continue
            root = sympy.together(-difference.xreplace({time: sympy.Integer(0)}) / slope)
            if root not in seen:
                seen.add(root)
                found.append(root)
    return found
