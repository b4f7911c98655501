"""Tests of the kernel-free scrubber."""

import json
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from robolib.widgets import scrubber  # noqa: E402


def _line_scrubber(values):
    fig, ax = plt.subplots()
    (line,) = ax.plot([0, 1], [0, 0])
    ax.set_ylim(-2, 2)
    return scrubber(fig, lambda v: line.set_ydata([0, v]), values, "slope", alt="a line of varying slope")


def test_one_distinct_frame_per_value_and_a_range_input():
    s = _line_scrubber([-1.0, 0.0, 1.0])
    data = json.loads(re.search(r'class="robolib-scrubber-data">(.*?)</script>', s.html).group(1))
    assert len(data["frames"]) == 3 and len(set(data["frames"])) == 3
    assert data["labels"] == ["-1", "0", "1"]
    assert 'type="range" min="0" max="2"' in s.html
    assert 'alt="a line of varying slope"' in s.html
    assert "http" not in s.html  # nothing loaded from outside


def test_same_input_gives_the_same_html():
    assert _line_scrubber([0.0, 1.0]).html == _line_scrubber([0.0, 1.0]).html


def test_scrubber_needs_values_and_alt_text():
    fig, _ = plt.subplots()
    with pytest.raises(ValueError, match="at least 2"):
        scrubber(fig, lambda v: None, [1.0], "x", alt="x")
    with pytest.raises(ValueError, match="alt"):
        scrubber(fig, lambda v: None, [1.0, 2.0], "x")


def test_every_explorer_is_reachable_from_robolib_widgets():
    import robolib.widgets as w

    for name in w._EXPLORERS:
        assert callable(getattr(w, name)), name
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        w.nope


def test_two_scrubbers_that_differ_only_after_their_first_frame_get_different_ids():
    import re

    def slider(values):  # same first frame, label and value labels ("0", "1"); only the second picture differs
        fig, ax = plt.subplots()
        (line,) = ax.plot([0, 1], [0, 0])
        ax.set_ylim(-2, 2)
        return scrubber(fig, lambda v: line.set_ydata([0, v]), values, "slope", fmt="{:.0f}", alt="a line")

    a, b = slider([0.0, 1.2]), slider([0.0, 1.4])
    id_a = re.search(r'id="(scrub-\w+)"', a._repr_html_()).group(1)
    id_b = re.search(r'id="(scrub-\w+)"', b._repr_html_()).group(1)
    assert id_a != id_b


def test_arm_drawing_names_an_unknown_frames_choice():
    import pytest

    from robolib.models import planar_2link
    from robolib.plotting import ArmDrawing

    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match='frames must be None, "tool" or "all"'):
        ArmDrawing(ax, planar_2link(1, 1), [0, 0], frames="every")
    plt.close(fig)


def test_scrubber_closes_its_figure_when_a_check_fails():
    import pytest

    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="alt must describe"):
        scrubber(fig, lambda v: None, [0.0, 1.0], "x", alt="")
    assert not plt.fignum_exists(fig.number)


def test_threshold_scrubber_takes_a_whole_float_level_and_names_a_bad_one():
    import numpy as np
    import pytest

    from robolib.widgets.vision import threshold_scrubber

    img = (np.add.outer(np.arange(8), np.arange(16)) * 8).astype(np.uint8)
    assert threshold_scrubber(img, [100.0, 120]).html.count("data:image/png") >= 2
    with pytest.raises(ValueError, match="whole gray levels"):
        threshold_scrubber(img, [100.5, 120])


@pytest.mark.parametrize("module, view", [("kinematics", "ArmView"), ("dynamics", "EllipseView"),
                                          ("dynamics", "TorqueView")])
def test_a_view_names_a_starting_pose_of_the_wrong_length_before_drawing(module, view):
    import importlib

    from robolib.models import planar_2link

    widgets = importlib.import_module(f"robolib.widgets.{module}")
    before = plt.get_fignums()
    with pytest.raises(ValueError, match=r"q0 must have shape \(2,\)"):
        getattr(widgets, view)(planar_2link(1.0, 0.7), [0.1, 0.2, 0.3])
    assert plt.get_fignums() == before   # nothing half-drawn is left open


def test_a_scrubber_carries_a_png_still_of_its_first_picture_for_formats_without_javascript():
    fig, ax = plt.subplots(figsize=(4, 3))
    (line,) = ax.plot([0, 1], [0, 0])
    s = scrubber(fig, lambda v: line.set_ydata([0, v]), [0, 0.5, 1], "slope", alt="a line")
    assert s._repr_png_().startswith(b"\x89PNG") and s._repr_png_() == s.still
    frames = json.loads(re.search(r'robolib-scrubber-data">(.*?)</script>', s.html).group(1))["frames"]
    import base64
    import io

    from PIL import Image

    still = Image.open(io.BytesIO(s.still))
    start = Image.open(io.BytesIO(base64.b64decode(frames[1].split(",", 1)[1])))
    assert still.width == start.width and still.height > start.height   # the frame, with the note below it
