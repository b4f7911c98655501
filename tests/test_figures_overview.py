import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pytest

from robolib.figures.overview import CHAPTERS, USES, draw_chapter_map


def test_every_chapter_gets_a_box_taught_ones_solid_and_every_use_an_arrow():
    fig, ax = plt.subplots()
    boxes = draw_chapter_map(ax)
    assert set(boxes) == set(CHAPTERS)
    for key, (_, _, taught) in CHAPTERS.items():
        assert (boxes[key].get_linestyle() == "-") is taught
    arrows = [t for t in ax.texts if isinstance(t, matplotlib.text.Annotation)]
    labels = sorted(t.get_text() for t in ax.texts if not isinstance(t, matplotlib.text.Annotation))
    assert len(arrows) == len(USES) and labels == sorted(label for label, _, _ in CHAPTERS.values())
    ends = {(a.xy, a.xyann) for a in arrows}
    assert ends == {(CHAPTERS[b][1], CHAPTERS[a][1]) for a, b in USES}
    plt.close(fig)


def test_the_map_fits_its_boxes():
    fig, ax = plt.subplots()
    draw_chapter_map(ax)
    x0, x1 = ax.get_xlim()
    assert x0 < min(x for _, (x, _), _ in CHAPTERS.values()) - 1.6 and x1 > max(x for _, (x, _), _ in CHAPTERS.values()) + 1.6
    plt.close(fig)


def test_an_arrow_to_a_missing_chapter_is_named():
    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="chapter '12'"):
        draw_chapter_map(ax, uses=[("1", "12")])
    plt.close(fig)


def test_the_legend_tells_the_two_box_styles_apart_by_line_style():
    fig, ax = plt.subplots()
    draw_chapter_map(ax)
    handles = ax.get_legend().get_patches()
    # a legend copies its handles' dash pattern but reports every patch as "solid"
    assert [h._dash_pattern[1] is None for h in handles] == [True, False]
    assert handles[0].get_facecolor() != handles[1].get_facecolor()
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "a chapter of this book", "named only, not taught"]
    plt.close(fig)
    fig, ax = plt.subplots()
    draw_chapter_map(ax, legend=False)
    assert ax.get_legend() is None
    plt.close(fig)
