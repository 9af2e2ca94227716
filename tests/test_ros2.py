"""ROS2, the two-stage Rosenbrock W-method (docs/conventions.md §8), against closed forms.

Verwer et al. (1999): W k1 = f(t, x), W k2 = f(t + h, x + h k1) - 2 k1, x+ = x + h (3/2 k1 + 1/2 k2),
W = I - gamma h J, gamma = 1 + 1/sqrt(2): second order for any W (so a W held over steps keeps the
order) and L-stable (a stiff mode is damped in one step, not amplified)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from powerbond import C, Model, One, R, Se, BondGraph
from powerbond.codegen import compile_program
from powerbond.equations.program import Assign, Program
from powerbond.simulation.integrate import integrate

t = sp.Symbol("t")


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("POWERBOND_CACHE_DIR", str(tmp_path / "cache"))


def cubic(backend):
    """x' = -x^3: x(t) = x0 / sqrt(1 + 2 x0^2 t); its Jacobian -3 x^2 changes along the path, so a
    W held over four steps is a stale one."""
    x = sp.Symbol("x")
    prog = Program(time=t, states=(x,), parameters=(), steps=(), derivatives=(-x**3,), outputs=(),
                   jacobian=((0, 0, -3 * x**2),))
    return compile_program(prog, key="ros2-cubic", backend=backend)


def stiff_tracker(backend):
    """x' = -L (x - cos t) - sin t with L = 1e6: x(t) = cos t + (x0 - 1) e^(-L t)."""
    x, lam = sp.symbols("x L")
    prog = Program(time=t, states=(x,), parameters=(lam,), steps=(), outputs=(),
                   derivatives=(-lam * (x - sp.cos(t)) - sp.sin(t),), jacobian=((0, 0, -lam),))
    return compile_program(prog, key="ros2-stiff", backend=backend)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_second_order_with_a_jacobian_held_over_steps(backend):
    system, x0, t_end = cubic(backend), 2.0, 1.0
    exact = x0 / math.sqrt(1 + 2 * x0**2 * t_end)
    errors = []
    for dt in (0.02, 0.01, 0.005):
        run = integrate(system, x0=[x0], params=[], t_end=t_end, method="ros2", dt=dt, output_dt=t_end)
        assert run.success
        errors.append(abs(run.x[-1, 0] - exact))
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.15)
    assert errors[1] / errors[2] == pytest.approx(4.0, rel=0.15)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_the_rows_asked_for_do_not_change_the_run(backend):
    """The cubic x' = -x^3 at 10 ms, rows every step, every 0.1 s or only at the end: a W held over an
    output time (not a breakpoint) serves the steps after it, so the path is the same and the end
    agrees to the rounding of the step times (a W made anew at every output time moved it by 1.1e-4),
    and within 1e-3 of the closed form x0 / sqrt(1 + 2 x0^2 t) (second order: 6.7e-4 at this step)."""
    system, x0, t_end = cubic(backend), 2.0, 1.0
    ends = [integrate(system, x0=[x0], params=[], t_end=t_end, method="ros2", dt=0.01, output_dt=every).x[-1, 0]
            for every in (0.01, 0.1, t_end)]
    assert max(ends) - min(ends) <= 1e-14
    assert ends[0] == pytest.approx(x0 / math.sqrt(1 + 2 * x0**2 * t_end), abs=1e-3)


def test_backends_agree_on_the_held_jacobian():
    runs = [integrate(cubic(be), x0=[2.0], params=[], t_end=1.0, method="ros2", dt=0.01, output_dt=0.1)
            for be in ("c", "python")]
    np.testing.assert_allclose(runs[0].x, runs[1].x, rtol=0, atol=1e-14)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_l_stable_where_rk4_blows_up(backend):
    """h L = 1e4: RK4 diverges; ROS2 follows cos t, its transient gone after the first step."""
    system = stiff_tracker(backend)
    run = integrate(system, x0=[0.0], params=[1e6], t_end=2.0, method="ros2", dt=0.01, output_dt=0.1)
    assert run.success
    assert np.max(np.abs(run.x[1:, 0] - np.cos(run.t[1:]))) < 1e-4
    rk4 = integrate(system, x0=[0.0], params=[1e6], t_end=2.0, method="rk4", dt=0.01, output_dt=0.1)
    assert not rk4.success


def test_quadrature_of_the_resistor_loss_against_the_capacitor_energy():
    """RC discharge: the resistor's ∫ P dt is the capacitor's lost energy C U0^2 / 2 (1 - e^(-2t/RC)),
    integrated by the trapezoid at the step's ends to second order."""
    c_value, r_value, u0, t_end = 1e-3, 100.0, 10.0, 0.2
    graph = BondGraph.from_parts("rc", [One("loop"), R("r", resistance="Rv"), C("cap", compliance="Cv", q0="q0")],
                                 [("loop", "r"), ("loop", "cap")], parameters={"Rv": r_value, "Cv": c_value,
                                                                                "q0": c_value * u0})
    exact = 0.5 * c_value * u0**2 * (1 - math.exp(-2 * t_end / (r_value * c_value)))
    errors = []
    for dt in (4e-3, 2e-3):
        result = Model(graph).simulate(t_end, method="ros2", dt=dt, output_dt=t_end, activity="energy")
        errors.append(abs(result["energy:r"][-1] - exact))
    assert errors[1] < 1e-3 * exact
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.25)


def test_model_source_with_a_voltage_step_through_the_stepper(tmp_path):
    """The stepper runs ROS2 too: an RC charged through R from U: u_C = U (1 - e^(-t/RC))."""
    graph = BondGraph.from_parts("rcs", [Se("U", "U0"), One("loop"), R("r", resistance="Rv"),
                                         C("cap", compliance="Cv")],
                                 [("U", "loop"), ("loop", "r"), ("loop", "cap")],
                                 parameters={"U0": 5.0, "Rv": 1e3, "Cv": 1e-4})
    stepper = Model(graph).stepper(dt=1e-3, method="ros2", substeps=5)
    for _ in range(100):
        stepper.step(np.array([]))
    u_c = stepper.state_array[0] / 1e-4
    assert u_c == pytest.approx(5.0 * (1 - math.exp(-0.5 / 0.1)), rel=1e-4)


def logistic(backend):
    """x' = a (1 - x^2) from 0: x(t) = tanh(a t). The Jacobian -2 a x is zero at the start, -2 a at
    the stable equilibrium x = 1 (x = -1 is the unstable one)."""
    x, a = sp.symbols("x a")
    prog = Program(time=t, states=(x,), parameters=(a,), steps=(), outputs=(), derivatives=(a * (1 - x**2),),
                   jacobian=((0, 0, -2 * a * x),))
    return compile_program(prog, key="ros2-logistic", backend=backend)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_a_step_whose_start_jacobian_misses_the_stiffness_is_split(backend):
    """a h = 2: from x = 0, W = I (J = 0 there), so the stage goes to x + h k1 = 2, where f = -600,
    and the unsplit step ends at x = -2: ROS2 then settled, L-stable, on the unstable equilibrium
    x = -1, a silent wrong answer. Its second-order correction (-4) is far beyond half its
    first-order change (2), so the step is split (docs/conventions.md §8) and the run follows
    tanh(a t) to its stable x = 1."""
    system = logistic(backend)
    run = integrate(system, x0=[0.0], params=[200.0], t_end=0.1, method="ros2", dt=0.01, output_dt=0.01)
    assert run.success
    exact = np.tanh(200.0 * run.t)
    assert np.all(run.x[:, 0] > -1e-12) and np.all(run.x[:, 0] < 1.0 + 1e-12)
    assert np.max(np.abs(run.x[:, 0] - exact)) < 0.07
    assert abs(run.x[-1, 0] - 1.0) < 1e-6


def test_backends_agree_on_split_steps():
    runs = [integrate(logistic(be), x0=[0.0], params=[200.0], t_end=0.1, method="ros2", dt=0.01, output_dt=0.01)
            for be in ("c", "python")]
    np.testing.assert_allclose(runs[0].x, runs[1].x, rtol=0, atol=1e-14)
