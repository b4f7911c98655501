"""Tests of robolib.symbolic.velocity: symbolic velocity propagation (Craig eq. 5.45-5.49) against robolib.velocity."""

import numpy as np
import pytest
import sympy as sp

from robolib.kinematics import Link, SerialArm
from robolib.symbolic import dynamics as symdyn
from robolib.symbolic.velocity import jacobian_from_propagation, propagate
from robolib.velocity import jacobian, propagate_velocities

t1, t2, t3, l1, l2, d3 = sp.symbols("theta_1 theta_2 theta_3 l_1 l_2 d_3", real=True)
r1, r2, r3 = sp.symbols("r_1 r_2 r_3", real=True)


def test_two_link_tip_jacobian_is_the_notes_eq_5_66():
    out = propagate([(0, 0, 0, t1), (0, l1, 0, t2), (0, l2, 0, 0)], [r1, r2, 0])
    J3 = jacobian_from_propagation(out.v[2][:2, :], [r1, r2])
    s = symdyn.planar2_symbols()
    notes_J3 = symdyn.notes_planar2_jacobians()[1].subs({s.th2: t2, s.l1: l1, s.l2: l2})
    assert (J3 - notes_J3).applyfunc(sp.simplify) == sp.zeros(2, 2)
    assert out.omega[2] == sp.Matrix([0, 0, r1 + r2])


def test_tip_point_adds_omega_cross_tip():
    out = propagate([(0, 0, 0, t1), (0, l1, 0, t2)], [r1, r2], tip=(l2, 0, 0))
    direct = propagate([(0, 0, 0, t1), (0, l1, 0, t2), (0, l2, 0, 0)], [r1, r2, 0])
    assert (out.v_tip - direct.v[2]).applyfunc(sp.expand) == sp.zeros(3, 1)


@pytest.mark.parametrize("q, qd", [((0.3, -0.7, 0.05), (1.2, -0.4, 0.3)), ((1.1, 0.2, -0.02), (-0.5, 2.0, -0.1))])
def test_rrp_arm_matches_numeric_propagation_and_jacobian(q, qd):
    """An arm with a prismatic joint and a twist (Problem 2's shape): every link's omega and v, in its own frame."""
    rows = [(0, 0, 0, t1), (sp.pi / 3, l1, 0, t2), (-sp.pi / 2, 0.04, d3, t3)]
    sym = propagate(rows, [r1, r2, r3], joints="RRP")
    arm = SerialArm([Link(0, 0, 0), Link(np.pi / 3, 0.3, 0), Link(-np.pi / 2, 0.04, 0.1, joint="prismatic")])
    values = {t1: q[0], t2: q[1], t3: 0, d3: 0.1 + q[2], l1: 0.3, r1: qd[0], r2: qd[1], r3: qd[2]}
    num = propagate_velocities(arm, q, qd)
    for i in range(3):
        np.testing.assert_allclose(np.array(sym.omega[i].subs(values), dtype=float).ravel(), num.omega[i], atol=1e-12, rtol=0)
        np.testing.assert_allclose(np.array(sym.v[i].subs(values), dtype=float).ravel(), num.v[i], atol=1e-12, rtol=0)
    J_tool = np.array(jacobian_from_propagation(sp.Matrix.vstack(sym.v[2], sym.omega[2]), [r1, r2, r3])
                      .subs(values), dtype=float)
    np.testing.assert_allclose(J_tool, jacobian(arm, q, "tool"), atol=1e-12, rtol=0)


def test_unsimplified_gives_the_same_velocities():
    rows = [(0, 0, 0, t1), (0, l1, 0, t2)]
    a, b = propagate(rows, [r1, r2]), propagate(rows, [r1, r2], simplify=False)
    assert (a.v[1] - b.v[1]).applyfunc(sp.simplify) == sp.zeros(3, 1)


def test_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="one entry per row"):
        propagate([(0, 0, 0, t1)], [r1, r2])
    with pytest.raises(ValueError, match="R .revolute. or P"):
        propagate([(0, 0, 0, t1)], [r1], joints="X")
    with pytest.raises(ValueError, match="linear in the rates"):
        jacobian_from_propagation(sp.Matrix([r1 * r2]), [r1, r2])
