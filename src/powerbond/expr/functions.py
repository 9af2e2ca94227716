"""The fixed set of math functions: arity, numeric implementation and sympy builder.

=========================================  =============================================
one argument                               sin cos tan asin acos atan sinh cosh tanh exp
                                           log (natural) log10 sqrt abs sign floor ceil
two arguments                              atan2(y, x) hypot(x, y) pow(x, y)
three arguments                            clamp(x, lo, hi) = min(max(x, lo), hi)
two or more arguments                      min max
=========================================  =============================================

``sign(0) == 0``. ``atan2(0, 0)`` is 0 numerically (as in C) but ``nan`` in sympy. Callers may allow extra (user) functions, given as name -> arity.
:func:`check_calls` lists what is wrong with the calls of an expression.
"""

from __future__ import annotations

import math
from types import MappingProxyType
from typing import Callable, Mapping, NamedTuple

from .nodes import Call, Expr


class Arity(NamedTuple):
    """How many arguments a function takes: ``minimum`` to ``maximum`` (None = no limit)."""

    minimum: int
    maximum: int | None

    def accepts(self, count: int) -> bool:
        return count >= self.minimum and (self.maximum is None or count <= self.maximum)

    def __str__(self) -> str:
        plural = "" if self.minimum == 1 else "s"
        if self.maximum is None:
            return f"at least {self.minimum} argument{plural}"
        if self.maximum == self.minimum:
            return f"{self.minimum} argument{plural}"
        return f"{self.minimum} to {self.maximum} arguments"


def as_arity(spec: int | Arity | tuple) -> Arity:
    """An :class:`Arity` from an exact count or a (minimum, maximum) pair."""
    if isinstance(spec, Arity):
        return spec
    if isinstance(spec, int) and not isinstance(spec, bool):
        return Arity(spec, spec)
    minimum, maximum = spec
    return Arity(minimum, maximum)


def arity_problem(name: str, arity: Arity, count: int) -> str | None:
    """The message for calling ``name`` with ``count`` arguments, or None when that is fine."""
    if arity.accepts(count):
        return None
    return f"{name}() takes {arity}, got {count}"


def _sign(x: float) -> float:
    return 1.0 if x > 0 else -1.0 if x < 0 else 0.0 if x == 0 else x


def _clamp(x: float, lo: float, hi: float) -> float:
    return min(max(x, lo), hi)


_ONE = Arity(1, 1)
_TWO = Arity(2, 2)
_MANY = Arity(2, None)

_TABLE: dict[str, tuple[Arity, Callable[..., float]]] = {
    "sin": (_ONE, math.sin), "cos": (_ONE, math.cos), "tan": (_ONE, math.tan),
    "asin": (_ONE, math.asin), "acos": (_ONE, math.acos), "atan": (_ONE, math.atan),
    "atan2": (_TWO, math.atan2),
    "sinh": (_ONE, math.sinh), "cosh": (_ONE, math.cosh), "tanh": (_ONE, math.tanh),
    "exp": (_ONE, math.exp), "log": (_ONE, math.log), "log10": (_ONE, math.log10),
    "sqrt": (_ONE, math.sqrt), "abs": (_ONE, math.fabs), "sign": (_ONE, _sign),
    "min": (_MANY, lambda *xs: float(min(xs))), "max": (_MANY, lambda *xs: float(max(xs))),
    "floor": (_ONE, lambda x: float(math.floor(x))), "ceil": (_ONE, lambda x: float(math.ceil(x))),
    "hypot": (_TWO, math.hypot), "pow": (_TWO, math.pow),
    "clamp": (Arity(3, 3), _clamp),
}

#: Function name -> :class:`Arity` of every built-in math function.
MATH_FUNCTIONS: Mapping[str, Arity] = MappingProxyType({name: arity for name, (arity, _) in _TABLE.items()})
#: Function name -> numeric implementation (floats in, float out).
NUMERIC_FUNCTIONS: Mapping[str, Callable[..., float]] = MappingProxyType({name: fn for name, (_, fn) in _TABLE.items()})


def sympy_functions() -> dict[str, Callable]:
    """Function name -> sympy builder (imports sympy; call only when sympy is wanted)."""
    import sympy

    return {
        "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan,
        "asin": sympy.asin, "acos": sympy.acos, "atan": sympy.atan, "atan2": sympy.atan2,
        "sinh": sympy.sinh, "cosh": sympy.cosh, "tanh": sympy.tanh,
        "exp": sympy.exp, "log": sympy.log, "log10": lambda x: sympy.log(x, 10),
        "sqrt": sympy.sqrt, "abs": sympy.Abs, "sign": sympy.sign,
        "min": sympy.Min, "max": sympy.Max, "floor": sympy.floor, "ceil": sympy.ceiling,
        "hypot": lambda x, y: sympy.sqrt(x**2 + y**2), "pow": sympy.Pow,
        "clamp": lambda x, lo, hi: sympy.Min(sympy.Max(x, lo), hi),
    }


def check_calls(expr: Expr, extra: Mapping[str, int | Arity] | None = None) -> list[str]:
    """Problems with the function calls in ``expr``: unknown functions, wrong argument counts.

    ``extra`` allows more functions (name -> arity); it overrides a built-in of the same name.
    Each message appears once, in the order the calls occur.
    """
    allowed = dict(MATH_FUNCTIONS)
    allowed.update({name: as_arity(spec) for name, spec in (extra or {}).items()})
    problems: list[str] = []
    for node in expr.walk():
        if not isinstance(node, Call):
            continue
        arity = allowed.get(node.func)
        message = f"unknown function {node.func!r}" if arity is None else arity_problem(node.func, arity, len(node.args))
        if message and message not in problems:
            problems.append(message)
    return problems


#: Same as :func:`check_calls`.
check = check_calls
