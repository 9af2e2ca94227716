"""MORA: remove the least active energy elements while the retained activity stays above a threshold.

With the activity indices AI_i of the complete model's run (``Model.activity``), elements are
taken from the least active upwards and removed while

    retained = Σ_{kept} AI_i ≥ keep

would still hold after the removal; the first element whose removal would break it stops the
search. Pinned elements (kept for physical meaning, as seed 000 keeps the regulator damping) and
elements whose variables an expression uses are never removed; their activity counts as retained.
"""

from __future__ import annotations

from dataclasses import dataclass

from powerbond.errors import ModelError, Problem
from powerbond.graph import BondGraph

from .eliminate import referenced_elements, remove_elements


@dataclass(frozen=True)
class Reduction:
    """A reduced graph: the threshold, what went, what was pinned, the activity it retains."""

    keep: float
    removed: tuple[str, ...]
    pinned: tuple[str, ...]
    protected: tuple[str, ...]
    retained: float
    graph: BondGraph


def plan_removal(activity, *, keep: float, pinned=(), protected=()) -> tuple[list[str], float]:
    """The elements to remove (least active first) and the activity share the rest retains."""
    if not 0.0 < keep <= 1.0:
        raise ModelError(Problem(f"the activity to keep is a fraction in (0, 1], not {keep:g}", "--keep"))
    retained = 1.0
    removed = []
    for name, _, _ in reversed(activity.elements):
        if name in pinned or name in protected:
            continue
        share = activity.index(name)
        if retained - share < keep:
            break
        removed.append(name)
        retained -= share
    return removed, retained


def reduce_model(model, activity, *, keep: float, pinned=()) -> Reduction:
    """The reduced graph of ``model`` at threshold ``keep``, from the complete model's ``activity``."""
    ranked = {name for name, _, _ in activity.elements}
    unknown = [name for name in pinned if name not in ranked]
    if unknown:
        raise ModelError([Problem(f"not an I, C or R element of {model.name} (they are: {', '.join(sorted(ranked))})",
                                  f"--pin {name}") for name in unknown])
    protected = tuple(sorted(referenced_elements(model.graph) & ranked - set(pinned)))
    removed, retained = plan_removal(activity, keep=keep, pinned=set(pinned), protected=set(protected))
    graph = remove_elements(model.graph, removed, name=f"{model.name}_{keep:g}")
    graph.description = (f"{model.name} reduced by MORA to {retained:.4f} of its activity (threshold {keep:g}); "
                         f"removed: {', '.join(removed) or 'nothing'}")
    return Reduction(keep, tuple(removed), tuple(pinned), protected, retained, graph)


def breaking_removal(graph: BondGraph, removed) -> str | None:
    """The element of ``removed`` (in removal order) whose removal first leaves a graph without
    state equations (causal conflict, singular junction structure): removal is repeated one
    element more at a time. None when every prefix derives (the failure is in the run)."""
    from powerbond.equations import derive_equations

    removed = list(removed)
    for count in range(1, len(removed) + 1):
        try:
            derive_equations(remove_elements(graph, removed[:count]))
        except ModelError:
            return removed[count - 1]
    return None
