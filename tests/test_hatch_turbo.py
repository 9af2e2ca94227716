"""hatch-turbo, seed 002's launch test (issue 19's first part): idling until 2 s, then the clutch
in at full throttle and up through the gears. Checked against the seed's stated test and the
engine's own numbers: the car stands while idling with no boost, the boost builds after the launch
to the full-pedal target (turbo lag: not at once), upshifts at the 6900 rpm the driver is set to,
200 km/h reached, and the energy ledger closes."""

import numpy as np
import pytest

from powerbond.vehicles.run import simulate_vehicle

RPM = np.pi / 30


@pytest.fixture(scope="module")
def launch():
    return simulate_vehicle("hatch-turbo")


@pytest.mark.slow
def test_the_launch_idles_builds_boost_and_reaches_200_kmh(launch):
    _, result, summary = launch
    t = np.asarray(result["t"])
    speed, engine = np.asarray(result["vehicle_speed"]), np.asarray(result["engine_speed"])
    boost = np.asarray(result["boost_pressure"])
    idling = (t > 1.0) & (t < 2.0)
    assert np.abs(speed[idling]).max() < 0.05
    assert engine[idling] == pytest.approx(83.8, rel=0.03)           # settling on its idle controller
    assert boost[idling].max() < 1.03 * 101325
    just_after = np.interp(2.3, t, boost)
    assert just_after < 1.2 * 101325                                # the turbocharger is still spinning up
    assert boost[(t > 4.0) & (t < 5.0)].max() > 1.45e5             # the full-pedal target, 149 kPa
    assert engine.max() < 7100 * RPM and summary.shifts >= 3        # shifts up at 6900 rpm
    assert summary.top_speed_mps * 3.6 > 200                         # seed 002: "up to a speed of 200 km/h"
    assert abs(summary.energy_closure) < 1e-3


@pytest.mark.slow
def test_hatch_turbo_as_a_simulators_fmu_runs_in_fmpy_as_its_stepper(tmp_path):
    """`powerbond export fmu hatch-turbo` (the simulator's pedals and lever in; euler-si at seed 002's
    1.25 ms): fmpy finds no problem; a full-pedal pull in first gear from 1 s gives the stepper's
    speed and boost to 1e-9, and the boost has built past 1.3 bar by 4 s."""
    fmpy = pytest.importorskip("fmpy")
    from click.testing import CliRunner
    from fmpy.validation import validate_fmu

    from powerbond.cli import main
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.simulator import simulator_vehicle

    dt, n = 1.25e-3, 3200
    out = tmp_path / "hatch.fmu"
    outcome = CliRunner().invoke(main, ["export", "fmu", "hatch-turbo", "--out", str(out), "--dt", str(dt),
                                        "--method", "euler-si"])
    assert outcome.exit_code == 0, outcome.output
    assert validate_fmu(str(out)) == []
    pedal = lambda k: 0.0 if k < 800 else 1.0          # noqa: E731
    rows = []
    for k in range(n + 1):
        rows += [(k * dt, 0.0), (k * dt, 1.0)] if k == 800 else [(k * dt, pedal(k))]
    signal = np.array(rows, dtype=[("time", float), ("throttle_pedal", float)])
    result = fmpy.simulate_fmu(str(out), stop_time=n * dt, step_size=dt, input=signal,
                               output=["vehicle_speed", "boost_pressure"])
    stepper = simulator_vehicle(vehicle_path("hatch-turbo")).stepper(dt=dt, method="euler-si")
    native = [stepper.step({"throttle_pedal": pedal(k)}) for k in range(n)]
    assert result["vehicle_speed"][-1] == pytest.approx(native[-1]["vehicle_speed"], rel=1e-9)
    assert result["boost_pressure"][-1] == pytest.approx(native[-1]["boost_pressure"], rel=1e-9)
    assert native[-1]["boost_pressure"] > 1.3e5 and native[-1]["vehicle_speed"] > 5.0
