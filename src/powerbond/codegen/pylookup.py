"""Table lookups of the Python fallback backend, operation for operation those of ``runtime.c``
(data layout: ``codegen/data.py``; semantics: ``equations/lookup.py``)."""

from __future__ import annotations


def _cell(p, start, n, u):
    """``(i, s, inside)`` of ``u`` on the axis ``p[start:start + n]`` (``pb_cell``). NaN gives
    ``s = NaN`` in cell 0, counted inside: values are NaN, a slope is that of cell 0 (as in C)."""
    if u != u:
        return 0, u, True
    first = p[start]
    if u <= first:
        return 0, 0.0, u == first
    if u >= p[start + n - 1]:
        return n - 2, 1.0, False
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if p[start + mid] <= u:
            lo = mid
        else:
            hi = mid
    a = p[start + lo]
    return lo, (u - a) / (p[start + lo + 1] - a), True


def pb_lookup1(p, off, u):
    """1-D table at ``p[off]`` (``n, x[n], v[n]``): linear in a cell, clamped at the ends."""
    o = int(off)
    n = int(p[o])
    i, s, _ = _cell(p, o + 1, n, u)
    vi = p[o + 1 + n + i]
    return vi + s * (p[o + 2 + n + i] - vi)


def pb_slope1(p, off, u):
    """d lookup1/du: the cell's slope, 0 outside the axis."""
    o = int(off)
    n = int(p[o])
    i, _, inside = _cell(p, o + 1, n, u)
    if u != u:
        return u
    if not inside:
        return 0.0
    v = o + 1 + n + i
    return (p[v + 1] - p[v]) / (p[o + 2 + i] - p[o + 1 + i])


def _table2(p, off, u, w, which):
    """2-D table at ``p[off]`` (``nx, ny, x, y, v`` row-major); which: 0 value, 1 d/du, 2 d/dw, 3 d2/dudw."""
    o = int(off)
    nx, ny = int(p[o]), int(p[o + 1])
    xs = o + 2
    ys = xs + nx
    vs = ys + ny
    i, s, in_u = _cell(p, xs, nx, u)
    j, r, in_w = _cell(p, ys, ny, w)
    v00, v01 = p[vs + i * ny + j], p[vs + i * ny + j + 1]
    v10, v11 = p[vs + (i + 1) * ny + j], p[vs + (i + 1) * ny + j + 1]
    dx, dy = p[xs + i + 1] - p[xs + i], p[ys + j + 1] - p[ys + j]
    if which == 0:
        return (1.0 - s) * ((1.0 - r) * v00 + r * v01) + s * ((1.0 - r) * v10 + r * v11)
    if u != u or w != w:
        return u + w
    if which == 1:
        return ((1.0 - r) * (v10 - v00) + r * (v11 - v01)) / dx if in_u else 0.0
    if which == 2:
        return ((1.0 - s) * (v01 - v00) + s * (v11 - v10)) / dy if in_w else 0.0
    return (v11 - v10 - v01 + v00) / (dx * dy) if in_u and in_w else 0.0


def pb_lookup2(p, off, u, w):
    return _table2(p, off, u, w, 0)


def pb_lookup2_du(p, off, u, w):
    return _table2(p, off, u, w, 1)


def pb_lookup2_dw(p, off, u, w):
    return _table2(p, off, u, w, 2)


def pb_lookup2_duw(p, off, u, w):
    return _table2(p, off, u, w, 3)
