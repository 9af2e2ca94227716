"""A vehicle as named slots filled from the part library: check that every slot is there, and swap
the part in a slot (one line in a vehicle file, one keyword here).

A vehicle file is a model file whose ``submodels`` are its slots (``sedan.yaml``). ``SLOTS`` names
those every car has, ``MACHINE_SLOTS`` those of a hydrostatic working machine (a vehicle with an
``hst`` slot: ``working_machine.yaml``), ``HANDLING_SLOTS`` those of a car on the handling chassis
(a vehicle with a ``tyre_fl`` slot: the chassis is its own elements, ``hatch_turbo_handling.yaml``);
a part is a file of ``parts/`` by its name (``tyre_burckhardt``) or a path.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import yaml

from powerbond.errors import ModelError, Problem
from powerbond.modelfile.base import read_tree, swapped_instance
from powerbond.modelfile.files import file_status, is_regular_file, kind_problem, name_problem, printable, resolved
from powerbond.modelfile.yaml_files import read_yaml_text

#: Slot → what fills it (docs/vehicles.md).
SLOTS = {
    "engine": "the engine with its air induction (rotational port shaft)",
    "converter": "the torque converter (transmission)",
    "gearbox": "the gearbox (transmission)",
    "final_drive": "final drive, differential and half shafts (driveline)",
    "wheel_left": "a driven wheel with its brake", "wheel_right": "a driven wheel with its brake",
    "tyre_left": "a driven tyre", "tyre_right": "a driven tyre",
    "body": "the body and its road load",
    "driver": "the driver: throttle and brake",
}
#: Slot → what fills it, for a four-wheel-drive hydrostatic working machine (docs/working-machine.md).
MACHINE_SLOTS = {
    "engine": "the engine (rotational port shaft)",
    "hst": "the hydrostatic transmission: pump, motor, lines, valves, controller",
    "gearbox": "the range gearbox",
    "centre_differential": "the centre differential (front and rear outputs)",
    "final_drive": "the front axle's differential, hub reductions and half shafts",
    "final_drive_rear": "the rear axle's",
    **{f"wheel_{side}": "a wheel with its brake" for side in ("left", "right", "rear_left", "rear_right")},
    **{f"tyre_{side}": "a tyre" for side in ("left", "right", "rear_left", "rear_right")},
    "body": "the body: mass, slope, drawbar load, axle loads",
    "driver": "the driver: accelerator, brake, gear lever, direction",
}

#: Slot → what fills it, for a car on the handling chassis (docs/hatch-turbo-handling.md): the
#: chassis (u, v, yaw, roll, corners, steering, rear tyres) is the vehicle file's own elements.
HANDLING_SLOTS = {
    **{slot: SLOTS[slot] for slot in ("engine", "gearbox", "final_drive")},
    "converter": "the clutch or torque converter (transmission)",
    "wheel_fl": "the front left wheel with its brake", "wheel_fr": "the front right wheel with its brake",
    "tyre_fl": "the front left tyre (combined slip)", "tyre_fr": "the front right tyre (combined slip)",
    "driver": "the driver: throttle, brake, clutch, gear lever",
}


def vehicle_slots(tree: dict) -> dict[str, str]:
    """The slots of the vehicle file ``tree``: a working machine's where it has an ``hst`` slot, a
    handling car's where it has a ``tyre_fl`` slot, else a car's."""
    submodels = tree.get("submodels") or {}
    return MACHINE_SLOTS if "hst" in submodels else HANDLING_SLOTS if "tyre_fl" in submodels else SLOTS


def parts_directory() -> Path:
    return Path(str(resources.files("powerbond.vehicles").joinpath("parts")))


def part_file(part: str | Path) -> Path:
    """A library part by name (``tyre_magic``) or a model file by path (a regular file: modelfile/files.py)."""
    from powerbond.modelfile.submodel_sections import library_path

    problem = name_problem(str(part))
    if problem:
        raise ModelError(Problem(f"{printable(part)}: {problem}", "--part"))
    named = library_path(str(part)) or parts_directory() / f"{part}.yaml"
    if is_regular_file(named):
        return named
    status, reason = file_status(part)
    if status is not None:
        kind = kind_problem(status, "a model file")
        if kind:
            raise ModelError(Problem(f"{printable(part)} {kind}", "--part"))
        return resolved(part)
    known = ", ".join(sorted(p.stem for p in parts_directory().glob("*.yaml")))
    why = "and no such file" if reason == "no such file" else f"and the file: {reason}"
    raise ModelError(Problem(f"no part '{printable(part)}' in the library ({known}) {why}", "--part"))


def slot_problems(tree: dict, source: str) -> list[Problem]:
    """The slots ``tree`` (a vehicle file's YAML) lacks, each a problem naming it (``source``, the
    file, is named by the caller's ModelError)."""
    instances = tree.get("submodels") or {}
    return [Problem(f"the vehicle has no slot '{slot}' ({meaning})", "submodels")
            for slot, meaning in vehicle_slots(tree).items() if slot not in instances]


def shape_problems(tree: dict) -> list[Problem]:
    """A vehicle's ``submodels`` must be a mapping of slot: {file: …}; its ``signals`` and ``inputs``
    mappings (the sections the slots and pedals change)."""
    found = [Problem(f"must be a mapping, not {_kind(tree[key])}", f"section '{key}'")
             for key in ("submodels", "signals", "inputs") if tree.get(key) is not None and not isinstance(tree[key], dict)]
    instances = tree.get("submodels")
    if isinstance(instances, dict):
        found += [Problem(f"a slot is {{file: PART, …}}, not {_kind(instance)}", f"submodels, slot '{slot}'")
                  for slot, instance in instances.items() if slot in vehicle_slots(tree) and not isinstance(instance, dict)]
    return found


def vehicle_text(path: Path, parts: dict[str, str | Path] | None = None, *, open_loop: bool = False,
                 spec=None) -> str:
    """The vehicle file's text (a spec sheet or a ``base:`` composed: :mod:`.compose`) with ``parts``
    (slot → part) swapped in; every slot checked. With ``open_loop`` the driver slot holds the
    ``driver_pedals`` part (pedal profiles as inputs); ``spec`` the spec of ``path`` as changed
    (:func:`~powerbond.vehicles.compose.composed_tree`)."""
    from .compose import composed_tree

    tree, composed = composed_tree(path, spec=spec)
    problems = shape_problems(tree)
    if problems:
        raise ModelError(problems, source=printable(path))
    if not tree.get("submodels") and "driver.throttle" in (tree.get("signals") or {}):
        return _flat_text(tree, path, parts, open_loop=open_loop)
    problems = slot_problems(tree, printable(path))
    slots = vehicle_slots(tree)
    for slot, part in (parts or {}).items():
        if slot not in slots:
            problems.append(Problem(f"unknown slot '{printable(slot)}' (slots: {', '.join(slots)})", "--part"))
        elif slot in (tree.get("submodels") or {}):
            tree["submodels"][slot] = swapped_instance(tree["submodels"][slot], part_file(part))
    if problems:
        raise ModelError(problems, source=printable(path))
    if open_loop:
        tree["submodels"]["driver"] = {"file": str(part_file("driver_pedals"))}
    changed = parts or open_loop or composed
    return yaml.safe_dump(tree, sort_keys=False) if changed else read_vehicle_text(path)


def read_vehicle_text(path: Path) -> str:
    """The text of the vehicle file at ``path``, read by the checked reader (modelfile/files.py)."""
    return read_yaml_text(path, what="a vehicle file")


def _flat_text(tree: dict, path: Path, parts, *, open_loop: bool) -> str:
    """A reduced vehicle (a flat model file, its driver's signals ``driver.throttle`` and
    ``driver.brake`` among its own): no slots to swap; open loop, those two signals follow the
    pedal profiles (the inputs ``driver.throttle_profile``, … of the driver_pedals part)."""
    if parts:
        raise ModelError(Problem("a reduced vehicle is one flat model: it has no slots to put parts in", "--part"),
                         source=printable(path))
    if not open_loop:
        return read_vehicle_text(path)
    from powerbond.expr import parse, substitute_names

    pedals = read_tree(part_file("driver_pedals"))
    if not isinstance(tree.get("inputs"), dict):
        tree["inputs"] = {}
    tree["inputs"].update({f"driver.{name}": data for name, data in pedals["inputs"].items()})
    renamed = {name: f"driver.{name}" for name in pedals["inputs"]}
    for name, expr in pedals["signals"].items():
        tree["signals"][f"driver.{name}"] = str(substitute_names(parse(str(expr)), renamed))
    return yaml.safe_dump(tree, sort_keys=False)


def _kind(value) -> str:
    """What a plain YAML value is, without quoting it."""
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    return "a number" if isinstance(value, (int, float)) else "text"


def schedule_problems(graph) -> list[Problem]:
    """A shift schedule must keep hysteresis. In vehicle speed (``gearbox.yaml``: tables
    ``gearbox.up`` over gears 1…n-1 and ``gearbox.down`` over 2…n, by throttle) the speeds rise with
    the gear and down(g+1) < up(g) < up(g+1); in engine terms (a ``gearbox.ratios`` table,
    ``gearbox_auto.yaml``) the engine after an upshift, up(g) r(g+1)/r(g), is above down(g+1), and
    the ratios fall."""
    up, down = graph.tables.get("gearbox.up"), graph.tables.get("gearbox.down")
    if up is None or down is None or len(up.axes) != 2 or len(down.axes) != 2:
        return []
    ratios = graph.tables.get("gearbox.ratios")
    if ratios is not None:
        return _engine_terms_problems(ratios, up, down)
    gears, throttles = up.axes
    found = []
    for column, throttle in enumerate(throttles):
        speeds = [up.values[row * len(throttles) + column] for row in range(len(gears))]
        for row in range(1, len(gears)):
            if speeds[row] <= speeds[row - 1]:
                found.append(Problem(f"upshift speeds must rise with the gear: {speeds[row - 1]:g} then "
                                     f"{speeds[row]:g} m/s at throttle {throttle:g}", "table 'gearbox.up'", up.line))
        for gear, speed in zip(gears, speeds):
            lower = down(gear + 1, throttle)
            if lower >= speed:
                found.append(Problem(f"no hysteresis: downshift to gear {gear:g} at {lower:g} m/s is not below its "
                                     f"upshift at {speed:g} m/s (throttle {throttle:g})", "table 'gearbox.down'",
                                     down.line))
    return found


def _engine_terms_problems(ratios, up, down) -> list[Problem]:
    found = []
    values = ratios.values
    falling = [i for i in range(1, len(values)) if not values[i] < values[i - 1]]
    if falling:
        i = falling[0]
        found.append(Problem(f"the ratios must fall from gear to gear: {values[i - 1]:g} then {values[i]:g}",
                             "table 'gearbox.ratios'", ratios.line))
        return found
    for gear in range(1, len(values)):
        for pedal in up.axes[1]:
            landing = up(gear, pedal) * ratios(gear + 1) / ratios(gear)
            lower = down(gear + 1, pedal)
            if lower >= landing:
                found.append(Problem(f"no hysteresis: an upshift from gear {gear} at {up(gear, pedal):g} rad/s lands at "
                                     f"{landing:g} rad/s, not above the downshift from gear {gear + 1} at {lower:g} "
                                     f"rad/s (pedal {pedal:g})", "table 'gearbox.down'", down.line))
    return found


def load_vehicle(path: Path, parts: dict[str, str | Path] | None = None, *, open_loop: bool = False, spec=None):
    """The vehicle at ``path`` as a :class:`~powerbond.Model`, with ``parts`` swapped in (and the
    pedal driver with ``open_loop``, the spec as changed with ``spec``: :func:`vehicle_text`)."""
    from powerbond.modelfile import loads_graph
    from powerbond.simulation.model import Model

    swapped = ", ".join(f"{printable(slot)}={printable(part)}" for slot, part in (parts or {}).items())
    text = vehicle_text(path, parts, open_loop=open_loop, spec=spec)
    source = f"{printable(path)} with {swapped}" if swapped else printable(path)
    composed = text != read_vehicle_text(path)
    try:
        graph, settings = loads_graph(text, base_dir=path.parent, source=source)
        problems = schedule_problems(graph)
        if problems:
            raise ModelError(problems, source=source)
    except ModelError as error:
        if not composed:
            raise
        # lines of the composed text are lines of no file: name the culprits without them
        raise ModelError([Problem(p.message, p.where) for p in error.problems],
                         source=f"{source} (as composed from its spec, base or parts)") from None
    return Model(graph, settings=settings, source=str(path))
