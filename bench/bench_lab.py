"""Each notebook's "Restart Kernel and Run All Cells" in a real JupyterLab, driven through headless Chromium.

The time runs from confirming the restart to the moment the kernel is idle
again with every code cell numbered: what an instructor waits for in a
lecture.  Compare with bench_book.py's fresh-kernel time of the same notebook.
"""

import sys
import tempfile
import time
from pathlib import Path

from harness import Row

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tests" / "browser"))
from conftest import CHROMIUM, CHROMIUM_ARGS  # noqa: E402
from lab_server import kernel_idle, lab_server, open_notebook, wait_until  # noqa: E402


def _all_run(page):
    prompts = page.locator(".jp-CodeCell .jp-InputPrompt").all_text_contents()
    return kernel_idle(page) and all(p.strip() not in ("[ ]:", "[*]:", "") for p in prompts)


def _run_all(page, name):
    page.locator(".jp-Notebook").click()
    page.keyboard.press("Escape")
    page.evaluate("() => document.querySelector('.jp-Notebook').focus()")
    page.locator("text=Kernel").first.click()
    page.locator("text=Restart Kernel and Run All Cells…").click()
    start = time.perf_counter()
    page.locator(".jp-Dialog button.jp-mod-accept").click()
    page.wait_for_function("() => document.querySelectorAll('.jp-CodeCell .jp-InputPrompt').length > 0")
    time.sleep(0.5)  # the restart clears the prompts first
    wait_until(lambda: _all_run(page), 300, f"{name}: Run All did not finish within 300 s")
    return time.perf_counter() - start


def run():
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp, lab_server(tmp) as (base, token), sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
            context = browser.new_context(viewport={"width": 1400, "height": 1000})
            page = open_notebook(context, base, token, path.name)
            seconds = _run_all(page, path.name)
            context.close()
            yield Row("jupyterlab", f"{path.stem}: Restart Kernel and Run All", seconds, "run", goal=12.0)
        browser.close()
