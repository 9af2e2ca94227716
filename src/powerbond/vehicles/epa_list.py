"""The EPA Test Car List MY2022 (the part powerbond ships, ``powerbond/data/epa``) and a spec sheet
from one of its rows, from that row's own columns alone (docs/vehicles.md "Judged against the EPA's
list").

A row gives: the equivalent test weight [lb], the target coast-down coefficients A [lbf],
B [lbf/mph], C [lbf/mph²], the displacement [L], the rated power [hp], the transmission type code
and gear count, the axle ratio, the N/V ratio (engine rpm per mph in top gear) and the drive code.
Mapped: ``A``/``SA`` (automatic, semi-automatic) → automatic; ``AM``/``AMS`` (automated manual)
→ dct; ``M`` → manual; ``CVT``/``SCV`` → cvt; drive ``F`` → front, ``R`` and ``P`` (part-time
four-wheel drive, tested on two) → rear, ``A`` and ``4`` → all; 1 hp = 0.745700 kW, 1 lb =
0.45359237 kg. Hybrids are left out (:func:`is_hybrid`), and so are the tests that are not the
procedure a spec sheet's vehicle runs (:func:`off_procedure`): a flex-fuel vehicle's tests on E85
(the extract's fuel filter matched the "Gasoline" in "E85 (85% Ethanol 15% EPA Unleaded Gasoline)"),
the Cold CO tests (an FTP at 20 °F, −6.7 °C, in the list's FTP category), and a repeat run in
another drive mode: the list tests some cars with driver-selectable modes twice (the EPA's rule for a
car that does not start in its predominant mode: its best and its worst mode, the label their mean),
and it has no mode column. Of the tests of one configuration (every column of :data:`CONFIGURATION`
alike), one more than :data:`MODE_SHARE` below the best is such a run: repeats in one mode differ by
1.8 % at the median and 10.7 % at the 90th percentile, the selectable transmissions' pairs by 14 to
33 % (Hyundai's N cars, the Kia Stinger, Genesis G70 and G80, Subaru WRX and BRZ); the spec's car
drives the best one's mode.
"""

from __future__ import annotations

import re
import zlib
from importlib import resources

LB = 0.45359237
HP = 0.745699872
TRANSMISSIONS = {"A": "automatic", "SA": "automatic", "AM": "dct", "AMS": "dct", "M": "manual", "CVT": "cvt",
                 "SCV": "cvt"}
DRIVES = {"F": "front", "R": "rear", "P": "rear", "A": "all", "4": "all"}
#: Model names of hybrids and plug-in hybrids (the list has no hybrid column); with the vehicles
#: that also ran a charge-depleting test, they are left out.
HYBRID_NAMES = re.compile(r"hybrid|\bhev\b|phev|fhev|recharge|4xe|\bprime\b|prius|insight|energi|"
                          r"\b\d{2,3}e\b|\b\d{3}h\b|xdrive\d+e|sf90|plug-in", re.IGNORECASE)


#: The certification fuels a spec sheet's gasoline engine burns (Tier 2 E0; Tier 3 E10, regular).
CERTIFICATION_FUELS = ("Tier 2 Cert Gasoline", "Tier 3 E10 Premium Gasoline (9 RVP @Low Alt.)")


def load_test_cars():
    """The shipped extract as a pandas DataFrame (one row per test)."""
    import pandas as pd

    path = resources.files("powerbond") / "data" / "epa" / "22-tstcar-gasoline.csv"
    with path.open("r", encoding="utf-8") as handle:
        return pd.read_csv(handle)


#: A vehicle whose city (FTP) economy is at least this share of its highway one is a hybrid: it
#: recovers its braking (conventional cars of the list: 0.55 to 0.80; hybrids 0.85 to 1.15).
HYBRID_CITY_SHARE = 0.85


def is_hybrid(row, city_share: float | None = None) -> bool:
    """A hybrid or plug-in hybrid: by its name, a vehicle that also ran a charge-depleting test, or
    one whose FTP mpg is at least :data:`HYBRID_CITY_SHARE` of its HWFE mpg (``city_share``)."""
    return (bool(HYBRID_NAMES.search(str(row["Represented Test Veh Model"]))) or row["Charge Depleting Tested"] == "Y"
            or (city_share is not None and city_share >= HYBRID_CITY_SHARE))


def highway_rows(cars=None):
    """The benchmark's highway rows (HWFE tests): :func:`test_rows` of category HWY."""
    return test_rows("HWY", cars)


def city_rows(cars=None):
    """The benchmark's city rows (FTP-75 tests, with and without the canister load): category FTP."""
    return test_rows("FTP", cars)


#: The columns that describe a test's vehicle and test (not its run): two tests alike in all of them
#: are repeats of one configuration.
CONFIGURATION = ["Model Year", "Represented Test Veh Make", "Represented Test Veh Model", "Test Vehicle ID",
                 "Test Veh Configuration #", "Test Veh Displacement (L)", "Rated Horsepower",
                 "Tested Transmission Type Code", "# of Gears", "Drive System Code", "Equivalent Test Weight (lbs.)",
                 "Axle Ratio", "N/V Ratio", "Test Category", "Test Fuel Type Description", "Target Coef A (lbf)",
                 "Target Coef B (lbf/mph)", "Target Coef C (lbf/mph**2)"]
#: A repeat more than this share below the best test of its configuration ran in another drive mode.
MODE_SHARE = 0.12


def off_procedure(cars):
    """Why each test is not the procedure a spec's vehicle runs, a string Series ("" where it is):
    another fuel than a certification gasoline, the Cold CO test at 20 °F, or a repeat more than
    :data:`MODE_SHARE` below the best test of its configuration (another drive mode)."""
    fuel = cars["Test Fuel Type Description"]
    why = ("fuel " + fuel).where(~fuel.isin(CERTIFICATION_FUELS), "")
    why = why.mask((why == "") & (cars["Test Procedure Description"] == "Cold CO"), "Cold CO test (20 °F)")
    standard = cars[why == ""]
    best = standard.groupby(CONFIGURATION, dropna=False)["RND_ADJ_FE"].transform("max")
    other_mode = standard["RND_ADJ_FE"] < (1 - MODE_SHARE) * best
    return why.mask(other_mode.reindex(cars.index, fill_value=False),
                    f"a repeat more than {MODE_SHARE:.0%} below its configuration's best (another drive mode)")


def left_out(category: str, cars=None):
    """The tests of ``category`` that :func:`test_rows` leaves out as :func:`off_procedure`, with a
    column ``why``."""
    cars = load_test_cars() if cars is None else cars
    rows = cars[cars["Test Category"] == category]
    why = off_procedure(rows)
    return rows[why != ""].assign(why=why[why != ""])


def test_rows(category: str, cars=None):
    """Tests of ``category`` (HWY, FTP) of gasoline, non-hybrid vehicles of a mapped transmission
    type, with road-load coefficients, on a certification fuel by the standard procedure
    (:func:`off_procedure`)."""
    cars = load_test_cars() if cars is None else cars
    cars = cars[off_procedure(cars) == ""]
    key = ["Test Vehicle ID", "Test Veh Configuration #"]
    city = cars[cars["Test Category"] == "FTP"].groupby(key)["RND_ADJ_FE"].mean()
    highway = cars[cars["Test Category"] == "HWY"].groupby(key)["RND_ADJ_FE"].mean()
    share = (city / highway).rename("city_share")
    rows = cars[(cars["Test Category"] == category) & cars["Tested Transmission Type Code"].isin(TRANSMISSIONS)
                & cars[["Target Coef A (lbf)", "Target Coef B (lbf/mph)", "Target Coef C (lbf/mph**2)"]].notna().all(axis=1)]
    rows = rows.join(share, on=key)
    hybrid = rows.apply(lambda row: is_hybrid(row, None if row["city_share"] != row["city_share"] else row["city_share"]),
                        axis=1)
    return rows[~hybrid]


def calibration_half(row) -> bool:
    """The half of the list the global defaults were calibrated on (docs/vehicles.md): by
    manufacturer (a stable hash of the make, so one maker's cars stay together); the other half
    validates."""
    return zlib.crc32(str(row["Represented Test Veh Make"]).strip().lower().encode()) % 2 == 0


def spec_of(row) -> dict:
    """The spec sheet of one row, from its own columns (this module's mapping)."""
    kind = TRANSMISSIONS[row["Tested Transmission Type Code"]]
    transmission = {"type": kind, "final_drive": float(row["Axle Ratio"]),
                    "top_gear_rpm_per_mph": float(row["N/V Ratio"])}
    if kind != "cvt":
        transmission["gears"] = int(row["# of Gears"])
    name = re.sub(r"[^A-Za-z0-9]+", "_", f"{row['Represented Test Veh Make']} {row['Represented Test Veh Model']}")
    return {
        "name": f"{name.strip('_').lower()}_{row['Test Number']}",
        "description": f"EPA Test Car List MY2022: {row['Represented Test Veh Make']} {row['Represented Test Veh Model']}, "
                       f"test {row['Test Number']}",
        "mass_kg": round(float(row["Equivalent Test Weight (lbs.)"]) * LB, 3),
        "road_load_epa": {"a_lbf": float(row["Target Coef A (lbf)"]), "b_lbf_per_mph": float(row["Target Coef B (lbf/mph)"]),
                          "c_lbf_per_mph2": float(row["Target Coef C (lbf/mph**2)"])},
        "engine": {"fuel": "gasoline", "displacement_l": float(row["Test Veh Displacement (L)"]),
                   "max_power_kw": round(float(row["Rated Horsepower"]) * HP, 3)},
        "transmission": transmission,
        "drive": DRIVES[row["Drive System Code"]],
    }
