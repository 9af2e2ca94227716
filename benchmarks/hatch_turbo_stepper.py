"""hatch-turbo in a simulator's loop (issue 19; docs/turbocharger.md): seed 002's launch test, 40 s,
stepped at seed 002's 1.25 ms by each fixed-step method, one integration step a host step.

For each method: µs a step of `stepper.step(array)` and of the whole run in one C call
(`model.simulate`, set-up included) measured in the same run, best of three; the real-time factor
(40 s over the stepper's wall time); and the speed at 40 s against the same run by ROS2 at
0.125 ms (the reference: ten steps in each of the 1.25 ms ones).

    python benchmarks/hatch_turbo_stepper.py [--no-docs]     # writes docs/benchmarks-hatch-turbo.md
"""

from __future__ import annotations

import argparse
import sys
from importlib import resources
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "src"))
from timing import best, generated_by  # noqa: E402

DT, T_END = 1.25e-3, 40.0
METHODS = ("euler-si", "ros2", "mixed", "rk4")
TARGET_STEP, TARGET_REAL_TIME = 20.0, 50.0   # [µs] a step; × real time (issue 19)


def measure(model, method: str) -> dict:
    steps = int(round(T_END / DT))
    stepper = model.stepper(dt=DT, method=method, substeps=1)
    nothing = np.array([])

    def stepped():
        stepper.reset()
        for _ in range(steps):
            stepper.step(nothing)

    def whole():
        model.simulate(T_END, method=method, dt=DT, output_dt=0.1)

    whole()   # compiled and warm
    seconds = best(stepped, 3)
    return {"stepper": seconds / steps * 1e6, "whole": best(whole, 3) / steps * 1e6, "real_time": T_END / seconds,
            "speed": stepper.outputs["vehicle_speed"], "states": len(stepper.state_names)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-docs", action="store_true")
    args = parser.parse_args(argv)
    from powerbond.vehicles.slots import load_vehicle

    model = load_vehicle(Path(str(resources.files("powerbond.vehicles").joinpath("hatch_turbo.yaml"))))
    reference = float(model.simulate(T_END, method="ros2", dt=DT / 10, output_dt=0.1)["vehicle_speed"][-1])
    runs = {method: measure(model, method) for method in METHODS}
    lines = ["| method | `stepper.step(array)`: µs a 1.25 ms step | whole run: µs a step | × the whole run | "
             "real-time factor | speed at 40 s [km/h] | against ROS2 at 0.125 ms |", "|---|---|---|---|---|---|---|"]
    for method, run in runs.items():
        lines.append(f"| {method} | {run['stepper']:.2f} | {run['whole']:.2f} | {run['stepper'] / run['whole']:.2f}× | "
                     f"{run['real_time']:.0f}× | {3.6 * run['speed']:.2f} | {100 * (run['speed'] / reference - 1):+.2f} % |")
    slowest = max(runs, key=lambda method: runs[method]["stepper"])
    summary = (f"The slowest method, {slowest}: {runs[slowest]['stepper']:.2f} µs a step, "
               f"{runs[slowest]['real_time']:.0f}× real time (targets < {TARGET_STEP:g} µs and ≥ {TARGET_REAL_TIME:g}×: "
               f"{'met' if runs[slowest]['stepper'] < TARGET_STEP and runs[slowest]['real_time'] >= TARGET_REAL_TIME else 'NOT met'} "
               f"by every method). Reference speed at 40 s: {3.6 * reference:.2f} km/h.")
    table = "\n".join(lines)
    print(table)
    print(summary)
    if not args.no_docs:
        first = next(iter(runs.values()))
        text = ("# Benchmarks: hatch-turbo in a simulator's loop\n\n"
                + generated_by("python benchmarks/hatch_turbo_stepper.py") + "\n\n"
                f"`hatch-turbo` (`powerbond/vehicles/hatch_turbo.yaml`: {first['states']} states) over seed 002's "
                "launch test, 40 s: idling to 2 s, then the clutch in at full throttle through the gears. Each method "
                "steps it at 1.25 ms, one step a host step, in the stepper and in one whole-run C call "
                "(`model.simulate`, set-up included) measured in the same run, best of three; the speed at 40 s "
                "against the same run by ROS2 at 0.125 ms.\n\n" + table + "\n\n" + summary + "\n")
        (HERE.parent / "docs" / "benchmarks-hatch-turbo.md").write_text(text, encoding="utf-8")
        print("wrote docs/benchmarks-hatch-turbo.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
