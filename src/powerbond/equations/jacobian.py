"""Exact Jacobian d(dx/dt)/dx by forward-mode differentiation through the straight-line program.

For each step ``v = g(w_1, …)``: dv/dx_j = Σ_k ∂g/∂w_k · dw_k/dx_j, kept sparse (only the states a
variable depends on). Each non-trivial derivative becomes a step of its own, so the Jacobian is
straight-line code as well. Programs with implicit blocks get ``None`` (finite differences).
"""

from __future__ import annotations

import sympy

from .program import Assign, Step


def forward_jacobian(steps: list[Step], derivatives: list[sympy.Expr], states: list[sympy.Symbol]
                     ) -> tuple[list[Assign], list[tuple[int, int, sympy.Expr]]] | None:
    if any(not isinstance(step, Assign) for step in steps):
        return None
    gradient: dict[sympy.Symbol, dict[int, sympy.Expr]] = {state: {j: sympy.Integer(1)} for j, state in enumerate(states)}
    extra: list[Assign] = []
    counter = 0

    def differentiate(expr: sympy.Expr) -> dict[int, sympy.Expr]:
        total: dict[int, sympy.Expr] = {}
        for symbol in expr.free_symbols:
            inner = gradient.get(symbol)
            if not inner:
                continue
            partial = sympy.diff(expr, symbol)
            if partial == 0:
                continue
            for j, d in inner.items():
                total[j] = total.get(j, sympy.Integer(0)) + partial * d
        return {j: d for j, d in total.items() if d != 0}

    for step in steps:
        derivative = differentiate(step.expr)
        if not derivative:
            continue
        named = {}
        for j, d in derivative.items():
            if d.is_Number or d.is_Symbol:
                named[j] = d
            else:
                symbol = sympy.Symbol(f"d{counter}", real=True)
                counter += 1
                extra.append(Assign(symbol, d))
                named[j] = symbol
        gradient[step.target] = named
    entries = []
    for i, expr in enumerate(derivatives):
        for j, d in sorted(differentiate(expr).items()):
            entries.append((i, j, d))
    return extra, entries
