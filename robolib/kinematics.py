"""Forward kinematics with Craig's modified (proximal) Denavit-Hartenberg convention (Chapter 3).

A table row is ``(alpha_{i-1}, a_{i-1}, d_i, theta_i)`` in that order, as in
the notes' Fig. 3.8 and Fig. 3.21.  Angles in radians (rad), lengths in
metres (m).

The link transform (Craig eq. 3.6) is the product of two screw motions,

    ^{i-1}_i T = Screw_X(a_{i-1}, alpha_{i-1}) Screw_Z(d_i, theta_i),

and forward kinematics is their product along the chain (eq. 3.13).  The
constant first factor depends only on the link, so :class:`SerialArm` keeps
it; a batch of configurations is then propagated column by column, with one
numpy operation per axis and link, and no Python loop over the batch.

**Modified and standard DH.**  This is Craig's *modified (proximal)* DH
convention: frame {i} sits on joint axis i, at the proximal end of link i,
and the link transform is Rx(alpha_{i-1}) Dx(a_{i-1}) Rz(theta_i) Dz(d_i),
with the twist and length indexed by the link before the joint.  The
*standard (distal)* DH convention of Denavit and Hartenberg, used by Spong,
Hutchinson and Vidyasagar, by Paul, by Corke's Robotics Toolbox
``DHRobot`` built from ``RevoluteDH`` links, and by many other texts, puts
frame {i} at the distal end of link i, on joint axis i + 1, and multiplies
in the other order: Rz(theta_i) Dz(d_i) Dx(a_i) Rx(alpha_i).  The same four
numbers give a different matrix, and a table in one convention is not a
table in the other (the a and alpha columns move by one row, and the frames
are elsewhere): convert the frames, not just the columns.  Corke's
``RevoluteMDH`` links use Craig's convention.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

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
    "LIMIT_TOL",
    "in_limits",
    "shift_to_middle",
    "within_limits",
    "wrap_to_limits",
    "random_configurations",
    "common_normal",
]

#: The values ``Link.joint`` may take.
JOINT_TYPES = ("revolute", "prismatic")

#: How far past a joint limit a joint value may lie and still count as within it, rad or m
#: (:func:`in_limits`, and through it :func:`within_limits` and :func:`wrap_to_limits`).
#: Why 1e-9: an inverse-kinematics solution of a pose whose joint sits exactly on its limit
#: comes back a few ulps to either side (about 1e-15), and a solution 4e-16 past -160 degrees
#: must not be dropped; 1e-9 is far above that and far below anything a joint can resolve
#: (a thousandth of a degree is 1.7e-5 rad).
LIMIT_TOL = 1e-9


def in_limits(q: np.ndarray, lo: np.ndarray | float, hi: np.ndarray | float) -> np.ndarray:
    """Where joint values ``q`` lie within the closed interval [lo, hi], widened by :data:`LIMIT_TOL` on each side.

    The one test of a value against its limits, shared by :func:`within_limits`,
    :func:`wrap_to_limits` and trajectory planning.  No validation: the caller
    passes arrays that broadcast against each other (an arm's ``qlim[:, 0]`` and
    ``qlim[:, 1]`` against an (m, n) batch, say).

    Parameters
    ----------
    q : numpy.ndarray
        Joint values, rad or m.
    lo, hi : numpy.ndarray or float
        Lower and upper limits, broadcast against ``q``; infinite for no limit.

    Returns
    -------
    numpy.ndarray of bool
        Elementwise ``lo - LIMIT_TOL <= q <= hi + LIMIT_TOL``, in the broadcast shape.

    See Also
    --------
    within_limits : the same test for a whole configuration of an arm, validated.

    Examples
    --------
    A value a few ulps past its limit counts as on it; a microradian past does not:

    >>> in_limits(np.array([1.0 + 1e-15, 1.0 + 1e-6, -np.inf]), -1.0, 1.0).tolist()
    [True, False, False]
    """
    return (q >= lo - LIMIT_TOL) & (q <= hi + LIMIT_TOL)


def shift_to_middle(q: np.ndarray, lo: np.ndarray | float, hi: np.ndarray | float) -> np.ndarray:
    """Each angle moved by the multiple of 2 pi that brings it nearest the middle of [lo, hi].

    theta - 2 pi round((theta - middle) / 2 pi), with the middle taken as 0
    where either limit is infinite (no -inf + inf).  The shift that
    :func:`wrap_to_limits` tries for a revolute joint out of its limits, and
    that trajectory planning applies to every candidate.  No validation, as
    :func:`in_limits`.

    Parameters
    ----------
    q : numpy.ndarray
        Angles, rad.
    lo, hi : numpy.ndarray or float
        Lower and upper limits, rad, broadcast against ``q``; infinite for no limit.

    Returns
    -------
    numpy.ndarray
        The shifted angles, rad, in the broadcast shape.

    See Also
    --------
    wrap_to_limits : shifts only the revolute joints that are out of their limits, validated.

    Examples
    --------
    Around a middle of 90 degrees, 300 degrees becomes -60; with no limits, the middle is 0:

    >>> np.degrees(shift_to_middle(np.radians([300.0, 300.0]), np.radians([0.0, -np.inf]),
    ...                            np.radians([180.0, np.inf]))).round(6).tolist()
    [-60.0, -60.0]
    """
    bounded = np.isfinite(lo) & np.isfinite(hi)
    mid = 0.5 * (np.where(bounded, lo, 0.0) + np.where(bounded, hi, 0.0))  # 0 without limits (no -inf + inf)
    return q - 2 * np.pi * np.round((q - mid) / (2 * np.pi))


def link_transform(alpha: float, a: float, d: float, theta: float) -> np.ndarray:
    """^{i-1}_i T = Rx(alpha_{i-1}) Dx(a_{i-1}) Rz(theta_i) Dz(d_i) (Craig eq. 3.6).

    The transform of frame {i} described in frame {i-1} for one row of a
    modified DH table: a screw along and about X_{i-1} (length a_{i-1}, twist
    alpha_{i-1}), then a screw along and about Z_i (offset d_i, angle theta_i).

    Parameters
    ----------
    alpha : float
        Link twist alpha_{i-1}, rad: the angle from Z_{i-1} to Z_i about X_{i-1}.
    a : float
        Link length a_{i-1}, m: the distance from Z_{i-1} to Z_i along X_{i-1}.
    d : float
        Link offset d_i, m: the distance from X_{i-1} to X_i along Z_i.
    theta : float
        Joint angle theta_i, rad: the angle from X_{i-1} to X_i about Z_i.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ^{i-1}_i T, translation in m.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If an argument is not finite.

    Warnings
    --------
    This is Craig's modified (proximal) DH.  The standard (distal) DH of
    Spong, Paul and Corke's ``DHRobot`` with ``RevoluteDH`` links is
    Rz(theta_i) Dz(d_i) Dx(a_i) Rx(alpha_i), with frame {i} at the distal end
    of link i; the same four numbers give a different matrix (below).

    Examples
    --------
    >>> link_transform(0, 0.1, 0, np.pi / 2).round(3)
    array([[ 0. , -1. ,  0. ,  0.1],
           [ 1. ,  0. ,  0. ,  0. ],
           [ 0. ,  0. ,  1. ,  0. ],
           [ 0. ,  0. ,  0. ,  1. ]])

    It is the product of the two screws, in Craig's order, and not the
    standard-DH product:

    >>> from robolib.transforms import rotx, rotz, transform
    >>> screw_x = transform(rotx(0.3), [0.2, 0.0, 0.0])   # Rx(alpha) Dx(a)
    >>> screw_z = transform(rotz(0.5), [0.0, 0.0, 0.1])   # Rz(theta) Dz(d)
    >>> bool(np.allclose(link_transform(0.3, 0.2, 0.1, 0.5), screw_x @ screw_z, rtol=0, atol=1e-15))
    True
    >>> bool(np.allclose(link_transform(0.3, 0.2, 0.1, 0.5), screw_z @ screw_x, rtol=0))   # standard DH
    False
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

    The row is ``(alpha_{i-1}, a_{i-1}, d_i, theta_i)`` of Craig's modified
    (proximal) DH convention (Craig eq. 3.6): the twist and length describe
    the link *before* joint i, and frame {i} sits on joint axis i.

    Parameters
    ----------
    alpha : float
        Link twist alpha_{i-1}, rad.
    a : float
        Link length a_{i-1}, m.
    d : float
        Link offset d_i, m; for a prismatic joint, the offset the joint
        variable is added to.
    theta : float, optional
        Joint angle theta_i, rad; for a revolute joint, the offset the joint
        variable is added to.
    joint : {"revolute", "prismatic"}, optional
        The kind of joint i.
    mass : float, optional
        Link mass, kg, >= 0.
    com : array_like, shape (3,), optional
        Centre of mass, m, in frame {i}.
    inertia : array_like, shape (3, 3), optional
        Inertia tensor about the centre of mass, kg m^2, expressed in frame {i};
        symmetric and positive semi-definite.
    qlim : tuple of 2 float or None, optional
        Joint limits ``(lower, upper)`` with lower < upper: rad for a revolute
        joint, m for a prismatic one; None for no limits.

    Attributes
    ----------
    alpha, a, d, theta : float
        As given, as Python floats (rad, m, m, rad).
    joint : str
        ``"revolute"`` or ``"prismatic"``.
    mass : float
        kg.
    com : numpy.ndarray, shape (3,)
        m, read-only.
    inertia : numpy.ndarray, shape (3, 3)
        kg m^2, read-only.
    qlim : tuple of 2 float or None
        (lower, upper), rad or m.
    is_revolute : bool
        True for a revolute joint.

    Raises
    ------
    TypeError
        If ``alpha``, ``a``, ``d``, ``theta``, ``mass`` or a limit is not a
        real number, or ``com`` or ``inertia`` is not numeric.
    ValueError
        If ``joint`` is not one of :data:`JOINT_TYPES`, ``mass`` is negative,
        ``com`` is not shape (3,), ``inertia`` is not shape (3, 3), symmetric
        (within 1e-9 relative) and positive semi-definite, ``qlim`` is not a
        pair with lower < upper, or a value is not finite.

    Warnings
    --------
    Modified DH, not the standard (distal) DH of Spong, Paul or Corke's
    ``DHRobot`` with ``RevoluteDH`` links, whose row
    ``(theta_i, d_i, a_i, alpha_i)`` belongs to a frame at the distal end of
    link i (Rz(theta_i) Dz(d_i) Dx(a_i) Rx(alpha_i)).  A standard-DH table
    cannot be typed in here row by row.

    Examples
    --------
    >>> link = Link(np.pi / 2, 0.1, 0.0, qlim=(-1, 1))
    >>> link.is_revolute, link.qlim, link.com.tolist()
    (True, (-1.0, 1.0), [0.0, 0.0, 0.0])
    >>> Link(0.0, 0.0, 0.0, joint="screw")
    Traceback (most recent call last):
        ...
    ValueError: joint must be one of ('revolute', 'prismatic'), got 'screw'
    """

    alpha: float
    a: float
    d: float
    theta: float = 0.0
    joint: str = "revolute"
    mass: float = 0.0
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    qlim: tuple[float, float] | None = None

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
            raise ValueError(
                f"inertia must be positive semi-definite, got eigenvalues {np.linalg.eigvalsh(inertia).tolist()}"
            )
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
    def is_revolute(self) -> bool:
        """True for a revolute joint, False for a prismatic one."""
        return self.joint == "revolute"


class SerialArm:
    """A serial chain of :class:`Link` objects with an optional tool frame.

    ``tool`` is ^N_T T, the tool frame {T} in the last link frame {N}
    (Craig's ^W_T T); :func:`fk` includes it.

    The links are rows of a modified (proximal) DH table (Craig eq. 3.6); see
    the module docstring for how that differs from standard DH.  An arm never
    changes after construction.

    Parameters
    ----------
    links : iterable of Link
        The links 1..n, base first; at least one.
    tool : array_like, shape (4, 4), optional
        ^N_T T, a homogeneous transform (translation in m), or None for no
        tool: the tool point is then the origin of frame {N}.
    name : str, optional
        A label for printing.

    Attributes
    ----------
    links : tuple of Link
        The links, base first.
    tool : numpy.ndarray, shape (4, 4), or None
        ^N_T T, translation in m.
    name : str
        The label.
    n : int
        The number of joints.
    qlim : numpy.ndarray, shape (n, 2)
        Joint limits, rad (revolute) or m (prismatic); +-inf where none.
    joint_types : str
        One letter per joint, ``"R"`` or ``"P"``.

    Raises
    ------
    TypeError
        If an entry of ``links`` is not a :class:`Link`, or ``tool`` is not numeric.
    ValueError
        If ``links`` is empty, or ``tool`` is not a finite 4 x 4 homogeneous
        transform with an orthonormal rotation block.

    Examples
    --------
    A revolute joint then a prismatic one whose offset is 0.5 m:

    >>> arm = SerialArm([Link(0, 0, 0), Link(0, 0, 0.5, joint="prismatic", qlim=(0, 0.3))], name="RP")
    >>> arm, arm.n
    (SerialArm(name='RP', joints='RP'), 2)
    >>> arm.qlim.tolist()
    [[-inf, inf], [0.0, 0.3]]
    >>> fk(arm, [np.pi / 2, 0.2])[:3, 3].round(12).tolist()   # d_2 = 0.5 + 0.2 m
    [0.0, 0.0, 0.7]
    """

    def __init__(self, links: Iterable[Link], tool: ArrayLike | None = None, name: str = "") -> None:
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
    def n(self) -> int:
        """Number of joints."""
        return len(self.links)

    @property
    def qlim(self) -> np.ndarray:
        """Joint limits as an (n, 2) array (rad or m, lower then upper); +-inf where a link has none."""
        return np.array([link.qlim if link.qlim is not None else (-np.inf, np.inf) for link in self.links])

    @property
    def joint_types(self) -> str:
        """A string with one letter per joint: R (revolute) or P (prismatic)."""
        return "".join("R" if link.is_revolute else "P" for link in self.links)

    def __repr__(self) -> str:
        return f"SerialArm(name={self.name!r}, joints={self.joint_types!r})"

    def memo(self, key: Hashable, compute: Callable[[], Any]) -> Any:
        """A fact derived from this arm, computed by ``compute()`` on first use and kept.

        Other modules keep per-arm results here (the PUMA 560 parameters of the
        closed-form inverse kinematics, say) instead of reaching into the arm.
        The links and tool never change after construction, so nothing goes stale.

        Parameters
        ----------
        key : hashable
            The fact's name; one per fact and module.
        compute : callable
            ``compute()`` returns the fact; called once, on the first use of ``key``.

        Returns
        -------
        object
            What ``compute()`` returned the first time.

        Examples
        --------
        >>> from robolib.models import planar_2link
        >>> arm = planar_2link(1.0, 0.5)
        >>> arm.memo("reach", lambda: 1.0 + 0.5), arm.memo("reach", lambda: 0.0)
        (1.5, 1.5)
        """
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def dh_table(self) -> np.ndarray:
        """The DH table as an (n, 4) array with columns alpha_{i-1}, a_{i-1}, d_i, theta_i (offsets).

        Returns
        -------
        numpy.ndarray, shape (n, 4)
            One modified-DH row per link: rad, m, m, rad.  The theta column
            (revolute) or d column (prismatic) holds the constant offset only.

        Examples
        --------
        >>> from robolib.models import planar_2link
        >>> planar_2link(1.0, 0.5).dh_table().tolist()
        [[0.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
        """
        return np.array([[link.alpha, link.a, link.d, link.theta] for link in self.links])

    def joint_values(self, q: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """The (theta_i, d_i) of every row for joint values ``q`` (n,): two arrays of shape (n,).

        Each joint variable is added to its link's offset: to theta_i for a
        revolute joint, to d_i for a prismatic one.

        Parameters
        ----------
        q : array_like, shape (n,)
            Joint values, rad (revolute) or m (prismatic).

        Returns
        -------
        theta : numpy.ndarray, shape (n,)
            theta_i of every row, rad.
        d : numpy.ndarray, shape (n,)
            d_i of every row, m.

        Raises
        ------
        TypeError
            If ``q`` is not numeric.
        ValueError
            If ``q`` does not have shape (n,) or is not finite.

        Examples
        --------
        >>> arm = SerialArm([Link(0, 0, 0, theta=0.1), Link(0, 0, 0.5, joint="prismatic")])
        >>> [x.tolist() for x in arm.joint_values([1.0, 0.2])]
        [[1.1, 0.0], [0.0, 0.7]]
        """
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


def link_frames(arm: SerialArm, q: ArrayLike, check: bool = True) -> np.ndarray:
    """Every ^0_i T, i = 1..n (and ^0_T T last when the arm has a tool) (Craig eq. 3.13).

    Returns an array of shape (n, 4, 4) for one configuration, (m, n, 4, 4)
    for a batch ``q`` of shape (m, n); with a tool, n + 1 frames.  ``check=False``
    skips validating ``arm`` and ``q``, for callers in a loop that already have.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,) or (m, n)
        Joint values, rad (revolute) or m (prismatic); one configuration or a
        batch of m.
    check : bool, optional
        True (the default) validates ``arm`` and ``q``.  False skips that, for
        callers that have already validated them (an iterative solver's inner
        loop); ``q`` must then be a finite float array of shape (n,) or (m, n),
        or the result is undefined.

    Returns
    -------
    numpy.ndarray, shape (n, 4, 4) or (m, n, 4, 4); n + 1 frames with a tool
        ^0_1 T, ..., ^0_n T (then ^0_T T), translations in m.

    Raises
    ------
    TypeError
        With ``check=True``: if ``arm`` is not a :class:`SerialArm` or ``q`` is not numeric.
    ValueError
        With ``check=True``: if ``q`` does not have shape (n,) or (m, n), or is not finite.

    Examples
    --------
    The three-link planar arm: the origins of {1}, {2}, {3} and the tool,
    the last frame equal to :func:`fk`:

    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.1, 0.1, 0.05)
    >>> q = np.radians([30, 40, 30])
    >>> frames = link_frames(arm, q)
    >>> frames.shape, frames[:, :2, 3].round(4).tolist()
    ((4, 4, 4), [[0.0, 0.0], [0.0866, 0.05], [0.1208, 0.144], [0.1121, 0.1932]])
    >>> bool(np.allclose(frames[-1], fk(arm, q), rtol=0)), link_frames(arm, np.zeros((5, 3))).shape
    (True, (5, 4, 4, 4))
    """
    if check:
        check_arm(arm)
    q2, batched = as_joint_array(q, arm.n, check=check)
    if not batched:
        frames = _single_frames(arm, q2[0], keep_all=True)
        if arm.tool is not None:
            frames = np.concatenate([frames, (frames[-1] @ arm.tool)[None]])
        return frames
    frames = [_assemble(*axes) for axes in _frame_axes(arm, q2, keep_all=True)]
    if arm.tool is not None:
        frames.append(frames[-1] @ arm.tool)
    return np.stack(frames, axis=1)


def fk(arm: SerialArm, q: ArrayLike, check: bool = True) -> np.ndarray:
    """Forward kinematics: ^0_N T, times the tool transform if the arm has one (Craig eq. 3.13).

    ``q`` has shape (n,) for one configuration, giving (4, 4), or (m, n) for a
    batch, giving (m, 4, 4), computed without a Python loop over the batch.

    ``check=False`` skips validating ``arm`` and ``q``, for callers in a loop
    that already have (the iterations of :func:`robolib.inverse.ik_numeric`).

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,) or (m, n)
        Joint values, rad (revolute) or m (prismatic); one configuration or a
        batch of m.
    check : bool, optional
        True (the default) validates ``arm`` and ``q``.  False skips that, for
        callers that have already validated them; ``q`` must then be a finite
        float array of shape (n,) or (m, n), or the result is undefined.

    Returns
    -------
    numpy.ndarray, shape (4, 4) or (m, 4, 4)
        ^0_N T, or ^0_T T = ^0_N T ^N_T T with a tool; translation in m.

    Raises
    ------
    TypeError
        With ``check=True``: if ``arm`` is not a :class:`SerialArm` or ``q`` is not numeric.
    ValueError
        With ``check=True``: if ``q`` does not have shape (n,) or (m, n), or is not finite.

    Examples
    --------
    The notes' three-link planar arm (Fig. 3.8), tool position at
    theta = (30, 40, 30) degrees:

    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.1, 0.1, 0.05)
    >>> fk(arm, np.radians([30, 40, 30]))[:2, 3].round(4)
    array([0.1121, 0.1932])

    A batch gives one transform per row; stretched out, the tool is at
    L1 + L2 + L3 = 0.25 m:

    >>> fk(arm, np.radians([[30, 40, 30], [0, 0, 0]]))[:, :2, 3].round(4).tolist()
    [[0.1121, 0.1932], [0.25, 0.0]]
    """
    if check:
        check_arm(arm)
    q2, batched = as_joint_array(q, arm.n, check=check)
    if not batched:
        T = _single_frames(arm, q2[0], keep_all=False)
        return T @ arm.tool if arm.tool is not None else T
    X, Y, Z, P = _frame_axes(arm, q2, keep_all=False)
    if arm.tool is not None:
        R_tool, p_tool = arm.tool[:3, :3], arm.tool[:3, 3]
        P = P + p_tool[0] * X + p_tool[1] * Y + p_tool[2] * Z
        X, Y, Z = [R_tool[0, k] * X + R_tool[1, k] * Y + R_tool[2, k] * Z for k in range(3)]
    return _assemble(X, Y, Z, P)


def tool_in_station(T_B_S: ArrayLike, T_B_W: ArrayLike, T_W_T: ArrayLike) -> np.ndarray:
    """Where is the tool? ^S_T T = (^B_S T)^-1 ^B_W T ^W_T T (Craig eq. 3.18).

    ``T_B_S`` is the station in the base frame, ``T_B_W`` the wrist in the
    base frame (forward kinematics, ^0_N T) and ``T_W_T`` the tool in the
    wrist frame.

    Parameters
    ----------
    T_B_S : array_like, shape (4, 4)
        ^B_S T, the station frame {S} in the base frame {B}; translation in m.
    T_B_W : array_like, shape (4, 4)
        ^B_W T, the wrist frame {W} in {B}; translation in m.
    T_W_T : array_like, shape (4, 4)
        ^W_T T, the tool frame {T} in {W}; translation in m.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ^S_T T, the tool in the station frame; translation in m.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If an argument is not a finite 4 x 4 homogeneous transform with an
        orthonormal rotation block (within ``ROTATION_TOL``).

    See Also
    --------
    wrist_for_goal : the same equation solved for ^B_W T.

    Examples
    --------
    The station 0.5 m along x_B; the wrist at (0.5, 0.2, 0) m turned 90
    degrees about z; the tool 0.1 m along x_W, so 0.1 m along y_B.  The tool
    is then 0.3 m along y_S:

    >>> from robolib.transforms import rotz, transform
    >>> T_B_S = transform(np.eye(3), [0.5, 0.0, 0.0])
    >>> T_B_W = transform(rotz(np.pi / 2), [0.5, 0.2, 0.0])
    >>> T_W_T = transform(np.eye(3), [0.1, 0.0, 0.0])
    >>> (tool_in_station(T_B_S, T_B_W, T_W_T)[:3, 3].round(12) + 0.0).tolist()
    [0.0, 0.3, 0.0]
    """
    return inverse_transform(T_B_S) @ as_transform(T_B_W, "T_B_W") @ as_transform(T_W_T, "T_W_T")


def wrist_for_goal(T_B_S: ArrayLike, T_S_G: ArrayLike, T_W_T: ArrayLike) -> np.ndarray:
    """Where must the wrist go?  ^B_W T = ^B_S T ^S_G T (^W_T T)^-1 (eq. 3.18 solved for ^B_W T).

    Setting the tool frame {T} equal to the goal {G} in eq. 3.18 and solving
    for the wrist gives the pose that inverse kinematics must reach.

    Parameters
    ----------
    T_B_S : array_like, shape (4, 4)
        ^B_S T, the station frame {S} in the base frame {B}; translation in m.
    T_S_G : array_like, shape (4, 4)
        ^S_G T, the goal frame {G} in {S}; translation in m.
    T_W_T : array_like, shape (4, 4)
        ^W_T T, the tool frame {T} in the wrist frame {W}; translation in m.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ^B_W T, the wrist pose that puts {T} on {G}; translation in m.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If an argument is not a finite 4 x 4 homogeneous transform with an
        orthonormal rotation block (within ``ROTATION_TOL``).

    See Also
    --------
    tool_in_station : eq. 3.18 itself.

    Examples
    --------
    The round trip: the goal where :func:`tool_in_station` says the tool is
    gives the wrist pose back.

    >>> from robolib.transforms import rotz, transform
    >>> T_B_S, T_W_T = transform(np.eye(3), [0.5, 0.0, 0.0]), transform(np.eye(3), [0.1, 0.0, 0.0])
    >>> T_B_W = transform(rotz(np.pi / 2), [0.5, 0.2, 0.0])
    >>> T_S_G = tool_in_station(T_B_S, T_B_W, T_W_T)
    >>> bool(np.allclose(wrist_for_goal(T_B_S, T_S_G, T_W_T), T_B_W, rtol=0, atol=1e-12))
    True
    """
    return as_transform(T_B_S, "T_B_S") @ as_transform(T_S_G, "T_S_G") @ inverse_transform(T_W_T)


def wrap_to_limits(arm: SerialArm, q: ArrayLike) -> tuple[np.ndarray, bool | np.ndarray]:
    """Shift each revolute angle by a multiple of 2 pi into its joint limits where possible.

    Returns ``(q_wrapped, ok)``: ``q_wrapped`` has the shape of ``q`` (n,) or
    (m, n); ``ok`` (a bool, or an (m,) array) says whether every joint is then
    within its limits, read as :func:`within_limits` reads them (closed, and
    widened by :data:`LIMIT_TOL` on each side).  A revolute angle already
    within its limits is kept; one outside is replaced by the representative
    theta + 2 pi k nearest the middle of the range.  Prismatic joints are
    never shifted.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints, with limits ``Link.qlim`` (joints without limits are
        always within them).
    q : array_like, shape (n,) or (m, n)
        Joint values, rad (revolute) or m (prismatic).

    Returns
    -------
    q_wrapped : numpy.ndarray, shape (n,) or (m, n)
        ``q`` with revolute angles shifted by multiples of 2 pi where that
        brings them within their limits, rad or m.  An angle that no shift
        brings within its limits is left as it was.
    ok : bool or numpy.ndarray of bool, shape (m,)
        Whether every joint of ``q_wrapped`` (of each row) is within its limits.

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`SerialArm` or ``q`` is not numeric.
    ValueError
        If ``q`` does not have shape (n,) or (m, n), or is not finite.

    Examples
    --------
    The PUMA 560's theta1 range is [-160, 160] degrees and theta4's [-110, 170]:
    -200 degrees for theta1 becomes 160, but 200 for theta4 cannot be
    shifted in (200 - 360 = -160 is out too):

    >>> from robolib.models import puma560
    >>> arm = puma560()
    >>> q, ok = wrap_to_limits(arm, np.radians([-200, 0, 0, 0, 0, 0]))
    >>> np.degrees(q).round(6).tolist(), ok
    ([160.0, 0.0, 0.0, 0.0, 0.0, 0.0], True)
    >>> q, ok = wrap_to_limits(arm, np.radians([0, 0, 0, 200, 0, 0]))
    >>> np.degrees(q).round(6).tolist(), ok
    ([0.0, 0.0, 0.0, 200.0, 0.0, 0.0], False)
    """
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    lim = arm.qlim
    lo, hi = lim[:, 0], lim[:, 1]
    inside = in_limits(q2, lo, hi)
    shifted = shift_to_middle(q2, lo, hi)
    shifted_inside = in_limits(shifted, lo, hi)
    use = arm._revolute & ~inside & shifted_inside
    out = np.where(use, shifted, q2)
    ok = np.all(inside | use, axis=1)
    return (out, ok) if batched else (out[0], bool(ok[0]))


def limit_values(arm: SerialArm) -> tuple[tuple[float, float, float, bool], ...]:
    """Each joint's limits as :func:`wrap_to_limits` reads them, as Python floats for :func:`wrap_to_limits_values`.

    A building block of the float paths of other modules (the closed-form
    inverse kinematics of one pose, where numpy's per-call overhead
    dominates); it does not validate ``arm``.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.

    Returns
    -------
    tuple of (float, float, float, bool)
        Per joint (lower, upper, middle, revolute): the limits (rad or m,
        +-inf where there are none), the middle of the range that
        :func:`wrap_to_limits` shifts towards (0 where either limit is
        infinite), and whether the joint is revolute.

    Examples
    --------
    >>> from robolib.models import puma560
    >>> [(round(lo, 4), round(hi, 4), round(mid, 4), rev) for lo, hi, mid, rev in limit_values(puma560())[:2]]
    [(-2.7925, 2.7925, 0.0, True), (-3.927, 0.7854, -1.5708, True)]
    >>> limit_values(SerialArm([Link(0, 1, 0)]))
    ((-inf, inf, 0.0, True),)
    """
    return tuple(
        (lo, hi, 0.5 * (lo + hi) if math.isfinite(lo) and math.isfinite(hi) else 0.0, link.is_revolute)
        for (lo, hi), link in zip(arm.qlim.tolist(), arm.links)
    )


def wrap_to_limits_values(qs: Iterable[Iterable[float]], limits) -> list[list[float]]:
    """:func:`wrap_to_limits` on joint vectors given as lists of floats, keeping only those that fit.

    The float path's twin of :func:`wrap_to_limits` (``tests/test_inverse.py``
    checks the two equal): an angle within its limits is kept; one outside is
    moved by the multiple of 2 pi that brings it nearest the middle of its
    range, theta - 2 pi round((theta - middle) / 2 pi), and the joint vector is
    dropped if that does not fit either, or if a prismatic joint is out of its
    limits (with the slack :data:`LIMIT_TOL`, as there).  No validation: the
    inputs come from robolib's own computations.

    Parameters
    ----------
    qs : iterable of sequences of float
        Joint vectors, each of n values, rad (revolute) or m (prismatic).
    limits : sequence of (float, float, float, bool)
        :func:`limit_values` of the arm.

    Returns
    -------
    list of list of float
        The joint vectors that fit, shifted, in their order.

    Examples
    --------
    As :func:`wrap_to_limits`'s example: -200 degrees for the PUMA's theta1
    becomes 160, while 200 for theta4 cannot be shifted in, so that vector goes:

    >>> from robolib.models import puma560
    >>> kept = wrap_to_limits_values(np.radians([[-200, 0, 0, 0, 0, 0], [0, 0, 0, 200, 0, 0]]).tolist(),
    ...                              limit_values(puma560()))
    >>> np.degrees(kept).round(6).tolist()
    [[160.0, 0.0, 0.0, 0.0, 0.0, 0.0]]
    """
    tau = 2.0 * math.pi
    kept = []
    widened = [(lo - LIMIT_TOL, hi + LIMIT_TOL, mid, revolute) for lo, hi, mid, revolute in limits]
    for q in qs:
        q = list(q)
        for j, (lo_tol, hi_tol, mid, revolute) in enumerate(widened):
            x = q[j]
            if not lo_tol <= x <= hi_tol:
                if not revolute:
                    break
                x = x - tau * round((x - mid) / tau)
                if not lo_tol <= x <= hi_tol:
                    break
                q[j] = x
        else:
            kept.append(q)
    return kept


def within_limits(arm: SerialArm, q: ArrayLike) -> bool | np.ndarray:
    """True where every joint of ``q`` lies within its limits (no wrapping).

    The limits are closed intervals ``Link.qlim``, widened by :data:`LIMIT_TOL`
    on each side; a joint without limits is always within them.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    q : array_like, shape (n,) or (m, n)
        Joint values, rad (revolute) or m (prismatic).

    Returns
    -------
    bool or numpy.ndarray of bool, shape (m,)
        For one configuration a bool, for a batch one per row.

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`SerialArm` or ``q`` is not numeric.
    ValueError
        If ``q`` does not have shape (n,) or (m, n), or is not finite.

    See Also
    --------
    wrap_to_limits : shifts revolute angles by 2 pi into their limits first.

    Examples
    --------
    The PUMA 560's theta1 range is [-160, 160] degrees:

    >>> from robolib.models import puma560
    >>> within_limits(puma560(), np.radians([[0, 0, 0, 0, 0, 0], [170, 0, 0, 0, 0, 0]])).tolist()
    [True, False]
    """
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    lim = arm.qlim
    ok = np.all(in_limits(q2, lim[:, 0], lim[:, 1]), axis=1)
    return ok if batched else bool(ok[0])


def random_configurations(arm: SerialArm, m: int, seed: int | None = 0) -> np.ndarray:
    """``m`` configurations drawn uniformly within the joint limits, as an (m, n) array.

    Revolute joints without limits are drawn from [-pi, pi); a prismatic
    joint without limits is an error.  ``seed`` makes the draw reproducible.

    Parameters
    ----------
    arm : SerialArm
        The arm, n joints.
    m : int
        How many configurations, a whole number >= 1.
    seed : int or None, optional
        Seed of :func:`numpy.random.default_rng`; the same seed gives the same
        draw.  None draws fresh entropy.

    Returns
    -------
    numpy.ndarray, shape (m, n)
        Joint values, rad (revolute) or m (prismatic).

    Raises
    ------
    TypeError
        If ``arm`` is not a :class:`SerialArm` or ``m`` is not a real number.
    ValueError
        If ``m`` is not a whole number >= 1, or a prismatic joint has no limits.

    Examples
    --------
    >>> from robolib.models import puma560
    >>> arm = puma560()
    >>> Q = random_configurations(arm, 3, seed=1)
    >>> Q.shape, within_limits(arm, Q).tolist(), bool(np.array_equal(Q, random_configurations(arm, 3, seed=1)))
    ((3, 6), [True, True, True], True)
    """
    check_arm(arm)
    m_value = as_scalar(m, "m")
    if m_value != int(m_value):
        raise ValueError(f"m must be a whole number of configurations, got {m_value:g}")
    m = int(m_value)
    if m < 1:
        raise ValueError(f"m must be >= 1, got {m}")
    lim = arm.qlim.copy()
    free = ~np.isfinite(lim).all(axis=1)
    if np.any(free & ~arm._revolute):
        raise ValueError("a prismatic joint without limits cannot be sampled uniformly; give it qlim")
    lim[free] = (-math.pi, math.pi)
    rng = np.random.default_rng(seed)
    return lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((m, arm.n))


def common_normal(
    p1: ArrayLike, z1: ArrayLike, p2: ArrayLike, z2: ArrayLike, tol: float = 1e-12
) -> tuple[float, float, np.ndarray, np.ndarray, np.ndarray]:
    """Link length and twist between two joint axes (Craig Section 3.3).

    Axis 1 passes through ``p1`` with direction ``z1``, axis 2 through ``p2``
    with direction ``z2``.  Returns ``(a, alpha, foot1, foot2, x)``: the
    distance ``a`` >= 0 between the axes along their common normal, the
    twist ``alpha`` from ``z1`` to ``z2`` measured about the normal's
    direction ``x`` (from axis 1 towards axis 2), and the points where the
    normal meets each axis.  For parallel axes the normal through ``p1`` is
    used; for intersecting axes (a = 0) ``x`` is z1 x z2 normalised.

    Parameters
    ----------
    p1, p2 : array_like, shape (3,)
        A point on each axis, m.
    z1, z2 : array_like, shape (3,)
        The direction of each axis (any non-zero length; normalised here).
    tol : float, optional
        Below this norm a direction counts as zero, |z1 x z2| (of the unit
        directions) as parallel, and a distance (m) as zero.  The default,
        1e-12, is some ten thousand times the rounding noise of unit vectors
        and of lengths of about 1 m, so axes computed in floating point from
        a drawing that makes them parallel or intersecting are recognised as
        such, while a real offset of a nanometre still counts.

    Returns
    -------
    a : float
        The distance between the axes, m, >= 0: a_{i-1} when axis 1 is Z_{i-1}
        and axis 2 is Z_i.
    alpha : float
        The twist from ``z1`` to ``z2`` about ``x``, rad, in (-pi, pi].
    foot1, foot2 : numpy.ndarray, shape (3,)
        Where the common normal meets axis 1 and axis 2, m.
    x : numpy.ndarray, shape (3,)
        The unit direction of the normal, X_{i-1} in Craig's frame assignment.

    Raises
    ------
    TypeError
        If a point or direction is not numeric.
    ValueError
        If a point or direction does not have shape (3,) or is not finite, a
        direction is zero, or the two axes coincide (their normal is not
        defined).

    Examples
    --------
    Perpendicular skew axes 1 m apart; parallel axes 2 m apart; intersecting
    axes, where ``x`` is z1 x z2:

    >>> a, alpha, foot1, foot2, x = common_normal([0, 0, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0])
    >>> a, round(math.degrees(alpha), 6), foot2.tolist(), x.tolist()
    (1.0, -90.0, [1.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    >>> a, alpha, *_ = common_normal([0, 0, 0], [0, 0, 1], [0, 2, 5], [0, 0, 1])
    >>> a, alpha
    (2.0, 0.0)
    >>> a, alpha, foot1, foot2, x = common_normal([0, 0, 0], [0, 0, 1], [0, 0, 3], [1, 0, 0])
    >>> a, round(math.degrees(alpha), 6), foot1.tolist(), x.tolist()
    (0.0, 90.0, [0.0, 0.0, 3.0], [0.0, 1.0, 0.0])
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
    if a >= tol:  # "below tol" is zero, so a == tol is a distance
        x = normal / a
    elif np.linalg.norm(cross) >= tol:
        x = cross / np.linalg.norm(cross)
    else:
        raise ValueError("the axes coincide: their common normal is not defined")
    alpha = float(np.arctan2(np.dot(np.cross(z1, z2), x), np.dot(z1, z2)))
    return a, alpha, foot1, foot2, x
