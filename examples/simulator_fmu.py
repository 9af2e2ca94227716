"""The sedan as a driving simulator drives it, exported as an FMU and run by fmpy (docs/realtime.md).

    python examples/simulator_fmu.py [--out docs/figures/simulator_fmu.png]

``powerbond export fmu sedan``, here by its API (seed 002's step: RK4 at 1.25 ms, two steps a 2.5 ms communication
step), then fmpy drives it for 20 s: the throttle pedal steps to 0.5 at 1 s, the road turns 5 %
uphill at 10 s, the pedal is released and the brake pressed at 15 s. Prints the speed, engine speed
and gear every 2.5 s and draws the run.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

HOST = 2.5e-3
#: (time [s], throttle_pedal, brake_pedal, grade): each held from its time on
SCENARIO = ((0.0, 0.0, 0.0, 0.0), (1.0, 0.5, 0.0, 0.0), (10.0, 0.5, 0.0, 0.05), (15.0, 0.0, 0.6, 0.05))
STOP = 20.0


def pedal_signal() -> np.ndarray:
    """fmpy's input table: a row at every communication point (its interpolation then returns the
    held values exactly), two rows where a value steps."""
    rows, n = [], int(round(STOP / HOST))
    for k in range(n + 1):
        t = k * HOST
        held = [row for row in SCENARIO if row[0] <= t + 1e-12]
        if len(held) > 1 and abs(held[-1][0] - t) < 1e-12:
            rows.append((t, *held[-2][1:]))
        rows.append((t, *held[-1][1:]))
    return np.array(rows, dtype=[("time", float), ("throttle_pedal", float), ("brake_pedal", float), ("grade", float)])


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="simulator_fmu.png", help="the figure (PNG)")
    args = parser.parse_args(argv)
    import fmpy

    from powerbond.export.fmu import export_fmu
    from powerbond.vehicles.run import vehicle_path
    from powerbond.vehicles.simulator import simulator_vehicle

    with tempfile.TemporaryDirectory() as folder:
        fmu = Path(folder) / "sedan.fmu"
        # the API of `powerbond export fmu sedan --out sedan.fmu --dt 1.25e-3 --method rk4 --substeps 2`
        export_fmu(simulator_vehicle(vehicle_path("sedan")), fmu, dt=1.25e-3, method="rk4", substeps=2)
        result = fmpy.simulate_fmu(str(fmu), stop_time=STOP, step_size=HOST, input=pedal_signal(),
                                   output=["vehicle_speed", "acceleration", "engine_speed", "gear", "fuel_rate"])
    for t in np.arange(0.0, STOP + 1e-9, 2.5):
        row = result[np.searchsorted(result["time"], t - 1e-9)]
        print(f"t = {row['time']:5.2f} s  v = {row['vehicle_speed'] * 3.6:6.2f} km/h  "
              f"engine {row['engine_speed'] * 60 / (2 * np.pi):6.0f} rpm  gear {row['gear']:.0f}  "
              f"a = {row['acceleration']:+.2f} m/s²")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 6.5))
    axes[0].plot(result["time"], result["vehicle_speed"] * 3.6)
    axes[0].set_ylabel("speed [km/h]")
    axes[1].plot(result["time"], result["engine_speed"] * 60 / (2 * np.pi))
    axes[1].set_ylabel("engine [rpm]")
    twin = axes[1].twinx()
    twin.step(result["time"], result["gear"], where="post", color="tab:orange")
    twin.set_ylabel("gear", color="tab:orange")
    axes[2].plot(result["time"], result["acceleration"])
    axes[2].set_ylabel("acceleration [m/s²]")
    axes[2].set_xlabel("t [s]")
    for axis in axes:
        for t, *_ in SCENARIO[1:]:
            axis.axvline(t, color="0.8", lw=0.8)
    axes[0].set_title("sedan FMU in fmpy: throttle 0.5 at 1 s, 5 % uphill at 10 s, brake at 15 s")
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
