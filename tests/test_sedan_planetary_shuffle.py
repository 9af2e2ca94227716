"""The shuffle test of issue 20: sedan-planetary open loop in 2nd with the torque converter locked, a
pedal step from a cruise; the half shafts' ringing against the two-inertia estimate by hand and the
linearised model's shuffle mode (examples/sedan_planetary_locked_shuffle.py, docs/sedan-planetary.md
"Shuffle with the converter locked").

Tolerances:
- measured natural frequency against the hand estimate, 10 %: the two-inertia formula leaves out the
  tyres' slip in series with the shafts (in the linearised model stiffer tyres, sigma_0 x 10, raise
  the mode by 1.3 %), the body's pitch on its struts (the drive force acts below the centre of
  gravity) and the engine's torque-speed slope; the run's ROS2 at 2 ms adds 0.5 % (its stability
  function at 5 Hz). Seen: -0.6 %.
- measured damped frequency against the linearised mode's (Im lambda / 2 pi at the held pedal's
  operating point), 3 %: the same model; the ringing moves the operating point (the linearised
  damped frequency is 4.872 Hz at the first peak's states, 4.916 Hz at the first trough's), plus
  the integrator's 0.5 %. Seen: +0.7 %.
- measured damping ratio against the linearised mode's, 20 %: the tyres' slip damping grows with
  their force, so the linearised zeta runs from 0.237 (the first trough's states, 734 N m) to 0.283
  (the first peak's, 1183 N m) within the cycles the decrement measures; the decrement has three
  extrema. Seen: -13 %.
The numbers quoted: `python examples/sedan_planetary_locked_shuffle.py`.
"""

import math

import numpy as np
import pytest

from powerbond.vehicles.ledger import ledger

from rigs import example_script


def load_script():
    return example_script("sedan_planetary_locked_shuffle")


@pytest.fixture(scope="module")
def shuffle():
    script = load_script()
    return script, script.measure()


def test_the_run_is_held_in_2nd_with_the_converter_locked_and_the_lash_closed(shuffle):
    script, numbers = shuffle
    result = numbers["result"]
    t = np.asarray(result.t)
    after = t >= 3.0                                          # the 1-2 upshift is at about 2.5 s
    assert np.all(np.asarray(result["gear"])[after] == 2)
    locked = t >= script.T_LOCK + 0.5
    for clutch in ("converter.clutch", "gearbox.forward", "gearbox.band"):   # the lock-up, 2nd's two holds
        assert np.all(np.asarray(result[f"{clutch}.stuck"])[locked] == 1), clutch
    alpha_b = numbers["values"]["final_drive.alpha_b"]
    for when in numbers["points"].values():                   # the linearisation's operating points
        i = int(np.searchsorted(t, when))
        assert float(result["final_drive.lash.q"][i]) > alpha_b


def test_ringing_frequency_against_the_two_inertia_estimate_and_the_linear_mode(shuffle):
    _, numbers = shuffle
    ring, estimate, mode = numbers["ringing"], numbers["estimate"], numbers["modes"]["tip-in"]
    assert len(ring["extrema"]) >= 3
    assert estimate["f"] == pytest.approx(5.10, abs=0.01)     # docs/sedan-planetary.md, by hand
    assert abs(ring["f_natural"] / estimate["f"] - 1) < 0.10
    assert abs(ring["f_damped"] / (mode.eigenvalue.imag / (2 * math.pi)) - 1) < 0.03


def test_ringing_damping_against_the_linear_mode(shuffle):
    _, numbers = shuffle
    ring, mode = numbers["ringing"], numbers["modes"]["tip-in"]
    assert ring["zeta"] > 0
    assert mode.damping_ratio > 0
    assert abs(ring["zeta"] / mode.damping_ratio - 1) < 0.20
    assert ring["zeta"] > numbers["estimate"]["zeta_shaft"]   # more than the shafts' own damping


def test_the_held_clutches_found_by_linearize_against_rigid_parts(shuffle):
    """The run's own model linearised with its frictions' modes found at the point (held where the
    slip is zero and the hold within capacity) against the same car built with those holds as rigid
    parts (examples/data/*_rigid.yaml): a separate construction of the locked driveline. They differ
    by the engine block on its mounts, which the rigid gearbox leaves out."""
    _, numbers = shuffle
    for name, mode in numbers["modes"].items():
        rigid = numbers["rigid"][name]
        assert mode.frequency_hz == pytest.approx(rigid.frequency_hz, rel=5e-3), name
        assert mode.damping_ratio == pytest.approx(rigid.damping_ratio, rel=1e-2), name


def test_energy_ledger_closes_over_the_run(shuffle):
    _, numbers = shuffle
    assert abs(ledger(numbers["model"], numbers["result"]).closure) < 1e-3
