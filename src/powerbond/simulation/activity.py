"""Activity (seed 000 §2.3, Louca's MORA): how much energy flows through each element.

For a run of a model over a scenario, each energy element's activity and activity index are

    A_i = ∫_0^T |P_i(t)| dt  [J],          AI_i = A_i / Σ_j A_j,

where the sum runs over the I, C and R elements only (MORA's energy elements). Sources,
junctions, TF and GY are never ranked: the sources' activity is reported beside the table, and
every bond's activity in a table of its own (for partitioning). The integrals are extra states
of the compiled model (``equations/activity.py``), integrated with its own steps, so they do not
depend on the output interval.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from powerbond.graph import Kind

#: The activity and energy states' prefixes, as equations/activity.py names them (not imported: it needs sympy).
PREFIX = "activity:"
ENERGY_PREFIX = "energy:"
RANKED = (Kind.I, Kind.C, Kind.R)


@dataclass(frozen=True)
class Activity:
    """The ranked energy elements and the sources' and bonds' activities of one run [J]."""

    model: str
    t_end: float
    elements: tuple[tuple[str, str, float], ...]  # (name, kind, activity), most active first
    sources: tuple[tuple[str, float], ...]
    #: every bond's activity (empty unless asked for: ``Model.activity(bonds=True)``)
    bonds: tuple[tuple[str, float], ...]

    @property
    def total(self) -> float:
        """Σ A of the ranked elements [J]."""
        return float(sum(a for _, _, a in self.elements))

    def index(self, name: str) -> float:
        """AI of element ``name``."""
        for element, _, value in self.elements:
            if element == name:
                return value / self.total if self.total > 0 else 0.0
        raise KeyError(f"'{name}' is not an energy element (I, C or R) of {self.model}")

    def retained(self, names) -> float:
        """Σ AI of the elements ``names`` (the activity a reduced model keeping them retains)."""
        return float(sum(self.index(name) for name in names))

    def to_dataframe(self):
        """Columns ``element, kind, activity, index, cumulative``, most active first."""
        import pandas as pd

        total = self.total
        index = np.array([a / total if total > 0 else 0.0 for _, _, a in self.elements])
        return pd.DataFrame({"element": [n for n, _, _ in self.elements], "kind": [k for _, k, _ in self.elements],
                             "activity": [a for _, _, a in self.elements], "index": index,
                             "cumulative": np.cumsum(index)})

    def write(self, path: str | Path) -> Path:
        """The ranked table as CSV (columns ``element, activity, index, cumulative, kind``)."""
        path = Path(path)
        frame = self.to_dataframe()[["element", "activity", "index", "cumulative", "kind"]]
        frame.to_csv(path, index=False, float_format="%.10g")
        return path

    def text(self) -> str:
        """The table as a modeller reads it, the sources beside it."""
        frame = self.to_dataframe()
        lines = [f"{self.model}: activity over {self.t_end:g} s, Σ A = {self.total:.6g} J (I, C and R elements)",
                 f"{'element':<24} {'kind':<4} {'activity [J]':>14} {'index':>9} {'cumulative':>11}"]
        for row in frame.itertuples():
            lines.append(f"{row.element:<24} {row.kind:<4} {row.activity:>14.6g} {row.index:>9.5f} {row.cumulative:>11.5f}")
        if self.sources:
            lines.append("sources (not ranked): " + ", ".join(f"{n} {a:.6g} J" for n, a in self.sources))
        return "\n".join(lines)

    def plot(self, path: str | Path) -> Path:
        """A ranked bar chart of the activity indices, with the cumulative share."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        frame = self.to_dataframe()
        figure, axes = plt.subplots(figsize=(max(6.0, 0.35 * len(frame) + 2), 4.5))
        axes.bar(range(len(frame)), frame["index"], color="tab:blue")
        axes.set_xticks(range(len(frame)), frame["element"], rotation=60, ha="right", fontsize=8)
        axes.set_ylabel("activity index")
        twin = axes.twinx()
        twin.plot(range(len(frame)), frame["cumulative"], color="tab:red", marker=".")
        twin.set_ylim(0, 1.05)
        twin.set_ylabel("cumulative", color="tab:red")
        axes.set_title(f"{self.model}: activity over {self.t_end:g} s")
        figure.tight_layout()
        figure.savefig(path, dpi=120)
        plt.close(figure)
        return Path(path)


def rank(model, result) -> Activity:
    """The :class:`Activity` of ``result``, a run of ``model`` with ``activity="elements"`` or ``"bonds"``."""
    final = {name[len(PREFIX):]: float(result.states[-1, i]) for i, name in enumerate(result.state_names)
             if name.startswith(PREFIX)}
    graph = model.graph
    ranked = sorted(((name, e.kind.value, final[name]) for name, e in graph.elements.items() if e.kind in RANKED),
                    key=lambda row: (-row[2], row[0]))
    sources = tuple((name, final[name]) for name, e in graph.elements.items() if e.kind.is_source)
    def of_bond(bond) -> float | None:  # a one-port element's bond carries that element's activity
        ends = [end for end in (bond.tail, bond.head) if graph.elements[end].kind.is_one_port]
        return final[ends[0]] if ends else final.get(f"bond{bond.index + 1}")

    every = [(f"bond{b.index + 1}", of_bond(b)) for b in graph.bonds]
    bonds = tuple(every) if all(value is not None for _, value in every) else ()
    return Activity(model.name, float(result.t[-1]), tuple(ranked), sources, bonds)
