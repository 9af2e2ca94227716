"""sedan-planetary (seed 003's parts on the sedan: docs/sedan-planetary.md) against the plain sedan over
UDDS, in one process, each with its default method and step: wall time (loading included, the models
compiled before), events, fuel and the largest speed error; sedan-planetary again at half and at a
quarter of its step, to show what the step costs in fuel and in time. Issue 20's goal: within 3x the
sedan's time.

    python benchmarks/sedan_planetary_udds.py        (writes docs/benchmarks-sedan-planetary.md)
"""

from __future__ import annotations

import argparse
import collections
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from timing import best, generated_by  # noqa: E402

DOC = HERE.parent / "docs" / "benchmarks-sedan-planetary.md"


def measure(vehicle: str, *, cycle, repeats: int, dt: float | None = None) -> dict:
    from powerbond.vehicles.run import simulate_vehicle

    outcome = {}

    def once():
        outcome["run"] = simulate_vehicle(vehicle, cycle, energy=False, dt=dt)

    once()   # compiles, warms the caches
    wall = best(once, repeats)
    model, result, summary = outcome["run"]
    kinds = collections.Counter(name.rsplit(".", 1)[-1] for _, name in result.events)
    return {"vehicle": vehicle, "step": dt or model.settings.dt, "method": model.settings.method, "wall": wall,
            "events": len(result.events), "kinds": kinds.most_common(3), "fuel": summary.fuel_kg,
            "error": summary.max_speed_error_mps, "at": summary.max_speed_error_at_s}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="best of this many runs of each vehicle at its own step (the smaller steps: 1)")
    parser.add_argument("--no-write", action="store_true", help="print only")
    options = parser.parse_args()
    from powerbond.vehicles.cycles import Cycle, load_cycle

    udds = load_cycle("udds")
    first = udds.time <= 40.0
    cycles = {"UDDS, first 40 s": Cycle("udds40", udds.time[first], udds.speed[first]), "UDDS": udds}
    rows = []
    for label, cycle in cycles.items():
        sedan = measure("sedan", cycle=cycle, repeats=options.repeats)
        planetary = measure("sedan-planetary", cycle=cycle, repeats=options.repeats)
        half = measure("sedan-planetary", cycle=cycle, repeats=1, dt=planetary["step"] / 2)
        quarter = measure("sedan-planetary", cycle=cycle, repeats=1, dt=planetary["step"] / 4)
        rows += [(label, sedan, sedan), (label, planetary, sedan), (label, half, sedan), (label, quarter, sedan)]
    lines = [
        "# Benchmark: sedan-planetary over UDDS against the sedan", "",
        generated_by("python benchmarks/sedan_planetary_udds.py") + " One process; each vehicle compiled "
        "before it is timed; `simulate_vehicle(VEHICLE, cycle, energy=False)` with loading, each vehicle at its "
        f"own step best of {options.repeats}, the smaller steps once. Issue 20's goal: within 3× the sedan's time.", "",
        "| cycle | vehicle | method, step | wall [s] | × sedan | events (most) | fuel [kg] | largest speed error [m/s] |",
        "|---|---|---|---|---|---|---|---|"]
    for label, row, sedan in rows:
        kinds = ", ".join(f"{kind} {count}" for kind, count in row["kinds"])
        lines.append(f"| {label} | `{row['vehicle']}` | {row['method']}, {row['step'] * 1e3:g} ms | {row['wall']:.3f} | "
                     f"{row['wall'] / sedan['wall']:.1f}× | {row['events']} ({kinds}) | {row['fuel']:.5f} | "
                     f"{row['error']:.3f} at {row['at']:g} s |")
    text = "\n".join(lines) + "\n"
    print(text)
    if not options.no_write:
        DOC.write_text(text)
        print(f"wrote {DOC}")


if __name__ == "__main__":
    main()
