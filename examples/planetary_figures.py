"""The four-speed planetary automatic (gearbox_planetary.yaml, seed 003 §VII): its park/drive
engagement with the brakes on and a 1-2 upshift under power (docs/control-oriented.md §15).

    python examples/planetary_figures.py [--out docs/figures]

Writes planetary_engagement.png (half-shaft torque and turbine speed, with and without the lash)
and planetary_upshift.png (output torque, engine speed against the 1st and 2nd gears' speeds, the
clutch pressures), and prints the numbers the page quotes.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import powerbond

EXAMPLES = Path(__file__).resolve().parent
H, G, R_FD = 1.889, 2.311, 3.945


def engagement(alpha_b: float):
    return powerbond.load(EXAMPLES / "planetary_engagement.yaml").simulate(params={"final_drive.alpha_b": alpha_b})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=EXAMPLES.parent / "docs" / "figures")
    folder = parser.parse_args().out
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stall = 2.0 * 4e-3 * 80.0 ** 2 * (1 + H) * R_FD / 2
    runs = {alpha_b: engagement(alpha_b) for alpha_b in (0.015, 0.0)}
    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 5.5))
    for alpha_b, result in runs.items():
        label = f"lash 2 alpha_b = {2 * alpha_b:.2f} rad" if alpha_b else "no lash"
        top.plot(result["t"], result["shaft_torque"], label=label)
        bottom.plot(result["t"], result["turbine_speed"], label=label)
        torque, t = np.asarray(result["shaft_torque"]), np.asarray(result["t"])
        after = t > 0.55
        in_play = after & (np.asarray(result["shaft_spring_torque"]) == 0.0)
        print(f"engagement, {label}: final {torque[-1]:.3f} N m (hand {stall:.3f}), peak {torque.max():.1f} N m, "
              f"least after 0.55 s {torque[after].min():.1f} N m, in the free play {np.sum(in_play)} ms "
              f"(largest |torque| there {np.abs(torque[in_play]).max() if in_play.any() else 0:.2f} N m), "
              f"before the engagement {torque[t.searchsorted(0.5)]:.2f} N m")
    top.axhline(stall, color="grey", lw=0.8, ls="--", label="stall torque by hand")
    top.set_ylabel("half-shaft torque [N m]")
    bottom.set_ylabel("turbine speed [rad/s]")
    bottom.set_xlabel("t [s]")
    top.legend(fontsize=8)
    top.set_title("Park/drive engagement, brakes on (F + L ramp from 0.5 s)")
    figure.tight_layout()
    figure.savefig(folder / "planetary_engagement.png", dpi=110)

    shift = powerbond.load(EXAMPLES / "planetary_upshift.yaml").simulate()
    t, w_e, w_out = (np.asarray(shift[n]) for n in ("t", "engine_speed", "gearbox.output_speed"))
    torque = np.asarray(shift["output_torque"])
    release = float([time for time, name in shift.events if name.startswith("gearbox.low_reverse.unlock")][0])
    lock = float(shift.event_times("gearbox.band.lock")[0])
    print(f"upshift: 1st-gear torque {torque[t.searchsorted(1.0)]:.1f} N m, torque phase least "
          f"{torque[(t > 1.0) & (t < release)].min():.1f} N m, low/reverse lets go at {release:.4f} s, inertia phase "
          f"greatest {torque[(t > release) & (t < lock)].max():.1f} N m, band locks at {lock:.4f} s, 2nd-gear torque "
          f"{torque[-1]:.1f} N m")
    figure, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    axes[0].plot(t, torque)
    axes[0].set_ylabel("output torque [N m]")
    axes[1].plot(t, w_e, label="engine")
    axes[1].plot(t, (1 + H) * w_out, ls="--", label="1st gear x output")
    axes[1].plot(t, (1 + G + H) / (1 + G) * w_out, ls=":", label="2nd gear x output")
    axes[1].set_ylabel("speed [rad/s]")
    axes[1].legend(fontsize=8)
    for clutch, label in (("L", "low/reverse (off-going)"), ("B", "band (on-coming)")):
        axes[2].plot(t, np.asarray(shift[f"gearbox.pressure_{clutch}"]) / 1e5, label=label)
    axes[2].set_ylabel("pressure [bar]")
    axes[2].set_xlabel("t [s]")
    axes[2].legend(fontsize=8)
    for axis in axes:
        axis.axvspan(1.0, release, color="tab:orange", alpha=0.12)
        axis.axvspan(release, lock, color="tab:green", alpha=0.12)
        axis.set_xlim(0.8, 1.8)
    axes[0].set_title("1-2 upshift: torque phase (orange), inertia phase (green)")
    figure.tight_layout()
    figure.savefig(folder / "planetary_upshift.png", dpi=110)


if __name__ == "__main__":
    main()
