"""The Python backend against the C backend: table lookups, events (location, guards, initial
events, the log, discrete variables in ``p``) and whole runs, which must agree to ~1e-12.

The lookups of ``pyruntime`` are checked against the reference :meth:`Table.__call__` without a
compiler; every comparison with the C backend needs one.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

import powerbond
from powerbond.codegen import compile_program
from powerbond.codegen import compiled as compiled_module
from powerbond.codegen.compile import find_compiler
from powerbond.codegen.compiled import ERR_NONFINITE, INITIAL
from powerbond.codegen.data import table_data
from powerbond.codegen.pyruntime import pb_lookup1, pb_lookup2, pb_lookup2_du, pb_lookup2_duw, pb_lookup2_dw, pb_slope1
from powerbond.codegen.python_backend import python_source
from powerbond.equations.lookup import Lookup1, Lookup2, Lookup2DU, Lookup2DUW, Lookup2DW, Slope1
from powerbond.equations.program import Assign, EventCode, Program
from powerbond.graph import BondGraph, C, I, One, R, Se, Table, Zero, discrete, event
from powerbond.simulation import integrate as integrate_module

needs_cc = pytest.mark.skipif(find_compiler() is None, reason="needs a C compiler")
METHODS = [("rk4", 1e-3), ("euler-si", 1e-3), ("ros2", 1e-3), ("RK45", None)]
TOL = 1e-9
#: Event times: both backends locate a crossing to 1e-13 max(1, |t|) by the same iterations.
EVENT_TOL = 1e-12
t = sp.Symbol("t")


# -- models -------------------------------------------------------------------------------------
def clutch_graph() -> BondGraph:
    """Motor and load on two inertias coupled by a friction clutch (locks at t = 50/19 s)."""
    return BondGraph.from_parts(
        "clutch",
        [Se("motor", "T1"), One("a"), I("J1", inertia="J1v", p0="J1v*w10"), Zero("c"), R("clutch", friction="Tc"),
         One("b"), I("J2", inertia="J2v"), Se("load", "-T2")],
        [("motor", "a"), ("a", "J1"), ("a", "c"), ("c", "clutch"), ("c", "b"), ("b", "J2"), ("load", "b")],
        parameters={"T1": 10, "T2": 2, "J1v": 1, "J2v": 2, "Tc": 20, "w10": 50})


def table_graph() -> BondGraph:
    """A mass pushed by ``gain(t) + map(t, v)`` against a tabulated drag ``drag(v)``."""
    g = BondGraph.from_parts("tables", [Se("push", "gain(t) + map(t, mass.f)"), One("j"), I("mass", inertia="m"),
                                        R("brake", effort="drag(f)")],
                             [("push", "j"), ("j", "mass"), ("j", "brake")], parameters={"m": 2.0})
    g.add_table(Table.of("gain", [0, 1, 2], [0, 10, 0]))
    g.add_table(Table.of("map", [0, 1, 3], [-1, 0, 2, 5], [[0, 1, 2, 3], [1, 0, -1, 2], [2, 2, 0, 1]]))
    g.add_table(Table.of("drag", [-2, -0.5, 0, 1, 4], [-6, -1, 0, 0.5, 3]))
    return g


def counter_graph() -> BondGraph:
    """A damped oscillator counting the zero crossings of its velocity; a guarded event that changes a state."""
    g = BondGraph.from_parts("counter", [I("mass", inertia="m", p0="m*v0"), One("j"), C("spring", compliance="cs"),
                                         R("damp", resistance="b")],
                             [("j", "mass"), ("j", "spring"), ("j", "damp")],
                             parameters={"m": 1.0, "cs": 0.25, "b": 0.05, "v0": 1.0})
    g.add_discrete(discrete("n", 0))
    g.add_event(event("swing", "mass.f", {"n": "n + 1"}, direction="both"))
    g.add_event(event("kick", "spring.q < -0.2", {"mass.p": "mass.p * 1.5", "n": "n + 100"}, guard="n < 300"))
    return g


def bouncing_ball() -> Program:
    """h' = v, v' = -g; bounce (h falling through 0, guard v < 0): v = -e v, n = n + 1; initial: h = h0."""
    h, v, grav, e, h0, n = sp.symbols("h v grav e h0 n")
    acc = sp.Symbol("acc")
    events = (EventCode("start", sp.Integer(0), 0, None, ((h, h0),), initial=True),
              EventCode("bounce", h, -1, v < 0, ((v, -e * v), (n, n + 1))))
    return Program(time=t, states=(h, v), parameters=(grav, e, h0, n), steps=(Assign(acc, -grav),),
                   derivatives=(v, acc), outputs=(h, v, n), jacobian=((0, 1, sp.Integer(1)),),
                   state_names=("h", "v"), output_names=("h", "v", "n"),
                   parameter_names=("grav", "e", "h0", "n"), events=events, discrete_names=("n",))


def both(graph_or_program, key):
    if isinstance(graph_or_program, Program):
        return {be: compile_program(graph_or_program, key=f"{key}-{be}", backend=be) for be in ("c", "python")}
    model = powerbond.Model(graph_or_program)
    return {be: model.compiled(backend=be) for be in ("c", "python")}


def assert_same_events(a, b):
    assert [name for _, name in a] == [name for _, name in b]
    np.testing.assert_allclose([tm for tm, _ in a], [tm for tm, _ in b], rtol=EVENT_TOL, atol=EVENT_TOL)


def assert_same_run(c, py):
    assert (c.success, py.success) == (True, True)
    np.testing.assert_array_equal(c.t, py.t)
    np.testing.assert_allclose(py.states, c.states, rtol=0, atol=TOL)
    np.testing.assert_allclose(py.outputs, c.outputs, rtol=0, atol=TOL)
    assert_same_events(c.events, py.events)


# -- lookups (pure Python, against the reference Table) ------------------------------------------
TABLE1 = Table.of("t1", [-1.0, 0.0, 0.5, 2.0], [3.0, -1.0, 4.0, 4.5])
TABLE2 = Table.of("t2", [0.0, 1.0, 3.0], [-1.0, 0.0, 2.0, 5.0], [[0, 1, 2, 3], [1, 0, -1, 2], [2, 2, 0, 1]])


def packed(*tables):
    """A parameter vector ``[off_1, …, data…]`` as codegen/data.py lays it out."""
    head, data = [], []
    for table in tables:
        head.append(float(len(tables) + len(data)))
        data += table_data(table.axes, table.values)
    return head + data


def test_lookup1_matches_the_reference_table():
    p = [7.5] + packed(TABLE1)  # offset 1.0 sits in p[1], the data after it
    p[1] = 2.0
    for u in np.linspace(-3, 4, 141).tolist() + [-1.0, 0.0, 0.5, 2.0]:
        assert pb_lookup1(p, p[1], u) == pytest.approx(TABLE1(u), abs=1e-14)
    assert pb_lookup1(p, 2.0, -1e300) == 3.0 and pb_lookup1(p, 2.0, math.inf) == 4.5
    assert math.isnan(pb_lookup1(p, 2.0, math.nan))


def test_slope1_is_the_cell_slope_and_zero_outside():
    p = packed(TABLE1)
    off = p[0]
    assert pb_slope1(p, off, -0.5) == pytest.approx(-4.0)
    assert pb_slope1(p, off, 0.25) == pytest.approx(10.0)
    assert pb_slope1(p, off, 1.0) == pytest.approx(0.5 / 1.5)
    assert pb_slope1(p, off, -1.0) == pytest.approx(-4.0)  # at the first point: inside, its cell
    assert pb_slope1(p, off, 0.0) == pytest.approx(10.0)  # a grid point: the cell to its right
    assert pb_slope1(p, off, 2.0) == 0.0 and pb_slope1(p, off, 5.0) == 0.0 and pb_slope1(p, off, -2.0) == 0.0
    for u in np.linspace(-0.95, 1.95, 30):
        h = 1e-7
        if all(abs(u - a) > 2 * h for a in TABLE1.axes[0]):
            fd = (pb_lookup1(p, off, u + h) - pb_lookup1(p, off, u - h)) / (2 * h)
            assert pb_slope1(p, off, u) == pytest.approx(fd, rel=1e-6)


def test_lookup2_and_its_derivatives():
    p = packed(TABLE1, TABLE2)
    off = p[1]
    rng = np.random.default_rng(3)
    for u, w in rng.uniform([-1, -2], [4, 6], size=(200, 2)).tolist() + [(0.0, -1.0), (1.0, 2.0), (3.0, 5.0)]:
        assert pb_lookup2(p, off, u, w) == pytest.approx(TABLE2(u, w), abs=1e-13)
        h = 1e-6
        inside_u = 0 < u < 3 and all(abs(u - a) > 2 * h for a in TABLE2.axes[0])
        inside_w = -1 < w < 5 and all(abs(w - a) > 2 * h for a in TABLE2.axes[1])
        du = (pb_lookup2(p, off, u + h, w) - pb_lookup2(p, off, u - h, w)) / (2 * h)
        dw = (pb_lookup2(p, off, u, w + h) - pb_lookup2(p, off, u, w - h)) / (2 * h)
        if inside_u:
            assert pb_lookup2_du(p, off, u, w) == pytest.approx(du, rel=1e-6, abs=1e-8)
        elif not 0 <= u <= 3 or u == 3:
            assert pb_lookup2_du(p, off, u, w) == 0.0
        if inside_w:
            assert pb_lookup2_dw(p, off, u, w) == pytest.approx(dw, rel=1e-6, abs=1e-8)
        if inside_u and inside_w:
            duw = (pb_lookup2_du(p, off, u, w + h) - pb_lookup2_du(p, off, u, w - h)) / (2 * h)
            assert pb_lookup2_duw(p, off, u, w) == pytest.approx(duw, rel=1e-6, abs=1e-8)
        if not (0 <= u < 3 and -1 <= w < 5):
            assert pb_lookup2_duw(p, off, u, w) == 0.0
    assert math.isnan(pb_lookup2(p, off, math.nan, 1.0)) and math.isnan(pb_lookup2(p, off, 1.0, math.nan))


def test_generated_source_holds_no_model_text():
    """Event and table names never reach the generated source: lookups are offsets into p."""
    source = python_source(powerbond.Model(table_graph()).equations().program)
    assert "pb_lookup2(p, " in source and "pb_slope1(p, " in source
    for word in ("gain", "map", "drag", "brake", "mass", "push"):
        assert word not in source
    source = python_source(powerbond.Model(counter_graph()).equations().program)
    assert "def events(t, x, p, g, work):" in source and "def event_apply(k, t, x, p, work):" in source
    for word in ("swing", "kick", "mass", "spring"):
        assert word not in source


# -- the same numbers as C -----------------------------------------------------------------------
def lookup_program() -> Program:
    u, w, o1, o2 = sp.symbols("u w o1 o2")
    outs = (Lookup1(u, o1), Slope1(u, o1), Lookup2(u, w, o2), Lookup2DU(u, w, o2), Lookup2DW(u, w, o2),
            Lookup2DUW(u, w, o2))
    return Program(time=t, states=(u,), parameters=(w, o1, o2), steps=(), derivatives=(sp.Integer(0),),
                   outputs=outs, parameter_names=("w", "table:t1", "table:t2"))


@needs_cc
def test_lookups_are_bit_identical_to_c():
    systems = both(lookup_program(), "lookups")
    data1, data2 = table_data(TABLE1.axes, TABLE1.values), table_data(TABLE2.axes, TABLE2.values)
    special = [-math.inf, -5.0, -1.0, -0.5, 0.0, 0.25, 0.5, 1.0, 2.0, 3.0, 5.0, math.inf, math.nan]
    points = [(a, b) for a in special for b in special]
    points += np.random.default_rng(5).uniform(-2, 6, size=(100, 2)).tolist()
    for u, w in points:
        p = np.array([w, 3.0, 3.0 + len(data1)] + data1 + data2)
        got = {be: s.outputs(0.0, [u], p) for be, s in systems.items()}
        np.testing.assert_array_equal(got["python"], got["c"], err_msg=f"u={u}, w={w}")


@needs_cc
@pytest.mark.parametrize("method,dt", METHODS)
def test_clutch_locks_at_the_same_time(method, dt):
    model = powerbond.Model(clutch_graph())
    runs = {be: model.simulate(10, method=method, dt=dt, output_dt=0.01, backend=be) for be in ("c", "python")}
    c, py = runs["c"], runs["python"]
    assert_same_run(c, py)
    assert [name for _, name in py.events] == ["clutch.start", "clutch.lock"]
    (lock,) = py.event_times("clutch.lock")
    assert lock == pytest.approx(50 / 19, abs=1e-9)  # J1 w1' = T1 - Tc, J2 w2' = Tc - T2 until w1 = w2
    w1, w2 = py["J1.p"] / 1.0, py["J2.p"] / 2.0
    slipping = py.t < lock - 0.01
    np.testing.assert_allclose(w1[slipping], 50 - 10 * py.t[slipping], atol=1e-9)
    np.testing.assert_allclose(w2[slipping], 9 * py.t[slipping], atol=1e-9)
    after = py.t > lock + 0.01
    np.testing.assert_allclose(w1[after], 450 / 19 + 8 / 3 * (py.t[after] - lock), atol=1e-8)
    np.testing.assert_allclose(w2[after], w1[after], atol=1e-8)
    assert np.all(py["clutch.stuck"][after] == 1.0) and np.all(py["clutch.stuck"][slipping] == 0.0)


@needs_cc
@pytest.mark.parametrize("method,dt", METHODS)
def test_counter_events_agree(method, dt):
    model = powerbond.Model(counter_graph())
    runs = {be: model.simulate(12, method=method, dt=dt, output_dt=0.01, backend=be) for be in ("c", "python")}
    c, py = runs["c"], runs["python"]
    assert_same_run(c, py)
    names = [name for _, name in py.events]
    turns, kicks = names.count("swing"), names.count("kick")
    assert turns >= 6 and kicks == 3  # the guard n < 300 stops the kicks after the third
    assert py["n"][-1] == turns + 100 * kicks
    np.testing.assert_array_equal(np.diff(py.event_times("swing")) > 0, True)


@needs_cc
@pytest.mark.parametrize("method", ["rk4", "euler-si", "ros2"])
def test_tables_in_a_fixed_step_run(method):
    model = powerbond.Model(table_graph())
    systems = {be: model.compiled(backend=be) for be in ("c", "python")}
    values = model.parameter_values()
    stops = np.linspace(0.0, 3.0, 301)
    flags = np.ones_like(stops, dtype=np.int32)
    runs = {}
    for be, system in systems.items():
        x0 = model.initial_state(system.state_names, values)
        p = model.runtime_parameters(system, values, {})
        assert len(p) > system.n_parameters  # the tables' data follow the named parameters
        runs[be] = system.integrate_fixed(method, stops, flags, x0, p, 1e-3)
        rng = np.random.default_rng(1)
        for tv, xv in zip(rng.uniform(-1, 4, 20), rng.uniform(-5, 5, 20)):
            other = systems["c"]
            for call in ("rhs", "outputs", "jacobian"):
                np.testing.assert_allclose(getattr(system, call)(tv, [xv], p), getattr(other, call)(tv, [xv], p),
                                           rtol=1e-13, atol=1e-13)
    c, py = runs["c"], runs["python"]
    assert (c.status, py.status) == (0, 0) and c.n_written == py.n_written == len(stops)
    np.testing.assert_allclose(py.out_x, c.out_x, rtol=0, atol=TOL)
    np.testing.assert_allclose(py.out_y, c.out_y, rtol=0, atol=TOL)
    assert np.ptp(c.out_x) > 1.0  # the tables did push the mass


@needs_cc
def test_tables_with_a_scipy_method():
    # integrate() checks len(params) == n_parameters, which rejects the tables' data appended to the
    # parameter vector, so this drives its RK45 loop (_scipy) directly.
    model = powerbond.Model(table_graph())
    values = model.parameter_values()
    runs = {}
    for be in ("c", "python"):
        system = model.compiled(backend=be)
        x0 = model.initial_state(system.state_names, values)
        p = model.runtime_parameters(system, values, {})
        times = integrate_module.output_times(0.0, 3.0, 0.01)
        runs[be] = integrate_module._scipy(system, "RK45", times, np.empty(0), x0, p, rtol=1e-8, atol=1e-10,
                                           max_step=math.inf)
    c, py = runs["c"], runs["python"]
    assert c.success and py.success
    np.testing.assert_allclose(py.x, c.x, rtol=0, atol=TOL)
    np.testing.assert_allclose(py.y, c.y, rtol=0, atol=TOL)


@needs_cc
@pytest.mark.parametrize("method,dt", [("rk4", 1e-3), ("euler-si", 1e-3), ("RK45", 0.01)])
def test_bouncing_ball_with_an_initial_event(method, dt):
    # RK45 needs a largest step: the guard v < 0 is tested at the step's start, and an unbounded
    # step on this exactly quadratic path jumps from the rising branch through the floor
    systems = both(bouncing_ball(), "ball")
    p = np.array([9.81, 0.8, 2.0, 0.0])
    runs = {be: integrate_module.integrate(s, x0=[0.0, 0.0], params=p, t_end=4.0, method=method, dt=dt,
                                           output_dt=0.01, rtol=1e-9, atol=1e-12) for be, s in systems.items()}
    c, py = runs["c"], runs["python"]
    assert c.success and py.success
    np.testing.assert_allclose(py.x, c.x, rtol=0, atol=TOL)
    np.testing.assert_allclose(py.y, c.y, rtol=0, atol=TOL)
    assert_same_events(c.events, py.events)
    names = [name for _, name in py.events]
    assert names[0] == "start" and py.events[0][0] == 0.0 and py.x[0, 0] == 2.0
    first = math.sqrt(2 * 2.0 / 9.81)
    assert py.events[1][0] == pytest.approx(first, abs=1e-2 if method == "euler-si" else 1e-9)
    assert py.y[-1, 2] == names.count("bounce") >= 3


@needs_cc
def test_fixed_run_log_parameters_and_counts(monkeypatch):
    """The log keeps its capacity's worth and counts all; p ends with the discrete values."""
    monkeypatch.setattr(compiled_module, "LOG_CAPACITY", 3)
    systems = both(bouncing_ball(), "ball")
    stops = np.linspace(0.0, 4.0, 41)
    runs = {be: s.integrate_fixed("rk4", stops, np.ones(41, dtype=np.int32), [0.0, 0.0], [9.81, 0.8, 2.0, 0.0], 1e-3)
            for be, s in systems.items()}
    c, py = runs["c"], runs["python"]
    assert py.n_events == c.n_events > 3
    assert len(py.event_times) == len(c.event_times) == 3
    np.testing.assert_allclose(py.event_times, c.event_times, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(py.event_indices, c.event_indices)
    np.testing.assert_array_equal(py.final_parameters, c.final_parameters)
    assert py.final_parameters[3] == py.n_events - 1  # every bounce counted; the initial event not


@needs_cc
def test_events_and_apply_event_agree():
    for graph in (counter_graph(), clutch_graph()):
        model = powerbond.Model(graph)
        systems = {be: model.compiled(backend=be) for be in ("c", "python")}
        assert systems["python"].event_directions == systems["c"].event_directions
        values = model.parameter_values()
        rng = np.random.default_rng(7)
        for _ in range(20):
            x = rng.uniform(-3, 3, systems["c"].n_states)
            p = model.runtime_parameters(systems["c"], values, {})
            for k in range(len(systems["c"].event_names)):
                got = {}
                for be, system in systems.items():
                    g, guard = system.events(0.3, x, p)
                    xx, pp = x.copy(), p.copy()
                    system.apply_event(k, 0.3, xx, pp)
                    got[be] = (g, guard, xx, pp)
                for a, b in zip(got["python"], got["c"]):
                    np.testing.assert_array_equal(a, b)


def failing_program() -> Program:
    """x' = 1; when x crosses 0.5: grow (x = big x, a blow-up for big = 1e200), then (q = 0) x = 1 / q."""
    x, big, q, n = sp.symbols("x big q n")
    events = (EventCode("grow", x - 0.5, 1, sp.Ne(q, 1), ((x, big * x), (n, n + 1))),
              EventCode("split", x - 0.5, 1, sp.Eq(q, 0), ((x, 1 / q),)))
    return Program(time=t, states=(x,), parameters=(big, q, n), steps=(), derivatives=(sp.Integer(1),),
                   outputs=(x,), parameter_names=("big", "q", "n"), events=events, discrete_names=("n",))


@needs_cc
@pytest.mark.parametrize("params,status", [([1e200, 2.0, 0.0], ERR_NONFINITE), ([2.0, 0.0, 0.0], ERR_NONFINITE),
                                           ([2.0, 3.0, 0.0], 0), ([2.0, 1.0, 0.0], 0)])
def test_failures_after_an_event_agree(params, status):
    systems = both(failing_program(), "failing")
    stops = np.linspace(0.0, 1.0, 11)
    runs = {be: s.integrate_fixed("rk4", stops, np.ones(11, dtype=np.int32), [0.0], params, 0.01)
            for be, s in systems.items()}
    c, py = runs["c"], runs["python"]
    assert py.status == c.status == status
    assert (py.n_written, py.n_events) == (c.n_written, c.n_events)
    assert py.fail_time == c.fail_time
    np.testing.assert_array_equal(py.event_times, c.event_times)
    np.testing.assert_array_equal(py.final_parameters, c.final_parameters)
    if status:
        # the state an event assignment blew up: 1/0 is inf in C, NaN in Python (an arithmetic error)
        np.testing.assert_array_equal(np.abs(py.fail_state) < 1e150, np.abs(c.fail_state) < 1e150)
        finite = np.isfinite(c.fail_state)
        np.testing.assert_array_equal(py.fail_state[finite], c.fail_state[finite])
    else:
        np.testing.assert_array_equal(py.out_x, c.out_x)
        assert c.n_events == (1 if params[1] != 1.0 else 0)


def test_initial_direction_code():
    assert INITIAL == 2
    source = python_source(bouncing_ball())
    assert "EVENT_DIRECTIONS = (2, -1)" in source


def test_lu_solve_with_two_row_swaps():
    from powerbond.codegen.pyruntime import _lu, _lu_solve

    A = [[1.0, 2.0, 3.0], [4.0, 1.0, 1.0], [2.0, 8.0, 1.0]]  # pivots: row 1 at step 0, then row 2 at step 1
    b = [1.0, 2.0, 3.0]
    LU = [row[:] for row in A]
    piv = _lu(LU, 0.0)
    np.testing.assert_allclose(_lu_solve(LU, piv, b[:]), np.linalg.solve(A, b), rtol=1e-12)


def test_the_semi_implicit_euler_of_the_half_car_converges_to_the_lsoda_solution():
    """Four states: the step's LU solve pivots twice (a wrong solve blew this up to 1e149)."""
    import powerbond

    model = powerbond.load("examples/half_car.yaml")
    for backend, t_end, dt in (("c", 2.0, 1e-5), ("python", 0.3, 1e-4)):
        reference = model.simulate(t_end, method="LSODA", output_dt=0.01, rtol=1e-10, atol=1e-12)
        run = model.simulate(t_end, method="euler-si", dt=dt, output_dt=0.01, backend=backend)
        scale = np.max(np.abs(reference["body.f"]))
        assert np.max(np.abs(run["body.f"] - reference["body.f"])) < 2e-2 * scale
