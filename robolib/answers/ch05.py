"""The expected answers of the exercises of Chapter 5 (Jacobians and statics); see :mod:`robolib.answers`.

Each answer is computed with robolib (and scipy's root finder for the
isotropic arm), never typed in.  The arms are rebuilt here with the values
the notebook's exercises state.
"""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians


def _ch05_J():
    """^0J (x-y rows) of the exercises' two-link arm, l = (0.5, 0.4) m, theta = (20, 70) deg."""
    from ..models import planar_2link
    from ..velocity import jacobian

    return jacobian(planar_2link(0.5, 0.4), deg([20, 70]))[:2]


def _ch05_isotropic_ratio():
    """l1 / l2 at which the two-link arm has a configuration with J^T J a multiple of I.

    For each ratio r (l2 = 1), theta2 = arccos(-1 / r) makes the columns of
    ^3J orthogonal; the root of |column 1|^2 - |column 2|^2 makes them equally long.
    """
    from scipy.optimize import brentq

    from ..models import planar_2link
    from ..velocity import jacobian

    def unequal(r):
        J = jacobian(planar_2link(r, 1.0), [0.0, np.arccos(-1.0 / r)], "tool")[:2]
        return float(J[:, 0] @ J[:, 0] - J[:, 1] @ J[:, 1])

    return brentq(unequal, 1.01, 5.0, xtol=1e-14)


def _ch05_isotropic_theta2():
    return float(np.degrees(np.arccos(-1.0 / _ch05_isotropic_ratio())))


def _ch05_three_link_det():
    from ..models import planar_3link
    from ..velocity import jacobian

    return np.linalg.det(jacobian(planar_3link(0.3, 0.25, 0.2), deg([30, 80, 0]))[[0, 1, 5]])


def _ch05_problem2():
    """The arm of the notes' Problem 2 and its q (theta1 = 30 deg, theta2 = -10 deg, d3 = 0.10 m)."""
    from ..kinematics import Link, SerialArm

    theta1, theta2, alpha2 = deg([30.0, -10.0, -90.0])
    arm = SerialArm([Link(0, 0, 0), Link(0, 0.05, 0), Link(alpha2, 0, 0.10, joint="prismatic")])
    return arm, [theta1, theta2, 0.0]


def _ch05_rrp_det():
    from ..velocity import jacobian

    return float(np.linalg.det(jacobian(*_ch05_problem2())[[0, 1, 5]]))


def _ch05_prismatic_column():
    from ..kinematics import link_frames

    arm, q = _ch05_problem2()
    return np.r_[link_frames(arm, q)[2, :3, 2], 0, 0, 0]


ANSWERS: dict[str, Answer] = {
    "ex-ch05-tip-velocity": Answer(
        lambda: _ch05_J() @ [1, -2], "(x_dot, y_dot) = 0J theta_dot with (5.67); theta1 + theta2 = 90 deg, "
        "so sin(theta1 + theta2) = 1 and cos(theta1 + theta2) = 0", 1e-3),
    "ex-ch05-joint-rates": Answer(
        lambda: np.linalg.solve(_ch05_J(), [0, 0.3]), "solve 0J theta_dot = (0, 0.3); the second row of (5.67) "
        "involves theta1_dot only here", 1e-3),
    "ex-ch05-isotropic/ratio": Answer(
        _ch05_isotropic_ratio, "write the dot product of the two columns of (5.66) and the difference of "
        "their squared lengths; both must vanish", 1e-3),
    "ex-ch05-isotropic/theta2": Answer(
        _ch05_isotropic_theta2, "the orthogonality condition gives cos(theta2) = -l2 / l1; answer in degrees, "
        "between 0 and 180", 1e-2),
    "ex-ch05-push-down": Answer(
        lambda: _ch05_J().T @ [0, -20], "tau = 0J^T F with F = (0, -20) N in {0}; or: each torque is the "
        "force times its horizontal lever arm", 1e-3),
    "ex-ch05-rrp-det": Answer(
        _ch05_rrp_det, "after the prismatic step, rotate v and omega of {3} into {0}, keep (x_dot, y_dot, "
        "omega_z), take the coefficients of the three rates and the determinant; it is in m", 1e-4),
    "ex-ch05-three-link-det": Answer(
        _ch05_three_link_det, "rows x, y and phi = theta1 + theta2 + theta3; the third column is (-L3 s123, "
        "L3 c123, 1)", 1e-3),
    "ex-ch05-prismatic-jacobian": Answer(
        _ch05_prismatic_column, "a prismatic joint's column is its axis z in {0} above three zeros (it turns "
        "nothing)", 1e-3),
}
