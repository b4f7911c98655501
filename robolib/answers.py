"""The expected answers of the chapters' exercises, for :func:`robolib.checks.self_check`.

A student who reads a notebook in JupyterLab sees every code cell, so the
expected answers live here rather than in the notebooks.  Each entry is keyed
by the exercise's ``:label:`` in its notebook and holds a small function that
computes the answer with robolib or numpy (never a typed result), the hint a
wrong answer gets, and the tolerance.  An exercise with two answers has one
entry per part, ``"<label>/<part>"``.  Answers are computed on first use and
then kept.

Rebuilt here are the few notebook objects the answers need (an arm, a goal),
with the values the notebooks use.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

__all__ = ["Answer", "ANSWERS", "chapter_of", "entry", "expected", "labels"]

deg = np.radians


class Answer(NamedTuple):
    """How to compute one expected answer, the hint for a wrong one, and the tolerance."""

    compute: Callable[[], object]
    hint: str
    tol: float


# --- Chapter 1 ------------------------------------------------------------------------------

_L1, _L2 = 1.0, 0.7  # the two-link arm of Chapter 1


def _ch01_arm():
    from .models import planar_2link

    return planar_2link(_L1, _L2)


def _ch01_count():
    T = np.eye(4)
    n = 3
    # every entry; all but the fixed bottom row; position (n) plus orientation (dimension of SO(3))
    return np.array([T.size, T[:n].size, n + n * (n - 1) // 2])


def _ch01_forward():
    from .kinematics import fk

    return fk(_ch01_arm(), deg([90, -90]))[:2, 3]


def _ch01_elbow():
    c2 = (1.49 - _L1**2 - _L2**2) / (2 * _L1 * _L2)  # law of cosines for the tip distance sqrt(1.49)
    return np.degrees([np.arccos(c2), -np.arccos(c2)])


def _ch01_det(theta2_deg):
    from .velocity import jacobian

    return np.linalg.det(jacobian(_ch01_arm(), deg([30, theta2_deg]))[:2])


def _ch01_singular():
    grid = np.arange(0, 181)
    return grid[np.array([abs(_ch01_det(g)) < 1e-9 for g in grid])].astype(float)


# --- Chapter 2 ------------------------------------------------------------------------------


def _ch02_inverse_rotation():
    from .transforms import rotx

    return np.linalg.inv(rotx(deg(60)))  # the numeric inverse, not the transpose the exercise is about


def _ch02_map_point():
    from .transforms import roty, transform, transform_point

    return transform_point(transform(roty(deg(90)), [1, 0, 2]), [1, 1, 0])


def _ch02_invert():
    from .transforms import inverse

    return inverse(np.array([[0, -1, 0, 3], [1, 0, 0, 1], [0, 0, 1, -2], [0, 0, 0, 1.0]]))


def _ch02_fixed():
    from .transforms import rotx, roty

    return roty(deg(90)) @ rotx(deg(90))


def _ch02_moving():
    from .transforms import rotx, roty

    return rotx(deg(90)) @ roty(deg(90))


def _ch02_gimbal():
    from .transforms import fixed_xyz, to_fixed_xyz

    return np.degrees(to_fixed_xyz(fixed_xyz(*deg([40, 90, 10]))))


def _ch02_angle_axis():
    from .transforms import rotx, rotz, to_angle_axis

    return to_angle_axis(rotz(deg(90)) @ rotx(deg(90)))


def _ch02_cayley_t():
    from .transforms import rotz, to_cayley

    return to_cayley(rotz(deg(60)))[2]


# --- Chapter 3 ------------------------------------------------------------------------------


def _ch03_link_transform():
    from .kinematics import link_transform

    return link_transform(-np.pi / 2, 0, 0, deg(30))


def _ch03_planar_tip():
    from .kinematics import fk
    from .models import planar_3link

    return fk(planar_3link(0.10, 0.10, 0.05), deg([90, -90, 0]))[:2, 3]


def _ch03_common_normal():
    from .kinematics import common_normal

    a, alpha, *_ = common_normal([0, 0, 0], [0, 0, 1], [0, 0.3, 0.2], [1, 0, 0])
    return np.array([a, np.degrees(alpha)])


def _ch03_reach():
    from .models import puma560

    links = puma560().links
    a2, d3, a3, d4 = links[2].a, links[2].d, links[3].a, links[3].d
    return np.sqrt((a2 + np.hypot(a3, d4)) ** 2 + d3**2)  # a3 c3 - d4 s3 at its largest


def _ch03_station():
    from .transforms import inverse, rotz, transform

    T_B_S = transform(rotz(deg(90)), [1, 0, 0])
    T_B_W = transform(np.eye(3), [1, 1, 0])
    T_W_T = transform(np.eye(3), [0, 0, 0.2])
    return inverse(T_B_S) @ T_B_W @ T_W_T


# --- Chapter 4 ------------------------------------------------------------------------------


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
    from .inverse import ik_planar3

    return len(ik_planar3(0.2, 0.0, 0.0, 0.1, 0.1))


def _ch04_nearest():
    from .inverse import ik_puma560, nearest_solution
    from .kinematics import fk
    from .models import puma560

    puma = puma560()
    T = fk(puma, deg([30, -40, -50, 40, 50, 20]))  # the goal of the chapter's worked example
    current = deg([28, -42, -48, 45, 45, 25])
    return nearest_solution(ik_puma560(puma, T), current, weights=[1, 1, 1, 0.2, 0.2, 0.2])[0]


# --- Chapter 5 ------------------------------------------------------------------------------


def _ch05_J():
    from .models import planar_2link
    from .velocity import jacobian

    return jacobian(planar_2link(0.5, 0.4), deg([20, 70]))[:2]


def _ch05_three_link_det():
    from .models import planar_3link
    from .velocity import jacobian

    return np.linalg.det(jacobian(planar_3link(0.3, 0.25, 0.2), deg([30, 80, 0]))[[0, 1, 5]])


def _ch05_prismatic_column():
    from .kinematics import Link, SerialArm, link_frames

    theta1, theta2, alpha2 = deg([30.0, -10.0, -90.0])  # the arm of the notes' Problem 2
    arm = SerialArm([Link(0, 0, 0), Link(0, 0.05, 0), Link(alpha2, 0, 0.10, joint="prismatic")])
    return np.r_[link_frames(arm, [theta1, theta2, 0.0])[2, :3, 2], 0, 0, 0]


# --- Chapter 6 ------------------------------------------------------------------------------

_G_PLANE = (0.0, -9.81, 0.0)
_L_LINKS = np.array([0.3, 0.25, 0.2])  # the notes' three steel cylinders, radius 2 cm
_Z3 = np.zeros(3)
_F_HAND = np.array([8.6602, 5.0, 0.0])


def _ch06_masses():
    from .dynamics import cylinder_mass

    return np.array([cylinder_mass(0.02, L, 7865.0) for L in _L_LINKS])


def _ch06_aluminium():
    r, L, rho = 0.015, 0.4, 2700.0
    m = np.pi * r**2 * L * rho
    return np.array([m, m * (3 * r**2 + L**2) / 12])


def _ch06_parallel_axis():
    return _ch06_masses()[0] * (3 * 0.02**2 + 4 * 0.3**2) / 12


def _ch06_holding():
    from .dynamics import newton_euler
    from .models import planar_2link

    return newton_euler(planar_2link(0.4, 0.3, 1.5, 1.5), deg([30, 45]), [0, 0], [0, 0], gravity=_G_PLANE)


def _ch06_first_step():
    from .dynamics import cylinder_inertia, newton_euler
    from .models import planar_3link

    masses = _ch06_masses()
    inertias = [cylinder_inertia(m, 0.02, L, axis="x") for m, L in zip(masses, _L_LINKS)]
    arm3 = planar_3link(*_L_LINKS, m=masses, com=[(L / 2, 0, 0) for L in _L_LINKS], inertia=inertias)
    _, trace = newton_euler(
        arm3, deg([30, 80, 0]), [3.0, 2.0, 4.0], [4.0, 5.0, 7.0], gravity=_G_PLANE, f_tip=_F_HAND, trace=True
    )
    return trace.vdot_c[0]


def _ch06_static_by_hand():
    from .dynamics import newton_euler
    from .models import planar_3link

    q_notes = np.array([30.0, 80.0, 0.0]) * (22 / 7) / 180  # the notes' pi = 22/7
    arm_notes = planar_3link(
        *_L_LINKS,
        m=[2.965, 2.471, 1.977],
        com=[(L / 2, 0, 0) for L in _L_LINKS],
        inertia=[
            np.diag([5.93e-4, 2.253e-2, 2.253e-2]),
            np.diag([4.94e-4, 1.31e-2, 1.31e-2]),
            np.diag([3.95e-4, 6.78e-3, 6.78e-3]),
        ],
    )
    _, trace = newton_euler(arm_notes, q_notes, _Z3, _Z3, gravity=_G_PLANE, f_tip=_F_HAND, trace=True)
    return np.array([trace.n[1][2], trace.n[0][2]])


def _ch06_rods():
    from .dynamics import mass_matrix
    from .kinematics import Link, SerialArm
    from .transforms import transform

    def rod(a):
        return Link(0, a, 0, mass=1.0, com=(0.5, 0, 0), inertia=np.diag([0, 1 / 12, 1 / 12]))

    rods = SerialArm([rod(0.0), rod(1.0)], tool=transform(np.eye(3), [1.0, 0, 0]))
    return mass_matrix(rods, [0.3, 0.0])[0, 0]


def _ch06_euler_step():
    from .dynamics import simulate, total_energy
    from .models import planar_2link

    arm2 = planar_2link(1.0, 1.0, 1.0, 1.0)
    scale = 1.0 * 9.81 * 1.0 + 1.0 * 9.81 * (1.0 + 1.0)  # m1 g l1 + m2 g (l1 + l2)
    for dt in (8e-3, 4e-3, 2e-3, 1e-3, 5e-4):  # largest first
        sim = simulate(arm2, None, np.zeros(2), np.zeros(2), dt, 2.0, method="euler", gravity=_G_PLANE)
        E = total_energy(arm2, sim.q, sim.qd, _G_PLANE)
        if np.max(np.abs(E - E[0])) < 0.01 * scale:
            return dt
    return np.nan


# --- Chapter 9 ------------------------------------------------------------------------------


def _ctl():
    from . import control

    return control


# --- Robot vision ---------------------------------------------------------------------------


def _vision_bytes():
    gray = np.zeros((480, 640), dtype=np.uint8)
    colour = np.zeros((480, 640, 3), dtype=np.uint8)
    return np.array([colour.nbytes, gray.nbytes, np.packbits(gray.astype(bool)).nbytes])


def _vision_otsu():
    from .vision import between_class_variance

    return int(np.argmax(between_class_variance(np.array([0, 4, 8, 3, 0, 2, 6, 1]))))


def _vision_median():
    from .vision import pixel_row

    return float(np.median(pixel_row()[1][6:9]))  # pixels 135, 136, 137


#: Every exercise's answer, keyed by its label.
ANSWERS: dict[str, Answer] = {
    # Chapter 1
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
    "ex-ch01-singular": Answer(_ch01_singular, "det J = l1 l2 sin(theta2)", 1e-2),
    "ex-ch01-jacobian": Answer(lambda: _ch01_det(30), "det J = l1 l2 sin(theta2), with l1 = 1 and l2 = 0.7", 1e-2),
    # Chapter 2
    "ex-ch02-inverse-rotation": Answer(
        _ch02_inverse_rotation,
        "the inverse of a rotation matrix is its transpose (eq. 2.7)",
        1e-3,
    ),
    "ex-ch02-map-point": Answer(_ch02_map_point, "rotate first, then add the origin of {B}", 1e-3),
    "ex-ch02-invert": Answer(_ch02_invert, "the new translation is -R^T p, not -p", 1e-3),
    "ex-ch02-fixed-moving/fixed": Answer(_ch02_fixed, "turns about fixed axes multiply on the left", 1e-3),
    "ex-ch02-fixed-moving/moving": Answer(_ch02_moving, "turns about moving axes multiply on the right", 1e-3),
    "ex-ch02-gimbal": Answer(
        _ch02_gimbal, "at beta = 90 degrees only gamma - alpha is seen; Craig sets alpha = 0", 1e-3
    ),
    "ex-ch02-angle-axis/axis": Answer(
        lambda: _ch02_angle_axis()[0], "the antisymmetric part of R is 2 sin(theta) [K]x", 1e-3
    ),
    "ex-ch02-angle-axis/angle": Answer(
        lambda: np.degrees(_ch02_angle_axis()[1]), "the trace of R is 1 + 2 cos(theta)", 1e-3
    ),
    "ex-ch02-cayley-derivation": Answer(_ch02_cayley_t, "t = tan(theta / 2)", 1e-3),
    # Chapter 3
    "ex-ch03-lower-pairs": Answer(
        lambda: np.array([1 + 1, 3 * (3 - 1) // 2]),  # slide and turn; the dimension of SO(3)
        "count the independent motions: slide and turn; three turns",
        1e-3,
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
    # Chapter 4
    "ex-ch04-dextrous": Answer(
        _ch04_dextrous,
        "the wrist must stay between |L1 - L2| and L1 + L2 for every direction of the tool",
        1e-3,
    ),
    "ex-ch04-planar": Answer(_ch04_planar, "c2 = 0 here, so theta2 = +-90 deg", 1e-3),
    "ex-ch04-count": Answer(_ch04_count, "on the boundary of the workspace the two elbows merge", 1e-3),
    "ex-ch04-nearest": Answer(_ch04_nearest, "weight the first three joints more", 1e-3),
    # Chapter 5
    "ex-ch05-tip-velocity": Answer(lambda: _ch05_J() @ [1, -2], "", 1e-3),
    "ex-ch05-joint-rates": Answer(lambda: np.linalg.solve(_ch05_J(), [0, 0.3]), "", 1e-3),
    "ex-ch05-manipulability": Answer(lambda: 0.5 * 0.4 * np.max(np.abs(np.sin(deg(np.arange(-180, 181))))), "", 1e-3),
    "ex-ch05-push-down": Answer(lambda: _ch05_J().T @ [0, -20], "", 1e-3),
    "ex-ch05-three-link-det": Answer(_ch05_three_link_det, "", 1e-3),
    "ex-ch05-prismatic-jacobian": Answer(_ch05_prismatic_column, "", 1e-3),
    # Chapter 6
    "ex-ch06-aluminium": Answer(_ch06_aluminium, "", 1e-5),
    "ex-ch06-parallel-axis": Answer(_ch06_parallel_axis, "", 1e-6),
    "ex-ch06-holding": Answer(_ch06_holding, "", 1e-3),
    "ex-ch06-first-step": Answer(_ch06_first_step, "", 1e-3),
    "ex-ch06-static-by-hand": Answer(_ch06_static_by_hand, "", 5e-3),
    "ex-ch06-rods": Answer(_ch06_rods, "", 1e-3),
    "ex-ch06-euler-step": Answer(
        _ch06_euler_step, "simulate each step and compare the drift with 0.01 * 3 * 9.81", 1e-9
    ),
    # Chapter 9
    "ex-ch09-classify": Answer(lambda: _ctl().damping_ratio(2, 4, 8), "zeta = b / (2 sqrt(m k))", 1e-3),
    "ex-ch09-gains": Answer(
        lambda: np.array(_ctl().critical_gains(1, 1, 1, 25)), "k' = k + kp and b' = b + kv = 2 sqrt(m k')", 1e-3
    ),
    "ex-ch09-unstable": Answer(
        lambda: _ctl().characteristic_roots(1, 1 - 2, 1 + 15)[0].real, "the real part of the roots is -b' / 2m", 1e-3
    ),
    "ex-ch09-kp-needed": Answer(lambda: 2.0 / 0.001, "e = f_dist / kp", 1e-3),  # f_dist / the largest error
    "ex-ch09-heavy": Answer(
        lambda: 20.0 / (4.0 * 100.0), "the servo acts on the unit mass: divide the force by m", 1e-3
    ),  # f_dist / (m kp)
    "ex-ch09-pid": Answer(lambda: 100.0 * 20.0, "Routh-Hurwitz: kv kp > ki", 1e-3),  # kp kv
    # Robot vision
    "ex-vision-bytes": Answer(_vision_bytes, "bytes = pixels x channels x bits per pixel / 8", 1e-3),
    "ex-vision-pitch": Answer(
        lambda: np.sqrt((25.4 / 16) * (25.4 / 4) / 520_000) * 1000,
        "the pitch is the square root of the area per pixel",
        1e-3,
    ),
    "ex-vision-otsu": Answer(_vision_otsu, "maximise omega0 omega1 (mu0 - mu1)^2; with a tie, take the first", 1e-3),
    "ex-vision-series": Answer(
        lambda: sum(1 / n * np.sin(n * np.pi / 2) for n in range(1, 16, 2)),
        "sin(n pi / 2) is +1, -1, +1, ... for n = 1, 3, 5, ...",
        1e-3,
    ),
    "ex-vision-median": Answer(_vision_median, "the median of pixels 135, 136, 137", 1e-3),
    "ex-vision-sigma": Answer(
        lambda: 1 / (np.pi * 0.1), "sigma_f = c / 2 cycles per pixel and sigma = 1 / (2 pi sigma_f)", 1e-3
    ),
    "ex-vision-mean-response": Answer(
        lambda: np.arccos(-0.5) / (2 * np.pi), "solve 1 + 2 cos(2 pi f) = 0", 1e-3
    ),
}

_computed: dict[str, object] = {}


def chapter_of(label: str) -> str:
    """The chapter part of an exercise label: ``"ch03"`` for ``"ex-ch03-reach"``.

    Parameters
    ----------
    label : str
        An exercise label, ``"ex-<chapter>-<name>"``, optionally ``"/<part>"``.

    Returns
    -------
    str
        The text between the first and the second hyphen.

    Raises
    ------
    TypeError
        If ``label`` is not a string.

    Examples
    --------
    >>> chapter_of("ex-ch03-reach"), chapter_of("ex-vision-otsu")
    ('ch03', 'vision')
    """
    if not isinstance(label, str):
        raise TypeError(
            f"exercise must be a label string such as 'ex-ch03-reach', got {type(label).__name__} {label!r}"
        )
    parts = label.split("-")
    return parts[1] if len(parts) > 2 else ""


def labels(chapter: str | None = None) -> list[str]:
    """The labels that have an expected answer, in the book's order.

    Parameters
    ----------
    chapter : str, optional
        Only this chapter's, e.g. ``"ch09"`` or ``"vision"``.

    Returns
    -------
    list of str

    Examples
    --------
    >>> labels("ch09")[:3]
    ['ex-ch09-classify', 'ex-ch09-gains', 'ex-ch09-unstable']
    >>> labels("nowhere")
    []
    """
    return [key for key in ANSWERS if chapter is None or chapter_of(key) == chapter]


def entry(label: str) -> Answer:
    """The entry for ``label``, without computing its answer.

    Parameters
    ----------
    label : str
        The exercise's label, e.g. ``"ex-ch03-reach"`` (``"<label>/<part>"``
        for an exercise with several answers).

    Returns
    -------
    Answer
        ``(compute, hint, tol)``.

    Raises
    ------
    TypeError
        If ``label`` is not a string.
    ValueError
        If there is no such label; the message lists the chapter's labels.

    Examples
    --------
    >>> entry("ex-ch03-reach").hint
    'maximise a3 c3 - d4 s3'
    >>> entry("ex-ch03-rech")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: no expected answer for exercise 'ex-ch03-rech'; the labels of ch03 are: ex-ch03-lower-pairs, ...
    """
    chapter = chapter_of(label)
    if label not in ANSWERS:
        known = labels(chapter)
        listing = f"the labels of {chapter} are: {', '.join(known)}" if known else "known labels: " + ", ".join(ANSWERS)
        raise ValueError(f"no expected answer for exercise {label!r}; {listing}")
    return ANSWERS[label]


def expected(label: str) -> tuple[object, str, float]:
    """The expected answer of an exercise, its hint and its tolerance.

    The answer is computed on the first call and kept.

    Parameters
    ----------
    label : str
        As :func:`entry`.

    Returns
    -------
    value : float or numpy.ndarray
        The expected answer.
    hint : str
        Printed after a wrong answer ("" for none).
    tol : float
        The largest absolute error accepted.

    Raises
    ------
    TypeError, ValueError
        As :func:`entry`.

    Examples
    --------
    >>> value, hint, tol = expected("ex-ch09-classify")
    >>> float(value), hint, tol
    (0.5, 'zeta = b / (2 sqrt(m k))', 0.001)
    """
    item = entry(label)
    if label not in _computed:
        _computed[label] = item.compute()
    return _computed[label], item.hint, item.tol
