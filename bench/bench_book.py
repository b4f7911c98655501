"""Book-level figures: cold and warm build time, and each notebook's execution time in a fresh kernel."""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat
from harness import Row, once
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
JB = Path(sys.executable).parent / "jupyter-book"


def _build(out):
    subprocess.run([str(JB), "build", str(ROOT), "--path-output", str(out), "-q"], check=True, capture_output=True)


def _execute(path):
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()


def run():
    out = Path(tempfile.mkdtemp(prefix="book-bench-"))
    try:
        yield Row("book", "cold build (empty output folder)", once(lambda: _build(out)), "build")
        yield Row("book", "warm build (nothing changed)", once(lambda: _build(out)), "build")
    finally:
        shutil.rmtree(out, ignore_errors=True)
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        yield Row("notebooks", f"{path.stem} in a fresh kernel", once(lambda: _execute(path)), "run", goal=15.0)
