"""The vehicle part library and the built-in sedan: each part against a hand calculation, the
sedan over UDDS against the cycle and the EPA's trace tolerance."""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.vehicles.run import TRACE_TOLERANCE, simulate_vehicle

PARTS = Path(powerbond.__file__).parent / "vehicles" / "parts"


@pytest.mark.parametrize("part", sorted(PARTS.glob("*.yaml")), ids=lambda p: p.stem)
def test_each_part_runs_alone_and_keeps_its_power_balance(part):
    model = powerbond.load(part)
    if model.settings.method and model.settings.dt:   # a stiff part (the fuel system) says how to run it
        result = model.simulate(0.5)
    else:
        result = model.simulate(0.5, method="rk4", dt=1e-3)
    if not model.graph.elements:   # a driver or a delay: signals only
        assert all(np.all(np.isfinite(np.asarray(result[name]))) for name in model.graph.signals)
        return
    scale = max([1e-9] + [float(np.max(np.abs(result[n]))) for n in result.columns() if n.endswith(".power")])
    assert np.max(np.abs(result.power_balance())) < 1e-9 * scale


def test_engine_friction_is_seed_eq_3_9_and_throttle_flow_chokes():
    model = powerbond.load(PARTS / "engine.yaml")
    v = model.parameter_values()
    result = model.simulate(0.3, method="rk4", dt=1e-3)
    w = np.asarray(result["w"])
    fmep = 0.456 * w ** 2 + 143.24 * w + 9.7e4          # [Pa], w > 10 rad/s here so tanh(w) = 1
    assert np.allclose(result["core.friction.e"], v["core.V_d"] / (4 * math.pi) * fmep, rtol=1e-9)
    # at idle the manifold is far below 0.528 p_0: the throttle is choked, m = C_d A p_0 / sqrt(R T_0) 0.6847
    p_m = np.asarray(result["manifold_pressure"])
    choked = p_m < 0.5 * v["throttle_body.p_0"]
    flow = (v["throttle_body.C_d"] * np.asarray(result["throttle_body.area"]) * v["throttle_body.p_0"]
            / math.sqrt(v["throttle_body.R_air"] * v["throttle_body.T_0"]) * 0.684731)
    assert choked.any()
    assert np.allclose(np.asarray(result["throttle_body.plate.f"])[choked], flow[choked], rtol=1e-5)


def test_throttle_plate_area_closes_to_zero_and_opens_to_the_bore_less_the_shaft():
    """Heywood's area: 0 at psi_0; edge-on, the bore pi D^2/4 less the shaft's d D."""
    model = powerbond.load(PARTS / "throttle_body.yaml")
    v = model.parameter_values()
    closed = model.simulate(0.01, method="rk4", dt=1e-3)
    assert abs(float(closed["plate_area"][-1])) < 1e-12
    graph = model.graph
    from powerbond.expr import parse
    from dataclasses import replace
    graph.signals["throttle"] = replace(graph.signals["throttle"], expr=parse("1"))
    opened = powerbond.Model(graph).simulate(0.01, method="rk4", dt=1e-3)
    D, a = v["D"], v["a"]
    assert float(opened["plate_area"][-1]) == pytest.approx(math.pi * D ** 2 / 4 - a * D * D, rel=2e-3)


def _manifold_rig(*, inflow: float, outflow: float, K_h: float, t_end: float):
    """The polytropic manifold between a throttle flow and a port flow held constant."""
    from powerbond.graph import BondGraph, Sf, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    manifold, _ = load_graph(PARTS / "intake_manifold_polytropic.yaml")
    rig = BondGraph("rig")
    instantiate(rig, "m", manifold, parameters={"K_h": K_h}, signals={"inflow": inflow})
    rig.add(Sf("throttle", inflow))
    rig.add(Sf("port", outflow))
    rig.connect("throttle", "m.inlet")
    rig.connect("m.outlet", "port")
    resolve_ports(rig)
    return powerbond.Model(rig), powerbond.Model(rig).simulate(t_end, method="rk4", dt=1e-4, output_dt=1e-3)


def test_adiabatic_manifold_emptying_follows_the_isentrope():
    """K_h = 0, no inflow: the air left expands isentropically, p / rho^kappa stays constant."""
    model, result = _manifold_rig(inflow=0.0, outflow=0.004, K_h=0.0, t_end=0.1)
    v = model.parameter_values()
    p, m = np.asarray(result["m.pressure"]), np.asarray(result["m.air.q"])
    rho = m / v["m.V_m"]
    assert p[-1] < 0.7 * p[0]
    assert np.allclose(p / rho ** 1.4, (p / rho ** 1.4)[0], rtol=1e-6)


def test_polytropic_manifold_settles_at_the_hand_steady_temperature():
    """W_i = W_o = W: 0 = kappa W (T_a - T) + h A_w (T_w - T) / c_v, h A_w = K_h W^0.75."""
    flow, K_h = 0.01, 200.0
    model, result = _manifold_rig(inflow=flow, outflow=flow, K_h=K_h, t_end=3.0)
    v = model.parameter_values()
    conductance = K_h * flow ** 0.75 / v["m.c_v"]
    expected = (1.4 * flow * v["m.T_a"] + conductance * v["m.T_w"]) / (1.4 * flow + conductance)
    assert float(result["m.temperature"][-1]) == pytest.approx(expected, rel=1e-6)
    p, m, T = (np.asarray(result[name]) for name in ("m.pressure", "m.air.q", "m.temperature"))
    assert np.allclose(p * v["m.V_m"], m * v["m.R_air"] * T, rtol=1e-9)     # the gas law throughout


def test_the_polytropic_manifold_fits_the_engine_slot(tmp_path):
    text = (PARTS / "engine.yaml").read_text().replace(
        "manifold:      {file: intake_manifold.yaml}",
        "manifold:      {file: intake_manifold_polytropic.yaml, signals: {inflow: throttle_body.plate.f}}")
    engine = tmp_path / "engine_polytropic.yaml"
    engine.write_text(text.replace("{file: ", f"{{file: {PARTS}/"))
    model, result, summary = simulate_vehicle("sedan", "hwfet", parts={"engine": str(engine)})
    assert summary.max_speed_error_mps < TRACE_TOLERANCE
    temperature = np.asarray(result["engine.manifold.temperature"])
    # filling a vessel from air at T_a can heat it to kappa T_a at most (walls at T_w: kappa T_w)
    assert 0 < temperature.min() < temperature.max() < 1.4 * 320
    assert np.ptp(temperature) > 1.0


def test_torque_converter_multiplies_torque_at_stall():
    """Impeller driven at 200 rad/s, turbine at rest (a heavy load): T_i = c(0) w^2 = 4e-3 x 200^2 =
    160 N m on the engine and TR(0) T_i = 320 N m on the turbine; the 32 kW all become heat."""
    from powerbond.graph import I, BondGraph, Sf, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    converter, _ = load_graph(PARTS / "torque_converter.yaml")
    rig = BondGraph("stall")
    instantiate(rig, "tc", converter)
    rig.add(Sf("engine", 200.0))
    rig.add(I("load", inertia=1.0e6))
    rig.connect("engine", "tc.input")
    rig.connect("tc.output", "load")
    resolve_ports(rig)
    result = powerbond.Model(rig).simulate(0.1, method="rk4", dt=1e-3)
    assert float(result["tc.pump.e"][0]) == pytest.approx(160.0, rel=1e-9)
    assert float(result["tc.stator.e"][0]) == pytest.approx(320.0, rel=1e-9)
    assert float(result["engine.power"][0]) == pytest.approx(-160.0 * 200.0, rel=1e-9)


def test_body_coasts_down_by_its_road_load():
    """At 25 m/s: m dv/dt = -(1/2 rho C_d A v^2 + C_rr s_nd m g) (the driven tyres roll on their own)."""
    model = powerbond.load(PARTS / "body.yaml")
    v = model.parameter_values()
    speed = 25.0
    result = model.simulate(0.01, params={"v_0": speed}, method="rk4", dt=1e-4, output_dt=1e-3)
    force = 0.5 * v["rho_a"] * v["C_d"] * v["A_f"] * speed ** 2 + v["C_rr"] * v["s_nd"] * v["m"] * v["g"]
    assert float(np.asarray(result["mass.e"])[0]) == pytest.approx(-force, rel=1e-6)


def _driven_tyre(part: str, *, rim: float, road: float):
    """The tyre between a rim speed and a road speed held constant (flow sources)."""
    from powerbond.graph import BondGraph, Sf, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    tyre, _ = load_graph(PARTS / f"{part}.yaml")
    rig = BondGraph("rig")
    instantiate(rig, "tyre", tyre, signals={"vehicle_speed": road})
    rig.add(Sf("rim", rim))
    rig.add(Sf("road", road))
    rig.connect("rim", "tyre.rim")
    rig.connect("road", "tyre.road")
    resolve_ports(rig)
    return powerbond.Model(rig).simulate(1.0, method="rk4", dt=1e-4, output_dt=1e-2)


def test_magic_formula_tyre_settles_at_its_steady_slip_force():
    """Rim 10.5 m/s over a road at 10 m/s: kappa = 0.05 after the relaxation (sigma / v = 0.03 s),
    F = F_z D sin(C atan(B k - E (B k - atan(B k))))."""
    result = _driven_tyre("tyre_magic", rim=10.5, road=10.0)
    kappa, B, C, D, E, F_z = 0.05, 10.0, 1.9, 1.0, 0.97, 3700
    force = F_z * D * math.sin(C * math.atan(B * kappa - E * (B * kappa - math.atan(B * kappa))))
    assert float(result["tyre.slip"][-1]) == pytest.approx(kappa, rel=1e-6)
    assert float(result["tyre.deflection.e"][-1]) == pytest.approx(force, rel=1e-6)
    assert float(result["tyre.rolling_resistance.e"][-1]) == pytest.approx(0.010 * F_z, rel=1e-6)


def test_burckhardt_tyre_settles_at_its_steady_slip_force():
    """Burckhardt dry asphalt at kappa = 0.1: mu = 1.2801 (1 - e^(-2.399)) - 0.052 = 1.1119."""
    result = _driven_tyre("tyre_burckhardt", rim=11.0, road=10.0)
    mu = 1.2801 * (1 - math.exp(-23.99 * 0.1)) - 0.52 * 0.1
    assert mu == pytest.approx(1.1119, abs=1e-4)
    assert float(result["tyre.deflection.e"][-1]) == pytest.approx(3700 * mu, rel=1e-6)


def test_open_differential_splits_the_torque_equally():
    """Left wheel light, right wheel heavy: their shafts carry the same torque at every instant."""
    from powerbond.graph import I, BondGraph, Se, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    drive, _ = load_graph(PARTS / "final_drive.yaml")
    rig = BondGraph("rig")
    instantiate(rig, "fd", drive)
    rig.add(Se("engine", 100.0))
    rig.add(I("left", inertia=0.5))
    rig.add(I("right", inertia=3.0))
    rig.add(I("pinion", inertia=0.05))
    from powerbond.graph import One
    rig.add(One("shaft"))
    rig.connect("engine", "shaft")
    rig.connect("shaft", "pinion")
    rig.connect("shaft", "fd.input")
    rig.connect("fd.left", "left")
    rig.connect("fd.right", "right")
    resolve_ports(rig)
    result = powerbond.Model(rig).simulate(1.0, method="rk4", dt=1e-4, output_dt=1e-2)
    left = np.asarray(result["fd.shaft_left.e"]) + np.asarray(result["fd.damping_left.e"])
    right = np.asarray(result["fd.shaft_right.e"]) + np.asarray(result["fd.damping_right.e"])
    assert np.allclose(left, right, rtol=1e-9, atol=1e-9)
    # the carrier's torque is R_FD times what reaches the pinion (the input less the pinion's inertia
    # and its drag, T_0 tanh(w) + c w by hand)
    w = np.asarray(result["pinion.f"])
    drag = 1.0 * np.tanh(w / 1.0) + 0.003 * w
    assert np.allclose(np.asarray(result["fd.drag.e"]), drag, rtol=1e-9, atol=1e-12)
    assert np.allclose(left + right, 3.945 * (100.0 - np.asarray(result["pinion.e"]) - drag), rtol=1e-6)


def test_road_load_body_coasts_down_by_a_plus_bv_plus_cv2():
    model = powerbond.load(PARTS / "body_roadload.yaml")
    result = model.simulate(0.01, params={"v_0": 20.0}, method="rk4", dt=1e-4, output_dt=1e-3)
    assert float(np.asarray(result["mass.e"])[0]) == pytest.approx(-(133.0 + 1.2 * 20 + 0.40 * 400), rel=1e-6)


def test_a_vehicle_without_a_slot_or_with_a_part_on_the_wrong_ports_is_refused(tmp_path):
    from powerbond.errors import ModelError
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.slots import load_vehicle

    text = "".join(line for line in vehicle_path("sedan").read_text().splitlines(keepends=True)
                   if not line.startswith("  body:"))
    broken = tmp_path / "no_body.yaml"
    broken.write_text(text.replace("file: parts/", f"file: {PARTS}/"))
    with pytest.raises(ModelError, match="the vehicle has no slot 'body'"):
        load_vehicle(broken)
    with pytest.raises(ModelError, match=r"'axle' is not a port of submodel instance 'wheel_left' \(its ports: drive\)"):
        load_vehicle(vehicle_path("sedan"), {"wheel_left": "body"})


def test_swapping_the_tyres_is_one_keyword():
    model, _, summary = simulate_vehicle("sedan", "hwfet", parts={"tyre_left": "tyre_burckhardt",
                                                                  "tyre_right": "tyre_burckhardt"})
    values = model.parameter_values()
    assert values["tyre_left.c_1"] == 1.2801 and "tyre_left.B" not in values
    assert summary.max_speed_error_mps < TRACE_TOLERANCE


@pytest.fixture(scope="module")
def udds():
    return simulate_vehicle("sedan", "udds")


def test_the_sedan_follows_udds_within_the_epa_tolerance(udds):
    _, result, summary = udds
    assert summary.max_speed_error_mps <= TRACE_TOLERANCE
    assert summary.distance_m == pytest.approx(11990, rel=0.005)        # the cycle's 7.45 mi
    assert summary.fuel_l == pytest.approx(summary.fuel_kg / 0.745)
    assert summary.mpg_us == pytest.approx(235.215 / summary.l_per_100km)
    assert np.max(np.abs(result.power_balance())) < 1e-6 * np.max(np.abs(np.asarray(result["engine.core.combustion.power"])))


def test_gearbox_shifts_on_its_schedule_with_hysteresis():
    """Vehicle speed ramped up at 1 m/s^2 and back down, throttle 0.5: upshifts at up(g, 0.5) =
    7, 14, 21 m/s, downshifts at down(g, 0.5) = 15, 9, 4.5 m/s on the way down."""
    from powerbond.graph import BondGraph, Se, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    gearbox, _ = load_graph(PARTS / "gearbox.yaml")
    car = BondGraph("ramp")
    instantiate(car, "box", gearbox, signals={"vehicle_speed": "t if t < 25 else 50 - t", "throttle": 0.5})
    car.add(Se("engine", 0))
    car.add(Se("load", 0))
    car.connect("engine", "box.input")
    car.connect("box.output", "load")
    resolve_ports(car)
    result = powerbond.Model(car).simulate(50.0, method="rk4", dt=1e-3, output_dt=0.1)
    ups = [round(time, 6) for time, name in result.events if name == "box.upshift"]
    downs = [round(time, 6) for time, name in result.events if name == "box.downshift"]
    assert ups == pytest.approx([7.0, 14.0, 21.0], abs=1e-6)
    assert downs == pytest.approx([50 - 15.0, 50 - 9.0, 50 - 4.5], abs=1e-6)


def test_the_sedan_shifts_through_all_gears_over_udds(udds):
    _, result, summary = udds
    assert set(np.unique(np.asarray(result["gear"]))) == {1.0, 2.0, 3.0, 4.0}
    assert summary.shifts == int(np.count_nonzero(np.diff(np.asarray(result["gear"]))))


def test_vehicle_command_writes_summary_and_series(tmp_path):
    summary, out = tmp_path / "s.json", tmp_path / "run.csv"
    outcome = CliRunner().invoke(main, ["vehicle", "simulate", "--cycle", "hwfet", "--summary", str(summary),
                                        "--out", str(out)])
    assert outcome.exit_code == 0, outcome.output
    data = json.loads(summary.read_text())
    for key in ("distance_m", "fuel_kg", "fuel_l", "l_per_100km", "mpg_us", "max_speed_error_mps"):
        assert key in data
    header = out.read_text().splitlines()[0].split(",")
    assert header[:9] == ["t", "v_ref", "vehicle_speed", "engine_speed", "gear", "fuel_rate", "throttle", "brake",
                          "manifold_pressure"]


def test_a_trace_the_car_cannot_follow_is_reported_with_where(tmp_path):
    outcome = CliRunner().invoke(main, ["vehicle", "simulate", "--cycle", "us06", "--summary",
                                        str(tmp_path / "s.json")])
    assert outcome.exit_code == 1
    assert "does not follow us06" in outcome.output and "at t = " in outcome.output
    assert (tmp_path / "s.json").exists()   # what was computed is still written


def test_a_climb_costs_its_potential_energy_in_fuel():
    """On a 3 % grade over UDDS the engine lifts the car by 0.03 x 11.99 km = 360 m: m g h = 4.6 MJ
    more work, which at an efficiency between 20 % and 40 % costs 0.26–0.53 kg more fuel."""
    from powerbond.vehicles.run import constant_grade

    _, _, flat = simulate_vehicle("sedan", "udds")
    model, _, climb = simulate_vehicle("sedan", "udds", road=constant_grade(0.03))
    work = model.parameter_values()["body.m"] * 9.81 * math.sin(math.atan(0.03)) * climb.distance_m
    extra = (climb.fuel_kg - flat.fuel_kg) * 43.4e6
    assert 0.20 <= work / extra <= 0.40
    assert climb.max_speed_error_mps <= TRACE_TOLERANCE


def test_a_road_profile_must_increase_in_distance(tmp_path):
    from powerbond.errors import ModelError
    from powerbond.vehicles.run import road_profile

    bad = tmp_path / "road.csv"
    bad.write_text("distance,elevation\n0,0\n100,1\n50,2\n")
    with pytest.raises(ModelError, match=r"line 4: the axis \(column 'distance'\) must increase strictly"):
        road_profile(bad)
    good = tmp_path / "hill.csv"
    good.write_text("distance,elevation\n0,0\n100,2\n200,2\n")
    table = road_profile(good)
    assert table.values == pytest.approx((0.02, 0.01, 0.0))   # central differences inside


@pytest.mark.parametrize("cycle, method, dt", [("hwfet", None, None), ("us06", "ros2", 0.02)])
def test_the_lockup_clutch_holds_zero_slip_on_the_highway(cycle, method, dt):
    """A locked clutch does not slip. On US06 at ROS2 20 ms the lock-up once locked with 2.2 rad/s of
    slip and held it: its command was a signal that jumped inside a step (now an event of
    gearbox.yaml), so the step's result jumped with the trial step's length, and the lock's location
    ended on the far side of that jump."""
    _, result, _ = simulate_vehicle("sedan", cycle, method=method, dt=dt, energy=False)
    stuck = np.asarray(result["converter.clutch.stuck"]) == 1
    assert stuck.mean() > 0.5
    slip = np.asarray(result["engine_speed"]) - np.asarray(result["converter.turbine_inertia.f"])
    assert np.max(np.abs(slip[stuck])) < 1e-6     # rad/s, against engine speeds of 150–300


def test_a_stopped_car_stays_stopped_on_a_hill():
    """The trace's stops on a 5 % grade: the brakes stick and the car does not roll back."""
    from powerbond.vehicles.run import constant_grade

    _, result, _ = simulate_vehicle("sedan", "udds", road=constant_grade(0.05))
    t, v_ref = np.asarray(result["t"]), np.asarray(result["v_ref"])
    held = (t > 5) & (t < 19)                    # UDDS stands still for its first 20 s
    assert np.all(v_ref[held] == 0)
    assert np.all(np.asarray(result["wheel_left.brakes.stuck"])[held] == 1)
    assert np.max(np.abs(np.asarray(result["wheel_left.inertia.f"])[held])) < 1e-9
    # the body rocks on the treads as it settles (the same at RK4 1 ms: physics, not the step)
    assert np.max(np.abs(np.asarray(result["vehicle_speed"])[held])) < 1e-4
    assert np.ptp(np.asarray(result["distance"])[held]) < 1e-4


def test_pi_driver_holds_its_integral_while_the_throttle_is_saturated():
    from powerbond.graph import BondGraph, instantiate
    from powerbond.modelfile import load_graph

    driver, _ = load_graph(PARTS / "driver_pi.yaml")
    rig = BondGraph("rig")
    instantiate(rig, "driver", driver, signals={"v_ref": 20.0, "a_ref": 0.0, "vehicle_speed": "0.5*t"})
    result = powerbond.Model(rig).simulate(10.0, method="rk4", dt=1e-3)
    throttle, integral = np.asarray(result["driver.throttle"]), np.asarray(result["driver.error_integral"])
    assert np.all(throttle[np.asarray(result["t"]) < 5] == 1)
    assert np.max(np.abs(integral)) < 1e-12          # it never wound up


def test_a_shift_schedule_without_hysteresis_is_refused(tmp_path):
    from powerbond.errors import ModelError
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.slots import load_vehicle

    source = vehicle_path("sedan")
    gearbox = (source.parent / "parts" / "gearbox.yaml").read_text().replace(
        "values: [[3.0, 4.5, 7.0], [6.5, 9.0, 22.0], [11.0, 15.0, 34.0]]",
        "values: [[3.0, 4.5, 7.0], [6.5, 9.0, 22.0], [11.0, 15.0, 43.0]]")
    (tmp_path / "gearbox.yaml").write_text(gearbox)
    with pytest.raises(ModelError, match=r"no hysteresis: downshift to gear 3 at 43 m/s is not below its upshift at 42"):
        load_vehicle(source, {"gearbox": str(tmp_path / "gearbox.yaml")})


def test_progress_is_reported_while_the_run_goes_on_and_changes_nothing():
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.slots import load_vehicle
    from powerbond.vehicles.cycles import load_cycle
    from powerbond.vehicles.run import cycle_inputs

    model, trace = load_vehicle(vehicle_path("sedan")), load_cycle("hwfet")
    shares = []
    watched = model.simulate(trace.duration, inputs=cycle_inputs(trace), dt=0.002, progress=shares.append)
    plain = model.simulate(trace.duration, inputs=cycle_inputs(trace), dt=0.002)
    assert shares[-1] == 1.0 and shares == sorted(shares) and len(shares) >= 2
    assert np.array_equal(watched.states, plain.states)


@pytest.mark.parametrize("rpm, torque", [(4000, 171.0), (5400, 88.7e3 / (5400 * 2 * math.pi / 60))])
def test_full_load_curve_meets_the_optra_rating(rpm, torque):
    """On a dynamometer at full throttle: the 2004 Optra 2.0's published 126 lb-ft (171 N m) at
    4000 rpm and 119 hp (88.7 kW) at 5400 rpm, within 5 %."""
    from powerbond.graph import BondGraph, Sf, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    engine, _ = load_graph(PARTS / "engine.yaml")
    rig = BondGraph("dyno")
    instantiate(rig, "eng", engine, signals={"throttle": 1.0})
    rig.add(Sf("dyno", rpm * 2 * math.pi / 60))
    rig.connect("dyno", "eng.shaft")
    resolve_ports(rig)
    result = powerbond.Model(rig).simulate(1.0, method="rk4", dt=1e-4, output_dt=1e-2)
    assert -float(result["dyno.e"][-1]) == pytest.approx(torque, rel=0.05)


@pytest.mark.parametrize("rpm, rating", [(3600, 220.0), (6000, 119.3e3 / (6000 * 2 * math.pi / 60))])
def test_suv_engine_meets_the_cr_v_2_4_rating(rpm, rating):
    """The SUV's engine parameters (suv.yaml) on a dynamometer: the 2003 CR-V 2.4's published
    162 lb-ft (220 N m) at 3600 rpm and 160 hp (119.3 kW) at 6000 rpm, within 5 %."""
    from powerbond.graph import BondGraph, Sf, instantiate, resolve_ports
    from powerbond.modelfile import load_graph
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.slots import load_vehicle

    suv = load_vehicle(vehicle_path("suv")).parameter_values()
    engine, _ = load_graph(PARTS / "engine.yaml")
    rig = BondGraph("dyno")
    instantiate(rig, "eng", engine, signals={"throttle": 1.0},
                parameters={name: suv[f"engine.{name}"] for name in ("V_d", "eta_v", "J_e", "D_throttle")})
    rig.add(Sf("dyno", rpm * 2 * math.pi / 60))
    rig.connect("dyno", "eng.shaft")
    resolve_ports(rig)
    result = powerbond.Model(rig).simulate(1.0, method="rk4", dt=1e-4, output_dt=1e-2)
    assert -float(result["dyno.e"][-1]) == pytest.approx(rating, rel=0.05)


@pytest.mark.parametrize("cycle", ["udds", "hwfet"])
def test_the_suv_follows_the_cycle_and_uses_more_fuel_than_the_sedan(cycle):
    _, _, suv = simulate_vehicle("suv", cycle)
    _, _, sedan = simulate_vehicle("sedan", cycle)
    assert suv.max_speed_error_mps <= TRACE_TOLERANCE
    assert suv.distance_m == pytest.approx(sedan.distance_m, rel=1e-3)
    assert 1.1 * sedan.fuel_kg < suv.fuel_kg < 1.6 * sedan.fuel_kg    # heavier, bigger, less aerodynamic


def test_the_sedan_follows_udds_at_a_small_semi_implicit_step():
    """At 5 ms a brake lock during the creep at t = 19 s once left the brake slipping against its
    motion (the car ran away at full brake); the slip's sign now decides (conventions §6)."""
    _, result, summary = simulate_vehicle("sedan", "udds", dt=0.005)
    assert summary.max_speed_error_mps <= TRACE_TOLERANCE
    for side in ("left", "right"):
        power = np.asarray(result[f"wheel_{side}.brakes.power"])
        assert power.min() >= -1e-6 * power.max()          # a brake never drives the car


def test_energy_quadratures_match_the_stored_energy_of_the_half_car():
    model = powerbond.load(Path(__file__).parent.parent / "examples" / "half_car.yaml")
    result = model.simulate(3.0, activity="energy", method="rk4", dt=1e-3)
    p = np.asarray(result["body.p"])
    assert float(result["energy:body"][-1]) == pytest.approx((p[-1] ** 2 - p[0] ** 2) / (2 * 1080), rel=1e-6)
    total = sum(float(result[name][-1]) for name in result.state_names if name.startswith("energy:"))
    assert abs(total) < 1e-9 * float(np.abs(np.asarray(result["energy:damper_f"])).max())


@pytest.mark.parametrize("vehicle", ["sedan", "suv"])
@pytest.mark.parametrize("cycle", ["udds", "hwfet"])
def test_the_energy_ledger_closes_to_a_thousandth_of_the_fuel(vehicle, cycle):
    """Fuel energy = combustion heat + losses + ΔE stored (from the states, not the quadratures)."""
    from powerbond.vehicles.ledger import ledger

    model, result, _ = simulate_vehicle(vehicle, cycle, method="rk4", dt=0.005, energy=True)
    book = ledger(model, result)
    assert abs(book.closure) < 1e-3
    assert 0.25 < book.indicated_work / book.fuel_energy < 0.45     # a gasoline engine's indicated efficiency
    losses = {entry.element: entry.energy for entry in book.entries if entry.category == "loss"}
    assert all(value >= -1e-6 * book.fuel_energy for value in losses.values())   # resistors only dissipate
    assert abs(book.pseudo) < 1e-6 * book.fuel_energy                             # the air path balances apart


def test_a_climb_shows_as_potential_energy_in_the_ledger():
    from powerbond.vehicles.ledger import ledger
    from powerbond.vehicles.run import constant_grade

    model, result, summary = simulate_vehicle("sedan", "hwfet", method="rk4", dt=0.005, energy=True,
                                              road=constant_grade(0.02))
    book = ledger(model, result)
    potential = next(e.energy for e in book.entries if e.category == "potential")
    lifted = model.parameter_values()["body.m"] * 9.81 * math.sin(math.atan(0.02)) * summary.distance_m
    assert potential == pytest.approx(lifted, rel=1e-6)
    assert abs(book.closure) < 1e-3


def test_vehicle_ledger_command_writes_table_and_picture(tmp_path):
    out, picture = tmp_path / "ledger.csv", tmp_path / "ledger.png"
    outcome = CliRunner().invoke(main, ["vehicle", "ledger", "--cycle", "hwfet", "--out", str(out), "--plot", str(picture)])
    assert outcome.exit_code == 0, outcome.output
    assert "closure" in outcome.output and "body.drag" in outcome.output
    assert out.read_text().splitlines()[0] == "part,element,category,energy_j"
    assert picture.stat().st_size > 10_000


def test_the_ledger_of_a_run_off_its_trace_says_so(tmp_path):
    """The sedan falls behind US06's hardest acceleration (docs/vehicles.md; the procedure's
    measured run starts after its preparation run): the ledger is still printed and written, and
    the command exits 1 naming the miss."""
    out = tmp_path / "us06.csv"
    outcome = CliRunner().invoke(main, ["vehicle", "ledger", "--cycle", "us06", "--out", str(out)])
    assert outcome.exit_code == 1, outcome.output
    assert "closure" in outcome.output and "did not follow us06" in outcome.output and "m/s off at t = " in outcome.output
    assert out.read_text().splitlines()[0] == "part,element,category,energy_j"
