"""The timer of the benchmarks: the smallest time of repeated calls."""

import time
from collections.abc import Callable


def best(
    fn: Callable[[], object],
    repeat: int,
    *,
    clock: Callable[[], float] = time.perf_counter,
    warmup: bool = False,
) -> float:
    """Smallest time (s, by ``clock``: wall by default, ``time.process_time`` for CPU) of
    ``repeat`` calls of ``fn``; with ``warmup`` one untimed call first (compilation, caches)."""
    if warmup:
        fn()
    times = []
    for _ in range(repeat):
        start = clock()
        fn()
        times.append(clock() - start)
    return min(times)
