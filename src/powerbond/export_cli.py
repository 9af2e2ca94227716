"""``powerbond export c MODEL --out DIR``: a model as standalone C (docs/export.md).

Exit codes as every command (cli_support): 0 written, 2 bad input (a bad model, option or folder).
"""

from __future__ import annotations

from pathlib import Path

import click

from powerbond.cli_options import POSITIVE, Count, OutputFolder
from powerbond.cli_support import guarded


@click.group("export")
def export_command():
    """Export MODEL out of Python (standalone C, an FMU)."""


def _model_or_vehicle(model: str, *, simulator: bool):
    """MODEL loaded: a built-in vehicle's name, a spec sheet, or a file with ``simulator``, as a
    driving simulator drives it (vehicles/simulator.py); any other file as it is."""
    import yaml

    from powerbond.cli import _load
    from powerbond.errors import ModelError
    from powerbond.vehicles.run import VEHICLES, vehicle_path
    from powerbond.vehicles.simulator import simulator_vehicle
    from powerbond.vehicles.slots import read_vehicle_text
    from powerbond.vehicles.spec import is_spec

    if model in VEHICLES or simulator:
        return simulator_vehicle(vehicle_path(model))
    path = Path(model)
    if path.is_file():
        try:
            tree = yaml.safe_load(read_vehicle_text(path))
        except (yaml.YAMLError, UnicodeError, ModelError):
            tree = None  # not a readable YAML file: the model loader says what is wrong with it
        if is_spec(tree):
            return simulator_vehicle(path)
    return _load(model)


@export_command.command("c")
@click.argument("model", type=click.Path(dir_okay=False))
@click.option("--out", "out", required=True, type=OutputFolder(), help="The folder to write MODEL.c, MODEL.h, main.c and a Makefile into.")
@click.option("--dt", type=POSITIVE, help="The integration step [s] (default: the model's fixed step, else 1e-3).")
@click.option("--method", type=click.Choice(["euler-si", "rk4", "ros2", "mixed"], case_sensitive=False),
              help="The fixed-step method (default: the model's if fixed-step, else euler-si).")
@click.option("--substeps", type=Count(least=1, most=1_000_000), default=1, show_default=True,
              help="Integration steps per host step (one MODEL_step call).")
@click.option("--set", "sets", multiple=True, metavar="NAME=VALUE", help="Override a parameter (repeatable).")
@click.option("--name", help="The C name (file names and the prefix of the API; default: the model's name).")
@guarded
def export_c_command(model, out, dt, method, substeps, sets, name):
    """Write MODEL as standalone C99 (no Python): the model with its fixed-step runtime, a header
    (init, step, parameters, inputs, outputs, states, reset), a CSV-driven main.c and a Makefile."""
    from powerbond.cli import _assignments, _load
    from powerbond.export import export_c

    loaded = _load(model)
    paths = export_c(loaded, out, dt=dt, method=method.lower() if method else None, substeps=substeps,
                     params=_assignments(sets, "--set"), name=name)
    for path in paths:
        click.echo(f"wrote {path}")
    click.echo(f"build: make -C {out}   (cc -O2 -std=c99, -lm)")


@export_command.command("fmu")
@click.argument("model", type=click.Path(dir_okay=False))
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False), help="The FMU to write (MODEL.fmu).")
@click.option("--fmi", type=click.Choice(["2", "3"]), default="2", show_default=True,
              help="The FMI version: 2.0 or 3.0 (3.0 needs fmpy's FMI headers).")
@click.option("--kind", type=click.Choice(["cs", "me", "both"], case_sensitive=False), default="cs", show_default=True,
              help="Co-Simulation, Model Exchange or both (Model Exchange: no stick–slip friction).")
@click.option("--dt", type=POSITIVE, help="The fixed integration step [s] inside a communication step "
              "(default: the model's fixed step, else 1e-3).")
@click.option("--method", type=click.Choice(["euler-si", "rk4", "ros2", "mixed"], case_sensitive=False),
              help="The fixed-step method (default: the model's if fixed-step, else euler-si).")
@click.option("--substeps", type=Count(least=1, most=1_000_000), default=1, show_default=True,
              help="The DefaultExperiment's step size in steps of --dt.")
@click.option("--set", "sets", multiple=True, metavar="NAME=VALUE", help="Override a parameter's start value (repeatable).")
@click.option("--name", help="The model identifier (the C name; default: the model's name).")
@click.option("--powers", is_flag=True, help="Every one-port's power (NAME.power, e*f into the element) an output.")
@click.option("--simulator", is_flag=True, help="A vehicle file as a driving simulator drives it: pedals, lever "
              "and grade in (implied for a built-in vehicle's name and a spec sheet).")
@guarded
def export_fmu_command(model, out, fmi, kind, dt, method, substeps, sets, name, powers, simulator):
    """Write MODEL as an FMU: Co-Simulation (the fixed-step loop inside: any communication step is
    sub-stepped with steps of at most --dt), Model Exchange (the importer's solver, events by
    indicators) or both, with its C sources and a binary for this machine (no Python). MODEL may be
    a built-in vehicle (sedan, suv, …) or a spec sheet: then the vehicle as a driving simulator drives
    it (inputs throttle_pedal, brake_pedal, clutch_pedal, gear_request, grade; docs/realtime.md)."""
    from powerbond.cli import _assignments
    from powerbond.export.fmu import export_fmu

    loaded = _model_or_vehicle(model, simulator=simulator)
    path = export_fmu(loaded, out, fmi=fmi, kind=kind.lower(), dt=dt, method=method.lower() if method else None,
                      substeps=substeps, params=_assignments(sets, "--set"), name=name, powers=powers)
    click.echo(f"wrote {path}")
