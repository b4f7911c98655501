"""Inverse kinematics (Craig, Chapter 4): closed form for the planar arm and the PUMA 560, and a numeric solver.

* :func:`ik_planar3`: the three-link planar arm, by the algebraic route
  (Craig eq. 4.14-4.28) or the geometric one (law of cosines); every solution.
* :func:`ik_puma560`: all (up to eight) solutions of the PUMA 560 in the
  order of Craig eq. 4.64-4.83, wrist flip included; :func:`ik_puma560_batch`
  is the same computation vectorised over many poses (one set of equations,
  run on numpy arrays there and on Python floats for one pose).
* :func:`ik_numeric`: damped least squares on any :class:`~robolib.kinematics.SerialArm`.

An unreachable target gives an empty list (or a result with
``converged=False``), never an exception.  A target that is not a
homogeneous transform with an orthonormal rotation block raises ``ValueError``.

Angles are in rad, lengths in m.  The arms are :class:`~robolib.kinematics.SerialArm`
objects in Craig's modified (proximal) DH convention, so the joint angles are
Craig's; a PUMA 560 solver written for standard DH (Corke's ``p560``, say)
gives angles measured from other zeros.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
from numpy.typing import ArrayLike

from ._validate import ROTATION_TOL, as_float_array, as_scalar, as_transform, as_vector, check_arm, check_finite
from .kinematics import SerialArm, fk, limit_values, wrap_to_limits, wrap_to_limits_values
from .transforms import inverse_transform, to_angle_axis, wrap_angle
from .velocity import jacobian

__all__ = [
    "ik_planar3",
    "ik_puma560",
    "ik_puma560_batch",
    "ik_numeric",
    "NumericIK",
    "is_puma560_like",
    "pose_error",
    "nearest_solution",
]

#: Relative tolerance at or under which a negative argument of a square root
#: in the closed forms counts as zero (a target on the boundary of the
#: workspace): -REACH_TOL * scale itself is still in reach, anything below it not.
#: Why 1e-12: the arguments are differences of squared lengths, so a target
#: computed by fk from a configuration on the boundary (an arm stretched out)
#: gives about -1e-16 times the squared reach from rounding alone, and must
#: count as reachable; 1e-12 is well above that noise, and a target that
#: little outside (picometres, for an arm about 1 m long) is on the boundary
#: for any physical purpose.  It is relative to the squared sum of
#: the PUMA's lengths, and (times 4) an absolute bound on |c2| - 1 for the
#: planar arm, where c2 is already dimensionless.
REACH_TOL = 1e-12

#: Below this |sin(theta5)| the PUMA wrist is singular: axes 4 and 6 line up.
#: Why 1e-12: theta4 comes from Atan2(s4 s5, c4 s5) (Craig eq. 4.76), whose two
#: arguments are sums of rotation-matrix entries with rounding errors of about
#: 1e-16.  Below 1e-12 their angle is rounding noise, so theta4 is set instead;
#: above it the computed theta4 and theta6 still reproduce the pose, since
#: theta6 is solved from the theta4 actually used.
WRIST_SINGULAR_TOL = 1e-12


# --- the three-link planar arm -------------------------------------------------------------


def ik_planar3(x: float, y: float, phi: float, L1: float, L2: float, method: str = "algebraic") -> list[np.ndarray]:
    """Every (theta1, theta2, theta3) that puts the planar arm's frame {3} at (x, y, phi).

    The goal is ^B_W T of Craig eq. 4.7: frame {3} (the wrist, before the
    tool) at position (x, y) with orientation ``phi`` about z.  Returns a
    list of arrays (radians, each angle in (-pi, pi]): two solutions (elbow
    with sin(theta2) > 0 first, then < 0), one on the boundary of the
    workspace (theta2 = 0 or pi), none when (x, y) is out of reach.

    ``method="algebraic"`` follows Craig eq. 4.14-4.28:
    c2 = (x^2 + y^2 - L1^2 - L2^2) / (2 L1 L2), s2 = +-sqrt(1 - c2^2),
    theta2 = Atan2(s2, c2); k1 = L1 + L2 c2, k2 = L2 s2,
    theta1 = Atan2(y, x) - Atan2(k2, k1); theta3 = phi - theta1 - theta2.

    ``method="geometric"`` reads the same triangle (sides L1, L2 and
    r = sqrt(x^2 + y^2)) with the law of cosines: theta2 = +-(pi - angle at
    the elbow), theta1 = beta -+ psi with beta = Atan2(y, x) and psi the
    angle at the shoulder, cos psi = (r^2 + L1^2 - L2^2) / (2 L1 r).

    At x = y = 0 with L1 = L2 the shoulder angle is not determined (every
    theta1 works); the solution returned has theta1 = 0.

    Parameters
    ----------
    x, y : float
        Position of the origin of frame {3} in the base frame, m.
    phi : float
        Orientation of frame {3} about z_0, rad (theta1 + theta2 + theta3).
    L1, L2 : float
        Link lengths, m, both > 0 (the a_1 and a_2 of the DH table).
    method : {"algebraic", "geometric"}, optional
        Craig's algebraic solution (eq. 4.14-4.28) or the law of cosines.
        Both give the same solutions in the same order, except where theta1
        is nearly free (L1 = L2 and the target at the origin to within
        rounding, 1e-14 m say), where each may pick a different valid theta1.  Near the
        stretched-out arm the algebraic route keeps full precision; the law of
        cosines' arccos of a number near -1 loses digits (at theta2 = 1e-5
        rad, wrist errors near 1e-11 m where the algebraic route has 1e-16).

    Returns
    -------
    list of numpy.ndarray, each shape (3,)
        (theta1, theta2, theta3), rad, each in (-pi, pi]: two solutions, one on
        the workspace boundary, or none when (x, y) is out of reach.

    Raises
    ------
    TypeError
        If ``x``, ``y``, ``phi``, ``L1`` or ``L2`` is not a real number.
    ValueError
        If ``L1`` or ``L2`` is not > 0, ``method`` is unknown, or a value is
        not finite.

    Examples
    --------
    Two solutions, elbow with sin(theta2) > 0 first:

    >>> [np.degrees(q).round(6) + 0 for q in ik_planar3(0.1, 0.1, np.radians(90), 0.1, 0.1)]
    [array([ 0., 90.,  0.]), array([ 90., -90.,  90.])]

    The geometric route gives the same; a target at full reach L1 + L2 has one
    solution, one beyond it none:

    >>> geo = ik_planar3(0.1, 0.1, np.radians(90), 0.1, 0.1, method="geometric")
    >>> [np.degrees(q).round(6).tolist() for q in geo]
    [[0.0, 90.0, 0.0], [90.0, -90.0, 90.0]]
    >>> [q.tolist() for q in ik_planar3(0.2, 0.0, 0.0, 0.1, 0.1)], ik_planar3(0.3, 0.0, 0.0, 0.1, 0.1)
    ([[0.0, 0.0, 0.0]], [])
    """
    x, y, phi = as_scalar(x, "x"), as_scalar(y, "y"), as_scalar(phi, "phi")
    L1, L2 = as_scalar(L1, "L1"), as_scalar(L2, "L2")
    if L1 <= 0 or L2 <= 0:
        raise ValueError(f"L1 and L2 must be > 0, got L1 = {L1}, L2 = {L2}")
    if method not in ("algebraic", "geometric"):
        raise ValueError(f"method must be 'algebraic' or 'geometric', got {method!r}")
    r2 = x * x + y * y
    c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2)  # eq. 4.14
    if abs(c2) > 1 + REACH_TOL * 4:
        return []
    c2 = min(1.0, max(-1.0, c2))
    boundary = abs(abs(c2) - 1.0) <= REACH_TOL * 4
    signs = (1.0,) if boundary else (1.0, -1.0)
    solutions = []
    for sign in signs:
        if method == "algebraic":
            s2 = sign * math.sqrt(max(0.0, 1.0 - c2 * c2))  # eq. 4.15
            th2 = math.atan2(s2, c2)  # eq. 4.16
            k1, k2 = L1 + L2 * c2, L2 * s2  # eq. 4.19
            if abs(k1) < 1e-15 and abs(k2) < 1e-15:
                th1 = 0.0  # x = y = 0 with L1 = L2: theta1 is free
            else:
                th1 = math.atan2(y, x) - math.atan2(k2, k1)  # eq. 4.27
        else:
            r = math.sqrt(r2)
            cos_elbow = (L1 * L1 + L2 * L2 - r2) / (2 * L1 * L2)  # law of cosines
            th2 = sign * (math.pi - math.acos(min(1.0, max(-1.0, cos_elbow))))
            if r < 1e-15:
                th1 = 0.0
            else:
                beta = math.atan2(y, x)
                cos_psi = (r2 + L1 * L1 - L2 * L2) / (2 * L1 * r)
                psi = math.acos(min(1.0, max(-1.0, cos_psi)))
                th1 = beta - sign * psi
        th3 = phi - th1 - th2  # eq. 4.28
        solutions.append(wrap_angle(np.array([th1, th2, th3]), check=False))
    return solutions


# --- the PUMA 560 --------------------------------------------------------------------------

_PUMA_ALPHA = np.array([0.0, -np.pi / 2, 0.0, -np.pi / 2, np.pi / 2, -np.pi / 2])


def is_puma560_like(arm: SerialArm) -> bool:
    """True when ``arm`` has the structure of Craig's Fig. 3.21, for which :func:`ik_puma560` holds.

    Six revolute joints with zero offsets, twists (0, -90, 0, -90, 90, -90)
    degrees, a0 = a1 = a4 = a5 = 0 and d1 = d2 = d5 = d6 = 0; a2 > 0, a3, d3
    and d4 free.

    Parameters
    ----------
    arm : SerialArm
        The arm to test; anything else gives False.

    Returns
    -------
    bool
        Whether the DH table matches, within 1e-12 (rad and m).  A tool
        transform is allowed.

    Examples
    --------
    >>> from robolib.models import planar_2link, puma560
    >>> is_puma560_like(puma560(d3=0.0)), is_puma560_like(planar_2link(1.0, 1.0)), is_puma560_like("PUMA")
    (True, False, False)
    """
    if not isinstance(arm, SerialArm) or arm.n != 6 or arm.joint_types != "RRRRRR":
        return False
    table = arm.dh_table()
    alpha, a, d, theta = table.T
    return bool(
        np.allclose(alpha, _PUMA_ALPHA, atol=1e-12, rtol=0)
        and np.allclose(a[[0, 1, 4, 5]], 0.0, atol=1e-12, rtol=0)
        and np.allclose(d[[0, 1, 4, 5]], 0.0, atol=1e-12, rtol=0)
        and np.allclose(theta, 0.0, atol=1e-12, rtol=0)
        and a[2] > 0
    )


def _puma_params(arm):
    check_arm(arm)
    return arm.memo("puma_params", lambda: _puma_params_of(arm))


def _puma_params_of(arm):
    if not is_puma560_like(arm):
        raise ValueError(
            f"arm must have the PUMA 560 structure of Fig. 3.21 (twists 0, -90, 0, -90, 90, -90 deg; "
            f"only a2, a3, d3, d4 non-zero), got {arm!r} with DH table {np.round(arm.dh_table(), 6).tolist()}"
        )
    table = arm.dh_table()
    return float(table[2, 1]), float(table[3, 1]), float(table[2, 2]), float(table[3, 2])  # a2, a3, d3, d4


# The closed form is written once, on plain arithmetic and the functions of an ``ops`` namespace:
# _PUMA_NUMPY runs it on arrays of poses (ik_puma560_batch), _PUMA_MATH on the Python floats of one pose
# (ik_puma560), where numpy's per-call cost would dominate.  tests/test_inverse.py checks that the two
# agree on random arms and poses (bit for bit given the same atan2); bench/bench_kinematics.py times both.
_PUMA_NUMPY = SimpleNamespace(
    sqrt=np.sqrt, atan2=np.arctan2, cos=np.cos, sin=np.sin, hypot=np.hypot, maximum=np.maximum, where=np.where
)
_PUMA_MATH = SimpleNamespace(
    sqrt=math.sqrt,
    atan2=math.atan2,
    cos=math.cos,
    sin=math.sin,
    hypot=math.hypot,
    maximum=max,
    where=lambda condition, x, y: x if condition else y,
)


def _puma_arm_pairs(px, py, pz, a2, a3, d3, d4, ops):
    """theta1 (Craig eq. 4.64) and theta3 (eq. 4.67-4.68), two values each, and whether the pose is in reach.

    ``px, py, pz`` are floats (``ops = _PUMA_MATH``) or arrays (``_PUMA_NUMPY``).
    Returns ``((theta1, theta1'), (theta3, theta3'), reach)``; ``reach`` is False
    where the argument of a square root is below -:data:`REACH_TOL` times the
    squared sum of the lengths (exactly that much below is still in reach).
    """
    scale = (abs(a2) + abs(a3) + abs(d3) + abs(d4)) ** 2
    # eq. 4.64: theta1, two values
    rho2 = px * px + py * py - d3 * d3
    rho = ops.sqrt(ops.maximum(rho2, 0.0))
    base = ops.atan2(py, px)
    th1 = (base - ops.atan2(d3, rho), base - ops.atan2(d3, -rho))
    # eq. 4.67-4.68: theta3, two values
    K = (px * px + py * py + pz * pz - a2 * a2 - a3 * a3 - d3 * d3 - d4 * d4) / (2 * a2)
    sigma = a3 * a3 + d4 * d4 - K * K
    root = ops.sqrt(ops.maximum(sigma, 0.0))
    phi = ops.atan2(a3, d4)
    th3 = (phi - ops.atan2(K, root), phi - ops.atan2(K, -root))
    reach = (rho2 >= -REACH_TOL * scale) & (sigma >= -REACH_TOL * scale)
    return th1, th3, reach


def _puma_wrist(th1, th3, px, py, pz, r11, r21, r31, r13, r23, r33, a2, a3, d4, theta4_singular, ops):
    """theta2 (Craig eq. 4.73-4.74), theta4 (4.76), theta5 (4.79-4.80), theta6 (4.82) of one arm solution.

    ``th1, th3`` are one value of each from :func:`_puma_arm_pairs`; the ``r``
    are entries of ^0_6 R.  Floats with ``_PUMA_MATH``, arrays that broadcast
    with ``_PUMA_NUMPY``.  Returns ``(theta2, theta4, theta5, theta6)``.
    """
    c1, s1 = ops.cos(th1), ops.sin(th1)
    c3, s3 = ops.cos(th3), ops.sin(th3)
    u = c1 * px + s1 * py
    # eq. 4.73 (with the + sign in the cosine argument; see the errata) and 4.74
    th23 = ops.atan2((-a3 - a2 * c3) * pz - u * (d4 - a2 * s3), (a2 * s3 - d4) * pz + (a3 + a2 * c3) * u)
    th2 = th23 - th3
    c23, s23 = ops.cos(th23), ops.sin(th23)
    # eq. 4.76: theta4 from s4 s5 and c4 s5; free when s5 = 0
    num4 = -r13 * s1 + r23 * c1
    den4 = -r13 * c1 * c23 - r23 * s1 * c23 + r33 * s23
    th4 = ops.where(ops.hypot(num4, den4) < WRIST_SINGULAR_TOL, theta4_singular, ops.atan2(num4, den4))
    c4, s4 = ops.cos(th4), ops.sin(th4)
    # eq. 4.79-4.80; each product that recurs is computed once (the same operations in the same order)
    c1c23, s1c23, c1s23, s1s23, s23c4 = c1 * c23, s1 * c23, c1 * s23, s1 * s23, s23 * c4
    x4, y4 = c1c23 * c4 + s1 * s4, s1c23 * c4 - c1 * s4
    s5 = -(r13 * x4 + r23 * y4 - r33 * s23c4)
    c5 = r13 * -c1s23 + r23 * -s1s23 + r33 * -c23
    th5 = ops.atan2(s5, c5)
    # eq. 4.82
    s6 = -r11 * (c1c23 * s4 - s1 * c4) - r21 * (s1c23 * s4 + c1 * c4) + r31 * (s23 * s4)
    c6 = r11 * (x4 * c5 - c1s23 * s5) + r21 * (y4 * c5 - s1s23 * s5) - r31 * (s23c4 * c5 + c23 * s5)
    th6 = ops.atan2(s6, c6)
    return th2, th4, th5, th6


def _puma_flip(th4, th5, th6):
    """The other wrist solution (Craig eq. 4.83): theta4 + 180 deg, -theta5, theta6 + 180 deg."""
    return th4 + np.pi, -th5, th6 + np.pi


def _puma_closed_form(R, p, a2, a3, d3, d4, theta4_singular):
    """Craig eq. 4.64-4.83 vectorised over m poses: R (m, 3, 3), p (m, 3).

    Returns ``q`` of shape (m, 8, 6), angles in (-pi, pi], and ``reach`` (m, 8),
    False where the square root of eq. 4.64 or 4.68 has a negative argument.
    Solution k uses the shoulder sign of bit 2, the elbow sign of bit 1 and
    the wrist flip (eq. 4.83) of bit 0: k = 4 * shoulder + 2 * elbow + flip.
    The equations are :func:`_puma_arm_pairs`, :func:`_puma_wrist` and
    :func:`_puma_flip`, which :func:`_puma_candidates` runs on floats.
    """
    m = p.shape[0]
    px, py, pz = p[:, 0], p[:, 1], p[:, 2]
    (th1a, th1b), (th3a, th3b), reach = _puma_arm_pairs(px, py, pz, a2, a3, d3, d4, _PUMA_NUMPY)
    # The four arm solutions: (shoulder, elbow) = (0,0), (0,1), (1,0), (1,1).
    th1 = np.stack([th1a, th1a, th1b, th1b], axis=1)  # (m, 4)
    th3 = np.stack([th3a, th3b, th3a, th3b], axis=1)
    col = [R[:, i, j][:, None] for i, j in ((0, 0), (1, 0), (2, 0), (0, 2), (1, 2), (2, 2))]
    th2, th4, th5, th6 = _puma_wrist(
        th1, th3, px[:, None], py[:, None], pz[:, None], *col, a2, a3, d4, theta4_singular, _PUMA_NUMPY
    )
    q = np.empty((m, 4, 2, 6))
    q[:, :, 0] = wrap_angle(np.stack([th1, th2, th3, th4, th5, th6], axis=2), check=False)
    q[:, :, 1, :3] = q[:, :, 0, :3]
    q[:, :, 1, 3:] = wrap_angle(np.stack(_puma_flip(th4, th5, th6), axis=2), check=False)
    return q.reshape(m, 8, 6), np.repeat(reach[:, None], 8, axis=1)


def _puma_candidates(t, a2, a3, d3, d4, theta4_singular):
    """:func:`_puma_closed_form` for one pose on Python floats: the eight candidates, or ``[]`` out of reach.

    ``t`` is ^0_6 T as 12 floats, row by row without the last row.  Returns
    eight lists of six floats, wrapped by :func:`~robolib.transforms.wrap_angle` as the batch's are,
    in the batch's order k = 4 * shoulder + 2 * elbow + flip.  The same
    equations, run with ``_PUMA_MATH`` (``tests/test_inverse.py`` checks the
    two paths agree, bit for bit with the same atan2), in about a tenth of the
    batch path's time for one pose (``bench/bench_kinematics.py``).
    """
    r11, _, r13, px, r21, _, r23, py, r31, _, r33, pz = t
    th1s, th3s, reach = _puma_arm_pairs(px, py, pz, a2, a3, d3, d4, _PUMA_MATH)
    if not reach:
        return []
    out = []
    w3s = [wrap_angle(th3, check=False) for th3 in th3s]
    for th1 in th1s:
        w1 = wrap_angle(th1, check=False)
        for th3, w3 in zip(th3s, w3s):
            th2, th4, th5, th6 = _puma_wrist(
                th1, th3, px, py, pz, r11, r21, r31, r13, r23, r33, a2, a3, d4, theta4_singular, _PUMA_MATH
            )
            f4, f5, f6 = _puma_flip(th4, th5, th6)
            arm = [w1, wrap_angle(th2, check=False), w3]
            out.append(arm + [wrap_angle(x, check=False) for x in (th4, th5, th6)])
            out.append(arm + [wrap_angle(x, check=False) for x in (f4, f5, f6)])
    return out


def _check_target(T, tol, name="tol", batch=False):
    """A validated copy of ``T`` (or of a stack (m, 4, 4)) whose rotation blocks are made exactly orthonormal.

    A ``T`` accepted within a loose ``tol`` (say, typed with four decimals)
    is not quite a rotation, and no joint vector reproduces it; its rotation
    block is replaced by the nearest rotation matrix (in the Frobenius norm,
    from the singular value decomposition R = U S V^T, as U V^T).
    """
    tol = as_scalar(tol, name)
    T = as_transform(T, "T", tol=tol, batch=batch).copy()
    stack = T.reshape(-1, 4, 4)
    R = stack[:, :3, :3]
    off = np.max(np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)), axis=(1, 2)) > 1e-14
    if np.any(off):
        U, _, Vt = np.linalg.svd(R[off])
        stack[off, :3, :3] = U @ Vt
    stack[:, 3] = (0.0, 0.0, 0.0, 1.0)
    return T


def _dedupe(q, tol=1e-9):
    """The rows of ``q`` (k, n) that differ (modulo 2 pi) from every earlier row by more than ``tol``."""
    diff = np.max(np.abs(wrap_angle(q[:, None, :] - q[None, :, :], check=False)), axis=2)
    same_as_earlier = np.any(np.tril(diff < tol, k=-1), axis=1)
    return q[~same_as_earlier]


# --- the single-pose path on Python floats ------------------------------------------------------
#
# One pose through numpy cost 0.5-1 ms, nearly all of it per-call overhead on arrays of six or eight
# numbers; on floats the same steps take about a tenth of that (bench/bench_kinematics.py).  Each helper
# below names the array function it stands for, and tests/test_inverse.py checks the two equal.

#: How far max |R R^T - I| computed on floats may lie from numpy's (a sum of three products of
#: entries of size <= 1 differs by a few units of 1e-16 between summation orders); the float check
#: of a target accepts only when it is this far inside both bounds, and leaves the rest to numpy.
_ORTHO_MARGIN = 4e-15


def _target_values(T, tol):
    """``_check_target(T, tol)`` for one pose, as its 16 floats row by row.

    The checks of :func:`robolib._validate.as_transform`, made on floats when
    they clearly pass: a finite 4 x 4 whose last row is (0, 0, 0, 1) within
    ``tol`` and whose rotation block has max |R R^T - I| below both ``tol``
    and :func:`_check_target`'s 1e-14 (so that nothing is to be made
    orthonormal) by :data:`_ORTHO_MARGIN`, with det > 0.  Anything else goes
    to :func:`_check_target`, so every error and its message is the helpers'.
    It belongs here rather than in ``robolib/_validate.py`` because the
    1e-14 bound is :func:`_check_target`'s, not a general one;
    ``tests/test_inverse.py`` checks the two agree.
    """
    tol_value = as_scalar(tol, "tol")
    arr = as_float_array(T, "T")
    if arr.shape == (4, 4):
        v = arr.ravel().tolist()
        r11, r12, r13, _, r21, r22, r23, _, r31, r32, r33, _, b0, b1, b2, b3 = v
        if all(map(math.isfinite, v)) and max(abs(b0), abs(b1), abs(b2), abs(b3 - 1.0)) <= tol_value:
            ortho = max(
                abs(r11 * r11 + r12 * r12 + r13 * r13 - 1.0),
                abs(r21 * r21 + r22 * r22 + r23 * r23 - 1.0),
                abs(r31 * r31 + r32 * r32 + r33 * r33 - 1.0),
                abs(r11 * r21 + r12 * r22 + r13 * r23),
                abs(r11 * r31 + r12 * r32 + r13 * r33),
                abs(r21 * r31 + r22 * r32 + r23 * r33),
            )
            det = r11 * (r22 * r33 - r23 * r32) - r12 * (r21 * r33 - r23 * r31) + r13 * (r21 * r32 - r22 * r31)
            if ortho + _ORTHO_MARGIN <= min(tol_value, 1e-14) and det > 0:
                v[12:] = (0.0, 0.0, 0.0, 1.0)
                return v
    return _check_target(T, tol).ravel().tolist()


class _PumaFloats:
    """What the float path needs of one PUMA-like arm, as Python floats.

    The DH lengths of :func:`_puma_params`; the tool ^6_T T as 12 floats
    (its top three rows) and its inverse (:func:`robolib.transforms.inverse_transform`),
    or None twice; the joint limits as :func:`robolib.kinematics.limit_values` gives them.
    """

    __slots__ = ("links", "tool", "a2", "a3", "d3", "d4", "tool_values", "tool_inverse", "limits")

    def __init__(self, arm):
        self.links, self.tool = arm.links, arm.tool
        self.a2, self.a3, self.d3, self.d4 = _puma_params_of(arm)
        if arm.tool is None:
            self.tool_values = self.tool_inverse = None
        else:
            self.tool_values = arm.tool[:3].ravel().tolist()
            self.tool_inverse = inverse_transform(arm.tool)
        self.limits = limit_values(arm)


def _puma_floats(arm):
    """The :class:`_PumaFloats` of ``arm``, kept in ``arm.memo`` (checks ``arm`` as :func:`_puma_params` does)."""
    check_arm(arm)
    c = arm.memo("puma_floats", lambda: _PumaFloats(arm))
    return c if c.links is arm.links and c.tool is arm.tool else _PumaFloats(arm)


def _residuals(sols, t, c):
    """:func:`_pose_errors` of ``fk(arm, q)`` against the target, for the float path's candidates.

    ``sols`` are the candidates of :func:`_puma_candidates`, ``t`` is ^0_6 T of
    the target as 12 floats and ``c`` the arm's :class:`_PumaFloats`.  The
    same number, max(|p - p_target|, |R - R_target|_F), computed in frame {3}:
    with M = ^0_3 R^T R_target and E = ^3_6 R - M, |R - R_target|_F = |E|_F,
    and with a tool (at p_T in {6}) the position error is |^0_3 R^T dp_6 + E p_T|.
    ^0_3 R, ^3_6 R and the wrist position are Craig eq. 3.13-3.14 written out.
    The two wrists of an arm solution (2k, 2k + 1) give the same ^3_6 R
    (eq. 4.83 changes the signs of c4, s4, s5, c6 and s6 only) and the same
    position, so each pair is checked once, with the first's angles, and its
    error returned for both.
    """
    a2, a3, d3, d4 = c.a2, c.a3, c.d3, c.d4
    t11, t12, t13, tx, t21, t22, t23, ty, t31, t32, t33, tz = t
    cos, sin, sqrt = math.cos, math.sin, math.sqrt
    errors = []
    for th1, th2, th3, th4, th5, th6 in sols[::2]:
        c1, s1, c2, s2 = cos(th1), sin(th1), cos(th2), sin(th2)
        c23, s23 = cos(th2 + th3), sin(th2 + th3)
        radial = a2 * c2 + a3 * c23 - d4 * s23  # the wrist's distance along x_1
        dx, dy, dz = c1 * radial - d3 * s1 - tx, s1 * radial + d3 * c1 - ty, -a3 * s23 - a2 * s2 - d4 * c23 - tz
        v1, v2, v3 = c1 * t11 + s1 * t21, c1 * t12 + s1 * t22, c1 * t13 + s1 * t23
        c4, s4, c5, s5, c6, s6 = cos(th4), sin(th4), cos(th5), sin(th5), cos(th6), sin(th6)
        c4c5, s4c5 = c4 * c5, s4 * c5
        e11 = c4c5 * c6 - s4 * s6 - (c23 * v1 - s23 * t31)
        e12 = -c4c5 * s6 - s4 * c6 - (c23 * v2 - s23 * t32)
        e13 = -c4 * s5 - (c23 * v3 - s23 * t33)
        e21 = s5 * c6 + s23 * v1 + c23 * t31
        e22 = -s5 * s6 + s23 * v2 + c23 * t32
        e23 = c5 + s23 * v3 + c23 * t33
        e31 = -s4c5 * c6 - c4 * s6 - (c1 * t21 - s1 * t11)
        e32 = s4c5 * s6 - c4 * c6 - (c1 * t22 - s1 * t12)
        e33 = s4 * s5 - (c1 * t23 - s1 * t13)
        rotation = e11 * e11 + e12 * e12 + e13 * e13 + e21 * e21 + e22 * e22 + e23 * e23
        rotation = sqrt(rotation + e31 * e31 + e32 * e32 + e33 * e33)
        if c.tool_values is None:
            position = sqrt(dx * dx + dy * dy + dz * dz)
        else:
            px, py, pz = c.tool_values[3::4]
            u = c1 * dx + s1 * dy
            f1 = c23 * u - s23 * dz + e11 * px + e12 * py + e13 * pz
            f2 = -s23 * u - c23 * dz + e21 * px + e22 * py + e23 * pz
            f3 = c1 * dy - s1 * dx + e31 * px + e32 * py + e33 * pz
            position = sqrt(f1 * f1 + f2 * f2 + f3 * f3)
        errors += [max(position, rotation)] * 2
    return errors


def _distinct_candidates(sols, tol=1e-9):
    """True when :func:`_dedupe` would keep all eight candidates of :func:`_puma_candidates` as they come.

    The candidates share their angles exactly: theta1 within a shoulder
    (0-3, 4-7), theta3 between the shoulders (k and k + 4), theta1..theta3
    within a wrist pair.  So two in different shoulders differ by theta1's
    two values, two in one shoulder with different elbows by theta3's, and the
    two of a wrist pair by pi in theta4: when theta1's and theta3's two values
    differ by ``tol`` (as :func:`_dedupe` measures, later minus earlier), none
    repeats another.
    """
    shoulder = wrap_angle(sols[4][0] - sols[0][0], check=False)
    elbow = wrap_angle(sols[2][2] - sols[0][2], check=False)
    return abs(shoulder) >= tol and abs(elbow) >= tol


def _float_candidates(arm, T, tol, theta4_at_singularity):
    """The float path's first steps, each input validated once: ``(c, t, t06, candidates)``.

    ``c`` is the arm's :class:`_PumaFloats`, ``t`` the validated target
    (16 floats), ``t06`` ^0_6 T (12 floats) and ``candidates`` the eight of
    :func:`_puma_candidates`, or ``[]`` out of reach.
    """
    c = _puma_floats(arm)
    t = _target_values(T, tol)
    theta4_at_singularity = as_scalar(theta4_at_singularity, "theta4_at_singularity")
    # ^0_6 T = ^0_T T (^6_T T)^-1 by the batch's matrix product (BLAS rounds differently from floats)
    t06 = t[:12] if c.tool_inverse is None else (np.reshape(t, (4, 4)) @ c.tool_inverse)[:3].ravel().tolist()
    return c, t, t06, _puma_candidates(t06, c.a2, c.a3, c.d3, c.d4, theta4_at_singularity)


def ik_puma560(
    arm: SerialArm,
    T: ArrayLike,
    within_limits: bool = True,
    tol: float = ROTATION_TOL,
    theta4_at_singularity: float = 0.0,
) -> list[np.ndarray]:
    """Every joint solution of the PUMA 560 for the pose ``T`` (Craig eq. 4.64-4.83), up to eight.

    ``T`` is ^0_6 T, or ^0_T T when ``arm`` has a tool (the tool is taken off
    first).  The order of computation is the notes': theta1 (4.64, two
    values), theta3 (4.67-4.68, two values), theta2 from theta23 (4.73-4.74),
    theta4 (4.76), theta5 (4.79-4.80), theta6 (4.82), and for each of the
    four arm solutions the flipped wrist (4.83): theta4 + 180 deg, -theta5,
    theta6 + 180 deg.

    Returns a list of arrays of shape (6,), radians.  Every one reproduces
    ``T`` (to about 1e-12 m and rad away from the workspace boundary; near
    it a few Gauss-Newton steps restore 1e-12).  With ``within_limits=True``
    each angle is shifted by 2 pi where that brings it within the joint
    limits, and solutions that cannot be brought within them are dropped;
    with ``within_limits=False`` angles are in (-pi, pi].  An unreachable
    pose gives ``[]``; duplicate solutions (on the workspace boundary) are
    returned once.

    At the wrist singularity sin(theta5) = 0, axes 4 and 6 line up, and only
    theta4 + theta6 (theta5 = 0) or theta4 - theta6 (theta5 = 180 deg) is
    determined: theta4 is then set to ``theta4_at_singularity`` (Craig:
    usually the current theta4) and theta6 takes up the rest.  theta1,
    theta2, theta3 and theta5 are determined as usual.

    ``tol`` is the orthonormality tolerance on ``T``'s rotation block; a
    non-homogeneous or non-orthonormal ``T`` raises ``ValueError``.  A ``T``
    within a loose ``tol`` is solved for the nearest exact rotation.

    Parameters
    ----------
    arm : SerialArm
        An arm with the PUMA 560 structure (:func:`is_puma560_like`), such as
        :func:`robolib.models.puma560`; it may have a tool.
    T : array_like, shape (4, 4)
        The goal ^0_6 T (or ^0_T T), translation in m.
    within_limits : bool, optional
        Shift the angles into the joint limits and drop the solutions that do
        not fit (True), or return every solution in (-pi, pi] (False).
    tol : float, optional
        Tolerance on the last row of ``T`` and on max |R R^T - I| of its
        rotation block.
    theta4_at_singularity : float, optional
        theta4, rad, to use where sin(theta5) = 0 (below ``WRIST_SINGULAR_TOL``).

    Returns
    -------
    list of numpy.ndarray, each shape (6,)
        The distinct solutions (theta1, ..., theta6), rad, in the order
        shoulder sign, elbow sign, wrist flip; at most eight, ``[]`` when the
        pose is out of reach (or, with ``within_limits=True``, when no
        solution fits the limits).

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`~robolib.kinematics.SerialArm`, ``T`` is not
        numeric, or ``tol`` or ``theta4_at_singularity`` is not a real number.
    ValueError
        If ``arm`` does not have the PUMA 560 structure, or ``T`` is not a
        finite 4 x 4 homogeneous transform with an orthonormal rotation block
        within ``tol``.

    See Also
    --------
    ik_puma560_batch : the same for many poses at once.
    nearest_solution : pick the solution closest to the current configuration.

    Notes
    -----
    One pose is solved on Python floats rather than numpy arrays, whose
    per-call cost made up nearly all of the 0.5-1 ms a call used to take.
    The equations are the ones :func:`ik_puma560_batch` runs on arrays,
    written once for both (``_puma_arm_pairs``, ``_puma_wrist`` and
    ``_puma_flip`` in this module), and ``tests/test_inverse.py`` checks that
    the two paths give the same candidates on random arms and poses,
    near-singular wrists and the edges of the workspace included: bit for bit
    when both use :func:`math.atan2` and :func:`math.hypot`.  numpy's own
    ``arctan2`` differs from :func:`math.atan2` in the last bit on some CPUs,
    and near the wrist singularity such a difference moves theta4 and theta6
    by up to about 1e-15 / |sin(theta5)| rad (theta4 + theta6, or theta4 -
    theta6 near theta5 = 180 deg, and the pose stay).  ``bench/bench_kinematics.py``
    times both paths: the goal for one pose, all solutions, is 60 us.

    >>> from robolib.models import puma560
    >>> arm = puma560()
    >>> q = np.radians([10, -30, 20, 40, 50, 60])
    >>> T = fk(arm, q)
    >>> every = ik_puma560(arm, T, within_limits=False)
    >>> len(every), all(np.abs(fk(arm, s) - T).max() < 1e-9 for s in every)
    (8, True)

    Within the PUMA's joint limits two are left, one of them ``q`` itself:

    >>> kept = ik_puma560(arm, T)
    >>> len(kept), np.degrees(kept[0]).round(6).tolist()
    (2, [10.0, -30.0, 20.0, 40.0, 50.0, 60.0])

    A pose out of reach (2 m from the shoulder; the arm reaches about 0.87 m):

    >>> T_far = T.copy()
    >>> T_far[:3, 3] = [2.0, 0.0, 0.0]
    >>> ik_puma560(arm, T_far)
    []

    At the wrist singularity (theta5 = 0) theta4 takes the value given and
    theta6 the rest of theta4 + theta6 = 100 degrees:

    >>> T_sing = fk(arm, np.radians([10, -30, 20, 40, 0, 60]))
    >>> s = ik_puma560(arm, T_sing, within_limits=False, theta4_at_singularity=np.radians(30))[0]
    >>> (np.degrees(s[3:]).round(6) + 0.0).tolist(), bool(np.abs(fk(arm, s) - T_sing).max() < 1e-9)
    ([30.0, 0.0, 70.0], True)
    """
    c, t, t06, sols = _float_candidates(arm, T, tol, theta4_at_singularity)
    if not sols:
        return []
    polished = False
    for k, err in enumerate(_residuals(sols, t06, c)):
        if err > 1e-12:  # near the workspace boundary: a few Gauss-Newton steps
            sols[k] = _polish(arm, np.array(sols[k]), np.reshape(t, (4, 4))).tolist()
            polished = True
    if polished or not _distinct_candidates(sols):  # rare: at the edge of the workspace
        sols = _dedupe(np.array(sols)).tolist()
    if within_limits:
        sols = wrap_to_limits_values(sols, c.limits)
    return list(np.array(sols)) if sols else []


def ik_puma560_batch(
    arm: SerialArm,
    T: ArrayLike,
    within_limits: bool = False,
    tol: float = ROTATION_TOL,
    theta4_at_singularity: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`ik_puma560` vectorised over many poses ``T`` of shape (m, 4, 4).

    Returns ``(q, ok)``: ``q`` of shape (m, 8, 6) holds the eight candidate
    solutions of each pose in the order shoulder sign, elbow sign, wrist flip
    (k = 4 * shoulder + 2 * elbow + flip); ``ok`` (m, 8) is False where the
    pose is out of reach, or, with ``within_limits=True``, where the solution
    cannot be brought within the joint limits (those in ``q`` are then
    shifted into the limits).  Duplicates are not removed and no polishing
    step is taken; otherwise the numbers equal :func:`ik_puma560`'s.

    Parameters
    ----------
    arm : SerialArm
        An arm with the PUMA 560 structure (:func:`is_puma560_like`); it may
        have a tool.
    T : array_like, shape (m, 4, 4) or (4, 4)
        The goals ^0_6 T (or ^0_T T), translations in m; a single (4, 4) is
        taken as m = 1.
    within_limits : bool, optional
        Shift the angles into the joint limits and mark the solutions that do
        not fit as not ok (True), or leave every angle in (-pi, pi] (False,
        the default, unlike :func:`ik_puma560`).
    tol : float, optional
        Tolerance on the last row of each ``T`` and on max |R R^T - I| of its
        rotation block.
    theta4_at_singularity : float, optional
        theta4, rad, to use where sin(theta5) = 0.

    Returns
    -------
    q : numpy.ndarray, shape (m, 8, 6)
        Eight candidate solutions per pose, rad; k = 4 * shoulder + 2 * elbow + flip.
    ok : numpy.ndarray of bool, shape (m, 8)
        Which candidates are solutions (reachable, and within the limits when asked).

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`~robolib.kinematics.SerialArm`, ``T`` is not
        numeric, or ``tol`` or ``theta4_at_singularity`` is not a real number.
    ValueError
        If ``arm`` does not have the PUMA 560 structure, or ``T`` is not shape
        (m, 4, 4) or (4, 4), or a ``T[k]`` is not a finite homogeneous
        transform with an orthonormal rotation block within ``tol``.

    Notes
    -----
    Like :func:`ik_puma560`, it first replaces a rotation block that is
    orthonormal only within a loose ``tol`` by the nearest rotation, so the
    two give the same numbers for such a ``T`` too.

    Examples
    --------
    Two poses, the second out of reach; the eight candidates of the first
    are :func:`ik_puma560`'s:

    >>> from robolib.models import puma560
    >>> arm = puma560()
    >>> T = fk(arm, np.radians([10, -30, 20, 40, 50, 60]))
    >>> T_far = T.copy()
    >>> T_far[:3, 3] = [2.0, 0.0, 0.0]
    >>> q, ok = ik_puma560_batch(arm, np.stack([T, T_far]))
    >>> q.shape, ok.sum(axis=1).tolist()
    ((2, 8, 6), [8, 0])
    >>> bool(np.allclose(q[0], ik_puma560(arm, T, within_limits=False), rtol=0, atol=1e-12))
    True
    """
    a2, a3, d3, d4 = _puma_params(arm)
    T = _check_target(T, tol, batch=True)
    if arm.tool is not None:
        T = T @ inverse_transform(arm.tool)
    q, ok = _puma_closed_form(
        T[:, :3, :3], T[:, :3, 3], a2, a3, d3, d4, as_scalar(theta4_at_singularity, "theta4_at_singularity")
    )
    if within_limits:
        m = q.shape[0]
        wrapped, inside = wrap_to_limits(arm, q.reshape(m * 8, 6))
        q = wrapped.reshape(m, 8, 6)
        ok = ok & inside.reshape(m, 8)
    return q, ok


# --- numeric inverse kinematics ------------------------------------------------------------


def geometric_jacobian(arm, q):
    """Deprecated: ``(jacobian(arm, q), fk(arm, q))``; call :func:`robolib.velocity.jacobian` and :func:`fk`.

    Kept so that old code still runs; it warns on every call.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,)
        Joint values, rad or m.

    Returns
    -------
    J : numpy.ndarray, shape (6, n)
        The Jacobian in the base frame, linear rows first (Craig eq. 5.64 form).
    T : numpy.ndarray, shape (4, 4)
        ^0_N T.

    Raises
    ------
    TypeError, ValueError
        As :func:`robolib.velocity.jacobian` and :func:`fk` raise.

    Warns
    -----
    DeprecationWarning
        Always.

    Examples
    --------
    >>> import warnings
    >>> from robolib.models import planar_3link
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     J, T = geometric_jacobian(planar_3link(1.0, 1.0, 0.5), [0.0, 0.0, 0.0])
    >>> J.shape, float(T[0, 3]), caught[0].category.__name__
    ((6, 3), 2.5, 'DeprecationWarning')
    """
    import warnings

    warnings.warn(
        "geometric_jacobian only repeats robolib.velocity.jacobian and fk; call those", DeprecationWarning, stacklevel=2
    )
    return jacobian(arm, q), fk(arm, q)


def pose_error(T_target: ArrayLike, T: ArrayLike, check: bool = True) -> np.ndarray:
    """The 6-vector (position error, orientation error) taking ``T`` to ``T_target``, in the base frame.

    The orientation error is k * theta of the rotation R_target R^T (Craig
    eq. 2.81-2.82 computed robustly), so its norm is the angle between the
    two orientations.  ``check=False`` skips validating the two transforms,
    for callers in a loop that already have.

    Parameters
    ----------
    T_target : array_like, shape (4, 4)
        The goal pose, translation in m.
    T : array_like, shape (4, 4)
        The current pose, translation in m.
    check : bool, optional
        True (the default) validates both transforms (homogeneous, finite,
        rotation blocks orthonormal within 1e-6).  False skips that, for
        callers that have already validated them (:func:`ik_numeric`'s loop);
        they must then be float arrays of shape (4, 4).

    Returns
    -------
    numpy.ndarray, shape (6,)
        (p_target - p, k theta): the position error, m, then the rotation
        vector, rad, both in the base frame; linear part first, like the rows
        of :func:`robolib.velocity.jacobian`.

    Raises
    ------
    TypeError
        With ``check=True``: if a transform is not numeric.
    ValueError
        If a transform is not a finite 4 x 4 homogeneous transform with an
        orthonormal rotation block within 1e-6 (with ``check=False`` the
        orthonormality of R_target R^T is still checked).

    Examples
    --------
    A goal 0.1 m along x and turned 0.1 rad about z:

    >>> from robolib.transforms import rotz, transform
    >>> pose_error(transform(rotz(0.1), [0.1, 0.0, 0.0]), np.eye(4)).round(12).tolist()
    [0.1, 0.0, 0.0, 0.0, 0.0, 0.1]
    """
    if check:
        T_target = as_transform(T_target, "T_target", tol=1e-6)
        T = as_transform(T, "T", tol=1e-6)
    k, theta = to_angle_axis(T_target[:3, :3] @ T[:3, :3].T, tol=1e-6)
    return np.concatenate([T_target[:3, 3] - T[:3, 3], k * theta])


def _pose_errors(Ts, T_target):
    """max(|position error|, |orientation error|) for a stack of transforms (k, 4, 4)."""
    dp = np.linalg.norm(Ts[:, :3, 3] - T_target[:3, 3], axis=1)
    dR = np.linalg.norm(Ts[:, :3, :3] - T_target[:3, :3], axis=(1, 2))
    return np.maximum(dp, dR)


def _task_error(task, T_target, T):
    if task == "full":
        return pose_error(T_target, T, check=False)
    if task == "position":
        return T_target[:3, 3] - T[:3, 3]
    # planar: x, y and the angle about z
    dphi = math.atan2(T_target[1, 0], T_target[0, 0]) - math.atan2(T[1, 0], T[0, 0])
    return np.array([T_target[0, 3] - T[0, 3], T_target[1, 3] - T[1, 3], float(wrap_angle(dphi, check=False))])


_TASK_ROWS = {"full": slice(0, 6), "position": slice(0, 3), "planar": [0, 1, 5]}


@dataclass
class NumericIK:
    """The outcome of :func:`ik_numeric`.

    Attributes
    ----------
    q : numpy.ndarray, shape (n,)
        The joint values reached, rad (revolute, wrapped into (-pi, pi]) or m
        (prismatic).
    converged : bool
        Whether the residual fell to ``tol`` or below.
    residual : float
        The norm of the final task-space error, metres and radians combined.
    iterations : int
        The number of steps taken.

    Notes
    -----
    The repr prints ``q`` to 6 decimals (a value under 5e-7 in size shows as
    0, or -0 when negative) and the residual to two significant figures, so
    that a printed result is the same on every machine (the last digits of
    an iteration differ with the BLAS); the attributes keep the full values.

    Examples
    --------
    >>> NumericIK(q=np.array([0.5, -0.25]), converged=True, residual=0.0, iterations=3)
    NumericIK(q=[ 0.5  -0.25], converged=True, residual=0.0e+00, iterations=3)
    """

    q: np.ndarray
    converged: bool
    residual: float
    iterations: int

    def __repr__(self) -> str:
        return (
            f"NumericIK(q={np.array2string(self.q, precision=6, suppress_small=True)}, "
            f"converged={self.converged}, residual={self.residual:.1e}, iterations={self.iterations})"
        )


def ik_numeric(
    arm: SerialArm,
    T: ArrayLike,
    q0: ArrayLike,
    task: str = "full",
    tol: float = 1e-10,
    max_iter: int = 200,
    damping: float = 1e-2,
    orth_tol: float = ROTATION_TOL,
) -> NumericIK:
    """Damped least squares (Levenberg-Marquardt) inverse kinematics from the start ``q0``.

    Each step solves (J^T J + lambda^2 I) dq = J^T e for the task-space
    error e (:func:`pose_error`) and the geometric Jacobian J; lambda shrinks
    after a step that lowers |e| and grows after one that does not, so that
    the method behaves like Gauss-Newton near a solution and like gradient
    descent far from one or near a singularity.

    ``task`` is ``"full"`` (position and orientation, 6 rows), ``"position"``
    (3 rows) or ``"planar"`` (x, y and the angle about z, for planar arms).
    Returns a :class:`NumericIK`: the joint values, whether |e| fell below
    ``tol``, the residual |e| (metres and radians combined) and the number of
    iterations.  An unreachable ``T`` ends with ``converged=False`` and the
    configuration that came closest.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints; ``T`` is the pose of its tool frame (of {N} without a tool).
    T : array_like, shape (4, 4)
        The goal ^0_T T, translation in m.
    q0 : array_like, shape (n,)
        The starting configuration, rad or m.  The solution found is usually
        the one nearest ``q0``.
    task : {"full", "position", "planar"}, optional
        Which components of the pose to match.  ``"planar"`` needs every
        alpha_{i-1} to be 0 or pi.
    tol : float, optional
        Stop when |e| <= ``tol`` (m and rad combined).
    max_iter : int, optional
        The most steps to take.
    damping : float, optional
        The initial damping lambda (dimensionless, as J^T J mixes m and rad).
        It is kept within [1e-9, 1e6]; reaching 1e6 ends the search.
    orth_tol : float, optional
        Tolerance on the last row of ``T`` and on max |R R^T - I| of its
        rotation block.

    Returns
    -------
    NumericIK
        ``q`` (n,), rad (revolute, wrapped into (-pi, pi]) or m, ``converged``,
        ``residual`` and ``iterations``.

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`~robolib.kinematics.SerialArm`, ``T`` or
        ``q0`` is not numeric, or ``tol``, ``max_iter``, ``damping`` or
        ``orth_tol`` is not a real number.
    ValueError
        If ``task`` is unknown, ``task="planar"`` is asked of a non-planar arm,
        ``T`` is not a finite homogeneous transform with an orthonormal rotation
        block within ``orth_tol``, ``q0`` does not have shape (n,), or a value
        is not finite.  A rotation block accepted within a loose ``orth_tol`` is
        replaced by the nearest rotation before solving.

    Examples
    --------
    The three-link planar arm reaches a pose it was at, from another start:

    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.3, 0.2, 0.1)
    >>> result = ik_numeric(arm, fk(arm, [0.2, 0.3, 0.4]), [0.0, 0.1, 0.0], task="planar")
    >>> result.converged, result.q.round(9).tolist()
    (True, [0.2, 0.3, 0.4])

    A point 2 m away is out of reach (0.6 m): the arm stretches towards it
    and stops 1.4 m short:

    >>> from robolib.transforms import transform
    >>> far = ik_numeric(arm, transform(np.eye(3), [2.0, 0.0, 0.0]), [0.0, 0.1, 0.0], task="position")
    >>> far.converged, round(far.residual, 6)
    (False, 1.4)
    """
    check_arm(arm)
    if task not in _TASK_ROWS:
        raise ValueError(f"task must be one of {tuple(_TASK_ROWS)}, got {task!r}")
    if task == "planar":
        # x, y and the rotation about z describe the pose only if every joint axis is parallel to z_0
        alphas = arm.dh_table()[:, 0]
        if not np.allclose(np.sin(alphas), 0.0, rtol=0, atol=1e-12):
            raise ValueError(
                'task="planar" needs a planar arm (every alpha_(i-1) 0 or pi), '
                f"got alphas (rad) {alphas.round(4).tolist()}"
            )
    T = _check_target(T, orth_tol, "orth_tol")
    q = as_vector(q0, arm.n, "q0").copy()
    tol, lam = as_scalar(tol, "tol"), as_scalar(damping, "damping")
    max_iter = int(as_scalar(max_iter, "max_iter"))
    rows = _TASK_ROWS[task]
    J, T_now = jacobian(arm, q, check=False), fk(arm, q, check=False)
    e = _task_error(task, T, T_now)
    err = float(np.linalg.norm(e))
    it = 0
    while err > tol and it < max_iter:
        it += 1
        Jt = J[rows]
        A = Jt.T @ Jt + lam * lam * np.eye(arm.n)
        try:
            q_new = q + np.linalg.solve(A, Jt.T @ e)
        except np.linalg.LinAlgError:  # J^T J singular and lam too small to lift it: a failed step, damp more
            err_new = math.inf
        else:
            J_new, T_new = jacobian(arm, q_new, check=False), fk(arm, q_new, check=False)
            e_new = _task_error(task, T, T_new)
            err_new = float(np.linalg.norm(e_new))
        if err_new < err:
            q, J, e, err = q_new, J_new, e_new, err_new
            lam = max(lam * 0.3, 1e-9)
        else:
            lam = min(lam * 4.0, 1e6)
            if lam >= 1e6:
                break
    revolute = np.array([link.is_revolute for link in arm.links])
    q = np.where(revolute, wrap_angle(q, check=False), q)
    return NumericIK(q=q, converged=bool(err <= tol), residual=err, iterations=it)


def _polish(arm, q, T):
    """A few undamped Gauss-Newton steps on a closed-form solution near the workspace boundary."""
    result = ik_numeric(arm, T, q, tol=1e-13, max_iter=8, damping=1e-9)
    return result.q if result.residual < float(np.linalg.norm(pose_error(T, fk(arm, q)))) else q


def nearest_solution(
    solutions: Sequence[ArrayLike] | ArrayLike,
    q_current: ArrayLike,
    weights: ArrayLike | None = None,
    revolute: ArrayLike | None = None,
) -> tuple[np.ndarray, int] | tuple[None, None]:
    """The solution closest to ``q_current``, and its index (Craig Section 4.2, "multiple solutions").

    Distance is sum_i w_i |d_i|, where d_i = q_i - q_current_i, wrapped into
    (-pi, pi] for a revolute joint; ``weights`` default to 1.  Craig suggests weighting the big
    proximal joints more than the wrist, since moving them costs more.
    Returns ``(q, index)``, or ``(None, None)`` when ``solutions`` is empty.

    Parameters
    ----------
    solutions : sequence of array_like, each shape (n,), or array_like of shape (k, n)
        Candidate joint vectors, rad, as :func:`ik_puma560` or :func:`ik_planar3` return them.
    q_current : array_like, shape (n,)
        The current configuration, rad.
    weights : array_like, shape (n,), optional
        Non-negative weight per joint, dimensionless; default all 1.
    revolute : array_like of bool, shape (n,), optional
        Which joints are revolute, and so compared modulo 2 pi; a prismatic
        joint's difference, in m, is not wrapped.  Default: every joint is
        revolute (``[link.is_revolute for link in arm.links]`` says it for an arm).

    Returns
    -------
    q : numpy.ndarray, shape (n,), or None
        The nearest solution, rad, as given (not wrapped).
    index : int or None
        Its position in ``solutions``; the first one on a tie.

    Raises
    ------
    TypeError
        If ``solutions``, ``q_current`` or ``weights`` is not numeric.
    ValueError
        If ``q_current`` or ``weights`` does not have shape (n,), a weight is
        negative, or a value is not finite.

    Warnings
    --------
    Without ``revolute``, every joint is compared modulo 2 pi: pass it for an
    arm with prismatic joints.

    Examples
    --------
    The planar arm's two solutions: near (80, -80, 80) degrees the second
    wins; with the shoulder weighted alone, too:

    >>> sols = ik_planar3(0.1, 0.1, np.radians(90), 0.1, 0.1)
    >>> q, k = nearest_solution(sols, np.radians([80, -80, 80]))
    >>> np.degrees(q).round(6).tolist(), k
    ([90.0, -90.0, 90.0], 1)
    >>> nearest_solution(sols, np.radians([10, 80, 0]), weights=[1, 0, 0])[1]
    0
    >>> nearest_solution([], [0.0, 0.0, 0.0])
    (None, None)
    """
    if len(solutions) == 0:
        return None, None
    Q = np.atleast_2d(as_float_array(solutions, "solutions"))
    check_finite(Q, "solutions")
    q_current = as_vector(q_current, Q.shape[1], "q_current")
    w = np.ones(Q.shape[1]) if weights is None else as_vector(weights, Q.shape[1], "weights")
    if np.any(w < 0):
        raise ValueError(f"weights must be >= 0, got {w.tolist()}")
    d = Q - q_current
    if revolute is not None:
        rev = np.asarray(revolute)
        if rev.shape != (Q.shape[1],) or rev.dtype != bool:
            raise ValueError(f"revolute must be {Q.shape[1]} booleans, one per joint, got {revolute!r}")
        d = np.where(rev, wrap_angle(d, check=False), d)
    else:
        d = wrap_angle(d, check=False)
    cost = np.abs(d) @ w
    k = int(np.argmin(cost))
    return Q[k], k
