"""``CompiledSystem``: one interface over the C library and the generated-Python fallback.

The system computes, for time ``t`` [s], states ``x`` and parameters ``p`` (model SI units),
``f(t, x, p) = dx/dt``, the outputs ``y(t, x, p)``, the jacobian ``J = df/dx`` and the breakpoint
times ``b(p)``; ``integrate_fixed`` runs a whole fixed-step integration in the backend. Each
instance owns its work buffer (the implicit blocks' Newton warm starts), so use one instance per
thread. This module does not import sympy.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from powerbond.errors import SimulationError

#: Bumped whenever the generated ABI or the cache layout changes (stale cache entries are ignored).
FORMAT_VERSION = 7
#: What ``pb_dimensions`` (C) and ``DIMENSIONS`` (Python) report, in order: the metadata's counts.
DIMENSIONS = ("n_states", "n_quadratures", "n_outputs", "n_parameters", "n_work", "n_breakpoints", "n_events")
FIXED_METHODS = {"rk4": 0, "euler-si": 1, "ros2": 2, "mixed": 3}
ERR_NONFINITE, ERR_SINGULAR, ERR_NOMEM, ERR_METHOD, ERR_ZENO = -1, -2, -3, -4, -5
#: ``event_directions`` entry of an event applied once at the start.
INITIAL = 2
#: Event firings kept in a fixed-step run's log (later ones are counted, not kept).
LOG_CAPACITY = 100_000
#: ``pb_batch``'s reductions (``PB_RED_*`` in runtime.c), by name.
REDUCTIONS = {"final": 0, "min": 1, "max": 2, "max_abs": 3, "mean": 4, "rms": 5, "integral": 6}
#: The status of a batch's set that was not run (skipped, or the batch was stopped before it).
NOT_RUN = -100


@dataclass
class FixedStepRun:
    """Result of :meth:`CompiledSystem.integrate_fixed`: rows ``[:n_written]`` of ``out_x``/``out_y`` are valid.

    ``status`` 0 is success; otherwise ``fail_time`` is the time of ``fail_state``, the last finite state.
    """

    out_x: np.ndarray
    out_y: np.ndarray
    n_written: int
    status: int
    message: str
    fail_time: float | None
    fail_state: np.ndarray | None
    #: The events that fired: times and indices (at most LOG_CAPACITY), and how many fired in all.
    event_times: np.ndarray | None = None
    event_indices: np.ndarray | None = None
    n_events: int = 0
    #: The run-time parameter vector at the end (discrete variables as the events left them).
    final_parameters: np.ndarray | None = None


class CompiledSystem:
    """A compiled program; see the module docstring. Built by ``compile_program``/``load_cached``."""

    def __init__(self, meta: dict, impl):
        self._meta = dict(meta)
        self._impl = impl
        self.backend: str = meta["backend"]
        self.n_states: int = int(meta["n_states"])
        self.n_outputs: int = int(meta["n_outputs"])
        self.n_parameters: int = int(meta["n_parameters"])
        self.state_names: tuple[str, ...] = tuple(meta["state_names"])
        self.output_names: tuple[str, ...] = tuple(meta["output_names"])
        self.parameter_names: tuple[str, ...] = tuple(meta["parameter_names"])
        self.exact_jacobian: bool = bool(meta["exact_jacobian"])
        self.block_labels: tuple[str, ...] = tuple(meta["block_labels"])
        self.n_breakpoints: int = int(meta["n_breakpoints"])
        self.event_names: tuple[str, ...] = tuple(meta["event_names"])
        self.event_directions: tuple[int, ...] = tuple(int(d) for d in meta["event_directions"])
        self.discrete_names: tuple[str, ...] = tuple(meta["discrete_names"])
        #: The digest of the metadata the artefact was built with (``cache.description_digest``).
        self.description: str = impl.description()
        #: ``(element, kind, law, expression)`` of the constant laws, checked for each parameter vector
        self.law_checks: tuple[tuple[str, ...], ...] = tuple(tuple(c) for c in meta.get("law_checks", ()))
        self._checked_p: bytes | None = None  # the named parameters last checked
        self._parsed_laws = None
        self._work = np.zeros(max(int(meta["n_work"]), 1))

    def __repr__(self) -> str:
        return (f"CompiledSystem(backend={self.backend!r}, n_states={self.n_states}, "
                f"n_outputs={self.n_outputs}, n_parameters={self.n_parameters})")

    # -- helpers -----------------------------------------------------------------------------------
    def _vec(self, v, n: int, what: str) -> np.ndarray:
        a = np.ascontiguousarray(v, dtype=np.float64).reshape(-1)
        if a.shape[0] != n:
            raise ValueError(f"{what} has {a.shape[0]} entries, the system expects {n}")
        return a

    def _params(self, p) -> np.ndarray:
        """The run-time parameter vector: the named parameters, then the tables' data; the constant
        laws are checked on the first use of each vector (a ModelError names the element)."""
        a = np.ascontiguousarray(p, dtype=np.float64).reshape(-1)
        if a.shape[0] < self.n_parameters:
            raise ValueError(f"p has {a.shape[0]} entries, the system expects at least {self.n_parameters}")
        if self.law_checks:
            named = a[:self.n_parameters].tobytes()
            if named != self._checked_p:
                self.check_laws(a)
                self._checked_p = named
        return a

    def check_laws(self, p) -> None:
        """:class:`ModelError` when a constant law (an inertia, a ratio…) is not finite or out of its
        physical range with the parameter vector ``p`` (``powerbond.graph.elements.LAW_RANGES``)."""
        from powerbond.errors import ModelError, Problem
        from powerbond.expr import parse
        from powerbond.graph.elements import constant_law_problem, parse_kind

        values = dict(zip(self.parameter_names, np.asarray(p, dtype=float)[:self.n_parameters].tolist()))
        if self._parsed_laws is None:
            self._parsed_laws = [(element, parse_kind(kind), law, parse(text)) for element, kind, law, text in self.law_checks]
        problems = []
        for element, kind, law, expr in self._parsed_laws:
            message = constant_law_problem(kind, law, expr, values)
            if message:
                problems.append(Problem(message, f"element '{element}', {law}"))
        if problems:
            raise ModelError(problems)

    def reset_work(self) -> None:
        """Forget the Newton warm starts (back to zeros)."""
        self._work[:] = 0.0

    def status_message(self, status: int) -> str:
        """Human-readable meaning of a backend status code."""
        if status == 0:
            return "ok"
        if status > 0:
            label = self.block_labels[status - 1] if status - 1 < len(self.block_labels) else f"block {status - 1}"
            return f"Newton iteration did not converge in implicit block {label!r}"
        return {ERR_NONFINITE: "the state became non-finite (or |x| >= 1e150): the solution blew up",
                ERR_SINGULAR: "the matrix I - h J of the semi-implicit Euler step is singular",
                ERR_NOMEM: "out of memory",
                ERR_METHOD: "unknown integration method",
                ERR_ZENO: "events kept firing without time advancing (chattering)"}.get(status, f"failure code {status}")

    def _check(self, status: int, t: float) -> None:
        if status:
            raise SimulationError(self.status_message(status), time=float(t))

    # -- evaluation --------------------------------------------------------------------------------
    def rhs(self, t: float, x, p) -> np.ndarray:
        """``dx/dt = f(t, x, p)``; raises ``SimulationError`` if an implicit block fails."""
        dx = np.empty(self.n_states)
        x, p = self._vec(x, self.n_states, "x"), self._params(p)
        self._check(self._impl.rhs(float(t), x, p, dx, self._work), t)
        return dx

    def outputs(self, t: float, x, p) -> np.ndarray:
        """The output signals ``y(t, x, p)``."""
        y = np.empty(self.n_outputs)
        x, p = self._vec(x, self.n_states, "x"), self._params(p)
        self._check(self._impl.outputs(float(t), x, p, y, self._work), t)
        return y

    def jacobian(self, t: float, x, p) -> np.ndarray:
        """``J[i, j] = d f_i / d x_j`` (exact if ``exact_jacobian`` else central differences)."""
        J = np.empty(self.n_states * self.n_states)
        x, p = self._vec(x, self.n_states, "x"), self._params(p)
        self._check(self._impl.jacobian(float(t), x, p, J, self._work), t)
        return J.reshape(self.n_states, self.n_states)

    def breakpoints(self, p) -> np.ndarray:
        """The breakpoint times for parameters ``p``, sorted (duplicates kept)."""
        out = np.empty(max(self.n_breakpoints, 1))
        n = self._impl.breakpoints(self._params(p), out)
        return np.sort(out[:n])

    def events(self, t: float, x, p) -> tuple[np.ndarray, np.ndarray]:
        """Every event's condition and whether its guard holds, at ``(t, x)``."""
        n = len(self.event_names)
        g = np.empty(2 * max(n, 1))
        self._check(self._impl.events(float(t), self._vec(x, self.n_states, "x"), self._params(p), g, self._work), t)
        return g[:n], g[max(n, 1):max(n, 1) + n] != 0.0

    def apply_event(self, k: int, t: float, x: np.ndarray, p: np.ndarray) -> None:
        """Event ``k``'s assignments, in place on ``x`` and the discrete entries of ``p`` (float64 arrays)."""
        self._check(self._impl.event_apply(int(k), float(t), x, p, self._work), t)

    @property
    def can_step(self) -> bool:
        """Whether the backend runs host steps in C (``pb_stepper_step``, simulation/stepper.py)."""
        return getattr(self._impl, "has_stepper", lambda: False)()

    def stepper_calls(self, x: np.ndarray, p: np.ndarray, work: np.ndarray, g: np.ndarray, y: np.ndarray):
        """The C stepper bound to the caller's float64 buffers (states, the run-time parameter
        vector, the Newton warm starts, the event functions 2 max(n_events, 1), the outputs):
        ``(start(t0), step(method_code, ta, tb, dt), n_log)``; see ``pb_stepper_step`` in runtime.c."""
        if not self.can_step:
            raise NotImplementedError(f"the {self.backend} backend has no stepper: it needs the C backend")
        return self._impl.stepper_calls(x, p, work, g, y)

    @property
    def can_batch(self) -> bool:
        """Whether the backend runs whole batches (:meth:`integrate_batch`): the C library does."""
        return getattr(self._impl, "has_batch", lambda: False)()

    def integrate_batch(self, method: str, times, dt: float, heads, p_base, x0, variables: BatchVariables,
                        metric_var, metric_red, series_var, *, skip=None, threads: int = 1,
                        progress: Callable[[float], None] | None = None) -> BatchRun:
        """``len(heads)`` fixed-step runs in one call of the C library over ``threads`` threads.

        Set ``i`` starts from ``x0[i]`` with the parameter vector ``p_base`` whose first entries are
        ``heads[i]`` (the named parameters and discrete variables; the tables' data are shared), and
        runs over the output ``times`` merged with its own breakpoints, exactly as
        :meth:`integrate_fixed` would with ``stops = union(times, breakpoints(p))``. Metric ``m``
        reduces variable ``metric_var[m]`` by ``metric_red[m]`` (a :data:`REDUCTIONS` code) over every
        step; series ``s`` samples variable ``series_var[s]`` at the ``times``. Sets with
        ``skip[i]`` are not run (status NOT_RUN). The call runs in a thread (the C code releases
        the GIL); ``progress(share of sets done)`` is called about ten times a second; an exception
        in this thread (Ctrl-C) stops the batch before its next set and is raised again.
        """
        import threading

        if not self.can_batch:
            raise NotImplementedError(f"the {self.backend} backend runs no batches; loop over integrate_fixed")
        code = FIXED_METHODS.get(method.lower())
        if code is None:
            raise ValueError(f"unknown fixed-step method {method!r}; choose one of {', '.join(FIXED_METHODS)}")
        if not dt > 0 or not np.isfinite(dt):
            raise ValueError(f"dt must be a positive number, got {dt!r}")
        times = np.ascontiguousarray(times, dtype=np.float64).reshape(-1)
        if times.shape[0] < 1 or np.any(np.diff(times) <= 0):
            raise ValueError("times must be increasing")
        heads = np.ascontiguousarray(heads, dtype=np.float64)
        x0 = np.ascontiguousarray(x0, dtype=np.float64)
        p_base = np.ascontiguousarray(p_base, dtype=np.float64).reshape(-1)
        n_sets = heads.shape[0]
        if heads.ndim != 2 or heads.shape[1] > p_base.shape[0] or heads.shape[1] < self.n_parameters:
            raise ValueError(f"heads must be sets × (at least {self.n_parameters}, at most len(p_base)) values")
        if x0.shape != (n_sets, self.n_states):
            raise ValueError(f"x0 must be {n_sets} × {self.n_states}, not {x0.shape}")
        metric_var = np.ascontiguousarray(metric_var, dtype=np.int32).reshape(-1)
        metric_red = np.ascontiguousarray(metric_red, dtype=np.int32).reshape(-1)
        series_var = np.ascontiguousarray(series_var, dtype=np.int32).reshape(-1)
        n_val, n_var = self.n_states + self.n_outputs, variables.a.shape[0]
        if (np.any(variables.a < 0) or np.any(variables.a >= n_val) or np.any(variables.b >= n_val)
                or metric_var.shape != metric_red.shape or np.any(metric_var < 0) or np.any(metric_var >= variables.n_step)
                or np.any(series_var < 0) or np.any(series_var >= n_var)
                or np.any((metric_red < 0) | (metric_red >= len(REDUCTIONS)))):
            raise ValueError("a batch's variable, metric or series index is out of range")
        skip = np.zeros(n_sets, dtype=np.int32) if skip is None else np.ascontiguousarray(skip, dtype=np.int32).reshape(-1)
        if skip.shape != (n_sets,):
            raise ValueError("skip needs one entry per set")
        metrics = np.full((n_sets, metric_var.shape[0]), np.nan)
        series = np.full((n_sets, times.shape[0], series_var.shape[0]), np.nan)
        status = np.full(n_sets, NOT_RUN, dtype=np.int32)
        fail_t = np.full(n_sets, np.nan)
        n_events = np.zeros(n_sets, dtype=np.int32)
        control = np.zeros(2, dtype=np.int32)
        arguments = (code, times, float(dt), heads, p_base, x0, skip, variables, metric_var, metric_red, metrics,
                     series_var, series, status, fail_t, n_events, max(1, int(threads)), control)
        outcome: dict = {}

        def target():
            try:
                outcome["value"] = self._impl.batch(*arguments)
            except BaseException as error:  # handed to the caller's thread
                outcome["error"] = error

        worker = threading.Thread(target=target, daemon=True)
        worker.start()
        try:
            while worker.is_alive():
                worker.join(0.1)
                if progress is not None and worker.is_alive():
                    progress(float(control[1]) / n_sets)
        except BaseException:
            control[0] = 1  # the threads stop before their next set
            worker.join()
            raise
        if "error" in outcome:
            raise outcome["error"]
        if outcome["value"] != 0:
            raise MemoryError(self.status_message(outcome["value"]) + " (batch)")
        if progress is not None:
            progress(1.0)
        failed = status != 0
        metrics[failed] = np.nan
        return BatchRun(metrics=metrics, series=series, status=status, fail_time=fail_t, n_events=n_events)

    def integrate_fixed(self, method: str, stops, is_output, x0, p, dt: float, *, keep=None,
                        progress: Callable[[float], None] | None = None) -> FixedStepRun:
        """Fixed-step run over the sorted ``stops`` (``ceil(len/dt)`` equal steps between two stops).

        ``method``: ``"rk4"`` (classic Runge–Kutta), ``"euler-si"`` (x+ = x + h (I - hJ)^-1 f(x)) or
        ``"ros2"`` (the two-stage Rosenbrock method of Verwer et al.) or ``"mixed"`` (seed 002's Euler: the
        stiff states semi-implicit, the rest explicit); docs/conventions.md §8.
        ``is_output``'s bits at each stop: 1 a row there, 2 a breakpoint there (a ROS2 W is made anew
        after it; it serves the steps after a stop without). Rows hold the state and the outputs whose indices
        ``keep`` lists (default all; none computed for an empty ``keep``), ``out_y``'s columns in
        that order. Never raises for a run-time failure.
        With ``progress``, the run goes on in a thread and ``progress(share of rows written)`` is
        called about ten times a second from this one (rows not yet written hold NaN).
        """
        code = FIXED_METHODS.get(method.lower())
        if code is None:
            raise ValueError(f"unknown fixed-step method {method!r}; choose one of {', '.join(FIXED_METHODS)}")
        if not dt > 0 or not np.isfinite(dt):
            raise ValueError(f"dt must be a positive number, got {dt!r}")
        stops = np.ascontiguousarray(stops, dtype=np.float64).reshape(-1)
        flags = np.ascontiguousarray(is_output, dtype=np.int32).reshape(-1)
        if flags.shape != stops.shape:
            raise ValueError("stops and is_output must have the same length")
        if np.any(np.diff(stops) < 0):
            raise ValueError("stops must be sorted")
        n_rows = int(np.count_nonzero(flags & 1))
        x = self._vec(x0, self.n_states, "x0").copy()
        p = self._params(p).copy()
        if keep is not None:
            keep = np.ascontiguousarray(keep, dtype=np.int32).reshape(-1)
            if keep.size and (keep.min() < 0 or keep.max() >= self.n_outputs):
                raise ValueError(f"keep must index the {self.n_outputs} outputs")
        out_x = np.full((n_rows, self.n_states), np.nan)
        out_y = np.empty((n_rows, self.n_outputs if keep is None else keep.size))
        capacity = LOG_CAPACITY if self.event_names else 1
        log_t, log_k = np.empty(capacity), np.empty(capacity, dtype=np.int32)
        arguments = (code, stops, flags, float(dt), x, p, self._work, out_x, out_y, keep, log_t, log_k)
        if progress is None or n_rows == 0 or self.n_states == 0:
            status, n_written, fail_t, n_log = self._impl.integrate(*arguments)
        else:
            status, n_written, fail_t, n_log = _watched(lambda: self._impl.integrate(*arguments), out_x, progress)
        ok = status == 0
        kept = min(n_log, capacity)
        return FixedStepRun(out_x=out_x, out_y=out_y, n_written=int(n_written), status=int(status),
                            message="ok" if ok else self.status_message(status),
                            fail_time=None if ok else float(fail_t), fail_state=None if ok else x,
                            event_times=log_t[:kept].copy(), event_indices=log_k[:kept].astype(int),
                            n_events=int(n_log), final_parameters=p)


@dataclass
class BatchRun:
    """Result of :meth:`CompiledSystem.integrate_batch`, one row per set: ``metrics`` (sets ×
    metrics), ``series`` (sets × rows × series; NaN after a failure), ``status`` (0 ok, a backend
    code, or NOT_RUN), ``fail_time`` (the time of the last good state of a failed set) and ``n_events``."""

    metrics: np.ndarray
    series: np.ndarray
    status: np.ndarray
    fail_time: np.ndarray
    n_events: np.ndarray


class BatchVariables:
    """What a batch evaluates at every step: variable ``v`` is ``scale[v] * val[a[v]] * val[b[v]]``
    (``b[v] < 0``: no second factor) with ``val`` the states then the outputs; the first
    ``n_step`` variables are those the metrics read (evaluated after every step), the rest only at
    the output times (series)."""

    def __init__(self, a, b, scale, n_step: int):
        self.a = np.ascontiguousarray(a, dtype=np.int32).reshape(-1)
        self.b = np.ascontiguousarray(b, dtype=np.int32).reshape(-1)
        self.scale = np.ascontiguousarray(scale, dtype=np.float64).reshape(-1)
        self.n_step = int(n_step)
        if not (self.a.shape == self.b.shape == self.scale.shape) or not 0 <= self.n_step <= self.a.shape[0]:
            raise ValueError("a batch's variables need as many a, b and scale entries, n_step at most that many")


def _watched(run, out_x: np.ndarray, progress: Callable[[float], None]):
    """``run()`` in a thread (the C call releases the GIL); ``progress`` with the share of rows of
    ``out_x`` written (the first state no longer NaN) until it returns; its value."""
    import threading

    outcome: dict = {}

    def target():
        try:
            outcome["value"] = run()
        except BaseException as error:  # handed to the caller's thread
            outcome["error"] = error

    worker = threading.Thread(target=target, daemon=True)
    worker.start()
    column = out_x[:, 0]
    while worker.is_alive():
        worker.join(0.1)
        progress(float(np.searchsorted(np.isnan(column), True)) / len(column))
    if "error" in outcome:
        raise outcome["error"]
    progress(1.0)
    return outcome["value"]


def load_system(meta: dict, artifact: Path, *, source: str | None = None) -> CompiledSystem:
    """A :class:`CompiledSystem` from cache metadata and its artefact (library or generated Python,
    whose text ``source`` may be given); ``ValueError`` when the artefact's own dimensions are not
    those of the metadata."""
    if meta["backend"] == "c":
        from powerbond.codegen.clibrary import CLibrary

        impl = CLibrary(Path(artifact))
    else:
        from powerbond.codegen.pyruntime import PythonModule

        impl = PythonModule(Path(artifact).read_text(encoding="utf-8") if source is None else source, meta)
    counts = {**meta, "n_events": len(meta["event_names"])}
    wanted = tuple(int(counts[name]) for name in DIMENSIONS)
    found = tuple(impl.dimensions())
    if found != wanted:
        shown = ", ".join(f"{name} {a} (metadata {b})" for name, a, b in zip(DIMENSIONS, found, wanted) if a != b)
        raise ValueError(f"the artefact's dimensions differ from its metadata's: {shown or found}")
    return CompiledSystem(meta, impl)
