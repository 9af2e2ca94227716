"""Exact Jacobian d(dx/dt)/dx by forward-mode differentiation through the straight-line program.

For each step ``v = g(w_1, …)``: dv/dx_j = Σ_k ∂g/∂w_k · dw_k/dx_j, kept sparse (only the states a
variable depends on). Each non-trivial derivative becomes a step of its own, so the Jacobian is
straight-line code as well. An implicit block r(u, x) = 0 gives du/dx = −(∂r/∂u)⁻¹ ∂r/∂x at its
solution (the implicit function theorem), solved at run time on the LU of its own Jacobian.
"""

from __future__ import annotations

import sympy

from .program import Assign, BlockSensitivity, ImplicitBlock, JacobianStep, Step


def partial(expr: sympy.Expr, symbol: sympy.Symbol) -> sympy.Expr:
    """∂expr/∂symbol, with fast paths for the sums, products and quotients junctions and linear
    laws produce (sympy's general ``diff`` is far slower on thousands of small expressions)."""
    if expr == symbol:
        return sympy.Integer(1)
    if symbol not in expr.free_symbols:
        return sympy.Integer(0)
    if expr.is_Add:
        return sympy.Add(*[partial(arg, symbol) for arg in expr.args])
    if expr.is_Mul:
        holding = [arg for arg in expr.args if symbol in arg.free_symbols]
        if len(holding) == 1:
            rest = sympy.Mul(*[arg for arg in expr.args if arg is not holding[0]])
            return rest * partial(holding[0], symbol)
    if expr.is_Pow and expr.base == symbol and symbol not in expr.exp.free_symbols:
        return expr.exp * symbol ** (expr.exp - 1)
    if isinstance(expr, (sympy.Max, sympy.Min)):
        # the slope of the argument that is the extreme (sympy's diff of Max/Min searches for
        # local zeros and is far slower)
        args = list(expr.args)
        pick = (lambda a, b: a >= b) if isinstance(expr, sympy.Max) else (lambda a, b: a <= b)
        pieces = [(partial(a, symbol), sympy.And(*[pick(a, b) for b in args if b is not a])) for a in args[:-1]]
        return sympy.Piecewise(*pieces, (partial(args[-1], symbol), True))
    if isinstance(expr, sympy.Abs):
        return sympy.sign(expr.args[0]) * partial(expr.args[0], symbol)
    if isinstance(expr, sympy.Piecewise):
        # the conditions' slope is zero wherever it is defined
        return sympy.Piecewise(*[(partial(value, symbol), condition) for value, condition in expr.args])
    # the slope of sign() and of a step is zero wherever it is defined: its DiracDelta goes
    return sympy.diff(expr, symbol).replace(sympy.DiracDelta, lambda *_: sympy.Integer(0))


def forward_jacobian(steps: list[Step], derivatives: list[sympy.Expr], states: list[sympy.Symbol]
                     ) -> tuple[list[JacobianStep], list[tuple[int, int, sympy.Expr]]]:
    """The Jacobian steps and entries ``(i, j, d(dx_i/dt)/dx_j)`` of the ordered ``steps``. An implicit
    block's unknowns get their slopes from the implicit function theorem (:class:`BlockSensitivity`):
    its residuals, the inner assignments substituted, differentiated at fixed unknowns."""
    gradient: dict[sympy.Symbol, dict[int, sympy.Expr]] = {state: {j: sympy.Integer(1)} for j, state in enumerate(states)}
    extra: list[JacobianStep] = []
    counter = 0

    def differentiate(expr: sympy.Expr) -> dict[int, sympy.Expr]:
        total: dict[int, sympy.Expr] = {}
        for symbol in expr.free_symbols:
            inner = gradient.get(symbol)
            if not inner:
                continue
            slope = partial(expr, symbol)
            if slope == 0:
                continue
            for j, d in inner.items():
                total[j] = total.get(j, sympy.Integer(0)) + slope * d
        return {j: d for j, d in total.items() if d != 0}

    def fresh() -> sympy.Symbol:
        nonlocal counter
        counter += 1
        return sympy.Symbol(f"d{counter - 1}", real=True)

    for step in steps:
        if isinstance(step, ImplicitBlock):
            _block_slopes(step, differentiate, fresh, gradient, extra)
            continue
        derivative = differentiate(step.expr)
        if not derivative:
            continue
        named = {}
        for j, d in derivative.items():
            if d.is_Number or d.is_Symbol:
                named[j] = d
            else:
                symbol = fresh()
                extra.append(Assign(symbol, d))
                named[j] = symbol
        gradient[step.target] = named
    entries = []
    for i, expr in enumerate(derivatives):
        for j, d in sorted(differentiate(expr).items()):
            entries.append((i, j, d))
    return extra, entries


def _block_slopes(block: ImplicitBlock, differentiate, fresh, gradient: dict, extra: list) -> None:
    """du/dx for ``block``'s unknowns (into ``gradient``) by one :class:`BlockSensitivity` (into ``extra``)."""
    resolved: dict[sympy.Symbol, sympy.Expr] = {}
    for step in block.inner:
        resolved[step.target] = step.expr.xreplace(resolved)
    slopes: dict[int, list[sympy.Expr]] = {}
    m = len(block.unknowns)
    for b, residual in enumerate(block.residuals):
        for j, d in differentiate(residual.xreplace(resolved)).items():   # the unknowns have no gradient yet
            slopes.setdefault(j, [sympy.Integer(0)] * m)[b] = d
    if not slopes:
        return
    columns = sorted(slopes)
    targets = tuple(tuple(fresh() for _ in block.unknowns) for _ in columns)
    extra.append(BlockSensitivity(matrix=block.jacobian, slopes=tuple(tuple(slopes[j]) for j in columns),
                                  targets=targets, label=block.label))
    for a, unknown in enumerate(block.unknowns):
        gradient[unknown] = {j: targets[k][a] for k, j in enumerate(columns)}
