"""Twins of the EPA benchmark: the list's cars tested with two transmission types and one engine (one
make and model, the same rated power and displacement), e.g. a Mazda MX-5 with its manual and its
automatic. Whatever the engine's efficiency is, it is the same in both, so the ratio of their mpg
tests the driveline and the engine's speed law alone, with nothing calibrated: the median of
log(mpg_A / mpg_B), measured and predicted, per pair of types and test (the `--csv` files of
benchmarks/epa_test_cars.py). Writes docs/benchmarks-epa-twins.md.

    python benchmarks/epa_test_cars.py --test ftp --csv ftp.csv
    python benchmarks/epa_test_cars.py --csv hwfe.csv
    python benchmarks/epa_twins.py ftp.csv hwfe.csv
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from epa_spread import from_the_runs, judged, run_files

ROOT = Path(__file__).resolve().parent.parent
ENGINE = ["Represented Test Veh Make", "Represented Test Veh Model", "Rated Horsepower", "Test Veh Displacement (L)"]
PAIRS = (("manual", "automatic"), ("dct", "automatic"), ("cvt", "automatic"), ("manual", "dct"), ("manual", "cvt"))


def by_engine_and_type(path: str, rows):
    """Median measured and predicted mpg per (engine, transmission type) of one benchmark CSV."""
    outcome = judged(path, rows, ENGINE)
    for name in ENGINE[:2]:    # the list spells one make "Porsche" and "PORSCHE"
        outcome[name] = outcome[name].str.strip().str.upper()
    return outcome.groupby(ENGINE + ["type"]).agg(measured=("measured", "median"), predicted=("mpg", "median"))


def twins(table, first: str, second: str):
    """Per engine with both types: log(mpg_first / mpg_second), measured and predicted."""
    frame = table.reset_index()
    a = frame[frame["type"] == first].set_index(ENGINE)
    b = frame[frame["type"] == second].set_index(ENGINE)
    both = a.merge(b, left_index=True, right_index=True, suffixes=("_a", "_b"))
    measured = np.log(both["measured_a"] / both["measured_b"])
    predicted = np.log(both["predicted_a"] / both["predicted_b"])
    return both.index, measured.to_numpy(), predicted.to_numpy()


def main() -> None:
    options = run_files(__doc__.splitlines()[0])

    from powerbond.vehicles.epa_list import city_rows, highway_rows

    lines = ["| twins | test | engines | measured | predicted | predicted − measured (median) | its 10th … 90th percentile |",
             "|---|---|---|---|---|---|---|"]
    for test, path, rows in (("FTP-75", options.city_csv, city_rows()), ("HWFET", options.highway_csv, highway_rows())):
        table = by_engine_and_type(path, rows)
        for first, second in PAIRS:
            engines, measured, predicted = twins(table, first, second)
            if len(engines) == 0:
                continue
            gap = predicted - measured
            lines.append(f"| {first} / {second} | {test} | {len(engines)} | {100 * np.median(measured):+.1f} % | "
                         f"{100 * np.median(predicted):+.1f} % | {100 * np.median(gap):+.1f} % | "
                         f"{100 * np.percentile(gap, 10):+.1f} … {100 * np.percentile(gap, 90):+.1f} % |")
    print("\n".join(lines))
    if options.no_docs:
        return
    (ROOT / "docs" / "benchmarks-epa-twins.md").write_text("\n".join([
        "# Benchmark: twins of the EPA Test Car List (one engine, two transmissions)",
        "",
        from_the_runs("epa_twins.py") + ".",
        "Twins are the rows of one make and model with the same rated power and displacement, tested with two "
        "transmission types. Their engine is the same, so the ratio of their fuel economies, "
        "log(mpg of the first / mpg of the second) at the median over the engines, tests the driveline "
        "and the engine's speed law without the calibrated peak efficiency (it cancels).",
        "",
        *lines,
        "",
    ]), encoding="utf-8")


if __name__ == "__main__":
    main()
