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

A car on the handling chassis (a vehicle with a ``tyre_fl`` slot: ``hatch-turbo-handling``) takes
the steering wheel too, :data:`STEERING`:

* ``steering_wheel_angle`` [rad, positive to the left]: the chassis's steering-wheel angle δ_sw
  follows it as a position servo, dδ_sw/dt = (θ_in − δ_sw)/τ_sw with τ_sw = 10 ms (the simulator's
  steering actuator; assumed, 16 Hz bandwidth), so the column's spring sees the wheel's rate, not a
  step; its own circle scenario (``circle_throttle``) is dropped with its driver;
* ``grade`` acts as a force on the forward velocity, −m g sin(atan(grade)) (the chassis has no body
  slot; its normal loads stay the flat road's);
* out ``acceleration`` is the forward mass's dp/dt / m_eq, and the wheel speeds are the front
  (driven) wheels'.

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
#: The handling chassis's steering input and its value before the host sets it [rad].
STEERING = {"steering_wheel_angle": 0.0}
#: The steering servo's time constant τ_sw [s] (assumed: the simulator's steering actuator).
STEERING_LAG = 0.01
#: On the handling chassis: its signals of the steering wheel, the circle's own throttle
#: controller (dropped), and the signals added to the vehicle's own.
HANDLING_STEERING = ("delta_sw", "sw_rate")
HANDLING_SCENARIO = ("circle_throttle",)
HANDLING_OUTPUTS = {"acceleration": "mass_u.e/m_eq", "wheel_left_speed": "wheel_fl.hub.f",
                    "wheel_right_speed": "wheel_fr.hub.f"}


def simulator_text(path: Path) -> str:
    """The model text of the vehicle at ``path`` with the simulator's driver, inputs and outputs."""
    from .slots import part_file, vehicle_text

    tree = yaml.safe_load(vehicle_text(path))
    submodels = tree.get("submodels") or {}
    handling = "tyre_fl" in submodels
    slots = ("driver", "wheel_fl", "wheel_fr") if handling else ("driver", "body", "wheel_left", "wheel_right")
    missing = [slot for slot in slots if slot not in submodels]
    if missing:
        raise ModelError(Problem(f"a driving simulator needs the vehicle's slots {', '.join(missing)} (a reduced "
                                 "vehicle is one flat model: export the vehicle it came from)", "MODEL"),
                         source=printable(path))
    inputs = {**INPUTS, **STEERING} if handling else INPUTS
    kept = {name: table for name, table in (tree.get("inputs") or {}).items() if name not in TRACE}
    tree["inputs"] = {**kept, **{name: {"t": [0, 1], "values": [value, value]} for name, value in inputs.items()}}
    tree["submodels"]["driver"] = {"file": str(part_file("driver_simulator")),
                                   "signals": {name: name for name in INPUTS if name != "grade"}}
    if handling:
        _steered(tree, path)
    else:
        body = tree["submodels"]["body"]
        body["signals"] = {**(body.get("signals") or {}), "grade": "grade"}
        tree["signals"] = {**(tree.get("signals") or {}), **OUTPUTS}
    tree["description"] = (str(tree.get("description") or "").strip() + " As a driving simulator drives it: "
                           "pedals, lever and road grade in (vehicles/simulator.py).").strip()
    return yaml.safe_dump(tree, sort_keys=False)


def _steered(tree: dict, path: Path) -> None:
    """The handling chassis's steering wheel on :data:`STEERING` through the servo, the grade's force
    on the forward velocity, :data:`HANDLING_OUTPUTS` (this module's docstring)."""
    signals, parameters = tree.get("signals") or {}, tree.get("parameters") or {}
    absent = [name for name in HANDLING_STEERING if name not in signals]
    if absent or "forward" not in (tree.get("elements") or {}) or not {"m", "g"} <= parameters.keys():
        raise ModelError(Problem("a car on the handling chassis needs its steering-wheel signals "
                                 f"{', '.join(HANDLING_STEERING)}, its element 'forward' and its parameters m "
                                 "and g (the chassis of vehicles/hatch_turbo_handling.yaml)", "MODEL"),
                         source=printable(path))
    signals = {name: value for name, value in signals.items() if name not in HANDLING_SCENARIO}
    signals["delta_sw"] = {"der": "sw_rate"}
    signals["sw_rate"] = "(steering_wheel_angle - delta_sw)/tau_sw"
    tree["signals"] = {**signals, **HANDLING_OUTPUTS}
    tree["parameters"] = {**parameters, "tau_sw": {"value": STEERING_LAG, "unit": "s",
                                                   "description": "the simulator's steering servo (assumed)"}}
    tree["elements"]["grade_force"] = {"type": "Se", "effort": "-m*g*grade/sqrt(1 + grade**2)"}   # the chassis's g
    tree["bonds"] = [*(tree.get("bonds") or []), ["grade_force", "forward"]]


def simulator_vehicle(path: Path):
    """:func:`simulator_text` loaded as a :class:`~powerbond.Model`."""
    from powerbond.modelfile import loads_graph
    from powerbond.simulation.model import Model

    graph, settings = loads_graph(simulator_text(path), base_dir=Path(path).parent,
                                  source=f"{printable(path)} (as a driving simulator drives it)")
    return Model(graph, settings=settings, source=str(path))
