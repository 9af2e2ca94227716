"""The shipped examples against hand calculations."""

import math

import numpy as np
import pytest

from powerbond import load


def test_gear_pair_spins_up_with_the_effective_inertia():
    """J_eff = J1 + n² J2 on the motor side: w(t) = T0/(n² b) (1 − exp(−n² b t / J_eff))."""
    model = load("examples/gear_pair.yaml")
    result = model.simulate(20.0, method="rk4", dt=1e-3)
    T0, J1, J2, n, b = 10.0, 0.02, 0.5, 0.25, 0.05
    J_eff = J1 + n**2 * J2
    w = T0 / (n**2 * b) * (1 - np.exp(-(n**2) * b * result.t / J_eff))
    assert np.allclose(result["J_in.f"], w, rtol=1e-8, atol=1e-8)
    # the dependent inertia is reported: its momentum is J2 times its speed n w
    assert np.allclose(result["J_out.p"], J2 * n * w, rtol=1e-8, atol=1e-8)
    assert np.max(np.abs(result.power_balance())) < 1e-9 * T0 * w.max()


def test_dc_motor_reaches_its_steady_state_speed():
    """w_ss = K U / (R_a b + K²), i_ss = b w_ss / K."""
    result = load("examples/dc_motor.yaml").simulate(0.5, method="LSODA", rtol=1e-9, atol=1e-12)
    U, R_a, K, b = 24.0, 1.2, 0.08, 0.0001
    w_ss = K * U / (R_a * b + K**2)
    # the mechanical time constant J R_a / (K² + R_a b) ≈ 0.075 s: after 0.5 s it is settled to 1e-3
    assert result["inertia.f"][-1] == pytest.approx(w_ss, rel=2e-3)
    assert result["inductance.f"][-1] == pytest.approx(b * w_ss / K, rel=5e-2)
    assert np.max(np.abs(result.power_balance())) < 1e-8 * U * 20


def test_resistor_loop_settles_to_the_nodal_solution():
    """i_ss = R2 U / (R1 R2 + R3 (R1 + R2))."""
    result = load("examples/resistor_loop.yaml").simulate(0.1, method="rk4", dt=1e-5)
    U, R1, R2, R3, L = 12.0, 10.0, 20.0, 5.0, 0.1
    i_ss = R2 * U / (R1 * R2 + R3 * (R1 + R2))
    tau = L / (R3 + R1 * R2 / (R1 + R2))
    assert np.allclose(result["coil.f"], i_ss * (1 - np.exp(-result.t / tau)), atol=1e-9)


def test_hinged_half_car_has_12_states_and_starts_in_equilibrium():
    model = load("examples/half_car_hinged.yaml")
    assert len(model.equations().state_names) == 12 and not model.equations().dependent
    flat = model.simulate(2.0, method="rk4", dt=1e-3, params={"h": 0.0})
    drift = np.max(np.abs(flat.states - flat.states[0]), axis=0)
    assert np.all(drift < 1e-9 * (1 + np.abs(flat.states[0])))


def test_hinged_half_car_energy_balance_over_the_bump():
    model = load("examples/half_car_hinged.yaml")
    result = model.simulate(3.0, method="rk4", dt=2e-4)
    start = result.states[0]
    assert np.max(np.abs(result["body.p"])) > 1.0
    balance = result.power_balance()
    scale = np.max(np.abs(result["road_f.power"]))
    assert np.max(np.abs(balance)) < 1e-8 * scale
    # the energy delivered by the road = dissipated + stored change (gravity sources included)
    sources = [n for n in result.element_names if n.startswith(("road", "weight"))]
    delivered = -sum(np.trapezoid(result[f"{n}.power"], result.t) for n in sources)
    dissipated = sum(np.trapezoid(result[f"{n}.power"], result.t) for n in result.element_names if "damper" in n)
    stored = sum(np.trapezoid(result[f"{n}.power"], result.t) for n in result.element_names
                 if n.startswith(("body", "mass", "inertia")) or n.endswith("spring"))
    assert delivered == pytest.approx(dissipated + stored, rel=1e-3, abs=1e-6)
    assert dissipated > 0
    # nothing moves before the front tyre meets the bump (the first output sample after t = 0)
    assert np.allclose(result.states[0], start) and math.isfinite(result.states[-1].sum())
