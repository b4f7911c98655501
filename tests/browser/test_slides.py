"""The static lecture decks (`make slides`): each opens offline and steps through to its end.

Serves _build/slides on 127.0.0.1, blocks every request that leaves it, and
opens each deck in headless Chromium.  A deck fails on an outside request, a
console error, raw MyST syntax, math that MathJax did not typeset, too few
slides (no boundaries in the cell metadata), or a walk with the arrow keys
that does not reach the last slide.
"""

import re
from pathlib import Path

import pytest
from conftest import serve

ROOT = Path(__file__).resolve().parents[2]
SLIDES = ROOT / "_build" / "slides"
NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
RAW_MYST = re.compile(r"\{(term|ref|doc|cite|numref)\}`|:::\{|^\([\w-]+\)=$", re.M)


@pytest.fixture(scope="module")
def slides_url():
    if not SLIDES.is_dir():
        pytest.fail("the decks are not built: run `make slides` (make test does)")
    with serve(SLIDES) as url:
        yield url


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_deck_opens_offline_and_steps_to_its_end(browser, slides_url, name):
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    outside, errors = [], []

    def route(r):
        if r.request.url.startswith(slides_url) or r.request.url.startswith(("data:", "blob:")):
            return r.continue_()
        outside.append(r.request.url)
        return r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(f"{slides_url}{name}.slides.html", wait_until="load")
        page.wait_for_function("() => window.Reveal && Reveal.isReady()", timeout=20000)
        page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=20000)
        page.evaluate("() => MathJax.startup.promise")
        total = page.evaluate("() => Reveal.getTotalSlides()")
        assert total >= 5, f"{name}: only {total} slides; are the slide boundaries in the cell metadata?"
        for _ in range(total * 3):  # subslides and fragments need more than one step each
            if page.evaluate("() => Reveal.isLastSlide() && !Reveal.availableFragments().next"):
                break
            page.keyboard.press("ArrowRight" if page.evaluate("() => !Reveal.availableRoutes().down") else "ArrowDown")
        assert page.evaluate("() => Reveal.isLastSlide()"), f"{name}: the arrow keys did not reach the last slide"
        text = page.locator(".reveal .slides").text_content()
        raw = sorted(set(m.group(0) for m in RAW_MYST.finditer(text)))
        assert not raw, f"{name}: raw MyST on the slides: {raw}"
        assert page.locator("mjx-container").count() > 0, f"{name}: no typeset math"
        assert page.locator("mjx-merror").count() == 0, f"{name}: MathJax reported a TeX error"
        assert outside == [], f"{name}: requests outside the deck's folder: {outside[:5]}"
        assert errors == [], f"{name}: console errors: {errors[:5]}"
    finally:
        context.close()
