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


ANSWERS: dict[str, Answer] = {
    "ex-ch04-dextrous": Answer(
        _ch04_dextrous,
        "the wrist must stay between |L1 - L2| and L1 + L2 for every direction of the tool",
        1e-3,
    ),
    "ex-ch04-planar": Answer(_ch04_planar, "c2 = 0 here, so theta2 = +-90 deg", 1e-3),
    "ex-ch04-count": Answer(_ch04_count, "on the boundary of the workspace the two elbows merge", 1e-3),
    "ex-ch04-nearest": Answer(_ch04_nearest, "weight the first three joints more", 1e-3),
    # Chapter 5
}
