"""Start JupyterLab as `make lab` does, on a free port with a token, for the browser test and the benchmark.

    with lab_server(tmp_dir) as (base_url, token):
        ...  # open f"{base_url}/lab/tree/notebooks/ch01_introduction.ipynb?token={token}"

Settings and workspaces live in ``tmp_dir``, so that neither the user's are
read or changed.  Every cell is kept in the page (no windowing), as in
``make lab`` (tools/lab_settings/overrides.json), so that every one can be
checked.
"""

import contextlib
import secrets
import socket
import subprocess
import sys
import time
from pathlib import Path
from urllib.request import urlopen

ROOT = Path(__file__).resolve().parents[1]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def lab_server(tmp_dir):
    tmp_dir = Path(tmp_dir)
    port, token = _free_port(), secrets.token_hex(16)
    cmd = [sys.executable, "-m", "jupyterlab", "--config=tools/lab_config.py", "--no-browser",
           f"--port={port}", f"--IdentityProvider.token={token}",
           f"--LabApp.user_settings_dir={tmp_dir / 'settings'}", f"--LabApp.workspaces_dir={tmp_dir / 'workspaces'}"]
    server = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                urlopen(f"{base}/api/status?token={token}", timeout=1)
                break
            except OSError:
                time.sleep(0.5)
        else:
            raise RuntimeError("JupyterLab did not start within 60 s")
        yield base, token
    finally:
        server.terminate()
        server.wait(timeout=30)


# 180 s: on a loaded two-core machine JupyterLab took over 60 s to render the first MyST cell of Chapters 2-6
# (in a fresh clone's make test); each of them passed when run again on its own.
def open_notebook(context, base, token, name, timeout=180):
    """Open ``name`` in a fresh workspace and wait until its kernel is idle; returns the page."""
    page = context.new_page()
    page.goto(f"{base}/lab/workspaces/{name[:-6]}/tree/notebooks/{name}?token={token}&reset")
    page.wait_for_selector(".jp-Notebook .jp-MarkdownCell .myst", timeout=timeout * 1000)
    wait_until(lambda: kernel_idle(page), timeout, f"{name}: the kernel did not become idle within {timeout} s")
    return page


def _all_run(page):
    prompts = page.locator(".jp-CodeCell .jp-InputPrompt").all_text_contents()
    return kernel_idle(page) and all(p.strip() not in ("[ ]:", "[*]:", "") for p in prompts)


def run_all(page, name, timeout=300):
    """Run "Restart Kernel and Run All Cells" from the menu; returns the seconds until every code cell has run."""
    page.locator(".jp-Notebook").click()
    page.keyboard.press("Escape")
    page.evaluate("() => document.querySelector('.jp-Notebook').focus()")
    page.locator("text=Kernel").first.click()
    page.locator("text=Restart Kernel and Run All Cells…").click()
    start = time.perf_counter()
    page.locator(".jp-Dialog button.jp-mod-accept").click()
    page.wait_for_function("() => document.querySelectorAll('.jp-CodeCell .jp-InputPrompt').length > 0")
    time.sleep(0.5)  # the restart clears the prompts first
    wait_until(lambda: _all_run(page), timeout, f"{name}: Run All did not finish within {timeout} s")
    return time.perf_counter() - start


def kernel_idle(page):
    return "Idle" in page.locator("#jp-main-statusbar").inner_text()


def wait_until(condition, timeout, message):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(message)
        time.sleep(0.2)
