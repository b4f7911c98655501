"""Ready-made arms: the notes' planar arms and the PUMA 560 (Craig Ch 3 and 6).

Every arm is a :class:`robolib.kinematics.SerialArm` in Craig's modified
(proximal) DH convention, rows ``(alpha_{i-1}, a_{i-1}, d_i, theta_i)``.
Lengths are in m, masses in kg, inertias in kg m^2, angles in rad.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_matrix, as_positive, as_rotation, as_scalar, as_vector
from .kinematics import Link, SerialArm
from .transforms import transform

__all__ = ["planar_2link", "planar_3link", "puma560", "akb_to_craig", "PUMA560_LIMITS_DEG"]


def planar_2link(l1: float, l2: float, m1: float = 1.0, m2: float = 1.0) -> SerialArm:
    """The two-link planar arm of Craig Fig. 6.6: point masses at the distal end of each link.

    Frame {3} is the tool at the tip of link 2 (a distance ``l2`` along x2).
    Link 1's mass sits at the origin of frame {2}, so in frame {1} it is at
    (l1, 0, 0); link 2's is at (l2, 0, 0) in frame {2}.  Point masses have
    zero inertia about their centres.

    DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_i): (0, 0, 0, th1), (0, l1, 0, th2);
    both joints revolute about z, which is normal to the plane of motion.

    Parameters
    ----------
    l1, l2 : float
        Link lengths, m, both > 0.
    m1, m2 : float, optional
        The point masses at the distal ends of links 1 and 2, kg, >= 0.

    Returns
    -------
    SerialArm
        Two revolute links with their masses and centres of mass, and the tool
        transform ^2_3 T = D_X(l2).

    Raises
    ------
    TypeError
        If a length or mass is not a real number.
    ValueError
        If ``l1`` or ``l2`` is not > 0, a mass is negative, or any value is
        not finite.

    See Also
    --------
    robolib.symbolic.dynamics.planar2_mvg : the M, V, G of this arm (Craig eq. 6.60-6.62).

    Examples
    --------
    Both joints at 90 and 0 degrees: the arm points straight up, tip at
    (0, l1 + l2):

    >>> from robolib.kinematics import fk
    >>> arm = planar_2link(1.0, 0.5, m1=2.0, m2=3.0)
    >>> (fk(arm, [np.pi / 2, 0.0])[:3, 3].round(12) + 0.0).tolist()
    [0.0, 1.5, 0.0]
    >>> [link.mass for link in arm.links], arm.links[0].com.tolist()
    ([2.0, 3.0], [1.0, 0.0, 0.0])
    """
    l1, l2 = as_positive(l1, "l1"), as_positive(l2, "l2")
    m1, m2 = as_scalar(m1, "m1"), as_scalar(m2, "m2")
    links = [
        Link(0.0, 0.0, 0.0, mass=m1, com=(l1, 0.0, 0.0)),
        Link(0.0, l1, 0.0, mass=m2, com=(l2, 0.0, 0.0)),
    ]
    return SerialArm(links, tool=transform(np.eye(3), (l2, 0.0, 0.0)), name="planar 2-link")


def planar_3link(
    L1: float,
    L2: float,
    L3: float,
    m: Sequence[float] = (0.0, 0.0, 0.0),
    com: Sequence[ArrayLike] | None = None,
    inertia: Sequence[ArrayLike] | None = None,
) -> SerialArm:
    """The three-link planar arm of the notes' Fig. 3.7 and 3.8, with L3 as the tool.

    DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_i): (0, 0, 0, th1), (0, L1, 0, th2),
    (0, L2, 0, th3); the tool frame is (L3, 0, 0) along x3.  ``m``, ``com``
    (three 3-vectors) and ``inertia`` (three 3 x 3) give the links' mass
    properties in their own frames, for dynamics; they default to massless.

    Parameters
    ----------
    L1, L2, L3 : float
        Link lengths, m, each > 0; L3 is the distance from joint 3 to the
        tool point.
    m : sequence of 3 float, optional
        Link masses, kg, each >= 0.
    com : sequence of 3 array_like of shape (3,), optional
        Centres of mass, m, each in its link's frame {i}; default the origins.
    inertia : sequence of 3 array_like of shape (3, 3), optional
        Inertia tensors about the centres of mass, kg m^2, in frame {i};
        symmetric positive semi-definite; default zero.

    Returns
    -------
    SerialArm
        Three revolute links and the tool transform ^3_T T = D_X(L3).

    Raises
    ------
    TypeError
        If a length, mass, centre of mass or inertia is not numeric, or ``m``,
        ``com`` or ``inertia`` has no length (a bare number).
    ValueError
        If a length is not > 0, ``m``, ``com`` or ``inertia`` does not hold 3
        entries, a mass is negative, a ``com`` entry is not shape (3,), an
        ``inertia`` entry is not a symmetric positive semi-definite 3 x 3
        matrix, or any value is not finite.

    Examples
    --------
    Stretched out, the tool is at L1 + L2 + L3; with joint 2 at 90 degrees
    the last two links point up:

    >>> from robolib.kinematics import fk
    >>> arm = planar_3link(0.3, 0.2, 0.1)
    >>> (fk(arm, [0.0, 0.0, 0.0])[:3, 3].round(12) + 0.0).tolist()
    [0.6, 0.0, 0.0]
    >>> (fk(arm, [0.0, np.pi / 2, 0.0])[:3, 3].round(12) + 0.0).tolist()
    [0.3, 0.3, 0.0]
    """
    L1, L2, L3 = as_positive(L1, "L1"), as_positive(L2, "L2"), as_positive(L3, "L3")
    com = [(0.0, 0.0, 0.0)] * 3 if com is None else com
    inertia = [np.zeros((3, 3))] * 3 if inertia is None else inertia
    if len(m) != 3 or len(com) != 3 or len(inertia) != 3:
        raise ValueError(f"m, com and inertia must each hold 3 entries, got {len(m)}, {len(com)}, {len(inertia)}")
    a = (0.0, L1, L2)
    links = [Link(0.0, a[i], 0.0, mass=m[i], com=com[i], inertia=inertia[i]) for i in range(3)]
    return SerialArm(links, tool=transform(np.eye(3), (L3, 0.0, 0.0)), name="planar 3-link")


# --- PUMA 560 -------------------------------------------------------------------------------
#
# Rigid-body data of Armstrong, Khatib and Burdick (1986), "The explicit
# dynamic model and inertial parameters of the PUMA 560 arm", Proc. IEEE ICRA,
# pp. 510-518, as tabulated in Corke's Robotics Toolbox (mdl_puma560akb).
# Their link frames are modified DH frames too, but not Craig's:
#
#   i   alpha_{i-1}  a_{i-1}    d_i       (AKB)      alpha_{i-1}  a_{i-1}  d_i  (Craig, Fig. 3.21)
#   1      0         0          0                       0          0        0
#   2    -90         0          0.2435                -90          0        0
#   3      0         0.4318    -0.0934                  0          a2       d3
#   4     90        -0.0203     0.4331                -90          a3       d4
#   5    -90         0          0                      90          0        0
#   6     90         0          0                     -90          0        0
#
# Masses (kg), centres of mass (m) and inertias about the centre of mass
# (kg m^2, principal, diagonal), each in AKB's frame {i}.  AKB found no mass
# for link 1, only its inertia about the joint axis.
_AKB_MASS = (0.0, 17.4, 4.8, 0.82, 0.34, 0.09)
_AKB_COM = (
    (0.0, 0.0, 0.0),
    (0.068, 0.006, -0.016),
    (0.0, -0.070, 0.014),
    (0.0, 0.0, -0.019),
    (0.0, 0.0, 0.0),
    (0.0, 0.0, 0.032),
)
_AKB_INERTIA_DIAG = (
    (0.0, 0.0, 0.35),
    (0.13, 0.524, 0.539),
    (0.066, 0.0125, 0.066),
    (1.8e-3, 1.8e-3, 1.3e-3),
    (0.3e-3, 0.3e-3, 0.4e-3),
    (0.15e-3, 0.15e-3, 0.04e-3),
)

# ^C_A T for every link: AKB's frame {i} described in Craig's frame {i}.
#   {1}: the same frame.
#   {2}: AKB's origin is 0.2435 m further along z2 (their d2); same axes.
#   {3}: AKB's x3 points from axis 3 away from axis 4 (their a3 < 0) and the
#        forearm runs along their -y3, so their frame is Craig's turned by
#        pi about z3: theta3(Craig) = theta3(AKB) + pi.  The origins agree to
#        the 0.05 mm between AKB's d2 + d3 = 0.1501 m and Craig's d3 = 0.15005 m.
#   {4}: the same frame, with theta4(Craig) = theta4(AKB) + pi.
#   {5}: AKB's twist alpha4 = -90 deg against Craig's +90 deg turns the frame
#        by pi about x5: theta5(Craig) = -theta5(AKB).
#   {6}: the same frame, theta6(Craig) = theta6(AKB).
_RX_PI = np.diag([1.0, -1.0, -1.0])
_RZ_PI = np.diag([-1.0, -1.0, 1.0])
_CRAIG_FROM_AKB = (
    (np.eye(3), np.zeros(3)),
    (np.eye(3), np.array([0.0, 0.0, 0.2435])),
    (_RZ_PI, np.zeros(3)),
    (np.eye(3), np.zeros(3)),
    (_RX_PI, np.zeros(3)),
    (np.eye(3), np.zeros(3)),
)

#: Joint limits in Craig's joint angles, degrees: the Unimation ranges as
#: tabulated by Corke (after Wang and Chen 1991) for Corke's standard-DH
#: model, mapped into Craig's angles.  Corke's and Craig's angles are related
#: by theta_i(Craig) = theta_i(Corke) for every joint except
#: theta2(Craig) = theta2(Corke) + 180 deg, with Craig's {0} turned by 180
#: deg about z0 so that theta1 = 0 is the middle of joint 1's travel.
PUMA560_LIMITS_DEG = (
    (-160.0, 160.0),
    (-225.0, 45.0),
    (-225.0, 45.0),
    (-110.0, 170.0),
    (-100.0, 100.0),
    (-266.0, 266.0),
)


def akb_to_craig(
    com_akb: ArrayLike, inertia_akb: ArrayLike, R_C_A: ArrayLike, p_C_A: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Re-express a link's centre of mass and central inertia from one link frame in another.

    With ^C_A R and ^C P_AORG the pose of frame {A} in frame {C} (both fixed
    in the same link): ^C P_c = ^C_A R ^A P_c + ^C P_AORG, and the inertia
    about the centre of mass turns as ^C I = ^C_A R ^A I ^C_A R^T (Craig eq. 6.28);
    a translation does not change an inertia taken about the centre of mass.

    Parameters
    ----------
    com_akb : array_like, shape (3,)
        ^A P_c, the centre of mass in frame {A} (AKB's link frame), m.
    inertia_akb : array_like, shape (3, 3)
        ^A I, the inertia tensor about the centre of mass in {A}, kg m^2.
    R_C_A : array_like, shape (3, 3)
        ^C_A R, the orientation of {A} in {C} (Craig's link frame).
    p_C_A : array_like, shape (3,)
        ^C P_AORG, the origin of {A} in {C}, m.

    Returns
    -------
    com : numpy.ndarray, shape (3,)
        ^C P_c, m.
    inertia : numpy.ndarray, shape (3, 3)
        ^C I, kg m^2.

    Raises
    ------
    TypeError
        If an input is not numeric.
    ValueError
        If a shape is wrong, a value is not finite, or ``R_C_A`` is not a rotation.

    Examples
    --------
    AKB's frame {3} is Craig's turned by pi about z3, which flips x and y of
    the centre of mass and leaves this diagonal inertia as it is:

    >>> com, inertia = akb_to_craig([0.0, -0.070, 0.014], np.diag([0.066, 0.0125, 0.066]),
    ...                             np.diag([-1.0, -1.0, 1.0]), [0.0, 0.0, 0.0])
    >>> (com + 0.0).tolist(), np.diag(inertia).tolist()
    ([0.0, 0.07, 0.014], [0.066, 0.0125, 0.066])
    """
    R = as_rotation(R_C_A, "R_C_A")
    com = R @ as_vector(com_akb, 3, "com_akb") + as_vector(p_C_A, 3, "p_C_A")
    inertia = R @ as_matrix(inertia_akb, (3, 3), "inertia_akb") @ R.T
    return com, inertia


def puma560(
    a2: float = 0.4318, a3: float = 0.0203, d3: float = 0.15005, d4: float = 0.4318, limits: bool = True
) -> SerialArm:
    """The PUMA 560 in Craig's link frames (the notes' Fig. 3.21), with mass properties and joint limits.

    DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_i), lengths in metres:
    (0, 0, 0, th1), (-90 deg, 0, 0, th2), (0, a2, d3, th3), (-90 deg, a3, d4, th4),
    (90 deg, 0, 0, th5), (-90 deg, 0, 0, th6).  The defaults are Craig's
    numbers (17 in, 0.8 in, 5.9 in, 17 in).  Frames {4}, {5}, {6} share their
    origin, the wrist centre, where axes 4, 5 and 6 meet (Pieper's condition).

    **Mass properties** (``Link.mass``, ``Link.com``, ``Link.inertia``) come
    from Armstrong, Khatib and Burdick (1986), "The explicit dynamic model and
    inertial parameters of the PUMA 560 arm", Proc. IEEE ICRA, pp. 510-518, as
    tabulated in P. Corke's Robotics Toolbox (``mdl_puma560akb``).  AKB use
    modified DH frames that differ from Craig's in links 2, 3 and 5, so each
    centre of mass and central inertia is converted with
    :func:`akb_to_craig`: link 2's frame is shifted by AKB's d2 = 0.2435 m
    along z2, link 3's is turned by pi about z3, link 5's by pi about x5; the
    others coincide.  The result, for example: link 2, 17.4 kg, centre of mass
    (0.068, 0.006, 0.2275) m in {2}; link 3, 4.8 kg, (0, 0.070, 0.014) m in {3}.
    Motor (armature) inertias and friction are not included.

    **Joint limits** (``Link.qlim``, radians; ``limits=False`` leaves them
    out) are the Unimation ranges of :data:`PUMA560_LIMITS_DEG`:
    theta1 in [-160, 160], theta2 and theta3 in [-225, 45], theta4 in
    [-110, 170], theta5 in [-100, 100], theta6 in [-266, 266] degrees.

    Parameters
    ----------
    a2 : float, optional
        Upper-arm length a_2, m, > 0.
    a3 : float, optional
        Forearm offset a_3, m.
    d3 : float, optional
        Shoulder offset d_3, m.
    d4 : float, optional
        Forearm length d_4, m, > 0.
    limits : bool, optional
        Whether to set each ``Link.qlim`` from :data:`PUMA560_LIMITS_DEG`.

    Returns
    -------
    SerialArm
        Six revolute links with mass properties (kg, m, kg m^2), no tool
        transform: :func:`robolib.kinematics.fk` gives ^0_6 T.

    Raises
    ------
    TypeError
        If a length is not a real number.
    ValueError
        If ``a2`` or ``d4`` is not > 0, or a length is not finite.

    Warnings
    --------
    These are Craig's frames and joint angles.  Other PUMA 560 models (Corke's
    standard-DH ``p560``, AKB's modified-DH frames) put their frames and joint
    zeros elsewhere, so their joint angles are not interchangeable with
    these; the comments at :data:`PUMA560_LIMITS_DEG` and in the module give
    the mappings.

    Examples
    --------
    At q = 0 the upper arm points along x0 and the forearm hangs down, so the
    wrist centre is at (a2 + a3, d3, -d4):

    >>> from robolib.kinematics import fk
    >>> arm = puma560()
    >>> fk(arm, np.zeros(6))[:3, 3].round(4)
    array([ 0.4521,  0.15  , -0.4318])
    >>> np.degrees(arm.links[1].qlim).round(6).tolist(), arm.links[1].mass
    ([-225.0, 45.0], 17.4)
    """
    a2, d4 = as_positive(a2, "a2"), as_positive(d4, "d4")
    a3, d3 = as_scalar(a3, "a3"), as_scalar(d3, "d3")
    half = np.pi / 2
    rows = ((0.0, 0.0, 0.0), (-half, 0.0, 0.0), (0.0, a2, d3), (-half, a3, d4), (half, 0.0, 0.0), (-half, 0.0, 0.0))
    links = []
    for i, (alpha, a, d) in enumerate(rows):
        com, inertia = akb_to_craig(_AKB_COM[i], np.diag(_AKB_INERTIA_DIAG[i]), *_CRAIG_FROM_AKB[i])
        qlim = tuple(np.radians(PUMA560_LIMITS_DEG[i])) if limits else None
        links.append(Link(alpha, a, d, mass=_AKB_MASS[i], com=com, inertia=inertia, qlim=qlim))
    return SerialArm(links, name="PUMA 560")
