"""The handling car's heave and pitch and its links' track change (examples/handling_car.yaml,
docs/handling.md "Heave and pitch", "Track change"): the sprung mass's six degrees of freedom with
the planar motion, against hand derivations written here:

* the heave and pitch modes from the 2 x 2 mass, damping and stiffness matrices of the sprung mass
  on its four wheel rates, M = diag(m_s, J_pitch), K = sum_i k_w,i [1, x_i]^T [1, x_i] less
  m_s g h_p in the pitch (the weight over the pitch axis), C the same of the wheel dampings;
* braking: the axle loads from the whole car's statics, front + (m a h_cg + m_s g h_p |theta|) / L,
  and the heave and pitch from K [z, theta] = [0, -m_s h_p a] (the braking force through the
  pitch axis, h_p above it); with the pitch centre at the sprung CoG (100 % anti-dive) no pitch;
* braking in a turn: the one-port powers sum to zero;
* track change beyond the roll centre's (the tables track_f, track_r): a constant slope s raises
  the axle's roll centre by dh = s t / 2, so the links carry dh F_y / t more of the transfer and
  jack the body up, the roll angle is (m_s a_y h_s - dh F_yf) / (K_phi - m_s g h_s), the heave and
  pitch K^-1 [sum jack, sum x jack + m_s h_p a_x], and the whole car's moment about its
  centreline, sum (F_z,right - F_z,left) t / 2 = m a_y h_cg + m_s g h_s phi, still holds."""

import math
from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.analysis import modes
from powerbond.graph import Table

HANDLING_CAR = Path(__file__).resolve().parent.parent / "examples" / "handling_car.yaml"


@pytest.fixture(scope="module")
def model():
    return powerbond.load(HANDLING_CAR)


def corners(v):
    """(x from the CoG, wheel rate k MR^2, wheel damping c MR^2) of the four corners."""
    front = (v["a"], v["k_f"] * v["MR_f"] ** 2, v["c_f"] * v["MR_f"] ** 2)
    rear = (-v["b"], v["k_r"] * v["MR_r"] ** 2, v["c_r"] * v["MR_r"] ** 2)
    return [front, front, rear, rear]


def heave_pitch_matrices(v):
    """M, C, K of (z, theta): each corner's travel is -(z + x theta), its spring energy
    k_w (z + x theta)^2 / 2; the sprung CoG h_p above the pitch axis tips by m_s g h_p theta."""
    stiffness = sum(k * np.outer([1, x], [1, x]) for x, k, _ in corners(v))
    damping = sum(c * np.outer([1, x], [1, x]) for x, _, c in corners(v))
    h_p = v["h_cs"] - v["h_pc"]
    stiffness[1, 1] -= v["m_s"] * v["g"] * h_p
    inertia = np.diag([v["m_s"], v["I_ys"] + v["m_s"] * v["m_u"] / v["m"] * h_p ** 2])
    return inertia, damping, stiffness


def test_the_heave_and_pitch_modes_are_the_hand_built_matrices(model):
    """Straight at 20 m/s with the speed's PI off (the car free along x, so the pitch inertia is the
    one about the whole car's CoG): the two oscillating modes the heave mass and the pitch inertia
    take part in have the eigenvalues of [[0, I], [-M^-1 K, -M^-1 C]], to 1e-9; 1.32 and 1.43 Hz
    undamped (|lambda| / 2 pi), damping ratios 0.34 and 0.42."""
    params = {"k_u": 0.0, "k_ui": 0.0}
    v = model.parameter_values(params)
    inertia, damping, stiffness = heave_pitch_matrices(v)
    inverse = np.linalg.inv(inertia)
    system = np.block([[np.zeros((2, 2)), np.eye(2)], [-inverse @ stiffness, -inverse @ damping]])
    expected = sorted((value for value in np.linalg.eigvals(system) if value.imag > 0), key=lambda value: value.imag)
    found = [mode for mode in modes(model.linearize(params=params))
             if dict(mode.participation).get("heave_mass.p", 0.0) + dict(mode.participation).get("pitch_inertia.p", 0.0) > 0.05]
    found = sorted((mode.eigenvalue for mode in found), key=lambda value: value.imag)
    assert len(found) == 2
    for value, reference in zip(found, expected):
        assert value == pytest.approx(reference, rel=1e-9)
    assert 1.2 < abs(expected[0]) / (2 * np.pi) < abs(expected[1]) / (2 * np.pi) < 1.6


def braked(model, **params):
    """3.5 m/s^2 of braking from 0.5 s (the force's rise 0.15 s), straight; the state at 5 s."""
    params = {"sw_step": 0.0, "a_brake": 3.5, "t_brake": 0.5, **params}
    result = model.simulate(5.0, method="rk4", dt=1e-3, output_dt=0.5, params=params)
    names = ("longitudinal_acceleration", "pitch_angle", "heave_position", "load_fl", "load_fr", "load_rl", "load_rr")
    return {name: float(result[name][-1]) for name in names}, model.parameter_values(params)


def test_braking_moves_the_load_forward_by_the_whole_cars_statics_and_pitches_on_the_springs(model):
    """At 3.5 m/s^2 (4.5 s after the onset, the pitch mode settled to 1e-7): the front axle carries
    m g b / L + (m a h_cg + m_s g h_p |theta|) / L (about 1100 N more) to 1e-6; the nose dives and
    the heave and pitch are K^-1 [0, -m_s h_p a] to 1e-4; the left and right loads stay equal."""
    end, v = braked(model)
    a, L = 3.5, v["L"]
    assert end["longitudinal_acceleration"] == pytest.approx(-a, rel=1e-9)
    h_p = v["h_cs"] - v["h_pc"]
    theta = end["pitch_angle"]
    front = v["m"] * v["g"] * v["b"] / L + (v["m"] * a * v["h_cg"] - v["m_s"] * v["g"] * h_p * theta) / L
    assert end["load_fl"] + end["load_fr"] == pytest.approx(front, rel=1e-6)
    assert end["load_rl"] + end["load_rr"] == pytest.approx(v["m"] * v["g"] - front, rel=1e-6)
    assert end["load_fl"] == pytest.approx(end["load_fr"], rel=1e-12)
    assert 1000 < front - v["m"] * v["g"] * v["b"] / L < 1200
    _, _, stiffness = heave_pitch_matrices(v)
    heave, pitch = np.linalg.solve(stiffness, [0.0, -v["m_s"] * h_p * a])
    assert theta == pytest.approx(pitch, rel=1e-4) and theta < 0
    assert end["heave_position"] == pytest.approx(heave, rel=1e-4)


def test_with_the_pitch_centre_at_the_sprung_centre_of_gravity_the_body_does_not_pitch(model):
    """100 % anti-dive (h_pc = h_cs, so h_p = 0): the braking force passes the sprung CoG, the
    springs carry nothing of it and the body stays level (to 1e-12 rad); the load still moves
    forward by m a h_cg / L, all of it through the links, to 1e-9."""
    h_cs = model.parameter_values()["h_cs"]
    end, v = braked(model, h_pc=h_cs)
    assert abs(end["pitch_angle"]) < 1e-12 and abs(end["heave_position"]) < 1e-12
    front = v["m"] * v["g"] * v["b"] / v["L"] + v["m"] * 3.5 * v["h_cg"] / v["L"]
    assert end["load_fl"] + end["load_fr"] == pytest.approx(front, rel=1e-9)


def test_braking_in_a_turn_loads_the_outer_front_wheel_most_and_the_power_balances(model):
    """The step steer, then 3 m/s^2 of braking from 3 s: the load moves forward and outward at once
    (the outer front wheel, front right in a left turn, carries the most, the inner rear the least),
    the nose dives and the body rolls out of the turn; the one-port powers sum to zero within 1e-9
    of the largest."""
    result = model.simulate(4.5, method="rk4", dt=1e-3, output_dt=0.005,
                            params={"a_brake": 3.0, "t_brake": 3.0})
    loads = {corner: float(result[f"load_{corner}"][-1]) for corner in ("fl", "fr", "rl", "rr")}
    assert max(loads, key=loads.get) == "fr" and min(loads, key=loads.get) == "rl"
    assert result["pitch_angle"][-1] < 0 < result["roll_angle"][-1]
    scale = max(float(np.max(np.abs(result[name]))) for name in result.columns() if name.endswith(".power"))
    assert np.max(np.abs(result.power_balance())) < 1e-9 * scale


RAISED = 0.08    # the front roll centre raised by 8 cm through the track change's slope [m]


def turned(model, tables=None):
    """Six seconds of the step steer (0.5 rad at the steering wheel, 3.1 m/s^2): the end values."""
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.5, tables=tables)
    names = ("speed", "yaw_rate", "roll_angle", "pitch_angle", "heave_position", "lateral_acceleration",
             "longitudinal_acceleration", "front_lateral_force", "delta_fl", "delta_fr", "deflection_fl.e",
             "deflection_fr.e", "load_fl", "load_fr", "load_rl", "load_rr")
    return {name: float(result[name][-1]) for name in names}, result


@pytest.fixture(scope="module")
def track_change(model):
    """The turn with the front track changing by s = 2 dh / t_f per metre of bump beyond the roll
    centre's (a linear table), and the same turn without; the parameter values."""
    v = model.parameter_values()
    slope = 2 * RAISED / v["t_f"]
    tables = {"track_f": Table.of("track_f", (-0.08, 0.08), (-0.08 * slope, 0.08 * slope))}
    return turned(model, tables), turned(model), v, slope


def test_track_change_raises_the_roll_centre_the_roll_falls_by_its_jacking(track_change):
    """The jacking's roll moment -dh F_yf: phi = (m_s a_y h_s - dh F_yf) / (K_phi - m_s g h_s) to
    1e-3 (a_y = u r), 10 % less roll than without; the front axle's transfer (F_z,fr - F_z,fl) / 2 is
    the roll-centre formula's plus dh F_yf / t_f to 1e-3; the one-port powers sum to zero."""
    (end, result), (plain, _), v, _ = track_change
    net = v["K_phi_f"] + v["K_phi_r"] - v["m_s"] * v["g"] * v["h_s"]
    a_y = end["speed"] * end["yaw_rate"]
    expected = (v["m_s"] * a_y * v["h_s"] - RAISED * end["front_lateral_force"]) / net
    assert end["roll_angle"] == pytest.approx(expected, rel=1e-3)
    assert 0.85 < end["roll_angle"] / plain["roll_angle"] < 0.95
    front = (v["K_phi_f"] * end["roll_angle"] + v["m_sf"] * a_y * v["h_rc_f"] + v["m_uf"] * a_y * v["h_u"]
             + RAISED * end["front_lateral_force"]) / v["t_f"]
    assert (end["load_fr"] - end["load_fl"]) / 2 == pytest.approx(front, rel=1e-3)
    scale = max(float(np.max(np.abs(result[name]))) for name in result.columns() if name.endswith(".power"))
    assert np.max(np.abs(result.power_balance())) < 1e-9 * scale


def test_track_change_jacks_the_body_up_by_the_wheel_rates(track_change):
    """Each front wheel's link pushes the body up by jack = +-cos(delta) s F (F the tyre's lateral
    force in its own axes, + left, - right): the heave and pitch are the wheel rates' response,
    K [z, theta] = [sum jack, sum x jack + m_s h_p a_x] (a_x the turn's -r w along the body), to 1e-3;
    the outer wheel's larger force lifts the body, 0.64 mm here."""
    (end, _), (plain, _), v, slope = track_change
    jacks = [math.cos(end["delta_fl"]) * slope * end["deflection_fl.e"],
             -math.cos(end["delta_fr"]) * slope * end["deflection_fr.e"]]
    _, _, stiffness = heave_pitch_matrices(v)
    h_p = v["h_cs"] - v["h_pc"]
    forces = [sum(jacks), v["a"] * sum(jacks) + v["m_s"] * h_p * end["longitudinal_acceleration"]]
    heave, pitch = np.linalg.solve(stiffness, forces)
    assert end["heave_position"] == pytest.approx(heave, rel=1e-3)
    assert end["pitch_angle"] == pytest.approx(pitch, rel=1e-3)
    assert 3e-4 < end["heave_position"] < 2e-3 and abs(plain["heave_position"]) < 2e-5


def test_with_track_change_the_whole_cars_moment_about_its_centreline_still_holds(track_change):
    """sum over the axles of (F_z,right - F_z,left) t / 2 = m a_y h_cg + m_s g h_s phi (a_y the
    CoG's lateral acceleration; the rolled sprung mass's weight moved sideways), to 1e-5, with the
    track change and without."""
    for end, _ in track_change[:2]:
        v = track_change[2]
        moment = ((end["load_fr"] - end["load_fl"]) * v["t_f"] + (end["load_rr"] - end["load_rl"]) * v["t_r"]) / 2
        expected = v["m"] * end["lateral_acceleration"] * v["h_cg"] + v["m_s"] * v["g"] * v["h_s"] * end["roll_angle"]
        assert moment == pytest.approx(expected, rel=1e-5)
