"""Book-level figures: cold and warm build time, the PDF's build time and page count,
and each notebook's execution time in a fresh kernel."""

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


def _build_pdf(out):
    subprocess.run([str(JB), "build", str(ROOT), "--all", "--builder", "pdflatex", "--path-output", str(out), "-q"],
                   check=True, capture_output=True)


def _pages(pdf):
    info = subprocess.run(["pdfinfo", str(pdf)], check=True, capture_output=True, text=True).stdout
    return int(next(line.split()[-1] for line in info.splitlines() if line.startswith("Pages:")))


def _execute(path):
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()


def run():
    out = Path(tempfile.mkdtemp(prefix="book-bench-"))
    try:
        yield Row("book", "cold build (empty output folder)", once(lambda: _build(out)), "build")
        yield Row("book", "warm build (nothing changed)", once(lambda: _build(out)), "build")
        if shutil.which("latexmk") and shutil.which("pdfinfo"):
            seconds = once(lambda: _build_pdf(out))
            yield Row("book", f"PDF build ({_pages(out / '_build' / 'latex' / 'book.pdf')} pages)", seconds, "build")
    finally:
        shutil.rmtree(out, ignore_errors=True)
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        yield Row("notebooks", f"{path.stem} in a fresh kernel", once(lambda: _execute(path)), "run", goal=15.0)
