"""The expected answers of the exercises of Chapter 6 (dynamics); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

_G_PLANE = (0.0, -9.81, 0.0)
_L_LINKS = np.array([0.3, 0.25, 0.2])  # the notes' three steel cylinders, radius 2 cm
_Z3 = np.zeros(3)
_F_HAND = np.array([8.6602, 5.0, 0.0])


def _ch06_masses():
    from ..dynamics import cylinder_mass

    return np.array([cylinder_mass(0.02, L, 7865.0) for L in _L_LINKS])


def _ch06_aluminium():
    r, L, rho = 0.015, 0.4, 2700.0
    m = np.pi * r**2 * L * rho
    return np.array([m, m * (3 * r**2 + L**2) / 12])


def _ch06_parallel_axis():
    return _ch06_masses()[0] * (3 * 0.02**2 + 4 * 0.3**2) / 12


def _ch06_holding():
    from ..dynamics import newton_euler
    from ..models import planar_2link

    return newton_euler(planar_2link(0.4, 0.3, 1.5, 1.5), deg([30, 45]), [0, 0], [0, 0], gravity=_G_PLANE)


def _ch06_first_step():
    from ..dynamics import cylinder_inertia, newton_euler
    from ..models import planar_3link

    masses = _ch06_masses()
    inertias = [cylinder_inertia(m, 0.02, L, axis="x") for m, L in zip(masses, _L_LINKS)]
    arm3 = planar_3link(*_L_LINKS, m=masses, com=[(L / 2, 0, 0) for L in _L_LINKS], inertia=inertias)
    _, trace = newton_euler(
        arm3, deg([30, 80, 0]), [3.0, 2.0, 4.0], [4.0, 5.0, 7.0], gravity=_G_PLANE, f_tip=_F_HAND, trace=True
    )
    return trace.vdot_c[0]


def _ch06_static_by_hand():
    from ..dynamics import newton_euler
    from ..models import planar_3link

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
    from ..dynamics import mass_matrix
    from ..kinematics import Link, SerialArm
    from ..transforms import transform

    def rod(a):
        return Link(0, a, 0, mass=1.0, com=(0.5, 0, 0), inertia=np.diag([0, 1 / 12, 1 / 12]))

    rods = SerialArm([rod(0.0), rod(1.0)], tool=transform(np.eye(3), [1.0, 0, 0]))
    return mass_matrix(rods, [0.3, 0.0])[0, 0]


def _ch06_euler_step():
    from ..dynamics import simulate, total_energy
    from ..models import planar_2link

    arm2 = planar_2link(1.0, 1.0, 1.0, 1.0)
    scale = 1.0 * 9.81 * 1.0 + 1.0 * 9.81 * (1.0 + 1.0)  # m1 g l1 + m2 g (l1 + l2)
    for dt in (8e-3, 4e-3, 2e-3, 1e-3, 5e-4):  # largest first
        sim = simulate(arm2, None, np.zeros(2), np.zeros(2), dt, 2.0, method="euler", gravity=_G_PLANE)
        E = total_energy(arm2, sim.q, sim.qd, _G_PLANE)
        if np.max(np.abs(E - E[0])) < 0.01 * scale:
            return dt
    return np.nan


ANSWERS: dict[str, Answer] = {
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
}
