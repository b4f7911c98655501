"""A small timing harness for the benchmarks.  Benchmarks print figures; they never pass or fail."""

import time
from dataclasses import dataclass


@dataclass
class Row:
    """One benchmark figure: ``seconds`` per ``unit``, with an optional goal in the same unit."""

    topic: str
    name: str
    seconds: float
    unit: str = "call"
    goal: float = None

    def as_dict(self):
        return {"topic": self.topic, "name": self.name, "seconds": self.seconds, "unit": self.unit, "goal": self.goal}


def best_time(fn, repeat=5, min_time=0.2):
    """The best of ``repeat`` runs of the mean time per call of ``fn()``, each run lasting >= ``min_time`` s."""
    number = 1
    while True:
        start = time.perf_counter()
        for _ in range(number):
            fn()
        elapsed = time.perf_counter() - start
        if elapsed >= min_time or number >= 1 << 20:
            break
        number *= 2
    best = elapsed / number
    for _ in range(repeat - 1):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - start) / number)
    return best


def once(fn):
    """Wall time of a single call of ``fn()`` (for slow things like a book build)."""
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start
