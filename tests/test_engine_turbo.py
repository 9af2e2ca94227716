"""Seed 002's turbocharged 1.8 L engine (engine_turbo.yaml) on examples/engine_turbo_dyno.py's dyno:
the steady state at full load against its laws by hand (the cylinders' filling, torque and exhaust,
the turbocharger's power balance, the boost controller at its target, the intercooler), the
rating it was calibrated to, turbo lag against the naturally aspirated engine, and idle."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import powerbond

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples"))
from engine_turbo_dyno import PARTS, RPM, dyno, full_load, tip_ins, torque_rise  # noqa: E402


@pytest.fixture(scope="module")
def steady(tmp_path_factory):
    """4000 rpm at full pedal, 15 s (the intercooler's 2 s lag settled)."""
    result = dyno(tmp_path_factory.mktemp("dyno"), rpm=4000, pedal=1.0, t_end=15.0, output_dt=0.5)
    values = powerbond.load(PARTS / "engine_turbo.yaml").parameter_values()
    return result, values


def last(result, name):
    return float(np.asarray(result[name])[-1])


def test_the_cylinders_fill_burn_and_push_out_by_their_laws(steady):
    """Speed-density filling W_a = eta_v p_m V_d w / (4 pi R T_m), the fuel W_a / 14.7, the torque
    eta_i Q W_f / w - FMEP V_d / (4 pi) - (p_3 - p_4) V_d / (4 pi) with seed 000's eta_i and FMEP,
    all from the logged pressures; the exhaust through the turbine and the wastegate is W_a + W_f,
    at T_3 = T_m + x_exh Q W_f / (c_pe (W_a + W_f))."""
    result, v = steady
    w, p_m, p_3 = 4000 * RPM, last(result, "engine.manifold_pressure"), last(result, "engine.exhaust_pressure")
    air = 0.95 * p_m * v["V_d"] * w / (4 * math.pi * 287.05 * v["T_m"])
    fuel = air / 14.7
    assert last(result, "engine.air_rate") == pytest.approx(air, rel=1e-9)
    assert last(result, "engine.fuel_rate") == pytest.approx(fuel, rel=1e-9)
    eta_i = 0.558 * (1 - 2.092 * w ** -0.36) - 0.015
    fmep = 0.456 * w ** 2 + 143.24 * w + 9.7e4 * math.tanh(w)
    torque = eta_i * v["Q_LHV"] * fuel / w - v["V_d"] / (4 * math.pi) * (fmep + p_3 - v["p_4"])
    assert last(result, "brake.e") == pytest.approx(torque, rel=1e-9)
    through = last(result, "engine.turbo.turbine_flow") + last(result, "engine.turbo.wastegate_flow")
    assert through == pytest.approx(air + fuel, rel=1e-6)
    t_3 = v["T_m"] + v["x_exh"] * v["Q_LHV"] * fuel / (v["c_pe"] * (air + fuel))
    assert last(result, "engine.exhaust_temperature") == pytest.approx(t_3, rel=1e-12)


def test_the_turbocharger_balances_and_the_boost_sits_at_its_target(steady):
    """P_t = P_c + b w² on the shaft; the wastegate's PI holds the boost at the full-pedal target
    (149 kPa below 4500 rpm) with the wastegate part open; the compressor's air leaves the
    intercooler at T_2 - 0.7 (T_2 - T_cool); the throttle, wide open, drops less than 1 kPa."""
    result, v = steady
    balance = last(result, "engine.turbo.turbine_power") - last(result, "engine.turbo.compressor_power")
    assert balance == pytest.approx(last(result, "engine.turbo.bearing_loss"), rel=1e-5)
    assert last(result, "engine.boost_pressure") == pytest.approx(149000, rel=1e-5)
    assert 0.05 < last(result, "engine.wastegate") < 0.95
    t_2 = last(result, "engine.turbo.compressor_outlet_temperature")
    assert last(result, "engine.cooler.temperature") == pytest.approx(t_2 - 0.7 * (t_2 - 298.15), rel=1e-4)
    assert 0 < last(result, "engine.boost_pressure") - last(result, "engine.manifold_pressure") < 1000
    assert last(result, "engine.turbo.compressor_flow") == pytest.approx(last(result, "engine.air_rate"), rel=1e-5)


def test_the_engine_makes_seed_002s_rating():
    """Seed 002: 225 N m and 160 kW. *Calibrated*: the boost target over the speed was set to meet
    them (engine_turbo.yaml's table); within 5 % at 3000–6000 rpm and at 6800 rpm."""
    for rpm, torque, _ in full_load([3000, 4500, 6000, 6800]):
        assert torque == pytest.approx(225, rel=0.05)
        if rpm == 6800:
            assert torque * rpm * RPM == pytest.approx(160e3, rel=0.05)


def test_a_tip_in_shows_turbo_lag_against_the_naturally_aspirated_engine():
    """At 2500 rpm the pedal steps from 0.15 to 1: the naturally aspirated engine.yaml reaches 90 %
    of its torque within 50 ms (its manifold fills), the turbocharged one after more than half a
    second (its shaft spins up) and ends higher (boost)."""
    runs = tip_ins()
    natural, turbo = runs["engine.yaml"], runs["engine_turbo.yaml"]
    assert torque_rise(natural) < 0.05
    assert torque_rise(turbo) > 0.5
    assert last(turbo, "brake.e") > 1.2 * last(natural, "brake.e")


def free_engine(folder: Path, throttle: str) -> powerbond.Model:
    """The engine with nothing on its crank (a zero torque), the pedal ``throttle`` (an expression of t)."""
    text = f"""name: free_engine
submodels:
  engine: {{file: {PARTS / 'engine_turbo.yaml'}, signals: {{throttle: "{throttle}"}}}}
elements:
  nothing: {{type: Se, effort: 0}}
bonds: [[engine.shaft, nothing]]
simulation: {{t_end: 1}}
"""
    path = folder / "free_engine.yaml"
    path.write_text(text, encoding="utf-8")
    return powerbond.load(path)


def test_it_idles_at_its_target_unloaded(tmp_path):
    """Pedal released, nothing on the crank: the idle controller holds 800 rpm."""
    result = free_engine(tmp_path, "0").simulate(8.0, method="ros2", dt=1e-3, output_dt=0.5)
    assert last(result, "engine.w") == pytest.approx(83.8, rel=5e-3)
    assert last(result, "engine.boost_pressure") < 1.05 * 101325


def test_the_rev_limiter_holds_a_free_engine_at_full_pedal(tmp_path):
    """Pedal down with nothing on the crank (a simulator's driver in neutral): the fuel is cut above
    7200 rpm and given back below 7000, so the engine runs between the two and burns nothing while cut."""
    result = free_engine(tmp_path, "0 if t < 1 else 1").simulate(6.0, method="ros2", dt=1e-3, output_dt=0.002)
    t, w = np.asarray(result["t"]), np.asarray(result["engine.w"])
    late = t > 3.0
    assert w.max() < 7250 * RPM
    assert w[late].min() > 6950 * RPM
    assert np.asarray(result["engine.fuel_rate"])[late].min() == 0.0
