"""Write the student edition of the notebooks into _build/student/: the book without its solutions.

    python tools/student_edition.py

Each notebook keeps its text, code, figures and self-checks.  Left out: every
cell from a ``:::{solution-start}`` to its ``:::{solution-end}`` (both
included), so no solution is left to read.  The exercise cells, where a
student writes an answer (``answer = None`` and a ``self_check`` call), have
their outputs cleared, as they are before a student runs them; the expected
answers are not in any cell but computed in ``robolib.answers``, so the
self-checks still work and say "No answer yet" until an answer is put in.
"""

import re
import sys
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
from build_slides import without_solutions  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "_build" / "student"


def is_exercise_cell(cell):
    """A code cell where the student answers: it calls self_check and asserts nothing."""
    return cell.cell_type == "code" and "self_check(" in cell.source and "assert" not in cell.source


# The book's sentence about the folded solutions, which this edition has none of.
FOLDED = re.compile(r"(;|\s)\s*[Tt]he solutions are folded away(?:\s+below\s+each\s+exercise)?\.")


def student_edition(nb):
    """The notebook without solutions, its exercise cells' outputs cleared.

    >>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("Run it.  The solutions are folded away.")])
    >>> student_edition(nb).cells[0].source
    'Run it.'
    """
    nb = without_solutions(nb)
    for cell in nb.cells:
        if is_exercise_cell(cell):
            cell.outputs, cell.execution_count = [], None
        elif cell.cell_type == "markdown":
            cell.source = FOLDED.sub(lambda m: "." if m.group(1) == ";" else "", cell.source)
    return nb


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        nb = student_edition(nbformat.read(path, as_version=4))
        nbformat.write(nb, OUT / path.name)
        print(f"{OUT.relative_to(ROOT)}/{path.name}", flush=True)


if __name__ == "__main__":
    main()
