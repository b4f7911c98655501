"""The built book, as a reader's browser sees it.

Serves _build/html on 127.0.0.1 and opens every page in headless Chromium
(Debian's /usr/bin/chromium, driven by playwright).  A page fails on any
request outside the book's own server, on a console error, on an image without
alt text, and, for chapters, on math that MathJax did not typeset; one load
per page checks all of these.  The kernel-free explorers' sliders are tested
in test_explorers.py.

Run `make book` first; `make test` does.
"""

from pathlib import Path

import pytest
from conftest import serve

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"

PAGES = sorted(p.relative_to(HTML).as_posix() for p in HTML.glob("*/*.html") if p.parent.name in ("book", "notebooks"))
CHAPTERS = [p for p in PAGES if p.startswith("notebooks/")]

pytestmark = pytest.mark.skipif(not HTML.joinpath("index.html").exists(), reason="the book is not built: run `make book`")


@pytest.fixture(scope="session")
def base_url():
    with serve(HTML) as url:
        yield url


class PageVisit:
    """Opens one page and records what it asked for and what it complained about."""

    def __init__(self, browser, base_url, path, width=1280, height=900):
        self.base_url = base_url
        self.outside, self.errors = [], []
        self.context = browser.new_context(viewport={"width": width, "height": height})
        self.page = self.context.new_page()
        self.page.on("request", self._on_request)
        self.page.on("console", lambda msg: msg.type == "error" and self.errors.append(msg.text))
        self.page.on("pageerror", lambda exc: self.errors.append(str(exc)))
        self.page.goto(base_url + path, wait_until="load")
        self.page.wait_for_load_state("networkidle")

    def _on_request(self, request):
        url = request.url
        if not (url.startswith(self.base_url) or url.startswith(("data:", "blob:", "about:"))):
            self.outside.append(url)

    def wait_for_math(self):
        self.page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=20000)
        self.page.evaluate("() => MathJax.startup.promise")
        return self.page.locator("mjx-container").count()

    def close(self):
        self.context.close()


@pytest.fixture
def visit(browser, base_url):
    opened = []

    def open_page(path, **kw):
        v = PageVisit(browser, base_url, path, **kw)
        opened.append(v)
        return v

    yield open_page
    for v in opened:
        v.close()


def test_the_book_has_its_pages():
    assert "book/intro.html" in PAGES
    assert len(CHAPTERS) >= 8, CHAPTERS


@pytest.mark.parametrize("path", ["index.html"] + PAGES)
def test_page_is_self_contained_and_clean(visit, path):
    """One load per page: no outside request (typesetting included), no console error, alt text, and typeset math."""
    v = visit(path)
    v.page.wait_for_timeout(300)
    missing_alt = v.page.eval_on_selector_all(
        "img", "imgs => imgs.filter(i => !(i.getAttribute('alt') || '').trim()).map(i => i.src.slice(0, 80))"
    )
    assert missing_alt == [], f"{path} has images without alt text: {missing_alt}"
    if path in CHAPTERS or v.page.evaluate("() => !!document.querySelector('script[src*=mathjax]')"):
        typeset = v.wait_for_math()
        assert typeset > 0 or path not in CHAPTERS, f"{path}: MathJax typeset no math"
        assert v.page.locator("mjx-merror").count() == 0, f"{path}: MathJax reported a TeX error"
    assert v.outside == [], f"{path} requested outside resources: {v.outside}"
    assert v.errors == [], f"{path} logged console errors: {v.errors}"


def test_search_works_offline(visit):
    v = visit("search.html?q=rotation")
    v.page.wait_for_selector("#search-results li, ul.search li", timeout=20000)
    assert v.page.locator("ul.search li").count() > 0
    assert v.outside == []
