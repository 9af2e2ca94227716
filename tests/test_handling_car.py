"""The handling car with roll (examples/handling_car.yaml: the planar car's u, v, r plus the sprung
mass's roll about a roll axis, corner springs and dampers through motion ratios, anti-roll bars,
camber over wheel travel from kinematic tables, the lateral load transfer from the roll DOF, a
steering rack with a compliant column; docs/handling.md) against hand formulas written here:

* the roll gradient  phi = m_s a_y h_s / (K_phi,f + K_phi,r - m_s g h_s),
  K_phi = k MR^2 t^2 / 2 + k_bar g^2 t^2  (springs through their motion ratio, the bar);
* each axle's load transfer  dF_z,i = K_phi,i phi / t_i + (m_s,i h_rc,i + m_u,i h_u) a_y / t_i;
* the roll mode  omega^2 = (K_phi - m_s g h_s) / I  with zeta = C_phi / (2 sqrt((K_phi - m_s g h_s) I));
* the steering ratio and the column's compliance  delta = delta_sw / i_s - t_m F_yf / (k_col i_s^2);
* the understeer gradient  K_us = m b / (L C_f) - m a / (L C_r) + t_m m b / (L k_col i_s^2)
  + c_gamma rho (kappa_r - kappa_f)  (tyres, compliance steer, camber in roll), and the load
  transfer's second-order part through the tyres' load sensitivity;
* roll steer from toe over travel  dK_us = -(eps_f - eps_r) rho,  eps = s t / 2  (the bicycle model
  with each axle steered eps phi in roll, s the toe gain [rad/m])."""

import math
from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.analysis import modes
from powerbond.graph import Table

HANDLING_CAR = Path(__file__).resolve().parent.parent / "examples" / "handling_car.yaml"
DEG_PER_MM = math.pi / 180 / 1e-3          # a camber gain of 1 deg per mm, in rad per m


@pytest.fixture(scope="module")
def model():
    return powerbond.load(HANDLING_CAR)


def steady(model, tables=None, **params):
    """Six seconds of a step steer (steady by then: the roll and yaw modes are damped within a
    second); the end values and the parameter values. ``tables`` replaces kinematic tables."""
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.5, params=params, tables=tables)
    end = {name: float(result[name][-1]) for name in
           ("speed", "yaw_rate", "roll_angle", "delta", "delta_sw", "load_fl", "load_fr", "load_rl", "load_rr",
            "deflection_fl.e", "deflection_fr.e", "longitudinal_acceleration", "pitch_angle", "heave_position")}
    end["a_y"] = end["speed"] * end["yaw_rate"]
    return end, model.parameter_values(params)


def roll_stiffness(v):
    """Each axle's roll stiffness from the parts: wheel rate k MR^2 over the track, the bar k_bar g^2 t^2."""
    front = v["k_f"] * v["MR_f"] ** 2 * v["t_f"] ** 2 / 2 + v["k_bar_f"] * (v["MR_arb_f"] / v["l_arb_f"]) ** 2 * v["t_f"] ** 2
    rear = v["k_r"] * v["MR_r"] ** 2 * v["t_r"] ** 2 / 2 + v["k_bar_r"] * (v["MR_arb_r"] / v["l_arb_r"]) ** 2 * v["t_r"] ** 2
    return front, rear


def sprung_height(v):
    """h_s: the sprung CoG (from the whole car's and the unsprung CoG heights) over the roll axis."""
    h_sprung = (v["m"] * v["h_cg"] - v["m_u"] * v["h_u"]) / v["m_s"]
    return h_sprung - (v["h_rc_f"] * v["b"] + v["h_rc_r"] * v["a"]) / v["L"]


@pytest.mark.parametrize("steer", [0.3, 0.8])
def test_the_steady_roll_angle_is_the_roll_gradients(model, steer):
    """At 1.9 and 4.9 m/s^2 the roll angle is m_s a_y h_s / (K_f + K_r - m_s g h_s) to 1 %,
    a_y = u r; about 4.8 deg per g."""
    end, v = steady(model, sw_step=steer)
    front, rear = roll_stiffness(v)
    h_s = sprung_height(v)
    expected = v["m_s"] * end["a_y"] * h_s / (front + rear - v["m_s"] * v["g"] * h_s)
    assert end["roll_angle"] == pytest.approx(expected, rel=1e-2)
    gradient = math.degrees(expected / end["a_y"] * v["g"])
    assert 4.0 < gradient < 5.5


@pytest.mark.parametrize("steer", [0.3, 0.8])
def test_the_steady_load_transfer_per_axle_is_the_elastic_plus_the_geometric_part(model, steer):
    """(F_z,right - F_z,left) / 2 of each axle = K_phi,i phi / t_i + m_s,i a_y h_rc,i / t_i
    + m_u,i a_y h_u / t_i (the roll angle the model's; a_y = u r), to 1 %; the loads of an axle sum
    to its static load less the longitudinal transfer (axle_load: the body's x-axis sees -r w of the
    turn's centripetal acceleration at a sideslip), and the front, stiffer in roll, takes more."""
    end, v = steady(model, sw_step=steer)
    front, rear = roll_stiffness(v)
    phi, a_y, L = end["roll_angle"], end["a_y"], v["L"]
    axles = {"f": (front, v["t_f"], v["b"] / L, v["h_rc_f"]), "r": (rear, v["t_r"], v["a"] / L, v["h_rc_r"])}
    transfers = {}
    for axle, (stiffness, track, share, h_rc) in axles.items():
        expected = (stiffness * phi + v["m_s"] * share * a_y * h_rc + v["m_u"] * share * a_y * v["h_u"]) / track
        left, right = end[f"load_{axle}l"], end[f"load_{axle}r"]
        transfers[axle] = (right - left) / 2
        assert transfers[axle] == pytest.approx(expected, rel=1e-2)
        assert left + right == pytest.approx(axle_load(v, end, axle), rel=1e-6)
    assert transfers["f"] / v["m"] / (v["b"] / L) > transfers["r"] / v["m"] / (v["a"] / L)


def axle_load(v, end, axle):
    """An axle's load from the whole car's statics about the other axle's contact line: the static
    m g (b or a) / L, less (m a_x h_cg + m_s g h_p theta) / L on the front (more on the rear), a_x
    the CoG's acceleration along the body's x, theta the pitch (nose up > 0), h_p the sprung CoG over
    the pitch axis (its weight moves back by h_p theta)."""
    L = v["L"]
    shift = (v["m"] * end["longitudinal_acceleration"] * v["h_cg"] + v["m_s"] * v["g"] * v["h_p"] * end["pitch_angle"]) / L
    return v["m"] * v["g"] * v["b"] / L - shift if axle == "f" else v["m"] * v["g"] * v["a"] / L + shift


def roll_mode(linear):
    """The oscillating mode the roll inertia takes most part in (with the tyres off, D = 0, the free
    directions make a multiple eigenvalue at 0 whose eigenvectors LAPACK may mix with the roll's)."""
    oscillating = [mode for mode in modes(linear) if mode.damping_ratio < 1]
    return max(oscillating, key=lambda mode: dict(mode.participation).get("roll_inertia.p", 0.0))


def test_the_roll_mode_about_a_held_roll_axis_is_the_textbooks(model):
    """The roll axis held (the tyres off, D = 0, and the base immovable, m_u = 1e9 kg with the sprung
    CoG's height kept): omega = sqrt((K_phi - m_s g h_s) / I_x), I_x = I_xs + m_s h_s^2 about the roll
    axis, and zeta = C_phi / (2 sqrt((K_phi - m_s g h_s) I_x)), C_phi = c MR^2 t^2 / 2, to 1e-3."""
    kept = model.parameter_values()["h_cs"]
    params = {"D": 0.0, "m_u": 1e9, "h_cs": kept}
    v = model.parameter_values(params)
    front, rear = roll_stiffness(v)
    h_s = kept - (v["h_rc_f"] * v["b"] + v["h_rc_r"] * v["a"]) / v["L"]
    net = front + rear - v["m_s"] * v["g"] * h_s
    inertia = v["I_xs"] + v["m_s"] * h_s ** 2
    damping = v["c_f"] * v["MR_f"] ** 2 * v["t_f"] ** 2 / 2 + v["c_r"] * v["MR_r"] ** 2 * v["t_r"] ** 2 / 2
    mode = roll_mode(model.linearize(params=params))
    assert mode.frequency_hz == pytest.approx(math.sqrt(net / inertia) / (2 * math.pi), rel=1e-3)
    assert mode.damping_ratio == pytest.approx(damping / (2 * math.sqrt(net * inertia)), rel=1e-3)
    assert 1.3 < mode.frequency_hz < 1.8 and 0.2 < mode.damping_ratio < 0.4


def test_on_ice_the_body_rolls_about_the_whole_cars_centre_of_gravity(model):
    """No tyre force (D = 0), the base free: the sprung mass and the base swing about their common
    CoG, I = I_x - (m_s h_s)^2 / m, linearised in a steady turn's state (at=, t=): to 1e-6."""
    turn = model.simulate(3.0, method="rk4", dt=1e-3, output_dt=0.5, params={"sw_step": 0.3})
    at = {name: float(turn[name][-1]) for name in model.equations().state_names}
    v = model.parameter_values({"D": 0.0})
    front, rear = roll_stiffness(v)
    h_s = sprung_height(v)
    net = front + rear - v["m_s"] * v["g"] * h_s
    inertia = v["I_xs"] + v["m_s"] * h_s ** 2 - (v["m_s"] * h_s) ** 2 / v["m"]
    mode = roll_mode(model.linearize(params={"D": 0.0}, at=at, t=3.0))
    assert mode.frequency_hz == pytest.approx(math.sqrt(net / inertia) / (2 * math.pi), rel=1e-6)
    damping = v["c_f"] * v["MR_f"] ** 2 * v["t_f"] ** 2 / 2 + v["c_r"] * v["MR_r"] ** 2 * v["t_r"] ** 2 / 2
    assert mode.damping_ratio == pytest.approx(damping / (2 * math.sqrt(net * inertia)), rel=1e-6)


def test_the_steering_ratio_at_low_speed_with_a_stiff_column(model):
    """5 m/s, the column 1e4 N m/rad (compliance steer 1e-4 of the angle): the road wheels turn by
    the steering-wheel angle / 16 to 1e-3."""
    end, v = steady(model, u_ref=5.0, k_col=1e4, sw_step=0.4)
    assert v["i_s"] == 16
    assert end["delta"] == pytest.approx(end["delta_sw"] / 16, rel=1e-3)


def test_the_column_yields_to_the_trails_moment(model):
    """At 20 m/s and 3 m/s^2 with the column's 60 N m/rad, the road wheels lose
    t_m F_yf / (k_col i_s^2) of delta_sw / i_s (F_yf the front tyres' lateral forces in their own
    axes), about 15 %, to 1e-6."""
    end, v = steady(model, sw_step=0.5)
    front_force = -(end["deflection_fl.e"] + end["deflection_fr.e"])
    expected = end["delta_sw"] / v["i_s"] - v["t_m"] * front_force / (v["k_col"] * v["i_s"] ** 2)
    assert end["delta"] == pytest.approx(expected, rel=1e-6)
    assert 0.1 < 1 - end["delta"] / (end["delta_sw"] / v["i_s"]) < 0.2


def linear_understeer(v):
    """K_us [rad per m/s^2] of the linear steady state: tyres (each axle's cornering stiffness
    2 B C D F_z at the static load), compliance steer, and camber in roll (the lean of each wheel
    kappa phi, kappa = -(1 + s t / 2), s the table's camber gain at zero travel) through the
    camber slip shift c_gamma."""
    L, m = v["L"], v["m"]
    C_f = 2 * v["B_f"] * v["C"] * v["D"] * m * v["g"] * v["b"] / L / 2
    C_r = 2 * v["B_r"] * v["C"] * v["D"] * m * v["g"] * v["a"] / L / 2
    front, rear = roll_stiffness(v)
    h_s = sprung_height(v)
    rho = v["m_s"] * h_s / (front + rear - v["m_s"] * v["g"] * h_s)
    kappa_f = -(1 - 0.05 * DEG_PER_MM * v["t_f"] / 2)            # -0.5 deg per 10 mm of bump
    kappa_r = -(1 - 0.035 * DEG_PER_MM * v["t_r"] / 2)           # -0.35 deg per 10 mm
    parts = {"tyres": m * v["b"] / (L * C_f) - m * v["a"] / (L * C_r),
             "compliance": v["t_m"] * m * v["b"] / (L * v["k_col"] * v["i_s"] ** 2),
             "camber": v["c_gamma"] * rho * (kappa_r - kappa_f)}
    return sum(parts.values()), parts, (C_f, C_r)


def measured_understeer(end, v):
    """(delta_sw / i_s - L / R) / a_y with 1 / R = r / u, a_y = u r."""
    return (end["delta_sw"] / v["i_s"] - v["L"] * end["yaw_rate"] / end["speed"]) / end["a_y"]


@pytest.mark.parametrize("steer", [0.05, 0.1])
def test_the_understeer_gradient_at_low_lateral_acceleration_is_the_linear_formulas(model, steer):
    """At 0.3 and 0.6 m/s^2 the understeer gradient is the linear formula's to 1e-2 (the load
    transfer enters only at second order there); compliance steer and camber are each more than
    5 % of it, so each is checked."""
    end, v = steady(model, sw_step=steer)
    expected, parts, _ = linear_understeer(v)
    assert measured_understeer(end, v) == pytest.approx(expected, rel=1e-2)
    assert parts["compliance"] > 0.05 * expected and -parts["camber"] > 0.05 * expected
    assert end["a_y"] < 0.7


def axle_cornering_stiffness(v, end, axle, p_dz):
    """An axle's cornering stiffness at a run's loads: its two tyres' B C D F_z (1 + p_dz (F_z - F_z0) / F_z0)."""
    B = v["B_f"] if axle == "f" else v["B_r"]
    nominal = v["m"] * v["g"] * (v["b"] if axle == "f" else v["a"]) / v["L"] / 2
    return sum(B * v["C"] * v["D"] * load * (1 + p_dz * (load - nominal) / nominal)
               for load in (end[f"load_{axle}l"], end[f"load_{axle}r"]))


def test_the_load_transfers_part_of_the_understeer_at_3_m_s2(model):
    """At 3.15 m/s^2 the understeer gradient exceeds the same car's without load sensitivity
    (p_dz = 0, at the same a_y) by the load transfer's second-order term
    (m / L)(b (1/C_f' - 1/C_f'') - a (1/C_r' - 1/C_r'')), C_i' the axle's two tyres of stiffness
    B C D F_z (1 + p_dz (F_z - F_z0) / F_z0) at the run's loads (F_z0 +- dF plus the small
    longitudinal shift of a turn at a sideslip), C_i'' the same at p_dz = 0, to 10 %."""
    end, v = steady(model, sw_step=0.5)
    insensitive, _ = steady(model, sw_step=0.5, p_dz=0.0)
    matched, _ = steady(model, sw_step=0.5 * end["a_y"] / insensitive["a_y"], p_dz=0.0)
    assert matched["a_y"] == pytest.approx(end["a_y"], rel=1e-3)
    front, rear = (axle_cornering_stiffness(v, end, axle, v["p_dz"]) for axle in "fr")
    front_matched, rear_matched = (axle_cornering_stiffness(v, matched, axle, 0.0) for axle in "fr")
    expected = v["m"] / v["L"] * (v["b"] * (1 / front - 1 / front_matched) - v["a"] * (1 / rear - 1 / rear_matched))
    assert expected > 0
    assert measured_understeer(end, v) - measured_understeer(matched, v) == pytest.approx(expected, rel=0.1)


def test_a_step_steer_overshoots_in_roll_and_yaw_and_the_power_balances(model):
    """The steering wheel turns by 0.5 rad over 0.15 s at 20 m/s: the roll angle and the yaw rate
    overshoot their steady values (by more than 2 % and 4 %) and settle (to 2e-4 over the last
    second: the speed's PI loop, pole -0.44 1/s, still takes up the turn's drag there); the outer wheels load and the inner unload; the one-port powers sum to zero within
    1e-9 of the largest."""
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.005)
    t = np.asarray(result.t)
    roll, yaw = np.asarray(result["roll_angle"]), np.asarray(result["yaw_rate"])
    last = t >= 5.0
    for signal, margin in ((roll, 1.02), (yaw, 1.04)):
        final = signal[-1]
        assert signal.max() > margin * final > 0
        assert np.ptp(signal[last]) < 2e-4 * final
    peak = int(np.argmax(roll))
    assert 0.6 < t[peak] < 1.5
    assert result["load_fr"][-1] > result["load_fl"][-1] and result["load_rr"][-1] > result["load_rl"][-1]
    scale = max(float(np.max(np.abs(result[name]))) for name in result.columns() if name.endswith(".power"))
    assert np.max(np.abs(result.power_balance())) < 1e-9 * scale


def test_roll_steer_from_the_toe_tables_adds_its_understeer(model):
    """Toe over travel: front toe-out in bump 0.1 deg per 10 mm, rear toe-in 0.05 deg per 10 mm (the
    tables toe_f, toe_r: toe-in [deg] over travel [m]). In roll both wheels of an axle steer eps phi,
    eps = s t / 2, with the front's the wrong way for the turn and the rear's into it: both add
    understeer, -(eps_f - eps_r) rho. Measured at 0.6 m/s^2 against the linear formula with it (1e-2)
    and as the difference to the car without (2e-2)."""
    tables = {"toe_f": Table.of("toe_f", (-0.08, 0.08), (0.8, -0.8)),
              "toe_r": Table.of("toe_r", (-0.08, 0.08), (-0.4, 0.4))}
    end, v = steady(model, tables=tables, sw_step=0.1)
    plain, _ = steady(model, sw_step=0.1)
    eps_f = -0.01 * DEG_PER_MM * v["t_f"] / 2
    eps_r = 0.005 * DEG_PER_MM * v["t_r"] / 2
    front, rear = roll_stiffness(v)
    h_s = sprung_height(v)
    rho = v["m_s"] * h_s / (front + rear - v["m_s"] * v["g"] * h_s)
    roll_steer = -(eps_f - eps_r) * rho
    expected, _, _ = linear_understeer(v)
    assert roll_steer > 0.2 * expected
    assert measured_understeer(end, v) == pytest.approx(expected + roll_steer, rel=1e-2)
    assert measured_understeer(end, v) - measured_understeer(plain, v) == pytest.approx(roll_steer, rel=2e-2)
    assert end["a_y"] < 0.7
