"""The run-time parameter vector: named values first, then the tables' data (codegen layout).

Entry ``i < n_parameters`` is the value named ``parameter_names[i]``; a name ``table:NAME`` or
``input:NAME`` holds the offset at which that table's data start, after the named entries:

* 1-D: ``n, x[0..n-1], v[0..n-1]``;
* 2-D: ``nx, ny, x[0..nx-1], y[0..ny-1], v[i*ny + j]``.

The generated lookups (``runtime.c``, ``pyruntime.py``) read exactly this layout, so new data never
need a recompilation. This module does not import sympy.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

TABLE_PREFIX, INPUT_PREFIX = "table:", "input:"


def table_data(axes, values) -> list[float]:
    """One table's block of the parameter vector."""
    block = [float(len(axis)) for axis in axes]
    for axis in axes:
        block += [float(a) for a in axis]
    return block + [float(v) for v in values]


def pack_parameters(parameter_names, values: Mapping[str, float], tables: Mapping[str, object],
                    inputs: Mapping[str, object]) -> np.ndarray:
    """The vector for ``parameter_names``: ``values[name]`` for plain names, offsets for tables
    (``tables[NAME]`` / ``inputs[NAME]``, objects with ``axes`` and ``values``) and their data after."""
    head: list[float] = []
    data: list[float] = []
    n = len(parameter_names)
    for name in parameter_names:
        for prefix, source in ((TABLE_PREFIX, tables), (INPUT_PREFIX, inputs)):
            if name.startswith(prefix):
                table = source[name[len(prefix):]]
                head.append(float(n + len(data)))
                data += table_data(table.axes, table.values)
                break
        else:
            head.append(float(values[name]))
    return np.array(head + data, dtype=float)
