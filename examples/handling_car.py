"""A step steer of the handling car with roll (examples/handling_car.yaml; docs/handling.md).

    python examples/handling_car.py [--out docs/figures/handling_car.png] [--checks]

Runs the model's own step (the steering wheel turns by sw_step = 0.5 rad over 0.15 s from 0.5 s,
20 m/s, RK4 at 1 ms) and prints the peaks and steady values of the yaw rate, the roll angle, the
lateral acceleration and the road wheels' angle, each wheel's normal load, the roll gradient, the
power balance, and the modes of the linearised model straight ahead and in the steady turn
(``model.linearize(at=..., t=...)``). ``--out`` draws the yaw rate, the roll angle, the four normal
loads and the steering angles over time. ``--checks`` also prints the hand formulas of
tests/test_handling_car.py beside the model's values (steady roll, load transfer, roll modes,
steering ratio and compliance, understeer gradient) and of tests/test_handling_car_body.py
(braking: the axle loads' statics, the pitch and heave on the wheel rates; the track change).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
MODEL = HERE / "handling_car.yaml"
FIGURE = HERE.parent / "docs" / "figures" / "handling_car.png"
WHEELS = ("fl", "fr", "rl", "rr")


def run(params: dict | None = None):
    import powerbond

    model = powerbond.load(MODEL)
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.005, params=params or {})
    return model, result


def peak(result, name):
    values, t = np.asarray(result[name]), np.asarray(result.t)
    i = int(np.argmax(values))
    return float(values[i]), float(t[i]), float(values[-1])


def report(model, result) -> None:
    v = model.parameter_values()
    print(f"step steer: steering wheel {v['sw_step']:.3g} rad over {v['t_ramp']:.3g} s at {v['u_ref']:.3g} m/s")
    for name, unit, scale in (("yaw_rate", "rad/s", 1.0), ("roll_angle", "deg", 180 / math.pi),
                              ("lateral_acceleration", "m/s^2", 1.0), ("delta", "deg", 180 / math.pi)):
        top, at, final = peak(result, name)
        print(f"  {name:22s} peak {top * scale:9.5g} {unit} at {at:5.3f} s, steady {final * scale:9.5g}"
              f" (overshoot {100 * (top / final - 1):5.2f} %)")
    print(f"  road wheels at rest {float(result['delta_sw'][-1]) / v['i_s'] * 180 / math.pi:.4g} deg"
          f" (delta_sw / i_s) less the column's yield")
    for wheel in WHEELS:
        load = np.asarray(result[f"load_{wheel}"])
        print(f"  load_{wheel}: static {load[0]:7.1f} N, min {load.min():7.1f}, max {load.max():7.1f}, steady {load[-1]:7.1f}")
    a_y = float(result["speed"][-1] * result["yaw_rate"][-1])
    phi = float(result["roll_angle"][-1])
    print(f"  roll gradient {math.degrees(phi / a_y * v['g']):.4g} deg/g (at a_y = u r = {a_y:.4g} m/s^2)")
    print(f"  K_phi,f {v['K_phi_f']:.1f}, K_phi,r {v['K_phi_r']:.1f} N m/rad (front share "
          f"{v['K_phi_f'] / (v['K_phi_f'] + v['K_phi_r']):.3f}); m_s g h_s {v['m_s'] * v['g'] * v['h_s']:.1f} N m/rad")
    scale = max(float(np.max(np.abs(result[n]))) for n in result.columns() if n.endswith(".power"))
    print(f"  power balance: max |sum of one-port powers| / largest power = "
          f"{float(np.max(np.abs(result.power_balance()))) / scale:.2e}")
    from powerbond.analysis import modes

    at = {name: float(result[name][-1]) for name in model.equations().state_names}
    for label, linear in (("straight ahead", model.linearize()),
                          ("in the steady turn", model.linearize(at=at, t=float(result.t[-1])))):
        print(f"  modes {label} (oscillatory, with the three largest participations):")
        for mode in modes(linear):
            if abs(mode.eigenvalue.imag) > 1e-9:
                shares = ", ".join(f"{n} {s:.2f}" for n, s in mode.participation[:3])
                print(f"    {mode.frequency_hz:7.4f} Hz, zeta {mode.damping_ratio:.4f}: {shares}")


def draw(result, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(result.t)
    figure, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    axes[0].plot(t, result["yaw_rate"], color="C0")
    axes[0].set_ylabel("yaw rate [rad/s]")
    axes[1].plot(t, np.degrees(result["roll_angle"]), color="C1")
    axes[1].set_ylabel("roll angle [deg]\n(left side up > 0)")
    for wheel, style in zip(WHEELS, ("-", "-", "--", "--")):
        axes[2].plot(t, result[f"load_{wheel}"], style, label=wheel)
    axes[2].set_ylabel("normal load [N]")
    axes[2].legend(ncol=4, fontsize=8)
    axes[3].plot(t, np.degrees(np.asarray(result["delta_sw"]) / 16), label="steering wheel / 16")
    axes[3].plot(t, np.degrees(result["delta"]), label="road wheels (column compliance)")
    axes[3].set_ylabel("steering angle [deg]")
    axes[3].set_xlabel("t [s]")
    axes[3].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[-1].set_xlim(0.0, 3.0)          # steady from about 2 s (the run goes on to 6 s)
    axes[0].set_title("handling_car.yaml: step steer at 20 m/s (0.5 rad at the steering wheel)")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)
    print(f"wrote {path}")


def steady(model, **params):
    """The end of a 6 s step steer (steady by then) and the parameter values."""
    result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.5, params=params)
    end = {name: float(result[name][-1]) for name in result.columns()}
    end["a_y"] = end["speed"] * end["yaw_rate"]
    return end, model.parameter_values(params)


def understeer(end, v):
    """(delta_sw / i_s - L r / u) / (u r) [rad per m/s^2]."""
    return (end["delta_sw"] / v["i_s"] - v["L"] * end["yaw_rate"] / end["speed"]) / end["a_y"]


def checks(model) -> None:
    from powerbond.analysis import modes

    print("checks (the hand formulas of tests/test_handling_car.py):")
    for steer in (0.3, 0.8):
        end, v = steady(model, sw_step=steer)
        net = v["K_phi_f"] + v["K_phi_r"] - v["m_s"] * v["g"] * v["h_s"]
        phi = v["m_s"] * end["a_y"] * v["h_s"] / net
        print(f"  a_y {end['a_y']:.4f} m/s^2: roll {end['roll_angle']:.6e} rad, m_s a_y h_s / (K_phi - m_s g h_s)"
              f" {phi:.6e} ({end['roll_angle'] / phi - 1:+.1e})")
        for axle, track, share, h_rc in (("f", v["t_f"], v["b"] / v["L"], v["h_rc_f"]),
                                         ("r", v["t_r"], v["a"] / v["L"], v["h_rc_r"])):
            elastic = v[f"K_phi_{axle}"] * end["roll_angle"] / track
            geometric = (v["m_s"] * h_rc + v["m_u"] * v["h_u"]) * share * end["a_y"] / track
            got = (end[f"load_{axle}r"] - end[f"load_{axle}l"]) / 2
            print(f"    axle {axle}: dF_z {got:.3f} N, formula {elastic:.3f} + {geometric:.3f} = "
                  f"{elastic + geometric:.3f} N ({got / (elastic + geometric) - 1:+.1e})")
    base = model.parameter_values()
    for label, params, inertia in (("held roll axis (D = 0, m_u = 1e9 kg)", {"D": 0.0, "m_u": 1e9, "h_cs": base["h_cs"]}, "I_x"),
                                   ("on ice (D = 0)", {"D": 0.0}, "J_roll")):
        v = model.parameter_values(params)
        net = v["K_phi_f"] + v["K_phi_r"] - v["m_s"] * v["g"] * v["h_s"]
        damping = v["C_phi_f"] + v["C_phi_r"]
        mode = max(modes(model.linearize(params=params)),
                   key=lambda m: dict(m.participation).get("roll_inertia.p", 0.0))
        f = math.sqrt(net / v[inertia]) / (2 * math.pi)
        zeta = damping / (2 * math.sqrt(net * v[inertia]))
        print(f"  roll mode, {label}: {mode.frequency_hz:.6f} Hz zeta {mode.damping_ratio:.6f}; "
              f"sqrt((K_phi - m_s g h_s) / {inertia}) {f:.6f} Hz zeta {zeta:.6f} ({inertia} = {v[inertia]:.2f} kg m^2)")
    end, v = steady(model, u_ref=5.0, k_col=1e4, sw_step=0.4)
    print(f"  5 m/s, k_col 1e4: delta {end['delta']:.7f} rad, delta_sw / 16 {end['delta_sw'] / 16:.7f}"
          f" ({end['delta'] / (end['delta_sw'] / 16) - 1:+.1e})")
    end, v = steady(model, sw_step=0.5)
    front = -(end["deflection_fl.e"] + end["deflection_fr.e"])
    yielded = end["delta_sw"] / v["i_s"] - v["t_m"] * front / (v["k_col"] * v["i_s"] ** 2)
    print(f"  20 m/s, k_col {v['k_col']:g}: delta {end['delta']:.7f} rad, delta_sw / i_s - t_m F_yf / (k_col i_s^2)"
          f" {yielded:.7f} ({end['delta'] / yielded - 1:+.1e}); the column yields "
          f"{100 * (1 - end['delta'] * v['i_s'] / end['delta_sw']):.1f} %")
    C_f = 2 * v["B_f"] * v["C"] * v["D"] * v["F_zs_f"]
    C_r = 2 * v["B_r"] * v["C"] * v["D"] * v["F_zs_r"]
    rho = v["m_s"] * v["h_s"] / (v["K_phi_f"] + v["K_phi_r"] - v["m_s"] * v["g"] * v["h_s"])
    gain = math.pi / 180 / 1e-3
    kappa_f, kappa_r = -(1 - 0.05 * gain * v["t_f"] / 2), -(1 - 0.035 * gain * v["t_r"] / 2)
    parts = {"tyres": v["m"] / v["L"] * (v["b"] / C_f - v["a"] / C_r),
             "compliance": v["t_m"] * v["m"] * v["b"] / (v["L"] * v["k_col"] * v["i_s"] ** 2),
             "camber": v["c_gamma"] * rho * (kappa_r - kappa_f)}
    linear = sum(parts.values())
    print("  understeer gradient, linear formula: " + ", ".join(f"{k} {x:.4e}" for k, x in parts.items())
          + f" = {linear:.5e} rad/(m/s^2) = {math.degrees(linear * v['g']):.3f} deg/g")
    for steer in (0.05, 0.1, 0.3, 0.5, 0.8):
        end, v = steady(model, sw_step=steer)
        k = understeer(end, v)
        print(f"    a_y {end['a_y']:.4f} m/s^2: K_us {k:.5e} ({k / linear - 1:+.1e} from the linear formula)")
    end, v = steady(model, sw_step=0.5)
    loose, _ = steady(model, sw_step=0.5, p_dz=0.0)
    loose, _ = steady(model, sw_step=0.5 * end["a_y"] / loose["a_y"], p_dz=0.0)
    def axle_stiffness(run, axle, p_dz):
        B, nominal = v[f"B_{axle}"], v[f"F_zs_{axle}"]
        return sum(B * v["C"] * v["D"] * load * (1 + p_dz * (load - nominal) / nominal)
                   for load in (run[f"load_{axle}l"], run[f"load_{axle}r"]))

    front, rear = (axle_stiffness(end, axle, v["p_dz"]) for axle in "fr")
    front_loose, rear_loose = (axle_stiffness(loose, axle, 0.0) for axle in "fr")
    term = v["m"] / v["L"] * (v["b"] * (1 / front - 1 / front_loose) - v["a"] * (1 / rear - 1 / rear_loose))
    got = understeer(end, v) - understeer(loose, v)
    print(f"  at a_y {end['a_y']:.4f} m/s^2 the load transfer adds {got:.4e} rad/(m/s^2) to K_us (p_dz "
          f"{v['p_dz']:g} against 0 at the same a_y); second-order formula {term:.4e} ({got / term - 1:+.1e})")
    braking_checks(model)
    track_change_checks(model)


def braking_checks(model) -> None:
    """Straight braking at 3.5 m/s^2 from 0.5 s, read at 5 s: the front axle's load from the whole
    car's statics and the heave and pitch from the wheel rates (tests/test_handling_car_body.py)."""
    params = {"sw_step": 0.0, "a_brake": 3.5, "t_brake": 0.5}
    run = model.simulate(5.0, method="rk4", dt=1e-3, output_dt=0.5, params=params)
    v = model.parameter_values(params)
    end = {name: float(run[name][-1]) for name in ("pitch_angle", "heave_position", "load_fl", "load_fr")}
    a, L, h_p = 3.5, v["L"], v["h_p"]
    static = v["m"] * v["g"] * v["b"] / L
    front = static + (v["m"] * a * v["h_cg"] - v["m_s"] * v["g"] * h_p * end["pitch_angle"]) / L
    got = end["load_fl"] + end["load_fr"]
    print(f"  braking 3.5 m/s^2: front axle {got:.3f} N (static {static:.3f}), statics {front:.3f} ({got / front - 1:+.1e})")
    x = np.array([v["a"], v["a"], -v["b"], -v["b"]])
    k = np.array([v["k_wf"], v["k_wf"], v["k_wr"], v["k_wr"]])
    stiffness = np.array([[k.sum(), (k * x).sum()], [(k * x).sum(), (k * x * x).sum() - v["m_s"] * v["g"] * h_p]])
    heave, pitch = np.linalg.solve(stiffness, [0.0, -v["m_s"] * h_p * a])
    print(f"    pitch {end['pitch_angle']:.6e} rad, K^-1 [0, -m_s h_p a] {pitch:.6e} ({end['pitch_angle'] / pitch - 1:+.1e});"
          f" heave {end['heave_position']:.6e} m, {heave:.6e} ({end['heave_position'] / heave - 1:+.1e})")



def track_change_checks(model, raised: float = 0.08) -> None:
    """The step steer with the front track changing beyond its roll centre's by s = 2 raised / t_f
    per metre of bump (the roll centre ``raised`` higher), against the same turn without."""
    from powerbond.graph import Table

    v = model.parameter_values()
    slope = 2 * raised / v["t_f"]
    names = ("speed", "yaw_rate", "roll_angle", "heave_position", "lateral_acceleration", "front_lateral_force",
             "load_fl", "load_fr", "load_rl", "load_rr")
    runs = {}
    for label, tables in (("without", None),
                          ("with", {"track_f": Table.of("track_f", (-0.08, 0.08), (-0.08 * slope, 0.08 * slope))})):
        result = model.simulate(6.0, method="rk4", dt=1e-3, output_dt=0.5, tables=tables)
        runs[label] = {name: float(result[name][-1]) for name in names}
    net = v["K_phi_f"] + v["K_phi_r"] - v["m_s"] * v["g"] * v["h_s"]
    print(f"  track change, front roll centre {raised:g} m higher (s = {slope:.5f}):")
    for label, end in runs.items():
        a_y = end["speed"] * end["yaw_rate"]
        lift = raised * end["front_lateral_force"] if label == "with" else 0.0
        formula = (v["m_s"] * a_y * v["h_s"] - lift) / net
        moment = ((end["load_fr"] - end["load_fl"]) * v["t_f"] + (end["load_rr"] - end["load_rl"]) * v["t_r"]) / 2
        statics = v["m"] * end["lateral_acceleration"] * v["h_cg"] + v["m_s"] * v["g"] * v["h_s"] * end["roll_angle"]
        print(f"    {label:7s}: roll {math.degrees(end['roll_angle']):.4f} deg, (m_s a_y h_s - dh F_yf) / (K - m_s g h_s)"
              f" {math.degrees(formula):.4f} ({end['roll_angle'] / formula - 1:+.1e}); front transfer "
              f"{end['load_fr'] - end['load_fl']:.1f} N; heave {1e3 * end['heave_position']:.3f} mm; yaw rate "
              f"{end['yaw_rate']:.5f} rad/s; moment {moment:.3f} N m, m a_y h_cg + m_s g h_s phi {statics:.3f}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=FIGURE)
    parser.add_argument("--checks", action="store_true", help="print the hand formulas beside the model's values")
    args = parser.parse_args(argv)
    model, result = run()
    report(model, result)
    draw(result, args.out)
    if args.checks:
        checks(model)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
