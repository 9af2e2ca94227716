"""A vehicle over a drive cycle: the model's driver follows the trace; fuel use and how well it followed.

The vehicle files (``sedan.yaml``, or a spec sheet: vehicles/spec.py) take the cycle as two inputs,
``v_ref`` [m/s] and its slope ``a_ref`` [m/s²] (central differences of the trace), and report the
signals ``vehicle_speed``, ``engine_speed``, ``gear``, ``fuel_rate`` [kg/s], ``throttle``, ``brake``
and ``manifold_pressure`` [Pa], and the integrals ``distance`` [m] and ``fuel_used`` [kg]. The fuel
is the engine's (its parameters ``rho_fuel`` [kg/L] and ``Q_LHV`` [J/kg]), else gasoline at 0.745
kg/L and 43.4 MJ/kg (``FuelProperties``); L/100 km = 100 · litres / km, mpg (US) = 235.215 /
(L/100 km). Every run integrates the elements' energies too (``activity="energy"``, a few per
cent of the run time) and reports the ledger's closure (docs/vehicles.md "Energy closure"): above
:data:`CLOSURE_WARNING` a PowerbondWarning says the run created or lost energy numerically.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from powerbond.errors import ModelError, PowerbondWarning, Problem
from powerbond.graph import Table

from .cycles import Cycle, load_cycle
from .slots import load_vehicle

#: Built-in vehicles: name → model file in this package.
VEHICLES = {"sedan": "sedan.yaml", "suv": "suv.yaml", "sedan-manual": "sedan_manual.yaml",
            "sedan-complete": "sedan_complete.yaml", "sedan-proper": "sedan_proper.yaml",
            "sedan-planetary": "sedan_planetary.yaml", "hatch-turbo": "hatch_turbo.yaml",
            "hatch-turbo-handling": "hatch_turbo_handling.yaml", "working-machine": "working_machine.yaml"}
#: The columns ``--out`` writes first (SI units), then every other signal.
COLUMNS = ("t", "v_ref", "vehicle_speed", "engine_speed", "gear", "fuel_rate", "throttle", "brake",
           "manifold_pressure")
#: The EPA's tolerance on following a cycle's speed trace [m/s] (2 mph).
TRACE_TOLERANCE = 2 * 0.44704
#: A run whose energy ledger closes worse than this is reported (|fuel − accounted| / fuel).
CLOSURE_WARNING = 1e-3


@dataclass(frozen=True)
class FuelProperties:
    """Tier 2 certification gasoline (E0), unless the engine names its own: density and lower
    heating value as the EPA's test fuel (0.74–0.75 kg/L, 42.9–43.5 MJ/kg), its carbon weight
    fraction 0.866 (40 CFR 600.113 takes the test fuel's measured value; about 0.866 for it)."""

    density: float = 0.745          # [kg/L]
    heating_value: float = 43.4e6   # lower heating value [J/kg]
    carbon_fraction: float = 0.866  # carbon's share of the fuel's mass

    @classmethod
    def of(cls, model) -> "FuelProperties":
        """The fuel a vehicle's engine names (its ``rho_fuel``, ``Q_LHV``, ``carbon_fraction``), else gasoline."""
        values = model.parameter_values()

        def named(name, default):
            return next((values[n] for n in (f"engine.{name}", f"engine.core.{name}") if n in values), default)

        return cls(named("rho_fuel", cls.density), named("Q_LHV", cls.heating_value),
                   named("carbon_fraction", cls.carbon_fraction))

    def co2_g_per_mi(self, mpg: float) -> float:
        """Tailpipe CO2 [g/mi] at ``mpg`` (US): grams of fuel a gallon, its carbon as CO2 (44.0095/12.0107)."""
        return self.density * 3785.411784 * self.carbon_fraction * 44.0095 / 12.0107 / mpg


@dataclass(frozen=True)
class Summary:
    """What a run gave: distance, fuel, consumption, shifts, top speed, 0–100 km/h; over a cycle
    also how well the trace was followed (``None`` for an open-loop pedal scenario)."""

    vehicle: str
    cycle: str                 # the cycle's or the pedal profile's name
    distance_m: float
    fuel_kg: float
    fuel_l: float
    fuel_energy_j: float
    l_per_100km: float
    mpg_us: float
    max_speed_error_mps: float | None
    max_speed_error_at_s: float | None
    shifts: int
    top_speed_mps: float
    time_to_100kmh_s: float | None   # first time the speed reached 100 km/h [s], None if never
    energy_closure: float | None = None   # the energy ledger's (fuel − accounted) / fuel, None if not integrated
    co2_g_per_mi: float | None = None     # at mpg_us
    bags: tuple | None = None             # a procedure's measured phases (dicts: name, distance_m, fuel_kg, …)
    start: str = "hot"                    # the engine's start (cold: at the ambient temperature)

    def as_dict(self) -> dict:
        return dict(self.__dict__)

    @property
    def followed(self) -> bool:
        """Within the EPA's 2 mph of the trace (an open-loop run has no trace: True)."""
        return self.max_speed_error_mps is None or self.max_speed_error_mps <= TRACE_TOLERANCE

    def text(self) -> str:
        head = (f"{self.vehicle} over {self.cycle}: {self.distance_m / 1000:.3f} km, fuel {self.fuel_kg:.4f} kg "
                f"({self.fuel_l:.3f} L), {self.l_per_100km:.2f} L/100 km = {self.mpg_us:.1f} mpg (US), "
                f"{self.shifts} shifts")
        if self.energy_closure is not None:
            head += f", energy closure {self.energy_closure:.1e}"
        if self.bags:
            head += (f"\n  {self.start} start; {self.cycle} figure {self.mpg_us:.1f} mpg, {self.co2_g_per_mi:.0f} g CO2/mi; "
                     + "; ".join(f"{b['name']} {b['distance_m'] / 1000:.3f} km {b['fuel_l']:.3f} L {b['mpg']:.1f} mpg"
                                 for b in self.bags))
        if self.max_speed_error_mps is None:
            reached = (f"100 km/h at t = {self.time_to_100kmh_s:.2f} s" if self.time_to_100kmh_s is not None
                       else "100 km/h not reached")
            return head + f"\n  top speed {self.top_speed_mps * 3.6:.1f} km/h, {reached}"
        return head + (f"\n  largest speed error {self.max_speed_error_mps:.3f} m/s at t = {self.max_speed_error_at_s:g} s "
                       f"({'within' if self.followed else 'OUTSIDE'} the EPA's 2 mph = {TRACE_TOLERANCE:.3f} m/s)")


def vehicle_path(vehicle: str) -> Path:
    """The model file of a built-in vehicle name, or ``vehicle`` itself as a path."""
    if vehicle in VEHICLES:
        return Path(str(resources.files("powerbond.vehicles").joinpath(VEHICLES[vehicle])))
    from powerbond.modelfile.files import file_status, kind_problem, printable

    status, reason = file_status(vehicle)
    reason = reason or kind_problem(status, "a vehicle file")
    if reason:
        raise ModelError(Problem(f"no built-in vehicle '{printable(vehicle)}' (built in: {', '.join(VEHICLES)}) "
                                 f"and {'no such file' if reason == 'no such file' else 'the file ' + reason}",
                                 "--vehicle"))
    return Path(vehicle)


def cycle_inputs(cycle: "Cycle") -> dict[str, Table]:
    """``v_ref`` and ``a_ref`` (central differences) as input tables."""
    time, speed = cycle.time, cycle.speed
    slope = np.gradient(speed, time)
    return {"v_ref": Table.of("v_ref", tuple(time), tuple(speed), source=cycle.name),
            "a_ref": Table.of("a_ref", tuple(time), tuple(slope), source=cycle.name)}


def road_profile(path: str | Path) -> Table:
    """The grade table ``road_grade`` (rise/run over distance [m]) of a CSV of ``distance`` [m] and
    ``elevation`` [m]: the slope by central differences; distance must increase strictly."""
    from powerbond.modelfile.csv_input import read_curve

    elevation = read_curve(path, name="road_grade", column="elevation")
    distance, heights = np.asarray(elevation.axes[0]), np.asarray(elevation.values)
    if len(distance) < 2:
        raise ModelError(Problem("needs at least two points", f"road profile {path}"))
    grade = np.gradient(heights, distance)
    return Table.of("road_grade", tuple(distance), tuple(grade), source=str(path))


#: The steepest constant grade a run takes (rise/run: 45°).
MAX_GRADE = 1.0


def constant_grade(grade: float) -> Table:
    """A road of constant ``grade`` (rise/run, at most 1: a 45° slope; the steepest public roads are
    about 0.35)."""
    if not math.isfinite(grade) or abs(grade) > MAX_GRADE:
        raise ModelError(Problem(f"{grade:g} is not a grade between -{MAX_GRADE:g} and {MAX_GRADE:g} (rise/run)", "--grade"))
    return Table.of("road_grade", (0.0, 1.0e7), (float(grade), float(grade)), source=f"grade {grade:g}")


def summarize(result, *, vehicle: str, scenario: str, trace: bool = True,
              fuel: FuelProperties = FuelProperties(), closure: float | None = None) -> Summary:
    """Distance and fuel from the model's integrals ``distance`` and ``fuel_used`` (states: exact,
    whatever the output sampling); with ``trace`` the speed error against ``v_ref`` at the output
    samples; ``closure`` the energy ledger's, where it was integrated."""
    t = np.asarray(result["t"])
    speed = np.asarray(result["vehicle_speed"])
    distance = float(result["distance"][-1] - result["distance"][0])
    fuel_kg = float(result["fuel_used"][-1] - result["fuel_used"][0])
    litres = fuel_kg / fuel.density
    per_100km = 100.0 * litres / (distance / 1000.0) if distance > 0 else float("inf")
    error = worst = None
    if trace:
        gap = np.abs(speed - np.asarray(result["v_ref"]))
        at = int(np.argmax(gap))
        error, worst = float(gap[at]), float(t[at])
    fast = np.flatnonzero(speed >= 100 / 3.6)
    gears = np.asarray(result["gear"])
    return Summary(vehicle, scenario, distance, fuel_kg, litres, fuel_kg * fuel.heating_value, per_100km,
                   235.215 / per_100km if per_100km > 0 else float("inf"), error, worst,
                   int(np.count_nonzero(np.diff(gears))), float(np.max(speed)),
                   float(t[fast[0]]) if fast.size else None, closure)


def _summary(model, result, *, vehicle: str, scenario: str, trace: bool, energy: bool, proc=None,
             start: str = "hot") -> Summary:
    """The summary of a run, with its energy closure where the energies were integrated (a
    PowerbondWarning above CLOSURE_WARNING); over a procedure its bags and its figure as mpg_us
    (fuel_kg and distance_m stay the run's totals)."""
    import dataclasses

    closure = None
    if energy:
        import warnings

        from .ledger import ledger

        book = ledger(model, result)
        closure = book.closure
        if abs(closure) > CLOSURE_WARNING:
            sampled = ", ".join(book.sampled[:3]) + (", …" if len(book.sampled) > 3 else "")
            advice = (f"the stored energy of {len(book.sampled)} nonlinear elements ({sampled}) is read from the "
                      "output rows, so a finer --output-dt reads it closer; else " if book.sampled else "")
            warnings.warn(f"{vehicle} over {scenario}: the energy ledger closes to {closure:.1e} (more than "
                          f"{CLOSURE_WARNING:g}): the run {'created' if closure < 0 else 'lost'} energy numerically; "
                          f"{advice}try a smaller --dt or --method rk4", PowerbondWarning, stacklevel=3)
    fuel = FuelProperties.of(model)
    summary = summarize(result, vehicle=vehicle, scenario=scenario, trace=trace, fuel=fuel, closure=closure)
    if proc is None:
        return dataclasses.replace(summary, start=start, co2_g_per_mi=fuel.co2_g_per_mi(summary.mpg_us)
                                   if 0 < summary.mpg_us < float("inf") else None)
    from .procedures import bag_results

    bags = bag_results(result, proc, density=fuel.density)
    mpg = proc.figure(bags)
    return dataclasses.replace(summary, mpg_us=mpg, l_per_100km=235.215 / mpg, co2_g_per_mi=fuel.co2_g_per_mi(mpg),
                               bags=tuple(b.as_dict() for b in bags.values()), start=start)


def start_parameters(model, *, start: str = "hot", ambient: float | None = None) -> dict[str, float]:
    """The engine's parameters for a ``start`` (``hot``: warm at T_hot; ``cold``: at the ambient
    temperature) at ``ambient`` [°C] (default the engine's own, 24 °C); a ModelError when the engine
    has no temperature to start cold from."""
    if start not in ("hot", "cold"):
        raise ModelError(Problem(f"start must be cold or hot, not {start!r}", "--start"))
    values = model.parameter_values()
    if (start == "cold" or ambient is not None) and "engine.T_e0" not in values:
        raise ModelError(Problem(f"the engine of {model.name} has no temperature (engine_map.yaml has one): it "
                                 "cannot start cold or feel the ambient", "--start"))
    chosen = {}
    if ambient is not None:
        if not -40 <= ambient <= 55:
            raise ModelError(Problem(f"ambient {ambient:g} °C is outside -40 to 55 °C", "--ambient"))
        chosen["engine.T_amb"] = ambient + 273.15
    if start == "cold":
        chosen["engine.T_e0"] = chosen.get("engine.T_amb", values["engine.T_amb"])
    return chosen


def simulate_vehicle(vehicle: str = "sedan", cycle: "str | Path | Cycle | None" = None, *, dt: float | None = None,
                     method: str | None = None, output_dt: float = 0.1, params: dict | None = None,
                     parts: dict[str, str] | None = None, road: Table | None = None, progress=None,
                     energy: bool = True, start: str = "hot", ambient: float | None = None):
    """Run ``vehicle`` (a built-in name, a vehicle file or a spec sheet), with ``parts`` swapped into its slots
    (``{"tyre_left": "tyre_burckhardt"}``), over ``cycle`` (a shipped name, a CSV or a :class:`Cycle`;
    default UDDS; ``ftp``, ``hwfet`` and ``us06`` are the EPA's procedures:
    :mod:`powerbond.vehicles.procedures`), the engine
    starting ``start`` (hot or cold) at ``ambient`` [°C]; returns ``(model, result, summary)``. A vehicle whose driver follows no cycle (no input
    ``v_ref``: ``sedan-manual``'s launch driver) runs its own scenario for its file's ``t_end``
    when ``cycle`` is None. ``road`` replaces the vehicle's ``road_grade`` table
    (:func:`road_profile`, :func:`constant_grade`); ``progress(share)`` as in ``Model.simulate``;
    ``energy`` integrates every element's ∫ P dt too (:func:`powerbond.vehicles.ledger.ledger`; the
    summary's ``energy_closure``)."""
    model = load_vehicle(vehicle_path(vehicle), parts)
    tables = {"road_grade": road} if road is not None else None
    if "v_ref" not in model.graph.inputs:
        if cycle is not None:
            raise ModelError(Problem(f"'{vehicle}' has no driver that follows a cycle (no input 'v_ref'): drive it "
                                     "with --pedals, or leave out --cycle to run its own driver", "--cycle"))
        result = model.simulate(dt=dt, method=method, output_dt=output_dt, params=params, tables=tables,
                                progress=progress, activity="energy" if energy else None)
        return model, result, _summary(model, result, vehicle=vehicle, scenario="its own driver", trace=False,
                                       energy=energy)
    from .procedures import procedure

    proc = procedure("udds" if cycle is None else cycle) if not isinstance(cycle, Cycle) else None
    trace = cycle if isinstance(cycle, Cycle) else proc.trace if proc else load_cycle("udds" if cycle is None else cycle)
    if proc is not None and "engine_key" not in model.graph.inputs and min(proc.key.values) < 1:
        import warnings

        warnings.warn(f"{vehicle} has no engine key (an input engine_key, as spec vehicles have): its engine idles "
                      f"through the {proc.name}'s soak", PowerbondWarning, stacklevel=2)
    result = drive(model, trace, key=proc.key if proc else None, start=start, ambient=ambient, params=params,
                   dt=dt, method=method, output_dt=output_dt, road=road, progress=progress, energy=energy)
    return model, result, _summary(model, result, vehicle=vehicle, scenario=trace.name, trace=True, energy=energy,
                                   proc=proc, start=start)


def drive(model, trace: Cycle, *, key: Table | None = None, start: str = "hot", ambient: float | None = None,
          params: dict | None = None, dt: float | None = None, method: str | None = None, output_dt: float = 0.1,
          road: Table | None = None, progress=None, energy: bool = True):
    """One run of a loaded vehicle ``model`` whose driver follows ``trace`` (:func:`cycle_inputs`), the
    engine switched by ``key`` (a table of 1 on / 0 off over time, where the vehicle has the input
    ``engine_key``), started ``start`` at ``ambient`` [°C] (:func:`start_parameters`; ``params``
    override them); the other options as :func:`simulate_vehicle`. Returns the run's result."""
    inputs = cycle_inputs(trace)
    if key is not None and "engine_key" in model.graph.inputs:
        inputs["engine_key"] = key
    chosen = {**start_parameters(model, start=start, ambient=ambient), **(params or {})}
    return model.simulate(float(trace.duration), dt=dt, method=method, output_dt=output_dt, params=chosen or None,
                          inputs=inputs, tables={"road_grade": road} if road is not None else None,
                          progress=progress, activity="energy" if energy else None)


def simulate_pedals(vehicle: str = "sedan", pedals: str | Path = "step", *, dt: float | None = None,
                    method: str | None = None, output_dt: float = 0.1, params: dict | None = None,
                    parts: dict[str, str] | None = None, road: Table | None = None, progress=None,
                    energy: bool = True):
    """Run ``vehicle`` open loop: its driver slot holds ``driver_pedals`` fed by the pedal profile
    ``pedals`` (a shipped name or a CSV, :mod:`powerbond.vehicles.scenarios`), for the profile's
    duration; the other options as :func:`simulate_vehicle`. Returns ``(model, result, summary)``."""
    from .scenarios import fit_problems, load_pedals

    profile = load_pedals(pedals)
    model = load_vehicle(vehicle_path(vehicle), parts, open_loop=True)
    problems = fit_problems(profile, model.graph)
    if problems:
        raise ModelError(problems, source=profile.shown)
    result = model.simulate(profile.duration, dt=dt, method=method, output_dt=output_dt, params=params,
                            inputs=profile.inputs(), tables={"road_grade": road} if road is not None else None,
                            progress=progress, activity="energy" if energy else None)
    return model, result, _summary(model, result, vehicle=vehicle, scenario=profile.name, trace=False, energy=energy)
