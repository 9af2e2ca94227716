"""The energy ledger of a vehicle run: where every joule of fuel went.

    fuel energy  = Q_LHV m_fuel
                 = combustion heat (fuel energy − indicated work)
                   + Σ losses of the R elements (engine friction, converter, shafts, brakes, tyre slip,
                     drag, rolling resistance, …) + the converter's loss (its two modulated sources' net)
                   + Σ ΔE of the I and C elements (kinetic, springs) + the potential energy gained (grade)

Each element's energy is ∫ P_in dt, integrated in the compiled loop (``activity="energy"``,
docs/conventions.md §1 for the sign). The changes of stored energy are computed *independently*
from the states (p²/2m, ½kq², ∫e dq for a nonlinear C, m g Δh from the distance and the grade), so
the closure — the ledger's sum against the fuel energy — measures the integration, not an identity.
Only the bond graph component that holds the combustion source is an energy network; the air path
is a pseudo-bond graph (pressure × mass flow is not a power) and is listed apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from powerbond.errors import ModelError, Problem
from powerbond.expr import evaluate
from powerbond.graph import Kind

from .run import FuelProperties

ENERGY = "energy:"
#: Where a vehicle's combustion source is: the mean-value engine's cylinders, or the map engine.
COMBUSTION = ("engine.core.combustion", "engine.combustion")


@dataclass(frozen=True)
class Entry:
    part: str            # the slot: engine, converter, body, …
    element: str
    category: str        # loss, stored, potential, converter, source
    energy: float        # [J]


@dataclass(frozen=True)
class Ledger:
    fuel_energy: float          # Q_LHV m_fuel [J]
    indicated_work: float       # the combustion source's work [J]
    entries: tuple[Entry, ...]
    pseudo: float               # the air path's Σ ∫ p m dt (not energy; 0 by its own balance)
    sampled: tuple[str, ...] = ()   # storage elements whose ΔE is ∫ e dq (∫ f dp) over the output rows

    @property
    def combustion_heat(self) -> float:
        return self.fuel_energy - self.indicated_work

    @property
    def accounted(self) -> float:
        """Combustion heat plus every entry [J]."""
        return self.combustion_heat + sum(e.energy for e in self.entries)

    @property
    def closure(self) -> float:
        """(fuel energy − accounted) / fuel energy."""
        return (self.fuel_energy - self.accounted) / self.fuel_energy

    def by_part(self) -> dict[str, float]:
        totals: dict[str, float] = {}
        for entry in self.entries:
            totals[entry.part] = totals.get(entry.part, 0.0) + entry.energy
        return totals

    def text(self) -> str:
        lines = [f"fuel energy            {self.fuel_energy / 1e6:12.4f} MJ",
                 f"  combustion heat      {self.combustion_heat / 1e6:12.4f} MJ  "
                 f"({self.combustion_heat / self.fuel_energy:6.1%})",
                 f"  indicated work       {self.indicated_work / 1e6:12.4f} MJ  "
                 f"({self.indicated_work / self.fuel_energy:6.1%}), of which:"]
        for part, energy in sorted(self.by_part().items(), key=lambda item: -abs(item[1])):
            lines.append(f"    {part:18s} {energy / 1e6:12.4f} MJ  ({energy / self.fuel_energy:6.2%})")
            for entry in sorted((e for e in self.entries if e.part == part), key=lambda e: -abs(e.energy)):
                if abs(entry.energy) >= 1e-4 * self.fuel_energy:
                    lines.append(f"      {entry.element:34s} {entry.category:9s} {entry.energy / 1e3:12.2f} kJ")
        lines.append(f"closure (fuel − accounted) / fuel: {self.closure:.2e}")
        return "\n".join(lines)


def energy_network(graph, start: str) -> set[str]:
    """The elements joined to ``start`` by bonds (its bond graph component)."""
    neighbours: dict[str, set[str]] = {name: set() for name in graph.elements}
    for bond in graph.bonds:
        neighbours[bond.tail].add(bond.head)
        neighbours[bond.head].add(bond.tail)
    seen, stack = set(), [start]
    while stack:
        name = stack.pop()
        if name not in seen:
            seen.add(name)
            stack.extend(neighbours[name] - seen)
    return seen


def ledger(model, result, *, heating_value: float | None = None, combustion: str | None = None) -> Ledger:
    """The ledger of ``result``, a complete run of ``model`` with ``activity="energy"``; a failed
    (partial) run or one without the energy integrals is a ModelError. The combustion source and
    the heating value are the engine's (:data:`COMBUSTION`, :meth:`FuelProperties.of`) unless given."""
    values = model.parameter_values()
    combustion = combustion or next((name for name in COMBUSTION if name in model.graph.elements), COMBUSTION[0])
    if heating_value is None:
        heating_value = FuelProperties.of(model).heating_value
    if not result.success:
        raise ModelError(Problem(f"the run failed ({result.message}); a ledger needs a complete run", "ledger"))
    if ENERGY + combustion not in result.state_names:
        raise ModelError(Problem(f"the run has no energy integrals ('{ENERGY}{combustion}'): simulate with "
                                 "activity='energy' (simulate_vehicle(..., energy=True))", "ledger"))
    graph = model.graph
    network = energy_network(graph, combustion)
    entries, pseudo, sampled = [], 0.0, []
    for name, element in graph.elements.items():
        if not element.kind.is_one_port or name == combustion:
            continue
        integral = float(result[ENERGY + name][-1])
        if name not in network:
            pseudo += integral
            continue
        part = name.split(".")[0]
        if element.kind in (Kind.I, Kind.C):
            entries.append(Entry(part, name, "stored", _stored(element, name, result, values)))
            if not _closed_form(element):
                sampled.append(name)
        elif element.kind is Kind.R:
            entries.append(Entry(part, name, "loss", integral))
        elif name.endswith(".slope"):
            entries.append(Entry(part, name, "potential", _potential(graph, result, values)))
        elif name.endswith(".weight"):   # gravity on the body's heave: m g Δz, its own ∫ P dt
            entries.append(Entry(part, name, "potential", integral))
        else:
            entries.append(Entry(part, name, "converter" if part == "converter" else "source", integral))
    fuel = heating_value * float(result["fuel_used"][-1] - result["fuel_used"][0])
    return Ledger(fuel, -float(result[ENERGY + combustion][-1]), tuple(entries), pseudo, tuple(sampled))


def _closed_form(element) -> bool:
    """Whether a storage element's ΔE has a closed form in its state (a linear I or C)."""
    return any(law in element.laws for law in ("inertia", "stiffness", "compliance"))


def _stored(element, name, result, values) -> float:
    """ΔE from the states: p²/2m (linear I), ½ k q² (linear C), else ∫ e dq or ∫ f dp by the samples."""
    laws = element.laws
    if element.kind is Kind.I:
        p = np.asarray(result[f"{name}.p"])
        if _closed_form(element):
            return float((p[-1] ** 2 - p[0] ** 2) / (2 * evaluate(laws["inertia"], values)))
        return float(np.trapezoid(np.asarray(result[f"{name}.f"]), p))
    q = np.asarray(result[f"{name}.q"])
    if _closed_form(element):
        k = evaluate(laws["stiffness"], values) if "stiffness" in laws else 1 / evaluate(laws["compliance"], values)
        return float(k * (q[-1] ** 2 - q[0] ** 2) / 2)
    return float(np.trapezoid(np.asarray(result[f"{name}.e"]), q))


def _potential(graph, result, values) -> float:
    """m g Δh, Δh = ∫ sin(atan(grade)) ds over the distance driven."""
    grade = np.asarray(result["body.grade"])
    distance = np.asarray(result["distance"])
    return float(values["body.m"] * values["body.g"] * np.trapezoid(np.sin(np.arctan(grade)), distance))


def sankey(book: Ledger, path, *, title: str = "") -> None:
    """The ledger as a Sankey picture: fuel energy in, combustion heat and each part's share out."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.sankey import Sankey

    groups: dict[str, float] = {}
    for part, energy in book.by_part().items():   # wheel_left + wheel_right → wheel
        family = part.rsplit("_", 1)[0] if part.endswith(("_left", "_right")) else part
        groups[family] = groups.get(family, 0.0) + energy
    parts = sorted(((p, e) for p, e in groups.items() if e > 5e-3 * book.fuel_energy), key=lambda item: -item[1])
    rest = book.indicated_work - sum(e for _, e in parts)
    flows = [book.fuel_energy, -book.combustion_heat] + [-e for _, e in parts]
    labels = ["fuel", "combustion heat"] + [p for p, _ in parts]
    if abs(rest) > 5e-3 * book.fuel_energy:
        flows.append(-rest)
        labels.append("other")
    outputs = len(flows) - 2
    figure = plt.figure(figsize=(10, 6))
    axes = figure.add_subplot(1, 1, 1, xticks=[], yticks=[], title=title or "energy ledger")
    diagram = Sankey(ax=axes, scale=1.0 / book.fuel_energy, unit=None, gap=0.25, head_angle=120)
    diagram.add(flows=flows, labels=[f"{label}\n{abs(f) / 1e6:.2f} MJ ({abs(f) / book.fuel_energy:.1%})"
                                     for label, f in zip(labels, flows)],
                orientations=[0, 1] + [0] + [-1] * (outputs - 1),
                pathlengths=[0.3, 0.3, 0.3] + [0.25 + 0.35 * k for k in range(outputs - 1)])
    diagram.finish()
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
