"""Tables: values on a 1-D or 2-D grid, linearly interpolated and clamped at the ends.

A 1-D table ``name(u)`` holds ``values[i]`` at ``axes[0][i]``; a 2-D table ``name(u, w)`` holds
``values[i * len(axes[1]) + j]`` at ``(axes[0][i], axes[1][j])`` (row-major) and is bilinear in a
cell. Outside an axis the argument is clamped to its end, so the table continues flat
(docs/tables-and-signals.md). Axes increase strictly. The data are values, not structure: a
compiled model reads them at run time, so changing a table never recompiles.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass


@dataclass(frozen=True)
class Table:
    """A named table; ``axes`` one or two increasing sequences, ``values`` row-major."""

    name: str
    axes: tuple[tuple[float, ...], ...]
    values: tuple[float, ...]
    line: int | None = None
    #: Where the data came from ("engine.csv", "trace.csv:speed"), for messages.
    source: str = ""

    @classmethod
    def of(cls, name: str, *axes_and_values, line: int | None = None, source: str = "") -> "Table":
        """``Table.of("map", x, values)`` (1-D) or ``Table.of("map", x, y, values)`` with ``values[i][j]``."""
        *axes, values = axes_and_values
        flat = [v for row in values for v in row] if len(axes) == 2 else list(values)
        return cls(name, tuple(tuple(float(a) for a in axis) for axis in axes), tuple(float(v) for v in flat),
                   line=line, source=source)

    @property
    def dims(self) -> int:
        return len(self.axes)

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(axis) for axis in self.axes)

    def problems(self) -> list[str]:
        """What makes this table unusable: sizes, non-finite numbers, axes not strictly increasing."""
        found = []
        if self.dims not in (1, 2):
            return [f"a table has one or two axes, not {self.dims}"]
        for number, axis in enumerate(self.axes, start=1):
            label = f"axis {number}" if self.dims == 2 else "the axis"
            if len(axis) < 2:
                found.append(f"{label} needs at least two points, it has {len(axis)}")
            bad = [i for i, a in enumerate(axis) if not math.isfinite(a)]
            if bad:
                found.append(f"{label} has a non-finite value at position {bad[0] + 1}")
            else:
                falling = [i for i in range(1, len(axis)) if not axis[i] > axis[i - 1]]
                if falling:
                    i = falling[0]
                    found.append(f"{label} must increase strictly: {axis[i - 1]:g} then {axis[i]:g} "
                                 f"at positions {i} and {i + 1}")
        size = math.prod(self.shape)
        if len(self.values) != size:
            shown = " x ".join(str(n) for n in self.shape)
            found.append(f"has {len(self.values)} values for a {shown} grid")
        bad = [i for i, v in enumerate(self.values) if not math.isfinite(v)]
        if bad:
            found.append(f"value {self._position(bad[0])} is not a finite number")
        return found

    def _position(self, index: int) -> str:
        if self.dims == 1:
            return f"at position {index + 1}"
        columns = self.shape[1]
        return f"at row {index // columns + 1}, column {index % columns + 1}"

    def __call__(self, *args: float) -> float:
        """The interpolated value (a reference implementation, for checks)."""
        return self.partial(*args)

    def partial(self, *args: float, orders: tuple[int, ...] | None = None) -> float:
        """The value, or with ``orders`` (0 or 1 per argument) a partial derivative: the cell's
        slope, 0 beyond the ends of an axis."""
        if len(args) != self.dims:
            raise TypeError(f"table '{self.name}' takes {self.dims} argument(s), got {len(args)}")
        orders = orders or (0,) * self.dims
        weights = []
        for axis, a, order in zip(self.axes, args, orders):
            i, s, inside = _cell(axis, float(a))
            width = axis[i + 1] - axis[i]
            weights.append((i, (1 - s, s) if order == 0 else ((-1 / width, 1 / width) if inside else (0.0, 0.0))))
        v = self.values
        if self.dims == 1:
            (i, (w0, w1)), = weights
            return w0 * v[i] + w1 * v[i + 1]
        (i, (a0, a1)), (j, (b0, b1)) = weights
        n = self.shape[1]
        return (a0 * (b0 * v[i * n + j] + b1 * v[i * n + j + 1])
                + a1 * (b0 * v[(i + 1) * n + j] + b1 * v[(i + 1) * n + j + 1]))


def _cell(axis: tuple[float, ...], u: float) -> tuple[int, float, bool]:
    """(i, s, inside): ``u`` clamped lies at ``axis[i] + s (axis[i+1] - axis[i])``, 0 <= s <= 1;
    ``inside`` is False beyond the ends (where the table is flat)."""
    inside = axis[0] <= u < axis[-1]
    u = min(max(u, axis[0]), axis[-1])
    i = min(max(bisect_right(axis, u) - 1, 0), len(axis) - 2)
    return i, (u - axis[i]) / (axis[i + 1] - axis[i]), inside
