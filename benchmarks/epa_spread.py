"""The city-against-highway spread of the EPA benchmark, car by car: each test vehicle's FTP-75
error less its HWFET error (the two `--csv` files of benchmarks/epa_test_cars.py), its median by
quartile of the list's columns and by transmission type and drive. A spread with no pattern is
scatter; one that follows a column points at a law.

    python benchmarks/epa_test_cars.py --csv hwfe.csv
    python benchmarks/epa_test_cars.py --test ftp --csv ftp.csv
    python benchmarks/epa_spread.py ftp.csv hwfe.csv
"""

from __future__ import annotations

import argparse

COLUMNS = {"N/V Ratio": "N/V [rpm/mph]", "Equivalent Test Weight (lbs.)": "test weight [lb]",
           "Rated Horsepower": "rated power [hp]", "Test Veh Displacement (L)": "displacement [L]",
           "# of Gears": "gears"}
KEY = ["Test Vehicle ID", "Test Veh Configuration #"]


def judged(path: str, rows, columns: list[str]):
    """The judged cars of one `--csv` file of benchmarks/epa_test_cars.py (neither failed nor
    refused), each with ``columns`` of its row of ``rows`` (the list's rows that run made)."""
    import pandas as pd

    outcome = pd.read_csv(path)
    outcome = outcome[~outcome["failed"] & ~outcome["refused"]]
    return outcome.join(rows.reset_index(drop=True)[columns], on="index")


def run_files(description: str, *, docs: bool = True):
    """The command line of a table read from the two runs' `--csv` files: ``city_csv highway_csv``
    (and ``--no-docs`` where the script writes a page)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("city_csv")
    parser.add_argument("highway_csv")
    if docs:
        parser.add_argument("--no-docs", action="store_true", help="print, do not write the docs")
    return parser.parse_args()


def from_the_runs(script: str) -> str:
    """The docs' sentence that names the two runs whose `--csv` files ``script`` reads."""
    return (f"Written by `python benchmarks/{script} ftp.csv hwfe.csv` from the per-car outcomes of "
            "`python benchmarks/epa_test_cars.py --test ftp --csv ftp.csv` and `python benchmarks/epa_test_cars.py "
            "--csv hwfe.csv` ([benchmarks-epa-ftp.md](benchmarks-epa-ftp.md), [benchmarks-epa.md](benchmarks-epa.md))")


def spread(city_csv: str, highway_csv: str):
    """One row per test vehicle with both tests: its median city and highway errors and their difference."""
    from powerbond.vehicles.epa_list import city_rows, highway_rows

    parts = []
    for path, rows, name in ((city_csv, city_rows(), "city"), (highway_csv, highway_rows(), "highway")):
        outcome = judged(path, rows, KEY + list(COLUMNS))
        columns = {name: ("relative", "median")}
        if name == "city":
            columns.update({column: (column, "first") for column in COLUMNS},
                           type=("type", "first"), drive=("drive", "first"))
        parts.append(outcome.groupby(KEY).agg(**columns))
    both = parts[0].join(parts[1], how="inner").dropna(subset=["city", "highway"])
    return both.assign(spread=both["city"] - both["highway"])


def main() -> None:
    options = run_files(__doc__.splitlines()[0], docs=False)
    import pandas as pd

    both = spread(options.city_csv, options.highway_csv)
    print(f"{len(both)} test vehicles with both tests: median spread (city error - highway error) "
          f"{100 * both['spread'].median():+.1f} %")
    for column, label in COLUMNS.items():
        quartiles = pd.qcut(both[column], 4, duplicates="drop")
        medians = both.groupby(quartiles, observed=True)["spread"].median()
        print(f"by {label} quartile: " + ", ".join(f"{interval.left:g}–{interval.right:g}: {100 * value:+.1f} %"
                                                  for interval, value in medians.items()))
    for column in ("type", "drive"):
        medians = both.groupby(column)["spread"].agg(["median", "size"])
        print(f"by {column}: " + ", ".join(f"{name} {100 * row['median']:+.1f} % ({int(row['size'])})"
                                          for name, row in medians.iterrows()))


if __name__ == "__main__":
    main()
