"""The sedan's pitch and axle loads over UDDS with the pitch-plane body (docs/suspension.md).

    python examples/suspension_udds.py [--vehicle sedan] [--plot docs/figures/sedan_pitch_udds.png]

Puts the part alone (the sedan's values, no road load) under a constant 2000 N at its ground
port and prints the settled load transfer and pitch against the hand statics; then runs the
vehicle over UDDS twice, with its pitching body (parts/body_pitch.yaml) and with the
longitudinal body alone (``--part body=body``, the sedan only: the SUV's file passes pitch
parameters that body.yaml does not have), and prints the fuel of both, the body's heave and pitch
modes (its part linearised at rest with the vehicle's parameters), how the front axle's load
follows the deceleration, and the ranges of pitch and loads. ``--plot`` draws the trace, the pitch
and both axles' loads over the first 200 s.
"""

from __future__ import annotations

import argparse

import numpy as np

import powerbond
from powerbond.analysis import modes
from powerbond.vehicles.run import simulate_vehicle
from powerbond.vehicles.slots import part_file


def body_modes(model):
    """The pitch-plane body's modes at rest, alone, with the vehicle's body parameters (C_rr = 0)."""
    values = model.parameter_values()
    part = powerbond.load(part_file("body_pitch"))
    own = {name: values[f"body.{name}"] for name in part.graph.parameters if f"body.{name}" in values}
    return [mode for mode in modes(part.linearize(params={**own, "C_rr": 0.0})) if mode.frequency_hz > 0]


def steady_drive(force: float = 2000.0):
    """The part alone (sedan values, no road load) under a constant force at its ground port, after
    8 s: (front load change, h F / L, m a h / L, pitch, hand pitch h F (1/k_f + 1/k_r) / L^2)."""
    from powerbond.graph import BondGraph, Se, instantiate, resolve_ports
    from powerbond.modelfile import load_graph

    body, _ = load_graph(part_file("body_pitch"))
    rig = BondGraph("rig")
    instantiate(rig, "body", body, parameters={"C_d": 0, "C_rr": 0})
    rig.add(Se("force", force))
    rig.connect("force", "body.drive")
    resolve_ports(rig)
    model = powerbond.Model(rig)
    v = {name[5:]: value for name, value in model.parameter_values().items() if name.startswith("body.")}
    result = model.simulate(8.0, method="rk4", dt=1e-3, output_dt=1e-2)
    front = np.asarray(result["body.front_load"])
    acceleration = float(result["body.mass.e"][-1]) / v["m_eq"]
    return (float(front[-1] - front[0]), v["h"] * force / v["L"], v["m"] * acceleration * v["h"] / v["L"],
            float(result["body.pitch"][-1]), v["h"] * force * (1 / v["k_f"] + 1 / v["k_r"]) / v["L"] ** 2)


def load_transfer(model, result, t_max: float | None = None):
    """(correlation of the front load's change with -a, fitted slope of it against m_eq a + drag, h / L)."""
    values = model.parameter_values()
    t = np.asarray(result["t"])
    keep = t <= t_max if t_max else np.ones_like(t, dtype=bool)
    acceleration = np.gradient(np.asarray(result["vehicle_speed"]), t)[keep]
    static = values["body.m"] * values["body.g"] * values["body.b"] / values["body.L"]
    change = np.asarray(result["body.front_load"])[keep] - static
    ground = values["body.m_eq"] * acceleration + np.asarray(result["body.drag.e"])[keep]
    return (float(np.corrcoef(change, -acceleration)[0, 1]), float(np.polyfit(ground, change, 1)[0]),
            values["body.h"] / values["body.L"])


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", default="sedan")
    parser.add_argument("--plot", help="write the figure (PNG)")
    args = parser.parse_args(argv)
    change, hand, textbook, pitch, hand_pitch = steady_drive()
    print(f"part alone, 2000 N at the ground: front load {change:+.3f} N (-h F / L = {-hand:.3f} N, "
          f"-m a h / L = {-textbook:.3f} N), pitch {pitch:.6f} rad (hand {hand_pitch:.6f} rad)")
    model, result, summary = simulate_vehicle(args.vehicle, "udds")
    print(f"with body_pitch: {summary.text()}")
    if args.vehicle == "sedan":
        _, _, simple = simulate_vehicle(args.vehicle, "udds", parts={"body": "body"})
        print(f"with body.yaml:  fuel {simple.fuel_kg:.4f} kg; body_pitch "
              f"{100 * (summary.fuel_kg / simple.fuel_kg - 1):+.2f} %")
    for mode in body_modes(model):
        print(f"body mode: {mode.frequency_hz:.3f} Hz, damping ratio {mode.damping_ratio:.3f}")
    correlation, slope, hand = load_transfer(model, result)
    print(f"front load change vs -acceleration: correlation {correlation:.3f}; "
          f"slope against m_eq a + drag {slope:.4f} (hand -h/L = {-hand:.4f})")
    pitch = np.degrees(np.asarray(result["body.pitch"]))
    front, rear = np.asarray(result["body.front_load"]), np.asarray(result["body.rear_load"])
    print(f"pitch {pitch.min():.3f} .. {pitch.max():.3f} deg; front load {front.min():.0f} .. {front.max():.0f} N, "
          f"rear {rear.min():.0f} .. {rear.max():.0f} N")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        t = np.asarray(result["t"])
        first = t <= 200.0
        figure, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7))
        axes[0].plot(t[first], np.asarray(result["v_ref"])[first], "k--", lw=0.8, label="trace")
        axes[0].plot(t[first], np.asarray(result["vehicle_speed"])[first], label="vehicle")
        axes[0].set_ylabel("speed [m/s]")
        axes[0].legend(loc="upper right")
        axes[1].plot(t[first], pitch[first])
        axes[1].set_ylabel("pitch [deg], nose up > 0")
        axes[2].plot(t[first], front[first] / 1000, label="front axle")
        axes[2].plot(t[first], rear[first] / 1000, label="rear axle")
        axes[2].set_ylabel("normal load [kN]")
        axes[2].legend(loc="center right")
        axes[2].set_xlabel("t [s]")
        for axis in axes:
            axis.grid(alpha=0.3)
        axes[0].set_title(f"{args.vehicle} over the first 200 s of UDDS: body_pitch.yaml")
        figure.tight_layout()
        figure.savefig(args.plot, dpi=110)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
