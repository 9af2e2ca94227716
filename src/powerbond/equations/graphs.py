"""Dependency order of the causal assignments: strongly connected components (algebraic loops)
and a greedy tearing of each loop into a few unknowns (docs/conventions.md §4)."""

from __future__ import annotations

from collections import defaultdict, deque

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components


def strong_components(count: int, edges: list[tuple[int, int]]) -> list[list[int]]:
    """Strongly connected components of a directed graph, in a topological order (sources first)."""
    if count == 0:
        return []
    if edges:
        rows, cols = zip(*edges)
        matrix = csr_matrix((np.ones(len(edges)), (rows, cols)), shape=(count, count))
    else:
        matrix = csr_matrix((count, count))
    _, labels = connected_components(matrix, directed=True, connection="strong")
    members: dict[int, list[int]] = defaultdict(list)
    for node, label in enumerate(labels):
        members[int(label)].append(node)
    successors: dict[int, set[int]] = defaultdict(set)
    indegree = {label: 0 for label in members}
    for source, target in edges:
        a, b = int(labels[source]), int(labels[target])
        if a != b and b not in successors[a]:
            successors[a].add(b)
            indegree[b] += 1
    ready = deque(sorted(label for label, degree in indegree.items() if degree == 0))
    order = []
    while ready:
        label = ready.popleft()
        order.append(sorted(members[label]))
        for nxt in sorted(successors[label]):
            indegree[nxt] -= 1
            if indegree[nxt] == 0:
                ready.append(nxt)
    return order


def is_cyclic(component: list[int], edges: set[tuple[int, int]]) -> bool:
    return len(component) > 1 or (component[0], component[0]) in edges


def tear(nodes: list[int], edges: list[tuple[int, int]], *, forced: set[int]) -> tuple[set[int], list[int]]:
    """Tear variables (nodes whose value is guessed) and the topological order of the rest.

    ``forced`` nodes are always torn (implicit equations). The rest are torn greedily, the node
    with the most in × out connections inside a remaining cycle first.
    """
    torn = set(forced)
    local = {node: index for index, node in enumerate(nodes)}
    while True:
        kept = [node for node in nodes if node not in torn]
        index = {node: i for i, node in enumerate(kept)}
        sub_edges = [(index[a], index[b]) for a, b in edges if a in index and b in index]
        edge_set = set(sub_edges)
        components = strong_components(len(kept), sub_edges)
        cyclic = [c for c in components if is_cyclic(c, edge_set)]
        if not cyclic:
            return torn, [kept[i] for component in components for i in component]
        degree_in: dict[int, int] = defaultdict(int)
        degree_out: dict[int, int] = defaultdict(int)
        for a, b in sub_edges:
            degree_out[a] += 1
            degree_in[b] += 1
        candidates = [i for component in cyclic for i in component]
        best = max(candidates, key=lambda i: (degree_in[i] * degree_out[i], -local[kept[i]]))
        torn.add(kept[best])
