"""powerbond benchmarks: derive + compile time, cached reload, RK4 simulation against hand-written C,
BondGraphTools, peak memory and import time. Writes the tables into ``docs/benchmarks.md``.

    python benchmarks/run_benchmarks.py            # the full run (about 5 minutes on 2 cores)
    python benchmarks/run_benchmarks.py --quick    # chains up to N = 50, 10 s simulations
    python benchmarks/run_benchmarks.py --no-bgt   # without the BondGraphTools comparison

Every measurement runs in its own fresh interpreter (``tasks.py``, ``python -c`` or the
BondGraphTools venv), so the peak resident set reported for it (``ru_maxrss``) is its own.
Progress goes to stderr; the tables (Markdown) go to stdout and into ``docs/benchmarks.md``
(unless ``--no-docs``). CI never runs this script.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
sys.path.insert(0, str(HERE))

import models  # noqa: E402

MARKER = "BENCH-RESULT "
FULL_SIZES = (2, 5, 10, 25, 50, 100, 250)
QUICK_SIZES = (2, 5, 10, 25, 50)
BGT_VENV = HERE / ".venv-bgt"
BGT_CHAIN = 20
TARGET_COMPILE_S = 5.0
TARGET_RELOAD_S = 0.2
TARGET_RATIO = 1.5
TARGET_IMPORT_S = 0.5


class TaskError(RuntimeError):
    """A measurement subprocess failed or printed no result."""


@dataclass(frozen=True)
class Config:
    """What to measure: chain sizes, simulated time and step, repeats, BondGraphTools, the docs file."""

    sizes: tuple[int, ...]
    t_end: float
    dt: float = 1e-3
    output_dt: float = 0.01
    repeats: int = 3
    min_time_s: float = 2.0
    import_repeats: int = 7
    reload_repeats: int = 3
    bgt: bool = True
    bgt_budget_s: float = 360.0
    docs: Path | None = REPO / "docs" / "benchmarks.md"
    quick: bool = False

    @property
    def largest(self) -> int:
        return max(self.sizes)


@dataclass
class Report:
    """What the run measured: one entry per section, rendered by :func:`render`."""

    machine: dict
    config: Config
    imports: list[dict] = field(default_factory=list)
    compiles: list[dict] = field(default_factory=list)
    simulations: list[dict] = field(default_factory=list)
    bgt: list[dict] = field(default_factory=list)
    wall_s: float = 0.0


# -- running measurements ---------------------------------------------------------------------------

def log(message: str) -> None:
    print(f"[bench {time.strftime('%H:%M:%S')}] {message}", file=sys.stderr, flush=True)


def parse_result(stdout: str) -> dict:
    for line in reversed(stdout.splitlines()):
        if line.startswith(MARKER):
            return json.loads(line[len(MARKER):])
    raise TaskError("no result line in the output")


def run_python(python: str, args: list[str], *, env: dict | None = None, timeout: float) -> tuple[dict, float]:
    """Run ``python args…`` and return (its BENCH-RESULT dict, the subprocess wall time)."""
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([python, *args], capture_output=True, text=True, env=env, timeout=timeout, cwd=REPO)
    except subprocess.TimeoutExpired:
        raise TaskError(f"timed out after {timeout:.0f} s") from None
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        raise TaskError(f"exit {proc.returncode}: {' | '.join(tail)}")
    try:
        return parse_result(proc.stdout), wall
    except TaskError as error:
        raise TaskError(f"{error}: {proc.stderr.strip()[-300:]}") from None


def run_task(name: str, arguments: dict, *, cache_dir: Path | None = None, timeout: float = 1800) -> dict:
    """One ``tasks.py`` measurement in a fresh interpreter; adds ``wall_s`` (the whole subprocess)."""
    env = dict(os.environ)
    if cache_dir is not None:
        env["POWERBOND_CACHE_DIR"] = str(cache_dir)
    result, wall = run_python(sys.executable, [str(HERE / "tasks.py"), name, json.dumps(arguments)],
                              env=env, timeout=timeout)
    result["wall_s"] = wall
    return result


def attempt(what: str, function, *args, **kwargs) -> dict:
    """``function(*args, **kwargs)``, or ``{"error": …}`` (logged) if the measurement failed."""
    try:
        return function(*args, **kwargs)
    except (TaskError, OSError, ValueError, KeyError) as error:
        log(f"{what} failed: {error}")
        return {"error": str(error)}


# -- the machine ------------------------------------------------------------------------------------

def machine_info() -> dict:
    """CPU model and cores, memory, OS, Python, gcc and library versions, load average."""
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    memory = ""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                memory = f"{int(line.split()[1]) / 2**20:.0f} GiB"
    except OSError:
        pass
    from powerbond.codegen.compile import CFLAGS, find_compiler

    cc = find_compiler()
    compiler = "none"
    if cc:
        try:
            compiler = subprocess.run([*cc, "--version"], capture_output=True, text=True, timeout=30).stdout.splitlines()[0]
        except (OSError, IndexError, subprocess.TimeoutExpired):
            compiler = " ".join(cc)
    versions = {}
    for module in ("powerbond", "numpy", "scipy", "sympy", "cffi"):
        try:
            versions[module] = __import__(module).__version__
        except (ImportError, AttributeError):
            versions[module] = "?"
    return {"cpu": cpu, "cores": os.cpu_count(), "memory": memory, "os": platform.platform(),
            "python": f"{platform.python_implementation()} {platform.python_version()} ({sys.executable})",
            "compiler": compiler, "cflags": " ".join(CFLAGS), "versions": versions, "load_start": load_average(),
            "date": _dt.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")}


def load_average() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "?"


# -- 5. import time ---------------------------------------------------------------------------------

PEAK_RSS = """\
def peak_rss_kb():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
"""

IMPORT_CODE = PEAK_RSS.replace("{", "{{").replace("}", "}}") + """\
import json, resource, time
t0 = time.perf_counter()
import powerbond
t1 = time.perf_counter()
{extra}
t2 = time.perf_counter()
print("BENCH-RESULT " + json.dumps({{"import_s": t1 - t0, "extra_s": t2 - t1, "rss_kb": peak_rss_kb()}}))
"""


def measure_imports(config: Config) -> list[dict]:
    """``import powerbond`` (and the lazy ``powerbond.Model``) timed inside fresh interpreters."""
    rows = []
    cases = [("import powerbond", "pass"),
             ("import powerbond; powerbond.Model", "powerbond.Model"),
             ("... + powerbond.load(half_car) (no compile)", f"powerbond.load({str(models.HALF_CAR)!r})")]
    baseline = []
    for _ in range(config.import_repeats):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True)
        baseline.append(time.perf_counter() - t0)
    for label, extra in cases:
        inside, walls, rss = [], [], 0
        try:
            for _ in range(config.import_repeats):
                result, wall = run_python(sys.executable, ["-c", IMPORT_CODE.format(extra=extra)], timeout=120)
                inside.append(result["import_s"] + result["extra_s"])
                walls.append(wall)
                rss = max(rss, result["rss_kb"])
        except TaskError as error:
            log(f"{label} failed: {error}")
            continue
        rows.append({"label": label, "best_s": min(inside), "median_s": statistics.median(inside),
                     "wall_s": min(walls), "rss_kb": rss, "python_start_s": min(baseline)})
        log(f"{label}: best {min(inside):.3f} s")
    return rows


# -- 1. derive + compile, cached reload ---------------------------------------------------------------

RELOAD_CODE = PEAK_RSS.replace("{", "{{").replace("}", "}}") + """\
import json, resource, sys, time
sys.path.insert(0, {bench!r})
t0 = time.perf_counter()
import powerbond
powerbond.Model  # the lazy export: numpy, the model and graph modules
t1 = time.perf_counter()
from models import load_model
model = load_model(json.loads({spec!r}))
t2 = time.perf_counter()
system = model.compiled()
t3 = time.perf_counter()
print("BENCH-RESULT " + json.dumps({{"total_s": t3 - t0, "import_s": t1 - t0, "build_s": t2 - t1,
      "compiled_s": t3 - t2, "backend": system.backend, "sympy_loaded": "sympy" in sys.modules,
      "rss_kb": peak_rss_kb()}}))
"""


def measure_reload(spec: dict, cache_dir: Path, repeats: int) -> dict:
    """A fresh ``python -c`` loading the model and calling ``model.compiled()`` on the warm cache: best of ``repeats``."""
    env = dict(os.environ, POWERBOND_CACHE_DIR=str(cache_dir))
    code = RELOAD_CODE.format(bench=str(HERE), spec=json.dumps(spec))
    best, walls = None, []
    for _ in range(repeats):
        result, wall = run_python(sys.executable, ["-c", code], env=env, timeout=300)
        walls.append(wall)
        if best is None or result["total_s"] < best["total_s"]:
            best = result
    best["wall_s"] = min(walls)
    return best


def measure_compile(spec: dict, work: Path, config: Config) -> dict:
    """Derive + compile ``spec`` against a fresh, empty cache directory, then reload it from there."""
    cache = Path(tempfile.mkdtemp(prefix="cache-", dir=work))
    row = {"label": models.spec_label(spec), "spec": spec, "cache": str(cache)}
    row["build"] = run_task("derive_compile", {"spec": spec}, cache_dir=cache)
    row["reload"] = attempt(f"reload {row['label']}", measure_reload, spec, cache, config.reload_repeats)
    b = row["build"]
    log(f"{row['label']}: derive {b['derive_s']:.2f} s, compile {b['compile_s']:.2f} s "
        f"(gcc CPU {b['children_cpu_s']:.2f} s), reload {row['reload'].get('total_s', float('nan')):.3f} s")
    return row


def measure_compiles(config: Config, work: Path) -> list[dict]:
    specs = [models.half_car_spec()] + [models.chain_spec(n) for n in config.sizes]
    rows = []
    for spec in specs:
        log(f"derive + compile {models.spec_label(spec)} …")
        row = attempt(models.spec_label(spec), measure_compile, spec, work, config)
        row.setdefault("label", models.spec_label(spec))
        row.setdefault("spec", spec)
        rows.append(row)
    return rows


# -- 2. simulation against hand-written C --------------------------------------------------------------

def hand_parameters(spec: dict) -> list[float]:
    """The parameter vector of the hand-written reference (values resolved by powerbond)."""
    if spec["kind"] == "chain":
        return [models.CHAIN_PARAMETERS[name] for name in ("m", "k", "c", "F0", "w")]
    values = models.load_model(spec).parameter_values()
    return [float(values[name]) for name in models.HALF_CAR_PARAMETERS]


def measure_simulation(spec: dict, cache_dir: Path, work: Path, config: Config) -> dict:
    """powerbond's RK4 and the hand-written C RK4 of the same model, timed and compared."""
    import numpy as np

    label = models.spec_label(spec)
    common = {"spec": spec, "t_end": config.t_end, "dt": config.dt, "output_dt": config.output_dt,
              "repeats": config.repeats, "min_time_s": config.min_time_s}
    pb_file, hand_file = work / f"pb-{label.replace(' ', '_')}.npy", work / f"hand-{label.replace(' ', '_')}.npy"
    log(f"simulate {label} with powerbond …")
    pb = run_task("simulate", {**common, "save": str(pb_file)}, cache_dir=cache_dir)
    log(f"simulate {label} with the hand-written C …")
    hand = run_task("hand", {**common, "params": hand_parameters(spec), "build_dir": str(work / "hand"),
                             "save": str(hand_file)})
    a, b = np.load(pb_file), np.load(hand_file)
    if a.shape != b.shape:
        raise TaskError(f"powerbond stored {a.shape} and the hand C {b.shape} (rows, states)")
    scale_final = float(np.max(np.abs(b[-1]))) or 1.0
    scale_all = float(np.max(np.abs(b))) or 1.0
    row = {"label": label, "spec": spec, "powerbond": pb, "hand": hand, "ratio": pb["best_s"] / hand["best_s"],
           "rel_diff_final": float(np.max(np.abs(a[-1] - b[-1]))) / scale_final,
           "rel_diff_trajectory": float(np.max(np.abs(a - b))) / scale_all}
    log(f"{label}: powerbond {pb['best_s']:.3f} s, hand C {hand['best_s']:.3f} s, ratio {row['ratio']:.2f}, "
        f"max rel diff {row['rel_diff_final']:.1e}")
    return row


def measure_simulations(config: Config, work: Path, compiles: list[dict]) -> list[dict]:
    caches = {json.dumps(row["spec"], sort_keys=True): Path(row["cache"]) for row in compiles if "cache" in row}
    rows = []
    for spec in (models.half_car_spec(), models.chain_spec(config.largest)):
        label = models.spec_label(spec)
        cache = caches.get(json.dumps(spec, sort_keys=True))
        if cache is None:
            rows.append({"label": label, "spec": spec, "error": "not compiled (see the compile table)"})
            continue
        row = attempt(f"simulate {label}", measure_simulation, spec, cache, work, config)
        row.setdefault("label", label)
        row.setdefault("spec", spec)
        rows.append(row)
    return rows


# -- 3. BondGraphTools ---------------------------------------------------------------------------------

def venv_python(venv: Path) -> Path:
    return venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")


def bgt_environment(deadline: float) -> tuple[Path | None, str, float]:
    """The BondGraphTools venv's Python (created and installed if needed), a note, the install time."""
    python = venv_python(BGT_VENV)
    probe = [str(python), "-c", "import BondGraphTools"]
    if python.exists() and subprocess.run(probe, capture_output=True, timeout=120).returncode == 0:
        return python, f"reused {BGT_VENV.relative_to(REPO)}", 0.0
    t0 = time.perf_counter()
    shutil.rmtree(BGT_VENV, ignore_errors=True)
    try:
        subprocess.run([sys.executable, "-m", "venv", str(BGT_VENV)], check=True, capture_output=True, timeout=120)
        budget = min(300.0, deadline - time.monotonic())
        if budget < 30:
            return None, "skipped: no time left to install BondGraphTools", 0.0
        log(f"pip install BondGraphTools 'sympy<=1.12' into {BGT_VENV.relative_to(REPO)} (timeout {budget:.0f} s) …")
        proc = subprocess.run([str(python), "-m", "pip", "install", "--disable-pip-version-check", "-q",
                               "BondGraphTools", "sympy<=1.12"], capture_output=True, text=True, timeout=budget)
    except subprocess.TimeoutExpired:
        return None, "skipped: pip install BondGraphTools timed out", time.perf_counter() - t0
    except (OSError, subprocess.CalledProcessError) as error:
        return None, f"skipped: cannot create the venv ({error})", time.perf_counter() - t0
    seconds = time.perf_counter() - t0
    if proc.returncode != 0:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["?"]
        return None, f"skipped: pip install BondGraphTools failed ({tail[0][:200]})", seconds
    return python, f"installed into {BGT_VENV.relative_to(REPO)} in {seconds:.0f} s", seconds


def bgt_simulation_support(python: Path, deadline: float) -> str:
    """``""`` when scikits.odes imports in the venv, else why BondGraphTools cannot simulate.

    One ``pip install scikits.odes`` is tried (it needs SUNDIALS); a failure is remembered in the
    venv (delete ``.venv-bgt/scikits-odes-failed.txt`` to try again).
    """
    probe = [str(python), "-c", "import scikits.odes"]
    if subprocess.run(probe, capture_output=True, timeout=120).returncode == 0:
        return ""
    marker = BGT_VENV / "scikits-odes-failed.txt"
    if marker.exists():
        return marker.read_text().strip() + " (an earlier attempt)"
    budget = min(120.0, deadline - time.monotonic() - 90)
    if budget < 20:
        return "scikits.odes not installed (no time left to try)"
    log(f"pip install scikits.odes (timeout {budget:.0f} s) …")
    try:
        proc = subprocess.run([str(python), "-m", "pip", "install", "--disable-pip-version-check", "-q", "scikits.odes"],
                              capture_output=True, text=True, timeout=budget)
        failed = proc.returncode != 0
        reason = _pip_reason(proc.stderr or proc.stdout) if failed else ""
    except subprocess.TimeoutExpired:
        failed, reason = True, "pip install scikits.odes timed out"
    if not failed and subprocess.run(probe, capture_output=True, timeout=120).returncode == 0:
        return ""
    reason = f"scikits.odes (its SUNDIALS solvers) will not install: {reason or 'installed but not importable'}"
    marker.write_text(reason + "\n")
    return reason


def _pip_reason(text: str) -> str:
    """The telling line of a failed ``pip install``: a build's ``ERROR:`` line (with the project
    being built), else the last line that mentions an error."""
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    project = ""
    for line in lines:
        if line.startswith("Project name:"):
            project = line.split(":", 1)[1].strip()
        if "ERROR:" in line and "ERROR: Failed" not in line:
            detail = line.split("ERROR:", 1)[1].strip()
            if detail.startswith("Unknown compiler(s): [['gfortran']"):
                detail = "no Fortran compiler (gfortran, flang, …)"
            return (f"{project}: " if project else "") + detail[:160]
    generic = ("subprocess-exited-with-error", "metadata-generation-failed", "status 'error'")
    telling = [line for line in lines if "error" in line.lower() and not any(g in line for g in generic)]
    return ((telling or lines or ["unknown error"])[-1])[:200]


def measure_bgt(config: Config, work: Path) -> list[dict]:
    """Derive (and, where possible, simulate) the half car and a chain in BondGraphTools."""
    deadline = time.monotonic() + config.bgt_budget_s
    rows = []
    models_ = [("half_car", models.half_car_spec()), (f"chain{BGT_CHAIN}", models.chain_spec(BGT_CHAIN))]
    if not config.bgt:
        return [{"label": models.spec_label(spec), "skipped": "skipped: --no-bgt"} for _, spec in models_]
    python, note, install_s = bgt_environment(deadline)
    if python is None:
        return [{"label": models.spec_label(spec), "skipped": note} for _, spec in models_]
    simulate_note = bgt_simulation_support(python, deadline)
    for name, spec in models_:
        label = models.spec_label(spec)
        row = {"label": label, "install": note}
        remaining = deadline - time.monotonic()
        if remaining < 10:
            row["skipped"] = f"skipped: the BondGraphTools budget ({config.bgt_budget_s:.0f} s) is spent"
        else:
            log(f"BondGraphTools: derive {label} (timeout {remaining:.0f} s) …")
            try:
                row["bgt"], row["bgt"]["wall_s"] = run_python(str(python), [str(HERE / "bgt_models.py"), name],
                                                              timeout=remaining)
                if simulate_note:
                    row["bgt"]["simulate"] = f"skipped: {simulate_note}"
            except TaskError as error:
                row["skipped"] = f"skipped: BondGraphTools {error}"
        if spec["kind"] == "chain":  # powerbond on the same chain, for the comparison
            row["powerbond"] = attempt(f"powerbond {label}", run_task, "derive_compile", {"spec": spec},
                                       cache_dir=Path(tempfile.mkdtemp(prefix="cache-", dir=work)))
        rows.append(row)
        log(f"BondGraphTools {label}: {row.get('bgt', {}).get('derive_s', row.get('skipped'))}")
    return rows


# -- rendering -------------------------------------------------------------------------------------------

def md_table(headers: list[str], rows: list[list[str]]) -> str:
    """A Markdown table with aligned columns."""
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) if rows else len(str(h)) for i, h in enumerate(headers)]
    def line(cells):
        return "| " + " | ".join(str(c).ljust(w) for c, w in zip(cells, widths)) + " |"
    return "\n".join([line(headers), "|" + "|".join("-" * (w + 2) for w in widths) + "|", *map(line, rows)])


def s(value, digits: int = 3) -> str:
    """Seconds, with enough digits for small numbers."""
    if value is None:
        return "–"
    if value >= 100:
        return f"{value:.0f}"
    if value >= 10:
        return f"{value:.1f}"
    if value >= 1:
        return f"{value:.2f}"
    return f"{value:.{digits}g}"


def mb(kb) -> str:
    return "–" if kb is None else f"{kb / 1024:.0f}"


def verdict(value, target) -> str:
    if value is None:
        return "?"
    return "yes" if value < target else "**no**"


def find(rows: list[dict], label: str) -> dict:
    return next((row for row in rows if row.get("label") == label), {})


def summary_rows(report: Report) -> list[list[str]]:
    cfg = report.config
    big = models.spec_label(models.chain_spec(cfg.largest))
    states = 2 * cfg.largest
    out = []
    imp = find(report.imports, "import powerbond")
    out.append(["`import powerbond` (fresh process, in-process time)", s(imp.get("best_s")), f"< {TARGET_IMPORT_S} s",
                verdict(imp.get("best_s"), TARGET_IMPORT_S), mb(imp.get("rss_kb"))])
    imp = find(report.imports, "import powerbond; powerbond.Model")
    out.append(["`import powerbond; powerbond.Model` (the lazy imports of first use)", s(imp.get("best_s")),
                f"< {TARGET_IMPORT_S} s", verdict(imp.get("best_s"), TARGET_IMPORT_S), mb(imp.get("rss_kb"))])
    comp = find(report.compiles, big)
    b, r = comp.get("build", {}), comp.get("reload", {})
    total = b["derive_s"] + b["compile_s"] if "derive_s" in b else None
    out.append([f"derive + compile, {states} states ({big})", s(total), f"< {TARGET_COMPILE_S:.0f} s",
                verdict(total, TARGET_COMPILE_S), f"{mb(b.get('rss_kb'))} (gcc {mb(b.get('gcc_rss_kb'))})"])
    out.append([f"cached reload, {states} states (fresh process: import + build + `compiled()`)", s(r.get("total_s")),
                f"< {TARGET_RELOAD_S} s", verdict(r.get("total_s"), TARGET_RELOAD_S), mb(r.get("rss_kb"))])
    for row in report.simulations:
        pb, hand = row.get("powerbond", {}), row.get("hand", {})
        value = (f"{s(pb['best_s'])} s vs hand C {s(hand['best_s'])} s = **{row['ratio']:.2f}×** "
                 f"(the states alone, as the hand C: {pb['states_best_s'] / hand['best_s']:.2f}×; "
                 f"compiled loop alone {pb['loop_best_s'] / hand['best_s']:.2f}×)"
                 if "ratio" in row else row.get("error", "?"))
        out.append([f"RK4 {cfg.t_end:g} s at dt = {cfg.dt:g} s, {row['label']}: powerbond / hand C", value,
                    f"< {TARGET_RATIO}×", verdict(row.get("ratio"), TARGET_RATIO),
                    f"{mb(pb.get('rss_kb'))} / {mb(hand.get('rss_kb'))}"])
    for row in report.bgt:
        if "bgt" in row:
            mine = find(report.compiles, row["label"]).get("build") or row.get("powerbond", {})
            value = f"{s(row['bgt']['derive_s'])} s (powerbond {s(mine.get('derive_s'))} s)"
            out.append([f"BondGraphTools derive, {row['label']} ({row['bgt']['n_states']} states)", value, "–", "–",
                        mb(row["bgt"].get("rss_kb"))])
        else:
            out.append([f"BondGraphTools, {row['label']}", row.get("skipped", "?"), "–", "–", "–"])
    sims = [row["bgt"]["simulate"] for row in report.bgt if isinstance(row.get("bgt", {}).get("simulate"), str)]
    if sims:
        out.append(["BondGraphTools simulate", sims[0], "–", "–", "–"])
    return out


def compile_rows(report: Report) -> list[list[str]]:
    rows = []
    for row in report.compiles:
        b, r = row.get("build", {}), row.get("reload", {})
        if "derive_s" not in b:
            rows.append([row["label"], "–", "–", "–", "–", "–", "–", "–", "–", row.get("error", b.get("error", "?")), "–", "–", "–"])
            continue
        total = b["derive_s"] + b["compile_s"]
        reload = (f"{s(r['total_s'])} ({s(r['import_s'])} + {s(r['build_s'])} + {s(r['compiled_s'])})"
                  if "total_s" in r else r.get("error", "?"))
        if r.get("sympy_loaded") or r.get("backend", "c") != "c":
            reload += f" (cache miss: backend {r.get('backend')}, sympy imported: {r.get('sympy_loaded')})"
        rows.append([row["label"], str(b["n_states"]), f"{b['c_lines']:,}", s(b["build_s"]), s(b["derive_s"]),
                     s(b["compile_s"]), s(b["compile_python_cpu_s"]), s(b["children_cpu_s"]), f"**{s(total)}**",
                     reload, s(r.get("wall_s")), f"{mb(b['rss_kb'])} / {mb(b.get('gcc_rss_kb'))}", mb(r.get("rss_kb"))])
    return rows


def simulation_rows(report: Report) -> list[list[str]]:
    rows = []
    for row in report.simulations:
        if "ratio" not in row:
            rows.append([row["label"], "–", "–", "–", "–", "–", "–", "–", "–", row.get("error", "?"), "–", "–"])
            continue
        pb, hand = row["powerbond"], row["hand"]
        rows.append([row["label"], str(pb["n_states"]), str(pb["n_outputs"]), f"{pb['rows']:,}",
                     f"{s(pb['best_s'])} ({s(pb['median_s'])}, {len(pb['times_s'])})",
                     f"{s(pb['loop_best_s'])} ({pb['loop_best_s'] / hand['best_s']:.2f}×)",
                     f"{s(pb['states_best_s'])} (**{pb['states_best_s'] / hand['best_s']:.2f}×**)",
                     f"{s(hand['best_s'])} ({s(hand['median_s'])}, {len(hand['times_s'])})", f"**{row['ratio']:.2f}×**",
                     f"{row['rel_diff_final']:.1e} / {row['rel_diff_trajectory']:.1e}",
                     f"{mb(pb['rss_kb'])} / {mb(hand['rss_kb'])}", f"{pb['output_mb']:.1f} / {hand['output_mb']:.1f}"])
    return rows


def bgt_rows(report: Report) -> list[list[str]]:
    rows = []
    for row in report.bgt:
        mine = find(report.compiles, row["label"]).get("build") or row.get("powerbond", {})
        if "bgt" not in row:
            rows.append([row["label"], "–", row.get("skipped", "?"), "–", "–", s(mine.get("derive_s")), "–"])
            continue
        g = row["bgt"]
        rows.append([row["label"], str(g["n_states"]), s(g["derive_s"]), s(g["import_s"]),
                     mb(g["rss_kb"]), s(mine.get("derive_s")), g.get("simulate", s(g.get("simulate_10s_s")))])
    return rows


def render(report: Report) -> str:
    """The tables (Markdown): the summary, then one section per kind of measurement."""
    cfg = report.config
    steps = int(round(cfg.t_end / cfg.dt))
    parts = ["## Summary", "",
             md_table(["measurement", "result", "target", "met", "peak RSS [MB]"], summary_rows(report)), ""]
    parts += ["## 1. Derive + compile, cached reload", "",
              "A chain of N mass–spring–damper cells (2 N states, `benchmarks/models.py`) and the half car, each "
              "against a fresh, empty cache directory. *derive*: `model.equations()` (sympy); *compile*: "
              "`model.compiled()` (C source generation + gcc + loading the library), of which *Python CPU* (the "
              "CPU time of the Python process: source generation, loading) and *gcc CPU* (the CPU time of the "
              "compiler processes); on a loaded machine *compile* (wall) exceeds their sum. *build*: constructing "
              "the graph and `Model(graph)` (which checks it), including the first import of powerbond's modules. *reload*: a fresh `python -c` that imports powerbond, "
              "builds the same model and calls `model.compiled()` on the warm cache, timed inside that process "
              "(import + build + `compiled()`, best of "
              f"{cfg.reload_repeats}); *reload wall*: the whole subprocess including interpreter start. Times in s.",
              "",
              md_table(["model", "states", "C lines", "build", "derive", "compile", "Python CPU", "gcc CPU", "derive + compile",
                        "reload (import + build + compiled)", "reload wall", "peak RSS python / gcc [MB]",
                        "peak RSS reload [MB]"], compile_rows(report)), ""]
    parts += [f"## 2. Simulation: RK4, {cfg.t_end:g} s at dt = {cfg.dt:g} s ({steps:,} steps), output every "
              f"{cfg.output_dt:g} s", "",
              f"`model.simulate({cfg.t_end:g}, method=\"rk4\", dt={cfg.dt:g}, output_dt={cfg.output_dt:g})` after a "
              f"warm-up call: best (median, number of runs) of at least {cfg.repeats} runs, more until "
              f"{cfg.min_time_s:g} s were spent. *integrate_fixed only*: the compiled loop alone "
              "(`CompiledSystem.integrate_fixed`, including the allocation of its output arrays, without "
              "`simulate`'s copies and bookkeeping) and its ratio to the hand C. *hand C*: the hand-written C RK4 "
              "of the same equations in `benchmarks/hand_rk4.c`, built in the same run with the same compiler and "
              "flags, called once through ctypes, storing the states at the same interval (its time includes "
              "allocating that array). powerbond also computes and stores every output (efforts, flows, powers) "
              "at each output time; *states only*: `model.simulate(..., outputs=[])`, the states alone, the hand "
              "C's work, and its ratio to the hand C. *max rel diff*: max |x_powerbond − x_hand| / max |x_hand| at the final time / "
              "over the whole stored trajectory.", "",
              md_table(["model", "states", "outputs", "rows", "powerbond simulate [s]", "integrate_fixed only [s]",
                        "states only [s]", "hand C [s]", "powerbond / hand C", "max rel diff final / trajectory",
                        "peak RSS powerbond / hand [MB]", "stored results powerbond / hand [MB]"],
                       simulation_rows(report)), ""]
    parts += ["## 3. BondGraphTools", "",
              "BondGraphTools 0.4 with sympy ≤ 1.12 in its own virtual environment (`benchmarks/.venv-bgt`, "
              "gitignored), the same models (`benchmarks/bgt_models.py`); *derive*: `model.constitutive_relations`. "
              + (f"Environment: {report.bgt[0].get('install', '')}." if report.bgt and report.bgt[0].get("install") else ""),
              "",
              md_table(["model", "states", "BondGraphTools derive [s]", "BondGraphTools import [s]",
                        "peak RSS [MB]", "powerbond derive [s]", "BondGraphTools simulate"], bgt_rows(report)), ""]
    parts += ["## 4. Import time", "",
              f"In a fresh interpreter, timed inside it (best and median of {cfg.import_repeats}); *wall*: the "
              f"whole subprocess (an empty `python -c pass` takes {s(report.imports[0]['python_start_s']) if report.imports else '?'} s).",
              "",
              md_table(["code", "best [s]", "median [s]", "wall [s]", "peak RSS [MB]"],
                       [[f"`{row['label']}`", s(row["best_s"]), s(row["median_s"]), s(row["wall_s"]), mb(row["rss_kb"])]
                        for row in report.imports]), ""]
    return "\n".join(parts)


def render_document(report: Report, tables: str) -> str:
    m, cfg = report.machine, report.config
    v = m["versions"]
    mode = " --quick" if cfg.quick else ""
    return "\n".join([
        "# Benchmarks", "",
        "Generated by `benchmarks/run_benchmarks.py`; reproduce with", "",
        "```sh",
        "python benchmarks/run_benchmarks.py            # full run (about 5 minutes on 2 cores)",
        "python benchmarks/run_benchmarks.py --quick    # chains up to N = 50, 10 s simulations",
        "python benchmarks/run_benchmarks.py --no-bgt   # skip BondGraphTools (it installs into benchmarks/.venv-bgt)",
        "```", "",
        f"This file: `python benchmarks/run_benchmarks.py{mode}{'' if cfg.bgt else ' --no-bgt'}`, "
        f"{m['date']}, {report.wall_s / 60:.1f} minutes.", "",
        f"- CPU: {m['cpu']}, {m['cores']} cores; memory {m['memory']}; {m['os']}",
        f"- Python: {m['python']}",
        f"- Compiler: {m['compiler']}; powerbond's flags `{m['cflags']}` (also used for the hand-written C)",
        f"- powerbond {v['powerbond']}, numpy {v['numpy']}, scipy {v['scipy']}, sympy {v['sympy']}, cffi {v['cffi']}",
        f"- Load average (1, 5, 15 min) at the start: {m['load_start']}, at the end: {m.get('load_end', '?')} "
        "(a shared machine: wall times are noisy; gcc CPU times are less so)", "",
        "Each measurement ran in its own fresh interpreter; *peak RSS* is that process's own peak resident set "
        "(`VmHWM`; `ru_maxrss` would include the parent's size, inherited over fork + exec), for compilation also "
        "gcc's (its largest process, from `/usr/bin/time -f %M`). Targets: 500 states derive + compile < 5 s, cached "
        "reload < 0.2 s, simulation within 1.5× of hand-written C, `import powerbond` < 0.5 s.", "",
        "What tables and events cost per step is measured by `python benchmarks/switching.py`: "
        "[benchmarks-switching.md](benchmarks-switching.md).", "",
        tables,
    ])


# -- main ---------------------------------------------------------------------------------------------------

def parse_args(argv: list[str] | None) -> Config:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="chains up to N = 50, 10 s simulations")
    parser.add_argument("--no-bgt", action="store_true", help="skip the BondGraphTools comparison")
    parser.add_argument("--no-docs", action="store_true", help="print the tables only; leave docs/benchmarks.md alone")
    args = parser.parse_args(argv)
    return Config(sizes=QUICK_SIZES if args.quick else FULL_SIZES, t_end=10.0 if args.quick else 100.0,
                  bgt=not args.no_bgt, docs=None if args.no_docs else REPO / "docs" / "benchmarks.md", quick=args.quick)


def run(config: Config) -> Report:
    t0 = time.perf_counter()
    report = Report(machine=machine_info(), config=config)
    log(f"machine: {report.machine['cpu']}, {report.machine['cores']} cores, load {report.machine['load_start']}")
    with tempfile.TemporaryDirectory(prefix="powerbond-bench-") as tmp:
        work = Path(tmp)
        report.imports = measure_imports(config)
        report.compiles = measure_compiles(config, work)
        report.simulations = measure_simulations(config, work, report.compiles)
        report.bgt = measure_bgt(config, work)
    report.machine["load_end"] = load_average()
    report.wall_s = time.perf_counter() - t0
    return report


def main(argv: list[str] | None = None) -> int:
    config = parse_args(argv)
    report = run(config)
    tables = render(report)
    print(tables)
    if config.docs is not None:
        config.docs.write_text(render_document(report, tables) + "\n", encoding="utf-8")
        log(f"wrote {config.docs.relative_to(REPO)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
