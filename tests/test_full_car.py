"""The 7-DOF full car (examples/full_car.yaml: heave, pitch, roll and four wheel hops; seed 001's
full-car ride model) against a mass, stiffness and damping matrix built here by hand: its modes
from powerbond's exact linearisation equal the eigenvalues of M q'' + C q' + K q = 0; undamped, the
natural frequencies are sqrt(eig(M^-1 K)); a bump under the left wheels rolls the body, and the
power balance closes."""

import math
from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.analysis import modes

FULL_CAR = Path(__file__).resolve().parent.parent / "examples" / "full_car.yaml"


def matrices(v: dict):
    """M, C, K over q = (z, theta, phi, z_fl, z_fr, z_rl, z_rr): each corner's body point is
    z + x theta + y phi; its suspension acts between that point and its wheel, its tyre between
    the wheel and the road."""
    corners = [(v["a"], v["w_f"] / 2, v["k_sf"], v["c_sf"], v["m_wf"]), (v["a"], -v["w_f"] / 2, v["k_sf"], v["c_sf"], v["m_wf"]),
               (-v["b"], v["w_r"] / 2, v["k_sr"], v["c_sr"], v["m_wr"]), (-v["b"], -v["w_r"] / 2, v["k_sr"], v["c_sr"], v["m_wr"])]
    M = np.diag([v["m"], v["J_y"], v["J_x"]] + [c[4] for c in corners])
    K, C = np.zeros((7, 7)), np.zeros((7, 7))
    for i, (x, y, k, c, _) in enumerate(corners):
        relative = np.zeros(7)
        relative[:3] = [-1.0, -x, -y]
        relative[3 + i] = 1.0                      # wheel minus body point
        K += k * np.outer(relative, relative)
        C += c * np.outer(relative, relative)
        wheel = np.zeros(7)
        wheel[3 + i] = 1.0
        K += v["k_t"] * np.outer(wheel, wheel)
        C += v["c_t"] * np.outer(wheel, wheel)
    return M, C, K


def nonzero(values):
    return sorted((z for z in values if abs(z) > 1e-6), key=lambda z: (round(abs(z), 6), z.imag))


@pytest.mark.parametrize("damped", [True, False])
def test_the_modes_are_the_hand_built_matrices_eigenvalues(damped):
    """Damped: the 14 eigenvalues of [[0, I], [-M^-1 K, -M^-1 C]] (the fifteenth state is the
    warp that four corners cannot give three body coordinates: an eigenvalue 0). Undamped: the
    frequencies are sqrt(eig(M^-1 K)) / 2 pi."""
    model = powerbond.load(FULL_CAR)
    params = None if damped else {"c_sf": 0.0, "c_sr": 0.0, "c_t": 0.0}
    v = model.parameter_values(params)
    M, C, K = matrices(v)
    inverse = np.linalg.inv(M)
    companion = np.block([[np.zeros((7, 7)), np.eye(7)], [-inverse @ K, -inverse @ C]])
    expected = nonzero(np.linalg.eigvals(companion))
    linear = model.linearize(params=params)
    found = nonzero(np.linalg.eigvals(linear.A))
    assert len(found) == 14 and np.isclose(sorted(abs(z) for z in np.linalg.eigvals(linear.A))[0], 0, atol=1e-9)
    for got, want in zip(found, expected):
        assert got == pytest.approx(want, rel=1e-9, abs=1e-9)
    if not damped:
        hand = sorted(np.sqrt(np.linalg.eigvals(inverse @ K).real) / (2 * math.pi))
        listed = sorted(mode.frequency_hz for mode in modes(linear) if mode.frequency_hz > 1e-6)
        assert listed == pytest.approx(hand, rel=1e-9)
        assert 1.0 < hand[0] < 1.6 and 10 < hand[3] < 14       # body modes near 1–1.5 Hz, wheel hop near 12 Hz


def test_a_bump_under_the_left_wheels_rolls_the_body_and_the_power_balances():
    """The bump under the left wheels only: the body rolls one way and back, and the energies of
    all the elements (∫ P dt into each; the road's inputs deliver, so theirs is negative) sum to
    zero: what the road did is what the dampers took and the springs and masses hold."""
    model = powerbond.load(FULL_CAR)
    result = model.simulate(3.0, method="rk4", dt=2.5e-4, output_dt=0.005, activity="energy")
    roll_rate = np.asarray(result["body_roll.p"]) / 550
    assert roll_rate.max() > 0.1 and roll_rate.min() < -0.03
    stored = sum(float(result[f"energy:{name}"][-1]) for name in result.element_names
                 if name.startswith(("body", "wheel_mass", "spring", "tyre_spring")))
    lost = sum(float(result[f"energy:{name}"][-1]) for name in result.element_names
               if name.startswith(("damper", "tyre_damper")))
    supplied = sum(float(result[f"energy:road_{c}"][-1]) for c in ("fl", "fr", "rl", "rr"))
    assert supplied < -10.0 and lost > 10.0
    assert abs(supplied + stored + lost) < 1e-9 * abs(supplied)
