"""The Program as generated Python source: the fallback backend when no C compiler is available.

Same symbol mapping as the C backend (``t``, ``x[i]``, ``p[i]``, ``v<k>``; ``u[j]``/``c[j]`` inside a
block's residual function) and the same numerics (``pyruntime`` mirrors ``runtime.c``). The source
holds only generated identifiers, numbers and calls to ``math``/runtime helpers: labels and names
from the model are never written into it. It defines ``rhs``, ``outputs``, ``jacobian`` (``None``
for finite differences), ``breakpoints``, one ``_block<k>`` function per implicit block and
``DIMENSIONS`` (the counts ``compiled.DIMENSIONS`` names, checked on loading).
"""

from __future__ import annotations

import sympy
from sympy.printing.pycode import PythonCodePrinter

from powerbond.codegen.c_printer import MAX_MUL_POWER, power_text
from powerbond.codegen.printing import MappedNames, as_sympy
from powerbond.codegen.layout import BlockLayout, block_by_step, build_layout, dimensions
from powerbond.equations.program import Assign, JacobianStep, Program


def py_float(value: float) -> str:
    value = float(value)
    if value != value:
        return "nan"
    if value in (float("inf"), float("-inf")):
        return "inf" if value > 0 else "(-inf)"
    text = repr(value)
    return f"({text})" if value < 0 else text


#: A sum or product of more operands is printed as one call (``_sum(a, b, …)``): Python's compiler
#: would recurse once per operand of ``a + b + …``.
LONG_CHAIN = 64


class PyPrinter(MappedNames, PythonCodePrinter):
    """Python expression printer with a fixed symbol mapping and C-like semantics (see module doc);
    terms in sympy's order, as the C printer (no sorting, which recurses deep in sympy)."""

    def __init__(self, names: dict[sympy.Symbol, str]):
        super().__init__(names, {"fully_qualified_modules": True, "strict": True, "order": "none"})

    def _print_Add(self, expr, order=None):
        if len(expr.args) <= LONG_CHAIN:
            return super()._print_Add(expr, order)
        return "_sum(" + ", ".join(self._print(a) for a in expr.args) + ")"

    def _print_Mul(self, expr):
        if len(expr.args) <= LONG_CHAIN:
            return super()._print_Mul(expr)
        return "_product(" + ", ".join(self._print(a) for a in expr.args) + ")"

    def literal(self, value: float) -> str:
        return py_float(value)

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
    out = ["# Generated by powerbond.codegen.python_backend: do not edit.", "",
           f"DIMENSIONS = {dimensions(program, lay)!r}", ""]
    for b in lay.blocks:
        out += _block_function(b, names)
    per_step: list[list[str]] = []
    for step in program.steps:
        if isinstance(step, Assign):
            per_step.append([f"    {names[step.target]} = {pr.expr(step.expr)}"])
            continue
        b = blocks[id(step)]
        m, off = b.size, b.offset
        cap = "".join(f"{names[s]}, " for s in b.captured)
        warm = ", ".join(f"work[{off + j}]" for j in range(m))
        solver = "_newton_linear" if step.is_linear() else "_newton"
        lines = [f"    u, ok = {solver}(_block{b.index}, (t, x, p, ({cap})), [{warm}])",
                 "    if ok:"]
        lines += [f"        work[{off + j}] = u[{j}]" for j in range(m)]
        lines += ["    elif status == 0:", f"        status = {b.index + 1}"]
        lines += [f"    {names[v]} = u[{j}]" for j, v in enumerate(step.unknowns)]
        lines += [f"    {names[a.target]} = {pr.expr(a.expr)}" for a in step.inner]
        per_step.append(lines)
    steps = [line for lines in per_step for line in lines]

    def needed(exprs) -> list[str]:
        return [line for index in needed_steps(program, exprs) for line in per_step[index]]

    out += _function("rhs", "dx", needed(program.derivatives)
                     + [f"    dx[{i}] = {pr.expr(e)}" for i, e in enumerate(program.derivatives)])
    out += _function("outputs", "y", steps + [f"    y[{i}] = {pr.expr(e)}" for i, e in enumerate(program.outputs)])
    if lay.jacobian_entries is None:
        out += ["jacobian = None", ""]
    else:
        nx = len(program.states)
        body = steps + [line for step in program.jacobian_steps for line in _jacobian_step(step, pr, names)]
        body += [f"    J[{i * nx + j}] += {pr.expr(e)}" for i, j, e in lay.jacobian_entries]
        out += _function("jacobian", "J", body)
    out += ["def breakpoints(p, out):"]
    out += [f"    out[{i}] = {pr.expr(e)}" for i, e in enumerate(program.breakpoints)]
    out += [f"    return {len(program.breakpoints)}", ""]
    out += _events(program, pr, needed)
    out += _event_apply(program, pr, names, steps)
    return "\n".join(out) + "\n"


def needed_steps(program: Program, exprs) -> list[int]:
    """Indices (in program order) of the steps that ``exprs`` need, directly or through other steps:
    the same set the C source computes (``CSourceWriter._demand_order``)."""
    steps = program.steps
    producer: dict = {}
    for index, step in enumerate(steps):
        targets = [step.target] if isinstance(step, Assign) else list(step.unknowns) + [a.target for a in step.inner]
        for target in targets:
            producer[target] = index

    def needs(index: int) -> set:
        step = steps[index]
        if isinstance(step, Assign):
            return set(as_sympy(step.expr).free_symbols)
        return set().union(*(as_sympy(e).free_symbols for e in step.residuals),
                           *(as_sympy(a.expr).free_symbols for a in step.inner),
                           *(as_sympy(d).free_symbols for row in step.jacobian for d in row))

    found: set[int] = set()
    pending = [producer[s] for e in exprs for s in as_sympy(e).free_symbols if s in producer]
    while pending:
        index = pending.pop()
        if index in found:
            continue
        found.add(index)
        pending += [producer[s] for s in needs(index) if s in producer and producer[s] not in found]
    return sorted(found)


def _guard(condition) -> sympy.Basic:
    """A guard as a number (1 where it holds), as the C source writes it; no guard always holds."""
    if condition is None:
        return sympy.Integer(1)
    if isinstance(condition, sympy.logic.boolalg.Boolean):
        return sympy.Piecewise((1, condition), (0, True))
    return sympy.Piecewise((1, sympy.Ne(condition, 0)), (0, True))


def _events(program: Program, pr: PyPrinter, needed) -> list[str]:
    events = program.events
    nea = max(len(events), 1)
    directions = ", ".join(str(2 if e.initial else int(e.direction)) for e in events)
    values = [e.condition for e in events] + [_guard(e.guard) for e in events]
    slots = list(range(len(events))) + [nea + k for k in range(len(events))]
    lines = [f"EVENT_DIRECTIONS = ({directions}{',' if len(events) == 1 else ''})", ""]
    body = needed(values) + [f"    g[{slot}] = {pr.expr(v)}" for slot, v in zip(slots, values)]
    return lines + _function("events", "g", body)


def _event_apply(program: Program, pr: PyPrinter, names: dict, steps: list[str]) -> list[str]:
    """``event_apply``: event k's new values, all computed, then written (as ``pb_event_apply_impl``);
    ``event_fail``: event k's targets set to NaN."""
    apply = ["def event_apply(k, t, x, p, work):", "    status = 0"]
    if any(e.assignments for e in program.events):
        apply += steps
    fail = ["def event_fail(k, x, p):"]
    keyword = "if"
    for k, event in enumerate(program.events):
        if not event.assignments:
            continue
        head = f"    {keyword} k == {k}:"
        keyword = "elif"
        apply.append(head)
        apply += [f"        new{j} = {pr.expr(expr)}" for j, (_, expr) in enumerate(event.assignments)]
        apply += [f"        {names[target]} = new{j}" for j, (target, _) in enumerate(event.assignments)]
        fail.append(head)
        fail += [f"        {names[target]} = nan" for target, _ in event.assignments]
    apply += ["    return status", ""]
    fail += ["    return 0", ""]
    return apply + fail


def _jacobian_step(step: JacobianStep, pr: PyPrinter, names: dict) -> list[str]:
    """As ``CSourceWriter._jacobian_step``: an assignment, or a block's slopes on the LU of its ∂r/∂u."""
    if isinstance(step, Assign):
        return [f"    {names[step.target]} = {pr.expr(step.expr)}"]
    rows = ", ".join("[" + ", ".join(pr.expr(e) for e in row) + "]" for row in step.matrix)
    lines = [f"    A = [{rows}]", "    piv = _lu_scaled(A)"]
    for slopes, targets in zip(step.slopes, step.targets):
        lines.append(f"    b = _lu_solve(A, piv, [{', '.join(pr.expr(e) for e in slopes)}])")
        lines += [f"    {names[s]} = -b[{a}]" for a, s in enumerate(targets)]
    return lines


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
