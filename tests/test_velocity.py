"""Tests of robolib.velocity (Chapter 5): propagation, Jacobians, singularities and statics."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from arm_strategies import angle, dh_links

from robolib.kinematics import Link, SerialArm, fk, link_frames
from robolib.models import planar_2link, planar_3link
from robolib.transforms import rotz, transform
from robolib.velocity import (
    change_jacobian_frame,
    force_ellipse,
    jacobian,
    manipulability,
    propagate_velocities,
    singularity,
    static_torques,
    velocity_ellipse,
)

rate = st.floats(-3.0, 3.0, allow_nan=False)
length = st.floats(0.05, 1.0, allow_nan=False)


@st.composite
def arms(draw, max_links=6, tool=True):
    """Random serial arms: any DH parameters, revolute or prismatic joints, with or without a tool."""
    links = draw(dh_links(max_links))
    T = None
    if tool and draw(st.booleans()):
        T = transform(rotz(draw(angle)) @ np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]), draw(st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3)))
    return SerialArm(links, tool=T)


def _state(draw_arm, data):
    arm = data.draw(draw_arm)
    q = np.array(data.draw(st.lists(st.floats(-1.5, 1.5), min_size=arm.n, max_size=arm.n)))
    qd = np.array(data.draw(st.lists(rate, min_size=arm.n, max_size=arm.n)))
    return arm, q, qd


# ----------------------------------------------------------------------------- Jacobian


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_jacobian_times_qdot_is_finite_difference_of_fk(data):
    """J qd equals the central difference of fk: the tool point's velocity and the frame's angular velocity."""
    arm, q, qd = _state(arms(), data)
    h = 1e-6
    Tp, Tm = fk(arm, q + h * qd), fk(arm, q - h * qd)
    v_fd = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
    Rdot = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h)
    W = Rdot @ fk(arm, q)[:3, :3].T  # = skew(omega)
    w_fd = np.array([W[2, 1], W[0, 2], W[1, 0]])
    J = jacobian(arm, q)
    np.testing.assert_allclose(J @ qd, np.r_[v_fd, w_fd], atol=1e-6, rtol=0)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_jacobian_agrees_with_velocity_propagation(data):
    arm, q, qd = _state(arms(), data)
    lv = propagate_velocities(arm, q, qd)
    np.testing.assert_allclose(jacobian(arm, q) @ qd, np.r_[lv.v_0, lv.omega_0], atol=1e-10, rtol=0)
    last_v = lv.v if arm.tool is None else [lv.v_tool]
    last_w = lv.omega if arm.tool is None else [lv.omega_tool]
    np.testing.assert_allclose(jacobian(arm, q, frame="tool") @ qd, np.r_[last_v[-1], last_w[-1]], atol=1e-10, rtol=0)


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_change_jacobian_frame_and_batches(data):
    arm, q, _ = _state(arms(), data)
    R_0_T = fk(arm, q)[:3, :3]
    np.testing.assert_allclose(change_jacobian_frame(jacobian(arm, q, "tool"), R_0_T), jacobian(arm, q), atol=1e-12, rtol=0)
    Q = np.vstack([q, q[::-1] * 0.5, np.zeros(arm.n)])
    Jb = jacobian(arm, Q, "tool")
    assert Jb.shape == (3, 6, arm.n)
    for i in range(3):
        np.testing.assert_allclose(Jb[i], jacobian(arm, Q[i], "tool"), atol=1e-12, rtol=0)


def test_planar_2link_jacobians_are_the_notes_closed_forms():
    """Eq. 5.67 (in {0}) and eq. 5.66 (in {3}), typed from the closed forms."""
    l1, l2 = 0.7, 0.4
    arm = planar_2link(l1, l2)
    for t1, t2 in [(0.3, 1.1), (-2.0, 0.4), (1.0, -2.5)]:
        s1, c1, s2, c2 = np.sin(t1), np.cos(t1), np.sin(t2), np.cos(t2)
        s12, c12 = np.sin(t1 + t2), np.cos(t1 + t2)
        J0 = np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])
        J3 = np.array([[l1 * s2, 0.0], [l1 * c2 + l2, l2]])
        np.testing.assert_allclose(jacobian(arm, [t1, t2])[:2], J0, atol=1e-12, rtol=0)
        np.testing.assert_allclose(jacobian(arm, [t1, t2], frame="tool")[:2], J3, atol=1e-12, rtol=0)
        np.testing.assert_allclose(jacobian(arm, [t1, t2])[5], [1.0, 1.0], rtol=0, atol=1e-12)


def test_prismatic_column_is_its_axis():
    arm = SerialArm([Link(0, 0, 0), Link(-np.pi / 2, 0, 0.1, joint="prismatic")])
    q = [0.4, 0.2]
    J = jacobian(arm, q)
    z2 = link_frames(arm, q)[1, :3, 2]
    np.testing.assert_allclose(J[:3, 1], z2, rtol=0, atol=1e-12)
    np.testing.assert_allclose(J[3:, 1], 0.0, rtol=0, atol=1e-12)


# ----------------------------------------------------------------------------- the notes' worked problems


def test_notes_problem_1_tip_velocity_equals_the_planar_vector_solution():
    """Problem 1 of Chapter 5, against the sum of the three links' rotational velocities done by hand."""
    L1, L2, L3 = 0.05, 0.10, 0.05
    th = np.radians([30, 80, 0])
    thd = np.array([5.0, 10.0, 7.0])
    lv = propagate_velocities(planar_3link(L1, L2, L3), th, thd)
    a1, a12, a123 = th[0], th[0] + th[1], th.sum()
    w1, w12, w123 = thd[0], thd[:2].sum(), thd.sum()
    perp = lambda a: np.array([-np.sin(a), np.cos(a), 0.0])  # noqa: E731
    v = w1 * L1 * perp(a1) + w12 * L2 * perp(a12) + w123 * L3 * perp(a123)
    np.testing.assert_allclose(lv.v_0, v, atol=1e-12, rtol=0)
    np.testing.assert_allclose(lv.omega_tool, [0, 0, 22.0], rtol=0, atol=1e-12)
    # the frame-{3} numbers the notes print, which do not depend on the rounding of their matrices
    np.testing.assert_allclose(lv.v[1], [0.25 * np.sin(th[1]), 0.25 * np.cos(th[1]), 0], atol=1e-12, rtol=0)
    np.testing.assert_allclose(lv.v_tool[1], 0.25 * np.cos(th[1]) + 1.5 + 1.1, atol=1e-12, rtol=0)


def test_notes_problem_2_with_the_prismatic_joint():
    arm = SerialArm([Link(0, 0, 0), Link(0, 0.05, 0), Link(-np.pi / 2, 0, 0.10, joint="prismatic")])
    lv = propagate_velocities(arm, np.radians([30, -10, 0]), [5.0, 10.0, 0.04])
    np.testing.assert_allclose(lv.omega[2], [0, -15, 0], atol=1e-12, rtol=0)
    s, c = np.sin(np.radians(-10)), np.cos(np.radians(-10))
    np.testing.assert_allclose(lv.v[1], [0.25 * s, 0.25 * c, 0], atol=1e-12, rtol=0)  # R_2_1 (0, 0.25, 0)
    np.testing.assert_allclose(lv.v[2], [0.25 * s - 1.5, 0.0, 0.25 * c + 0.04], atol=1e-12, rtol=0)
    # independent: the origin of {3} is at 0.1 along y2, so its velocity is w1 x p2 + w2 x (0.1 y2) + d3dot z3
    a2 = np.radians(20)
    y2 = np.array([-np.sin(a2), np.cos(a2), 0.0])
    p2 = 0.05 * np.array([np.cos(np.radians(30)), np.sin(np.radians(30)), 0.0])
    v = np.cross([0, 0, 5.0], p2) + np.cross([0, 0, 15.0], 0.1 * y2)
    z3 = link_frames(arm, np.radians([30, -10, 0]))[2, :3, 2]
    np.testing.assert_allclose(lv.v_0, v + 0.04 * z3, atol=1e-12, rtol=0)


# ----------------------------------------------------------------------------- manipulability and singularities


def test_manipulability_of_the_2link_arm_is_l1_l2_sin_theta2():
    arm = planar_2link(0.6, 0.3)
    for t2 in (0.2, 1.0, 2.5, -1.3):
        J = jacobian(arm, [0.4, t2])[:2]
        assert manipulability(J) == pytest.approx(0.6 * 0.3 * abs(np.sin(t2)))
        r, U = velocity_ellipse(J)
        rf, Uf = force_ellipse(J)
        np.testing.assert_allclose(rf, 1 / r, rtol=0, atol=1e-12)
        np.testing.assert_allclose(np.abs(U.T @ Uf), np.eye(2), atol=1e-12, rtol=0)
    assert manipulability(jacobian(arm, [0.4, 0.0])[:2]) == pytest.approx(0.0, abs=1e-15)
    assert np.isinf(force_ellipse(jacobian(arm, [0.4, 0.0])[:2])[0][-1])


def test_singularity_reasons():
    arm = planar_2link(0.6, 0.3)
    out = singularity(arm, [0.3, 0.0], rows=(0, 1))
    assert out.singular and out.rank == 1 and "stretched out" in str(out) and "boundary" in str(out)
    # the lost direction is along the arm
    np.testing.assert_allclose(np.abs(out.lost_direction), np.abs([np.cos(0.3), np.sin(0.3)]), atol=1e-9, rtol=0)
    assert "folded back" in str(singularity(arm, [0.3, np.pi], rows=(0, 1)))
    assert not singularity(arm, [0.3, 1.0], rows=(0, 1)).singular
    # three wrist axes intersecting: joints 4 and 6 collinear when theta5 = 0
    wrist = SerialArm([Link(0, 0, 0), Link(-np.pi / 2, 0, 0), Link(np.pi / 2, 0, 0)], tool=transform(np.eye(3), [0, 0, 0.1]))
    out = singularity(wrist, [0.2, 0.0, 0.5], rows=(3, 4, 5))
    assert out.singular and "joints 1 and 3 are collinear" in str(out)


# ----------------------------------------------------------------------------- statics


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_static_torques_equal_J_transpose_F(data):
    arm, q, _ = _state(arms(), data)
    F = np.array(data.draw(st.lists(st.floats(-10, 10), min_size=6, max_size=6)))
    tau = static_torques(arm, q, F[:3], F[3:])
    np.testing.assert_allclose(tau, jacobian(arm, q, "tool").T @ F, atol=1e-9, rtol=0)


def test_static_torques_by_virtual_work_on_the_2link_arm():
    """A force f along -y at the tip of a straight, level 2-link arm: tau = (f (l1 + l2), f l2)."""
    arm = planar_2link(0.5, 0.25)
    tr = static_torques(arm, [0.0, 0.0], [0.0, -2.0, 0.0], trace=True)
    np.testing.assert_allclose(tr.tau, [-2.0 * 0.75, -2.0 * 0.25], rtol=0, atol=1e-12)
    np.testing.assert_allclose(tr.f[0], [0, -2.0, 0], rtol=0, atol=1e-12)


# ----------------------------------------------------------------------------- bad input


def test_bad_input():
    arm = planar_2link(1, 1)
    with pytest.raises(ValueError, match="q must have shape"):
        jacobian(arm, [0, 0, 0])
    with pytest.raises(ValueError, match="finite"):
        jacobian(arm, [0, np.nan])
    with pytest.raises(ValueError, match='frame must be "base" or "tool"'):
        jacobian(arm, [0, 0], frame="world")
    with pytest.raises(TypeError, match="arm must be a SerialArm"):
        jacobian("arm", [0, 0])
    with pytest.raises(ValueError, match="same shape"):
        propagate_velocities(arm, [0, 0], [[0, 0]])
    with pytest.raises(ValueError, match="shape \\(6, n\\)"):
        change_jacobian_frame(np.zeros((3, 2)), np.eye(3))
    with pytest.raises(ValueError, match="orthonormal"):
        change_jacobian_frame(np.zeros((6, 2)), 2 * np.eye(3))
    with pytest.raises(ValueError, match="f_tip must have shape"):
        static_torques(arm, [0, 0], [1, 2])
    with pytest.raises(ValueError, match="finite"):
        static_torques(arm, [0, 0], [1, np.inf, 0])
    with pytest.raises(ValueError, match="no more rows than columns"):
        manipulability(np.zeros((3, 2)))


@pytest.mark.parametrize("tol", [-1.0, 0.0, float("nan")])
def test_singularity_refuses_a_tolerance_that_is_not_positive(tol):
    from robolib.models import puma560
    from robolib.velocity import singularity

    with pytest.raises(ValueError, match="tol"):
        singularity(puma560(), np.zeros(6), tol=tol)


# ----------------------------------------------------------------------------- messages that name the argument


_ARM2 = planar_2link(1.0, 1.0)


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: propagate_velocities(_ARM2, [0, 0, 0], [0, 0]), ValueError, r"^q must have shape"),
        (lambda: propagate_velocities(_ARM2, [0, 0], [0, 0, 0]), ValueError, r"^qd must have shape"),
        (
            lambda: propagate_velocities(_ARM2, [0, 0], [[0, 0]]),
            ValueError,
            r"^q and qd must have the same shape, got \(2,\) and \(1, 2\)$",
        ),
        (lambda: propagate_velocities(_ARM2, [[0, 0]], [[0, 0]]), ValueError, r"takes one configuration"),
        (lambda: change_jacobian_frame("J", np.eye(3)), TypeError, r"^J must be numeric"),
        (lambda: change_jacobian_frame(np.full((6, 2), np.nan), np.eye(3)), ValueError, r"^J must be finite"),
        (lambda: change_jacobian_frame(np.zeros((6, 2)), 2 * np.eye(3)), ValueError, r"^R_A_B must be orthonormal"),
        (lambda: manipulability("J"), TypeError, r"^J must be numeric"),
        (lambda: velocity_ellipse([[0.0, np.nan]]), ValueError, r"^J must be finite"),
        (lambda: singularity(_ARM2, [0, 0, 0]), ValueError, r"^q must have shape"),
        (lambda: singularity(_ARM2, [0, 0], tol=0.0), ValueError, r"^tol must be > 0"),
        (lambda: static_torques(_ARM2, [0, 0, 0]), ValueError, r"^q must have shape"),
        (lambda: static_torques(_ARM2, [0, 0], n_tip=[1, 2]), ValueError, r"^n_tip must have shape"),
    ],
)
def test_bad_input_messages_name_the_argument(call, error, message):
    with pytest.raises(error, match=message):
        call()


@pytest.mark.parametrize("shape", [(0, 3), (3, 0), (3,), (2, 2, 2)])
def test_ellipses_refuse_what_is_not_a_non_empty_matrix(shape):
    with pytest.raises(ValueError, match=r"^J must be a 2-D matrix \(k, n\)"):
        velocity_ellipse(np.ones(shape))


# ----------------------------------------------------------------------------- ellipses of small matrices


def test_ellipses_of_a_single_row_and_a_single_column():
    """A 1 x n or k x 1 matrix has one singular value, its length; the (3, 4) vector has length 5."""
    radii, axes = velocity_ellipse([[3.0, 4.0]])
    np.testing.assert_allclose(radii, [5.0], rtol=1e-12, atol=0)
    np.testing.assert_allclose(np.abs(axes), [[1.0]], rtol=0, atol=1e-12)
    assert manipulability([[3.0, 4.0]]) == pytest.approx(5.0, rel=1e-12)
    radii, axes = velocity_ellipse([[3.0], [4.0]])
    np.testing.assert_allclose(radii, [5.0], rtol=1e-12, atol=0)
    np.testing.assert_allclose(np.abs(axes[:, 0]), [0.6, 0.8], rtol=0, atol=1e-12)
    for J in ([[3.0, 4.0]], [[3.0], [4.0]]):
        np.testing.assert_allclose(force_ellipse(J)[0], [0.2], rtol=1e-12, atol=0)


@pytest.mark.parametrize(
    "sigma, radii",
    [
        ((1.0, 1e-12), (1.0, np.inf)),  # sigma <= 1e-12 max(1, sigma_max): on the threshold counts as zero
        ((1.0, 1.5e-12), (1.0, 1 / 1.5e-12)),  # the 1 in max(1, sigma_max) when sigma_max <= 1
        ((1e3, 1e-10), (1e-3, np.inf)),  # relative to sigma_max when it is > 1
        ((1e3, 2e-9), (1e-3, 5e8)),
    ],
)
def test_force_ellipse_radius_is_infinite_where_sigma_is_negligible(sigma, radii):
    """The documented threshold, on diagonal matrices, whose singular values are their entries."""
    np.testing.assert_allclose(force_ellipse(np.diag(sigma))[0], radii, rtol=1e-12, atol=0)


# ----------------------------------------------------------------------------- propagation without a tool


def test_propagate_velocities_of_an_arm_without_a_tool():
    """No tool: no {T} row; the hand is the origin of {2}, at l1 (cos t1, sin t1), at speed qd1 l1 (-sin t1, cos t1)."""
    arm = SerialArm([Link(0, 0, 0), Link(0, 0.5, 0)])
    lv = propagate_velocities(arm, [0.4, 0.7], [2.0, -1.0])
    assert lv.omega_tool is None and lv.v_tool is None
    assert [label for label, _, _ in lv.rows()] == ["{1}", "{2}", "hand, in {0}"]
    np.testing.assert_allclose(lv.v_0, 2.0 * 0.5 * np.array([-np.sin(0.4), np.cos(0.4), 0.0]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(lv.omega_0, [0.0, 0.0, 1.0], rtol=0, atol=1e-12)


def test_velocity_rows_and_tables_of_the_2link_arm():
    """Unit links at (0, 90 deg), qd = (1, 0), by hand: all turn at 1 rad/s about z; {2} at (1, 0) moves along +y,
    which is +x2; the tip at (1, 1) moves along (-1, 1), which in {T} (turned 90 degrees) is (1, 1)."""
    lv = propagate_velocities(planar_2link(1.0, 1.0), [0.0, np.pi / 2], [1.0, 0.0])
    expected = [
        ("{1}", [0, 0, 1], [0, 0, 0]),
        ("{2}", [0, 0, 1], [1, 0, 0]),
        ("{T}", [0, 0, 1], [1, 1, 0]),
        ("hand, in {0}", [0, 0, 1], [-1, 1, 0]),
    ]
    rows = lv.rows()
    assert [label for label, _, _ in rows] == [label for label, _, _ in expected]
    for (_, w, v), (_, w_hand, v_hand) in zip(rows, expected):
        np.testing.assert_allclose(w, w_hand, rtol=0, atol=1e-12)
        np.testing.assert_allclose(v, v_hand, rtol=0, atol=1e-12)
    assert repr(lv).splitlines() == [
        "frame        omega (rad/s)               v (m/s), each in that frame",
        "{1}          [0.0000, 0.0000, 1.0000]    [0.0000, 0.0000, 0.0000]",
        "{2}          [0.0000, 0.0000, 1.0000]    [1.0000, 0.0000, 0.0000]",
        "{T}          [0.0000, 0.0000, 1.0000]    [1.0000, 1.0000, 0.0000]",
        "hand, in {0} [0.0000, 0.0000, 1.0000]    [-1.0000, 1.0000, 0.0000]",
    ]
    html = lv._repr_html_()
    assert html.startswith('<table class="robolib-velocities"><thead><tr><th>frame</th><th>&omega; (rad/s)</th>')
    assert "<th>v (m/s)</th></tr></thead><tbody>" in html and html.endswith("</tbody></table>")
    assert (
        "<tr><td>hand, in {0}</td><td><code>[0.0000, 0.0000, 1.0000]</code></td>"
        "<td><code>[-1.0000, 1.0000, 0.0000]</code></td></tr>"
    ) in html
    assert html.count("<tr><td>") == 4 and html.count("</td></tr><tr><td>") == 3  # one row after another


def test_static_forces_table_of_the_stretched_3link_arm():
    """Stretched along x pushing 1 N along y: every link carries the force; the moments are the lever arms."""
    tr = static_torques(planar_3link(0.3, 0.2, 0.1), [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], trace=True)
    assert repr(tr).splitlines() == [
        "link  f (N) in frame i                n (N m) in frame i                 tau",
        "   1  [0.0000, 1.0000, 0.0000]  [0.0000, 0.0000, 0.6000]  0.6000",
        "   2  [0.0000, 1.0000, 0.0000]  [0.0000, 0.0000, 0.3000]  0.3000",
        "   3  [0.0000, 1.0000, 0.0000]  [0.0000, 0.0000, 0.1000]  0.1000",
    ]


# ----------------------------------------------------------------------------- singularity: values and directions


def _fd_jacobian(arm, q, h=1e-6):
    """The 6 x n Jacobian by central differences of fk: linear rows, then omega from Rdot R^T."""
    q = np.asarray(q, dtype=float)
    R = fk(arm, q)[:3, :3]
    cols = []
    for i in range(arm.n):
        dq = np.zeros(arm.n)
        dq[i] = h
        Tp, Tm = fk(arm, q + dq), fk(arm, q - dq)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ R.T
        cols.append(np.r_[(Tp[:3, 3] - Tm[:3, 3]) / (2 * h), W[2, 1], W[0, 2], W[1, 0]])
    return np.array(cols).T


_COLLINEAR_1_3 = "the axes of joints 1 and 3 are collinear (a workspace-interior singularity)"


def _wrist():
    """Three intersecting axes, the tool 0.1 along the last; with theta2 = 0 axes 1 and 3 line up."""
    links = [Link(0, 0, 0), Link(-np.pi / 2, 0, 0), Link(np.pi / 2, 0, 0)]
    return SerialArm(links, tool=transform(np.eye(3), [0, 0, 0.1]))


def test_singularity_of_the_stretched_2link_arm_lost_direction_and_null_motion():
    """Stretched out, J_xy = (-s1, c1)^T (l1 + l2, l2): rank 1, sigma 0, lost radial, null along (l2, -(l1 + l2))."""
    l1, l2, t1 = 1.0, 0.5, 0.3
    out = singularity(planar_2link(l1, l2), [t1, 0.0], rows=(0, 1))
    assert out.singular and out.rank == 1
    assert out.sigma_min == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(np.abs(out.lost_direction), [np.cos(t1), np.sin(t1)], rtol=0, atol=1e-9)
    null = np.array([l2, l1 + l2]) / np.hypot(l2, l1 + l2)
    np.testing.assert_allclose(np.abs(out.null_motion), null, atol=1e-9, rtol=0)
    assert out.null_motion[0] * out.null_motion[1] < 0


def test_singularity_of_a_regular_pose_has_no_direction_or_reason():
    """Unit links, elbow at 90 degrees: sigma = golden ratio and its inverse; lost and null are zeros."""
    out = singularity(planar_2link(1.0, 1.0), [0.3, np.pi / 2], rows=(0, 1))
    assert not out.singular and out.rank == 2 and out.reasons == []
    assert out.sigma_min == pytest.approx((np.sqrt(5) - 1) / 2, rel=1e-12)
    np.testing.assert_array_equal(out.lost_direction, np.zeros(2))
    np.testing.assert_array_equal(out.null_motion, np.zeros(2))
    assert str(out) == "not singular (rank 2, smallest singular value 0.618)"


def test_singularity_default_rows_are_the_whole_jacobian():
    """The wrist with axes 1 and 3 lined up: columns 1 and 3 are both (0, z), so null is (1, 0, -1) / sqrt 2."""
    arm, q = _wrist(), [0.2, 0.0, 0.5]
    out = singularity(arm, q)
    assert out.singular and out.rank == 2 and out.sigma_min == pytest.approx(0.0, abs=1e-12)
    assert out.lost_direction.shape == (6,) and out.null_motion.shape == (3,)
    np.testing.assert_allclose(np.abs(out.null_motion), np.array([1.0, 0.0, 1.0]) / np.sqrt(2), rtol=0, atol=1e-9)
    J = _fd_jacobian(arm, q)
    assert np.linalg.norm(out.lost_direction) == pytest.approx(1.0)
    np.testing.assert_allclose(J.T @ out.lost_direction, 0.0, rtol=0, atol=1e-8)  # no joint rates produce it
    assert out.reasons == [_COLLINEAR_1_3]
    # a regular pose, all six rows: the smallest singular value of the finite-difference Jacobian
    arm, q = planar_2link(0.7, 0.4), [0.3, 1.1]
    out = singularity(arm, q)
    assert not out.singular and out.rank == 2
    assert out.sigma_min == pytest.approx(np.linalg.svd(_fd_jacobian(arm, q), compute_uv=False)[-1], rel=1e-8)


def test_singularity_tol_is_relative_to_the_largest_singular_value():
    """Near stretched out: sigma^2 are the roots of x^2 - |J|_F^2 x + det(J)^2 (J the 2 x 2 x-y block, by hand)."""
    l1, l2, t2 = 0.1, 0.1, 0.01
    frob2 = l1**2 + 2 * l2**2 + 2 * l1 * l2 * np.cos(t2)
    det = l1 * l2 * np.sin(t2)
    x_min = 2 * det**2 / (frob2 + np.sqrt(frob2**2 - 4 * det**2))
    x_max = frob2 - x_min
    ratio = np.sqrt(x_min / x_max)  # about 2e-3
    arm = planar_2link(l1, l2)
    above = singularity(arm, [0.4, t2], rows=(0, 1), tol=1.01 * ratio)
    below = singularity(arm, [0.4, t2], rows=(0, 1), tol=0.99 * ratio)
    assert above.singular and above.rank == 1
    assert not below.singular and below.rank == 2
    assert above.sigma_min == pytest.approx(np.sqrt(x_min), rel=1e-6)
    # null_motion moves the tip only at sigma_min: |J null| = sigma_min (J typed from the closed form)
    s1, c1, s12, c12 = np.sin(0.4), np.cos(0.4), np.sin(0.4 + t2), np.cos(0.4 + t2)
    J = np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])
    assert np.linalg.norm(J @ above.null_motion) == pytest.approx(np.sqrt(x_min), rel=1e-6)
    assert np.linalg.norm(above.null_motion) == pytest.approx(1.0)
    assert abs(above.lost_direction @ J @ above.null_motion) == pytest.approx(np.sqrt(x_min), rel=1e-6)


# ----------------------------------------------------------------------------- singularity: the reasons


def _elbow(scale=1.0, shoulder=0.0):
    """An elbow arm: a vertical axis 1, then two horizontal parallel axes; links 0.4 and 0.3 (times scale).

    ``shoulder`` offsets axis 2 from axis 1 along x1.
    """
    links = [Link(0, 0, 0), Link(-np.pi / 2, shoulder * scale, 0), Link(0, 0.4 * scale, 0)]
    return SerialArm(links, tool=transform(np.eye(3), [0.3 * scale, 0, 0]))


def _offset_planar():
    """A planar 2R arm raised off the base and off the plane: frame {1} at (0.5, 0, 0.1), {2} 0.4 on and 0.2 up,
    the tool 0.4 along x2 and 0.3 up.  Folded back, the tool point is on axis 1, 0.5 above frame {1}."""
    return SerialArm([Link(0, 0.5, 0.1), Link(0, 0.4, 0.2)], tool=transform(np.eye(3), [0.4, 0, 0.3]))


def _rpr():
    """R, then a prismatic joint along z, then R: the two revolute axes are parallel but not consecutive joints."""
    links = [Link(0, 0, 0), Link(0, 0.3, 0, joint="prismatic"), Link(0, 0.3, 0)]
    return SerialArm(links, tool=transform(np.eye(3), [0.2, 0, 0]))


def _boundary(a, b, how):
    return (
        f"links {a} and {b} are {how} (joints {a} and {b} parallel, tool point in their plane): "
        "a workspace-boundary singularity"
    )


_ON_AXIS_1 = "the tool point lies on the axis of joint 1, so that joint cannot move it"
_DEPENDENT = "the columns of J are linearly dependent: the joint rates along null_motion move nothing"
# the elbow's tool point on axis 1, elbow bent 90 degrees: 0.4 cos t2 = 0.3 sin t2 (the 3-4-5 triangle)
_SHOULDER = [0.2, np.arctan2(4.0, 3.0), np.pi / 2]


@pytest.mark.parametrize(
    "arm, q, rows, rank, reasons",
    [
        (planar_2link(0.6, 0.3), [0.3, 0.0], (0, 1), 1, [_boundary(1, 2, "stretched out")]),
        (planar_2link(0.6, 0.3), [0.3, np.pi], (0, 1), 1, [_boundary(1, 2, "folded back")]),
        (
            planar_3link(0.3, 0.2, 0.1),
            [0.4, 0.0, 0.0],
            (0, 1),
            1,
            [_boundary(1, 2, "stretched out"), _boundary(2, 3, "stretched out")],
        ),
        (_offset_planar(), [0.3, np.pi], (0, 1), 1, [_ON_AXIS_1, _boundary(1, 2, "folded back")]),
        # with an angular row asked about, joint 1 still turns the hand, so it is not a reason
        (_offset_planar(), [0.3, np.pi], (0, 1, 3), 1, [_boundary(1, 2, "folded back")]),
        (_offset_planar(), [0.3, 0.0], (0, 1), 1, [_boundary(1, 2, "stretched out")]),
        (_elbow(), [0.2, 0.5, 0.0], (0, 1, 2), 2, [_boundary(2, 3, "stretched out")]),
        (_elbow(shoulder=0.3), [0.2, 0.5, 0.0], (0, 1, 2), 2, [_boundary(2, 3, "stretched out")]),
        (_elbow(), _SHOULDER, (0, 1, 2), 2, [_ON_AXIS_1]),
        # the same in micrometres and in kilometres: the geometry does not depend on the unit of length
        (_elbow(1e-6), _SHOULDER, (0, 1, 2), 2, [_ON_AXIS_1]),
        (_elbow(1e3), _SHOULDER, (0, 1, 2), 2, [_ON_AXIS_1]),
        (_elbow(1e-6), [0.2, 0.5, 0.0], (0, 1, 2), 2, [_boundary(2, 3, "stretched out")]),
        (_elbow(1e3), [0.2, 0.5, 0.0], (0, 1, 2), 2, [_boundary(2, 3, "stretched out")]),
        (_rpr(), [0.4, 0.1, 0.0], (0, 1), 1, [_DEPENDENT]),
        (_wrist(), [0.2, 0.0, 0.5], (3, 4, 5), 2, [_COLLINEAR_1_3]),
    ],
)
def test_singularity_reasons_are_the_documented_geometry(arm, q, rows, rank, reasons):
    """Each pose worked by hand: which axes are parallel or collinear, where the tool point is."""
    out = singularity(arm, q, rows=rows)
    assert out.singular and out.rank == rank
    assert out.reasons == reasons
    assert str(out) == f"singular (rank {rank}): " + "; ".join(reasons)


# ----------------------------------------------------------------------------- statics: the whole iteration


def test_static_forces_trace_is_the_free_body_of_the_outer_links():
    """^i f_i and ^i n_i balance what the hand exerts: F and the moment of F about the origin of {i}, in {i}."""
    arm = SerialArm(
        [Link(0, 0, 0.1), Link(-np.pi / 2, 0.2, 0), Link(0, 0.4, 0.05, joint="prismatic"), Link(np.pi / 2, 0, 0.3)],
        tool=transform(rotz(0.7) @ np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]), [0.05, -0.1, 0.15]),
    )
    q = [0.3, -0.8, 0.12, 1.1]
    f_tip, n_tip = np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.0, -0.4])
    tr = static_torques(arm, q, f_tip, n_tip, trace=True)
    Ts = link_frames(arm, q)
    R_T, p_T = Ts[-1, :3, :3], Ts[-1, :3, 3]
    F = R_T @ f_tip
    for i in range(arm.n):
        R_i, p_i = Ts[i, :3, :3], Ts[i, :3, 3]
        N = R_T @ n_tip + np.cross(p_T - p_i, F)
        np.testing.assert_allclose(tr.f[i], R_i.T @ F, rtol=0, atol=1e-12)
        np.testing.assert_allclose(tr.n[i], R_i.T @ N, rtol=0, atol=1e-12)
    # and tau by virtual work, J^T (F, N) with the finite-difference Jacobian of the tool frame
    J = _fd_jacobian(arm, q)
    np.testing.assert_allclose(tr.tau, J.T @ np.r_[F, R_T @ n_tip], rtol=0, atol=1e-8)
