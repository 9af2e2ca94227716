"""A vehicle as a driving simulator drives it (seed 002; issue 18): pedals, lever and road grade in.

``simulator_vehicle(path)`` is the vehicle at ``path`` (a built-in vehicle's file, a vehicle file
with slots or a spec sheet) with the ``driver_simulator`` part in its driver slot and the road as a
scalar: the model's inputs are :data:`INPUTS` (each held over a host step by the stepper and the
FMU) and the vehicle's own other than the speed trace (a spec vehicle's ``engine_key``: 1 on, 0 off),
and its named signals add :data:`OUTPUTS` to the vehicle's own (vehicle speed, engine speed, gear,
fuel rate, …):

* ``throttle_pedal``, ``brake_pedal`` [0–1]; ``clutch_pedal`` [0 open – 1 engaged] and
  ``gear_request`` [1–N] for a manual gearbox (an automatic ignores them);
* ``grade`` [rise/run]: the simulator knows the road, the vehicle does not (it replaces the
  vehicle's ``road_grade`` table over distance);
* out also ``acceleration`` [m/s²] (the body's mass's effort over its mass, dp/dt / m_eq) and the
  driven wheels' speeds ``wheel_left_speed``, ``wheel_right_speed`` [rad/s].

``powerbond export fmu sedan --out sedan.fmu`` packs it (docs/realtime.md). A reduced vehicle (one
flat model file, no slots) has no driver slot to fill: a ModelError.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from powerbond.errors import ModelError, Problem
from powerbond.modelfile.files import printable

#: The simulator's inputs and their values before the host sets them.
INPUTS = {"throttle_pedal": 0.0, "brake_pedal": 0.0, "clutch_pedal": 1.0, "gear_request": 1.0, "grade": 0.0}
#: The closed-loop driver's inputs (the speed trace), dropped with it.
TRACE = ("v_ref", "a_ref")
#: Signals added to the vehicle's own.
OUTPUTS = {"acceleration": "body.mass.e/body.m_eq", "wheel_left_speed": "wheel_left.hub.f",
           "wheel_right_speed": "wheel_right.hub.f"}


def simulator_text(path: Path) -> str:
    """The model text of the vehicle at ``path`` with the simulator's driver, inputs and outputs."""
    from .slots import part_file, vehicle_text

    tree = yaml.safe_load(vehicle_text(path))
    submodels = tree.get("submodels") or {}
    missing = [slot for slot in ("driver", "body", "wheel_left", "wheel_right") if slot not in submodels]
    if "tyre_fl" in submodels:
        raise ModelError(Problem("a car on the handling chassis has no steering-wheel input yet, so it is not a "
                                 "driving simulator's vehicle (its own driver: powerbond vehicle simulate; a host "
                                 "steps it with Model.stepper)", "MODEL"), source=printable(path))
    if missing:
        raise ModelError(Problem(f"a driving simulator needs the vehicle's slots {', '.join(missing)} (a reduced "
                                 "vehicle is one flat model: export the vehicle it came from)", "MODEL"),
                         source=printable(path))
    kept = {name: table for name, table in (tree.get("inputs") or {}).items() if name not in TRACE}
    tree["inputs"] = {**kept, **{name: {"t": [0, 1], "values": [value, value]} for name, value in INPUTS.items()}}
    tree["submodels"]["driver"] = {"file": str(part_file("driver_simulator")),
                                   "signals": {name: name for name in INPUTS if name != "grade"}}
    body = tree["submodels"]["body"]
    body["signals"] = {**(body.get("signals") or {}), "grade": "grade"}
    tree["signals"] = {**(tree.get("signals") or {}), **OUTPUTS}
    tree["description"] = (str(tree.get("description") or "").strip() + " As a driving simulator drives it: "
                           "pedals, lever and road grade in (vehicles/simulator.py).").strip()
    return yaml.safe_dump(tree, sort_keys=False)


def simulator_vehicle(path: Path):
    """:func:`simulator_text` loaded as a :class:`~powerbond.Model`."""
    from powerbond.modelfile import loads_graph
    from powerbond.simulation.model import Model

    graph, settings = loads_graph(simulator_text(path), base_dir=Path(path).parent,
                                  source=f"{printable(path)} (as a driving simulator drives it)")
    return Model(graph, settings=settings, source=str(path))
