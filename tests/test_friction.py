"""Stick–slip friction (equations/friction.py) against the closed-form two-inertia solutions.

Slipping forward, J1 ω1' = T1 − Tc and J2 ω2' = Tc − T2, so the slip s = ω1 − ω2 falls linearly,
s(t) = w10 − a t with a = (Tc − T1)/J1 + (Tc − T2)/J2: the clutch locks at t_lock = w10/a, having
dissipated Tc·w10·t_lock/2. Locked, both turn at one speed and the clutch holds
(J2 T1 + J1 T2)/(J1 + J2); it slips again when that exceeds Tc.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.graph import I, One, R, Se, Zero, BondGraph, state

J1, J2, T1, T2, TC, W10 = 1.0, 2.0, 10.0, 2.0, 20.0, 50.0
A = (TC - T1) / J1 + (TC - T2) / J2
T_LOCK = W10 / A
T_STEP, T2_STEP = 6.0, 55.0  # a load step that the clutch cannot hold


def clutch_graph(*, load="-T2 if t < t_step else -T2b"):
    graph = BondGraph.from_parts("clutch", [
        Se("motor", "T1"), One("a"), I("J1", inertia="J1v", p0="J1v*w10"), Zero("c"), R("clutch", friction="Tc"),
        One("b"), I("J2", inertia="J2v"), Se("load", load)],
        [("motor", "a"), ("a", "J1"), ("a", "c"), ("c", "clutch"), ("c", "b"), ("b", "J2"), ("load", "b")],
        parameters={"T1": T1, "T2": T2, "T2b": T2_STEP, "t_step": T_STEP, "J1v": J1, "J2v": J2, "Tc": TC,
                    "w10": W10})
    # quadratures of the powers, integrated by the solver: what the clutch dissipated, what the sources gave
    graph.add_signal(state("dissipated", der="clutch.e*clutch.f"))
    graph.add_signal(state("supplied", der="motor.e*motor.f + load.e*load.f"))
    return graph


@pytest.mark.parametrize("method, tolerance, energy", [("rk4", 1e-9, 1e-9), ("euler-si", 1e-9, 1e-3),
                                                       ("RK45", 1e-7, 1e-7), ("LSODA", 1e-6, 1e-6),
                                                       ("Radau", 1e-6, 1e-6)])
def test_lock_time_and_slip_energy_match_the_closed_form(method, tolerance, energy):
    """(The slip is linear in time, so even the first-order Euler step locks exactly; its
    quadrature of the dissipated power is first order.)"""
    result = powerbond.Model(clutch_graph(load="-T2")).simulate(4.0, method=method, dt=1e-3, output_dt=0.01,
                                                                 rtol=1e-10, atol=1e-12)
    (lock,) = result.event_times("clutch.lock")
    assert lock == pytest.approx(T_LOCK, abs=tolerance * 10)
    after = result.t > lock + 1e-6
    assert np.all(result["clutch.stuck"][after] == 1.0)
    assert result["dissipated"][-1] == pytest.approx(TC * W10 * T_LOCK / 2, rel=energy)
    hold = (J2 * T1 + J1 * T2) / (J1 + J2)
    assert np.allclose(result["clutch.e"][after], hold, rtol=1e-9)


def test_locked_phase_holds_zero_slip_and_a_torque_step_unlocks_it():
    result = powerbond.Model(clutch_graph()).simulate(9.0, method="rk4", dt=1e-3, output_dt=0.005)
    names = [name for _, name in result.events]
    assert names == ["clutch.start", "clutch.lock", "clutch.unlock_forward"]  # one event per mode change, no chatter
    (unlock,) = result.event_times("clutch.unlock_forward")
    # the hold needed after the step, (J2 T1 + J1 T2b)/(J1 + J2) = 25, is above the capacity
    hold_after = (J2 * T1 + J1 * T2_STEP) / (J1 + J2)
    assert hold_after > TC
    assert unlock == pytest.approx(T_STEP, abs=1e-9)
    locked = (result.t > T_LOCK + 1e-6) & (result.t < T_STEP - 1e-6)
    slip = result["J1.f"] - result["J2.f"]
    assert np.max(np.abs(slip[locked])) < 1e-9
    # slipping again: the slip grows at (T1 − Tc)/J1 − (Tc − T2b)/J2 from zero
    t = result.t[result.t > T_STEP + 1e-3]
    rate = (T1 - TC) / J1 - (TC - T2_STEP) / J2
    assert np.allclose(slip[result.t > T_STEP + 1e-3], rate * (t - T_STEP), atol=1e-8)


def test_energy_balance_closes_through_slip_lock_and_unlock():
    result = powerbond.Model(clutch_graph()).simulate(9.0, method="rk4", dt=1e-3, output_dt=0.01)
    kinetic = result["J1.p"] ** 2 / (2 * J1) + result["J2.p"] ** 2 / (2 * J2)
    balance = result["supplied"] - (kinetic - kinetic[0]) - result["dissipated"]
    assert np.max(np.abs(balance)) < 1e-8 * kinetic[0]
    assert np.all(np.diff(result["dissipated"]) >= -1e-12)  # a friction element never gives energy back


def test_a_coulomb_brake_stops_a_flywheel_and_holds_it_without_chatter():
    graph = BondGraph.from_parts("brake", [One("shaft"), I("wheel", inertia=2.0, p0=2.0 * 30.0),
                                           R("brake", friction=12.0), Se("drive", "5*sin(t)")],
                                 [("shaft", "wheel"), ("shaft", "brake"), ("drive", "shaft")])
    result = powerbond.Model(graph).simulate(20.0, method="RK45", output_dt=0.01, rtol=1e-9, atol=1e-12)
    # slipping forward: 2 ω' = 5 sin t − 12 → ω = 30 + (5(1 − cos t) − 12 t)/2
    (stop,) = result.event_times("brake.lock")
    from scipy.optimize import brentq

    expected = brentq(lambda t: 30 + (5 * (1 - math.cos(t)) - 12 * t) / 2, 4.0, 6.0)
    assert stop == pytest.approx(expected, abs=1e-6)
    assert [name for _, name in result.events] == ["brake.start", "brake.lock"]  # |5 sin t| < 12 holds it
    stopped = result.t > stop + 1e-6
    assert np.max(np.abs(result["wheel.f"][stopped])) < 1e-9
    assert np.allclose(result["brake.e"][stopped], 5 * np.sin(result.t[stopped]), atol=1e-9)


def test_a_freewheel_runs_free_backward_locks_when_the_driver_catches_up_and_releases():
    graph = BondGraph.from_parts("freewheel", [
        Se("rider", "8 if t < 6 else -8"), One("a"), I("crank", inertia=0.5), Zero("c"),
        R("hub", freewheel=0.0), One("b"), I("wheel", inertia=2.0, p0=2.0 * 10.0), R("drag", resistance=0.4)],
        [("rider", "a"), ("a", "crank"), ("a", "c"), ("c", "hub"), ("c", "b"), ("b", "wheel"), ("b", "drag")])
    result = powerbond.Model(graph).simulate(10.0, method="rk4", dt=1e-3, output_dt=0.01)
    names = [name for _, name in result.events]
    assert names == ["hub.start", "hub.lock", "hub.unlock_backward"]
    # free: crank ω = 16 t, wheel ω = 10 exp(−0.2 t); they meet where 16 t = 10 exp(−0.2 t)
    from scipy.optimize import brentq

    meet = brentq(lambda t: 16 * t - 10 * math.exp(-0.2 * t), 0.0, 2.0)
    (lock,) = result.event_times("hub.lock")
    assert lock == pytest.approx(meet, abs=1e-9)
    (release,) = result.event_times("hub.unlock_backward")
    assert release == pytest.approx(6.0, abs=1e-9)  # the rider's torque reverses: the hub cannot pull back
    assert np.all(result["hub.e"][(result.t > lock + 1e-6) & (result.t < 6.0)] > 0)


def test_friction_needs_an_inertia_to_hold():
    graph = BondGraph.from_parts("bad", [
        Se("push", 1.0), One("j"), R("pad", friction=2.0), R("damper", resistance=1.0)],
        [("push", "j"), ("j", "pad"), ("j", "damper")])
    with pytest.raises(powerbond.ModelError, match="pad"):
        powerbond.Model(graph).equations()


def test_two_clutches_in_series_lock_one_after_the_other():
    """J1 (30 rad/s, driven by 10 N m) -A(15 N m)- J2 -B(8 N m)- J3 (2 kg m², load 1 N m), by hand:
    B cannot hold at the start (it would need 10.33 N m), so both slip: w1' = −5, w2' = 15 − 8 = 7,
    w3' = 3.5 → A locks at 2.5 s; then J1 + J2 gain 1 rad/s² → B locks at 6 s; then all gain 2.25
    rad/s², A holding 10 − 2.25 = 7.75 N m and B 1 + 2·2.25 = 5.5 N m."""
    graph = BondGraph.from_parts("two_clutches", [
        Se("motor", 10.0), One("a"), I("J1", inertia=1.0, p0=30.0), Zero("c1"), R("A", friction=15.0),
        One("b"), I("J2", inertia=1.0), Zero("c2"), R("B", friction=8.0), One("d"), I("J3", inertia=2.0),
        Se("load", -1.0)],
        [("motor", "a"), ("a", "J1"), ("a", "c1"), ("c1", "A"), ("c1", "b"), ("b", "J2"), ("b", "c2"),
         ("c2", "B"), ("c2", "d"), ("d", "J3"), ("load", "d")])
    result = powerbond.Model(graph).simulate(10.0, method="rk4", dt=1e-3, output_dt=0.01)
    assert [name for _, name in result.events] == ["A.start", "B.start", "A.lock", "B.lock"]
    assert result.event_times("A.lock") == pytest.approx([2.5], abs=1e-9)
    assert result.event_times("B.lock") == pytest.approx([6.0], abs=1e-9)
    assert result["J3.f"][-1] == pytest.approx(21.0 + 4 * 2.25, abs=1e-9)
    assert result["A.e"][-1] == pytest.approx(7.75) and result["B.e"][-1] == pytest.approx(5.5)


BRAKE_AT_REST = """
name: brake_at_rest
parameters: {J: 1.0, T_max: 10}
signals:
  cap: T_max*clamp(t - 1, 0, 1)
elements:
  hub: {type: '1'}
  flywheel: {type: I, inertia: J}
  brake: {type: R, friction: cap}
  push: {type: Se, effort: "3*(t > 2.5)*(t < 3.5)"}
bonds:
  - [hub, flywheel]
  - [hub, brake]
  - [push, hub]
"""

CAPACITY_DROPPED = """
name: capacity_dropped
parameters: {J: 2.0}
discrete:
  cap: 10
events:
  release: {when: t - 1, do: {cap: 0}}
elements:
  hub: {type: '1'}
  flywheel: {type: I, inertia: J}
  brake: {type: R, friction: cap}
  push: {type: Se, effort: 5}
bonds:
  - [hub, flywheel]
  - [hub, brake]
  - [push, hub]
"""


@pytest.mark.parametrize("method", ["rk4", "euler-si", "LSODA"])
def test_a_brake_applied_to_a_wheel_at_rest_holds_it(method):
    """Zero capacity at rest starts slipping (nothing to hold); when the capacity rises the lock
    must fire although the slip leaves exactly zero, so a push below the capacity moves nothing."""
    from powerbond.modelfile import loads_graph

    graph, _ = loads_graph(BRAKE_AT_REST)
    result = powerbond.Model(graph).simulate(5.0, method=method, dt=0.01, output_dt=0.05)
    assert np.max(np.abs(result["flywheel.f"])) < 1e-9
    assert [name for _, name in result.events] == ["brake.start", "brake.lock"]


@pytest.mark.parametrize("method", ["rk4", "euler-si", "LSODA"])
def test_a_capacity_dropped_by_an_event_lets_go_at_once(method):
    """Stuck under 5 N m against 10 N m; an event sets the capacity to 0 at t = 1: it unlocks at that
    instant and the flywheel accelerates at 5 / J: w = 2.5 (t − 1)."""
    from powerbond.modelfile import loads_graph

    graph, _ = loads_graph(CAPACITY_DROPPED)
    result = powerbond.Model(graph).simulate(2.0, method=method, dt=0.01, output_dt=0.05)
    assert (1.0, "brake.unlock_forward") in [(round(t, 9), name) for t, name in result.events]
    t = np.asarray(result.t)
    assert np.allclose(np.asarray(result["flywheel.f"]), 2.5 * np.maximum(t - 1.0, 0.0), atol=1e-6)


def test_the_equations_text_names_the_friction_events_rules():
    text = powerbond.load(Path(__file__).parent.parent / "examples" / "clutch.yaml").equations_text()
    assert "event clutch.lock when" in text and "rises from 0 or through it" in text
    assert "or is above 0 after another event" in text


SLIP_REVERSED = """
name: slip_reversed
elements:
  a: {type: '1'}
  J1: {type: I, inertia: 1.0, p0: 20.0}
  b: {type: '1'}
  J2: {type: I, inertia: 1.0, p0: 0.0}
  c_in: {type: '0'}
  c_out: {type: '0'}
  slip: {type: '1'}
  clutch: {type: R, friction: 5.0}
bonds:
  - [a, J1]
  - [b, J2]
  - [a, c_in]
  - [c_in, slip]
  - [slip, clutch]
  - [c_in, c_out]
  - [c_out, b]
events:
  kick: {when: t - 0.5, do: {J2.p: 30}}
"""


@pytest.mark.parametrize("method, backend", [("rk4", "auto"), ("rk4", "python"), ("euler-si", "auto"),
                                             ("LSODA", "auto")])
def test_a_slip_an_event_turns_against_the_friction_reverses_it_at_once(method, backend):
    """Slipping forward (20 → 15 rad/s of slip at 10 rad/s², 5 N m on two 1 kg m² inertias), an event
    at t = 0.5 sets J2 to 30 rad/s: the slip is −12.5 while the friction still slips forward. It must
    turn at that instant (without it the friction drove the slip: −269 J, the speeds running apart to
    5 and 42.5 rad/s) and lock at t = 0.5 + 12.5/10 = 1.75 s at the common speed 47.5/2 = 23.75 rad/s,
    having dissipated 5 (20 + 15)/2 · 0.5 + 5 · 12.5/2 · 1.25 = 82.8125 J."""
    from powerbond.modelfile import loads_graph

    graph, _ = loads_graph(SLIP_REVERSED)
    result = powerbond.Model(graph).simulate(3.0, method=method, dt=1e-3, output_dt=1e-2, backend=backend,
                                             activity="energy")
    names = [(round(t, 6), name) for t, name in result.events]
    assert (0.5, "clutch.reverse") in names and (1.75, "clutch.lock") in names
    assert float(result["J1.f"][-1]) == pytest.approx(23.75, abs=1e-6)
    assert float(result["J2.f"][-1]) == pytest.approx(23.75, abs=1e-6)
    assert float(result["energy:clutch"][-1]) == pytest.approx(82.8125, rel=1e-3 if method == "euler-si" else 1e-6)


OMEGA = 4 * math.pi   # the drive's 2 Hz [rad/s]; its amplitude 3 OMEGA swings the slip 1 + 3 sin(OMEGA t)
OPEN_CLUTCH = f"""
name: open_clutch
parameters:
  A: {3 * OMEGA!r}
  w: {OMEGA!r}
  Tc: 50.0
  t_e: 0.875             # the capacity rises from here over 50 ms; the slip is then 1 - 3 = -2 rad/s
elements:
  drive: {{type: Se, effort: A*cos(w*t)}}
  a: {{type: '1'}}
  J1: {{type: I, inertia: 1.0, p0: 1.0}}
  b: {{type: '1'}}
  J2: {{type: I, inertia: 1.0, p0: 0.0}}
  c_in: {{type: '0'}}
  c_out: {{type: '0'}}
  slip: {{type: '1'}}
  clutch: {{type: R, friction: "Tc*clamp((t - t_e)/0.05, 0, 1)"}}
bonds:
  - [drive, a]
  - [a, J1]
  - [b, J2]
  - [a, c_in]
  - [c_in, slip]
  - [slip, clutch]
  - [c_in, c_out]
  - [c_out, b]
"""


@pytest.mark.parametrize("method, backend", [("rk4", "auto"), ("ros2", "auto"), ("ros2", "python"),
                                             ("euler-si", "auto"), ("LSODA", "auto")])
def test_an_open_clutch_crosses_zero_slip_without_events_and_engages_against_its_direction(method, backend):
    """No capacity until t_e: J1 runs alone, w1 = 1 + 3 sin(w t), J2 stands, and the slip crosses zero
    six times — no effort changes there, so no event is located (docs/conventions.md §6). At t_e the
    slip is -2 rad/s against the direction the start gave it (+1): engage turns the direction as the
    capacity rises, so the clutch dissipates from the first instant (without engage it would drive
    the slip apart: negative power), then locks. Throughout, the angular momentum is the drive's
    impulse, J1 w1 + J2 w2 = 1 + (A/w) sin(w t), and the clutch's energy is the drive's work less the
    kinetic energy gained."""
    from powerbond.modelfile import loads_graph

    graph, _ = loads_graph(OPEN_CLUTCH)
    result = powerbond.Model(graph).simulate(2.0, method=method, dt=1e-3, output_dt=1e-3, backend=backend,
                                             activity="energy", rtol=1e-10, atol=1e-12)
    t = np.asarray(result.t)
    names = [name for _, name in result.events]
    assert names[:2] == ["clutch.start", "clutch.engage"] and "clutch.lock" in names
    (engage,) = result.event_times("clutch.engage")
    assert 0.875 < engage < 0.876
    assert min(result.event_times("clutch.lock")) > engage
    w1, w2 = np.asarray(result["J1.f"]), np.asarray(result["J2.f"])
    before = t <= 0.875
    tolerance = {"rk4": 1e-6, "LSODA": 1e-5, "ros2": 2e-3}.get(method, 5e-2)   # euler-si: first order
    assert np.allclose(w1[before], 1 + 3 * np.sin(OMEGA * t[before]), atol=tolerance)
    assert np.max(np.abs(w2[before])) < 1e-12
    assert np.allclose(w1 + w2, 1 + 3 * np.sin(OMEGA * t), atol=tolerance)
    power = np.asarray(result["clutch.e"]) * (w1 - w2)
    assert np.min(power) > -1e-9
    dissipated = np.asarray(result["energy:clutch"])
    assert np.all(np.diff(dissipated) >= -1e-12)
    kinetic = 0.5 * (w1**2 + w2**2) - 0.5
    assert dissipated[-1] > 0.5
    if method == "euler-si":   # its quadratures are forward Euler (§8): first order, not a balance
        return
    supplied = -np.asarray(result["energy:drive"])   # a source's energy counts what went into it (§1)
    assert np.max(np.abs(supplied - kinetic - dissipated)) < tolerance
    locked = t > max(result.event_times("clutch.lock")) + 1e-6
    assert np.max(np.abs((w1 - w2)[locked])) < 1e-8
