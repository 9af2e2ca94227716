"""Seed 000 ch. 3's experiment on the complete sedan: MORA under profile 3 keeps the shifts at 98 %
and moves them beyond; the proper sedan is that reduction, built in, and follows cycles."""

import numpy as np
import pytest
from click.testing import CliRunner

from powerbond.cli import main
from powerbond.errors import ModelError
from powerbond.graph import Kind
from powerbond.reduction.vehicle import PINNED, operations, reduce_vehicle, shift_change
from powerbond.vehicles.run import simulate_vehicle, vehicle_path
from powerbond.vehicles.slots import load_vehicle


@pytest.fixture(scope="module")
def experiment():
    """At 1 ms (the outputs agree with the 10 us run to NRMSE 6e-4: docs/reduction.md)."""
    return reduce_vehicle("sedan-complete", "profile3", keeps=(0.98, 0.97), dt=1e-3)


def test_the_complete_sedan_is_of_the_seeds_order(experiment):
    graph = experiment.complete.graph
    assert 55 <= sum(1 for e in graph.elements.values() if e.kind in (Kind.I, Kind.C, Kind.R)) <= 70
    assert len(experiment.shifts) >= 5     # profile 3 shifts up and down


def test_at_98_percent_the_outputs_agree_and_no_shift_moves(experiment):
    chosen = experiment.candidate(0.98)
    assert chosen.retained >= 0.98
    assert not set(chosen.removed) & set(PINNED)
    assert chosen.shift_change is None
    for agreement in chosen.agreements:
        assert agreement.nrmse < 0.01 and agreement.r2 > 0.99, agreement
    # the removed fuel-rail parts' equations go: 918 -> 759 operations open loop (docs/reduction.md;
    # -36 % before the frictions' holds stopped inlining the rest of the car, which counted it twice)
    assert operations(chosen.model) < 0.9 * operations(experiment.complete)


def test_the_reduction_keeps_by_itself_what_breaks_the_equations_or_the_run(experiment):
    """Six hand pins fewer: the wheels' inertias and the regulator's valve leave no state equations
    when removed (breaking_removal), the pump's leakage a car whose run fails (a singular step once
    the pump's flow has nowhere to go): found, kept and named, none of them pinned."""
    kept = set(experiment.candidate(0.98).structural)
    assert kept == {"wheel_left.inertia", "wheel_right.inertia", "engine.fuel.regulator.valve",
                    "engine.fuel.pump.leakage"}
    assert not kept & set(PINNED)


def test_one_more_removal_moves_a_shift_as_the_seed_warns(experiment):
    """Seed 000: "any further attempt to eliminate system elements … changed gear-shift times"."""
    further = experiment.candidate(0.97)
    assert set(further.removed) > set(experiment.candidate(0.98).removed)
    assert further.changes_shifts and further.shift_change > 0.05


def test_shift_change_by_hand():
    assert shift_change((1.0, 2.0), (1.01, 2.02), tolerance=0.05) is None
    assert shift_change((1.0, 2.0), (1.0, 2.2), tolerance=0.05) == pytest.approx(0.2)
    assert shift_change((1.0, 2.0), (1.0,), tolerance=0.05) == float("inf")


def test_the_built_in_proper_sedan_is_that_reduction(experiment):
    text = vehicle_path("sedan-proper").read_text()
    removed = text.split("removed: ", 1)[1].splitlines()[0].split(", ")
    assert set(removed) == set(experiment.candidate(0.98).removed)
    averaged = text.split("averaged: ", 1)[1].split(";")[0].split(", ")
    assert averaged == list(experiment.averaged) == [f"engine.fuel.inj{k}.open" for k in range(1, 5)]


def test_the_injectors_ripple_is_negligible_and_the_proper_car_meters_their_mean(experiment):
    """Each needle's ripple is a few 1e-6 of the car's activity (the valves pass a watt, the car tens
    of kW); the proper car keeps the valves but has none of their events, nor their crank angle."""
    for record in experiment.averagings:
        assert record.applied and 0 < record.share < 1e-4
    graph = load_vehicle(vehicle_path("sedan-proper")).graph
    assert not [name for name in graph.events if ".inj" in name]
    assert "engine.fuel.crank" not in graph.signals
    assert all(f"engine.fuel.inj{k}.valve" in graph.elements for k in range(1, 5))
    reduced = experiment.candidate(0.98).result
    assert not [name for _, name in reduced.events if ".inj" in name]


def test_the_proper_sedan_needs_no_numerical_damping():
    """Without the struts' dampers (pinned since) the body's 1.2 Hz mode grew at a locked 4th-gear
    cruise of UDDS (256 s) under ROS2 at 2.5 ms, which adds almost no damping: the engine ran backwards
    by 356 s. The proper car follows the first 300 s there with its engine turning forwards."""
    from powerbond.vehicles.cycles import Cycle, load_cycle

    udds = load_cycle("udds")
    keep = udds.time <= 300
    _, result, summary = simulate_vehicle("sedan-proper", Cycle("udds_300", udds.time[keep], udds.speed[keep]),
                                          method="ros2", dt=2.5e-3, energy=False)
    assert summary.followed
    assert np.min(np.asarray(result["engine_speed"])) > 50


def test_the_proper_sedan_follows_a_cycle_like_the_complete_one(tmp_path):
    """The first 200 s of UDDS, closed loop: the proper car follows the trace and burns what the
    complete car burns within 5 % (it lost the final drive's drag)."""
    from powerbond.vehicles.cycles import load_cycle

    udds = load_cycle("udds")
    piece = tmp_path / "piece.csv"
    keep = udds.time <= 200
    piece.write_text("t,speed\n" + "".join(f"{t:g},{v:.6f}\n" for t, v in zip(udds.time[keep], udds.speed[keep])))
    _, full, s_full = simulate_vehicle("sedan-complete", piece, dt=0.02)
    _, proper, s_proper = simulate_vehicle("sedan-proper", piece, dt=0.02)
    assert s_proper.followed and s_full.followed
    assert s_proper.fuel_kg == pytest.approx(s_full.fuel_kg, rel=0.05)
    speed = np.asarray(proper["engine_speed"]) - np.asarray(full["engine_speed"])
    assert np.sqrt(np.mean(speed ** 2)) / np.ptp(np.asarray(full["engine_speed"])) < 0.05


def test_a_reduced_vehicle_has_no_slots():
    with pytest.raises(ModelError, match="no slots to put parts in"):
        load_vehicle(vehicle_path("sedan-proper"), {"tyre_left": "tyre_burckhardt"})
    outcome = CliRunner().invoke(main, ["check", str(vehicle_path("sedan-complete"))])
    assert outcome.exit_code == 0, outcome.output


def test_the_proper_sedan_on_pedals_is_the_experiments_reduced_car(experiment):
    """Open loop, the flat vehicle's driver signals follow the pedal profiles: the same car as the
    reduction of the open-loop complete car."""
    from powerbond.vehicles.run import simulate_pedals

    _, result, _ = simulate_pedals("sedan-proper", "profile3", method="euler-si", dt=1e-3, output_dt=0.01)
    reduced = experiment.candidate(0.98).result
    for name in ("vehicle_speed", "engine_speed", "manifold_pressure"):
        assert np.allclose(np.asarray(result[name]), np.asarray(reduced[name]), rtol=1e-6, atol=1e-6 * np.ptp(reduced[name]))
