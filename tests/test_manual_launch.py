"""The manual sedan (sedan_manual.yaml: clutch.yaml, gearbox_manual.yaml, driver_manual.yaml) on seed
002's acceleration test — at rest with the engine idling, the clutch taken up at t = 2 s, full
throttle through the gears — against hand references: the clutch's capacity 2 mu F r_m, its energy
T x slip, the synchroniser's closed forms (time, momentum, ½ J_red Δw²) on a two-inertia rig, exact
kinematics while locked, a quasi-static 0–100 km/h estimate from the published engine rating, and
the power balance and energy ledger of the whole car."""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

import powerbond
from powerbond.vehicles.ledger import ENERGY, ledger
from powerbond.vehicles.slots import SLOTS, load_vehicle, slot_problems

VEHICLES = Path(powerbond.__file__).parent / "vehicles"
VEHICLE = VEHICLES / "sedan_manual.yaml"
PARTS = VEHICLES / "parts"


@pytest.fixture(scope="module")
def launch():
    """The launch as the file runs it (RK4, 1 ms, 40 s), with every element's ∫P dt."""
    model = load_vehicle(VEHICLE)
    return model, model.simulate(activity="energy")


def _column(result, name):
    return np.asarray(result[name], dtype=float)


def _sequence(values):
    """The values in the order they come, each run of equal values once."""
    values = np.asarray(values).astype(int)
    return [int(x) for k, x in enumerate(values) if k == 0 or x != values[k - 1]]


def _stuck_runs(result, name):
    """(first, last) sample indices of each stretch where friction element ``name`` is stuck."""
    stuck = _column(result, f"{name}.stuck") > 0.5
    edges = np.flatnonzero(np.diff(stuck.astype(int))) + 1
    runs = np.split(np.arange(len(stuck)), edges)
    return [(run[0], run[-1]) for run in runs if stuck[run[0]]]


def test_the_manual_sedan_fills_every_slot_with_five_gears():
    tree = yaml.safe_load(VEHICLE.read_text(encoding="utf-8"))
    assert slot_problems(tree, str(VEHICLE)) == []
    assert set(SLOTS) <= set(tree["submodels"])
    gearbox = yaml.safe_load((PARTS / "gearbox_manual.yaml").read_text(encoding="utf-8"))
    assert [gearbox["parameters"][f"r{k}"] for k in range(1, 6)] == [3.545, 2.048, 1.346, 0.971, 0.763]
    assert "r6" not in gearbox["parameters"]


def test_the_clutch_capacity_is_two_faces_of_uniform_wear(launch):
    """T_c,max = 2 mu F r_m, r_m = (r_o + r_i)/2: 2 x 0.30 x 5000 N x 0.09375 m = 281.25 N m,
    1.64 x the engine's 171 N m; the capacity follows the pedal, clamped to 0..1."""
    model, result = launch
    v = model.parameter_values()
    assert v["converter.T_c_max"] == pytest.approx(2 * 0.30 * 5000 * (0.1125 + 0.075) / 2, rel=1e-12)
    assert v["converter.T_c_max"] == pytest.approx(281.25, rel=1e-12)
    pedal = _column(result, "clutch")
    assert np.allclose(_column(result, "converter.capacity"), 281.25 * np.clip(pedal, 0, 1), rtol=1e-12, atol=1e-9)


def test_before_the_launch_the_car_stands_still_and_the_engine_idles(launch):
    """t < 2 s: 1st gear, clutch open (zero capacity), throttle closed — nothing reaches the wheels,
    and the idle-speed controller holds its target w_idle = 83.8 rad/s (800 rpm)."""
    model, result = launch
    t = _column(result, "t")
    before = t < 2.0
    assert np.max(np.abs(_column(result, "vehicle_speed")[before])) < 1e-6
    assert np.max(np.abs(_column(result, "wheel_left.inertia.f")[before])) < 1e-6
    assert np.all(_column(result, "gear")[before] == 1)
    assert np.all(_column(result, "converter.capacity")[before] == 0)
    assert np.all(_column(result, "throttle")[before] == 0)
    w_idle = model.parameter_values()["engine.w_idle"]
    settled = (t > 1.5) & before
    assert np.max(np.abs(_column(result, "engine_speed")[settled] - w_idle)) < 0.03 * w_idle
    assert np.all(_column(result, "clutch_slip")[before] > 0)      # the engine turns, the disc does not


def test_the_clutch_slips_from_the_launch_and_locks_once_per_engagement(launch):
    """It slips from t = 2 s (engine faster than the disc) until it locks; it then holds the slip
    where the lock left it (zero to the event location's tolerance) until the next shift opens it:
    one lock per engagement (the launch and four shifts), one unlock per shift, no chatter."""
    _, result = launch
    t, slip = _column(result, "t"), _column(result, "clutch_slip")
    runs = _stuck_runs(result, "converter.plates")
    assert len(runs) == 5
    first_lock = t[runs[0][0]]
    assert 2.0 < first_lock < 3.5
    assert np.all(slip[(t >= 2.0) & (t < first_lock)] > 0)
    for a, b in runs:
        assert np.max(np.abs(slip[a:b + 1])) < 1e-8                       # rad/s, at engine speeds ~600
        assert np.ptp(slip[a:b + 1]) < 1e-9                               # held where it locked
    shifts = result.event_times("driver.shift")
    for (a, _), (_, b), shift in zip(runs[1:], runs[:-1], shifts):
        assert t[b] < shift + 0.2 < t[a]                                  # open over each shift


def test_the_driver_shifts_one_to_five_at_5800_rpm_and_the_synchroniser_follows(launch):
    """Each shift starts when the engine passes w_shift; the lever reaches the next gear t_select
    later (gearbox `select`), the old dog teeth are out t_dog after that (`neutral`: the new ratio,
    the cone takes hold), and the teeth go in when the cone has matched the speeds (`engage`)."""
    model, result = launch
    v = model.parameter_values()
    gear = _column(result, "gear")
    assert _sequence(gear) == [1, 2, 3, 4, 5]
    assert np.all(np.diff(gear) >= 0)
    shifts = np.array(result.event_times("driver.shift"))
    selects = np.array(result.event_times("gearbox.select"))
    neutrals = np.array(result.event_times("gearbox.neutral"))
    engages = np.array(result.event_times("gearbox.engage"))
    assert len(shifts) == len(selects) == len(neutrals) == len(engages) == 4
    assert np.allclose(selects - shifts, v["driver.t_select"], atol=1e-9)
    assert np.allclose(neutrals - selects, v["gearbox.t_dog"], atol=1e-9)
    assert np.all((engages > neutrals) & (engages < shifts + v["driver.t_shift"]))   # before the clutch is back
    t, w = _column(result, "t"), _column(result, "engine_speed")
    assert np.allclose(np.interp(shifts, t, w), v["driver.w_shift"], rtol=2e-3)     # sampled every 10 ms
    ratios = [v[f"gearbox.r{k}"] for k in range(1, 6)]
    assert np.allclose(_column(result, "gearbox.ratio"), np.array(ratios)[gear.astype(int) - 1], rtol=1e-15)


def test_locked_the_engine_turns_with_the_wheels_by_ratio_times_final_drive(launch):
    """Clutch and dog teeth stuck: engine = clutch facings exactly, gearbox input = ratio x output
    shaft exactly, and through the compliant parts exactly
        w_engine - i (w_left + w_right)/2 = dθ_damper/dt + i (dθ_left + dθ_right)/2,   i = ratio R_FD
    (the clutch damper's and the half shafts' twist rates), which average out: the engine turns at
    ratio x R_FD x the wheels' speed."""
    model, result = launch
    R_FD = model.parameter_values()["final_drive.R_FD"]
    both = (_column(result, "converter.plates.stuck") > 0.5) & (_column(result, "gearbox.dog.stuck") > 0.5)
    both &= _column(result, "t") > 2.0
    assert both.mean() > 0.8
    engine, facings = _column(result, "engine_speed"), _column(result, "converter.facings_inertia.f")
    hub, output = _column(result, "converter.disc_inertia.f"), _column(result, "gearbox.output_inertia.f")
    assert np.max(np.abs(engine - facings)[both]) < 1e-8
    i = _column(result, "gearbox.ratio") * R_FD
    assert np.max(np.abs(hub - i / R_FD * output)[both]) < 1e-5
    wheels = (_column(result, "wheel_left.inertia.f") + _column(result, "wheel_right.inertia.f")) / 2
    twist = _column(result, "converter.damper_springs.f") + i * (
        _column(result, "final_drive.shaft_left.f") + _column(result, "final_drive.shaft_right.f")) / 2
    assert np.max(np.abs(engine - i * wheels - twist)[both]) < 1e-5
    assert np.mean(np.abs(twist[both])) < 2e-3 * np.mean(engine[both])


def test_the_clutch_energy_is_its_torque_times_its_slip(launch):
    """Slipping, the clutch passes exactly its capacity: its heat ∫P dt (integrated in the loop) is
    ∫ T_c |slip| dt from the sampled capacity and slip, and over a stretch at full capacity it is
    T_c,max x ∫ slip dt with the hand capacity 281.25 N m."""
    _, result = launch
    t, slip = _column(result, "t"), _column(result, "clutch_slip")
    capacity, stuck = _column(result, "converter.capacity"), _column(result, "converter.plates.stuck") > 0.5
    heat = _column(result, ENERGY + "converter.plates")
    sliding = np.where(stuck, 0.0, capacity * np.abs(slip))
    assert np.trapezoid(sliding, t) == pytest.approx(heat[-1], rel=0.01)
    # the 1-2 shift's re-engagement: the pedal is fully up from shift + t_shift + t_close until the lock
    shift = result.event_times("driver.shift")[0]
    lock = t[_stuck_runs(result, "converter.plates")[1][0]]
    full = (t >= shift + 0.7 + 0.01) & (t < lock - 0.01)
    assert full.sum() >= 2 and np.all(capacity[full] == 281.25)
    a, b = np.flatnonzero(full)[[0, -1]]
    assert heat[b] - heat[a] == pytest.approx(281.25 * np.trapezoid(slip[a:b + 1], t[a:b + 1]), rel=2e-3)
    assert np.all(np.diff(heat) > -1e-6)         # it only ever heats (a stuck clutch's residual slip aside)


def test_no_friction_element_drives_its_own_slip(launch):
    """Every friction element's power e·f >= 0 (up to the residual slip of a stuck element):
    a clutch, dog or cone that slips the wrong way would deliver energy."""
    _, result = launch
    for name in ("converter.plates", "gearbox.dog", "gearbox.synchro", "gearbox.drag", "wheel_left.brakes"):
        assert np.min(_column(result, f"{name}.power")) > -1e-3, name


def test_power_balance_and_energy_ledger_close(launch):
    """Σ one-port powers = 0 at every sample (round-off); the ledger (fuel = combustion heat + losses
    + stored + potential, stored energies from the states) closes to 1e-6 of the fuel energy; the
    gearbox's spin losses and the cones' heat show up as gearbox losses."""
    model, result = launch
    scale = max(float(np.max(np.abs(result[n]))) for n in result.columns() if n.endswith(".power"))
    assert np.max(np.abs(result.power_balance())) < 1e-9 * scale
    book = ledger(model, result)
    assert abs(book.closure) < 1e-4
    losses = {e.element: e.energy for e in book.entries if e.category == "loss"}
    assert losses["gearbox.drag"] > 0 and losses["gearbox.synchro"] > 0 and losses["converter.plates"] > 0


def _quasi_static_0_100(*, w_launch=345.0, gap=0.5, w_shift=607.4):
    """0–100 km/h of a rigid point-mass car (no tyre slip) on the Optra 2.0's published rating,
    a parabola through 171 N m at 4000 rpm and 89 kW (157.4 N m) at 5400 rpm, less the gearbox's
    spin loss; the engine held at w_launch while the clutch slips off the line, `gap` seconds without
    drive at each shift; the body's road load and every rotating inertia reflected per gear."""
    r_w, R_FD, ratios = 0.305, 3.945, (3.545, 2.048, 1.346, 0.971, 0.763)
    m, J_nd, J_w, J_e, J_out = 1300.0, 1.6, 2 * 0.9, 0.18 + 0.015, 0.02
    F_0, F_2 = 0.010 * 0.42 * 1300 * 9.81 + 2 * 0.010 * 3700, 0.5 * 1.2 * 0.33 * 2.1
    v, t, gear, coast, dt = 0.0, 0.0, 0, 0.0, 1e-3
    while v < 100 / 3.6:
        i = ratios[gear] * R_FD
        m_eq = m + (J_nd + J_w) / r_w ** 2 + J_out * (R_FD / r_w) ** 2
        if coast > 0:
            force, coast = 0.0, coast - dt
        elif v * i / r_w >= w_shift:
            gear, coast = gear + 1, gap
            continue
        else:
            w = max(v * i / r_w, w_launch)
            rpm = w * 30 / math.pi
            torque = 171 - 13.6 / 1400 ** 2 * (rpm - 4000) ** 2 - (1.5 + 0.005 * w)
            force, m_eq = torque * i / r_w, m_eq + J_e * (i / r_w) ** 2
        v += (force - F_0 - F_2 * v * v) / m_eq * dt
        t += dt
    return t


def test_zero_to_100_kmh_is_near_the_hand_estimate_and_the_rating(launch):
    """Hand estimate (_quasi_static_0_100): 10.5 s — the launch at 3300 rpm with the engine's
    full-load torque reaching the wheels, 1st to 5800 rpm (47 km/h), 0.5 s without drive per shift
    (throttle off over 50 ms, clutch back in from 0.4 to 0.7 s), 2nd to 81 km/h, 3rd. The model
    launches a little faster: its clutch passes up to 1.6 x the engine's torque while the flywheel
    gives up its speed, so within 10 % below or above. Published: Chevrolet Lacetti 1.8 (90 kW,
    five-speed manual) 9.5 s (autozine.nl, the 2004 press data); Optra 2.0 manual about 10–11 s."""
    _, result = launch
    t, v = _column(result, "t"), _column(result, "vehicle_speed")
    k = int(np.argmax(v >= 100 / 3.6))
    t_100 = t[k - 1] + (100 / 3.6 - v[k - 1]) * (t[k] - t[k - 1]) / (v[k] - v[k - 1]) - 2.0
    reference = _quasi_static_0_100()
    assert 10.0 < reference < 11.0
    assert t_100 == pytest.approx(reference, rel=0.10)
    assert 9.0 < t_100 < 12.0


RIG = """
name: synchro_rig
parameters: {{J_in: 0.015, J_v: 2.0, w_in0: {w_in0}}}
signals:
  command: "{command}"
elements:
  input: {{type: '1'}}
  input_inertia: {{type: I, inertia: J_in, p0: J_in*w_in0}}
  load: {{type: '1'}}
  load_inertia: {{type: I, inertia: J_v, p0: J_v*w_in0/3.545}}
submodels:
  gearbox: {{file: {part}, parameters: {{T_drag: 0, c_drag: 0}}, signals: {{gear_command: command}}}}
bonds:
  - [input, input_inertia]
  - [input, gearbox.input]
  - [gearbox.output, load]
  - [load, load_inertia]
"""


def _rig(tmp_path, *, w_in0, command):
    path = tmp_path / "rig.yaml"
    path.write_text(RIG.format(w_in0=w_in0, command=command, part=PARTS / "gearbox_manual.yaml"), encoding="utf-8")
    model = powerbond.load(path)
    return model, model.simulate(1.0, method="rk4", dt=1e-4, output_dt=1e-3, activity="energy")


def test_the_synchroniser_matches_the_speeds_with_its_cone_torque(tmp_path):
    """An input inertia J_in (turning at w_in0 in 1st) and a load J_v, the gearbox between them, no
    spin loss; up to 2nd at 0.2 s, back to 1st at 0.6 s. With the cone's torque T_s on the slip s
    between the new gear's wheel (J_g = J_in r^2 at the output) and the output (J_o = J_out + J_v):
      s(t) = s0 - T_s (1/J_g + 1/J_o) t: the teeth go in after (|s0| + w_margin) / (T_s (1/J_g + 1/J_o));
      momentum kept: w_out = (J_g w_in/r + J_o w_out0) / (J_g + J_o);
      the cone's heat ½ J_g J_o / (J_g + J_o) s0^2 (less the margin's ½ ... w_margin^2)."""
    model, result = _rig(tmp_path, w_in0=600.0, command="1 if t < 0.2 else (2 if t < 0.6 else 1)")
    v = model.parameter_values()
    T_s, margin, r1, r2 = v["gearbox.T_sync"], v["gearbox.w_margin"], v["gearbox.r1"], v["gearbox.r2"]
    J_o = v["gearbox.J_out"] + v["J_v"]
    neutral, engage = result.event_times("gearbox.neutral"), result.event_times("gearbox.engage")
    assert neutral == pytest.approx([0.2 + v["gearbox.t_dog"], 0.6 + v["gearbox.t_dog"]], abs=1e-12)
    t, heat = _column(result, "t"), _column(result, ENERGY + "gearbox.synchro")
    w_in, w_out = 600.0, 600.0 / r1
    for k, (r, t_n, t_e) in enumerate(zip((r2, r1), neutral, engage)):
        J_g = v["J_in"] * r ** 2
        s0 = w_in / r - w_out
        rate = T_s * (1 / J_g + 1 / J_o)
        assert t_e - t_n == pytest.approx((abs(s0) + margin) / rate, rel=1e-6)
        w_common = (J_g * w_in / r + J_o * w_out) / (J_g + J_o)
        after = np.searchsorted(t, t_e + 0.05)
        assert _column(result, "load_inertia.f")[after] == pytest.approx(w_common, rel=1e-9)
        assert _column(result, "input_inertia.f")[after] == pytest.approx(w_common * r, rel=1e-9)
        assert abs(_column(result, "gearbox.slip")[after]) < 1e-6
        before, end = np.searchsorted(t, t_n - 0.005), np.searchsorted(t, t_e + 0.005)
        J_red = J_g * J_o / (J_g + J_o)
        assert heat[end] - heat[before] == pytest.approx(0.5 * J_red * (s0 ** 2 - margin ** 2), rel=1e-6)
        w_in, w_out = w_common * r, w_common
    assert _sequence(_column(result, "gearbox.gear")) == [1, 2, 1]
    assert np.max(np.abs(result.power_balance())) < 1e-9 * 600.0 * T_s


def test_at_rest_the_lever_goes_straight_into_gear(tmp_path):
    """Standing still nothing needs synchronising: the gear follows the lever at once (also a lever
    in 3rd at t = 0), the teeth stay in and the cone does no work."""
    model, result = _rig(tmp_path, w_in0=0.0, command="3 if t < 0.5 else 2")
    assert [name for _, name in result.events if name.startswith("gearbox.") and "dog" not in name] == \
        ["gearbox.select", "gearbox.select"]
    assert result.event_times("gearbox.select")[0] < 1e-9
    gear, t = _column(result, "gearbox.gear"), _column(result, "t")
    assert np.all(gear[(t > 0) & (t < 0.5)] == 3) and np.all(gear[t > 0.5] == 2)
    assert np.all(_column(result, "gearbox.dog.stuck") == 1)
    assert np.max(np.abs(_column(result, ENERGY + "gearbox.synchro"))) == 0
