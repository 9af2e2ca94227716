"""Integrating a :class:`~powerbond.codegen.CompiledSystem`: dx/dt = f(t, x, p) from ``t0`` to ``t_end``.

Output times are ``t0, t0 + output_dt, …, t_end`` (``t_end`` included exactly). Breakpoints
``b(p)`` strictly inside ``(t0, t_end)`` (duplicates merged) split the run into segments; in a
segment ``[a, b]`` the right-hand side sees time clamped into ``[nextafter(a, +inf),
nextafter(b, -inf)]``, so a condition such as ``t <= T`` switches exactly at a breakpoint ``T``.

Methods (case-insensitive):

* ``"rk4"``, ``"euler-si"``: fixed step ``dt`` [s] (required); the whole loop runs in the backend
  (``CompiledSystem.integrate_fixed``) over the output times merged with the breakpoints;
* ``"RK45"``, ``"DOP853"``, ``"Radau"``, ``"BDF"``, ``"LSODA"``: scipy's variable-step solvers with
  ``rtol``/``atol`` (and ``dt``, when given, as the largest step); the implicit ones get the compiled jacobian. They are driven step by step
  (the solver classes behind ``scipy.integrate.solve_ivp``, with the same dense-output evaluation
  at the output times), restarted at every breakpoint, so a failure keeps every row computed so far.

A run-time failure (the state becomes non-finite or |x| >= 1e150, a Newton block fails, the solver
gives up) never raises: it returns ``success=False`` with the rows so far, ``fail_time`` and
``fail_state`` (the last good time and state).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate as spi

from powerbond.codegen.compiled import CompiledSystem
from powerbond.errors import SimulationError

FIXED = ("rk4", "euler-si")
SCIPY = {"rk45": "RK45", "dop853": "DOP853", "radau": "Radau", "bdf": "BDF", "lsoda": "LSODA"}
IMPLICIT = ("Radau", "BDF", "LSODA")
METHODS = FIXED + tuple(SCIPY.values())
STATE_LIMIT = 1e150


@dataclass
class RawRun:
    """Sampled trajectory: ``t`` (k,), states ``x`` (k, n), outputs ``y`` (k, n_out)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    success: bool
    message: str
    fail_time: float | None
    fail_state: np.ndarray | None
    method: str


def output_times(t0: float, t_end: float, output_dt: float) -> np.ndarray:
    """``t0, t0 + output_dt, …`` up to ``t_end``, which is always the last entry (exactly)."""
    n = int(math.floor((t_end - t0) / output_dt * (1 + 1e-12) + 1e-9))
    times = t0 + output_dt * np.arange(n + 1)
    times = times[times < t_end - 1e-9 * output_dt]
    return np.append(times, t_end)


def integrate(system: CompiledSystem, *, x0, params, t0: float = 0.0, t_end: float, method: str,
              dt: float | None = None, output_dt: float, rtol: float = 1e-6, atol: float = 1e-9) -> RawRun:
    """Integrate ``system`` from ``x0`` at ``t0`` to ``t_end`` [s]; see the module docstring."""
    key = str(method).lower()
    if key not in FIXED and key not in SCIPY:
        raise ValueError(f"unknown integration method {method!r}; choose one of {', '.join(METHODS)}")
    t0, t_end = float(t0), float(t_end)
    if not (math.isfinite(t0) and math.isfinite(t_end) and t_end > t0):
        raise ValueError(f"need finite t0 < t_end, got t0={t0!r}, t_end={t_end!r}")
    if not (output_dt and output_dt > 0 and math.isfinite(output_dt)):
        raise ValueError(f"output_dt must be a positive number, got {output_dt!r}")
    x0 = np.asarray(x0, dtype=float).reshape(-1)
    p = np.asarray(params, dtype=float).reshape(-1)
    if x0.shape[0] != system.n_states or p.shape[0] != system.n_parameters:
        raise ValueError(f"x0 has {x0.shape[0]} entries and params {p.shape[0]}; the system expects "
                         f"{system.n_states} states and {system.n_parameters} parameters")
    times = output_times(t0, t_end, float(output_dt))
    try:
        bps = system.breakpoints(p)
    except SimulationError:
        bps = np.empty(0)
    bps = np.unique(bps[np.isfinite(bps) & (bps > t0) & (bps < t_end)])
    if key in FIXED:
        if dt is None or not (dt > 0 and math.isfinite(dt)):
            raise ValueError(f"method {key!r} needs a positive fixed step dt, got {dt!r}")
        return _fixed(system, key, times, bps, x0, p, float(dt))
    max_step = float(dt) if dt is not None and dt > 0 and math.isfinite(dt) else math.inf
    return _scipy(system, SCIPY[key], times, bps, x0, p, rtol=rtol, atol=atol, max_step=max_step)


def _fixed(system, method, times, bps, x0, p, dt) -> RawRun:
    stops = np.union1d(times, bps)
    is_output = np.isin(stops, times)
    run = system.integrate_fixed(method, stops, is_output, x0, p, dt)
    k = run.n_written
    return RawRun(t=times[:k], x=run.out_x[:k], y=run.out_y[:k], success=run.status == 0,
                  message=run.message, fail_time=run.fail_time, fail_state=run.fail_state, method=method)


def _scipy(system, method, times, bps, x0, p, *, rtol, atol, max_step) -> RawRun:
    edges = np.concatenate([[times[0]], bps, [times[-1]]])
    rows_t, rows_x = [times[0]], [x0.copy()]
    x = x0.copy()
    t_last = float(times[0])
    failure = None
    if not _finite(x):
        failure = (t_last, "the initial state is not finite")
        rows_t, rows_x = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        if failure:
            break
        seg = times[(times > a) & (times <= b)]
        x, t_last, failure = _segment(system, method, float(a), float(b), seg, x, p, rtol, atol, max_step,
                                      rows_t, rows_x)
    y = np.empty((len(rows_t), system.n_outputs))
    for i, (ti, xi) in enumerate(zip(rows_t, rows_x)):
        try:
            y[i] = system.outputs(ti, xi, p)
        except SimulationError as exc:
            y, rows_t, rows_x = y[:i], rows_t[:i], rows_x[:i]
            failure = failure or (float(ti), str(exc))
            break
    x_arr = np.array(rows_x).reshape(len(rows_x), system.n_states)
    if failure:
        return RawRun(t=np.array(rows_t, dtype=float), x=x_arr, y=y, success=False, message=failure[1],
                      fail_time=failure[0], fail_state=x.copy(), method=method)
    return RawRun(t=np.array(rows_t, dtype=float), x=x_arr, y=y, success=True, message="ok",
                  fail_time=None, fail_state=None, method=method)


def _segment(system, method, a, b, seg_times, x, p, rtol, atol, max_step, rows_t, rows_x):
    """Integrate ``[a, b]`` appending output rows; returns ``(last good x, its time, failure or None)``."""
    lo, hi = math.nextafter(a, math.inf), math.nextafter(b, -math.inf)
    if lo > hi:
        lo = hi = 0.5 * (a + b)

    def fun(t, y):
        return system.rhs(min(max(t, lo), hi), y, p)

    def jac(t, y):
        return system.jacobian(min(max(t, lo), hi), y, p)

    options = {"rtol": rtol, "atol": atol, "max_step": max_step}
    if method in IMPLICIT:
        options["jac"] = jac
    idx = 0
    try:
        solver = getattr(spi, method)(fun, a, x, b, **options)
    except SimulationError as exc:
        return x, a, (a, str(exc))
    t_old, x_old = a, x.copy()
    while solver.status == "running":
        try:
            message = solver.step()
        except SimulationError as exc:
            return x_old, t_old, (t_old, str(exc))
        if solver.status == "failed":
            return x_old, t_old, (t_old, f"{method} failed: {message}")
        t_new, x_new = float(solver.t), np.array(solver.y, dtype=float)
        if not _finite(x_new):
            return x_old, t_old, (t_old, "the state became non-finite (or |x| >= 1e150): the solution blew up")
        if idx < len(seg_times) and seg_times[idx] <= t_new:
            dense = solver.dense_output() if t_new > t_old else None
            while idx < len(seg_times) and seg_times[idx] <= t_new:
                ti = float(seg_times[idx])
                xi = x_new.copy() if (ti == t_new or dense is None) else np.asarray(dense(ti), dtype=float)
                rows_t.append(ti)
                rows_x.append(xi)
                idx += 1
        t_old, x_old = t_new, x_new
    for ti in seg_times[idx:]:  # a solver that stops a rounding error short of b
        rows_t.append(float(ti))
        rows_x.append(x_old.copy())
    return x_old, b, None


def _finite(x) -> bool:
    return bool(np.all(np.abs(x) < STATE_LIMIT))
