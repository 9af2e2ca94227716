"""The hatch-turbo on the handling car's chassis (--vehicle hatch-turbo-handling, src/powerbond/vehicles/hatch_turbo_handling.yaml; issue 19's
integration; docs/hatch-turbo-handling.md): the hatch-turbo's powertrain from the part library
driving two combined-slip front tyres on the handling car's u, v, r chassis with the sprung mass's
roll, heave and pitch.

* launched straight (steering wheel held at 0) the car stays straight: lateral velocity, yaw rate
  and roll stay 0 (to 1e-9: the left and right halves are the same expressions, so they stay equal);
* its 0-100 km/h time is within 5 % of the longitudinal hatch-turbo's (the same powertrain, mass,
  drag, weight split and CoG height; they may differ by the tyres' normal loads: the hatch's follow
  its body's pitch on struts, this car's its sprung mass's pitch about a pitch centre; and by the
  tyre: tyre_combined against tyre_magic, the same longitudinal curve at zero lateral slip);
* at a steady acceleration the front axle carries the whole car's statics,
  m g b / L - (h_cg F_ground + m_s g h_p theta) / L, F_ground = m a_x + F_drag, the nose up (squat);
* the bond graph's power balance closes (< 1e-9 of the largest element power) and the vehicle
  energy ledger closes (the engine is the library's: fuel energy against every element's ∫ P dt);
* the steady-state circle option settles to a steady turn with a_y = u r and the roll gradient
  phi = m_s a_y h_s / (K_phi,f + K_phi,r - m_s g h_s) of the handling car."""


import numpy as np
import pytest

import powerbond
from powerbond.vehicles.ledger import ledger
from powerbond.vehicles.run import vehicle_path
from powerbond.vehicles.slots import load_vehicle

EXAMPLE = vehicle_path("hatch-turbo-handling")   # src/powerbond/vehicles/hatch_turbo_handling.yaml
DT, T_END = 1.25e-3, 14.0       # seed 002's step; past 100 km/h (about 10.8 s)


def zero_to_100(result) -> float:
    t, v = np.asarray(result["t"]), np.asarray(result["vehicle_speed"])
    i = int(np.flatnonzero(v >= 100 / 3.6)[0])
    return float(np.interp(100 / 3.6, v[i - 1:i + 1], t[i - 1:i + 1]))


@pytest.fixture(scope="module")
def model():
    return powerbond.load(EXAMPLE)


@pytest.fixture(scope="module")
def launch(model):
    return model.simulate(T_END, method="rk4", dt=DT, output_dt=DT, activity="energy")   # every step: the ledger's
    # stored energy of the tyres' nonlinear Cs is a sum over the samples (1.7e-4 at 0.01 s, 3e-6 at every step)


def test_it_launches_straight(launch):
    assert launch.success
    for name in ("lateral_speed", "cg_lateral_speed", "yaw_rate", "roll_angle", "roll_rate", "delta"):
        assert np.abs(np.asarray(launch[name])).max() < 1e-9, name
    assert np.asarray(launch["vehicle_speed"])[-1] * 3.6 > 110
    assert np.count_nonzero(np.diff(np.asarray(launch["gear"]))) >= 2     # through 1st and 2nd at 6900 rpm


def test_zero_to_100_within_5_percent_of_the_longitudinal_hatch(launch):
    hatch = load_vehicle(vehicle_path("hatch-turbo"))
    reference = hatch.simulate(T_END, method="rk4", dt=DT, output_dt=0.01)
    assert zero_to_100(launch) == pytest.approx(zero_to_100(reference), rel=0.05)


def test_the_front_axle_unloads_by_the_whole_cars_statics_in_second_gear(model, launch):
    """From 6.5 s to 11 s in second gear (the pitch settled since the 1-2 shift), each row's front
    axle load against m g b / L - (h_cg F_ground + m_s g h_p theta) / L: to 1e-3; about 1000 N off
    the front and the nose 0.7-0.8 deg up."""
    p = model.parameter_values()
    t = np.asarray(launch["t"])
    rows = (t >= 6.5) & (t <= 11.0) & (np.asarray(launch["gear"]) == 2)
    theta = np.asarray(launch["pitch_angle"])[rows]
    statics = (p["m"] * p["g"] * p["b"] - p["h_cg"] * np.asarray(launch["ground_force"])[rows]
               - p["m_s"] * p["g"] * p["h_p"] * theta) / p["L"]
    front = np.asarray(launch["front_load"])[rows]
    assert rows.sum() > 3000
    assert np.max(np.abs(front / statics - 1)) < 1e-3
    assert 800 < p["m"] * p["g"] * p["b"] / p["L"] - front.mean() < 1200
    assert 0.6 < np.degrees(theta.min()) < np.degrees(theta.max()) < 0.9


def test_power_balance_and_energy_ledger_close(model, launch):
    largest = max(np.abs(np.asarray(launch[f"{name}.power"])).max() for name in launch.element_names)
    assert largest > 1e5                                        # the engine at full power
    assert np.abs(launch.power_balance()).max() < 1e-9 * largest
    book = ledger(model, launch)
    assert book.fuel_energy > 1e6
    assert abs(book.closure) < 2e-5


def test_steady_state_circle(model):
    result = model.simulate(12.0, method="rk4", dt=DT, output_dt=0.05, params={"steer_mode": 1})
    t = np.asarray(result["t"])
    late = t >= 10.0
    u, r = np.asarray(result["speed"])[late], np.asarray(result["yaw_rate"])[late]
    a_y, phi = np.asarray(result["lateral_acceleration"])[late], np.asarray(result["roll_angle"])[late]
    assert u.mean() == pytest.approx(model.parameter_values()["u_circle"], rel=0.05)
    assert np.ptp(r) < 1e-3 * abs(r.mean()) and abs(r.mean()) > 0.05          # a steady turn
    assert a_y.mean() == pytest.approx((u * r).mean(), rel=1e-3)                 # steady: v' = 0
    p = model.parameter_values()
    gradient = p["m_s"] * p["h_s"] / (p["K_phi_f"] + p["K_phi_r"] - p["m_s"] * p["g"] * p["h_s"])
    assert abs(phi.mean()) == pytest.approx(gradient * abs(a_y.mean()), rel=0.03)


def test_built_in_from_the_command_line():
    """`--vehicle hatch-turbo-handling` runs its own launch driver and reports 0-100 km/h (its export
    as a driving simulator's vehicle: tests/test_simulator_vehicle.py)."""
    from click.testing import CliRunner

    from powerbond.cli import main

    run = CliRunner().invoke(main, ["vehicle", "simulate", "--vehicle", "hatch-turbo-handling"])
    assert run.exit_code == 0, run.output
    assert "hatch-turbo-handling over its own driver" in run.output and "100 km/h at t =" in run.output


def test_the_ledger_reads_nonlinear_springs_from_the_rows_and_says_so():
    """The tyres' deflection springs have no closed-form energy: the ledger sums ∫ e dq over the
    output rows (Ledger.sampled names them). On the circle, rows every 1 s (across the turn-in) read
    the closure as 1.4e-3 and the warning says to take a finer --output-dt; a row at every step reads
    it within 1e-5."""
    from powerbond.errors import PowerbondWarning
    from powerbond.vehicles.run import simulate_vehicle

    with pytest.warns(PowerbondWarning, match="read from the output rows, so a finer --output-dt"):
        model, coarse, summary = simulate_vehicle("hatch-turbo-handling", params={"steer_mode": 1}, output_dt=1.0)
    book = ledger(model, coarse)
    assert {"deflection_rl", "deflection_rr", "tyre_fl.deflection_x"} <= set(book.sampled)
    assert "mass_u" not in book.sampled and "spring_fl" not in book.sampled     # linear: ½ p²/m, ½ k q²
    assert abs(summary.energy_closure) > 1e-3
    _, _, fine = simulate_vehicle("hatch-turbo-handling", params={"steer_mode": 1}, output_dt=DT)
    assert abs(fine.energy_closure) < 1e-5


def test_roll_steer_from_the_toe_tables_adds_the_bicycle_models_understeer(model):
    """The handling car's toe tables on the hatch (front toe-out in bump 0.1 deg per 10 mm, rear toe-in
    0.05 deg per 10 mm): in roll both wheels of an axle steer eps phi, eps = s t / 2, and the circle's
    understeer (delta - L r / u) / a_y grows by -(eps_f - eps_r) phi / a_y, phi / a_y the run's own roll
    gradient (the bicycle model with steered axles): 0.796 -> 1.706 deg/g, the formula 0.910 deg/g (1e-2)."""
    from powerbond.graph import Table

    tables = {"toe_f": Table.of("toe_f", (-0.08, 0.08), (0.8, -0.8)),
              "toe_r": Table.of("toe_r", (-0.08, 0.08), (-0.4, 0.4))}
    p = model.parameter_values({"steer_mode": 1})

    def understeer(tables=None):
        result = model.simulate(12.0, method="rk4", dt=DT, output_dt=0.05, params={"steer_mode": 1}, tables=tables)
        late = np.asarray(result["t"]) >= 10.0
        u, r = np.asarray(result["speed"])[late].mean(), np.asarray(result["yaw_rate"])[late].mean()
        delta, phi = np.asarray(result["delta"])[late].mean(), np.asarray(result["roll_angle"])[late].mean()
        return (delta - p["L"] * r / u) / (u * r), phi / (u * r)

    plain, _ = understeer()
    toed, gradient = understeer(tables)
    deg_per_m = np.pi / 180 / 1e-3
    eps_f, eps_r = -0.01 * deg_per_m * p["t_f"] / 2, 0.005 * deg_per_m * p["t_r"] / 2
    roll_steer = -(eps_f - eps_r) * gradient
    assert roll_steer > 0.2 * plain > 0
    assert toed - plain == pytest.approx(roll_steer, rel=1e-2)


def test_track_change_on_the_circle_rolls_less_and_the_whole_cars_moment_still_holds(model):
    """The handling car's track change on the hatch (front roll centre 8 cm higher: a constant slope
    s = 2 dh / t_f of the table track_f): over 10-12 s of the circle the roll angle is
    (m_s a_y h_s - dh F_yf) / (K_phi - m_s g h_s) to 1e-2 (a_y = u r), about 11 % less than without,
    the body is jacked up, and sum (F_z,right - F_z,left) t / 2 = m a_y h_cg + m_s g h_s phi to 1e-5
    with the track change and without."""
    from powerbond.graph import Table

    p = model.parameter_values({"steer_mode": 1})
    raised = 0.08
    slope = 2 * raised / p["t_f"]
    ends = []
    for tables in (None, {"track_f": Table.of("track_f", (-0.08, 0.08), (-0.08 * slope, 0.08 * slope))}):
        result = model.simulate(12.0, method="rk4", dt=DT, output_dt=0.05, params={"steer_mode": 1}, tables=tables)
        late = np.asarray(result["t"]) >= 10.0
        end = {name: np.asarray(result[name])[late].mean() for name in
               ("roll_angle", "heave_position", "lateral_acceleration", "speed", "yaw_rate", "front_lateral_force",
                "load_fl", "load_fr", "load_rl", "load_rr")}
        moment = ((end["load_fr"] - end["load_fl"]) * p["t_f"] + (end["load_rr"] - end["load_rl"]) * p["t_r"]) / 2
        statics = p["m"] * end["lateral_acceleration"] * p["h_cg"] + p["m_s"] * p["g"] * p["h_s"] * end["roll_angle"]
        assert moment == pytest.approx(statics, rel=1e-5)
        ends.append(end)
    plain, changed = ends
    net = p["K_phi_f"] + p["K_phi_r"] - p["m_s"] * p["g"] * p["h_s"]
    a_y = changed["speed"] * changed["yaw_rate"]
    expected = (p["m_s"] * a_y * p["h_s"] - raised * changed["front_lateral_force"]) / net
    assert changed["roll_angle"] == pytest.approx(expected, rel=1e-2)
    assert 0.85 < changed["roll_angle"] / plain["roll_angle"] < 0.95
    assert changed["heave_position"] > 2e-4 > abs(plain["heave_position"])
