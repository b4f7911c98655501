"""Tests of robolib.inverse (Craig Chapter 4): the planar arm, the PUMA 560 closed form, and numeric IK."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robolib import transforms as tf
from robolib.inverse import NumericIK, ik_numeric, ik_planar3, ik_puma560, ik_puma560_batch, is_puma560_like
from robolib.kinematics import Link, SerialArm, fk, link_frames, within_limits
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
    with pytest.warns(DeprecationWarning):
        J, T = geometric_jacobian(arm, q)
    np.testing.assert_array_equal(J, jacobian(arm, q))
    np.testing.assert_array_equal(T, fk(arm, q))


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
