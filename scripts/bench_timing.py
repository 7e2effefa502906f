"""The one timing helper of the benchmarks: a median after a warm-up call."""

from __future__ import annotations

import statistics
import time


def median_ms(fn, repeats: int, *, warmup: bool = True) -> float:
    """Median wall time of ``fn()`` in milliseconds over ``repeats`` calls.

    The warm-up call keeps JIT compilation, cache loads and first-touch allocations
    out of the measurement.
    """
    if warmup:
        fn()
    times = []
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return float(statistics.median(times))
