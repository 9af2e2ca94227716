"""Storage elements in derivative causality (docs/conventions.md §3.2).

A dependent inertia receives its flow ψ(x, t) from the rest of the graph, so its momentum is
p = m·ψ (or Φ⁻¹(ψ)) and its effort is the total time derivative

    e = dp/dt = (dp/dψ) · (Σ_j ∂ψ/∂x_j · dx_j/dt + ∂ψ/∂t),

where dx_j/dt of the independent states depend on these efforts again. The efforts z of all
dependent elements therefore solve z = M(x, t)·(φ(x, t, z)) — linear in z for any junction
structure — which is solved symbolically (≤ 3 unknowns) or as an implicit block. A dependent
capacitor is the dual: q = c·ψ(x, t), f = dq/dt.
"""

from __future__ import annotations

import sympy

from powerbond.errors import ModelError, Problem

from .derive import CausalForm
from .laws import is_linear_in
from .loops import SYMBOLIC_LIMIT, Loop
from .program import Assign, ImplicitBlock, Step


def resolve(steps: list[Step]) -> dict[sympy.Symbol, sympy.Expr]:
    """Each assigned symbol as an expression of states, parameters, time and block unknowns."""
    resolved: dict[sympy.Symbol, sympy.Expr] = {}
    for step in steps:
        if isinstance(step, Assign):
            resolved[step.target] = step.expr.xreplace(resolved)
    return resolved


def eliminate_dependent(form: CausalForm, steps: list[Step]) -> tuple[list[Step], Loop | None]:
    """Steps that compute the efforts (flows) of dependent inertias (capacitors) from the states."""
    dependent = [s for s in form.storage.values() if not s.integral]
    if not dependent:
        return [], None
    resolved = resolve(steps)
    opaque = {u for step in steps if isinstance(step, ImplicitBlock) for u in step.unknowns}
    independent = [s for s in form.storage.values() if s.integral]
    rates = {s.symbol: s.input.xreplace(resolved) for s in independent}
    unknowns = [s.output for s in dependent]
    residuals = []
    for storage in dependent:
        psi = storage.input.xreplace(resolved)
        if psi.free_symbols & (set(unknowns) | opaque):
            element = form.graph.elements[storage.name]
            raise ModelError(Problem(
                "derivative causality whose imposed variable depends on other efforts through an algebraic "
                "loop or another dependent element is not supported; add a compliance or resistance",
                f"element '{storage.name}'", element.line))
        rate = sum((sympy.diff(psi, state) * rate for state, rate in rates.items()), sympy.diff(psi, form.time))
        slope = sympy.diff(storage.stored_from_output, storage.input).xreplace({storage.input: psi})
        residuals.append(storage.output - slope * rate)
    names = tuple(s.name for s in dependent)
    symbols = tuple(str(u) for u in unknowns)
    linear = all(is_linear_in(r, unknowns) for r in residuals)
    if linear and len(unknowns) <= SYMBOLIC_LIMIT:
        matrix = sympy.Matrix([[sympy.diff(r, u) for u in unknowns] for r in residuals])
        zero = {u: sympy.Integer(0) for u in unknowns}
        solution = matrix.LUsolve(sympy.Matrix([-r.xreplace(zero) for r in residuals]))
        steps_out = [Assign(u, sympy.together(v)) for u, v in zip(unknowns, solution)]
        return steps_out, Loop(names, symbols, "symbolic", True)
    jacobian = tuple(tuple(sympy.diff(r, u) for u in unknowns) for r in residuals)
    block = ImplicitBlock(tuple(unknowns), (), tuple(residuals), jacobian, label=", ".join(names))
    return [block], Loop(names, symbols, "numeric", linear)
