"""The expected answers of the exercises of Chapter 5 (Jacobians and statics); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

def _ch05_J():
    from ..models import planar_2link
    from ..velocity import jacobian

    return jacobian(planar_2link(0.5, 0.4), deg([20, 70]))[:2]


def _ch05_three_link_det():
    from ..models import planar_3link
    from ..velocity import jacobian

    return np.linalg.det(jacobian(planar_3link(0.3, 0.25, 0.2), deg([30, 80, 0]))[[0, 1, 5]])


def _ch05_prismatic_column():
    from ..kinematics import Link, SerialArm, link_frames

    theta1, theta2, alpha2 = deg([30.0, -10.0, -90.0])  # the arm of the notes' Problem 2
    arm = SerialArm([Link(0, 0, 0), Link(0, 0.05, 0), Link(alpha2, 0, 0.10, joint="prismatic")])
    return np.r_[link_frames(arm, [theta1, theta2, 0.0])[2, :3, 2], 0, 0, 0]


ANSWERS: dict[str, Answer] = {
    "ex-ch05-tip-velocity": Answer(lambda: _ch05_J() @ [1, -2], "", 1e-3),
    "ex-ch05-joint-rates": Answer(lambda: np.linalg.solve(_ch05_J(), [0, 0.3]), "", 1e-3),
    "ex-ch05-manipulability": Answer(lambda: 0.5 * 0.4 * np.max(np.abs(np.sin(deg(np.arange(-180, 181))))), "", 1e-3),
    "ex-ch05-push-down": Answer(lambda: _ch05_J().T @ [0, -20], "", 1e-3),
    "ex-ch05-three-link-det": Answer(_ch05_three_link_det, "", 1e-3),
    "ex-ch05-prismatic-jacobian": Answer(_ch05_prismatic_column, "", 1e-3),
    # Chapter 6
}
