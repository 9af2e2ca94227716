"""Model-file sections tables, inputs, signals, discrete and events; CSV files; ``simulate --input``.

Loading only (no simulation): the right objects with the right data, and every bad input a
ModelError naming its table, input, signal, variable or event with its line in the model file.
"""

from pathlib import Path

import pytest
from click.testing import CliRunner

from powerbond.cli import main
from powerbond.errors import ModelError
from powerbond.expr import Number, parse
from powerbond.graph import BondGraph, Table
from powerbond.modelfile import load_graph, loads_graph
from powerbond.modelfile.csv_input import read_column, read_curve, read_grid
from powerbond.modelfile.loader import Build
from powerbond.modelfile.signal_sections import inputs_section, tables_section
from powerbond.modelfile.yaml_nodes import compose

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

BASE = """\
parameters:
  m: 2
  v_up: 3
elements:
  push: {type: Se, effort: "10*sin(t)"}
  j:    {type: 1}
  mass: {type: I, inertia: m}
bonds:
  - [push, j]
  - [j, mass]
"""


def line_of(text: str, fragment: str) -> int:
    return next(number for number, line in enumerate(text.splitlines(), start=1) if fragment in line)


def problems_of(text: str) -> ModelError:
    with pytest.raises(ModelError) as caught:
        loads_graph(text)
    return caught.value


def one_problem(text: str, fragment: str):
    """The only problem of ``text``, which must be on the line containing ``fragment``."""
    error = problems_of(text)
    assert len(error.problems) == 1, str(error)
    (problem,) = error.problems
    assert problem.line == line_of(text, fragment), str(error)
    return problem


@pytest.fixture
def here(tmp_path, monkeypatch):
    """A working directory for model and CSV files (relative paths resolve here, with or without base_dir)."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


# -- tables -----------------------------------------------------------------------------------
TABLES = BASE + """\
tables:
  drag: {x: [0, 10, 20], values: [0, 40, 160]}
  torque:
    x: [1000, 2000]
    y: [0, 1]
    values:
      - [0, 90]
      - [0, 110]
signals:
  force: drag(mass.f) + torque(1500, 0.5)
"""


def test_inline_tables_and_their_calls():
    graph, _ = loads_graph(TABLES)
    drag, torque = graph.tables["drag"], graph.tables["torque"]
    assert drag == Table("drag", ((0.0, 10.0, 20.0),), (0.0, 40.0, 160.0), line=line_of(TABLES, "drag:"))
    assert torque.axes == ((1000.0, 2000.0), (0.0, 1.0)) and torque.values == (0.0, 90.0, 0.0, 110.0)
    assert torque.line == line_of(TABLES, "torque:") and torque.dims == 2
    assert graph.table_arities() == {"drag": 1, "torque": 2}
    assert graph.signals["force"].expr == parse("drag(mass.f) + torque(1500, 0.5)")
    assert graph.problems() == []


def test_reference_interpolation_clamps_outside_the_range():
    graph, _ = loads_graph(TABLES)
    drag, torque = graph.tables["drag"], graph.tables["torque"]
    assert [drag(u) for u in (-5, 0, 5, 10, 15, 20, 25)] == pytest.approx([0, 0, 20, 40, 100, 160, 160])
    assert torque(1500, 0.5) == pytest.approx(50.0)     # (0 + 90 + 0 + 110) / 4
    assert torque(1250, 1) == pytest.approx(95.0)       # 90 + 0.25 * 20
    assert torque(500, 2) == pytest.approx(90.0)        # clamped to (1000, 1)
    assert torque(3000, -1) == pytest.approx(0.0)       # clamped to (2000, 0)
    assert torque(1500, 5) == pytest.approx(100.0)      # clamped to y = 1


def test_tables_can_be_called_by_element_laws():
    text = TABLES.replace('effort: "10*sin(t)"', 'effort: "drag(t) + torque(t, mass.f)"')
    graph, _ = loads_graph(text)
    assert graph.elements["push"].laws["effort"] == parse("drag(t) + torque(t, mass.f)")


def test_a_table_called_with_the_wrong_number_of_arguments():
    text = TABLES.replace("torque(1500, 0.5)", "torque(1500)")
    problem = one_problem(text, "force:")
    assert problem.where == "signal 'force'" and "torque() takes 2 arguments, got 1" in problem.message


@pytest.mark.parametrize("body, fragment, where, message", [
    ("  drag: {x: [0, 10, 20], values: [0, forty, 160]}\n", "drag:", "table 'drag'",
     "values: item 2 is text ('forty'), not a number"),
    ("  drag:\n    x: [0, 10, 20]\n    values: [0, .nan, 160]\n", "values:", "table 'drag'",
     "values: item 2 is .nan, not a finite number"),
    ("  drag:\n    x: [0, .inf]\n    values: [0, 1]\n", "x:", "table 'drag'", "x: item 2 is .inf, not a finite number"),
    ("  drag:\n    x:\n      - 0\n      - true\n    values: [0, 1]\n", "- true", "table 'drag'",
     "x: item 2 is a boolean (true), not a number"),
    ("  drag: {x: 5, values: [0, 1]}\n", "drag:", "table 'drag'", "x must be a list of numbers, not a number (5)"),
    ("  drag: {x: [0, 10], vals: [0, 40]}\n", "drag:", "table 'drag'",
     "unknown key 'vals' (allowed: x, y, values, file, column, grid)"),
    ("  drag: {x: [0, 10]}\n", "drag:", "table 'drag'", "needs values"),
    ("  drag: [0, 10]\n", "drag:", "table 'drag'", "must be a mapping"),
    ("  drag: {x: [0, 1], values: [[0, 1], [2, 3]]}\n", "drag:", "table 'drag'", "a 2-D table needs y: too"),
    ("  drag: {x: [0, 1], values: [0, 1], file: d.csv}\n", "drag:", "table 'drag'",
     "either inline (x, values) or in a file, not both"),
    ("  drag: {x: [0, 1], values: [0, 1], column: b}\n", "drag:", "table 'drag'", "'column' goes with file:"),
    ("  map:\n    x: [0, 1]\n    y: [0, 1, 2]\n    values:\n      - [0, 1, 2]\n      - [3, 4]\n", "- [3, 4]",
     "table 'map'", "values row 2 has 2 numbers for 3 y values"),
    ("  map:\n    x: [0, 1, 2]\n    y: [0, 1]\n    values:\n      - [0, 1]\n      - [3, 4]\n", "values:",
     "table 'map'", "values has 2 rows for 3 x values"),
    ("  map: {x: [0, 1], y: [0, 1], values: [0, 1, 2, 3]}\n", "map:", "table 'map'",
     "with y, values is a list of rows"),
    ("  map: {x: [0, 1], y: [0, 1], values: [[0, a], [2, 3]]}\n", "map:", "table 'map'",
     "values row 1: item 2 is text ('a'), not a number"),
    # the graph's own checks: an axis that does not increase, a short axis
    ("  drag: {x: [0, 10, 10], values: [0, 1, 2]}\n", "drag:", "table 'drag'", "the axis must increase strictly"),
    ("  drag: {x: [0], values: [0]}\n", "drag:", "table 'drag'", "needs at least two points"),
    ("  drag: {x: [0, 1, 2], values: [0, 1]}\n", "drag:", "table 'drag'", "has 2 values for a 3 grid"),
])
def test_bad_inline_tables(body, fragment, where, message):
    text = BASE + "tables:\n" + body
    problem = one_problem(text, fragment)
    assert problem.where == where and message in problem.message, problem


def test_every_bad_table_is_reported_at_once_and_a_broken_table_still_resolves():
    text = BASE.replace('"10*sin(t)"', '"drag(t) + map(t, 1)"') + (
        "tables:\n  drag: {x: [0, a], values: [0, 1]}\n  map: {x: [0, 1], y: [0, 1], values: [[0, 1], [b, 3]]}\n")
    error = problems_of(text)
    assert [(p.line, p.where) for p in error.problems] == [(line_of(text, "drag:"), "table 'drag'"),
                                                           (line_of(text, "map:"), "table 'map'")]
    assert "unknown function" not in str(error)


def test_tables_section_of_the_wrong_shape():
    problem = one_problem(BASE + "tables: [drag]\n", "tables:")
    assert problem.where == "section 'tables'" and "must be a mapping" in problem.message


def test_duplicate_table():
    text = BASE + "tables:\n  drag: {x: [0, 1], values: [0, 1]}\n  drag: {x: [0, 1], values: [0, 2]}\n"
    error = problems_of(text)
    assert "line 13: table 'drag': declared twice (first on line 12)" in str(error)


def test_tables_from_csv_files(here):
    (here / "curve.csv").write_text("speed,torque,power\n0,150,0\n3000,180,56\n")
    (here / "single.csv").write_text("x, y\n0, 1\n\n2, 5\n")
    (here / "grid.csv").write_text("rpm\\load,0,0.5,1\n1000,10,50,90\n2000,12,60,110\n")
    text = BASE + ("tables:\n  curve: {file: curve.csv, column: power}\n  single: {file: single.csv}\n"
                   "  engine: {file: grid.csv, grid: true}\n")
    graph, _ = loads_graph(text)
    curve, single, engine = graph.tables["curve"], graph.tables["single"], graph.tables["engine"]
    assert curve.axes == ((0.0, 3000.0),) and curve.values == (0.0, 56.0) and curve.source == "curve.csv:power"
    assert single.axes == ((0.0, 2.0),) and single.values == (1.0, 5.0) and single.line == line_of(text, "single:")
    assert engine.axes == ((1000.0, 2000.0), (0.0, 0.5, 1.0))
    assert engine.values == (10.0, 50.0, 90.0, 12.0, 60.0, 110.0) and engine.source == "grid.csv"
    assert engine(1500, 0.75) == pytest.approx((70 + 85) / 2)


@pytest.mark.parametrize("files, entry, message", [
    ({}, "{file: none.csv}", "cannot read none.csv: no such file"),
    ({"c.csv": "a,b,c\n0,1,2\n1,2,3\n"}, "{file: c.csv}", "c.csv has 2 value columns (b, c): choose one with column:"),
    ({"c.csv": "a,b\n0,1\n1,2\n"}, "{file: c.csv, column: z}", "'z' is not a column of c.csv (columns: a, b)"),
    ({"c.csv": "a,b\n0,1\n1,2\n"}, "{file: c.csv, column: a}", "'a' is the axis (the first column) of c.csv"),
    ({"c.csv": "a\n0\n1\n"}, "{file: c.csv}", "c.csv needs two columns, the axis and the values; it has 1"),
    ({"c.csv": "a,b\n0,1\n0,2\n"}, "{file: c.csv}", "c.csv, line 3: the axis (column 'a') must increase strictly: 0 then 0"),
    ({"c.csv": "a,b\n0,1\n"}, "{file: c.csv}", "c.csv needs at least two lines of data, it has 1"),
    ({"c.csv": ""}, "{file: c.csv}", "c.csv is empty"),
    ({"c.csv": "a,b\n0,1\n1,x\n2,y\n"}, "{file: c.csv}",
     "c.csv, line 3, column 'b': a value is 'x', not a number (and 1 more such cell)"),
    ({"g.csv": "k,0,1\n0,1,2\n1,3\n"}, "{file: g.csv, grid: true}", "g.csv, line 3, column 3: a value is empty"),
    ({"g.csv": "k,0,0\n0,1,2\n1,3,4\n"}, "{file: g.csv, grid: true}",
     "g.csv, line 1, columns 2 and 3: the y axis (first line) must increase strictly: 0 then 0"),
    ({"g.csv": "k,0,a\n0,1,2\n1,3,4\n"}, "{file: g.csv, grid: true}", "g.csv, line 1, column 3: y is 'a', not a number"),
    ({"g.csv": "k,0,1\n1,1,2\n0,3,4\n"}, "{file: g.csv, grid: true}",
     "g.csv, line 3: the x axis (first column) must increase strictly: 1 then 0"),
    ({"g.csv": "k,0\n0,1\n1,3\n"}, "{file: g.csv, grid: true}", "a grid needs at least two y values"),
    ({"g.csv": "k,0,1\n0,1,2\n"}, "{file: g.csv, grid: true, column: b}", "a grid (grid: true) has no column"),
    ({}, "{file: g.csv, grid: yes please}", "grid must be true or false"),
    ({}, "{file: [g.csv]}", "file must be text, not a list"),
])
def test_bad_table_files(here, files, entry, message):
    for name, content in files.items():
        (here / name).write_text(content)
    text = BASE + f"tables:\n  tab: {entry}\n"
    error = problems_of(text)
    assert any(p.where == "table 'tab'" and p.line == line_of(text, "tab:") and message in p.message
               for p in error.problems), str(error)


def test_table_files_are_read_from_the_model_files_directory(tmp_path):
    (tmp_path / "curve.csv").write_text("u,v\n0,1\n1,3\n")
    root, problems = compose("curve: {file: curve.csv}\n")
    assert problems == []
    build = Build(BondGraph())
    build.base_dir = tmp_path  # the loader's field; the current directory is used where it is missing
    tables_section(root, build)
    assert build.problems == [] and build.graph.tables["curve"].values == (1.0, 3.0)
    assert build.functions == {"curve": 1}


# -- inputs -----------------------------------------------------------------------------------
def test_inputs_from_csv(here):
    (here / "trace.csv").write_text("t,speed,load\n0,0,1\n0.5,2.5,1\n1,4,2\n")
    (here / "timed.csv").write_text("clock,Time,speed\n5,0,1\n4,1,2\n")
    (here / "plain.csv").write_text("s,speed\n0,1\n2,3\n")
    text = BASE + ("inputs:\n  v_ref: {file: trace.csv, column: speed}\n  load: {file: trace.csv, column: load}\n"
                   "  by_clock: {file: timed.csv, column: speed, time: Time}\n  auto: {file: timed.csv, column: speed}\n"
                   "  first: {file: plain.csv, column: speed}\n"
                   "signals:\n  error: v_ref - mass.f\n")
    graph, _ = loads_graph(text)
    v_ref = graph.inputs["v_ref"]
    assert v_ref == Table("v_ref", ((0.0, 0.5, 1.0),), (0.0, 2.5, 4.0), line=line_of(text, "v_ref:"),
                          source="trace.csv:speed")
    assert graph.inputs["load"].values == (1.0, 1.0, 2.0)
    assert graph.inputs["by_clock"].axes == ((0.0, 1.0),)
    assert graph.inputs["auto"].axes == ((0.0, 1.0),)   # "Time" is taken as the time column
    assert graph.inputs["first"].axes == ((0.0, 2.0),)  # no t / time column: the first column
    assert v_ref(-1) == 0.0 and v_ref(0.75) == pytest.approx(3.25) and v_ref(9) == 4.0
    assert graph.problems() == []


@pytest.mark.parametrize("csv, entry, message", [
    (None, "{file: none.csv, column: speed}", "cannot read none.csv: no such file"),
    ("t,speed\n0,1\n1,2\n", "{file: trace.csv, column: sped}", "trace.csv has no column 'sped' (columns: t, speed)"),
    ("t,speed\n0,1\n1,2\n", "{file: trace.csv, column: speed, time: clock}",
     "trace.csv has no time column 'clock' (columns: t, speed)"),
    ("t,speed\n0,1\n1,2\n", "{file: trace.csv, column: t}", "'t' is the time column of trace.csv"),
    ("t,speed\n0,1\n1,2\n1,3\n", "{file: trace.csv, column: speed}",
     "trace.csv, line 4: time (column 't') must increase strictly: 1 then 1"),
    ("t,speed\n0,1\n2,2\n\n1,3\n", "{file: trace.csv, column: speed}",
     "trace.csv, line 5: time (column 't') must increase strictly: 2 then 1"),
    ("t,speed\n0,1\n1,fast\n", "{file: trace.csv, column: speed}",
     "trace.csv, line 3, column 'speed': a value is 'fast', not a number"),
    ("t,speed\n0,1\n1,nan\n", "{file: trace.csv, column: speed}",
     "trace.csv, line 3, column 'speed': a value is 'nan', not a finite number"),
    ("t,speed\n0,1\n1,\n", "{file: trace.csv, column: speed}", "trace.csv, line 3, column 'speed': a value is empty"),
    ("t,speed\nzero,1\n1,2\n", "{file: trace.csv, column: speed}",
     "trace.csv, line 2, column 't': time is 'zero', not a number"),
    ("t,speed\n0,1\n", "{file: trace.csv, column: speed}", "trace.csv needs at least two lines of data, it has 1"),
    ("t,speed\n", "{file: trace.csv, column: speed}", "trace.csv needs at least two lines of data, it has 0"),
    ("", "{file: trace.csv, column: speed}", "trace.csv is empty"),
    ("t,speed\n0,1\n1,2,3\n", "{file: trace.csv, column: speed}", "trace.csv is not a readable CSV file"),
    ("t,speed\n0,1\n1,2\n", "{file: trace.csv}", "needs column"),
    ("t,speed\n0,1\n1,2\n", "{file: trace.csv, column: speed, unit: m/s}",
     "unknown key 'unit' (allowed: file, column, time, t, values)"),
    ("t,speed\n0,1\n1,2\n", "{file: trace.csv, column: [speed]}", "column must be text, not a list"),
    ("t,speed\n0,1\n1,2\n", "trace.csv", "must be a mapping {file: trace.csv, column: NAME}"),
])
def test_bad_inputs(here, csv, entry, message):
    if csv is not None:
        (here / "trace.csv").write_text(csv)
    text = BASE + f"inputs:\n  v_ref: {entry}\nsignals:\n  error: v_ref - mass.f\n"
    problem = one_problem(text, "v_ref:")
    assert problem.where == "input 'v_ref'" and message in problem.message, problem


def test_all_problems_of_a_csv_file_at_once(here):
    (here / "trace.csv").write_text("t,speed\n0,1\n0,x\n")
    error = problems_of(BASE + "inputs:\n  v_ref: {file: trace.csv, column: speed}\n")
    assert len(error.problems) == 2 and all(p.line == 12 for p in error.problems)
    assert "a value is 'x'" in str(error) and "must increase strictly: 0 then 0" in str(error)


def test_input_files_are_read_from_the_model_files_directory(tmp_path):
    (tmp_path / "trace.csv").write_text("time,speed\n0,1\n1,3\n")
    root, _ = compose("v_ref: {file: trace.csv, column: speed}\n")
    build = Build(BondGraph())
    build.base_dir = tmp_path
    inputs_section(root, build)
    assert build.problems == [] and build.graph.inputs["v_ref"].values == (1.0, 3.0)


def test_csv_files_next_to_the_model_file(tmp_path, monkeypatch):
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "trace.csv").write_text("t,speed\n0,1\n1,3\n")
    (tmp_path / "models" / "curve.csv").write_text("u,v\n0,2\n1,4\n")
    model = tmp_path / "models" / "m.yaml"
    model.write_text(BASE + "tables:\n  curve: {file: curve.csv}\ninputs:\n  v_ref: {file: trace.csv, column: speed}\n")
    monkeypatch.chdir(tmp_path)
    graph, _ = load_graph(model)
    assert graph.inputs["v_ref"].values == (1.0, 3.0) and graph.tables["curve"].values == (2.0, 4.0)


def test_read_column_raises_a_model_error_naming_the_input(tmp_path):
    path = tmp_path / "trace.csv"
    path.write_text("t,speed\n0,1\n1,2\n")
    table = read_column(path, "speed", name="v_ref")
    assert table.axes == ((0.0, 1.0),) and table.values == (1.0, 2.0) and table.source == f"{path}:speed"
    with pytest.raises(ModelError) as caught:
        read_column(path, "torque", name="v_ref", line=7, shown="trace.csv")
    (problem,) = caught.value.problems
    assert (problem.where, problem.line) == ("input 'v_ref'", 7)
    assert problem.message == "trace.csv has no column 'torque' (columns: t, speed)"
    with pytest.raises(ModelError, match="no such file"):
        read_curve(tmp_path / "none.csv", name="curve")
    with pytest.raises(ModelError, match="is a directory|cannot read"):
        read_grid(tmp_path, name="grid")


# -- signals and discrete variables -----------------------------------------------------------
def test_signals_and_discrete_variables():
    text = BASE + ("signals:\n  error: v_up - mass.f\n  integral: {der: error, initial: 2*m}\n"
                   "  zero_start: {der: error}\n  scaled: 3\n"
                   "discrete:\n  gear: 1\n  limit: v_up * m\n")
    graph, _ = loads_graph(text)
    error, integral, zero = graph.signals["error"], graph.signals["integral"], graph.signals["zero_start"]
    assert (error.expr, error.state, error.initial, error.line) == (parse("v_up - mass.f"), False, None,
                                                                   line_of(text, "error:"))
    assert (integral.expr, integral.state, integral.initial) == (parse("error"), True, parse("2*m"))
    assert zero.state and zero.initial == Number(0.0)
    assert graph.signals["scaled"].expr == Number(3.0)
    assert graph.discrete["gear"].initial == Number(1.0) and graph.discrete["gear"].line == line_of(text, "gear:")
    assert graph.discrete["limit"].initial == parse("v_up * m")
    assert graph.problems() == []


@pytest.mark.parametrize("section, body, fragment, where, message", [
    ("signals", "  error: true\n", "error:", "signal 'error'", "a signal must be a number or an expression, not a boolean"),
    ("signals", "  error: v_up -* 2\n", "error:", "signal 'error'", "bad expression"),
    ("signals", "  error: sin(1, 2)\n", "error:", "signal 'error'", "sin() takes 1 argument"),
    ("signals", "  error: [1]\n", "error:", "signal 'error'", "not a list"),
    ("signals", "  integral: {initial: 0}\n", "integral:", "signal 'integral'", "a state needs der:"),
    ("signals", "  integral: {der: mass.f, start: 0}\n", "integral:", "signal 'integral'",
     "unknown key 'start' (allowed: der, initial)"),
    ("signals", "  integral:\n    der: mass.f\n    initial: [0]\n", "initial:", "signal 'integral', initial",
     "an initial value must be a number or an expression, not a list"),
    ("signals", "  integral: {der: mass.f, initial: t}\n", "integral:", "signal 'integral', initial",
     "cannot depend on t"),
    ("signals", "  error: speed - mass.f\n", "error:", "signal 'error'", "unknown name 'speed'"),
    ("signals", "  m: 2*v_up\n", "m: 2*v_up", "signal 'm'", "the name is also a parameter's"),
    ("signals", "  error: 1\n  error: 2\n", "error: 2", "signal 'error'", "declared twice"),
    ("signals", "  - error\n", "- error", "section 'signals'", "must be a mapping"),
    ("discrete", "  gear: {start: 1}\n", "gear:", "discrete variable 'gear'",
     "unknown key 'start' (allowed: initial, mean)"),
    ("discrete", "  gear: {mean: 0.5}\n", "gear:", "discrete variable 'gear'", "needs initial:"),
    ("discrete", "  gear: {initial: 1, mean: speed}\n", "gear:", "discrete variable 'gear', mean",
     "unknown name 'speed'"),
    ("discrete", "  gear: {initial: t, mean: 1}\n", "gear:", "discrete variable 'gear'", "cannot depend on t"),
    ("discrete", "  gear: ~\n", "gear:", "discrete variable 'gear'", "an initial value must be a number"),
    ("discrete", "  gear: 1 + t\n", "gear:", "discrete variable 'gear'", "cannot depend on t"),
    ("discrete", "  gear: mass.f\n", "gear:", "discrete variable 'gear'", "cannot depend on 'mass.f'"),
    ("discrete", "  gear: 1\n  gear: 2\n", "gear: 2", "discrete variable 'gear'", "declared twice"),
    ("discrete", "  3\n", "  3", "section 'discrete'", "must be a mapping"),
])
def test_bad_signals_and_discrete_variables(section, body, fragment, where, message):
    text = BASE + f"{section}:\n{body}"
    problem = one_problem(text, fragment)
    assert problem.where == where and message in problem.message, problem


# -- events -----------------------------------------------------------------------------------
EVENTS = BASE + """\
discrete:
  gear: 1
events:
  upshift:
    when: mass.f > v_up
    if: gear == 1
    do: {gear: 2, mass.p: 0.5 * mass.p}
  stop: {when: t - 5, direction: falling}
  every: {when: sin(t), direction: both, do: {gear: gear + 1}}
"""


def test_events():
    graph, _ = loads_graph(EVENTS)
    upshift, stop, every = graph.events["upshift"], graph.events["stop"], graph.events["every"]
    assert upshift.condition == parse("mass.f > v_up") and upshift.guard == parse("gear == 1")
    assert upshift.assignments == (("gear", Number(2.0)), ("mass.p", parse("0.5 * mass.p")))
    assert upshift.direction == "rising" and upshift.line == line_of(EVENTS, "upshift:")
    assert (stop.condition, stop.direction, stop.assignments, stop.guard) == (parse("t - 5"), "falling", (), None)
    assert every.direction == "both" and every.assignments == (("gear", parse("gear + 1")),)
    assert graph.problems() == []


@pytest.mark.parametrize("body, fragment, where, message", [
    ("  shift: {do: {gear: 2}}\n", "shift:", "event 'shift'", "needs when:"),
    ("  shift: {when: t > 1, then: {gear: 2}}\n", "shift:", "event 'shift'",
     "unknown key 'then' (allowed: when, direction, if, do)"),
    ("  shift: {when: t > 1, do: [gear, 2]}\n", "shift:", "event 'shift'", "do must be a mapping of target: value"),
    ("  shift:\n    when: t > 1\n    do:\n      gear: 2\n      gear: 3\n", "gear: 3", "event 'shift', do gear",
     "assigned twice"),
    ("  shift: {when: t > 1, do: {gear: true}}\n", "shift:", "event 'shift', do gear", "a value must be a number"),
    ("  shift: {when: t > 1, if: gear ==, do: {gear: 2}}\n", "shift:", "event 'shift', if", "bad expression"),
    ("  shift: {when: [t], do: {gear: 2}}\n", "shift:", "event 'shift', when", "a condition must be a number"),
    ("  shift: {when: t - 1, direction: [up]}\n", "shift:", "event 'shift'", "direction must be text"),
    ("  shift: t > 1\n", "shift:", "event 'shift'", "must be a mapping {when: condition"),
    # the graph's own checks
    ("  shift: {when: t - 1, direction: up}\n", "shift:", "event 'shift'", "direction must be one of"),
    ("  shift: {when: t > 1, do: {gears: 2}}\n", "shift:", "event 'shift', do", "'gears' cannot be assigned"),
    ("  shift: {when: t > 1, do: {gear: speed}}\n", "shift:", "event 'shift', do gear", "unknown name 'speed'"),
    ("  - shift\n", "- shift", "section 'events'", "must be a mapping"),
])
def test_bad_events(body, fragment, where, message):
    text = BASE + "discrete:\n  gear: 1\nevents:\n" + body
    problem = one_problem(text, fragment)
    assert problem.where == where and message in problem.message, problem


def test_problems_in_every_section_at_once(here):
    text = BASE + ("tables:\n  drag: {x: [0, a], values: [0, 1]}\n"
                   "inputs:\n  v_ref: {file: none.csv, column: v}\n"
                   "signals:\n  integral: {start: 0}\n"
                   "discrete:\n  gear: {x: 1}\n"
                   "events:\n  shift: {do: {gear: 2}}\n"
                   "  reset: {when: drag(t) + v_ref - 1, do: {gear: 1, integral: 0}}\n")
    error = problems_of(text)
    assert [p.where for p in error.problems] == ["table 'drag'", "input 'v_ref'", "signal 'integral'",
                                                 "discrete variable 'gear'", "event 'shift'"]
    assert all(p.line is not None for p in error.problems)  # and the broken ones' uses are no problems


# -- the command line -------------------------------------------------------------------------
def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


@pytest.mark.parametrize("spec", ["v_ref", "v_ref=trace.csv", "=trace.csv:speed", "v_ref=:speed", "v_ref=trace.csv:",
                                  " =trace.csv:speed"])
def test_malformed_input_option_exits_2(spec):
    result = run("simulate", EXAMPLES / "half_car.yaml", "--input", spec)
    assert result.exit_code == 2, result.output
    assert "expected NAME=FILE:COLUMN" in result.output and "Traceback" not in result.output


def test_bad_input_files_on_the_command_line_exit_2(here):
    (here / "trace.csv").write_text("t,speed\n0,1\n1,2\n")
    model = EXAMPLES / "half_car.yaml"
    result = run("simulate", model, "--input", "v_ref=none.csv:speed")
    assert result.exit_code == 2 and "input 'v_ref': cannot read none.csv: no such file" in result.output
    result = run("simulate", model, "--input", "v_ref=trace.csv:torque")
    assert result.exit_code == 2 and "trace.csv has no column 'torque' (columns: t, speed)" in result.output
    result = run("simulate", model, "--input", "v_ref=trace.csv:speed", "--input", "v_ref=trace.csv:t")
    assert result.exit_code == 2 and "given twice" in result.output
