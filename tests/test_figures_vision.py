"""The vision chapter's drawings (robolib.figures.vision): what each draws, and its bad input."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robolib import vision as vis  # noqa: E402
from robolib.figures import vision as figs  # noqa: E402


@pytest.fixture
def axes_pair():
    fig, axes = plt.subplots(1, 2)
    yield axes
    plt.close(fig)


def test_vidicon_has_its_parts_and_the_beam_ends_on_the_mosaic(axes_pair):
    parts = figs.vidicon_schematic(axes_pair[0])
    texts = [t.get_text() for t in parts["labels"]]
    for words in ("lens", "electron\ngun", "photoconductive\nmosaic", "transparent\nmetallic film"):
        assert words in texts
    assert any("V = I R" in t for t in texts)
    mosaic = parts["mosaic"]
    x_end, y_end = parts["beam"].get_xdata()[0], parts["beam"].get_ydata()[0]
    assert mosaic.get_x() <= x_end <= mosaic.get_x() + mosaic.get_width() + 1e-9
    assert mosaic.get_y() <= y_end <= mosaic.get_y() + mosaic.get_height()
    assert len(parts["plates"]) == 4


@pytest.mark.parametrize("n_lines", [4, 12])
def test_raster_scan_alternates_the_fields(axes_pair, n_lines):
    drawn = figs.raster_scan(axes_pair[0], n_lines)
    styles = [line.get_linestyle() for line in drawn["lines"]]
    assert styles == ["-", "--"] * (n_lines // 2)
    assert len(drawn["returns"]) == n_lines - 2
    ys = [line.get_ydata()[0] for line in drawn["lines"]]
    assert ys == sorted(ys, reverse=True)  # each line below the last


@pytest.mark.parametrize("n_lines, exc", [(5, ValueError), (2, ValueError), (4.0, TypeError), (True, TypeError)])
def test_raster_scan_names_a_bad_line_count(axes_pair, n_lines, exc):
    with pytest.raises(exc, match="n_lines"):
        figs.raster_scan(axes_pair[0], n_lines)


def test_ccd_readout_reads_the_bottom_row_first(axes_pair):
    q = np.random.default_rng(0).uniform(0, 1, (3, 4))
    out = figs.ccd_readout(*axes_pair, q)
    assert len(out["sites"]) == 12 and len(out["registers"]) == 4 + 1
    np.testing.assert_array_equal(out["samples"][:4], q[-1])
    np.testing.assert_array_equal(out["samples"].reshape(3, 4)[::-1], q)


@pytest.mark.parametrize("charges", [np.ones((9, 2)), np.ones(4), [[0.5, 1.5]], [[-0.1, 0.2]]])
def test_ccd_readout_rejects_bad_charges(axes_pair, charges):
    with pytest.raises(ValueError, match="charges"):
        figs.ccd_readout(*axes_pair, charges)


def test_a_figure_function_wants_axes():
    with pytest.raises(TypeError, match="ax must be a matplotlib Axes"):
        figs.raster_scan("not axes")
    with pytest.raises(TypeError, match="ax_rebuilt must be a matplotlib Axes"):
        figs.pixel_row_panels(plt.gca(), None, [1, 2], [1.0, 2.0], {})
    plt.close("all")


def test_parts_found_boxes_every_part():
    img, mask, n = vis.make_scene((96, 128), n_parts=3, seed=2, noise=0.0, return_mask=True)
    binary = vis.threshold(img, vis.otsu_threshold(img))
    parts = vis.find_parts(binary)
    fig, axes = plt.subplots(1, 3)
    boxes = figs.parts_found(axes, img, binary, parts)
    assert len(boxes) == len(parts) == n
    with pytest.raises(ValueError, match="three axes"):
        figs.parts_found(axes[:2], img, binary, parts)
    plt.close(fig)


def test_otsu_panels_mark_the_threshold_and_show_its_binary_image():
    img = vis.make_scene((64, 80), n_parts=2, seed=1)
    hist = vis.histogram(img)
    t = vis.otsu_threshold(img)
    fig = plt.figure()
    out = figs.otsu_panels(fig, img, hist, vis.between_class_variance(hist), t, tries=(30, 230))
    np.testing.assert_array_equal(out["binary"][1].images[0].get_array(), vis.threshold(img, t))
    assert [a.get_title() for a in out["binary"]] == ["t = 30", f"t = {t} (Otsu)", "t = 230"]
    np.testing.assert_allclose(out["criterion"].lines[0].get_ydata(), vis.between_class_variance(hist), rtol=0, atol=1e-12)
    plt.close(fig)


def test_square_wave_and_pixel_row_panels_draw_the_computed_curves(axes_pair):
    lines = figs.square_wave_panels(*axes_pair, vis.square_wave_series, *vis.square_wave_terms(15))
    t = lines[3].get_xdata()
    np.testing.assert_allclose(lines[3].get_ydata(), vis.square_wave_series(t, 15), rtol=0, atol=1e-12)
    assert len({(line.get_linestyle(), line.get_color()) for line in lines}) == len(lines)
    pixels, row = vis.pixel_row()
    rebuilt = {k: vis.fourier_reconstruct(row, k) for k in (2, 4)}
    drawn = figs.pixel_row_panels(*axes_pair, pixels, row, rebuilt)
    np.testing.assert_allclose(drawn[1].get_ydata(), rebuilt[4], rtol=0, atol=1e-12)
    assert drawn[0].get_marker() != drawn[1].get_marker()
