"""sedan-planetary over a tip-in/tip-out in 2nd gear: half-shaft torque, acceleration and engine speed.

    python examples/sedan_planetary_shuffle.py      # writes docs/figures/sedan_planetary_shuffle.png
(docs/sedan-planetary.md)."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from powerbond.vehicles.cycles import Cycle
from powerbond.vehicles.run import simulate_vehicle


def main():
    t = np.array([0, 2, 8, 14, 15.5, 22])
    v = np.array([0, 0, 6, 6, 7.8, 7.8])          # cruise at 6 m/s in 2nd, tip-in 1.2 m/s^2 for 1.5 s, tip-out
    grid = np.arange(0, 22.001, 0.1)
    # ROS2 at 2 ms, not the vehicle's 10 ms: at 10 ms ROS2 itself damps a 5 Hz ringing by zeta 0.076
    # (examples/sedan_planetary_locked_shuffle.py, ros2_on_an_oscillation)
    _, result, summary = simulate_vehicle("sedan-planetary", Cycle("tip-in", grid, np.interp(grid, t, v)),
                                          dt=0.002, output_dt=0.002)
    time = np.asarray(result.t)
    speed = np.asarray(result["vehicle_speed"])
    panels = [("half_shaft_torque", "half-shaft torque [N m]", np.asarray(result["half_shaft_torque"])),
              ("acceleration", "acceleration [m/s²]", np.gradient(speed, time)),
              ("engine_speed", "engine speed [rad/s]", np.asarray(result["engine_speed"])),
              ("throttle", "pedal, plate (0..1)", None)]
    figure, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 9))
    for ax, (name, label, y) in zip(axes, panels):
        if y is None:
            ax.plot(time, result["throttle"], label="pedal")
            ax.plot(time, result["plate_throttle"], label="plate")
            ax.legend()
        else:
            ax.plot(time, y)
        ax.set_ylabel(label)
        ax.grid(True)
    axes[-1].set_xlim(12, 20)
    axes[-1].set_xlabel("t [s]")
    figure.suptitle(f"sedan-planetary, tip-in/tip-out in 2nd (max speed error {summary.max_speed_error_mps:.2f} m/s)")
    figure.tight_layout()
    out = Path(__file__).resolve().parents[1] / "docs" / "figures" / "sedan_planetary_shuffle.png"
    figure.savefig(out, dpi=100)
    print(out)


if __name__ == "__main__":
    main()
