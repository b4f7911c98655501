"""Each notebook's "Restart Kernel and Run All Cells" in a real JupyterLab, driven through headless Chromium.

The time runs from confirming the restart to the moment the kernel is idle
again with every code cell numbered: what an instructor waits for in a
lecture.  Compare with bench_book.py's fresh-kernel time of the same notebook.
Each notebook is run three times and the median is reported, with the
fastest and slowest run in the row's name: on a small shared machine one
run can differ from the next by a third.
"""

import sys
import tempfile
from pathlib import Path

from harness import Row

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tests" / "browser"))
from conftest import CHROMIUM, CHROMIUM_ARGS  # noqa: E402
from lab_server import lab_server, open_notebook, run_all  # noqa: E402

RUNS = 3


def run():
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp, lab_server(tmp) as (base, token), sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
            context = browser.new_context(viewport={"width": 1400, "height": 1000})
            page = open_notebook(context, base, token, path.name)
            runs = sorted(run_all(page, path.name) for _ in range(RUNS))
            context.close()
            yield Row("jupyterlab", f"{path.stem}: Restart Kernel and Run All (median of {RUNS}, "
                      f"{runs[0]:.1f} to {runs[-1]:.1f} s)", runs[RUNS // 2], "run", goal=12.0)
        browser.close()
