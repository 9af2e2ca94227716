"""An engine from its rating: the full-load curve from the rated points and the fuel map from a Willans
line (the tables of ``parts/engine_map.yaml``; docs/vehicles.md "Your own vehicle").

Full-load curve (brake torque T_full(w) [N m], the shape documented here):

* rated power P at w_P: T_P = P / w_P; the maximum torque T_max at w_T (a plateau w_T1…w_T2 for a
  boosted engine or a diesel); given, or T_max = k T_P with k = 1.15 (naturally aspirated gasoline:
  Toyota A25A 250 / 218 N m, Honda K24 247 / 213, GM L86 624 / 534), 1.12 (turbocharged gasoline,
  its plateau from 0.30 to 0.80 w_P), 1.20 (diesel, 0.45 to 0.80 w_P), at w_T = 0.67 w_P (NA);
* from idle to w_T1 a parabola with zero slope at w_T1, from T_idle = 0.65 T_max (NA; 0.45 boosted,
  0.50 diesel) at idle; flat below idle;
* from w_T2 to w_P the parabola through (w_T2, T_max) and (w_P, T_P) whose slope at w_P is −T_P/w_P,
  so that the power T w peaks at w_P with exactly P (a straight line where that parabola would not
  stay below T_max or would peak elsewhere); beyond w_P a straight fall to 0 at 1.12 w_P.

An engine counts as boosted when its brake mean effective pressure at rated power,
4π T_P / V_d, exceeds 14 bar (naturally aspirated engines stay below about 12).

Fuel map (Guzzella & Sciarretta, Vehicle Propulsion Systems, 3rd ed., §3.2.3; the Willans line
with the throttle's pumping loss):

    m_f(w, T) = (T + T_fric(w) + T_pump(w, T)) w / (e phi(w) Q_LHV)        [kg/s]

(continued below the zero-fuel line T = −T_fric − T_pump, where it is negative, so that the
table's linear interpolation stays exact across that line; the engine takes max(m_f, 0)).
    T_fric = V_d / (4π) p_fric(w),  p_fric = s (0.97 + 0.15 N/1000 + 0.05 (N/1000)²) bar  (N in rpm)
    T_pump = V_d / (4π) p_pump (1 − clamp(T / T_full(w), 0, 1))

``phi`` is the indicated efficiency's rise with speed of seed 000's eq. 4-8 (its cylinders'
eta_i = 0.558 (1 - 2.092 w^-0.36) - 0.015: less of the combustion's heat reaches the walls in a
shorter cycle), held above 2000 rpm, where engine maps have their best efficiency and the rise has
levelled off (an assumption; gasoline only: the diesel keeps a constant e):

    phi(w) = 1 - 2.092 min(w, w_phi)^-0.36,   w_phi = 2000 rpm = 209.4 rad/s   (w in rad/s)

(phi = 0.55 at 700 rpm, 0.62 at 1100, 0.70 from 2000 on). Without it, 15 kW cost a 2.5 L engine
20 % more fuel at 2000 rpm than at 1100 (7 % with it), and the EPA list's manual cars, whose engines
turn near 2000 rpm where their automatic twins lug at 1100, came out 7.5 % worse than those twins
over FTP-75 against what the list measured (2.4 % with it: benchmarks/epa_twins.py, docs/procedures.md).
``p_fric`` is Heywood's total friction of four-cylinder SI engines at wide-open throttle (Internal
Combustion Engine Fundamentals, eq. 13.15) scaled by s = 0.7 for today's low-friction engines (an
assumption), ``p_pump`` = 0.5 bar at a closed throttle (0 for a diesel). The indicated efficiency e
is set so that the best brake efficiency over the map, max T w / (Q m_f) at full load, is the
engine's ``peak_efficiency``. Its default for gasoline, 0.4115 up to 80 kW/L, less 8.5 % in
proportion to the specific power up to 120 kW/L (:func:`default_peak_efficiency`: the compression
ratio of a boosted engine, an assumption), is *calibrated*: the median errors of the city
(FTP-75 from a cold start) and the highway (HWFET after its warm-up) fuel economy sum to zero there
on the calibration half of the EPA Test Car List MY2022 (benchmarks/epa_calibrate.py: 0.4115 on 100
city and 100 highway cars of it, with the dual clutch's landing speed of spec_driveline.default_landing_rpm,
the medians then +1.34 % and −1.34 %; EPA's engine benchmarking finds 0.36 to 0.41 for 2013–2020
engines); the other half validates it (docs/benchmarks-epa.md). Diesel: 0.42, a typical value, not calibrated (no diesel rows here).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

RPM = 2 * math.pi / 60  #: rad/s per rpm
BAR = 1.0e5


@dataclass(frozen=True)
class FuelKind:
    """What a fuel brings to an engine spec: its properties and the defaults of its engines."""

    lower_heating_value: float   # [J/kg]
    density: float               # [kg/L]
    rated_rpm: float             # rated speed when not given
    boosted_rated_rpm: float
    idle_rpm: float
    peak_efficiency: float
    pumping_bar: float           # p_pump at a closed throttle
    friction_scale: float        # s
    torque_lag_s: float          # tau: manifold filling (gasoline), rack delay (diesel, seed 004: 0.1 s)
    always_boosted: bool
    carbon_fraction: float       # carbon's share of the fuel's mass (its CO2: × 44.01 / 12.011)
    speed_shape: bool            # the Willans map's e rises with speed as phi(w) (seed 000's SI engine)


FUELS = {
    # Tier 2 certification gasoline, E0: 0.745 kg/L, 43.4 MJ/kg, carbon 0.866 (as FuelProperties); diesel
    # EN 590-like, its carbon 0.862: CO2MPAS's 3.16 g CO2 per g of diesel (co2mpas/defaults.py) × 12.011/44.01
    "gasoline": FuelKind(43.4e6, 0.745, 6000, 5500, 700, 0.4115, 0.5, 0.7, 0.05, False, 0.866, True),
    "diesel": FuelKind(42.8e6, 0.832, 3800, 3800, 750, 0.42, 0.0, 0.63, 0.10, True, 0.862, False),
}
BOOSTED_BMEP = 14 * BAR
CUT_OFF = 1.12   # the full-load torque reaches 0 at this multiple of the rated speed


@dataclass(frozen=True)
class Rating:
    """An engine's rating, every value known (given or defaulted). Speeds [rad/s], torques [N m]."""

    fuel: str
    displacement: float          # [m^3]
    power: float                 # [W]
    rated_speed: float
    max_torque: float
    torque_speeds: tuple[float, float]   # the plateau w_T1, w_T2 (equal for a peak)
    idle_speed: float
    boosted: bool

    @property
    def rated_torque(self) -> float:
        return self.power / self.rated_speed


def rating(*, fuel: str, displacement: float, power: float, rated_speed: float | None = None,
           max_torque: float | None = None, max_torque_speed: float | None = None,
           idle_speed: float | None = None) -> tuple[Rating, dict[str, str]]:
    """The whole rating from what is given, and ``{name: how it was derived}`` for each default."""
    kind = FUELS[fuel]
    derived: dict[str, str] = {}
    speed = rated_speed or kind.rated_rpm * RPM
    boosted = kind.always_boosted or 4 * math.pi * (power / speed) / displacement > BOOSTED_BMEP
    if rated_speed is None:
        speed = (kind.boosted_rated_rpm if boosted else kind.rated_rpm) * RPM
        boosted = kind.always_boosted or 4 * math.pi * (power / speed) / displacement > BOOSTED_BMEP
        derived["max_power_rpm"] = (f"{speed / RPM:.0f} rpm, the {'boosted' if boosted else 'naturally aspirated'} "
                                    f"{fuel} default")
    t_p = power / speed
    if max_torque is None:
        factor = 1.20 if fuel == "diesel" else 1.12 if boosted else 1.15
        max_torque = factor * t_p
        derived["max_torque_nm"] = f"{max_torque:.1f} N m = {factor} x the torque at rated power ({t_p:.1f} N m)"
    if max_torque_speed is not None:
        plateau = (max_torque_speed, max_torque_speed)
    else:
        plateau = ((0.45, 0.80) if fuel == "diesel" else (0.30, 0.80) if boosted else (0.67, 0.67))
        plateau = (plateau[0] * speed, plateau[1] * speed)
        derived["max_torque_rpm"] = (f"{plateau[0] / RPM:.0f} rpm" if plateau[0] == plateau[1] else
                                     f"a plateau {plateau[0] / RPM:.0f}-{plateau[1] / RPM:.0f} rpm")
    idle = idle_speed or kind.idle_rpm * RPM
    if idle_speed is None:
        derived["idle_rpm"] = f"{kind.idle_rpm:.0f} rpm, the {fuel} default"
    return Rating(fuel, displacement, power, speed, max_torque, plateau, idle, boosted), derived


def rating_problems(engine: Rating) -> list[str]:
    """Why a rating is impossible (the torque curve could not hold it), each a sentence."""
    found = []
    t_p = engine.rated_torque
    low, high = engine.torque_speeds
    if engine.max_torque < t_p * (1 - 1e-9):
        found.append(f"max_torque_nm {engine.max_torque:g} is below the torque at rated power, "
                     f"{t_p:.1f} N m = max_power_kw / max_power_rpm")
    if engine.max_torque * high > engine.power * (1 + 1e-9):
        found.append(f"max_torque_nm {engine.max_torque:g} at {high / RPM:.0f} rpm is "
                     f"{engine.max_torque * high / 1e3:.1f} kW, more than max_power_kw {engine.power / 1e3:g}")
    if high >= engine.rated_speed:
        found.append(f"max_torque_rpm {high / RPM:.0f} is not below max_power_rpm {engine.rated_speed / RPM:.0f}")
    if engine.idle_speed >= low:
        found.append(f"idle_rpm {engine.idle_speed / RPM:.0f} is not below max_torque_rpm {low / RPM:.0f}")
    return found


def full_load(engine: Rating, *, points: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """The full-load brake torque (the shape of this module's docstring) on a grid from 0 to the
    cut-off: ``(speeds [rad/s], torques [N m])``."""
    w_p, t_p, t_max = engine.rated_speed, engine.rated_torque, engine.max_torque
    low, high = engine.torque_speeds
    idle = engine.idle_speed
    share = 0.50 if engine.fuel == "diesel" else 0.45 if engine.boosted else 0.65
    t_idle = share * t_max
    slope = -t_p / w_p
    curve = (t_max - t_p - slope * (high - w_p)) / (high - w_p) ** 2
    quadratic = curve <= t_p / w_p ** 2 and 2 * curve * (high - w_p) + slope <= 0

    def torque(w: float) -> float:
        if w <= idle:
            return t_idle
        if w <= low:
            return t_max - (t_max - t_idle) * ((low - w) / (low - idle)) ** 2
        if w <= high:
            return t_max
        if w <= w_p:
            if quadratic:
                return t_p + slope * (w - w_p) + curve * (w - w_p) ** 2
            return t_max + (t_p - t_max) * (w - high) / (w_p - high)
        return max(t_p * (CUT_OFF * w_p - w) / ((CUT_OFF - 1) * w_p), 0.0)

    grid = set(np.linspace(idle, CUT_OFF * w_p, points).round(6)) | {0.0, round(low, 6), round(high, 6), round(w_p, 6)}
    speeds = np.array(sorted(grid))
    torques = np.array([torque(w) for w in speeds])
    return speeds, np.where(torques < 1e-9 * t_max, 0.0, torques)


#: Specific powers [kW/L] between which a gasoline engine's default peak efficiency falls by
#: OTTO_SHARE: a highly boosted engine runs a compression ratio of about 9.5 where an efficient
#: naturally aspirated one runs 13; the Otto cycle's 1 - r^(1 - gamma), gamma = 1.3, gives 8.5 % less.
SPECIFIC_POWER_SPAN, OTTO_SHARE = (80.0, 120.0), 1 - (1 - 9.5 ** -0.3) / (1 - 13.0 ** -0.3)


def default_peak_efficiency(engine: Rating) -> float:
    """The fuel's default peak efficiency, for gasoline less OTTO_SHARE in proportion to the
    specific power within SPECIFIC_POWER_SPAN (an assumption, stated above)."""
    kind = FUELS[engine.fuel]
    if engine.fuel != "gasoline":
        return kind.peak_efficiency
    low, high = SPECIFIC_POWER_SPAN
    share = min(max((engine.power / engine.displacement / 1e6 - low) / (high - low), 0.0), 1.0)
    return kind.peak_efficiency * (1 - OTTO_SHARE * share)


def friction_coefficients(fuel: str, scale: float | None = None) -> tuple[float, float, float]:
    """``(p_0 [Pa], p_1 [Pa s/rad], p_2 [Pa s²/rad²])`` of p_fric = p_0 + p_1 w + p_2 w², ``scale``
    times Heywood's correlation (default the fuel's)."""
    s = FUELS[fuel].friction_scale if scale is None else scale
    per_krpm = 1000 * RPM
    return s * 0.97 * BAR, s * 0.15 * BAR / per_krpm, s * 0.05 * BAR / per_krpm ** 2


#: phi's constants (seed 000 eq. 4-8) and the speed it is held above [rad/s].
SPEED_SHAPE, SPEED_SHAPE_EXPONENT, SPEED_SHAPE_HELD = 2.092, 0.36, 2000 * RPM


def speed_factor(speeds: np.ndarray) -> np.ndarray:
    """phi(w) = 1 - 2.092 min(w, 2000 rpm)^-0.36 of this module's docstring (``speeds`` [rad/s];
    a standing engine, w = 0, gets 1: it burns nothing)."""
    speeds = np.asarray(speeds, dtype=float)
    held = np.minimum(np.maximum(speeds, 1.0), SPEED_SHAPE_HELD)
    return np.where(speeds > 0, 1 - SPEED_SHAPE * held ** -SPEED_SHAPE_EXPONENT, 1.0)


@dataclass(frozen=True)
class WillansMap:
    """The fuel map of this module's Willans line: ``fuel(w, T)`` [kg/s] on a grid, with its e."""

    speeds: np.ndarray
    torques: np.ndarray
    fuel: np.ndarray             # [len(speeds), len(torques)]
    indicated_efficiency: float  # e


def willans_map(engine: Rating, *, peak_efficiency: float, speeds: np.ndarray, full_torque: np.ndarray,
                torque_points: int = 12, friction_scale: float | None = None) -> WillansMap:
    """The fuel map on ``speeds`` (the full-load grid, ``full_torque`` there) by about
    ``torque_points`` brake torques from the largest motoring torque (negative) to the largest
    full-load torque, 0 among them (the pumping loss's kink)."""
    kind = FUELS[engine.fuel]
    p_0, p_1, p_2 = friction_coefficients(engine.fuel, friction_scale)
    per_pressure = engine.displacement / (4 * math.pi)
    friction = per_pressure * (p_0 + p_1 * speeds + p_2 * speeds ** 2)
    running = speeds > 0
    phi = speed_factor(speeds) if kind.speed_shape else np.ones_like(speeds, dtype=float)
    best = float(np.max(phi[running] * full_torque[running] / (full_torque[running] + friction[running])))
    e = peak_efficiency / best
    motoring = float(np.max(friction)) + per_pressure * kind.pumping_bar * BAR
    top = float(np.max(full_torque))
    below = max(2, round(torque_points * motoring / (motoring + top)))
    torques = np.concatenate([np.linspace(-motoring, 0.0, below + 1)[:-1], np.linspace(0.0, top, torque_points - below)])
    load = np.clip(torques[None, :] / np.maximum(full_torque[:, None], 1e-9), 0.0, 1.0)
    pumping = per_pressure * kind.pumping_bar * BAR * (1 - load)
    fuel = (torques[None, :] + friction[:, None] + pumping) * speeds[:, None] / (e * phi[:, None] * kind.lower_heating_value)
    return WillansMap(speeds, torques, fuel, e)


def brake_efficiency(fuel_map: WillansMap, speed: float, torque: float, *, heating_value: float) -> float:
    """T w / (Q m_f) of the map at one point (bilinear, as the compiled table)."""
    from powerbond.graph import Table

    table = Table.of("fuel", fuel_map.speeds, fuel_map.torques, fuel_map.fuel.tolist())
    return torque * speed / (heating_value * table(speed, torque))
