"""A driveline from a spec sheet: gear ratios, the tyre's rolling radius, shift schedules in engine
terms, the CVT's ratio range and the torque converter's size (docs/vehicles.md "Your own vehicle").

* **Ratios without a list** (``gears`` and the EPA's N/V, engine rpm per mph in top gear):
  r_top = N/V · 2π r_w / (60 · 0.44704 · R_FD); the others spread geometrically-progressively,
  r_k = r_top · φ^(x_k^1.3), x_k = (n − k)/(n − 1), the total spread φ by gear count and type
  (:data:`SPREADS`, from production gearboxes: ZF 4HP16 3.8, Aisin AW6F 6.0, ZF 8HP 7.0, Aisin UA80
  7.8, ZF 9HP 9.8, Ford/GM 10R80 7.4; dual clutch VW DQ200 6.7; manual 5-speed 4.4, 6-speed 5.0).
* **Tyre**: ``215/55R17`` → rolling radius 0.965 (rim/2 + width · aspect) (the loaded, rolling
  radius of a radial tyre is 0.95–0.97 of its unloaded radius); without one,
  r_w = 0.305 m (m / 1300 kg)^(1/3) (the sedan's 195/55 R15 at 1300 kg, growing with the mass).
* **Shift schedule** (engine terms: the input shaft's speed in the present gear), pedal axis
  0, 0.25, 0.5, 0.75, 1: after an upshift the engine lands at
  w_land(p) = w_0 + (0.92 w_P r_(g+1)/r_g − w_0) p³, w_0 = max(1.6 w_idle, 1100 rpm; a gasoline dual
  clutch 1400 rpm, :func:`default_landing_rpm`) (economy at a light pedal, near the power peak at full pedal);
  up(g, p) = w_land(p) r_g / r_(g+1) and down(g + 1, p) = 0.75 w_land(p): the hysteresis is 25 % of
  the landing speed (more than the pedal rises by after an upshift: the same power at a lower speed),
  and at full pedal the engine is kept between 0.69 and 0.92 w_P (kick-down). A manual (or any gearbox given
  ``shift_mph``) shifts up at a light pedal at road speeds instead: w_0 of gear g + 1 is the engine's
  speed there at v_g, v_g R_(g+1) R_FD / r_w (1.6 w_idle at least); :data:`MANUAL_SHIFT_MPH`.
* **CVT**: the ratio range given, or from N/V (the overdrive ratio) and a spread of 6.5 (Jatco
  CVT8, Toyota K120: 6.5–7.5); engine targets w_low = max(1.6 w_idle, 1100 rpm), w_high = 0.92 w_P.
* **Torque converter**: its capacity curve scaled so that it stalls at 2200 rpm (gasoline, 1900
  diesel) against 85 % of the engine's maximum torque, or higher where its creep at idle would pass
  0.25 g (:func:`converter_stall_speed`); the lock-up clutch 1.5 T_max.
"""

from __future__ import annotations

import math
import re

from .spec_engine import RPM

MPH = 0.44704
#: Total ratio spread (first / top) by gear count, per transmission type.
SPREADS = {
    "automatic": {1: 1.0, 2: 1.8, 3: 2.7, 4: 3.8, 5: 4.5, 6: 6.0, 7: 6.5, 8: 7.0, 9: 9.0, 10: 7.4},
    "dct": {1: 1.0, 2: 1.8, 3: 2.7, 4: 3.8, 5: 4.5, 6: 5.5, 7: 6.5, 8: 7.5, 9: 8.5, 10: 9.0},
    "manual": {1: 1.0, 2: 1.8, 3: 2.7, 4: 3.7, 5: 4.4, 6: 5.0, 7: 5.8, 8: 6.5, 9: 7.0, 10: 7.5},
}
PROGRESSION = 1.3
CVT_SPREAD = 6.5
PEDALS = (0.0, 0.25, 0.5, 0.75, 1.0)
_TYRE = re.compile(r"^(?:P|LT)?\s*(\d{3})\s*/\s*(\d{2,3})\s*Z?R\s*F?\s*(\d{2}(?:\.\d)?)$", re.IGNORECASE)


def tyre_radius(code: str) -> float | None:
    """The rolling radius [m] of a tyre code (``215/55R17``, ``P225/60R16``, ``LT275/65R18``), or
    None when it does not parse."""
    match = _TYRE.match(code.strip())
    if not match:
        return None
    width, aspect, rim = float(match[1]), float(match[2]), float(match[3])
    return 0.965 * (rim * 25.4 / 2 + width * aspect / 100) / 1000


def default_radius(mass: float) -> float:
    """The rolling radius [m] of a car of test mass ``mass`` [kg] without a tyre given."""
    return min(max(0.305 * (mass / 1300) ** (1 / 3), 0.26), 0.45)


def top_ratio(rpm_per_mph: float, *, final_drive: float, radius: float) -> float:
    """The top gear's ratio from the EPA's N/V (engine rpm per mph in top gear)."""
    return rpm_per_mph * 2 * math.pi * radius / (60 * MPH * final_drive)


def rpm_per_mph(ratio: float, *, final_drive: float, radius: float) -> float:
    """N/V of a gear: engine rpm per mph with the converter locked."""
    return ratio * final_drive * MPH / radius * 60 / (2 * math.pi)


def spread_ratios(gears: int, *, top: float, kind: str) -> list[float]:
    """``gears`` falling ratios ending at ``top`` (this module's progression)."""
    if gears == 1:
        return [top]
    spread = SPREADS[kind][gears]
    return [top * spread ** (((gears - k) / (gears - 1)) ** PROGRESSION) for k in range(1, gears + 1)]


#: The light-pedal landing speed w_0 [rpm] by transmission type when a spec gives none: typical of
#: shift maps (a diesel lugs at 1000 rpm after an upshift, as the CO2MPAS log shows: docs/validation.md).
LANDING_RPM = {"automatic": 1100.0, "dct": 1100.0, "manual": 1100.0, "cvt": 1100.0}
#: A gasoline dual clutch's, *calibrated*: with no converter to damp the driveline of a lugging
#: engine, of 1100, 1250, 1400 and 1550 rpm the one where the larger of its city and highway median
#: errors over the calibration half's dual clutches of the EPA list is least (docs/vehicles.md).
GASOLINE_DCT_LANDING_RPM = 1400.0


def default_landing_rpm(kind: str, fuel: str) -> float:
    """w_0 [rpm] of a transmission type and fuel without a stated landing speed."""
    return GASOLINE_DCT_LANDING_RPM if (kind, fuel) == ("dct", "gasoline") else LANDING_RPM[kind]


#: The least light-pedal landing speed over idle: 1.6 for the default landing (its downshift, 0.75 of
#: it, at 1.2 idle), 1.35 for a landing or shift speeds the spec states (a diesel lugging at 1000 rpm
#: after an upshift, as logged drives show: docs/validation.md; its downshift still just above idle).
LANDING_FLOOR, STATED_LANDING_FLOOR = 1.6, 1.35


def landing_speeds(*, idle: float, rpm: float = 1100.0, floor: float = LANDING_FLOOR) -> float:
    """w_0: the engine speed an upshift at a light pedal lands at [rad/s]: ``rpm``, ``floor`` × idle at least."""
    return max(floor * idle, rpm * RPM)


#: Upshift road speeds [mph] of a manual gearbox at a light pedal, 1→2, 2→3, …: the EPA drives a
#: manual car at its maker's recommended shift speeds (40 CFR 86.128-79 (a)); these are typical of
#: the tables owner's manuals print (an assumption, picked from two candidate tables by the calibration
#: half of the EPA list, docs/procedures.md; a spec's ``transmission.shift_mph`` replaces them).
#: Gears beyond the list shift 5 mph after the one before.
MANUAL_SHIFT_MPH = (15.0, 25.0, 35.0, 40.0, 45.0)


def manual_shift_mph(gears: int, given: list[float] | None = None) -> list[float]:
    """The ``gears - 1`` upshift speeds [mph]: ``given``, else :data:`MANUAL_SHIFT_MPH` continued."""
    speeds = list(given if given is not None else MANUAL_SHIFT_MPH)
    while len(speeds) < gears - 1:
        speeds.append(speeds[-1] + 5.0)
    return speeds[:gears - 1]


def schedule(ratios: list[float], *, idle: float, rated: float, landing_rpm: float = 1100.0,
             shift_speeds: list[float] | None = None, down_speeds: list[float] | None = None,
             pedal_rise: float = 1.0, final_drive: float = 1.0, radius: float = 1.0,
             floor: float = LANDING_FLOOR) -> tuple[list[list[float]], list[list[float]]]:
    """``(up, down)``: up[g-1][j] for gears 1…n−1 and down[g-2][j] for gears 2…n at the pedals
    :data:`PEDALS` [rad/s of the input shaft in that gear]. At a light pedal an upshift lands at
    w_0 = ``landing_rpm`` (``floor`` × idle at least), or, given ``shift_speeds`` [m/s] (a manual driver's),
    the gear shifts up at that road speed, w = v R_g R_FD / r (landing no lower than ``floor`` × idle); at
    full pedal it lands at 0.92 w_P; between, w_0 + ``pedal_rise`` (w_full − w_0) p³ (``pedal_rise`` 0:
    a schedule on road speed alone). The downshift is at 0.75 of the landing speed, or, given
    ``down_speeds`` [m/s], at that road speed at a light pedal (the engine at idle at least), raised by
    the pedal in the same proportion as the upshift."""
    w_0 = landing_speeds(idle=idle, rpm=landing_rpm, floor=floor)
    up, down = [], []
    for g in range(len(ratios) - 1):
        step = ratios[g] / ratios[g + 1]
        light = w_0
        if shift_speeds is not None:
            light = max(shift_speeds[g] * ratios[g + 1] * final_drive / radius, floor * idle)
        land = [light + pedal_rise * (max(0.92 * rated / step, light) - light) * p ** 3 for p in PEDALS]
        up.append([w * step for w in land])
        if down_speeds is None:
            down.append([0.75 * w for w in land])
        else:
            low = min(max(down_speeds[g] * ratios[g + 1] * final_drive / radius, idle), 0.97 * light)
            down.append([low * w / light for w in land])
    return up, down


def lockup_gear(gears: int) -> int:
    """The lowest gear the converter locks up in: 3 (1 for one or two gears, 2 for three)."""
    return 1 if gears <= 2 else 2 if gears == 3 else 3


#: The most an idling engine's converter creeps with, in first gear at a standstill, as a share of
#: the weight [g] (docs/vehicles.md "Your own vehicle"): below the driver's hold at a stop
#: (driver_pi.yaml, 0.5 of the 0.65 g full pedal), so a spec's car stands while the trace does.
CREEP_LIMIT = 0.25
G = 9.81   # [m/s²]


def converter_stall_speed(*, fuel: str, max_torque: float, idle: float, stall_torque_ratio: float,
                          first_ratio: float, final_drive: float, radius: float, mass: float) -> float:
    """The speed [rad/s] the converter stalls at against 0.85 T_max: 2200 rpm (1900 diesel), raised
    where the creep at idle would pass :data:`CREEP_LIMIT`. At a standstill the idling engine turns
    the impeller at w_idle, c(0) w_idle² = 0.85 T_max (w_idle / w_stall)², and the wheels push with
    F = TR(0) c(0) w_idle² r_1 R_FD / r_w [N]; F ≤ CREEP_LIMIT m g gives
    w_stall ≥ w_idle sqrt(0.85 T_max TR(0) r_1 R_FD / (r_w CREEP_LIMIT m g)).
    (At 2200 rpm the EPA list's automatics and CVTs creep with 0.15 g at the median, 0.26 g at the
    95th percentile; its Bugatti Chiron, 2175 N m and 2155 kg on a 4.89:1 first and R_FD 3.64, with
    0.87 g, which the driver's brake pedal does not hold.)"""
    stall = (1900 if fuel == "diesel" else 2200) * RPM
    creep = 0.85 * max_torque * stall_torque_ratio * first_ratio * final_drive / radius
    return max(stall, idle * math.sqrt(creep / (CREEP_LIMIT * mass * G)))


def converter_scale(*, stall_speed: float, max_torque: float, base_stall_capacity: float) -> float:
    """The factor on the converter's capacity table that makes it stall at ``stall_speed`` against
    0.85 T_max: c(0) = 0.85 T_max / w_stall²."""
    return 0.85 * max_torque / stall_speed ** 2 / base_stall_capacity
