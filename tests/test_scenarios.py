"""Scenarios: pedal profiles (step, ramp, seed 000's profile 3, brake patterns) driven open loop,
every shipped cycle on both vehicles, and the bad input of pedal files and of a ledger of a failed run."""

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.errors import ModelError, SimulationError
from powerbond.vehicles.cycles import CYCLES, load_cycle
from powerbond.vehicles.ledger import ledger
from powerbond.vehicles.run import TRACE_TOLERANCE, simulate_pedals, simulate_vehicle
from powerbond.vehicles.scenarios import PEDAL_PROFILES, load_pedals

PARTS = Path(powerbond.__file__).parent / "vehicles" / "parts"


def test_the_shipped_pedal_profiles_load_and_stay_in_range():
    for name in PEDAL_PROFILES:
        profile = load_pedals(name)
        assert profile.duration >= 20
        assert np.all((profile.columns["throttle"] >= 0) & (profile.columns["throttle"] <= 1))
    levels = sorted(set(np.round(load_pedals("profile3").columns["throttle"], 3)))
    assert levels == [0.0, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0]   # the seven throttle levels after idle


@pytest.mark.parametrize("vehicle", ["sedan", "suv"])
def test_profile3_upshifts_where_the_schedule_says(vehicle):
    """Each upshift on profile 3 happens when the speed crosses up(gear, shift pedal) of the gearbox's
    table, read here by hand (bilinear in gear and pedal), at least t_hold after the previous shift."""
    model, result, summary = simulate_pedals(vehicle, "profile3", output_dt=0.02)
    table = model.graph.tables["gearbox.up"]
    gears, pedals = (np.asarray(axis) for axis in table.axes)
    speeds = np.asarray(table.values).reshape(len(gears), len(pedals))
    t = np.asarray(result["t"])
    ups = [time for time, name in result.events if name == "gearbox.upshift"]
    assert len(ups) >= 2 and summary.shifts >= 2
    previous = -10.0
    for time in ups:
        before = max(int(np.searchsorted(t, time)) - 1, 0)
        gear = float(result["gear"][before])
        pedal = np.interp(time, t, np.asarray(result["gearbox.shift_pedal"]))
        threshold = np.interp(pedal, pedals, speeds[int(gear) - 1])
        assert np.interp(time, t, np.asarray(result["vehicle_speed"])) == pytest.approx(threshold, abs=0.03) or \
            time - previous == pytest.approx(1.0, abs=0.03)   # or held back by t_hold, shifting at once after
        previous = time


@pytest.mark.parametrize("vehicle", ["sedan", "suv"])
@pytest.mark.parametrize("pedals", ["profile3", "panic-stop"])
def test_the_ledger_closes_on_pedal_scenarios(vehicle, pedals):
    model, result, _ = simulate_pedals(vehicle, pedals, method="rk4", dt=0.005, energy=True)
    book = ledger(model, result)
    assert abs(book.closure) < 1e-3
    assert book.by_part()["body"] > 0


def test_a_braked_stop_stays_stopped():
    """brake-stop: the car stops under the 0.3 brake and then stands: the brakes stuck, the
    distance no longer growing (under a millimetre: the tyres' tread and the body's pitch settle),
    though the converter still pushes at idle."""
    _, result, summary = simulate_pedals("sedan", "brake-stop", output_dt=0.05)
    t, v = np.asarray(result["t"]), np.asarray(result["vehicle_speed"])
    stopped = np.flatnonzero((t > 17.5) & (np.abs(v) < 1e-3))
    assert stopped.size and t[stopped[0]] < 33
    rest = t > t[stopped[0]] + 2.0
    assert np.all(np.asarray(result["wheel_left.brakes.stuck"])[rest] == 1)
    assert np.ptp(np.asarray(result["distance"])[rest]) < 1e-3
    # the body rocks on the tyres' treads (undamped at standstill: their sliding needs speed) and the
    # struts' dampers take it out slowly through pitch: under 1 mm/s, and less at the end
    assert np.max(np.abs(v[rest])) < 1e-3
    assert np.max(np.abs(v[rest & (t > t[-1] - 0.5)])) < 0.7 * np.max(np.abs(v[rest]))
    assert summary.max_speed_error_mps is None and summary.top_speed_mps > 20


def test_step_reaches_100_kmh_and_the_summary_says_so():
    _, result, summary = simulate_pedals("sedan", "step")
    assert summary.time_to_100kmh_s is not None
    t, v = np.asarray(result["t"]), np.asarray(result["vehicle_speed"])
    assert v[np.searchsorted(t, summary.time_to_100kmh_s) - 1] < 100 / 3.6 <= v[np.searchsorted(t, summary.time_to_100kmh_s)]
    assert "100 km/h at t =" in summary.text()


def test_the_wide_open_throttle_step_at_the_default_method_follows_a_resolved_reference():
    """The step profile opens the throttle from 0 to 1 over 2.00–2.05 s. RK4 at 0.5 ms (the manifold's
    fill resolved) has the engine rise from 84 to about 99 rad/s by 2.05 s. ROS2 at the sedan's 10 ms
    once sagged to 54 rad/s there (the manifold's pressure fell while the throttle opened: the W of a
    step that starts choked sees none of the fill to ambient inside it) and, with a held W, stalled;
    split steps (docs/conventions.md §8) keep it within a few per cent of the reference."""
    _, fine, _ = simulate_pedals("sedan", "step", method="rk4", dt=5e-4, output_dt=0.01, energy=False)
    _, default, _ = simulate_pedals("sedan", "step", output_dt=0.01, energy=False)
    window = (np.asarray(fine.t) > 1.995) & (np.asarray(fine.t) < 2.5)
    reference, engine = np.asarray(fine["engine_speed"])[window], np.asarray(default["engine_speed"])[window]
    assert np.min(np.diff(reference)) > -0.1   # the reference never sags: the throttle only opens
    assert np.max(np.abs(engine - reference) / reference) < 0.05
    _, held, _ = simulate_pedals("sedan", "step", energy=False)   # outputs every 0.1 s: the W held over steps
    assert np.min(np.asarray(held["engine_speed"])[np.asarray(held.t) > 1.9]) > 80


def _expected_tractive_energy(cycle, *, mass, crr, drag_area):
    """∫ max(0, m a + C_rr m g + ½ ρ C_d A v²) v dt of the trace: the least energy the wheels must give."""
    t, v = cycle.time, cycle.speed
    a = np.gradient(v, t)
    force = mass * a + crr * mass * 9.81 * (v > 0.1) + 0.5 * 1.2 * drag_area * v ** 2
    return float(np.sum(np.maximum(force * v, 0.0)[:-1] * np.diff(t)))


@pytest.mark.parametrize("vehicle", ["sedan", "suv"])
@pytest.mark.parametrize("cycle", CYCLES)
def test_every_cycle_on_both_vehicles(vehicle, cycle):
    """Runs to the end, covers the trace's distance, follows it within the EPA's 2 mph (the sedan
    misses US06 by about 0.3 m/s over 2 s: 41 kW asked at 10 m/s in second), and burns at least the
    tractive energy of the trace at an engine efficiency no better than 38 % (HWFET and US06 as the
    EPA runs them: with their warm-up runs)."""
    from powerbond.vehicles.procedures import procedure

    model, result, summary = simulate_vehicle(vehicle, cycle)
    trace = procedure(cycle).trace if procedure(cycle) else load_cycle(cycle)
    assert float(result["t"][-1]) == pytest.approx(trace.duration)
    assert summary.distance_m == pytest.approx(trace.distance, rel=0.01)
    values = model.parameter_values()
    need = _expected_tractive_energy(trace, mass=values["body.m"], crr=values["body.C_rr"],
                                     drag_area=values["body.C_d"] * values["body.A_f"])
    assert need / 0.38 < summary.fuel_energy_j < need / 0.10
    if (vehicle, cycle) == ("sedan", "us06"):
        assert TRACE_TOLERANCE < summary.max_speed_error_mps < 1.5
    else:
        assert summary.max_speed_error_mps <= TRACE_TOLERANCE


# -- bad input ------------------------------------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    ("t,throttle\n0,0\n1,1.2\n", r"line 3: column 'throttle': 1.2 is outside 0 … 1"),
    ("t,throttle,brake\n0,0,0\n1,0.5,-0.1\n", r"line 3: column 'brake': -0.1 is outside 0 … 1"),
    ("t,throttle,gear\n0,0,1\n1,0.5,2.5\n", r"line 3: column 'gear': 2.5 is not a gear"),
    ("t,throttle,clutch\n0,0,0\n1,0.5,3\n", r"line 3: column 'clutch': 3 is outside 0 … 1"),
    ("t,throttle\n0,0\n0,1\n", r"line 3: column 't': time must increase strictly"),
    ("t,brake\n0,0\n1,1\n", r"no 'throttle' column"),
])
def test_a_pedal_file_out_of_range_names_line_and_column(tmp_path, text, message):
    path = tmp_path / "pedals.csv"
    path.write_text(text)
    with pytest.raises(ModelError, match=message):
        load_pedals(path)


def test_a_gear_command_to_an_automatic_is_refused(tmp_path):
    path = tmp_path / "pedals.csv"
    path.write_text("t,throttle,gear\n0,0,1\n5,0.5,2\n")
    with pytest.raises(ModelError, match=r"column 'gear': this vehicle takes no gear command"):
        simulate_pedals("sedan", path)


def test_pedals_from_the_command_line(tmp_path):
    summary = tmp_path / "summary.json"
    out = CliRunner().invoke(main, ["vehicle", "simulate", "--pedals", "ramp", "--summary", str(summary)])
    assert out.exit_code == 0, out.output
    assert "top speed" in out.output
    assert json.loads(summary.read_text())["max_speed_error_mps"] is None
    both = CliRunner().invoke(main, ["vehicle", "simulate", "--pedals", "ramp", "--cycle", "udds"])
    assert both.exit_code == 2 and "give one of them" in both.output
    bad = tmp_path / "bad.csv"
    bad.write_text("t,throttle\n0,0\n1,2\n")
    refused = CliRunner().invoke(main, ["vehicle", "simulate", "--pedals", str(bad)])
    assert refused.exit_code == 2 and "outside 0 … 1" in refused.output and "Traceback" not in refused.output


def _unstable_vehicle(tmp_path) -> Path:
    """The sedan with tyres of a 1 mm relaxation length: far too stiff for RK4 at 5 ms."""
    import yaml

    tree = yaml.safe_load((PARTS.parent / "sedan.yaml").read_text())
    for name, instance in tree["submodels"].items():
        instance["file"] = str(PARTS.parent / instance["file"])
        if name.startswith("tyre_"):
            instance["parameters"] = {**instance.get("parameters", {}), "sigma": 0.001}
    path = tmp_path / "twitchy.yaml"
    path.write_text(yaml.safe_dump(tree, sort_keys=False))
    return path


def test_a_ledger_of_a_failed_run_is_refused(tmp_path):
    vehicle = _unstable_vehicle(tmp_path)
    with pytest.raises(SimulationError) as failure:
        simulate_pedals(str(vehicle), "step", method="rk4", dt=0.005, energy=True)
    model = powerbond.vehicles.slots.load_vehicle(vehicle, open_loop=True)
    with pytest.raises(ModelError, match="the run failed"):
        ledger(model, failure.value.partial)
    outcome = CliRunner().invoke(main, ["vehicle", "ledger", "--vehicle", str(vehicle), "--pedals", "step"])
    assert outcome.exit_code == 2, outcome.output
    assert "no ledger: the run failed" in outcome.output and "Traceback" not in outcome.output


def test_a_failed_run_still_writes_what_it_computed(tmp_path):
    """A road-load body whose grade force turns NaN after 10 s (log of a negative number): exit 1,
    the first 10 s written."""
    body, out = tmp_path / "body_nan.yaml", tmp_path / "run.csv"
    text = (PARTS / "body_roadload.yaml").read_text()
    body.write_text(text.replace('effort: "m*g*sin(atan(grade))"', 'effort: "m*g*sin(atan(grade)) + 1e-9*log(10 - t)"'))
    outcome = CliRunner().invoke(main, ["vehicle", "simulate", "--part", f"body={body}", "--pedals", "step",
                                        "--out", str(out)])
    assert outcome.exit_code == 1, outcome.output
    assert "what was computed is in" in outcome.output and "Traceback" not in outcome.output
    import pandas

    written = pandas.read_csv(out)
    assert 9.0 < written["t"].iloc[-1] <= 10.0 and written["vehicle_speed"].iloc[-1] > 10


def test_a_swapped_part_keeps_the_slot_parameters_it_has():
    """The SUV's body slot passes pitch parameters (wheelbase L, CG height h); the simple body has
    none: they are dropped, its mass kept."""
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.slots import load_vehicle

    pitched = load_vehicle(vehicle_path("suv")).parameter_values()
    simple = load_vehicle(vehicle_path("suv"), {"body": "body"}).parameter_values()
    assert "body.L" in pitched and "body.L" not in simple
    assert simple["body.m"] == pitched["body.m"] == 1600


def test_the_manual_sedan_runs_its_own_launch_and_refuses_a_cycle():
    own = CliRunner().invoke(main, ["vehicle", "simulate", "--vehicle", "sedan-manual"])
    assert own.exit_code == 0, own.output
    assert "its own driver" in own.output and "100 km/h at t =" in own.output
    cycle = CliRunner().invoke(main, ["vehicle", "simulate", "--vehicle", "sedan-manual", "--cycle", "udds"])
    assert cycle.exit_code == 2 and "no driver that follows a cycle" in cycle.output


def test_a_gear_the_manual_gearbox_lacks_is_refused(tmp_path):
    path = tmp_path / "pedals.csv"
    path.write_text("t,throttle,clutch,gear\n0,0,0,1\n5,0.5,1,1\n5.1,0.5,1,6\n")
    outcome = CliRunner().invoke(main, ["vehicle", "simulate", "--vehicle", "sedan-manual", "--pedals", str(path)])
    assert outcome.exit_code == 2
    assert "line 4: column 'gear': the gearbox has gears 1 … 5, not 6" in outcome.output


def test_a_brake_pressed_on_a_standing_manual_car_holds_it(tmp_path):
    """Clutch open, brake released for 1 s, then pressed: the brakes, slipping at zero capacity
    until then, must lock as their capacity rises, not drive the car backwards."""
    path = tmp_path / "pedals.csv"
    path.write_text("t,throttle,brake,clutch,gear\n0,0,0,0,1\n1,0,0,0,1\n2,0,1,0,1\n5,0,1,0,1\n")
    _, result, _ = simulate_pedals("sedan-manual", path, method="rk4", dt=0.001, output_dt=0.01)
    assert np.max(np.abs(np.asarray(result["vehicle_speed"]))) < 1e-3
    assert np.all(np.asarray(result["wheel_left.brakes.stuck"])[np.asarray(result["t"]) > 2.1] == 1)
