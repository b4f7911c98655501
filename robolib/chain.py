"""The pieces of a serial chain that several chapters' modules share.

:mod:`robolib.kinematics`, :mod:`robolib.velocity` and :mod:`robolib.dynamics`
all walk the chain link by link with the same ingredients: the link transform
of Craig eq. 3.6 for a batch of configurations, and cross products and
rotations of batches of 3-vectors.  They live here, once, under public names,
so that no module reaches into another's private ones.

These are internal building blocks: they do not validate their input (the
public functions that call them have), and they work on batches, ``q2`` of
shape (m, n).

Two faster twins of eq. 3.6 are kept for a single configuration on Python
floats, where numpy's per-call overhead dominates (``bench/bench_kinematics.py``
and ``bench/bench_dynamics.py``): ``kinematics._single_frames`` and
``dynamics._link_terms``.  ``tests/test_chain.py`` proves every one of them
equal to :func:`link_transforms` on random arms.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

if TYPE_CHECKING:
    from .kinematics import SerialArm

__all__ = ["link_transforms", "link_rotations_origins", "cross", "rotate", "rotate_transposed", "outward_velocities"]


def link_transforms(alpha: ArrayLike, a: ArrayLike, d: ArrayLike, theta: ArrayLike) -> np.ndarray:
    """^{i-1}_i T for arrays of ``d`` and ``theta`` of shape (m,): shape (m, 4, 4) (Craig eq. 3.6).

    ``alpha`` and ``a`` may be numbers or arrays of the same shape.  Entries
    that are -0.0 (from -sin(0) d) are returned as 0.0, so printed matrices show
    no negative zeros.

    Parameters
    ----------
    alpha : float or array_like, shape (m,)
        Link twist alpha_{i-1}, rad.
    a : float or array_like, shape (m,)
        Link length a_{i-1}, m.
    d : float or array_like, shape (m,)
        Link offset d_i, m.
    theta : array_like, shape (m,)
        Joint angle theta_i, rad.  The result has theta's shape plus (4, 4):
        a number gives a single (4, 4) matrix.

    Returns
    -------
    numpy.ndarray, shape (m, 4, 4)
        ^{i-1}_i T = R_X(alpha) D_X(a) R_Z(theta) D_Z(d); lengths in m.

    Warnings
    --------
    This is Craig's modified (proximal) DH convention, rows (alpha_{i-1},
    a_{i-1}, d_i, theta_i), twist and length before the joint.  The standard
    (distal) DH of Denavit-Hartenberg, Spong et al. and many toolboxes,
    R_Z(theta) D_Z(d) D_X(a) R_X(alpha), puts the frames elsewhere: a table
    written for one does not give the same arm in the other.

    Notes
    -----
    It raises nothing of its own: the inputs are not validated (its callers
    have done so), and a non-numeric or mis-shaped input fails inside numpy.

    Examples
    --------
    >>> link_transforms(0.0, 0.1, np.array([0.0]), np.array([np.pi / 2]))[0].round(3)
    array([[ 0. , -1. ,  0. ,  0.1],
           [ 1. ,  0. ,  0. ,  0. ],
           [ 0. ,  0. ,  1. ,  0. ],
           [ 0. ,  0. ,  0. ,  1. ]])
    """
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    T = np.zeros(np.shape(theta) + (4, 4))
    T[..., 0, 0] = ct
    T[..., 0, 1] = -st
    T[..., 0, 3] = a
    T[..., 1, 0] = st * ca
    T[..., 1, 1] = ct * ca
    T[..., 1, 2] = -sa
    T[..., 1, 3] = -sa * d
    T[..., 2, 0] = st * sa
    T[..., 2, 1] = ct * sa
    T[..., 2, 2] = ca
    T[..., 2, 3] = ca * d
    T[..., 3, 3] = 1.0
    T += 0.0  # no negative zeros (-sin(0) * d) in printed matrices
    return T


def link_rotations_origins(arm: SerialArm, q2: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each link's ^{i-1}_i R (m, 3, 3) and ^{i-1}P_i (m, 3) for a batch ``q2`` (m, n): eq. 3.6 split.

    Joint i's value is added to theta_i (revolute) or d_i (prismatic) of the
    link's DH row (modified DH, as :func:`link_transforms`).

    Parameters
    ----------
    arm : SerialArm
        The arm.
    q2 : numpy.ndarray, shape (m, n)
        A batch of joint values, rad (revolute) or m (prismatic); not validated.

    Returns
    -------
    list of n tuples (R, P)
        R of shape (m, 3, 3), the rotation ^{i-1}_i R, and P of shape (m, 3),
        ^{i-1}P_i in m, for i = 1..n.

    Notes
    -----
    It raises nothing of its own: ``arm`` and ``q2`` are not validated, so a
    wrong shape fails inside numpy (IndexError or ValueError).

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> (R1, P1), (R2, P2) = link_rotations_origins(planar_2link(1.0, 0.5), np.array([[0.0, np.pi / 2]]))
    >>> P2[0].tolist(), R2[0, :2, :2].round(6).tolist()
    ([1.0, 0.0, 0.0], [[0.0, -1.0], [1.0, 0.0]])
    """
    m = q2.shape[0]
    out = []
    for i, link in enumerate(arm.links):
        if link.is_revolute:
            theta, d = link.theta + q2[:, i], np.full(m, link.d)
        else:
            theta, d = np.full(m, link.theta), link.d + q2[:, i]
        T = link_transforms(link.alpha, link.a, d, theta)
        out.append((T[:, :3, :3], T[:, :3, 3]))
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (..., 3) arrays; cheaper than ``np.cross`` for small batches.

    Parameters
    ----------
    a, b : numpy.ndarray, shape (..., 3)
        Vectors, any units; their leading shapes must broadcast.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        a x b, in the product of the units.

    Notes
    -----
    It raises nothing of its own: a last axis shorter than 3 fails with
    numpy's IndexError.

    Examples
    --------
    x cross y is z:

    >>> cross(np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])).tolist()
    [0.0, 0.0, 1.0]
    """
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def rotate(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """R v for a batch: R (m, 3, 3), v (m, 3) gives (m, 3).

    Parameters
    ----------
    R : numpy.ndarray, shape (m, 3, 3)
        Rotation matrices ^A_B R; not checked for orthonormality.
    v : numpy.ndarray, shape (m, 3)
        Vectors described in {B}, any units.

    Returns
    -------
    numpy.ndarray, shape (m, 3)
        The same vectors described in {A}.

    Notes
    -----
    It raises nothing of its own: mismatched shapes fail in ``numpy.einsum``
    (ValueError).

    Examples
    --------
    >>> rotate(np.eye(3)[None], np.array([[1.0, 2.0, 3.0]])).tolist()
    [[1.0, 2.0, 3.0]]
    """
    return np.einsum("mij,mj->mi", R, v)


def rotate_transposed(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """R^T v for a batch: R (m, 3, 3), v (m, 3) gives (m, 3), the vector described in the child frame.

    Parameters
    ----------
    R : numpy.ndarray, shape (m, 3, 3)
        Rotation matrices ^A_B R; not checked for orthonormality.
    v : numpy.ndarray, shape (m, 3)
        Vectors described in {A}, any units.

    Returns
    -------
    numpy.ndarray, shape (m, 3)
        The same vectors described in {B}: ^B_A R v = R^T v.

    Notes
    -----
    It raises nothing of its own: mismatched shapes fail in ``numpy.einsum``
    (ValueError).

    Examples
    --------
    >>> R = np.array([[[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]])  # Rz(90 deg)
    >>> rotate_transposed(R, np.array([[0.0, 1.0, 0.0]])).tolist()
    [[1.0, 0.0, 0.0]]
    """
    return np.einsum("mji,mj->mi", R, v)


def outward_velocities(
    arm: SerialArm, q2: np.ndarray, qd2: np.ndarray
) -> tuple[np.ndarray, np.ndarray, list[tuple[np.ndarray, np.ndarray]]]:
    """The outward velocity iteration for a batch (Craig eq. 5.45-5.49).

    Returns ``omega`` and ``v`` of shape (m, n, 3), each link's in its own
    frame, and the per-link (R, P) of :func:`link_rotations_origins` it used.

    Parameters
    ----------
    arm : SerialArm
        The arm.
    q2 : numpy.ndarray, shape (m, n)
        A batch of joint values, rad or m; not validated.
    qd2 : numpy.ndarray, shape (m, n)
        Joint rates, rad/s or m/s; not validated.

    Returns
    -------
    omega : numpy.ndarray, shape (m, n, 3)
        ^i omega_i, rad/s, of the frame {i} of each link i = 1..n.
    v : numpy.ndarray, shape (m, n, 3)
        ^i v_i, the velocity of the origin of {i}, m/s.
    frames : list of n tuples (R, P)
        The link rotations and origins of :func:`link_rotations_origins`.

    Notes
    -----
    It raises nothing of its own: wrong shapes fail inside numpy.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> w, v, _ = outward_velocities(planar_2link(1.0, 1.0), np.zeros((1, 2)), np.array([[1.0, 0.0]]))
    >>> w[0, 1].tolist(), v[0, 1].tolist()   # link 2 turns with joint 1; its origin moves at 1 m/s along y
    ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0])
    """
    m = q2.shape[0]
    Ts = link_rotations_origins(arm, q2)
    w = np.zeros((m, 3))
    v = np.zeros((m, 3))
    omegas, vs = [], []
    for i, (link, (R, P)) in enumerate(zip(arm.links, Ts)):
        v = rotate_transposed(R, v + cross(w, P))  # (5.47), (5.49) first term
        w = rotate_transposed(R, w)  # (5.45), (5.48) first term
        if link.is_revolute:
            w = w.copy()
            w[:, 2] += qd2[:, i]
        else:
            v = v.copy()
            v[:, 2] += qd2[:, i]
        omegas.append(w)
        vs.append(v)
    return np.stack(omegas, axis=1), np.stack(vs, axis=1), Ts
