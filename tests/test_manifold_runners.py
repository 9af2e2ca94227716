"""Seed 003 §IV's three-state manifold (plenum and runners at one pressure, backflow into the
runners): intake_manifold_runners.yaml against references powerbond does not produce — an
independent formulation solved by scipy, the exact adiabatic limit shared with the two-state part,
and the steady states of the energy balances by hand (docs/control-oriented.md §14)."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples"))
import manifold_runners as rig  # noqa: E402

TWO_STATE = rig.PARTS / "intake_manifold_polytropic.yaml"
W_0, T_STEP = 0.012, 0.05            # [kg/s], [s]: the throttle flow before its step


def reference(v, *, W_before, W_after, f_bf, t_end, t_eval):
    """The two volumes in their own variables, from the physics: masses m_p, m_r and internal
    energies U_p = c_v m_p T_p, U_r = c_v m_r T_r (4 states). Each volume's pressure from its gas
    law, p = R m T / V = R U / (c_v V); dU/dt = the enthalpy flows in less out (c_p T W) plus the wall
    heat. The internal flow W_pr is what keeps the two pressures equal, d(U_p/V_p)/dt = d(U_r/V_r)/dt:
        V_r (c_p W_i T_a + Q_p - c_p W_pr T_p) = V_p (c_p W_pr T_p + c_p W_bf T_bf - c_p W_o T_r + Q_r).
    The port: net flow W_n = c p / T_r (speed-density), backflow W_bf = f_bf W_n at T_bf, gross W_o =
    W_n + W_bf at T_r; heat Q = h (T_w - T), h_p = K_hp Wbar^0.75, h_r = K_hr (Wbar + W_bf)^0.75,
    Wbar = (W_i + W_n)/2 (the part's stated choice of flows in the seed's h)."""
    R, c_v = v["R_air"], v["c_v"]
    c_p = v["kappa"] * c_v

    def rates(t, x, W_i):
        m_p, m_r, U_p, U_r = x
        T_p, T_r = U_p / (c_v * m_p), U_r / (c_v * m_r)
        p = R * U_p / (c_v * v["V_p"])
        W_n = rig.C_PORT * p / T_r
        W_bf = f_bf * W_n
        W_o = W_n + W_bf
        mean = (W_i + W_n) / 2
        Q_p = v["K_hp"] * mean ** 0.75 * (v["T_wp"] - T_p)
        Q_r = v["K_hr"] * (mean + W_bf) ** 0.75 * (v["T_wr"] - T_r)
        W_pr = ((v["V_r"] * (c_p * W_i * v["T_a"] + Q_p) - v["V_p"] * (c_p * (W_bf * v["T_bf"] - W_o * T_r) + Q_r))
                / (c_p * T_p * (v["V_p"] + v["V_r"])))
        return [W_i - W_pr, W_pr + W_bf - W_o,
                c_p * (W_i * v["T_a"] - W_pr * T_p) + Q_p,
                c_p * (W_pr * T_p + W_bf * v["T_bf"] - W_o * T_r) + Q_r]

    p0, T_p0, T_r0 = v["p_start"], v["T_p_start"], v["T_r_start"]
    m_p0, m_r0 = p0 * v["V_p"] / (R * T_p0), p0 * v["V_r"] / (R * T_r0)
    x0 = [m_p0, m_r0, c_v * m_p0 * T_p0, c_v * m_r0 * T_r0]
    parts = []
    for (a, b), W_i in (((0.0, T_STEP), W_before), ((T_STEP, t_end), W_after)):
        inside = t_eval[(t_eval >= a) & (t_eval <= b)]
        sol = solve_ivp(rates, (a, b), x0, args=(W_i,), method="LSODA", rtol=1e-11, atol=1e-14,
                        t_eval=inside, dense_output=True)
        assert sol.success
        parts.append(sol.y)
        x0 = sol.sol(b)
    m_p, m_r, U_p, U_r = _join(parts, t_eval)
    return {"p_p": R * U_p / (c_v * v["V_p"]), "p_r": R * U_r / (c_v * v["V_r"]),
            "T_p": U_p / (c_v * m_p), "T_r": U_r / (c_v * m_r), "m": m_p + m_r}


def _join(parts, t_eval):
    """The two segments' samples, the one at the step (in both) once."""
    y = np.hstack(parts)
    return y if y.shape[1] == len(t_eval) else np.delete(y, parts[0].shape[1] - 1, axis=1)


def step_rig(manifold, *, W_after, backflow="0", part=rig.PART, t_end=0.4):
    return rig.run(rig.rig_text(manifold, w_in=f"{W_0!r} if t < {T_STEP} else {W_after!r}", backflow=backflow,
                                part=part, t_end=t_end))


@pytest.mark.parametrize("f_bf", [0.0, 0.08])
def test_throttle_step_matches_the_independent_four_state_solution(f_bf):
    """From the part's own (unsettled) start, a 60 % throttle-flow step at 50 ms; speed-density port."""
    result = step_rig({}, W_after=1.6 * W_0, backflow=f"{f_bf!r}*c*m.pressure/m.runner_temperature")
    v = rig.part_values()
    t = np.asarray(result.t)
    ref = reference(v, W_before=W_0, W_after=1.6 * W_0, f_bf=f_bf, t_end=0.4, t_eval=t)
    assert np.allclose(ref["p_p"], ref["p_r"], rtol=1e-8)                # the reference keeps one pressure
    p, T_p, T_r = (np.asarray(result[f"m.{n}"]) for n in ("pressure", "plenum_temperature", "runner_temperature"))
    assert np.allclose(p, ref["p_p"], rtol=1e-8)
    assert np.allclose(T_p, ref["T_p"], rtol=1e-8)
    assert np.allclose(T_r, ref["T_r"], rtol=1e-8)
    assert np.allclose(result["m.air.q"], ref["m"], rtol=1e-8)
    assert p[-1] > 1.4 * p[0] and np.ptp(T_r) > 5.0                      # it did move


def test_adiabatic_pressure_is_exactly_the_two_state_part_with_the_same_volume():
    """K_h = 0, no backflow, speed-density port W_n = c p / T_r. The sum of the two energy balances,
    (c_v V/R) dp/dt = c_p (W_i T_a - W_n T_r), closes in p alone because the port takes enthalpy
    c_p W_n T_r = c_p c p whatever T_r is: dp/dt = kappa R / V (W_i T_a - c p), V = V_p + V_r. The
    two-state part (V_m = V, W_n = c p / T) obeys the same equation, so the pressures agree for any
    split V_p : V_r although the temperatures (and so the masses and port flows) do not."""
    three = step_rig({"K_hp": 0.0, "K_hr": 0.0, "V_p": 0.0014, "V_r": 0.0011}, W_after=1.75 * W_0)
    two = rig.run(rig.rig_text({"K_h": 0.0, "V_m": 0.0025, "T_start": 310.0, "p_start": 40000.0},
                               w_in=f"{W_0!r} if t < {T_STEP} else {1.75 * W_0!r}", backflow=None,
                               part=TWO_STATE, t_end=0.4))
    p3, p2 = np.asarray(three["m.pressure"]), np.asarray(two["m.pressure"])
    assert np.allclose(p3, p2, rtol=1e-11)
    V, c = 0.0025, rig.C_PORT                                                # and the closed form of it
    tau, p_inf = V / (1.4 * rig.R_AIR * c), W_0 * 1.75 * 298.15 / c
    after = np.asarray(three.t) > T_STEP + 1e-9
    assert np.interp(0.4, three.t, p3) == pytest.approx(
        p_inf + (np.interp(T_STEP, three.t, p3) - p_inf) * math.exp(-(0.4 - T_STEP) / tau), rel=1e-6)
    # not trivially: the runners hold warmer gas than the plenum, and than the one-volume manifold
    T_p, T_r, T_2 = (np.asarray(r[n])[after] for r, n in ((three, "m.plenum_temperature"),
                                                         (three, "m.runner_temperature"), (two, "m.temperature")))
    assert np.max(T_r - T_p) > 5.0 and np.max(np.abs(T_r - T_2)) > 2.0
    assert np.max(np.abs(np.asarray(three["m.outflow"]) / np.asarray(two["m.outflow"]) - 1)) > 5e-3


def test_vanishing_runners_without_wall_heat_leave_the_two_state_plenum():
    """V_r -> 0, K_hr = 0: the runners hold no mass nor energy, so W_pr -> W_o and T_r -> T_p, and
    the plenum (V_p, K_hp, T_wp) is the two-state manifold. The difference goes as V_r / V_p."""
    two = rig.run(rig.rig_text({"K_h": 80.0, "V_m": 0.0025, "T_w": 320.0, "T_start": 310.0, "p_start": 40000.0},
                               w_in=f"{W_0!r} if t < {T_STEP} else {1.75 * W_0!r}", backflow=None,
                               part=TWO_STATE, t_end=0.4))
    errors = []
    for V_r in (2.5e-4, 2.5e-5, 2.5e-6):
        three = step_rig({"K_hr": 0.0, "V_p": 0.0025, "V_r": V_r}, W_after=1.75 * W_0)
        errors.append(np.max(np.abs(np.asarray(three["m.pressure"]) / np.asarray(two["m.pressure"]) - 1)))
    assert errors[0] > 5e-3 and errors[2] < 2e-4
    assert errors[0] / errors[1] == pytest.approx(10, rel=0.1) and errors[1] / errors[2] == pytest.approx(10, rel=0.1)


def steady(W, W_bf, K_hp=80.0, K_hr=120.0, T_a=298.15, T_wp=320.0, T_wr=340.0, T_bf=500.0, c_v=717.5, kappa=1.4):
    """By hand, W_pr = W_i = W_n = W, the backflow W_bf in at T_bf and out again at T_r; c_p = kappa c_v.
    plenum:  0 = c_p W (T_a - T_p) + K_hp W^0.75 (T_wp - T_p)
    runners: 0 = c_p W (T_p - T_r) + c_p W_bf (T_bf - T_r) + K_hr (W + W_bf)^0.75 (T_wr - T_r)"""
    c_p = kappa * c_v
    g_p, g_r = K_hp * W ** 0.75, K_hr * (W + W_bf) ** 0.75
    T_p = (c_p * W * T_a + g_p * T_wp) / (c_p * W + g_p)
    T_r = (c_p * W * T_p + c_p * W_bf * T_bf + g_r * T_wr) / (c_p * W + c_p * W_bf + g_r)
    return T_p, T_r


def constant_flow(W, W_bf):
    """Throttle and port both W (the net flow), so the mass stays; 1.5 s is some 30 thermal time constants."""
    return rig.run(rig.rig_text({}, w_in=f"{W!r}", backflow=f"{W_bf!r}", port=f"{W!r}", t_end=1.5, dt=1e-4,
                                output_dt=1e-2))


def test_steady_runner_temperature_is_the_wall_heat_balance():
    W = 0.01
    result = constant_flow(W, 0.0)
    T_p, T_r = steady(W, 0.0)
    assert float(result["m.plenum_temperature"][-1]) == pytest.approx(T_p, rel=1e-8)
    assert float(result["m.runner_temperature"][-1]) == pytest.approx(T_r, rel=1e-8)
    assert T_p < T_r < 340.0                                  # the runners' hotter walls heat the charge further
    assert float(result["m.internal_flow"][-1]) == pytest.approx(W, rel=1e-8)
    v = rig.part_values()
    m, p = float(result["m.air.q"][-1]), float(result["m.pressure"][-1])   # the gas law, one pressure
    assert m == pytest.approx(p / v["R_air"] * (v["V_p"] / T_p + v["V_r"] / T_r), rel=1e-9)


def test_backflow_heats_the_runners_by_its_enthalpy():
    """With W_bf = 0.1 W at T_bf = 500 K, the runners' balance gains c_p W_bf (T_bf - T_r) (and its
    wall conductance grows to K_hr (W + W_bf)^0.75); the plenum's does not change."""
    W, W_bf = 0.01, 0.001
    without, with_ = constant_flow(W, 0.0), constant_flow(W, W_bf)
    (T_p0, T_r0), (T_p1, T_r1) = steady(W, 0.0), steady(W, W_bf)
    assert float(with_["m.runner_temperature"][-1]) == pytest.approx(T_r1, rel=1e-8)
    assert float(with_["m.plenum_temperature"][-1]) == pytest.approx(T_p1, rel=1e-8) and T_p1 == T_p0
    rise = float(with_["m.runner_temperature"][-1] - without["m.runner_temperature"][-1])
    assert rise == pytest.approx(T_r1 - T_r0, rel=1e-6)
    assert 10.0 < rise < 20.0
    # the net port flow is still W: the backflow goes round, out of the cylinders and back in
    assert float(with_["m.outflow"][-1]) == pytest.approx(W, rel=1e-9)
    assert float(with_["m.port_flow"][-1]) == pytest.approx(W + W_bf, rel=1e-9)


def test_the_tip_in_example_starts_steady_and_backflow_keeps_the_runners_hotter():
    (plain, start0), (back, start1) = rig.tip_in(0.0), rig.tip_in(rig.F_BF)
    for result, start in ((plain, start0), (back, start1)):
        before = np.asarray(result.t) < rig.T_STEP
        for name, key in (("m.plenum_temperature", "T_p_start"), ("m.runner_temperature", "T_r_start"),
                          ("m.pressure", "p_start")):
            assert np.allclose(np.asarray(result[name])[before], start[key], rtol=1e-9)
    T_r0, T_r1 = np.asarray(plain["m.runner_temperature"]), np.asarray(back["m.runner_temperature"])
    assert np.all(T_r1 > T_r0 + 10.0)
    assert T_r0.max() > start0["T_r_start"] + 10.0              # the tip-in's compression heats them both


def test_it_fits_the_engine_slot_and_the_cylinders_fill_at_the_runner_temperature(tmp_path):
    """Swapped for the isothermal manifold in engine.yaml (as intake_manifold_polytropic.yaml is):
    the same ports and inputs; the speed-density filling sees `temperature`, the runners'."""
    text = (rig.PARTS / "engine.yaml").read_text().replace(
        "manifold:      {file: intake_manifold.yaml}",
        "manifold:      {file: intake_manifold_runners.yaml, signals: {inflow: throttle_body.plate.f}}")
    engine = tmp_path / "engine_runners.yaml"
    engine.write_text(text.replace("{file: ", f"{{file: {rig.PARTS}/"))
    import powerbond

    model = powerbond.load(engine)
    result = model.simulate(1.0, method="rk4", dt=1e-4)
    v = model.parameter_values()
    p, T_r, w = (np.asarray(result[n]) for n in ("manifold_pressure", "manifold.runner_temperature", "w"))
    filling = v["core.eta_v"] * p * v["core.V_d"] * np.maximum(w, 0) / (4 * math.pi * v["core.R_air"] * T_r)
    assert np.allclose(result["core.filling_valves.f"], filling, rtol=1e-9)
    assert np.allclose(result["manifold.outflow"], result["core.filling_valves.f"], rtol=1e-9, atol=1e-12)
    assert 250.0 < T_r.min() < T_r.max() < 1.4 * 340.0
    scale = max(float(np.max(np.abs(result[n]))) for n in result.columns() if n.endswith(".power"))
    assert np.max(np.abs(result.power_balance())) < 1e-9 * scale
