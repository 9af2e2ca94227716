"""sedan-planetary's shuffle with the torque converter locked, open loop in 2nd: the half shafts' ringing
after a pedal step, its frequency and damping against a two-inertia estimate by hand and the linearised
model's mode (issue 20; docs/sedan-planetary.md "Shuffle with the converter locked").

    python examples/sedan_planetary_locked_shuffle.py   # prints the numbers, writes
                                                        # docs/figures/sedan_planetary_locked_shuffle.png

How the run is held:
- open loop: `simulate_pedals` puts the driver_pedals part in the driver slot; the pedal profile
  (PEDALS, written to a temporary CSV) launches the car, cruises, steps the pedal at T_TIP and lets
  it go at T_OUT;
- the gear and the lock-up: the gearbox slot gets examples/data/gearbox_planetary_2nd_locked.yaml,
  gearbox_planetary.yaml with its schedule cut to the 1-2 upshift (no upshift out of 2nd, no
  downshift) and its lock-up command (`locking`, which sedan.yaml wires to the converter's
  `lockup`) applied in 2nd after t_lock and never released. The converter is the vehicle's own
  torque_converter_dynamic.yaml; its lock-up clutch (stick-slip, T_lu = 300 N m) holds.

The linearised model: the run's own, linearised at its states and discrete variables (the lash
closed: the shafts twisted past alpha_b); Model.linearize finds the held clutches (lock-up, forward
clutch, 2-4 band: slip zero, hold within capacity) and makes them rigid. Cross-checked against the
same vehicle with those holds built as rigid parts, examples/data/torque_converter_locked_rigid.yaml
and gearbox_planetary_2nd_rigid.yaml (the same inertias, the ratio of 2nd; the engine block on its
mounts left out).
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np

from powerbond.analysis import modes
from powerbond.vehicles.run import simulate_pedals, vehicle_path
from powerbond.vehicles.slots import load_vehicle

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "examples" / "data"
VEHICLE = "sedan-planetary"
HELD = {"gearbox": str(DATA / "gearbox_planetary_2nd_locked.yaml")}
RIGID = {"converter": str(DATA / "torque_converter_locked_rigid.yaml"),
         "gearbox": str(DATA / "gearbox_planetary_2nd_rigid.yaml")}
T_LOCK = 4.5          # the lock-up applied (in 2nd since about 2.5 s) [s]
T_TIP = 7.0           # the pedal step [s]
T_OUT = 8.5           # the tip-out [s]
#: (t [s], pedal 0..1): launch at 0.15 (1st, the 1-2 upshift at 5.1 m/s), cruise at 0.06 from 4 s
#: (8.0 to 8.4 m/s, 170 rad/s, 110 N m on the shafts: the lash closed), step to 0.5 in 50 ms, tip-out.
PEDALS = [(0, 0), (0.5, 0), (0.7, 0.15), (3.5, 0.15), (4.0, 0.06), (T_TIP, 0.06), (T_TIP + 0.05, 0.5),
          (T_OUT, 0.5), (T_OUT + 0.05, 0.0), (10.0, 0.0)]
#: ROS2 at 2 ms (the vehicle's own step is 10 ms): ROS2's own damping of an undamped 5 Hz mode and
#: its frequency error (ros2_on_an_oscillation, printed by main) are 0.076 and +6.8 % at 10 ms,
#: 0.014 and +2.8 % at 5 ms, 0.001 and +0.5 % at 2 ms.
DT = 0.002
#: The output every 5 ms (40 samples a period, extrema by parabolas). With the output every 2 ms
#: (every step a stop) the run is the same up to the tip-out, but after it the right shaft hangs at
#: its +alpha_b contact, located about 1300 times, and carries nothing (docs/sedan-planetary.md).
OUTPUT_DT = 0.005
FIGURE = ROOT / "docs" / "figures" / "sedan_planetary_locked_shuffle.png"


def run(*, output_dt: float = OUTPUT_DT, dt: float = DT, t_end: float | None = None):
    """The open-loop run: ``(model, result, summary)``."""
    rows = [row for row in PEDALS if t_end is None or row[0] <= t_end]
    with tempfile.TemporaryDirectory() as folder:
        profile = Path(folder) / "locked_shuffle.csv"
        profile.write_text("t,throttle\n" + "".join(f"{t:g},{p:g}\n" for t, p in rows))
        return simulate_pedals(VEHICLE, profile, parts=HELD, params={"gearbox.t_lock": T_LOCK}, dt=dt,
                               output_dt=output_dt)


def ringing(t, torque, *, t_tip: float = T_TIP, window: float = 0.9, floor: float = 0.1) -> dict:
    """The half-shaft torque's ringing after the step at ``t_tip``: the torque less its mean (a straight
    line fitted from t_tip + 0.7 s to t_tip + 1.4 s, where the ringing has died, extended back), its
    extrema from the first peak on while above ``floor`` of the first (parabolas through three
    samples); the damped frequency from their spacing (half periods), the damping ratio from the
    logarithmic decrement of successive extrema (each half a period: delta = 2 mean ln|A_k/A_k+1|,
    zeta = delta / sqrt(4 pi^2 + delta^2)) and the natural frequency f_d / sqrt(1 - zeta^2)."""
    t, torque = np.asarray(t, dtype=float), np.asarray(torque, dtype=float)
    tail = (t >= t_tip + 0.7) & (t <= t_tip + 1.4)
    trend = np.polyfit(t[tail], torque[tail], 1)
    keep = (t >= t_tip) & (t <= t_tip + window)
    tt, dy = t[keep], torque[keep] - np.polyval(trend, t[keep])
    extrema = []
    for i in range(1, len(dy) - 1):
        a, b, c = dy[i - 1], dy[i], dy[i + 1]
        if (b - a) * (c - b) < 0:
            curvature = a - 2 * b + c
            s = 0.5 * (a - c) / curvature if curvature else 0.0
            extrema.append((tt[i] + s * (tt[i + 1] - tt[i]), b - 0.25 * (a - c) * s))
    extrema = np.array(extrema)
    first = int(np.argmax(extrema[:, 1] > 0))                # the first peak after the step
    extrema = extrema[first:]
    large = np.abs(extrema[:, 1]) >= floor * abs(extrema[0, 1])
    extrema = extrema[:int(np.argmin(large)) if not large.all() else len(large)]
    half = np.diff(extrema[:, 0])
    delta = 2 * float(np.mean(np.log(np.abs(extrema[:-1, 1] / extrema[1:, 1]))))
    zeta = delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)
    f_d = 1 / (2 * float(np.mean(half)))
    return {"extrema": extrema, "trend": trend, "f_damped": f_d, "zeta": zeta,
            "f_natural": f_d / math.sqrt(1 - zeta ** 2), "decrement": delta}


def ros2_on_an_oscillation(f_hz: float, h: float) -> tuple[float, float]:
    """ROS2's own damping ratio and relative frequency error on an undamped mode y' = i w y, w = 2 pi f,
    from its stability function (docs/conventions.md §8, with W exact: z = i w h):
      h k1 = z / (1 - gamma z),  h k2 = (z (1 + h k1) - 2 h k1) / (1 - gamma z),  R = 1 + 3/2 h k1 + 1/2 h k2,
    the numerical eigenvalue l = ln R / h: zeta = -Re l / |l|, error = Im l / w - 1."""
    gamma, w = 1 + 1 / math.sqrt(2), 2 * math.pi * f_hz
    z = 1j * w * h
    k1 = z / (1 - gamma * z)
    k2 = (z * (1 + k1) - 2 * k1) / (1 - gamma * z)
    lam = complex(np.log(1 + 1.5 * k1 + 0.5 * k2)) / h
    return -lam.real / abs(lam), lam.imag / w - 1


def two_inertia(values: dict) -> dict:
    """The two-inertia estimate from the vehicle's parameter values, at the differential's carrier
    (the half shafts' inboard ends; their outboard ends turn with the wheels):
      J_1 = (J_e + J_i + J_t + J_in + J_s1) (r_2 R_FD)^2 + J_out R_FD^2   everything upstream, locked
      J_2 = m_eq r_w^2 + 2 J_w          the car (m_eq = m + J_nd / r_w^2: the rear wheels) and front wheels
      k = 2 k_s                         the two half shafts side by side
      f = sqrt(k (J_1 + J_2) / (J_1 J_2)) / 2 pi,   zeta_s = 2 c_s / (2 sqrt(k J_1 J_2 / (J_1 + J_2)))."""
    v = values
    r2, R = v["gearbox.r2"], v["final_drive.R_FD"]
    upstream = v["engine.core.J_e"] + v["converter.J_i"] + v["converter.J_t"] + v["gearbox.J_in"] + v["gearbox.J_s1"]
    J1 = upstream * (r2 * R) ** 2 + v["gearbox.J_out"] * R ** 2
    J2 = v["body.m_eq"] * v["wheel_left.r_w"] ** 2 + v["wheel_left.J_w"] + v["wheel_right.J_w"]
    k = 2 * v["final_drive.k_s"]
    J_eq = J1 * J2 / (J1 + J2)
    return {"J1": J1, "J2": J2, "k": k, "f": math.sqrt(k / J_eq) / (2 * math.pi),
            "zeta_shaft": 2 * v["final_drive.c_s"] / (2 * math.sqrt(k * J_eq)), "J_eq": J_eq, "upstream": upstream}


def tyre_force(values: dict, v: float, v_r: float, F_z: float, side: str = "tyre_left") -> float:
    """tyre_lugre.yaml's steady state (its eq. 15): F_z [sgn(v_r) g (1 - (Z/L)(1 - exp(-L/Z))) + sigma_2 v_r]."""
    p = {name: values[f"{side}.{name}"] for name in ("sigma_0", "sigma_2", "mu_S", "mu_C", "v_s", "alpha", "v_eps", "L")}
    g = p["mu_C"] + (p["mu_S"] - p["mu_C"]) * math.exp(-(math.hypot(v_r, p["v_eps"]) / p["v_s"]) ** p["alpha"])
    Z = abs((v + v_r) / v_r) * g / p["sigma_0"]
    return F_z * (math.copysign(1, v_r) * g * (1 - Z / p["L"] * (1 - math.exp(-p["L"] / Z))) + p["sigma_2"] * v_r)


def tyre_damping(values: dict, estimate: dict, v: float, v_r: float, F_z: float) -> dict:
    """The tyres' slip in series with the half shafts, by hand: each tyre's steady-state slope dF/dv_r
    (at the car's speed v) is a damper between its wheel and the car, the two of them at the carrier
    c_t = 2 r_w^2 dF/dv_r. A spring k in series with a damper c_t at w is a complex stiffness
    k (1 + i r) / (1 + r^2), r = k / (w c_t): it adds zeta_t = r/2 and lowers f by sqrt(1 + r^2)."""
    dv = 1e-4 * max(abs(v_r), 1e-3)
    slope = (tyre_force(values, v, v_r + dv, F_z) - tyre_force(values, v, v_r - dv, F_z)) / (2 * dv)
    c_t = 2 * values["wheel_left.r_w"] ** 2 * slope
    r = estimate["k"] / (2 * math.pi * estimate["f"] * c_t)
    return {"slope": slope, "c_t": c_t, "ratio": r, "zeta_tyre": r / 2,
            "f": estimate["f"] / math.sqrt(1 + r ** 2), "zeta": estimate["zeta_shaft"] + r / 2}


def linear_model():
    """sedan-planetary with the held clutches rigid (RIGID), open loop: the model to linearise."""
    return load_vehicle(vehicle_path(VEHICLE), RIGID, open_loop=True)


def shuffle_mode(model, result, at_time: float, params: dict | None = None, *, t: float | None = None,
                 discrete: bool = True):
    """The linearised model's shuffle mode at the run's states and discrete variables at
    ``at_time``: the complex mode with the largest participation of the shafts' twist, and the
    operating point. The frictions' modes are not given: Model.linearize finds them (held where the
    slip is zero and the hold within capacity). ``t``: the time the linear model's inputs are read
    at (default ``at_time``); ``discrete`` False: the discrete variables at their initial values."""
    names = model.equations().state_names
    i = int(np.searchsorted(np.asarray(result.t), at_time))
    point = {name: float(np.asarray(result[name])[i]) for name in names}
    if discrete:
        point.update({name: float(np.asarray(result[name])[i]) for name in model.graph.discrete})
    time = float(np.asarray(result.t)[i]) if t is None else t
    found = [m for m in modes(model.linearize(at=point, t=time, params=params)) if m.eigenvalue.imag > 0]
    twist = lambda m: sum(share for name, share in m.participation if name == "final_drive.lash.q")
    return max(found, key=twist), point


def measure(output_dt: float = OUTPUT_DT) -> dict:
    """Everything the script prints: the run, the ringing, the estimates, the linear modes."""
    model, result, summary = run(output_dt=output_dt)
    t = np.asarray(result.t)
    values = model.parameter_values()
    estimate = two_inertia(values)
    ring = ringing(t, result["half_shaft_torque"])
    points = {"cruise": T_TIP - 0.1, "tip-in": T_TIP + 0.6}
    found = {name: shuffle_mode(model, result, when, {"gearbox.t_lock": T_LOCK}) for name, when in points.items()}
    # the cross-check: the same car with the held clutches made rigid parts (t = 0: the pedal only
    # drives the throttle lag's rate, the plate's angle is a state set by the point, so A does not see it)
    rigid = {name: shuffle_mode(linear_model(), result, when, t=0.0, discrete=False)[0] for name, when in points.items()}
    tyres = {}
    for name, when in points.items():
        i = int(np.searchsorted(t, when))
        v, v_r = float(result["vehicle_speed"][i]), float(result["tyre_left.slip_speed"][i])
        tyres[name] = tyre_damping(values, estimate, v, v_r, float(result["tyre_left.normal_load"][i]))
        tyres[name].update(v=v, v_r=v_r, force=float(result["tyre_left.force"][i]),
                           torque=float(result["half_shaft_torque"][i]), w=float(result["engine_speed"][i]))
    return {"model": model, "result": result, "summary": summary, "values": values, "estimate": estimate,
            "ringing": ring, "modes": {name: mode for name, (mode, _) in found.items()}, "rigid": rigid, "tyres": tyres,
            "points": points}


def figure(numbers: dict, path: Path = FIGURE) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    result, ring = numbers["result"], numbers["ringing"]
    t = np.asarray(result.t)
    speed = np.asarray(result["vehicle_speed"])
    shown = (t >= T_TIP - 1.0) & (t <= t[-1])
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
    axes[0].plot(t[shown], np.asarray(result["half_shaft_torque"])[shown], label="half shafts")
    mean = (t >= T_TIP) & (t <= T_TIP + 1.4)
    axes[0].plot(t[mean], np.polyval(ring["trend"], t[mean]), "--", lw=0.8,
                 label="its mean (line fitted 0.7–1.4 s after the step)")
    axes[0].plot(ring["extrema"][:, 0], ring["extrema"][:, 1] + np.polyval(ring["trend"], ring["extrema"][:, 0]),
                 "o", ms=4, label="extrema in the decrement")
    axes[0].set_ylabel("half-shaft torque [N m]")
    axes[0].legend(fontsize=8, loc="upper right")
    axes[1].plot(t[shown], np.gradient(speed, t)[shown])
    axes[1].set_ylabel("acceleration [m/s²]")
    axes[2].plot(t[shown], np.asarray(result["engine_speed"])[shown])
    axes[2].set_ylabel("engine speed [rad/s]")
    axes[3].plot(t[shown], np.asarray(result["throttle"])[shown], label="pedal")
    axes[3].plot(t[shown], np.asarray(result["plate_throttle"])[shown], label="plate")
    axes[3].set_ylabel("pedal, plate (0..1)")
    axes[3].legend(fontsize=8)
    axes[3].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(True)
    mode = numbers["modes"]["tip-in"]
    fig.suptitle(f"sedan-planetary, 2nd, converter locked: ringing {ring['f_damped']:.2f} Hz, ζ {ring['zeta']:.2f} "
                 f"(linear {mode.eigenvalue.imag / (2 * math.pi):.2f} Hz, ζ {mode.damping_ratio:.2f}; "
                 f"by hand {numbers['estimate']['f']:.2f} Hz)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def report(numbers: dict) -> str:
    from powerbond.vehicles.ledger import ledger

    e, ring, result = numbers["estimate"], numbers["ringing"], numbers["result"]
    t = np.asarray(result.t)
    lines = [f"run: {VEHICLE}, ROS2 {DT * 1e3:g} ms, gear at the step {float(result['gear'][np.searchsorted(t, T_TIP)]):g}, "
             f"lock-up clutch held from {t[np.argmax(np.asarray(result['converter.clutch.stuck']) > 0.5)]:.2f} s, "
             f"ledger closure {ledger(numbers['model'], result).closure:.2e}",
             f"two inertias by hand: J_1 = {e['upstream']:.3f} (r_2 R_FD)^2 + J_out R_FD^2 = {e['J1']:.2f} kg m^2, "
             f"J_2 = {e['J2']:.1f} kg m^2, k = {e['k']:.0f} N m/rad: f = {e['f']:.3f} Hz, "
             f"zeta (shafts' c_s) = {e['zeta_shaft']:.3f}"]
    for name, tyre in numbers["tyres"].items():
        lines.append(f"  at {name}: {tyre['v']:.2f} m/s, engine {tyre['w']:.0f} rad/s, shafts {tyre['torque']:.0f} N m, "
                     f"a tyre {tyre['force']:.0f} N slipping {tyre['v_r']:.3f} m/s")
        lines.append(f"  with the tyres' slip at {name}: c_t = {tyre['c_t']:.0f} N m s/rad, r = {tyre['ratio']:.3f}: "
                     f"f = {tyre['f']:.3f} Hz, zeta = {tyre['zeta']:.3f}")
    amplitudes = ", ".join(f"{a:+.1f}" for a in ring["extrema"][:, 1])
    lines.append(f"measured ringing after the step: extrema {amplitudes} N m at "
                 + ", ".join(f"{x:.4f}" for x in ring["extrema"][:, 0]) + " s")
    lines.append(f"  damped frequency {ring['f_damped']:.3f} Hz, log decrement {ring['decrement']:.3f}, "
                 f"zeta {ring['zeta']:.3f}, natural frequency {ring['f_natural']:.3f} Hz")
    for name, mode in numbers["modes"].items():
        rigid = numbers["rigid"][name]
        lines.append(f"linearised at {name} (t = {numbers['points'][name]:g} s): {mode.frequency_hz:.3f} Hz "
                     f"(damped {mode.eigenvalue.imag / (2 * math.pi):.3f} Hz), zeta {mode.damping_ratio:.3f}; "
                     f"with the holds as rigid parts {rigid.frequency_hz:.3f} Hz, zeta {rigid.damping_ratio:.3f}")
    play = np.abs(np.asarray(result["final_drive.lash.q"])) - numbers["values"]["final_drive.alpha_b"]
    contacts = int(np.count_nonzero(np.diff(np.sign(play[t > T_OUT])) > 0))
    lines.append(f"at the end ({t[-1]:.2f} s): the shafts' twist {float(result['final_drive.lash.q'][-1]):+.4f} rad (alpha_b "
                 f"{numbers['values']['final_drive.alpha_b']:g}), {float(result['half_shaft_torque'][-1]):.0f} N m; "
                 f"{contacts} lash contacts after the tip-out")
    return "\n".join(lines)


def sensitivity(numbers: dict) -> str:
    """What moves the linearised shuffle mode: the mode at the states of the ringing's extrema (the
    operating point swings with it), without the shafts' damping (c_s 30 -> 0.01 N m s/rad: zero makes
    the open differential's massless side gears singular) and with tyres ten times stiffer (sigma_0 x 10)."""
    linear, result, held = numbers["model"], numbers["result"], {"gearbox.t_lock": T_LOCK}
    damped = lambda m: f"{m.frequency_hz:.3f} Hz (damped {m.eigenvalue.imag / (2 * math.pi):.3f}), zeta {m.damping_ratio:.3f}"
    lines = []
    for when, amplitude in numbers["ringing"]["extrema"]:
        i = int(np.searchsorted(np.asarray(result.t), when))
        mode, _ = shuffle_mode(linear, result, float(result.t[i]), held)
        lines.append(f"linearised at the extremum {amplitude:+.0f} N m (t = {float(result.t[i]):.3f} s, "
                     f"{float(result['half_shaft_torque'][i]):.0f} N m): {damped(mode)}")
    stiff = {f"tyre_{side}.sigma_0": 10 * numbers["values"][f"tyre_{side}.sigma_0"] for side in ("left", "right")}
    for name, when in numbers["points"].items():
        for what, params in (("c_s = 0.01", {"final_drive.c_s": 0.01}), ("sigma_0 x 10", stiff)):
            mode, _ = shuffle_mode(linear, result, when, {**held, **params})
            lines.append(f"linearised at {name} with {what}: {damped(mode)}")
    return "\n".join(lines)


def main():
    for h in (0.01, 0.005, 0.002):
        zeta, error = ros2_on_an_oscillation(5.0, h)
        print(f"ROS2 at {h * 1e3:g} ms on an undamped 5 Hz mode: zeta {zeta:.4f}, frequency {error:+.2%}")
    numbers = measure()
    print(report(numbers))
    print(sensitivity(numbers))
    print(figure(numbers))


if __name__ == "__main__":
    main()
