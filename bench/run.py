"""Run every benchmark in bench/ and print the figures as a table and as JSON.

    python bench/run.py            # all topics
    python bench/run.py kinematics # only bench_kinematics.py

Each ``bench/bench_<topic>.py`` has a ``run()`` that yields ``harness.Row``
objects.  Nothing here fails on time: a figure over its goal is marked, not
raised.  The JSON is also written to bench/results.json.
"""

import importlib
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))


def human(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def main(topics):
    names = sorted(p.stem for p in HERE.glob("bench_*.py"))
    if topics:
        names = [n for n in names if n.removeprefix("bench_") in topics]
    rows = []
    for name in names:
        module = importlib.import_module(name)
        for row in module.run():
            rows.append(row)
            print(f"  {row.topic}: {row.name}: {human(row.seconds)} per {row.unit}", flush=True)
    width = max([len(r.name) for r in rows] + [10])
    print()
    print(f"{'topic':<12} {'benchmark':<{width}} {'time':>12} {'per':<14} {'goal':>10}  ")
    print("-" * (width + 56))
    for r in rows:
        goal = human(r.goal) if r.goal else ""
        mark = "" if not r.goal else ("meets goal" if r.seconds <= r.goal else "OVER GOAL")
        print(f"{r.topic:<12} {r.name:<{width}} {human(r.seconds):>12} {r.unit:<14} {goal:>10}  {mark}")
    payload = [r.as_dict() for r in rows]
    (HERE / "results.json").write_text(json.dumps(payload, indent=2) + "\n")
    print()
    print(json.dumps(payload))


if __name__ == "__main__":
    main(sys.argv[1:])
