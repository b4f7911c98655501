"""axe-core's moderate and minor findings on every page of the built book, in light and dark mode.

    .venv/bin/python bench/accessibility.py      (after `make book` and `make browser`'s npm ci)

The browser test fails on serious and critical violations of WCAG 2.1 A and
AA; this prints the rest, with axe's best-practice rules, counted by rule, and writes them to
bench/accessibility.json.  Nothing here fails.
"""

import json
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from axe_pages import FAILING, MODES, WCAG_21_AA, axe_violations, html_pages, open_in_mode  # noqa: E402
from conftest import CHROMIUM, CHROMIUM_ARGS, serve  # noqa: E402


def main():
    from playwright.sync_api import sync_playwright

    html = ROOT / "_build" / "html"
    counts, pages = Counter(), {}
    with serve(html) as base, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        for mode in MODES:
            for path in html_pages(html):
                context, page = open_in_mode(browser, base + path, mode)
                found = [v for v in axe_violations(page, WCAG_21_AA + ["best-practice"]) if v["impact"] not in FAILING]
                context.close()
                pages[f"{path} ({mode})"] = {v["id"]: len(v["targets"]) for v in found}
                for v in found:
                    counts[(v["impact"], v["id"])] += len(v["targets"])
        browser.close()
    print(f"{'impact':<10} {'rule':<28} {'elements':>8}")
    for (impact, rule), n in sorted(counts.items()):
        print(f"{impact:<10} {rule:<28} {n:>8}")
    if not counts:
        print("no moderate or minor findings")
    (ROOT / "bench" / "accessibility.json").write_text(json.dumps(pages, indent=2, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
