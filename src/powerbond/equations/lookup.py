"""Table lookups as sympy functions, so that the equations can use and differentiate them.

``Lookup1(u, offset)`` is a 1-D table and ``Lookup2(u, w, offset)`` a 2-D one, linear (bilinear)
and clamped (powerbond.graph.tables). ``offset`` is a parameter symbol whose run-time value is
where the table's data start in the parameter vector, so the data are never compiled in
(docs/tables-and-signals.md). The derivatives are the cell slopes — piecewise constant, zero
beyond the ends — which is what the exact Jacobian needs:

    d Lookup1/du = Slope1,   d Lookup2/du = Lookup2DU,   d Lookup2/dw = Lookup2DW,
    d² Lookup2/du dw = Lookup2DUW (the bilinear cross term); higher derivatives are 0.
"""

from __future__ import annotations

import sympy


class _TableFunction(sympy.Function):
    is_real = True
    #: argument position (1-based) → derivative class name; positions not listed give 0
    derivatives: dict[int, str] = {}

    def fdiff(self, argindex=1):
        name = self.derivatives.get(argindex)
        return _CLASSES[name](*self.args) if name else sympy.Integer(0)


class Lookup1(_TableFunction):
    nargs = 2
    derivatives = {1: "Slope1"}


class Slope1(_TableFunction):
    nargs = 2


class Lookup2(_TableFunction):
    nargs = 3
    derivatives = {1: "Lookup2DU", 2: "Lookup2DW"}


class Lookup2DU(_TableFunction):
    nargs = 3
    derivatives = {2: "Lookup2DUW"}


class Lookup2DW(_TableFunction):
    nargs = 3
    derivatives = {1: "Lookup2DUW"}


class Lookup2DUW(_TableFunction):
    nargs = 3


_CLASSES = {cls.__name__: cls for cls in (Lookup1, Slope1, Lookup2, Lookup2DU, Lookup2DW, Lookup2DUW)}
#: Every table function, by name (the code generators print each as a runtime call).
TABLE_FUNCTIONS = dict(_CLASSES)


#: Derivative orders of each table function, per table argument.
ORDERS = {"Lookup1": (0,), "Slope1": (1,), "Lookup2": (0, 0), "Lookup2DU": (1, 0), "Lookup2DW": (0, 1),
          "Lookup2DUW": (1, 1)}


def numeric_tables(expr: sympy.Basic, tables: dict) -> sympy.Basic:
    """``expr`` with every table call whose arguments are numbers replaced by its value;
    ``tables`` maps each offset symbol to its :class:`~powerbond.graph.Table`."""
    def value(call):
        *arguments, offset = call.args
        table = tables[offset]
        return sympy.Float(table.partial(*[float(a) for a in arguments], orders=ORDERS[type(call).__name__]))

    return expr.replace(lambda e: isinstance(e, _TableFunction) and all(a.is_number for a in e.args[:-1]), value)


def table_offset_name(name: str) -> str:
    """The parameter name that holds table ``name``'s data offset (cannot clash with a model name)."""
    return f"table:{name}"


def input_offset_name(name: str) -> str:
    return f"input:{name}"
