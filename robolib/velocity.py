"""Velocities, Jacobians and static forces (Craig, Chapter 5).

Conventions (GUIDE section 3):

* ``omega_i`` and ``v_i`` are the angular velocity of link *i* and the linear
  velocity of the origin of frame {i}, both expressed in frame {i}
  (Craig's ^i omega_i and ^i v_i).
* A Jacobian is 6 x n with the **linear rows first**: ``J @ qd`` is
  ``(v, omega)`` of the tool point.  When the arm has a tool frame the point
  is the tool frame's origin, otherwise the origin of frame {N}.
* ``f_tip`` and ``n_tip`` are the force and moment that the hand exerts on
  the environment, applied at the tool frame's origin and expressed in the
  tool frame (frame {N} without a tool): Craig's f_{N+1} and n_{N+1}.

Everything is in SI units and radians.
"""

import html
from dataclasses import dataclass

import numpy as np

from ._validate import as_float_array, as_joint_array, as_positive, as_rotation, as_vector, check_arm, check_finite
from .chain import cross, link_rotations_origins, outward_velocities
from .kinematics import link_frames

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
    """

    omega: np.ndarray
    v: np.ndarray
    omega_tool: np.ndarray
    v_tool: np.ndarray
    omega_0: np.ndarray
    v_0: np.ndarray

    def rows(self):
        """(frame label, omega, v) rows, the way the notes tabulate the propagation."""
        out = [(f"{{{i + 1}}}", self.omega[i], self.v[i]) for i in range(len(self.omega))]
        if self.omega_tool is not None:
            out.append(("{T}", self.omega_tool, self.v_tool))
        out.append(("hand, in {0}", self.omega_0, self.v_0))
        return out

    def __repr__(self):
        lines = [f"{'frame':<12} {'omega (rad/s)':<27} v (m/s), each in that frame"]
        for label, w, v in self.rows():
            lines.append(f"{label:<12} {_fmt_vec(w):<27} {_fmt_vec(v)}")
        return "\n".join(lines)

    def _repr_html_(self):
        body = "".join(
            f"<tr><td>{html.escape(label)}</td><td><code>{_fmt_vec(w)}</code></td><td><code>{_fmt_vec(v)}</code></td></tr>"
            for label, w, v in self.rows()
        )
        return (
            '<table class="robolib-velocities"><thead><tr><th>frame</th><th>&omega; (rad/s)</th>'
            f"<th>v (m/s)</th></tr></thead><tbody>{body}</tbody></table>"
        )


def propagate_velocities(arm, q, qd):
    """Propagate velocities outward from the base, link by link (Craig eq. 5.45-5.49).

    Revolute joint i+1:   ^{i+1}w_{i+1} = ^{i+1}_i R ^i w_i + qd_{i+1} ^{i+1}Z   (5.45)
                          ^{i+1}v_{i+1} = ^{i+1}_i R (^i v_i + ^i w_i x ^i P_{i+1})   (5.47)
    Prismatic joint i+1:  ^{i+1}w_{i+1} = ^{i+1}_i R ^i w_i   (5.48)
                          ^{i+1}v_{i+1} = ^{i+1}_i R (^i v_i + ^i w_i x ^i P_{i+1}) + qd_{i+1} ^{i+1}Z   (5.49)

    The base is at rest.  With a tool frame, one more step (with no joint)
    gives the tool's velocity.  ``q`` and ``qd`` have shape (n,); the result
    is a :class:`LinkVelocities` with a row per frame.

    >>> from robolib.models import planar_2link
    >>> lv = propagate_velocities(planar_2link(1.0, 1.0), [0.0, np.pi / 2], [1.0, 0.0])
    >>> lv.v_0.round(6).tolist()   # the tip, at (1, 1), moves along -x and +y
    [-1.0, 1.0, 0.0]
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


def jacobian(arm, q, frame="base", check=True):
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

    >>> from robolib.models import planar_2link
    >>> jacobian(planar_2link(1.0, 1.0), [0.0, np.pi / 2])[:2].round(6).tolist()
    [[-1.0, -1.0], [1.0, 0.0]]
    """
    if frame not in ("base", "tool"):
        raise ValueError(f'frame must be "base" or "tool", got {frame!r}')
    if check:
        check_arm(arm)
        q2, batched = as_joint_array(q, arm.n)
    else:  # the caller has validated arm and q (an iterative solver's inner loop)
        q2 = np.asarray(q, dtype=float)
        q2, batched = (q2, True) if q2.ndim == 2 else (q2[None, :], False)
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


def change_jacobian_frame(J, R_A_B):
    """^A J = [[R, 0], [0, R]] ^B J (Craig eq. 5.71), for a 6 x n Jacobian with linear rows first.

    ``R_A_B`` is frame {B} described in {A}.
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


def manipulability(J):
    """Yoshikawa's manipulability sqrt(det(J J^T)) of a k x n Jacobian (k <= n).

    It is the product of J's singular values, proportional to the area (or
    volume) of the velocity ellipse, and zero exactly at a singularity.  For a
    square J it equals |det J|.  Pass the rows that matter, e.g. ``J[:2]`` for
    the x-y velocity of a planar arm.
    """
    J = _as_jac(J)
    if J.shape[0] > J.shape[1]:
        raise ValueError(f"J must have no more rows than columns (k <= n), got shape {J.shape}; pass the rows you need")
    return float(np.prod(np.linalg.svd(J, compute_uv=False)))


def velocity_ellipse(J):
    """The ellipse (ellipsoid) of tool velocities J qd for unit joint rates |qd| = 1.

    Returns ``(radii, axes)``: the semi-axis lengths (J's singular values,
    largest first) and the unit directions as the columns of ``axes``.
    """
    U, s, _ = np.linalg.svd(_as_jac(J))
    return s, U[:, : len(s)]


def force_ellipse(J):
    """The ellipse of tip forces F that need unit joint torques |J^T F| = 1 (Craig eq. 5.96).

    Its semi-axes point along the same directions as the velocity ellipse's,
    with reciprocal lengths 1/sigma: the arm pushes hardest where it moves
    slowest.  At a singularity one radius is infinite (returned as ``inf``).
    """
    s, U = velocity_ellipse(J)
    with np.errstate(divide="ignore"):
        r = np.where(s > 1e-12 * max(1.0, s[0]), 1.0 / np.maximum(s, 1e-300), np.inf)
    return r, U


@dataclass
class Singularity:
    """The result of :func:`singularity`."""

    singular: bool
    rank: int
    sigma_min: float
    lost_direction: np.ndarray
    null_motion: np.ndarray
    reasons: list

    def __str__(self):
        if not self.singular:
            return f"not singular (rank {self.rank}, smallest singular value {self.sigma_min:.4g})"
        return f"singular (rank {self.rank}): " + "; ".join(self.reasons)


def singularity(arm, q, rows=None, tol=1e-6):
    """Is the arm at a singularity (Craig section 5.8), and why?

    The test is on the base-frame Jacobian restricted to ``rows`` (default all
    six; for a planar arm ``rows=(0, 1)`` asks about x-y motion of the tip, and
    ``rows=(0, 1, 5)`` about x, y and the orientation).  It is singular when
    its smallest singular value is below ``tol`` times the largest: then some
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
                    reasons.append(f"the axes of joints {a_ + 1} and {b_ + 1} are collinear (a workspace-interior singularity)")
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
            if np.linalg.norm(u) > geo and np.linalg.norm(w) > geo and np.linalg.norm(np.cross(u, w)) < 1e-6 * np.linalg.norm(u) * np.linalg.norm(w):
                how = "stretched out" if np.dot(u, w) > 0 else "folded back"
                reasons.append(
                    f"links {a_ + 1} and {b_ + 1} are {how} (joints {a_ + 1} and {b_ + 1} parallel, tool point in their plane): "
                    "a workspace-boundary singularity"
                )
        if not reasons:
            reasons.append("the columns of J are linearly dependent: the joint rates along null_motion move nothing")
    return Singularity(singular, rank, sigma_min, lost, null, reasons)


@dataclass
class StaticForces:
    """The inward static force iteration: ``f[i - 1]``, ``n[i - 1]`` are ^i f_i and ^i n_i; ``tau`` the joint torques."""

    f: np.ndarray
    n: np.ndarray
    tau: np.ndarray

    def __repr__(self):
        lines = ["link  f (N) in frame i                n (N m) in frame i                 tau"]
        for i in range(len(self.tau)):
            lines.append(f"{i + 1:>4}  {_fmt_vec(self.f[i])}  {_fmt_vec(self.n[i])}  {self.tau[i]:.4f}")
        return "\n".join(lines)


def static_torques(arm, q, f_tip=(0.0, 0.0, 0.0), n_tip=(0.0, 0.0, 0.0), trace=False):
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
