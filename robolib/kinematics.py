"""Forward kinematics with Craig's modified (proximal) Denavit-Hartenberg convention (Chapter 3).

A table row is ``(alpha_{i-1}, a_{i-1}, d_i, theta_i)`` in that order, as in
the notes' Fig. 3.8 and Fig. 3.21.  Angles in radians, lengths in metres.

The link transform (Craig eq. 3.6) is the product of two screw motions,

    ^{i-1}_i T = Screw_X(a_{i-1}, alpha_{i-1}) Screw_Z(d_i, theta_i),

and forward kinematics is their product along the chain (eq. 3.13).  The
constant first factor depends only on the link, so :class:`SerialArm` keeps
it; a batch of configurations is then propagated column by column, with one
numpy operation per axis and link, and no Python loop over the batch.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ._validate import as_joint_array, as_matrix, as_scalar, as_transform, as_vector, check_arm
from .chain import link_transforms
from .transforms import inverse_transform

__all__ = [
    "link_transform",
    "Link",
    "SerialArm",
    "fk",
    "link_frames",
    "tool_in_station",
    "wrist_for_goal",
    "within_limits",
    "wrap_to_limits",
    "random_configurations",
    "common_normal",
]

JOINT_TYPES = ("revolute", "prismatic")


def link_transform(alpha, a, d, theta):
    """^{i-1}_i T = Rx(alpha_{i-1}) Dx(a_{i-1}) Rz(theta_i) Dz(d_i) (Craig eq. 3.6).

    >>> link_transform(0, 0.1, 0, np.pi / 2).round(3)
    array([[ 0. , -1. ,  0. ,  0.1],
           [ 1. ,  0. ,  0. ,  0. ],
           [ 0. ,  0. ,  1. ,  0. ],
           [ 0. ,  0. ,  0. ,  1. ]])
    """
    alpha, a = as_scalar(alpha, "alpha"), as_scalar(a, "a")
    d, theta = as_scalar(d, "d"), as_scalar(theta, "theta")
    return link_transforms(alpha, a, np.array([d]), np.array([theta]))[0]


@dataclass(frozen=True)
class Link:
    """One row of a modified DH table, with the link's mass properties.

    ``theta`` (revolute) or ``d`` (prismatic) is the constant offset to which
    the joint variable is added.  ``com`` is the centre of mass and
    ``inertia`` the inertia tensor about it, both in the link's own frame {i}.
    ``qlim`` is ``(lower, upper)`` in radians or metres, or None.
    """

    alpha: float
    a: float
    d: float
    theta: float = 0.0
    joint: str = "revolute"
    mass: float = 0.0
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    qlim: tuple = None

    def __post_init__(self):
        set_ = lambda name, value: object.__setattr__(self, name, value)  # noqa: E731
        for name in ("alpha", "a", "d", "theta"):
            set_(name, as_scalar(getattr(self, name), name))
        if self.joint not in JOINT_TYPES:
            raise ValueError(f"joint must be one of {JOINT_TYPES}, got {self.joint!r}")
        mass = as_scalar(self.mass, "mass")
        if mass < 0:
            raise ValueError(f"mass must be >= 0, got {mass}")
        set_("mass", mass)
        com = as_vector(self.com, 3, "com")
        com.setflags(write=False)
        set_("com", com)
        inertia = as_matrix(self.inertia, (3, 3), "inertia")
        if np.max(np.abs(inertia - inertia.T)) > 1e-9 * max(1.0, np.max(np.abs(inertia))):
            raise ValueError(f"inertia must be symmetric, got {inertia.tolist()}")
        if np.min(np.linalg.eigvalsh(inertia)) < -1e-12 * max(1.0, np.max(np.abs(inertia))):
            raise ValueError(f"inertia must be positive semi-definite, got eigenvalues {np.linalg.eigvalsh(inertia).tolist()}")
        inertia.setflags(write=False)
        set_("inertia", inertia)
        if self.qlim is not None:
            if np.ndim(self.qlim) != 1 or len(self.qlim) != 2:
                raise ValueError(f"qlim must be (lower, upper), got {self.qlim!r}")
            lo, hi = (as_scalar(v, "qlim") for v in self.qlim)
            if not lo < hi:
                raise ValueError(f"qlim must be (lower, upper) with lower < upper, got {self.qlim!r}")
            set_("qlim", (lo, hi))

    @property
    def is_revolute(self):
        return self.joint == "revolute"


class SerialArm:
    """A serial chain of :class:`Link` objects with an optional tool frame.

    ``tool`` is ^N_T T, the tool frame {T} in the last link frame {N}
    (Craig's ^W_T T); :func:`fk` includes it.
    """

    def __init__(self, links, tool=None, name=""):
        links = list(links)
        if not links:
            raise ValueError("links must hold at least one Link, got none")
        for i, link in enumerate(links):
            if not isinstance(link, Link):
                raise TypeError(f"links[{i}] must be a Link, got {type(link).__name__}")
        self.links = tuple(links)
        self.tool = None if tool is None else as_transform(tool, "tool")
        self.name = str(name)
        # Constant parts of every row, cached for fk: cos and sin of the twist,
        # the link length, the offsets, and which joints are revolute.
        table = self.dh_table()
        self._alpha, self._a, self._d, self._theta = table.T.copy()
        self._ca, self._sa = np.cos(self._alpha), np.sin(self._alpha)
        # Twists that are exact multiples of 90 degrees get exact cosines and
        # sines (np.cos(pi/2) is 6e-17, not 0), so that zeros stay zeros.
        for k, alpha in enumerate(self._alpha):
            quarter = alpha / (np.pi / 2)
            if abs(quarter - round(quarter)) < 1e-12:
                self._ca[k], self._sa[k] = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][int(round(quarter)) % 4]
        self._revolute = np.array([link.is_revolute for link in self.links])
        # Plain-float copies for the single-configuration path.
        self._ca, self._sa = self._ca.tolist(), self._sa.tolist()
        self._a, self._d, self._theta = self._a.tolist(), self._d.tolist(), self._theta.tolist()
        self._revolute_list = self._revolute.tolist()
        self._memo = {}

    @property
    def n(self):
        """Number of joints."""
        return len(self.links)

    @property
    def qlim(self):
        """Joint limits as an (n, 2) array; +-inf where a link has none."""
        return np.array([link.qlim if link.qlim is not None else (-np.inf, np.inf) for link in self.links])

    @property
    def joint_types(self):
        """A string with one letter per joint: R (revolute) or P (prismatic)."""
        return "".join("R" if link.is_revolute else "P" for link in self.links)

    def __repr__(self):
        return f"SerialArm(name={self.name!r}, joints={self.joint_types!r})"

    def memo(self, key, compute):
        """A fact derived from this arm, computed by ``compute()`` on first use and kept.

        Other modules keep per-arm results here (the PUMA 560 parameters of the
        closed-form inverse kinematics, say) instead of reaching into the arm.
        The links and tool never change after construction, so nothing goes stale.

        >>> from robolib.models import planar_2link
        >>> arm = planar_2link(1.0, 0.5)
        >>> arm.memo("reach", lambda: 1.0 + 0.5), arm.memo("reach", lambda: 0.0)
        (1.5, 1.5)
        """
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def dh_table(self):
        """The DH table as an (n, 4) array with columns alpha_{i-1}, a_{i-1}, d_i, theta_i (offsets)."""
        return np.array([[link.alpha, link.a, link.d, link.theta] for link in self.links])

    def joint_values(self, q):
        """The (theta_i, d_i) of every row for joint values ``q`` (n,): two arrays of shape (n,)."""
        q = as_vector(q, self.n, "q")
        theta0, d0 = np.array(self._theta), np.array(self._d)
        theta = np.where(self._revolute, theta0 + q, theta0)
        d = np.where(self._revolute, d0, d0 + q)
        return theta, d


def _frame_axes(arm, q, keep_all):
    """Propagate the frames along the chain for a batch ``q`` (m, n).

    Each frame is kept as its three unit axes X, Y, Z and origin P, every one
    an array of shape (3, m).  One link applies eq. 3.6 as two screws:

    * Screw_X(a, alpha): the origin moves by a along X; Y and Z turn by alpha about X.
    * Screw_Z(d, theta): X and Y turn by theta about Z; the origin moves by d along Z.

    Returns the final (X, Y, Z, P), or the list of them for every frame when
    ``keep_all`` is true.  The same numbers as :func:`robolib.chain.link_transforms`
    multiplied along the chain (``tests/test_chain.py``), without building a 4 x 4
    matrix per link: the batch path of :func:`fk` (``bench/bench_kinematics.py``).
    """
    m = q.shape[0]
    X = np.zeros((3, m))
    Y = np.zeros((3, m))
    Z = np.zeros((3, m))
    X[0], Y[1], Z[2] = 1.0, 1.0, 1.0
    P = np.zeros((3, m))
    out = []
    for i in range(arm.n):
        ca, sa, a = arm._ca[i], arm._sa[i], arm._a[i]
        if a != 0.0:
            P = P + a * X
        if sa != 0.0 or ca != 1.0:
            Y, Z = ca * Y + sa * Z, ca * Z - sa * Y
        if arm._revolute_list[i]:
            theta = q[:, i] + arm._theta[i] if arm._theta[i] != 0.0 else q[:, i]
            d = arm._d[i]
        else:
            theta = arm._theta[i]
            d = q[:, i] + arm._d[i]
        ct, st = np.cos(theta), np.sin(theta)
        X, Y = ct * X + st * Y, ct * Y - st * X
        if np.ndim(d) or d != 0.0:
            P = P + d * Z
        if keep_all:
            out.append((X, Y, Z, P))
    return out if keep_all else (X, Y, Z, P)


def _assemble(X, Y, Z, P):
    """(3, m) axes and origin to an (m, 4, 4) stack of transforms."""
    m = X.shape[1]
    T = np.empty((m, 4, 4))
    T[:, :3, 0] = X.T
    T[:, :3, 1] = Y.T
    T[:, :3, 2] = Z.T
    T[:, :3, 3] = P.T
    T[:, 3, :3] = 0.0
    T[:, 3, 3] = 1.0
    return T


def _single_frames(arm, q, keep_all):
    """:func:`_frame_axes` for one configuration ``q`` (n,), in plain Python floats.

    For a single configuration, numpy's per-call overhead dominates, so the
    same two screws per link are applied to floats.  Returns the final
    (4, 4) transform, or the (n, 4, 4) stack of every ^0_i T when ``keep_all``.
    """
    xx, xy, xz, yx, yy, yz, zx, zy, zz = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    px = py = pz = 0.0
    frames = []
    cos, sin = math.cos, math.sin
    for i, qi in enumerate(q.tolist()):
        ca, sa, a = arm._ca[i], arm._sa[i], arm._a[i]
        if a != 0.0:
            px, py, pz = px + a * xx, py + a * xy, pz + a * xz
        if sa != 0.0 or ca != 1.0:
            yx, yy, yz, zx, zy, zz = (
                ca * yx + sa * zx, ca * yy + sa * zy, ca * yz + sa * zz,
                ca * zx - sa * yx, ca * zy - sa * yy, ca * zz - sa * yz,
            )
        if arm._revolute_list[i]:
            theta, d = qi + arm._theta[i], arm._d[i]
        else:
            theta, d = arm._theta[i], qi + arm._d[i]
        ct, st = cos(theta), sin(theta)
        xx, xy, xz, yx, yy, yz = (
            ct * xx + st * yx, ct * xy + st * yy, ct * xz + st * yz,
            ct * yx - st * xx, ct * yy - st * xy, ct * yz - st * xz,
        )
        if d != 0.0:
            px, py, pz = px + d * zx, py + d * zy, pz + d * zz
        if keep_all:
            frames.append([[xx, yx, zx, px], [xy, yy, zy, py], [xz, yz, zz, pz], [0.0, 0.0, 0.0, 1.0]])
    if keep_all:
        return np.array(frames)
    return np.array([[xx, yx, zx, px], [xy, yy, zy, py], [xz, yz, zz, pz], [0.0, 0.0, 0.0, 1.0]])


def _joints(arm, q, check):
    """``q`` as a batch (m, n) and whether it was one; validated unless the caller already has."""
    if check:
        check_arm(arm)
        return as_joint_array(q, arm.n)
    q2 = np.asarray(q, dtype=float)
    return (q2, True) if q2.ndim == 2 else (q2[None, :], False)


def link_frames(arm, q, check=True):
    """Every ^0_i T, i = 1..n (and ^0_T T last when the arm has a tool) (Craig eq. 3.13).

    Returns an array of shape (n, 4, 4) for one configuration, (m, n, 4, 4)
    for a batch ``q`` of shape (m, n); with a tool, n + 1 frames.  ``check=False``
    skips validating ``arm`` and ``q``, for callers in a loop that already have.
    """
    q2, batched = _joints(arm, q, check)
    if not batched:
        frames = _single_frames(arm, q2[0], keep_all=True)
        if arm.tool is not None:
            frames = np.concatenate([frames, (frames[-1] @ arm.tool)[None]])
        return frames
    frames = [_assemble(*axes) for axes in _frame_axes(arm, q2, keep_all=True)]
    if arm.tool is not None:
        frames.append(frames[-1] @ arm.tool)
    return np.stack(frames, axis=1)


def fk(arm, q, check=True):
    """Forward kinematics: ^0_N T, times the tool transform if the arm has one (Craig eq. 3.13).

    ``q`` has shape (n,) for one configuration, giving (4, 4), or (m, n) for a
    batch, giving (m, 4, 4), computed without a Python loop over the batch.

    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.1, 0.1, 0.05)
    >>> fk(arm, np.radians([30, 40, 30]))[:2, 3].round(4)
    array([0.1121, 0.1932])

    ``check=False`` skips validating ``arm`` and ``q``, for callers in a loop
    that already have (the iterations of :func:`robolib.inverse.ik_numeric`).
    """
    q2, batched = _joints(arm, q, check)
    if not batched:
        T = _single_frames(arm, q2[0], keep_all=False)
        return T @ arm.tool if arm.tool is not None else T
    X, Y, Z, P = _frame_axes(arm, q2, keep_all=False)
    if arm.tool is not None:
        R_tool, p_tool = arm.tool[:3, :3], arm.tool[:3, 3]
        P = P + p_tool[0] * X + p_tool[1] * Y + p_tool[2] * Z
        X, Y, Z = [R_tool[0, k] * X + R_tool[1, k] * Y + R_tool[2, k] * Z for k in range(3)]
    return _assemble(X, Y, Z, P)


def tool_in_station(T_B_S, T_B_W, T_W_T):
    """Where is the tool? ^S_T T = (^B_S T)^-1 ^B_W T ^W_T T (Craig eq. 3.18).

    ``T_B_S`` is the station in the base frame, ``T_B_W`` the wrist in the
    base frame (forward kinematics, ^0_N T) and ``T_W_T`` the tool in the
    wrist frame.
    """
    return inverse_transform(T_B_S) @ as_transform(T_B_W, "T_B_W") @ as_transform(T_W_T, "T_W_T")


def wrist_for_goal(T_B_S, T_S_G, T_W_T):
    """Where must the wrist go?  ^B_W T = ^B_S T ^S_G T (^W_T T)^-1 (eq. 3.18 solved for ^B_W T).

    Setting the tool frame {T} equal to the goal {G} in eq. 3.18 and solving
    for the wrist gives the pose that inverse kinematics must reach.
    """
    return as_transform(T_B_S, "T_B_S") @ as_transform(T_S_G, "T_S_G") @ inverse_transform(T_W_T)


def wrap_to_limits(arm, q):
    """Shift each revolute angle by a multiple of 2 pi into its joint limits where possible.

    Returns ``(q_wrapped, ok)``: ``q_wrapped`` has the shape of ``q`` (n,) or
    (m, n); ``ok`` (a bool, or an (m,) array) says whether every joint is then
    within its limits.  A revolute angle already within its limits is kept; one
    outside is replaced by the representative theta + 2 pi k nearest the
    middle of the range.  Prismatic joints are never shifted.
    """
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    lim = arm.qlim
    lo, hi = lim[:, 0], lim[:, 1]
    inside = (q2 >= lo) & (q2 <= hi)
    mid = np.where(np.isfinite(lo) & np.isfinite(hi), 0.5 * (lo + hi), 0.0)
    shifted = q2 - 2 * np.pi * np.round((q2 - mid) / (2 * np.pi))
    shifted_inside = (shifted >= lo) & (shifted <= hi)
    use = arm._revolute & ~inside & shifted_inside
    out = np.where(use, shifted, q2)
    ok = np.all(inside | use, axis=1)
    return (out, ok) if batched else (out[0], bool(ok[0]))


def within_limits(arm, q):
    """True where every joint of ``q`` lies within its limits (no wrapping)."""
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    lim = arm.qlim
    ok = np.all((q2 >= lim[:, 0]) & (q2 <= lim[:, 1]), axis=1)
    return ok if batched else bool(ok[0])


def random_configurations(arm, m, seed=0):
    """``m`` configurations drawn uniformly within the joint limits, as an (m, n) array.

    Revolute joints without limits are drawn from [-pi, pi); a prismatic
    joint without limits is an error.  ``seed`` makes the draw reproducible.
    """
    check_arm(arm)
    m = int(as_scalar(m, "m"))
    if m < 1:
        raise ValueError(f"m must be >= 1, got {m}")
    lim = arm.qlim.copy()
    free = ~np.isfinite(lim).all(axis=1)
    if np.any(free & ~arm._revolute):
        raise ValueError("a prismatic joint without limits cannot be sampled uniformly; give it qlim")
    lim[free] = (-math.pi, math.pi)
    rng = np.random.default_rng(seed)
    return lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((m, arm.n))


def common_normal(p1, z1, p2, z2, tol=1e-12):
    """Link length and twist between two joint axes (Craig Section 3.3).

    Axis 1 passes through ``p1`` with direction ``z1``, axis 2 through ``p2``
    with direction ``z2``.  Returns ``(a, alpha, foot1, foot2, x)``: the
    distance ``a`` >= 0 between the axes along their common normal, the
    twist ``alpha`` from ``z1`` to ``z2`` measured about the normal's
    direction ``x`` (from axis 1 towards axis 2), and the points where the
    normal meets each axis.  For parallel axes the normal through ``p1`` is
    used; for intersecting axes (a = 0) ``x`` is z1 x z2 normalised.
    """
    p1, p2 = as_vector(p1, 3, "p1"), as_vector(p2, 3, "p2")
    z1, z2 = as_vector(z1, 3, "z1"), as_vector(z2, 3, "z2")
    for name, z in (("z1", z1), ("z2", z2)):
        if np.linalg.norm(z) < tol:
            raise ValueError(f"{name} must be a non-zero direction, got {z.tolist()}")
    z1, z2 = z1 / np.linalg.norm(z1), z2 / np.linalg.norm(z2)
    cross = np.cross(z1, z2)
    w = p2 - p1
    if np.linalg.norm(cross) < tol:  # parallel: any normal; take the one through p1
        t2 = float(np.dot(w, z2)) * -1.0
        foot1, foot2 = p1, p2 + t2 * z2
    else:
        # Solve foot1 = p1 + s z1, foot2 = p2 + t z2 with (foot2 - foot1) orthogonal to both axes.
        A = np.array([[z1 @ z1, -(z1 @ z2)], [z1 @ z2, -(z2 @ z2)]])
        s, t = np.linalg.solve(A, [w @ z1, w @ z2])
        foot1, foot2 = p1 + s * z1, p2 + t * z2
    normal = foot2 - foot1
    a = float(np.linalg.norm(normal))
    if a > tol:
        x = normal / a
    elif np.linalg.norm(cross) >= tol:
        x = cross / np.linalg.norm(cross)
    else:
        raise ValueError("the axes coincide: their common normal is not defined")
    alpha = float(np.arctan2(np.dot(np.cross(z1, z2), x), np.dot(z1, z2)))
    return a, alpha, foot1, foot2, x
