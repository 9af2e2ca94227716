"""Seed 002's turbocharger (turbocharger.yaml: the compressor's ellipse law, Stodola's turbine, the
wastegate, the shaft) against references powerbond does not produce: Stodola's law inverted in
closed form, the shaft's spin-down e^(-b t / J), and the steady state of the three balances (the
compressor's flow into a speed-density port, the exhaust's flow through the turbine and the
wastegate, the shaft's powers) solved from the laws written here by ``scipy.optimize.fsolve``."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import fsolve

import powerbond

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples"))
from turbocharger_lag import PART, rig, rise_time, lag_runs  # noqa: E402


@pytest.fixture(scope="module")
def values():
    return powerbond.load(PART).parameter_values()


def test_stodolas_law_sets_the_exhaust_pressure_in_closed_form(tmp_path, values):
    """Wastegate shut, all the exhaust through the turbine: W sqrt(T_3) / K = p_3 sqrt(1 - p_4²/p_3²)
    = sqrt(p_3² - p_4²), so p_3 = sqrt(p_4² + (W sqrt(T_3) / K)²) at any shaft speed."""
    model = rig(tmp_path, exhaust_flow=0.1)
    result = model.simulate(2.0, method="ros2", dt=1e-3, output_dt=0.5)
    p_4, K = values["p_4"], values["K_t"]
    expected = math.sqrt(p_4 ** 2 + (0.1 * math.sqrt(1100.0) / K) ** 2)
    assert float(result["tc.turbine_ratio"][-1]) * p_4 == pytest.approx(expected, rel=1e-9)
    assert float(result["tc.turbine_flow"][-1]) == pytest.approx(0.1, rel=1e-9)


def test_the_shaft_spins_down_by_its_bearings_alone(tmp_path, values):
    """No exhaust flow and the boost volume above the compressor's zero-flow ratio a(N) (no port
    draws from it): neither wheel passes flow, so J dw/dt = -b w and w = w_0 e^(-b t / J)."""
    w_0 = 15000.0
    a = 1 + (values["a_ref"] - 1) * (w_0 / values["N_ref"]) ** 2
    model = rig(tmp_path, exhaust_flow=0.0, port=0.0, p_boost=1.01 * a * values["p_0"], p_exhaust=values["p_4"],
                w_start=w_0)
    result = model.simulate(20.0, method="rk4", dt=1e-3, output_dt=1.0)
    t, w = np.asarray(result["t"]), np.asarray(result["tc.speed"])
    assert np.abs(np.asarray(result["tc.compressor_flow"])).max() == 0.0
    assert w == pytest.approx(w_0 * np.exp(-values["b_tc"] * t / values["J_tc"]), rel=1e-9)


def steady_state(v: dict, *, exhaust_flow: float, wastegate: float, port: float, t_3: float):
    """(w, p_2, p_3) where the three balances hold, from the seed's laws as the part's header states
    them (written out here, not read from the part)."""
    p_0, T_0, p_4 = v["p_0"], v["T_0"], v["p_4"]
    ke = (v["gamma_e"] - 1) / v["gamma_e"]

    def compressor(w, p_2):
        n = w * math.sqrt(v["T_ref"] / T_0)
        a = 1 + (v["a_ref"] - 1) * (n / v["N_ref"]) ** 2
        b = v["b_0"] + (v["b_ref"] - v["b_0"]) * n / v["N_ref"]
        ratio = p_2 / p_0
        flow = b * (p_0 / v["p_ref"]) * math.sqrt(v["T_ref"] / T_0) * max(1 - (ratio / a) ** v["z"], 0) ** (1 / v["z"])
        share = flow * math.sqrt(T_0 / v["T_ref"]) / (p_0 / v["p_ref"]) / b
        eta = max(v["eta_c_max"] * (1 - ((share - v["phi_opt"]) / v["phi_width"]) ** 2), v["eta_c_min"])
        return flow, flow * v["c_p"] * T_0 * (ratio ** ((v["gamma"] - 1) / v["gamma"]) - 1) / eta

    def turbine(w, p_3):
        ratio = p_3 / p_4
        flow = v["K_t"] * p_3 / math.sqrt(t_3) * math.sqrt(1 - ratio ** -2)
        expansion = 1 - ratio ** -ke
        bsr = w * v["r_t"] / math.sqrt(2 * v["c_pe"] * t_3 * expansion)
        eta = max(v["eta_t_max"] * (1 - ((bsr - v["BSR_opt"]) / v["BSR_opt"]) ** 2), 0)
        g = v["gamma_e"]
        x = 1 / ratio
        psi = (math.sqrt(g) * (2 / (g + 1)) ** ((g + 1) / (2 * (g - 1))) if x <= (2 / (g + 1)) ** (g / (g - 1))
               else math.sqrt(2 * g / (g - 1) * (x ** (2 / g) - x ** ((g + 1) / g))))
        bypass = wastegate * v["CdA_wg"] * p_3 / math.sqrt(v["R_e"] * t_3) * psi
        return flow, bypass, eta * flow * v["c_pe"] * t_3 * expansion

    def balances(x, flow):
        w, p_2, p_3 = x[0] * 1e4, x[1] * 1e5, x[2] * 1e5
        flow_c, power_c = compressor(w, p_2)
        flow_t, bypass, power_t = turbine(w, p_3)
        return [(flow_c - port * p_2) / 0.01, (flow_t + bypass - flow) / 0.01,
                (power_t - power_c - v["b_tc"] * w ** 2) / 100]

    solution = np.array([1.2, 1.5, 1.3])            # near the steady state at 0.1 kg/s, then continued
    for flow in np.linspace(0.1, exhaust_flow, 5):
        solution, info, ok, message = fsolve(balances, solution, args=(flow,), full_output=True, xtol=1e-13)
        assert ok == 1, message
    return float(solution[0]) * 1e4, float(solution[1]) * 1e5, float(solution[2]) * 1e5


@pytest.mark.parametrize("exhaust_flow, wastegate", [(0.1, 0.0), (0.14, 0.0), (0.14, 0.4)])
def test_the_steady_state_balances_the_flows_and_the_shaft_power(tmp_path, values, exhaust_flow, wastegate):
    """After the spin-up the shaft speed, the boost and the exhaust pressure are those where the
    compressor feeds the port (W_c = c p_2), the turbine and wastegate pass the exhaust, and the
    turbine's power drives the compressor and the bearings (P_t = P_c + b w²), to 1e-6."""
    port = 4.0e-7
    w, p_2, p_3 = steady_state(values, exhaust_flow=exhaust_flow, wastegate=wastegate, port=port, t_3=1100.0)
    model = rig(tmp_path, exhaust_flow=exhaust_flow, wastegate=wastegate, port=port, w_start=w * 0.8)
    result = model.simulate(25.0, method="ros2", dt=2e-3, output_dt=0.5)
    assert float(result["tc.speed"][-1]) == pytest.approx(w, rel=1e-6)
    assert float(result["tc.compressor_ratio"][-1]) * values["p_0"] == pytest.approx(p_2, rel=1e-6)
    assert float(result["tc.turbine_ratio"][-1]) * values["p_4"] == pytest.approx(p_3, rel=1e-6)
    assert float(result["tc.compressor_outlet_temperature"][-1]) > values["T_0"]
    power_t, power_c = float(result["tc.turbine_power"][-1]), float(result["tc.compressor_power"][-1])
    assert power_t - power_c == pytest.approx(float(result["tc.bearing_loss"][-1]), rel=1e-5)
    if wastegate:
        assert float(result["tc.wastegate_flow"][-1]) > 0.05 * exhaust_flow


def test_the_shafts_energy_closes_through_a_spin_up(tmp_path, values):
    """From 2000 rad/s to its steady speed: ∫ P_t dt - ∫ P_c dt - ∫ b w² dt = ½ J (w² - w_0²)."""
    model = rig(tmp_path, exhaust_flow=0.12)
    result = model.simulate(6.0, method="ros2", dt=1e-3, output_dt=0.01)
    t = np.asarray(result["t"])
    w = np.asarray(result["tc.speed"])
    net = np.asarray(result["tc.turbine_power"]) - np.asarray(result["tc.compressor_power"]) - np.asarray(result["tc.bearing_loss"])
    gained = 0.5 * values["J_tc"] * (w[-1] ** 2 - w[0] ** 2)
    assert np.trapezoid(net, t) == pytest.approx(gained, rel=2e-3)     # the trapezoid on 10 ms samples
    assert w[-1] > 5 * w[0]


def test_the_turbo_lags_the_exhaust_and_the_wastegate_keeps_the_boost_down():
    """examples/turbocharger_lag.py's step: the exhaust pressure follows the step within a tenth of a
    second (its volume), the boost takes most of a second (the shaft's inertia: turbo lag), and a
    half-open wastegate bypasses the turbine, so the shaft and the boost settle lower."""
    runs = lag_runs()
    for result in runs.values():
        assert rise_time(result, "tc.turbine_ratio") < 0.1 < 0.3 < rise_time(result, "tc.compressor_ratio") < 2.0
    assert float(runs[0.5]["tc.compressor_ratio"][-1]) < float(runs[0.0]["tc.compressor_ratio"][-1]) - 0.1
