"""The expected answers of the exercises of Chapter 3 (forward kinematics); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

def _ch03_link_transform():
    from ..kinematics import link_transform

    return link_transform(-np.pi / 2, 0, 0, deg(30))


def _ch03_planar_tip():
    from ..kinematics import fk
    from ..models import planar_3link

    return fk(planar_3link(0.10, 0.10, 0.05), deg([90, -90, 0]))[:2, 3]


def _ch03_common_normal():
    from ..kinematics import common_normal

    a, alpha, *_ = common_normal([0, 0, 0], [0, 0, 1], [0, 0.3, 0.2], [1, 0, 0])
    return np.array([a, np.degrees(alpha)])


def _ch03_screw_advance():
    pitch, theta = 0.005, deg(270)  # 5 mm per turn, three quarters of a turn
    return pitch * theta / (2 * np.pi)


def _ch03_reach():
    from ..models import puma560

    links = puma560(d4=0.5).links  # the longer forearm of the exercise
    a2, d3, a3, d4 = links[2].a, links[2].d, links[3].a, links[3].d
    return np.sqrt((a2 + np.hypot(a3, d4)) ** 2 + d3**2)  # a3 c3 - d4 s3 at its largest


def _ch03_station():
    from ..transforms import inverse, rotz, transform

    T_B_S = transform(rotz(deg(90)), [1, 0, 0])
    T_B_W = transform(np.eye(3), [1, 1, 0])
    T_W_T = transform(np.eye(3), [0, 0, 0.2])
    return inverse(T_B_S) @ T_B_W @ T_W_T


def _ch03_other_normal():
    from ..figures.dh import offset_arm_geometry

    g = offset_arm_geometry(np.zeros(3), 0.35, 0.30, 0.10)  # the worked example's arm
    return float((g["hub"] - g["shoulder"]) @ g["z2"])  # along Z2, from X1 to the normal through the upper arm


ANSWERS: dict[str, Answer] = {
    "ex-ch03-lower-pairs": Answer(
        _ch03_screw_advance, "one full turn (2 pi) advances one pitch; give the answer in metres", 1e-6
    ),
    "ex-ch03-link-transform": Answer(
        _ch03_link_transform, "alpha = -90 deg makes cos(alpha) = 0 and sin(alpha) = -1 in eq. 3.6", 1e-3
    ),
    "ex-ch03-planar-tip": Answer(_ch03_planar_tip, "the first link points along y, the other two along x", 1e-3),
    "ex-ch03-common-normal": Answer(
        _ch03_common_normal, "the common normal is along y; turn z onto x about +y", 1e-3
    ),
    "ex-ch03-reach": Answer(_ch03_reach, "maximise a3 c3 - d4 s3", 1e-3),
    "ex-ch03-station": Answer(_ch03_station, "invert the station first", 1e-3),
    "ex-ch03-other-normal": Answer(
        _ch03_other_normal, "d2 runs along the shoulder axis, from X1 to the new X2 along the upper arm", 1e-3
    ),
    # Chapter 4
}
