"""The control-oriented sedan (issue 20, seed 003): `sedan-planetary` loads, follows a piece of UDDS and
closes its energy ledger over a tip-in/tip-out (docs/sedan-planetary.md). The shuffle's frequency and
damping with the converter locked, against a two-inertia estimate and the linearised mode, are in
test_sedan_planetary_shuffle.py."""

import numpy as np
import pytest

from powerbond.vehicles.cycles import Cycle, load_cycle
from powerbond.vehicles.ledger import ledger
from powerbond.vehicles.run import VEHICLES, simulate_vehicle


def tip_in_trace() -> Cycle:
    """From rest to 6 m/s in 2nd, a 1.5 s tip-in at 1.2 m/s^2 from 10 s, then a tip-out to a cruise."""
    t = np.array([0, 2, 8, 10, 11.5, 13])
    v = np.array([0, 0, 6, 6, 7.8, 7.8])
    grid = np.arange(0, 13.001, 0.1)
    return Cycle("tip-in", grid, np.interp(grid, t, v))


def test_sedan_planetary_is_built_in_and_follows_a_piece_of_udds():
    assert VEHICLES["sedan-planetary"] == "sedan_planetary.yaml"
    udds = load_cycle("udds")
    keep = udds.time <= 30
    model, result, summary = simulate_vehicle("sedan-planetary", Cycle("udds30", udds.time[keep], udds.speed[keep]))
    assert summary.max_speed_error_mps < 1.0
    assert abs(summary.energy_closure) < 1e-3


def test_the_whole_udds_at_ros2_10_ms_passes_the_clutches_stribeck_mode():
    """ROS2 at twice the vehicle's step over the whole UDDS. An engaging clutch's Stribeck curve gives
    the car a growing mode (+1094 1/s in the 1-2 upshift at 23.86 s), so W = I - gamma h J is singular
    at a step of 0.54 ms: with four halvings of 10 ms at most (0.625 ms) the run blew up there
    (docs/conventions.md §8). It follows the trace within 0.6 m/s and closes its energy ledger to 1e-3."""
    _, result, summary = simulate_vehicle("sedan-planetary", "udds", method="ros2", dt=0.01)
    assert result.success and result.t[-1] == pytest.approx(load_cycle("udds").duration)
    assert summary.max_speed_error_mps < 0.6
    assert abs(summary.energy_closure) < 1e-3



def test_energy_ledger_closes_over_a_tip_in_and_tip_out():
    model, result, summary = simulate_vehicle("sedan-planetary", tip_in_trace(), output_dt=0.01)
    gear = np.asarray(result["gear"])
    t = np.asarray(result.t)
    assert gear[np.searchsorted(t, 10.0)] == 2                 # the tip-in is in 2nd
    torque = np.asarray(result["half_shaft_torque"])
    assert torque[(t > 10) & (t < 11.5)].max() > 2 * torque[np.searchsorted(t, 9.9)]   # the tip-in loads the shafts
    assert abs(ledger(model, result).closure) < 1e-3


@pytest.mark.parametrize("speed, gear", [(14.0, 3), (25.0, 4)])
def test_the_engine_block_mounts_carry_the_whole_units_reaction_at_a_cruise(speed, gear):
    """Seed 003 eq. (9): the engine's torque reacts on the block the gear set's case reactions act on.
    At a steady cruise the engine and gearbox as one free body: its mounts carry the torque it drives
    out through the final drive's pinion (the drag there plus the shafts' torque over R_FD) and the
    reactions the model takes to ground instead of the case (the gearbox's input and output drags).
    Without the engine's reaction the mounts would carry the gear set's alone (about 0 in 3rd).
    In 3rd the driveline limit-cycles through the final drive's backlash (the half shafts' torque
    swings by about 330 N m peak to peak, at RK4 1 ms as at ROS2 5 ms), so the balance is a mean
    over the last 30 s."""
    t = np.array([0, 2, 30, 90])
    v = np.array([0, 0, speed, speed])
    grid = np.arange(0, 90.001, 0.1)
    model, result, _ = simulate_vehicle("sedan-planetary", Cycle("cruise", grid, np.interp(grid, t, v)),
                                        energy=False, output_dt=0.05)
    time = np.asarray(result.t)
    last = time > 60
    assert np.all(np.asarray(result["gear"])[last] == gear)
    out = (np.asarray(result["final_drive.drag.e"]) + np.asarray(result["half_shaft_torque"])
           / model.parameter_values()["final_drive.R_FD"])
    grounded = np.asarray(result["gearbox.drag.e"]) + np.asarray(result["gearbox.output_drag.e"])
    mounts = np.asarray(result["gearbox.mount.e"]) + np.asarray(result["gearbox.mount_damping.e"])
    assert out[last].mean() > 10
    assert abs((mounts + out + grounded)[last].mean()) < 0.01 * out[last].mean()
