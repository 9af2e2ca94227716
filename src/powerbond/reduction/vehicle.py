"""Seed 000 ch. 3's experiment on a vehicle: MORA on the complete car under a pedal profile, the
reduced car compared with it output by output and shift by shift, and the reduced car as a vehicle.

The ranking comes from an open-loop run (the pedals: :mod:`powerbond.vehicles.scenarios`); the
driver has no energy elements, so the same removal applies to the closed-loop vehicle whose driver
follows cycles: :func:`proper_vehicle_text` writes it as a flat model file that
``powerbond vehicle simulate --vehicle FILE`` runs over cycles and on pedals (docs/reduction.md,
"The complete vehicle").

The injectors' needles are switched variables with a declared mean (θ_on/720): their ripple is
judged on the same run and, where it is at most ``average_below`` of the activity, every reduced
car meters the fuel as a mean value (:mod:`powerbond.reduction.averaging`): no injector events.

A reduction *changes a shift* when the reduced car's gearbox events differ from the complete car's
in number or by more than ``shift_tolerance`` seconds (the seed: "any further removal changed
gear-shift times").
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from powerbond.equations import derive_equations
from powerbond.errors import ModelError, SimulationError
from powerbond.modelfile import loads_graph
from powerbond.modelfile.writer import dumps_graph
from powerbond.simulation.model import Model
from powerbond.vehicles.run import vehicle_path
from powerbond.vehicles.scenarios import load_pedals
from powerbond.vehicles.slots import load_vehicle, vehicle_text

from .averaging import Averaging, average, judged_activity
from .compare import Agreement, agreement, operation_count
from .eliminate import remove_elements
from .mora import breaking_removal, reduce_model

#: The outputs seed 000 compares: manifold pressure, crank speed, vehicle speed.
OUTPUTS = ("manifold_pressure", "engine_speed", "vehicle_speed")
SHIFT_EVENTS = ("gearbox.upshift", "gearbox.downshift")
_INJECTORS = "the injector needle valves meter the fuel packets (seed 000: kept for physical meaning)"
_FILLING = "manifold and cylinder filling with the throttle body set the manifold pressure (seed 000)"
_REGULATOR = ("the regulator as a spring-damper on its seat: each alone hardly matters (rail within 1 %), but MORA "
              "removes them with the regulator's mass, and then nothing sets the valve's lift: the rail falls to 77 kPa, "
              "the engine runs lean and every shift moves by seconds")
_SLIP = ("the tyre's slip law: without it the tread spring winds up to the friction peak and never relaxes "
         "(a shift moves by 0.08 s)")
#: The sedan's pinned elements and why (docs/reduction.md, "The complete vehicle").
PINNED = {
    **{f"engine.fuel.inj{k}.valve": _INJECTORS for k in range(1, 5)},
    "engine.fuel.damper.spring": "the pulsation damper's spring sets the rail pressure (seed 000)",
    "engine.manifold.air": _FILLING, "engine.core.filling_valves": _FILLING, "engine.throttle_body.plate": _FILLING,
    "body.damper_f": "without the struts' dampers the body's heave and pitch are undamped, and through the front tyres' "
                     "load (it follows the struts) the 1.2 Hz mode grows at a locked 4th-gear cruise: the car diverges "
                     "over UDDS at 256 s with ROS2 at 2.5 ms, and only a dissipative integrator (euler-si) hid it",
    "body.damper_r": "as body.damper_f",
    "wheel_left.brakes": "profile 3 never brakes; a car that follows cycles must",
    "wheel_right.brakes": "profile 3 never brakes; a car that follows cycles must",
    "tyre_left.sliding": _SLIP, "tyre_right.sliding": _SLIP,
    "body.body_mass": "without it and the pitch inertia the struts' springs, which the tyres' normal loads read, are "
                      "set by an algebraic loop with the tyre forces: the car runs 69 % off (NRMSE of its speed)",
    "body.pitch_inertia": "as body.body_mass",
    "engine.fuel.regulator.spring": _REGULATOR, "engine.fuel.regulator.damping": _REGULATOR,
    "engine.fuel.regulator.seat": _REGULATOR,
    "converter.turbine_inertia": "without it and the gearbox's output inertia the turbine's speed is the root of a "
                                 "nonlinear loop through the converter and the gears: Newton fails on profile 3, or "
                                 "the car runs and loses every shift (the run check cannot tell a wrong car)",
    "gearbox.output_inertia": "as converter.turbine_inertia",
    "converter.clutch": "the lock-up clutch: engaged it passes the whole torque at zero slip, so its activity is small "
                        "(0.0002), but it sets the engine speed in 3rd and 4th (3.5 % NRMSE without it)",
}


@dataclass
class Candidate:
    """One reduced car under the profile."""

    keep: float
    retained: float
    removed: tuple[str, ...]
    structural: tuple[str, ...]            # kept because removing them breaks the equations or the run
    model: Model
    result: object
    agreements: list[Agreement] = field(default_factory=list)
    shifts: tuple[float, ...] = ()
    shift_change: float | None = None      # largest change of a shift time [s]; inf: a shift lost or added

    @property
    def changes_shifts(self) -> bool:
        return self.shift_change is not None


@dataclass
class VehicleReduction:
    vehicle: str
    profile: str
    pinned: tuple[str, ...]
    protected: tuple[str, ...]
    complete: Model
    complete_result: object
    activity: object
    shifts: tuple[float, ...]
    candidates: list[Candidate]
    averagings: tuple[Averaging, ...] = ()

    @property
    def averaged(self) -> tuple[str, ...]:
        """The switched variables every reduced car replaces by their means."""
        return tuple(a.variable for a in self.averagings if a.applied)

    def candidate(self, keep: float) -> Candidate:
        return next(c for c in self.candidates if c.keep == keep)


def shift_times(result) -> tuple[float, ...]:
    return tuple(t for t, name in result.events if name in SHIFT_EVENTS)


def shift_change(complete: tuple[float, ...], reduced: tuple[float, ...], *, tolerance: float) -> float | None:
    """The largest change of a shift time beyond ``tolerance`` [s], ``inf`` when the shifts differ in
    number, ``None`` when every shift stays within the tolerance."""
    if len(complete) != len(reduced):
        return float("inf")
    worst = max((abs(a - b) for a, b in zip(complete, reduced)), default=0.0)
    return worst if worst > tolerance else None


def reduce_vehicle(vehicle: str = "sedan-complete", profile: str | Path = "profile3", *, keeps=(0.99, 0.98, 0.97),
                   pinned=tuple(PINNED), method: str = "euler-si", dt: float = 1e-5, output_dt: float = 0.01,
                   shift_tolerance: float = 0.05, average_below: float = 1e-3) -> VehicleReduction:
    """MORA on ``vehicle`` driven open loop by ``profile``: rank, reduce at every threshold of
    ``keeps`` (``pinned`` never removed), average the switched variables whose ripple is at most
    ``average_below`` of the activity, run each reduced car on the same profile and compare."""
    pedals = load_pedals(profile)
    complete = load_vehicle(vehicle_path(vehicle), open_loop=True)
    settings = dict(method=method, dt=dt, output_dt=output_dt, inputs=pedals.inputs())
    activity, averagings, complete_result = judged_activity(complete, pedals.duration, threshold=average_below,
                                                            settings=settings)
    averaged = [a.variable for a in averagings if a.applied]
    shifts = shift_times(complete_result)
    candidates, protected, kept = [], (), []
    for keep in keeps:
        reduction, structural, reduced, result = _runnable(complete, activity, keep=keep, pinned=list(pinned),
                                                           kept=kept, averaged=averaged, t_end=pedals.duration,
                                                           settings=settings)
        protected = reduction.protected
        candidate = Candidate(keep, reduction.retained, reduction.removed, tuple(structural), reduced, result,
                              [agreement(name, complete_result[name], result[name]) for name in OUTPUTS],
                              shift_times(result))
        candidate.shift_change = shift_change(shifts, candidate.shifts, tolerance=shift_tolerance)
        candidates.append(candidate)
    return VehicleReduction(vehicle, pedals.name, tuple(pinned), protected, complete, complete_result, activity,
                            shifts, candidates, tuple(averagings))


def _runnable(model, activity, *, keep: float, pinned: list[str], kept: list[str], averaged, t_end: float,
              settings: dict):
    """MORA at ``keep`` as :func:`_derivable`, then run: where the reduced car's run fails (a singular
    step, Newton failing in a loop a removal closed), the removal that first makes it fail is kept too
    (a bisection on the removal order, each prefix run alone), until the car runs. What is found goes
    into ``kept``, which the next threshold starts from: (reduction, the elements kept for the
    equations or the run, the reduced model, its result)."""
    found = []
    while True:
        reduction, structural = _derivable(model, activity, keep=keep, pinned=pinned + kept)
        kept.extend(structural)
        reduced = _reduced_model(model, reduction.graph, averaged)
        try:
            result = reduced.simulate(t_end, **settings)
        except SimulationError as error:
            culprit = _first_failing(model, reduction.removed, averaged, t_end=t_end, settings=settings)
            if culprit is None:
                raise SimulationError(f"the car reduced at {keep:g} fails ({error}), and no single removal is to "
                                      "blame") from error
            kept.append(culprit)
            found.append(culprit)
            continue
        # a prefix can fail where the whole removal runs (a pipe's compliance gone before its inertance):
        # each element found here is tried out again, the first that the car runs without goes
        spare = next((name for name in found if _runs_without(model, activity, keep=keep, averaged=averaged,
                                                               pinned=pinned + [k for k in kept if k != name],
                                                               t_end=t_end, settings=settings)), None)
        if spare is None:
            return reduction, tuple(kept), reduced, result
        kept.remove(spare)
        found.remove(spare)


def _runs_without(model, activity, *, keep: float, pinned: list[str], averaged, t_end: float, settings: dict) -> bool:
    return _runs(model, lambda: _derivable(model, activity, keep=keep, pinned=pinned)[0].graph, averaged,
                 t_end=t_end, settings=settings)


def _runs(model, graph, averaged, *, t_end: float, settings: dict) -> bool:
    """Whether the graph ``graph()`` builds derives and runs (averaged as ``averaged``)."""
    try:
        _reduced_model(model, graph(), averaged).simulate(t_end, **settings)
        return True
    except (ModelError, SimulationError):
        return False


def _reduced_model(model, graph, averaged) -> Model:
    return Model(average(graph, averaged) if averaged else graph, settings=model.settings)


def _first_failing(model, removed, averaged, *, t_end: float, settings: dict) -> str | None:
    """The element of ``removed`` (in removal order) with which a prefix of the removal first fails
    to run: bisection on the prefix length, a prefix that derives and runs counted as good."""
    def runs(count: int) -> bool:
        return _runs(model, lambda: remove_elements(model.graph, removed[:count]), averaged, t_end=t_end,
                     settings=settings)

    removed = list(removed)
    good, bad = 0, len(removed)
    if runs(bad):
        return None
    while bad - good > 1:
        middle = (good + bad) // 2
        good, bad = (middle, bad) if runs(middle) else (good, middle)
    return removed[bad - 1]


def _derivable(model, activity, *, keep: float, pinned: list[str]):
    """MORA at ``keep``, keeping each element whose removal leaves no state equations (found by
    :func:`~powerbond.reduction.mora.breaking_removal`, one at a time): (reduction, those kept)."""
    structural = []
    while True:
        reduction = reduce_model(model, activity, keep=keep, pinned=pinned + structural)
        try:
            derive_equations(reduction.graph)
            return reduction, structural
        except ModelError:
            culprit = breaking_removal(model.graph, reduction.removed)
        if culprit is None:
            raise ModelError(f"the model reduced at {keep:g} has no state equations, and no single removal is to blame")
        structural.append(culprit)


def proper_vehicle_text(vehicle: str, removed, *, averaged=(), name: str, description: str,
                        method: str | None = None, dt: float | None = None) -> str:
    """The closed-loop ``vehicle`` (its driver follows cycles) with the elements ``removed`` and the
    switched variables ``averaged`` replaced by their means, as a flat model file: the proper vehicle
    (its default ``method`` and step ``dt`` where given, else ``vehicle``'s)."""
    path = vehicle_path(vehicle)
    graph, settings = loads_graph(vehicle_text(path), base_dir=path.parent, source=str(path))
    settings = replace(settings, method=method or settings.method, dt=dt or settings.dt)
    reduced = remove_elements(graph, list(removed), name=name)
    if averaged:
        reduced = average(reduced, list(averaged))
    reduced.description = description
    header = (f"{description}\nWritten by powerbond.reduction.vehicle.proper_vehicle_text (examples/vehicle_reduction.py); "
              "removal and averaging rules: docs/conventions.md §7.")
    return dumps_graph(reduced, settings, header=header)


def operations(model: Model) -> int:
    return operation_count(model.equations().program)


__all__ = ["OUTPUTS", "PINNED", "Candidate", "VehicleReduction", "operations", "proper_vehicle_text", "reduce_vehicle",
           "shift_change", "shift_times"]
