"""``powerbond vehicle simulate | ledger``: vehicles over drive cycles (docs/vehicles.md)."""

from __future__ import annotations

import json

import click

from powerbond.cli_support import RUNTIME_FAILURE, Progress, fail, guarded
from powerbond.errors import ModelError


@click.group()
def vehicle():
    """Vehicles over drive cycles (docs/vehicles.md)."""


@vehicle.command("simulate")
@click.option("--vehicle", "vehicle_name", default="sedan", show_default=True,
              help="A built-in vehicle or a vehicle model file.")
@click.option("--cycle", default="udds", show_default=True, help="udds, hwfet, us06, wltc3b or a CSV (t, speed).")
@click.option("--out", type=click.Path(dir_okay=False), help="Write the time series: FILE.csv or FILE.parquet.")
@click.option("--plot", type=click.Path(dir_okay=False), help="Plot speeds, engine speed, gear, pedals to FILE.png.")
@click.option("--summary", "summary_path", type=click.Path(dir_okay=False), help="Write the summary as JSON.")
@click.option("--dt", type=float, help="Fixed step [s] (default: the vehicle file's).")
@click.option("--part", "part_specs", multiple=True, metavar="SLOT=PART",
              help="Put a library part (or a file) in a slot, e.g. tyre_left=tyre_burckhardt. Repeatable.")
@click.option("--road", type=click.Path(dir_okay=False), help="Road profile CSV: distance, elevation [m].")
@click.option("--grade", type=float, help="A constant grade instead (rise/run, 0.05 = 5 %).")
@guarded
def vehicle_simulate(vehicle_name, cycle, out, plot, summary_path, dt, part_specs, road, grade):
    """Run a vehicle over a drive cycle; print distance, fuel, L/100 km, mpg, speed error, shifts."""
    from powerbond.vehicles.run import COLUMNS, TRACE_TOLERANCE, constant_grade, road_profile, simulate_vehicle

    if out and not out.lower().endswith((".csv", ".parquet")):
        raise ModelError(f"--out {out}: use a .csv or .parquet file")
    parts = {}
    for spec in part_specs:
        slot, sep, part = spec.partition("=")
        if not (sep and slot.strip() and part.strip()):
            raise ModelError(f"--part {spec!r}: expected SLOT=PART (e.g. tyre_left=tyre_burckhardt)")
        parts[slot.strip()] = part.strip()
    if road and grade is not None:
        raise ModelError("--road and --grade: give one of them")
    profile = road_profile(road) if road else constant_grade(grade) if grade is not None else None
    bar = Progress(f"{vehicle_name} over {cycle}")
    try:
        loaded, result, summary = simulate_vehicle(vehicle_name, cycle, dt=dt, parts=parts, road=profile, progress=bar)
    finally:
        bar.close()
    if out:
        result.write(out, first=COLUMNS)
    if plot:
        from powerbond.simulation.plot import plot_result

        plot_result(result, plot, signals=["v_ref", "vehicle_speed", "engine_speed", "gear", "throttle", "brake"],
                    title=f"{loaded.name} over {summary.cycle}")
    if summary_path:
        with open(summary_path, "w", encoding="utf-8") as handle:
            json.dump(summary.as_dict(), handle, indent=1)
    click.echo(summary.text())
    if summary.max_speed_error_mps > TRACE_TOLERANCE:
        fail(f"{loaded.name} does not follow {summary.cycle}: {summary.max_speed_error_mps:.3f} m/s off at "
              f"t = {summary.max_speed_error_at_s:g} s (the EPA allows {TRACE_TOLERANCE:.3f} m/s)", RUNTIME_FAILURE)


@vehicle.command("ledger")
@click.option("--vehicle", "vehicle_name", default="sedan", show_default=True, help="A built-in vehicle or a file.")
@click.option("--cycle", default="udds", show_default=True, help="A shipped cycle or a CSV (t, speed).")
@click.option("--grade", type=float, help="A constant grade (rise/run).")
@click.option("--out", type=click.Path(dir_okay=False), help="Write the ledger's entries as CSV.")
@click.option("--plot", type=click.Path(dir_okay=False), help="Draw it as a Sankey picture (PNG).")
@guarded
def vehicle_ledger(vehicle_name, cycle, grade, out, plot):
    """Where the fuel energy of a run went, per part and element; RK4 at 5 ms."""
    from powerbond.vehicles.ledger import ledger, sankey
    from powerbond.vehicles.run import constant_grade, simulate_vehicle

    bar = Progress(f"{vehicle_name} over {cycle}")
    try:
        loaded, result, summary = simulate_vehicle(vehicle_name, cycle, method="rk4", dt=0.005, energy=True,
                                                   road=constant_grade(grade) if grade is not None else None,
                                                   progress=bar)
    finally:
        bar.close()
    book = ledger(loaded, result)
    click.echo(f"{loaded.name} over {summary.cycle}: energy ledger")
    click.echo(book.text())
    if out:
        with open(out, "w", encoding="utf-8") as handle:
            handle.write("part,element,category,energy_j\n")
            handle.write(f"engine,combustion heat,heat,{book.combustion_heat!r}\n")
            for entry in book.entries:
                handle.write(f"{entry.part},{entry.element},{entry.category},{entry.energy!r}\n")
    if plot:
        sankey(book, plot, title=f"{loaded.name} over {summary.cycle}: {book.fuel_energy / 1e6:.1f} MJ of fuel")
