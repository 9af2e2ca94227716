"""``powerbond vehicle simulate | ledger``: vehicles over drive cycles or on pedal profiles
(docs/vehicles.md, docs/scenarios.md)."""

from __future__ import annotations

import json

import click

from powerbond.cli_options import (FINITE, JSON_SUFFIXES, METHOD, MODEL_SUFFIXES, PLOT_SUFFIXES, POSITIVE,
                                   SERIES_SUFFIXES, TABLE_SUFFIXES, OutputFile, writable)
from powerbond.cli_support import RUNTIME_FAILURE, Progress, assignments, fail, guarded
from powerbond.errors import ModelError, SimulationError


@click.group()
def vehicle():
    """Vehicles over drive cycles (docs/vehicles.md)."""


@vehicle.command("simulate")
@click.option("--vehicle", "vehicle_name", default="sedan", show_default=True,
              help="A built-in vehicle or a vehicle model file.")
@click.option("--cycle", help="udds (default), wltc3b, a CSV (t, speed), or the EPA's procedures ftp, hwfet, us06: "
                              "the driver follows it.")
@click.option("--pedals", help="Drive open loop instead: step, ramp, profile3, brake-stop, panic-stop, the "
                               "working machine's machine-kickdown, … or a CSV (t, throttle[, brake, clutch, gear, "
                               "direction]).")
@click.option("--out", type=OutputFile(*SERIES_SUFFIXES), help="Write the time series: FILE.csv or FILE.parquet.")
@click.option("--plot", type=OutputFile(*PLOT_SUFFIXES), help="Plot speeds, engine speed, gear, pedals to FILE.png.")
@click.option("--summary", "summary_path", type=OutputFile(*JSON_SUFFIXES), help="Write the summary as FILE.json.")
@click.option("--dt", type=POSITIVE, help="Fixed step [s] (default: the vehicle file's).")
@click.option("--method", type=METHOD, help="rk4, euler-si, ros2 or mixed (default: the vehicle file's).")
@click.option("--output-dt", type=POSITIVE, default=0.1, show_default=True,
              help="Output interval [s]: the rows written, and the samples the energy ledger reads.")
@click.option("--part", "part_specs", multiple=True, metavar="SLOT=PART",
              help="Put a library part (or a file) in a slot, e.g. tyre_left=tyre_burckhardt. Repeatable.")
@click.option("--road", type=click.Path(dir_okay=False), help="Road profile CSV: distance, elevation [m].")
@click.option("--grade", type=FINITE, help="A constant grade instead (rise/run, 0.05 = 5 %).")
@click.option("--start", type=click.Choice(["hot", "cold"]), default="hot", show_default=True,
              help="The engine's start: cold at the ambient temperature (an engine with a temperature).")
@click.option("--ambient", type=FINITE, help="Ambient temperature [°C] (default the engine's, 24 °C).")
@click.option("--set", "sets", multiple=True, metavar="NAME=VALUE",
              help="Override a parameter, e.g. drawbar_load=20000 or engine.P_max=90000 (repeatable).")
@guarded
def vehicle_simulate(vehicle_name, cycle, pedals, out, plot, summary_path, dt, method, output_dt, part_specs, road,
                     grade, start, ambient, sets):
    """Run a vehicle over a drive cycle (or on pedal profiles); print distance, fuel, L/100 km, mpg,
    speed error or top speed, shifts."""
    from powerbond.vehicles.run import COLUMNS, TRACE_TOLERANCE

    try:
        loaded, result, summary = _run(vehicle_name, cycle, pedals, part_specs, road, grade, dt=dt, method=method,
                                       start=start, ambient=ambient, sets=sets, output_dt=output_dt)
    except SimulationError as error:
        if out and error.partial is not None:
            error.partial.write(writable(out), first=COLUMNS)
            raise SimulationError(f"{error} (what was computed is in {out})") from None
        raise
    if out:
        result.write(writable(out), first=COLUMNS)
    if plot:
        from powerbond.simulation.plot import plot_result

        shown = ["vehicle_speed", "engine_speed", "gear", "throttle", "brake"]
        plot_result(result, writable(plot), signals=shown if summary.max_speed_error_mps is None else ["v_ref"] + shown,
                    title=f"{loaded.name} {'on' if pedals else 'over'} {summary.cycle}")
    if summary_path:
        with open(writable(summary_path), "w", encoding="utf-8") as handle:
            json.dump(summary.as_dict(), handle, indent=1)
    click.echo(summary.text())
    if not summary.followed:
        fail(f"{loaded.name} does not follow {summary.cycle}: {summary.max_speed_error_mps:.3f} m/s off at "
             f"t = {summary.max_speed_error_at_s:g} s (the EPA allows {TRACE_TOLERANCE:.3f} m/s)", RUNTIME_FAILURE)


def _run(vehicle_name, cycle, pedals, part_specs, road, grade, *, dt, method, energy=True, start="hot",
         ambient=None, sets=(), output_dt=0.1):
    """The vehicle over its cycle or on its pedals (one of them), with the progress bar:
    ``(model, result, summary)``."""
    from powerbond.vehicles.run import simulate_pedals, simulate_vehicle

    if cycle and pedals:
        raise ModelError("--cycle and --pedals: give one of them (a driver follows a cycle; pedals drive open loop)")
    bar = Progress(f"{vehicle_name} {'on' if pedals else 'over'} {pedals or cycle or 'its cycle'}")
    options = dict(dt=dt, method=method, energy=energy, parts=_parts(part_specs), road=_road(road, grade), progress=bar,
                   params=assignments(sets, "--set") or None, output_dt=output_dt)
    try:
        if pedals:
            if start != "hot" or ambient is not None:
                raise ModelError("--start and --ambient go with a cycle (the pedal scenarios start hot)")
            return simulate_pedals(vehicle_name, pedals, **options)
        return simulate_vehicle(vehicle_name, cycle, start=start, ambient=ambient, **options)
    finally:
        bar.close()


def _parts(specs) -> dict[str, str]:
    parts = {}
    for spec in specs:
        slot, sep, part = spec.partition("=")
        if not (sep and slot.strip() and part.strip()):
            raise ModelError(f"--part {spec!r}: expected SLOT=PART (e.g. tyre_left=tyre_burckhardt)")
        parts[slot.strip()] = part.strip()
    return parts


def _road(road, grade):
    from powerbond.vehicles.run import constant_grade, road_profile

    if road and grade is not None:
        raise ModelError("--road and --grade: give one of them")
    return road_profile(road) if road else constant_grade(grade) if grade is not None else None


@vehicle.command("ledger")
@click.option("--vehicle", "vehicle_name", default="sedan", show_default=True, help="A built-in vehicle or a file.")
@click.option("--cycle", help="A shipped cycle (default udds) or a CSV (t, speed).")
@click.option("--pedals", help="Or a pedal profile (open loop): a shipped name or a CSV.")
@click.option("--part", "part_specs", multiple=True, metavar="SLOT=PART", help="Put a part in a slot. Repeatable.")
@click.option("--road", type=click.Path(dir_okay=False), help="Road profile CSV: distance, elevation [m].")
@click.option("--grade", type=FINITE, help="A constant grade (rise/run).")
@click.option("--method", type=METHOD, default="rk4", show_default=True, help="rk4, euler-si, ros2 or mixed.")
@click.option("--dt", type=POSITIVE, default=0.005, show_default=True,
              help="Fixed step [s] (sedan-complete's fuel system: 1e-4).")
@click.option("--output-dt", type=POSITIVE, default=0.1, show_default=True,
              help="Output interval [s]: the rows written, and the samples the energy ledger reads.")
@click.option("--out", type=OutputFile(*TABLE_SUFFIXES), help="Write the ledger's entries as FILE.csv.")
@click.option("--plot", type=OutputFile(*PLOT_SUFFIXES), help="Draw it as a Sankey picture (PNG).")
@click.option("--start", type=click.Choice(["hot", "cold"]), default="hot", show_default=True, help="The engine's start.")
@click.option("--ambient", type=FINITE, help="Ambient temperature [°C].")
@click.option("--set", "sets", multiple=True, metavar="NAME=VALUE", help="Override a parameter (repeatable).")
@guarded
def vehicle_ledger(vehicle_name, cycle, pedals, part_specs, road, grade, method, dt, output_dt, out, plot, start,
                   ambient, sets):
    """Where the fuel energy of a run went, per part and element (RK4 at 5 ms by default)."""
    from powerbond.vehicles.ledger import ledger, sankey
    from powerbond.vehicles.run import TRACE_TOLERANCE

    try:
        loaded, result, summary = _run(vehicle_name, cycle, pedals, part_specs, road, grade, dt=dt, method=method,
                                       start=start, ambient=ambient, sets=sets, output_dt=output_dt)
    except SimulationError as error:
        raise ModelError(f"no ledger: the run failed ({error}); a ledger needs a complete run") from None
    book = ledger(loaded, result)
    click.echo(f"{loaded.name} over {summary.cycle}: energy ledger")
    click.echo(book.text())
    if out:
        with open(writable(out), "w", encoding="utf-8") as handle:
            handle.write("part,element,category,energy_j\n")
            handle.write(f"engine,combustion heat,heat,{book.combustion_heat!r}\n")
            for entry in book.entries:
                handle.write(f"{entry.part},{entry.element},{entry.category},{entry.energy!r}\n")
    if plot:
        sankey(book, writable(plot),
               title=f"{loaded.name} over {summary.cycle}: {book.fuel_energy / 1e6:.1f} MJ of fuel")
    if not summary.followed:
        fail(f"the ledger is of a run that did not follow {summary.cycle}: {loaded.name} was "
             f"{summary.max_speed_error_mps:.3f} m/s off at t = {summary.max_speed_error_at_s:g} s (the EPA allows "
             f"{TRACE_TOLERANCE:.3f} m/s)", RUNTIME_FAILURE)


@vehicle.command("label")
@click.option("--vehicle", "vehicle_name", default="sedan", show_default=True,
              help="A built-in vehicle, a vehicle file or a spec sheet.")
@click.option("--ambient", type=FINITE, help="Ambient temperature [°C] (default 24 °C).")
@click.option("--summary", "summary_path", type=OutputFile(*JSON_SUFFIXES), help="Write the figures as FILE.json.")
@guarded
def vehicle_label(vehicle_name, ambient, summary_path):
    """The window sticker's figures: FTP-75 from a cold start and the highway test as the EPA runs
    them, combined 55/45, and the EPA's derived five-cycle (adjusted) city, highway and combined."""
    from powerbond.vehicles.procedures import label_figures
    from powerbond.vehicles.run import simulate_vehicle

    runs = {}
    for cycle, start in (("ftp", "cold"), ("hwfet", "hot")):
        bar = Progress(f"{vehicle_name} over {cycle}")
        try:
            runs[cycle] = simulate_vehicle(vehicle_name, cycle, start=start, ambient=ambient, progress=bar)[2]
        finally:
            bar.close()
        click.echo(runs[cycle].text())
    figures = label_figures(runs["ftp"].mpg_us, runs["hwfet"].mpg_us)
    click.echo(f"city {figures['city']:.1f}, highway {figures['highway']:.1f}, combined {figures['combined']:.1f} mpg "
               f"(unadjusted); label {figures['label_city']:.1f} / {figures['label_highway']:.1f} / "
               f"{figures['label_combined']:.1f} mpg (the EPA's derived five-cycle)")
    if summary_path:
        with open(writable(summary_path), "w", encoding="utf-8") as handle:
            json.dump({"figures": figures, "ftp": runs["ftp"].as_dict(), "hwfet": runs["hwfet"].as_dict()}, handle,
                      indent=1)
    for summary in runs.values():
        if not summary.followed:
            fail(f"{summary.vehicle} does not follow {summary.cycle}: {summary.max_speed_error_mps:.3f} m/s off",
                 RUNTIME_FAILURE)


@vehicle.command("from-spec")
@click.argument("spec", type=click.Path(dir_okay=False))
@click.option("--out", type=OutputFile(*MODEL_SUFFIXES), required=True,
              help="The vehicle model file to write (YAML): slots from the part library, derivations as comments.")
@guarded
def vehicle_from_spec(spec, out):
    """Write a vehicle model file from a spec sheet (docs/vehicles.md "Your own vehicle"): every
    derived value with its derivation, the defaulted ones listed. It loads, simulates and can be
    edited; `--vehicle SPEC.yaml` takes the spec directly wherever a vehicle is."""
    from pathlib import Path

    from powerbond.vehicles.compose import spec_vehicle
    from powerbond.vehicles.slots import load_vehicle

    written = spec_vehicle(Path(spec))
    target = Path(writable(out))
    target.write_text(written.text, encoding="utf-8")
    model = load_vehicle(target)   # what was written loads: slots, schedule, causality
    click.echo(f"{target}: {model.name}, {len(model.graph.elements)} elements, {len(written.defaults)} values defaulted")
    for key, why in written.defaults.items():
        click.echo(f"  {key}: {why}")
