"""Seed 002's acceleration test on the manual sedan: at rest with the engine idling, the clutch taken
up at t = 2 s, full throttle through the five gears (docs/manual-gearbox.md).

    python examples/manual_launch.py [--plot docs/figures/sedan_manual_launch.png] [--t-end 40]

Prints the 0–100 km/h time, each shift (start, engine speed, the synchroniser's time and heat), the
clutch's heat per engagement, the run time, and draws vehicle speed, engine speed, gear and clutch.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import powerbond
from powerbond.vehicles.ledger import ENERGY, ledger
from powerbond.vehicles.slots import load_vehicle

VEHICLE = Path(powerbond.__file__).parent / "vehicles" / "sedan_manual.yaml"
FIGURE = Path(__file__).resolve().parent.parent / "docs" / "figures" / "sedan_manual_launch.png"


def crossing(t, y, level):
    """The first time y reaches level, linear between the samples (None if it never does)."""
    k = int(np.argmax(y >= level))
    if y[k] < level:
        return None
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def run(t_end: float | None = None):
    model = load_vehicle(VEHICLE)
    start = time.perf_counter()
    model.compiled(activity="energy")
    compiled = time.perf_counter() - start
    start = time.perf_counter()
    result = model.simulate(t_end, activity="energy")
    return model, result, compiled, time.perf_counter() - start


def report(model, result, compiled: float, elapsed: float) -> str:
    v = model.parameter_values()
    t, speed = np.asarray(result.t), np.asarray(result["vehicle_speed"])
    engine, heat = np.asarray(result["engine_speed"]), np.asarray(result[ENERGY + "converter.plates"])
    cone = np.asarray(result[ENERGY + "gearbox.synchro"])
    t_launch = v["driver.t_launch"]
    lines = [f"sedan_manual: {t[-1]:g} s with {result.method}, compiled in {compiled:.1f} s, ran in {elapsed:.2f} s"]
    for kmh in (50, 100):
        reached = crossing(t, speed * 3.6, kmh)
        lines.append(f"  0-{kmh} km/h: " + (f"{reached - t_launch:.2f} s" if reached else "not reached"))
    t_80, t_120 = crossing(t, speed * 3.6, 80), crossing(t, speed * 3.6, 120)
    if t_80 and t_120:
        lines.append(f"  80-120 km/h: {t_120 - t_80:.2f} s (through the gears)")
    lines.append(f"  at {t[-1]:g} s: {speed[-1] * 3.6:.1f} km/h, {float(result['distance'][-1]):.0f} m, "
                 f"fuel {float(result['fuel_used'][-1]) * 1e3:.1f} g")
    shifts = result.event_times("driver.shift")
    neutrals, engages = result.event_times("gearbox.neutral"), result.event_times("gearbox.engage")
    for k, (shift, neutral, engage) in enumerate(zip(shifts, neutrals, engages)):
        at = np.searchsorted(t, shift)
        lines.append(f"  shift {k + 1}-{k + 2} at {shift:6.3f} s, {np.interp(shift, t, engine) * 30 / np.pi:5.0f} rpm, "
                     f"{np.interp(shift, t, speed) * 3.6:5.1f} km/h; cone {engage - neutral:.3f} s, "
                     f"{np.interp(engage + 0.005, t, cone) - cone[at]:6.1f} J")
    stuck = np.asarray(result["converter.plates.stuck"]) > 0.5
    locks = [t[k] for k in np.flatnonzero(np.diff(stuck.astype(int)) > 0) + 1]
    before = 0.0
    for k, lock in enumerate(locks):
        after = float(np.interp(lock, t, heat))
        what = "launch" if k == 0 else f"shift {k}-{k + 1}"
        lines.append(f"  clutch heat, {what:9s} (locks at {lock:6.2f} s): {(after - before) / 1e3:6.2f} kJ")
        before = after
    book = ledger(model, result)
    losses = {e.element: e.energy for e in book.entries if e.category == "loss"}
    lines.append(f"  heat: clutch {heat[-1] / 1e3:.2f} kJ, synchroniser cones {losses['gearbox.synchro'] / 1e3:.2f} kJ, "
                 f"gearbox spin losses {losses['gearbox.drag'] / 1e3:.2f} kJ; energy ledger closure {book.closure:.1e}")
    return "\n".join(lines)


def plot(result, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(result.t)
    figure, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    axes[0].plot(t, np.asarray(result["vehicle_speed"]) * 3.6, color="C0")
    axes[0].axhline(100, color="0.6", lw=0.8, ls="--")
    axes[0].set_ylabel("vehicle speed [km/h]")
    axes[1].plot(t, np.asarray(result["engine_speed"]) * 30 / np.pi, color="C1", label="engine")
    axes[1].plot(t, np.asarray(result["converter.disc_inertia.f"]) * 30 / np.pi, color="C2", lw=0.9,
                 label="clutch disc (gearbox input)")
    axes[1].set_ylabel("speed [rpm]")
    axes[1].legend(loc="lower right")
    axes[2].step(t, np.asarray(result["gear"]), where="post", color="C3")
    axes[2].set_ylabel("gear")
    axes[2].set_yticks(range(1, 6))
    axes[3].plot(t, np.asarray(result["clutch"]), color="C4", label="clutch pedal (1 engaged)")
    axes[3].plot(t, np.asarray(result["throttle"]), color="C5", lw=0.9, label="throttle")
    axes[3].plot(t, np.asarray(result["converter.plates.stuck"]), color="0.3", lw=0.8, ls=":", label="clutch locked")
    axes[3].set_ylabel("pedals")
    axes[3].set_xlabel("t [s]")
    axes[3].legend(loc="lower right")
    for axis in axes:
        axis.grid(alpha=0.3)
    figure.suptitle("sedan_manual: launch at t = 2 s, full throttle through the gears (seed 002)")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=100)
    plt.close(figure)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", type=Path, default=FIGURE, help="the figure (default: %(default)s)")
    parser.add_argument("--no-plot", action="store_true", help="print the numbers only")
    parser.add_argument("--t-end", type=float, default=None, help="seconds (default: the file's, 40)")
    args = parser.parse_args(argv)
    model, result, compiled, elapsed = run(args.t_end)
    print(report(model, result, compiled, elapsed))
    if not args.no_plot:
        plot(result, args.plot)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
