"""One benchmark measurement per process: ``python benchmarks/tasks.py TASK 'JSON ARGUMENTS'``.

Each task runs in a fresh interpreter so that its peak resident set is its own, and prints one
line ``BENCH-RESULT {json}`` (the task's numbers plus ``rss_kb``, the peak resident set of this
process (``VmHWM``), and ``children_cpu_s`` of the processes it waited for, i.e. gcc).
``run_benchmarks.py`` starts these and parses that line.

Tasks:

* ``derive_compile``: build a model, derive its equations (sympy), compile them (C) into the cache
  directory named by ``POWERBOND_CACHE_DIR`` (set by the caller to a fresh, empty directory);
* ``simulate``: powerbond's fixed-step RK4 (the cache must be warm), warm-up then at least
  ``repeats`` timed runs (more, up to 50, until ``min_time_s`` is spent); saves the sampled
  states in the hand-written reference's order;
* ``hand``: the hand-written C RK4 of ``hand_rk4.c``, built with powerbond's compiler and flags.
"""

from __future__ import annotations

import ctypes
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

import models  # noqa: E402  (after the path set-up above)

MARKER = "BENCH-RESULT "


def derive_compile(spec: dict) -> dict:
    """Build, derive (``model.equations()``) and compile (``model.compiled()``) one model, timed.

    Where GNU time exists, the compiler runs under ``/usr/bin/time -f %M`` (through ``CC``) so that
    its own peak resident set is known (``gcc_rss_kb``, the largest of gcc and its cc1/as/ld).
    """
    gcc_rss_file = _wrap_compiler()
    t0 = time.perf_counter()
    model = models.load_model(spec)
    t1 = time.perf_counter()
    equations = model.equations()
    t2 = time.perf_counter()
    cpu_before = _cpu_self()
    system = model.compiled()
    t3 = time.perf_counter()
    cache = Path(os.environ["POWERBOND_CACHE_DIR"])
    c_files = list(cache.glob("*.c"))
    return {
        "build_s": t1 - t0,
        "derive_s": t2 - t1,
        "compile_s": t3 - t2,
        "compile_python_cpu_s": _cpu_self() - cpu_before,
        "backend": system.backend,
        "n_states": system.n_states,
        "n_outputs": system.n_outputs,
        "n_steps": len(equations.program.steps),
        "c_lines": sum(len(f.read_text().splitlines()) for f in c_files),
        "c_bytes": sum(f.stat().st_size for f in c_files),
        "sympy_loaded": "sympy" in sys.modules,
        "gcc_rss_kb": _read_gcc_rss(gcc_rss_file),
    }


def _wrap_compiler() -> Path | None:
    """Set ``CC`` to ``/usr/bin/time -o FILE -f %M <compiler>``; returns FILE (``None`` without GNU time)."""
    import shlex
    import tempfile

    from powerbond.codegen.compile import find_compiler

    cc = find_compiler()
    if cc is None or not Path("/usr/bin/time").exists():
        return None
    fd, name = tempfile.mkstemp(prefix="gcc-rss-", suffix=".txt")
    os.close(fd)
    os.environ["CC"] = shlex.join(["/usr/bin/time", "-a", "-o", name, "-f", "%M", *cc])
    return Path(name)


def _read_gcc_rss(path: Path | None) -> int | None:
    if path is None:
        return None
    try:
        values = [int(line) for line in path.read_text().split() if line.isdigit()]
        return max(values) if values else None
    finally:
        path.unlink(missing_ok=True)


def peak_rss_kb() -> int:
    """This process's own peak resident set [KiB]: ``VmHWM`` (``ru_maxrss`` is inherited over fork + exec
    on Linux, so a child of a large parent would report at least the parent's size)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def repeat(run, repeats: int, min_time_s: float, max_runs: int = 50) -> tuple[list[float], object]:
    """Warm-up call, then at least ``repeats`` timed calls and more until ``min_time_s`` is spent
    (at most ``max_runs``); returns the times and the last result."""
    result = run()
    times: list[float] = []
    while len(times) < repeats or (sum(times) < min_time_s and len(times) < max_runs):
        t0 = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - t0)
    return times, result


def simulate(spec: dict, t_end: float, dt: float, output_dt: float, repeats: int, min_time_s: float, save: str) -> dict:
    """Time ``model.simulate(t_end, method="rk4", dt=dt, output_dt=output_dt)`` (see :func:`repeat`).

    Also times ``CompiledSystem.integrate_fixed`` alone on the same stops (the C loop plus the
    allocation of its output arrays, without ``simulate``'s copies and bookkeeping), and
    ``model.simulate(..., outputs=[])``: the states alone, the work the hand-written C does.
    """
    import numpy as np

    from powerbond.simulation.integrate import output_times

    model = models.load_model(spec)
    t0 = time.perf_counter()
    system = model.compiled()
    load_s = time.perf_counter() - t0
    if "sympy" in sys.modules:
        raise RuntimeError("the cache was cold: model.compiled() derived the equations")

    def run():
        return model.simulate(t_end, method="rk4", dt=dt, output_dt=output_dt)

    times, result = repeat(run, repeats, min_time_s)
    states_times, states_only = repeat(lambda: model.simulate(t_end, method="rk4", dt=dt, output_dt=output_dt,
                                                              outputs=[]), repeats, min_time_s)
    if not np.array_equal(states_only.states, result.states):
        raise RuntimeError("the run that kept no outputs stepped other states")
    order = [system.state_names.index(name) for name in reference_state_order(spec)]
    np.save(save, np.asarray(result.states)[:, order])

    values = model.parameter_values()
    p = np.array([values[name] for name in system.parameter_names], dtype=float)
    x0 = model.initial_state(system.state_names, values)
    sample = output_times(0.0, t_end, output_dt)
    bps = system.breakpoints(p)
    stops = np.union1d(sample, bps[(bps > 0) & (bps < t_end)])
    flags = np.isin(stops, sample)
    loop_times, _ = repeat(lambda: system.integrate_fixed("rk4", stops, flags, x0, p, dt), repeats, min_time_s)
    return {"times_s": times, "best_s": min(times), "median_s": statistics.median(times),
            "loop_best_s": min(loop_times), "states_best_s": min(states_times), "load_s": load_s, "rows": int(result.t.shape[0]),
            "n_states": system.n_states, "n_outputs": system.n_outputs,
            "output_mb": (result.states.nbytes + result.outputs.nbytes) / 2**20,
            "sympy_loaded": "sympy" in sys.modules}


def hand(spec: dict, params: list[float], t_end: float, dt: float, output_dt: float, repeats: int,
         min_time_s: float, build_dir: str, save: str) -> dict:
    """Build ``hand_rk4.c`` with powerbond's compiler and flags, then time it like :func:`simulate`."""
    import numpy as np

    t0 = time.perf_counter()
    library = build_hand_library(Path(build_dir))
    build_s = time.perf_counter() - t0
    lib = ctypes.CDLL(str(library))
    doubles = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    n_steps = int(round(t_end / dt))
    every = int(round(output_dt / dt))
    if every < 1 or n_steps % every:
        raise ValueError(f"t_end/dt = {n_steps} steps is not a multiple of output_dt/dt = {every}")
    par = np.array(params, dtype=float)
    if spec["kind"] == "chain":
        n_cells = spec["n"]
        nx = 2 * n_cells
        fn = lib.chain_rk4
        fn.argtypes = [ctypes.c_int, doubles, ctypes.c_long, ctypes.c_double, ctypes.c_long, doubles, doubles]
        lead = (n_cells,)
    else:
        nx = len(models.HALF_CAR_STATES)
        fn = lib.half_car_rk4
        fn.argtypes = [doubles, ctypes.c_long, ctypes.c_double, ctypes.c_long, doubles, doubles]
        lead = ()
    fn.restype = ctypes.c_int

    def run():
        x = np.zeros(nx)
        out = np.empty((n_steps // every + 1, nx))
        status = fn(*lead, par, n_steps, dt, every, x, out)
        if status:
            raise RuntimeError(f"the hand-written reference failed with status {status}")
        return out

    times, out = repeat(run, repeats, min_time_s)
    np.save(save, out)
    return {"times_s": times, "best_s": min(times), "median_s": statistics.median(times), "build_s": build_s, "rows": int(out.shape[0]),
            "n_states": nx, "output_mb": out.nbytes / 2**20}


def build_hand_library(build_dir: Path) -> Path:
    """``hand_rk4.c`` compiled into ``build_dir`` with powerbond's compiler, CFLAGS and LIBS."""
    from powerbond.codegen.compile import CFLAGS, LIBS, find_compiler

    cc = find_compiler()
    if cc is None:
        raise RuntimeError("no C compiler (cc or gcc) found")
    build_dir.mkdir(parents=True, exist_ok=True)
    target = build_dir / "hand_rk4.so"
    cmd = [*cc, *CFLAGS, "-o", str(target), str(HERE / "hand_rk4.c"), *LIBS]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if proc.returncode:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr[-2000:]}")
    return target


def reference_state_order(spec: dict) -> list[str]:
    """The hand-written reference's state order, as powerbond state names."""
    if spec["kind"] == "chain":
        return models.chain_state_order(spec["n"])
    return list(models.HALF_CAR_STATES)


def _cpu_self() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def _usage() -> dict:
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return {"rss_kb": peak_rss_kb(), "cpu_s": own.ru_utime + own.ru_stime,
            "children_rss_kb": kids.ru_maxrss, "children_cpu_s": kids.ru_utime + kids.ru_stime}


TASKS = {"derive_compile": derive_compile, "simulate": simulate, "hand": hand}


def main(argv: list[str]) -> int:
    name, arguments = argv[0], json.loads(argv[1]) if len(argv) > 1 else {}
    result = TASKS[name](**arguments)
    result.update(_usage())
    print(MARKER + json.dumps(result), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
