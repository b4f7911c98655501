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
