"""The combustion delay of seed 003's engine (§IV): the delay parts against closed forms, and the
engine with its torque delayed (cylinders_delay.yaml) on a dynamometer and in the sedan."""

import math
from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.vehicles.run import simulate_vehicle

PARTS = Path(powerbond.__file__).parent / "vehicles" / "parts"


def rig(tmp_path, part, u, delay, t_end, dt=1e-5, output_dt=1e-4):
    path = tmp_path / f"rig_{part}.yaml"
    path.write_text(f"""name: rig
submodels:
  delay: {{file: {PARTS / part}, signals: {{u: "{u}", T: {delay}}}}}
bonds: []
simulation: {{t_end: {t_end}, method: rk4, dt: {dt}, output_dt: {output_dt}}}
""")
    result = powerbond.load(path).simulate()
    return np.asarray(result.t), np.asarray(result["delay.y"])


def test_pade_step_response_is_its_closed_form(tmp_path):
    """y = 1 - (12/sqrt(3)) e^(-3 tau/T) sin(sqrt(3) tau/T) after a unit step at t_s (tau = t - t_s)."""
    T, t_s = 0.02, 0.05
    t, y = rig(tmp_path, "pade_delay.yaml", f"0 if t < {t_s} else 1", T, 0.2)
    tau = t - t_s
    after = tau >= 0
    exact = 1 - 12 / math.sqrt(3) * np.exp(-3 * tau[after] / T) * np.sin(math.sqrt(3) * tau[after] / T)
    assert np.max(np.abs(y[after] - exact)) < 1e-6
    assert np.max(np.abs(y[~after])) < 1e-12
    # the undershoot, where tan(sqrt(3) tau/T) = 1/sqrt(3): 1 - (6/sqrt(3)) e^(-pi/(2 sqrt(3))) = -0.399
    assert np.min(y[after]) == pytest.approx(1 - 6 / math.sqrt(3) * math.exp(-math.pi / (2 * math.sqrt(3))), abs=1e-4)


def test_pade_is_an_all_pass_with_its_phase(tmp_path):
    """A sinusoid at w T = 0.8: amplitude 1, phase -2 atan2(w T/2, 1 - w^2 T^2/12); the true delay's
    sin(w (t - T)) within the Padé error (4.4e-4 rad at this w T)."""
    w, T = 40.0, 0.02
    t, y = rig(tmp_path, "pade_delay.yaml", f"sin({w}*t)", T, 1.5, dt=1e-4, output_dt=1e-3)
    late = t > 1.0
    phase = -2 * math.atan2(w * T / 2, 1 - (w * T) ** 2 / 12)
    assert np.max(np.abs(y[late] - np.sin(w * t[late] + phase))) < 1e-8
    assert np.max(np.abs(y[late] - np.sin(w * (t[late] - T)))) < 5e-4


def test_lag_step_response_is_its_closed_form(tmp_path):
    """Four lags of T/4: y = 1 - e^(-x) (1 + x + x^2/2 + x^3/6), x = 4 tau/T; mean delay T."""
    T, t_s = 0.02, 0.05
    t, y = rig(tmp_path, "lag_delay.yaml", f"0 if t < {t_s} else 1", T, 0.3)
    x = np.clip(4 * (t - t_s) / T, 0, None)
    exact = np.where(t > t_s, 1 - np.exp(-x) * (1 + x + x**2 / 2 + x**3 / 6), 0.0)
    assert np.max(np.abs(y - exact)) < 1e-7
    assert np.all(np.diff(y) >= -1e-15)                         # monotone: no undershoot
    after = t >= t_s
    assert np.trapezoid(1.0 - y[after], t[after]) == pytest.approx(T, rel=1e-4)   # the mean delay


def test_the_engine_torque_follows_the_charge_by_one_revolution(tmp_path):
    """The engine on a dynamometer at 200 rad/s, the throttle opened at 0.5 s: the torque at the
    crank rises after the indicated torque, the area between them is T_d times the step (T_d = 2 pi /
    200 s: a mean delay of one revolution), never below where it started, and ends equal."""
    path = tmp_path / "dyno.yaml"
    path.write_text(f"""name: dyno
signals:
  throttle: "0.15 if t < 0.5 else 0.6"
submodels:
  engine: {{file: {PARTS / 'engine_delay.yaml'}, signals: {{throttle: throttle}}}}
elements:
  brake: {{type: Sf, flow: 200.0}}
bonds:
  - [brake, engine.shaft]
simulation: {{t_end: 1.0, method: rk4, dt: 1.0e-4, output_dt: 1.0e-3}}
""")
    result = powerbond.load(path).simulate()
    t = np.asarray(result.t)
    indicated, crank = np.asarray(result["engine.core.indicated"]), np.asarray(result["engine.core.combustion.e"])
    before = np.searchsorted(t, 0.5)
    step = indicated[-1] - indicated[before]
    assert step > 50.0                                          # N m: the tip-in
    area = np.trapezoid(indicated[before:] - crank[before:], t[before:])
    assert area / step == pytest.approx(2 * math.pi / 200.0, rel=0.01)
    assert np.min(crank[before:]) > indicated[before] - 1e-3 * step
    assert crank[-1] == pytest.approx(indicated[-1], rel=1e-6)


def test_the_delayed_engine_fills_the_sedans_engine_slot():
    """Over UDDS: it follows the trace, idles steadily at its target (the retuned idle PI) and burns
    within 5 % of the undelayed engine's fuel (docs/control-oriented.md: +2.5 %)."""
    _, _, plain = simulate_vehicle("sedan", "udds")
    _, result, delayed = simulate_vehicle("sedan", "udds", parts={"engine": "engine_delay"})
    assert delayed.followed and delayed.fuel_kg == pytest.approx(plain.fuel_kg, rel=0.05)
    t, speed = np.asarray(result.t), np.asarray(result["engine_speed"])
    idle = (t > 10) & (t < 19)                                  # the first stop
    assert np.ptp(speed[idle]) < 0.1 and speed[idle].mean() == pytest.approx(83.8, abs=0.1)
