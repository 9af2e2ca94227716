"""Code generation: printing, both backends, implicit blocks, jacobians, caching and the fallback."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from powerbond.codegen import CompilationError, compile_program, load_cached
from powerbond.codegen.c_printer import CPrinter
from powerbond.codegen.c_source import c_source
from powerbond.codegen.python_backend import python_source
from powerbond.equations.program import Assign, ImplicitBlock, Program
from powerbond.errors import SimulationError

SRC = str(Path(__file__).resolve().parents[1] / "src")
t = sp.Symbol("t")


def damper_program(*, exact: bool) -> Program:
    """x'' + 2 zeta w x' + w^2 x = 0 as states (x [m], v [m/s]), parameters (w [rad/s], zeta [-])."""
    x, v, w, z, a = sp.symbols("x v w zeta a")
    jac = ((0, 1, sp.Integer(1)), (1, 0, -w**2), (1, 1, -2 * z * w)) if exact else None
    return Program(time=t, states=(x, v), parameters=(w, z), steps=(Assign(a, -2 * z * w * v - w**2 * x),),
                   derivatives=(v, a), outputs=(a, w**2 * x**2 / 2 + v**2 / 2), jacobian=jac,
                   state_names=("x", "v"), output_names=("acc", "energy"), parameter_names=("w", "zeta"))


def cubic_block_program() -> Program:
    """x' = -u with u + u^3 - s = 0, s = k x (k a parameter, captured step target), inner w = u^3."""
    x, k, s, u, w3 = sp.symbols("x k s u w3")
    block = ImplicitBlock(unknowns=(u,), inner=(Assign(w3, u**3),), residuals=(u + w3 - s,),
                          jacobian=((1 + 3 * u**2,),), label="cubic spring")
    return Program(time=t, states=(x,), parameters=(k,), steps=(Assign(s, k * x), block),
                   derivatives=(-u,), outputs=(u, w3))


def linear_block_program() -> Program:
    """a + b = x, a - b = 2x (so a = 1.5 x): x' = v, v' = -a."""
    x, v, a, b = sp.symbols("x v a b")
    block = ImplicitBlock(unknowns=(a, b), inner=(), residuals=(a + b - x, a - b - 2 * x),
                          jacobian=((sp.Integer(1), sp.Integer(1)), (sp.Integer(1), sp.Integer(-1))), label="lin")
    return Program(time=t, states=(x, v), parameters=(), steps=(block,), derivatives=(v, -a), outputs=(a, b))


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("POWERBOND_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


# -- printer ------------------------------------------------------------------------------------
def test_printer_forms():
    x, y = sp.symbols("x y")
    pr = CPrinter({x: "x[0]", y: "p[1]"})
    assert pr.expr(x**3) == "((x[0])*(x[0])*(x[0]))"
    assert pr.expr(x**-2) == "(1.0/((x[0])*(x[0])))"
    assert pr.expr(x**sp.Rational(3, 2)) == "((x[0])*sqrt(x[0]))"
    assert pr.expr(sp.Rational(1, 3)) == repr(1 / 3)
    assert pr.expr(sp.Piecewise((x, x < 1), (y, True))) == "(((x[0] < 1.0) ? x[0] : p[1]))"
    assert pr.expr(sp.sign(x)) == "pb_sign(x[0])"
    assert "M_PI" not in pr.expr(sp.pi * x)
    with pytest.raises(KeyError, match="'q'"):
        pr.expr(sp.Symbol("q"))


def test_source_is_deterministic():
    assert c_source(damper_program(exact=True)) == c_source(damper_program(exact=True))
    assert python_source(cubic_block_program()) == python_source(cubic_block_program())


FUNCS_X, FUNCS_Y = sp.symbols("fx fy")


def functions_program() -> Program:
    x, y = FUNCS_X, FUNCS_Y
    outs = (sp.Piecewise((x, sp.And(x > 0, y < 2)), (y, sp.Or(x < -1, sp.Not(y > 0))), (x * y, True)),
            sp.Abs(x), sp.sign(x), sp.Min(x, y, 0.5), sp.Max(x, y), sp.floor(3 * x), sp.ceiling(3 * x),
            sp.Mod(x, 0.7), sp.atan2(y, x), sp.exp(x) * sp.log(y), sp.sqrt(y), sp.sin(x) + sp.cos(y) + sp.tan(x),
            sp.sinh(x) * sp.cosh(y) - sp.tanh(x), sp.asinh(x) + sp.atan(y), x**y, x**7 / y**3,
            y**sp.Rational(-5, 2), sp.pi * sp.E * x + sp.Rational(2, 7), sp.Float("0.1") * y,
            sp.Piecewise((1.0, sp.Xor(x > 0, y > 1, x > 2)), (-1.0, True)), sp.Heaviside(x))
    return Program(time=t, states=(x,), parameters=(y,), steps=(), derivatives=(sp.Integer(0),), outputs=outs)


@pytest.mark.parametrize("backend", ["c", "python"])
@pytest.mark.parametrize("xv,yv", [(0.3, 1.7), (-1.4, 0.6), (-0.55, 2.5), (2.2, -0.0 + 0.4)])
def test_functions_match_sympy(cache, backend, xv, yv):
    prog = functions_program()
    system = compile_program(prog, key="funcs", backend=backend)
    got = system.outputs(0.0, [xv], [yv])
    subs = {FUNCS_X: xv, FUNCS_Y: yv}
    for expr, value in zip(prog.outputs, got):
        want = complex(expr.subs(subs).evalf(30))
        if abs(want.imag) > 1e-12:  # x**y for x < 0: real C pow gives NaN
            assert np.isnan(value)
        else:
            assert value == pytest.approx(want.real, rel=1e-13, abs=1e-14), expr


# -- jacobians ----------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", ["c", "python"])
def test_exact_jacobian_agrees_with_finite_differences(cache, backend):
    exact = compile_program(damper_program(exact=True), key="dj", backend=backend)
    fd = compile_program(damper_program(exact=False), key="dfd", backend=backend)
    assert exact.exact_jacobian and not fd.exact_jacobian
    xs, ps = [0.3, -1.2], [3.0, 0.1]
    J = exact.jacobian(0.0, xs, ps)
    np.testing.assert_allclose(J, [[0.0, 1.0], [-9.0, -0.6]], rtol=1e-15)
    np.testing.assert_allclose(fd.jacobian(0.0, xs, ps), J, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(exact.rhs(0.0, xs, ps), [-1.2, -9.0 * 0.3 + 0.6 * 1.2], rtol=1e-15)


# -- implicit blocks ----------------------------------------------------------------------------
@pytest.mark.parametrize("backend", ["c", "python"])
def test_nonlinear_block_matches_brentq(cache, backend):
    system = compile_program(cubic_block_program(), key="cubic", backend=backend)
    for xv in (2.0, 0.37, -5.0, 1e-6, 30.0):
        u = brentq(lambda s: s + s**3 - 1.5 * xv, -10, 10, xtol=1e-15)
        assert system.rhs(0.0, [xv], [1.5])[0] == pytest.approx(-u, rel=1e-12, abs=1e-14)
        np.testing.assert_allclose(system.outputs(0.0, [xv], [1.5]), [u, u**3], rtol=1e-11, atol=1e-14)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_linear_block_is_exact(cache, backend):
    system = compile_program(linear_block_program(), key="lin", backend=backend)
    np.testing.assert_allclose(system.outputs(0.0, [2.0, 0.0], []), [3.0, -1.0], rtol=1e-15, atol=1e-15)
    np.testing.assert_allclose(system.rhs(0.0, [-0.7, 0.25], []), [0.25, 1.05], rtol=1e-15)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_newton_failure_names_block(cache, backend):
    x, u = sp.symbols("x u")
    block = ImplicitBlock(unknowns=(u,), inner=(), residuals=(u**2 + 1 + x**2,), jacobian=((2 * u,),),
                          label="no real root")
    prog = Program(time=t, states=(x,), parameters=(), steps=(block,), derivatives=(u,), outputs=())
    system = compile_program(prog, key="noroot", backend=backend)
    with pytest.raises(SimulationError, match="no real root"):
        system.rhs(0.0, [1.0], [])
    run = system.integrate_fixed("rk4", [0.0, 1.0], [1, 1], [1.0], [], 0.1)
    assert run.status == 1 and "no real root" in run.message and run.n_written == 0  # outputs need the block too
    assert run.fail_time == 0.0 and run.fail_state.tolist() == [1.0]


# -- backends agree, fallback -------------------------------------------------------------------
@pytest.mark.parametrize("method", ["rk4", "euler-si", "ros2"])
@pytest.mark.parametrize("make,x0,p", [(lambda: damper_program(exact=False), [1.0, 0.0], [3.0, 0.1]),
                                       (cubic_block_program, [2.0], [1.5])])
def test_c_and_python_backends_agree(cache, method, make, x0, p):
    c = compile_program(make(), key="agree", backend="c")
    py = compile_program(make(), key="agree", backend="python")
    assert (c.backend, py.backend) == ("c", "python")
    stops = np.linspace(0.0, 2.0, 11)
    rc = c.integrate_fixed(method, stops, np.ones(11), x0, p, 0.01)
    rp = py.integrate_fixed(method, stops, np.ones(11), x0, p, 0.01)
    assert rc.status == rp.status == 0 and rc.n_written == rp.n_written == 11
    np.testing.assert_allclose(rc.out_x, rp.out_x, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(rc.out_y, rp.out_y, rtol=1e-10, atol=1e-10)


def test_python_fallback_warns_without_compiler(cache, monkeypatch):
    monkeypatch.setenv("CC", "/nonexistent/powerbond-no-cc")
    with pytest.warns(RuntimeWarning, match="gcc"):
        system = compile_program(damper_program(exact=True), key="nocc")
    assert system.backend == "python"
    np.testing.assert_allclose(system.rhs(0.0, [1.0, 0.0], [3.0, 0.1]), [0.0, -9.0])
    with pytest.raises(CompilationError, match="no C compiler"):
        compile_program(damper_program(exact=True), key="nocc2", backend="c")


# -- caching ------------------------------------------------------------------------------------
def test_cache_reuses_library_without_compiler(cache, monkeypatch):
    first = compile_program(damper_program(exact=True), key="reuse")
    assert first.backend == "c"
    libs = sorted(p.name for p in cache.glob("*.so"))
    meta = json.loads((cache / "reuse.c.json").read_text())
    assert meta["state_names"] == ["x", "v"] and meta["exact_jacobian"] and meta["n_work"] == 0
    monkeypatch.setenv("CC", "/nonexistent/powerbond-no-cc")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        second = compile_program(damper_program(exact=True), key="reuse")
        again = load_cached("reuse")
    assert second.backend == again.backend == "c"
    assert sorted(p.name for p in cache.glob("*.so")) == libs
    np.testing.assert_array_equal(again.rhs(0.1, [1.0, 2.0], [3.0, 0.1]), first.rhs(0.1, [1.0, 2.0], [3.0, 0.1]))
    assert again.output_names == ("acc", "energy")
    assert load_cached("unknown-key") is None
    assert load_cached("reuse", cache_dir=cache / "elsewhere") is None


def chain_program(n: int) -> Program:
    xs = sp.symbols(f"q0:{n}")
    k = sp.Symbol("k")
    ders = tuple(-k * xs[i] + (xs[i - 1] if i else 0) + sp.sin(xs[(i + 1) % n]) / 10 for i in range(n))
    return Program(time=t, states=xs, parameters=(k,), steps=(), derivatives=ders, outputs=xs[:3])


def test_load_cached_without_sympy_in_subprocess(cache):
    n = 500
    built = compile_program(chain_program(n), key="chain500")
    assert built.backend == "c"
    x = np.linspace(-1, 1, n)
    want = built.rhs(0.0, x, [2.0])
    code = (
        "import sys, numpy as np; sys.modules['sympy'] = None\n"
        "from powerbond.codegen import load_cached\n"
        f"s = load_cached('chain500', cache_dir={str(cache)!r})\n"
        f"print(s.backend, repr(s.rhs(0.0, np.linspace(-1, 1, {n}), [2.0]).tolist()))\n"
    )
    env = dict(os.environ, PYTHONPATH=SRC)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    backend, values = out.stdout.split(" ", 1)
    assert backend == "c"
    np.testing.assert_array_equal(np.array(eval(values)), want)  # noqa: S307 (our own repr of floats)


def test_python_cache_entry_loads(cache, monkeypatch):
    monkeypatch.setenv("CC", "/nonexistent/powerbond-no-cc")
    with pytest.warns(RuntimeWarning):
        compile_program(cubic_block_program(), key="pyentry")
    system = load_cached("pyentry")
    assert system is not None and system.backend == "python"
    assert system.rhs(0.0, [2.0], [1.0])[0] == pytest.approx(-1.0, rel=1e-12)
