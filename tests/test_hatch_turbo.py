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
