"""Spatial descriptions and transformations (Craig, Chapter 2).

Names follow Craig's notation: ``R_A_B`` is the orientation of frame {B}
described in {A}, ``T_A_B`` the homogeneous transform of {B} in {A}.  Angles
are in radians, lengths in metres (or any one length unit used throughout).
Every function validates its input; rotation matrices must be orthonormal
within ``ROTATION_TOL`` unless a ``tol`` is given.

``ROTATION_TOL`` (1e-6, defined and explained in :mod:`robolib._validate`) is
a bound on the largest entry of ``R R^T - I``: far above the rounding error of
any matrix robolib computes (about 1e-15), far below what a wrong matrix
shows.  Matrices typed in with four decimals, like those printed in the
notes, are off by about 1e-4 and need an explicit ``tol=1e-3``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ._validate import (
    ROTATION_TOL,
    as_float_array,
    as_matrix,
    as_rotation,
    as_scalar,
    as_transform,
    as_vector,
    check_finite,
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
    "wrap_angle",
]

# Below this value of cos(beta) (X-Y-Z fixed angles) or sin(beta) (Z-Y-Z
# Euler angles) the first and last rotation axes are treated as aligned, and
# only their sum or difference is determined (gimbal lock).
# Why 1e-12: away from the lock the first angle is read from matrix entries of
# size cos(beta) (or sin(beta)), whose rounding noise is about 1e-16; at 1e-12
# they still carry four correct digits.  Its error enters R multiplied by
# cos(beta) (or sin(beta)), and the last angle is taken from the well-scaled
# 2 x 2 block, so the angles reproduce R to rounding.  An exactly locked
# matrix computed in floating point has cos(pi/2) = 6e-17, well below the
# bound, so it takes the gimbal branch.  That branch drops terms of size
# cos(beta) (or sin(beta)), so the angles it returns reproduce R within about
# 1e-12, far inside ROTATION_TOL.
GIMBAL_TOL = 1e-12


_PI, _TAU = math.pi, 2 * math.pi


def wrap_angle(angle: ArrayLike, check: bool = True) -> float | np.ndarray:
    """An angle, or each of an array of angles, shifted by a multiple of 2 pi into (-pi, pi].

    Parameters
    ----------
    angle : float or array_like
        Angles, rad.
    check : bool, optional
        If False, ``angle`` is taken as it is, a float or a float ndarray, for
        callers that have checked it already; NaN then stays NaN.

    Returns
    -------
    float or numpy.ndarray
        The wrapped angle(s), rad, the shape of ``angle``; a float for a scalar.

    Raises
    ------
    TypeError
        If ``angle`` is not numeric (with ``check``).
    ValueError
        If an angle is NaN or infinite (with ``check``).

    Notes
    -----
    pi - (pi - angle) mod 2 pi lies in (-pi, pi] in exact arithmetic, but for
    an angle just above pi (or an odd multiple of it) the remainder of a tiny
    negative number rounds up to 2 pi itself, which would give -pi: that one
    value is turned into pi.

    Examples
    --------
    >>> wrap_angle(3 * np.pi / 2), wrap_angle(-np.pi)
    (-1.5707963267948966, 3.141592653589793)
    >>> wrap_angle([0.5, 7.0])
    array([0.5       , 0.71681469])
    >>> wrap_angle(float("nan"))
    Traceback (most recent call last):
        ...
    ValueError: angle must be finite, got a value that is NaN or infinite: array(nan)
    """
    if check:
        angle = check_finite(as_float_array(angle, "angle"), "angle")
        if angle.ndim == 0:
            angle = float(angle)
    wrapped = _PI - (_PI - angle) % _TAU
    if isinstance(wrapped, float):
        return _PI if wrapped <= -_PI else wrapped
    return np.where(wrapped <= -_PI, _PI, wrapped)


def rotx(theta: float) -> np.ndarray:
    """Rotation about X by ``theta`` (Craig eq. 2.77).

    Parameters
    ----------
    theta : float
        Rotation angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        R_X(theta) = [[1, 0, 0], [0, c, -s], [0, s, c]], dimensionless.

    Raises
    ------
    TypeError
        If ``theta`` is not a real scalar (a string, None, a bool, a sequence).
    ValueError
        If ``theta`` is NaN or infinite.

    Examples
    --------
    A quarter turn about X takes Y to Z and Z to -Y:

    >>> rotx(np.pi / 2).round(3)
    array([[ 1.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    c, s = np.cos(as_scalar(theta, "theta")), np.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def roty(theta: float) -> np.ndarray:
    """Rotation about Y by ``theta`` (Craig eq. 2.77).

    Parameters
    ----------
    theta : float
        Rotation angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        R_Y(theta) = [[c, 0, s], [0, 1, 0], [-s, 0, c]], dimensionless.

    Raises
    ------
    TypeError
        If ``theta`` is not a real scalar.
    ValueError
        If ``theta`` is NaN or infinite.

    Examples
    --------
    A quarter turn about Y takes Z to X:

    >>> (roty(np.pi / 2) @ [0, 0, 1]).round(3) + 0.0
    array([1., 0., 0.])
    """
    c, s = np.cos(as_scalar(theta, "theta")), np.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rotz(theta: float) -> np.ndarray:
    """Rotation about Z by ``theta`` (Craig eq. 2.29 and 2.77).

    Parameters
    ----------
    theta : float
        Rotation angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        R_Z(theta) = [[c, -s, 0], [s, c, 0], [0, 0, 1]], dimensionless.

    Raises
    ------
    TypeError
        If ``theta`` is not a real scalar.
    ValueError
        If ``theta`` is NaN or infinite.

    Examples
    --------
    The notes' rotation-operator example: (0, 2, 0) turned by 30 degrees
    about Z is (-2 sin 30, 2 cos 30, 0) = (-1, 1.732, 0):

    >>> (rotz(np.radians(30)) @ [0, 2, 0]).round(3)
    array([-1.   ,  1.732,  0.   ])
    """
    c, s = np.cos(as_scalar(theta, "theta")), np.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def skew(v: ArrayLike) -> np.ndarray:
    """The skew-symmetric matrix [v]x with ``skew(v) @ w == np.cross(v, w)`` (Craig eq. 2.57, 5.18).

    Parameters
    ----------
    v : array_like, shape (3,)
        The vector (any units; the matrix has the same units).

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        [[0, -vz, vy], [vz, 0, -vx], [-vy, vx, 0]].

    Raises
    ------
    TypeError
        If ``v`` is not numeric.
    ValueError
        If ``v`` does not have shape (3,) or is not finite.

    See Also
    --------
    unskew : the inverse map.

    Examples
    --------
    >>> skew([1, 2, 3]).tolist()
    [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]
    >>> bool(np.allclose(skew([1, 2, 3]) @ [4, 5, 6], np.cross([1, 2, 3], [4, 5, 6]), rtol=0))
    True
    """
    x, y, z = as_vector(v, 3, "v")
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def unskew(S: ArrayLike, tol: float = 1e-9) -> np.ndarray:
    """The vector of a skew-symmetric matrix (inverse of :func:`skew`).

    Parameters
    ----------
    S : array_like, shape (3, 3)
        A skew-symmetric matrix (any units).
    tol : float, optional
        Largest entry of ``|S + S^T|`` accepted as rounding error.  The
        default, 1e-9, lets through a matrix computed in floating point as
        ``R' R^T`` or ``(R - R^T) / 2`` (noise about 1e-15 for entries of
        size 1), and rejects one that is not skew-symmetric at all.

    Returns
    -------
    numpy.ndarray, shape (3,)
        ``(S[2, 1], S[0, 2], S[1, 0])``, in the units of ``S``.

    Raises
    ------
    TypeError
        If ``S`` is not numeric.
    ValueError
        If ``S`` does not have shape (3, 3), is not finite, or is not
        skew-symmetric within ``tol``.

    Examples
    --------
    >>> unskew(skew([1, 2, 3])).tolist()
    [1.0, 2.0, 3.0]
    """
    S = as_matrix(S, (3, 3), "S")
    if np.max(np.abs(S + S.T)) > tol:
        raise ValueError(f"S must be skew-symmetric within {tol:g}, got max |S + S^T| = {np.max(np.abs(S + S.T)):.3g}")
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def is_rotation(R: ArrayLike, tol: float = ROTATION_TOL) -> bool:
    """True when ``R`` is 3 x 3, finite, orthonormal within ``tol`` and has det = +1.

    Parameters
    ----------
    R : array_like
        The candidate matrix.
    tol : float, optional
        Largest entry of ``|R R^T - I|`` accepted (default ``ROTATION_TOL``,
        1e-6).

    Returns
    -------
    bool
        Whether ``R`` is a proper rotation matrix.  Never raises: any input
        that is not one, including non-numeric input, gives False.

    Examples
    --------
    >>> is_rotation(rotz(0.3)), is_rotation(np.diag([1.0, 1.0, -1.0]))  # a reflection is not a rotation
    (True, False)

    A matrix rounded to four decimals, as printed in the notes, needs a looser
    tolerance:

    >>> R4 = rotz(0.3).round(4)
    >>> is_rotation(R4), is_rotation(R4, tol=1e-3)
    (False, True)
    """
    try:
        as_rotation(R, "R", tol)
    except (TypeError, ValueError):
        return False
    return True


def rot_axis(k: ArrayLike, theta: float) -> np.ndarray:
    """Rotation by ``theta`` about the axis ``k`` (Craig eq. 2.80).

    ``k`` need not be unit length (it is normalised) but must not be zero.

    Parameters
    ----------
    k : array_like, shape (3,)
        Direction of the axis (dimensionless; normalised here).
    theta : float
        Rotation angle, rad, positive by the right-hand rule about ``k``.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        R_K(theta), dimensionless.

    Raises
    ------
    TypeError
        If ``k`` is not numeric or ``theta`` is not a real scalar.
    ValueError
        If ``k`` does not have shape (3,), is not finite or has norm below
        1e-12, or if ``theta`` is not finite.

    See Also
    --------
    to_angle_axis : the inverse problem (Craig eq. 2.81-2.82).

    Examples
    --------
    >>> rot_axis([0, 0, 1], np.pi / 2).round(3)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])

    A third of a turn about (1, 1, 1) permutes the axes, X -> Y -> Z -> X:

    >>> (rot_axis([1, 1, 1], 2 * np.pi / 3).round(6) + 0.0).tolist()
    [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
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


def to_angle_axis_textbook(R: ArrayLike, tol: float = ROTATION_TOL) -> tuple[np.ndarray, float]:
    """Craig's extraction formulas, eq. 2.81 and 2.82, exactly as printed.

    Kept to show where they fail: at theta = 0 and theta = pi the axis is
    0/0, and near pi ``arccos`` and the division by ``2 sin(theta)`` amplify
    rounding errors.  Use :func:`to_angle_axis` instead.

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix.
    tol : float, optional
        Orthonormality tolerance on ``|R R^T - I|``.

    Returns
    -------
    k : numpy.ndarray, shape (3,)
        The axis ``(r32 - r23, r13 - r31, r21 - r12) / (2 sin theta)``,
        dimensionless; NaN at theta = 0, and wrong (not unit length) at or
        near theta = pi.  No warning is issued for the division by zero.
    theta : float
        ``arccos((r11 + r22 + r33 - 1) / 2)``, rad, in [0, pi].

    Raises
    ------
    TypeError
        If ``R`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within ``tol``.

    Examples
    --------
    At theta = 0 the axis is 0/0:

    >>> k, theta = to_angle_axis_textbook(np.eye(3))
    >>> np.isnan(k).tolist(), theta
    ([True, True, True], 0.0)

    At a half turn ``R - R^T`` is zero up to rounding, and the axis is lost:

    >>> k, theta = to_angle_axis_textbook(rot_axis([0.6, -0.8, 0.0], np.pi))
    >>> bool(np.linalg.norm(k) < 1e-6)
    True
    """
    R = as_rotation(R, "R", tol)
    theta = np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2.0 * np.sin(theta))
    return k, float(theta)


def to_angle_axis(R: ArrayLike, tol: float = ROTATION_TOL) -> tuple[np.ndarray, float]:
    """The equivalent angle-axis ``(k, theta)`` of ``R``, theta in [0, pi] (Craig eq. 2.81-2.82).

    Accurate over the whole range, unlike the textbook formulas:

    * theta comes from ``atan2(|vee(R - R^T)| / 2, (trace R - 1) / 2)``, which
      keeps full precision where ``arccos`` of a number near -1 or 1 does not;
    * near theta = pi, where ``R - R^T`` vanishes, ``k`` is read from the
      symmetric part ``(R + R^T) / 2 - cos(theta) I = (1 - cos theta) k k^T``;
    * at theta = 0 any axis serves, and ``k = (0, 0, 1)`` is returned.

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix.
    tol : float, optional
        Orthonormality tolerance on ``|R R^T - I|``.

    Returns
    -------
    k : numpy.ndarray, shape (3,)
        Unit axis, dimensionless.  At exactly theta = pi, ``k`` and ``-k``
        describe the same rotation and either may be returned.
    theta : float
        Rotation angle, rad, in [0, pi].

    Raises
    ------
    TypeError
        If ``R`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within ``tol``.

    See Also
    --------
    rot_axis : the forward map (Craig eq. 2.80).
    to_angle_axis_textbook : eq. 2.81-2.82 as printed.

    Examples
    --------
    >>> k, theta = to_angle_axis(rot_axis([1, 1, 0], 0.5))
    >>> k.round(4), round(theta, 6)
    (array([0.7071, 0.7071, 0.    ]), 0.5)

    The two ends, where the textbook formulas fail:

    >>> k, theta = to_angle_axis(rot_axis([0.6, -0.8, 0.0], np.pi))
    >>> (abs(k).round(12) + 0.0).tolist(), bool(abs(theta - np.pi) < 1e-12)
    ([0.6, 0.8, 0.0], True)
    >>> to_angle_axis(np.eye(3))[0].tolist(), to_angle_axis(np.eye(3))[1]
    ([0.0, 0.0, 1.0], 0.0)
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


def transform(R: ArrayLike, p: ArrayLike) -> np.ndarray:
    """The homogeneous transform [[R, p], [0, 1]] (Craig eq. 2.19).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        ^A_B R, the orientation of {B} in {A}; orthonormal within
        ``ROTATION_TOL``.
    p : array_like, shape (3,)
        ^A P_BORG, the origin of {B} in {A}, m.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ^A_B T; the last column is in the units of ``p`` (m).

    Raises
    ------
    TypeError
        If ``R`` or ``p`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within
        ``ROTATION_TOL``, or ``p`` does not have shape (3,) or is not finite.

    Examples
    --------
    >>> transform(rotz(np.pi / 2), [1, 2, 3]).round(3) + 0.0
    array([[ 0., -1.,  0.,  1.],
           [ 1.,  0.,  0.,  2.],
           [ 0.,  0.,  1.,  3.],
           [ 0.,  0.,  0.,  1.]])
    """
    T = np.eye(4)
    T[:3, :3] = as_rotation(R, "R")
    T[:3, 3] = as_vector(p, 3, "p")
    return T


def translation(q: ArrayLike) -> np.ndarray:
    """The translation operator D_Q (Craig eq. 2.25): moves a point by ``q``.

    Parameters
    ----------
    q : array_like, shape (3,)
        The displacement, m.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        [[I, q], [0, 1]].

    Raises
    ------
    TypeError
        If ``q`` is not numeric.
    ValueError
        If ``q`` does not have shape (3,) or is not finite.

    Examples
    --------
    >>> (translation([1, 2, 3]) @ [1, 1, 1, 1]).tolist()
    [2.0, 3.0, 4.0, 1.0]
    >>> translation([1, 2])
    Traceback (most recent call last):
        ...
    ValueError: q must have shape (3,), got shape (2,)
    """
    T = np.eye(4)
    T[:3, 3] = as_vector(q, 3, "q")
    return T


def inverse_transform(T: ArrayLike, tol: float = ROTATION_TOL) -> np.ndarray:
    """The inverse of a homogeneous transform, [[R^T, -R^T p], [0, 1]] (Craig eq. 2.45).

    This uses the structure of ``T`` instead of a general matrix inverse:
    it is cheaper, and the result is exactly homogeneous.  The old name
    ``inverse`` still works; the new one does not read like the module
    :mod:`robolib.inverse` (inverse kinematics).

    Parameters
    ----------
    T : array_like, shape (4, 4)
        ^A_B T, a homogeneous transform (translation in m).
    tol : float, optional
        Tolerance on the last row and on the orthonormality of the rotation
        block.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ^B_A T = (^A_B T)^-1, translation in the units of ``T`` (m).

    Raises
    ------
    TypeError
        If ``T`` is not numeric.
    ValueError
        If ``T`` is not 4 x 4 and finite, its last row is not (0, 0, 0, 1)
        within ``tol``, or its rotation block is not a proper rotation within
        ``tol``.

    Examples
    --------
    >>> inverse_transform(transform(rotz(np.pi / 2), [1, 0, 0])).round(3) + 0.0  # + 0.0 turns -0 into 0
    array([[ 0.,  1.,  0.,  0.],
           [-1.,  0.,  0.,  1.],
           [ 0.,  0.,  1.,  0.],
           [ 0.,  0.,  0.,  1.]])
    >>> T = transform(rotx(0.3) @ rotz(1.1), [0.2, -1.0, 0.5])
    >>> bool(np.allclose(inverse_transform(T) @ T, np.eye(4), atol=1e-12, rtol=0))
    True
    """
    T = as_transform(T, "T", tol)
    R, p = T[:3, :3], T[:3, 3]
    Ti = np.eye(4)
    Ti[:3, :3] = R.T
    Ti[:3, 3] = -R.T @ p
    return Ti


#: The name the notebooks and GUIDE.md use; kept working.
inverse = inverse_transform


def transform_point(T: ArrayLike, P: ArrayLike, tol: float = ROTATION_TOL) -> np.ndarray:
    """Map a position vector: ^A P = ^A_B T ^B P (Craig eq. 2.18).

    Parameters
    ----------
    T : array_like, shape (4, 4)
        ^A_B T, a homogeneous transform (translation in m).
    P : array_like, shape (3,)
        ^B P, the point in {B}, m.
    tol : float, optional
        Tolerance on the homogeneity and orthonormality of ``T``.

    Returns
    -------
    numpy.ndarray, shape (3,)
        ^A P = ^A_B R ^B P + ^A P_BORG, m.

    Raises
    ------
    TypeError
        If ``T`` or ``P`` is not numeric.
    ValueError
        If ``T`` is not a valid homogeneous transform within ``tol``, or ``P``
        does not have shape (3,) or is not finite.

    Examples
    --------
    {B} is turned 90 degrees about Z and moved 1 m along X; B's x axis
    points along A's y axis:

    >>> T_A_B = transform(rotz(np.pi / 2), [1, 0, 0])
    >>> transform_point(T_A_B, [1, 0, 0]).round(12).tolist()
    [1.0, 1.0, 0.0]

    The notes' general-mapping example, ^A_B R = Rz(30 deg),
    ^A P_BORG = (1, 3, 4) m, ^B P = (1, 2, 3) m:

    >>> transform_point(transform(rotz(np.radians(30)), [1, 3, 4]), [1, 2, 3]).round(3).tolist()
    [0.866, 5.232, 7.0]
    """
    T = as_transform(T, "T", tol)
    return T[:3, :3] @ as_vector(P, 3, "P") + T[:3, 3]


def rotate_vector(R: ArrayLike, v: ArrayLike, tol: float = ROTATION_TOL) -> np.ndarray:
    """Map a free vector (velocity, force, moment): ^A V = ^A_B R ^B V (Craig eq. 2.93-2.94).

    A 4 x 4 transform is accepted too; only its rotation block acts, because a
    free vector does not depend on where the origin is.

    Parameters
    ----------
    R : array_like, shape (3, 3) or (4, 4)
        ^A_B R, or a homogeneous transform ^A_B T whose translation is ignored.
    v : array_like, shape (3,)
        ^B V, the vector in {B} (any units: m/s, N, N m, ...).
    tol : float, optional
        Orthonormality (and, for a transform, homogeneity) tolerance.

    Returns
    -------
    numpy.ndarray, shape (3,)
        ^A V, in the units of ``v``.

    Raises
    ------
    TypeError
        If ``R`` or ``v`` is not numeric.
    ValueError
        If ``R`` is neither a proper rotation nor a homogeneous transform
        within ``tol`` (wrong shape or non-finite included), or ``v`` does not
        have shape (3,) or is not finite.

    Examples
    --------
    The translation of ``T`` does not move a free vector:

    >>> T_A_B = transform(rotz(np.pi / 2), [5, 5, 5])
    >>> (rotate_vector(T_A_B, [1, 0, 0]).round(12) + 0.0).tolist()
    [0.0, 1.0, 0.0]
    """
    M = as_float_array(R, "R")
    R = as_transform(M, "T", tol)[:3, :3] if M.shape == (4, 4) else as_rotation(M, "R", tol)
    return R @ as_vector(v, 3, "v")


def fixed_xyz(gamma: float, beta: float, alpha: float) -> np.ndarray:
    """X-Y-Z fixed angles: R = Rz(alpha) Ry(beta) Rx(gamma) (Craig eq. 2.64).

    Start with {B} coincident with {A}; turn {B} by ``gamma`` about X_A, then
    by ``beta`` about Y_A, then by ``alpha`` about Z_A, all axes of the fixed
    frame {A}.  The arguments come in the order the rotations are applied.

    Parameters
    ----------
    gamma : float
        First rotation, about the fixed X axis, rad.
    beta : float
        Second rotation, about the fixed Y axis, rad.
    alpha : float
        Third rotation, about the fixed Z axis, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ^A_B R_XYZ(gamma, beta, alpha).

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is NaN or infinite.

    See Also
    --------
    to_fixed_xyz : the inverse (Craig eq. 2.66-2.67).
    euler_zyx : the same matrix, the angles in the opposite order.

    Notes
    -----
    X-Y-Z fixed angles and Z-Y-X Euler angles are the same rotation:
    ``fixed_xyz(gamma, beta, alpha) == euler_zyx(alpha, beta, gamma)``
    (Craig eq. 2.64 and eq. 2.71 give the same matrix).  Three turns about
    fixed (extrinsic) axes x, y, z equal three turns about moving (intrinsic)
    axes z, y', x'' taken in the opposite order.

    Other texts and libraries name and order these angles differently:

    * "roll, pitch, yaw": in the aerospace sense (ROS ``setRPY``, scipy),
      roll = ``gamma`` about x, pitch = ``beta`` about y, yaw = ``alpha``
      about z, and R = Rz(yaw) Ry(pitch) Rx(roll) is this matrix.  Some
      robotics texts attach the names roll and yaw to the other two axes;
      compare the axes, not the names.
    * scipy: ``Rotation.from_euler("xyz", [gamma, beta, alpha])`` (lower case
      means extrinsic), which equals ``from_euler("ZYX", [alpha, beta, gamma])``.
    * Many texts write the angle vector as (alpha, beta, gamma) or
      (phi, theta, psi) with the z angle first; robolib's ``fixed_xyz`` takes
      the x angle first, as Craig writes R_XYZ(gamma, beta, alpha).

    Examples
    --------
    >>> R = fixed_xyz(0.3, 0.2, 0.1)
    >>> bool(np.allclose(R, rotz(0.1) @ roty(0.2) @ rotx(0.3), rtol=0))
    True
    >>> bool(np.allclose(R, euler_zyx(0.1, 0.2, 0.3), rtol=0))
    True
    """
    return rotz(alpha) @ roty(beta) @ rotx(gamma)


def to_fixed_xyz(R: ArrayLike, tol: float = ROTATION_TOL) -> tuple[float, float, float]:
    """The X-Y-Z fixed angles ``(gamma, beta, alpha)`` of ``R`` (Craig eq. 2.66-2.67).

    beta is in [-pi/2, pi/2].  At beta = +-90 degrees (gimbal lock) only
    alpha -+ gamma is determined; Craig's convention sets alpha = 0 and
    gamma = +-atan2(r12, r22).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix ^A_B R.
    tol : float, optional
        Orthonormality tolerance on ``|R R^T - I|``.

    Returns
    -------
    gamma : float
        Rotation about X, rad, in [-pi, pi].
    beta : float
        Rotation about Y, rad, in [-pi/2, pi/2] (the positive square root in
        Craig eq. 2.66; the other solution has beta in [pi/2, 3 pi/2]).
    alpha : float
        Rotation about Z, rad, in [-pi, pi]; 0 at gimbal lock.

    Raises
    ------
    TypeError
        If ``R`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within ``tol``.

    Notes
    -----
    Gimbal lock is declared when cos(beta) < ``GIMBAL_TOL`` (1e-12).  At
    beta = +90 degrees, R depends only on gamma - alpha; at beta = -90 degrees
    only on gamma + alpha.  Setting alpha = 0 puts all of it into gamma, and
    the returned angles still reproduce R.

    Examples
    --------
    Away from the singularity the angles come back:

    >>> [round(x, 12) for x in to_fixed_xyz(fixed_xyz(0.3, 0.2, 0.1))]
    [0.3, 0.2, 0.1]

    Gimbal lock at beta = +90 degrees: gamma = 30 and alpha = 10 degrees give
    the same R as gamma = 20 and alpha = 0 degrees, and only gamma - alpha =
    20 degrees comes back:

    >>> R = fixed_xyz(np.radians(30), np.radians(90), np.radians(10))
    >>> gamma, beta, alpha = to_fixed_xyz(R)
    >>> print(f"{np.degrees(gamma):.6f} {np.degrees(beta):.6f} {np.degrees(alpha) + 0.0:.6f}")
    20.000000 90.000000 0.000000
    >>> bool(np.allclose(fixed_xyz(gamma, beta, alpha), R, atol=1e-12, rtol=0))
    True

    At beta = -90 degrees only gamma + alpha = 40 degrees is determined:

    >>> R = fixed_xyz(np.radians(30), np.radians(-90), np.radians(10))
    >>> gamma, beta, alpha = to_fixed_xyz(R)
    >>> print(f"{np.degrees(gamma):.6f} {np.degrees(beta):.6f} {np.degrees(alpha) + 0.0:.6f}")
    40.000000 -90.000000 0.000000
    >>> bool(np.allclose(fixed_xyz(gamma, beta, alpha), R, atol=1e-12, rtol=0))
    True
    """
    R = as_rotation(R, "R", tol)
    cb = np.hypot(R[0, 0], R[1, 0])
    beta = np.arctan2(-R[2, 0], cb)
    # gamma is not read from r32, r33: near the lock those are of size
    # cos(beta) and give gamma to only ~1e-16 / cos(beta).  The upper right
    # block gives gamma - alpha (beta >= 0) or gamma + alpha (beta < 0) to
    # full precision at every beta:
    #   r12 - r23 = (1 + sin b) sin(g - a),  r13 + r22 = (1 + sin b) cos(g - a)
    #   r12 + r23 = (sin b - 1) sin(g + a),  r22 - r13 = (1 - sin b) cos(g + a)
    alpha = 0.0 if cb < GIMBAL_TOL else np.arctan2(R[1, 0], R[0, 0])
    if beta >= 0:
        gamma = alpha + np.arctan2(R[0, 1] - R[1, 2], R[0, 2] + R[1, 1])
    else:
        gamma = np.arctan2(-(R[0, 1] + R[1, 2]), R[1, 1] - R[0, 2]) - alpha
    return wrap_angle(float(gamma), check=False), float(beta), float(alpha)


def euler_zyx(alpha: float, beta: float, gamma: float) -> np.ndarray:
    """Z-Y'-X'' Euler angles: R = Rz(alpha) Ry(beta) Rx(gamma) (Craig eq. 2.70-2.71).

    The same matrix as X-Y-Z fixed angles with the angles in reverse order.

    Start with {B} coincident with {A}; turn {B} by ``alpha`` about Z_B, then
    by ``beta`` about the new Y_B, then by ``gamma`` about the new X_B (each
    rotation about an axis of the moving frame).

    Parameters
    ----------
    alpha : float
        First rotation, about Z, rad.
    beta : float
        Second rotation, about the rotated Y', rad.
    gamma : float
        Third rotation, about the twice-rotated X'', rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ^A_B R_Z'Y'X'(alpha, beta, gamma).

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is NaN or infinite.

    See Also
    --------
    fixed_xyz : the same matrix; ``euler_zyx(a, b, g) == fixed_xyz(g, b, a)``.
    to_euler_zyx : the inverse.

    Notes
    -----
    Craig eq. 2.71 (Z-Y-X Euler angles) is the same matrix as eq. 2.64 (X-Y-Z
    fixed angles): turns about moving (intrinsic) axes z, y', x'' equal turns
    about fixed (extrinsic) axes x, y, z in the opposite order.  This is the
    aerospace yaw-pitch-roll sequence (alpha = yaw, beta = pitch, gamma =
    roll) and scipy's ``Rotation.from_euler("ZYX", [alpha, beta, gamma])``
    (upper case means intrinsic).  See :func:`fixed_xyz` for other names.

    Examples
    --------
    >>> bool(np.allclose(euler_zyx(0.1, 0.2, 0.3), fixed_xyz(0.3, 0.2, 0.1), rtol=0))
    True

    Rotating about the moving axes: after a quarter turn about Z the moving
    X axis points along the fixed Y, and a quarter turn about it takes the
    moving Z onto the fixed X (the third column of R is Z_B in {A}):

    >>> (euler_zyx(np.pi / 2, 0.0, np.pi / 2)[:, 2].round(12) + 0.0).tolist()
    [1.0, 0.0, 0.0]
    """
    return fixed_xyz(gamma, beta, alpha)


def to_euler_zyx(R: ArrayLike, tol: float = ROTATION_TOL) -> tuple[float, float, float]:
    """The Z-Y-X Euler angles ``(alpha, beta, gamma)`` of ``R`` (same branch as :func:`to_fixed_xyz`).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix ^A_B R.
    tol : float, optional
        Orthonormality tolerance on ``|R R^T - I|``.

    Returns
    -------
    alpha : float
        Rotation about Z, rad, in [-pi, pi]; 0 at gimbal lock.
    beta : float
        Rotation about Y', rad, in [-pi/2, pi/2].
    gamma : float
        Rotation about X'', rad, in [-pi, pi].

    Raises
    ------
    TypeError
        If ``R`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within ``tol``.

    Notes
    -----
    The angles of :func:`to_fixed_xyz` in the opposite order (Craig eq. 2.71
    is eq. 2.64).  At beta = +-90 degrees (gimbal lock, cos(beta) <
    ``GIMBAL_TOL``) only gamma -+ alpha is determined; alpha = 0 is returned.

    Examples
    --------
    >>> [round(x, 12) for x in to_euler_zyx(euler_zyx(0.1, 0.2, 0.3))]
    [0.1, 0.2, 0.3]

    Gimbal lock at beta = +90 degrees: only gamma - alpha = 20 degrees is
    determined, and the angles returned still reproduce R:

    >>> R = euler_zyx(np.radians(10), np.radians(90), np.radians(30))
    >>> alpha, beta, gamma = to_euler_zyx(R)
    >>> print(f"{np.degrees(alpha) + 0.0:.6f} {np.degrees(beta):.6f} {np.degrees(gamma):.6f}")
    0.000000 90.000000 20.000000
    >>> bool(np.allclose(euler_zyx(alpha, beta, gamma), R, atol=1e-12, rtol=0))
    True
    """
    gamma, beta, alpha = to_fixed_xyz(R, tol)
    return alpha, beta, gamma


def euler_zyz(alpha: float, beta: float, gamma: float) -> np.ndarray:
    """Z-Y'-Z'' Euler angles: R = Rz(alpha) Ry(beta) Rz(gamma) (Craig eq. 2.72).

    Turn {B} by ``alpha`` about Z_B, then by ``beta`` about the new Y_B, then
    by ``gamma`` about the new Z_B.

    Parameters
    ----------
    alpha : float
        First rotation, about Z, rad.
    beta : float
        Second rotation, about the rotated Y', rad.
    gamma : float
        Third rotation, about the twice-rotated Z'', rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ^A_B R_Z'Y'Z'(alpha, beta, gamma).

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is NaN or infinite.

    See Also
    --------
    to_euler_zyz : the inverse (Craig eq. 2.74-2.75).

    Notes
    -----
    This is scipy's ``Rotation.from_euler("ZYZ", [alpha, beta, gamma])``.
    Classical mechanics often uses Z-X-Z Euler angles instead (rotate about
    the new X, not Y, in the middle); those are a different angle set.

    Examples
    --------
    >>> R = euler_zyz(0.1, 0.2, 0.3)
    >>> bool(np.allclose(R, rotz(0.1) @ roty(0.2) @ rotz(0.3), rtol=0))
    True
    """
    return rotz(alpha) @ roty(beta) @ rotz(gamma)


def to_euler_zyz(R: ArrayLike, tol: float = ROTATION_TOL) -> tuple[float, float, float]:
    """The Z-Y-Z Euler angles ``(alpha, beta, gamma)`` of ``R`` (Craig eq. 2.74-2.75).

    beta is in [0, pi].  At beta = 0 or pi (gimbal lock) Craig's convention
    sets alpha = 0 and gamma = atan2(-r12, r11), or atan2(r12, -r11) at pi.

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix ^A_B R.
    tol : float, optional
        Orthonormality tolerance on ``|R R^T - I|``.

    Returns
    -------
    alpha : float
        First rotation, about Z, rad, in [-pi, pi]; 0 at gimbal lock.
    beta : float
        Second rotation, about Y', rad, in [0, pi] (the positive square root
        in Craig eq. 2.74; the other solution has beta in [-pi, 0]).
    gamma : float
        Third rotation, about Z'', rad, in [-pi, pi].

    Raises
    ------
    TypeError
        If ``R`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within ``tol``.

    Notes
    -----
    Gimbal lock is declared when sin(beta) < ``GIMBAL_TOL`` (1e-12).  At
    beta = 0 the first and last axes coincide and R depends only on
    alpha + gamma; at beta = pi they are opposite and R depends only on
    gamma - alpha.  Setting alpha = 0 puts all of it into gamma, and the
    returned angles still reproduce R.

    Examples
    --------
    >>> [round(x, 12) for x in to_euler_zyz(euler_zyz(0.1, 0.2, 0.3))]
    [0.1, 0.2, 0.3]

    Gimbal lock at beta = 0: alpha = 30 and gamma = 10 degrees come back as
    alpha = 0, gamma = alpha + gamma = 40 degrees, the same R:

    >>> R = euler_zyz(np.radians(30), 0.0, np.radians(10))
    >>> alpha, beta, gamma = to_euler_zyz(R)
    >>> print(f"{np.degrees(alpha) + 0.0:.6f} {np.degrees(beta) + 0.0:.6f} {np.degrees(gamma):.6f}")
    0.000000 0.000000 40.000000
    >>> bool(np.allclose(euler_zyz(alpha, beta, gamma), R, atol=1e-12, rtol=0))
    True

    At beta = 180 degrees only gamma - alpha = -20 degrees is determined:

    >>> R = euler_zyz(np.radians(30), np.pi, np.radians(10))
    >>> alpha, beta, gamma = to_euler_zyz(R)
    >>> print(f"{np.degrees(alpha) + 0.0:.6f} {np.degrees(beta):.6f} {np.degrees(gamma):.6f}")
    0.000000 180.000000 -20.000000
    >>> bool(np.allclose(euler_zyz(alpha, beta, gamma), R, atol=1e-12, rtol=0))
    True
    """
    R = as_rotation(R, "R", tol)
    sb = np.hypot(R[2, 0], R[2, 1])
    beta = np.arctan2(sb, R[2, 2])
    # gamma is not read from r31, r32: near the lock those are of size
    # sin(beta) and give gamma to only ~1e-16 / sin(beta).  The upper 2 x 2
    # block gives alpha + gamma (beta <= pi/2) or gamma - alpha (beta > pi/2)
    # to full precision at every beta:
    #   r21 - r12 = (1 + cos b) sin(a + g),  r11 + r22 = (1 + cos b) cos(a + g)
    #   r12 + r21 = (cos b - 1) sin(a - g),  r22 - r11 = (1 - cos b) cos(a - g)
    alpha = 0.0 if sb < GIMBAL_TOL else np.arctan2(R[1, 2], R[0, 2])
    if R[2, 2] >= 0:
        gamma = np.arctan2(R[1, 0] - R[0, 1], R[0, 0] + R[1, 1]) - alpha
    else:
        gamma = alpha - np.arctan2(-(R[0, 1] + R[1, 0]), R[1, 1] - R[0, 0])
    return float(alpha), float(beta), wrap_angle(float(gamma), check=False)


def cayley(s: ArrayLike) -> np.ndarray:
    """Cayley's formula: R = (I - S)^-1 (I + S), S = skew(s) (Craig eq. 2.56-2.58).

    Every 3-vector ``s`` gives a rotation; its angle is 2 atan(|s|) about s.
    It is computed as I + 2 (S + S^2) / (1 + |s|^2), the same matrix written
    with basic arithmetic only, so that it is the same to the last bit on
    every machine.

    Parameters
    ----------
    s : array_like, shape (3,)
        Cayley (Rodrigues) parameters, dimensionless: s = tan(theta/2) k.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The proper rotation matrix R.

    Raises
    ------
    TypeError
        If ``s`` is not numeric.
    ValueError
        If ``s`` does not have shape (3,) or is not finite.

    See Also
    --------
    to_cayley : the inverse map.

    Examples
    --------
    |s| = 1 is a quarter turn, since 2 atan(1) = 90 degrees:

    >>> (cayley([0, 0, 1]).round(12) + 0.0).tolist()
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    S = skew(s)
    s = np.asarray(s, dtype=float)
    # (I - S)^-1 (I + S) = I + 2 (S + S S) / (1 + s.s), with S S = s s^T - (s.s) I: written with
    # +, -, * and / only (no BLAS, no solver), so that the result is the same to the last bit everywhere
    ss = s[0] * s[0] + s[1] * s[1] + s[2] * s[2]
    return np.eye(3) + 2.0 / (1.0 + ss) * (S + (np.outer(s, s) - ss * np.eye(3)))


def to_cayley(R: ArrayLike, tol: float = ROTATION_TOL) -> np.ndarray:
    """The vector ``s`` with ``cayley(s) == R``: S = (R - I)(R + I)^-1.

    Cayley's parameters are tan(theta/2) k, so they do not exist for a half
    turn (theta = pi), where R + I is singular: that raises ``ValueError``.

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix.
    tol : float, optional
        Orthonormality tolerance on ``|R R^T - I|``.

    Returns
    -------
    numpy.ndarray, shape (3,)
        s = tan(theta/2) k, dimensionless, computed from
        :func:`to_angle_axis` (so it stays accurate near theta = 0).

    Raises
    ------
    TypeError
        If ``R`` is not numeric.
    ValueError
        If ``R`` is not a 3 x 3 finite proper rotation within ``tol``, or if
        it is a half turn (pi - theta < 1e-9, where |s| would exceed 2e9).

    See Also
    --------
    cayley : the forward map (Craig eq. 2.58).

    Examples
    --------
    The round trip gives ``s`` back:

    >>> s = [0.1, -0.2, 0.3]
    >>> to_cayley(cayley(s)).round(12).tolist()
    [0.1, -0.2, 0.3]

    A quarter turn about Z has s = tan(45 deg) z = (0, 0, 1):

    >>> (to_cayley(rotz(np.pi / 2)).round(12) + 0.0).tolist()
    [0.0, 0.0, 1.0]

    A half turn has no Cayley parameters:

    >>> to_cayley(rotx(np.pi))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: R is a half turn (theta = 3.14159265359); it has no Cayley parameters ...
    """
    R = as_rotation(R, "R", tol)
    k, theta = to_angle_axis(R, tol)
    if np.pi - theta < 1e-9:
        raise ValueError(
            f"R is a half turn (theta = {theta:.12g}); it has no Cayley parameters (tan(theta/2) is infinite)"
        )
    return np.tan(theta / 2.0) * k
