"""simulation.integrate on hand-built Programs with known solutions."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from powerbond.codegen import compile_program
from powerbond.equations.program import Assign, ImplicitBlock, Program
from powerbond.simulation.integrate import integrate, output_times

t = sp.Symbol("t")
W, ZETA = 3.0, 0.1
SCIPY_METHODS = ["RK45", "DOP853", "Radau", "BDF", "LSODA"]


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("POWERBOND_CACHE_DIR", str(tmp_path / "cache"))


def damper(*, exact=True, backend="auto"):
    """x'' + 2 zeta w x' + w^2 x = 0; states x [m], v [m/s]; params w [rad/s], zeta [-]."""
    x, v, w, z, a = sp.symbols("x v w zeta a")
    jac = ((0, 1, sp.Integer(1)), (1, 0, -w**2), (1, 1, -2 * z * w)) if exact else None
    prog = Program(time=t, states=(x, v), parameters=(w, z), steps=(Assign(a, -2 * z * w * v - w**2 * x),),
                   derivatives=(v, a), outputs=(a,), jacobian=jac)
    return compile_program(prog, key=f"damper-{exact}", backend=backend)


def damper_exact(times):
    wd = W * math.sqrt(1 - ZETA**2)
    e = np.exp(-ZETA * W * times)
    x = e * (np.cos(wd * times) + ZETA * W / wd * np.sin(wd * times))
    v = -e * W**2 / wd * np.sin(wd * times)
    return np.column_stack([x, v])


def test_output_times_include_end():
    np.testing.assert_array_equal(output_times(0.0, 1.0, 0.25), [0, 0.25, 0.5, 0.75, 1.0])
    times = output_times(0.0, 1.0, 0.3)
    assert times[-1] == 1.0 and len(times) == 5
    assert len(output_times(0.0, 1.0, 0.1)) == 11


def test_rk4_matches_closed_form():
    run = integrate(damper(), x0=[1.0, 0.0], params=[W, ZETA], t_end=5.0, method="rk4", dt=1e-3, output_dt=0.1)
    assert run.success and run.t[-1] == 5.0 and len(run.t) == 51
    assert np.max(np.abs(run.x - damper_exact(run.t))) < 1e-9
    np.testing.assert_allclose(run.y[:, 0], -2 * ZETA * W * run.x[:, 1] - W**2 * run.x[:, 0], rtol=1e-14)


@pytest.mark.parametrize("method", SCIPY_METHODS + ["lsoda", "bdf"])
def test_scipy_methods_match_closed_form(method):
    run = integrate(damper(), x0=[1.0, 0.0], params=[W, ZETA], t_end=5.0, method=method, output_dt=0.1,
                    rtol=1e-8, atol=1e-10)
    assert run.success, run.message
    np.testing.assert_array_equal(run.t, output_times(0.0, 5.0, 0.1))
    assert np.max(np.abs(run.x - damper_exact(run.t))) < 2e-6


def test_semi_implicit_euler_is_first_order():
    errors = []
    for dt in (2e-3, 1e-3):
        run = integrate(damper(), x0=[1.0, 0.0], params=[W, ZETA], t_end=1.0, method="euler-si", dt=dt, output_dt=0.5)
        assert run.success
        errors.append(np.max(np.abs(run.x[-1] - damper_exact(np.array([1.0]))[0])))
    assert errors[0] / errors[1] == pytest.approx(2.0, rel=0.2)


def step_program(*, backend="auto"):
    """x' = 1 while t <= T, else 0: x(1) = T exactly."""
    x, T = sp.symbols("x T")
    prog = Program(time=t, states=(x,), parameters=(T,), steps=(),
                   derivatives=(sp.Piecewise((1, t <= T), (0, True)),), outputs=(), breakpoints=(T, T, 5 * T))
    return compile_program(prog, key="step", backend=backend)


@pytest.mark.parametrize("method", ["rk4", "euler-si", "ros2"])
@pytest.mark.parametrize("backend", ["c", "python"])
def test_breakpoint_is_exact_fixed_step(method, backend):
    run = integrate(step_program(backend=backend), x0=[0.0], params=[0.5], t_end=1.0, method=method, dt=0.3,
                    output_dt=0.25)
    assert run.success
    np.testing.assert_array_equal(run.t, [0, 0.25, 0.5, 0.75, 1.0])
    assert abs(run.x[-1, 0] - 0.5) < 1e-12
    assert run.x[2, 0] == pytest.approx(0.5, abs=1e-12) and run.x[1, 0] == pytest.approx(0.25, abs=1e-12)


@pytest.mark.parametrize("method", SCIPY_METHODS)
def test_breakpoint_is_exact_scipy(method):
    run = integrate(step_program(), x0=[0.0], params=[0.5], t_end=1.0, method=method, output_dt=0.1)
    assert run.success, run.message
    assert abs(run.x[-1, 0] - 0.5) < 1e-12
    np.testing.assert_allclose(run.x[:6, 0], run.t[:6], atol=1e-12)


def cubic_block(*, backend="auto"):
    """x' = -u where u + u^3 - x = 0."""
    x, u = sp.symbols("x u")
    block = ImplicitBlock(unknowns=(u,), inner=(), residuals=(u + u**3 - x,), jacobian=((1 + 3 * u**2,),),
                          label="cubic")
    prog = Program(time=t, states=(x,), parameters=(), steps=(block,), derivatives=(-u,), outputs=(u,))
    return compile_program(prog, key="cubic", backend=backend)


def solve_u(xv):
    return brentq(lambda s: s + s**3 - xv, -20, 20, xtol=1e-15)


@pytest.mark.parametrize("method,dt", [("rk4", 1e-3), ("LSODA", None), ("Radau", None)])
def test_nonlinear_block_run(method, dt):
    run = integrate(cubic_block(), x0=[3.0], params=[], t_end=2.0, method=method, dt=dt, output_dt=0.2,
                    rtol=1e-10, atol=1e-12)
    assert run.success, run.message
    ref = solve_ivp(lambda _t, y: [-solve_u(y[0])], (0, 2), [3.0], method="DOP853", rtol=1e-12, atol=1e-14,
                    t_eval=run.t)
    np.testing.assert_allclose(run.x[:, 0], ref.y[0], rtol=1e-7, atol=1e-9)
    for xv, uv in zip(run.x[:, 0], run.y[:, 0]):
        assert uv == pytest.approx(solve_u(xv), rel=1e-12, abs=1e-14)


def test_linear_block_run():
    x, v, a, b = sp.symbols("x v a b")
    block = ImplicitBlock(unknowns=(a, b), inner=(), residuals=(a + b - x, a - b - 2 * x),
                          jacobian=((sp.Integer(1), sp.Integer(1)), (sp.Integer(1), sp.Integer(-1))))
    prog = Program(time=t, states=(x, v), parameters=(), steps=(block,), derivatives=(v, -a), outputs=(a, b))
    system = compile_program(prog, key="linblock")
    run = integrate(system, x0=[1.0, 0.0], params=[], t_end=2.0, method="rk4", dt=1e-3, output_dt=0.5)
    w = math.sqrt(1.5)
    np.testing.assert_allclose(run.x[:, 0], np.cos(w * run.t), atol=1e-10)
    np.testing.assert_allclose(run.y, np.column_stack([1.5 * run.x[:, 0], -0.5 * run.x[:, 0]]), rtol=1e-13)


def blowup():
    x = sp.Symbol("x")
    prog = Program(time=t, states=(x,), parameters=(), steps=(), derivatives=(x**2,), outputs=(2 * x,))
    return compile_program(prog, key="blowup")


@pytest.mark.parametrize("method,dt", [("rk4", 1e-3), ("LSODA", None), ("RK45", None), ("BDF", None)])
def test_blow_up_is_reported_not_raised(method, dt):
    # (semi-implicit Euler is stable enough to jump over the pole of 1/(1 - t), so it is not listed)
    run = integrate(blowup(), x0=[1.0], params=[], t_end=2.0, method=method, dt=dt, output_dt=0.1)
    assert not run.success and run.message
    assert 0.9 <= run.fail_time <= 1.1
    assert np.all(np.isfinite(run.fail_state))
    assert len(run.t) >= 9 and run.t[-1] <= run.fail_time + 1e-12
    assert run.x.shape == (len(run.t), 1) and run.y.shape == (len(run.t), 1)
    np.testing.assert_allclose(run.x[:9, 0], 1 / (1 - run.t[:9]), rtol=1e-2)
    np.testing.assert_allclose(run.y[:, 0], 2 * run.x[:, 0])


def test_bad_arguments():
    system = damper()
    with pytest.raises(ValueError, match="RK45"):
        integrate(system, x0=[1.0, 0.0], params=[W, ZETA], t_end=1.0, method="euler", output_dt=0.1)
    with pytest.raises(ValueError, match="dt"):
        integrate(system, x0=[1.0, 0.0], params=[W, ZETA], t_end=1.0, method="RK4", output_dt=0.1)
    with pytest.raises(ValueError, match="2 states"):
        integrate(system, x0=[1.0], params=[W, ZETA], t_end=1.0, method="rk4", dt=0.1, output_dt=0.1)
