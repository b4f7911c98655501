"""Tests of Chapter 11's drawings in robolib.figures.force: what each draws, checked without looking at pixels."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robolib import force as fo  # noqa: E402
from robolib.control import quintic_trajectory  # noqa: E402
from robolib.figures import force as ff  # noqa: E402
from robolib.models import planar_2link  # noqa: E402


def _texts(ax):
    return [t.get_text() for t in ax.texts]


def test_contact_force_lines_are_the_series_springs_and_stay_below_the_rigid_limit(ax):
    drawn = ff.contact_force_vs_error(ax, 2e4, [1e4, 1e6], max_error=2e-3)
    for k_e, line in drawn["lines"].items():
        x_mm, f = line.get_xdata(), line.get_ydata()
        assert np.allclose(f, 2e4 * k_e / (2e4 + k_e) * x_mm / 1e3, rtol=0, atol=1e-9)
    rigid = drawn["rigid"].get_ydata()
    assert all(np.all(line.get_ydata() <= rigid + 1e-12) for line in drawn["lines"].values())
    styles = {line.get_linestyle() for line in drawn["lines"].values()}
    assert len(styles) == 2  # told apart without colour


def test_each_sketch_draws_the_three_axes_of_its_compliance_frame():
    fig = plt.figure(figsize=(9, 3))
    drawn = ff.constraint_sketches(fig)
    assert len(fig.axes) == 3
    for name, labels in drawn.items():
        assert sorted(t.get_text() for t in labels) == ["$X_C$", "$Y_C$", "$Z_C$"], name
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["turning a crank", "sliding a peg on a surface", "inserting a peg in a hole"]
    # one axis of each frame points out of or into the page, drawn as a circle
    assert all(any(isinstance(p, plt.Circle) and p.get_radius() < 0.1 for p in ax.patches) for ax in fig.axes)
    plt.close(fig)
    with pytest.raises(TypeError, match="fig must be a matplotlib Figure"):
        ff.constraint_sketches("figure")


def test_mass_spring_sketch_names_the_plant_and_the_sensor(ax):
    drawn = ff.mass_spring_sketch(ax)
    texts = _texts(ax)
    for label in ["$m$", "actuator $f$", "$f_{dist}$", "environment $k_e$", "$f_e = k_e x$"]:
        assert label in texts, label
    xs = drawn["spring"].get_xdata()
    assert xs.min() == pytest.approx(drawn["mass"].get_x() + drawn["mass"].get_width())  # the spring starts at the mass
    assert not ax.axison


def test_force_responses_draw_one_style_per_curve_and_the_closed_forms(ax):
    t = np.linspace(0, 1, 11)
    lines = ff.force_responses(ax, [("a", t, t), ("b", t, 2 * t), ("c", t, 3 * t)], 10.0, predicted=[(t, t)])
    assert [line.get_label() for line in lines] == ["a", "b", "c"]
    assert len({line.get_linestyle() for line in lines}) == 3
    labels = [text.get_text() for text in ax.get_legend().get_texts()]
    assert "closed form" in labels and "$f_d$ = 10 N" in labels


def test_hybrid_diagram_selects_with_s_and_i_minus_s(ax):
    drawn = ff.hybrid_diagram(ax)
    texts = _texts(ax)
    assert "$S$" in texts and "$I - S$" in texts and "$a^*$" in texts
    assert texts.count("$-$") == 2  # the two error junctions subtract the measurements
    s_box, is_box = drawn["blocks"]["S"], drawn["blocks"]["I-S"]
    position, force = drawn["blocks"]["position"], drawn["blocks"]["force"]
    assert s_box.get_y() == pytest.approx(position.get_y() + (position.get_height() - s_box.get_height()) / 2)
    assert is_box.get_y() == pytest.approx(force.get_y() + (force.get_height() - is_box.get_height()) / 2)
    total = drawn["junctions"]["sum"].center
    assert force.get_y() < total[1] < position.get_y()  # the sum takes both rows


def test_wall_task_figure_draws_each_run_and_the_wall():
    arm = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
    table = fo.Wall((0.0, -0.5), (0.0, -1.0), 1e4)
    run = fo.wall_task(arm, table, quintic_trajectory(0.6, 0.7, 0.1), f_d=10.0, duration=0.12, dt=0.004)
    fig = plt.figure(figsize=(10, 5))
    drawn = ff.wall_task_figure(fig, arm, table, [("one", run), ("two", run)], snapshots=(0.0, 0.1))
    assert sorted(drawn["lines"]) == ["one", "two"]
    force_line, error_line = drawn["lines"]["one"]
    assert np.array_equal(force_line.get_ydata(), run.f_e) and np.allclose(error_line.get_ydata(), 1e3 * run.e_s, rtol=0, atol=1e-12)
    assert any(isinstance(p, plt.Polygon) for p in drawn["arm"].patches)  # the wall
    assert {"0 s", "0.1 s"} <= set(_texts(drawn["arm"]))
    plt.close(fig)
    with pytest.raises(ValueError, match="at least one"):
        ff.wall_task_figure(plt.figure(), arm, table, [])
    plt.close("all")


def test_surface_error_figure_marks_the_simulations_on_their_lines(ax):
    drawn = ff.surface_error_figure(ax, {"a": ([0.0, 1e-3], [10.0, 12.0]), "b": ([0.0, 1e-3], [0.0, 5.0])},
                                    {"a": ([1e-3], [12.0])}, 10.0)
    line, points = drawn["a"]
    assert np.allclose(line.get_xdata(), [0.0, 1.0], rtol=0, atol=1e-12) and points.get_marker() == "o"
    assert drawn["b"][1] is None


@pytest.mark.parametrize(
    "draw",
    [
        lambda: ff.contact_force_vs_error("ax", 1e5, [1e6]),
        lambda: ff.mass_spring_sketch("ax"),
        lambda: ff.hybrid_diagram(None),
        lambda: ff.force_responses(3, [], 1.0),
        lambda: ff.surface_error_figure("ax", {}, {}, 1.0),
    ],
)
def test_drawings_reject_what_is_not_axes(draw):
    with pytest.raises(TypeError, match="ax"):
        draw()
