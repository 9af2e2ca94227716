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
from powerbond.vehicles.simulator import INPUTS, OUTPUTS, simulator_vehicle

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


def test_export_fmu_by_name_runs_in_fmpy_as_the_stepper(tmp_path, sedan):
    fmpy = pytest.importorskip("fmpy")
    from fmpy.validation import validate_fmu

    out = tmp_path / "sedan.fmu"
    outcome = CliRunner().invoke(main, ["export", "fmu", "sedan", "--out", str(out), "--dt", str(DT),
                                        "--method", "rk4", "--substeps", str(SUBSTEPS)])
    assert outcome.exit_code == 0, outcome.output
    assert validate_fmu(str(out)) == []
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
