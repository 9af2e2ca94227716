"""A model: a bond graph with parameters and simulation defaults, derived, compiled and simulated.

``Model.simulate`` evaluates the parameters (after overrides), compiles the right-hand side once
per model structure (cached on disk by the content hash, so a changed parameter never recompiles)
and integrates. Derivation (sympy) is only run when the compiled code is not in the cache.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import cache, cached_property
from pathlib import Path

import numpy as np

from powerbond.errors import ModelError, Problem, SimulationError
from powerbond.expr import evaluate
from powerbond.graph import BondGraph, Kind, Table, is_friction, resolve_parameters
from powerbond.modelfile import SimulationSettings, load_graph

from .result import Result

from .activity import ENERGY_PREFIX, PREFIX as ACTIVITY_PREFIX

@cache
def code_fingerprint() -> str:
    """A hash of the sources that turn a graph into compiled code: a cached build from another
    version of them is never reused."""
    root = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256()
    for package in ("expr", "graph", "causality", "equations", "codegen"):
        for path in sorted((root / package).iterdir()):
            if path.suffix in (".py", ".c"):
                digest.update(path.name.encode() + path.read_bytes())
    return digest.hexdigest()[:16]
DEFAULT_T_END = 10.0
DEFAULT_METHOD = "LSODA"
DEFAULT_RTOL, DEFAULT_ATOL = 1e-6, 1e-9


@dataclass(frozen=True)
class RunSettings:
    """A run's checked settings: ``t_end``, ``dt`` (None: the variable-step method chooses),
    ``output_dt`` [s], ``method``, ``rtol``, ``atol``."""

    t_end: float
    dt: float | None
    output_dt: float
    method: str
    rtol: float
    atol: float


def _suspects(params: dict | None, values: dict[str, float]) -> str:
    """The parameters to look at when a linearisation is not finite: those set, else those that are zero."""
    if params:
        return "check the parameters set: " + ", ".join(f"{name} = {value:g}" for name, value in params.items())
    zero = [name for name, value in values.items() if value == 0]
    return ("check the parameters that are zero: " + ", ".join(zero[:8]) + (", …" if len(zero) > 8 else "")
            if zero else "check the parameters")


def _finite(value) -> bool:
    try:
        return math.isfinite(float(value))
    except (TypeError, ValueError):
        return False


def _positive(value) -> bool:
    try:
        return float(value) > 0 and math.isfinite(float(value))
    except (TypeError, ValueError):
        return False


class Model:
    """``Model(graph, settings=…)``; ``powerbond.load(path)`` builds one from a model file."""

    def __init__(self, graph: BondGraph, *, settings: SimulationSettings | None = None, source: str | None = None):
        graph.check()
        self.graph = graph
        self.settings = settings or SimulationSettings()
        self.source = source
        self._compiled = {}
        self._equations = {}
        self._checked_values = None    # the last parameter set parameter_values checked the laws with

    @classmethod
    def from_file(cls, path: str | Path) -> "Model":
        graph, settings = load_graph(path)
        return cls(graph, settings=settings, source=str(path))

    @property
    def name(self) -> str:
        return self.graph.name

    # -- derivation ---------------------------------------------------------------------------
    def equations(self, *, activity: str | None = None):
        """The derived :class:`~powerbond.equations.Equations` (causality, program, report); cached.
        With ``activity`` ("elements", "bonds") the program also integrates the ∫|P| dt."""
        if activity not in self._equations:
            # one causal assignment and ordering for every variant; each packaged with its quadratures
            derived = next(iter(self._equations.values()), None)
            if derived is None:
                from powerbond.equations import derive_equations

                self._equations[activity] = derive_equations(self.graph, activity=activity)
            else:
                from powerbond.equations.system import with_activity

                self._equations[activity] = with_activity(derived, activity)
        return self._equations[activity]

    def causality(self):
        return self.equations().causality

    def equations_text(self, *, latex: bool = False) -> str:
        from powerbond.equations.display import equations_latex, equations_text

        return equations_latex(self.equations()) if latex else equations_text(self.equations())

    @cached_property
    def key(self) -> str:
        """Content hash of the structure and laws (parameter values excluded)."""
        return self._key(activity=None)

    def _key(self, *, activity: str | None) -> str:
        text = json.dumps({"graph": self.graph.canonical(), "code": code_fingerprint(), "activity": activity,
                           "stiff": list(self.settings.stiff or ())}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:32]

    def compiled(self, *, backend: str = "auto", activity: str | None = None):
        """The compiled right-hand side (C where a compiler exists, else Python, with a warning);
        with ``activity`` ("elements", "bonds"), the variant that also integrates the activities."""
        key = self._key(activity=activity) if activity else self.key
        if (backend, activity) not in self._compiled:
            from powerbond.codegen import load_cached
            from powerbond.codegen.compile import find_compiler

            system = load_cached(key) if backend in ("auto", "c") else None
            if system is not None and system.backend == "python" and backend != "python" and find_compiler():
                system = None  # a compiler has appeared since the Python fallback was cached
            if system is None:
                from powerbond.codegen import compile_program

                system = compile_program(self._program(activity), key=key, backend=backend)
            self._compiled[backend, activity] = system
        return self._compiled[backend, activity]

    def _program(self, activity: str | None):
        """The program to compile: the derived one with the states the model file names ``stiff``."""
        program = self.equations(activity=activity).program
        if not self.settings.stiff:
            return program
        unknown = [name for name in self.settings.stiff if name not in program.state_names]
        if unknown:
            raise ModelError(Problem(f"no such state: {', '.join(unknown)} (states: {', '.join(program.state_names)})",
                                     "simulation setting 'stiff'", self.settings.lines.get("stiff")))
        return replace(program, stiff_states=tuple(program.state_names.index(name) for name in self.settings.stiff))

    # -- values ---------------------------------------------------------------------------------
    def parameter_values(self, overrides: dict[str, float] | None = None) -> dict[str, float]:
        """The parameters' values after ``overrides``; the element laws checked with them (a constant
        law not finite or out of its range is a :class:`ModelError`, graph.check_values), not again
        for the same values as the call before (a run asks for them several times; a batch's sets
        are each checked, and nothing is kept but the last)."""
        values = resolve_parameters(self.graph.parameters, overrides, lines=self.graph.parameter_lines)
        key = tuple(sorted(values.items()))
        if key != self._checked_values:
            self.graph.check_values(values)
            self._checked_values = key
        return values

    def initial_state(self, state_names, values: dict[str, float]) -> np.ndarray:
        x0 = []
        for name in state_names:
            if name.startswith((ACTIVITY_PREFIX, ENERGY_PREFIX)):
                x0.append(0.0)
                continue
            if name in self.graph.signals:
                signal = self.graph.signals[name]
                law, what, where, line = signal.initial, "the initial value", f"signal '{name}'", signal.line
            else:
                owner, _, variable = name.rpartition(".")
                element = self.graph.elements[owner]
                law, what, where, line = element.laws.get(f"{variable}0"), f"{variable}0", f"element '{owner}'", element.line
            try:
                x0.append(0.0 if law is None else evaluate(law, values))
            except ValueError as error:
                raise ModelError(Problem(f"cannot evaluate {what}: {error}", where, line)) from None
        return np.array(x0, dtype=float)

    def runtime_parameters(self, system, values: dict[str, float], inputs: dict[str, Table] | None = None,
                           tables: dict[str, Table] | None = None) -> np.ndarray:
        """The compiled system's parameter vector: parameters, discrete variables, tables' data
        (``inputs`` and ``tables`` replace the data of the model's inputs and tables by name)."""
        inputs, tables = dict(inputs or {}), dict(tables or {})
        problems = []
        for given, known, what in ((inputs, self.graph.inputs, "input"), (tables, self.graph.tables, "table")):
            shown = ", ".join(known) or "none"
            problems += [Problem(f"the model has no such {what} ({what}s: {shown})", f"--{what} {name}")
                         for name in given if name not in known]
            problems += [Problem(message, f"{what} '{name}' ({table.source or 'given'})", table.line)
                         for name, table in given.items() for message in table.problems()]
        problems += [Problem(f"has {len(table.axes)} axes; the model's table has {len(self.graph.tables[name].axes)}",
                             f"table '{name}' ({table.source or 'given'})", table.line)
                     for name, table in tables.items()
                     if name in self.graph.tables and len(table.axes) != len(self.graph.tables[name].axes)]
        if problems:
            raise ModelError(problems)
        from powerbond.codegen.data import pack_parameters

        return pack_parameters(system.parameter_names, self.runtime_values(values), {**self.graph.tables, **tables},
                               {**self.graph.inputs, **inputs})

    def runtime_values(self, values: dict[str, float]) -> dict[str, float]:
        """The parameter values with the discrete variables' initial values (friction elements
        start slipping forward; their start event decides)."""
        every = dict(values)
        for name, variable in self.graph.discrete.items():
            try:
                every[name] = evaluate(variable.initial, values)
            except ValueError as error:
                raise ModelError(Problem(f"cannot evaluate the initial value: {error}", f"discrete variable '{name}'",
                                         variable.line)) from None
        for name, element in self.graph.elements.items():
            if is_friction(element):
                every[f"{name}.stuck"], every[f"{name}.direction"] = 0.0, 1.0
        return every

    # -- simulation -----------------------------------------------------------------------------
    def run_settings(self, t_end: float | None = None, *, dt: float | None = None, method: str | None = None,
                     output_dt: float | None = None, rtol: float | None = None,
                     atol: float | None = None) -> RunSettings:
        """The settings of a run, checked: each one given (None: not given; zero is a value), else the
        model file's ``simulation:`` section's, else the default (t_end 10 s, LSODA, output_dt t_end/1000,
        a fixed step output_dt/10, rtol 1e-6, atol 1e-9). A bad one raises :class:`ModelError` naming
        it: by its keyword (``dt``) when given, else as the file's setting with its line."""
        from .integrate import FIXED, METHODS, run_problems

        settings, where, chosen = self.settings, {}, {}
        for name, value in (("t_end", t_end), ("dt", dt), ("method", method), ("output_dt", output_dt),
                            ("rtol", rtol), ("atol", atol)):
            if value is None and getattr(settings, name) is not None:
                value = getattr(settings, name)
                where[name] = (f"simulation setting '{name}'", settings.lines.get(name))
            chosen[name] = value
        method = chosen.pop("method")
        method = DEFAULT_METHOD if method is None else method
        if not isinstance(method, str) or method.strip().lower() not in {m.lower() for m in METHODS}:
            culprit, line = where.get("method", ("method", None))
            raise ModelError(Problem(f"unknown method {method!r} (methods: {', '.join(METHODS)})", culprit, line))
        method = method.strip()
        defaults = {"t_end": DEFAULT_T_END, "rtol": DEFAULT_RTOL, "atol": DEFAULT_ATOL}
        values = {name: defaults.get(name) if value is None else value for name, value in chosen.items()}
        if values["output_dt"] is None:  # a bad t_end is reported on its own, not as its thousandth too
            values["output_dt"] = float(values["t_end"]) / 1000 if _positive(values["t_end"]) else 1.0
            where["output_dt"] = ("output_dt (default t_end/1000)", None)
        if values["dt"] is None and method.lower() in FIXED:
            values["dt"] = float(values["output_dt"]) / 10 if _positive(values["output_dt"]) else None
            where["dt"] = ("dt (default output_dt/10)", None)
        problems = run_problems(where=where, **values)
        if problems:  # a setting of the model file is named with the file, as the loader names it
            raise ModelError(problems, source=self.source if any(p.line is not None for p in problems) else None)
        return RunSettings(method=method, **{name: None if value is None else float(value)
                                             for name, value in values.items()})

    def simulate(self, t_end: float | None = None, *, dt: float | None = None, method: str | None = None,
                 params: dict[str, float] | None = None, output_dt: float | None = None,
                 rtol: float | None = None, atol: float | None = None, backend: str = "auto",
                 inputs: dict[str, Table] | None = None, tables: dict[str, Table] | None = None,
                 activity: str | None = None, outputs: Sequence[str] | None = None, progress=None) -> Result:
        """Integrate from t = 0 to ``t_end``; raises :class:`SimulationError` (with ``partial``) on a blow-up.

        ``outputs`` names the columns wanted besides the states (``["body.e", "damper.power"]``): the
        run then computes and stores only the outputs these need, none for ``[]`` (a long run of a
        large model: its rows cost memory in proportion to the outputs kept); default all.

        ``inputs`` replaces the data of the model's inputs (``{name: Table}``, e.g. from
        :func:`powerbond.modelfile.csv_input.read_column`) and ``tables`` that of its tables (same
        number of axes, any number of points), both without recompiling. ``progress(share)`` is
        called about ten times a second during a fixed-step run. With ``activity``
        ("elements", or "bonds" for the junction bonds too) the states also hold the activities
        ``activity:NAME`` (∫|P| dt, J); :meth:`activity` ranks them."""
        from .integrate import integrate

        chosen = self.run_settings(t_end, dt=dt, method=method, output_dt=output_dt, rtol=rtol, atol=atol)
        values = self.parameter_values(params)
        system = self.compiled(backend=backend, activity=activity)
        x0 = self.initial_state(system.state_names, values)
        p = self.runtime_parameters(system, values, inputs, tables)
        keep = None if outputs is None else self._result(system, None).kept_outputs(outputs)
        run = integrate(system, x0=x0, params=p, t_end=chosen.t_end, method=chosen.method, dt=chosen.dt,
                        output_dt=chosen.output_dt, rtol=chosen.rtol, atol=chosen.atol, keep=keep, progress=progress)
        result = self._result(system, run, keep)
        if not run.success:
            states = dict(zip(system.state_names, map(float, run.fail_state))) if run.fail_state is not None else {}
            raise SimulationError(f"{self.name}: {run.message}", time=run.fail_time, states=states, partial=result)
        return result

    def simulate_batch(self, params, *, t_end: float | None = None, dt: float | None = None, method: str | None = "rk4",
                       output_dt: float | None = None, inputs: dict[str, Table] | None = None,
                       tables: dict[str, Table] | None = None, metrics: dict[str, str] | None = None, series=None,
                       threads: int | None = None, backend: str = "auto", progress=None):
        """N parameter sets (a DataFrame or a dict of equal-length arrays) through the compiled
        fixed-step loop in one call, on ``threads`` threads; a DataFrame, one row per set in the
        input's order: the parameters, the ``metrics`` (``{"peak": "max_abs(spring_f.q)"}``), the
        ``series`` and ``status``/``message``. See :mod:`powerbond.simulation.batch` and docs/batch.md."""
        from .batch import simulate_batch

        return simulate_batch(self, params, t_end=t_end, dt=dt, method=method, output_dt=output_dt, inputs=inputs,
                              tables=tables, metrics=metrics, series=series, threads=threads, backend=backend,
                              progress=progress)

    def stepper(self, *, dt: float, method: str = "euler-si", substeps: int = 1, params: dict[str, float] | None = None,
                state=None, inputs=None, backend: str = "c"):
        """A :class:`~powerbond.simulation.stepper.Stepper`: the compiled fixed-step loop driven one host
        step (``substeps`` steps of ``dt``) per :meth:`~powerbond.simulation.stepper.Stepper.step` call."""
        from .stepper import Stepper

        return Stepper(self, dt=dt, method=method, substeps=substeps, params=params, state=state, inputs=inputs,
                       backend=backend)

    def activity(self, t_end: float | None = None, *, dt: float | None = None, method: str | None = None,
                 params: dict[str, float] | None = None, output_dt: float | None = None,
                 rtol: float | None = None, atol: float | None = None, backend: str = "auto",
                 inputs: dict[str, Table] | None = None, bonds: bool = False):
        """Every energy element's activity ∫|P| dt over a run, ranked (:class:`~powerbond.simulation.activity.Activity`);
        with ``bonds`` every bond's too (for partitioning). The options are :meth:`simulate`'s; a
        failed run raises :class:`SimulationError`."""
        from .activity import rank

        result = self.simulate(t_end, dt=dt, method=method, params=params, output_dt=output_dt, rtol=rtol,
                               atol=atol, backend=backend, inputs=inputs,
                               activity="bonds" if bonds else "elements")
        return rank(self, result)

    def _result(self, system, run, keep=None) -> Result:
        """The result of ``run`` (rows of the outputs ``keep`` lists, default all); for ``run`` None
        one with no rows and every output, whose columns are what a run can give."""
        storage = [f"{name}.{'p' if e.kind is Kind.I else 'q'}" for name, e in self.graph.elements.items() if e.kind.is_storage]
        one_ports = [name for name, e in self.graph.elements.items() if e.kind.is_one_port]
        signs = {name: self.graph.one_port_bond(name).sign_at(name) for name in one_ports}
        aliases = {}
        for bond in self.graph.bonds:
            ends = [end for end in (bond.head, bond.tail) if end in signs]
            if ends:
                aliases[bond.index + 1] = ends[0]
        signals = list(self.graph.signals) + list(self.graph.inputs) + list(self.graph.discrete)
        for name, element in self.graph.elements.items():
            if is_friction(element):
                signals += [f"{name}.stuck", f"{name}.direction", f"{name}.hold"]
        if run is None:
            from .integrate import RawRun

            run = RawRun(t=np.empty(0), x=np.empty((0, system.n_states)), y=np.empty((0, system.n_outputs)),
                         success=True, message="", fail_time=None, fail_state=None, method="")
        return Result(t=np.asarray(run.t), states=np.asarray(run.x), outputs=np.asarray(run.y),
                      state_names=tuple(system.state_names),
                      output_names=tuple(system.output_names if keep is None else [system.output_names[i] for i in keep]),
                      storage_names=tuple(storage), element_names=tuple(one_ports), method=run.method,
                      power_sign=signs, bond_alias=aliases, n_bonds=len(self.graph.bonds),
                      success=run.success, message=run.message, signal_names=tuple(signals), events=run.events,
                      all_outputs=keep is None)

    def linearize(self, *, params: dict[str, float] | None = None, at: dict[str, float] | None = None, t: float = 0.0):
        """A, B, C, D by exact differentiation at the initial state (or the states given in ``at``).
        ``at`` may also set discrete variables (``{"clutch.stuck": 1}``); the others are at their
        initial values, and each friction element not set takes the mode a run starting there
        would give it: stuck where its slip is zero (|f| <= 1e-9) and its hold within capacity,
        else slipping (:mod:`powerbond.simulation.operating_point`), so a held clutch is rigid
        in the linear model."""
        from powerbond.equations.linearize import linearize

        if not _finite(t):
            raise ModelError(Problem(f"must be a finite number, not {t!r}", "operating point time t"))
        parameters = self.parameter_values(params)
        values = self.runtime_values(parameters)
        names = self.equations().state_names
        x = self.initial_state(names, values)
        discrete = [name for name in values if name not in parameters]   # the discrete variables, frictions' too
        for name, value in (at or {}).items():
            if name not in names and name not in discrete:
                raise ModelError(Problem(f"no such state or discrete variable (states: {', '.join(names)})",
                                         f"operating point '{name}'"))
            if not _finite(value):
                raise ModelError(Problem(f"must be a finite number, not {value!r}", f"operating point '{name}'"))
            if name in names:
                x[names.index(name)] = float(value)
            else:
                values[name] = float(value)
        frictions = {name: "freewheel" in element.laws for name, element in self.graph.elements.items()
                     if is_friction(element)}
        if frictions:
            from .operating_point import friction_modes

            system = self.compiled()
            p = self.runtime_parameters(system, parameters)
            for name in discrete:
                p[system.parameter_names.index(name)] = values[name]
            values.update(friction_modes(system, p, float(t), x, frictions, set(at or ())))
        try:
            linear = linearize(self.equations(), values, x, time=float(t),
                               tables={**self.graph.tables, **self.graph.inputs})
        except TypeError as error:  # sympy's zoo (a division by zero) "cannot convert complex to float"
            if "convert" not in str(error):
                raise
            linear = None
        except (ZeroDivisionError, OverflowError):
            linear = None
        if linear is None or not all(np.all(np.isfinite(m)) for m in (linear.A, linear.B, linear.C, linear.D)):
            raise ModelError(Problem("is not finite at the operating point (a division by zero or an overflow): "
                                     + _suspects(params, parameters), "linearisation"))
        return linear

    def check_values(self, params: dict[str, float] | None = None) -> dict[str, float]:
        """Evaluate what a run evaluates before it starts, as :meth:`simulate` does: the parameters
        (after ``params``), the discrete variables' and the states' initial values; a value that
        cannot be evaluated raises :class:`ModelError` naming it. Returns the parameter values."""
        values = self.parameter_values(params)
        self.runtime_values(values)
        self.initial_state(self.equations().state_names, values)
        return values


def load(path: str | Path) -> Model:
    """Load a model file (YAML) into a :class:`Model`; bad input raises :class:`ModelError`."""
    return Model.from_file(path)
