"""Seed 000 ch. 3's experiment on the complete sedan: MORA under the variable-throttle profile 3,
the reduced cars compared on manifold pressure, crank speed and vehicle speed and on their shift
times, the proper car written as a vehicle and checked over UDDS, HWFET and a 3 % grade.

    python examples/vehicle_reduction.py                       # 10 us steps, about 4 minutes
    python examples/vehicle_reduction.py --dt 1e-3 --write     # faster; --write ships sedan_proper.yaml
    python examples/vehicle_reduction.py --figure docs/figures/vehicle_reduction_profile3.png
"""

import argparse
from pathlib import Path

import numpy as np

from powerbond.reduction.vehicle import OUTPUTS, PINNED, operations, proper_vehicle_text, reduce_vehicle
from powerbond.vehicles.run import constant_grade, simulate_vehicle

CHOSEN = 0.98     # the threshold of the proper car: the seed's, and the last that keeps every shift
METHOD, STEP = "ros2", 0.01   # the proper car's default, the plain sedan's (docs/benchmarks-vehicle-reduction.md)
PROPER = Path(__file__).resolve().parent.parent / "src" / "powerbond" / "vehicles" / "sedan_proper.yaml"


def experiment_table(reduction) -> str:
    complete = reduction.complete
    lines = ["| model | retained activity | I, C, R kept | states | operations | shift change | " +
             " | ".join(f"{name} NRMSE / R² / max" for name in OUTPUTS) + " |", "|---" * (6 + len(OUTPUTS)) + "|",
             f"| complete | 1.0000 | {len(reduction.activity.elements)} | {len(complete.equations().state_names)} | "
             f"{operations(complete)} | — |" + " — |" * len(OUTPUTS)]
    for c in reduction.candidates:
        change = "none" if c.shift_change is None else ("**a shift lost or added**" if np.isinf(c.shift_change)
                                                         else f"**{c.shift_change:.3f} s**")
        cells = " | ".join(f"{a.nrmse:.4f} / {a.r2:.4f} / {a.max_error:.3g}" for a in c.agreements)
        lines.append(f"| {c.keep:g} | {c.retained:.4f} | {len(reduction.activity.elements) - len(c.removed)} | "
                     f"{len(c.model.equations().state_names)} | {operations(c.model)} | {change} | {cells} |")
    return "\n".join(lines)


def scenario_table(removed) -> str:
    """The proper car beside the complete one over cycles (closed loop, semi-implicit Euler 1 ms)."""
    rows = ["| scenario | complete fuel [L/100 km] | proper fuel | change | complete / proper largest speed error [m/s] | "
            "engine speed NRMSE | manifold pressure NRMSE |", "|---|---|---|---|---|---|---|"]
    for label, cycle, road in (("UDDS", "udds", None), ("HWFET", "hwfet", None), ("UDDS, 3 % grade", "udds", 0.03)):
        grade = constant_grade(road) if road else None
        _, full, s_full = simulate_vehicle("sedan-complete", cycle, method="euler-si", dt=1e-3, road=grade)
        _, proper, s_proper = simulate_vehicle("sedan-proper", cycle, method="euler-si", dt=1e-3, road=grade)
        nrmse = []
        for name in ("engine_speed", "manifold_pressure"):
            y, z = np.asarray(full[name]), np.asarray(proper[name])
            nrmse.append(float(np.sqrt(np.mean((z - y) ** 2)) / np.ptp(y)))
        rows.append(f"| {label} | {s_full.l_per_100km:.3f} | {s_proper.l_per_100km:.3f} | "
                    f"{s_proper.l_per_100km / s_full.l_per_100km - 1:+.2%} | {s_full.max_speed_error_mps:.3f} / "
                    f"{s_proper.max_speed_error_mps:.3f} | {nrmse[0]:.4f} | {nrmse[1]:.4f} |")
    return "\n".join(rows)


def figure(reduction, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = reduction.candidate(CHOSEN)
    fig, axes = plt.subplots(len(OUTPUTS), 1, figsize=(9, 7), sharex=True)
    units = {"manifold_pressure": ("manifold pressure [kPa]", 1e-3), "engine_speed": ("crank speed [rad/s]", 1.0),
             "vehicle_speed": ("vehicle speed [m/s]", 1.0)}
    for axis, name in zip(axes, OUTPUTS):
        label, scale = units[name]
        axis.plot(reduction.complete_result.t, np.asarray(reduction.complete_result[name]) * scale, label="complete")
        axis.plot(chosen.result.t, np.asarray(chosen.result[name]) * scale, "--", label=f"reduced ({CHOSEN:g})")
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
    axes[0].legend()
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("the complete and the proper sedan on profile 3")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dt", type=float, default=1e-5, help="step of the experiment [s] (the fuel rail's: 1e-5)")
    parser.add_argument("--write", action="store_true", help="write src/powerbond/vehicles/sedan_proper.yaml")
    parser.add_argument("--figure", type=Path, help="overlay of the outputs, complete and reduced (PNG)")
    args = parser.parse_args()
    reduction = reduce_vehicle("sedan-complete", "profile3", keeps=(0.99, 0.98, 0.97, 0.96), dt=args.dt)
    print(f"complete sedan on profile 3, semi-implicit Euler {args.dt:g} s; pinned {len(PINNED)} elements "
          f"(docs/reduction.md); used by expressions, kept: {', '.join(reduction.protected)}\n")
    print(experiment_table(reduction))
    chosen = reduction.candidate(CHOSEN)
    print(f"\nremoved at {CHOSEN:g}: {', '.join(chosen.removed)}")
    for averaging in reduction.averagings:
        print(averaging.line())
    for c in reduction.candidates:
        print(f"kept at {c.keep:g} by the reduction itself (its equations or its run broke without them): "
              f"{', '.join(c.structural) or 'none'}")
    print(f"shifts of the complete car [s]: {', '.join(f'{t:.3f}' for t in reduction.shifts)}")
    for c in reduction.candidates:
        if c.changes_shifts:
            print(f"at {c.keep:g} the shifts move: {', '.join(f'{t:.3f}' for t in c.shifts)} "
                  f"(removed beyond {CHOSEN:g}: {', '.join(sorted(set(c.removed) - set(chosen.removed)))})")
    if args.figure:
        figure(reduction, args.figure)
    if args.write:
        PROPER.write_text(proper_vehicle_text(
            "sedan-complete", chosen.removed, averaged=reduction.averaged, name="sedan_proper", method=METHOD, dt=STEP,
            description=(f"The proper sedan: sedan-complete reduced by MORA under profile 3 to {chosen.retained:.4f} of its "
                         f"activity (threshold {CHOSEN:g}); averaged: {', '.join(reduction.averaged) or 'nothing'}; "
                         f"removed: {', '.join(chosen.removed)}")), encoding="utf-8")
        print(f"\nwrote {PROPER}")
    if PROPER.is_file():
        print("\n" + scenario_table(chosen.removed))
