"""The command line: ``powerbond check | equations | linearize | simulate | activity | reduce |
partition | modes | bode | draw MODEL``, ``powerbond vehicle …`` (``vehicle_cli.py``),
``powerbond validate | calibrate`` (``validation_cli.py``), ``powerbond sweep`` and ``vehicle sweep``
(``sweep_cli.py``), ``powerbond export c`` (``export_cli.py``).

Exit codes (``cli_support.py``): 0 ok; 2 bad input (one paragraph naming the culprit, never a
traceback); 1 a run-time failure (a blow-up: the message gives the time and the states, and what
was computed is written). Numbers and files to write are checked while the options are read
(``cli_options.py``): nothing is loaded or run for a bad one, and no file is written.
"""

from __future__ import annotations

import json
import os

import click

from powerbond.cli_options import (DRAWING_SUFFIXES, FINITE, MAX_FREQUENCY_POINTS, METHOD, MODEL_SUFFIXES,
                                   PLOT_SUFFIXES, POSITIVE, SERIES_SUFFIXES, TABLE_SUFFIXES, Count, OutputFile,
                                   OutputFolder, Share, writable)
from powerbond.cli_support import Progress, assignments as _assignments, guarded
from powerbond.errors import ModelError, SimulationError
from powerbond.export_cli import export_command
from powerbond.sweep_cli import sweep_command, vehicle_sweep_command
from powerbond.validation_cli import calibrate_command, validate_command
from powerbond.vehicle_cli import vehicle


def _input_tables(specs: tuple[str, ...]) -> dict:
    """``--input NAME=FILE:COLUMN`` (FILE relative to the current directory) → ``{NAME: Table}``."""
    if not specs:
        return {}
    from powerbond.modelfile.csv_input import read_column

    parsed = {}
    for spec in specs:
        name, sep, rest = spec.partition("=")
        file, colon, column = rest.rpartition(":")
        name, file, column = name.strip(), file.strip(), column.strip()
        if not (sep and colon and name and file and column):
            raise ModelError(f"--input {spec!r}: expected NAME=FILE:COLUMN (e.g. v_ref=trace.csv:speed)")
        if name in parsed:
            raise ModelError(f"--input {spec!r}: input '{name}' is given twice")
        parsed[name] = (file, column)
    return {name: read_column(file, column, name=name) for name, (file, column) in parsed.items()}


def _load(path: str):
    from powerbond.simulation.model import load

    return load(path)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="powerbond")
def main():
    """powerbond: bond graph models of vehicles and powertrains — causality, equations, fast simulation."""


model_argument = click.argument("model", type=click.Path(dir_okay=False))
set_option = click.option("--set", "sets", multiple=True, metavar="NAME=VALUE", help="Override a parameter (repeatable).")


@main.command()
@model_argument
@guarded
def check(model):
    """Validate MODEL: structure, expressions, names, causality, the values of its parameters and
    initial states, and its simulation settings."""
    loaded = _load(model)
    equations = loaded.equations()
    loaded.check_values()
    loaded.run_settings()
    from powerbond.equations.display import causality_report

    graph = loaded.graph
    count = len(equations.state_names)
    click.echo(f"{loaded.name}: ok — {len(graph.elements)} elements, {len(graph.bonds)} bonds, "
               f"{count} state{'' if count == 1 else 's'}")
    for line in causality_report(equations):
        if line == "causality:":
            break
        click.echo(f"  {line}")


@main.command()
@model_argument
@click.option("--latex", is_flag=True, help="Print LaTeX instead of plain text.")
@guarded
def equations(model, latex):
    """Print the state equations of MODEL (with the causality report)."""
    click.echo(_load(model).equations_text(latex=latex), nl=False)


@main.command()
@model_argument
@set_option
@click.option("--at", "at", multiple=True, metavar="STATE=VALUE", help="Operating point (default: the initial state).")
@click.option("--time", "time", type=FINITE, default=0.0, show_default=True, help="Time of the operating point [s].")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@guarded
def linearize(model, sets, at, time, as_json):
    """A, B, C, D of MODEL by exact differentiation; inputs are the sources, outputs the efforts and flows."""
    import numpy as np

    linear = _load(model).linearize(params=_assignments(sets, "--set"), at=_assignments(at, "--at"), t=time)
    if as_json:
        click.echo(json.dumps(linear.to_dict()))
        return
    with np.printoptions(precision=6, suppress=False, linewidth=120):
        click.echo(f"states: {', '.join(linear.states)}\ninputs: {', '.join(linear.inputs)}")
        for name in "ABCD":
            click.echo(f"{name} =\n{getattr(linear, name)}")
        click.echo("eigenvalues:")
        for value in linear.eigenvalues():
            click.echo(f"  {value.real:.6g} {'+' if value.imag >= 0 else '-'} {abs(value.imag):.6g}j")


def run_options(command):
    """The options of a simulation run, shared by ``simulate`` and ``activity``."""
    options = [
        click.option("--t-end", type=POSITIVE, help="End time [s] (default: the file's simulation: section, else 10)."),
        click.option("--dt", type=POSITIVE,
                     help="Step [s] of rk4 / euler-si / ros2 / mixed; the largest step of the variable-step methods."),
        click.option("--method", type=METHOD,
                     help="rk4, euler-si, ros2, mixed, or a scipy method: LSODA (default), RK45, DOP853, Radau, BDF."),
        click.option("--output-dt", type=POSITIVE, help="Output interval [s] (default t_end/1000)."),
        click.option("--rtol", type=POSITIVE, help="Relative tolerance of variable-step methods (default 1e-6)."),
        click.option("--atol", type=POSITIVE, help="Absolute tolerance of variable-step methods (default 1e-9)."),
        set_option,
        click.option("--input", "input_specs", multiple=True, metavar="NAME=FILE:COLUMN",
                     help="Drive input NAME by COLUMN of the CSV FILE over its time column (repeatable)."),
        click.option("--backend", type=click.Choice(["auto", "c", "python"]), default="auto", show_default=True),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def _run_settings(loaded, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend) -> dict:
    """Keyword arguments of ``Model.simulate`` / ``Model.activity`` from the run options, checked
    against the ``loaded`` model's end time before anything runs or is written."""
    loaded.run_settings(t_end, dt=dt, method=method, output_dt=output_dt, rtol=rtol, atol=atol)
    return dict(t_end=t_end, dt=dt, method=method, params=_assignments(sets, "--set"), output_dt=output_dt,
                rtol=rtol, atol=atol, backend=backend, inputs=_input_tables(input_specs) or None)


@main.command()
@model_argument
@run_options
@click.option("--out", type=OutputFile(*SERIES_SUFFIXES), help="Write the results: FILE.csv or FILE.parquet.")
@click.option("--bonds", is_flag=True, help="Also write every bond's effort, flow and power.")
@click.option("--plot", type=OutputFile(*PLOT_SUFFIXES), help="Plot chosen signals to FILE.png (or .svg, .pdf).")
@click.option("--signals", help="Comma-separated signals to plot (default: the states).")
@click.option("--columns", help="Comma-separated columns to write after t (default all); the run then "
                                "computes and keeps only the outputs these and --signals need.")
@guarded
def simulate(model, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend, out, bonds, plot, signals,
             columns):
    """Simulate MODEL and write/plot the results."""
    loaded = _load(model)
    chosen = _names(signals)
    written = _names(columns)
    if written is not None and bonds:
        raise click.UsageError("--bonds writes every bond's columns; name them in --columns instead")
    settings = _run_settings(loaded, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend)
    if written is not None:
        settings["outputs"] = written + (chosen or [])
    bar = Progress(loaded.name)
    try:
        result = loaded.simulate(settings.pop("t_end"), progress=bar, **settings)
    except SimulationError as error:
        bar.close()
        if error.partial is not None:
            _write(error.partial, out=out, bonds=bonds, plot=plot, signals=chosen, title=loaded.name, columns=written)
        raise
    bar.close()
    _write(result, out=out, bonds=bonds, plot=plot, signals=chosen, title=loaded.name, columns=written)
    click.echo(f"{loaded.name}: simulated {result.t[-1]:g} s with {result.method}, {len(result.t)} samples"
               + (f" → {out}" if out else "") + (f", plot → {plot}" if plot else ""))


@main.command()
@model_argument
@run_options
@click.option("--out", type=OutputFile(*TABLE_SUFFIXES), help="Write the ranked table to FILE.csv.")
@click.option("--bonds", "bonds_out", type=OutputFile(*TABLE_SUFFIXES), help="Write every bond's activity to FILE.csv.")
@click.option("--plot", type=OutputFile(*PLOT_SUFFIXES), help="A ranked bar chart of the activity indices, FILE.png.")
@guarded
def activity(model, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend, out, bonds_out, plot):
    """Rank MODEL's I, C and R elements by activity ∫|P| dt over a run (MORA, docs/activity.md)."""
    loaded = _load(model)
    settings = _run_settings(loaded, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend)
    ranked = loaded.activity(settings.pop("t_end"), bonds=bool(bonds_out), **settings)
    click.echo(ranked.text())
    if out:
        ranked.write(writable(out))
    if bonds_out:
        import pandas as pd

        pd.DataFrame(ranked.bonds, columns=["bond", "activity"]).to_csv(writable(bonds_out), index=False,
                                                                        float_format="%.10g")
    if plot:
        ranked.plot(writable(plot))


@main.command()
@model_argument
@run_options
@click.option("--keep", "keeps", type=Share(), multiple=True, required=True,
              help="Activity share to keep, e.g. 0.98 (repeatable: a sweep, writing OUT_0.98.yaml, …).")
@click.option("--pin", "pins", multiple=True, metavar="NAME", help="An element never removed (repeatable).")
@click.option("--outputs", help="Comma-separated signals to compare (default: kept I flows and C efforts).")
@click.option("--out", type=OutputFile(*MODEL_SUFFIXES), required=True, help="The reduced model file (.yaml).")
@click.option("--report", type=OutputFolder(), help="Write DIR/report.md and overlay figures.")
@click.option("--average-below", type=click.FloatRange(0, 1), default=1e-3, show_default=True,
              help="Replace a switched variable that declares its mean by that mean when its ripple is at most "
                   "this share of the activity; 0: never (docs/reduction.md).")
@guarded
def reduce(model, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend, keeps, pins, outputs, out,
           report, average_below):
    """Reduce MODEL by MORA: remove the least active elements while the kept activity stays >= --keep."""
    from pathlib import Path

    from powerbond.reduction.sweep import reduce_sweep

    loaded = _load(model)
    settings = _run_settings(loaded, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend)
    chosen = [s.strip() for s in outputs.split(",") if s.strip()] if outputs else None
    sweep = reduce_sweep(loaded, keeps=keeps, pinned=pins, outputs=chosen, out=Path(out),
                         report=Path(report) if report else None, t_end=settings.pop("t_end"), settings=settings,
                         average_below=average_below)
    click.echo(sweep.summary)
    if sweep.report:
        click.echo(f"report → {sweep.report}")
    failed = [row for row in sweep.rows if row.error]
    if failed:
        raise SimulationError(f"{len(failed)} reduced model(s) failed: " + "; ".join(r.error for r in failed))


@main.command()
@model_argument
@run_options
@click.option("--threshold", type=Share(closed=False), required=True,
              help="Cut bonds below this share of their junction's activity (between 0 and 1).")
@click.option("--out", type=OutputFolder(), required=True, help="Directory for the subsystems' files.")
@guarded
def partition(model, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend, threshold, out):
    """Split MODEL where a bond carries little of its junction's activity (one-way coupling)."""
    from powerbond.reduction.partition import run_partition

    loaded = _load(model)
    settings = _run_settings(loaded, t_end, dt, method, output_dt, rtol, atol, sets, input_specs, backend)
    done = run_partition(loaded, threshold=threshold, out=out, t_end=settings.pop("t_end"), settings=settings)
    click.echo(done.summary)


@main.command()
@model_argument
@set_option
@click.option("--at", multiple=True, metavar="STATE=VALUE", help="Operating point: a state's value (repeatable).")
@click.option("--time", type=FINITE, default=0.0, show_default=True, help="Time of the operating point [s].")
@click.option("--json", "as_json", is_flag=True, help="Print the modes as JSON.")
@guarded
def modes(model, sets, at, time, as_json):
    """The linear modes of MODEL: natural frequency, damping ratio and the states taking part."""
    from powerbond.analysis import modes as find_modes

    linear = _load(model).linearize(params=_assignments(sets, "--set"), at=_assignments(at, "--at"), t=time)
    found = find_modes(linear)
    if as_json:
        click.echo(json.dumps([mode.to_dict() for mode in found]))
        return
    click.echo(f"{'eigenvalue':>28} {'f [Hz]':>10} {'damping':>9}  states (participation)")
    for mode in found:
        value = mode.eigenvalue
        shown = ", ".join(f"{name} {share:.2f}" for name, share in mode.participation[:4])
        click.echo(f"{value.real:>13.6g} {'+' if value.imag >= 0 else '-'} {abs(value.imag):<12.6g}j "
                   f"{mode.frequency_hz:>10.4g} {mode.damping_ratio:>9.4f}  {shown}")


@main.command()
@model_argument
@set_option
@click.option("--input", "input_name", required=True, help="The input: a source's name (see `linearize`).")
@click.option("--output", "output_name", required=True, help="The output: NAME.e or NAME.f of a one-port element.")
@click.option("--from", "low", type=POSITIVE, default=0.01, show_default=True, help="Lowest frequency [Hz].")
@click.option("--to", "high", type=POSITIVE, default=100.0, show_default=True, help="Highest frequency [Hz].")
@click.option("--points", type=Count(least=2, most=MAX_FREQUENCY_POINTS), default=400, show_default=True,
              help=f"Frequencies, log-spaced (2 to {MAX_FREQUENCY_POINTS:,}).")
@click.option("--out", type=OutputFile(*TABLE_SUFFIXES), help="Write frequency_hz, magnitude, phase_deg to FILE.csv.")
@click.option("--plot", type=OutputFile(*PLOT_SUFFIXES), help="A Bode plot, FILE.png.")
@guarded
def bode(model, sets, input_name, output_name, low, high, points, out, plot):
    """Frequency response of MODEL (linearised at its initial state) from one input to one output."""
    import numpy as np

    from powerbond.analysis import frequency_response

    if not low < high:
        raise ModelError(f"--from {low:g} Hz, --to {high:g} Hz: the lowest frequency must be below the highest")
    loaded = _load(model)
    linear = loaded.linearize(params=_assignments(sets, "--set"))
    frequencies = np.logspace(np.log10(low), np.log10(high), points)
    magnitude, phase = frequency_response(linear, input_name, output_name, frequencies)
    peak = int(np.argmax(magnitude))
    click.echo(f"{loaded.name}: {output_name} / {input_name}: peak |H| = {magnitude[peak]:.6g} at "
               f"{frequencies[peak]:.4g} Hz; |H| = {magnitude[0]:.6g} at {low:g} Hz, {magnitude[-1]:.6g} at {high:g} Hz")
    if out:
        import pandas as pd

        pd.DataFrame({"frequency_hz": frequencies, "magnitude": magnitude, "phase_deg": phase}).to_csv(
            writable(out), index=False, float_format="%.10g")
    if plot:
        from powerbond.simulation.plot import bode_plot

        bode_plot(frequencies, magnitude, phase, writable(plot), title=f"{loaded.name}: {output_name} / {input_name}")


def _names(text: str | None) -> list[str] | None:
    """The names of a comma-separated option (None when not given)."""
    return [name.strip() for name in text.split(",") if name.strip()] if text else None


def _write(result, *, out, bonds, plot, signals, title, columns=None):
    if out:
        result.write(writable(out), bonds=bonds, columns=columns)
    if plot:
        from powerbond.simulation.plot import plot_result

        plot_result(result, writable(plot), signals=signals, title=title)


@main.command()
@model_argument
@click.option("--out", type=OutputFile(*DRAWING_SUFFIXES), help="FILE.png, .svg, .pdf or .dot (default MODEL.png).")
@guarded
def draw(model, out):
    """Draw MODEL as a bond graph (half-arrows for power, strokes for causality)."""
    from powerbond.drawing import draw as draw_graph

    loaded = _load(model)
    path = draw_graph(loaded.graph, writable(out) if out else os.path.splitext(os.path.basename(model))[0] + ".png")
    click.echo(f"{loaded.name}: drawn → {path}")


main.add_command(vehicle)
main.add_command(validate_command)
main.add_command(calibrate_command)
main.add_command(sweep_command)
main.add_command(export_command)
vehicle.add_command(vehicle_sweep_command)


if __name__ == "__main__":
    main()
