"""Tests of robolib.symbolic.kinematics: the sympy link transform, sym_fk and the PUMA 560 closed form (eq. 3.14)."""

import numpy as np
import pytest
import sympy as sp
from craig_eq_3_14 import eq_3_14

from robolib.kinematics import fk, link_transform
from robolib.models import planar_3link, puma560
from robolib.symbolic.kinematics import (
    abbreviate,
    is_trig_identity,
    puma560_closed_form,
    puma560_symbols,
    puma560_table,
    rot_x,
    rot_z,
    screw_x,
    screw_z,
    sym_fk,
    sym_link_transform,
    trans_x,
    trans_z,
)

(t1, t2, t3, t4, t5, t6), (a2, a3, d3, d4) = puma560_symbols()


def eq_3_14_sym():
    """Eq. 3.14 as the notes print it (tests/craig_eq_3_14.py), in sympy."""
    return sp.Matrix(eq_3_14((t1, t2, t3, t4, t5, t6), a2, a3, d3, d4, sp.cos, sp.sin))


def test_link_transform_is_four_elementary_motions():
    al, a, d, th = sp.symbols("alpha a d theta", real=True)
    four = rot_x(al) * trans_x(a) * rot_z(th) * trans_z(d)
    assert sp.simplify(sym_link_transform(al, a, d, th) - four) == sp.zeros(4, 4)
    assert sp.simplify(screw_x(a, al) - trans_x(a) * rot_x(al)) == sp.zeros(4, 4)
    assert sp.simplify(screw_z(d, th) - trans_z(d) * rot_z(th)) == sp.zeros(4, 4)
    ca, sa, ct, st = sp.cos(al), sp.sin(al), sp.cos(th), sp.sin(th)
    printed = sp.Matrix([[ct, -st, 0, a], [st * ca, ct * ca, -sa, -sa * d], [st * sa, ct * sa, ca, ca * d], [0, 0, 0, 1]])
    assert sp.expand(sym_link_transform(al, a, d, th) - printed) == sp.zeros(4, 4)


def test_symbolic_link_transform_equals_numeric():
    al, a, d, th = sp.symbols("alpha a d theta", real=True)
    f = sp.lambdify((al, a, d, th), sym_link_transform(al, a, d, th), "numpy")
    for args in np.random.default_rng(0).uniform(-2, 2, (10, 4)):
        np.testing.assert_allclose(np.array(f(*args), dtype=float), link_transform(*args), atol=1e-14, rtol=0)


def test_exact_twists_stay_exact():
    T = sym_link_transform(-np.pi / 2, 0, 0, t2)
    assert T[1, 2] == 1 and T[2, 2] == 0 and T[1, 1] == 0


def test_sym_fk_planar_arm():
    th = sp.symbols("theta1:4", real=True)
    L1, L2 = sp.symbols("L1 L2", positive=True)
    T = sym_fk([(0, 0, 0, th[0]), (0, L1, 0, th[1]), (0, L2, 0, th[2])])
    # Eq. 4.6: c123, s123 and the wrist at (l1 c1 + l2 c12, l1 s1 + l2 s12).
    assert sp.simplify(T[0, 0] - sp.cos(th[0] + th[1] + th[2])) == 0
    assert sp.simplify(T[0, 3] - (L1 * sp.cos(th[0]) + L2 * sp.cos(th[0] + th[1]))) == 0
    assert sp.simplify(T[1, 3] - (L1 * sp.sin(th[0]) + L2 * sp.sin(th[0] + th[1]))) == 0
    f = sp.lambdify((th, L1, L2), T, "numpy")
    arm = planar_3link(0.3, 0.2, 0.1)
    q = [0.3, -0.7, 1.1]
    np.testing.assert_allclose(np.array(f(q, 0.3, 0.2), dtype=float), fk(arm, q) @ np.linalg.inv(arm.tool), atol=1e-14, rtol=0)
    with pytest.raises(ValueError, match="alpha, a, d, theta"):
        sym_fk([(0, 0, 0)])


@pytest.mark.parametrize("i", range(3))
@pytest.mark.parametrize("j", range(4))
def test_closed_form_entry_equals_eq_3_14(i, j):
    T = puma560_closed_form()
    assert sp.simplify(T[i, j] - eq_3_14_sym()[i, j]) == 0


def test_closed_form_is_term_for_term_eq_3_14():
    # Beyond being equal, each entry expands to the same sum of products of c_i, s_i, c23, s23.
    T, E = puma560_closed_form(), eq_3_14_sym()
    for i in range(4):
        for j in range(4):
            assert sp.expand(T[i, j] - E[i, j]) == 0, (i, j)
    # Only theta2 + theta3 appears as a sum: no separate sin(theta3) or cos(theta3).
    assert not T.has(sp.sin(t3)) and not T.has(sp.cos(t3))


def test_closed_form_equals_numeric_fk():
    f = sp.lambdify(((t1, t2, t3, t4, t5, t6), a2, a3, d3, d4), puma560_closed_form(), "numpy")
    dims = (0.4318, 0.0203, 0.15005, 0.4318)
    arm = puma560(*dims)
    for q in np.random.default_rng(1).uniform(-np.pi, np.pi, (20, 6)):
        np.testing.assert_allclose(np.array(f(q, *dims), dtype=float), fk(arm, q), atol=1e-13, rtol=0)
    other = (0.5, -0.03, 0.1, 0.6)
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    np.testing.assert_allclose(np.array(f(q, *other), dtype=float), fk(puma560(*other), q), atol=1e-13, rtol=0)


def test_closed_form_is_cached_and_table_matches_numeric():
    assert puma560_closed_form() is puma560_closed_form()
    rows = puma560_table()
    num = puma560().dh_table()
    for row, nrow in zip(rows, num):
        assert float(row[0]) == pytest.approx(nrow[0])


def test_abbreviate():
    e = abbreviate(puma560_closed_form()[2, 3])
    assert e == -a2 * sp.Symbol("s_2") - a3 * sp.Symbol("s_23") - d4 * sp.Symbol("c_23")


def test_is_trig_identity_says_no_to_what_is_not_an_identity():
    a, b = sp.symbols("a b", real=True)
    assert is_trig_identity(sp.sin(a + b) - sp.sin(a) * sp.cos(b) - sp.cos(a) * sp.sin(b))
    assert not is_trig_identity(sp.sin(a + b) - sp.sin(a) * sp.cos(b))
    assert not is_trig_identity(sp.sin(a) ** 2 + sp.cos(a) ** 2)
    assert not is_trig_identity(sp.cos(2 * a) - 1 + sp.sin(a) ** 2)
