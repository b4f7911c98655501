"""Tests of robolib.figures.dynamics: the two problems, the cylinder links, and the forces on an arm."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robolib.dynamics import newton_euler  # noqa: E402
from robolib.figures.dynamics import draw_cylinder_links, draw_link_forces, draw_two_problems  # noqa: E402
from robolib.kinematics import link_frames  # noqa: E402
from robolib.models import planar_2link, planar_3link  # noqa: E402

G_PLANE = (0.0, -9.81, 0.0)


def _ends(annotation):
    return np.array(annotation.xyann, dtype=float), np.array(annotation.xy, dtype=float)


def test_two_problems_names_both_directions_and_their_equations(ax):
    drawn = draw_two_problems(ax)
    assert "Newton–Euler" in drawn["inverse"].get_text() and "6.45" in drawn["inverse"].get_text()
    assert "6.115" in drawn["forward"].get_text() and "6.117" in drawn["integrate"].get_text()
    assert len(drawn["arrows"]) == 5
    for arrow in drawn["arrows"]:                 # every arrow points to the right, along its row
        tail, head = _ends(arrow)
        assert head[0] > tail[0] and np.isclose(head[1], tail[1], rtol=0)
    # the two rows differ by more than colour: the forward boxes have dashed edges
    assert drawn["forward"].get_bbox_patch().get_linestyle() != drawn["inverse"].get_bbox_patch().get_linestyle()


def test_cylinder_links_are_to_scale_and_mark_each_centre_of_mass(ax):
    L = (0.3, 0.25, 0.2)
    arm = planar_3link(*L, com=[(l / 2, 0, 0) for l in L])
    q = np.radians([30, 80, 0])
    drawn = draw_cylinder_links(ax, arm, q, 0.02, frames=False)
    assert len(drawn["bodies"]) == 3 and len(drawn["com"]) == 3
    Ts = link_frames(arm, q)
    for i, (body, com) in enumerate(zip(drawn["bodies"], drawn["com"])):
        corners = body.get_xy()[:4]
        np.testing.assert_allclose(np.linalg.norm(corners[1] - corners[0]), L[i], atol=1e-12, rtol=0)   # its length
        np.testing.assert_allclose(np.linalg.norm(corners[0] - corners[3]), 0.04, atol=1e-12, rtol=0)   # 2 R wide
        midpoint = (Ts[i, :2, 3] + Ts[i + 1, :2, 3]) / 2
        np.testing.assert_allclose(com.get_xydata()[0], midpoint, atol=1e-12, rtol=0)


def test_link_forces_are_drawn_in_the_base_frame_to_scale(ax):
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    q = np.radians([90, 0])                        # straight up: link frames turned by 90 degrees
    _, tr = newton_euler(arm, q, [0, 0], [0, 0], gravity=G_PLANE, trace=True)
    drawn = draw_link_forces(ax, arm, q, tr, f_tip=[1.0, 0, 0], scale=0.1)
    tail, head = _ends(drawn["f"][0])
    # held up, joint 1 carries both weights, 2 x 9.81 N upward in the base frame
    np.testing.assert_allclose(head - tail, [0.0, 0.1 * 19.62], atol=1e-9, rtol=0)
    tip_tail, tip_head = _ends(drawn["f_tip"])
    np.testing.assert_allclose(tip_tail, [0.0, 2.0], atol=1e-12, rtol=0)
    np.testing.assert_allclose(tip_head - tip_tail, [0.0, 0.1], atol=1e-12, rtol=0)   # x_2 points up
    assert len(drawn["F"]) == 2


def test_link_forces_refuse_a_bad_scale_and_a_trace_of_another_arm(ax):
    arm2 = planar_2link(1.0, 1.0)
    arm3 = planar_3link(0.3, 0.25, 0.2, m=[1.0, 1.0, 1.0])
    _, tr3 = newton_euler(arm3, [0, 0, 0], [0, 0, 0], [0, 0, 0], gravity=G_PLANE, trace=True)
    with pytest.raises(ValueError, match="scale"):
        draw_link_forces(ax, arm3, [0, 0, 0], tr3, scale=0.0)
    with pytest.raises(ValueError, match="trace must hold one state of a 2-link arm"):
        draw_link_forces(ax, arm2, [0, 0], tr3)


def test_cylinder_links_refuse_a_radius_that_is_not_positive(ax):
    with pytest.raises(ValueError, match="radius"):
        draw_cylinder_links(ax, planar_2link(1.0, 1.0), [0, 0], -0.02)
