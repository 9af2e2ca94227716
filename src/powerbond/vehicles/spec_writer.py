"""A spec sheet → an ordinary vehicle model file: the slots filled from the part library (``lib:``),
every derived parameter with its derivation as a comment, the defaulted values listed in the header
(docs/vehicles.md "Your own vehicle"; the laws in vehicles/spec_engine.py and spec_driveline.py).

:func:`vehicle_from_spec` returns the text and the warnings (an over-determined spec whose values
disagree); the text loads, simulates and can be edited like ``sedan.yaml``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from powerbond.errors import ModelError, Problem

from . import spec_driveline as driveline
from . import spec_engine as engines
from .spec import Spec

G = driveline.G
LBF = 4.4482216152605
#: Per transmission type: the coupling part, shift time, hold between shifts, spin loss, efficiency.
TRANSMISSIONS = {
    "automatic": ("torque_converter", 0.3, 1.0, 1.5, 0.98),
    "dct": ("clutch_launch", 0.2, 0.8, 2.0, 0.98),
    "manual": ("clutch_launch", 0.5, 1.0, 0.5, 0.985),
    "cvt": ("torque_converter", 0.0, 0.0, 1.5, 0.96),
}


@dataclass
class Slot:
    file: str
    parameters: list[tuple[str, object, str]] = field(default_factory=list)   # name, value, comment
    tables: list[tuple[str, str, str]] = field(default_factory=list)          # name, flow text, comment
    signals: dict[str, str] = field(default_factory=dict)

    def set(self, name: str, value, comment: str = "") -> None:
        self.parameters.append((name, value, comment))


@dataclass
class Written:
    text: str
    warnings: list[str]
    defaults: dict[str, str]     # spec key → the value it got and why
    default_values: dict = field(default_factory=dict)   # spec key → the value it got


def vehicle_from_spec(spec: Spec, *, base_tree: dict) -> Written:
    """The vehicle model text of ``spec``, starting from the built-in vehicle ``base_tree`` (its
    tyres' part and parameters, its driver's gains)."""
    design = _Design(spec, base_tree)
    return Written(design.render(), design.warnings, design.defaults, design.default_values)


class _Design:
    def __init__(self, spec: Spec, base: dict):
        self.spec, self.base = spec, base
        self.warnings: list[str] = []
        self.defaults: dict[str, str] = {}
        self.default_values: dict = {}
        self.slots: dict[str, Slot] = {}
        self.mass = spec.get("mass_kg")
        self.drive = spec.get("drive")
        self.kind = spec.get("transmission.type")
        self.roadload = "body" not in spec.values
        self.radius = self._radius()
        self._engine()
        self._transmission()
        self._wheels_and_body()
        self._driver()

    # -- helpers --------------------------------------------------------------------------------
    def default(self, key: str, value, why: str):
        self.defaults[key] = f"{value} ({why})" if why else str(value)
        self.default_values[key] = value
        return value

    def fail(self, message: str, key: str) -> ModelError:
        where, line = self.spec.where(key)
        return ModelError(Problem(message, where, line), source=self.spec.source)

    def _radius(self) -> float:
        if "tyre" in self.spec.values:
            return driveline.tyre_radius(self.spec.values["tyre"])
        if "rolling_radius_m" in self.spec.values:
            return self.spec.values["rolling_radius_m"]
        r = driveline.default_radius(self.mass)
        return self.default("rolling_radius_m", round(r, 4), f"0.305 m (m / 1300 kg)^(1/3) at {self.mass:g} kg")

    # -- engine ---------------------------------------------------------------------------------
    def _engine(self) -> None:
        spec, get = self.spec, self.spec.get
        fuel = get("engine.fuel")
        kind = engines.FUELS[fuel]
        rpm = engines.RPM
        given = {k: get(f"engine.{k}") for k in ("max_power_rpm", "max_torque_nm", "max_torque_rpm", "idle_rpm")}
        full = self._full_load_file()
        rating, derived = engines.rating(
            fuel=fuel, displacement=get("engine.displacement_l") / 1000, power=get("engine.max_power_kw") * 1000,
            rated_speed=given["max_power_rpm"] and given["max_power_rpm"] * rpm,
            max_torque=given["max_torque_nm"] if full is None else float(np.max(full[1])),
            max_torque_speed=(given["max_torque_rpm"] and given["max_torque_rpm"] * rpm) if full is None
            else float(full[0][np.argmax(full[1])]),
            idle_speed=given["idle_rpm"] and given["idle_rpm"] * rpm)
        for key, why in derived.items():
            self.default(f"engine.{key}", why, "")
        problems = engines.rating_problems(rating) if full is None else []
        if problems:
            raise self.fail("; ".join(problems), "engine.max_power_kw")
        speeds, torques = full if full is not None else engines.full_load(rating)
        self.rating = rating
        self.max_torque = float(np.max(torques))
        peak = get("engine.peak_efficiency")
        if peak is None:
            peak = engines.default_peak_efficiency(rating)
            self.default("engine.peak_efficiency", round(peak, 4),
                         f"the {fuel} default at {rating.power / rating.displacement / 1e6:.0f} kW/L")
        fuel_map = self._fuel_map_file()
        scale = get("engine.friction_scale")
        if scale is None:
            scale = self.default("engine.friction_scale", kind.friction_scale, f"the {fuel} default")
        willans = engines.willans_map(rating, peak_efficiency=peak, speeds=speeds, full_torque=torques,
                                      friction_scale=scale)
        p_0, p_1, p_2 = engines.friction_coefficients(fuel, scale)
        inertia = get("engine.inertia_kg_m2")
        if inertia is None:
            inertia = self.default("engine.inertia_kg_m2", round(0.05 + 0.06 * rating.displacement * 1000, 4),
                                   "0.05 + 0.06 V_d[L] kg m²")
        accessory = get("engine.accessory_w")
        if accessory is None:
            accessory = self.default("engine.accessory_w", 700, "alternator and pumps on a test: FASTSim's aux_kw 0.7")
        engine = self.slots.setdefault("engine", Slot("lib:engine_map"))
        engine.set("V_d", rating.displacement, f"displacement_l {rating.displacement * 1000:g}")
        engine.set("J_e", inertia, "engine.inertia_kg_m2")
        engine.set("Q_LHV", kind.lower_heating_value, f"{fuel}")
        engine.set("rho_fuel", kind.density, f"{fuel} [kg/L]")
        engine.set("carbon_fraction", kind.carbon_fraction, f"{fuel}: carbon's share of its mass")
        engine.set("p_0", p_0, f"rubbing friction: {scale} x Heywood eq. 13.15 [Pa]")
        engine.set("p_1", p_1, "[Pa s/rad]")
        engine.set("p_2", p_2, "[Pa s^2/rad^2]")
        engine.set("p_pump", kind.pumping_bar * engines.BAR, "pumping at a closed throttle [Pa]")
        engine.set("P_acc", accessory, "engine.accessory_w [W]")
        engine.set("w_idle", rating.idle_speed, f"{rating.idle_speed / rpm:.0f} rpm")
        engine.set("tau", kind.torque_lag_s, "torque build-up [s]")
        engine.set("k_idle", 2.0 * inertia / 0.18, "idle governor scaled with the inertia (2 N m s/rad at 0.18 kg m²)")
        engine.set("k_idle_i", 10.0 * inertia / 0.18, "[N m/rad]")
        cutoff = get("engine.fuel_cutoff")
        if cutoff is None:
            cutoff = self.default("engine.fuel_cutoff", True, "deceleration fuel cut-off, as every modern engine")
        engine.set("dfco", 1 if cutoff else 0, "engine.fuel_cutoff")
        engine.tables.append(("full_load", _table1(speeds, torques),
                              "brake torque [N m] over speed [rad/s]: " + ("engine.full_load" if full is not None else
                              f"from the rating, {rating.power / 1e3:g} kW at {rating.rated_speed / rpm:.0f} rpm, "
                              f"{rating.max_torque:.1f} N m")))
        if fuel_map is not None:
            engine.tables.append(("fuel", _table2(*fuel_map), "engine.fuel_map [kg/s] over speed [rad/s], torque [N m]"))
        else:
            engine.tables.append(("fuel", _table2(willans.speeds, willans.torques, willans.fuel),
                                  f"Willans line, e = {willans.indicated_efficiency:.4f} for a peak efficiency "
                                  f"{peak:g} [kg/s] over speed [rad/s], brake torque [N m]"))
        engine.signals.update({"throttle": "driver.throttle", "key": "engine_key", "brake": "driver.brake"})
        if self.kind == "manual":
            engine.signals["torque_limit"] = "1 - gearbox.shifting"

    def _full_load_file(self):
        file = self.spec.get("engine.full_load")
        if file is None:
            return None
        from .spec_tables import read_curve

        return read_curve(self.spec, "engine.full_load", file)

    def _fuel_map_file(self):
        file = self.spec.get("engine.fuel_map")
        if file is None:
            return None
        from .spec_tables import read_fuel_map

        return read_fuel_map(self.spec, "engine.fuel_map", file)

    # -- transmission ---------------------------------------------------------------------------
    def _transmission(self) -> None:
        get, rpm = self.spec.get, engines.RPM
        final = get("transmission.final_drive")
        coupling, t_shift, t_hold, spin, eta = TRANSMISSIONS[self.kind]
        nv = get("transmission.top_gear_rpm_per_mph")
        landing = get("transmission.landing_rpm")
        floor = driveline.STATED_LANDING_FLOOR if landing is not None else driveline.LANDING_FLOOR
        if landing is None:
            fuel = get("engine.fuel")
            landing = self.default("transmission.landing_rpm", driveline.default_landing_rpm(self.kind, fuel),
                                   "the gasoline dct default (calibrated)" if (self.kind, fuel) == ("dct", "gasoline")
                                   else f"the {self.kind} default")
        w_0 = driveline.landing_speeds(idle=self.rating.idle_speed, rpm=landing, floor=floor)
        lands = f"max({floor:g} idle, landing_rpm) = {w_0 / rpm:.0f} rpm"
        gearbox = self.slots.setdefault("gearbox", Slot("lib:cvt" if self.kind == "cvt" else "lib:gearbox_auto"))
        if self.kind == "cvt":
            span = get("transmission.ratio_range")
            if span is None:
                low = driveline.top_ratio(nv, final_drive=final, radius=self.radius)
                span = self.default("transmission.ratio_range", [round(low * driveline.CVT_SPREAD, 4), round(low, 4)],
                                    f"overdrive from N/V {nv:g}, spread {driveline.CVT_SPREAD}")
            gearbox.set("r_max", span[0], "transmission.ratio_range")
            gearbox.set("r_min", span[1], "transmission.ratio_range")
            gearbox.set("w_low", w_0, lands)
            gearbox.set("w_high", 0.92 * self.rating.rated_speed, "0.92 x the rated speed")
            gearbox.set("w_lockup", 0.9 * w_0, "[rad/s]")
            self.first_ratio = span[0]
        else:
            ratios = get("transmission.ratios")
            if ratios is None:
                top = driveline.top_ratio(nv, final_drive=final, radius=self.radius)
                ratios = driveline.spread_ratios(get("transmission.gears"), top=top, kind=self.kind)
                self.default("transmission.ratios", "[" + ", ".join(f"{r:.3f}" for r in ratios) + "]",
                             f"top gear from N/V {nv:g}, spread {driveline.SPREADS[self.kind][len(ratios)]}")
            elif nv is not None:
                implied = driveline.rpm_per_mph(ratios[-1], final_drive=final, radius=self.radius)
                if abs(implied / nv - 1) > 0.05:
                    self.warnings.append(f"the top gear {ratios[-1]:g}, final drive {final:g} and rolling radius "
                                         f"{self.radius:.3f} m give N/V {implied:.1f} rpm/mph, the spec says {nv:g} "
                                         f"({100 * (implied / nv - 1):+.1f} %): the ratios win")
            shifts = get("transmission.shift_mph")
            if shifts is not None:
                floor = driveline.STATED_LANDING_FLOOR
            if shifts is None and self.kind == "manual" and len(ratios) > 1:
                shifts = driveline.manual_shift_mph(len(ratios))
                self.default("transmission.shift_mph", "[" + ", ".join(f"{v:g}" for v in shifts) + "]",
                             "a manual driver's upshift speeds, as owner's manuals print them")
            downs = get("transmission.downshift_mph")
            up, down = driveline.schedule(ratios, idle=self.rating.idle_speed, rated=self.rating.rated_speed,
                                          landing_rpm=landing, final_drive=final, radius=self.radius, floor=floor,
                                          shift_speeds=None if shifts is None else [v * driveline.MPH for v in shifts],
                                          down_speeds=None if downs is None else [v * driveline.MPH for v in downs],
                                          pedal_rise=get("transmission.pedal_shift", 1.0))
            gears = np.arange(1, len(ratios) + 1)
            gearbox.set("n_gears", len(ratios), "transmission.ratios")
            gearbox.set("t_shift", t_shift, f"{self.kind}: the ratio change [s]")
            gearbox.set("t_hold", t_hold, "[s] between shifts")
            gearbox.set("lockup_gear", driveline.lockup_gear(len(ratios)), "")
            if self.kind == "manual":
                gearbox.set("kickdown", 2, "a driver shifting by the rpm does not kick down on the pedal")
            gearbox.set("w_lockup", 0.9 * w_0, "0.9 x the light-pedal landing speed [rad/s]")
            pedals = driveline.PEDALS
            if len(ratios) == 1:    # no shift at all (a table has two points at least)
                up, down = [[1e4] * len(pedals)], [[0.0] * len(pedals)]
            up_axis, up = _two_rows(gears[:-1] if len(ratios) > 1 else gears, up)
            down_axis, down = _two_rows(gears[1:], down)
            gearbox.tables.append(("ratios", _table1(*_two_rows(gears, ratios)), "transmission.ratios"))
            gearbox.tables.append(("up", _table2(up_axis, pedals, np.array(up)),
                                   "input speed [rad/s] to shift up, by gear and pedal; at a light pedal "
                                   + (f"at {', '.join(f'{v:g}' for v in shifts)} mph" if shifts is not None else
                                      f"lands at {lands}")
                                   + ", lands at 0.92 w_P at full"))
            gearbox.tables.append(("down", _table2(down_axis, pedals, np.array(down)),
                                   "0.75 x the landing speed [rad/s]" if downs is None else
                                   f"at {', '.join(f'{v:g}' for v in downs)} mph at a light pedal [rad/s]"))
            self.first_ratio = ratios[0]
        gearbox.set("T_0", spin, f"{self.kind} spin loss [N m]")
        gearbox.set("eta", eta, "efficiency on the torque")
        gearbox.signals.update({"throttle": "driver.throttle", "input_torque": "engine.brake_torque"})
        if self.drive == "rear":
            gearbox.set("J_out", 0.05, "output shaft and the propeller shaft [kg m^2]")
        converter = self.slots.setdefault("converter", Slot(f"lib:{coupling}"))
        if coupling == "torque_converter":
            tables = _part_tables("torque_converter")
            curve = tables["capacity"]
            stall = driveline.converter_stall_speed(
                fuel=self.rating.fuel, max_torque=self.max_torque, idle=self.rating.idle_speed,
                stall_torque_ratio=tables["torque_ratio"](0.0), first_ratio=self.first_ratio,
                final_drive=final, radius=self.radius, mass=self.mass)
            scale = driveline.converter_scale(stall_speed=stall, max_torque=self.max_torque,
                                              base_stall_capacity=curve(0.0))
            converter.tables.append(("capacity", _table1(curve.axes[0], np.array(curve.values) * scale),
                                     f"torque_converter.yaml's curve x {scale:.4f}: stalls at "
                                     f"{stall / engines.RPM:.0f} rpm against 0.85 T_max (a creep of "
                                     f"{driveline.CREEP_LIMIT:g} g at idle at most)"))
            converter.set("T_lu", 1.5 * self.max_torque, "lock-up clutch: 1.5 T_max [N m]")
            # capacity and inertias both grow as the diameter^5: the coupling's time constant stays
            converter.set("J_i", 0.05 * scale, "impeller 0.05 kg m^2 x the capacity's scale")
            converter.set("J_t", 0.04 * scale, "turbine 0.04 kg m^2 x the capacity's scale")
            converter.signals["lockup"] = "gearbox.lockup"
        else:
            converter.set("T_max", 1.8 * self.max_torque, "1.8 T_max [N m]")
            converter.set("w_engage", 1.15 * self.rating.idle_speed, "1.15 x idle [rad/s]")
            converter.set("w_full", 0.95 * w_0, "0.95 x the light-pedal landing speed [rad/s]")
            converter.set("interrupt", 1 if self.kind == "manual" else 0, "opens while shifting (manual)")
            converter.signals["shifting"] = "gearbox.shifting"
            if self.kind == "dct":
                stall = driveline.converter_stall_speed(
                    fuel=self.rating.fuel, max_torque=self.max_torque, idle=self.rating.idle_speed,
                    stall_torque_ratio=1.0, first_ratio=self.first_ratio, final_drive=final, radius=self.radius,
                    mass=self.mass)
                creep = 0.85 * self.max_torque * (self.rating.idle_speed / stall) ** 2
                converter.set("T_creep", creep, "a matched converter's torque at idle: its creep [N m]")
                converter.set("w_creep", 0.85 * self.rating.idle_speed, "lets go below 0.85 idle [rad/s]")
                converter.set("dw_creep", 0.1 * self.rating.idle_speed, "over 0.1 idle more [rad/s]")
                converter.signals["creep"] = "engine.running*clamp(1 - driver.brake/0.05, 0, 1)"
        self.final_drive = final

    # -- wheels, tyres, body ----------------------------------------------------------------------
    def _wheels_and_body(self) -> None:
        spec, get = self.spec, self.spec.get
        axles = ["front", "rear"] if self.drive == "all" else [self.drive]
        braked = 2 * len(axles)
        r = self.radius
        wheel_inertia = 9.5 * r * r
        share = get("front_weight_share")
        if share is None:
            share = self.default("front_weight_share", {"front": 0.60, "rear": 0.52, "all": 0.55}[self.drive],
                                 f"typical of a {self.drive}-driven car")
        tyre_file, tyre_params = _base_slot(self.base, "tyre_left", "lib:tyre_magic")
        share_torque = get("front_torque_share", 0.5)
        if self.drive == "all" and get("front_torque_share") is None:
            self.default("front_torque_share", 0.5, "an open centre differential's even split")
        for axle in axles:
            suffix = "" if axle == axles[0] else "_rear"
            final = self.slots.setdefault(f"final_drive{suffix}", Slot("lib:final_drive"))
            final.set("R_FD", self.final_drive, "transmission.final_drive")
            final.set("eta", 0.98, "hypoid or helical mesh")
            if self.roadload:
                final.set("T_0", 0, "spin drag is in the coast-down")
                final.set("c_drag", 0, "in the coast-down")
            split = "" if self.drive != "all" else f"*{share_torque if axle == 'front' else 1 - share_torque:g}"
            final.signals["input_torque"] = f"engine.brake_torque*gearbox.ratio{split}"
            for side in ("left", "right"):
                name = f"{side}" if not suffix else f"rear_{side}"
                wheel = self.slots.setdefault(f"wheel_{name}", Slot("lib:wheel"))
                wheel.set("r_w", r, "rolling radius [m]")
                wheel.set("J_w", wheel_inertia, "9.5 r_w^2 [kg m^2]")
                wheel.set("T_b_max", 0.65 * G * self.mass * r / braked, f"0.65 g on {braked} braked wheels [N m]")
                wheel.signals["brake"] = "driver.brake"
                tyre = self.slots.setdefault(f"tyre_{name}", Slot(tyre_file))
                for key, value in tyre_params.items():
                    tyre.set(key, value, "from the base vehicle")
                if self.roadload:
                    tyre.set("C_rr", 0, "rolling resistance is in the coast-down")
                elif get("body.crr") is not None:
                    tyre.set("C_rr", get("body.crr"), "body.crr")
                tyre.signals.update({"vehicle_speed": "vehicle_speed", "normal_load": f"body.{axle}_load/2"})
        body = self.slots.setdefault("body", Slot("lib:body_roadload" if self.roadload else "lib:body"))
        body.set("m", self.mass, "mass_kg")
        body.set("r_w", r, "")
        body.set("J_nd", 0 if self.drive == "all" else 2 * wheel_inertia, "the non-driven wheels [kg m^2]")
        body.set("s_nd", round(1 - share, 4), "the rear axle's share of the weight")
        if self.roadload:
            f0, f1, f2 = self._road_load()
            body.set("F_0", f0, "[N]")
            body.set("F_1", f1, "[N s/m]")
            body.set("F_2", f2, "[N s^2/m^2]")
        else:
            body.set("C_d", get("body.cd"), "body.cd")
            body.set("A_f", get("body.frontal_area_m2"), "body.frontal_area_m2")
            body.set("C_rr", get("body.crr"), "body.crr")
            body.set("rr_front", 1 if self.drive == "rear" else 0, "the body rolls the non-driven axle")
            body.set("rr_rear", 1 if self.drive == "front" else 0, "")
        body.signals["grade"] = "road_grade(body.distance)"
        self.braked = braked
        if self.drive == "all":
            locked = get("centre_differential", "open") == "locked"
            if get("centre_differential") is None:
                self.default("centre_differential", "open", "")
            centre = self.slots.setdefault("centre_differential", Slot(
                "lib:centre_differential_locked" if locked else "lib:centre_differential"))
            centre.set("s_f", share_torque, "front_torque_share")
            centre.set("J_prop", 0.1 * max(1.0, self.max_torque / 300), "0.1 kg m^2, more above 300 N m")
            if locked:
                centre.set("T_lock", 2 * self.max_torque * self.first_ratio, "twice the largest gearbox torque [N m]")

    def _road_load(self) -> tuple[float, float, float]:
        get = self.spec.get
        if "road_load" in self.spec.values:
            return get("road_load.f0_n"), get("road_load.f1_n_per_mps"), get("road_load.f2_n_per_mps2")
        mph = driveline.MPH
        return (get("road_load_epa.a_lbf") * LBF, get("road_load_epa.b_lbf_per_mph") * LBF / mph,
                get("road_load_epa.c_lbf_per_mph2") * LBF / mph ** 2)

    def _driver(self) -> None:
        driver_file, gains = _base_slot(self.base, "driver", "lib:driver_pi")
        driver = self.slots.setdefault("driver", Slot("lib:driver_pi"))
        for key in ("K_p", "K_i", "hold"):
            if key in gains:
                driver.set(key, gains[key], "from the base vehicle")
        driver.set("T_est", self.max_torque, "the engine's largest full-load torque [N m]")
        driver.set("TR_est", 1.2 if self.slots["converter"].file == "lib:torque_converter" else 1.0, "")
        for name, expr in (("m_eq", "body.m_eq"), ("F_0", "body.F_0"), ("F_1", "body.F_1"), ("F_2", "body.F_2"),
                           ("R_FD", "final_drive.R_FD"), ("r_w", "wheel_left.r_w"),
                           ("F_brake_max", f"{self.braked}*wheel_left.T_b_max/wheel_left.r_w")):
            driver.set(name, expr, "")
        driver.signals.update({"v_ref": "v_ref", "a_ref": "a_ref", "vehicle_speed": "vehicle_speed",
                               "ratio": "gearbox.ratio"})

    # -- text -------------------------------------------------------------------------------------
    def render(self) -> str:
        from .spec_render import render

        return render(self)


def _part_tables(part: str) -> dict:
    """The tables of a library part, as its file gives them, by name."""
    from powerbond.modelfile import load_graph
    from powerbond.modelfile.submodel_sections import library_path

    graph, _ = load_graph(library_path(f"lib:{part}"))
    return graph.tables


def _base_slot(tree: dict, slot: str, fallback: str) -> tuple[str, dict]:
    """The base vehicle's part in ``slot`` (as ``lib:NAME`` where it is a library part) and its
    parameters that are plain numbers."""
    instance = (tree.get("submodels") or {}).get(slot) or {}
    file = str(instance.get("file", fallback))
    if file.startswith("parts/") and "/" not in file[len("parts/"):]:
        file = "lib:" + file[len("parts/"):].removesuffix(".yaml")
    numbers = {k: v for k, v in (instance.get("parameters") or {}).items()
               if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)}
    return file, numbers


def _two_rows(axis, rows) -> tuple[list, list]:
    """A table's axis and rows with a second, repeated point where it has one (a table has two)."""
    axis, rows = [float(a) for a in axis], list(rows)
    return (axis + [axis[0] + 1], rows + [rows[0]]) if len(axis) == 1 else (axis, rows)


def _numbers(values) -> str:
    return "[" + ", ".join(_number(v) for v in values) + "]"


def _number(value) -> str:
    value = float(value)
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return f"{value:.6g}"


def _table1(x, values) -> str:
    return f"{{x: {_numbers(x)}, values: {_numbers(values)}}}"


def _table2(x, y, values) -> str:
    rows = ", ".join(_numbers(row) for row in np.asarray(values))
    return f"{{x: {_numbers(x)}, y: {_numbers(y)}, values: [{rows}]}}"
