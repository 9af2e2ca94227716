"""Model-file sections ``tables``, ``inputs``, ``signals``, ``discrete`` and ``events``.

Each handler checks the YAML shape of its section (and reads the CSV files it names) and adds its
objects to ``build.graph``; names, calls, table sizes and axes, and event targets are the graph's
own checks (:meth:`~powerbond.graph.BondGraph.problems`). Formats (docs/model-files.md)::

    tables:
      drag:   {x: [0, 10, 20], values: [0, 40, 160]}            # 1-D: drag(u)
      torque: {x: [1000, 2000], y: [0, 1], values: [[0, 90], [0, 110]]}   # 2-D: torque(u, w)
      curve:  {file: curve.csv, column: torque}                  # 1-D from a CSV (first column the axis)
      engine: {file: engine.csv, grid: true}                     # 2-D from a CSV grid
    inputs:
      v_ref:  {file: trace.csv, column: speed, time: t}          # time: optional
      load:   {t: [0, 1, 2], values: [0, 5, 5]}                  # inline
    signals:
      error:    v_ref - body.f                                   # a named expression
      integral: {der: error, initial: 0}                         # an extra state
    discrete:
      gear: 1                                                    # a number or an expression of parameters
      open: {initial: 0, mean: theta_on/720}                     # and its mean over its cycle of events
    events:
      upshift: {when: body.f > v_up, if: gear == 1, do: {gear: 2}}
      stop:    {when: t - 5, direction: rising}                  # no do: the solver stops there

CSV files are read relative to the model file's directory (``build.base_dir``; the current
directory where there is none). A table or input whose data are unusable is replaced by a flat
stand-in of the same shape after its problems are reported, so that its uses are not also errors.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

from powerbond.errors import ModelError
from powerbond.expr import MATH_FUNCTIONS, Number
from powerbond.graph import Discrete, Event, Signal, Table

from . import csv_input
from .yaml_nodes import Map, Node, Scalar, Seq, describe

if TYPE_CHECKING:
    from .loader import Build

TABLE_KEYS = ("x", "y", "values", "file", "column", "grid")
INPUT_KEYS = ("file", "column", "time", "t", "values")
STATE_KEYS = ("der", "initial")
DISCRETE_KEYS = ("initial", "mean")
EVENT_KEYS = ("when", "direction", "if", "do")


# -- tables ---------------------------------------------------------------------------------
def tables_section(node: Node, build: Build) -> None:
    """``NAME: {x: […], values: […]}``, ``{x, y, values: [[…], …]}``, ``{file: F.csv[, column: C]}`` or
    ``{file: F.csv, grid: true}``; afterwards the tables may be called in every later expression."""
    if not _section_map(node, build, "tables", "name: {x: […], values: […]} or name: {file: …}"):
        return
    build.duplicates(node, "table")
    for entry in node.unique():
        if entry.key in MATH_FUNCTIONS:
            build.problem(f"'{entry.key}' is a built-in function ({', '.join(MATH_FUNCTIONS)}): a table called so "
                          "would hide it; choose another name", f"table '{entry.key}'", entry.line)
            continue
        table = read_table(entry.key, entry.value, entry.line, build)
        if table is not None:
            build.graph.add_table(table)
    build.functions = build.graph.table_arities()


def read_table(name: str, node: Node, line: int, build: Build, *, where: str | None = None) -> Table | None:
    """One table in the forms of the ``tables`` section (also an instance's ``tables:``)."""
    where = where or f"table '{name}'"
    if not isinstance(node, Map):
        build.problem(f"must be a mapping ({{x: […], values: […]}} or {{file: table.csv}}), not {describe(node)}",
                      where, line)
        return None
    dims = 2 if ("y" in node or _is_true(node.get("grid"))) else 1
    if not _keys(node, TABLE_KEYS, where, build):
        return _stand_in(name, dims, line)
    if "file" in node:
        inline = [key for key in ("x", "y", "values") if key in node]
        if inline:
            build.problem(f"give the data either inline (x, values) or in a file, not both (remove: "
                          f"{', '.join(inline)})", where, line)
            return _stand_in(name, dims, line)
        return _table_file(name, node, line, build, where=where)
    for key in ("column", "grid"):
        if key in node:
            build.problem(f"'{key}' goes with file: (a CSV file); an inline table has x, y, values", where,
                          node.get(key).line)
    missing = [key for key in ("x", "values") if key not in node]
    if missing:
        build.problem(f"needs {' and '.join(missing)} (a 1-D table is {{x: […], values: […]}}, a 2-D one "
                      "{x: […], y: […], values: [[…], …]}, or give file: table.csv)", where, line)
        return _stand_in(name, dims, line)
    x = _numbers(node.get("x"), where, "x", build, line=_key_line(node, "x"))
    if dims == 1:
        given = node.get("values")
        if isinstance(given, Seq) and any(isinstance(item, Seq) for item in given.items):
            build.problem("values is a list of rows: a 2-D table needs y: too (one number per y in each row)",
                          where, given.line)
            return _stand_in(name, 1, line)
        values = _numbers(given, where, "values", build, line=_key_line(node, "values"))
        if x is None or values is None:
            return _stand_in(name, 1, line)
        return Table.of(name, x, values, line=line)
    y = _numbers(node.get("y"), where, "y", build, line=_key_line(node, "y"))
    rows = _rows(node.get("values"), where, x, y, build, line=_key_line(node, "values"))
    if x is None or y is None or rows is None:
        return _stand_in(name, 2, line)
    return Table.of(name, x, y, rows, line=line)


def _table_file(name: str, node: Map, line: int, build: Build, *, where: str) -> Table:
    grid = node.get("grid")
    if grid is not None and not (isinstance(grid, Scalar) and isinstance(grid.value, bool)):
        build.problem(f"grid must be true or false, not {describe(grid)}", where, grid.line)
    is_grid = _is_true(grid)
    file = _text(node.get("file"), where, "file", build)
    column = _text(node.get("column"), where, "column", build) if "column" in node else None
    if is_grid and "column" in node:
        build.problem("a grid (grid: true) has no column: its first line is the y axis", where, node.get("column").line)
        return _stand_in(name, 2, line)
    if file is None or ("column" in node and column is None):
        return _stand_in(name, 2 if is_grid else 1, line)
    path = _base_dir(build) / file
    try:
        if is_grid:
            return csv_input.read_grid(path, name=name, line=line, shown=file)
        return csv_input.read_curve(path, name=name, column=column, line=line, shown=file)
    except ModelError as error:
        build.problems += error.problems
        return _stand_in(name, 2 if is_grid else 1, line)


def _numbers(node: Node | None, where: str, key: str, build: Build, *, line: int | None = None) -> list[float] | None:
    """The list of finite numbers ``node`` (given on ``line``); ``None`` after a problem for each item that is not one."""
    if not isinstance(node, Seq):
        build.problem(f"{key} must be a list of numbers, not {describe(node)}", where, line or node.line)
        return None
    numbers, good = [], True
    for position, item in enumerate(node.items, start=1):
        if isinstance(item, Scalar) and item.is_number and math.isfinite(_float(item.value)):
            numbers.append(_float(item.value))
            continue
        good = False
        what = f"{item.text}, not a finite number" if isinstance(item, Scalar) and item.is_number \
            else f"{describe(item)}, not a number"
        build.problem(f"{key}: item {position} is {what}", where, item.line)
    return numbers if good else None


def _rows(node: Node | None, where: str, x: list[float] | None, y: list[float] | None,
          build: Build, *, line: int) -> list[list[float]] | None:
    """A 2-D table's values (given on ``line``): one row per x, each one number per y."""
    if not (isinstance(node, Seq) and all(isinstance(row, Seq) for row in node.items)):
        build.problem("with y, values is a list of rows, one per x, each with one number per y "
                      "(values: [[…], […]])", where, line)
        return None
    rows = [_numbers(row, where, f"values row {i}", build) for i, row in enumerate(node.items, start=1)]
    good = all(row is not None for row in rows)
    if x is not None and len(node.items) != len(x):
        build.problem(f"values has {len(node.items)} rows for {len(x)} x values", where, line)
        good = False
    if y is not None:
        for i, row in enumerate(node.items, start=1):
            if len(row.items) != len(y):
                build.problem(f"values row {i} has {len(row.items)} numbers for {len(y)} y values", where, row.line)
                good = False
    return rows if good else None


def _key_line(node: Map, key: str) -> int:
    return next(entry.line for entry in node.unique() if entry.key == key)


def _stand_in(name: str, dims: int, line: int) -> Table:
    """A valid flat table in place of one whose problems were reported."""
    return Table(name, ((0.0, 1.0),) * dims, (0.0,) * (2 ** dims), line=line)


# -- inputs ---------------------------------------------------------------------------------
def inputs_section(node: Node, build: Build) -> None:
    """``NAME: {file: trace.csv, column: speed[, time: t]}``: one CSV column over time, used as ``NAME``."""
    if not _section_map(node, build, "inputs", "name: {file: trace.csv, column: NAME}"):
        return
    build.duplicates(node, "input")
    for entry in node.unique():
        table = _input(entry.key, entry.value, entry.line, build)
        if table is not None:
            build.graph.add_input(table)


def _input(name: str, node: Node, line: int, build: Build) -> Table:
    where = f"input '{name}'"
    if not isinstance(node, Map):
        build.problem(f"must be a mapping {{file: trace.csv, column: NAME}}, not {describe(node)}", where, line)
        return _stand_in(name, 1, line)
    if not _keys(node, INPUT_KEYS, where, build):
        return _stand_in(name, 1, line)
    inline, from_file = [k for k in ("t", "values") if k in node], [k for k in ("file", "column", "time") if k in node]
    if inline and from_file:
        build.problem(f"give the data either inline (t, values) or in a file (file, column, time), not both "
                      f"(given: {', '.join(from_file + inline)})", where, line)
        return _stand_in(name, 1, line)
    if inline:
        return _inline_input(name, node, line, build)
    missing = [key for key in ("file", "column") if key not in node]
    if missing:
        build.problem(f"needs {' and '.join(missing)} ({{file: trace.csv, column: NAME}})", where, line)
        return _stand_in(name, 1, line)
    file = _text(node.get("file"), where, "file", build)
    column = _text(node.get("column"), where, "column", build)
    time = _text(node.get("time"), where, "time", build) if "time" in node else None
    if file is None or column is None or ("time" in node and time is None):
        return _stand_in(name, 1, line)
    try:
        return csv_input.read_column(_base_dir(build) / file, column, name=name, time_column=time, line=line,
                                     shown=file)
    except ModelError as error:
        build.problems += error.problems
        return _stand_in(name, 1, line)


def _inline_input(name: str, node: Map, line: int, build: Build) -> Table:
    """``{t: […], values: […]}``: an input given in the file (as ``powerbond reduce`` writes them)."""
    where = f"input '{name}'"
    if "values" not in node:
        build.problem("an inline input needs values: beside t: ({t: [0, 1], values: [0, 5]})", where, line)
        return _stand_in(name, 1, line)
    if "t" not in node:
        build.problem("an inline input needs t: beside values: ({t: [0, 1], values: [0, 5]})", where, line)
        return _stand_in(name, 1, line)
    times = _numbers(node.get("t"), where, "t", build, line=_key_line(node, "t"))
    values = _numbers(node.get("values"), where, "values", build, line=_key_line(node, "values"))
    beyond = next((i for i, time in enumerate(times or ()) if abs(time) > csv_input.MAX_INPUT_TIME_S), None)
    if beyond is not None:
        build.problem(f"t: item {beyond + 1} is {times[beyond]:g} s, beyond the limit of "
                      f"{csv_input.MAX_INPUT_TIME_S:g} s for an input", where, node.get("t").items[beyond].line)
        return _stand_in(name, 1, line)
    if times is None or values is None:
        return _stand_in(name, 1, line)
    return Table.of(name, times, values, line=line)


# -- signals and discrete variables ---------------------------------------------------------
def signals_section(node: Node, build: Build) -> None:
    """``NAME: expression`` (a named expression) or ``NAME: {der: expression, initial: value}`` (a state)."""
    if not _section_map(node, build, "signals", "name: expression or name: {der: …, initial: …}"):
        return
    build.duplicates(node, "signal")
    for entry in node.unique():
        where = f"signal '{entry.key}'"
        value = entry.value
        if not isinstance(value, Map):
            build.graph.add_signal(Signal(entry.key, build.expression(value, where, what="a signal"), line=entry.line))
            continue
        good = _keys(value, STATE_KEYS, where, build)
        if good and "der" not in value:
            build.problem("a state needs der: (its rate: {der: expression, initial: value})", where, entry.line)
            good = False
        if not good:  # a stand-in, so that its uses are not also errors
            build.graph.add_signal(Signal(entry.key, Number(0.0), state=True, initial=Number(0.0), line=entry.line))
            continue
        der = build.expression(value.get("der"), f"{where}, der", what="a rate")
        start = build.expression(value.get("initial"), f"{where}, initial", what="an initial value") \
            if "initial" in value else Number(0.0)
        build.graph.add_signal(Signal(entry.key, der, state=True, initial=start, line=entry.line))


def discrete_section(node: Node, build: Build) -> None:
    """``NAME: value``: a variable kept between events; its initial value a number or expression of
    parameters. ``NAME: {initial: value, mean: expression}`` also declares its mean over one cycle of
    the events that switch it (for mean-value reduction, docs/reduction.md)."""
    if not _section_map(node, build, "discrete", "name: initial value or name: {initial: …, mean: …}"):
        return
    build.duplicates(node, "discrete variable")
    for entry in node.unique():
        where = f"discrete variable '{entry.key}'"
        value = entry.value
        if not isinstance(value, Map):
            build.graph.add_discrete(Discrete(entry.key, build.expression(value, where, what="an initial value"),
                                              line=entry.line))
            continue
        good = _keys(value, DISCRETE_KEYS, where, build)
        if good and "initial" not in value:
            build.problem("needs initial: (its value at t = 0: {initial: value, mean: expression})", where, entry.line)
            good = False
        if not good:
            build.graph.add_discrete(Discrete(entry.key, Number(0.0), line=entry.line))  # a stand-in for its uses
            continue
        mean = build.expression(value.get("mean"), f"{where}, mean", what="a mean") if "mean" in value else None
        build.graph.add_discrete(Discrete(entry.key, build.expression(value.get("initial"), f"{where}, initial",
                                                                      what="an initial value"),
                                          line=entry.line, mean=mean))


# -- events ---------------------------------------------------------------------------------
def events_section(node: Node, build: Build) -> None:
    """``NAME: {when: condition, direction: rising|falling|both, if: guard, do: {target: value, …}}``."""
    if not isinstance(node, Map):
        build.problem(f"must be a mapping of name: {{when: …, do: {{…}}}}, not {describe(node)}", "section 'events'",
                      node.line)
        return
    build.duplicates(node, "event")
    for entry in node.unique():
        event = _event(entry.key, entry.value, entry.line, build)
        if event is not None:
            build.graph.add_event(event)


def _event(name: str, node: Node, line: int, build: Build) -> Event | None:
    where = f"event '{name}'"
    if not isinstance(node, Map):
        build.problem(f"must be a mapping {{when: condition, do: {{target: value}}}}, not {describe(node)}", where, line)
        return None
    good = _keys(node, EVENT_KEYS, where, build)
    if "when" not in node:
        build.problem("needs when: (a condition: a comparison a > b, or a number that crosses zero)", where, line)
        good = False
    direction = "rising"
    if "direction" in node:
        direction = _text(node.get("direction"), where, "direction", build) or ""
        good = good and bool(direction)
    condition = build.expression(node.get("when"), f"{where}, when", what="a condition") if "when" in node else None
    guard = build.expression(node.get("if"), f"{where}, if", what="a guard") if "if" in node else None
    assignments = _assignments(node.get("do"), where, build) if "do" in node else ()
    if not good or condition is None or assignments is None:
        return None
    return Event(name, condition, assignments, direction=direction, guard=guard, line=line)


def _assignments(node: Node, where: str, build: Build) -> tuple | None:
    if not isinstance(node, Map):
        build.problem(f"do must be a mapping of target: value (gear: 2, body.p: 0), not {describe(node)}", where,
                      node.line)
        return None
    for first, again in node.duplicates():
        build.problem(f"assigned twice (first on line {first.line})", f"{where}, do {again.key}", again.line)
    return tuple((entry.key, build.expression(entry.value, f"{where}, do {entry.key}", what="a value"))
                 for entry in node.unique())


# -- shared ---------------------------------------------------------------------------------
def _section_map(node: Node, build: Build, section: str, shape: str) -> bool:
    """Whether the section is a mapping; otherwise a problem, and the section is unusable."""
    if isinstance(node, Map):
        return True
    build.problem(f"must be a mapping of {shape}, not {describe(node)}", f"section '{section}'", node.line)
    build.unusable.add(section)
    return False


def _keys(node: Map, allowed: tuple[str, ...], where: str, build: Build) -> bool:
    """Whether every key of ``node`` is allowed and given once (a problem for each that is not)."""
    good = True
    for first, again in node.duplicates():
        build.problem(f"given twice (first on line {first.line})", f"{where}, {again.key}", again.line)
        good = False
    for entry in node.unique():
        if entry.key not in allowed:
            build.problem(f"unknown key '{entry.key}' (allowed: {', '.join(allowed)})", where, entry.line)
            good = False
    return good


def _text(node: Node | None, where: str, key: str, build: Build) -> str | None:
    """``node`` as non-empty text (a number is taken as written: ``column: 2``); ``None`` after a problem."""
    if isinstance(node, Scalar) and node.value is not None and not isinstance(node.value, bool) and node.text.strip():
        return node.text.strip()
    build.problem(f"{key} must be text, not {describe(node)}", where, getattr(node, "line", None))
    return None


def _is_true(node: Node | None) -> bool:
    return isinstance(node, Scalar) and node.value is True


def _float(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf


def _base_dir(build: Build) -> Path:
    """The model file's directory (the loader's ``base_dir``), else the current directory."""
    return build.base_dir or Path.cwd()


__all__ = ["discrete_section", "events_section", "inputs_section", "signals_section", "tables_section"]
