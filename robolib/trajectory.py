"""Trajectory generation (Craig, Chapter 7): joint-space schemes, Cartesian straight lines and their problems.

The module follows Craig's order:

* single polynomials from boundary conditions: the :func:`cubic` (Craig
  eq. 7.3-7.11: rest to rest, or with given end velocities) and the
  :func:`quintic` (Craig Sec. 7.3, "Higher-order polynomials": end
  velocities and accelerations too);
* cubics through via points, :func:`cubic_via`, with the via velocities
  chosen by Craig's heuristic, so that the acceleration is continuous (the
  clamped cubic spline, Craig Sec. 7.3, "Cubic polynomials for a path with
  via points"), or given;
* linear segments with parabolic blends, :func:`lspb` (eq. 7.19-7.23) and
  :func:`lspb_via` (eq. 7.24-7.26, with Craig's special first and last
  segments);
* Cartesian straight-line motion, :func:`cartesian_line`: the position moves
  along the segment and the orientation turns about one fixed axis
  (Craig Sec. 7.4);
* the geometric problems of Cartesian paths (Craig Sec. 7.5), found and
  reported by :func:`joint_path` for the PUMA 560: points out of reach, joint
  rates that grow without bound near a singularity, and a start and goal
  reachable only in different solutions.

Every trajectory is a :class:`Trajectory`, a callable ``t -> (q, qd, qdd)``
made of polynomial pieces.  Units are SI and radians: ``q`` in rad (or m for a
prismatic joint), times in s.

A note on the equation numbers: an equation number is Craig's, third edition
of *Introduction to Robotics*, only where it is known to be; elsewhere the
docstring names Craig's section and subsection instead (the quintic, the
spline with continuous acceleration, and the last segment of an LSPB through
via points).  Example 7.1 (15 to 75 degrees in 3 s) is the first test in
``tests/test_trajectory.py``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_float_array, as_positive, as_transform, as_vector, check_arm, check_finite
from .kinematics import in_limits, shift_to_middle
from .transforms import wrap_angle

if TYPE_CHECKING:
    from .kinematics import SerialArm

__all__ = [
    "Trajectory",
    "cubic",
    "quintic",
    "cubic_trajectory",
    "quintic_trajectory",
    "cubic_via",
    "lspb",
    "lspb_via",
    "cartesian_interpolate",
    "cartesian_line",
    "PathProblem",
    "JointPath",
    "joint_path",
]

#: Relative slack with which an acceleration counts as large enough for :func:`lspb`:
#: acc >= (1 - ACC_TOL) * 4 |qf - q0| / tf^2.  Why 1e-12: the least acceptable value,
#: typed back from a printout or computed as 4 h / tf^2 in another order, differs from
#: ours by a few ulps (about 1e-16 relative), and must be accepted (the two blends then
#: meet in the middle and the linear segment has no length).
ACC_TOL = 1e-12


# --------------------------------------------------------------------------
# the trajectory object: polynomial pieces
# --------------------------------------------------------------------------


class Trajectory:
    """A joint trajectory made of polynomial pieces, a callable ``t -> (q, qd, qdd)``.

    ``traj(t)`` returns ``(q, qd, qdd)`` for an array ``t``: arrays of shape
    ``t.shape + (n,)`` (``t.shape`` for a single joint).  Before its start
    ``t0`` and after its end ``tf`` the trajectory continues at its end
    velocity with zero acceleration (so it rests at its end points when those
    velocities are 0).

    The plain constructor makes one polynomial on [0, tf] (``coeffs[j]``
    multiplies t^j), as :func:`cubic` and :func:`quintic` do;
    :meth:`piecewise` makes a trajectory of several pieces, as
    :func:`cubic_via`, :func:`lspb` and :func:`lspb_via` do.  Neither
    validates its input: use the functions.

    Parameters
    ----------
    coeffs : array_like, shape (degree + 1, n)
        Polynomial coefficients, ``coeffs[j]`` in rad/s^j (or m/s^j).
    tf : float
        The duration, s.
    scalar : bool
        Whether a call returns one value per time (a single joint given as a
        number) rather than a vector of n.
    kind : str
        A name for the repr, e.g. "cubic".
    info : dict, optional
        What the making function wants to tell (blend times, via velocities ...).

    Attributes
    ----------
    coeffs : numpy.ndarray
        The coefficients as given: (degree + 1, n) for one polynomial,
        (pieces, degree + 1, n) for a piecewise one.
    breaks : numpy.ndarray, shape (pieces + 1, n)
        Where each piece starts and the last ends, s, per joint; piece i is
        evaluated in the local time t - breaks[i].
    t0, tf : float
        The start and the end, s.
    n : int
        The number of joints.
    kind : str
    info : dict

    Examples
    --------
    A cubic rest-to-rest move from 0 to 1 rad in 2 s, before, on and after
    its interval:

    >>> traj = cubic(0.0, 1.0, 2.0)
    >>> q, qd, qdd = traj([-1.0, 0.0, 1.0, 2.0, 3.0])
    >>> q.tolist(), qd.tolist(), qdd.tolist()
    ([0.0, 0.0, 0.5, 1.0, 1.0], [0.0, 0.0, 0.75, 0.0, 0.0], [0.0, 1.5, 0.0, -1.5, 0.0])

    With a final velocity it carries on at that velocity after tf:

    >>> q, qd, qdd = cubic(0.0, 1.0, 1.0, qdf=1.0)(2.0)
    >>> float(q), float(qd), float(qdd)
    (2.0, 1.0, 0.0)
    """

    def __init__(self, coeffs: ArrayLike, tf: float, scalar: bool, kind: str, info: dict | None = None) -> None:
        self.coeffs = np.asarray(coeffs, dtype=float)  # (degree + 1, n)
        pieces = self.coeffs[None]
        self._setup(pieces, np.array([[0.0], [float(tf)]]), scalar, kind, info)

    @classmethod
    def piecewise(
        cls, breaks: ArrayLike, coeffs: ArrayLike, scalar: bool, kind: str, info: dict | None = None
    ) -> Trajectory:
        """A trajectory of polynomial pieces: piece i is ``sum_j coeffs[i, j] (t - breaks[i])^j``.

        Parameters
        ----------
        breaks : array_like, shape (pieces + 1,) or (pieces + 1, n)
            Non-decreasing times, s: where each piece starts, and where the last
            ends; per joint when two-dimensional.  Every joint must start and
            end at the same times.  A piece of zero length is never evaluated.
        coeffs : array_like, shape (pieces, degree + 1, n)
            Each piece's coefficients in its local time, rad/s^j (or m/s^j).
        scalar : bool
            Whether calls return one value per time (a single joint).
        kind : str
            A name for the repr.
        info : dict, optional
            Anything the maker wants to attach.

        Returns
        -------
        Trajectory

        Examples
        --------
        A ramp up and a ramp down, as two pieces:

        >>> tri = Trajectory.piecewise([0.0, 1.0, 2.0], [[[0.0], [1.0]], [[1.0], [-1.0]]], False, "triangle")
        >>> q, qd, _ = tri([0.5, 1.0, 1.5])
        >>> q[:, 0].tolist(), qd[:, 0].tolist()
        ([0.5, 1.0, 0.5], [1.0, -1.0, -1.0])
        """
        self = cls.__new__(cls)
        self.coeffs = np.asarray(coeffs, dtype=float)
        b = np.asarray(breaks, dtype=float)
        if b.ndim == 1:
            b = np.repeat(b[:, None], self.coeffs.shape[2], axis=1)
        self._setup(self.coeffs, b, scalar, kind, info)
        return self

    def _setup(self, pieces, breaks, scalar, kind, info):
        n = pieces.shape[2]
        self._pieces = pieces  # (p, degree + 1, n)
        self.breaks = np.broadcast_to(breaks, (breaks.shape[0], n)).copy()
        self.t0, self.tf = float(self.breaks[0, 0]), float(self.breaks[-1, 0])
        self.scalar = bool(scalar)
        self.kind = kind
        self.info = {} if info is None else dict(info)
        d = pieces.shape[1]
        self._d1 = pieces[:, 1:] * np.arange(1, d)[None, :, None]
        self._d2 = self._d1[:, 1:] * np.arange(1, d - 1)[None, :, None]
        self._inner = self.breaks[1:-1]  # (p - 1, n)
        self._common = bool(np.all(self._inner == self._inner[:, :1]))

    @property
    def n(self) -> int:
        """The number of joints."""
        return self._pieces.shape[2]

    def __repr__(self):
        pieces = f", pieces={len(self._pieces)}" if len(self._pieces) > 1 else ""
        return f"Trajectory({self.kind}, tf={self.tf:g}, joints={self.n}{pieces})"

    @staticmethod
    def _horner(c, tau):
        """sum_j c[..., j] tau^j for coefficient arrays c (..., n, d) and tau (..., n)."""
        out = np.zeros(tau.shape)
        for j in range(c.shape[-1] - 1, -1, -1):
            out = out * tau + c[..., j]
        return out

    def __call__(self, t: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, velocity and acceleration at the times ``t`` (Craig Sec. 7.3).

        At a break between two pieces the later piece is used (the limit from
        the right), except at ``tf``, which belongs to the last piece.

        Parameters
        ----------
        t : array_like
            Times, s, any shape; outside [t0, tf] the trajectory is extended
            at its end velocity with zero acceleration.

        Returns
        -------
        q, qd, qdd : numpy.ndarray
            Shape ``t.shape + (n,)``, or ``t.shape`` for a single joint given
            as a number: rad, rad/s, rad/s^2 (m, m/s, m/s^2 for a prismatic joint).

        Raises
        ------
        TypeError
            If ``t`` is not numeric.
        ValueError
            If ``t`` is not finite.

        Examples
        --------
        Two joints at three times:

        >>> q, qd, qdd = quintic([0.0, 1.0], [1.0, 3.0], 2.0)([0.0, 1.0, 2.0])
        >>> q.shape, q.tolist()
        ((3, 2), [[0.0, 1.0], [0.5, 2.0], [1.0, 3.0]])
        """
        t = check_finite(as_float_array(t, "t"), "t")
        tc = np.clip(t, self.t0, self.tf)
        n = self.n
        cols = np.arange(n)
        if self._common:
            idx = np.searchsorted(self._inner[:, 0], tc, side="right")
            idx = np.broadcast_to(idx[..., None], t.shape + (n,))
        else:
            idx = np.sum(tc[..., None, None] >= self._inner, axis=-2)
        tau = tc[..., None] - self.breaks[idx, cols]
        q = self._horner(self._pieces[idx, :, cols], tau)
        qd = self._horner(self._d1[idx, :, cols], tau)
        qdd = self._horner(self._d2[idx, :, cols], tau)
        outside = (t < self.t0) | (t > self.tf)
        if np.any(outside):
            q = q + qd * (t - tc)[..., None]
            qdd = np.where(outside[..., None], 0.0, qdd)
        if self.scalar:
            return q[..., 0], qd[..., 0], qdd[..., 0]
        return q, qd, qdd


# --------------------------------------------------------------------------
# input checks of this module
# --------------------------------------------------------------------------


def _endpoints(q0, qf, tf, extra):
    q0a = as_float_array(q0, "q0")
    scalar = q0a.ndim == 0
    q0a = np.atleast_1d(q0a)
    if q0a.ndim != 1:
        raise ValueError(f"q0 must be a number or a vector of joint values, got shape {np.shape(q0)}")
    n = q0a.shape[0]
    check_finite(q0a, "q0")

    def vec(v, name):
        a = np.broadcast_to(as_float_array(v, name), (n,)) if np.ndim(v) == 0 else as_float_array(v, name)
        if a.shape != (n,):
            raise ValueError(f"{name} must have the shape of q0, ({n},), got shape {a.shape}")
        return check_finite(np.array(a, dtype=float), name)

    qfa = vec(qf, "qf")
    return q0a, qfa, as_positive(tf, "tf"), [vec(v, name) for name, v in extra], scalar


def _via_points(points, times):
    """points (k,) or (k, n) and times (k,), strictly increasing: returns (P (k, n), T (k,), scalar)."""
    P = check_finite(as_float_array(points, "points"), "points")
    scalar = P.ndim == 1
    if P.ndim not in (1, 2):
        raise ValueError(f"points must have shape (k,) or (k, n), one row per point, got shape {P.shape}")
    P = P.reshape(P.shape[0], -1)
    k = P.shape[0]
    if k < 2 or P.shape[1] == 0:
        raise ValueError(f"points must hold at least 2 points (a start and a goal), got shape {np.shape(points)}")
    T = check_finite(as_float_array(times, "times"), "times")
    if T.shape != (k,):
        raise ValueError(f"times must have shape ({k},), one time per point, got shape {T.shape}")
    gaps = np.diff(T)
    if np.any(gaps <= 0):
        i = int(np.argmax(gaps <= 0))
        raise ValueError(
            f"times must increase strictly, got times[{i}] = {T[i]:g} and times[{i + 1}] = {T[i + 1]:g}"
        )
    return P, T, scalar


def _accelerations(acc, shape, name="acc"):
    """acc as positive magnitudes broadcast to ``shape`` (k, n) or (n,)."""
    a = check_finite(as_float_array(acc, name), name)
    try:
        a = np.broadcast_to(a, shape).astype(float)
    except ValueError:
        raise ValueError(f"{name} must be a number or broadcast to shape {shape}, got shape {a.shape}") from None
    if np.any(a <= 0):
        raise ValueError(f"{name} must be > 0 (a magnitude; the sign follows the motion), got {np.ravel(a).tolist()}")
    return a


# --------------------------------------------------------------------------
# single polynomials (Craig Sec. 7.3)
# --------------------------------------------------------------------------


def _cubic_coeffs(q0, qf, tf, qd0, qdf):
    """The four coefficients of the cubic with these end positions and velocities (Craig eq. 7.11)."""
    d = qf - q0
    a2 = 3 * d / tf**2 - (2 * qd0 + qdf) / tf
    a3 = -2 * d / tf**3 + (qd0 + qdf) / tf**2
    return q0, qd0, a2, a3


def cubic(q0: ArrayLike, qf: ArrayLike, tf: float, qd0: ArrayLike = 0.0, qdf: ArrayLike = 0.0) -> Trajectory:
    """The cubic from q0 to qf in time tf with end velocities qd0, qdf (Craig eq. 7.3-7.11).

    q(t) = a0 + a1 t + a2 t^2 + a3 t^3 (eq. 7.3) fitted to the four conditions
    q(0) = q0, q(tf) = qf, q'(0) = qd0, q'(tf) = qdf:
    a0 = q0, a1 = qd0, a2 = 3 (qf - q0) / tf^2 - (2 qd0 + qdf) / tf,
    a3 = -2 (qf - q0) / tf^3 + (qd0 + qdf) / tf^2 (eq. 7.11; with qd0 = qdf = 0
    these are eq. 7.6).  Its acceleration jumps at both ends.  ``q0`` and
    ``qf`` are numbers or joint vectors.

    Parameters
    ----------
    q0 : float or array_like of shape (n,)
        Start position, rad (or m); a number makes a single-joint trajectory
        whose calls return one value per time.
    qf : float or array_like of shape (n,)
        End position, rad (or m); a number is used for every joint.
    tf : float
        Duration, s, > 0.
    qd0, qdf : float or array_like of shape (n,), optional
        Start and end velocities, rad/s (or m/s).

    Returns
    -------
    Trajectory
        The callable t -> (q, qd, qdd); ``coeffs`` holds (a0, a1, a2, a3).

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If ``q0`` is not a number or a vector, another argument does not have
        its shape, ``tf`` is not > 0, or a value is not finite.

    Examples
    --------
    Craig's Example 7.1, 15 to 75 degrees in 3 s (the coefficients in degrees):

    >>> cubic(15.0, 75.0, 3.0).coeffs[:, 0].round(2).tolist()
    [15.0, 0.0, 20.0, -4.44]

    Halfway, a rest-to-rest cubic is halfway, at its top speed 3 (qf - q0) / (2 tf):

    >>> q, qd, qdd = cubic(0.0, 1.0, 2.0)([1.0])
    >>> float(q[0]), float(qd[0])
    (0.5, 0.75)
    """
    q0, qf, tf, (qd0, qdf), scalar = _endpoints(q0, qf, tf, [("qd0", qd0), ("qdf", qdf)])
    return Trajectory(list(_cubic_coeffs(q0, qf, tf, qd0, qdf)), tf, scalar, "cubic")


def quintic(
    q0: ArrayLike,
    qf: ArrayLike,
    tf: float,
    qd0: ArrayLike = 0.0,
    qdf: ArrayLike = 0.0,
    qdd0: ArrayLike = 0.0,
    qddf: ArrayLike = 0.0,
) -> Trajectory:
    """The quintic from q0 to qf in time tf with given end velocities and accelerations (Craig Sec. 7.3).

    Craig's subsection "Higher-order polynomials": q(t) = a0 + a1 t + ... + a5 t^5
    fitted to six conditions, position, velocity and acceleration at both
    ends.  With h = qf - q0:
    a0 = q0, a1 = qd0, a2 = qdd0 / 2,
    a3 = (20 h - (8 qdf + 12 qd0) tf - (3 qdd0 - qddf) tf^2) / (2 tf^3),
    a4 = (-30 h + (14 qdf + 16 qd0) tf + (3 qdd0 - 2 qddf) tf^2) / (2 tf^4),
    a5 = (12 h - 6 (qdf + qd0) tf - (qdd0 - qddf) tf^2) / (2 tf^5).
    With zero end velocities and accelerations the motion starts and stops
    smoothly, so a servo that tracks it is never asked for a jump in force.

    Parameters
    ----------
    q0 : float or array_like of shape (n,)
        Start position, rad (or m); a number makes a single-joint trajectory.
    qf : float or array_like of shape (n,)
        End position, rad (or m); a number is used for every joint.
    tf : float
        Duration, s, > 0.
    qd0, qdf : float or array_like of shape (n,), optional
        Start and end velocities, rad/s (or m/s).
    qdd0, qddf : float or array_like of shape (n,), optional
        Start and end accelerations, rad/s^2 (or m/s^2).

    Returns
    -------
    Trajectory
        The callable t -> (q, qd, qdd); ``coeffs`` holds (a0, ..., a5).

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If ``q0`` is not a number or a vector, another argument does not have
        its shape, ``tf`` is not > 0, or a value is not finite.

    Examples
    --------
    Halfway, at the top speed 15 (qf - q0) / (8 tf), with no acceleration:

    >>> q, qd, qdd = quintic(0.0, 1.0, 2.0)([1.0])
    >>> float(q[0]), float(qd[0]), float(qdd[0])
    (0.5, 0.9375, 0.0)
    """
    q0, qf, tf, (qd0, qdf, qdd0, qddf), scalar = _endpoints(
        q0, qf, tf, [("qd0", qd0), ("qdf", qdf), ("qdd0", qdd0), ("qddf", qddf)]
    )
    h = qf - q0
    a3 = (20 * h - (8 * qdf + 12 * qd0) * tf - (3 * qdd0 - qddf) * tf**2) / (2 * tf**3)
    a4 = (-30 * h + (14 * qdf + 16 * qd0) * tf + (3 * qdd0 - 2 * qddf) * tf**2) / (2 * tf**4)
    a5 = (12 * h - 6 * (qdf + qd0) * tf - (qdd0 - qddf) * tf**2) / (2 * tf**5)
    return Trajectory([q0, qd0, qdd0 / 2, a3, a4, a5], tf, scalar, "quintic")


#: The names robolib.control has used since Chapter 9: the same functions.
cubic_trajectory = cubic
quintic_trajectory = quintic


# --------------------------------------------------------------------------
# cubics through via points (Craig Sec. 7.3, "cubic polynomials for a path with via points")
# --------------------------------------------------------------------------


def _heuristic_velocities(P, T):
    """Craig's rule: the mean of the neighbouring slopes, or 0 where the slope changes sign; at rest at the ends."""
    slopes = np.diff(P, axis=0) / np.diff(T)[:, None]  # (k - 1, n)
    v = np.zeros_like(P)
    left, right = slopes[:-1], slopes[1:]
    v[1:-1] = np.where(left * right > 0, 0.5 * (left + right), 0.0)
    return v


def _solve_tridiagonal(lower, diag, upper, rhs):
    """Solve a tridiagonal system (Thomas algorithm) for every column of rhs (m, n); lower[0], upper[-1] unused."""
    m = len(diag)
    c = np.zeros(m)
    d = np.zeros_like(rhs)
    c[0] = upper[0] / diag[0]
    d[0] = rhs[0] / diag[0]
    for i in range(1, m):
        denom = diag[i] - lower[i] * c[i - 1]
        c[i] = upper[i] / denom if i < m - 1 else 0.0
        d[i] = (rhs[i] - lower[i] * d[i - 1]) / denom
    x = np.zeros_like(rhs)
    x[-1] = d[-1]
    for i in range(m - 2, -1, -1):
        x[i] = d[i] - c[i] * x[i + 1]
    return x


def _continuous_velocities(P, T):
    """Via velocities that make the acceleration continuous, with the ends at rest (a clamped cubic spline).

    The end acceleration of segment j - 1 equals the start acceleration of
    segment j (with eq. 7.11 for each), which gives for every via point j
    v_{j-1} / h_{j-1} + 2 (1 / h_{j-1} + 1 / h_j) v_j + v_{j+1} / h_j
        = 3 (d_{j-1} / h_{j-1}^2 + d_j / h_j^2),
    h the durations and d the displacements of the segments: one tridiagonal,
    diagonally dominant system for the interior velocities.
    """
    k = len(T)
    v = np.zeros_like(P)
    if k < 3:
        return v
    h = np.diff(T)
    d = np.diff(P, axis=0)
    inv = 1.0 / h
    diag = 2.0 * (inv[:-1] + inv[1:])
    rhs = 3.0 * (d[:-1] * inv[:-1, None] ** 2 + d[1:] * inv[1:, None] ** 2)
    v[1:-1] = _solve_tridiagonal(inv[:-1], diag, inv[1:], rhs)
    return v


def cubic_via(
    points: ArrayLike,
    times: ArrayLike,
    velocities: Literal["heuristic", "continuous"] | ArrayLike = "heuristic",
) -> Trajectory:
    """Cubics through via points: one cubic per segment, joined with continuous velocity (Craig Sec. 7.3).

    Segment j runs from ``points[j]`` at ``times[j]`` to ``points[j + 1]`` at
    ``times[j + 1]`` with the velocities v_j, v_{j+1} at its ends, as the cubic
    of eq. 7.11 in the local time t - times[j].  The velocities at the via
    points are

    * ``"heuristic"``: Craig's rule.  Join the points by straight lines; where
      the slope of the lines changes sign at a via point (or one of them is
      flat), the velocity there is 0; otherwise it is the mean of the two
      slopes.  Start and end at rest.  The acceleration jumps at the via points.
    * ``"continuous"``: the velocities that make the acceleration continuous
      too, starting and ending at rest: the clamped cubic spline (Craig
      Sec. 7.3 works it for one via point; many give one tridiagonal system).
    * an array of the shape of ``points``: the velocity at every point, the
      first and last included.

    Parameters
    ----------
    points : array_like, shape (k,) or (k, n)
        Positions, rad (or m), k >= 2: start, via points, goal.  Shape (k,) makes
        a single-joint trajectory.
    times : array_like, shape (k,)
        When each point is passed, s, strictly increasing.
    velocities : {"heuristic", "continuous"} or array_like of the shape of ``points``, optional
        How the via velocities are chosen, or the velocities themselves, rad/s.

    Returns
    -------
    Trajectory
        The callable t -> (q, qd, qdd) on [times[0], times[-1]], with
        ``info["velocities"]`` (k, n) the velocities at the points, and
        ``info["points"]`` and ``info["times"]`` as given.

    Raises
    ------
    TypeError
        If an argument is not numeric (or ``velocities`` an unknown string).
    ValueError
        If ``points`` or ``times`` has the wrong shape, fewer than 2 points,
        times that do not increase, velocities of the wrong shape, or values
        that are not finite.

    Examples
    --------
    Rise to 1, on to 1.5, back to 0.5, one second each: at the first via
    point the slope stays positive, and the velocity is the mean of 1 and 0.5;
    at the second it changes sign, and the velocity is 0:

    >>> path = cubic_via([0.0, 1.0, 1.5, 0.5], [0.0, 1.0, 2.0, 3.0])
    >>> path.info["velocities"][:, 0].tolist()
    [0.0, 0.75, 0.0, 0.0]

    With continuous acceleration (the clamped spline) the velocities come
    from v_0 + 4 v_1 + v_2 = 3 (q_2 - q_0) at each via point:

    >>> path = cubic_via([0.0, 1.0, 1.5, 0.5], [0.0, 1.0, 2.0, 3.0], "continuous")
    >>> path.info["velocities"][:, 0].round(4).tolist()
    [0.0, 1.3, -0.7, 0.0]
    >>> _, _, qdd = path([1.0 - 1e-9, 1.0 + 1e-9])
    >>> bool(abs(qdd[1] - qdd[0]) < 1e-6)
    True
    """
    P, T, scalar = _via_points(points, times)
    if isinstance(velocities, str):
        if velocities == "heuristic":
            V = _heuristic_velocities(P, T)
        elif velocities == "continuous":
            V = _continuous_velocities(P, T)
        else:
            raise ValueError(
                f"velocities must be 'heuristic', 'continuous' or an array of the shape of points, got {velocities!r}"
            )
        kind = f"cubic via points ({velocities})"
    else:
        V = check_finite(as_float_array(velocities, "velocities"), "velocities")
        if V.shape != np.shape(points):
            raise ValueError(
                f"velocities must have the shape of points, {np.shape(points)}, one per point, got shape {V.shape}"
            )
        V = V.reshape(P.shape).astype(float)
        kind = "cubic via points (given velocities)"
    h = np.diff(T)[:, None]
    coeffs = np.stack(_cubic_coeffs(P[:-1], P[1:], h, V[:-1], V[1:]), axis=1)  # (k - 1, 4, n)
    return Trajectory.piecewise(T, coeffs, scalar, kind, info={"velocities": V, "points": P, "times": T})


# --------------------------------------------------------------------------
# linear segments with parabolic blends (Craig Sec. 7.3)
# --------------------------------------------------------------------------


def lspb(q0: ArrayLike, qf: ArrayLike, tf: float, acc: ArrayLike) -> Trajectory:
    """A linear segment with parabolic blends from q0 to qf in time tf (Craig eq. 7.19-7.23).

    The motion speeds up with the constant acceleration ``acc`` for the blend
    time tb, coasts at the constant velocity acc tb, and slows down
    symmetrically in the last tb.  Tangency of the blend to the line through
    the midpoint, acc tb = (q_h - q_b) / (t_h - tb) (eq. 7.19) with
    q_b = q0 + acc tb^2 / 2 (eq. 7.20) and t_h = tf / 2, gives
    acc tb^2 - acc tf tb + (qf - q0) = 0 (eq. 7.21), whose smaller root is

    tb = tf / 2 - sqrt(acc^2 tf^2 - 4 acc (qf - q0)) / (2 acc)   (eq. 7.22),

    real only when acc >= 4 (qf - q0) / tf^2 (eq. 7.23); at that least value
    the two blends meet in the middle and there is no linear segment.
    ``acc`` is a magnitude; its sign follows qf - q0, joint by joint.

    Parameters
    ----------
    q0 : float or array_like of shape (n,)
        Start position, rad (or m); a number makes a single-joint trajectory.
    qf : float or array_like of shape (n,)
        End position, rad (or m).
    tf : float
        Duration, s, > 0.
    acc : float or array_like of shape (n,)
        The blends' acceleration, rad/s^2 (or m/s^2), > 0, per joint or for all.

    Returns
    -------
    Trajectory
        Three quadratic pieces per joint; ``info`` holds ``"tb"`` (n,) the
        blend times (s), ``"velocity"`` (n,) the linear segment's velocity,
        ``"acc"`` (n,) the signed acceleration of the first blend and
        ``"min_acc"`` (n,) the least acceptable acceleration (eq. 7.23).

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If the shapes do not match, ``tf`` or ``acc`` is not > 0, a value is not
        finite, or ``acc`` is too small for the move: the message gives the
        least acceptable value, 4 |qf - q0| / tf^2.

    Examples
    --------
    Craig's move of Example 7.1, 15 to 75 degrees in 3 s, with 80 deg/s^2
    (the least acceptable acceleration is 4 * 60 / 9 = 26.67 deg/s^2):

    >>> path = lspb(15.0, 75.0, 3.0, 80.0)
    >>> round(float(path.info["tb"][0]), 4), round(float(path.info["velocity"][0]), 4)
    (0.2753, 22.0204)
    >>> q, qd, qdd = path([0.0, 1.5, 3.0])
    >>> q.round(6).tolist(), qdd.tolist()
    ([15.0, 45.0, 75.0], [80.0, 0.0, -80.0])

    Too small an acceleration, and the blends cannot meet the line:

    >>> lspb(15.0, 75.0, 3.0, 20.0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: acc = 20 is too small to move from q0 = 15 to qf = 75 in tf = 3 s: ... = 26.6667 ...
    """
    q0, qf, tf, _, scalar = _endpoints(q0, qf, tf, [])
    n = q0.shape[0]
    a = _accelerations(acc, (n,))
    h = qf - q0
    amin = 4.0 * np.abs(h) / tf**2
    short = a < (1.0 - ACC_TOL) * amin
    if np.any(short):
        j = int(np.argmax(short))
        which = "" if scalar else f" for joint {j + 1} (acc[{j}])"
        raise ValueError(
            f"acc = {a[j]:g}{which} is too small to move from q0 = {q0[j]:g} to qf = {qf[j]:g} in tf = {tf:g} s: "
            "the blends could not reach the line through the midpoint.  A linear segment with parabolic blends "
            f"needs acc >= 4 |qf - q0| / tf^2 = {amin[j]:.6g} (Craig eq. 7.23)"
        )
    s = np.sign(h)
    root = np.sqrt(np.maximum(a * a * tf * tf - 4.0 * a * np.abs(h), 0.0))
    tb = tf / 2 - root / (2.0 * a)
    v = s * a * tb
    zero = np.zeros(n)
    coeffs = np.stack(
        [
            np.stack([q0, zero, s * a / 2]),  # speeding up from rest
            np.stack([q0 + s * a * tb * tb / 2, v, zero]),  # coasting
            np.stack([qf - s * a * tb * tb / 2, v, -s * a / 2]),  # slowing down to rest
        ]
    )
    breaks = np.stack([zero, tb, tf - tb, np.full(n, tf)])
    info = {"tb": tb, "velocity": v, "acc": s * a, "min_acc": amin}
    return Trajectory.piecewise(breaks, coeffs, scalar, "lspb", info=info)


def lspb_via(points: ArrayLike, times: ArrayLike, acc: ArrayLike) -> Trajectory:
    """Linear segments through via points joined by parabolic blends (Craig Sec. 7.3, eq. 7.24-7.26).

    The points are joined by straight lines in time; at each interior point
    a blend of acceleration magnitude ``acc`` turns the velocity of one line
    into the next, centred on the point's time, so the path passes near the
    via point but not through it.  For the line from point j to point k of
    duration t_djk, with the via point k between j and l:

    v_jk = (q_k - q_j) / t_djk,  acc_k = SGN(v_kl - v_jk) |acc_k|,
    t_k = (v_kl - v_jk) / acc_k,  t_jk = t_djk - t_j / 2 - t_k / 2   (eq. 7.24)

    (t_k the blend time, t_jk the time on the line).  The first and the last
    segment are handled as Craig does, so that the motion starts at the first
    point and ends at the last, at rest: the whole first blend lies inside the
    first segment, acc_1 = SGN(q_2 - q_1) |acc_1|, and the blend's final
    velocity is the slope of the first line, acc_1 t_1 = (q_2 - q_1) /
    (t_d12 - t_1 / 2) (eq. 7.25), so that
    t_1 = t_d12 - sqrt(t_d12^2 - 2 (q_2 - q_1) / acc_1),
    v_12 = (q_2 - q_1) / (t_d12 - t_1 / 2), t_12 = t_d12 - t_1 - t_2 / 2 (eq. 7.26),
    and likewise, mirrored, for the last segment (Craig Sec. 7.3, "Linear
    function with parabolic blends for a path with via points").  With two
    points it is :func:`lspb`.

    Parameters
    ----------
    points : array_like, shape (k,) or (k, n)
        Positions, rad (or m), k >= 2.
    times : array_like, shape (k,)
        The times of the points, s, strictly increasing (the segment
        durations t_djk are their differences).
    acc : float or array_like
        Blend acceleration magnitudes, rad/s^2, > 0: one number, one per joint
        (shape (n,)), or one per point and joint (the shape of ``points``).

    Returns
    -------
    Trajectory
        Quadratic pieces, 2k - 1 per joint; ``info`` holds ``"blend_times"``
        (k, n), ``"velocities"`` (k - 1, n) of the lines, ``"linear_times"``
        (k - 1, n) the time spent on each line, ``"acc"`` (k, n) the signed
        blend accelerations, and ``"points"`` and ``"times"`` as given.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        For shapes that do not match, fewer than 2 points, times that do not
        increase, a non-positive or non-finite acceleration, or an
        acceleration too small for the path: the message names the segment
        whose blends would overlap, or the end blend that could not reach its
        line (with its least acceptable acceleration).

    Examples
    --------
    Three points; the blend at the middle one starts half its blend time
    early and the path cuts the corner:

    >>> path = lspb_via([0.0, 1.0, 0.0], [0.0, 1.0, 2.0], 20.0)
    >>> path.info["blend_times"][:, 0].round(4).tolist()
    [0.0513, 0.1026, 0.0513]
    >>> q, qd, qdd = path([0.0, 1.0, 2.0])
    >>> q.round(4).tolist(), (qd.round(12) + 0.0).tolist()   # the top of the blend, at rest, short of 1
    ([0.0, 0.9737, 0.0], [0.0, 0.0, 0.0])
    """
    P, T, scalar = _via_points(points, times)
    k, n = P.shape
    a = as_float_array(acc, "acc")
    A = _accelerations(a[:, None] if scalar and a.ndim == 1 else a, (k, n))  # one per point of a single joint
    if k == 2:
        if np.any(A[0] != A[1]):
            raise ValueError("acc must be the same at both ends of a single segment (it is one lspb)")
        path = lspb(P[0], P[1], T[1] - T[0], A[0])
        return _shift(path, T[0], scalar)
    td = np.diff(T)
    d = np.diff(P, axis=0)
    v = d / td[:, None]  # the lines through the interior points
    tb = np.zeros((k, n))
    a_signed = np.zeros((k, n))
    # first segment: the blend starts at rest at the first point and meets the line through the second
    for end, (i, j, dt) in {"first": (0, 1, td[0]), "last": (k - 1, k - 2, td[-1])}.items():
        dist = np.abs(P[j] - P[i])
        arg = dt * dt - 2.0 * dist / A[i]
        if np.any(arg < 0):
            c = int(np.argmax(arg < 0))
            least = 2.0 * dist[c] / (dt * dt)
            joint = "" if scalar else f" of joint {c + 1}"
            pair = "|q_2 - q_1| / t_d12^2" if end == "first" else f"|q_{k} - q_{k - 1}| / t_d{k - 1}{k}^2"
            raise ValueError(
                f"acc = {A[i, c]:g} at the {end} point{joint} is too small: its blend cannot reach the line to the "
                f"{'next' if end == 'first' else 'previous'} point in {dt:g} s; it needs at least "
                f"2 {pair} = {least:.6g}"
            )
        tb[i] = dt - np.sqrt(arg)
        seg = 0 if end == "first" else k - 2
        v[seg] = (P[j] - P[i]) / (dt - tb[i] / 2) * (1 if end == "first" else -1)
        a_signed[i] = np.sign(P[j] - P[i]) * A[i]  # towards the next point first; against the motion last
    dv = v[1:] - v[:-1]  # (k - 2, n), at the interior points
    a_signed[1:-1] = np.sign(dv) * A[1:-1]
    tb[1:-1] = np.abs(dv) / A[1:-1]
    linear = td[:, None] - tb[:-1] / 2 - tb[1:] / 2
    linear[0] -= tb[0] / 2
    linear[-1] -= tb[-1] / 2
    if np.any(linear < -1e-12 * td.max()):
        s, c = np.unravel_index(int(np.argmin(linear)), linear.shape)
        joint = "" if scalar else f" of joint {c + 1}"
        raise ValueError(
            f"acc is too small for segment {s} -> {s + 1}{joint}: the blends at its two ends would overlap "
            f"(the time left on its line would be {linear[s, c]:.4g} s); choose a larger acc"
        )
    # the pieces: blend 0, line 0, blend 1, line 1, ..., blend k - 1
    starts = [np.full(n, T[0]), T[0] + tb[0]]
    for i in range(1, k - 1):
        starts += [T[i] - tb[i] / 2, T[i] + tb[i] / 2]
    starts += [T[-1] - tb[-1], np.full(n, T[-1])]
    breaks = np.stack(starts)  # (2k, n)
    anchor_t = np.concatenate([[T[1]], T[1:-1]])  # line 0 passes through point 1 at T[1], line i through point i
    anchor_q = np.concatenate([P[1:2], P[1:-1]])

    def on_line(seg, t):
        return anchor_q[seg] + v[seg] * (t - anchor_t[seg])

    zero = np.zeros(n)
    pieces = [np.stack([P[0], zero, a_signed[0] / 2])]
    for seg in range(k - 1):
        pieces.append(np.stack([on_line(seg, breaks[2 * seg + 1]), v[seg], zero]))
        pieces.append(np.stack([on_line(seg, breaks[2 * seg + 2]), v[seg], a_signed[seg + 1] / 2]))
    info = {"blend_times": tb, "velocities": v, "linear_times": np.maximum(linear, 0.0), "acc": a_signed,
            "points": P, "times": T}
    return Trajectory.piecewise(breaks, np.stack(pieces), scalar, "lspb via points", info=info)


def _shift(path, t0, scalar):
    """The same trajectory started at t0 instead of 0."""
    if t0 == 0:
        return path
    return Trajectory.piecewise(path.breaks + t0, path._pieces, scalar, path.kind, info=path.info)


# --------------------------------------------------------------------------
# Cartesian straight lines (Craig Sec. 7.4)
# --------------------------------------------------------------------------


def _rotations_about(k, angles):
    """rot_axis(k, angle) for each angle, vectorised (Craig eq. 2.80): shape (m, 3, 3)."""
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * K + (1.0 - c) * (K @ K)


def cartesian_interpolate(T0: ArrayLike, T1: ArrayLike, s: ArrayLike) -> np.ndarray:
    """Frames on the straight line from ``T0`` to ``T1`` at the path fractions ``s`` (Craig Sec. 7.4).

    The origin moves along the segment, p(s) = p0 + s (p1 - p0); the
    orientation turns about one fixed axis: with (K, theta) the equivalent
    angle-axis of R0^T R1 (Craig eq. 2.81-2.82, theta in [0, pi], the shorter
    way), R(s) = R0 R_K(s theta) (eq. 2.80).  The axis R0 K, in the base
    frame, is the same for every s, so the orientation moves as steadily as
    the position.  Timing is separate: pass s(t) from any scalar trajectory,
    for example an :func:`lspb` from 0 to 1.

    Parameters
    ----------
    T0, T1 : array_like, shape (4, 4)
        The start and goal frames, translations in m.
    s : array_like, shape (m,)
        Path fractions in [0, 1]: 0 is ``T0``, 1 is ``T1``.

    Returns
    -------
    numpy.ndarray, shape (m, 4, 4)
        The frames.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If ``T0`` or ``T1`` is not a homogeneous transform, or ``s`` is not a
        finite vector with values in [0, 1].

    Examples
    --------
    Half way from the identity to a quarter turn about z and 1 m along x:

    >>> from robolib.transforms import rotz, transform
    >>> T = cartesian_interpolate(np.eye(4), transform(rotz(np.pi / 2), [1.0, 0.0, 0.0]), [0.5])
    >>> T[0, :3, 3].tolist(), round(float(np.degrees(np.arctan2(T[0, 1, 0], T[0, 0, 0]))), 9)
    ([0.5, 0.0, 0.0], 45.0)
    """
    from .transforms import to_angle_axis

    T0 = as_transform(T0, "T0")
    T1 = as_transform(T1, "T1")
    s = check_finite(as_float_array(s, "s"), "s")
    if s.ndim != 1:
        raise ValueError(f"s must be a vector of path fractions, shape (m,), got shape {s.shape}")
    if np.any((s < 0) | (s > 1)):
        raise ValueError(f"s must lie in [0, 1] (0 is T0, 1 is T1), got values from {s.min():g} to {s.max():g}")
    R0 = T0[:3, :3]
    k, theta = to_angle_axis(R0.T @ T1[:3, :3])
    out = np.zeros((len(s), 4, 4))
    out[:, :3, :3] = R0 @ _rotations_about(k, s * theta)
    out[:, :3, 3] = T0[:3, 3] + s[:, None] * (T1[:3, 3] - T0[:3, 3])
    out[:, 3, 3] = 1.0
    return out


def cartesian_line(T0: ArrayLike, T1: ArrayLike, n: int) -> np.ndarray:
    """``n`` frames evenly spaced on the straight line from ``T0`` to ``T1`` (Craig Sec. 7.4).

    Straight in position, the orientation turning about the fixed equivalent
    axis of R0^T R1: :func:`cartesian_interpolate` at s = 0, 1/(n-1), ..., 1.

    Parameters
    ----------
    T0, T1 : array_like, shape (4, 4)
        The start and goal frames, translations in m.
    n : int
        The number of frames, >= 2 (the two ends included).

    Returns
    -------
    numpy.ndarray, shape (n, 4, 4)
        The frames; the first is ``T0`` and the last ``T1`` (to rounding).

    Raises
    ------
    TypeError
        If ``n`` is not an integer, or a frame is not numeric.
    ValueError
        If ``n`` < 2, or a frame is not a homogeneous transform.

    Examples
    --------
    >>> from robolib.transforms import rotx, transform
    >>> Ts = cartesian_line(np.eye(4), transform(rotx(np.pi / 3), [0.3, 0.0, 0.6]), 4)
    >>> Ts.shape, Ts[:, :3, 3].round(6).tolist()
    ((4, 4, 4), [[0.0, 0.0, 0.0], [0.1, 0.0, 0.2], [0.2, 0.0, 0.4], [0.3, 0.0, 0.6]])
    >>> [round(float(np.degrees(np.arctan2(T[2, 1], T[1, 1]))), 9) for T in Ts]   # 20 degrees a step about x
    [0.0, 20.0, 40.0, 60.0]
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise TypeError(f"n must be an integer number of frames, got {type(n).__name__} {n!r}")
    if n < 2:
        raise ValueError(f"n must be >= 2 (the start and the goal at least), got {n}")
    return cartesian_interpolate(T0, T1, np.linspace(0.0, 1.0, int(n)))


# --------------------------------------------------------------------------
# the geometric problems of Cartesian paths (Craig Sec. 7.5)
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class PathProblem:
    """One geometric problem of a Cartesian path (Craig Sec. 7.5).

    Attributes
    ----------
    kind : str
        ``"unreachable"`` (Craig's type 1: points the arm cannot reach, in its
        workspace or within its joint limits), ``"joint rate"`` (type 2: rates
        beyond ``max_rate`` or a jump, near a singularity) or ``"solution"``
        (type 3: the path goes on only in another solution than the arm's).
    index : int
        The first path point concerned.
    t : float
        Its time, s.
    message : str
        What happened, in a sentence.

    Examples
    --------
    :func:`joint_path` makes them; printed, each says what happened where:

    >>> print(PathProblem("joint rate", 12, 0.24, "joint 4 turns at 9.3 rad/s, above 3.14 rad/s"))
    joint rate at point 12 (t = 0.24 s): joint 4 turns at 9.3 rad/s, above 3.14 rad/s
    """

    kind: str
    index: int
    t: float
    message: str

    def __str__(self):
        return f"{self.kind} at point {self.index} (t = {self.t:.4g} s): {self.message}"


@dataclass(frozen=True)
class JointPath:
    """The joint path that follows a Cartesian path, and the problems on the way (Craig Sec. 7.5).

    Made by :func:`joint_path`.

    Attributes
    ----------
    t : numpy.ndarray, shape (m,)
        The times of the path points, s.
    q : numpy.ndarray, shape (m, 6)
        The joint path followed from the start solution, rad, continuous (not
        wrapped into (-pi, pi]); NaN from the point where it cannot go on.
    qd : numpy.ndarray, shape (m, 6)
        Its joint rates by finite differences in t, rad/s; NaN where ``q`` is,
        and everywhere when only one point is followed.
    reachable : numpy.ndarray of bool, shape (m,)
        Whether the pose has any inverse-kinematics solution (the workspace).
    admissible : numpy.ndarray of bool, shape (m,)
        Whether it has a solution within the joint limits.
    candidates : numpy.ndarray, shape (m, 8, 6)
        The eight candidate solutions of each pose, rad, from
        :func:`robolib.inverse.ik_puma560_batch`.
    ok : numpy.ndarray of bool, shape (m, 8)
        Which candidates exist.
    followed : int
        How many points, from the start, the joint path follows.
    max_rate : float
        The joint-rate limit the rates were judged by, rad/s.
    problems : tuple of PathProblem
        What went wrong, in order along the path; empty for a good path.

    Examples
    --------
    A line that passes the PUMA's z0 axis (:func:`joint_path`'s example).  The
    wrist centre cannot enter the cylinder about z0 (points 4 to 6), but the
    arm stops before it: at point 2 its solution meets joint 3's limit and no
    solution within the limits reaches that point.  It follows two points of
    eleven.

    >>> from robolib.kinematics import fk
    >>> from robolib.models import puma560
    >>> arm = puma560()
    >>> T0 = fk(arm, np.radians([0, -30, 30, 0, 45, 0]))
    >>> T1 = T0.copy()
    >>> T1[:2, 3] *= -1
    >>> path = joint_path(arm, cartesian_line(T0, T1, 11))
    >>> path.q.shape, path.followed, path.feasible, path.kinds()
    ((11, 6), 2, False, ['unreachable'])
    >>> bool(np.isnan(path.q[2:]).all()), path.problems[0].index
    (True, 2)
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    reachable: np.ndarray
    admissible: np.ndarray
    candidates: np.ndarray = field(repr=False)
    ok: np.ndarray = field(repr=False)
    followed: int
    max_rate: float
    problems: tuple[PathProblem, ...]

    @property
    def feasible(self) -> bool:
        """Whether the arm can follow the whole path within its limits and ``max_rate``."""
        return not self.problems

    def kinds(self) -> list[str]:
        """The kinds of the problems, in order, each once.

        Returns
        -------
        list of str
            Among "unreachable", "joint rate" and "solution", Craig's three types (:class:`PathProblem`).

        Examples
        --------
        >>> from robolib.kinematics import fk
        >>> from robolib.models import puma560
        >>> T0 = fk(puma560(), np.radians([0, -30, 30, 0, 45, 0]))
        >>> T1 = T0.copy()
        >>> T1[:2, 3] *= -1       # through the z0 axis, where the wrist centre cannot go
        >>> joint_path(puma560(), cartesian_line(T0, T1, 11)).kinds()
        ['unreachable']
        """
        out: list[str] = []
        for p in self.problems:
            if p.kind not in out:
                out.append(p.kind)
        return out

    def __repr__(self):
        head = f"JointPath({len(self.t)} points, followed {self.followed}"
        if not self.problems:
            return head + ", no problems)"
        return head + "):\n" + "\n".join(f"  {p}" for p in self.problems)


def _track(start, cand, ok, lo, hi, jump_tol):
    """Follow the solution that starts at ``start``, choosing at each point the nearest admissible candidate.

    Returns (q (m, 6) with NaN after the loss, followed, cause): cause None,
    or (index, "unreachable" | "limits" | "solution" | "jump", joint).
    """
    m = cand.shape[0]
    q = np.full((m, 6), np.nan)
    q[0] = start
    prev = start
    for i in range(1, m):
        c = cand[i][ok[i]]
        if len(c) == 0:
            return q, i, (i, "unreachable", None)
        step = wrap_angle(c - prev, check=False)
        new = prev + step
        inside = np.all(in_limits(new, lo, hi), axis=1)
        size = np.max(np.abs(step), axis=1)
        near = size <= jump_tol
        good = near & inside
        if np.any(good):
            prev = new[int(np.argmin(np.where(good, size, np.inf)))]
            q[i] = prev
            continue
        if np.any(near):
            j = int(np.argmin(np.where(near, size, np.inf)))
            joint = int(np.argmax(~in_limits(new[j], lo, hi)))
            # the continuation leaves the limits: does another solution exist here?
            others = np.any(np.all(in_limits(shift_to_middle(c, lo, hi), lo, hi), axis=1))
            return q, i, (i, "solution" if others else "limits", joint)
        return q, i, (i, "jump", int(np.argmax(np.abs(step[int(np.argmin(size))]))))
    return q, m, None


def joint_path(
    arm: SerialArm,
    Ts: ArrayLike,
    q_start: ArrayLike | None = None,
    t: ArrayLike | None = None,
    max_rate: float = math.pi,
    jump_tol: float = math.pi / 2,
) -> JointPath:
    """Solve a Cartesian path of the PUMA 560 into a joint path, and report its geometric problems (Craig Sec. 7.5).

    Every pose ``Ts[i]`` is solved with :func:`robolib.inverse.ik_puma560_batch`.
    From the start solution the arm moves, point by point, to the candidate
    nearest (in the largest joint change, angles compared modulo 2 pi) that is
    within the joint limits and no more than ``jump_tol`` away, the way a
    controller would follow the path.  Three problems are reported, Craig's
    three types:

    1. ``"unreachable"``: points with no solution at all (outside the
       workspace), or, where the followed solution runs into a joint limit
       and no other solution is within the limits, out of reach within them;
    2. ``"joint rate"``: joint rates above ``max_rate``, or a jump larger than
       ``jump_tol`` between neighbouring points: near a singularity the rates
       needed grow without bound as the path comes closer to it;
    3. ``"solution"``: the followed solution runs into a joint limit while
       another solution is within the limits there: the path is reachable,
       but only in a different solution, which the arm cannot switch to in
       mid-path.

    Parameters
    ----------
    arm : SerialArm
        An arm with the PUMA 560 structure, such as :func:`robolib.models.puma560`
        (its joint limits ``Link.qlim`` are used).
    Ts : array_like, shape (m, 4, 4)
        The path, m >= 2 poses ^0_6 T (or ^0_T T with a tool), such as
        :func:`cartesian_line` gives.
    q_start : array_like, shape (6,), optional
        The configuration the arm is in at ``Ts[0]``, rad; it must reproduce
        ``Ts[0]`` and be within the limits.  By default every solution of
        ``Ts[0]`` within the limits is tried, and the one that follows the path
        furthest is kept (the first of them on a tie).
    t : array_like, shape (m,), optional
        The times of the points, s, strictly increasing; default evenly over 1 s.
    max_rate : float, optional
        The largest acceptable joint rate, rad/s, > 0.  The default, pi rad/s
        (180 deg/s), is a round figure, not PUMA 560 data: pass your robot's.
    jump_tol : float, optional
        The largest acceptable change of a joint between neighbouring points,
        rad, > 0.

    Returns
    -------
    JointPath
        The joint path, its rates, and the problems found.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``arm`` is not PUMA 560-like, ``Ts`` is not a stack of at least two
        homogeneous transforms, ``t`` is not increasing or of the wrong shape,
        ``q_start`` does not reproduce ``Ts[0]`` or is outside the limits,
        ``Ts[0]`` has no solution within the limits, or ``max_rate`` or
        ``jump_tol`` is not > 0.

    Examples
    --------
    A short straight line in front of the arm gives no problem:

    >>> from robolib.kinematics import fk
    >>> from robolib.models import puma560
    >>> arm = puma560()
    >>> T0 = fk(arm, np.radians([0, -30, 30, 0, 45, 0]))
    >>> T1 = T0.copy()
    >>> T1[:3, 3] += [0.0, 0.1, 0.05]
    >>> path = joint_path(arm, cartesian_line(T0, T1, 50), q_start=np.radians([0, -30, 30, 0, 45, 0]))
    >>> path.feasible, path.followed
    (True, 50)

    Through the z0 axis the wrist centre cannot pass (it stays d3 = 0.15 m away):

    >>> T2 = T0.copy()
    >>> T2[:3, 3] = [-T0[0, 3], -T0[1, 3], T0[2, 3]]
    >>> path = joint_path(arm, cartesian_line(T0, T2, 51))
    >>> "unreachable" in path.kinds(), bool(path.reachable[25])
    (True, False)
    """
    from .inverse import ik_puma560_batch
    from .kinematics import fk

    check_arm(arm)
    Ts = as_transform(Ts, "Ts", batch=True)
    m = Ts.shape[0]
    if m < 2:
        raise ValueError(f"Ts must hold at least 2 poses, got {m}")
    if t is None:
        times = np.linspace(0.0, 1.0, m)
    else:
        times = check_finite(as_float_array(t, "t"), "t")
        if times.shape != (m,):
            raise ValueError(f"t must have shape ({m},), one time per pose, got shape {times.shape}")
        if np.any(np.diff(times) <= 0):
            raise ValueError("t must increase strictly")
    max_rate = as_positive(max_rate, "max_rate")
    jump_tol = as_positive(jump_tol, "jump_tol")
    cand, ok = ik_puma560_batch(arm, Ts)  # (m, 8, 6), (m, 8): angles in (-pi, pi]
    lim = arm.qlim
    lo, hi = lim[:, 0], lim[:, 1]
    wrapped = shift_to_middle(cand, lo, hi)
    inside = ok & np.all(in_limits(wrapped, lo, hi), axis=2)
    reachable, admissible = ok.any(axis=1), inside.any(axis=1)
    if q_start is not None:
        q0 = as_vector(q_start, 6, "q_start")
        err = np.max(np.abs(fk(arm, q0) - Ts[0]))
        if err > 1e-6:
            raise ValueError(f"q_start must reproduce Ts[0] (fk(arm, q_start) = Ts[0]), but it is off by {err:.3g}")
        if not np.all(in_limits(q0, lo, hi)):
            raise ValueError(f"q_start must be within the joint limits, got {np.degrees(q0).round(3).tolist()} deg")
        starts = [q0]
    else:
        if not admissible[0]:
            raise ValueError("Ts[0] has no solution within the joint limits: there is nowhere to start")
        starts = list(wrapped[0][inside[0]])
    best = None
    for s0 in starts:
        run = _track(s0, cand, ok, lo, hi, jump_tol)
        if best is None or run[1] > best[1]:
            best = run
    q, followed, cause = best
    qd = np.full_like(q, np.nan)
    if followed >= 2:
        qd[:followed] = np.gradient(q[:followed], times[:followed], axis=0)
    problems = []
    if not reachable.all():
        i = int(np.argmin(reachable))
        count = int((~reachable).sum())
        problems.append(PathProblem(
            "unreachable", i, float(times[i]),
            f"{count} of the {m} points are outside the workspace: no joint values reach them",
        ))
    rates = np.where(np.isnan(qd), 0.0, np.abs(qd))
    fast = rates.max(axis=1) > max_rate
    if np.any(fast):
        i = int(np.argmax(fast))
        peak = float(rates.max())
        top = np.flatnonzero(rates.max(axis=0) >= 0.99 * peak) + 1  # the joints that share the peak, within 1 %
        which = f"joint {top[0]}" if len(top) == 1 else "joints " + ", ".join(map(str, top[:-1])) + f" and {top[-1]}"
        problems.append(PathProblem(
            "joint rate", i, float(times[i]),
            f"the joint rates exceed {max_rate:.4g} rad/s from here; {which} {'peaks' if len(top) == 1 else 'peak'} "
            f"at {peak:.4g} rad/s",
        ))
    if cause is not None:
        i, why, joint = cause
        if why == "jump":
            problems.append(PathProblem(
                "joint rate", i, float(times[i]),
                f"joint {joint + 1} would have to jump by more than {jump_tol:.4g} rad between two points: "
                "the path passes too close to a singularity",
            ))
        elif why == "solution":
            problems.append(PathProblem(
                "solution", i, float(times[i]),
                f"the arm's solution runs into the limit of joint {joint + 1} here; this point is "
                "reachable within the limits only in another solution",
            ))
        elif why == "limits":
            problems.append(PathProblem(
                "unreachable", i, float(times[i]),
                f"the arm's solution runs into the limit of joint {joint + 1} and no solution within the "
                "limits reaches this point",
            ))
        # why == "unreachable": point i has no solution at all, reported with the points outside the workspace
    problems.sort(key=lambda p: p.index)
    return JointPath(times, q, qd, reachable, admissible, cand, ok, followed, max_rate, tuple(problems))
