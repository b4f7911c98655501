"""Tests of robolib.figures.statics: the free-body diagram of a link and the planar-arm sketch."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robolib.figures.statics import draw_link_free_body, sketch_planar_arm  # noqa: E402
from robolib.kinematics import Link, SerialArm, link_frames  # noqa: E402
from robolib.models import planar_3link  # noqa: E402


def _ends(patch):
    (x0, y0), (x1, y1) = patch._posA_posB
    return np.array([x0, y0]), np.array([x1, y1])


def test_free_body_has_every_force_and_moment_with_its_label(ax):
    drawn = draw_link_free_body(ax)
    texts = [t.get_text() for t in drawn["labels"]]
    for label in ("$f_i$", "$n_i$", "$-f_{i+1}$", "$-n_{i+1}$", "$C_i$", "$m_i\\,g$", "${}^iP_{i+1}$"):
        assert label in texts
    tail_i, head_i = _ends(drawn["f_i"])
    tail_j, head_j = _ends(drawn["f_i+1"])
    # f_i ends at joint i; -f_{i+1} starts at joint i+1 and is opposite to f_i (balance, eq. 5.76)
    np.testing.assert_allclose(head_j - tail_j, -(head_i - tail_i), rtol=0, atol=1e-12)
    p_tail, p_head = _ends(drawn["P_i+1"])
    np.testing.assert_allclose([p_tail, p_head], [head_i, tail_j], rtol=0, atol=1e-12)
    w_tail, w_head = _ends(drawn["weight"])
    assert w_head[1] < w_tail[1] and np.isclose(w_head[0], w_tail[0], rtol=0)   # gravity points straight down


def test_free_body_without_gravity_and_bad_com(ax):
    assert "weight" not in draw_link_free_body(ax, gravity=False)
    with pytest.raises(ValueError, match="com must be"):
        draw_link_free_body(ax, com=1.5)


def test_sketch_puts_joints_at_the_frame_origins(ax):
    arm, q = planar_3link(0.05, 0.10, 0.05), np.radians([30, 80, 0])
    drawn = sketch_planar_arm(ax, arm, q)
    np.testing.assert_allclose(drawn["points"][-1], link_frames(arm, q)[-1][:2, 3], rtol=0, atol=1e-12)
    assert len(drawn["joints"]) == 3 and [t.get_text() for t in drawn["labels"]][:3] == ["L1", "L2", "L3"]


def test_sketch_of_a_prismatic_arm_and_wrong_names(ax):
    arm = SerialArm([Link(0, 0, 0), Link(0, 0.05, 0), Link(-np.pi / 2, 0, 0.10, joint="prismatic")])
    q = [np.radians(30), np.radians(-10), 0.0]
    drawn = sketch_planar_arm(ax, arm, q, names=["L1", "d3"])
    assert len(drawn["points"]) == 3                      # base, elbow, origin of {3}
    with pytest.raises(ValueError, match="one label per drawn link"):
        sketch_planar_arm(ax, arm, q, names=["L1"])
