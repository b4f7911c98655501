import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

from robolib.figures.rotations import angle_axis_accuracy, euler_zyz_steps, frame2d, frame_axes, label3d
from robolib.transforms import euler_zyz, rotx, roty, rotz, to_angle_axis, to_angle_axis_textbook, transform


def test_euler_zyz_steps_turns_about_the_moving_axes_and_ends_on_eq_2_72():
    alpha, beta, gamma = np.radians([40, 50, 60])
    fig = plt.figure()
    steps = euler_zyz_steps(fig, alpha, beta, gamma)
    # independent of the drawing code: each turn multiplies on the right (moving axes)
    expected = [rotz(alpha), rotz(alpha) @ roty(beta), rotz(alpha) @ roty(beta) @ rotz(gamma)]
    assert len(steps) == 3 and len(fig.axes) == 3
    for got, want in zip(steps, expected):
        np.testing.assert_allclose(got, want, atol=1e-12, rtol=0)
    np.testing.assert_allclose(steps[-1], euler_zyz(alpha, beta, gamma), atol=1e-12, rtol=0)
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["1. α = 40° about z", "2. β = 50° about y′", "3. γ = 60° about z″"]
    # the traced arc ends on the turned axis: x for the turns about z, z for the turn about y
    for ax, R, column in zip(fig.axes, steps, (0, 2, 0)):
        dotted = [line for line in ax.lines if line.get_linestyle() == ":"]
        assert len(dotted) == 1
        x, y, z = dotted[0].get_data_3d()
        np.testing.assert_allclose([x[-1], y[-1], z[-1]], R[:, column], atol=1e-12, rtol=0)
    plt.close(fig)


def test_euler_zyz_steps_names_a_bad_angle():
    fig = plt.figure()
    with pytest.raises((TypeError, ValueError), match="beta"):
        euler_zyz_steps(fig, 0.1, float("nan"), 0.2)
    plt.close(fig)


def test_frame2d_labels_the_axis_tips():
    fig, ax = plt.subplots()
    T = transform(rotz(np.pi / 2), [1.0, 2.0, 0.0])
    labels = frame2d(ax, T, "B", length=1.0)
    assert [t.get_text() for t in labels] == ["$x_{B}$", "$y_{B}$"]
    np.testing.assert_allclose(labels[0].get_position(), [1.0, 3.15], atol=1e-12, rtol=0)  # x_B points along +y
    plt.close(fig)


def test_frame_axes_and_label3d_write_their_names():
    fig = plt.figure()
    ax = frame_axes(fig.add_subplot(projection="3d"), rotx(0.3), "turned")
    assert ax.get_title() == "turned" and len(ax.collections) == 6  # two frames of three arrows
    assert label3d(ax, np.eye(4), "A", offset=(0.1, 0, 0)).get_text() == "{A}"
    plt.close(fig)


def test_angle_axis_accuracy_shows_the_textbook_formula_failing_near_pi():
    fig, axes = plt.subplots(1, 2)
    K = np.array([1.0, 2.0, 2.0]) / 3
    gaps = np.array([1e-7, 1e-2])
    methods = {"textbook": (to_angle_axis_textbook, "tab:blue"), "robolib": (to_angle_axis, "tab:orange")}
    errors = angle_axis_accuracy(axes, K, gaps, methods)
    assert set(errors) == {(m, near) for m in methods for near in (False, True)}
    assert errors[("textbook", True)][1][0] > 1e-4  # the axis near 180 degrees, from acos and 2 sin
    assert np.all(errors[("robolib", True)][1] < 1e-9) and np.all(errors[("robolib", False)][1] < 1e-9)
    assert len(axes[0].lines) == 4  # theta and K error per method
    plt.close(fig)


def test_draw_frames_and_point_names_every_axis_so_it_reads_without_colour():
    from robolib.figures.rotations import draw_frames_and_point, draw_general_mapping

    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    T = transform(rotz(np.radians(30)), [2.0, 0.5, 0.0])
    draw_frames_and_point(ax, {"U": (np.eye(4), (0, 0, 0)), "A": (T, (0, 0, 0))}, [1.0, 1.0, 1.0])
    texts = [t.get_text() for t in ax.texts]
    for letter in "xyz":
        assert texts.count(letter) == 2   # one per frame
    # the letter y of {A} sits beyond the tip of A's y axis, (-sin 30, cos 30, 0) from its origin
    y_A = [t for t in ax.texts if t.get_text() == "y"][1]
    np.testing.assert_allclose([*y_A.get_position(), y_A._z], T[:3, 3] + 1.15 * T[:3, 1], atol=1e-12, rtol=0)
    plt.close(fig)

    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    draw_general_mapping(ax, T, [1.0, 2.0, 3.0])
    assert sorted(t.get_text() for t in ax.texts if len(t.get_text()) == 1) == sorted("xyzxyzP")
    plt.close(fig)
