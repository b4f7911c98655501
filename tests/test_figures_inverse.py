"""Tests of robolib.figures.inverse: the drawings of Chapter 4."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

from robolib.figures.inverse import convergence, planar_two_solutions, puma_eight_solutions
from robolib.inverse import ik_planar3, ik_puma560
from robolib.kinematics import fk, link_frames
from robolib.models import planar_3link, puma560

PLANAR = planar_3link(0.1, 0.1, 0.05)


def test_planar_angles_are_the_geometric_method_s_and_the_arms_differ_in_style():
    q = np.radians([30, 40, 30])
    x, y = link_frames(PLANAR, q)[2][:2, 3]
    sols = ik_planar3(x, y, np.radians(100), 0.1, 0.1)
    fig, ax = plt.subplots()
    drawn = planar_two_solutions(ax, PLANAR, sols, (x, y), 0.1, 0.1)
    # theta1 of the two solutions is beta -+ psi
    assert sorted(np.degrees([drawn["beta"] - drawn["psi"], drawn["beta"] + drawn["psi"]])) == pytest.approx([30, 70])
    assert drawn["r"] == pytest.approx(np.hypot(x, y))
    styles = [{line.get_linestyle() for line in lines} for lines in drawn["arm_lines"]]
    assert len(drawn["arm_lines"]) == 2 and all(drawn["arm_lines"]) and styles[0] != styles[1]
    plt.close(fig)


def test_planar_goal_out_of_reach_is_refused():
    fig, ax = plt.subplots()
    with pytest.raises(ValueError, match="goal_xy must be within reach"):
        planar_two_solutions(ax, PLANAR, [], (0.3, 0.0), 0.1, 0.1)
    plt.close(fig)


def test_puma_subplots_say_which_solutions_are_within_the_limits():
    puma = puma560()
    T = fk(puma, np.radians([30, -40, -50, 40, 50, 20]))
    sols = ik_puma560(puma, T, within_limits=False)
    fig = plt.figure()
    drawn = puma_eight_solutions(fig, puma, sols, T)
    assert len(drawn) == 8 == len(fig.axes)
    kept = ik_puma560(puma, T)  # the solver's own limit filter, shifted by 2 pi where that helps
    gap = lambda a, b: np.max(np.abs(np.angle(np.exp(1j * (a - b)))))
    assert [ok for _, ok in drawn] == [any(gap(s, k) < 1e-9 for k in kept) for s in sols]
    assert sum(ok for _, ok in drawn) == 4
    assert all("beyond" in ax.get_title() for ax, ok in drawn if not ok)
    plt.close(fig)


def test_convergence_draws_finite_values_on_a_log_scale():
    fig, ax = plt.subplots()
    lines = convergence(ax, {"a": [1.0, 0.1, 1e-4], "b": [1.0, np.nan]})
    assert ax.get_yscale() == "log" and len(lines) == 2
    assert list(lines[1].get_xdata()) == [0]
    assert lines[0].get_linestyle() != lines[1].get_linestyle() and lines[0].get_marker() != lines[1].get_marker()
    with pytest.raises(ValueError, match="runs must name"):
        convergence(ax, {})
    with pytest.raises(ValueError, match="finite positive"):
        convergence(ax, {"c": [np.nan]})
    plt.close(fig)
