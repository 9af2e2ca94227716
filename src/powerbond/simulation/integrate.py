"""Integrating a :class:`~powerbond.codegen.CompiledSystem`: dx/dt = f(t, x, p) from ``t0`` to ``t_end``.

Output times are ``t0, t0 + output_dt, …, t_end`` (``t_end`` included exactly). Breakpoints
``b(p)`` strictly inside ``(t0, t_end)`` (duplicates merged) split the run into segments; in a
segment ``[a, b]`` the right-hand side sees time clamped into ``[nextafter(a, +inf),
nextafter(b, -inf)]``, so a condition such as ``t <= T`` switches exactly at a breakpoint ``T``.

Methods (case-insensitive):

* ``"rk4"``, ``"euler-si"``, ``"ros2"``, ``"mixed"``: fixed step ``dt`` [s] (required); the whole loop runs in the backend
  (``CompiledSystem.integrate_fixed``) over the output times merged with the breakpoints;
* ``"RK45"``, ``"DOP853"``, ``"Radau"``, ``"BDF"``, ``"LSODA"``: scipy's variable-step solvers with
  ``rtol``/``atol`` (and ``dt``, when given, as the largest step); the implicit ones get the compiled jacobian. They are driven step by step
  (the solver classes behind ``scipy.integrate.solve_ivp``, with the same dense-output evaluation
  at the output times), restarted at every breakpoint, so a failure keeps every row computed so far.

Bad settings are bad input (:class:`~powerbond.errors.ModelError`, :func:`run_problems`): every
time [s] and tolerance must be a positive finite number, a step ``dt`` must advance time (``t +
dt != t`` over the whole run) and take at most :data:`MAX_STEPS` steps, and the output grid have
at most :data:`MAX_OUTPUT_ROWS` rows.

A run-time failure (the state becomes non-finite or |x| >= 1e150, a Newton block fails, the solver
gives up) never raises: it returns ``success=False`` with the rows so far, ``fail_time`` and
``fail_state`` (the last good time and state).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from powerbond.codegen.compiled import INITIAL, CompiledSystem
from powerbond.equations.program import AFTER_EVENT, FROM_ZERO, SETTLED, SLIP_ZERO
from powerbond.errors import ModelError, Problem, SimulationError

FIXED = ("rk4", "euler-si", "ros2", "mixed")
SCIPY = {"rk45": "RK45", "dop853": "DOP853", "radau": "Radau", "bdf": "BDF", "lsoda": "LSODA"}
IMPLICIT = ("Radau", "BDF", "LSODA")
METHODS = FIXED + tuple(SCIPY.values())
STATE_LIMIT = 1e150
#: Events firing at one instant this many times in a row are chattering (as PB_ZENO_LIMIT in runtime.c).
ZENO_LIMIT = 100
#: Steps in a row that do not advance time before a variable-step solver is said to have stalled.
STANDING_LIMIT = 100
#: Events closer than this (relative) time do not advance time (PB_EVENT_STALL in runtime.c).
EVENT_STALL = 2e-13
#: The most output rows a run may have ((t_end - t0) / output_dt + 1): 10 million rows of a few
#: dozen columns are gigabytes.
MAX_OUTPUT_ROWS = 10_000_000
#: The most steps ``dt`` may ask for ((t_end - t0) / dt; the largest step of a variable-step
#: method): beyond it a run takes hours.
MAX_STEPS = 10_000_000_000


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
    #: The events that fired, as (time, name), and how many fired in all (a fixed-step run keeps
    #: the first CompiledSystem LOG_CAPACITY).
    events: tuple[tuple[float, str], ...] = ()
    n_events: int = 0


def output_times(t0: float, t_end: float, output_dt: float) -> np.ndarray:
    """``t0, t0 + output_dt, …`` up to ``t_end``, which is always the last entry (exactly)."""
    n = int(math.floor((t_end - t0) / output_dt * (1 + 1e-12) + 1e-9))
    times = t0 + output_dt * np.arange(n + 1)
    times = times[times < t_end - 1e-9 * output_dt]
    return np.append(times, t_end)


def run_problems(*, t0: float = 0.0, t_end, dt=None, output_dt, rtol=1e-6, atol=1e-9,
                 where: dict[str, tuple[str, int | None]] | None = None) -> list[Problem]:
    """What is wrong with a run's settings: ``t0``, ``t_end``, ``dt`` and ``output_dt`` [s],
    ``rtol`` and ``atol`` (``dt`` may be None). Each must be a (positive) finite number, ``t0 <
    t_end``, ``dt`` must advance time at the run's largest |t| and ask for at most MAX_STEPS steps,
    ``output_dt`` give at most MAX_OUTPUT_ROWS rows. ``where`` names a setting in the messages as
    ``(culprit, line)`` (default: its keyword, no line)."""
    where = where or {}
    problems: list[Problem] = []

    def problem(name: str, message: str) -> None:
        culprit, line = where.get(name, (name, None))
        problems.append(Problem(message, culprit, line))

    numbers = {}
    for name, value, positive in (("t0", t0, False), ("t_end", t_end, True), ("dt", dt, True),
                                  ("output_dt", output_dt, True), ("rtol", rtol, True), ("atol", atol, True)):
        if value is None and name == "dt":
            continue
        try:
            number = float(value)
        except (TypeError, ValueError, OverflowError):
            problem(name, f"must be a {'positive ' if positive else ''}number, not {value!r}")
            continue
        if not math.isfinite(number) or (positive and number <= 0):
            problem(name, f"must be a {'positive ' if positive else ''}finite number, not {number!r}")
            continue
        numbers[name] = number
    if problems:
        return problems
    start, end = numbers["t0"], numbers["t_end"]
    if end <= start:
        problem("t_end", f"must be after t0 = {start!r} s, not {end!r} s")
        return problems
    span, largest = end - start, max(abs(start), abs(end))
    step = numbers.get("dt")
    if step is not None and largest + step == largest:
        problem("dt", f"a step of {step!r} s does not advance time at t = {largest:g} s (t + dt == t): "
                      "use a larger step")
    elif step is not None and span / step > MAX_STEPS:
        problem("dt", f"a step of {step!r} s over {span:g} s is {span / step:.3g} steps, more than the limit "
                      f"of {MAX_STEPS:.0e}: use a larger step")
    rows = span / numbers["output_dt"] + 1
    if rows > MAX_OUTPUT_ROWS:
        problem("output_dt", f"an output interval of {numbers['output_dt']!r} s over {span:g} s is {rows:.3g} "
                             f"rows, more than the limit of {MAX_OUTPUT_ROWS:,}: use a larger output interval")
    return problems


def integrate(system: CompiledSystem, *, x0, params, t0: float = 0.0, t_end: float, method: str,
              dt: float | None = None, output_dt: float, rtol: float = 1e-6, atol: float = 1e-9,
              keep=None, progress=None) -> RawRun:
    """Integrate ``system`` from ``x0`` at ``t0`` to ``t_end`` [s]; see the module docstring.
    The rows hold the outputs whose indices ``keep`` lists (default all; a fixed-step run computes
    none for an empty ``keep``). ``progress(share done)`` is called now and then during a
    fixed-step run (``integrate_fixed``)."""
    key = str(method).lower()
    if key not in FIXED and key not in SCIPY:
        raise ValueError(f"unknown integration method {method!r}; choose one of {', '.join(METHODS)}")
    if key in FIXED and dt is None:
        raise ValueError(f"method {key!r} needs a fixed step dt")
    problems = run_problems(t0=t0, t_end=t_end, dt=dt, output_dt=output_dt, rtol=rtol, atol=atol)
    if problems:
        raise ModelError(problems)
    t0, t_end = float(t0), float(t_end)
    x0 = np.asarray(x0, dtype=float).reshape(-1)
    p = np.asarray(params, dtype=float).reshape(-1)
    if x0.shape[0] != system.n_states or p.shape[0] < system.n_parameters:
        raise ValueError(f"x0 has {x0.shape[0]} entries and params {p.shape[0]}; the system expects "
                         f"{system.n_states} states and at least {system.n_parameters} parameters")
    times = output_times(t0, t_end, float(output_dt))
    try:
        bps = system.breakpoints(p)
    except SimulationError:
        bps = np.empty(0)
    bps = np.unique(bps[np.isfinite(bps) & (bps > t0) & (bps < t_end)])
    if key in FIXED:
        return _fixed(system, key, times, bps, x0, p, float(dt), keep, progress)
    max_step = float(dt) if dt is not None else math.inf
    run = _scipy(system, SCIPY[key], times, bps, x0, p, rtol=rtol, atol=atol, max_step=max_step)
    if keep is not None:
        run.y = run.y[:, np.asarray(keep, dtype=int)]
    return run


def _fixed(system, method, times, bps, x0, p, dt, keep, progress=None) -> RawRun:
    stops = np.union1d(times, bps)
    flags = np.isin(stops, times).astype(np.int32) | 2 * np.isin(stops, bps).astype(np.int32)
    run = system.integrate_fixed(method, stops, flags, x0, p, dt, keep=keep, progress=progress)
    k = run.n_written
    log = tuple((float(t), system.event_names[i]) for t, i in zip(run.event_times, run.event_indices))
    return RawRun(t=times[:k], x=run.out_x[:k], y=run.out_y[:k], success=run.status == 0,
                  message=run.message, fail_time=run.fail_time, fail_state=run.fail_state, method=method,
                  events=log, n_events=run.n_events)


class _Rows:
    """The output rows of a variable-step run, each with its outputs at the discrete values of its time."""

    def __init__(self, system, p):
        self.system, self.p = system, p
        self.t: list[float] = []
        self.x: list[np.ndarray] = []
        self.y: list[np.ndarray] = []
        self.events: list[tuple[float, str]] = []

    def add(self, t: float, x: np.ndarray) -> None:
        self.y.append(self.system.outputs(t, x, self.p))  # raises SimulationError for a failed block
        self.t.append(float(t))
        self.x.append(np.array(x, dtype=float))


def _scipy(system, method, times, bps, x0, p, *, rtol, atol, max_step) -> RawRun:
    p = p.copy()
    rows = _Rows(system, p)
    edges = np.concatenate([[times[0]], bps, [times[-1]]])
    x = x0.copy()
    failure = None
    try:
        if not _finite(x):
            raise SimulationError("the initial state is not finite", time=float(times[0]))
        _start_events(system, float(times[0]), x, p, rows.events)
        rows.add(times[0], x)
    except SimulationError as exc:
        failure = (float(times[0]), str(exc))
    for a, b in zip(edges[:-1], edges[1:]):
        if failure:
            break
        seg = times[(times > a) & (times <= b)]
        x, t_last, failure = _segment(system, method, float(a), float(b), seg, x, p, rtol, atol, max_step, rows)
    x_arr = np.array(rows.x).reshape(len(rows.x), system.n_states)
    y_arr = np.array(rows.y).reshape(len(rows.y), system.n_outputs)
    common = dict(t=np.array(rows.t, dtype=float), x=x_arr, y=y_arr, method=method, events=tuple(rows.events),
                  n_events=len(rows.events))
    if failure:
        return RawRun(success=False, message=failure[1], fail_time=failure[0], fail_state=x.copy(), **common)
    return RawRun(success=True, message="ok", fail_time=None, fail_state=None, **common)


def _start_events(system, t0: float, x, p, log) -> None:
    for k, direction in enumerate(system.event_directions):
        if direction == INITIAL:
            system.apply_event(k, t0, x, p)
            log.append((t0, system.event_names[k]))


def _crossed(direction: int, before: float, after: float) -> bool:
    """The event rule of runtime.c: rising from < 0 to >= 0, falling from > 0 to <= 0, or either; a
    friction's lock and unlock rise from exactly zero too."""
    rising = (before < 0.0 <= after or (direction in (FROM_ZERO, SETTLED) and before <= 0.0 < after)
              or (direction == FROM_ZERO and before <= SLIP_ZERO < after))
    falling = before > 0.0 >= after
    if direction in (FROM_ZERO, SETTLED):
        return rising
    return rising if direction == 1 else falling if direction == -1 else (direction == 0 and (rising or falling))


def _armed(system, before, after) -> list[int]:
    """Events whose guard held before and whose condition crossed between ``before`` and ``after``."""
    (g0, guard0), (g1, _) = before, after
    return [k for k, d in enumerate(system.event_directions)
            if d != INITIAL and guard0[k] and _crossed(d, g0[k], g1[k])]


def _settle(system, t: float, x, p, log) -> None:
    """runtime.c's pb_settle: fire the unlocks and reverses left inconsistent after a firing."""
    for _ in range(len(system.event_names) + 1):
        g, guard = system.events(t, x, p)
        due = [k for k, d in enumerate(system.event_directions)
               if d in (SETTLED, AFTER_EVENT) and guard[k] and g[k] > 0.0]
        if not due:
            return
        system.apply_event(due[0], t, x, p)
        log.append((float(t), system.event_names[due[0]]))
    raise SimulationError("friction modes kept changing without time advancing", time=t)


def _locate(system, k, p, dense, lo, g_lo, hi, g_hi) -> float:
    """Event ``k``'s crossing in (lo, hi] on the dense output (Illinois); the far side of the bracket."""
    direction = system.event_directions[k]
    side = 0
    for _ in range(200):
        if hi - lo <= 1e-13 * max(1.0, abs(hi)):
            break
        tm = hi - g_hi * (hi - lo) / (g_hi - g_lo)
        if not lo < tm < hi:
            tm = 0.5 * (lo + hi)
        gm = system.events(tm, dense(tm), p)[0][k]
        if _crossed(direction, g_lo, gm):
            hi, g_hi = tm, gm
            g_lo = g_lo * 0.5 if side == -1 else g_lo
            side = -1
        else:
            lo, g_lo = tm, gm
            g_hi = g_hi * 0.5 if side == 1 else g_hi
            side = 1
    return hi


def _segment(system, method, a, b, seg_times, x, p, rtol, atol, max_step, rows: _Rows):
    """Integrate ``[a, b]`` adding output rows and handling events (the solver restarts after each);
    returns ``(last good x, its time, failure or None)``."""
    from scipy import integrate as spi  # here, not above: a fixed-step run never imports scipy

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
    has_events = bool(system.event_names)
    stalled, last_event = 0, -math.inf
    idx = 0
    t_old, x_old = a, x.copy()
    try:
        while True:
            solver = getattr(spi, method)(fun, t_old, x_old, b, **options)
            g_old = system.events(t_old, x_old, p) if has_events else None
            restarted, standing = False, 0
            while solver.status == "running":
                message = solver.step()
                if solver.status == "failed":
                    return x_old, t_old, (t_old, f"{method} failed: {message}")
                t_new, x_new = float(solver.t), np.array(solver.y, dtype=float)
                standing = standing + 1 if t_new <= t_old else 0
                if standing > STANDING_LIMIT:  # scipy's LSODA can report "running" with a zero step forever
                    return x_old, t_old, (t_old, f"{method} stopped advancing (its step size fell to zero): "
                                                 "the solution is probably blowing up")
                if not _finite(x_new):
                    return x_old, t_old, (t_old, "the state became non-finite (or |x| >= 1e150): the solution blew up")
                g_new = system.events(t_new, x_new, p) if has_events else None
                armed = _armed(system, g_old, g_new) if has_events else []
                # the interpolant only where it is used: an event to locate or an output time passed
                needed = armed or (idx < len(seg_times) and seg_times[idx] <= t_new)
                dense = solver.dense_output() if needed and t_new > t_old else (lambda _t, x=x_new: x)
                if armed:
                    t_hit = min(_locate(system, k, p, dense, t_old, g_old[0][k], t_new, g_new[0][k]) for k in armed)
                    x_hit = np.asarray(dense(t_hit), dtype=float) if t_hit < t_new else x_new
                    t_new, x_new = t_hit, x_hit
                while idx < len(seg_times) and seg_times[idx] <= t_new:
                    ti = float(seg_times[idx])
                    rows.add(ti, x_new if ti == t_new else np.asarray(dense(ti), dtype=float))
                    idx += 1
                t_old, x_old = t_new, x_new.copy()
                if armed:
                    g_hit = system.events(t_new, x_old, p)
                    fired = [k for k in _armed(system, g_old, g_hit) if g_hit[1][k]]
                    for k in fired:
                        system.apply_event(k, t_new, x_old, p)
                        rows.events.append((float(t_new), system.event_names[k]))
                    if fired:
                        _settle(system, t_new, x_old, p, rows.events)
                    advanced = t_new - last_event > EVENT_STALL * max(1.0, abs(t_new))
                    stalled = 0 if advanced else stalled + len(fired)
                    last_event = t_new if fired else last_event
                    if stalled > ZENO_LIMIT:
                        raise SimulationError("events kept firing without time advancing (chattering)", time=t_new)
                    restarted = True
                    break
                g_old = g_new
            if not restarted or t_old >= b:
                break
    except SimulationError as exc:
        return x_old, t_old, (t_old, str(exc))
    for ti in seg_times[idx:]:  # a solver that stops a rounding error short of b
        rows.add(float(ti), x_old)
    return x_old, b, None


def _finite(x) -> bool:
    return bool(np.all(np.abs(x) < STATE_LIMIT))
