"""The expected answers of the exercises of Chapter 2 (spatial descriptions); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

def _ch02_inverse_rotation():
    from ..transforms import rotx

    return np.linalg.inv(rotx(deg(60)))  # the numeric inverse, not the transpose the exercise is about


def _ch02_map_point():
    from ..transforms import roty, transform, transform_point

    return transform_point(transform(roty(deg(90)), [1, 0, 2]), [1, 1, 0])


def _ch02_invert():
    from ..transforms import inverse

    return inverse(np.array([[0, -1, 0, 3], [1, 0, 0, 1], [0, 0, 1, -2], [0, 0, 0, 1.0]]))


def _ch02_fixed():
    from ..transforms import rotx, roty

    return roty(deg(90)) @ rotx(deg(90))


def _ch02_moving():
    from ..transforms import rotx, roty

    return rotx(deg(90)) @ roty(deg(90))


def _ch02_gimbal(beta_degrees):
    from ..transforms import fixed_xyz, to_fixed_xyz

    return np.degrees(to_fixed_xyz(fixed_xyz(*deg([40, beta_degrees, 10]))))


def _ch02_angle_axis():
    from ..transforms import rotx, rotz, to_angle_axis

    return to_angle_axis(rotz(deg(90)) @ rotx(deg(90)))


def _ch02_zxz():
    # Read the Z-X-Z angles off R = Rz(a) Rx(b) Rz(c) directly: r13 = sa sb, r23 = -ca sb, r33 = cb,
    # r31 = sb sc, r32 = sb cc.  robolib has no Z-X-Z reading, so this is independent of its formulas;
    # tests/test_checks.py compares it with scipy's intrinsic "ZXZ" (not imported here: it costs a second).
    from ..transforms import euler_zyz

    R = euler_zyz(*deg([30, 40, 50]))
    beta = np.arctan2(np.hypot(R[0, 2], R[1, 2]), R[2, 2])
    return np.degrees([np.arctan2(R[0, 2], -R[1, 2]), beta, np.arctan2(R[2, 0], R[2, 1])])


ANSWERS: dict[str, Answer] = {
    "ex-ch02-inverse-rotation": Answer(
        _ch02_inverse_rotation,
        "the inverse of a rotation matrix is its transpose (eq. 2.7)",
        1e-3,
    ),
    "ex-ch02-map-point": Answer(_ch02_map_point, "rotate first, then add the origin of {B}", 1e-3),
    "ex-ch02-invert": Answer(_ch02_invert, "the new translation is -R^T p, not -p", 1e-3),
    "ex-ch02-fixed-moving/fixed": Answer(_ch02_fixed, "turns about fixed axes multiply on the left", 1e-3),
    "ex-ch02-fixed-moving/moving": Answer(_ch02_moving, "turns about moving axes multiply on the right", 1e-3),
    "ex-ch02-gimbal/plus": Answer(
        lambda: _ch02_gimbal(90), "at beta = 90 degrees only gamma - alpha is seen; Craig sets alpha = 0", 1e-3
    ),
    "ex-ch02-gimbal/minus": Answer(
        lambda: _ch02_gimbal(-90),
        "put beta = -90 degrees into eq. 2.64: which combination of gamma and alpha is left? Then alpha = 0",
        1e-3,
    ),
    "ex-ch02-angle-axis/axis": Answer(
        lambda: _ch02_angle_axis()[0], "the antisymmetric part of R is 2 sin(theta) [K]x", 1e-3
    ),
    "ex-ch02-angle-axis/angle": Answer(
        lambda: np.degrees(_ch02_angle_axis()[1]), "the trace of R is 1 + 2 cos(theta)", 1e-3
    ),
    "ex-ch02-zxz": Answer(
        _ch02_zxz,
        "(alpha, beta, gamma) in degrees; beta from r33 as in eq. 2.74, alpha from the third column, "
        "gamma from the third row",
        1e-3,
    ),
    # Chapter 3
}
