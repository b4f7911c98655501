"""WCAG 2.1 AA in the built book: axe-core on every page in light and dark mode, and the keyboard.

A page fails on any violation of impact "serious" or "critical" under the
WCAG 2.1 A and AA rules; bench/accessibility.py reports the moderate and
minor ones.  Run `make book` first; `make test` does.
"""

from pathlib import Path

import pytest
from axe_pages import FAILING, MODES, axe_violations, html_pages, open_in_mode, switch_mode
from conftest import serve

HTML = Path(__file__).resolve().parents[2] / "_build" / "html"
pytestmark = pytest.mark.skipif(not HTML.joinpath("index.html").exists(), reason="the book is not built: run `make book`")


@pytest.fixture(scope="module")
def base_url():
    with serve(HTML) as url:
        yield url


@pytest.mark.parametrize("path", html_pages(HTML) if HTML.exists() else [])
def test_no_serious_or_critical_wcag_violation(browser, base_url, path):
    """Both colour modes on one page load: the first as the page opens, the next switched in place."""
    context, page = open_in_mode(browser, base_url + path, MODES[0])
    bad, backgrounds = [], set()
    try:
        for k, mode in enumerate(MODES):
            if k:
                switch_mode(page, mode)
            backgrounds.add(page.evaluate("() => getComputedStyle(document.body).backgroundColor"))
            bad += [f"{mode}: {v['impact']} {v['id']} ({v['help']}): {v['targets'][:3]}"
                    for v in axe_violations(page) if v["impact"] in FAILING]
    finally:
        context.close()
    assert len(backgrounds) == len(MODES), f"the page did not change colour between {MODES}: {backgrounds}"
    assert not bad, "\n".join(bad)


def test_equations_carry_assistive_mathml_for_screen_readers(browser, base_url):
    context, page = open_in_mode(browser, base_url + "notebooks/ch02_spatial_descriptions.html", "light")
    try:
        page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=20000)
        page.evaluate("() => MathJax.startup.promise")
        equations = page.locator("mjx-container").count()
        mathml = page.locator("mjx-container mjx-assistive-mml math").count()
    finally:
        context.close()
    assert equations > 20 and mathml == equations


def test_the_keyboard_reaches_the_first_explorer_and_the_arrow_keys_move_it(browser, base_url):
    context, page = open_in_mode(browser, base_url + "notebooks/ch03_forward_kinematics.html", "light")
    try:
        slider = page.locator(".robolib-explorer input[type=range]").first
        # Hundreds of stops come first (links, copy buttons, equations); asking after every press would
        # double the round trips, so the page counts focus moves and notes when the slider gets focus.
        slider.evaluate("""el => { window.rxFocusMoves = 0; window.rxReachedAt = null;
            document.addEventListener('focusin', e => { window.rxFocusMoves++;
                if (e.target === el && window.rxReachedAt === null) window.rxReachedAt = window.rxFocusMoves; }); }""")
        for presses in range(1, 1000):
            page.keyboard.press("Tab")
            if presses % 25 == 0 and page.evaluate("() => window.rxReachedAt !== null"):
                break
        else:
            pytest.fail("1000 presses of Tab never reached the first explorer's slider")
        back = page.evaluate("() => window.rxFocusMoves - window.rxReachedAt")
        for _ in range(back):
            page.keyboard.press("Shift+Tab")  # back to the slider, the way it came
        assert slider.evaluate("el => el === document.activeElement"), f"Shift+Tab {back} times did not return to it"
        readout = page.locator(".robolib-explorer .rx-readout").first
        before = (slider.input_value(), readout.inner_text())
        page.keyboard.press("ArrowRight")
        page.evaluate("() => robolibExplorers.all[0].flush()")  # the explorer redraws at the next frame
        after = (slider.input_value(), readout.inner_text())
        assert float(after[0]) == float(before[0]) + 1 and after[1] != before[1], (before[0], after[0])
        page.keyboard.press("ArrowLeft")
        assert slider.input_value() == before[0]
    finally:
        context.close()
