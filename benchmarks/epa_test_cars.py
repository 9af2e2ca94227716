"""Every gasoline, non-hybrid car of the EPA Test Car List MY2022 with an HWFE (or an FTP) test, turned
into a spec from its own row (vehicles/epa_list.py), driven through the test as the EPA runs it
(vehicles/procedures.py: HWFET after its warm-up; FTP-75 from a cold start, its soak and its
weighting) and judged against its measured, unadjusted mpg (``RND_ADJ_FE``). Writes
docs/benchmarks-epa.md (or docs/benchmarks-epa-ftp.md) and its figure.

    python benchmarks/epa_test_cars.py              # every highway row (about 1400), both cores, minutes
    python benchmarks/epa_test_cars.py --test ftp   # every city row, from cold starts
    python benchmarks/epa_test_cars.py --sample 60  # a spread sample (every n-th row), for a look

A run fails when it errs or does not follow the trace within the EPA's 2 mph (excursions shorter
than 2 s allowed, as the EPA's rule). Also timed: a spec to a compiled vehicle cold (an empty cache)
and when a vehicle of the same structure was compiled before.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
#: test → (rows of the list, the procedure, the start, the docs page, the figure)
TESTS = {"hwfe": ("HWY", "hwfet", "hot", ROOT / "docs" / "benchmarks-epa.md", ROOT / "docs" / "figures" / "epa_hwfet.png"),
         "ftp": ("FTP", "ftp", "cold", ROOT / "docs" / "benchmarks-epa-ftp.md", ROOT / "docs" / "figures" / "epa_ftp.png")}
MPH = 0.44704


def excursion_failed(t, speed, reference, *, tolerance=2 * MPH, allowed=2.0) -> tuple[bool, float]:
    """The EPA's trace rule: outside ±2 mph for longer than 2 s at a stretch fails; the longest stretch."""
    outside = np.abs(np.asarray(speed) - np.asarray(reference)) > tolerance
    longest, start = 0.0, None
    for time_, out in zip(t, outside):
        if out and start is None:
            start = time_
        elif not out and start is not None:
            longest, start = max(longest, time_ - start), None
    if start is not None:
        longest = max(longest, t[-1] - start)
    return longest > allowed, longest


def run_one(job):
    """Spec → vehicle → HWFET; a dict of the outcome (never raises)."""
    index, spec, folder, cycle, engine_start = job
    import warnings

    import yaml

    from powerbond.errors import ModelError, PowerbondError
    from powerbond.vehicles.run import simulate_vehicle

    path = Path(folder) / f"{spec['name']}.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
    outcome = {"index": index, "name": spec["name"], "refused": False}
    start = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            _, result, summary = simulate_vehicle(str(path), cycle, output_dt=0.1, start=engine_start)
        failed, longest = excursion_failed(np.asarray(result["t"]), result["vehicle_speed"], result["v_ref"])
        outcome.update(mpg=summary.mpg_us, closure=summary.energy_closure, failed=failed, longest_excursion=longest,
                       error="" if not failed else f"off the trace for {longest:.1f} s")
        outcome.update({f"mpg {bag['name']}": bag["mpg"] for bag in summary.bags or ()})
    except ModelError as error:   # the row's data make no spec (an N/V of 4.2, an axle ratio of 0)
        outcome.update(mpg=float("nan"), closure=float("nan"), failed=False, refused=True,
                       longest_excursion=float("nan"), error=" ".join(str(error).split())[:200])
    except PowerbondError as error:
        outcome.update(mpg=float("nan"), closure=float("nan"), failed=True, longest_excursion=float("nan"),
                       error=str(error).splitlines()[0][:160])
    outcome["seconds"] = time.perf_counter() - start
    return outcome


def compile_times(spec: dict) -> tuple[float, float]:
    """A spec to a compiled vehicle: in an empty cache, then again with a neighbouring car of the
    same structure already compiled (another mass and road load)."""
    import subprocess

    import yaml

    code = ("import sys, time; t0 = time.perf_counter(); from powerbond.vehicles.slots import load_vehicle;"
            "from pathlib import Path; m = load_vehicle(Path(sys.argv[1])); m.compiled(activity='energy');"
            "print(time.perf_counter() - t0)")
    with tempfile.TemporaryDirectory() as folder:
        first, second = Path(folder) / "a.yaml", Path(folder) / "b.yaml"
        first.write_text(yaml.safe_dump(spec), encoding="utf-8")
        other = dict(spec, mass_kg=spec["mass_kg"] * 1.1, name=spec["name"] + "_other")
        second.write_text(yaml.safe_dump(other), encoding="utf-8")
        env = dict(os.environ, POWERBOND_CACHE_DIR=str(Path(folder) / "cache"))
        cold = float(subprocess.run([sys.executable, "-c", code, str(first)], env=env, check=True,
                                    capture_output=True, text=True).stdout)
        warm = float(subprocess.run([sys.executable, "-c", code, str(second)], env=env, check=True,
                                    capture_output=True, text=True).stdout)
    return cold, warm


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--test", choices=tuple(TESTS), default="hwfe", help="the list's test (default hwfe)")
    parser.add_argument("--sample", type=int, help="only about this many rows, evenly spread")
    parser.add_argument("--match", help="only the rows whose make and model contain this (no case)")
    parser.add_argument("--type", choices=("automatic", "dct", "manual", "cvt"), help="only this transmission type")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--no-docs", action="store_true", help="print, do not write the docs")
    parser.add_argument("--csv", help="write every car's outcome to this CSV")
    options = parser.parse_args()

    from powerbond.vehicles.epa_list import spec_of, test_rows

    category, cycle, engine_start, _, _ = TESTS[options.test]
    rows = test_rows(category)
    if options.match:
        names = rows["Represented Test Veh Make"] + " " + rows["Represented Test Veh Model"]
        rows = rows[names.str.contains(options.match, case=False, regex=False)]
    if options.type:
        from powerbond.vehicles.epa_list import TRANSMISSIONS

        rows = rows[rows["Tested Transmission Type Code"].map(TRANSMISSIONS) == options.type]
    if options.sample:
        rows = rows.iloc[np.linspace(0, len(rows) - 1, options.sample).round().astype(int)]
    specs = [spec_of(row) for _, row in rows.iterrows()]
    cold, warm = compile_times(specs[0])
    print(f"spec to compiled vehicle: {cold:.2f} s cold, {warm:.2f} s with the structure compiled before")
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        jobs = [(i, spec, folder, cycle, engine_start) for i, spec in enumerate(specs)]
        # compile each structure once before the workers race for it
        structures = {}
        for job in jobs:
            structures.setdefault((job[1]["transmission"]["type"], job[1]["drive"]), job)
        outcomes = [run_one(job) for job in structures.values()]
        done = {o["index"] for o in outcomes}
        with multiprocessing.Pool(options.workers) as pool:
            for n, outcome in enumerate(pool.imap_unordered(run_one, [j for j in jobs if j[0] not in done]), start=1):
                outcomes.append(outcome)
                if n % 20 == 0 or n == len(jobs) - len(done):
                    print(f"\r{len(outcomes)}/{len(jobs)} cars, {time.perf_counter() - start:.0f} s", end="",
                          file=sys.stderr, flush=True)
    print(file=sys.stderr)
    elapsed = time.perf_counter() - start
    frame = report(rows, outcomes, elapsed=elapsed, cold=cold, warm=warm, workers=options.workers,
                   write=not options.no_docs, sample=options.sample, test=options.test)
    if options.csv:
        frame.to_csv(options.csv, index=False)


def report(rows, outcomes, *, elapsed, cold, warm, workers, write, sample, test="hwfe"):
    import pandas as pd

    from powerbond.vehicles.epa_list import DRIVES, TRANSMISSIONS

    frame = pd.DataFrame(sorted(outcomes, key=lambda o: o["index"]))
    frame["measured"] = rows["RND_ADJ_FE"].to_numpy()
    frame["make_model"] = (rows["Represented Test Veh Make"] + " " + rows["Represented Test Veh Model"]).to_numpy()
    frame["type"] = rows["Tested Transmission Type Code"].map(TRANSMISSIONS).to_numpy()
    frame["drive"] = rows["Drive System Code"].map(DRIVES).to_numpy()
    frame["gears"] = rows["# of Gears"].to_numpy()
    frame["specific_power_kw_per_l"] = (rows["Rated Horsepower"] * 0.7457 / rows["Test Veh Displacement (L)"]).to_numpy()
    from powerbond.vehicles.epa_list import calibration_half

    frame["half"] = np.where(rows.apply(calibration_half, axis=1).to_numpy(), "calibration", "validation")
    frame["error"] = frame["error"].fillna("")
    frame["relative"] = frame["mpg"] / frame["measured"] - 1
    refused = frame[frame["refused"]]
    frame = frame[~frame["refused"]]
    good = frame[~frame["failed"]]

    def stats(part) -> str:
        error = np.abs(part["relative"].dropna())
        if error.empty:
            return "| – | – | – |"
        return (f"| {len(part)} | {100 * np.median(error):.1f} % | {100 * np.percentile(error, 90):.1f} % | "
                f"{100 * np.median(part['relative'].dropna()):+.1f} % |")

    lines = [f"| all | {len(frame)} | {int(frame['failed'].sum())} " + stats(good)]
    for column in ("half", "type", "drive"):
        for value, part in frame.groupby(column):
            lines.append(f"| {column} {value} | {len(part)} | {int(part['failed'].sum())} "
                         + stats(part[~part["failed"]]))
    table = ["| rows | cars | runs failed | judged | median abs. error | 90th percentile | median error |",
             "|---|---|---|---|---|---|---|"] + lines
    worst = good.reindex(good["relative"].abs().sort_values(ascending=False).index).head(10)
    worst_lines = ["| car | type, gears, drive | measured mpg | predicted | error |", "|---|---|---|---|---|"]
    worst_lines += [f"| {r.make_model} | {r.type}, {r.gears}, {r.drive} | {r.measured:.1f} | {r.mpg:.1f} | "
                    f"{100 * r.relative:+.1f} % |" for r in worst.itertuples()]
    failed_lines = [f"- {r.make_model} ({r.type}, {r.drive}): {r.error}" for r in frame[frame["failed"]].itertuples()]
    refused_lines = [f"- {r.make_model}: {r.error}" for r in refused.itertuples()]
    bag_lines = bag_table(rows, good) if test == "ftp" else []
    closure = good["closure"].abs()
    summary = (f"{len(frame)} cars in {elapsed:.0f} s on {workers} workers ({elapsed / max(len(frame), 1):.2f} s a car); "
               f"a spec to a compiled vehicle {cold:.2f} s cold, {warm:.2f} s with the structure compiled before; "
               f"energy closure at most {closure.max():.1e} (median {closure.median():.1e})")
    print(summary)
    print("\n".join(table))
    print("\n".join(bag_lines))
    print("\n".join(worst_lines))
    print("\n".join(failed_lines[:30]))
    print("refused:", "\n".join(refused_lines))
    if not write:
        return frame
    category, cycle, start, docs, figure = TESTS[test]
    from powerbond.vehicles.epa_list import left_out
    from powerbond.vehicles.spec_engine import FUELS

    skipped = left_out(category)["why"].value_counts()
    skipped_line = ("Tests left out as not the procedure a spec's vehicle runs (vehicles/epa_list.py `off_procedure`): "
                    + "; ".join(f"{why} ({count})" for why, count in skipped.items()) + "."
                    if len(skipped) else "")
    title = "HWFET" if test == "hwfe" else "FTP-75"
    plot(good, figure, test=title)
    docs.write_text("\n".join([
        f"# Benchmark: the EPA Test Car List over {title}",
        "",
        "Written by `python benchmarks/epa_test_cars.py" + (f" --test {test}" if test != "hwfe" else "")
        + (f" --sample {sample}" if sample else "") + "` (2 cores).",
        f"Every gasoline, non-hybrid row of the EPA Test Car List MY2022 with an {test.upper()} test "
        "(src/powerbond/data/epa, from fastsim 2.1.5's resources), turned into a spec sheet from its own "
        f"columns alone (vehicles/epa_list.py), driven through {title} as the EPA runs it from a {start} start "
        "(vehicles/procedures.py; RK4, 10 ms) and compared with the "
        "measured unadjusted fuel economy `RND_ADJ_FE`. Nothing is fitted per car. One global "
        f"default is calibrated: the gasoline engines' peak efficiency, {FUELS['gasoline'].peak_efficiency:g} (less 8.5 % from 80 to 120 kW/L, an "
        "assumption: docs/vehicles.md), where the city (FTP-75, cold) and highway (HWFET after its warm-up) "
        "median errors sum to zero on the *calibration* half (the makes whose hash is even, `benchmarks/epa_calibrate.py`); the "
        "*validation* half never entered it. The other defaults are documented in docs/vehicles.md. A run "
        "fails when it errs or leaves the trace by more than 2 mph for more than 2 s.",
        *(["", skipped_line] if skipped_line else []),
        "",
        summary + ".",
        "",
        *table,
        "",
        *bag_lines,
        "The ten largest errors:",
        "",
        *worst_lines,
        "",
        "Runs that failed:" if failed_lines else "No run failed.",
        "",
        *failed_lines,
        "",
        f"Rows whose data make no spec ({len(refused_lines)}; the spec's checks refuse them, exit 2):",
        "",
        *refused_lines,
        "",
        f"![predicted against measured {test.upper()}](figures/{figure.name})",
        "",
    ]), encoding="utf-8")
    return frame


def bag_table(rows, good) -> list[str]:
    """Each FTP bag's mpg against the list's ``FE Bag 1..3`` (the same cars), and the cold start's
    cost, bag 3 (hot) over bag 1 (cold) less one, measured and predicted."""
    measured = rows.loc[rows.index[good["index"].to_numpy()], ["FE Bag 1", "FE Bag 2", "FE Bag 3"]].to_numpy()
    predicted = good[["mpg bag 1", "mpg bag 2", "mpg bag 3"]].to_numpy()
    both = np.isfinite(measured).all(axis=1) & np.isfinite(predicted).all(axis=1)
    measured, predicted = measured[both], predicted[both]
    lines = [f"Per bag, the {both.sum()} judged cars whose row gives its bags (`FE Bag 1..3`):", "",
             "| | bag 1 (cold transient) | bag 2 (stabilised) | bag 3 (hot transient) | bag 3 / bag 1 − 1 (the cold start) |",
             "|---|---|---|---|---|"]
    error = predicted / measured - 1
    cold_measured, cold_predicted = measured[:, 2] / measured[:, 0] - 1, predicted[:, 2] / predicted[:, 0] - 1
    lines.append("| median error | " + " | ".join(f"{100 * np.median(error[:, k]):+.1f} %" for k in range(3))
                 + f" | measured {100 * np.median(cold_measured):+.1f} %, predicted {100 * np.median(cold_predicted):+.1f} % |")
    lines.append("| median abs. error | " + " | ".join(f"{100 * np.median(np.abs(error[:, k])):.1f} %" for k in range(3))
                 + f" | 10th–90th percentile measured {100 * np.percentile(cold_measured, 10):+.1f} … "
                 f"{100 * np.percentile(cold_measured, 90):+.1f} % |")
    return lines + [""]


def plot(good, path, *, test: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6.5, 6))
    for kind, part in good.groupby("type"):
        axes.scatter(part["measured"], part["mpg"], s=10, label=kind, alpha=0.7)
    low, high = 0.9 * good["measured"].min(), 1.05 * good["measured"].max()
    axes.plot([low, high], [low, high], "k-", linewidth=0.8)
    for share in (0.95, 1.05):
        axes.plot([low, high], [share * low, share * high], "k:", linewidth=0.6)
    axes.set(xlabel=f"measured {test}, unadjusted [mpg]", ylabel=f"powerbond over {test} [mpg]",
             title="EPA Test Car List MY2022: predicted against measured (±5 % dotted)")
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
