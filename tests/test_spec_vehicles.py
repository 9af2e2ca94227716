"""Vehicles from spec sheets end to end: EPA Test Car List rows over HWFET against their measured
economy, the drive layouts (centre differential by hand), the coast-down body without double
counting, base files and library parts from any folder."""

import math

import numpy as np
import pytest
import yaml

import powerbond
from powerbond.modelfile import loads_graph
from powerbond.vehicles.epa_list import DRIVES, TRANSMISSIONS, city_rows, highway_rows, left_out, spec_of
from powerbond.vehicles.run import simulate_vehicle

MPH = 0.44704


def first_rows():
    """The first row of the list of every transmission type and drive it has (no choosing)."""
    rows = highway_rows()
    kinds = rows["Tested Transmission Type Code"].map(TRANSMISSIONS) + "-" + rows["Drive System Code"].map(DRIVES)
    picked = rows.groupby(kinds.to_numpy(), sort=True).head(1)
    return [pytest.param(row, id=f"{kind}:{row['Represented Test Veh Make']} {row['Represented Test Veh Model']}")
            for kind, (_, row) in zip(kinds[picked.index], picked.iterrows())]


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("specs")


@pytest.mark.slow
@pytest.mark.parametrize("row", first_rows())
def test_an_epa_row_over_hwfet_against_its_measured_economy(row, folder):
    """Within 15 % of the measured unadjusted HWFE (the benchmark's 90th percentile is about 10 %:
    docs/benchmarks-epa.md), following the trace by the EPA's rule, its energy closing to 1e-3."""
    spec = spec_of(row)
    path = folder / f"{spec['name']}.yaml"
    path.write_text(yaml.safe_dump(spec), encoding="utf-8")
    _, result, summary = simulate_vehicle(str(path), "hwfet")
    assert summary.mpg_us == pytest.approx(float(row["RND_ADJ_FE"]), rel=0.15)
    assert abs(summary.energy_closure) < 1e-3
    t, off = np.asarray(result["t"]), np.abs(np.asarray(result["vehicle_speed"]) - np.asarray(result["v_ref"]))
    assert np.all(off[t > 5] < 2 * MPH + 0.25)      # an excursion beyond 2 mph stays brief and small
    assert summary.bags[0]["distance_m"] == pytest.approx(16507, rel=0.005)   # the measured run, after the warm-up


@pytest.mark.slow
def test_a_manual_whose_engine_falls_to_idle_in_a_shift_takes_up_the_drive_again(folder):
    """A Porsche 911 manual of the list (7 gears, a short first: its upshifts leave at 3000–4000 rpm)
    over the FTP from a cold start: while a shift's clutch is open the engine falls towards idle,
    and the clutch closes on the new gear after it (its gearbox side holds it in). A stuck clutch
    never slips (its slip stays within 1e-3 rad/s of the zero of its lock), the run follows the trace (beyond 2 mph for
    2 s at most), the energy closes."""
    rows = city_rows()
    row = rows[(rows["Represented Test Veh Model"] == "911 Carrera S") & (rows["Tested Transmission Type Code"] == "M")].iloc[0]
    spec = spec_of(row)
    path = folder / f"{spec['name']}.yaml"
    path.write_text(yaml.safe_dump(spec), encoding="utf-8")
    _, result, summary = simulate_vehicle(str(path), "ftp", start="cold")
    stuck = np.asarray(result["converter.clutch.stuck"]) > 0.5
    assert stuck.mean() > 0.5 and np.max(np.abs(np.asarray(result["converter.clutch.f"])[stuck])) < 1e-3   # rad/s (the stuck-at-the-limiter fault locked at 112–322)
    off = np.abs(np.asarray(result["vehicle_speed"]) - np.asarray(result["v_ref"])) > 2 * MPH
    longest = max((len(run) for run in "".join("x" if o else " " for o in off).split()), default=0)
    assert longest * 0.1 <= 2.0 and abs(summary.energy_closure) < 1e-3      # the benchmark's rule


CENTRE = """
name: centre_rig
parameters: {T_in: 100}
submodels:
  centre: {file: lib:%s, parameters: {s_f: 0.4}}
elements:
  drive: {type: Se, effort: T_in}
  front_wheels: {type: I, inertia: 2.0}
  front: {type: '1'}
  rear_wheels: {type: I, inertia: 3.0}
  rear: {type: '1'}
bonds:
  - [drive, centre.input]
  - [centre.front, front]
  - [front, front_wheels]
  - [centre.rear, rear]
  - [rear, rear_wheels]
"""


def test_the_open_centre_differential_splits_the_torque_by_its_share():
    """T_front = 0.4 T, T_rear = 0.6 T whatever the speeds: each side accelerates by its share over
    its inertia (the rear's with the propeller shaft's, the front's with the transfer's)."""
    graph, _ = loads_graph(CENTRE % "centre_differential")
    model = powerbond.Model(graph)
    values = model.parameter_values()
    result = model.simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01)
    t = np.asarray(result["t"])
    assert np.allclose(np.asarray(result["front_wheels.f"]), 40 / (2.0 + values["centre.J_front"]) * t, rtol=1e-9)
    assert np.allclose(np.asarray(result["rear_wheels.f"]), 60 / (3.0 + values["centre.J_prop"]) * t, rtol=1e-9)


def test_the_locked_centre_differential_turns_both_axles_together():
    graph, _ = loads_graph(CENTRE % "centre_differential_locked")
    model = powerbond.Model(graph)
    values = model.parameter_values()
    result = model.simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01)
    total = 2.0 + 3.0 + values["centre.J_front"] + values["centre.J_prop"]
    t = np.asarray(result["t"])
    assert np.allclose(np.asarray(result["front_wheels.f"]), 100 / total * t, rtol=1e-9)
    assert np.max(np.abs(np.asarray(result["front_wheels.f"]) - np.asarray(result["rear_wheels.f"]))) < 1e-9


SPEC = {"name": "layout", "mass_kg": 1600,
        "road_load_epa": {"a_lbf": 30.0, "b_lbf_per_mph": 0.2, "c_lbf_per_mph2": 0.02},
        "engine": {"fuel": "gasoline", "displacement_l": 2.0, "max_power_kw": 140},
        "transmission": {"type": "automatic", "gears": 8, "top_gear_rpm_per_mph": 26.0, "final_drive": 3.2}}


@pytest.mark.slow
@pytest.mark.parametrize("drive", ["rear", "all"])
def test_rear_and_all_wheel_drive_carry_their_axles_loads(drive, tmp_path):
    path = tmp_path / f"{drive}.yaml"
    path.write_text(yaml.safe_dump(dict(SPEC, drive=drive)), encoding="utf-8")
    model, result, summary = simulate_vehicle(str(path), "hwfet")
    values = model.parameter_values()
    rear = values["body.s_nd"] * values["body.m"] * values["body.g"]
    assert np.allclose(np.asarray(result["tyre_left.normal_load"]), rear / 2 if drive == "rear"
                       else (values["body.m"] * values["body.g"] - rear) / 2)
    if drive == "all":
        assert np.allclose(np.asarray(result["tyre_rear_left.normal_load"]), rear / 2)
        assert values["body.J_nd"] == 0
    off = np.abs(np.asarray(result["vehicle_speed"]) - np.asarray(result["v_ref"])) > 2 * MPH
    longest = max((len(run) for run in "".join("x" if o else " " for o in off).split()), default=0)
    assert longest * 0.1 <= 2.0 and abs(summary.energy_closure) < 1e-3      # the benchmark's rule


@pytest.mark.slow
def test_a_coast_down_body_counts_the_road_load_once(tmp_path):
    """The road-load body's loss is ∫ (F_0 tanh(v/0.1) + F_1 v + F_2 v²) v dt of the speed samples,
    the tyres roll without loss of their own and the final drive has no spin drag: the coast-down
    holds them."""
    path = tmp_path / "front.yaml"
    path.write_text(yaml.safe_dump(dict(SPEC, drive="front")), encoding="utf-8")
    model, result, _ = simulate_vehicle(str(path), "hwfet", output_dt=0.01)
    values = model.parameter_values()
    v, t = np.asarray(result["vehicle_speed"]), np.asarray(result["t"])
    force = values["body.F_0"] * np.tanh(v / 0.1) + values["body.F_1"] * v + values["body.F_2"] * v * np.abs(v)
    assert float(result["energy:body.road_load"][-1]) == pytest.approx(np.trapezoid(force * v, t), rel=1e-3)
    assert values["body.F_0"] == pytest.approx(30.0 * 4.4482216152605)
    assert values["body.F_2"] == pytest.approx(0.02 * 4.4482216152605 / MPH ** 2)
    for tyre in ("tyre_left", "tyre_right"):
        assert float(result[f"energy:{tyre}.rolling_resistance"][-1]) == 0
    assert values["final_drive.T_0"] == 0 and values["final_drive.c_drag"] == 0


def test_a_vehicle_states_only_what_differs_from_its_base(tmp_path):
    """A file elsewhere with `base: sedan` and one changed parameter loads as the sedan with that
    parameter; a slot given another part keeps only the parameters the part has; library parts by
    `lib:` from any folder."""
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.slots import load_vehicle

    mine = tmp_path / "mine.yaml"
    mine.write_text("base: sedan\nname: mine\nsubmodels:\n  final_drive: {parameters: {R_FD: 4.1}}\n"
                    "  body: {file: lib:body}\n", encoding="utf-8")
    model, sedan = load_vehicle(mine), load_vehicle(vehicle_path("sedan"))
    values, base = model.parameter_values(), sedan.parameter_values()
    assert values["final_drive.R_FD"] == 4.1 and values["engine.V_d"] == base["engine.V_d"]
    assert "body.L" not in values and values["body.m"] == base["body.m"]    # body.yaml has no wheelbase
    assert model.name == "mine"


def test_the_built_in_suv_is_the_sedan_less_what_differs():
    from powerbond.modelfile import load_graph
    from powerbond.vehicles.run import vehicle_path

    text = vehicle_path("suv").read_text()
    assert text.count("file:") == 0 and "base: sedan.yaml" in text
    suv, _ = load_graph(vehicle_path("suv"))
    sedan, _ = load_graph(vehicle_path("sedan"))
    assert suv.canonical()["bonds"] == sedan.canonical()["bonds"]
    assert str(suv.parameters["final_drive.R_FD"]) == "4.36"


def test_the_epa_extract_is_the_lists_rows():
    """Checked against numbers of the EPA's list: its 2022 Toyota Camry LE/SE (A25A, 2.487 L, 203 hp,
    8-speed, 3500 lb) rows; hybrids are not among the benchmark's rows."""
    rows = highway_rows()
    camry = rows[rows["Represented Test Veh Model"] == "CAMRY LE/SE"]
    assert len(camry) >= 3
    first = camry.iloc[0]
    assert first["Rated Horsepower"] == 203 and first["# of Gears"] == 8
    assert math.isclose(first["Test Veh Displacement (L)"], 2.487)
    assert not rows["Represented Test Veh Model"].str.contains("HYBRID", case=False).any()
    assert spec_of(first)["engine"]["max_power_kw"] == pytest.approx(203 * 0.7457, rel=1e-4)


def test_the_benchmark_rows_leave_out_e85_and_cold_co_tests():
    """The list's 2022 Ford Explorer 3.3 L ran its FTP on gasoline at 20.2 mpg and on E85 at 13.9; a
    Lamborghini Aventador's Cold CO test (20 °F) is in the FTP category at 8.9 mpg. Neither the E85
    nor the Cold CO test is a row the gasoline spec is judged against; both are listed as left out."""
    explorer = city_rows()
    explorer = explorer[(explorer["Represented Test Veh Model"] == "Explorer") & (explorer["Test Veh Displacement (L)"] == 3.3)]
    assert explorer["RND_ADJ_FE"].tolist() == [20.2]
    skipped = left_out("FTP")
    e85 = skipped[(skipped["Represented Test Veh Model"] == "Explorer") & (skipped["RND_ADJ_FE"] == 13.9)]
    assert e85["why"].str.contains("E85").all() and len(e85) == 1
    assert (skipped["why"] == "Cold CO test (20 °F)").sum() == 7
    assert not city_rows()["Test Procedure Description"].eq("Cold CO").any()
    assert not highway_rows()["Test Fuel Type Description"].str.contains("E85").any()


def test_a_repeat_of_one_configuration_far_below_its_best_is_left_out_as_another_drive_mode():
    """The list's Elantra N with its 8-speed dual clutch (vehicle CN7U1H0TD062F, configuration 0) ran
    the FTP twice, every column of the row alike: 27.7 and 20.7 mpg, 25 % apart, where repeats in one
    mode differ by 1.8 % at the median; the 20.7 is its other drive mode and is left out. The BRZ's
    configuration 0 ran each test twice: its FTPs 29.5 and 25.2 (15 % apart: the 25.2 left out), its
    highway tests 45.6 and 43.3 (5 % apart: both kept)."""
    city = city_rows()
    elantra = city[city["Test Vehicle ID"] == "CN7U1H0TD062F"]
    assert elantra["RND_ADJ_FE"].tolist() == [27.7]
    skipped = left_out("FTP")
    other_mode = skipped[skipped["Test Vehicle ID"] == "CN7U1H0TD062F"]
    assert other_mode["RND_ADJ_FE"].tolist() == [20.7] and other_mode["why"].str.contains("drive mode").all()
    def brz(rows):
        return sorted(rows[(rows["Test Vehicle ID"] == "NBF-MZ42") & (rows["Test Veh Configuration #"] == 0)]["RND_ADJ_FE"])

    assert brz(city) == [29.5] and brz(skipped) == [25.2]
    assert brz(highway_rows()) == [43.3, 45.6]


@pytest.mark.slow
def test_a_converter_matched_to_a_2175_nm_engine_lets_the_driver_hold_the_car_at_a_stop(folder):
    """The list's Bugatti Chiron (1119 kW from 8.0 L, 2155 kg, 7 gears, R_FD 3.64). Stalling at
    2200 rpm against 0.85 T_max, its converter would push with 0.87 g at idle in first gear, more
    than the 0.5 of the 0.65 g pedal the driver holds at a stop: the car crept ahead of a standing
    trace and failed the FTP. Matched to stall higher, the creep by hand from the written parameters,
    F = TR(0) c(0) w_idle² r_1 R_FD / r_w, is 0.25 m g, and the car stands still while the trace does."""
    from powerbond.vehicles.compose import spec_vehicle
    from powerbond.vehicles.cycles import Cycle

    rows = city_rows()
    row = rows[rows["Represented Test Veh Model"] == "Bugatti Chiron"].iloc[0]
    spec = spec_of(row)
    path = folder / f"{spec['name']}.yaml"
    path.write_text(yaml.safe_dump(spec), encoding="utf-8")
    slots = yaml.safe_load(spec_vehicle(path).text)["submodels"]
    capacity_at_stall = slots["converter"]["tables"]["capacity"]["values"][0]
    first = slots["gearbox"]["tables"]["ratios"]["values"][0]
    idle = slots["engine"]["parameters"]["w_idle"]
    r_w, final = slots["wheel_left"]["parameters"]["r_w"], slots["final_drive"]["parameters"]["R_FD"]
    creep = 2.0 * capacity_at_stall * idle ** 2 * first * final / r_w      # TR(0) = 2 (torque_converter.yaml)
    assert creep == pytest.approx(0.25 * spec["mass_kg"] * 9.81, rel=1e-4)
    full_torque = max(slots["engine"]["tables"]["full_load"]["values"])
    assert math.sqrt(0.85 * full_torque / capacity_at_stall) / (2 * math.pi / 60) > 2200   # it stalls higher
    standing = Cycle("standing", np.array([0.0, 20.0]), np.array([0.0, 0.0]))
    _, result, _ = simulate_vehicle(str(path), standing, output_dt=0.05)
    assert np.abs(np.asarray(result["vehicle_speed"])).max() < 0.02


@pytest.mark.slow
def test_a_dual_clutch_creeps_off_when_the_brake_is_released_and_stands_open_while_it_is_held(folder):
    """The list's Mini Cooper 2-door DCT (1.5 L, 100 kW, 7 gears). Brake held on a standing trace:
    the launch clutch is open, the engine burns what it burns with no creep at all. Brake and pedal
    released (the driver's hold and gains at 0): the clutch slips at T_creep = 0.85 T_max
    (w_idle / w_stall)², w_stall 2200 rpm (its creep is under 0.25 g), by hand from the written
    full-load curve, its loss T_creep times the slip, and the car creeps off."""
    from powerbond.vehicles.compose import spec_vehicle
    from powerbond.vehicles.cycles import Cycle

    rows = city_rows()
    row = rows[(rows["Represented Test Veh Model"] == "COOPER HARDTOP 2 DOOR")
               & (rows["Tested Transmission Type Code"] == "AMS")].iloc[0]
    spec = spec_of(row)
    path = folder / f"{spec['name']}.yaml"
    path.write_text(yaml.safe_dump(spec), encoding="utf-8")
    engine = yaml.safe_load(spec_vehicle(path).text)["submodels"]["engine"]
    idle = engine["parameters"]["w_idle"]
    creep = 0.85 * max(engine["tables"]["full_load"]["values"]) * (idle / (2200 * 2 * math.pi / 60)) ** 2
    standing = Cycle("standing", np.array([0.0, 20.0]), np.array([0.0, 0.0]))
    _, held, _ = simulate_vehicle(str(path), standing, output_dt=0.05)
    _, no_creep, _ = simulate_vehicle(str(path), standing, output_dt=0.05, params={"converter.T_creep": 0.0})
    assert np.asarray(held["fuel_used"])[-1] == pytest.approx(np.asarray(no_creep["fuel_used"])[-1], rel=1e-9)
    assert np.abs(np.asarray(held["vehicle_speed"])).max() < 0.02
    _, released, _ = simulate_vehicle(str(path), standing, output_dt=0.05,
                                      params={"driver.hold": 0.0, "driver.K_p": 0.0, "driver.K_i": 0.0})
    t = np.asarray(released["t"])
    early = (t > 1.0) & (t < 2.5)                                   # the idling engine settled under it
    torque, slip = np.asarray(released["converter.clutch.e"])[early], np.asarray(released["converter.clutch.f"])[early]
    assert np.abs(slip).min() > 1.0                                  # slipping
    assert np.abs(torque) == pytest.approx(creep, rel=1e-6)
    assert np.asarray(released["vehicle_speed"])[-1] > 0.3
