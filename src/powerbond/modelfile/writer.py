"""A flat :class:`~powerbond.graph.BondGraph` (and its settings) as model-file text.

The inverse of the loader for a flat graph: ``loads_graph(dumps_graph(graph))`` gives a graph with
the same structure, laws, parameters, tables, inputs (written inline as ``{t: […], values: […]}``),
signals, discrete variables, events and ports. Expressions are written in their canonical text
(``str(expr)``, which the project's parser reads back to the same tree) as YAML double-quoted
strings; numbers as round-trip floats. Used by ``powerbond reduce`` to write a reduced model.
"""

from __future__ import annotations

import json
import re

from powerbond.graph import BondGraph

from .settings import SimulationSettings

_PLAIN_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_.]*$")
_YAML_WORDS = {"y", "n", "yes", "no", "on", "off", "true", "false", "null"}


def dumps_graph(graph: BondGraph, settings: SimulationSettings | None = None, *, header: str = "") -> str:
    """Model-file text for ``graph``; ``header`` lines are written first as comments."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    lines.append(f"name: {_text(graph.name)}")
    if graph.description:
        lines.append(f"description: {_text(graph.description)}")
    if graph.parameters:
        lines.append("parameters:")
        lines += [f"  {_key(name)}: {_parameter(expr, graph.parameter_notes.get(name))}"
                  for name, expr in graph.parameters.items()]
    if graph.tables:
        lines.append("tables:")
        lines += [f"  {_key(name)}: {_table(table)}" for name, table in graph.tables.items()]
    if graph.inputs:
        lines.append("inputs:")
        lines += [f"  {_key(name)}: {{t: {_numbers(table.axes[0])}, values: {_numbers(table.values)}}}"
                  for name, table in graph.inputs.items()]
    if graph.signals:
        lines.append("signals:")
        for name, signal in graph.signals.items():
            if signal.state:
                initial = f", initial: {_expr(signal.initial)}" if signal.initial is not None else ""
                lines.append(f"  {_key(name)}: {{der: {_expr(signal.expr)}{initial}}}")
            else:
                lines.append(f"  {_key(name)}: {_expr(signal.expr)}")
    if graph.discrete:
        lines.append("discrete:")
        lines += [f"  {_key(name)}: {_expr(variable.initial)}" if variable.mean is None else
                  f"  {_key(name)}: {{initial: {_expr(variable.initial)}, mean: {_expr(variable.mean)}}}"
                  for name, variable in graph.discrete.items()]
    lines.append("elements:" if graph.elements else "elements: {}")
    for name, element in graph.elements.items():
        laws = "".join(f", {law}: {_expr(expr)}" for law, expr in element.laws.items())
        lines.append(f"  {_key(name)}: {{type: {_text(element.kind.value)}{laws}}}")
    lines.append("bonds:" if graph.bonds else "bonds: []")
    lines += [f"  - [{_key(bond.tail)}, {_key(bond.head)}]" for bond in graph.bonds]
    if graph.ports:
        lines.append("ports:")
        lines += [f"  {_key(name)}: {{element: {_key(port.element)}, domain: {port.domain}}}"
                  for name, port in graph.ports.items()]
    if graph.events:
        lines.append("events:")
        for name, event in graph.events.items():
            parts = [f"when: {_expr(event.condition)}"]
            if event.direction != "rising":
                parts.append(f"direction: {event.direction}")
            if event.guard is not None:
                parts.append(f"if: {_expr(event.guard)}")
            if event.assignments:
                assigned = ", ".join(f"{_key(target)}: {_expr(expr)}" for target, expr in event.assignments)
                parts.append(f"do: {{{assigned}}}")
            lines.append(f"  {_key(name)}: {{{', '.join(parts)}}}")
    given = (settings or SimulationSettings()).given()
    if given:
        shown = ", ".join(f"{key}: {_setting(value)}" for key, value in given.items())
        lines.append(f"simulation: {{{shown}}}")
    return "\n".join(lines) + "\n"


def _key(name: str) -> str:
    return name if _PLAIN_KEY.match(name) and name.lower() not in _YAML_WORDS else json.dumps(name)


def _text(value: str) -> str:
    return json.dumps(str(value), ensure_ascii=False)


def _expr(expr) -> str:
    return json.dumps(str(expr), ensure_ascii=False)


def _setting(value) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(_text(item) for item in value) + "]"
    return _text(value) if isinstance(value, str) else _number(value)


def _parameter(expr, notes: tuple[str, str] | None) -> str:
    """A parameter's value, in the declared form ``{value: …, unit: …, description: …}`` when it has notes."""
    if not notes:
        return _expr(expr)
    unit, description = notes
    parts = [f"value: {_expr(expr)}"] + [f"{key}: {_text(text)}" for key, text in (("unit", unit),
                                                                                 ("description", description)) if text]
    return "{" + ", ".join(parts) + "}"


def _number(value: float) -> str:
    """A float that YAML 1.1 (PyYAML) reads back as the same float: a mantissa with a dot."""
    text = repr(float(value))
    if "e" in text and "." not in text.split("e")[0]:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}.0e{exponent}"
    return text


def _numbers(values) -> str:
    return "[" + ", ".join(_number(v) for v in values) + "]"


def _table(table) -> str:
    if table.dims == 1:
        return f"{{x: {_numbers(table.axes[0])}, values: {_numbers(table.values)}}}"
    columns = len(table.axes[1])
    rows = [table.values[i:i + columns] for i in range(0, len(table.values), columns)]
    shown = ", ".join(_numbers(row) for row in rows)
    return f"{{x: {_numbers(table.axes[0])}, y: {_numbers(table.axes[1])}, values: [{shown}]}}"
