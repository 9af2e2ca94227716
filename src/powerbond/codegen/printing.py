"""What the C and Python printers share: a fixed symbol → name mapping and exact number literals.

Expressions reaching the printers are sympy objects built by powerbond (never text); plain Python
numbers are wrapped with :func:`as_sympy`.
"""

from __future__ import annotations

import sympy


class UnknownSymbolError(KeyError):
    """An expression uses a symbol that has no name (not time, a state, a parameter or a target)."""


def as_sympy(value) -> sympy.Basic:
    """A sympy object as it is; an int or float as a sympy number."""
    if isinstance(value, sympy.Basic):
        return value
    if isinstance(value, bool):
        return sympy.true if value else sympy.false
    if isinstance(value, int):
        return sympy.Integer(value)
    return sympy.Float(float(value))


class MappedNames:
    """Printer mixin: symbols through ``self._names``, numbers through ``self.literal(float)``."""

    def __init__(self, names: dict[sympy.Symbol, str], settings: dict):
        super().__init__(settings)
        self._names = dict(names)

    def literal(self, value: float) -> str:  # pragma: no cover - overridden
        raise NotImplementedError

    def expr(self, expr) -> str:
        """The text of one expression (an rvalue)."""
        return self._print(as_sympy(expr))

    def _print_Symbol(self, expr):
        try:
            return self._names[expr]
        except KeyError:
            raise UnknownSymbolError(f"symbol {expr.name!r} is not time, a state, a parameter or an earlier target") from None

    _print_Dummy = _print_Symbol

    def _print_Integer(self, expr):
        return self.literal(float(int(expr)))

    def _print_Rational(self, expr):
        return self.literal(int(expr.p) / int(expr.q))

    def _print_Float(self, expr):
        return self.literal(float(expr))

    def _print_NumberSymbol(self, expr):
        return self.literal(float(expr))

    _print_Pi = _print_Exp1 = _print_EulerGamma = _print_GoldenRatio = _print_NumberSymbol

    def _print_Infinity(self, expr):
        return self.literal(float("inf"))

    def _print_NegativeInfinity(self, expr):
        return self.literal(float("-inf"))

    def _print_NaN(self, expr):
        return self.literal(float("nan"))

    _print_ComplexInfinity = _print_NaN

    # -- tables: runtime calls on the data in the parameter vector (equations/lookup.py) ----------
    def _table(self, function: str, expr) -> str:
        *arguments, offset = expr.args
        return f"{function}(p, {self._print(offset)}, {', '.join(self._print(a) for a in arguments)})"

    def _print_Lookup1(self, expr):
        return self._table("pb_lookup1", expr)

    def _print_Slope1(self, expr):
        return self._table("pb_slope1", expr)

    def _print_Lookup2(self, expr):
        return self._table("pb_lookup2", expr)

    def _print_Lookup2DU(self, expr):
        return self._table("pb_lookup2_du", expr)

    def _print_Lookup2DW(self, expr):
        return self._table("pb_lookup2_dw", expr)

    def _print_Lookup2DUW(self, expr):
        return self._table("pb_lookup2_duw", expr)
