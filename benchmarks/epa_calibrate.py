"""Calibrate one global default on the calibration half of the EPA Test Car List
(vehicles/epa_list.py ``calibration_half``: by manufacturer): the gasoline engines' peak efficiency
(the Willans line's slope: it moves the city and the highway alike). Each candidate is given to every
car of (a spread sample of) that half's highway (HWFET after its warm-up) and city (FTP-75 from a
cold start) rows; the default is where the two median signed errors sum to zero (each median taken as
linear in the peak efficiency between the candidates). The light-pedal landing speed of the shift
schedules (`transmission.landing_rpm`) is held at each transmission type's default (spec_driveline.default_landing_rpm): given to the search as a second
parameter (`--landing A B`), the point where both medians are zero lay at 1860–1890 rpm and 0.42–0.43 (before
the indicated efficiency rose with speed, spec_engine.speed_factor),
outside what engines and shift maps show, so it is not calibrated for all types. The dual clutch's
is: of 1100, 1250, 1400 and 1550 rpm, 1400 gives the least of the larger of its city and highway
median errors over the calibration half's dual clutches (a peak efficiency held):

    python benchmarks/epa_calibrate.py --type dct --landing 1100 1250 1400 1550 --peak 0.4086

The other half validates the defaults (benchmarks/epa_test_cars.py reports the two halves apart).

    python benchmarks/epa_calibrate.py --peak 0.40 0.42 --sample 100   # 0.4115 (each type's landing speed)
"""

from __future__ import annotations

import argparse
import itertools
import multiprocessing
import os
import tempfile

import numpy as np

from epa_test_cars import TESTS, run_one


def specific_power_factor(spec: dict) -> float:
    """The default's fall with the specific power (spec_engine.default_peak_efficiency) as a factor."""
    from powerbond.vehicles.spec_engine import FUELS, default_peak_efficiency, rating

    engine = spec["engine"]
    rated, _ = rating(fuel=engine["fuel"], displacement=engine["displacement_l"] / 1000,
                      power=engine["max_power_kw"] * 1000)
    return default_peak_efficiency(rated) / FUELS[engine["fuel"]].peak_efficiency


def median_error(test: str, rows, *, landing: float | None, peak: float, workers: int) -> float:
    from powerbond.vehicles.epa_list import spec_of
    from powerbond.vehicles.spec_driveline import default_landing_rpm

    _, cycle, start, _, _ = TESTS[test]
    specs = []
    for _, row in rows.iterrows():
        spec = spec_of(row)
        spec["engine"]["peak_efficiency"] = peak * specific_power_factor(spec)
        if landing is not None and landing != default_landing_rpm(spec["transmission"]["type"], spec["engine"]["fuel"]):
            # a stated landing may go to 1.35 idle
            spec["transmission"]["landing_rpm"] = landing
        specs.append(spec)
    with tempfile.TemporaryDirectory() as folder, multiprocessing.Pool(workers) as pool:
        jobs = [(i, s, folder, cycle, start) for i, s in enumerate(specs)]
        outcomes = sorted(pool.map(run_one, jobs), key=lambda o: o["index"])
    relative = np.array([o["mpg"] for o in outcomes]) / rows["RND_ADJ_FE"].to_numpy() - 1
    ok = np.array([not o["failed"] and not o["refused"] for o in outcomes])
    return float(np.median(relative[ok]))


def _rpm(landing: float | None) -> str:
    return "by transmission type" if landing is None else f"{landing:.0f} rpm"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--landing", type=float, nargs="+", default=[None],
                        help="one landing speed [rpm] for every car (default: each transmission type's)")
    parser.add_argument("--peak", type=float, nargs="+", default=[0.40, 0.42],
                        help="two candidates to interpolate between, or one to hold")
    parser.add_argument("--type", choices=("automatic", "dct", "manual", "cvt"),
                        help="only the rows of this transmission type (every row of it, not a sample)")
    parser.add_argument("--sample", type=int, default=100)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    options = parser.parse_args()

    from powerbond.vehicles.epa_list import TRANSMISSIONS, calibration_half, test_rows

    samples = {}
    for test, (category, *_) in TESTS.items():
        rows = test_rows(category)
        rows = rows[rows.apply(calibration_half, axis=1)]
        if options.type is not None:
            samples[test] = rows[rows["Tested Transmission Type Code"].map(TRANSMISSIONS) == options.type]
            continue
        samples[test] = rows.iloc[np.linspace(0, len(rows) - 1, min(options.sample, len(rows))).round().astype(int)]
    corners = {}
    for landing, peak in itertools.product(options.landing, options.peak):
        corners[landing, peak] = {test: median_error(test, rows, landing=landing, peak=peak, workers=options.workers)
                                  for test, rows in samples.items()}
        shown = ", ".join(f"{test} {100 * e:+.2f} %" for test, e in corners[landing, peak].items())
        print(f"landing {_rpm(landing)}, peak efficiency {peak:.4g}: median errors {shown}", flush=True)
    if len(options.peak) != 2:
        return
    low, high = options.peak
    for landing in options.landing:
        total = {peak: sum(corners[landing, peak].values()) for peak in options.peak}
        peak = low + (high - low) * total[low] / (total[low] - total[high])
        share = (peak - low) / (high - low)
        medians = ", ".join(f"{test} {100 * ((1 - share) * corners[landing, low][test] + share * corners[landing, high][test]):+.2f} %"
                            for test in samples)
        print(f"landing {_rpm(landing)}: the medians sum to zero at peak efficiency {peak:.4f} ({medians})")
    if len(options.landing) == 2:
        # each median as a + b s + c eta (least squares over the four corners): both zero
        points = np.array([[1.0, s, p] for s, p in corners])
        fits = {test: np.linalg.lstsq(points, np.array([corners[k][test] for k in corners]), rcond=None)[0]
                for test in samples}
        matrix = np.array([fits[test][1:] for test in samples])
        target = -np.array([fits[test][0] for test in samples])
        landing, peak = np.linalg.solve(matrix, target)
        print(f"both median errors zero at a landing speed of {landing:.0f} rpm, peak efficiency {peak:.4f}")


if __name__ == "__main__":
    main()
