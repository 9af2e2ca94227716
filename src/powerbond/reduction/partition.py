"""Partitioning by activity (seed 001 §2.8; Rideout, Stein and Louca): one-way couplings found and cut.

At each junction J, the share of every bond that joins J to another junction or a two-port is its
activity over the sum of the activities of J's bonds (``Model.activity``). A bond whose share is
below the threshold hardly loads J: it is cut, and the far side is driven by a modulated source
of J's variable instead — an MSf with flow ``J.f`` at a 1-junction, an MSe with effort ``J.e`` at a
0-junction (the far side no longer acts back on J). When the cuts split the graph, the component
holding J **drives** the one beyond the cut: the driving subsystem runs alone, and the driven one
runs with J's variable, recorded from the driving run, as an input.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from powerbond.expr import parse
from powerbond.graph import BondGraph, Element, Kind, Table, signal


@dataclass(frozen=True)
class Cut:
    junction: str
    far: str
    bond: str
    share: float
    source: str


@dataclass
class Partition:
    """The cut graph's components: ``driving`` first; each driven one with the junction variables it needs."""

    cuts: list[Cut]
    subsystems: list[BondGraph] = field(default_factory=list)
    #: subsystem index → {input name: (driving subsystem index, signal name there)}
    drives: dict[int, dict[str, tuple[int, str]]] = field(default_factory=dict)


def find_cuts(graph: BondGraph, activity, *, threshold: float) -> list[tuple[str, object, float]]:
    """(junction, bond, share) for every junction-to-junction (or two-port) bond below ``threshold``;
    ``activity`` must hold the bonds' activities (``Model.activity(bonds=True)``)."""
    if not activity.bonds:
        raise ValueError("partitioning needs the bonds' activities: Model.activity(..., bonds=True)")
    bond_activity = dict(activity.bonds)
    found = []
    for name, element in graph.elements.items():
        if not element.kind.is_junction:
            continue
        bonds = graph.bonds_of(name)
        total = sum(bond_activity[f"bond{b.index + 1}"] for b in bonds)
        for bond in bonds:
            far = graph.elements[bond.other(name)]
            if far.kind.is_one_port or total <= 0:
                continue
            share = bond_activity[f"bond{bond.index + 1}"] / total
            if share < threshold:
                found.append((name, bond, share))
    # a bond below the threshold at both its junctions is cut once, at the junction where it is weaker
    best: dict[int, tuple[str, object, float]] = {}
    for junction, bond, share in found:
        if bond.index not in best or share < best[bond.index][2]:
            best[bond.index] = (junction, bond, share)
    return [best[index] for index in sorted(best)]


def partition(graph: BondGraph, activity, *, threshold: float) -> Partition:
    """Cut the weak bonds and split the graph into driving and driven subsystems (module docstring)."""
    cuts_found = find_cuts(graph, activity, threshold=threshold)
    elements = dict(graph.elements)
    bonds = [(b.tail, b.head) for b in graph.bonds]
    cuts = []
    for junction, bond, share in cuts_found:
        far = bond.other(junction)
        variable = "f" if graph.elements[junction].kind is Kind.ONE else "e"
        source = _fresh(f"{junction}_drive", elements)
        kind = Kind.MSF if variable == "f" else Kind.MSE
        law = "flow" if variable == "f" else "effort"
        elements[source] = Element(source, kind, {law: parse(f"{junction}.{variable}")})
        bonds.remove((bond.tail, bond.head))
        bonds.append((source, far) if bond.tail == junction else (far, source))
        cuts.append(Cut(junction, far, str(bond), share, source))
    components = _components(elements, bonds)
    home = {name: k for k, names in enumerate(components) for name in names}
    order = sorted(range(len(components)), key=lambda k: _depth(k, cuts, home))
    result = Partition(cuts)
    for rank, k in enumerate(order):
        names = components[k]
        sub = BondGraph(graph.name if len(components) == 1 else f"{graph.name}_{'driving' if rank == 0 else f'driven_{rank}'}")
        for key, value in graph.parameters.items():
            sub.parameter(key, value)
        sub.tables.update(graph.tables)
        sub.inputs.update(graph.inputs)
        for name in elements:
            if name in names:
                sub.add(elements[name])
        for tail, head in bonds:
            if tail in names:
                sub.connect(tail, head)
        _carry_signals(graph, sub, names)
        result.subsystems.append(sub)
    index_of = {k: rank for rank, k in enumerate(order)}
    for cut in cuts:
        driven, driving = index_of[home[cut.source]], index_of[home[cut.junction]]
        if driven == driving:
            continue
        variable = str(next(iter(elements[cut.source].laws.values())))
        recorded = variable.replace(".", "_")
        giver = result.subsystems[driving]
        if recorded not in giver.signals:
            giver.add_signal(signal(recorded, variable))
        taker = result.subsystems[driven]
        law = "flow" if elements[cut.source].kind is Kind.MSF else "effort"
        taker.elements[cut.source] = Element(cut.source, elements[cut.source].kind, {law: parse(recorded)})
        taker.add_input(Table(recorded, ((0.0, 1.0),), (0.0, 0.0)))  # replaced by the driving run's record
        result.drives.setdefault(driven, {})[recorded] = (driving, recorded)
    return result


def _carry_signals(graph: BondGraph, sub: BondGraph, names: set[str]) -> None:
    """Give ``sub`` the signals, discrete variables and events of ``graph`` that use only its
    elements (through other signals too): a subsystem keeps its own injector timing."""
    def elements_used(exprs, seen=frozenset()) -> set[str] | None:
        used: set[str] = set()
        for expr in exprs:
            for name in expr.names():
                base, _, variable = name.rpartition(".")
                if name in graph.signals and name not in seen:
                    inner = graph.signals[name]
                    deeper = elements_used([inner.expr, *([inner.initial] if inner.initial is not None else [])],
                                           seen | {name})
                    used |= deeper
                elif variable in ("e", "f", "p", "q") and base in graph.elements:
                    used.add(base)
        return used

    def fits(exprs) -> bool:
        return elements_used(exprs) <= names

    for variable in graph.discrete.values():
        sub.add_discrete(variable)
    for item in graph.signals.values():
        if fits([item.expr, *([item.initial] if item.initial is not None else [])]):
            sub.add_signal(item)
    for event in graph.events.values():
        exprs = [event.condition, *(expr for _, expr in event.assignments),
                 *([event.guard] if event.guard is not None else [])]
        targets = {target.rpartition(".")[0] for target, _ in event.assignments if target not in graph.discrete
                   and target not in graph.signals}
        if fits(exprs) and targets <= names:
            sub.add_event(event)


def _fresh(name: str, taken) -> str:
    candidate, k = name, 1
    while candidate in taken:
        k += 1
        candidate = f"{name}{k}"
    return candidate


def _components(elements: dict, bonds: list[tuple[str, str]]) -> list[set[str]]:
    neighbours: dict[str, set[str]] = {name: set() for name in elements}
    for tail, head in bonds:
        neighbours[tail].add(head)
        neighbours[head].add(tail)
    seen: set[str] = set()
    components = []
    for start in elements:
        if start in seen:
            continue
        stack, component = [start], set()
        while stack:
            name = stack.pop()
            if name in component:
                continue
            component.add(name)
            stack.extend(neighbours[name] - component)
        seen |= component
        components.append(component)
    return components


def _depth(k: int, cuts: list[Cut], home: dict[str, int]) -> int:
    """How many cuts lie upstream of component ``k`` (0: it drives and is driven by nothing)."""
    depth, frontier, seen = 0, {k}, {k}
    while True:
        upstream = {home[c.junction] for c in cuts if home[c.source] in frontier} - seen
        if not upstream:
            return depth
        depth += 1
        seen |= upstream
        frontier = upstream


@dataclass
class PartitionRun:
    """The files written, and per subsystem the agreement of its outputs with the whole model."""

    partition: Partition
    files: list[str]
    agreements: list[list]
    summary: str


def run_partition(model, *, threshold: float, out, t_end=None, settings: dict) -> PartitionRun:
    """Partition ``model`` at ``threshold``, write DIR/<subsystem>.yaml, simulate each in turn (driving
    first, its junction variables recorded as the driven ones' inputs) and compare with the whole."""
    from pathlib import Path

    from powerbond.modelfile.writer import dumps_graph
    from powerbond.simulation.model import load

    from .compare import agreement
    from .sweep import default_outputs

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    activity = model.activity(t_end, bonds=True, **settings)
    whole = model.simulate(t_end, **settings)
    split = partition(model.graph, activity, threshold=threshold)
    files, agreements, runs = [], [], []
    for k, sub in enumerate(split.subsystems):
        for recorded, (driving, name) in split.drives.get(k, {}).items():
            source = runs[driving]
            sub.add_input(Table.of(recorded, source.t, source[name]))
        path = out / f"{sub.name}.yaml"
        path.write_text(dumps_graph(sub, model.settings, header=f"a subsystem of {model.name}, partitioned by "
                                    f"powerbond partition --threshold {threshold:g}"), encoding="utf-8")
        files.append(str(path))
        run = load(path).simulate(t_end, **settings)
        runs.append(run)
        names = default_outputs(model, set(sub.elements))
        agreements.append([agreement(name, whole[name], run[name]) for name in names])
    lines = [f"{model.name}: {len(split.cuts)} bond(s) below {threshold:g} of their junction's activity"]
    lines += [f"  cut {c.bond} at {c.junction} (share {c.share:.4g}): {c.far} driven by {c.source}" for c in split.cuts]
    if len(split.subsystems) == 1:
        lines.append("  the cuts do not split the model: one subsystem, written as it is cut")
    for path, rows in zip(files, agreements):
        lines.append(f"{path}")
        lines += [f"  {a.output:<22} NRMSE {a.nrmse:.3g}  R² {a.r2:.6f}  max error {a.max_error:.3g}" for a in rows]
    return PartitionRun(split, files, agreements, "\n".join(lines))
