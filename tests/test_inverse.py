"""Tests of robolib.inverse (Craig Chapter 4): the planar arm, the PUMA 560 closed form, and numeric IK."""

import math
import os
from dataclasses import replace

import numpy as np
import pytest
from arm_strategies import dh_links
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robolib import inverse as inv  # the private helpers of ik_puma560's float path
from robolib import transforms as tf
from robolib._validate import ROTATION_TOL
from robolib.inverse import (
    WRIST_SINGULAR_TOL,
    NumericIK,
    ik_numeric,
    ik_planar3,
    ik_puma560,
    ik_puma560_batch,
    is_puma560_like,
)
from robolib.kinematics import (
    Link,
    SerialArm,
    fk,
    limit_values,
    link_frames,
    within_limits,
    wrap_to_limits,
    wrap_to_limits_values,
)
from robolib.models import planar_3link, puma560

angles = st.floats(-np.pi, np.pi, allow_nan=False)
PUMA = puma560()
PUMA_FREE = puma560(limits=False)


def angle_gap(q1, q2):
    """Largest difference between two joint vectors, modulo 2 pi."""
    return float(np.max(np.abs(np.angle(np.exp(1j * (np.asarray(q1) - np.asarray(q2)))))))


def contains(solutions, q, tol=1e-7):
    return any(angle_gap(s, q) < tol for s in solutions)


# --- three-link planar arm ------------------------------------------------------------------


def planar_wrist(q, L1, L2):
    """(x, y, phi) of frame {3}, from eq. 4.6 written out."""
    t1, t12 = q[0], q[0] + q[1]
    return L1 * np.cos(t1) + L2 * np.cos(t12), L1 * np.sin(t1) + L2 * np.sin(t12), q.sum()


@settings(max_examples=200, deadline=None)
@given(q=arrays(float, (3,), elements=angles), L1=st.floats(0.05, 2.0), L2=st.floats(0.05, 2.0))
def test_planar_roundtrip_both_methods(q, L1, L2):
    assume(abs(np.sin(q[1])) > 1e-4)  # away from the boundary, where the two solutions merge
    x, y, phi = planar_wrist(q, L1, L2)
    alg = ik_planar3(x, y, phi, L1, L2, method="algebraic")
    geo = ik_planar3(x, y, phi, L1, L2, method="geometric")
    assert len(alg) == len(geo) == 2
    assert contains(alg, q, 1e-6)
    for a, g in zip(alg, geo):
        assert angle_gap(a, g) < 1e-6
    arm = planar_3link(L1, L2, 0.1)
    for sol in alg:
        T03 = link_frames(arm, sol)[2]
        np.testing.assert_allclose(T03[:2, 3], [x, y], atol=1e-9, rtol=0)
        assert angle_gap(np.arctan2(T03[1, 0], T03[0, 0]), phi) < 1e-9


def test_planar_notes_example_inverse():
    # Chapter 3's example run backwards: frame {3} at L1 e(30 deg) + L2 e(70 deg), phi = 100 deg.
    x, y, phi = planar_wrist(np.radians([30.0, 40.0, 30.0]), 0.1, 0.1)
    sols = ik_planar3(x, y, phi, 0.1, 0.1)
    np.testing.assert_allclose(np.degrees(sols[0]), [30, 40, 30], atol=1e-9, rtol=0)
    np.testing.assert_allclose(np.degrees(sols[1]), [70, -40, 70], atol=1e-9, rtol=0)


def test_planar_reach_boundary_and_beyond():
    assert ik_planar3(0.31, 0.0, 0.0, 0.2, 0.1) == []
    assert ik_planar3(0.05, 0.0, 0.0, 0.2, 0.1) == []  # inside the hole of radius L1 - L2
    edge = ik_planar3(0.3, 0.0, 0.0, 0.2, 0.1)
    assert len(edge) == 1
    np.testing.assert_allclose(edge[0], [0, 0, 0], atol=1e-7, rtol=0)
    inner = ik_planar3(0.0, 0.1, 0.0, 0.2, 0.1, method="geometric")
    assert len(inner) == 1 and abs(abs(inner[0][1]) - np.pi) < 1e-7


def test_planar_origin_with_equal_links():
    for method in ("algebraic", "geometric"):
        sols = ik_planar3(0.0, 0.0, 0.5, 0.1, 0.1, method=method)
        assert len(sols) == 1
        np.testing.assert_allclose(abs(sols[0][1]), np.pi, atol=1e-12, rtol=0)
        assert sols[0][0] == 0.0  # theta1 is free there, and the docstring promises theta1 = 0
        x, y, phi = planar_wrist(sols[0], 0.1, 0.1)
        assert abs(x) < 1e-12 and abs(y) < 1e-12 and angle_gap(phi, 0.5) < 1e-12


def test_planar_bad_input():
    with pytest.raises(ValueError, match="> 0"):
        ik_planar3(0.1, 0.1, 0.0, 0.0, 0.1)
    with pytest.raises(ValueError, match="method"):
        ik_planar3(0.1, 0.1, 0.0, 0.1, 0.1, method="magic")
    with pytest.raises(TypeError):
        ik_planar3("0.1", 0.1, 0.0, 0.1, 0.1)


# --- PUMA 560 closed form -------------------------------------------------------------------


def regular(q, arm=PUMA_FREE):
    """Away from the wrist singularity, the shoulder singularity and the elbow boundary."""
    T = fk(arm, q)
    px, py = T[0, 3], T[1, 3]
    a2, a3, d3, d4 = 0.4318, 0.0203, 0.15005, 0.4318
    K = (np.sum(T[:3, 3] ** 2) - a2**2 - a3**2 - d3**2 - d4**2) / (2 * a2)
    return abs(np.sin(q[4])) > 1e-3 and px * px + py * py - d3 * d3 > 1e-6 and a3 * a3 + d4 * d4 - K * K > 1e-6


@settings(max_examples=300, deadline=None)
@given(q=arrays(float, (6,), elements=angles))
def test_fk_then_ik_contains_q_and_every_solution_reproduces_T(q):
    assume(regular(q))
    T = fk(PUMA_FREE, q)
    sols = ik_puma560(PUMA_FREE, T, within_limits=False)
    assert len(sols) == 8
    assert contains(sols, q)
    for s in sols:
        np.testing.assert_allclose(fk(PUMA_FREE, s), T, atol=1e-9, rtol=0)
    # The eight are distinct joint vectors.
    for i in range(8):
        for j in range(i):
            assert angle_gap(sols[i], sols[j]) > 1e-6


@settings(max_examples=100, deadline=None)
@given(q=arrays(float, (6,), elements=angles))
def test_limits_filter_keeps_exactly_the_reachable_solutions(q):
    assume(regular(q))
    T = fk(PUMA, q)
    every = ik_puma560(PUMA, T, within_limits=False)
    kept = ik_puma560(PUMA, T, within_limits=True)
    assert len(kept) <= len(every)
    for s in kept:
        assert within_limits(PUMA, s)
        np.testing.assert_allclose(fk(PUMA, s), T, atol=1e-9, rtol=0)
        assert contains(every, s)
    # A solution is dropped only if no 2 pi shift of its angles fits the limits.
    lim = PUMA.qlim
    for s in every:
        fits = all(any(lim[j, 0] <= s[j] + 2 * np.pi * k <= lim[j, 1] for k in (-1, 0, 1)) for j in range(6))
        assert fits == contains(kept, s)
    if within_limits(PUMA, q):
        assert contains(kept, q)


def test_wrist_flip_eq_4_83():
    q = np.radians([20.0, -30.0, -60.0, 40.0, 50.0, -70.0])
    sols = ik_puma560(PUMA_FREE, fk(PUMA_FREE, q), within_limits=False)
    flipped = q + np.radians([0, 0, 0, 180, 0, 180])
    flipped[4] = -q[4]
    assert contains(sols, q) and contains(sols, flipped)


def test_unreachable_poses_give_empty_list():
    far = tf.transform(np.eye(3), [2.0, 0.0, 0.0])
    assert ik_puma560(PUMA, far) == []
    # Closer to the z0 axis than the shoulder offset d3: eq. 4.64 has no real root.
    assert ik_puma560(PUMA, tf.transform(np.eye(3), [0.05, 0.05, 0.3])) == []
    q, ok = ik_puma560_batch(PUMA, np.stack([far, fk(PUMA, np.zeros(6))]))
    assert not ok[0].any() and ok[1].all()


def test_bad_targets_raise():
    with pytest.raises(ValueError, match="orthonormal"):
        ik_puma560(PUMA, np.diag([1.0, 1.0, 1.1, 1.0]))
    with pytest.raises(ValueError, match="homogeneous"):
        bad = np.eye(4)
        bad[3, 0] = 0.5
        ik_puma560(PUMA, bad)
    with pytest.raises(ValueError, match="shape"):
        ik_puma560(PUMA, np.eye(3))
    with pytest.raises(ValueError, match="det"):
        ik_puma560(PUMA, np.diag([1.0, 1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="PUMA 560 structure"):
        ik_puma560(planar_3link(0.1, 0.1, 0.1), np.eye(4))
    with pytest.raises(ValueError, match="orthonormal"):
        ik_puma560_batch(PUMA, np.stack([np.eye(4), np.diag([2.0, 1, 1, 1])]))
    assert is_puma560_like(PUMA) and not is_puma560_like(planar_3link(0.1, 0.1, 0.1))


def test_rounded_target_needs_a_looser_tolerance():
    T = np.round(fk(PUMA, np.radians([10, -20, -30, 40, 50, 60])), 4)
    with pytest.raises(ValueError):
        ik_puma560(PUMA, T)
    sols = ik_puma560(PUMA, T, tol=1e-3)
    assert len(sols) > 0


@pytest.mark.parametrize("theta5", [0.0, 1e-14])
def test_wrist_singularity(theta5):
    q = np.radians([15.0, -40.0, -50.0, 35.0, 0.0, 25.0])
    q[4] = theta5
    T = fk(PUMA_FREE, q)
    sols = ik_puma560(PUMA_FREE, T, within_limits=False, theta4_at_singularity=0.3)
    assert len(sols) >= 4
    for s in sols:
        np.testing.assert_allclose(fk(PUMA_FREE, s), T, atol=1e-9, rtol=0)
    # theta1..theta3 and theta5 are determined; of theta4 and theta6 only their sum is.
    unflipped = [s for s in sols if abs(s[4]) < 1e-6 and angle_gap(s[3], 0.3) < 1e-9]
    assert any(angle_gap(s[:3], q[:3]) < 1e-9 for s in unflipped)
    for s in unflipped:
        assert angle_gap(s[3] + s[5], q[3] + q[5]) < 1e-9


def test_tool_is_taken_off_first():
    tool = tf.transform(tf.rotx(0.4), [0.0, 0.02, 0.1])
    arm = SerialArm(PUMA_FREE.links, tool=tool)
    q = np.radians([30.0, -60.0, -20.0, 10.0, 70.0, -40.0])
    sols = ik_puma560(arm, fk(arm, q), within_limits=False)
    assert contains(sols, q)


def test_eq_4_73_needs_a_plus_sign():
    # The notes print the cosine argument of eq. 4.73 as (a2 s3 - d4) pz - (a3 + a2 c3)(c1 px + s1 py);
    # with that minus sign theta23 comes out wrong, with a plus it is right.
    a2, a3, d3, d4 = 0.4318, 0.0203, 0.15005, 0.4318
    q = np.radians([25.0, -35.0, -55.0, 0.0, 30.0, 0.0])
    px, py, pz = fk(PUMA_FREE, q)[:3, 3]
    c1, s1, c3, s3 = np.cos(q[0]), np.sin(q[0]), np.cos(q[2]), np.sin(q[2])
    u = c1 * px + s1 * py
    y = (-a3 - a2 * c3) * pz - u * (d4 - a2 * s3)
    plus = np.arctan2(y, (a2 * s3 - d4) * pz + (a3 + a2 * c3) * u)
    minus = np.arctan2(y, (a2 * s3 - d4) * pz - (a3 + a2 * c3) * u)
    assert angle_gap(plus, q[1] + q[2]) < 1e-12
    assert angle_gap(minus, q[1] + q[2]) > 0.1


@settings(max_examples=20, deadline=None)
@given(Q=arrays(float, (6, 6), elements=angles))
def test_batch_ik_equals_per_call(Q):
    Ts = fk(PUMA_FREE, Q)
    qb, ok = ik_puma560_batch(PUMA_FREE, Ts)
    assert qb.shape == (6, 8, 6) and ok.all()
    for k in range(6):
        np.testing.assert_allclose(fk(PUMA_FREE, qb[k]), np.broadcast_to(Ts[k], (8, 4, 4)), atol=1e-8, rtol=0)
        if regular(Q[k]):
            single = ik_puma560(PUMA_FREE, Ts[k], within_limits=False)
            assert len(single) == 8
            for s, b in zip(single, qb[k]):
                assert angle_gap(s, b) < 1e-9


def test_batch_ik_within_limits_matches_per_call():
    Q = np.random.default_rng(2).uniform(-np.pi, np.pi, (50, 6))
    Ts = fk(PUMA, Q)
    qb, ok = ik_puma560_batch(PUMA, Ts, within_limits=True)
    for k in range(50):
        single = ik_puma560(PUMA, Ts[k], within_limits=True)
        assert len(single) == ok[k].sum()
        for s in single:
            assert contains(qb[k][ok[k]], s, 1e-9)
        assert within_limits(PUMA, qb[k][ok[k]]).all() if ok[k].any() else True


# --- numeric inverse kinematics -------------------------------------------------------------


def test_numeric_converges_to_a_closed_form_solution():
    q = np.radians([20.0, -50.0, -40.0, 30.0, 60.0, -20.0])
    T = fk(PUMA, q)
    result = ik_numeric(PUMA, T, q + 0.2)
    assert isinstance(result, NumericIK) and result.converged
    assert result.residual < 1e-10 and result.iterations > 0
    np.testing.assert_allclose(fk(PUMA, result.q), T, atol=1e-9, rtol=0)
    assert contains(ik_puma560(PUMA, T, within_limits=False), result.q, 1e-8)


def test_numeric_reports_failure_when_unreachable():
    result = ik_numeric(PUMA, tf.transform(np.eye(3), [1.5, 0.0, 0.0]), np.zeros(6), max_iter=100)
    assert not result.converged
    assert result.residual > 0.5  # at least the distance beyond the reach
    assert "converged=False" in repr(result)


def test_numeric_planar_task_for_n_below_6():
    arm = planar_3link(0.1, 0.1, 0.05)
    q = np.radians([30.0, 40.0, 30.0])
    T = fk(arm, q)
    result = ik_numeric(arm, T, [0.1, 0.2, 0.3], task="planar")
    assert result.converged
    np.testing.assert_allclose(fk(arm, result.q), T, atol=1e-9, rtol=0)
    # A full 6-D task is no harder here because the goal lies in the arm's subspace.
    assert ik_numeric(arm, T, [0.1, 0.2, 0.3], task="full").converged


def test_numeric_bad_input():
    with pytest.raises(ValueError, match="task"):
        ik_numeric(PUMA, np.eye(4), np.zeros(6), task="everything")
    with pytest.raises(ValueError, match="shape"):
        ik_numeric(PUMA, np.eye(4), np.zeros(5))
    with pytest.raises(ValueError, match="orthonormal"):
        ik_numeric(PUMA, np.diag([1.0, 2.0, 1.0, 1.0]), np.zeros(6))
    with pytest.raises(TypeError):
        ik_numeric("puma", np.eye(4), np.zeros(6))


def test_prismatic_numeric():
    arm = SerialArm([Link(0, 0, 0), Link(-np.pi / 2, 0, 0.2, joint="prismatic"), Link(0, 0.0, 0.1)])
    q = np.array([0.3, 0.25, -0.4])
    result = ik_numeric(arm, fk(arm, q), [0.0, 0.1, 0.0], task="position")
    assert result.converged
    np.testing.assert_allclose(fk(arm, result.q)[:3, 3], fk(arm, q)[:3, 3], atol=1e-9, rtol=0)


def test_nearest_solution():
    from robolib.inverse import nearest_solution

    q = np.radians([20.0, -50.0, -40.0, 30.0, 60.0, -20.0])
    sols = ik_puma560(PUMA_FREE, fk(PUMA_FREE, q), within_limits=False)
    best, k = nearest_solution(sols, q + 0.01)
    assert angle_gap(best, q) < 1e-9 and angle_gap(sols[k], q) < 1e-9
    # Angles are compared modulo 2 pi: 179 deg is next to -179 deg.
    near, k = nearest_solution([[np.radians(179.0)], [np.radians(90.0)]], [np.radians(-179.0)])
    assert k == 0
    # A heavy weight on joint 1 prefers the solution that keeps joint 1 still.
    _, k = nearest_solution([[0.0, 3.0], [0.5, 0.0]], [0.0, 0.0], weights=[10.0, 1.0])
    assert k == 0
    assert nearest_solution([], q) == (None, None)
    with pytest.raises(ValueError, match="weights"):
        nearest_solution(sols, q, weights=-np.ones(6))


def test_numeric_ik_refuses_the_planar_task_on_a_spatial_arm():
    arm = puma560()
    with pytest.raises(ValueError, match='task="planar" needs a planar arm'):
        ik_numeric(arm, fk(arm, np.zeros(6)), np.zeros(6), task="planar")


def test_geometric_jacobian_is_deprecated_but_still_answers():
    from robolib.inverse import geometric_jacobian
    from robolib.velocity import jacobian

    arm = puma560()
    q = np.linspace(0.1, 0.6, 6)
    with pytest.warns(DeprecationWarning, match=r"^geometric_jacobian only repeats robolib\.velocity\.jacobian and fk"):
        J, T = geometric_jacobian(arm, q)
    np.testing.assert_array_equal(J, jacobian(arm, q))
    np.testing.assert_array_equal(T, fk(arm, q))
    with pytest.warns(DeprecationWarning) as caught:
        geometric_jacobian(arm, q)
    # stacklevel=2: the warning names the caller, not robolib.  (Not "== __file__": under mutation testing,
    # mutmut's trampoline is the caller.)
    assert os.path.basename(os.path.dirname(caught[0].filename)) != "robolib"


def test_a_four_decimal_target_gives_the_same_solutions_singly_and_in_a_batch_and_numerically():
    arm = puma560()
    q = np.radians([10, -30, 20, 40, 30, -20])
    T = fk(arm, q).round(4)
    single = np.array(ik_puma560(arm, T, within_limits=False, tol=1e-3))
    batch, ok = ik_puma560_batch(arm, T, tol=1e-3)
    for s in single:
        assert np.min(np.max(np.abs(batch[0][ok[0]] - s), axis=1)) < 1e-9
    result = ik_numeric(arm, T, q + 0.05, orth_tol=1e-3)
    assert result.converged


def test_nearest_solution_does_not_wrap_a_prismatic_joint():
    from robolib.inverse import nearest_solution

    # joint 2 is prismatic: 6.3 m away is far, though 6.3 is nearly 2 pi
    sols = [[0.0, 6.3], [0.5, 0.2]]
    assert nearest_solution(sols, [0.0, 0.0])[1] == 0  # all treated as angles: 6.3 rad wraps to 0.017
    assert nearest_solution(sols, [0.0, 0.0], revolute=[True, False])[1] == 1
    with pytest.raises(ValueError, match="revolute must be 2 booleans"):
        nearest_solution(sols, [0.0, 0.0], revolute=[1, 0])


def test_numeric_is_the_damped_least_squares_loop_written_out():
    # The loop the chapter writes out: (J^T J + lambda^2 I) dq = J^T e, lambda x 0.3 on success and x 4 on failure
    from robolib.inverse import pose_error
    from robolib.velocity import jacobian

    q0 = np.radians([10, -60, -20, 30, 70, -40])
    T = fk(PUMA_FREE, np.radians([30, -40, -50, 40, 50, 20]))
    q, lam, steps = q0.copy(), 1e-2, 0
    e = pose_error(T, fk(PUMA_FREE, q))
    while np.linalg.norm(e) > 1e-10 and steps < 200:
        steps += 1
        J = jacobian(PUMA_FREE, q)
        dq = np.linalg.solve(J.T @ J + lam**2 * np.eye(6), J.T @ e)
        e_new = pose_error(T, fk(PUMA_FREE, q + dq))
        if np.linalg.norm(e_new) < np.linalg.norm(e):
            q, e, lam = q + dq, e_new, max(0.3 * lam, 1e-9)
        else:
            lam *= 4
    result = ik_numeric(PUMA_FREE, T, q0)
    assert result.converged and result.iterations == steps
    assert angle_gap(result.q, q) < 1e-12
    assert np.allclose(fk(PUMA_FREE, result.q), T, atol=1e-9, rtol=0)


# --- PUMA 560: the single-pose path on floats against the batch path ------------------------
#
# ik_puma560 solves one pose on Python floats with the equations ik_puma560_batch runs on arrays
# (robolib.inverse._puma_arm_pairs, _puma_wrist, _puma_flip); the helpers around them each stand
# for an array function.  These tests check each pair equal, on random arms with the structure of
# Fig. 3.21 and on poses chosen near where the closed form is ill-conditioned.

POSE_KINDS = ("any", "wrist", "elbow", "beyond", "shoulder", "outside")


@st.composite
def puma_like_arms(draw, tool_reach=0.2):
    """An arm with the structure of Fig. 3.21, random a2 > 0, a3, d3 and d4, with or without limits and a tool.

    The tool's origin is up to ``tool_reach`` m from the wrist along each axis.
    """
    a2 = draw(st.floats(0.05, 1.0))
    a3, d3, d4 = (draw(st.floats(-0.4, 0.4)) for _ in range(3))
    limits = draw(st.sampled_from([None, PUMA.qlim, "random"]))
    if isinstance(limits, str):
        limits = [sorted(draw(st.lists(st.floats(-4.0, 4.0), min_size=2, max_size=2, unique=True))) for _ in range(6)]
    twists = (0.0, -np.pi / 2, 0.0, -np.pi / 2, np.pi / 2, -np.pi / 2)
    lengths, offsets = (0.0, 0.0, a2, a3, 0.0, 0.0), (0.0, 0.0, d3, d4, 0.0, 0.0)
    links = [
        Link(alpha, a, d, qlim=None if limits is None else tuple(limits[i]))
        for i, (alpha, a, d) in enumerate(zip(twists, lengths, offsets))
    ]
    tool = None
    if draw(st.booleans()):
        axis = draw(arrays(float, 3, elements=st.floats(0.1, 1.0)))
        origin = draw(arrays(float, 3, elements=st.floats(-1.0, 1.0))) * tool_reach
        tool = tf.transform(tf.rot_axis(axis, draw(angles)), origin)
    return SerialArm(links, tool=tool)


def pose_near_trouble(arm, q, kind, delta):
    """fk(arm, q), moved to where the closed form is ill-conditioned by ``kind`` (one of POSE_KINDS)."""
    q = np.array(q, dtype=float)
    a3, d4 = arm.links[3].a, arm.links[3].d
    if kind == "wrist":  # sin(theta5) = 0 or nearly
        q[4] = np.pi * (q[4] > 0) + delta
    elif kind in ("elbow", "beyond"):  # a3 c3 - d4 s3 = +-sqrt(a3^2 + d4^2), stretched or folded: eq. 4.68's root is 0
        q[2] = np.arctan2(-d4, a3) + np.pi * (q[2] > 0) + delta * (kind == "elbow")
    T = fk(arm, q)
    if kind in ("beyond", "shoulder", "outside"):
        T06 = T @ tf.inverse_transform(arm.tool) if arm.tool is not None else T.copy()
        if kind == "beyond":  # the wrist centre moved out by |delta| (relative): just out of reach, or clamped
            T06[:3, 3] *= 1 + abs(delta)
        elif kind == "shoulder":  # the wrist centre |d3| (1 + delta) from z0: eq. 4.64's root near 0
            T06[:2, 3] *= abs(arm.links[2].d) * (1 + delta) / max(np.hypot(*T06[:2, 3]), 1e-300)
        else:
            T06[:3, 3] *= 3.0  # out of reach
        T = T06 @ arm.tool if arm.tool is not None else T06
    return T


trouble = dict(
    arm=puma_like_arms(),
    q=arrays(float, (6,), elements=angles),
    kind=st.sampled_from(POSE_KINDS),
    delta=st.sampled_from([0.0, 1e-15, -1e-13, 1e-12, -1e-10, 1e-8, -1e-6, 1e-3]),
)


@settings(max_examples=300, deadline=None)
@given(**trouble, theta4=angles)
def test_float_path_gives_the_batch_candidates(arm, q, kind, delta, theta4):
    T = pose_near_trouble(arm, q, kind, delta)
    _, _, _, floats = inv._float_candidates(arm, T, ROTATION_TOL, theta4)
    batch, ok = ik_puma560_batch(arm, T, theta4_at_singularity=theta4)
    assert bool(floats) == ok[0].all() and (ok[0].all() or not ok[0].any())
    for f, b in zip(floats, batch[0]):
        f = np.array(f)
        assert np.all(np.abs(f) <= np.pi)
        assert angle_gap(f[[0, 1, 2, 4]], b[[0, 1, 2, 4]]) < 1e-9
        if abs(np.sin(b[4])) > 1e-6:  # near sin(theta5) = 0 theta4 and theta6 are ill-conditioned; only the pose counts
            assert angle_gap(f[[3, 5]], b[[3, 5]]) < 1e-9
        np.testing.assert_allclose(fk(arm, f), fk(arm, b), atol=1e-9, rtol=0)


@settings(max_examples=300, deadline=None)
@given(**trouble, theta4=angles)
def test_float_path_is_the_batch_path_bit_for_bit_with_the_same_atan2(arm, q, kind, delta, theta4):
    # The two paths run the same equations, operation for operation; only numpy's arctan2 and hypot differ from
    # math's (here numpy's own SIMD code).  With math's functions in the batch as well, the bits agree.
    T = pose_near_trouble(arm, q, kind, delta)
    _, _, _, floats = inv._float_candidates(arm, T, ROTATION_TOL, theta4)
    elementwise = {name: np.vectorize(getattr(math, name), otypes=[float]) for name in ("atan2", "hypot")}
    with pytest.MonkeyPatch.context() as patch:
        for name, function in elementwise.items():
            patch.setattr(inv._PUMA_NUMPY, name, function)
        batch, ok = ik_puma560_batch(arm, T, theta4_at_singularity=theta4)
    if floats:
        assert ok.all() and np.array_equal(np.array(floats), batch[0])
    else:
        assert not ok.any()


@settings(max_examples=100, deadline=None)
@given(**trouble)
def test_float_path_ik_equals_the_batch_path_away_from_the_edges(arm, q, kind, delta):
    # Where no candidate needs polishing and none repeats, ik_puma560 is the batch's solutions in the batch's order.
    T = pose_near_trouble(arm, q, kind, delta)
    batch, ok = ik_puma560_batch(arm, T, within_limits=True)
    every, _ = ik_puma560_batch(arm, T)
    assume(ok.any() and inv._pose_errors(fk(arm, every[0]), T).max() < 1e-13 and len(inv._dedupe(every[0], 1e-6)) == 8)
    # and away from the wrist's threshold: with |sin theta5| within rounding (1e-14) of WRIST_SINGULAR_TOL, the float
    # and numpy paths may fall on different sides of it; both answers reproduce T, but theta4 differs (it is free
    # there), and with it which flipped wrist fits joint 4's limits
    assume(np.all(np.abs(np.abs(np.sin(every[0][:, 4])) - WRIST_SINGULAR_TOL) > 1e-14))
    single = ik_puma560(arm, T)
    assert len(single) == ok[0].sum()
    for s, b in zip(single, batch[0][ok[0]]):
        assert angle_gap(s[[0, 1, 2, 4]], b[[0, 1, 2, 4]]) < 1e-9
        if abs(np.sin(b[4])) > 1e-6:
            assert angle_gap(s, b) < 1e-9
        np.testing.assert_allclose(fk(arm, s), T, atol=1e-9, rtol=0)


@settings(max_examples=300, deadline=None)
@given(
    q=arrays(float, (6,), elements=angles),
    noise=st.sampled_from([0.0, 1e-17, 1e-15, 3e-15, 1e-14, 1e-12, 1e-7, 1e-5, 1e-3, 0.1]),
    shear=st.booleans(),
    bottom=st.sampled_from([0.0, 1e-9, 1e-3]),
    tol=st.sampled_from([0.0, 1e-16, 5e-15, 1e-14, 1e-12, 1e-6, 1e-3, 1.0]),
    bad=st.sampled_from([None, "nan", "inf", "reflection", "shape", "list"]),
    seed=st.integers(0, 2**32 - 1),
)
def test_float_check_of_a_target_is_check_target(q, noise, shear, bottom, tol, bad, seed):
    rng = np.random.default_rng(seed)
    T = fk(PUMA, q)
    if shear:  # rows i and j of R off orthogonal by 2 noise, every other product of rows nearly exact
        i, j = rng.choice(3, 2, replace=False)
        S = np.eye(3)
        S[i, j] = S[j, i] = noise
        T[:3, :3] = S @ T[:3, :3]
    else:
        T[:3, :3] += noise * rng.standard_normal((3, 3))
    T[3, rng.integers(4)] += bottom * rng.choice([-1.0, 1.0])
    if bad == "nan":
        T[rng.integers(4), rng.integers(4)] = np.nan
    elif bad == "inf":
        T[rng.integers(3), 3] = np.inf
    elif bad == "reflection":
        T[:3, 2] *= -1
    elif bad == "shape":
        T = T[:3]
    elif bad == "list":
        T = T.tolist()
    try:
        expected = inv._check_target(T, tol).ravel().tolist()
    except (TypeError, ValueError) as exc:
        with pytest.raises(type(exc)) as info:
            inv._target_values(T, tol)
        assert str(info.value) == str(exc)
    else:
        assert inv._target_values(T, tol) == expected


def test_float_check_of_a_target_refuses_every_reflection():
    """Thirty orthonormal R with det = -1 (a rotation with one column negated): the float check must find the
    sign of the determinant from all six of its products, and refuse each with _check_target's message."""
    rng = np.random.default_rng(7)
    for q in rng.uniform(-np.pi, np.pi, (30, 6)):
        T = fk(PUMA, q)
        T[:3, rng.integers(3)] *= -1
        with pytest.raises(ValueError) as expected:
            inv._check_target(T, 1e-6)
        with pytest.raises(ValueError) as info:
            inv._target_values(T, 1e-6)
        assert str(info.value) == str(expected.value)


@pytest.mark.parametrize(
    "defect",
    ["norm 0", "norm 1", "norm 2", "dot 0 1", "dot 0 2", "dot 1 2", "bottom 0", "bottom 1", "bottom 2", "bottom 3"],
)
def test_float_check_of_a_target_with_one_defect_is_check_target(defect):
    """Each of the float check's ten terms on its own: one row of R 1e-10 too long, two rows 1e-10 rad off
    orthogonal (the other products exact), or one entry of the last row 1e-3 off.  The first two are within
    tol = 1e-6 but above the float path's 1e-14, so R is made orthonormal; the last is past tol and refused."""
    T = fk(PUMA, np.radians([10.0, -30.0, 20.0, 40.0, 50.0, 60.0]))
    kind, *index = defect.split()
    R = T[:3, :3]
    if kind == "norm":
        R[int(index[0])] *= 1 + 1e-10
    elif kind == "dot":
        i, j = map(int, index)
        eps = 1e-10
        R[j] = np.cos(eps) * R[j] + np.sin(eps) * R[i]
    else:
        T[3, int(index[0])] += 1e-3
    if kind != "bottom":  # the defect is the one term of R R^T - I off zero
        i, j = (int(index[0]),) * 2 if kind == "norm" else map(int, index)
        big = np.argwhere(np.abs(R @ R.T - np.eye(3)) > 1e-13).tolist()
        assert sorted(map(tuple, big)) == sorted({(i, j), (j, i)})
    try:
        expected = inv._check_target(T, 1e-6).ravel().tolist()
    except ValueError as exc:
        assert kind == "bottom"
        with pytest.raises(ValueError) as info:
            inv._target_values(T, 1e-6)
        assert str(info.value) == str(exc)
    else:
        assert kind != "bottom"
        assert expected != T.ravel().tolist()  # made orthonormal
        assert inv._target_values(T, 1e-6) == expected


@settings(max_examples=200, deadline=None)
@given(
    **dict(trouble, arm=puma_like_arms(tool_reach=2.0)),  # a long tool, whose position error outweighs the rotation's
    error=st.sampled_from([0.0, 1e-12, 1e-6, 0.1]),
    seed=st.integers(0, 2**32 - 1),
)
def test_float_residuals_are_the_pose_errors_of_fk(arm, q, kind, delta, error, seed):
    T = pose_near_trouble(arm, q, kind, delta)
    _, t, t06, floats = inv._float_candidates(arm, T, ROTATION_TOL, 0.0)
    assume(floats)
    # Candidates made wrong by up to ``error`` rad, each pair still two wrists of one arm solution (eq. 4.83)
    wrong = np.array(floats[::2]) + error * np.random.default_rng(seed).uniform(-1, 1, (4, 6))
    pairs = [[list(w), [*w[:3], *inv._puma_flip(*w[3:])]] for w in wrong]
    candidates = [[tf.wrap_angle(x) for x in s] for pair in pairs for s in pair]
    expected = inv._pose_errors(fk(arm, np.array(candidates)), np.reshape(t, (4, 4)))
    got = np.array(inv._residuals(candidates, t06, inv._puma_floats(arm)))
    np.testing.assert_allclose(got, expected, atol=1e-14, rtol=1e-9)


@settings(max_examples=200, deadline=None)
@given(**trouble, theta4=angles)
def test_distinct_candidates_are_kept_whole_by_dedupe(arm, q, kind, delta, theta4):
    _, _, _, floats = inv._float_candidates(arm, pose_near_trouble(arm, q, kind, delta), ROTATION_TOL, theta4)
    assume(floats)
    if inv._distinct_candidates(floats):
        assert len(inv._dedupe(np.array(floats))) == 8


@settings(max_examples=200, deadline=None)
@given(links=dh_links(6), data=st.data())
def test_float_wrap_to_limits_is_wrap_to_limits(links, data):
    n = len(links)
    limits = [data.draw(st.none() | st.lists(st.floats(-7.0, 7.0), min_size=2, max_size=2, unique=True)) for _ in links]
    arm = SerialArm([replace(link, qlim=lim and tuple(sorted(lim))) for link, lim in zip(links, limits)])
    Q = data.draw(arrays(float, (8, n), elements=st.floats(-8.0, 8.0) | st.sampled_from([np.pi, -np.pi, 0.0])))
    wrapped, ok = wrap_to_limits(arm, Q)
    assert wrap_to_limits_values(Q.tolist(), limit_values(arm)) == wrapped[ok].tolist()


def test_poses_on_the_workspace_boundary_give_each_solution_once():
    # Where a square root's argument is a hair below 0 it counts as 0 (REACH_TOL): the two shoulders or
    # the two elbows coincide, and each coinciding solution is returned once.
    a3, d3, d4 = 0.0203, 0.15005, 0.4318
    q = np.radians([30.0, -40.0, 0.0, 20.0, 50.0, 10.0])
    q[2] = np.arctan2(-d4, a3)  # stretched: a3 c3 - d4 s3 = sqrt(a3^2 + d4^2), eq. 4.68's root is 0
    stretched = fk(PUMA_FREE, q)
    stretched[:3, 3] *= 1 + 1e-14
    beside = fk(PUMA_FREE, np.radians([30.0, -40.0, -50.0, 20.0, 50.0, 10.0]))
    beside[:2, 3] *= d3 * (1 - 1e-13) / np.hypot(*beside[:2, 3])  # the wrist centre d3 from z0: eq. 4.64's root is 0
    for T in (stretched, beside):
        sols = ik_puma560(PUMA_FREE, T, within_limits=False)
        assert len(sols) == 4
        for i, s in enumerate(sols):
            np.testing.assert_allclose(fk(PUMA_FREE, s), T, atol=1e-9, rtol=0)
            assert all(angle_gap(s, other) > 1e-6 for other in sols[:i])
        assert len(ik_puma560_batch(PUMA_FREE, T)[0][0]) == 8  # the batch keeps the repeats


def test_float_path_notices_a_new_tool():
    arm = SerialArm(PUMA_FREE.links)
    q = np.radians([30.0, -60.0, -20.0, 10.0, 70.0, -40.0])
    assert contains(ik_puma560(arm, fk(arm, q), within_limits=False), q)
    arm.tool = tf.transform(tf.rotx(0.4), [0.0, 0.02, 0.1])
    assert contains(ik_puma560(arm, fk(arm, q), within_limits=False), q)


def test_float_path_takes_numpy_scalars_and_checks_them_like_as_scalar():
    T = fk(PUMA, np.radians([10, -30, 20, 40, 50, 60]))
    same = ik_puma560(PUMA, T, tol=np.float64(1e-6), theta4_at_singularity=np.float64(0.0))
    assert all(np.array_equal(a, b) for a, b in zip(same, ik_puma560(PUMA, T)))
    for bad, error, words in (
        (np.nan, ValueError, "finite"),
        ("0.1", TypeError, "real number"),
        ([0.1], TypeError, "real number"),
    ):
        with pytest.raises(error, match=words):
            ik_puma560(PUMA, T, theta4_at_singularity=bad)
        with pytest.raises(error, match=words):
            ik_puma560(PUMA, T, tol=bad)


# --- arguments named in messages, tolerances and edge cases ---------------------------------


@pytest.mark.parametrize("name", ["x", "y", "phi", "L1", "L2"])
def test_planar_names_the_argument_that_is_not_a_number(name):
    args = {**dict(x=0.1, y=0.1, phi=0.0, L1=0.1, L2=0.1), name: "0.1"}
    with pytest.raises(TypeError, match=rf"^{name} must be a real number"):
        ik_planar3(**args)


@pytest.mark.parametrize("L1, L2", [(0.1, 0.0), (0.1, -0.1), (-0.1, 0.1)])
def test_planar_needs_both_lengths_positive(L1, L2):
    with pytest.raises(ValueError, match="L1 and L2 must be > 0"):
        ik_planar3(0.1, 0.1, 0.0, L1, L2)


@pytest.mark.parametrize("method", ["algebraic", "geometric"])
@pytest.mark.parametrize(
    "L1, L2, c2, count",
    [
        (1.0, 1.0, 1 + 2e-12, 1),  # stretched out, a hair beyond the reach L1 + L2: still the boundary
        (1.0, 1.0, 1 - 2e-12, 1),  # a hair inside: the two elbows are one
        (1.0, 1.0, 1 + 4.5e-12, 0),  # beyond |c2| - 1 = 4 REACH_TOL: out of reach
        (1.0, 1.0, 1 - 4.5e-12, 2),  # inside by more than 4 REACH_TOL: two elbows, theta2 = +-3e-6 rad
        (2.0, 1.0, -1 - 2e-12, 1),  # folded back, a hair inside the hole of radius L1 - L2
        (1.0, 2.0, -1 - 2e-12, 1),  # folded back with the second link the longer
        (2.0, 1.0, -1 - 4.5e-12, 0),
    ],
)
def test_planar_boundary_tolerance_is_4_reach_tol_on_c2(method, L1, L2, c2, count):
    # Craig eq. 4.14 backwards: the target on the x axis at r^2 = L1^2 + L2^2 + 2 L1 L2 c2
    x = math.sqrt(L1 * L1 + L2 * L2 + 2 * L1 * L2 * c2)
    sols = ik_planar3(x, 0.0, 0.3, L1, L2, method=method)
    assert len(sols) == count
    for s in sols:
        px, py, phi = planar_wrist(s, L1, L2)
        assert abs(px - x) < 1e-11 and abs(py) < 1e-11 and angle_gap(phi, 0.3) < 1e-12
    if count == 2:
        np.testing.assert_allclose([s[1] for s in sols], [3e-6, -3e-6], rtol=1e-3)


@pytest.mark.parametrize("method", ["algebraic", "geometric"])
def test_planar_boundary_tolerance_is_inclusive(method):
    # |c2| - 1 = 4 REACH_TOL exactly (y = 2^-25 makes x^2 + y^2 land on the double 2 c2 + 2) is still the boundary
    c2 = 1 + 4 * inv.REACH_TOL
    x, y = math.sqrt(2 * c2 + 2), 2.0**-25
    assert (x * x + y * y - 1.0 - 1.0) / 2.0 == c2  # eq. 4.14 with L1 = L2 = 1
    (s,) = ik_planar3(x, y, 0.0, 1.0, 1.0, method=method)
    assert abs(s[1]) < 1e-12 and abs(s[0] - math.atan2(y, x)) < 1e-12


@pytest.mark.parametrize("method", ["algebraic", "geometric"])
def test_planar_boundary_solutions_point_the_arm_at_the_target(method):
    # On the boundary k2 = L2 s2 = 0, but theta1 still comes from Atan2(y, x): straight up, and folded back down
    (up,) = ik_planar3(0.0, 0.3, 1.0, 0.2, 0.1, method=method)
    np.testing.assert_allclose(up, [np.pi / 2, 0.0, 1.0 - np.pi / 2], atol=1e-7, rtol=0)
    (down,) = ik_planar3(0.0, -0.1, 1.0, 0.2, 0.1, method=method)
    assert angle_gap(down, [-np.pi / 2, np.pi, 1.0 + np.pi / 2 - np.pi]) < 1e-7


@pytest.mark.parametrize("method", ["algebraic", "geometric"])
def test_planar_elbow_where_k1_vanishes(method):
    # L1 = 0.1, L2 = 0.2, theta2 = +-120 deg: k1 = L1 + L2 c2 = 0, so theta1 = Atan2(y, x) -+ 90 deg = 120 -+ 90 deg
    q = np.radians([30.0, 120.0, 10.0])
    x, y, phi = planar_wrist(q, 0.1, 0.2)
    sols = ik_planar3(x, y, phi, 0.1, 0.2, method=method)
    np.testing.assert_allclose(np.degrees(sols[0]), [30.0, 120.0, 10.0], atol=1e-9, rtol=0)
    np.testing.assert_allclose(np.degrees(sols[1]), [-150.0, -120.0, 70.0], atol=1e-9, rtol=0)


@pytest.mark.parametrize("L1, L2", [(1.0, 1.0), (0.3, 0.2)])
def test_planar_algebraic_route_is_exact_near_the_stretched_arm(L1, L2):
    # Craig's Atan2 route keeps full precision where the law of cosines' acos of a number near -1 does not:
    # with theta2 = 1e-5 rad the algebraic solutions put frame {3} on the target to rounding (1e-16).
    q = np.array([0.4, 1e-5, 0.1])
    x, y, phi = planar_wrist(q, L1, L2)
    sols = ik_planar3(x, y, phi, L1, L2, method="algebraic")
    assert len(sols) == 2
    for s in sols:
        px, py, _ = planar_wrist(s, L1, L2)
        assert math.hypot(px - x, py - y) < 1e-14


def _puma_with(row, **change):
    """PUMA_FREE with one field of one link changed."""
    links = list(PUMA_FREE.links)
    links[row] = replace(links[row], **change)
    return SerialArm(links)


@pytest.mark.parametrize(
    "row, field, value, expected",
    [(row, "alpha", PUMA_FREE.links[row].alpha + delta, delta < 1e-12) for row in range(6) for delta in (1e-13, 1e-10)]
    + [(row, field, delta, delta < 1e-12) for row in (0, 1, 4, 5) for field in ("a", "d") for delta in (1e-13, 1e-10)]
    + [(row, "theta", delta, delta < 1e-12) for row in range(6) for delta in (1e-13, 1e-10)]
    + [(2, "a", 0.0, False), (2, "a", -0.4318, False), (2, "a", 2.0, True)]  # a2 > 0
    + [(3, "a", 0.0, True), (3, "a", -0.3, True), (2, "d", 0.0, True), (2, "d", -0.2, True), (3, "d", -0.1, True)]
    + [(2, "joint", "prismatic", False)],
)
def test_is_puma560_like_one_dh_parameter_at_a_time(row, field, value, expected):
    # Fig. 3.21: twists (0, -90, 0, -90, 90, -90) deg, a0 = a1 = a4 = a5 = 0, d1 = d2 = d5 = d6 = 0, no offsets,
    # revolute joints, within 1e-12; a2 > 0, while a3, d3 and d4 are free.
    assert is_puma560_like(_puma_with(row, **{field: value})) is expected


def test_is_puma560_like_needs_a_six_joint_serial_arm():
    tool = tf.transform(np.eye(3), [0.0, 0.0, 0.1])
    assert is_puma560_like(PUMA_FREE) and is_puma560_like(SerialArm(PUMA_FREE.links, tool=tool))
    assert not is_puma560_like(SerialArm(PUMA_FREE.links[:5]))
    assert not is_puma560_like(SerialArm([*PUMA_FREE.links, Link(0.0, 0.0, 0.0)]))
    assert not is_puma560_like("PUMA") and not is_puma560_like(None)


def test_puma_default_theta4_at_the_wrist_singularity_is_zero():
    # At sin(theta5) = 0 theta4 defaults to 0 (and the flipped wrist's to 180 deg), singly and in a batch
    T = fk(PUMA_FREE, np.radians([15.0, -40.0, -50.0, 35.0, 0.0, 25.0]))
    single = ik_puma560(PUMA_FREE, T, within_limits=False)
    batch = ik_puma560_batch(PUMA_FREE, T)[0][0]
    for sols in (single, batch):
        singular = [s for s in sols if abs(np.sin(s[4])) < 1e-9]
        assert len(singular) >= 2
        for s in singular:
            assert min(angle_gap(s[3], 0.0), angle_gap(s[3], np.pi)) < 1e-12


def test_puma_solutions_at_the_shoulder_boundary_are_polished_to_1e_12():
    # The wrist centre a hair (1e-12 relative) inside the cylinder of radius d3 about z0, where eq. 4.64's root
    # is clamped to 0: the closed form is off by several 1e-12, and a few Gauss-Newton steps bring it back.
    T = fk(PUMA_FREE, np.radians([140.0, 90.0, 100.0, 0.0, 140.0, -130.0]))
    T[:2, 3] *= 0.15005 * (1 - 1e-12) / np.hypot(*T[:2, 3])
    sols = ik_puma560(PUMA_FREE, T, within_limits=False)
    assert len(sols) == 4  # the two shoulders coincide
    for s in sols:
        np.testing.assert_allclose(fk(PUMA_FREE, s), T, atol=1e-12, rtol=0)


def test_distinct_candidates_near_the_elbow_boundary():
    # theta3 0.1 rad from the stretched arm: eq. 4.68's two values differ by about 0.2 rad, theta1's by more;
    # every candidate is distinct from the others, and _distinct_candidates says so.
    a3, d4 = 0.0203, 0.4318
    q = np.radians([30.0, -40.0, 0.0, 20.0, 50.0, 10.0])
    q[2] = np.arctan2(-d4, a3) + 0.1
    _, _, _, floats = inv._float_candidates(PUMA_FREE, fk(PUMA_FREE, q), ROTATION_TOL, 0.0)
    assert all(angle_gap(floats[i], floats[j]) > 1e-3 for i in range(8) for j in range(i))
    assert inv._distinct_candidates(floats)


def test_dedupe_keeps_the_first_of_rows_equal_modulo_2pi():
    a, b = [0.1, -0.2, 3.0], [0.1, -0.2, 2.0]
    q = np.array([a, np.add(a, [0.0, 2 * np.pi, 0.0]), b, np.add(a, 1e-12), b])
    np.testing.assert_array_equal(inv._dedupe(q), [a, b])


@pytest.mark.parametrize(
    "change, error, words",
    [
        (dict(theta4_at_singularity="0"), TypeError, "^theta4_at_singularity must be a real number"),
        (dict(tol="1e-6"), TypeError, "^tol must be a real number"),
        (dict(T=np.eye(3)), ValueError, r"^T must have shape \(4, 4\) or \(m, 4, 4\)"),
    ],
)
def test_batch_names_the_bad_argument(change, error, words):
    args = {**dict(arm=PUMA, T=np.eye(4)), **change}
    with pytest.raises(error, match=words):
        ik_puma560_batch(**args)


TILTED = SerialArm([Link(0.0, 0.0, 0.0), Link(1e-9, 0.3, 0.0), Link(0.0, 0.2, 0.0)])  # alpha_1 = 1e-9 rad: not planar


@pytest.mark.parametrize(
    "change, error, words",
    [
        (dict(q0=np.zeros(5)), ValueError, r"^q0 must have shape \(6,\)"),
        (dict(T=np.eye(3)), ValueError, r"^T must have shape \(4, 4\)"),
        (dict(tol="1e-10"), TypeError, "^tol must be a real number"),
        (dict(damping="0.01"), TypeError, "^damping must be a real number"),
        (dict(max_iter="200"), TypeError, "^max_iter must be a real number"),
        (dict(orth_tol="1e-6"), TypeError, "^orth_tol must be a real number"),
        (dict(task="planar"), ValueError, r'^task="planar" needs a planar arm'),
        (dict(arm=TILTED, q0=np.zeros(3), task="planar"), ValueError, r'^task="planar" needs a planar arm'),
    ],
)
def test_numeric_names_the_bad_argument(change, error, words):
    args = {**dict(arm=PUMA, T=np.eye(4), q0=np.zeros(6)), **change}
    with pytest.raises(error, match=words):
        ik_numeric(**args)


def test_numeric_ik_repr_shows_its_four_fields():
    result = NumericIK(q=np.array([0.5, -0.25]), converged=False, residual=1.2e-11, iterations=7)
    assert repr(result) == "NumericIK(q=[ 0.5  -0.25], converged=False, residual=1.2e-11, iterations=7)"
    # q rounds to 6 decimals, and a joint within 1e-6 of zero prints as 0, not in scientific notation
    result = NumericIK(q=np.array([1.23456789, 3e-9]), converged=True, residual=0.0, iterations=0)
    assert repr(result) == "NumericIK(q=[1.234568 0.      ], converged=True, residual=0.0e+00, iterations=0)"


def test_numeric_at_the_goal_takes_no_step():
    # |e| = 0 <= tol = 0 before the first step: converged, no iteration
    arm = planar_3link(0.3, 0.2, 0.1)
    q0 = np.array([0.2, 0.3, 0.4])
    result = ik_numeric(arm, fk(arm, q0), q0, task="position", tol=0.0)
    assert result.converged and result.iterations == 0 and result.residual == 0.0


def test_numeric_stops_when_lambda_reaches_1e6():
    # A goal 0.1 m above the plane of a planar arm already at its x and y: J^T e = 0, so every step is dq = 0
    # and fails to lower |e|; lambda grows x4 from 1e-2 and reaches 1e6 at the 14th (1e-2 4^13 < 1e6 <= 1e-2 4^14).
    arm = planar_3link(0.3, 0.2, 0.1)
    q0 = np.array([0.2, 0.3, 0.4])
    T = fk(arm, q0)
    T[2, 3] += 0.1
    result = ik_numeric(arm, T, q0, task="position")
    assert not result.converged and result.iterations == 14
    assert result.residual == pytest.approx(0.1, abs=1e-12)
    np.testing.assert_allclose(result.q, q0, atol=1e-15, rtol=0)


def test_numeric_takes_at_most_max_iter_steps():
    # A goal 3 m above a 0.9 m arm: each damped step creeps towards it, so the search runs out of steps
    far = tf.transform(np.eye(3), [0.3, 0.3, 3.0])
    assert ik_numeric(PUMA, far, np.zeros(6), task="position", max_iter=3).iterations == 3
    default = ik_numeric(PUMA, far, np.zeros(6), task="position")
    # at most max_iter's default; exactly 200 only if no step fails before, which rounding may decide
    assert not default.converged and default.iterations <= 200


def test_numeric_position_task_matches_x_y_and_z_only():
    q = np.radians([20.0, -50.0, -40.0, 30.0, 60.0, -20.0])
    T = fk(PUMA, q)
    T[:3, :3] = np.eye(3)  # an orientation the position task ignores
    result = ik_numeric(PUMA, T, q + 0.2, task="position")
    assert result.converged
    np.testing.assert_allclose(fk(PUMA, result.q)[:3, 3], T[:3, 3], atol=1e-9, rtol=0)


def test_numeric_wraps_revolute_joints_into_pi():
    # Started at theta1 = 3.2 rad, the search walks on to 3.3 rad and returns it as 3.3 - 2 pi
    arm = planar_3link(0.3, 0.2, 0.1)
    q = np.array([3.3, 0.3, 0.2])
    result = ik_numeric(arm, fk(arm, q), [3.2, 0.3, 0.2], task="planar")
    assert result.converged and np.all(np.abs(result.q) <= np.pi)
    np.testing.assert_allclose(result.q, [3.3 - 2 * np.pi, 0.3, 0.2], atol=1e-9, rtol=0)


def test_pose_error_checks_both_transforms_by_name():
    from robolib.inverse import pose_error

    off = np.eye(4)
    off[3, 0] = 1e-3  # last row off by more than 1e-6
    skewed = np.diag([1.0, 1.0 + 1e-3, 1.0, 1.0])  # rotation block off by 2e-3
    for args, words in (
        ((np.eye(3), np.eye(4)), r"^T_target must have shape \(4, 4\)"),
        ((np.eye(4), np.eye(3)), r"^T must have shape \(4, 4\)"),
        ((off, np.eye(4)), r"^T_target must be homogeneous"),
        ((np.eye(4), off), r"^T must be homogeneous"),
        ((skewed, np.eye(4)), r"^the rotation block of T_target must be orthonormal"),
    ):
        with pytest.raises(ValueError, match=words):
            pose_error(*args)
    with pytest.raises(ValueError, match="orthonormal"):  # check=False still checks R_target R^T
        pose_error(skewed, np.eye(4), check=False)


def test_nearest_solution_names_the_bad_argument():
    from robolib.inverse import nearest_solution

    for args, error, words in (
        (("abc", [0.0, 0.0]), TypeError, "^solutions must be numeric"),
        (([[np.nan, 0.0]], [0.0, 0.0]), ValueError, "^solutions must be finite"),
        (([[0.0, 0.0]], [0.0]), ValueError, r"^q_current must have shape \(2,\)"),
        (([[0.0, 0.0]], [0.0, 0.0], [1.0]), ValueError, r"^weights must have shape \(2,\)"),
    ):
        with pytest.raises(error, match=words):
            nearest_solution(*args)


def test_nearest_solution_distance_worked_by_hand():
    from robolib.inverse import nearest_solution

    # |1.0 - 0.9| = 0.1 against |-1.0 - 0.9| = 1.9
    assert nearest_solution([[1.0], [-1.0]], [0.9])[1] == 0
    # weights may be 0 or below 1: costs 0.5 |0 - 0| + 0 |3 - 0| = 0 against 0.5 |1 - 0| = 0.5
    assert nearest_solution([[0.0, 3.0], [1.0, 0.0]], [0.0, 0.0], weights=[0.5, 0.0])[1] == 0
    # the revolute joint 1 is still compared modulo 2 pi with joint 2 prismatic: 3 is 2 pi - 6 = 0.28 from -3
    assert nearest_solution([[3.0, 0.0], [-2.0, 0.0]], [-3.0, 0.0], revolute=[True, False])[1] == 0


def test_puma_a_hair_inside_the_shoulder_cylinder_gives_solutions_not_an_error():
    """The wrist centre 1e-12 inside radius d3 (the shoulder singularity): J^T J is singular to working precision
    in the polishing step, which must damp more instead of raising; every solution found reproduces the pose."""
    arm = puma560(limits=False)
    d3 = arm.links[2].d
    T = fk(arm, np.radians([90, -80, 80, -180, 100, -30]))
    T[:2, 3] *= d3 * (1 - 1e-12) / np.hypot(*T[:2, 3])
    solutions = ik_puma560(arm, T, within_limits=False)
    assert len(solutions) >= 1
    for q in solutions:
        assert np.allclose(fk(arm, q), T, rtol=0, atol=1e-9)
