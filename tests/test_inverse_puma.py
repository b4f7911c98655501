"""Tests of ik_puma560 and ik_puma560_batch (Craig eq. 4.64-4.83): the checks of the target, the reach tolerance.

Oracles: forward kinematics of every solution reproducing the target, the documented meaning of ``tol`` and
of ``REACH_TOL``, the error messages naming the bad argument, and the batch path agreeing with the float path.
"""

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest
from arm_strategies import JOINT_LIMITS, on_limit

from robolib.inverse import REACH_TOL, ik_puma560, ik_puma560_batch
from robolib.kinematics import SerialArm, fk
from robolib.models import puma560
from robolib.transforms import wrap_angle

PUMA_FREE = puma560(limits=False)
ARM = puma560()
# A reachable wrist position of the PUMA 560 (the wrist centre of a generic configuration)
P_REACH = fk(PUMA_FREE, np.radians([10.0, -30.0, 20.0, 40.0, 50.0, 60.0]))[:3, 3]


def _signed_permutations(det_sign):
    """The 3 x 3 signed permutation matrices of determinant ``det_sign``: 24 rotations of the cube, or 24 mirrors."""
    out = []
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1.0, -1.0), repeat=3):
            R = np.zeros((3, 3))
            R[range(3), perm] = signs
            if round(np.linalg.det(R)) == det_sign:
                out.append(R)
    return out


def _pose(R, p=P_REACH):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def _reproduces(arm, sols, T, atol=1e-9):
    return all(np.abs(fk(arm, s) - T).max() < atol for s in sols)


@pytest.mark.parametrize("R", _signed_permutations(1))
def test_the_24_axis_aligned_orientations_are_solved(R):
    # Rotations whose entries are exactly 0 and +-1 (the cube's rotations): every solution reproduces the
    # target, the float path and the batch give the same solutions.
    T = _pose(R)
    sols = ik_puma560(PUMA_FREE, T, within_limits=False)
    assert 1 <= len(sols) <= 8 and _reproduces(PUMA_FREE, sols, T)
    q, ok = ik_puma560_batch(PUMA_FREE, T)
    assert ok.all() and _reproduces(PUMA_FREE, q[0], T)


@pytest.mark.parametrize("R", _signed_permutations(-1))
def test_mirror_images_are_not_rigid_transforms(R):
    # det = -1: orthonormal, but a reflection, not a rotation
    with pytest.raises(ValueError, match=r"rotation block of T\b"):
        ik_puma560(PUMA_FREE, _pose(R))


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _rows_orthogonal_not_unit():
    """Matrices with mutually orthogonal rows (det > 0), one of which is not of length 1."""
    out = []
    for i in range(3):
        for length in (2.0, math.sqrt(2.0)):
            D = np.ones(3)
            D[i] = length
            out.append(np.diag(D))
        # a row (1, 1, 1) of length sqrt(3), the other two orthonormal and orthogonal to it
        rows = [np.array([1.0, 1.0, 1.0]), np.array([1.0, -1.0, 0.0]) / math.sqrt(2), np.array([1.0, 1.0, -2.0]) / math.sqrt(6)]
        out.append(np.array([rows[(k - i) % 3] for k in range(3)]))  # cyclic shifts keep det > 0
    return out


def _unit_rows_at_45_degrees():
    """Matrices with rows of length 1 (det > 0), two of them at 45 degrees to each other, the third normal to both."""
    out = []
    for i, j in ((0, 1), (0, 2), (1, 2)):
        for k in range(3):
            a, b = [m for m in range(3) if m != k]
            u, w = np.zeros(3), np.zeros(3)
            u[[a, k]] = 1 / math.sqrt(2)
            w[[a, k]], w[b] = 0.5, 1 / math.sqrt(2)
            R = np.zeros((3, 3))
            R[i], R[j] = u, w
            n = 3 - i - j
            R[n] = _unit(np.cross(u, w))
            if np.linalg.det(R) < 0:
                R[n] = -R[n]
            out.append(R)
    return out


@pytest.mark.parametrize("R", _rows_orthogonal_not_unit() + _unit_rows_at_45_degrees())
def test_a_rotation_block_that_is_not_orthonormal_raises(R):
    assert np.linalg.det(R) > 0
    T = _pose(R)
    with pytest.raises(ValueError, match=r"rotation block of T must be orthonormal"):
        ik_puma560(PUMA_FREE, T)
    with pytest.raises(ValueError, match=r"rotation block of T\[0\] must be orthonormal"):
        ik_puma560_batch(PUMA_FREE, T[None])


@pytest.mark.parametrize("b3, accepted", [(2.4, True), (-0.4, True), (2.6, False), (-0.6, False)])
def test_tol_bounds_the_last_row(b3, accepted):
    # tol = 1.5 is the tolerance on the last row (|T[3, 3] - 1| <= tol); the rotation block must be exact anyway,
    # and an accepted T is solved as the transform with the last row (0, 0, 0, 1).
    T = _pose(np.eye(3))
    T_bad = T.copy()
    T_bad[3, 3] = b3
    if accepted:
        sols = ik_puma560(PUMA_FREE, T_bad, within_limits=False, tol=1.5)
        assert sols and _reproduces(PUMA_FREE, sols, T)
    else:
        with pytest.raises(ValueError, match=r"^T must be homogeneous"):
            ik_puma560(PUMA_FREE, T_bad, tol=1.5)


@pytest.mark.parametrize("shape", [(5, 4), (4, 5), (3, 4), (4,)])
def test_a_target_not_4x4_raises(shape):
    T = np.zeros(shape)
    with pytest.raises(ValueError, match=r"^T must have shape \(4, 4\)"):
        ik_puma560(PUMA_FREE, T)


@pytest.mark.parametrize(
    "kwargs, pattern",
    [
        ({"T": "pose"}, r"^T must be numeric"),
        ({"T": [[object()] * 4] * 4}, r"^T must be numeric"),
        ({"tol": "loose"}, r"^tol must be a real number"),
        ({"tol": [1e-6]}, r"^tol must be a real number"),
        ({"theta4_at_singularity": "zero"}, r"^theta4_at_singularity must be a real number"),
    ],
)
def test_the_error_names_the_argument_that_is_not_a_number(kwargs, pattern):
    args = {"T": _pose(np.eye(3)), **kwargs}
    with pytest.raises(TypeError, match=pattern):
        ik_puma560(PUMA_FREE, **args)


def test_a_non_puma_arm_is_refused_with_its_dh_table_to_six_decimals():
    links = list(PUMA_FREE.links)
    links[4] = replace(links[4], a=0.1234567)  # a4 must be 0
    arm = SerialArm(links)
    with pytest.raises(ValueError, match=r"PUMA 560 structure") as info:
        ik_puma560(arm, _pose(np.eye(3)))
    message = str(info.value)
    assert "DH table [[" in message and "0.123457" in message and "0.1234567" not in message


# A PUMA-like arm with other lengths: a2 + a3 + d3 + d4 = 3, so REACH_TOL is 9e-12 on the squared lengths.
A2, A3, D3, D4 = 1.0, 0.3, 0.5, 1.2
WIDE = SerialArm(
    [replace(link, a=a, d=d) if k in (2, 3) else link for k, (link, a, d) in
     enumerate(zip(PUMA_FREE.links, [0, 0, A2, A3, 0, 0], [0, 0, D3, D4, 0, 0]))]
)
SCALE = (A2 + A3 + D3 + D4) ** 2


def _wrist_inside_the_d3_cylinder(factor):
    """A pose whose px^2 + py^2 - d3^2 (under the square root of eq. 4.64) is -factor * REACH_TOL * SCALE."""
    px = math.sqrt(D3 * D3 - factor * REACH_TOL * SCALE)
    return _pose(np.eye(3), [px, 0.0, 0.8])


def _arm_over_stretched(factor):
    """A pose whose a3^2 + d4^2 - K^2 (under the square root of eq. 4.68) is -factor * REACH_TOL * SCALE."""
    K = math.sqrt(A3 * A3 + D4 * D4 + factor * REACH_TOL * SCALE)
    r2 = 2 * A2 * K + A2 * A2 + A3 * A3 + D3 * D3 + D4 * D4
    px = 0.6
    return _pose(np.eye(3), [px, 0.0, math.sqrt(r2 - px * px)])


@pytest.mark.parametrize("make", [_wrist_inside_the_d3_cylinder, _arm_over_stretched])
@pytest.mark.parametrize("factor, reachable", [(0.5, True), (0.9, True), (1.1, False), (2.0, False)])
def test_reach_tol_is_relative_to_the_squared_sum_of_the_lengths(make, factor, reachable):
    # A square-root argument down to -REACH_TOL (a2 + a3 + d3 + d4)^2 counts as zero: the pose is on the
    # boundary and solved; beyond it the pose is out of reach, [] and not an exception.
    # The float path polishes the d3-cylinder poses at a singular shoulder, where it must not raise.
    T = make(factor)
    q, ok = ik_puma560_batch(WIDE, T)
    if reachable:
        assert ok.all() and _reproduces(WIDE, q[0], T, atol=1e-5)
        sols = ik_puma560(WIDE, T, within_limits=False)
        assert sols and _reproduces(WIDE, sols, T, atol=1e-5)
    else:
        assert ik_puma560(WIDE, T, within_limits=False) == [] and not ok.any()


@pytest.mark.parametrize("joint, side", JOINT_LIMITS)
def test_a_pose_with_a_joint_on_its_limit_keeps_that_solution_within_the_limits(joint, side):
    """The solution comes back a few ulps either side of the limit (joint 1 at -160 deg: 4e-16 rad past it)."""
    q = on_limit(ARM, joint, side)
    T = fk(ARM, q)
    sols = ik_puma560(ARM, T, within_limits=True)
    assert min(np.max(np.abs(wrap_angle(np.asarray(s) - q))) for s in sols) < 1e-12
    cand, ok = ik_puma560_batch(ARM, T[None], within_limits=True)
    assert min(np.max(np.abs(wrap_angle(c - q))) for c in cand[0][ok[0]]) < 1e-12
