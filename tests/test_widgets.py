"""Tests of robolib.widgets: the names reachable from it, and the checks its views share."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402


def test_every_explorer_is_reachable_from_robolib_widgets():
    import robolib.widgets as w

    for name in w._EXPLORERS:
        assert callable(getattr(w, name)), name
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        w.nope


def test_arm_drawing_names_an_unknown_frames_choice():
    import pytest

    from robolib.models import planar_2link
    from robolib.plotting import ArmDrawing

    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match='frames must be None, "tool" or "all"'):
        ArmDrawing(ax, planar_2link(1, 1), [0, 0], frames="every")
    plt.close(fig)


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
