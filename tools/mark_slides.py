"""Set each cell's slide boundary (``slideshow.slide_type``) from the chapter's structure.

    python tools/mark_slides.py notebooks/*.ipynb

A ``#`` or ``##`` heading starts a slide, a ``###`` heading or an exercise a
sub-slide (reached with the down arrow), and everything else continues the
slide it follows; cells tagged ``remove-cell`` are skipped.  JupyterLab's
slideshow (jupyterlab-rise) and ``make slides`` both read this metadata, so
an author may change a cell's type in JupyterLab's property inspector; rerun
this after adding sections, and keep the changes by hand that you want.
Only metadata changes: the outputs, and so nbval, are untouched.
"""

import sys

import nbformat


def slide_type(cell):
    """The boundary a cell gets from its structure.

    >>> slide_type(nbformat.v4.new_markdown_cell("## Worked example"))
    'slide'
    >>> slide_type(nbformat.v4.new_markdown_cell(":::{exercise}\\n:label: ex-1\\nWhy?\\n:::"))
    'subslide'
    >>> slide_type(nbformat.v4.new_code_cell("x = 1"))
    '-'
    """
    if "remove-cell" in cell.metadata.get("tags", []):
        return "skip"
    if cell.cell_type == "markdown":
        first = cell.source.lstrip().split("\n", 1)[0]
        if first.startswith(("# ", "## ")):
            return "slide"
        if first.startswith("### ") or first.startswith(":::{exercise}"):
            return "subslide"
    return "-"


def mark(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        cell.metadata.setdefault("slideshow", {})["slide_type"] = slide_type(cell)
    nbformat.write(nb, path)


if __name__ == "__main__":
    for p in sys.argv[1:]:
        mark(p)
        print(p)
