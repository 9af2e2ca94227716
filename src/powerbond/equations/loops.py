"""Ordering the causal assignments into steps, and solving algebraic loops (docs/conventions.md §4).

A cycle among the assignments is an algebraic loop. It is torn into a few unknowns (``graphs.tear``);
the remaining assignments of the loop become explicit in the unknowns, and the unknowns satisfy
``u − expr(u) = 0``. Where that system is linear and small (≤ 3 unknowns) it is solved
symbolically; otherwise it becomes an :class:`ImplicitBlock` solved by Newton's method at run
time (a linear block converges in one step). A law needed in its inverse form with no unique
symbolic inverse is an implicit equation of one unknown, solved the same way.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from .derive import Node
from .graphs import is_cyclic, strong_components, tear
from .jacobian import partial
from .laws import is_linear_in
from .program import Assign, ImplicitBlock, Step

SYMBOLIC_LIMIT = 3
#: A linear loop that a dependent storage element's imposed variable passes through is solved
#: symbolically up to this size, so that the variable can be differentiated.
DIFFERENTIABLE_LIMIT = 8


class SingularLoop(Exception):
    """An algebraic loop whose equations are singular whatever the values: a hidden constraint."""

    def __init__(self, elements: tuple[str, ...]):
        self.elements = elements
        super().__init__(f"the algebraic loop through {', '.join(elements)} is singular for any parameter values "
                         "(a loop of capacitors or a cutset of inductors closed through junctions, or an ill-posed "
                         "junction structure)")


def _is_singular(jacobian: list[list[sympy.Expr]]) -> bool:
    """The loop's Jacobian is singular at every one of a few random points (structurally singular).
    A stick–slip element's ``NAME.stuck`` is drawn as 0 or 1 at the later points: frictions that tie
    a gear set up when all of them are stuck (five clutches on a 4-degree-of-freedom planetary) are
    singular only in that mode, which a run meets as a named failure, not the model as a whole."""
    import numpy as np

    symbols = sorted({s for row in jacobian for d in row for s in d.free_symbols}, key=str)
    modes = [s.name.endswith(".stuck") for s in symbols]
    rng = np.random.default_rng(20261213)
    for attempt in range(2 + 6 * any(modes)):
        values = rng.uniform(0.6, 1.7, len(symbols))
        if attempt >= 2:
            values = np.where(modes, rng.integers(0, 2, len(symbols)), values)
        point = {s: sympy.Float(float(v)) for s, v in zip(symbols, values)}
        try:
            matrix = np.array([[float(d.xreplace(point)) for d in row] for row in jacobian], dtype=float)
        except (TypeError, ValueError):
            return False
        scale = max(1.0, float(np.max(np.abs(matrix))))
        if abs(np.linalg.det(matrix / scale)) > 1e-10:
            return False
    return True


@dataclass(frozen=True)
class Loop:
    """An algebraic loop (or an implicit law) as the report shows it."""

    elements: tuple[str, ...]
    unknowns: tuple[str, ...]
    method: str  # "symbolic" or "numeric"
    linear: bool


def order_steps(nodes: list[Node], *, symbolic_limit: int = SYMBOLIC_LIMIT) -> tuple[list[Step], list[Loop]]:
    """The nodes as straight-line steps in dependency order, loops solved (linear ones with at most
    ``symbolic_limit`` unknowns symbolically)."""
    producer = {node.target: index for index, node in enumerate(nodes)}
    edges = []
    for index, node in enumerate(nodes):
        for symbol in node.expr.free_symbols:
            source = producer.get(symbol)
            if source is not None and not (node.implicit and source == index):
                edges.append((source, index))
    edge_set = set(edges)
    steps: list[Step] = []
    loops: list[Loop] = []
    for component in strong_components(len(nodes), edges):
        if not is_cyclic(component, edge_set) and not nodes[component[0]].implicit:
            node = nodes[component[0]]
            steps.append(Assign(node.target, node.expr))
            continue
        inner_edges = [(a, b) for a, b in edges if a in component and b in component]
        block_steps, loop = _solve_loop([nodes[i] for i in component], component, inner_edges, symbolic_limit)
        steps += block_steps
        loops.append(loop)
    return steps, loops


def _solve_loop(members: list[Node], ids: list[int], edges: list[tuple[int, int]],
                symbolic_limit: int) -> tuple[list[Step], Loop]:
    by_id = dict(zip(ids, members))
    forced = {i for i in ids if by_id[i].implicit}
    torn, inner_order = tear(ids, edges, forced=forced)
    torn_nodes = [by_id[i] for i in ids if i in torn]
    inner = [by_id[i] for i in inner_order]
    unknowns = tuple(node.target for node in torn_nodes)
    residuals = [node.expr if node.implicit else node.target - node.expr for node in torn_nodes]
    # residuals as functions of the unknowns alone (inner assignments substituted)
    resolved: dict[sympy.Symbol, sympy.Expr] = {}
    for node in inner:
        resolved[node.target] = node.expr.xreplace(resolved)
    substituted = [residual.xreplace(resolved) for residual in residuals]
    elements = tuple(dict.fromkeys(node.element for node in members))
    names = tuple(str(u) for u in unknowns)
    linear = all(is_linear_in(r, unknowns) for r in substituted)
    jacobian = [[partial(r, u) for u in unknowns] for r in substituted]   # sign()'s slope: 0, not a DiracDelta
    if _is_singular(jacobian):
        raise SingularLoop(elements)
    inner_steps = [Assign(node.target, node.expr) for node in inner]
    if linear and len(unknowns) <= symbolic_limit:
        matrix = sympy.Matrix(jacobian)
        zero = {u: sympy.Integer(0) for u in unknowns}
        rhs = sympy.Matrix([-r.xreplace(zero) for r in substituted])
        solution = matrix.LUsolve(rhs)
        steps = [Assign(u, sympy.together(value)) for u, value in zip(unknowns, solution)]
        return steps + inner_steps, Loop(elements, names, "symbolic", True)
    # inside the block the inner assignments use private copies, re-assigned after it converges
    private = {node.target: sympy.Symbol(f"{node.target.name}~", real=True) for node in inner}
    block = ImplicitBlock(
        unknowns=unknowns,
        inner=tuple(Assign(private[node.target], node.expr.xreplace(private)) for node in inner),
        residuals=tuple(r.xreplace(private) for r in residuals),
        jacobian=tuple(tuple(row) for row in jacobian),
        label=", ".join(elements),
    )
    return [block] + inner_steps, Loop(elements, names, "numeric", linear)
