"""The vehicle as a driving simulator drives it (vehicles/simulator.py; seed 002, issue 18): pedals,
lever and road grade in, checked against the car's own physics and exported as an FMU that fmpy runs."""

import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from powerbond.cli import main
from powerbond.codegen.compile import find_compiler
from powerbond.vehicles.run import vehicle_path
from powerbond.vehicles.simulator import HANDLING_OUTPUTS, INPUTS, OUTPUTS, STEERING, STEERING_LAG, simulator_vehicle

pytestmark = pytest.mark.skipif(find_compiler() is None, reason="no C compiler")

CAMRY = Path(__file__).resolve().parent.parent / "examples" / "specs" / "camry_2018.yaml"
DT, SUBSTEPS = 1.25e-3, 2  # seed 002: 800 Hz under a 400 Hz host


@pytest.fixture(scope="module")
def sedan():
    return simulator_vehicle(vehicle_path("sedan"))


def drive(model, pedal, steps, **held):
    stepper = model.stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    rows = [stepper.step({"throttle_pedal": pedal(k), **held}) for k in range(steps)]
    return stepper, rows


def test_inputs_are_the_pedals_the_lever_and_the_grade(sedan):
    stepper = sedan.stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    assert stepper.input_names == tuple(INPUTS)
    assert set(OUTPUTS) | {"vehicle_speed", "engine_speed", "gear", "fuel_rate"} <= set(stepper.output_names)
    spec = simulator_vehicle(CAMRY).stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    assert set(spec.input_names) == set(INPUTS) | {"engine_key"}


def test_acceleration_is_the_slope_of_the_speed(sedan):
    """The output dp/dt / m_eq against the central difference of the integrated speed."""
    _, rows = drive(sedan, lambda k: 0.0 if k < 100 else 0.5, 1200)
    speed = np.array([row["vehicle_speed"] for row in rows])
    acceleration = np.array([row["acceleration"] for row in rows])
    host = DT * SUBSTEPS
    slope = (speed[2:] - speed[:-2]) / (2 * host)
    assert speed[-1] > 5.0 and np.max(acceleration) > 1.0        # the car pulled away
    assert np.max(np.abs(slope - acceleration[1:-1])[200:]) < 0.02 * np.max(np.abs(acceleration))


def test_a_grade_pulls_back_by_m_g_sin_over_the_equivalent_mass(sedan):
    """Two runs equal up to a host step, then 5 % uphill in one: the acceleration drops by
    m g sin(atan(0.05)) / m_eq at once (the drivetrain has not answered yet)."""
    values = sedan.parameter_values()
    m, m_eq = values["body.m"], values["body.m_eq"]
    results = []
    for grade in (0.0, 0.05):
        stepper, _ = drive(sedan, lambda k: 0.3, 400)
        results.append(stepper.step({"throttle_pedal": 0.3, "grade": grade})["acceleration"])
    expected = m * 9.81 * math.sin(math.atan(0.05)) / m_eq
    assert results[0] - results[1] == pytest.approx(expected, rel=0.02)


def test_the_brake_holds_the_car_on_a_hill(sedan):
    """Full brake on a 10 % grade: the wheels stand (the brakes stuck); the body creeps only at the
    tyre's slip speed that carries the grade force (a slip law has no static friction), < 2 mm/s."""
    stepper, rows = drive(sedan, lambda k: 0.0, 800, brake_pedal=1.0, grade=0.1)
    assert max(abs(rows[-1]["wheel_left_speed"]), abs(rows[-1]["wheel_right_speed"])) < 1e-9
    assert abs(rows[-1]["vehicle_speed"]) < 2e-3


def exported(tmp_path, vehicle: str):
    """``powerbond export fmu VEHICLE`` at this module's step; it exits 0 and fmpy finds no problem in it."""
    from fmpy.validation import validate_fmu

    out = tmp_path / f"{vehicle}.fmu"
    outcome = CliRunner().invoke(main, ["export", "fmu", vehicle, "--out", str(out), "--dt", str(DT),
                                        "--method", "rk4", "--substeps", str(SUBSTEPS)])
    assert outcome.exit_code == 0, outcome.output
    assert validate_fmu(str(out)) == []
    return out


def test_export_fmu_by_name_runs_in_fmpy_as_the_stepper(tmp_path, sedan):
    fmpy = pytest.importorskip("fmpy")
    out = exported(tmp_path, "sedan")
    host, n = DT * SUBSTEPS, 800
    rows = []
    for k in range(n + 1):   # a row at every communication point: fmpy's interpolation returns them exactly
        t = k * host
        rows += [(t, 0.0), (t, 0.5)] if k == 100 else [(t, 0.0 if k < 100 else 0.5)]
    signal = np.array(rows, dtype=[("time", float), ("throttle_pedal", float)])
    result = fmpy.simulate_fmu(str(out), stop_time=n * host, step_size=host, input=signal,
                               output=["vehicle_speed", "engine_speed"])
    _, native = drive(sedan, lambda k: 0.0 if k < 100 else 0.5, n)
    assert result["vehicle_speed"][-1] == pytest.approx(native[-1]["vehicle_speed"], rel=1e-9)
    assert result["engine_speed"][-1] == pytest.approx(native[-1]["engine_speed"], rel=1e-9)
    assert native[-1]["vehicle_speed"] > 3.0


def test_a_reduced_vehicle_has_no_slots_to_drive(tmp_path):
    outcome = CliRunner().invoke(main, ["export", "fmu", "sedan-proper", "--out", str(tmp_path / "p.fmu")])
    assert outcome.exit_code == 2 and "slots" in outcome.output and "Traceback" not in outcome.output


@pytest.fixture(scope="module")
def handling():
    return simulator_vehicle(vehicle_path("hatch-turbo-handling"))


def test_the_handling_chassis_takes_the_steering_wheel_as_an_input(handling):
    stepper = handling.stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    assert stepper.input_names == (*INPUTS, *STEERING)
    assert set(HANDLING_OUTPUTS) | {"yaw_rate", "lateral_acceleration"} <= set(stepper.output_names)


def test_the_steering_wheel_follows_its_input_as_a_first_order_servo(handling):
    """The car held by its brakes, clutch open: a step of the steering input to 0.2 rad; the
    steering wheel's angle is 0.2 (1 − e^(−t/τ_sw)) (the servo's closed form; RK4 to 1e-6)."""
    stepper = handling.stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    held = {"brake_pedal": 1.0, "clutch_pedal": 0.0}
    for _ in range(10):
        stepper.step(held)
    angles = []
    for _ in range(40):
        stepper.step({**held, "steering_wheel_angle": 0.2})
        angles.append(stepper.state["delta_sw"])
    host = DT * SUBSTEPS
    expected = 0.2 * (1 - np.exp(-host * np.arange(1, 41) / STEERING_LAG))
    assert np.max(np.abs(np.array(angles) - expected)) < 1e-6


def launched(model, steps, steering, grade=0.0):
    """The manual hatch launched by a host: clutch in over 1 s from 0.5 s at 0.35 throttle, then a
    P throttle holding 14 m/s in first gear; ``steering(t)`` the wheel's angle."""
    stepper = model.stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    host, row = DT * SUBSTEPS, {"vehicle_speed": 0.0}
    for k in range(steps):
        t = k * host
        throttle = 0.35 if t < 3.0 else float(np.clip(0.5 * (14.0 - row["vehicle_speed"]), 0.0, 1.0))
        row = stepper.step({"throttle_pedal": throttle, "clutch_pedal": float(np.clip((t - 0.5) / 1.0, 0, 1)),
                            "steering_wheel_angle": steering(t), "grade": grade if t >= 6.0 else 0.0})
    return stepper, row


def test_steered_by_the_host_the_car_settles_to_the_handling_cars_steady_turn(handling):
    """0.5 rad of steering from 4 s (ramped over 0.5 s): at 12 s a steady turn with a_y = u r
    (v' = 0) and the handling car's roll gradient φ = m_s a_y h_s / (K_φf + K_φr − m_s g h_s)."""
    host = DT * SUBSTEPS
    stepper, row = launched(handling, int(11.0 / host), lambda t: 0.5 * float(np.clip((t - 4.0) / 0.5, 0, 1)))
    rows, phi = [], []
    for _ in range(int(1.0 / host)):
        throttle = float(np.clip(0.5 * (14.0 - row["vehicle_speed"]), 0.0, 1.0))
        row = stepper.step({"throttle_pedal": throttle, "steering_wheel_angle": 0.5})
        rows.append(row)
        phi.append(stepper.state["roll_angle"])
    u = np.array([row["vehicle_speed"] for row in rows])
    r = np.array([row["yaw_rate"] for row in rows])
    a_y = np.array([row["lateral_acceleration"] for row in rows])
    phi = np.array(phi)
    assert r.mean() > 0.05 and np.ptp(r) < 0.02 * r.mean()                     # turning left, steadily
    assert a_y.mean() == pytest.approx((u * r).mean(), rel=0.01)
    p = handling.parameter_values()
    gradient = p["m_s"] * p["h_s"] / (p["K_phi_f"] + p["K_phi_r"] - p["m_s"] * p["g"] * p["h_s"])
    assert abs(phi.mean()) == pytest.approx(gradient * abs(a_y.mean()), rel=0.03)


def test_a_grade_pulls_the_handling_chassis_back_by_m_g_sin_over_its_mass(handling):
    values = handling.parameter_values()
    host = DT * SUBSTEPS
    results = []
    for grade in (0.0, 0.05):
        stepper, _ = launched(handling, int(6.0 / host), lambda t: 0.0)
        held = {"throttle_pedal": 0.3, "clutch_pedal": 1.0}
        results.append(stepper.step({**held, "grade": grade})["acceleration"])
    expected = values["m"] * values["g"] * math.sin(math.atan(0.05)) / values["m_eq"]
    assert results[0] - results[1] == pytest.approx(expected, rel=0.02)


def test_export_fmu_of_the_handling_hatch_steers_in_fmpy_as_the_stepper(tmp_path, handling):
    fmpy = pytest.importorskip("fmpy")
    out = exported(tmp_path, "hatch-turbo-handling")
    host, n = DT * SUBSTEPS, 400
    rows = [(k * host, 0.0 if k < 100 else 0.3) for k in range(n + 1)]
    rows.insert(100, (100 * host, 0.0))   # the step at k = 100: the old value, then the new
    signal = np.array([(t, 0.0, 1.0, a) for t, a in rows],
                      dtype=[("time", float), ("clutch_pedal", float), ("brake_pedal", float),
                             ("steering_wheel_angle", float)])
    result = fmpy.simulate_fmu(str(out), stop_time=n * host, step_size=host, input=signal, output=["delta"])
    stepper = handling.stepper(dt=DT, method="rk4", substeps=SUBSTEPS)
    for k in range(n):
        row = stepper.step({"clutch_pedal": 0.0, "brake_pedal": 1.0, "steering_wheel_angle": 0.0 if k < 100 else 0.3})
    assert result["delta"][-1] == pytest.approx(row["delta"], rel=1e-9)
    assert row["delta"] > 0.01
