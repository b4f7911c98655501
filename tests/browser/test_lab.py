"""The notebooks as an instructor opens them: in a real JupyterLab, in headless Chromium.

Starts `jupyter lab` with the configuration `make lab` uses (tools/lab_config.py),
on 127.0.0.1 with a token, and opens every notebook in a fresh workspace.  A
notebook fails if a markdown cell is not rendered by jupyterlab-myst, if its
rendered markdown still shows MyST syntax (roles, directives, labels), or if
JupyterLab marks it modified once its kernel is up, before anyone touched it.
"""

import re
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from lab_server import lab_server, open_notebook, wait_until  # noqa: E402

NOTEBOOKS = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))

# What MyST source looks like when nothing rendered it.
RAW_MYST = re.compile(r"\{(term|ref|numref|eq|doc|math)\}`|^:::\{|^```\{|^\([\w-]+\)=$", re.M)


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    with lab_server(tmp_path_factory.mktemp("lab")) as server:
        yield server


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_opens_rendered_and_unmodified(browser, lab, name):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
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
    finally:
        context.close()
