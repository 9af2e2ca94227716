"""The switching examples (clutch, two-speed gearbox, backlash, PI speed control) against hand
calculations and an independent integration."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from powerbond import load


def test_clutch_example_locks_holds_and_slips_as_the_closed_form_says():
    result = load("examples/clutch.yaml").simulate()
    T1, T2, T2b, t_step, J1, J2, Tc, w10 = 10.0, 2.0, 55.0, 6.0, 1.0, 2.0, 20.0, 50.0
    t_lock = w10 / ((Tc - T1) / J1 + (Tc - T2) / J2)
    assert result.event_times("clutch.lock") == pytest.approx([t_lock], abs=1e-9)
    assert result.event_times("clutch.unlock_forward") == pytest.approx([t_step], abs=1e-9)
    locked = (result.t > t_lock + 1e-6) & (result.t < t_step)
    assert np.max(np.abs(result["slip"][locked])) < 1e-9
    assert np.allclose(result["clutch.e"][locked], (J2 * T1 + J1 * T2) / (J1 + J2), rtol=1e-12)
    # dissipated while slipping the first time: Tc w10 t_lock / 2
    at_step = np.searchsorted(result.t, t_step)
    assert result["dissipated"][at_step - 1] == pytest.approx(Tc * w10 * t_lock / 2, rel=1e-9)
    kinetic = result["J_in.p"] ** 2 / (2 * J1) + result["J_out.p"] ** 2 / (2 * J2)
    balance = result["supplied"] - (kinetic - kinetic[0]) - result["dissipated"]
    assert np.max(np.abs(balance)) < 1e-9 * kinetic[0]


def test_gearbox_shifts_at_the_threshold_crossings_once_each_way():
    result = load("examples/two_speed_gearbox.yaml").simulate()
    T0, t_coast, i1, i2, r_w, m, c, v_up, v_down = 200.0, 20.0, 10.0, 5.0, 0.3, 1000.0, 100.0, 15.0, 10.0
    tau = m / c
    F1, F2 = T0 * i1 / r_w, T0 * i2 / r_w
    t_up = -tau * math.log(1 - v_up * c / F1)
    v_coast = F2 / c + (v_up - F2 / c) * math.exp(-(t_coast - t_up) / tau)
    t_down = t_coast + tau * math.log(v_coast / v_down)
    assert [name for _, name in result.events] == ["upshift", "downshift"]
    assert result.event_times("upshift") == pytest.approx([t_up], abs=1e-9)
    assert result.event_times("downshift") == pytest.approx([t_down], abs=1e-9)
    gear = result["gear"]
    assert np.all(gear[result.t < t_up] == 1) and np.all(gear[(result.t > t_up) & (result.t < t_down)] == 2)
    # the motor speed jumps down at the upshift by i2/i1
    assert np.allclose(result["motor_speed"], result["vehicle.f"] * np.where(gear == 1, i1, i2) / r_w)


def test_backlash_contacts_come_when_the_closed_form_says_and_energy_is_kept():
    result = load("examples/backlash.yaml").simulate()
    m, k, gap, v0 = 1.0, 1.0e5, 0.01, 0.5
    half = math.pi * math.sqrt(m / k)
    flight = 2 * gap / v0
    # right contact begins at gap/v0 and ends half a period later; then the left side
    right = [gap / v0 + n * (2 * flight + 2 * half) + s for n in range(3) for s in (0.0, half)]
    left = [gap / v0 + half + flight + n * (2 * flight + 2 * half) + s for n in range(3) for s in (0.0, half)]
    assert result.event_times("right")[:6] == pytest.approx(right, abs=1e-8)
    assert result.event_times("left")[:6] == pytest.approx(left, abs=1e-8)
    q = result["contact.q"]
    energy = result["mass.p"] ** 2 / (2 * m) + np.where(np.abs(q) > gap, 0.5 * k * (np.abs(q) - gap) ** 2, 0.0)
    assert np.max(np.abs(energy - 0.5 * m * v0**2)) < 1e-6 * 0.5 * m * v0**2


def test_pi_controller_follows_the_csv_trace_as_an_independent_integration_does():
    result = load("examples/pi_speed.yaml").simulate()
    J, b, kp, ki = 0.5, 0.02, 4.0, 20.0
    trace = np.loadtxt("examples/data/speed_trace.csv", delimiter=",", skiprows=1)

    def rhs(t, y):
        w, z = y
        error = np.interp(t, trace[:, 0], trace[:, 1]) - w
        return [(kp * error + ki * z - b * w) / J, error]

    reference = solve_ivp(rhs, (0, 12), [0.0, 0.0], t_eval=result.t, rtol=1e-11, atol=1e-12, method="DOP853",
                          max_step=0.01)
    assert np.allclose(result["rotor.f"], reference.y[0], atol=2e-5 * 100)
    assert np.allclose(result["integral"], reference.y[1], atol=2e-5 * 100)
    held = (result.t > 6.0) & (result.t < 7.0)  # the hold at 100 rad/s: the PI has settled
    assert np.max(np.abs(result["error"][held])) < 0.05


def test_a_different_csv_trace_replaces_the_input_without_recompiling(tmp_path):
    model = load("examples/pi_speed.yaml")
    from powerbond.modelfile.csv_input import read_column

    path = tmp_path / "flat.csv"
    path.write_text("t,speed\n0,30\n12,30\n")
    first = model.simulate()
    compiled = model.compiled()
    second = model.simulate(inputs={"w_ref": read_column(path, "speed", name="w_ref")})
    assert model.compiled() is compiled
    assert second["rotor.f"][-1] == pytest.approx(30.0, rel=1e-3)
    assert first["rotor.f"][-1] == pytest.approx(40.0, rel=1e-2)
