"""A model file (YAML text) → a checked :class:`~powerbond.graph.BondGraph` and its settings.

Everything is validated before anything is used, and **every** problem is reported at once in one
:class:`~powerbond.errors.ModelError`, each naming its element, bond, parameter or section and line.

Each top-level section is read by one function in :data:`SECTIONS` (section name → handler), in
that order, whatever the order in the file; a new section is one more handler. A handler gets the
section's node and the :class:`Build` it adds to (the graph, problems, settings, …).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from powerbond.errors import ModelError, Problem
from powerbond.expr import Binary, Expr, ExpressionError, Number, check_calls, evaluate, parse
from powerbond.graph import BondGraph, Element, Kind, parse_kind

from .files import MAX_YAML_BYTES, printable, read_text, resolved
from .settings import SimulationSettings, parse_settings
from .yaml_nodes import Map, Node, Scalar, Seq, compose, describe, kind


@dataclass
class Build:
    """What the section handlers build: the graph, the settings, and every problem found so far."""

    graph: BondGraph
    problems: list[Problem] = field(default_factory=list)
    settings: SimulationSettings = field(default_factory=SimulationSettings)
    #: Elements declared in the file that could not be built (bad type, …): bonds to them are not dangling.
    broken: set[str] = field(default_factory=set)
    #: Sections whose whole node was unusable (or missing): the graph is then not checked, to spare noise.
    unusable: set[str] = field(default_factory=set)
    #: Extra functions for :func:`powerbond.expr.check_calls` (a later ``tables`` section adds these).
    functions: dict[str, int] | None = None
    #: The directory of the model file (files it names are relative to it); None for text without a file.
    base_dir: Path | None = None
    #: The model files being loaded, outermost first, this one last (a file including itself is a cycle).
    chain: tuple[Path, ...] = ()
    #: How many bonds the ``submodels`` section added (the instances' own): numbered after the file's bonds.
    instance_bonds: int = 0

    def problem(self, message: str, where: str = "", line: int | None = None) -> None:
        self.problems.append(Problem(message, where, line))

    def duplicates(self, node: Map, what: str) -> None:
        """A problem for every key of ``node`` given twice; ``what`` names it ("element", …)."""
        for first, again in node.duplicates():
            self.problem(f"declared twice (first on line {first.line})", f"{what} '{again.key}'", again.line)

    def expression(self, node: Node, where: str, *, what: str = "a law") -> Expr:
        """``node`` (a number or expression text) parsed and its calls checked; ``0`` after a problem."""
        if isinstance(node, Scalar) and node.is_number:
            number = _as_float(node.value)
            if not math.isfinite(number):
                self.problem(f"{what} must be a finite number, not {node.text}", where, node.line)
                return parse("0")
            return parse(repr(number))
        if not (isinstance(node, Scalar) and isinstance(node.value, str)):
            self.problem(f"{what} must be a number or an expression, not {describe(node)}", where, node.line)
            return parse("0")
        try:
            expr = parse(node.value)
        except ExpressionError as error:
            self.problem(f"bad expression: {error}", where, node.line)
            return parse("0")
        beyond = beyond_floats(expr)
        if beyond:
            self.problem(f"{what} holds {beyond}, beyond any float: {describe(node)}", where, node.line)
            return parse("0")
        calls = check_calls(expr, self.functions)
        for message in calls:
            self.problem(message, where, node.line)
        return parse("0") if calls else expr


def beyond_floats(expr: Expr) -> str | None:
    """What in ``expr`` no float can hold: an infinite number (``1e999``) or a power of constants that
    overflows (``9**9**9``, which exact arithmetic would spend hours on); None when there is none."""
    for part in expr.walk():
        if isinstance(part, Number) and not math.isfinite(part.value):
            return "an infinite number"
        if isinstance(part, Binary) and part.op == "**" and not part.names() and not part.calls():
            try:
                math.pow(evaluate(part.left, {}), evaluate(part.right, {}))
            except OverflowError:
                return f"{part} (it overflows)"
            except (ExpressionError, ValueError):
                continue  # an overflow inside is met as its own part; other errors where it is evaluated
    return None


def _as_float(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:  # an int beyond any float
        return math.inf


Section = Callable[[Node, Build], None]
#: The keys of a declared parameter.
PARAMETER_KEYS = {"value", "unit", "description"}


def _name(node: Node, build: Build) -> None:
    if isinstance(node, Scalar) and node.value is not None and node.text.strip():
        build.graph.name = node.text.strip()
    else:
        build.problem(f"the model's name must be text, not {describe(node)}", "section 'name'", node.line)


def _description(node: Node, build: Build) -> None:
    if isinstance(node, Scalar) and isinstance(node.value, str):
        build.graph.description = node.value
    else:
        build.problem(f"must be text, not {describe(node)}", "section 'description'", node.line)


def _parameters(node: Node, build: Build) -> None:
    if not isinstance(node, Map):
        build.problem(f"must be a mapping of name: value, not {describe(node)}", "section 'parameters'", node.line)
        build.unusable.add("parameters")
        return
    build.duplicates(node, "parameter")
    for entry in node.unique():
        where = f"parameter '{entry.key}'"
        if not isinstance(entry.value, Map):
            build.graph.parameter(entry.key, build.expression(entry.value, where, what="a parameter"), line=entry.line)
            continue
        # the declared form: {value: EXPR, unit: TEXT, description: TEXT}
        for first, again in entry.value.duplicates():
            build.problem(f"given twice (first on line {first.line})", f"{where}, {again.key}", again.line)
        keys = {item.key: item for item in entry.value.unique()}
        for key in sorted(set(keys) - PARAMETER_KEYS):
            build.problem(f"unknown key (a declared parameter has {', '.join(sorted(PARAMETER_KEYS))})",
                          f"{where}, {key}", keys[key].line)
        if "value" not in keys:
            build.problem("a declared parameter needs its value ({value: 1300, unit: kg, description: …})", where,
                          entry.line)
            continue
        notes = {}
        for key in ("unit", "description"):
            item = keys.get(key)
            if item is None:
                continue
            if not (isinstance(item.value, Scalar) and isinstance(item.value.value, str) and item.value.value.strip()
                    and item.value.value.isprintable()):
                build.problem(f"must be printable text, not {describe(item.value)}", f"{where}, {key}", item.line)
            else:
                notes[key] = item.value.value.strip()
        expr = build.expression(keys["value"].value, where, what="a parameter")
        build.graph.parameter(entry.key, expr, line=entry.line, **notes)


def _elements(node: Node, build: Build) -> None:
    if not isinstance(node, Map):
        build.problem(f"must be a mapping of name: {{type: …, laws…}}, not {describe(node)}", "section 'elements'",
                      node.line)
        build.unusable.add("elements")
        return
    build.duplicates(node, "element")
    for entry in node.unique():
        element = _element(entry.key, entry.value, entry.line, build)
        if element is None:
            build.broken.add(entry.key)
        else:
            build.graph.add(element)


def _element(name: str, node: Node, line: int, build: Build) -> Element | None:
    """The element declared as ``name: node`` on ``line``, or ``None`` (after a problem) if it has no kind."""
    where = f"element '{name}'"
    if not isinstance(node, Map):
        build.problem(f"must be a mapping with a type and its laws (e.g. {{type: I, inertia: m}}), "
                      f"not {describe(node)}", where, line)
        return None
    for first, again in node.duplicates():
        build.problem(f"given twice (first on line {first.line})", f"{where}, {again.key}", again.line)
    kind_node = node.get("type")
    kind = None
    if kind_node is None or (isinstance(kind_node, Scalar) and (kind_node.value is None or not kind_node.text.strip())):
        build.problem(f"has no type ({_known_kinds()})", where, line)
    elif not isinstance(kind_node, Scalar):
        build.problem(f"the type must be a name ({_known_kinds()}), not {describe(kind_node)}", where, kind_node.line)
    else:
        try:
            kind = parse_kind(kind_node.text.strip())  # raw text: ``type: 0`` (an int) is the 0-junction
        except ValueError as error:
            build.problem(str(error), where, kind_node.line)
    laws = {entry.key: build.expression(entry.value, f"{where}, {entry.key}")
            for entry in node.unique() if entry.key != "type"}
    return None if kind is None else Element(name, kind, laws, line=line)


def _known_kinds() -> str:
    return "known: " + ", ".join(kind.value for kind in Kind)


def _bonds(node: Node, build: Build) -> None:
    if not isinstance(node, Seq):
        build.problem(f"must be a list of [tail, head] pairs, not {describe(node)}", "section 'bonds'", node.line)
        build.unusable.add("bonds")
        return
    for number, item in enumerate(node.items, start=1):
        ends = item.items if isinstance(item, Seq) else None
        if ends is None or len(ends) != 2:
            got = f"it has {len(ends)} items" if ends is not None else f"not {describe(item)}"
            build.problem(f"a bond must be a list of two element names [tail, head]; {got}", f"bond {number}",
                          item.line)
            continue
        bad = [end for end in ends if not (isinstance(end, Scalar) and end.value is not None and end.text.strip())]
        if bad:
            build.problem(f"a bond joins two element names, not {describe(bad[0])}", f"bond {number}", item.line)
            continue
        build.graph.connect(ends[0].text.strip(), ends[1].text.strip(), line=item.line)


def _base(node: Node, build: Build) -> None:
    """``base:`` is merged before the sections are read (``load_graph``: modelfile/base.py); left in
    the text, it is a base nothing merged (model-file text without a file of its own)."""
    build.problem("a base is merged when a model file is loaded from its path (load_graph, every command); "
                  "text without a file cannot have one", "section 'base'", node.line)


def _simulation(node: Node, build: Build) -> None:
    build.settings, problems = parse_settings(node)
    build.problems += problems


def _sections() -> dict[str, Section]:
    from .signal_sections import (discrete_section, events_section, inputs_section, signals_section,
                                  tables_section)
    from .submodel_sections import ports_section, submodels_section

    return {
        "name": _name,
        "description": _description,
        "parameters": _parameters,
        "tables": tables_section,
        "inputs": inputs_section,
        "signals": signals_section,
        "discrete": discrete_section,
        "elements": _elements,
        "submodels": submodels_section,
        "bonds": _bonds,
        "ports": ports_section,
        "events": events_section,
        "simulation": _simulation,
        "base": _base,
    }


#: Top-level sections, in the order they are read: name → handler.
SECTIONS: dict[str, Section] = _sections()
#: Sections a model file must have (``elements`` may be left out when ``submodels`` gives them).
REQUIRED = ("elements", "bonds")


def loads_graph(text: str, *, source: str = "<string>", base_dir: str | Path | None = None,
                chain: tuple[Path, ...] = ()) -> tuple[BondGraph, SimulationSettings]:
    """The bond graph and settings in model-file ``text``; one :class:`ModelError` with every problem.

    Files the text names (submodels, tables) are relative to ``base_dir``: by default the directory
    of ``source`` when that is a path, else the working directory. ``chain`` lists the model files
    already being loaded (by :func:`load_graph`), to find files that include each other.
    """
    from_file = not source.startswith("<")
    default_name = Path(source).stem if from_file else "model"
    build = Build(BondGraph(name=default_name or "model"))
    build.base_dir = Path(base_dir) if base_dir is not None else (Path(source).parent if from_file else None)
    build.chain = tuple(chain)
    root, build.problems = compose(text)
    if root is None and not build.problems:
        build.problem(f"the file is empty; a model is a mapping of sections ({', '.join(SECTIONS)})")
    elif root is not None and not isinstance(root, Map):
        build.problem(f"a model file is a mapping of sections ({', '.join(SECTIONS)}), not {kind(root)}",
                      "", root.line)
    elif isinstance(root, Map):
        _read_sections(root, build)
    if build.problems:
        raise ModelError(_in_order(build.problems), source=source)
    return build.graph, build.settings


def load_graph(path: str | Path, *, chain: tuple[Path, ...] = ()) -> tuple[BondGraph, SimulationSettings]:
    """The bond graph and settings in the model file at ``path`` (see :func:`loads_graph`).

    ``chain``: the model files whose loading loads this one (submodels), outermost first.
    """
    path = Path(path)
    text = read_text(path, limit=MAX_YAML_BYTES, what="a model file")  # modelfile/files.py: checked
    if has_base(text):
        return _load_based(path, chain)
    return loads_graph(text, source=printable(path), base_dir=path.parent, chain=(*chain, resolved(path)))


def has_base(text: str) -> bool:
    """Whether model-file text names a ``base:`` at its top level (modelfile/base.py)."""
    return any(line.startswith("base:") for line in text.splitlines())


def _load_based(path: Path, chain: tuple[Path, ...]) -> tuple[BondGraph, SimulationSettings]:
    """A file with a ``base:``: merged, then read; a problem is reported without a line (the merged
    text's lines are no file's), naming its culprit."""
    import yaml

    from .base import read_tree, with_base

    merged = with_base(read_tree(path), path)
    try:
        return loads_graph(yaml.safe_dump(merged, sort_keys=False), source=printable(path), base_dir=path.parent,
                           chain=(*chain, resolved(path)))
    except ModelError as error:
        raise ModelError([Problem(p.message, p.where) for p in error.problems],
                         source=f"{printable(path)} (merged with its base)") from None


def _read_sections(root: Map, build: Build) -> None:
    for first, again in root.duplicates():
        build.problem(f"given twice (first on line {first.line})", f"section '{again.key}'", again.line)
    for entry in root.unique():
        if entry.key not in SECTIONS:
            build.problem(f"unknown section (known: {', '.join(SECTIONS)})", f"section '{entry.key}'", entry.line)
    for key in REQUIRED:
        if key not in root and not (key == "elements" and "submodels" in root):
            build.problem(f"the model has no '{key}' section")
            build.unusable.add(key)
    for key, handler in SECTIONS.items():
        node = root.get(key)
        if node is not None:
            handler(node, build)
    resolve_port_references(build)
    if not build.unusable:
        build.problems += _graph_problems(build)
    build.problems += parameter_cycles(build.graph)
    if not build.problems and not build.unusable:  # values only where every law and parameter was read
        build.problems += build.graph.value_problems()


def resolve_port_references(build: Build) -> None:
    """After every section: bonds that name a submodel instance's port (``front.top``) join its junction."""
    from .submodel_sections import resolve_section_ports

    resolve_section_ports(build)


def _graph_problems(build: Build) -> list[Problem]:
    """The graph's own problems, less "not an element" for elements whose declaration already failed."""
    noise = {f"'{name}' is not an element" for name in build.broken}
    return [p for p in build.graph.problems()
            if p.message not in noise and not any(p.message.startswith(f"'{n}' in '") for n in build.broken)]


def parameter_cycles(graph: BondGraph) -> list[Problem]:
    """A problem for every cycle among the parameters' definitions (``a: b``, ``b: a``), each once.

    Only the names used are followed (depth first, without recursion), nothing is evaluated, so a
    cycle is found even where a value could not be computed until overrides are applied.
    """
    found: list[Problem] = []
    seen: set[frozenset[str]] = set()
    done: set[str] = set()
    for start in graph.parameters:
        if start in done:
            continue
        path = [start]
        pending = [iter(sorted(graph.parameters[start].names()))]
        while pending:
            used = next(pending[-1], None)
            if used is None:
                done.add(path.pop())
                pending.pop()
            elif used in path:
                cycle = path[path.index(used):] + [used]
                if frozenset(cycle) not in seen:
                    seen.add(frozenset(cycle))
                    found.append(Problem(f"parameters depend on each other in a cycle: {' -> '.join(cycle)}",
                                         f"parameter '{used}'", graph.parameter_lines.get(used)))
            elif used in graph.parameters and used not in done:
                path.append(used)
                pending.append(iter(sorted(graph.parameters[used].names())))
    return found


def _in_order(problems: list[Problem]) -> list[Problem]:
    """Problems by line (those without a line last), each once."""
    unique = list(dict.fromkeys(problems))
    return sorted(unique, key=lambda p: (p.line is None, p.line or 0))
