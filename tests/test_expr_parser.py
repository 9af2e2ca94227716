"""The expression parser: precedence against Python's rules, round trips, names/calls, bad input."""

from __future__ import annotations

import math
import operator
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from powerbond.expr import (BoolOp, Binary, Call, Compare, Expr, ExpressionError, IfElse, Name, Not, Number,
                            Unary, check_calls, evaluate, parse, substitute_names)

# --------------------------------------------------------------------------------------------------
# A reference in the test: random trees (plain tuples), printed with Python's precedence rules and
# evaluated with operator functions; the package must parse the text back to the same value.
# --------------------------------------------------------------------------------------------------

ENV = {"x": 1.5, "y": -2.0, "z": 3.0}
PREC = {"if": 0, "or": 1, "and": 2, "not": 3, "cmp": 4, "+": 5, "-": 5, "*": 6, "/": 6, "%": 6,
        "unary": 7, "**": 8, "atom": 9}
ARITH = {"+": operator.add, "-": operator.sub, "*": operator.mul, "/": operator.truediv,
         "%": operator.mod, "**": operator.pow}
COMPARE = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
           "==": operator.eq, "!=": operator.ne}
REF_FUNCS = {"abs": abs, "min": min, "max": max, "sin": math.sin}

leaves = st.one_of(
    st.integers(0, 9).map(lambda n: ("num", str(n), float(n))),
    st.sampled_from(["0.5", "2.5", ".25", "1e-1", "1.", "2E+1"]).map(lambda s: ("num", s, float(s))),
    st.sampled_from(sorted(ENV)).map(lambda n: ("name", n)),
)


def _extend(children):
    return st.one_of(
        st.tuples(st.just("bin"), st.sampled_from(sorted(ARITH)), children, children),
        st.tuples(st.just("unary"), st.sampled_from(["-", "+"]), children),
        st.tuples(st.just("cmp"), children,
                  st.lists(st.tuples(st.sampled_from(sorted(COMPARE)), children), min_size=1, max_size=3)),
        st.tuples(st.just("bool"), st.sampled_from(["and", "or"]), st.lists(children, min_size=2, max_size=3)),
        st.tuples(st.just("not"), children),
        st.tuples(st.just("if"), children, children, children),
        st.tuples(st.just("paren"), children),
        st.tuples(st.just("call"), st.sampled_from(["abs", "sin"]), st.lists(children, min_size=1, max_size=1)),
        st.tuples(st.just("call"), st.sampled_from(["min", "max"]), st.lists(children, min_size=2, max_size=3)),
    )


trees = st.recursive(leaves, _extend, max_leaves=12)


def show(node, compact: bool) -> tuple[str, int]:
    """Text and precedence of a reference tree, with the minimal parentheses Python needs."""
    kind = node[0]

    def wrap(child, minimum):
        text, prec = show(child, compact)
        return f"({text})" if prec < minimum else text

    if kind == "num":
        return node[1], PREC["atom"]
    if kind == "name":
        return node[1], PREC["atom"]
    if kind == "paren":
        return "(" + show(node[1], compact)[0] + ")", PREC["atom"]
    if kind == "call":
        return f"{node[1]}({', '.join(show(a, compact)[0] for a in node[2])})", PREC["atom"]
    if kind == "bin":
        op, left, right = node[1], node[2], node[3]
        sep = "" if compact else " "
        if op == "**":
            return f"{wrap(left, PREC['atom'])}{sep}**{sep}{wrap(right, PREC['unary'])}", PREC["**"]
        prec = PREC[op]
        return f"{wrap(left, prec)}{sep}{op}{sep}{wrap(right, prec + 1)}", prec
    if kind == "unary":
        return f"{node[1]} {wrap(node[2], PREC['unary'])}", PREC["unary"]
    if kind == "cmp":
        parts = [wrap(node[1], PREC["+"])]
        for op, operand in node[2]:
            parts += [op, wrap(operand, PREC["+"])]
        return " ".join(parts), PREC["cmp"]
    if kind == "bool":
        op = node[1]
        minimum = PREC["and"] if op == "or" else PREC["not"]
        return f" {op} ".join(wrap(v, minimum) for v in node[2]), PREC[op]
    if kind == "not":
        return f"not {wrap(node[1], PREC['not'])}", PREC["not"]
    if kind == "if":
        body, test, orelse = node[1], node[2], node[3]
        return f"{wrap(body, PREC['or'])} if {wrap(test, PREC['or'])} else {wrap(orelse, PREC['if'])}", PREC["if"]
    raise AssertionError(kind)


class RefError(Exception):
    pass


def ref(node) -> float:
    """Python's value of a reference tree (booleans as 1.0/0.0; short-circuit like Python)."""
    kind = node[0]
    if kind == "num":
        return node[2]
    if kind == "name":
        return ENV[node[1]]
    if kind == "paren":
        return ref(node[1])
    if kind == "call":
        return float(REF_FUNCS[node[1]](*[ref(a) for a in node[2]]))
    if kind == "bin":
        left, right = ref(node[2]), ref(node[3])
        try:
            value = ARITH[node[1]](left, right)
        except (ZeroDivisionError, OverflowError, ValueError) as error:
            raise RefError(error) from None
        if isinstance(value, complex) or not math.isfinite(value):
            raise RefError(value)
        return value
    if kind == "unary":
        value = ref(node[2])
        return -value if node[1] == "-" else +value
    if kind == "cmp":
        left = ref(node[1])
        for op, operand in node[2]:
            right = ref(operand)
            if not COMPARE[op](left, right):
                return 0.0
            left = right
        return 1.0
    if kind == "bool":
        if node[1] == "and":
            return float(all(ref(v) != 0 for v in node[2]))
        return float(any(ref(v) != 0 for v in node[2]))
    if kind == "not":
        return float(not ref(node[1]))
    if kind == "if":
        return ref(node[1]) if ref(node[2]) != 0 else ref(node[3])
    raise AssertionError(kind)


@settings(max_examples=600, deadline=None)
@given(trees, st.booleans())
def test_precedence_and_associativity_match_python(tree, compact):
    text, _ = show(tree, compact)
    try:
        expected = ref(tree)
    except RefError:
        with pytest.raises(ExpressionError):
            evaluate(parse(text), ENV)
        return
    got = evaluate(parse(text), ENV)
    assert got == expected or (math.isnan(got) and math.isnan(expected)), text


@settings(max_examples=300, deadline=None)
@given(trees, st.booleans())
def test_canonical_text_of_parsed_text_round_trips(tree, compact):
    expr = parse(show(tree, compact)[0])
    assert parse(str(expr)) == expr
    assert str(parse(str(expr))) == str(expr)


@pytest.mark.parametrize("text, value", [
    ("1 + 2 * 3", 7.0), ("(1 + 2) * 3", 9.0), ("2 - 3 - 4", -5.0), ("2 - (3 - 4)", 3.0),
    ("8 / 4 / 2", 1.0), ("8 / (4 / 2)", 4.0), ("2 ** 3 ** 2", 512.0), ("(2 ** 3) ** 2", 64.0),
    ("-2 ** 2", -4.0), ("(-2) ** 2", 4.0), ("2 ** -1", 0.5), ("-x ** 2", -2.25), ("2 ** -x", 2 ** -1.5),
    ("- - 3", 3.0), ("--3", 3.0), ("+-3", -3.0), ("7 % 3 * 2", 2.0), ("2 * 7 % 3", 2.0), ("-7 % 3", 2.0),
    ("1 + 2 if 0 else 3", 3.0), ("1 + (2 if 0 else 3)", 4.0), ("1 if 0 else 2 if 0 else 3", 3.0),
    ("(1 if 1 else 2) if 0 else 5", 5.0), ("not 1 == 2", 1.0), ("not 0 and 0", 0.0), ("not (0 and 0)", 1.0),
    ("1 or 0 and 0", 1.0), ("(1 or 0) and 0", 0.0), ("1 < 2 < 3", 1.0), ("1 < 3 < 2", 0.0), ("3 > 2 > 1 == 1", 1.0),
    ("1 < 3 > 2", 1.0), ("1 < 2 == 2 != 3 >= 3 <= 4", 1.0), ("(1 < 2) < 1", 0.0), ("1 + 1 < 3", 1.0),
    ("1e-3", 0.001), (".5", 0.5), ("1.", 1.0), ("2E+2", 200.0), ("0.25e1", 2.5), ("  1\t+\n2 ", 3.0),
])
def test_known_values(text, value):
    assert evaluate(parse(text), {"x": 1.5}) == value


def test_tree_shapes():
    assert parse("-x**2") == Unary("-", Binary("**", Name("x"), Number(2)))
    assert parse("2**-1") == Binary("**", Number(2), Number(-1))
    assert parse("-2") == Number(-2) and parse("-(2)") == Unary("-", Number(2))
    assert parse("a**b**c") == Binary("**", Name("a"), Binary("**", Name("b"), Name("c")))
    assert parse("a - b - c") == Binary("-", Binary("-", Name("a"), Name("b")), Name("c"))
    assert parse("a < b <= c") == Compare(Name("a"), ("<", "<="), (Name("b"), Name("c")))
    assert parse("a and b and c") == BoolOp("and", (Name("a"), Name("b"), Name("c")))
    assert parse("a or b and c") == BoolOp("or", (Name("a"), BoolOp("and", (Name("b"), Name("c")))))
    assert parse("x if c else y") == IfElse(Name("x"), Name("c"), Name("y"))
    assert parse("a if b else c if d else e") == IfElse(Name("a"), Name("b"), IfElse(Name("c"), Name("d"), Name("e")))
    assert parse("front.spring.q") == Name("front.spring.q")
    assert parse("tables.road(t, 2)") == Call("tables.road", (Name("t"), Number(2)))
    assert parse("not not a") == Not(Not(Name("a")))
    assert parse("True") == Name("True")


HALF_CAR = [
    "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0",
    "c*f*abs(f)",
    "k*q + k3*q**3",
    "(a + b) / v",
    "T_max*throttle if body.f > 0 else 0",
    "t_r <= t <= t_r + l/v",
]


@pytest.mark.parametrize("text", HALF_CAR)
def test_half_car_expressions_round_trip(text):
    expr = parse(text)
    assert parse(str(expr)) == expr
    assert str(parse(str(expr))) == str(expr)


def test_canonical_text_is_minimal():
    assert str(parse("((a + b)) / v")) == "(a + b) / v"
    assert str(parse("(a * b) + c")) == "a * b + c"
    assert str(parse("a - (b - c)")) == "a - (b - c)"
    assert str(parse("(-2)**x")) == "(-2)**x"
    assert str(parse("(a**b)**c")) == "(a**b)**c"
    assert str(parse("k*q + k3*q**3")) == "k * q + k3 * q**3"
    assert str(parse("(x if a else b) if c else d")) == "(x if a else b) if c else d"
    assert str(parse("1.50")) == "1.5" and str(parse("2.0")) == "2" and str(parse("1e20")) == "1e+20"


def test_names_and_calls():
    expr = parse(HALF_CAR[0])
    assert expr.names() == {"h", "v", "l", "t"}
    assert expr.calls() == {"cos"}
    expr = parse("T_max*throttle if body.f > 0 else 0")
    assert expr.names() == {"T_max", "throttle", "body.f"}
    assert parse("c*f*abs(f) + sat.x(front.spring.q, pi)").names() == {"c", "f", "front.spring.q"}
    assert parse("c*f*abs(f) + sat.x(front.spring.q, pi)").calls() == {"abs", "sat.x"}
    assert parse("2 * pi").names() == frozenset()
    assert parse("a.pi").names() == {"a.pi"}


def test_walk_visits_every_node_parents_first():
    expr = parse("a + f(b, -c)")
    nodes = list(expr.walk())
    assert nodes[0] == expr
    assert [n.id for n in nodes if isinstance(n, Name)] == ["a", "b", "c"]
    assert len(nodes) == 6


def test_substitute_names():
    expr = parse("k*q + body.f if body.f > 0 else pi")
    out = substitute_names(expr, {"q": parse("front.spring.q"), "body.f": parse("(a + b)"), "pi": Number(3)})
    assert out == parse("k*front.spring.q + (a + b) if a + b > 0 else pi")
    assert substitute_names(parse("k*q"), {"k": "front.k"}) == parse("front.k*q")
    assert substitute_names(parse("road(t) + t"), {"t": "time"}, calls={"road": "front.road"}) == \
        parse("front.road(time) + time")
    assert substitute_names(expr, {}) == expr


def test_nodes_are_immutable_hashable_and_validated():
    expr = parse("a + b")
    with pytest.raises(AttributeError):
        expr.op = "-"
    assert {parse("a + b"), parse("a+b")} == {expr}
    assert Number(1) == Number(1.0)
    for bad in (lambda: Name("__x"), lambda: Name("a.__class__"), lambda: Name("1a"), lambda: Name("a b"),
                lambda: Name("lambda"), lambda: BoolOp("and", (Name("a"),)), lambda: Binary("//", Name("a"), Name("b")),
                lambda: Compare(Name("a"), ("<",), ()), lambda: Call("__import__", ()), lambda: Number(float("nan"))):
        with pytest.raises(ExpressionError):
            bad()
    with pytest.raises(TypeError):
        Number(True)


# --------------------------------------------------------------------------------------------------
# Round trip of trees built directly from nodes (including negative numbers, dotted names, calls).
# --------------------------------------------------------------------------------------------------

node_leaves = st.one_of(
    st.floats(-1e20, 1e20, allow_nan=False).map(Number),
    st.sampled_from([0, 1, 2, 0.5, 1e-3, 1e300, -3, float("inf")]).map(Number),
    st.sampled_from(["x", "y", "body.p", "front.spring.q", "pi", "True"]).map(Name),
)


def _node_extend(children):
    tup = lambda n: st.lists(children, min_size=n, max_size=n + 1).map(tuple)  # noqa: E731
    return st.one_of(
        st.builds(Unary, st.sampled_from(["-", "+"]), children),
        st.builds(Binary, st.sampled_from(["+", "-", "*", "/", "%", "**"]), children, children),
        st.lists(st.tuples(st.sampled_from(["<", "<=", ">", ">=", "==", "!="]), children), min_size=1, max_size=3)
        .flatmap(lambda pairs: st.builds(Compare, children, st.just(tuple(p[0] for p in pairs)),
                                         st.just(tuple(p[1] for p in pairs)))),
        st.builds(BoolOp, st.sampled_from(["and", "or"]), tup(2)),
        st.builds(Not, children),
        st.builds(IfElse, children, children, children),
        st.builds(Call, st.sampled_from(["sin", "max", "tables.road"]), st.lists(children, max_size=3).map(tuple)),
    )


@settings(max_examples=500, deadline=None)
@given(st.recursive(node_leaves, _node_extend, max_leaves=15))
def test_round_trip_of_any_tree(expr):
    text = str(expr)
    assert parse(text) == expr, text
    assert str(parse(text)) == text


# --------------------------------------------------------------------------------------------------
# Bad and malicious input: always ExpressionError with a column.
# --------------------------------------------------------------------------------------------------

BAD = [
    ("__import__('os').system('ls')", 1), ("open('x')", 6), ("().__class__", None), ("a[0]", 2),
    ("lambda: 1", 1), ("x = 1", 3), ("1 +", 4), ("(1", 3), ("1)", 2), ('"s"', 1), ("a.__dict__", 3),
    ("f(x).y", 5), ("2 ** ** 3", 6), ("a ; b", 3), ("import os", 1), ("", 1), ("x @ y", 3), ("x & y", 3),
    ("a*(b))", 6), ("f(x=1)", 4), ("{1: 2}", 1), ("x | y", 3), ("x ^ 2", 3), ("~x", 1), ("x << 2", 3),
    ("x >> 2", 3), ("x // 2", 3), ("a \\ b", 3), ("a:b", 2), ("f(*x)", 3), ("2x", 1), ("1e", 1), ("0x10", 1),
    ("a.", 2), ("a . b", 3), ("x if y", 7), ("x if y else", 12), ("not", 4), ("a.if", 3), ("f(a,)", 5),
    ("f(a b)", 5), ("()", 2), ("(a)(b)", 4), ("1 2", 3), ("a b", 3), ("x.__class__.__bases__", 3),
    ("getattr(x, '__class__')", 12), ("x if y else z if", 17), ("a == = b", 6), ("é", 1), ("a!b", 2),
    ("for x in y", 1), ("x is y", 3), ("x in y", 3), ("yield x", 1), ("3 < > 4", 5), ("'", 1), ("`x`", 1),
    ("$x", 1), ("#x", 1), ("?", 1), ("\u0663", 1), ("x\u00b2", 2), ("1..2", None), ("   ", 1), ("f(x)(y)", 5), ("a.b(c).d", 7),
]


@pytest.mark.parametrize("text, column", BAD)
def test_bad_input_is_an_expression_error_with_a_column(text, column):
    with pytest.raises(ExpressionError) as info:
        parse(text)
    error = info.value
    assert isinstance(error, ValueError)
    assert error.text == text
    assert isinstance(error.column, int) and 1 <= error.column <= len(text) + 1
    if column is not None:
        assert error.column == column
    message = str(error)
    assert "\n" not in message
    assert f"at column {error.column}" in message and f'in "{" ".join(text.splitlines())}"' in message


def test_error_message_format():
    with pytest.raises(ExpressionError) as info:
        parse("a*(b))")
    assert str(info.value) == 'unexpected \')\' at column 6 in "a*(b))"'
    assert info.value.message == "unexpected ')'"


def test_deep_nesting_is_an_expression_error():
    with pytest.raises(ExpressionError):
        parse("(" * 5000 + "1" + ")" * 5000)
    assert evaluate(parse("(" * 50 + "1" + ")" * 50), {}) == 1.0


def test_unknown_function_parses_and_is_reported():
    expr = parse("open(x)")
    assert expr.calls() == {"open"}
    assert check_calls(expr) == ["unknown function 'open'"]


def test_source_never_runs_text():
    source_dir = Path(__import__("powerbond.expr", fromlist=["x"]).__file__).parent
    for path in source_dir.glob("*.py"):
        source = path.read_text()
        for pattern in (r"(?<![.\w])eval\s*\(", r"(?<![.\w])exec\s*\(", r"(?<![.\w])compile\s*\(", r"\bimport\s+ast\b", r"\bfrom\s+ast\b",
                        r"sympify\s*\(", r"parse_expr\s*\(", r"__import__\s*\("):
            assert not re.search(pattern, source), (path.name, pattern)


def test_import_is_light():
    code = "import sys, powerbond.expr; print('sympy' in sys.modules, 'numpy' in sys.modules)"
    src = str(Path(__import__("powerbond.expr", fromlist=["x"]).__file__).parents[2])
    env = {**os.environ, "PYTHONPATH": src}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
    assert out.stdout.split() == ["False", "False"]


def test_is_expr_subclass():
    assert all(isinstance(parse(t), Expr) for t in HALF_CAR)
