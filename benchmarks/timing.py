"""What the benchmark scripts share: the best of several wall times."""

from __future__ import annotations

import time


def best(function, repeats: int) -> float:
    """The shortest of ``repeats`` wall times of ``function()`` [s]."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)
