"""The sympy form of expression trees: structure, and numeric agreement with ``evaluate``."""

from __future__ import annotations

import math

import pytest
import sympy
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from powerbond.expr import (BoolOp, Binary, Call, Compare, ExpressionError, IfElse, Name, Not, Number, Unary,
                            evaluate, parse, to_sympy)

SYMBOLS: dict[str, sympy.Symbol] = {}


def sym(name: str) -> sympy.Symbol:
    return SYMBOLS.setdefault(name, sympy.Symbol(name, real=True))


def S(text, **kw):
    return to_sympy(parse(text), sym, **kw)


def numeric(result, env) -> float:
    return float(result.subs({sym(name): sympy.Float(value) for name, value in env.items()}))


x, y, a, t = sym("x"), sym("y"), sym("a"), sym("t")


def test_numbers_names_and_operators():
    assert S("2") == sympy.Integer(2) and isinstance(S("2.0"), sympy.Integer)
    assert S("0.5") == sympy.Float(0.5) and isinstance(S("0.5"), sympy.Float)
    assert S("pi") == sympy.pi and S("2*pi*x") == 2 * sympy.pi * x
    assert S("x % y") == sympy.Mod(x, y) and S("x**y") == sympy.Pow(x, y)
    assert S("-x + y/2 - 1") == -x + y / 2 - 1
    assert S("body.f") == sym("body.f")


def test_conditionals():
    assert S("x if a else y") == sympy.Piecewise((x, sympy.Ne(a, 0)), (y, True))
    assert S("x if 1 else y") == x
    assert S("x if t <= 1 else y") == sympy.Piecewise((x, t <= 1), (y, True))
    assert S("(t > 1)*5") == 5 * sympy.Piecewise((1, t > 1), (0, True))
    assert S("0 < t <= 1 if 1 else 0") == sympy.Piecewise((1, sympy.And(t > 0, t <= 1)), (0, True))
    cond = S("x if not (t < 1 or a == 2) and y != 0 else 0").args[0][1]
    assert cond == sympy.And(sympy.Not(sympy.Or(t < 1, sympy.Eq(a, 2))), sympy.Ne(y, 0))


def test_functions():
    assert S("abs(x) + sign(x) + min(x, y) + max(x, y, 1)") == sympy.Abs(x) + sympy.sign(x) + sympy.Min(x, y) + sympy.Max(x, y, 1)
    assert S("floor(x) + ceil(x) + atan2(y, x)") == sympy.floor(x) + sympy.ceiling(x) + sympy.atan2(y, x)
    assert float(S("atan2(y, x)").subs({x: -1.5, y: 0.5})) == pytest.approx(math.atan2(0.5, -1.5))
    assert S("0 % 0") is sympy.nan and S("x if 1 else 1 % 0") == x
    assert S("clamp(x, 0, 1)") == sympy.Min(sympy.Max(x, 0), 1)
    assert S("exp(log(x))") == x
    assert S("road(t)", functions={"road": sympy.Function("road")}) == sympy.Function("road")(t)
    with pytest.raises(ExpressionError, match="unknown function 'open'"):
        S("open(x)")
    with pytest.raises(ExpressionError, match=r"sin\(\) takes 1 argument, got 2"):
        S("sin(x, y)")


def test_half_car_bump_agrees():
    text = "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"
    expr = parse(text)
    result = to_sympy(expr, sym)
    assert isinstance(result, sympy.Piecewise)
    for time in (0.0, 0.01, 0.03, 0.05, 0.2):
        env = {"h": 0.05, "v": 10.0, "l": 0.5, "t": time}
        assert numeric(result, env) == pytest.approx(evaluate(expr, env), rel=1e-12, abs=1e-12)


# -- random trees: to_sympy agrees numerically with evaluate ------------------------------------------

VALUES = [-2.5, -1.0, -0.5, 0.5, 1.0, 2.0, 3.0]
NAMES = ["x", "y", "z"]

simple = st.one_of(
    st.sampled_from([0, 1, 2, 3, 0.5, 1.5, -1]).map(Number),
    st.sampled_from(NAMES).map(Name),
)


def _extend(children):
    return st.one_of(
        st.builds(Binary, st.sampled_from(["+", "-", "*", "/"]), children, children),
        st.builds(Binary, st.just("**"), children, st.sampled_from([0, 1, 2, 3, -1]).map(Number)),
        st.builds(Binary, st.just("%"), simple, simple),
        st.builds(Unary, st.sampled_from(["-", "+"]), children),
        st.tuples(simple, st.sampled_from([("<",), ("<=", "<"), (">=",), ("==",), ("!=",)]))
        .flatmap(lambda fo: st.lists(simple, min_size=len(fo[1]), max_size=len(fo[1]))
                 .map(lambda rest: Compare(fo[0], fo[1], tuple(rest)))),
        st.builds(BoolOp, st.sampled_from(["and", "or"]), st.lists(children, min_size=2, max_size=3).map(tuple)),
        st.builds(Not, children),
        st.builds(IfElse, children, children, children),
        st.builds(Call, st.sampled_from(["sin", "cos", "atan", "tanh", "abs", "sign"]), st.tuples(children)),
        st.builds(Call, st.sampled_from(["min", "max", "hypot"]), st.tuples(children, children)),
        st.builds(Call, st.just("clamp"), st.tuples(children, simple, simple)),
        st.builds(Call, st.just("floor"), st.tuples(simple)),
    )


trees = st.recursive(simple, _extend, max_leaves=10)


def _undefined_branch(expr, env) -> bool:
    """Whether a sub-expression the evaluation skipped (an `and`/`or`/`if` not taken) is undefined
    there: the evaluator never reaches it, sympy builds every branch (0**-1 is sympy's zoo)."""
    for node in expr.walk():
        try:
            evaluate(node, env)
        except ExpressionError:
            return True
    return False


@settings(max_examples=250, deadline=None)
@given(trees, st.lists(st.sampled_from(VALUES), min_size=3, max_size=3))
@example(BoolOp("and", (Number(0), Call("min", (Number(0), Binary("**", Number(0), Number(-1)))))), [-2.5] * 3)
def test_to_sympy_agrees_with_evaluate(expr, values):
    env = dict(zip(NAMES, values))
    try:
        expected = evaluate(expr, env)
    except ExpressionError:
        assume(False)
    assume(abs(expected) < 1e12)
    try:
        converted = to_sympy(expr, sym)
    except ExpressionError as error:   # refused with a clear error, only for an undefined branch not taken
        assert "cannot convert to sympy" in str(error) and _undefined_branch(expr, env), (str(expr), error)
        return
    got = numeric(converted, env)
    assert math.isclose(got, expected, rel_tol=1e-9, abs_tol=1e-9), (str(expr), env, got, expected)
