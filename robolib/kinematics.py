"""Forward kinematics with Craig's modified (proximal) Denavit-Hartenberg convention (Chapter 3).

A table row is ``(alpha_{i-1}, a_{i-1}, d_i, theta_i)`` in that order, as in
the notes' Fig. 3.8 and Fig. 3.21.  Angles in radians, lengths in metres.
"""

from dataclasses import dataclass, field

import numpy as np

from ._validate import as_joint_array, as_matrix, as_scalar, as_transform, as_vector
from .transforms import inverse

__all__ = ["link_transform", "Link", "SerialArm", "fk", "link_frames", "tool_in_station"]

JOINT_TYPES = ("revolute", "prismatic")


def _link_transforms(alpha, a, d, theta):
    """Vectorised eq. 3.6: ``d`` and ``theta`` are arrays of shape (m,); returns (m, 4, 4)."""
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    T = np.zeros(theta.shape + (4, 4))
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
    return T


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
    return _link_transforms(alpha, a, np.array([d]), np.array([theta]))[0]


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

    @property
    def n(self):
        """Number of joints."""
        return len(self.links)

    @property
    def qlim(self):
        """Joint limits as an (n, 2) array; +-inf where a link has none."""
        return np.array([link.qlim if link.qlim is not None else (-np.inf, np.inf) for link in self.links])

    def __repr__(self):
        kinds = "".join("R" if link.is_revolute else "P" for link in self.links)
        return f"SerialArm(name={self.name!r}, joints={kinds!r})"

    def dh_table(self):
        """The DH table as an (n, 4) array with columns alpha_{i-1}, a_{i-1}, d_i, theta_i (offsets)."""
        return np.array([[link.alpha, link.a, link.d, link.theta] for link in self.links])


def _check_arm(arm):
    if not isinstance(arm, SerialArm):
        raise TypeError(f"arm must be a SerialArm, got {type(arm).__name__}")


def _frames(arm, q):
    """All ^{i-1}_i T for a batch q of shape (m, n): a list of n arrays (m, 4, 4)."""
    out = []
    for i, link in enumerate(arm.links):
        if link.is_revolute:
            theta, d = link.theta + q[:, i], np.full(q.shape[0], link.d)
        else:
            theta, d = np.full(q.shape[0], link.theta), link.d + q[:, i]
        out.append(_link_transforms(link.alpha, link.a, d, theta))
    return out


def link_frames(arm, q):
    """Every ^0_i T, i = 1..n (and ^0_T T last when the arm has a tool).

    Returns an array of shape (n, 4, 4) for one configuration, (m, n, 4, 4)
    for a batch ``q`` of shape (m, n).
    """
    _check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    T = np.broadcast_to(np.eye(4), (q2.shape[0], 4, 4))
    frames = []
    for Ti in _frames(arm, q2):
        T = T @ Ti
        frames.append(T)
    if arm.tool is not None:
        frames.append(T @ arm.tool)
    out = np.stack(frames, axis=1)
    return out if batched else out[0]


def fk(arm, q):
    """Forward kinematics: ^0_N T, times the tool transform if the arm has one (Craig eq. 3.13).

    ``q`` has shape (n,) for one configuration, giving (4, 4), or (m, n) for a
    batch, giving (m, 4, 4), computed without a Python loop over the batch.
    """
    _check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    T = None
    for Ti in _frames(arm, q2):
        T = Ti if T is None else T @ Ti
    if arm.tool is not None:
        T = T @ arm.tool
    return T if batched else T[0]


def tool_in_station(T_B_S, T_B_W, T_W_T):
    """Where is the tool? ^S_T T = (^B_S T)^-1 ^B_W T ^W_T T (Craig eq. 3.18)."""
    return inverse(T_B_S) @ as_transform(T_B_W, "T_B_W") @ as_transform(T_W_T, "T_W_T")
