"""The student edition (`make student`): no solution left, and every self-check still answers.

Builds the edition of each notebook in memory, then executes it in a fresh
kernel: it must run top to bottom, and each exercise cell must say that there
is no answer yet.
"""

import importlib.util
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("student_edition", ROOT / "tools" / "student_edition.py")
student = importlib.util.module_from_spec(spec)
spec.loader.exec_module(student)

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_student_edition_has_no_solution_and_its_self_checks_say_no_answer_yet(path):
    original = nbformat.read(path, as_version=4)
    nb = student.student_edition(nbformat.read(path, as_version=4))
    sources = [cell.source for cell in nb.cells]
    assert not any(":::{solution" in s for s in sources), f"{path.stem}: a solution marker is left"
    assert not any("assert self_check(" in s for s in sources), f"{path.stem}: a solution cell is left"
    assert not any("folded away" in s for s in sources), f"{path.stem}: the text still promises folded solutions"
    exercises = [cell for cell in nb.cells if student.is_exercise_cell(cell)]
    n_exercises = sum(cell.cell_type == "markdown" and cell.source.lstrip().startswith(":::{exercise}")
                      for cell in original.cells)
    assert n_exercises > 0 and len(exercises) >= 1
    assert all(cell.outputs == [] for cell in exercises)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
    for cell in exercises:
        text = "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")
        assert "No answer yet" in text, f"{path.stem}: an exercise cell printed {text!r}"
