"""Every implementation of the link transform (Craig eq. 3.6) gives the same numbers.

robolib keeps fast twins of eq. 3.6 for speed (see robolib/chain.py): the batch
screw-axes path and the float path of forward kinematics, and the float path of
the Newton-Euler recursion.  Each is checked here against the public
``link_transform`` multiplied along the chain, on random arms.
"""

import numpy as np
from arm_strategies import angle, dh_links
from hypothesis import given, settings
from hypothesis import strategies as st

from robolib.chain import cross, link_rotations_origins, link_transforms, outward_velocities, rotate, rotate_transposed
from robolib.dynamics import _data, _link_terms
from robolib.kinematics import SerialArm, fk, link_frames, link_transform
from robolib.transforms import rotz, transform
from robolib.velocity import propagate_velocities


def chain_product(arm, q):
    """^0_i T for every i, by the definition: the product of eq. 3.6 along the chain."""
    T, out = np.eye(4), []
    for link, qi in zip(arm.links, q):
        theta = link.theta + qi if link.is_revolute else link.theta
        d = link.d if link.is_revolute else link.d + qi
        T = T @ link_transform(link.alpha, link.a, d, theta)
        out.append(T)
    return np.array(out)


arms = dh_links(5).map(SerialArm)


@settings(max_examples=40, deadline=None)
@given(arms, st.lists(angle, min_size=5, max_size=5), st.lists(angle, min_size=5, max_size=5))
def test_forward_kinematics_paths_agree_with_the_product_of_link_transforms(arm, q, q_other):
    q = np.array(q[: arm.n])
    Q = np.array([q, np.array(q_other[: arm.n])])
    expected = chain_product(arm, q)
    np.testing.assert_allclose(link_frames(arm, q), expected, rtol=0, atol=1e-12)  # float path
    np.testing.assert_allclose(link_frames(arm, Q)[0], expected, rtol=0, atol=1e-12)  # batch screw-axes path
    np.testing.assert_allclose(fk(arm, Q)[1], chain_product(arm, Q[1])[-1], rtol=0, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(arms, st.lists(angle, min_size=5, max_size=5))
def test_rotation_origin_blocks_and_the_float_twin_agree_with_link_transform(arm, q):
    q = np.array(q[: arm.n])
    blocks = link_rotations_origins(arm, q[None, :])
    rot, pos = _link_terms(_data(arm), q.tolist())
    for i, link in enumerate(arm.links):
        theta = link.theta + q[i] if link.is_revolute else link.theta
        d = link.d if link.is_revolute else link.d + q[i]
        T = link_transform(link.alpha, link.a, d, theta)
        R, P = blocks[i]
        np.testing.assert_allclose(R[0], T[:3, :3], rtol=0, atol=1e-15)
        np.testing.assert_allclose(P[0], T[:3, 3], rtol=0, atol=1e-15)
        ct, st_, ca, sa = rot[i]
        R_float = np.array([[ct, -st_, 0.0], [st_ * ca, ct * ca, -sa], [st_ * sa, ct * sa, ca]])
        np.testing.assert_allclose(R_float, T[:3, :3], rtol=0, atol=1e-15)
        np.testing.assert_allclose(pos[i], T[:3, 3], rtol=0, atol=1e-15)


@settings(max_examples=30, deadline=None)
@given(arms, st.lists(angle, min_size=5, max_size=5), st.lists(st.floats(-2, 2), min_size=5, max_size=5))
def test_outward_velocities_agree_with_a_finite_difference_of_the_frames(arm, q, qd):
    """omega_i and v_i in frame i, against differentiating ^0_i T numerically along q + t qd."""
    q, qd = np.array(q[: arm.n]), np.array(qd[: arm.n])
    w, v, _ = outward_velocities(arm, q[None], qd[None])
    h = 1e-6
    Tp, Tm, T0 = chain_product(arm, q + h * qd), chain_product(arm, q - h * qd), chain_product(arm, q)
    for i in range(arm.n):
        R = T0[i, :3, :3]
        Rdot = (Tp[i, :3, :3] - Tm[i, :3, :3]) / (2 * h)
        W = R.T @ Rdot  # skew(^i omega_i)
        np.testing.assert_allclose(w[0, i], [W[2, 1], W[0, 2], W[1, 0]], rtol=0, atol=1e-6)
        np.testing.assert_allclose(v[0, i], R.T @ (Tp[i, :3, 3] - Tm[i, :3, 3]) / (2 * h), rtol=0, atol=1e-6)
    lv = propagate_velocities(arm, q, qd)
    np.testing.assert_allclose(lv.omega, w[0], rtol=0, atol=1e-15)


def test_batch_vector_helpers_against_numpy():
    rng = np.random.default_rng(1)
    a, b = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    R = np.array([transform(rotz(t), [0, 0, 0])[:3, :3] for t in rng.uniform(-3, 3, 4)])
    np.testing.assert_allclose(cross(a, b), np.cross(a, b), rtol=0, atol=1e-15)
    np.testing.assert_allclose(rotate(R, a), np.array([Ri @ ai for Ri, ai in zip(R, a)]), rtol=0, atol=1e-15)
    np.testing.assert_allclose(rotate_transposed(R, a), np.array([Ri.T @ ai for Ri, ai in zip(R, a)]), rtol=0, atol=1e-15)


def test_link_transforms_return_no_negative_zeros():
    """The documented promise: -sin(0) d and the like come back as 0.0, not -0.0, so printed matrices show none."""
    T = link_transforms(np.pi / 2, 0.0, np.array([0.5, 0.3]), np.array([0.0, -0.0]))
    zeros = T == 0.0
    assert zeros.any() and not np.signbit(T[zeros]).any(), T
