"""The built-in sedan over the EPA UDDS cycle (1369 s): powerbond's wall time per solver and step, against FASTSim 3.x.

    python benchmarks/vehicle_udds.py [--fastsim-python PATH] [--no-docs]

powerbond: ``powerbond.load(vehicle_path("sedan"))``, loaded and compiled before timing, then
``model.simulate(1369, method=..., dt=..., output_dt=1.0, inputs=cycle_inputs(load_cycle("udds")))``,
best of 5 wall times for RK4 at dt = 10, 5 and 2 ms (also with the energy ledger's quadratures),
semi-implicit Euler at dt = 20 and 10 ms, ROS2 at 20, 10 and 5 ms (the default; also with the
ledger's quadratures, as `vehicle simulate` runs it: with their energy closure), and
scipy's LSODA and BDF at their defaults (each variable-step method runs once first in a child
process with a 60 s limit; a failure or a timeout is recorded, not waited for). As a check of each
answer: the fuel used [kg] (the ``fuel_used`` signal's last value, else the trapezoid of
``fuel_rate``) and the largest |vehicle_speed − v_ref| [m/s].

Also ``simulate_vehicle("sedan", cycle="udds")`` (the API of `vehicle simulate`: loading, the default
method, the ledger, the summary), best of 5 in process on a warm cache; and the first load + derive + compile with an empty cache, and the cached reload, each the wall
time of a child ``python -c`` with ``POWERBOND_CACHE_DIR`` set to a fresh directory (the second
child with the same directory) minus that of a bare ``python -c "import powerbond"``.

FASTSim (backward, quasi-static) runs in its own virtual environment (``--fastsim-python``, default
``/tmp/fastsim-venv/bin/python``; install it with ``python -m venv /tmp/fastsim-venv &&
/tmp/fastsim-venv/bin/pip install "fastsim>=3.1,<3.2"``): its shipped 2012 Ford Fusion over its
shipped ``udds.csv``, best of 5 ``SimDrive.run()`` (``walk()`` in older 3.x) timed inside that
process, each on a fresh ``SimDrive``. Writes ``docs/benchmarks-vehicle.md`` unless ``--no-docs``.
"""

from __future__ import annotations

import argparse
import compileall
import datetime as _dt
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(HERE))

import numpy as np  # noqa: E402

import powerbond  # noqa: E402
from timing import best  # noqa: E402
from powerbond.errors import SimulationError  # noqa: E402
from powerbond.vehicles.cycles import load_cycle  # noqa: E402
from powerbond.vehicles.run import cycle_inputs, vehicle_path  # noqa: E402

REPEATS = 5
#: (method, dt): fixed-step runs in-process; variable-step ones (dt None) probed in a child first.
RUNS = (("rk4", 0.01), ("rk4", 0.005), ("rk4", 0.002), ("rk4", 0.002, "energy"), ("euler-si", 0.02),
        ("euler-si", 0.01), ("ros2", 0.02), ("ros2", 0.01), ("ros2", 0.005), ("ros2", 0.005, "energy"),
        ("lsoda", None), ("bdf", None))   # "energy": with the ledger's quadratures
VARIABLE_LIMIT = 60.0  #: [s] a variable-step run longer than this is recorded as a timeout
OUTPUT_DT = 1.0
DEFAULT_FASTSIM = "/tmp/fastsim-venv/bin/python"
INSTALL_HINT = 'python -m venv /tmp/fastsim-venv && /tmp/fastsim-venv/bin/pip install "fastsim>=3.1,<3.2"'
FASTSIM_VEHICLE, FASTSIM_CYCLE = "2012_Ford_Fusion.yaml", "udds.csv"
TARGET_RUN, TARGET_COMPILE, TARGET_CACHED = 0.2, 5.0, 0.3  # [s] (the cached reload: the whole process)

#: Run in a child process: one simulation of the sedan over UDDS; prints a JSON line.
PROBE = r"""
import json, sys, time
import numpy as np
sys.path.insert(0, sys.argv[1])
import powerbond
from powerbond.vehicles.cycles import load_cycle
from powerbond.vehicles.run import cycle_inputs, vehicle_path
method = sys.argv[2]
dt = None if sys.argv[3] == "none" else float(sys.argv[3])
model = powerbond.load(vehicle_path("sedan"))
model.compiled()
trace = load_cycle("udds")
inputs = cycle_inputs(trace)
start = time.perf_counter()
try:
    result = model.simulate(float(trace.duration), method=method, dt=dt, output_dt=float(sys.argv[4]), inputs=inputs)
except Exception as error:
    print(json.dumps({"ok": False, "wall": time.perf_counter() - start, "message": str(error).splitlines()[0][:160],
                      "time": getattr(error, "time", None)}))
    raise SystemExit(0)
wall = time.perf_counter() - start
columns = result.columns()
fuel = (float(result["fuel_used"][-1]) if "fuel_used" in columns
        else float(np.trapezoid(result["fuel_rate"], result["t"])))
error = float(np.max(np.abs(np.asarray(result["vehicle_speed"]) - np.asarray(result["v_ref"]))))
print(json.dumps({"ok": True, "wall": wall, "fuel": fuel, "error": error}))
"""

#: Run with FASTSim's python: best of N runs of its Ford Fusion over its UDDS; prints a JSON line.
FASTSIM = r"""
import json, sys, time
import numpy as np
import fastsim as fsim
repeats = int(sys.argv[1])
veh = fsim.Vehicle.from_resource(sys.argv[2])
cyc = fsim.Cycle.from_resource(sys.argv[3])
times = []
for _ in range(repeats):
    sd = fsim.SimDrive(veh, cyc)
    run = getattr(sd, "run", None) or sd.walk
    start = time.perf_counter()
    run()
    times.append(time.perf_counter() - start)
d = sd.to_dict()
v = d["veh"]
out = {"version": getattr(fsim, "__version__", "?"), "times": times, "best": min(times),
       "vehicle": v.get("name") or " ".join(str(v.get(k)) for k in ("year", "make", "model") if v.get(k)),
       "name": v.get("name"), "type": veh.veh_type(), "cycle_steps": cyc.len()}
try:
    out["distance_m"] = float(v["state"]["dist_meters"])
    speed = np.asarray(v["history"]["speed_ach_meters_per_second"], dtype=float)
    ref = np.asarray(d["cyc"]["speed_meters_per_second"], dtype=float)
    out["error"] = float(np.max(np.abs(speed - ref)))
except Exception:
    pass
try:
    conv = next(iter(v["pt_type"].values()))
    energy = float(conv["fc"]["state"]["energy_fuel_joules"])
    specific = float(conv["fs"]["specific_energy_joules_per_kilogram"])
    out.update(fuel_energy_j=energy, specific_energy=specific, fuel=energy / specific)
except Exception:
    pass
print(json.dumps(out))
"""


def closure(model, result) -> float | None:
    """The energy ledger's (fuel − accounted) / fuel of a run with the energy integrals, else None."""
    from powerbond.vehicles.ledger import ledger

    return ledger(model, result).closure if any(name.startswith("energy:") for name in result.state_names) else None


def api_run() -> dict:
    """``simulate_vehicle("sedan", cycle="udds")`` in process, best of REPEATS after a warm-up."""
    from powerbond.vehicles.run import simulate_vehicle

    holder = {}

    def once():
        holder["run"] = simulate_vehicle("sedan", cycle="udds")

    once()
    wall = best(once, REPEATS)
    model, result, summary = holder["run"]
    return {"wall": wall, "method": result.method, "dt": model.settings.dt, "fuel": summary.fuel_kg,
            "closure": summary.energy_closure}


def check(result) -> tuple[float, float]:
    """Fuel used [kg] and the largest |vehicle_speed − v_ref| [m/s] of a result."""
    columns = result.columns()
    fuel = (float(result["fuel_used"][-1]) if "fuel_used" in columns
            else float(np.trapezoid(result["fuel_rate"], result["t"])))
    error = float(np.max(np.abs(np.asarray(result["vehicle_speed"]) - np.asarray(result["v_ref"]))))
    return fuel, error


def child_wall(code: str, env: dict, repeats: int = 1) -> float:
    """Best wall time [s] of ``python -c code`` (it must succeed)."""
    def once():
        subprocess.run([sys.executable, "-c", code], env=env, check=True, stdout=subprocess.DEVNULL)
    return best(once, repeats)


def compile_times(cache_root: Path) -> dict:
    """Cold (empty cache) and cached load + compile of the sedan, each minus a bare import, best of 3.
    powerbond's sources are byte-compiled first, as pip leaves an installed package (a process that
    finds no bytecode compiles each module it imports: 0.32 s against 0.25 s for the sedan here, best of 5
    with PYTHONDONTWRITEBYTECODE and the __pycache__ folders removed)."""
    compileall.compile_dir(str(REPO / "src" / "powerbond"), quiet=1)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO / "src"), os.environ.get("PYTHONPATH", "")])}
    bare = child_wall("import powerbond", env, 3)
    code = ("import powerbond; from powerbond.vehicles.run import vehicle_path; "
            "powerbond.load(vehicle_path('sedan')).compiled()")
    cold, cached = [], []
    for i in range(3):
        directory = cache_root / f"fresh{i}"
        directory.mkdir()
        fresh = {**env, "POWERBOND_CACHE_DIR": str(directory)}
        cold.append(child_wall(code, fresh))
        cached.append(child_wall(code, fresh))
    return {"bare": bare, "cold": min(cold) - bare, "cached": min(cached) - bare,
            "cold_raw": min(cold), "cached_raw": min(cached)}


def probe(method: str, dt: float | None, env: dict) -> dict:
    """One run in a child process, killed after VARIABLE_LIMIT seconds (plus the child's start-up)."""
    args = [sys.executable, "-c", PROBE, str(REPO / "src"), method, "none" if dt is None else repr(dt), repr(OUTPUT_DT)]
    try:
        done = subprocess.run(args, env=env, capture_output=True, text=True, timeout=VARIABLE_LIMIT + 15)
    except subprocess.TimeoutExpired:
        return {"ok": False, "timeout": True}
    if done.returncode != 0 or not done.stdout.strip():
        return {"ok": False, "message": (done.stderr.strip().splitlines() or ["no output"])[-1][:160]}
    answer = json.loads(done.stdout.strip().splitlines()[-1])
    if answer.get("ok") and answer["wall"] > VARIABLE_LIMIT:
        return {"ok": False, "timeout": True, "wall": answer["wall"]}
    return answer


def run_fastsim(python: str) -> dict:
    if not Path(python).exists():
        print(f"FASTSim is not installed: no python at {python}. Install it with\n    {INSTALL_HINT}\n"
              "or give its python with --fastsim-python PATH.", file=sys.stderr)
        return {"missing": True}
    try:
        done = subprocess.run([python, "-c", FASTSIM, str(REPEATS), FASTSIM_VEHICLE, FASTSIM_CYCLE],
                              capture_output=True, text=True, timeout=300, cwd=tempfile.gettempdir())
    except subprocess.TimeoutExpired:
        return {"failure": "timed out after 300 s"}
    if done.returncode != 0 or not done.stdout.strip():
        return {"failure": (done.stderr.strip().splitlines() or ["no output"])[-1][:200]}
    return json.loads(done.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fastsim-python", default=DEFAULT_FASTSIM, metavar="PATH",
                        help=f"python of FASTSim's virtual environment (default {DEFAULT_FASTSIM})")
    parser.add_argument("--no-docs", action="store_true")
    args = parser.parse_args(argv)
    total = time.perf_counter()
    cache_root = Path(tempfile.mkdtemp(prefix="powerbond-vehicle-bench-"))
    try:
        # everything below compiles into scratch caches, never the user's
        os.environ["POWERBOND_CACHE_DIR"] = str(cache_root / "main")
        compiled = compile_times(cache_root)
        print(f"compile {compiled['cold']:.3f} s, cached {compiled['cached']:.3f} s "
              f"(bare import {compiled['bare']:.3f} s)", file=sys.stderr)

        fastsim = run_fastsim(args.fastsim_python)
        if "best" in fastsim:
            print(f"FASTSim {fastsim['version']} {fastsim['vehicle']}: {fastsim['best'] * 1e3:.2f} ms", file=sys.stderr)
        elif "failure" in fastsim:
            print(f"FASTSim failed: {fastsim['failure']}", file=sys.stderr)

        api = api_run()
        print(f"simulate_vehicle: {api['wall']:.4f} s ({api['method']} {api['dt']} s)", file=sys.stderr)
        model = powerbond.load(vehicle_path("sedan"))
        system = model.compiled()
        trace = load_cycle("udds")
        inputs = cycle_inputs(trace)
        duration = float(trace.duration)
        env = dict(os.environ)
        rows = []  # (solver, step, wall or None, note, fuel, error, runs)
        for method, dt, *energy in RUNS:
            step = ("default" if dt is None else f"{dt * 1e3:g} ms") + (" + energy" if energy else "")
            holder = {}

            def simulate():
                holder["result"] = model.simulate(duration, method=method, dt=dt, output_dt=OUTPUT_DT, inputs=inputs,
                                                  activity="energy" if energy else None)

            times = []
            if dt is None:  # once first, in a child with a time limit
                first = probe(method, dt, env)
                if not first.get("ok"):
                    if first.get("timeout"):
                        note = f"timeout (> {VARIABLE_LIMIT:g} s)"
                    else:
                        at = first.get("time")
                        note = "failed" + (f" at t = {at:.0f} s" if at is not None else "")
                        if first.get("wall") is not None:
                            note += f" after {first['wall']:.1f} s"
                    rows.append((method, step, None, note, None, None, 0))
                    print(f"{method}: {note}: {first.get('message', '')}", file=sys.stderr)
                    continue
                times.append(first["wall"])
            try:
                # the variable-step ones repeat only as far as VARIABLE_LIMIT allows in all
                more = REPEATS if not times else min(REPEATS - 1, int((VARIABLE_LIMIT - times[0]) // times[0]))
                for _ in range(more):
                    start = time.perf_counter()
                    simulate()
                    times.append(time.perf_counter() - start)
            except SimulationError as error:
                at = getattr(error, "time", None)
                note = "failed" + (f" at t = {at:.0f} s" if at is not None else "")
                rows.append((method, step, None, note, None, None, 0))
                print(f"{method} {step}: {note}: {str(error).splitlines()[0][:160]}", file=sys.stderr)
                continue
            note = ""
            if "result" in holder:
                fuel, err = check(holder["result"])
                ratio = closure(model, holder["result"])
                note = f"closure {ratio:.1e}" if ratio is not None else ""
            else:
                fuel, err = first["fuel"], first["error"]
            rows.append((method, step, min(times), note, fuel, err, len(times)))
            print(f"{method} {step}: {min(times):.4f} s (best of {len(times)}), fuel {fuel:.4f} kg, "
                  f"max speed error {err:.3f} m/s", file=sys.stderr)
    finally:
        shutil.rmtree(cache_root, ignore_errors=True)

    reference = fastsim.get("best")
    lines = ["| model | solver | step | wall time [s] | × FASTSim | fuel [kg] | max speed error [m/s] | energy closure |",
             "|---|---|---|---|---|---|---|---|"]
    for method, step, wall, note, fuel, err, runs in rows:
        if wall is None:
            lines.append(f"| powerbond sedan | {method} | {step} | {note} | – | – | – | – |")
            continue
        shown = f"{wall:.4f}" + (f" (best of {runs})" if runs < REPEATS else "")
        ratio = f"{wall / reference:.1f}×" if reference else "–"
        lines.append(f"| powerbond sedan | {method} | {step} | {shown} | {ratio} | {fuel:.4f} | {err:.3f} | "
                     f"{note.removeprefix('closure ') or '–'} |")
    ratio = f"{api['wall'] / reference:.1f}×" if reference else "–"
    lines.append(f"| `simulate_vehicle(\"sedan\", cycle=\"udds\")`: loading, ledger, summary | {api['method']} "
                 f"(the default) | {api['dt'] * 1e3:g} ms | {api['wall']:.4f} | {ratio} | {api['fuel']:.4f} | – | "
                 f"{api['closure']:.1e} |")
    if fastsim.get("missing"):
        lines.append("| FASTSim | – | – | not installed | – | – | – |")
    elif "failure" in fastsim:
        lines.append(f"| FASTSim | – | – | failed: {fastsim['failure']} | – | – | – |")
    else:
        fuel = f"{fastsim['fuel']:.4f}" if "fuel" in fastsim else "–"
        err = f"{fastsim['error']:.3f}" if "error" in fastsim else "–"
        lines.append(f"| FASTSim {fastsim['version']}: {fastsim['vehicle']} | backward, quasi-static | 1 s | "
                     f"{reference:.4f} | 1.0× | {fuel} | {err} |")
    table = "\n".join(lines)

    met = lambda value, target: "met" if value < target else "NOT met"  # noqa: E731
    timed = [wall for _, _, wall, *_ in rows if wall is not None]
    summary = [f"- first load + derive + compile, empty cache: **{compiled['cold']:.2f} s** (target < "
               f"{TARGET_COMPILE:g} s: {met(compiled['cold'], TARGET_COMPILE)}); child process {compiled['cold_raw']:.2f} s "
               f"minus a bare `import powerbond` child {compiled['bare']:.3f} s, best of 3",
               f"- cached reload, the whole process: **{compiled['cached_raw']:.3f} s** (target < {TARGET_CACHED:g} s: "
               f"{met(compiled['cached_raw'], TARGET_CACHED)}); {compiled['cached']:.3f} s of it past a bare "
               f"`import powerbond` child, best of 3",
               f"- `simulate_vehicle(\"sedan\", cycle=\"udds\")` with the default method ({api['method']} at "
               f"{api['dt'] * 1e3:g} ms), loading included: **{api['wall']:.3f} s** (target < {TARGET_RUN:g} s: "
               f"{met(api['wall'], TARGET_RUN)})"
               + (f"; {api['wall'] / reference:.0f}× FASTSim (target < 20×: {met(api['wall'] / reference, 20)})"
                  if reference else "")]
    if timed:
        summary.append(f"- fastest powerbond `model.simulate` over UDDS: **{min(timed):.3f} s**")
    summary.append(f"- the sedan's compiled system: {len(system.state_names)} states")
    if "fuel" in fastsim:
        summary.append(f"- FASTSim's fuel: its fuel energy {fastsim['fuel_energy_j'] / 1e6:.2f} MJ divided by its "
                       f"fuel's specific energy {fastsim['specific_energy'] / 1e6:.1f} MJ/kg"
                       + (f"; distance {fastsim['distance_m'] / 1000:.3f} km" if "distance_m" in fastsim else "")
                       + f" (the UDDS trace: {load_cycle('udds').distance / 1000:.3f} km)")
    wall_total = time.perf_counter() - total
    print(table)
    print("\n".join(summary))
    print(f"whole benchmark: {wall_total:.0f} s", file=sys.stderr)

    if not args.no_docs:
        stamp = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        fastsim_name = (f"FASTSim {fastsim['version']} ({fastsim['vehicle']}, `{FASTSIM_VEHICLE}`, over its "
                        f"`{FASTSIM_CYCLE}`)" if "best" in fastsim else "FASTSim (not run: "
                        + ("not installed" if fastsim.get("missing") else fastsim.get("failure", "?")) + ")")
        text = (
            "# Benchmarks: a vehicle over the UDDS cycle\n\n"
            f"Generated by `python benchmarks/vehicle_udds.py` on {stamp} (Python {platform.python_version()}, "
            f"{platform.machine()}, {os.cpu_count()} CPUs), in one run of {wall_total:.0f} s.\n\n"
            "**What each side simulates.** powerbond's built-in sedan (`src/powerbond/vehicles/sedan.yaml`: "
            "2.0 L mean-value engine with its intake manifold, torque converter, four-speed automatic with a "
            "shift schedule, final drive and half shafts, wheels with brakes and slip tyres, a body that heaves and pitches on its struts, with road load) "
            "integrates the forward dynamics: a PI driver with feed-forward works throttle and brake to follow "
            f"the EPA UDDS trace ({duration:g} s), so engine speed, gear shifts and the speed error come out of "
            f"the solution. {fastsim_name} is backward and quasi-static: it takes the trace's speed as achieved "
            "(where the powertrain can deliver it), derives the power needed at each 1 s step and looks up the "
            "fuel converter's efficiency, with no engine speed or gearbox dynamics and no driver. The vehicles "
            "differ too, so the fuel is a check of each answer, not a comparison.\n\n"
            f"**How.** powerbond: `model.simulate({duration:g}, method=..., dt=..., output_dt={OUTPUT_DT:g}, "
            "inputs=cycle_inputs(load_cycle(\"udds\")))` on a model loaded and compiled beforehand, best of "
            f"{REPEATS} wall times; LSODA and BDF at their defaults (rtol 1e-6, atol 1e-9) run once first in a "
            f"child process and count as a timeout past {VARIABLE_LIMIT:g} s. Fuel is the `fuel_used` signal at "
            "the end; the speed error is the largest |vehicle_speed − v_ref| at the 1 s outputs. FASTSim: best "
            f"of {REPEATS} `SimDrive.run()` calls, each on a fresh `SimDrive`, timed inside its own virtual "
            "environment's python in the same benchmark run; × FASTSim is powerbond's time over FASTSim's.\n\n"
            "*energy closure*: the ledger's (fuel energy − everything accounted) / fuel energy "
            "(`vehicles/ledger.py`), where the run integrated the energies.\n\n"
            f"**Targets** (issue 17): `simulate_vehicle` over UDDS < {TARGET_RUN:g} s and < 20× FASTSim; first "
            f"compile < {TARGET_COMPILE:g} s; cached reload (whole process) < {TARGET_CACHED:g} s.\n\n" + table + "\n\n" + "\n".join(summary) + "\n")
        (REPO / "docs" / "benchmarks-vehicle.md").write_text(text, encoding="utf-8")
        print("wrote docs/benchmarks-vehicle.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
