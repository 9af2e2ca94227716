"""Fuel use of the built-in vehicles over every shipped cycle, and their energy ledgers over UDDS
and HWFET, printed as the Markdown tables of docs/vehicles.md.

    python examples/fuel_per_cycle.py                 # sedan and suv
    python examples/fuel_per_cycle.py --vehicle suv
"""

import argparse

from powerbond.vehicles.cycles import CYCLES
from powerbond.vehicles.ledger import ledger
from powerbond.vehicles.run import simulate_vehicle


def cycle_table(vehicle: str) -> str:
    rows = ["| cycle | distance [km] | fuel [L] | L/100 km | mpg (US) | largest speed error [m/s] | shifts |",
            "|---|---|---|---|---|---|---|"]
    for cycle in CYCLES:
        _, _, s = simulate_vehicle(vehicle, cycle)
        error = f"{s.max_speed_error_mps:.3f} at {s.max_speed_error_at_s:g} s"
        if not s.followed:
            error = f"**{error}** (not followed)"
        rows.append(f"| {cycle.upper()} | {s.distance_m / 1000:.3f} | {s.fuel_l:.3f} | {s.l_per_100km:.2f} | "
                    f"{s.mpg_us:.1f} | {error} | {s.shifts} |")
    return "\n".join(rows)


def ledger_table(vehicle: str) -> str:
    rows = ["| cycle | fuel energy [MJ] | combustion heat | engine friction | converter | gearbox + final drive | "
            "tyres | brakes | drag | rolling (body) | dampers | closure |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for cycle in ("udds", "hwfet"):
        model, result, _ = simulate_vehicle(vehicle, cycle, method="rk4", dt=0.005, energy=True)
        book = ledger(model, result)
        parts = book.by_part()
        named = {e.element: e.energy for e in book.entries}

        def share(energy):
            return f"{energy / 1e6:.3f} ({energy / book.fuel_energy:.1%})"

        dampers = sum(v for k, v in named.items() if k.startswith("body.damper"))
        rows.append(f"| {cycle.upper()} | {book.fuel_energy / 1e6:.3f} | {share(book.combustion_heat)} | "
                    f"{share(named['engine.core.friction'])} | {share(parts['converter'])} | "
                    f"{share(parts['gearbox'] + parts['final_drive'])} | "
                    f"{share(parts['tyre_left'] + parts['tyre_right'])} | "
                    f"{share(named['wheel_left.brakes'] + named['wheel_right.brakes'])} | {share(named['body.drag'])} | "
                    f"{share(named['body.rolling_resistance'])} | {share(dampers)} | {book.closure:.1e} |")
    return "\n".join(rows)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", action="append", help="sedan, suv or a vehicle file (repeatable)")
    for vehicle in parser.parse_args().vehicle or ["sedan", "suv"]:
        print(f"\n### {vehicle}\n\n{cycle_table(vehicle)}\n\n{ledger_table(vehicle)}")
