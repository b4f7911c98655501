"""The notebooks as an instructor opens them: in a real JupyterLab, in headless Chromium.

Starts `jupyter lab` with the configuration `make lab` uses (tools/lab_config.py),
on 127.0.0.1 with a token, and opens every notebook in a fresh workspace.  A
notebook fails if a markdown cell is not rendered by jupyterlab-myst, if its
rendered markdown still shows MyST syntax (roles, directives, labels), if
JupyterLab marks it modified once its kernel is up, before anyone touched it,
if an equation shows a number the book does not (jupyterlab-myst numbers every
display by itself), or if the page logs a console error.  Then every cell is run ("Restart Kernel
and Run All Cells", as in a lecture), and each live explorer's first slider is
moved one step with the keyboard: its picture must be redrawn.
"""

import re
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from lab_server import lab_server, open_notebook, run_all, wait_until  # noqa: E402

NOTEBOOKS = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))

# What MyST source looks like when nothing rendered it.
RAW_MYST = re.compile(r"\{(term|ref|numref|eq|doc|math|cite)\}`|^:::\{|^```\{|^\([\w-]+\)=$", re.M)


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    with lab_server(tmp_path_factory.mktemp("lab")) as server:
        yield server


# Console output of JupyterLab itself, not of the notebook: a version notice of a bundled extension.
NOT_OURS = ("Unsatisfied version",)


def _console_errors(messages):
    return sorted({m.text for m in messages if m.type == "error" and not m.text.startswith(NOT_OURS)})


def _image_sources(output):
    return output.locator("img").evaluate_all("imgs => imgs.map(i => i.src)")


def _explorers_redraw(page, name):
    """Move the first slider of every live explorer one step with the keyboard; returns those that did not redraw."""
    outputs = page.locator(".jp-OutputArea-output:has(.widget-slider)")
    stuck = []
    for k in range(outputs.count()):
        output = outputs.nth(k)
        handle = output.locator(".widget-slider .noUi-handle").first
        label = output.locator(".widget-slider .widget-label").first.inner_text()
        before = _image_sources(output)
        handle.focus()
        page.keyboard.press("ArrowRight")
        try:
            wait_until(lambda: _image_sources(output) != before, 10, "")
        except AssertionError:
            stuck.append(f"explorer {k + 1} ({label})")
    assert outputs.count() > 0 or name == "ch01_introduction.ipynb", f"{name}: no live explorer found after Run All"
    return stuck


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_opens_rendered_and_unmodified(browser, lab, name):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    messages = []
    context.on("console", messages.append)
    try:
        page = open_notebook(context, *lab, name)
        time.sleep(2)  # JupyterLab writes the kernel's metadata just after it connects
        tab = page.locator(".lm-TabBar-tab.jp-mod-current")
        assert "jp-mod-dirty" not in (tab.get_attribute("class") or ""), f"{name} is marked modified on opening"
        cells = page.locator(".jp-MarkdownCell").count()
        rendered = page.locator(".jp-MarkdownCell .myst")  # jupyterlab-myst's output; the source editor is hidden
        wait_until(lambda: rendered.count() == cells, 30, f"{name}: not every markdown cell rendered by MyST in 30 s")
        text = "\n".join(rendered.all_text_contents())
        raw = sorted(set(m.group(0) for m in RAW_MYST.finditer(text)))
        assert not raw, f"{name}: raw MyST in the rendered markdown: {raw}"
        assert not _console_errors(messages), f"{name}: console errors on opening: {_console_errors(messages)}"
        # Equation numbers as in the book: Craig's, from \tag, and no second number of jupyterlab-myst's own.
        auto = page.locator('.jp-MarkdownCell .myst a[title="Link to this Equation"]:visible').count()
        assert auto == 0, f"{name}: {auto} equations show jupyterlab-myst's own number (tools/lab_custom/custom.css)"

        run_all(page, name)
        errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']")
        tracebacks = [t for t in errors.all_inner_texts() if "Traceback" in t or "Error" in t]
        assert not tracebacks, f"{name}: Run All raised: {tracebacks[0][:400]}"
        stuck = _explorers_redraw(page, name)
        assert not stuck, f"{name}: moving a slider with the keyboard did not redraw: {stuck}"
        assert not _console_errors(messages), f"{name}: console errors while running: {_console_errors(messages)}"
    finally:
        context.close()
