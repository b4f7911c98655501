"""The expected answers of the exercises of Chapter 4 (inverse kinematics); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

def _ch04_dextrous():
    L1, L2, L3 = 0.3, 0.2, 0.05
    return np.array([abs(L1 - L2) + L3, L1 + L2 - L3])


def _ch04_planar():
    # The law of cosines, independent of robolib.inverse: s2 > 0 first
    x, y, phi, l1, l2 = 0.1, 0.1, deg(90), 0.1, 0.1
    c2 = (x**2 + y**2 - l1**2 - l2**2) / (2 * l1 * l2)
    rows = []
    for t2 in (np.arccos(c2), -np.arccos(c2)):
        t1 = np.arctan2(y, x) - np.arctan2(l2 * np.sin(t2), l1 + l2 * np.cos(t2))
        rows.append([t1, t2, phi - t1 - t2])
    return np.array(rows)


def _ch04_count():
    from ..inverse import ik_planar3

    return len(ik_planar3(0.2, 0.0, 0.0, 0.1, 0.1))


def _ch04_nearest():
    from ..inverse import ik_puma560, nearest_solution
    from ..kinematics import fk
    from ..models import puma560

    puma = puma560()
    T = fk(puma, deg([30, -40, -50, 40, 50, 20]))  # the goal of the chapter's worked example
    current = deg([28, -42, -48, 45, 45, 25])
    return nearest_solution(ik_puma560(puma, T), current, weights=[1, 1, 1, 0.2, 0.2, 0.2])[0]


def _ch04_theta3():
    # eq. 4.68 by another route: a3 c3 - d4 s3 = rho sin(gamma - theta3) = K, solved with arcsin
    from ..models import puma560

    a2, a3, d3, d4 = (puma560().dh_table()[i, col] for i, col in [(2, 1), (3, 1), (2, 2), (3, 2)])
    p = np.array([0.6, 0.2, 0.3])  # the wrist centre of the exercise, m
    K = (p @ p - a2**2 - a3**2 - d3**2 - d4**2) / (2 * a2)
    rho, gamma = np.hypot(a3, d4), np.arctan2(a3, d4)
    beta = np.arcsin(K / rho)  # sin(gamma - theta3) = K / rho, cos(gamma - theta3) > 0 for the + sign
    return np.array([gamma - beta, gamma - (np.copysign(np.pi, K) - beta)])


def _ch04_wrist_180():
    # theta4 - theta6 from the goal's 3_6R, whose (3,1) and (1,1) entries at theta5 = 180 deg are sin and -cos of it
    from ..kinematics import fk, link_frames
    from ..models import puma560

    puma = puma560()
    q = deg([30, -40, -50, 25, 180, 35])
    R36 = link_frames(puma, q)[2][:3, :3].T @ fk(puma, q)[:3, :3]
    return np.degrees(np.arctan2(R36[2, 0], -R36[0, 0]))


ANSWERS: dict[str, Answer] = {
    "ex-ch04-dextrous": Answer(
        _ch04_dextrous,
        "the wrist must stay between |L1 - L2| and L1 + L2 for every direction of the tool",
        1e-3,
    ),
    "ex-ch04-planar": Answer(
        _ch04_planar, "c2 = 0 here, so theta2 = +-90 deg; then theta1 from eq. 4.27 and theta3 from eq. 4.28", 1e-3
    ),
    "ex-ch04-count": Answer(
        _ch04_count, "compute c2 with eq. 4.14: on the boundary of the workspace s2 = 0 and the two elbows merge", 1e-3
    ),
    "ex-ch04-theta3": Answer(
        _ch04_theta3,
        "K = (|p|^2 - a2^2 - a3^2 - d3^2 - d4^2) / (2 a2) (eq. 4.67), then eq. 4.68 with + and with -",
        1e-3,
    ),
    "ex-ch04-wrist-180": Answer(
        _ch04_wrist_180,
        "at theta5 = 180 deg only theta4 - theta6 is determined; read it from entries (3,1) and (1,1) of 3_6R",
        1e-3,
    ),
    "ex-ch04-nearest": Answer(
        _ch04_nearest,
        "wrap each joint's difference into (-180, 180] deg, weight it, add the absolute values, take the smallest",
        1e-3,
    ),
    # Chapter 5
}
