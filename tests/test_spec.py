"""A vehicle from its spec sheet (vehicles/spec.py, spec_writer.py): the keys, the checks, the file
it writes, and the command line."""

import textwrap
import warnings

import pytest
import yaml
from click.testing import CliRunner

from powerbond.cli import main
from powerbond.errors import ModelError, PowerbondWarning
from powerbond.vehicles.spec import parse_spec

CAMRY = """\
name: camry_2018_le
base: sedan
mass_kg: 1644
road_load:
  f0_n: 106.97
  f1_n_per_mps: 1.8816
  f2_n_per_mps2: 0.36544
engine:
  fuel: gasoline
  displacement_l: 2.487
  max_power_kw: 151
  max_power_rpm: 6600
  max_torque_nm: 250
  max_torque_rpm: 5000
  idle_rpm: 650
  peak_efficiency: 0.40
transmission:
  type: automatic
  ratios: [5.250, 3.028, 1.950, 1.456, 1.220, 1.000, 0.808, 0.673]
  final_drive: 2.80
tyre: 215/55R17
drive: front
"""

MINIMAL = {"name": "minimal", "mass_kg": 1500,
           "road_load_epa": {"a_lbf": 30.0, "b_lbf_per_mph": 0.2, "c_lbf_per_mph2": 0.02},
           "engine": {"fuel": "gasoline", "displacement_l": 2.0, "max_power_kw": 120},
           "transmission": {"type": "automatic", "gears": 6, "top_gear_rpm_per_mph": 27.0, "final_drive": 3.5},
           "drive": "front"}


def problems_of(text: str) -> str:
    with pytest.raises(ModelError) as caught:
        parse_spec(text, source="car.yaml")
    return str(caught.value)


def spec_text(**changes) -> str:
    tree = yaml.safe_load(yaml.safe_dump(MINIMAL))
    for path, value in changes.items():
        node = tree
        *parents, last = path.split("__")
        for part in parents:
            node = node[part]
        if value is None:
            del node[last]
        else:
            node[last] = value
    return yaml.safe_dump(tree, sort_keys=False)


def test_the_camry_spec_reads_with_every_key():
    spec = parse_spec(CAMRY)
    assert spec.get("engine.max_torque_nm") == 250 and spec.get("transmission.ratios")[-1] == 0.673
    assert spec.get("tyre") == "215/55R17" and spec.get("drive") == "front"


def test_a_key_nobody_defined_is_an_error_naming_it_and_its_line():
    text = problems_of(CAMRY.replace("  idle_rpm: 650", "  idle_rmp: 650"))
    assert "line 15: spec key 'engine.idle_rmp': unknown key (known in engine: fuel, displacement_l" in text


@pytest.mark.parametrize("change, message", [
    ({"mass_kg": None}, "spec key 'mass_kg': is required"),
    ({"transmission__gears": None}, "give ratios, or gears and top_gear_rpm_per_mph"),
    ({"engine__max_power_kw": -5}, "spec key 'engine.max_power_kw': -5 is outside the plausible range 5 to 1500"),
    ({"mass_kg": "heavy"}, "spec key 'mass_kg': must be a number, not text"),
    ({"drive": "sideways"}, "spec key 'drive': 'sideways' is not one of front, rear, all"),
    ({"transmission__type": "cvt"}, "a CVT has no gears (give ratio_range)"),
    ({"road_load_epa": None}, "give one road-load form"),
    ({"engine__fuel_cutoff": "yes please"}, "must be true or false"),
    ({"centre_differential": "locked"}, "is for all-wheel drive (drive: all)"),
])
def test_bad_specs_are_refused_naming_the_key(change, message):
    assert message in problems_of(spec_text(**change))


def test_shift_speeds_are_one_per_upshift_and_rise():
    assert "2 speeds for 6 gears: give one for each upshift, 5" in problems_of(spec_text(transmission__shift_mph=[15, 25]))
    assert "must rise from the 1→2 upshift on" in problems_of(spec_text(transmission__shift_mph=[15, 25, 20, 40, 45]))


def test_downshift_speeds_go_with_the_upshifts_and_below_them():
    shifts = [15, 25, 35, 40, 45]
    assert "goes with shift_mph" in problems_of(spec_text(transmission__downshift_mph=[10, 20, 30, 35, 40]))
    assert "one for each" in problems_of(spec_text(transmission__shift_mph=shifts, transmission__downshift_mph=[10]))
    assert "below its upshift" in problems_of(spec_text(transmission__shift_mph=shifts,
                                                        transmission__downshift_mph=[10, 26, 30, 35, 40]))


def test_a_schedule_on_road_speed_alone_shifts_where_the_spec_says_whatever_the_pedal():
    """pedal_shift 0 and stated shift speeds: up(g) = v_up R_g R_FD / r and down(g + 1) = v_down R_(g+1)
    R_FD / r at every pedal (by hand from the ratios), while the default law raises them with the pedal."""
    from powerbond.vehicles.spec_driveline import MPH, schedule

    ratios, final, radius, idle = [3.5, 2.0, 1.3, 1.0], 3.9, 0.31, 80.0
    ups, downs = [10.0, 20.0, 30.0], [8.0, 16.0, 25.0]
    up, down = schedule(ratios, idle=idle, rated=600.0, shift_speeds=[v * MPH for v in ups],
                        down_speeds=[v * MPH for v in downs], pedal_rise=0.0, final_drive=final, radius=radius,
                        floor=1.0)
    for g in range(3):
        assert up[g] == pytest.approx([ups[g] * MPH * ratios[g] * final / radius] * len(up[g]))
        assert down[g] == pytest.approx([downs[g] * MPH * ratios[g + 1] * final / radius] * len(down[g]))
    raised, _ = schedule(ratios, idle=idle, rated=600.0, shift_speeds=[v * MPH for v in ups], final_drive=final,
                         radius=radius, floor=1.0)
    assert raised[0][0] == pytest.approx(up[0][0]) and raised[0][-1] > 1.5 * up[0][-1]


def test_ratios_must_fall_and_tyre_codes_must_parse():
    text = problems_of(spec_text(transmission__ratios=[3.0, 3.5, 1.0], transmission__gears=None, tyre="215-55-17"))
    assert "must fall from first to top gear: 3 then 3.5 (gears 1 and 2)" in text
    assert "'215-55-17' is not a tyre code like 215/55R17" in text


def test_the_ranges_admit_every_row_of_the_epa_list():
    """Negative B coefficients occur, so do 1500 hp and 7000 lb: every HWFE row whose N/V and axle
    ratio are data (not 0, not 999.9 placeholders) makes a spec."""
    from powerbond.vehicles.epa_list import highway_rows, spec_of

    rows = highway_rows()
    plausible = rows[(rows["N/V Ratio"] >= 5) & (rows["Axle Ratio"] >= 1)]
    assert len(plausible) > 1300 and (plausible["Target Coef B (lbf/mph)"] < 0).any()
    for _, row in plausible.iterrows():
        parse_spec(yaml.safe_dump(spec_of(row)))
    assert 1119 == pytest.approx(1500 * 0.7457, abs=1)    # the largest rated power, inside 5 to 1500 kW


def test_the_written_vehicle_names_its_defaults_and_derivations(tmp_path):
    from pathlib import Path

    from powerbond.vehicles.compose import spec_vehicle

    spec = tmp_path / "minimal.yaml"
    spec.write_text(spec_text(), encoding="utf-8")
    written = spec_vehicle(Path(spec))
    assert {"engine.max_power_rpm", "engine.max_torque_nm", "engine.peak_efficiency", "transmission.ratios",
            "rolling_radius_m"} <= set(written.defaults)
    assert "# Defaulted (not in the spec):" in written.text and "file: lib:engine_map" in written.text
    assert "C_rr: 0    # rolling resistance is in the coast-down" in written.text
    assert "T_0: 0    # spin drag is in the coast-down" in written.text


def test_an_over_determined_spec_warns_and_the_ratios_win(tmp_path):
    from pathlib import Path

    from powerbond.vehicles.compose import spec_vehicle

    spec = tmp_path / "camry.yaml"
    spec.write_text(CAMRY.replace("  final_drive: 2.80", "  final_drive: 2.80\n  top_gear_rpm_per_mph: 30.0"),
                    encoding="utf-8")
    with pytest.warns(PowerbondWarning, match=r"N/V 24.9 rpm/mph, the spec says 30 \(-16.8 %\): the ratios win"):
        written = spec_vehicle(Path(spec))
    assert "ratios: {x: [1, 2, 3, 4, 5, 6, 7, 8], values: [5.25, 3.028, 1.95, 1.456, 1.22, 1, 0.808, 0.673]}" in written.text


def test_from_spec_writes_a_vehicle_that_loads_and_simulates(tmp_path):
    spec, car = tmp_path / "camry.yaml", tmp_path / "car.yaml"
    spec.write_text(CAMRY, encoding="utf-8")
    outcome = CliRunner().invoke(main, ["vehicle", "from-spec", str(spec), "--out", str(car)])
    assert outcome.exit_code == 0, outcome.output
    assert "camry_2018_le" in outcome.output and "engine.inertia_kg_m2" in outcome.output
    assert car.read_text().startswith("# camry_2018_le: a vehicle from its spec sheet")
    edited = car.read_text().replace("      m: 1644    # mass_kg", "      m: 1744    # mass_kg")
    car.write_text(edited, encoding="utf-8")
    from powerbond.vehicles.slots import load_vehicle

    assert load_vehicle(car).parameter_values()["body.m"] == 1744


def test_a_bad_spec_is_exit_2_on_the_command_line(tmp_path):
    spec = tmp_path / "bad.yaml"
    spec.write_text(CAMRY.replace("mass_kg: 1644", "mass_kg: 16440000"), encoding="utf-8")
    for command in (["vehicle", "from-spec", str(spec), "--out", str(tmp_path / "x.yaml")],
                    ["vehicle", "simulate", "--vehicle", str(spec)]):
        outcome = CliRunner().invoke(main, command)
        assert outcome.exit_code == 2, outcome.output
        assert "line 3: spec key 'mass_kg': 16440000 is outside the plausible range" in outcome.output
        assert "Traceback" not in outcome.output


def test_a_spec_is_taken_directly_wherever_a_vehicle_is(tmp_path):
    spec = tmp_path / "camry.yaml"
    spec.write_text(CAMRY, encoding="utf-8")
    outcome = CliRunner().invoke(main, ["vehicle", "simulate", "--vehicle", str(spec), "--pedals", "step"])
    assert outcome.exit_code == 0, outcome.output
    assert "camry.yaml over step:" in outcome.output and "energy closure" in outcome.output


def test_a_spec_without_the_optional_keys_gets_them_from_the_documented_laws(tmp_path):
    """A rated speed, torque, idle and efficiency for the fuel; ratios spread from the gear count
    with the top gear from N/V; a rolling radius from the mass."""
    from powerbond.vehicles.spec_driveline import default_radius, rpm_per_mph, spread_ratios, top_ratio

    radius = default_radius(1500)
    assert radius == pytest.approx(0.305 * (1500 / 1300) ** (1 / 3))
    top = top_ratio(27.0, final_drive=3.5, radius=radius)
    assert rpm_per_mph(top, final_drive=3.5, radius=radius) == pytest.approx(27.0)
    ratios = spread_ratios(6, top=top, kind="automatic")
    assert ratios[0] / ratios[-1] == pytest.approx(6.0) and all(a > b for a, b in zip(ratios, ratios[1:]))
    steps = [a / b for a, b in zip(ratios, ratios[1:])]
    assert all(a > b for a, b in zip(steps, steps[1:]))                 # progressive: larger steps low
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parse_spec(textwrap.dedent(spec_text()))


def test_measured_full_load_and_fuel_map_win_over_the_models(tmp_path):
    """A full-load CSV (rpm, torque_nm) becomes the engine's table as given; a fuel map CSV
    (rpm, torque_nm, fuel_g_per_s on a grid) its fuel table, in kg/s."""
    from pathlib import Path

    from powerbond.vehicles.compose import spec_vehicle
    from powerbond.vehicles.slots import load_vehicle

    (tmp_path / "full.csv").write_text("rpm,torque_nm\n0,120\n1000,150\n4000,200\n6000,170\n6600,0\n", encoding="utf-8")
    lines = ["rpm,torque_nm,fuel_g_per_s"] + [f"{n},{t},{0.1 + n / 1000 * (0.05 + t / 400):.6f}"
                                             for n in (1000, 3000, 6000) for t in (-20, 100, 200)]
    (tmp_path / "fuel.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    tree = yaml.safe_load(spec_text())
    tree["engine"].update({"full_load": "full.csv", "fuel_map": "fuel.csv"})
    spec = tmp_path / "measured.yaml"
    spec.write_text(yaml.safe_dump(tree), encoding="utf-8")
    written = spec_vehicle(Path(spec))
    assert "engine.full_load" in written.text and "engine.fuel_map [kg/s]" in written.text
    car = tmp_path / "car.yaml"
    car.write_text(written.text, encoding="utf-8")
    tables = load_vehicle(car).graph.tables
    rpm = 2 * 3.141592653589793 / 60
    assert tables["engine.full_load"](4000 * rpm) == pytest.approx(200)
    assert tables["engine.fuel"](3000 * rpm, 100) == pytest.approx((0.1 + 3 * (0.05 + 0.25)) / 1000, rel=1e-5)


def test_a_fuel_map_that_is_no_grid_is_refused_naming_the_file(tmp_path):
    (tmp_path / "fuel.csv").write_text("rpm,torque_nm,fuel_g_per_s\n1000,0,0.1\n1000,100,0.5\n2000,0,0.2\n",
                                       encoding="utf-8")
    tree = yaml.safe_load(spec_text())
    tree["engine"]["fuel_map"] = "fuel.csv"
    spec = tmp_path / "bad.yaml"
    spec.write_text(yaml.safe_dump(tree), encoding="utf-8")
    outcome = CliRunner().invoke(main, ["vehicle", "from-spec", str(spec), "--out", str(tmp_path / "car.yaml")])
    assert outcome.exit_code == 2, outcome.output
    assert "fuel.csv (spec key 'engine.fuel_map')" in outcome.output
    assert "not a grid: no line for rpm 2000, torque_nm 100" in outcome.output


def test_a_json_spec_reads_as_yaml():
    import json

    spec = parse_spec(json.dumps(MINIMAL))
    assert spec.get("transmission.gears") == 6


def test_the_coast_down_body_fills_the_sedans_body_slot():
    """The issue's failure: `--part body=body_roadload` refused the driver's F_0; every body now
    gives the driver its road-load estimate."""
    outcome = CliRunner().invoke(main, ["vehicle", "simulate", "--part", "body=body_roadload", "--pedals", "step"])
    assert outcome.exit_code == 0, outcome.output


@pytest.mark.parametrize("kind, fuel, landing_rpm", [("automatic", "gasoline", 1100.0), ("dct", "gasoline", 1400.0),
                                                     ("dct", "diesel", 1100.0)])
def test_a_light_pedal_upshift_lands_at_the_types_default_speed(kind, fuel, landing_rpm, tmp_path):
    """Without a stated landing_rpm the written schedule shifts up at a light pedal where the next
    gear lands at the type's default (1100 rpm; a gasoline dual clutch 1400 rpm, docs/vehicles.md),
    1.6 idle at least: up(g, 0) = w_0 r_g / r_(g+1), by hand from the written ratios (written to
    1e-3 rad/s), and the default is named."""
    import math
    from pathlib import Path

    from powerbond.vehicles.compose import spec_vehicle
    from powerbond.vehicles.slots import load_vehicle

    spec = tmp_path / f"{kind}.yaml"
    spec.write_text(spec_text(transmission__type=kind, engine__fuel=fuel), encoding="utf-8")
    written = spec_vehicle(Path(spec))
    assert "transmission.landing_rpm" in written.defaults
    car = tmp_path / "car.yaml"
    car.write_text(written.text, encoding="utf-8")
    graph = load_vehicle(car).graph
    ratios = [graph.tables["gearbox.ratios"](g) for g in range(1, 7)]
    w_0 = max(landing_rpm * 2 * math.pi / 60, 1.6 * graph.parameters["engine.w_idle"].value)
    for gear in range(1, 6):
        assert graph.tables["gearbox.up"](gear, 0.0) == pytest.approx(w_0 * ratios[gear - 1] / ratios[gear], abs=1e-3)
