"""Tests of Chapter 7's drawings in robolib.figures.trajectory: what is drawn, checked without pixels."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robolib import trajectory as tr  # noqa: E402
from robolib.figures import trajectory as figs  # noqa: E402


@pytest.fixture
def three_axes():
    fig, axes = plt.subplots(3, 1)
    yield axes
    plt.close(fig)


def test_profiles_draw_position_velocity_and_acceleration_of_each_trajectory(three_axes):
    t = np.linspace(0.0, 3.0, 31)
    paths = {"cubic": tr.cubic(15.0, 75.0, 3.0), "quintic": tr.quintic(15.0, 75.0, 3.0)}
    drawn = figs.profiles(three_axes, paths, t, points=([0.0, 3.0], [15.0, 75.0]), marks=[1.0, 2.0], lines=True)
    assert [len(drawn[k]) for k in ("q", "qd", "qdd")] == [2, 2, 2]
    for key, i in (("q", 0), ("qd", 1), ("qdd", 2)):  # each line is the trajectory's own numbers
        np.testing.assert_allclose(drawn[key][1].get_ydata(), paths["quintic"](t)[i], rtol=0, atol=1e-12)
    assert drawn["q"][0].get_linestyle() != drawn["q"][1].get_linestyle()  # told apart without colour
    assert drawn["points"].get_xydata().tolist() == [[0.0, 15.0], [3.0, 75.0]]
    assert len(drawn["marks"]) == 6  # two marks on each of the three axes
    assert three_axes[1].get_ylabel() == "velocity (deg/s)"


def test_tool_paths_draw_the_top_view_and_optionally_the_side(ax):
    line = np.array([[0.5, -0.2, 0.1], [0.4, 0.4, 0.1]])
    drawn = figs.tool_paths(ax, {"line": line})
    assert drawn["top"][0].get_xydata().tolist() == line[:, :2].tolist() and drawn["side"] == []
    fig, axes = plt.subplots(1, 2)
    drawn = figs.tool_paths(axes, {"line": line}, unit_scale=1000.0)
    np.testing.assert_allclose(drawn["side"][0].get_xydata(), 1000 * line[:, [0, 2]], rtol=0, atol=1e-12)
    assert axes[1].get_ylabel() == "z (mm)"
    plt.close(fig)


def test_joint_rates_draw_one_line_per_joint_and_the_limit(ax):
    qd = np.arange(12.0).reshape(2, 6)
    drawn = figs.joint_rates(ax, [0.0, 1.0], qd, limit=4.0)
    assert [line.get_label() for line in drawn["lines"]] == [f"joint {j}" for j in range(1, 7)]
    assert [line.get_ydata()[0] for line in drawn["limit"]] == [4.0, -4.0]
    assert len({line.get_color() for line in drawn["lines"]}) == 6
    assert len({line.get_linestyle() for line in drawn["lines"]}) >= 4  # matplotlib names custom dashes '--' or ':'


def test_joint_rates_can_put_the_legend_beside_the_axes(ax):
    drawn = figs.joint_rates(ax, [0.0, 1.0], np.zeros((2, 6)), legend_outside=True)
    ax.figure.canvas.draw()
    legend, frame = drawn["legend"].get_window_extent(), ax.get_window_extent()
    assert legend.x0 >= frame.x1  # right of the axes: it hides no curve
    assert len(drawn["legend"].get_texts()) == 6


def test_reach_top_view_marks_the_points_out_of_reach_inside_the_hole(ax):
    p = np.array([[0.5, 0.0, 0.0], [0.05, 0.0, 0.0], [-0.5, 0.0, 0.0]])
    drawn = figs.reach_top_view(ax, p, [True, False, True], 0.15)
    assert drawn["missed"].get_xdata().tolist() == [0.05] and len(drawn["reached"].get_xdata()) == 2
    assert drawn["hole"].get_radius() == 0.15


def test_peak_rates_are_on_log_axes_with_the_speed_over_distance_line(ax):
    drawn = figs.peak_rates(ax, [0.01, 0.02], [1146.0, 573.0], speed=0.2)
    assert ax.get_xscale() == ax.get_yscale() == "log"
    x, y = drawn["estimate"].get_data()
    np.testing.assert_allclose(y * x / 1000, np.degrees(0.2), rtol=1e-12, atol=0)  # (v / d) in deg/s, d in mm


def test_peak_rates_label_their_ticks_with_plain_numbers(ax):
    figs.peak_rates(ax, [0.005, 0.01, 0.02, 0.04, 0.08], [2261.0, 1141.0, 572.0, 286.0, 143.0], speed=0.2)
    ax.figure.canvas.draw()
    assert ax.get_xticks().tolist() == [5.0, 10.0, 20.0, 40.0, 80.0]  # the measured distances, mm
    assert [t.get_text() for t in ax.get_xticklabels()] == ["5", "10", "20", "40", "80"]
    assert [t.get_text() for t in ax.get_yticklabels()] == ["100", "200", "500", "1000", "2000"]
    assert not any(t.get_text() for t in ax.get_xticklabels(minor=True))  # no crowded minor labels


def test_solution_branches_draw_the_angle_and_the_map_of_solutions():
    fig, axes = plt.subplots(2, 1)
    fits = np.zeros((4, 8), bool)
    fits[:2, 3] = True
    fits[1:, 4] = True
    fits[3, 6] = True
    drawn = figs.solution_branches(axes, np.linspace(0, 1, 4), {"a": [0, 50, 100, 170]}, (-160, 160), fits)
    assert [len(b) for b in drawn["bars"]] == [0, 0, 0, 1, 1, 0, 1, 0]
    bar = drawn["bars"][3][0]
    assert [bar.get_x(), bar.get_x() + bar.get_width()] == [0.0, 0.5]  # points 0 and 1, each with its half-step
    assert bar.get_hatch() != drawn["bars"][4][0].get_hatch()  # the two shoulders, told apart without colour
    assert drawn["followed"] is None
    plt.close(fig)


def test_solution_branches_draw_the_followed_angle_as_a_band_under_the_branches():
    fig, axes = plt.subplots(2, 1)
    followed = [0.0, 50.0, np.nan, np.nan]
    drawn = figs.solution_branches(axes, np.linspace(0, 1, 4), {"a": [0, 50, 100, 170]}, (-160, 160),
                                   np.zeros((4, 8), bool), followed=followed)
    band = drawn["followed"]
    np.testing.assert_array_equal(band.get_ydata(), followed)
    line = drawn["lines"][0]
    assert band.get_linewidth() > line.get_linewidth() and band.get_zorder() < line.get_zorder()  # wide, underneath
    with pytest.raises(ValueError, match="followed must have the shape of s"):
        figs.solution_branches(axes, [0, 1], {"a": [0, 1]}, (-1, 1), np.zeros((2, 8), bool), followed=[0.0])
    plt.close(fig)


def test_bad_input_is_named(ax):
    with pytest.raises(TypeError, match="ax must be matplotlib Axes, got str"):
        figs.joint_rates("axes", [0], [[0]])
    with pytest.raises(ValueError, match="axes must be 3 matplotlib Axes, got 1"):
        figs.profiles(ax, {"c": tr.cubic(0, 1, 1)}, [0, 1])
    fig, axes = plt.subplots(3, 1)
    with pytest.raises(ValueError, match="trajectories must name at least one"):
        figs.profiles(axes, {}, [0, 1])
    plt.close(fig)
    with pytest.raises(ValueError, match=r"qd must have shape \(2, n\)"):
        figs.joint_rates(ax, [0, 1], [1, 2])
    with pytest.raises(ValueError, match="distances"):
        figs.peak_rates(ax, [0.0, 0.1], [1.0, 2.0])
    with pytest.raises(ValueError, match=r"must have shape \(m, 3\)"):
        figs.tool_paths(ax, {"flat": [[0, 0], [1, 1]]})


def test_the_via_explorer_gives_the_page_the_points_and_a_slider_for_each_of_them():
    """The kernel-free explorer of Chapter 7: its JSON holds the points, times and sliders the page computes from."""
    from robolib.widgets import web
    from robolib.widgets.trajectory import SCHEME_NAMES, SCHEMES, via_paths, via_web

    points, times = [10.0, 40.0, 60.0, 20.0, 30.0], [0.0, 1.0, 2.5, 3.5, 5.0]
    e = via_web(points, times, acc=150.0, span=50.0)
    assert isinstance(e, web.WebExplorer) and e.kind == "via" and e.still[1:4] == b"PNG"
    d = e.data
    assert d["points"] == points and d["times"] == times and d["acc"] == 150.0 and d["timed"] == 2
    assert [row[:2] for row in d["schemes"]] == [[s, SCHEME_NAMES[s]] for s in SCHEMES]
    by_name = {s["name"]: s for s in d["sliders"]}
    assert list(by_name) == ["via1", "via2", "via3", "time2", "acc", "t"]
    for i in (1, 2, 3):  # each interior point on its own slider, span degrees either side, in degrees
        s = by_name[f"via{i}"]
        assert (s["min"], s["value"], s["max"], s["label"]) == (points[i] - 50, points[i], points[i] + 50, f"via {i} (deg)")
    assert times[1] < by_name["time2"]["min"] < 2.5 < by_name["time2"]["max"] < times[3]  # the times stay in order
    assert (by_name["acc"]["value"], by_name["t"]["min"], by_name["t"]["max"], by_name["t"]["value"]) == (150.0, 0.0, 5.0, 2.5)
    assert "via points 40, 60, 20 degrees" in e.caption and "time of via 2" in e.caption
    # another via point's time on the slider, and a starting time
    e = via_web(points, times, acc=150.0, timed=1, t=0.5)
    assert e.data["timed"] == 1 and [s["name"] for s in e.data["sliders"]][3] == "time1"
    assert e.data["sliders"][-1]["value"] == 0.5
    # what the page computes is via_paths: robolib's paths through the moved point
    moved = via_paths([10.0, 40.0, 90.0, 20.0, 30.0], times, 150.0)
    assert list(moved) == list(SCHEME_NAMES.values())
    np.testing.assert_allclose(moved[SCHEME_NAMES["continuous"]](2.5)[0], 90.0, rtol=0, atol=1e-12)
    v = moved[SCHEME_NAMES["heuristic"]].info["velocities"][:, 0]
    # 10 -> 40 -> 90 keeps rising at via 1: the mean of the two slopes; 40 -> 90 -> 20 turns back at via 2: zero
    assert np.isclose(v[1], (30.0 + 50.0 / 1.5) / 2, rtol=0, atol=1e-12)
    assert v[2] == 0.0


def test_the_via_explorer_refuses_an_end_point_too_slow_a_blend_and_two_joints():
    from robolib.widgets.trajectory import via_paths, via_web

    with pytest.raises(ValueError, match="timed must be an interior via point, 1 to 3, got 4"):
        via_web([10.0, 40.0, 60.0, 20.0, 30.0], [0.0, 1.0, 2.5, 3.5, 5.0], timed=4)
    with pytest.raises(ValueError, match="too small for an LSPB through the points as given"):
        via_web([10.0, 100.0, 60.0], [0.0, 1.0, 2.0], acc=150.0)
    assert "linear segments, parabolic blends" not in via_paths([10.0, 100.0, 60.0], [0.0, 1.0, 2.0], 150.0)
    with pytest.raises(ValueError, match="acc must lie in acc_range"):
        via_web(acc=2000.0)
    with pytest.raises(ValueError, match="at least 3 points"):
        via_web([10.0, 40.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="one joint's via points"):
        via_web([[10.0, 0.0], [40.0, 1.0], [60.0, 2.0]], [0.0, 1.0, 2.0])
