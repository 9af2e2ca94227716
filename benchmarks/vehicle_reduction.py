"""The complete sedan (sedan-complete) against the proper one (sedan-proper), and the plain
mean-value sedan beside them, in one run: I, C and R elements, states, operations of the generated
right-hand side, and wall time for seed 000's 30 s scenario (profile 3, open loop) and for UDDS
(closed loop), per solver; writes docs/benchmarks-vehicle-reduction.md. Seed 000: −86 % operations,
−92 % time (142 s → 12 s); issue 17: the proper car faster than the plain sedan over UDDS.

    python benchmarks/vehicle_reduction.py            # about 4 minutes
    python benchmarks/vehicle_reduction.py --no-docs
"""

from __future__ import annotations

import argparse
import datetime as _dt
import platform
import sys
import time
from pathlib import Path

from timing import best

from powerbond.graph import Kind
from powerbond.reduction.vehicle import operations
from powerbond.vehicles.cycles import load_cycle
from powerbond.vehicles.run import cycle_inputs, vehicle_path
from powerbond.vehicles.scenarios import load_pedals
from powerbond.vehicles.slots import load_vehicle

REPO = Path(__file__).resolve().parent.parent
#: (scenario, method, step [s]); the complete car's fuel rail needs 10 us to be resolved.
RUNS = [("profile 3", "euler-si", 1e-5), ("profile 3", "euler-si", 1e-4), ("profile 3", "euler-si", 1e-3),
        ("profile 3", "euler-si", 2e-2), ("profile 3", "rk4", 1e-4), ("UDDS", "euler-si", 2e-2), ("UDDS", "ros2", 1e-2),
        ("UDDS", "ros2", 2e-2)]
CARS = ("sedan-complete", "sedan-proper", "sedan")


def _time(model, scenario: str, method: str, dt: float, repeats: int) -> float | None:
    if scenario == "UDDS":
        cycle = load_cycle("udds")
        t_end, inputs = cycle.duration, cycle_inputs(cycle)
    else:
        pedals = load_pedals("profile3")
        t_end, inputs = pedals.duration, pedals.inputs()
    try:
        model.simulate(min(t_end, 1.0), method=method, dt=dt, inputs=inputs)
        return best(lambda: model.simulate(t_end, method=method, dt=dt, output_dt=0.1, inputs=inputs), repeats)
    except Exception:   # a method the model is too stiff for: reported as failed
        return None


def _alternating(models: dict, *, repeats: int = 5) -> dict[str, float]:
    """The best of ``repeats`` UDDS runs at ROS2 10 ms of each model, the models taking turns (so that
    a slow spell of a shared machine falls on both)."""
    cycle = load_cycle("udds")
    inputs = cycle_inputs(cycle)
    times = {name: [] for name in models}
    for model in models.values():
        model.simulate(1.0, method="ros2", dt=1e-2, inputs=inputs)   # compiled and loaded before timing
    for _ in range(repeats):
        for name, model in models.items():
            start = time.perf_counter()
            model.simulate(cycle.duration, method="ros2", dt=1e-2, output_dt=0.1, inputs=inputs)
            times[name].append(time.perf_counter() - start)
    return {name: min(values) for name, values in times.items()}


def _cell(seconds: float | None) -> str:
    return "failed" if seconds is None else f"{seconds:.3f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-docs", action="store_true", help="print only")
    args = parser.parse_args()
    rows = []
    for name in CARS:
        models = {"profile 3": load_vehicle(vehicle_path(name), open_loop=True), "UDDS": load_vehicle(vehicle_path(name))}
        graph = models["UDDS"].graph
        energy = sum(1 for e in graph.elements.values() if e.kind in (Kind.I, Kind.C, Kind.R))
        times = [_time(models[scenario], scenario, method, dt,
                       1 if dt < 1e-4 or (scenario == "UDDS" and name == "sedan-complete") else 3)
                 for scenario, method, dt in RUNS]
        rows.append((name, energy, len(models["UDDS"].equations().state_names), operations(models["UDDS"]), times))
        print(name, rows[-1][1:4], times, file=sys.stderr)
    (full, *_, full_times), (proper, *_, proper_times), (plain, *_, plain_times) = rows
    header = ("| | I, C, R | states | operations | " +
              " | ".join(f"{s}, {m} {dt:g} s [s]" for s, m, dt in RUNS) + " |")
    lines = [header, "|---" * (4 + len(RUNS)) + "|"]
    for name, energy, states, ops, times in rows:
        cells = " | ".join(_cell(t) for t in times)
        lines.append(f"| {name} | {energy} | {states} | {ops} | {cells} |")
    change = [("—" if a is None or b is None else f"{b / a - 1:+.0%}") for a, b in zip(full_times, proper_times)]
    lines.insert(4, f"| change | {rows[1][1] / rows[0][1] - 1:+.0%} | {rows[1][2] / rows[0][2] - 1:+.0%} | "
                 f"{rows[1][3] / rows[0][3] - 1:+.0%} | " + " | ".join(change) + " |")
    own = full_times[0], proper_times[2]
    turns = _alternating({name: load_vehicle(vehicle_path(name)) for name in ("sedan-proper", "sedan")})
    table = "\n".join(lines)
    summary = (f"The complete car at its fuel rail's step (10 µs), the proper car at 1 ms, "
               f"on profile 3: {own[0]:.2f} s → {own[1]:.2f} s ({own[1] / own[0] - 1:+.1%}; seed 000: 142 s → 12 s, −92 %). "
               f"Over UDDS at ROS2 10 ms, the plain sedan's default and the proper car's, the two taking turns, "
               f"best of 5 each: proper {turns['sedan-proper']:.3f} s against the plain sedan's {turns['sedan']:.3f} s "
               f"({turns['sedan-proper'] / turns['sedan']:.2f}×).")
    print(table)
    print(summary)
    if not args.no_docs:
        stamp = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        text = (f"# Benchmarks: the complete and the proper sedan\n\nGenerated by `python benchmarks/vehicle_reduction.py` "
                f"on {stamp} (Python {platform.python_version()}, {platform.machine()}). Operations: sympy's count of "
                f"the generated right-hand side (closed-loop car); time: the best of 3 runs (one for the 10 µs runs and "
                f"the complete car's UDDS), compiled beforehand, profile 3 open loop (30 s), UDDS closed loop (1369 s). Seed 000 reports "
                f"−86 % operations and −92 % simulation time for its reduction of 65 elements to 22.\n\n{table}\n\n"
                f"{summary}\n\nThe complete car stops at its four sequential injectors' events (about 185 a second, "
                f"each located by regula falsi); the proper car meters the fuel as their mean (θ_on/720: "
                f"docs/reduction.md, \"Averaging a switched part\"), so it takes the plain sedan's steps. The "
                f"change row compares the complete and the proper car; the plain sedan (no fuel system, 19 states) "
                f"is the reference of issue 17. The reduction itself is docs/reduction.md, \"The complete vehicle\".\n")
        (REPO / "docs" / "benchmarks-vehicle-reduction.md").write_text(text, encoding="utf-8")
        print("wrote docs/benchmarks-vehicle-reduction.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
