"""Many parameter sets in one call: ``Model.simulate_batch`` (docs/batch.md).

``simulate_batch(model, params, t_end=…, dt=…, metrics={"peak": "max_abs(spring_f.q)"})`` runs N
parameter sets (a DataFrame or a dict of equal-length arrays; each column a parameter, every other
parameter at its model value) through the compiled fixed-step loop of ``runtime.c`` in one C call
(``pb_batch``), the sets spread over POSIX threads with the GIL released. Each set takes exactly
the steps ``model.simulate(t_end, dt=dt, method=method, output_dt=output_dt, params=row)`` takes (the
output times merged with that set's own breakpoints, ``ceil(len/dt)`` equal steps between two
stops, the Newton warm starts at zero), so its numbers are that run's.

A metric is ``REDUCTION(VARIABLE)``, parsed by the expression language's own parser (never
evaluated): VARIABLE any column a :class:`~powerbond.simulation.result.Result` of the model would
have but ``t`` (a state, a signal, ``NAME.e``/``.f``/``.power``, ``bondN.e``/``.f``/``.power``), REDUCTION
one of :data:`REDUCTIONS`, folded in after every integration step (and at the start):

* ``final``: the value at ``t_end``; ``min``, ``max``, ``max_abs``: over every step's end;
* ``integral``: the trapezoidal rule over the steps; ``mean``: the integral over the run's length;
  ``rms``: the square root of the trapezoidal integral of the square over the run's length.

``series=[VARIABLE, …]`` keeps the trajectories at the output times (``output_dt``): one column per
variable whose cells are 1-D arrays (a row's trajectory), the times in ``frame.attrs["series_t"]``
(``np.stack(frame[name])`` is the sets × times matrix).

The frame has one row per set in the input's order (a DataFrame's index kept): the parameter
columns, the metrics, the series, ``status`` (:data:`STATUS`: ``ok``, or what went wrong with
that set alone: ``invalid`` values, ``blew-up``…) and ``message``. Bad input (an unknown parameter
or variable, an unknown reduction, ragged or non-numeric columns, no sets, a variable-step
method, bad settings) is a :class:`~powerbond.errors.ModelError` naming it, raised before anything
runs. Without the C backend the sets run one by one through ``integrate_fixed`` (same steps,
same numbers, slowly).
"""

from __future__ import annotations

import math
import os

import numpy as np

from powerbond.codegen.compiled import (ERR_METHOD, ERR_NOMEM, ERR_NONFINITE, ERR_SINGULAR, ERR_ZENO, NOT_RUN,
                                        REDUCTIONS as REDUCTION_CODES, BatchRun, BatchVariables)
from powerbond.errors import ModelError, Problem, SimulationError
from powerbond.expr import ExpressionError, Name, evaluate
from powerbond.graph.elements import LAW_RANGES, constant_law_problem, usable_tables

from .activity import ENERGY_PREFIX, PREFIX as ACTIVITY_PREFIX
from .batch_variables import REDUCTIONS, batch_variables, metric_texts, series_names
from .integrate import FIXED, output_times
#: The ``status`` column's values: ``ok``, ``invalid`` (the set's values: a law out of range, a
#: value that is not finite or cannot be evaluated; the set is not run), and the run-time failures.
STATUS = ("ok", "invalid", "blew-up", "newton-failed", "singular", "chattering", "out-of-memory", "not-run")
#: Columns every frame has, so no metric or series may take their names.
RESERVED = ("status", "message")
#: The most threads a batch starts (pb_batch's PB_BATCH_MAX_THREADS).
MAX_THREADS = 256


def default_threads() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def simulate_batch(model, params, *, t_end: float | None = None, dt: float | None = None, method: str | None = "rk4",
                   output_dt: float | None = None, inputs=None, tables=None, metrics: dict[str, str] | None = None,
                   series=None, threads: int | None = None, backend: str = "auto", progress=None):
    """See the module docstring; ``model`` is a :class:`~powerbond.simulation.model.Model`. ``t_end``,
    ``dt`` and ``output_dt`` default as in :meth:`Model.simulate` (the model file's settings, then
    10 s, output_dt = t_end/1000, dt = output_dt/10); ``method`` is ``"rk4"`` or ``"euler-si"``;
    ``inputs`` and ``tables`` replace the data of the model's inputs and tables for every set;
    ``threads`` defaults to the cores available; ``progress(share of sets done)`` is called about
    ten times a second."""
    import pandas as pd

    problems: list[Problem] = []
    names, columns, n_sets, index = _parameter_table(model, params, problems)
    chosen = None
    try:
        chosen = model.run_settings(t_end, dt=dt, method=method, output_dt=output_dt)
    except ModelError as error:
        problems += error.problems
    if chosen is not None and chosen.method.lower() not in FIXED:
        problems.append(Problem(f"a batch runs the compiled fixed-step loop: {chosen.method!r} is not one of "
                                f"{', '.join(FIXED)}", "method"))
    n_threads = _threads(threads, problems)
    parsed = metric_texts(metrics, problems)
    wanted_series = series_names(series, problems)
    system = None
    try:
        system = model.compiled(backend=backend)
    except ModelError as error:
        problems += error.problems
    variables = metric_plan = None
    if system is not None:
        variables, metric_plan, series_plan = batch_variables(model, system, parsed, wanted_series, problems)
    taken = set(names)
    for label in [*(label for label, _, _ in parsed), *wanted_series]:
        if label in taken or label in RESERVED:
            problems.append(Problem("is taken by a parameter column, another metric or series, or the frame's own "
                                    f"columns ({', '.join(RESERVED)}): name it otherwise", f"column '{label}'"))
        taken.add(label)
    if problems:
        raise ModelError(problems)

    times = output_times(0.0, chosen.t_end, chosen.output_dt)
    prepared = _Prepared(model, system, names, columns, n_sets, inputs, tables)
    metric_var = [var for var, _ in metric_plan]
    metric_red = [REDUCTION_CODES[reduction] for _, reduction in metric_plan]
    method_key = chosen.method.lower()
    if system.can_batch:
        run = system.integrate_batch(method_key, times, chosen.dt, prepared.heads, prepared.p_base, prepared.x0,
                                     variables, metric_var, metric_red, series_plan, skip=prepared.invalid,
                                     threads=min(n_threads, n_sets), progress=progress)
    else:
        run = _one_by_one(system, method_key, times, chosen.dt, prepared, variables, metric_var, metric_red,
                          series_plan, progress)

    data: dict = {name: columns[name] for name in names}
    for j, (label, _, _) in enumerate(parsed):
        data[label] = run.metrics[:, j]
    for j, label in enumerate(wanted_series):
        cells = np.empty(n_sets, dtype=object)
        for i in range(n_sets):
            cells[i] = run.series[i, :, j]
        data[label] = cells
    status, message = _statuses(system, run, prepared.messages)
    data["status"], data["message"] = status, message
    frame = pd.DataFrame(data, index=index)
    if wanted_series:
        frame.attrs["series_t"] = times
    return frame


# -- the input ---------------------------------------------------------------------------------------

def _parameter_table(model, params, problems: list[Problem]):
    """The parameter columns as float arrays: (names, {name: array}, N, index)."""
    import pandas as pd

    known = model.graph.parameters
    index = None
    if isinstance(params, pd.DataFrame):
        labels = list(params.columns)
        raw = [params.iloc[:, k].to_numpy() for k in range(len(labels))]
        n_rows = len(params)
        index = params.index
    elif isinstance(params, dict):
        labels, raw, n_rows = list(params), list(params.values()), None
    else:
        problems.append(Problem(f"must be a pandas DataFrame or a dict of equal-length arrays, not "
                                f"{type(params).__name__}", "params"))
        return [], {}, 0, None
    names: list[str] = []
    columns: dict[str, np.ndarray] = {}
    lengths: dict[str, int] = {}
    for label, values in zip(labels, raw):
        where = f"params column {label!r}"
        if not isinstance(label, str):
            problems.append(Problem("a column must be named by a parameter (a text)", where))
            continue
        if label in columns or label in names:
            problems.append(Problem("appears twice", where))
            continue
        if label not in known:
            shown = ", ".join(known) or "none"
            problems.append(Problem(f"the model has no such parameter (parameters: {shown})", where))
            continue
        array = np.asarray(values)
        if array.ndim == 0:
            problems.append(Problem("must be an array of values, one per set, not one value", where))
            continue
        if array.ndim != 1:
            problems.append(Problem(f"must be one-dimensional, not of shape {array.shape}", where))
            continue
        if array.dtype.kind == "O":
            try:
                array = array.astype(np.float64)
            except (TypeError, ValueError):
                pass
        if array.dtype.kind not in "iuf":
            problems.append(Problem(f"must hold numbers, not {array.dtype} values", where))
            continue
        names.append(label)
        columns[label] = array.astype(np.float64)
        lengths[label] = array.shape[0]
    if n_rows is None:
        distinct = sorted(set(lengths.values()))
        if len(distinct) > 1:
            shown = ", ".join(f"{name} {length}" for name, length in lengths.items())
            problems.append(Problem(f"the columns must have the same length (a ragged table: {shown})", "params"))
            return names, columns, 0, None
        if not labels:
            problems.append(Problem("holds no column: give at least one parameter's values", "params"))
            return names, columns, 0, None
        n_rows = distinct[0] if distinct else 0
    if n_rows < 1 and not any(p.where.startswith("params") for p in problems):
        problems.append(Problem("holds no set (N = 0): give at least one row", "params"))
    return names, columns, int(n_rows), index


def _threads(threads, problems: list[Problem]) -> int:
    if threads is None:
        return default_threads()
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or not 1 <= int(threads) <= MAX_THREADS:
        problems.append(Problem(f"must be a whole number from 1 to {MAX_THREADS}, not {threads!r}", "threads"))
        return 1
    return int(threads)


# -- the sets' values --------------------------------------------------------------------------------

class _Prepared:
    """Every set's head of the parameter vector (``heads``), initial state (``x0``), the shared rest
    (``p_base``: the tables' data) and which sets are invalid (``invalid``, ``messages``).

    The model's values are resolved once; a set re-evaluates only what its columns change (the
    parameters defined from them, the laws, the discrete variables' and states' initial values
    that read them): plain names vectorised, expressions one set at a time. A set that fails there
    is evaluated the model's own way (``parameter_values``, ``runtime_values``,
    ``initial_state``) for its message."""

    def __init__(self, model, system, names, columns, n_sets, inputs, tables):
        self.model, self.system, self.inputs, self.tables = model, system, inputs, tables
        self.names, self.columns, self.n_sets = names, columns, n_sets
        self.n_head = system.n_parameters
        self.invalid = np.zeros(n_sets, dtype=np.int32)
        self.messages: dict[int, str] = {}
        try:
            base = model.parameter_values()
            p_base = model.runtime_parameters(system, base, inputs, tables)
            x0 = model.initial_state(system.state_names, base)
        except ModelError as error:
            if self._input_problem(error):
                raise
            self._each_its_own_way()
            return
        self.p_base = p_base
        self.heads = np.tile(p_base[:self.n_head], (n_sets, 1))
        self.x0 = np.tile(x0, (n_sets, 1))
        self._changed(base)

    @staticmethod
    def _input_problem(error: ModelError) -> bool:
        return any(p.where.startswith(("--input", "--table", "input '", "table '")) for p in error.problems)

    def _each_its_own_way(self) -> None:
        """The model's own values do not resolve (a set must supply one): every set the full way."""
        heads, x0s, p_base = [], [], None
        for i in range(self.n_sets):
            outcome = self._full(i)
            if isinstance(outcome, str):
                self.invalid[i], self.messages[i] = 1, outcome
                heads.append(None)
                x0s.append(None)
                continue
            p, x0 = outcome
            p_base = p if p_base is None else p_base
            heads.append(p[:self.n_head])
            x0s.append(x0)
        if p_base is None:
            p_base = np.zeros(self.n_head)
        fill_head, fill_x = p_base[:self.n_head], np.zeros(self.system.n_states)
        self.p_base = p_base
        self.heads = np.array([fill_head if h is None else h for h in heads], dtype=float).reshape(self.n_sets, self.n_head)
        self.x0 = np.array([fill_x if x is None else x for x in x0s], dtype=float).reshape(self.n_sets, -1)

    def _overrides(self, i: int) -> dict[str, float]:
        return {name: float(self.columns[name][i]) for name in self.names}

    def _full(self, i: int):
        """Set i's (p, x0) the model's own way, or the message of what is wrong with its values."""
        model, system = self.model, self.system
        try:
            values = model.parameter_values(self._overrides(i))
            p = model.runtime_parameters(system, values, self.inputs, self.tables)
            return p, model.initial_state(system.state_names, values)
        except ModelError as error:
            return str(error)

    def _changed(self, base: dict[str, float]) -> None:
        system, graph = self.system, self.model.graph
        index = {name: k for k, name in enumerate(system.parameter_names[:self.n_head])}
        given = set(self.names)
        definitions = graph.parameters
        depends: dict[str, bool] = {}
        derived: list[str] = []  # parameters defined from the columns, each after those it reads

        def visit(name: str) -> bool:
            if name in given:
                return True
            if name in depends or name not in definitions:
                return depends.get(name, False)
            depends[name] = False
            found = False
            for used in sorted(definitions[name].names()):
                found = visit(used) or found
            depends[name] = found
            if found:
                derived.append(name)
            return found

        for name in definitions:
            visit(name)
        changed = given | set(derived)
        functions = usable_tables(graph)
        plain_laws, laws = [], []  # laws read the changed values: a plain name of a parameter, or any expression
        for element in graph.elements.values():
            for law, expr in element.laws.items():
                used = expr.names()
                if used <= base.keys() and used & changed:
                    if isinstance(expr, Name) and expr.id in given:
                        plain_laws.append((element, law, expr.id))
                    else:
                        laws.append((element, law, expr))
        discrete = [(name, variable.initial) for name, variable in graph.discrete.items()
                    if variable.initial.names() & changed]
        starts = []
        for k, name in enumerate(system.state_names):
            law = _initial_law(graph, name)
            if law is not None and law.names() & changed:
                starts.append((k, law))

        bad = np.zeros(self.n_sets, dtype=bool)
        for name in self.names:
            column = self.columns[name]
            bad |= ~np.isfinite(column)
            if name in index:
                self.heads[:, index[name]] = column
        for element, law, name in plain_laws:
            rule = LAW_RANGES.get((element.kind, law))
            if rule is not None:
                lowest, allowed, _ = rule
                column = self.columns[name]
                with np.errstate(invalid="ignore"):
                    bad |= ~((column > lowest) | (allowed & (column == lowest)))
        per_set = bool(derived or laws or discrete or starts)
        for i in range(self.n_sets):
            if bad[i]:
                self._invalid(i)
                continue
            if not per_set:
                continue
            values = dict(base)
            values.update(self._overrides(i))
            try:
                for name in derived:
                    value = evaluate(definitions[name], values)
                    if not math.isfinite(value):
                        raise ValueError(f"{name} is not finite")
                    values[name] = value
                    if name in index:
                        self.heads[i, index[name]] = value
                for element, law, expr in laws:
                    if constant_law_problem(element.kind, law, expr, values, functions=functions):
                        raise ValueError(law)
                for name, expr in discrete:
                    if name in index:
                        self.heads[i, index[name]] = evaluate(expr, values)
                for k, law in starts:
                    self.x0[i, k] = evaluate(law, values)
            except (ExpressionError, ArithmeticError, ValueError, TypeError):
                self._invalid(i)

    def _invalid(self, i: int) -> None:
        outcome = self._full(i)
        if isinstance(outcome, str):
            self.invalid[i], self.messages[i] = 1, outcome
        else:  # the fast evaluation was too strict: take the model's own values
            p, x0 = outcome
            self.heads[i], self.x0[i] = p[:self.n_head], x0


def _initial_law(graph, name: str):
    """The expression of a state's initial value (Model.initial_state), or None (zero)."""
    if name.startswith((ACTIVITY_PREFIX, ENERGY_PREFIX)):
        return None
    if name in graph.signals:
        return graph.signals[name].initial
    owner, _, variable = name.rpartition(".")
    element = graph.elements.get(owner)
    return None if element is None else element.laws.get(f"{variable}0")


# -- running -----------------------------------------------------------------------------------------

def _one_by_one(system, method, times, dt, prepared: _Prepared, variables: BatchVariables, metric_var, metric_red,
                series_var, progress) -> BatchRun:
    """The batch without ``pb_batch`` (the Python backend): each set through ``integrate_fixed`` with
    every step a stop of its own (the same steps and arithmetic), reduced here."""
    n_sets, n_rows = prepared.n_sets, len(times)
    metrics = np.full((n_sets, len(metric_var)), np.nan)
    series = np.full((n_sets, n_rows, len(series_var)), np.nan)
    status = np.full(n_sets, NOT_RUN, dtype=np.int32)
    fail_time = np.full(n_sets, np.nan)
    n_events = np.zeros(n_sets, dtype=np.int32)
    t0, t1 = float(times[0]), float(times[-1])
    for i in range(n_sets):
        if progress is not None:
            progress(i / n_sets)
        if prepared.invalid[i]:
            continue
        p = prepared.p_base.copy()
        p[:prepared.n_head] = prepared.heads[i]
        try:
            bps = system.breakpoints(p)
        except SimulationError:
            bps = np.empty(0)
        bps = np.unique(bps[np.isfinite(bps) & (bps > t0) & (bps < t1)])
        stops = np.union1d(times, bps)
        grid, is_row = _every_step(stops, np.isin(stops, times), dt)
        system.reset_work()
        flags = 1 + 2 * np.isin(grid, bps).astype(np.int32)   # every step a row; the held W dropped at breakpoints
        run = system.integrate_fixed(method, grid, flags, prepared.x0[i], p, dt)
        k = run.n_written
        val = np.hstack([run.out_x[:k], run.out_y[:k]])
        values = [variables.scale[v] * val[:, variables.a[v]] * (val[:, variables.b[v]] if variables.b[v] >= 0 else 1.0)
                  for v in range(len(variables.a))]
        rows = np.flatnonzero(is_row[:k])
        for j, v in enumerate(series_var):
            series[i, :len(rows), j] = values[v][rows]
        status[i], n_events[i] = run.status, run.n_events
        if run.status != 0:
            fail_time[i] = run.fail_time
            continue
        h = np.diff(grid)
        for j, (v, code) in enumerate(zip(metric_var, metric_red)):
            metrics[i, j] = _reduce(values[v], h, code, t1 - t0)
    if progress is not None:
        progress(1.0)
    return BatchRun(metrics=metrics, series=series, status=status, fail_time=fail_time, n_events=n_events)


def _every_step(stops: np.ndarray, is_row: np.ndarray, dt: float):
    """The step ends runtime.c's pb_integrate takes over ``stops`` (``ceil(len/dt)`` equal steps), as
    stops of their own, and which of them are output rows."""
    grid, rows = [float(stops[0])], [bool(is_row[0])]
    for k in range(len(stops) - 1):
        ta, tb = float(stops[k]), float(stops[k + 1])
        length = tb - ta
        if length > 0.0:
            r = math.ceil(length / dt - 1e-9)
            n = 1 if r < 1 else int(r)
            grid += [ta + length * (i / n) for i in range(1, n)]
            rows += [False] * (n - 1)
        grid.append(tb)
        rows.append(bool(is_row[k + 1]))
    return np.array(grid), np.array(rows)


def _reduce(v: np.ndarray, h: np.ndarray, code: int, span: float) -> float:
    name = REDUCTIONS[code]
    if name == "final":
        return float(v[-1])
    if name in ("min", "max", "max_abs"):
        w = np.abs(v) if name == "max_abs" else v
        if np.isnan(w).any():
            return math.nan
        return float(w.min() if name == "min" else w.max())
    if name == "rms":
        return math.sqrt(float(np.sum(0.5 * h * (v[:-1] ** 2 + v[1:] ** 2))) / span)
    integral = float(np.sum(0.5 * h * (v[:-1] + v[1:])))
    return integral / span if name == "mean" else integral


def _statuses(system, run: BatchRun, messages: dict[int, str]):
    names = {0: "ok", ERR_NONFINITE: "blew-up", ERR_SINGULAR: "singular", ERR_ZENO: "chattering",
             ERR_NOMEM: "out-of-memory", ERR_METHOD: "not-run", NOT_RUN: "not-run"}
    status, message = [], []
    for i, code in enumerate(run.status.tolist()):
        if i in messages:
            status.append("invalid")
            message.append(messages[i])
        elif code == 0:
            status.append("ok")
            message.append("")
        elif code == NOT_RUN:
            status.append("not-run")
            message.append("the batch stopped before this set")
        else:
            status.append("newton-failed" if code > 0 else names.get(code, "failed"))
            message.append(f"{system.status_message(code)} at t = {run.fail_time[i]:.6g} s")
    return status, message
