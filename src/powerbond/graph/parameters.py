"""Parameter values: definitions may be expressions of other parameters (``t_r: (a + b) / v``).

Overrides (``--set NAME=VALUE``) replace a definition before anything is evaluated; the rest are
evaluated in dependency order. A cycle is an error that names the parameters in it.
"""

from __future__ import annotations

import math
from typing import Mapping

from powerbond.errors import ModelError, Problem
from powerbond.expr import Expr, ExpressionError, evaluate


def resolve_parameters(definitions: Mapping[str, Expr], overrides: Mapping[str, float] | None = None,
                       *, lines: Mapping[str, int] | None = None) -> dict[str, float]:
    """Numeric values of every parameter, in declaration order, after ``overrides``."""
    overrides = dict(overrides or {})
    lines = lines or {}
    unknown = [name for name in overrides if name not in definitions]
    if unknown:
        known = ", ".join(definitions) or "none"
        raise ModelError([Problem(f"no such parameter (parameters: {known})", f"--set {name}") for name in unknown])
    values: dict[str, float] = {}
    for name, value in overrides.items():
        values[name] = _finite(float(value), name, lines)
    visiting: list[str] = []

    def value_of(name: str) -> float:
        if name in values:
            return values[name]
        if name in visiting:
            cycle = visiting[visiting.index(name):] + [name]
            raise ModelError(Problem(f"parameters depend on each other in a cycle: {' -> '.join(cycle)}",
                                     f"parameter '{name}'", lines.get(name)))
        if name not in definitions:
            raise ModelError(Problem(f"unknown name '{name}'", f"parameter '{visiting[-1]}'" if visiting else ""))
        visiting.append(name)
        expr = definitions[name]
        env = {used: value_of(used) for used in sorted(expr.names())}
        visiting.pop()
        try:
            result = evaluate(expr, env)
        except (ExpressionError, ArithmeticError, ValueError) as error:
            raise ModelError(Problem(f"cannot evaluate {expr}: {error}", f"parameter '{name}'", lines.get(name))) from None
        values[name] = _finite(result, name, lines)
        return values[name]

    for name in definitions:
        value_of(name)
    return {name: values[name] for name in definitions}


def _finite(value: float, name: str, lines: Mapping[str, int]) -> float:
    if not math.isfinite(value):
        raise ModelError(Problem(f"value is {value}, not a finite number", f"parameter '{name}'", lines.get(name)))
    return value
