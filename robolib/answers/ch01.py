"""The expected answers of the exercises of Chapter 1 (introduction); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

_L1, _L2 = 1.0, 0.7  # the two-link arm of Chapter 1


def _ch01_arm():
    from ..models import planar_2link

    return planar_2link(_L1, _L2)


def _ch01_count():
    T = np.eye(4)
    n = 3
    # every entry; all but the fixed bottom row; position (n) plus orientation (dimension of SO(3))
    return np.array([T.size, T[:n].size, n + n * (n - 1) // 2])


def _ch01_forward():
    from ..kinematics import fk

    return fk(_ch01_arm(), deg([90, -90]))[:2, 3]


def _ch01_elbow():
    c2 = (1.49 - _L1**2 - _L2**2) / (2 * _L1 * _L2)  # law of cosines for the tip distance sqrt(1.49)
    return np.degrees([np.arccos(c2), -np.arccos(c2)])


def _ch01_det(theta2_deg):
    from ..velocity import jacobian

    return np.linalg.det(jacobian(_ch01_arm(), deg([30, theta2_deg]))[:2])


def _ch01_best_pose():
    grid = np.arange(0, 181)
    dets = np.array([abs(_ch01_det(g)) for g in grid])
    return np.array([float(grid[np.argmax(dets)]), dets.max()])


ANSWERS: dict[str, Answer] = {
    "ex-ch01-count": Answer(_ch01_count, "the bottom row is fixed; the 9 direction cosines obey 6 conditions", 1e-2),
    "ex-ch01-direction-cosines": Answer(
        lambda: np.degrees(np.arccos(np.sqrt(1 - np.cos(deg(60)) ** 2 - np.cos(deg(45)) ** 2))),
        "the squares of the three direction cosines of a unit vector sum to 1",
        1e-2,
    ),
    "ex-ch01-forward": Answer(_ch01_forward, "theta1 + theta2 is the direction of the second link", 1e-2),
    "ex-ch01-two-solutions": Answer(
        _ch01_elbow, "use cos(theta2) = (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2)", 1e-2
    ),
    "ex-ch01-jacobian": Answer(lambda: _ch01_det(30), "det J = l1 l2 sin(theta2), with l1 = 1 and l2 = 0.7", 1e-2),
    "ex-ch01-best-pose": Answer(
        _ch01_best_pose, "|det J| = l1 l2 |sin(theta2)| is largest where |sin(theta2)| = 1", 1e-2
    ),
    # Chapter 2
}
