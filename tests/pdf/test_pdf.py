"""The PDF of the book (`make pdf`): every page of the table of contents is in it, readable as text.

Run by `make pdf` after the build; it needs _build/latex/book.pdf and poppler's pdftotext.
"""

import re
import subprocess
from pathlib import Path

import nbformat
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PDF = ROOT / "_build" / "latex" / "book.pdf"


def toc_files():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    return [toc["root"]] + [c["file"] for part in toc["parts"] for c in part["chapters"]]


def title(file):
    """The first heading of a page: a notebook's first markdown cell, or a markdown page's first line."""
    path = ROOT / file
    if path.with_suffix(".ipynb").exists():
        text = next(c.source for c in nbformat.read(path.with_suffix(".ipynb"), 4).cells if c.cell_type == "markdown")
    else:
        text = path.with_suffix(".md").read_text()
    return re.search(r"^# (.+)$", text, flags=re.M).group(1).strip()


@pytest.fixture(scope="module")
def text():
    if not PDF.exists():
        pytest.fail(f"{PDF} is missing: run 'make pdf'")
    out = subprocess.run(["pdftotext", "-layout", str(PDF), "-"], check=True, capture_output=True, text=True).stdout
    return re.sub(r"\s+", " ", out)


@pytest.mark.parametrize("file", toc_files())
def test_every_page_of_the_table_of_contents_is_in_the_pdf(text, file):
    heading = re.sub(r"\s+", " ", title(file))
    assert heading in text, f"{file}: its title {heading!r} is not in the PDF's text"


def test_the_pdf_has_the_figures_equations_and_exercises(text):
    assert text.count("Exercise") >= 40            # the exercises, numbered, come out as text
    assert "(2.80)" in text and "(6.60)" in text    # Craig's equation numbers survive
    pages = int(re.search(r"Pages:\s+(\d+)", subprocess.run(["pdfinfo", str(PDF)], capture_output=True,
                                                             text=True, check=True).stdout).group(1))
    images = subprocess.run(["pdfimages", "-list", str(PDF)], capture_output=True, text=True, check=True).stdout
    assert pages > 100 and len(images.splitlines()) - 2 >= 60   # the figures are in, not dropped
