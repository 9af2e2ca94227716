"""The EPA benchmark's errors per transmission type and make: where a type's median error comes from
(the `--csv` files of benchmarks/epa_test_cars.py; nothing is run). The list has no column for an
engine's efficiency, so one make's engines can sit off the one calibrated default together; this
table shows which. Writes docs/benchmarks-epa-makes.md.

    python benchmarks/epa_test_cars.py --test ftp --csv ftp.csv
    python benchmarks/epa_test_cars.py --csv hwfe.csv
    python benchmarks/epa_makes.py ftp.csv hwfe.csv
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from epa_spread import from_the_runs, judged, run_files

ROOT = Path(__file__).resolve().parent.parent
MAKE = "Represented Test Veh Make"
#: A make is shown for a type where it has at least this many judged rows in the city test.
LEAST_ROWS = 8


def by_type_and_make(path: str, rows):
    """Rows and median signed error per (type, make) of one benchmark CSV."""
    outcome = judged(path, rows, [MAKE])
    outcome[MAKE] = outcome[MAKE].str.strip().str.upper()    # "PORSCHE" and "Porsche" are one make
    return outcome.groupby(["type", MAKE])["relative"].agg(["count", "median"])


def main() -> None:
    options = run_files(__doc__.splitlines()[0])

    from powerbond.vehicles.epa_list import city_rows, highway_rows

    city = by_type_and_make(options.city_csv, city_rows())
    highway = by_type_and_make(options.highway_csv, highway_rows())
    lines = ["| type | make | FTP-75 rows | FTP-75 median error | HWFET rows | HWFET median error |",
             "|---|---|---|---|---|---|"]
    for kind in sorted(city.index.get_level_values("type").unique()):
        makes = city.loc[kind]
        shown = makes[makes["count"] >= LEAST_ROWS].sort_values("median")
        rest = makes[makes["count"] < LEAST_ROWS]
        for make, row in shown.iterrows():
            road = highway["median"].get((kind, make), np.nan)
            road_rows = int(highway["count"].get((kind, make), 0))
            lines.append(f"| {kind} | {make} | {int(row['count'])} | {100 * row['median']:+.1f} % | {road_rows} | "
                         + ("– |" if np.isnan(road) else f"{100 * road:+.1f} % |"))
        if len(rest):
            lines.append(f"| {kind} | {len(rest)} makes of fewer than {LEAST_ROWS} rows | {int(rest['count'].sum())} | "
                         "– | – | – |")
    print("\n".join(lines))
    if options.no_docs:
        return
    (ROOT / "docs" / "benchmarks-epa-makes.md").write_text("\n".join([
        "# Benchmark: the EPA Test Car List's errors per transmission type and make",
        "",
        from_the_runs("epa_makes.py") + ": per transmission type, each make with at least "
        f"{LEAST_ROWS} judged city rows, its rows and its median error (predicted / measured − 1; + is a model "
        "that burns too little). Every engine gets one calibrated peak efficiency (docs/vehicles.md), so a make whose "
        "engines are better or worse at part load than that default sits off together.",
        "",
        *lines,
        "",
    ]), encoding="utf-8")


if __name__ == "__main__":
    main()
