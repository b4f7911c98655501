"""Tests of robolib.figures.dh and of draw_link_parameters: the Chapter 3 drawings show what they say."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robolib.figures.dh import STEPS, draw_assignment_step, draw_dh_chain, offset_arm_geometry
from robolib.kinematics import link_transform
from robolib.models import puma560
from robolib.plotting import draw_link_parameters

angles = st.floats(-np.pi, np.pi, allow_nan=False)


def _ax():
    return plt.figure().add_subplot(projection="3d")


def _segment(line):
    x, y, z = line.get_data_3d()
    return np.array([x, y, z]).T


def test_the_puma_chain_labels_its_four_dimensions_and_ends_at_the_wrist_centre():
    ax = _ax()
    texts = draw_dh_chain(ax, puma560(), np.zeros(6), axes=False)
    assert [t.get_text() for t in texts] == ["$a_{2}$", "$d_{3}$", "$a_{3}$", "$d_{4}$"]
    segments = [_segment(line) for line in ax.lines]
    lengths = sorted(round(float(np.linalg.norm(s[1] - s[0])), 5) for s in segments)
    assert lengths == sorted([0.4318, 0.15005, 0.0203, 0.4318])
    assert np.allclose(segments[-1][1], [0.4318 + 0.0203, 0.15005, -0.4318], rtol=0)  # Craig's wrist centre at theta = 0
    plt.close("all")


def test_the_chain_takes_names_and_hides_an_empty_one():
    ax = _ax()
    texts = draw_dh_chain(ax, puma560(), np.zeros(6), names={"a2": "upper arm", "a3": ""}, axes=False)
    assert [t.get_text() for t in texts] == ["upper arm", "$d_{3}$", "$d_{4}$"]
    plt.close("all")


def test_each_label_stands_label_offset_off_the_middle_of_its_segment():
    ax = _ax()
    texts = draw_dh_chain(ax, puma560(), np.zeros(6), axes=False, label_offset=0.01)
    a2_mid, d3_mid = np.array([0.4318 / 2, 0, 0]), np.array([0.4318, 0.15005 / 2, 0])
    assert np.allclose(texts[0].get_position_3d(), a2_mid + [0, -0.01, 0], rtol=0)  # a length: off along -Z_2 = -Y_0
    assert np.allclose(texts[1].get_position_3d(), d3_mid + [0.01, 0, 0], rtol=0)   # an offset: off along X_{i-1}
    with pytest.raises(ValueError, match="label_offset"):
        draw_dh_chain(_ax(), puma560(), np.zeros(6), label_offset=-0.1)
    plt.close("all")


def test_the_chain_rejects_a_bad_arm():
    with pytest.raises(TypeError, match="arm"):
        draw_dh_chain(_ax(), "PUMA", np.zeros(6))
    plt.close("all")


def test_the_geometry_by_hand_at_a_quarter_turn_of_the_waist():
    g = offset_arm_geometry(np.radians([90, 0, 0]), 0.35, 0.30, 0.10)
    assert np.allclose(g["tip"], [0.10, 0.65, 0.0], rtol=0)       # e along the shoulder axis, then both links along y
    g = offset_arm_geometry(np.radians([0, 90, -90]), 0.35, 0.30, 0.10)
    assert np.allclose(g["elbow"], [0.0, -0.10, 0.35], rtol=0) and np.allclose(g["tip"], [0.30, -0.10, 0.35], rtol=0)


@settings(max_examples=50, deadline=None)
@given(angles, angles, angles)
def test_the_geometry_keeps_its_lengths_and_its_plane(t1, t2, t3):
    g = offset_arm_geometry([t1, t2, t3], 0.35, 0.30, 0.10)
    assert np.isclose(np.linalg.norm(g["elbow"] - g["hub"]), 0.35, rtol=0)
    assert np.isclose(np.linalg.norm(g["tip"] - g["elbow"]), 0.30, rtol=0)
    assert np.isclose((g["tip"] - g["hub"]) @ g["z2"], 0.0, atol=1e-12, rtol=0)   # the arm's plane, e to the side
    assert np.isclose(g["hub"] @ g["z2"], 0.10, rtol=0) and np.isclose(g["z2"] @ g["z1"], 0.0, rtol=0)


def test_the_geometry_rejects_bad_input():
    with pytest.raises(ValueError, match="q"):
        offset_arm_geometry([0.0, 0.0], 0.35, 0.30, 0.10)
    with pytest.raises(ValueError, match="a2"):
        offset_arm_geometry([0.0, 0.0, 0.0], -0.35, 0.30, 0.10)
    with pytest.raises(ValueError, match="e"):
        offset_arm_geometry([0.0, 0.0, 0.0], 0.35, 0.30, -0.10)


def test_each_step_adds_to_the_last_and_step_three_reaches_the_tool_point():
    q = np.radians([35, 40, -70])
    drawn = [draw_assignment_step(_ax(), step, q, 0.35, 0.30, 0.10) for step in range(len(STEPS))]
    for before, after in zip(drawn, drawn[1:]):
        assert after[: len(before)] == before and len(after) > len(before)
    ax = _ax()
    draw_assignment_step(ax, 3, q, 0.35, 0.30, 0.10)
    path = _segment(ax.lines[-1])                       # the dotted path from {3} to the tool point
    assert np.allclose(path[-1], offset_arm_geometry(q, 0.35, 0.30, 0.10)["tip"], rtol=0)
    assert np.isclose(np.linalg.norm(path[1] - path[0]), 0.30, rtol=0) and np.isclose(np.linalg.norm(path[2] - path[1]), 0.10, rtol=0)
    plt.close("all")


@pytest.mark.parametrize("step", [-1, 4, 1.0, True])
def test_a_step_outside_zero_to_three_is_refused(step):
    with pytest.raises(ValueError, match="step"):
        draw_assignment_step(_ax(), step, np.zeros(3), 0.35, 0.30, 0.10)
    plt.close("all")


def test_the_link_parameters_are_drawn_to_their_values():
    a, alpha, d, theta = 0.8, np.radians(50), 0.6, np.radians(60)
    ax = draw_link_parameters(_ax(), a=a, alpha=alpha, d=d, theta=theta)
    lines = {line.get_label(): _segment(line) for line in ax.lines if not line.get_label().startswith("_")}
    normal = lines[r"common normals $\hat X_{i-1}$, $\hat X_i$"]
    offset = lines[r"offset $d_i$ along $\hat Z_i$"]
    assert np.isclose(np.linalg.norm(normal[1] - normal[0]), a, rtol=0)
    assert np.isclose(np.linalg.norm(offset[1] - offset[0]), d, rtol=0)
    assert np.allclose(offset[1], link_transform(alpha, a, d, theta)[:3, 3], rtol=0)      # it ends at the origin of {i}
    twist = lines[r"twist $\alpha_{i-1}$ about $\hat X_{i-1}$"] - [a, 0, 0]
    assert np.isclose(np.arctan2(-twist[-1, 1], twist[-1, 2]), alpha, rtol=0)            # the arc ends on Z_i
    turn = lines[r"joint angle $\theta_i$ about $\hat Z_i$"] - offset[1]
    x_i = link_transform(alpha, a, d, theta)[:3, 0]
    assert np.isclose(turn[-1] @ x_i, np.linalg.norm(turn[-1]), rtol=0)                  # the arc ends on X_i
    plt.close("all")
