"""The book's explorers in the browser: how long one slider move takes to recompute and redraw.

Opens each built chapter page in headless Chromium (the browser tests' own)
and, for every explorer, moves its sliders through 200 values with the page's
hook ``robolibExplorers.time``: each move sets a slider, runs the explorer's
update (the computation, ported from robolib, and the new SVG or canvas
drawing) and forces the page's layout.  The goal is one frame at 60 Hz, 16.7 ms; the
median and the 95th percentile are reported (the slowest move, printed too,
is mostly the machine's other work or a garbage collection).
Chapter 6's explorer simulates 2 s of the arm (200 RK4 steps of its forward
dynamics) on every torque move.  Run `make book` first (or name another build
with ``BOOK_HTML``); without a built book this benchmark yields nothing.
"""

import os
import sys
from pathlib import Path

from harness import Row

ROOT = Path(__file__).resolve().parents[1]
HTML = Path(os.environ.get("BOOK_HTML", ROOT / "_build" / "html"))  # the built book, or another build of it
sys.path.insert(0, str(ROOT / "tests" / "browser"))
from conftest import CHROMIUM, CHROMIUM_ARGS, serve  # noqa: E402

PAGES = ["ch02_spatial_descriptions", "ch03_forward_kinematics", "ch04_inverse_kinematics",
         "ch05_jacobians_statics", "ch06_dynamics", "ch07_trajectory_generation", "ch09_linear_control",
         "ch11_force_control", "robot_vision"]
FRAME = 1 / 60
MOVES = 200


def run():
    if not (HTML / "index.html").exists():
        print("  explorers: the book is not built (make book); skipped", flush=True)
        return
    from playwright.sync_api import sync_playwright

    with serve(HTML) as base, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        for name in PAGES:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.goto(f"{base}notebooks/{name}.html", wait_until="load")
            page.wait_for_function("() => window.robolibExplorers && robolibExplorers.all.length > 0", timeout=20000)
            kinds = page.evaluate("() => robolibExplorers.all.map(e => e.kind)")
            for i, kind in enumerate(kinds):
                page.evaluate(f"() => robolibExplorers.time({i}, 20)")  # warm up the JIT
                t = page.evaluate(f"() => robolibExplorers.time({i}, {MOVES})")
                label = f"{name}: {kind} #{i + 1}, one slider move"
                yield Row("explorers", f"{label} (median)", t["median"] / 1e3, "update", goal=FRAME)
                yield Row("explorers", f"{label} (95th percentile)", t["p95"] / 1e3, "update", goal=FRAME)
                print(f"    {label}: mean {t['mean']:.2f} ms, slowest of {MOVES} {t['worst']:.1f} ms", flush=True)
            page.close()
        browser.close()
