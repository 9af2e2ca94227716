"""The Program as generated Python source: the fallback backend when no C compiler is available.

Same symbol mapping as the C backend (``t``, ``x[i]``, ``p[i]``, ``v<k>``; ``u[j]``/``c[j]`` inside a
block's residual function) and the same numerics (``pyruntime`` mirrors ``runtime.c``). The source
holds only generated identifiers, numbers and calls to ``math``/runtime helpers: labels and names
from the model are never written into it. It defines ``rhs``, ``outputs``, ``jacobian`` (``None``
for finite differences), ``breakpoints`` and one ``_block<k>`` function per implicit block.
"""

from __future__ import annotations

import sympy
from sympy.printing.pycode import PythonCodePrinter

from powerbond.codegen.c_printer import MAX_MUL_POWER, UnknownSymbolError, power_text
from powerbond.codegen.layout import BlockLayout, block_by_step, build_layout
from powerbond.equations.program import Assign, Program


def py_float(value: float) -> str:
    value = float(value)
    if value != value:
        return "nan"
    if value in (float("inf"), float("-inf")):
        return "inf" if value > 0 else "(-inf)"
    text = repr(value)
    return f"({text})" if value < 0 else text


class PyPrinter(PythonCodePrinter):
    """Python expression printer with a fixed symbol mapping and C-like semantics (see module doc)."""

    def __init__(self, names: dict[sympy.Symbol, str]):
        super().__init__({"fully_qualified_modules": True, "strict": True})
        self._names = dict(names)

    def expr(self, expr) -> str:
        return self._print(sympy.sympify(expr))

    def _print_Symbol(self, expr):
        try:
            return self._names[expr]
        except KeyError:
            raise UnknownSymbolError(f"symbol {expr.name!r} is not time, a state, a parameter or an earlier target") from None

    _print_Dummy = _print_Symbol

    def _print_Integer(self, expr):
        return py_float(float(int(expr)))

    def _print_Rational(self, expr):
        return py_float(int(expr.p) / int(expr.q))

    def _print_Float(self, expr):
        return py_float(float(expr))

    def _print_NumberSymbol(self, expr):
        return py_float(float(expr))

    _print_Pi = _print_Exp1 = _print_EulerGamma = _print_GoldenRatio = _print_NumberSymbol

    def _print_Infinity(self, expr):
        return "inf"

    def _print_NegativeInfinity(self, expr):
        return "(-inf)"

    def _print_NaN(self, expr):
        return "nan"

    _print_ComplexInfinity = _print_NaN

    def _print_BooleanTrue(self, expr):
        return "True"

    def _print_BooleanFalse(self, expr):
        return "False"

    def _print_Relational(self, expr):
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _args(self, expr):
        return [self._print(a) for a in sorted(expr.args, key=sympy.default_sort_key)]

    def _print_And(self, expr):
        return "(" + " and ".join(self._args(expr)) + ")"

    def _print_Or(self, expr):
        return "(" + " or ".join(self._args(expr)) + ")"

    def _print_Not(self, expr):
        return f"(not {self._print(expr.args[0])})"

    def _print_Xor(self, expr):
        return "_xor(" + ", ".join(self._args(expr)) + ")"

    def _print_Piecewise(self, expr):
        text = "nan"
        for value, cond in reversed(expr.args):
            if cond == sympy.true:
                text = self._print(value)
            elif cond != sympy.false:
                text = f"({self._print(value)} if {self._print(cond)} else {text})"
        return f"({text})"

    def _print_Abs(self, expr):
        return f"math.fabs({self._print(expr.args[0])})"

    def _print_sign(self, expr):
        return f"_sign({self._print(expr.args[0])})"

    def _print_Mod(self, expr):
        return f"_mod({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_Heaviside(self, expr):
        half = "0.5" if len(expr.args) == 1 else self._print(expr.args[1])
        return f"_heaviside({self._print(expr.args[0])}, {half})"

    def _print_floor(self, expr):
        return f"_floor({self._print(expr.args[0])})"

    def _print_ceiling(self, expr):
        return f"_ceil({self._print(expr.args[0])})"

    def _fold(self, name, expr):
        args = [self._print(a) for a in expr.args]
        text = args[0]
        for arg in args[1:]:
            text = f"{name}({text}, {arg})"
        return text

    def _print_Min(self, expr):
        return self._fold("_fmin", expr)

    def _print_Max(self, expr):
        return self._fold("_fmax", expr)

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.base, expr.exp
        if exp.is_Integer and 0 < abs(int(exp)) <= MAX_MUL_POWER:
            return power_text(self._print(base), int(exp), half=False, sqrt="math.sqrt")
        if exp.is_Rational and exp.q == 2 and abs(exp.p) <= 2 * MAX_MUL_POWER + 1:
            return power_text(self._print(base), int(exp.p), half=True, sqrt="math.sqrt")
        if exp == 0:
            return "1.0"
        return f"_pow({self._print(base)}, {self._print(exp)})"


def python_source(program: Program) -> str:
    """The generated Python module text for ``program`` (deterministic)."""
    lay = build_layout(program)
    names = lay.names
    pr = PyPrinter(names)
    blocks = block_by_step(lay)
    out = ["# Generated by powerbond.codegen.python_backend: do not edit.", ""]
    for b in lay.blocks:
        out += _block_function(b, names)
    steps: list[str] = []
    for step in program.steps:
        if isinstance(step, Assign):
            steps.append(f"    {names[step.target]} = {pr.expr(step.expr)}")
            continue
        b = blocks[id(step)]
        m, off = b.size, b.offset
        cap = "".join(f"{names[s]}, " for s in b.captured)
        warm = ", ".join(f"work[{off + j}]" for j in range(m))
        steps += [f"    u, ok = _newton(_block{b.index}, (t, x, p, ({cap})), [{warm}])",
                  "    if ok:"]
        steps += [f"        work[{off + j}] = u[{j}]" for j in range(m)]
        steps += ["    elif status == 0:", f"        status = {b.index + 1}"]
        steps += [f"    {names[v]} = u[{j}]" for j, v in enumerate(step.unknowns)]
        steps += [f"    {names[a.target]} = {pr.expr(a.expr)}" for a in step.inner]
    out += _function("rhs", "dx", steps + [f"    dx[{i}] = {pr.expr(e)}" for i, e in enumerate(program.derivatives)])
    out += _function("outputs", "y", steps + [f"    y[{i}] = {pr.expr(e)}" for i, e in enumerate(program.outputs)])
    if lay.jacobian_entries is None:
        out += ["jacobian = None", ""]
    else:
        nx = len(program.states)
        body = steps + [f"    {names[a.target]} = {pr.expr(a.expr)}" for a in program.jacobian_steps]
        body += [f"    J[{i * nx + j}] += {pr.expr(e)}" for i, j, e in lay.jacobian_entries]
        out += _function("jacobian", "J", body)
    out += ["def breakpoints(p, out):"]
    out += [f"    out[{i}] = {pr.expr(e)}" for i, e in enumerate(program.breakpoints)]
    out += [f"    return {len(program.breakpoints)}", ""]
    return "\n".join(out) + "\n"


def _function(name: str, out: str, body: list[str]) -> list[str]:
    return [f"def {name}(t, x, p, {out}, work):", "    status = 0", *body, "    return status", ""]


def _block_function(b: BlockLayout, names: dict) -> list[str]:
    pr = PyPrinter(b.local_names(names))
    blk = b.block
    lines = [f"def _block{b.index}(t, x, p, c, u, want_jac):"]
    lines += [f"    {names[a.target]} = {pr.expr(a.expr)}" for a in blk.inner]
    lines.append("    r = [" + ", ".join(pr.expr(e) for e in blk.residuals) + "]")
    lines += ["    if not want_jac:", "        return r, None"]
    rows = ", ".join("[" + ", ".join(pr.expr(e) for e in row) + "]" for row in blk.jacobian)
    lines += [f"    return r, [{rows}]", ""]
    return lines
