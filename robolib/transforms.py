"""Spatial descriptions and transformations (Craig, Chapter 2).

Names follow Craig's notation: ``R_A_B`` is the orientation of frame {B}
described in {A}, ``T_A_B`` the homogeneous transform of {B} in {A}.  Angles
are in radians.  Every function validates its input; rotation matrices must be
orthonormal within ``ROTATION_TOL`` unless a ``tol`` is given.
"""

import numpy as np

from ._validate import (
    ROTATION_TOL,
    as_matrix,
    as_rotation,
    as_scalar,
    as_transform,
    as_vector,
)

__all__ = [
    "ROTATION_TOL",
    "rotx",
    "roty",
    "rotz",
    "rot_axis",
    "to_angle_axis",
    "to_angle_axis_textbook",
    "transform",
    "translation",
    "inverse_transform",
    "inverse",
    "transform_point",
    "rotate_vector",
    "fixed_xyz",
    "to_fixed_xyz",
    "euler_zyx",
    "to_euler_zyx",
    "euler_zyz",
    "to_euler_zyz",
    "cayley",
    "to_cayley",
    "skew",
    "unskew",
    "is_rotation",
]

# Below this value of cos(beta) (X-Y-Z fixed angles) or sin(beta) (Z-Y-Z
# Euler angles) the first and last rotation axes are treated as aligned, and
# only their sum or difference is determined (gimbal lock).
GIMBAL_TOL = 1e-12


def rotx(theta):
    """Rotation about X by ``theta`` (Craig eq. 2.77).

    >>> rotx(np.pi / 2).round(3)
    array([[ 1.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    c, s = np.cos(as_scalar(theta, "theta")), np.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def roty(theta):
    """Rotation about Y by ``theta`` (Craig eq. 2.77)."""
    c, s = np.cos(as_scalar(theta, "theta")), np.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rotz(theta):
    """Rotation about Z by ``theta`` (Craig eq. 2.29 and 2.77).

    >>> (rotz(np.radians(30)) @ [0, 2, 0]).round(3)
    array([-1.   ,  1.732,  0.   ])
    """
    c, s = np.cos(as_scalar(theta, "theta")), np.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def skew(v):
    """The skew-symmetric matrix [v]x with ``skew(v) @ w == np.cross(v, w)`` (Craig eq. 2.57, 5.18)."""
    x, y, z = as_vector(v, 3, "v")
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def unskew(S, tol=1e-9):
    """The vector of a skew-symmetric matrix (inverse of :func:`skew`)."""
    S = as_matrix(S, (3, 3), "S")
    if np.max(np.abs(S + S.T)) > tol:
        raise ValueError(f"S must be skew-symmetric within {tol:g}, got max |S + S^T| = {np.max(np.abs(S + S.T)):.3g}")
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def is_rotation(R, tol=ROTATION_TOL):
    """True when ``R`` is 3 x 3, finite, orthonormal within ``tol`` and has det = +1."""
    try:
        as_rotation(R, "R", tol)
    except (TypeError, ValueError):
        return False
    return True


def rot_axis(k, theta):
    """Rotation by ``theta`` about the axis ``k`` (Craig eq. 2.80).

    ``k`` need not be unit length (it is normalised) but must not be zero.

    >>> rot_axis([0, 0, 1], np.pi / 2).round(3)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    k = as_vector(k, 3, "k")
    norm = np.linalg.norm(k)
    if norm < 1e-12:
        raise ValueError(f"k must be a non-zero axis, got {k.tolist()} (norm {norm:.3g})")
    kx, ky, kz = k / norm
    theta = as_scalar(theta, "theta")
    c, s = np.cos(theta), np.sin(theta)
    v = 1.0 - c
    return np.array(
        [
            [kx * kx * v + c, kx * ky * v - kz * s, kx * kz * v + ky * s],
            [kx * ky * v + kz * s, ky * ky * v + c, ky * kz * v - kx * s],
            [kx * kz * v - ky * s, ky * kz * v + kx * s, kz * kz * v + c],
        ]
    )


def to_angle_axis_textbook(R, tol=ROTATION_TOL):
    """Craig's extraction formulas, eq. 2.81 and 2.82, exactly as printed.

    Kept to show where they fail: at theta = 0 and theta = pi the axis is
    0/0, and near pi ``arccos`` and the division by ``2 sin(theta)`` amplify
    rounding errors.  Use :func:`to_angle_axis` instead.
    """
    R = as_rotation(R, "R", tol)
    theta = np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2.0 * np.sin(theta))
    return k, float(theta)


def to_angle_axis(R, tol=ROTATION_TOL):
    """The equivalent angle-axis ``(k, theta)`` of ``R``, theta in [0, pi] (Craig eq. 2.81-2.82).

    Accurate over the whole range, unlike the textbook formulas:

    * theta comes from ``atan2(|vee(R - R^T)| / 2, (trace R - 1) / 2)``, which
      keeps full precision where ``arccos`` of a number near -1 or 1 does not;
    * near theta = pi, where ``R - R^T`` vanishes, ``k`` is read from the
      symmetric part ``(R + R^T) / 2 - cos(theta) I = (1 - cos theta) k k^T``;
    * at theta = 0 any axis serves, and ``k = (0, 0, 1)`` is returned.

    >>> k, theta = to_angle_axis(rot_axis([1, 1, 0], 0.5))
    >>> k.round(4), round(theta, 6)
    (array([0.7071, 0.7071, 0.    ]), 0.5)
    """
    R = as_rotation(R, "R", tol)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    sin_theta = np.linalg.norm(w) / 2.0
    cos_theta = (np.trace(R) - 1.0) / 2.0
    theta = float(np.arctan2(sin_theta, cos_theta))
    if sin_theta < 1e-12 and cos_theta > 0:
        return np.array([0.0, 0.0, 1.0]), 0.0
    if cos_theta > -0.5:
        return w / (2.0 * sin_theta), theta
    # Large angles: (R + R^T)/2 - cos(theta) I = (1 - cos theta) k k^T.
    B = (R + R.T) / 2.0 - cos_theta * np.eye(3)
    col = int(np.argmax(np.diag(B)))
    k = B[:, col] / np.sqrt(B[col, col])
    if np.dot(k, w) < 0:  # choose the sign that the skew part says (exact pi: either sign)
        k = -k
    return k / np.linalg.norm(k), theta


def transform(R, p):
    """The homogeneous transform [[R, p], [0, 1]] (Craig eq. 2.19)."""
    T = np.eye(4)
    T[:3, :3] = as_rotation(R, "R")
    T[:3, 3] = as_vector(p, 3, "p")
    return T


def translation(q):
    """The translation operator D_Q (Craig eq. 2.25): moves a point by ``q``."""
    return transform(np.eye(3), q)


def inverse_transform(T, tol=ROTATION_TOL):
    """The inverse of a homogeneous transform, [[R^T, -R^T p], [0, 1]] (Craig eq. 2.45).

    This uses the structure of ``T`` instead of a general matrix inverse:
    it is cheaper, and the result is exactly homogeneous.  The old name
    ``inverse`` still works; the new one does not read like the module
    :mod:`robolib.inverse` (inverse kinematics).

    >>> inverse_transform(transform(rotz(np.pi / 2), [1, 0, 0])).round(3) + 0.0  # + 0.0 turns -0 into 0
    array([[ 0.,  1.,  0.,  0.],
           [-1.,  0.,  0.,  1.],
           [ 0.,  0.,  1.,  0.],
           [ 0.,  0.,  0.,  1.]])
    """
    T = as_transform(T, "T", tol)
    R, p = T[:3, :3], T[:3, 3]
    Ti = np.eye(4)
    Ti[:3, :3] = R.T
    Ti[:3, 3] = -R.T @ p
    return Ti


#: The name the notebooks and GUIDE.md use; kept working.
inverse = inverse_transform


def transform_point(T, P, tol=ROTATION_TOL):
    """Map a position vector: ^A P = ^A_B T ^B P (Craig eq. 2.18)."""
    T = as_transform(T, "T", tol)
    return T[:3, :3] @ as_vector(P, 3, "P") + T[:3, 3]


def rotate_vector(R, v, tol=ROTATION_TOL):
    """Map a free vector (velocity, force, moment): ^A V = ^A_B R ^B V (Craig eq. 2.93-2.94).

    A 4 x 4 transform is accepted too; only its rotation block acts, because a
    free vector does not depend on where the origin is.
    """
    M = np.asarray(R, dtype=float)
    R = as_transform(M, "T", tol)[:3, :3] if M.shape == (4, 4) else as_rotation(M, "R", tol)
    return R @ as_vector(v, 3, "v")


def fixed_xyz(gamma, beta, alpha):
    """X-Y-Z fixed angles: R = Rz(alpha) Ry(beta) Rx(gamma) (Craig eq. 2.64)."""
    return rotz(alpha) @ roty(beta) @ rotx(gamma)


def to_fixed_xyz(R, tol=ROTATION_TOL):
    """The X-Y-Z fixed angles ``(gamma, beta, alpha)`` of ``R`` (Craig eq. 2.66-2.67).

    beta is in [-pi/2, pi/2].  At beta = +-90 degrees (gimbal lock) only
    alpha -+ gamma is determined; Craig's convention sets alpha = 0 and
    gamma = +-atan2(r12, r22).
    """
    R = as_rotation(R, "R", tol)
    cb = np.hypot(R[0, 0], R[1, 0])
    beta = np.arctan2(-R[2, 0], cb)
    if cb < GIMBAL_TOL:
        alpha = 0.0
        gamma = np.arctan2(R[0, 1], R[1, 1]) if beta > 0 else -np.arctan2(R[0, 1], R[1, 1])
    else:
        alpha = np.arctan2(R[1, 0], R[0, 0])
        gamma = np.arctan2(R[2, 1], R[2, 2])
    return float(gamma), float(beta), float(alpha)


def euler_zyx(alpha, beta, gamma):
    """Z-Y'-X'' Euler angles: R = Rz(alpha) Ry(beta) Rx(gamma) (Craig eq. 2.70-2.71).

    The same matrix as X-Y-Z fixed angles with the angles in reverse order.
    """
    return fixed_xyz(gamma, beta, alpha)


def to_euler_zyx(R, tol=ROTATION_TOL):
    """The Z-Y-X Euler angles ``(alpha, beta, gamma)`` of ``R`` (same branch as :func:`to_fixed_xyz`)."""
    gamma, beta, alpha = to_fixed_xyz(R, tol)
    return alpha, beta, gamma


def euler_zyz(alpha, beta, gamma):
    """Z-Y'-Z'' Euler angles: R = Rz(alpha) Ry(beta) Rz(gamma) (Craig eq. 2.72)."""
    return rotz(alpha) @ roty(beta) @ rotz(gamma)


def to_euler_zyz(R, tol=ROTATION_TOL):
    """The Z-Y-Z Euler angles ``(alpha, beta, gamma)`` of ``R`` (Craig eq. 2.74-2.75).

    beta is in [0, pi].  At beta = 0 or pi (gimbal lock) Craig's convention
    sets alpha = 0 and gamma = atan2(-r12, r11), or atan2(r12, -r11) at pi.
    """
    R = as_rotation(R, "R", tol)
    sb = np.hypot(R[2, 0], R[2, 1])
    beta = np.arctan2(sb, R[2, 2])
    if sb < GIMBAL_TOL:
        alpha = 0.0
        gamma = np.arctan2(-R[0, 1], R[0, 0]) if R[2, 2] > 0 else np.arctan2(R[0, 1], -R[0, 0])
    else:
        alpha = np.arctan2(R[1, 2], R[0, 2])
        gamma = np.arctan2(R[2, 1], -R[2, 0])
    return float(alpha), float(beta), float(gamma)


def cayley(s):
    """Cayley's formula: R = (I - S)^-1 (I + S), S = skew(s) (Craig eq. 2.56-2.58).

    Every 3-vector ``s`` gives a rotation; its angle is 2 atan(|s|) about s.
    """
    S = skew(s)
    return np.linalg.solve(np.eye(3) - S, np.eye(3) + S)


def to_cayley(R, tol=ROTATION_TOL):
    """The vector ``s`` with ``cayley(s) == R``: S = (R - I)(R + I)^-1.

    Cayley's parameters are tan(theta/2) k, so they do not exist for a half
    turn (theta = pi), where R + I is singular: that raises ``ValueError``.
    """
    R = as_rotation(R, "R", tol)
    k, theta = to_angle_axis(R, tol)
    if np.pi - theta < 1e-9:
        raise ValueError(f"R is a half turn (theta = {theta:.12g}); it has no Cayley parameters (tan(theta/2) is infinite)")
    return np.tan(theta / 2.0) * k
