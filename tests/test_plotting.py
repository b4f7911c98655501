"""Tests of the small drawing helpers in robolib.plotting."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robolib.plotting import (  # noqa: E402
    JUNCTION_RADIUS,
    arrow,
    block,
    block_arrow,
    servo_loop,
    signal_into_junction,
)


def test_arrow_goes_from_start_to_start_plus_vec_and_labels_the_legend(ax):
    a = arrow(ax, np.array([1.0, 2.0, 5.0]), [0.5, -1.0, 7.0], "tab:purple", label="V")
    assert a.xy == (1.5, 1.0) and a.xyann == (1.0, 2.0)
    assert a.arrow_patch is not None and a.get_annotation_clip() is False
    assert [t.get_text() for t in ax.legend().get_texts()] == ["V"]


def test_arrow_without_label_adds_no_legend_entry_and_passes_arrowprops(ax):
    arrow(ax, [0, 0], [1, 1], "k", connectionstyle="arc3,rad=0.2")
    assert ax.get_legend_handles_labels() == ([], [])
    with pytest.raises(ValueError, match="2 components"):
        arrow(ax, [0], [1, 1], "k")


def test_block_is_a_rectangle_centred_on_its_text(ax):
    rect = block(ax, 4.0, 1.0, "plant", w=2.0, h=1.0, color="0.3")
    assert rect.get_xy() == (3.0, 0.5) and rect.get_width() == 2.0 and rect.get_height() == 1.0
    assert not rect.get_fill()
    text = ax.texts[-1]
    assert text.get_text() == "plant" and text.get_position() == (4.0, 1.0)
    with pytest.raises(ValueError, match="w"):
        block(ax, 0, 0, "x", w=0)


def test_block_arrow_joins_two_points_and_names_the_signal_above_its_middle(ax):
    a = block_arrow(ax, (2.0, 1.0), (4.0, 1.0), "$f'$", dy=0.2)
    assert a.xy == (4.0, 1.0) and a.xyann == (2.0, 1.0)
    assert ax.texts[-1].get_text() == "$f'$"
    assert np.allclose(ax.texts[-1].get_position(), (3.0, 1.2), rtol=0)
    n = len(ax.texts)
    block_arrow(ax, (0, 0), (0, 1))
    assert len(ax.texts) == n + 1   # the arrow only, no label
    with pytest.raises(ValueError, match="p"):
        block_arrow(ax, (0, 0, 0), (1, 1))


def test_the_book_style_cycles_through_the_colour_blind_safe_palette():
    import matplotlib as mpl

    from robolib.plotting import PALETTE, use_book_style

    with mpl.rc_context():
        use_book_style()
        colours = mpl.rcParams["axes.prop_cycle"].by_key()["color"]
    assert colours == list(PALETTE) and len(set(PALETTE)) == len(PALETTE) == 8
    assert "#0072B2" in PALETTE and "tab:green" not in colours   # Okabe-Ito, not matplotlib's default red/green pair


@pytest.mark.parametrize(
    "last, head",
    [((3.0, 2.0), (3.0, JUNCTION_RADIUS)), ((3.0, -2.0), (3.0, -JUNCTION_RADIUS)),
     ((1.0, 0.0), (3.0 - JUNCTION_RADIUS, 0.0)), ((5.0, 0.0), (3.0 + JUNCTION_RADIUS, 0.0))],
)
def test_a_signal_into_a_junction_ends_on_the_circle_on_the_side_it_comes_from(ax, last, head):
    a = signal_into_junction(ax, 3.0, 0.0, [0.0, last[0]], [last[1], last[1]])
    assert np.allclose(a.xy, head, rtol=0, atol=1e-15) and a.xyann == last
    assert ax.lines[-1].get_xydata().tolist() == [[0.0, last[1]], list(last)]
    n = len(ax.lines)
    signal_into_junction(ax, 3.0, 0.0, [last[0]], [last[1]])   # one point: the arrow alone
    assert len(ax.lines) == n


@pytest.mark.parametrize("xs, ys", [([1.0], [1.0]), ([3.0], [0.1]), ([], []), ([0.0, 3.0], [1.0])])
def test_a_signal_that_does_not_end_straight_beside_the_junction_is_refused(ax, xs, ys):
    with pytest.raises(ValueError, match="straight above|same number"):
        signal_into_junction(ax, 3.0, 0.0, xs, ys)


@pytest.mark.parametrize("y_back, minus_above", [(2.0, True), (-2.0, False)])
def test_a_servo_loop_subtracts_the_fed_back_signal_on_the_side_it_enters(ax, y_back, minus_above):
    circle = servo_loop(ax, 1.0, 0.5, 0.0, 2.5, ([4.0, 4.0, 1.0], [0.5, y_back, y_back]), "$x_d$", "$e$")
    assert circle.center == (1.0, 0.5) and circle.get_radius() == JUNCTION_RADIUS
    texts = {t.get_text(): t.get_position() for t in ax.texts if t.get_text()}
    assert (texts["$-$"][1] > 0.5) == minus_above
    assert np.allclose(texts["$x_d$"], ((1.0 - JUNCTION_RADIUS) / 2, 0.68), rtol=0)  # above the reference's arrow
    assert np.allclose(texts["$e$"], ((1.0 + JUNCTION_RADIUS + 2.5) / 2, 0.68), rtol=0)  # above the error's
    arrows = [t for t in ax.texts if not t.get_text()]
    assert [a.xy for a in arrows] == [(1.0 - JUNCTION_RADIUS, 0.5), (2.5, 0.5),
                                      (1.0, 0.5 + JUNCTION_RADIUS if minus_above else 0.5 - JUNCTION_RADIUS)]
    with pytest.raises(ValueError, match="feedback must end"):
        servo_loop(ax, 1.0, 0.5, 0.0, 2.5, ([4.0, 4.0], [0.5, y_back]))
