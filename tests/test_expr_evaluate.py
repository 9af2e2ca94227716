"""Numeric evaluation of expression trees: values, laziness, math errors, functions."""

from __future__ import annotations

import math
import pickle

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from powerbond.expr import MATH_FUNCTIONS, ExpressionError, check_calls, evaluate, parse

BUMP = "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"


def value(text, **env):
    return evaluate(parse(text), env)


@settings(max_examples=200, deadline=None)
@given(st.floats(0, 5), st.floats(0.01, 0.2), st.floats(1, 30), st.floats(0.1, 2))
def test_half_car_bump_velocity(t, h, v, l):
    expected = h * math.pi * v / l * math.cos(math.pi * v * t / l) if t <= l / v else 0.0
    assert value(BUMP, t=t, h=h, v=v, l=l) == pytest.approx(expected, rel=1e-12, abs=1e-12)


@settings(max_examples=200, deadline=None)
@given(st.floats(-1e3, 1e3), st.floats(0, 1e4), st.floats(-1, 1), st.floats(-1e5, 1e5))
def test_half_car_laws(f, c, q, k3):
    assert value("c*f*abs(f)", c=c, f=f) == pytest.approx(c * f * abs(f))
    assert value("k*q + k3*q**3", k=2.0e4, q=q, k3=k3) == pytest.approx(2.0e4 * q + k3 * q ** 3)
    throttle = 0.5
    assert value("T_max*throttle if body.f > 0 else 0", T_max=200.0, throttle=throttle, **{"body.f": f}) == \
        (200.0 * throttle if f > 0 else 0.0)


def test_parameter_expression_and_window():
    assert value("(a + b) / v", a=1.2, b=1.4, v=10.0) == pytest.approx(0.26)
    window = parse("t_r <= t <= t_r + l/v")
    env = {"t_r": 0.26, "l": 0.5, "v": 10.0}
    assert evaluate(window, {**env, "t": 0.1}) == 0.0
    assert evaluate(window, {**env, "t": 0.26}) == 1.0
    assert evaluate(window, {**env, "t": 0.3}) == 1.0
    assert evaluate(window, {**env, "t": 0.32}) == 0.0


def test_booleans_are_one_and_zero():
    assert value("(t > 1)*5", t=2) == 5.0 and value("(t > 1)*5", t=0) == 0.0
    assert value("2 and 3") == 1.0 and value("0 or 0") == 0.0 and value("not 2") == 0.0 and value("not 0") == 1.0
    assert value("1 == 1.0") == 1.0 and value("1 != 1") == 0.0
    assert value("pi") == math.pi and value("2*pi", pi=3) == 2 * math.pi


def test_only_the_taken_branch_is_evaluated():
    assert value("1/0 if 0 else 2") == 2.0
    assert value("x if 1 else log(-1)", x=4) == 4.0
    assert value("0 and 1/0") == 0.0 and value("1 or 1/0") == 1.0
    assert value("2 < 1 < 1/0") == 0.0
    assert value("undefined if 0 else 7") == 7.0
    with pytest.raises(ExpressionError):
        value("0 < 1 < 1/0")


@pytest.mark.parametrize("text, needle", [
    ("log(-1)", "log(-1)"), ("sqrt(-1)", "sqrt(-1)"), ("acos(2)", "acos(2)"), ("log10(0)", "log10(0)"),
    ("1/0", "division by zero"), ("x/(y - y)", "division by zero"), ("x % 0", "division by zero"),
    ("exp(1000)", "overflow"), ("1e308 * 10", "overflow"), ("10**400", "overflow"),
    ("(-8)**(1/3)", "fractional power"), ("0**-1", "zero to a negative power"), ("pow(-8, 0.5)", "pow(-8, 0.5)"),
    ("missing + 1", "unknown name 'missing'"), ("open(x)", "unknown function 'open'"),
    ("sin(1, 2)", "sin() takes 1 argument, got 2"), ("min(1)", "min() takes at least 2 arguments, got 1"),
])
def test_math_errors_name_the_operation(text, needle):
    with pytest.raises(ExpressionError) as info:
        value(text, x=1.0, y=2.0)
    assert needle in str(info.value)
    assert info.value.column is None and info.value.text == str(parse(text))


def test_error_inside_names_the_subexpression():
    with pytest.raises(ExpressionError) as info:
        value("a + 1/(x - 1)", a=1, x=1)
    assert "'1 / (x - 1)'" in str(info.value) and "1 / 0" in str(info.value)


def test_error_pickles():
    with pytest.raises(ExpressionError) as info:
        parse("1 +")
    copy = pickle.loads(pickle.dumps(info.value))
    assert (str(copy), copy.column, copy.text) == (str(info.value), 4, "1 +")


@pytest.mark.parametrize("text, expected", [
    ("sin(0.5)", math.sin(0.5)), ("cos(0.5)", math.cos(0.5)), ("tan(0.5)", math.tan(0.5)),
    ("asin(0.5)", math.asin(0.5)), ("acos(0.5)", math.acos(0.5)), ("atan(0.5)", math.atan(0.5)),
    ("atan2(1, -1)", math.atan2(1, -1)), ("sinh(0.5)", math.sinh(0.5)), ("cosh(0.5)", math.cosh(0.5)),
    ("tanh(0.5)", math.tanh(0.5)), ("exp(0.5)", math.exp(0.5)), ("log(0.5)", math.log(0.5)),
    ("log10(1000)", 3.0), ("sqrt(2)", math.sqrt(2)), ("abs(-2)", 2.0), ("sign(-3)", -1.0), ("sign(0)", 0.0),
    ("sign(2)", 1.0), ("min(3, 1, 2)", 1.0), ("max(3, 1, 2)", 3.0), ("floor(-1.5)", -2.0), ("ceil(-1.5)", -1.0),
    ("hypot(3, 4)", 5.0), ("pow(2, 10)", 1024.0), ("clamp(5, 0, 1)", 1.0), ("clamp(-5, 0, 1)", 0.0),
    ("clamp(0.5, 0, 1)", 0.5),
])
def test_math_functions(text, expected):
    assert value(text) == expected


def test_every_math_function_is_tested_and_checked():
    assert set(MATH_FUNCTIONS) == {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
                                   "exp", "log", "log10", "sqrt", "abs", "sign", "min", "max", "floor", "ceil",
                                   "hypot", "pow", "clamp"}
    assert MATH_FUNCTIONS["min"].accepts(5) and not MATH_FUNCTIONS["min"].accepts(1)
    assert MATH_FUNCTIONS["atan2"].accepts(2) and not MATH_FUNCTIONS["atan2"].accepts(3)


def test_user_functions():
    road = lambda t: 2 * t  # noqa: E731
    assert evaluate(parse("front.road(t) + 1"), {"t": 3}, functions={"front.road": road}) == 7.0
    with pytest.raises(ExpressionError, match="unknown function 'front.road'"):
        evaluate(parse("front.road(t)"), {"t": 3})

    def bad(x):
        raise ValueError("outside the table")

    with pytest.raises(ExpressionError, match="outside the table"):
        evaluate(parse("tab(1)"), {}, functions={"tab": bad})


def test_check_calls():
    assert check_calls(parse("sin(x) + max(a, b, c) + clamp(x, 0, 1)")) == []
    assert check_calls(parse("open(x)")) == ["unknown function 'open'"]
    assert check_calls(parse("sin(1, 2) + atan2(1) + min(1) + open(x) + open(y)")) == [
        "sin() takes 1 argument, got 2", "atan2() takes 2 arguments, got 1",
        "min() takes at least 2 arguments, got 1", "unknown function 'open'"]
    assert check_calls(parse("road(t)"), extra={"road": 1}) == []
    assert check_calls(parse("road(t, 2)"), extra={"road": 1}) == ["road() takes 1 argument, got 2"]
    assert check_calls(parse("x + 1")) == []


def test_env_values_must_be_numbers():
    assert value("x + 1", x=2) == 3.0
    with pytest.raises(ExpressionError, match="not a number"):
        value("x + 1", x="2; import os")
