"""Number each chapter's exercises by chapter: Exercise 3.1, 3.2, ... (vision: V.1, V.2, ...).

sphinx-exercise numbers exercises through the whole book, so Chapter 2 would
start at "Exercise 5".  This gives every ``{exercise}`` directive ``:nonumber:``
and a subtitle with its chapter number instead.  It is idempotent: run it
after adding or reordering exercises.

    python tools/number_exercises.py notebooks/*.ipynb
"""

import re
import sys
from pathlib import Path

import nbformat

DIRECTIVE = re.compile(r"^(?P<fence>:{3,}|`{3,})\{exercise\}[^\n]*\n(?P<options>(?::[^\n]*\n)*)", re.M)


def chapter_of(path):
    m = re.match(r"ch0*(\d+)_", Path(path).name)
    return m.group(1) if m else "V"


def number(path):
    nb = nbformat.read(path, as_version=4)
    prefix, k = chapter_of(path), 0

    def replace(m):
        nonlocal k
        k += 1
        options = "".join(line + "\n" for line in m.group("options").splitlines() if line.strip() != ":nonumber:")
        return f"{m.group('fence')}{{exercise}} {prefix}.{k}\n{options}:nonumber:\n"

    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = DIRECTIVE.sub(replace, cell.source)
    nbformat.write(nb, path)
    return k


if __name__ == "__main__":
    for p in sys.argv[1:]:
        print(f"{p}: {number(p)} exercises")
