"""Ready-made arms: the notes' planar arms and the PUMA 560 (Craig Ch 3 and 6)."""

import numpy as np

from ._validate import as_scalar
from .kinematics import Link, SerialArm
from .transforms import transform

__all__ = ["planar_2link", "planar_3link"]


def _positive(value, name):
    value = as_scalar(value, name)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    return value


def planar_2link(l1, l2, m1=1.0, m2=1.0):
    """The two-link planar arm of Craig Fig. 6.6: point masses at the distal end of each link.

    Frame {3} is the tool at the tip of link 2 (a distance ``l2`` along x2).
    Link 1's mass sits at the origin of frame {2}, so in frame {1} it is at
    (l1, 0, 0); link 2's is at (l2, 0, 0) in frame {2}.  Point masses have
    zero inertia about their centres.
    """
    l1, l2 = _positive(l1, "l1"), _positive(l2, "l2")
    m1, m2 = as_scalar(m1, "m1"), as_scalar(m2, "m2")
    links = [
        Link(0.0, 0.0, 0.0, mass=m1, com=(l1, 0.0, 0.0)),
        Link(0.0, l1, 0.0, mass=m2, com=(l2, 0.0, 0.0)),
    ]
    return SerialArm(links, tool=transform(np.eye(3), (l2, 0.0, 0.0)), name="planar 2-link")


def planar_3link(L1, L2, L3, m=(0.0, 0.0, 0.0), com=None, inertia=None):
    """The three-link planar arm of the notes' Fig. 3.7 and 3.8, with L3 as the tool.

    DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_i): (0, 0, 0, th1), (0, L1, 0, th2),
    (0, L2, 0, th3); the tool frame is (L3, 0, 0) along x3.  ``m``, ``com``
    (three 3-vectors) and ``inertia`` (three 3 x 3) give the links' mass
    properties in their own frames, for dynamics; they default to massless.
    """
    L1, L2, L3 = _positive(L1, "L1"), _positive(L2, "L2"), _positive(L3, "L3")
    com = [(0.0, 0.0, 0.0)] * 3 if com is None else com
    inertia = [np.zeros((3, 3))] * 3 if inertia is None else inertia
    if len(m) != 3 or len(com) != 3 or len(inertia) != 3:
        raise ValueError(f"m, com and inertia must each hold 3 entries, got {len(m)}, {len(com)}, {len(inertia)}")
    a = (0.0, L1, L2)
    links = [Link(0.0, a[i], 0.0, mass=m[i], com=com[i], inertia=inertia[i]) for i in range(3)]
    return SerialArm(links, tool=transform(np.eye(3), (L3, 0.0, 0.0)), name="planar 3-link")
