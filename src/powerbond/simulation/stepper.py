"""Stepping a model from a host, one host step per call: ``Model.stepper`` (docs/export.md).

``stepper = model.stepper(dt=1.25e-3, method="euler-si", substeps=2)`` integrates with the fixed
step ``dt`` [s] (``method``: ``rk4``, ``euler-si``, ``ros2`` or ``mixed``, docs/conventions.md §8); a host step is ``substeps`` integration steps, ``host_dt = substeps * dt`` (800 Hz
inside a host calling at 400 Hz above). Each :meth:`Stepper.step` is ONE call of the compiled C
loop (``pb_stepper_step`` in codegen/runtime.c): the sub-steps, the breakpoints inside the host
step, the events and the friction's stick–slip all run in C, exactly as the fixed-step loop of
``model.simulate(method=…, dt=dt)`` runs them between two output times.

Inputs: the model's ``inputs:`` (``stepper.input_names``, in the model file's order). Each is held
constant over a host step at the value last set (the lookup of a two-point constant table in the
parameter vector, so the generated code is the one ``simulate`` runs). Before the first value is
set an input holds its model table's value at t = 0.

* ``step(inputs)`` with a dict ``{name: value}`` (any subset; the others keep their values) or
  ``None`` returns the outputs as a dict ``{name: value}`` in ``stepper.output_names`` order;
* with a 1-D array (or sequence) of every input in ``stepper.input_names`` order it returns a 1-D
  float64 array in ``stepper.output_names`` order (the fast path);
* the outputs are those at the end of the host step, ``stepper.t`` afterwards.

``stepper.t`` is the time [s] (``t0 + k * host_dt`` after k host steps, computed as a product, not
a running sum); ``stepper.state`` a dict ``{state name: value}`` (``stepper.state_array`` the same in
``stepper.state_names`` order); ``stepper.outputs`` the last outputs as a dict. A host step that
fails (the state blows up, a Newton block does not converge) raises
:class:`~powerbond.errors.SimulationError` and leaves the stepper where it was before that step.

``reset(params=…, state=…, inputs=…)``: time back to 0, the parameters the model's values after
``params`` (overrides of the model's values, not of the last reset's), the states their initial
values (``state`` overrides some by name, or gives them all as an array), the inputs their defaults
(then ``inputs``), the Newton warm starts zero, the initial events applied. Same inputs give
bit-identical outputs: nothing but the stepper's own buffers is read.

Bad input (an unknown input, parameter or state name, an array of the wrong length, a value that
is not a finite number, ``dt`` or ``substeps`` not positive, an unknown method) is a
:class:`~powerbond.errors.ModelError` naming it. The stepper needs the C backend (a C compiler).
"""

from __future__ import annotations

import math

import numpy as np

from powerbond.codegen.compiled import FIXED_METHODS
from powerbond.errors import ModelError, Problem, SimulationError

#: The stepper's methods (``FIXED_METHODS`` of the compiled loop).
METHODS = tuple(FIXED_METHODS)


def _number(value, what: str, *, positive: bool = False) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ModelError(Problem(f"must be a {'positive ' if positive else ''}number, not {value!r}", what)) from None
    if not math.isfinite(number) or (positive and number <= 0):
        raise ModelError(Problem(f"must be a {'positive ' if positive else ''}finite number, not {value!r}", what))
    return number


def check_step(dt, method, substeps) -> tuple[float, str, int]:
    """``(dt, method, substeps)`` checked (ModelError naming the bad one), the method lower-cased."""
    dt = _number(dt, "dt", positive=True)
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
        raise ModelError(Problem(f"must be a positive whole number, not {substeps!r}", "substeps"))
    key = str(method).strip().lower() if isinstance(method, str) else method
    if key not in FIXED_METHODS:
        raise ModelError(Problem(f"unknown method {method!r} (methods: {', '.join(METHODS)})", "method"))
    if substeps * dt + dt == substeps * dt:
        raise ModelError(Problem(f"a step of {dt!r} s does not advance time", "dt"))
    return dt, key, int(substeps)


class Stepper:
    """See the module docstring. Built by :meth:`powerbond.simulation.model.Model.stepper`."""

    def __init__(self, model, *, dt: float, method: str = "euler-si", substeps: int = 1, params=None, state=None,
                 inputs=None, backend: str = "c"):
        self.dt, self.method, self.substeps = check_step(dt, method, substeps)
        self._code = FIXED_METHODS[self.method]
        #: One host step [s]: ``substeps * dt``.
        self.host_dt = self.substeps * self.dt
        self.model = model
        system = model.compiled(backend=backend)
        if not system.can_step:
            raise ModelError(Problem(f"needs the C backend (a C compiler); this system's backend is {system.backend!r}",
                                     "stepper"))
        self.system = system
        self.input_names: tuple[str, ...] = tuple(model.graph.inputs)
        self.output_names: tuple[str, ...] = tuple(system.output_names)
        self.state_names: tuple[str, ...] = tuple(system.state_names)
        self._input_index = {name: i for i, name in enumerate(self.input_names)}
        self._state_index = {name: i for i, name in enumerate(self.state_names)}
        self._defaults = default_inputs(model)
        self.t0 = 0.0
        self.reset(params=params, state=state, inputs=inputs)

    # -- set-up ----------------------------------------------------------------------------------
    def reset(self, params=None, state=None, inputs=None) -> None:
        """Back to t = 0 with the model's parameters after ``params``, the initial states (after
        ``state``: a dict by name or a full array) and the default inputs (after ``inputs``)."""
        model, system = self.model, self.system
        values = model.parameter_values(params)
        x0 = model.initial_state(self.state_names, values)
        p, self._slot_a, self._slot_b = held_parameters(model, system, values)
        if system.law_checks:
            system.check_laws(p)
        self._p = p
        self._x = np.ascontiguousarray(x0, dtype=np.float64).copy()
        if state is not None:
            self._set_state(state)
        self._work = np.zeros(max(int(system._meta["n_work"]), 1))
        self._g = np.zeros(2 * max(len(system.event_names), 1))
        self._y = np.zeros(max(self.system.n_outputs, 1))
        self._u = self._defaults.copy()
        self._write_inputs(self._u)
        if inputs is not None:
            self.set_inputs(inputs)
        self._start, self._step, self._n_log = system.stepper_calls(self._x, self._p, self._work, self._g, self._y)
        self._k = 0
        status, _ = self._start(self.t0)
        if status:
            raise SimulationError(f"{model.name}: at the start: {system.status_message(status)}", time=self.t0,
                                  states=self.state)

    def _set_state(self, state) -> None:
        if isinstance(state, dict):
            for name, value in state.items():
                if name not in self._state_index:
                    raise ModelError(Problem(f"no such state (states: {', '.join(self.state_names) or 'none'})",
                                             f"state '{name}'"))
                self._x[self._state_index[name]] = _number(value, f"state '{name}'")
            return
        a = np.asarray(state, dtype=float).reshape(-1)
        if a.shape[0] != len(self.state_names):
            raise ModelError(Problem(f"has {a.shape[0]} values; the model has {len(self.state_names)} states "
                                     f"({', '.join(self.state_names)})", "state"))
        if not np.all(np.isfinite(a)):
            raise ModelError(Problem("must hold finite numbers", "state"))
        self._x[:] = a

    def _write_inputs(self, u: np.ndarray) -> None:
        self._p[self._slot_a] = u
        self._p[self._slot_b] = u

    def set_inputs(self, inputs) -> None:
        """Set the inputs held over the next host steps: a dict by name (any subset) or an array of
        every input in ``input_names`` order."""
        if isinstance(inputs, dict):
            for name, value in inputs.items():
                index = self._input_index.get(name)
                if index is None:
                    raise ModelError(Problem(f"no such input (inputs: {', '.join(self.input_names) or 'none'})",
                                             f"input '{name}'"))
                self._u[index] = _number(value, f"input '{name}'")
        else:
            u = inputs
            if not (type(u) is np.ndarray and u.dtype == np.float64 and u.ndim == 1):  # the fast path: as given
                try:
                    u = np.asarray(inputs, dtype=float).reshape(-1)
                except (TypeError, ValueError):
                    raise ModelError(Problem(f"must be a dict or an array of numbers, not {inputs!r}",
                                             "inputs")) from None
            if u.shape[0] != len(self.input_names):
                raise ModelError(Problem(f"has {u.shape[0]} values; the model has {len(self.input_names)} inputs "
                                         f"({', '.join(self.input_names) or 'none'})", "inputs"))
            values = u.tolist()   # a few inputs: Python's isfinite beats numpy's per-call overhead
            if not all(map(math.isfinite, values)):
                bad = next(i for i, value in enumerate(values) if not math.isfinite(value))
                raise ModelError(Problem(f"must be a finite number, not {values[bad]!r}",
                                         f"input '{self.input_names[bad]}'"))
            self._u[:] = u
        self._write_inputs(self._u)

    # -- stepping --------------------------------------------------------------------------------
    def step(self, inputs=None):
        """One host step (``substeps`` integration steps) with ``inputs`` held; the outputs at its
        end: a dict for a dict (or None), an array in ``output_names`` order for an array."""
        as_array = inputs is not None and not isinstance(inputs, dict)
        if inputs is not None:
            self.set_inputs(inputs)
        k = self._k
        ta, tb = self.t0 + k * self.host_dt, self.t0 + (k + 1) * self.host_dt
        status, fail_t = self._step(self._code, ta, tb, self.dt)
        if status:
            raise SimulationError(f"{self.model.name}: {self.system.status_message(status)} (host step from "
                                  f"t = {ta:g} s)", time=float(fail_t), states=self.state)
        self._k = k + 1
        y = self._y[:self.system.n_outputs]
        return y.copy() if as_array else dict(zip(self.output_names, y.tolist()))

    # -- views -----------------------------------------------------------------------------------
    @property
    def t(self) -> float:
        """The time [s] after the host steps taken since the reset."""
        return self.t0 + self._k * self.host_dt

    @property
    def steps(self) -> int:
        """Host steps taken since the reset."""
        return self._k

    @property
    def state(self) -> dict[str, float]:
        return dict(zip(self.state_names, self._x.tolist()))

    @property
    def state_array(self) -> np.ndarray:
        return self._x[:len(self.state_names)].copy()

    @property
    def outputs(self) -> dict[str, float]:
        """The outputs at ``t`` (after the reset: at t0)."""
        return dict(zip(self.output_names, self._y[:self.system.n_outputs].tolist()))

    @property
    def inputs(self) -> dict[str, float]:
        return dict(zip(self.input_names, self._u.tolist()))

    @property
    def n_events(self) -> int:
        """Events fired since the reset (the initial ones included)."""
        return int(self._n_log[0])

    def parameter(self, name: str) -> float:
        """A named entry of the run-time parameter vector (a parameter or a discrete variable, as the
        events left it)."""
        names = self.system.parameter_names
        if name not in names or name.startswith(("input:", "table:")):
            raise ModelError(Problem("no such parameter", f"parameter '{name}'"))
        return float(self._p[names.index(name)])

    def __repr__(self) -> str:
        return (f"Stepper({self.model.name!r}, method={self.method!r}, dt={self.dt!r}, substeps={self.substeps}, "
                f"t={self.t!r})")


def held_parameters(model, system, values: dict[str, float]):
    """The run-time parameter vector of ``values`` with every input a constant two-point table (n = 2,
    axis [0, 1], values [v, v]: the generated lookup returns v exactly at any time), and the indices
    of each input's two values ``(p, slot_a, slot_b)`` (input order of the graph; values zero)."""
    from powerbond.graph import Table

    names = tuple(model.graph.inputs)
    held = {name: Table.of(name, (0.0, 1.0), (0.0, 0.0), source="stepper") for name in names}
    p = np.ascontiguousarray(model.runtime_parameters(system, values, inputs=held), dtype=np.float64)
    offsets = [int(p[system.parameter_names.index(f"input:{name}")]) for name in names]
    return p, np.array([off + 3 for off in offsets], dtype=np.intp), np.array([off + 4 for off in offsets], dtype=np.intp)


def default_inputs(model) -> np.ndarray:
    """Each input's value before the host sets one: its model table's value at t = 0."""
    return np.array([_table_at(model.graph.inputs[name], 0.0) for name in model.graph.inputs], dtype=float)


def _table_at(table, t: float) -> float:
    """A 1-D input table's value at ``t`` (linear, clamped), as the generated lookup."""
    axis, values = table.axes[0], table.values
    return float(np.interp(t, axis, values))
