"""A car that turns (examples/planar_car.yaml: the body's u, v, r in its own axes with the Euler
coupling, four tyres with the lateral magic formula and relaxation; issue 19's first chassis)
against the single-track (bicycle) model written here: the steady yaw rate at low lateral
acceleration against r/delta = u / (L + K_us u²), K_us = (m/L)(b/C_f − a/C_r), and a small step
steer against the linear bicycle with the same relaxation solved by scipy."""

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import powerbond

PLANAR_CAR = Path(__file__).resolve().parent.parent / "examples" / "planar_car.yaml"


@pytest.fixture(scope="module")
def car():
    model = powerbond.load(PLANAR_CAR)
    return model, model.parameter_values()


def axle_stiffness(v):
    """Each axle's cornering stiffness [N/rad]: two tyres of B C D F_z at the static loads."""
    L = v["a"] + v["b"]
    front, rear = v["m"] * v["g"] * v["b"] / L / 2, v["m"] * v["g"] * v["a"] / L / 2
    return 2 * v["B_f"] * v["C"] * v["D"] * front, 2 * v["B_r"] * v["C"] * v["D"] * rear


@pytest.mark.parametrize("steer", [0.002, 0.005])
def test_the_steady_yaw_rate_is_the_bicycle_models_at_low_lateral_acceleration(car, steer):
    """At 0.24 and 0.6 m/s² of lateral acceleration the yaw rate after 6 s is the closed form's to
    1e-3 (the two tracks, the tyres' curvature and the load transfer are second order there); the
    car understeers (K_us > 0: the front tyres are softer)."""
    model, v = car
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.5, params={"steer_step": steer})
    front, rear = axle_stiffness(v)
    L = v["a"] + v["b"]
    understeer = v["m"] / L * (v["b"] / front - v["a"] / rear)
    u = float(result["speed"][-1])
    assert understeer > 0
    assert float(result["yaw_rate"][-1]) == pytest.approx(u * steer / (L + understeer * u ** 2), rel=1e-3)
    assert u == pytest.approx(v["u_ref"], rel=1e-4)


def test_far_from_it_the_tyres_saturate_and_the_yaw_rate_falls_short():
    """At 0.05 rad (5.7 m/s²) the front tyres work on the magic formula's bend: the yaw rate is
    below the linear closed form's by more than 2 %."""
    model = powerbond.load(PLANAR_CAR)
    v = model.parameter_values()
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.5, params={"steer_step": 0.05})
    front, rear = axle_stiffness(v)
    L = v["a"] + v["b"]
    u = float(result["speed"][-1])
    linear = u * 0.05 / (L + v["m"] / L * (v["b"] / front - v["a"] / rear) * u ** 2)
    assert float(result["yaw_rate"][-1]) < 0.98 * linear


def test_a_small_step_steer_follows_the_linear_bicycle_with_relaxation(car):
    """delta steps by 0.002 rad at 0.5 s at 20 m/s. The reference, states v, r and each axle's
    relaxed slip angle alpha' (sigma alpha'' = v_c − u alpha', v_c = v + a r − u delta front,
    v − b r rear; force −C alpha'), by solve_ivp: the yaw rate to 1e-4 of its peak, through the
    overshoot."""
    model, v = car
    steer = 0.002
    result = model.simulate(3.0, method="rk4", dt=1e-3, output_dt=0.005, params={"steer_step": steer})
    front, rear = axle_stiffness(v)
    u, m, J, a, b, sigma = v["u_ref"], v["m"], v["J_z"], v["a"], v["b"], v["sigma"]

    def rates(t, x):
        lateral, yaw, alpha_f, alpha_r = x
        delta = steer if t >= 0.5 else 0.0
        return [(-front * alpha_f - rear * alpha_r) / m - u * yaw, (-a * front * alpha_f + b * rear * alpha_r) / J,
                (lateral + a * yaw - u * delta - u * alpha_f) / sigma, (lateral - b * yaw - u * alpha_r) / sigma]

    t = np.asarray(result["t"])
    after = t >= 0.5
    reference = solve_ivp(rates, (0.5, 3.0), [0, 0, 0, 0], t_eval=t[after], rtol=1e-10, atol=1e-13, max_step=0.01)
    yaw = np.asarray(result["yaw_rate"])[after]
    peak = np.abs(reference.y[1]).max()
    assert np.abs(yaw - reference.y[1]).max() < 1e-4 * peak
    assert peak > 1.01 * abs(reference.y[1][-1])            # it overshoots before it settles
