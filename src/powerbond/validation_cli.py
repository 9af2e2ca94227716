"""``powerbond validate`` and ``powerbond calibrate``: a vehicle against logged drives (docs/validation.md).

Exit codes as every command (cli_support): 0 whenever a comparison was made — a trace the vehicle
could not follow is in the table, not a failure; 2 bad input (a log without time, an unknown
unit, a --fit that names nothing); 1 a run that failed (what was computed is written with --out).
"""

from __future__ import annotations

import dataclasses
import json
import warnings

import click

from powerbond.cli_options import (FINITE, JSON_SUFFIXES, METHOD, MODEL_SUFFIXES, PLOT_SUFFIXES, POSITIVE,
                                   SERIES_SUFFIXES, OutputFile, writable)
from powerbond.cli_support import guarded
from powerbond.errors import ModelError, PowerbondWarning, SimulationError

LOG_HELP = ("The log: CSV (comma, semicolon or tab), Parquet, an OBD-II logger's CSV or NMEA 0183 "
            "(docs/validation.md).")
COLUMN_HELP = ("Map a signal to a column: SIGNAL=COLUMN[:UNIT], e.g. speed=Dyno_Spd:mph (no unit: SI). "
               "Repeatable.")


def log_options(command):
    """The options that read logs, shared by validate and calibrate."""
    options = [
        click.option("--vehicle", "vehicle_name", required=True, help="A built-in vehicle, a vehicle file or a spec sheet."),
        click.option("--log", "log_path", required=True, type=click.Path(dir_okay=False), help=LOG_HELP),
        click.option("--gps", "gps_path", type=click.Path(dir_okay=False),
                     help="An NMEA 0183 file joined by time (its lag removed by the speeds' cross-correlation)."),
        click.option("--column", "column_specs", multiple=True, metavar="SIGNAL=COLUMN[:UNIT]", help=COLUMN_HELP),
        click.option("--fuel-density", type=POSITIVE,
                     help="[kg/L] for a volumetric fuel rate (default: the vehicle's fuel, gasoline 0.745, diesel 0.832)."),
        click.option("--start", type=click.Choice(["hot", "cold"]),
                     help="The engine's start (default: from the log's coolant temperature, else warm)."),
        click.option("--ambient", type=FINITE, help="Ambient temperature [°C] (default the engine's, 24 °C)."),
        click.option("--smooth", type=POSITIVE, help="Also compare centred moving averages over this many seconds."),
        click.option("--dt", type=POSITIVE, help="Fixed step [s] (default: the vehicle file's)."),
        click.option("--method", type=METHOD, help="rk4, euler-si, ros2 or mixed (default: the vehicle file's)."),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def read_logs(log_path, gps_path, column_specs, *, fuel_density):
    """The log (and the GPS joined to it) as one frame in SI units, and the notes on what was dropped."""
    from powerbond.logs import join_logs, read_log

    frame = read_log(log_path, columns=column_specs, fuel_density=fuel_density)
    notes = [f"{log_path}: {problem}" for problem in frame.attrs.get("problems", [])]
    if gps_path:
        gps = read_log(gps_path, kind="nmea")
        notes += [f"{gps_path}: {problem}" for problem in gps.attrs.get("problems", [])]
        frame, lags = join_logs(frame, gps)
        notes += [f"{name} lags the log by {lag:.2f} s (removed)" for name, lag in lags.items()]
    for source, gaps in frame.attrs.get("gaps", {}).items():
        if gaps:
            notes.append(f"{source}: gaps " + ", ".join(f"{a:g}–{b:g} s" for a, b in gaps) + " (not bridged)")
    return frame, notes


def _loaded(vehicle_name, fuel_density):
    """The vehicle loaded, and the fuel density [kg/L] for volumetric fuel rates: given, else its fuel's."""
    from powerbond.vehicles.run import FuelProperties, vehicle_path
    from powerbond.vehicles.slots import load_vehicle

    model = load_vehicle(vehicle_path(vehicle_name))
    return model, fuel_density if fuel_density is not None else FuelProperties.of(model).density


@click.command("validate")
@log_options
@click.option("--road", type=click.Path(dir_okay=False), help="Road profile CSV: distance, elevation [m] (default: the log's).")
@click.option("--elevation", type=click.Path(dir_okay=False),
              help="An elevation profile CSV (distance, elevation [m]) smoothed like a logged altitude.")
@click.option("--open-loop", is_flag=True, help="Drive on the logged throttle (a throttle column) instead of "
                                                "the driver following the logged speed (seed 000's inputs).")
@click.option("--span", type=POSITIVE, help="The LOESS span of the elevation's smoothing (a share of the points).")
@click.option("--json", "json_path", type=OutputFile(*JSON_SUFFIXES), help="Write the comparison as FILE.json.")
@click.option("--plot", type=OutputFile(*PLOT_SUFFIXES), help="Overlays, residuals and scatter per signal: FILE.png.")
@click.option("--out", type=OutputFile(*SERIES_SUFFIXES), help="Write the aligned series (log and model): CSV or Parquet.")
@click.option("--road-plot", type=OutputFile(*PLOT_SUFFIXES),
              help="Plot the logged and the smoothed elevation and the grade: FILE.png (a road from the log's heights).")
@click.option("--road-out", type=OutputFile(".csv"), help="Write the smoothed road (distance, elevation) as a --road CSV.")
@guarded
def validate_command(vehicle_name, log_path, gps_path, column_specs, fuel_density, start, ambient, smooth, dt, method,
                     road, elevation, open_loop, span, json_path, plot, out, road_plot, road_out):
    """Drive a vehicle along a logged drive and compare it, signal by signal (R², regression R²,
    NRMSE, bias, largest error, lag, totals): seed 000's Table 4-6 for your car."""
    from powerbond.validation.run import validate

    model, density = _loaded(vehicle_name, fuel_density)
    frame, notes = read_logs(log_path, gps_path, column_specs, fuel_density=density)
    road_table = profile = None
    if road:
        from powerbond.vehicles.run import road_profile

        road_table = road_profile(road)
    if elevation:
        from powerbond.logs.road import read_elevation

        profile = read_elevation(elevation)
    try:
        done = validate(vehicle_name, frame, name=str(log_path), road=road_table, start=start, ambient=ambient,
                        smooth_s=smooth, dt=dt, method=method, span=span, elevation=profile, open_loop=open_loop,
                        model=model)
    except SimulationError as error:
        if out and error.partial is not None:
            error.partial.write(writable(out))
            raise SimulationError(f"{error} (what was computed is in {out})") from None
        raise
    validation = done.validation
    if notes:
        validation = dataclasses.replace(validation, notes=tuple(notes) + validation.notes)
    click.echo(validation.table())
    if json_path:
        with open(writable(json_path), "w", encoding="utf-8") as handle:
            json.dump(validation.as_json(), handle, indent=1)
    if plot:
        from powerbond.validation.plot import plot_validation

        plot_validation(done, writable(plot))
    if out:
        _write_series(aligned_frame(done), writable(out))
    if (road_plot or road_out) and done.road is None:
        warnings.warn("--road-plot/--road-out: the road was not smoothed from the log's heights (given, flat or "
                      "a logged grade): nothing written", PowerbondWarning, stacklevel=1)
    elif road_plot or road_out:
        from powerbond.logs.road import plot_road

        if road_plot:
            plot_road(done.road, writable(road_plot))
        if road_out:
            done.road.to_csv(writable(road_out))


def aligned_frame(done):
    """The log's time, each compared logged signal and the model's (``model_SIGNAL``), in SI units."""
    import pandas as pd

    from powerbond.validation.compare import model_at_log

    columns = {"time": done.drive.frame["time"].to_numpy(float)}
    for signal, values in model_at_log(done.drive, done.result).items():
        columns[signal] = done.drive.frame[signal].to_numpy(float)
        columns[f"model_{signal}"] = values
    return pd.DataFrame(columns)


def _write_series(frame, path: str):
    if path.lower().endswith(".parquet"):
        frame.to_parquet(path, index=False)
    else:
        frame.to_csv(path, index=False)


@click.command("calibrate")
@log_options
@click.option("--fit", "fit_specs", multiple=True, metavar="NAME[=LO:HI]",
              help="A parameter (engine.p_0) or, for a spec sheet, a spec key (engine.peak_efficiency) to fit. Repeatable.")
@click.option("--target", "targets", required=True, help="The logged signals to match, comma-separated (engine_speed,fuel_rate).")
@click.option("--identify", help="Take from the log first, comma-separated: ratios (the gear ratios), idle (the idle speed).")
@click.option("--check", "check_path", type=click.Path(dir_okay=False),
              help="A second log (same columns) the fit is checked on, not fitted to.")
@click.option("--check-vehicle", help="The vehicle --check is driven by, the identified and fitted values set "
                                     "in it (default --vehicle; the same car at another test mass is another spec).")
@click.option("--max-runs", type=click.IntRange(1, 10000), default=60, show_default=True,
              help="The most runs the least-squares fit takes.")
@click.option("--out", type=OutputFile(*MODEL_SUFFIXES), required=True, help="The calibrated vehicle file to write (YAML).")
@click.option("--json", "json_path", type=OutputFile(*JSON_SUFFIXES), help="Write the before/after comparisons as FILE.json.")
@guarded
def calibrate_command(vehicle_name, log_path, gps_path, column_specs, fuel_density, start, ambient, smooth, dt, method,
                      fit_specs, targets, identify, check_path, check_vehicle, max_runs, out, json_path):
    """Fit a vehicle's parameters (or spec keys) to a log by least squares over compiled runs; a
    before/after table on the log and on --check; the calibrated vehicle written as a file that loads."""
    from pathlib import Path

    from powerbond.validation.calibrate import calibrate, calibrated_text, parse_fit
    from powerbond.vehicles.slots import load_vehicle

    fit = [parse_fit(text) for text in fit_specs]
    chosen_targets = [t.strip() for t in targets.split(",") if t.strip()]
    identified = tuple(t.strip() for t in (identify or "").split(",") if t.strip())
    if not fit and not identified:
        raise ModelError("nothing to calibrate: give --fit NAME[=LO:HI] or --identify ratios,idle")
    _, density = _loaded(vehicle_name, fuel_density)
    frame, notes = read_logs(log_path, gps_path, column_specs, fuel_density=density)
    check = read_logs(check_path, None, column_specs, fuel_density=density)[0] if check_path else None
    result = calibrate(vehicle_name, frame, fit=fit, targets=chosen_targets, name=str(log_path), check=check,
                       check_name=str(check_path), check_vehicle=check_vehicle, identify=identified, start=start, ambient=ambient, dt=dt,
                       method=method, smooth_s=smooth, max_runs=max_runs)
    for note in notes:
        click.echo(f"note: {note}")
    click.echo(result.table(chosen_targets))
    target = Path(writable(out))
    target.write_text(calibrated_text(vehicle_name, result), encoding="utf-8")
    load_vehicle(target)    # what was written loads
    click.echo(f"{target}: the calibrated vehicle")
    if json_path:
        entries = {"fitted": [f.__dict__ for f in result.fitted], "identified": result.identified, "runs": result.runs,
                   "seconds": result.seconds, "before": result.before.as_json(), "after": result.after.as_json()}
        if result.check_before is not None:
            entries.update(check_before=result.check_before.as_json(), check_after=result.check_after.as_json())
        with open(writable(json_path), "w", encoding="utf-8") as handle:
            json.dump(entries, handle, indent=1)


__all__ = ["calibrate_command", "validate_command"]
