"""Velocities, Jacobians and static forces (Craig, Chapter 5).

Conventions (GUIDE section 3):

* ``omega_i`` and ``v_i`` are the angular velocity of link *i* and the linear
  velocity of the origin of frame {i}, both expressed in frame {i}
  (Craig's ^i omega_i and ^i v_i).
* A Jacobian is 6 x n with the **linear rows first**: ``J @ qd`` is
  ``(v, omega)`` of the tool point.  When the arm has a tool frame the point
  is the tool frame's origin, otherwise the origin of frame {N}.  (Lynch and
  Park's *Modern Robotics* put omega first; see :func:`jacobian`.)
* ``f_tip`` and ``n_tip`` are the force and moment that the hand exerts on
  the environment, applied at the tool frame's origin and expressed in the
  tool frame (frame {N} without a tool): Craig's f_{N+1} and n_{N+1}.

Everything is in SI units and radians.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_float_array, as_joint_array, as_positive, as_rotation, as_vector, check_arm, check_finite
from .chain import cross, link_rotations_origins, outward_velocities
from .kinematics import SerialArm, link_frames

__all__ = [
    "LinkVelocities",
    "propagate_velocities",
    "jacobian",
    "change_jacobian_frame",
    "manipulability",
    "velocity_ellipse",
    "force_ellipse",
    "Singularity",
    "singularity",
    "StaticForces",
    "static_torques",
]


def _joint_arrays(arm, q, qd, names=("q", "qd")):
    """Validate q and qd against each other: both (n,) or both (m, n)."""
    q2, batched = as_joint_array(q, arm.n, names[0])
    qd2, batched_d = as_joint_array(qd, arm.n, names[1])
    if q2.shape != qd2.shape or batched != batched_d:
        raise ValueError(f"{names[0]} and {names[1]} must have the same shape, got {np.shape(q)} and {np.shape(qd)}")
    return q2, qd2, batched


def _fmt_vec(v, digits=4):
    from .checks import fmt

    return fmt(v, digits)


@dataclass
class LinkVelocities:
    """The result of :func:`propagate_velocities`.

    ``omega[i - 1]`` and ``v[i - 1]`` are ^i omega_i and ^i v_i for link i =
    1..n; ``omega_tool`` and ``v_tool`` are those of the tool frame, in the
    tool frame, when the arm has one (else None); ``omega_0`` and ``v_0``
    are the same two vectors of the last frame expressed in the base frame
    ({T} if there is a tool, else {N}).

    Attributes
    ----------
    omega : numpy.ndarray, shape (n, 3)
        ^i omega_i, rad/s, row i - 1 for link i.
    v : numpy.ndarray, shape (n, 3)
        ^i v_i, the velocity of the origin of {i}, m/s, in {i}.
    omega_tool : numpy.ndarray, shape (3,), or None
        ^T omega_T, rad/s.
    v_tool : numpy.ndarray, shape (3,), or None
        ^T v_T, the velocity of the tool frame's origin, m/s, in {T}.
    omega_0 : numpy.ndarray, shape (3,)
        ^0 omega of the last frame, rad/s.
    v_0 : numpy.ndarray, shape (3,)
        ^0 v of the last frame's origin (the tool point), m/s.

    Examples
    --------
    Printed, one row per frame, as the notes tabulate it:

    >>> from robolib.models import planar_2link
    >>> propagate_velocities(planar_2link(1.0, 1.0), [0.0, np.pi / 2], [1.0, 0.0])
    frame        omega (rad/s)               v (m/s), each in that frame
    {1}          [0.0000, 0.0000, 1.0000]    [0.0000, 0.0000, 0.0000]
    {2}          [0.0000, 0.0000, 1.0000]    [1.0000, 0.0000, 0.0000]
    {T}          [0.0000, 0.0000, 1.0000]    [1.0000, 1.0000, 0.0000]
    hand, in {0} [0.0000, 0.0000, 1.0000]    [-1.0000, 1.0000, 0.0000]
    """

    omega: np.ndarray
    v: np.ndarray
    omega_tool: np.ndarray | None
    v_tool: np.ndarray | None
    omega_0: np.ndarray
    v_0: np.ndarray

    def rows(self) -> list[tuple[str, np.ndarray, np.ndarray]]:
        """(frame label, omega, v) rows, the way the notes tabulate the propagation.

        Returns
        -------
        list of (str, numpy.ndarray, numpy.ndarray)
            ``"{1}"`` .. ``"{n}"``, then ``"{T}"`` with a tool, then
            ``"hand, in {0}"``; omega in rad/s and v in m/s, each in the frame named.

        Examples
        --------
        >>> from robolib.models import planar_2link
        >>> rows = propagate_velocities(planar_2link(1.0, 1.0), [0.0, np.pi / 2], [1.0, 0.0]).rows()
        >>> [label for label, _, _ in rows], rows[-1][2].round(12).tolist()
        (['{1}', '{2}', '{T}', 'hand, in {0}'], [-1.0, 1.0, 0.0])
        """
        out = [(f"{{{i + 1}}}", self.omega[i], self.v[i]) for i in range(len(self.omega))]
        if self.omega_tool is not None:
            out.append(("{T}", self.omega_tool, self.v_tool))
        out.append(("hand, in {0}", self.omega_0, self.v_0))
        return out

    def __repr__(self) -> str:
        lines = [f"{'frame':<12} {'omega (rad/s)':<27} v (m/s), each in that frame"]
        for label, w, v in self.rows():
            lines.append(f"{label:<12} {_fmt_vec(w):<27} {_fmt_vec(v)}")
        return "\n".join(lines)

    def _repr_html_(self):
        body = "".join(
            f"<tr><td>{html.escape(label)}</td><td><code>{_fmt_vec(w)}</code></td>"
            f"<td><code>{_fmt_vec(v)}</code></td></tr>"
            for label, w, v in self.rows()
        )
        return (
            '<table class="robolib-velocities"><thead><tr><th>frame</th><th>&omega; (rad/s)</th>'
            f"<th>v (m/s)</th></tr></thead><tbody>{body}</tbody></table>"
        )


def propagate_velocities(arm: SerialArm, q: ArrayLike, qd: ArrayLike) -> LinkVelocities:
    """Propagate velocities outward from the base, link by link (Craig eq. 5.45-5.49).

    Revolute joint i+1:   ^{i+1}w_{i+1} = ^{i+1}_i R ^i w_i + qd_{i+1} ^{i+1}Z   (5.45)
                          ^{i+1}v_{i+1} = ^{i+1}_i R (^i v_i + ^i w_i x ^i P_{i+1})   (5.47)
    Prismatic joint i+1:  ^{i+1}w_{i+1} = ^{i+1}_i R ^i w_i   (5.48)
                          ^{i+1}v_{i+1} = ^{i+1}_i R (^i v_i + ^i w_i x ^i P_{i+1}) + qd_{i+1} ^{i+1}Z   (5.49)

    The base is at rest.  With a tool frame, one more step (with no joint)
    gives the tool's velocity.  ``q`` and ``qd`` have shape (n,); the result
    is a :class:`LinkVelocities` with a row per frame.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,)
        Joint values, rad (revolute) or m (prismatic).
    qd : array_like, shape (n,)
        Joint rates, rad/s or m/s.

    Returns
    -------
    LinkVelocities
        ^i omega_i (rad/s) and ^i v_i (m/s) of every link, of the tool, and of
        the last frame in {0}.

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`~robolib.kinematics.SerialArm`, or ``q`` or ``qd`` is not numeric.
    ValueError
        If ``q`` or ``qd`` does not have shape (n,) (a batch (m, n) is refused
        too), their shapes differ, or a value is not finite.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> lv = propagate_velocities(planar_2link(1.0, 1.0), [0.0, np.pi / 2], [1.0, 0.0])
    >>> lv.v_0.round(6).tolist()   # the tip, at (1, 1), moves along -x and +y
    [-1.0, 1.0, 0.0]

    The same numbers as the Jacobian times qd (Craig eq. 5.64), for any rates:

    >>> arm, q, qd = planar_2link(1.0, 1.0), [0.0, np.pi / 2], np.array([0.3, -0.7])
    >>> lv = propagate_velocities(arm, q, qd)
    >>> bool(np.allclose(jacobian(arm, q) @ qd, np.concatenate([lv.v_0, lv.omega_0]), rtol=0, atol=1e-12))
    True
    """
    check_arm(arm)
    q2, qd2, batched = _joint_arrays(arm, q, qd)
    if batched:
        raise ValueError(f"propagate_velocities takes one configuration, q of shape ({arm.n},); got shape {q2.shape}")
    omega, v, _ = outward_velocities(arm, q2, qd2)
    omega, v = omega[0], v[0]
    T_0_last = link_frames(arm, q2[0])[-1]
    w_last, v_last = omega[-1], v[-1]
    w_tool = v_tool = None
    if arm.tool is not None:
        R, P = arm.tool[:3, :3], arm.tool[:3, 3]
        v_tool = R.T @ (v_last + np.cross(w_last, P))
        w_tool = R.T @ w_last
        w_last, v_last = w_tool, v_tool
    R0 = T_0_last[:3, :3]
    return LinkVelocities(omega, v, w_tool, v_tool, R0 @ w_last, R0 @ v_last)


def jacobian(arm: SerialArm, q: ArrayLike, frame: str = "base", check: bool = True) -> np.ndarray:
    """The 6 x n Jacobian of the tool point, linear rows first (Craig eq. 5.64).

    Column i is, for a revolute joint, ``(z_i x (p_tool - p_i), z_i)`` and, for
    a prismatic joint, ``(z_i, 0)``, where z_i is joint i's axis and p_i the
    origin of frame {i}.  This is the velocity of the tool point and the
    angular velocity of the last link produced by a unit rate of joint i, the
    same numbers that propagating velocities with a unit qd_i gives.

    ``frame="base"`` expresses both in {0} (^0 J); ``frame="tool"`` in the tool
    frame, or in {N} when the arm has no tool (^N J, the form of eq. 5.66).
    ``q`` of shape (m, n) gives a batch of shape (m, 6, n).  ``check=False``
    skips validating ``arm`` and ``q``, for callers that already have.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,) or (m, n)
        Joint values, rad (revolute) or m (prismatic); one configuration or a
        batch of m.
    frame : {"base", "tool"}, optional
        The frame both halves are expressed in: {0}, or the tool frame ({N}
        without a tool).
    check : bool, optional
        True (the default) validates ``arm`` and ``q``.  False skips that, for
        callers that have already validated them (:func:`robolib.inverse.ik_numeric`'s
        loop); ``q`` must then be a finite float array of shape (n,) or (m, n),
        or the result is undefined.  ``frame`` is checked either way.

    Returns
    -------
    numpy.ndarray, shape (6, n) or (m, 6, n)
        Rows 0-2 map joint rates to the tool point's linear velocity (m/s per
        rad/s for a revolute column, dimensionless for a prismatic one); rows
        3-5 to the angular velocity (rad/s per rad/s, or zero).

    Raises
    ------
    TypeError
        With ``check=True``: if ``arm`` is not a :class:`~robolib.kinematics.SerialArm`
        or ``q`` is not numeric.
    ValueError
        If ``frame`` is not ``"base"`` or ``"tool"``; with ``check=True``, if
        ``q`` does not have shape (n,) or (m, n), or is not finite.

    Warnings
    --------
    robolib puts the **linear rows first**, ``J @ qd = (v, omega)``, as Craig
    does.  Lynch and Park (*Modern Robotics*) put **omega first** in both their
    space Jacobian J_s and body Jacobian J_b.  Their body Jacobian is about the
    origin of the end-effector frame and expressed in that frame, which is
    ``jacobian(arm, q, "tool")`` with the two row blocks swapped::

        J = jacobian(arm, q, "tool")
        J_b = np.vstack((J[3:], J[:3]))          # and back: J = np.vstack((J_b[3:], J_b[:3]))

    Their space Jacobian's linear part is the velocity of the body point at
    the base origin, not of the tool point, so it needs one more term besides
    the swap (p the tool point in {0}, ``skew`` from :mod:`robolib.transforms`)::

        J = jacobian(arm, q)
        J_s = np.vstack((J[3:], J[:3] + skew(p) @ J[3:]))

    Examples
    --------
    The two-link planar arm with unit links at theta2 = 90 degrees; the x-y
    rows, ``-(y_tip, y_tip - y_1)`` and ``(x_tip, x_tip - x_1)``:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0)
    >>> jacobian(arm, [0.0, np.pi / 2])[:2].round(6).tolist()
    [[-1.0, -1.0], [1.0, 0.0]]

    In the tool frame (Craig eq. 5.66's form), and for a batch:

    >>> (jacobian(arm, [0.0, np.pi / 2], "tool").round(6) + 0.0).tolist()
    [[1.0, 0.0], [1.0, 1.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [1.0, 1.0]]
    >>> jacobian(arm, np.zeros((4, 2))).shape
    (4, 6, 2)
    """
    if frame not in ("base", "tool"):
        raise ValueError(f'frame must be "base" or "tool", got {frame!r}')
    if check:
        check_arm(arm)
    q2, batched = as_joint_array(q, arm.n, check=check)
    if not batched:
        # One configuration: the columns on Python floats (numpy's per-call overhead dominates here).
        Ts = link_frames(arm, q2[0], check=False)
        F = Ts[:, :3, 2:].tolist()  # per frame: rows of (z, p)
        tx, ty, tz = (row[1] for row in F[-1])
        cols = []
        for i, link in enumerate(arm.links):
            (zx, px), (zy, py), (zz, pz) = F[i]
            if link.is_revolute:
                dx, dy, dz = tx - px, ty - py, tz - pz
                cols.append((zy * dz - zz * dy, zz * dx - zx * dz, zx * dy - zy * dx, zx, zy, zz))
            else:
                cols.append((zx, zy, zz, 0.0, 0.0, 0.0))
        J = np.array(cols).T
        if frame == "tool":
            Rt = Ts[-1, :3, :3].T
            J = np.vstack((Rt @ J[:3], Rt @ J[3:]))
        return J
    Ts = link_frames(arm, q2, check=False)  # (m, n[+1], 4, 4)
    p_tip = Ts[:, -1, :3, 3]
    z = Ts[:, : arm.n, :3, 2]
    p = Ts[:, : arm.n, :3, 3]
    J = np.zeros((q2.shape[0], 6, arm.n))
    rev = np.array([link.is_revolute for link in arm.links])
    lin = np.where(rev[None, :, None], cross(z, p_tip[:, None, :] - p), z)
    J[:, :3, :] = np.swapaxes(lin, 1, 2)
    J[:, 3:, :] = np.swapaxes(np.where(rev[None, :, None], z, 0.0), 1, 2)
    if frame == "tool":
        Rt = np.swapaxes(Ts[:, -1, :3, :3], 1, 2)  # R_T_0 = (R_0_T)^T
        J[:, :3, :] = Rt @ J[:, :3, :]
        J[:, 3:, :] = Rt @ J[:, 3:, :]
    return J


def change_jacobian_frame(J: ArrayLike, R_A_B: ArrayLike) -> np.ndarray:
    """^A J = [[R, 0], [0, R]] ^B J (Craig eq. 5.71), for a 6 x n Jacobian with linear rows first.

    ``R_A_B`` is frame {B} described in {A}.

    Parameters
    ----------
    J : array_like, shape (6, n)
        ^B J, linear rows first (units as :func:`jacobian`'s).
    R_A_B : array_like, shape (3, 3)
        ^A_B R, a rotation matrix (orthonormal within ``ROTATION_TOL``).

    Returns
    -------
    numpy.ndarray, shape (6, n)
        ^A J, in the same units.

    Raises
    ------
    TypeError
        If ``J`` or ``R_A_B`` is not numeric.
    ValueError
        If ``J`` does not have shape (6, n) or is not finite, or ``R_A_B`` is
        not a finite proper rotation.

    Examples
    --------
    The tool-frame Jacobian turned by ^0_T R is the base-frame one:

    >>> from robolib.models import planar_2link
    >>> arm, q = planar_2link(1.0, 1.0), [0.3, 1.1]
    >>> R_0_T = link_frames(arm, q)[-1][:3, :3]
    >>> bool(np.allclose(change_jacobian_frame(jacobian(arm, q, "tool"), R_0_T), jacobian(arm, q), rtol=0, atol=1e-12))
    True
    """
    J = as_float_array(J, "J")
    if J.ndim != 2 or J.shape[0] != 6:
        raise ValueError(f"J must have shape (6, n), linear rows first, got shape {J.shape}")
    check_finite(J, "J")
    R = as_rotation(R_A_B, "R_A_B")
    return np.vstack((R @ J[:3], R @ J[3:]))


def _as_jac(J):
    J = as_float_array(J, "J")
    if J.ndim != 2 or J.shape[0] < 1 or J.shape[1] < 1:
        raise ValueError(f"J must be a 2-D matrix (k, n), got shape {J.shape}")
    return check_finite(J, "J")


def manipulability(J: ArrayLike) -> float:
    """Yoshikawa's manipulability sqrt(det(J J^T)) of a k x n Jacobian (k <= n).

    It is the product of J's singular values, proportional to the area (or
    volume) of the velocity ellipse, and zero exactly at a singularity.  For a
    square J it equals |det J|.  Pass the rows that matter, e.g. ``J[:2]`` for
    the x-y velocity of a planar arm.

    Parameters
    ----------
    J : array_like, shape (k, n), k <= n
        A Jacobian or some of its rows.

    Returns
    -------
    float
        sqrt(det(J J^T)) >= 0, in the product of the rows' units (m^2 for
        the x-y rows of a planar arm with revolute joints).

    Raises
    ------
    TypeError
        If ``J`` is not numeric.
    ValueError
        If ``J`` is not a non-empty finite 2-D matrix, or has more rows than columns.

    Examples
    --------
    For the two-link planar arm, det J = l1 l2 sin(theta2) (Craig eq. 5.69),
    largest with the elbow at 90 degrees and zero stretched out:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0)
    >>> [round(manipulability(jacobian(arm, [0.3, t2])[:2]), 9) for t2 in (np.pi / 2, np.pi / 6, 0.0)]
    [1.0, 0.5, 0.0]
    """
    J = _as_jac(J)
    if J.shape[0] > J.shape[1]:
        raise ValueError(f"J must have no more rows than columns (k <= n), got shape {J.shape}; pass the rows you need")
    return float(np.prod(np.linalg.svd(J, compute_uv=False)))


def velocity_ellipse(J: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The ellipse (ellipsoid) of tool velocities J qd for unit joint rates |qd| = 1.

    Returns ``(radii, axes)``: the semi-axis lengths (J's singular values,
    largest first) and the unit directions as the columns of ``axes``.

    Parameters
    ----------
    J : array_like, shape (k, n)
        A Jacobian or some of its rows (``J[:2]`` for a planar arm's x-y velocity).

    Returns
    -------
    radii : numpy.ndarray, shape (min(k, n),)
        Semi-axis lengths, the tool speed per unit joint-rate norm (m/s per
        rad/s for linear rows of revolute joints), largest first.
    axes : numpy.ndarray, shape (k, min(k, n))
        Unit directions of the semi-axes, as columns; each sign is arbitrary.

    Raises
    ------
    TypeError
        If ``J`` is not numeric.
    ValueError
        If ``J`` is not a non-empty finite 2-D matrix.

    Examples
    --------
    Unit links at theta2 = 90 degrees: the radii are the golden ratio and
    its inverse, and their product is the manipulability, 1:

    >>> from robolib.models import planar_2link
    >>> radii, axes = velocity_ellipse(jacobian(planar_2link(1.0, 1.0), [0.0, np.pi / 2])[:2])
    >>> radii.round(6).tolist(), round(float(np.prod(radii)), 9)
    ([1.618034, 0.618034], 1.0)
    """
    U, s, _ = np.linalg.svd(_as_jac(J))
    return s, U[:, : len(s)]


def force_ellipse(J: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The ellipse of tip forces F that need unit joint torques |J^T F| = 1 (Craig eq. 5.96).

    Its semi-axes point along the same directions as the velocity ellipse's,
    with reciprocal lengths 1/sigma: the arm pushes hardest where it moves
    slowest.  At a singularity one radius is infinite (returned as ``inf``).

    Parameters
    ----------
    J : array_like, shape (k, n)
        A Jacobian or some of its rows.

    Returns
    -------
    radii : numpy.ndarray, shape (min(k, n),)
        Semi-axis lengths 1/sigma, force per unit joint-torque norm (N per
        N m for linear rows of revolute joints), smallest first; ``inf``
        where sigma <= 1e-12 max(1, sigma_max).
    axes : numpy.ndarray, shape (k, min(k, n))
        Unit directions, as columns, the same as :func:`velocity_ellipse`'s.

    Raises
    ------
    TypeError
        If ``J`` is not numeric.
    ValueError
        If ``J`` is not a non-empty finite 2-D matrix.

    Examples
    --------
    The reciprocals of the velocity ellipse's radii; stretched out, the arm
    holds any radial force with no torque at all:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0)
    >>> force_ellipse(jacobian(arm, [0.0, np.pi / 2])[:2])[0].round(6).tolist()
    [0.618034, 1.618034]
    >>> radii, axes = force_ellipse(jacobian(arm, [0.0, 0.0])[:2])
    >>> radii.round(6).tolist(), np.abs(axes[:, 1]).round(6).tolist()
    ([0.447214, inf], [1.0, 0.0])
    """
    s, U = velocity_ellipse(J)
    with np.errstate(divide="ignore"):
        r = np.where(s > 1e-12 * max(1.0, s[0]), 1.0 / np.maximum(s, 1e-300), np.inf)
    return r, U


@dataclass
class Singularity:
    """The result of :func:`singularity`.

    Attributes
    ----------
    singular : bool
        Whether the Jacobian rows asked about lost rank.
    rank : int
        Their numerical rank.
    sigma_min : float
        Their smallest singular value (of the min(rows, n) there are), in the
        rows' units (m per rad for linear rows of revolute joints).
    lost_direction : numpy.ndarray, shape (len(rows),)
        A unit vector in the space of those rows that no joint rates can
        produce (sign arbitrary); zeros when not singular.
    null_motion : numpy.ndarray, shape (n,)
        Unit joint rates that move nothing in those rows (sign arbitrary);
        zeros when not singular.
    reasons : list of str
        What the geometry shows (empty when not singular).

    Examples
    --------
    ``str`` gives a one-line verdict; with unit links and the elbow at 90
    degrees the smallest singular value is 1 / golden ratio (see
    :func:`velocity_ellipse`):

    >>> from robolib.models import planar_2link
    >>> print(singularity(planar_2link(1.0, 1.0), [0.3, np.pi / 2], rows=(0, 1)))
    not singular (rank 2, smallest singular value 0.618)
    """

    singular: bool
    rank: int
    sigma_min: float
    lost_direction: np.ndarray
    null_motion: np.ndarray
    reasons: list[str]

    def __str__(self) -> str:
        if not self.singular:
            return f"not singular (rank {self.rank}, smallest singular value {self.sigma_min:.4g})"
        return f"singular (rank {self.rank}): " + "; ".join(self.reasons)


def singularity(arm: SerialArm, q: ArrayLike, rows: Sequence[int] | None = None, tol: float = 1e-6) -> Singularity:
    """Is the arm at a singularity (Craig section 5.8), and why?

    The test is on the base-frame Jacobian restricted to ``rows`` (default all
    six; for a planar arm ``rows=(0, 1)`` asks about x-y motion of the tip, and
    ``rows=(0, 1, 5)`` about x, y and the orientation).  It is singular when
    its smallest singular value is at most ``tol`` times the largest: then some
    Cartesian direction (``lost_direction``) cannot be produced by any joint
    rates, and some joint motion (``null_motion``) moves nothing.

    The reasons name what the geometry shows:

    * two revolute joint axes that are collinear (an interior singularity);
    * a revolute axis that passes through the tool point (when only linear
      rows are asked about);
    * a pair of consecutive parallel revolute axes with the tool point in
      their plane: the links between are stretched out or folded back
      (the workspace boundary);
    * otherwise, the dependent columns of J.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,)
        Joint values, rad (revolute) or m (prismatic).
    rows : sequence of int, optional
        Which rows of the base-frame Jacobian (0-2 linear, 3-5 angular) to
        test; default all six.
    tol : float, optional
        Relative tolerance, > 0: a singular value at or below ``tol`` times the
        largest counts as zero.  The default, 1e-6, is far above the rounding
        noise of a Jacobian computed in floating point (about 1e-16 of its
        largest singular value), so a pose that is singular on paper is found
        singular; and a pose it calls regular is far enough from singular for
        motion: the joint rates for a tool speed in its worst direction are at
        most a million times those for the same speed in its best.

    Returns
    -------
    Singularity
        Whether it is singular, the rank, the smallest singular value, the
        lost Cartesian direction and the null joint motion, and the reasons.

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`~robolib.kinematics.SerialArm`, ``q`` is not
        numeric, or ``tol`` is not a real number.
    ValueError
        If ``q`` does not have shape (n,), ``tol`` is not > 0, or a value is not
        finite.
    IndexError
        If an entry of ``rows`` is not a row index of a 6-row matrix.

    Examples
    --------
    The planar 2-link arm stretched out (theta2 = 0) cannot move its tip
    radially, along (cos theta1, sin theta1); turning joint 2 three times as
    fast as joint 1, the other way, moves it not at all:

    >>> from robolib.models import planar_2link
    >>> s = singularity(planar_2link(1.0, 0.5), [0.3, 0.0], rows=(0, 1))
    >>> s.singular, s.rank
    (True, 1)
    >>> print(s.reasons[0])  # doctest: +ELLIPSIS
    links 1 and 2 are stretched out (joints 1 and 2 parallel, ...): a workspace-boundary singularity
    >>> round(abs(float(s.lost_direction @ [np.cos(0.3), np.sin(0.3)])), 9)
    1.0
    >>> (s.null_motion / s.null_motion[0]).round(9).tolist()
    [1.0, -3.0]

    The PUMA 560 with theta5 = 0: axes 4 and 6 line up and the full
    Jacobian loses a rank:

    >>> from robolib.models import puma560
    >>> print(singularity(puma560(), np.radians([10, -30, 20, 40, 0, 60])))
    singular (rank 5): the axes of joints 4 and 6 are collinear (a workspace-interior singularity)
    """
    check_arm(arm)
    q = as_vector(q, arm.n, "q")
    tol = as_positive(tol, "tol")
    J = jacobian(arm, q)
    rows = list(range(6)) if rows is None else list(rows)
    Jr = J[rows]
    U, s, Vt = np.linalg.svd(Jr)
    k = min(Jr.shape)
    scale = max(s[0], 1e-300)
    rank = int(np.sum(s > tol * scale))
    sigma_min = float(s[k - 1])
    singular = rank < k
    lost = U[:, k - 1] if singular else np.zeros(len(rows))
    null = Vt[k - 1] if singular else np.zeros(arm.n)
    reasons = []
    if singular:
        Ts = link_frames(arm, q)
        z, p, tip = Ts[: arm.n, :3, 2], Ts[: arm.n, :3, 3], Ts[-1, :3, 3]
        reach = max(np.max(np.linalg.norm(Ts[:, :3, 3], axis=1)), 1e-9)
        geo = 1e-6 * reach
        rev = [i for i, link in enumerate(arm.links) if link.is_revolute]

        def dist_to_axis(x, i):
            d = x - p[i]
            return np.linalg.norm(d - np.dot(d, z[i]) * z[i])

        for a_ in rev:
            for b_ in rev:
                if b_ > a_ and np.linalg.norm(np.cross(z[a_], z[b_])) < 1e-6 and dist_to_axis(p[b_], a_) < geo:
                    reasons.append(
                        f"the axes of joints {a_ + 1} and {b_ + 1} are collinear (a workspace-interior singularity)"
                    )
        linear_only = all(r < 3 for r in rows)  # with angular rows, a joint on the point still turns the hand
        for i in rev if linear_only else []:
            if dist_to_axis(tip, i) < geo:
                reasons.append(f"the tool point lies on the axis of joint {i + 1}, so that joint cannot move it")
        for a_, b_ in zip(rev, rev[1:]):
            if b_ != a_ + 1 or np.linalg.norm(np.cross(z[a_], z[b_])) > 1e-6:
                continue
            u = p[b_] - p[a_]
            u = u - np.dot(u, z[a_]) * z[a_]  # common normal from axis a to axis b
            w = tip - p[b_]
            w = w - np.dot(w, z[a_]) * z[a_]  # from axis b to the tool point, across the axes
            if (
                np.linalg.norm(u) > geo
                and np.linalg.norm(w) > geo
                and np.linalg.norm(np.cross(u, w)) < 1e-6 * np.linalg.norm(u) * np.linalg.norm(w)
            ):
                how = "stretched out" if np.dot(u, w) > 0 else "folded back"
                reasons.append(
                    f"links {a_ + 1} and {b_ + 1} are {how} "
                    f"(joints {a_ + 1} and {b_ + 1} parallel, tool point in their plane): "
                    "a workspace-boundary singularity"
                )
        if not reasons:
            reasons.append("the columns of J are linearly dependent: the joint rates along null_motion move nothing")
    return Singularity(singular, rank, sigma_min, lost, null, reasons)


@dataclass
class StaticForces:
    """The inward static force iteration: ``f[i - 1]``, ``n[i - 1]`` are ^i f_i and ^i n_i; ``tau`` the joint torques.

    ^i f_i and ^i n_i are the force and moment exerted on link i by link i - 1
    (Craig eq. 5.80-5.81), expressed in frame {i}, the moment about the origin of {i}.

    Attributes
    ----------
    f : numpy.ndarray, shape (n, 3)
        ^i f_i, N.
    n : numpy.ndarray, shape (n, 3)
        ^i n_i, N m.
    tau : numpy.ndarray, shape (n,)
        Joint torques, N m (revolute) or forces, N (prismatic).

    Examples
    --------
    The planar three-link arm stretched along x, pushing with 1 N along y:
    every link carries the force, and the moments grow towards the base.

    >>> from robolib.models import planar_3link
    >>> static_torques(planar_3link(0.3, 0.2, 0.1), [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], trace=True)
    link  f (N) in frame i                n (N m) in frame i                 tau
       1  [0.0000, 1.0000, 0.0000]  [0.0000, 0.0000, 0.6000]  0.6000
       2  [0.0000, 1.0000, 0.0000]  [0.0000, 0.0000, 0.3000]  0.3000
       3  [0.0000, 1.0000, 0.0000]  [0.0000, 0.0000, 0.1000]  0.1000
    """

    f: np.ndarray
    n: np.ndarray
    tau: np.ndarray

    def __repr__(self) -> str:
        lines = ["link  f (N) in frame i                n (N m) in frame i                 tau"]
        for i in range(len(self.tau)):
            lines.append(f"{i + 1:>4}  {_fmt_vec(self.f[i])}  {_fmt_vec(self.n[i])}  {self.tau[i]:.4f}")
        return "\n".join(lines)


def static_torques(
    arm: SerialArm,
    q: ArrayLike,
    f_tip: ArrayLike = (0.0, 0.0, 0.0),
    n_tip: ArrayLike = (0.0, 0.0, 0.0),
    trace: bool = False,
) -> np.ndarray | StaticForces:
    """Joint torques that hold the hand's force and moment in static equilibrium (Craig eq. 5.80-5.83).

    ``f_tip``, ``n_tip``: what the hand exerts on the environment, applied at
    the tool frame's origin and expressed in the tool frame ({N} without a
    tool).  Working inward from link N to 1:

        ^i f_i = ^i_{i+1}R ^{i+1}f_{i+1}                        (5.80)
        ^i n_i = ^i_{i+1}R ^{i+1}n_{i+1} + ^i P_{i+1} x ^i f_i  (5.81)
        tau_i  = ^i n_i . ^i Z  (revolute, 5.82),   ^i f_i . ^i Z  (prismatic, 5.83)

    The links are massless here; gravity is in :func:`robolib.dynamics.gravity_terms`.
    The result equals ``jacobian(arm, q, "tool").T @ (f_tip, n_tip)`` (5.96).
    With ``trace=True`` a :class:`StaticForces` holds every f_i and n_i too.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,)
        Joint values, rad (revolute) or m (prismatic).
    f_tip : array_like, shape (3,), optional
        The force the hand exerts on the environment, N, in the tool frame.
    n_tip : array_like, shape (3,), optional
        The moment the hand exerts, N m, about the tool frame's origin, in the tool frame.
    trace : bool, optional
        Return the whole iteration (:class:`StaticForces`) instead of the torques alone.

    Returns
    -------
    numpy.ndarray, shape (n,), or StaticForces
        tau, N m (revolute) or N (prismatic); with ``trace=True`` also every
        ^i f_i (N) and ^i n_i (N m).

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`~robolib.kinematics.SerialArm`, or ``q``,
        ``f_tip`` or ``n_tip`` is not numeric.
    ValueError
        If ``q`` does not have shape (n,), ``f_tip`` or ``n_tip`` shape (3,),
        or a value is not finite.

    Examples
    --------
    The three-link planar arm (L1, L2, L3) = (0.3, 0.2, 0.1) m stretched
    along x, pushing 1 N along y: the torques are the lever arms, 0.6, 0.3
    and 0.1 N m:

    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.3, 0.2, 0.1)
    >>> static_torques(arm, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]).round(12).tolist()
    [0.6, 0.3, 0.1]

    In general they equal J^T F with the tool-frame Jacobian (Craig eq. 5.96):

    >>> q, f_tip, n_tip = [0.2, 0.5, -0.3], [1.0, 2.0, 0.0], [0.0, 0.0, 0.5]
    >>> tau = static_torques(arm, q, f_tip, n_tip)
    >>> J_T = jacobian(arm, q, "tool")
    >>> tau.round(6).tolist(), bool(np.allclose(tau, J_T.T @ np.concatenate([f_tip, n_tip]), rtol=0, atol=1e-12))
    ([1.670671, 1.023031, 0.7], True)
    """
    check_arm(arm)
    q = as_vector(q, arm.n, "q")
    f = as_vector(f_tip, 3, "f_tip")
    n = as_vector(n_tip, 3, "n_tip")
    Ts = [(R[0], P[0]) for R, P in link_rotations_origins(arm, q[None, :])]
    if arm.tool is not None:
        R, P = arm.tool[:3, :3], arm.tool[:3, 3]
        f = R @ f
        n = R @ n + np.cross(P, f)  # the tool frame's force and moment, moved to {N}
    fs, ns, tau = np.zeros((arm.n, 3)), np.zeros((arm.n, 3)), np.zeros(arm.n)
    for i in range(arm.n - 1, -1, -1):
        if i < arm.n - 1:
            R, P = Ts[i + 1]
            f = R @ f
            n = R @ n + np.cross(P, f)
        fs[i], ns[i] = f, n
        tau[i] = n[2] if arm.links[i].is_revolute else f[2]
    return StaticForces(fs, ns, tau) if trace else tau
