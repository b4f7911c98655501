"""The notebooks as an instructor opens them: in a real JupyterLab, in headless Chromium.

Starts `jupyter lab` with the configuration `make lab` uses (tools/lab_config.py),
on 127.0.0.1 with a token, and opens every notebook in a fresh workspace.  A
notebook fails if a markdown cell is not rendered by jupyterlab-myst, if its
rendered markdown still shows MyST syntax (roles, directives, labels), or if
JupyterLab marks it modified once its kernel is up, before anyone touched it.
"""

import re
import secrets
import socket
import subprocess
import sys
import time
from pathlib import Path
from urllib.request import urlopen

import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))

# What MyST source looks like when nothing rendered it.
RAW_MYST = re.compile(r"\{(term|ref|numref|eq|doc|math)\}`|^:::\{|^```\{|^\([\w-]+\)=$", re.M)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    port, token = free_port(), secrets.token_hex(16)
    # Settings and workspaces of its own, so that the test neither reads nor changes the user's.
    settings = tmp_path_factory.mktemp("lab-settings")
    tracker = settings / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings"
    tracker.parent.mkdir(parents=True)
    tracker.write_text('{"windowingMode": "none"}')  # every cell in the page, so every one is checked
    cmd = [sys.executable, "-m", "jupyterlab", "--config=tools/lab_config.py", "--no-browser",
           f"--port={port}", f"--IdentityProvider.token={token}", f"--LabApp.user_settings_dir={settings}",
           f"--LabApp.workspaces_dir={tmp_path_factory.mktemp('lab-workspaces')}"]
    server = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    for _ in range(120):
        try:
            urlopen(f"{base}/api/status?token={token}", timeout=1)
            break
        except OSError:
            time.sleep(0.5)
    else:
        server.terminate()
        pytest.fail("JupyterLab did not start within 60 s")
    yield base, token
    server.terminate()
    server.wait(timeout=30)


def kernel_idle(page):
    return "Idle" in page.locator("#jp-main-statusbar").inner_text()


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_opens_rendered_and_unmodified(browser, lab, name):
    base, token = lab
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    try:
        page.goto(f"{base}/lab/workspaces/test-{name[:-6]}/tree/{name}?token={token}&reset")
        page.wait_for_selector(".jp-Notebook .jp-MarkdownCell .myst", timeout=60000)
        deadline = time.monotonic() + 60
        while not kernel_idle(page):
            assert time.monotonic() < deadline, f"{name}: the kernel did not become idle within 60 s"
            time.sleep(0.5)
        time.sleep(2)  # JupyterLab writes the kernel's metadata just after it connects
        tab = page.locator(".lm-TabBar-tab.jp-mod-current")
        assert "jp-mod-dirty" not in (tab.get_attribute("class") or ""), f"{name} is marked modified on opening"
        cells = page.locator(".jp-MarkdownCell").count()
        rendered_cells = page.locator(".jp-MarkdownCell .myst")  # jupyterlab-myst's output; the source editor is hidden
        deadline = time.monotonic() + 30  # it renders cell by cell, after the notebook appears
        while rendered_cells.count() < cells and time.monotonic() < deadline:
            time.sleep(0.5)
        assert rendered_cells.count() == cells, f"{name}: {cells - rendered_cells.count()} markdown cells not rendered by MyST"
        rendered = "\n".join(rendered_cells.all_text_contents())
        raw = sorted(set(m.group(0) for m in RAW_MYST.finditer(rendered)))
        assert not raw, f"{name}: raw MyST in the rendered markdown: {raw}"
    finally:
        context.close()
