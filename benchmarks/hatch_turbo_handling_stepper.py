"""hatch-turbo on the handling car's chassis in a simulator's loop (issue 19's integration;
docs/hatch-turbo-handling.md): seed 002's launch test, 40 s, stepped at seed 002's 1.25 ms by each
fixed-step method, one integration step a host step, against the longitudinal hatch-turbo
(powerbond/vehicles/hatch_turbo.yaml) measured in the same run.

For each method and each car: µs a step of `stepper.step(array)` and of the whole run in one C call
(`model.simulate`, set-up included), best of three; the real-time factor (40 s over the stepper's
wall time); the speed at 40 s and the 0-100 km/h time of the stepped run.

    python benchmarks/hatch_turbo_handling_stepper.py [--no-docs]   # writes docs/benchmarks-hatch-turbo-handling.md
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
from hatch_turbo_stepper import DT, METHODS, T_END, TARGET_REAL_TIME, TARGET_STEP, measure  # noqa: E402
from timing import generated_by  # noqa: E402

EXAMPLE = HERE.parent / "src" / "powerbond" / "vehicles" / "hatch_turbo_handling.yaml"


def launch(model, method: str) -> dict:
    """hatch_turbo_stepper.measure's timings, and the stepped run's 0-100 km/h time (the speed
    recorded over one more run, not timed)."""
    run = measure(model, method)
    steps = int(round(T_END / DT))
    stepper = model.stepper(dt=DT, method=method, substeps=1)
    nothing = np.array([])
    speeds = np.empty(steps)
    for k in range(steps):
        stepper.step(nothing)
        speeds[k] = stepper.outputs["vehicle_speed"]
    t = DT * np.arange(1, steps + 1)
    fast = np.flatnonzero(speeds >= 100 / 3.6)
    run["t100"] = (float(np.interp(100 / 3.6, speeds[fast[0] - 1:fast[0] + 1], t[fast[0] - 1:fast[0] + 1]))
                   if fast.size else None)
    return run


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-docs", action="store_true")
    args = parser.parse_args(argv)
    import powerbond
    from powerbond.vehicles.slots import load_vehicle

    cars = {"hatch-turbo-handling": powerbond.load(EXAMPLE),
            "hatch-turbo": load_vehicle(Path(str(resources.files("powerbond.vehicles").joinpath("hatch_turbo.yaml"))))}
    runs = {(car, method): launch(model, method) for car, model in cars.items() for method in METHODS}
    lines = ["| car | method | states | `stepper.step(array)`: µs a 1.25 ms step | whole run: µs a step | "
             "real-time factor | 0-100 km/h [s] | speed at 40 s [km/h] |", "|---|---|---|---|---|---|---|---|"]
    for (car, method), run in runs.items():
        t100 = f"{run['t100']:.3f}" if run["t100"] is not None else "not reached"
        lines.append(f"| {car} | {method} | {run['states']} | {run['stepper']:.2f} | {run['whole']:.2f} | "
                     f"{run['real_time']:.0f}× | {t100} | {3.6 * run['speed']:.2f} |")
    mine = {method: runs[("hatch-turbo-handling", method)] for method in METHODS}
    slowest = max(mine, key=lambda method: mine[method]["stepper"])
    met = mine[slowest]["stepper"] < TARGET_STEP and mine[slowest]["real_time"] >= TARGET_REAL_TIME
    ratios = ", ".join(f"{method} {mine[method]['stepper'] / runs[('hatch-turbo', method)]['stepper']:.2f}×"
                       for method in METHODS)
    summary = (f"hatch-turbo-handling, the slowest method, {slowest}: {mine[slowest]['stepper']:.2f} µs a step, "
               f"{mine[slowest]['real_time']:.0f}× real time (targets < {TARGET_STEP:g} µs and ≥ {TARGET_REAL_TIME:g}×: "
               f"{'met' if met else 'NOT met'} by every method). A step's cost against the longitudinal hatch-turbo's: "
               f"{ratios}.")
    table = "\n".join(lines)
    print(table)
    print(summary)
    if not args.no_docs:
        text = ("# Benchmarks: hatch-turbo on the handling chassis in a simulator's loop\n\n"
                + generated_by("python benchmarks/hatch_turbo_handling_stepper.py") + "\n\n"
                "`--vehicle hatch-turbo-handling` (src/powerbond/vehicles/hatch_turbo_handling.yaml: the hatch-turbo's powertrain on the handling car's chassis: u, v, r, "
                "roll, heave and pitch, combined-slip front tyres; docs/hatch-turbo-handling.md) and the longitudinal `hatch-turbo` "
                "(`powerbond/vehicles/hatch_turbo.yaml`) over seed 002's launch test, 40 s, straight: idling to 2 s, then "
                "the clutch in at full throttle through the gears. Each method steps each car at 1.25 ms, one step a "
                "host step, in the stepper and in one whole-run C call (`model.simulate`, set-up included) measured "
                "in the same run, best of three; the 0-100 km/h time and the speed at 40 s of the stepped run.\n\n"
                + table + "\n\n" + summary + "\n")
        (HERE.parent / "docs" / "benchmarks-hatch-turbo-handling.md").write_text(text, encoding="utf-8")
        print("wrote docs/benchmarks-hatch-turbo-handling.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
