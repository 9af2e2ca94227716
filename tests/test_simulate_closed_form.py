"""Simulations against closed-form solutions: mass–spring–damper, RC, LC; the half car's outputs."""

import math

import numpy as np
import pytest

from powerbond import C, I, Model, One, R, Se, Sf, Zero, BondGraph, load


def graph_of(name, elements, bonds, parameters=None):
    return BondGraph.from_parts(name, elements, bonds, parameters=parameters)


def mass_spring_damper(m=2.0, k=50.0, c=1.5, x0=0.1):
    """m x'' + c x' + k x = 0 with x(0) = x0: the spring's q is x."""
    return Model(graph_of("msd", [One("v"), I("mass", inertia="m"), C("spring", stiffness="k", q0="x0"),
                                  R("damper", resistance="c")],
                          [("v", "mass"), ("v", "spring"), ("v", "damper")],
                          {"m": m, "k": k, "c": c, "x0": x0}))


def msd_exact(t, m, k, c, x0):
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    return x0 * np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))


@pytest.mark.parametrize("method, dt, tolerance", [("rk4", 1e-3, 1e-9), ("LSODA", None, 1e-6), ("DOP853", None, 1e-7),
                                                   ("Radau", None, 1e-6), ("euler-si", 1e-5, 2e-4),
                                                   ("ros2", 1e-3, 2e-5)])
def test_mass_spring_damper_matches_closed_form(method, dt, tolerance):
    model = mass_spring_damper()
    result = model.simulate(3.0, method=method, dt=dt, output_dt=0.01, rtol=1e-10, atol=1e-12)
    exact = msd_exact(result.t, 2.0, 50.0, 1.5, 0.1)
    # the spring's flow is the junction flow, the mass velocity: q' = v, so q = x
    assert np.max(np.abs(result["spring.q"] - exact)) < tolerance


def test_rc_discharge_and_charge():
    """RC: a voltage step U through R into C: u_C = U (1 - exp(-t / RC))."""
    graph = graph_of("rc", [Se("U", "U0"), One("loop"), R("r", resistance="Rv"), C("cap", compliance="Cv")],
                     [("U", "loop"), ("loop", "r"), ("loop", "cap")], {"U0": 5.0, "Rv": 1e3, "Cv": 1e-4})
    result = Model(graph).simulate(0.5, method="rk4", dt=1e-4, output_dt=1e-3)
    tau = 1e3 * 1e-4
    assert np.allclose(result["cap.e"], 5.0 * (1 - np.exp(-result.t / tau)), atol=1e-9)
    # the source delivers power (negative, into-element convention); the resistor dissipates
    assert np.all(result["U.power"][1:] < 0) and np.all(result["r.power"][1:] > 0)


def test_lc_conserves_energy_and_oscillates_at_one_over_sqrt_lc():
    L, Cv, q0 = 0.2, 5e-3, 1e-3
    graph = graph_of("lc", [Zero("node"), I("coil", inertia=L), C("cap", compliance=Cv, q0=q0)],
                     [("node", "coil"), ("node", "cap")])
    result = Model(graph).simulate(1.0, method="DOP853", output_dt=1e-3, rtol=1e-11, atol=1e-14)
    omega = 1 / math.sqrt(L * Cv)
    assert np.allclose(result["cap.q"], q0 * np.cos(omega * result.t), atol=1e-9)
    energy = result["coil.p"] ** 2 / (2 * L) + result["cap.q"] ** 2 / (2 * Cv)
    assert np.ptp(energy) / energy[0] < 1e-8


def test_flow_source_drives_a_spring_linearly():
    graph = graph_of("sf", [Sf("push", 0.5), Zero("n"), C("spring", stiffness=100.0)], [("push", "n"), ("n", "spring")])
    result = Model(graph).simulate(2.0, method="rk4", dt=0.01)
    assert np.allclose(result["spring.q"], 0.5 * result.t, atol=1e-12)
    assert np.allclose(result["spring.e"], 50.0 * result.t, atol=1e-9)


def test_half_car_power_balance_and_bump_breakpoints():
    model = load("examples/half_car.yaml")
    result = model.simulate(10.0, method="rk4", dt=1e-3)
    assert np.max(np.abs(result.power_balance())) < 1e-8 * np.max(np.abs(result["road_f.power"]))
    # the rear wheel meets the bump at t_r = (a + b)/v = 2 s and leaves it at 2.3 s
    rear = result["road_r.f"]
    assert np.all(rear[result.t < 2.0 - 1e-9] == 0) and np.all(rear[result.t > 2.3 + 1e-9] == 0)
    assert np.max(np.abs(rear)) == pytest.approx(0.1 * math.pi / 0.3, rel=1e-3)
    assert np.max(np.abs(result["spring_f.q"])) > 1e-3
    t = result.t
    expected = np.where(t <= 0.3, 0.1 * math.pi / 0.3 * np.cos(math.pi * t / 0.3), 0.0)
    assert np.allclose(result["road_f.f"], expected, atol=1e-12)


def test_half_car_rk4_step_refinement_agrees_with_lsoda():
    model = load("examples/half_car.yaml")
    coarse = model.simulate(5.0, method="rk4", dt=0.01)
    fine = model.simulate(5.0, method="LSODA", rtol=1e-10, atol=1e-12)
    scale = np.max(np.abs(fine["body.p"]))
    assert np.max(np.abs(coarse["body.p"] - fine["body.p"])) < 1e-5 * scale


def test_bump_breakpoint_is_not_smeared_by_a_coarse_step():
    """The bump ends at l/v = 0.3 s: with dt = 0.07 s (no multiple of it) the step still lands on 0.3."""
    graph = graph_of("bump", [Sf("road", "h*pi*v/l*cos(pi*v*t/l) if t <= l/v else 0"), Zero("n"),
                              C("spring", stiffness=1.0)],
                     [("road", "n"), ("n", "spring")], {"h": 0.1, "l": 0.3, "v": 1.0})
    result = Model(graph).simulate(1.0, method="rk4", dt=0.07, output_dt=0.1)
    # q = h sin(pi v t / l) during the bump, exactly 0 after it
    assert result["spring.q"][-1] == pytest.approx(0.0, abs=1e-6)
    for method in ("RK45", "LSODA"):
        assert Model(graph).simulate(1.0, method=method, output_dt=0.1)["spring.q"][-1] == pytest.approx(0.0, abs=1e-6)


@pytest.mark.parametrize("name", ["half_car", "gear_pair", "resistor_loop"])
def test_python_fallback_backend_matches_the_compiled_one(name):
    """The generated-Python backend (used where no C compiler exists) gives the same trajectory."""
    model = load(f"examples/{name}.yaml")
    compiled = model.simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01, backend="c")
    fallback = model.simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01, backend="python")
    assert np.allclose(compiled.states, fallback.states, rtol=1e-12, atol=1e-12)
    assert np.allclose(compiled.outputs, fallback.outputs, rtol=1e-12, atol=1e-12)


def test_dt_bounds_the_step_of_variable_step_methods():
    """A 1 ms Gaussian pulse at t = 1.5 s: a free RK45 steps over it, with --dt 0.5 ms it is resolved
    (∫ exp(−((t − 1.5)/w)²) dt = w √π)."""
    graph = graph_of("pulse", [Sf("pulse", "exp(-((t - 1.5)/w)**2)"), Zero("n"), C("tank", compliance=1.0)],
                     [("pulse", "n"), ("n", "tank")], {"w": 1e-3})
    free = Model(graph).simulate(2.0, method="RK45", output_dt=1.0)
    bounded = Model(graph).simulate(2.0, method="RK45", output_dt=1.0, dt=5e-4)
    assert bounded["tank.q"][-1] == pytest.approx(1e-3 * math.sqrt(math.pi), rel=1e-4)
    assert free["tank.q"][-1] < 0.5e-3 * math.sqrt(math.pi)
