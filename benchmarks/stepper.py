"""The cost of a host step: the stepper against the whole run in one C call (issue 18; docs/export.md).

The sedan with the open-loop pedal driver, at seed 002's 1.25 ms with two sub-steps a host step
(2.5 ms: its 800 Hz model under a 400 Hz host), 4000 host steps (10 s), the throttle held at 0.4,
for each fixed-step method (docs/conventions.md §8); best of three passes each, the whole-run
`model.simulate` (its set-up included) the reference measured in the same run. The real-time factor
is the simulated time over the wall time of the stepper with array inputs.

    python benchmarks/stepper.py [--no-docs]      # writes docs/benchmarks-stepper.md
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

DT, SUBSTEPS, HOST_STEPS = 1.25e-3, 2, 4000
METHODS = ("euler-si", "rk4", "ros2", "mixed")
TARGET_STEP = 5.0  # [µs] one 1.25 ms step of the sedan (issue 18)


def measure(model, method: str) -> dict:
    from powerbond.graph import Table

    inputs = {"driver.throttle_profile": 0.4}
    stepper = model.stepper(dt=DT, method=method, substeps=SUBSTEPS, inputs=inputs)
    values = np.array(list(stepper.inputs.values()))
    held = {name: Table.of(name, (0.0, HOST_STEPS * DT * SUBSTEPS), (v, v)) for name, v in stepper.inputs.items()}

    def whole():
        model.simulate(HOST_STEPS * DT * SUBSTEPS, method=method, dt=DT, output_dt=DT * SUBSTEPS, inputs=held)

    def stepped(argument):
        def run():
            stepper.reset(inputs=inputs)
            for _ in range(HOST_STEPS):
                stepper.step(argument)
        return run

    whole()   # compiled and warm
    return {"whole": best(whole, 3), "array": best(stepped(values), 3),
            "dict": best(stepped(dict(zip(stepper.input_names, values))), 3),
            "states": len(stepper.state_names), "outputs": len(stepper.output_names), "inputs": len(values)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-docs", action="store_true")
    args = parser.parse_args(argv)
    from powerbond.vehicles.slots import load_vehicle

    model = load_vehicle(Path(str(resources.files("powerbond.vehicles").joinpath("sedan.yaml"))), open_loop=True)
    runs = {method: measure(model, method) for method in METHODS}
    per_step = lambda seconds: seconds / (HOST_STEPS * SUBSTEPS) * 1e6  # noqa: E731  [µs] a 1.25 ms step
    lines = ["| method | whole run: µs a 1.25 ms step | `stepper.step(array)`: µs a step | × the whole run | "
             "`stepper.step(dict)`: µs a step | real-time factor (array) |", "|---|---|---|---|---|---|"]
    for method, run in runs.items():
        lines.append(f"| {method} | {per_step(run['whole']):.2f} | {per_step(run['array']):.2f} | "
                     f"{run['array'] / run['whole']:.2f}× | {per_step(run['dict']):.2f} | "
                     f"{HOST_STEPS * DT * SUBSTEPS / run['array']:.0f}× |")
    fastest = min(runs, key=lambda method: runs[method]["array"])
    ratios = ", ".join(f"{method} {run['array'] / run['whole']:.2f}×" for method, run in runs.items())
    first = next(iter(runs.values()))
    summary = (f"The fastest stepper: {fastest} at **{per_step(runs[fastest]['array']):.2f} µs** a 1.25 ms step "
               f"(target < {TARGET_STEP:g} µs: {'met' if per_step(runs[fastest]['array']) < TARGET_STEP else 'NOT met'}); "
               f"semi-implicit Euler {per_step(runs['euler-si']['array']):.2f} µs. The stepper within 1.5× of the "
               f"whole run: {ratios}.")
    table = "\n".join(lines)
    print(table)
    print(summary)
    if not args.no_docs:
        text = ("# Benchmarks: a host step of the sedan\n\n"
                + generated_by("python benchmarks/stepper.py") + "\n\n"
                f"The sedan with the open-loop pedal driver (`powerbond/vehicles/sedan.yaml`: {first['states']} "
                f"states, {first['outputs']} outputs, {first['inputs']} inputs), `dt = 1.25 ms`, {SUBSTEPS} "
                f"sub-steps a host step, {HOST_STEPS} host steps ({HOST_STEPS * DT * SUBSTEPS:g} s), the throttle "
                "held at 0.4; best of three for each method (docs/conventions.md §8), against the whole run in "
                "one C call (`model.simulate`, set-up included) measured in the same run. Times are per "
                "integration step (a host step over its sub-steps).\n\n" + table + "\n\n" + summary + "\n\n"
                "Accuracy of each method at this step on the closed-loop vehicles: "
                "[benchmarks-vehicle-methods.md](benchmarks-vehicle-methods.md).\n")
        (HERE.parent / "docs" / "benchmarks-stepper.md").write_text(text, encoding="utf-8")
        print("wrote docs/benchmarks-stepper.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
