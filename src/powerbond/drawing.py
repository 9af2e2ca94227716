"""Drawing a bond graph with graphviz: power half-arrows (tail → head) and causal strokes.

The causal stroke sits at the end of a bond that receives the effort (docs/conventions.md §3).
``.dot`` output needs no graphviz program; PNG/SVG/PDF need ``dot`` on the PATH.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from powerbond.causality import assign_causality
from powerbond.errors import PowerbondError
from powerbond.graph import BondGraph

INSTALL_HINT = ("the graphviz program 'dot' is not installed: install it with 'sudo apt-get install graphviz' "
                "(Debian/Ubuntu), 'brew install graphviz' (macOS) or 'conda install graphviz', "
                "or write a .dot file instead")


def to_dot(graph: BondGraph) -> str:
    import graphviz

    causality = assign_causality(graph)
    dot = graphviz.Digraph(graph.name, graph_attr={"rankdir": "LR", "fontsize": "10"},
                           node_attr={"shape": "plaintext", "fontname": "Helvetica"})
    for name, element in graph.elements.items():
        if element.kind.is_junction:
            dot.node(name, element.kind.value, xlabel=f"<<font point-size='8'>{name}</font>>", tooltip=name)
        else:
            dot.node(name, f"{element.kind.value}:{name}", tooltip=element.kind.value)
    for bond in graph.bonds:
        setter = causality.effort_from[bond.index]
        stroke_at_head = setter == bond.tail
        dot.edge(bond.tail, bond.head, label=str(bond.index + 1), dir="both",
                 arrowhead="lvee" + ("tee" if stroke_at_head else ""),
                 arrowtail="tee" if not stroke_at_head else "none", fontsize="8")
    return dot.source


def draw(graph: BondGraph, path: str | Path) -> Path:
    """Write the drawing; the format follows the suffix (.dot, .png, .svg, .pdf)."""
    path = Path(path)
    source = to_dot(graph)
    if path.suffix.lower() in (".dot", ".gv"):
        path.write_text(source)
        return path
    if shutil.which("dot") is None:
        raise PowerbondError(INSTALL_HINT)
    import graphviz

    fmt = path.suffix.lstrip(".").lower() or "png"
    graphviz.Source(source).render(outfile=str(path), format=fmt, cleanup=True)
    return path
