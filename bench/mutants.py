"""Mutation testing of robolib's core modules, and the kill rate per module.

    make mutants                     # every module in pyproject's [tool.mutmut] only_mutate
    make mutants MODULES=integrate   # only robolib/integrate.py (names separated by spaces)

mutmut plants one small bug at a time (a sign, a constant, a comparison, a
dropped argument) in a copy of robolib under _build/mutants and runs the unit
tests that reach the mutated function.  A mutant the tests fail on is
*killed*; one they pass is a *survivor*, a bug the suite would miss.  The aim
is at least 90% killed in every core module.  Nothing here fails: the rates
are printed, written to bench/mutants.json, and the survivors are listed for
review (``mutmut show <name>`` prints the change).
"""

import json
import re
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MUTMUT = [sys.executable, "-m", "mutmut"]
GOAL = 0.90
#: mutmut's word for each result; "killed" and "timeout" count as caught.
CAUGHT = {"killed", "timeout"}


def parse_results(text):
    """{module: Counter of statuses} and the survivors, from ``mutmut results --all true``.

    >>> counts, survivors = parse_results("    robolib.integrate.x_rk4__mutmut_1: killed\\n"
    ...                                   "    robolib.integrate.x_rk4__mutmut_2: survived\\n")
    >>> dict(counts["integrate"]), survivors
    ({'killed': 1, 'survived': 1}, ['robolib.integrate.x_rk4__mutmut_2'])
    """
    counts = defaultdict(Counter)
    survivors = []
    for name, status in re.findall(r"^\s*(robolib\.[\w.]+__mutmut_\d+): (\w[\w ]*)$", text, flags=re.M):
        module = name.split(".")[1]
        counts[module][status] += 1
        if status == "survived":
            survivors.append(name)
    return counts, survivors


def main(modules):
    args = [f"robolib.{m}.*" for m in modules]
    subprocess.run([*MUTMUT, "run", *args], cwd=ROOT, check=True)
    text = subprocess.run([*MUTMUT, "results", "--all", "true"], cwd=ROOT, check=True,
                          capture_output=True, text=True).stdout
    counts, survivors = parse_results(text)
    if modules:
        survivors = [name for name in survivors if name.split(".")[1] in modules]
    commit = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True,
                            text=True).stdout.strip()
    report = {}
    print(f"\n{'module':<12} {'mutants':>8} {'killed':>8} {'survived':>9} {'other':>6} {'kill rate':>10}")
    for module in sorted(counts):
        c = counts[module]
        caught = sum(c[s] for s in CAUGHT)
        judged = caught + c["survived"]
        if judged == 0 or (modules and module not in modules):
            continue  # not run this time: its earlier figures in mutants.json stand
        rate = caught / judged if judged else float("nan")
        report[module] = {"mutants": sum(c.values()), "killed": caught, "survived": c["survived"],
                          "other": sum(c.values()) - judged, "kill_rate": round(rate, 4), "commit": commit}
        mark = "meets goal" if rate >= GOAL else "BELOW GOAL"
        print(f"{module:<12} {sum(c.values()):>8} {caught:>8} {c['survived']:>9} {sum(c.values()) - judged:>6} "
              f"{rate:>9.1%}  {mark}")
    out = ROOT / "bench" / "mutants.json"
    previous = json.loads(out.read_text()) if out.exists() else {}
    previous.update(report)
    out.write_text(json.dumps(previous, indent=2, sort_keys=True) + "\n")
    print(f"\n{len(survivors)} survivors; 'mutmut show <name>' prints one.")
    for name in survivors:
        print("  ", name)


if __name__ == "__main__":
    main(sys.argv[1:])
