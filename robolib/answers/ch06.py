"""The expected answers of the exercises of Chapter 6 (dynamics); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

deg = np.radians

_G_PLANE = (0.0, -9.81, 0.0)
_L_LINKS = np.array([0.3, 0.25, 0.2])  # the notes' three steel cylinders, radius 2 cm


def _ch06_masses():
    from ..dynamics import cylinder_mass

    return np.array([cylinder_mass(0.02, L, 7865.0) for L in _L_LINKS])


def _ch06_aluminium():
    r, L, rho = 0.015, 0.4, 2700.0
    m = np.pi * r**2 * L * rho
    return np.array([m, m * (3 * r**2 + L**2) / 12])


def _ch06_arm3():
    from ..dynamics import cylinder_inertia
    from ..models import planar_3link

    masses = _ch06_masses()
    inertias = [cylinder_inertia(m, 0.02, L, axis="x") for m, L in zip(masses, _L_LINKS)]
    return planar_3link(*_L_LINKS, m=masses, com=[(L / 2, 0, 0) for L in _L_LINKS], inertia=inertias)


def _ch06_last_link():
    from ..dynamics import cylinder_inertia, parallel_axis

    m3 = _ch06_masses()[2]
    return np.diag(parallel_axis(cylinder_inertia(m3, 0.02, 0.2, axis="x"), m3, [0.1, 0.0, 0.0]))


def _ch06_holding():
    from ..dynamics import newton_euler
    from ..models import planar_2link

    return newton_euler(planar_2link(0.4, 0.3, 1.5, 1.5), deg([30, 45]), [0, 0], [0, 0], gravity=_G_PLANE)


def _ch06_spin_up():
    from ..dynamics import newton_euler

    _, trace = newton_euler(_ch06_arm3(), deg([60, 0, 0]), [2.0, 0, 0], [-3.0, 0, 0], gravity=_G_PLANE, trace=True)
    return trace.vdot_c[0]


def _ch06_static_split():
    from ..dynamics import gravity_terms

    return gravity_terms(_ch06_arm3(), deg([30, 80, 0]), _G_PLANE)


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
    "ex-ch06-aluminium": Answer(
        _ch06_aluminium,
        "m = pi R^2 L rho with R = 0.015 m; across the axis I_zz = m (3 R^2 + L^2) / 12 (m R^2 / 2 is about the axis)",
        1e-5,
    ),
    "ex-ch06-last-link": Answer(
        _ch06_last_link,
        "move the centre-of-mass tensor 0.1 m along x3 with (6.26): I_yy and I_zz gain m d^2, I_xx does not change",
        1e-6,
    ),
    "ex-ch06-holding": Answer(
        _ch06_holding,
        "at rest V = 0 and M qdd = 0, so tau = G of (6.62), with c12 = cos(theta1 + theta2) = cos 75 deg",
        1e-3,
    ),
    "ex-ch06-spin-up": Answer(
        _ch06_spin_up,
        "in frame {1}: R^T (0, 9.81, 0), plus omegadot x P_C along y1 (negative: it slows), "
        "plus omega x (omega x P_C) = -omega^2 (0.15, 0, 0)",
        1e-3,
    ),
    "ex-ch06-static-split": Answer(
        _ch06_static_split,
        "newton_euler with zero rates and accelerations and no f_tip gives G; "
        "the hand's share is J^T F in the tool frame",
        1e-3,
    ),
    "ex-ch06-rods": Answer(
        _ch06_rods,
        "each rod adds m |v_C|^2 / 2 + (m l^2 / 12) omega^2 / 2 to the kinetic energy; M is its Hessian in the rates",
        1e-3,
    ),
    "ex-ch06-euler-step": Answer(
        _ch06_euler_step,
        "simulate with each step, largest first, and keep the first whose largest |E - E(0)| "
        "is below 0.01 * 3 * 9.81 J",
        1e-9,
    ),
}
