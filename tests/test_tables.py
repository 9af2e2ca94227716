"""Tables in the compiled equations: interpolation, clamping, slopes in the Jacobian, new data
without recompiling — against hand-computed values."""

import numpy as np
import pytest

import powerbond
from powerbond.graph import BondGraph, I, One, R, Se, Table, signal

RAMP = Table.of("push", [0.0, 1.0, 3.0], [0.0, 4.0, 0.0])         # a triangle: 0 → 4 at t = 1 → 0 at t = 3
MAP = Table.of("map", [0.0, 10.0], [0.0, 1.0, 2.0], [[0.0, 1.0, 4.0], [10.0, 11.0, 14.0]])


def pushed_mass():
    graph = BondGraph.from_parts("pushed", [Se("force", "push(t)"), One("j"), I("mass", inertia=2.0)],
                                 [("force", "j"), ("j", "mass")])
    graph.add_table(RAMP)
    graph.add_table(MAP)
    graph.add_signal(signal("late", "push(t + 10)"))       # beyond the last knot: clamped to 0
    graph.add_signal(signal("early", "push(t - 10)"))      # before the first knot: clamped to 0
    graph.add_signal(signal("grid", "map(2.5 + t, 0.5 + t/4)"))
    graph.add_signal(signal("corner", "map(-5, 9)"))       # both arguments clamped: the corner value 4
    return graph


def test_a_table_force_integrates_to_the_hand_computed_momentum():
    result = powerbond.Model(pushed_mass()).simulate(4.0, method="rk4", dt=1e-3, output_dt=0.5)
    # momentum = ∫ force: 2 t² up to t = 1, then 2 + 4 (t − 1) − (t − 1)², flat (6) after t = 3
    t = result.t
    expected = np.where(t <= 1, 2 * t**2, np.where(t <= 3, 2 + 4 * (t - 1) - (t - 1) ** 2, 6.0))
    assert np.allclose(result["mass.p"], expected, atol=1e-9)
    assert np.allclose(result["force.e"], [RAMP(v) for v in t], atol=1e-12)
    assert np.all(result["late"] == 0.0) and np.all(result["early"] == 0.0)
    assert np.all(result["corner"] == 4.0)


def test_a_two_dimensional_table_is_bilinear_inside_a_cell():
    result = powerbond.Model(pushed_mass()).simulate(2.0, method="rk4", dt=1e-3, output_dt=0.5)
    # map(u, w) = u + w² at the grid nodes; bilinear between: in the cell w ∈ [0, 1], map = u + w,
    # in w ∈ [1, 2], map = u + 1 + 3 (w − 1)
    for t, value in zip(result.t, result["grid"]):
        u, w = 2.5 + t, 0.5 + t / 4
        expected = u + (w if w <= 1 else 1 + 3 * (w - 1))
        assert value == pytest.approx(expected, abs=1e-12)


def test_the_exact_jacobian_uses_the_table_slopes():
    graph = BondGraph.from_parts("spring_table", [One("j"), I("mass", inertia=1.0, p0=0.3),
                                                  R("damper", effort="curve(f)")],
                                 [("j", "mass"), ("j", "damper")])
    graph.add_table(Table.of("curve", [-1.0, 0.0, 0.5, 2.0], [-3.0, 0.0, 0.5, 5.0]))
    model = powerbond.Model(graph)
    system = model.compiled()
    p = model.runtime_parameters(system, model.parameter_values())
    for momentum, slope in ((0.3, 1.0), (1.0, 3.0), (-0.5, 3.0), (5.0, 0.0), (-5.0, 0.0)):
        assert system.jacobian(0.0, [momentum], p)[0, 0] == pytest.approx(-slope)
    linear = model.linearize(at={"mass.p": 1.0})
    assert linear.A[0, 0] == pytest.approx(-3.0)


def test_new_table_data_run_without_recompiling():
    model = powerbond.Model(pushed_mass())
    before = model.simulate(4.0, method="rk4", dt=1e-3, output_dt=1.0)
    compiled = model.compiled()
    model.graph.add_table(Table.of("push", [0.0, 4.0], [1.0, 1.0]))  # same name and shape class: data only
    after = model.simulate(4.0, method="rk4", dt=1e-3, output_dt=1.0)
    assert model.compiled() is compiled
    assert after["mass.p"][-1] == pytest.approx(4.0)
    assert before["mass.p"][-1] == pytest.approx(6.0)
